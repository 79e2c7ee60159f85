/*
 * orbit_impl.h - the orbit integrator, private to src/core (used by
 * prop.c).
 */
#ifndef NADIR_ORBIT_IMPL_H
#define NADIR_ORBIT_IMPL_H

#include "nadir/orbit.h"

/** Check the orbit part of a configuration (against sc for the mass). */
nadir_status_t nadir_orbit_check_cfg(const nadir_prop_cfg_t *cfg);

/** Signature of the force model (a changed model restarts the history). */
uint32_t nadir_orbit_force_sig(const nadir_prop_cfg_t *cfg);

/**
 * Advance the orbit from (t0, r0, v0) by dt with the Gauss-Jackson
 * integrator, using and updating mem (a working copy: the caller commits it
 * only when the whole step succeeded).  a1 is the acceleration at the end.
 */
nadir_status_t nadir_orbit_advance(const nadir_prop_t *p,
                                   nadir_orbit_mem_t *mem, nadir_time_t t0,
                                   const double r0[3], const double v0[3],
                                   double dt, double r1[3], double v1[3],
                                   double a1[3], uint32_t *flags);

/**
 * Start the integrator at (t0, r0, v0) for calls of dt, fill the caches and
 * prepare the next grid point (nadir_prop_start).
 */
nadir_status_t nadir_orbit_start(const nadir_prop_t *p, nadir_orbit_mem_t *mem,
                                 nadir_time_t t0, const double r0[3],
                                 const double v0[3], double dt, uint32_t *flags);

/** What the attitude torques need from the environment at one epoch. */
typedef struct {
    double sun_icrf_m[3];      /**< geocentric Sun */
    double w_earth_icrf[3];    /**< Earth rotation vector, ICRF, rad/s */
    double density_kg_m3;      /**< at r (0 when outside the tables' top) */
} nadir_orbit_envpt_t;

/** Environment at (t, r) from the models, using mem's caches. */
nadir_status_t nadir_orbit_env(const nadir_prop_t *p, nadir_orbit_mem_t *mem,
                               nadir_time_t t, const double r_icrf_m[3],
                               int want_density, nadir_orbit_envpt_t *out,
                               uint32_t *flags);

#endif /* NADIR_ORBIT_IMPL_H */
