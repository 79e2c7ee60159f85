/*
 * series_impl.h - the long series of the core (precession-nutation, the
 * Moon, the Earth-Moon barycentre) evaluated a range of terms at a time,
 * so that the orbit integrator can spread the evaluation of its next
 * cache grid point over many calls.  Summing the ranges 0..N in order
 * gives the whole series to the bit, whatever the split.  Private to
 * src/core.
 */
#ifndef NADIR_SERIES_IMPL_H
#define NADIR_SERIES_IMPL_H

#include "nadir/status.h"

/** Terms of X, Y, s (luni-solar, planetary, s + XY/2) and their sums. */
#define NADIR_XYS_TERMS 224
#define NADIR_XYS_ACC 7
/** Terms of the Moon (ELP) and the Earth-Moon barycentre (VSOP87). */
#define NADIR_MOON_TERMS 231
#define NADIR_EMB_TERMS 221
#define NADIR_MOON_ACC 6
#define NADIR_EMB_ACC 6

/** TT Julian centuries from J2000 with the checks of nadir/earth.h. */
nadir_status_t nadir_earth_centuries(double tt1, double tt2, double *t);
/** Add the terms k0..k1-1 of X, Y, s at t (centuries) to acc. */
void nadir_earth_xys_part(double t, int k0, int k1, double acc[NADIR_XYS_ACC]);
/** Model X, Y, s (no dX, dY) from the complete sums. */
void nadir_earth_xys_finish(double t, const double acc[NADIR_XYS_ACC], double *x,
                            double *y, double *s);

/** Days of TT from J2000 with the checks of nadir/ephem.h. */
nadir_status_t nadir_ephem_days(double tt1, double tt2, double *d);
/** Add the Moon's terms k0..k1-1 at d (days) to acc. */
void nadir_ephem_moon_part(double d, int k0, int k1, double acc[NADIR_MOON_ACC]);
/** Geocentric Moon, ICRF, from the complete sums. */
void nadir_ephem_moon_finish(double d, const double acc[NADIR_MOON_ACC], double r_m[3],
                             double v_m_s[3]);
/** Add the barycentre's terms k0..k1-1 at d (days) to acc. */
void nadir_ephem_emb_part(double d, int k0, int k1, double acc[NADIR_EMB_ACC]);
/** Geocentric Sun, ICRF, from the barycentre's sums and the Moon. */
void nadir_ephem_sun_finish(const double acc[NADIR_EMB_ACC], const double rm[3],
                            const double vm[3], double r_m[3], double v_m_s[3]);

#endif /* NADIR_SERIES_IMPL_H */
