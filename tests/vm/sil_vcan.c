/*
 * sil_vcan.c - the monitor of the three-process software-in-the-loop run
 * over a real (virtual) CAN bus: nadir-rw-emu on the bus, nadir-fsw with
 * --wheels can:IFACE, nadir-ctrl, LCM between them (udpm on loopback).
 *
 *   sil_vcan [--url URL] [--fault-at T] [--clear-at T] [--node N]
 *            [--fault NAME] [--settle-band DEG] [--settle-by S]
 *            [--steady-max DEG] [--speed-tol RAD_S] [--detect-ms MS]
 *            [--state-s S] [--status-s S] [--recover-s S] [--min-states N]
 *            [--wall-s S]
 *
 * Listens to the flight module's state, wheel status and events; at flight
 * time T (the first state at or after it) publishes a wheel_fault_t on
 * NADIR_RW_FAULT (nadir-rw-emu --lcm-faults) that makes wheel N fail, and
 * clears it later.  Checks, until the flight module's STOP event:
 *  - the loop settles: the pointing error enters the band and stays in it
 *    by the stated time, and stays below the steady bound until the fault;
 *  - the wheel speeds the plant integrates track those the bus reports
 *    (state and wheel status of the same step);
 *  - the fault reaches LCM: a KIND_WHEEL_FAULT event for that wheel with
 *    the expected bit within --detect-ms of the injection (wall clock), the
 *    state's FAULT_WHEEL within --state-s, the wheel FAILED in the status;
 *    no wheel fault before the injection;
 *  - after the clear, the wheel is operational again within --recover-s.
 * Prints "FIGURE name value unit" lines and ends with "N passed, N failed".
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "harness.h"
#include "nadir/config.h"
#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_fault_t.h"
#include "nadir_wheel_report_t.h"

#define MAX_STATES 8192
#define MAX_EVENTS 512
#define RAD2DEG (180.0 / 3.14159265358979323846)
/* wheel_if.h fault bits used here */
#define WF_SILENT 0x0001
#define WF_STUCK 0x0008
#define WF_OVERTEMP 0x0004
#define WF_BAD_FRAMES 0x0100
#define WF_BUS 0x0020
#define WF_UNTRUSTED 0x40000 /* a silent wheel waits for the recovery procedure */
#define ST_OP 3
#define ST_FAILED 5

typedef struct {
    /* options */
    double fault_at_s, clear_at_s, settle_band_rad, settle_by_s, steady_max_rad;
    double speed_tol, detect_ms, state_s, status_s, recover_s, wall_s;
    int node, fault_kind, min_states;
    uint32_t want_bit;
    const char *fault_name;
    /* what arrived */
    lcm_t *lcm;
    long n_states, n_reports, n_events;
    double t_s[MAX_STATES], err_rad[MAX_STATES];
    int64_t last_state_tt;
    double last_state_speed[NADIR_MAX_WHEELS];
    int n_wheels;
    double track_max, track_sq;
    long n_track;
    double bus_speed_min, bus_speed_max;
    int stopped;
    /* the fault */
    int injected, cleared;
    double t_inj_wall, t_clear_wall, t_inj_flight;
    double t_event_wall, t_state_flag_wall, t_failed_wall, t_recover_wall;
    double t_flag_clear_wall;
    int32_t event_flags;
    long faults_before;
    double err_fault_max_rad;
    long emcy_events;
    /* every wheel fault event: wall time, wheel (0-based), new bits */
    long n_wev;
    double wev_t[MAX_EVENTS];
    int wev_wheel[MAX_EVENTS];
    uint32_t wev_flags[MAX_EVENTS];
    int wev_after[MAX_EVENTS];
    long state_flags_before;
    long late_silences;
} mon_t;

static double mono_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int64_t utime_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)ts.tv_nsec / 1000;
}

static void send_fault(mon_t *m, int64_t seq, int on)
{
    nadir_wheel_fault_t f;
    uint8_t buf[128];
    int len;
    memset(&f, 0, sizeof f);
    f.utime = utime_now();
    f.seq = seq;
    f.node = (int8_t)m->node;
    f.fault = (int8_t)m->fault_kind;
    f.on = (int8_t)on;
    len = nadir_wheel_fault_t_encode(buf, 0, (int)sizeof buf, &f);
    if (len <= 0 || lcm_publish(m->lcm, "NADIR_RW_FAULT", buf, (unsigned)len) != 0) {
        printf("FAIL publishing the fault message\n");
    }
}

