/*
 * nadir/earth.h - Earth orientation: ICRF (GCRS axes) to ITRS.
 *
 * The IAU 2006/2000 CIO-based chain of the IERS Conventions (2010), ch. 5:
 *
 *     v_itrs = W^T(t) R3(ERA) Q^T(t) v_icrf        (IERS 2010 eq. 5.1)
 *
 *   Q^T  GCRS -> CIRS: CIP coordinates X, Y (IAU 2006 precession of
 *        Capitaine et al. 2003 / Hilton et al. 2006 in the Fukushima-
 *        Williams form, IAU 2000A nutation of Mathews et al. 2002 with the
 *        IAU 2006 adjustments) and the CIO locator s;
 *   R3(ERA)  CIRS -> TIRS: the Earth rotation angle of UT1;
 *   W^T  TIRS -> ITRS: polar motion xp, yp and the TIO locator s'.
 *
 * Matrices are double[3][3], row-major, acting on column vectors; a matrix
 * named a_to_b gives v_b = M v_a.  Times are two-part Julian Dates as in
 * ERFA/SOFA: JD = d1 + d2, split any way (e.g. 2451545.0 + days since
 * J2000, or whole day + fraction) so that no resolution is lost.  As in
 * nadir/vecmath.h, matrix inputs are not const-qualified (C99 does not
 * convert double (*)[3] to const double (*)[3]); none is written to.
 *
 * Accuracy.  The nutation series is truncated (see nadir_earth_xys).  The
 * ICRF->ITRS matrix agrees with ERFA eraC2t06a (the untruncated IAU
 * 2006/2000A chain), measured as the rotation angle of R_nadir R_erfa^T at
 * 40000 random epochs, to 0.224 mas worst case over 2000-2035 and 0.259 mas
 * over 1900-2100 (0.190 mas at the 250 epochs of tests/test_earth.c).
 * That is about the accuracy of IAU 2000A itself without the IERS
 * celestial pole offsets dX, dY (~0.2-0.3 mas), and far below the effect
 * of omitting UT1-UTC (up to 0.9 s = 13.5 arcsec) or polar motion
 * (~0.5 arcsec), which are zero when not given (docs/conventions.md §5).
 *
 * Cost.  The series have 165 luni-solar + 43 planetary nutation terms and
 * 16 s terms; each term's cos/sin is built by ~3 complex products from a
 * table of cos/sin(k a) of the 14 fundamental arguments (11 sin/cos
 * pairs), not by its own sin/cos.  Measured (x86-64 Xeon, gcc -O2):
 * nadir_earth_icrf_to_itrs ~2.2 us, of which nadir_earth_icrf_to_cirs
 * (the Q part) is all but ~0.07 us; nadir_earth_icrf_to_itrs_q (ERA and
 * polar motion from a cached Q) ~0.07 us.  Holding Q for 60 s costs at
 * most 0.10 mas (Q turns at <= 8.2e-12 rad/s), 600 s at most 1.0 mas.
 * Stack: ~1.9 kB (nadir_earth_icrf_to_itrs, the series evaluation).
 */
#ifndef NADIR_EARTH_H
#define NADIR_EARTH_H

#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Rate of the Earth rotation angle, rad/s of UT1:
 * 2 pi x 1.00273781191135448 / 86400 (IERS Conventions 2010 eq. 5.15).
 */
#define NADIR_EARTH_ERA_RATE_RAD_S 7.292115146706979e-5

/** Largest |TT - J2000| accepted, Julian centuries (epochs 1900-2100). */
#define NADIR_EARTH_MAX_CENTURIES 1.0

/** Largest |TT - UT1| accepted, s (observed -3 s in 1900, ~69 s in 2025). */
#define NADIR_EARTH_MAX_TT_UT1_S 1000.0

/**
 * Largest |xp|, |yp| accepted, rad (1e-5 rad = 2.06 arcsec; the observed
 * pole stays within ~0.6 arcsec).
 */
#define NADIR_EARTH_MAX_POLAR_RAD 1.0e-5

/**
 * Largest |dX|, |dY| accepted, rad (1e-7 rad = 20.6 mas; the IERS
 * celestial pole offsets to IAU 2006/2000A stay below ~1 mas).
 */
#define NADIR_EARTH_MAX_CIP_OFFSET_RAD 1.0e-7

/**
 * Earth rotation angle.
 *
 * Given:
 *   ut1_1, ut1_2  UT1 as a two-part Julian Date, days
 * Returns:
 *   ERA, rad, in [0, 2 pi); its rate is NADIR_EARTH_ERA_RATE_RAD_S.
 * Notes:
 *   Cannot fail; a non-finite input gives a non-finite result.  The whole
 *   days of each part are dropped before the multiplication (they are
 *   whole turns plus the 0.00273781... part), so the angle keeps the
 *   resolution of the inputs.  Agrees with ERFA eraEra00 to 1.4e-14 rad
 *   (2000-2035); both are within 6e-14 rad of the exact value of eq. 5.15.
 * Reference:
 *   IERS Conventions (2010), TN 36, eq. 5.15; Capitaine et al. 2000,
 *   A&A 355, 398.
 */
