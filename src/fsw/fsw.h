/*
 * fsw.h - the flight module: propagator (the plant of software-in-the-loop
 * runs), its environment, the wheels behind the wheel interface, and the
 * LCM bridge, stepped in one loop.
 *
 * One loop iteration, at the flight clock t_k = k dt:
 *   1. handle what arrived on the bus (commands are checked and applied by
 *      the bridge), then the watchdog;
 *   2. when due: synchronise GEOC/LVLH and publish the state; in lockstep
 *      wait (wall clock, bounded) for the command that answers it;
 *   3. when due: publish the wheels' status and the health event;
 *   4. the plant: rotor speeds to the wheels, poll the wheels, apply the
 *      torques they give (fsw_wheels_plant_torques) in one propagator step
 *      of dt (the core's own environment; the published one, env,
 *      refreshed every env_period_s, env_sil.h): the
 *      model's motor torques; for bus wheels the net torques from the
 *      momentum they exchanged over the step, so with a bus the step
 *      waits for its end on the wall clock (5.) and polls the wheels again
 *      before the propagator takes it;
 *   5. pacing: none (as fast as possible), or the wall clock (realtime:
 *      absolute deadlines t0 + k dt on CLOCK_MONOTONIC, so no drift
 *      accumulates; the bus is served while waiting, and the wheels of a
 *      bus backend are polled every FSW_BUS_SERVICE_MS meanwhile).
 * Wheel faults: every poll of the wheels compares each wheel's fault bits
 * with those of the previous poll; new bits are a KIND_WHEEL_FAULT event
 * (flags = the new bits, value 0), and each emergency message a bus
 * reports is one too (flags = the bits its code maps to, value = the EMCY
 * error code).  FAULT_WHEEL is set in the next state when any wheel had a
 * fault bit or was FAILED since the previous state.
 * A bus backend (wheels.h) runs in real time (--realtime is implied).
 */
#ifndef NADIR_FSW_FSW_H
#define NADIR_FSW_FSW_H

#include <signal.h>
#include <stdint.h>
#include <stdio.h>

#include <lcm/lcm.h>

#include "bridge.h"
#include "env_sil.h"
#include "silcfg.h"
#include "wheels.h"

/** Polling period of a bus backend's wheels between steps (realtime), ms. */
#define FSW_BUS_SERVICE_MS 10

/** Options of a run (command line). */
typedef struct {
    const char *wheels;        /**< backend spec (wheels.h), "model" */
    const char *log_path;      /**< LCM log to write, or NULL */
    int realtime;              /**< pace to the wall clock */
    int lockstep;              /**< wait for the answer to each state */
    int lockstep_wait_ms;      /**< longest wait for an answer */
    int progress;              /**< progress line on stderr */
    double duration_s;         /**< > 0: replaces the scenario's duration */
    double state_hz;           /**< > 0: replaces sil_state_hz */
    double wheels_wait_s;      /**< bus backend: longest wait for the wheels
                                    to be operational at the start (5 s) */
    int verbose;
} fsw_opts_t;

/** The flight module. */
typedef struct {
    const sil_cfg_t *cfg;
    fsw_opts_t opt;
    nadir_prop_t prop;
    nadir_state_t s;
    nadir_env_t env;
    fsw_env_cfg_t env_cfg;
    int env_ok;
    fsw_wheels_t wheels;
    nadir_bridge_t bridge;
    nadir_wheel_status_t wst[NADIR_MAX_WHEELS];
    double dt_s;
    long k, n_steps;
    long every_state, every_status, every_health, every_env;
    uint64_t now_ns;
    uint32_t wheel_faults_seen[NADIR_MAX_WHEELS]; /**< bits at the last poll */
    int wheel_fault_latch;     /**< a wheel fault since the last state */
    int bus_polled;            /**< bus wheels polled at the end of the last step */
    int32_t faults;
    long lockstep_misses;
    long overruns;             /**< realtime steps that started late */
    double wall_start_s, cpu_start_s;
    double pointing_error_rad;
    volatile sig_atomic_t stop; /**< set (e.g. by a signal) to end early */
} fsw_t;

/** Defaults: model wheels, no log, free-running, no progress. */
void fsw_opts_default(fsw_opts_t *o);

/**
 * Set up the flight module for cfg (kept by pointer: must outlive f) on
 * the bus lcm (NULL: the bridge creates one from url).  Returns 0, or a
 * negative errno value with a message on err: what the wheels, the SIL
 * configuration or the bridge returned, -ERANGE (a duration shorter than
 * one step), the core's refusal of the spacecraft or the initial state
 * through nadir_adapter_errno.  Nothing is left open on a refusal.
 */
int fsw_init(fsw_t *f, const sil_cfg_t *cfg, const fsw_opts_t *o,
             const nadir_bridge_cfg_t *bcfg, lcm_t *lcm, FILE *err);

/** Run every step (or until f->stop).  Returns 0, or the negative errno
 *  value of the failing iteration. */
int fsw_run(fsw_t *f, FILE *err);

/** One loop iteration (see the top).  Returns 1 while steps remain, 0 at
 *  the end, a negative errno value on a failure (message on err): the
 *  bridge's (-EIO: LCM receive), the core's refusal of the step through
 *  nadir_adapter_errno. */
int fsw_iterate(fsw_t *f, FILE *err);

/** Final health event, STOP event, summary line on err; closes the bridge. */
void fsw_finish(fsw_t *f, FILE *err);

#endif /* NADIR_FSW_FSW_H */
