/*
 * nadir/gravity.h - the Earth's gravity field: point mass, zonal J2..J6 in
 * closed form, and the spherical-harmonic field to degree and order
 * NADIR_MAX_GRAVITY_DEGREE from fully normalised coefficients; the
 * compiled-in EGM2008 model; a line-by-line parser for ICGEM .gfc files.
 *
 * Positions and accelerations are Earth-fixed (ITRS, docs/conventions.md
 * §4), m and m/s^2.  The potential U is positive, U = GM/r for a
 * point mass, and the acceleration is its gradient, a = grad U.
 *
 * The field is
 *   U = GM/r sum_{n=0..N} (R/r)^n sum_{m=0..min(n,M)}
 *         Pbar_nm(sin phi) (Cbar_nm cos m lambda + Sbar_nm sin m lambda)
 * with Pbar_nm the fully normalised associated Legendre functions (no
 * Condon-Shortley phase), normalised so that their square averages to 1
 * over the sphere (the "geodesy" 4-pi normalisation of ICGEM and EGM):
 *   Pbar_nm = sqrt((2 - delta_m0) (2n + 1) (n - m)! / (n + m)!) P_nm.
 *
 * Functions that can fail return nadir_status_t and leave every output
 * untouched on failure.  Nothing here allocates, does I/O or keeps state
 * outside the caller's structs.
 *
 * Capacity: NADIR_MAX_GRAVITY_DEGREE (nadir/config.h) sizes every model;
 * the recursion factors are compiled-in tables generated to degree 36 by
 * tests/data/gravity/make_tables.py, so a larger capacity needs them
 * regenerated (the build stops with #error otherwise).
 */
#ifndef NADIR_GRAVITY_H
#define NADIR_GRAVITY_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "nadir/config.h"
#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Working memory of one gravity-field evaluation: three orders of the
 * recursion (Vbar, Wbar) and the sums, so that the orbit integrator can
 * run an evaluation a few orders per call (src/core/gravity.c).
 */
typedef struct {
    double v[3][NADIR_MAX_GRAVITY_DEGREE + 2];
    double w[3][NADIR_MAX_GRAVITY_DEGREE + 2];
    double x, y, z, rn, xt, yt, zt, rho2, rr;
    double ax, ay, az, u;
    int32_t degree, order, m, want_u;
} nadir_gravity_work_t;


#if NADIR_MAX_GRAVITY_DEGREE < 2
#error "NADIR_MAX_GRAVITY_DEGREE must be at least 2"
#endif

/** Coefficients held for degree and order NADIR_MAX_GRAVITY_DEGREE. */
#define NADIR_GRAVITY_NCOEF \
    (((NADIR_MAX_GRAVITY_DEGREE) + 1) * ((NADIR_MAX_GRAVITY_DEGREE) + 2) / 2)

/** Index of (degree n, order m), 0 <= m <= n, in the c and s arrays of
 *  nadir_gravity_model_t: the lower triangle stored row after row. */
#define NADIR_GRAVITY_INDEX(n, m) ((n) * ((n) + 1) / 2 + (m))

/** Bytes for the model name, with its terminating NUL. */
#define NADIR_GRAVITY_NAME_LEN 32

/** Highest degree of nadir_gravity_accel_zonal (J2..J6). */
#define NADIR_GRAVITY_ZONAL_MAX 6

/** Degree and order of the compiled-in EGM2008 table. */
#define NADIR_GRAVITY_EGM2008_DEGREE 36

/**
 * Smallest |r| accepted by the zonal and spherical-harmonic fields, as a
 * fraction of the model's reference radius.  The series converge only
 * outside the sphere that holds all the mass (r > ~R); below the surface
 * they are evaluated, as far as this floor, but are no longer the Earth's
 * field.  The floor keeps (R/r)^(N+2) finite.
 */
#define NADIR_GRAVITY_MIN_R_FRACTION 0.5
/** Largest |r| accepted by every function here, m (r^2 stays finite). */
#define NADIR_GRAVITY_MAX_R_M 1.0e150

/** Tide system of a model's C20 (IERS Conventions 2010, 6.2.1). */
typedef enum {
    NADIR_TIDE_UNKNOWN = 0,  /**< not stated */
    NADIR_TIDE_FREE = 1,     /**< permanent tide removed ("tide_free") */
    NADIR_TIDE_ZERO = 2,     /**< "zero_tide" */
    NADIR_TIDE_MEAN = 3      /**< "mean_tide" */
} nadir_tide_system_t;

