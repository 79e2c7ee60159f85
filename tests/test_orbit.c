/*
 * test_orbit.c - the orbit integrator and forces (nadir/orbit.h, prop.h).
 *
 * References:
 *  - two-body: the Kepler solution (Kepler's equation solved by Newton's
 *    method; Vallado, Fundamentals of Astrodynamics and Applications, 4th
 *    ed., 2013, algorithms 2 and 10), LEO, Molniya (e = 0.74) and GEO over
 *    one day;
 *  - third body: the tidal limit GM/s^3 (3 (s-hat . r) s-hat - r) for
 *    |r| << |s| (Montenbruck & Gill 2000, eq. 3.39);
 *  - drag and radiation pressure: the cannonball formulas with the
 *    density and flux of nadir's own models;
 *  - J2 and a 21x21 field: tests/data/orbit (references made by
 *    independent propagators, see tests/data/orbit/README.md) when present.
 */
#include <stddef.h>
#include <string.h>

#include "fixtures.h"
#include "harness.h"
#include "nadir/nadir.h"
#include "data/orbit/j2_ref.h"
#include "data/orbit/field21_ref.h"
/* white box: the attitude environment between the integrator's nodes */
#include "../src/core/orbit_impl.h"

static nadir_time_t epoch(void)
{
    return fx_utc(60676, 0.0);   /* 2025-01-01 */
}

static nadir_sc_t sc_ball(void)
{
    return fx_sc_diag(100.0, 10.0, 10.0, 10.0);
}

/* Cartesian state from elements a, e, i, raan, argp, true anomaly. */
static void elements_to_rv(double gm, double a, double e, double inc, double raan,
                           double argp, double nu, double r[3], double v[3])
{
    double p = a * (1.0 - e * e), rn = p / (1.0 + e * cos(nu));
    double rp[3] = {rn * cos(nu), rn * sin(nu), 0.0};
    double vp[3] = {-sqrt(gm / p) * sin(nu), sqrt(gm / p) * (e + cos(nu)), 0.0};
    double cO = cos(raan), sO = sin(raan), ci = cos(inc), si = sin(inc);
    double cw = cos(argp), sw = sin(argp);
    double m[3][3] = {
        {cO * cw - sO * sw * ci, -cO * sw - sO * cw * ci, sO * si},
        {sO * cw + cO * sw * ci, -sO * sw + cO * cw * ci, -cO * si},
        {sw * si, cw * si, ci}};
    nadir_mat3_mul_vec(m, rp, r);
    nadir_mat3_mul_vec(m, vp, v);
}

/* Kepler propagation of (a, e, i, raan, argp, nu0) by t seconds. */
static void kepler(double gm, double a, double e, double inc, double raan,
                   double argp, double nu0, double t, double r[3], double v[3])
{
    double n = sqrt(gm / (a * a * a));
    double e0 = 2.0 * atan(sqrt((1.0 - e) / (1.0 + e)) * tan(nu0 / 2.0));
    double m = e0 - e * sin(e0) + n * t, ea = m, nu;
    int k;
    for (k = 0; k < 50; k++) {
        double d = (ea - e * sin(ea) - m) / (1.0 - e * cos(ea));
        ea -= d;
        if (fabs(d) < 1e-16) {
            break;
        }
    }
    nu = 2.0 * atan2(sqrt(1.0 + e) * sin(ea / 2.0), sqrt(1.0 - e) * cos(ea / 2.0));
    elements_to_rv(gm, a, e, inc, raan, argp, nu, r, v);
}

