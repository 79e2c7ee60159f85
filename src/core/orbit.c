/*
 * orbit.c - the orbit's Gauss-Jackson integrator (orbit_impl.h); its
 * configuration, caches and forces are in orbit_cfg.c, orbit_cache.c and
 * orbit_force.c.
 *
 * Integrator: 8th-order Gauss-Jackson for the position and the summed
 * Adams form for the velocity, fixed step, in PECE mode (two force
 * evaluations per step), with the first and second sums kept with Kahan
 * compensation so that rounding does not grow with the number of steps.
 * Why: COSMOS uses Gauss-Jackson; a multistep method needs two force
 * evaluations per step where an 8th-order Runge-Kutta needs 13, and the
 * force (a gravity field) is the expensive part.  The history is started
 * by integrating backwards over eight steps with the fifth-order
 * Dormand-Prince formula in sub-steps of at most 0.001 rad, so that the
 * first outer step already uses the multistep formulas.
 * Reference: M. M. Berry, L. M. Healy, J. Astronaut. Sci. 52 (3), 2004,
 * 331-357; coefficients from tools/gen_gj.py (src/core/gj_coeffs.h).
 */
#include "orbit_impl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "body_impl.h"
#include "compiler.h"
#include "dopri5.h"
#include "gj_coeffs.h"
#include "nadir/vecmath.h"
#include "gravity_impl.h"
#include "vec_inline.h"

#define START_ANGLE_RAD 0.001
#define NH NADIR_ORBIT_HISTORY
/* Terms of the gravity field per call when the next node is evaluated
 * ahead (8x8: one call, 36x36: fourteen). */
#define NADIR_ORBIT_FIELD_TERMS 48
/* All of them at once. */
#define ALL_TERMS (NADIR_GRAVITY_NCOEF + 1)

/* Fastest angular rate of the osculating two-body orbit, at pericentre:
 * w = mu^2 (1 + e)^2 / h^3 (h = |r x v|); radial motion: |v| / |r|. */
NADIR_NOINLINE static double max_rate(double gm, const double r[3], const double v[3])
{
    double hv[3], h, rn = nadir_vec3_norm(r), ev[3], vxh[3], e;
    nadir_vec3_cross(r, v, hv);
    h = nadir_vec3_norm(hv);
    if (!(h > 1e-9 * rn * nadir_vec3_norm(v))) {
        return nadir_vec3_norm(v) / rn;
    }
    nadir_vec3_cross(v, hv, vxh);
    nadir_vec3_scale(vxh, 1.0 / gm, ev);
    nadir_vec3_axpy(ev, -1.0 / rn, r, ev);
    e = nadir_vec3_norm(ev);
    return gm * gm * (1.0 + e) * (1.0 + e) / (h * h * h);
}

/* One fifth-order step of (r, v) over h from offset off. */
NADIR_NOINLINE static void dopri_step(nadir_orbit_ctx_t *c, double off, double y[6], double h)
{
    double k[DOPRI_STAGES][6], yt[6];
    int s, j, i;
    for (s = 0; s < DOPRI_STAGES; s++) {
        for (i = 0; i < 6; i++) {
            yt[i] = y[i];
            for (j = 0; j < s; j++) {
                yt[i] += h * dp_a[s][j] * k[j][i];
            }
        }
        k[s][0] = yt[3];
        k[s][1] = yt[4];
        k[s][2] = yt[5];
        nadir_orbit_accel_at(c, off + dp_c[s] * h, yt, yt + 3, &k[s][3]);
    }
    for (i = 0; i < 6; i++) {
        for (s = 0; s < DOPRI_STAGES; s++) {
            y[i] += h * dp_b[s] * k[s][i];
        }
    }
}

static void kahan_add(double sum[3], double comp[3], const double x[3])
{
    int i;
    for (i = 0; i < 3; i++) {
        double y = x[i] - comp[i];
        double t = sum[i] + y;
        comp[i] = (t - sum[i]) - y;
        sum[i] = t;
    }
}

/* sum_i w[i] f[NH-1-i] (f oldest first) */
static void weigh(const double w[NH], double f[NH][3], double out[3])
{
    int i;
    out[0] = out[1] = out[2] = 0.0;
    for (i = NH - 1; i >= 0; i--) {               /* small terms first */
        nadir_vec3_axpy(out, w[i], f[NH - 1 - i], out);
    }
}

