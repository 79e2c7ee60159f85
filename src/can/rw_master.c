/*
 * rw_master.c - flight-side state machine and supervision of the wheels.
 *
 * Faults are kept as "last seen" times per bit: a condition observed in a
 * frame (a wheel fault bit, an EMCY, a malformed frame, an unexpected
 * boot-up, a babbling window, a bus error, an implausible value, another
 * master's frame) refreshes its time, and the bit is reported while the
 * last sighting is younger than cfg.fault_hold_ns.  SILENT and UNTRUSTED
 * are live: SILENT is set by the timers and cleared by the next valid
 * frame, UNTRUSTED is set by an implausible frame, a foreign command or a
 * silence and cleared only by the recovery procedure (rw_master.h).
 * Rising and falling edges of the reported set become events at each tick.
 */
#include "rw_master.h"

#include <errno.h>
#include <math.h>

#ifndef ENETDOWN
#define ENETDOWN 100 /* POSIX; Linux value, for C99 libraries without it */
#endif
#ifndef EINVAL
#define EINVAL 22
#endif

void nadir_rw_master_cfg_default(nadir_rw_master_cfg_t *cfg)
{
    size_t i;
    if (cfg == NULL) {
        return;
    }
    cfg->status_period_ns = NADIR_RWBUS_STATUS_PERIOD_NS;
    cfg->heartbeat_period_ns = NADIR_RWBUS_HEARTBEAT_PERIOD_NS;
    cfg->silent_periods = 3;
    cfg->retry_ns = 1000000000ULL;
    cfg->fault_hold_ns = 1000000000ULL;
    cfg->babble_window_ns = 100000000ULL;
    cfg->babble_frames = 60;
    cfg->max_temp_C = 80.0;
    cfg->max_speed_rad_s = 0.0;
    cfg->use_sync = 0;
    for (i = 0; i < NADIR_MAX_WHEELS; i++) {
        nadir_rw_sheet_t *h = &cfg->sheet[i];
        h->max_speed_rad_s = 600.0;
        h->max_torque_N_m = 5e-3;
        h->inertia_kg_m2 = 1e-4;
        h->max_current_A = 1.0;
        h->min_bus_V = 10.0;
        h->max_bus_V = 45.0;
        h->min_temp_C = -60.0;
        h->max_temp_C = 150.0;
    }
    cfg->overspeed_margin = 0.05;
    cfg->speed_margin = 0.25;
    cfg->accel_margin = 2.0;
    cfg->jitter_ns = 50000000ULL;
    cfg->recover_statuses = 10;
    cfg->recover_heartbeats = 2;
}

static void push_event(nadir_rw_master_t *m, uint64_t t, uint8_t node,
                       uint8_t kind, uint16_t code, uint32_t faults)
{
    nadir_rw_event_t *e;
    if (m->ev_count == NADIR_RW_EVENTS) { /* drop the oldest */
        m->ev_head = (m->ev_head + 1u) % NADIR_RW_EVENTS;
        m->ev_count--;
        m->c.events_lost++;
    }
    e = &m->ev[(m->ev_head + m->ev_count) % NADIR_RW_EVENTS];
    e->t_ns = t;
    e->node = node;
    e->kind = kind;
    e->code = code;
    e->faults = faults;
    m->ev_count++;
}

static void observe(nadir_rw_wheel_t *w, uint32_t bits, uint64_t now)
{
    unsigned b;
    for (b = 0; b < NADIR_RW_N_FAULT_BITS; b++) {
        if (bits & (UINT32_C(1) << b)) {
            w->t_fault_ns[b] = now;
            w->seen |= UINT32_C(1) << b;
        }
    }
}

static uint32_t reported(const nadir_rw_master_t *m, const nadir_rw_wheel_t *w,
                         uint64_t now)
{
    uint32_t f = 0;
    unsigned b;
    for (b = 0; b < NADIR_RW_N_FAULT_BITS; b++) {
        uint32_t bit = UINT32_C(1) << b;
        if ((w->seen & bit) && now - w->t_fault_ns[b] <= m->cfg.fault_hold_ns) {
            f |= bit;
        }
    }
    if (w->silent) {
        f |= NADIR_WHEEL_FAULT_SILENT;
    }
    if (w->untrusted) {
        f |= NADIR_WHEEL_FAULT_UNTRUSTED;
    }
    if (m->bus_off || (m->bus_fault_seen &&
                       now - m->t_bus_fault_ns <= m->cfg.fault_hold_ns)) {
        f |= NADIR_WHEEL_FAULT_BUS;
    }
    return f;
}

/* the state the flight software sees: FAILED while untrusted */
static nadir_wheel_state_t shown(const nadir_rw_wheel_t *w)
{
    return w->untrusted ? NADIR_WHEEL_STATE_FAILED : w->st.state;
}

/* st.state is the wheel's state on the wire; an event when the shown
 * state changes */
static void set_state(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                      nadir_wheel_state_t s, uint64_t now)
{
    nadir_wheel_state_t before = shown(w);
    if (w->st.state != s) {
        w->st.state = s;
        if (s == NADIR_WHEEL_STATE_OP) {
            w->t_op_ns = now;
        }
    }
    if (shown(w) != before) {
        push_event(m, now, (uint8_t)(i + 1u), NADIR_RW_EV_STATE,
                   (uint16_t)shown(w), reported(m, w, now));
    }
}

