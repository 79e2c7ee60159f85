/*
 * test_gravity.c - point mass, zonal J2..J6, spherical-harmonic field,
 * EGM2008 table and the ICGEM parser.
 *
 * Reference data: tests/data/gravity/ref_field.h, a 50-digit mpmath
 * evaluation of the compiled-in EGM2008 table from the definition of the
 * Legendre functions (tests/data/gravity/make_reference.py).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "fixtures.h"
#include "harness.h"
#include "nadir/gravity.h"

#include "data/gravity/ref_field.h"

#define SENTINEL 12345.678

#if NADIR_MAX_GRAVITY_DEGREE >= NADIR_GRAVITY_EGM2008_DEGREE

static nadir_gravity_model_t g_model;   /* large: kept off the stack */
static nadir_gravity_model_t g_model2;
static nadir_gfc_parser_t g_parser;

static void fill_sentinel(double a[3], double *u)
{
    a[0] = a[1] = a[2] = SENTINEL;
    *u = SENTINEL;
}

static int untouched(const double a[3], double u)
{
    return a[0] == SENTINEL && a[1] == SENTINEL && a[2] == SENTINEL &&
           u == SENTINEL;
}

/* ------------------------------------------------------------------ */

static void test_point_mass(void)
{
    double a[3], u, r[3] = {2.0, 0.0, 0.0};
    double r2[3] = {3.0, 4.0, 0.0};
    double bad[3] = {1.0, NAN, 0.0};
    double inf[3] = {INFINITY, 0.0, 0.0};
    double zero[3] = {0.0, 0.0, 0.0};
    double far[3] = {0.0, 2.0e150, 0.0};
    int i;

    /* Exact cases: every operation is exact or rounds to the exact value. */
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(4.0, r, a, &u), NADIR_OK);
    CHECK_NEAR(a[0], -1.0, 0.0);
    CHECK_NEAR(a[1], 0.0, 0.0);
    CHECK_NEAR(a[2], 0.0, 0.0);
    CHECK_NEAR(u, 2.0, 0.0);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(125.0, r2, a, &u), NADIR_OK);
    CHECK_NEAR(a[0], -3.0, 0.0);
    CHECK_NEAR(a[1], -4.0, 0.0);
    CHECK_NEAR(u, 25.0, 0.0);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(125.0, r2, a, NULL),
                 NADIR_OK);

    /* Against the n = 0 term of the reference at every point. */
    for (i = 0; i < REF_NPOINTS; i++) {
        CHECK_EQ_INT(nadir_gravity_accel_point_mass(3.986004415e14, ref_r[i],
                                                    a, &u), NADIR_OK);
        CHECK(fx_dist3(a, ref_central[i]) <= 4.0 * DBL_EPSILON *
                                              fx_norm3(ref_central[i]));
    }

    /* Aliasing a = r. */
    {
        double v[3] = {3.0, 4.0, 0.0};
        CHECK_EQ_INT(nadir_gravity_accel_point_mass(125.0, v, v, NULL),
                     NADIR_OK);
        CHECK_NEAR(v[0], -3.0, 0.0);
        CHECK_NEAR(v[1], -4.0, 0.0);
    }

    /* Errors leave the outputs untouched. */
    fill_sentinel(a, &u);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, NULL, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, r, NULL, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(NAN, r, a, &u), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(INFINITY, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(0.0, r, a, &u), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(-1.0, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, bad, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, inf, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, zero, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(1.0, far, a, &u),
                 NADIR_ERANGE);
    CHECK(untouched(a, u));
}

/* ------------------------------------------------------------------ */

/* EGM2008 to degree 6 with every m > 0 term removed, and its J_n. */
static void zonal_model(nadir_gravity_model_t *m, double j[5])
{
    int n, k;
    CHECK_EQ_INT(nadir_gravity_load_egm2008(m, 6), NADIR_OK);
    for (n = 1; n <= 6; n++) {
        for (k = 1; k <= n; k++) {
            m->c[NADIR_GRAVITY_INDEX(n, k)] = 0.0;
            m->s[NADIR_GRAVITY_INDEX(n, k)] = 0.0;
        }
    }
    for (n = 2; n <= 6; n++) {
        j[n - 2] = -sqrt(2.0 * n + 1.0) * m->c[NADIR_GRAVITY_INDEX(n, 0)];
    }
}

