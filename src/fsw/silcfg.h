/*
 * silcfg.h - the software-in-the-loop scenario file (ground side: stdio).
 *
 * A SIL scenario is a `nadir propagate` scenario (docs/scenario.md: the
 * spacecraft, its orbit and attitude, the step) plus keys that start with
 * `sil_`, read only by nadir-fsw, nadir-ctrl and nadir-sil (docs/lcm.md).
 * The `sil_` lines are taken out (left as blank lines, so that messages
 * keep their line numbers) and the rest is parsed by scn_parse, with every
 * check that applies to `nadir propagate`.
 */
#ifndef NADIR_FSW_SILCFG_H
#define NADIR_FSW_SILCFG_H

#include <stdio.h>

#include "nadir/nadir.h"
#include "nadir/atmos.h"
#include "scenario.h"

/** Everything a SIL run is configured with. */
typedef struct {
    scn_t scn;                  /**< the propagate part (plant, step, span) */

    /* initial attitude: when given, q_icrf_body of the scenario is replaced
     * by the LVLH attitude at the epoch turned by this angle about this
     * LVLH axis, and the body rate by the LVLH rate (plus w_body_rad_s of
     * the scenario, read as a rate relative to LVLH, Body axes) */
    int have_init_lvlh;
    double init_lvlh_error_rad;       /**< sil_init_lvlh_error_deg */
    double init_lvlh_axis[3];         /**< sil_init_lvlh_axis (unit) */

    /* the atmosphere of the run (the propagator's, and env_sil.h) */
    nadir_atmos_indices_t indices;    /**< the run's space weather: the scenario's
                                           f107, f107a, ap, each replaced by
                                           sil_f107_sfu, sil_f107a_sfu, sil_ap
                                           when given (= scn.cfg.atmos) */
    double atmos_n;                   /**< sil_atmos_n, Harris-Priester exponent
                                           (= scn.cfg.hp_exponent) */
    double env_period_s;              /**< sil_env_period_s: env refresh, s */

    /* flight module */
    double state_hz;                  /**< sil_state_hz: state publication rate */
    double status_hz;                 /**< sil_status_hz: wheel status rate */
    double health_hz;                 /**< sil_health_hz: health event rate */
    double cmd_timeout_max_s;         /**< sil_cmd_timeout_max_s */

    /* controller (sim/ctrl) */
    double ctrl_bandwidth_rad_s;      /**< sil_ctrl_bandwidth_rad_s */
    double ctrl_damping;              /**< sil_ctrl_damping */
    double ctrl_h_limit_frac;         /**< sil_ctrl_h_limit_frac of J max speed */
    double ctrl_null_gain_s;          /**< sil_ctrl_null_gain_1_s */
    double ctrl_bias_rad_s[NADIR_MAX_WHEELS]; /**< sil_ctrl_bias_rad_s */
    int have_ctrl_bias;
    double ctrl_cmd_timeout_s;        /**< sil_ctrl_cmd_timeout_s */
    int ctrl_friction_ff;             /**< sil_ctrl_friction_ff (0 or 1) */

    /* report (sim/run) */
    double settle_band_rad;           /**< sil_settle_band_deg */
} sil_cfg_t;

/** Longest SIL scenario file, bytes. */
#define SIL_MAX_FILE (256 * 1024)

/**
 * Read and check a SIL scenario.  On error writes one message naming the
 * file, line and key to err and returns a negative errno value: -EINVAL
 * (a bad key, value or file, and whatever scn_parse refuses), -ERANGE (a
 * sil_ value outside its range), what input.h's reader returns (the open,
 * -E2BIG over a limit, -ETIMEDOUT); on success fills c (with the defaults
 * of docs/lcm.md for every sil_ key not given) and returns 0.
 */
int sil_cfg_load(const char *path, sil_cfg_t *c, FILE *err);

/**
 * Initial state of the run: the scenario's ICRF state, or (sil_init_lvlh_*)
 * the LVLH attitude turned by the initial error.  Returns 0, or the core's
 * refusal through nadir_adapter_errno with a message on err.
 */
int sil_cfg_initial_state(const sil_cfg_t *c, const nadir_prop_t *p,
                          nadir_state_t *s, FILE *err);

#endif /* NADIR_FSW_SILCFG_H */