/**
 * A spherical-harmonic gravity model, owned by the caller (about
 * 2 * 8 * NADIR_GRAVITY_NCOEF bytes: 11.3 kB for degree 36).
 *
 * c[NADIR_GRAVITY_INDEX(n, m)] and s[...] are the fully normalised
 * Cbar_nm, Sbar_nm for 0 <= m <= n <= degree; entries beyond degree are
 * zero when a loader of this module filled the struct.  c[0] is Cbar_00
 * (1 for the Earth); s[..(n, 0)] must be zero.  Fill it with
 * nadir_gravity_load_egm2008 or the gfc parser, or by hand and then check
 * it with nadir_gravity_check_model.
 */
typedef struct {
    char name[NADIR_GRAVITY_NAME_LEN];  /**< model name, NUL-terminated */
    double gm_m3_s2;                    /**< GM of the model, m^3/s^2 */
    double radius_m;                    /**< reference radius R, m */
    int degree;             /**< highest degree and order held */
    nadir_tide_system_t tide_system;    /**< tide system of C20 */
    double c[NADIR_GRAVITY_NCOEF];      /**< Cbar_nm */
    double s[NADIR_GRAVITY_NCOEF];      /**< Sbar_nm */
} nadir_gravity_model_t;

/**
 * Acceleration and potential of a point mass.
 *
 * Given:
 *   gm_m3_s2   gravitational parameter, m^3/s^2, finite and > 0
 *   r_m        position relative to the mass, m, 0 < |r| <=
 *              NADIR_GRAVITY_MAX_R_M
 * Returned:
 *   a_m_s2     acceleration -GM r / |r|^3, m/s^2
 *   u_m2_s2    potential GM/|r|, m^2/s^2 (may be NULL: not computed)
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  r_m or a_m_s2 NULL, an input NaN/Inf, or gm <= 0
 *   NADIR_ERANGE  |r| = 0 or |r| > NADIR_GRAVITY_MAX_R_M
 * Notes:
 *   a_m_s2 may alias r_m.  Rounding error a few ulp.
 * Reference:
 *   O. Montenbruck, E. Gill, Satellite Orbits, Springer 2000, eq. (3.1).
 */
nadir_status_t nadir_gravity_accel_point_mass(double gm_m3_s2,
                                              const double r_m[3],
                                              double a_m_s2[3],
                                              double *u_m2_s2);

/**
 * Acceleration and potential of the zonal field J2..J6 in closed form
 * (the point mass included).
 *
 * Given:
 *   gm_m3_s2   gravitational parameter, m^3/s^2, finite and > 0
 *   radius_m   reference radius R of the J_n, m, finite and > 0
 *   j          J_2, J_3, ..., J_6 (unnormalised, J_n = -C_n0 =
 *              -sqrt(2n + 1) Cbar_n0); only j[0..degree-2] are read
 *   degree     highest degree used, 0..NADIR_GRAVITY_ZONAL_MAX (0 and 1
 *              give the point mass; j is then not read and may be NULL)
 *   r_itrs_m   ITRS position, m, NADIR_GRAVITY_MIN_R_FRACTION * R <= |r|
 *              <= NADIR_GRAVITY_MAX_R_M
 * Returned:
 *   a_itrs_m_s2  acceleration, ITRS, m/s^2
 *   u_m2_s2      potential GM/r (1 - sum J_n (R/r)^n P_n(z/r)), m^2/s^2
 *                (may be NULL: not computed)
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  a pointer NULL (j only when degree >= 2), an input
 *                 NaN/Inf, gm <= 0 or radius <= 0
 *   NADIR_ERANGE  degree outside 0..6, or |r| outside the range above,
 *                 a |J_n| above NADIR_MAX_ZONAL_J or GM above
 *                 NADIR_MAX_GM_M3_S2 (nadir/envelope.h)
 * Notes:
 *   a = GM/r^2 [ -rhat + sum_n J_n (R/r)^n (P'_{n+1}(u) rhat - P'_n(u) zhat) ]
 *   with u = z/r, from grad(P_n(z/r) / r^(n+1)) and the Legendre identity
 *   P'_{n+1} = u P'_n + (n + 1) P_n.  Valid everywhere off the origin,
 *   over the poles included.  Agrees with nadir_gravity_accel_field on a
 *   zonal-only model to a few ulp of |a| (see tests/test_gravity.c).
 *   a_itrs_m_s2 may alias r_itrs_m.
 * Reference:
 *   O. Montenbruck, E. Gill, Satellite Orbits, Springer 2000, eqs. (3.12),
 *   (3.14) (zonal potential, J_n = -C_n0); Legendre polynomials from
 *   M. Abramowitz, I. A. Stegun, Handbook of Mathematical Functions, 1964,
 *   Table 22.9.
 */
