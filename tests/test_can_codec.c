/*
 * test_can_codec.c - the wheel-bus codec (src/rwbus/rwbus.c): byte layouts,
 * round trips at every field edge, every rejection path, the counters, and
 * a property test: any frame the decoder accepts re-encodes to the same
 * bytes.
 */
#include <errno.h>
#include <stdint.h>
#include <string.h>

#include "harness.h"
#include "rwbus.h"

static nadir_can_frame_t frame(uint32_t id, uint8_t dlc, const uint8_t *d)
{
    nadir_can_frame_t f;
    memset(&f, 0, sizeof f);
    f.id = id;
    f.dlc = dlc;
    if (d != NULL) {
        memcpy(f.data, d, dlc > 8 ? 8 : dlc);
    }
    return f;
}

static int same_payload(const nadir_can_frame_t *a, const nadir_can_frame_t *b)
{
    return a->id == b->id && a->dlc == b->dlc && a->flags == b->flags &&
           memcmp(a->data, b->data, a->dlc) == 0;
}

/* decode must reject f with reason want; stats counts it */
static void expect_reject(nadir_can_frame_t f, nadir_rwbus_reject_t want,
                          int line)
{
    nadir_rwbus_stats_t s;
    nadir_rwbus_msg_t m, keep;
    nadir_rwbus_reject_t why = NADIR_RWBUS_N_REJ;
    int st;
    memset(&s, 0, sizeof s);
    memset(&m, 0x5A, sizeof m);
    keep = m;
    st = nadir_rwbus_decode(&f, &m, &why, &s);
    if (why != want || s.rejected[want] != 1 ||
        st != (want == NADIR_RWBUS_REJ_RANGE ? -ERANGE : -EINVAL) ||
        memcmp(&m, &keep, sizeof m) != 0) {
        printf("     line %d: id 0x%03X dlc %u: got %s (%d), want %s\n", line,
               (unsigned)f.id, f.dlc, nadir_rwbus_reject_str(why), (int)st,
               nadir_rwbus_reject_str(want));
        CHECK(0);
    } else {
        CHECK(1);
    }
}
#define REJECT(f, why) expect_reject((f), (why), __LINE__)

static nadir_rwbus_msg_t msg_status(uint8_t node, double w, double i,
                                    uint8_t seq, uint8_t mode, uint8_t faults)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_STATUS;
    m.node = node;
    m.u.status.speed_rad_s = w;
    m.u.status.current_A = i;
    m.u.status.echo_seq = seq;
    m.u.status.mode = mode;
    m.u.status.faults = faults;
    return m;
}

static nadir_rwbus_msg_t msg_cmd(uint8_t node, uint8_t mode, uint8_t seq,
                                 double sp, double to)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_CMD;
    m.node = node;
    m.u.cmd.mode = mode;
    m.u.cmd.seq = seq;
    m.u.cmd.setpoint = sp;
    m.u.cmd.timeout_s = to;
    return m;
}

static nadir_rwbus_msg_t msg_hk(uint8_t node, double t, double v, double tq,
                                uint8_t tec, uint8_t rec)
{
    nadir_rwbus_msg_t m;
    m.kind = NADIR_RWBUS_HK;
    m.node = node;
    m.u.hk.temp_C = t;
    m.u.hk.bus_V = v;
    m.u.hk.torque_N_m = tq;
    m.u.hk.tx_errors = tec;
    m.u.hk.rx_errors = rec;
    return m;
}

/* encode, check bytes if given, decode, compare */
static int round_trip(const nadir_rwbus_msg_t *m, nadir_rwbus_msg_t *back,
                      nadir_can_frame_t *f)
{
    nadir_rwbus_stats_t s;
    memset(&s, 0, sizeof s);
    if (nadir_rwbus_encode(m, f) != 0) return 0;
    if (nadir_rwbus_decode(f, back, NULL, &s) != 0) return 0;
    return back->kind == m->kind && back->node == m->node &&
           s.accepted[m->kind] == 1;
}

