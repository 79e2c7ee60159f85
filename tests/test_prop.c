/*
 * test_prop.c - the propagator against closed-form solutions and
 * invariants (nadir/prop.h), and every error return of prop.h.
 *
 * References:
 *  - torque-free axisymmetric body: closed form as a precession about the
 *    inertial angular momentum at |H|/I_t composed with a spin about the
 *    symmetry axis at (1 - I_a/I_t) w_3 (Hughes, Spacecraft Attitude
 *    Dynamics, 1986, §3.3, eqs. 3.3.13-3.3.20; Landau & Lifshitz,
 *    Mechanics, §33);
 *  - torque-free asymmetric body and gyrostat: |H| and the kinetic energy
 *    are constants of the motion (Hughes §3.2 and §4.2 for gyrostats);
 *  - gravity-gradient pitch libration in a circular orbit at
 *    n sqrt(3 (Ix - Iz) / Iy) (Hughes §9.2, eq. 9.2.8 linearised).
 */
#include <string.h>

#include "fixtures.h"
#include "harness.h"
#include "nadir/nadir.h"

static nadir_sc_t sc_diag(double ix, double iy, double iz)
{
    return fx_sc_diag(10.0, ix, iy, iz);
}

static nadir_time_t epoch(void)
{
    return fx_utc(60000, 0.0);
}

static const double R_LEO[3] = {7000e3, 0.0, 0.0};
static const double V_LEO[3] = {0.0, 7546.053290107542, 0.0};

/* Inertial angular momentum (ICRF) of a state. */
static void h_inertial(const nadir_sc_t *sc, const nadir_state_t *s, double h[3])
{
    double wb[3], hb[3];
    (void)nadir_state_w_body(s, wb);
    (void)nadir_body_momentum(sc, wb, s->wheel_speed_rad_s, hb);
    nadir_quat_to_source(s->att[NADIR_FRAME_ICRF].q_frame_body, hb, h);
}

static double energy(const nadir_sc_t *sc, const nadir_state_t *s)
{
    double wb[3], e = 0.0;
    (void)nadir_state_w_body(s, wb);
    (void)nadir_body_energy(sc, wb, s->wheel_speed_rad_s, &e);
    return e;
}

static void test_axisymmetric_closed_form(void)
{
    const double it = 10.0, ia = 5.0;
    nadir_sc_t sc = sc_diag(it, it, ia);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double q0[4] = {0.1, -0.2, 0.3, 0.0};
    double w0[3] = {0.3, 0.1, 0.32};       /* |w| = 0.45 rad/s */
    double hb[3], hi[3], hhat[3], hn, phidot, sigma, worst = 0.0, worst_w = 0.0;
    int k;
    q0[3] = sqrt(1.0 - 0.01 - 0.04 - 0.09);
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL),
                 NADIR_OK);
    hb[0] = it * w0[0];
    hb[1] = it * w0[1];
    hb[2] = ia * w0[2];
    nadir_quat_to_source(q0, hb, hi);
    hn = nadir_vec3_norm(hi);
    nadir_vec3_scale(hi, 1.0 / hn, hhat);
    phidot = hn / it;
    sigma = (1.0 - ia / it) * w0[2];
    for (k = 1; k <= 600; k++) {
        double t = (double)k, qa[4], qb[4], qr[4], e3[3] = {0.0, 0.0, 1.0};
        double wr[3], wb[3], err;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_OK);
        nadir_quat_from_axis_angle(hhat, phidot * t, qa);
        nadir_quat_from_axis_angle(e3, sigma * t, qb);
        nadir_quat_mul(qa, q0, qr);
        nadir_quat_mul(qr, qb, qr);
        err = nadir_quat_angle(s.att[NADIR_FRAME_ICRF].q_frame_body, qr);
        if (err > worst) {
            worst = err;
        }
        wr[0] = w0[0] * cos(sigma * t) + w0[1] * sin(sigma * t);
        wr[1] = w0[1] * cos(sigma * t) - w0[0] * sin(sigma * t);
        wr[2] = w0[2];
        (void)nadir_state_w_body(&s, wb);
        nadir_vec3_axpy(wb, -1.0, wr, wr);
        if (nadir_vec3_norm(wr) > worst_w) {
            worst_w = nadir_vec3_norm(wr);
        }
    }
    printf("axisymmetric 600 s at 0.45 rad/s, dt 1 s: attitude error %.3g rad,"
           " rate error %.3g rad/s, %u sub-steps per step\n",
           worst, worst_w, (unsigned)s.substeps);
    /* three times the measured 2.7e-11 rad and 9.5e-12 rad/s: classic RK4
     * on the same sub-steps (9.4e-9 rad, nadir/prop.h) fails this */
    CHECK(worst <= 8e-11);
    CHECK(worst_w <= 3e-11);
    CHECK_EQ_INT(s.substeps, 45);
}

