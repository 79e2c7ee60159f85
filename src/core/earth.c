/*
 * earth.c - Earth orientation, ICRF (GCRS axes) -> ITRS, IAU 2006/2000A
 * CIO-based chain with a truncated nutation series.  See nadir/earth.h.
 *
 * Equations follow the IERS Conventions (2010), IERS Technical Note 36,
 * chapter 5 (cited below as "IERS 2010").  The coefficient tables are data
 * of the published models, generated into earth_nut.h.
 */
#include "nadir/earth.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "nadir/vecmath.h"
#include "body_impl.h"
#include "consts_impl.h"
#include "earth_nut.h"
#include "series_impl.h"

/** Arcseconds to radians. */
#define AS2R 4.848136811095359935899141e-6
/** Units of the nutation table (0.1 uas) to radians. */
#define NUT_UNIT_RAD (AS2R * 1e-7)
/** Units of the s table (0.01 uas) to radians. */
#define S_UNIT_RAD (AS2R * 1e-8)
/** Arcseconds in a full turn. */
#define TURN_AS 1296000.0
/** Seconds in a day. */
#define SECONDS_PER_DAY 86400.0

/* Earth rotation angle, IERS 2010 eq. 5.15:
 * ERA = 2 pi (0.7790572732640 + 1.00273781191135448 Tu), Tu = JD_UT1 - J2000.
 * 1.00273781191135448 Tu = Tu + ERA_FRAC_RATE Tu; the whole days of Tu are
 * whole turns, so only the fractions of the two parts are kept. */
#define ERA_AT_J2000_TURNS 0.7790572732640
#define ERA_FRAC_RATE 0.00273781191135448

/** TIO locator rate, IERS 2010 eq. 5.13: s' = -47 uas t. */
#define SP_RATE_RAD_PER_CY (-47e-6 * AS2R)

/* IAU 2006 adjustments of IAU 2000A nutation (Wallace & Capitaine 2006,
 * A&A 459, 981, eq. 5; IERS 2010 sect. 5.6.3): the J2 rate, factor
 * (1 - 2.7774e-6 t) on both, and 0.4697e-6 on dpsi for the changed J2000
 * obliquity of P03. */
#define NUT_J2_RATE_PER_CY (-2.7774e-6)
#define NUT_PSI_SCALE 0.4697e-6

/** Largest |X|, |Y| accepted by nadir_earth_cirs_from_xys. */
#define MAX_CIP_XY 0.05
/** Largest |s| accepted by nadir_earth_cirs_from_xys, rad. */
#define MAX_CIO_S_RAD 1e-6

/** Number of fundamental arguments (Delaunay 5, planetary 8, p_A). */
#define N_FUND FA_COUNT
/** Planetary-series arguments: indices into the fundamental set. */
static const uint8_t PL_ARG_INDEX[13] = {0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
                                         12, 13};
/** Luni-solar and s series arguments: l, l', F, D, Om. */
static const uint8_t LS_ARG_INDEX[5] = {0, 1, 2, 3, 4};

/*
 * Fundamental arguments at t (TT Julian centuries from J2000), rad:
 * fa[0..4] l, l', F, D, Om (IERS 2010 eq. 5.43, Simon et al. 1994, polynomial
 * coefficients in arcsec); fa[5..12] mean longitudes of Mercury..Neptune and
 * fa[13] the general precession in longitude p_A (IERS 2010 eq. 5.44).
 */
