/*
 * env_sil.h - the environment of one propagator step for software-in-the-
 * loop runs, and the frames and torques the flight module publishes.
 *
 * fsw_env_compute is the one place that turns a state into a nadir_env_t
 * (density, velocity relative to the atmosphere, Sun direction, flux,
 * illuminated fraction); when the core offers its own environment, this
 * function is what changes.  Models:
 *   - Earth orientation: IAU 2006/2000A CIO-based ICRF -> ITRS
 *     (nadir/earth.h) with UT1 = UTC and no polar motion (docs/conventions.md §5:
 *     zero when not given);
 *   - Sun: nadir_ephem_sun (VSOP87 + lunar series), geocentric, TDB = TT;
 *   - shadow: conical Earth shadow (nadir_ephem_shadow, Earth only);
 *   - flux: 1361 W/m^2 at 1 au scaled by distance (nadir_ephem_solar_flux);
 *   - density: modified Harris-Priester (nadir/atmos.h) at the ITRS
 *     position, bulge from the Sun's ITRS direction;
 *   - atmosphere co-rotating with the Earth: v_rel = v - w_E x r (ICRF,
 *     w_E the Earth's angular velocity turned into ICRF).
 */
#ifndef NADIR_FSW_ENV_SIL_H
#define NADIR_FSW_ENV_SIL_H

#include "nadir/nadir.h"
#include "nadir/atmos.h"

/** Parameters of the environment. */
typedef struct {
    nadir_atmos_indices_t indices;  /**< space weather */
    double atmos_n;                 /**< Harris-Priester cosine exponent */
} fsw_env_cfg_t;

/**
 * Environment at the epoch and position of s (its ICRF parts).
 * Returns 0, or -1 when a model rejects the input (env untouched); *model
 * then names the model (static string).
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
 * Returns 0, or -1 (nothing set in valid beyond ICRF; tel partly zero).
 */
int fsw_frames_sync(const nadir_prop_t *p, const nadir_env_t *env,
                    nadir_state_t *s, fsw_tel_t *tel);

#endif /* NADIR_FSW_ENV_SIL_H */
