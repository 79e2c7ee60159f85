/*
 * ctrl.h - an example attitude controller for nadir pointing: quaternion-
 * feedback PD on reaction wheels, with momentum limits, on LCM.
 *
 * Law (B. Wie, Space Vehicle Dynamics and Control, 2nd ed. 2008, §7.3,
 * quaternion feedback; with gyroscopic compensation):
 *   q_e  = q_lvlh_body (w >= 0)         attitude of the Body relative to the
 *                                       target frame LVLH
 *   e    = 2 q_e,vec                    ~ rotation vector of the error
 *   w_e  = Body rate relative to LVLH, Body axes
 *   tau  = -Kp e - Kd w_e,  Kp = wn^2 I, Kd = 2 zeta wn I
 *   H    = I' w_B + sum h_n a_n         total angular momentum (Body)
 *   From I' w_dot = tau_ext - sum tau_m,n a_n - w x H (docs/conventions.md), the
 *   wheels must satisfy A tau_m = -(tau + w x H), A = [a_1 .. a_n]:
 *   tau_m = A+ (-(tau + w x H)) + tau_null,  A+ = A^T (A A^T)^-1 (least
 *   norm), and tau_null = -k_null P (J o (Omega - Omega_bias)),
 *   P = I - A+ A, steers the wheel speeds towards their bias without
 *   torque on the body.
 * Friction feedforward (sil_ctrl_friction_ff): each motor torque also gets
 * the wheel's modelled friction, c_n sign(Omega_n) + v_n Omega_n, so that
 * the body sees the PD torque and not the bearings.
 * Limits: a wheel whose momentum J |Omega| is at h_limit_frac of J
 * Omega_max gets no torque that would speed it up further; then, if any
 * torque exceeds its wheel's limit, all torques are scaled by the same
 * factor (the direction of the body torque is kept).
 */
#ifndef NADIR_SIM_CTRL_H
#define NADIR_SIM_CTRL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <lcm/lcm.h>

#include "bridge.h"
#include "silcfg.h"

/** The law's constants. */
typedef struct {
    size_t n;                                 /**< wheels, >= 3 */
    double axis[NADIR_MAX_WHEELS][3];
    double j_kg_m2[NADIR_MAX_WHEELS];
    double max_torque_N_m[NADIR_MAX_WHEELS];
    double h_limit_N_m_s[NADIR_MAX_WHEELS];   /**< J Omega_max h_limit_frac */
    double bias_rad_s[NADIR_MAX_WHEELS];
    double inertia_rf[3][3];                  /**< I' */
    double kp[3][3], kd[3][3];
    double pinv[NADIR_MAX_WHEELS][3];         /**< A+ */
    double null_proj[NADIR_MAX_WHEELS][NADIR_MAX_WHEELS]; /**< I - A+ A */
    double coulomb_N_m[NADIR_MAX_WHEELS];
    double viscous_N_m_s[NADIR_MAX_WHEELS];
    int friction_ff;                          /**< add the friction model */
    double k_null_1_s;
    double timeout_s;                         /**< of each command */
} ctrl_law_t;

/** Inputs of one control step (from a state message). */
typedef struct {
    double q_lvlh_body[4];
    double w_lvlh_rad_s[3];       /**< Body rel. LVLH, LVLH coordinates */
    double w_body_rad_s[3];       /**< Body rel. ICRF, Body axes */
    double wheel_speed_rad_s[NADIR_MAX_WHEELS];
    double wheel_h_N_m_s[NADIR_MAX_WHEELS];
} ctrl_in_t;

/** Outputs. */
typedef struct {
    double torque_N_m[NADIR_MAX_WHEELS];   /**< motor torque per wheel */
    double tau_body_N_m[3];                /**< PD torque wanted on the body */
    double error_rad;                      /**< pointing error */
    int h_limited;                         /**< a wheel was held at its limit */
    int torque_scaled;                     /**< torques scaled to the limits */
} ctrl_out_t;

/** Set up the law from a SIL configuration.  Returns 0, or -1 (fewer
 *  than 3 wheels or axes that do not span 3-D: message on err). */
int ctrl_law_init(ctrl_law_t *c, const sil_cfg_t *cfg, FILE *err);

/** One step of the law (cannot fail; non-finite input gives zero torque). */
void ctrl_law_step(const ctrl_law_t *c, const ctrl_in_t *in, ctrl_out_t *out);

/** The controller on the bus. */
typedef struct {
    ctrl_law_t law;
    lcm_t *lcm;
    int own_lcm;
    nadir_bridge_cfg_t bc;
    lcm_subscription_t *sub_state, *sub_event;
    int64_t session;           /**< random per start (randombytes_buf), > 0 */
    int64_t seq;               /**< of the last command sent in the session */
    int64_t n_sign_errors;     /**< commands not sent: the MAC failed */
    int64_t n_states, n_bad, n_cmds;
    int stop_seen;             /**< the flight module said STOP */
    double cpu_sum_s;
    uint8_t buf[NADIR_BRIDGE_BUF_LEN];
} ctrl_node_t;

/** Start: use lcm (not owned) or create one from bc->url; subscribe to the
 *  state and event channels; a fresh session.  Commands are signed with
 *  the first key of bc->keys; with no key, bc->insecure must be set (then
 *  key_id 0, no MAC).  Returns 0 or -1 (message on err). */
int ctrl_node_init(ctrl_node_t *c, const sil_cfg_t *cfg,
                   const nadir_bridge_cfg_t *bc, lcm_t *lcm, FILE *err);

/** A new random session, seq restarting at 1 (docs/security.md). */
void ctrl_new_session(ctrl_node_t *c);

/** Unsubscribe; destroy an owned lcm; wipe the keys. */
void ctrl_node_close(ctrl_node_t *c);

#endif /* NADIR_SIM_CTRL_H */
