/*
 * ephem.c - on-board Sun and Moon ephemerides, the Moon's orientation and
 * the shadow function (see nadir/ephem.h).
 *
 * The coefficient tables (truncated VSOP87A and ELP/MPP02) are generated
 * by tests/data/ephem/make_tables.py into ephem_tables.h, which states the
 * sources, the truncation and the error measured against DE421.
 */
#include "nadir/ephem.h"

#include "nadir/vecmath.h"

#include <math.h>
#include <stddef.h>

#include "body_impl.h"
#include "consts_impl.h"
#include "ephem_tables.h"
#include "series_impl.h"

#define DEG_TO_RAD (NADIR_PI / 180.0)
#define DAY_S 86400.0
#define CENTURY_S (NADIR_DAYS_PER_CENTURY * DAY_S)
#define MILLENNIUM_S (10.0 * CENTURY_S)
/** Highest power of time in the tables (VSOP87 goes to t^5). */
#define MAX_POW 5

/*
 * VSOP87 dynamical ecliptic and equinox J2000 -> equator FK5 J2000, taken
 * as ICRF (VSOP87 distribution, vsop87.txt; Bretagnon & Francou 1988).
 * With it the full VSOP87A series lies within 21 km of DE421 (2000-2035).
 */
static const double VSOP_TO_ICRF[3][3] = {
    {1.000000000000, 0.000000440360, -0.000000190919},
    {-0.000000479966, 0.917482137087, -0.397776982902},
    {0.000000000000, 0.397776982902, 0.917482137087}};

/* Laskar's precession of the ecliptic, P and Q (T in centuries), as used by
 * ELP/MPP02 to pass from the mean ecliptic of date to the J2000 ecliptic
 * (Chapront & Francou, ELPMPP02 documentation; J. Laskar, A&A 157, 1986). */
static const double LASKAR_P[MAX_POW] = {
    0.10180391e-4, 0.47020439e-6, -0.5417367e-9, -0.2507948e-11,
    0.463486e-14};
static const double LASKAR_Q[MAX_POW] = {
    -0.113469002e-3, 0.12372674e-6, 0.1265417e-8, -0.1371808e-11,
    -0.320334e-14};

/*
 * IAU/WGCCRE rotation model of the Moon (Archinal et al. 2011, Table 2):
 * E_i = E0 + E1 d (deg, deg/day) and the coefficients of sin E_i in
 * alpha0, of cos E_i in delta0 and of sin E_i in W (deg).
 */
#define MOON_NE 13
static const double MOON_E[MOON_NE][5] = {
    /* E0,      E1 (deg/day), alpha0 sin, delta0 cos, W sin */
    {125.045, -0.0529921, -3.8787, 1.5419, 3.5610},
    {250.089, -0.1059842, -0.1204, 0.0239, 0.1208},
    {260.008, 13.0120009, 0.0700, -0.0278, -0.0642},
    {176.625, 13.3407154, -0.0172, 0.0068, 0.0158},
    {357.529, 0.9856003, 0.0, 0.0, 0.0252},
    {311.589, 26.4057084, 0.0072, -0.0029, -0.0066},
    {134.963, 13.0649930, 0.0, 0.0009, -0.0047},
    {276.617, 0.3287146, 0.0, 0.0, -0.0046},
    {34.226, 1.7484877, 0.0, 0.0, 0.0028},
    {15.134, -0.1589763, -0.0052, 0.0008, 0.0052},
    {119.743, 0.0036096, 0.0, 0.0, 0.0040},
    {239.961, 0.1643573, 0.0, 0.0, 0.0019},
    {25.053, 12.9590088, 0.0043, -0.0009, -0.0044}};
#define MOON_ALPHA0_DEG 269.9949
#define MOON_ALPHA1_DEG_CY 0.0031
#define MOON_DELTA0_DEG 66.5392
#define MOON_DELTA1_DEG_CY 0.0130
#define MOON_W0_DEG 38.3213
#define MOON_W1_DEG_DAY 13.17635815
#define MOON_W2_DEG_DAY2 (-1.4e-12)