static void test_zonal(void)
{
    double j[5], a[3], b[3], c[3], u, ub, uc;
    double worst_field = 0.0, worst_ref = 0.0, worst_ref_pert = 0.0;
    double r[3] = {7.0e6, 0.0, 1.0e6};
    double bad[3] = {7.0e6, NAN, 0.0};
    double low[3] = {3.0e6, 0.0, 0.0};
    double far[3] = {2.0e150, 0.0, 0.0};
    double jbad[5] = {1e-3, NAN, 0.0, 0.0, 0.0};
    const double re = 6378136.3;
    double gm;
    int i, d;

    zonal_model(&g_model, j);
    gm = g_model.gm_m3_s2;
    /* EGM2008 tide-free J2 = -sqrt(5) Cbar20 */
    CHECK_NEAR(j[0], 1.0826261738522e-3, 1e-16);

    for (i = 0; i < REF_NPOINTS; i++) {
        /* Closed form J2..J6 against the general field on the zonal-only
         * model, with every order (zero terms) and with order 0. */
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, ref_r[i], a, &u),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 6, 6, ref_r[i], b,
                                               &ub), NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 6, 0, ref_r[i], c,
                                               &uc), NADIR_OK);
        if (fx_dist3(a, b) / fx_norm3(b) > worst_field) {
            worst_field = fx_dist3(a, b) / fx_norm3(b);
        }
        CHECK(fx_dist3(a, b) <= 4.0 * DBL_EPSILON * fx_norm3(b));
        CHECK(fx_dist3(b, c) <= 4.0 * DBL_EPSILON * fx_norm3(b));
        CHECK_REL(u, ub, 4.0 * DBL_EPSILON);
        CHECK_REL(uc, ub, 4.0 * DBL_EPSILON);
        /* And against the 50-digit reference (case 4: degree 6, order 0). */
        {
            double ref_pert[3], e = fx_dist3(a, ref_a[4][i]);
            ref_pert[0] = ref_a[4][i][0] - ref_central[i][0];
            ref_pert[1] = ref_a[4][i][1] - ref_central[i][1];
            ref_pert[2] = ref_a[4][i][2] - ref_central[i][2];
            if (e / fx_norm3(ref_a[4][i]) > worst_ref) {
                worst_ref = e / fx_norm3(ref_a[4][i]);
            }
            if (fx_norm3(ref_r[i]) < 2.0 * re &&
                e / fx_norm3(ref_pert) > worst_ref_pert) {
                worst_ref_pert = e / fx_norm3(ref_pert);
            }
            CHECK(e <= 1e-15 * fx_norm3(ref_a[4][i]));
            CHECK_REL(u, ref_u[4][i], 1e-15);
        }
    }
    printf("zonal J2..J6: max |a - field| / |a| = %.2e, vs 50-digit "
           "reference: %.2e of |a|, %.2e of |a - central| within 2 R\n",
           worst_field, worst_ref, worst_ref_pert);

    /* Lower degrees: J2 only equals the field of degree 2, order 0; degree
     * 0 and 1 are the point mass and need no j. */
    for (d = 0; d <= 6; d++) {
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, d, r, a, &u),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, d, 0, r, b, &ub),
                     NADIR_OK);
        CHECK(fx_dist3(a, b) <= 4.0 * DBL_EPSILON * fx_norm3(b));
        CHECK_REL(u, ub, 4.0 * DBL_EPSILON);
    }
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, NULL, 1, r, a, NULL),
                 NADIR_OK);

    /* Symmetry about the polar axis: turning r by 90 deg turns a. */
    {
        double r1[3] = {6.9e6, 1.2e6, 2.1e6}, r2[3], a1[3], a2[3];
        r2[0] = -r1[1];
        r2[1] = r1[0];
        r2[2] = r1[2];
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, r1, a1, NULL),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, r2, a2, NULL),
                     NADIR_OK);
        CHECK_NEAR(a2[0], -a1[1], 4.0 * DBL_EPSILON * fx_norm3(a1));
        CHECK_NEAR(a2[1], a1[0], 4.0 * DBL_EPSILON * fx_norm3(a1));
        CHECK_NEAR(a2[2], a1[2], 4.0 * DBL_EPSILON * fx_norm3(a1));
    }

    /* Aliasing a = r. */
    {
        double v[3] = {7.0e6, 0.0, 1.0e6};
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, r, a, NULL),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, v, v, NULL),
                     NADIR_OK);
        CHECK(v[0] == a[0] && v[1] == a[1] && v[2] == a[2]);
    }

    fill_sentinel(a, &u);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, NULL, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, r, NULL, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, NULL, 2, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, -1, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 7, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(NAN, re, j, 6, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(-gm, re, j, 6, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, INFINITY, j, 6, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, 0.0, j, 6, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, jbad, 6, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, bad, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, low, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, j, 6, far, a, &u),
                 NADIR_ERANGE);
    CHECK(untouched(a, u));
    /* J3 NaN is not read for degree 2. */
    CHECK_EQ_INT(nadir_gravity_accel_zonal(gm, re, jbad, 2, r, a, &u),
                 NADIR_OK);
}

/* ------------------------------------------------------------------ */

static void test_field_reference(void)
{
    int ci, i;

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 36), NADIR_OK);
    for (ci = 0; ci < REF_NCASES; ci++) {
        double worst = 0.0, worst_pert = 0.0, worst_u = 0.0, worst_abs = 0.0;
        for (i = 0; i < REF_NPOINTS; i++) {
            double a[3], u, pert[3], e;
            CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, ref_degree[ci],
                                                   ref_order[ci], ref_r[i],
                                                   a, &u), NADIR_OK);
            pert[0] = ref_a[ci][i][0] - ref_central[i][0];
            pert[1] = ref_a[ci][i][1] - ref_central[i][1];
            pert[2] = ref_a[ci][i][2] - ref_central[i][2];
            e = fx_dist3(a, ref_a[ci][i]);
            /* The target: 1e-12 of |a|.  (Measured: a few 1e-16.) */
            CHECK(e <= 1e-12 * fx_norm3(ref_a[ci][i]));
            /* Tighter, to catch a regression long before the target. */
            CHECK(e <= 1e-15 * fx_norm3(ref_a[ci][i]));
            CHECK_REL(u, ref_u[ci][i], 1e-15);
            if (e / fx_norm3(ref_a[ci][i]) > worst) {
                worst = e / fx_norm3(ref_a[ci][i]);
            }
            /* Relative to the non-central part, where it is not tiny
             * (within 2 R; far out it falls below the rounding of |a|). */
            if (fx_norm3(ref_r[i]) < 2.0 * 6378136.3 &&
                e / fx_norm3(pert) > worst_pert) {
                worst_pert = e / fx_norm3(pert);
            }
            if (e > worst_abs) {
                worst_abs = e;
            }
            if (fabs(u - ref_u[ci][i]) / fabs(ref_u[ci][i]) > worst_u) {
                worst_u = fabs(u - ref_u[ci][i]) / fabs(ref_u[ci][i]);
            }
        }
        printf("field %2dx%-2d vs 50-digit reference, %d points: max error "
               "%.2e of |a| (%.2e m/s^2), %.2e of |a - central| within 2 R, "
               "potential %.2e\n", ref_degree[ci], ref_order[ci], REF_NPOINTS,
               worst, worst_abs, worst_pert, worst_u);
    }
}

