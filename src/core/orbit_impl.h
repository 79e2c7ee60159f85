/*
 * orbit_impl.h - the orbit, private to src/core: the integrator's entry
 * points for prop.c, and what its modules (orbit.c the integrator,
 * orbit_cfg.c, orbit_cache.c, orbit_force.c) share.
 */
#ifndef NADIR_ORBIT_IMPL_H
#define NADIR_ORBIT_IMPL_H

#include "nadir/orbit.h"

#define NADIR_ORBIT_NS_PER_S INT64_C(1000000000)
#define NADIR_ORBIT_GRID_NS ((int64_t)NADIR_ORBIT_CACHE_GRID_S * NADIR_ORBIT_NS_PER_S)

/* Parts of the next cache grid point (orbit_cache.c): the series of the
 * nutation, the Moon and the barycentre, and a last part that assembles
 * them. */
#define NADIR_ORBIT_PRE_Q_PARTS 20
#define NADIR_ORBIT_PRE_MOON_PARTS 28
#define NADIR_ORBIT_PRE_EMB_PARTS 16
#define NADIR_ORBIT_PRE_PARTS (NADIR_ORBIT_PRE_Q_PARTS + NADIR_ORBIT_PRE_MOON_PARTS \
                               + NADIR_ORBIT_PRE_EMB_PARTS + 1)

/* Everything a force evaluation needs during one call. */
typedef struct {
    const nadir_prop_t *p;
    nadir_orbit_memory_t *m;     /* caches; NULL: compute from scratch */
    nadir_gravity_work_t *gw; /* working memory of the gravity field */
    nadir_time_t t0;          /* times are t0 + offset seconds */
    double tt1, tt2, ut1, ut2;
    int need_itrs, need_sun, need_moon;
    nadir_status_t err;       /* first failure inside a force evaluation */
    uint32_t flags;
} nadir_orbit_ctx_t;

/* The environment of the forces at one epoch. */
typedef struct {
    double r[3][3];           /* ICRF -> ITRS */
    double w_icrf[3];         /* Earth rotation vector, ICRF */
    double sun[3], moon[3];   /* geocentric, ICRF */
    double rho;               /* density of the last drag evaluation */
    int have_rho;
} nadir_orbit_force_env_t;

static inline int64_t nadir_orbit_floor_div(int64_t a, int64_t b)
{
    int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) {
        q--;
    }
    return q;
}

static inline void fail(nadir_orbit_ctx_t *c, nadir_status_t st)
{
    if (c->err == NADIR_OK && st < 0) {
        c->err = st;
    }
}

/* ---- between the orbit's modules (orbit_cache.c, orbit_force.c) ---- */

/** Prepare c for evaluations from epoch t0 with the caches of m (NULL:
 *  none); a changed force model invalidates everything m keeps. */
void nadir_orbit_setup(nadir_orbit_ctx_t *c, const nadir_prop_t *p, nadir_orbit_work_t *w,
                       nadir_time_t t0);

/*
 * A step of the propagator is a transaction on the integrator's memory:
 * nadir_orbit_begin before it, nadir_orbit_save before anything of w is
 * changed (the memory, and the field's working memory when `field` says
 * the step will change it; each at most once per step),
 * nadir_orbit_rollback when the step is refused (w as it was before
 * nadir_orbit_begin).  A step that changes nothing of w (most calls at
 * 10 Hz: no integrator step) copies nothing.
 */
#define NADIR_ORBIT_SAVED_MEMORY UINT32_C(0x1)
#define NADIR_ORBIT_SAVED_FIELD  UINT32_C(0x2)
static inline void nadir_orbit_begin(nadir_orbit_work_t *w)
{
    w->saved_parts = 0u;
}
void nadir_orbit_save(nadir_orbit_work_t *w, int field);
void nadir_orbit_rollback(nadir_orbit_work_t *w);

/** Environment at t0 + off: from the caches when c->m is set, else at the
 *  epoch from the models. */
void nadir_orbit_env_at(nadir_orbit_ctx_t *c, double off, nadir_orbit_force_env_t *e);

