/*
 * test_geo.c - WGS84 geodesy and the LVLH / TOPO frames (nadir/geo.h).
 */
#include "nadir/geo.h"
#include "nadir/vecmath.h"

#include "fixtures.h"
#include "harness.h"

#include "data/geo/geo_ref.h"

#include <math.h>
#include <stdio.h>

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

/* max |M M^T - I| */
static double orth_err(double m[3][3])
{
    double e = 0.0;
    int i, j, k;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            double s = 0.0;
            for (k = 0; k < 3; k++) {
                s += m[i][k] * m[j][k];
            }
            s -= (i == j) ? 1.0 : 0.0;
            if (fabs(s) > e) {
                e = fabs(s);
            }
        }
    }
    return e;
}

static double det3(double m[3][3])
{
    double c[3];
    nadir_vec3_cross(m[0], m[1], c);
    return nadir_vec3_dot(c, m[2]);
}

static void fill3(double v[3], double x)
{
    v[0] = v[1] = v[2] = x;
}

static void fill33(double m[3][3], double x)
{
    int i;
    for (i = 0; i < 3; i++) {
        fill3(m[i], x);
    }
}

static int all33(double m[3][3], double x)
{
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (m[i][j] != x) {
                return 0;
            }
        }
    }
    return 1;
}

static void test_reference(void)
{
    size_t i;
    double emax_r = 0.0, emax_lat = 0.0, emax_lon = 0.0, emax_h = 0.0;
    int ok_fwd = 1, ok_inv = 1;

    for (i = 0; i < GEO_REF_N; i++) {
        const double *g = geo_ref[i];
        double r[3], lat, lon, h, er, el, eo, eh, rn;
        nadir_status_t s1, s2;

        s1 = nadir_geo_geodetic_to_itrs(g[0], g[1], g[2], r);
        s2 = nadir_geo_itrs_to_geodetic(&g[3], &lat, &lon, &h);
        if (s1 != NADIR_OK || s2 != NADIR_OK) {
            ok_fwd = ok_inv = 0;
            continue;
        }
        rn = nadir_vec3_norm(&g[3]);
        er = fx_dist3(r, &g[3]);
        /* Forward: a few ulp of |r|. */
        if (er > 8e-16 * rn) {
            ok_fwd = 0;
            printf("fwd row %lu: |dr| = %.3g m\n", (unsigned long)i, er);
        }
        el = fabs(lat - g[0]);
        eo = fabs(lon - g[1]);
        if (eo > PI) {
            eo = fabs(eo - 2.0 * PI); /* -180 deg given, +180 returned */
        }
        eo *= cos(g[0]) * rn; /* as a distance */
        eh = fabs(h - g[2]);
        /* Inverse: the ITRS rows are rounded to double, so the reference
         * itself is uncertain by ~1 ulp of |r|. */
        if (el * rn > 4e-15 * rn || eo > 4e-15 * rn || eh > 4e-15 * rn) {
            ok_inv = 0;
            printf("inv row %lu: dlat %.3g rad, dlon %.3g m, dh %.3g m\n",
                   (unsigned long)i, el, eo, eh);
        }
        if (er > emax_r) emax_r = er;
        if (el > emax_lat) emax_lat = el;
        if (eo > emax_lon) emax_lon = eo;
        if (eh > emax_h) emax_h = eh;
    }
    CHECK(ok_fwd);
    CHECK(ok_inv);
    printf("geo reference (%lu rows): max |dr| %.3g m, |dlat| %.3g rad, "
           "|dlon| %.3g m, |dh| %.3g m\n", (unsigned long)GEO_REF_N, emax_r,
           emax_lat, emax_lon, emax_h);
}

#define RT_NLAT 184
#define RT_NLON 7
#define RT_NH 12

