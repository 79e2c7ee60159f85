/*
 * nadir/vecmath.h - 3-vectors, 3x3 matrices and quaternions.
 *
 * Conventions (docs/conventions.md §3): Hamilton algebra, stored
 * scalar-last q = [x, y, z, w].  The quaternion q_s_b of a Body relative to
 * a Source frame rotates the Source axes into the Body axes:
 *   v_B = q* (x) [v_S, 0] (x) q   ==   v_B = R v_S,
 * with R (nadir_quat_to_dcm) the transpose of the matrix whose columns are
 * the Body axes in Source coordinates.  Matrices are double[3][3],
 * row-major, and act on column vectors.
 *
 * All functions are pure and cannot fail.  Every output may alias any
 * input (results are formed in temporaries first).  Matrix inputs are not
 * const-qualified: C99 does not convert double (*)[3] to
 * const double (*)[3] implicitly (ERFA has the same signatures); no function
 * here writes to an input.
 */
#ifndef NADIR_VECMATH_H
#define NADIR_VECMATH_H

#ifdef __cplusplus
extern "C" {
#endif

/** pi (C99 <math.h> has no M_PI). */
#define NADIR_PI 3.14159265358979323846

/** a . b */
double nadir_vec3_dot(const double a[3], const double b[3]);
/** |a| (Euclidean norm, computed without overflow for |a| < 1e150) */
double nadir_vec3_norm(const double a[3]);
/** out = a x b */
void nadir_vec3_cross(const double a[3], const double b[3], double out[3]);
/** out = a + s b */
void nadir_vec3_axpy(const double a[3], double s, const double b[3],
                     double out[3]);
/** out = s a */
void nadir_vec3_scale(const double a[3], double s, double out[3]);
/** out = M v */
void nadir_mat3_mul_vec(double m[3][3], const double v[3],
                        double out[3]);
/** out = M^T v */
void nadir_mat3_tmul_vec(double m[3][3], const double v[3],
                         double out[3]);
/** out = A B */
void nadir_mat3_mul(double a[3][3], double b[3][3],
                    double out[3][3]);
/** out = A^T */
void nadir_mat3_transpose(double a[3][3], double out[3][3]);

/** out = p (x) q (Hamilton product, scalar-last) */
void nadir_quat_mul(const double p[4], const double q[4], double out[4]);
/** out = q* */
void nadir_quat_conj(const double q[4], double out[4]);
/** |q| */
double nadir_quat_norm(const double q[4]);
/**
 * out = q / |q|, with the sign chosen so that out[3] (w) >= 0.
 * A zero quaternion gives the identity (callers validate before).
 */
void nadir_quat_normalize(const double q[4], double out[4]);
/** R with v_B = R v_S for the attitude q of Body relative to Source. */
void nadir_quat_to_dcm(const double q[4], double r[3][3]);
/**
 * Inverse of nadir_quat_to_dcm for a proper orthogonal R (Shepperd's
 * method, S. W. Shepperd, J. Guidance Control 1 (3), 1978, 223-224);
 * the result is normalised with w >= 0.
 */
void nadir_quat_from_dcm(double r[3][3], double q[4]);
/** Body coordinates of a Source vector: out = R(q) v_S. */
void nadir_quat_to_body(const double q[4], const double v_s[3], double out[3]);
/** Source coordinates of a Body vector: out = R(q)^T v_B. */
void nadir_quat_to_source(const double q[4], const double v_b[3],
                          double out[3]);
/**
 * Quaternion of a Body frame obtained by turning the Source frame by
 * angle_rad about the unit axis (Source coordinates, right-hand rule).
 */
void nadir_quat_from_axis_angle(const double axis[3], double angle_rad,
                                double q[4]);
/**
 * Angle of the rotation that takes attitude a into attitude b, rad, in
 * [0, pi]; q and -q count as the same attitude.  Accurate for small angles
 * (uses atan2 of the vector and scalar parts of a* (x) b).
 */
double nadir_quat_angle(const double a[4], const double b[4]);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_VECMATH_H */
