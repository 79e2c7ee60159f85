/*
 * gravity_impl.h - the gravity field evaluated a few orders at a time on
 * caller-owned working memory (nadir_gravity_work_t, nadir/state.h), for
 * the orbit integrator.  begin, then run until it returns 1, then finish:
 * the same result, to the bit, as nadir_gravity_accel_field, whatever the
 * split.  Private to src/core.
 */
#ifndef NADIR_GRAVITY_IMPL_H
#define NADIR_GRAVITY_IMPL_H

#include "nadir/gravity.h"
#include "nadir/state.h"

/** Checks of nadir_gravity_accel_field, then the terms of order 0. */
nadir_status_t nadir_gravity_work_begin(nadir_gravity_work_t *g,
                                        const nadir_gravity_model_t *model, int degree,
                                        int order, const double r_itrs_m[3], int want_u);
/** Add up to `orders` further orders; 1 when all orders are in. */
int nadir_gravity_work_run(nadir_gravity_work_t *g, const nadir_gravity_model_t *model,
                           int orders);
/** The acceleration (ITRS) and, if u_m2_s2 is not NULL, the potential. */
void nadir_gravity_work_finish(const nadir_gravity_work_t *g,
                               const nadir_gravity_model_t *model, double a_itrs_m_s2[3],
                               double *u_m2_s2);

#endif /* NADIR_GRAVITY_IMPL_H */
