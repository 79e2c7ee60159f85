/*
 * loop.c - a 10 Hz flight loop on the Cortex-M7 board (and, built with
 * -DLOOP_HOST, the same loop on the host for comparison): SysTick paces
 * the cycles; each cycle runs the nadir-pointing controller of
 * bench/scene.h, the wheel model of src/fsw (torque mode, limits and
 * command timeout as nadir-fsw uses it), and nadir_prop_step with the
 * environment from the core's models, for one orbit of the scene of
 * bench/scene.h (500 km, 51.6 deg; 8x8 field, Sun, Moon, drag, radiation
 * pressure, every torque, four wheels in a pyramid, six plates).
 *
 * The deadline monitor: a cycle overruns when the SysTick period it began
 * in has ended before its work has; overruns are counted and printed, with
 * the instructions of the median and the worst cycle.
 *
 * The painted stack: the depth of nadir_prop_start (the orbit integrator's
 * start-up, the deepest path of the core) and of the cycles, each from a
 * fresh paint below main's frame, against `make stack`'s static bound.
 *
 * Output, last lines: "S key=value ..." (settling time, the steady pointing
 * error's RMS and maximum over the second half of the orbit, the wheel
 * speed range, the cycle statistics), then "N passed, N failed" over the
 * loop's own checks (every step succeeded, no overrun, the attitude
 * settled).  tools/target-loop.sh compares the target's summary with the
 * host's.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scene.h"
#include "wheel_model.h"

#ifndef LOOP_HOST
#include "bsp.h"
#endif

#define LOOP_HZ 10u
#define LOOP_DT_S 0.1
/** Settled: the pointing error below this, deg, from then on. */
#define SETTLE_DEG 0.1
#define DEG (180.0 / 3.14159265358979323846)
#define MAX_CYCLES 60000u

static nadir_prop_t g_p;
static nadir_state_t g_s;
static nadir_wheel_model_t g_wm;
#ifndef LOOP_HOST
/* cycles by their length in SysTick ticks (the clock's resolution): the
 * median without keeping every cycle; longer ones count in the last bin */
#define HIST_TICKS 16384u
static uint16_t g_hist[HIST_TICKS];
#endif

static unsigned long g_pass, g_fail;
static void check(int ok, const char *what)
{
    if (ok) {
        g_pass++;
    } else {
        g_fail++;
        printf("FAIL loop: %s\n", what);
    }
}

#ifndef LOOP_HOST
static uint32_t hist_median_insn(uint32_t n)
{
    uint32_t b, seen = 0;
    for (b = 0; b < HIST_TICKS; b++) {       /* bound: HIST_TICKS */
        seen += g_hist[b];
        if (seen > n / 2u) {
            break;
        }
    }
    return b * NADIR_BSP_INSN_PER_TICK;
}
#endif

