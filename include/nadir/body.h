/*
 * nadir/body.h - the spacecraft as a rigid body with reaction wheels and
 * flat surfaces, and the torques acting on it (COSMOS §0.2, restated in
 * docs/algorithm.md §1.2; docs/conventions.md §6 and §7).
 *
 * The caller owns every struct.  A nadir_sc_t is checked once by
 * nadir_body_check (or by nadir_prop_init, which calls it) and is then read
 * only.
 */
#ifndef NADIR_BODY_H
#define NADIR_BODY_H

#include <stddef.h>

#include "nadir/config.h"
#include "nadir/envelope.h"
#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One reaction wheel. */
typedef struct {
    double axis_body[3];     /**< unit spin axis a_n, Body */
    double inertia_kg_m2;    /**< spin inertia J_n of the rotor, > 0 */
    double max_torque_N_m;   /**< motor torque limit |tau_m|, > 0 */
    double max_speed_rad_s;  /**< speed limit |Omega| (relative), > 0 */
    double coulomb_N_m;      /**< Coulomb friction, >= 0 */
    double viscous_N_m_s;    /**< viscous friction coefficient, >= 0 */
} nadir_wheel_t;

/** One flat plate for the atmospheric and radiation torques. */
typedef struct {
    double area_m2;          /**< area A_n, >= 0 */
    double normal_body[3];   /**< outward unit normal, Body */
    double cp_body_m[3];     /**< centre of pressure from the centre of mass */
    double cd;               /**< drag coefficient, >= 0 */
    double rho_spec;         /**< specular reflectivity, [0, 1] */
    double rho_diff;         /**< diffuse reflectivity, [0, 1 - rho_spec] */
} nadir_surface_t;

/** The spacecraft. */
typedef struct {
    double mass_kg;                /**< total mass, > 0 */
    /** inertia of the whole spacecraft (body and wheels) about the centre
     *  of mass, Body axes: symmetric positive definite, kg m^2 */
    double inertia_kg_m2[3][3];
    size_t n_wheels;                             /**< 0..NADIR_MAX_WHEELS */
    nadir_wheel_t wheels[NADIR_MAX_WHEELS];
    size_t n_surfaces;                           /**< 0..NADIR_MAX_SURFACES */
    nadir_surface_t surfaces[NADIR_MAX_SURFACES];
} nadir_sc_t;

/** Relative tolerance of the unit-vector, unit-quaternion and symmetry
 *  checks (the norm of a unit vector or quaternion within it of 1). */
#define NADIR_UNIT_TOL 1e-6

/**
 * Check a spacecraft description.
 *
 * Given:   sc  the spacecraft
 * Returns: NADIR_OK;
 *          NADIR_EINVAL  NULL, a non-finite number anywhere in use, mass
 *                        <= 0, an inertia that is not symmetric (to 1e-9 of
 *                        its largest element), not positive definite, or
 *                        breaks the triangle inequality of principal
 *                        moments; a wheel axis that is not a unit vector
 *                        (NADIR_UNIT_TOL), a wheel inertia, torque or speed
 *                        limit <= 0, a negative friction; wheel inertias so
 *                        large that I - sum J a a^T is not positive
 *                        definite; a surface with negative area or cd, a
 *                        normal that is not a unit vector, reflectivities
 *                        outside [0, 1] or summing above 1;
 *          NADIR_ERANGE  a finite value outside the envelope
 *                        (nadir/envelope.h): mass outside [NADIR_MIN_MASS_KG,
 *                        NADIR_MAX_MASS_KG], an inertia element above
 *                        NADIR_MAX_INERTIA_KG_M2 or a moment below
 *                        NADIR_MIN_INERTIA_KG_M2; a wheel inertia outside
 *                        [NADIR_MIN_WHEEL_INERTIA_KG_M2,
 *                        NADIR_MAX_WHEEL_INERTIA_KG_M2], a torque, speed
 *                        limit or friction above its NADIR_MAX_*; a surface
 *                        area, cd or centre-of-pressure component above
 *                        NADIR_MAX_AREA_M2, NADIR_MAX_CD, NADIR_MAX_ARM_M;
 *          NADIR_ELIMIT  more than NADIR_MAX_WHEELS wheels or
 *                        NADIR_MAX_SURFACES surfaces.
 * Notes:   reads only; the first problem found decides the code.
 */
nadir_status_t nadir_body_check(const nadir_sc_t *sc);