double nadir_earth_era(double ut1_1, double ut1_2);

/**
 * CIP coordinates X, Y in the GCRS and the CIO locator s, IAU 2006/2000A
 * with a truncated nutation series.
 *
 * Given:
 *   tt1, tt2   TT as a two-part Julian Date, days
 *   dx_rad     celestial pole offset dX (IERS EOP), rad; 0 if unknown
 *   dy_rad     celestial pole offset dY, rad; 0 if unknown
 * Returned:
 *   x, y       CIP X + dX, Y + dY (direction cosines, i.e. rad)
 *   s          CIO locator s, rad
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a NULL pointer or a non-finite input
 *   NADIR_ERANGE  |TT - J2000| > NADIR_EARTH_MAX_CENTURIES, or |dX| or
 *                 |dY| > NADIR_EARTH_MAX_CIP_OFFSET_RAD
 *   On error the outputs are untouched.
 * Notes:
 *   1) Truncation: an IAU 2000A term (MHB2000; IERS 2003 Tables 5.3a/b) is
 *      kept when
 *      its pole displacement max(A_dpsi sin eps0, A_deps) >= 10 uas (t-rates
 *      counted at t = 0.35 cy): 165 of 678 luni-solar and 43 of 687
 *      planetary terms; the s+XY/2 series (Table 5.2d) keeps the 16 of 66
 *      terms >= 1 uas (t^k counted at t = 0.35 cy).  Worst error against
 *      ERFA eraXys06a at 40000 random epochs: X 0.220 mas, Y 0.214 mas,
 *      s 5.4 uas over 2000-2035; X 0.251 mas, Y 0.209 mas, s 14 uas over
 *      1900-2100.
 *   2) The fundamental arguments are those of IERS 2010 eqs. 5.43-5.44 for
 *      both series (MHB2000 used slightly different ones for the planetary
 *      terms: < 0.1 uas).
 *   3) dX, dY are added to the model X, Y (IERS 2010 sect. 5.5.4); s is
 *      computed from the model X, Y (the difference is < 1e-12 rad).
 *   4) x, y, s may not alias one another.
 * Reference:
 *   IERS Conventions (2010), TN 36, sect. 5.5.4, 5.6.3, 5.6.4, Table 5.2d,
 *   eqs. 5.43-5.44; IERS Conventions (2003), TN 32, Tables 5.3a, 5.3b
 *   (IAU 2000A); Hilton et al. 2006, Celest. Mech. Dyn. Astr. 94, 351
 *   (P03 angles); Mathews, Herring & Buffett 2002, JGR 107
 *   (B4) 2068; Capitaine & Wallace 2006, A&A 450, 855; Wallace &
 *   Capitaine 2006, A&A 459, 981 (eq. 5, IAU 2006 nutation adjustments).
 */
nadir_status_t nadir_earth_xys(double tt1, double tt2, double dx_rad,
                               double dy_rad, double *x, double *y,
                               double *s);

/**
 * Celestial-to-intermediate matrix Q^T (GCRS -> CIRS) from X, Y, s.
 *
 * Given:
 *   x, y   CIP coordinates in the GCRS (direction cosines)
 *   s      CIO locator, rad
 * Returned:
 *   icrf_to_cirs  Q^T = R3(-s) M^T(X, Y), v_cirs = Q^T v_icrf.  Its third
 *                 row is the CIP unit vector (X, Y, sqrt(1 - X^2 - Y^2)).
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  NULL output or a non-finite input
 *   NADIR_ERANGE  |x| or |y| > 0.05 (far beyond any epoch 1900-2100, where
 *                 they stay below 0.01), or |s| > 1e-6 rad
 *   On error the output is untouched.
 * Notes:
 *   Exact (orthonormal to rounding) for any X^2 + Y^2 < 1.
 * Reference:
 *   IERS Conventions (2010), TN 36, eq. 5.10.
 */
nadir_status_t nadir_earth_cirs_from_xys(double x, double y, double s,
                                         double icrf_to_cirs[3][3]);

