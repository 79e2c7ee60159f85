/*
 * geo.c - WGS84 geodesy and the LVLH / TOPO local frames (see nadir/geo.h).
 */
#include "nadir/geo.h"

#include "nadir/vecmath.h"

#include <math.h>
#include <stddef.h>

#include "body_impl.h"

/* First eccentricity squared, e^2 = f (2 - f) (NIMA TR8350.2, eq. 7-2). */
#define E2 (NADIR_WGS84_F * (2.0 - NADIR_WGS84_F))


nadir_status_t nadir_geo_geodetic_to_itrs(double lat_rad, double lon_rad,
                                          double h_m, double r_itrs_m[3])
{
    double sl, cl, n;

    if (r_itrs_m == NULL || !isfinite(lat_rad) || !isfinite(lon_rad) ||
        !isfinite(h_m)) {
        return NADIR_EINVAL;
    }
    if (fabs(lat_rad) > 0.5 * NADIR_PI || h_m < NADIR_GEO_H_MIN_M ||
        h_m > NADIR_GEO_R_MAX_M) {
        return NADIR_ERANGE;
    }
    sl = sin(lat_rad);
    cl = cos(lat_rad);
    /* Prime-vertical radius of curvature N (Hofmann-Wellenhof eq. 3.24). */
    n = NADIR_WGS84_A_M / sqrt(1.0 - E2 * sl * sl);
    r_itrs_m[0] = (n + h_m) * cl * cos(lon_rad);
    r_itrs_m[1] = (n + h_m) * cl * sin(lon_rad);
    r_itrs_m[2] = (n * (1.0 - E2) + h_m) * sl;
    return NADIR_OK;
}

nadir_status_t nadir_geo_itrs_to_geodetic(const double r_itrs_m[3],
                                          double *lat_rad, double *lon_rad,
                                          double *h_m)
{
    const double a = NADIR_WGS84_A_M;
    const double e4 = E2 * E2;
    double x, y, z, rho, rn, p, q, r, s, t, u, v, w, k, d, lat, lon, sl;

    if (r_itrs_m == NULL || lat_rad == NULL || lon_rad == NULL ||
        h_m == NULL || !nadir_body_finite(r_itrs_m, 3)) {
        return NADIR_EINVAL;
    }
    x = r_itrs_m[0];
    y = r_itrs_m[1];
    z = r_itrs_m[2];
    rho = hypot(x, y);
    rn = hypot(rho, z);
    if (!(rn >= NADIR_GEO_R_MIN_M) || rn > NADIR_GEO_R_MAX_M) {
        return NADIR_ERANGE;
    }

    /* Vermeille (2004) eqs. (3)-(9).  |r| >= 100 km keeps r > 0 (the point
     * is far outside the evolute, where p + q < e^4), so s >= 0 and every
     * root below has a non-negative argument. */
    p = (rho / a) * (rho / a);
    q = (1.0 - E2) * (z / a) * (z / a);
    r = (p + q - e4) / 6.0;
    s = e4 * p * q / (4.0 * r * r * r);
    t = cbrt(1.0 + s + sqrt(s * (2.0 + s)));
    u = r * (1.0 + t + 1.0 / t);
    v = sqrt(u * u + e4 * q);
    w = E2 * (u + v - q) / (2.0 * v);
    k = sqrt(u + v + w * w) - w;
    d = k * rho / (k + E2);
    /* Half-angle form: well conditioned at the equator and the poles. */
    lat = 2.0 * atan2(z, d + hypot(d, z));

    /* Height by projection onto the normal: h = rho cos(lat) + z sin(lat)
     * - a sqrt(1 - e^2 sin^2 lat).  Its derivative with respect to lat
     * vanishes at the true latitude, so latitude rounding does not reach h
     * (Vermeille's own h = (k + e^2 - 1)/k sqrt(d^2 + z^2) cancels near
     * the surface). */
    sl = sin(lat);
    *h_m = rho * cos(lat) + z * sl - a * sqrt(1.0 - E2 * sl * sl);

    lon = atan2(y, x);
    if (lon <= -NADIR_PI) {
        lon = NADIR_PI; /* (-pi, pi]: y = -0 on the negative x axis */
    }
    *lat_rad = lat;
    *lon_rad = lon;
    return NADIR_OK;
}

/* Unit vectors of LVLH in ICRF, shared by the frame and its rate: z = -r^,
 * y = -h^ with h = r x v, x = y x z.  Returns the status, |r| and |h|. */
static nadir_status_t lvlh_axes(const double r[3], const double v[3],
                                double ax[3][3], double *rn, double *hn)
{
    double h[3], rr, vv, hh;
    int i;

    if (r == NULL || v == NULL || !nadir_body_finite(r, 3) || !nadir_body_finite(v, 3)) {
        return NADIR_EINVAL;
    }
    rr = nadir_vec3_norm(r);
    vv = nadir_vec3_norm(v);
    nadir_vec3_cross(r, v, h);
    hh = nadir_vec3_norm(h);
    if (!(rr > 0.0) || !(hh > NADIR_GEO_LVLH_MIN_SIN * rr * vv)) {
        return NADIR_ERANGE;
    }
    for (i = 0; i < 3; i++) {
        ax[2][i] = -r[i] / rr;
        ax[1][i] = -h[i] / hh;
    }
    /* X = Y x Z: unit to rounding since Y is orthogonal to r by
     * construction. */
    nadir_vec3_cross(ax[1], ax[2], ax[0]);
    *rn = rr;
    *hn = hh;
    return NADIR_OK;
}