/* tol_h, tol_e: about three times the measured drift of |H| and T */
static void run_invariants(const char *what, const nadir_sc_t *sc,
                           const double w0[3], const double *speeds,
                           int motor, double days, double dt, double tol_h, double tol_e)
{
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    nadir_cmd_t cmd;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, h0[3], h[3], e0, dh_max = 0.0, de_max = 0.0;
    long steps = (long)(days * 86400.0 / dt), k;
    size_t n;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    memset(&cmd, 0, sizeof cmd);
    CHECK_EQ_INT(nadir_prop_init(&p, sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, speeds),
                 NADIR_OK);
    h_inertial(sc, &s, h0);
    e0 = energy(sc, &s);
    for (k = 0; k < steps; k++) {
        nadir_status_t st;
        if (motor) {
            for (n = 0; n < sc->n_wheels; n++) {
                cmd.wheel_torque_N_m[n] =
                    0.002 * sin(2e-3 * (double)k * dt * (double)(n + 1) + (double)n);
            }
        }
        st = nadir_prop_step(&p, &s, NULL, &cmd, dt);
        if (st != NADIR_OK) {
            printf("step %ld: flags 0x%x\n", k, (unsigned)s.flags);
            CHECK_EQ_INT(st, NADIR_OK);
            return;
        }
        h_inertial(sc, &s, h);
        nadir_vec3_axpy(h, -1.0, h0, h);
        if (nadir_vec3_norm(h) / nadir_vec3_norm(h0) > dh_max) {
            dh_max = nadir_vec3_norm(h) / nadir_vec3_norm(h0);
        }
        if (fabs(energy(sc, &s) - e0) / e0 > de_max) {
            de_max = fabs(energy(sc, &s) - e0) / e0;
        }
    }
    {
        double hb[3], wb[3];
        h_inertial(sc, &s, h);
        (void)nadir_state_w_body(&s, wb);
        (void)nadir_body_momentum(sc, wb, s.wheel_speed_rad_s, hb);
        printf("%s: %.2f d, dt %g s: max |dH|/|H| %.3g, |H| drift %.3g,"
               " max |dT|/T %.3g\n", what, days, dt, dh_max,
               fabs(nadir_vec3_norm(h) - nadir_vec3_norm(h0)) / nadir_vec3_norm(h0),
               de_max);
        CHECK(fabs(nadir_vec3_norm(hb) - nadir_vec3_norm(h0)) / nadir_vec3_norm(h0)
              <= tol_h);
    }
    CHECK(dh_max <= tol_h);
    if (!motor) {
        CHECK(de_max <= tol_e);
    }
}

static nadir_sc_t sc_asym(void)
{
    nadir_sc_t sc = sc_diag(10.0, 8.0, 5.0);
    sc.inertia_kg_m2[0][1] = sc.inertia_kg_m2[1][0] = 0.5;
    sc.inertia_kg_m2[0][2] = sc.inertia_kg_m2[2][0] = -0.3;
    sc.inertia_kg_m2[1][2] = sc.inertia_kg_m2[2][1] = 0.2;
    return sc;
}

static void add_wheel(nadir_sc_t *sc, double ax, double ay, double az,
                      double coulomb, double viscous)
{
    nadir_wheel_t *w = &sc->wheels[sc->n_wheels++];
    double n = sqrt(ax * ax + ay * ay + az * az);
    w->axis_body[0] = ax / n;
    w->axis_body[1] = ay / n;
    w->axis_body[2] = az / n;
    w->inertia_kg_m2 = 2e-3;
    w->max_torque_N_m = 0.05;
    w->max_speed_rad_s = 1e4;
    w->coulomb_N_m = coulomb;
    w->viscous_N_m_s = viscous;
}

