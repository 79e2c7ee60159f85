/*
 * test_vecmath.c - vector, matrix and quaternion helpers against the
 * conventions of docs/conventions.md §3 (scalar-last Hamilton quaternions; q of
 * Body relative to Source rotates the Source axes into the Body axes).
 */
#include <float.h>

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

int main(void)
{
    test_hamilton();
    test_attitude_convention();
    test_dcm_round_trips();
    test_helpers();
    return HARNESS_DONE();
}