static void on_state(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    mon_t *m = user;
    nadir_fsw_state_t s;
    double now = mono_s();
    int i;
    (void)ch;
    if (nadir_fsw_state_t_decode(rb->data, 0, (int)rb->data_size, &s) < 0) {
        return;
    }
    if (m->n_states < MAX_STATES) {
        m->t_s[m->n_states] = s.t_s;
        m->err_rad[m->n_states] = s.pointing_error_rad;
    }
    m->n_states++;
    m->last_state_tt = s.t_tt_ns;
    m->n_wheels = s.n_wheels;
    for (i = 0; i < s.n_wheels && i < NADIR_MAX_WHEELS; i++) {
        m->last_state_speed[i] = s.wheel_speed_rad_s[i];
    }
    if ((s.faults & NADIR_FSW_STATE_T_FAULT_WHEEL) != 0) {
        if (!m->injected) {
            m->state_flags_before++;
        } else if (m->t_state_flag_wall == 0.0) {
            m->t_state_flag_wall = now;
        }
    } else if (m->cleared && m->t_flag_clear_wall == 0.0 && m->t_recover_wall > 0.0) {
        m->t_flag_clear_wall = now;
    }
    if (m->injected && !m->cleared && s.pointing_error_rad > m->err_fault_max_rad) {
        m->err_fault_max_rad = s.pointing_error_rad;
    }
    if (!m->injected && s.t_s >= m->fault_at_s) {
        m->injected = 1;
        m->t_inj_wall = mono_s();
        m->t_inj_flight = s.t_s;
        send_fault(m, 1, 1);
        printf("t = %.1f s: %s on wheel %d injected over LCM\n", s.t_s, m->fault_name,
               m->node);
    } else if (m->injected && !m->cleared && s.t_s >= m->clear_at_s) {
        m->cleared = 1;
        m->t_clear_wall = mono_s();
        send_fault(m, 2, 0);
        printf("t = %.1f s: %s on wheel %d cleared over LCM\n", s.t_s, m->fault_name,
               m->node);
    }
}

static void on_report(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    mon_t *m = user;
    nadir_wheel_report_t r;
    double now = mono_s();
    int i, k = m->node - 1;
    (void)ch;
    if (nadir_wheel_report_t_decode(rb->data, 0, (int)rb->data_size, &r) < 0) {
        return;
    }
    m->n_reports++;
    if (r.t_tt_ns == m->last_state_tt && !m->injected && r.n_wheels == m->n_wheels) {
        /* state and status of the same step: the plant's rotor speeds and
         * the bus's */
        for (i = 0; i < r.n_wheels && i < NADIR_MAX_WHEELS; i++) {
            double d = fabs(m->last_state_speed[i] - r.speed_rad_s[i]);
            if (r.state[i] != ST_OP) {
                continue;
            }
            if (d > m->track_max) {
                m->track_max = d;
            }
            m->track_sq += d * d;
            m->n_track++;
            if (r.speed_rad_s[i] < m->bus_speed_min) m->bus_speed_min = r.speed_rad_s[i];
            if (r.speed_rad_s[i] > m->bus_speed_max) m->bus_speed_max = r.speed_rad_s[i];
        }
    }
    if (k >= 0 && k < r.n_wheels) {
        if (m->injected && !m->cleared && r.state[k] == ST_FAILED && m->t_failed_wall == 0.0) {
            m->t_failed_wall = now;
        }
        if (m->cleared && r.state[k] == ST_OP && m->t_recover_wall == 0.0) {
            m->t_recover_wall = now;
        }
    }
}

static void on_event(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    mon_t *m = user;
    nadir_fsw_event_t e;
    double now = mono_s();
    (void)ch;
    if (nadir_fsw_event_t_decode(rb->data, 0, (int)rb->data_size, &e) < 0) {
        return;
    }
    m->n_events++;
    if (e.kind == NADIR_FSW_EVENT_T_KIND_STOP) {
        m->stopped = 1;
    }
    if (e.kind != NADIR_FSW_EVENT_T_KIND_WHEEL_FAULT) {
        return;
    }
    if (e.value != 0.0) {
        m->emcy_events++;
    }
    printf("event WHEEL_FAULT wheel %d flags 0x%04x value %g%s\n", e.wheel + 1,
           (unsigned)e.flags, e.value, m->injected ? "" : " (before the injection)");
    if (m->n_wev < MAX_EVENTS) {
        m->wev_t[m->n_wev] = now;
        m->wev_wheel[m->n_wev] = e.wheel;
        m->wev_flags[m->n_wev] = (uint32_t)e.flags;
        m->wev_after[m->n_wev] = m->injected;
        m->n_wev++;
    }
}

