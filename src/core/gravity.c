/*
 * gravity.c - point mass, closed-form zonal field and the fully normalised
 * spherical-harmonic field (Cunningham recursion), and the compiled-in
 * EGM2008 model.  The ICGEM parser lives in gravity_gfc.c.
 */
#include <math.h>
#include <stddef.h>

#include "nadir/envelope.h"
#include "nadir/gravity.h"
#include "nadir/vecmath.h"

#include "body_impl.h"
#include "gravity_egm.h"
#include "gravity_impl.h"
#include "gravity_factors.h"

#if NADIR_MAX_GRAVITY_DEGREE > GRAVITY_FACTOR_DEGREE
#error "NADIR_MAX_GRAVITY_DEGREE exceeds the factor tables: rerun tests/data/gravity/make_tables.py with FACTOR_DEGREE raised"
#endif

/* One order of Vbar or Wbar, degrees 0..NADIR_MAX_GRAVITY_DEGREE + 1 (the
 * acceleration of degree n needs degree n + 1). */
#define COL_LEN (NADIR_MAX_GRAVITY_DEGREE + 2)


nadir_status_t nadir_gravity_accel_point_mass(double gm_m3_s2,
                                              const double r_m[3],
                                              double a_m_s2[3],
                                              double *u_m2_s2)
{
    double x, y, z, rn, g;

    if (r_m == NULL || a_m_s2 == NULL) {
        return NADIR_EINVAL;
    }
    if (!isfinite(gm_m3_s2) || !(gm_m3_s2 > 0.0) || !nadir_body_finite(r_m, 3)) {
        return NADIR_EINVAL;
    }
    rn = nadir_vec3_norm(r_m);
    if (!(rn > 0.0) || rn > NADIR_GRAVITY_MAX_R_M) {
        return NADIR_ERANGE;
    }
    x = r_m[0];
    y = r_m[1];
    z = r_m[2];
    /* a = -GM/r^2 rhat (Montenbruck & Gill eq. 3.1), formed as GM/r^2
     * times the unit vector so that r^3 never overflows. */
    g = gm_m3_s2 / (rn * rn);
    a_m_s2[0] = -g * (x / rn);
    a_m_s2[1] = -g * (y / rn);
    a_m_s2[2] = -g * (z / rn);
    if (u_m2_s2 != NULL) {
        *u_m2_s2 = gm_m3_s2 / rn;
    }
    return NADIR_OK;
}

/*
 * Zonal field in closed form.  With u = z/r,
 *   grad(P_n(u) / r^(n+1)) = r^-(n+2) [ -((n+1) P_n + u P'_n) rhat + P'_n zhat ]
 * and (n+1) P_n + u P'_n = P'_{n+1} (differentiate Bonnet's recurrence
 * (n+1) P_{n+1} = (2n+1) u P_n - n P_{n-1} and use
 * P'_{n+1} - P'_{n-1} = (2n+1) P_n), so for U_n = -GM J_n R^n P_n / r^(n+1)
 *   a_n = GM/r^2 J_n (R/r)^n [ P'_{n+1}(u) rhat - P'_n(u) zhat ].
 * P_n, P'_n from the explicit polynomials (Abramowitz & Stegun Table 22.9),
 * in Horner form.
 */
