/*
 * timescale.c - UTC/TAI/TT/UT1 with integer-nanosecond epochs (nadir/time.h).
 */
#include "nadir/time.h"

#include <math.h>
#include <stddef.h>

#include "consts_impl.h"

#define NS_PER_S INT64_C(1000000000)
#define NS_PER_DAY (INT64_C(86400) * NS_PER_S)
/* TAI nanoseconds since MJD 51544.0 TAI = tt_ns + 12 h - 32.184 s. */
#define TT_TO_TAI0_NS (INT64_C(43200) * NS_PER_S - INT64_C(32184000000))
#define MJD_J2000_DAY 51544
#define MAX_ADD_S 1e9

/* TAI-UTC since 1972 (IERS Bulletin C): UTC MJD on which the value starts,
 * and the whole seconds of TAI-UTC from then on. */
typedef struct {
    int32_t mjd;
    int32_t dat_s;
} leap_t;

static const leap_t leap_table[] = {
    {41317, 10}, {41499, 11}, {41683, 12}, {42048, 13}, {42413, 14},
    {42778, 15}, {43144, 16}, {43509, 17}, {43874, 18}, {44239, 19},
    {44786, 20}, {45151, 21}, {45516, 22}, {46247, 23}, {47161, 24},
    {47892, 25}, {48257, 26}, {48804, 27}, {49169, 28}, {49534, 29},
    {50083, 30}, {50630, 31}, {51179, 32}, {53736, 33}, {54832, 34},
    {56109, 35}, {57204, 36}, {57754, 37},
};
#define LEAP_COUNT (sizeof leap_table / sizeof leap_table[0])

static int64_t floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) {
        q--;
    }
    return q;
}

/* Index of the table entry in force on a UTC day (day >= first entry). */
static size_t leap_index(int32_t mjd_day)
{
    size_t k = LEAP_COUNT - 1;
    while (k > 0 && leap_table[k].mjd > mjd_day) {   /* bound: LEAP_COUNT */
        k--;
    }
    return k;
}

static int epoch_in_range(nadir_time_t t)
{
    return t.tt_ns >= NADIR_TIME_TT_NS_MIN && t.tt_ns <= NADIR_TIME_TT_NS_MAX;
}

static int day_in_range(int32_t mjd_day)
{
    return mjd_day >= NADIR_TIME_MJD_MIN && mjd_day <= NADIR_TIME_MJD_MAX;
}

static void flag_expiry(int32_t mjd_day, uint32_t *flags)
{
    if (flags != NULL && mjd_day >= NADIR_TIME_LEAP_VALID_UNTIL_MJD) {
        *flags |= NADIR_FLAG_LEAP_TABLE_EXPIRED;
    }
}

nadir_status_t nadir_time_tai_minus_utc(int32_t mjd_day, double *dat_s,
                                        uint32_t *flags)
{
    if (dat_s == NULL) {
        return NADIR_EINVAL;
    }
    if (!day_in_range(mjd_day)) {
        return NADIR_ERANGE;
    }
    *dat_s = (double)leap_table[leap_index(mjd_day)].dat_s;
    flag_expiry(mjd_day, flags);
    return NADIR_OK;
}

static int32_t day_length_s(int32_t mjd_day)
{
    /* A day is 86401 s long when TAI-UTC grows at the start of the next. */
    size_t k = leap_index(mjd_day);
    if (k + 1 < LEAP_COUNT && leap_table[k + 1].mjd == mjd_day + 1) {
        return 86400 + leap_table[k + 1].dat_s - leap_table[k].dat_s;
    }
    return 86400;
}

nadir_status_t nadir_time_utc_day_length(int32_t mjd_day, double *len_s,
                                         uint32_t *flags)
{
    if (len_s == NULL) {
        return NADIR_EINVAL;
    }
    if (!day_in_range(mjd_day)) {
        return NADIR_ERANGE;
    }
    *len_s = (double)day_length_s(mjd_day);
    flag_expiry(mjd_day, flags);
    return NADIR_OK;
}

