/*
 * nadir-rw-emu - N emulated reaction wheels on a CAN interface.
 *
 *   nadir-rw-emu -i vcan0 -n 4 [options]
 *
 * Each wheel is a CANopen-style node (ids 1..N) with the rotor, motor and
 * firmware of rw_node.h.  The loop runs every millisecond and wakes at once
 * when a frame arrives, so a command is answered by a status within the
 * 1 ms inhibit time.  Faults are injected from the command line (at a time)
 * through a control FIFO or, when built with LCM, from wheel_fault_t
 * messages on an LCM channel (--lcm-faults); the wheels' motor torques and
 * momenta go to a telemetry stream for the plant.  With --lcm-send it
 * publishes one such message instead (a control line) and exits.  Run
 * with --help for the options.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "can_sock.h"
#include "nadir/version.h"
#include "rw_node.h"

#ifdef NADIR_RW_EMU_LCM
#include <lcm/lcm.h>
#include "nadir_wheel_fault_t.h"
#endif

#define MAX_SCHED 32
#define CTL_BUF 1024
#define RX_BATCH 512

typedef struct {
    double t_s;
    unsigned node;   /* 0 = all */
    uint32_t inj;    /* RW_INJ_* or 0 for a power cycle */
    int on;          /* 1 inject, 0 clear, -1 power cycle */
    int done;
} sched_t;

typedef struct {
    rw_node_t node[NADIR_MAX_WHEELS];
    size_t n;
    nadir_can_sock_t sock;
    sched_t sched[MAX_SCHED];
    size_t n_sched;
    int ctl_fd;
    char ctl_buf[CTL_BUF];
    size_t ctl_len;
    FILE *tele;
    uint64_t tele_period_ns, t_tele_ns, t0_ns;
    int verbose;
#ifdef NADIR_RW_EMU_LCM
    lcm_t *lcm;
    int64_t lcm_last_seq;      /* seq of the last fault message applied */
    unsigned lcm_applied, lcm_rejected, lcm_repeated;
#endif
} emu_t;

static volatile sig_atomic_t stop_flag;

static void on_signal(int sig)
{
    (void)sig;
    stop_flag = 1;
}

static uint64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ULL + (uint64_t)ts.tv_nsec;
}

static int tx(void *ctx, const nadir_can_frame_t *f)
{
    return nadir_can_sock_send((nadir_can_sock_t *)ctx, f);
}

#ifdef NADIR_RW_EMU_LCM
#define LCM_NOTE ""
#else
#define LCM_NOTE " (not built into this program: no LCM)"
#endif

static void usage(FILE *o)
{
    fprintf(o,
"usage: nadir-rw-emu -i IFACE [-n N] [options]\n"
"  -i, --iface IFACE      CAN interface (e.g. vcan0)\n"
"  -n N                   wheels, node ids 1..N (default 4, at most %d)\n"
"  --inertia KG_M2        rotor inertia (default 1e-4)\n"
"  --max-torque N_M       motor torque limit (5e-3)\n"
"  --max-speed RAD_S      speed limit (600)\n"
"  --coulomb N_M          Coulomb friction (1e-4)\n"
"  --viscous N_M_S        viscous friction (1e-7)\n"
"  --kt N_M_A             torque constant (0.01)\n"
"  --tau-i S              current-loop time constant (1e-3)\n"
"  --status-ms MS         status period (10)\n"
"  --hk-ms MS             housekeeping period (100)\n"
"  --hb-ms MS             heartbeat period (100)\n"
"  --sync                 send status on SYNC instead of the status timer\n"
"  --fault NODE:NAME[@T]  inject a fault at T s (default 0); NODE 0 = all;\n"
"                         NAME: stuck silent babble overtemp corrupt\n"
"  --clear NODE:NAME@T    clear it at T s\n"
"  --reboot NODE@T        power-cycle the node's electronics at T s\n"
"  --ctl PATH             control FIFO (made if missing), one command a line:\n"
"                         fault NODE NAME on|off | reboot NODE | clear NODE |\n"
"                         state | quit\n"
"  --telemetry PATH|-     plant telemetry, one line per wheel every period:\n"
"                         t_s node speed_rad_s torque_N_m h_N_m_s current_A\n"
"                         temp_C mode faults\n"
"  --telemetry-ms MS      its period (10)\n"
"  --speed S[,S...]       initial rotor speeds, rad/s (one for all, or one\n"
"                         per wheel; default 0)\n"
"  --lcm-faults CHANNEL   also take faults from wheel_fault_t messages on\n"
"                         this LCM channel%s\n"
"  --lcm-url URL          its LCM provider (default: LCM_DEFAULT_URL)\n"
"  --lcm-send CHANNEL LINE  publish LINE, a control line (fault NODE NAME\n"
"                         on|off, reboot NODE, clear NODE), as one\n"
"                         wheel_fault_t on CHANNEL and exit\n"
"  --rt-prio N            run the loop SCHED_FIFO at priority N (1..99; needs\n"
"                         CAP_SYS_NICE): steadier timing on a loaded machine\n"
"  --duration S           exit after S seconds (default: until SIGINT/SIGTERM)\n"
"  -v                     print injections and NMT changes\n"
"  --version              print the version and exit\n"
"  -h, --help             this text\n",
            NADIR_MAX_WHEELS, LCM_NOTE);
}

