/*
 * test_lcm_net.c - the flight module as a separate process on UDP
 * multicast (udpm://...?ttl=0), inside a private network namespace that
 * has only loopback: commands in, state out, the watchdog, typed bad
 * commands and raw malformed datagrams (truncated, wrong fingerprint,
 * huge, garbage) sent into the group; then the whole loop (nadir-fsw and
 * nadir-ctrl as processes, through nadir-sil).  Commands are signed with a
 * key file made for the run; the attacks of an unauthenticated process on
 * the bus (forged, wrong key, unknown key id, replayed, stale, out of
 * window, integer extremes) are each counted under their reason and do
 * not touch the wheels or lock the link; nadir-fsw refuses to start
 * without a key (or with a key file others can read) and says INSECURE
 * everywhere with --insecure; a flood is accounted for (kernel drops read
 * from /proc, seq gaps).
 *
 * Run without arguments, the program re-executes itself under
 * `unshare -n` (root needed; without it the test says SKIP and counts
 * nothing).  It never sends multicast unless /proc/self/net/dev shows
 * loopback only.
 *
 *   test_lcm_net --bench   the figures of docs/performance-lcm.md
 */
#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include <sodium.h>

#include "bridge.h"
#include "cmd_auth.h"
#include "fsw.h"
#include "host_clock.h"
#include "harness.h"
#include "netns.h"
#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"
#include "nadir_wheel_report_t.h"
#include "report.h"
#include "silcfg.h"

#define SCN "sim/scenarios/sil_default.scn"
#define GROUP "239.255.76.67"
#define PORT 7667
#define C_STATE "T_STATE"
#define C_CMD "T_CMD"
#define C_STATUS "T_STATUS"
#define C_EVENT "T_EVENT"

static char g_bin[4200];
/* the run's key: a key file for nadir-fsw, the ring for signing here */
static char g_key_dir[] = "/tmp/nadir-test-netkey-XXXXXX";
static char g_key_path[128];
static nadir_keyring_t g_ring;
static int64_t g_session = 0x77;
static int g_sign = 1;

static int key_setup(void)
{
    char why[512];
    if (mkdtemp(g_key_dir) == NULL) {
        return -1;
    }
    snprintf(g_key_path, sizeof g_key_path, "%s/cmd.key", g_key_dir);
    if (nadir_key_file_create(g_key_path) != 0
        || nadir_keyring_add_file(&g_ring, 1, g_key_path, why, sizeof why) != 0) {
        printf("key: %s\n", why);
        return -1;
    }
    return 0;
}

static void key_teardown(void)
{
    nadir_keyring_wipe(&g_ring);
    (void)unlink(g_key_path);
    (void)rmdir(g_key_dir);
}

/* ---- what the client hears ---- */
typedef struct {
    int n_state, n_status, n_event, bad;
    nadir_fsw_state_t state;
    nadir_wheel_report_t status;
    nadir_fsw_event_t event, health;
    int kinds[16];
    int reasons[16];
} sink_t;

static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_state_t_decode(rb->data, 0, (int)rb->data_size, &s->state) < 0) {
        s->bad++;
        return;
    }
    s->n_state++;
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_wheel_report_t_decode(rb->data, 0, (int)rb->data_size, &s->status) < 0) {
        s->bad++;
        return;
    }
    s->n_status++;
}

static void on_event(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    sink_t *s = u;
    (void)ch;
    if (nadir_fsw_event_t_decode(rb->data, 0, (int)rb->data_size, &s->event) < 0) {
        s->bad++;
        return;
    }
    s->n_event++;
    if (s->event.kind >= 0 && s->event.kind < 16) {
        s->kinds[s->event.kind]++;
    }
    if (s->event.kind == NADIR_FSW_EVENT_T_KIND_CMD_REJECTED && s->event.reason >= 0
        && s->event.reason < 16) {
        s->reasons[s->event.reason]++;
    }
    if (s->event.kind == NADIR_FSW_EVENT_T_KIND_HEALTH) {
        s->health = s->event;
    }
}

static void pump(lcm_t *l, double seconds)
{
    double end = nadir_clock_mono_s() + seconds;
    int k;
    for (k = 0; k < 1000000; k++) {
        double left = end - nadir_clock_mono_s();
        if (left <= 0.0) {
            break;
        }
        (void)lcm_handle_timeout(l, (int)ceil(left * 1e3));
    }
}

static void cmd_fill(nadir_wheel_command_t *m, int64_t seq, double timeout_s)
{
    int i;
    memset(m, 0, sizeof *m);
    m->seq = seq;
    m->n_wheels = 4;
    for (i = 0; i < 4; i++) {
        m->mode[i] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;
        m->setpoint[i] = 1e-4 * (double)(i + 1) * (i % 2 ? -1.0 : 1.0);
    }
    m->timeout_s = timeout_s;
    m->session = g_session;
}

static void cmd_send(lcm_t *l, const char *chan, nadir_wheel_command_t *m)
{
    uint8_t buf[1024];
    int n;
    m->utime = nadir_lcm_utime_now();
    if (g_sign) {
        CHECK(nadir_lcm_cmd_sign(m, 1, g_ring.key[0]) == 0);
    }
    n = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, m);
    CHECK(n > 0 && lcm_publish(l, chan, buf, (unsigned)n) == 0);
}

/* Send m as it is: no fresh stamp, no signature. */
static void raw_send(lcm_t *l, const char *chan, const nadir_wheel_command_t *m)
{
    uint8_t buf[1024];
    int n = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, m);
    CHECK(n > 0 && lcm_publish(l, chan, buf, (unsigned)n) == 0);
}

static pid_t spawn(char *const argv[])
{
    pid_t pid = fork();
    if (pid == 0) {
        execv(argv[0], argv);
        _exit(127);
    }
    return pid;
}