static void two_body_case(const char *name, double a, double e, double inc,
                          double dt, double tol_m)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double r[3], v[3], q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0}, worst = 0.0, worst_v = 0.0;
    const double gm = NADIR_GM_EARTH_M3_S2, raan = 0.7, argp = 1.1, nu0 = 0.3;
    long k, steps = (long)(86400.0 / dt);
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    elements_to_rv(gm, a, e, inc, raan, argp, nu0, r, v);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    for (k = 1; k <= steps; k++) {
        double rk[3], vk[3], d[3];
        if (nadir_prop_step(&p, &s, NULL, NULL, dt) < 0) {
            CHECK(0);
            return;
        }
        kepler(gm, a, e, inc, raan, argp, nu0, (double)k * dt, rk, vk);
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].r_m, -1.0, rk, d);
        if (nadir_vec3_norm(d) > worst) {
            worst = nadir_vec3_norm(d);
        }
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].v_m_s, -1.0, vk, d);
        if (nadir_vec3_norm(d) > worst_v) {
            worst_v = nadir_vec3_norm(d);
        }
    }
    printf("two-body %s, 1 day, dt %g s (%u integrator steps per step): max |dr| %.3g m,"
           " |dv| %.3g m/s\n", name, dt, (unsigned)p.work.memory.substeps, worst, worst_v);
    CHECK(worst <= tol_m);
}

static void test_two_body(void)
{
    /* tolerances: three times the measured 3.3e-7, 4.0e-7, 2.5e-6 and
     * 1.1e-7 m (nadir/prop.h) */
    two_body_case("LEO (a 6778 km, e 0.001)", 6778137.0, 0.001, 0.9, 10.0, 1.0e-6);
    two_body_case("LEO at dt 60 s", 6778137.0, 0.001, 0.9, 60.0, 1.2e-6);
    two_body_case("Molniya (a 26600 km, e 0.74)", 26600e3, 0.74, 1.1071, 60.0, 7.5e-6);
    two_body_case("GEO (a 42164 km)", 42164e3, 0.0002, 0.001, 60.0, 3.3e-7);
}

static void test_third_body_tidal(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    double r[3] = {7000e3, 1000e3, -500e3}, v[3] = {0, 7500, 0}, a[3], zero[3] = {0, 0, 0};
    double sun[3], moon[3], j1, j2, want[3], a0[3];
    nadir_time_tt_jd(epoch(), &j1, &j2);
    (void)nadir_ephem_sun_moon(j1, j2, sun, NULL, moon, NULL);
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    cfg.third_body = NADIR_THIRD_MOON;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_OK);
    {
        double sn = nadir_vec3_norm(moon), sh[3], k = NADIR_GM_MOON_M3_S2 / (sn * sn * sn);
        nadir_vec3_scale(moon, 1.0 / sn, sh);
        nadir_vec3_scale(sh, 3.0 * nadir_vec3_dot(sh, r), want);
        nadir_vec3_axpy(want, -1.0, r, want);
        nadir_vec3_scale(want, k, want);
        nadir_vec3_axpy(a, -1.0, want, want);
        /* the tidal formula is first order in |r|/|s| (1.8e-2 here) */
        printf("Moon third body: |a| %.6g m/s^2, tidal-limit difference %.3g relative\n",
               nadir_vec3_norm(a), nadir_vec3_norm(want) / nadir_vec3_norm(a));
        CHECK(nadir_vec3_norm(want) <= 3.0 * nadir_vec3_norm(r) / sn * nadir_vec3_norm(a));
    }
    /* at the Earth's centre the indirect term cancels the direct one */
    cfg.third_body = NADIR_THIRD_SUN | NADIR_THIRD_MOON;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), zero, v, a0, NULL), NADIR_OK);
    CHECK_NEAR(nadir_vec3_norm(a0), 0.0, 1e-20);
}