static int parse_double(const char *s, double *out)
{
    char *end;
    double v;
    if (s == NULL) return -1;
    errno = 0;
    v = strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0') return -1;
    *out = v;
    return 0;
}

/* "NODE:NAME[@T]" or "NODE@T" */
static int parse_sched(emu_t *e, const char *arg, int on)
{
    sched_t *s;
    char buf[64], *at, *colon, *end;
    unsigned long node;
    if (e->n_sched >= MAX_SCHED || strlen(arg) >= sizeof buf) return -1;
    strcpy(buf, arg);
    s = &e->sched[e->n_sched];
    s->t_s = 0.0;
    s->on = on;
    s->done = 0;
    s->inj = 0;
    at = strchr(buf, '@');
    if (at != NULL) {
        *at = '\0';
        if (parse_double(at + 1, &s->t_s) != 0 || s->t_s < 0.0) return -1;
    } else if (on != 1) {
        return -1;
    }
    colon = strchr(buf, ':');
    if (colon != NULL) {
        *colon = '\0';
        s->inj = rw_node_fault_from_name(colon + 1);
        if (s->inj == 0) return -1;
    } else if (on != -1) {
        return -1;
    }
    node = strtoul(buf, &end, 10);
    if (end == buf || *end != '\0' || node > e->n) return -1;
    s->node = (unsigned)node;
    e->n_sched++;
    return 0;
}

static void apply(emu_t *e, unsigned node, uint32_t inj, int on, uint64_t now)
{
    size_t i;
    for (i = 0; i < e->n; i++) {
        if (node != 0 && node != i + 1u) continue;
        if (on < 0) {
            rw_node_power_cycle(&e->node[i], now);
        } else {
            rw_node_inject(&e->node[i], inj, on);
        }
    }
    if (e->verbose) {
        fprintf(stderr, "nadir-rw-emu: t=%.3f node %u %s 0x%02x\n",
                (double)(now - e->t0_ns) * 1e-9, node,
                on < 0 ? "reboot" : (on ? "inject" : "clear"), (unsigned)inj);
    }
}

static void print_state(emu_t *e, FILE *o, uint64_t now)
{
    size_t i;
    for (i = 0; i < e->n; i++) {
        const rw_node_t *w = &e->node[i];
        fprintf(o, "%.6f %u %.6f %.9f %.9f %.6f %.3f %u 0x%02x\n",
                (double)(now - e->t0_ns) * 1e-9, (unsigned)w->id,
                w->omega_rad_s, w->torque_N_m,
                w->cfg.inertia_kg_m2 * w->omega_rad_s, w->current_A,
                w->temp_C, (unsigned)w->applied, (unsigned)w->faults);
    }
    fflush(o);
}