nadir_status_t nadir_gravity_accel_zonal(double gm_m3_s2, double radius_m,
                                         const double *j, int degree,
                                         const double r_itrs_m[3],
                                         double a_itrs_m_s2[3],
                                         double *u_m2_s2)
{
    double x, y, z, rn, u, u2, t, tn, g, sr, sz, su;
    double dp[NADIR_GRAVITY_ZONAL_MAX + 2];  /* P'_n(u), n = 0..7 */
    double p[NADIR_GRAVITY_ZONAL_MAX + 1];   /* P_n(u), n = 0..6 */
    int n;

    if (r_itrs_m == NULL || a_itrs_m_s2 == NULL) {
        return NADIR_EINVAL;
    }
    if (degree < 0 || degree > NADIR_GRAVITY_ZONAL_MAX) {
        return NADIR_ERANGE;
    }
    if (degree >= 2 && j == NULL) {
        return NADIR_EINVAL;
    }
    if (!isfinite(gm_m3_s2) || !(gm_m3_s2 > 0.0) || !isfinite(radius_m) ||
        !(radius_m > 0.0) || !nadir_body_finite(r_itrs_m, 3)) {
        return NADIR_EINVAL;
    }
    /* bound: degree <= NADIR_GRAVITY_ZONAL_MAX (checked above) */
    for (n = 2; n <= degree; n++) {
        if (!isfinite(j[n - 2])) {
            return NADIR_EINVAL;
        }
        if (fabs(j[n - 2]) > NADIR_MAX_ZONAL_J) {
            return NADIR_ERANGE;
        }
    }
    if (gm_m3_s2 > NADIR_MAX_GM_M3_S2) {
        return NADIR_ERANGE;
    }
    rn = nadir_vec3_norm(r_itrs_m);
    if (!(rn >= NADIR_GRAVITY_MIN_R_FRACTION * radius_m) ||
        rn > NADIR_GRAVITY_MAX_R_M) {
        return NADIR_ERANGE;
    }
    x = r_itrs_m[0] / rn;
    y = r_itrs_m[1] / rn;
    z = r_itrs_m[2] / rn;
    u = z;
    u2 = u * u;

    p[0] = 1.0;
    p[1] = u;
    p[2] = 0.5 * (3.0 * u2 - 1.0);
    p[3] = 0.5 * u * (5.0 * u2 - 3.0);
    p[4] = 0.125 * ((35.0 * u2 - 30.0) * u2 + 3.0);
    p[5] = 0.125 * u * ((63.0 * u2 - 70.0) * u2 + 15.0);
    p[6] = 0.0625 * (((231.0 * u2 - 315.0) * u2 + 105.0) * u2 - 5.0);
    dp[0] = 0.0;
    dp[1] = 1.0;
    dp[2] = 3.0 * u;
    dp[3] = 1.5 * (5.0 * u2 - 1.0);
    dp[4] = 2.5 * u * (7.0 * u2 - 3.0);
    dp[5] = 1.875 * ((21.0 * u2 - 14.0) * u2 + 1.0);
    dp[6] = 2.625 * u * ((33.0 * u2 - 30.0) * u2 + 5.0);
    dp[7] = 0.4375 * (((429.0 * u2 - 495.0) * u2 + 135.0) * u2 - 5.0);

    /* Sum the small terms first, then add the central term. */
    t = radius_m / rn;
    tn = t;
    sr = 0.0;
    sz = 0.0;
    su = 0.0;
    for (n = 2; n <= degree; n++) { /* bound: degree <= NADIR_GRAVITY_ZONAL_MAX */
        double jt;
        tn *= t;
        jt = j[n - 2] * tn;
        sr += jt * dp[n + 1];
        sz += jt * dp[n];
        su += jt * p[n];
    }
    g = gm_m3_s2 / (rn * rn);
    a_itrs_m_s2[0] = g * (sr * x - x);
    a_itrs_m_s2[1] = g * (sr * y - y);
    a_itrs_m_s2[2] = g * ((sr * z - sz) - z);
    if (u_m2_s2 != NULL) {
        *u_m2_s2 = gm_m3_s2 / rn * (1.0 - su);
    }
    return NADIR_OK;
}

/*
 * One order m of Vbar and Wbar for degrees m..nmax, from the sectoral
 * values at n = m, by the normalised forward column recursion (used alone
 * for order 0; the other orders run the same step inside add_order0 and
 * add_order)
 *   Vbar_nm = a_nm zt Vbar_{n-1,m} - b_nm rho2 Vbar_{n-2,m},
 *   a_nm = sqrt((2n+1)(2n-1) / ((n-m)(n+m))),
 *   b_nm = sqrt((2n+1)(n+m-1)(n-m-1) / ((n-m)(n+m)(2n-3))),
 * i.e. Montenbruck & Gill eq. (3.30) with the normalisation ratios
 * N_nm/N_{n-1,m}, N_nm/N_{n-2,m} folded in (the a_nm, b_nm of Holmes &
 * Featherstone 2002).  zt = z R/r^2, rho2 = R^2/r^2.  a_nm, b_nm come from
 * gravity_factors.h.  Entries below m are not touched (never read).
 * Loop bound: nmax <= NADIR_MAX_GRAVITY_DEGREE + 1.
 */