static void test_drag_srp(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    double r[3], v[3], a[3], sun[3], j1, j2;
    nadir_time_tt_jd(epoch(), &j1, &j2);
    (void)nadir_ephem_sun(j1, j2, sun, NULL);
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_NONE;
    cfg.area_m2 = 2.0;
    cfg.cr = 1.5;
    cfg.srp = true;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    /* Sunward of the Earth: full flux, pushed away from the Sun. */
    nadir_vec3_scale(sun, 7000e3 / nadir_vec3_norm(sun), r);
    v[0] = v[1] = v[2] = 0.0;
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_OK);
    {
        double d[3], flux;
        nadir_vec3_axpy(r, -1.0, sun, d);
        (void)nadir_ephem_solar_flux(r, sun, &flux);
        CHECK_REL(nadir_vec3_norm(a), flux / NADIR_C_M_S * 1.5 * 2.0 / 100.0, 1e-14);
        CHECK(nadir_vec3_dot(a, sun) < 0.0);
        CHECK_REL(flux, 1361.0 * pow(NADIR_EPHEM_AU_M / nadir_vec3_norm(d), 2.0), 1e-14);
    }
    /* Behind the Earth: umbra, no pressure. */
    nadir_vec3_scale(r, -1.0, r);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_OK);
    CHECK_NEAR(nadir_vec3_norm(a), 0.0, 0.0);
    /* Drag: against the velocity relative to the atmosphere, with the
     * Harris-Priester density, at 400 km. */
    cfg.srp = false;
    cfg.drag = true;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    r[0] = 6778137.0;
    r[1] = r[2] = 0.0;
    v[0] = 0.0;
    v[1] = 5000.0;
    v[2] = 5000.0;
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_OK);
    CHECK(nadir_vec3_dot(a, v) < 0.0);
    CHECK(nadir_vec3_norm(a) > 1e-7 && nadir_vec3_norm(a) < 1e-4);
    /* below the density tables: a range error, not a guess */
    r[0] = 6378137.0 + 90e3;
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_ERANGE);
}

/* Calls of 1 s against calls of 17 s from the same state: the count of
 * 17 s points where both give the same position and velocity, bit for bit. */
static void nodes_match(const nadir_prop_t *p, const double r[3], const double v[3],
                        long *same, long *nodes)
{
    static nadir_state_t s, big;
    static nadir_prop_t ps, pb;     /* one propagator per object */
    double q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0};
    long k;
    *same = 0;
    *nodes = 0;
    ps = *p;
    pb = *p;
    if (nadir_state_init(&s, p, epoch(), r, v, q, w, NULL) != NADIR_OK
        || nadir_state_init(&big, p, epoch(), r, v, q, w, NULL) != NADIR_OK) {
        return;
    }
    for (k = 1; k <= 17 * 200; k++) {
        if (nadir_prop_step(&ps, &s, NULL, NULL, 1.0) < 0) {
            return;
        }
        if (k % 17 == 0) {
            if (nadir_prop_step(&pb, &big, NULL, NULL, 17.0) < 0
                || ps.work.memory.h_s != 17.0 || pb.work.memory.h_s != 17.0) {
                return;
            }
            (*nodes)++;
            *same += memcmp(s.pos[NADIR_FRAME_ICRF].r_m, big.pos[NADIR_FRAME_ICRF].r_m,
                            sizeof(double) * 3) == 0
                     && memcmp(s.pos[NADIR_FRAME_ICRF].v_m_s, big.pos[NADIR_FRAME_ICRF].v_m_s,
                               sizeof(double) * 3) == 0;
        }
    }
}

/* Short calls between the integrator's nodes: the interpolated state
 * against Kepler at every call, the interpolated acceleration against the
 * point mass at the interpolated position, and the nodes themselves bit for
 * bit equal to a run whose calls are as long as the integrator's step. */
