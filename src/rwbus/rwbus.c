/*
 * rwbus.c - pure codec of the reaction-wheel bus (layouts: docs/rwbus.md).
 *
 * Little-endian fields are packed and unpacked byte by byte, so the code
 * does not depend on the host's byte order or alignment.  Scaling uses the
 * exact integer number of counts per unit (10^k): decoding divides the raw
 * count by it (one correctly rounded operation) and encoding multiplies and
 * rounds half away from zero, so encode(decode(raw)) == raw for every raw
 * value in range.
 */
#include "rwbus.h"

#include "adapter_errno.h"

#include <math.h>

/* counts per physical unit (the inverse of the LSBs in rwbus.h) */
static const double SPEED_PER = 1e4;      /* counts per rad/s */
static const double CURRENT_PER = 1e3;    /* counts per A */
static const double TORQUE_CMD_PER = 1e9; /* counts per N m */
static const double TORQUE_HK_PER = 1e5;  /* counts per N m */
static const double TIMEOUT_PER = 1e3;    /* counts per s */
static const double TEMP_PER = 1e2;       /* counts per degC */
static const double VOLT_PER = 1e3;       /* counts per V */

/* ---- byte packing ------------------------------------------------------ */

static uint32_t get_u(const uint8_t *p, unsigned nbytes)
{
    uint32_t v = 0;
    unsigned i;
    for (i = nbytes; i > 0; i--) { /* bounded by nbytes <= 4 */
        v = (v << 8) | p[i - 1];
    }
    return v;
}

static int32_t get_s(const uint8_t *p, unsigned nbytes)
{
    int64_t v = (int64_t)get_u(p, nbytes);
    int64_t sign = INT64_C(1) << (8u * nbytes - 1u);
    /* two's complement sign extension in 64 bits: no implementation-defined
     * conversion of an out-of-range unsigned value */
    if (v >= sign) {
        v -= 2 * sign;
    }
    return (int32_t)v;
}

static void put_u(uint8_t *p, unsigned nbytes, uint32_t v)
{
    unsigned i;
    for (i = 0; i < nbytes; i++) { /* bounded by nbytes <= 4 */
        p[i] = (uint8_t)(v & 0xFFu);
        v >>= 8;
    }
}

static void put_s(uint8_t *p, unsigned nbytes, int32_t v)
{
    put_u(p, nbytes, (uint32_t)v); /* modulo 2^32: well defined */
}

/* ---- scaling ----------------------------------------------------------- */

/* x (physical) -> counts rounded half away from zero, within [lo, hi]. */
static int to_counts(double x, double per, long lo, long hi,
                                int32_t *out)
{
    double r, frac;
    long t;
    if (!isfinite(x)) {
        return -EINVAL;
    }
    r = x * per;
    if (r > (double)hi + 1.0 || r < (double)lo - 1.0) {
        return -ERANGE; /* also keeps the cast below defined */
    }
    t = (long)r;              /* toward zero; |r| < 2^31 so r - t is exact */
    frac = r - (double)t;
    if (frac >= 0.5) {
        t++;
    } else if (frac <= -0.5) {
        t--;
    }
    if (t < lo || t > hi) {
        return -ERANGE;
    }
    *out = (int32_t)t;
    return 0;
}

static int in_range(long raw, long lo, long hi)
{
    return raw >= lo && raw <= hi;
}

/* ---- helpers ----------------------------------------------------------- */

static void count_accept(nadir_rwbus_stats_t *s, nadir_rwbus_kind_t k)
{
    if (s != NULL && s->accepted[k] != UINT32_MAX) {
        s->accepted[k]++;
    }
}

static int reject(nadir_rwbus_reject_t r,
                             nadir_rwbus_reject_t *why,
                             nadir_rwbus_stats_t *s)
{
    if (why != NULL) {
        *why = r;
    }
    if (s != NULL && s->rejected[r] != UINT32_MAX) {
        s->rejected[r]++;
    }
    return r == NADIR_RWBUS_REJ_RANGE ? -ERANGE : -EINVAL;
}

static int valid_mode(unsigned mode)
{
    return mode <= NADIR_RWBUS_MODE_BRAKE;
}

