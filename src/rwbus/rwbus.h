/*
 * rwbus.h - the reaction-wheel bus: frame layouts and their pure codec.
 *
 * The protocol (docs/rwbus.md, src/can/nadir_rw.dbc) is classic CAN at
 * 1 Mbit/s with 11-bit identifiers laid out as the CANopen predefined
 * connection set (CiA 301 v4.2, §7.3.3): COB-ID = function code + node id,
 * node ids 1..NADIR_MAX_WHEELS.  Every multi-byte field is little-endian
 * and every physical field has a fixed scale and a stated range.
 *
 * This file is C99 with <stdint.h>/<stddef.h> only: no allocation, no I/O,
 * no globals.  It is meant for the flight computer as much as for ground
 * tools.  A frame that does not match the protocol exactly (an unknown
 * identifier, a wrong DLC, an RTR/extended/error frame, a reserved bit set,
 * a field outside its range) is rejected with a reason, counted in a
 * caller-owned nadir_rwbus_stats_t, and never half-decoded.  Errors: 0 or
 * a negative errno value (-EINVAL, -ERANGE: adapter_errno.h); only the
 * E* macros of <errno.h> are used, never errno.
 */
#ifndef NADIR_RWBUS_RWBUS_H
#define NADIR_RWBUS_RWBUS_H

#include <stddef.h>
#include <stdint.h>

#include "nadir/config.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------------
 * A CAN frame, independent of any operating system.
 * ------------------------------------------------------------------------- */

/** Frame flags (a frame with any of them is never one of ours). */
#define NADIR_CAN_FLAG_EFF  0x01u  /**< 29-bit identifier */
#define NADIR_CAN_FLAG_RTR  0x02u  /**< remote request */
#define NADIR_CAN_FLAG_ERR  0x04u  /**< controller error report (SocketCAN) */

/** One classic CAN frame: identifier, data length code 0..8, payload. */
typedef struct {
    uint32_t id;        /**< 11-bit (or 29-bit with NADIR_CAN_FLAG_EFF) */
    uint8_t dlc;        /**< 0..8 */
    uint8_t flags;      /**< NADIR_CAN_FLAG_* */
    uint8_t data[8];
} nadir_can_frame_t;

/* ---------------------------------------------------------------------------
 * Identifiers: CANopen function codes (CiA 301 v4.2, Table 43).
 * ------------------------------------------------------------------------- */
#define NADIR_RWBUS_ID_NMT        0x000u  /**< NMT module control, master -> all */
#define NADIR_RWBUS_ID_SYNC       0x080u  /**< SYNC, master -> all (optional) */
#define NADIR_RWBUS_FC_EMCY       0x080u  /**< + node: emergency, wheel -> master */
#define NADIR_RWBUS_FC_STATUS     0x180u  /**< + node: TPDO1 status, wheel -> master */
#define NADIR_RWBUS_FC_CMD        0x200u  /**< + node: RPDO1 command, master -> wheel */
#define NADIR_RWBUS_FC_HK         0x280u  /**< + node: TPDO2 housekeeping, wheel -> master */
#define NADIR_RWBUS_FC_HEARTBEAT  0x700u  /**< + node: heartbeat / boot-up, wheel -> master */

/** Node id range of the wheels. */
#define NADIR_RWBUS_NODE_MIN 1u
#define NADIR_RWBUS_NODE_MAX ((unsigned)NADIR_MAX_WHEELS)
#if NADIR_MAX_WHEELS > 127
#error "CANopen node ids stop at 127"
#endif

/* ---------------------------------------------------------------------------
 * Field values.
 * ------------------------------------------------------------------------- */

/** NMT command specifiers (CiA 301 §7.2.8.3.1). */
#define NADIR_RWBUS_NMT_START       0x01u
#define NADIR_RWBUS_NMT_STOP        0x02u
#define NADIR_RWBUS_NMT_PREOP       0x80u
#define NADIR_RWBUS_NMT_RESET_NODE  0x81u
#define NADIR_RWBUS_NMT_RESET_COMM  0x82u

/** Heartbeat states (CiA 301 §7.2.8.3.2.1). */
#define NADIR_RWBUS_HB_BOOTUP   0x00u
#define NADIR_RWBUS_HB_STOPPED  0x04u
#define NADIR_RWBUS_HB_OP       0x05u
#define NADIR_RWBUS_HB_PREOP    0x7Fu