/* The central term alone (point mass of the model in use). */
static void central(const nadir_prop_t *p, const double r[3], double a[3])
{
    double rn;
    if (p->cfg.gravity == NADIR_GRAVITY_NONE) {
        a[0] = a[1] = a[2] = 0.0;
        return;
    }
    rn = nadir_vec3_norm(r);
    nadir_vec3_scale(r, -p->gm_central_m3_s2 / (rn * rn * rn), a);
}

/* The environment of the newest node: shift the node before it into slot 0
 * and keep e (evaluated at the node, or at its predicted point, which is
 * ~1e-6 m away) in slot 1, with the density at r when the attitude's
 * aerodynamic torque needs one and the forces did not compute it. */
static void keep_node_env(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m, nadir_orbit_force_env_t *e,
                          const double r[3])
{
    uint32_t bits = (c->need_sun && c->need_itrs) ? NADIR_ORBIT_ENV_SUN : 0u;
    m->env_valid[0] = m->env_valid[1];
    memcpy(m->env_sun_m[0], m->env_sun_m[1], sizeof m->env_sun_m[0]);
    m->env_rho_kg_m3[0] = m->env_rho_kg_m3[1];
    if (bits != 0u && !e->have_rho && (c->p->cfg.torques & NADIR_TORQUE_AERO) != 0) {
        double ri[3];
        nadir_mat3_mul_vec(e->r, r, ri);
        e->have_rho = nadir_orbit_density_at(c, e, ri, &e->rho) == NADIR_OK;
    }
    if (bits != 0u) {
        memcpy(m->env_sun_m[1], e->sun, sizeof e->sun);
        memcpy(m->env_w_earth, e->w_icrf, sizeof e->w_icrf);
        if (e->have_rho) {
            m->env_rho_kg_m3[1] = e->rho;
            bits |= NADIR_ORBIT_ENV_DENSITY;
        }
    }
    m->env_valid[1] = bits;
}

/* The start node's acceleration and environment (a frame of its own, off
 * the start-up's deepest path). */
NADIR_NOINLINE static void start_node(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m,
                                      const double r0[3],
                                      const double v0[3])
{
    nadir_orbit_force_env_t e;
    nadir_orbit_env_at(c, 0.0, &e);
    e.have_rho = 0;
    nadir_orbit_accel_env(c, &e, r0, v0, m->f[NH - 1]);
    m->env_valid[1] = 0u;
    keep_node_env(c, m, &e, r0);
    m->env_valid[0] = 0u;
}

/* Start the history at the node (t0, r0, v0): accelerations at -8h .. 0
 * by integrating backwards, then the sums from the corrector formulas at
 * the start point:
 *   s1_0 = v_0 / h - sum wv f,   S2_0 = r_0 / h^2 - sum wp f + s1_0. */
NADIR_NOINLINE static void gj_start(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m,
                                    const double r0[3],
                                    const double v0[3], int64_t h_ns, double wmax)
{
    double y[6], sub, h = (double)h_ns / (double)NADIR_ORBIT_NS_PER_S;
    uint32_t k, j, nsub;
    double want = ceil(wmax * h / START_ANGLE_RAD);
    nsub = (want < 1.0) ? 1u : (want > (double)NADIR_MAX_SUBSTEPS
                                    ? (uint32_t)NADIR_MAX_SUBSTEPS : (uint32_t)want);
    sub = h / (double)nsub;
    memcpy(y, r0, 3 * sizeof(double));
    memcpy(y + 3, v0, 3 * sizeof(double));
    start_node(c, m, r0, v0);
    for (k = 1; k < NH; k++) {                    /* bound: NH */
        for (j = 0; j < nsub; j++) {              /* bound: NADIR_MAX_SUBSTEPS */
            dopri_step(c, -((double)(k - 1) * h + (double)j * sub), y, -sub);
        }
        nadir_orbit_accel_at(c, -(double)k * h, y, y + 3, m->f[NH - 1 - k]);
    }
    /* y is free now: its first three slots hold the weighted sums */
    weigh(gj_vel_corr, m->f, y);
    nadir_vec3_scale(v0, 1.0 / h, m->s1);
    nadir_vec3_axpy(m->s1, -1.0, y, m->s1);
    weigh(gj_pos_corr, m->f, y);
    nadir_vec3_scale(r0, 1.0 / (h * h), m->s2);
    nadir_vec3_axpy(m->s2, -1.0, y, m->s2);
    m->s1c[0] = m->s1c[1] = m->s1c[2] = 0.0;
    m->s2c[0] = m->s2c[1] = m->s2c[2] = 0.0;
    kahan_add(m->s2, m->s2c, m->s1);
    m->h_s = h;
    m->h_ns = h_ns;
    m->t_ns = c->t0.tt_ns;
    m->next_phase = NADIR_ORBIT_NEXT_NONE;
    memcpy(m->r_m, r0, sizeof m->r_m);
    memcpy(m->v_m_s, v0, sizeof m->v_m_s);
}

