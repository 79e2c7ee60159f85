/*
 * bench.c - instructions per nadir_prop_step on the board, configuration
 * by configuration (make bench-target; docs/performance.md, "On the flight
 * processors").  The configurations and the commands are those of
 * bench/bench.c (bench/scene.h); the clock is SysTick under qemu's
 * -icount shift=0: one instruction per nanosecond, NADIR_BSP_INSN_PER_TICK
 * instructions per tick, deterministic (the same image counts the same
 * every run).
 *
 * Per configuration: nadir_prop_start, timed; BENCH_WARMUP steps of 0.1 s;
 * then BENCH_STEPS steps each timed alone (the clock's own cost, measured,
 * taken off).  Printed: "R board=... cfg=... steps=N start_insn= median_insn=
 * p99_insn= max_insn= max_kind= mean_insn=", the kinds as bench/bench.c
 * names them ("plain", "node", "ahead", "prepare", "refresh").  Then
 * "L" lines: the full step over BENCH_LONG steps (one hour: the hourly
 * refresh of the Earth-orientation and Sun/Moon caches included), and "P"
 * lines: instructions per call of the main parts of a step and of the
 * double-precision arithmetic, which on the Cortex-M4F runs in software.
 * Last: the stack ever used (painted stack), "M stack_used=".
 *
 * Built with -DBENCH_ONLY=I -DBENCH_PARTS=0 -DBENCH_LONG=0 (and fewer
 * steps) it runs one configuration alone: the image that
 * tools/target-profile.py profiles by function from qemu's execution log.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bsp.h"
#include "scene.h"
#include "step_kind.h"

#ifndef BENCH_STEPS
#define BENCH_STEPS 1000
#endif
#ifndef BENCH_WARMUP
#define BENCH_WARMUP 200
#endif
#ifndef BENCH_LONG
#define BENCH_LONG 36000
#endif
#ifndef BENCH_PARTS
#define BENCH_PARTS 1
#endif
/* BENCH_ONLY=i: only the i-th configuration (the profile build) */
#ifndef BENCH_ONLY
#define BENCH_ONLY (-1)
#endif
#define DT_S 0.1

typedef struct {
    const char *name;
    scene_opt_t o;
    int env_fixed;
} cfg_t;

static nadir_prop_t g_p;
static nadir_state_t g_s;
static uint32_t g_insn[BENCH_STEPS];
static uint64_t g_overhead;
static const char *g_board;

/* the profile build: the steps between two marks (tools/target-profile.py) */
static volatile uint32_t g_mark;
static __attribute__((noinline)) void bench_mark_begin(void)
{
    g_mark++;
}
static __attribute__((noinline)) void bench_mark_end(void)
{
    g_mark += 2u;       /* not the same code as the begin mark (no folding) */
}

static uint64_t insn_now(void)
{
    return nadir_bsp_ticks() * NADIR_BSP_INSN_PER_TICK;
}

static step_mark_t g_before;

static int setup(const cfg_t *c, nadir_env_t *env)
{
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_time_t t0;
    double r[3], v[3], q[4], w[3], ws[NADIR_MAX_WHEELS];
    memset(ws, 0, sizeof ws);
    scene_sc(&c->o, &sc);
    scene_cfg(&c->o, &cfg);
    scene_initial(r, v, q, w);
    nadir_env_default(env);
    env->density_kg_m3 = 5e-13;
    env->v_rel_icrf_m_s[1] = 7000.0;
    env->solar_flux_W_m2 = NADIR_SOLAR_FLUX_1AU_W_M2;
    if (nadir_prop_init(&g_p, &sc, &cfg) != NADIR_OK
        || nadir_time_from_mjd_utc(SCENE_MJD_UTC, &t0, NULL) != NADIR_OK
        || nadir_state_init(&g_s, &g_p, t0, r, v, q, w, ws) != NADIR_OK) {
        return -1;
    }
    return 0;
}

static int one_step(const cfg_t *c, const nadir_env_t *env, uint64_t *insn)
{
    nadir_cmd_t cmd;
    uint64_t t0, t1;
    nadir_status_t st;
    (void)scene_control(&g_p, &g_s, &cmd);
    step_mark(&g_p, &g_before);
    if (BENCH_ONLY >= 0) {
        bench_mark_begin();
    }
    t0 = insn_now();
    st = nadir_prop_step(&g_p, &g_s, c->env_fixed ? env : NULL, &cmd, DT_S);
    t1 = insn_now();
    if (BENCH_ONLY >= 0) {
        bench_mark_end();
    }
    *insn = t1 - t0 > g_overhead ? t1 - t0 - g_overhead : 0u;
    return st < 0 ? -1 : 0;
}