static void fundamental_args(double t, double fa[N_FUND])
{
    double l = 485868.249036 +
               t * (1717915923.2178 +
               t * (31.8792 + t * (0.051635 + t * (-0.00024470))));
    double lp = 1287104.79305 +
                t * (129596581.0481 +
                t * (-0.5532 + t * (0.000136 + t * (-0.00001149))));
    double f = 335779.526232 +
               t * (1739527262.8478 +
               t * (-12.7512 + t * (-0.001037 + t * (0.00000417))));
    double d = 1072260.70369 +
               t * (1602961601.2090 +
               t * (-6.3706 + t * (0.006593 + t * (-0.00003169))));
    double om = 450160.398036 +
                t * (-6962890.5431 +
                t * (7.4722 + t * (0.007702 + t * (-0.00005939))));

    /* Reduce to one turn in arcsec first: the polynomials reach ~1e9 arcsec. */
    fa[0] = fmod(l, TURN_AS) * AS2R;
    fa[1] = fmod(lp, TURN_AS) * AS2R;
    fa[2] = fmod(f, TURN_AS) * AS2R;
    fa[3] = fmod(d, TURN_AS) * AS2R;
    fa[4] = fmod(om, TURN_AS) * AS2R;
    fa[5] = fmod(4.402608842 + 2608.7903141574 * t, NADIR_TWO_PI);
    fa[6] = fmod(3.176146697 + 1021.3285546211 * t, NADIR_TWO_PI);
    fa[7] = fmod(1.753470314 + 628.3075849991 * t, NADIR_TWO_PI);
    fa[8] = fmod(6.203480913 + 334.0612426700 * t, NADIR_TWO_PI);
    fa[9] = fmod(0.599546497 + 52.9690962641 * t, NADIR_TWO_PI);
    fa[10] = fmod(0.874016757 + 21.3299104960 * t, NADIR_TWO_PI);
    fa[11] = fmod(5.481293872 + 7.4781598567 * t, NADIR_TWO_PI);
    fa[12] = fmod(5.311886287 + 3.8133035638 * t, NADIR_TWO_PI);
    fa[13] = (0.02438175 + 0.00000538691 * t) * t;
}

/*
 * cos(k a_j), sin(k a_j) for k = 0..FA_KMAX[j] of every fundamental argument,
 * by the angle-addition recurrence: 11 sin/cos pairs instead of one per
 * series term.  The rounding grows as k x 1e-16 (k <= 16): < 1e-14 of a
 * term's amplitude.
 */
static void arg_powers(const double fa[N_FUND], double pc[FA_POW_SIZE],
                       double ps[FA_POW_SIZE])
{
    int j;
    int k;
    for (j = 0; j < N_FUND; j++) {
        int o = FA_POW_OFF[j];
        double c1 = 1.0;
        double s1 = 0.0;
        pc[o] = 1.0;
        ps[o] = 0.0;
        if (FA_KMAX[j] > 0) {
            c1 = cos(fa[j]);
            s1 = sin(fa[j]);
        }
        for (k = 1; k <= FA_KMAX[j]; k++) {
            pc[o + k] = pc[o + k - 1] * c1 - ps[o + k - 1] * s1;
            ps[o + k] = ps[o + k - 1] * c1 + pc[o + k - 1] * s1;
        }
    }
}

/*
 * cos and sin of the argument sum_j n[j] a_{arg[j]}, as the product of the
 * factors exp(i n[j] a) (n = 0 multiplies by the k = 0 entry, 1).
 */
static void term_phase(const int8_t *n, const uint8_t *arg, int count,
                       const double pc[FA_POW_SIZE],
                       const double ps[FA_POW_SIZE], double *c, double *s)
{
    double cr = 1.0;
    double sr = 0.0;
    int j;
    for (j = 0; j < count; j++) { /* bound: N_FUND (callers pass 5 or 13 arguments) */
        int m = n[j];
        int idx;
        double fc;
        double fs;
        double tmp;
        if (m == 0) {
            continue;
        }
        idx = FA_POW_OFF[arg[j]] + (m < 0 ? -m : m);
        fc = pc[idx];
        fs = (m < 0) ? -ps[idx] : ps[idx];
        tmp = cr * fc - sr * fs;
        sr = sr * fc + cr * fs;
        cr = tmp;
    }
    *c = cr;
    *s = sr;
}

/*
 * The series terms of X, Y, s in one order: the luni-solar nutation terms
 * from the smallest to the largest, then the planetary ones, then those of
 * s + XY/2 (the order limits rounding).  Term k of NADIR_XYS_TERMS adds to
 * acc = (dpsi, deps in 0.1 uas, w[0..4] of s + XY/2 in 0.01 uas);
 * nadir_earth_xys_part adds the terms k0..k1-1, so that a caller can spread
 * one evaluation over several calls with the same result to the bit.
 */