static void test_invariants(void)
{
    nadir_sc_t sc = sc_asym();
    double w_asym[3] = {0.1, -0.2, 0.15};
    double speeds[4] = {100.0, -50.0, 20.0, 80.0};
    /* measured: |dH|/|H| 1.7e-11, 2.2e-11, 2.3e-11, 3.5e-11; |dT|/T 1.7e-12,
     * 2.6e-13 (no motor torque) */
    run_invariants("asymmetric body", &sc, w_asym, NULL, 0, 1.0, 1.0, 5e-11, 5.2e-12);
    add_wheel(&sc, 1.0, 0.0, 0.0, 0.0, 0.0);
    add_wheel(&sc, 0.0, 1.0, 0.0, 0.0, 0.0);
    add_wheel(&sc, 0.0, 0.0, 1.0, 0.0, 0.0);
    add_wheel(&sc, 1.0, 1.0, 1.0, 0.0, 0.0);
    run_invariants("gyrostat (constant wheel momentum)", &sc, w_asym, speeds,
                   0, 1.0, 1.0, 6.6e-11, 8e-13);
    run_invariants("wheels exchanging momentum (motor torques)", &sc, w_asym,
                   speeds, 1, 1.0, 1.0, 6.9e-11, 0.0);
    {
        size_t n;
        for (n = 0; n < sc.n_wheels; n++) {
            sc.wheels[n].coulomb_N_m = 1e-4;
            sc.wheels[n].viscous_N_m_s = 1e-6;
        }
    }
    run_invariants("wheels with motor torques and friction", &sc, w_asym,
                   speeds, 1, 1.0, 1.0, 1.06e-10, 0.0);
}

/* LVLH from r, v per docs/conventions.md §4; returns q_icrf_lvlh. */
static void lvlh_quat(const double r[3], const double v[3], double q[4])
{
    double m[3][3], z[3], y[3], x[3], vh[3], rn = nadir_vec3_norm(r);
    int i;
    nadir_vec3_scale(r, -1.0 / rn, z);
    nadir_vec3_scale(v, 1.0 / nadir_vec3_norm(v), vh);
    nadir_vec3_cross(z, vh, y);
    nadir_vec3_scale(y, 1.0 / nadir_vec3_norm(y), y);
    nadir_vec3_cross(y, z, x);
    for (i = 0; i < 3; i++) {
        m[0][i] = x[i];
        m[1][i] = y[i];
        m[2][i] = z[i];
    }
    nadir_quat_from_dcm(m, q);
}

static void test_gravity_gradient_libration(void)
{
    const double ix = 8.0, iy = 10.0, iz = 4.0, theta0 = 0.01, dt = 5.0;
    nadir_sc_t sc = sc_diag(ix, iy, iz);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double n_orb = sqrt(NADIR_GM_EARTH_M3_S2 / (7000e3 * 7000e3 * 7000e3));
    double v[3] = {0.0, 7000e3 * n_orb, 0.0};
    double want = n_orb * sqrt(3.0 * (ix - iz) / iy);
    double ql[4], qp[4], q0[4], w0[3], yax[3] = {0.0, 1.0, 0.0};
    double prev = 0.0, tc[64], t;
    int nc = 0;
    long k;
    nadir_prop_cfg_default(&cfg);
    cfg.torques = NADIR_TORQUE_GG;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    /* Body = LVLH turned by theta0 about the pitch (Y) axis, rotating with
     * the LVLH frame: w_B = -n y (LVLH +Y is the negative orbit normal). */
    lvlh_quat(R_LEO, v, ql);
    nadir_quat_from_axis_angle(yax, theta0, qp);
    nadir_quat_mul(ql, qp, q0);
    w0[0] = 0.0;
    w0[1] = -n_orb;
    w0[2] = 0.0;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, v, q0, w0, NULL),
                 NADIR_OK);
    for (k = 1; k <= 60000; k++) {
        double qlc[4], rel[4], th;
        if (nadir_prop_step(&p, &s, NULL, NULL, dt) != NADIR_OK) {
            CHECK(0);
            return;
        }
        t = (double)k * dt;
        lvlh_quat(s.pos[NADIR_FRAME_ICRF].r_m, s.pos[NADIR_FRAME_ICRF].v_m_s, ql);
        nadir_quat_conj(ql, qlc);
        nadir_quat_mul(qlc, s.att[NADIR_FRAME_ICRF].q_frame_body, rel);
        nadir_quat_normalize(rel, rel);   /* q and -q: take w >= 0 */
        th = 2.0 * atan2(rel[1], rel[3]);
        if (k > 1 && ((prev > 0.0) != (th > 0.0)) && nc < 64) {
            /* linear interpolation of the zero crossing */
            tc[nc++] = t - dt * th / (th - prev);
        }
        prev = th;
    }
    {
        /* least-squares slope of crossing time against index = half period */
        double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, half, got;
        int i;
        for (i = 0; i < nc; i++) {
            sx += i;
            sy += tc[i];
            sxx += (double)i * i;
            sxy += (double)i * tc[i];
        }
        half = (nc * sxy - sx * sy) / (nc * sxx - sx * sx);
        got = NADIR_PI / half;
        printf("gravity-gradient pitch libration: %d zero crossings, %.9g rad/s"
               " (theory %.9g), relative %.3g\n", nc, got, want, got / want - 1.0);
        CHECK(nc >= 20);
        CHECK_REL(got, want, 7.5e-5);     /* three times the measured 2.5e-5 */
    }
}

