/*
 * nadir/geo.h - geodesy on the WGS84 ellipsoid and the local frames LVLH and
 * TOPO (docs/conventions.md §4).
 *
 * Geodetic coordinates are (lat_rad, lon_rad, h_m): geodetic latitude,
 * east longitude, height above the WGS84 ellipsoid along its normal.  ITRS
 * positions are Earth-centred Cartesian metres.  Matrices are double[3][3],
 * row-major, acting on column vectors; a matrix named a_to_b gives
 * v_b = M v_a.  Matrix inputs are not const-qualified (see nadir/vecmath.h);
 * no function here writes to an input.
 *
 * Functions that can fail return nadir_status_t and leave every output
 * untouched on failure.  Outputs may not alias inputs unless a function's
 * notes say so.
 */
#ifndef NADIR_GEO_H
#define NADIR_GEO_H

#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** WGS84 semi-major axis, m (NIMA TR8350.2, 3rd ed., 2000, Table 3.1). */
#define NADIR_WGS84_A_M 6378137.0
/** WGS84 flattening (NIMA TR8350.2, 3rd ed., 2000, Table 3.1). */
#define NADIR_WGS84_F (1.0 / 298.257223563)

/** Smallest height accepted by nadir_geo_geodetic_to_itrs, m.  Above it
 *  every point lies more than ~335 km from the centre, outside the
 *  ellipsoid's evolute, so the geodetic coordinates are unique and the
 *  inverse returns them. */
#define NADIR_GEO_H_MIN_M (-6.0e6)
/** Smallest |r| accepted by nadir_geo_itrs_to_geodetic, m (the evolute of
 *  WGS84, where geodetic coordinates stop being unique, lies within 43 km
 *  of the centre). */
#define NADIR_GEO_R_MIN_M 1.0e5
/** Largest |r| (inverse) and largest height (forward) accepted, m. */
#define NADIR_GEO_R_MAX_M 1.0e12

/** Smallest sin of the angle between r and v for which the LVLH frame is
 *  defined (nadir_geo_icrf_to_lvlh, nadir_geo_lvlh_rate).  A relative error
 *  d in v turns the LVLH Y axis by about d / sin(angle). */
#define NADIR_GEO_LVLH_MIN_SIN 1.0e-10

/**
 * Geodetic (WGS84) to ITRS Cartesian position.
 *
 * Given:
 *   lat_rad    geodetic latitude, rad, in [-pi/2, pi/2]
 *   lon_rad    east longitude, rad (any finite value)
 *   h_m        height above the ellipsoid, m, in
 *              [NADIR_GEO_H_MIN_M, NADIR_GEO_R_MAX_M]
 * Returned:
 *   r_itrs_m   ITRS position, m
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  r_itrs_m NULL, or an input NaN/Inf
 *   NADIR_ERANGE  |lat| > pi/2, or h outside the range above
 * Notes:
 *   Exact formula; rounding error a few ulp of |r| (~1 nm at the surface).
 * Reference:
 *   B. Hofmann-Wellenhof, H. Lichtenegger, E. Wasle, GNSS, Springer 2008,
 *   eq. (3.24), with N = a / sqrt(1 - e^2 sin^2 lat).
 */
nadir_status_t nadir_geo_geodetic_to_itrs(double lat_rad, double lon_rad,
                                          double h_m, double r_itrs_m[3]);

/**
 * ITRS Cartesian position to geodetic (WGS84) coordinates, closed form.
 *
 * Given:
 *   r_itrs_m   ITRS position, m, with NADIR_GEO_R_MIN_M <= |r| <=
 *              NADIR_GEO_R_MAX_M
 * Returned:
 *   lat_rad    geodetic latitude, rad, in [-pi/2, pi/2]
 *   lon_rad    east longitude, rad, in (-pi, pi] (0 on the polar axis)
 *   h_m        height above the ellipsoid, m
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a pointer NULL, or r_itrs_m NaN/Inf
 *   NADIR_ERANGE  |r| outside the range above
 * Notes:
 *   Latitude from Vermeille's closed-form solution (no iteration), valid
 *   everywhere outside the evolute; the height from the latitude by the
 *   projection formula, which is insensitive to first order to latitude
 *   errors.  Measured (tests/test_geo.c) against 40-digit reference
 *   points: |dlat| <= 2.3e-16 rad, |dh| <= 1.5e-8 m; round trip with
 *   nadir_geo_geodetic_to_itrs <= 4.1e-8 m for h in [-10 km, 100 000 km]
 *   (a few ulp of |r|), poles and equator included.
 * Reference:
 *   H. Vermeille, "Computing geodetic coordinates from geocentric
 *   coordinates", J. Geodesy 78 (2004) 94-95, eqs. (3)-(9).
 */
nadir_status_t nadir_geo_itrs_to_geodetic(const double r_itrs_m[3],
                                          double *lat_rad, double *lon_rad,
                                          double *h_m);