#if NUT_LS_TERMS + NUT_PL_TERMS + S_TERMS != NADIR_XYS_TERMS
#error "NADIR_XYS_TERMS (series_impl.h) does not match earth_nut.h"
#endif

void nadir_earth_xys_part(double t, int k0, int k1, double acc[NADIR_XYS_ACC])
{
    double fa[N_FUND];
    double pc[FA_POW_SIZE];
    double ps[FA_POW_SIZE];
    int k;

    if (k0 < 0) {
        k0 = 0;
    }
    if (k1 > NADIR_XYS_TERMS) {
        k1 = NADIR_XYS_TERMS;
    }
    if (k0 >= k1) {
        return;
    }
    fundamental_args(t, fa);
    arg_powers(fa, pc, ps);
    for (k = k0; k < k1; k++) {                   /* bound: NADIR_XYS_TERMS */
        double sa;
        double ca;
        if (k < NUT_LS_TERMS) {
            const struct nut_ls_term *p = &NUT_LS[NUT_LS_TERMS - 1 - k];
            term_phase(p->n, LS_ARG_INDEX, 5, pc, ps, &ca, &sa);
            acc[0] += ((double)p->sp + (double)p->spt * t) * sa + (double)p->cp * ca;
            acc[1] += ((double)p->ce + (double)p->cet * t) * ca + (double)p->se * sa;
        } else if (k < NUT_LS_TERMS + NUT_PL_TERMS) {
            const struct nut_pl_term *p =
                &NUT_PL[NUT_LS_TERMS + NUT_PL_TERMS - 1 - k];
            term_phase(p->n, PL_ARG_INDEX, 13, pc, ps, &ca, &sa);
            acc[0] += (double)p->sp * sa + (double)p->cp * ca;
            acc[1] += (double)p->se * sa + (double)p->ce * ca;
        } else {
            const struct s_term *p = &S_SERIES[NADIR_XYS_TERMS - 1 - k];
            term_phase(p->n, LS_ARG_INDEX, 5, pc, ps, &ca, &sa);
            acc[2 + p->k] += (double)p->sc * sa + (double)p->cc * ca;
        }
    }
}

/*
 * Model X, Y (no dX, dY) and s at t from the summed series.  X, Y are the
 * first two elements of the third row of the bias-precession-nutation
 * matrix in the Fukushima-Williams form NPB = R1(-(eps_A + deps))
 * R3(-(psi_b + dpsi)) R1(phi_b) R3(gamma_b) (IERS 2010 sect. 5.6.4; P03
 * angles of Hilton et al. 2006): with e = eps_A + deps, p = psi_b + dpsi,
 *   u = sin e sin p,  v = sin e cos p cos phi_b - cos e sin phi_b,
 *   X = u cos gamma_b - v sin gamma_b,  Y = u sin gamma_b + v cos gamma_b.
 * The nutation is the truncated IAU 2000A with the IAU 2006 adjustments;
 * s + XY/2 is IERS 2010 Table 5.2d, truncated.
 */