/* Validate a two-part TT Julian Date; on success *d is days from J2000. */
static nadir_status_t check_time(double tt1, double tt2, double *d)
{
    double jd;
    if (!isfinite(tt1) || !isfinite(tt2)) {
        return NADIR_EINVAL;
    }
    jd = tt1 + tt2;
    if (!(jd >= NADIR_EPHEM_JD_MIN && jd <= NADIR_EPHEM_JD_MAX)) {
        return NADIR_ERANGE;
    }
    /* the larger part first, so that small steps in tt2 keep their bits */
    *d = (tt1 - NADIR_JD_J2000) + tt2;
    return NADIR_OK;
}


/* out = M v for the static const matrices above (nadir_mat3_mul_vec takes a
 * non-const matrix, and C99 does not convert const double (*)[3] to it). */
static void const_mat_vec(const double m[3][3], const double v[3],
                          double out[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
    }
}

/* Powers x^0 .. x^MAX_POW. */
static void powers(double x, double p[MAX_POW + 1])
{
    int k;
    p[0] = 1.0;
    for (k = 1; k <= MAX_POW; k++) {
        p[k] = p[k - 1] * x;
    }
}

/* Polynomial of degree ELP_NPOLY-1 and its derivative at T. */
static void poly_eval(const double c[ELP_NPOLY], const double tp[MAX_POW + 1],
                      double *value, double *rate)
{
    int k;
    double v = 0.0;
    double r = 0.0;
    for (k = 0; k < ELP_NPOLY; k++) {
        v += c[k] * tp[k];
        if (k > 0) {
            r += (double)k * c[k] * tp[k - 1];
        }
    }
    *value = v;
    *rate = r;
}

#if ELP_NTERM != NADIR_MOON_TERMS || VSOP_NTERM != NADIR_EMB_TERMS
#error "series_impl.h does not match ephem_tables.h"
#endif

nadir_status_t nadir_ephem_days(double tt1, double tt2, double *d)
{
    return check_time(tt1, tt2, d);
}

/* The Moon's arguments and their rates at T (centuries), reduced. */
static void moon_args(const double tp[MAX_POW + 1], double arg[ELP_NARG],
                      double darg[ELP_NARG])
{
    int j;
    for (j = 0; j < ELP_NARG; j++) {
        poly_eval(ELP_ARG_POLY[j], tp, &arg[j], &darg[j]);
        /* reduce so that the sums below keep full precision */
        arg[j] = fmod(arg[j], NADIR_TWO_PI);
    }
}

/*
 * Moon: truncated ELP/MPP02, geocentric, inertial mean ecliptic J2000
 * rotated to ICRF.  Chapront & Francou (2003); ELPMPP02 documentation eqs.
 * for V, U, r.  The terms k0..k1-1 add to acc = (V U r, dV dU dr).
 */
void nadir_ephem_moon_part(double d_days, int k0, int k1, double acc[NADIR_MOON_ACC])
{
    double t_cy = d_days / NADIR_DAYS_PER_CENTURY;
    double tp[MAX_POW + 1];
    double arg[ELP_NARG];
    double darg[ELP_NARG];
    int k, j, c;

    if (k0 < 0) {
        k0 = 0;
    }
    if (k1 > ELP_NTERM) {
        k1 = ELP_NTERM;
    }
    if (k0 >= k1) {
        return;
    }
    powers(t_cy, tp);
    moon_args(tp, arg, darg);
    for (k = k0; k < k1; k++) {                   /* bound: ELP_NTERM */
        double th = 0.0;
        double dth = 0.0;
        double sn, cs, tpw, dtpw;
        int pw = ELP_POW[k];
        for (j = 0; j < ELP_NARG; j++) {
            double m = (double)ELP_MULT[k][j];
            th += m * arg[j];
            dth += m * darg[j];
        }
        sn = sin(th);
        cs = cos(th);
        tpw = tp[pw];
        dtpw = pw > 0 ? (double)pw * tp[pw - 1] : 0.0;
        for (c = 0; c < 3; c++) {
            double a = ELP_COEF[k][2 * c];
            double b = ELP_COEF[k][2 * c + 1];
            double g = a * sn + b * cs;
            acc[c] += tpw * g;
            acc[3 + c] += dtpw * g + tpw * (a * cs - b * sn) * dth;
        }
    }
}