static int cmp_u32(const void *a, const void *b)
{
    uint32_t x = *(const uint32_t *)a, y = *(const uint32_t *)b;
    return (x > y) - (x < y);
}

static int bench_cfg(const cfg_t *c)
{
    nadir_env_t env;
    uint64_t t0, start, insn, sum = 0;
    uint32_t worst = 0;
    const char *worst_kind = "plain";
    long k;
    if (setup(c, &env) != 0) {
        printf("FAIL %s: set-up\n", c->name);
        return -1;
    }
    t0 = insn_now();
    if (nadir_prop_start(&g_p, &g_s, DT_S) != NADIR_OK) {
        printf("FAIL %s: nadir_prop_start\n", c->name);
        return -1;
    }
    start = insn_now() - t0 - g_overhead;
    for (k = 0; k < BENCH_WARMUP; k++) {
        if (one_step(c, &env, &insn) != 0) {
            printf("FAIL %s: warm-up step %ld\n", c->name, k);
            return -1;
        }
    }
    for (k = 0; k < BENCH_STEPS; k++) {
        if (one_step(c, &env, &insn) != 0) {
            printf("FAIL %s: step %ld\n", c->name, k);
            return -1;
        }
        g_insn[k] = (uint32_t)insn;
        sum += insn;
        if (g_insn[k] > worst) {
            worst = g_insn[k];
            worst_kind = step_kind(&g_before, &g_p, &g_s);
        }
    }
    qsort(g_insn, BENCH_STEPS, sizeof g_insn[0], cmp_u32);
    printf("R board=%s cfg=%s steps=%d start_insn=%lu median_insn=%lu p99_insn=%lu "
           "max_insn=%lu max_kind=%s mean_insn=%lu substeps=%u\n",
           g_board, c->name, BENCH_STEPS, (unsigned long)start,
           (unsigned long)g_insn[BENCH_STEPS / 2],
           (unsigned long)g_insn[(BENCH_STEPS * 99) / 100],
           (unsigned long)worst, worst_kind, (unsigned long)(sum / BENCH_STEPS),
           (unsigned)g_s.substeps);
    return 0;
}

/* the full step over one hour: every kind of step, the worst of each */
static int bench_long(const cfg_t *c)
{
    static const char *const kinds[] = {"plain", "node", "ahead", "prepare", "refresh"};
    uint32_t worst[5] = {0, 0, 0, 0, 0};
    unsigned long n[5] = {0, 0, 0, 0, 0};
    nadir_env_t env;
    uint64_t insn, total = 0;
    long k;
    int i;
    if (setup(c, &env) != 0 || nadir_prop_start(&g_p, &g_s, DT_S) != NADIR_OK) {
        printf("FAIL long %s: set-up\n", c->name);
        return -1;
    }
    for (k = 0; k < BENCH_LONG; k++) {
        const char *kd;
        if (one_step(c, &env, &insn) != 0) {
            printf("FAIL long %s: step %ld\n", c->name, k);
            return -1;
        }
        kd = step_kind(&g_before, &g_p, &g_s);
        for (i = 0; i < 5; i++) {
            if (strcmp(kd, kinds[i]) == 0) {
                n[i]++;
                if (insn > worst[i]) {
                    worst[i] = (uint32_t)insn;
                }
            }
        }
        total += insn;
    }
    for (i = 0; i < 5; i++) {
        printf("L board=%s cfg=%s steps=%d kind=%s n=%lu max_insn=%lu\n", g_board, c->name,
               BENCH_LONG, kinds[i], n[i], (unsigned long)worst[i]);
    }
    printf("L board=%s cfg=%s steps=%d kind=all mean_insn=%lu\n", g_board, c->name,
           BENCH_LONG, (unsigned long)(total / (uint64_t)(BENCH_LONG > 0 ? BENCH_LONG : 1)));
    return 0;
}

/* ---- the parts of a step and the arithmetic ---------------------- */
#define PART_N 20
static volatile double g_sink;

static void part(const char *name, uint64_t total, unsigned long calls)
{
    printf("P board=%s part=%s insn_per_call=%lu\n", g_board, name,
           (unsigned long)(total / calls));
}

