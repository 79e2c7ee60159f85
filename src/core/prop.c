/*
 * prop.c - the propagator (nadir/prop.h).
 */
#include "nadir/prop.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "body_impl.h"
#include "nadir/envelope.h"
#include "nadir/vecmath.h"
#include "vec_inline.h"
#include "nadir/ephem.h"
#include "orbit_impl.h"

/* y = (q[4], H_I[3], h[NADIR_MAX_WHEELS]) */
#define NY (7 + NADIR_MAX_WHEELS)
/* ceil() guard: a step that turns exactly k * 0.01 rad uses k sub-steps,
 * not k + 1 because of rounding in |w| dt. */
#define SUBSTEP_ROUND_GUARD (1.0 - 1e-12)
#include "compiler.h"
#include "dopri5.h"

/* What the attitude derivative needs during one outer step. */
typedef struct {
    const nadir_prop_t *p;
    double r0[3], v0[3], r1[3], v1[3];  /* orbit end points, ICRF */
    double dt, inv_dt;                   /* outer step, s, and 1 / dt */
    double vhat[3], sun[3];              /* unit vectors, ICRF */
    double q_aero;                       /* 1/2 rho |v_rel|^2, Pa (0: none) */
    double pressure;                     /* radiation pressure, Pa (0: none) */
    double gg3mu;                        /* 3 GM for the gravity gradient (0: none) */
    double tau_c[3];                     /* control torque, Body */
    double tau_m[NADIR_MAX_WHEELS];      /* motor torques of the sub-step */
    size_t ny;
} ctx_t;

void nadir_prop_cfg_default(nadir_prop_cfg_t *cfg)
{
    if (cfg == NULL) {
        return;
    }
    memset(cfg, 0, sizeof *cfg);
    cfg->gm_m3_s2 = NADIR_GM_EARTH_M3_S2;
    cfg->gravity = NADIR_GRAVITY_POINT;
    cfg->torques = 0;
    (void)nadir_gravity_load_egm2008(&cfg->field, NADIR_GRAVITY_EGM2008_DEGREE
                                     < NADIR_MAX_GRAVITY_DEGREE
                                     ? NADIR_GRAVITY_EGM2008_DEGREE
                                     : NADIR_MAX_GRAVITY_DEGREE);
    cfg->degree = cfg->field.degree;
    cfg->re_m = cfg->field.radius_m;
    {
        /* J_n = -sqrt(2n + 1) Cbar_n0 */
        int n;
        for (n = 2; n <= NADIR_GRAVITY_ZONAL_MAX && n <= cfg->field.degree; n++) {
            cfg->zonal_j[n - 2] = -sqrt(2.0 * n + 1.0)
                                  * cfg->field.c[NADIR_GRAVITY_INDEX(n, 0)];
        }
    }
    cfg->cd = 2.2;
    cfg->cr = 1.3;
    cfg->atmos.f107_sfu = 150.0;
    cfg->atmos.f107a_sfu = 150.0;
    cfg->atmos.ap = 15.0;
    cfg->hp_exponent = 4.0;
}

void nadir_env_default(nadir_env_t *env)
{
    if (env == NULL) {
        return;
    }
    env->density_kg_m3 = 0.0;
    env->v_rel_icrf_m_s[0] = env->v_rel_icrf_m_s[1] = env->v_rel_icrf_m_s[2] = 0.0;
    env->sun_icrf[0] = 1.0;
    env->sun_icrf[1] = env->sun_icrf[2] = 0.0;
    env->solar_flux_W_m2 = 0.0;
    env->sun_fraction = 1.0;
}

static int invert_sym3(double m[3][3], double inv[3][3])
{
    /* Adjugate / determinant; m is symmetric positive definite here. */
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    if (!(det > 0.0)) {
        return 0;
    }
    inv[0][0] = c00 / det;
    inv[1][0] = c01 / det;
    inv[2][0] = c02 / det;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
    return 1;
}

/* ---- the input envelope (nadir/envelope.h) ---------------------------- */

/* |v_i| <= lim for i < n (false for NaN). */
static int all_within(const double *v, size_t n, double lim)
{
    size_t i;
    for (i = 0; i < n; i++) {                     /* bound: n <= NY */
        if (!(fabs(v[i]) <= lim)) {
            return 0;
        }
    }
    return 1;
}

/* |v|^2 <= lim^2 (false for NaN and for components that overflow). */
static int norm_within(const double v[3], double lim)
{
    return nadir_vec3_dot(v, v) <= lim * lim;
}

/* The error of a value that failed an envelope check: EINVAL if it is not
 * finite, ERANGE if it is. */
static nadir_status_t bad(const double *v, size_t n)
{
    return nadir_body_finite(v, n) ? NADIR_ERANGE : NADIR_EINVAL;
}

/* Gravity or the gravity gradient uses 1 / |r|. */
static int needs_radius(const nadir_prop_t *p)
{
    return p->cfg.gravity != NADIR_GRAVITY_NONE || (p->cfg.torques & NADIR_TORQUE_GG) != 0;
}

/* A position and velocity inside the envelope: 0 OK, else the error
 * (a zero position with gravity is EINVAL, as a NaN). */
static nadir_status_t check_pv(const nadir_prop_t *p, const double r[3], const double v[3])
{
    double r2 = nadir_vec3_dot(r, r);
    if (!(r2 <= NADIR_MAX_RADIUS_M * NADIR_MAX_RADIUS_M)) {
        return bad(r, 3);
    }
    if (needs_radius(p) && !(r2 >= NADIR_MIN_RADIUS_M * NADIR_MIN_RADIUS_M)) {
        return (r2 > 0.0) ? NADIR_ERANGE : NADIR_EINVAL;
    }
    if (!norm_within(v, NADIR_MAX_SPEED_M_S)) {
        return bad(v, 3);
    }
    return NADIR_OK;
}