nadir_status_t nadir_gravity_accel_zonal(double gm_m3_s2, double radius_m,
                                         const double *j, int degree,
                                         const double r_itrs_m[3],
                                         double a_itrs_m_s2[3],
                                         double *u_m2_s2);

/**
 * Acceleration and potential of a spherical-harmonic field truncated to
 * degree and order, from fully normalised coefficients (the point mass
 * Cbar_00 included).
 *
 * Given:
 *   model      the coefficients, GM and R (nadir_gravity_model_t)
 *   degree     highest degree n used, 0..model->degree
 *   order      highest order m used, 0..degree (order 0: zonal only)
 *   r_itrs_m   ITRS position, m, NADIR_GRAVITY_MIN_R_FRACTION * R <= |r|
 *              <= NADIR_GRAVITY_MAX_R_M
 * Returned:
 *   a_itrs_m_s2  acceleration, ITRS, m/s^2
 *   u_m2_s2      potential, m^2/s^2 (may be NULL: not computed)
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  model, r_itrs_m or a_itrs_m_s2 NULL; r NaN/Inf; model
 *                 GM or R not finite and > 0, or model->degree outside
 *                 0..NADIR_MAX_GRAVITY_DEGREE
 *   NADIR_ERANGE  degree or order outside the range above, or |r|
 *                 outside the range above
 * Notes:
 *   Method: the Cunningham recursion for V_nm = (R/r)^(n+1) P_nm cos m
 *   lambda, W_nm = ... sin m lambda in Cartesian coordinates, carried out
 *   on the fully normalised Vbar_nm, Wbar_nm (no overflow or underflow of
 *   the unnormalised factorials), one order m at a time.  It divides by
 *   nothing but r, so it is exact over the poles (x = y = 0) and smooth
 *   near them.  The coefficients are trusted (they are not re-checked on
 *   each call: use nadir_gravity_check_model for a hand-filled model).
 *   Accuracy against a 50-digit evaluation of EGM2008 from the definition
 *   of the Legendre functions at 62 points from 0.9 R to lunar distance,
 *   LEO, GEO, near and exactly over the poles: error below 6.2e-16 |a|
 *   (5.5e-15 m/s^2) for 8x8, 21x21, 36x36 and 12x4; potential below
 *   2.2e-16 relative (tests/test_gravity.c prints the figures).
 *   Cost, measured on a 2.6 GHz Xeon (gcc 12 -O2, SSE2, no FMA), potential
 *   not requested: 0.23 us for 8x8, 1.06 us for 21x21, 2.7 us for 36x36;
 *   it grows as (N+1)^2.  Asking for the potential adds a short pass per
 *   order (10-20%).
 *   Stack: three orders of Vbar, Wbar, 6 * (NADIR_MAX_GRAVITY_DEGREE + 2)
 *   doubles; the whole frame is 2.1 kB for degree 36 (gcc -fstack-usage).
 *   Read-only data: the recursion factors per (n, m), 28.7 kB for degree
 *   36 (src/core/gravity_factors.h).
 *   a_itrs_m_s2 may alias r_itrs_m.
 * Reference:
 *   O. Montenbruck, E. Gill, Satellite Orbits, Springer 2000, sec.
 *   3.2.4-3.2.5, eqs. (3.30)-(3.33) (Cunningham's V, W recursion and the
 *   acceleration), with the normalisation of sec. 3.2.2; the normalised
 *   column factors are those of S. A. Holmes, W. E. Featherstone,
 *   J. Geodesy 76 (2002) 279-299 (a_nm, b_nm of the forward column
 *   recursion).
 */
nadir_status_t nadir_gravity_accel_field(const nadir_gravity_model_t *model,
                                         int degree, int order,
                                         const double r_itrs_m[3],
                                         double a_itrs_m_s2[3],
                                         double *u_m2_s2);

