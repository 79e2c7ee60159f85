/*
 * rw_node.c - emulated reaction wheel (model: rw_node.h).
 */
#include "rw_node.h"

#include <math.h>
#include <string.h>

#include "wheel_if.h"

/* thermal model: first order, winding resistance and thermal resistance */
#define WINDING_OHM 2.0
#define THERMAL_K_W 5.0
#define THERMAL_TAU_S 60.0
#define UNDERVOLT_V 20.0

void rw_node_cfg_default(rw_node_cfg_t *c)
{
    c->inertia_kg_m2 = 1e-4;
    c->max_torque_N_m = 5e-3;
    c->max_speed_rad_s = 600.0;
    c->coulomb_N_m = 1e-4;
    c->viscous_N_m_s = 1e-7;
    c->kt_N_m_A = 0.01;
    c->tau_current_s = 1e-3;
    c->kp_1_s = 20.0;
    c->ki_1_s2 = 100.0;
    c->bus_V = 28.0;
    c->temp_amb_C = 20.0;
    c->max_temp_C = 80.0;
    c->status_period_ns = NADIR_RWBUS_STATUS_PERIOD_NS;
    c->hk_period_ns = NADIR_RWBUS_HK_PERIOD_NS;
    c->heartbeat_period_ns = NADIR_RWBUS_HEARTBEAT_PERIOD_NS;
    c->sync_mode = 0;
}

static void reset_application(rw_node_t *n)
{
    n->nmt = NADIR_RWBUS_HB_PREOP;
    n->boot_pending = 1;
    n->ack_due = 0;
    n->sync_due = 0;
    n->mode = n->applied = NADIR_RWBUS_MODE_IDLE;
    n->seq = 0;
    n->have_cmd = 0;
    n->setpoint = 0.0;
    n->timeout_s = 1.0;
    n->integ = 0.0;
    n->t_stuck_s = 0.0;
    n->faults = 0;
    n->announced = 0;
    n->boots++;
}

int rw_node_init(rw_node_t *n, const rw_node_cfg_t *cfg, uint8_t id,
                 uint64_t now_ns)
{
    if (n == NULL || cfg == NULL || id < 1u || id > NADIR_RWBUS_NODE_MAX ||
        !(cfg->inertia_kg_m2 > 0.0) || !(cfg->max_torque_N_m > 0.0) ||
        !(cfg->max_speed_rad_s > 0.0) || !(cfg->kt_N_m_A > 0.0) ||
        !(cfg->tau_current_s > 0.0) || cfg->coulomb_N_m < 0.0 ||
        cfg->viscous_N_m_s < 0.0 || cfg->status_period_ns == 0 ||
        cfg->hk_period_ns == 0 || cfg->heartbeat_period_ns == 0) {
        return -1;
    }
    memset(n, 0, sizeof *n);
    n->cfg = *cfg;
    n->id = id;
    n->temp_C = cfg->temp_amb_C;
    n->t_phys_ns = now_ns;
    n->t_status_ns = n->t_hk_ns = n->t_hb_ns = n->t_babble_ns = now_ns;
    reset_application(n);
    n->boots = 0;
    return 0;
}

void rw_node_power_cycle(rw_node_t *n, uint64_t now_ns)
{
    n->current_A = 0.0;
    n->torque_N_m = 0.0;
    n->t_hb_ns = n->t_status_ns = n->t_hk_ns = now_ns;
    reset_application(n);
}

void rw_node_inject(rw_node_t *n, uint32_t inj, int on)
{
    if (on) {
        n->inj |= inj;
        return;
    }
    n->inj &= ~inj;
    if (inj & RW_INJ_STUCK) {
        n->faults &= (uint8_t)~NADIR_RWBUS_WF_STUCK;
        n->t_stuck_s = 0.0;
    }
    if (inj & RW_INJ_OVERTEMP) {
        n->temp_C = n->cfg.temp_amb_C;
        n->faults &= (uint8_t)~NADIR_RWBUS_WF_OVERTEMP;
    }
}

uint32_t rw_node_fault_from_name(const char *s)
{
    if (s == NULL) return 0;
    if (strcmp(s, "stuck") == 0) return RW_INJ_STUCK;
    if (strcmp(s, "silent") == 0) return RW_INJ_SILENT;
    if (strcmp(s, "babble") == 0) return RW_INJ_BABBLE;
    if (strcmp(s, "overtemp") == 0) return RW_INJ_OVERTEMP;
    if (strcmp(s, "corrupt") == 0) return RW_INJ_CORRUPT;
    return 0;
}

