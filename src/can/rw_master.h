/*
 * rw_master.h - the flight side of the reaction-wheel bus: per-wheel
 * state machine and supervision, free of any operating system.
 *
 * This is the protocol logic of the wheel driver (as libcsp keeps its
 * interfaces apart from its drivers): frames come in through
 * nadir_rw_master_rx, bus conditions through nadir_rw_master_bus, time
 * through every call (monotonic nanoseconds from the caller), and frames go
 * out through one function the caller supplies.  No allocation, no I/O of
 * its own, no globals; every loop is bounded by NADIR_MAX_WHEELS,
 * NADIR_RW_EVENTS or a fault-bit count.  can_wheels.h joins it to
 * SocketCAN.  Errors: every function that can fail returns 0 or a negative
 * errno value (adapter_errno.h), the wheel interface's convention.
 *
 * Per wheel:  UNKNOWN --boot-up--> BOOT --(NMT start)--> PREOP/OP
 *             heartbeat 0x7F -> PREOP (start re-sent every heartbeat
 *             period while the wheel is wanted operational), heartbeat 0x05
 *             or any status PDO -> OP, heartbeat 0x04 -> STOPPED;
 *             silent for cfg.silent_periods heartbeat periods (or status
 *             periods while OP) -> FAILED with NADIR_WHEEL_FAULT_SILENT,
 *             and an NMT reset-communication every cfg.retry_ns until it
 *             answers; a boot-up the master did not ask for sets
 *             NADIR_WHEEL_FAULT_REBOOT and the wheel is started again.
 * Plausibility: every status and housekeeping frame is checked against the
 * wheel's data sheet (nadir_rw_sheet_t) and against what the master sent
 * (mode and sequence echo); another master's frames (command, NMT, SYNC
 * identifiers this master did not send) are counted.  A wheel that reports
 * what cannot be true, or that another master commands, is FAILED and
 * NADIR_WHEEL_FAULT_UNTRUSTED (commands skipped, its values not updated)
 * until the recovery procedure: the master sends an NMT
 * reset-communication, sees the boot-up that answers it, starts the wheel
 * and then needs cfg.recover_statuses plausible statuses and
 * cfg.recover_heartbeats operational heartbeats with no new fault.  A
 * boot-up or heartbeat alone (another node taking the id) never clears it.
 * A wheel that was only silent, and is heard again before the first reset
 * (cfg.retry_ns) still operational, needs cfg.recover_statuses plausible
 * statuses that continue what it said before (speed within the rate bound
 * of its last plausible speed, the echo and mode of commands sent); any
 * other sign (a boot-up, pre-operational, a lie) means the full procedure.
 * Bus-off (reported by the transport) stops all sending until the
 * controller reports its restart, or frames arrive more than a heartbeat
 * period after the bus-off.
 */
#ifndef NADIR_CAN_RW_MASTER_H
#define NADIR_CAN_RW_MASTER_H

#include <stddef.h>
#include <stdint.h>

#include "rwbus.h"
#include "rwbus_link.h"
#include "wheel_if.h"