/**
 * Gravity-gradient torque, tau_G = 3 mu / r^3 (r-hat x I r-hat).
 *
 * Given:   gm_m3_s2   gravitational parameter mu, m^3/s^2, > 0
 *          r_body_m   position of the spacecraft from the attracting
 *                     centre, Body coordinates, m, |r| > 0
 *          inertia    kg m^2, Body
 * Returned: torque_body_N_m
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, non-finite, gm <= 0, r = 0);
 *          NADIR_ERANGE (gm above NADIR_MAX_GM_M3_S2, |r| outside
 *          [NADIR_MIN_RADIUS_M, NADIR_MAX_RADIUS_M], an inertia element
 *          above NADIR_MAX_INERTIA_KG_M2).
 * Reference: Hughes, Spacecraft Attitude Dynamics (1986), §8.2, eq. (8.2.7);
 *            COSMOS §0.2 (tau_G); docs/conventions.md §7.
 */
nadir_status_t nadir_body_torque_gravity_gradient(double gm_m3_s2,
                                             const double r_body_m[3],
                                             double inertia[3][3],
                                             double torque_body_N_m[3]);

/**
 * Atmospheric force and torque on the surfaces of sc.
 *
 * Given:   sc              surfaces (area, normal, centre of pressure, cd)
 *          density_kg_m3   >= 0
 *          v_rel_body_m_s  velocity of the spacecraft relative to the
 *                          co-rotating atmosphere, Body coordinates
 * Returned: force_body_N (may be NULL), torque_body_N_m
 * Returns: NADIR_OK; NADIR_EINVAL (NULL sc or torque, non-finite input,
 *          negative density, sc invalid counts); NADIR_ERANGE (density
 *          above NADIR_MAX_DENSITY_KG_M3, |v| above NADIR_MAX_SPEED_M_S).
 *          sc is read as checked by nadir_body_check.
 * Notes:   per plate with cos(theta) = n . v-hat > 0:
 *          F = -1/2 rho cd A |v|^2 cos(theta) v-hat, tau = c x F
 *          (docs/conventions.md §7; plates do not shadow each other).
 * Reference: COSMOS §0.2 (tau_A); Montenbruck & Gill, Satellite Orbits
 *          (2000), §3.5, eq. (3.97) for the plate drag law.
 */
nadir_status_t nadir_body_torque_aero(const nadir_sc_t *sc, double density_kg_m3,
                                 const double v_rel_body_m_s[3],
                                 double force_body_N[3],
                                 double torque_body_N_m[3]);

/**
 * Solar-radiation force and torque on the surfaces of sc.
 *
 * Given:   sc            surfaces (area, normal, c.p., rho_spec, rho_diff)
 *          pressure_N_m2 P = Phi / c at the object, times the illuminated
 *                        fraction of the Sun (0 in umbra), >= 0
 *          sun_body      unit vector towards the Sun, Body coordinates
 * Returned: force_body_N (may be NULL), torque_body_N_m
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, non-finite, negative pressure,
 *          sun_body not a unit vector); NADIR_ERANGE (pressure above
 *          NADIR_MAX_SOLAR_FLUX_W_M2 / c).
 * Notes:   per plate with cos(Theta) = n . s > 0:
 *          F = -P A cos(Theta) [(1 - rho_s) s + 2 (rho_s cos(Theta)
 *              + rho_d / 3) n], tau = c x F (docs/conventions.md §7).
 * Reference: COSMOS §0.2 (tau_R); Montenbruck & Gill (2000), §3.4, eq. (3.73);
 *          Wertz, Spacecraft Attitude Determination and Control (1978),
 *          §17.2.
 */
nadir_status_t nadir_body_torque_srp(const nadir_sc_t *sc, double pressure_N_m2,
                                const double sun_body[3],
                                double force_body_N[3],
                                double torque_body_N_m[3]);

/**
 * Total angular momentum H = I w_B + sum J_n Omega_n a_n, Body coordinates.
 *
 * Given:   sc, w_body_rad_s (body rate relative to ICRF, Body),
 *          wheel_speed_rad_s (sc->n_wheels speeds relative to the body)
 * Returned: h_body_N_m_s
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, non-finite, invalid sc counts);
 *          NADIR_ERANGE (|w| above NADIR_MAX_RATE_RAD_S, a wheel speed
 *          above NADIR_MAX_WHEEL_SPEED_RAD_S).
 */
nadir_status_t nadir_body_momentum(const nadir_sc_t *sc,
                                 const double w_body_rad_s[3],
                                 const double wheel_speed_rad_s[],
                                 double h_body_N_m_s[3]);

/**
 * Kinetic energy of body and wheels,
 * T = 1/2 w^T I' w + sum h_n^2 / (2 J_n), I' = I - sum J_n a_n a_n^T,
 * h_n = J_n (Omega_n + a_n . w).
 *
 * Returns: as nadir_body_momentum.
 */
nadir_status_t nadir_body_energy(const nadir_sc_t *sc,
                               const double w_body_rad_s[3],
                               const double wheel_speed_rad_s[],
                               double *energy_J);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_BODY_H */