/* ---- protocol input ---------------------------------------------------- */

static void nmt(rw_node_t *n, uint8_t cs, uint64_t now)
{
    switch (cs) {
    case NADIR_RWBUS_NMT_START:
        if (n->nmt != NADIR_RWBUS_HB_OP) {
            n->nmt = NADIR_RWBUS_HB_OP;
            n->ack_due = 1;       /* first status at once */
            n->t_hk_ns = now - n->cfg.hk_period_ns; /* and housekeeping */
            n->have_cmd = 0;
            n->mode = NADIR_RWBUS_MODE_IDLE;
        }
        break;
    case NADIR_RWBUS_NMT_STOP:
        n->nmt = NADIR_RWBUS_HB_STOPPED;
        n->mode = NADIR_RWBUS_MODE_IDLE;
        break;
    case NADIR_RWBUS_NMT_PREOP:
        n->nmt = NADIR_RWBUS_HB_PREOP;
        n->mode = NADIR_RWBUS_MODE_IDLE;
        break;
    default: /* reset node / reset communication */
        reset_application(n);
        break;
    }
}

void rw_node_rx(rw_node_t *n, const nadir_can_frame_t *f, uint64_t now_ns)
{
    nadir_rwbus_msg_t m;
    int st;
    if (n == NULL || f == NULL) {
        return;
    }
    st = nadir_rwbus_decode(f, &m, NULL, NULL);
    if (st != 0) {
        /* a malformed frame on our command id: reject and report */
        if (f->flags == 0 && f->id == NADIR_RWBUS_FC_CMD + n->id &&
            n->nmt == NADIR_RWBUS_HB_OP) {
            n->rx_rejected++;
            n->faults |= NADIR_RWBUS_WF_CMD_REJECTED;
        }
        return;
    }
    if (m.kind == NADIR_RWBUS_NMT) {
        if (m.u.nmt.target == 0 || m.u.nmt.target == n->id) {
            nmt(n, m.u.nmt.cs, now_ns);
        }
    } else if (m.kind == NADIR_RWBUS_SYNC) {
        if (n->cfg.sync_mode && n->nmt == NADIR_RWBUS_HB_OP) {
            n->sync_due = 1;
        }
    } else if (m.kind == NADIR_RWBUS_CMD && m.node == n->id &&
               n->nmt == NADIR_RWBUS_HB_OP) {
        /* RPDOs are processed only when operational (CiA 301 §7.3.2.2) */
        n->rx_cmds++;
        if (m.u.cmd.mode != n->mode) {
            n->integ = 0.0;
        }
        n->mode = m.u.cmd.mode;
        n->seq = m.u.cmd.seq;
        n->setpoint = m.u.cmd.setpoint;
        n->timeout_s = m.u.cmd.timeout_s;
        n->t_cmd_ns = now_ns;
        n->have_cmd = 1;
        n->ack_due = 1;
        n->faults &= (uint8_t)~(NADIR_RWBUS_WF_CMD_TIMEOUT |
                                NADIR_RWBUS_WF_CMD_REJECTED);
    }
}

/* ---- physics ----------------------------------------------------------- */

