/*
 * test_ephem.c - Sun and Moon ephemerides against JPL DE421, the IAU Moon
 * orientation model, the shadow function and the solar flux.
 *
 * Reference values: tests/data/ephem/de421_ref.h, made by
 * tests/data/ephem/make_ref.py (DE421 via jplephem; the IAU Moon model and
 * the disc-overlap areas evaluated independently in Python).
 */
#include "nadir/ephem.h"
#include "nadir/vecmath.h"

#include "fixtures.h"
#include "harness.h"

#include <math.h>
#include <stdio.h>
#include <time.h>

#include "data/ephem/de421_ref.h"

#define PI 3.14159265358979323846
#define RAD_TO_DEG (180.0 / PI)
#define SENTINEL 12345.0

/* Documented accuracy (include/nadir/ephem.h), measured 2000-2035. */
#define SUN_TARGET_M 100.0e3      /* required */
#define MOON_TARGET_M 20.0e3      /* required */
#define SUN_DOC_M 60.0e3          /* what the series gives */
#define MOON_DOC_M 7.5e3
#define SUN_V_DOC_M_S 0.02
#define MOON_V_DOC_M_S 0.035
/* 60 s hold and linear extrapolation (documented in ephem.h) */
#define HOLD_S 60.0
#define MOON_HOLD_M 66.2e3
#define SUN_HOLD_M 1820.0e3
#define MOON_EXTRAP_M 5.7
#define SUN_EXTRAP_M 11.2

static void fill3(double v[3])
{
    v[0] = SENTINEL;
    v[1] = SENTINEL;
    v[2] = SENTINEL;
}

static int is_sentinel3(const double v[3])
{
    return v[0] == SENTINEL && v[1] == SENTINEL && v[2] == SENTINEL;
}

static void test_accuracy(void)
{
    double max_sun = 0.0, max_moon = 0.0, max_vs = 0.0, max_vm = 0.0;
    int i;
    for (i = 0; i < EPH_NREF; i++) {
        const double *ref = EPH_REF[i];
        double rs[3], vs[3], rm[3], vm[3];
        nadir_status_t st = nadir_ephem_sun_moon(ref[0], ref[1], rs, vs, rm, vm);
        CHECK_EQ_INT(st, NADIR_OK);
        max_sun = fmax(max_sun, fx_dist3(rs, ref + 2));
        max_vs = fmax(max_vs, fx_dist3(vs, ref + 5));
        max_moon = fmax(max_moon, fx_dist3(rm, ref + 8));
        max_vm = fmax(max_vm, fx_dist3(vm, ref + 11));
    }
    printf("ephem vs DE421 (%d epochs 2000-2035): Sun %.1f km %.4f m/s, "
           "Moon %.2f km %.4f m/s\n", EPH_NREF, max_sun / 1e3, max_vs,
           max_moon / 1e3, max_vm);
    CHECK(max_sun <= SUN_TARGET_M);
    CHECK(max_moon <= MOON_TARGET_M);
    CHECK(max_sun <= SUN_DOC_M);
    CHECK(max_moon <= MOON_DOC_M);
    CHECK(max_vs <= SUN_V_DOC_M_S);
    CHECK(max_vm <= MOON_V_DOC_M_S);
}