/*
 * One step from the newest node to the next: predict, evaluate, correct,
 * evaluate, in phases that the caller may spread over several calls
 * (the node's time is known as soon as the newest node is, and so is the
 * predicted point):
 *   gj_predict      P, and the environment at the new node (-> NADIR_ORBIT_NEXT_FIELD)
 *   gj_pend_work    the gravity field a few orders at a time (-> 2), then
 *                   drag, radiation and third bodies (-> 3)
 *   gj_correct      C, and the central term at the corrected point
 * The second evaluation recomputes only the central term at the corrected
 * position and keeps the perturbations (non-spherical gravity, drag,
 * radiation, third bodies) of the first: the two positions differ by the
 * corrector's change, ~1e-6 m in LEO at 60 s steps, which moves the
 * perturbations by |grad a_pert| * 1e-6 m ~ 1e-14 m/s^2.  The node before
 * becomes the older end of the interpolation interval.  Errors and flags
 * of the phases are kept with the node and reported by the call that
 * corrects it, so a result never depends on how the phases were spread.
 */
static void env_keep(nadir_orbit_memory_t *m, const nadir_orbit_force_env_t *e)
{
    memcpy(m->next_rot, e->r, sizeof m->next_rot);
    memcpy(m->next_w_earth, e->w_icrf, sizeof m->next_w_earth);
    memcpy(m->next_sun_m, e->sun, sizeof m->next_sun_m);
    memcpy(m->next_moon_m, e->moon, sizeof m->next_moon_m);
    m->next_density_kg_m3 = e->rho;
    m->next_have_density = (uint32_t)e->have_rho;
}

static void env_back(const nadir_orbit_memory_t *m, nadir_orbit_force_env_t *e)
{
    memcpy(e->r, m->next_rot, sizeof e->r);
    memcpy(e->w_icrf, m->next_w_earth, sizeof e->w_icrf);
    memcpy(e->sun, m->next_sun_m, sizeof e->sun);
    memcpy(e->moon, m->next_moon_m, sizeof e->moon);
    e->rho = m->next_density_kg_m3;
    e->have_rho = (int)m->next_have_density;
}

/* Around each phase: the call's error and flags aside, the node's own in
 * their place (pend_leave swaps them back). */
static void pend_enter(nadir_orbit_ctx_t *c, const nadir_orbit_memory_t *m, nadir_status_t *err,
                       uint32_t *flags)
{
    *err = c->err;
    *flags = c->flags;
    c->err = (nadir_status_t)m->next_err;
    c->flags = m->next_flags;
}

static void pend_leave(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m, nadir_status_t err,
                       uint32_t flags)
{
    m->next_err = (int32_t)c->err;
    m->next_flags = c->flags;
    c->err = err;
    c->flags = flags;
}

