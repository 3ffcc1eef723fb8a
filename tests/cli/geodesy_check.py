"""The landing latitude/longitude of `chute sim` runs (the last row of each trajectory.csv)
against an independent integration of the reference equations on WGS84,
    dlat/ds = cos(az) / M(lat),   dlon/ds = sin(az) / (N(lat) cos lat),
along the run's own straight drift (a steady wind of constant local azimuth: a rhumb line of
length hypot(x, y)), by scipy's DOP853 at rtol 1e-13; the distance between the two points by
GeographicLib's Geodesic.Inverse. Usage: geodesy_check.py LAT0 LON0 DIR [DIR ...]; prints the
worst distance, exits 1 when one exceeds 0.1 m, 77 without scipy or geographiclib."""
import csv
import math
import sys

try:
    from geographiclib.geodesic import Geodesic
    from scipy.integrate import solve_ivp
except ImportError as e:
    print(f"geodesy_check: {e} (Debian: python3-geographiclib, python3-scipy)")
    sys.exit(77)

A = 6378137.0
F = 1 / 298.257223563
E2 = F * (2 - F)


def radii(lat):
    s = math.sin(lat)
    w = math.sqrt(1 - E2 * s * s)
    return A * (1 - E2) / w**3, A / w


def reference(lat0, lon0, x, y):
    s = math.hypot(x, y)
    ce, cn = x / s, y / s

    def f(_, u):
        m, n = radii(u[0])
        return [cn / m, ce / (n * math.cos(u[0]))]

    sol = solve_ivp(f, (0.0, s), [math.radians(lat0), math.radians(lon0)], method="DOP853", rtol=1e-13,
                    atol=1e-16)
    return math.degrees(sol.y[0, -1]), math.degrees(sol.y[1, -1])


def main():
    lat0, lon0 = float(sys.argv[1]), float(sys.argv[2])
    worst = 0.0
    for d in sys.argv[3:]:
        with open(f"{d}/trajectory.csv", newline="") as fh:
            rows = list(csv.reader(fh))
        h, first, last = rows[0], rows[1], rows[-1]
        col = {k: h.index(k) for k in ("payload_x_m", "payload_y_m", "latitude_deg", "longitude_deg")}
        x = float(last[col["payload_x_m"]]) - float(first[col["payload_x_m"]])
        y = float(last[col["payload_y_m"]]) - float(first[col["payload_y_m"]])
        la, lo = float(last[col["latitude_deg"]]), float(last[col["longitude_deg"]])
        rl, ro = reference(lat0, lon0, x, y)
        err = Geodesic.WGS84.Inverse(la, lo, rl, ro)["s12"]
        # the tangent plane at the release (the conversion before 1.3), for scale
        m, n = radii(math.radians(lat0))
        fl, fo = lat0 + math.degrees(y / m), lon0 + math.degrees(x / (n * math.cos(math.radians(lat0))))
        flat = Geodesic.WGS84.Inverse(fl, fo, rl, ro)["s12"]
        print(f"{d}: drift {math.hypot(x, y) / 1000:.1f} km azimuth {math.degrees(math.atan2(x, y)) % 360:.0f} deg: "
              f"{err:.2e} m from the reference (tangent plane: {flat:.2f} m)")
        worst = max(worst, err)
    print(f"worst {worst:.2e} m")
    return 0 if worst <= 0.1 else 1


if __name__ == "__main__":
    sys.exit(main())
