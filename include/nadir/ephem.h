/*
 * nadir/ephem.h - on-board Sun and Moon ephemerides, the Moon's orientation,
 * the Earth (and Moon) shadow and the solar flux.
 *
 * Positions are geometric (no light time, no aberration), geocentric, in
 * ICRF axes (GCRS), metres; time is TT as a two-part Julian Date
 * (tt1 + tt2, any split), used in place of TDB (|TDB - TT| < 2 ms, which
 * moves the Moon by < 2 m and the Sun by < 60 m).
 *
 * Accuracy against JPL DE421, maximum position error, measured at 25601
 * epochs 2000-01-01 .. 2035-01-01 (see src/core/ephem_tables.h and
 * tests/test_ephem.c, which asserts it at the reference epochs):
 *   Sun   59.9 km (0.08 arcsec)        Moon   7.5 km (4 arcsec)
 * over 1900..2050 (the accepted range): Sun 103 km, Moon 8.8 km.
 *
 * Cost per evaluation: the Moon is 231 sin/cos pairs (310 ELP/MPP02 terms
 * merged by argument) over 13 argument polynomials; the Sun is 221 sin/cos
 * pairs (469 VSOP87A terms merged by frequency) plus one Moon evaluation.
 * Measured on an x86-64 development machine, gcc -O2, glibc libm:
 *   nadir_ephem_moon 6.9 us (8.3 us with velocity), nadir_ephem_sun_moon
 *   10.8 us (with both velocities), nadir_ephem_moon_orientation 0.3 us,
 *   nadir_ephem_shadow 0.04 us.
 * Against a ~1 us flight step this means: refresh Sun and Moon at a low
 * rate and hold or extrapolate them in between.
 *
 * Holding a position, or extrapolating it with the velocity returned
 * here, for 60 s (measured by tests/test_ephem.c at 360 epochs 2000-2035):
 *   held:                  Moon <= 66.2 km (|v| up to 1.1 km/s),
 *                          Sun  <= 1818 km (|v| ~ 30 km/s)
 *   linearly extrapolated: Moon <= 5.7 m, Sun <= 11.1 m
 * The extrapolation error grows as 1/2 |a| dt^2 (|a| ~ 3e-3 m/s^2 for the
 * Moon, 6e-3 m/s^2 for the Sun): 1.4 m / 2.8 m after 30 s, 23 m / 45 m
 * after 120 s.  Refreshing every 60 s and extrapolating in between adds
 * nothing measurable to the series error; holding does not.
 */
#ifndef NADIR_EPHEM_H
#define NADIR_EPHEM_H

#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Astronomical unit, m (IAU 2012 Resolution B2). */
#define NADIR_EPHEM_AU_M 149597870700.0
/** Solar flux at 1 au, W/m^2 (Kopp & Lean 2011, GRL 38; docs/conventions.md). */
#define NADIR_EPHEM_PHI0_W_M2 1361.0
/** Radius of the Earth's disc in the shadow model: WGS84 a, m (NIMA TR8350.2). */
#define NADIR_EPHEM_R_EARTH_M 6378137.0
/** Nominal solar radius, m (IAU 2015 Resolution B3). */
#define NADIR_EPHEM_R_SUN_M 6.957e8
/** Mean radius of the Moon, m (Archinal et al. 2011, Celest. Mech. 109, 101). */
#define NADIR_EPHEM_R_MOON_M 1737400.0
/** Earth/Moon mass ratio of DE421 (Folkner, Williams, Boggs 2009, IPN PR 42-178). */
#define NADIR_EPHEM_EMRAT 81.3005690699153
/** First accepted epoch: 1900-01-01 0h TT, as a Julian Date. */
#define NADIR_EPHEM_JD_MIN 2415020.5
/** Last accepted epoch: 2050-01-01 0h TT, as a Julian Date. */
#define NADIR_EPHEM_JD_MAX 2469807.5