/** Wheel modes on the wire (same numbers as nadir_wheel_mode_t). */
#define NADIR_RWBUS_MODE_IDLE    0u
#define NADIR_RWBUS_MODE_SPEED   1u
#define NADIR_RWBUS_MODE_TORQUE  2u
#define NADIR_RWBUS_MODE_BRAKE   3u

/** Wheel-side fault bits (status byte 7 and EMCY byte 3). */
#define NADIR_RWBUS_WF_OVERSPEED     0x01u  /**< |speed| above 105 % of the limit */
#define NADIR_RWBUS_WF_OVERTEMP      0x02u  /**< motor off until it cools */
#define NADIR_RWBUS_WF_STUCK         0x04u  /**< torque demanded, rotor not turning */
#define NADIR_RWBUS_WF_OVERCURRENT   0x08u
#define NADIR_RWBUS_WF_CMD_TIMEOUT   0x10u  /**< coasting: no command in time */
#define NADIR_RWBUS_WF_CMD_REJECTED  0x20u  /**< last command frame was malformed */
#define NADIR_RWBUS_WF_BUS_PASSIVE   0x40u  /**< wheel's controller error-passive */
#define NADIR_RWBUS_WF_UNDERVOLT     0x80u  /**< bus voltage below the motor's minimum */

/** Emergency error codes used by the wheels (CiA 301 Table 21; CiA 402 for
 *  the drive-specific 0x7121 and 0x8400). */
#define NADIR_RWBUS_EMCY_RESET        0x0000u  /**< error reset / no error */
#define NADIR_RWBUS_EMCY_CURRENT      0x2300u  /**< current, device output side */
#define NADIR_RWBUS_EMCY_VOLTAGE      0x3100u  /**< mains voltage */
#define NADIR_RWBUS_EMCY_TEMP         0x4200u  /**< temperature, device */
#define NADIR_RWBUS_EMCY_STUCK        0x7121u  /**< motor blocked */
#define NADIR_RWBUS_EMCY_OVERSPEED    0x8400u  /**< velocity / speed controller */
#define NADIR_RWBUS_EMCY_CAN_PASSIVE  0x8120u  /**< CAN in error-passive mode */
#define NADIR_RWBUS_EMCY_PDO_LENGTH   0x8210u  /**< PDO not processed: length/content */
#define NADIR_RWBUS_EMCY_RPDO_TIMEOUT 0x8250u  /**< RPDO timeout (command timeout) */

/* ---------------------------------------------------------------------------
 * Scales and ranges (docs/rwbus.md, "Frames").  A value outside its range is
 * rejected on encode (-ERANGE) and on decode (-ERANGE, counted).
 * ------------------------------------------------------------------------- */
#define NADIR_RWBUS_SPEED_LSB       1e-4    /**< rad/s per count (int24 / int32) */
#define NADIR_RWBUS_SPEED_MAX_RAW   8000000L  /**< |speed| <= 800 rad/s */
#define NADIR_RWBUS_CURRENT_LSB     1e-3    /**< A per count (int16) */
#define NADIR_RWBUS_CURRENT_MAX_RAW 20000L  /**< |current| <= 20 A */
#define NADIR_RWBUS_TORQUE_CMD_LSB  1e-9    /**< N m per count, command (int32) */
#define NADIR_RWBUS_TORQUE_CMD_MAX_RAW 300000000L /**< |torque| <= 0.3 N m */
#define NADIR_RWBUS_TORQUE_HK_LSB   1e-5    /**< N m per count, housekeeping (int16) */
#define NADIR_RWBUS_TORQUE_HK_MAX_RAW 30000L  /**< |torque| <= 0.3 N m */
#define NADIR_RWBUS_TIMEOUT_LSB     1e-3    /**< s per count (uint16) */
#define NADIR_RWBUS_TIMEOUT_MIN_RAW 1L      /**< 1 ms .. 65.535 s; 0 is invalid */
#define NADIR_RWBUS_TIMEOUT_MAX_RAW 65535L
#define NADIR_RWBUS_TEMP_LSB        1e-2    /**< degC per count (int16) */
#define NADIR_RWBUS_TEMP_MIN_RAW    (-10000L) /**< -100 .. +200 degC */
#define NADIR_RWBUS_TEMP_MAX_RAW    20000L
#define NADIR_RWBUS_VOLT_LSB        1e-3    /**< V per count (uint16) */
#define NADIR_RWBUS_VOLT_MAX_RAW    60000L  /**< 0 .. 60 V */
#define NADIR_RWBUS_SYNC_COUNTER_MAX 240u   /**< CiA 301 §7.2.5.2.1: 1..240 */

