/*
 * test_can_master.c - the flight-side wheel logic (src/can/rw_master.c)
 * against emulated wheels (sim/rw_emu/rw_node.c) on an in-process bus with
 * simulated time: bring-up, adoption of running wheels, speed and torque
 * tracking, every injected fault and the time it takes to see it, reboots,
 * command timeouts, transmit failures, bus-off, SYNC mode, and every error
 * return.  The same logic runs over a real vcan in tests/vm/can_sil.c.
 */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "harness.h"
#include "rw_master.h"
#include "rw_node.h"

#define MS 1000000ULL
#define QCAP 4096u

/* ---- an in-process bus: every frame reaches every other party ---------- */
typedef struct {
    nadir_can_frame_t q[QCAP];
    unsigned n;
    unsigned dropped;
} queue_t;

typedef struct {
    nadir_rw_master_t m;
    rw_node_t node[NADIR_MAX_WHEELS];
    size_t nn;
    queue_t to_nodes, to_master;
    uint64_t now;
    int tx_fail;          /* master's tx returns this when non-zero */
    unsigned master_tx;   /* frames the master sent */
    unsigned nmt_sent[256];
} bus_t;

static bus_t bus;
/* when set, step_ms() sends this command every 10 ms (seq incremented) */
static nadir_wheel_cmd_t *auto_cmd;
static unsigned auto_k;

static void push(queue_t *q, const nadir_can_frame_t *f)
{
    if (q->n < QCAP) {
        q->q[q->n++] = *f;
    } else {
        q->dropped++;
    }
}

static int master_tx(void *ctx, const nadir_can_frame_t *f)
{
    bus_t *b = (bus_t *)ctx;
    if (b->tx_fail) {
        return b->tx_fail;
    }
    b->master_tx++;
    if (f->id == NADIR_RWBUS_ID_NMT) {
        b->nmt_sent[f->data[0]]++;
    }
    push(&b->to_nodes, f);
    return 0;
}

static int node_tx(void *ctx, const nadir_can_frame_t *f)
{
    push(&((bus_t *)ctx)->to_master, f);
    return 0;
}

/* one millisecond: deliver, step the wheels, deliver, tick the master */
static void step_ms(void)
{
    unsigned i, k;
    if (auto_cmd != NULL && auto_k++ % 10u == 0) {
        auto_cmd->seq++;
        (void)nadir_rw_master_command(&bus.m, auto_cmd, bus.now);
    }
    bus.now += MS;
    for (k = 0; k < bus.to_nodes.n; k++) {
        for (i = 0; i < bus.nn; i++) {
            rw_node_rx(&bus.node[i], &bus.to_nodes.q[k], bus.now);
        }
    }
    bus.to_nodes.n = 0;
    for (i = 0; i < bus.nn; i++) {
        rw_node_step(&bus.node[i], bus.now, node_tx, &bus);
    }
    for (k = 0; k < bus.to_master.n; k++) {
        nadir_rw_master_rx(&bus.m, &bus.to_master.q[k], bus.now);
    }
    bus.to_master.n = 0;
    nadir_rw_master_tick(&bus.m, bus.now);
}

static void run_ms(unsigned ms)
{
    unsigned k;
    for (k = 0; k < ms; k++) {
        step_ms();
    }
}

static nadir_wheel_status_t status_of(size_t i)
{
    nadir_wheel_status_t st[NADIR_MAX_WHEELS];
    CHECK_EQ_INT(nadir_rw_master_status(&bus.m, bus.now, st, bus.m.n), 0);
    return st[i];
}

/* run until wheel i shows all bits of mask (or state), at most limit ms;
 * returns the milliseconds it took, or -1 */
static long until_fault(size_t i, uint32_t mask, unsigned limit)
{
    unsigned k;
    for (k = 0; k <= limit; k++) {
        if ((status_of(i).faults & mask) == mask) {
            return (long)k;
        }
        step_ms();
    }
    return -1;
}

static long until_state(size_t i, nadir_wheel_state_t s, unsigned limit)
{
    unsigned k;
    for (k = 0; k <= limit; k++) {
        if (status_of(i).state == s) {
            return (long)k;
        }
        step_ms();
    }
    return -1;
}

static long until_clear(size_t i, uint32_t mask, unsigned limit)
{
    unsigned k;
    for (k = 0; k <= limit; k++) {
        if ((status_of(i).faults & mask) == 0) {
            return (long)k;
        }
        step_ms();
    }
    return -1;
}

static void setup(size_t n, const nadir_rw_master_cfg_t *cfg, int sync_mode)
{
    rw_node_cfg_t nc;
    size_t i;
    memset(&bus, 0, sizeof bus);
    auto_cmd = NULL;
    auto_k = 0;
    bus.now = 1000 * MS;
    bus.nn = n;
    CHECK_EQ_INT(nadir_rw_master_init(&bus.m, cfg, n, master_tx, &bus, bus.now),
                 0);
    rw_node_cfg_default(&nc);
    nc.sync_mode = sync_mode;
    for (i = 0; i < n; i++) {
        CHECK_EQ_INT(rw_node_init(&bus.node[i], &nc, (uint8_t)(i + 1), bus.now), 0);
    }
}

static nadir_wheel_cmd_t cmd_all(size_t n, nadir_wheel_mode_t mode, double sp,
                                 uint32_t seq, double timeout)
{
    nadir_wheel_cmd_t c;
    size_t i;
    memset(&c, 0, sizeof c);
    c.n = n;
    c.seq = seq;
    c.timeout_s = timeout;
    for (i = 0; i < n; i++) {
        c.sp[i].mode = mode;
        c.sp[i].setpoint = sp;
    }
    return c;
}

/* command every 10 ms for ms milliseconds; returns the last seq */
static uint32_t drive(nadir_wheel_cmd_t *c, unsigned ms)
{
    unsigned k;
    for (k = 0; k < ms; k++) {
        if (k % 10u == 0) {
            c->seq++;
            CHECK_EQ_INT(nadir_rw_master_command(&bus.m, c, bus.now), 0);
        }
        step_ms();
    }
    return c->seq;
}

static int has_event(uint8_t node, uint8_t kind, uint16_t code, uint32_t faults)
{
    nadir_rw_event_t ev[NADIR_RW_EVENTS];
    size_t n = nadir_rw_master_events(&bus.m, ev, NADIR_RW_EVENTS), k;
    int found = 0;
    for (k = 0; k < n; k++) {
        if (ev[k].node == node && ev[k].kind == kind &&
            (kind == NADIR_RW_EV_FAULT || kind == NADIR_RW_EV_CLEAR ||
             ev[k].code == code) &&
            (ev[k].faults & faults) == faults) {
            found = 1;
        }
    }
    return found;
}

/* ------------------------------------------------------------------------ */

static void test_bringup(void)
{
    size_t i;
    long t;
    setup(4, NULL, 0);
    t = until_state(3, NADIR_WHEEL_STATE_OP, 50);
    printf("bring-up: 4 wheels operational after %ld ms\n", t);
    CHECK(t >= 0 && t <= 5);
    for (i = 0; i < 4; i++) {
        nadir_wheel_status_t s = status_of(i);
        CHECK_EQ_INT(s.state, NADIR_WHEEL_STATE_OP);
        CHECK_EQ_INT(s.faults, 0);
        CHECK(bus.node[i].nmt == NADIR_RWBUS_HB_OP);
    }
    CHECK(has_event(1, NADIR_RW_EV_STATE, NADIR_WHEEL_STATE_OP, 0));
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_START], 4);
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], 0);
    run_ms(2000);
    for (i = 0; i < 4; i++) {
        CHECK_EQ_INT(status_of(i).faults, 0);
        CHECK(status_of(i).temp_C > 19.0 && status_of(i).bus_V > 27.0);
    }
    CHECK_EQ_INT(bus.m.stats.rejected[NADIR_RWBUS_REJ_DLC], 0);
}

static void test_adopt_running(void)
{
    /* a master restarted beside running wheels adopts them from their
     * heartbeat and status, sending nothing */
    long t;
    setup(2, NULL, 0);
    run_ms(50);
    CHECK_EQ_INT(nadir_rw_master_init(&bus.m, NULL, 2, master_tx, &bus, bus.now),
                 0);
    bus.master_tx = 0;
    t = until_state(1, NADIR_WHEEL_STATE_OP, 200);
    CHECK(t >= 0 && t <= 11);
    CHECK_EQ_INT(bus.master_tx, 0);
}