nadir_status_t nadir_time_from_utc(int32_t mjd_day, double sec_of_day,
                                   nadir_time_t *t, uint32_t *flags)
{
    int64_t sec_ns, tai0_ns;
    if (t == NULL || !isfinite(sec_of_day) || sec_of_day < 0.0) {
        return NADIR_EINVAL;
    }
    if (!day_in_range(mjd_day)) {
        return NADIR_ERANGE;
    }
    if (sec_of_day >= (double)day_length_s(mjd_day)) {
        return NADIR_EINVAL;
    }
    sec_ns = (int64_t)floor(sec_of_day * 1e9 + 0.5);
    tai0_ns = (int64_t)(mjd_day - MJD_J2000_DAY) * NS_PER_DAY + sec_ns
              + (int64_t)leap_table[leap_index(mjd_day)].dat_s * NS_PER_S;
    t->tt_ns = tai0_ns - TT_TO_TAI0_NS;
    flag_expiry(mjd_day, flags);
    return NADIR_OK;
}

nadir_status_t nadir_time_from_mjd_utc(double mjd_utc, nadir_time_t *t,
                                       uint32_t *flags)
{
    double day, len;
    int32_t d;
    if (t == NULL || !isfinite(mjd_utc)) {
        return NADIR_EINVAL;
    }
    day = floor(mjd_utc);
    if (day < (double)NADIR_TIME_MJD_MIN || day > (double)NADIR_TIME_MJD_MAX) {
        return NADIR_ERANGE;
    }
    d = (int32_t)day;
    len = (double)day_length_s(d);
    return nadir_time_from_utc(d, (mjd_utc - day) * len, t, flags);
}

/* UTC day and nanoseconds of day; ERANGE outside the accepted span. */
static nadir_status_t to_utc_ns(nadir_time_t t, int32_t *mjd_day,
                                int64_t *ns_of_day)
{
    int64_t tai0, lin, start, day;
    size_t k = LEAP_COUNT;
    if (!epoch_in_range(t)) {
        return NADIR_ERANGE;    /* before the sums below can overflow */
    }
    tai0 = t.tt_ns + TT_TO_TAI0_NS;
    /* Last entry whose start, in TAI, is not after the epoch. */
    while (k > 0) {                                  /* bound: LEAP_COUNT */
        start = (int64_t)(leap_table[k - 1].mjd - MJD_J2000_DAY) * NS_PER_DAY
                + (int64_t)leap_table[k - 1].dat_s * NS_PER_S;
        if (tai0 >= start) {
            break;
        }
        k--;
    }
    if (k == 0) {
        return NADIR_ERANGE;
    }
    k--;
    lin = tai0 - (int64_t)leap_table[k].dat_s * NS_PER_S;
    if (k + 1 < LEAP_COUNT
        && lin >= (int64_t)(leap_table[k + 1].mjd - MJD_J2000_DAY) * NS_PER_DAY) {
        /* Inside the leap second(s) that end the day before entry k+1. */
        day = (int64_t)leap_table[k + 1].mjd - 1;
    } else {
        day = MJD_J2000_DAY + floor_div(lin, NS_PER_DAY);
    }
    if (day > NADIR_TIME_MJD_MAX) {
        return NADIR_ERANGE;
    }
    *mjd_day = (int32_t)day;
    *ns_of_day = lin - (day - MJD_J2000_DAY) * NS_PER_DAY;
    return NADIR_OK;
}

nadir_status_t nadir_time_to_utc(nadir_time_t t, int32_t *mjd_day,
                                 double *sec_of_day, uint32_t *flags)
{
    int32_t d;
    int64_t ns;
    nadir_status_t st;
    if (mjd_day == NULL || sec_of_day == NULL) {
        return NADIR_EINVAL;
    }
    st = to_utc_ns(t, &d, &ns);
    if (st != NADIR_OK) {
        return st;
    }
    *mjd_day = d;
    /* Whole seconds and the nanosecond remainder separately: exact. */
    *sec_of_day = (double)(ns / NS_PER_S) + (double)(ns % NS_PER_S) * 1e-9;
    flag_expiry(d, flags);
    return NADIR_OK;
}