static void test_layouts(void)
{
    nadir_rwbus_msg_t m, b;
    nadir_can_frame_t f;
    /* status: speed int24 1e-4, current int16 1 mA, seq, mode, faults */
    m = msg_status(3, 1.0, -0.5, 0xAB, 2, 0x84);
    CHECK(round_trip(&m, &b, &f));
    {
        const uint8_t want[8] = {0x10, 0x27, 0x00, 0x0C, 0xFE, 0xAB, 0x02, 0x84};
        CHECK_EQ_INT(f.id, 0x183);
        CHECK_EQ_INT(f.dlc, 8);
        CHECK(memcmp(f.data, want, 8) == 0);
    }
    CHECK_NEAR(b.u.status.speed_rad_s, 1.0, 0.0);
    CHECK_NEAR(b.u.status.current_A, -0.5, 0.0);
    CHECK_EQ_INT(b.u.status.echo_seq, 0xAB);
    CHECK_EQ_INT(b.u.status.mode, 2);
    CHECK_EQ_INT(b.u.status.faults, 0x84);
    /* command: mode, seq, setpoint int32, timeout uint16 ms */
    m = msg_cmd(1, NADIR_RWBUS_MODE_TORQUE, 7, -0.001, 0.25);
    CHECK(round_trip(&m, &b, &f));
    {
        const uint8_t want[8] = {0x02, 0x07, 0xC0, 0xBD, 0xF0, 0xFF, 0xFA, 0x00};
        CHECK_EQ_INT(f.id, 0x201);
        CHECK(memcmp(f.data, want, 8) == 0);
    }
    CHECK_NEAR(b.u.cmd.setpoint, -0.001, 0.0);
    CHECK_NEAR(b.u.cmd.timeout_s, 0.25, 0.0);
    m = msg_cmd(8, NADIR_RWBUS_MODE_SPEED, 255, 123.4567, 65.535);
    CHECK(round_trip(&m, &b, &f));
    {
        const uint8_t want[8] = {0x01, 0xFF, 0x87, 0xD6, 0x12, 0x00, 0xFF, 0xFF};
        CHECK_EQ_INT(f.id, 0x208);
        CHECK(memcmp(f.data, want, 8) == 0);
    }
    CHECK_NEAR(b.u.cmd.setpoint, 123.4567, 0.0);
    /* housekeeping: temp int16 0.01 C, volt uint16 mV, torque int16 1e-5 */
    m = msg_hk(2, 25.5, 28.0, 0.00123, 5, 250);
    CHECK(round_trip(&m, &b, &f));
    {
        const uint8_t want[8] = {0xF6, 0x09, 0x60, 0x6D, 0x7B, 0x00, 0x05, 0xFA};
        CHECK_EQ_INT(f.id, 0x282);
        CHECK(memcmp(f.data, want, 8) == 0);
    }
    CHECK_NEAR(b.u.hk.temp_C, 25.5, 0.0);
    CHECK_NEAR(b.u.hk.bus_V, 28.0, 0.0);
    CHECK_NEAR(b.u.hk.torque_N_m, 0.00123, 0.0);
    CHECK_EQ_INT(b.u.hk.tx_errors, 5);
    CHECK_EQ_INT(b.u.hk.rx_errors, 250);
    /* heartbeat, EMCY, NMT, SYNC */
    m.kind = NADIR_RWBUS_HEARTBEAT; m.node = 4; m.u.hb.state = NADIR_RWBUS_HB_PREOP;
    CHECK(round_trip(&m, &b, &f));
    CHECK(f.id == 0x704 && f.dlc == 1 && f.data[0] == 0x7F);
    m.kind = NADIR_RWBUS_EMCY; m.node = 5; m.u.emcy.code = NADIR_RWBUS_EMCY_STUCK;
    m.u.emcy.error_register = 0x21; m.u.emcy.faults = NADIR_RWBUS_WF_STUCK;
    CHECK(round_trip(&m, &b, &f));
    {
        const uint8_t want[8] = {0x21, 0x71, 0x21, 0x04, 0, 0, 0, 0};
        CHECK(f.id == 0x085 && f.dlc == 8 && memcmp(f.data, want, 8) == 0);
    }
    CHECK(b.u.emcy.code == 0x7121 && b.u.emcy.error_register == 0x21 &&
          b.u.emcy.faults == 0x04);
    m.kind = NADIR_RWBUS_NMT; m.node = 0; m.u.nmt.cs = NADIR_RWBUS_NMT_RESET_NODE;
    m.u.nmt.target = 6;
    CHECK(round_trip(&m, &b, &f));
    CHECK(f.id == 0x000 && f.dlc == 2 && f.data[0] == 0x81 && f.data[1] == 6);
    CHECK(b.u.nmt.cs == 0x81 && b.u.nmt.target == 6);
    m.kind = NADIR_RWBUS_SYNC; m.u.sync.has_counter = 0; m.u.sync.counter = 0;
    CHECK(round_trip(&m, &b, &f));
    CHECK(f.id == 0x080 && f.dlc == 0 && b.u.sync.has_counter == 0);
    m.u.sync.has_counter = 1; m.u.sync.counter = 240;
    CHECK(round_trip(&m, &b, &f));
    CHECK(f.dlc == 1 && b.u.sync.counter == 240);
}

