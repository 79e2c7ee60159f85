/*
 * nadir-rwbus - ground tool for the reaction-wheel bus.
 *
 *   nadir-rwbus decode [FILE]        candump -L log -> decoded frames
 *   nadir-rwbus dbc                  print the bus's DBC (src/can/nadir_rw.dbc)
 *   nadir-rwbus sample               every message at its field edges, as a
 *                                    candump -L log
 *   nadir-rwbus load [options]       worst-case bus load
 *   nadir-rwbus master IFACE [opts]  run the flight driver against wheels
 *
 * decode prints one line per frame, "LINE (TIME) MESSAGE Signal=value ...",
 * the time as the log gives it, enum values as Name(value), with
 * the DBC's message and signal names and physical values, so that a decoder
 * working from the DBC (cantools) can be compared with this codec line by
 * line; rejected frames print "LINE (TIME) REJECT reason" and a summary goes to
 * stderr.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "can_wheels.h"
#include "nadir/version.h"
#include "rwbus.h"

/* ---- decode ------------------------------------------------------------ */

static int hexval(int c)
{
    if (c >= '0' && c <= '9') {
        return c - '0';
    }
    if (c >= 'a' && c <= 'f') {
        return c - 'a' + 10;
    }
    if (c >= 'A' && c <= 'F') {
        return c - 'A' + 10;
    }
    return -1;    /* not a hexadecimal digit */
}

/* "(t) iface ID#DATA" -> frame; returns 0, or -1 if it is not a classic
 * CAN line (CAN FD "##" lines are skipped, counted as not ours) */
static int parse_candump(const char *line, nadir_can_frame_t *f)
{
    const char *p = strchr(line, ')'), *hash;
    unsigned long id;
    size_t idlen;
    char *end;
    if (p == NULL) {
        return -EINVAL;
    }
    p++;
    while (*p == ' ') p++;
    while (*p != ' ' && *p != '\0') p++; /* interface */
    while (*p == ' ') p++;
    hash = strchr(p, '#');
    if (hash == NULL || hash[1] == '#') {
        return -EINVAL;
    }
    idlen = (size_t)(hash - p);
    id = strtoul(p, &end, 16);
    if (end != hash || idlen == 0) {
        return -EINVAL;
    }
    memset(f, 0, sizeof *f);
    if (idlen == 8) {
        if (id & 0x20000000ul) {
            f->flags |= NADIR_CAN_FLAG_ERR;
        } else {
            f->flags |= NADIR_CAN_FLAG_EFF;
        }
        f->id = (uint32_t)(id & 0x1FFFFFFFul);
    } else {
        f->id = (uint32_t)id;
    }
    p = hash + 1;
    if (*p == 'R' || *p == 'r') {
        f->flags |= NADIR_CAN_FLAG_RTR;
        return 0;
    }
    while (hexval(p[0]) >= 0 && hexval(p[1]) >= 0 && f->dlc < 8) {
        f->data[f->dlc++] = (uint8_t)(hexval(p[0]) * 16 + hexval(p[1]));
        p += 2;
        if (*p == '.') {
            p++;
        }
    }
    if (hexval(p[0]) >= 0) {
        f->dlc = 9; /* more than 8 bytes: malformed */
    }
    return 0;
}

/* "Name(value)" for a value the DBC's VAL_ table names, else "value" */
static void print_enum(const char *sig, unsigned v, const unsigned *vals,
                       const char *const *names, size_t n)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (vals[i] == v) {
            printf(" %s=%s(%u)", sig, names[i], v);
            return;
        }
    }
    printf(" %s=%u", sig, v);
}

/* the VAL_ tables of cmd_dbc() */
static const unsigned k_nmt_cs[] = {1, 2, 128, 129, 130};
static const char *const k_nmt_cs_names[] = {"Start", "Stop", "PreOperational", "ResetNode",
                                             "ResetCommunication"};
static const unsigned k_mode[] = {0, 1, 2, 3};
static const char *const k_mode_names[] = {"Idle", "Speed", "Torque", "Brake"};
static const unsigned k_nmt_state[] = {0, 4, 5, 127};
static const char *const k_nmt_state_names[] = {"BootUp", "Stopped", "Operational",
                                                "PreOperational"};
static const unsigned k_emcy[] = {0, 8960, 12544, 16896, 28961, 33824, 33296, 33360, 33792};
static const char *const k_emcy_names[] = {"ErrorReset", "Current", "Voltage", "Temperature",
                                           "MotorBlocked", "CanPassive", "PdoLength",
                                           "RpdoTimeout", "Overspeed"};
