/*
 * frames.c - synchronisation of a state across frames (nadir/frames.h).
 */
#include "nadir/frames.h"

#include <math.h>
#include <string.h>

#include "body_impl.h"
#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/geo.h"
#include "nadir/vecmath.h"

/* A frame relative to ICRF: origin, rotation and its rates (ICRF axes). */
typedef struct {
    double o[3], ov[3], oa[3];
    double m[3][3];
    double w[3], alpha[3];
} fdef_t;

static void identity(fdef_t *f)
{
    memset(f, 0, sizeof *f);
    f->m[0][0] = f->m[1][1] = f->m[2][2] = 1.0;
}

/* The Earth's rotation matrix and vector at the state's epoch. */
static nadir_status_t earth(const nadir_frames_cfg_t *fc, nadir_time_t t,
                            double r[3][3], double w_icrf[3])
{
    double tt1, tt2, u1, u2, wi[3];
    nadir_status_t st;
    nadir_time_tt_jd(t, &tt1, &tt2);
    st = nadir_time_ut1_jd(t, fc->eop.dut1_s, &u1, &u2, NULL);
    if (st == NADIR_OK) {
        st = nadir_earth_icrf_to_itrs(tt1, tt2, u1, u2, fc->eop.xp_rad, fc->eop.yp_rad,
                                      fc->eop.dx_rad, fc->eop.dy_rad, r);
    }
    if (st == NADIR_OK) {
        st = nadir_earth_omega_itrs(fc->eop.xp_rad, fc->eop.yp_rad, wi);
    }
    if (st == NADIR_OK) {
        nadir_mat3_tmul_vec(r, wi, w_icrf);
    }
    return st;
}

/* The LVLH frame from the object's ICRF position part p. */
static nadir_status_t define_lvlh(const nadir_pos_t *p, fdef_t *l)
{
    double wl[3], r2 = nadir_vec3_dot(p->r_m, p->r_m);
    nadir_status_t st;
    identity(l);
    st = nadir_geo_icrf_to_lvlh(p->r_m, p->v_m_s, l->m);
    if (st == NADIR_OK) {
        st = nadir_geo_lvlh_rate(p->r_m, p->v_m_s, p->a_m_s2, l->w, wl);
    }
    if (st != NADIR_OK) {
        return st;
    }
    memcpy(l->o, p->r_m, sizeof l->o);
    memcpy(l->ov, p->v_m_s, sizeof l->ov);
    memcpy(l->oa, p->a_m_s2, sizeof l->oa);
    nadir_vec3_scale(l->w, -2.0 * nadir_vec3_dot(p->r_m, p->v_m_s) / r2, l->alpha);
    return NADIR_OK;
}

/* Definitions of the frames that do not depend on the object (all but
 * LVLH) at the state's epoch. */
static nadir_status_t define_fixed(const nadir_frames_cfg_t *fc, nadir_time_t t,
                                   fdef_t f[NADIR_FRAME_COUNT])
{
    double tt1, tt2;
    nadir_status_t st;
    int i;
    for (i = 0; i < NADIR_FRAME_COUNT; i++) {
        identity(&f[i]);
    }
    st = earth(fc, t, f[NADIR_FRAME_GEOC].m, f[NADIR_FRAME_GEOC].w);
    if (st != NADIR_OK) {
        return st;
    }
    /* SELC */
    nadir_time_tt_jd(t, &tt1, &tt2);
    {
        fdef_t *s = &f[NADIR_FRAME_SELC];
        double rn;
        st = nadir_ephem_moon(tt1, tt2, s->o, s->ov);
        if (st == NADIR_OK) {
            st = nadir_ephem_moon_orientation(tt1, tt2, s->m, s->w);
        }
        if (st != NADIR_OK) {
            return st;
        }
        /* The Moon's geocentric acceleration: Earth-Moon attraction plus
         * the Sun's tidal term (Montenbruck & Gill 2000, eq. 3.37); the
         * planets add < 1e-8 m/s^2. */
        {
            double sun[3], d[3], dn, sn;
            st = nadir_ephem_sun(tt1, tt2, sun, NULL);
            if (st != NADIR_OK) {
                return st;
            }
            rn = nadir_vec3_norm(s->o);
            nadir_vec3_scale(s->o, -(NADIR_GM_EARTH_M3_S2 + NADIR_GM_MOON_M3_S2)
                                       / (rn * rn * rn), s->oa);
            nadir_vec3_axpy(sun, -1.0, s->o, d);
            dn = nadir_vec3_norm(d);
            sn = nadir_vec3_norm(sun);
            nadir_vec3_axpy(s->oa, NADIR_GM_SUN_M3_S2 / (dn * dn * dn), d, s->oa);
            nadir_vec3_axpy(s->oa, -NADIR_GM_SUN_M3_S2 / (sn * sn * sn), sun, s->oa);
        }
    }
    /* TOPO: the site, co-rotating with the Earth */
    if (fc->have_site) {
        fdef_t *o = &f[NADIR_FRAME_TOPO];
        double site[3], itrs_to_topo[3][3];
        st = nadir_geo_topo_site(fc->site_lat_rad, fc->site_lon_rad, fc->site_h_m, site,
                                 itrs_to_topo);
        if (st != NADIR_OK) {
            return st;
        }
        nadir_mat3_mul(itrs_to_topo, f[NADIR_FRAME_GEOC].m, o->m);
        nadir_mat3_tmul_vec(f[NADIR_FRAME_GEOC].m, site, o->o);
        memcpy(o->w, f[NADIR_FRAME_GEOC].w, sizeof o->w);
        nadir_vec3_cross(o->w, o->o, o->ov);
        nadir_vec3_cross(o->w, o->ov, o->oa);
    }
    return NADIR_OK;
}