static int valid_nmt(unsigned cs)
{
    return cs == NADIR_RWBUS_NMT_START || cs == NADIR_RWBUS_NMT_STOP ||
           cs == NADIR_RWBUS_NMT_PREOP || cs == NADIR_RWBUS_NMT_RESET_NODE ||
           cs == NADIR_RWBUS_NMT_RESET_COMM;
}

static int valid_hb(unsigned st)
{
    return st == NADIR_RWBUS_HB_BOOTUP || st == NADIR_RWBUS_HB_STOPPED ||
           st == NADIR_RWBUS_HB_OP || st == NADIR_RWBUS_HB_PREOP;
}

static int valid_node(unsigned node)
{
    return node >= NADIR_RWBUS_NODE_MIN && node <= NADIR_RWBUS_NODE_MAX;
}

/* ---- decode ------------------------------------------------------------ */

static int dec_status(const uint8_t *d, nadir_rwbus_msg_t *m,
                                 nadir_rwbus_reject_t *why,
                                 nadir_rwbus_stats_t *s)
{
    int32_t speed = get_s(d, 3);
    int32_t cur = get_s(d + 3, 2);
    if ((d[6] & 0xF0u) != 0) {
        return reject(NADIR_RWBUS_REJ_RESERVED, why, s);
    }
    if (!in_range(speed, -NADIR_RWBUS_SPEED_MAX_RAW, NADIR_RWBUS_SPEED_MAX_RAW) ||
        !in_range(cur, -NADIR_RWBUS_CURRENT_MAX_RAW, NADIR_RWBUS_CURRENT_MAX_RAW) ||
        !valid_mode(d[6] & 0x0Fu)) {
        return reject(NADIR_RWBUS_REJ_RANGE, why, s);
    }
    m->u.status.speed_rad_s = (double)speed / SPEED_PER;
    m->u.status.current_A = (double)cur / CURRENT_PER;
    m->u.status.echo_seq = d[5];
    m->u.status.mode = (uint8_t)(d[6] & 0x0Fu);
    m->u.status.faults = d[7];
    return 0;
}

static int dec_cmd(const uint8_t *d, nadir_rwbus_msg_t *m,
                              nadir_rwbus_reject_t *why,
                              nadir_rwbus_stats_t *s)
{
    unsigned mode = d[0] & 0x0Fu;
    int32_t sp = get_s(d + 2, 4);
    long to = (long)get_u(d + 6, 2);
    double value = 0.0;
    if ((d[0] & 0xF0u) != 0) {
        return reject(NADIR_RWBUS_REJ_RESERVED, why, s);
    }
    if (!valid_mode(mode) ||
        !in_range(to, NADIR_RWBUS_TIMEOUT_MIN_RAW, NADIR_RWBUS_TIMEOUT_MAX_RAW)) {
        return reject(NADIR_RWBUS_REJ_RANGE, why, s);
    }
    if (mode == NADIR_RWBUS_MODE_SPEED) {
        if (!in_range(sp, -NADIR_RWBUS_SPEED_MAX_RAW, NADIR_RWBUS_SPEED_MAX_RAW)) {
            return reject(NADIR_RWBUS_REJ_RANGE, why, s);
        }
        value = (double)sp / SPEED_PER;
    } else if (mode == NADIR_RWBUS_MODE_TORQUE) {
        if (!in_range(sp, -NADIR_RWBUS_TORQUE_CMD_MAX_RAW,
                      NADIR_RWBUS_TORQUE_CMD_MAX_RAW)) {
            return reject(NADIR_RWBUS_REJ_RANGE, why, s);
        }
        value = (double)sp / TORQUE_CMD_PER;
    } else if (sp != 0) {
        return reject(NADIR_RWBUS_REJ_RANGE, why, s);
    }
    m->u.cmd.mode = (uint8_t)mode;
    m->u.cmd.seq = d[1];
    m->u.cmd.setpoint = value;
    m->u.cmd.timeout_s = (double)to / TIMEOUT_PER;
    return 0;
}