/**
 * Load the compiled-in EGM2008 model truncated to degree and order
 * `degree`.
 *
 * Given:
 *   degree     degree and order to keep, 0..NADIR_GRAVITY_EGM2008_DEGREE
 *              and <= NADIR_MAX_GRAVITY_DEGREE
 * Returned:
 *   model      name "EGM2008", GM 3.986004415e14 m^3/s^2, R 6378136.3 m,
 *              tide free, Cbar, Sbar to `degree` and zeros beyond
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  model NULL
 *   NADIR_ERANGE  degree < 0 or > NADIR_GRAVITY_EGM2008_DEGREE
 *   NADIR_ELIMIT  degree > NADIR_MAX_GRAVITY_DEGREE
 * Notes:
 *   Use the model's own GM with its coefficients (it differs from the
 *   WGS84 GM of docs/conventions.md §10 in the 9th digit).  The coefficients are
 *   the tide-free set: for the permanent tide add the zero-tide C20
 *   correction of IERS Conventions 2010, eq. (6.13), if wanted.  Source
 *   and generator: src/core/gravity_egm.h, tests/data/gravity/make_tables.py.
 * Reference:
 *   N. K. Pavlis, S. A. Holmes, S. C. Kenyon, J. K. Factor, J. Geophys.
 *   Res. 117, B04406 (2012) (EGM2008), in the ICGEM format.
 */
nadir_status_t nadir_gravity_load_egm2008(nadir_gravity_model_t *model,
                                          int degree);

/**
 * Check a model filled by hand before evaluating it.
 *
 * Given:
 *   model      the model
 * Returns:
 *   NADIR_OK      GM and R finite and > 0, degree in
 *                 0..NADIR_MAX_GRAVITY_DEGREE, every Cbar, Sbar up to
 *                 degree finite, Sbar_n0 = 0, name NUL-terminated
 *   NADIR_EINVAL  model NULL, or any of the above not so
 */
nadir_status_t nadir_gravity_check_model(const nadir_gravity_model_t *model);

/* ------------------------------------------------------------------ */
/* ICGEM .gfc parser                                                   */
/* ------------------------------------------------------------------ */

/** Longest line the parser accepts, characters (without the newline). */
#define NADIR_GFC_MAX_LINE 1024

/** Why the parser stopped (nadir_gfc_parser_t.error). */
typedef enum {
    NADIR_GFC_OK = 0,
    NADIR_GFC_ELONG,         /**< a line longer than NADIR_GFC_MAX_LINE */
    NADIR_GFC_EHEADER,       /**< a header key with a bad or repeated value */
    NADIR_GFC_ENORM,         /**< norm is not fully_normalized */
    NADIR_GFC_EMISSING_KEY,  /**< end_of_head before earth_gravity_constant,
                                  radius or max_degree */
    NADIR_GFC_ESYNTAX,       /**< a malformed data line (token count,
                                  number, unknown key) */
    NADIR_GFC_EUNSUPPORTED,  /**< time-variable terms (gfct, trnd, acos,
                                  asin, dot) */
    NADIR_GFC_EDEGREE,       /**< n > max_degree, m > n, or the requested
                                  degree above max_degree */
    NADIR_GFC_EDUPLICATE,    /**< the same (n, m) twice */
    NADIR_GFC_EMISSING,      /**< a coefficient up to the requested degree
                                  never appeared (error_n, error_m) */
    NADIR_GFC_ENOHEAD,       /**< the input ended before end_of_head */
    NADIR_GFC_EDONE,         /**< a line fed after nadir_gravity_gfc_finish */
    NADIR_GFC_ENUL           /**< a NUL byte in a line */
} nadir_gfc_error_t;

/**
 * State of one parse, owned by the caller (about the size of one model).
 * The coefficients are gathered here, not in the caller's model, which
 * nadir_gravity_gfc_finish writes only when the whole file was good: a failed
 * parse never leaves a partial model anywhere the caller uses.
 * Read-only for the caller except for inspection after an error.
 */