static void test_round_trip(void)
{
    static const double hs[RT_NH] = {-10e3, -1.0, 0.0, 1e-3, 1.0, 1e3,
                                     400e3, 1000e3, 20200e3, 35786e3,
                                     40000e3, 1e8};
    static const double lons[RT_NLON] = {-PI, -2.0, -0.5, 0.0, 1e-9, 1.7,
                                         PI};
    double emax = 0.0, elat = 0.0, eh = 0.0;
    int i, j, k, ok = 1;

    for (i = 0; i < RT_NLAT; i++) {
        double lat;
        if (i < 181) {
            lat = (-90.0 + (double)i) * DEG;
        } else {
            /* Next to the poles and the equator. */
            static const double extra[3] = {1e-12, 89.999999 * DEG,
                                            -(90.0 * DEG - 1e-12)};
            lat = extra[i - 181];
        }
        for (j = 0; j < RT_NLON; j++) {
            for (k = 0; k < RT_NH; k++) {
                double r[3], r2[3], la, lo, h, d;
                if (nadir_geo_geodetic_to_itrs(lat, lons[j], hs[k], r) !=
                        NADIR_OK ||
                    nadir_geo_itrs_to_geodetic(r, &la, &lo, &h) != NADIR_OK ||
                    nadir_geo_geodetic_to_itrs(la, lo, h, r2) != NADIR_OK) {
                    ok = 0;
                    continue;
                }
                d = fx_dist3(r, r2);
                if (d > emax) emax = d;
                if (fabs(la - lat) > elat) elat = fabs(la - lat);
                if (fabs(h - hs[k]) > eh) eh = fabs(h - hs[k]);
            }
        }
    }
    CHECK(ok);
    /* Requirement 0.1 mm; asserted at three times the measured 4.0e-8 m,
     * 3.0e-8 m and 3.3e-16 rad (40 000 km: a few ulp of |r|). */
    CHECK(emax <= 1.2e-7);
    CHECK(eh <= 9e-8);
    CHECK(elat <= 1e-15);
    printf("geo round trip (%d points): max |dr| %.3g m, |dh| %.3g m, "
           "|dlat| %.3g rad\n", RT_NLAT * RT_NLON * RT_NH, emax, eh, elat);
}

static void test_special_points(void)
{
    double r[3], lat, lon, h;
    const double b = NADIR_WGS84_A_M * (1.0 - NADIR_WGS84_F);

    /* North pole, on the surface. */
    r[0] = 0.0;
    r[1] = 0.0;
    r[2] = b;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(lat, PI / 2.0, 0.0);
    CHECK_NEAR(lon, 0.0, 0.0);
    CHECK_NEAR(h, 0.0, 1e-9);
    /* On the polar axis, 200 km south of the centre. */
    r[2] = -200e3;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(lat, -PI / 2.0, 0.0);
    CHECK_NEAR(h, 200e3 - b, 1e-8);
    /* Equator, negative x axis: longitude is +pi, never -pi. */
    r[0] = -NADIR_WGS84_A_M;
    r[1] = -0.0;
    r[2] = 0.0;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(lat, 0.0, 0.0);
    CHECK_NEAR(lon, PI, 0.0);
    CHECK_NEAR(h, 0.0, 1e-9);
    /* Equatorial plane, |r| = 150 km (deep inside, outside the evolute). */
    r[0] = 150e3;
    r[1] = 0.0;
    r[2] = 0.0;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(lat, 0.0, 0.0);
    CHECK_NEAR(h, 150e3 - NADIR_WGS84_A_M, 1e-8);
    /* Smallest |r| accepted. */
    r[0] = NADIR_GEO_R_MIN_M * 0.6;
    r[1] = 0.0;
    r[2] = NADIR_GEO_R_MIN_M * 0.8;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK(isfinite(lat) && isfinite(h));
    /* Lowest height accepted, at the equator and at a pole. */
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.3, NADIR_GEO_H_MIN_M, r),
                 NADIR_OK);
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(h, NADIR_GEO_H_MIN_M, 1e-8);
    CHECK_NEAR(lon, 0.3, 1e-15);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(PI / 2.0, 0.0, NADIR_GEO_H_MIN_M,
                                            r), NADIR_OK);
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(r, &lat, &lon, &h), NADIR_OK);
    CHECK_NEAR(h, NADIR_GEO_H_MIN_M, 1e-8);
    CHECK_NEAR(lat, PI / 2.0, 0.0);
    /* Equator and pole on the surface: a and b. */
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.0, 0.0, r), NADIR_OK);
    CHECK_NEAR(r[0], NADIR_WGS84_A_M, 0.0);
    CHECK_NEAR(r[1], 0.0, 0.0);
    CHECK_NEAR(r[2], 0.0, 0.0);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(-PI / 2.0, 0.0, 0.0, r),
                 NADIR_OK);
    CHECK_NEAR(r[2], -b, 1e-9);
}