static int wait_exit(pid_t pid, double timeout_s)
{
    int st = 0, k;
    for (k = 0; k < (int)(timeout_s * 100.0) + 1; k++) {
        if (waitpid(pid, &st, WNOHANG) == pid) {
            return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
        }
        struct timespec ts = {0, 10000000};
        nanosleep(&ts, NULL);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
    return -1;
}

/* ---- raw datagrams into the group ---- */
static int raw_sock(struct sockaddr_in *to)
{
    int s = socket(AF_INET, SOCK_DGRAM, 0);
    unsigned char ttl = 0, loop = 1;
    if (s < 0) {
        return -1;
    }
    setsockopt(s, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    setsockopt(s, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
    memset(to, 0, sizeof *to);
    to->sin_family = AF_INET;
    to->sin_port = htons(PORT);
    inet_pton(AF_INET, GROUP, &to->sin_addr);
    return s;
}

static size_t put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
    return 4;
}

static size_t put16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
    return 2;
}

/* LCM short message: "LC02", seqno, channel NUL, payload. */
static int send_short(int s, const struct sockaddr_in *to, uint32_t seqno,
                      const char *chan, const uint8_t *data, size_t len)
{
    static uint8_t pkt[65536];
    size_t n = 0, cl = strlen(chan) + 1;
    if (8 + cl + len > sizeof pkt) {
        return -1;
    }
    n += put32(pkt + n, 0x4c433032u);
    n += put32(pkt + n, seqno);
    memcpy(pkt + n, chan, cl);
    n += cl;
    memcpy(pkt + n, data, len);
    n += len;
    return sendto(s, pkt, n, 0, (const struct sockaddr *)to, sizeof *to) == (ssize_t)n ? 0 : -1;
}

/* LCM fragmented message: "LC03", seqno, size, offset, fragment no, count. */
static int send_long(int s, const struct sockaddr_in *to, uint32_t seqno,
                     const char *chan, const uint8_t *data, uint32_t len, uint32_t frag)
{
    static uint8_t pkt[65536];
    uint32_t off = 0;
    uint16_t k, nfrag = (uint16_t)((len + frag - 1) / frag);
    for (k = 0; k < nfrag; k++) {
        size_t n = 0;
        uint32_t part = len - off < frag ? len - off : frag;
        n += put32(pkt + n, 0x4c433033u);
        n += put32(pkt + n, seqno);
        n += put32(pkt + n, len);
        n += put32(pkt + n, off);
        n += put16(pkt + n, k);
        n += put16(pkt + n, nfrag);
        if (k == 0) {
            size_t cl = strlen(chan) + 1;
            memcpy(pkt + n, chan, cl);
            n += cl;
        }
        memcpy(pkt + n, data + off, part);
        n += part;
        if (sendto(s, pkt, n, 0, (const struct sockaddr *)to, sizeof *to) != (ssize_t)n) {
            return -1;
        }
        off += part;
        {
            /* paced, so that a small kernel receive buffer keeps up */
            struct timespec ts = {0, 3000000};
            nanosleep(&ts, NULL);
        }
    }
    return 0;
}

static int64_t rej(const sink_t *s, int reason)
{
    return s->event.n_rejected[reason];
}

/* The default scenario with the wheel status at 10 Hz (as the state). */
static int scn_variant(char *path, size_t len)
{
    FILE *in = fopen(SCN, "r"), *out;
    char line[4200];
    int fd;
    snprintf(path, len, "/tmp/nadir-test-net-XXXXXX");
    fd = mkstemp(path);
    if (in == NULL || fd < 0) {
        if (in != NULL) {
            fclose(in);
        }
        return -1;
    }
    out = fdopen(fd, "w");
    while (fgets(line, sizeof line, in) != NULL) {
        if (strncmp(line, "sil_status_hz", 13) == 0) {
            fputs("sil_status_hz = 10\n", out);
        } else {
            fputs(line, out);
        }
    }
    fclose(in);
    return fclose(out);
}

/* ---- 1: nadir-fsw alone, the test is the commander ---- */
static void test_fsw_process(void)
{
    char fsw[4300], scn[64];
    char *argv[24];
    sink_t sk;
    lcm_t *l;
    pid_t pid;
    nadir_wheel_command_t m;
    int64_t seq = 0, state_seq0, n_before;
    int i, rc, ns;

    snprintf(fsw, sizeof fsw, "%s/nadir-fsw", g_bin);
    if (scn_variant(scn, sizeof scn) != 0) {
        CHECK(0);
        return;
    }
    i = 0;
    argv[i++] = fsw;
    argv[i++] = scn;
    argv[i++] = (char *)(uintptr_t)"--realtime";
    argv[i++] = (char *)(uintptr_t)"--duration";
    argv[i++] = (char *)(uintptr_t)"120";
    argv[i++] = (char *)(uintptr_t)"--rate";
    argv[i++] = (char *)(uintptr_t)"10";
    argv[i++] = (char *)(uintptr_t)"--chan-state";
    argv[i++] = (char *)(uintptr_t)C_STATE;
    argv[i++] = (char *)(uintptr_t)"--chan-cmd";
    argv[i++] = (char *)(uintptr_t)C_CMD;
    argv[i++] = (char *)(uintptr_t)"--chan-status";
    argv[i++] = (char *)(uintptr_t)C_STATUS;
    argv[i++] = (char *)(uintptr_t)"--chan-event";
    argv[i++] = (char *)(uintptr_t)C_EVENT;
    argv[i++] = (char *)(uintptr_t)"--key-file";
    argv[i++] = g_key_path;
    argv[i] = NULL;     /* no --url: LCM_DEFAULT_URL decides */

    memset(&sk, 0, sizeof sk);
    l = lcm_create(NULL);
    CHECK(l != NULL);
    if (l == NULL) {
        return;
    }
    lcm_subscribe(l, C_STATE, on_state, &sk);
    lcm_subscribe(l, C_STATUS, on_status, &sk);
    lcm_subscribe(l, C_EVENT, on_event, &sk);
    pid = spawn(argv);
    CHECK(pid > 0);
    for (i = 0; i < 50 && sk.n_state == 0; i++) {
        pump(l, 0.1);
    }
    /* state out: at 10 Hz, safe mode before any command */
    CHECK(sk.n_state > 0);
    n_before = sk.n_state;
    pump(l, 0.5);
    CHECK(sk.n_state - n_before >= 2 && sk.n_state - n_before <= 9);
    CHECK(sk.state.n_wheels == 4);
    CHECK((sk.state.faults & NADIR_FSW_STATE_T_FAULT_SAFE_MODE) != 0);
    CHECK(sk.state.h_m > 480e3 && sk.state.h_m < 525e3);
    CHECK(sk.state.pointing_error_rad > 0.17 && sk.state.pointing_error_rad < 0.18);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_START], 1);
    CHECK_EQ_INT(sk.state.faults & NADIR_FSW_STATE_T_FAULT_INSECURE, 0);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_INSECURE], 0);

    /* commands in: 30 commands at 20 Hz, each held 0.5 s */
    for (i = 0; i < 30; i++) {
        cmd_fill(&m, ++seq, 0.5);
        cmd_send(l, C_CMD, &m);
        pump(l, 0.05);
    }
    pump(l, 0.25);
    CHECK_EQ_INT((long)sk.status.cmd_seq, (long)seq);
    CHECK_EQ_INT(sk.status.safe, 0);
    CHECK_EQ_INT(sk.status.mode[2], NADIR_WHEEL_COMMAND_T_MODE_TORQUE);
    CHECK_NEAR(sk.status.setpoint[2], 3e-4, 1e-18);
    CHECK_NEAR(sk.status.torque_N_m[1], -2e-4, 0.0);
    CHECK_EQ_INT((long)sk.state.cmd_seq, (long)seq);
    CHECK_EQ_INT(sk.state.faults & NADIR_FSW_STATE_T_FAULT_SAFE_MODE, 0);
    CHECK_NEAR(sk.state.wheel_torque_N_m[3], -4e-4, 0.0);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_CLEAR], 1);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_TRIP], 0);

    /* the watchdog: silence for longer than 0.5 s puts the wheels in safe mode */
    pump(l, 1.0);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_TRIP], 1);
    CHECK_EQ_INT(sk.status.safe, 1);
    CHECK((sk.state.faults & NADIR_FSW_STATE_T_FAULT_SAFE_MODE) != 0);
    CHECK_NEAR(sk.state.wheel_torque_N_m[3], 0.0, 0.0);
    CHECK_EQ_INT(sk.status.mode[0], NADIR_WHEEL_COMMAND_T_MODE_IDLE);

    /* typed bad commands: each rejected for its reason, none applied */
    cmd_fill(&m, seq + 1, 0.3); m.n_wheels = 3; cmd_send(l, C_CMD, &m);
    cmd_fill(&m, seq + 1, 0.3); m.setpoint[1] = NAN; cmd_send(l, C_CMD, &m);
    cmd_fill(&m, seq + 1, 0.3); m.mode[0] = 9; cmd_send(l, C_CMD, &m);
    cmd_fill(&m, seq + 1, 0.3); m.setpoint[0] = 0.5; cmd_send(l, C_CMD, &m);
    cmd_fill(&m, seq + 1, 100.0); cmd_send(l, C_CMD, &m);
    cmd_fill(&m, seq, 0.3); cmd_send(l, C_CMD, &m);        /* repeated */
    cmd_fill(&m, 1, 0.3); cmd_send(l, C_CMD, &m);          /* stale */
    pump(l, 0.4);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_WHEEL_COUNT], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_NONFINITE], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_MODE], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_SETPOINT], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_TIMEOUT], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED], 1);
    CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_SEQ_STALE], 1);
    CHECK_EQ_INT((long)sk.event.n_cmd_rejected, 7);
    CHECK_EQ_INT(sk.status.safe, 1);
    CHECK_EQ_INT((long)sk.status.cmd_seq, (long)seq);

    /* a process on the bus without the key, and replays of what it heard:
     * each refused for its reason, the wheels stay safe, the link open */
    {
        nadir_wheel_command_t heard;
        unsigned char other[NADIR_KEY_LEN];
        int64_t r0 = sk.event.n_cmd_rejected;
        randombytes_buf(other, sizeof other);
        cmd_fill(&heard, seq, 0.3);                        /* what was accepted last */
        g_sign = 0;
        cmd_fill(&m, seq + 1, 5.0); cmd_send(l, C_CMD, &m);              /* no MAC */
        cmd_fill(&m, INT64_MAX, 5.0); cmd_send(l, C_CMD, &m);            /* no MAC, jump */
        cmd_fill(&m, seq + 1, 5.0); m.utime = nadir_lcm_utime_now();
        CHECK(nadir_lcm_cmd_sign(&m, 1, other) == 0); raw_send(l, C_CMD, &m);  /* wrong key */
        cmd_fill(&m, seq + 1, 5.0); m.utime = nadir_lcm_utime_now();
        CHECK(nadir_lcm_cmd_sign(&m, 2, other) == 0); raw_send(l, C_CMD, &m);  /* unknown id */
        cmd_fill(&m, seq + 1, 5.0); m.key_id = 1; m.utime = nadir_lcm_utime_now();
        randombytes_buf(m.mac, sizeof m.mac); raw_send(l, C_CMD, &m);     /* guessed MAC */
        g_sign = 1;
        /* authentic ones, as recorded or as a confused key holder sends them */
        heard.utime = nadir_lcm_utime_now() - 200000;
        CHECK(nadir_lcm_cmd_sign(&heard, 1, g_ring.key[0]) == 0);
        raw_send(l, C_CMD, &heard);                                      /* replayed */
        cmd_fill(&m, INT64_MAX, 5.0); cmd_send(l, C_CMD, &m);            /* out of window */
        cmd_fill(&m, seq + 1, 5.0); m.utime = nadir_lcm_utime_now() - 30000000;
        CHECK(nadir_lcm_cmd_sign(&m, 1, g_ring.key[0]) == 0); raw_send(l, C_CMD, &m); /* stale */
        cmd_fill(&m, seq + 1, 5.0); m.utime = INT64_MAX;
        CHECK(nadir_lcm_cmd_sign(&m, 1, g_ring.key[0]) == 0); raw_send(l, C_CMD, &m); /* overflow */
        cmd_fill(&m, seq + 1, 5.0); m.session = 0; cmd_send(l, C_CMD, &m);  /* session 0 */
        cmd_fill(&m, seq + 1, 1e300); cmd_send(l, C_CMD, &m);             /* absurd timeout */
        pump(l, 0.4);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_NO_MAC], 2);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_BAD_MAC], 2);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_UNKNOWN_KEY], 1);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_SEQ_REPEATED], 2);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_WINDOW], 1);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_STALE], 2);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_REPLAY], 1);
        CHECK_EQ_INT(sk.reasons[NADIR_FSW_EVENT_T_REJ_TIMEOUT], 2);
        CHECK_EQ_INT((long)(sk.event.n_cmd_rejected - r0), 11);
        CHECK_EQ_INT((long)sk.event.n_rejected[NADIR_FSW_EVENT_T_REJ_BAD_MAC], 2);
        CHECK_EQ_INT(sk.status.safe, 1);
        CHECK_EQ_INT((long)sk.status.cmd_seq, (long)seq);
        CHECK_NEAR(sk.state.wheel_torque_N_m[0], 0.0, 0.0);
        printf("attacks from the bus without the key: %lld refused, wheels safe, cmd_seq %lld\n",
               (long long)(sk.event.n_cmd_rejected - r0), (long long)sk.status.cmd_seq);
        pump(l, 1.0);   /* a new second: rejection events are not capped below */
    }

    /* raw datagrams into the group */
    {
        struct sockaddr_in to;
        static uint8_t huge[300000], junk[2000];
        uint8_t good[512];
        int s = raw_sock(&to), n;
        uint32_t q = 1000;
        int64_t size0 = rej(&sk, NADIR_FSW_EVENT_T_REJ_SIZE);
        int64_t dec0 = rej(&sk, NADIR_FSW_EVENT_T_REJ_DECODE);
        CHECK(s >= 0 && nadir_lcm_only_loopback());
        cmd_fill(&m, seq + 1, 0.3);
        m.utime = nadir_lcm_utime_now();
        n = nadir_wheel_command_t_encode(good, 0, (int)sizeof good, &m);
        /* truncated: the first 10 bytes of a valid command */
        CHECK(send_short(s, &to, q++, C_CMD, good, 10) == 0);
        /* wrong fingerprint, right size */
        good[2] ^= 0x40;
        CHECK(send_short(s, &to, q++, C_CMD, good, (size_t)n) == 0);
        good[2] ^= 0x40;
        /* huge: 300 kB in fragments, and one 60 kB datagram */
        memset(huge, 0x5a, sizeof huge);
        memcpy(huge, good, (size_t)n);
        CHECK(send_long(s, &to, q++, C_CMD, huge, sizeof huge, 60000) == 0);
        {
            struct timespec ts = {0, 20000000};
            nanosleep(&ts, NULL);
        }
        CHECK(send_short(s, &to, q++, C_CMD, huge, 60000) == 0);
        /* garbage that liblcm itself drops: too short, bad magic, a
         * channel name without its end, a fragment beyond its message */
        memset(junk, 'A', sizeof junk);
        CHECK(sendto(s, junk, 3, 0, (struct sockaddr *)&to, sizeof to) == 3);
        CHECK(sendto(s, junk, 1000, 0, (struct sockaddr *)&to, sizeof to) == 1000);
        put32(junk, 0x4c433032u);
        CHECK(sendto(s, junk, sizeof junk, 0, (struct sockaddr *)&to, sizeof to)
              == (ssize_t)sizeof junk);
        {
            uint8_t f[64];
            size_t k = 0;
            k += put32(f + k, 0x4c433033u);
            k += put32(f + k, q++);
            k += put32(f + k, 100);
            k += put32(f + k, 5000);
            k += put16(f + k, 1);
            k += put16(f + k, 2);
            memset(f + k, 0, sizeof f - k);
            CHECK(sendto(s, f, sizeof f, 0, (struct sockaddr *)&to, sizeof to)
                  == (ssize_t)sizeof f);
        }
        close(s);
        if (getenv("NADIR_TEST_VERBOSE") != NULL) {
            printf("raw: SIZE %lld DECODE %lld before\n", (long long)size0, (long long)dec0);
        }
        ns = sk.n_state;
        state_seq0 = sk.state.seq;
        pump(l, 0.6);
        /* counted by reason; the flight module still publishes */
        CHECK_EQ_INT((long)(rej(&sk, NADIR_FSW_EVENT_T_REJ_SIZE) - size0), 3);
        CHECK(rej(&sk, NADIR_FSW_EVENT_T_REJ_DECODE) - dec0 == 1);
        CHECK(sk.state.seq > state_seq0 && sk.n_state - ns >= 3);
        CHECK(waitpid(pid, &rc, WNOHANG) == 0);
    }

    /* and it still takes a good command: safe mode left (held 5 s) */
    cmd_fill(&m, seq + 1, 5.0);
    cmd_send(l, C_CMD, &m);
    pump(l, 0.2);
    seq++;
    CHECK_EQ_INT((long)sk.status.cmd_seq, (long)seq);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_WATCHDOG_CLEAR], 2);
    CHECK_EQ_INT(sk.bad, 0);
    /* a restarted controller: a new session from seq 1 is taken */
    g_session++;
    cmd_fill(&m, 1, 5.0);
    cmd_send(l, C_CMD, &m);
    pump(l, 0.2);
    CHECK_EQ_INT((long)sk.status.cmd_seq, 1);
    CHECK_EQ_INT(sk.status.safe, 0);

    /* SIGTERM: final health and STOP, exit 0 */
    kill(pid, SIGTERM);
    pump(l, 0.3);
    rc = wait_exit(pid, 5.0);
    CHECK_EQ_INT(rc, 0);
    remove(scn);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_STOP], 1);
    CHECK_EQ_INT((long)sk.health.n_cmd_accepted, 32);
    CHECK(sk.health.n_os_drops >= 0);   /* udpm: the kernel's counter is read */
    CHECK_EQ_INT((long)sk.health.n_watchdog_trips, 1);
    CHECK(sk.health.n_latency == 32 && sk.health.cmd_latency_p50_s > 0.0
          && sk.health.cmd_latency_p99_s < 0.1);
    lcm_destroy(l);
}

