/*
 * rw_node.h - one emulated reaction wheel on the wheel bus: its CANopen
 * behaviour (boot-up, NMT, heartbeat, PDOs, EMCY) and its rotor, motor and
 * firmware, free of any operating system (nadir-rw-emu adds the socket,
 * the clock and the command line).
 *
 * Rotor (speed Omega relative to the housing, inertia J):
 *   J dOmega/dt = tau_m - tau_f,
 *   tau_f = c sgn(Omega) + b Omega           (Coulomb + viscous friction;
 *                                             at rest it holds |tau_m| <= c)
 *   tau_m = k_t i,  di/dt = (i_cmd - i) / tau_i   (first-order current loop)
 *   i_cmd = tau_d / k_t with |tau_d| <= tau_max, and tau_d = 0 when it would
 *   push |Omega| beyond Omega_max.
 * Demand tau_d by mode: TORQUE: the setpoint; SPEED: J (kp e + ki int e),
 * e = setpoint - Omega (PI, integrator held while saturated); BRAKE:
 * -J kp Omega; IDLE, not operational, command timed out, over-temperature
 * or stuck latched: 0 (the wheel coasts).
 * The body rate term J a.dw/dt is left to the plant, which takes tau_m and
 * h = J Omega from here.  The exact exponential update of the current loop
 * is stable for any step; rotor steps are at most RW_NODE_DT_MAX_S.
 */
#ifndef NADIR_RW_NODE_H
#define NADIR_RW_NODE_H

#include <stdint.h>

#include "rwbus.h"
#include "rwbus_link.h"

/** Wheel and firmware parameters. */
typedef struct {
    double inertia_kg_m2;    /**< J */
    double max_torque_N_m;   /**< tau_max */
    double max_speed_rad_s;  /**< Omega_max */
    double coulomb_N_m;      /**< c */
    double viscous_N_m_s;    /**< b */
    double kt_N_m_A;         /**< motor torque constant */
    double tau_current_s;    /**< current-loop time constant */
    double kp_1_s;           /**< speed loop proportional gain */
    double ki_1_s2;          /**< speed loop integral gain */
    double bus_V;            /**< supply voltage */
    double temp_amb_C;       /**< ambient temperature */
    double max_temp_C;       /**< firmware cuts the motor above this */
    uint64_t status_period_ns;
    uint64_t hk_period_ns;
    uint64_t heartbeat_period_ns;
    int sync_mode;           /**< status on SYNC instead of the timer */
} rw_node_cfg_t;

/** Injected faults. */
#define RW_INJ_STUCK    0x01u  /**< rotor blocked */
#define RW_INJ_SILENT   0x02u  /**< transmitter dead (still listens) */
#define RW_INJ_BABBLE   0x04u  /**< sends status frames at bus saturation */
#define RW_INJ_OVERTEMP 0x08u  /**< motor at 95 degC */
#define RW_INJ_CORRUPT  0x10u  /**< every second status frame malformed */

/** Largest rotor integration step, s. */
#define RW_NODE_DT_MAX_S 5e-4
/** Longest time one rw_node_step integrates (more is skipped, counted). */
#define RW_NODE_CATCHUP_S 1.0
/** Babbling: frames per millisecond (a saturated 1 Mbit/s bus carries 7.4
 *  eight-byte frames per ms). */
#define RW_NODE_BABBLE_PER_MS 8u
/** Stuck detection: demand above this share of the current limit with
 *  |Omega| below RW_NODE_STUCK_SPEED for RW_NODE_STUCK_S. */
#define RW_NODE_STUCK_SHARE 0.25
#define RW_NODE_STUCK_SPEED 0.5
#define RW_NODE_STUCK_S 0.1
#define RW_NODE_OVERTEMP_INJ_C 95.0
#define RW_NODE_TEMP_HYST_C 10.0

typedef struct {
    rw_node_cfg_t cfg;
    uint8_t id;
    uint8_t nmt;            /**< NADIR_RWBUS_HB_* (PREOP, OP, STOPPED) */
    uint8_t boot_pending;   /**< send the boot-up message */
    uint8_t ack_due;        /**< send a status soon (command applied) */
    uint8_t sync_due;       /**< SYNC received (sync mode) */
    /* command */
    uint8_t mode;           /**< commanded mode */
    uint8_t applied;        /**< mode being applied */
    uint8_t seq;
    uint8_t have_cmd;
    double setpoint;
    double timeout_s;
    uint64_t t_cmd_ns;
    /* physics */
    double omega_rad_s, current_A, integ, temp_C, torque_N_m, demand_N_m;
    uint64_t t_phys_ns;
    double t_stuck_s;       /**< time the stuck condition has lasted */
    /* firmware */
    uint8_t faults;         /**< NADIR_RWBUS_WF_* */
    uint8_t announced;      /**< faults already sent in an EMCY */
    uint32_t inj;           /**< RW_INJ_* */
    uint32_t corrupt_n;
    uint64_t t_status_ns, t_hk_ns, t_hb_ns, t_babble_ns;
    /* counters */
    uint32_t rx_cmds, rx_rejected, tx_frames, tx_errors, skipped_steps;
    uint32_t boots;
} rw_node_t;

/** Default parameters: a 50 mN m s class wheel (J 1e-4 kg m^2, 5 mN m,
 *  600 rad/s), 10 ms status, 100 ms housekeeping and heartbeat. */
void rw_node_cfg_default(rw_node_cfg_t *cfg);

/** Power on node id (1..NADIR_MAX_WHEELS) at now_ns at rest; it sends its
 *  boot-up at the next step.  Returns 0, or -1 for a bad id or cfg. */
int rw_node_init(rw_node_t *n, const rw_node_cfg_t *cfg, uint8_t id,
                 uint64_t now_ns);

/** A frame from the bus (NMT, SYNC and this node's command are used;
 *  a malformed command is rejected: CMD_REJECTED and an EMCY). */
void rw_node_rx(rw_node_t *n, const nadir_can_frame_t *f, uint64_t now_ns);

/** Advance the physics to now_ns and send what is due through tx. */
void rw_node_step(rw_node_t *n, uint64_t now_ns, nadir_can_tx_fn tx,
                  void *ctx);

/** Switch injected faults on or off (off also clears the latches they
 *  caused). */
void rw_node_inject(rw_node_t *n, uint32_t inj, int on);

/** Power-cycle the electronics (an unexpected reboot): the rotor keeps its
 *  speed and coasts; the node boots again. */
void rw_node_power_cycle(rw_node_t *n, uint64_t now_ns);

/** Name of an injected fault ("stuck", ...) to its bit; 0 if unknown. */
uint32_t rw_node_fault_from_name(const char *name);

#endif /* NADIR_RW_NODE_H */