static void test_consistency(void)
{
    const double *ref = EPH_REF[EPH_NREF / 2];
    double rs[3], vs[3], rm[3], vm[3], r1[3], v1[3], r2[3];
    double a[3], b[3], va[3], vb[3], fd[3];
    const double h_day = 10.0 / 86400.0;
    int k;

    /* the single-body calls give the same numbers as the combined one */
    CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1], rs, vs, rm, vm), NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_sun(ref[0], ref[1], r1, v1), NADIR_OK);
    for (k = 0; k < 3; k++) {
        CHECK(r1[k] == rs[k] && v1[k] == vs[k]);
    }
    CHECK_EQ_INT(nadir_ephem_moon(ref[0], ref[1], r1, v1), NADIR_OK);
    for (k = 0; k < 3; k++) {
        CHECK(r1[k] == rm[k] && v1[k] == vm[k]);
    }
    /* velocity outputs are optional */
    CHECK_EQ_INT(nadir_ephem_moon(ref[0], ref[1], r2, NULL), NADIR_OK);
    CHECK(fx_dist3(r2, rm) == 0.0);
    CHECK_EQ_INT(nadir_ephem_sun(ref[0], ref[1], r2, NULL), NADIR_OK);
    CHECK(fx_dist3(r2, rs) == 0.0);
    CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1], r2, NULL, r1, NULL),
                 NADIR_OK);
    CHECK(fx_dist3(r2, rs) == 0.0 && fx_dist3(r1, rm) == 0.0);

    /* the split of the Julian Date does not matter (beyond rounding) */
    CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0] + ref[1], 0.0, r1, NULL, r2, NULL),
                 NADIR_OK);
    CHECK_NEAR(fx_dist3(r1, rs), 0.0, 1e-3 * 30.0e3);  /* < 1 us of motion */
    CHECK_NEAR(fx_dist3(r2, rm), 0.0, 1e-3 * 1.1e3);

    /* the returned velocity is the derivative of the position */
    CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1] + h_day, a, NULL, b, NULL),
                 NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1] - h_day, va, NULL, vb, NULL),
                 NADIR_OK);
    nadir_vec3_axpy(a, -1.0, va, fd);
    nadir_vec3_scale(fd, 1.0 / 20.0, fd);
    CHECK_NEAR(fx_dist3(fd, vs), 0.0, 1e-4);
    nadir_vec3_axpy(b, -1.0, vb, fd);
    nadir_vec3_scale(fd, 1.0 / 20.0, fd);
    /* the turn of the ecliptic left out of the lunar velocity: < 1e-4 m/s */
    CHECK_NEAR(fx_dist3(fd, vm), 0.0, 1e-4);
}

static void test_hold_extrapolate(void)
{
    double hold_s = 0.0, hold_m = 0.0, ext_s = 0.0, ext_m = 0.0;
    int i;
    for (i = 0; i < EPH_NREF; i++) {
        const double *ref = EPH_REF[i];
        double rs[3], vs[3], rm[3], vm[3], rs2[3], rm2[3], p[3];
        CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1], rs, vs, rm, vm),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_ephem_sun_moon(ref[0], ref[1] + HOLD_S / 86400.0,
                                          rs2, NULL, rm2, NULL), NADIR_OK);
        hold_s = fmax(hold_s, fx_dist3(rs, rs2));
        hold_m = fmax(hold_m, fx_dist3(rm, rm2));
        nadir_vec3_axpy(rs, HOLD_S, vs, p);
        ext_s = fmax(ext_s, fx_dist3(p, rs2));
        nadir_vec3_axpy(rm, HOLD_S, vm, p);
        ext_m = fmax(ext_m, fx_dist3(p, rm2));
    }
    printf("ephem 60 s: held Sun %.1f km Moon %.2f km; extrapolated Sun %.2f m "
           "Moon %.2f m\n", hold_s / 1e3, hold_m / 1e3, ext_s, ext_m);
    CHECK(hold_s <= SUN_HOLD_M);
    CHECK(hold_m <= MOON_HOLD_M);
    CHECK(ext_s <= SUN_EXTRAP_M);
    CHECK(ext_m <= MOON_EXTRAP_M);
}

static void test_timing(void)
{
    /* informative only: the cost documented in ephem.h */
    enum { NRUN = 2000 };
    double rs[3], vs[3], rm[3], vm[3], acc = 0.0;
    clock_t t0, t1;
    int i;
    t0 = clock();
    for (i = 0; i < NRUN; i++) {
        (void)nadir_ephem_sun_moon(2458849.5, (double)i * 1e-3, rs, vs, rm, vm);
        acc += rs[0] + rm[0];
    }
    t1 = clock();
    printf("ephem sun+moon with velocities: %.2f us per call (%g)\n",
           (double)(t1 - t0) / CLOCKS_PER_SEC / NRUN * 1e6, acc > 0.0 ? 1.0 : 0.0);
}

static void check_orthonormal(double m[3][3])
{
    double p[3][3], t[3][3], det;
    int i, j;
    nadir_mat3_transpose(m, t);
    nadir_mat3_mul(m, t, p);
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            CHECK_NEAR(p[i][j], i == j ? 1.0 : 0.0, 1e-15);
        }
    }
    det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
          m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
          m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    CHECK_NEAR(det, 1.0, 1e-15);
}

