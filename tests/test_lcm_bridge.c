/*
 * test_lcm_bridge.c - the LCM bridge over memq:// (in-process, no network):
 * every check of a wheel command (each rejection reason), applied and
 * rejected commands, the watchdog, the messages published, the log, and
 * the shared command-line options.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <lcm/eventlog.h>
#include <lcm/lcm.h>

#include "bridge.h"
#include "harness.h"
#include "lcmopt.h"
#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"
#include "nadir_wheel_report_t.h"

/* ---- a wheel interface that records what it is sent ---- */
typedef struct {
    int n_cmd;
    nadir_wheel_cmd_t last;
    uint64_t last_ns;
    int fail;           /* command() returns -EIO */
} fake_t;

static int fake_command(void *ctx, const nadir_wheel_cmd_t *cmd, uint64_t now_ns)
{
    fake_t *f = ctx;
    if (f->fail) {
        return -EIO;
    }
    f->n_cmd++;
    f->last = *cmd;
    f->last_ns = now_ns;
    return 0;
}

static int fake_poll(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[], size_t n)
{
    size_t i;
    (void)ctx;
    for (i = 0; i < n; i++) {
        memset(&st[i], 0, sizeof st[i]);
        st[i].state = NADIR_WHEEL_STATE_OP;
        st[i].speed_rad_s = 10.0 * (double)(i + 1);
        st[i].t_status_ns = now_ns;
    }
    return 0;
}

static void limits(nadir_cmd_limits_t *l)
{
    size_t i;
    memset(l, 0, sizeof *l);
    l->n_wheels = 4;
    for (i = 0; i < 4; i++) {
        l->max_torque_N_m[i] = 0.002;
        l->max_speed_rad_s[i] = 600.0;
    }
    l->timeout_max_s = 5.0;
    l->seq_window = NADIR_BRIDGE_SEQ_WINDOW;
    l->max_age_s = NADIR_BRIDGE_MAX_AGE_S;
}

static void good_cmd(nadir_wheel_command_t *m, int64_t seq)
{
    int i;
    memset(m, 0, sizeof *m);
    m->utime = nadir_lcm_utime_now();
    m->seq = seq;
    m->state_seq = 7;
    m->n_wheels = 4;
    for (i = 0; i < 4; i++) {
        m->mode[i] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;
        m->setpoint[i] = 1e-3 * (i % 2 ? -1.0 : 1.0);
    }
    m->mode[3] = NADIR_WHEEL_COMMAND_T_MODE_SPEED;
    m->setpoint[3] = -300.0;
    m->timeout_s = 1.0;
    m->session = 0x1234;
}

static int enc(const nadir_wheel_command_t *m, uint8_t *buf, size_t len)
{
    return nadir_wheel_command_t_encode(buf, 0, (int)len, m);
}

/* Check raw bytes, insecure (no keys: tests/test_lcm_auth.c has the MAC),
 * after a command of the same session with seq last (0: none yet). */
static int chk(const void *buf, size_t n, int64_t last, nadir_wheel_cmd_t *out,
               nadir_cmd_info_t *info, nadir_cmd_verdict_t *v)
{
    nadir_cmd_limits_t l;
    nadir_cmd_ctx_t ctx;
    limits(&l);
    memset(&ctx, 0, sizeof ctx);
    ctx.keys = NULL;
    ctx.session = last > 0 ? 0x1234 : 0;
    ctx.last_seq = last;
    ctx.now_us = nadir_lcm_utime_now();
    return nadir_lcm_cmd_check(buf, n, &l, &ctx, out, info, v);
}

static int check(const nadir_wheel_command_t *m, int64_t last, nadir_wheel_cmd_t *out,
                 nadir_cmd_verdict_t *v)
{
    uint8_t buf[1024];
    int n = enc(m, buf, sizeof buf);
    return chk(buf, (size_t)n, last, out, NULL, v);
}