/* Run nadir-fsw with extra arguments; its exit status and stderr. */
static int fsw_try(const char *extra[], int n_extra, char *err, size_t err_len,
                   double timeout_s)
{
    char fsw[4300], errpath[] = "/tmp/nadir-test-fswerr-XXXXXX";
    char *argv[24];
    int i = 0, k, fd, rc;
    pid_t pid;
    FILE *f;
    size_t got;
    snprintf(fsw, sizeof fsw, "%s/nadir-fsw", g_bin);
    argv[i++] = fsw;
    argv[i++] = (char *)(uintptr_t)SCN;
    argv[i++] = (char *)(uintptr_t)"--duration";
    argv[i++] = (char *)(uintptr_t)"2";
    for (k = 0; k < n_extra && i < 22; k++) {
        argv[i++] = (char *)(uintptr_t)extra[k];
    }
    argv[i] = NULL;
    fd = mkstemp(errpath);
    if (fd < 0) {
        return -1;
    }
    pid = fork();
    if (pid == 0) {
        dup2(fd, STDERR_FILENO);
        execv(argv[0], argv);
        _exit(127);
    }
    close(fd);
    rc = wait_exit(pid, timeout_s);
    err[0] = '\0';
    f = fopen(errpath, "r");
    if (f != NULL) {
        got = fread(err, 1, err_len - 1, f);
        err[got] = '\0';
        fclose(f);
    }
    remove(errpath);
    return rc;
}