static void test_moon_orientation(void)
{
    double m[3][3], w[3], ra, dec, wdeg, max_lon = 0.0, max_lat = 0.0;
    int i, j, k;

    /* pole and prime meridian at J2000.0, E-terms included */
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2451545.0, 0.0, m, w), NADIR_OK);
    ra = atan2(m[2][1], m[2][0]) * RAD_TO_DEG;
    if (ra < 0.0) {
        ra += 360.0;
    }
    dec = asin(m[2][2]) * RAD_TO_DEG;
    wdeg = atan2(m[0][2], m[1][2]) * RAD_TO_DEG;
    if (wdeg < 0.0) {
        wdeg += 360.0;
    }
    CHECK_NEAR(ra, EPH_MOON_J2000_DEG[0], 1e-10);
    CHECK_NEAR(dec, EPH_MOON_J2000_DEG[1], 1e-10);
    CHECK_NEAR(wdeg, EPH_MOON_J2000_DEG[2], 1e-10);
    /* the constant part of the model alone is 269.9949, 66.5392: the
     * E-terms move the pole by ~3.1 deg in RA and ~0.9 deg in Dec */
    CHECK(fabs(ra - 269.9949) > 3.0 && fabs(ra - 269.9949) < 3.2);
    CHECK(fabs(dec - 66.5392) > 0.85 && fabs(dec - 66.5392) < 0.95);

    /* the matrix and the angular velocity at several epochs */
    for (i = 0; i < EPH_NORIENT; i++) {
        const double *ref = EPH_ORIENT[i];
        CHECK_EQ_INT(nadir_ephem_moon_orientation(2451545.0, ref[0], m, w),
                     NADIR_OK);
        for (j = 0; j < 3; j++) {
            for (k = 0; k < 3; k++) {
                CHECK_NEAR(m[j][k], ref[1 + 3 * j + k], 1e-12);
            }
            /* 4e-9 of |w|: the floor of the reference's differences, set by
             * the rounding of the angles (~4e-13 rad at 2035) over 240 s */
            CHECK_NEAR(w[j], ref[10 + j], 1e-14);
        }
        check_orthonormal(m);
        /* ~ 2 pi / 27.3 days */
        CHECK_REL(nadir_vec3_norm(w), 2.0 * PI / (27.321661 * 86400.0), 2e-3);
    }

    /* angular velocity optional */
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2451545.0, 100.0, m, NULL),
                 NADIR_OK);

    /* the sub-Earth point stays within the optical librations */
    for (i = 0; i < EPH_NREF; i++) {
        double rm[3], e_selc[3], lon, lat;
        CHECK_EQ_INT(nadir_ephem_moon(EPH_REF[i][0], EPH_REF[i][1], rm, NULL),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_ephem_moon_orientation(EPH_REF[i][0], EPH_REF[i][1],
                                                  m, NULL), NADIR_OK);
        nadir_vec3_scale(rm, -1.0, rm);
        nadir_mat3_mul_vec(m, rm, e_selc);
        lon = atan2(e_selc[1], e_selc[0]) * RAD_TO_DEG;
        lat = asin(e_selc[2] / nadir_vec3_norm(e_selc)) * RAD_TO_DEG;
        max_lon = fmax(max_lon, fabs(lon));
        max_lat = fmax(max_lat, fabs(lat));
        check_orthonormal(m);
    }
    printf("ephem sub-Earth point 2000-2035: |lon| <= %.2f deg, |lat| <= %.2f deg\n",
           max_lon, max_lat);
    CHECK(max_lon < 10.0);
    CHECK(max_lat < 10.0);
    /* and the librations are really there (the frame is not Earth-locked) */
    CHECK(max_lon > 5.0 && max_lat > 5.0);
}

static void test_moon_rate_fd(void)
{
    /* dM/dt = -S(M w_icrf) M, checked with the library's own matrices:
     * central differences over h and 2h, Richardson-combined */
    double m0[3][3], mp[3][3], mm[3][3], mp2[3][3], mm2[3][3], w[3], wb[3];
    const double h_day = 1.0 / 2048.0;  /* exact in binary: 42.19 s */
    const double h_s = h_day * 86400.0;
    int j, k;
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2457000.5, 0.25, m0, w), NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2457000.5, 0.25 + h_day,
                                              mp, NULL), NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2457000.5, 0.25 - h_day,
                                              mm, NULL), NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2457000.5,
                                              0.25 + 2.0 * h_day,
                                              mp2, NULL), NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2457000.5,
                                              0.25 - 2.0 * h_day,
                                              mm2, NULL), NADIR_OK);
    nadir_mat3_mul_vec(m0, w, wb);
    for (j = 0; j < 3; j++) {
        for (k = 0; k < 3; k++) {
            double d1 = (mp[j][k] - mm[j][k]) / (2.0 * h_s);
            double d2 = (mp2[j][k] - mm2[j][k]) / (4.0 * h_s);
            double md = (4.0 * d1 - d2) / 3.0;
            /* (-S(wb) M)[j][k] = -(wb x M column k)[j] */
            double col[3], cr[3];
            col[0] = m0[0][k];
            col[1] = m0[1][k];
            col[2] = m0[2][k];
            nadir_vec3_cross(wb, col, cr);
            /* floor: the angle W = 13.18 deg/day x d is rounded to
             * ~2.5e-13 rad at d = 5456 days; over 2h that is ~3e-15 rad/s
             * (4e-9 of |w|) */
            CHECK_NEAR(md, -cr[j], 1e-14);
        }
    }
}

