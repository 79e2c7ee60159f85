/*
 * test_hostile_api.c - the library API under attack, by class.
 *
 * The promise (nadir/envelope.h, nadir/status.h): a refused call returns a
 * negative status and changes nothing; a call that succeeds leaves a
 * finite state inside the envelope.  Each class sweeps every field of
 * every input with hostile values, not one input:
 *   1. NULL for every pointer argument of the public functions that can
 *      fail (outputs poisoned beforehand must stay untouched);
 *   2. NaN, +-Inf, +-1e30, +-1e300, +-DBL_MAX, denormals, -0.0 in every
 *      double argument of those functions;
 *   3. the same in every double field of nadir_sc_t, nadir_prop_cfg_t
 *      (nadir_prop_init), of the state's inputs (nadir_state_init), of the
 *      state, the environment and the commands (nadir_prop_step), with
 *      memcmp of the state and the propagator on every refusal;
 *   4. extreme epochs (INT64_MIN/MAX ns, the ends of the supported range
 *      and one ns beyond, huge MJDs) through every time function;
 *   5. step lengths (0, negative, denormal, below 1 ns, above a day, huge);
 *   6. states inside the envelope whose step would leave it (rate, wheel
 *      speed, distance, speed): NADIR_ERESULT or another refusal, the
 *      physical state unchanged.
 * Each class prints its count of cases, refusals and successes.
 */
#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fixtures.h"
#include "harness.h"
#include "nadir/nadir.h"

#define NV (sizeof hostile / sizeof hostile[0])
static double hostile[15];

static void hostile_init(void)
{
    const double h[15] = {NAN, INFINITY, -INFINITY, 1e30, -1e30, 1e300, -1e300,
                          DBL_MAX, -DBL_MAX, 5e-324, -5e-324, 1e-320, DBL_MIN,
                          -0.0, 0.0};
    memcpy(hostile, h, sizeof h);
}