/* ---- nadir-fsw refuses to start without a good key; --insecure is loud ---- */
static void test_fsw_keys(void)
{
    char err[4096], hex[2 * NADIR_KEY_LEN + 1], p[160], a[600];
    const char *ex[6];
    sink_t sk;
    lcm_t *l;
    pid_t pid;
    int rc, i;

    (void)sodium_bin2hex(hex, sizeof hex, g_ring.key[0], NADIR_KEY_LEN);
    /* no key, no --insecure: exit 2 before touching the bus */
    rc = fsw_try(ex, 0, err, sizeof err, 20.0);
    CHECK_EQ_INT(rc, 2);
    CHECK(strstr(err, "no command key") != NULL);
    /* a key file others can read; a symlink to the key; a directory */
    snprintf(p, sizeof p, "%s/open.key", g_key_dir);
    snprintf(a, sizeof a, "cp '%s' '%s' && chmod 644 '%s'", g_key_path, p, p);
    CHECK(system(a) == 0);
    ex[0] = "--key-file";
    ex[1] = p;
    rc = fsw_try(ex, 2, err, sizeof err, 20.0);
    CHECK_EQ_INT(rc, 2);
    CHECK(strstr(err, "group or others") != NULL && strstr(err, hex) == NULL);
    snprintf(p, sizeof p, "%s/link.key", g_key_dir);
    CHECK(symlink(g_key_path, p) == 0);
    rc = fsw_try(ex, 2, err, sizeof err, 20.0);
    CHECK_EQ_INT(rc, 2);
    CHECK(strstr(err, "symbolic link") != NULL && strstr(err, hex) == NULL);
    ex[1] = "/dev/zero";
    rc = fsw_try(ex, 2, err, sizeof err, 20.0);
    CHECK_EQ_INT(rc, 2);
    CHECK(strstr(err, "not a regular file") != NULL);
    ex[1] = g_key_path;
    ex[2] = "--insecure";
    rc = fsw_try(ex, 3, err, sizeof err, 20.0);
    CHECK_EQ_INT(rc, 2);
    CHECK(strstr(err, "choose one") != NULL);

    /* --insecure: runs, and says so at the start, in every state and event */
    {
        char fsw[4300];
        char *argv[16];
        int k = 0;
        snprintf(fsw, sizeof fsw, "%s/nadir-fsw", g_bin);
        argv[k++] = fsw;
        argv[k++] = (char *)(uintptr_t)SCN;
        argv[k++] = (char *)(uintptr_t)"--realtime";
        argv[k++] = (char *)(uintptr_t)"--duration";
        argv[k++] = (char *)(uintptr_t)"60";
        argv[k++] = (char *)(uintptr_t)"--rate";
        argv[k++] = (char *)(uintptr_t)"10";
        argv[k++] = (char *)(uintptr_t)"--chan-state";
        argv[k++] = (char *)(uintptr_t)"I_STATE";
        argv[k++] = (char *)(uintptr_t)"--chan-event";
        argv[k++] = (char *)(uintptr_t)"I_EVENT";
        argv[k++] = (char *)(uintptr_t)"--insecure";
        argv[k] = NULL;
        memset(&sk, 0, sizeof sk);
        l = lcm_create(NULL);
        CHECK(l != NULL);
        if (l == NULL) {
            return;
        }
        lcm_subscribe(l, "I_STATE", on_state, &sk);
        lcm_subscribe(l, "I_EVENT", on_event, &sk);
        pid = spawn(argv);
        for (i = 0; i < 50 && sk.n_state < 3; i++) {
            pump(l, 0.1);
        }
        CHECK(sk.n_state >= 3);
        CHECK((sk.state.faults & NADIR_FSW_STATE_T_FAULT_INSECURE) != 0);
        kill(pid, SIGTERM);
        pump(l, 0.3);
        CHECK_EQ_INT(wait_exit(pid, 5.0), 0);
        CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_INSECURE], 1);
        CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_STOP], 1);
        CHECK_EQ_INT(sk.event.insecure, 1);
        lcm_destroy(l);
    }
}