static void test_field_properties(void)
{
    double a[3], b[3], u, up, um, r[3] = {-2.1e6, 4.3e6, 4.9e6};
    double h = 2.0;
    int k;

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 36), NADIR_OK);

    /* a = grad U: 4th-order central differences of U (h = 2 m). */
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, r, a, &u),
                 NADIR_OK);
    for (k = 0; k < 3; k++) {
        double q[3], u2p, u2m;
        q[0] = r[0];
        q[1] = r[1];
        q[2] = r[2];
        q[k] = r[k] + h;
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, q, b, &up),
                     NADIR_OK);
        q[k] = r[k] - h;
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, q, b, &um),
                     NADIR_OK);
        q[k] = r[k] + 2.0 * h;
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, q, b, &u2p),
                     NADIR_OK);
        q[k] = r[k] - 2.0 * h;
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, q, b, &u2m),
                     NADIR_OK);
        CHECK_NEAR((8.0 * (up - um) - (u2p - u2m)) / (12.0 * h), a[k], 1e-7);
    }

    /* The potential is optional; a may alias r. */
    {
        double v[3] = {-2.1e6, 4.3e6, 4.9e6};
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, v, v, NULL),
                     NADIR_OK);
        CHECK(v[0] == a[0] && v[1] == a[1] && v[2] == a[2]);
    }

    /* Degree 0 is the point mass of Cbar_00 = 1. */
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 0, 0, r, a, &u),
                 NADIR_OK);
    CHECK_EQ_INT(nadir_gravity_accel_point_mass(g_model.gm_m3_s2, r, b, &up),
                 NADIR_OK);
    CHECK(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
    CHECK_NEAR(u, up, 0.0);

    /* Continuity over the pole: 1 mm off the axis at 7000 km. */
    {
        double p0[3] = {0.0, 0.0, 7.0e6}, p1[3] = {1e-3, 0.0, 7.0e6};
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, p0, a, NULL),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 36, 36, p1, b, NULL),
                     NADIR_OK);
        CHECK(fx_dist3(a, b) <= 1e-8 * fx_norm3(a));
    }
}

static void test_field_errors(void)
{
    double a[3], u, r[3] = {7.0e6, 0.0, 0.0};
    double bad[3] = {7.0e6, 0.0, INFINITY};
    double low[3] = {0.0, 3.0e6, 0.0};
    double far[3] = {0.0, 0.0, -2.0e150};

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 20), NADIR_OK);
    g_model2 = g_model;
    fill_sentinel(a, &u);
    CHECK_EQ_INT(nadir_gravity_accel_field(NULL, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, NULL, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, r, NULL, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, -1, 0, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 21, 21, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, -1, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 9, r, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, bad, a, &u),
                 NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, low, a, &u),
                 NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, far, a, &u),
                 NADIR_ERANGE);
    g_model2.gm_m3_s2 = NAN;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    g_model2.gm_m3_s2 = 0.0;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    g_model2.gm_m3_s2 = g_model.gm_m3_s2;
    g_model2.radius_m = -1.0;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    g_model2.radius_m = INFINITY;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    g_model2.radius_m = g_model.radius_m;
    g_model2.degree = NADIR_MAX_GRAVITY_DEGREE + 1;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 8, 8, r, a, &u),
                 NADIR_EINVAL);
    g_model2.degree = -1;
    CHECK_EQ_INT(nadir_gravity_accel_field(&g_model2, 0, 0, r, a, &u),
                 NADIR_EINVAL);
    CHECK(untouched(a, u));
}

/* ------------------------------------------------------------------ */

static void test_egm2008(void)
{
    int n, m, bad = 0;

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 36), NADIR_OK);
    CHECK(strcmp(g_model.name, "EGM2008") == 0);
    CHECK_NEAR(g_model.gm_m3_s2, 3.986004415e14, 0.0);
    CHECK_NEAR(g_model.radius_m, 6378136.3, 0.0);
    CHECK_EQ_INT(g_model.degree, 36);
    CHECK_EQ_INT(g_model.tide_system, NADIR_TIDE_FREE);
    /* Spot values from the EGM2008 file. */
    CHECK_NEAR(g_model.c[0], 1.0, 0.0);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(1, 0)], 0.0, 0.0);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(2, 0)], -0.484165143790815e-03,
               0.0);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(2, 2)], 0.243938357328313e-05,
               0.0);
    CHECK_NEAR(g_model.s[NADIR_GRAVITY_INDEX(2, 2)], -0.140027370385934e-05,
               0.0);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(5, 5)], 0.174811795496002e-06,
               0.0);
    CHECK_NEAR(g_model.s[NADIR_GRAVITY_INDEX(36, 36)], -5.80843547946271e-09,
               0.0);
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model), NADIR_OK);

    /* Truncation leaves zeros beyond the degree. */
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 8), NADIR_OK);
    CHECK_EQ_INT(g_model.degree, 8);
    for (n = 9; n <= NADIR_MAX_GRAVITY_DEGREE; n++) {
        for (m = 0; m <= n; m++) {
            if (g_model.c[NADIR_GRAVITY_INDEX(n, m)] != 0.0 ||
                g_model.s[NADIR_GRAVITY_INDEX(n, m)] != 0.0) {
                bad++;
            }
        }
    }
    CHECK_EQ_INT(bad, 0);
    CHECK_NEAR(g_model.s[NADIR_GRAVITY_INDEX(8, 8)], 0.120551889384997e-06,
               0.0);

    g_model2 = g_model;
    CHECK_EQ_INT(nadir_gravity_load_egm2008(NULL, 8), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, -1), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 37), NADIR_ERANGE);
#if NADIR_MAX_GRAVITY_DEGREE < NADIR_GRAVITY_EGM2008_DEGREE
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 36), NADIR_ELIMIT);
#endif
    CHECK(memcmp(&g_model, &g_model2, sizeof g_model) == 0);
}

static void test_check_model(void)
{
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 10), NADIR_OK);
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model), NADIR_OK);
    CHECK_EQ_INT(nadir_gravity_check_model(NULL), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.gm_m3_s2 = -1.0;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.radius_m = NAN;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.degree = -1;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2.degree = NADIR_MAX_GRAVITY_DEGREE + 1;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.c[NADIR_GRAVITY_INDEX(7, 3)] = NAN;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.s[NADIR_GRAVITY_INDEX(10, 10)] = INFINITY;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    g_model2.s[NADIR_GRAVITY_INDEX(4, 0)] = 1e-9;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    g_model2 = g_model;
    memset(g_model2.name, 'x', sizeof g_model2.name);
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_EINVAL);
    /* A NaN beyond the degree in use is not looked at. */
    g_model2 = g_model;
    g_model2.c[NADIR_GRAVITY_INDEX(11, 0)] = NAN;
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model2), NADIR_OK);
}

/* ------------------------------------------------------------------ */
/* Parser                                                              */
/* ------------------------------------------------------------------ */

/* A small valid file in the forms met in real ICGEM files: free text,
 * D exponents, CRLF ends, sigma columns or not, unordered lines, no
 * degree-1 lines. */
