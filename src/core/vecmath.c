/*
 * vecmath.c - 3-vectors, 3x3 matrices and quaternions (see nadir/vecmath.h).
 */
#include "nadir/vecmath.h"

#include <math.h>

#include "vec_inline.h"

/* The six helpers of the hot paths have one implementation, the inline one
 * of vec_inline.h; these are their callable forms (the parentheses keep
 * the names from the macros). */
double (nadir_vec3_dot)(const double a[3], const double b[3])
{
    return vi_dot(a, b);
}

double nadir_vec3_norm(const double a[3])
{
    return sqrt(vi_dot(a, a));
}

void (nadir_vec3_cross)(const double a[3], const double b[3], double out[3])
{
    vi_cross(a, b, out);
}

void (nadir_vec3_axpy)(const double a[3], double s, const double b[3], double out[3])
{
    vi_axpy(a, s, b, out);
}

void (nadir_vec3_scale)(const double a[3], double s, double out[3])
{
    vi_scale(a, s, out);
}

void (nadir_mat3_mul_vec)(double m[3][3], const double v[3], double out[3])
{
    vi_mat_vec(m, v, out);
}

void (nadir_mat3_tmul_vec)(double m[3][3], const double v[3], double out[3])
{
    vi_mat_tvec(m, v, out);
}

void nadir_mat3_mul(double a[3][3], double b[3][3],
                    double out[3][3])
{
    double t[3][3];
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            t[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            out[i][j] = t[i][j];
        }
    }
}

void nadir_mat3_transpose(double a[3][3], double out[3][3])
{
    double t[3][3];
    int i, j;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            t[i][j] = a[j][i];
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            out[i][j] = t[i][j];
        }
    }
}

void nadir_quat_mul(const double p[4], const double q[4], double out[4])
{
    /* Hamilton product with p = [pv, pw], q = [qv, qw]:
     * (p q)v = pw qv + qw pv + pv x qv,  (p q)w = pw qw - pv . qv */
    double t[4];
    t[0] = p[3] * q[0] + q[3] * p[0] + p[1] * q[2] - p[2] * q[1];
    t[1] = p[3] * q[1] + q[3] * p[1] + p[2] * q[0] - p[0] * q[2];
    t[2] = p[3] * q[2] + q[3] * p[2] + p[0] * q[1] - p[1] * q[0];
    t[3] = p[3] * q[3] - (p[0] * q[0] + p[1] * q[1] + p[2] * q[2]);
    out[0] = t[0];
    out[1] = t[1];
    out[2] = t[2];
    out[3] = t[3];
}

void nadir_quat_conj(const double q[4], double out[4])
{
    out[0] = -q[0];
    out[1] = -q[1];
    out[2] = -q[2];
    out[3] = q[3];
}

double nadir_quat_norm(const double q[4])
{
    return sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

void nadir_quat_normalize(const double q[4], double out[4])
{
    double n = nadir_quat_norm(q);
    double s;
    int i;
    if (!(n > 0.0)) {
        out[0] = 0.0;
        out[1] = 0.0;
        out[2] = 0.0;
        out[3] = 1.0;
        return;
    }
    s = (q[3] < 0.0) ? -1.0 / n : 1.0 / n;
    for (i = 0; i < 4; i++) {
        out[i] = q[i] * s;
    }
}

void nadir_quat_to_dcm(const double q[4], double r[3][3])
{
    /* C (columns = Body axes in Source) is the matrix of v -> q v q*;
     * R = C^T.  Written out for unit q. */
    double x = q[0], y = q[1], z = q[2], w = q[3];
    r[0][0] = 1.0 - 2.0 * (y * y + z * z);
    r[0][1] = 2.0 * (x * y + z * w);
    r[0][2] = 2.0 * (x * z - y * w);
    r[1][0] = 2.0 * (x * y - z * w);
    r[1][1] = 1.0 - 2.0 * (x * x + z * z);
    r[1][2] = 2.0 * (y * z + x * w);
    r[2][0] = 2.0 * (x * z + y * w);
    r[2][1] = 2.0 * (y * z - x * w);
    r[2][2] = 1.0 - 2.0 * (x * x + y * y);
}

void nadir_quat_from_dcm(double r[3][3], double q[4])
{
    /* Shepperd: pick the largest of 4w^2, 4x^2, 4y^2, 4z^2 to divide by.
     * In terms of R = C^T: C[i][j] = r[j][i]. */
    double tr = r[0][0] + r[1][1] + r[2][2];
    double t[4];
    double s;
    if (tr >= r[0][0] && tr >= r[1][1] && tr >= r[2][2]) {
        s = 2.0 * sqrt(1.0 + tr);               /* s = 4w */
        t[3] = 0.25 * s;
        t[0] = (r[1][2] - r[2][1]) / s;
        t[1] = (r[2][0] - r[0][2]) / s;
        t[2] = (r[0][1] - r[1][0]) / s;
    } else if (r[0][0] >= r[1][1] && r[0][0] >= r[2][2]) {
        s = 2.0 * sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]);   /* s = 4x */
        t[0] = 0.25 * s;
        t[3] = (r[1][2] - r[2][1]) / s;
        t[1] = (r[0][1] + r[1][0]) / s;
        t[2] = (r[2][0] + r[0][2]) / s;
    } else if (r[1][1] >= r[2][2]) {
        s = 2.0 * sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]);   /* s = 4y */
        t[1] = 0.25 * s;
        t[3] = (r[2][0] - r[0][2]) / s;
        t[0] = (r[0][1] + r[1][0]) / s;
        t[2] = (r[1][2] + r[2][1]) / s;
    } else {
        s = 2.0 * sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]);   /* s = 4z */
        t[2] = 0.25 * s;
        t[3] = (r[0][1] - r[1][0]) / s;
        t[0] = (r[2][0] + r[0][2]) / s;
        t[1] = (r[1][2] + r[2][1]) / s;
    }
    nadir_quat_normalize(t, q);
}

void nadir_quat_to_body(const double q[4], const double v_s[3], double out[3])
{
    double r[3][3];
    nadir_quat_to_dcm(q, r);
    nadir_mat3_mul_vec(r, v_s, out);
}

void nadir_quat_to_source(const double q[4], const double v_b[3],
                          double out[3])
{
    double r[3][3];
    nadir_quat_to_dcm(q, r);
    nadir_mat3_tmul_vec(r, v_b, out);
}

void nadir_quat_from_axis_angle(const double axis[3], double angle_rad,
                                double q[4])
{
    double n = nadir_vec3_norm(axis);
    double s, t[4];
    if (!(n > 0.0)) {
        q[0] = 0.0;
        q[1] = 0.0;
        q[2] = 0.0;
        q[3] = 1.0;
        return;
    }
    s = sin(0.5 * angle_rad) / n;
    t[0] = axis[0] * s;
    t[1] = axis[1] * s;
    t[2] = axis[2] * s;
    t[3] = cos(0.5 * angle_rad);
    q[0] = t[0];
    q[1] = t[1];
    q[2] = t[2];
    q[3] = t[3];
}

double nadir_quat_angle(const double a[4], const double b[4])
{
    double ac[4], d[4];
    double v;
    nadir_quat_conj(a, ac);
    nadir_quat_mul(ac, b, d);
    v = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return 2.0 * atan2(v, fabs(d[3]));
}