NADIR_NOINLINE static void gj_predict(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    double h = m->h_s, tmp[3], ri[3];
    double off = (double)(m->t_ns + m->h_ns - c->t0.tt_ns) / (double)NADIR_ORBIT_NS_PER_S;
    nadir_status_t err;
    uint32_t flags;
    nadir_orbit_force_env_t e;
    m->next_err = (int32_t)NADIR_OK;
    m->next_flags = 0;
    pend_enter(c, m, &err, &flags);
    /* P: predict from the sums at n and f_{n-8..n} */
    weigh(gj_pos_pred, m->f, tmp);
    nadir_vec3_axpy(m->s2, 1.0, tmp, m->next_r_m);
    nadir_vec3_scale(m->next_r_m, h * h, m->next_r_m);
    weigh(gj_vel_pred, m->f, tmp);
    nadir_vec3_axpy(m->s1, 1.0, tmp, m->next_v_m_s);
    nadir_vec3_scale(m->next_v_m_s, h, m->next_v_m_s);
    /* the environment at the new node */
    nadir_orbit_env_at(c, off, &e);
    e.rho = 0.0;
    e.have_rho = 0;
    env_keep(m, &e);
    m->next_phase = NADIR_ORBIT_NEXT_FORCES;
    if (c->p->cfg.gravity == NADIR_GRAVITY_FIELD && c->err == NADIR_OK) {
        nadir_mat3_mul_vec(e.r, m->next_r_m, ri);
        fail(c, nadir_gravity_work_begin(c->gw, &c->p->cfg.field, c->p->cfg.degree,
                                         c->p->cfg.degree, ri, 0));
        m->next_phase = NADIR_ORBIT_NEXT_FIELD;
    }
    pend_leave(c, m, err, flags);
}

/* The next phase of the node's evaluation, up to about `terms` terms of
 * the field; 1 when the acceleration is complete. */
NADIR_NOINLINE static int gj_pend_work(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m, int terms)
{
    nadir_status_t err;
    uint32_t flags;
    pend_enter(c, m, &err, &flags);
    if (m->next_phase == NADIR_ORBIT_NEXT_FIELD) {
        /* whole orders until about `terms` terms of the field are in */
        int n, done = c->err != NADIR_OK, left = terms;
        for (n = 0; n <= NADIR_MAX_GRAVITY_DEGREE && !done && left > 0; n++) {
            left -= c->gw->degree - c->gw->m + 1;
            done = nadir_gravity_work_run(c->gw, &c->p->cfg.field, 1);
        }
        if (done) {
            m->next_phase = NADIR_ORBIT_NEXT_FORCES;
        }
    } else if (m->next_phase == NADIR_ORBIT_NEXT_FORCES) {
        const nadir_prop_cfg_t *cfg = &c->p->cfg;
        double ri[3] = {0.0, 0.0, 0.0}, ai[3], *a = m->next_a_m_s2;
        nadir_orbit_force_env_t e;
        env_back(m, &e);
        if (c->need_itrs) {
            nadir_mat3_mul_vec(e.r, m->next_r_m, ri);
        }
        if (c->err != NADIR_OK) {
            a[0] = a[1] = a[2] = 0.0;
        } else if (cfg->gravity == NADIR_GRAVITY_FIELD) {
            nadir_gravity_work_finish(c->gw, &cfg->field, ai, NULL);
            nadir_mat3_tmul_vec(e.r, ai, a);
            nadir_orbit_accel_rest(c, &e, m->next_r_m, m->next_v_m_s, ri, a);
        } else {
            nadir_status_t st = nadir_orbit_accel_gravity(c, &e, m->next_r_m, ri, a);
            fail(c, st);
            if (st == NADIR_OK) {
                nadir_orbit_accel_rest(c, &e, m->next_r_m, m->next_v_m_s, ri, a);
            }
        }
        env_keep(m, &e);
        m->next_phase = NADIR_ORBIT_NEXT_DONE;
    }
    pend_leave(c, m, err, flags);
    return m->next_phase == NADIR_ORBIT_NEXT_DONE;
}

