/*
 * body.c - spacecraft checks, environmental torques, momentum and energy
 * (nadir/body.h).
 */
#include "nadir/body.h"

#include <math.h>

#include "body_impl.h"
#include "nadir/vecmath.h"
#include "vec_inline.h"

static int is_unit(const double v[3])
{
    return fabs(nadir_vec3_norm(v) - 1.0) <= NADIR_UNIT_TOL;
}

/* Symmetric 3x3 positive definite, by Sylvester's criterion on the leading
 * minors (exact for 3x3 and cheap). */
static int is_spd(double m[3][3])
{
    double m2 = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    double m3 = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
              - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
              + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    return m[0][0] > 0.0 && m2 > 0.0 && m3 > 0.0;
}

/* Principal moments satisfy A + B >= C for every ordering.  For a symmetric
 * I this is equivalent to: the second moments of mass, P = tr(I)/2 * 1 - I,
 * are positive semi-definite.  Tolerance: 1e-9 of the trace. */
static int meets_triangle(double m[3][3])
{
    double p[3][3];
    double half_tr = 0.5 * (m[0][0] + m[1][1] + m[2][2]);
    double tol = 1e-9 * half_tr;
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            p[i][j] = -m[i][j];
        }
        p[i][i] += half_tr + tol;
    }
    /* Semi-definite within tol: the shifted matrix must be definite. */
    return is_spd(p);
}

static nadir_status_t check_inertia(double m[3][3])
{
    double big = 0.0;
    int i, j;
    if (!nadir_body_finite(&m[0][0], 9)) {
        return NADIR_EINVAL;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (fabs(m[i][j]) > NADIR_MAX_INERTIA_KG_M2) {
                return NADIR_ERANGE;
            }
        }
        if (m[i][i] > 0.0 && m[i][i] < NADIR_MIN_INERTIA_KG_M2) {
            return NADIR_ERANGE;
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (fabs(m[i][j]) > big) {
                big = fabs(m[i][j]);
            }
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = i + 1; j < 3; j++) {
            if (fabs(m[i][j] - m[j][i]) > 1e-9 * big) {
                return NADIR_EINVAL;
            }
        }
    }
    if (!is_spd(m) || !meets_triangle(m)) {
        return NADIR_EINVAL;
    }
    return NADIR_OK;
}