nadir_status_t nadir_prop_init(nadir_prop_t *p, const nadir_sc_t *sc,
                               const nadir_prop_cfg_t *cfg)
{
    double ip[3][3], inv[3][3];
    size_t n;
    int i, j;
    nadir_status_t st;
    if (p == NULL || sc == NULL || cfg == NULL) {
        return NADIR_EINVAL;
    }
    if (!isfinite(cfg->gm_m3_s2) || !(cfg->gm_m3_s2 > 0.0)
        || (cfg->torques & ~NADIR_TORQUE_ALL) != 0) {
        return NADIR_EINVAL;
    }
    if (cfg->gm_m3_s2 > NADIR_MAX_GM_M3_S2) {
        return NADIR_ERANGE;
    }
    st = nadir_orbit_check_cfg(cfg);
    if (st != NADIR_OK) {
        return st;
    }
    st = nadir_body_check(sc);
    if (st != NADIR_OK) {
        return st;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            /* symmetrise: the check allowed asymmetry of 1e-9 */
            ip[i][j] = 0.5 * (sc->inertia_kg_m2[i][j] + sc->inertia_kg_m2[j][i]);
        }
    }
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &sc->wheels[n];
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                ip[i][j] -= w->inertia_kg_m2 * w->axis_body[i] * w->axis_body[j];
            }
        }
    }
    if (!invert_sym3(ip, inv)) {
        return NADIR_EINVAL;
    }
    p->sc = *sc;
    p->cfg = *cfg;
    p->gm_central_m3_s2 = (cfg->gravity == NADIR_GRAVITY_FIELD)
                          ? cfg->field.gm_m3_s2 : cfg->gm_m3_s2;
    p->force_sig = nadir_orbit_force_sig(cfg);
    for (n = 0; n < NADIR_MAX_WHEELS; n++) {
        p->wheel_inv_inertia_per_kg_m2[n] =
            (n < sc->n_wheels) ? 1.0 / sc->wheels[n].inertia_kg_m2 : 0.0;
    }
    for (n = 0; n < NADIR_MAX_SURFACES; n++) {
        double *k = p->surface_coef_m2[n];
        k[0] = k[1] = k[2] = k[3] = 0.0;
        p->surface_cp_cross_normal_m[n][0] = 0.0;
        p->surface_cp_cross_normal_m[n][1] = 0.0;
        p->surface_cp_cross_normal_m[n][2] = 0.0;
        if (n < sc->n_surfaces) {
            const nadir_surface_t *f = &sc->surfaces[n];
            k[0] = f->cd * f->area_m2;
            k[1] = f->area_m2 * (1.0 - f->rho_spec);
            k[2] = 2.0 * f->area_m2 * f->rho_spec;
            k[3] = 2.0 * f->area_m2 * f->rho_diff / 3.0;
            nadir_vec3_cross(f->cp_body_m, f->normal_body, p->surface_cp_cross_normal_m[n]);
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            p->inertia_reduced_kg_m2[i][j] = ip[i][j];
            p->inertia_reduced_inv_per_kg_m2[i][j] = inv[i][j];
        }
    }
    memset(&p->work, 0, sizeof p->work);
    return NADIR_OK;
}

nadir_status_t nadir_prop_set_torques(nadir_prop_t *p, uint32_t torques)
{
    uint32_t env_bits = NADIR_TORQUE_AERO | NADIR_TORQUE_SRP;
    if (p == NULL || (torques & ~NADIR_TORQUE_ALL) != 0) {
        return NADIR_EINVAL;
    }
    if (((torques ^ p->cfg.torques) & env_bits) != 0) {
        /* what the next node's environment holds depends on these */
        nadir_orbit_forget_next(&p->work);
    }
    p->cfg.torques = torques;
    return NADIR_OK;
}