NADIR_NOINLINE static void gj_correct(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    double h = m->h_s, tmp[3], fp[3], s1[3], s1c[3], pert[3], cen[3], r[3], v[3];
    nadir_orbit_force_env_t e;
    int i;
    fail(c, (nadir_status_t)m->next_err);
    c->flags |= m->next_flags;
    memcpy(fp, m->next_a_m_s2, sizeof fp);
    memcpy(r, m->next_r_m, sizeof r);
    central(c->p, r, cen);
    nadir_vec3_axpy(fp, -1.0, cen, pert);
    /* the newest node becomes the older end of the interval */
    m->tp_ns = m->t_ns;
    memcpy(m->rp_m, m->r_m, sizeof m->rp_m);
    memcpy(m->vp_m_s, m->v_m_s, sizeof m->vp_m_s);
    memcpy(m->ap_m_s2, m->f[NH - 1], sizeof m->ap_m_s2);
    for (i = 0; i < NH - 1; i++) {                /* bound: NH */
        memcpy(m->f[i], m->f[i + 1], sizeof m->f[i]);
    }
    memcpy(m->f[NH - 1], fp, sizeof fp);
    /* C: r_{n+1} = h^2 (S2_n + sum), v_{n+1} = h (s1_{n+1} + sum) */
    memcpy(s1, m->s1, sizeof s1);
    memcpy(s1c, m->s1c, sizeof s1c);
    kahan_add(s1, s1c, fp);
    weigh(gj_pos_corr, m->f, tmp);
    nadir_vec3_axpy(m->s2, 1.0, tmp, r);
    nadir_vec3_scale(r, h * h, r);
    weigh(gj_vel_corr, m->f, tmp);
    nadir_vec3_axpy(s1, 1.0, tmp, v);
    nadir_vec3_scale(v, h, v);
    /* E: the corrected acceleration enters the history and the sums */
    central(c->p, r, cen);
    nadir_vec3_axpy(cen, 1.0, pert, m->f[NH - 1]);
    kahan_add(m->s1, m->s1c, m->f[NH - 1]);
    kahan_add(m->s2, m->s2c, m->s1);
    m->t_ns += m->h_ns;
    memcpy(m->r_m, r, sizeof r);
    memcpy(m->v_m_s, v, sizeof v);
    env_back(m, &e);
    keep_node_env(c, m, &e, r);
    m->next_phase = NADIR_ORBIT_NEXT_NONE;
}

/* The phases of the next node's evaluation not yet done, all of them. */
static void gj_pend_finish(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    int n;
    if (m->next_phase == NADIR_ORBIT_NEXT_NONE) {
        gj_predict(c, m);
    }
    for (n = 0; n < 3; n++) {                     /* the field, the other forces */
        if (gj_pend_work(c, m, ALL_TERMS)) {
            break;
        }
    }
}

/* A whole step: the phases not yet done, then the correction. */
static void gj_step(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    gj_pend_finish(c, m);
    gj_correct(c, m);
}

/* Position, velocity and acceleration at t_ns in [tp_ns, t_ns] of the
 * newest interval: the quintic Hermite polynomial through both nodes'
 * position, velocity and acceleration.  Its error is h^6 |r^(6)| / 46080
 * at most (r^(6) ~ n^6 r on a near-circular orbit of mean motion n):
 * 1e-8 m for a 500 km LEO at 10 Hz calls (18 s nodes); the velocity and the
 * acceleration come from its derivatives. */
NADIR_NOINLINE static void interp_node(const nadir_orbit_memory_t *m, int64_t t_ns,
                                      double r[3], double v[3], double a[3])
{
    double h = m->h_s, s, s2, s3, s4, s5, b[6], d[6], dd[6];
    int i;
    if (t_ns == m->t_ns) {
        memcpy(r, m->r_m, 3 * sizeof(double));
        memcpy(v, m->v_m_s, 3 * sizeof(double));
        memcpy(a, m->f[NH - 1], 3 * sizeof(double));
        return;
    }
    s = (double)(t_ns - m->tp_ns) / (double)m->h_ns;
    s2 = s * s;
    s3 = s2 * s;
    s4 = s3 * s;
    s5 = s4 * s;
    /* basis for y0, h y0', h^2 y0'', y1, h y1', h^2 y1'' */
    b[0] = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
    b[1] = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
    b[2] = 0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5);
    b[3] = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
    b[4] = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    b[5] = 0.5 * (s3 - 2.0 * s4 + s5);
    d[0] = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;
    d[1] = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4;
    d[2] = 0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4);
    d[3] = -d[0];
    d[4] = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
    d[5] = 0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4);
    dd[0] = -60.0 * s + 180.0 * s2 - 120.0 * s3;
    dd[1] = -36.0 * s + 96.0 * s2 - 60.0 * s3;
    dd[2] = 0.5 * (2.0 - 18.0 * s + 36.0 * s2 - 20.0 * s3);
    dd[3] = -dd[0];
    dd[4] = -24.0 * s + 84.0 * s2 - 60.0 * s3;
    dd[5] = 0.5 * (6.0 * s - 24.0 * s2 + 20.0 * s3);
    for (i = 0; i < 3; i++) {
        double y0 = m->rp_m[i], y0d = h * m->vp_m_s[i], y0dd = h * h * m->ap_m_s2[i];
        double y1 = m->r_m[i], y1d = h * m->v_m_s[i], y1dd = h * h * m->f[NH - 1][i];
        r[i] = b[0] * y0 + b[1] * y0d + b[2] * y0dd + b[3] * y1 + b[4] * y1d + b[5] * y1dd;
        v[i] = (d[0] * y0 + d[1] * y0d + d[2] * y0dd + d[3] * y1 + d[4] * y1d
                + d[5] * y1dd) / h;
        a[i] = (dd[0] * y0 + dd[1] * y0d + dd[2] * y0dd + dd[3] * y1 + dd[4] * y1d
                + dd[5] * y1dd) / (h * h);
    }
}