static void test_substep_rule(void)
{
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double q0[4] = {0.0, 0.0, 0.0, 1.0};
    double w1[3] = {1.0, 0.0, 0.0}, w2[3] = {0.6, 0.0, 0.8}, w3[3] = {0.0, 0.0, 0.0};
    double w4[3] = {0.0, 1.005, 0.0}, w5[3] = {20.0, 0.0, 0.0};
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w1, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_OK);
    CHECK_EQ_INT(s.substeps, 100);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w2, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_OK);
    CHECK_EQ_INT(s.substeps, 100);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w3, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_OK);
    CHECK_EQ_INT(s.substeps, 1);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w4, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_OK);
    CHECK_EQ_INT(s.substeps, 101);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w1, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 0.5), NADIR_OK);
    CHECK_EQ_INT(s.substeps, 50);
    /* 20 rad/s for 1 s wants 2000 sub-steps: capped and reported */
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w5, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_LIMITED);
    CHECK_EQ_INT(s.substeps, NADIR_MAX_SUBSTEPS);
    CHECK((s.flags & NADIR_FLAG_SUBSTEP_CAP) != 0);
}

static void test_wheel_limits(void)
{
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    nadir_cmd_t cmd;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.0, 0.0, 0.0};
    double sp[1] = {0.0}, hb[3], h0[3];
    memset(&cmd, 0, sizeof cmd);
    add_wheel(&sc, 0.0, 0.0, 1.0, 0.0, 0.0);
    sc.wheels[0].max_speed_rad_s = 100.0;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, sp);
    /* Over the limit: clamped to 0.05 N m and flagged. */
    cmd.wheel_torque_N_m[0] = 0.2;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_LIMITED);
    CHECK((s.flags & NADIR_FLAG_WHEEL_TORQUE_CLAMP) != 0);
    CHECK_NEAR(s.wheel_torque_N_m[0], 0.05, 0.0);
    CHECK_NEAR(s.wheel_h_N_m_s[0], 0.05, 1e-15);
    /* Reaction on the body: its rate about z is -0.05 N m s / I'_zz. */
    (void)nadir_state_w_body(&s, hb);
    CHECK_NEAR(hb[2], -0.05 / (4.0 - 2e-3), 1e-15);
    /* Within the limit: no flag. */
    cmd.wheel_torque_N_m[0] = 0.01;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_OK);
    CHECK_EQ_INT(s.flags, 0);
    /* At the speed limit the wheel gives no more torque that way. */
    sp[0] = 100.0;
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, sp);
    (void)nadir_state_w_body(&s, w0);
    (void)nadir_body_momentum(&sc, w0, s.wheel_speed_rad_s, h0);
    cmd.wheel_torque_N_m[0] = 0.01;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_LIMITED);
    CHECK((s.flags & NADIR_FLAG_WHEEL_SPEED_LIMIT) != 0);
    CHECK_NEAR(s.wheel_speed_rad_s[0], 100.0, 1e-12);
    CHECK_NEAR(s.wheel_torque_N_m[0], 0.0, 0.0);
    /* ... but may be slowed down. */
    cmd.wheel_torque_N_m[0] = -0.01;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_OK);
    CHECK(s.wheel_speed_rad_s[0] < 100.0);
}