/* ---- a flood: 20 000 authentic and 10 000 NaN commands in about 2 s into a
 * nadir-fsw with a small receive buffer; the loop stays on time and what
 * was lost is accounted for ---- */
static void test_flood(void)
{
    char fsw[4300];
    char *argv[24];
    sink_t sk;
    lcm_t *l;
    pid_t pid;
    nadir_wheel_command_t m;
    int i, k = 0, n0;
    const int n_good = 20000, n_nan = 10000;
    int64_t seq = 0, sent = 0;
    double t0, t_flood;

    snprintf(fsw, sizeof fsw, "%s/nadir-fsw", g_bin);
    argv[k++] = fsw;
    argv[k++] = (char *)(uintptr_t)SCN;
    argv[k++] = (char *)(uintptr_t)"--realtime";
    argv[k++] = (char *)(uintptr_t)"--duration";
    argv[k++] = (char *)(uintptr_t)"60";
    argv[k++] = (char *)(uintptr_t)"--rate";
    argv[k++] = (char *)(uintptr_t)"10";
    argv[k++] = (char *)(uintptr_t)"--url";
    argv[k++] = (char *)(uintptr_t)NADIR_LCM_NETNS_URL "&recv_buf_size=8192";
    argv[k++] = (char *)(uintptr_t)"--chan-state";
    argv[k++] = (char *)(uintptr_t)"F_STATE";
    argv[k++] = (char *)(uintptr_t)"--chan-cmd";
    argv[k++] = (char *)(uintptr_t)"F_CMD";
    argv[k++] = (char *)(uintptr_t)"--chan-event";
    argv[k++] = (char *)(uintptr_t)"F_EVENT";
    argv[k++] = (char *)(uintptr_t)"--chan-status";
    argv[k++] = (char *)(uintptr_t)"F_STATUS";
    argv[k++] = (char *)(uintptr_t)"--key-file";
    argv[k++] = g_key_path;
    argv[k] = NULL;
    memset(&sk, 0, sizeof sk);
    l = lcm_create(NULL);
    CHECK(l != NULL);
    if (l == NULL) {
        return;
    }
    lcm_subscribe(l, "F_STATE", on_state, &sk);
    lcm_subscribe(l, "F_EVENT", on_event, &sk);
    pid = spawn(argv);
    for (i = 0; i < 50 && sk.n_state == 0; i++) {
        pump(l, 0.1);
    }
    g_session = 0x1000;
    cmd_fill(&m, ++seq, 5.0);
    cmd_send(l, "F_CMD", &m);
    sent++;
    pump(l, 0.2);
    n0 = sk.n_state;
    t0 = nadir_clock_mono_s();
    for (i = 0; i < n_good + n_nan; i++) {
        cmd_fill(&m, ++seq, 5.0);
        if (i % 3 == 2) {
            m.setpoint[i % 4] = NAN;
        }
        cmd_send(l, "F_CMD", &m);
        sent++;
        if (i % 500 == 499) {
            pump(l, 0.03);
        }
    }
    t_flood = nadir_clock_mono_s() - t0;
    pump(l, 0.5);
    cmd_fill(&m, ++seq, 5.0);      /* the last one arrives: the count closes */
    cmd_send(l, "F_CMD", &m);
    sent++;
    pump(l, 0.3);
    kill(pid, SIGTERM);
    pump(l, 0.5);
    CHECK_EQ_INT(wait_exit(pid, 10.0), 0);
    CHECK_EQ_INT(sk.kinds[NADIR_FSW_EVENT_T_KIND_STOP], 1);
    {
        const nadir_fsw_event_t *e = &sk.event;   /* STOP: the final counters */
        int64_t lost = sent - e->n_cmd_received;
        double exp_states = (nadir_clock_mono_s() - t0) * 10.0;
        printf("flood: %lld sent in %.2f s; nadir-fsw received %lld (accepted %lld, rejected "
               "%lld: %lld non-finite); lost before the bridge %lld; the kernel's drop count "
               "on its socket (all traffic of the group) %lld; seq gaps %lld; states %d "
               "during it (%.0f due)\n",
               (long long)sent, t_flood, (long long)e->n_cmd_received,
               (long long)e->n_cmd_accepted, (long long)e->n_cmd_rejected,
               (long long)e->n_rejected[NADIR_FSW_EVENT_T_REJ_NONFINITE], (long long)lost,
               (long long)e->n_os_drops, (long long)e->n_cmd_seq_gap, sk.n_state - n0,
               exp_states);
        /* the kernel counts every datagram to the group it dropped on the
         * socket (commands, and the few hundred states and events of the
         * group): what was lost shows there */
        CHECK(lost > 0 && e->n_os_drops > 0);
        CHECK(e->n_os_drops >= lost / 2);
        /* every seq of the session is accepted or counted as a gap */
        CHECK_EQ_INT((long)(e->n_cmd_accepted + e->n_cmd_seq_gap), (long)seq);
        CHECK(e->n_rejected[NADIR_FSW_EVENT_T_REJ_NONFINITE] <= n_nan);
        CHECK_EQ_INT((long)(e->n_cmd_received - e->n_cmd_accepted - e->n_cmd_rejected), 0);
        CHECK(sk.n_state - n0 >= (int)(0.8 * exp_states));   /* the loop kept time */
        CHECK(e->n_events_suppressed >= 0);
    }
    lcm_destroy(l);
}