/* The integrator's step for calls of dt_ns from a start with rate wmax:
 * dt split into n equal steps when it turns more than
 * NADIR_ORBIT_STEP_ANGLE_RAD, else the largest whole multiple of dt that
 * turns no more than that (so that every m-th call ends on a node). */
static int64_t plan_step(double wmax, int64_t dt_ns, int *capped)
{
    double dt = (double)dt_ns / (double)NADIR_ORBIT_NS_PER_S;
    double want = ceil(wmax * dt / NADIR_ORBIT_STEP_ANGLE_RAD);
    double mult;
    int64_t h_ns;
    if (want > 1.0) {
        if (want > (double)NADIR_MAX_SUBSTEPS) {
            *capped = 1;
            want = (double)NADIR_MAX_SUBSTEPS;
        }
        h_ns = (int64_t)ceil((double)dt_ns / want);
        return (h_ns < 1) ? 1 : h_ns;
    }
    mult = (wmax * dt > 0.0) ? floor(NADIR_ORBIT_STEP_ANGLE_RAD / (wmax * dt))
                             : (double)NADIR_ORBIT_MAX_NODE_CALLS;
    if (!(mult >= 1.0)) {
        mult = 1.0;
    }
    if (mult > (double)NADIR_ORBIT_MAX_NODE_CALLS) {
        mult = (double)NADIR_ORBIT_MAX_NODE_CALLS;
    }
    return (int64_t)mult * dt_ns;
}

/* No orbit force at all: the orbit is a straight line, no integrator. */
static int free_flight(const nadir_prop_t *p)
{
    return p->cfg.gravity == NADIR_GRAVITY_NONE && !p->cfg.srp && !p->cfg.drag
           && p->cfg.third_body == 0;
}

/* Nodes beyond the newest one needed to reach t_ns (0 if it is behind). */
static int64_t nodes_to(const nadir_orbit_memory_t *m, int64_t t_ns)
{
    int64_t span = t_ns - m->t_ns;
    if (span <= 0) {
        return 0;
    }
    return span / m->h_ns + ((span % m->h_ns != 0) ? 1 : 0);
}

/* Start the history at (c->t0, r0, v0) on a grid planned for calls of
 * span_ns (NADIR_FLAG_ORBIT_START, and NADIR_FLAG_SUBSTEP_CAP if the plan
 * was capped). */
static inline nadir_status_t restart(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m,
                                     const double r0[3],
                                     const double v0[3], int64_t span_ns)
{
    double wmax = max_rate(c->p->gm_central_m3_s2, r0, v0);
    int64_t h_ns;
    int capped = 0;
    if (!isfinite(wmax)) {
        return NADIR_ERANGE;     /* a state so extreme the rate overflows */
    }
    h_ns = plan_step(wmax, span_ns, &capped);
    gj_start(c, m, r0, v0, h_ns, wmax);
    c->flags |= NADIR_FLAG_ORBIT_START | (capped ? NADIR_FLAG_SUBSTEP_CAP : 0u);
    return NADIR_OK;
}

/* Whether the history continues from (t0, r0, v0): the point it last gave
 * out, bit for bit, with the same force model. */
static int continues(const nadir_prop_t *p, const nadir_orbit_memory_t *m, nadir_time_t t0,
                     const double r0[3], const double v0[3])
{
    return m->valid && m->force_sig == p->force_sig && m->out_t_ns == t0.tt_ns
           && memcmp(m->out_r_m, r0, sizeof m->out_r_m) == 0
           && memcmp(m->out_v_m_s, v0, sizeof m->out_v_m_s) == 0;
}