/* Position in m, velocity in m/s, from the complete sums. */
void nadir_ephem_moon_finish(double d_days, const double acc[NADIR_MOON_ACC],
                             double r_m[3], double v_m_s[3])
{
    double t_cy = d_days / NADIR_DAYS_PER_CENTURY;
    double tp[MAX_POW + 1];
    double s[6];
    double w1, dw1;
    double cv, sv, cu, su, p, q, sq, rr;
    double x[3], dx[3], rot[3][3], ecl[3], decl[3];
    int k;

    powers(t_cy, tp);
    poly_eval(ELP_W1_POLY, tp, &w1, &dw1);
    w1 = fmod(w1, NADIR_TWO_PI);
    for (k = 0; k < 6; k++) {
        s[k] = acc[k];
    }
    s[0] += w1;
    s[3] += dw1;

    /* spherical (ecliptic of date) -> Cartesian, and its time derivative */
    cv = cos(s[0]);
    sv = sin(s[0]);
    cu = cos(s[1]);
    su = sin(s[1]);
    rr = s[2];
    x[0] = rr * cu * cv;
    x[1] = rr * cu * sv;
    x[2] = rr * su;
    dx[0] = s[5] * cu * cv - rr * su * cv * s[4] - rr * cu * sv * s[3];
    dx[1] = s[5] * cu * sv - rr * su * sv * s[4] + rr * cu * cv * s[3];
    dx[2] = s[5] * su + rr * cu * s[4];

    /* ecliptic of date -> inertial ecliptic J2000 (Laskar P, Q); the turn
     * rate of this matrix (~1e-4 rad/cy) is left out of the velocity */
    p = 0.0;
    q = 0.0;
    for (k = 0; k < MAX_POW; k++) {
        p += LASKAR_P[k] * tp[k + 1];
        q += LASKAR_Q[k] * tp[k + 1];
    }
    sq = sqrt(1.0 - p * p - q * q);
    rot[0][0] = 1.0 - 2.0 * p * p;
    rot[0][1] = 2.0 * p * q;
    rot[0][2] = 2.0 * p * sq;
    rot[1][0] = 2.0 * p * q;
    rot[1][1] = 1.0 - 2.0 * q * q;
    rot[1][2] = -2.0 * q * sq;
    rot[2][0] = -2.0 * p * sq;
    rot[2][1] = 2.0 * q * sq;
    rot[2][2] = 1.0 - 2.0 * p * p - 2.0 * q * q;
    nadir_mat3_mul_vec(rot, x, ecl);
    nadir_mat3_mul_vec(rot, dx, decl);
    const_mat_vec(ECL2000_TO_ICRF, ecl, r_m);
    const_mat_vec(ECL2000_TO_ICRF, decl, v_m_s);
    nadir_vec3_scale(v_m_s, 1.0 / CENTURY_S, v_m_s);
}

static void moon_icrf(double d_days, double r_m[3], double v_m_s[3])
{
    double acc[NADIR_MOON_ACC] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    nadir_ephem_moon_part(d_days, 0, ELP_NTERM, acc);
    nadir_ephem_moon_finish(d_days, acc, r_m, v_m_s);
}

/*
 * Heliocentric Earth-Moon barycentre, truncated VSOP87A (Bretagnon &
 * Francou 1988): the terms k0..k1-1 add to acc = (x, dx) in au and
 * au per millennium, VSOP axes.
 */
void nadir_ephem_emb_part(double d_days, int k0, int k1, double acc[NADIR_EMB_ACC])
{
    double t_ml = d_days / (10.0 * NADIR_DAYS_PER_CENTURY);
    double tp[MAX_POW + 1];
    int k, c;

    if (k0 < 0) {
        k0 = 0;
    }
    if (k1 > VSOP_NTERM) {
        k1 = VSOP_NTERM;
    }
    powers(t_ml, tp);
    for (k = k0; k < k1; k++) {                   /* bound: VSOP_NTERM */
        double w = VSOP_FREQ[k];
        double cs = cos(w * t_ml);
        double sn = sin(w * t_ml);
        int pw = VSOP_POW[k];
        double tpw = tp[pw];
        double dtpw = pw > 0 ? (double)pw * tp[pw - 1] : 0.0;
        for (c = 0; c < 3; c++) {
            double a = VSOP_COEF[k][2 * c];
            double b = VSOP_COEF[k][2 * c + 1];
            double g = a * cs + b * sn;
            acc[c] += tpw * g;
            acc[3 + c] += dtpw * g + tpw * w * (b * cs - a * sn);
        }
    }
}