static void test_control_torque(void)
{
    /* A constant body torque about a principal axis from rest: w = tau t / I,
     * angle = tau t^2 / (2 I). */
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    nadir_cmd_t cmd;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.0, 0.0, 0.0}, wb[3];
    double z[3] = {0.0, 0.0, 1.0}, qr[4];
    int k;
    memset(&cmd, 0, sizeof cmd);
    cmd.torque_body_N_m[2] = 0.004;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    cfg.torques = NADIR_TORQUE_CONTROL;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL);
    for (k = 0; k < 100; k++) {
        CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_OK);
    }
    (void)nadir_state_w_body(&s, wb);
    CHECK_NEAR(wb[2], 0.004 * 100.0 / 4.0, 1e-14);
    nadir_quat_from_axis_angle(z, 0.004 * 100.0 * 100.0 / 8.0, qr);
    CHECK_NEAR(nadir_quat_angle(s.att[NADIR_FRAME_ICRF].q_frame_body, qr), 0.0, 1e-12);
    CHECK_NEAR(s.att[NADIR_FRAME_ICRF].wdot_rad_s2[2], 0.001, 1e-15);
    /* The control torque is ignored when its bit is off. */
    cfg.torques = 0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_OK);
    (void)nadir_state_w_body(&s, wb);
    CHECK_NEAR(nadir_vec3_norm(wb), 0.0, 0.0);
}

/* The propagator's torque sums (prop.c, torque only, factors prepared by
 * nadir_prop_init) against the public force-and-torque functions: the
 * state's angular acceleration after one step is I^-1 (tau - w x I w) at
 * the step's end, with tau from nadir_body_torque_gravity_gradient,
 * nadir_body_torque_aero and nadir_body_torque_srp at the final attitude. */
static void test_surface_torques_match(void)
{
    nadir_sc_t sc = sc_diag(0.2, 0.25, 0.1);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    nadir_env_t env;
    double q0[4], w0[3] = {0.01, -0.02, 0.005}, axis[3] = {0.3, -0.5, 0.8};
    double rm[3][3], vb[3], sb[3], rb[3], t[3], tau[3] = {0.0, 0.0, 0.0};
    double wb[3], hw[3], wxh[3], want[3], in[3][3];
    size_t n;
    int i;
    static const double nrm[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},
                                     {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    sc.n_surfaces = 6;
    for (n = 0; n < 6; n++) {
        for (i = 0; i < 3; i++) {
            sc.surfaces[n].normal_body[i] = nrm[n][i];
            sc.surfaces[n].cp_body_m[i] = 0.05 * nrm[n][i] + 0.01 * (double)(i + 1)
                                          - 0.004 * (double)n;
        }
        sc.surfaces[n].area_m2 = 0.03 + 0.01 * (double)n;
        sc.surfaces[n].cd = 2.2;
        sc.surfaces[n].rho_spec = 0.1 + 0.05 * (double)n;
        sc.surfaces[n].rho_diff = 0.3 - 0.02 * (double)n;
    }
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_POINT;
    cfg.torques = NADIR_TORQUE_GG | NADIR_TORQUE_AERO | NADIR_TORQUE_SRP;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    nadir_quat_from_axis_angle(axis, 0.9, q0);
    memset(&env, 0, sizeof env);
    env.density_kg_m3 = 3e-12;
    env.v_rel_icrf_m_s[0] = 120.0;
    env.v_rel_icrf_m_s[1] = 7400.0;
    env.v_rel_icrf_m_s[2] = -300.0;
    env.sun_icrf[0] = 0.6;
    env.sun_icrf[1] = -0.48;
    env.sun_icrf[2] = 0.64;
    env.solar_flux_W_m2 = 1361.0;
    env.sun_fraction = 1.0;
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, NULL, 0.1), NADIR_OK);
    nadir_quat_to_dcm(s.att[NADIR_FRAME_ICRF].q_frame_body, rm);
    nadir_mat3_mul_vec(rm, env.v_rel_icrf_m_s, vb);
    nadir_mat3_mul_vec(rm, env.sun_icrf, sb);
    nadir_mat3_mul_vec(rm, s.pos[NADIR_FRAME_ICRF].r_m, rb);
    memcpy(in, sc.inertia_kg_m2, sizeof in);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(p.gm_central_m3_s2, rb, in, t), NADIR_OK);
    nadir_vec3_axpy(tau, 1.0, t, tau);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, env.density_kg_m3, vb, NULL, t), NADIR_OK);
    nadir_vec3_axpy(tau, 1.0, t, tau);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, env.solar_flux_W_m2 / NADIR_C_M_S, sb, NULL, t),
                 NADIR_OK);
    nadir_vec3_axpy(tau, 1.0, t, tau);
    (void)nadir_state_w_body(&s, wb);
    nadir_mat3_mul_vec(in, wb, hw);
    nadir_vec3_cross(wb, hw, wxh);
    nadir_vec3_axpy(tau, -1.0, wxh, t);
    for (i = 0; i < 3; i++) {
        want[i] = t[i] / sc.inertia_kg_m2[i][i];
    }
    nadir_mat3_mul_vec(rm, s.att[NADIR_FRAME_ICRF].wdot_rad_s2, t);
    for (i = 0; i < 3; i++) {
        CHECK_REL(t[i], want[i], 1e-12);
    }
}