/**
 * Geocentric position (and velocity) of the Moon.
 *
 * Given:
 *   tt1, tt2     TT as a two-part Julian Date, days (TDB taken as TT)
 * Returned:
 *   r_icrf_m     position of the Moon's centre, ICRF axes, m
 *   v_icrf_m_s   its velocity, m/s; may be NULL when not wanted
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  r_icrf_m NULL, or tt1/tt2 not finite
 *   NADIR_ERANGE  tt1 + tt2 outside [NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX]
 * Notes:
 *   - Truncated ELP/MPP02 with the constants fitted to DE405 (310 of its
 *     35901 terms); mean ecliptic of date -> inertial ecliptic J2000 by
 *     the Laskar P, Q series of ELP/MPP02, then to ICRF with the IAU 2006
 *     obliquity and the frame bias.
 *   - Error against DE421, 2000-2035: <= 7.5 km in position (the full
 *     ELP/MPP02 series: 0.08 km), <= 3.4 cm/s in velocity.  The velocity
 *     is the derivative of the series, less the slow turn of the ecliptic
 *     (< 1e-4 m/s).
 *   - Outputs are written only on success; they must not overlap.
 * Reference:
 *   J. Chapront, G. Francou, Astron. Astrophys. 404, 735-742 (2003);
 *   IERS Conventions (2010), IERS TN 36, ch. 5 (frame bias, eps0).
 */
nadir_status_t nadir_ephem_moon(double tt1, double tt2, double r_icrf_m[3],
                                double v_icrf_m_s[3]);

/**
 * Geocentric position (and velocity) of the Sun.
 *
 * Given:
 *   tt1, tt2     TT as a two-part Julian Date, days (TDB taken as TT)
 * Returned:
 *   r_icrf_m     position of the Sun's centre, ICRF axes, m
 *   v_icrf_m_s   its velocity, m/s; may be NULL when not wanted
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  r_icrf_m NULL, or tt1/tt2 not finite
 *   NADIR_ERANGE  tt1 + tt2 outside [NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX]
 * Notes:
 *   - Sun = -(heliocentric Earth-Moon barycentre, truncated VSOP87A, 469 of
 *     3322 terms) + Moon / (1 + EMRAT); VSOP87's ecliptic is turned to the
 *     equator by the VSOP87 documentation's matrix (FK5 J2000, taken as
 *     ICRF).  Costs one Moon evaluation: call nadir_ephem_sun_moon when
 *     both are wanted.
 *   - Error against DE421, 2000-2035: <= 60 km in position (0.08"; the
 *     full VSOP87A series is 21 km from DE421), <= 2 cm/s in velocity.
 *   - Outputs are written only on success; they must not overlap.
 * Reference:
 *   P. Bretagnon, G. Francou, Astron. Astrophys. 202, 309-315 (1988).
 */
nadir_status_t nadir_ephem_sun(double tt1, double tt2, double r_icrf_m[3],
                               double v_icrf_m_s[3]);

/**
 * Geocentric Sun and Moon from one evaluation of the lunar series.
 *
 * Given:
 *   tt1, tt2        TT as a two-part Julian Date, days
 * Returned:
 *   r_sun_icrf_m    Sun position, ICRF axes, m
 *   v_sun_icrf_m_s  Sun velocity, m/s; may be NULL
 *   r_moon_icrf_m   Moon position, ICRF axes, m
 *   v_moon_icrf_m_s Moon velocity, m/s; may be NULL
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  r_sun_icrf_m or r_moon_icrf_m NULL, or tt1/tt2 not finite
 *   NADIR_ERANGE  tt1 + tt2 outside [NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX]
 * Notes:
 *   Same values as nadir_ephem_sun and nadir_ephem_moon; outputs written
 *   only on success and must not overlap.
 * Reference:
 *   as nadir_ephem_sun and nadir_ephem_moon.
 */
nadir_status_t nadir_ephem_sun_moon(double tt1, double tt2,
                                    double r_sun_icrf_m[3],
                                    double v_sun_icrf_m_s[3],
                                    double r_moon_icrf_m[3],
                                    double v_moon_icrf_m_s[3]);