static void test_check(void)
{
    nadir_wheel_command_t m;
    nadir_wheel_cmd_t out;
    nadir_cmd_verdict_t v;
    nadir_cmd_limits_t l;
    uint8_t buf[1024], big[2048];
    nadir_cmd_info_t info;
    int n;

    limits(&l);
    /* accepted, and the fields arrive */
    good_cmd(&m, 5);
    n = enc(&m, buf, sizeof buf);
    CHECK(n > 0);
    CHECK_EQ_INT(chk(buf, (size_t)n, 4, &out, &info, &v), 0);
    CHECK_EQ_INT(v.reason, 0);
    CHECK_EQ_INT((long)out.n, 4);
    CHECK_EQ_INT((long)out.seq, 5);
    CHECK_EQ_INT(out.sp[0].mode, NADIR_WHEEL_MODE_TORQUE);
    CHECK_EQ_INT(out.sp[3].mode, NADIR_WHEEL_MODE_SPEED);
    CHECK_NEAR(out.sp[1].setpoint, -1e-3, 0.0);
    CHECK_NEAR(out.sp[3].setpoint, -300.0, 0.0);
    CHECK_NEAR(out.timeout_s, 1.0, 0.0);
    CHECK_EQ_INT((long)info.state_seq, 7);
    CHECK_EQ_INT((long)info.utime_us, (long)m.utime);
    CHECK_EQ_INT((long)info.session, 0x1234);
    CHECK_EQ_INT((long)info.seq, 5);
    /* first command ever: last_seq 0 */
    CHECK_EQ_INT(check(&m, 0, &out, &v), 0);
    /* IDLE ignores its setpoint, even a huge one; unused entries ignored */
    good_cmd(&m, 6);
    m.mode[0] = NADIR_WHEEL_COMMAND_T_MODE_IDLE;
    m.setpoint[0] = 1e30;
    m.mode[6] = 99;
    m.setpoint[6] = NAN;
    CHECK_EQ_INT(check(&m, 5, &out, &v), 0);
    CHECK_EQ_INT(out.sp[0].mode, NADIR_WHEEL_MODE_IDLE);
    CHECK_NEAR(out.sp[0].setpoint, 0.0, 0.0);
    /* torque and speed exactly at their limits are accepted */
    good_cmd(&m, 6);
    m.setpoint[0] = 0.002;
    m.setpoint[3] = -600.0;
    CHECK_EQ_INT(check(&m, 5, &out, &v), 0);

    /* size: truncated, one byte long, empty, NULL */
    good_cmd(&m, 5);
    n = enc(&m, buf, sizeof buf);
    CHECK_EQ_INT(chk(buf, (size_t)n - 1, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_SIZE);
    CHECK_NEAR(v.value, (double)(n - 1), 0.0);
    memcpy(big, buf, (size_t)n);
    big[n] = 0;
    CHECK_EQ_INT(chk(big, (size_t)n + 1, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_SIZE);
    CHECK_EQ_INT(chk(buf, 0, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_SIZE);
    CHECK_EQ_INT(chk(NULL, (size_t)n, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_SIZE);
    CHECK_EQ_INT(chk(big, sizeof big, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_SIZE);
    /* decode: a wrong fingerprint with the right size; another type */
    buf[0] ^= 0x5a;
    CHECK_EQ_INT(chk(buf, (size_t)n, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_DECODE);
    buf[0] ^= 0x5a;
    buf[7] ^= 0x01;
    CHECK_EQ_INT(chk(buf, (size_t)n, 0, &out, NULL, &v),
                 NADIR_FSW_EVENT_T_REJ_DECODE);
    buf[7] ^= 0x01;
    /* wheel count */
    good_cmd(&m, 5);
    m.n_wheels = 3;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT);
    CHECK_NEAR(v.value, 3.0, 0.0);
    CHECK_EQ_INT((long)v.seq, 5);
    m.n_wheels = -1;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT);
    m.n_wheels = 9;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT);
    m.n_wheels = 0;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT);
    /* non-finite setpoints and timeouts */
    good_cmd(&m, 5);
    m.setpoint[2] = NAN;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_NONFINITE);
    CHECK_EQ_INT(v.wheel, 2);
    good_cmd(&m, 5);
    m.setpoint[0] = -INFINITY;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_NONFINITE);
    good_cmd(&m, 5);
    m.timeout_s = INFINITY;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_NONFINITE);
    good_cmd(&m, 5);
    m.timeout_s = NAN;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_NONFINITE);
    good_cmd(&m, 5);
    m.mode[1] = NADIR_WHEEL_COMMAND_T_MODE_IDLE;
    m.setpoint[1] = NAN;     /* a NaN is refused even where it would be ignored */
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_NONFINITE);
    /* unknown modes (BRAKE is not a bus mode) */
    good_cmd(&m, 5);
    m.mode[1] = 3;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_MODE);
    CHECK_EQ_INT(v.wheel, 1);
    m.mode[1] = -1;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_MODE);
    m.mode[1] = 127;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_MODE);
    /* setpoints beyond the wheel's limits */
    good_cmd(&m, 5);
    m.setpoint[0] = 0.0021;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_SETPOINT);
    CHECK_EQ_INT(v.wheel, 0);
    CHECK_NEAR(v.value, 0.0021, 0.0);
    good_cmd(&m, 5);
    m.setpoint[3] = -600.5;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_SETPOINT);
    CHECK_EQ_INT(v.wheel, 3);
    good_cmd(&m, 5);
    m.mode[0] = NADIR_WHEEL_COMMAND_T_MODE_SPEED;   /* 1e-3 rad/s: fine as a speed */
    CHECK_EQ_INT(check(&m, 0, &out, &v), 0);
    m.mode[3] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;  /* -300 N m: not as a torque */
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_SETPOINT);
    /* timeouts out of range */
    good_cmd(&m, 5);
    m.timeout_s = 0.0;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_TIMEOUT);
    m.timeout_s = -1.0;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_TIMEOUT);
    m.timeout_s = 5.0001;
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_TIMEOUT);
    m.timeout_s = 5.0;
    CHECK_EQ_INT(check(&m, 0, &out, &v), 0);
    /* sequence: repeated, stale, zero and negative */
    good_cmd(&m, 5);
    CHECK_EQ_INT(check(&m, 5, &out, &v), NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED);
    CHECK_EQ_INT(check(&m, 6, &out, &v), NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    good_cmd(&m, 0);
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    good_cmd(&m, -3);
    CHECK_EQ_INT(check(&m, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    /* the output is untouched on rejection */
    memset(&out, 0xab, sizeof out);
    good_cmd(&m, 5);
    m.mode[0] = 9;
    (void)check(&m, 0, &out, &v);
    CHECK(((unsigned char *)&out)[0] == 0xab);

    CHECK(strcmp(nadir_lcm_reject_str(NADIR_FSW_EVENT_T_REJ_SETPOINT), "setpoint") == 0);
    CHECK(strcmp(nadir_lcm_reject_str(0), "accepted") == 0);
    CHECK(strcmp(nadir_lcm_reject_str(99), "unknown") == 0);
    CHECK(strcmp(nadir_lcm_reject_str(-1), "unknown") == 0);
}

/* ---- the bridge on memq:// ---- */
typedef struct {
    int n_state, n_status, n_event;
    nadir_fsw_state_t state;
    nadir_wheel_report_t status;
    nadir_fsw_event_t event;
    int kinds[16];
    int bad;
} sink_t;

static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_state_t_decode(rb->data, 0, (int)rb->data_size, &s->state) != (int)rb->data_size) {
        s->bad++;
        return;
    }
    s->n_state++;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_wheel_report_t_decode(rb->data, 0, (int)rb->data_size, &s->status) != (int)rb->data_size) {
        s->bad++;
        return;
    }
    s->n_status++;
}