static void parts(void)
{
    static nadir_gravity_model_t model;
    volatile double a = 1.2345678901234567, b = 0.9876543210987654;
    double r[3] = {6878137.0, 1.1e6, 1.3e6}, acc[3], m[3][3], rs[3], vs[3], rm[3], vm[3];
    double rho;
    nadir_atmos_indices_t ind;
    uint64_t t0;
    int k;
    (void)nadir_gravity_load_egm2008(&model, 36);
    memset(&ind, 0, sizeof ind);
    ind.f107_sfu = 150.0;
    ind.f107a_sfu = 150.0;
    ind.ap = 15.0;

#define TIME(name, n, stmt)                         \
    do {                                            \
        t0 = insn_now();                            \
        for (k = 0; k < (n); k++) {                 \
            stmt;                                   \
        }                                           \
        part(name, insn_now() - t0 - g_overhead, (unsigned long)(n)); \
    } while (0)

    TIME("double add", 10000, g_sink = a + b);
    TIME("double multiply", 10000, g_sink = a * b);
    TIME("double divide", 10000, g_sink = a / b);
    TIME("sqrt", 10000, g_sink = sqrt(a));
    TIME("sin", 1000, g_sink = sin(a + (double)k));
    TIME("atan2", 1000, g_sink = atan2(a, b + (double)k));
    TIME("exp", 1000, g_sink = exp(a - 1e-3 * (double)k));
    TIME("gravity field 8x8", PART_N,
         (void)nadir_gravity_accel_field(&model, 8, 8, r, acc, NULL));
    TIME("gravity field 21x21", PART_N,
         (void)nadir_gravity_accel_field(&model, 21, 21, r, acc, NULL));
    TIME("gravity field 36x36", PART_N,
         (void)nadir_gravity_accel_field(&model, 36, 36, r, acc, NULL));
    TIME("Sun and Moon (series)", PART_N,
         (void)nadir_ephem_sun_moon(2460676.5, 1e-3 * (double)k, rs, vs, rm, vm));
    TIME("ICRF to ITRS (IAU 2006/2000A)", PART_N,
         (void)nadir_earth_icrf_to_itrs(2460676.5, 1e-3 * (double)k, 2460676.5,
                                        1e-3 * (double)k, 0.0, 0.0, 0.0, 0.0, m));
    TIME("density (Harris-Priester)", PART_N,
         (void)nadir_atmos_hp_density_itrs(r, rs, 4.0, &ind, &rho));
#undef TIME
}

int main(void)
{
    static cfg_t cfgs[9];
    scene_opt_t o;
    uint64_t t0;
    int n = 0, i, rc = 0;
    g_board = nadir_bsp_cpu();
    if (nadir_bsp_clock_start(1u << 24) != 0) {
        return 1;
    }
    t0 = insn_now();
    g_overhead = insn_now() - t0;
    printf("T board=%s clock_overhead_insn=%lu insn_per_tick=%u\n", g_board,
           (unsigned long)g_overhead, (unsigned)NADIR_BSP_INSN_PER_TICK);
    memset(&o, 0, sizeof o);
    cfgs[n].name = "attitude"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.n_wheels = 4;
    cfgs[n].name = "attitude+wheels"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.n_surfaces = 6;
    o.torques = NADIR_TORQUE_ALL;
    cfgs[n].name = "attitude+wheels+torques"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_POINT;
    cfgs[n].name = "orbit-point"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.gravity = NADIR_GRAVITY_J2;
    cfgs[n].name = "orbit-j2"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    cfgs[n].name = "orbit-8x8"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.degree = 21;
    cfgs[n].name = "orbit-21x21"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    o.degree = 36;
    cfgs[n].name = "orbit-36x36"; cfgs[n].o = o; cfgs[n++].env_fixed = 1;
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    o.third_bodies = 1;
    o.drag = 1;
    o.srp = 1;
    o.torques = NADIR_TORQUE_ALL;
    o.n_wheels = 4;
    o.n_surfaces = 6;
    cfgs[n].name = "full"; cfgs[n].o = o; cfgs[n++].env_fixed = 0;
    for (i = 0; i < n; i++) {
        if ((BENCH_ONLY < 0 || i == BENCH_ONLY) && bench_cfg(&cfgs[i]) != 0) {
            rc = 1;
        }
    }
    if (BENCH_PARTS) {
        parts();
    }
    if (BENCH_LONG > 0 && bench_long(&cfgs[n - 1]) != 0) {
        rc = 1;
    }
    printf("M board=%s stack_used=%u stack_size=%u\n", g_board,
           (unsigned)nadir_bsp_stack_used(), (unsigned)nadir_bsp_stack_size());
    return rc;
}