/* the wheel cannot be trusted: FAILED until the recovery procedure */
static void distrust(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                     uint64_t now)
{
    nadir_wheel_state_t before = shown(w);
    w->untrusted = 1;
    w->phase = 0;
    w->reset_soon = 1;
    w->good_statuses = w->good_hbs = 0;
    if (shown(w) != before) {
        push_event(m, now, (uint8_t)(i + 1u), NADIR_RW_EV_STATE,
                   (uint16_t)NADIR_WHEEL_STATE_FAILED, reported(m, w, now));
    }
}

/* an implausible frame: its bits, an event, the wheel distrusted */
static void implausible(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                        uint32_t bits, uint16_t can_id, uint64_t now)
{
    observe(w, bits, now);
    w->c.implausible++;
    m->c.implausible++;
    push_event(m, now, (uint8_t)(i + 1u), NADIR_RW_EV_IMPLAUSIBLE, can_id, bits);
    distrust(m, w, i, now);
    w->full = 1;
}

/* recovery: enough plausible statuses and operational heartbeats after the
 * boot-up that answered our reset (phase 2), or enough plausible statuses
 * continuing what it said before a short silence (phase 3) */
static void maybe_recovered(nadir_rw_master_t *m, nadir_rw_wheel_t *w,
                            size_t i, uint64_t now)
{
    if (w->untrusted && w->st.state == NADIR_WHEEL_STATE_OP &&
        w->good_statuses >= m->cfg.recover_statuses &&
        (w->phase == 3 ||
         (w->phase == 2 && w->good_hbs >= m->cfg.recover_heartbeats))) {
        w->untrusted = 0;
        w->full = 0;
        w->phase = 0;
        w->reset_soon = 0;
        w->c.recoveries++;
        push_event(m, now, (uint8_t)(i + 1u), NADIR_RW_EV_STATE,
                   (uint16_t)shown(w), reported(m, w, now));
    }
}

static int send(nadir_rw_master_t *m, const nadir_rwbus_msg_t *msg,
                uint64_t now)
{
    nadir_can_frame_t f;
    int rc;
    if (nadir_rwbus_encode(msg, &f) != 0) {
        return -EINVAL; /* cannot happen for validated input */
    }
    rc = m->tx(m->tx_ctx, &f);
    if (rc < 0) {
        m->c.tx_errors++;
        m->c.last_tx_error = rc;
        m->t_bus_fault_ns = now;
        m->bus_fault_seen = 1;
        return rc;
    }
    m->c.tx_frames++;
    return 0;
}

static int send_nmt(nadir_rw_master_t *m, unsigned node, unsigned cs,
                    uint64_t now)
{
    nadir_rwbus_msg_t msg;
    msg.kind = NADIR_RWBUS_NMT;
    msg.node = 0;
    msg.u.nmt.cs = (uint8_t)cs;
    msg.u.nmt.target = (uint8_t)node;
    return send(m, &msg, now);
}