/* ---- 2: the loop, nadir-fsw and nadir-ctrl as processes (nadir-sil) ---- */
static void test_loop(void)
{
    char sil[4300], dir[] = "/tmp/nadir-test-net-XXXXXX", log[128];
    char *argv[12];
    report_t r;
    FILE *null;
    pid_t pid;
    int i = 0, rc;
    if (mkdtemp(dir) == NULL) {
        CHECK(0);
        return;
    }
    snprintf(sil, sizeof sil, "%s/nadir-sil", g_bin);
    argv[i++] = sil;
    argv[i++] = (char *)(uintptr_t)SCN;
    argv[i++] = (char *)(uintptr_t)"-o";
    argv[i++] = dir;
    argv[i++] = (char *)(uintptr_t)"--duration";
    argv[i++] = (char *)(uintptr_t)"900";
    argv[i++] = (char *)(uintptr_t)"--in-netns";
    argv[i] = NULL;
    pid = fork();
    if (pid == 0) {
        /* quiet: its report goes to the log of this test only on failure */
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
        }
        execv(argv[0], argv);
        _exit(127);
    }
    rc = wait_exit(pid, 120.0);
    CHECK_EQ_INT(rc, 0);
    snprintf(log, sizeof log, "%s/sil.lcm", dir);
    memset(&r, 0, sizeof r);
    r.settle_band_rad = 0.1 * NADIR_PI / 180.0;
    null = fopen("/dev/null", "w");
    CHECK_EQ_INT(report_scan(log, NULL, &r, null != NULL ? null : stderr), 0);
    if (null != NULL) {
        fclose(null);
    }
    CHECK_EQ_INT((long)r.n.undecoded, 0);
    CHECK_EQ_INT((long)r.n.state, 901);         /* 0..899 s and the final state */
    CHECK_EQ_INT((long)r.n.command, 900);
    CHECK(r.settle_s > 0.0 && r.settle_s < 200.0);
    CHECK(r.steady_max_rad < 0.01 * NADIR_PI / 180.0);
    CHECK_EQ_INT((long)r.n_rejected, 0);
    CHECK_EQ_INT((long)r.n_watchdog, 0);
    {
        char cmd[300];
        snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
        CHECK(system(cmd) == 0);
    }
}