/** One part of the next cache grid point (none left: nothing). */
void nadir_orbit_pre_advance(nadir_orbit_ctx_t *c, nadir_orbit_memory_t *m);

/** Harris-Priester density at ri (ITRS) with the Sun of e. */
nadir_status_t nadir_orbit_density_at(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e,
                                      const double ri[3], double *rho);

/** The gravity part of the acceleration (ICRF) at r (ri: ITRS). */
nadir_status_t nadir_orbit_accel_gravity(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e,
                                         const double r[3],
                                         const double ri[3], double a[3]);

/** Drag, radiation pressure and third bodies at (r, v), added to a. */
void nadir_orbit_accel_rest(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e, const double r[3],
                            const double v[3],
                            const double ri[3], double a[3]);

/** The whole acceleration at (r, v) in the environment e. */
void nadir_orbit_accel_env(nadir_orbit_ctx_t *c, nadir_orbit_force_env_t *e, const double r[3],
                           const double v[3],
                           double a[3]);

/** The whole acceleration at (t0 + off, r, v). */
void nadir_orbit_accel_at(nadir_orbit_ctx_t *c, double off, const double r[3], const double v[3],
                          double a[3]);

/** Check the orbit part of a configuration (against sc for the mass). */
nadir_status_t nadir_orbit_check_cfg(const nadir_prop_cfg_t *cfg);

/** Signature of the force model (a changed model restarts the history). */
uint32_t nadir_orbit_force_sig(const nadir_prop_cfg_t *cfg);

/**
 * Advance the orbit from (t0, r0, v0) by dt with the Gauss-Jackson
 * integrator: r1, v1, a1 at the end, and the integrator steps it took in
 * *nodes, and in c the context of the call for nadir_orbit_commit.  Inside
 * the step's transaction (nadir_orbit_begin): on an error the caller rolls
 * w back; on success it calls nadir_orbit_commit.
 */
nadir_status_t nadir_orbit_advance(const nadir_prop_t *p, nadir_orbit_work_t *w,
                                   nadir_orbit_ctx_t *c, nadir_time_t t0,
                                   const double r0[3], const double v0[3], double dt,
                                   double r1[3], double v1[3], double a1[3],
                                   uint32_t *nodes, uint32_t *flags);

/**
 * Commit a step that nadir_orbit_advance took (context c) to (t1, r1, v1) in
 * `nodes` integrator steps: the point given out, then the work ahead of
 * the next calls (a part of the next node's evaluation or of the next
 * cache grid point; its errors are kept with the node and reported by the
 * call that uses it).
 */
void nadir_orbit_commit(const nadir_prop_t *p, nadir_orbit_work_t *w, nadir_orbit_ctx_t *c,
                        nadir_time_t t1, const double r1[3], const double v1[3],
                        uint32_t nodes);

/**
 * Start the integrator at (t0, r0, v0) for calls of dt, fill the caches and
 * prepare the next grid point (nadir_prop_start); inside a transaction as
 * nadir_orbit_advance, and complete on success (no commit).
 */
nadir_status_t nadir_orbit_start(const nadir_prop_t *p, nadir_orbit_work_t *w,
                                 nadir_time_t t0, const double r0[3],
                                 const double v0[3], double dt, uint32_t *flags);

/**
 * Forget the next node's evaluation and the environment kept at the nodes
 * (the torque selection changed what they hold); the history stays.
 */
void nadir_orbit_forget_next(nadir_orbit_work_t *w);

/** What the attitude torques need from the environment at one epoch. */
typedef struct {
    double sun_icrf_m[3];      /**< geocentric Sun */
    double w_earth_icrf[3];    /**< Earth rotation vector, ICRF, rad/s */
    double density_kg_m3;      /**< at r (0 when outside the tables' top) */
} nadir_orbit_torque_env_t;

/** Environment at (t, r) from the models, using w's caches (inside a
 *  step's transaction). */
nadir_status_t nadir_orbit_env(const nadir_prop_t *p, nadir_orbit_work_t *w,
                               nadir_time_t t, const double r_icrf_m[3],
                               int want_density, nadir_orbit_torque_env_t *out,
                               uint32_t *flags);

#endif /* NADIR_ORBIT_IMPL_H */