#define N_OF(a) (sizeof (a) / sizeof (a)[0])

static void print_msg(unsigned long line, const char *ts, const nadir_rwbus_msg_t *m)
{
    static const char *const fault_names[8] = {
        "FaultOverspeed", "FaultOvertemp", "FaultStuck", "FaultOvercurrent",
        "FaultCmdTimeout", "FaultCmdRejected", "FaultBusPassive",
        "FaultUndervolt"};
    unsigned b;
    printf("%lu %s ", line, ts);
    switch (m->kind) {
    case NADIR_RWBUS_NMT:
        printf("NMT");
        print_enum("Command", m->u.nmt.cs, k_nmt_cs, k_nmt_cs_names, N_OF(k_nmt_cs));
        printf(" TargetNode=%u\n", m->u.nmt.target);
        break;
    case NADIR_RWBUS_SYNC:
        if (m->u.sync.has_counter) {
            printf("SYNC Counter=%u\n", m->u.sync.counter);
        } else {
            printf("SYNC\n");
        }
        break;
    case NADIR_RWBUS_EMCY:
        printf("RW%u_EMCY", m->node);
        print_enum("ErrorCode", m->u.emcy.code, k_emcy, k_emcy_names, N_OF(k_emcy));
        printf(" ErrorRegister=%u WheelFaults=%u\n", m->u.emcy.error_register,
               m->u.emcy.faults);
        break;
    case NADIR_RWBUS_STATUS:
        printf("RW%u_Status Speed=%.10g Current=%.10g EchoSeq=%u",
               m->node, m->u.status.speed_rad_s, m->u.status.current_A,
               m->u.status.echo_seq);
        print_enum("Mode", m->u.status.mode, k_mode, k_mode_names, N_OF(k_mode));
        for (b = 0; b < 8u; b++) {
            printf(" %s=%u", fault_names[b], (m->u.status.faults >> b) & 1u);
        }
        printf("\n");
        break;
    case NADIR_RWBUS_CMD: {
        static const char *const sp[4] = {"SetpointIdle", "SetpointSpeed",
                                          "SetpointTorque", "SetpointBrake"};
        printf("RW%u_Cmd", m->node);
        print_enum("Mode", m->u.cmd.mode, k_mode, k_mode_names, N_OF(k_mode));
        printf(" Seq=%u %s=%.10g Timeout=%.10g\n", m->u.cmd.seq, sp[m->u.cmd.mode & 3u],
               m->u.cmd.setpoint, m->u.cmd.timeout_s);
        break;
    }
    case NADIR_RWBUS_HK:
        printf("RW%u_HK Temperature=%.10g BusVoltage=%.10g TorqueEst=%.10g "
               "TxErrors=%u RxErrors=%u\n", m->node, m->u.hk.temp_C,
               m->u.hk.bus_V, m->u.hk.torque_N_m, m->u.hk.tx_errors,
               m->u.hk.rx_errors);
        break;
    default:
        printf("RW%u_Heartbeat", m->node);
        print_enum("NmtState", m->u.hb.state, k_nmt_state, k_nmt_state_names,
                   N_OF(k_nmt_state));
        printf("\n");
        break;
    }
}

/* the "(seconds.micro)" of a candump -L line, as written, or "(-)" when
 * the line has none or an odd one (digits and one '.', at most 30) */
static void log_time(const char *line, char *ts, size_t len)
{
    size_t i = 1, dots = 0;
    if (line[0] == '(') {
        while (i < 31 && ((line[i] >= '0' && line[i] <= '9') || line[i] == '.')) {
            dots += line[i] == '.';
            i++;
        }
        if (line[i] == ')' && i > 1 && dots <= 1 && i + 2 <= len) {
            memcpy(ts, line, i + 1);
            ts[i + 1] = '\0';
            return;
        }
    }
    snprintf(ts, len, "(-)");
}