nadir_status_t nadir_state_init(nadir_state_t *s, const nadir_prop_t *p,
                                nadir_time_t t, const double r_icrf_m[3],
                                const double v_icrf_m_s[3],
                                const double q_icrf_body[4],
                                const double w_body_rad_s[3],
                                const double wheel_speed_rad_s[])
{
    double q[4], qn, r[3], v[3], wb[3], sp[NADIR_MAX_WHEELS];
    size_t n, nw;
    nadir_status_t st;
    if (s == NULL || p == NULL || r_icrf_m == NULL || v_icrf_m_s == NULL
        || q_icrf_body == NULL || w_body_rad_s == NULL) {
        return NADIR_EINVAL;
    }
    nw = p->sc.n_wheels;
    if (nw > NADIR_MAX_WHEELS || (nw > 0 && wheel_speed_rad_s == NULL)) {
        return NADIR_EINVAL;
    }
    if (!nadir_body_finite(r_icrf_m, 3) || !nadir_body_finite(v_icrf_m_s, 3)
        || !nadir_body_finite(q_icrf_body, 4)
        || !nadir_body_finite(w_body_rad_s, 3)
        || (nw > 0 && !nadir_body_finite(wheel_speed_rad_s, nw))) {
        return NADIR_EINVAL;
    }
    qn = nadir_quat_norm(q_icrf_body);
    if (fabs(qn - 1.0) > NADIR_UNIT_TOL) {
        return NADIR_EINVAL;
    }
    /* the envelope: epoch, position, speed, rate, and each wheel within
     * its own speed limit */
    if (t.tt_ns < NADIR_TIME_TT_NS_MIN || t.tt_ns > NADIR_TIME_TT_NS_MAX) {
        return NADIR_ERANGE;
    }
    st = check_pv(p, r_icrf_m, v_icrf_m_s);
    if (st != NADIR_OK) {
        return st;
    }
    if (!norm_within(w_body_rad_s, NADIR_MAX_RATE_RAD_S)) {
        return NADIR_ERANGE;
    }
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        if (!(fabs(wheel_speed_rad_s[n]) <= p->sc.wheels[n].max_speed_rad_s)) {
            return NADIR_ERANGE;
        }
    }
    /* checks done: copy the inputs (they may point into *s), then build
     * the state in place (no whole state on the stack) */
    nadir_quat_normalize(q_icrf_body, q);
    for (n = 0; n < 3; n++) {
        r[n] = r_icrf_m[n];
        v[n] = v_icrf_m_s[n];
        wb[n] = w_body_rad_s[n];
    }
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        sp[n] = wheel_speed_rad_s[n];
    }
    memset(s, 0, sizeof *s);
    s->t = t;
    for (n = 0; n < 3; n++) {
        s->pos[NADIR_FRAME_ICRF].r_m[n] = r[n];
        s->pos[NADIR_FRAME_ICRF].v_m_s[n] = v[n];
    }
    for (n = 0; n < 4; n++) {
        s->att[NADIR_FRAME_ICRF].q_frame_body[n] = q[n];
    }
    nadir_quat_to_source(q, wb, s->att[NADIR_FRAME_ICRF].w_rad_s);
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &p->sc.wheels[n];
        s->wheel_speed_rad_s[n] = sp[n];
        s->wheel_h_N_m_s[n] = w->inertia_kg_m2 * (sp[n] + nadir_vec3_dot(w->axis_body, wb));
    }
    s->valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF);
    return NADIR_OK;
}

nadir_status_t nadir_state_w_body(const nadir_state_t *s,
                                  double w_body_rad_s[3])
{
    if (s == NULL || w_body_rad_s == NULL) {
        return NADIR_EINVAL;
    }
    nadir_quat_to_body(s->att[NADIR_FRAME_ICRF].q_frame_body,
                       s->att[NADIR_FRAME_ICRF].w_rad_s, w_body_rad_s);
    return NADIR_OK;
}

/* ---- orbit ------------------------------------------------------------ */

/* Cubic Hermite position at time tau in [0, dt] of the outer step. */
static void orbit_interp(const ctx_t *c, double tau, double r[3])
{
    double s = tau * c->inv_dt;
    double s2 = s * s, s3 = s2 * s;
    double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    double h10 = (s3 - 2.0 * s2 + s) * c->dt;
    double h01 = -2.0 * s3 + 3.0 * s2;
    double h11 = (s3 - s2) * c->dt;
    int i;
    for (i = 0; i < 3; i++) {
        r[i] = h00 * c->r0[i] + h10 * c->v0[i] + h01 * c->r1[i] + h11 * c->v1[i];
    }
}

/* ---- attitude --------------------------------------------------------- */

static double wheel_rel_speed(const nadir_prop_t *p, size_t n, double h,
                              const double wb[3])
{
    return h * p->wheel_inv_inertia_per_kg_m2[n] - nadir_vec3_dot(p->sc.wheels[n].axis_body, wb);
}

static double friction(const nadir_wheel_t *w, double omega)
{
    double sgn = (omega > 0.0) ? 1.0 : ((omega < 0.0) ? -1.0 : 0.0);
    return w->coulomb_N_m * sgn + w->viscous_N_m_s * omega;
}

/* R(q) of any non-zero q: the rotation of q / |q|, from the homogeneous
 * form of nadir_quat_to_dcm (2 / |q|^2 in place of 2), which spares the
 * normalisation of the Runge-Kutta stages' quaternions. */
static inline void dcm_of(const double q[4], double rm[3][3])
{
    double x = q[0], y = q[1], z = q[2], w = q[3];
    double k = 2.0 / (x * x + y * y + z * z + w * w);
    double xx = k * x * x, yy = k * y * y, zz = k * z * z;
    double xy = k * x * y, xz = k * x * z, yz = k * y * z;
    double xw = k * x * w, yw = k * y * w, zw = k * z * w;
    rm[0][0] = 1.0 - (yy + zz);
    rm[0][1] = xy + zw;
    rm[0][2] = xz - yw;
    rm[1][0] = xy - zw;
    rm[1][1] = 1.0 - (xx + zz);
    rm[1][2] = yz + xw;
    rm[2][0] = xz + yw;
    rm[2][1] = yz - xw;
    rm[2][2] = 1.0 - (xx + yy);
}

static inline void cmat_vec(const double m[3][3], const double v[3], double out[3])
{
    out[0] = m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2];
    out[1] = m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2];
    out[2] = m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2];
}

/* Body rate from y = (q, H_I, h): w_B = I'^-1 (R(q) H_I - sum h_n a_n);
 * also returns R(q) and H_B = R H_I. */
static void att_rate(const nadir_prop_t *p, const double y[], double rm[3][3],
                     double hb[3], double wb[3])
{
    const nadir_sc_t *sc = &p->sc;
    double hr[3];
    size_t n;
    dcm_of(y, rm);
    nadir_mat3_mul_vec(rm, y + 4, hb);
    hr[0] = hb[0];
    hr[1] = hb[1];
    hr[2] = hb[2];
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        nadir_vec3_axpy(hr, -y[7 + n], sc->wheels[n].axis_body, hr);
    }
    cmat_vec(p->inertia_reduced_inv_per_kg_m2, hr, wb);
}

