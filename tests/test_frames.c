/*
 * test_frames.c - synchronisation across ICRF, GEOC, SELC, LVLH and TOPO
 * (nadir/frames.h): definitions checked directly (GEOC against the
 * Earth-orientation matrix, LVLH and TOPO against docs/conventions.md §4), rates
 * against finite differences of the frames along a propagated orbit,
 * round trips between every pair of frames, and every error return.
 */
#include <string.h>

#include "fixtures.h"
#include "harness.h"
#include "nadir/nadir.h"
#include "nadir/frames.h"

static nadir_frames_cfg_t fcfg(void)
{
    nadir_frames_cfg_t fc;
    memset(&fc, 0, sizeof fc);
    fc.eop.dut1_s = -0.1234;
    fc.eop.xp_rad = 7.0e-7;
    fc.eop.yp_rad = 1.9e-6;
    fc.have_site = true;
    fc.site_lat_rad = 0.9;       /* 51.6 deg N */
    fc.site_lon_rad = -0.1;
    fc.site_h_m = 120.0;
    return fc;
}

/* A tumbling object in an elliptical orbit, its ICRF parts complete. */
static nadir_state_t make_state(nadir_time_t t)
{
    nadir_state_t s;
    double r[3] = {-2100e3, 5900e3, 2700e3}, v[3] = {-6900.0, -1500.0, 2200.0};
    double q[4] = {0.2, -0.4, 0.1, 0.0}, rn;
    memset(&s, 0, sizeof s);
    q[3] = sqrt(1.0 - 0.04 - 0.16 - 0.01);
    s.t = t;
    memcpy(s.pos[NADIR_FRAME_ICRF].r_m, r, sizeof r);
    memcpy(s.pos[NADIR_FRAME_ICRF].v_m_s, v, sizeof v);
    rn = nadir_vec3_norm(r);
    nadir_vec3_scale(r, -NADIR_GM_EARTH_M3_S2 / (rn * rn * rn), s.pos[NADIR_FRAME_ICRF].a_m_s2);
    memcpy(s.att[NADIR_FRAME_ICRF].q_frame_body, q, sizeof q);
    s.att[NADIR_FRAME_ICRF].w_rad_s[0] = 0.01;
    s.att[NADIR_FRAME_ICRF].w_rad_s[1] = -0.02;
    s.att[NADIR_FRAME_ICRF].w_rad_s[2] = 0.005;
    s.att[NADIR_FRAME_ICRF].wdot_rad_s2[0] = 1e-4;
    s.att[NADIR_FRAME_ICRF].wdot_rad_s2[2] = -2e-4;
    s.valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF);
    return s;
}

static nadir_time_t epoch(void)
{
    return fx_utc(60676, 3600.0 * 7.3);
}

static double vdiff(const double *a, const double *b, int n)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        d += (a[i] - b[i]) * (a[i] - b[i]);
    }
    return sqrt(d);
}

static double vnorm(const double *a, int n)
{
    double z[4] = {0, 0, 0, 0};
    return vdiff(a, z, n);
}

