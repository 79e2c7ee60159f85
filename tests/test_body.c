/*
 * test_body.c - spacecraft checks and torques (nadir/body.h): analytic
 * values for single plates and the gravity gradient, and every error
 * return.
 */
#include <string.h>

#include "harness.h"
#include "nadir/nadir.h"

static nadir_sc_t base(void)
{
    nadir_sc_t sc;
    memset(&sc, 0, sizeof sc);
    sc.mass_kg = 12.0;
    sc.inertia_kg_m2[0][0] = 0.2;
    sc.inertia_kg_m2[1][1] = 0.25;
    sc.inertia_kg_m2[2][2] = 0.1;
    return sc;
}

static nadir_surface_t plate(double nx, double ny, double nz, double cy)
{
    nadir_surface_t s;
    memset(&s, 0, sizeof s);
    s.area_m2 = 2.0;
    s.normal_body[0] = nx;
    s.normal_body[1] = ny;
    s.normal_body[2] = nz;
    s.cp_body_m[1] = cy;
    s.cd = 2.2;
    s.rho_spec = 0.3;
    s.rho_diff = 0.2;
    return s;
}

static void test_check(void)
{
    nadir_sc_t sc = base(), b;
    nadir_wheel_t w = {{0.0, 0.0, 1.0}, 1e-3, 0.01, 600.0, 0.0, 0.0};
    CHECK_EQ_INT(nadir_body_check(&sc), NADIR_OK);
    CHECK_EQ_INT(nadir_body_check(NULL), NADIR_EINVAL);
    b = sc; b.mass_kg = 0.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.mass_kg = NAN;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.inertia_kg_m2[0][2] = 0.01;               /* asymmetric */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.inertia_kg_m2[0][2] = b.inertia_kg_m2[2][0] = 0.2; /* not PD */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.inertia_kg_m2[1][1] = -0.25;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.inertia_kg_m2[2][2] = 0.5;                 /* 0.2 + 0.25 < 0.5 */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.inertia_kg_m2[2][2] = 0.45;                /* triangle, equal */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_OK);
    b = sc; b.inertia_kg_m2[1][0] = b.inertia_kg_m2[0][1] = 0.01;  /* products */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_OK);
    b = sc; b.inertia_kg_m2[1][1] = INFINITY;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.n_wheels = 1; b.wheels[0] = w;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_OK);
    b.wheels[0].axis_body[2] = 1.1;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].inertia_kg_m2 = 0.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].max_torque_N_m = -1.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].max_speed_rad_s = 0.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].coulomb_N_m = -1e-4;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].viscous_N_m_s = NAN;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.wheels[0] = w; b.wheels[0].inertia_kg_m2 = 0.1;    /* I' = 0 about z */
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b = sc; b.n_wheels = NADIR_MAX_WHEELS + 1;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_ELIMIT);
    b = sc; b.n_surfaces = NADIR_MAX_SURFACES + 1;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_ELIMIT);
    b = sc; b.n_surfaces = 1; b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1);
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_OK);
    b.surfaces[0].normal_body[0] = 0.9;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1); b.surfaces[0].area_m2 = -1.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1); b.surfaces[0].cd = -1.0;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1); b.surfaces[0].rho_spec = 0.9;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);       /* 0.9 + 0.2 > 1 */
    b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1); b.surfaces[0].rho_diff = -0.1;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
    b.surfaces[0] = plate(1.0, 0.0, 0.0, 0.1); b.surfaces[0].cp_body_m[2] = NAN;
    CHECK_EQ_INT(nadir_body_check(&b), NADIR_EINVAL);
}