/* External torque on the body at time tau into the outer step, Body.
 * The surface sums are the torque-only forms of nadir_body_torque_aero and
 * nadir_body_torque_srp (nadir/body.h): with c_n = n_n . u for a unit direction
 * u, summed over the surfaces facing it,
 *   aero: tau = -1/2 rho |v|^2 (sum cd A c_n p_n) x v_hat,
 *   SRP:  tau = -P [(sum A (1 - rs) c_n p_n) x s
 *                   + sum 2 A c_n (rs c_n + rd / 3) (p_n x n_n)],
 * p_n the centre of pressure; the constant factors per surface are
 * prepared by nadir_prop_init (nadir_prop_t.surf_*). */
static void ext_torque(const ctx_t *c, double tau, double rm[3][3],
                       double tau_ext[3])
{
    const nadir_prop_t *p = c->p;
    const nadir_sc_t *sc = &p->sc;
    double t[3];
    tau_ext[0] = c->tau_c[0];
    tau_ext[1] = c->tau_c[1];
    tau_ext[2] = c->tau_c[2];
    if (c->gg3mu > 0.0) {
        /* tau_G = 3 mu / r^5 (r x I r)  (Hughes 1986, eq. 8.2.7) */
        double r[3], rb[3], ir[3], r2, k;
        orbit_interp(c, tau, r);
        nadir_mat3_mul_vec(rm, r, rb);
        cmat_vec(sc->inertia_kg_m2, rb, ir);
        r2 = nadir_vec3_dot(rb, rb);
        k = c->gg3mu / (r2 * r2 * sqrt(r2));
        nadir_vec3_cross(rb, ir, t);
        nadir_vec3_axpy(tau_ext, k, t, tau_ext);
    }
    if (c->q_aero > 0.0 || c->pressure > 0.0) {
        double vb[3], sb[3], aa[3] = {0.0, 0.0, 0.0}, as[3] = {0.0, 0.0, 0.0};
        double an[3] = {0.0, 0.0, 0.0};
        int aero = c->q_aero > 0.0, srp = c->pressure > 0.0;
        size_t n;
        if (aero) {
            nadir_mat3_mul_vec(rm, c->vhat, vb);
            for (n = 0; n < sc->n_surfaces; n++) {    /* bound: NADIR_MAX_SURFACES */
                const nadir_surface_t *f = &sc->surfaces[n];
                double ca = nadir_vec3_dot(f->normal_body, vb);
                if (ca > 0.0) {
                    nadir_vec3_axpy(aa, p->surface_coef_m2[n][0] * ca, f->cp_body_m, aa);
                }
            }
            nadir_vec3_cross(aa, vb, t);
            nadir_vec3_axpy(tau_ext, -c->q_aero, t, tau_ext);
        }
        if (srp) {
            nadir_mat3_mul_vec(rm, c->sun, sb);
            for (n = 0; n < sc->n_surfaces; n++) {    /* bound: NADIR_MAX_SURFACES */
                const nadir_surface_t *f = &sc->surfaces[n];
                const double *k = p->surface_coef_m2[n];
                double cs = nadir_vec3_dot(f->normal_body, sb);
                if (cs > 0.0) {
                    nadir_vec3_axpy(as, k[1] * cs, f->cp_body_m, as);
                    nadir_vec3_axpy(an, cs * (k[2] * cs + k[3]), p->surface_cp_cross_normal_m[n],
                                    an);
                }
            }
            nadir_vec3_cross(as, sb, t);
            nadir_vec3_axpy(t, 1.0, an, t);
            nadir_vec3_axpy(tau_ext, -c->pressure, t, tau_ext);
        }
    }
}

/* dy/dt of y = (q, H_I, h) at time tau into the outer step.
 *
 * The integrated variables are the attitude, the total angular momentum
 * in ICRF, H_I = R^T (I' w_B + sum h_n a_n), and the wheels' absolute axial
 * momenta h_n.  This is the equation of motion of docs/conventions.md §6 written
 * for H_I: dH_I/dt = R^T tau_ext, because d/dt (R^T H_B) = R^T (H_B_dot +
 * w x H_B) and H_B_dot = tau_ext - w x H_B.  The rate follows from
 * w_B = I'^-1 (R H_I - sum h_n a_n).  Internal torques (motors, friction)
 * then exchange momentum between wheels and body without any truncation
 * error in H_I: the integrator conserves it to rounding, where integrating
 * w_B directly loses ~1e-14 of |H| per step while wheels accelerate. */
static void att_rhs_rate(const ctx_t *c, double tau, const double y[], double rm[3][3],
                         const double wb[3], double dy[])
{
    const nadir_sc_t *sc = &c->p->sc;
    double tau_ext[3];
    size_t n;

    /* q_dot = 1/2 q (x) [w_B, 0]  (docs/conventions.md §3, COSMOS §0.2) */
    dy[0] = 0.5 * (y[3] * wb[0] + y[1] * wb[2] - y[2] * wb[1]);
    dy[1] = 0.5 * (y[3] * wb[1] + y[2] * wb[0] - y[0] * wb[2]);
    dy[2] = 0.5 * (y[3] * wb[2] + y[0] * wb[1] - y[1] * wb[0]);
    dy[3] = -0.5 * (y[0] * wb[0] + y[1] * wb[1] + y[2] * wb[2]);
    ext_torque(c, tau, rm, tau_ext);
    nadir_mat3_tmul_vec(rm, tau_ext, dy + 4);
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &sc->wheels[n];
        double om = wheel_rel_speed(c->p, n, y[7 + n], wb);
        dy[7 + n] = c->tau_m[n] - friction(w, om);
    }
}