static void on_event(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_event_t_decode(rb->data, 0, (int)rb->data_size, &s->event) != (int)rb->data_size) {
        s->bad++;
        return;
    }
    s->n_event++;
    if (s->event.kind >= 0 && s->event.kind < 16) {
        s->kinds[s->event.kind]++;
    }
}

static void send(lcm_t *l, const nadir_wheel_command_t *m)
{
    uint8_t buf[1024];
    int n = enc(m, buf, sizeof buf);
    CHECK(lcm_publish(l, NADIR_CHAN_CMD, buf, (unsigned)n) == 0);
}

/* insecure: these tests are of the checks after the MAC (test_lcm_auth.c) */
static void bridge_cfg(nadir_bridge_cfg_t *c)
{
    nadir_bridge_cfg_default(c);
    limits(&c->lim);
    c->insecure = 1;
}

static void test_bridge(void)
{
    static nadir_bridge_t b;
    nadir_bridge_cfg_t c;
    nadir_wheel_if_t wif;
    nadir_wheel_command_t m;
    nadir_wheel_status_t st[4];
    nadir_state_t s;
    nadir_state_extra_t x;
    fake_t fk;
    sink_t sk;
    lcm_t *l;
    int i, n;

    memset(&fk, 0, sizeof fk);
    memset(&sk, 0, sizeof sk);
    wif.ctx = &fk;
    wif.command = fake_command;
    wif.poll = fake_poll;
    l = lcm_create("memq://");
    CHECK(l != NULL);
    if (l == NULL) {
        return;
    }
    lcm_subscribe(l, NADIR_CHAN_STATE, on_state, &sk);
    lcm_subscribe(l, NADIR_CHAN_STATUS, on_status, &sk);
    lcm_subscribe(l, NADIR_CHAN_EVENT, on_event, &sk);

    /* bad configurations */
    bridge_cfg(&c);
    c.lim.n_wheels = 0;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.n_wheels = 9;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.chan_cmd[0] = '\0';
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.max_torque_N_m[2] = 0.0;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.max_speed_rad_s[1] = NAN;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.timeout_max_s = 0.0;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.insecure = 0;     /* no key and not insecure */
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.seq_window = 0;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    bridge_cfg(&c);
    c.lim.max_age_s = NAN;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);
    CHECK_EQ_INT(nadir_bridge_init(NULL, &c, l, wif), -EINVAL);
    CHECK_EQ_INT(fk.n_cmd, 0);

    /* start: safe mode, an IDLE command to the wheels */
    bridge_cfg(&c);
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), 0);
    CHECK(b.safe);
    CHECK_EQ_INT(fk.n_cmd, 1);
    CHECK_EQ_INT((long)fk.last.n, 4);
    for (i = 0; i < 4; i++) {
        CHECK_EQ_INT(fk.last.sp[i].mode, NADIR_WHEEL_MODE_IDLE);
    }
    /* a valid command: applied, safe mode left */
    nadir_bridge_set_time(&b, 1000000000u, 0);
    good_cmd(&m, 1);
    send(l, &m);
    n = nadir_bridge_poll(&b, 100);
    CHECK(n >= 1);
    (void)lcm_handle_timeout(l, 0);
    CHECK_EQ_INT(fk.n_cmd, 2);
    CHECK_EQ_INT(fk.last.sp[0].mode, NADIR_WHEEL_MODE_TORQUE);
    CHECK_EQ_INT((long)fk.last_ns, 1000000000L);
    CHECK(!b.safe);
    CHECK_EQ_INT((long)b.last_seq, 1);
    CHECK_EQ_INT((long)b.last_state_seq, 7);
    CHECK_EQ_INT((long)b.cnt.accepted, 1);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_CLEAR], 1);
    CHECK_EQ_INT((long)b.n_lat, 1);
    CHECK(nadir_bridge_latency_pct(&b, 0.5) > 0.0 && nadir_bridge_latency_pct(&b, 0.5) < 1.0);

    /* every kind of bad command: rejected, counted, reported, not applied */
    {
        static const int reasons[] = {
            NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT, NADIR_FSW_EVENT_T_REJ_NONFINITE,
            NADIR_FSW_EVENT_T_REJ_MODE, NADIR_FSW_EVENT_T_REJ_SETPOINT,
            NADIR_FSW_EVENT_T_REJ_TIMEOUT, NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED,
            NADIR_FSW_EVENT_T_REJ_SEQ_STALE};
        int before = fk.n_cmd, ev0 = sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED];
        uint8_t raw[600];
        size_t k;
        good_cmd(&m, 2); m.n_wheels = 5; send(l, &m);
        good_cmd(&m, 2); m.setpoint[1] = NAN; send(l, &m);
        good_cmd(&m, 2); m.mode[2] = 4; send(l, &m);
        good_cmd(&m, 2); m.setpoint[0] = 1.0; send(l, &m);
        good_cmd(&m, 2); m.timeout_s = 60.0; send(l, &m);
        good_cmd(&m, 1); send(l, &m);                      /* repeated */
        good_cmd(&m, 0); send(l, &m);                      /* stale */
        memset(raw, 0x42, sizeof raw);
        lcm_publish(l, NADIR_CHAN_CMD, raw, 10);           /* truncated */
        lcm_publish(l, NADIR_CHAN_CMD, raw, sizeof raw);   /* too long */
        n = enc(&m, raw, sizeof raw);
        raw[3] ^= 0xff;
        lcm_publish(l, NADIR_CHAN_CMD, raw, (unsigned)n);  /* wrong fingerprint */
        lcm_publish(l, NADIR_CHAN_CMD, raw, 0);            /* empty */
        n = nadir_bridge_poll(&b, 100);
        CHECK(n >= 11);   /* with the events it published on the same memq */
        (void)lcm_handle_timeout(l, 0);
        while (lcm_handle_timeout(l, 0) > 0) {
        }
        CHECK_EQ_INT(fk.n_cmd, before);
        CHECK_EQ_INT((long)b.cnt.rejected, 11);
        CHECK_EQ_INT((long)b.cnt.received, 12);
        for (k = 0; k < sizeof reasons / sizeof reasons[0]; k++) {
            CHECK_EQ_INT((long)b.cnt.by_reason[reasons[k]], 1);
        }
        CHECK_EQ_INT((long)b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_SIZE], 3);
        CHECK_EQ_INT((long)b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_DECODE], 1);
        CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED] - ev0, 11);
        CHECK_EQ_INT(sk.event.kind, NADIR_FSW_EVENT_T_KIND_CMD_REJECTED);
        CHECK_EQ_INT(sk.event.reason, NADIR_FSW_EVENT_T_REJ_SIZE);
        CHECK_EQ_INT((long)sk.event.n_cmd_rejected, 11);
        CHECK_EQ_INT((long)sk.event.n_rejected[NADIR_FSW_EVENT_T_REJ_SIZE], 3);
        CHECK_EQ_INT((long)b.last_seq, 1);
        CHECK(!b.safe);
    }

    /* watchdog: not before the timeout (1 s), then safe mode */
    nadir_bridge_set_time(&b, 1900000000u, 0);
    CHECK_EQ_INT(nadir_bridge_tick(&b), 0);
    nadir_bridge_set_time(&b, 2000000000u, 0);
    CHECK_EQ_INT(nadir_bridge_tick(&b), 0);           /* exactly 1 s: still valid */
    nadir_bridge_set_time(&b, 2000000001u, 0);
    CHECK_EQ_INT(nadir_bridge_tick(&b), 1);
    (void)lcm_handle_timeout(l, 0);
    CHECK(b.safe);
    CHECK_EQ_INT((long)b.cnt.watchdog_trips, 1);
    CHECK_EQ_INT(fk.last.sp[0].mode, NADIR_WHEEL_MODE_IDLE);
    CHECK_EQ_INT(fk.last.sp[3].mode, NADIR_WHEEL_MODE_IDLE);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_TRIP], 1);
    CHECK_NEAR(sk.event.value, 1.000000001, 1e-9);
    CHECK(sk.event.safe);
    /* trips once; repeats the safe command every half timeout_max_s */
    n = fk.n_cmd;
    nadir_bridge_set_time(&b, 3000000000u, 0);
    CHECK_EQ_INT(nadir_bridge_tick(&b), 0);
    CHECK_EQ_INT(fk.n_cmd, n);
    nadir_bridge_set_time(&b, 4600000000u, 0);
    CHECK_EQ_INT(nadir_bridge_tick(&b), 0);
    CHECK_EQ_INT(fk.n_cmd, n + 1);
    CHECK_EQ_INT((long)b.cnt.watchdog_trips, 1);
    /* the next valid command leaves safe mode */
    good_cmd(&m, 2);
    send(l, &m);
    CHECK(nadir_bridge_poll(&b, 100) >= 1);
    (void)lcm_handle_timeout(l, 0);
    CHECK(!b.safe);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_CLEAR], 2);
    CHECK_EQ_INT(fk.last.sp[0].mode, NADIR_WHEEL_MODE_TORQUE);

    /* state, status and health go out on their channels */
    memset(&s, 0, sizeof s);
    memset(&x, 0, sizeof x);
    s.t.tt_ns = 123456789;
    s.pos[NADIR_FRAME_ICRF].r_m[0] = 6878137.0;
    s.att[NADIR_FRAME_ICRF].q_frame_body[3] = 1.0;
    s.att[NADIR_FRAME_ICRF].w_rad_s[2] = 0.01;
    s.att[NADIR_FRAME_LVLH].q_frame_body[0] = 0.5;
    s.valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF) | NADIR_FRAME_BIT(NADIR_FRAME_LVLH);
    s.wheel_speed_rad_s[2] = 42.0;
    s.substeps = 3;
    x.mjd_utc = 60676.5;
    x.pointing_error_rad = 0.25;
    CHECK_EQ_INT(nadir_bridge_publish_state(&b, &s, 4, &x), 0);
    CHECK_EQ_INT(nadir_bridge_publish_state(&b, &s, 4, &x), 0);
    CHECK_EQ_INT(nadir_bridge_publish_state(&b, &s, 9, &x), -E2BIG);
    for (i = 0; i < 4; i++) {
        (void)fake_poll(NULL, 5, st, 4);
    }
    CHECK_EQ_INT(nadir_bridge_publish_status(&b, st, 4), 0);
    CHECK_EQ_INT(nadir_bridge_publish_status(&b, st, 9), -E2BIG);
    CHECK_EQ_INT(nadir_bridge_event(&b, NADIR_FSW_EVENT_T_KIND_HEALTH, 0, 0, -1, 0.0, 0), 0);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT(sk.n_state, 2);
    CHECK_EQ_INT((long)sk.state.seq, 2);
    CHECK_EQ_INT((long)sk.state.t_tt_ns, 123456789L);
    CHECK_NEAR(sk.state.r_icrf_m[0], 6878137.0, 0.0);
    CHECK_NEAR(sk.state.w_body_rad_s[2], 0.01, 1e-15);
    CHECK_NEAR(sk.state.q_lvlh_body[0], 0.5, 0.0);
    CHECK_NEAR(sk.state.wheel_speed_rad_s[2], 42.0, 0.0);
    CHECK_NEAR(sk.state.pointing_error_rad, 0.25, 0.0);
    CHECK_NEAR(sk.state.mjd_utc, 60676.5, 0.0);
    CHECK_EQ_INT(sk.state.n_wheels, 4);
    CHECK_EQ_INT(sk.state.substeps, 3);
    CHECK_EQ_INT((long)sk.state.cmd_seq, 2);
    CHECK_EQ_INT(sk.state.faults & NADIR_FSW_STATE_T_FAULT_SAFE_MODE, 0);
    CHECK(sk.state.utime > 0);
    CHECK_EQ_INT(sk.n_status, 1);
    CHECK_EQ_INT(sk.status.n_wheels, 4);
    CHECK_NEAR(sk.status.speed_rad_s[1], 20.0, 0.0);
    CHECK_EQ_INT(sk.status.mode[0], NADIR_WHEEL_COMMAND_T_MODE_TORQUE);
    CHECK_EQ_INT(sk.status.mode[3], NADIR_WHEEL_COMMAND_T_MODE_SPEED);
    CHECK_NEAR(sk.status.setpoint[3], -300.0, 0.0);
    CHECK_EQ_INT((long)sk.status.cmd_seq, 2);
    CHECK_EQ_INT(sk.status.safe, 0);
    CHECK_EQ_INT(sk.event.kind, NADIR_FSW_EVENT_T_KIND_HEALTH);
    /* insecure: said at the start, in every state and every event */
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_INSECURE], 1);
    CHECK((sk.state.faults & NADIR_FSW_STATE_T_FAULT_INSECURE) != 0);
    CHECK_EQ_INT(sk.event.insecure, 1);
    CHECK_EQ_INT((long)sk.event.n_os_drops, -1);   /* memq://: no socket to ask */
    CHECK_EQ_INT((long)sk.event.n_cmd_accepted, 2);
    CHECK_EQ_INT((long)sk.event.n_watchdog_trips, 1);
    CHECK_EQ_INT(sk.bad, 0);

    /* limits: an event on the rising edge of each flag, counted per step */
    n = sk.kinds[NADIR_FSW_EVENT_T_KIND_LIMIT];
    nadir_bridge_note_step(&b, NADIR_FLAG_WHEEL_TORQUE_CLAMP, 1e-6);
    nadir_bridge_note_step(&b, NADIR_FLAG_WHEEL_TORQUE_CLAMP, 3e-6);
    nadir_bridge_note_step(&b, NADIR_FLAG_WHEEL_TORQUE_CLAMP | NADIR_FLAG_SUBSTEP_CAP, 2e-6);
    nadir_bridge_note_step(&b, 0, 2e-6);
    nadir_bridge_note_step(&b, NADIR_FLAG_WHEEL_SPEED_LIMIT, 2e-6);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_LIMIT] - n, 3);
    CHECK_EQ_INT((long)b.cnt.limit_torque, 3);
    CHECK_EQ_INT((long)b.cnt.limit_substep, 1);
    CHECK_EQ_INT((long)b.cnt.limit_speed, 1);
    CHECK_EQ_INT((long)b.cnt.steps, 5);
    CHECK_NEAR(b.cpu_step_max_s, 3e-6, 1e-18);
    CHECK_NEAR(b.cpu_step_sum_s, 10e-6, 1e-15);

    /* a wheel interface that fails: counted and reported, watchdog not fed */
    fk.fail = 1;
    nadir_bridge_set_time(&b, 5000000000u, 0);
    good_cmd(&m, 3);
    send(l, &m);
    CHECK(nadir_bridge_poll(&b, 100) >= 1);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT((long)b.cnt.wheel_if_errors, 1);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WHEEL_IF_ERROR], 1);
    CHECK_EQ_INT((long)b.t_last_valid_ns, 4600000000L);
    fk.fail = 0;

    /* a flood of bad commands: all counted, events capped per second */
    {
        int64_t rej0 = b.cnt.rejected;
        int ev0 = sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED];
        uint8_t junk[3] = {1, 2, 3};
        nadir_bridge_set_time(&b, 7000000000u, 0);
        for (i = 0; i < 200; i++) {
            lcm_publish(l, NADIR_CHAN_CMD, junk, sizeof junk);
        }
        for (i = 0; i < 10 && b.cnt.rejected - rej0 < 200; i++) {
            (void)nadir_bridge_poll(&b, 50);
        }
        while (lcm_handle_timeout(l, 0) > 0) {
        }
        CHECK_EQ_INT((long)(b.cnt.rejected - rej0), 200);
        CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED] - ev0,
                     NADIR_BRIDGE_MAX_REJECT_EVENTS_PER_S);
        CHECK_EQ_INT((long)b.rej_events_suppressed, 200 - NADIR_BRIDGE_MAX_REJECT_EVENTS_PER_S);
    }
    nadir_bridge_close(&b);
    nadir_bridge_close(&b);     /* twice is harmless */
    lcm_destroy(l);
}