static void test_between_nodes(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double r[3], v[3], q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0};
    double worst = 0.0, worst_v = 0.0, worst_a = 0.0, t = 0.0;
    const double gm = NADIR_GM_EARTH_M3_S2, a = 6778137.0, e = 0.001, inc = 0.9;
    const double raan = 0.7, argp = 1.1, nu0 = 0.3;
    static const double dts[4] = {0.1, 0.25, 1.0, 0.05};
    long k, starts = 0, same = 0, nodes = 0;
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    elements_to_rv(gm, a, e, inc, raan, argp, nu0, r, v);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    /* 2 hours of calls of changing length */
    for (k = 0; t < 7200.0; k++) {
        double dt = dts[(k / 500) % 4], rk[3], vk[3], d[3], ak[3], rn;
        if (nadir_prop_step(&p, &s, NULL, NULL, dt) < 0) {
            CHECK(0);
            return;
        }
        starts += (s.flags & NADIR_FLAG_ORBIT_START) != 0;
        t = (double)(s.t.tt_ns - epoch().tt_ns) / 1e9;   /* exact, unlike a sum */
        kepler(gm, a, e, inc, raan, argp, nu0, t, rk, vk);
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].r_m, -1.0, rk, d);
        worst = fmax(worst, nadir_vec3_norm(d));
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].v_m_s, -1.0, vk, d);
        worst_v = fmax(worst_v, nadir_vec3_norm(d));
        rn = nadir_vec3_norm(s.pos[NADIR_FRAME_ICRF].r_m);
        nadir_vec3_scale(s.pos[NADIR_FRAME_ICRF].r_m, -gm / (rn * rn * rn), ak);
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].a_m_s2, -1.0, ak, d);
        worst_a = fmax(worst_a, nadir_vec3_norm(d) / nadir_vec3_norm(ak));
    }
    printf("two-body LEO, 2 h of calls of 0.05..1 s between nodes %.0f s apart: "
           "max |dr| %.3g m, |dv| %.3g m/s, |da|/|a| %.3g, %ld start(s)\n",
           p.work.memory.h_s, worst, worst_v, worst_a, starts);
    /* three times the measured 2.3e-8 m, 2.0e-9 m/s, 8.4e-11 */
    CHECK(worst <= 7e-8);
    CHECK(worst_v <= 6e-9);
    CHECK(worst_a <= 2.5e-10);
    CHECK(starts == 1);
    /* nodes: calls of 1 s (a node every 17, evaluated ahead in parts)
     * against calls of 17 s (each one node, evaluated at once) */
    nodes_match(&p, r, v, &same, &nodes);
    CHECK(same == nodes);
    /* the same with every force: the field's orders, the environment and
     * the other forces spread over the calls between nodes */
    cfg.gravity = NADIR_GRAVITY_FIELD;
    cfg.degree = 21;
    cfg.third_body = NADIR_THIRD_SUN | NADIR_THIRD_MOON;
    cfg.drag = true;
    cfg.srp = true;
    cfg.area_m2 = 1.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    nodes_match(&p, r, v, &same, &nodes);
    printf("nodes of 1 s calls (evaluated ahead in parts) equal to those of 17 s calls:"
           " %ld of %ld (21x21, Sun, Moon, drag, radiation)\n", same, nodes);
    CHECK(same == nodes);
}

/* The hourly caches of Earth orientation and Sun/Moon, refreshed from the
 * grid point prepared a part per call ahead of its use: bit for bit the
 * values of a direct evaluation, at every refresh of three hours at 10 Hz. */
