/*
 * bench.c - time per step of nadir_prop_step, configuration by
 * configuration (make bench; docs/performance.md).
 *
 *   bench [--steps N] [--sweep-steps N] [--only NAME] [--no-sweeps]
 *   bench --ir [--window N] [--only NAME]    (under callgrind: see below)
 *
 * Timing: every configuration runs 2000 warm-up steps, then N steps (10^6
 * by default) of 0.1 s, each timed alone with CLOCK_MONOTONIC (the timer's
 * own cost is measured and printed), then the same N steps again from the
 * same state timed as one batch, for the mean without the timer.  Printed
 * per configuration: mean (batch), median, 99th and 99.99th percentile and
 * maximum of the single-step times, and the kind of step that was slowest
 * ("start": a step that started the orbit integrator, which none should:
 * nadir_prop_start does it before the loop, and is timed and counted on
 * its own; "refresh": a step that moved the hourly Earth-orientation or Sun/Moon cache, "node": a step that took
 * an orbit-integrator step, "ahead": a step that evaluated a part of the
 * next node's forces, "prepare": a step that computed a part of the
 * next cache grid point, "plain": any other, where the excess is the
 * machine's, not the step's).
 *
 * --ir, run under valgrind --tool=callgrind --collect-atstart=no: the
 * instructions of single steps, exactly.  Collection is switched on for one
 * step at a time; after the first step, the steps 1000..1100 and every
 * step of a window of N steps (36 000 by default, one hour) that is not
 * "plain" the counts are dumped with the label "cfg=NAME step=K kind=KIND";
 * tools/bench-report.py reads the dumps.
 *
 * Every step must return NADIR_OK or NADIR_LIMITED; a limit reached is
 * counted and printed (the scenes are built to reach none).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scene.h"
#include "step_kind.h"

#if defined(NADIR_BENCH_CALLGRIND)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_TOGGLE_COLLECT do { } while (0)
#define CALLGRIND_DUMP_STATS_AT(s) do { (void)(s); } while (0)
#define CALLGRIND_ZERO_STATS do { } while (0)
#endif

#define DT_S 0.1
#define WARMUP_STEPS 2000
#define MAX_CFGS 64
#define NAME_LEN 48
#define IR_TYPICAL_FROM 1000
#define IR_TYPICAL_COUNT 101

typedef struct {
    char name[NAME_LEN];
    scene_opt_t o;
    int env_fixed;   /* 1: attitude environment given (no models) */
} bcfg_t;

typedef struct {
    nadir_prop_t p;
    nadir_state_t s;
    nadir_env_t env;
    int env_fixed;
    long limited, errors;
    uint32_t limit_flags;
} run_t;

static double now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int run_init(run_t *r, const bcfg_t *c)
{
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_time_t t0;
    double rr[3], v[3], q[4], w[3], ws[NADIR_MAX_WHEELS] = {0};
    size_t i;
    memset(r, 0, sizeof *r);
    scene_sc(&c->o, &sc);
    scene_cfg(&c->o, &cfg);
    if (nadir_prop_init(&r->p, &sc, &cfg) != NADIR_OK) {
        fprintf(stderr, "bench: %s: nadir_prop_init failed\n", c->name);
        return -1;
    }
    if (nadir_time_from_mjd_utc(SCENE_MJD_UTC, &t0, NULL) != NADIR_OK) {
        return -1;
    }
    scene_initial(rr, v, q, w);
    for (i = 0; i < sc.n_wheels; i++) {
        ws[i] = 0.0;
    }
    if (nadir_state_init(&r->s, &r->p, t0, rr, v, q, w, ws) != NADIR_OK) {
        fprintf(stderr, "bench: %s: nadir_state_init failed\n", c->name);
        return -1;
    }
    r->env_fixed = c->env_fixed;
    nadir_env_default(&r->env);
    r->env.density_kg_m3 = 5e-13;
    r->env.v_rel_icrf_m_s[1] = 7000.0;
    r->env.solar_flux_W_m2 = NADIR_SOLAR_FLUX_1AU_W_M2;
    return 0;
}

/* Commands of the step: the nadir-pointing controller of scene.h. */
static void command(const run_t *r, long k, nadir_cmd_t *cmd)
{
    (void)k;
    (void)scene_control(&r->p, &r->s, cmd);
}