static void test_preop_start(void)
{
    /* a wheel left pre-operational is started on its heartbeat; one stopped
     * on purpose is left stopped */
    setup(2, NULL, 0);
    run_ms(20);
    CHECK_EQ_INT(nadir_rw_master_nmt(&bus.m, 1, NADIR_RWBUS_NMT_PREOP, bus.now), 0);
    run_ms(250);
    CHECK_EQ_INT(status_of(0).state, NADIR_WHEEL_STATE_PREOP);
    CHECK_EQ_INT(nadir_rw_master_nmt(&bus.m, 1, NADIR_RWBUS_NMT_START, bus.now), 0);
    CHECK(until_state(0, NADIR_WHEEL_STATE_OP, 20) >= 0);
    CHECK_EQ_INT(nadir_rw_master_nmt(&bus.m, 2, NADIR_RWBUS_NMT_STOP, bus.now), 0);
    run_ms(250);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_STOPPED);
    CHECK_EQ_INT(status_of(1).faults, 0); /* heartbeat keeps it supervised */
    /* the wheel drops to pre-op by itself (e.g. another master): its
     * statuses stop before its heartbeat says why, so it is silent first,
     * and comes back through the recovery procedure (reset, boot-up,
     * start, 10 statuses and 2 heartbeats) */
    {
        unsigned r0 = bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM];
        long t;
        rw_node_rx(&bus.node[0], &(nadir_can_frame_t){0, 2, 0, {0x80, 1}}, bus.now);
        CHECK(until_state(0, NADIR_WHEEL_STATE_FAILED, 150) >= 0);
        t = until_state(0, NADIR_WHEEL_STATE_OP, 500);
        printf("wheel dropped to pre-op by itself: operational again %ld ms "
               "after it was failed\n", t);
        /* its pre-op heartbeat (<= 100 ms), then 2 operational heartbeat
         * periods after the boot-up: 300 ms */
        CHECK(t >= 200 && t <= 310);
        CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], r0 + 1u);
        CHECK_EQ_INT(bus.m.w[0].c.recoveries, 1);
    }
    /* NMT to all */
    CHECK_EQ_INT(nadir_rw_master_nmt(&bus.m, 0, NADIR_RWBUS_NMT_START, bus.now), 0);
    CHECK(until_state(1, NADIR_WHEEL_STATE_OP, 150) >= 0);
}

static void test_speed_torque(void)
{
    nadir_wheel_cmd_t c;
    nadir_wheel_status_t s;
    double w0, w1;
    uint32_t seq;
    setup(4, NULL, 0);
    run_ms(10);
    c = cmd_all(4, NADIR_WHEEL_MODE_SPEED, 0.0, 250, 0.5);
    c.sp[0].setpoint = 50.0;
    c.sp[1].setpoint = -30.0;
    c.sp[2].setpoint = 100.0;
    c.sp[3].setpoint = 0.0;
    seq = drive(&c, 4000);
    s = status_of(0);
    CHECK_NEAR(s.speed_rad_s, 50.0, 0.05);
    CHECK_NEAR(status_of(1).speed_rad_s, -30.0, 0.05);
    CHECK_NEAR(status_of(2).speed_rad_s, 100.0, 0.05);
    CHECK_NEAR(status_of(3).speed_rad_s, 0.0, 0.05);
    CHECK(seq > 256u);            /* the 8-bit echo is widened correctly */
    CHECK_EQ_INT(s.echo_seq, seq);
    CHECK_NEAR(s.torque_N_m, 1e-4 + 1e-7 * 50.0, 2e-5); /* holds friction */
    CHECK_EQ_INT(s.faults, 0);
    /* torque mode: dOmega/dt = (tau - c - b Omega) / J */
    c = cmd_all(1, NADIR_WHEEL_MODE_TORQUE, 1e-3, seq, 0.5);
    w0 = bus.node[0].omega_rad_s;
    {
        /* the wheel takes the command in the next millisecond step, which
         * integrates from now: the torque applies from now */
        uint64_t t_apply = bus.now;
        double tau0 = bus.node[0].torque_N_m;
        drive(&c, 1000);
        s = status_of(0);
        w1 = s.speed_rad_s;
        /* exact solution of J w' = tau - c - b w from w0 up to the time of
         * the status, less the current loop's lag: a first-order lag of
         * tau_i = 1 ms loses (tau - tau0) tau_i of impulse */
        double J = 1e-4, b = 1e-7, cc = 1e-4, tau = 1e-3;
        double T = (double)(s.t_status_ns - t_apply) * 1e-9 -
                   1e-3 * (tau - tau0) / tau;
        double winf = (tau - cc) / b;
        double want = winf + (w0 - winf) * exp(-b * T / J);
        printf("torque mode: %.4f -> %.4f rad/s in %.3f s (model %.4f)\n", w0,
               w1, (double)(s.t_status_ns - t_apply) * 1e-9, want);
        CHECK_NEAR(w1, want, 0.002);
    }
    CHECK_NEAR(status_of(0).torque_N_m, 1e-3, 2e-5);
    CHECK_NEAR(status_of(0).current_A, 0.1, 0.002);
    /* brake */
    c = cmd_all(4, NADIR_WHEEL_MODE_BRAKE, 0.0, c.seq, 0.5);
    drive(&c, 4000);
    CHECK(fabs(status_of(2).speed_rad_s) < 0.6);
    /* idle: coasts (friction only) */
    c = cmd_all(4, NADIR_WHEEL_MODE_SPEED, 200.0, c.seq, 0.5);
    drive(&c, 6000);
    CHECK_NEAR(status_of(0).speed_rad_s, 200.0, 0.1);
    c = cmd_all(4, NADIR_WHEEL_MODE_IDLE, 0.0, c.seq, 0.5);
    drive(&c, 1000);
    /* coast-down: J w' = -c - b w, 1 s from 200 rad/s */
    {
        double J = 1e-4, b = 1e-7, cc = 1e-4, a = cc / b;
        double want = (200.0 + a) * exp(-b * 1.0 / J) - a;
        CHECK_NEAR(status_of(0).speed_rad_s, want, 0.05);
    }
    CHECK(fabs(status_of(0).torque_N_m) < 1e-5);
}

static void test_cmd_timeout(void)
{
    nadir_wheel_cmd_t c;
    long t;
    setup(2, NULL, 0);
    run_ms(10);
    c = cmd_all(2, NADIR_WHEEL_MODE_TORQUE, 2e-3, 1, 0.1);
    drive(&c, 200);
    CHECK_EQ_INT(status_of(0).faults, 0);
    /* one last command, then silence: the wheels coast 100 ms later and
     * say so at once (EMCY 8250h) */
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), 0);
    t = until_fault(0, NADIR_WHEEL_FAULT_CMD_TIMEOUT | NADIR_WHEEL_FAULT_EMCY, 300);
    printf("command timeout (0.1 s) reported %ld ms after the last command\n", t);
    CHECK(t >= 100 && t <= 103);
    run_ms(20);
    CHECK(fabs(status_of(0).current_A) < 1e-3);
    CHECK(has_event(1, NADIR_RW_EV_EMCY, NADIR_RWBUS_EMCY_RPDO_TIMEOUT, 0));
    /* commanding again clears it after the hold time */
    auto_cmd = &c;
    t = until_clear(0, NADIR_WHEEL_FAULT_CMD_TIMEOUT, 1500);
    CHECK(t >= 1000 && t <= 1020);
    CHECK_EQ_INT(bus.node[0].faults & NADIR_RWBUS_WF_CMD_TIMEOUT, 0);
}

static void test_silent(void)
{
    nadir_wheel_status_t s;
    long t;
    unsigned resets;
    setup(4, NULL, 0);
    run_ms(100);
    rw_node_inject(&bus.node[1], RW_INJ_SILENT, 1);
    t = until_fault(1, NADIR_WHEEL_FAULT_SILENT, 500);
    printf("silent node detected after %ld ms (3 status periods = 30 ms)\n", t);
    CHECK(t >= 20 && t <= 31);
    s = status_of(1);
    CHECK_EQ_INT(s.state, NADIR_WHEEL_STATE_FAILED);
    CHECK(has_event(2, NADIR_RW_EV_STATE, NADIR_WHEEL_STATE_FAILED, 0));
    CHECK_EQ_INT(status_of(0).faults, 0);
    CHECK_EQ_INT(bus.m.w[1].c.silences, 1);
    /* reset-communication one second later and then every second */
    resets = bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM];
    CHECK_EQ_INT(resets, 0);
    run_ms(2100);
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], 2);
    /* back: boot-up after the next reset, started, operational */
    rw_node_inject(&bus.node[1], RW_INJ_SILENT, 0);
    t = until_state(1, NADIR_WHEEL_STATE_OP, 1500);
    CHECK(t >= 0);
    CHECK_EQ_INT(status_of(1).faults & NADIR_WHEEL_FAULT_SILENT, 0);
    /* the boot-up answered our reset: not an unexpected reboot */
    CHECK_EQ_INT(status_of(1).faults & NADIR_WHEEL_FAULT_REBOOT, 0);
    /* a wheel that never answers at all: failed after 3 heartbeat periods */
    setup(2, NULL, 0);
    rw_node_inject(&bus.node[1], RW_INJ_SILENT, 1);
    t = until_fault(1, NADIR_WHEEL_FAULT_SILENT, 1000);
    CHECK(t >= 299 && t <= 302);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_FAILED);
}