static void test_gravity_gradient(void)
{
    /* u = (1, 1, 0)/sqrt 2 with I = diag(A, B, C): u x I u = (0, 0, (B - A)/2)
     * so tau_z = 3 mu / r^3 (B - A) / 2. */
    nadir_sc_t sc = base();
    double r[3] = {5e6, 5e6, 0.0}, t[3], rn = sqrt(5e13);
    double want = 3.0 * NADIR_GM_EARTH_M3_S2 / (rn * rn * rn) * (0.25 - 0.2) / 2.0;
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(NADIR_GM_EARTH_M3_S2, r,
                                               sc.inertia_kg_m2, t), NADIR_OK);
    CHECK_NEAR(t[0], 0.0, 1e-25);
    CHECK_NEAR(t[1], 0.0, 1e-25);
    CHECK_REL(t[2], want, 1e-14);
    /* Along a principal axis: no torque. */
    r[1] = 0.0;
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(NADIR_GM_EARTH_M3_S2, r,
                                               sc.inertia_kg_m2, t), NADIR_OK);
    CHECK_NEAR(nadir_vec3_norm(t), 0.0, 0.0);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(0.0, r, sc.inertia_kg_m2, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(NAN, r, sc.inertia_kg_m2, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(1.0, NULL, sc.inertia_kg_m2, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(1.0, r, NULL, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(1.0, r, sc.inertia_kg_m2, NULL), NADIR_EINVAL);
    r[0] = 0.0;
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(1.0, r, sc.inertia_kg_m2, t), NADIR_EINVAL);
    r[0] = INFINITY;
    CHECK_EQ_INT(nadir_body_torque_gravity_gradient(1.0, r, sc.inertia_kg_m2, t), NADIR_EINVAL);
}

static void test_aero(void)
{
    nadir_sc_t sc = base();
    double v[3] = {7500.0, 0.0, 0.0}, f[3], t[3], rho = 1e-12;
    double fx = -0.5 * rho * 2.2 * 2.0 * 7500.0 * 7500.0;
    sc.n_surfaces = 2;
    sc.surfaces[0] = plate(1.0, 0.0, 0.0, 0.5);   /* faces the flow */
    sc.surfaces[1] = plate(-1.0, 0.0, 0.0, 0.5);  /* in the wake: no force */
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, f, t), NADIR_OK);
    CHECK_REL(f[0], fx, 1e-15);
    CHECK_NEAR(f[1], 0.0, 0.0);
    /* tau = c x F = (0, 0.5, 0) x (fx, 0, 0) = (0, 0, -0.5 fx) */
    CHECK_REL(t[2], -0.5 * fx, 1e-15);
    CHECK_NEAR(t[0], 0.0, 0.0);
    /* At 60 degrees incidence the force scales with cos(60) = 1/2. */
    v[0] = 7500.0 * 0.5;
    v[1] = 7500.0 * sqrt(0.75);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, f, t), NADIR_OK);
    CHECK_REL(nadir_vec3_norm(f), -fx * 0.5, 1e-14);
    CHECK_REL(f[1] / f[0], sqrt(3.0), 1e-14);    /* along -v */
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, NULL, t), NADIR_OK);
    CHECK_EQ_INT(nadir_body_torque_aero(NULL, rho, v, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, -1.0, v, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, NAN, v, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, NULL, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, f, NULL), NADIR_EINVAL);
    v[2] = NAN;
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, f, t), NADIR_EINVAL);
    v[2] = 0.0;
    sc.n_surfaces = NADIR_MAX_SURFACES + 1;
    CHECK_EQ_INT(nadir_body_torque_aero(&sc, rho, v, f, t), NADIR_EINVAL);
}