/* Geocentric Sun from the barycentre's sums and the Moon: the Earth sits
 * at EMB - Moon / (1 + EMRAT).  Position in m, velocity in m/s. */
void nadir_ephem_sun_finish(const double acc[NADIR_EMB_ACC], const double rm[3],
                            const double vm[3], double r_m[3], double v_m_s[3])
{
    double re[3], ve[3];
    const double f = 1.0 / (1.0 + NADIR_EPHEM_EMRAT);
    const_mat_vec(VSOP_TO_ICRF, acc, re);
    const_mat_vec(VSOP_TO_ICRF, acc + 3, ve);
    nadir_vec3_scale(re, NADIR_EPHEM_AU_M, re);
    nadir_vec3_scale(ve, NADIR_EPHEM_AU_M / MILLENNIUM_S, ve);
    nadir_vec3_scale(re, -1.0, re);
    nadir_vec3_scale(ve, -1.0, ve);
    nadir_vec3_axpy(re, f, rm, r_m);
    nadir_vec3_axpy(ve, f, vm, v_m_s);
}

static void sun_icrf(double d_days, const double rm[3], const double vm[3],
                     double r_m[3], double v_m_s[3])
{
    double acc[NADIR_EMB_ACC] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    nadir_ephem_emb_part(d_days, 0, VSOP_NTERM, acc);
    nadir_ephem_sun_finish(acc, rm, vm, r_m, v_m_s);
}

static void copy3(const double a[3], double out[3])
{
    out[0] = a[0];
    out[1] = a[1];
    out[2] = a[2];
}

nadir_status_t nadir_ephem_moon(double tt1, double tt2, double r_icrf_m[3],
                                double v_icrf_m_s[3])
{
    double d, r[3], v[3];
    nadir_status_t st;
    if (r_icrf_m == NULL) {
        return NADIR_EINVAL;
    }
    st = check_time(tt1, tt2, &d);
    if (st != NADIR_OK) {
        return st;
    }
    moon_icrf(d, r, v);
    copy3(r, r_icrf_m);
    if (v_icrf_m_s != NULL) {
        copy3(v, v_icrf_m_s);
    }
    return NADIR_OK;
}

nadir_status_t nadir_ephem_sun(double tt1, double tt2, double r_icrf_m[3],
                               double v_icrf_m_s[3])
{
    double d, rm[3], vm[3], r[3], v[3];
    nadir_status_t st;
    if (r_icrf_m == NULL) {
        return NADIR_EINVAL;
    }
    st = check_time(tt1, tt2, &d);
    if (st != NADIR_OK) {
        return st;
    }
    moon_icrf(d, rm, vm);
    sun_icrf(d, rm, vm, r, v);
    copy3(r, r_icrf_m);
    if (v_icrf_m_s != NULL) {
        copy3(v, v_icrf_m_s);
    }
    return NADIR_OK;
}

nadir_status_t nadir_ephem_sun_moon(double tt1, double tt2,
                                    double r_sun_icrf_m[3],
                                    double v_sun_icrf_m_s[3],
                                    double r_moon_icrf_m[3],
                                    double v_moon_icrf_m_s[3])
{
    double d, rm[3], vm[3], r[3], v[3];
    nadir_status_t st;
    if (r_sun_icrf_m == NULL || r_moon_icrf_m == NULL) {
        return NADIR_EINVAL;
    }
    st = check_time(tt1, tt2, &d);
    if (st != NADIR_OK) {
        return st;
    }
    moon_icrf(d, rm, vm);
    sun_icrf(d, rm, vm, r, v);
    copy3(r, r_sun_icrf_m);
    copy3(rm, r_moon_icrf_m);
    if (v_sun_icrf_m_s != NULL) {
        copy3(v, v_sun_icrf_m_s);
    }
    if (v_moon_icrf_m_s != NULL) {
        copy3(vm, v_moon_icrf_m_s);
    }
    return NADIR_OK;
}