static const char *const small_gfc[] = {
    "Test field for nadir, written by hand.\n",
    "It has free text before the keys; radius of the earth etc.\n",
    "\n",
    "product_type            gravity_field\n",
    "modelname               SMALL_TEST\n",
    "earth_gravity_constant  0.3986004415E+15\r\n",
    "radius                  0.63781363E+07\n",
    "max_degree              4\n",
    "errors                  formal\n",
    "norm                    fully_normalized\n",
    "tide_system             zero_tide\n",
    "\n",
    "key     L    M             C                       S          sigma C   sigma S\n",
    "end_of_head ===================================================================\n",
    "gfc     0    0    1.0d0                    0.0d0                    0.0d0   0.0d0\n",
    "gfc     2    0   -0.484165143790815D-03    0.000000000000000D+00    0.7D-11 0.0D+00\n",
    "gfc     2    1   -0.206615509074176e-09    0.138441389137979e-08\r\n",
    "gfc     2    2    0.243938357328313e-05   -0.140027370385934e-05\n",
    "   \t  \n",
    "gfc     3    0    0.957161207093473E-06    0.0\n",
    "gfc     3    3    0.721321757121568e-06    0.141434926192941e-05\n",
    "gfc     3    1    0.203046201047864e-05    0.248200415856872e-06\n",
    "gfc     3    2    0.904787894809528e-06   -0.619005475177618e-06\n",
    "gfc     4    0    0.539965866638991e-06    0.0   1e-12 0\n",
    "gfc     4    1   -0.536157389388867e-06   -0.473567346518086e-06\n",
    "gfc     4    2    0.350501623962649e-06    0.662480026275829e-06\n",
    "gfc     4    3    0.990856766672321e-06   -0.200956723567452e-06\n",
    "gfc     4    4   -0.188519633023033e-06    0.308803882149194e-06\n",
};
#define SMALL_N (sizeof small_gfc / sizeof small_gfc[0])

/* Feed lines[0..n-1]; return the status of the first failing call (line
 * or finish), or that of finish. */
static nadir_status_t feed(const char *const *lines, size_t n, int degree,
                           nadir_gravity_model_t *out)
{
    size_t i;
    nadir_status_t st = nadir_gravity_gfc_begin(&g_parser, degree);
    if (st != NADIR_OK) {
        return st;
    }
    for (i = 0; i < n; i++) {
        st = nadir_gravity_gfc_line(&g_parser, lines[i], strlen(lines[i]));
        if (st != NADIR_OK) {
            return st;
        }
    }
    return nadir_gravity_gfc_finish(&g_parser, out);
}

static double ulps(double got, double want);

static void test_gfc_valid(void)
{
    int n, m;

    CHECK_EQ_INT(feed(small_gfc, SMALL_N, 4, &g_model), NADIR_OK);
    CHECK_EQ_INT(g_parser.error, NADIR_GFC_OK);
    CHECK(strcmp(g_model.name, "SMALL_TEST") == 0);
    CHECK_NEAR(g_model.gm_m3_s2, 3.986004415e14, 0.0);
    CHECK_NEAR(g_model.radius_m, 6378136.3, 0.0);
    CHECK_EQ_INT(g_model.degree, 4);
    CHECK_EQ_INT(g_model.tide_system, NADIR_TIDE_ZERO);
    CHECK_EQ_INT(g_parser.line, SMALL_N);
    CHECK_EQ_INT(nadir_gravity_check_model(&g_model), NADIR_OK);
    /* Same values as the compiled-in table, within 1 ulp (decimal exponent
     * beyond 22 takes two roundings). */
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model2, 4), NADIR_OK);
    for (n = 0; n <= 4; n++) {
        for (m = 0; m <= n; m++) {
            int k = NADIR_GRAVITY_INDEX(n, m);
            CHECK(ulps(g_model.c[k], g_model2.c[k]) <= 1.0);
            CHECK(ulps(g_model.s[k], g_model2.s[k]) <= 1.0);
        }
    }

    /* Only up to degree 3; degree 4 lines are skipped. */
    CHECK_EQ_INT(feed(small_gfc, SMALL_N, 3, &g_model), NADIR_OK);
    CHECK_EQ_INT(g_model.degree, 3);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(4, 0)], 0.0, 0.0);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(3, 2)], 0.904787894809528e-06,
               0.0);

    /* Without the 0 0 line Cbar_00 defaults to 1; without tide_system,
     * errors, norm, modelname and product_type the defaults hold. */
    {
        static const char *const minimal[] = {
            "earth_gravity_constant 3.986004418e14",
            "radius 6378137",
            "max_degree 2",
            "end_of_head",
            "gfc 2 0 -4.8416e-4 0",
            "gfc 2 1 0 0",
            "gfc 2 2 2.4e-6 -1.4e-6",
        };
        CHECK_EQ_INT(feed(minimal, 7, 2, &g_model), NADIR_OK);
        CHECK_NEAR(g_model.c[0], 1.0, 0.0);
        CHECK_NEAR(g_model.gm_m3_s2, 3.986004418e14, 0.0);
        CHECK_NEAR(g_model.radius_m, 6378137.0, 0.0);
        CHECK_EQ_INT(g_model.tide_system, NADIR_TIDE_UNKNOWN);
        CHECK(g_model.name[0] == '\0');
        CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(2, 2)], 2.4e-6, 0.0);
        /* Degree 0 and 1 need no lines at all. */
        CHECK_EQ_INT(feed(minimal, 4, 1, &g_model), NADIR_OK);
        CHECK_EQ_INT(g_model.degree, 1);
    }

    /* A line need not be NUL-terminated: len bytes are read, no more. */
    {
        char buf[64];
        CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 0), NADIR_OK);
        memcpy(buf, "radius 6378137.0XXXX", 20);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, buf, 16), NADIR_OK);
        CHECK_NEAR(g_parser.work.radius_m, 6378137.0, 0.0);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, NULL, 0), NADIR_OK);
    }

    /* A NUL byte anywhere in a line (header or data, at every position,
     * before or after the newline) is ENUL on that line; the parser's model
     * is unchanged by the refused line and finish writes nothing. */
    {
        static const char *const pre[] = {"earth_gravity_constant 3.986004415e14",
                                          "radius 6378136.3", "max_degree 2",
                                          "end_of_head"};
        static const char *const lines[] = {"max_degree 3\n", "gfc 2 0 -0.484e-3 0\n"};
        size_t li, pos, tried = 0, refused = 0;
        for (li = 0; li < 2; li++) {
            const char *l = lines[li];
            size_t len = strlen(l);
            for (pos = 0; pos < len; pos++) {
                char buf[64];
                size_t i, npre = (li == 0) ? 2 : 4;
                nadir_gravity_model_t before_work;
                uint8_t before_seen[sizeof g_parser.seen];
                CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 2), NADIR_OK);
                for (i = 0; i < npre; i++) {
                    (void)nadir_gravity_gfc_line(&g_parser, pre[i], strlen(pre[i]));
                }
                CHECK_EQ_INT(g_parser.error, NADIR_GFC_OK);
                memcpy(&before_work, &g_parser.work, sizeof before_work);
                memcpy(before_seen, g_parser.seen, sizeof before_seen);
                memcpy(buf, l, len);
                buf[pos] = '\0';
                tried++;
                if (nadir_gravity_gfc_line(&g_parser, buf, len) == NADIR_EINVAL
                    && g_parser.error == NADIR_GFC_ENUL
                    && g_parser.error_line == g_parser.line
                    && memcmp(&before_work, &g_parser.work, sizeof before_work) == 0
                    && memcmp(before_seen, g_parser.seen, sizeof before_seen) == 0) {
                    refused++;
                }
                memset(&g_model2, 0x5a, sizeof g_model2);
                memcpy(&g_model, &g_model2, sizeof g_model);
                CHECK_EQ_INT(nadir_gravity_gfc_finish(&g_parser, &g_model), NADIR_EINVAL);
                CHECK(memcmp(&g_model, &g_model2, sizeof g_model) == 0);
            }
        }
        printf("     NUL bytes: %zu lines tried, %zu refused with ENUL, state unchanged\n",
               tried, refused);
        CHECK(tried == strlen(lines[0]) + strlen(lines[1]));
        CHECK_EQ_INT(refused, tried);
        CHECK(strcmp(nadir_gfc_error_str(NADIR_GFC_ENUL), "NUL byte in the line") == 0);
    }
}