/* one control line; returns 1 to quit */
static int control(emu_t *e, char *line, uint64_t now)
{
    char cmd[16], name[16], onoff[8];
    unsigned node;
    int k;
    k = sscanf(line, "%15s %u %15s %7s", cmd, &node, name, onoff);
    if (k >= 1 && strcmp(cmd, "quit") == 0) return 1;
    if (k >= 1 && strcmp(cmd, "state") == 0) {
        print_state(e, stdout, now);
        return 0;
    }
    if (k >= 2 && node <= e->n && strcmp(cmd, "reboot") == 0) {
        apply(e, node, 0, -1, now);
        return 0;
    }
    if (k >= 2 && node <= e->n && strcmp(cmd, "clear") == 0) {
        apply(e, node, 0xFFu, 0, now);
        return 0;
    }
    if (k == 4 && node <= e->n && strcmp(cmd, "fault") == 0 &&
        rw_node_fault_from_name(name) != 0 &&
        (strcmp(onoff, "on") == 0 || strcmp(onoff, "off") == 0)) {
        apply(e, node, rw_node_fault_from_name(name), strcmp(onoff, "on") == 0,
              now);
        return 0;
    }
    fprintf(stderr, "nadir-rw-emu: bad control line '%s'\n", line);
    return 0;
}

static int read_control(emu_t *e, uint64_t now)
{
    ssize_t r;
    char *nl;
    if (e->ctl_fd < 0) return 0;
    r = read(e->ctl_fd, e->ctl_buf + e->ctl_len, CTL_BUF - 1 - e->ctl_len);
    if (r <= 0) return 0;
    e->ctl_len += (size_t)r;
    e->ctl_buf[e->ctl_len] = '\0';
    while ((nl = strchr(e->ctl_buf, '\n')) != NULL) { /* bounded by CTL_BUF */
        size_t used = (size_t)(nl - e->ctl_buf) + 1u;
        *nl = '\0';
        if (e->ctl_buf[0] != '\0' && control(e, e->ctl_buf, now)) return 1;
        memmove(e->ctl_buf, e->ctl_buf + used, e->ctl_len - used + 1u);
        e->ctl_len -= used;
    }
    if (e->ctl_len >= CTL_BUF - 1) e->ctl_len = 0; /* overlong line: drop */
    return 0;
}

/* Fault kinds of wheel_fault_t (lcmtypes/wheel_fault_t.lcm), by name. */
static const char *const FAULT_NAMES[] = {
    "", "stuck", "silent", "babble", "overtemp", "corrupt", "reboot", "clear"
};
#define N_FAULT_NAMES (sizeof FAULT_NAMES / sizeof FAULT_NAMES[0])

/* A control line to (node, fault kind 1..7, on); 0, or -1 if it is not
 * one of: fault NODE NAME on|off, reboot NODE, clear NODE. */
static int line_to_fault(const char *line, int *node, int *kind, int *on)
{
    char cmd[16], name[16], onoff[8];
    unsigned nd;
    int k, i;
    k = sscanf(line, "%15s %u %15s %7s", cmd, &nd, name, onoff);
    if (k < 2 || nd > NADIR_MAX_WHEELS) return -1;
    *node = (int)nd;
    *on = 1;
    *kind = 0;
    if (k == 2 && strcmp(cmd, "reboot") == 0) {
        *kind = 6;
        return 0;
    }
    if (k == 2 && strcmp(cmd, "clear") == 0) {
        *kind = 7;
        return 0;
    }
    if (k != 4 || strcmp(cmd, "fault") != 0 || rw_node_fault_from_name(name) == 0 ||
        (strcmp(onoff, "on") != 0 && strcmp(onoff, "off") != 0)) {
        return -1;
    }
    for (i = 1; i <= 5; i++) {
        if (strcmp(name, FAULT_NAMES[i]) == 0) *kind = i;
    }
    *on = strcmp(onoff, "on") == 0;
    return *kind != 0 ? 0 : -1;
}

#ifdef NADIR_RW_EMU_LCM
static int64_t utime_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)ts.tv_nsec / 1000;
}

