/*
 * scenario.h - the scenario file of `nadir propagate` (ground side: uses
 * stdio).  Format: lines `key = value`, `#` starts a comment, vectors are
 * space-separated numbers, SI units.  Every key, its unit, default and
 * range: docs/scenario.md.  Errors: 0 or a negative errno value
 * (adapter_errno.h).
 */
#ifndef NADIR_SCENARIO_SCENARIO_H
#define NADIR_SCENARIO_SCENARIO_H

#include <stddef.h>
#include <stdio.h>

#include "nadir/nadir.h"

/** Longest accepted line, bytes without its newline (longer lines are an
 *  error). */
#define SCN_MAX_LINE 4096
/** Most lines of a scenario. */
#define SCN_MAX_LINES 65536UL
/** Largest scenario, bytes. */
#define SCN_MAX_BYTES (1024ULL * 1024)

typedef struct {
    double epoch_mjd_utc;
    nadir_time_t t0;
    double duration_s, step_s, output_s;
    long n_steps, output_every;
    nadir_prop_cfg_t cfg;     /* orbit forces, torques, Earth orientation;
                                 cfg.field holds the gravity_file model */
    nadir_sc_t sc;
    double r_icrf_m[3], v_icrf_m_s[3];
    double q_icrf_body[4], w_body_rad_s[3];
    double wheel_speed_rad_s[NADIR_MAX_WHEELS];
    nadir_cmd_t cmd;
    nadir_env_t env;          /* density, sun, flux, fraction from the file
                                 (read only when env_fixed) */
    int env_fixed;            /* 1: the file fixes the attitude environment
                                 for the whole run; 0: the propagator
                                 computes it from its models (env NULL) */
    int have_wheel_torque;
} scn_t;

/**
 * Parse between nmin and n numbers separated by white space from v
 * (strtod must consume each one whole; each finite and normal or zero, see
 * cli_number in input.h).  Returns 0 and the count through got (may be
 * NULL), or -EINVAL with a static reason in *why ("not a finite number",
 * "too large for a double", "too small: ...", "not a number", "no value",
 * ...).
 */
int scn_numbers(const char *v, double *out, size_t nmin, size_t n,
                size_t *got, const char **why);

/** s without leading and trailing white space (trims in place). */
char *scn_trim(char *s);

/**
 * Parse and check a scenario from an open, unread stream (read through its
 * descriptor when it has one: a regular file of at most SCN_MAX_BYTES, a
 * pipe or a fifo, with the limits of input.h; a NUL byte, a line over
 * SCN_MAX_LINE bytes or more than SCN_MAX_LINES lines is an error).  On error writes one
 * message "NAME:LINE: key 'KEY': reason" (or "NAME: reason") to err and
 * returns -EINVAL (whatever the reason: a bad key or value, an input over
 * its limits, a read error, a model that refuses it; the message says
 * which); on success fills s and returns 0.  NAME is also where a
 * relative gravity_file is looked for (its directory; "-" means the
 * current directory).  The checks end with one trial step from the initial
 * state, so that a scenario that passes does not fail on its first step.
 */
int scn_parse(FILE *in, const char *name, scn_t *s, FILE *err);

/**
 * The environment to hand to nadir_prop_step for a step from state st.
 * With s->env_fixed == 0: *env = NULL (the propagator's models).  Else
 * *env = work, filled with the fixed values of the file and, when the
 * aerodynamic torque is on, the velocity relative to the atmosphere
 * co-rotating with the Earth about the CIP (IAU 2006/2000 precession-
 * nutation at the step's epoch, at the rate of the Earth rotation angle).
 * Returns 0, or the core's refusal through nadir_adapter_errno (-ERANGE
 * when the epoch is outside the Earth-orientation range, 1900-2100;
 * scn_parse has checked the run against it).
 */
int scn_env(const scn_t *s, const nadir_state_t *st, nadir_env_t *work,
            const nadir_env_t **env);

#endif /* NADIR_SCENARIO_SCENARIO_H */