int nadir_rw_master_init(nadir_rw_master_t *m,
                         const nadir_rw_master_cfg_t *cfg,
                         size_t n, nadir_can_tx_fn tx,
                         void *tx_ctx, uint64_t now_ns)
{
    nadir_rw_master_cfg_t c;
    size_t i;
    unsigned b;
    if (m == NULL || tx == NULL) {
        return -EINVAL;
    }
    if (cfg == NULL) {
        nadir_rw_master_cfg_default(&c);
    } else {
        c = *cfg;
    }
    if (c.status_period_ns == 0 || c.heartbeat_period_ns == 0 ||
        c.silent_periods == 0 || c.retry_ns == 0 ||
        c.babble_window_ns == 0 || c.babble_frames == 0 ||
        !isfinite(c.max_temp_C) || c.max_temp_C <= 0.0 ||
        !isfinite(c.max_speed_rad_s) || c.max_speed_rad_s < 0.0 ||
        !(c.overspeed_margin >= 0.0 && c.overspeed_margin <= 10.0) ||
        !(c.speed_margin >= 0.0 && c.speed_margin <= 10.0) ||
        !(c.accel_margin >= 1.0 && c.accel_margin <= 100.0) ||
        c.jitter_ns > 1000000000ULL ||
        c.recover_statuses == 0 || c.recover_statuses > 1000u ||
        c.recover_heartbeats == 0 || c.recover_heartbeats > 1000u) {
        return -EINVAL;
    }
    if (n == 0 || n > NADIR_MAX_WHEELS) {
        return -E2BIG;
    }
    for (i = 0; i < n; i++) {
        const nadir_rw_sheet_t *h = &c.sheet[i];
        /* the comparisons are false for NaN: refused */
        if (!(h->max_speed_rad_s > 0.0 && h->max_speed_rad_s <= 1e5) ||
            !(h->max_torque_N_m > 0.0 && h->max_torque_N_m <= 1e3) ||
            !(h->inertia_kg_m2 > 0.0 && h->inertia_kg_m2 <= 1e3) ||
            !(h->max_current_A > 0.0 && h->max_current_A <= 1e4) ||
            !(h->min_bus_V >= 0.0 && h->max_bus_V > h->min_bus_V &&
              h->max_bus_V <= 1e4) ||
            !(h->min_temp_C >= -273.15 && h->max_temp_C > h->min_temp_C &&
              h->max_temp_C <= 1e4)) {
            return -EINVAL;
        }
    }
    m->cfg = c;
    m->n = n;
    m->tx = tx;
    m->tx_ctx = tx_ctx;
    for (i = 0; i < NADIR_RWBUS_N_KINDS; i++) {
        m->stats.accepted[i] = 0;
    }
    for (i = 0; i < NADIR_RWBUS_N_REJ; i++) {
        m->stats.rejected[i] = 0;
    }
    m->c.tx_frames = m->c.tx_errors = m->c.rx_frames = 0;
    m->c.foreign = m->c.unconfigured = m->c.bus_events = 0;
    m->c.foreign_cmd = m->c.foreign_nmt = m->c.foreign_sync = 0;
    m->c.implausible = 0;
    m->t_foreign_ev_ns = 0;
    m->foreign_ev_seen = 0;
    m->c.events_lost = 0;
    m->c.last_tx_error = 0;
    m->t_open_ns = now_ns;
    m->t_bus_fault_ns = 0;
    m->bus_fault_seen = 0;
    m->bus_off = 0;
    m->t_bus_off_ns = 0;
    m->bus_ev_flags = 0;
    m->t_bus_ev_ns = 0;
    m->sync_counter = 0;
    m->ev_head = m->ev_count = 0;
    for (i = 0; i < NADIR_MAX_WHEELS; i++) {
        nadir_rw_wheel_t *w = &m->w[i];
        w->st.state = NADIR_WHEEL_STATE_UNKNOWN;
        w->st.faults = 0;
        w->st.speed_rad_s = w->st.torque_N_m = w->st.current_A = 0.0;
        w->st.temp_C = w->st.bus_V = 0.0;
        w->st.echo_seq = 0;
        w->st.t_status_ns = 0;
        w->c.frames = w->c.bad_frames = w->c.reboots = w->c.silences = 0;
        w->c.emcys = w->c.babbles = w->c.cmds_sent = w->c.cmds_skipped = 0;
        w->c.implausible = w->c.foreign = w->c.recoveries = w->c.resets = 0;
        w->sheet = c.sheet[i];
        w->spd_ref = 0.0;
        w->t_spd_ns = 0;
        for (b = 0; b < NADIR_RW_ECHO_RING; b++) {
            w->ring_seq[b] = w->ring_mode[b] = 0;
        }
        w->ring_n = w->ring_head = 0;
        w->booted = 0;
        w->untrusted = 0;
        w->full = 0;
        w->phase = 0;
        w->reset_soon = 0;
        w->good_statuses = w->good_hbs = 0;
        w->t_heard_ns = w->t_hb_ns = w->t_op_ns = 0;
        w->t_nmt_ns = w->t_reset_ns = 0;
        w->t_win_ns = now_ns;
        for (b = 0; b < NADIR_RW_N_FAULT_BITS; b++) {
            w->t_fault_ns[b] = 0;
        }
        w->seen = w->reported = 0;
        w->seq_sent = 0;
        w->win_frames = 0;
        w->wheel_faults = 0;
        w->have_seq = 0;
        w->want_op = 1;
        w->silent = 0;
        w->nmt_pending = 0;
    }
    return 0;
}

uint32_t nadir_rw_master_map_wheel_faults(uint8_t wf)
{
    uint32_t f = 0;
    if (wf & NADIR_RWBUS_WF_OVERSPEED) {
        f |= NADIR_WHEEL_FAULT_OVERSPEED;
    }
    if (wf & NADIR_RWBUS_WF_OVERTEMP) {
        f |= NADIR_WHEEL_FAULT_OVERTEMP;
    }
    if (wf & NADIR_RWBUS_WF_STUCK) {
        f |= NADIR_WHEEL_FAULT_STUCK;
    }
    if (wf & NADIR_RWBUS_WF_OVERCURRENT) {
        f |= NADIR_WHEEL_FAULT_OVERCURRENT;
    }
    if (wf & NADIR_RWBUS_WF_CMD_TIMEOUT) {
        f |= NADIR_WHEEL_FAULT_CMD_TIMEOUT;
    }
    if (wf & NADIR_RWBUS_WF_CMD_REJECTED) {
        f |= NADIR_WHEEL_FAULT_BAD_FRAMES;
    }
    if (wf & NADIR_RWBUS_WF_BUS_PASSIVE) {
        f |= NADIR_WHEEL_FAULT_BUS;
    }
    /* UNDERVOLT has no bit of its own: it comes with an EMCY */
    return f;
}

uint32_t nadir_rw_master_map_emcy(uint16_t code)
{
    switch (code) {
    case NADIR_RWBUS_EMCY_RESET: return 0;
    case NADIR_RWBUS_EMCY_CURRENT: return NADIR_WHEEL_FAULT_OVERCURRENT;
    case NADIR_RWBUS_EMCY_TEMP: return NADIR_WHEEL_FAULT_OVERTEMP;
    case NADIR_RWBUS_EMCY_STUCK: return NADIR_WHEEL_FAULT_STUCK;
    case NADIR_RWBUS_EMCY_OVERSPEED: return NADIR_WHEEL_FAULT_OVERSPEED;
    case NADIR_RWBUS_EMCY_PDO_LENGTH: return NADIR_WHEEL_FAULT_BAD_FRAMES;
    case NADIR_RWBUS_EMCY_RPDO_TIMEOUT: return NADIR_WHEEL_FAULT_CMD_TIMEOUT;
    default:
        /* 81xx: communication (CiA 301 Table 21) */
        return (code & 0xFF00u) == 0x8100u ? NADIR_WHEEL_FAULT_BUS : 0;
    }
}