/* ---- figures ---- */
static int null_command(void *ctx, const nadir_wheel_cmd_t *cmd, uint64_t now_ns)
{
    (void)ctx;
    (void)cmd;
    (void)now_ns;
    return 0;
}

static int null_poll(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[], size_t n)
{
    (void)ctx;
    (void)now_ns;
    memset(st, 0, n * sizeof st[0]);
    return 0;
}

static int bench(void)
{
    static sil_cfg_t cfg;
    static nadir_bridge_t b;
    nadir_bridge_cfg_t bc;
    nadir_wheel_if_t wif;
    nadir_prop_t p;
    nadir_state_t s;
    nadir_state_extra_t x;
    fsw_tel_t tel;
    double c0, cpu_pub, cpu_sync, w0, cpu_run, wall_run, cpu_idle, wall_idle;
    int i, n = 20000;
    struct timespec next;

    if (sil_cfg_load(SCN, &cfg, stderr) != 0
        || nadir_prop_init(&p, &cfg.scn.sc, &cfg.scn.cfg) != NADIR_OK
        || sil_cfg_initial_state(&cfg, &p, &s, stderr) != 0) {
        return 1;
    }
    nadir_bridge_cfg_default(&bc);
    bc.insecure = 1;    /* publication only: no command is taken here */
    bc.lim.n_wheels = 4;
    for (i = 0; i < 4; i++) {
        bc.lim.max_torque_N_m[i] = 0.002;
        bc.lim.max_speed_rad_s[i] = 628.0;
    }
    wif.ctx = NULL;
    wif.command = null_command;
    wif.poll = null_poll;
    if (nadir_bridge_init(&b, &bc, NULL, wif) != 0) {
        fprintf(stderr, "bench: no LCM\n");
        return 1;
    }
    memset(&x, 0, sizeof x);
    c0 = nadir_clock_thread_cpu_s();
    for (i = 0; i < n; i++) {
        (void)nadir_bridge_publish_state(&b, &s, 4, &x);
    }
    cpu_pub = (nadir_clock_thread_cpu_s() - c0) / n;
    c0 = nadir_clock_thread_cpu_s();
    for (i = 0; i < n; i++) {
        (void)fsw_frames_sync(&p, NULL, &s, &tel);
    }
    cpu_sync = (nadir_clock_thread_cpu_s() - c0) / n;
    /* 100 Hz for 5 s, paced on absolute deadlines: process CPU / wall */
    clock_gettime(CLOCK_MONOTONIC, &next);
    w0 = nadir_clock_mono_s();
    c0 = nadir_clock_process_cpu_s();
    for (i = 0; i < 500; i++) {
        (void)fsw_frames_sync(&p, NULL, &s, &tel);
        (void)nadir_bridge_publish_state(&b, &s, 4, &x);
        next.tv_nsec += 10000000;
        if (next.tv_nsec >= 1000000000) {
            next.tv_nsec -= 1000000000;
            next.tv_sec++;
        }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL);
    }
    cpu_run = nadir_clock_process_cpu_s() - c0;
    wall_run = nadir_clock_mono_s() - w0;
    /* the same pacing with nothing published: the cost of the wake-ups */
    clock_gettime(CLOCK_MONOTONIC, &next);
    w0 = nadir_clock_mono_s();
    c0 = nadir_clock_process_cpu_s();
    for (i = 0; i < 500; i++) {
        next.tv_nsec += 10000000;
        if (next.tv_nsec >= 1000000000) {
            next.tv_nsec -= 1000000000;
            next.tv_sec++;
        }
        clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, NULL);
    }
    cpu_idle = nadir_clock_process_cpu_s() - c0;
    wall_idle = nadir_clock_mono_s() - w0;
    nadir_bridge_close(&b);
    printf("state publication (encode + udpm send), %d times: %.2f us CPU each\n", n,
           cpu_pub * 1e6);
    printf("frames (GEOC, LVLH, geodetic, torques) for it: %.2f us CPU each\n", cpu_sync * 1e6);
    printf("=> at 100 Hz: %.3f %% of one core\n", (cpu_pub + cpu_sync) * 100.0 * 100.0);
    printf("paced 100 Hz for %.2f s: process CPU %.4f s = %.3f %% of one core\n", wall_run,
           cpu_run, 100.0 * cpu_run / wall_run);
    printf("  the same 100 Hz wake-ups publishing nothing: %.3f %% of one core\n",
           100.0 * cpu_idle / wall_idle);

    /* command-to-applied latency: nadir-fsw (realtime) and commands at 200 Hz */
    {
        char fsw[4300];
        char *argv[12];
        sink_t sk;
        lcm_t *l = lcm_create(NULL);
        nadir_wheel_command_t m;
        pid_t pid;
        int k = 0;
        memset(&sk, 0, sizeof sk);
        snprintf(fsw, sizeof fsw, "%s/nadir-fsw", g_bin);
        argv[k++] = fsw;
        argv[k++] = (char *)(uintptr_t)SCN;
        argv[k++] = (char *)(uintptr_t)"--realtime";
        argv[k++] = (char *)(uintptr_t)"--duration";
        argv[k++] = (char *)(uintptr_t)"100";
        argv[k++] = (char *)(uintptr_t)"--key-file";
        argv[k++] = g_key_path;
        argv[k] = NULL;
        lcm_subscribe(l, NADIR_CHAN_STATE, on_state, &sk);
        lcm_subscribe(l, NADIR_CHAN_EVENT, on_event, &sk);
        pid = spawn(argv);
        for (i = 0; i < 50 && sk.n_state == 0; i++) {
            pump(l, 0.1);
        }
        for (i = 0; i < 4000; i++) {
            cmd_fill(&m, i + 1, 1.0);
            cmd_send(l, NADIR_CHAN_CMD, &m);
            pump(l, 0.005);
        }
        kill(pid, SIGTERM);
        pump(l, 0.5);
        (void)wait_exit(pid, 5.0);
        lcm_destroy(l);
        printf("command to applied over udpm (nadir-fsw --realtime, 200 Hz commands): "
               "p50 %.1f us, p99 %.1f us, max %.1f us over %lld commands\n",
               sk.health.cmd_latency_p50_s * 1e6, sk.health.cmd_latency_p99_s * 1e6,
               sk.health.cmd_latency_max_s * 1e6, (long long)sk.health.n_latency);
    }
    return 0;
}

