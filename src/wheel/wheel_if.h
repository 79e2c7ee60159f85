/*
 * wheel_if.h - the flight software's view of its reaction wheels.
 *
 * nadir-fsw talks to its wheels only through this interface.  Two
 * implementations exist: an in-process wheel model (software-only runs) and
 * the SocketCAN wheel-bus driver (src/can/), which drives real or emulated
 * wheels on a CAN interface.  The interface is one small struct of function
 * pointers, as libcsp joins its protocol logic to its OS drivers.
 *
 * Units: SI (rad/s, N m, A, V, degC).  Times are monotonic nanoseconds
 * supplied by the caller (no clock is read behind its back).
 */
#ifndef NADIR_WHEEL_WHEEL_IF_H
#define NADIR_WHEEL_WHEEL_IF_H

#include <stddef.h>
#include <stdint.h>

#include "nadir/config.h"

/** What a wheel is asked to do. */
typedef enum {
    NADIR_WHEEL_MODE_IDLE = 0,    /**< motor off, wheel coasts */
    NADIR_WHEEL_MODE_SPEED = 1,   /**< hold the speed setpoint, rad/s */
    NADIR_WHEEL_MODE_TORQUE = 2,  /**< apply the torque setpoint, N m */
    NADIR_WHEEL_MODE_BRAKE = 3    /**< brake to zero speed */
} nadir_wheel_mode_t;

/** Life-cycle state of a wheel as the flight side sees it. */
typedef enum {
    NADIR_WHEEL_STATE_UNKNOWN = 0,   /**< nothing heard yet */
    NADIR_WHEEL_STATE_BOOT = 1,      /**< boot-up seen */
    NADIR_WHEEL_STATE_PREOP = 2,     /**< pre-operational */
    NADIR_WHEEL_STATE_OP = 3,        /**< operational: accepts commands */
    NADIR_WHEEL_STATE_STOPPED = 4,   /**< stopped by command */
    NADIR_WHEEL_STATE_FAILED = 5     /**< silent or faulty: see faults */
} nadir_wheel_state_t;

/** Fault bits in nadir_wheel_status_t.faults. */
#define NADIR_WHEEL_FAULT_SILENT     UINT32_C(0x0001) /**< no heartbeat/status for 3 periods */
#define NADIR_WHEEL_FAULT_OVERSPEED  UINT32_C(0x0002)
#define NADIR_WHEEL_FAULT_OVERTEMP   UINT32_C(0x0004)
#define NADIR_WHEEL_FAULT_STUCK      UINT32_C(0x0008) /**< no speed response to torque */
#define NADIR_WHEEL_FAULT_OVERCURRENT UINT32_C(0x0010)
#define NADIR_WHEEL_FAULT_BUS        UINT32_C(0x0020) /**< bus errors, bus-off */
#define NADIR_WHEEL_FAULT_REBOOT     UINT32_C(0x0040) /**< unexpected boot-up seen */
#define NADIR_WHEEL_FAULT_CMD_TIMEOUT UINT32_C(0x0080) /**< wheel coasted: no command in time */
#define NADIR_WHEEL_FAULT_BAD_FRAMES UINT32_C(0x0100) /**< malformed frames from this node */
#define NADIR_WHEEL_FAULT_EMCY       UINT32_C(0x0200) /**< an emergency message was received */
/* Plausibility (the master's own checks against the wheel's data sheet,
 * src/can/rw_master.h): a wheel that reports what cannot be true is FAILED
 * (not trusted for momentum) until it passes the recovery procedure. */
#define NADIR_WHEEL_FAULT_IMPL_SPEED   UINT32_C(0x0400) /**< speed beyond its limit with margin */
#define NADIR_WHEEL_FAULT_IMPL_ACCEL   UINT32_C(0x0800) /**< speed change faster than max torque / J */
#define NADIR_WHEEL_FAULT_IMPL_CURRENT UINT32_C(0x1000) /**< current beyond the drive's limit */
#define NADIR_WHEEL_FAULT_IMPL_VOLTAGE UINT32_C(0x2000) /**< bus voltage outside its range */
#define NADIR_WHEEL_FAULT_IMPL_TEMP    UINT32_C(0x4000) /**< temperature outside the sensor's range */
#define NADIR_WHEEL_FAULT_MODE         UINT32_C(0x8000) /**< a mode that was never commanded */
#define NADIR_WHEEL_FAULT_ECHO         UINT32_C(0x10000) /**< echo of a command never sent */
#define NADIR_WHEEL_FAULT_FOREIGN      UINT32_C(0x20000) /**< another master's frames for it */
#define NADIR_WHEEL_FAULT_UNTRUSTED    UINT32_C(0x40000) /**< failed, recovery procedure pending */

/** One wheel's setpoint. */
typedef struct {
    nadir_wheel_mode_t mode;
    double setpoint;     /**< rad/s (SPEED) or N m (TORQUE); ignored otherwise */
} nadir_wheel_setpoint_t;

/** A command to all wheels at once. */
typedef struct {
    size_t n;                                    /**< wheels addressed */
    nadir_wheel_setpoint_t sp[NADIR_MAX_WHEELS];
    uint32_t seq;                                /**< command sequence number */
    double timeout_s;    /**< a wheel coasts (zero torque) if no new command
                              arrives within this time; > 0 */
} nadir_wheel_cmd_t;

/** What the flight side knows of one wheel. */
typedef struct {
    nadir_wheel_state_t state;
    uint32_t faults;          /**< NADIR_WHEEL_FAULT_* */
    double speed_rad_s;       /**< relative to the body (tachometer) */
    double torque_N_m;        /**< motor torque the wheel reports applying */
    double current_A;
    double temp_C;
    double bus_V;
    uint32_t echo_seq;        /**< last command sequence the wheel applied */
    uint64_t t_status_ns;     /**< when its last status arrived; 0 = never */
} nadir_wheel_status_t;

/**
 * The interface.  Each function returns 0 on success and a negative errno
 * value on failure; neither blocks longer than its implementation states.
 *  - command: send a command to the wheels (validated by the caller).
 *  - poll:    process what arrived up to now_ns and fill st[0..n-1].
 */
typedef struct {
    void *ctx;
    int (*command)(void *ctx, const nadir_wheel_cmd_t *cmd, uint64_t now_ns);
    int (*poll)(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[], size_t n);
} nadir_wheel_if_t;

/** x limited to [-lim, lim] (lim >= 0): the one clamp of the wheel
 *  code (the flight module's command limits, the wheel model and the
 *  emulator's drive); a NaN x is returned as it is. */
static inline double nadir_wheel_clamp(double x, double lim)
{
    return x > lim ? lim : (x < -lim ? -lim : x);
}

#endif /* NADIR_WHEEL_WHEEL_IF_H */