/** Default periods (docs/rwbus.md, "Timing"). */
#define NADIR_RWBUS_STATUS_PERIOD_NS    10000000ULL  /**< 100 Hz */
#define NADIR_RWBUS_HK_PERIOD_NS       100000000ULL  /**< 10 Hz */
#define NADIR_RWBUS_HEARTBEAT_PERIOD_NS 100000000ULL /**< 10 Hz */
#define NADIR_RWBUS_STATUS_INHIBIT_NS     1000000ULL /**< >= 1 ms between statuses */
#define NADIR_RWBUS_BITRATE_BIT_S 1000000UL          /**< 1 Mbit/s */

/* ---------------------------------------------------------------------------
 * Decoded messages.
 * ------------------------------------------------------------------------- */

/** Which message a frame carries. */
typedef enum {
    NADIR_RWBUS_NMT = 0,
    NADIR_RWBUS_SYNC,
    NADIR_RWBUS_EMCY,
    NADIR_RWBUS_STATUS,
    NADIR_RWBUS_CMD,
    NADIR_RWBUS_HK,
    NADIR_RWBUS_HEARTBEAT,
    NADIR_RWBUS_N_KINDS
} nadir_rwbus_kind_t;

typedef struct {
    uint8_t cs;           /**< NADIR_RWBUS_NMT_* */
    uint8_t target;       /**< node id 0..127, 0 = every node */
} nadir_rwbus_nmt_t;

typedef struct {
    uint8_t has_counter;  /**< 0: DLC 0; 1: DLC 1 with counter */
    uint8_t counter;      /**< 1..240 */
} nadir_rwbus_sync_t;

typedef struct {
    uint16_t code;        /**< NADIR_RWBUS_EMCY_* (any value is carried) */
    uint8_t error_register; /**< CiA 301 object 1001h bits */
    uint8_t faults;       /**< NADIR_RWBUS_WF_* at the time of the event */
} nadir_rwbus_emcy_t;

typedef struct {
    double speed_rad_s;   /**< rotor speed relative to the housing, [-800, 800] */
    double current_A;     /**< motor current, [-20, 20] */
    uint8_t echo_seq;     /**< sequence number of the last command applied */
    uint8_t mode;         /**< mode being applied, NADIR_RWBUS_MODE_* */
    uint8_t faults;       /**< NADIR_RWBUS_WF_* */
} nadir_rwbus_status_t;

typedef struct {
    uint8_t mode;         /**< NADIR_RWBUS_MODE_* */
    uint8_t seq;          /**< command sequence number, echoed in the status */
    double setpoint;      /**< rad/s [-800, 800] (SPEED), N m [-0.3, 0.3]
                               (TORQUE), exactly 0 otherwise */
    double timeout_s;     /**< coast if no command for this long, [0.001, 65.535] */
} nadir_rwbus_cmd_t;

typedef struct {
    double temp_C;        /**< motor/electronics temperature, [-100, 200] */
    double bus_V;         /**< supply voltage, [0, 60] */
    double torque_N_m;    /**< estimated motor torque, [-0.3, 0.3] */
    uint8_t tx_errors;    /**< CAN transmit error counter (TEC) */
    uint8_t rx_errors;    /**< CAN receive error counter (REC) */
} nadir_rwbus_hk_t;

typedef struct {
    uint8_t state;        /**< NADIR_RWBUS_HB_* */
} nadir_rwbus_heartbeat_t;

/** Any message of the bus. */
typedef struct {
    nadir_rwbus_kind_t kind;
    uint8_t node;         /**< sender or addressee 1..NADIR_MAX_WHEELS;
                               0 for NMT and SYNC */
    union {
        nadir_rwbus_nmt_t nmt;
        nadir_rwbus_sync_t sync;
        nadir_rwbus_emcy_t emcy;
        nadir_rwbus_status_t status;
        nadir_rwbus_cmd_t cmd;
        nadir_rwbus_hk_t hk;
        nadir_rwbus_heartbeat_t hb;
    } u;
} nadir_rwbus_msg_t;