static int cmd_decode(int argc, char **argv)
{
    FILE *in = stdin;
    char line[512];
    unsigned long n = 0, frames = 0, ok = 0, bad = 0;
    nadir_rwbus_stats_t st;
    unsigned k;
    if (argc > 2) {
        in = fopen(argv[2], "r");
        if (in == NULL) {
            fprintf(stderr, "nadir-rwbus: %s: %s\n", argv[2], strerror(errno));
            return 2;
        }
    }
    memset(&st, 0, sizeof st);
    while (fgets(line, sizeof line, in) != NULL) {
        nadir_can_frame_t f;
        nadir_rwbus_msg_t m;
        nadir_rwbus_reject_t why;
        char ts[40];
        n++;
        if (parse_candump(line, &f) != 0) {
            continue;
        }
        frames++;
        log_time(line, ts, sizeof ts);
        if (nadir_rwbus_decode(&f, &m, &why, &st) == 0) {
            ok++;
            print_msg(n, ts, &m);
        } else {
            bad++;
            printf("%lu %s REJECT %s\n", n, ts, nadir_rwbus_reject_str(why));
        }
    }
    fprintf(stderr, "nadir-rwbus: %lu frames, %lu decoded, %lu rejected", frames,
            ok, bad);
    for (k = 0; k < NADIR_RWBUS_N_REJ; k++) {
        if (st.rejected[k]) {
            fprintf(stderr, ", %s %u", nadir_rwbus_reject_str((nadir_rwbus_reject_t)k),
                    st.rejected[k]);
        }
    }
    fprintf(stderr, "\n");
    if (in != stdin) {
        fclose(in);
    }
    return 0;
}

/* ---- dbc --------------------------------------------------------------- */

static void dbc_signal(const char *name, const char *mux, unsigned start,
                       unsigned len, int is_signed, double factor,
                       double lo, double hi, const char *unit,
                       const char *rx)
{
    printf(" SG_ %s %s%s: %u|%u@1%c (%.10g,0) [%.10g|%.10g] \"%s\" %s\n", name,
           mux, mux[0] ? " " : "", start, len, is_signed ? '-' : '+', factor,
           lo, hi, unit, rx);
}

