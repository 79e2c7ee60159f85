/*
 * wheels.h - choose the wheel backend of the flight module, and couple the
 * plant (the propagator) to it.
 *
 * One place decides which implementation of nadir_wheel_if_t the flight
 * module drives:
 *   "model"       the in-process wheel model (wheel_model.h), whose rotor
 *                 speeds come from the propagator;
 *   "can:IFACE"   the SocketCAN wheel-bus driver on interface IFACE
 *                 (src/can/can_wheels.h): real or emulated wheels
 *                 (nadir-rw-emu) on a CAN bus.
 * Adding a backend is one more case in fsw_wheels_open and one more member
 * of fsw_wheels_t.
 *
 * How the plant takes its wheel torques (fsw_wheels_plant_torques):
 *  - model: the motor torque the model reports; the propagator integrates
 *    the rotors with its own friction model (the scenario's).
 *  - can: the wheels on the bus are the rotors.  The propagator's wheels
 *    then have no friction of their own (fsw_wheels_plant_sc), and each
 *    propagator wheel gets, over a step [t_k, t_k+1], the net torque
 *    (motor minus bearing friction) the bus wheel delivered over that
 *    step, from the momentum change it reports.  The step is taken at its
 *    end, once the wheels have run it (the flight module waits for t_k+1
 *    on the wall clock, then polls).  With Omega_k the speed in the
 *    wheel's latest status at t_k and J its inertia:
 *      P_k+1 = J (Omega_k+1 - Omega_0)          impulse the wheel delivered
 *      Q_k   = sum_{j<k} tau_j dt               impulse the plant applied
 *      tau_k = (P_k+1 - Q_k) / dt,  clamped to the wheel's torque limit,
 *    so the momentum the plant's wheels exchange with the body equals the
 *    bus wheels' at the end of every step, without lag and without any
 *    error accumulating (the sum telescopes; a clamped step returns the
 *    rest in the next ones).  Omega_0 is the speed when the run starts
 *    (fsw_wheels_wait_ready), which the plant's rotors adopt.  Why speeds
 *    and not the reported motor torque: the bus carries the speed to
 *    1e-4 rad/s at 100 Hz (1.5e-8 N m over a 0.1 s step for
 *    J = 1.5e-5 kg m^2), the motor current to 1 mA (10 uN m at k_t
 *    0.01 N m/A) and the torque estimate to 10 uN m at 10 Hz: coarser
 *    than the friction (5 uN m) and the steady control torques
 *    (~0.1 uN m) of a CubeSat wheel.
 *    A wheel without a fresh status (failed, silent, not yet operational)
 *    is assumed to coast: tau = -friction(Omega_plant) from the scenario's
 *    friction model; when it reports again, P - Q returns the momentum
 *    that guess missed.  The bus wheel sits on a bench: it does not feel
 *    the body's rotation, so the plant's rotor speed relative to the body
 *    moves away from the bus's by -a.(w - w_0), the change of the body
 *    rate along the wheel's axis since the start; the status sample also
 *    lags the step's end by up to a status period.  That difference,
 *    Omega_plant - Omega_bus at the start of each step, and the reported
 *    motor torque minus the modelled friction against the net torque from
 *    the speeds, are kept as statistics (fsw_wheels_bus_stats_t) and
 *    printed at the end of a run: drift is reported, not hidden.
 *  - The bus wheels run on the wall clock: the CAN backend gives the
 *    driver CLOCK_MONOTONIC time whatever time the flight loop passes in,
 *    and the flight module runs in real time with it.
 */
#ifndef NADIR_FSW_WHEELS_H
#define NADIR_FSW_WHEELS_H

#include "nadir/body.h"
#include "can_wheels.h"
#include "wheel_if.h"
#include "wheel_model.h"

/** Backend kinds. */
typedef enum {
    FSW_WHEELS_NONE = 0,
    FSW_WHEELS_MODEL = 1,
    FSW_WHEELS_CAN = 2
} fsw_wheels_kind_t;

/** Statistics of the plant-bus coupling (CAN backend). */
typedef struct {
    long n_steps;          /**< steps coupled to the bus */
    long n_fresh;          /**< wheel-steps with a fresh status */
    long n_coast;          /**< wheel-steps without one (coast assumed) */
    long n_clamped;        /**< wheel-steps whose torque hit the limit */
    long n_speed;          /**< speed residuals counted */
    double speed_sq_sum;   /**< sum of (Omega_plant - Omega_bus)^2 */
    double speed_max;      /**< largest |Omega_plant - Omega_bus|, rad/s */
    double speed_last[NADIR_MAX_WHEELS]; /**< the latest residual, rad/s */
    long n_torque;         /**< torque comparisons counted */
    double torque_sum;     /**< sum of (motor - friction) - net from speeds */
    double torque_sq_sum;
    double torque_max;     /**< largest |difference|, N m */
    double impulse_max;    /**< largest momentum returned after a coast
                                guess or a clamped step, / J: rad/s */
} fsw_wheels_bus_stats_t;