static int dec_hk(const uint8_t *d, nadir_rwbus_msg_t *m,
                             nadir_rwbus_reject_t *why,
                             nadir_rwbus_stats_t *s)
{
    int32_t temp = get_s(d, 2);
    long volt = (long)get_u(d + 2, 2);
    int32_t torque = get_s(d + 4, 2);
    if (!in_range(temp, NADIR_RWBUS_TEMP_MIN_RAW, NADIR_RWBUS_TEMP_MAX_RAW) ||
        !in_range(volt, 0, NADIR_RWBUS_VOLT_MAX_RAW) ||
        !in_range(torque, -NADIR_RWBUS_TORQUE_HK_MAX_RAW,
                  NADIR_RWBUS_TORQUE_HK_MAX_RAW)) {
        return reject(NADIR_RWBUS_REJ_RANGE, why, s);
    }
    m->u.hk.temp_C = (double)temp / TEMP_PER;
    m->u.hk.bus_V = (double)volt / VOLT_PER;
    m->u.hk.torque_N_m = (double)torque / TORQUE_HK_PER;
    m->u.hk.tx_errors = d[6];
    m->u.hk.rx_errors = d[7];
    return 0;
}

/* expected DLC of each node message kind; 0xFF: not a node message */
static uint8_t node_dlc(nadir_rwbus_kind_t k)
{
    switch (k) {
    case NADIR_RWBUS_EMCY:
    case NADIR_RWBUS_STATUS:
    case NADIR_RWBUS_CMD:
    case NADIR_RWBUS_HK:
        return 8u;
    case NADIR_RWBUS_HEARTBEAT:
        return 1u;
    default:
        return 0xFFu;
    }
}

int nadir_rwbus_decode(const nadir_can_frame_t *f,
                       nadir_rwbus_msg_t *m,
                       nadir_rwbus_reject_t *why,
                       nadir_rwbus_stats_t *stats)
{
    nadir_rwbus_msg_t out;
    int st = 0;
    uint32_t fc, node;
    const uint8_t *d;
    if (f == NULL || m == NULL) {
        return -EINVAL;
    }
    if (f->flags != 0 || f->dlc > 8u || f->id > 0x7FFu) {
        return reject(NADIR_RWBUS_REJ_FORMAT, why, stats);
    }
    d = f->data;
    out.node = 0;
    if (f->id == NADIR_RWBUS_ID_NMT) {
        out.kind = NADIR_RWBUS_NMT;
        if (f->dlc != 2u) {
            return reject(NADIR_RWBUS_REJ_DLC, why, stats);
        }
        if (!valid_nmt(d[0]) || d[1] > 127u) {
            return reject(NADIR_RWBUS_REJ_RANGE, why, stats);
        }
        out.u.nmt.cs = d[0];
        out.u.nmt.target = d[1];
    } else if (f->id == NADIR_RWBUS_ID_SYNC) {
        out.kind = NADIR_RWBUS_SYNC;
        if (f->dlc > 1u) {
            return reject(NADIR_RWBUS_REJ_DLC, why, stats);
        }
        out.u.sync.has_counter = f->dlc;
        out.u.sync.counter = f->dlc ? d[0] : 0u;
        if (f->dlc && (d[0] < 1u || d[0] > NADIR_RWBUS_SYNC_COUNTER_MAX)) {
            return reject(NADIR_RWBUS_REJ_RANGE, why, stats);
        }
    } else {
        fc = f->id & 0x780u;
        node = f->id & 0x07Fu;
        switch (fc) {
        case NADIR_RWBUS_FC_EMCY:      out.kind = NADIR_RWBUS_EMCY; break;
        case NADIR_RWBUS_FC_STATUS:    out.kind = NADIR_RWBUS_STATUS; break;
        case NADIR_RWBUS_FC_CMD:       out.kind = NADIR_RWBUS_CMD; break;
        case NADIR_RWBUS_FC_HK:        out.kind = NADIR_RWBUS_HK; break;
        case NADIR_RWBUS_FC_HEARTBEAT: out.kind = NADIR_RWBUS_HEARTBEAT; break;
        default:
            return reject(NADIR_RWBUS_REJ_UNKNOWN_ID, why, stats);
        }
        if (!valid_node(node)) {
            return reject(NADIR_RWBUS_REJ_NODE, why, stats);
        }
        if (f->dlc != node_dlc(out.kind)) {
            return reject(NADIR_RWBUS_REJ_DLC, why, stats);
        }
        out.node = (uint8_t)node;
        switch (out.kind) {
        case NADIR_RWBUS_EMCY:
            if (get_u(d + 4, 4) != 0) {
                return reject(NADIR_RWBUS_REJ_RESERVED, why, stats);
            }
            out.u.emcy.code = (uint16_t)get_u(d, 2);
            out.u.emcy.error_register = d[2];
            out.u.emcy.faults = d[3];
            break;
        case NADIR_RWBUS_STATUS:
            st = dec_status(d, &out, why, stats);
            break;
        case NADIR_RWBUS_CMD:
            st = dec_cmd(d, &out, why, stats);
            break;
        case NADIR_RWBUS_HK:
            st = dec_hk(d, &out, why, stats);
            break;
        default: /* heartbeat */
            if (!valid_hb(d[0])) {
                return reject(NADIR_RWBUS_REJ_RANGE, why, stats);
            }
            out.u.hb.state = d[0];
            break;
        }
        if (st != 0) {
            return st; /* already counted */
        }
    }
    count_accept(stats, out.kind);
    *m = out;
    return 0;
}