static void test_cache_prefetch(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double r[3] = {6778137.0, 0, 0}, v[3] = {0, 5422.6, 5422.6}, q[4] = {0, 0, 0, 1};
    double w[3] = {0, 0, 0};
    long k, refreshes = 0, same = 0, prepared = 0;
    int64_t last_k;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_J2;
    cfg.third_body = NADIR_THIRD_SUN | NADIR_THIRD_MOON;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 0.1) >= 0);
    last_k = p.work.memory.q_k;
    for (k = 0; k < 3L * 36000L; k++) {
        if (nadir_prop_step(&p, &s, NULL, NULL, 0.1) < 0) {
            CHECK(0);
            return;
        }
        if (p.work.memory.q_k != last_k) {
            nadir_time_t g;
            double j1, j2, qd[3][3], sun[6], moon[6];
            refreshes++;
            prepared += p.work.memory.pre_k == p.work.memory.q_k + 1 && p.work.memory.pre_part > 0;
            g.tt_ns = (p.work.memory.q_k + 1) * (int64_t)NADIR_ORBIT_CACHE_GRID_S
                      * INT64_C(1000000000);
            nadir_time_tt_jd(g, &j1, &j2);
            CHECK_EQ_INT(nadir_earth_icrf_to_cirs(j1, j2, 0.0, 0.0, qd), NADIR_OK);
            CHECK_EQ_INT(nadir_ephem_sun_moon(j1, j2, sun, sun + 3, moon, moon + 3), NADIR_OK);
            same += memcmp(qd, p.work.memory.q1, sizeof qd) == 0
                    && memcmp(sun, p.work.memory.sun1, sizeof sun) == 0
                    && memcmp(moon, p.work.memory.moon1, sizeof moon) == 0
                    && p.work.memory.e_k == p.work.memory.q_k;
            last_k = p.work.memory.q_k;
        }
    }
    printf("hourly caches over 3 h at 10 Hz: %ld refreshes, %ld from the prepared grid point,"
           " %ld equal to a direct evaluation to the bit\n", refreshes, prepared, same);
    CHECK(refreshes == 3);
    CHECK(prepared == refreshes);
    CHECK(same == refreshes);
}

/* nadir_prop_start before the loop: the first step starts nothing, and
 * the steps are bit for bit those of a loop that started on its first
 * step; its errors change nothing. */
static void test_prop_start(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    static nadir_prop_t p, pb, pk;
    nadir_state_t a, b, keep;
    double r[3] = {6778137.0, 0, 0}, v[3] = {0, 5422.6, 5422.6}, q[4] = {0, 0, 0, 1};
    double w[3] = {0, 0, 0};
    long k, same = 0, starts = 0;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_FIELD;
    cfg.degree = 8;
    cfg.third_body = NADIR_THIRD_SUN | NADIR_THIRD_MOON;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&a, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    b = a;
    pb = p;
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, 0.1), NADIR_OK);
    CHECK(memcmp(&a, &b, sizeof a) == 0);
    for (k = 0; k < 5000; k++) {
        if (nadir_prop_step(&p, &a, NULL, NULL, 0.1) < 0
            || nadir_prop_step(&pb, &b, NULL, NULL, 0.1) < 0) {
            CHECK(0);
            return;
        }
        starts += (b.flags & NADIR_FLAG_ORBIT_START) != 0;
        same += memcmp(a.pos[NADIR_FRAME_ICRF].r_m, b.pos[NADIR_FRAME_ICRF].r_m,
                       3 * sizeof(double)) == 0
                && memcmp(a.pos[NADIR_FRAME_ICRF].v_m_s, b.pos[NADIR_FRAME_ICRF].v_m_s,
                          3 * sizeof(double)) == 0;
    }
    CHECK(starts == 0);
    CHECK(same == 5000);
    /* errors: nothing written */
    keep = b;
    pk = pb;
    CHECK_EQ_INT(nadir_prop_start(NULL, &b, 0.1), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_start(&pb, NULL, 0.1), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, 0.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, -1.0), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, NAN), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, 1e-10), NADIR_EINVAL);
    CHECK(memcmp(&b, &keep, sizeof b) == 0);
    CHECK(memcmp(&pb, &pk, offsetof(nadir_prop_t, work.saved)) == 0);
    b.pos[NADIR_FRAME_ICRF].v_m_s[1] = INFINITY;
    CHECK_EQ_INT(nadir_prop_start(&pb, &b, 0.1), NADIR_EINVAL);
    CHECK(memcmp(&pb, &pk, offsetof(nadir_prop_t, work.saved)) == 0);
    b = keep;
    /* no orbit forces: nothing to start */
    cfg.gravity = NADIR_GRAVITY_NONE;
    cfg.third_body = 0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_prop_start(&p, &b, 0.1), NADIR_OK);
    CHECK(p.work.memory.valid == 0);
}