static void test_reboot(void)
{
    nadir_wheel_cmd_t c;
    long t;
    setup(4, NULL, 0);
    run_ms(10);
    c = cmd_all(4, NADIR_WHEEL_MODE_SPEED, 40.0, 1, 0.5);
    drive(&c, 2000);
    rw_node_power_cycle(&bus.node[2], bus.now);
    t = until_fault(2, NADIR_WHEEL_FAULT_REBOOT, 100);
    printf("unexpected reboot detected after %ld ms\n", t);
    CHECK(t >= 0 && t <= 2);
    CHECK_EQ_INT(bus.m.w[2].c.reboots, 1);
    t = until_state(2, NADIR_WHEEL_STATE_OP, 100);
    CHECK(t >= 0 && t <= 3);
    CHECK(has_event(3, NADIR_RW_EV_STATE, NADIR_WHEEL_STATE_BOOT, 0));
    /* tracking again once commanded */
    drive(&c, 1500);
    CHECK_NEAR(status_of(2).speed_rad_s, 40.0, 0.1);
    CHECK_EQ_INT(status_of(2).echo_seq, c.seq);
    t = until_clear(2, NADIR_WHEEL_FAULT_REBOOT, 1100);
    CHECK(t >= 0);
    CHECK(has_event(3, NADIR_RW_EV_CLEAR, 0, NADIR_WHEEL_FAULT_REBOOT));
    /* a reset the master asks for is expected: no REBOOT */
    CHECK_EQ_INT(nadir_rw_master_nmt(&bus.m, 3, NADIR_RWBUS_NMT_RESET_NODE, bus.now), 0);
    run_ms(2);
    CHECK(until_state(2, NADIR_WHEEL_STATE_OP, 100) >= 0);
    CHECK_EQ_INT(status_of(2).faults & NADIR_WHEEL_FAULT_REBOOT, 0);
    CHECK_EQ_INT(bus.m.w[2].c.reboots, 1);
}

static void test_faults(void)
{
    nadir_wheel_cmd_t c;
    long t;
    setup(4, NULL, 0);
    run_ms(10);
    c = cmd_all(4, NADIR_WHEEL_MODE_TORQUE, 3e-3, 1, 0.5);
    auto_cmd = &c;
    run_ms(100);
    /* stuck rotor: the wheel sees torque without motion for 100 ms */
    rw_node_inject(&bus.node[2], RW_INJ_STUCK, 1);
    t = until_fault(2, NADIR_WHEEL_FAULT_STUCK, 400);
    printf("stuck rotor detected after %ld ms\n", t);
    CHECK(t >= 100 && t <= 115);
    CHECK(status_of(2).faults & NADIR_WHEEL_FAULT_EMCY);
    CHECK(has_event(3, NADIR_RW_EV_EMCY, NADIR_RWBUS_EMCY_STUCK, NADIR_RWBUS_WF_STUCK));
    rw_node_inject(&bus.node[2], RW_INJ_STUCK, 0);
    /* over-temperature */
    rw_node_inject(&bus.node[3], RW_INJ_OVERTEMP, 1);
    t = until_fault(3, NADIR_WHEEL_FAULT_OVERTEMP | NADIR_WHEEL_FAULT_EMCY, 300);
    printf("over-temperature detected after %ld ms\n", t);
    CHECK(t >= 0 && t <= 11);
    run_ms(110);
    CHECK_NEAR(status_of(3).temp_C, 95.0, 0.01);
    rw_node_inject(&bus.node[3], RW_INJ_OVERTEMP, 0);
    /* corrupted frames */
    rw_node_inject(&bus.node[1], RW_INJ_CORRUPT, 1);
    t = until_fault(1, NADIR_WHEEL_FAULT_BAD_FRAMES, 300);
    printf("corrupted frames detected after %ld ms\n", t);
    CHECK(t >= 0 && t <= 21);
    run_ms(200);
    CHECK(bus.m.w[1].c.bad_frames >= 8);
    CHECK(bus.m.stats.rejected[NADIR_RWBUS_REJ_DLC] >= 2);
    CHECK(bus.m.stats.rejected[NADIR_RWBUS_REJ_RANGE] >= 2);
    CHECK(bus.m.stats.rejected[NADIR_RWBUS_REJ_RESERVED] >= 2);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_OP); /* still heard */
    rw_node_inject(&bus.node[1], RW_INJ_CORRUPT, 0);
    /* babbling */
    rw_node_inject(&bus.node[0], RW_INJ_BABBLE, 1);
    t = until_fault(0, NADIR_WHEEL_FAULT_BUS, 300);
    printf("babbling node detected after %ld ms\n", t);
    CHECK(t >= 0 && t <= 10);
    CHECK_EQ_INT(status_of(2).faults & NADIR_WHEEL_FAULT_BUS, 0); /* only it */
    rw_node_inject(&bus.node[0], RW_INJ_BABBLE, 0);
    /* everything clears after the hold time */
    CHECK(until_clear(0, 0xFFFFFFFFu, 1300) >= 0);
    CHECK(until_clear(1, 0xFFFFFFFFu, 1300) >= 0);
    CHECK(until_clear(3, 0xFFFFFFFFu, 1300) >= 0);
    CHECK_EQ_INT(bus.to_master.dropped, 0);
}

static void test_tx_fail_and_bus_off(void)
{
    nadir_wheel_cmd_t c;
    setup(2, NULL, 0);
    run_ms(10);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 10.0, 1, 0.5);
    bus.tx_fail = -ENOBUFS;
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), -ENOBUFS);
    CHECK_EQ_INT(bus.m.c.tx_errors, 2);
    CHECK_EQ_INT(bus.m.c.last_tx_error, -ENOBUFS);
    step_ms();
    CHECK(status_of(0).faults & NADIR_WHEEL_FAULT_BUS);
    bus.tx_fail = 0;
    drive(&c, 1200);
    CHECK_EQ_INT(status_of(0).faults & NADIR_WHEEL_FAULT_BUS, 0);
    /* bus-off: nothing sent, every wheel reports the bus */
    nadir_rw_master_bus(&bus.m, NADIR_RW_BUS_OFF, bus.now);
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), -ENETDOWN);
    CHECK(status_of(1).faults & NADIR_WHEEL_FAULT_BUS);
    CHECK(has_event(0, NADIR_RW_EV_BUS, NADIR_RW_BUS_OFF, 0));
    run_ms(50); /* frames soon after the bus-off do not end it */
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), -ENETDOWN);
    nadir_rw_master_bus(&bus.m, NADIR_RW_BUS_RESTARTED, bus.now);
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), 0);
    CHECK(has_event(0, NADIR_RW_EV_BUS, NADIR_RW_BUS_RESTARTED, 0));
    /* a lost "restarted": frames a heartbeat period later end the bus-off */
    nadir_rw_master_bus(&bus.m, NADIR_RW_BUS_OFF, bus.now);
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), -ENETDOWN);
    run_ms(120);
    CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), 0);
    (void)nadir_rw_master_events(&bus.m, (nadir_rw_event_t[NADIR_RW_EVENTS]){{0}},
                                 NADIR_RW_EVENTS);
    /* a flood of error frames makes one event per hold time, not more */
    {
        unsigned k;
        for (k = 0; k < 1000; k++) {
            nadir_rw_master_bus(&bus.m, NADIR_RW_BUS_PASSIVE, bus.now);
        }
        CHECK_EQ_INT(bus.m.ev_count, 1);
    }
    nadir_rw_master_bus(&bus.m, 0, bus.now); /* nothing */
    nadir_rw_master_bus(NULL, NADIR_RW_BUS_OFF, bus.now);
}

static void test_sync_mode(void)
{
    nadir_rw_master_cfg_t cfg;
    nadir_wheel_cmd_t c;
    unsigned before;
    nadir_rw_master_cfg_default(&cfg);
    cfg.use_sync = 1;
    cfg.status_period_ns = 20 * MS; /* statuses come with the 20 ms commands */
    setup(2, &cfg, 1);
    run_ms(5);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 20.0, 1, 0.5);
    {
        unsigned k;
        for (k = 0; k < 2000; k++) {
            if (k % 20u == 0) {
                c.seq++;
                CHECK_EQ_INT(nadir_rw_master_command(&bus.m, &c, bus.now), 0);
            }
            step_ms();
        }
    }
    CHECK_NEAR(status_of(1).speed_rad_s, 20.0, 0.1);
    CHECK_EQ_INT(status_of(1).echo_seq, c.seq);
    CHECK_EQ_INT(status_of(1).faults, 0);
    before = bus.m.stats.accepted[NADIR_RWBUS_STATUS];
    run_ms(62); /* no SYNC: no status; silent after 3 periods */
    CHECK(bus.m.stats.accepted[NADIR_RWBUS_STATUS] - before <= 2u);
    CHECK(status_of(1).faults & NADIR_WHEEL_FAULT_SILENT);
}

