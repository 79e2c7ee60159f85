/*
 * test_lcm_auth.c - the authenticated command link, attacked (no network:
 * the check itself, the bridge and the controller on memq://):
 *   - forged: no MAC, unknown key ids, a wrong key, random MACs, every bit
 *     of a good MAC flipped, every field of a signed command changed after
 *     signing (the canonical encoding covers them all);
 *   - replayed, stale, out of window, integer extremes in seq, session and
 *     utime (no overflow: run under UBSan by make asan);
 *   - one datagram (forged or authentic) with seq = INT64_MAX does not
 *     lock later commands out; a restarted controller (new session) is
 *     taken, a replay of its old session is not;
 *   - the bridge: each refusal counted under its reason, the wheels and
 *     the bridge's command state unchanged (memcmp), events rate-limited;
 *   - key files: mode, owner, symlink, fifo, device, directory, size,
 *     non-hex, NUL bytes, all-zero key, ids; never a key byte in a message;
 *   - the controller: seq overflow starts a new session, commands verify.
 *
 *   test_lcm_auth --bench   MAC cost per command (median, us) and its bytes
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>
#include <sodium.h>

#include "bridge.h"
#include "cmd_auth.h"
#include "ctrl.h"
#include "harness.h"
#include "lcmopt.h"
#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"
#include "silcfg.h"

#define SESSION 0x5eed5eedLL

static unsigned char g_key[NADIR_KEY_LEN], g_key2[NADIR_KEY_LEN];
static nadir_keyring_t g_ring;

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

static void cmd(nadir_wheel_command_t *m, int64_t session, int64_t seq)
{
    int i;
    memset(m, 0, sizeof *m);
    m->utime = nadir_lcm_utime_now();
    m->seq = seq;
    m->session = session;
    m->state_seq = 3;
    m->n_wheels = 4;
    for (i = 0; i < 4; i++) {
        m->mode[i] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;
        m->setpoint[i] = 1e-3 * (i % 2 ? -1.0 : 1.0);
    }
    m->timeout_s = 1.0;
}

static void sign(nadir_wheel_command_t *m)
{
    CHECK_EQ_INT(nadir_lcm_cmd_sign(m, 1, g_key), 0);
}

/* Check m (encoded) against the ring after (session, last_seq, last_utime). */
static int chk_full(const nadir_wheel_command_t *m, const nadir_keyring_t *kr,
                    int64_t session, int64_t last_seq, int64_t last_utime,
                    nadir_wheel_cmd_t *out, nadir_cmd_verdict_t *v)
{
    uint8_t buf[1024];
    nadir_cmd_limits_t l;
    nadir_cmd_ctx_t ctx;
    int n = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, m);
    limits(&l);
    ctx.keys = kr;
    ctx.session = session;
    ctx.last_seq = last_seq;
    ctx.last_utime_us = last_utime;
    ctx.now_us = nadir_lcm_utime_now();
    return nadir_lcm_cmd_check(buf, (size_t)n, &l, &ctx, out, NULL, v);
}

/* A refusal for reason, with out untouched (memcmp). */
static int g_refused, g_refused_ok;
static void expect_refused(const nadir_wheel_command_t *m, int64_t session, int64_t last,
                           int64_t last_utime, int reason)
{
    nadir_wheel_cmd_t out, ref;
    nadir_cmd_verdict_t v;
    int r;
    memset(&out, 0xab, sizeof out);
    memcpy(&ref, &out, sizeof ref);
    r = chk_full(m, &g_ring, session, last, last_utime, &out, &v);
    g_refused++;
    if (r == reason && memcmp(&out, &ref, sizeof out) == 0) {
        g_refused_ok++;
    } else {
        printf("  refused as %d (%s), want %d (%s)\n", r, nadir_lcm_reject_str(r), reason,
               nadir_lcm_reject_str(reason));
    }
}

static void test_check_auth(void)
{
    nadir_wheel_command_t m, g;
    nadir_wheel_cmd_t out;
    nadir_cmd_verdict_t v;
    unsigned char c1[NADIR_CMD_CANON_LEN], c2[NADIR_CMD_CANON_LEN];
    int i, k, n_fields = 0;
    int64_t now = nadir_lcm_utime_now();

    /* a signed command is accepted; the same unsigned is not */
    cmd(&g, SESSION, 10);
    sign(&g);
    CHECK_EQ_INT(g.key_id, 1);
    CHECK_EQ_INT(chk_full(&g, &g_ring, 0, 0, 0, &out, &v), 0);
    CHECK_EQ_INT(chk_full(&g, &g_ring, SESSION, 9, 0, &out, &v), 0);
    CHECK_EQ_INT((long)out.n, 4);
    CHECK_NEAR(out.sp[1].setpoint, -1e-3, 0.0);
    CHECK_EQ_INT(chk_full(&g, NULL, 0, 0, 0, &out, &v), 0);      /* insecure */

    g_refused = g_refused_ok = 0;
    /* forged: no MAC at all (key id 0), whatever the mac bytes */
    cmd(&m, SESSION, 10);
    expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_NO_MAC);
    memcpy(m.mac, g.mac, sizeof m.mac);
    expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_NO_MAC);
    /* unknown key ids */
    {
        static const int32_t ids[] = {2, 3, 255, 65535, 65536, INT32_MAX, -1, INT32_MIN};
        for (k = 0; k < (int)(sizeof ids / sizeof ids[0]); k++) {
            m = g;
            m.key_id = ids[k];
            expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_UNKNOWN_KEY);
        }
    }
    /* a wrong key under the right id */
    cmd(&m, SESSION, 10);
    CHECK_EQ_INT(nadir_lcm_cmd_sign(&m, 1, g_key2), 0);
    expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_BAD_MAC);
    /* random MACs: 2000 */
    for (k = 0; k < 2000; k++) {
        m = g;
        randombytes_buf(m.mac, sizeof m.mac);
        expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_BAD_MAC);
    }
    /* every bit of the good MAC flipped: 256 */
    for (k = 0; k < 8 * NADIR_MAC_LEN; k++) {
        m = g;
        m.mac[k / 8] = (uint8_t)(m.mac[k / 8] ^ (1u << (k % 8)));
        expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_BAD_MAC);
    }
    /* every field changed after signing, unused entries too */