static int all_finite(const double *v, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

/* ---- the spacecraft, configuration and state used throughout ---------- */

static void make_sc(nadir_sc_t *sc)
{
    static const double ax[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                    {0.57735026918962573, 0.57735026918962573,
                                     0.57735026918962573}};
    size_t n;
    memset(sc, 0, sizeof *sc);
    sc->mass_kg = 50.0;
    sc->inertia_kg_m2[0][0] = 4.0;
    sc->inertia_kg_m2[1][1] = 5.0;
    sc->inertia_kg_m2[2][2] = 3.0;
    sc->inertia_kg_m2[0][1] = sc->inertia_kg_m2[1][0] = 0.1;
    sc->n_wheels = 4;
    for (n = 0; n < 4; n++) {
        nadir_wheel_t *w = &sc->wheels[n];
        memcpy(w->axis_body, ax[n], sizeof w->axis_body);
        w->inertia_kg_m2 = 1e-3;
        w->max_torque_N_m = 0.01;
        w->max_speed_rad_s = 600.0;
        w->coulomb_N_m = 1e-5;
        w->viscous_N_m_s = 1e-7;
    }
    sc->n_surfaces = 2;
    sc->surfaces[0].area_m2 = 0.5;
    sc->surfaces[0].normal_body[0] = 1.0;
    sc->surfaces[0].cp_body_m[0] = 0.3;
    sc->surfaces[0].cp_body_m[1] = 0.05;
    sc->surfaces[0].cd = 2.2;
    sc->surfaces[0].rho_spec = 0.2;
    sc->surfaces[0].rho_diff = 0.3;
    sc->surfaces[1] = sc->surfaces[0];
    sc->surfaces[1].normal_body[0] = 0.0;
    sc->surfaces[1].normal_body[1] = 1.0;
    sc->surfaces[1].cp_body_m[2] = -0.1;
}

static void make_cfg(nadir_prop_cfg_t *cfg)
{
    nadir_prop_cfg_default(cfg);
    cfg->gravity = NADIR_GRAVITY_J2;
    cfg->torques = NADIR_TORQUE_ALL;
}

static nadir_time_t epoch(void)
{
    return fx_utc(60676, 43200.0);   /* 2025-01-01 */
}

static const double R0[3] = {6878137.0, 0.0, 0.0};
static const double V0[3] = {0.0, 5000.0, 5800.0};
static const double Q0[4] = {0.0, 0.0, 0.38268343236508978, 0.92387953251128674};
static const double W0[3] = {0.001, -0.002, 0.0011};
static const double WS0[4] = {100.0, -50.0, 20.0, 0.0};

static void make_env(nadir_env_t *env)
{
    nadir_env_default(env);
    env->density_kg_m3 = 1e-12;
    env->v_rel_icrf_m_s[1] = 7600.0;
    env->solar_flux_W_m2 = 1361.0;
    env->sun_fraction = 1.0;
}

static void make_cmd(nadir_cmd_t *cmd)
{
    size_t n;
    memset(cmd, 0, sizeof *cmd);
    for (n = 0; n < 4; n++) {
        cmd->wheel_torque_N_m[n] = 0.001 * (double)(n + 1);
    }
    cmd->torque_body_N_m[0] = 1e-4;
    cmd->torque_body_N_m[2] = -2e-4;
}

/* The state's parts that a step writes, inside the envelope. */
static int state_in_envelope(const nadir_prop_t *p, const nadir_state_t *s)
{
    const nadir_pos_t *ps = &s->pos[NADIR_FRAME_ICRF];
    const nadir_att_t *as = &s->att[NADIR_FRAME_ICRF];
    size_t n;
    if (!all_finite(ps->r_m, 9) || !all_finite(as->q_frame_body, 10)
        || !all_finite(s->wheel_speed_rad_s, NADIR_MAX_WHEELS)
        || !all_finite(s->wheel_h_N_m_s, NADIR_MAX_WHEELS)
        || !all_finite(s->wheel_torque_N_m, NADIR_MAX_WHEELS)) {
        return 0;
    }
    if (nadir_vec3_norm(ps->r_m) > NADIR_MAX_RADIUS_M
        || nadir_vec3_norm(ps->v_m_s) > NADIR_MAX_SPEED_M_S
        || nadir_vec3_norm(as->w_rad_s) > NADIR_MAX_RATE_RAD_S
        || fabs(nadir_quat_norm(as->q_frame_body) - 1.0) > 1e-9
        || s->t.tt_ns < NADIR_TIME_TT_NS_MIN || s->t.tt_ns > NADIR_TIME_TT_NS_MAX) {
        return 0;
    }
    for (n = 0; n < p->sc.n_wheels; n++) {
        if (fabs(s->wheel_speed_rad_s[n]) > NADIR_MAX_WHEEL_SPEED_RAD_S) {
            return 0;
        }
    }
    return 1;
}

/* Counters of one class. */
typedef struct {
    const char *name;
    long cases, refused, ok, bad;
} tally_t;

static void tally_print(const tally_t *t)
{
    printf("%-44s %6ld cases: %6ld refused, %6ld succeeded, %ld broke the promise\n",
           t->name, t->cases, t->refused, t->ok, t->bad);
    CHECK(t->cases > 0);
    CHECK_EQ_INT(t->bad, 0);
}

/* ---- class 1 and 2: the functions with plain arguments -----------------
 *
 * Each function is wrapped as fn(in, mask, out): in holds its double
 * arguments (scalars and array elements flattened, `nin` of them), bit k
 * of mask makes its k-th pointer argument NULL, out receives every output
 * (poisoned beforehand).  The sweep checks, for each call: a negative
 * status leaves out untouched; a success gives finite outputs. */

#define OUT_MAX 64
typedef nadir_status_t (*wrap_fn)(const double *in, unsigned mask, double *out);

typedef struct {
    const char *name;
    wrap_fn fn;
    size_t nin, nptr, nout;
    double base[24];
} wrap_t;

#define P(k, x) (((mask >> (k)) & 1u) ? NULL : (x))

static nadir_sc_t g_sc;       /* a checked spacecraft (read only) */
static nadir_prop_t g_p;      /* a prepared propagator (read only) */

static nadir_status_t w_gg(const double *in, unsigned mask, double *out)
{
    double in3[3][3] = {{in[4], in[5], in[6]}, {in[7], in[8], in[9]}, {in[10], in[11], in[12]}};
    return nadir_body_torque_gravity_gradient(in[0], P(0, in + 1), mask & 2u ? NULL : in3,
                                         P(2, out));
}
static nadir_status_t w_aero(const double *in, unsigned mask, double *out)
{
    return nadir_body_torque_aero(P(0, &g_sc), in[0], P(1, in + 1), out, P(2, out + 3));
}
static nadir_status_t w_srp(const double *in, unsigned mask, double *out)
{
    return nadir_body_torque_srp(P(0, &g_sc), in[0], P(1, in + 1), out, P(2, out + 3));
}
static nadir_status_t w_mom(const double *in, unsigned mask, double *out)
{
    return nadir_body_momentum(P(0, &g_sc), P(1, in), P(2, in + 3), P(3, out));
}
static nadir_status_t w_energy(const double *in, unsigned mask, double *out)
{
    return nadir_body_energy(P(0, &g_sc), P(1, in), P(2, in + 3), P(3, out));
}
static nadir_status_t w_pm(const double *in, unsigned mask, double *out)
{
    return nadir_gravity_accel_point_mass(in[0], P(0, in + 1), P(1, out), out + 3);
}
static nadir_status_t w_zonal(const double *in, unsigned mask, double *out)
{
    return nadir_gravity_accel_zonal(in[0], in[1], P(0, in + 2), 6, P(1, in + 7), P(2, out),
                                     out + 3);
}
static nadir_status_t w_field(const double *in, unsigned mask, double *out)
{
    return nadir_gravity_accel_field(P(0, &g_p.cfg.field), 12, 12, P(1, in), P(2, out),
                                     out + 3);
}
static nadir_status_t w_xys(const double *in, unsigned mask, double *out)
{
    return nadir_earth_xys(in[0], in[1], in[2], in[3], P(0, out), P(1, out + 1), P(2, out + 2));
}
static nadir_status_t w_i2t(const double *in, unsigned mask, double *out)
{
    double m[3][3];
    nadir_status_t st = nadir_earth_icrf_to_itrs(in[0], in[1], in[2], in[3], in[4], in[5],
                                                 in[6], in[7], mask & 1u ? NULL : m);
    if (st >= 0) {
        memcpy(out, m, sizeof m);
    }
    return st;
}
static nadir_status_t w_omega(const double *in, unsigned mask, double *out)
{
    return nadir_earth_omega_itrs(in[0], in[1], P(0, out));
}
static nadir_status_t w_pv(const double *in, unsigned mask, double *out)
{
    double m[3][3] = {{0.6, 0.8, 0}, {-0.8, 0.6, 0}, {0, 0, 1}};
    return nadir_earth_pv_icrf_to_itrs(mask & 1u ? NULL : m, P(1, in), P(2, in + 3),
                                       P(3, in + 6), P(4, out), P(5, out + 3));
}
static nadir_status_t w_sun(const double *in, unsigned mask, double *out)
{
    return nadir_ephem_sun(in[0], in[1], P(0, out), P(1, out + 3));
}
static nadir_status_t w_moon(const double *in, unsigned mask, double *out)
{
    return nadir_ephem_moon(in[0], in[1], P(0, out), P(1, out + 3));
}
static nadir_status_t w_moon_or(const double *in, unsigned mask, double *out)
{
    double m[3][3];
    nadir_status_t st = nadir_ephem_moon_orientation(in[0], in[1], mask & 1u ? NULL : m,
                                                     P(1, out + 9));
    if (st >= 0) {
        memcpy(out, m, sizeof m);
    }
    return st;
}
static nadir_status_t w_shadow(const double *in, unsigned mask, double *out)
{
    return nadir_ephem_shadow(P(0, in), P(1, in + 3), in + 6, P(2, out));
}
static nadir_status_t w_flux(const double *in, unsigned mask, double *out)
{
    return nadir_ephem_solar_flux(P(0, in), P(1, in + 3), P(2, out));
}
static nadir_status_t w_g2i(const double *in, unsigned mask, double *out)
{
    return nadir_geo_geodetic_to_itrs(in[0], in[1], in[2], P(0, out));
}
static nadir_status_t w_i2g(const double *in, unsigned mask, double *out)
{
    return nadir_geo_itrs_to_geodetic(P(0, in), P(1, out), P(2, out + 1), P(3, out + 2));
}
static nadir_status_t w_lvlh(const double *in, unsigned mask, double *out)
{
    double m[3][3];
    nadir_status_t st = nadir_geo_icrf_to_lvlh(P(0, in), P(1, in + 3), mask & 4u ? NULL : m);
    if (st >= 0) {
        memcpy(out, m, sizeof m);
    }
    return st;
}
static nadir_status_t w_lvlh_rate(const double *in, unsigned mask, double *out)
{
    return nadir_geo_lvlh_rate(P(0, in), P(1, in + 3), P(2, in + 6), P(3, out), P(4, out + 3));
}
static nadir_status_t w_site(const double *in, unsigned mask, double *out)
{
    double m[3][3];
    nadir_status_t st = nadir_geo_topo_site(in[0], in[1], in[2], P(0, out + 9),
                                            mask & 2u ? NULL : m);
    if (st >= 0) {
        memcpy(out, m, sizeof m);
    }
    return st;
}
static nadir_status_t w_hp(const double *in, unsigned mask, double *out)
{
    return nadir_atmos_hp_density(in[0], in[1], in[2], in[3], P(0, out));
}
static nadir_status_t w_hp_itrs(const double *in, unsigned mask, double *out)
{
    nadir_atmos_indices_t ind = {in[7], in[8], in[9]};
    return nadir_atmos_hp_density_itrs(P(0, in), P(1, in + 3), in[6], P(2, &ind), P(3, out));
}
static nadir_status_t w_mjd(const double *in, unsigned mask, double *out)
{
    nadir_time_t t;
    nadir_status_t st = nadir_time_from_mjd_utc(in[0], mask & 1u ? NULL : &t, NULL);
    if (st >= 0) {
        out[0] = nadir_time_tt_s(t);
    }
    return st;
}
static nadir_status_t w_utc(const double *in, unsigned mask, double *out)
{
    nadir_time_t t;
    nadir_status_t st = nadir_time_from_utc(60000, in[0], mask & 1u ? NULL : &t, NULL);
    if (st >= 0) {
        out[0] = nadir_time_tt_s(t);
    }
    return st;
}
static nadir_status_t w_add(const double *in, unsigned mask, double *out)
{
    nadir_time_t t;
    nadir_status_t st = nadir_time_add(epoch(), in[0], mask & 1u ? NULL : &t, out + 1);
    if (st >= 0) {
        out[0] = nadir_time_diff_s(t, epoch());
    }
    return st;
}
static nadir_status_t w_ut1(const double *in, unsigned mask, double *out)
{
    return nadir_time_ut1_jd(epoch(), in[0], P(0, out), P(1, out + 1), NULL);
}
static nadir_status_t w_oacc(const double *in, unsigned mask, double *out)
{
    uint32_t fl = 0;
    return nadir_orbit_accel(P(0, &g_p), epoch(), P(1, in), P(2, in + 3), P(3, out), &fl);
}

static const wrap_t wraps[] = {
    {"nadir_body_torque_gravity_gradient", w_gg, 13, 3, 3,
     {3.986004418e14, 7e6, 1e5, -2e5, 4, 0.1, 0, 0.1, 5, 0, 0, 0, 3}},
    {"nadir_body_torque_aero", w_aero, 4, 3, 6, {1e-11, 100.0, 7500.0, 10.0}},
    {"nadir_body_torque_srp", w_srp, 4, 3, 6, {4.5e-6, 0.6, 0.8, 0.0}},
    {"nadir_body_momentum", w_mom, 7, 4, 3, {0.01, 0.02, -0.03, 100, -50, 20, 0}},
    {"nadir_body_energy", w_energy, 7, 4, 1, {0.01, 0.02, -0.03, 100, -50, 20, 0}},
    {"nadir_gravity_accel_point_mass", w_pm, 4, 2, 4, {3.986004418e14, 7e6, 1e5, -2e5}},
    {"nadir_gravity_accel_zonal", w_zonal, 10, 3, 4,
     {3.986004418e14, 6378137.0, 1.08263e-3, -2.53e-6, -1.62e-6, -2.3e-7, 5.4e-7,
      7e6, 1e5, -2e5}},
    {"nadir_gravity_accel_field", w_field, 3, 3, 4, {7e6, 1e5, -2e5}},
    {"nadir_earth_xys", w_xys, 4, 3, 3, {2451545.0, 9000.0, 1e-10, -1e-10}},
    {"nadir_earth_icrf_to_itrs", w_i2t, 8, 1, 9,
     {2451545.0, 9000.0, 2451545.0, 8999.9996, 1e-6, 2e-6, 1e-10, -1e-10}},
    {"nadir_earth_omega_itrs", w_omega, 2, 1, 3, {1e-6, 2e-6}},
    {"nadir_earth_pv_icrf_to_itrs", w_pv, 9, 6, 6,
     {0, 0, 7.292115e-5, 7e6, 1e5, -2e5, 10, 7500, 100}},
    {"nadir_ephem_sun", w_sun, 2, 1, 6, {2451545.0, 9000.0}},
    {"nadir_ephem_moon", w_moon, 2, 1, 6, {2451545.0, 9000.0}},
    {"nadir_ephem_moon_orientation", w_moon_or, 2, 1, 12, {2451545.0, 9000.0}},
    {"nadir_ephem_shadow", w_shadow, 9, 3, 1,
     {7e6, 1e5, -2e5, -1.4e11, 3e10, 1e10, 3e8, 1e8, 0}},
    {"nadir_ephem_solar_flux", w_flux, 6, 3, 1, {7e6, 1e5, -2e5, -1.4e11, 3e10, 1e10}},
    {"nadir_geo_geodetic_to_itrs", w_g2i, 3, 1, 3, {0.7, -1.2, 400e3}},
    {"nadir_geo_itrs_to_geodetic", w_i2g, 3, 4, 3, {7e6, 1e5, -2e5}},
    {"nadir_geo_icrf_to_lvlh", w_lvlh, 6, 3, 9, {7e6, 1e5, -2e5, 10, 7500, 100}},
    {"nadir_geo_lvlh_rate", w_lvlh_rate, 9, 5, 6,
     {7e6, 1e5, -2e5, 10, 7500, 100, -8.1, -0.1, 0.2}},
    {"nadir_geo_topo_site", w_site, 3, 2, 12, {0.7, -1.2, 400.0}},
    {"nadir_atmos_hp_density", w_hp, 4, 1, 1, {400e3, 0.5, 4.0, 150.0}},
    {"nadir_atmos_hp_density_itrs", w_hp_itrs, 10, 4, 1,
     {6778137.0, 1e5, -2e5, 0.6, 0.8, 0.0, 4.0, 150, 150, 15}},
    {"nadir_time_from_mjd_utc", w_mjd, 1, 1, 1, {60000.25}},
    {"nadir_time_from_utc", w_utc, 1, 1, 1, {3600.5}},
    {"nadir_time_add", w_add, 1, 1, 2, {10.25}},
    {"nadir_time_ut1_jd", w_ut1, 1, 2, 2, {-0.2}},
    {"nadir_orbit_accel", w_oacc, 6, 4, 3, {7e6, 1e5, -2e5, 10, 7500, 100}},
};

static void check_call_out(const wrap_t *w, const double *in, unsigned mask, tally_t *t)
{
    double out[OUT_MAX], poison[OUT_MAX];
    nadir_status_t st;
    size_t i;
    long bad0 = t->bad;
    for (i = 0; i < OUT_MAX; i++) {
        poison[i] = -777.25;
    }
    memcpy(out, poison, sizeof out);
    st = w->fn(in, mask, out);
    t->cases++;
    if (st < 0) {
        t->refused++;
        if (memcmp(out, poison, sizeof out) != 0) {
            t->bad++;
            printf("FAIL %s: refused (%s) but wrote its outputs (mask %u)\n", w->name,
                   nadir_status_str(st), mask);
        }
    } else {
        t->ok++;
        if (mask != 0 || !all_finite(out, w->nout)) {
            t->bad++;
            printf("FAIL %s: %s with %s\n", w->name, nadir_status_str(st),
                   mask != 0 ? "a NULL pointer" : "a non-finite output");
            for (i = 0; i < w->nin; i++) {
                printf("     in[%zu] = %.17g\n", i, in[i]);
            }
        }
    }
    CHECK(t->bad == bad0);     /* one check per case */
}

static void test_functions(void)
{
    tally_t tn = {"1. NULL in every pointer argument", 0, 0, 0, 0};
    tally_t tv = {"2. hostile values in every double argument", 0, 0, 0, 0};
    size_t k, i, j;
    for (k = 0; k < sizeof wraps / sizeof wraps[0]; k++) {
        const wrap_t *w = &wraps[k];
        double in[24];
        unsigned b;
        memcpy(in, w->base, sizeof in);
        /* the base call must succeed (else the sweep tests nothing) */
        {
            tally_t tb = {"base", 0, 0, 0, 0};
            check_call_out(w, in, 0u, &tb);
            if (tb.ok != 1) {
                printf("FAIL %s: the base call is refused\n", w->name);
            }
            CHECK_EQ_INT(tb.ok, 1);
        }
        for (b = 0; b < w->nptr; b++) {
            check_call_out(w, in, 1u << b, &tn);
        }
        for (i = 0; i < w->nin; i++) {
            for (j = 0; j < NV; j++) {
                memcpy(in, w->base, sizeof in);
                in[i] = hostile[j];
                check_call_out(w, in, 0u, &tv);
                in[i] = -w->base[i] * 1e6;          /* an absurd scale of the real value */
                check_call_out(w, in, 0u, &tv);
            }
        }
    }
    tally_print(&tn);
    tally_print(&tv);
    /* NULL for the propagator's own functions */
    {
        nadir_prop_t p;
        nadir_state_t s, s0;
        nadir_sc_t sc;
        nadir_prop_cfg_t cfg;
        nadir_env_t env;
        nadir_cmd_t cmd;
        double wb[3];
        int32_t d;
        double x, y2;
        make_sc(&sc);
        make_cfg(&cfg);
        make_env(&env);
        make_cmd(&cmd);
        CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, WS0), NADIR_OK);
        s0 = s;
        CHECK_EQ_INT(nadir_prop_init(NULL, &sc, &cfg), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_init(&p, NULL, &cfg), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_init(&p, &sc, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_body_check(NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(NULL, &p, epoch(), R0, V0, Q0, W0, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, NULL, epoch(), R0, V0, Q0, W0, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), NULL, V0, Q0, W0, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, NULL, Q0, W0, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, NULL, W0, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, NULL, WS0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(NULL, &s, &env, &cmd, 1.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, NULL, &env, &cmd, 1.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_start(NULL, &s, 1.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_start(&p, NULL, 1.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_w_body(NULL, wb), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_state_w_body(&s, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_frames_sync(NULL, &s, NADIR_FRAME_ICRF), NADIR_EINVAL);
        CHECK(memcmp(&s, &s0, sizeof s) == 0);
        CHECK_EQ_INT(nadir_time_to_utc(epoch(), NULL, &x, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_to_utc(epoch(), &d, NULL, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_to_mjd_utc(epoch(), NULL, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_tai_minus_utc(60000, NULL, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_utc_day_length(60000, NULL, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_from_utc(60000, 1.0, NULL, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_time_ut1_jd(epoch(), 0.0, NULL, &y2, NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_gravity_check_model(NULL), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_gravity_load_egm2008(NULL, 4), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_atmos_hp_flux(NULL, &x), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_atmos_hp_apex_itrs(NULL, wb), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_earth_omega_itrs(0.0, 0.0, NULL), NADIR_EINVAL);
    }
}

/* ---- class 3: every double field of the input structs ------------------ */

/* Offsets of the double fields of nadir_prop_cfg_t that the propagator
 * reads (the gravity field's coefficients are swept by test_gravity). */
static const size_t cfg_fields[] = {
    offsetof(nadir_prop_cfg_t, gm_m3_s2), offsetof(nadir_prop_cfg_t, re_m),
    offsetof(nadir_prop_cfg_t, zonal_j[0]), offsetof(nadir_prop_cfg_t, zonal_j[1]),
    offsetof(nadir_prop_cfg_t, zonal_j[2]), offsetof(nadir_prop_cfg_t, zonal_j[3]),
    offsetof(nadir_prop_cfg_t, zonal_j[4]), offsetof(nadir_prop_cfg_t, field.gm_m3_s2),
    offsetof(nadir_prop_cfg_t, field.radius_m), offsetof(nadir_prop_cfg_t, area_m2),
    offsetof(nadir_prop_cfg_t, cd), offsetof(nadir_prop_cfg_t, cr),
    offsetof(nadir_prop_cfg_t, atmos.f107_sfu), offsetof(nadir_prop_cfg_t, atmos.f107a_sfu),
    offsetof(nadir_prop_cfg_t, atmos.ap), offsetof(nadir_prop_cfg_t, hp_exponent),
    offsetof(nadir_prop_cfg_t, eop.dut1_s), offsetof(nadir_prop_cfg_t, eop.xp_rad),
    offsetof(nadir_prop_cfg_t, eop.yp_rad), offsetof(nadir_prop_cfg_t, eop.dx_rad),
    offsetof(nadir_prop_cfg_t, eop.dy_rad),
};

/* Offsets of the double fields of nadir_sc_t in use (4 wheels, 2
 * surfaces): every double of those structs, which hold only doubles. */
static size_t sc_fields(size_t *off)
{
    size_t n = 0, i, k;
    off[n++] = offsetof(nadir_sc_t, mass_kg);
    for (i = 0; i < 9; i++) {
        off[n++] = offsetof(nadir_sc_t, inertia_kg_m2) + i * sizeof(double);
    }
    for (k = 0; k < 4; k++) {
        for (i = 0; i < sizeof(nadir_wheel_t) / sizeof(double); i++) {
            off[n++] = offsetof(nadir_sc_t, wheels) + k * sizeof(nadir_wheel_t)
                       + i * sizeof(double);
        }
    }
    for (k = 0; k < 2; k++) {
        for (i = 0; i < sizeof(nadir_surface_t) / sizeof(double); i++) {
            off[n++] = offsetof(nadir_sc_t, surfaces) + k * sizeof(nadir_surface_t)
                       + i * sizeof(double);
        }
    }
    return n;
}

static void set_double(void *base, size_t off, double v)
{
    memcpy((unsigned char *)base + off, &v, sizeof v);
}

static void test_init_structs(void)
{
    static nadir_prop_t p, p0;
    nadir_sc_t sc, sc1;
    nadir_prop_cfg_t cfg, cfg1;
    tally_t t = {"3a. nadir_prop_init: every sc and cfg field", 0, 0, 0, 0};
    size_t off[128], n, i, j;
    make_sc(&sc);
    make_cfg(&cfg);
    CHECK(sizeof(nadir_wheel_t) % sizeof(double) == 0);
    CHECK(sizeof(nadir_surface_t) % sizeof(double) == 0);
    n = sc_fields(off);
    for (i = 0; i < n + sizeof cfg_fields / sizeof cfg_fields[0]; i++) {
        for (j = 0; j < NV + 2; j++) {
            {
                double v;
                nadir_status_t st;
                sc1 = sc;
                cfg1 = cfg;
                if (i < n) {
                    double orig;
                    memcpy(&orig, (unsigned char *)&sc + off[i], sizeof orig);
                    v = (j < NV) ? hostile[j] : (j == NV ? orig * 1e12 + 1e12 : -orig - 1e12);
                    set_double(&sc1, off[i], v);
                } else {
                    double orig;
                    size_t o = cfg_fields[i - n];
                    memcpy(&orig, (unsigned char *)&cfg + o, sizeof orig);
                    v = (j < NV) ? hostile[j] : (j == NV ? orig * 1e12 + 1e12 : -orig - 1e12);
                    set_double(&cfg1, o, v);
                }
                long bad0 = t.bad;
                memset(&p, 0x5a, sizeof p);
                p0 = p;
                st = nadir_prop_init(&p, &sc1, &cfg1);
                t.cases++;
                if (st < 0) {
                    t.refused++;
                    if (memcmp(&p, &p0, sizeof p) != 0) {
                        t.bad++;
                        printf("FAIL prop_init refused field %zu = %g but wrote p\n", i, v);
                    }
                } else {
                    nadir_state_t s;
                    t.ok++;
                    /* a spacecraft accepted must propagate inside the envelope */
                    if (!all_finite(p.inertia_reduced_inv_per_kg_m2[0], 9)
                        || !all_finite(p.wheel_inv_inertia_per_kg_m2, 4)) {
                        t.bad++;
                        printf("FAIL prop_init accepted field %zu = %g: non-finite p\n", i, v);
                    } else if (nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, WS0)
                               == NADIR_OK) {
                        nadir_status_t st2 = nadir_prop_step(&p, &s, NULL, NULL, 1.0);
                        if (st2 >= 0 && !state_in_envelope(&p, &s)) {
                            t.bad++;
                            printf("FAIL step after field %zu = %g: %s outside the envelope\n",
                                   i, v, nadir_status_str(st2));
                        }
                    }
                }
                CHECK(t.bad == bad0);

            }
        }
    }
    /* the field model's own GM and radius, with gravity = field */
    cfg1 = cfg;
    cfg1.gravity = NADIR_GRAVITY_FIELD;
    cfg1.degree = 8;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg1), NADIR_OK);
    cfg1.field.gm_m3_s2 = 1e30;
    p0 = p;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg1), NADIR_ERANGE);
    cfg1.field.gm_m3_s2 = cfg.field.gm_m3_s2;
    cfg1.field.radius_m = 1e11;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg1), NADIR_ERANGE);
    CHECK(memcmp(&p, &p0, sizeof p) == 0);
    tally_print(&t);
}

/* nadir_state_init: every double input. */
static void test_state_init(void)
{
    static nadir_prop_t p;
    static nadir_state_t s, s0;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    tally_t t = {"3b. nadir_state_init: every input value", 0, 0, 0, 0};
    double in[17];
    size_t i, j;
    make_sc(&sc);
    make_cfg(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    for (i = 0; i < 17; i++) {
        for (j = 0; j < NV + 2; j++) {
            nadir_status_t st;
            long bad0 = t.bad;
            memcpy(in, R0, 3 * sizeof(double));
            memcpy(in + 3, V0, 3 * sizeof(double));
            memcpy(in + 6, Q0, 4 * sizeof(double));
            memcpy(in + 10, W0, 3 * sizeof(double));
            memcpy(in + 13, WS0, 4 * sizeof(double));
            in[i] = (j < NV) ? hostile[j] : (j == NV ? in[i] * 1e9 + 1e9 : -in[i] * 1e9 - 1e9);
            memset(&s, 0xa5, sizeof s);
            s0 = s;
            st = nadir_state_init(&s, &p, epoch(), in, in + 3, in + 6, in + 10, in + 13);
            t.cases++;
            if (st < 0) {
                t.refused++;
                if (memcmp(&s, &s0, sizeof s) != 0) {
                    t.bad++;
                    printf("FAIL state_init refused in[%zu] but wrote s\n", i);
                }
            } else {
                t.ok++;
                if (!state_in_envelope(&p, &s)) {
                    t.bad++;
                    printf("FAIL state_init accepted in[%zu] = %g outside the envelope\n", i,
                           in[i]);
                }
            }
            CHECK(t.bad == bad0);
        }
    }
    /* a wheel above its own speed limit (but inside the envelope) */
    memcpy(in + 13, WS0, 4 * sizeof(double));
    in[13] = sc.wheels[0].max_speed_rad_s * 1.001;
    memcpy(in, R0, 3 * sizeof(double));
    memcpy(in + 3, V0, 3 * sizeof(double));
    memcpy(in + 6, Q0, 4 * sizeof(double));
    memcpy(in + 10, W0, 3 * sizeof(double));
    s0 = s;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), in, in + 3, in + 6, in + 10, in + 13),
                 NADIR_ERANGE);
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    in[13] = sc.wheels[0].max_speed_rad_s;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), in, in + 3, in + 6, in + 10, in + 13),
                 NADIR_OK);
    tally_print(&t);
}