static void test_definitions(void)
{
    nadir_frames_cfg_t fc = fcfg();
    nadir_state_t s = make_state(epoch());
    double r[3][3], tt1, tt2, u1, u2, x[3], wi[3], wx[3], m[3][3];
    CHECK_EQ_INT(nadir_frames_sync(&fc, &s, NADIR_FRAME_ICRF), NADIR_OK);
    CHECK_EQ_INT(s.valid, 0x1F);
    /* GEOC = the IAU 2006/2000A rotation; velocity relative to the Earth */
    nadir_time_tt_jd(s.t, &tt1, &tt2);
    (void)nadir_time_ut1_jd(s.t, fc.eop.dut1_s, &u1, &u2, NULL);
    (void)nadir_earth_icrf_to_itrs(tt1, tt2, u1, u2, fc.eop.xp_rad, fc.eop.yp_rad, 0, 0, r);
    nadir_mat3_mul_vec(r, s.pos[NADIR_FRAME_ICRF].r_m, x);
    CHECK(vdiff(x, s.pos[NADIR_FRAME_GEOC].r_m, 3) <= 1e-8);
    (void)nadir_earth_omega_itrs(fc.eop.xp_rad, fc.eop.yp_rad, wi);
    nadir_mat3_mul_vec(r, s.pos[NADIR_FRAME_ICRF].v_m_s, x);
    nadir_vec3_cross(wi, s.pos[NADIR_FRAME_GEOC].r_m, wx);
    nadir_vec3_axpy(x, -1.0, wx, x);
    CHECK(vdiff(x, s.pos[NADIR_FRAME_GEOC].v_m_s, 3) <= 1e-11);
    /* LVLH: position zero; its Z axis is the nadir in Body axes ... */
    CHECK_NEAR(vnorm(s.pos[NADIR_FRAME_LVLH].r_m, 3), 0.0, 0.0);
    {
        double zl[3] = {0, 0, 1}, zb_from_lvlh[3], nad[3], zb[3];
        nadir_quat_to_body(s.att[NADIR_FRAME_LVLH].q_frame_body, zl, zb_from_lvlh);
        nadir_vec3_scale(s.pos[NADIR_FRAME_ICRF].r_m,
                         -1.0 / nadir_vec3_norm(s.pos[NADIR_FRAME_ICRF].r_m), nad);
        nadir_quat_to_body(s.att[NADIR_FRAME_ICRF].q_frame_body, nad, zb);
        CHECK(vdiff(zb, zb_from_lvlh, 3) <= 1e-14);
    }
    /* ... and a body aligned with LVLH has the identity attitude there. */
    {
        nadir_state_t a = s;
        (void)nadir_geo_icrf_to_lvlh(s.pos[NADIR_FRAME_ICRF].r_m,
                                     s.pos[NADIR_FRAME_ICRF].v_m_s, m);
        nadir_quat_from_dcm(m, a.att[NADIR_FRAME_ICRF].q_frame_body);
        CHECK_EQ_INT(nadir_frames_sync(&fc, &a, NADIR_FRAME_ICRF), NADIR_OK);
        CHECK_NEAR(a.att[NADIR_FRAME_LVLH].q_frame_body[3], 1.0, 1e-15);
    }
    /* TOPO: the object seen from the site, east-north-up */
    {
        double site[3], it[3][3], d[3], want[3];
        (void)nadir_geo_topo_site(fc.site_lat_rad, fc.site_lon_rad, fc.site_h_m, site, it);
        nadir_vec3_axpy(s.pos[NADIR_FRAME_GEOC].r_m, -1.0, site, d);
        nadir_mat3_mul_vec(it, d, want);
        CHECK(vdiff(want, s.pos[NADIR_FRAME_TOPO].r_m, 3) <= 1e-8);
    }
    /* SELC: Moon-centred */
    {
        double moon[3], ms[3][3], w[3], d[3], want[3];
        (void)nadir_ephem_moon(tt1, tt2, moon, NULL);
        (void)nadir_ephem_moon_orientation(tt1, tt2, ms, w);
        nadir_vec3_axpy(s.pos[NADIR_FRAME_ICRF].r_m, -1.0, moon, d);
        nadir_mat3_mul_vec(ms, d, want);
        CHECK(vdiff(want, s.pos[NADIR_FRAME_SELC].r_m, 3) <= 1e-6);
    }
}

/* Rates against finite differences along a propagated orbit: the velocity
 * in each frame is the derivative of its position, the rate of the body
 * relative to each frame that of its attitude. */
