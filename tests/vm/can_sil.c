/*
 * can_sil.c - the wheel-bus driver and the wheel emulator as separate
 * processes on a real (virtual) CAN interface.
 *
 *   can_sil IFACE NADIR_RW_EMU [CANGEN] [WORKDIR]
 *
 * Starts nadir-rw-emu with 4 wheels on IFACE, drives them through the
 * driver (src/can/can_wheels.h) from this process, and checks: bring-up,
 * speed and torque tracking, the command-to-status round trip, every
 * injected fault detected within its stated time, command timeouts,
 * recovery after a node reset (unexpected and commanded), a bus-off
 * reported by the controller, and no hang when cangen floods the bus.
 * Timing figures are printed as "FIGURE name value unit".  Ends with
 * "N passed, N failed".
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "harness.h"
#include "can_wheels.h"

#define NW 4
#define MS 1000000ULL

/* stated detection times (docs/rwbus.md, "Supervision"), from the
 * injection to the fault in the driver's status; they include 20 ms for
 * the scheduling of three processes on a loaded machine */
#define T_SILENT_MS 60    /* 3 status periods after the last status */
#define T_CORRUPT_MS 40   /* the next (second) status frame */
#define T_OVERTEMP_MS 30  /* the wheel's EMCY at once, its status bit */
#define T_STUCK_MS 130    /* 100 ms of torque without motion, then EMCY */
#define T_BABBLE_MS 40    /* 60 frames within a 100 ms window */
#define T_REBOOT_MS 20    /* the boot-up message itself */
#define T_REBOOT_OP_MS 50 /* started again, first status */
#define T_TIMEOUT_EXTRA_MS 20 /* after the command's timeout */

static nadir_can_wheels_t cw;
static nadir_wheel_if_t wif;
static nadir_wheel_cmd_t cmd;
static nadir_wheel_status_t st[NW];
static int commanding;
static uint64_t t_cmd_last, max_poll_ns, max_poll_cpu_ns;
static const char *ctl_path;
static pid_t emu_pid = -1;

static uint64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ULL + (uint64_t)ts.tv_nsec;
}

static void nap_us(long us)
{
    struct timespec ts;
    ts.tv_sec = us / 1000000L;
    ts.tv_nsec = (us % 1000000L) * 1000L;
    nanosleep(&ts, NULL);
}

static nadir_can_sock_t counter = {-1, 0, 0, 0, 0, 0, 0};

/* take what the counting socket holds (it only counts) */
static void drain_counter(void)
{
    nadir_can_frame_t f;
    uint32_t bus;
    unsigned k;
    for (k = 0; counter.fd >= 0 && k < 100000u; k++) {
        if (nadir_can_sock_recv(&counter, &f, &bus) <= 0) break;
    }
}

/* one poll (timed), and a command every 20 ms (50 Hz) while commanding */
static uint64_t cpu_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ULL + (uint64_t)ts.tv_nsec;
}

static void service(void)
{
    drain_counter();
    uint64_t t0 = mono_ns(), t1, c0 = cpu_ns(), c1;
    int rc = wif.poll(wif.ctx, t0, st, NW);
    t1 = mono_ns();
    c1 = cpu_ns();
    if (c1 - c0 > max_poll_cpu_ns) {
        max_poll_cpu_ns = c1 - c0;
    }
    if (rc != 0) {
        printf("poll: %s\n", strerror(-rc));
    }
    if (t1 - t0 > max_poll_ns) {
        max_poll_ns = t1 - t0;
    }
    if (commanding && t1 - t_cmd_last >= 20 * MS) {
        t_cmd_last = t1;
        cmd.seq++;
        (void)wif.command(wif.ctx, &cmd, t1);
    }
}

static void run_ms(unsigned ms)
{
    uint64_t end = mono_ns() + ms * MS;
    while (mono_ns() < end) {
        service();
        nap_us(500);
    }
}

/* milliseconds until pred(i) holds for wheel i, or -1 after limit ms */
typedef int (*pred_t)(size_t i, uint32_t arg);
static long wait_for(pred_t p, size_t i, uint32_t arg, unsigned limit_ms)
{
    uint64_t t0 = mono_ns();
    for (;;) {
        uint64_t now;
        service();
        now = mono_ns();
        if (p(i, arg)) {
            return (long)((now - t0) / MS);
        }
        if (now - t0 > limit_ms * MS) {
            return -1;
        }
        nap_us(200);
    }
}

