/*
 * test_lcm_latency.c - the command-latency percentiles of the bridge
 * (nadir_bridge_latency_pct): on every distribution swept below, p50 <= p99
 * <= max (a p99 above the maximum, the top bin's centre, was printed by
 * nadir-fsw and the SIL summary), and each percentile within half a bin
 * (2^(1/32) - 1 = 2.2 %) of the exact percentile of the samples, with the
 * worst error measured logged.  Distributions: one sample, all equal, two
 * values, uniform, log-uniform over 1 ns .. 1 h, a tail of outliers, the
 * limits (1 ns, 1 h) and values out of range (ignored, nothing changes).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bridge.h"
#include "harness.h"

#define N_MAX 20000
static nadir_bridge_t g_b;
static int64_t g_v[N_MAX];
static double g_worst;

static int cmp64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return x < y ? -1 : x > y;
}

/* exact percentile as the bridge defines it: the ceil(p n)-th smallest */
static double exact(const int64_t *v, size_t n, double p)
{
    size_t k = (size_t)ceil(p * (double)n);
    if (k < 1) {
        k = 1;
    }
    return (double)v[k - 1] * 1e-9;
}

static uint64_t g_rng = 88172645463325252ULL;
static double urand(void)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 7;
    g_rng ^= g_rng << 17;
    return (double)(g_rng >> 11) * (1.0 / 9007199254740992.0);
}

static void check_dist(const char *name, size_t n)
{
    size_t i;
    double p50, p99, mx, e50, e99, r50, r99;
    memset(&g_b, 0, sizeof g_b);
    for (i = 0; i < n; i++) {
        nadir_bridge_latency_record_ns(&g_b, g_v[i]);
    }
    qsort(g_v, n, sizeof g_v[0], cmp64);
    p50 = nadir_bridge_latency_pct(&g_b, 0.50);
    p99 = nadir_bridge_latency_pct(&g_b, 0.99);
    mx = g_b.lat_max_s;
    e50 = exact(g_v, n, 0.50);
    e99 = exact(g_v, n, 0.99);
    r50 = fabs(p50 / e50 - 1.0);
    r99 = fabs(p99 / e99 - 1.0);
    printf("%-22s n %5zu  p50 %.6g s (exact %.6g, %.2f %%)  p99 %.6g s (exact %.6g, "
           "%.2f %%)  max %.6g s\n", name, n, p50, e50, 100 * r50, p99, e99, 100 * r99, mx);
    CHECK_EQ_INT(g_b.n_lat, n);
    CHECK(p50 <= p99);
    CHECK(p99 <= mx);
    CHECK(mx == (double)g_v[n - 1] * 1e-9);
    CHECK(r50 <= 0.0219);
    CHECK(r99 <= 0.0219);
    if (r50 > g_worst) {
        g_worst = r50;
    }
    if (r99 > g_worst) {
        g_worst = r99;
    }
}

int main(void)
{
    size_t i, n;
    int k;
    double base;

    /* one sample, many values of it: the top bin's centre was above it
       for about half of them */
    for (k = 0; k < 200; k++) {
        g_v[0] = (int64_t)(1000.0 * exp2(10.0 * urand())) + 1;
        memset(&g_b, 0, sizeof g_b);
        nadir_bridge_latency_record_ns(&g_b, g_v[0]);
        CHECK(nadir_bridge_latency_pct(&g_b, 0.99) <= g_b.lat_max_s);
        CHECK_NEAR(nadir_bridge_latency_pct(&g_b, 0.99), g_b.lat_max_s, 0.0219 * g_b.lat_max_s);
    }
    printf("one sample: 200 values, p99 never above the maximum\n");

    g_v[0] = 123456;
    check_dist("one sample", 1);
    for (i = 0; i < 1000; i++) {
        g_v[i] = 250000;
    }
    check_dist("all equal", 1000);
    for (i = 0; i < 1000; i++) {
        g_v[i] = i < 989 ? 100000 : 900000;
    }
    check_dist("two values, 1.1 % high", 1000);
    for (i = 0; i < 1000; i++) {
        g_v[i] = i < 995 ? 100000 : 900000;
    }
    check_dist("two values, 0.5 % high", 1000);
    for (k = 0; k < 20; k++) {
        n = 10 + (size_t)(urand() * (N_MAX - 10));
        base = 1e3 * exp2(20.0 * urand());
        for (i = 0; i < n; i++) {
            g_v[i] = (int64_t)(base * (1.0 + urand()));
        }
        check_dist("uniform", n);
    }
    for (k = 0; k < 20; k++) {
        n = 10 + (size_t)(urand() * (N_MAX - 10));
        for (i = 0; i < n; i++) {
            g_v[i] = (int64_t)exp2(41.7 * urand());   /* 1 ns .. ~1 h */
            if (g_v[i] < 1) {
                g_v[i] = 1;
            }
        }
        check_dist("log-uniform 1 ns..1 h", n);
    }
    for (k = 0; k < 20; k++) {
        n = 200 + (size_t)(urand() * (N_MAX - 200));
        for (i = 0; i < n; i++) {
            g_v[i] = urand() < 0.98 ? (int64_t)(50000 + 10000 * urand())
                                    : (int64_t)(5e6 * (1.0 + urand()));
        }
        check_dist("2 % outliers", n);
    }
    g_v[0] = 1;
    g_v[1] = INT64_C(3600000000000);
    check_dist("the limits", 2);

    /* out of range: ignored, the histogram unchanged */
    {
        static nadir_bridge_t before;
        static const int64_t bad[] = {-1, INT64_MIN, INT64_C(3600000000001), INT64_MAX};
        memcpy(&before, &g_b, sizeof g_b);
        for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
            nadir_bridge_latency_record_ns(&g_b, bad[i]);
        }
        CHECK(memcmp(&before, &g_b, sizeof g_b) == 0);
    }
    memset(&g_b, 0, sizeof g_b);
    CHECK(nadir_bridge_latency_pct(&g_b, 0.99) == 0.0);
    printf("worst percentile error measured: %.3f %% (bound 2.19 %%)\n", 100 * g_worst);
    return HARNESS_DONE();
}