int main(void)
{
    scene_opt_t o;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_time_t t0;
    nadir_wheel_if_t wif;
    double r[3], v[3], q[4], w[3], ws[NADIR_MAX_WHEELS];
    double a_m, period_s, settle_s = 0.0, sum2 = 0.0, emax = 0.0;
    double wmin = 1e300, wmax = -1e300;
    uint32_t k, ncycles, nsteady = 0, seq = 0;
    unsigned long errors = 0;
    size_t i;
#ifndef LOOP_HOST
    uint64_t c0, c1;
    uint32_t worst = 0;
    unsigned long overruns = 0;
    size_t in_use, cycle_stack, start_stack;
#endif

    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    o.third_bodies = 1;
    o.drag = 1;
    o.srp = 1;
    o.torques = NADIR_TORQUE_ALL;
    o.n_wheels = 4;
    o.n_surfaces = 6;
    memset(ws, 0, sizeof ws);
    scene_sc(&o, &sc);
    scene_cfg(&o, &cfg);
    scene_initial(r, v, q, w);
    a_m = 6378137.0 + SCENE_ALT_M;
    period_s = 2.0 * 3.14159265358979323846 * sqrt(a_m * a_m * a_m / NADIR_GM_EARTH_M3_S2);
    ncycles = (uint32_t)ceil(period_s * (double)LOOP_HZ);
    if (ncycles > MAX_CYCLES
        || nadir_prop_init(&g_p, &sc, &cfg) != NADIR_OK
        || nadir_time_from_mjd_utc(SCENE_MJD_UTC, &t0, NULL) != NADIR_OK
        || nadir_state_init(&g_s, &g_p, t0, r, v, q, w, ws) != NADIR_OK
        || nadir_wheel_model_init(&g_wm, &sc) != 0) {
        printf("FAIL loop: set-up\n");
        return 1;
    }
#ifndef LOOP_HOST
    in_use = nadir_bsp_stack_repaint();
#endif
    if (nadir_prop_start(&g_p, &g_s, LOOP_DT_S) != NADIR_OK) {
        printf("FAIL loop: nadir_prop_start\n");
        return 1;
    }
#ifndef LOOP_HOST
    start_stack = nadir_bsp_stack_used() - in_use;
#endif
    wif = nadir_wheel_model_if(&g_wm);
#ifndef LOOP_HOST
    if (nadir_bsp_clock_start(NADIR_BSP_CPU_HZ / LOOP_HZ) != 0) {
        return 1;
    }
    printf("loop on %s: %u cycles of %g s (one orbit, %.1f s), paced by SysTick\n",
           nadir_bsp_cpu(), (unsigned)ncycles, LOOP_DT_S, period_s);
    /* the stack below this frame, from here on: the cycles' own depth */
    in_use = nadir_bsp_stack_repaint();
#else
    printf("loop on the host: %u cycles of %g s (one orbit, %.1f s)\n", (unsigned)ncycles,
           LOOP_DT_S, period_s);
#endif
    for (k = 0; k < ncycles; k++) {          /* bound: ncycles <= MAX_CYCLES */
        nadir_cmd_t want, cmd;
        nadir_wheel_cmd_t wc;
        nadir_wheel_status_t st[NADIR_MAX_WHEELS];
        double err_deg, tk_s = (double)k * LOOP_DT_S;
        uint64_t now_ns = (uint64_t)k * 100000000u;
#ifndef LOOP_HOST
        uint32_t period = nadir_bsp_periods();
        c0 = nadir_bsp_ticks();
#endif
        /* controller: wheel motor torques and the dumping torque */
        err_deg = scene_control(&g_p, &g_s, &want) * DEG;
        memset(&wc, 0, sizeof wc);
        wc.n = sc.n_wheels;
        wc.seq = ++seq;
        wc.timeout_s = 0.5;
        for (i = 0; i < sc.n_wheels; i++) {
            wc.sp[i].mode = NADIR_WHEEL_MODE_TORQUE;
            wc.sp[i].setpoint = want.wheel_torque_N_m[i];
        }
        /* the wheels: what each applies, within its limits */
        memset(&cmd, 0, sizeof cmd);
        if (wif.command(wif.ctx, &wc, now_ns) != 0
            || wif.poll(wif.ctx, now_ns, st, sc.n_wheels) != 0) {
            errors++;
        }
        for (i = 0; i < sc.n_wheels; i++) {
            cmd.wheel_torque_N_m[i] = st[i].torque_N_m;
        }
        memcpy(cmd.torque_body_N_m, want.torque_body_N_m, sizeof cmd.torque_body_N_m);
        /* the propagator: the plant */
        if (nadir_prop_step(&g_p, &g_s, NULL, &cmd, LOOP_DT_S) < 0
            || nadir_wheel_model_set_speeds(&g_wm, g_s.wheel_speed_rad_s) != 0) {
            errors++;
        }
#ifndef LOOP_HOST
        c1 = nadir_bsp_ticks();
        g_hist[c1 - c0 < HIST_TICKS ? (size_t)(c1 - c0) : HIST_TICKS - 1u]++;
        if ((uint32_t)((c1 - c0) * NADIR_BSP_INSN_PER_TICK) > worst) {
            worst = (uint32_t)((c1 - c0) * NADIR_BSP_INSN_PER_TICK);
        }
        if (nadir_bsp_periods() != period) {
            overruns++;
        }
#endif
        /* the summary's figures */
        if (!(err_deg < SETTLE_DEG)) {
            settle_s = tk_s + LOOP_DT_S;
        }
        if (k >= ncycles / 2u) {
            sum2 += err_deg * err_deg;
            nsteady++;
            if (err_deg > emax) {
                emax = err_deg;
            }
        }
        for (i = 0; i < sc.n_wheels; i++) {
            if (g_s.wheel_speed_rad_s[i] < wmin) {
                wmin = g_s.wheel_speed_rad_s[i];
            }
            if (g_s.wheel_speed_rad_s[i] > wmax) {
                wmax = g_s.wheel_speed_rad_s[i];
            }
        }
#ifndef LOOP_HOST
        nadir_bsp_wait_period(period);
#endif
    }
#ifndef LOOP_HOST
    cycle_stack = nadir_bsp_stack_used() - in_use;
#endif
    printf("S cycles=%u errors=%lu settle_s=%.1f rms_deg=%.17g max_deg=%.17g "
           "wheel_min_rad_s=%.17g wheel_max_rad_s=%.17g r_final_m=%.17g\n",
           (unsigned)ncycles, errors, settle_s, sqrt(sum2 / (double)nsteady), emax, wmin,
           wmax, nadir_vec3_norm(g_s.pos[NADIR_FRAME_ICRF].r_m));
#ifndef LOOP_HOST
    printf("C board=%s overruns=%lu median_cycle_insn=%lu max_cycle_insn=%lu "
           "budget_insn=%lu stack_used=%u stack_size=%u cycle_stack=%u start_stack=%u\n",
           nadir_bsp_cpu(), overruns, (unsigned long)hist_median_insn(ncycles),
           (unsigned long)worst,
           (unsigned long)(NADIR_BSP_CPU_HZ / LOOP_HZ),
           (unsigned)nadir_bsp_stack_used(), (unsigned)nadir_bsp_stack_size(),
           (unsigned)cycle_stack, (unsigned)start_stack);
    check(overruns == 0u, "no cycle overran its 100 ms period");
#endif
    check(errors == 0u, "every step, command and poll succeeded");
    check(settle_s < period_s / 2.0, "settled within the first half orbit");
    printf("%lu passed, %lu failed\n", g_pass, g_fail);
    return g_fail == 0u ? 0 : 1;
}
