/*
 * digest.c - key results of the core, printed bit for bit, the same
 * program on the host and on each board (tools/target-digest.sh compares
 * them): the state after 300 steps of 0.1 s of each configuration of
 * `make bench` (bench/bench.c: attitude only ... the full coupled step),
 * from nadir_prop_start on, and the libm functions the core calls over a
 * sweep of arguments, so that a difference in the states can be put down
 * to the operations that differ.
 *
 * Output, one value a line: "V GROUP INDEX HEX" with HEX the 64 bits of the
 * double; last line "END".  Exit status 0 unless a call failed.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "scene.h"

#define DIGEST_STEPS 300
#define DIGEST_DT_S 0.1
#define SWEEP_N 200

static void put(const char *group, int k, double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    printf("V %s %d %08lx%08lx\n", group, k, (unsigned long)(u >> 32),
           (unsigned long)(u & 0xFFFFFFFFu));
}

static int run(const char *name, const scene_opt_t *o, int env_fixed)
{
    static nadir_prop_t p;
    static nadir_state_t s;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_time_t t0;
    nadir_env_t env;
    nadir_cmd_t cmd;
    double r[3], v[3], q[4], w[3], ws[NADIR_MAX_WHEELS];
    int k, i = 0, a;
    size_t n;
    memset(ws, 0, sizeof ws);
    scene_sc(o, &sc);
    scene_cfg(o, &cfg);
    scene_initial(r, v, q, w);
    nadir_env_default(&env);
    env.density_kg_m3 = 5e-13;
    env.v_rel_icrf_m_s[1] = 7000.0;
    env.solar_flux_W_m2 = NADIR_SOLAR_FLUX_1AU_W_M2;
    if (nadir_prop_init(&p, &sc, &cfg) != NADIR_OK
        || nadir_time_from_mjd_utc(SCENE_MJD_UTC, &t0, NULL) != NADIR_OK
        || nadir_state_init(&s, &p, t0, r, v, q, w, ws) != NADIR_OK
        || nadir_prop_start(&p, &s, DIGEST_DT_S) != NADIR_OK) {
        printf("digest: %s: set-up failed\n", name);
        return -1;
    }
    for (k = 0; k < DIGEST_STEPS; k++) {
        (void)scene_control(&p, &s, &cmd);
        if (nadir_prop_step(&p, &s, env_fixed ? &env : NULL, &cmd, DIGEST_DT_S) < 0) {
            printf("digest: %s: step %d failed\n", name, k);
            return -1;
        }
    }
    for (a = 0; a < 3; a++) {
        put(name, i++, s.pos[NADIR_FRAME_ICRF].r_m[a]);
    }
    for (a = 0; a < 3; a++) {
        put(name, i++, s.pos[NADIR_FRAME_ICRF].v_m_s[a]);
    }
    for (a = 0; a < 4; a++) {
        put(name, i++, s.att[NADIR_FRAME_ICRF].q_frame_body[a]);
    }
    for (a = 0; a < 3; a++) {
        put(name, i++, s.att[NADIR_FRAME_ICRF].w_rad_s[a]);
    }
    for (n = 0; n < sc.n_wheels; n++) {
        put(name, i++, s.wheel_speed_rad_s[n]);
    }
    return 0;
}

static void sweep(void)
{
    int k;
    for (k = 0; k < SWEEP_N; k++) {
        double x = -7.0 + 14.0 * (double)k / (double)SWEEP_N + 1e-3 * (double)(k % 7);
        double y = 0.37 + 1e-3 * (double)k;
        put("sin", k, sin(x));
        put("cos", k, cos(x));
        put("atan2", k, atan2(x, y));
        put("exp", k, exp(x));
        put("log", k, log(y * (double)(k + 1)));
        put("sqrt", k, sqrt(y * (double)(k + 1)));
        put("pow", k, pow(y * 3.0, x));
        put("fmod", k, fmod(x * 1e5, 6.283185307179586));
    }
}

/* the configurations of bench/bench.c's main_cfgs, in its order */
int main(void)
{
    scene_opt_t o;
    int rc = 0;
    memset(&o, 0, sizeof o);
    rc |= run("attitude", &o, 1);
    o.n_wheels = 4;
    rc |= run("attitude+wheels", &o, 1);
    o.n_surfaces = 6;
    o.torques = NADIR_TORQUE_ALL;
    rc |= run("attitude+wheels+torques", &o, 1);
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_POINT;
    rc |= run("orbit-point", &o, 1);
    o.gravity = NADIR_GRAVITY_J2;
    rc |= run("orbit-j2", &o, 1);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    rc |= run("orbit-8x8", &o, 1);
    o.degree = 21;
    rc |= run("orbit-21x21", &o, 1);
    o.degree = 36;
    rc |= run("orbit-36x36", &o, 1);
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    o.third_bodies = 1;
    o.drag = 1;
    o.srp = 1;
    o.torques = NADIR_TORQUE_ALL;
    o.n_wheels = 4;
    o.n_surfaces = 6;
    rc |= run("full", &o, 0);
    sweep();
    printf("END\n");
    return rc == 0 ? 0 : 1;
}
