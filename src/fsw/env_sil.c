/*
 * env_sil.c - environment, frames and torques of the SIL (env_sil.h).
 */
#include "env_sil.h"

#include "adapter_errno.h"

#include <math.h>
#include <string.h>

#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/geo.h"

/* ICRF -> ITRS at the epoch t, and the Earth's angular velocity in ITRS
 * and ICRF, with the Earth-orientation inputs the propagator uses
 * (nadir_prop_cfg_t.eop; zero when unknown, docs/conventions.md §5). */
static int earth_at(nadir_time_t t, const nadir_eop_t *eop, double icrf_to_itrs[3][3],
                    double w_itrs[3], double w_icrf[3])
{
    double tt1, tt2, u1, u2;
    uint32_t flags = 0;
    nadir_status_t st;
    nadir_time_tt_jd(t, &tt1, &tt2);
    st = nadir_time_ut1_jd(t, eop->dut1_s, &u1, &u2, &flags);
    if (st >= 0) {
        st = nadir_earth_icrf_to_itrs(tt1, tt2, u1, u2, eop->xp_rad, eop->yp_rad,
                                      eop->dx_rad, eop->dy_rad, icrf_to_itrs);
    }
    if (st >= 0) {
        st = nadir_earth_omega_itrs(eop->xp_rad, eop->yp_rad, w_itrs);
    }
    if (st < 0) {
        return nadir_adapter_errno(st);
    }
    nadir_mat3_tmul_vec(icrf_to_itrs, w_itrs, w_icrf);
    return 0;
}

int fsw_env_compute(const fsw_env_cfg_t *cfg, const nadir_state_t *s,
                    nadir_env_t *env, const char **model)
{
    const double *r, *v;
    double m[3][3], w_itrs[3], w_icrf[3], wxr[3], tt1, tt2;
    double r_sun[3], r_itrs[3], sun_itrs[3], rs[3];
    double illum = 0.0, flux = 0.0, rho = 0.0, d;
    nadir_env_t e;
    nadir_status_t st;
    const char *dummy;
    int rc;

    if (model == NULL) {
        model = &dummy;
    }
    *model = "";
    if (cfg == NULL || s == NULL || env == NULL) {
        *model = "arguments";
        return -EINVAL;
    }
    r = s->pos[NADIR_FRAME_ICRF].r_m;
    v = s->pos[NADIR_FRAME_ICRF].v_m_s;
    rc = earth_at(s->t, &cfg->eop, m, w_itrs, w_icrf);
    if (rc != 0) {
        *model = "Earth orientation";
        return rc;
    }
    nadir_time_tt_jd(s->t, &tt1, &tt2);
    st = nadir_ephem_sun(tt1, tt2, r_sun, NULL);
    if (st != NADIR_OK) {
        *model = "Sun ephemeris";
        return nadir_adapter_errno(st);
    }
    st = nadir_ephem_shadow(r, r_sun, NULL, &illum);
    if (st == NADIR_OK) {
        st = nadir_ephem_solar_flux(r, r_sun, &flux);
    }
    if (st != NADIR_OK) {
        *model = "shadow/flux";
        return nadir_adapter_errno(st);
    }
    nadir_mat3_mul_vec(m, r, r_itrs);
    nadir_mat3_mul_vec(m, r_sun, sun_itrs);
    st = nadir_atmos_hp_density_itrs(r_itrs, sun_itrs, cfg->atmos_n, &cfg->indices, &rho);
    if (st < 0) {
        *model = "atmosphere";
        return nadir_adapter_errno(st);
    }
    nadir_env_default(&e);
    e.density_kg_m3 = rho;
    nadir_vec3_cross(w_icrf, r, wxr);
    nadir_vec3_axpy(v, -1.0, wxr, e.v_rel_icrf_m_s);
    /* direction from the spacecraft to the Sun */
    nadir_vec3_axpy(r_sun, -1.0, r, rs);
    d = nadir_vec3_norm(rs);
    nadir_vec3_scale(rs, 1.0 / d, e.sun_icrf);
    e.solar_flux_W_m2 = flux;
    e.sun_fraction = illum < 0.0 ? 0.0 : (illum > 1.0 ? 1.0 : illum);
    *env = e;
    return 0;
}