/* every field at its edges and one count past them */
static void test_edges(void)
{
    nadir_rwbus_msg_t m, b;
    nadir_can_frame_t f;
    const double speeds[] = {-800.0, -799.9999, -1e-4, 0.0, 1e-4, 799.9999, 800.0};
    const double currents[] = {-20.0, -0.001, 0.0, 0.001, 20.0};
    const double torques_cmd[] = {-0.3, -1e-9, 0.0, 1e-9, 0.3};
    const double timeouts[] = {0.001, 0.002, 1.0, 65.534, 65.535};
    const double temps[] = {-100.0, -0.01, 0.0, 0.01, 200.0};
    const double volts[] = {0.0, 0.001, 59.999, 60.0};
    const double torques_hk[] = {-0.3, -1e-5, 0.0, 1e-5, 0.3};
    size_t i;
    unsigned v, node;
    for (i = 0; i < sizeof speeds / sizeof speeds[0]; i++) {
        m = msg_status(1, speeds[i], 0.0, 0, 0, 0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.status.speed_rad_s, speeds[i], 0.0);
        m = msg_cmd(1, NADIR_RWBUS_MODE_SPEED, 0, speeds[i], 1.0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.cmd.setpoint, speeds[i], 0.0);
    }
    for (i = 0; i < sizeof currents / sizeof currents[0]; i++) {
        m = msg_status(1, 0.0, currents[i], 0, 0, 0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.status.current_A, currents[i], 0.0);
    }
    for (i = 0; i < sizeof torques_cmd / sizeof torques_cmd[0]; i++) {
        m = msg_cmd(1, NADIR_RWBUS_MODE_TORQUE, 0, torques_cmd[i], 1.0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.cmd.setpoint, torques_cmd[i], 0.0);
    }
    for (i = 0; i < sizeof timeouts / sizeof timeouts[0]; i++) {
        m = msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0.0, timeouts[i]);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.cmd.timeout_s, timeouts[i], 0.0);
    }
    for (i = 0; i < sizeof temps / sizeof temps[0]; i++) {
        m = msg_hk(1, temps[i], 28.0, 0.0, 0, 0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.hk.temp_C, temps[i], 0.0);
    }
    for (i = 0; i < sizeof volts / sizeof volts[0]; i++) {
        m = msg_hk(1, 20.0, volts[i], 0.0, 0, 0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.hk.bus_V, volts[i], 0.0);
    }
    for (i = 0; i < sizeof torques_hk / sizeof torques_hk[0]; i++) {
        m = msg_hk(1, 20.0, 28.0, torques_hk[i], 0, 0);
        CHECK(round_trip(&m, &b, &f));
        CHECK_NEAR(b.u.hk.torque_N_m, torques_hk[i], 0.0);
    }
    /* 8-bit fields: every value */
    for (v = 0; v < 256u; v++) {
        int ok = 1;
        m = msg_status(2, 0.0, 0.0, (uint8_t)v, 0, (uint8_t)v);
        ok &= round_trip(&m, &b, &f) && b.u.status.echo_seq == v &&
              b.u.status.faults == v;
        m = msg_cmd(2, 0, (uint8_t)v, 0.0, 1.0);
        ok &= round_trip(&m, &b, &f) && b.u.cmd.seq == v;
        m = msg_hk(2, 0.0, 0.0, 0.0, (uint8_t)v, (uint8_t)(255u - v));
        ok &= round_trip(&m, &b, &f) && b.u.hk.tx_errors == v &&
              b.u.hk.rx_errors == 255u - v;
        if (!ok) printf("     8-bit value %u\n", v);
        CHECK(ok);
    }
    /* every mode, every node */
    for (v = 0; v <= 3u; v++) {
        m = msg_status(1, 0.0, 0.0, 0, (uint8_t)v, 0);
        CHECK(round_trip(&m, &b, &f) && b.u.status.mode == v);
    }
    for (node = 1; node <= NADIR_MAX_WHEELS; node++) {
        m = msg_status((uint8_t)node, 0.0, 0.0, 0, 0, 0);
        CHECK(round_trip(&m, &b, &f) && f.id == 0x180u + node && b.node == node);
    }
    /* rounding to the nearest count, ties away from zero (0.125 degC is
     * exactly 12.5 counts) */
    m = msg_hk(1, 0.125, 28.0, 0.0, 0, 0);
    CHECK(round_trip(&m, &b, &f));
    CHECK_NEAR(b.u.hk.temp_C, 0.13, 0.0);
    m = msg_hk(1, -0.125, 28.0, 0.0, 0, 0);
    CHECK(round_trip(&m, &b, &f));
    CHECK_NEAR(b.u.hk.temp_C, -0.13, 0.0);
    m = msg_hk(1, 0.1249, 28.0, 0.0, 0, 0);
    CHECK(round_trip(&m, &b, &f));
    CHECK_NEAR(b.u.hk.temp_C, 0.12, 0.0);
    m = msg_status(1, 800.00004, 0.0, 0, 0, 0);   /* rounds to the edge */
    CHECK(round_trip(&m, &b, &f));
    CHECK_NEAR(b.u.status.speed_rad_s, 800.0, 0.0);
}