static void test_geodetic_errors(void)
{
    double r[3], lat = 7.0, lon = 7.0, h = 7.0;
    double bad[3];
    const double nan = NAN;

    fill3(r, 7.0);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.0, 0.0, NULL),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(nan, 0.0, 0.0, r), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, INFINITY, 0.0, r),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.0, -INFINITY, r),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(PI / 2.0 + 1e-15, 0.0, 0.0, r),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(-2.0, 0.0, 0.0, r), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.0,
                                            NADIR_GEO_H_MIN_M - 1.0, r),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(0.0, 0.0,
                                            NADIR_GEO_R_MAX_M * 1.5, r),
                 NADIR_ERANGE);
    CHECK(r[0] == 7.0 && r[1] == 7.0 && r[2] == 7.0);

    bad[0] = 7e6;
    bad[1] = 0.0;
    bad[2] = 0.0;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(NULL, &lat, &lon, &h),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, NULL, &lon, &h),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, NULL, &h),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, NULL),
                 NADIR_EINVAL);
    bad[1] = nan;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, &h),
                 NADIR_EINVAL);
    bad[1] = 0.0;
    bad[2] = INFINITY;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, &h),
                 NADIR_EINVAL);
    bad[0] = 0.0;
    bad[2] = 0.0;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, &h),
                 NADIR_ERANGE);
    bad[0] = NADIR_GEO_R_MIN_M * 0.999;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, &h),
                 NADIR_ERANGE);
    bad[0] = 0.0;
    bad[2] = -NADIR_GEO_R_MAX_M * 1.001;
    CHECK_EQ_INT(nadir_geo_itrs_to_geodetic(bad, &lat, &lon, &h),
                 NADIR_ERANGE);
    CHECK(lat == 7.0 && lon == 7.0 && h == 7.0);
}

/* A generic, eccentric, inclined state. */
static const double R0[3] = {-4.1e6, 5.2e6, 1.9e6};
static const double V0[3] = {-4.9e3, -2.1e3, 5.6e3};

static void test_lvlh_definition(void)
{
    double m[3][3], rhat[3], zv[3], c[3], n;
    int i;

    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, V0, m), NADIR_OK);
    n = nadir_vec3_norm(R0);
    for (i = 0; i < 3; i++) {
        rhat[i] = R0[i] / n;
    }
    /* Z = -r^ */
    for (i = 0; i < 3; i++) {
        CHECK_NEAR(m[2][i], -rhat[i], 1e-16);
    }
    /* Y = Z x v / |Z x v| */
    nadir_vec3_cross(m[2], V0, zv);
    n = nadir_vec3_norm(zv);
    for (i = 0; i < 3; i++) {
        CHECK_NEAR(m[1][i], zv[i] / n, 1e-16);
    }
    /* X = Y x Z */
    nadir_vec3_cross(m[1], m[2], c);
    for (i = 0; i < 3; i++) {
        CHECK_NEAR(m[0][i], c[i], 1e-16);
    }
    CHECK(orth_err(m) < 4e-16);
    CHECK_NEAR(det3(m), 1.0, 4e-16);
    /* v has no Y component and a positive X component. */
    nadir_mat3_mul_vec(m, V0, c);
    CHECK_NEAR(c[1], 0.0, 1e-12);
    CHECK(c[0] > 0.0);
    /* r maps to (0, 0, -|r|). */
    nadir_mat3_mul_vec(m, R0, c);
    CHECK_NEAR(c[0], 0.0, 1e-8);
    CHECK_NEAR(c[1], 0.0, 1e-8);
    CHECK_NEAR(c[2], -nadir_vec3_norm(R0), 1e-8);

    /* Circular equatorial prograde orbit: X along v, Y = -z, Z = -x. */
    {
        const double r[3] = {7e6, 0.0, 0.0};
        const double v[3] = {0.0, 7.5e3, 0.0};
        CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(r, v, m), NADIR_OK);
        CHECK_NEAR(m[0][1], 1.0, 0.0);
        CHECK_NEAR(m[1][2], -1.0, 0.0);
        CHECK_NEAR(m[2][0], -1.0, 0.0);
    }
}

