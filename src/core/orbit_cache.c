/*
 * orbit_cache.c - the orbit's slow-varying environment on the hourly grid
 * of TT (NADIR_ORBIT_CACHE_GRID_S): the precession-nutation matrix Q and
 * the Sun and Moon at the grid points, interpolated between them, and the
 * next grid point computed a part per call ahead of its use
 * (orbit_impl.h).
 */
#include "orbit_impl.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/vecmath.h"
#include "series_impl.h"

static void grid_jd(int64_t k, double *j1, double *j2)
{
    nadir_time_t t;
    t.tt_ns = k * NADIR_ORBIT_GRID_NS;
    nadir_time_tt_jd(t, j1, j2);
}

/*
 * The next grid point, a part per call.  While the caches hold the grid
 * points k and k + 1, the orbit prepares k + 2 (the one the next refresh
 * loads) in PRE_PARTS parts of the series (nutation, Moon, barycentre) and
 * a final part that assembles them; the refresh then copies the result.
 * The parts sum the same terms in the same order as a direct evaluation:
 * the values are the same to the bit however the work was spread.  If the
 * refresh comes before the last part (a few long calls per hour), the rest
 * is done then.
 */
#define PRE_Q_PARTS NADIR_ORBIT_PRE_Q_PARTS
#define PRE_MOON_PARTS NADIR_ORBIT_PRE_MOON_PARTS
#define PRE_EMB_PARTS NADIR_ORBIT_PRE_EMB_PARTS
#define PRE_PARTS NADIR_ORBIT_PRE_PARTS
#define PRE_Q_ACC 0
#define PRE_MOON_ACC (PRE_Q_ACC + NADIR_XYS_ACC)
#define PRE_EMB_ACC (PRE_MOON_ACC + NADIR_MOON_ACC)
#if PRE_EMB_ACC + NADIR_EMB_ACC > NADIR_ORBIT_PRE_WORK
#error "NADIR_ORBIT_PRE_WORK (nadir/state.h) is too small"
#endif

/* Range [k0, k1) of part j of n over total terms. */
static void part_range(int j, int n, int total, int *k0, int *k1)
{
    *k0 = (j * total) / n;
    *k1 = ((j + 1) * total) / n;
}

/* One part of the grid point m->pre_k; a failed check abandons it (the
 * refresh then evaluates directly and reports the error). */
static void pre_part(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    int j = (int)m->pre_part, k0, k1, i, q_on, eph;
    double j1, j2, t = 0.0, d = 0.0;
    grid_jd(m->pre_k, &j1, &j2);
    if (j == 0) {
        for (i = 0; i < NADIR_ORBIT_PRE_WORK; i++) {
            m->pre_work[i] = 0.0;
        }
        m->pre_holds = (c->need_itrs ? NADIR_ORBIT_PRE_Q : 0u)
                      | ((c->need_sun || c->need_moon) ? NADIR_ORBIT_PRE_EPHEM : 0u)
                      | (c->need_moon ? NADIR_ORBIT_PRE_MOON : 0u);
    }
    q_on = (m->pre_holds & NADIR_ORBIT_PRE_Q) != 0;
    eph = (m->pre_holds & NADIR_ORBIT_PRE_EPHEM) != 0;
    if ((q_on && nadir_earth_centuries(j1, j2, &t) != NADIR_OK)
        || (eph && nadir_ephem_days(j1, j2, &d) != NADIR_OK)) {
        m->pre_part = 0;            /* abandoned: the refresh evaluates */
        m->pre_holds = 0u;
        return;
    }
    if (j < PRE_Q_PARTS) {
        if (q_on) {
            part_range(j, PRE_Q_PARTS, NADIR_XYS_TERMS, &k0, &k1);
            double *acc = &m->pre_work[PRE_Q_ACC];
            nadir_earth_xys_part(t, k0, k1, acc);
        }
    } else if (j < PRE_Q_PARTS + PRE_MOON_PARTS) {
        if (eph) {
            part_range(j - PRE_Q_PARTS, PRE_MOON_PARTS, NADIR_MOON_TERMS, &k0, &k1);
            double *acc = &m->pre_work[PRE_MOON_ACC];
            nadir_ephem_moon_part(d, k0, k1, acc);
        }
    } else if (j < PRE_PARTS - 1) {
        if (eph) {
            part_range(j - PRE_Q_PARTS - PRE_MOON_PARTS, PRE_EMB_PARTS, NADIR_EMB_TERMS,
                       &k0, &k1);
            double *acc = &m->pre_work[PRE_EMB_ACC];
            nadir_ephem_emb_part(d, k0, k1, acc);
        }
    } else {
        if (q_on) {
            /* as nadir_earth_icrf_to_cirs: X + dX, Y + dY, s */
            double x, y, s;
            nadir_earth_xys_finish(t, &m->pre_work[PRE_Q_ACC], &x, &y, &s);
            if (nadir_earth_cirs_from_xys(x + c->p->cfg.eop.dx_rad, y + c->p->cfg.eop.dy_rad,
                                          s, m->pre_q) != NADIR_OK) {
                m->pre_part = 0;
                m->pre_holds = 0u;
                return;
            }
        }
        if (eph) {
            nadir_ephem_moon_finish(d, &m->pre_work[PRE_MOON_ACC], m->pre_moon,
                                    &m->pre_moon[3]);
            nadir_ephem_sun_finish(&m->pre_work[PRE_EMB_ACC], m->pre_moon, &m->pre_moon[3],
                                   m->pre_sun, &m->pre_sun[3]);
            if ((m->pre_holds & NADIR_ORBIT_PRE_MOON) == 0u) {
                memset(m->pre_moon, 0, sizeof m->pre_moon);
            }
        }
    }
    m->pre_part = (uint32_t)(j + 1);
}