/* configured wheel index a frame claims to come from, or -1 */
static int claimed_wheel(const nadir_rw_master_t *m, const nadir_can_frame_t *f)
{
    uint32_t fc = f->id & 0x780u, node = f->id & 0x7Fu;
    if (f->flags != 0 || f->id > 0x7FFu) {
        return -1;
    }
    if (fc != NADIR_RWBUS_FC_EMCY && fc != NADIR_RWBUS_FC_STATUS &&
        fc != NADIR_RWBUS_FC_HK && fc != NADIR_RWBUS_FC_HEARTBEAT) {
        return -1;
    }
    if (node < 1u || node > m->n) {
        return -1;
    }
    return (int)node - 1;
}

/* A frame with one of the master's own identifiers (NMT 0x000, SYNC 0x080,
 * command 0x200 + n), valid or not: this master never receives its own
 * frames (SocketCAN does not loop a socket's frames back to it), so it
 * comes from another master.  Returns 1 if it was one. */
static int rx_foreign(nadir_rw_master_t *m, const nadir_can_frame_t *f,
                      uint64_t now)
{
    uint32_t id = f->id, target;
    size_t i, lo, hi;
    if (f->flags != 0 || id > 0x7FFu) {
        return 0;
    }
    if (id == NADIR_RWBUS_ID_NMT) {
        m->c.foreign_nmt++;
        target = f->dlc >= 2u ? f->data[1] : 0u;
    } else if (id == NADIR_RWBUS_ID_SYNC) {
        m->c.foreign_sync++;
        target = 0;
    } else if ((id & 0x780u) == NADIR_RWBUS_FC_CMD && (id & 0x7Fu) != 0u) {
        m->c.foreign_cmd++;
        target = id & 0x7Fu;
    } else {
        return 0;
    }
    m->c.foreign++;
    if (target > m->n) {
        return 1; /* for a node we do not have */
    }
    lo = target == 0 ? 0 : (size_t)target - 1u;
    hi = target == 0 ? m->n : (size_t)target;
    for (i = lo; i < hi; i++) {
        nadir_rw_wheel_t *w = &m->w[i];
        w->c.foreign++;
        observe(w, NADIR_WHEEL_FAULT_FOREIGN, now);
        if ((id & 0x780u) == NADIR_RWBUS_FC_CMD) {
            /* someone else may be driving it: not trusted */
            distrust(m, w, i, now);
            w->full = 1;
        }
    }
    /* one event per hold time: a flood must not flush the log */
    if (!m->foreign_ev_seen || now - m->t_foreign_ev_ns > m->cfg.fault_hold_ns) {
        m->foreign_ev_seen = 1;
        m->t_foreign_ev_ns = now;
        push_event(m, now, (uint8_t)(target > 255u ? 0u : target),
                   NADIR_RW_EV_FOREIGN, (uint16_t)id, NADIR_WHEEL_FAULT_FOREIGN);
    }
    return 1;
}

/* a wheel back from a silence that is no longer operational has lost its
 * state: the full procedure */
static void lost_op(nadir_rw_wheel_t *w)
{
    if (w->untrusted && w->phase == 3) {
        w->phase = 0;
        w->full = 1;
        w->reset_soon = 1;
    }
}

static void rx_heartbeat(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                         uint8_t hb, uint64_t now)
{
    int asked;
    w->t_hb_ns = now;
    switch (hb) {
    case NADIR_RWBUS_HB_BOOTUP:
        /* expected after power-up (still UNKNOWN) or a reset we sent */
        asked = w->t_reset_ns != 0 && now - w->t_reset_ns <= m->cfg.retry_ns;
        if (w->st.state != NADIR_WHEEL_STATE_UNKNOWN && !asked) {
            w->c.reboots++;
            observe(w, NADIR_WHEEL_FAULT_REBOOT, now);
        }
        if (w->untrusted) {
            if (asked && w->phase == 1) {
                /* the answer to our recovery reset: start counting */
                w->phase = 2;
                w->good_statuses = w->good_hbs = 0;
            } else {
                /* a boot-up nobody asked for (or another node taking the
                 * id) does not clear FAILED: reset it ourselves */
                w->phase = 0;
                w->reset_soon = 1;
                w->full = 1;
            }
        }
        w->t_reset_ns = 0;
        w->have_seq = 0;
        w->ring_n = 0;
        w->booted = 1;
        set_state(m, w, i, NADIR_WHEEL_STATE_BOOT, now);
        /* nothing to configure: start it at once if wanted */
        w->nmt_pending = w->want_op;
        w->t_nmt_ns = 0;
        break;
    case NADIR_RWBUS_HB_PREOP:
        /* a start sent less than a heartbeat period ago may still be on
         * its way: keep BOOT until the wheel confirms or the timer resends */
        if (w->st.state != NADIR_WHEEL_STATE_BOOT ||
            now - w->t_nmt_ns > m->cfg.heartbeat_period_ns) {
            set_state(m, w, i, NADIR_WHEEL_STATE_PREOP, now);
        }
        w->nmt_pending = w->want_op;
        lost_op(w);
        break;
    case NADIR_RWBUS_HB_OP:
        set_state(m, w, i, NADIR_WHEEL_STATE_OP, now);
        w->nmt_pending = 0;
        if (w->untrusted && w->phase == 2) {
            w->good_hbs++;
            maybe_recovered(m, w, i, now);
        }
        break;
    default: /* stopped */
        set_state(m, w, i, NADIR_WHEEL_STATE_STOPPED, now);
        lost_op(w);
        w->nmt_pending = w->want_op;
        break;
    }
}