/* The attitude environment between nodes (density, Sun) interpolated
 * linearly from the two nodes, against the models evaluated at each call:
 * a 500 km, 51.6 deg LEO (e 0.002) at 10 Hz over two orbits. */
static void test_env_between_nodes(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s;
    double r[3], v[3], q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0};
    double worst_rho = 0.0, worst_sun = 0.0;
    long k, n = 0;
    const double gm = NADIR_GM_EARTH_M3_S2;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_J2;
    cfg.drag = true;
    cfg.area_m2 = 0.1;
    cfg.torques = NADIR_TORQUE_AERO | NADIR_TORQUE_SRP;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    elements_to_rv(gm, 6878137.0, 0.002, 0.9006, 0.3, 0.5, 0.0, r, v);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    for (k = 0; k < 2L * 56800L; k++) {
        if (nadir_prop_step(&p, &s, NULL, NULL, 0.1) < 0) {
            CHECK(0);
            return;
        }
        if (k % 7 == 0) {
            nadir_orbit_torque_env_t a, b;
            static nadir_orbit_work_t direct;
            double d[3];
            direct = p.work;
            direct.memory.valid = 0;  /* the models at this point */
            if (nadir_orbit_env(&p, &p.work, s.t, s.pos[NADIR_FRAME_ICRF].r_m, 1, &a, NULL)
                    != NADIR_OK
                || nadir_orbit_env(&p, &direct, s.t, s.pos[NADIR_FRAME_ICRF].r_m, 1, &b, NULL)
                       != NADIR_OK) {
                CHECK(0);
                return;
            }
            worst_rho = fmax(worst_rho, fabs(a.density_kg_m3 / b.density_kg_m3 - 1.0));
            nadir_vec3_axpy(a.sun_icrf_m, -1.0, b.sun_icrf_m, d);
            worst_sun = fmax(worst_sun, nadir_vec3_norm(d));
            n++;
        }
    }
    printf("attitude environment between nodes %.0f s apart (%ld points, 2 orbits at"
           " 10 Hz): density %.2g relative, Sun %.2g m\n", p.work.memory.h_s, n, worst_rho,
           worst_sun);
    CHECK(n > 10000);
    /* about three times the measured 8.9e-5 and 0.25 m */
    CHECK(worst_rho <= 2.7e-4);
    CHECK(worst_sun <= 0.75);
}