static void att_rhs(const ctx_t *c, double tau, const double y[], double dy[])
{
    double rm[3][3], hb[3], wb[3];
    att_rate(c->p, y, rm, hb, wb);
    att_rhs_rate(c, tau, y, rm, wb, dy);
}

/* COSMOS's step 2 (docs/algorithm.md §1.3) at the end of the step: solve
 * I' w_dot = tau_ext - sum hdot_n a_n - w x H for w_dot (Body). */
static void att_accel(const ctx_t *c, double tau, const double y[],
                      double wb[3], double wdot[3])
{
    const nadir_sc_t *sc = &c->p->sc;
    double rm[3][3], hb[3], rhs[3], wxh[3];
    size_t n;
    att_rate(c->p, y, rm, hb, wb);
    ext_torque(c, tau, rm, rhs);
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &sc->wheels[n];
        double hd = c->tau_m[n] - friction(w, wheel_rel_speed(c->p, n, y[7 + n], wb));
        nadir_vec3_axpy(rhs, -hd, w->axis_body, rhs);
    }
    nadir_vec3_cross(wb, hb, wxh);
    nadir_vec3_axpy(rhs, -1.0, wxh, rhs);
    cmat_vec(c->p->inertia_reduced_inv_per_kg_m2, rhs, wdot);
}

NADIR_NOINLINE static void att_substep(const ctx_t *c, double tau0, double y[],
                                      double h, double rm0[3][3], const double wb0[3])
{
    /* The stages written out: one pass over y per stage, the coefficients
     * as constants (b_2 = 0 is left out). */
    double k[DOPRI_STAGES][NY], yt[NY];
    size_t i, ny = c->ny;
    for (i = 0; i < NY; i++) {
        yt[i] = 0.0;                              /* entries past ny: never read */
    }
    att_rhs_rate(c, tau0, y, rm0, wb0, k[0]);    /* the rate of the start */
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        yt[i] = y[i] + h * (dp_a[1][0] * k[0][i]);
    }
    att_rhs(c, tau0 + dp_c[1] * h, yt, k[1]);
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        yt[i] = y[i] + h * (dp_a[2][0] * k[0][i] + dp_a[2][1] * k[1][i]);
    }
    att_rhs(c, tau0 + dp_c[2] * h, yt, k[2]);
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        yt[i] = y[i] + h * (dp_a[3][0] * k[0][i] + dp_a[3][1] * k[1][i]
                            + dp_a[3][2] * k[2][i]);
    }
    att_rhs(c, tau0 + dp_c[3] * h, yt, k[3]);
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        yt[i] = y[i] + h * (dp_a[4][0] * k[0][i] + dp_a[4][1] * k[1][i]
                            + dp_a[4][2] * k[2][i] + dp_a[4][3] * k[3][i]);
    }
    att_rhs(c, tau0 + dp_c[4] * h, yt, k[4]);
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        yt[i] = y[i] + h * (dp_a[5][0] * k[0][i] + dp_a[5][1] * k[1][i]
                            + dp_a[5][2] * k[2][i] + dp_a[5][3] * k[3][i]
                            + dp_a[5][4] * k[4][i]);
    }
    att_rhs(c, tau0 + dp_c[5] * h, yt, k[5]);
    for (i = 0; i < ny; i++) {                    /* bound: NY */
        y[i] = y[i] + h * (dp_b[0] * k[0][i] + dp_b[2] * k[2][i] + dp_b[3] * k[3][i]
                           + dp_b[4] * k[4][i] + dp_b[5] * k[5][i]);
    }
    /* Project back onto unit quaternions; keep the sign continuous. */
    {
        double nq = 1.0 / nadir_quat_norm(y);
        y[0] *= nq;
        y[1] *= nq;
        y[2] *= nq;
        y[3] *= nq;
    }
}

/* The checks every call on a state makes first: p and s given, a step in
 * [NADIR_MIN_STEP_S, NADIR_MAX_STEP_S], a wheel count in range, a state
 * inside the envelope (position, speed, unit quaternion, rate, wheel
 * speeds).  Comparisons only: a NaN fails each of them. */
static nadir_status_t check_call(const nadir_prop_t *p, const nadir_state_t *s, double dt_s)
{
    const nadir_att_t *as;
    nadir_status_t st;
    size_t nw;
    if (p == NULL || s == NULL || !(dt_s >= NADIR_MIN_STEP_S)
        || p->sc.n_wheels > NADIR_MAX_WHEELS) {
        return NADIR_EINVAL;
    }
    if (!(dt_s <= NADIR_MAX_STEP_S)) {
        return isfinite(dt_s) ? NADIR_ERANGE : NADIR_EINVAL;
    }
    nw = p->sc.n_wheels;
    as = &s->att[NADIR_FRAME_ICRF];
    st = check_pv(p, s->pos[NADIR_FRAME_ICRF].r_m, s->pos[NADIR_FRAME_ICRF].v_m_s);
    if (st != NADIR_OK) {
        return st;
    }
    if (!(fabs(nadir_quat_norm(as->q_frame_body) - 1.0) <= NADIR_UNIT_TOL)) {
        return NADIR_EINVAL;
    }
    if (!norm_within(as->w_rad_s, NADIR_MAX_RATE_RAD_S)) {
        return bad(as->w_rad_s, 3);
    }
    if (!all_within(s->wheel_speed_rad_s, nw, NADIR_MAX_WHEEL_SPEED_RAD_S)) {
        return bad(s->wheel_speed_rad_s, nw);
    }
    return NADIR_OK;
}

/* The caller's commands: control torque and wheel torque commands inside
 * the envelope (a wheel command above the wheel's own limit but inside
 * NADIR_MAX_WHEEL_TORQUE_N_M is clamped and flagged). */