static void test_foreign_frames(void)
{
    nadir_can_frame_t f;
    nadir_rwbus_msg_t m;
    setup(2, NULL, 0);
    run_ms(10);
    /* a wheel with node id 3 (not configured) */
    m.kind = NADIR_RWBUS_HEARTBEAT; m.node = 3; m.u.hb.state = NADIR_RWBUS_HB_OP;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    CHECK_EQ_INT(bus.m.c.unconfigured, 1);
    /* another master's command, NMT and SYNC */
    m.kind = NADIR_RWBUS_CMD; m.node = 1; m.u.cmd.mode = 0; m.u.cmd.seq = 0;
    m.u.cmd.setpoint = 0; m.u.cmd.timeout_s = 1;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    m.kind = NADIR_RWBUS_SYNC; m.u.sync.has_counter = 0;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    CHECK_EQ_INT(bus.m.c.foreign, 2);
    CHECK_EQ_INT(bus.m.c.foreign_cmd, 1);
    CHECK_EQ_INT(bus.m.c.foreign_sync, 1);
    /* unknown ids and malformed frames of unconfigured nodes: counted only */
    f.id = 0x5A1; f.dlc = 8; f.flags = 0;
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    f.id = 0x183; f.dlc = 3;
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    f.id = 0x181; f.flags = NADIR_CAN_FLAG_EFF;   /* extended: not its own */
    nadir_rw_master_rx(&bus.m, &f, bus.now);
    CHECK_EQ_INT(bus.m.stats.rejected[NADIR_RWBUS_REJ_UNKNOWN_ID], 1);
    CHECK_EQ_INT(bus.m.stats.rejected[NADIR_RWBUS_REJ_DLC], 1);
    CHECK_EQ_INT(bus.m.stats.rejected[NADIR_RWBUS_REJ_FORMAT], 1);
    step_ms();
    /* the foreign command failed wheel 1; the SYNC is seen on both */
    CHECK_EQ_INT(status_of(0).faults, NADIR_WHEEL_FAULT_FOREIGN | NADIR_WHEEL_FAULT_UNTRUSTED);
    CHECK_EQ_INT(status_of(0).state, NADIR_WHEEL_STATE_FAILED);
    CHECK_EQ_INT(status_of(1).faults, NADIR_WHEEL_FAULT_FOREIGN);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_OP);
    nadir_rw_master_rx(NULL, &f, bus.now);
    nadir_rw_master_rx(&bus.m, NULL, bus.now);
    nadir_rw_master_tick(NULL, bus.now);
}

static void test_errors(void)
{
    nadir_rw_master_t m;
    nadir_rw_master_cfg_t cfg, bad;
    nadir_wheel_cmd_t c;
    nadir_wheel_status_t st[NADIR_MAX_WHEELS];
    nadir_rw_event_t ev[4];
    unsigned k;
    nadir_rw_master_cfg_default(&cfg);
    nadir_rw_master_cfg_default(NULL);
    CHECK_EQ_INT(nadir_rw_master_init(NULL, &cfg, 1, master_tx, &bus, 0), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_init(&m, &cfg, 1, NULL, &bus, 0), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_init(&m, &cfg, 0, master_tx, &bus, 0), -E2BIG);
    CHECK_EQ_INT(nadir_rw_master_init(&m, &cfg, NADIR_MAX_WHEELS + 1, master_tx, &bus, 0),
                 -E2BIG);
#define BADCFG(field, value) do { bad = cfg; bad.field = value; \
        CHECK_EQ_INT(nadir_rw_master_init(&m, &bad, 1, master_tx, &bus, 0), \
                     -EINVAL); } while (0)
    BADCFG(status_period_ns, 0);
    BADCFG(heartbeat_period_ns, 0);
    BADCFG(silent_periods, 0);
    BADCFG(retry_ns, 0);
    BADCFG(babble_window_ns, 0);
    BADCFG(babble_frames, 0);
    BADCFG(max_temp_C, 0.0);
    BADCFG(max_temp_C, 0.0 * HUGE_VAL);
    BADCFG(max_speed_rad_s, -1.0);
    BADCFG(max_speed_rad_s, HUGE_VAL);
#undef BADCFG
    CHECK_EQ_INT(nadir_rw_master_init(&m, &cfg, NADIR_MAX_WHEELS, master_tx, &bus, 0),
                 0);
    /* command */
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 1.0, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(NULL, &c, 0), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_command(&m, NULL, 0), -EINVAL);
    c.n = NADIR_MAX_WHEELS + 1;
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -EINVAL);
    c = cmd_all(2, (nadir_wheel_mode_t)7, 1.0, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -EINVAL);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 0.0 * HUGE_VAL, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -EINVAL);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 1.0, 1, HUGE_VAL);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -EINVAL);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 900.0, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -ERANGE);
    c = cmd_all(2, NADIR_WHEEL_MODE_TORQUE, 0.5, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -ERANGE);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 1.0, 1, 0.0);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -ERANGE);
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 1.0, 1, 70.0);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -ERANGE);
    /* all or nothing: a bad setpoint on wheel 2 sends nothing to wheel 1 */
    m.w[0].st.state = NADIR_WHEEL_STATE_OP;
    c = cmd_all(2, NADIR_WHEEL_MODE_SPEED, 1.0, 1, 0.5);
    c.sp[1].setpoint = 1000.0;
    bus.master_tx = 0;
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), -ERANGE);
    CHECK_EQ_INT(bus.master_tx, 0);
    /* IDLE ignores its setpoint, as wheel_if.h says */
    c = cmd_all(2, NADIR_WHEEL_MODE_IDLE, 5.0, 1, 0.5);
    CHECK_EQ_INT(nadir_rw_master_command(&m, &c, 0), 0);
    CHECK_EQ_INT(bus.master_tx, 1);
    CHECK_EQ_INT(m.w[1].c.cmds_skipped, 1); /* not operational */
    /* status */
    CHECK_EQ_INT(nadir_rw_master_status(NULL, 0, st, 1), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_status(&m, 0, NULL, 1), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_status(&m, 0, st, NADIR_MAX_WHEELS + 1), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_status(&m, 0, NULL, 0), 0);
    /* nmt */
    CHECK_EQ_INT(nadir_rw_master_nmt(NULL, 1, NADIR_RWBUS_NMT_START, 0), -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_nmt(&m, NADIR_MAX_WHEELS + 1, NADIR_RWBUS_NMT_START, 0),
                 -EINVAL);
    CHECK_EQ_INT(nadir_rw_master_nmt(&m, 1, 0x03, 0), -EINVAL);
    bus.tx_fail = -EAGAIN;
    CHECK_EQ_INT(nadir_rw_master_nmt(&m, 1, NADIR_RWBUS_NMT_START, 0), -EAGAIN);
    bus.tx_fail = 0;
    /* events: NULL, and overflow drops the oldest, counted */
    CHECK_EQ_INT(nadir_rw_master_events(NULL, ev, 4), 0);
    CHECK_EQ_INT(nadir_rw_master_events(&m, NULL, 4), 0);
    for (k = 0; k < NADIR_RW_EVENTS + 10u; k++) {
        nadir_rw_master_bus(&m, (k & 1u) ? NADIR_RW_BUS_PASSIVE : NADIR_RW_BUS_NO_ACK,
                            (uint64_t)k);
    }
    CHECK_EQ_INT(m.c.events_lost, 10);
    CHECK_EQ_INT(nadir_rw_master_events(&m, ev, 4), 4);
    CHECK_EQ_INT(ev[0].t_ns, 10);
    CHECK_EQ_INT(ev[3].t_ns, 13);
    /* fault maps */
    CHECK_EQ_INT(nadir_rw_master_map_wheel_faults(0xFF),
                 NADIR_WHEEL_FAULT_OVERSPEED | NADIR_WHEEL_FAULT_OVERTEMP |
                 NADIR_WHEEL_FAULT_STUCK | NADIR_WHEEL_FAULT_OVERCURRENT |
                 NADIR_WHEEL_FAULT_CMD_TIMEOUT | NADIR_WHEEL_FAULT_BAD_FRAMES |
                 NADIR_WHEEL_FAULT_BUS);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x0000), 0);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x4200), NADIR_WHEEL_FAULT_OVERTEMP);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x2300), NADIR_WHEEL_FAULT_OVERCURRENT);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x7121), NADIR_WHEEL_FAULT_STUCK);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x8400), NADIR_WHEEL_FAULT_OVERSPEED);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x8210), NADIR_WHEEL_FAULT_BAD_FRAMES);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x8250), NADIR_WHEEL_FAULT_CMD_TIMEOUT);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x8140), NADIR_WHEEL_FAULT_BUS);
    CHECK_EQ_INT(nadir_rw_master_map_emcy(0x1000), 0);
}

/* ---- plausibility: a master fed frames by hand ---------------------------- */

static nadir_rw_master_t pm;
static unsigned pm_tx, pm_resets;

static int pm_txf(void *ctx, const nadir_can_frame_t *f)
{
    (void)ctx;
    pm_tx++;
    if (f->id == NADIR_RWBUS_ID_NMT && f->data[0] == NADIR_RWBUS_NMT_RESET_COMM) {
        pm_resets++;
    }
    return 0;
}

