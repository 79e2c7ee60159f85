/*
 * vec_inline.h - inline forms of the nadir/vecmath.h helpers for the hot
 * paths of src/core (the propagator's right-hand sides run millions of
 * times; a call per 3-vector operation costs more than the arithmetic).
 * Included after nadir/vecmath.h, it maps the public names onto static
 * inline functions with the same semantics (outputs may alias inputs).
 * The one implementation of these six: vecmath.c defines the public,
 * callable forms with them (tests/test_vecmath.c tests those).  Private to
 * src/core.
 */
#ifndef NADIR_VEC_INLINE_H
#define NADIR_VEC_INLINE_H

#include "nadir/vecmath.h"

static inline double vi_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static inline void vi_axpy(const double a[3], double s, const double b[3],
                           double out[3])
{
    out[0] = a[0] + s * b[0];
    out[1] = a[1] + s * b[1];
    out[2] = a[2] + s * b[2];
}

static inline void vi_scale(const double a[3], double s, double out[3])
{
    out[0] = s * a[0];
    out[1] = s * a[1];
    out[2] = s * a[2];
}

static inline void vi_cross(const double a[3], const double b[3], double out[3])
{
    double t0 = a[1] * b[2] - a[2] * b[1];
    double t1 = a[2] * b[0] - a[0] * b[2];
    double t2 = a[0] * b[1] - a[1] * b[0];
    out[0] = t0;
    out[1] = t1;
    out[2] = t2;
}

static inline void vi_mat_vec(double m[3][3], const double v[3], double out[3])
{
    double t0 = m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2];
    double t1 = m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2];
    double t2 = m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2];
    out[0] = t0;
    out[1] = t1;
    out[2] = t2;
}

static inline void vi_mat_tvec(double m[3][3], const double v[3], double out[3])
{
    double t0 = m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2];
    double t1 = m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2];
    double t2 = m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2];
    out[0] = t0;
    out[1] = t1;
    out[2] = t2;
}

#define nadir_vec3_dot(a, b) vi_dot((a), (b))
#define nadir_vec3_axpy(a, s, b, o) vi_axpy((a), (s), (b), (o))
#define nadir_vec3_scale(a, s, o) vi_scale((a), (s), (o))
#define nadir_vec3_cross(a, b, o) vi_cross((a), (b), (o))
#define nadir_mat3_mul_vec(m, v, o) vi_mat_vec((m), (v), (o))
#define nadir_mat3_tmul_vec(m, v, o) vi_mat_tvec((m), (v), (o))

#endif /* NADIR_VEC_INLINE_H */