static int cmd_dbc(void)
{
    static const char *const fault_names[8] = {
        "FaultOverspeed", "FaultOvertemp", "FaultStuck", "FaultOvercurrent",
        "FaultCmdTimeout", "FaultCmdRejected", "FaultBusPassive",
        "FaultUndervolt"};
    unsigned n, b;
    char rw[8];
    printf("VERSION \"nadir-rwbus 2\"\n\n\nNS_ :\n\tCM_\n\tBA_DEF_\n\tBA_\n"
           "\tVAL_\n\tBA_DEF_DEF_\n\nBS_:\n\nBU_: Master");
    for (n = 1; n <= NADIR_RWBUS_NODE_MAX; n++) printf(" RW%u", n);
    printf("\n\n\n");
    printf("BO_ 0 NMT: 2 Master\n");
    dbc_signal("Command", "", 0, 8, 0, 1, 0, 255, "", "Vector__XXX");
    dbc_signal("TargetNode", "", 8, 8, 0, 1, 0, 127, "", "Vector__XXX");
    printf("\nBO_ 128 SYNC: 1 Master\n");
    dbc_signal("Counter", "", 0, 8, 0, 1, 1, 240, "", "Vector__XXX");
    printf("\n");
    for (n = 1; n <= NADIR_RWBUS_NODE_MAX; n++) {
        printf("BO_ %u RW%u_EMCY: 8 RW%u\n", NADIR_RWBUS_FC_EMCY + n, n, n);
        dbc_signal("ErrorCode", "", 0, 16, 0, 1, 0, 65535, "", "Master");
        dbc_signal("ErrorRegister", "", 16, 8, 0, 1, 0, 255, "", "Master");
        dbc_signal("WheelFaults", "", 24, 8, 0, 1, 0, 255, "", "Master");
        printf("\nBO_ %u RW%u_Status: 8 RW%u\n", NADIR_RWBUS_FC_STATUS + n, n, n);
        dbc_signal("Speed", "", 0, 24, 1, NADIR_RWBUS_SPEED_LSB, -800, 800,
                   "rad/s", "Master");
        dbc_signal("Current", "", 24, 16, 1, NADIR_RWBUS_CURRENT_LSB, -20, 20,
                   "A", "Master");
        dbc_signal("EchoSeq", "", 40, 8, 0, 1, 0, 255, "", "Master");
        dbc_signal("Mode", "", 48, 4, 0, 1, 0, 3, "", "Master");
        for (b = 0; b < 8u; b++) {
            dbc_signal(fault_names[b], "", 56 + b, 1, 0, 1, 0, 1, "", "Master");
        }
        snprintf(rw, sizeof rw, "RW%u", n);
        printf("\nBO_ %u RW%u_Cmd: 8 Master\n", NADIR_RWBUS_FC_CMD + n, n);
        dbc_signal("Mode", "M", 0, 4, 0, 1, 0, 3, "", rw);
        dbc_signal("Seq", "", 8, 8, 0, 1, 0, 255, "", rw);
        dbc_signal("SetpointIdle", "m0", 16, 32, 1, 1, 0, 0, "", rw);
        dbc_signal("SetpointSpeed", "m1", 16, 32, 1, NADIR_RWBUS_SPEED_LSB,
                   -800, 800, "rad/s", rw);
        dbc_signal("SetpointTorque", "m2", 16, 32, 1, NADIR_RWBUS_TORQUE_CMD_LSB,
                   -0.3, 0.3, "N.m", rw);
        dbc_signal("SetpointBrake", "m3", 16, 32, 1, 1, 0, 0, "", rw);
        dbc_signal("Timeout", "", 48, 16, 0, NADIR_RWBUS_TIMEOUT_LSB, 0.001,
                   65.535, "s", rw);
        printf("\nBO_ %u RW%u_HK: 8 RW%u\n", NADIR_RWBUS_FC_HK + n, n, n);
        dbc_signal("Temperature", "", 0, 16, 1, NADIR_RWBUS_TEMP_LSB, -100, 200,
                   "degC", "Master");
        dbc_signal("BusVoltage", "", 16, 16, 0, NADIR_RWBUS_VOLT_LSB, 0, 60, "V",
                   "Master");
        dbc_signal("TorqueEst", "", 32, 16, 1, NADIR_RWBUS_TORQUE_HK_LSB, -0.3,
                   0.3, "N.m", "Master");
        dbc_signal("TxErrors", "", 48, 8, 0, 1, 0, 255, "", "Master");
        dbc_signal("RxErrors", "", 56, 8, 0, 1, 0, 255, "", "Master");
        printf("\nBO_ %u RW%u_Heartbeat: 1 RW%u\n", NADIR_RWBUS_FC_HEARTBEAT + n,
               n, n);
        dbc_signal("NmtState", "", 0, 8, 0, 1, 0, 127, "", "Master");
        printf("\n");
    }
    printf("\nCM_ \"nadir reaction-wheel bus: classic CAN 1 Mbit/s, CANopen "
           "predefined connection set, little-endian; docs/rwbus.md\";\n");
    printf("CM_ BO_ 0 \"NMT module control (CiA 301): 1 start, 2 stop, "
           "128 pre-operational, 129 reset node, 130 reset communication; "
           "TargetNode 0 = all\";\n");
    printf("CM_ BO_ 128 \"SYNC (optional): wheels in SYNC mode send their "
           "status on it\";\n");
    for (n = 1; n <= NADIR_RWBUS_NODE_MAX; n++) {
        printf("CM_ BO_ %u \"TPDO1 wheel status, every 10 ms and 1 ms after "
               "each command\";\n", NADIR_RWBUS_FC_STATUS + n);
        printf("CM_ BO_ %u \"RPDO1 wheel command: the setpoint's scale "
               "depends on Mode; the wheel coasts after Timeout without a new "
               "command\";\n", NADIR_RWBUS_FC_CMD + n);
        printf("CM_ BO_ %u \"TPDO2 housekeeping, every 100 ms\";\n",
               NADIR_RWBUS_FC_HK + n);
        printf("CM_ BO_ %u \"NMT error control: boot-up (0) and heartbeat, "
               "every 100 ms\";\n", NADIR_RWBUS_FC_HEARTBEAT + n);
        printf("CM_ BO_ %u \"Emergency (CiA 301): error code, error register "
               "1001h, wheel fault bits\";\n", NADIR_RWBUS_FC_EMCY + n);
    }
    /* the cycle time of the periodic messages, for tools that show or
       check rates (GenMsgCycleTime, ms; 0: sent on event) */
    printf("\nBA_DEF_ BO_ \"GenMsgCycleTime\" INT 0 65535;\n");
    printf("BA_DEF_DEF_ \"GenMsgCycleTime\" 0;\n");
    for (n = 1; n <= NADIR_RWBUS_NODE_MAX; n++) {
        printf("BA_ \"GenMsgCycleTime\" BO_ %u %u;\n", NADIR_RWBUS_FC_STATUS + n,
               (unsigned)(NADIR_RWBUS_STATUS_PERIOD_NS / 1000000ULL));
        printf("BA_ \"GenMsgCycleTime\" BO_ %u %u;\n", NADIR_RWBUS_FC_HK + n,
               (unsigned)(NADIR_RWBUS_HK_PERIOD_NS / 1000000ULL));
        printf("BA_ \"GenMsgCycleTime\" BO_ %u %u;\n", NADIR_RWBUS_FC_HEARTBEAT + n,
               (unsigned)(NADIR_RWBUS_HEARTBEAT_PERIOD_NS / 1000000ULL));
    }
    printf("\n");
    printf("VAL_ 0 Command 1 \"Start\" 2 \"Stop\" 128 \"PreOperational\" "
           "129 \"ResetNode\" 130 \"ResetCommunication\" ;\n");
    for (n = 1; n <= NADIR_RWBUS_NODE_MAX; n++) {
        printf("VAL_ %u Mode 0 \"Idle\" 1 \"Speed\" 2 \"Torque\" 3 \"Brake\" ;\n",
               NADIR_RWBUS_FC_STATUS + n);
        printf("VAL_ %u Mode 0 \"Idle\" 1 \"Speed\" 2 \"Torque\" 3 \"Brake\" ;\n",
               NADIR_RWBUS_FC_CMD + n);
        printf("VAL_ %u NmtState 0 \"BootUp\" 4 \"Stopped\" 5 \"Operational\" "
               "127 \"PreOperational\" ;\n", NADIR_RWBUS_FC_HEARTBEAT + n);
        printf("VAL_ %u ErrorCode 0 \"ErrorReset\" 8960 \"Current\" 12544 "
               "\"Voltage\" 16896 \"Temperature\" 28961 \"MotorBlocked\" "
               "33824 \"CanPassive\" 33296 \"PdoLength\" 33360 \"RpdoTimeout\" "
               "33792 \"Overspeed\" ;\n", NADIR_RWBUS_FC_EMCY + n);
    }
    return 0;
}