/* The log (file:// provider) holds what was published and received. */
static void test_log(void)
{
    static nadir_bridge_t b;
    nadir_bridge_cfg_t c;
    nadir_wheel_if_t wif;
    nadir_wheel_command_t m;
    nadir_state_t s;
    nadir_state_extra_t x;
    fake_t fk;
    char path[] = "/tmp/nadir-test-lcm-XXXXXX";
    char file[64];
    lcm_eventlog_t *log;
    lcm_eventlog_event_t *e;
    lcm_t *l;
    int fd, n_state = 0, n_cmd = 0, n_event = 0, n_other = 0, k;

    fd = mkstemp(path);
    CHECK(fd >= 0);
    if (fd < 0) {
        return;
    }
    close(fd);
    remove(path);
    snprintf(file, sizeof file, "%s.lcm", path);
    memset(&fk, 0, sizeof fk);
    wif.ctx = &fk;
    wif.command = fake_command;
    wif.poll = fake_poll;
    l = lcm_create("memq://");
    bridge_cfg(&c);
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), 0);
    CHECK_EQ_INT(nadir_bridge_open_log(&b, file), 0);
    CHECK_EQ_INT(nadir_bridge_open_log(&b, file), -EBUSY);    /* already open */
    CHECK_EQ_INT(nadir_bridge_open_log(NULL, file), -EINVAL);
    good_cmd(&m, 1);
    send(l, &m);
    (void)nadir_bridge_poll(&b, 100);
    memset(&s, 0, sizeof s);
    memset(&x, 0, sizeof x);
    s.att[NADIR_FRAME_ICRF].q_frame_body[3] = 1.0;
    CHECK_EQ_INT(nadir_bridge_publish_state(&b, &s, 4, &x), 0);
    nadir_bridge_close(&b);
    lcm_destroy(l);
    log = lcm_eventlog_create(file, "r");
    CHECK(log != NULL);
    if (log == NULL) {
        return;
    }
    for (k = 0; k < 100 && (e = lcm_eventlog_read_next_event(log)) != NULL; k++) {
        nadir_fsw_state_t ms;
        nadir_wheel_command_t mc;
        nadir_fsw_event_t me;
        if (strcmp(e->channel, NADIR_CHAN_STATE) == 0
            && nadir_fsw_state_t_decode(e->data, 0, e->datalen, &ms) == e->datalen) {
            n_state++;
        } else if (strcmp(e->channel, NADIR_CHAN_CMD) == 0
                   && nadir_wheel_command_t_decode(e->data, 0, e->datalen, &mc) == e->datalen) {
            n_cmd++;
            CHECK_EQ_INT((long)mc.seq, 1);
        } else if (strcmp(e->channel, NADIR_CHAN_EVENT) == 0
                   && nadir_fsw_event_t_decode(e->data, 0, e->datalen, &me) == e->datalen) {
            n_event++;
        } else {
            n_other++;
        }
        lcm_eventlog_free_event(e);
    }
    lcm_eventlog_destroy(log);
    remove(file);
    CHECK_EQ_INT(n_state, 1);
    CHECK_EQ_INT(n_cmd, 1);
    CHECK_EQ_INT(n_event, 1);    /* WATCHDOG_CLEAR */
    CHECK_EQ_INT(n_other, 0);
}