static void fill_order(int m, int nmax, double zt, double rho2, double vmm,
                       double wmm, double *v, double *w)
{
    const double *ca = gravity_col_a + GRAVITY_COL(m, GRAVITY_TOP_V) - m;
    const double *cb = gravity_col_b + GRAVITY_COL(m, GRAVITY_TOP_V) - m;
    int n;

    v[m] = vmm;
    w[m] = wmm;
    if (m + 1 > nmax) {
        return;
    }
    /* b_{m+1,m} = 0 */
    v[m + 1] = ca[m + 1] * zt * vmm;
    w[m + 1] = ca[m + 1] * zt * wmm;
    for (n = m + 2; n <= nmax; n++) {
        double an = ca[n] * zt;
        double bn = cb[n] * rho2;
        v[n] = an * v[n - 1] - bn * v[n - 2];
        w[n] = an * w[n - 1] - bn * w[n - 2];
    }
}

/*
 * Acceleration sums of Montenbruck & Gill eq. (3.33) in normalised form.
 * With Cbar = C/N_nm and Vbar = N V, each term C_nm V_{n+1,k} becomes
 * Cbar_nm Vbar_{n+1,k} N_nm / N_{n+1,k}; with beta_n = sqrt((2n+1)/(2n+3)):
 *   z: (n-m+1) N_nm/N_{n+1,m}               = beta_n sqrt((n+m+1)(n-m+1))
 *   m+1 (x, y), 1/2 N_nm/N_{n+1,m+1}        = beta_n sqrt((n+m+1)(n+m+2)) / 2
 *       (m = 0: eq. 3.33 has no 1/2 there and N_n0/N_{n+1,1} carries
 *        1/sqrt(2): beta_n sqrt((n+1)(n+2)/2))
 *   m-1 (x, y), 1/2 (n-m+2)!/(n-m)! N_nm/N_{n+1,m-1}
 *                                            = beta_n sqrt((n-m+1)(n-m+2)) / 2
 *       (times sqrt(2) for m = 1, where N_{n+1,0} lacks the factor 2)
 * These are gravity_acc_z, gravity_acc_p, gravity_acc_m.  The sums are in
 * units of GM/R^2.  Loop bound: degree <= NADIR_MAX_GRAVITY_DEGREE.
 */
typedef struct {
    double ax, ay, az;
} sums_t;

/*
 * The terms of order 0, while order 1 is built from its sectoral value
 * (fused so that the latency of the recursion hides behind the sums).
 * v0: order 0 (Vbar; Wbar_n0 = 0), complete to degree + 1.  v1, w1:
 * order 1, filled here for degrees 1..degree + 1 (entry 0 set to 0).
 */
static void add_order0(const nadir_gravity_model_t *model, int degree,
                       double zt, double rho2, double v11, double w11,
                       const double *v0, double *v1, double *w1, sums_t *acc)
{
    const double *kp = gravity_acc_p;  /* order 0 starts the tables */
    const double *kz = gravity_acc_z;
    const double *ca = gravity_col_a + GRAVITY_COL(1, GRAVITY_TOP_V) - 1;
    const double *cb = gravity_col_b + GRAVITY_COL(1, GRAVITY_TOP_V) - 1;
    double ax = 0.0, ay = 0.0, az = 0.0;
    int n;

    v1[0] = 0.0;
    w1[0] = 0.0;
    v1[1] = v11;
    w1[1] = w11;
    for (n = 1; n <= degree; n++) { /* bound: degree <= NADIR_MAX_GRAVITY_DEGREE */
        double c = model->c[NADIR_GRAVITY_INDEX(n, 0)];
        double an = ca[n + 1] * zt, bn = cb[n + 1] * rho2;
        v1[n + 1] = an * v1[n] - bn * v1[n - 1];
        w1[n + 1] = an * w1[n] - bn * w1[n - 1];
        ax -= kp[n] * c * v1[n + 1];
        ay -= kp[n] * c * w1[n + 1];
        az -= kz[n] * c * v0[n + 1];
    }
    acc->ax += ax;
    acc->ay += ay;
    acc->az += az;
}