/* The opening shared by nadir_orbit_advance and nadir_orbit_start: 1 when
 * there is no orbit force (nothing to integrate; the history is marked
 * unused), else 0 with the end t1 of a call of dt from t0 and c ready.
 * With need != NULL (a step): *need the integrator steps to t1 when the
 * history continues from (t0, r0, v0), else -1 (a restart); the work is
 * saved unless the call changes nothing of it (no integrator step).
 * Without (a start): always saved.  A negative *st: refused. */
static int opening(nadir_orbit_ctx_t *c, const nadir_prop_t *p, nadir_orbit_work_t *w,
                   nadir_time_t t0, const double r0[3], const double v0[3], double dt,
                   nadir_time_t *t1, int64_t *need, nadir_status_t *st)
{
    *st = NADIR_OK;
    if (free_flight(p)) {
        if (w->memory.valid) {
            nadir_orbit_save(w, 0);
            w->memory.valid = 0;
        }
        return 1;
    }
    if (nadir_time_add(t0, dt, t1, NULL) != NADIR_OK || t1->tt_ns <= t0.tt_ns) {
        *st = NADIR_EINVAL;
        return 0;
    }
    if (need != NULL) {
        *need = -1;
        if (continues(p, &w->memory, t0, r0, v0)) {
            *need = nodes_to(&w->memory, t1->tt_ns);
            if (*need > (int64_t)NADIR_MAX_SUBSTEPS) {
                *need = -1;
            }
        }
    }
    if (need == NULL || *need != 0) {
        /* the field's working memory changes only when the call evaluates
         * a node's forces: a restart, more than one integrator step, or
         * one whose node is not evaluated yet (not the usual node of a
         * 10 Hz loop, evaluated ahead by the calls before it) */
        nadir_orbit_save(w, need == NULL || *need != 1
                                || w->memory.next_phase != NADIR_ORBIT_NEXT_DONE);
    }
    nadir_orbit_setup(c, p, w, t0);
    *st = c->err;
    return 0;
}

/* The closing shared by both: the history valid and the point given out
 * (t, r, v) recorded. */
static void closing(const nadir_prop_t *p, nadir_orbit_memory_t *m, int64_t t_ns,
                    const double r[3], const double v[3], uint32_t nodes)
{
    m->valid = 1;
    m->substeps = nodes;
    m->force_sig = p->force_sig;
    m->out_t_ns = t_ns;
    memcpy(m->out_r_m, r, sizeof m->out_r_m);
    memcpy(m->out_v_m_s, v, sizeof m->out_v_m_s);
}

nadir_status_t nadir_orbit_advance(const nadir_prop_t *p, nadir_orbit_work_t *w,
                                   nadir_orbit_ctx_t *c, nadir_time_t t0,
                                   const double r0[3], const double v0[3], double dt,
                                   double r1[3], double v1[3], double a1[3],
                                   uint32_t *nodes, uint32_t *flags)
{
    nadir_orbit_memory_t *mem = &w->memory;
    double r[3], v[3], a[3];
    nadir_time_t t1;
    nadir_status_t st;
    int64_t need = 0;
    int64_t k;
    *nodes = 0;
    /* a call without an integrator step changes nothing here */
    if (opening(c, p, w, t0, r0, v0, dt, &t1, &need, &st)) {
        nadir_vec3_axpy(r0, dt, v0, r1);
        memcpy(v1, v0, 3 * sizeof(double));
        a1[0] = a1[1] = a1[2] = 0.0;
        return NADIR_OK;
    }
    if (st != NADIR_OK) {
        return st;
    }
    if (need < 0) {
        st = restart(c, mem, r0, v0, t1.tt_ns - t0.tt_ns);
        if (st != NADIR_OK) {
            return st;
        }
        need = nodes_to(mem, t1.tt_ns);
        if (need > (int64_t)NADIR_MAX_SUBSTEPS) {
            return NADIR_ERANGE;     /* cannot happen: plan_step caps it */
        }
    }
    for (k = 0; k < need && c->err == NADIR_OK; k++) {   /* bound: NADIR_MAX_SUBSTEPS */
        gj_step(c, mem);
    }
    if (c->err != NADIR_OK) {
        return c->err;
    }
    interp_node(mem, t1.tt_ns, r, v, a);
    if (!nadir_body_finite(r, 3) || !nadir_body_finite(v, 3) || !nadir_body_finite(a, 3)) {
        return NADIR_ERANGE;
    }
    memcpy(r1, r, sizeof r);
    memcpy(v1, v, sizeof v);
    memcpy(a1, a, sizeof a);
    *nodes = (uint32_t)need;
    if (flags != NULL) {
        *flags |= c->flags;
    }
    return NADIR_OK;
}