static int step(run_t *r, const nadir_cmd_t *cmd)
{
    nadir_status_t st = nadir_prop_step(&r->p, &r->s, r->env_fixed ? &r->env : NULL,
                                        cmd, DT_S);
    if (st < 0) {
        r->errors++;
        return -1;
    }
    if (st == NADIR_LIMITED) {
        r->limited++;
        r->limit_flags |= r->s.flags;
    }
    return 0;
}

static double timer_cost_ns(void)
{
    double best = 1e9;
    int k;
    for (k = 0; k < 100000; k++) {
        double a = now_ns(), b = now_ns();
        if (b - a < best) {
            best = b - a;
        }
    }
    return best;
}

static const char *const KINDS[] = {"plain", "node", "ahead", "prepare", "refresh", "start"};
#define N_KINDS 6

static int kind_index(const char *k)
{
    int i;
    for (i = 0; i < N_KINDS; i++) {
        if (strcmp(k, KINDS[i]) == 0) {
            return i;
        }
    }
    return 0;
}

/* Median, 99th percentile and maximum of the steps of each kind: by time,
 * how much more a kind of step costs than a plain one, with the machine's
 * interruptions left in the tail where they belong. */
static void kind_stats(const char *cfg, const double *d, const unsigned char *kd, long n)
{
    double *v = malloc((size_t)n * sizeof *v);
    int i;
    long k, m;
    if (v == NULL) {
        return;
    }
    for (i = 0; i < N_KINDS; i++) {
        m = 0;
        for (k = 0; k < n; k++) {
            if (kd[k] == (unsigned char)i) {
                v[m++] = d[k];
            }
        }
        if (m == 0) {
            continue;
        }
        qsort(v, (size_t)m, sizeof *v, cmp_double);
        printf("K cfg=%s kind=%s n=%ld median_ns=%.1f p99_ns=%.1f max_ns=%.1f\n", cfg,
               KINDS[i], m, v[m / 2], v[(long)((double)m * 0.99)], v[m - 1]);
    }
    free(v);
}

static int time_cfg(const bcfg_t *c, long n, int full_stats)
{
    unsigned char *kd = NULL;
    static run_t r, r2;
    step_mark_t before;
    nadir_cmd_t cmd;
    double *d = NULL, t0, t1, worst = -1.0, tot, start_ns = 0.0, refresh_max = 0.0;
    const char *worst_kind = "plain";
    long k, worst_k = -1, slow3 = 0, nrefresh = 0;
    if (run_init(&r, c) != 0) {
        return -1;
    }
    t0 = now_ns();
    if (nadir_prop_start(&r.p, &r.s, DT_S) != NADIR_OK) {
        fprintf(stderr, "bench: %s: nadir_prop_start failed\n", c->name);
        return -1;
    }
    start_ns = now_ns() - t0;
    for (k = 0; k < WARMUP_STEPS; k++) {
        command(&r, k, &cmd);
        if (step(&r, &cmd) != 0) {
            fprintf(stderr, "bench: %s: step failed in warm-up\n", c->name);
            return -1;
        }
    }
    r2 = r;      /* the batch run repeats the same steps */
    if (full_stats) {
        d = malloc((size_t)n * sizeof *d);
        kd = malloc((size_t)n);
        if (d == NULL || kd == NULL) {
            free(d);
            free(kd);
            return -1;
        }
        for (k = 0; k < n; k++) {
            command(&r, WARMUP_STEPS + k, &cmd);
            step_mark(&r.p, &before);
            t0 = now_ns();
            if (step(&r, &cmd) != 0) {
                break;
            }
            t1 = now_ns();
            d[k] = t1 - t0;
            kd[k] = (unsigned char)kind_index(step_kind(&before, &r.p, &r.s));
            if (strcmp(KINDS[kd[k]], "refresh") == 0) {
                nrefresh++;
                if (d[k] > refresh_max) {
                    refresh_max = d[k];
                }
            }
            if (d[k] > worst) {
                worst = d[k];
                worst_k = k;
                worst_kind = KINDS[kd[k]];
            }
        }
        if (k < n) {
            fprintf(stderr, "bench: %s: step %ld failed\n", c->name, k);
            free(d);
            free(kd);
            return -1;
        }
        kind_stats(c->name, d, kd, n);
        free(kd);
        kd = NULL;
    }
    t0 = now_ns();
    for (k = 0; k < n; k++) {
        command(&r2, WARMUP_STEPS + k, &cmd);
        if (step(&r2, &cmd) != 0) {
            fprintf(stderr, "bench: %s: step %ld failed (batch)\n", c->name, k);
            free(d);
            return -1;
        }
    }
    tot = now_ns() - t0;
    if (full_stats) {
        double med, p99, p9999;
        qsort(d, (size_t)n, sizeof *d, cmp_double);
        med = d[n / 2];
        p99 = d[(long)((double)n * 0.99)];
        p9999 = d[(long)((double)n * 0.9999)];
        for (k = 0; k < n; k++) {
            if (d[k] > 3.0 * med) {
                slow3++;
            }
        }
        printf("R cfg=%s steps=%ld mean_ns=%.1f median_ns=%.1f p99_ns=%.1f "
               "p9999_ns=%.1f max_ns=%.1f worst_step=%ld worst_kind=%s over3x=%ld "
               "refresh_n=%ld refresh_max_ns=%.1f start_ns=%.1f "
               "substeps=%u limited=%ld limit_flags=0x%x\n",
               c->name, n, tot / (double)n, med, p99, p9999, worst, worst_k,
               worst_kind, slow3, nrefresh, refresh_max, start_ns, r.s.substeps, r.limited + r2.limited,
               (unsigned)(r.limit_flags | r2.limit_flags));
        free(d);
    } else {
        printf("S cfg=%s steps=%ld mean_ns=%.1f substeps=%u limited=%ld\n", c->name, n,
               tot / (double)n, r2.s.substeps, r2.limited);
    }
    fflush(stdout);
    return 0;
}