#ifdef __cplusplus
extern "C" {
#endif

/** One wheel's data sheet, for the plausibility checks (defaults: the
 *  wheel of sim/rw_emu, rw_node_cfg_default). */
typedef struct {
    double max_speed_rad_s;   /**< speed limit (600) */
    double max_torque_N_m;    /**< motor torque limit (5e-3) */
    double inertia_kg_m2;     /**< rotor inertia J (1e-4) */
    double max_current_A;     /**< drive's hardware current limit (1.0) */
    double min_bus_V;         /**< lowest bus voltage the electronics run on (10) */
    double max_bus_V;         /**< highest bus voltage (45) */
    double min_temp_C;        /**< temperature sensor range, low end (-60) */
    double max_temp_C;        /**< temperature sensor range, high end (150) */
} nadir_rw_sheet_t;

/** Commands remembered per wheel for the echo and mode checks: an echo
 *  older than this many commands counts as never sent. */
#define NADIR_RW_ECHO_RING 32u

/** Supervision settings (nadir_rw_master_cfg_default gives the defaults
 *  of docs/rwbus.md). */
typedef struct {
    uint64_t status_period_ns;    /**< wheels' status period (10 ms) */
    uint64_t heartbeat_period_ns; /**< wheels' heartbeat period (100 ms) */
    uint32_t silent_periods;      /**< silent this many periods = failed (3) */
    uint64_t retry_ns;            /**< NMT reset-comm to a silent wheel (1 s) */
    uint64_t fault_hold_ns;       /**< a fault stays reported this long
                                       after it was last seen (1 s) */
    uint64_t babble_window_ns;    /**< babbling-node window (100 ms) */
    uint32_t babble_frames;       /**< more frames than this from one node in
                                       a window = babbling (60) */
    double max_temp_C;            /**< housekeeping temperature limit (80) */
    double max_speed_rad_s;       /**< reported speed limit, 0 = unchecked */
    int use_sync;                 /**< send SYNC after each command (0) */
    /* plausibility */
    nadir_rw_sheet_t sheet[NADIR_MAX_WHEELS]; /**< wheel i+1's data sheet */
    double overspeed_margin;      /**< OVERSPEED above max speed (1 + this)
                                       (0.05) */
    double speed_margin;          /**< IMPL_SPEED above max speed (1 + this)
                                       (0.25) */
    double accel_margin;          /**< IMPL_ACCEL when |dOmega| > this *
                                       max_torque / J * (dt + jitter) (2) */
    uint64_t jitter_ns;           /**< receive-time jitter allowed between
                                       two statuses (50 ms) */
    uint32_t recover_statuses;    /**< plausible statuses to recover (10) */
    uint32_t recover_heartbeats;  /**< operational heartbeats to recover (2) */
} nadir_rw_master_cfg_t;

/** Event kinds. */
#define NADIR_RW_EV_STATE  1u  /**< code = new nadir_wheel_state_t */
#define NADIR_RW_EV_FAULT  2u  /**< faults = bits newly reported */
#define NADIR_RW_EV_CLEAR  3u  /**< faults = bits no longer reported */
#define NADIR_RW_EV_EMCY   4u  /**< code = EMCY code, faults = wheel bits */
#define NADIR_RW_EV_BUS    5u  /**< node 0, code = NADIR_RW_BUS_* seen */
#define NADIR_RW_EV_FOREIGN 6u /**< node addressed (0 all), code = CAN id of
                                    another master's frame (at most one per
                                    fault hold time) */
#define NADIR_RW_EV_IMPLAUSIBLE 7u /**< code = CAN id, faults = IMPL bits */

/** One event, for the flight software's event log. */
typedef struct {
    uint64_t t_ns;
    uint32_t faults;
    uint16_t code;
    uint8_t node;          /**< 1..n, 0 for the bus */
    uint8_t kind;          /**< NADIR_RW_EV_* */
} nadir_rw_event_t;

/** Events kept between two drains (older ones are dropped and counted). */
#define NADIR_RW_EVENTS 64u

/** Fault bits of wheel_if.h handled here (0x0001 .. 0x40000). */
#define NADIR_RW_N_FAULT_BITS 19u

/** The bits that make a wheel FAILED and UNTRUSTED. */
#define NADIR_RW_FAULTS_IMPLAUSIBLE \
    (NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL | \
     NADIR_WHEEL_FAULT_IMPL_CURRENT | NADIR_WHEEL_FAULT_IMPL_VOLTAGE | \
     NADIR_WHEEL_FAULT_IMPL_TEMP | NADIR_WHEEL_FAULT_MODE | \
     NADIR_WHEEL_FAULT_ECHO)

/** Counters of one wheel. */
typedef struct {
    uint32_t frames;       /**< valid frames from it */
    uint32_t bad_frames;   /**< rejected frames with its node id */
    uint32_t reboots;      /**< unexpected boot-ups */
    uint32_t silences;     /**< times it was declared silent */
    uint32_t emcys;        /**< emergency messages */
    uint32_t babbles;      /**< windows in which it babbled */
    uint32_t cmds_sent;
    uint32_t cmds_skipped; /**< commands not sent: wheel not operational */
    uint32_t implausible;  /**< frames refused by a plausibility check */
    uint32_t foreign;      /**< another master's frames addressing it */
    uint32_t recoveries;   /**< recovery procedures completed */
    uint32_t resets;       /**< NMT resets sent to recover it */
} nadir_rw_wheel_counters_t;