/** Storage of whichever backend is open (caller-owned, no allocation). */
typedef struct {
    fsw_wheels_kind_t kind;
    size_t n;                              /**< wheels */
    nadir_wheel_t wheel[NADIR_MAX_WHEELS]; /**< the scenario's wheels */
    nadir_wheel_model_t model;
    nadir_can_wheels_t can;
    nadir_wheel_if_t can_if;               /**< the driver's own interface */
    uint64_t t0_mono_ns;                   /**< origin of the bus clock */
    /* plant coupling (CAN) */
    int have[NADIR_MAX_WHEELS];            /**< Omega_0 taken */
    int prev_fresh[NADIR_MAX_WHEELS];      /**< the previous step was fresh */
    double om0[NADIR_MAX_WHEELS];          /**< Omega_0, rad/s */
    double om_prev[NADIR_MAX_WHEELS];      /**< Omega_{k-1}, rad/s */
    double impulse_plant[NADIR_MAX_WHEELS];/**< Q_k, N m s */
    uint64_t t_seen_ns[NADIR_MAX_WHEELS];  /**< status time used last */
    fsw_wheels_bus_stats_t bus;
    nadir_wheel_if_t wif;      /**< the interface the flight module uses */
} fsw_wheels_t;

/**
 * Open the backend named by spec for the wheels of sc.  can:IFACE checks
 * every status against sc's wheels (speed and torque limits, inertia; the
 * other ranges are the driver's defaults, rw_master.h).
 * Returns 0; -EINVAL (NULL, unknown spec, no wheels, wheel parameters the
 * driver refuses); for can:IFACE the
 * negative errno value of nadir_can_wheels_open_cfg (-ENODEV: no such
 * interface, -EAFNOSUPPORT: no CAN in this kernel).  On error w->kind is
 * FSW_WHEELS_NONE.
 */
int fsw_wheels_open(fsw_wheels_t *w, const char *spec, const nadir_sc_t *sc);

/** Close what fsw_wheels_open opened (idempotent). */
void fsw_wheels_close(fsw_wheels_t *w);

/** Non-zero when the backend's wheels run on the wall clock (a bus). */
int fsw_wheels_realtime(const fsw_wheels_t *w);

/**
 * The spacecraft the propagator integrates with this backend: sc itself
 * for the model; sc with zero wheel friction for a bus (the bus wheels'
 * momentum change already is net of their friction).  out may be sc.
 */
void fsw_wheels_plant_sc(const fsw_wheels_t *w, const nadir_sc_t *sc,
                         nadir_sc_t *out);

/**
 * Hand the plant's rotor speeds to a backend that needs them (the model);
 * a no-op for hardware backends.  Returns 0 or a negative errno value.
 */
int fsw_wheels_plant_speeds(fsw_wheels_t *w, const double speed_rad_s[]);

/**
 * The torque each propagator wheel gets over a step of dt_s, from the
 * statuses st[0..n-1] just polled and the plant's rotor speeds (relative
 * to the body) at the step's start; see the top of this file: for the
 * model the statuses are those of the step's start, for a bus those of its
 * end.  Writes tau_N_m[0..n-1].
 * Returns 0; -EINVAL (NULL, n not the backend's count, dt_s <= 0).
 */
int fsw_wheels_plant_torques(fsw_wheels_t *w, const nadir_wheel_status_t st[],
                             size_t n, const double plant_speed_rad_s[],
                             double dt_s, double tau_N_m[]);

/**
 * Wait (wall clock, at most wait_s) until every wheel of a bus backend is
 * operational with a status, polling every 10 ms; fills st[0..n-1] with
 * the last statuses, whose speeds become the origin Omega_0 of the
 * coupling (the plant's rotors should start at them).  Returns the number
 * of operational wheels (n for the model at once), or a negative errno
 * value.
 */
int fsw_wheels_wait_ready(fsw_wheels_t *w, double wait_s,
                          nadir_wheel_status_t st[], size_t n);

/**
 * Bus events of a CAN backend (nadir_can_wheels_events); 0 for others.
 */
size_t fsw_wheels_events(fsw_wheels_t *w, nadir_rw_event_t ev[], size_t max);

#endif /* NADIR_FSW_WHEELS_H */