/* The same small file as a file (tests/data/gravity/small.gfc, read from
 * the repository root as the test runner does), read the way a ground
 * tool would: line by line, fed as they come. */
static void test_gfc_file(void)
{
    char buf[NADIR_GFC_MAX_LINE + 2];
    FILE *f = fopen("tests/data/gravity/small.gfc", "r");
    nadir_status_t st = NADIR_OK;
    int k;

    CHECK(f != NULL);
    if (f == NULL) {
        printf("     run from the repository root\n");
        return;
    }
    CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 4), NADIR_OK);
    while (st == NADIR_OK && fgets(buf, sizeof buf, f) != NULL) {
        st = nadir_gravity_gfc_line(&g_parser, buf, strlen(buf));
    }
    fclose(f);
    CHECK_EQ_INT(st, NADIR_OK);
    CHECK_EQ_INT(nadir_gravity_gfc_finish(&g_parser, &g_model), NADIR_OK);
    CHECK_EQ_INT(g_parser.line, SMALL_N);
    CHECK_EQ_INT(feed(small_gfc, SMALL_N, 4, &g_model2), NADIR_OK);
    for (k = 0; k < NADIR_GRAVITY_NCOEF; k++) {
        CHECK(g_model.c[k] == g_model2.c[k] && g_model.s[k] == g_model2.s[k]);
    }
    CHECK(strcmp(g_model.name, g_model2.name) == 0);
}

/* Distance of got from want in units of the spacing of doubles at want. */
static double ulps(double got, double want)
{
    double up = nextafter(want, INFINITY) - want;
    return (got == want) ? 0.0 : fabs(got - want) / up;
}

/* The whole compiled-in table written out as .gfc lines and read back:
 * with 15 significant digits (as in the EGM2008 file, whose decimals they
 * reproduce) every value within 1 ulp, with 17 (%.17g) within 2 ulp. */
static char big_lines[NADIR_GRAVITY_NCOEF + 8][128];

static void round_trip(const char *fmt, double max_ulps)
{
    const char *ptr[NADIR_GRAVITY_NCOEF + 8];
    char f2[64];
    size_t nl = 0, i;
    int n, m, exact = 0, total = 0;
    double worst = 0.0;

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model2, 36), NADIR_OK);
    snprintf(big_lines[nl++], 128, "modelname EGM2008");
    snprintf(big_lines[nl++], 128, "earth_gravity_constant %.17g",
             g_model2.gm_m3_s2);
    snprintf(big_lines[nl++], 128, "radius %.17g", g_model2.radius_m);
    snprintf(big_lines[nl++], 128, "max_degree 36");
    snprintf(big_lines[nl++], 128, "tide_system tide_free");
    snprintf(big_lines[nl++], 128, "end_of_head ====");
    snprintf(f2, sizeof f2, "gfc %%d %%d %s %s 0 0", fmt, fmt);
    for (n = 0; n <= 36; n++) {
        for (m = 0; m <= n; m++) {
            int k = NADIR_GRAVITY_INDEX(n, m);
            snprintf(big_lines[nl++], 128, f2, n, m, g_model2.c[k],
                     g_model2.s[k]);
        }
    }
    for (i = 0; i < nl; i++) {
        ptr[i] = big_lines[i];
    }
    CHECK_EQ_INT(feed(ptr, nl, 36, &g_model), NADIR_OK);
    for (n = 0; n <= 36; n++) {
        for (m = 0; m <= n; m++) {
            int k = NADIR_GRAVITY_INDEX(n, m), j;
            for (j = 0; j < 2; j++) {
                double got = j ? g_model.s[k] : g_model.c[k];
                double want = j ? g_model2.s[k] : g_model2.c[k];
                double e = ulps(got, want);
                total++;
                exact += got == want;
                if (e > worst) {
                    worst = e;
                }
            }
        }
    }
    CHECK(worst <= max_ulps);
    printf("gfc round trip of EGM2008 36x36 (%s): %d of %d values exact, "
           "worst %.2f ulp\n", fmt, exact, total, worst);
    CHECK(g_model.gm_m3_s2 == g_model2.gm_m3_s2);
    CHECK(g_model.radius_m == g_model2.radius_m);
    CHECK_EQ_INT(g_model.tide_system, NADIR_TIDE_FREE);
    CHECK(strcmp(g_model.name, "EGM2008") == 0);
}