void nadir_earth_xys_finish(double t, const double acc[NADIR_XYS_ACC], double *x,
                            double *y, double *s)
{
    double fj2 = NUT_J2_RATE_PER_CY * t;
    double dp = acc[0] * NUT_UNIT_RAD;
    double de = acc[1] * NUT_UNIT_RAD;
    double dpsi;
    double deps;
    double gamb;
    double phib;
    double psib;
    double epsa;
    double se;
    double ce;
    double u;
    double v;
    double poly = 0.0;
    int i;

    /* Wallace & Capitaine 2006 eq. 5. */
    dpsi = dp + dp * (NUT_PSI_SCALE + fj2);
    deps = de + de * fj2;

    /* IAU 2006 (P03) Fukushima-Williams angles, arcsec (Hilton et al.
     * 2006, Celest. Mech. Dyn. Astr. 94, 351; IERS 2010 sect. 5.6.4). */
    gamb = (-0.052928 +
            t * (10.556378 +
            t * (0.4932044 +
            t * (-0.00031238 + t * (-0.000002788 + t * 0.0000000260))))) *
           AS2R;
    phib = (84381.412819 +
            t * (-46.811016 +
            t * (0.0511268 +
            t * (0.00053289 + t * (-0.000000440 + t * (-0.0000000176)))))) *
           AS2R;
    psib = (-0.041775 +
            t * (5038.481484 +
            t * (1.5584175 +
            t * (-0.00018522 + t * (-0.000026452 + t * (-0.0000000148)))))) *
           AS2R;
    /* IAU 2006 (P03) mean obliquity of date (Hilton et al. 2006; IERS
     * 2010 sect. 5.6.4). */
    epsa = (84381.406 +
            t * (-46.836769 +
            t * (-0.0001831 +
            t * (0.00200340 + t * (-0.000000576 + t * (-0.0000000434)))))) *
           AS2R;

    se = sin(epsa + deps);
    ce = cos(epsa + deps);
    u = se * sin(psib + dpsi);
    v = se * cos(psib + dpsi) * cos(phib) - ce * sin(phib);
    *x = u * cos(gamb) - v * sin(gamb);
    *y = u * sin(gamb) + v * cos(gamb);
    for (i = 5; i >= 0; i--) {
        poly = poly * t + S_POLY_UAS[i];
    }
    *s = poly * (AS2R * 1e-6) +
         (acc[2] + t * (acc[3] + t * (acc[4] + t * (acc[5] + t * acc[6])))) *
             S_UNIT_RAD
         - 0.5 * (*x) * (*y);
}

static void model_xys(double t, double *x, double *y, double *s)
{
    double acc[NADIR_XYS_ACC] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    nadir_earth_xys_part(t, 0, NADIR_XYS_TERMS, acc);
    nadir_earth_xys_finish(t, acc, x, y, s);
}

/* Julian centuries of TT from J2000, keeping the resolution of both parts. */
static double centuries(double tt1, double tt2)
{
    return ((tt1 - NADIR_JD_J2000) + tt2) / NADIR_DAYS_PER_CENTURY;
}