static void test_encode_errors(void)
{
    nadir_rwbus_msg_t m;
    nadir_can_frame_t f, keep;
    const double inf = HUGE_VAL, nan_ = 0.0 * HUGE_VAL;
    memset(&f, 0x77, sizeof f);
    keep = f;
#define ENC_FAILS(msg, want) do { nadir_rwbus_msg_t mm_ = (msg); \
        CHECK_EQ_INT(nadir_rwbus_encode(&mm_, &f), (want)); \
        CHECK(memcmp(&f, &keep, sizeof f) == 0); } while (0)
    m = msg_status(1, 0, 0, 0, 0, 0);
    CHECK_EQ_INT(nadir_rwbus_encode(NULL, &f), -EINVAL);
    CHECK_EQ_INT(nadir_rwbus_encode(&m, NULL), -EINVAL);
    ENC_FAILS(msg_status(0, 0, 0, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_status(NADIR_MAX_WHEELS + 1, 0, 0, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_status(1, 800.00005, 0, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_status(1, -800.00005, 0, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_status(1, 1e30, 0, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_status(1, nan_, 0, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_status(1, inf, 0, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_status(1, 0, 20.0005, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_status(1, 0, -20.0005, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_status(1, 0, -inf, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_status(1, 0, 0, 0, 4, 0), -ERANGE);
    ENC_FAILS(msg_cmd(1, 4, 0, 0, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_SPEED, 0, 800.00005, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_SPEED, 0, nan_, 1.0), -EINVAL);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_TORQUE, 0, 0.3000005, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_TORQUE, 0, -0.3000005, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 1e-9, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_BRAKE, 0, -1.0, 1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0, 0.0004), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0, 0.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0, 65.5355), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0, -1.0), -ERANGE);
    ENC_FAILS(msg_cmd(1, NADIR_RWBUS_MODE_IDLE, 0, 0, inf), -EINVAL);
    ENC_FAILS(msg_hk(1, -100.005, 28, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, 200.005, 28, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, nan_, 28, 0, 0, 0), -EINVAL);
    ENC_FAILS(msg_hk(1, 20, -0.0006, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, 20, 60.0005, 0, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, 20, 28, 0.300005, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, 20, 28, -0.300005, 0, 0), -ERANGE);
    ENC_FAILS(msg_hk(1, 20, 28, inf, 0, 0), -EINVAL);
    m.kind = NADIR_RWBUS_HEARTBEAT; m.node = 1; m.u.hb.state = 0x01;
    ENC_FAILS(m, -ERANGE);
    m.u.hb.state = NADIR_RWBUS_HB_OP; m.node = 0;
    ENC_FAILS(m, -EINVAL);
    m.kind = NADIR_RWBUS_EMCY; m.node = 0;
    ENC_FAILS(m, -EINVAL);
    m.kind = NADIR_RWBUS_NMT; m.u.nmt.cs = 0x03; m.u.nmt.target = 0;
    ENC_FAILS(m, -ERANGE);
    m.u.nmt.cs = NADIR_RWBUS_NMT_START; m.u.nmt.target = 128;
    ENC_FAILS(m, -ERANGE);
    m.kind = NADIR_RWBUS_SYNC; m.u.sync.has_counter = 1; m.u.sync.counter = 0;
    ENC_FAILS(m, -ERANGE);
    m.u.sync.counter = 241;
    ENC_FAILS(m, -ERANGE);
    m.kind = NADIR_RWBUS_N_KINDS;
    ENC_FAILS(m, -EINVAL);
#undef ENC_FAILS
}

static void test_decode_rejects(void)
{
    const uint8_t ok_status[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    const uint8_t ok_cmd[8] = {0, 0, 0, 0, 0, 0, 0x64, 0};
    uint8_t d[8];
    nadir_can_frame_t f;
    nadir_rwbus_msg_t m;
    unsigned dlc, id;
    /* NULL */
    f = frame(0x181, 8, ok_status);
    CHECK_EQ_INT(nadir_rwbus_decode(NULL, &m, NULL, NULL), -EINVAL);
    CHECK_EQ_INT(nadir_rwbus_decode(&f, NULL, NULL, NULL), -EINVAL);
    /* FORMAT */
    f = frame(0x181, 8, ok_status); f.flags = NADIR_CAN_FLAG_EFF;
    REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    f.flags = NADIR_CAN_FLAG_RTR; REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    f.flags = NADIR_CAN_FLAG_ERR; REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    f = frame(0x181, 9, ok_status); REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    f = frame(0x181, 15, ok_status); REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    f = frame(0x800, 8, ok_status); REJECT(f, NADIR_RWBUS_REJ_FORMAT);
    /* UNKNOWN_ID: other CANopen function codes and the gaps */
    {
        const uint32_t ids[] = {0x001, 0x07F, 0x100, 0x101, 0x300, 0x301,
                                0x381, 0x401, 0x481, 0x501, 0x581, 0x601,
                                0x681, 0x781, 0x7FF};
        size_t i;
        for (i = 0; i < sizeof ids / sizeof ids[0]; i++) {
            REJECT(frame(ids[i], 8, ok_status), NADIR_RWBUS_REJ_UNKNOWN_ID);
        }
    }
    /* NODE: node 0 (but 0x080 is SYNC), above NADIR_MAX_WHEELS, 127 */
    REJECT(frame(0x180, 8, ok_status), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x200, 8, ok_cmd), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x280, 8, ok_status), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x700, 1, ok_status), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x180 + NADIR_MAX_WHEELS + 1, 8, ok_status), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x0FF, 8, ok_status), NADIR_RWBUS_REJ_NODE);
    REJECT(frame(0x77F, 1, ok_status), NADIR_RWBUS_REJ_NODE);
    /* DLC: every wrong length of every message */
    for (dlc = 0; dlc <= 8u; dlc++) {
        if (dlc != 8u) {
            REJECT(frame(0x181, (uint8_t)dlc, ok_status), NADIR_RWBUS_REJ_DLC);
            REJECT(frame(0x201, (uint8_t)dlc, ok_cmd), NADIR_RWBUS_REJ_DLC);
            REJECT(frame(0x281, (uint8_t)dlc, ok_status), NADIR_RWBUS_REJ_DLC);
            REJECT(frame(0x081, (uint8_t)dlc, ok_status), NADIR_RWBUS_REJ_DLC);
        }
        if (dlc != 1u) {
            REJECT(frame(0x701, (uint8_t)dlc, ok_status), NADIR_RWBUS_REJ_DLC);
        }
        if (dlc != 2u) {
            d[0] = 1; d[1] = 0;
            REJECT(frame(0x000, (uint8_t)dlc, d), NADIR_RWBUS_REJ_DLC);
        }
        if (dlc > 1u) {
            d[0] = 1;
            REJECT(frame(0x080, (uint8_t)dlc, d), NADIR_RWBUS_REJ_DLC);
        }
    }
    /* RANGE: status */
    memset(d, 0, 8); d[0] = 0x01; d[1] = 0x12; d[2] = 0x7A;   /* 8000001 */
    REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[0] = 0xFF; d[1] = 0xED; d[2] = 0x85;   /* -8000001 */
    REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[0] = 0x00; d[1] = 0x12; d[2] = 0x7A;   /* 8000000 ok */
    f = frame(0x181, 8, d);
    CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, NULL), 0);
    CHECK_NEAR(m.u.status.speed_rad_s, 800.0, 0.0);
    memset(d, 0, 8); d[3] = 0x21; d[4] = 0x4E;                 /* 20001 mA */
    REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[3] = 0xDF; d[4] = 0xB1;                 /* -20001 mA */
    REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RANGE);
    for (id = 4; id < 16; id++) {                              /* mode 4..15 */
        memset(d, 0, 8); d[6] = (uint8_t)id;
        REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RANGE);
    }
    /* RANGE: command */
    memcpy(d, ok_cmd, 8); d[0] = 4;
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);
    memcpy(d, ok_cmd, 8); d[6] = 0; d[7] = 0;                  /* timeout 0 */
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);
    memcpy(d, ok_cmd, 8); d[0] = 1; d[2] = 0x01; d[3] = 0x12; d[4] = 0x7A;
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);         /* 800.0001 rad/s */
    memcpy(d, ok_cmd, 8); d[0] = 2; d[2] = 0x01; d[3] = 0xA3; d[4] = 0xE1; d[5] = 0x11;
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);         /* 0.300000001 N m */
    memcpy(d, ok_cmd, 8); d[0] = 2; d[2] = 0xFF; d[3] = 0x5C; d[4] = 0x1E; d[5] = 0xEE;
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);         /* -0.300000001 N m */
    memcpy(d, ok_cmd, 8); d[0] = 0; d[2] = 1;                  /* idle, sp != 0 */
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);
    memcpy(d, ok_cmd, 8); d[0] = 3; d[5] = 0x80;               /* brake, sp != 0 */
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RANGE);
    /* RANGE: housekeeping */
    memset(d, 0, 8); d[0] = 0x21; d[1] = 0x4E;                 /* 200.01 C */
    REJECT(frame(0x281, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[0] = 0xEF; d[1] = 0xD8;                 /* -100.01 C */
    REJECT(frame(0x281, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[2] = 0x61; d[3] = 0xEA;                 /* 60.001 V */
    REJECT(frame(0x281, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[4] = 0x31; d[5] = 0x75;                 /* 0.30001 N m */
    REJECT(frame(0x281, 8, d), NADIR_RWBUS_REJ_RANGE);
    memset(d, 0, 8); d[4] = 0xCF; d[5] = 0x8A;                 /* -0.30001 N m */
    REJECT(frame(0x281, 8, d), NADIR_RWBUS_REJ_RANGE);
    /* RANGE: heartbeat states, NMT commands and targets, SYNC counter */
    for (id = 0; id < 256u; id++) {
        int valid = id == 0x00 || id == 0x04 || id == 0x05 || id == 0x7F;
        d[0] = (uint8_t)id;
        f = frame(0x701, 1, d);
        if (valid) {
            CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, NULL), 0);
        } else {
            REJECT(f, NADIR_RWBUS_REJ_RANGE);
        }
        valid = id == 0x01 || id == 0x02 || id == 0x80 || id == 0x81 || id == 0x82;
        d[1] = 0;
        f = frame(0x000, 2, d);
        if (valid) {
            CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, NULL), 0);
        } else {
            REJECT(f, NADIR_RWBUS_REJ_RANGE);
        }
        f = frame(0x080, 1, d);
        if (id >= 1 && id <= 240) {
            CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, NULL), 0);
        } else {
            REJECT(f, NADIR_RWBUS_REJ_RANGE);
        }
    }
    d[0] = 1; d[1] = 128;
    REJECT(frame(0x000, 2, d), NADIR_RWBUS_REJ_RANGE);
    d[1] = 127;
    f = frame(0x000, 2, d);
    CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, NULL), 0);
    /* RESERVED */
    memset(d, 0, 8); d[6] = 0x10;
    REJECT(frame(0x181, 8, d), NADIR_RWBUS_REJ_RESERVED);
    memcpy(d, ok_cmd, 8); d[0] = 0x81;
    REJECT(frame(0x201, 8, d), NADIR_RWBUS_REJ_RESERVED);
    for (id = 4; id < 8; id++) {
        memset(d, 0, 8); d[id] = 0x01;
        REJECT(frame(0x081, 8, d), NADIR_RWBUS_REJ_RESERVED);
    }
}

