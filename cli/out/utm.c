/* UTM and MGRS: see utm.h. */
#include "utm.h"
#include <math.h>
#include <stdio.h>

#define DEG (3.14159265358979323846 / 180.0)

void utm_transverse_mercator(double a, double f, double k0, double lon0_deg, double lat_deg, double lon_deg,
                             double *x, double *y)
{
    const double n = f / (2 - f), n2 = n * n, n3 = n2 * n, n4 = n3 * n;
    /* Rectifying radius A (Karney Eq. 14) and the alpha coefficients (Eq. 35). */
    const double A = a / (1 + n) * (1 + n2 / 4 + n4 / 64);
    const double alpha[4] = {n / 2 - 2 * n2 / 3 + 5 * n3 / 16 + 41 * n4 / 180, 13 * n2 / 48 - 3 * n3 / 5 + 557 * n4 / 1440,
                             61 * n3 / 240 - 103 * n4 / 140, 49561 * n4 / 161280};
    double dl = lon_deg - lon0_deg;
    while (dl > 180) dl -= 360;
    while (dl < -180) dl += 360;
    const double phi = lat_deg * DEG, lam = dl * DEG, e = sqrt(f * (2 - f));
    /* Conformal latitude through tau' (Eq. 7): t = sinh(atanh(sin phi) - e atanh(e sin phi)). */
    const double s = sin(phi), t = sinh(atanh(s) - e * atanh(e * s));
    const double xi = atan2(t, cos(lam)), eta = atanh(sin(lam) / sqrt(1 + t * t));
    double X = eta, Y = xi;
    for (int j = 1; j <= 4; j++) {
        X += alpha[j - 1] * cos(2 * j * xi) * sinh(2 * j * eta);
        Y += alpha[j - 1] * sin(2 * j * xi) * cosh(2 * j * eta);
    }
    *x = k0 * A * X;
    *y = k0 * A * Y;
}

int utm_from_latlon(double lat_deg, double lon_deg, utm_coord *out)
{
    if (!(lat_deg >= -80 && lat_deg <= 84) || !isfinite(lon_deg)) return -1;
    double lon = fmod(lon_deg + 180, 360);
    if (lon < 0) lon += 360;
    lon -= 180;
    int zone = (int)floor((lon + 180) / 6) + 1;
    if (zone > 60) zone = 60;
    /* Norway (32V wider) and Svalbard (31X, 33X, 35X, 37X). */
    if (lat_deg >= 56 && lat_deg < 64 && lon >= 3 && lon < 12) zone = 32;
    if (lat_deg >= 72) {
        if (lon >= 0 && lon < 9) zone = 31;
        else if (lon >= 9 && lon < 21) zone = 33;
        else if (lon >= 21 && lon < 33) zone = 35;
        else if (lon >= 33 && lon < 42) zone = 37;
    }
    double x, y;
    utm_transverse_mercator(6378137.0, 1 / 298.257223563, 0.9996, -183.0 + 6.0 * zone, lat_deg, lon, &x, &y);
    static const char bands[] = "CDEFGHJKLMNPQRSTUVWXX";
    int b = (int)floor((lat_deg + 80) / 8);
    if (b < 0) b = 0;
    if (b > 20) b = 20;
    out->zone = zone;
    out->band = bands[b];
    out->north = lat_deg >= 0;
    out->easting_m = 500000.0 + x;
    out->northing_m = out->north ? y : 10000000.0 + y;
    return 0;
}

void utm_text(const utm_coord *u, char *buf, size_t size)
{
    snprintf(buf, size, "%d%c %.1f E %.1f N", u->zone, u->band, u->easting_m, u->northing_m);
}

int utm_mgrs(const utm_coord *u, char *buf, size_t size)
{
    /* 100 km square: columns A-H, J-R, S-Z repeating every 3 zones; rows A-V (no I, O),
     * the even zones' rows offset by 5 (lettering AA). Truncated, not rounded, to 1 m. */
    static const char col[] = "ABCDEFGHJKLMNPQRSTUVWXYZ", row[] = "ABCDEFGHJKLMNPQRSTUV";
    double e = floor(u->easting_m), nn = floor(u->northing_m);
    int e100 = (int)floor(e / 100000), n100 = (int)floor(nn / 100000);
    if (e100 < 1 || e100 > 8 || nn < 0) return -1;
    char c = col[((u->zone - 1) % 3) * 8 + e100 - 1];
    char r = row[(n100 + (u->zone % 2 == 0 ? 5 : 0)) % 20];
    snprintf(buf, size, "%d%c %c%c %05ld %05ld", u->zone, u->band, c, r, (long)fmod(e, 100000), (long)fmod(nn, 100000));
    return 0;
}