#define FIELD(stmt) do { m = g; stmt; expect_refused(&m, 0, 0, 0, \
                         NADIR_FSW_EVENT_T_REJ_BAD_MAC); n_fields++; } while (0)
    FIELD(m.utime++);
    FIELD(m.seq++);
    FIELD(m.seq = INT64_MAX);
    FIELD(m.state_seq--);
    FIELD(m.session ^= 1);
    FIELD(m.n_wheels = 5);
    FIELD(m.timeout_s = 0.5);
    FIELD(m.timeout_s = -m.timeout_s);
    for (i = 0; i < 8; i++) {
        FIELD(m.mode[i] = (int8_t)(m.mode[i] ^ 1));
        FIELD(m.setpoint[i] = -m.setpoint[i]);
        FIELD(m.setpoint[i] = nextafter(m.setpoint[i], 1.0));
    }
    FIELD(m.setpoint[0] = 0.0; g.setpoint[0] = -0.0);   /* -0 and +0 differ */
    g.setpoint[0] = 1e-3;
#undef FIELD
    printf("forged commands: %d refused of %d (fields changed after signing: %d)\n",
           g_refused_ok, g_refused, n_fields);
    CHECK_EQ_INT(g_refused_ok, g_refused);
    CHECK(g_refused >= 2000 + 256 + 8 + 30);

    /* the canonical encoding: 125 bytes, each field changes it */
    nadir_lcm_cmd_canon(&g, c1);
    CHECK(memcmp(c1, "NADIRWC1", 8) == 0);
    m = g;
    memset(m.mac, 0x77, sizeof m.mac);   /* the MAC is not part of it */
    nadir_lcm_cmd_canon(&m, c2);
    CHECK(memcmp(c1, c2, sizeof c1) == 0);
    CHECK_EQ_INT(c1[11], 1);             /* key id 1, big-endian */
    CHECK_EQ_INT(c1[8] | c1[9] | c1[10], 0);
    CHECK_EQ_INT(c1[8 + 4 + 8 + 7], 10); /* seq 10 after key id and session */

    /* freshness and order: authentic, but refused */
    g_refused = g_refused_ok = 0;
    cmd(&m, SESSION, 10); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED);   /* replayed */
    expect_refused(&m, SESSION, 11, 0, NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    expect_refused(&m, SESSION, INT64_MAX, 0, NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    cmd(&m, SESSION, 10 + NADIR_BRIDGE_SEQ_WINDOW + 1); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_WINDOW);
    cmd(&m, SESSION, INT64_MAX); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_WINDOW);
    expect_refused(&m, SESSION + 1, 10, now - 1000000, NADIR_FSW_EVENT_T_REJ_WINDOW);
    cmd(&m, SESSION, 0); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    cmd(&m, SESSION, INT64_MIN); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_SEQ_STALE);
    /* session 0; an older session (utime not after the last accepted) */
    cmd(&m, 0, 11); sign(&m);
    expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_REPLAY);
    cmd(&m, SESSION - 1, 1); sign(&m);
    expect_refused(&m, SESSION, 10, m.utime, NADIR_FSW_EVENT_T_REJ_REPLAY);
    expect_refused(&m, SESSION, 10, m.utime + 1, NADIR_FSW_EVENT_T_REJ_REPLAY);
    expect_refused(&m, SESSION, 10, INT64_MAX, NADIR_FSW_EVENT_T_REJ_REPLAY);
    /* stale or future stamps, and the extremes */
    {
        static const int64_t d[] = {-10500000, 10500000, -3600000000LL};
        static const int64_t abs_t[] = {0, -1, 1, INT64_MIN, INT64_MAX, INT64_MAX - 1};
        for (k = 0; k < 3; k++) {
            cmd(&m, SESSION, 11); m.utime = now + d[k]; sign(&m);
            expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_STALE);
        }
        for (k = 0; k < 6; k++) {
            cmd(&m, SESSION, 11); m.utime = abs_t[k]; sign(&m);
            expect_refused(&m, SESSION, 10, 0, NADIR_FSW_EVENT_T_REJ_STALE);
            expect_refused(&m, 0, 0, 0, NADIR_FSW_EVENT_T_REJ_STALE);
        }
    }
    printf("authentic but replayed, stale or out of window: %d refused of %d\n",
           g_refused_ok, g_refused);
    CHECK_EQ_INT(g_refused_ok, g_refused);
    CHECK(g_refused >= 25);

    /* what is taken: the next in window, a new session from 1 with a
     * later utime, and anything >= 1 as the very first */
    cmd(&m, SESSION, 10 + NADIR_BRIDGE_SEQ_WINDOW); sign(&m);
    CHECK_EQ_INT(chk_full(&m, &g_ring, SESSION, 10, 0, &out, &v), 0);
    cmd(&m, SESSION + 7, 1); sign(&m);
    CHECK_EQ_INT(chk_full(&m, &g_ring, SESSION, 500, m.utime - 1, &out, &v), 0);
    cmd(&m, SESSION + 7, NADIR_BRIDGE_SEQ_WINDOW); sign(&m);
    CHECK_EQ_INT(chk_full(&m, &g_ring, SESSION, 500, m.utime - 1, &out, &v), 0);
    cmd(&m, SESSION, INT64_MAX - 5); sign(&m);
    CHECK_EQ_INT(chk_full(&m, &g_ring, 0, 0, 0, &out, &v), 0);
    /* rotation: a second key under id 2 */
    {
        nadir_keyring_t kr = g_ring;
        CHECK_EQ_INT(nadir_keyring_add(&kr, 2, g_key2, NULL), 0);
        cmd(&m, SESSION, 11);
        CHECK_EQ_INT(nadir_lcm_cmd_sign(&m, 2, g_key2), 0);
        CHECK_EQ_INT(chk_full(&m, &kr, SESSION, 10, 0, &out, &v), 0);
        CHECK_EQ_INT(chk_full(&m, &g_ring, SESSION, 10, 0, &out, &v),
                     NADIR_FSW_EVENT_T_REJ_UNKNOWN_KEY);
        m.key_id = 1;   /* key 2's MAC under id 1 */
        CHECK_EQ_INT(chk_full(&m, &kr, SESSION, 10, 0, &out, &v), NADIR_FSW_EVENT_T_REJ_BAD_MAC);
        nadir_keyring_wipe(&kr);
        CHECK_EQ_INT((long)kr.n, 0);
        CHECK(sodium_is_zero(kr.key[1], NADIR_KEY_LEN));
    }
    CHECK_EQ_INT(nadir_lcm_cmd_sign(&m, 0, g_key), -ERANGE);
    CHECK_EQ_INT(nadir_lcm_cmd_sign(&m, 65536, g_key), -ERANGE);
    CHECK(strcmp(nadir_lcm_reject_str(NADIR_FSW_EVENT_T_REJ_BAD_MAC), "bad-mac") == 0);
    CHECK(strcmp(nadir_lcm_reject_str(NADIR_FSW_EVENT_T_REJ_WINDOW), "out-of-window") == 0);
}

