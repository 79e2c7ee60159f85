/*
 * test_vecmath.c - vector, matrix and quaternion helpers against the
 * conventions of docs/conventions.md §3 (scalar-last Hamilton quaternions; q of
 * Body relative to Source rotates the Source axes into the Body axes).
 */
#include <float.h>
#include <string.h>

#include "harness.h"
#include "nadir/nadir.h"

static void test_hamilton(void)
{
    /* i j = k, j k = i, k i = j, i i = -1 (Hamilton) */
    double i[4] = {1, 0, 0, 0}, j[4] = {0, 1, 0, 0}, k[4] = {0, 0, 1, 0}, o[4];
    nadir_quat_mul(i, j, o);
    CHECK_NEAR(o[2], 1.0, 0.0);
    nadir_quat_mul(j, k, o);
    CHECK_NEAR(o[0], 1.0, 0.0);
    nadir_quat_mul(k, i, o);
    CHECK_NEAR(o[1], 1.0, 0.0);
    nadir_quat_mul(i, i, o);
    CHECK_NEAR(o[3], -1.0, 0.0);
    /* aliasing: out may be an input */
    nadir_quat_mul(i, j, i);
    CHECK_NEAR(i[2], 1.0, 0.0);
    CHECK_NEAR(i[0], 0.0, 0.0);
}

static void test_attitude_convention(void)
{
    /* Body = Source turned +90 deg about z: the Body x axis is the Source y
     * axis.  So the Source vector (0, 1, 0) has Body coordinates (1, 0, 0),
     * and v_B = q* v q = R v_S. */
    double z[3] = {0, 0, 1}, q[4], vs[3] = {0, 1, 0}, vb[3], r[3][3], q2[4];
    double qc[4], pv[4] = {0, 1, 0, 0}, t[4], ex[3] = {1, 0, 0}, e_in_s[3];
    nadir_quat_from_axis_angle(z, NADIR_PI / 2.0, q);
    nadir_quat_to_body(q, vs, vb);
    CHECK_NEAR(vb[0], 1.0, 1e-15);
    CHECK_NEAR(vb[1], 0.0, 1e-15);
    nadir_quat_conj(q, qc);
    nadir_quat_mul(qc, pv, t);
    nadir_quat_mul(t, q, t);
    CHECK_NEAR(t[0], vb[0], 1e-15);
    CHECK_NEAR(t[1], vb[1], 1e-15);
    CHECK_NEAR(t[2], vb[2], 1e-15);
    /* Body x axis in Source coordinates: q e_x q* = (0, 1, 0) */
    nadir_quat_to_source(q, ex, e_in_s);
    CHECK_NEAR(e_in_s[1], 1.0, 1e-15);
    /* R is the transpose of [Body axes as columns] */
    nadir_quat_to_dcm(q, r);
    CHECK_NEAR(r[0][1], 1.0, 1e-15);   /* row 0 = Body x in Source */
    nadir_quat_from_dcm(r, q2);
    CHECK_NEAR(nadir_quat_angle(q, q2), 0.0, 1e-15);
    CHECK(q2[3] >= 0.0);
}

static void test_dcm_round_trips(void)
{
    /* Every branch of Shepperd's method: rotations near 0, and by ~pi about
     * each axis. */
    double axes[4][3] = {{0.3, -0.2, 0.9}, {1, 0.01, 0}, {0.02, 1, 0}, {0.01, 0, 1}};
    double angles[4] = {0.2, 3.1, 3.1, 3.1};
    int a, i, j, bad = 0;
    for (a = 0; a < 4; a++) {
        double q[4], r[3][3], q2[4], rt[3][3], p[3][3];
        nadir_quat_from_axis_angle(axes[a], angles[a], q);
        nadir_quat_to_dcm(q, r);
        nadir_quat_from_dcm(r, q2);
        CHECK_NEAR(nadir_quat_angle(q, q2), 0.0, 1e-14);
        nadir_mat3_transpose(r, rt);
        nadir_mat3_mul(r, rt, p);
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                /* entries of R carry ~3 ulp each; R R^T sums three
                 * products of them: 8 ulp bounds the result */
                if (fabs(p[i][j] - (i == j ? 1.0 : 0.0)) > 8.0 * DBL_EPSILON) {
                    bad++;
                }
            }
        }
    }
    CHECK_EQ_INT(bad, 0);
}