/**
 * Orientation of the Moon: the IAU/WGCCRE rotation model (the SELC frame,
 * close to the mean-Earth/polar-axis frame) and its angular velocity.
 *
 * Given:
 *   tt1, tt2       TT as a two-part Julian Date, days (TDB taken as TT)
 * Returned:
 *   icrf_to_selc   rotation matrix, v_selc = M v_icrf
 *   w_icrf_rad_s   angular velocity of SELC relative to ICRF, in ICRF
 *                  coordinates, rad/s; may be NULL
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  icrf_to_selc NULL, or tt1/tt2 not finite
 *   NADIR_ERANGE  tt1 + tt2 outside [NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX]
 * Notes:
 *   - M = R3(W) R1(90 deg - delta0) R3(90 deg + alpha0), with alpha0,
 *     delta0, W and the arguments E1..E13 of Archinal et al. (2011),
 *     Table 2 (unchanged in the 2015 report); d counted in TDB ~ TT days.
 *   - The model approximates the mean-Earth/polar-axis frame (Archinal
 *     et al. 2011: to ~150 m on the lunar surface).
 *   - The angular velocity is the exact derivative of the model:
 *     w = alpha0' z + (-delta0') n + W' p, n the node of the lunar equator
 *     on the ICRF equator, p the pole.
 * Reference:
 *   B. A. Archinal et al., Celest. Mech. Dyn. Astr. 109, 101-135 (2011),
 *   Table 2 and the Euler-angle convention of its sec. 2.
 */
nadir_status_t nadir_ephem_moon_orientation(double tt1, double tt2,
                                            double icrf_to_selc[3][3],
                                            double w_icrf_rad_s[3]);

/**
 * Fraction of the solar disc visible from a satellite: the conical
 * shadow of the Earth (umbra and penumbra), optionally with the Moon.
 *
 * Given:
 *   r_icrf_m        satellite position, geocentric, ICRF axes, m
 *   r_sun_icrf_m    Sun position, geocentric, ICRF axes, m
 *   r_moon_icrf_m   Moon position, geocentric, ICRF axes, m; NULL to
 *                   ignore the Moon as an occulter
 * Returned:
 *   illum           illumination fraction in [0, 1]: 1 in full Sun, 0 in
 *                   the umbra
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  r_icrf_m, r_sun_icrf_m or illum NULL, or a non-finite
 *                 component
 *   NADIR_ERANGE  the satellite inside the Earth's sphere (|r| <= R_earth),
 *                 the Sun's or (when given) the Moon's
 * Notes:
 *   - Discs of angular radii asin(R/distance) seen from the satellite;
 *     the hidden fraction is the area of their overlap over the Sun's
 *     (Montenbruck & Gill 2000, sec. 3.4.2).  Earth: sphere of radius
 *     WGS84 a (the oblateness moves the shadow edge by up to ~20 km of
 *     altitude, about 3 s of a LEO pass); no atmosphere.
 *   - With the Moon, the hidden areas of the two bodies are added (and the
 *     result clamped at 0), exact unless the Earth's and the Moon's discs
 *     overlap each other in front of the Sun.
 *   - The Sun position should be geometric (as nadir_ephem_sun gives);
 *     aberration moves the shadow edge by 20" (< 1 s of a LEO pass).
 * Reference:
 *   O. Montenbruck, E. Gill, Satellite Orbits, Springer 2000, sec. 3.4.2.
 */
nadir_status_t nadir_ephem_shadow(const double r_icrf_m[3],
                                  const double r_sun_icrf_m[3],
                                  const double r_moon_icrf_m[3],
                                  double *illum);

/**
 * Solar flux at the satellite's distance from the Sun,
 * PHI0 (1 au / d)^2, not reduced by any shadow.
 *
 * Given:
 *   r_icrf_m        satellite position, geocentric, ICRF axes, m
 *   r_sun_icrf_m    Sun position, geocentric, ICRF axes, m
 * Returned:
 *   flux_W_m2       solar flux, W/m^2
 * Returns:
 *   NADIR_OK      done
 *   NADIR_EINVAL  a pointer NULL or a component not finite
 *   NADIR_ERANGE  the satellite within NADIR_EPHEM_R_SUN_M of the Sun's centre
 * Notes:
 *   Multiply by nadir_ephem_shadow's fraction for the flux that reaches
 *   the satellite.  PHI0 = NADIR_EPHEM_PHI0_W_M2 (docs/conventions.md §10).
 * Reference:
 *   G. Kopp, J. L. Lean, Geophys. Res. Lett. 38, L01706 (2011) (PHI0).
 */
nadir_status_t nadir_ephem_solar_flux(const double r_icrf_m[3],
                                      const double r_sun_icrf_m[3],
                                      double *flux_W_m2);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_EPHEM_H */