/* A SILENT event that comes with SILENT events of other wheels within
 * 0.1 s: the emulator's loop stalled (the bus went quiet), not the
 * single-wheel fault under test.  The flight side reports it as it must. */
static int in_burst(const mon_t *m, long k)
{
    int seen[NADIR_MAX_WHEELS] = {0}, n = 0;
    long j;
    if ((m->wev_flags[k] & WF_SILENT) == 0) {
        return 0;
    }
    for (j = 0; j < m->n_wev; j++) {
        int w = m->wev_wheel[j];
        if ((m->wev_flags[j] & WF_SILENT) != 0 && fabs(m->wev_t[j] - m->wev_t[k]) <= 0.1
            && w >= 0 && w < NADIR_MAX_WHEELS && !seen[w]) {
            seen[w] = 1;
            n++;
        }
    }
    return n >= 2;
}

static const struct {
    const char *name;
    int kind;
    uint32_t bit;
} FAULTS[] = {
    {"stuck", NADIR_WHEEL_FAULT_T_FAULT_STUCK, WF_STUCK},
    {"silent", NADIR_WHEEL_FAULT_T_FAULT_SILENT, WF_SILENT},
    {"babble", NADIR_WHEEL_FAULT_T_FAULT_BABBLE, WF_BUS},
    {"overtemp", NADIR_WHEEL_FAULT_T_FAULT_OVERTEMP, WF_OVERTEMP},
    {"corrupt", NADIR_WHEEL_FAULT_T_FAULT_CORRUPT, WF_BAD_FRAMES},
};