static void test_gfc_round_trip(void)
{
    round_trip("%.14e", 1.0);
    round_trip("%.17g", 2.0);
}

/* Numbers: parse "gfc 2 0 <text> 0" and return the C value read. */
static int parse_c20(const char *text, double *out)
{
    static const char *lines[7];
    static char l4[256];
    lines[0] = "earth_gravity_constant 1";
    lines[1] = "radius 1";
    lines[2] = "max_degree 2";
    lines[3] = "end_of_head";
    snprintf(l4, sizeof l4, "gfc 2 0 %s 0", text);
    lines[4] = l4;
    lines[5] = "gfc 2 1 0 0";
    lines[6] = "gfc 2 2 0 0";
    if (feed(lines, 7, 2, &g_model) != NADIR_OK) {
        return 0;
    }
    *out = g_model.c[NADIR_GRAVITY_INDEX(2, 0)];
    return 1;
}

static void test_gfc_numbers(void)
{
    static const struct {
        const char *text;
        double want;
    } good[] = {
        {"1.0d0", 1.0},
        {"0.0D+00", 0.0},
        {"+.5E1", 5.0},
        {"5.", 5.0},
        {"-0.484165143790815e-03", -0.484165143790815e-03},
        {"0.3986004415E+15", 3.986004415e14},
        {"123456789012345678901234", 1.2345678901234568e23},
        {"0.000000000000000000000000123", 1.23e-25},
        {"1.5e308", 1.5e308},
        {"-2.5e-300", -2.5e-300},
        {"0.185192288697959e-09", 0.185192288697959e-09},
        {"1e-400", 0.0},
        {"00012.5000", 12.5},
        {"2.2250738585072014E-308", DBL_MIN},
    };
    static const char *const bad[] = {
        "", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "1,5", "nan", "inf",
        "0x10", "1e99999", "1e400", "1.0q0", "--1", "1e5x", "2.0e-3.0",
    };
    double v = 0.0;
    size_t i;

    for (i = 0; i < sizeof good / sizeof good[0]; i++) {
        int ok = parse_c20(good[i].text, &v);
        CHECK(ok);
        if (!ok) {
            printf("     could not parse '%s'\n", good[i].text);
            continue;
        }
        CHECK_NEAR(v, good[i].want, 2.0 * fabs(good[i].want) * DBL_EPSILON);
    }
    CHECK(parse_c20("-0.0", &v) && v == 0.0 && signbit(v));
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int ok = parse_c20(bad[i], &v);
        if (bad[i][0] == '\0') {
            /* An empty field is a missing column: still a syntax error. */
            CHECK(!ok && g_parser.error == NADIR_GFC_ESYNTAX);
            continue;
        }
        CHECK(!ok);
        CHECK_EQ_INT(g_parser.error, NADIR_GFC_ESYNTAX);
        CHECK_EQ_INT(g_parser.error_line, 5);
        if (ok || g_parser.error != NADIR_GFC_ESYNTAX) {
            printf("     '%s' was not rejected as ESYNTAX\n", bad[i]);
        }
    }
}

/* One malformed file: the lines, the requested degree, and the error,
 * status and line (1-based) it must give. */
typedef struct {
    const char *what;
    const char *lines[10];
    int degree;
    nadir_gfc_error_t error;
    nadir_status_t status;
    unsigned long line;
    int n, m;
} bad_case_t;

#define HDR "earth_gravity_constant 3.986004415e14", "radius 6378136.3", \
            "max_degree 2"
#define D2 "gfc 2 0 -4.8e-4 0", "gfc 2 1 0 0", "gfc 2 2 2.4e-6 -1.4e-6"