/**
 * Precession-nutation matrix Q^T (GCRS -> CIRS) at a TT epoch: the
 * composition of nadir_earth_xys and nadir_earth_cirs_from_xys.
 *
 * Given:
 *   tt1, tt2        TT as a two-part Julian Date, days
 *   dx_rad, dy_rad  celestial pole offsets dX, dY, rad; 0 if unknown
 * Returned:
 *   icrf_to_cirs    v_cirs = Q^T v_icrf
 * Returns:
 *   NADIR_OK, NADIR_EINVAL, NADIR_ERANGE as nadir_earth_xys; on error the
 *   output is untouched.
 * Notes:
 *   This is the costly part of the chain (208 nutation + 16 s terms).  Q
 *   turns at <= 8.2e-12 rad/s (2000-2035), so a value held for 60 s is in
 *   error by <= 0.10 mas; see nadir_earth_icrf_to_itrs_q.
 * Reference:
 *   IERS Conventions (2010), TN 36, eq. 5.10.
 */
nadir_status_t nadir_earth_icrf_to_cirs(double tt1, double tt2,
                                        double dx_rad, double dy_rad,
                                        double icrf_to_cirs[3][3]);

/**
 * Polar-motion matrix W^T (TIRS -> ITRS).
 *
 * Given:
 *   tt1, tt2        TT as a two-part Julian Date, days (for s')
 *   xp_rad, yp_rad  pole coordinates (IERS EOP), rad
 * Returned:
 *   tirs_to_itrs    W^T = R1(-yp) R2(-xp) R3(s'), v_itrs = W^T v_tirs;
 *                   s' = -47 uas x t (t in Julian centuries of TT).
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  NULL output or a non-finite input
 *   NADIR_ERANGE  |TT - J2000| > NADIR_EARTH_MAX_CENTURIES, or |xp| or
 *                 |yp| > NADIR_EARTH_MAX_POLAR_RAD
 *   On error the output is untouched.
 * Reference:
 *   IERS Conventions (2010), TN 36, eqs. 5.3 and 5.13.
 */
nadir_status_t nadir_earth_tirs_to_itrs(double tt1, double tt2,
                                        double xp_rad, double yp_rad,
                                        double tirs_to_itrs[3][3]);

/**
 * ICRF -> ITRS from a given (cached) Q^T: the Earth-rotation and
 * polar-motion part of the chain only.
 *
 * Given:
 *   icrf_to_cirs    Q^T from nadir_earth_icrf_to_cirs (at the same or a
 *                   nearby TT)
 *   tt1, tt2        TT as a two-part Julian Date, days (for s')
 *   ut1_1, ut1_2    UT1 as a two-part Julian Date, days
 *   xp_rad, yp_rad  pole coordinates, rad
 * Returned:
 *   icrf_to_itrs    W^T R3(ERA) Q^T, v_itrs = M v_icrf
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a NULL pointer or a non-finite input (any element of
 *                 icrf_to_cirs included)
 *   NADIR_ERANGE  |TT - J2000| > NADIR_EARTH_MAX_CENTURIES,
 *                 |TT - UT1| > NADIR_EARTH_MAX_TT_UT1_S, or |xp| or |yp| >
 *                 NADIR_EARTH_MAX_POLAR_RAD
 *   On error the output is untouched.
 * Notes:
 *   1) A Q^T computed dt seconds away from TT adds an error of at most
 *      8.2e-12 rad/s x |dt| (0.10 mas for 60 s, 1.0 mas for 600 s).
 *   2) icrf_to_itrs may alias icrf_to_cirs.
 *   3) Q^T is not checked for orthonormality.
 * Reference:
 *   IERS Conventions (2010), TN 36, eq. 5.1.
 */
nadir_status_t nadir_earth_icrf_to_itrs_q(double icrf_to_cirs[3][3],
                                          double tt1, double tt2,
                                          double ut1_1, double ut1_2,
                                          double xp_rad, double yp_rad,
                                          double icrf_to_itrs[3][3]);

/**
 * ICRF (GCRS axes) -> ITRS rotation matrix, IAU 2006/2000A CIO-based.
 *
 * Given:
 *   tt1, tt2        TT as a two-part Julian Date, days
 *   ut1_1, ut1_2    UT1 as a two-part Julian Date, days
 *   xp_rad, yp_rad  pole coordinates, rad (0 if unknown: ~15 m error)
 *   dx_rad, dy_rad  celestial pole offsets dX, dY, rad (0 if unknown)
 * Returned:
 *   icrf_to_itrs    v_itrs = M v_icrf
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  NULL output or a non-finite input
 *   NADIR_ERANGE  |TT - J2000| > NADIR_EARTH_MAX_CENTURIES,
 *                 |TT - UT1| > NADIR_EARTH_MAX_TT_UT1_S, |xp| or |yp| >
 *                 NADIR_EARTH_MAX_POLAR_RAD, |dX| or |dY| >
 *                 NADIR_EARTH_MAX_CIP_OFFSET_RAD
 *   On error the output is untouched.
 * Notes:
 *   Agrees with ERFA eraC2t06a to 0.224 mas worst case over 2000-2035,
 *   0.259 mas over 1900-2100 (see the file comment); with dX, dY it
 *   matches eraC2ixys(X+dX, Y+dY, s) followed by eraC2tcio likewise.
 *   Costs ~2.2 us, nearly all in Q: see nadir_earth_icrf_to_itrs_q.
 * Reference:
 *   IERS Conventions (2010), TN 36, ch. 5, eq. 5.1.
 */
