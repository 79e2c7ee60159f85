/*
 * test_fsw_sil.c - the SIL scenario file, the initial LVLH attitude, the
 * environment and frames the flight module publishes, the example
 * controller's law, and a short closed loop in one process over memq://.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ctrl.h"
#include "env_sil.h"
#include "fsw.h"
#include "host_clock.h"
#include "harness.h"
#include "nadir/geo.h"
#include "silcfg.h"

#define SCN "sim/scenarios/sil_default.scn"
#define DEG (NADIR_PI / 180.0)

static sil_cfg_t g_cfg;

/* A copy of the default scenario with `extra` appended, in a temp file. */
static int variant(const char *extra, char *path, size_t len, const char *drop)
{
    FILE *in = fopen(SCN, "r"), *out;
    char line[4200];
    int fd;
    snprintf(path, len, "/tmp/nadir-test-sil-XXXXXX");
    fd = mkstemp(path);
    if (in == NULL || fd < 0) {
        if (in != NULL) {
            fclose(in);
        }
        return -1;
    }
    out = fdopen(fd, "w");
    while (fgets(line, sizeof line, in) != NULL) {
        if (drop != NULL && strncmp(line, drop, strlen(drop)) == 0) {
            continue;
        }
        fputs(line, out);
    }
    fputs(extra, out);
    fclose(in);
    fclose(out);
    return 0;
}

static int load_variant(const char *extra, const char *drop)
{
    char path[64];
    FILE *null;
    int rc;
    if (variant(extra, path, sizeof path, drop) != 0) {
        return -2;
    }
    null = fopen("/dev/null", "w");
    rc = sil_cfg_load(path, &g_cfg, null != NULL ? null : stderr);
    remove(path);
    if (null != NULL) {
        fclose(null);
    }
    return rc;
}