/* ---- sample ------------------------------------------------------------ */

static void sample_out(const nadir_rwbus_msg_t *m, unsigned *k)
{
    nadir_can_frame_t f;
    unsigned i;
    if (nadir_rwbus_encode(m, &f) != 0) {
        fprintf(stderr, "nadir-rwbus sample: cannot encode a %s\n",
                nadir_rwbus_kind_str(m->kind));
        return;
    }
    printf("(%u.%06u) vcan0 %03X#", *k / 1000u, (*k % 1000u) * 1000u,
           (unsigned)f.id);
    for (i = 0; i < f.dlc; i++) printf("%02X", f.data[i]);
    printf("\n");
    (*k)++;
}

/* one frame of every message at the edges of every field, as candump -L */
static int cmd_sample(void)
{
    static const double speeds[] = {-800.0, -0.0001, 0.0, 123.4567, 800.0};
    static const double currents[] = {-20.0, -0.001, 0.0, 20.0};
    static const double torques[] = {-0.3, -0.000000001, 0.0, 0.001234567, 0.3};
    static const double timeouts[] = {0.001, 0.2, 65.535};
    static const double temps[] = {-100.0, -0.01, 25.5, 200.0};
    static const double volts[] = {0.0, 28.0, 60.0};
    static const double hk_torques[] = {-0.3, -0.00001, 0.0, 0.3};
    static const uint8_t states[] = {0x00, 0x04, 0x05, 0x7F};
    static const uint8_t nmts[] = {0x01, 0x02, 0x80, 0x81, 0x82};
    static const uint16_t codes[] = {0x0000, 0x2300, 0x3100, 0x4200, 0x7121,
                                     0x8120, 0x8210, 0x8250, 0x8400, 0xFFFF};
    nadir_rwbus_msg_t m;
    unsigned k = 0, node, i, j;
    for (node = 1; node <= NADIR_RWBUS_NODE_MAX; node++) {
        m.node = (uint8_t)node;
        m.kind = NADIR_RWBUS_STATUS;
        for (i = 0; i < 5; i++) {
            for (j = 0; j < 4; j++) {
                m.u.status.speed_rad_s = speeds[i];
                m.u.status.current_A = currents[j];
                m.u.status.echo_seq = (uint8_t)(i * 60u + j);
                m.u.status.mode = (uint8_t)j;
                m.u.status.faults = (uint8_t)(j == 3 ? 0xFF : (1u << (i + j)));
                sample_out(&m, &k);
            }
        }
        m.kind = NADIR_RWBUS_CMD;
        for (i = 0; i < 3; i++) {
            m.u.cmd.timeout_s = timeouts[i];
            m.u.cmd.seq = (uint8_t)(255u - i);
            m.u.cmd.mode = NADIR_RWBUS_MODE_IDLE; m.u.cmd.setpoint = 0.0;
            sample_out(&m, &k);
            m.u.cmd.mode = NADIR_RWBUS_MODE_BRAKE;
            sample_out(&m, &k);
            for (j = 0; j < 5; j++) {
                m.u.cmd.mode = NADIR_RWBUS_MODE_SPEED; m.u.cmd.setpoint = speeds[j];
                sample_out(&m, &k);
                m.u.cmd.mode = NADIR_RWBUS_MODE_TORQUE; m.u.cmd.setpoint = torques[j];
                sample_out(&m, &k);
            }
        }
        m.kind = NADIR_RWBUS_HK;
        for (i = 0; i < 4; i++) {
            for (j = 0; j < 3; j++) {
                m.u.hk.temp_C = temps[i];
                m.u.hk.bus_V = volts[j];
                m.u.hk.torque_N_m = hk_torques[(i + j) % 4u];
                m.u.hk.tx_errors = (uint8_t)(i * 85u);
                m.u.hk.rx_errors = (uint8_t)(255u - j * 85u);
                sample_out(&m, &k);
            }
        }
        m.kind = NADIR_RWBUS_HEARTBEAT;
        for (i = 0; i < 4; i++) {
            m.u.hb.state = states[i];
            sample_out(&m, &k);
        }
        m.kind = NADIR_RWBUS_EMCY;
        for (i = 0; i < 10; i++) {
            m.u.emcy.code = codes[i];
            m.u.emcy.error_register = (uint8_t)(i * 25u);
            m.u.emcy.faults = (uint8_t)(i * 28u);
            sample_out(&m, &k);
        }
    }
    m.node = 0;
    m.kind = NADIR_RWBUS_NMT;
    for (i = 0; i < 5; i++) {
        m.u.nmt.cs = nmts[i];
        m.u.nmt.target = (uint8_t)(i == 4 ? 127u : i);
        sample_out(&m, &k);
    }
    m.kind = NADIR_RWBUS_SYNC;
    m.u.sync.has_counter = 1;
    m.u.sync.counter = 1;
    sample_out(&m, &k);
    m.u.sync.counter = 240;
    sample_out(&m, &k);
    return 0;
}