/* The propagator as it was, with its integrator's memory, bit for bit
 * (all but the scratch of the step, work.saved*). */
static int same_prop(const nadir_prop_t *p, const nadir_prop_t *p0)
{
    return memcmp(p, p0, offsetof(nadir_prop_t, work.saved)) == 0;
}

/* One step of a mutated state/env/cmd: the promise either way. */
static void step_case(nadir_prop_t *p, nadir_state_t *s, const nadir_env_t *env,
                      const nadir_cmd_t *cmd, double dt, tally_t *t, const char *what,
                      size_t idx)
{
    static nadir_state_t s0;
    static nadir_prop_t p0;
    nadir_status_t st;
    long bad0 = t->bad;
    s0 = *s;
    p0 = *p;
    st = nadir_prop_step(p, s, env, cmd, dt);
    t->cases++;
    if (memcmp(p, &p0, offsetof(nadir_prop_t, work)) != 0) {
        t->bad++;
        printf("FAIL %s[%zu]: the propagator's configuration changed\n", what, idx);
    }
    if (st < 0) {
        t->refused++;
        /* any refusal (input, model or result) changes nothing: neither the
         * state nor the integrator's memory in the propagator */
        if (memcmp(s, &s0, sizeof *s) != 0 || !same_prop(p, &p0)) {
            t->bad++;
            printf("FAIL %s[%zu]: refused (%s) but changed the state\n", what, idx,
                   nadir_status_str(st));
        }
    } else {
        t->ok++;
        if (!state_in_envelope(p, s)) {
            t->bad++;
            printf("FAIL %s[%zu]: %s with a state outside the envelope\n", what, idx,
                   nadir_status_str(st));
        }
    }
    CHECK(t->bad == bad0);     /* one check per case */
    *s = s0;
    *p = p0;     /* the next case continues from the same history */
}