nadir_status_t nadir_time_to_mjd_utc(nadir_time_t t, double *mjd_utc,
                                     uint32_t *flags)
{
    int32_t d;
    int64_t ns;
    nadir_status_t st;
    if (mjd_utc == NULL) {
        return NADIR_EINVAL;
    }
    st = to_utc_ns(t, &d, &ns);
    if (st != NADIR_OK) {
        return st;
    }
    *mjd_utc = (double)d + ((double)(ns / NS_PER_S) + (double)(ns % NS_PER_S) * 1e-9)
                               / (double)day_length_s(d);
    flag_expiry(d, flags);
    return NADIR_OK;
}

nadir_status_t nadir_time_add(nadir_time_t t, double dt_s, nadir_time_t *out,
                              double *used_s)
{
    int64_t dns, sum;
    if (out == NULL || !isfinite(dt_s)) {
        return NADIR_EINVAL;
    }
    if (fabs(dt_s) > MAX_ADD_S || !epoch_in_range(t)) {
        return NADIR_ERANGE;
    }
    /* |dns| <= 1e18 and |t| < 6.3e18: the sum stays inside int64 */
    dns = (int64_t)floor(dt_s * 1e9 + 0.5);
    sum = t.tt_ns + dns;
    if (sum < NADIR_TIME_TT_NS_MIN || sum > NADIR_TIME_TT_NS_MAX) {
        return NADIR_ERANGE;
    }
    out->tt_ns = sum;
    if (used_s != NULL) {
        *used_s = (double)dns * 1e-9;
    }
    return NADIR_OK;
}

double nadir_time_diff_s(nadir_time_t a, nadir_time_t b)
{
    int64_t d;
    if (!epoch_in_range(a) || !epoch_in_range(b)) {
        /* outside the range the difference may not fit in int64: whole
         * seconds and nanoseconds apart (each difference fits) */
        return (double)(a.tt_ns / NS_PER_S - b.tt_ns / NS_PER_S)
               + (double)(a.tt_ns % NS_PER_S - b.tt_ns % NS_PER_S) * 1e-9;
    }
    d = a.tt_ns - b.tt_ns;      /* |d| < 7.1e18 inside the range */
    return (double)(d / NS_PER_S) + (double)(d % NS_PER_S) * 1e-9;
}

double nadir_time_tt_s(nadir_time_t t)
{
    return (double)(t.tt_ns / NS_PER_S) + (double)(t.tt_ns % NS_PER_S) * 1e-9;
}

void nadir_time_tt_jd(nadir_time_t t, double *jd1, double *jd2)
{
    /* tt_ns counts from JD 2451545.0 TT exactly.  Quotient and remainder
     * separately: days * NS_PER_DAY would overflow near INT64_MIN. */
    int64_t days = t.tt_ns / NS_PER_DAY;
    int64_t rem = t.tt_ns % NS_PER_DAY;
    if (rem < 0) {
        rem += NS_PER_DAY;
        days--;
    }
    *jd1 = NADIR_JD_J2000 + (double)days;
    *jd2 = (double)rem / (double)NS_PER_DAY;
}

nadir_status_t nadir_time_ut1_jd(nadir_time_t t, double dut1_s, double *jd1,
                                 double *jd2, uint32_t *flags)
{
    int32_t d;
    int64_t ns, base, days;
    nadir_status_t st;
    if (jd1 == NULL || jd2 == NULL || !isfinite(dut1_s)) {
        return NADIR_EINVAL;
    }
    if (fabs(dut1_s) > 2.0) {
        return NADIR_ERANGE;
    }
    st = to_utc_ns(t, &d, &ns);
    if (st != NADIR_OK) {
        return st;
    }
    /* UT1 - TAI = dUT1 - (TAI-UTC); base = TAI - (TAI-UTC) on the linear
     * scale from JD 2451545.0, then dUT1 added in the fraction. */
    base = t.tt_ns + TT_TO_TAI0_NS - NS_PER_DAY / 2
           - (int64_t)leap_table[leap_index(d)].dat_s * NS_PER_S;
    days = floor_div(base, NS_PER_DAY);
    *jd1 = NADIR_JD_J2000 + (double)days;
    *jd2 = (double)(base - days * NS_PER_DAY) / (double)NS_PER_DAY
           + dut1_s / 86400.0;
    flag_expiry(d, flags);
    return NADIR_OK;
}