static void physics(rw_node_t *n, double dt)
{
    const rw_node_cfg_t *c = &n->cfg;
    double i_max = c->max_torque_N_m / c->kt_N_m_A;
    double demand = 0.0, e, w0, w1, tf, target;
    int enabled = n->nmt == NADIR_RWBUS_HB_OP &&
                  !(n->faults & (NADIR_RWBUS_WF_OVERTEMP | NADIR_RWBUS_WF_STUCK));
    n->applied = enabled ? n->mode : NADIR_RWBUS_MODE_IDLE;
    switch (n->applied) {
    case NADIR_RWBUS_MODE_TORQUE:
        demand = nadir_wheel_clamp(n->setpoint, c->max_torque_N_m);
        break;
    case NADIR_RWBUS_MODE_SPEED:
        e = n->setpoint - n->omega_rad_s;
        demand = c->inertia_kg_m2 * (c->kp_1_s * e + c->ki_1_s2 * n->integ);
        if (fabs(demand) < c->max_torque_N_m || demand * e < 0.0) {
            n->integ += e * dt; /* conditional integration (anti-windup) */
        }
        demand = nadir_wheel_clamp(demand, c->max_torque_N_m);
        break;
    case NADIR_RWBUS_MODE_BRAKE:
        demand = nadir_wheel_clamp(-c->inertia_kg_m2 * c->kp_1_s * n->omega_rad_s,
                       c->max_torque_N_m);
        break;
    default:
        demand = 0.0;
        break;
    }
    if ((n->omega_rad_s >= c->max_speed_rad_s && demand > 0.0) ||
        (n->omega_rad_s <= -c->max_speed_rad_s && demand < 0.0)) {
        demand = 0.0; /* speed limit: torque pushing further is withheld */
    }
    n->demand_N_m = demand;
    target = demand / c->kt_N_m_A;
    n->current_A += (target - n->current_A) * (1.0 - exp(-dt / c->tau_current_s));
    n->torque_N_m = c->kt_N_m_A * n->current_A;
    if (fabs(n->current_A) > 1.5 * i_max) {
        n->faults |= NADIR_RWBUS_WF_OVERCURRENT;
    }
    /* rotor */
    w0 = n->omega_rad_s;
    if (n->inj & RW_INJ_STUCK) {
        w1 = 0.0;
    } else if (w0 == 0.0 && fabs(n->torque_N_m) <= c->coulomb_N_m) {
        w1 = 0.0; /* static friction holds it */
    } else {
        double s = w0 != 0.0 ? (w0 > 0.0 ? 1.0 : -1.0)
                             : (n->torque_N_m > 0.0 ? 1.0 : -1.0);
        tf = c->coulomb_N_m * s + c->viscous_N_m_s * w0;
        w1 = w0 + dt * (n->torque_N_m - tf) / c->inertia_kg_m2;
        /* friction stops the rotor, it never reverses it */
        if (w0 != 0.0 && w1 * w0 < 0.0 && fabs(n->torque_N_m) <= c->coulomb_N_m) {
            w1 = 0.0;
        }
    }
    n->omega_rad_s = w1;
    /* firmware: stuck rotor */
    if (fabs(target) > RW_NODE_STUCK_SHARE * i_max &&
        fabs(n->omega_rad_s) < RW_NODE_STUCK_SPEED) {
        n->t_stuck_s += dt;
        if (n->t_stuck_s >= RW_NODE_STUCK_S) {
            n->faults |= NADIR_RWBUS_WF_STUCK;
        }
    } else if (!(n->faults & NADIR_RWBUS_WF_STUCK)) {
        n->t_stuck_s = 0.0;
    }
    /* temperature */
    if (n->inj & RW_INJ_OVERTEMP) {
        n->temp_C = RW_NODE_OVERTEMP_INJ_C;
    } else {
        double p = WINDING_OHM * n->current_A * n->current_A +
                   fabs(n->torque_N_m * n->omega_rad_s) * 0.1;
        double goal = c->temp_amb_C + THERMAL_K_W * p;
        n->temp_C += (goal - n->temp_C) * (1.0 - exp(-dt / THERMAL_TAU_S));
    }
    if (n->temp_C > c->max_temp_C) {
        n->faults |= NADIR_RWBUS_WF_OVERTEMP;
    } else if (n->temp_C < c->max_temp_C - RW_NODE_TEMP_HYST_C) {
        n->faults &= (uint8_t)~NADIR_RWBUS_WF_OVERTEMP;
    }
    if (fabs(n->omega_rad_s) > 1.05 * c->max_speed_rad_s) {
        n->faults |= NADIR_RWBUS_WF_OVERSPEED;
    } else {
        n->faults &= (uint8_t)~NADIR_RWBUS_WF_OVERSPEED;
    }
    if (c->bus_V < UNDERVOLT_V) {
        n->faults |= NADIR_RWBUS_WF_UNDERVOLT;
    } else {
        n->faults &= (uint8_t)~NADIR_RWBUS_WF_UNDERVOLT;
    }
}

/* ---- protocol output --------------------------------------------------- */

static void send(rw_node_t *n, const nadir_rwbus_msg_t *m, nadir_can_tx_fn tx,
                 void *ctx)
{
    nadir_can_frame_t f;
    if (nadir_rwbus_encode(m, &f) != 0) {
        n->tx_errors++;
        return;
    }
    if (tx(ctx, &f) < 0) {
        n->tx_errors++;
    } else {
        n->tx_frames++;
    }
}