/* ---- load -------------------------------------------------------------- */

static int cmd_load(int argc, char **argv)
{
    double wheels = 4, status_hz = 100, cmd_hz = 50, hk_hz = 10, hb_hz = 10;
    double sync_hz = 0;
    double b8 = nadir_rwbus_frame_bits_max(8), b1 = nadir_rwbus_frame_bits_max(1);
    double status_rate, per_wheel, total, bound;
    int a;
    for (a = 2; a + 1 < argc; a += 2) {
        double v = strtod(argv[a + 1], NULL);
        if (strcmp(argv[a], "-n") == 0) {
            wheels = v;
        } else if (strcmp(argv[a], "--status-hz") == 0) {
            status_hz = v;
        } else if (strcmp(argv[a], "--cmd-hz") == 0) {
            cmd_hz = v;
        } else if (strcmp(argv[a], "--hk-hz") == 0) {
            hk_hz = v;
        } else if (strcmp(argv[a], "--hb-hz") == 0) {
            hb_hz = v;
        } else if (strcmp(argv[a], "--sync-hz") == 0) {
            sync_hz = v;
        } else {
            fprintf(stderr, "nadir-rwbus load: unknown option %s\n", argv[a]);
            return 2;
        }
    }
    /* a status follows each command and restarts the status timer: with a
     * command period a multiple of the status period the status rate is
     * the larger of the two; in general it is below their sum */
    status_rate = status_hz > cmd_hz ? status_hz : cmd_hz;
    if (cmd_hz > 0 && status_hz > 0) {
        double r = status_hz / cmd_hz;
        if (r != (double)(long)r && cmd_hz < status_hz) {
            status_rate = status_hz + cmd_hz;
        }
    }
    per_wheel = status_rate * b8 + cmd_hz * b8 + hk_hz * b8 + hb_hz * b1;
    total = wheels * per_wheel + sync_hz * b1;
    bound = wheels * ((status_hz + cmd_hz) * b8 + cmd_hz * b8 + hk_hz * b8 +
                      hb_hz * b1) + sync_hz * b1;
    printf("worst-case frame lengths (bit stuffing included): DLC 8 %.0f bit, "
           "DLC 1 %.0f bit\n", b8, b1);
    printf("per wheel: status %.0f Hz, command %.0f Hz, housekeeping %.0f Hz, "
           "heartbeat %.0f Hz: %.0f bit/s\n", status_rate, cmd_hz, hk_hz, hb_hz,
           per_wheel);
    printf("bus load, %.0f wheels%s: %.0f bit/s = %.2f %% of 1 Mbit/s\n", wheels,
           sync_hz > 0 ? " and SYNC" : "", total,
           100.0 * total / NADIR_RWBUS_BITRATE_BIT_S);
    printf("upper bound (status timer and commands not aligned): %.0f bit/s = "
           "%.2f %%\n", bound, 100.0 * bound / NADIR_RWBUS_BITRATE_BIT_S);
    return 0;
}

