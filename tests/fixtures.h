/*
 * fixtures.h - the helpers and fixtures the core's tests share: distances,
 * an epoch from UTC, and a rigid body with a diagonal inertia.  Static, like
 * harness.h; each test includes what it uses.
 */
#ifndef NADIR_TESTS_FIXTURES_H
#define NADIR_TESTS_FIXTURES_H

#include <math.h>
#include <string.h>

#include "nadir/nadir.h"

/* |v| (as nadir_vec3_norm, without the library) */
static inline double fx_norm3(const double v[3])
{
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* |a - b| */
static inline double fx_dist3(const double a[3], const double b[3])
{
    double d[3];
    d[0] = a[0] - b[0];
    d[1] = a[1] - b[1];
    d[2] = a[2] - b[2];
    return fx_norm3(d);
}

/* The epoch of a UTC date (MJD) and second of the day; the tests pass
 * values inside the leap table, where it cannot fail. */
static inline nadir_time_t fx_utc(int32_t mjd, double sec)
{
    nadir_time_t t = {0};
    (void)nadir_time_from_utc(mjd, sec, &t, NULL);
    return t;
}

/* A rigid body of mass_kg with principal inertia (ix, iy, iz), no wheels and
 * no surfaces. */
static inline nadir_sc_t fx_sc_diag(double mass_kg, double ix, double iy, double iz)
{
    nadir_sc_t sc;
    memset(&sc, 0, sizeof sc);
    sc.mass_kg = mass_kg;
    sc.inertia_kg_m2[0][0] = ix;
    sc.inertia_kg_m2[1][1] = iy;
    sc.inertia_kg_m2[2][2] = iz;
    return sc;
}

#endif /* NADIR_TESTS_FIXTURES_H */