int fsw_frames_sync(const nadir_prop_t *p, const nadir_env_t *env,
                    nadir_state_t *s, fsw_tel_t *tel)
{
    nadir_pos_t *pi = &s->pos[NADIR_FRAME_ICRF];
    nadir_att_t *ai = &s->att[NADIR_FRAME_ICRF];
    double m[3][3], w_itrs[3], w_icrf[3], l[3][3], rb[3][3], rl[3][3], lt[3][3];
    double w_l_icrf[3], w_l_lvlh[3], wrel[3], wdot_l[3], cx[3], r_body[3];
    double inertia[3][3];
    double vn, qv;
    nadir_time_t t = s->t;
    nadir_status_t st;
    int rc;

    memset(tel, 0, sizeof *tel);
    s->valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF);
    st = nadir_time_to_mjd_utc(t, &tel->mjd_utc, NULL);
    if (st < 0) {
        return nadir_adapter_errno(st);
    }
    rc = earth_at(t, &p->cfg.eop, m, w_itrs, w_icrf);
    if (rc != 0) {
        return rc;
    }
    if (nadir_earth_pv_icrf_to_itrs(m, w_itrs, pi->r_m, pi->v_m_s,
                                       s->pos[NADIR_FRAME_GEOC].r_m,
                                       s->pos[NADIR_FRAME_GEOC].v_m_s) != NADIR_OK
        || nadir_geo_itrs_to_geodetic(s->pos[NADIR_FRAME_GEOC].r_m, &tel->lat_rad,
                                      &tel->lon_rad, &tel->h_m) != NADIR_OK
        || nadir_geo_icrf_to_lvlh(pi->r_m, pi->v_m_s, l) != NADIR_OK
        || nadir_geo_lvlh_rate(pi->r_m, pi->v_m_s, pi->a_m_s2, w_l_icrf,
                               w_l_lvlh) != NADIR_OK) {
        return -EDOM;   /* frames of a state the core accepted: not expected */
    }
    /* GEOC: acceleration left zero; attitude relative to the ITRS:
     * R_itrs_body = R_icrf_body M^T, rate w_B - w_E, ITRS coordinates. */
    memset(s->pos[NADIR_FRAME_GEOC].a_m_s2, 0, sizeof s->pos[NADIR_FRAME_GEOC].a_m_s2);
    nadir_quat_to_dcm(ai->q_frame_body, rb);
    nadir_mat3_transpose(m, lt);
    nadir_mat3_mul(rb, lt, rl);
    nadir_quat_from_dcm(rl, s->att[NADIR_FRAME_GEOC].q_frame_body);
    nadir_vec3_axpy(ai->w_rad_s, -1.0, w_icrf, wrel);
    nadir_mat3_mul_vec(m, wrel, s->att[NADIR_FRAME_GEOC].w_rad_s);
    nadir_mat3_mul_vec(m, ai->wdot_rad_s2, s->att[NADIR_FRAME_GEOC].wdot_rad_s2);
    /* LVLH: R_lvlh_body = R_icrf_body L^T; rate of the Body relative to
     * LVLH in LVLH coordinates, L (w_B - w_L); its derivative seen in LVLH,
     * L wdot_B - w_L x w_rel (the LVLH frame's own angular acceleration,
     * zero on a circular orbit, is neglected). */
    nadir_mat3_transpose(l, lt);
    nadir_mat3_mul(rb, lt, rl);
    nadir_quat_from_dcm(rl, s->att[NADIR_FRAME_LVLH].q_frame_body);
    nadir_vec3_axpy(ai->w_rad_s, -1.0, w_l_icrf, wrel);
    nadir_mat3_mul_vec(l, wrel, s->att[NADIR_FRAME_LVLH].w_rad_s);
    nadir_mat3_mul_vec(l, ai->wdot_rad_s2, wdot_l);
    nadir_vec3_cross(w_l_lvlh, s->att[NADIR_FRAME_LVLH].w_rad_s, cx);
    nadir_vec3_axpy(wdot_l, -1.0, cx, s->att[NADIR_FRAME_LVLH].wdot_rad_s2);
    memset(&s->pos[NADIR_FRAME_LVLH], 0, sizeof s->pos[NADIR_FRAME_LVLH]);
    s->valid |= NADIR_FRAME_BIT(NADIR_FRAME_GEOC) | NADIR_FRAME_BIT(NADIR_FRAME_LVLH);

    /* pointing error: the rotation angle of q_lvlh_body */
    {
        const double *q = s->att[NADIR_FRAME_LVLH].q_frame_body;
        qv = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
        tel->pointing_error_rad = 2.0 * atan2(qv, fabs(q[3]));
    }
    /* torques of the environment at this attitude (telemetry only: the
     * propagator evaluates its own at every stage) */
    memcpy(inertia, p->sc.inertia_kg_m2, sizeof inertia);
    nadir_quat_to_body(ai->q_frame_body, pi->r_m, r_body);
    if ((p->cfg.torques & NADIR_TORQUE_GG) != 0) {
        (void)nadir_body_torque_gravity_gradient(p->cfg.gm_m3_s2, r_body, inertia,
                                            tel->torque_gg_body_N_m);
    }
    if (env != NULL && p->sc.n_surfaces > 0) {
        double vb[3], sb[3];
        if ((p->cfg.torques & NADIR_TORQUE_AERO) != 0) {
            nadir_quat_to_body(ai->q_frame_body, env->v_rel_icrf_m_s, vb);
            (void)nadir_body_torque_aero(&p->sc, env->density_kg_m3, vb, NULL,
                                    tel->torque_aero_body_N_m);
        }
        vn = nadir_vec3_norm(env->sun_icrf);
        if ((p->cfg.torques & NADIR_TORQUE_SRP) != 0 && vn > 0.0) {
            nadir_quat_to_body(ai->q_frame_body, env->sun_icrf, sb);
            nadir_vec3_scale(sb, 1.0 / nadir_vec3_norm(sb), sb);
            (void)nadir_body_torque_srp(&p->sc,
                                   env->solar_flux_W_m2 / NADIR_C_M_S * env->sun_fraction,
                                   sb, NULL, tel->torque_srp_body_N_m);
        }
    }
    return 0;
}
