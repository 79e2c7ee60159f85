/*
 * test_timescale.c - time scales (nadir/time.h) against ERFA (tests/data/time,
 * made by make_leap.py), exactness of integer epochs, leap seconds, and
 * every error return.
 */
#include <string.h>

#include "harness.h"
#include "nadir/nadir.h"
#include "data/time/leap_ref.h"

#define NREF(a) (sizeof(a) / sizeof((a)[0]))

static void test_leap_table(void)
{
    size_t i, k = 0;
    int mjd, bad = 0;
    double dat, want = leap_ref[0].dat_s;
    uint32_t f;
    for (i = 0; i < NREF(leap_ref); i++) {
        f = 0;
        CHECK_EQ_INT(nadir_time_tai_minus_utc(leap_ref[i].mjd, &dat, &f), NADIR_OK);
        CHECK_NEAR(dat, leap_ref[i].dat_s, 0.0);
    }
    /* Every day from 1972-01-01 to the table's end: piecewise constant,
     * changing exactly on the ERFA transition days. */
    for (mjd = 41317; mjd < NADIR_TIME_LEAP_VALID_UNTIL_MJD; mjd++) {
        while (k + 1 < NREF(leap_ref) && leap_ref[k + 1].mjd <= mjd) {
            k++;
        }
        want = leap_ref[k].dat_s;
        f = 0;
        if (nadir_time_tai_minus_utc(mjd, &dat, &f) != NADIR_OK || dat != want
            || f != 0) {
            bad++;
        }
    }
    CHECK_EQ_INT(bad, 0);
    f = 0;
    CHECK_EQ_INT(nadir_time_tai_minus_utc(NADIR_TIME_LEAP_VALID_UNTIL_MJD, &dat, &f),
                 NADIR_OK);
    CHECK_NEAR(dat, 37.0, 0.0);
    CHECK(f == NADIR_FLAG_LEAP_TABLE_EXPIRED);
    CHECK_EQ_INT(nadir_time_tai_minus_utc(41316, &dat, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_tai_minus_utc(NADIR_TIME_MJD_MAX + 1, &dat, NULL),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_tai_minus_utc(50000, NULL, NULL), NADIR_EINVAL);
}

static void test_utc_to_tt(void)
{
    size_t i;
    double worst = 0.0;
    for (i = 0; i < NREF(utc_tt_ref); i++) {
        nadir_time_t t;
        double want, got;
        CHECK_EQ_INT(nadir_time_from_utc(utc_tt_ref[i].mjd, utc_tt_ref[i].sec, &t, NULL),
                     NADIR_OK);
        want = ((utc_tt_ref[i].tt_jd1 - 2451545.0) + utc_tt_ref[i].tt_jd2) * 86400.0;
        got = nadir_time_tt_s(t);
        if (fabs(got - want) > worst) {
            worst = fabs(got - want);
        }
    }
    printf("UTC -> TT against ERFA at %zu epochs 1972-2026: worst %.3g s\n",
           NREF(utc_tt_ref), worst);
    CHECK(worst <= 3.6e-7);     /* three times the measured 1.2e-7 s (1 ulp of 8e8 s) */
}

static void test_leap_second(void)
{
    nadir_time_t a, b, c;
    int32_t d;
    double s, len, m;
    /* 2016-12-31 ends with 23:59:60 (MJD 57753). */
    CHECK_EQ_INT(nadir_time_utc_day_length(57753, &len, NULL), NADIR_OK);
    CHECK_NEAR(len, 86401.0, 0.0);
    CHECK_EQ_INT(nadir_time_utc_day_length(57754, &len, NULL), NADIR_OK);
    CHECK_NEAR(len, 86400.0, 0.0);
    CHECK_EQ_INT(nadir_time_from_utc(57753, 86399.0, &a, NULL), NADIR_OK);
    CHECK_EQ_INT(nadir_time_from_utc(57753, 86400.5, &b, NULL), NADIR_OK);
    CHECK_EQ_INT(nadir_time_from_utc(57754, 0.0, &c, NULL), NADIR_OK);
    CHECK_NEAR(nadir_time_diff_s(b, a), 1.5, 0.0);
    CHECK_NEAR(nadir_time_diff_s(c, a), 2.0, 0.0);
    CHECK_EQ_INT(nadir_time_to_utc(b, &d, &s, NULL), NADIR_OK);
    CHECK_EQ_INT(d, 57753);
    CHECK_NEAR(s, 86400.5, 0.0);
    CHECK_EQ_INT(nadir_time_to_utc(c, &d, &s, NULL), NADIR_OK);
    CHECK_EQ_INT(d, 57754);
    CHECK_NEAR(s, 0.0, 0.0);
    CHECK_EQ_INT(nadir_time_to_mjd_utc(b, &m, NULL), NADIR_OK);
    CHECK_NEAR(m, 57753.0 + 86400.5 / 86401.0, 1e-11);
    /* TT - UTC = 32.184 + 37 after 2017 */
    CHECK_NEAR(nadir_time_diff_s(c, a) + 0.0, 2.0, 0.0);
    CHECK_EQ_INT(nadir_time_from_utc(57753, 86401.0, &a, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_utc(57754, 86400.0, &a, NULL), NADIR_EINVAL);
}

static void test_exact_steps(void)
{
    nadir_time_t t0, t;
    long k;
    double used = 0.0, m;
    uint32_t f = 0;
    CHECK_EQ_INT(nadir_time_from_mjd_utc(60000.25, &t0, &f), NADIR_OK);
    CHECK_EQ_INT(nadir_time_to_mjd_utc(t0, &m, &f), NADIR_OK);
    CHECK_NEAR(m, 60000.25, 0.0);
    t = t0;
    for (k = 0; k < 10000000L; k++) {
        (void)nadir_time_add(t, 0.1, &t, &used);
    }
    CHECK(t.tt_ns - t0.tt_ns == INT64_C(1000000000000000));
    CHECK_NEAR(nadir_time_diff_s(t, t0), 1e6, 0.0);
    CHECK_NEAR(used, 0.1, 0.0);
    /* ... and the UTC label is exactly 1e6 s later (no leap in between) */
    CHECK_EQ_INT(nadir_time_to_mjd_utc(t, &m, &f), NADIR_OK);
    CHECK_NEAR(m, 60000.25 + 1e6 / 86400.0, 1e-10);
    CHECK(f == 0);
    /* A step that is no whole number of ns is rounded, and says so. */
    CHECK_EQ_INT(nadir_time_add(t0, 1.0 / 3.0, &t, &used), NADIR_OK);
    CHECK(t.tt_ns - t0.tt_ns == INT64_C(333333333));
    CHECK_NEAR(used, 0.333333333, 1e-17);
}

static void test_scales(void)
{
    nadir_time_t t;
    double j1, j2, s;
    int32_t d;
    uint32_t f = 0;
    /* J2000.0 TT is 2000-01-01 11:58:55.816 UTC (TAI-UTC = 32 s). */
    CHECK_EQ_INT(nadir_time_from_utc(51544, 43135.816, &t, &f), NADIR_OK);
    CHECK(t.tt_ns == 0);
    nadir_time_tt_jd(t, &j1, &j2);
    CHECK_NEAR(j1, 2451545.0, 0.0);
    CHECK_NEAR(j2, 0.0, 0.0);
    /* UT1 = UTC + dUT1 */
    CHECK_EQ_INT(nadir_time_ut1_jd(t, 0.3, &j1, &j2, &f), NADIR_OK);
    CHECK_NEAR((j1 - 2451545.0) + j2, (43135.816 + 0.3 - 43200.0) / 86400.0, 1e-15);
    CHECK_EQ_INT(nadir_time_ut1_jd(t, 2.5, &j1, &j2, &f), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_ut1_jd(t, NAN, &j1, &j2, &f), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_ut1_jd(t, 0.0, NULL, &j2, &f), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_ut1_jd(t, 0.0, &j1, NULL, &f), NADIR_EINVAL);
    /* Before 1972 and after the range */
    t.tt_ns = -INT64_C(1000000000) * 86400 * 365 * 29;
    CHECK_EQ_INT(nadir_time_to_utc(t, &d, &s, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_to_mjd_utc(t, &s, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_ut1_jd(t, 0.0, &j1, &j2, NULL), NADIR_ERANGE);
    t.tt_ns = INT64_C(1000000000) * 86400 * 365 * 200;
    CHECK_EQ_INT(nadir_time_to_utc(t, &d, &s, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_to_utc(t, NULL, &s, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_to_utc(t, &d, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_to_mjd_utc(t, NULL, NULL), NADIR_EINVAL);
    /* Expiry reported on conversion */
    f = 0;
    CHECK_EQ_INT(nadir_time_from_mjd_utc(62000.0, &t, &f), NADIR_OK);
    CHECK(f == NADIR_FLAG_LEAP_TABLE_EXPIRED);
    f = 0;
    CHECK_EQ_INT(nadir_time_to_utc(t, &d, &s, &f), NADIR_OK);
    CHECK(f == NADIR_FLAG_LEAP_TABLE_EXPIRED);
}

static void test_errors(void)
{
    nadir_time_t t = {0}, t2 = {0};
    double len;
    CHECK_EQ_INT(nadir_time_from_utc(60000, 0.0, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_utc(60000, -1.0, &t, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_utc(60000, NAN, &t, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_utc(60000, 86400.0, &t, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_utc(41000, 0.0, &t, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_from_mjd_utc(NAN, &t, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_mjd_utc(60000.0, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_from_mjd_utc(30000.0, &t, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_from_mjd_utc(1e9, &t, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_utc_day_length(60000, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_utc_day_length(40000, &len, NULL), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_time_add(t, 1.0, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_add(t, NAN, &t2, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_add(t, INFINITY, &t2, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_time_add(t, 2e9, &t2, NULL), NADIR_ERANGE);
    CHECK(t2.tt_ns == 0);
    CHECK_EQ_INT(nadir_time_add(t, -1.0, &t2, NULL), NADIR_OK);
    CHECK(t2.tt_ns == -INT64_C(1000000000));
}

int main(void)
{
    test_leap_table();
    test_utc_to_tt();
    test_leap_second();
    test_exact_steps();
    test_scales();
    test_errors();
    return HARNESS_DONE();
}