static void test_rates(void)
{
    nadir_frames_cfg_t fc = fcfg();
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_prop_t p;
    nadir_state_t s0, sm, sp;
    const double h = 0.5;
    int f;
    memset(&sc, 0, sizeof sc);
    sc.mass_kg = 1.0;
    sc.inertia_kg_m2[0][0] = 1.0;
    sc.inertia_kg_m2[1][1] = 2.0;
    sc.inertia_kg_m2[2][2] = 2.5;
    nadir_prop_cfg_default(&cfg);
    CHECK_EQ_INT(nadir_prop_init(&p, &sc, &cfg), NADIR_OK);
    s0 = make_state(epoch());
    {
        double wb[3];
        nadir_quat_to_body(s0.att[NADIR_FRAME_ICRF].q_frame_body,
                           s0.att[NADIR_FRAME_ICRF].w_rad_s, wb);
        CHECK_EQ_INT(nadir_state_init(&sm, &p, epoch(), s0.pos[NADIR_FRAME_ICRF].r_m,
                                      s0.pos[NADIR_FRAME_ICRF].v_m_s,
                                      s0.att[NADIR_FRAME_ICRF].q_frame_body, wb, NULL),
                     NADIR_OK);
    }
    s0 = sm;
    CHECK(nadir_prop_step(&p, &s0, NULL, NULL, h) >= 0);
    sp = s0;
    CHECK(nadir_prop_step(&p, &sp, NULL, NULL, h) >= 0);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &sm, NADIR_FRAME_ICRF), NADIR_OK);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &s0, NADIR_FRAME_ICRF), NADIR_OK);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &sp, NADIR_FRAME_ICRF), NADIR_OK);
    for (f = 0; f < NADIR_FRAME_COUNT; f++) {
        double dv[3], dq[4], w[3], qc[4];
        int i;
        for (i = 0; i < 3; i++) {
            dv[i] = (sp.pos[f].r_m[i] - sm.pos[f].r_m[i]) / (2.0 * h);
        }
        /* central difference: error ~ h^2 |r'''| / 6 ~ 1e-3 m/s for LEO */
        CHECK(vdiff(dv, s0.pos[f].v_m_s, 3) <= 2e-3);
        for (i = 0; i < 3; i++) {
            dv[i] = (sp.pos[f].v_m_s[i] - sm.pos[f].v_m_s[i]) / (2.0 * h);
        }
        CHECK(vdiff(dv, s0.pos[f].a_m_s2, 3) <= 2e-5 + 1e-6 * vnorm(s0.pos[f].a_m_s2, 3));
        /* q_dot = 1/2 q (x) [w_B, 0], w_B the rate in Body axes; here the
         * rate relative to the frame, in frame axes: w_F = q w_B q* */
        for (i = 0; i < 4; i++) {
            double a = sp.att[f].q_frame_body[i], b = sm.att[f].q_frame_body[i];
            if (nadir_vec3_dot(sp.att[f].q_frame_body, sm.att[f].q_frame_body)
                + sp.att[f].q_frame_body[3] * sm.att[f].q_frame_body[3] < 0.0) {
                b = -b;
            }
            dq[i] = (a - b) / (2.0 * h);
        }
        nadir_quat_conj(s0.att[f].q_frame_body, qc);
        nadir_quat_mul(qc, dq, dq);        /* 1/2 [w_B, 0] */
        nadir_quat_to_source(s0.att[f].q_frame_body, dq, w);
        nadir_vec3_scale(w, 2.0, w);
        CHECK(vdiff(w, s0.att[f].w_rad_s, 3) <= 2e-6);
    }
}

static void clear_all_but(nadir_state_t *s, int keep, int keep_icrf_pos)
{
    int i;
    for (i = 0; i < NADIR_FRAME_COUNT; i++) {
        if (i != keep) {
            if (!(keep_icrf_pos && i == NADIR_FRAME_ICRF)) {
                memset(&s->pos[i], 0, sizeof s->pos[i]);
            }
            memset(&s->att[i], 0, sizeof s->att[i]);
            s->att[i].q_frame_body[3] = 1.0;
        }
    }
}

static void test_round_trips(void)
{
    nadir_frames_cfg_t fc = fcfg();
    nadir_state_t ref = make_state(epoch());
    double worst = 0.0;
    int from, f;
    CHECK_EQ_INT(nadir_frames_sync(&fc, &ref, NADIR_FRAME_ICRF), NADIR_OK);
    for (from = 0; from < NADIR_FRAME_COUNT; from++) {
        nadir_state_t s = ref;
        clear_all_but(&s, from, from == NADIR_FRAME_LVLH);
        s.valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF);
        CHECK_EQ_INT(nadir_frames_sync(&fc, &s, (nadir_frame_t)from), NADIR_OK);
        for (f = 0; f < NADIR_FRAME_COUNT; f++) {
            /* relative to the size of the same quantity in ICRF */
            double e[6];
            e[0] = vdiff(s.pos[f].r_m, ref.pos[f].r_m, 3) / vnorm(ref.pos[0].r_m, 3);
            e[1] = vdiff(s.pos[f].v_m_s, ref.pos[f].v_m_s, 3) / vnorm(ref.pos[0].v_m_s, 3);
            e[2] = vdiff(s.pos[f].a_m_s2, ref.pos[f].a_m_s2, 3) / vnorm(ref.pos[0].a_m_s2, 3);
            e[3] = nadir_quat_angle(s.att[f].q_frame_body, ref.att[f].q_frame_body);
            e[4] = vdiff(s.att[f].w_rad_s, ref.att[f].w_rad_s, 3) / vnorm(ref.att[0].w_rad_s, 3);
            e[5] = vdiff(s.att[f].wdot_rad_s2, ref.att[f].wdot_rad_s2, 3)
                   / vnorm(ref.att[0].wdot_rad_s2, 3);
            {
                int k;
                for (k = 0; k < 6; k++) {
                    if (f == NADIR_FRAME_SELC && k < 3) {
                        /* SELC positions are Moon-centred: 55x the orbit */
                        e[k] /= 60.0;
                    }
                    if (e[k] > worst) {
                        worst = e[k];
                    }
                    if (!(e[k] <= 1e-12)) {
                        printf("round trip from %d, frame %d, part %d: %.3g\n", from, f, k, e[k]);
                    }
                }
            }
        }
    }
    printf("round trips between every pair of frames: worst %.3g relative\n", worst);
    CHECK(worst <= 2.7e-14);     /* three times the measured 8.9e-15 */
}