int main(int argc, char **argv)
{
    char exe[4096];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    char *slash;
    int is_bench = argc > 1 && strcmp(argv[1], "--bench") == 0;

    if (n <= 0) {
        printf("FAIL cannot find myself\n0 passed, 1 failed\n");
        return 1;
    }
    exe[n] = '\0';
    if (!nadir_lcm_only_loopback()) {
        char *args[8];
        int k = 0;
        if (getenv("NADIR_NETNS_INNER") != NULL) {
            printf("FAIL not in a private network namespace: no multicast sent\n"
                   "0 passed, 1 failed\n");
            return 1;
        }
        if (system("unshare -n true >/dev/null 2>&1") != 0) {
            printf("SKIP: `unshare -n` is not allowed here (run as root): the UDP "
                   "multicast tests need a private network namespace\n0 passed, 0 failed\n");
            return 0;
        }
        setenv("NADIR_NETNS_INNER", "1", 1);
        fflush(stdout);
        args[k++] = (char *)(uintptr_t)"unshare";
        args[k++] = (char *)(uintptr_t)"-n";
        args[k++] = (char *)(uintptr_t)"sh";
        args[k++] = (char *)(uintptr_t)"-c";
        args[k++] = (char *)(uintptr_t)NADIR_LCM_NETNS_SH;
        args[k++] = exe;
        if (is_bench) {
            args[k++] = argv[1];
        }
        args[k] = NULL;
        execvp("unshare", args);
        printf("FAIL exec unshare: %s\n0 passed, 1 failed\n", strerror(errno));
        return 1;
    }
    /* inside: ../bin beside ../tests; everything on the namespace's bus */
    slash = strrchr(exe, '/');
    if (slash != NULL) {
        *slash = '\0';
    }
    snprintf(g_bin, sizeof g_bin, "%s/../bin", exe);
    setenv("LCM_DEFAULT_URL", NADIR_LCM_NETNS_URL, 1);
    signal(SIGPIPE, SIG_IGN);
    if (key_setup() != 0) {
        printf("FAIL no key\n0 passed, 1 failed\n");
        return 1;
    }
    if (is_bench) {
        int rb = bench();
        key_teardown();
        return rb;
    }
    test_fsw_process();
    test_fsw_keys();
    test_flood();
    test_loop();
    key_teardown();
    return HARNESS_DONE();
}