static void test_stats(void)
{
    nadir_rwbus_stats_t s;
    nadir_rwbus_msg_t m;
    nadir_can_frame_t f = frame(0x181, 8, NULL);
    nadir_rwbus_reject_t why = NADIR_RWBUS_N_REJ;
    int i;
    memset(&s, 0, sizeof s);
    for (i = 0; i < 3; i++) {
        CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, &why, &s), 0);
    }
    CHECK_EQ_INT(why, NADIR_RWBUS_N_REJ); /* untouched on success */
    CHECK_EQ_INT(s.accepted[NADIR_RWBUS_STATUS], 3);
    f.dlc = 2;
    CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, &s), -EINVAL);
    CHECK_EQ_INT(s.rejected[NADIR_RWBUS_REJ_DLC], 1);
    /* counters saturate */
    s.rejected[NADIR_RWBUS_REJ_DLC] = UINT32_MAX;
    s.accepted[NADIR_RWBUS_STATUS] = UINT32_MAX;
    CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, &s), -EINVAL);
    f.dlc = 8;
    CHECK_EQ_INT(nadir_rwbus_decode(&f, &m, NULL, &s), 0);
    CHECK(s.rejected[NADIR_RWBUS_REJ_DLC] == UINT32_MAX);
    CHECK(s.accepted[NADIR_RWBUS_STATUS] == UINT32_MAX);
    /* names */
    CHECK(strcmp(nadir_rwbus_kind_str(NADIR_RWBUS_HK), "hk") == 0);
    CHECK(strcmp(nadir_rwbus_kind_str(NADIR_RWBUS_N_KINDS), "?") == 0);
    CHECK(strcmp(nadir_rwbus_reject_str(NADIR_RWBUS_REJ_RESERVED), "reserved") == 0);
    CHECK(strcmp(nadir_rwbus_reject_str(NADIR_RWBUS_N_REJ), "?") == 0);
}