static nadir_status_t check_wheel(const nadir_wheel_t *w)
{
    if (!nadir_body_finite(w->axis_body, 3) || !is_unit(w->axis_body)) {
        return NADIR_EINVAL;
    }
    if (!(isfinite(w->inertia_kg_m2) && w->inertia_kg_m2 > 0.0)
        || !(isfinite(w->max_torque_N_m) && w->max_torque_N_m > 0.0)
        || !(isfinite(w->max_speed_rad_s) && w->max_speed_rad_s > 0.0)
        || !(isfinite(w->coulomb_N_m) && w->coulomb_N_m >= 0.0)
        || !(isfinite(w->viscous_N_m_s) && w->viscous_N_m_s >= 0.0)) {
        return NADIR_EINVAL;
    }
    if (w->inertia_kg_m2 < NADIR_MIN_WHEEL_INERTIA_KG_M2
        || w->inertia_kg_m2 > NADIR_MAX_WHEEL_INERTIA_KG_M2
        || w->max_torque_N_m > NADIR_MAX_WHEEL_TORQUE_N_M
        || w->max_speed_rad_s > NADIR_MAX_WHEEL_SPEED_RAD_S
        || w->coulomb_N_m > NADIR_MAX_COULOMB_N_M
        || w->viscous_N_m_s > NADIR_MAX_VISCOUS_N_M_S) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

static nadir_status_t check_surface(const nadir_surface_t *s)
{
    if (!nadir_body_finite(s->normal_body, 3) || !is_unit(s->normal_body)
        || !nadir_body_finite(s->cp_body_m, 3)) {
        return NADIR_EINVAL;
    }
    if (!(isfinite(s->area_m2) && s->area_m2 >= 0.0)
        || !(isfinite(s->cd) && s->cd >= 0.0)
        || !(isfinite(s->rho_spec) && s->rho_spec >= 0.0 && s->rho_spec <= 1.0)
        || !(isfinite(s->rho_diff) && s->rho_diff >= 0.0 && s->rho_diff <= 1.0)
        || s->rho_spec + s->rho_diff > 1.0) {
        return NADIR_EINVAL;
    }
    if (s->area_m2 > NADIR_MAX_AREA_M2 || s->cd > NADIR_MAX_CD
        || fabs(s->cp_body_m[0]) > NADIR_MAX_ARM_M || fabs(s->cp_body_m[1]) > NADIR_MAX_ARM_M
        || fabs(s->cp_body_m[2]) > NADIR_MAX_ARM_M) {
        return NADIR_ERANGE;
    }
    return NADIR_OK;
}

nadir_status_t nadir_body_check(const nadir_sc_t *sc)
{
    double ip[3][3];
    size_t n;
    int i, j;
    nadir_status_t st;
    if (sc == NULL) {
        return NADIR_EINVAL;
    }
    if (sc->n_wheels > NADIR_MAX_WHEELS || sc->n_surfaces > NADIR_MAX_SURFACES) {
        return NADIR_ELIMIT;
    }
    if (!(isfinite(sc->mass_kg) && sc->mass_kg > 0.0)) {
        return NADIR_EINVAL;
    }
    if (sc->mass_kg < NADIR_MIN_MASS_KG || sc->mass_kg > NADIR_MAX_MASS_KG) {
        return NADIR_ERANGE;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            ip[i][j] = sc->inertia_kg_m2[i][j];
        }
    }
    st = check_inertia(ip);
    if (st != NADIR_OK) {
        return st;
    }
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &sc->wheels[n];
        st = check_wheel(w);
        if (st != NADIR_OK) {
            return st;
        }
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                ip[i][j] -= w->inertia_kg_m2 * w->axis_body[i] * w->axis_body[j];
            }
        }
    }
    /* The body without the wheels' spin inertia must stay a rigid body. */
    if (!is_spd(ip)) {
        return NADIR_EINVAL;
    }
    for (n = 0; n < sc->n_surfaces; n++) {        /* bound: NADIR_MAX_SURFACES */
        st = check_surface(&sc->surfaces[n]);
        if (st != NADIR_OK) {
            return st;
        }
    }
    return NADIR_OK;
}

void nadir_body_gg_unchecked(double gm_m3_s2, const double r_body_m[3],
                             double inertia[3][3], double torque[3])
{
    /* tau_G = 3 mu / r^3 (u x I u), u = r / |r|  (Hughes 1986, eq. 8.2.7) */
    double r = nadir_vec3_norm(r_body_m);
    double u[3], iu[3];
    nadir_vec3_scale(r_body_m, 1.0 / r, u);
    nadir_mat3_mul_vec(inertia, u, iu);
    nadir_vec3_cross(u, iu, torque);
    nadir_vec3_scale(torque, 3.0 * gm_m3_s2 / (r * r * r), torque);
}

nadir_status_t nadir_body_torque_gravity_gradient(double gm_m3_s2,
                                             const double r_body_m[3],
                                             double inertia[3][3],
                                             double torque_body_N_m[3])
{
    size_t n;
    if (r_body_m == NULL || inertia == NULL || torque_body_N_m == NULL
        || !isfinite(gm_m3_s2) || !(gm_m3_s2 > 0.0)
        || !nadir_body_finite(r_body_m, 3)
        || !nadir_body_finite(&inertia[0][0], 9)
        || !(nadir_vec3_norm(r_body_m) > 0.0)) {
        return NADIR_EINVAL;
    }
    if (gm_m3_s2 > NADIR_MAX_GM_M3_S2 || nadir_vec3_norm(r_body_m) < NADIR_MIN_RADIUS_M
        || nadir_vec3_norm(r_body_m) > NADIR_MAX_RADIUS_M) {
        return NADIR_ERANGE;
    }
    for (n = 0; n < 9; n++) {
        if (fabs((&inertia[0][0])[n]) > NADIR_MAX_INERTIA_KG_M2) {
            return NADIR_ERANGE;
        }
    }
    nadir_body_gg_unchecked(gm_m3_s2, r_body_m, inertia, torque_body_N_m);
    return NADIR_OK;
}