/* index of the newest command sent whose sequence byte is seq, or -1 */
static int ring_find(const nadir_rw_wheel_t *w, uint8_t seq)
{
    unsigned k;
    for (k = 1; k <= w->ring_n; k++) {
        unsigned j = (w->ring_head + NADIR_RW_ECHO_RING - k) % NADIR_RW_ECHO_RING;
        if (w->ring_seq[j] == seq) {
            return (int)j;
        }
    }
    return -1;
}

static void ring_push(nadir_rw_wheel_t *w, uint8_t seq, uint8_t mode)
{
    w->ring_seq[w->ring_head] = seq;
    w->ring_mode[w->ring_head] = mode;
    w->ring_head = (uint8_t)((w->ring_head + 1u) % NADIR_RW_ECHO_RING);
    if (w->ring_n < NADIR_RW_ECHO_RING) {
        w->ring_n++;
    }
}

/* plausibility of a status against the data sheet and what was sent;
 * returns the NADIR_WHEEL_FAULT_IMPL_* / MODE / ECHO bits it violates */
static uint32_t check_status(const nadir_rw_master_t *m,
                             const nadir_rw_wheel_t *w,
                             const nadir_rwbus_status_t *s, uint64_t now)
{
    const nadir_rw_sheet_t *h = &w->sheet;
    uint32_t bad = 0;
    double v = fabs(s->speed_rad_s);
    if (v > h->max_speed_rad_s * (1.0 + m->cfg.speed_margin)) {
        bad |= NADIR_WHEEL_FAULT_IMPL_SPEED;
    }
    if (w->t_spd_ns != 0) {
        /* |dOmega| <= margin * (tau_max / J) * (dt + jitter) + 2 LSB */
        /* a time before the reference (a caller's clock that went back)
         * counts as the same time */
        double dt = (now > w->t_spd_ns ? (double)(now - w->t_spd_ns) * 1e-9 : 0.0) +
                    (double)m->cfg.jitter_ns * 1e-9;
        double lim = m->cfg.accel_margin * h->max_torque_N_m / h->inertia_kg_m2 *
                     dt + 2.0 * NADIR_RWBUS_SPEED_LSB;
        if (fabs(s->speed_rad_s - w->spd_ref) > lim) {
            bad |= NADIR_WHEEL_FAULT_IMPL_ACCEL;
        }
    }
    if (fabs(s->current_A) > h->max_current_A) {
        bad |= NADIR_WHEEL_FAULT_IMPL_CURRENT;
    }
    if (w->ring_n > 0) {
        int j = ring_find(w, s->echo_seq);
        if (j < 0) {
            bad |= NADIR_WHEEL_FAULT_ECHO;
        } else if (s->mode != NADIR_RWBUS_MODE_IDLE &&
                   s->mode != w->ring_mode[j]) {
            /* IDLE is always possible: timed out, latched fault, restart */
            bad |= NADIR_WHEEL_FAULT_MODE;
        }
    } else if (w->booted && s->mode != NADIR_RWBUS_MODE_IDLE) {
        /* a wheel that booted has applied no command since */
        bad |= NADIR_WHEEL_FAULT_MODE;
    }
    return bad;
}

static void rx_status(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                      const nadir_rwbus_status_t *s, uint64_t now)
{
    uint32_t bad = check_status(m, w, s, now);
    if (bad != 0) {
        /* not taken: the values stay the last plausible ones */
        implausible(m, w, i, bad,
                    (uint16_t)(NADIR_RWBUS_FC_STATUS + i + 1u), now);
        return;
    }
    if (w->ring_n == 0) {
        /* adopted (or just booted): what it applies now is its origin */
        ring_push(w, s->echo_seq, s->mode);
    }
    w->spd_ref = s->speed_rad_s;
    w->t_spd_ns = now;
    /* a node sends PDOs only when operational (CiA 301 §7.3.2.2) */
    set_state(m, w, i, NADIR_WHEEL_STATE_OP, now);
    w->nmt_pending = 0;
    w->st.t_status_ns = now;
    w->st.speed_rad_s = s->speed_rad_s;
    w->st.current_A = s->current_A;
    w->wheel_faults = s->faults;
    if (w->have_seq) {
        /* most recent sequence sent whose low byte is the echo */
        w->st.echo_seq = w->seq_sent -
                         (uint32_t)(uint8_t)((uint8_t)w->seq_sent - s->echo_seq);
    } else {
        w->st.echo_seq = s->echo_seq;
    }
    observe(w, nadir_rw_master_map_wheel_faults(s->faults), now);
    if ((m->cfg.max_speed_rad_s > 0.0 &&
         fabs(s->speed_rad_s) > m->cfg.max_speed_rad_s) ||
        fabs(s->speed_rad_s) > w->sheet.max_speed_rad_s *
                                   (1.0 + m->cfg.overspeed_margin)) {
        observe(w, NADIR_WHEEL_FAULT_OVERSPEED, now);
    }
    if (w->untrusted && (w->phase == 2 || w->phase == 3)) {
        w->good_statuses++;
        maybe_recovered(m, w, i, now);
    }
}