/*
 * The terms of order m >= 1, while order m + 1 is built from its sectoral
 * value vkk, wkk.  vm, wm: order m - 1 and v0, w0: order m, complete to
 * degree + 1; vp, wp: order m + 1, filled here for degrees m + 1..degree + 1
 * (entry m set to 0 so that the first step, whose b is 0, reads no garbage).
 */
static void add_order(const nadir_gravity_model_t *model, int degree, int m,
                      double zt, double rho2, double vkk, double wkk,
                      const double *vm, const double *wm, const double *v0,
                      const double *w0, double *vp, double *wp, sums_t *acc)
{
    const int off = GRAVITY_COL(m, GRAVITY_TOP_A) - m;
    const double *kp = gravity_acc_p + off;
    const double *km = gravity_acc_m + off;
    const double *kz = gravity_acc_z + off;
    const int offv = GRAVITY_COL(m + 1, GRAVITY_TOP_V) - (m + 1);
    const double *ca = gravity_col_a + offv;
    const double *cb = gravity_col_b + offv;
    const double *cc = model->c;
    const double *ss = model->s;
    double ax = 0.0, ay = 0.0, az = 0.0;
    int n, k = NADIR_GRAVITY_INDEX(m, m);

    vp[m] = 0.0;
    wp[m] = 0.0;
    vp[m + 1] = vkk;
    wp[m + 1] = wkk;
    for (n = m; n <= degree; n++) { /* bound: degree <= NADIR_MAX_GRAVITY_DEGREE */
        double c = cc[k], s = ss[k];
        double vmn, wmn, vpn, wpn;
        if (n > m) {
            double an = ca[n + 1] * zt, bn = cb[n + 1] * rho2;
            vp[n + 1] = an * vp[n] - bn * vp[n - 1];
            wp[n + 1] = an * wp[n] - bn * wp[n - 1];
        }
        vmn = vm[n + 1];
        wmn = wm[n + 1];
        vpn = vp[n + 1];
        wpn = wp[n + 1];
        ax += km[n] * (c * vmn + s * wmn) - kp[n] * (c * vpn + s * wpn);
        ay += km[n] * (s * vmn - c * wmn) - kp[n] * (c * wpn - s * vpn);
        az -= kz[n] * (c * v0[n + 1] + s * w0[n + 1]);
        k += n + 1;  /* NADIR_GRAVITY_INDEX(n + 1, m) */
    }
    acc->ax += ax;
    acc->ay += ay;
    acc->az += az;
}

/* Potential sum of order m, sum_n Cbar Vbar + Sbar Wbar (units GM/R). */
static double potential_order(const nadir_gravity_model_t *model, int degree,
                              int m, const double *v0, const double *w0)
{
    double u = 0.0;
    int n;
    /* bound: degree <= NADIR_MAX_GRAVITY_DEGREE */
    for (n = (m > 1) ? m : 1; n <= degree; n++) {
        int k = NADIR_GRAVITY_INDEX(n, m);
        u += model->c[k] * v0[n] + model->s[k] * w0[n];
    }
    return u;
}