static void test_step_fields(void)
{
    static nadir_prop_t p;
    static nadir_state_t s, base;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_env_t env, e1;
    nadir_cmd_t cmd, c1;
    tally_t ts = {"3c. nadir_prop_step: every state field", 0, 0, 0, 0};
    tally_t te = {"3d. nadir_prop_step: every env field", 0, 0, 0, 0};
    tally_t tc = {"3e. nadir_prop_step: every cmd field", 0, 0, 0, 0};
    tally_t tt = {"5. nadir_prop_step/start: step lengths", 0, 0, 0, 0};
    double *sf[17];
    size_t i, j;
    long input_refusals_unchanged = 0;
    make_sc(&sc);
    make_cfg(&cfg);
    make_env(&env);
    make_cmd(&cmd);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&base, &p, epoch(), R0, V0, Q0, W0, WS0), NADIR_OK);
    CHECK(nadir_prop_start(&p, &base, 1.0) >= 0);
    s = base;
    for (i = 0; i < 3; i++) {
        sf[i] = &s.pos[NADIR_FRAME_ICRF].r_m[i];
        sf[3 + i] = &s.pos[NADIR_FRAME_ICRF].v_m_s[i];
        sf[10 + i] = &s.att[NADIR_FRAME_ICRF].w_rad_s[i];
    }
    for (i = 0; i < 4; i++) {
        sf[6 + i] = &s.att[NADIR_FRAME_ICRF].q_frame_body[i];
        sf[13 + i] = &s.wheel_speed_rad_s[i];
    }
    for (i = 0; i < 17; i++) {
        for (j = 0; j < NV + 2; j++) {
            double o;
            s = base;
            o = *sf[i];
            *sf[i] = (j < NV) ? hostile[j] : (j == NV ? o * 1e9 + 1e9 : -o * 1e9 - 1e9);
            step_case(&p, &s, &env, &cmd, 1.0, &ts, "state", i);
            step_case(&p, &s, NULL, NULL, 1.0, &ts, "state/models", i);
        }
    }
    s = base;
    for (i = 0; i < sizeof env / sizeof(double); i++) {
        for (j = 0; j < NV + 2; j++) {
            double o;
            e1 = env;
            memcpy(&o, (double *)(void *)&e1 + i, sizeof o);
            o = (j < NV) ? hostile[j] : (j == NV ? o * 1e9 + 1e9 : -o * 1e9 - 1e9);
            memcpy((double *)(void *)&e1 + i, &o, sizeof o);
            step_case(&p, &s, &e1, &cmd, 1.0, &te, "env", i);
        }
    }
    for (i = 0; i < sizeof cmd / sizeof(double); i++) {
        for (j = 0; j < NV + 2; j++) {
            double o;
            c1 = cmd;
            memcpy(&o, (double *)(void *)&c1 + i, sizeof o);
            o = (j < NV) ? hostile[j] : (j == NV ? o * 1e9 + 1e9 : -o * 1e9 - 1e9);
            memcpy((double *)(void *)&c1 + i, &o, sizeof o);
            step_case(&p, &s, &env, &c1, 1.0, &tc, "cmd", i);
        }
    }
    /* step lengths */
    {
        const double dts[] = {0.0, -0.0, -1.0, 5e-324, 1e-320, DBL_MIN, 1e-10, 4e-10,
                              0.99e-9, NADIR_MAX_STEP_S * 1.0000001, 1e9, 1e300, DBL_MAX,
                              -DBL_MAX, NAN, INFINITY, -INFINITY, 1e-9, 0.1, 600.0};
        for (i = 0; i < sizeof dts / sizeof dts[0]; i++) {
            nadir_status_t st;
            step_case(&p, &s, &env, &cmd, dts[i], &tt, "dt", i);
            step_case(&p, &s, NULL, NULL, dts[i], &tt, "dt/models", i);
            {
                nadir_state_t s0 = s;
                st = nadir_prop_start(&p, &s, dts[i]);
                tt.cases++;
                if (st < 0) {
                    tt.refused++;
                    if (memcmp(&s, &s0, sizeof s) == 0) {
                        input_refusals_unchanged++;
                    } else {
                        tt.bad++;
                        printf("FAIL prop_start refused dt %g but changed s\n", dts[i]);
                    }
                } else {
                    tt.ok++;
                }
                s = s0;
            }
        }
        /* the refused lengths, one by one */
        s = base;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 0.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, -1.0), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 5e-324), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, 0.99e-9), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, NAN), NADIR_EINVAL);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, NADIR_MAX_STEP_S * 1.0000001),
                     NADIR_ERANGE);
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, &cmd, DBL_MAX), NADIR_ERANGE);
        CHECK(memcmp(&s, &base, sizeof s) == 0);
    }
    tally_print(&ts);
    tally_print(&te);
    tally_print(&tc);
    tally_print(&tt);
    CHECK(input_refusals_unchanged > 0);
}