static void rx_hk(nadir_rw_master_t *m, nadir_rw_wheel_t *w, size_t i,
                  const nadir_rwbus_hk_t *h, uint64_t now)
{
    const nadir_rw_sheet_t *sh = &w->sheet;
    uint32_t bad = 0;
    if (h->bus_V < sh->min_bus_V || h->bus_V > sh->max_bus_V) {
        bad |= NADIR_WHEEL_FAULT_IMPL_VOLTAGE;
    }
    if (h->temp_C < sh->min_temp_C || h->temp_C > sh->max_temp_C) {
        bad |= NADIR_WHEEL_FAULT_IMPL_TEMP;
    }
    if (bad != 0) {
        implausible(m, w, i, bad, (uint16_t)(NADIR_RWBUS_FC_HK + i + 1u), now);
        return;
    }
    w->st.temp_C = h->temp_C;
    w->st.bus_V = h->bus_V;
    w->st.torque_N_m = h->torque_N_m;
    if (h->temp_C > m->cfg.max_temp_C) {
        observe(w, NADIR_WHEEL_FAULT_OVERTEMP, now);
    }
    if (h->tx_errors >= 128u || h->rx_errors >= 128u) {
        observe(w, NADIR_WHEEL_FAULT_BUS, now); /* wheel error-passive */
    }
}

void nadir_rw_master_rx(nadir_rw_master_t *m, const nadir_can_frame_t *f,
                        uint64_t now_ns)
{
    nadir_rwbus_msg_t msg;
    nadir_rw_wheel_t *w;
    int k;
    size_t i;
    if (m == NULL || f == NULL) {
        return;
    }
    m->c.rx_frames++;
    if (rx_foreign(m, f, now_ns)) {
        (void)nadir_rwbus_decode(f, &msg, NULL, &m->stats); /* counted */
        return;
    }
    k = claimed_wheel(m, f);
    if (k >= 0) {
        /* babbling: too many frames carrying its id, valid or not */
        w = &m->w[k];
        if (now_ns - w->t_win_ns >= m->cfg.babble_window_ns) {
            w->t_win_ns = now_ns;
            w->win_frames = 0;
        }
        w->win_frames++;
        if (w->win_frames > m->cfg.babble_frames) {
            if (w->win_frames == m->cfg.babble_frames + 1u) {
                w->c.babbles++;
            }
            observe(w, NADIR_WHEEL_FAULT_BUS, now_ns);
        }
    }
    if (nadir_rwbus_decode(f, &msg, NULL, &m->stats) != 0) {
        if (k >= 0) {
            m->w[k].c.bad_frames++;
            observe(&m->w[k], NADIR_WHEEL_FAULT_BAD_FRAMES, now_ns);
        }
        return;
    }
    if (msg.kind == NADIR_RWBUS_NMT || msg.kind == NADIR_RWBUS_SYNC ||
        msg.kind == NADIR_RWBUS_CMD) {
        return; /* cannot happen: rx_foreign took them */
    }
    if (msg.node > m->n) {
        m->c.unconfigured++;
        return;
    }
    i = (size_t)msg.node - 1u;
    w = &m->w[i];
    w->c.frames++;
    w->t_heard_ns = now_ns;
    /* frames arriving well after a bus-off prove the controller is back
     * even if its "restarted" report was lost (a controller in bus-off
     * receives nothing; restart-ms is 100 ms or more in practice) */
    if (m->bus_off && now_ns - m->t_bus_off_ns > m->cfg.heartbeat_period_ns) {
        m->bus_off = 0;
    }
    if (w->silent) {
        w->silent = 0;
        if (w->st.state == NADIR_WHEEL_STATE_FAILED) {
            /* what it says next decides; a status means OP */
            set_state(m, w, i, NADIR_WHEEL_STATE_UNKNOWN, now_ns);
        }
    }
    if (w->untrusted && w->phase != 2 && w->phase != 3 &&
        !(msg.kind == NADIR_RWBUS_HEARTBEAT &&
          msg.u.hb.state == NADIR_RWBUS_HB_BOOTUP)) {
        if (!w->full) {
            /* back from a silence shorter than the first reset, nothing
             * else against it: its next statuses must continue what it
             * said before (speed, echo, mode), recover_statuses of them */
            w->phase = 3;
            w->good_statuses = w->good_hbs = 0;
        } else {
            /* heard, but not through the procedure: reset it (when
             * allowed) */
            w->reset_soon = 1;
        }
    }
    switch (msg.kind) {
    case NADIR_RWBUS_HEARTBEAT:
        rx_heartbeat(m, w, i, msg.u.hb.state, now_ns);
        break;
    case NADIR_RWBUS_STATUS:
        rx_status(m, w, i, &msg.u.status, now_ns);
        break;
    case NADIR_RWBUS_HK:
        rx_hk(m, w, i, &msg.u.hk, now_ns);
        break;
    default: /* EMCY */
        w->c.emcys++;
        push_event(m, now_ns, msg.node, NADIR_RW_EV_EMCY, msg.u.emcy.code,
                   msg.u.emcy.faults);
        if (msg.u.emcy.code != NADIR_RWBUS_EMCY_RESET) {
            observe(w, NADIR_WHEEL_FAULT_EMCY |
                           nadir_rw_master_map_emcy(msg.u.emcy.code) |
                           nadir_rw_master_map_wheel_faults(msg.u.emcy.faults),
                    now_ns);
        }
        break;
    }
}