static void test_errors(void)
{
    nadir_frames_cfg_t fc = fcfg(), nf = fcfg();
    nadir_state_t s = make_state(epoch()), b, s0;
    CHECK_EQ_INT(nadir_frames_sync(NULL, &s, NADIR_FRAME_ICRF), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_frames_sync(&fc, NULL, NADIR_FRAME_ICRF), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &s, (nadir_frame_t)7), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &s, (nadir_frame_t)-1), NADIR_EINVAL);
    s0 = s;
    b = s; b.pos[NADIR_FRAME_ICRF].v_m_s[1] = NAN;
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_ICRF), NADIR_EINVAL);
    b = s; b.att[NADIR_FRAME_ICRF].q_frame_body[3] += 0.01;
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_ICRF), NADIR_EINVAL);
    b = s; memset(b.pos[NADIR_FRAME_ICRF].r_m, 0, sizeof b.pos[0].r_m);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_ICRF), NADIR_EINVAL);
    nf.have_site = false;
    b = s; b.att[NADIR_FRAME_TOPO].q_frame_body[3] = 1.0;
    CHECK_EQ_INT(nadir_frames_sync(&nf, &b, NADIR_FRAME_TOPO), NADIR_EINVAL);
    nf = fcfg(); nf.site_lat_rad = 2.0;
    CHECK_EQ_INT(nadir_frames_sync(&nf, &s, NADIR_FRAME_ICRF), NADIR_ERANGE);
    nf = fcfg(); nf.site_h_m = NAN;
    CHECK_EQ_INT(nadir_frames_sync(&nf, &s, NADIR_FRAME_ICRF), NADIR_EINVAL);
    nf = fcfg(); nf.eop.xp_rad = 1.0;
    CHECK_EQ_INT(nadir_frames_sync(&nf, &s, NADIR_FRAME_ICRF), NADIR_ERANGE);
    /* LVLH as the source: attitude only, with a valid ICRF orbit */
    CHECK_EQ_INT(nadir_frames_sync(&fc, &s, NADIR_FRAME_ICRF), NADIR_OK);
    b = s; b.pos[NADIR_FRAME_LVLH].r_m[0] = 1.0;
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_LVLH), NADIR_EINVAL);
    b = s; b.valid = 0;
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_LVLH), NADIR_EINVAL);
    b = s; memset(b.pos[NADIR_FRAME_ICRF].v_m_s, 0, sizeof b.pos[0].v_m_s);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_ICRF), NADIR_ERANGE);  /* r x v = 0 */
    /* epochs outside the ephemeris */
    b = s0;
    (void)nadir_time_from_utc(120000, 0.0, &b.t, NULL);
    CHECK_EQ_INT(nadir_frames_sync(&fc, &b, NADIR_FRAME_ICRF), NADIR_ERANGE);
    /* untouched on error */
    b = s0; b.att[NADIR_FRAME_ICRF].q_frame_body[3] += 0.01;
    s = b;
    (void)nadir_frames_sync(&fc, &s, NADIR_FRAME_ICRF);
    CHECK(memcmp(&s, &b, sizeof s) == 0);
}

int main(void)
{
    test_definitions();
    test_rates();
    test_round_trips();
    test_errors();
    return HARNESS_DONE();
}