static void test_lvlh_errors(void)
{
    double m[3][3], w1[3], w2[3];
    const double zero[3] = {0.0, 0.0, 0.0};
    const double par[3] = {-8.2e6, 10.4e6, 3.8e6}; /* 2 R0 */
    double nanv[3] = {1.0, 2.0, 3.0};
    const double a[3] = {0.0, 0.0, 0.0};
    double near_par[3];

    nanv[1] = NAN;
    fill33(m, 7.0);
    fill3(w1, 7.0);
    fill3(w2, 7.0);
    near_par[0] = par[0];
    near_par[1] = par[1];
    near_par[2] = par[2] * (1.0 + 1e-11);

    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(NULL, V0, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, NULL, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, V0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(nanv, V0, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, nanv, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(zero, V0, m), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, zero, m), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, par, m), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, near_par, m), NADIR_ERANGE);
    CHECK(all33(m, 7.0));

    CHECK_EQ_INT(nadir_geo_lvlh_rate(NULL, V0, a, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, NULL, a, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, V0, NULL, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, V0, a, NULL, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, V0, a, w1, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(nanv, V0, a, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, nanv, a, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, V0, nanv, w1, w2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(zero, V0, a, w1, w2), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, zero, a, w1, w2), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, par, a, w1, w2), NADIR_ERANGE);
    CHECK(w1[0] == 7.0 && w1[1] == 7.0 && w1[2] == 7.0);
    CHECK(w2[0] == 7.0 && w2[1] == 7.0 && w2[2] == 7.0);
}

/* State at time t under a constant acceleration c (exact). */
static void const_acc_state(double t, const double c[3], double r[3],
                            double v[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        r[i] = R0[i] + V0[i] * t + 0.5 * c[i] * t * t;
        v[i] = V0[i] + c[i] * t;
    }
}

