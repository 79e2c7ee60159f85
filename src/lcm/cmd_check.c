/*
 * cmd_check.c - validation of wheel commands from the bus (bridge.h).
 *
 * Nothing from the bus is trusted: the size must be exactly that of a
 * wheel_command_t (its arrays are fixed, so every valid message has the
 * same size, and the decoder never allocates), then the fingerprint, then
 * the MAC (cmd_auth.h) before any field is trusted, then every field that
 * is used, then freshness and order (session, utime, seq).
 */
#include "bridge.h"

#include <math.h>
#include <string.h>

#include "nadir_fsw_event_t.h"
#include "nadir_wheel_command_t.h"

static const char *const reason_names[] = {
    "accepted", "size", "decode", "non-finite", "mode", "setpoint",
    "seq-repeated", "seq-stale", "wheel-count", "timeout", "no-mac", "unknown-key",
    "bad-mac", "replay", "stale", "out-of-window"};

const char *nadir_lcm_reject_str(int reason)
{
    if (reason < 0 || (size_t)reason >= sizeof reason_names / sizeof reason_names[0]) {
        return "unknown";
    }
    return reason_names[reason];
}

static int verdict(nadir_cmd_verdict_t *v, int reason, int wheel, double value)
{
    v->reason = reason;
    v->wheel = wheel;
    v->value = value;
    return reason;
}

/* |a - b| > lim_us without overflow (a, b > 0) */
static int too_far(int64_t a, int64_t b, int64_t lim_us)
{
    return a > b ? a - b > lim_us : b - a > lim_us;
}

int nadir_lcm_cmd_check(const void *data, size_t size,
                        const nadir_cmd_limits_t *lim, const nadir_cmd_ctx_t *ctx,
                        nadir_wheel_cmd_t *out, nadir_cmd_info_t *info,
                        nadir_cmd_verdict_t *v)
{
    nadir_wheel_command_t m;
    size_t want, i, n;
    int64_t age_us;

    v->seq = 0;
    memset(&m, 0, sizeof m);
    want = (size_t)nadir_wheel_command_t_encoded_size(&m);
    if (data == NULL || size != want) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_SIZE, -1, (double)size);
    }
    if (nadir_wheel_command_t_decode(data, 0, (int)size, &m) != (int)size) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_DECODE, -1, (double)size);
    }
    if (ctx->keys != NULL) {
        const unsigned char *key;
        if (m.key_id == 0) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_NO_MAC, -1, 0.0);
        }
        key = nadir_keyring_find(ctx->keys, m.key_id);
        if (key == NULL) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_UNKNOWN_KEY, -1, (double)m.key_id);
        }
        if (nadir_lcm_cmd_verify(&m, key) != 0) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_BAD_MAC, -1, (double)m.key_id);
        }
    }
    /* authentic (or insecure): its fields may now be reported */
    v->seq = m.seq;
    if (m.n_wheels < 0 || (size_t)m.n_wheels != lim->n_wheels) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT, -1, (double)m.n_wheels);
    }
    n = (size_t)m.n_wheels;
    if (!isfinite(m.timeout_s)) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_NONFINITE, -1, m.timeout_s);
    }
    for (i = 0; i < n; i++) {
        if (!isfinite(m.setpoint[i])) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_NONFINITE, (int)i, m.setpoint[i]);
        }
    }
    for (i = 0; i < n; i++) {
        if (m.mode[i] != NADIR_WHEEL_COMMAND_T_MODE_IDLE
            && m.mode[i] != NADIR_WHEEL_COMMAND_T_MODE_SPEED
            && m.mode[i] != NADIR_WHEEL_COMMAND_T_MODE_TORQUE) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_MODE, (int)i, (double)m.mode[i]);
        }
    }
    for (i = 0; i < n; i++) {
        double lim_i = 0.0;
        if (m.mode[i] == NADIR_WHEEL_COMMAND_T_MODE_TORQUE) {
            lim_i = lim->max_torque_N_m[i];
        } else if (m.mode[i] == NADIR_WHEEL_COMMAND_T_MODE_SPEED) {
            lim_i = lim->max_speed_rad_s[i];
        } else {
            continue;   /* IDLE: the setpoint is ignored */
        }
        if (fabs(m.setpoint[i]) > lim_i) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_SETPOINT, (int)i, m.setpoint[i]);
        }
    }
    if (!(m.timeout_s > 0.0) || m.timeout_s > lim->timeout_max_s) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_TIMEOUT, -1, m.timeout_s);
    }
    if (m.session == 0) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_REPLAY, -1, 0.0);
    }
    if (!(lim->max_age_s > 0.0)) {
        age_us = 0;
    } else if (lim->max_age_s < 1e12) {
        age_us = (int64_t)(lim->max_age_s * 1e6);
    } else {
        age_us = INT64_C(1000000000000000000);
    }
    if (m.utime <= 0 || ctx->now_us <= 0 || too_far(ctx->now_us, m.utime, age_us)) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_STALE, -1, (double)m.utime);
    }
    if (m.seq <= 0) {
        return verdict(v, NADIR_FSW_EVENT_T_REJ_SEQ_STALE, -1, (double)m.seq);
    }
    if (ctx->session != 0 && m.session == ctx->session) {
        if (m.seq == ctx->last_seq) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED, -1, (double)m.seq);
        }
        if (m.seq < ctx->last_seq) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_SEQ_STALE, -1, (double)m.seq);
        }
        /* m.seq > last_seq >= 0 here: the difference cannot overflow */
        if (ctx->last_seq >= 0 && m.seq - ctx->last_seq > lim->seq_window) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_WINDOW, -1, (double)m.seq);
        }
    } else if (ctx->session != 0) {
        /* a new session: later than the last accepted command, from 1 */
        if (m.utime <= ctx->last_utime_us) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_REPLAY, -1, (double)m.utime);
        }
        if (m.seq > lim->seq_window) {
            return verdict(v, NADIR_FSW_EVENT_T_REJ_WINDOW, -1, (double)m.seq);
        }
    }
    /* accepted */
    memset(out, 0, sizeof *out);
    out->n = n;
    for (i = 0; i < n; i++) {
        out->sp[i].setpoint = m.setpoint[i];
        switch (m.mode[i]) {
        case NADIR_WHEEL_COMMAND_T_MODE_SPEED:
            out->sp[i].mode = NADIR_WHEEL_MODE_SPEED;
            break;
        case NADIR_WHEEL_COMMAND_T_MODE_TORQUE:
            out->sp[i].mode = NADIR_WHEEL_MODE_TORQUE;
            break;
        default:
            out->sp[i].mode = NADIR_WHEEL_MODE_IDLE;
            out->sp[i].setpoint = 0.0;
            break;
        }
    }
    out->seq = (uint32_t)((uint64_t)m.seq & UINT32_C(0xFFFFFFFF));
    out->timeout_s = m.timeout_s;
    if (info != NULL) {
        info->seq = m.seq;
        info->session = m.session;
        info->state_seq = m.state_seq;
        info->utime_us = m.utime;
        info->key_id = m.key_id;
    }
    return verdict(v, 0, -1, 0.0);
}