static void test_restart_and_errors(void)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_cfg_t cfg, b;
    static nadir_prop_t p, p0;
    nadir_state_t s, s0;
    double r[3] = {6778137.0, 0, 0}, v[3] = {0, 7668.6, 0}, q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0};
    double a[3];
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_J2;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 10.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) != 0);
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 10.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) == 0);
    s.pos[NADIR_FRAME_ICRF].r_m[0] += 1.0;      /* changed from outside */
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 10.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) != 0);
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 10.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) == 0);
    /* a new step length keeps the integrator's grid: no restart */
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 5.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) == 0);
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 0.3) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) == 0);
    /* a step longer than NADIR_MAX_SUBSTEPS integrator steps restarts with
     * a grid of its own */
    CHECK(nadir_prop_step(&p, &s, NULL, NULL, 20000.0) >= 0);
    CHECK((s.flags & NADIR_FLAG_ORBIT_START) != 0);
    CHECK(p.work.memory.h_s > 10.0);
    /* a finite but absurd velocity (found by the scenario fuzzer): outside
     * the envelope (NADIR_MAX_SPEED_M_S), a range error for the state's
     * set-up, the step and the start, and nothing written */
    {
        double vbad[3] = {0.0, 9e112, 0.0};
        s0 = s;
        CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, vbad, q, w, NULL), NADIR_ERANGE);
        CHECK(memcmp(&s, &s0, sizeof s) == 0);
        memcpy(s.pos[NADIR_FRAME_ICRF].v_m_s, vbad, sizeof vbad);
        s0 = s;
        CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 10.0), NADIR_ERANGE);
        CHECK(memcmp(&s, &s0, sizeof s) == 0);
        CHECK_EQ_INT(nadir_prop_start(&p, &s, 0.1), NADIR_ERANGE);
        CHECK(memcmp(&s, &s0, sizeof s) == 0);
    }
    /* an orbit below the density tables fails and changes nothing */
    cfg.drag = true;
    cfg.area_m2 = 1.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    r[0] = 6378137.0 + 80e3;
    CHECK_EQ_INT(nadir_state_init(&s, &p, epoch(), r, v, q, w, NULL), NADIR_OK);
    s0 = s;
    p0 = p;
    CHECK_EQ_INT(nadir_prop_step(&p, &s, NULL, NULL, 10.0), NADIR_ERANGE);
    /* the state and the integrator's memory are untouched */
    CHECK(memcmp(&s, &s0, sizeof s) == 0);
    CHECK(memcmp(&p, &p0, offsetof(nadir_prop_t, work.saved)) == 0);
    /* configuration errors */
    b = cfg; b.degree = 7; b.gravity = NADIR_GRAVITY_ZONAL;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.degree = 1; b.gravity = NADIR_GRAVITY_FIELD;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.degree = 37; b.gravity = NADIR_GRAVITY_FIELD;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.gravity = NADIR_GRAVITY_FIELD; b.field.gm_m3_s2 = -1.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.gravity = (nadir_gravity_t)9;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.re_m = 0.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.zonal_j[1] = NAN;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.third_body = 4;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.area_m2 = -1.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.cd = NAN;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.cr = -0.1;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    b = cfg; b.atmos.f107_sfu = -5.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.hp_exponent = 7.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.eop.xp_rad = 1e-3;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.eop.dut1_s = 3.0;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_ERANGE);
    b = cfg; b.eop.dy_rad = NAN;
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &b), NADIR_EINVAL);
    /* nadir_orbit_accel */
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    CHECK_EQ_INT(nadir_orbit_accel(NULL, epoch(), r, v, a, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), NULL, v, a, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, NULL, a, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, NULL, NULL), NADIR_EINVAL);
    v[0] = NAN;
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_EINVAL);
    v[0] = 0.0;
    r[0] = 1000.0;     /* inside the Earth */
    CHECK_EQ_INT(nadir_orbit_accel(&p, epoch(), r, v, a, NULL), NADIR_ERANGE);
}

/* Propagate from a reference's initial state with steps of dt and compare
 * at every 60 s row. */
static double against_reference(const nadir_prop_cfg_t *cfg, const double r0[3],
                                const double v0[3], const double (*pv)[6], int n,
                                double dt, double *worst_v)
{
    nadir_sc_t sc = sc_ball();
    nadir_prop_t p;
    nadir_state_t s;
    nadir_time_t t0;
    double q[4] = {0, 0, 0, 1}, w[3] = {0, 0, 0}, worst = 0.0;
    long per_row = (long)floor(60.0 / dt + 0.5);
    int k;
    long j;
    *worst_v = 0.0;
    (void)nadir_time_from_utc(60676, 0.0, &t0, NULL);
    if (nadir_prop_init(&p, &sc, cfg) != NADIR_OK
        || nadir_state_init(&s, &p, t0, r0, v0, q, w, NULL) != NADIR_OK) {
        return INFINITY;
    }
    for (k = 1; k < n; k++) {
        double d[3];
        for (j = 0; j < per_row; j++) {
            if (nadir_prop_step(&p, &s, NULL, NULL, dt) < 0) {
                return INFINITY;
            }
        }
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].r_m, -1.0, pv[k], d);
        if (nadir_vec3_norm(d) > worst) {
            worst = nadir_vec3_norm(d);
        }
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].v_m_s, -1.0, pv[k] + 3, d);
        if (nadir_vec3_norm(d) > *worst_v) {
            *worst_v = nadir_vec3_norm(d);
        }
    }
    return worst;
}

