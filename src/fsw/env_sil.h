/*
 * env_sil.h - the environment the flight module publishes, and its frames
 * and torques.
 *
 * The dynamics of a SIL step do not use this file: nadir-fsw steps the
 * propagator with env NULL, so the orbit's forces and the attitude's
 * torques take the core's own environment (nadir/prop.h, "Environment").
 * fsw_env_compute exists because the flight module also publishes that
 * environment (density, illuminated fraction) and the aero and radiation
 * torques it drives, and the core has no call that hands its environment
 * out as a nadir_env_t.  It evaluates the same models with the same
 * configuration as the propagator (fsw_env_cfg_t is filled from the
 * propagator's nadir_prop_cfg_t: space weather, Harris-Priester exponent,
 * Earth-orientation inputs):
 *   - Earth orientation: IAU 2006/2000A CIO-based ICRF -> ITRS
 *     (nadir/earth.h) with the propagator's UT1 - UTC, polar motion and
 *     pole offsets (zero when unknown, docs/conventions.md §5);
 *   - Sun: nadir_ephem_sun (VSOP87 + lunar series), geocentric, TDB = TT;
 *   - shadow: conical Earth shadow (nadir_ephem_shadow, Earth only);
 *   - flux: 1361 W/m^2 at 1 au scaled by distance (nadir_ephem_solar_flux);
 *   - density: modified Harris-Priester (nadir/atmos.h) at the ITRS
 *     position, bulge from the Sun's ITRS direction;
 *   - atmosphere co-rotating with the Earth: v_rel = v - w_E x r (ICRF,
 *     w_E the Earth's angular velocity turned into ICRF).
 * Measured against the core (tests/test_fsw_sil.c, env_vs_core: one
 * orbit of sim/scenarios/sil_default.scn, every 97th step): the aero +
 * radiation angular acceleration of one step with this environment differs
 * from the core's own by at most 3.9e-11 rad/s^2 of 6.7e-7 (6e-5), and by
 * 1.8e-9 when held for sil_env_period_s = 1 s as the telemetry holds it.
 * (Before the dynamics used the core's, the SIL ran its attitude torques on
 * this environment with its own exponent, 6, against the orbit's 4:
 * 1.1e-7 rad/s^2, a fifth of the torque.)
 *
 * Return values (docs/conventions.md, "Errors"): 0, or a negative errno
 * value.
 */
#ifndef NADIR_FSW_ENV_SIL_H
#define NADIR_FSW_ENV_SIL_H

#include "nadir/nadir.h"
#include "nadir/atmos.h"

/** Parameters of the environment. */
typedef struct {
    nadir_atmos_indices_t indices;  /**< space weather */
    double atmos_n;                 /**< Harris-Priester cosine exponent */
    nadir_eop_t eop;                /**< Earth-orientation inputs */
} fsw_env_cfg_t;

/**
 * Environment at the epoch and position of s (its ICRF parts).
 * Returns 0; -EINVAL (NULL cfg, s or env); the refusal of a model through
 * nadir_adapter_errno (env untouched; *model then names the model, a
 * static string).
 */
int fsw_env_compute(const fsw_env_cfg_t *cfg, const nadir_state_t *s,
                    nadir_env_t *env, const char **model);

/** What the flight module publishes beyond the propagator's state. */
typedef struct {
    double mjd_utc;
    double lat_rad, lon_rad, h_m;        /**< geodetic, WGS84 */
    double pointing_error_rad;           /**< angle(q_lvlh_body) */
    double torque_gg_body_N_m[3];
    double torque_aero_body_N_m[3];
    double torque_srp_body_N_m[3];
} fsw_tel_t;

/**
 * Fill the GEOC and LVLH parts of s from its ICRF parts (position,
 * velocity and attitude relative to the ITRS; attitude and rate relative
 * to LVLH) and set their valid bits; compute tel (geodetic coordinates,
 * pointing error, the environmental torques of env at this attitude).
 * Returns 0, or the core's refusal through nadir_adapter_errno (-EDOM
 * for a state whose frames cannot be formed; nothing set in valid beyond
 * ICRF; tel partly zero).
 */
int fsw_frames_sync(const nadir_prop_t *p, const nadir_env_t *env,
                    nadir_state_t *s, fsw_tel_t *tel);

#endif /* NADIR_FSW_ENV_SIL_H */