static nadir_status_t check_cmd(const nadir_cmd_t *cmd, size_t nw)
{
    if (cmd == NULL) {
        return NADIR_OK;
    }
    if (!all_within(cmd->torque_body_N_m, 3, NADIR_MAX_TORQUE_N_M)) {
        return bad(cmd->torque_body_N_m, 3);
    }
    if (!all_within(cmd->wheel_torque_N_m, nw, NADIR_MAX_WHEEL_TORQUE_N_M)) {
        return bad(cmd->wheel_torque_N_m, nw);
    }
    return NADIR_OK;
}

/* The epoch after a step of dt_s and the step's exact length in s (a step
 * that rounds to 0 ns is refused). */
static nadir_status_t step_end(const nadir_state_t *s, double dt_s, nadir_time_t *t1,
                               double *dt)
{
    nadir_status_t st = nadir_time_add(s->t, dt_s, t1, dt);
    if (st != NADIR_OK) {
        return st;
    }
    return (*dt > 0.0) ? NADIR_OK : NADIR_EINVAL;
}

static nadir_status_t check_env(const nadir_prop_t *p, const nadir_env_t *env)
{
    uint32_t tq = p->cfg.torques;
    if ((tq & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) == 0 || env == NULL) {
        return NADIR_OK;    /* NULL: the environment comes from the models */
    }
    if ((tq & NADIR_TORQUE_AERO) != 0) {
        if (!isfinite(env->density_kg_m3) || env->density_kg_m3 < 0.0
            || !nadir_body_finite(env->v_rel_icrf_m_s, 3)) {
            return NADIR_EINVAL;
        }
        if (env->density_kg_m3 > NADIR_MAX_DENSITY_KG_M3
            || !norm_within(env->v_rel_icrf_m_s, NADIR_MAX_SPEED_M_S)) {
            return NADIR_ERANGE;
        }
    }
    if ((tq & NADIR_TORQUE_SRP) != 0) {
        if (!isfinite(env->solar_flux_W_m2) || env->solar_flux_W_m2 < 0.0
            || !isfinite(env->sun_fraction) || env->sun_fraction < 0.0
            || env->sun_fraction > 1.0 || !nadir_body_finite(env->sun_icrf, 3)
            || !(fabs(nadir_vec3_norm(env->sun_icrf) - 1.0) <= NADIR_UNIT_TOL)) {
            return NADIR_EINVAL;
        }
        if (env->solar_flux_W_m2 > NADIR_MAX_SOLAR_FLUX_W_M2) {
            return NADIR_ERANGE;
        }
    }
    return NADIR_OK;
}

/* The environment the attitude torques see during one step (ICRF). */
typedef struct {
    double density, pressure;
    double v_rel[3], sun[3];
} step_env_t;

/* The environment given by the caller (or zeros when it comes from the
 * models, filled by env_from_models). */
static void env_setup(const nadir_prop_t *p, const nadir_env_t *env, step_env_t *ev)
{
    int i;
    ev->density = 0.0;
    ev->pressure = 0.0;
    for (i = 0; i < 3; i++) {
        ev->v_rel[i] = 0.0;
        ev->sun[i] = 0.0;
    }
    if (env != NULL && (p->cfg.torques & NADIR_TORQUE_AERO) != 0) {
        ev->density = env->density_kg_m3;
        for (i = 0; i < 3; i++) {
            ev->v_rel[i] = env->v_rel_icrf_m_s[i];
        }
    }
    if (env != NULL && (p->cfg.torques & NADIR_TORQUE_SRP) != 0) {
        /* P = Phi / c times the sunlit fraction of the disc */
        ev->pressure = env->solar_flux_W_m2 / NADIR_C_M_S * env->sun_fraction;
        nadir_vec3_scale(env->sun_icrf, 1.0 / nadir_vec3_norm(env->sun_icrf), ev->sun);
    }
}

/* The attitude environment at the step's start from the models: density
 * (Harris-Priester), the velocity relative to the co-rotating atmosphere,
 * the Sun's direction from the object, the flux at its distance and the
 * illuminated fraction (conical Earth shadow). */
NADIR_NOINLINE static nadir_status_t env_from_models(const nadir_prop_t *p,
                                                     nadir_orbit_work_t *w, nadir_time_t t,
                                                     const double r[3], const double v[3],
                                                     step_env_t *c, uint32_t *flags)
{
    nadir_orbit_torque_env_t e;
    double d[3], wxr[3], flux = 0.0, nu = 0.0;
    int want_rho = (p->cfg.torques & NADIR_TORQUE_AERO) != 0;
    nadir_status_t st = nadir_orbit_env(p, w, t, r, want_rho, &e, flags);
    if (st != NADIR_OK) {
        return st;
    }
    if (want_rho) {
        c->density = e.density_kg_m3;
        nadir_vec3_cross(e.w_earth_icrf, r, wxr);
        nadir_vec3_axpy(v, -1.0, wxr, c->v_rel);
    }
    if ((p->cfg.torques & NADIR_TORQUE_SRP) != 0) {
        st = nadir_ephem_solar_flux(r, e.sun_icrf_m, &flux);
        if (st == NADIR_OK) {
            st = nadir_ephem_shadow(r, e.sun_icrf_m, NULL, &nu);
        }
        if (st != NADIR_OK) {
            return st;
        }
        nadir_vec3_axpy(e.sun_icrf_m, -1.0, r, d);
        nadir_vec3_scale(d, 1.0 / nadir_vec3_norm(d), c->sun);
        c->pressure = flux / NADIR_C_M_S * nu;
    }
    return NADIR_OK;
}

