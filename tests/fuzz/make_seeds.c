/*
 * make_seeds.c - writes the binary seeds of the CAN and LCM fuzzers into
 * tests/fuzz/corpus/can/ and tests/fuzz/corpus/lcm_cmd/ (the text seeds of
 * the scenario and gfc fuzzers are plain files there).  Built and run by
 * `make fuzz-seeds`; its output is committed.
 *
 * CAN: one record (fuzz_can.c layout) per message kind, encoded with the
 * codec itself, and one record of all of them in a row.  LCM: valid wheel
 * commands (torque, speed, idle), encoded with lcm-gen's encoder.
 */
#include <stdio.h>
#include <string.h>

#include "bridge.h"
#include "nadir_wheel_command_t.h"
#include "rwbus.h"

static int put(const char *dir, const char *name, const void *p, size_t n)
{
    char path[512];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "wb");
    if (f == NULL || fwrite(p, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "make_seeds: cannot write %s\n", path);
        return -1;
    }
    return 0;
}

static size_t record(const nadir_can_frame_t *f, unsigned char *r)
{
    r[0] = (unsigned char)(f->id & 0xff);
    r[1] = (unsigned char)(f->id >> 8 & 0xff);
    r[2] = (unsigned char)(f->id >> 16 & 0xff);
    r[3] = (unsigned char)(f->id >> 24 & 0xff);
    r[4] = f->dlc;
    r[5] = f->flags;
    memcpy(r + 6, f->data, 8);
    r[14] = 10;   /* 10 ms later */
    r[15] = 0;
    return 16;
}

static int can_seeds(const char *dir)
{
    nadir_rwbus_msg_t m[8];
    unsigned char all[16 * 8], one[16];
    size_t n = 0, i;
    char name[32];
    memset(m, 0, sizeof m);
    m[0].kind = NADIR_RWBUS_NMT;
    m[0].u.nmt.cs = NADIR_RWBUS_NMT_START;
    m[1].kind = NADIR_RWBUS_SYNC;
    m[1].u.sync.has_counter = 1;
    m[1].u.sync.counter = 7;
    m[2].kind = NADIR_RWBUS_HEARTBEAT;
    m[2].node = 1;
    m[2].u.hb.state = NADIR_RWBUS_HB_OP;
    m[3].kind = NADIR_RWBUS_STATUS;
    m[3].node = 2;
    m[3].u.status.speed_rad_s = 123.4567;
    m[3].u.status.current_A = -0.25;
    m[3].u.status.mode = NADIR_RWBUS_MODE_TORQUE;
    m[3].u.status.echo_seq = 9;
    m[4].kind = NADIR_RWBUS_CMD;
    m[4].node = 3;
    m[4].u.cmd.mode = NADIR_RWBUS_MODE_TORQUE;
    m[4].u.cmd.seq = 10;
    m[4].u.cmd.setpoint = 1.5e-3;
    m[4].u.cmd.timeout_s = 0.5;
    m[5].kind = NADIR_RWBUS_HK;
    m[5].node = 4;
    m[5].u.hk.temp_C = 31.5;
    m[5].u.hk.bus_V = 28.0;
    m[5].u.hk.torque_N_m = -1e-3;
    m[6].kind = NADIR_RWBUS_EMCY;
    m[6].node = 1;
    m[6].u.emcy.code = NADIR_RWBUS_EMCY_OVERSPEED;
    m[6].u.emcy.faults = NADIR_RWBUS_WF_OVERSPEED;
    m[7].kind = NADIR_RWBUS_HEARTBEAT;
    m[7].node = 2;
    m[7].u.hb.state = NADIR_RWBUS_HB_BOOTUP;
    for (i = 0; i < 8; i++) {
        nadir_can_frame_t f;
        if (nadir_rwbus_encode(&m[i], &f) != 0) {
            fprintf(stderr, "make_seeds: message %zu does not encode\n", i);
            return -1;
        }
        record(&f, one);
        memcpy(all + n, one, 16);
        n += 16;
        snprintf(name, sizeof name, "%s.bin", nadir_rwbus_kind_str(m[i].kind));
        if (i < 7 && put(dir, name, one, 16) != 0) {
            return -1;
        }
    }
    return put(dir, "sequence.bin", all, n);
}

static int lcm_seeds(const char *dir)
{
    static const int8_t modes[3] = {NADIR_WHEEL_COMMAND_T_MODE_TORQUE,
                                    NADIR_WHEEL_COMMAND_T_MODE_SPEED,
                                    NADIR_WHEEL_COMMAND_T_MODE_IDLE};
    static const char *const names[3] = {"torque.bin", "speed.bin", "idle.bin"};
    unsigned char buf[4096];
    int k, i, len;
    for (k = 0; k < 3; k++) {
        nadir_wheel_command_t m;
        memset(&m, 0, sizeof m);
        m.utime = 1000000;
        m.seq = 6 + k;
        m.state_seq = 3;
        m.n_wheels = 4;
        m.timeout_s = 0.5;
        m.session = 0x5eed + k;   /* the fuzzer signs what it decodes */
        m.key_id = 1;
        for (i = 0; i < 4; i++) {
            m.mode[i] = modes[k];
            m.setpoint[i] = (k == 0) ? 1e-3 * (i - 1.5) : (k == 1) ? 100.0 * i : 0.0;
        }
        len = nadir_wheel_command_t_encode(buf, 0, (int)sizeof buf, &m);
        if (len <= 0 || put(dir, names[k], buf, (size_t)len) != 0) {
            return -1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: make_seeds CAN_DIR LCM_DIR\n");
        return 2;
    }
    return (can_seeds(argv[1]) == 0 && lcm_seeds(argv[2]) == 0) ? 0 : 1;
}