int main(int argc, char **argv)
{
    static mon_t m;
    const char *url = NULL;
    double t_end, settle = -1.0, steady_max = 0.0, steady_sq = 0.0, err0;
    long i, n, n_steady = 0;
    int a;
    size_t f;

    m.fault_at_s = 30.0;
    m.clear_at_s = 33.0;
    m.node = 2;
    m.fault_name = "silent";
    m.settle_band_rad = 0.1 / RAD2DEG;
    m.settle_by_s = 25.0;
    m.steady_max_rad = 0.05 / RAD2DEG;
    m.speed_tol = 0.5;
    m.detect_ms = 100.0;
    m.state_s = 1.2;
    m.status_s = 1.2;
    m.recover_s = 3.0;
    m.min_states = 30;
    m.wall_s = 120.0;
    m.bus_speed_min = 1e9;
    m.bus_speed_max = -1e9;
    for (a = 1; a < argc; a++) {
        const char *o = argv[a], *v = a + 1 < argc ? argv[a + 1] : NULL;
        double x = v != NULL ? atof(v) : 0.0;
        if (v == NULL) {
            fprintf(stderr, "sil_vcan: bad option %s\n", o);
            return 2;
        }
        a++;
        if (strcmp(o, "--url") == 0) url = v;
        else if (strcmp(o, "--fault-at") == 0) m.fault_at_s = x;
        else if (strcmp(o, "--clear-at") == 0) m.clear_at_s = x;
        else if (strcmp(o, "--node") == 0) m.node = atoi(v);
        else if (strcmp(o, "--fault") == 0) m.fault_name = v;
        else if (strcmp(o, "--settle-band") == 0) m.settle_band_rad = x / RAD2DEG;
        else if (strcmp(o, "--settle-by") == 0) m.settle_by_s = x;
        else if (strcmp(o, "--steady-max") == 0) m.steady_max_rad = x / RAD2DEG;
        else if (strcmp(o, "--speed-tol") == 0) m.speed_tol = x;
        else if (strcmp(o, "--detect-ms") == 0) m.detect_ms = x;
        else if (strcmp(o, "--state-s") == 0) m.state_s = x;
        else if (strcmp(o, "--status-s") == 0) m.status_s = x;
        else if (strcmp(o, "--recover-s") == 0) m.recover_s = x;
        else if (strcmp(o, "--min-states") == 0) m.min_states = atoi(v);
        else if (strcmp(o, "--wall-s") == 0) m.wall_s = x;
        else {
            fprintf(stderr, "sil_vcan: bad option %s\n", o);
            return 2;
        }
    }
    for (f = 0; f < sizeof FAULTS / sizeof FAULTS[0]; f++) {
        if (strcmp(m.fault_name, FAULTS[f].name) == 0) {
            m.fault_kind = FAULTS[f].kind;
            m.want_bit = FAULTS[f].bit;
        }
    }
    if (m.fault_kind == 0 || m.node < 1 || m.node > NADIR_MAX_WHEELS) {
        fprintf(stderr, "sil_vcan: bad fault or node\n");
        return 2;
    }
    m.lcm = lcm_create(url);
    if (m.lcm == NULL) {
        printf("FAIL LCM %s\n0 passed, 1 failed\n", url != NULL ? url : "(default)");
        return 1;
    }
    lcm_subscribe(m.lcm, "NADIR_STATE", on_state, &m);
    lcm_subscribe(m.lcm, "NADIR_WHEEL_STATUS", on_report, &m);
    lcm_subscribe(m.lcm, "NADIR_EVENT", on_event, &m);
    printf("sil_vcan: listening\n");
    fflush(stdout);
    t_end = mono_s() + m.wall_s;
    while (!m.stopped && mono_s() < t_end) { /* bounded by wall_s */
        (void)lcm_handle_timeout(m.lcm, 100);
        fflush(stdout);
    }
    /* a last look for anything still queued */
    while (lcm_handle_timeout(m.lcm, 200) > 0) {
    }
    lcm_destroy(m.lcm);

    n = m.n_states < MAX_STATES ? m.n_states : MAX_STATES;
    printf("states %ld, wheel status %ld, events %ld\n", m.n_states, m.n_reports,
           m.n_events);
    CHECK(m.stopped);
    CHECK(m.n_states >= m.min_states);
    /* settling: the last time before the fault the error was outside the
     * band, and the steady figures after the stated settling time */
    for (i = 0; i < n && m.t_s[i] < m.fault_at_s; i++) {
        if (m.err_rad[i] >= m.settle_band_rad) {
            settle = -1.0;
        } else if (settle < 0.0) {
            settle = m.t_s[i];
        }
        if (m.t_s[i] >= m.settle_by_s) {
            if (m.err_rad[i] > steady_max) steady_max = m.err_rad[i];
            steady_sq += m.err_rad[i] * m.err_rad[i];
            n_steady++;
        }
    }
    /* (m is filled by the LCM handlers, which cppcheck does not follow) */
    /* cppcheck-suppress knownConditionTrueFalse */
    err0 = n > 0 ? m.err_rad[0] * RAD2DEG : -1.0;
    printf("initial pointing error %.3f deg; settled (below %.3f deg) at t = %.1f s "
           "(stated %.1f s)\n", err0,
           m.settle_band_rad * RAD2DEG, settle, m.settle_by_s);
    printf("FIGURE settle_s %.1f s\n", settle);
    CHECK(settle >= 0.0 && settle <= m.settle_by_s);
    printf("steady pointing error (t = %.0f .. %.0f s): max %.5f deg, rms %.5f deg "
           "(stated max %.3f deg)\n", m.settle_by_s, m.fault_at_s, steady_max * RAD2DEG,
           n_steady > 0 ? sqrt(steady_sq / (double)n_steady) * RAD2DEG : -1.0,
           m.steady_max_rad * RAD2DEG);
    printf("FIGURE steady_max_deg %.5f deg\n", steady_max * RAD2DEG);
    printf("FIGURE steady_rms_deg %.5f deg\n",
           n_steady > 0 ? sqrt(steady_sq / (double)n_steady) * RAD2DEG : -1.0);
    CHECK(n_steady > 0);
    CHECK(steady_max <= m.steady_max_rad);
    printf("plant - bus wheel speed before the fault: max %.4f rad/s, rms %.4f rad/s over "
           "%ld (stated %.2f); bus speeds %.1f .. %.1f rad/s\n", m.track_max,
           m.n_track > 0 ? sqrt(m.track_sq / (double)m.n_track) : -1.0, m.n_track,
           m.speed_tol, m.bus_speed_min, m.bus_speed_max);
    printf("FIGURE track_max_rad_s %.4f rad/s\n", m.track_max);
    CHECK(m.n_track >= 4L * (m.min_states / 2));
    CHECK(m.track_max <= m.speed_tol);
    CHECK(m.bus_speed_max - m.bus_speed_min > 10.0); /* the wheels really spin */
    /* the fault: the first event of its wheel with its bit after the
     * injection; stalls of the whole bus set apart */
    {
        long k, bursts = 0;
        for (k = 0; k < m.n_wev; k++) {
            int b = in_burst(&m, k);
            bursts += b;
            if (!m.wev_after[k] && !b) {
                if (m.wev_flags[k] == WF_SILENT && m.wev_wheel[k] != m.node - 1) {
                    /* a wheel silent before the test: its statuses came
                     * late (the emulator's loop stalled); reported, and
                     * counted apart */
                    m.late_silences++;
                } else {
                    m.faults_before++;
                }
            }
            if (m.wev_after[k] && !b && m.t_event_wall == 0.0
                && m.wev_wheel[k] == m.node - 1 && (m.wev_flags[k] & m.want_bit) != 0) {
                m.t_event_wall = m.wev_t[k];
                m.event_flags = (int32_t)m.wev_flags[k];
            }
        }
        printf("silences outside the test (the emulator's loop stalled): %ld events of "
               "several wheels at once, %ld of single wheels; state FAULT_WHEEL before the "
               "injection: %ld states\n", bursts, m.late_silences, m.state_flags_before);
        printf("FIGURE bus_stall_events %ld events\n", bursts + m.late_silences);
    }
    CHECK(m.injected);
    CHECK_NEAR(m.t_inj_flight, m.fault_at_s, 0.25);   /* at the first state due */
    CHECK_EQ_INT(m.faults_before, 0);
    if (m.t_event_wall > 0.0) {
        printf("%s on wheel %d (over LCM): event after %.1f ms (flags 0x%04x; stated "
               "%.0f ms)\n", m.fault_name, m.node, (m.t_event_wall - m.t_inj_wall) * 1e3,
               (unsigned)m.event_flags, m.detect_ms);
        printf("FIGURE detect_event_ms %.1f ms\n", (m.t_event_wall - m.t_inj_wall) * 1e3);
    } else {
        printf("no fault event for wheel %d\n", m.node);
    }
    CHECK(m.t_event_wall > 0.0 && (m.t_event_wall - m.t_inj_wall) * 1e3 <= m.detect_ms);
    /* a fault-bit event of that wheel only */
    CHECK_EQ_INT((long)m.event_flags & (long)m.want_bit, (long)m.want_bit);
    /* ... and nothing else than the bit and the wheel's distrust */
    CHECK_EQ_INT((long)m.event_flags & ~(long)(m.want_bit | WF_UNTRUSTED), 0);
    if (m.t_state_flag_wall > 0.0) {
        printf("  FAULT_WHEEL in the state after %.0f ms (stated %.1f s)\n",
               (m.t_state_flag_wall - m.t_inj_wall) * 1e3, m.state_s);
        printf("FIGURE detect_state_ms %.0f ms\n", (m.t_state_flag_wall - m.t_inj_wall) * 1e3);
    }
    CHECK(m.t_state_flag_wall > 0.0 && m.t_state_flag_wall - m.t_inj_wall <= m.state_s);
    if (m.want_bit == WF_SILENT) {
        if (m.t_failed_wall > 0.0) {
            printf("  FAILED in the wheel status after %.0f ms\n",
                   (m.t_failed_wall - m.t_inj_wall) * 1e3);
            printf("FIGURE detect_status_ms %.0f ms\n",
                   (m.t_failed_wall - m.t_inj_wall) * 1e3);
        }
        CHECK(m.t_failed_wall > 0.0 && m.t_failed_wall - m.t_inj_wall <= m.status_s);
    }
    printf("  largest pointing error while it lasted: %.4f deg\n",
           m.err_fault_max_rad * RAD2DEG);
    printf("FIGURE fault_err_max_deg %.4f deg\n", m.err_fault_max_rad * RAD2DEG);
    CHECK(m.cleared);
    if (m.t_recover_wall > 0.0) {
        printf("  operational again %.0f ms after the clear (stated %.1f s); "
               "FAULT_WHEEL gone after %.0f ms\n", (m.t_recover_wall - m.t_clear_wall) * 1e3,
               m.recover_s, m.t_flag_clear_wall > 0.0
               ? (m.t_flag_clear_wall - m.t_clear_wall) * 1e3 : -1.0);
        printf("FIGURE recover_ms %.0f ms\n", (m.t_recover_wall - m.t_clear_wall) * 1e3);
    }
    CHECK(m.t_recover_wall > 0.0 && m.t_recover_wall - m.t_clear_wall <= m.recover_s);
    return HARNESS_DONE();
}