nadir_status_t nadir_gravity_work_begin(nadir_gravity_work_t *g,
                                        const nadir_gravity_model_t *model, int degree,
                                        int order, const double r_itrs_m[3], int want_u)
{
    double gm, radius, rn;

    if (model == NULL || r_itrs_m == NULL) {
        return NADIR_EINVAL;
    }
    gm = model->gm_m3_s2;
    radius = model->radius_m;
    if (!isfinite(gm) || !(gm > 0.0) || !isfinite(radius) ||
        !(radius > 0.0) || model->degree < 0 ||
        model->degree > NADIR_MAX_GRAVITY_DEGREE || !nadir_body_finite(r_itrs_m, 3)) {
        return NADIR_EINVAL;
    }
    if (degree < 0 || degree > model->degree || order < 0 ||
        order > degree) {
        return NADIR_ERANGE;
    }
    rn = nadir_vec3_norm(r_itrs_m);
    if (!(rn >= NADIR_GRAVITY_MIN_R_FRACTION * radius) ||
        rn > NADIR_GRAVITY_MAX_R_M) {
        return NADIR_ERANGE;
    }
    g->x = r_itrs_m[0];
    g->y = r_itrs_m[1];
    g->z = r_itrs_m[2];
    g->rn = rn;
    g->degree = degree;
    g->order = order;
    g->want_u = want_u;

    /* Scaled coordinates of the recursion (Montenbruck & Gill 3.30-3.31). */
    g->rr = radius / rn;
    g->xt = g->x * (g->rr / rn);
    g->yt = g->y * (g->rr / rn);
    g->zt = g->z * (g->rr / rn);
    g->rho2 = g->rr * g->rr;

    /* Order 0 from Vbar_00 = R/r, Wbar_00 = 0; order 1 from the sectoral
     * Vbar_11 = sqrt(3) xt Vbar_00, Wbar_11 = sqrt(3) yt Vbar_00, built
     * while the order-0 terms are summed. */
    {
        sums_t acc = {0.0, 0.0, 0.0};
        fill_order(0, degree + 1, g->zt, g->rho2, g->rr, 0.0, g->v[0], g->w[0]);
        add_order0(model, degree, g->zt, g->rho2, gravity_sect[1] * g->xt * g->rr,
                   gravity_sect[1] * g->yt * g->rr, g->v[0], g->v[1], g->w[1], &acc);
        g->ax = acc.ax;
        g->ay = acc.ay;
        g->az = acc.az;
    }
    g->u = 0.0;
    if (want_u) {
        g->u += potential_order(model, degree, 0, g->v[0], g->w[0]);
    }
    g->m = 1;
    return NADIR_OK;
}

int nadir_gravity_work_run(nadir_gravity_work_t *g, const nadir_gravity_model_t *model,
                           int orders)
{
    int k;
    for (k = 0; k < orders && g->m <= g->order; k++) { /* bound: NADIR_MAX_GRAVITY_DEGREE */
        int m = g->m;
        const double *v0 = g->v[m % 3];
        const double *w0 = g->w[m % 3];
        sums_t acc;
        /* Sectoral step (M&G eq. 3.30), normalised by
         * N_kk / N_{k-1,k-1} (2k-1) = sqrt((2k+1)/(2k)) for k = m+1 >= 2. */
        double f = gravity_sect[m + 1];
        double vkk = f * (g->xt * v0[m] - g->yt * w0[m]);
        double wkk = f * (g->xt * w0[m] + g->yt * v0[m]);
        acc.ax = g->ax;
        acc.ay = g->ay;
        acc.az = g->az;
        add_order(model, g->degree, m, g->zt, g->rho2, vkk, wkk, g->v[(m - 1) % 3],
                  g->w[(m - 1) % 3], v0, w0, g->v[(m + 1) % 3], g->w[(m + 1) % 3], &acc);
        g->ax = acc.ax;
        g->ay = acc.ay;
        g->az = acc.az;
        if (g->want_u) {
            g->u += potential_order(model, g->degree, m, v0, w0);
        }
        g->m = m + 1;
    }
    return g->m > g->order;
}

void nadir_gravity_work_finish(const nadir_gravity_work_t *g,
                               const nadir_gravity_model_t *model, double a_itrs_m_s2[3],
                               double *u_m2_s2)
{
    /* Central term apart, added last: -GM Cbar_00 r / r^3. */
    double gm = model->gm_m3_s2, radius = model->radius_m, rn = g->rn;
    double gg = gm / (radius * radius);
    double gc = gm * model->c[0] / (rn * rn);
    a_itrs_m_s2[0] = gg * g->ax - gc * (g->x / rn);
    a_itrs_m_s2[1] = gg * g->ay - gc * (g->y / rn);
    a_itrs_m_s2[2] = gg * g->az - gc * (g->z / rn);
    if (u_m2_s2 != NULL) {
        *u_m2_s2 = gm / radius * g->u + gm * model->c[0] / rn;
    }
}