/* xorshift64: deterministic pseudo-random frames */
static uint64_t rng = 0x9E3779B97F4A7C15ULL;
static uint64_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng;
}

static void test_property(void)
{
    static const uint32_t bases[] = {0x000, 0x080, 0x180, 0x200, 0x280, 0x700};
    unsigned long accepted = 0, bad = 0, i;
    for (i = 0; i < 200000ul; i++) {
        nadir_can_frame_t f, g;
        nadir_rwbus_msg_t m;
        uint64_t r = next(), r2 = next();
        unsigned k;
        f.id = bases[r % 6u] + (uint32_t)((r >> 8) % 12u);
        f.dlc = (uint8_t)((r >> 16) % 4u == 0 ? (r >> 20) % 9u
                                              : (f.id >= 0x700 ? 1 : 8));
        f.flags = 0;
        for (k = 0; k < 8u; k++) {
            f.data[k] = (uint8_t)(r2 >> (8u * k));
        }
        if ((r >> 24) % 3u == 0) { /* make small fields plausible */
            f.data[0] &= 0x03; f.data[6] &= 0x03; f.data[2] &= 0x0F;
        }
        if (nadir_rwbus_decode(&f, &m, NULL, NULL) == 0) {
            accepted++;
            if (nadir_rwbus_encode(&m, &g) != 0 || !same_payload(&f, &g)) {
                bad++;
            }
        }
    }
    printf("property: %lu of 200000 random frames accepted, %lu re-encoded "
           "differently\n", accepted, bad);
    CHECK(accepted > 10000ul);
    CHECK_EQ_INT(bad, 0);
}

static void test_bits(void)
{
    CHECK_EQ_INT(nadir_rwbus_frame_bits_max(0), 55);
    CHECK_EQ_INT(nadir_rwbus_frame_bits_max(1), 65);
    CHECK_EQ_INT(nadir_rwbus_frame_bits_max(2), 75);
    CHECK_EQ_INT(nadir_rwbus_frame_bits_max(8), 135);  /* Davis et al. 2007 */
    CHECK_EQ_INT(nadir_rwbus_frame_bits_max(9), 0);
}

int main(void)
{
    test_layouts();
    test_edges();
    test_encode_errors();
    test_decode_rejects();
    test_stats();
    test_property();
    test_bits();
    return HARNESS_DONE();
}