static void status_msg(const rw_node_t *n, nadir_rwbus_msg_t *m)
{
    m->kind = NADIR_RWBUS_STATUS;
    m->node = n->id;
    m->u.status.speed_rad_s = nadir_wheel_clamp(n->omega_rad_s, 800.0);
    m->u.status.current_A = nadir_wheel_clamp(n->current_A, 20.0);
    m->u.status.echo_seq = n->seq;
    m->u.status.mode = n->applied;
    m->u.status.faults = n->faults;
}

static void send_status(rw_node_t *n, nadir_can_tx_fn tx, void *ctx)
{
    nadir_rwbus_msg_t m;
    nadir_can_frame_t f;
    status_msg(n, &m);
    if ((n->inj & RW_INJ_CORRUPT) && (n->corrupt_n++ & 1u) &&
        nadir_rwbus_encode(&m, &f) == 0) {
        /* four kinds of defect in turn: DLC, mode, reserved bits, range */
        switch ((n->corrupt_n / 2u) % 4u) {
        case 0: f.dlc = 7; break;
        case 1: f.data[6] = 0x0E; break;
        case 2: f.data[6] |= 0x80; break;
        default: f.data[0] = 0xFF; f.data[1] = 0xFF; f.data[2] = 0x7F; break;
        }
        if (tx(ctx, &f) < 0) n->tx_errors++; else n->tx_frames++;
        return;
    }
    send(n, &m, tx, ctx);
}

static uint16_t emcy_code(uint8_t bit)
{
    switch (bit) {
    case NADIR_RWBUS_WF_OVERSPEED: return NADIR_RWBUS_EMCY_OVERSPEED;
    case NADIR_RWBUS_WF_OVERTEMP: return NADIR_RWBUS_EMCY_TEMP;
    case NADIR_RWBUS_WF_STUCK: return NADIR_RWBUS_EMCY_STUCK;
    case NADIR_RWBUS_WF_OVERCURRENT: return NADIR_RWBUS_EMCY_CURRENT;
    case NADIR_RWBUS_WF_CMD_TIMEOUT: return NADIR_RWBUS_EMCY_RPDO_TIMEOUT;
    case NADIR_RWBUS_WF_CMD_REJECTED: return NADIR_RWBUS_EMCY_PDO_LENGTH;
    case NADIR_RWBUS_WF_BUS_PASSIVE: return NADIR_RWBUS_EMCY_CAN_PASSIVE;
    default: return NADIR_RWBUS_EMCY_VOLTAGE;
    }
}

/* CiA 301 object 1001h error register bits for a wheel fault bit */
static uint8_t error_register(uint8_t faults)
{
    uint8_t r = faults ? 0x01u : 0x00u;                        /* generic */
    if (faults & NADIR_RWBUS_WF_OVERCURRENT) r |= 0x02u;       /* current */
    if (faults & NADIR_RWBUS_WF_UNDERVOLT) r |= 0x04u;         /* voltage */
    if (faults & NADIR_RWBUS_WF_OVERTEMP) r |= 0x08u;          /* temperature */
    if (faults & (NADIR_RWBUS_WF_CMD_TIMEOUT | NADIR_RWBUS_WF_CMD_REJECTED |
                  NADIR_RWBUS_WF_BUS_PASSIVE)) r |= 0x10u;     /* communication */
    if (faults & (NADIR_RWBUS_WF_STUCK | NADIR_RWBUS_WF_OVERSPEED)) r |= 0x20u;
    return r;
}

static void send_emcy(rw_node_t *n, nadir_can_tx_fn tx, void *ctx)
{
    nadir_rwbus_msg_t m;
    uint8_t fresh = (uint8_t)(n->faults & ~n->announced);
    unsigned b;
    m.kind = NADIR_RWBUS_EMCY;
    m.node = n->id;
    m.u.emcy.error_register = error_register(n->faults);
    m.u.emcy.faults = n->faults;
    if (fresh) {
        for (b = 0; b < 8u; b++) { /* one EMCY per new fault */
            uint8_t bit = (uint8_t)(1u << b);
            if (fresh & bit) {
                m.u.emcy.code = emcy_code(bit);
                send(n, &m, tx, ctx);
            }
        }
    } else if (n->faults == 0 && n->announced != 0) {
        m.u.emcy.code = NADIR_RWBUS_EMCY_RESET;
        send(n, &m, tx, ctx);
    }
    n->announced = n->faults;
}