void nadir_body_aero_unchecked(const nadir_sc_t *sc, double density_kg_m3,
                               const double v_rel_body_m_s[3],
                               double force[3], double torque[3])
{
    double speed = nadir_vec3_norm(v_rel_body_m_s);
    double vhat[3], f[3], t[3];
    size_t n;
    force[0] = force[1] = force[2] = 0.0;
    torque[0] = torque[1] = torque[2] = 0.0;
    if (!(speed > 0.0) || !(density_kg_m3 > 0.0)) {
        return;
    }
    nadir_vec3_scale(v_rel_body_m_s, 1.0 / speed, vhat);
    for (n = 0; n < sc->n_surfaces; n++) {        /* bound: NADIR_MAX_SURFACES */
        const nadir_surface_t *s = &sc->surfaces[n];
        double c = nadir_vec3_dot(s->normal_body, vhat);
        if (c > 0.0) {
            /* F = -1/2 rho cd A |v|^2 cos(theta) v-hat */
            nadir_vec3_scale(vhat, -0.5 * density_kg_m3 * s->cd * s->area_m2
                                       * speed * speed * c, f);
            nadir_vec3_cross(s->cp_body_m, f, t);
            nadir_vec3_axpy(force, 1.0, f, force);
            nadir_vec3_axpy(torque, 1.0, t, torque);
        }
    }
}

static int sc_counts_ok(const nadir_sc_t *sc)
{
    return sc->n_wheels <= NADIR_MAX_WHEELS
           && sc->n_surfaces <= NADIR_MAX_SURFACES;
}

nadir_status_t nadir_body_torque_aero(const nadir_sc_t *sc, double density_kg_m3,
                                 const double v_rel_body_m_s[3],
                                 double force_body_N[3],
                                 double torque_body_N_m[3])
{
    double f[3];
    if (sc == NULL || v_rel_body_m_s == NULL || torque_body_N_m == NULL
        || !sc_counts_ok(sc) || !isfinite(density_kg_m3)
        || density_kg_m3 < 0.0 || !nadir_body_finite(v_rel_body_m_s, 3)) {
        return NADIR_EINVAL;
    }
    if (density_kg_m3 > NADIR_MAX_DENSITY_KG_M3
        || !(nadir_vec3_norm(v_rel_body_m_s) <= NADIR_MAX_SPEED_M_S)) {
        return NADIR_ERANGE;
    }
    nadir_body_aero_unchecked(sc, density_kg_m3, v_rel_body_m_s, f,
                              torque_body_N_m);
    if (force_body_N != NULL) {
        force_body_N[0] = f[0];
        force_body_N[1] = f[1];
        force_body_N[2] = f[2];
    }
    return NADIR_OK;
}

void nadir_body_srp_unchecked(const nadir_sc_t *sc, double pressure_N_m2,
                              const double sun_body[3], double force[3],
                              double torque[3])
{
    double f[3], t[3];
    size_t n;
    force[0] = force[1] = force[2] = 0.0;
    torque[0] = torque[1] = torque[2] = 0.0;
    if (!(pressure_N_m2 > 0.0)) {
        return;
    }
    for (n = 0; n < sc->n_surfaces; n++) {        /* bound: NADIR_MAX_SURFACES */
        const nadir_surface_t *s = &sc->surfaces[n];
        double c = nadir_vec3_dot(s->normal_body, sun_body);
        if (c > 0.0) {
            /* F = -P A cos(Th) [(1 - rs) s + 2 (rs cos(Th) + rd / 3) n] */
            double k = -pressure_N_m2 * s->area_m2 * c;
            nadir_vec3_scale(sun_body, k * (1.0 - s->rho_spec), f);
            nadir_vec3_axpy(f, k * 2.0 * (s->rho_spec * c + s->rho_diff / 3.0),
                            s->normal_body, f);
            nadir_vec3_cross(s->cp_body_m, f, t);
            nadir_vec3_axpy(force, 1.0, f, force);
            nadir_vec3_axpy(torque, 1.0, t, torque);
        }
    }
}