static void test_cfg(void)
{
    nadir_prop_t p;
    nadir_state_t s;
    fsw_tel_t tel;
    double m[3][3], q_il[4], ang, wb[3];

    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    CHECK_EQ_INT((long)g_cfg.scn.sc.n_wheels, 4);
    CHECK_EQ_INT((long)g_cfg.scn.sc.n_surfaces, 6);
    CHECK(g_cfg.have_init_lvlh);
    CHECK_NEAR(g_cfg.init_lvlh_error_rad, 10.0 * DEG, 1e-15);
    CHECK_NEAR(g_cfg.init_lvlh_axis[0], 1.0 / sqrt(3.0), 1e-15);
    CHECK_NEAR(g_cfg.state_hz, 1.0, 0.0);
    CHECK_NEAR(g_cfg.ctrl_bias_rad_s[1], -100.0, 0.0);
    CHECK_EQ_INT(g_cfg.ctrl_friction_ff, 1);
    CHECK_NEAR(g_cfg.scn.step_s, 0.1, 0.0);
    CHECK_EQ_INT(g_cfg.scn.n_steps, 170310);

    /* the initial attitude is LVLH turned by 10 deg; the rate is LVLH's */
    CHECK_EQ_INT(nadir_prop_init(&p, &g_cfg.scn.sc, &g_cfg.scn.cfg), NADIR_OK);
    CHECK_EQ_INT(sil_cfg_initial_state(&g_cfg, &p, &s, stderr), 0);
    CHECK_EQ_INT(nadir_geo_icrf_to_lvlh(g_cfg.scn.r_icrf_m, g_cfg.scn.v_icrf_m_s, m),
                 NADIR_OK);
    nadir_quat_from_dcm(m, q_il);
    ang = nadir_quat_angle(q_il, s.att[NADIR_FRAME_ICRF].q_frame_body);
    CHECK_NEAR(ang, 10.0 * DEG, 1e-12);
    CHECK_EQ_INT(fsw_frames_sync(&p, NULL, &s, &tel), 0);
    CHECK_NEAR(tel.pointing_error_rad, 10.0 * DEG, 1e-12);
    CHECK_NEAR(nadir_vec3_norm(s.att[NADIR_FRAME_LVLH].w_rad_s), 0.0, 1e-15);
    CHECK_EQ_INT(nadir_state_w_body(&s, wb), NADIR_OK);
    /* orbit rate sqrt(mu / a^3) */
    CHECK_NEAR(nadir_vec3_norm(wb), sqrt(NADIR_GM_EARTH_M3_S2 / pow(6878137.0, 3)), 1e-9);

    /* errors name the line; nothing half-loaded is used */
    CHECK_EQ_INT(load_variant("sil_bogus = 1\n", NULL), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_state_hz = 2\n", NULL), -EINVAL);            /* twice */
    CHECK_EQ_INT(load_variant("sil_ap = 500\n", "sil_ap"), -ERANGE);             /* range */
    CHECK_EQ_INT(load_variant("sil_ap = x\n", "sil_ap"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_ap = 1 2\n", "sil_ap"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_ap\n", "sil_ap"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_ctrl_bias_rad_s = 1 2 3\n", "sil_ctrl_bias"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_init_lvlh_axis = 0 0 0\n", "sil_init_lvlh_axis"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_ctrl_friction_ff = 0.5\n", "sil_ctrl_friction_ff"), -EINVAL);
    CHECK_EQ_INT(load_variant("sil_ctrl_cmd_timeout_s = 20\n", "sil_ctrl_cmd_timeout_s"), -EINVAL);
    CHECK_EQ_INT(load_variant("bogus_key = 1\n", NULL), -EINVAL);                /* scn's check */
    CHECK_EQ_INT(load_variant("sil_ap = 4\n", "sil_ap"), 0);
    CHECK_NEAR(g_cfg.indices.ap, 4.0, 0.0);
    {
        FILE *null = fopen("/dev/null", "w");
        CHECK_EQ_INT(sil_cfg_load("/nonexistent/x.scn", &g_cfg, null), -ENOENT);
        if (null != NULL) {
            fclose(null);
        }
    }
}

/* The SIL scenario's reader is bounded like the scenario's: NUL bytes, long
 * lines, devices, directories and endless inputs are refused with a reason,
 * and a refused load reports -1 (nothing half-loaded is used). */
static int load_bytes(const char *prefix, size_t n_prefix, const char *suffix, size_t n_suffix)
{
    char path[64], line[4200];
    FILE *in = fopen(SCN, "r"), *out, *null;
    int fd, rc;
    snprintf(path, sizeof path, "/tmp/nadir-test-sil-XXXXXX");
    fd = mkstemp(path);
    if (in == NULL || fd < 0 || (out = fdopen(fd, "w")) == NULL) {
        if (in != NULL) {
            fclose(in);
        }
        return -2;
    }
    fwrite(prefix, 1, n_prefix, out);
    while (fgets(line, sizeof line, in) != NULL) {
        fputs(line, out);
    }
    fwrite(suffix, 1, n_suffix, out);
    fclose(in);
    fclose(out);
    null = fopen("/dev/null", "w");
    rc = sil_cfg_load(path, &g_cfg, null != NULL ? null : stderr);
    remove(path);
    if (null != NULL) {
        fclose(null);
    }
    return rc;
}

static void test_cfg_hostile(void)
{
    static char big[5000];
    static const char *const sources[] = {"/dev/zero", "/dev/urandom", "/", "/dev/null"};
    size_t i;
    FILE *null = fopen("/dev/null", "w");
    int n = 0;
    for (i = 0; i < sizeof sources / sizeof sources[0]; i++, n++) {
        CHECK_EQ_INT(sil_cfg_load(sources[i], &g_cfg, null != NULL ? null : stderr), -EINVAL);
    }
    if (null != NULL) {
        fclose(null);
    }
    /* a NUL at the start of a line that would change the mass, in a sil_
     * line, at the very end, and a long NUL prefix before a valid line */
    CHECK_EQ_INT(load_bytes("\0mass_kg = -5\n", 14, "", 0), -EINVAL);
    CHECK_EQ_INT(load_bytes("", 0, "sil_ap = 4\0\n", 12), -EINVAL);
    CHECK_EQ_INT(load_bytes("", 0, "\0", 1), -EINVAL);
    memset(big, 0, sizeof big);
    CHECK_EQ_INT(load_bytes(big, sizeof big, "", 0), -EINVAL);
    n += 4;
    /* a line one byte over the limit, and one at the limit */
    memset(big, '#', sizeof big);
    CHECK_EQ_INT(load_bytes(big, SCN_MAX_LINE + 1, "", 0), -E2BIG);
    big[SCN_MAX_LINE] = '\n';
    CHECK_EQ_INT(load_bytes(big, SCN_MAX_LINE + 1, "", 0), 0);
    n += 2;
    printf("sil scenario reader: %d hostile inputs tried\n", n);
}

static void test_env(void)
{
    nadir_prop_t p;
    nadir_state_t s;
    nadir_env_t env;
    fsw_env_cfg_t ec;
    fsw_tel_t tel;
    const char *model = "x";
    double vrel, r_geoc, r_icrf;

    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    CHECK_EQ_INT(nadir_prop_init(&p, &g_cfg.scn.sc, &g_cfg.scn.cfg), NADIR_OK);
    CHECK_EQ_INT(sil_cfg_initial_state(&g_cfg, &p, &s, stderr), 0);
    memset(&ec, 0, sizeof ec);
    ec.indices = g_cfg.indices;
    ec.atmos_n = g_cfg.atmos_n;
    CHECK_EQ_INT(fsw_env_compute(&ec, &s, &env, &model), 0);
    /* Harris-Priester at ~500 km, F = 150: a few 1e-13 .. 1e-12 kg/m^3 */
    CHECK(env.density_kg_m3 > 1e-13 && env.density_kg_m3 < 3e-12);
    CHECK_NEAR(nadir_vec3_norm(env.sun_icrf), 1.0, 1e-12);
    /* early January: ~1.034 x 1361 W/m^2 at perihelion */
    CHECK(env.solar_flux_W_m2 > 1400.0 && env.solar_flux_W_m2 < 1415.0);
    CHECK(env.sun_fraction >= 0.0 && env.sun_fraction <= 1.0);
    /* relative to the co-rotating air: |v| minus up to ~0.5 km/s */
    vrel = nadir_vec3_norm(env.v_rel_icrf_m_s);
    CHECK(vrel > 7612.6 - 500.0 && vrel < 7612.6 + 500.0);
    CHECK(fabs(vrel - 7612.6) > 1.0);
    CHECK_EQ_INT(fsw_env_compute(NULL, &s, &env, &model), -EINVAL);
    CHECK_EQ_INT(fsw_env_compute(&ec, &s, &env, NULL), 0);
    ec.atmos_n = 10.0;     /* out of the model's range */
    CHECK_EQ_INT(fsw_env_compute(&ec, &s, &env, &model), -ERANGE);
    CHECK(strcmp(model, "atmosphere") == 0);

    /* frames: GEOC keeps |r|, geodetic height ~500 km, torques non-zero */
    CHECK_EQ_INT(fsw_frames_sync(&p, &env, &s, &tel), 0);
    CHECK((s.valid & NADIR_FRAME_BIT(NADIR_FRAME_GEOC)) != 0);
    CHECK((s.valid & NADIR_FRAME_BIT(NADIR_FRAME_LVLH)) != 0);
    r_geoc = nadir_vec3_norm(s.pos[NADIR_FRAME_GEOC].r_m);
    r_icrf = nadir_vec3_norm(s.pos[NADIR_FRAME_ICRF].r_m);
    CHECK_NEAR(r_geoc, r_icrf, 1e-6);
    CHECK(tel.h_m > 480e3 && tel.h_m < 525e3);
    CHECK(nadir_vec3_norm(tel.torque_gg_body_N_m) > 0.0);
    CHECK(nadir_vec3_norm(tel.torque_aero_body_N_m) > 0.0);
    CHECK_NEAR(tel.mjd_utc, 60676.0, 1e-9);
}

/* The telemetry's environment (fsw_env_compute, configured as fsw_init
 * does from the propagator's cfg) against the core's own, which drives the
 * dynamics: the aero + radiation angular acceleration of one step from the
 * same state, with either, every 97th step of one orbit; and with the
 * environment held for sil_env_period_s as the telemetry holds it.  The
 * figures are those env_sil.h states. */
static nadir_prop_t g_ep, g_ep_grav;
static nadir_state_t g_ea, g_e1, g_e2, g_e0;
static void test_env_vs_core(void)
{
    fsw_env_cfg_t ec;
    nadir_env_t env, held;
    const char *model = "";
    double worst = 0.0, worst_held = 0.0, ref = 0.0, d1[3], d2[3], dd[3];
    long k, n_orbit;
    int i, fails = 0;

    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    CHECK_EQ_INT(nadir_prop_init(&g_ep, &g_cfg.scn.sc, &g_cfg.scn.cfg), NADIR_OK);
    g_ep_grav = g_ep;
    g_ep_grav.cfg.torques &= ~(NADIR_TORQUE_AERO | NADIR_TORQUE_SRP);
    CHECK((g_ep.cfg.torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) != 0);
    CHECK_EQ_INT(sil_cfg_initial_state(&g_cfg, &g_ep, &g_ea, stderr), 0);
    CHECK_EQ_INT(nadir_prop_start(&g_ep, &g_ea, g_cfg.scn.step_s), NADIR_OK);
    memset(&ec, 0, sizeof ec);
    ec.indices = g_ep.cfg.atmos;
    ec.atmos_n = g_ep.cfg.hp_exponent;
    ec.eop = g_ep.cfg.eop;
    CHECK_NEAR(ec.atmos_n, g_cfg.atmos_n, 0.0);   /* one exponent for the run */
    nadir_env_default(&held);
    n_orbit = (long)(5677.0 / g_cfg.scn.step_s);
    for (k = 0; k < n_orbit && fails == 0; k++) {
        if (k % 10 == 0 && fsw_env_compute(&ec, &g_ea, &held, &model) != 0) {
            fails++;
        }
        if (k % 97 == 0) {
            if (fsw_env_compute(&ec, &g_ea, &env, &model) != 0) {
                fails++;
                break;
            }
            g_e1 = g_ea; g_e2 = g_ea; g_e0 = g_ea;
            fails += nadir_prop_step(&g_ep, &g_e1, &env, NULL, g_cfg.scn.step_s) < 0;
            fails += nadir_prop_step(&g_ep, &g_e2, NULL, NULL, g_cfg.scn.step_s) < 0;
            fails += nadir_prop_step(&g_ep_grav, &g_e0, NULL, NULL, g_cfg.scn.step_s) < 0;
            for (i = 0; i < 3; i++) {
                d1[i] = g_e1.att[NADIR_FRAME_ICRF].wdot_rad_s2[i] - g_e0.att[NADIR_FRAME_ICRF].wdot_rad_s2[i];
                d2[i] = g_e2.att[NADIR_FRAME_ICRF].wdot_rad_s2[i] - g_e0.att[NADIR_FRAME_ICRF].wdot_rad_s2[i];
                dd[i] = d1[i] - d2[i];
            }
            if (nadir_vec3_norm(dd) > worst) {
                worst = nadir_vec3_norm(dd);
                ref = nadir_vec3_norm(d2);
            }
            g_e1 = g_ea;
            fails += nadir_prop_step(&g_ep, &g_e1, &held, NULL, g_cfg.scn.step_s) < 0;
            for (i = 0; i < 3; i++) {
                dd[i] = g_e1.att[NADIR_FRAME_ICRF].wdot_rad_s2[i] - g_e2.att[NADIR_FRAME_ICRF].wdot_rad_s2[i];
            }
            if (nadir_vec3_norm(dd) > worst_held) {
                worst_held = nadir_vec3_norm(dd);
            }
        }
        fails += nadir_prop_step(&g_ep, &g_ea, NULL, NULL, g_cfg.scn.step_s) < 0;
    }
    CHECK_EQ_INT(fails, 0);
    printf("env vs core over %ld steps: aero+srp angular acceleration differs by %.3e "
           "rad/s^2 (of %.3e); held 1 s: %.3e\n", k, worst, ref, worst_held);
    CHECK(ref > 1e-7);                 /* the torques are there to compare */
    CHECK(worst < 1.2e-10);            /* measured 3.9e-11 */
    CHECK(worst_held < 5.5e-9);        /* measured 1.8e-9 */
}

static void test_law(void)
{
    ctrl_law_t c;
    ctrl_in_t in;
    ctrl_out_t out;
    double sum[3], q[4], axis[3] = {0.0, 0.0, 1.0};
    size_t i, k;
    FILE *null = fopen("/dev/null", "w");

    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    CHECK_EQ_INT(ctrl_law_init(&c, &g_cfg, stderr), 0);
    /* A A+ = identity, A P = 0 */
    for (i = 0; i < 3; i++) {
        size_t j;
        for (j = 0; j < 3; j++) {
            double s = 0.0;
            for (k = 0; k < c.n; k++) {
                s += c.axis[k][i] * c.pinv[k][j];
            }
            CHECK_NEAR(s, i == j ? 1.0 : 0.0, 1e-14);
        }
        for (j = 0; j < c.n; j++) {
            double s = 0.0;
            for (k = 0; k < c.n; k++) {
                s += c.axis[k][i] * c.null_proj[k][j];
            }
            CHECK_NEAR(s, 0.0, 1e-14);
        }
    }
    /* an error of 1 deg about body z, at rest, wheels at their bias, no
     * friction feedforward: the wheels' torque on the body, -A tau, is the
     * PD torque -Kp e (w = 0, so no gyroscopic term) */
    c.friction_ff = 0;
    memset(&in, 0, sizeof in);
    nadir_quat_from_axis_angle(axis, 1.0 * DEG, q);
    memcpy(in.q_lvlh_body, q, sizeof q);
    for (k = 0; k < c.n; k++) {
        in.wheel_speed_rad_s[k] = c.bias_rad_s[k];
        in.wheel_h_N_m_s[k] = c.j_kg_m2[k] * c.bias_rad_s[k];
    }
    ctrl_law_step(&c, &in, &out);
    CHECK_NEAR(out.error_rad, 1.0 * DEG, 1e-12);
    memset(sum, 0, sizeof sum);
    for (k = 0; k < c.n; k++) {
        nadir_vec3_axpy(sum, -out.torque_N_m[k], c.axis[k], sum);
    }
    for (i = 0; i < 3; i++) {
        double want = -(c.kp[i][2] * 2.0 * q[2]);
        CHECK_NEAR(sum[i], want, 1e-12);
    }
    CHECK(sum[2] < 0.0);     /* turns the body back about -z */
    CHECK(!out.h_limited && !out.torque_scaled);
    /* the same, with a rate: damping opposes it */
    in.w_lvlh_rad_s[2] = 0.01;
    ctrl_law_step(&c, &in, &out);
    CHECK(out.tau_body_N_m[2] < -c.kd[2][2] * 0.01 * 0.99);
    in.w_lvlh_rad_s[2] = 0.0;
    /* a huge error: torques scaled to the limit, direction kept */
    nadir_quat_from_axis_angle(axis, 170.0 * DEG, q);
    memcpy(in.q_lvlh_body, q, sizeof q);
    in.w_lvlh_rad_s[2] = 5.0;
    ctrl_law_step(&c, &in, &out);
    CHECK(out.torque_scaled);
    {
        double mx = 0.0;
        for (k = 0; k < c.n; k++) {
            mx = fabs(out.torque_N_m[k]) > mx ? fabs(out.torque_N_m[k]) : mx;
            CHECK(fabs(out.torque_N_m[k]) <= c.max_torque_N_m[k]);
        }
        CHECK_NEAR(mx, c.max_torque_N_m[0], 1e-15);
    }
    /* a wheel at its momentum limit gets no torque that speeds it up */
    memcpy(in.q_lvlh_body, (double[4]){0.0, 0.0, 0.0, 1.0}, sizeof in.q_lvlh_body);
    in.w_lvlh_rad_s[2] = 0.0;
    in.wheel_speed_rad_s[0] = 0.95 * 628.0;
    ctrl_law_step(&c, &in, &out);
    CHECK(out.h_limited || out.torque_N_m[0] <= 0.0);
    CHECK(out.torque_N_m[0] <= 0.0);
    /* friction feedforward adds the modelled friction */
    for (k = 0; k < c.n; k++) {
        in.wheel_speed_rad_s[k] = c.bias_rad_s[k];
    }
    {
        double t0[NADIR_MAX_WHEELS];
        c.friction_ff = 0;
        ctrl_law_step(&c, &in, &out);
        memcpy(t0, out.torque_N_m, sizeof t0);
        c.friction_ff = 1;
        ctrl_law_step(&c, &in, &out);
        CHECK_NEAR(out.torque_N_m[0] - t0[0], 5e-6 + 1e-8 * 100.0, 1e-15);
        CHECK_NEAR(out.torque_N_m[1] - t0[1], -5e-6 - 1e-8 * 100.0, 1e-15);
    }
    /* non-finite input: zero torque */
    in.q_lvlh_body[0] = NAN;
    ctrl_law_step(&c, &in, &out);
    for (k = 0; k < c.n; k++) {
        CHECK_NEAR(out.torque_N_m[k], 0.0, 0.0);
    }
    /* fewer than three wheels, or coplanar axes: refused */
    g_cfg.scn.sc.n_wheels = 2;
    CHECK_EQ_INT(ctrl_law_init(&c, &g_cfg, null != NULL ? null : stderr), -1);
    g_cfg.scn.sc.n_wheels = 3;
    g_cfg.scn.sc.wheels[2] = g_cfg.scn.sc.wheels[0];
    CHECK_EQ_INT(ctrl_law_init(&c, &g_cfg, null != NULL ? null : stderr), -1);
    if (null != NULL) {
        fclose(null);
    }
}

/* Flight module and controller in one process over memq://: 400 s. */
static void test_loop(void)
{
    static fsw_t f;
    static ctrl_node_t c;
    fsw_opts_t o;
    nadir_bridge_cfg_t bc;
    lcm_t *l;
    FILE *null = fopen("/dev/null", "w");

    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    fsw_opts_default(&o);
    o.lockstep = 1;
    o.duration_s = 400.0;
    nadir_bridge_cfg_default(&bc);
    {
        /* authenticated, as make run: a key both sides hold */
        unsigned char key[NADIR_KEY_LEN];
        memset(key, 0x5a, sizeof key);
        CHECK_EQ_INT(nadir_keyring_add(&bc.keys, 1, key, NULL), 0);
    }
    l = lcm_create("memq://");
    CHECK(l != NULL);
    if (l == NULL) {
        if (null != NULL) {
            fclose(null);
        }
        return;
    }
    CHECK_EQ_INT(ctrl_node_init(&c, &g_cfg, &bc, l, stderr), 0);
    CHECK_EQ_INT(fsw_init(&f, &g_cfg, &o, &bc, l, stderr), 0);
    CHECK_EQ_INT(fsw_run(&f, stderr), 0);
    CHECK_EQ_INT(f.k, 4000);
    CHECK_EQ_INT(f.lockstep_misses, 0);
    CHECK_EQ_INT((long)f.bridge.cnt.accepted, 400);
    CHECK_EQ_INT((long)f.bridge.cnt.rejected, 0);
    CHECK_EQ_INT((long)f.bridge.cnt.watchdog_trips, 0);
    CHECK(!f.bridge.safe);
    /* 10 deg at the start; settled well inside 0.1 deg after 400 s */
    CHECK(f.pointing_error_rad < 0.01 * DEG);
    CHECK_EQ_INT((long)c.n_states, 400);
    fsw_finish(&f, null != NULL ? null : stderr);
    ctrl_node_close(&c);
    lcm_destroy(l);

    /* no controller: the wheels stay in safe mode, nothing is applied */
    l = lcm_create("memq://");
    o.lockstep = 0;
    o.duration_s = 10.0;
    CHECK_EQ_INT(fsw_init(&f, &g_cfg, &o, &bc, l, stderr), 0);
    CHECK_EQ_INT(fsw_run(&f, stderr), 0);
    CHECK(f.bridge.safe);
    CHECK_NEAR(f.s.wheel_torque_N_m[0], 0.0, 0.0);
    fsw_finish(&f, null != NULL ? null : stderr);
    lcm_destroy(l);
    /* a wheel bus that is not there, and a bad URL, fail cleanly */
    o.wheels = "can:nadirnoif0";
    {
        /* no such interface, or (a host without CAN) no such socket family */
        int rc = fsw_init(&f, &g_cfg, &o, &bc, NULL, null != NULL ? null : stderr);
        printf("fsw_init on a missing CAN interface: %d (%s)\n", rc, strerror(-rc));
        CHECK(rc == -ENODEV || rc == -EAFNOSUPPORT);
    }
    o.wheels = "model";
    bc.url = "bogus://nowhere";
    CHECK_EQ_INT(fsw_init(&f, &g_cfg, &o, &bc, NULL, null != NULL ? null : stderr), -EIO);
    if (null != NULL) {
        fclose(null);
    }
}

/* --realtime: absolute deadlines, so a late step is caught up and 2 s of
 * flight time take 2 s of wall time, not 2 s plus the delays. */
static void test_realtime(void)
{
    static fsw_t f;
    fsw_opts_t o;
    nadir_bridge_cfg_t bc;
    lcm_t *l = lcm_create("memq://");
    FILE *null = fopen("/dev/null", "w");
    double w0, wall;
    int rc = 1, k;
    CHECK_EQ_INT(sil_cfg_load(SCN, &g_cfg, stderr), 0);
    fsw_opts_default(&o);
    o.realtime = 1;
    o.duration_s = 2.0;
    nadir_bridge_cfg_default(&bc);
    bc.insecure = 1;    /* pacing only: no command is sent */
    CHECK_EQ_INT(fsw_init(&f, &g_cfg, &o, &bc, l, stderr), 0);
    w0 = nadir_clock_mono_s();
    for (k = 0; k < 100 && rc > 0; k++) {
        rc = fsw_iterate(&f, stderr);
        if (k == 5) {
            /* a 0.35 s hiccup (3.5 steps) */
            struct timespec ts = {0, 350000000};
            nanosleep(&ts, NULL);
        }
    }
    wall = nadir_clock_mono_s() - w0;
    CHECK_EQ_INT(rc, 0);
    CHECK_EQ_INT(f.k, 20);
    CHECK(wall > 1.95 && wall < 2.05);
    CHECK(f.overruns >= 3 && f.overruns <= 4);
    fsw_finish(&f, null != NULL ? null : stderr);
    lcm_destroy(l);
    if (null != NULL) {
        fclose(null);
    }
}

int main(void)
{
    test_cfg();
    test_cfg_hostile();
    test_env();
    test_env_vs_core();
    test_law();
    test_loop();
    test_realtime();
    return HARNESS_DONE();
}
