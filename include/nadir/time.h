/*
 * nadir/time.h - time scales: UTC (with leap seconds), TAI, TT, UT1.
 *
 * An epoch is a nadir_time_t: a whole number of nanoseconds of TT since
 * J2000.0 (2000-01-01 12:00:00 TT = MJD 51544.5 TT).  Integer time cannot
 * drift: 10^7 steps of 0.1 s land exactly 10^6 s later.  Its range is
 * about +-292 years; the functions below accept UTC from 1972-01-01 (the
 * start of the leap-second system) to MJD NADIR_TIME_MJD_MAX, i.e. epochs
 * NADIR_TIME_TT_NS_MIN .. NADIR_TIME_TT_NS_MAX, and refuse any other
 * epoch before an int64 sum is formed (no overflow for any int64 input).
 *
 * Scales (docs/conventions.md §2):
 *   TT  = TAI + 32.184 s                     (exact, by definition)
 *   TAI = UTC + (TAI-UTC)                    (compiled-in leap-second table)
 *   UT1 = UTC + dUT1                         (Earth-orientation input)
 * A UTC day that ends with a leap second lasts 86401 s; during the leap
 * second the seconds of the day run from 86400 to 86401.  The fractional
 * UTC MJD of such a day is day + seconds / 86401 (the ERFA convention).
 *
 * The leap-second table is valid up to (not including) the UTC MJD
 * NADIR_TIME_LEAP_VALID_UNTIL_MJD.  Later epochs are still converted with
 * the last TAI-UTC value, and NADIR_FLAG_LEAP_TABLE_EXPIRED is raised in
 * the caller's flags so that the guess is never silent.
 */
#ifndef NADIR_TIME_H
#define NADIR_TIME_H

#include <stdint.h>

#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** An epoch: TT nanoseconds since J2000.0 (2000-01-01 12:00:00 TT). */
typedef struct {
    int64_t tt_ns;
} nadir_time_t;

/** TT - TAI, s (exact). */
#define NADIR_TT_MINUS_TAI_S 32.184
/** First UTC MJD accepted (1972-01-01, start of the leap-second table). */
#define NADIR_TIME_MJD_MIN 41317
/** Last UTC MJD accepted (2195-05-20; keeps every epoch inside int64 ns). */
#define NADIR_TIME_MJD_MAX 123000
/**
 * Supported epochs, TT ns since J2000.0: from 1972-01-01 00:00:00 UTC
 * (the start of the leap-second table) to the end of the UTC day
 * NADIR_TIME_MJD_MAX (2195-05-20), inclusive.  Why: the leap-second table
 * starts in 1972, and the upper end keeps every sum the library forms
 * (an epoch plus a step of up to 1e9 s, plus the TT-TAI and J2000 offsets)
 * inside int64 with a margin of more than 70 years.  nadir_state_init and
 * every conversion refuse epochs outside (NADIR_ERANGE).
 *   MIN = (41317 - 51544) d + 10 s (TAI-UTC) - 12 h + 32.184 s
 *   MAX = (123001 - 51544) d + 37 s - 12 h + 32.184 s - 1 ns
 */
#define NADIR_TIME_TT_NS_MIN (INT64_C(-10227) * INT64_C(86400000000000) \
                              + INT64_C(10000000000) - INT64_C(43200000000000) \
                              + INT64_C(32184000000))
#define NADIR_TIME_TT_NS_MAX (INT64_C(71457) * INT64_C(86400000000000) \
                              + INT64_C(37000000000) - INT64_C(43200000000000) \
                              + INT64_C(32184000000) - 1)
/**
 * The leap-second table holds up to this UTC MJD, exclusive: 2026-07-01.
 * Source: IERS Bulletin C 70 (July 2025): no leap second at the end of
 * December 2025; TAI-UTC = 37 s since 2017-01-01.
 */
#define NADIR_TIME_LEAP_VALID_UNTIL_MJD 61222

/**
 * TAI-UTC on a UTC day.
 *
 * Given:   mjd_day  UTC Modified Julian Day number (integer part)
 * Returned: dat_s   TAI-UTC, s, in force during that whole day
 *          flags    NADIR_FLAG_LEAP_TABLE_EXPIRED is OR-ed in when the day
 *                   is on or past NADIR_TIME_LEAP_VALID_UNTIL_MJD; may be
 *                   NULL
 * Returns: NADIR_OK; NADIR_EINVAL (dat_s NULL); NADIR_ERANGE (day before
 *          NADIR_TIME_MJD_MIN or after NADIR_TIME_MJD_MAX).
 * Reference: IERS Bulletin C (table of TAI-UTC since 1972).
 */