/* ---- the bridge with a key, on memq:// ---- */
typedef struct {
    int n_cmd;
    nadir_wheel_cmd_t last;
} fake_t;

static int fake_command(void *ctx, const nadir_wheel_cmd_t *c, uint64_t now_ns)
{
    fake_t *f = ctx;
    (void)now_ns;
    f->n_cmd++;
    f->last = *c;
    return 0;
}

static int fake_poll(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[], size_t n)
{
    (void)ctx;
    (void)now_ns;
    memset(st, 0, n * sizeof st[0]);
    return 0;
}

typedef struct {
    int kinds[16];
    nadir_fsw_event_t event;
    nadir_fsw_state_t state;
    int n_state;
} sink_t;

static void on_event(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_event_t_decode(rb->data, 0, (int)rb->data_size, &s->event) > 0
        && s->event.kind >= 0 && s->event.kind < 16) {
        s->kinds[s->event.kind]++;
    }
}

static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_state_t_decode(rb->data, 0, (int)rb->data_size, &s->state) > 0) {
        s->n_state++;
    }
}

static void send_m(lcm_t *l, const nadir_wheel_command_t *m)
{
    uint8_t buf[1024];
    int n = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, m);
    CHECK(n > 0 && lcm_publish(l, NADIR_CHAN_CMD, buf, (unsigned)n) == 0);
}

/* What a refusal must leave as it was. */
typedef struct {
    int64_t last_seq, session, last_utime_us, last_state_seq, accepted;
    nadir_wheel_cmd_t applied;
    int safe, n_cmd;
    nadir_wheel_cmd_t wheels_last;
} cmd_state_t;

static void snap(const nadir_bridge_t *b, const fake_t *fk, cmd_state_t *s)
{
    memset(s, 0, sizeof *s);
    s->last_seq = b->last_seq;
    s->session = b->session;
    s->last_utime_us = b->last_utime_us;
    s->last_state_seq = b->last_state_seq;
    s->accepted = b->cnt.accepted;
    s->applied = b->applied;
    s->safe = b->safe;
    s->n_cmd = fk->n_cmd;
    s->wheels_last = fk->last;
}