void nadir_orbit_commit(const nadir_prop_t *p, nadir_orbit_work_t *w, nadir_orbit_ctx_t *c,
                        nadir_time_t t1, const double r1[3], const double v1[3],
                        uint32_t nodes)
{
    nadir_orbit_memory_t *mem = &w->memory;
    if (free_flight(p)) {
        return;
    }
    closing(p, mem, t1.tt_ns, r1, v1, nodes);
    /* Work ahead, a part per call.  When most calls take no integrator
     * step: a call that took one does nothing more; the others evaluate the
     * next node (its prediction and environment, the field a few orders at
     * a time, the other forces), then a part of the next cache grid point.
     * When most calls take steps: a part of the grid point every call.
     * Errors of the node's evaluation are kept with it (next_err); a part
     * of the grid point that fails is abandoned and done again when the
     * grid point is loaded, where its error is reported. */
    if (mem->h_ns >= 4 * (t1.tt_ns - c->t0.tt_ns)) {
        if (nodes == 0) {
            if (mem->next_phase == NADIR_ORBIT_NEXT_NONE) {
                gj_predict(c, mem);
            } else if (mem->next_phase < NADIR_ORBIT_NEXT_DONE) {
                (void)gj_pend_work(c, mem, NADIR_ORBIT_FIELD_TERMS);
            } else {
                nadir_orbit_pre_advance(c, mem);
            }
        }
    } else {
        nadir_orbit_pre_advance(c, mem);
    }
}

nadir_status_t nadir_orbit_start(const nadir_prop_t *p, nadir_orbit_work_t *w,
                                 nadir_time_t t0, const double r0[3],
                                 const double v0[3], double dt, uint32_t *flags)
{
    nadir_orbit_ctx_t c;
    nadir_orbit_memory_t *mem = &w->memory;
    nadir_time_t t1;
    nadir_status_t st;
    int n;
    if (opening(&c, p, w, t0, r0, v0, dt, &t1, NULL, &st)) {
        return NADIR_OK;
    }
    if (st != NADIR_OK) {
        return st;
    }
    st = restart(&c, mem, r0, v0, t1.tt_ns - t0.tt_ns);
    if (st != NADIR_OK) {
        return st;
    }
    gj_pend_finish(&c, mem);                      /* the first node, up to its correction */
    for (n = 0; n < NADIR_ORBIT_PRE_PARTS && c.err == NADIR_OK; n++) {
        nadir_orbit_pre_advance(&c, mem);
    }
    if (c.err != NADIR_OK) {
        return c.err;
    }
    closing(p, mem, t0.tt_ns, r0, v0, 0);
    if (flags != NULL) {
        *flags |= c.flags;
    }
    return NADIR_OK;
}

void nadir_orbit_save(nadir_orbit_work_t *w, int field)
{
    if ((w->saved_parts & NADIR_ORBIT_SAVED_MEMORY) == 0u) {
        w->saved = w->memory;
        w->saved_parts |= NADIR_ORBIT_SAVED_MEMORY;
    }
    if (field && (w->saved_parts & NADIR_ORBIT_SAVED_FIELD) == 0u) {
        w->saved_field = w->field;
        w->saved_parts |= NADIR_ORBIT_SAVED_FIELD;
    }
}

void nadir_orbit_rollback(nadir_orbit_work_t *w)
{
    if ((w->saved_parts & NADIR_ORBIT_SAVED_MEMORY) != 0u) {
        w->memory = w->saved;
    }
    if ((w->saved_parts & NADIR_ORBIT_SAVED_FIELD) != 0u) {
        w->field = w->saved_field;
    }
    w->saved_parts = 0u;
}

void nadir_orbit_forget_next(nadir_orbit_work_t *w)
{
    w->memory.next_phase = NADIR_ORBIT_NEXT_NONE;
    w->memory.env_valid[0] = w->memory.env_valid[1] = 0u;
    w->memory.pre_part = 0;
}