/* Checks shared by the TT-dependent entry points. */
static nadir_status_t check_tt(double tt1, double tt2)
{
    if (!isfinite(tt1) || !isfinite(tt2)) {
        return NADIR_EINVAL;
    }
    if (fabs(centuries(tt1, tt2)) > NADIR_EARTH_MAX_CENTURIES) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

nadir_status_t nadir_earth_centuries(double tt1, double tt2, double *t)
{
    nadir_status_t st = check_tt(tt1, tt2);
    if (st == NADIR_OK) {
        *t = centuries(tt1, tt2);
    }
    return st;
}

static nadir_status_t check_ut1(double tt1, double tt2, double ut1_1,
                                double ut1_2)
{
    if (!isfinite(ut1_1) || !isfinite(ut1_2)) {
        return NADIR_EINVAL;
    }
    if (fabs((tt1 - ut1_1) + (tt2 - ut1_2)) * SECONDS_PER_DAY >
        NADIR_EARTH_MAX_TT_UT1_S) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

static nadir_status_t check_pair(double a, double b, double limit)
{
    if (!isfinite(a) || !isfinite(b)) {
        return NADIR_EINVAL;
    }
    if (fabs(a) > limit || fabs(b) > limit) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

/* Worst of two statuses: EINVAL before ERANGE, so a NaN is never reported
 * as merely out of range. */
static nadir_status_t worst(nadir_status_t a, nadir_status_t b)
{
    if (a == NADIR_EINVAL || b == NADIR_EINVAL) {
        return NADIR_EINVAL;
    }
    return (a != NADIR_OK) ? a : b;
}

double nadir_earth_era(double ut1_1, double ut1_2)
{
    double tu = (ut1_1 - NADIR_JD_J2000) + ut1_2;
    double frac = fmod(ut1_1, 1.0) + fmod(ut1_2, 1.0);
    double era = NADIR_TWO_PI * fmod(frac + ERA_AT_J2000_TURNS + ERA_FRAC_RATE * tu,
                               1.0);
    if (era < 0.0) {
        era += NADIR_TWO_PI;
    }
    return era;
}

nadir_status_t nadir_earth_xys(double tt1, double tt2, double dx_rad,
                               double dy_rad, double *x, double *y,
                               double *s)
{
    nadir_status_t st;
    double mx;
    double my;
    double ms;

    if (x == NULL || y == NULL || s == NULL) {
        return NADIR_EINVAL;
    }
    st = worst(check_tt(tt1, tt2),
               check_pair(dx_rad, dy_rad, NADIR_EARTH_MAX_CIP_OFFSET_RAD));
    if (st != NADIR_OK) {
        return st;
    }
    model_xys(centuries(tt1, tt2), &mx, &my, &ms);
    *x = mx + dx_rad;
    *y = my + dy_rad;
    *s = ms;
    return NADIR_OK;
}

/* Q^T = R3(-s) M^T with M of IERS 2010 eq. 5.10, a = 1 / (1 + Z). */
static void cirs_matrix(double x, double y, double s, double q[3][3])
{
    double z = sqrt(1.0 - x * x - y * y);
    double a = 1.0 / (1.0 + z);
    double cs = cos(s);
    double ss = sin(s);
    /* Rows of M^T. */
    double m0[3];
    double m1[3];
    int j;

    m0[0] = 1.0 - a * x * x;
    m0[1] = -a * x * y;
    m0[2] = -x;
    m1[0] = -a * x * y;
    m1[1] = 1.0 - a * y * y;
    m1[2] = -y;
    /* R3(-s) = [[cos s, -sin s, 0], [sin s, cos s, 0], [0, 0, 1]]. */
    for (j = 0; j < 3; j++) {
        q[0][j] = cs * m0[j] - ss * m1[j];
        q[1][j] = ss * m0[j] + cs * m1[j];
    }
    q[2][0] = x;
    q[2][1] = y;
    q[2][2] = z;
}

nadir_status_t nadir_earth_cirs_from_xys(double x, double y, double s,
                                         double icrf_to_cirs[3][3])
{
    if (icrf_to_cirs == NULL || !isfinite(x) || !isfinite(y) ||
        !isfinite(s)) {
        return NADIR_EINVAL;
    }
    if (fabs(x) > MAX_CIP_XY || fabs(y) > MAX_CIP_XY ||
        fabs(s) > MAX_CIO_S_RAD) {
        return NADIR_ERANGE;
    }
    cirs_matrix(x, y, s, icrf_to_cirs);
    return NADIR_OK;
}

nadir_status_t nadir_earth_icrf_to_cirs(double tt1, double tt2,
                                        double dx_rad, double dy_rad,
                                        double icrf_to_cirs[3][3])
{
    double x;
    double y;
    double s;
    nadir_status_t st;

    if (icrf_to_cirs == NULL) {
        return NADIR_EINVAL;
    }
    st = nadir_earth_xys(tt1, tt2, dx_rad, dy_rad, &x, &y, &s);
    if (st != NADIR_OK) {
        return st;
    }
    cirs_matrix(x, y, s, icrf_to_cirs);
    return NADIR_OK;
}

/* W^T = R1(-yp) R2(-xp) R3(s') (IERS 2010 eq. 5.3), with R_i the frame
 * rotations R1(a) = [[1,0,0],[0,c,s],[0,-s,c]] etc. */
static void polar_matrix(double t, double xp, double yp, double w[3][3])
{
    double sp = SP_RATE_RAD_PER_CY * t;
    double c3 = cos(sp);
    double s3 = sin(sp);
    double cx = cos(xp);
    double sx = sin(xp);
    double cy = cos(yp);
    double sy = sin(yp);
    /* A = R2(-xp) R3(s'). */
    double a1[3];
    double a2[3];
    int j;

    w[0][0] = cx * c3;
    w[0][1] = cx * s3;
    w[0][2] = sx;
    a1[0] = -s3;
    a1[1] = c3;
    a1[2] = 0.0;
    a2[0] = -sx * c3;
    a2[1] = -sx * s3;
    a2[2] = cx;
    /* R1(-yp) = [[1,0,0],[0,cy,-sy],[0,sy,cy]]. */
    for (j = 0; j < 3; j++) {
        w[1][j] = cy * a1[j] - sy * a2[j];
        w[2][j] = sy * a1[j] + cy * a2[j];
    }
}

nadir_status_t nadir_earth_tirs_to_itrs(double tt1, double tt2,
                                        double xp_rad, double yp_rad,
                                        double tirs_to_itrs[3][3])
{
    nadir_status_t st;

    if (tirs_to_itrs == NULL) {
        return NADIR_EINVAL;
    }
    st = worst(check_tt(tt1, tt2),
               check_pair(xp_rad, yp_rad, NADIR_EARTH_MAX_POLAR_RAD));
    if (st != NADIR_OK) {
        return st;
    }
    polar_matrix(centuries(tt1, tt2), xp_rad, yp_rad, tirs_to_itrs);
    return NADIR_OK;
}

/* out = W^T R3(era) Q^T; out may alias q. */
static void rotate_chain(double q[3][3], double t, double ut1_1,
                         double ut1_2, double xp, double yp,
                         double out[3][3])
{
    double era = nadir_earth_era(ut1_1, ut1_2);
    double ce = cos(era);
    double se = sin(era);
    double rq[3][3];
    double w[3][3];
    int j;

    /* R3(era) Q^T: R3(a) = [[c, s, 0], [-s, c, 0], [0, 0, 1]]. */
    for (j = 0; j < 3; j++) {
        rq[0][j] = ce * q[0][j] + se * q[1][j];
        rq[1][j] = -se * q[0][j] + ce * q[1][j];
        rq[2][j] = q[2][j];
    }
    polar_matrix(t, xp, yp, w);
    nadir_mat3_mul(w, rq, out);
}

static nadir_status_t check_rotation_inputs(double tt1, double tt2,
                                            double ut1_1, double ut1_2,
                                            double xp_rad, double yp_rad)
{
    nadir_status_t st = check_tt(tt1, tt2);
    nadir_status_t su = check_ut1(tt1, tt2, ut1_1, ut1_2);
    nadir_status_t sp = check_pair(xp_rad, yp_rad, NADIR_EARTH_MAX_POLAR_RAD);
    return worst(worst(st, su), sp);
}

nadir_status_t nadir_earth_icrf_to_itrs_q(double icrf_to_cirs[3][3],
                                          double tt1, double tt2,
                                          double ut1_1, double ut1_2,
                                          double xp_rad, double yp_rad,
                                          double icrf_to_itrs[3][3])
{
    nadir_status_t st;

    if (icrf_to_cirs == NULL || icrf_to_itrs == NULL ||
        !nadir_body_finite(&icrf_to_cirs[0][0], 9)) {
        return NADIR_EINVAL;
    }
    st = check_rotation_inputs(tt1, tt2, ut1_1, ut1_2, xp_rad, yp_rad);
    if (st != NADIR_OK) {
        return st;
    }
    rotate_chain(icrf_to_cirs, centuries(tt1, tt2), ut1_1, ut1_2, xp_rad,
                 yp_rad, icrf_to_itrs);
    return NADIR_OK;
}

nadir_status_t nadir_earth_icrf_to_itrs(double tt1, double tt2,
                                        double ut1_1, double ut1_2,
                                        double xp_rad, double yp_rad,
                                        double dx_rad, double dy_rad,
                                        double icrf_to_itrs[3][3])
{
    nadir_status_t st;
    double x;
    double y;
    double s;
    double q[3][3];

    if (icrf_to_itrs == NULL) {
        return NADIR_EINVAL;
    }
    st = worst(check_rotation_inputs(tt1, tt2, ut1_1, ut1_2, xp_rad, yp_rad),
               check_pair(dx_rad, dy_rad, NADIR_EARTH_MAX_CIP_OFFSET_RAD));
    if (st != NADIR_OK) {
        return st;
    }
    model_xys(centuries(tt1, tt2), &x, &y, &s);
    cirs_matrix(x + dx_rad, y + dy_rad, s, q);
    rotate_chain(q, centuries(tt1, tt2), ut1_1, ut1_2, xp_rad, yp_rad,
                 icrf_to_itrs);
    return NADIR_OK;
}

nadir_status_t nadir_earth_omega_itrs(double xp_rad, double yp_rad,
                                      double w_itrs_rad_s[3])
{
    nadir_status_t st;
    double cx;

    if (w_itrs_rad_s == NULL) {
        return NADIR_EINVAL;
    }
    st = check_pair(xp_rad, yp_rad, NADIR_EARTH_MAX_POLAR_RAD);
    if (st != NADIR_OK) {
        return st;
    }
    /* CIP in the ITRS: W^T e_z (third column of polar_matrix). */
    cx = cos(xp_rad);
    w_itrs_rad_s[0] = NADIR_EARTH_ERA_RATE_RAD_S * sin(xp_rad);
    w_itrs_rad_s[1] = NADIR_EARTH_ERA_RATE_RAD_S * (-sin(yp_rad) * cx);
    w_itrs_rad_s[2] = NADIR_EARTH_ERA_RATE_RAD_S * (cos(yp_rad) * cx);
    return NADIR_OK;
}

static int pv_inputs_ok(double m[3][3], const double w[3],
                        const double r[3], const double v[3],
                        const double *ro, const double *vo)
{
    if (m == NULL || w == NULL || r == NULL || v == NULL || ro == NULL ||
        vo == NULL) {
        return 0;
    }
    return nadir_body_finite(&m[0][0], 9) && nadir_body_finite(w, 3) && nadir_body_finite(r, 3) &&
           nadir_body_finite(v, 3);
}

nadir_status_t nadir_earth_pv_icrf_to_itrs(double icrf_to_itrs[3][3],
                                           const double w_itrs_rad_s[3],
                                           const double r_icrf_m[3],
                                           const double v_icrf_m_s[3],
                                           double r_itrs_m[3],
                                           double v_itrs_m_s[3])
{
    double r[3];
    double v[3];
    double wxr[3];

    if (!pv_inputs_ok(icrf_to_itrs, w_itrs_rad_s, r_icrf_m, v_icrf_m_s,
                      r_itrs_m, v_itrs_m_s)) {
        return NADIR_EINVAL;
    }
    /* Transport theorem: d/dt (R r) = R v - w x (R r), w in ITRS axes. */
    nadir_mat3_mul_vec(icrf_to_itrs, r_icrf_m, r);
    nadir_mat3_mul_vec(icrf_to_itrs, v_icrf_m_s, v);
    nadir_vec3_cross(w_itrs_rad_s, r, wxr);
    nadir_vec3_axpy(v, -1.0, wxr, v);
    if (!isfinite(r[0] + r[1] + r[2] + v[0] + v[1] + v[2])) {
        return NADIR_ERANGE;    /* finite inputs so large the products overflow */
    }
    r_itrs_m[0] = r[0];
    r_itrs_m[1] = r[1];
    r_itrs_m[2] = r[2];
    v_itrs_m_s[0] = v[0];
    v_itrs_m_s[1] = v[1];
    v_itrs_m_s[2] = v[2];
    return NADIR_OK;
}

nadir_status_t nadir_earth_pv_itrs_to_icrf(double icrf_to_itrs[3][3],
                                           const double w_itrs_rad_s[3],
                                           const double r_itrs_m[3],
                                           const double v_itrs_m_s[3],
                                           double r_icrf_m[3],
                                           double v_icrf_m_s[3])
{
    double r[3];
    double v[3];
    double wxr[3];

    if (!pv_inputs_ok(icrf_to_itrs, w_itrs_rad_s, r_itrs_m, v_itrs_m_s,
                      r_icrf_m, v_icrf_m_s)) {
        return NADIR_EINVAL;
    }
    nadir_vec3_cross(w_itrs_rad_s, r_itrs_m, wxr);
    nadir_vec3_axpy(v_itrs_m_s, 1.0, wxr, wxr);
    nadir_mat3_tmul_vec(icrf_to_itrs, r_itrs_m, r);
    nadir_mat3_tmul_vec(icrf_to_itrs, wxr, v);
    if (!isfinite(r[0] + r[1] + r[2] + v[0] + v[1] + v[2])) {
        return NADIR_ERANGE;    /* finite inputs so large the products overflow */
    }
    r_icrf_m[0] = r[0];
    r_icrf_m[1] = r[1];
    r_icrf_m[2] = r[2];
    v_icrf_m_s[0] = v[0];
    v_icrf_m_s[1] = v[1];
    v_icrf_m_s[2] = v[2];
    return NADIR_OK;
}