/* The grid point the caches will load next, if they are in use. */
static int pre_target(const nadir_orbit_ctx_t *c, const nadir_orbit_memory_t *m, int64_t *k)
{
    int q_use = c->need_itrs, e_use = c->need_sun || c->need_moon;
    if ((!q_use && !e_use) || (q_use && !m->q_valid) || (e_use && !m->e_valid)
        || (q_use && e_use && m->q_k != m->e_k)) {
        return 0;
    }
    *k = (q_use ? m->q_k : m->e_k) + 2;
    return 1;
}

/* Do one part of the next grid point (none left: nothing). */
void nadir_orbit_pre_advance(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m)
{
    int64_t k;
    if (!pre_target(c, m, &k)) {
        return;
    }
    if (m->pre_k != k) {
        m->pre_k = k;
        m->pre_part = 0;
    }
    if (m->pre_part < PRE_PARTS) {
        pre_part(c, m);
    }
}

/* Complete grid point k now if it is the one in preparation: 1 if its
 * values are ready in m->pre_*. */
static int pre_ready(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m, int64_t k, uint32_t what)
{
    int n;
    if (m->pre_k != k || m->pre_part == 0 || (m->pre_holds & what) != what) {
        return 0;
    }
    for (n = 0; n < PRE_PARTS && m->pre_part < PRE_PARTS && m->pre_k == k; n++) {
        pre_part(c, m);
    }
    return m->pre_k == k && m->pre_part == PRE_PARTS;
}

static void load_q(nadir_orbit_ctx_t *c, int64_t k, double q[3][3])
{
    double j1, j2;
    if (c->m != NULL && pre_ready(c, c->m, k, NADIR_ORBIT_PRE_Q)) {
        memcpy(q, c->m->pre_q, sizeof c->m->pre_q);
        return;
    }
    grid_jd(k, &j1, &j2);
    fail(c, nadir_earth_icrf_to_cirs(j1, j2, c->p->cfg.eop.dx_rad,
                                     c->p->cfg.eop.dy_rad, q));
}

static void load_eph(nadir_orbit_ctx_t *c, int64_t k, double sun[6], double moon[6])
{
    double j1, j2;
    if (c->m != NULL && pre_ready(c, c->m, k,
                                  c->need_moon ? (NADIR_ORBIT_PRE_EPHEM | NADIR_ORBIT_PRE_MOON)
                                               : NADIR_ORBIT_PRE_EPHEM)
        && (c->need_moon || (c->m->pre_holds & NADIR_ORBIT_PRE_MOON) == 0u)) {
        memcpy(sun, c->m->pre_sun, sizeof c->m->pre_sun);
        memcpy(moon, c->m->pre_moon, sizeof c->m->pre_moon);
        return;
    }
    grid_jd(k, &j1, &j2);
    if (c->need_moon) {
        fail(c, nadir_ephem_sun_moon(j1, j2, sun, sun + 3, moon, moon + 3));
    } else {
        fail(c, nadir_ephem_sun(j1, j2, sun, sun + 3));
        memset(moon, 0, 6 * sizeof(double));
    }
}

