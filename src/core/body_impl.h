/*
 * body_impl.h - unchecked forms of the body.h computations, for the hot
 * path of the propagator, which validates its inputs once per step.
 * Private to src/core.
 */
#ifndef NADIR_BODY_IMPL_H
#define NADIR_BODY_IMPL_H

#include <math.h>
#include <stddef.h>

#include "nadir/body.h"

void nadir_body_gg_unchecked(double gm_m3_s2, const double r_body_m[3],
                             double inertia[3][3], double torque[3]);
void nadir_body_aero_unchecked(const nadir_sc_t *sc, double density_kg_m3,
                               const double v_rel_body_m_s[3],
                               double force[3], double torque[3]);
void nadir_body_srp_unchecked(const nadir_sc_t *sc, double pressure_N_m2,
                              const double sun_body[3], double force[3],
                              double torque[3]);
/** Most values nadir_body_finite checks at once (a 3x3 matrix, or the
 *  wheels). */
#define NADIR_BODY_FINITE_MAX (NADIR_MAX_WHEELS > 9 ? NADIR_MAX_WHEELS : 9)

/** 1 if all n values are finite (0 also when n > NADIR_BODY_FINITE_MAX):
 *  the core's one finite-value check, inline for the step's hot path. */
static inline int nadir_body_finite(const double *v, size_t n)
{
    size_t i;
    if (n > NADIR_BODY_FINITE_MAX) {
        return 0;
    }
    for (i = 0; i < n; i++) {               /* bound: n <= NADIR_BODY_FINITE_MAX */
        if (!isfinite(v[i])) {
            return 0;
        }
    }
    return 1;
}

#endif /* NADIR_BODY_IMPL_H */