typedef struct {
    nadir_gravity_model_t work;   /**< the model being gathered */
    int want_degree;              /**< degree and order requested */
    int max_degree;               /**< max_degree of the header, -1 until */
    unsigned long line;           /**< lines fed so far */
    bool in_data;                 /**< after end_of_head */
    bool done;                    /**< after nadir_gravity_gfc_finish */
    unsigned seen_keys;           /**< header keys met (bit mask) */
    nadir_gfc_error_t error;      /**< first error, NADIR_GFC_OK if none */
    nadir_status_t status;        /**< status of that error */
    unsigned long error_line;     /**< 1-based line of that error (the last
                                       line for EMISSING / ENOHEAD) */
    int error_n;                  /**< degree concerned, or -1 */
    int error_m;                  /**< order concerned, or -1 */
    uint8_t seen[(NADIR_GRAVITY_NCOEF + 7) / 8];  /**< (n, m) met, bits */
} nadir_gfc_parser_t;

/**
 * Start parsing an ICGEM .gfc file, keeping degrees and orders up to
 * `degree`.
 *
 * Given:
 *   degree     degree and order to load, 0..NADIR_MAX_GRAVITY_DEGREE
 * Returned:
 *   parser     reset
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  parser NULL
 *   NADIR_ERANGE  degree < 0
 *   NADIR_ELIMIT  degree > NADIR_MAX_GRAVITY_DEGREE
 * Reference:
 *   F. Barthelmes, C. Foerste, "The ICGEM-format", GFZ Potsdam, 2011
 *   (and its 2023 revision, format icgem2.0, static part).
 */
nadir_status_t nadir_gravity_gfc_begin(nadir_gfc_parser_t *parser, int degree);

/**
 * Feed the next line of the file.
 *
 * Given:
 *   line       the text of the line (need not be NUL-terminated): its
 *              len bytes, of which a trailing "\n" or "\r\n" is dropped
 *   len        its length in bytes; a NUL byte among them is an error
 *              (ENUL): pass the line's length, not a buffer's size
 * Returned:
 *   parser     updated; on the first error, error, error_line, error_n,
 *              error_m are set and every later line is ignored
 * Returns:
 *   NADIR_OK      the line was taken (or skipped: free text in the header,
 *                 a blank line, a coefficient above the requested degree)
 *   NADIR_EINVAL  parser NULL, line NULL with len > 0; or the file is
 *                 malformed (error ELONG, EHEADER, ENORM, EMISSING_KEY,
 *                 ESYNTAX, EUNSUPPORTED, EDUPLICATE, EDONE, ENUL)
 *   NADIR_ERANGE  a degree or order out of range (error EDEGREE)
 *   Once an error is recorded, every later call returns the same status.
 * Notes:
 *   Header (before the line starting "end_of_head"): the keys
 *   earth_gravity_constant, radius, max_degree are required; modelname
 *   (truncated to NADIR_GRAVITY_NAME_LEN - 1), norm (fully_normalized,
 *   the default; anything else is ENORM), tide_system (tide_free,
 *   zero_tide, mean_tide, unknown), errors (no, formal, calibrated,
 *   calibrated_and_formal) and product_type are checked when present;
 *   other lines are free text.  Data: "gfc n m C S [sigma_C sigma_S]"
 *   (5 or 7 fields; sigmas are checked as numbers and dropped); numbers
 *   may use e, E, d or D exponents.  Each value is the correctly rounded
 *   decimal when its digits form an integer below 2^53 and its exponent
 *   (after them) lies within +-22, and within 2 ulp otherwise.
 */
nadir_status_t nadir_gravity_gfc_line(nadir_gfc_parser_t *parser, const char *line,
                              size_t len);

/**
 * End the parse and hand over the model.
 *
 * Returned:
 *   model      the model, written only when NADIR_OK is returned:
 *              degree = the requested degree, Cbar_00 = 1 and degree-1
 *              terms 0 unless the file gives them, zeros beyond degree
 * Returns:
 *   NADIR_OK
 *   NADIR_EINVAL  parser or model NULL, an error recorded before,
 *                 finish called twice (EDONE), the input ended in the
 *                 header (ENOHEAD), or a coefficient of degree 2..degree
 *                 is missing (EMISSING, with error_n, error_m the first)
 *   NADIR_ERANGE  an error recorded before with that status
 */
nadir_status_t nadir_gravity_gfc_finish(nadir_gfc_parser_t *parser,
                                nadir_gravity_model_t *model);

/** Short, static description of a parser error ("duplicate coefficient"). */
const char *nadir_gfc_error_str(nadir_gfc_error_t error);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_GRAVITY_H */