/* nadir_frames_sync from ICRF: every field of the ICRF parts. */
static void test_frames_fields(void)
{
    static nadir_state_t s, s0, base;
    nadir_frames_cfg_t fc;
    tally_t t = {"3f. nadir_frames_sync: every ICRF field", 0, 0, 0, 0};
    size_t i, j, nf = (sizeof(nadir_pos_t) + sizeof(nadir_att_t)) / sizeof(double);
    memset(&fc, 0, sizeof fc);
    fc.have_site = true;
    fc.site_lat_rad = 0.6;
    fc.site_lon_rad = -1.9;
    fc.site_h_m = 100.0;
    CHECK_EQ_INT(nadir_state_init(&base, &g_p, epoch(), R0, V0, Q0, W0, WS0), NADIR_OK);
    for (i = 0; i < nf; i++) {
        for (j = 0; j < NV + 2; j++) {
            double *f, o;
            nadir_status_t st;
            long bad0 = t.bad;
            s = base;
            f = (i < sizeof(nadir_pos_t) / sizeof(double))
                ? (double *)(void *)&s.pos[NADIR_FRAME_ICRF] + i
                : (double *)(void *)&s.att[NADIR_FRAME_ICRF] + (i - sizeof(nadir_pos_t)
                                                                   / sizeof(double));
            o = *f;
            *f = (j < NV) ? hostile[j] : (j == NV ? o * 1e9 + 1e9 : -o * 1e9 - 1e9);
            s0 = s;
            st = nadir_frames_sync(&fc, &s, NADIR_FRAME_ICRF);
            t.cases++;
            if (st < 0) {
                t.refused++;
                if (memcmp(&s, &s0, sizeof s) != 0) {
                    t.bad++;
                    printf("FAIL frames_sync refused field %zu = %g but changed s\n", i, *f);
                }
            } else {
                t.ok++;
                if (!all_finite(s.pos[0].r_m, sizeof(nadir_pos_t) * NADIR_FRAME_COUNT
                                                  / sizeof(double))
                    || !all_finite(s.att[0].q_frame_body, sizeof(nadir_att_t) * NADIR_FRAME_COUNT
                                                              / sizeof(double))) {
                    t.bad++;
                    printf("FAIL frames_sync accepted field %zu (value %zu): non-finite frames\n",
                           i, j);
                }
            }
            CHECK(t.bad == bad0);
        }
    }
    tally_print(&t);
}