nadir_status_t nadir_ephem_moon_orientation(double tt1, double tt2,
                                            double icrf_to_selc[3][3],
                                            double w_icrf_rad_s[3])
{
    double d, t_cy, ra, dec, w, dra, ddec, dw;
    double phi, theta, cp, sp, ct, st_, cw, sw;
    int i;
    nadir_status_t st;
    if (icrf_to_selc == NULL) {
        return NADIR_EINVAL;
    }
    st = check_time(tt1, tt2, &d);
    if (st != NADIR_OK) {
        return st;
    }
    t_cy = d / NADIR_DAYS_PER_CENTURY;

    /* Archinal et al. (2011), Table 2: angles in deg, rates in deg/day */
    ra = MOON_ALPHA0_DEG + MOON_ALPHA1_DEG_CY * t_cy;
    dec = MOON_DELTA0_DEG + MOON_DELTA1_DEG_CY * t_cy;
    w = fmod(MOON_W0_DEG + MOON_W1_DEG_DAY * d, 360.0) +
        MOON_W2_DEG_DAY2 * d * d;
    dra = MOON_ALPHA1_DEG_CY / NADIR_DAYS_PER_CENTURY;
    ddec = MOON_DELTA1_DEG_CY / NADIR_DAYS_PER_CENTURY;
    dw = MOON_W1_DEG_DAY + 2.0 * MOON_W2_DEG_DAY2 * d;
    for (i = 0; i < MOON_NE; i++) {
        double e = fmod(MOON_E[i][0] + MOON_E[i][1] * d, 360.0) * DEG_TO_RAD;
        double de = MOON_E[i][1] * DEG_TO_RAD; /* rad/day */
        double se = sin(e);
        double ce = cos(e);
        ra += MOON_E[i][2] * se;
        dra += MOON_E[i][2] * ce * de;
        dec += MOON_E[i][3] * ce;
        ddec -= MOON_E[i][3] * se * de;
        w += MOON_E[i][4] * se;
        dw += MOON_E[i][4] * ce * de;
    }

    /* M = R3(W) R1(90 - dec) R3(90 + ra), frame rotations (Archinal 2011) */
    phi = NADIR_PI / 2.0 + ra * DEG_TO_RAD;
    theta = NADIR_PI / 2.0 - dec * DEG_TO_RAD;
    cp = cos(phi);
    sp = sin(phi);
    ct = cos(theta);
    st_ = sin(theta);
    cw = cos(w * DEG_TO_RAD);
    sw = sin(w * DEG_TO_RAD);
    if (w_icrf_rad_s != NULL) {
        /* w = phi' z + theta' n + W' p: n = R3(phi)^T x the node of the
         * lunar equator, p = third row of M the pole (ICRF coordinates) */
        const double k = DEG_TO_RAD / DAY_S;
        double rate_phi = dra * k;
        double rate_theta = -ddec * k;
        double rate_w = dw * k;
        w_icrf_rad_s[0] = rate_theta * cp + rate_w * st_ * sp;
        w_icrf_rad_s[1] = rate_theta * sp - rate_w * st_ * cp;
        w_icrf_rad_s[2] = rate_phi + rate_w * ct;
    }
    icrf_to_selc[0][0] = cw * cp - sw * ct * sp;
    icrf_to_selc[0][1] = cw * sp + sw * ct * cp;
    icrf_to_selc[0][2] = sw * st_;
    icrf_to_selc[1][0] = -sw * cp - cw * ct * sp;
    icrf_to_selc[1][1] = -sw * sp + cw * ct * cp;
    icrf_to_selc[1][2] = cw * st_;
    icrf_to_selc[2][0] = st_ * sp;
    icrf_to_selc[2][1] = -st_ * cp;
    icrf_to_selc[2][2] = ct;
    return NADIR_OK;
}

/*
 * Fraction of a disc of angular radius a (the Sun) hidden by a disc of
 * angular radius b at angular separation c of the centres (rad), as the
 * area of the two circles' overlap (Montenbruck & Gill 2000, sec. 3.4.2).
 */