static void test_lvlh_rate(void)
{
    /* Large out-of-plane and in-plane parts, so both terms matter. */
    const double c[3] = {3.0, -7.0, 11.0};
    const double dt = 0.05;
    double mp[3][3], mm[3][3], m[3][3], r[3], v[3], wi[3], wl[3], t[3];
    double err = 0.0, scale;
    int i, j, k;

    const_acc_state(dt, c, r, v);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(r, v, mp), NADIR_OK);
    const_acc_state(-dt, c, r, v);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(r, v, mm), NADIR_OK);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(R0, V0, m), NADIR_OK);
    CHECK_EQ_INT(nadir_geo_lvlh_rate(R0, V0, c, wi, wl), NADIR_OK);
    /* dM/dt = -S(w_lvlh) M; -S(w) = (dM/dt) M^T by central differences. */
    scale = nadir_vec3_norm(wl);
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            double s = 0.0, want;
            for (k = 0; k < 3; k++) {
                s += (mp[i][k] - mm[i][k]) / (2.0 * dt) * m[j][k];
            }
            /* -S(w)[i][j]: S = [[0,-w2,w1],[w2,0,-w0],[-w1,w0,0]] */
            if (i == j) {
                want = 0.0;
            } else if (i == 0 && j == 1) {
                want = wl[2];
            } else if (i == 1 && j == 0) {
                want = -wl[2];
            } else if (i == 0 && j == 2) {
                want = -wl[1];
            } else if (i == 2 && j == 0) {
                want = wl[1];
            } else if (i == 1 && j == 2) {
                want = wl[0];
            } else {
                want = -wl[0];
            }
            if (fabs(s - want) > err) {
                err = fabs(s - want);
            }
        }
    }
    /* Central differences: truncation O(dt^2 w^2) relative; three times the
     * measured 2.3e-9 of |w|. */
    CHECK(err <= 7e-9 * scale);
    printf("lvlh rate vs finite differences: max err %.3g rad/s "
           "(|w| %.3g rad/s)\n", err, scale);
    CHECK_NEAR(wl[0], 0.0, 0.0);
    CHECK(fabs(wl[2]) > 1e-6 * scale); /* the out-of-plane term is live */
    /* w_icrf = M^T w_lvlh */
    nadir_mat3_tmul_vec(m, wl, t);
    for (i = 0; i < 3; i++) {
        CHECK_NEAR(wi[i], t[i], 1e-18);
    }

    /* Circular Keplerian orbit: w_lvlh = (0, -n, 0). */
    {
        const double mu = 3.986004418e14;
        const double rr = 7.0e6;
        const double vc = sqrt(mu / rr);
        const double r1[3] = {0.0, 0.0, rr};
        const double v1[3] = {vc, 0.0, 0.0};
        const double a1[3] = {0.0, 0.0, -mu / (rr * rr)};
        const double n = sqrt(mu / (rr * rr * rr));
        CHECK_EQ_INT(nadir_geo_lvlh_rate(r1, v1, a1, wi, wl), NADIR_OK);
        CHECK_NEAR(wl[0], 0.0, 0.0);
        CHECK_REL(wl[1], -n, 1e-15);
        CHECK_NEAR(wl[2], 0.0, 0.0);
        /* ICRF: h = r x v along +y, w = n h^. */
        CHECK_NEAR(wi[0], 0.0, 0.0);
        CHECK_REL(wi[1], n, 1e-15);
        CHECK_NEAR(wi[2], 0.0, 0.0);
    }
}