static void test_helpers(void)
{
    double a[3] = {1, 2, 3}, b[3] = {-2, 0.5, 4}, c[3], q[4] = {0, 0, 0, -2}, n[4];
    double m[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 10}}, v[3];
    double zero[3] = {0, 0, 0}, qz[4] = {0, 0, 0, 0};
    CHECK_NEAR(nadir_vec3_dot(a, b), -2 + 1 + 12, 0.0);
    nadir_vec3_cross(a, b, c);
    CHECK_NEAR(c[0], 2 * 4 - 3 * 0.5, 0.0);
    CHECK_NEAR(c[1], 3 * -2 - 1 * 4, 0.0);
    CHECK_NEAR(c[2], 1 * 0.5 - 2 * -2, 0.0);
    nadir_vec3_cross(a, b, a);       /* aliasing */
    CHECK_NEAR(a[0], c[0], 0.0);
    nadir_mat3_mul_vec(m, b, v);
    CHECK_NEAR(v[2], -14 + 4 + 40, 0.0);
    nadir_mat3_tmul_vec(m, b, v);
    CHECK_NEAR(v[0], -2 + 2 + 28, 0.0);
    nadir_quat_normalize(q, n);
    CHECK_NEAR(n[3], 1.0, 0.0);      /* w >= 0 */
    nadir_quat_normalize(qz, n);
    CHECK_NEAR(n[3], 1.0, 0.0);      /* zero -> identity */
    nadir_quat_from_axis_angle(zero, 1.0, n);
    CHECK_NEAR(n[3], 1.0, 0.0);
    CHECK_NEAR(nadir_quat_norm(n), 1.0, 0.0);
    /* small angles resolved: 1e-12 rad */
    {
        double z[3] = {0, 0, 1}, p1[4], p2[4];
        nadir_quat_from_axis_angle(z, 0.5, p1);
        nadir_quat_from_axis_angle(z, 0.5 + 1e-12, p2);
        CHECK_REL(nadir_quat_angle(p1, p2), 1e-12, 1e-3);
        p2[0] = -p1[0]; p2[1] = -p1[1]; p2[2] = -p1[2]; p2[3] = -p1[3];
        CHECK_NEAR(nadir_quat_angle(p1, p2), 0.0, 0.0);   /* q and -q */
    }
}

/*
 * Every output may alias any input (nadir/vecmath.h): for every function
 * with an output, over a sweep of inputs (unit and non-unit quaternions,
 * every branch of Shepperd's method, negative w, zero vectors), the
 * result written over each input in turn, and over all of them at once,
 * equals to the bit the result into a separate buffer.  Inputs of another
 * shape are aliased by overlaying them on the output's storage (a
 * quaternion at the start of a matrix, a vector at the start of a
 * quaternion).
 */
typedef struct {
    long cases, same;
} alias_tally_t;

static void alias_check(alias_tally_t *t, const void *got, const void *want, size_t n,
                        const char *what)
{
    t->cases++;
    if (memcmp(got, want, n) == 0) {
        t->same++;
    } else {
        printf("FAIL aliasing %s\n", what);
    }
}