/**
 * Rotation from ICRF to the LVLH frame of an object at r with velocity v.
 *
 * Given:
 *   r_icrf_m      position, m (ICRF, or any inertial frame)
 *   v_icrf_m_s    velocity, m/s, same frame
 * Returned:
 *   icrf_to_lvlh  v_lvlh = M v_icrf; its rows are the LVLH axes in ICRF:
 *                 row 2 (Z) = -r/|r|, row 1 (Y) = Z x v / |Z x v|,
 *                 row 0 (X) = Y x Z
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a pointer NULL, or an input NaN/Inf
 *   NADIR_ERANGE  |r| = 0, or |r x v| <= NADIR_GEO_LVLH_MIN_SIN |r||v|
 *                 (rectilinear or zero velocity: Y undefined)
 * Notes:
 *   Y = -h/|h| with h = r x v, so X lies in the orbit plane, along v for a
 *   circular orbit.  Proper orthogonal to rounding.
 * Reference:
 *   docs/conventions.md §4 (LVLH); COSMOS §0.1.
 */
nadir_status_t nadir_geo_icrf_to_lvlh(const double r_icrf_m[3],
                                      const double v_icrf_m_s[3],
                                      double icrf_to_lvlh[3][3]);

/**
 * Angular velocity of the LVLH frame relative to ICRF.
 *
 * Given:
 *   r_icrf_m      position, m
 *   v_icrf_m_s    velocity, m/s
 *   a_icrf_m_s2   total acceleration of the object, m/s^2
 * Returned:
 *   w_icrf_rad_s  angular velocity, ICRF coordinates, rad/s
 *   w_lvlh_rad_s  the same vector in LVLH coordinates, rad/s:
 *                 (0, -|h|/r^2, -r (a.h^)/|h|), h = r x v
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a pointer NULL, or an input NaN/Inf
 *   NADIR_ERANGE  as nadir_geo_icrf_to_lvlh, or finite inputs so large
 *                 that the rate overflows (nothing written)
 * Notes:
 *   Exact for any orbit: the in-plane rate |h|/r^2 turns r^ about h^, and
 *   the acceleration normal to the orbit plane, a.h^, turns h^ about r^
 *   at r (a.h^)/|h|.  Only that normal component of a enters, so passing
 *   a = 0 is exact for central gravity and any in-plane force.  With
 *   d/dt icrf_to_lvlh = -S(w_lvlh) icrf_to_lvlh.
 * Reference:
 *   Derived from d(r^)/dt = (v - r^ (r^.v))/r and dh/dt = r x a; cf.
 *   the RSW frame in D. A. Vallado, Fundamentals of Astrodynamics and
 *   Applications, 4th ed. (2013).
 */
nadir_status_t nadir_geo_lvlh_rate(const double r_icrf_m[3],
                                   const double v_icrf_m_s[3],
                                   const double a_icrf_m_s2[3],
                                   double w_icrf_rad_s[3],
                                   double w_lvlh_rad_s[3]);

/**
 * Rotation from ITRS to the TOPO frame of a ground site.
 *
 * Given:
 *   lat_rad       geodetic latitude of the site, rad, in [-pi/2, pi/2]
 *   lon_rad       east longitude of the site, rad (any finite value)
 * Returned:
 *   itrs_to_topo  v_topo = M v_itrs; rows: X east, Y north, Z zenith
 *                 (the WGS84 ellipsoid normal)
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  itrs_to_topo NULL, or an input NaN/Inf
 *   NADIR_ERANGE  |lat| > pi/2
 * Notes:
 *   At a pole east is still defined by the longitude given:
 *   east = (-sin lon, cos lon, 0).  The rotation does not depend on the
 *   height.
 * Reference:
 *   docs/conventions.md §4 (TOPO); B. Hofmann-Wellenhof et al., GNSS,
 *   Springer 2008, eq. (2.35) (local level frame, axes reordered E, N, U).
 */
nadir_status_t nadir_geo_itrs_to_topo(double lat_rad, double lon_rad,
                                      double itrs_to_topo[3][3]);

/**
 * A ground site: its ITRS position and its ITRS-to-TOPO rotation.
 *
 * Given:
 *   lat_rad, lon_rad, h_m   geodetic site coordinates, as
 *                           nadir_geo_geodetic_to_itrs
 * Returned:
 *   r_site_itrs_m   site position, ITRS, m
 *   itrs_to_topo    as nadir_geo_itrs_to_topo
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a pointer NULL, or an input NaN/Inf
 *   NADIR_ERANGE  as nadir_geo_geodetic_to_itrs
 * Notes:
 *   A point r (ITRS) has TOPO coordinates itrs_to_topo (r - r_site).
 * Reference:
 *   As nadir_geo_geodetic_to_itrs and nadir_geo_itrs_to_topo.
 */
nadir_status_t nadir_geo_topo_site(double lat_rad, double lon_rad,
                                   double h_m, double r_site_itrs_m[3],
                                   double itrs_to_topo[3][3]);

/**
 * Compose ICRF -> ITRS (from the Earth-orientation module) with
 * ITRS -> TOPO: icrf_to_topo = itrs_to_topo icrf_to_itrs.
 *
 * Given:
 *   icrf_to_itrs  v_itrs = M v_icrf
 *   itrs_to_topo  v_topo = M v_itrs
 * Returned:
 *   icrf_to_topo  v_topo = M v_icrf (may alias either input)
 * Notes:
 *   Cannot fail; inputs are not checked.
 * Reference:
 *   docs/conventions.md §4.
 */
void nadir_geo_icrf_to_topo(double icrf_to_itrs[3][3],
                            double itrs_to_topo[3][3],
                            double icrf_to_topo[3][3]);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_GEO_H */