/* ---- encode ------------------------------------------------------------ */

static int enc_status(const nadir_rwbus_status_t *s, uint8_t *d)
{
    int32_t speed, cur;
    int st = to_counts(s->speed_rad_s, SPEED_PER,
                                  -NADIR_RWBUS_SPEED_MAX_RAW,
                                  NADIR_RWBUS_SPEED_MAX_RAW, &speed);
    if (st == 0) {
        st = to_counts(s->current_A, CURRENT_PER, -NADIR_RWBUS_CURRENT_MAX_RAW,
                       NADIR_RWBUS_CURRENT_MAX_RAW, &cur);
    }
    if (st != 0) {
        return st;
    }
    if (!valid_mode(s->mode)) {
        return -ERANGE;
    }
    put_s(d, 3, speed);
    put_s(d + 3, 2, cur);
    d[5] = s->echo_seq;
    d[6] = s->mode;
    d[7] = s->faults;
    return 0;
}

static int enc_cmd(const nadir_rwbus_cmd_t *c, uint8_t *d)
{
    int32_t sp = 0, to;
    int st;
    if (!isfinite(c->setpoint)) {
        return -EINVAL;
    }
    st = to_counts(c->timeout_s, TIMEOUT_PER, NADIR_RWBUS_TIMEOUT_MIN_RAW,
                   NADIR_RWBUS_TIMEOUT_MAX_RAW, &to);
    if (st != 0) {
        return st;
    }
    if (c->mode == NADIR_RWBUS_MODE_SPEED) {
        st = to_counts(c->setpoint, SPEED_PER, -NADIR_RWBUS_SPEED_MAX_RAW,
                       NADIR_RWBUS_SPEED_MAX_RAW, &sp);
    } else if (c->mode == NADIR_RWBUS_MODE_TORQUE) {
        st = to_counts(c->setpoint, TORQUE_CMD_PER,
                       -NADIR_RWBUS_TORQUE_CMD_MAX_RAW,
                       NADIR_RWBUS_TORQUE_CMD_MAX_RAW, &sp);
    } else if (!valid_mode(c->mode) || c->setpoint != 0.0) {
        st = -ERANGE;
    }
    if (st != 0) {
        return st;
    }
    d[0] = c->mode;
    d[1] = c->seq;
    put_s(d + 2, 4, sp);
    put_u(d + 6, 2, (uint32_t)to);
    return 0;
}

static int enc_hk(const nadir_rwbus_hk_t *h, uint8_t *d)
{
    int32_t temp, volt, torque;
    int st = to_counts(h->temp_C, TEMP_PER, NADIR_RWBUS_TEMP_MIN_RAW,
                                  NADIR_RWBUS_TEMP_MAX_RAW, &temp);
    if (st == 0) {
        st = to_counts(h->bus_V, VOLT_PER, 0, NADIR_RWBUS_VOLT_MAX_RAW, &volt);
    }
    if (st == 0) {
        st = to_counts(h->torque_N_m, TORQUE_HK_PER,
                       -NADIR_RWBUS_TORQUE_HK_MAX_RAW,
                       NADIR_RWBUS_TORQUE_HK_MAX_RAW, &torque);
    }
    if (st != 0) {
        return st;
    }
    put_s(d, 2, temp);
    put_u(d + 2, 2, (uint32_t)volt);
    put_s(d + 4, 2, torque);
    d[6] = h->tx_errors;
    d[7] = h->rx_errors;
    return 0;
}