nadir_status_t nadir_gravity_accel_field(const nadir_gravity_model_t *model,
                                         int degree, int order,
                                         const double r_itrs_m[3],
                                         double a_itrs_m_s2[3],
                                         double *u_m2_s2)
{
    nadir_gravity_work_t g;
    nadir_status_t st;
    if (a_itrs_m_s2 == NULL) {
        return NADIR_EINVAL;
    }
    st = nadir_gravity_work_begin(&g, model, degree, order, r_itrs_m, u_m2_s2 != NULL);
    if (st != NADIR_OK) {
        return st;
    }
    (void)nadir_gravity_work_run(&g, model, NADIR_MAX_GRAVITY_DEGREE + 1);
    nadir_gravity_work_finish(&g, model, a_itrs_m_s2, u_m2_s2);
    return NADIR_OK;
}

static void copy_name(char *dst, const char *src)
{
    size_t i;
    /* cppcheck-suppress arrayIndexOutOfBoundsCond ; src[i] is read only
     * up to src's terminating NUL, which stops the loop */
    for (i = 0; i + 1 < NADIR_GRAVITY_NAME_LEN && src[i] != '\0'; i++) {
        dst[i] = src[i];
    }
    for (; i < NADIR_GRAVITY_NAME_LEN; i++) {
        dst[i] = '\0';
    }
}

nadir_status_t nadir_gravity_load_egm2008(nadir_gravity_model_t *model,
                                          int degree)
{
    int k, kmax;

    if (model == NULL) {
        return NADIR_EINVAL;
    }
    if (degree < 0 || degree > EGM2008_DEGREE) {
        return NADIR_ERANGE;
    }
    if (degree > NADIR_MAX_GRAVITY_DEGREE) {
        return NADIR_ELIMIT;
    }
    copy_name(model->name, EGM2008_NAME);
    model->gm_m3_s2 = EGM2008_GM_M3_S2;
    model->radius_m = EGM2008_RADIUS_M;
    model->degree = degree;
    model->tide_system = NADIR_TIDE_FREE;
    kmax = NADIR_GRAVITY_INDEX(degree + 1, 0);
    for (k = 0; k < NADIR_GRAVITY_NCOEF; k++) {
        model->c[k] = (k < kmax) ? egm2008_cs[k][0] : 0.0;
        model->s[k] = (k < kmax) ? egm2008_cs[k][1] : 0.0;
    }
    return NADIR_OK;
}

nadir_status_t nadir_gravity_check_model(const nadir_gravity_model_t *model)
{
    int n, m, k, nul = 0;

    if (model == NULL) {
        return NADIR_EINVAL;
    }
    if (!isfinite(model->gm_m3_s2) || !(model->gm_m3_s2 > 0.0) ||
        !isfinite(model->radius_m) || !(model->radius_m > 0.0) ||
        model->degree < 0 || model->degree > NADIR_MAX_GRAVITY_DEGREE) {
        return NADIR_EINVAL;
    }
    for (k = 0; k < NADIR_GRAVITY_NAME_LEN; k++) {
        if (model->name[k] == '\0') {
            nul = 1;
        }
    }
    if (!nul) {
        return NADIR_EINVAL;
    }
    /* bound: NADIR_MAX_GRAVITY_DEGREE (checked above) */
    for (n = 0; n <= model->degree; n++) {
        if (model->s[NADIR_GRAVITY_INDEX(n, 0)] != 0.0) {
            return NADIR_EINVAL;
        }
        for (m = 0; m <= n; m++) {
            k = NADIR_GRAVITY_INDEX(n, m);
            if (!isfinite(model->c[k]) || !isfinite(model->s[k])) {
                return NADIR_EINVAL;
            }
        }
    }
    return NADIR_OK;
}