nadir_status_t nadir_earth_icrf_to_itrs(double tt1, double tt2,
                                        double ut1_1, double ut1_2,
                                        double xp_rad, double yp_rad,
                                        double dx_rad, double dy_rad,
                                        double icrf_to_itrs[3][3]);

/**
 * Angular velocity of the ITRS relative to the GCRS, in ITRS axes.
 *
 * Given:
 *   xp_rad, yp_rad  pole coordinates, rad
 * Returned:
 *   w_itrs_rad_s    NADIR_EARTH_ERA_RATE_RAD_S times the CIP unit vector
 *                   in the ITRS, W^T e_z = (sin xp, -sin yp cos xp,
 *                   cos yp cos xp), rad/s
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  NULL output or a non-finite input
 *   NADIR_ERANGE  |xp| or |yp| > NADIR_EARTH_MAX_POLAR_RAD
 *   On error the output is untouched.
 * Notes:
 *   Neglected: the turning of the CIP and CIO in the GCRS (precession-
 *   nutation, <= 8.2e-12 rad/s), the rate of polar motion (~1e-13 rad/s)
 *   and of s' (~1e-17 rad/s), and UT1 rate variations (LOD, ~1e-12
 *   relative).  The rate is per second of UT1; per SI second of TT the
 *   difference is ~1e-12 relative.  Velocity error at 7000 km: < 1e-4 m/s.
 * Reference:
 *   IERS Conventions (2010), TN 36, eq. 5.15; Petit & Luzum 2010 sect. 5.4.
 */
nadir_status_t nadir_earth_omega_itrs(double xp_rad, double yp_rad,
                                      double w_itrs_rad_s[3]);

/**
 * Position and velocity from ICRF (GCRS axes, geocentric) to ITRS:
 *   r_itrs = R r_icrf,  v_itrs = R v_icrf - w x r_itrs.
 *
 * Given:
 *   icrf_to_itrs  R, e.g. from nadir_earth_icrf_to_itrs
 *   w_itrs_rad_s  Earth angular velocity in ITRS (nadir_earth_omega_itrs)
 *   r_icrf_m      position, m
 *   v_icrf_m_s    velocity, m/s
 * Returned:
 *   r_itrs_m      position, m
 *   v_itrs_m_s    velocity relative to the rotating ITRS, m/s
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a NULL pointer or a non-finite input element
 *   NADIR_ERANGE  finite inputs so large that a result overflows (nothing
 *                 written)
 *   On error the outputs are untouched.
 * Notes:
 *   Outputs may alias inputs.  R is not checked for orthonormality.
 * Reference:
 *   Vallado, Fundamentals of Astrodynamics and Applications, 4th ed.
 *   (2013), sect. 3.7 (transport theorem).
 */
nadir_status_t nadir_earth_pv_icrf_to_itrs(double icrf_to_itrs[3][3],
                                           const double w_itrs_rad_s[3],
                                           const double r_icrf_m[3],
                                           const double v_icrf_m_s[3],
                                           double r_itrs_m[3],
                                           double v_itrs_m_s[3]);

/**
 * Position and velocity from ITRS to ICRF (GCRS axes), the inverse of
 * nadir_earth_pv_icrf_to_itrs:
 *   r_icrf = R^T r_itrs,  v_icrf = R^T (v_itrs + w x r_itrs).
 *
 * Given:
 *   icrf_to_itrs  R, e.g. from nadir_earth_icrf_to_itrs
 *   w_itrs_rad_s  Earth angular velocity in ITRS (nadir_earth_omega_itrs)
 *   r_itrs_m      position, m
 *   v_itrs_m_s    velocity relative to the ITRS, m/s
 * Returned:
 *   r_icrf_m      position, m
 *   v_icrf_m_s    velocity, m/s
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a NULL pointer or a non-finite input element
 *   NADIR_ERANGE  finite inputs so large that a result overflows (nothing
 *                 written)
 *   On error the outputs are untouched.
 * Notes:
 *   Outputs may alias inputs.  R is not checked for orthonormality.
 * Reference:
 *   As nadir_earth_pv_icrf_to_itrs.
 */
nadir_status_t nadir_earth_pv_itrs_to_icrf(double icrf_to_itrs[3][3],
                                           const double w_itrs_rad_s[3],
                                           const double r_itrs_m[3],
                                           const double v_itrs_m_s[3],
                                           double r_icrf_m[3],
                                           double v_icrf_m_s[3]);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_EARTH_H */