/* ICRF parts -> frame f's parts. */
static void to_frame(fdef_t *f, const nadir_pos_t *pi, const nadir_att_t *ai,
                     nadir_pos_t *pf, nadir_att_t *af)
{
    double d[3], w[3], al[3], t[3], t2[3], qf[4], qfc[4], rel[3];
    nadir_mat3_mul_vec(f->m, f->w, w);
    nadir_mat3_mul_vec(f->m, f->alpha, al);
    nadir_vec3_axpy(pi->r_m, -1.0, f->o, d);
    nadir_mat3_mul_vec(f->m, d, pf->r_m);
    nadir_vec3_axpy(pi->v_m_s, -1.0, f->ov, d);
    nadir_mat3_mul_vec(f->m, d, pf->v_m_s);
    nadir_vec3_cross(w, pf->r_m, t);
    nadir_vec3_axpy(pf->v_m_s, -1.0, t, pf->v_m_s);
    nadir_vec3_axpy(pi->a_m_s2, -1.0, f->oa, d);
    nadir_mat3_mul_vec(f->m, d, pf->a_m_s2);
    nadir_vec3_cross(w, pf->v_m_s, t);
    nadir_vec3_axpy(pf->a_m_s2, -2.0, t, pf->a_m_s2);
    nadir_vec3_cross(w, pf->r_m, t);
    nadir_vec3_cross(w, t, t2);
    nadir_vec3_axpy(pf->a_m_s2, -1.0, t2, pf->a_m_s2);
    nadir_vec3_cross(al, pf->r_m, t);
    nadir_vec3_axpy(pf->a_m_s2, -1.0, t, pf->a_m_s2);
    /* attitude */
    nadir_quat_from_dcm(f->m, qf);
    nadir_quat_conj(qf, qfc);
    nadir_quat_mul(qfc, ai->q_frame_body, af->q_frame_body);
    nadir_quat_normalize(af->q_frame_body, af->q_frame_body);
    nadir_vec3_axpy(ai->w_rad_s, -1.0, f->w, rel);
    nadir_mat3_mul_vec(f->m, rel, af->w_rad_s);
    nadir_vec3_axpy(ai->wdot_rad_s2, -1.0, f->alpha, rel);
    nadir_mat3_mul_vec(f->m, rel, af->wdot_rad_s2);
    nadir_vec3_cross(w, af->w_rad_s, t);
    nadir_vec3_axpy(af->wdot_rad_s2, -1.0, t, af->wdot_rad_s2);
}

/* Frame f's parts -> ICRF parts (the inverse of to_frame). */
static void from_frame(fdef_t *f, const nadir_pos_t *pf, const nadir_att_t *af,
                       nadir_pos_t *pi, nadir_att_t *ai)
{
    double w[3], al[3], t[3], t2[3], u[3], qf[4];
    nadir_mat3_mul_vec(f->m, f->w, w);
    nadir_mat3_mul_vec(f->m, f->alpha, al);
    nadir_mat3_tmul_vec(f->m, pf->r_m, u);
    nadir_vec3_axpy(u, 1.0, f->o, pi->r_m);
    nadir_vec3_cross(w, pf->r_m, t);
    nadir_vec3_axpy(pf->v_m_s, 1.0, t, u);
    nadir_mat3_tmul_vec(f->m, u, u);
    nadir_vec3_axpy(u, 1.0, f->ov, pi->v_m_s);
    nadir_vec3_cross(w, pf->v_m_s, t);
    nadir_vec3_axpy(pf->a_m_s2, 2.0, t, u);
    nadir_vec3_cross(w, pf->r_m, t);
    nadir_vec3_cross(w, t, t2);
    nadir_vec3_axpy(u, 1.0, t2, u);
    nadir_vec3_cross(al, pf->r_m, t);
    nadir_vec3_axpy(u, 1.0, t, u);
    nadir_mat3_tmul_vec(f->m, u, u);
    nadir_vec3_axpy(u, 1.0, f->oa, pi->a_m_s2);
    nadir_quat_from_dcm(f->m, qf);
    nadir_quat_mul(qf, af->q_frame_body, ai->q_frame_body);
    nadir_quat_normalize(ai->q_frame_body, ai->q_frame_body);
    nadir_mat3_tmul_vec(f->m, af->w_rad_s, u);
    nadir_vec3_axpy(u, 1.0, f->w, ai->w_rad_s);
    nadir_vec3_cross(w, af->w_rad_s, t);
    nadir_vec3_axpy(af->wdot_rad_s2, 1.0, t, u);
    nadir_mat3_tmul_vec(f->m, u, u);
    nadir_vec3_axpy(u, 1.0, f->alpha, ai->wdot_rad_s2);
}