void rw_node_step(rw_node_t *n, uint64_t now_ns, nadir_can_tx_fn tx,
                  void *ctx)
{
    nadir_rwbus_msg_t m;
    double left;
    unsigned k, steps;
    if (n == NULL || tx == NULL || now_ns < n->t_phys_ns) {
        return;
    }
    /* command timeout: coast (CiA 301 calls it an RPDO timeout) */
    if (n->nmt == NADIR_RWBUS_HB_OP && n->have_cmd &&
        n->mode != NADIR_RWBUS_MODE_IDLE &&
        (double)(now_ns - n->t_cmd_ns) * 1e-9 > n->timeout_s) {
        n->mode = NADIR_RWBUS_MODE_IDLE;
        n->faults |= NADIR_RWBUS_WF_CMD_TIMEOUT;
    }
    left = (double)(now_ns - n->t_phys_ns) * 1e-9;
    if (left > RW_NODE_CATCHUP_S) {
        n->skipped_steps++;
        left = RW_NODE_CATCHUP_S;
    }
    steps = (unsigned)ceil(left / RW_NODE_DT_MAX_S);
    for (k = 0; k < steps; k++) { /* <= RW_NODE_CATCHUP_S / DT_MAX steps */
        physics(n, left / steps);
    }
    n->t_phys_ns = now_ns;

    if (n->inj & RW_INJ_SILENT) {
        n->announced = n->faults;
        n->ack_due = n->sync_due = 0;
        n->boot_pending = 0;
        n->t_hb_ns = n->t_status_ns = n->t_hk_ns = now_ns;
        return;
    }
    if (n->boot_pending) {
        n->boot_pending = 0;
        m.kind = NADIR_RWBUS_HEARTBEAT;
        m.node = n->id;
        m.u.hb.state = NADIR_RWBUS_HB_BOOTUP;
        send(n, &m, tx, ctx);
        n->t_hb_ns = now_ns;
    }
    if (now_ns - n->t_hb_ns >= n->cfg.heartbeat_period_ns) {
        n->t_hb_ns = now_ns;
        m.kind = NADIR_RWBUS_HEARTBEAT;
        m.node = n->id;
        m.u.hb.state = n->nmt;
        send(n, &m, tx, ctx);
    }
    if (n->nmt != NADIR_RWBUS_HB_STOPPED) {
        send_emcy(n, tx, ctx);
    }
    if (n->nmt != NADIR_RWBUS_HB_OP) {
        return;
    }
    if (n->cfg.sync_mode ? n->sync_due
                         : (now_ns - n->t_status_ns >= n->cfg.status_period_ns ||
                            (n->ack_due && now_ns - n->t_status_ns >=
                                               NADIR_RWBUS_STATUS_INHIBIT_NS))) {
        n->t_status_ns = now_ns;
        n->ack_due = n->sync_due = 0;
        send_status(n, tx, ctx);
    }
    if (now_ns - n->t_hk_ns >= n->cfg.hk_period_ns) {
        n->t_hk_ns = now_ns;
        m.kind = NADIR_RWBUS_HK;
        m.node = n->id;
        m.u.hk.temp_C = n->temp_C < -100.0 ? -100.0
                                           : (n->temp_C > 200.0 ? 200.0 : n->temp_C);
        m.u.hk.bus_V = n->cfg.bus_V - 0.1 * fabs(n->current_A);
        m.u.hk.torque_N_m = nadir_wheel_clamp(n->torque_N_m, 0.3);
        m.u.hk.tx_errors = 0;
        m.u.hk.rx_errors = 0;
        send(n, &m, tx, ctx);
    }
    if (n->inj & RW_INJ_BABBLE) {
        uint64_t ms = (now_ns - n->t_babble_ns) / 1000000ULL;
        unsigned cnt = (unsigned)(ms > 8u ? 8u : ms) * RW_NODE_BABBLE_PER_MS;
        if (ms > 0) {
            n->t_babble_ns = now_ns;
        }
        status_msg(n, &m);
        for (k = 0; k < cnt; k++) { /* <= 64 frames a step */
            send(n, &m, tx, ctx);
        }
    } else {
        n->t_babble_ns = now_ns;
    }
}