static void feed(const nadir_rwbus_msg_t *msg, uint64_t t)
{
    nadir_can_frame_t f;
    CHECK_EQ_INT(nadir_rwbus_encode(msg, &f), 0);
    nadir_rw_master_rx(&pm, &f, t);
}

static void feed_hb(uint8_t node, uint8_t state, uint64_t t)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_HEARTBEAT; m.node = node; m.u.hb.state = state;
    feed(&m, t);
}

static void feed_status(uint8_t node, double speed, double current, uint8_t echo,
                        uint8_t mode, uint64_t t)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_STATUS; m.node = node;
    m.u.status.speed_rad_s = speed; m.u.status.current_A = current;
    m.u.status.echo_seq = echo; m.u.status.mode = mode; m.u.status.faults = 0;
    feed(&m, t);
}

static void feed_hk(uint8_t node, double temp, double volt, uint64_t t)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_HK; m.node = node;
    m.u.hk.temp_C = temp; m.u.hk.bus_V = volt; m.u.hk.torque_N_m = 0.0;
    m.u.hk.tx_errors = m.u.hk.rx_errors = 0;
    feed(&m, t);
}

/* a fresh master with wheel 1 adopted at speed0 (IDLE, echo 0) at t */
static void pm_setup(const nadir_rw_master_cfg_t *cfg, double speed0, uint64_t t)
{
    pm_tx = pm_resets = 0;
    CHECK_EQ_INT(nadir_rw_master_init(&pm, cfg, 2, pm_txf, NULL, t), 0);
    feed_hb(1, NADIR_RWBUS_HB_OP, t);
    feed_status(1, speed0, 0.0, 0, NADIR_RWBUS_MODE_IDLE, t);
    CHECK_EQ_INT(pm.w[0].c.implausible, 0);
    CHECK_EQ_INT(pm.w[0].st.state, NADIR_WHEEL_STATE_OP);
}

/* one status; returns 1 if refused (counted, values untouched), 0 if taken;
 * -1 if neither cleanly */
static int status_refused(double speed, double current, uint8_t echo,
                          uint8_t mode, uint64_t t, uint32_t *bits)
{
    nadir_wheel_status_t before = pm.w[0].st;
    uint32_t n0 = pm.w[0].c.implausible;
    nadir_rw_event_t ev[NADIR_RW_EVENTS];
    size_t n, k;
    (void)nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    feed_status(1, speed, current, echo, mode, t);
    *bits = 0;
    n = nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    for (k = 0; k < n; k++) {
        if (ev[k].kind == NADIR_RW_EV_IMPLAUSIBLE && ev[k].node == 1) {
            *bits |= ev[k].faults;
        }
    }
    if (pm.w[0].c.implausible == n0 + 1u) {
        return memcmp(&before, &pm.w[0].st, sizeof before) == 0 && *bits != 0 ? 1 : -1;
    }
    return pm.w[0].c.implausible == n0 && *bits == 0 &&
           fabs(pm.w[0].st.speed_rad_s - speed) <= 0.5e-4 ? 0 : -1;
}

static int hk_refused(double temp, double volt, uint64_t t, uint32_t *bits)
{
    nadir_wheel_status_t before = pm.w[0].st;
    uint32_t n0 = pm.w[0].c.implausible;
    nadir_rw_event_t ev[NADIR_RW_EVENTS];
    size_t n, k;
    (void)nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    feed_hk(1, temp, volt, t);
    *bits = 0;
    n = nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    for (k = 0; k < n; k++) {
        if (ev[k].kind == NADIR_RW_EV_IMPLAUSIBLE && ev[k].node == 1) {
            *bits |= ev[k].faults;
        }
    }
    if (pm.w[0].c.implausible == n0 + 1u) {
        return memcmp(&before, &pm.w[0].st, sizeof before) == 0 && *bits != 0 ? 1 : -1;
    }
    return pm.w[0].c.implausible == n0 && *bits == 0 &&
           fabs(pm.w[0].st.bus_V - volt) < 1e-3 ? 0 : -1;
}