static double hidden_fraction(double a, double b, double c)
{
    double x, y, area, ca, cb;
    if (c >= a + b) {
        return 0.0;                 /* discs apart: no eclipse */
    }
    if (c <= b - a) {
        return 1.0;                 /* Sun disc inside the occulter: umbra */
    }
    if (c <= a - b) {
        return (b * b) / (a * a);   /* occulter inside the Sun: annular */
    }
    x = (c * c + a * a - b * b) / (2.0 * c);
    y = sqrt(fmax(a * a - x * x, 0.0));
    ca = fmin(fmax(x / a, -1.0), 1.0);
    cb = fmin(fmax((c - x) / b, -1.0), 1.0);
    area = a * a * acos(ca) + b * b * acos(cb) - c * y;
    return fmin(fmax(area / (NADIR_PI * a * a), 0.0), 1.0);
}

/* Angle between two non-zero vectors, accurate at every size. */
static double angle_between(const double u[3], const double v[3])
{
    double cr[3];
    nadir_vec3_cross(u, v, cr);
    return atan2(nadir_vec3_norm(cr), nadir_vec3_dot(u, v));
}

nadir_status_t nadir_ephem_shadow(const double r_icrf_m[3],
                                  const double r_sun_icrf_m[3],
                                  const double r_moon_icrf_m[3],
                                  double *illum)
{
    double to_sun[3], to_earth[3], to_moon[3];
    double d_sun, d_earth, d_moon, a, hidden;
    if (r_icrf_m == NULL || r_sun_icrf_m == NULL || illum == NULL) {
        return NADIR_EINVAL;
    }
    if (!nadir_body_finite(r_icrf_m, 3) || !nadir_body_finite(r_sun_icrf_m, 3) ||
        (r_moon_icrf_m != NULL && !nadir_body_finite(r_moon_icrf_m, 3))) {
        return NADIR_EINVAL;
    }
    nadir_vec3_axpy(r_sun_icrf_m, -1.0, r_icrf_m, to_sun);
    nadir_vec3_scale(r_icrf_m, -1.0, to_earth);
    d_sun = nadir_vec3_norm(to_sun);
    d_earth = nadir_vec3_norm(to_earth);
    if (!(d_earth > NADIR_EPHEM_R_EARTH_M) || !(d_sun > NADIR_EPHEM_R_SUN_M)) {
        return NADIR_ERANGE;
    }
    d_moon = 0.0;
    if (r_moon_icrf_m != NULL) {
        nadir_vec3_axpy(r_moon_icrf_m, -1.0, r_icrf_m, to_moon);
        d_moon = nadir_vec3_norm(to_moon);
        if (!(d_moon > NADIR_EPHEM_R_MOON_M)) {
            return NADIR_ERANGE;
        }
    }
    /* apparent radii and separation as seen from the satellite (M&G 3.4.2) */
    a = asin(NADIR_EPHEM_R_SUN_M / d_sun);
    hidden = hidden_fraction(a, asin(NADIR_EPHEM_R_EARTH_M / d_earth),
                             angle_between(to_earth, to_sun));
    if (r_moon_icrf_m != NULL) {
        hidden += hidden_fraction(a, asin(NADIR_EPHEM_R_MOON_M / d_moon),
                                  angle_between(to_moon, to_sun));
    }
    *illum = fmin(fmax(1.0 - hidden, 0.0), 1.0);
    return NADIR_OK;
}

nadir_status_t nadir_ephem_solar_flux(const double r_icrf_m[3],
                                      const double r_sun_icrf_m[3],
                                      double *flux_W_m2)
{
    double to_sun[3], q;
    if (r_icrf_m == NULL || r_sun_icrf_m == NULL || flux_W_m2 == NULL) {
        return NADIR_EINVAL;
    }
    if (!nadir_body_finite(r_icrf_m, 3) || !nadir_body_finite(r_sun_icrf_m, 3)) {
        return NADIR_EINVAL;
    }
    nadir_vec3_axpy(r_sun_icrf_m, -1.0, r_icrf_m, to_sun);
    q = nadir_vec3_norm(to_sun);
    if (!(q > NADIR_EPHEM_R_SUN_M)) {
        return NADIR_ERANGE;
    }
    q = NADIR_EPHEM_AU_M / q;
    *flux_W_m2 = NADIR_EPHEM_PHI0_W_M2 * q * q;
    return NADIR_OK;
}