/* ---- master ------------------------------------------------------------ */

static uint64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * 1000000000ULL + (uint64_t)ts.tv_nsec;
}

static void sleep_until(uint64_t t)
{
    struct timespec ts;
    ts.tv_sec = (time_t)(t / 1000000000ULL);
    ts.tv_nsec = (long)(t % 1000000000ULL);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL) == EINTR) {
    }
}

static const char *state_name(nadir_wheel_state_t s)
{
    static const char *const names[] = {"unknown", "boot", "preop", "op",
                                        "stopped", "failed"};
    return (unsigned)s < 6u ? names[s] : "?";
}

static int parse_list(const char *s, double v[], size_t n)
{
    size_t i = 0;
    char *end;
    while (i < n && *s != '\0') {
        v[i++] = strtod(s, &end);
        if (end == s) {
            return -EINVAL;
        }
        s = *end == ',' ? end + 1 : end;
    }
    for (; i < n && i > 0; i++) v[i] = v[i - 1];
    return 0;
}

static int cmd_master(int argc, char **argv)
{
    static nadir_can_wheels_t cw;
    nadir_rw_master_cfg_t cfg;
    nadir_wheel_if_t wif;
    nadir_wheel_cmd_t cmd;
    nadir_wheel_status_t st[NADIR_MAX_WHEELS];
    nadir_rw_event_t ev[16];
    double sp[NADIR_MAX_WHEELS] = {0}, duration = 2.0, rate = 50.0;
    nadir_wheel_mode_t mode = NADIR_WHEEL_MODE_IDLE;
    size_t n = 4, i, k, ne;
    uint64_t t0, next, period, t_print;
    int a, rc, quiet = 0, bad = 0;
    if (argc < 3) {
        fprintf(stderr, "usage: nadir-rwbus master IFACE [-n N] [--speed W,..] "
                        "[--torque T,..] [--duration S] [--rate HZ] "
                        "[--timeout S] [--sync] [-q]\n");
        return 2;
    }
    nadir_rw_master_cfg_default(&cfg);
    memset(&cmd, 0, sizeof cmd);
    cmd.timeout_s = 0.2;
    for (a = 3; a < argc; a++) {
        const char *o = argv[a], *v = a + 1 < argc ? argv[a + 1] : NULL;
        if (strcmp(o, "-q") == 0) { quiet = 1; continue; }
        if (strcmp(o, "--sync") == 0) { cfg.use_sync = 1; continue; }
        if (v == NULL) { bad = 1; break; }
        a++;
        if (strcmp(o, "-n") == 0) {
            n = (size_t)strtoul(v, NULL, 10);
        } else if (strcmp(o, "--duration") == 0) {
            duration = strtod(v, NULL);
        } else if (strcmp(o, "--rate") == 0) {
            rate = strtod(v, NULL);
        } else if (strcmp(o, "--timeout") == 0) {
            cmd.timeout_s = strtod(v, NULL);
        } else if (strcmp(o, "--speed") == 0) {
            mode = NADIR_WHEEL_MODE_SPEED;
            bad |= parse_list(v, sp, NADIR_MAX_WHEELS);
        } else if (strcmp(o, "--torque") == 0) {
            mode = NADIR_WHEEL_MODE_TORQUE;
            bad |= parse_list(v, sp, NADIR_MAX_WHEELS);
        } else {
            bad = 1;
        }
    }
    if (bad || n < 1 || n > NADIR_MAX_WHEELS || !(rate > 0.0) || rate > 1000.0) {
        fprintf(stderr, "nadir-rwbus master: bad arguments\n");
        return 2;
    }
    if (cfg.use_sync) {
        cfg.status_period_ns = (uint64_t)(1e9 / rate);
    }
    rc = nadir_can_wheels_open_cfg(&cw, argv[2], n, &cfg, &wif);
    if (rc < 0) {
        fprintf(stderr, "nadir-rwbus master: %s: %s%s\n", argv[2], strerror(-rc),
                nadir_can_open_hint(rc));
        return 1;
    }
    cmd.n = n;
    for (i = 0; i < n; i++) {
        cmd.sp[i].mode = mode;
        cmd.sp[i].setpoint = sp[i];
    }
    period = (uint64_t)(1e9 / rate);
    t0 = next = t_print = mono_ns();
    while (mono_ns() - t0 < (uint64_t)(duration * 1e9)) {
        uint64_t now = mono_ns();
        wif.poll(wif.ctx, now, st, n);
        cmd.seq++;
        rc = wif.command(wif.ctx, &cmd, now);
        if (rc < 0 && !quiet) {
            printf("command: %s\n", strerror(-rc));
        }
        ne = nadir_can_wheels_events(&cw, ev, 16);
        for (k = 0; k < ne && !quiet; k++) {
            printf("%.3f event node %u kind %u code 0x%04x faults 0x%04x\n",
                   (double)(ev[k].t_ns - t0) * 1e-9, ev[k].node, ev[k].kind,
                   ev[k].code, (unsigned)ev[k].faults);
        }
        if (!quiet && now - t_print >= 500000000ULL) {
            t_print = now;
            for (i = 0; i < n; i++) {
                printf("%.3f wheel %zu %-7s speed %9.4f rad/s torque %9.6f N m "
                       "faults 0x%04x echo %u\n", (double)(now - t0) * 1e-9,
                       i + 1, state_name(st[i].state), st[i].speed_rad_s,
                       st[i].torque_N_m, (unsigned)st[i].faults,
                       (unsigned)st[i].echo_seq);
            }
        }
        next += period;
        sleep_until(next);
    }
    wif.poll(wif.ctx, mono_ns(), st, n);
    rc = 0;
    for (i = 0; i < n; i++) {
        printf("wheel %zu %s speed %.4f rad/s faults 0x%04x\n", i + 1,
               state_name(st[i].state), st[i].speed_rad_s, (unsigned)st[i].faults);
        if (st[i].state != NADIR_WHEEL_STATE_OP || st[i].faults != 0) {
            rc = 1;
        }
    }
    nadir_can_wheels_close(&cw);
    return rc;
}