static int substeps_for(double w_norm, double dt, int *capped)
{
    double want = ceil(w_norm * dt / NADIR_SUBSTEP_ANGLE_RAD * SUBSTEP_ROUND_GUARD);
    if (!(want >= 1.0)) {
        return 1;
    }
    if (want > (double)NADIR_MAX_SUBSTEPS) {
        *capped = 1;
        return NADIR_MAX_SUBSTEPS;
    }
    return (int)want;
}

/* Steps 1 to 3 of COSMOS for the attitude over one outer step, with the
 * orbit's end point already known, then the write-back of the state. */
NADIR_NOINLINE static nadir_status_t attitude_step(const nadir_prop_t *p, nadir_state_t *s,
                                         const step_env_t *ev, const nadir_cmd_t *cmd,
                                         double dt, nadir_time_t t1,
                                         const double r1[3], const double v1[3],
                                         const double a1[3], uint32_t flags)
{
    ctx_t c;
    double y[NY], q0[4], wb[3], wdot[3], hsub, rm[3][3], cmd_tau[NADIR_MAX_WHEELS];
    double om_end[NADIR_MAX_WHEELS];
    int capped = 0, nsub, k;
    size_t n, i, nw = p->sc.n_wheels;

    /* ---- step 1: torques, wheel torques and momenta ---- */
    c.p = p;
    c.dt = dt;
    c.inv_dt = 1.0 / dt;
    c.ny = 7 + nw;
    c.q_aero = 0.0;
    c.pressure = 0.0;
    c.gg3mu = ((p->cfg.torques & NADIR_TORQUE_GG) != 0) ? 3.0 * p->gm_central_m3_s2 : 0.0;
    for (i = 0; i < 3; i++) {
        c.r0[i] = s->pos[NADIR_FRAME_ICRF].r_m[i];
        c.v0[i] = s->pos[NADIR_FRAME_ICRF].v_m_s[i];
        c.r1[i] = r1[i];
        c.v1[i] = v1[i];
        c.tau_c[i] = (cmd != NULL && (p->cfg.torques & NADIR_TORQUE_CONTROL) != 0)
                     ? cmd->torque_body_N_m[i] : 0.0;
        c.vhat[i] = 0.0;
        c.sun[i] = ev->sun[i];
    }
    if ((p->cfg.torques & NADIR_TORQUE_AERO) != 0) {
        double speed = nadir_vec3_norm(ev->v_rel);
        if (speed > 0.0 && ev->density > 0.0) {
            c.q_aero = 0.5 * ev->density * speed * speed;
            nadir_vec3_scale(ev->v_rel, 1.0 / speed, c.vhat);
        }
    }
    if ((p->cfg.torques & NADIR_TORQUE_SRP) != 0 && ev->pressure > 0.0) {
        c.pressure = ev->pressure;
    }
    nadir_quat_normalize(s->att[NADIR_FRAME_ICRF].q_frame_body, q0);
    nadir_quat_to_dcm(q0, rm);
    nadir_mat3_mul_vec(rm, s->att[NADIR_FRAME_ICRF].w_rad_s, wb);
    for (i = 0; i < 4; i++) {
        y[i] = q0[i];
    }
    {
        /* H_I = R^T (I' w_B + sum h_n a_n) */
        double hb[3];
        cmat_vec(p->inertia_reduced_kg_m2, wb, hb);
        for (n = 0; n < nw; n++) {                /* bound: NADIR_MAX_WHEELS */
            const nadir_wheel_t *w = &p->sc.wheels[n];
            y[7 + n] = w->inertia_kg_m2
                       * (s->wheel_speed_rad_s[n] + nadir_vec3_dot(w->axis_body, wb));
            nadir_vec3_axpy(hb, y[7 + n], w->axis_body, hb);
        }
        nadir_mat3_tmul_vec(rm, hb, y + 4);
    }
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &p->sc.wheels[n];
        double tcmd = (cmd != NULL) ? cmd->wheel_torque_N_m[n] : 0.0;
        if (fabs(tcmd) > w->max_torque_N_m) {
            tcmd = copysign(w->max_torque_N_m, tcmd);
            flags |= NADIR_FLAG_WHEEL_TORQUE_CLAMP;
        }
        cmd_tau[n] = tcmd;
        c.tau_m[n] = tcmd;
    }

    /* ---- steps 2 and 3: solve for w_dot, integrate in sub-steps ---- */
    nsub = substeps_for(nadir_vec3_norm(wb), dt, &capped);
    hsub = dt / (double)nsub;
    for (k = 0; k < nsub; k++) {                  /* bound: NADIR_MAX_SUBSTEPS */
        double rs[3][3], hs[3], wsub[3];
        att_rate(p, y, rs, hs, wsub);
        /* A wheel at its speed limit delivers no torque that would drive it
         * further (docs/conventions.md §6). */
        for (n = 0; n < nw; n++) {                /* bound: NADIR_MAX_WHEELS */
            const nadir_wheel_t *w = &p->sc.wheels[n];
            double om = wheel_rel_speed(p, n, y[7 + n], wsub);
            c.tau_m[n] = cmd_tau[n];
            if ((om >= w->max_speed_rad_s && cmd_tau[n] > 0.0)
                || (om <= -w->max_speed_rad_s && cmd_tau[n] < 0.0)) {
                c.tau_m[n] = 0.0;
                flags |= NADIR_FLAG_WHEEL_SPEED_LIMIT;
            }
        }
        att_substep(&c, hsub * (double)k, y, hsub, rs, wsub);
    }
    att_accel(&c, dt, y, wb, wdot);
    if (capped) {
        flags |= NADIR_FLAG_SUBSTEP_CAP;
    }

    /* ---- the result inside the envelope, or nothing is written ---- */
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        om_end[n] = wheel_rel_speed(p, n, y[7 + n], wb);
    }
    if (!isfinite(y[0] + y[1] + y[2] + y[3]) || !isfinite(wdot[0] + wdot[1] + wdot[2])
        || !norm_within(wb, NADIR_MAX_RATE_RAD_S)
        || !all_within(om_end, nw, NADIR_MAX_WHEEL_SPEED_RAD_S)) {
        return NADIR_ERESULT;
    }

    /* ---- write back ---- */
    s->t = t1;
    for (i = 0; i < 3; i++) {
        s->pos[NADIR_FRAME_ICRF].r_m[i] = r1[i];
        s->pos[NADIR_FRAME_ICRF].v_m_s[i] = v1[i];
        s->pos[NADIR_FRAME_ICRF].a_m_s2[i] = a1[i];
    }
    nadir_quat_normalize(y, s->att[NADIR_FRAME_ICRF].q_frame_body);
    nadir_quat_to_dcm(s->att[NADIR_FRAME_ICRF].q_frame_body, rm);
    nadir_mat3_tmul_vec(rm, wb, s->att[NADIR_FRAME_ICRF].w_rad_s);
    nadir_mat3_tmul_vec(rm, wdot, s->att[NADIR_FRAME_ICRF].wdot_rad_s2);
    for (n = 0; n < nw; n++) {                    /* bound: NADIR_MAX_WHEELS */
        s->wheel_h_N_m_s[n] = y[7 + n];
        s->wheel_speed_rad_s[n] = om_end[n];
        s->wheel_torque_N_m[n] = c.tau_m[n];
    }
    s->substeps = (uint32_t)nsub;
    s->flags = flags;
    s->valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF);
    return NADIR_OK;
}