static void test_bridge_auth(void)
{
    static nadir_bridge_t b;
    nadir_bridge_cfg_t c;
    nadir_wheel_if_t wif;
    nadir_wheel_command_t m, old;
    nadir_state_t s;
    nadir_state_extra_t x;
    cmd_state_t before, after;
    fake_t fk;
    sink_t sk;
    lcm_t *l = lcm_create("memq://");
    int k;
    int64_t rej0[NADIR_BRIDGE_N_REASONS];

    CHECK(l != NULL);
    if (l == NULL) {
        return;
    }
    memset(&fk, 0, sizeof fk);
    memset(&sk, 0, sizeof sk);
    lcm_subscribe(l, NADIR_CHAN_EVENT, on_event, &sk);
    lcm_subscribe(l, NADIR_CHAN_STATE, on_state, &sk);
    wif.ctx = &fk;
    wif.command = fake_command;
    wif.poll = fake_poll;
    nadir_bridge_cfg_default(&c);
    limits(&c.lim);
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), -EINVAL);    /* no key, not insecure */
    c.keys = g_ring;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), 0);
    nadir_keyring_wipe(&c.keys);
    nadir_bridge_set_time(&b, 1000000000u, 0);

    /* an authentic command from session A */
    cmd(&m, SESSION, 1); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.accepted, 1);
    CHECK(!b.safe);
    old = m;

    /* the attacks, one datagram each; after each, the command state is
     * unchanged and the refusal counted under its reason */
    memcpy(rej0, b.cnt.by_reason, sizeof rej0);
    snap(&b, &fk, &before);
    cmd(&m, SESSION, INT64_MAX); send_m(l, &m);                          /* forged, no MAC */
    cmd(&m, SESSION, INT64_MAX); m.key_id = 1; randombytes_buf(m.mac, 32); send_m(l, &m);
    cmd(&m, SESSION, 2); CHECK_EQ_INT(nadir_lcm_cmd_sign(&m, 1, g_key2), 0); send_m(l, &m);
    cmd(&m, SESSION, 2); sign(&m); m.key_id = 9; send_m(l, &m);          /* unknown id */
    send_m(l, &old);                                                     /* replayed */
    cmd(&m, SESSION, INT64_MAX); sign(&m); send_m(l, &m);                /* authentic, jump */
    cmd(&m, SESSION, 2); m.utime = INT64_MAX; sign(&m); send_m(l, &m);   /* overflow stamp */
    cmd(&m, SESSION, 2); m.utime -= 60000000; sign(&m); send_m(l, &m);   /* a minute old */
    cmd(&m, SESSION, 2); m.setpoint[0] = 1e300; sign(&m); send_m(l, &m); /* absurd torque */
    cmd(&m, SESSION, 2); m.setpoint[1] = NAN; sign(&m); send_m(l, &m);
    for (k = 0; k < 10 && b.cnt.received < 11; k++) {
        (void)nadir_bridge_poll(&b, 50);
    }
    snap(&b, &fk, &after);
    CHECK(memcmp(&before, &after, sizeof before) == 0);
    CHECK_EQ_INT((long)b.cnt.received, 11);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_NO_MAC] - rej0[10]), 1);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_BAD_MAC] - rej0[12]), 2);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_UNKNOWN_KEY] - rej0[11]), 1);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED] - rej0[6]), 1);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_WINDOW] - rej0[15]), 1);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_STALE] - rej0[14]), 2);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_SETPOINT] - rej0[5]), 1);
    CHECK_EQ_INT((long)(b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_NONFINITE] - rej0[3]), 1);
    /* ... and the link is not locked: the next authentic command is taken */
    cmd(&m, SESSION, 2); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.accepted, 2);
    CHECK_EQ_INT((long)b.last_seq, 2);
    CHECK_EQ_INT(fk.n_cmd, 3);   /* safe at init, then 2 commands */
    /* a gap within the session is counted */
    cmd(&m, SESSION, 10); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.seq_gap, 7);

    /* the controller restarts: new session from 1, taken; then a replay of
     * the old session (older utime) is refused */
    {
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
    cmd(&m, SESSION + 1, 1); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.session, (long)(SESSION + 1));
    CHECK_EQ_INT((long)b.last_seq, 1);
    snap(&b, &fk, &before);
    old.seq = 11;           /* even re-signed by the key holder: older stamp */
    sign(&old);
    send_m(l, &old);
    (void)nadir_bridge_poll(&b, 50);
    snap(&b, &fk, &after);
    CHECK(memcmp(&before, &after, sizeof before) == 0);
    CHECK_EQ_INT((long)b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_REPLAY], 1);

    /* a flood of forged commands: all counted, events capped per second */
    {
        int64_t rej = b.cnt.rejected;
        int ev0;
        while (lcm_handle_timeout(l, 0) > 0) {
        }
        ev0 = sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED];
        nadir_bridge_set_time(&b, 9000000000u, 0);
        snap(&b, &fk, &before);
        for (k = 0; k < 500; k++) {
            cmd(&m, SESSION + 1, 2 + k); m.key_id = 1;
            randombytes_buf(m.mac, sizeof m.mac);
            send_m(l, &m);
        }
        for (k = 0; k < 20 && b.cnt.rejected - rej < 500; k++) {
            (void)nadir_bridge_poll(&b, 20);
        }
        while (lcm_handle_timeout(l, 0) > 0) {
        }
        snap(&b, &fk, &after);
        CHECK(memcmp(&before, &after, sizeof before) == 0);
        CHECK_EQ_INT((long)(b.cnt.rejected - rej), 500);
        CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_CMD_REJECTED] - ev0,
                     NADIR_BRIDGE_MAX_REJECT_EVENTS_PER_S);
    }
    /* secure: no INSECURE anywhere */
    memset(&s, 0, sizeof s);
    memset(&x, 0, sizeof x);
    s.att[NADIR_FRAME_ICRF].q_frame_body[3] = 1.0;
    CHECK_EQ_INT(nadir_bridge_publish_state(&b, &s, 4, &x), 0);
    CHECK_EQ_INT(nadir_bridge_event(&b, NADIR_FSW_EVENT_T_KIND_HEALTH, 0, 0, -1, 0.0, 0), 0);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT(sk.n_state, 1);
    CHECK_EQ_INT(sk.state.faults & NADIR_FSW_STATE_T_FAULT_INSECURE, 0);
    CHECK_EQ_INT(sk.event.insecure, 0);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_INSECURE], 0);
    CHECK_EQ_INT((long)sk.event.n_rejected[NADIR_FSW_EVENT_T_REJ_BAD_MAC], 502);
    nadir_bridge_close(&b);
    CHECK(sodium_is_zero(b.cfg.keys.key[0], NADIR_KEY_LEN));

    /* a fresh bridge whose first command has seq INT64_MAX (authentic):
     * taken; the same again is a repeat; the controller's next session
     * from 1 is taken (no overflow anywhere: UBSan) */
    nadir_bridge_cfg_default(&c);
    limits(&c.lim);
    c.keys = g_ring;
    CHECK_EQ_INT(nadir_bridge_init(&b, &c, l, wif), 0);
    nadir_keyring_wipe(&c.keys);
    cmd(&m, SESSION + 50, INT64_MAX); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.accepted, 1);
    send_m(l, &m);
    cmd(&m, SESSION + 50, INT64_MIN); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED], 1);
    CHECK_EQ_INT((long)b.cnt.by_reason[NADIR_FSW_EVENT_T_REJ_SEQ_STALE], 1);
    {
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
    cmd(&m, SESSION + 51, 1); sign(&m); send_m(l, &m);
    (void)nadir_bridge_poll(&b, 50);
    CHECK_EQ_INT((long)b.cnt.accepted, 2);
    CHECK_EQ_INT((long)b.last_seq, 1);
    CHECK_EQ_INT((long)b.cnt.seq_gap, 0);
    nadir_bridge_close(&b);
    lcm_destroy(l);
}

