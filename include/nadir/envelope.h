/*
 * nadir/envelope.h - the input envelope: the range of every physical input
 * the library accepts, in one place.
 *
 * Every value a caller gives (spacecraft, configuration, state, commands,
 * environment, step) is checked against these limits before anything is
 * written: nadir_body_check and nadir_prop_init (spacecraft, configuration),
 * nadir_state_init (state and epoch), nadir_prop_step and nadir_prop_start
 * (state, commands, environment, step).  A finite value outside its range
 * gives NADIR_ERANGE, a NaN or an infinity NADIR_EINVAL.  The result of a
 * step is checked against the same limits (NADIR_ERESULT, nadir/status.h):
 * the library never returns NADIR_OK or NADIR_LIMITED with a non-finite
 * or out-of-envelope state.
 *
 * The limits are wide: each is above every spacecraft flown or planned
 * (the reason is beside it), so that they reject only values that are no
 * spacecraft's (a unit mistake, a corrupted message, an attack), and each
 * keeps the arithmetic of a step far from overflow (the products a step
 * forms stay below ~1e40).
 * Epochs: NADIR_TIME_TT_NS_MIN .. NADIR_TIME_TT_NS_MAX (nadir/time.h).
 */
#ifndef NADIR_ENVELOPE_H
#define NADIR_ENVELOPE_H

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the spacecraft (nadir_body_check) ---------------------------------- */

/** Smallest total mass, kg: a chip satellite is a few grams. */
#define NADIR_MIN_MASS_KG 1e-3
/** Largest total mass, kg: 25 times the ISS (4.2e5 kg). */
#define NADIR_MAX_MASS_KG 1e7
/** Smallest principal moment of inertia (each diagonal element of the
 *  inertia), kg m^2: a 1 cm, 5 g chip satellite has ~1e-7. */
#define NADIR_MIN_INERTIA_KG_M2 1e-9
/** Largest element of the inertia, kg m^2: the ISS has ~1.5e8. */
#define NADIR_MAX_INERTIA_KG_M2 1e10
/** Smallest spin inertia of one wheel, kg m^2 (1 / J must stay far from
 *  overflow; a 2 cm, 10 g rotor has ~5e-7). */
#define NADIR_MIN_WHEEL_INERTIA_KG_M2 1e-9
/** Largest spin inertia of one wheel or gyro rotor, kg m^2: an ISS
 *  control-moment gyro rotor has ~5. */
#define NADIR_MAX_WHEEL_INERTIA_KG_M2 1e3
/** Largest motor torque limit of a wheel, and largest wheel torque
 *  command, N m (|command| above the wheel's own limit but within this is
 *  clamped and flagged): an ISS control-moment gyro gives 258 N m. */
#define NADIR_MAX_WHEEL_TORQUE_N_M 1e3
/** Largest wheel speed limit, and largest |wheel speed| of any state,
 *  rad/s: ~95 000 rpm, above the fastest flywheel rotors (~60 000 rpm). */
#define NADIR_MAX_WHEEL_SPEED_RAD_S 1e4
/** Largest Coulomb friction of a wheel, N m (no larger than a torque). */
#define NADIR_MAX_COULOMB_N_M NADIR_MAX_WHEEL_TORQUE_N_M
/** Largest viscous friction coefficient of a wheel, N m s (real wheels:
 *  ~1e-6; the bound keeps the friction torque below ~1e7 N m). */
#define NADIR_MAX_VISCOUS_N_M_S 1e3
/** Largest area of a surface or of the cannonball, m^2: a 316 m square
 *  solar sail (ISS arrays: 2 500 m^2 in all). */
#define NADIR_MAX_AREA_M2 1e5
/** Largest |component| of a centre of pressure from the centre of mass, m
 *  (the ISS spans 109 m). */
#define NADIR_MAX_ARM_M 1e3
/** Largest drag coefficient, surface or cannonball (real: 2 to 4). */
#define NADIR_MAX_CD 10.0
/** Largest radiation-pressure coefficient of the cannonball: 2 is a
 *  perfect mirror at normal incidence. */
#define NADIR_MAX_CR 2.0

/* ---- the configuration (nadir_prop_init) ------------------------------- */

/** Largest central-body GM, m^3/s^2: the Sun's is 1.327e20. */
#define NADIR_MAX_GM_M3_S2 1e21
/** Largest |J_n| of the zonal coefficients: Saturn's J2 is 1.6e-2; the
 *  J_n of a real body are far below 1. */
#define NADIR_MAX_ZONAL_J 1.0

/* ---- the state (nadir_state_init, every step, every result) ------------ */

/** Largest distance from the central body, m: 6.7 times the Earth's Hill
 *  sphere (1.5e9 m); beyond it a geocentric state is no model of anything. */
#define NADIR_MAX_RADIUS_M 1e10
/** Smallest distance from the central body when gravity or the gravity
 *  gradient is on, m: below it the point-mass terms (mu / r^2, mu / r^3)
 *  are no model of any body (the J2 and field models refuse far more:
 *  NADIR_GRAVITY_MIN_R_FRACTION of their radius, nadir/gravity.h). */
#define NADIR_MIN_RADIUS_M 1.0
/** Largest speed, m/s, of the state and of the velocity relative to the
 *  atmosphere: 100 km/s, above any Earth encounter (escape 11.2 km/s,
 *  fastest hyperbolic flybys ~20 km/s, meteors 72 km/s). */
#define NADIR_MAX_SPEED_M_S 1e5
/** Largest body rate, rad/s (~955 rpm): spin-stabilised spacecraft turn at
 *  up to ~100 rpm (10 rad/s); at this rate sub-steps stay below 0.01 rad
 *  for steps up to 0.1 s (NADIR_MAX_SUBSTEPS), longer ones are capped and
 *  flagged. */
#define NADIR_MAX_RATE_RAD_S 100.0

/* ---- commands and environment (every step) ----------------------------- */

/** Largest |component| of the commanded control torque, N m: forty ISS
 *  control-moment gyros, or kilonewton thrusters on 10 m arms. */
#define NADIR_MAX_TORQUE_N_M 1e4
/** Largest atmospheric density, kg/m^3: eight times sea level (1.225); no
 *  spacecraft flies in more. */
#define NADIR_MAX_DENSITY_KG_M3 10.0
/** Largest solar flux, W/m^2: Parker Solar Probe at 0.046 au sees
 *  ~6.4e5. */
#define NADIR_MAX_SOLAR_FLUX_W_M2 1e6

/* ---- the step (nadir_prop_step, nadir_prop_start) ---------------------- */

/** Shortest step, s: the clock's resolution (nadir/time.h). */
#define NADIR_MIN_STEP_S 1e-9
/** Longest step, s: one day (the orbit integrator splits it into its own
 *  steps; the attitude's sub-steps are capped at NADIR_MAX_SUBSTEPS). */
#define NADIR_MAX_STEP_S 86400.0

#ifdef __cplusplus
}
#endif

#endif /* NADIR_ENVELOPE_H */