static int p_faults(size_t i, uint32_t mask) { return (st[i].faults & mask) == mask; }
static int p_state(size_t i, uint32_t s) { return st[i].state == (nadir_wheel_state_t)s; }
static int p_all_op(size_t i, uint32_t unused)
{
    size_t k;
    (void)i; (void)unused;
    for (k = 0; k < NW; k++) {
        if (st[k].state != NADIR_WHEEL_STATE_OP) return 0;
    }
    return 1;
}
static int p_all_clean(size_t i, uint32_t unused)
{
    size_t k;
    (void)i; (void)unused;
    for (k = 0; k < NW; k++) {
        if (st[k].state != NADIR_WHEEL_STATE_OP || st[k].faults != 0) return 0;
    }
    return 1;
}
static int p_speed(size_t i, uint32_t unused)
{
    (void)unused;
    return st[i].state == NADIR_WHEEL_STATE_OP &&
           fabs(st[i].speed_rad_s - cmd.sp[i].setpoint) < 0.5;
}

static int p_settled(size_t i, uint32_t unused)
{
    size_t k;
    (void)i;
    (void)unused;
    for (k = 0; k < NW; k++) {
        if (st[k].state != NADIR_WHEEL_STATE_OP || st[k].faults != 0 ||
            fabs(st[k].speed_rad_s - cmd.sp[k].setpoint) >= 0.05) {
            return 0;
        }
    }
    return 1;
}

/* silences of all wheels so far */
static unsigned silences(void)
{
    unsigned k, n = 0;
    for (k = 0; k < NW; k++) {
        n += cw.m.w[k].c.silences;
    }
    return n;
}

static void ctl(const char *line)
{
    int fd = open(ctl_path, O_WRONLY | O_NONBLOCK);
    if (fd < 0 || write(fd, line, strlen(line)) != (ssize_t)strlen(line)) {
        printf("control %s: %s\n", ctl_path, strerror(errno));
    }
    if (fd >= 0) close(fd);
}

static void set_all(nadir_wheel_mode_t mode, double a, double b, double c,
                    double d)
{
    cmd.n = NW;
    cmd.sp[0].mode = cmd.sp[1].mode = cmd.sp[2].mode = cmd.sp[3].mode = mode;
    cmd.sp[0].setpoint = a;
    cmd.sp[1].setpoint = b;
    cmd.sp[2].setpoint = c;
    cmd.sp[3].setpoint = d;
}

static void figure(const char *name, double v, const char *unit)
{
    printf("FIGURE %s %.3f %s\n", name, v, unit);
}

/* inject, measure, check against the stated time, clear, wait clean */
static void fault_case(const char *name, unsigned node, uint32_t mask,
                       long limit_ms)
{
    char line[64];
    long t;
    snprintf(line, sizeof line, "fault %u %s on\n", node, name);
    ctl(line);
    t = wait_for(p_faults, node - 1u, mask, 2000);
    printf("%s on wheel %u: faults 0x%04x after %ld ms (stated %ld ms)\n", name,
           node, (unsigned)st[node - 1].faults, t, limit_ms);
    snprintf(line, sizeof line, "detect_%s_ms", name);
    figure(line, (double)t, "ms");
    CHECK(t >= 0);
    CHECK(t <= limit_ms);
    snprintf(line, sizeof line, "fault %u %s off\n", node, name);
    ctl(line);
    t = wait_for(p_all_clean, 0, 0, 3000);
    if (t < 0) {
        size_t k;
        for (k = 0; k < NW; k++) {
            printf("  wheel %zu state %d faults 0x%04x\n", k + 1, st[k].state,
                   (unsigned)st[k].faults);
        }
    }
    CHECK(t >= 0);
}

/* ---- lies and other masters, injected from a socket of our own ---------- */

#define T_IMPL_MS 20      /* an injected frame: the frame itself */
#define T_IMPL_EMU_MS 30  /* the emulator's next status (10 ms period) */
#define T_RECOVER_MS 3000 /* reset, boot-up, 10 statuses, 2 heartbeats,
                             and the 300 ms fault hold of this test */

static nadir_can_sock_t inj = {-1, 0, 0, 0, 0, 0, 0};

static void inject(const nadir_rwbus_msg_t *m)
{
    nadir_can_frame_t f;
    if (nadir_rwbus_encode(m, &f) != 0 || nadir_can_sock_send(&inj, &f) != 0) {
        printf("inject: cannot send a %s frame\n", nadir_rwbus_kind_str(m->kind));
        CHECK(0);
    }
}

/* a status of wheel node as it is now, for a lie to change one field of */
static nadir_rwbus_msg_t status_now(unsigned node)
{
    nadir_rwbus_msg_t m;
    const nadir_wheel_status_t *s = &st[node - 1u];
    memset(&m, 0, sizeof m);
    m.kind = NADIR_RWBUS_STATUS;
    m.node = (uint8_t)node;
    m.u.status.speed_rad_s = s->speed_rad_s;
    m.u.status.current_A = s->current_A;
    m.u.status.echo_seq = (uint8_t)(s->echo_seq & 0xFFu);
    m.u.status.mode = (uint8_t)cmd.sp[node - 1u].mode;
    return m;
}