nadir_status_t nadir_prop_step(nadir_prop_t *p, nadir_state_t *s,
                               const nadir_env_t *env, const nadir_cmd_t *cmd,
                               double dt_s)
{
    /* Kept small: the orbit's path (down to the gravity field) and the
     * attitude's path (its Runge-Kutta stages) are separate calls, so the
     * worst-case stack is the deeper of the two, not their sum. */
    step_env_t ev;
    nadir_orbit_ctx_t oc;
    double dt, r1[3], v1[3], a1[3];
    nadir_time_t t1;
    uint32_t flags = 0, nodes = 0;
    nadir_status_t st;
    int32_t day;
    double sec;

    /* ---- checks: nothing is written before all pass ---- */
    st = check_call(p, s, dt_s);
    if (st != NADIR_OK) {
        return st;
    }
    st = check_env(p, env);
    if (st != NADIR_OK) {
        return st;
    }
    st = check_cmd(cmd, p->sc.n_wheels);
    if (st != NADIR_OK) {
        return st;
    }
    st = step_end(s, dt_s, &t1, &dt);
    if (st != NADIR_OK) {
        return st;
    }
    st = nadir_time_to_utc(t1, &day, &sec, &flags);
    if (st != NADIR_OK) {
        return st;
    }

    /* ---- the environment of the step ---- */
    env_setup(p, env, &ev);
    /* From here on the step is a transaction on the integrator's memory
     * (orbit_impl.h): what it changes before the end is saved first and
     * put back if the step is refused, so that a refused step leaves the
     * state and the propagator as they were. */
    nadir_orbit_begin(&p->work);
    if (env == NULL && (p->cfg.torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) != 0) {
        st = env_from_models(p, &p->work, s->t, s->pos[NADIR_FRAME_ICRF].r_m,
                             s->pos[NADIR_FRAME_ICRF].v_m_s, &ev, &flags);
    }
    /* ---- the orbit over the step ---- */
    if (st == NADIR_OK) {
        st = nadir_orbit_advance(p, &p->work, &oc, s->t, s->pos[NADIR_FRAME_ICRF].r_m,
                                 s->pos[NADIR_FRAME_ICRF].v_m_s, dt, r1, v1, a1, &nodes,
                                 &flags);
    }
    if (st == NADIR_OK && (check_pv(p, r1, v1) != NADIR_OK
                           || !isfinite(a1[0] + a1[1] + a1[2]))) {
        st = NADIR_ERESULT;     /* the orbit left the envelope */
    }
    /* ---- COSMOS's three steps for the attitude, and the write-back ---- */
    if (st == NADIR_OK) {
        st = attitude_step(p, s, &ev, cmd, dt, t1, r1, v1, a1, flags);
    }
    if (st != NADIR_OK) {
        nadir_orbit_rollback(&p->work);
        return st;
    }
    nadir_orbit_commit(p, &p->work, &oc, t1, r1, v1, nodes);
    return ((s->flags & NADIR_FLAGS_LIMITS) != 0) ? NADIR_LIMITED : NADIR_OK;
}

nadir_status_t nadir_prop_start(nadir_prop_t *p, const nadir_state_t *s, double dt_s)
{
    double dt;
    nadir_time_t t1;
    uint32_t flags = 0;
    nadir_status_t st = check_call(p, s, dt_s);
    if (st != NADIR_OK) {
        return st;
    }
    st = step_end(s, dt_s, &t1, &dt);
    if (st != NADIR_OK) {
        return st;
    }
    nadir_orbit_begin(&p->work);
    st = nadir_orbit_start(p, &p->work, s->t, s->pos[NADIR_FRAME_ICRF].r_m,
                           s->pos[NADIR_FRAME_ICRF].v_m_s, dt, &flags);
    if (st != NADIR_OK) {
        nadir_orbit_rollback(&p->work);
    }
    return st;
}