nadir_status_t nadir_geo_icrf_to_lvlh(const double r_icrf_m[3],
                                      const double v_icrf_m_s[3],
                                      double icrf_to_lvlh[3][3])
{
    double ax[3][3], rn, hn;
    nadir_status_t st;
    int i, j;

    if (icrf_to_lvlh == NULL) {
        return NADIR_EINVAL;
    }
    st = lvlh_axes(r_icrf_m, v_icrf_m_s, ax, &rn, &hn);
    if (st != NADIR_OK) {
        return st;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            icrf_to_lvlh[i][j] = ax[i][j];
        }
    }
    return NADIR_OK;
}

nadir_status_t nadir_geo_lvlh_rate(const double r_icrf_m[3],
                                   const double v_icrf_m_s[3],
                                   const double a_icrf_m_s2[3],
                                   double w_icrf_rad_s[3],
                                   double w_lvlh_rad_s[3])
{
    double ax[3][3], rn, hn, an, wy, wz;
    nadir_status_t st;
    int i;

    if (a_icrf_m_s2 == NULL || w_icrf_rad_s == NULL || w_lvlh_rad_s == NULL ||
        !nadir_body_finite(a_icrf_m_s2, 3)) {
        return NADIR_EINVAL;
    }
    st = lvlh_axes(r_icrf_m, v_icrf_m_s, ax, &rn, &hn);
    if (st != NADIR_OK) {
        return st;
    }
    /* a . h^ = -a . Y.  The frame turns about h^ at |h|/r^2 (d(r^)/dt) and
     * about r^ at r (a.h^)/|h| (dh/dt = r x a turns h^); no component
     * along the in-plane axis X.  In LVLH axes h^ = -Y and r^ = -Z. */
    an = -nadir_vec3_dot(a_icrf_m_s2, ax[1]);
    wy = -hn / (rn * rn);
    wz = -rn * an / hn;
    if (!isfinite(wy + wz)) {
        return NADIR_ERANGE;    /* finite inputs so large the rate overflows */
    }
    for (i = 0; i < 3; i++) {
        w_icrf_rad_s[i] = wy * ax[1][i] + wz * ax[2][i];
    }
    w_lvlh_rad_s[0] = 0.0;
    w_lvlh_rad_s[1] = wy;
    w_lvlh_rad_s[2] = wz;
    return NADIR_OK;
}

nadir_status_t nadir_geo_itrs_to_topo(double lat_rad, double lon_rad,
                                      double itrs_to_topo[3][3])
{
    double sl, cl, so, co;

    if (itrs_to_topo == NULL || !isfinite(lat_rad) || !isfinite(lon_rad)) {
        return NADIR_EINVAL;
    }
    if (fabs(lat_rad) > 0.5 * NADIR_PI) {
        return NADIR_ERANGE;
    }
    sl = sin(lat_rad);
    cl = cos(lat_rad);
    so = sin(lon_rad);
    co = cos(lon_rad);
    /* Rows: east, north, up (the ellipsoid normal at geodetic latitude). */
    itrs_to_topo[0][0] = -so;
    itrs_to_topo[0][1] = co;
    itrs_to_topo[0][2] = 0.0;
    itrs_to_topo[1][0] = -sl * co;
    itrs_to_topo[1][1] = -sl * so;
    itrs_to_topo[1][2] = cl;
    itrs_to_topo[2][0] = cl * co;
    itrs_to_topo[2][1] = cl * so;
    itrs_to_topo[2][2] = sl;
    return NADIR_OK;
}

nadir_status_t nadir_geo_topo_site(double lat_rad, double lon_rad,
                                   double h_m, double r_site_itrs_m[3],
                                   double itrs_to_topo[3][3])
{
    double r[3];
    nadir_status_t st;

    if (r_site_itrs_m == NULL || itrs_to_topo == NULL) {
        return NADIR_EINVAL;
    }
    st = nadir_geo_geodetic_to_itrs(lat_rad, lon_rad, h_m, r);
    if (st != NADIR_OK) {
        return st;
    }
    /* Same inputs already validated: cannot fail now. */
    (void)nadir_geo_itrs_to_topo(lat_rad, lon_rad, itrs_to_topo);
    r_site_itrs_m[0] = r[0];
    r_site_itrs_m[1] = r[1];
    r_site_itrs_m[2] = r[2];
    return NADIR_OK;
}

void nadir_geo_icrf_to_topo(double icrf_to_itrs[3][3],
                            double itrs_to_topo[3][3],
                            double icrf_to_topo[3][3])
{
    nadir_mat3_mul(itrs_to_topo, icrf_to_itrs, icrf_to_topo);
}