static nadir_rwbus_msg_t hk_now(unsigned node)
{
    nadir_rwbus_msg_t m;
    const nadir_wheel_status_t *s = &st[node - 1u];
    memset(&m, 0, sizeof m);
    m.kind = NADIR_RWBUS_HK;
    m.node = (uint8_t)node;
    m.u.hk.temp_C = s->temp_C;
    m.u.hk.bus_V = s->bus_V;
    m.u.hk.torque_N_m = s->torque_N_m;
    return m;
}

/* the fault bits on wheel node after a lie sent at t0, the time it took,
 * its figure, and the recovery of every wheel afterwards */
static void lie_case(const char *name, unsigned node, uint32_t mask, uint64_t t0,
                     long limit_ms, int fails, const char *undo)
{
    char fig[64];
    long t = wait_for(p_faults, node - 1u, mask, 1000), tr;
    uint64_t t1 = mono_ns();
    t = t < 0 ? -1 : (long)((t1 - t0) / MS);
    printf("injected %s on wheel %u: faults 0x%05x, state %d after %ld ms (stated %ld ms)\n",
           name, node, (unsigned)st[node - 1u].faults, (int)st[node - 1u].state, t, limit_ms);
    snprintf(fig, sizeof fig, "detect_%s_ms", name);
    figure(fig, (double)t, "ms");
    CHECK(t >= 0 && t <= limit_ms);
    if (fails) {
        CHECK_EQ_INT(st[node - 1u].state, NADIR_WHEEL_STATE_FAILED);
        CHECK(st[node - 1u].faults & NADIR_WHEEL_FAULT_UNTRUSTED);
    } else {
        CHECK_EQ_INT(st[node - 1u].state, NADIR_WHEEL_STATE_OP);
    }
    if (undo != NULL) {
        ctl(undo);
    }
    tr = wait_for(p_all_clean, 0, 0, T_RECOVER_MS);
    printf("  all wheels operational and clean again after %ld ms (recoveries of "
           "wheel %u: %u)\n", tr, node, cw.m.w[node - 1u].c.recoveries);
    CHECK(tr >= 0);
}