/* ---- class 4: epochs ---------------------------------------------------- */

static void test_epochs(void)
{
    static nadir_prop_t p, p0;
    static nadir_state_t s, s0;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    tally_t t = {"4. extreme epochs through every time function", 0, 0, 0, 0};
    const int64_t ts[] = {INT64_MIN, INT64_MIN + 1, -INT64_C(6000000000000000000),
                          NADIR_TIME_TT_NS_MIN - 1, NADIR_TIME_TT_NS_MIN, 0,
                          NADIR_TIME_TT_NS_MAX, NADIR_TIME_TT_NS_MAX + 1,
                          INT64_C(7000000000000000000), INT64_MAX - 1, INT64_MAX};
    const double dts[] = {0.0, 1.0, -1.0, 1e9, -1e9, 1e9 + 1.0, 9.2e9, -9.2e9, 1e-9, NAN};
    const double mjds[] = {-1e300, -1e9, 41316.999, 41317.0, 123000.99, 123001.0, 2.2e9,
                           4.3e9, 1e18, 1e300, DBL_MAX, NAN};
    size_t i, j;
    make_sc(&sc);
    sc.n_wheels = 0;
    make_cfg(&cfg);
    cfg.torques = NADIR_TORQUE_CONTROL;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    for (i = 0; i < sizeof ts / sizeof ts[0]; i++) {
        nadir_time_t e = {ts[i]}, o;
        int in_range = ts[i] >= NADIR_TIME_TT_NS_MIN && ts[i] <= NADIR_TIME_TT_NS_MAX;
        int32_t d = -1;
        double x = -1.0, y = -1.0, j1, j2;
        nadir_status_t st;
        memset(&s, 0x3c, sizeof s);
        s0 = s;
        p0 = p;
        st = nadir_state_init(&s, &p, e, R0, V0, Q0, W0, NULL);
        t.cases++;
        if (in_range) {
            CHECK_EQ_INT(st, NADIR_OK);
            t.ok++;
        } else {
            CHECK_EQ_INT(st, NADIR_ERANGE);
            CHECK(memcmp(&s, &s0, sizeof s) == 0);
            t.refused++;
        }
        /* a step from an epoch set directly, at any int64 */
        if (st == NADIR_OK) {
            s.t = e;
        } else {
            CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, NULL), NADIR_OK);
            s.t = e;
        }
        s0 = s;
        p0 = p;
        st = nadir_prop_step(&p, &s, NULL, NULL, 1.0);
        t.cases++;
        if (st < 0) {
            t.refused++;
            CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
        } else {
            t.ok++;
            CHECK(state_in_envelope(&p, &s));
        }
        {
            /* the orbit's forces and the frames at any int64 epoch */
            double acc[3] = {-7.0, -7.0, -7.0};
            uint32_t fl = 0;
            nadir_frames_cfg_t fc;
            static nadir_state_t sf, sf0;
            st = nadir_orbit_accel(&g_p, e, R0, V0, acc, &fl);
            t.cases++;
            CHECK(st < 0 ? (acc[0] == -7.0 && acc[1] == -7.0 && acc[2] == -7.0)
                         : all_finite(acc, 3));
            memset(&fc, 0, sizeof fc);
            CHECK_EQ_INT(nadir_state_init(&sf, &g_p, epoch(), R0, V0, Q0, W0, WS0), NADIR_OK);
            sf.t = e;
            sf0 = sf;
            st = nadir_frames_sync(&fc, &sf, NADIR_FRAME_ICRF);
            t.cases++;
            if (st < 0) {
                t.refused++;
                CHECK(memcmp(&sf, &sf0, sizeof sf) == 0);
            } else {
                t.ok++;
                CHECK(all_finite(sf.pos[0].r_m, sizeof(nadir_pos_t) * NADIR_FRAME_COUNT / sizeof(double)));
            }
        }
        st = nadir_time_to_utc(e, &d, &x, NULL);
        t.cases++;
        CHECK(in_range ? st == NADIR_OK : (st == NADIR_ERANGE && d == -1 && x == -1.0));
        if (st == NADIR_OK) {
            CHECK(isfinite(x) && x >= 0.0 && x < 86401.0);
        }
        st = nadir_time_to_mjd_utc(e, &y, NULL);
        t.cases++;
        CHECK(in_range ? st == NADIR_OK : (st == NADIR_ERANGE && y == -1.0));
        st = nadir_time_ut1_jd(e, 0.1, &j1, &j2, NULL);
        t.cases++;
        CHECK(in_range ? st == NADIR_OK : st == NADIR_ERANGE);
        nadir_time_tt_jd(e, &j1, &j2);
        t.cases++;
        CHECK(isfinite(j1) && isfinite(j2) && j2 >= 0.0 && j2 < 1.0);
        t.cases++;
        CHECK(isfinite(nadir_time_tt_s(e)));
        for (j = 0; j < sizeof ts / sizeof ts[0]; j++) {
            nadir_time_t f = {ts[j]};
            double dd = nadir_time_diff_s(e, f);
            t.cases++;
            /* exact to rounding of the double difference */
            CHECK(isfinite(dd) && fabs(dd - ((double)ts[i] - (double)ts[j]) * 1e-9)
                                  <= 1e-15 * fabs((double)ts[i] - (double)ts[j]) * 1e-9 + 1e-9);
        }
        for (j = 0; j < sizeof dts / sizeof dts[0]; j++) {
            double used = -5.0;
            o.tt_ns = 12345;
            st = nadir_time_add(e, dts[j], &o, &used);
            t.cases++;
            if (st < 0) {
                t.refused++;
                CHECK(o.tt_ns == 12345 && used == -5.0);
            } else {
                t.ok++;
                CHECK(o.tt_ns >= NADIR_TIME_TT_NS_MIN && o.tt_ns <= NADIR_TIME_TT_NS_MAX);
                CHECK(fabs((double)(o.tt_ns - e.tt_ns) * 1e-9 - used)
                      <= 1e-15 * fabs(used));
            }
        }
    }
    for (i = 0; i < sizeof mjds / sizeof mjds[0]; i++) {
        nadir_time_t o = {777};
        nadir_status_t st = nadir_time_from_mjd_utc(mjds[i], &o, NULL);
        t.cases++;
        if (st < 0) {
            t.refused++;
            CHECK(o.tt_ns == 777);
        } else {
            t.ok++;
            CHECK(o.tt_ns >= NADIR_TIME_TT_NS_MIN && o.tt_ns <= NADIR_TIME_TT_NS_MAX);
        }
    }
    {
        const int32_t days[] = {INT32_MIN, -1, 41316, 41317, 123000, 123001, INT32_MAX};
        for (i = 0; i < sizeof days / sizeof days[0]; i++) {
            nadir_time_t o = {777};
            double x = -3.0;
            int ok = days[i] >= NADIR_TIME_MJD_MIN && days[i] <= NADIR_TIME_MJD_MAX;
            t.cases += 3;
            CHECK_EQ_INT(nadir_time_from_utc(days[i], 86399.9, &o, NULL),
                         ok ? NADIR_OK : NADIR_ERANGE);
            CHECK(ok ? (o.tt_ns >= NADIR_TIME_TT_NS_MIN && o.tt_ns <= NADIR_TIME_TT_NS_MAX)
                     : o.tt_ns == 777);
            CHECK_EQ_INT(nadir_time_tai_minus_utc(days[i], &x, NULL),
                         ok ? NADIR_OK : NADIR_ERANGE);
            CHECK_EQ_INT(nadir_time_utc_day_length(days[i], &x, NULL),
                         ok ? NADIR_OK : NADIR_ERANGE);
        }
    }
    /* the ends of the range convert to their UTC days */
    {
        int32_t d;
        double sec;
        nadir_time_t lo = {NADIR_TIME_TT_NS_MIN}, hi = {NADIR_TIME_TT_NS_MAX};
        CHECK_EQ_INT(nadir_time_to_utc(lo, &d, &sec, NULL), NADIR_OK);
        CHECK_EQ_INT(d, NADIR_TIME_MJD_MIN);
        CHECK_NEAR(sec, 0.0, 0.0);
        CHECK_EQ_INT(nadir_time_to_utc(hi, &d, &sec, NULL), NADIR_OK);
        CHECK_EQ_INT(d, NADIR_TIME_MJD_MAX);
        CHECK_NEAR(sec, 86400.0 - 1e-9, 1e-9);
    }
    tally_print(&t);
}

