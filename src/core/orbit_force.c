/*
 * orbit_force.c - the orbit's forces (nadir/orbit.h): gravity, drag,
 * radiation pressure and third bodies, on the environment of
 * orbit_cache.c, and the environment the attitude torques take from the
 * orbit (orbit_impl.h).
 */
#include "orbit_impl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "body_impl.h"
#include "compiler.h"
#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/vecmath.h"
#include "gravity_impl.h"
#include "vec_inline.h"

static void third_body(double gm, const double s[3], const double r[3],
                       double a[3])
{
    double d[3], dn, sn;
    nadir_vec3_axpy(s, -1.0, r, d);
    dn = nadir_vec3_norm(d);
    sn = nadir_vec3_norm(s);
    nadir_vec3_axpy(a, gm / (dn * dn * dn), d, a);
    nadir_vec3_axpy(a, -gm / (sn * sn * sn), s, a);
}

/* Harris-Priester density at ri (ITRS) with the Sun of e: NADIR_OK, or
 * the density table's flux clamp raised as a flag (not an error), or the
 * model's error for the caller to weigh. */
nadir_status_t nadir_orbit_density_at(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e,
                                      const double ri[3], double *rho)
{
    double si[3];
    nadir_status_t st;
    nadir_mat3_mul_vec(e->r, e->sun, si);
    st = nadir_atmos_hp_density_itrs(ri, si, c->p->cfg.hp_exponent, &c->p->cfg.atmos, rho);
    if (st == NADIR_LIMITED) {
        c->flags |= NADIR_FLAG_ATMOS_FLUX_CLAMP;
        st = NADIR_OK;
    }
    return st;
}

/* The gravity part of the acceleration (ICRF) at r (ri: ITRS).  The field
 * runs on c->gw: the integrator's working memory in the propagator (no large
 * frame on the step's path), or nadir_orbit_accel's own. */
nadir_status_t nadir_orbit_accel_gravity(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e,
                                         const double r[3],
                                    const double ri[3], double a[3])
{
    const nadir_prop_cfg_t *cfg = &c->p->cfg;
    double ai[3];
    nadir_status_t st = NADIR_OK;
    switch (cfg->gravity) {
    case NADIR_GRAVITY_NONE:
        a[0] = a[1] = a[2] = 0.0;
        break;
    case NADIR_GRAVITY_POINT:
        st = nadir_gravity_accel_point_mass(cfg->gm_m3_s2, r, a, NULL);
        break;
    case NADIR_GRAVITY_J2:
    case NADIR_GRAVITY_ZONAL:
        st = nadir_gravity_accel_zonal(cfg->gm_m3_s2, cfg->re_m, cfg->zonal_j,
                                       cfg->gravity == NADIR_GRAVITY_J2 ? 2 : cfg->degree,
                                       ri, ai, NULL);
        nadir_mat3_tmul_vec(e->r, ai, a);
        break;
    case NADIR_GRAVITY_FIELD:
        if (c->gw == NULL) {
            st = NADIR_EINVAL;       /* nadir_orbit_accel takes accel_scratch */
            break;
        }
        st = nadir_gravity_work_begin(c->gw, &cfg->field, cfg->degree, cfg->degree, ri, 0);
        if (st == NADIR_OK) {
            (void)nadir_gravity_work_run(c->gw, &cfg->field, NADIR_MAX_GRAVITY_DEGREE + 1);
            nadir_gravity_work_finish(c->gw, &cfg->field, ai, NULL);
        }
        nadir_mat3_tmul_vec(e->r, ai, a);
        break;
    default:
        st = NADIR_EINVAL;
        break;
    }
    if (st != NADIR_OK) {
        a[0] = a[1] = a[2] = 0.0;
    }
    return st;
}

/* The rest of the acceleration at (r, v): drag, radiation pressure, third
 * bodies, added to a. */