static void test_two_body_orbit(void)
{
    /* The orbit integrated beside the attitude: a circular LEO returns to
     * its start after one period (analytic), to 1 mm. */
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.0, 0.0, 0.0}, d[3];
    double n_orb = sqrt(NADIR_GM_EARTH_M3_S2 / (7000e3 * 7000e3 * 7000e3));
    double v[3] = {0.0, 7000e3 * n_orb, 0.0}, period = 2.0 * NADIR_PI / n_orb;
    long k, steps = (long)floor(period);
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, v, q0, w0, NULL);
    for (k = 0; k < steps; k++) {
        (void)nadir_prop_step(&p, &s, NULL, NULL, 1.0);
    }
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, period - (double)steps),
                 NADIR_OK);
    nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].r_m, -1.0, R_LEO, d);
    printf("circular LEO after one period: %.3g m from the start\n",
           nadir_vec3_norm(d));
    CHECK_NEAR(nadir_vec3_norm(d), 0.0, 3e-7);     /* three times the measured 9.5e-8 m */
    CHECK_NEAR(s.pos[NADIR_FRAME_ICRF].a_m_s2[0], -NADIR_GM_EARTH_M3_S2 / (7000e3 * 7000e3),
               1e-9);
}

static void test_errors(void)
{
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0), bad;
    nadir_prop_cfg_t cfg, bc;
    nadir_prop_t p, p0;
    nadir_state_t s, s0;
    nadir_env_t env;
    nadir_cmd_t cmd;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.01, 0.0, 0.0};
    double qbad[4] = {0.0, 0.0, 0.0, 1.01}, nanv[3] = {NAN, 0.0, 0.0};
    double zero[3] = {0.0, 0.0, 0.0};
    nadir_time_t late;

    nadir_prop_cfg_default(&cfg);
    cfg.torques = NADIR_TORQUE_ALL;
    /* nadir_prop_init */
    CHECK_EQ_INT(nadir_prop_init(NULL, &sc, &cfg), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_init(&p, NULL, &cfg), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, NULL), NADIR_EINVAL);
    memset(&p0, 0x5a, sizeof p0);
    p = p0;
    bc = cfg;
    bc.gm_m3_s2 = 0.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &bc), NADIR_EINVAL);
    bc.gm_m3_s2 = NAN;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &bc), NADIR_EINVAL);
    bc = cfg;
    bc.gravity = (nadir_gravity_t)7;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &bc), NADIR_EINVAL);
    bc = cfg;
    bc.torques = 0x10;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &bc), NADIR_EINVAL);
    bad = sc;
    bad.inertia_kg_m2[0][1] = 0.1;   /* not symmetric */
    CHECK_EQ_INT(nadir_prop_init(&p, &bad, &cfg), NADIR_EINVAL);
    CHECK(memcmp(&p, &p0, sizeof p) == 0);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);

    /* nadir_state_init */
    CHECK_EQ_INT(nadir_state_init(NULL, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, NULL, epoch(), R_LEO, V_LEO, q0, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), NULL, V_LEO, q0, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, NULL, q0, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, NULL, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, NULL, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), nanv, V_LEO, q0, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, qbad, w0, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, nanv, NULL), NADIR_EINVAL);
    {
        nadir_sc_t sw = sc;
        nadir_prop_t pw;
        double spn[1] = {NAN};
        add_wheel(&sw, 1.0, 0.0, 0.0, 0.0, 0.0);
        CHECK_EQ_INT(nadir_prop_init(&pw, &sw, &cfg), NADIR_OK);
        CHECK_EQ_INT(nadir_state_init(&s, &pw, epoch(), R_LEO, V_LEO, q0, w0, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &pw, epoch(), R_LEO, V_LEO, q0, w0, spn), NADIR_EINVAL);
    }

    /* nadir_prop_step: every rejection leaves the state as it was */
    CHECK_EQ_INT(nadir_state_init(&s0, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL), NADIR_OK);
    nadir_env_default(&env);
    env.density_kg_m3 = 1e-12;
    env.v_rel_icrf_m_s[1] = 7500.0;
    env.solar_flux_W_m2 = 1361.0;
    memset(&cmd, 0, sizeof cmd);
    s = s0;
    CHECK_EQ_INT(nadir_prop_step(NULL, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, NULL, &env, &cmd, 1.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 0.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, -1.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, NAN), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, INFINITY), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1e-10), NADIR_EINVAL);
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    s.att[NADIR_FRAME_ICRF].q_frame_body[3] = 1.01;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    CHECK_NEAR(s.att[NADIR_FRAME_ICRF].q_frame_body[3], 1.01, 0.0);
    s = s0;
    s.att[NADIR_FRAME_ICRF].w_rad_s[1] = NAN;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    s = s0;
    s.pos[NADIR_FRAME_ICRF].v_m_s[2] = INFINITY;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    s = s0;
    memcpy(s.pos[NADIR_FRAME_ICRF].r_m, zero, sizeof zero);
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    s = s0;
    env.density_kg_m3 = -1.0;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    env.density_kg_m3 = 1e-12;
    env.v_rel_icrf_m_s[0] = NAN;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    env.v_rel_icrf_m_s[0] = 0.0;
    env.sun_icrf[0] = 0.5;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    env.sun_icrf[0] = 1.0;
    env.sun_fraction = 1.5;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    env.sun_fraction = 1.0;
    env.solar_flux_W_m2 = -1.0;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    env.solar_flux_W_m2 = 1361.0;
    cmd.torque_body_N_m[0] = NAN;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 1.0), NADIR_EINVAL);
    cmd.torque_body_N_m[0] = 0.0;
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    /* Time range: a step that leaves the representable span. */
    CHECK_EQ_INT(nadir_time_from_utc(NADIR_TIME_MJD_MAX, 86000.0, &late, NULL), NADIR_OK);
    s.t = late;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 5e8), NADIR_ERANGE);
    s = s0;
    CHECK(nadir_prop_step(&p, &s, &env, &cmd, 1.0) >= 0);
    /* A NULL environment is computed from the models. */
    s = s0;
    CHECK(nadir_prop_step(&p, &s, NULL, &cmd, 1.0) >= 0);
    CHECK_EQ_INT(nadir_state_w_body(NULL, w0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_state_w_body(&s, NULL), NADIR_EINVAL);
    /* Defaults tolerate NULL. */
    nadir_prop_cfg_default(NULL);
    nadir_env_default(NULL);
    CHECK(1);
}