/* ---- key files ---- */
static char g_dir[] = "/tmp/nadir-test-key-XXXXXX";

static void put_file(const char *path, const void *data, size_t n, mode_t mode)
{
    int fd;
    (void)unlink(path);
    fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0600);
    CHECK(fd >= 0);
    if (fd < 0) {
        return;
    }
    CHECK(write(fd, data, n) == (ssize_t)n);
    CHECK(fchmod(fd, mode) == 0);
    close(fd);
}

static int g_kf, g_kf_ok;
static void expect_key_refused(const char *arg, const char *why_part)
{
    nadir_keyring_t kr, ref;
    char why[512], hex[2 * NADIR_KEY_LEN + 1];
    memset(&kr, 0, sizeof kr);
    memcpy(&ref, &kr, sizeof ref);
    g_kf++;
    (void)sodium_bin2hex(hex, sizeof hex, g_key, sizeof g_key);
    why[0] = '\0';
    if (nadir_keyring_add_arg(&kr, arg, why, sizeof why) < 0
        && memcmp(&kr, &ref, sizeof kr) == 0 && strstr(why, why_part) != NULL
        && strstr(why, hex) == NULL && strstr(why, hex + 10) == NULL) {
        g_kf_ok++;
    } else {
        printf("  key file '%s': '%s' (want '%s')\n", arg, why, why_part);
    }
}