nadir_status_t nadir_body_torque_srp(const nadir_sc_t *sc, double pressure_N_m2,
                                const double sun_body[3],
                                double force_body_N[3],
                                double torque_body_N_m[3])
{
    double f[3];
    if (sc == NULL || sun_body == NULL || torque_body_N_m == NULL
        || !sc_counts_ok(sc) || !isfinite(pressure_N_m2)
        || pressure_N_m2 < 0.0 || !nadir_body_finite(sun_body, 3)
        || !is_unit(sun_body)) {
        return NADIR_EINVAL;
    }
    if (pressure_N_m2 > NADIR_MAX_SOLAR_FLUX_W_M2 / 299792458.0) {
        return NADIR_ERANGE;
    }
    nadir_body_srp_unchecked(sc, pressure_N_m2, sun_body, f, torque_body_N_m);
    if (force_body_N != NULL) {
        force_body_N[0] = f[0];
        force_body_N[1] = f[1];
        force_body_N[2] = f[2];
    }
    return NADIR_OK;
}

static nadir_status_t wheel_inputs_ok(const nadir_sc_t *sc, const double w[3],
                                      const double speed[])
{
    size_t n;
    if (!(sc != NULL && w != NULL && sc_counts_ok(sc)
          && (sc->n_wheels == 0 || speed != NULL)
          && nadir_body_finite(w, 3)
          && (sc->n_wheels == 0 || nadir_body_finite(speed, sc->n_wheels)))) {
        return NADIR_EINVAL;
    }
    if (!(nadir_vec3_norm(w) <= NADIR_MAX_RATE_RAD_S)) {
        return NADIR_ERANGE;
    }
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        if (fabs(speed[n]) > NADIR_MAX_WHEEL_SPEED_RAD_S) {
            return NADIR_ERANGE;
        }
    }
    return NADIR_OK;
}

nadir_status_t nadir_body_momentum(const nadir_sc_t *sc,
                                 const double w_body_rad_s[3],
                                 const double wheel_speed_rad_s[],
                                 double h_body_N_m_s[3])
{
    double h[3], iw[3];
    size_t n;
    nadir_status_t st = wheel_inputs_ok(sc, w_body_rad_s, wheel_speed_rad_s);
    if (h_body_N_m_s == NULL) {
        return NADIR_EINVAL;
    }
    if (st != NADIR_OK) {
        return st;
    }
    {
        double in[3][3];
        int i, j;
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                in[i][j] = sc->inertia_kg_m2[i][j];
            }
        }
        nadir_mat3_mul_vec(in, w_body_rad_s, iw);
    }
    h[0] = iw[0];
    h[1] = iw[1];
    h[2] = iw[2];
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        nadir_vec3_axpy(h, sc->wheels[n].inertia_kg_m2 * wheel_speed_rad_s[n],
                        sc->wheels[n].axis_body, h);
    }
    h_body_N_m_s[0] = h[0];
    h_body_N_m_s[1] = h[1];
    h_body_N_m_s[2] = h[2];
    return NADIR_OK;
}

nadir_status_t nadir_body_energy(const nadir_sc_t *sc,
                               const double w_body_rad_s[3],
                               const double wheel_speed_rad_s[],
                               double *energy_J)
{
    double ip[3][3], iw[3], e;
    size_t n;
    int i, j;
    nadir_status_t st = wheel_inputs_ok(sc, w_body_rad_s, wheel_speed_rad_s);
    if (energy_J == NULL) {
        return NADIR_EINVAL;
    }
    if (st != NADIR_OK) {
        return st;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            ip[i][j] = sc->inertia_kg_m2[i][j];
        }
    }
    e = 0.0;
    for (n = 0; n < sc->n_wheels; n++) {          /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *w = &sc->wheels[n];
        double h = w->inertia_kg_m2
                   * (wheel_speed_rad_s[n] + nadir_vec3_dot(w->axis_body, w_body_rad_s));
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                ip[i][j] -= w->inertia_kg_m2 * w->axis_body[i] * w->axis_body[j];
            }
        }
        e += 0.5 * h * h / w->inertia_kg_m2;
    }
    nadir_mat3_mul_vec(ip, w_body_rad_s, iw);
    *energy_J = e + 0.5 * nadir_vec3_dot(w_body_rad_s, iw);
    return NADIR_OK;
}