void nadir_orbit_accel_rest(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e, const double r[3],
                            const double v[3],
                       const double ri[3], double a[3])
{
    const nadir_prop_cfg_t *cfg = &c->p->cfg;
    if (cfg->drag && cfg->area_m2 > 0.0) {
        double rho = 0.0, vr[3], wxr[3], vn;
        fail(c, nadir_orbit_density_at(c, e, ri, &rho));
        e->rho = rho;
        e->have_rho = 1;
        nadir_vec3_cross(e->w_icrf, r, wxr);
        nadir_vec3_axpy(v, -1.0, wxr, vr);
        vn = nadir_vec3_norm(vr);
        nadir_vec3_axpy(a, -0.5 * rho * cfg->cd * cfg->area_m2 / c->p->sc.mass_kg * vn,
                        vr, a);
    }
    if (cfg->srp && cfg->area_m2 > 0.0) {
        double nu = 0.0, phi = 0.0, d[3];
        fail(c, nadir_ephem_shadow(r, e->sun, NULL, &nu));
        fail(c, nadir_ephem_solar_flux(r, e->sun, &phi));
        nadir_vec3_axpy(r, -1.0, e->sun, d);
        nadir_vec3_axpy(a, nu * phi / NADIR_C_M_S * cfg->cr * cfg->area_m2
                               / c->p->sc.mass_kg / nadir_vec3_norm(d),
                        d, a);
    }
    if ((cfg->third_body & NADIR_THIRD_SUN) != 0) {
        third_body(NADIR_GM_SUN_M3_S2, e->sun, r, a);
    }
    if ((cfg->third_body & NADIR_THIRD_MOON) != 0) {
        third_body(NADIR_GM_MOON_M3_S2, e->moon, r, a);
    }
}

void nadir_orbit_accel_env(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e, const double r[3],
                  const double v[3], double a[3])
{
    double ri[3] = {0.0, 0.0, 0.0};
    nadir_status_t st;
    if (c->need_itrs) {
        nadir_mat3_mul_vec(e->r, r, ri);
    }
    st = nadir_orbit_accel_gravity(c, e, r, ri, a);
    fail(c, st);
    if (st != NADIR_OK) {
        return;
    }
    nadir_orbit_accel_rest(c, e, r, v, ri, a);
}

void nadir_orbit_setup(nadir_orbit_ctx_t *c, const nadir_prop_t *p, nadir_orbit_work_t *w,
                       nadir_time_t t0)
{
    const nadir_prop_cfg_t *cfg = &p->cfg;
    nadir_orbit_memory_t *m = (w != NULL) ? &w->memory : NULL;
    c->p = p;
    c->m = m;
    c->gw = (w != NULL) ? &w->field : NULL;
    c->t0 = t0;
    if (m != NULL && m->force_sig != p->force_sig) {
        nadir_orbit_save(w, 0);
        /* another force model (or Earth orientation): nothing kept holds */
        m->valid = 0;
        m->q_valid = 0;
        m->e_valid = 0;
        m->pre_part = 0;
        m->env_valid[0] = m->env_valid[1] = 0;
        m->force_sig = p->force_sig;
    }
    c->err = NADIR_OK;
    c->flags = 0;
    /* the attitude torques of the next step reuse the orbit's environment */
    c->need_itrs = cfg->gravity >= NADIR_GRAVITY_J2 || cfg->drag
                   || (cfg->torques & NADIR_TORQUE_AERO) != 0;
    c->need_sun = cfg->srp || cfg->drag || (cfg->third_body & NADIR_THIRD_SUN) != 0
                  || (cfg->torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) != 0;
    c->need_moon = (cfg->third_body & NADIR_THIRD_MOON) != 0;
    nadir_time_tt_jd(t0, &c->tt1, &c->tt2);
    c->ut1 = c->tt1;
    c->ut2 = c->tt2;
    if (c->need_itrs) {
        fail(c, nadir_time_ut1_jd(t0, cfg->eop.dut1_s, &c->ut1, &c->ut2, &c->flags));
    }
}

NADIR_NOINLINE void nadir_orbit_accel_at(nadir_orbit_ctx_t *c, double off, const double r[3],
                                    const double v[3], double a[3])
{
    nadir_orbit_force_env_t e;
    nadir_orbit_env_at(c, off, &e);
    e.have_rho = 0;
    nadir_orbit_accel_env(c, &e, r, v, a);
}

/* The field's terms on a working memory of this frame's own. */
NADIR_NOINLINE static nadir_status_t field_scratch(const nadir_prop_cfg_t *cfg,
                                                   const double ri[3], double ai[3])
{
    return nadir_gravity_accel_field(&cfg->field, cfg->degree, cfg->degree, ri, ai, NULL);
}

/* The acceleration at offset 0 without the integrator's memory
 * (nadir_orbit_accel): as accel_at, with the field on field_scratch. */