static int finite_parts(const nadir_pos_t *p, const nadir_att_t *a)
{
    return nadir_body_finite(p->r_m, 3) && nadir_body_finite(p->v_m_s, 3)
           && nadir_body_finite(p->a_m_s2, 3) && nadir_body_finite(a->q_frame_body, 4)
           && nadir_body_finite(a->w_rad_s, 3) && nadir_body_finite(a->wdot_rad_s2, 3);
}

nadir_status_t nadir_frames_sync(const nadir_frames_cfg_t *fc,
                                 nadir_state_t *s, nadir_frame_t from)
{
    fdef_t f[NADIR_FRAME_COUNT];
    nadir_pos_t pi;          /* the ICRF parts, once known */
    nadir_att_t ai;
    nadir_att_t in_att;
    nadir_status_t st;
    int i;
    if (fc == NULL || s == NULL || (unsigned)from >= (unsigned)NADIR_FRAME_COUNT) {
        return NADIR_EINVAL;
    }
    if (!finite_parts(&s->pos[from], &s->att[from])
        || fabs(nadir_quat_norm(s->att[from].q_frame_body) - 1.0) > NADIR_UNIT_TOL) {
        return NADIR_EINVAL;
    }
    if (from == NADIR_FRAME_TOPO && !fc->have_site) {
        return NADIR_EINVAL;
    }
    if (from == NADIR_FRAME_LVLH) {
        const nadir_pos_t *pl = &s->pos[NADIR_FRAME_LVLH];
        if ((s->valid & NADIR_FRAME_BIT(NADIR_FRAME_ICRF)) == 0
            || !finite_parts(&s->pos[NADIR_FRAME_ICRF], &s->att[NADIR_FRAME_ICRF])
            || nadir_vec3_norm(pl->r_m) != 0.0 || nadir_vec3_norm(pl->v_m_s) != 0.0
            || nadir_vec3_norm(pl->a_m_s2) != 0.0) {
            return NADIR_EINVAL;
        }
    }
    if (fc->have_site && (!isfinite(fc->site_lat_rad) || !isfinite(fc->site_lon_rad)
                          || !isfinite(fc->site_h_m))) {
        return NADIR_EINVAL;
    }
    in_att = s->att[from];
    nadir_quat_normalize(in_att.q_frame_body, in_att.q_frame_body);
    st = define_fixed(fc, s->t, f);
    if (st != NADIR_OK) {
        return st;
    }
    /* 1. the ICRF parts */
    if (from == NADIR_FRAME_ICRF || from == NADIR_FRAME_LVLH) {
        pi = s->pos[NADIR_FRAME_ICRF];
        ai = (from == NADIR_FRAME_ICRF) ? in_att : s->att[NADIR_FRAME_ICRF];
    } else {
        from_frame(&f[from], &s->pos[from], &in_att, &pi, &ai);
    }
    if (!(nadir_vec3_norm(pi.r_m) > 0.0)) {
        return NADIR_EINVAL;
    }
    /* 2. the LVLH frame from the object's orbit */
    st = define_lvlh(&pi, &f[NADIR_FRAME_LVLH]);
    if (st != NADIR_OK) {
        return st;
    }
    if (from == NADIR_FRAME_LVLH) {
        nadir_pos_t ignore;
        from_frame(&f[NADIR_FRAME_LVLH], &s->pos[NADIR_FRAME_LVLH], &in_att, &ignore, &ai);
    }
    /* 3. every frame from the ICRF parts, written in place: nothing can
     * fail any more.  The updated frame keeps its parts as given (its
     * quaternion normalised). */
    for (i = 0; i < NADIR_FRAME_COUNT; i++) {     /* bound: NADIR_FRAME_COUNT */
        if (i == (int)from) {
            memcpy(s->att[i].q_frame_body, in_att.q_frame_body, sizeof in_att.q_frame_body);
        } else if (i == NADIR_FRAME_ICRF) {
            s->pos[i] = pi;
            s->att[i] = ai;
        } else if (i != NADIR_FRAME_TOPO || fc->have_site) {
            to_frame(&f[i], &pi, &ai, &s->pos[i], &s->att[i]);
        }
    }
    /* LVLH position is zero by definition (not rounding noise) */
    memset(&s->pos[NADIR_FRAME_LVLH], 0, sizeof s->pos[NADIR_FRAME_LVLH]);
    s->valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF) | NADIR_FRAME_BIT(NADIR_FRAME_GEOC)
               | NADIR_FRAME_BIT(NADIR_FRAME_SELC) | NADIR_FRAME_BIT(NADIR_FRAME_LVLH)
               | (fc->have_site ? NADIR_FRAME_BIT(NADIR_FRAME_TOPO) : 0u);
    return NADIR_OK;
}