static void usage(FILE *f)
{
    fputs("usage: nadir-rwbus COMMAND [ARGS]\n"
          "  decode [CANDUMP_LOG]   candump -L log (default stdin) -> decoded frames,\n"
          "                         with their timestamps and enum names\n"
          "  dbc                    print the bus's DBC\n"
          "  sample                 every message at its field edges, as a candump -L log\n"
          "  load [options]         worst-case bus load; options: -n N, --status-hz F,\n"
          "                         --cmd-hz F, --hk-hz F, --hb-hz F, --sync-hz F\n"
          "  master IFACE [options] run the flight driver against wheels; options:\n"
          "                         -n N, --speed W,.., --torque T,.., --duration S,\n"
          "                         --rate HZ, --timeout S, --sync, -q\n"
          "  --version              print the version and exit\n"
          "  -h, --help             this text\n", f);
}

int main(int argc, char **argv)
{
    if (argc >= 2 && strcmp(argv[1], "decode") == 0) {
        return cmd_decode(argc, argv);
    }
    if (argc >= 2 && strcmp(argv[1], "dbc") == 0) {
        return cmd_dbc();
    }
    if (argc >= 2 && strcmp(argv[1], "load") == 0) {
        return cmd_load(argc, argv);
    }
    if (argc >= 2 && strcmp(argv[1], "sample") == 0) {
        return cmd_sample();
    }
    if (argc >= 2 && strcmp(argv[1], "master") == 0) {
        return cmd_master(argc, argv);
    }
    if (argc == 2 && (strcmp(argv[1], "-h") == 0 || strcmp(argv[1], "--help") == 0
                      || strcmp(argv[1], "help") == 0)) {
        usage(stdout);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--version") == 0) {
        /* the macro: this program links the bus library, not the core */
        printf("nadir-rwbus %s\n", NADIR_VERSION_STRING);
        return 0;
    }
    if (argc >= 2) {
        fprintf(stderr, "nadir-rwbus: unknown command '%s'\n", argv[1]);
    }
    usage(stderr);
    return 2;
}