static const bad_case_t bad_cases[] = {
    {"unnormalized", {HDR, "norm unnormalized", "end_of_head", D2}, 2,
     NADIR_GFC_ENORM, NADIR_EINVAL, 4, -1, -1},
    {"norm other", {"norm fully_normalised", HDR, "end_of_head", D2}, 2,
     NADIR_GFC_ENORM, NADIR_EINVAL, 1, -1, -1},
    {"no radius", {"earth_gravity_constant 1", "max_degree 2", "end_of_head",
                   D2}, 2, NADIR_GFC_EMISSING_KEY, NADIR_EINVAL, 3, -1, -1},
    {"no GM", {"radius 1", "max_degree 2", "end_of_head", D2}, 2,
     NADIR_GFC_EMISSING_KEY, NADIR_EINVAL, 3, -1, -1},
    {"no max_degree", {"radius 1", "earth_gravity_constant 1", "end_of_head",
                       D2}, 2, NADIR_GFC_EMISSING_KEY, NADIR_EINVAL, 3, -1, -1},
    {"GM not a number", {"earth_gravity_constant abc", "radius 1",
                         "max_degree 2", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 1, -1, -1},
    {"GM negative", {"earth_gravity_constant -3.9e14", "radius 1",
                     "max_degree 2", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 1, -1, -1},
    {"radius zero", {"earth_gravity_constant 1", "radius 0.0",
                     "max_degree 2", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 2, -1, -1},
    {"radius twice", {HDR, "radius 6378137", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 4, -1, -1},
    {"key without value", {HDR, "tide_system", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 4, -1, -1},
    {"key with two values", {HDR, "modelname EGM 2008", "end_of_head", D2},
     2, NADIR_GFC_EHEADER, NADIR_EINVAL, 4, -1, -1},
    {"tide bogus", {HDR, "tide_system tidal", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 4, -1, -1},
    {"errors bogus", {HDR, "errors maybe", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 4, -1, -1},
    {"product bogus", {"product_type topography", HDR, "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 1, -1, -1},
    {"max_degree text", {"earth_gravity_constant 1", "radius 1",
                         "max_degree two", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 3, -1, -1},
    {"max_degree negative", {"earth_gravity_constant 1", "radius 1",
                             "max_degree -2", "end_of_head", D2}, 2,
     NADIR_GFC_EHEADER, NADIR_EINVAL, 3, -1, -1},
    {"file degree below request", {HDR, "end_of_head", D2}, 3,
     NADIR_GFC_EDEGREE, NADIR_ERANGE, 4, 3, -1},
    {"4 fields", {HDR, "end_of_head", "gfc 2 0 -4.8e-4", "gfc 2 1 0 0",
                  "gfc 2 2 0 0"}, 2, NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, -1,
     -1},
    {"6 fields", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 0 1e-11", "gfc 2 1 0 0",
                  "gfc 2 2 0 0"}, 2, NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, -1,
     -1},
    {"9 fields", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 0 1 2 3 4",
                  "gfc 2 1 0 0", "gfc 2 2 0 0"}, 2, NADIR_GFC_ESYNTAX,
     NADIR_EINVAL, 5, -1, -1},
    {"degree not integer", {HDR, "end_of_head", "gfc 2.0 0 -4.8e-4 0"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, -1, -1},
    {"bad C", {HDR, "end_of_head", "gfc 2 0 -4.8e-4x 0"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, 2, 0},
    {"bad S", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 0", "gfc 2 1 0 O"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 6, 2, 1},
    {"bad sigma", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 0 1e-11 zz"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, 2, 0},
    {"S20 not zero", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 1e-9"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, 2, 0},
    {"n above max_degree", {HDR, "end_of_head", D2, "gfc 3 0 1e-6 0"}, 2,
     NADIR_GFC_EDEGREE, NADIR_ERANGE, 8, 3, 0},
    {"m above n", {HDR, "end_of_head", "gfc 2 3 1e-6 0"}, 2,
     NADIR_GFC_EDEGREE, NADIR_ERANGE, 5, 2, 3},
    {"m negative", {HDR, "end_of_head", "gfc 2 -1 1e-6 0"}, 2,
     NADIR_GFC_EDEGREE, NADIR_ERANGE, 5, 2, -1},
    {"duplicate", {HDR, "end_of_head", D2, "gfc 2 1 0 0"}, 2,
     NADIR_GFC_EDUPLICATE, NADIR_EINVAL, 8, 2, 1},
    {"missing", {HDR, "end_of_head", "gfc 2 0 -4.8e-4 0", "gfc 2 2 0 0"}, 2,
     NADIR_GFC_EMISSING, NADIR_EINVAL, 6, 2, 1},
    {"no end_of_head", {HDR, D2}, 2, NADIR_GFC_ENOHEAD, NADIR_EINVAL, 6, -1,
     -1},
    {"unknown data key", {HDR, "end_of_head", "gcf 2 0 -4.8e-4 0"}, 2,
     NADIR_GFC_ESYNTAX, NADIR_EINVAL, 5, -1, -1},
    {"time-variable", {HDR, "end_of_head", D2, "gfct 2 0 1 0 20050101"}, 2,
     NADIR_GFC_EUNSUPPORTED, NADIR_EINVAL, 8, -1, -1},
    {"trend", {HDR, "end_of_head", D2, "trnd 2 0 1e-11 0"}, 2,
     NADIR_GFC_EUNSUPPORTED, NADIR_EINVAL, 8, -1, -1},
};

static void test_gfc_malformed(void)
{
    size_t i, k;

    for (i = 0; i < sizeof bad_cases / sizeof bad_cases[0]; i++) {
        const bad_case_t *bc = &bad_cases[i];
        nadir_status_t st, st2;
        size_t nl = 0;
        int same;
        while (nl < 10 && bc->lines[nl] != NULL) {
            nl++;
        }
        /* The caller's model must come out untouched. */
        memset(&g_model, 0xA5, sizeof g_model);
        g_model2 = g_model;
        st = feed(bc->lines, nl, bc->degree, &g_model);
        same = memcmp(&g_model, &g_model2, sizeof g_model) == 0;
        CHECK_EQ_INT(st, bc->status);
        CHECK_EQ_INT(g_parser.error, bc->error);
        CHECK_EQ_INT(g_parser.status, bc->status);
        CHECK_EQ_INT(g_parser.error_line, bc->line);
        CHECK_EQ_INT(g_parser.error_n, bc->n);
        CHECK_EQ_INT(g_parser.error_m, bc->m);
        CHECK(same);
        /* Sticky: later lines and finish give the same status. */
        st2 = nadir_gravity_gfc_line(&g_parser, "gfc 2 0 0 0", 11);
        CHECK_EQ_INT(st2, bc->status);
        st2 = nadir_gravity_gfc_finish(&g_parser, &g_model);
        CHECK_EQ_INT(st2, bc->status);
        CHECK_EQ_INT(g_parser.error_line, bc->line);
        CHECK(memcmp(&g_model, &g_model2, sizeof g_model) == 0);
        if (st != bc->status || g_parser.error != bc->error ||
            g_parser.error_line != bc->line || !same) {
            printf("     case '%s': status %d error %d (%s) line %lu\n",
                   bc->what, (int)st, (int)g_parser.error,
                   nadir_gfc_error_str(g_parser.error), g_parser.error_line);
        }
    }

    /* A line over NADIR_GFC_MAX_LINE, with and without a newline. */
    {
        static char longl[NADIR_GFC_MAX_LINE + 8];
        memset(longl, ' ', sizeof longl);
        longl[0] = 'x';
        CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 2), NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, longl, NADIR_GFC_MAX_LINE),
                     NADIR_OK);
        longl[NADIR_GFC_MAX_LINE] = '\n';
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, longl, NADIR_GFC_MAX_LINE + 1),
                     NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, longl, NADIR_GFC_MAX_LINE + 2),
                     NADIR_EINVAL);
        CHECK_EQ_INT(g_parser.error, NADIR_GFC_ELONG);
        CHECK_EQ_INT(g_parser.error_line, 3);
        CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 2), NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, longl, sizeof longl),
                     NADIR_EINVAL);
        CHECK_EQ_INT(g_parser.error, NADIR_GFC_ELONG);
    }

    /* After finish: no more lines, no second finish. */
    {
        static const char *const ok[] = {HDR, "end_of_head", D2};
        CHECK_EQ_INT(feed(ok, 7, 2, &g_model), NADIR_OK);
        CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, "gfc 2 0 0 0", 11),
                     NADIR_EINVAL);
        CHECK_EQ_INT(g_parser.error, NADIR_GFC_EDONE);
        CHECK_EQ_INT(g_parser.error_line, 8);
        CHECK_EQ_INT(feed(ok, 7, 2, &g_model), NADIR_OK);
        g_model2 = g_model;
        CHECK_EQ_INT(nadir_gravity_gfc_finish(&g_parser, &g_model), NADIR_EINVAL);
        CHECK_EQ_INT(g_parser.error, NADIR_GFC_EDONE);
        CHECK(memcmp(&g_model, &g_model2, sizeof g_model) == 0);
    }

    /* Argument errors. */
    CHECK_EQ_INT(nadir_gravity_gfc_begin(NULL, 2), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, -1), NADIR_ERANGE);
    CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, NADIR_MAX_GRAVITY_DEGREE + 1),
                 NADIR_ELIMIT);
    CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, 2), NADIR_OK);
    CHECK_EQ_INT(nadir_gravity_gfc_line(NULL, "x", 1), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_gfc_line(&g_parser, NULL, 3), NADIR_EINVAL);
    CHECK_EQ_INT(g_parser.error, NADIR_GFC_OK);
    CHECK_EQ_INT(nadir_gravity_gfc_finish(NULL, &g_model), NADIR_EINVAL);
    CHECK_EQ_INT(nadir_gravity_gfc_finish(&g_parser, NULL), NADIR_EINVAL);
    CHECK_EQ_INT(g_parser.error, NADIR_GFC_OK);

    /* Every error has its own text. */
    for (i = 0; i <= (size_t)NADIR_GFC_EDONE; i++) {
        const char *a = nadir_gfc_error_str((nadir_gfc_error_t)i);
        CHECK(a != NULL && a[0] != '\0');
        for (k = 0; k < i; k++) {
            CHECK(strcmp(a, nadir_gfc_error_str((nadir_gfc_error_t)k)) != 0);
        }
    }
    CHECK(strcmp(nadir_gfc_error_str((nadir_gfc_error_t)99),
                 "unknown error") == 0);
}

