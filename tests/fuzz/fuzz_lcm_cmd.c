/*
 * fuzz_lcm_cmd.c - libFuzzer target: the wheel-command channel of the LCM
 * bridge, decode, authentication and validation (nadir_lcm_cmd_check,
 * src/lcm/cmd_check.c and cmd_auth.c).
 *
 * Each input is checked:
 *   1. as it came (any size: the size check), with a key and insecure;
 *   2. cut or zero-padded to the exact encoded size of wheel_command_t,
 *      with the key: a forged MAC must never pass;
 *   3. decoded, then signed with the fuzzer's key (so that the checks
 *      behind the MAC see every field), against a receiver state (session,
 *      last seq, last utime, clock) taken from the bytes after the
 *      message: an accepted command must obey every rule of bridge.h
 *      (finite, within the limits, fresh, in order, within the window);
 *   4. that signed message with one byte changed (position and value from
 *      the input) must be refused.
 * The verdict is always one of the REJ_* reasons.  UBSan (make fuzz) turns
 * any overflow in the arithmetic on received integers into a finding.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bridge.h"
#include "cmd_auth.h"
#include "nadir_fsw_event_t.h"
#include "nadir_wheel_command_t.h"

#define N_WHEELS 4
#define MAX_MSG 4096

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static const unsigned char g_key[NADIR_KEY_LEN] = {
    0x6e, 0x61, 0x64, 0x69, 0x72, 0x2d, 0x66, 0x75, 0x7a, 0x7a, 0x2d, 0x6b, 0x65, 0x79, 0x01, 0x02,
    0x03, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09, 0x0a, 0x0b, 0x0c, 0x0d, 0x0e, 0x0f, 0x10, 0x11, 0x12};

static int64_t take64(const unsigned char *p)
{
    uint64_t u = 0;
    int k;
    for (k = 0; k < 8; k++) {
        u = (u << 8) | p[k];
    }
    return (int64_t)u;
}

static int check(const void *msg, size_t size, const nadir_cmd_limits_t *lim,
                 const nadir_cmd_ctx_t *ctx, nadir_wheel_cmd_t *out, nadir_cmd_info_t *info)
{
    nadir_cmd_verdict_t v;
    int rc = nadir_lcm_cmd_check(msg, size, lim, ctx, out, info, &v);
    size_t i;
    if (rc != v.reason || rc < 0 || rc > NADIR_FSW_EVENT_T_REJ_WINDOW) {
        abort();
    }
    if (rc == 0) {
        if (out->n != lim->n_wheels || !(out->timeout_s > 0.0)
            || !(out->timeout_s <= lim->timeout_max_s)) {
            abort();
        }
        for (i = 0; i < out->n; i++) {
            double sp = out->sp[i].setpoint;
            if (!isfinite(sp)
                || (out->sp[i].mode == NADIR_WHEEL_MODE_TORQUE && fabs(sp) > lim->max_torque_N_m[i])
                || (out->sp[i].mode == NADIR_WHEEL_MODE_SPEED && fabs(sp) > lim->max_speed_rad_s[i])) {
                abort();
            }
        }
    }
    return rc;
}

/* The rules an accepted command obeys (bridge.h). */
static void rules(const nadir_cmd_info_t *in, const nadir_cmd_ctx_t *ctx,
                  const nadir_cmd_limits_t *lim)
{
    int64_t age_us;
    if (in->session == 0 || in->seq <= 0 || in->utime_us <= 0 || ctx->now_us <= 0) {
        abort();
    }
    /* both > 0: the difference fits */
    age_us = ctx->now_us > in->utime_us ? ctx->now_us - in->utime_us
                                        : in->utime_us - ctx->now_us;
    if ((double)age_us > lim->max_age_s * 1e6) {
        abort();
    }
    if (ctx->session != 0 && in->session == ctx->session) {
        if (in->seq <= ctx->last_seq || (double)in->seq - (double)ctx->last_seq
                                            > (double)lim->seq_window + 1.0) {
            abort();
        }
    } else if (ctx->session != 0) {
        if (in->utime_us <= ctx->last_utime_us || in->seq > lim->seq_window) {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    static unsigned char buf[MAX_MSG];
    static nadir_keyring_t ring;
    nadir_cmd_limits_t lim;
    nadir_cmd_ctx_t ctx, insecure;
    nadir_wheel_command_t m;
    nadir_wheel_cmd_t out;
    nadir_cmd_info_t info;
    size_t want, i;
    const unsigned char *tail;
    unsigned char st[34];

    if (ring.n == 0 && (nadir_auth_init() != 0 || nadir_keyring_add(&ring, 1, g_key, NULL) != 0)) {
        abort();
    }
    memset(&lim, 0, sizeof lim);
    lim.n_wheels = N_WHEELS;
    for (i = 0; i < N_WHEELS; i++) {
        lim.max_torque_N_m[i] = 2e-3;
        lim.max_speed_rad_s[i] = 600.0;
    }
    lim.timeout_max_s = 10.0;
    lim.seq_window = NADIR_BRIDGE_SEQ_WINDOW;
    lim.max_age_s = NADIR_BRIDGE_MAX_AGE_S;
    memset(&m, 0, sizeof m);
    want = (size_t)nadir_wheel_command_t_encoded_size(&m);
    if (want > sizeof buf) {
        abort();
    }
    /* the receiver's state from the bytes after the message (or zeros) */
    memset(st, 0, sizeof st);
    if (size > want) {
        memcpy(st, data + want, size - want < sizeof st ? size - want : sizeof st);
    }
    tail = st;
    ctx.keys = &ring;
    ctx.session = take64(tail);
    ctx.last_seq = take64(tail + 8);
    if (ctx.last_seq < 0) {
        ctx.last_seq = 0;   /* the bridge only ever holds an accepted seq */
    }
    ctx.last_utime_us = take64(tail + 16);
    ctx.now_us = INT64_C(1800000000000000);   /* 2027 */
    insecure = ctx;
    insecure.keys = NULL;

    /* 1. as it came */
    (void)check(data, size, &lim, &ctx, &out, &info);
    (void)check(data, size, &lim, &insecure, &out, &info);
    /* 2. exact size: no forged MAC passes */
    memset(buf, 0, want);
    memcpy(buf, data, size < want ? size : want);
    if (check(buf, want, &lim, &ctx, &out, &info) == 0) {
        if (nadir_wheel_command_t_decode(buf, 0, (int)want, &m) != (int)want
            || nadir_lcm_cmd_verify(&m, g_key) != 0) {
            abort();
        }
        rules(&info, &ctx, &lim);
    }
    if (check(buf, want, &lim, &insecure, &out, &info) == 0) {
        rules(&info, &insecure, &lim);
    }
    /* 3. signed: the checks behind the MAC, and the freshness rules */
    memset(&m, 0, sizeof m);
    if (nadir_wheel_command_t_decode(buf, 0, (int)want, &m) != (int)want) {
        return 0;
    }
    /* a clock near the stamp so that freshness is reachable */
    ctx.now_us = m.utime > 0 && m.utime < INT64_MAX - 20000000
                     ? m.utime + (int64_t)(tail[24] % 21) * 1000000 - 10000000 : ctx.now_us;
    if (nadir_lcm_cmd_sign(&m, 1, g_key) != 0
        || nadir_wheel_command_t_encode(buf, 0, (int)want, &m) != (int)want) {
        abort();
    }
    if (check(buf, want, &lim, &ctx, &out, &info) == 0) {
        rules(&info, &ctx, &lim);
    }
    /* 4. one byte changed after signing: refused */
    {
        size_t pos = ((size_t)tail[25] << 8 | tail[26]) % want;
        unsigned char x = tail[27] != 0 ? tail[27] : 0x01;
        buf[pos] ^= x;
        if (check(buf, want, &lim, &ctx, &out, &info) == 0) {
            abort();
        }
    }
    return 0;
}