static void lies(const char *ifname)
{
    nadir_rwbus_msg_t m;
    uint64_t t0;
    unsigned k, rec0;
    if (nadir_can_sock_open(&inj, ifname, NULL, 0, 0) != 0) {
        CHECK(0);
        return;
    }
    set_all(NADIR_WHEEL_MODE_SPEED, 50.0, -30.0, 100.0, 10.0);
    for (k = 0; k < NW; k++) {
        CHECK(wait_for(p_speed, k, 0, 5000) >= 0);
    }
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);
    /* +800 then -800 rad/s 1 ms apart */
    m = status_now(1);
    m.u.status.speed_rad_s = 800.0;
    t0 = mono_ns();
    inject(&m);
    nap_us(1000);
    m.u.status.speed_rad_s = -800.0;
    inject(&m);
    lie_case("impl_speed", 1, NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL,
             t0, T_IMPL_MS, 1, NULL);
    /* a jump within the speed limit: 50 -> 150 rad/s */
    m = status_now(1);
    m.u.status.speed_rad_s += 100.0;
    t0 = mono_ns();
    inject(&m);
    lie_case("impl_accel", 1, NADIR_WHEEL_FAULT_IMPL_ACCEL, t0, T_IMPL_MS, 1, NULL);
    /* 20 A */
    m = status_now(2);
    m.u.status.current_A = 20.0;
    t0 = mono_ns();
    inject(&m);
    lie_case("impl_current", 2, NADIR_WHEEL_FAULT_IMPL_CURRENT, t0, T_IMPL_MS, 1, NULL);
    /* a 0 V bus */
    m = hk_now(3);
    m.u.hk.bus_V = 0.0;
    t0 = mono_ns();
    inject(&m);
    lie_case("impl_voltage", 3, NADIR_WHEEL_FAULT_IMPL_VOLTAGE, t0, T_IMPL_MS, 1, NULL);
    /* 199 degC */
    m = hk_now(4);
    m.u.hk.temp_C = 199.0;
    t0 = mono_ns();
    inject(&m);
    lie_case("impl_temp", 4, NADIR_WHEEL_FAULT_IMPL_TEMP, t0, T_IMPL_MS, 1, NULL);
    /* BRAKE, never commanded */
    m = status_now(1);
    m.u.status.mode = NADIR_RWBUS_MODE_BRAKE;
    t0 = mono_ns();
    inject(&m);
    lie_case("mode", 1, NADIR_WHEEL_FAULT_MODE, t0, T_IMPL_MS, 1, NULL);
    /* the echo of a command never sent */
    m = status_now(2);
    m.u.status.echo_seq = (uint8_t)((cmd.seq + 100u) & 0xFFu);
    t0 = mono_ns();
    inject(&m);
    lie_case("echo", 2, NADIR_WHEEL_FAULT_ECHO, t0, T_IMPL_MS, 1, NULL);
    /* another master: a command to wheel 3 (its own setpoint), an NMT
     * start to all (they are started already), a SYNC */
    {
        uint32_t f0 = cw.m.c.foreign;
        memset(&m, 0, sizeof m);
        m.kind = NADIR_RWBUS_CMD; m.node = 3; m.u.cmd.mode = NADIR_RWBUS_MODE_SPEED;
        m.u.cmd.seq = (uint8_t)(cmd.seq & 0xFFu); m.u.cmd.setpoint = 100.0;
        m.u.cmd.timeout_s = 0.2;
        t0 = mono_ns();
        inject(&m);
        lie_case("foreign_cmd", 3, NADIR_WHEEL_FAULT_FOREIGN | NADIR_WHEEL_FAULT_UNTRUSTED,
                 t0, T_IMPL_MS, 1, NULL);
        memset(&m, 0, sizeof m);
        m.kind = NADIR_RWBUS_NMT; m.u.nmt.cs = NADIR_RWBUS_NMT_START; m.u.nmt.target = 0;
        t0 = mono_ns();
        inject(&m);
        lie_case("foreign_nmt", 4, NADIR_WHEEL_FAULT_FOREIGN, t0, T_IMPL_MS, 0, NULL);
        memset(&m, 0, sizeof m);
        m.kind = NADIR_RWBUS_SYNC; m.u.sync.has_counter = 1; m.u.sync.counter = 1;
        t0 = mono_ns();
        inject(&m);
        lie_case("foreign_sync", 2, NADIR_WHEEL_FAULT_FOREIGN, t0, T_IMPL_MS, 0, NULL);
        printf("foreign master frames counted: %u (commands %u, NMT %u, SYNC %u)\n",
               cw.m.c.foreign - f0, cw.m.c.foreign_cmd, cw.m.c.foreign_nmt,
               cw.m.c.foreign_sync);
        CHECK_EQ_INT(cw.m.c.foreign - f0, 3);
    }
    /* a node taking the id of a failed wheel: wheel 4 silent, then boot-up
     * and operational heartbeats with its id for 1.5 s */
    ctl("fault 4 silent on\n");
    CHECK(wait_for(p_faults, 3, NADIR_WHEEL_FAULT_SILENT, 1000) >= 0);
    rec0 = cw.m.w[3].c.recoveries;
    memset(&m, 0, sizeof m);
    m.kind = NADIR_RWBUS_HEARTBEAT; m.node = 4; m.u.hb.state = NADIR_RWBUS_HB_BOOTUP;
    inject(&m);
    {
        uint64_t end = mono_ns() + 1500 * MS, next = 0;
        int stayed = 1;
        while (mono_ns() < end) {
            if (mono_ns() >= next) {
                next = mono_ns() + 100 * MS;
                m.u.hb.state = NADIR_RWBUS_HB_OP;
                inject(&m);
            }
            service();
            if (st[3].state != NADIR_WHEEL_STATE_FAILED) stayed = 0;
            nap_us(500);
        }
        printf("spoofed boot-up and heartbeats for 1.5 s on failed wheel 4: %s, "
               "%u resets sent to it\n", stayed ? "still FAILED" : "NOT FAILED",
               cw.m.w[3].c.resets);
        CHECK(stayed);
        CHECK_EQ_INT(cw.m.w[3].c.recoveries, rec0);
    }
    ctl("fault 4 silent off\n");
    t0 = mono_ns();
    CHECK(wait_for(p_state, 3, NADIR_WHEEL_STATE_OP, 3000) >= 0);
    printf("  wheel 4 back through the procedure after %.0f ms\n",
           (double)(mono_ns() - t0) * 1e-6);
    figure("recover_after_silence_ms", (double)(mono_ns() - t0) * 1e-6, "ms");
    CHECK_EQ_INT(cw.m.w[3].c.recoveries, rec0 + 1u);
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);
    /* a rotor that seizes at 100 rad/s: it stops faster than the motor
     * could stop it */
    ctl("fault 3 stuck on\n");
    t0 = mono_ns();
    lie_case("seizure", 3, NADIR_WHEEL_FAULT_IMPL_ACCEL, t0, T_IMPL_EMU_MS, 1,
             "fault 3 stuck off\n");
    nadir_can_sock_close(&inj);
    inj.fd = -1;
    CHECK(wait_for(p_speed, 2, 0, 5000) >= 0);
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static void round_trip(void)
{
    enum { N = 200 };
    static uint64_t rt[N];
    size_t k, got = 0;
    int saved = commanding;
    commanding = 0;
    run_ms(30);
    /* a command that meets a stall of the emulated machine (its wheels
     * silent, then failed until they recover: no command goes out) is void
     * and taken again; one lost otherwise is a failure */
    unsigned voided = 0, lost = 0;
    for (k = 0; got < N && k < N + 100u; k++) {
        uint64_t t0, now;
        unsigned s0 = silences();
        int echoed = 0;
        if (wait_for(p_state, 0, NADIR_WHEEL_STATE_OP, 1000) < 0) continue;
        cmd.seq++;
        t0 = mono_ns();
        if (wif.command(wif.ctx, &cmd, t0) != 0) continue;
        for (;;) {
            now = mono_ns();
            wif.poll(wif.ctx, now, st, NW);
            if (st[0].echo_seq == cmd.seq) {
                rt[got++] = now - t0;
                echoed = 1;
                break;
            }
            if (now - t0 > 100 * MS) break;
            nap_us(20);
        }
        if (!echoed) {
            if (silences() != s0 || st[0].state != NADIR_WHEEL_STATE_OP) {
                voided++;
            } else {
                lost++;
            }
        }
        nap_us(5000);
    }
    qsort(rt, got, sizeof rt[0], cmp_u64);
    printf("round trip: %zu commands echoed, %u void (a stall failed the wheel), "
           "%u lost\n", got, voided, lost);
    CHECK_EQ_INT(got, N);
    CHECK_EQ_INT(lost, 0);
    if (got > 0) {
        double med = (double)rt[got / 2] * 1e-6;
        double p99 = (double)rt[(got * 99) / 100] * 1e-6;
        double mx = (double)rt[got - 1] * 1e-6;
        printf("round trip command -> status echo over %zu commands: median %.3f ms, "
               "p99 %.3f ms, max %.3f ms\n", got, med, p99, mx);
        figure("roundtrip_median_ms", med, "ms");
        figure("roundtrip_p99_ms", p99, "ms");
        figure("roundtrip_max_ms", mx, "ms");
        CHECK(rt[got / 2] < 20 * MS);
    }
    commanding = saved;
}