/* ------------------------------------------------------------------ */

static void bench(void)
{
    static const int deg[3] = {8, 21, 36};
    static const long reps[3] = {200000, 50000, 20000};
    double sink = 0.0;
    int d;

    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model, 36), NADIR_OK);
    for (d = 0; d < 3; d++) {
        long i;
        clock_t t0 = clock(), t1;
        for (i = 0; i < reps[d]; i++) {
            double a[3];
            double r[3];
            r[0] = 6.9e6 + (double)(i & 1023);
            r[1] = 1.1e6;
            r[2] = 1.3e6;
            (void)nadir_gravity_accel_field(&g_model, deg[d], deg[d], r, a,
                                            NULL);
            sink += a[0];
        }
        t1 = clock();
        printf("bench: %2dx%-2d field %.3f us per call", deg[d], deg[d],
               1e6 * (double)(t1 - t0) / CLOCKS_PER_SEC / (double)reps[d]);
        t0 = clock();
        for (i = 0; i < reps[d]; i++) {
            double a[3], r[3], u;
            r[0] = 6.9e6 + (double)(i & 1023);
            r[1] = 1.1e6;
            r[2] = 1.3e6;
            (void)nadir_gravity_accel_field(&g_model, deg[d], deg[d], r, a,
                                            &u);
            sink += u;
        }
        t1 = clock();
        printf(", %.3f us with the potential\n",
               1e6 * (double)(t1 - t0) / CLOCKS_PER_SEC / (double)reps[d]);
    }
    {
        long i;
        double j[5] = {1.08e-3, -2.5e-6, -1.6e-6, -2.3e-7, 5.4e-7};
        clock_t t0 = clock(), t1;
        for (i = 0; i < 200000; i++) {
            double a[3], r[3];
            r[0] = 6.9e6 + (double)(i & 1023);
            r[1] = 1.1e6;
            r[2] = 1.3e6;
            (void)nadir_gravity_accel_zonal(3.986004415e14, 6378136.3, j, 6, r,
                                            a, NULL);
            sink += a[0];
        }
        t1 = clock();
        printf("bench: zonal J2..J6 %.3f us per call\n",
               1e6 * (double)(t1 - t0) / CLOCKS_PER_SEC / 200000.0);
    }
    CHECK(isfinite(sink));
}

int main(void)
{
    test_point_mass();
    test_zonal();
    test_field_reference();
    test_field_properties();
    test_field_errors();
    test_egm2008();
    test_check_model();
    test_gfc_valid();
    test_gfc_file();
    test_gfc_round_trip();
    test_gfc_numbers();
    test_gfc_malformed();
    bench();
    return HARNESS_DONE();
}

#else /* a build with a capacity below the compiled-in model's degree */

static nadir_gravity_model_t g_model;
static nadir_gfc_parser_t g_parser;

int main(void)
{
    int i;
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model,
                                            NADIR_GRAVITY_EGM2008_DEGREE),
                 NADIR_ELIMIT);
    CHECK_EQ_INT(nadir_gravity_gfc_begin(&g_parser, NADIR_MAX_GRAVITY_DEGREE + 1),
                 NADIR_ELIMIT);
    CHECK_EQ_INT(nadir_gravity_load_egm2008(&g_model,
                                            NADIR_MAX_GRAVITY_DEGREE),
                 NADIR_OK);
    CHECK_NEAR(g_model.c[NADIR_GRAVITY_INDEX(2, 0)], -0.484165143790815e-03,
               0.0);
    if (NADIR_MAX_GRAVITY_DEGREE >= 8) {
        for (i = 0; i < REF_NPOINTS; i++) {
            double a[3], d[3];
            CHECK_EQ_INT(nadir_gravity_accel_field(&g_model, 8, 8, ref_r[i],
                                                   a, NULL), NADIR_OK);
            d[0] = a[0] - ref_a[0][i][0];
            d[1] = a[1] - ref_a[0][i][1];
            d[2] = a[2] - ref_a[0][i][2];
            CHECK(sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) <=
                  1e-15 * sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
        }
    }
    return HARNESS_DONE();
}
#endif