/** Why a frame was rejected. */
typedef enum {
    NADIR_RWBUS_REJ_FORMAT = 0, /**< extended, RTR, error or bad DLC (> 8) */
    NADIR_RWBUS_REJ_UNKNOWN_ID, /**< not a function code of this bus */
    NADIR_RWBUS_REJ_NODE,       /**< function code ours, node id outside 1..MAX */
    NADIR_RWBUS_REJ_DLC,        /**< wrong data length for the message */
    NADIR_RWBUS_REJ_RANGE,      /**< a field outside its range or enumeration */
    NADIR_RWBUS_REJ_RESERVED,   /**< a reserved bit is set */
    NADIR_RWBUS_N_REJ
} nadir_rwbus_reject_t;

/** Counters kept by the caller (no globals in the codec). */
typedef struct {
    uint32_t accepted[NADIR_RWBUS_N_KINDS];
    uint32_t rejected[NADIR_RWBUS_N_REJ];
} nadir_rwbus_stats_t;

/**
 * Decode one frame.
 *
 * Given:    f      the frame as received
 * Returned: m      the message (written only on success)
 *           why    reason of a rejection (may be NULL; written only on
 *                  rejection)
 *           stats  counters (may be NULL): accepted[kind] or rejected[why]
 *                  is incremented (saturating)
 * Returns:  0;
 *           -EINVAL  f or m NULL (nothing counted), or the frame is
 *                         not one of this bus (FORMAT, UNKNOWN_ID, NODE,
 *                         DLC, RESERVED);
 *           -ERANGE  a field outside its range (RANGE).
 * Notes:    Pure.  A status, command or housekeeping frame is accepted only
 *           with DLC 8, a heartbeat with DLC 1, an NMT with DLC 2, a SYNC
 *           with DLC 0 or 1 (counter 1..240), an EMCY with DLC 8 and bytes
 *           4..7 zero.  Values are scaled exactly (raw * LSB).
 * Reference: CiA 301 v4.2 §7.2 (NMT, SYNC, EMCY, heartbeat formats);
 *           docs/rwbus.md (PDO layouts).
 */
int nadir_rwbus_decode(const nadir_can_frame_t *f,
                       nadir_rwbus_msg_t *m,
                       nadir_rwbus_reject_t *why,
                       nadir_rwbus_stats_t *stats);

/**
 * Encode one message.
 *
 * Given:    m  the message; physical values are rounded to the nearest
 *              count (ties away from zero)
 * Returned: f  the frame (written only on success; unused bytes 0)
 * Returns:  0;
 *           -EINVAL  NULL, unknown kind, node outside 1..MAX for a
 *                         node message, non-finite value;
 *           -ERANGE  a value that rounds outside its range, an unknown
 *                         mode, NMT command or heartbeat state, a non-zero
 *                         setpoint in IDLE or BRAKE, a SYNC counter outside
 *                         1..240.
 * Notes:    Pure.  Every frame this returns decodes back to the same
 *           message (values as rounded).
 */
int nadir_rwbus_encode(const nadir_rwbus_msg_t *m,
                       nadir_can_frame_t *f);

/**
 * Worst-case length on the wire of a classic base-format (11-bit) data
 * frame with dlc data bytes, in bit times, bit stuffing included:
 * 8 dlc + 47 + floor((34 + 8 dlc - 1) / 4)  (55 for DLC 0, 135 for DLC 8).
 *
 * Returns: the bit count; 0 if dlc > 8.
 * Reference: R. I. Davis, A. Burns, R. J. Bril, J. J. Lukkien, "Controller
 *            Area Network (CAN) schedulability analysis: Refuted,
 *            revisited and revised", Real-Time Systems 35 (2007), eq. (3)
 *            (includes the 3-bit interframe space).
 */
uint32_t nadir_rwbus_frame_bits_max(uint8_t dlc);

/** Short static name of a kind ("status", ...) or a reason ("dlc", ...). */
const char *nadir_rwbus_kind_str(nadir_rwbus_kind_t k);
const char *nadir_rwbus_reject_str(nadir_rwbus_reject_t r);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_RWBUS_RWBUS_H */