static void test_state_init_aliasing(void)
{
    /* re-initialising a state from its own parts */
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double q0[4] = {0.0, 0.0, 0.6, 0.8}, w0[3] = {0.01, 0.02, 0.03}, wb[3];
    add_wheel(&sc, 0.0, 0.0, 1.0, 0.0, 0.0);
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    {
        double sp[1] = {42.0};
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, sp), NADIR_OK);
    }
    (void)nadir_state_w_body(&s, wb);
    CHECK_EQ_INT(nadir_state_init(&s, &p, s.t, s.pos[NADIR_FRAME_ICRF].r_m,
                                  s.pos[NADIR_FRAME_ICRF].v_m_s,
                                  s.att[NADIR_FRAME_ICRF].q_frame_body, wb,
                                  s.wheel_speed_rad_s), NADIR_OK);
    CHECK_NEAR(s.pos[NADIR_FRAME_ICRF].r_m[0], R_LEO[0], 0.0);
    CHECK_NEAR(s.att[NADIR_FRAME_ICRF].q_frame_body[2], 0.6, 1e-15);
    CHECK_NEAR(s.wheel_speed_rad_s[0], 42.0, 0.0);
}

static void test_long_run_epoch(void)
{
    /* 10^5 steps of 0.1 s through the propagator land exactly 10^4 s on. */
    nadir_sc_t sc = sc_diag(2.0, 3.0, 4.0);
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.0, 0.0, 0.0};
    long k;
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    (void)nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL);
    for (k = 0; k < 100000; k++) {
        (void)nadir_prop_step(&p, &s, NULL, NULL, 0.1);
    }
    CHECK(s.t.tt_ns - epoch().tt_ns == INT64_C(10000000000000));
}