/* a writable copy of a string for an argument vector */
static char *arg(const char *s)
{
    char *d = strdup(s);
    if (d == NULL) {
        perror("strdup");
        exit(2);
    }
    return d;
}

static pid_t spawn(char *const argv[])
{
    pid_t p = fork();
    if (p == 0) {
        execv(argv[0], argv);
        _exit(127);
    }
    return p;
}

static void flood(const char *cangen, const char *ifname, const char *idmode,
                  const char *label)
{
    char *argv[12];
    pid_t p;
    uint32_t seq0, impl0, foreign0, sil0;
    size_t k;
    int status;
    argv[0] = arg(cangen);
    argv[1] = arg(ifname);
    argv[2] = arg("-g"); argv[3] = arg("0");
    argv[4] = arg("-i");
    argv[5] = arg("-I"); argv[6] = arg(idmode);
    argv[7] = arg("-L"); argv[8] = arg("8");
    argv[9] = NULL;
    max_poll_ns = max_poll_cpu_ns = 0;
    seq0 = cmd.seq;
    impl0 = cw.m.c.implausible;
    foreign0 = cw.m.c.foreign;
    sil0 = silences();
    /* a second socket without filters counts what is on the bus */
    if (nadir_can_sock_open(&counter, ifname, NULL, 0, 0) != 0) {
        CHECK(0);
        return;
    }
    p = spawn(argv);
    CHECK(p > 0);
    run_ms(2000);
    kill(p, SIGTERM);
    waitpid(p, &status, 0);
    drain_counter();
    printf("flood %s: 2 s at %.0f frames/s seen (+%u dropped by the counting "
           "socket), longest poll %.3f ms (CPU %.3f ms), batch limit hit %u times, "
           "%u commands sent\n", label, (double)counter.rx_frames / 2.0,
           counter.rx_dropped, (double)max_poll_ns * 1e-6,
           (double)max_poll_cpu_ns * 1e-6, cw.batch_full, cmd.seq - seq0);
    nadir_can_sock_close(&counter);
    counter.fd = -1;
    /* never hangs: the poll's own work below 50 ms; its wall time also
     * holds the emulated machine's stalls when the host is loaded (the
     * emulator's "longest time between two rounds" line), bounded at 250 ms */
    CHECK(max_poll_cpu_ns < 50 * MS);
    CHECK(max_poll_ns < 250 * MS);
    CHECK(cmd.seq - seq0 >= 50u);           /* the loop kept its 50 Hz */
    printf("  during it: %u frames refused as implausible, %u foreign master frames, "
           "%u silences\n", cw.m.c.implausible - impl0, cw.m.c.foreign - foreign0,
           silences() - sil0);
    if (strcmp(idmode, "r") != 0) {
        /* a foreign identifier: dropped by the kernel filters, nothing of it
         * reaches the master; the wheels stay operational and keep tracking
         * unless the flood stalled the emulated machine (its wheels silent:
         * then they are back through the recovery procedure below) */
        CHECK_EQ_INT(cw.m.c.implausible - impl0, 0);
        CHECK_EQ_INT(cw.m.c.foreign - foreign0, 0);
        for (k = 0; k < NW; k++) {
            if (silences() == sil0) {
                CHECK_EQ_INT(st[k].state, NADIR_WHEEL_STATE_OP);
                CHECK_EQ_INT(st[k].faults & NADIR_WHEEL_FAULT_SILENT, 0);
                CHECK(cmd.seq - st[k].echo_seq <= 3u);
            }
        }
    }
    /* afterwards: all operational and clean again */
    CHECK(wait_for(p_all_clean, 0, 0, 4000) >= 0);
}