static void test_key_files(void)
{
    char hex[2 * NADIR_KEY_LEN + 2], p[128], a[160], why[512], bad[80];
    nadir_keyring_t kr;
    struct stat st;
    int k;
    mode_t um;

    if (mkdtemp(g_dir) == NULL) {
        CHECK(0);
        return;
    }
    (void)sodium_bin2hex(hex, sizeof hex, g_key, sizeof g_key);
    /* good: 64 hex characters, with or without one newline; upper case */
    snprintf(p, sizeof p, "%s/good", g_dir);
    put_file(p, hex, 64, 0600);
    memset(&kr, 0, sizeof kr);
    CHECK_EQ_INT(nadir_keyring_add_arg(&kr, p, why, sizeof why), 0);
    CHECK_EQ_INT((long)kr.n, 1);
    CHECK_EQ_INT(kr.id[0], 1);
    CHECK(memcmp(kr.key[0], g_key, NADIR_KEY_LEN) == 0);
    hex[64] = '\n';
    put_file(p, hex, 65, 0400);
    snprintf(a, sizeof a, "7:%s", p);
    CHECK_EQ_INT(nadir_keyring_add_arg(&kr, a, why, sizeof why), 0);    /* id 7 too */
    CHECK_EQ_INT(kr.id[1], 7);
    CHECK_EQ_INT((long)kr.n, 2);
    CHECK_EQ_INT(nadir_keyring_add_arg(&kr, a, why, sizeof why), -EEXIST);   /* id twice */
    CHECK(strstr(why, "twice") != NULL);
    nadir_keyring_wipe(&kr);

    g_kf = g_kf_ok = 0;
    /* modes: any group or other bit */
    for (k = 0; k < 6; k++) {
        static const mode_t modes[] = {0604, 0640, 0660, 0644, 0666, 0601};
        put_file(p, hex, 65, modes[k]);
        expect_key_refused(p, "group or others");
    }
    /* not owned by us (root can give it away) */
    put_file(p, hex, 65, 0600);
    if (geteuid() == 0 && chown(p, 1, 1) == 0) {
        expect_key_refused(p, "not owned");
    }
    /* sizes and contents */
    {
        static const size_t lens[] = {0, 1, 32, 63, 66, 128, 4096};
        static char buf[4096];
        for (k = 0; k < 7; k++) {
            memset(buf, 'a', sizeof buf);
            put_file(p, buf, lens[k], 0600);
            expect_key_refused(p, "64 hexadecimal");
        }
        memcpy(buf, hex, 64);
        buf[64] = 'x';                      /* not a newline */
        put_file(p, buf, 65, 0600);
        expect_key_refused(p, "64 hexadecimal");
        memcpy(buf, hex, 64);
        buf[10] = 'g';                      /* not hex */
        put_file(p, buf, 64, 0600);
        expect_key_refused(p, "64 hexadecimal");
        memcpy(buf, hex, 64);
        buf[0] = '\0';                      /* a NUL byte */
        put_file(p, buf, 64, 0600);
        expect_key_refused(p, "64 hexadecimal");
        memcpy(buf, hex, 64);
        buf[63] = '\0';
        put_file(p, buf, 65, 0600);
        expect_key_refused(p, "64 hexadecimal");
        memcpy(buf, hex, 63);
        buf[63] = ' ';
        put_file(p, buf, 64, 0600);
        expect_key_refused(p, "64 hexadecimal");
        memset(buf, '0', 64);               /* all zeros */
        put_file(p, buf, 64, 0600);
        expect_key_refused(p, "all zeros");
    }
    /* not a regular file: a symlink to a good one, a fifo, devices, a dir */
    snprintf(p, sizeof p, "%s/good", g_dir);
    put_file(p, hex, 65, 0600);
    snprintf(a, sizeof a, "%s/link", g_dir);
    CHECK(symlink(p, a) == 0);
    expect_key_refused(a, "symbolic link");
    snprintf(a, sizeof a, "%s/fifo", g_dir);
    CHECK(mkfifo(a, 0600) == 0);
    expect_key_refused(a, "not a regular file");    /* and it does not hang */
    expect_key_refused("/dev/zero", "not a regular file");
    expect_key_refused("/dev/null", "not a regular file");
    expect_key_refused(g_dir, "not a regular file");
    snprintf(a, sizeof a, "%s/none", g_dir);
    expect_key_refused(a, "No such file");
    /* the argument */
    snprintf(a, sizeof a, "0:%s", p);
    expect_key_refused(a, "key id 0");
    snprintf(a, sizeof a, "65536:%s", p);
    expect_key_refused(a, "key id 65536");
    snprintf(a, sizeof a, "99999999999:%s", p);   /* not an id: a path */
    expect_key_refused(a, "No such file");
    expect_key_refused("3:", "empty path");
    expect_key_refused("", "empty path");
    printf("key files and arguments: %d refused of %d, none with key bytes in the "
           "message, the ring unchanged\n", g_kf_ok, g_kf);
    CHECK_EQ_INT(g_kf_ok, g_kf);
    CHECK(g_kf >= 25);
    /* at most 4 keys */
    memset(&kr, 0, sizeof kr);
    for (k = 1; k <= 5; k++) {
        unsigned char key[NADIR_KEY_LEN];
        const char *w = NULL;
        memset(key, k, sizeof key);
        CHECK_EQ_INT(nadir_keyring_add(&kr, k, key, &w), k <= 4 ? 0 : -E2BIG);
        if (k == 5) {
            CHECK(w != NULL && strstr(w, "too many") != NULL);
        }
    }
    nadir_keyring_wipe(&kr);

    /* a fresh key file: 0600 whatever the umask, never over an existing
     * file or through a symlink, and it loads */
    um = umask(0);
    snprintf(p, sizeof p, "%s/fresh", g_dir);
    CHECK_EQ_INT(nadir_key_file_create(p), 0);
    CHECK(stat(p, &st) == 0 && (st.st_mode & 0777) == 0600 && st.st_size == 65);
    CHECK_EQ_INT(nadir_key_file_create(p), -EEXIST);
    snprintf(bad, sizeof bad, "%s/link2", g_dir);
    snprintf(a, sizeof a, "%s/target", g_dir);
    CHECK(symlink(a, bad) == 0);
    CHECK_EQ_INT(nadir_key_file_create(bad), -EEXIST);   /* O_EXCL: the link exists */
    CHECK(access(a, F_OK) != 0);
    umask(um);
    memset(&kr, 0, sizeof kr);
    CHECK_EQ_INT(nadir_keyring_add_arg(&kr, p, why, sizeof why), 0);
    CHECK(!sodium_is_zero(kr.key[0], NADIR_KEY_LEN));
    nadir_keyring_wipe(&kr);

    /* the shared options: --key-file, --insecure */
    {
        nadir_bridge_cfg_t c;
        char a0[] = "prog", a1[] = "--key-file", a3[] = "--insecure";
        char *argv[5];
        int i = 1;
        FILE *null = fopen("/dev/null", "w");
        snprintf(p, sizeof p, "%s/good", g_dir);
        argv[0] = a0; argv[1] = a1; argv[2] = p; argv[3] = a3; argv[4] = NULL;
        nadir_bridge_cfg_default(&c);
        CHECK_EQ_INT(nadir_lcm_opt(4, argv, &i, &c, null), 1);
        CHECK_EQ_INT(i, 3);
        CHECK_EQ_INT((long)c.keys.n, 1);
        CHECK_EQ_INT(nadir_lcm_opt(4, argv, &i, &c, null), 1);
        CHECK_EQ_INT(c.insecure, 1);
        i = 1;
        argv[2] = g_dir;
        CHECK_EQ_INT(nadir_lcm_opt(4, argv, &i, &c, null), -EINVAL);
        i = 1;
        CHECK_EQ_INT(nadir_lcm_opt(2, argv, &i, &c, null), -EINVAL);   /* no value */
        nadir_keyring_wipe(&c.keys);
        if (null != NULL) {
            fclose(null);
        }
    }
    {
        char cmdline[200];
        snprintf(cmdline, sizeof cmdline, "rm -rf '%s'", g_dir);
        CHECK(system(cmdline) == 0);
    }
}