/* ---- class 6: states whose step would leave the envelope --------------- */

/* Steps refused with ERESULT in the middle of a run, with the integrator's
 * history warm and its work ahead in every phase (the next node's field
 * half done, its forces, the next cache grid point): each refusal leaves
 * the state and the propagator as they were, bit for bit, and the run
 * that went through the refusals ends on the same state, bit for bit, as
 * the run without them.  Gravity field 8x8, 10 Hz (nodes every ~18
 * calls) and 2 Hz (a node call while the field is half done). */
static void test_refusal_mid_run(tally_t *t)
{
    static nadir_prop_t p, p0, pr;
    static nadir_state_t s, s0, sr;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_cmd_t bad, none;
    double w[3] = {0.01, 0.0, 0.0};
    const double dts[2] = {0.1, 0.5};
    long k, refused = 0, nodes = 0, node_refused = 0, phases[4] = {0, 0, 0, 0};
    int d;
    make_sc(&sc);
    sc.n_wheels = 0;
    sc.n_surfaces = 0;
    sc.inertia_kg_m2[0][0] = sc.inertia_kg_m2[1][1] = sc.inertia_kg_m2[2][2] = 1e-6;
    sc.inertia_kg_m2[0][1] = sc.inertia_kg_m2[1][0] = 0.0;
    make_cfg(&cfg);
    cfg.gravity = NADIR_GRAVITY_FIELD;
    cfg.degree = 8;
    cfg.third_body = NADIR_THIRD_SUN | NADIR_THIRD_MOON;
    cfg.torques = NADIR_TORQUE_CONTROL | NADIR_TORQUE_GG;
    memset(&none, 0, sizeof none);
    memset(&bad, 0, sizeof bad);
    bad.torque_body_N_m[1] = NADIR_MAX_TORQUE_N_M;   /* the rate leaves the envelope */
    for (d = 0; d < 2; d++) {
        CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, w, NULL), NADIR_OK);
        pr = p;
        sr = s;
        for (k = 0; k < 400; k++) {
            nadir_status_t st;
            if (k % 3 == 1) {
                s0 = s;
                p0 = p;
                phases[p.work.memory.next_phase & 3u]++;
                st = nadir_prop_step(&p, &s, NULL, &bad, dts[d]);
                t->cases++;
                if (st == NADIR_ERESULT) {
                    t->refused++;
                    refused++;
                }
                CHECK_EQ_INT(st, NADIR_ERESULT);
                CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
            }
            st = nadir_prop_step(&p, &s, NULL, &none, dts[d]);
            CHECK(st >= 0);
            nodes += p.work.memory.substeps > 0;
            node_refused += (k % 3 == 1) && p.work.memory.substeps > 0;
            CHECK(nadir_prop_step(&pr, &sr, NULL, &none, dts[d]) >= 0);
        }
        CHECK(memcmp(&s, &sr, sizeof s) == 0);
        CHECK(memcmp(&p, &pr, offsetof(nadir_prop_t, work.saved)) == 0);
    }
    printf("refused mid-run: %ld steps refused (ERESULT), the next node's phase at"
           " them: none %ld, field %ld, forces %ld, done %ld; %ld node steps, %ld of them"
           " after a refusal of the same step; the runs end on the same state, bit for"
           " bit\n", refused, phases[0], phases[1], phases[2], phases[3], nodes, node_refused);
    CHECK(phases[1] > 0 && phases[2] + phases[3] > 0 && phases[0] > 0 && node_refused > 0);
}