static void bus_off(const char *ifname)
{
    nadir_can_sock_t s;
    nadir_can_frame_t f;
    long t;
    size_t k;
    /* a controller reports bus-off with an error frame (linux/can/error.h,
     * CAN_ERR_BUSOFF); on vcan a test can send one itself */
    if (nadir_can_sock_open(&s, ifname, NULL, 0, 0) != 0) {
        CHECK(0);
        return;
    }
    memset(&f, 0, sizeof f);
    f.id = 0x040; /* CAN_ERR_BUSOFF */
    f.flags = NADIR_CAN_FLAG_ERR;
    f.dlc = 8;
    CHECK_EQ_INT(nadir_can_sock_send(&s, &f), 0);
    t = wait_for(p_faults, 3, NADIR_WHEEL_FAULT_BUS, 500);
    printf("bus-off error frame: BUS fault on every wheel after %ld ms\n", t);
    CHECK(t >= 0 && t <= 20);
    for (k = 0; k < NW; k++) {
        CHECK(st[k].faults & NADIR_WHEEL_FAULT_BUS);
    }
    CHECK_EQ_INT(wif.command(wif.ctx, &cmd, mono_ns()), -ENETDOWN);
    f.id = 0x100; /* CAN_ERR_RESTARTED */
    CHECK_EQ_INT(nadir_can_sock_send(&s, &f), 0);
    run_ms(20);
    CHECK_EQ_INT(wif.command(wif.ctx, &cmd, mono_ns()), 0);
    nadir_can_sock_close(&s);
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);
}