/* ---- the controller: sessions, signatures, seq overflow ---- */
typedef struct {
    int n;
    nadir_wheel_command_t last;
} cmd_sink_t;

static void on_cmd(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    cmd_sink_t *s = u;
    (void)ch;
    if (nadir_wheel_command_t_decode(rb->data, 0, (int)rb->data_size, &s->last) > 0) {
        s->n++;
    }
}

static void test_ctrl(void)
{
    static sil_cfg_t cfg;
    static ctrl_node_t cn;
    nadir_bridge_cfg_t bc;
    nadir_fsw_state_t st;
    cmd_sink_t cs;
    uint8_t buf[4096];
    lcm_t *l = lcm_create("memq://");
    int n, k;
    int64_t s0;
    FILE *null = fopen("/dev/null", "w");

    CHECK(l != NULL && null != NULL);
    if (l == NULL || null == NULL || sil_cfg_load("sim/scenarios/sil_default.scn", &cfg, stderr) != 0) {
        CHECK(0);
        return;
    }
    memset(&cs, 0, sizeof cs);
    lcm_subscribe(l, NADIR_CHAN_CMD, on_cmd, &cs);
    nadir_bridge_cfg_default(&bc);
    CHECK_EQ_INT(ctrl_node_init(&cn, &cfg, &bc, l, null), -1);   /* no key */
    bc.keys = g_ring;
    CHECK_EQ_INT(ctrl_node_init(&cn, &cfg, &bc, l, stderr), 0);
    nadir_keyring_wipe(&bc.keys);
    CHECK(cn.session > 0);
    s0 = cn.session;
    memset(&st, 0, sizeof st);
    st.n_wheels = 4;
    st.q_lvlh_body[3] = 1.0;
    n = nadir_fsw_state_t_encode(buf, 0, (int)sizeof buf, &st);
    for (k = 0; k < 3; k++) {
        st.seq = k + 1;
        n = nadir_fsw_state_t_encode(buf, 0, (int)sizeof buf, &st);
        CHECK(lcm_publish(l, NADIR_CHAN_STATE, buf, (unsigned)n) == 0);
        while (lcm_handle_timeout(l, 0) > 0) {
        }
    }
    CHECK_EQ_INT(cs.n, 3);
    CHECK_EQ_INT((long)cs.last.seq, 3);
    CHECK_EQ_INT((long)cs.last.session, (long)s0);
    CHECK_EQ_INT(cs.last.key_id, 1);
    CHECK_EQ_INT(nadir_lcm_cmd_verify(&cs.last, g_key), 0);
    /* a forged state claiming cmd_seq INT64_MAX does not move the seq */
    st.seq = 4;
    st.cmd_seq = INT64_MAX;
    n = nadir_fsw_state_t_encode(buf, 0, (int)sizeof buf, &st);
    CHECK(lcm_publish(l, NADIR_CHAN_STATE, buf, (unsigned)n) == 0);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT((long)cs.last.seq, 4);
    /* the end of a session's seq: a new session from 1, no overflow */
    cn.seq = INT64_MAX - 1;
    st.seq = 5;
    n = nadir_fsw_state_t_encode(buf, 0, (int)sizeof buf, &st);
    CHECK(lcm_publish(l, NADIR_CHAN_STATE, buf, (unsigned)n) == 0);
    while (lcm_handle_timeout(l, 0) > 0) {
    }
    CHECK_EQ_INT((long)cs.last.seq, 1);
    CHECK(cs.last.session != s0 && cs.last.session > 0);
    CHECK_EQ_INT(nadir_lcm_cmd_verify(&cs.last, g_key), 0);
    ctrl_node_close(&cn);
    CHECK(sodium_is_zero(cn.bc.keys.key[0], NADIR_KEY_LEN));
    lcm_destroy(l);
    fclose(null);
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static int bench(void)
{
    enum { N = 200000, R = 21 };
    static double t[R];
    nadir_wheel_command_t m;
    nadir_cmd_limits_t l;
    nadir_cmd_ctx_t ctx;
    nadir_wheel_cmd_t out;
    nadir_cmd_verdict_t v;
    uint8_t buf[1024];
    int r, i, n, bad = 0, sz_auth, sz_plain;
    double sign_us, check_us = 0.0, insecure_us = 0.0;
    struct timespec a, b;
    limits(&l);
    cmd(&m, SESSION, 1);
    /* sign: R rounds of N; the median round */
    for (r = 0; r < R; r++) {
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
        for (i = 0; i < N / 10; i++) {
            m.seq = i + 1;
            bad |= nadir_lcm_cmd_sign(&m, 1, g_key);
        }
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
        t[r] = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec))
               / (N / 10) * 1e-3;
    }
    qsort(t, R, sizeof t[0], cmp_d);
    sign_us = t[R / 2];
    /* the whole check of one datagram, with and without the MAC */
    for (i = 0; i < 2; i++) {
        m.seq = 5;
        m.utime = nadir_lcm_utime_now();
        if (i == 0) {
            (void)nadir_lcm_cmd_sign(&m, 1, g_key);
        }
        n = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, &m);
        ctx.keys = i == 0 ? &g_ring : NULL;
        ctx.session = 0;
        ctx.last_seq = 0;
        ctx.last_utime_us = 0;
        ctx.now_us = nadir_lcm_utime_now();
        for (r = 0; r < R; r++) {
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
            for (int j = 0; j < N / 10; j++) {
                bad |= nadir_lcm_cmd_check(buf, (size_t)n, &l, &ctx, &out, NULL, &v);
            }
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &b);
            t[r] = ((double)(b.tv_sec - a.tv_sec) * 1e9 + (double)(b.tv_nsec - a.tv_nsec))
                   / (N / 10) * 1e-3;
        }
        qsort(t, R, sizeof t[0], cmp_d);
        if (i == 0) {
            check_us = t[R / 2];
        } else {
            insecure_us = t[R / 2];
        }
    }
    memset(&m, 0, sizeof m);
    sz_auth = nadir_wheel_command_t_encoded_size(&m);
    sz_plain = sz_auth - 4 - 8 - NADIR_MAC_LEN;
    printf("MAC (crypto_auth, HMAC-SHA-512-256) of one command: %.3f us CPU (median of %d "
           "rounds of %d)\n", sign_us, R, N / 10);
    printf("check of one datagram on the command channel: %.3f us with the MAC, %.3f us "
           "without (median)\n", check_us, insecure_us);
    printf("wheel_command_t: %d bytes encoded, of which key_id 4 + session 8 + mac %d = %d "
           "bytes of authentication (%d without); canonical encoding %d bytes\n",
           sz_auth, NADIR_MAC_LEN, 4 + 8 + NADIR_MAC_LEN, sz_plain, NADIR_CMD_CANON_LEN);
    return bad != 0;
}

int main(int argc, char **argv)
{
    const char *w = NULL;
    if (nadir_auth_init() != 0) {
        printf("FAIL libsodium\n0 passed, 1 failed\n");
        return 1;
    }
    randombytes_buf(g_key, sizeof g_key);
    randombytes_buf(g_key2, sizeof g_key2);
    memset(&g_ring, 0, sizeof g_ring);
    if (nadir_keyring_add(&g_ring, 1, g_key, &w) != 0) {
        printf("FAIL keyring: %s\n0 passed, 1 failed\n", w);
        return 1;
    }
    if (argc > 1 && strcmp(argv[1], "--bench") == 0) {
        return bench();
    }
    test_check_auth();
    test_bridge_auth();
    test_key_files();
    test_ctrl();
    nadir_keyring_wipe(&g_ring);
    return HARNESS_DONE();
}