static void test_results(void)
{
    static nadir_prop_t p, p0;
    static nadir_state_t s, s0;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_cmd_t cmd;
    tally_t t = {"6. steps whose result would leave the envelope", 0, 0, 0, 0};
    nadir_status_t st;
    double w[3], r[3], v[3], ws[4];
    int k;
    /* (a) a tiny body at 99 rad/s driven by the largest control torque */
    make_sc(&sc);
    sc.n_wheels = 0;
    sc.n_surfaces = 0;
    sc.inertia_kg_m2[0][0] = sc.inertia_kg_m2[1][1] = sc.inertia_kg_m2[2][2] = 1e-6;
    sc.inertia_kg_m2[0][1] = sc.inertia_kg_m2[1][0] = 0.0;
    make_cfg(&cfg);
    cfg.torques = NADIR_TORQUE_CONTROL;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    memset(&cmd, 0, sizeof cmd);
    for (k = 0; k < 6; k++) {
        w[0] = 99.0;
        w[1] = w[2] = 0.0;
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, w, NULL), NADIR_OK);
        cmd.torque_body_N_m[k % 3] = (k < 3 ? 1.0 : -1.0) * NADIR_MAX_TORQUE_N_M;
        s0 = s;
        p0 = p;
        st = nadir_prop_step(&p, &s, NULL, &cmd, 1.0);
        t.cases++;
        CHECK_EQ_INT(st, NADIR_ERESULT);
        CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
        t.refused += (st < 0);
        cmd.torque_body_N_m[k % 3] = 0.0;
    }
    /* the control torque of the report: 1e26 N m is refused as input */
    cmd.torque_body_N_m[0] = 1e26;
    s0 = s;
    p0 = p;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, &cmd, 1.0), NADIR_ERANGE);
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    t.cases++;
    t.refused++;
    cmd.torque_body_N_m[0] = 0.0;
    /* (b) a light, strong wheel at the envelope's speed limit */
    make_sc(&sc);
    sc.n_wheels = 1;
    sc.n_surfaces = 0;
    sc.wheels[0].inertia_kg_m2 = 1e-6;
    sc.wheels[0].max_torque_N_m = NADIR_MAX_WHEEL_TORQUE_N_M;
    sc.wheels[0].max_speed_rad_s = NADIR_MAX_WHEEL_SPEED_RAD_S;
    sc.wheels[0].coulomb_N_m = 0.0;
    sc.wheels[0].viscous_N_m_s = 0.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    ws[0] = NADIR_MAX_WHEEL_SPEED_RAD_S * 0.999;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, ws), NADIR_OK);
    cmd.wheel_torque_N_m[0] = NADIR_MAX_WHEEL_TORQUE_N_M;
    s0 = s;
    p0 = p;
    st = nadir_prop_step(&p, &s, NULL, &cmd, 10.0);
    t.cases++;
    printf("wheel at %.4g rad/s, J 1e-6 kg m^2, 1e3 N m for 10 s: %s\n", ws[0],
           nadir_status_str(st));
    CHECK(st < 0);
    t.refused += (st < 0);
    CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
    cmd.wheel_torque_N_m[0] = 0.0;
    /* (c) the orbit: near the largest distance, flying out at the largest
     * speed, for a day */
    make_sc(&sc);
    sc.n_wheels = 0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    r[0] = NADIR_MAX_RADIUS_M * 0.99;
    r[1] = r[2] = 0.0;
    v[0] = NADIR_MAX_SPEED_M_S * 0.99;
    v[1] = v[2] = 0.0;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, Q0, W0, NULL), NADIR_OK);
    s0 = s;
    p0 = p;
    st = nadir_prop_step(&p, &s, NULL, NULL, NADIR_MAX_STEP_S);
    t.cases++;
    printf("orbit at 0.99 x %g m, 0.99 x %g m/s outward, one day: %s\n", NADIR_MAX_RADIUS_M,
           NADIR_MAX_SPEED_M_S, nadir_status_str(st));
    CHECK_EQ_INT(st, NADIR_ERESULT);
    t.refused += (st < 0);
    CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
    /* (d) falling into the point mass from just outside the smallest
     * distance: refused (the speed leaves the envelope), or a finite step */
    cfg.gravity = NADIR_GRAVITY_POINT;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    for (k = 0; k < 8; k++) {
        r[0] = NADIR_MIN_RADIUS_M * pow(10.0, (double)k);
        v[0] = v[1] = v[2] = 0.0;
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, Q0, W0, NULL), NADIR_OK);
        s0 = s;
        p0 = p;
        st = nadir_prop_step(&p, &s, NULL, NULL, 10.0);
        t.cases++;
        if (st < 0) {
            t.refused++;
            CHECK(memcmp(&s, &s0, sizeof s) == 0 && same_prop(&p, &p0));
        } else {
            t.ok++;
            CHECK(state_in_envelope(&p, &s));
        }
    }
    /* (e) below the smallest distance with gravity: refused at set-up */
    r[0] = NADIR_MIN_RADIUS_M * 0.5;
    s0 = s;
    p0 = p;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, Q0, W0, NULL), NADIR_ERANGE);
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    t.cases++;
    t.refused++;
    /* the report's cases: rate 1e30, wheel 1e31, density 1e20, v_rel 1e20 */
    {
        nadir_env_t env;
        make_sc(&sc);
        make_cfg(&cfg);
        CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), R0, V0, Q0, W0, WS0), NADIR_OK);
        w[0] = 1e30;
        w[1] = w[2] = 0.0;
        CHECK_EQ_INT(nadir_state_init(&s0, &p, epoch(), R0, V0, Q0, w, WS0), NADIR_ERANGE);
        ws[0] = 1e31;
        ws[1] = ws[2] = ws[3] = 0.0;
        CHECK_EQ_INT(nadir_state_init(&s0, &p, epoch(), R0, V0, Q0, W0, ws), NADIR_ERANGE);
        make_env(&env);
        env.density_kg_m3 = 1e20;
        s0 = s;
        p0 = p;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, NULL, 1.0), NADIR_ERANGE);
        make_env(&env);
        env.v_rel_icrf_m_s[0] = 1e20;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, &env, NULL, 1.0), NADIR_ERANGE);
        s.att[NADIR_FRAME_ICRF].w_rad_s[0] = 1e30;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_ERANGE);
        s.att[NADIR_FRAME_ICRF].w_rad_s[0] = s0.att[NADIR_FRAME_ICRF].w_rad_s[0];
        s.wheel_speed_rad_s[1] = 1e31;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 1.0), NADIR_ERANGE);
        s.wheel_speed_rad_s[1] = s0.wheel_speed_rad_s[1];
        CHECK(memcmp(&s, &s0, sizeof s) == 0);
        t.cases += 6;
        t.refused += 6;
    }
    test_refusal_mid_run(&t);
    tally_print(&t);
    CHECK(strcmp(nadir_status_str(NADIR_ERESULT), "ERESULT") == 0);
}

int main(void)
{
    hostile_init();
    make_sc(&g_sc);
    {
        nadir_prop_cfg_t cfg;
        make_cfg(&cfg);
        CHECK_EQ_INT(nadir_body_check(&g_sc), NADIR_OK);
        CHECK_EQ_INT(nadir_prop_init(&g_p, &g_sc, &cfg), NADIR_OK);
    }
    test_functions();
    test_init_structs();
    test_state_init();
    test_step_fields();
    test_frames_fields();
    test_epochs();
    test_results();
    return HARNESS_DONE();
}