/* A wheel_fault_t from the bus: checked, then applied like a control line. */
static void on_lcm_fault(const lcm_recv_buf_t *rbuf, const char *channel,
                         void *user)
{
    emu_t *e = user;
    nadir_wheel_fault_t m;
    uint64_t now = mono_ns();
    int size;
    const char *why = NULL;
    memset(&m, 0, sizeof m);
    size = nadir_wheel_fault_t_encoded_size(&m);
    if (rbuf->data_size != (uint32_t)size) {
        why = "size";
    } else if (nadir_wheel_fault_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) != size) {
        why = "fingerprint";
    } else if (m.node < 0 || (size_t)m.node > e->n) {
        why = "node";
    } else if (m.fault < NADIR_WHEEL_FAULT_T_FAULT_STUCK ||
               m.fault > NADIR_WHEEL_FAULT_T_FAULT_CLEAR_ALL) {
        why = "fault kind";
    } else if (m.on != 0 && m.on != 1) {
        why = "on";
    } else if (m.seq <= 0) {
        why = "seq";
    }
    if (why != NULL) {
        e->lcm_rejected++;
        fprintf(stderr, "nadir-rw-emu: %s: fault message rejected (%s)\n", channel, why);
        return;
    }
    if (m.seq == e->lcm_last_seq) {
        e->lcm_repeated++;
        return;
    }
    e->lcm_last_seq = m.seq;
    e->lcm_applied++;
    if (m.fault == NADIR_WHEEL_FAULT_T_FAULT_REBOOT) {
        apply(e, (unsigned)m.node, 0, -1, now);
    } else if (m.fault == NADIR_WHEEL_FAULT_T_FAULT_CLEAR_ALL) {
        apply(e, (unsigned)m.node, 0xFFu, 0, now);
    } else {
        apply(e, (unsigned)m.node, rw_node_fault_from_name(FAULT_NAMES[m.fault]),
              m.on ? 1 : 0, now);
    }
    if (e->verbose) {
        fprintf(stderr, "nadir-rw-emu: %s: seq %lld %s node %d %s, %.3f ms after it "
                "was sent\n", channel, (long long)m.seq, FAULT_NAMES[m.fault], m.node,
                m.on ? "on" : "off", (double)(utime_now() - m.utime) * 1e-3);
    }
}

/* --lcm-send CHANNEL LINE: one message, then exit. */
static int lcm_send(const char *url, const char *channel, const char *line)
{
    nadir_wheel_fault_t m;
    uint8_t buf[256];
    lcm_t *l;
    int node = 0, kind = 0, on = 0, len, rc;
    if (line_to_fault(line, &node, &kind, &on) != 0) {
        fprintf(stderr, "nadir-rw-emu: --lcm-send: bad line '%s'\n", line);
        return 2;
    }
    memset(&m, 0, sizeof m);
    m.utime = utime_now();
    m.seq = m.utime;   /* increases from one invocation to the next */
    m.node = (int8_t)node;
    m.fault = (int8_t)kind;
    m.on = (int8_t)on;
    len = nadir_wheel_fault_t_encode(buf, 0, (int)sizeof buf, &m);
    l = lcm_create(url);
    if (l == NULL || len <= 0) {
        fprintf(stderr, "nadir-rw-emu: LCM (%s) failed\n", url != NULL ? url : "default");
        return 1;
    }
    rc = lcm_publish(l, channel, buf, (unsigned)len);
    lcm_destroy(l);
    if (rc != 0) {
        fprintf(stderr, "nadir-rw-emu: publishing on %s failed\n", channel);
        return 1;
    }
    return 0;
}
#endif

