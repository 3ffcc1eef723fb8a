#!/usr/bin/env python3
"""Writes a synthetic GeoTIFF DEM (one band of 32- or 64-bit floats, EPSG:4326, north-up,
pixel-is-area, a GDAL_NODATA tag) for trying and testing `terrain.geotiff` (docs/cli.md,
"Terrain"). Plain Python: no GDAL needed to write it (chute reads it through GDAL).

The surface is a plane through a centre point: height base + slope_east * (metres east of
the centre) + slope_north * (metres north), metres on the flat-earth frame at the centre
(WGS84 radii) as tools/make_tile.py's; optionally a cliff (every column east of one lowered
by a drop) and a void (the no-data value at one pixel). Pixel centres sit on whole multiples
of the step from the centre, and --columns/--first-column cut one part of that lattice, so
two calls write two files that meet edge to edge without sharing a column (as Copernicus
GLO-30 tiles do). No real terrain: a stand-in for a drop zone on a mountain plateau.

    python3 tools/make_geotiff.py --out dz.tif --centre 46.5 7.5 --base 1500 --slope-east 0.05
"""
import argparse
import math
import os
import struct
import sys


def radii(lat_deg):
    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2.0 - f)
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1.0 - e2 * s * s)
    return a * (1.0 - e2) / w ** 3, a / w * math.cos(math.radians(lat_deg))


def tiff(width, height, data, bits, west, north, step, nodata):
    """A little-endian baseline TIFF, one strip, with the GeoTIFF tags of a geographic raster."""
    SHORT, LONG, ASCII, DOUBLE = 3, 4, 2, 12
    nod = ("%.17g" % nodata).encode() + b"\0"
    geokeys = [1, 1, 0, 4,
               1024, 0, 1, 2,      # GTModelType: geographic
               1025, 0, 1, 1,      # GTRasterType: pixel is area
               2048, 0, 1, 4326,   # GeographicType: WGS 84
               2054, 0, 1, 9102]   # GeogAngularUnits: degree
    tags = [(256, LONG, [width]), (257, LONG, [height]), (258, SHORT, [bits]), (259, SHORT, [1]),
            (262, SHORT, [1]), (273, LONG, [0]), (277, SHORT, [1]), (278, LONG, [height]),
            (279, LONG, [len(data)]), (284, SHORT, [1]), (339, SHORT, [3]),
            (33550, DOUBLE, [step, step, 0.0]), (33922, DOUBLE, [0.0, 0.0, 0.0, west, north, 0.0]),
            (34735, SHORT, geokeys), (42113, ASCII, nod)]
    fmt = {SHORT: "H", LONG: "I", DOUBLE: "d"}
    ifd_size = 2 + 12 * len(tags) + 4
    extra = bytearray()
    entries = []
    base = 8 + ifd_size
    strip_at = None
    for tag, typ, vals in tags:
        raw = vals if typ == ASCII else struct.pack("<%d%s" % (len(vals), fmt[typ]), *vals)
        count = len(raw) if typ == ASCII else len(vals)
        if tag == 273:
            entries.append([tag, typ, count, None])
            continue
        if len(raw) <= 4:
            entries.append([tag, typ, count, raw.ljust(4, b"\0")])
        else:
            if len(extra) % 2:
                extra += b"\0"
            entries.append([tag, typ, count, struct.pack("<I", base + len(extra))])
            extra += raw
    if len(extra) % 8:
        extra += b"\0" * (8 - len(extra) % 8)
    strip_at = base + len(extra)
    out = bytearray(b"II*\0" + struct.pack("<I", 8) + struct.pack("<H", len(tags)))
    for tag, typ, count, val in entries:
        if val is None:
            val = struct.pack("<I", strip_at)
        out += struct.pack("<HHI", tag, typ, count) + val
    out += struct.pack("<I", 0) + extra + data
    return bytes(out)


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="the GeoTIFF to write")
    p.add_argument("--centre", type=float, nargs=2, metavar=("LAT", "LON"), required=True,
                   help="the plane's centre, also a pixel centre")
    p.add_argument("--step-arcsec", type=float, default=1.0, help="pixel size, arc-seconds (1: GLO-30's at the equator)")
    p.add_argument("--half-size", type=int, nargs=2, metavar=("ROWS", "COLS"), default=(100, 100),
                   help="pixels either side of the centre (the lattice: 2 ROWS + 1 by 2 COLS + 1)")
    p.add_argument("--first-column", type=int, default=0, help="first lattice column to write (0: the west edge)")
    p.add_argument("--columns", type=int, help="columns to write (default: to the east edge)")
    p.add_argument("--base", type=float, default=1500.0, help="height at the centre, m")
    p.add_argument("--slope-east", type=float, default=0.0, help="rise per metre east")
    p.add_argument("--slope-north", type=float, default=0.0, help="rise per metre north")
    p.add_argument("--cliff", type=float, nargs=2, metavar=("COL", "DROP"),
                   help="lattice columns east of COL are DROP m lower")
    p.add_argument("--void", type=int, nargs=2, metavar=("ROW", "COL"), help="the no-data value at one lattice pixel")
    p.add_argument("--nodata", type=float, default=-9999.0)
    p.add_argument("--float64", action="store_true", help="64-bit samples (default 32-bit, as GLO-30's)")
    o = p.parse_args(argv)
    clat, clon = o.centre
    step = o.step_arcsec / 3600.0
    hr, hc = o.half_size
    nr, ncl = 2 * hr + 1, 2 * hc + 1
    c0 = o.first_column
    nc = o.columns if o.columns is not None else ncl - c0
    if not (0 <= c0 and nc >= 2 and c0 + nc <= ncl and nr >= 2):
        p.error("columns %d..%d are not within the lattice's %d" % (c0, c0 + nc - 1, ncl))
    mn, me = radii(clat)
    lat_n, lon_w = clat + hr * step, clon - hc * step  # centre of lattice pixel (0, 0)
    vals = []
    for r in range(nr):
        y = math.radians(lat_n - r * step - clat) * mn
        for c in range(c0, c0 + nc):
            x = math.radians(lon_w + c * step - clon) * me
            v = o.base + o.slope_east * x + o.slope_north * y
            if o.cliff and c > o.cliff[0]:
                v -= o.cliff[1]
            if o.void and (r, c) == tuple(o.void):
                v = o.nodata
            vals.append(v)
    data = struct.pack("<%d%s" % (len(vals), "d" if o.float64 else "f"), *vals)
    west, north = lon_w + (c0 - 0.5) * step, lat_n + 0.5 * step  # outer corner of the first pixel
    if os.path.dirname(o.out):
        os.makedirs(os.path.dirname(o.out), exist_ok=True)
    with open(o.out, "wb") as f:
        f.write(tiff(nc, nr, data, 64 if o.float64 else 32, west, north, step, o.nodata))
    print("%s: %d x %d pixels of %g arc-seconds, latitude %.6f..%.6f, longitude %.6f..%.6f (pixel centres)" %
          (o.out, nr, nc, o.step_arcsec, lat_n - (nr - 1) * step, lat_n, lon_w + c0 * step, lon_w + (c0 + nc - 1) * step))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