NADIR_NOINLINE static void accel_scratch(nadir_orbit_ctx_t *c, const double r[3], const double v[3],
                                         double a[3])
{
    nadir_orbit_force_env_t e;
    double ri[3] = {0.0, 0.0, 0.0}, ai[3];
    nadir_status_t st;
    nadir_orbit_env_at(c, 0.0, &e);
    e.have_rho = 0;
    if (c->need_itrs) {
        nadir_mat3_mul_vec(e.r, r, ri);
    }
    if (c->p->cfg.gravity == NADIR_GRAVITY_FIELD) {
        st = field_scratch(&c->p->cfg, ri, ai);
        nadir_mat3_tmul_vec(e.r, ai, a);
    } else {
        st = nadir_orbit_accel_gravity(c, &e, r, ri, a);
    }
    fail(c, st);
    if (st != NADIR_OK) {
        a[0] = a[1] = a[2] = 0.0;
        return;
    }
    nadir_orbit_accel_rest(c, &e, r, v, ri, a);
}


nadir_status_t nadir_orbit_accel(const nadir_prop_t *p, nadir_time_t t,
                                 const double r_icrf_m[3],
                                 const double v_icrf_m_s[3],
                                 double a_icrf_m_s2[3], uint32_t *flags)
{
    nadir_orbit_ctx_t c;
    double a[3];
    if (p == NULL || r_icrf_m == NULL || v_icrf_m_s == NULL || a_icrf_m_s2 == NULL
        || !nadir_body_finite(r_icrf_m, 3) || !nadir_body_finite(v_icrf_m_s, 3)) {
        return NADIR_EINVAL;
    }
    nadir_orbit_setup(&c, p, NULL, t);
    if (c.err == NADIR_OK) {
        accel_scratch(&c, r_icrf_m, v_icrf_m_s, a);
    }
    if (c.err != NADIR_OK) {
        return c.err;
    }
    memcpy(a_icrf_m_s2, a, sizeof a);
    if (flags != NULL) {
        *flags |= c.flags;
    }
    return NADIR_OK;
}

nadir_status_t nadir_orbit_env(const nadir_prop_t *p, nadir_orbit_work_t *w,
                               nadir_time_t t, const double r_icrf_m[3],
                               int want_density, nadir_orbit_torque_env_t *out,
                               uint32_t *flags)
{
    nadir_orbit_ctx_t c;
    nadir_orbit_force_env_t e;
    const nadir_orbit_memory_t *mem = &w->memory;
    uint32_t both = mem->env_valid[0] & mem->env_valid[1];
    if (mem->valid && mem->out_t_ns == t.tt_ns && t.tt_ns >= mem->tp_ns
        && t.tt_ns <= mem->t_ns && (both & NADIR_ORBIT_ENV_SUN) != 0
        && (!want_density || (both & NADIR_ORBIT_ENV_DENSITY) != 0)
        && memcmp(mem->out_r_m, r_icrf_m, sizeof mem->out_r_m) == 0) {
        /* the point the integrator last gave out: linear between its two
         * nodes (see nadir/prop.h for the error) */
        double s = (double)(t.tt_ns - mem->tp_ns) / (double)mem->h_ns;
        int i;
        for (i = 0; i < 3; i++) {
            out->sun_icrf_m[i] = (1.0 - s) * mem->env_sun_m[0][i] + s * mem->env_sun_m[1][i];
        }
        memcpy(out->w_earth_icrf, mem->env_w_earth, sizeof out->w_earth_icrf);
        out->density_kg_m3 = want_density ? (1.0 - s) * mem->env_rho_kg_m3[0]
                                                + s * mem->env_rho_kg_m3[1]
                                          : 0.0;
        return NADIR_OK;
    }
    nadir_orbit_save(w, 0);       /* the caches may move */
    nadir_orbit_setup(&c, p, w, t);
    c.need_itrs = 1;
    c.need_sun = 1;
    nadir_orbit_env_at(&c, 0.0, &e);
    out->density_kg_m3 = 0.0;
    if (c.err == NADIR_OK && want_density) {
        double ri[3];
        nadir_mat3_mul_vec(e.r, r_icrf_m, ri);
        fail(&c, nadir_orbit_density_at(&c, &e, ri, &out->density_kg_m3));
    }
    if (c.err != NADIR_OK) {
        return c.err;
    }
    memcpy(out->sun_icrf_m, e.sun, sizeof e.sun);
    memcpy(out->w_earth_icrf, e.w_icrf, sizeof e.w_icrf);
    if (flags != NULL) {
        *flags |= c.flags;
    }
    return NADIR_OK;
}