/** One wheel as the master tracks it (treat as private). */
typedef struct {
    nadir_wheel_status_t st;      /**< latest values; faults filled on read */
    nadir_rw_wheel_counters_t c;
    uint64_t t_heard_ns;          /**< last valid frame; 0 = never */
    uint64_t t_hb_ns;             /**< last heartbeat */
    uint64_t t_op_ns;             /**< when it entered OP */
    uint64_t t_nmt_ns;            /**< last NMT sent to it */
    uint64_t t_reset_ns;          /**< last reset the master asked for */
    uint64_t t_win_ns;            /**< babble window start */
    uint64_t t_fault_ns[NADIR_RW_N_FAULT_BITS]; /**< last seen, per bit */
    uint32_t seen;                /**< bits ever seen (t_fault_ns valid) */
    uint32_t reported;            /**< bits reported at the last tick */
    uint32_t seq_sent;            /**< last command sequence sent */
    uint32_t win_frames;
    uint8_t wheel_faults;         /**< NADIR_RWBUS_WF_* of the last status */
    uint8_t have_seq;
    uint8_t want_op;              /**< start it when it is pre-operational */
    uint8_t silent;
    uint8_t nmt_pending;          /**< NMT start owed (sent when due) */
    /* plausibility and recovery */
    nadir_rw_sheet_t sheet;
    double spd_ref;               /**< last plausible speed, rad/s */
    uint64_t t_spd_ns;            /**< its time; 0 = none */
    uint8_t ring_seq[NADIR_RW_ECHO_RING];  /**< commands sent: seq byte */
    uint8_t ring_mode[NADIR_RW_ECHO_RING]; /**< ... and mode */
    uint8_t ring_n;               /**< entries used */
    uint8_t ring_head;            /**< next entry to write */
    uint8_t booted;               /**< boot-up seen, no command since */
    uint8_t untrusted;            /**< FAILED until the recovery procedure */
    uint8_t phase;                /**< recovery: 0 reset owed, 1 reset sent,
                                       2 boot-up seen, counting; 3 back from
                                       a short silence, counting */
    uint8_t full;                 /**< the full procedure is owed (a lie, a
                                       foreign command, a reboot, a reset) */
    uint8_t reset_soon;           /**< send the recovery reset when allowed */
    uint32_t good_statuses;       /**< recovery: plausible statuses */
    uint32_t good_hbs;            /**< recovery: operational heartbeats */
} nadir_rw_wheel_t;

/** Master counters. */
typedef struct {
    uint32_t tx_frames;
    uint32_t tx_errors;           /**< tx function returned < 0 */
    int last_tx_error;            /**< its last value */
    uint32_t rx_frames;           /**< frames given to nadir_rw_master_rx */
    uint32_t foreign;             /**< frames with a master's identifier
                                       (command, NMT, SYNC) that this master
                                       did not send: another master */
    uint32_t foreign_cmd;         /**< ... of them commands */
    uint32_t foreign_nmt;         /**< ... NMT */
    uint32_t foreign_sync;        /**< ... SYNC */
    uint32_t implausible;         /**< frames refused by plausibility */
    uint32_t unconfigured;        /**< valid frames from node ids > n */
    uint32_t bus_events;          /**< nadir_rw_master_bus calls */
    uint32_t events_lost;
} nadir_rw_master_counters_t;

/** The master (caller-owned; treat as private, use the functions). */
typedef struct {
    nadir_rw_master_cfg_t cfg;
    size_t n;
    nadir_rw_wheel_t w[NADIR_MAX_WHEELS];
    nadir_can_tx_fn tx;
    void *tx_ctx;
    nadir_rwbus_stats_t stats;
    nadir_rw_master_counters_t c;
    uint64_t t_open_ns;
    uint64_t t_bus_fault_ns;
    uint64_t t_bus_ev_ns;         /**< last bus event */
    uint64_t t_bus_off_ns;        /**< last bus-off report */
    uint32_t bus_ev_flags;        /**< its flags */
    uint8_t bus_fault_seen;
    uint8_t bus_off;
    uint8_t sync_counter;
    uint64_t t_foreign_ev_ns;     /**< last NADIR_RW_EV_FOREIGN */
    uint8_t foreign_ev_seen;
    uint32_t ev_head;             /**< index of the oldest event */
    uint32_t ev_count;
    nadir_rw_event_t ev[NADIR_RW_EVENTS];
} nadir_rw_master_t;

/**
 * The default supervision settings.
 *
 * Returned: cfg  status 10 ms, heartbeat 100 ms, 3 silent periods, retry
 *                1 s, fault hold 1 s, babbling above 60 frames in 100 ms,
 *                temperature limit 80 degC, speed unchecked, no SYNC;
 *                every sheet[] the emulated wheel's (nadir_rw_sheet_t),
 *                margins 0.05 / 0.25 / 2, jitter 50 ms, recovery after 10
 *                statuses and 2 heartbeats.
 */