void nadir_rw_master_bus(nadir_rw_master_t *m, uint32_t flags,
                         uint64_t now_ns)
{
    uint8_t was_off;
    if (m == NULL || flags == 0) {
        return;
    }
    m->c.bus_events++;
    was_off = m->bus_off;
    if (flags & NADIR_RW_BUS_RESTARTED) {
        m->bus_off = 0;
    }
    if (flags & NADIR_RW_BUS_OFF) {
        m->bus_off = 1;
        m->t_bus_off_ns = now_ns;
    }
    if (flags & ~(uint32_t)(NADIR_RW_BUS_RESTARTED | NADIR_RW_BUS_WARNING)) {
        m->t_bus_fault_ns = now_ns;
        m->bus_fault_seen = 1;
    }
    /* one event per change of condition, and at most one per hold time
     * for a condition that repeats (a flood of error frames must not
     * flush the event log) */
    if (was_off != m->bus_off || flags != m->bus_ev_flags ||
        now_ns - m->t_bus_ev_ns > m->cfg.fault_hold_ns) {
        m->bus_ev_flags = flags;
        m->t_bus_ev_ns = now_ns;
        push_event(m, now_ns, 0, NADIR_RW_EV_BUS, (uint16_t)flags, 0);
    }
}

int nadir_rw_master_command(nadir_rw_master_t *m, const nadir_wheel_cmd_t *cmd,
                            uint64_t now_ns)
{
    nadir_rwbus_msg_t msg[NADIR_MAX_WHEELS];
    nadir_can_frame_t f;
    size_t i;
    int rc, first = 0;
    if (m == NULL || cmd == NULL || cmd->n > m->n) {
        return -EINVAL;
    }
    /* validate everything first: all or nothing */
    for (i = 0; i < cmd->n; i++) {
        nadir_wheel_mode_t mode = cmd->sp[i].mode;
        double sp = cmd->sp[i].setpoint;
        if (mode != NADIR_WHEEL_MODE_IDLE && mode != NADIR_WHEEL_MODE_SPEED &&
            mode != NADIR_WHEEL_MODE_TORQUE && mode != NADIR_WHEEL_MODE_BRAKE) {
            return -EINVAL;
        }
        if (!isfinite(sp) || !isfinite(cmd->timeout_s)) {
            return -EINVAL;
        }
        msg[i].kind = NADIR_RWBUS_CMD;
        msg[i].node = (uint8_t)(i + 1u);
        msg[i].u.cmd.mode = (uint8_t)mode;
        msg[i].u.cmd.seq = (uint8_t)(cmd->seq & 0xFFu);
        msg[i].u.cmd.setpoint = (mode == NADIR_WHEEL_MODE_SPEED ||
                                 mode == NADIR_WHEEL_MODE_TORQUE) ? sp : 0.0;
        msg[i].u.cmd.timeout_s = cmd->timeout_s;
        if (nadir_rwbus_encode(&msg[i], &f) != 0) {
            return -ERANGE;
        }
    }
    if (m->bus_off) {
        return -ENETDOWN;
    }
    for (i = 0; i < cmd->n; i++) {
        nadir_rw_wheel_t *w = &m->w[i];
        if (shown(w) != NADIR_WHEEL_STATE_OP) {
            w->c.cmds_skipped++;
            continue;
        }
        rc = send(m, &msg[i], now_ns);
        if (rc < 0) {
            if (first == 0) {
                first = rc;
            }
            continue;
        }
        w->c.cmds_sent++;
        w->seq_sent = cmd->seq;
        w->have_seq = 1;
        w->booted = 0;
        ring_push(w, msg[i].u.cmd.seq, msg[i].u.cmd.mode);
    }
    if (m->cfg.use_sync) {
        nadir_rwbus_msg_t s;
        m->sync_counter = (uint8_t)(m->sync_counter >= NADIR_RWBUS_SYNC_COUNTER_MAX
                                        ? 1u : m->sync_counter + 1u);
        s.kind = NADIR_RWBUS_SYNC;
        s.node = 0;
        s.u.sync.has_counter = 1;
        s.u.sync.counter = m->sync_counter;
        rc = send(m, &s, now_ns);
        if (rc < 0 && first == 0) {
            first = rc;
        }
    }
    return first;
}

static int is_silent(const nadir_rw_master_t *m, const nadir_rw_wheel_t *w,
                     uint64_t now)
{
    uint64_t hb_limit = (uint64_t)m->cfg.silent_periods *
                        m->cfg.heartbeat_period_ns;
    uint64_t st_limit = (uint64_t)m->cfg.silent_periods *
                        m->cfg.status_period_ns;
    uint64_t ref;
    if (w->t_heard_ns == 0) {
        return now - m->t_open_ns > hb_limit;
    }
    ref = w->t_hb_ns != 0 ? w->t_hb_ns : w->t_heard_ns;
    if (now - ref > hb_limit) {
        return 1;
    }
    if (w->st.state == NADIR_WHEEL_STATE_OP) {
        ref = w->st.t_status_ns > w->t_op_ns ? w->st.t_status_ns : w->t_op_ns;
        if (now - ref > st_limit) {
            return 1;
        }
    }
    return 0;
}