int main(int argc, char **argv)
{
    static emu_t e;
    rw_node_cfg_t nc;
    const char *ifname = NULL, *ctl = NULL, *tele = NULL;
    const char *lcm_chan = NULL, *lcm_url = NULL, *speeds = NULL;
    const char *send_chan = NULL, *send_line = NULL;
    double duration = -1.0, v, speed[NADIR_MAX_WHEELS] = {0.0};
    int rt_prio = 0;
    unsigned long late10 = 0, late30 = 0;
    size_t n_speed = 0;
    unsigned long n = 4;
    nadir_can_filter_t filt[3] = {
        {NADIR_RWBUS_ID_NMT, 0x7FFu},
        {NADIR_RWBUS_ID_SYNC, 0x7FFu},
        {NADIR_RWBUS_FC_CMD, 0x7F0u},
    };
    uint64_t now, next, prev, gap_max = 0;
    size_t i;
    int a, rc;

    rw_node_cfg_default(&nc);
    e.tele_period_ns = 10000000ULL;
    e.ctl_fd = -1;
    for (a = 1; a < argc; a++) {
        const char *o = argv[a], *val = a + 1 < argc ? argv[a + 1] : NULL;
        int used = 1, bad = 0;
        if (strcmp(o, "-h") == 0 || strcmp(o, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(o, "--version") == 0) {
            /* the macro: this program links the bus library, not the core */
            printf("nadir-rw-emu %s\n", NADIR_VERSION_STRING);
            return 0;
        } else if (strcmp(o, "-v") == 0) {
            e.verbose = 1;
            used = 0;
        } else if (strcmp(o, "--sync") == 0) {
            nc.sync_mode = 1;
            used = 0;
        } else if (val == NULL) {
            bad = 1;
        } else if (strcmp(o, "-i") == 0 || strcmp(o, "--iface") == 0) {
            ifname = val;
        } else if (strcmp(o, "-n") == 0) {
            char *end;
            n = strtoul(val, &end, 10);
            bad = *end != '\0' || n < 1 || n > NADIR_MAX_WHEELS;
        } else if (strcmp(o, "--ctl") == 0) {
            ctl = val;
        } else if (strcmp(o, "--telemetry") == 0) {
            tele = val;
        } else if (strcmp(o, "--speed") == 0) {
            speeds = val;
        } else if (strcmp(o, "--lcm-faults") == 0) {
            lcm_chan = val;
        } else if (strcmp(o, "--lcm-url") == 0) {
            lcm_url = val;
        } else if (strcmp(o, "--lcm-send") == 0) {
            if (a + 2 >= argc) {
                bad = 1;
            } else {
                send_chan = val;
                send_line = argv[a + 2];
                used = 2;
            }
        } else if (strcmp(o, "--fault") == 0 || strcmp(o, "--clear") == 0 ||
                   strcmp(o, "--reboot") == 0) {
            a++;      /* its value: after -n is known, second pass below */
            continue;
        } else if (parse_double(val, &v) != 0) {
            bad = 1;
        } else if (strcmp(o, "--inertia") == 0) { nc.inertia_kg_m2 = v;
        } else if (strcmp(o, "--max-torque") == 0) { nc.max_torque_N_m = v;
        } else if (strcmp(o, "--max-speed") == 0) { nc.max_speed_rad_s = v;
        } else if (strcmp(o, "--coulomb") == 0) { nc.coulomb_N_m = v;
        } else if (strcmp(o, "--viscous") == 0) { nc.viscous_N_m_s = v;
        } else if (strcmp(o, "--kt") == 0) { nc.kt_N_m_A = v;
        } else if (strcmp(o, "--tau-i") == 0) { nc.tau_current_s = v;
        } else if (strcmp(o, "--status-ms") == 0 && v >= 1.0) {
            nc.status_period_ns = (uint64_t)(v * 1e6);
        } else if (strcmp(o, "--hk-ms") == 0 && v >= 1.0) {
            nc.hk_period_ns = (uint64_t)(v * 1e6);
        } else if (strcmp(o, "--hb-ms") == 0 && v >= 1.0) {
            nc.heartbeat_period_ns = (uint64_t)(v * 1e6);
        } else if (strcmp(o, "--telemetry-ms") == 0 && v >= 1.0) {
            e.tele_period_ns = (uint64_t)(v * 1e6);
        } else if (strcmp(o, "--duration") == 0 && v > 0.0) {
            duration = v;
        } else if (strcmp(o, "--rt-prio") == 0 && v >= 1.0 && v <= 99.0) {
            rt_prio = (int)v;
        } else {
            bad = 1;
        }
        if (bad) {
            fprintf(stderr, "nadir-rw-emu: bad option '%s'\n", o);
            usage(stderr);
            return 2;
        }
        a += used;
    }
    if (send_chan != NULL) {
#ifdef NADIR_RW_EMU_LCM
        return lcm_send(lcm_url, send_chan, send_line);
#else
        fprintf(stderr, "nadir-rw-emu: --lcm-send: built without LCM\n");
        return 2;
#endif
    }
    e.n = (size_t)n;
    if (speeds != NULL) {
        const char *p = speeds;
        char *end = NULL;
        while (n_speed < NADIR_MAX_WHEELS) { /* bounded by the wheel count */
            errno = 0;
            speed[n_speed] = strtod(p, &end);
            if (end == p || errno != 0 || !(fabs(speed[n_speed]) <= 1e4)) break;
            n_speed++;
            if (*end != ',') break;
            p = end + 1;
        }
        if (n_speed == 0 || end == NULL || *end != '\0' ||
            (n_speed != 1 && n_speed != e.n)) {
            fprintf(stderr, "nadir-rw-emu: bad --speed '%s' (one speed, or %zu)\n",
                    speeds, e.n);
            return 2;
        }
    }
    for (a = 1; a + 1 < argc; a++) {
        int on = strcmp(argv[a], "--fault") == 0 ? 1
               : strcmp(argv[a], "--clear") == 0 ? 0
               : strcmp(argv[a], "--reboot") == 0 ? -1 : 2;
        if (on == 2) continue;
        if (parse_sched(&e, argv[++a], on) != 0) {
            fprintf(stderr, "nadir-rw-emu: bad %s '%s'\n", argv[a - 1], argv[a]);
            return 2;
        }
    }
    if (ifname == NULL) {
        usage(stderr);
        return 2;
    }
    rc = nadir_can_sock_open(&e.sock, ifname, filt, 3, 0);
    if (rc < 0) {
        fprintf(stderr, "nadir-rw-emu: %s: %s%s\n", ifname, strerror(-rc),
                nadir_can_open_hint(rc));
        return 1;
    }
    if (ctl != NULL) {
        if (mkfifo(ctl, 0600) != 0 && errno != EEXIST) {
            fprintf(stderr, "nadir-rw-emu: %s: %s\n", ctl, strerror(errno));
            return 1;
        }
        /* read-write: the FIFO never reports end-of-file between writers */
        e.ctl_fd = open(ctl, O_RDWR | O_NONBLOCK);
        if (e.ctl_fd < 0) {
            fprintf(stderr, "nadir-rw-emu: %s: %s\n", ctl, strerror(errno));
            return 1;
        }
    }
    if (tele != NULL) {
        e.tele = strcmp(tele, "-") == 0 ? stdout : fopen(tele, "w");
        if (e.tele == NULL) {
            fprintf(stderr, "nadir-rw-emu: %s: %s\n", tele, strerror(errno));
            return 1;
        }
    }
    if (lcm_chan != NULL) {
#ifdef NADIR_RW_EMU_LCM
        e.lcm = lcm_create(lcm_url);
        if (e.lcm == NULL ||
            lcm_subscribe(e.lcm, lcm_chan, on_lcm_fault, &e) == NULL) {
            fprintf(stderr, "nadir-rw-emu: LCM (%s) failed\n",
                    lcm_url != NULL ? lcm_url : "default");
            return 1;
        }
#else
        fprintf(stderr, "nadir-rw-emu: --lcm-faults: built without LCM\n");
        return 2;
#endif
    }
    if (rt_prio > 0) {
        struct sched_param sp;
        memset(&sp, 0, sizeof sp);
        sp.sched_priority = rt_prio;
        if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
            fprintf(stderr, "nadir-rw-emu: --rt-prio %d: %s (running without)\n", rt_prio,
                    strerror(errno));
        }
    }
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    now = mono_ns();
    e.t0_ns = e.t_tele_ns = now;
    for (i = 0; i < e.n; i++) {
        if (rw_node_init(&e.node[i], &nc, (uint8_t)(i + 1u), now) != 0) {
            fprintf(stderr, "nadir-rw-emu: invalid wheel parameters\n");
            return 2;
        }
        if (n_speed > 0) {
            double w0 = speed[n_speed == 1 ? 0 : i];
            /* a rotor already spinning at power-on (it coasts until started) */
            e.node[i].omega_rad_s = fabs(w0) > nc.max_speed_rad_s
                ? copysign(nc.max_speed_rad_s, w0) : w0;
        }
    }
    next = prev = now;
    while (!stop_flag) {
        struct pollfd pf[3];
        nadir_can_frame_t f;
        uint32_t bus;
        unsigned k;
        int npf = 1, timeout_ms;
        now = mono_ns();
        if (now - prev > gap_max) gap_max = now - prev;
        if (now - prev > 11000000ULL) late10++;
        if (now - prev > 31000000ULL) late30++;
        prev = now;
        if (duration > 0.0 && (double)(now - e.t0_ns) * 1e-9 >= duration) break;
        for (k = 0; k < RX_BATCH; k++) {
            rc = nadir_can_sock_recv(&e.sock, &f, &bus);
            if (rc <= 0) break;
            if (rc == 1) {
                for (i = 0; i < e.n; i++) rw_node_rx(&e.node[i], &f, now);
            }
        }
        if (read_control(&e, now)) break;
        for (i = 0; i < e.n_sched; i++) {
            sched_t *s = &e.sched[i];
            if (!s->done && (double)(now - e.t0_ns) * 1e-9 >= s->t_s) {
                s->done = 1;
                apply(&e, s->node, s->inj, s->on, now);
            }
        }
        for (i = 0; i < e.n; i++) rw_node_step(&e.node[i], now, tx, &e.sock);
        if (e.tele != NULL && now - e.t_tele_ns >= e.tele_period_ns) {
            e.t_tele_ns = now;
            print_state(&e, e.tele, now);
        }
        /* sleep to the next millisecond, or until a frame or control line */
        if (now >= next) {
            next += 1000000ULL;
            if (next <= now) next = now + 1000000ULL; /* late: no catch-up */
        }
        timeout_ms = (int)((next - now + 999999ULL) / 1000000ULL);
        pf[0].fd = nadir_can_sock_fd(&e.sock);
        pf[0].events = POLLIN;
        if (e.ctl_fd >= 0) {
            pf[npf].fd = e.ctl_fd;
            pf[npf].events = POLLIN;
            npf++;
        }
#ifdef NADIR_RW_EMU_LCM
        if (e.lcm != NULL) {
            pf[npf].fd = lcm_get_fileno(e.lcm);
            pf[npf].events = POLLIN;
            pf[npf].revents = 0;
            npf++;
        }
#endif
        (void)poll(pf, (nfds_t)npf, timeout_ms);
#ifdef NADIR_RW_EMU_LCM
        if (e.lcm != NULL && (pf[npf - 1].revents & POLLIN)) {
            unsigned m;
            for (m = 0; m < 64u; m++) { /* at most 64 messages a round */
                if (lcm_handle_timeout(e.lcm, 0) <= 0) break;
            }
        }
#endif
    }
    fprintf(stderr, "nadir-rw-emu: longest time between two rounds of the 1 ms loop "
            "%.1f ms; rounds more than 10 ms late: %lu, more than 30 ms: %lu\n",
            (double)gap_max * 1e-6, late10, late30);
    for (i = 0; i < e.n; i++) {
        const rw_node_t *w = &e.node[i];
        fprintf(stderr, "nadir-rw-emu: node %u: %u frames sent, %u send errors, "
                "%u commands, %u rejected, %u boots\n", (unsigned)w->id,
                w->tx_frames, w->tx_errors, w->rx_cmds, w->rx_rejected,
                w->boots);
    }
#ifdef NADIR_RW_EMU_LCM
    if (e.lcm != NULL) {
        fprintf(stderr, "nadir-rw-emu: LCM faults: %u applied, %u rejected, %u repeats "
                "ignored\n", e.lcm_applied, e.lcm_rejected, e.lcm_repeated);
        lcm_destroy(e.lcm);
    }
#endif
    nadir_can_sock_close(&e.sock);
    if (e.tele != NULL && e.tele != stdout) fclose(e.tele);
    return 0;
}