/* Instructions of single steps, under callgrind (see the top). */
static int ir_cfg(const bcfg_t *c, long window)
{
    static run_t r;
    step_mark_t before;
    nadir_cmd_t cmd;
    char label[160];
    long k;
    if (run_init(&r, c) != 0) {
        return -1;
    }
    CALLGRIND_TOGGLE_COLLECT;
    if (nadir_prop_start(&r.p, &r.s, DT_S) != NADIR_OK) {
        CALLGRIND_TOGGLE_COLLECT;
        fprintf(stderr, "bench: %s: nadir_prop_start failed\n", c->name);
        return -1;
    }
    CALLGRIND_TOGGLE_COLLECT;
    snprintf(label, sizeof label, "cfg=%s step=-1 kind=start", c->name);
    CALLGRIND_DUMP_STATS_AT(label);
    for (k = 0; k < window; k++) {
        const char *kind;
        command(&r, k, &cmd);
        step_mark(&r.p, &before);
        CALLGRIND_TOGGLE_COLLECT;
        if (step(&r, &cmd) != 0) {
            CALLGRIND_TOGGLE_COLLECT;
            fprintf(stderr, "bench: %s: step %ld failed\n", c->name, k);
            return -1;
        }
        CALLGRIND_TOGGLE_COLLECT;
        kind = step_kind(&before, &r.p, &r.s);
        if (strcmp(kind, "plain") != 0
            || (k >= IR_TYPICAL_FROM && k < IR_TYPICAL_FROM + IR_TYPICAL_COUNT)) {
            snprintf(label, sizeof label, "cfg=%s step=%ld kind=%s", c->name, k, kind);
            CALLGRIND_DUMP_STATS_AT(label);
        } else {
            CALLGRIND_ZERO_STATS;
        }
    }
    printf("I cfg=%s window=%ld limited=%ld\n", c->name, window, r.limited);
    fflush(stdout);
    return 0;
}

static int add(bcfg_t *v, int *n, const char *name, scene_opt_t o, int env_fixed)
{
    if (*n >= MAX_CFGS) {
        return -1;
    }
    snprintf(v[*n].name, NAME_LEN, "%s", name);
    v[*n].o = o;
    v[*n].env_fixed = env_fixed;
    (*n)++;
    return 0;
}

/* The full coupled step: 8x8 field, Sun and Moon, drag, radiation pressure,
 * every torque, four wheels, six surfaces, environment from the models. */
static scene_opt_t full_opt(void)
{
    scene_opt_t o;
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    o.third_bodies = 1;
    o.drag = 1;
    o.srp = 1;
    o.torques = NADIR_TORQUE_ALL;
    o.n_wheels = 4;
    o.n_surfaces = 6;
    return o;
}