void nadir_rw_master_tick(nadir_rw_master_t *m, uint64_t now_ns)
{
    size_t i;
    if (m == NULL) {
        return;
    }
    for (i = 0; i < m->n; i++) {
        nadir_rw_wheel_t *w = &m->w[i];
        uint32_t f, set, cleared;
        if (!w->silent && is_silent(m, w, now_ns)) {
            w->silent = 1;
            w->c.silences++;
            w->nmt_pending = 0;
            w->t_nmt_ns = now_ns; /* first retry one retry_ns from now */
            set_state(m, w, i, NADIR_WHEEL_STATE_FAILED, now_ns);
            distrust(m, w, i, now_ns); /* back only through the procedure */
            w->reset_soon = 0;
        }
        if ((w->silent || w->untrusted) && w->phase != 2 && w->phase != 3) {
            /* try to bring it back: reset its communication (CiA 301
             * §7.2.8.3.1), which makes a live node send a boot-up.  A
             * silent wheel not at once: a reset stops the motor of a wheel
             * that may only have lost its transmitter; the flight software
             * sees FAILED first.  A wheel that is heard but not trusted:
             * as soon as a heartbeat period has passed since the last NMT
             * to it (a flood of lies resets it at most that often) */
            if (now_ns - w->t_nmt_ns >= m->cfg.retry_ns ||
                (w->reset_soon && !w->silent &&
                 now_ns - w->t_nmt_ns >= m->cfg.heartbeat_period_ns)) {
                w->t_nmt_ns = now_ns;
                w->t_reset_ns = now_ns;
                w->reset_soon = 0;
                w->phase = 1;
                w->full = 1; /* it will boot: the full procedure */
                w->c.resets++;
                (void)send_nmt(m, (unsigned)i + 1u,
                               NADIR_RWBUS_NMT_RESET_COMM, now_ns);
            }
        } else if (!w->silent && w->nmt_pending && w->want_op &&
                   (w->t_nmt_ns == 0 ||
                    now_ns - w->t_nmt_ns >= m->cfg.heartbeat_period_ns)) {
            w->t_nmt_ns = now_ns;
            (void)send_nmt(m, (unsigned)i + 1u, NADIR_RWBUS_NMT_START, now_ns);
        }
        f = reported(m, w, now_ns);
        set = f & ~w->reported;
        cleared = w->reported & ~f;
        if (set) {
            push_event(m, now_ns, (uint8_t)(i + 1u), NADIR_RW_EV_FAULT, 0, set);
        }
        if (cleared) {
            push_event(m, now_ns, (uint8_t)(i + 1u), NADIR_RW_EV_CLEAR, 0,
                       cleared);
        }
        w->reported = f;
    }
}

int nadir_rw_master_status(const nadir_rw_master_t *m, uint64_t now_ns,
                           nadir_wheel_status_t st[], size_t n)
{
    size_t i;
    if (m == NULL || (st == NULL && n > 0) || n > m->n) {
        return -EINVAL;
    }
    for (i = 0; i < n; i++) {
        st[i] = m->w[i].st;
        st[i].state = shown(&m->w[i]);
        st[i].faults = reported(m, &m->w[i], now_ns);
    }
    return 0;
}

int nadir_rw_master_nmt(nadir_rw_master_t *m, unsigned node, unsigned cs,
                        uint64_t now_ns)
{
    size_t i, lo, hi;
    if (m == NULL || node > m->n ||
        (cs != NADIR_RWBUS_NMT_START && cs != NADIR_RWBUS_NMT_STOP &&
         cs != NADIR_RWBUS_NMT_PREOP && cs != NADIR_RWBUS_NMT_RESET_NODE &&
         cs != NADIR_RWBUS_NMT_RESET_COMM)) {
        return -EINVAL;
    }
    lo = node == 0 ? 0 : (size_t)node - 1u;
    hi = node == 0 ? m->n : (size_t)node;
    for (i = lo; i < hi; i++) {
        nadir_rw_wheel_t *w = &m->w[i];
        w->t_nmt_ns = now_ns;
        if (cs == NADIR_RWBUS_NMT_START) {
            w->want_op = 1;
        } else if (cs == NADIR_RWBUS_NMT_STOP || cs == NADIR_RWBUS_NMT_PREOP) {
            w->want_op = 0;
            w->nmt_pending = 0;
            /* its statuses stop now: not a silence (its heartbeat confirms,
             * a status that still comes means OP) */
            if (w->st.state == NADIR_WHEEL_STATE_OP) {
                set_state(m, w, i, cs == NADIR_RWBUS_NMT_STOP
                                       ? NADIR_WHEEL_STATE_STOPPED
                                       : NADIR_WHEEL_STATE_PREOP, now_ns);
            }
        } else {
            w->want_op = 1;
            w->t_reset_ns = now_ns;
            if (w->untrusted) {
                w->phase = 1; /* its boot-up answers this reset */
                w->reset_soon = 0;
                w->full = 1;
            }
        }
    }
    return send_nmt(m, node, cs, now_ns);
}

size_t nadir_rw_master_events(nadir_rw_master_t *m, nadir_rw_event_t ev[],
                              size_t max)
{
    size_t k = 0;
    if (m == NULL || ev == NULL) {
        return 0;
    }
    while (k < max && m->ev_count > 0) { /* bounded by NADIR_RW_EVENTS */
        ev[k++] = m->ev[m->ev_head];
        m->ev_head = (m->ev_head + 1u) % NADIR_RW_EVENTS;
        m->ev_count--;
    }
    return k;
}