/* One day against a reference (J2, EGM2008 21x21): about three times the
 * measured 0.62 mm and 6.9e-7 m/s. */
#define J2_TOL_M 1.9e-3
#define J2_TOL_M_S 2.1e-6

static void test_j2_reference(void)
{
    nadir_prop_cfg_t cfg;
    double e, ev;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_J2;
    cfg.gm_m3_s2 = J2_REF_GM_M3_S2;
    cfg.re_m = J2_REF_RADIUS_M;
    cfg.zonal_j[0] = J2_REF_J2;
    e = against_reference(&cfg, J2_REF_R0_M, J2_REF_V0_M_S, J2_REF_PV, J2_REF_N, 10.0, &ev);
    printf("J2 LEO, 1 day, dt 10 s, vs the extended-precision reference: max |dr| %.3g m,"
           " |dv| %.3g m/s\n", e, ev);
    /* three times the measured 0.62 mm and 6.9e-7 m/s (nadir/prop.h) */
    CHECK(e <= J2_TOL_M && ev <= J2_TOL_M_S);
    e = against_reference(&cfg, J2_REF_R0_M, J2_REF_V0_M_S, J2_REF_PV, J2_REF_N, 60.0, &ev);
    printf("J2 LEO, 1 day, dt 60 s: max |dr| %.3g m, |dv| %.3g m/s\n", e, ev);
    CHECK(e <= J2_TOL_M && ev <= J2_TOL_M_S);
    /* calls at 10 Hz: the integrator steps every ~170 calls, the rest is
     * interpolated between its nodes */
    e = against_reference(&cfg, J2_REF_R0_M, J2_REF_V0_M_S, J2_REF_PV, J2_REF_N, 0.1, &ev);
    printf("J2 LEO, 1 day, dt 0.1 s (interpolated between nodes): max |dr| %.3g m,"
           " |dv| %.3g m/s\n", e, ev);
    CHECK(e <= J2_TOL_M && ev <= J2_TOL_M_S);
}

static void test_field_reference(void)
{
    nadir_prop_cfg_t cfg;
    double e, ev;
    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_FIELD;
    cfg.degree = FIELD21_REF_DEGREE;
    CHECK_NEAR(cfg.field.gm_m3_s2, FIELD21_REF_GM_M3_S2, 0.0);
    CHECK_NEAR(cfg.field.radius_m, FIELD21_REF_RADIUS_M, 0.0);
    e = against_reference(&cfg, FIELD21_REF_R0_M, FIELD21_REF_V0_M_S, FIELD21_REF_PV,
                          FIELD21_REF_N, 60.0, &ev);
    printf("EGM2008 21x21 LEO, 1 day, dt 60 s, vs Orekit: max |dr| %.3g m, |dv| %.3g m/s\n",
           e, ev);
    /* three times the measured 0.60 mm and 6.7e-7 m/s (nadir/prop.h) */
    CHECK(e <= J2_TOL_M && ev <= J2_TOL_M_S);
    e = against_reference(&cfg, FIELD21_REF_R0_M, FIELD21_REF_V0_M_S, FIELD21_REF_PV,
                          FIELD21_REF_N, 10.0, &ev);
    printf("EGM2008 21x21 LEO, 1 day, dt 10 s, vs Orekit: max |dr| %.3g m, |dv| %.3g m/s\n",
           e, ev);
    CHECK(e <= J2_TOL_M && ev <= J2_TOL_M_S);
}

int main(void)
{
    test_j2_reference();
    test_field_reference();
    test_two_body();
    test_third_body_tidal();
    test_drag_srp();
    test_between_nodes();
    test_cache_prefetch();
    test_prop_start();
    test_env_between_nodes();
    test_restart_and_errors();
    return HARNESS_DONE();
}