static void hermite(const double a[6], const double b[6], double s, double span,
                    double out[3])
{
    double s2 = s * s, s3 = s2 * s;
    double h00 = 2.0 * s3 - 3.0 * s2 + 1.0, h10 = (s3 - 2.0 * s2 + s) * span;
    double h01 = -2.0 * s3 + 3.0 * s2, h11 = (s3 - s2) * span;
    int i;
    for (i = 0; i < 3; i++) {
        out[i] = h00 * a[i] + h10 * a[3 + i] + h01 * b[i] + h11 * b[3 + i];
    }
}

/* Environment at t0 + off.  With caches, Q is interpolated linearly and the
 * Sun and Moon by cubic Hermite between grid points NADIR_ORBIT_CACHE_GRID_S
 * apart; without caches (c->m == NULL) all is computed at the epoch. */
void nadir_orbit_env_at(nadir_orbit_ctx_t *c, double off, nadir_orbit_force_env_t *e)
{
    int64_t t_ns = c->t0.tt_ns + (int64_t)floor(off * 1e9 + 0.5);
    int64_t k = nadir_orbit_floor_div(t_ns, NADIR_ORBIT_GRID_NS);
    double s = (double)(t_ns - k * NADIR_ORBIT_GRID_NS) / (double)NADIR_ORBIT_GRID_NS;
    double tt2 = c->tt2 + off / 86400.0, ut2 = c->ut2 + off / 86400.0;
    nadir_orbit_memory_t *m = c->m;
    int i, j;
    if (c->need_itrs) {
        double q[3][3], w[3];
        if (m == NULL) {
            fail(c, nadir_earth_icrf_to_cirs(c->tt1, tt2, c->p->cfg.eop.dx_rad,
                                             c->p->cfg.eop.dy_rad, q));
        } else {
            if (!m->q_valid || m->q_k != k) {
                if (m->q_valid && m->q_k + 1 == k) {
                    memcpy(m->q0, m->q1, sizeof m->q0);
                } else {
                    load_q(c, k, m->q0);
                }
                load_q(c, k + 1, m->q1);
                m->q_k = k;
                m->q_valid = (c->err == NADIR_OK);
            }
            for (i = 0; i < 3; i++) {
                for (j = 0; j < 3; j++) {
                    q[i][j] = (1.0 - s) * m->q0[i][j] + s * m->q1[i][j];
                }
            }
        }
        fail(c, nadir_earth_icrf_to_itrs_q(q, c->tt1, tt2, c->ut1, ut2,
                                           c->p->cfg.eop.xp_rad,
                                           c->p->cfg.eop.yp_rad, e->r));
        fail(c, nadir_earth_omega_itrs(c->p->cfg.eop.xp_rad, c->p->cfg.eop.yp_rad, w));
        nadir_mat3_tmul_vec(e->r, w, e->w_icrf);
    }
    if (c->need_sun || c->need_moon) {
        if (m == NULL) {
            if (c->need_moon) {
                fail(c, nadir_ephem_sun_moon(c->tt1, tt2, e->sun, NULL, e->moon, NULL));
            } else {
                fail(c, nadir_ephem_sun(c->tt1, tt2, e->sun, NULL));
            }
        } else {
            if (!m->e_valid || m->e_k != k) {
                if (m->e_valid && m->e_k + 1 == k) {
                    memcpy(m->sun0, m->sun1, sizeof m->sun0);
                    memcpy(m->moon0, m->moon1, sizeof m->moon0);
                } else {
                    load_eph(c, k, m->sun0, m->moon0);
                }
                load_eph(c, k + 1, m->sun1, m->moon1);
                m->e_k = k;
                m->e_valid = (c->err == NADIR_OK);
            }
            hermite(m->sun0, m->sun1, s, (double)NADIR_ORBIT_CACHE_GRID_S, e->sun);
            hermite(m->moon0, m->moon1, s, (double)NADIR_ORBIT_CACHE_GRID_S, e->moon);
        }
    }
}