static int main_cfgs(bcfg_t *v)
{
    int n = 0;
    scene_opt_t o;
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_NONE;
    add(v, &n, "attitude", o, 1);
    o.n_wheels = 4;
    add(v, &n, "attitude+wheels", o, 1);
    o.n_surfaces = 6;
    o.torques = NADIR_TORQUE_ALL;
    add(v, &n, "attitude+wheels+torques", o, 1);
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_POINT;
    add(v, &n, "orbit-point", o, 1);
    o.gravity = NADIR_GRAVITY_J2;
    add(v, &n, "orbit-j2", o, 1);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    add(v, &n, "orbit-8x8", o, 1);
    o.degree = 21;
    add(v, &n, "orbit-21x21", o, 1);
    o.degree = 36;
    add(v, &n, "orbit-36x36", o, 1);
    add(v, &n, "full", full_opt(), 0);
    return n;
}

static int sweep_cfgs(bcfg_t *v)
{
    static const int degrees[] = {2, 4, 8, 12, 16, 21, 28, 36};
    /* from 3 on, the pyramid spans all three axes (the controller needs it) */
    static const size_t wheels[] = {0, 3, 4, 6, 8};
    int n = 0;
    size_t i;
    char name[NAME_LEN];
    for (i = 0; i < sizeof degrees / sizeof degrees[0]; i++) {
        scene_opt_t o = full_opt();
        o.degree = degrees[i];
        snprintf(name, sizeof name, "full-degree-%d", degrees[i]);
        add(v, &n, name, o, 0);
    }
    for (i = 0; i <= NADIR_MAX_SURFACES; i += (i < 8) ? 2 : 4) {
        scene_opt_t o = full_opt();
        o.n_surfaces = i;
        snprintf(name, sizeof name, "full-surfaces-%zu", i);
        add(v, &n, name, o, 0);
    }
    for (i = 0; i < sizeof wheels / sizeof wheels[0]; i++) {
        scene_opt_t o = full_opt();
        o.n_wheels = wheels[i];
        snprintf(name, sizeof name, "full-wheels-%zu", wheels[i]);
        add(v, &n, name, o, 0);
    }
    return n;
}

int main(int argc, char **argv)
{
    static bcfg_t cfgs[MAX_CFGS], sweeps[MAX_CFGS];
    long steps = 1000000, sweep_steps = 100000, window = 36000;
    int ir = 0, no_sweeps = 0, i, n, ns, rc = 0;
    const char *only = NULL;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc) {
            steps = atol(argv[++i]);
        } else if (strcmp(argv[i], "--sweep-steps") == 0 && i + 1 < argc) {
            sweep_steps = atol(argv[++i]);
        } else if (strcmp(argv[i], "--window") == 0 && i + 1 < argc) {
            window = atol(argv[++i]);
        } else if (strcmp(argv[i], "--only") == 0 && i + 1 < argc) {
            only = argv[++i];
        } else if (strcmp(argv[i], "--ir") == 0) {
            ir = 1;
        } else if (strcmp(argv[i], "--no-sweeps") == 0) {
            no_sweeps = 1;
        } else {
            fprintf(stderr, "usage: bench [--steps N] [--sweep-steps N] [--only NAME] "
                            "[--no-sweeps] | --ir [--window N] [--only NAME]\n");
            return 2;
        }
    }
    if (steps < 100 || sweep_steps < 100 || window < IR_TYPICAL_FROM + IR_TYPICAL_COUNT) {
        fprintf(stderr, "bench: too few steps\n");
        return 2;
    }
    n = main_cfgs(cfgs);
    ns = sweep_cfgs(sweeps);
    if (!ir) {
        printf("T timer_ns=%.1f dt_s=%g\n", timer_cost_ns(), DT_S);
    }
    for (i = 0; i < n; i++) {
        if (only != NULL && strcmp(only, cfgs[i].name) != 0) {
            continue;
        }
        if ((ir ? ir_cfg(&cfgs[i], window) : time_cfg(&cfgs[i], steps, 1)) != 0) {
            rc = 1;
        }
    }
    for (i = 0; i < ns && !ir && !no_sweeps; i++) {
        if (only != NULL && strcmp(only, sweeps[i].name) != 0) {
            continue;
        }
        if (time_cfg(&sweeps[i], sweep_steps, 0) != 0) {
            rc = 1;
        }
    }
    return rc;
}