static void test_shadow(void)
{
    int i;
    for (i = 0; i < EPH_NSHADOW; i++) {
        const double *c = EPH_SHADOW[i];
        double il = -1.0;
        nadir_status_t st = nadir_ephem_shadow(c, c + 3, c[6] > 0.5 ? c + 7 : NULL,
                                               &il);
        CHECK_EQ_INT(st, NADIR_OK);
        CHECK_NEAR(il, c[10], 1e-9);
    }
    /* full Sun, umbra, and a penumbra point are all in the table; check the
     * classification explicitly too */
    CHECK(EPH_SHADOW[0][10] == 1.0 && EPH_SHADOW[2][10] == 0.0);
    CHECK(EPH_SHADOW[5][10] > 0.4 && EPH_SHADOW[5][10] < 0.6);

    /* with the real Sun: a point behind the Earth is dark, one in front lit */
    {
        double rs[3], u[3], sat[3], il;
        CHECK_EQ_INT(nadir_ephem_sun(2460000.5, 0.0, rs, NULL), NADIR_OK);
        nadir_vec3_scale(rs, 1.0 / nadir_vec3_norm(rs), u);
        nadir_vec3_scale(u, -7.0e6, sat);
        CHECK_EQ_INT(nadir_ephem_shadow(sat, rs, NULL, &il), NADIR_OK);
        CHECK(il == 0.0);
        nadir_vec3_scale(u, 7.0e6, sat);
        CHECK_EQ_INT(nadir_ephem_shadow(sat, rs, NULL, &il), NADIR_OK);
        CHECK(il == 1.0);
    }
}

static void test_flux(void)
{
    double r[3] = {0.0, 0.0, 0.0};
    double s[3] = {NADIR_EPHEM_AU_M, 0.0, 0.0};
    double f = 0.0;
    CHECK_EQ_INT(nadir_ephem_solar_flux(r, s, &f), NADIR_OK);
    CHECK_NEAR(f, 1361.0, 1e-9);
    r[0] = 0.5 * NADIR_EPHEM_AU_M;
    CHECK_EQ_INT(nadir_ephem_solar_flux(r, s, &f), NADIR_OK);
    CHECK_NEAR(f, 4.0 * 1361.0, 1e-8);
    r[0] = -NADIR_EPHEM_AU_M;
    CHECK_EQ_INT(nadir_ephem_solar_flux(r, s, &f), NADIR_OK);
    CHECK_NEAR(f, 1361.0 / 4.0, 1e-10);
}