nadir_status_t nadir_time_tai_minus_utc(int32_t mjd_day, double *dat_s,
                                        uint32_t *flags);

/**
 * Length of a UTC day, s: 86400, or 86401 when the day ends with a leap
 * second.  Returns: NADIR_OK; NADIR_EINVAL (NULL); NADIR_ERANGE (as above).
 */
nadir_status_t nadir_time_utc_day_length(int32_t mjd_day, double *len_s,
                                         uint32_t *flags);

/**
 * Epoch from a UTC calendar day and seconds of that day.
 *
 * Given:   mjd_day     UTC MJD day number
 *          sec_of_day  s since 00:00 UTC, in [0, day length)
 * Returned: t          the epoch (rounded to the nearest nanosecond)
 *          flags       leap-table expiry as above; may be NULL
 * Returns: NADIR_OK; NADIR_EINVAL (NULL t, non-finite or negative seconds,
 *          seconds past the day's length); NADIR_ERANGE (day out of range).
 */
nadir_status_t nadir_time_from_utc(int32_t mjd_day, double sec_of_day,
                                   nadir_time_t *t, uint32_t *flags);

/**
 * Epoch from a fractional UTC MJD (day + seconds / day length).
 *
 * Notes: a double MJD near 60000 resolves about 0.7 us; prefer
 * nadir_time_from_utc where the seconds are known separately.
 * Returns: as nadir_time_from_utc.
 */
nadir_status_t nadir_time_from_mjd_utc(double mjd_utc, nadir_time_t *t,
                                       uint32_t *flags);

/**
 * UTC calendar day and seconds of day of an epoch.
 *
 * Returned: mjd_day, sec_of_day (in [0, 86401) on a leap-second day)
 * Returns: NADIR_OK; NADIR_EINVAL (NULL); NADIR_ERANGE (epoch outside
 *          NADIR_TIME_TT_NS_MIN .. NADIR_TIME_TT_NS_MAX).
 */
nadir_status_t nadir_time_to_utc(nadir_time_t t, int32_t *mjd_day,
                                 double *sec_of_day, uint32_t *flags);

/** Fractional UTC MJD of an epoch; returns as nadir_time_to_utc. */
nadir_status_t nadir_time_to_mjd_utc(nadir_time_t t, double *mjd_utc,
                                     uint32_t *flags);

/**
 * out = t + dt_s, with dt_s rounded to the nearest nanosecond.
 *
 * Returned: out     (may alias nothing: t is passed by value)
 *          used_s   the step actually taken (dt_s rounded to 1 ns), so that
 *                   a caller integrating dynamics uses exactly the clock's
 *                   step; may be NULL
 * Returns: NADIR_OK; NADIR_EINVAL (NULL out, non-finite dt_s);
 *          NADIR_ERANGE (|dt_s| > 1e9 s, t or the result outside
 *          NADIR_TIME_TT_NS_MIN .. NADIR_TIME_TT_NS_MAX).
 */
nadir_status_t nadir_time_add(nadir_time_t t, double dt_s, nadir_time_t *out,
                              double *used_s);

/** a - b in seconds (exact to 1 ns, then rounded to double; for any two
 *  int64 epochs, also those whose difference does not fit in int64). */
double nadir_time_diff_s(nadir_time_t a, nadir_time_t b);

/** TT seconds since J2000.0. */
double nadir_time_tt_s(nadir_time_t t);

/**
 * TT as a two-part Julian Date: jd1 = 2451545.0 + whole days since J2000.0
 * (TT), jd2 = fraction of day in [0, 1).  Cannot fail.
 */
void nadir_time_tt_jd(nadir_time_t t, double *jd1, double *jd2);

/**
 * UT1 as a two-part Julian Date, UT1 = UTC + dUT1 (computed as
 * TAI + dUT1 - (TAI-UTC), which is continuous through leap seconds).
 *
 * Given:   t, dut1_s (UT1-UTC, s, |dUT1| <= 1 s by IERS practice; accepted
 *          up to 2 s)
 * Returned: jd1, jd2 (jd1 whole, jd2 fraction, |jd2| < 1.0001)
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, non-finite); NADIR_ERANGE (|dUT1|
 *          > 2 s, epoch out of range).
 */
nadir_status_t nadir_time_ut1_jd(nadir_time_t t, double dut1_s, double *jd1,
                                 double *jd2, uint32_t *flags);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_TIME_H */