static void test_opts(void)
{
    nadir_bridge_cfg_t c;
    char a0[] = "prog", a1[] = "--url", a2[] = "memq://", a3[] = "--chan-cmd",
         a4[] = "CMD2", a5[] = "--other", a6[] = "--chan-event";
    char longname[80];
    char *argv[8];
    int i = 1;
    FILE *null = fopen("/dev/null", "w");
    argv[0] = a0; argv[1] = a1; argv[2] = a2; argv[3] = a3; argv[4] = a4;
    argv[5] = a5; argv[6] = a6; argv[7] = NULL;
    nadir_bridge_cfg_default(&c);
    CHECK(strcmp(c.chan_state, NADIR_CHAN_STATE) == 0);
    CHECK(c.url == NULL);
    CHECK_EQ_INT(nadir_lcm_opt(7, argv, &i, &c, null), 1);
    CHECK_EQ_INT(i, 3);
    CHECK(strcmp(c.url, "memq://") == 0);
    CHECK_EQ_INT(nadir_lcm_opt(7, argv, &i, &c, null), 1);
    CHECK_EQ_INT(i, 5);
    CHECK(strcmp(c.chan_cmd, "CMD2") == 0);
    CHECK_EQ_INT(nadir_lcm_opt(7, argv, &i, &c, null), 0);
    CHECK_EQ_INT(i, 5);
    i = 6;
    CHECK_EQ_INT(nadir_lcm_opt(7, argv, &i, &c, null), -EINVAL);   /* no value */
    memset(longname, 'A', sizeof longname - 1);
    longname[sizeof longname - 1] = '\0';
    argv[4] = longname;
    i = 3;
    CHECK_EQ_INT(nadir_lcm_opt(7, argv, &i, &c, null), -EINVAL);   /* too long */
    CHECK(strcmp(c.chan_cmd, "CMD2") == 0);
    if (null != NULL) {
        fclose(null);
    }
}

int main(void)
{
    test_check();
    test_bridge();
    test_log();
    test_opts();
    return HARNESS_DONE();
}