static void test_errors_time(void)
{
    double r[3], v[3], r2[3], v2[3], m[3][3], w[3];
    const double nan = (double)NAN;
    const double inf = (double)INFINITY;
    const double t1[6] = {NADIR_EPHEM_JD_MIN - 1e-3, NADIR_EPHEM_JD_MAX + 1e-3,
                          2415020.0, 2469807.5, 2451545.0, 2451545.0};
    const double t2[6] = {0.0, 0.0, 0.0, 1e-3, -36526.0, 18263.0};
    int i;

    fill3(r);
    fill3(v);
    fill3(r2);
    fill3(v2);
    m[0][0] = SENTINEL;
    fill3(w);

    /* NULL outputs */
    CHECK_EQ_INT(nadir_ephem_moon(2451545.0, 0.0, NULL, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun(2451545.0, 0.0, NULL, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun_moon(2451545.0, 0.0, NULL, v, r2, v2),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun_moon(2451545.0, 0.0, r, v, NULL, v2),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2451545.0, 0.0, NULL, w),
                 NADIR_EINVAL);
    CHECK(is_sentinel3(r) && is_sentinel3(v) && is_sentinel3(r2) &&
          is_sentinel3(v2) && is_sentinel3(w));

    /* non-finite times */
    CHECK_EQ_INT(nadir_ephem_moon(nan, 0.0, r, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_moon(2451545.0, inf, r, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun(nan, 0.0, r, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun(2451545.0, -inf, r, v), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun_moon(inf, 0.0, r, v, r2, v2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_sun_moon(2451545.0, nan, r, v, r2, v2),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(nan, 0.0, m, w), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_moon_orientation(2451545.0, inf, m, w),
                 NADIR_EINVAL);
    /* inf - inf: both parts infinite */
    CHECK_EQ_INT(nadir_ephem_moon(inf, -inf, r, v), NADIR_EINVAL);

    /* out of the accepted range, on either side, however split */
    for (i = 0; i < 6; i++) {
        CHECK_EQ_INT(nadir_ephem_moon(t1[i], t2[i], r, v), NADIR_ERANGE);
        CHECK_EQ_INT(nadir_ephem_sun(t1[i], t2[i], r, v), NADIR_ERANGE);
        CHECK_EQ_INT(nadir_ephem_sun_moon(t1[i], t2[i], r, v, r2, v2),
                     NADIR_ERANGE);
        CHECK_EQ_INT(nadir_ephem_moon_orientation(t1[i], t2[i], m, w),
                     NADIR_ERANGE);
    }
    CHECK(is_sentinel3(r) && is_sentinel3(v) && is_sentinel3(r2) &&
          is_sentinel3(v2) && is_sentinel3(w) && m[0][0] == SENTINEL);

    /* the ends of the range are accepted */
    CHECK_EQ_INT(nadir_ephem_sun_moon(NADIR_EPHEM_JD_MIN, 0.0, r, v, r2, v2),
                 NADIR_OK);
    CHECK_EQ_INT(nadir_ephem_sun_moon(NADIR_EPHEM_JD_MAX, 0.0, r, v, r2, v2),
                 NADIR_OK);
}

static void test_errors_shadow_flux(void)
{
    const double nan = (double)NAN;
    double sat[3] = {7.0e6, 0.0, 0.0};
    double sun[3] = {NADIR_EPHEM_AU_M, 0.0, 0.0};
    double moon[3] = {3.844e8, 0.0, 0.0};
    double bad[3];
    double il = SENTINEL, f = SENTINEL;
    int k;

    CHECK_EQ_INT(nadir_ephem_shadow(NULL, sun, NULL, &il), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_shadow(sat, NULL, NULL, &il), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_shadow(sat, sun, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_solar_flux(NULL, sun, &f), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_solar_flux(sat, NULL, &f), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_ephem_solar_flux(sat, sun, NULL), NADIR_EINVAL);
    for (k = 0; k < 3; k++) {
        bad[0] = sat[0];
        bad[1] = sat[1];
        bad[2] = sat[2];
        bad[k] = nan;
        CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_ephem_shadow(sun, bad, NULL, &il), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_ephem_shadow(sat, sun, bad, &il), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_ephem_solar_flux(bad, sun, &f), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_ephem_solar_flux(sat, bad, &f), NADIR_EINVAL);
        bad[k] = (double)INFINITY;
        CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_ephem_solar_flux(sat, bad, &f), NADIR_EINVAL);
    }
    /* inside the Earth, the Sun, the Moon */
    bad[0] = 6.0e6;
    bad[1] = 0.0;
    bad[2] = 0.0;
    CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_ERANGE);
    bad[0] = 0.0;
    CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_ERANGE);
    bad[0] = NADIR_EPHEM_AU_M - 1.0e8;
    CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_ephem_solar_flux(bad, sun, &f), NADIR_ERANGE);
    bad[0] = 3.844e8 + 1.0e6;
    CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, moon, &il), NADIR_ERANGE);
    CHECK(il == SENTINEL && f == SENTINEL);
    /* the same point is fine when the Moon is not considered */
    CHECK_EQ_INT(nadir_ephem_shadow(bad, sun, NULL, &il), NADIR_OK);
    CHECK(il == 1.0);
}

int main(void)
{
    test_accuracy();
    test_consistency();
    test_hold_extrapolate();
    test_timing();
    test_moon_orientation();
    test_moon_rate_fd();
    test_shadow();
    test_flux();
    test_errors_time();
    test_errors_shadow_flux();
    return HARNESS_DONE();
}