int main(int argc, char **argv)
{
    static char fifo[256], tele[256];
    nadir_rw_master_cfg_t cfg;
    const char *ifname, *emu, *cangen, *dir;
    char *eargv[16];
    long t;
    size_t k;
    int status, rc;
    if (argc < 3) {
        fprintf(stderr, "usage: can_sil IFACE NADIR_RW_EMU [CANGEN] [WORKDIR]\n");
        return 2;
    }
    ifname = argv[1];
    emu = argv[2];
    cangen = argc > 3 ? argv[3] : "/usr/bin/cangen";
    dir = argc > 4 ? argv[4] : "/tmp";
    snprintf(fifo, sizeof fifo, "%s/rw-emu.ctl", dir);
    snprintf(tele, sizeof tele, "%s/rw-emu.tele", dir);
    ctl_path = fifo;
    unlink(fifo);
    if (mkfifo(fifo, 0600) != 0) {
        perror(fifo);
        return 2;
    }

    /* the driver first, so that it sees the wheels boot */
    nadir_rw_master_cfg_default(&cfg);
    cfg.fault_hold_ns = 300 * MS;
    rc = nadir_can_wheels_open_cfg(&cw, ifname, NW, &cfg, &wif);
    if (rc != 0) {
        printf("open %s: %s\n", ifname, strerror(-rc));
        CHECK(0);
        return HARNESS_DONE();
    }
    eargv[0] = arg(emu);
    eargv[1] = arg("-i"); eargv[2] = arg(ifname);
    eargv[3] = arg("-n"); eargv[4] = arg("4");
    eargv[5] = arg("--ctl"); eargv[6] = fifo;
    eargv[7] = arg("--telemetry"); eargv[8] = tele;
    eargv[9] = arg("--telemetry-ms"); eargv[10] = arg("100");
    eargv[11] = arg("--duration"); eargv[12] = arg("150"); /* never outlives us long */
    eargv[13] = NULL;
    service();
    emu_pid = spawn(eargv);
    CHECK(emu_pid > 0);

    /* bring-up */
    t = wait_for(p_all_op, 0, 0, 3000);
    printf("bring-up: 4 wheels operational %ld ms after the emulator started\n", t);
    figure("bringup_ms", (double)t, "ms");
    CHECK(t >= 0 && t <= 1000);
    for (k = 0; k < NW; k++) {
        CHECK_EQ_INT(st[k].faults, 0);
    }

    /* speed mode */
    cmd.timeout_s = 0.2;
    set_all(NADIR_WHEEL_MODE_SPEED, 50.0, -30.0, 100.0, 10.0);
    commanding = 1;
    for (k = 0; k < NW; k++) {
        t = wait_for(p_speed, k, 0, 5000);
        CHECK(t >= 0);
    }
    run_ms(1500); /* settle: the PI loop overshoots after saturating */
    /* a stall of the emulated machine makes every wheel silent, hence
     * FAILED until the recovery procedure, without commands meanwhile: wait
     * for them to settle again (counted) */
    t = wait_for(p_settled, 0, 0, 5000);
    printf("speed mode: settled %ld ms after the 1.5 s (silences during it: %u)\n",
           t, silences());
    for (k = 0; k < NW; k++) {
        printf("speed mode: wheel %zu at %.4f rad/s (set %.1f), echo %u/%u\n",
               k + 1, st[k].speed_rad_s, cmd.sp[k].setpoint,
               (unsigned)st[k].echo_seq, (unsigned)cmd.seq);
        CHECK_NEAR(st[k].speed_rad_s, cmd.sp[k].setpoint, 0.05);
        CHECK(cmd.seq - st[k].echo_seq <= 2u);
        CHECK_EQ_INT(st[k].faults, 0);
    }

    /* torque mode: 1 mN m on a 1e-4 kg m^2 rotor: (tau - c)/J = 9 rad/s^2 */
    {
        double w0 = 0.0, w1 = 0.0, dt = 1.0;
        uint64_t t0, t1;
        unsigned attempt, s0;
        set_all(NADIR_WHEEL_MODE_TORQUE, 1e-3, -1e-3, 0.0, 2e-3);
        run_ms(100);
        /* the rotor equation holds only while the wheel was commanded
         * throughout: an emulator stall that fails the wheels (no command
         * until they recover) makes the measurement void, and it is taken
         * again (at most 3 times) */
        for (attempt = 0; attempt < 3; attempt++) {
            s0 = silences();
            CHECK(wait_for(p_all_op, 0, 0, 3000) >= 0);
            w0 = st[0].speed_rad_s;
            t0 = st[0].t_status_ns;
            run_ms(1000);
            w1 = st[0].speed_rad_s;
            t1 = st[0].t_status_ns;
            dt = (double)(t1 - t0) * 1e-9;
            if (silences() == s0 && st[0].state == NADIR_WHEEL_STATE_OP) {
                break;
            }
            printf("torque mode: a wheel fell silent during the measurement "
                   "(an emulator stall): again\n");
        }
        printf("torque mode: wheel 1 %.3f -> %.3f rad/s in %.3f s: %.3f rad/s^2 "
               "(model 9.0 - viscous), torque %.6f N m\n", w0, w1, dt,
               (w1 - w0) / dt, st[0].torque_N_m);
        CHECK_NEAR((w1 - w0) / dt, (1e-3 - 1e-4 - 1e-7 * 0.5 * (w0 + w1)) / 1e-4,
                   0.1);
        CHECK_NEAR(st[0].torque_N_m, 1e-3, 2e-5);
        CHECK_NEAR(st[1].torque_N_m, -1e-3, 2e-5);
        CHECK_NEAR(st[3].torque_N_m, 2e-3, 2e-5);
        CHECK_NEAR(st[3].current_A, 0.2, 0.003);
    }
    /* the plant's view: momentum J Omega and motor torque in the telemetry */
    {
        FILE *tf = fopen(tele, "r");
        char line[256];
        unsigned lines = 0, good = 0;
        while (tf != NULL && fgets(line, sizeof line, tf) != NULL) {
            double ts, w, tq, h;
            unsigned node;
            if (sscanf(line, "%lf %u %lf %lf %lf", &ts, &node, &w, &tq, &h) == 5) {
                lines++;
                if (fabs(h - 1e-4 * w) <= 1e-9 + 1e-9 * fabs(h)) good++;
            }
        }
        if (tf != NULL) fclose(tf);
        printf("telemetry: %u lines, %u with h = J Omega\n", lines, good);
        CHECK(lines > 40u);
        CHECK_EQ_INT(good, lines);
    }

    set_all(NADIR_WHEEL_MODE_SPEED, 50.0, -30.0, 100.0, 10.0);
    run_ms(2000);
    round_trip();

    /* faults */
    fault_case("silent", 2, NADIR_WHEEL_FAULT_SILENT, T_SILENT_MS);
    fault_case("corrupt", 3, NADIR_WHEEL_FAULT_BAD_FRAMES, T_CORRUPT_MS);
    fault_case("overtemp", 4, NADIR_WHEEL_FAULT_OVERTEMP | NADIR_WHEEL_FAULT_EMCY,
               T_OVERTEMP_MS);
    fault_case("babble", 1, NADIR_WHEEL_FAULT_BUS, T_BABBLE_MS);
    /* from rest (a rotor seizing at speed is IMPL_ACCEL at once: lies()) */
    set_all(NADIR_WHEEL_MODE_SPEED, 50.0, -30.0, 0.0, 10.0);
    CHECK(wait_for(p_speed, 2, 0, 5000) >= 0);
    set_all(NADIR_WHEEL_MODE_TORQUE, 1e-3, 1e-3, 3e-3, 1e-3);
    run_ms(100);
    ctl("fault 3 stuck on\n");
    t = wait_for(p_faults, 2, NADIR_WHEEL_FAULT_STUCK | NADIR_WHEEL_FAULT_EMCY, 2000);
    printf("stuck on wheel 3: after %ld ms (stated %d ms)\n", t, T_STUCK_MS);
    figure("detect_stuck_ms", (double)t, "ms");
    CHECK(t >= 80 && t <= T_STUCK_MS);
    ctl("fault 3 stuck off\n");
    set_all(NADIR_WHEEL_MODE_SPEED, 50.0, -30.0, 100.0, 10.0);
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);

    /* command timeout: stop commanding */
    commanding = 0;
    t = wait_for(p_faults, 0, NADIR_WHEEL_FAULT_CMD_TIMEOUT, 2000);
    printf("command timeout %.0f ms: reported %ld ms after the loop stopped\n",
           cmd.timeout_s * 1e3, t);
    figure("detect_cmd_timeout_ms", (double)t, "ms");
    CHECK(t >= 150 && t <= (long)(cmd.timeout_s * 1e3) + T_TIMEOUT_EXTRA_MS);
    run_ms(50);
    for (k = 0; k < NW; k++) {
        CHECK(fabs(st[k].current_A) < 0.002); /* coasting */
    }
    commanding = 1;
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);

    /* unexpected reboot of wheel 3, then recovery */
    CHECK(wait_for(p_speed, 2, 0, 5000) >= 0);
    ctl("reboot 3\n");
    t = wait_for(p_faults, 2, NADIR_WHEEL_FAULT_REBOOT, 1000);
    printf("unexpected reboot of wheel 3: REBOOT after %ld ms\n", t);
    figure("detect_reboot_ms", (double)t, "ms");
    CHECK(t >= 0 && t <= T_REBOOT_MS);
    t = wait_for(p_state, 2, NADIR_WHEEL_STATE_OP, 1000);
    printf("  operational again after %ld ms more\n", t);
    figure("reboot_to_op_ms", (double)t, "ms");
    CHECK(t >= 0 && t <= T_REBOOT_OP_MS);
    CHECK(wait_for(p_speed, 2, 0, 5000) >= 0);
    CHECK(wait_for(p_all_clean, 0, 0, 3000) >= 0);
    /* a reset the driver asks for: no REBOOT fault */
    CHECK_EQ_INT(nadir_can_wheels_nmt(&cw, 2, NADIR_RWBUS_NMT_RESET_NODE, mono_ns()), 0);
    t = wait_for(p_state, 1, NADIR_WHEEL_STATE_BOOT, 500);
    CHECK(t >= 0);
    CHECK(wait_for(p_state, 1, NADIR_WHEEL_STATE_OP, 500) >= 0);
    CHECK_EQ_INT(st[1].faults & NADIR_WHEEL_FAULT_REBOOT, 0);
    CHECK(wait_for(p_speed, 1, 0, 5000) >= 0);

    /* implausible statuses, other masters, spoofed node ids */
    lies(ifname);

    /* bus-off reported by the controller */
    bus_off(ifname);

    /* flooded bus: no hang */
    flood(cangen, ifname, "050", "id 0x050 (foreign, higher priority)");
    flood(cangen, ifname, "r", "random ids (ours among them)");
    for (k = 0; k < NW; k++) {
        CHECK(wait_for(p_speed, k, 0, 5000) >= 0);
    }

    {
        nadir_rw_event_t ev[NADIR_RW_EVENTS];
        size_t n = nadir_can_wheels_events(&cw, ev, NADIR_RW_EVENTS);
        printf("events pending at the end: %zu; codec rejected:", n);
        for (k = 0; k < NADIR_RWBUS_N_REJ; k++) {
            printf(" %s %u", nadir_rwbus_reject_str((nadir_rwbus_reject_t)k),
                   cw.m.stats.rejected[k]);
        }
        printf("; kernel drops %u\n", cw.sock.rx_dropped);
        printf("plausibility: %u frames refused, %u foreign master frames; per wheel "
               "recoveries", cw.m.c.implausible, cw.m.c.foreign);
        for (k = 0; k < NW; k++) {
            printf(" %u", cw.m.w[k].c.recoveries);
        }
        printf("\n");
    }
    ctl("quit\n");
    {
        uint64_t t0 = mono_ns();
        while (waitpid(emu_pid, &status, WNOHANG) == 0 && mono_ns() - t0 < 2000 * MS) {
            nap_us(10000);
        }
        if (mono_ns() - t0 >= 2000 * MS) {
            kill(emu_pid, SIGKILL);
            waitpid(emu_pid, &status, 0);
            CHECK(0);
        } else {
            CHECK(WIFEXITED(status) && WEXITSTATUS(status) == 0);
        }
    }
    nadir_can_wheels_close(&cw);
    unlink(fifo);
    return HARNESS_DONE();
}