static void test_topo(void)
{
    static const double lats[6] = {-PI / 2.0, -0.7, 0.0, 0.3, 1.2, PI / 2.0};
    static const double lons[4] = {-3.0, 0.0, 0.9, PI};
    int i, j, k;

    for (i = 0; i < 6; i++) {
        for (j = 0; j < 4; j++) {
            double m[3][3], rs[3], m2[3][3], r1[3], r2[3], d[3], n;
            const double la = lats[i], lo = lons[j], h = 1234.5;
            CHECK_EQ_INT(nadir_geo_itrs_to_topo(la, lo, m), NADIR_OK);
            CHECK(orth_err(m) < 4e-16);
            CHECK_NEAR(det3(m), 1.0, 4e-16);
            /* Zenith = the ellipsoid normal: r(h + 1000) - r(h). */
            CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la, lo, h, r1), NADIR_OK);
            CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la, lo, h + 1000.0, r2),
                         NADIR_OK);
            nadir_vec3_axpy(r2, -1.0, r1, d);
            for (k = 0; k < 3; k++) {
                CHECK_NEAR(m[2][k], d[k] / 1000.0, 1e-12);
            }
            /* East = (-sin lon, cos lon, 0) (and d r / d lon off the
             * poles), north = Z x East. */
            CHECK_NEAR(m[0][0], -sin(lo), 1e-16);
            CHECK_NEAR(m[0][1], cos(lo), 1e-16);
            CHECK_NEAR(m[0][2], 0.0, 0.0);
            nadir_vec3_cross(m[2], m[0], d);
            for (k = 0; k < 3; k++) {
                CHECK_NEAR(m[1][k], d[k], 4e-16);
            }
            if (fabs(la) < 1.5) {
                /* North is d r / d lat, up to scale. */
                CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la + 1e-7, lo, h, r2),
                             NADIR_OK);
                CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la - 1e-7, lo, h, r1),
                             NADIR_OK);
                nadir_vec3_axpy(r2, -1.0, r1, d);
                n = nadir_vec3_norm(d);
                for (k = 0; k < 3; k++) {
                    CHECK_NEAR(m[1][k], d[k] / n, 1e-8);
                }
            }
            /* The site and a point 1 km above it. */
            CHECK_EQ_INT(nadir_geo_topo_site(la, lo, h, rs, m2), NADIR_OK);
            CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la, lo, h, r1), NADIR_OK);
            CHECK(rs[0] == r1[0] && rs[1] == r1[1] && rs[2] == r1[2]);
            CHECK(m2[0][0] == m[0][0] && m2[2][2] == m[2][2]);
            CHECK_EQ_INT(nadir_geo_geodetic_to_itrs(la, lo, h + 1000.0, r2),
                         NADIR_OK);
            nadir_vec3_axpy(r2, -1.0, rs, d);
            nadir_mat3_mul_vec(m2, d, r1);
            CHECK_NEAR(r1[0], 0.0, 1e-9);
            CHECK_NEAR(r1[1], 0.0, 1e-9);
            CHECK_NEAR(r1[2], 1000.0, 1e-9);
        }
    }

    /* Composition with an ICRF -> ITRS rotation (here R3(theta)). */
    {
        const double th = 0.81;
        double c2i[3][3] = {{0}}, t[3][3], ct[3][3], v[3] = {1.0, -2.0, 0.5};
        double a[3], b[3], c[3];
        c2i[0][0] = cos(th);
        c2i[0][1] = sin(th);
        c2i[1][0] = -sin(th);
        c2i[1][1] = cos(th);
        c2i[2][2] = 1.0;
        CHECK_EQ_INT(nadir_geo_itrs_to_topo(0.4, -1.1, t), NADIR_OK);
        nadir_geo_icrf_to_topo(c2i, t, ct);
        nadir_mat3_mul_vec(c2i, v, a);
        nadir_mat3_mul_vec(t, a, b);
        nadir_mat3_mul_vec(ct, v, c);
        for (k = 0; k < 3; k++) {
            CHECK_NEAR(c[k], b[k], 1e-15);
        }
        /* Output may alias an input. */
        nadir_geo_icrf_to_topo(c2i, t, t);
        CHECK(t[0][0] == ct[0][0] && t[1][2] == ct[1][2] &&
              t[2][1] == ct[2][1]);
    }
}

static void test_topo_errors(void)
{
    double m[3][3], r[3];

    fill33(m, 7.0);
    fill3(r, 7.0);
    CHECK_EQ_INT(nadir_geo_itrs_to_topo(0.0, 0.0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_topo(NAN, 0.0, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_topo(0.0, INFINITY, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_itrs_to_topo(1.6, 0.0, m), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_itrs_to_topo(-1.6, 0.0, m), NADIR_ERANGE);
    CHECK(all33(m, 7.0));
    CHECK_EQ_INT(nadir_geo_topo_site(0.0, 0.0, 0.0, NULL, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_topo_site(0.0, 0.0, 0.0, r, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_topo_site(NAN, 0.0, 0.0, r, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_topo_site(0.0, 0.0, NAN, r, m), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_geo_topo_site(2.0, 0.0, 0.0, r, m), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_geo_topo_site(0.0, 0.0, -7e6, r, m), NADIR_ERANGE);
    CHECK(all33(m, 7.0));
    CHECK(r[0] == 7.0 && r[1] == 7.0 && r[2] == 7.0);
}

int main(void)
{
    test_reference();
    test_round_trip();
    test_special_points();
    test_geodetic_errors();
    test_lvlh_definition();
    test_lvlh_errors();
    test_lvlh_rate();
    test_topo();
    test_topo_errors();
    return HARNESS_DONE();
}