static void test_srp(void)
{
    nadir_sc_t sc = base();
    double s[3] = {1.0, 0.0, 0.0}, f[3], t[3], p = 1361.0 / NADIR_C_M_S;
    /* Normal incidence: F = -P A [(1 - rs) + 2 (rs + rd/3)] n */
    double fx = -p * 2.0 * ((1.0 - 0.3) + 2.0 * (0.3 + 0.2 / 3.0));
    double c = cos(NADIR_PI / 3.0);
    sc.n_surfaces = 2;
    sc.surfaces[0] = plate(1.0, 0.0, 0.0, 0.5);
    sc.surfaces[1] = plate(-1.0, 0.0, 0.0, 0.5);   /* dark side */
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, t), NADIR_OK);
    CHECK_REL(f[0], fx, 1e-15);
    CHECK_NEAR(f[1], 0.0, 0.0);
    CHECK_REL(t[2], -0.5 * fx, 1e-15);
    /* 60 degrees: F = -P A c [(1 - rs) s + 2 (rs c + rd / 3) n] */
    s[0] = c;
    s[1] = sin(NADIR_PI / 3.0);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, t), NADIR_OK);
    CHECK_REL(f[0], -p * 2.0 * c * ((1.0 - 0.3) * c + 2.0 * (0.3 * c + 0.2 / 3.0)), 1e-14);
    CHECK_REL(f[1], -p * 2.0 * c * (1.0 - 0.3) * s[1], 1e-14);
    /* A black plate (no reflection) is pushed along the light only. */
    sc.surfaces[0].rho_spec = 0.0;
    sc.surfaces[0].rho_diff = 0.0;
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, t), NADIR_OK);
    CHECK_REL(f[1] / f[0], s[1] / s[0], 1e-14);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, 0.0, s, f, t), NADIR_OK);
    CHECK_NEAR(nadir_vec3_norm(f), 0.0, 0.0);
    CHECK_EQ_INT(nadir_body_torque_srp(NULL, p, s, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, -p, s, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, INFINITY, s, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, NULL, f, t), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, NULL), NADIR_EINVAL);
    s[0] = 2.0;
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, t), NADIR_EINVAL);
    s[0] = NAN;
    CHECK_EQ_INT(nadir_body_torque_srp(&sc, p, s, f, t), NADIR_EINVAL);
}

static void test_momentum_energy(void)
{
    nadir_sc_t sc = base();
    nadir_wheel_t w = {{0.0, 0.0, 1.0}, 1e-3, 0.01, 600.0, 0.0, 0.0};
    double wb[3] = {0.1, 0.0, 0.2}, sp[1] = {100.0}, h[3], e;
    sc.n_wheels = 1;
    sc.wheels[0] = w;
    CHECK_EQ_INT(nadir_body_momentum(&sc, wb, sp, h), NADIR_OK);
    CHECK_NEAR(h[0], 0.02, 1e-17);
    CHECK_NEAR(h[2], 0.1 * 0.2 + 1e-3 * 100.0, 1e-17);
    CHECK_EQ_INT(nadir_body_energy(&sc, wb, sp, &e), NADIR_OK);
    /* 1/2 w'I'w + h^2/2J with h = J (Omega + w_z) */
    CHECK_REL(e, 0.5 * (0.2 * 0.01 + (0.1 - 1e-3) * 0.04)
                     + 0.5 * 1e-3 * 100.2 * 100.2, 1e-14);
    CHECK_EQ_INT(nadir_body_momentum(NULL, wb, sp, h), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_momentum(&sc, NULL, sp, h), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_momentum(&sc, wb, NULL, h), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_momentum(&sc, wb, sp, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_energy(&sc, wb, sp, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_energy(NULL, wb, sp, &e), NADIR_EINVAL);
    sp[0] = NAN;
    CHECK_EQ_INT(nadir_body_momentum(&sc, wb, sp, h), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_body_energy(&sc, wb, sp, &e), NADIR_EINVAL);
    sc.n_wheels = NADIR_MAX_WHEELS + 1;
    CHECK_EQ_INT(nadir_body_momentum(&sc, wb, sp, h), NADIR_EINVAL);
}

static void test_status_names(void)
{
    CHECK(strcmp(nadir_status_str(NADIR_OK), "OK") == 0);
    CHECK(strcmp(nadir_status_str(NADIR_LIMITED), "LIMITED") == 0);
    CHECK(strcmp(nadir_status_str(NADIR_EINVAL), "EINVAL") == 0);
    CHECK(strcmp(nadir_status_str(NADIR_ERANGE), "ERANGE") == 0);
    CHECK(strcmp(nadir_status_str(NADIR_ELIMIT), "ELIMIT") == 0);
    CHECK(strcmp(nadir_status_str(-99), "unknown status") == 0);
}

int main(void)
{
    test_check();
    test_gravity_gradient();
    test_aero();
    test_srp();
    test_momentum_energy();
    test_status_names();
    return HARNESS_DONE();
}