void nadir_rw_master_cfg_default(nadir_rw_master_cfg_t *cfg);

/**
 * Start supervising wheels 1..n.
 *
 * Given:   cfg     settings (copied); NULL for the defaults
 *          n       number of wheels, node ids 1..n, 1..NADIR_MAX_WHEELS
 *          tx      frame sender, tx_ctx its first argument
 *          now_ns  monotonic time
 * Returned: m (every field set)
 * Returns: 0; -EINVAL (NULL m or tx, zero periods or silent
 *          periods, non-finite or non-positive temperature limit, negative
 *          speed limit, a sheet of wheels 1..n with a non-finite value, a
 *          non-positive speed, torque, inertia or current, an empty voltage
 *          or temperature range, negative or non-finite margins, an
 *          accel_margin below 1, a jitter above 1 s, recover_statuses or
 *          recover_heartbeats 0 or above 1000); -E2BIG (n = 0 or
 *          n > NADIR_MAX_WHEELS).  m is unchanged on any refusal.
 * Notes:   Sends nothing: wheels already operational are adopted from their
 *          heartbeat; wheels that boot later announce themselves.
 */
int nadir_rw_master_init(nadir_rw_master_t *m,
                         const nadir_rw_master_cfg_t *cfg,
                         size_t n, nadir_can_tx_fn tx,
                         void *tx_ctx, uint64_t now_ns);

/**
 * Process one received frame (any frame: unknown and malformed ones are
 * rejected and counted, and a malformed one carrying the node id of a
 * configured wheel marks that wheel NADIR_WHEEL_FAULT_BAD_FRAMES).
 */
void nadir_rw_master_rx(nadir_rw_master_t *m, const nadir_can_frame_t *f,
                        uint64_t now_ns);

/** Report bus conditions (NADIR_RW_BUS_*) seen by the transport. */
void nadir_rw_master_bus(nadir_rw_master_t *m, uint32_t flags,
                         uint64_t now_ns);

/**
 * Send a command to wheels 1..cmd->n: one command frame to each wheel that
 * is operational (others are skipped and counted), then a SYNC if
 * cfg.use_sync.
 *
 * Returns: 0; -EINVAL (NULL, cmd->n > n, unknown mode, non-finite value);
 *          -ERANGE (setpoint or timeout outside the ranges of rwbus.h);
 *          -ENETDOWN (controller bus-off: nothing sent);
 *          the first negative value the tx function returned (the other
 *          frames are still tried; nothing is retried).
 * Notes:   The whole command is validated before any frame is sent.
 *          Never blocks: at most n + 1 calls of tx.
 */
int nadir_rw_master_command(nadir_rw_master_t *m, const nadir_wheel_cmd_t *cmd,
                            uint64_t now_ns);

/**
 * Run the timers: silence supervision, NMT start / reset-communication
 * when due, fault hold expiry, events for state and fault changes.
 * Call it after the frames that arrived up to now_ns.
 */
void nadir_rw_master_tick(nadir_rw_master_t *m, uint64_t now_ns);

/**
 * What the master knows of wheels 1..n.
 *
 * Returned: st[0..n-1]
 * Returns: 0; -EINVAL (NULL, n > number of wheels).
 */
int nadir_rw_master_status(const nadir_rw_master_t *m, uint64_t now_ns,
                           nadir_wheel_status_t st[], size_t n);

/**
 * Send an NMT command to one wheel (1..n) or to all (0), and remember the
 * intent: START makes the master keep the wheel operational, STOP and
 * PREOP make it leave the wheel there, a reset makes the next boot-up an
 * expected one.
 *
 * Returns: 0; -EINVAL (NULL, node > n, unknown command); a negative
 *          value from tx.
 */
int nadir_rw_master_nmt(nadir_rw_master_t *m, unsigned node, unsigned cs,
                        uint64_t now_ns);

/** Move up to max events, oldest first, to ev; returns how many. */
size_t nadir_rw_master_events(nadir_rw_master_t *m, nadir_rw_event_t ev[],
                              size_t max);

/** NADIR_WHEEL_FAULT_* bits that a wheel-side fault byte maps to. */
uint32_t nadir_rw_master_map_wheel_faults(uint8_t wf);

/** NADIR_WHEEL_FAULT_* bits that an EMCY error code maps to. */
uint32_t nadir_rw_master_map_emcy(uint16_t code);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_CAN_RW_MASTER_H */