int nadir_rwbus_encode(const nadir_rwbus_msg_t *m,
                       nadir_can_frame_t *f)
{
    nadir_can_frame_t out;
    int st = 0;
    unsigned i;
    if (m == NULL || f == NULL) {
        return -EINVAL;
    }
    for (i = 0; i < 8u; i++) {
        out.data[i] = 0;
    }
    out.flags = 0;
    switch (m->kind) {
    case NADIR_RWBUS_NMT:
        if (!valid_nmt(m->u.nmt.cs) || m->u.nmt.target > 127u) {
            return -ERANGE;
        }
        out.id = NADIR_RWBUS_ID_NMT;
        out.dlc = 2;
        out.data[0] = m->u.nmt.cs;
        out.data[1] = m->u.nmt.target;
        break;
    case NADIR_RWBUS_SYNC:
        out.id = NADIR_RWBUS_ID_SYNC;
        out.dlc = m->u.sync.has_counter ? 1u : 0u;
        if (m->u.sync.has_counter) {
            if (m->u.sync.counter < 1u ||
                m->u.sync.counter > NADIR_RWBUS_SYNC_COUNTER_MAX) {
                return -ERANGE;
            }
            out.data[0] = m->u.sync.counter;
        }
        break;
    case NADIR_RWBUS_EMCY:
    case NADIR_RWBUS_STATUS:
    case NADIR_RWBUS_CMD:
    case NADIR_RWBUS_HK:
    case NADIR_RWBUS_HEARTBEAT:
        if (!valid_node(m->node)) {
            return -EINVAL;
        }
        out.dlc = node_dlc(m->kind);
        if (m->kind == NADIR_RWBUS_EMCY) {
            out.id = NADIR_RWBUS_FC_EMCY + m->node;
            put_u(out.data, 2, m->u.emcy.code);
            out.data[2] = m->u.emcy.error_register;
            out.data[3] = m->u.emcy.faults;
        } else if (m->kind == NADIR_RWBUS_STATUS) {
            out.id = NADIR_RWBUS_FC_STATUS + m->node;
            st = enc_status(&m->u.status, out.data);
        } else if (m->kind == NADIR_RWBUS_CMD) {
            out.id = NADIR_RWBUS_FC_CMD + m->node;
            st = enc_cmd(&m->u.cmd, out.data);
        } else if (m->kind == NADIR_RWBUS_HK) {
            out.id = NADIR_RWBUS_FC_HK + m->node;
            st = enc_hk(&m->u.hk, out.data);
        } else {
            if (!valid_hb(m->u.hb.state)) {
                return -ERANGE;
            }
            out.id = NADIR_RWBUS_FC_HEARTBEAT + m->node;
            out.data[0] = m->u.hb.state;
        }
        break;
    default:
        return -EINVAL;
    }
    if (st != 0) {
        return st;
    }
    *f = out;
    return 0;
}

uint32_t nadir_rwbus_frame_bits_max(uint8_t dlc)
{
    uint32_t n = dlc;
    if (dlc > 8u) {
        return 0;
    }
    /* Davis et al. (2007) eq. (3) with g = 34 for 11-bit identifiers */
    return 8u * n + 47u + (34u + 8u * n - 1u) / 4u;
}

const char *nadir_rwbus_kind_str(nadir_rwbus_kind_t k)
{
    switch (k) {
    case NADIR_RWBUS_NMT: return "nmt";
    case NADIR_RWBUS_SYNC: return "sync";
    case NADIR_RWBUS_EMCY: return "emcy";
    case NADIR_RWBUS_STATUS: return "status";
    case NADIR_RWBUS_CMD: return "cmd";
    case NADIR_RWBUS_HK: return "hk";
    case NADIR_RWBUS_HEARTBEAT: return "heartbeat";
    default: return "?";
    }
}

const char *nadir_rwbus_reject_str(nadir_rwbus_reject_t r)
{
    switch (r) {
    case NADIR_RWBUS_REJ_FORMAT: return "format";
    case NADIR_RWBUS_REJ_UNKNOWN_ID: return "unknown-id";
    case NADIR_RWBUS_REJ_NODE: return "node";
    case NADIR_RWBUS_REJ_DLC: return "dlc";
    case NADIR_RWBUS_REJ_RANGE: return "range";
    case NADIR_RWBUS_REJ_RESERVED: return "reserved";
    default: return "?";
    }
}