static void test_aliasing(void)
{
    static const double vecs[6][3] = {
        {1.0, -2.0, 3.0}, {0.0, 0.0, 0.0}, {-1e-3, 7.5, 2e5}, {0.3, 0.4, -0.5},
        {1e150, -1e150, 3.0}, {-0.0, 1.0, 0.0}};
    static const double quats[6][4] = {
        {0.1, -0.2, 0.3, 0.927}, {0.0, 0.0, 0.0, 1.0}, {0.7, 0.1, -0.1, -0.7},
        {0.0, 0.0, 1.0, 0.0}, {2.0, -1.0, 0.5, 3.0}, {0.99, 0.01, 0.0, 0.01}};
    alias_tally_t t = {0, 0};
    int i, j;
    for (i = 0; i < 6; i++) {
        for (j = 0; j < 6; j++) {
            const double *a = vecs[i], *b = vecs[(i + j + 1) % 6];
            const double *p = quats[i], *q = quats[j];
            double s = 0.5 + j, want[4], x[4], y[4], m[3][3], n[3][3], wm[3][3], mm[3][3];
            double big[3][3];
            union {
                double m[3][3];
                double q[4];
            } ov;         /* a quaternion over the start of a matrix */
            int k, l;
            for (k = 0; k < 3; k++) {
                for (l = 0; l < 3; l++) {
                    m[k][l] = vecs[(i + k) % 6][l] * (1.0 + 0.1 * k);
                    n[k][l] = vecs[(j + l) % 6][k] - 0.25 * l;
                }
            }
            /* vec3_cross: out = a, out = b, a = b = out */
            nadir_vec3_cross(a, b, want);
            memcpy(x, a, sizeof(double) * 3);
            nadir_vec3_cross(x, b, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_cross out=a");
            memcpy(x, b, sizeof(double) * 3);
            nadir_vec3_cross(a, x, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_cross out=b");
            nadir_vec3_cross(a, a, want);
            memcpy(x, a, sizeof(double) * 3);
            nadir_vec3_cross(x, x, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_cross out=a=b");
            /* vec3_axpy */
            nadir_vec3_axpy(a, s, b, want);
            memcpy(x, a, sizeof(double) * 3);
            nadir_vec3_axpy(x, s, b, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_axpy out=a");
            memcpy(x, b, sizeof(double) * 3);
            nadir_vec3_axpy(a, s, x, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_axpy out=b");
            nadir_vec3_axpy(a, s, a, want);
            memcpy(x, a, sizeof(double) * 3);
            nadir_vec3_axpy(x, s, x, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_axpy out=a=b");
            /* vec3_scale */
            nadir_vec3_scale(a, s, want);
            memcpy(x, a, sizeof(double) * 3);
            nadir_vec3_scale(x, s, x);
            alias_check(&t, x, want, sizeof(double) * 3, "vec3_scale out=a");
            /* mat3_mul_vec, mat3_tmul_vec: out = v, out = a row of m */
            for (k = 0; k < 2; k++) {
                void (*f)(double[3][3], const double[3], double[3]) =
                    k == 0 ? nadir_mat3_mul_vec : nadir_mat3_tmul_vec;
                const char *nm = k == 0 ? "mat3_mul_vec" : "mat3_tmul_vec";
                f(m, a, want);
                memcpy(x, a, sizeof(double) * 3);
                f(m, x, x);
                alias_check(&t, x, want, sizeof(double) * 3, nm);
                memcpy(big, m, sizeof big);
                for (l = 0; l < 3; l++) {
                    memcpy(big, m, sizeof big);
                    f(big, a, big[l]);
                    alias_check(&t, big[l], want, sizeof(double) * 3, nm);
                }
                /* v is row 0 of m and out is too */
                memcpy(big, m, sizeof big);
                f(big, big[0], x);
                memcpy(big, m, sizeof big);
                f(big, big[0], big[0]);
                alias_check(&t, big[0], x, sizeof(double) * 3, nm);
            }
            /* mat3_mul: out = a, out = b, a = b = out */
            nadir_mat3_mul(m, n, wm);
            memcpy(mm, m, sizeof mm);
            nadir_mat3_mul(mm, n, mm);
            alias_check(&t, mm, wm, sizeof mm, "mat3_mul out=a");
            memcpy(mm, n, sizeof mm);
            nadir_mat3_mul(m, mm, mm);
            alias_check(&t, mm, wm, sizeof mm, "mat3_mul out=b");
            nadir_mat3_mul(m, m, wm);
            memcpy(mm, m, sizeof mm);
            nadir_mat3_mul(mm, mm, mm);
            alias_check(&t, mm, wm, sizeof mm, "mat3_mul out=a=b");
            /* mat3_transpose */
            nadir_mat3_transpose(m, wm);
            memcpy(mm, m, sizeof mm);
            nadir_mat3_transpose(mm, mm);
            alias_check(&t, mm, wm, sizeof mm, "mat3_transpose");
            /* quat_mul: out = p, out = q, p = q = out */
            nadir_quat_mul(p, q, want);
            memcpy(x, p, sizeof x);
            nadir_quat_mul(x, q, x);
            alias_check(&t, x, want, sizeof x, "quat_mul out=p");
            memcpy(x, q, sizeof x);
            nadir_quat_mul(p, x, x);
            alias_check(&t, x, want, sizeof x, "quat_mul out=q");
            nadir_quat_mul(p, p, want);
            memcpy(x, p, sizeof x);
            nadir_quat_mul(x, x, x);
            alias_check(&t, x, want, sizeof x, "quat_mul out=p=q");
            /* quat_conj, quat_normalize */
            nadir_quat_conj(q, want);
            memcpy(x, q, sizeof x);
            nadir_quat_conj(x, x);
            alias_check(&t, x, want, sizeof x, "quat_conj");
            nadir_quat_normalize(q, want);
            memcpy(x, q, sizeof x);
            nadir_quat_normalize(x, x);
            alias_check(&t, x, want, sizeof x, "quat_normalize");
            /* quat_to_dcm with q at the start of r; quat_from_dcm with q
             * over the start of r */
            nadir_quat_to_dcm(q, wm);
            memcpy(ov.q, q, sizeof ov.q);
            nadir_quat_to_dcm(ov.q, ov.m);
            alias_check(&t, ov.m, wm, sizeof wm, "quat_to_dcm");
            nadir_quat_from_dcm(wm, want);
            memcpy(ov.m, wm, sizeof wm);
            nadir_quat_from_dcm(ov.m, ov.q);
            alias_check(&t, ov.q, want, sizeof ov.q, "quat_from_dcm");
            /* quat_to_body, quat_to_source: out = v, out over q */
            for (k = 0; k < 2; k++) {
                void (*f)(const double[4], const double[3], double[3]) =
                    k == 0 ? nadir_quat_to_body : nadir_quat_to_source;
                const char *nm = k == 0 ? "quat_to_body" : "quat_to_source";
                f(q, a, want);
                memcpy(x, a, sizeof(double) * 3);
                f(q, x, x);
                alias_check(&t, x, want, sizeof(double) * 3, nm);
                memcpy(y, q, sizeof y);
                f(y, a, y);
                alias_check(&t, y, want, sizeof(double) * 3, nm);
            }
            /* quat_from_axis_angle: q over the axis */
            nadir_quat_from_axis_angle(a, s, want);
            memcpy(x, a, sizeof(double) * 3);
            x[3] = 42.0;
            nadir_quat_from_axis_angle(x, s, x);
            alias_check(&t, x, want, sizeof x, "quat_from_axis_angle");
        }
    }
    printf("aliasing: %ld of %ld aliased calls equal to the unaliased result, bit for bit"
           " (every function with an output)\n", t.same, t.cases);
    CHECK(t.cases == 36L * 33L);   /* 33 aliased calls per input set */
    CHECK(t.same == t.cases);
}

int main(void)
{
    test_hamilton();
    test_attitude_convention();
    test_dcm_round_trips();
    test_helpers();
    test_aliasing();
    return HARNESS_DONE();
}