static void test_plausible_speed(void)
{
    nadir_rw_master_cfg_t cfg;
    uint64_t t = 1000 * MS;
    unsigned wrong = 0, refused = 0, taken = 0, k;
    uint32_t bits;
    /* speed limit alone: a rotor that could reach anything in no time */
    nadir_rw_master_cfg_default(&cfg);
    cfg.sheet[0].max_torque_N_m = 1e3;
    cfg.sheet[0].inertia_kg_m2 = 1e-4;
    for (k = 0; k <= 400; k++) {
        /* -800 .. 800 in 4 rad/s steps, and each side of the 750 bound */
        double v = -800.0 + 4.0 * k;
        double probe[3];
        unsigned j;
        probe[0] = v;
        probe[1] = (k & 1u ? -1.0 : 1.0) * (750.0 + 1e-4 * (double)(k % 5u + 1u));
        probe[2] = (k & 1u ? -1.0 : 1.0) * (750.0 - 1e-4 * (double)(k % 5u));
        for (j = 0; j < 3; j++) {
            int want = fabs(probe[j]) > 750.0, got;
            pm_setup(&cfg, 0.0, t);
            got = status_refused(probe[j], 0.0, 0, NADIR_RWBUS_MODE_IDLE, t + 10 * MS,
                                 &bits);
            if (got != want || (want && bits != NADIR_WHEEL_FAULT_IMPL_SPEED) ||
                (want && pm.w[0].untrusted != 1)) {
                wrong++;
            }
            if (got == 1) refused++; else if (got == 0) taken++;
        }
    }
    printf("speed limit (600 rad/s, +25 %%): %u refused, %u taken, %u wrong\n",
           refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK(refused > 100 && taken > 100);

    /* the rate: |dOmega| <= 2 * tau_max / J * (dt + 50 ms) + 2e-4 */
    nadir_rw_master_cfg_default(&cfg);     /* 5 mN m, 1e-4 kg m^2: 50 rad/s^2 */
    wrong = refused = taken = 0;
    {
        static const double dts[] = {0.0, 1e-3, 1e-2, 0.1, 1.0};
        unsigned d, sgn, side;
        for (d = 0; d < sizeof dts / sizeof dts[0]; d++) {
            for (sgn = 0; sgn < 2; sgn++) {
                for (side = 0; side < 2; side++) {
                    double lim = 2.0 * 50.0 * (dts[d] + 0.05) + 2e-4;
                    double dv = (side ? 1.0 + 1e-3 : 1.0 - 1e-3) * lim;
                    double v = 100.0 + (sgn ? -dv : dv);
                    int got;
                    pm_setup(&cfg, 100.0, t);
                    got = status_refused(v, 0.0, 0, NADIR_RWBUS_MODE_IDLE,
                                         t + (uint64_t)(dts[d] * 1e9), &bits);
                    if (got != (int)side ||
                        (side && bits != NADIR_WHEEL_FAULT_IMPL_ACCEL)) {
                        printf("  rate: dt %.3f dv %.4f: got %d bits 0x%x\n",
                               dts[d], dv, got, (unsigned)bits);
                        wrong++;
                    }
                    if (got == 1) refused++; else if (got == 0) taken++;
                }
            }
        }
    }
    /* a caller's clock that goes back: the same time (5 rad/s allowed) */
    pm_setup(&cfg, 100.0, 5000 * MS);
    CHECK_EQ_INT(status_refused(104.9, 0.0, 0, 0, 4000 * MS, &bits), 0);
    CHECK_EQ_INT(status_refused(110.0, 0.0, 0, 0, 3000 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_IMPL_ACCEL);
    printf("speed rate (2 x 50 rad/s^2 x (dt + 50 ms)): %u refused, %u taken, %u wrong\n",
           refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK_EQ_INT(refused, 10);
    CHECK_EQ_INT(taken, 10);

    /* the reported case: a 628 rad/s wheel (1.5e-5 kg m^2, 2 mN m) at
     * 100 rad/s, then +800 and -800 rad/s 1 ms apart */
    nadir_rw_master_cfg_default(&cfg);
    cfg.sheet[0].max_speed_rad_s = 628.0;
    cfg.sheet[0].inertia_kg_m2 = 1.5e-5;
    cfg.sheet[0].max_torque_N_m = 2e-3;
    pm_setup(&cfg, 100.0, t);
    CHECK_EQ_INT(status_refused(800.0, 0.0, 0, 0, t + 10 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL);
    CHECK_EQ_INT(status_refused(-800.0, 0.0, 0, 0, t + 11 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL);
    /* a rate alone, within the speed limit: 100 -> 120 rad/s in 10 ms
     * (a real one gains at most 2 x 133 x 0.06 = 16 rad/s) */
    CHECK_EQ_INT(status_refused(120.0, 0.0, 0, 0, t + 12 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_IMPL_ACCEL);
    CHECK_EQ_INT(status_refused(110.0, 0.0, 0, 0, t + 13 * MS, &bits), 0);
    CHECK_NEAR(pm.w[0].st.speed_rad_s, 110.0, 1e-4);
    {
        nadir_wheel_status_t st[2];
        CHECK_EQ_INT(nadir_rw_master_status(&pm, t + 13 * MS, st, 2), 0);
        CHECK_EQ_INT(st[0].state, NADIR_WHEEL_STATE_FAILED);
        CHECK((st[0].faults & (NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL |
                               NADIR_WHEEL_FAULT_UNTRUSTED)) ==
              (NADIR_WHEEL_FAULT_IMPL_SPEED | NADIR_WHEEL_FAULT_IMPL_ACCEL |
               NADIR_WHEEL_FAULT_UNTRUSTED));
        CHECK_EQ_INT(st[1].faults, 0);
    }
    /* no command goes to a wheel that is not trusted */
    {
        nadir_wheel_cmd_t c = cmd_all(1, NADIR_WHEEL_MODE_SPEED, 10.0, 1, 0.5);
        unsigned tx0 = pm_tx;
        CHECK_EQ_INT(nadir_rw_master_command(&pm, &c, t + 14 * MS), 0);
        CHECK_EQ_INT(pm_tx, tx0);
        CHECK_EQ_INT(pm.w[0].c.cmds_skipped, 1);
    }
}

static void test_plausible_current_hk(void)
{
    nadir_rw_master_cfg_t cfg;
    uint64_t t = 1000 * MS;
    unsigned wrong = 0, refused = 0, taken = 0, k;
    uint32_t bits;
    nadir_rw_master_cfg_default(&cfg);   /* 1 A, 10..45 V, -60..150 degC */
    for (k = 0; k <= 200; k++) {
        /* -20 .. 20 A in 0.2 A steps, and each side of +-1 A */
        double probe[3];
        unsigned j;
        probe[0] = -20.0 + 0.2 * k;
        probe[1] = (k & 1u ? -1.0 : 1.0) * (1.0 + 0.001 * (double)(k % 7u + 1u));
        probe[2] = (k & 1u ? -1.0 : 1.0) * (1.0 - 0.001 * (double)(k % 7u));
        for (j = 0; j < 3; j++) {
            int want = fabs(probe[j]) > 1.0 + 1e-9, got;
            pm_setup(&cfg, 0.0, t);
            got = status_refused(0.0, probe[j], 0, 0, t + 10 * MS, &bits);
            if (got != want || (want && bits != NADIR_WHEEL_FAULT_IMPL_CURRENT)) {
                wrong++;
            }
            if (got == 1) refused++; else if (got == 0) taken++;
        }
    }
    printf("current (1 A): %u refused, %u taken, %u wrong\n", refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK(refused > 100 && taken > 100);
    /* bus voltage: 0 .. 60 V (the field's range) in 0.25 V steps and the
     * bounds; temperature -100 .. 200 degC in 1.5 degC steps and the bounds */
    wrong = refused = taken = 0;
    for (k = 0; k <= 240; k++) {
        double probe[5];
        unsigned j;
        probe[0] = 0.25 * k;
        probe[1] = 10.0 - 0.001 * (double)(k % 9u + 1u);
        probe[2] = 10.0 + 0.001 * (double)(k % 9u);
        probe[3] = 45.0 + 0.001 * (double)(k % 9u + 1u);
        probe[4] = 45.0 - 0.001 * (double)(k % 9u);
        for (j = 0; j < 5; j++) {
            int want = probe[j] < 10.0 || probe[j] > 45.0, got;
            pm_setup(&cfg, 0.0, t);
            got = hk_refused(20.0, probe[j], t + 10 * MS, &bits);
            if (got != want || (want && bits != NADIR_WHEEL_FAULT_IMPL_VOLTAGE)) {
                wrong++;
            }
            if (got == 1) refused++; else if (got == 0) taken++;
        }
    }
    for (k = 0; k <= 200; k++) {
        double probe[5];
        unsigned j;
        probe[0] = -100.0 + 1.5 * k;
        probe[1] = -60.0 - 0.01 * (double)(k % 9u + 1u);
        probe[2] = -60.0 + 0.01 * (double)(k % 9u);
        probe[3] = 150.0 + 0.01 * (double)(k % 9u + 1u);
        probe[4] = 150.0 - 0.01 * (double)(k % 9u);
        for (j = 0; j < 5; j++) {
            int want = probe[j] < -60.0 || probe[j] > 150.0, got;
            pm_setup(&cfg, 0.0, t);
            got = hk_refused(probe[j], 28.0, t + 10 * MS, &bits);
            if (got != want || (want && bits != NADIR_WHEEL_FAULT_IMPL_TEMP)) {
                wrong++;
            }
            if (got == 1) refused++; else if (got == 0) taken++;
        }
    }
    printf("bus voltage (10..45 V) and temperature (-60..150 degC): %u refused, "
           "%u taken, %u wrong\n", refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK(refused > 400 && taken > 400);
    /* 0 V and 20 A, the reported cases */
    pm_setup(&cfg, 0.0, t);
    CHECK_EQ_INT(hk_refused(20.0, 0.0, t + 10 * MS, &bits), 1);
    CHECK_EQ_INT(status_refused(0.0, 20.0, 0, 0, t + 20 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_IMPL_CURRENT);
}

/* what the master sent decides which echoes and modes are possible */
static void test_plausible_mode_echo(void)
{
    nadir_rw_master_cfg_t cfg;
    uint64_t t = 1000 * MS;
    unsigned wrong = 0, refused = 0, taken = 0, e, cm, rm;
    uint32_t bits;
    nadir_rw_master_cfg_default(&cfg);
    /* modes: after a command of mode cm, a status echoing it in mode rm is
     * possible only for rm = cm or IDLE */
    for (cm = 0; cm < 4; cm++) {
        for (rm = 0; rm < 4; rm++) {
            nadir_wheel_cmd_t c = cmd_all(1, (nadir_wheel_mode_t)cm,
                                          cm == 1 ? 10.0 : cm == 2 ? 1e-3 : 0.0, 7, 0.5);
            int want = !(rm == cm || rm == 0), got;
            pm_setup(&cfg, 0.0, t);
            CHECK_EQ_INT(nadir_rw_master_command(&pm, &c, t + MS), 0);
            got = status_refused(0.0, 0.0, 7, (uint8_t)rm, t + 2 * MS, &bits);
            if (got != want || (want && bits != NADIR_WHEEL_FAULT_MODE)) {
                wrong++;
            }
            if (got == 1) refused++; else if (got == 0) taken++;
        }
    }
    printf("mode echo (4 commanded x 4 reported): %u refused, %u taken, %u wrong\n",
           refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK_EQ_INT(refused, 9);
    /* echoes: 40 commands sent (seq 1..40), the last 32 remembered: every
     * 8-bit echo, possible only for 9..40 (and the adopted 0 has left) */
    wrong = refused = taken = 0;
    pm_setup(&cfg, 0.0, t);
    {
        nadir_wheel_cmd_t c = cmd_all(1, NADIR_WHEEL_MODE_TORQUE, 1e-3, 0, 0.5);
        unsigned k;
        for (k = 1; k <= 40; k++) {
            c.seq = k;
            CHECK_EQ_INT(nadir_rw_master_command(&pm, &c, t + k * MS), 0);
        }
    }
    for (e = 0; e < 256; e++) {
        int want = !(e >= 9 && e <= 40), got;
        got = status_refused(0.0, 0.0, (uint8_t)e, NADIR_RWBUS_MODE_TORQUE,
                             t + (100 + e) * MS, &bits);
        if (got != want || (want && bits != NADIR_WHEEL_FAULT_ECHO)) {
            wrong++;
        }
        if (got == 1) refused++; else if (got == 0) taken++;
    }
    printf("sequence echo (every 8-bit value, 32 commands remembered): %u refused, "
           "%u taken, %u wrong\n", refused, taken, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK_EQ_INT(taken, 32);
    /* a wheel that booted under our eyes applies no command until sent one */
    pm_setup(&cfg, 0.0, t);
    feed_hb(1, NADIR_RWBUS_HB_BOOTUP, t + MS);
    CHECK_EQ_INT(status_refused(0.0, 0.0, 0, NADIR_RWBUS_MODE_BRAKE, t + 2 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_MODE);
    /* an adopted wheel: its echo and mode are the origin; the next echo it
     * gives must be of something sent */
    pm_tx = 0;
    CHECK_EQ_INT(nadir_rw_master_init(&pm, &cfg, 2, pm_txf, NULL, t), 0);
    feed_hb(1, NADIR_RWBUS_HB_OP, t);
    CHECK_EQ_INT(status_refused(50.0, 0.1, 77, NADIR_RWBUS_MODE_SPEED, t, &bits), 0);
    CHECK_EQ_INT(status_refused(50.0, 0.1, 77, NADIR_RWBUS_MODE_SPEED, t + 10 * MS, &bits), 0);
    CHECK_EQ_INT(status_refused(50.0, 0.1, 78, NADIR_RWBUS_MODE_SPEED, t + 20 * MS, &bits), 1);
    CHECK_EQ_INT(bits, NADIR_WHEEL_FAULT_ECHO);
}

/* another master on the bus: its commands, NMT and SYNC */
static void test_foreign_master(void)
{
    nadir_rw_master_cfg_t cfg;
    nadir_rwbus_msg_t m;
    nadir_can_frame_t f;
    nadir_rw_event_t ev[NADIR_RW_EVENTS];
    nadir_wheel_status_t st[2];
    uint64_t t = 1000 * MS;
    size_t n, k, nev = 0;
    unsigned j;
    nadir_rw_master_cfg_default(&cfg);
    pm_setup(&cfg, 0.0, t);
    feed_hb(2, NADIR_RWBUS_HB_PREOP, t);  /* heard, no status owed */
    (void)nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    /* a flood of 3000: valid and malformed commands to wheel 1, NMT to
     * wheel 2 and to all, SYNC with and without a counter */
    for (j = 0; j < 3000; j++) {
        switch (j % 6u) {
        case 0:
            m.kind = NADIR_RWBUS_CMD; m.node = 1; m.u.cmd.mode = NADIR_RWBUS_MODE_BRAKE;
            m.u.cmd.seq = (uint8_t)j; m.u.cmd.setpoint = 0.0; m.u.cmd.timeout_s = 1.0;
            CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
            break;
        case 1:
            memset(&f, 0, sizeof f); f.id = 0x201; f.dlc = (uint8_t)(j % 8u); /* malformed */
            break;
        case 2:
            m.kind = NADIR_RWBUS_NMT; m.node = 0; m.u.nmt.cs = NADIR_RWBUS_NMT_STOP;
            m.u.nmt.target = 2;
            CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
            break;
        case 3:
            memset(&f, 0, sizeof f); f.id = 0x000; f.dlc = 8; f.data[0] = 0xFF; /* malformed */
            break;
        case 4:
            m.kind = NADIR_RWBUS_SYNC; m.node = 0; m.u.sync.has_counter = (uint8_t)(j & 1u);
            m.u.sync.counter = 5;
            CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
            break;
        default:
            memset(&f, 0, sizeof f); f.id = 0x209; f.dlc = 8; /* a node we lack */
            break;
        }
        nadir_rw_master_rx(&pm, &f, t + j * 50000u); /* 20 000 frames/s */
    }
    printf("foreign master frames: %u counted (%u commands, %u NMT, %u SYNC), "
           "wheel 1 %u, wheel 2 %u\n", pm.c.foreign, pm.c.foreign_cmd,
           pm.c.foreign_nmt, pm.c.foreign_sync, pm.w[0].c.foreign, pm.w[1].c.foreign);
    CHECK_EQ_INT(pm.c.foreign, 3000);
    CHECK_EQ_INT(pm.c.foreign_cmd, 1500);
    CHECK_EQ_INT(pm.c.foreign_nmt, 1000);
    CHECK_EQ_INT(pm.c.foreign_sync, 500);
    CHECK_EQ_INT(pm.w[0].c.foreign, 1000 + 500 + 500); /* cmd, NMT to all, SYNC */
    CHECK_EQ_INT(pm.w[1].c.foreign, 500 + 500 + 500);
    CHECK_EQ_INT(pm_tx, 0);            /* nothing answered */
    n = nadir_rw_master_events(&pm, ev, NADIR_RW_EVENTS);
    for (k = 0; k < n; k++) {
        if (ev[k].kind == NADIR_RW_EV_FOREIGN) nev++;
    }
    CHECK_EQ_INT(nev, 1);              /* one per hold time (1 s) */
    nadir_rw_master_tick(&pm, t + 151 * MS);
    CHECK_EQ_INT(nadir_rw_master_status(&pm, t + 151 * MS, st, 2), 0);
    CHECK_EQ_INT(st[0].state, NADIR_WHEEL_STATE_FAILED);   /* commanded by another */
    CHECK(st[0].faults & NADIR_WHEEL_FAULT_FOREIGN);
    CHECK(st[0].faults & NADIR_WHEEL_FAULT_UNTRUSTED);
    CHECK(st[1].faults & NADIR_WHEEL_FAULT_FOREIGN);       /* NMT: seen, not failed */
    CHECK_EQ_INT(st[1].faults & NADIR_WHEEL_FAULT_UNTRUSTED, 0);
    CHECK_EQ_INT(pm.stats.rejected[NADIR_RWBUS_REJ_DLC] > 0, 1);
}

/* the recovery procedure, against emulated wheels, and spoofed node ids */
static void test_recovery(void)
{
    nadir_wheel_cmd_t c;
    nadir_rwbus_msg_t m;
    nadir_can_frame_t f;
    long t;
    unsigned r0, k;
    setup(4, NULL, 0);
    run_ms(10);
    c = cmd_all(4, NADIR_WHEEL_MODE_SPEED, 30.0, 1, 0.5);
    drive(&c, 1500);
    auto_cmd = &c;
    /* a lie with wheel 2's id: 0 V */
    m.kind = NADIR_RWBUS_HK; m.node = 2; m.u.hk.temp_C = 20.0; m.u.hk.bus_V = 0.0;
    m.u.hk.torque_N_m = 0.0; m.u.hk.tx_errors = m.u.hk.rx_errors = 0;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    r0 = bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM];
    push(&bus.to_master, &f);
    t = until_fault(1, NADIR_WHEEL_FAULT_IMPL_VOLTAGE | NADIR_WHEEL_FAULT_UNTRUSTED, 100);
    printf("0 V housekeeping on wheel 2: detected after %ld ms\n", t);
    CHECK(t >= 0 && t <= 1);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_FAILED);
    CHECK(status_of(1).bus_V > 27.0);        /* the lie was not taken */
    /* the procedure: reset, boot-up, start, 10 statuses, 2 heartbeats */
    t = until_state(1, NADIR_WHEEL_STATE_OP, 1000);
    printf("  recovered through reset + boot-up + 10 statuses + 2 heartbeats "
           "after %ld ms\n", t);
    CHECK(t >= 100 && t <= 210);
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], r0 + 1u);
    CHECK_EQ_INT(bus.m.w[1].c.recoveries, 1);
    CHECK_EQ_INT(status_of(1).faults & NADIR_WHEEL_FAULT_UNTRUSTED, 0);
    CHECK_EQ_INT(status_of(1).faults & NADIR_WHEEL_FAULT_REBOOT, 0);
    drive(&c, 3000);
    CHECK_NEAR(status_of(1).speed_rad_s, 30.0, 0.1);  /* commanded again */
    CHECK(until_clear(1, 0xFFFFFFFFu, 1300) >= 0);

    /* a lie during the recovery starts it again */
    push(&bus.to_master, &f);
    run_ms(3);
    CHECK_EQ_INT(bus.m.w[1].phase, 2);
    push(&bus.to_master, &f);
    run_ms(50);
    CHECK_EQ_INT(status_of(1).state, NADIR_WHEEL_STATE_FAILED);
    CHECK(until_state(1, NADIR_WHEEL_STATE_OP, 1000) >= 0);
    CHECK_EQ_INT(bus.m.w[1].c.recoveries, 3 - 1);

    /* a short silence (a stalled transmitter, 100 ms): no reset, its next
     * 10 statuses must continue what it said before */
    r0 = bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM];
    rw_node_inject(&bus.node[0], RW_INJ_SILENT, 1);
    CHECK(until_state(0, NADIR_WHEEL_STATE_FAILED, 100) >= 0);
    run_ms(70);
    rw_node_inject(&bus.node[0], RW_INJ_SILENT, 0);
    t = until_state(0, NADIR_WHEEL_STATE_OP, 1000);
    printf("short silence of wheel 1: trusted again %ld ms after it spoke again "
           "(10 statuses), no reset\n", t);
    CHECK(t >= 90 && t <= 110);
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], r0);
    CHECK_EQ_INT(bus.m.w[0].c.recoveries, 1);
    /* ... but a status that does not continue it (a node taking the id
     * with another speed) means the full procedure */
    rw_node_inject(&bus.node[0], RW_INJ_SILENT, 1);
    CHECK(until_state(0, NADIR_WHEEL_STATE_FAILED, 100) >= 0);
    {
        nadir_rwbus_msg_t sm;
        sm.kind = NADIR_RWBUS_STATUS; sm.node = 1;
        sm.u.status.speed_rad_s = status_of(0).speed_rad_s + 40.0;
        sm.u.status.current_A = 0.0; sm.u.status.echo_seq = (uint8_t)c.seq;
        sm.u.status.mode = NADIR_RWBUS_MODE_SPEED; sm.u.status.faults = 0;
        CHECK_EQ_INT(nadir_rwbus_encode(&sm, &f), 0);
        push(&bus.to_master, &f);
    }
    run_ms(5);
    CHECK(status_of(0).faults & NADIR_WHEEL_FAULT_IMPL_ACCEL);
    CHECK_EQ_INT(bus.m.w[0].full, 1);
    rw_node_inject(&bus.node[0], RW_INJ_SILENT, 0);
    t = until_state(0, NADIR_WHEEL_STATE_OP, 1500);
    CHECK(t >= 0);
    CHECK_EQ_INT(bus.nmt_sent[NADIR_RWBUS_NMT_RESET_COMM], r0 + 1u);
    CHECK_EQ_INT(bus.m.w[0].c.recoveries, 2);

    /* a node taking the id of a failed (silent) wheel: boot-up and
     * heartbeats alone never clear FAILED */
    rw_node_inject(&bus.node[2], RW_INJ_SILENT, 1);
    CHECK(until_fault(2, NADIR_WHEEL_FAULT_SILENT, 100) >= 0);
    for (k = 0; k < 2000; k++) {
        if (k % 100u == 0) {
            m.kind = NADIR_RWBUS_HEARTBEAT; m.node = 3;
            m.u.hb.state = k == 0 ? NADIR_RWBUS_HB_BOOTUP : NADIR_RWBUS_HB_OP;
            CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
            push(&bus.to_master, &f);
        }
        step_ms();
        if (status_of(2).state != NADIR_WHEEL_STATE_FAILED) break;
    }
    printf("spoofed boot-up + heartbeats on failed wheel 3: still FAILED after "
           "%u ms, %u resets sent to it\n", k, bus.m.w[2].c.resets);
    CHECK_EQ_INT(k, 2000);
    CHECK(status_of(2).faults & NADIR_WHEEL_FAULT_UNTRUSTED);
    CHECK(bus.m.w[2].c.resets >= 2u);
    CHECK_EQ_INT(bus.m.w[2].c.recoveries, 0);
    /* the real wheel back: through the procedure */
    rw_node_inject(&bus.node[2], RW_INJ_SILENT, 0);
    t = until_state(2, NADIR_WHEEL_STATE_OP, 1500);
    CHECK(t >= 0);
    CHECK_EQ_INT(bus.m.w[2].c.recoveries, 1);
    auto_cmd = NULL;
}

/* settings the master refuses, leaving it unchanged */
static void test_sheet_errors(void)
{
    nadir_rw_master_cfg_t cfg, bad;
    nadir_rw_master_t m, before;
    unsigned k, refused = 0, wrong = 0;
    static const double junk[] = {0.0, -1.0, 1e300, -1e300, 0.0 * HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    nadir_rw_master_cfg_default(&cfg);
    memset(&m, 0x5A, sizeof m);
    before = m;
#define SHEETBAD(stmt) do { bad = cfg; stmt; \
        if (nadir_rw_master_init(&m, &bad, NADIR_MAX_WHEELS, master_tx, &bus, 0) != -EINVAL || \
            memcmp(&m, &before, sizeof m) != 0) wrong++; else refused++; } while (0)
    for (k = 0; k < sizeof junk / sizeof junk[0]; k++) {
        unsigned w = k % NADIR_MAX_WHEELS;
        double v = junk[k];
        SHEETBAD(bad.sheet[w].max_speed_rad_s = v);
        SHEETBAD(bad.sheet[w].max_torque_N_m = v);
        SHEETBAD(bad.sheet[w].inertia_kg_m2 = v);
        SHEETBAD(bad.sheet[w].max_current_A = v);
        if (!(v >= 0.0 && v < 45.0)) SHEETBAD(bad.sheet[w].min_bus_V = v);
        if (!(v > 10.0 && v <= 1e4)) SHEETBAD(bad.sheet[w].max_bus_V = v);
        if (!(v >= -273.15 && v < 150.0)) SHEETBAD(bad.sheet[w].min_temp_C = v);
        if (!(v > -60.0 && v <= 1e4)) SHEETBAD(bad.sheet[w].max_temp_C = v);
        if (!(v >= 0.0 && v <= 10.0)) SHEETBAD(bad.speed_margin = v);
        if (!(v >= 0.0 && v <= 10.0)) SHEETBAD(bad.overspeed_margin = v);
        if (!(v >= 1.0 && v <= 100.0)) SHEETBAD(bad.accel_margin = v);
    }
    SHEETBAD(bad.sheet[3].min_bus_V = 50.0);           /* empty range */
    SHEETBAD(bad.sheet[3].min_temp_C = 150.0);
    SHEETBAD(bad.jitter_ns = 1000000001ULL);
    SHEETBAD(bad.recover_statuses = 0);
    SHEETBAD(bad.recover_statuses = 1001);
    SHEETBAD(bad.recover_heartbeats = 0);
    SHEETBAD(bad.recover_heartbeats = UINT32_MAX);
#undef SHEETBAD
    printf("data-sheet settings refused: %u (all leaving the master unchanged), "
           "%u wrong\n", refused, wrong);
    CHECK_EQ_INT(wrong, 0);
    CHECK(refused > 60u);
    /* a sheet beyond the configured wheels is not looked at */
    bad = cfg;
    bad.sheet[2].inertia_kg_m2 = 0.0 * HUGE_VAL;
    CHECK_EQ_INT(nadir_rw_master_init(&m, &bad, 2, master_tx, &bus, 0), 0);
}

/* the emulated wheel's physics alone */
static void test_wheel_model(void)
{
    rw_node_cfg_t nc;
    rw_node_t n;
    nadir_can_frame_t f;
    nadir_rwbus_msg_t m;
    uint64_t t = 0;
    unsigned k;
    rw_node_cfg_default(&nc);
    CHECK_EQ_INT(rw_node_init(&n, &nc, 0, 0), -1);
    CHECK_EQ_INT(rw_node_init(&n, &nc, NADIR_MAX_WHEELS + 1, 0), -1);
    nc.inertia_kg_m2 = 0.0;
    CHECK_EQ_INT(rw_node_init(&n, &nc, 1, 0), -1);
    rw_node_cfg_default(&nc);
    CHECK_EQ_INT(rw_node_init(&n, &nc, 1, 0), 0);
    rw_node_step(&n, t, node_tx, &bus);                           /* boot-up */
    rw_node_rx(&n, &(nadir_can_frame_t){0, 2, 0, {0x01, 0}}, t); /* start */
    CHECK_EQ_INT(n.nmt, NADIR_RWBUS_HB_OP);
    /* below Coulomb friction the rotor stays at rest */
    m.kind = NADIR_RWBUS_CMD; m.node = 1; m.u.cmd.mode = NADIR_RWBUS_MODE_TORQUE;
    m.u.cmd.seq = 1; m.u.cmd.setpoint = 0.9e-4; m.u.cmd.timeout_s = 60.0;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    rw_node_rx(&n, &f, t);
    for (k = 0; k < 1000; k++) {
        t += MS;
        rw_node_step(&n, t, node_tx, &bus);
    }
    bus.to_master.n = 0;
    CHECK_NEAR(n.omega_rad_s, 0.0, 0.0);
    /* current loop: first order, 63 % after one time constant */
    m.u.cmd.setpoint = 4e-3;
    CHECK_EQ_INT(nadir_rwbus_encode(&m, &f), 0);
    rw_node_rx(&n, &f, t);
    {
        double i0 = n.current_A;
        t += MS;
        rw_node_step(&n, t, node_tx, &bus);
        CHECK_NEAR((n.current_A - i0) / (0.4 - i0), 1.0 - exp(-1.0), 1e-12);
    }
    /* speed limit: the torque is withheld at 600 rad/s */
    for (k = 0; k < 200; k++) {
        rw_node_rx(&n, &f, t); /* keep the command fresh */
        t += 1000 * MS;
        rw_node_step(&n, t, node_tx, &bus);
        bus.to_master.n = 0;
    }
    CHECK(n.omega_rad_s <= 600.05); /* one current-loop lag past it */
    CHECK(n.omega_rad_s > 599.0);
    CHECK_EQ_INT(n.faults & NADIR_RWBUS_WF_OVERSPEED, 0);
    /* a malformed command is rejected and reported */
    f.data[0] = 0x09;
    rw_node_rx(&n, &f, t);
    CHECK(n.faults & NADIR_RWBUS_WF_CMD_REJECTED);
    CHECK_EQ_INT(n.rx_rejected, 1);
    /* a long stall of the caller is integrated at most 1 s, and counted */
    t += 5000 * MS;
    rw_node_step(&n, t, node_tx, &bus);
    bus.to_master.n = 0;
    CHECK_EQ_INT(n.skipped_steps, 1);
    CHECK(rw_node_fault_from_name("babble") == RW_INJ_BABBLE);
    CHECK(rw_node_fault_from_name("nothing") == 0);
    CHECK(rw_node_fault_from_name(NULL) == 0);
}

int main(void)
{
    test_bringup();
    test_adopt_running();
    test_preop_start();
    test_speed_torque();
    test_cmd_timeout();
    test_silent();
    test_reboot();
    test_faults();
    test_tx_fail_and_bus_off();
    test_sync_mode();
    test_foreign_frames();
    test_errors();
    test_plausible_speed();
    test_plausible_current_hk();
    test_plausible_mode_echo();
    test_foreign_master();
    test_recovery();
    test_sheet_errors();
    test_wheel_model();
    return HARNESS_DONE();
}