/* nadir_prop_set_torques: unknown bits refused with the propagator
 * unchanged; toggling the environment-driven torques every step (as
 * nadir-fsw does while its environment is missing) keeps the orbit's
 * history: the orbit, bit for bit, that of a run that never toggles, with
 * no restart of the integrator. */
static void test_set_torques(void)
{
    static nadir_prop_t p, q, p0;
    nadir_sc_t sc = sc_diag(4.0, 5.0, 3.0);
    nadir_prop_cfg_t cfg;
    nadir_state_t s, t;
    double q0[4] = {0.0, 0.0, 0.0, 1.0}, w0[3] = {0.001, 0.0, 0.0};
    long k, same = 0, starts = 0;
    sc.n_surfaces = 1;
    sc.surfaces[0].area_m2 = 0.5;
    sc.surfaces[0].normal_body[0] = 1.0;
    sc.surfaces[0].cp_body_m[1] = 0.1;
    sc.surfaces[0].cd = 2.2;
    sc.surfaces[0].rho_spec = 0.1;
    sc.surfaces[0].rho_diff = 0.2;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_J2;
    cfg.torques = NADIR_TORQUE_ALL;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    p0 = p;
    CHECK_EQ_INT(nadir_prop_set_torques(NULL, 0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_set_torques(&p, NADIR_TORQUE_ALL + 1), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_set_torques(&p, UINT32_MAX), NADIR_EINVAL);
    CHECK(memcmp(&p, &p0, sizeof p) == 0);
    q = p;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R_LEO, V_LEO, q0, w0, NULL), NADIR_OK);
    t = s;
    for (k = 0; k < 3000; k++) {
        uint32_t m = (k % 2 == 0) ? NADIR_TORQUE_ALL
                                  : (NADIR_TORQUE_ALL & ~(NADIR_TORQUE_AERO | NADIR_TORQUE_SRP));
        CHECK_EQ_INT(nadir_prop_set_torques(&q, m), NADIR_OK);
        if (nadir_prop_step(&p, &s, NULL, NULL, 0.1) < 0
            || nadir_prop_step(&q, &t, NULL, NULL, 0.1) < 0) {
            CHECK(0);
            return;
        }
        starts += (t.flags & NADIR_FLAG_ORBIT_START) != 0;
        same += memcmp(s.pos[NADIR_FRAME_ICRF].r_m, t.pos[NADIR_FRAME_ICRF].r_m,
                       sizeof s.pos[NADIR_FRAME_ICRF].r_m) == 0
                && memcmp(s.pos[NADIR_FRAME_ICRF].v_m_s, t.pos[NADIR_FRAME_ICRF].v_m_s,
                          sizeof s.pos[NADIR_FRAME_ICRF].v_m_s) == 0;
    }
    printf("torques toggled every step for 300 s: orbit equal to the untoggled run, bit for"
           " bit, at %ld of 3000 steps; %ld integrator start(s)\n", same, starts);
    CHECK(same == 3000);
    CHECK(starts == 1);
}

int main(void)
{
    test_axisymmetric_closed_form();
    test_invariants();
    test_gravity_gradient_libration();
    test_substep_rule();
    test_wheel_limits();
    test_control_torque();
    test_surface_torques_match();
    test_two_body_orbit();
    test_errors();
    test_long_run_epoch();
    test_state_init_aliasing();
    test_set_torques();
    return HARNESS_DONE();
}
