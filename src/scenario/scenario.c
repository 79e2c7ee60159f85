/*
 * scenario.c - parse and check a scenario file (scenario.h,
 * docs/scenario.md).
 *
 * Every value is checked before anything runs: an unknown key, a missing
 * required key, a repeated key, a malformed or non-finite number, a vector
 * of the wrong length, a value out of its range, a key that has no effect
 * with the rest of the scenario, or a combination the models cannot
 * evaluate over the run is reported with its line and key, and nothing is
 * propagated.
 */
#include "scenario.h"

#include <ctype.h>
#include <limits.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "adapter_errno.h"
#include "input.h"

enum {
    K_EPOCH, K_DURATION, K_STEP, K_OUTPUT, K_GM, K_GRAVITY, K_R, K_V, K_MASS,
    K_INERTIA, K_Q, K_W, K_TORQUES, K_WHEEL, K_WHEEL_TORQUE, K_SURFACE,
    K_CONTROL, K_DENSITY, K_SUN, K_FLUX, K_SUN_FRACTION,
    K_GFILE, K_RE, K_J2, K_DRAG, K_SRP, K_THIRD, K_AREA, K_CD, K_CR,
    K_F107, K_F107A, K_AP, K_DUT1, K_XP, K_YP, K_COUNT
};

static const char *const key_names[K_COUNT] = {
    "epoch_mjd_utc", "duration_s", "step_s", "output_s", "gm_m3_s2", "gravity",
    "r_icrf_m", "v_icrf_m_s", "mass_kg", "inertia_kg_m2", "q_icrf_body",
    "w_body_rad_s", "torques", "wheel", "wheel_torque_N_m", "surface",
    "control_torque_body_N_m", "density_kg_m3", "sun_icrf", "solar_flux_W_m2",
    "sun_fraction",
    "gravity_file", "re_m", "j2", "drag", "srp", "third_body", "area_m2", "cd",
    "cr", "f107", "f107a", "ap", "dut1_s", "xp_rad", "yp_rad"};

static const int key_required[K_COUNT] = {
    1, 1, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0,
    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};

/** Largest |J2| accepted: above every planet's (Saturn 1.63e-2), so that a
 *  value given in the wrong unit (1082.6 for 1.0826e-3) is caught. */
#define SCN_J2_MAX 0.1
/** Julian Date of J2000.0 (TT), days. */
#define SCN_JD_J2000 2451545.0
/** Days per Julian century. */
#define SCN_DAYS_PER_CENTURY 36525.0
/** Longest path of a gravity_file after joining it to the scenario's
 *  directory, bytes. */
#define SCN_MAX_PATH (2 * SCN_MAX_LINE + 2)
/** Limits of a gravity_file: room for a complete EGM2008 file to degree
 *  2190 (about 2.4 million coefficient lines of about 100 bytes). */
#define SCN_GFC_MAX_BYTES (512ULL * 1024 * 1024)
#define SCN_GFC_MAX_LINES 8000000UL
/** Most steps and most steps between two output rows. */
#define SCN_MAX_STEPS 1e9
/** Shortest step, s: steps are whole nanoseconds of TT. */
#define SCN_MIN_STEP_S 1e-9

typedef struct {
    const char *name;
    FILE *err;
    long line[K_COUNT];          /* line of the (last) occurrence, 0 if none */
    long wheel_line[NADIR_MAX_WHEELS];
    long surface_line[NADIR_MAX_SURFACES];
    char gfc_path[SCN_MAX_LINE + 1];  /* value of gravity_file */
    long n_sil;                  /* sil_ keys passed over (nadir-fsw's) */
    long sil_line;               /* the first of them */
} pctx_t;

static int fail(const pctx_t *c, long line, int key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

static int fail(const pctx_t *c, long line, int key, const char *fmt, ...)
{
    va_list ap;
    if (line > 0 && key >= 0) {
        fprintf(c->err, "%s:%ld: key '%s': ", c->name, line, key_names[key]);
    } else if (line > 0) {
        fprintf(c->err, "%s:%ld: ", c->name, line);
    } else if (key >= 0) {
        fprintf(c->err, "%s: key '%s': ", c->name, key_names[key]);
    } else {
        fprintf(c->err, "%s: ", c->name);
    }
    va_start(ap, fmt);
    vfprintf(c->err, fmt, ap);
    va_end(ap);
    fputc('\n', c->err);
    return -EINVAL;
}

/* A key that was given (for "has no effect" and "needs" checks). */
static int given(const pctx_t *c, int key)
{
    return c->line[key] != 0;
}

int scn_numbers(const char *v, double *out, size_t nmin, size_t n,
                   size_t *got, const char **why)
{
    size_t k = 0;
    const char *p = v;
    while (*p != '\0') {
        const char *end;
        double x = 0.0;
        num_class_t cls;
        while (isspace((unsigned char)*p)) {
            p++;
        }
        if (*p == '\0') {
            break;
        }
        if (k == n) {
            *why = "too many numbers";
            return -EINVAL;
        }
        cls = cli_number(p, &end, &x);
        if (cls != NUM_NOT_A_NUMBER && *end != '\0' && !isspace((unsigned char)*end)) {
            cls = NUM_NOT_A_NUMBER;
        }
        if (cls != NUM_OK) {
            *why = cli_number_why(cls);
            return -EINVAL;
        }
        out[k++] = x;
        p = end;
    }
    if (k < nmin) {
        *why = (k == 0) ? "no value" : "too few numbers";
        return -EINVAL;
    }
    if (got != NULL) {
        *got = k;
    }
    return 0;
}

static int vec(const pctx_t *c, long ln, int key, const char *v, double *out,
               size_t n)
{
    const char *why = "";
    if (scn_numbers(v, out, n, n, NULL, &why) != 0) {
        return fail(c, ln, key, "%s (want %zu number%s)", why, n, n == 1 ? "" : "s");
    }
    return 0;
}

static int positive(const pctx_t *c, long ln, int key, const char *v,
                    double *out)
{
    if (vec(c, ln, key, v, out, 1) != 0) {
        return -EINVAL;
    }
    if (!(*out > 0.0)) {
        return fail(c, ln, key, "must be > 0");
    }
    return 0;
}

static int nonneg(const pctx_t *c, long ln, int key, const char *v,
                  double *out)
{
    if (vec(c, ln, key, v, out, 1) != 0) {
        return -EINVAL;
    }
    if (*out < 0.0) {
        return fail(c, ln, key, "must be >= 0");
    }
    return 0;
}

/* One number with |x| <= lim. */
static int within(const pctx_t *c, long ln, int key, const char *v,
                  double *out, double lim, const char *unit)
{
    if (vec(c, ln, key, v, out, 1) != 0) {
        return -EINVAL;
    }
    if (fabs(*out) > lim) {
        return fail(c, ln, key, "must be in [-%g, %g]%s%s", lim, lim,
                    unit[0] != '\0' ? " " : "", unit);
    }
    return 0;
}

static int on_off(const pctx_t *c, long ln, int key, const char *v, bool *out)
{
    if (strcmp(v, "on") == 0) {
        *out = true;
    } else if (strcmp(v, "off") == 0) {
        *out = false;
    } else {
        return fail(c, ln, key, "'%s' is not on or off", v);
    }
    return 0;
}

static int parse_torques(const pctx_t *c, long ln, char *v, uint32_t *mask)
{
    char *tok, *save = NULL;
    uint32_t m = 0;
    int none = 0, any = 0;
    for (tok = strtok_r(v, " \t", &save); tok != NULL;
         tok = strtok_r(NULL, " \t", &save)) {
        any = 1;
        if (strcmp(tok, "gg") == 0) {
            m |= NADIR_TORQUE_GG;
        } else if (strcmp(tok, "aero") == 0) {
            m |= NADIR_TORQUE_AERO;
        } else if (strcmp(tok, "srp") == 0) {
            m |= NADIR_TORQUE_SRP;
        } else if (strcmp(tok, "none") == 0) {
            none = 1;
        } else {
            return fail(c, ln, K_TORQUES, "unknown torque '%s' (use gg, aero, srp or none)", tok);
        }
    }
    if (!any) {
        return fail(c, ln, K_TORQUES, "no value (use gg, aero, srp or none)");
    }
    if (none && m != 0) {
        return fail(c, ln, K_TORQUES, "'none' cannot be combined with other torques");
    }
    *mask = m;
    return 0;
}

/* third_body = none | sun | moon | sun moon (any order, no repeats) */
static int parse_third(const pctx_t *c, long ln, char *v, uint32_t *mask)
{
    char *tok, *save = NULL;
    uint32_t m = 0;
    int none = 0, any = 0;
    for (tok = strtok_r(v, " \t", &save); tok != NULL;
         tok = strtok_r(NULL, " \t", &save)) {
        uint32_t bit = 0;
        any = 1;
        if (strcmp(tok, "sun") == 0) {
            bit = NADIR_THIRD_SUN;
        } else if (strcmp(tok, "moon") == 0) {
            bit = NADIR_THIRD_MOON;
        } else if (strcmp(tok, "none") == 0) {
            if (none) {
                return fail(c, ln, K_THIRD, "'none' given twice");
            }
            none = 1;
            continue;
        } else {
            return fail(c, ln, K_THIRD, "unknown body '%s' (use sun, moon, sun moon or none)",
                        tok);
        }
        if ((m & bit) != 0) {
            return fail(c, ln, K_THIRD, "'%s' given twice", tok);
        }
        m |= bit;
    }
    if (!any) {
        return fail(c, ln, K_THIRD, "no value (use sun, moon, sun moon or none)");
    }
    if (none && m != 0) {
        return fail(c, ln, K_THIRD, "'none' cannot be combined with sun or moon");
    }
    *mask = m;
    return 0;
}

/* gravity = none | point | j2 | zonal:N | field:N */
static int parse_gravity(const pctx_t *c, long ln, const char *v,
                         nadir_prop_cfg_t *cfg)
{
    int zonal;
    long n, hi;
    const char *d;
    char *end;
    if (strcmp(v, "none") == 0) {
        cfg->gravity = NADIR_GRAVITY_NONE;
        return 0;
    }
    if (strcmp(v, "point") == 0) {
        cfg->gravity = NADIR_GRAVITY_POINT;
        return 0;
    }
    if (strcmp(v, "j2") == 0) {
        cfg->gravity = NADIR_GRAVITY_J2;
        return 0;
    }
    if (strncmp(v, "zonal:", 6) != 0 && strncmp(v, "field:", 6) != 0) {
        return fail(c, ln, K_GRAVITY,
                    "unknown model '%s' (use none, point, j2, zonal:N or field:N)", v);
    }
    zonal = (v[0] == 'z');
    d = v + 6;
    if (*d == '\0') {
        return fail(c, ln, K_GRAVITY, "no degree after '%.6s' (e.g. %s)", v,
                    zonal ? "zonal:4" : "field:8");
    }
    errno = 0;
    n = isdigit((unsigned char)*d) ? strtol(d, &end, 10) : 0;
    if (!isdigit((unsigned char)*d) || *end != '\0') {
        return fail(c, ln, K_GRAVITY, "degree '%s' is not a whole number", d);
    }
    hi = zonal ? NADIR_GRAVITY_ZONAL_MAX : NADIR_MAX_GRAVITY_DEGREE;
    if (errno == ERANGE || n < 2 || n > hi) {
        return fail(c, ln, K_GRAVITY, "%s degree %s outside 2..%ld",
                    zonal ? "zonal" : "field", d, hi);
    }
    cfg->gravity = zonal ? NADIR_GRAVITY_ZONAL : NADIR_GRAVITY_FIELD;
    cfg->degree = (int)n;
    return 0;
}

char *scn_trim(char *s)
{
    char *e;
    while (isspace((unsigned char)*s)) {
        s++;
    }
    e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1])) {
        *--e = '\0';
    }
    return s;
}

static int parse_line(pctx_t *c, scn_t *s, long ln, char *key, char *v,
                      double *wheel_torque, size_t *n_wheel_torque)
{
    int k;
    for (k = 0; k < K_COUNT; k++) {
        if (strcmp(key, key_names[k]) == 0) {
            break;
        }
    }
    if (k == K_COUNT && strncmp(key, "sil_", 4) == 0) {
        /* a SIL scenario is a propagate scenario plus the keys of the
           SIL run (docs/lcm.md): those are nadir-fsw's, checked there */
        if (c->n_sil++ == 0) {
            c->sil_line = ln;
        }
        return 0;
    }
    if (k == K_COUNT) {
        fprintf(c->err, "%s:%ld: unknown key '%s'\n", c->name, ln, key);
        return -EINVAL;
    }
    if (k != K_WHEEL && k != K_SURFACE && c->line[k] != 0) {
        return fail(c, ln, k, "given twice (first on line %ld)", c->line[k]);
    }
    c->line[k] = ln;
    switch (k) {
    case K_EPOCH:
        return vec(c, ln, k, v, &s->epoch_mjd_utc, 1);
    case K_DURATION:
        return positive(c, ln, k, v, &s->duration_s);
    case K_STEP:
        return positive(c, ln, k, v, &s->step_s);
    case K_OUTPUT:
        return positive(c, ln, k, v, &s->output_s);
    case K_GM:
        return positive(c, ln, k, v, &s->cfg.gm_m3_s2);
    case K_GRAVITY:
        return parse_gravity(c, ln, v, &s->cfg);
    case K_R:
        return vec(c, ln, k, v, s->r_icrf_m, 3);
    case K_V:
        return vec(c, ln, k, v, s->v_icrf_m_s, 3);
    case K_MASS:
        return positive(c, ln, k, v, &s->sc.mass_kg);
    case K_INERTIA: {
        double i6[6];
        if (vec(c, ln, k, v, i6, 6) != 0) {
            return -EINVAL;
        }
        s->sc.inertia_kg_m2[0][0] = i6[0];
        s->sc.inertia_kg_m2[1][1] = i6[1];
        s->sc.inertia_kg_m2[2][2] = i6[2];
        s->sc.inertia_kg_m2[0][1] = s->sc.inertia_kg_m2[1][0] = i6[3];
        s->sc.inertia_kg_m2[0][2] = s->sc.inertia_kg_m2[2][0] = i6[4];
        s->sc.inertia_kg_m2[1][2] = s->sc.inertia_kg_m2[2][1] = i6[5];
        return 0;
    }
    case K_Q:
        if (vec(c, ln, k, v, s->q_icrf_body, 4) != 0) {
            return -EINVAL;
        }
        if (fabs(nadir_quat_norm(s->q_icrf_body) - 1.0) > 1e-6) {
            return fail(c, ln, k, "norm %.17g is not 1 (to 1e-6)",
                        nadir_quat_norm(s->q_icrf_body));
        }
        return 0;
    case K_W:
        return vec(c, ln, k, v, s->w_body_rad_s, 3);
    case K_TORQUES: {
        uint32_t m = 0;
        if (parse_torques(c, ln, v, &m) != 0) {
            return -EINVAL;
        }
        s->cfg.torques |= m;
        return 0;
    }
    case K_WHEEL: {
        double w9[9];
        size_t got = 0;
        const char *why = "";
        nadir_wheel_t *w;
        if (s->sc.n_wheels >= NADIR_MAX_WHEELS) {
            return fail(c, ln, k, "too many wheels (at most %d)", NADIR_MAX_WHEELS);
        }
        if (scn_numbers(v, w9, 7, 9, &got, &why) != 0 || got == 8) {
            return fail(c, ln, k, "%s (want ax ay az J_kg_m2 speed_rad_s "
                        "max_torque_N_m max_speed_rad_s [coulomb_N_m viscous_N_m_s])",
                        got == 8 ? "8 numbers" : why);
        }
        c->wheel_line[s->sc.n_wheels] = ln;
        w = &s->sc.wheels[s->sc.n_wheels];
        memcpy(w->axis_body, w9, sizeof w->axis_body);
        w->inertia_kg_m2 = w9[3];
        s->wheel_speed_rad_s[s->sc.n_wheels] = w9[4];
        w->max_torque_N_m = w9[5];
        w->max_speed_rad_s = w9[6];
        w->coulomb_N_m = (got == 9) ? w9[7] : 0.0;
        w->viscous_N_m_s = (got == 9) ? w9[8] : 0.0;
        s->sc.n_wheels++;
        return 0;
    }
    case K_WHEEL_TORQUE: {
        const char *why = "";
        if (scn_numbers(v, wheel_torque, 1, NADIR_MAX_WHEELS, n_wheel_torque, &why) != 0) {
            return fail(c, ln, k, "%s (one torque per wheel, at most %d)", why,
                        NADIR_MAX_WHEELS);
        }
        s->have_wheel_torque = 1;
        return 0;
    }
    case K_SURFACE: {
        double s10[10];
        nadir_surface_t *f;
        if (s->sc.n_surfaces >= NADIR_MAX_SURFACES) {
            return fail(c, ln, k, "too many surfaces (at most %d)", NADIR_MAX_SURFACES);
        }
        if (vec(c, ln, k, v, s10, 10) != 0) {
            return -EINVAL;
        }
        c->surface_line[s->sc.n_surfaces] = ln;
        f = &s->sc.surfaces[s->sc.n_surfaces++];
        f->area_m2 = s10[0];
        memcpy(f->normal_body, s10 + 1, sizeof f->normal_body);
        memcpy(f->cp_body_m, s10 + 4, sizeof f->cp_body_m);
        f->cd = s10[7];
        f->rho_spec = s10[8];
        f->rho_diff = s10[9];
        return 0;
    }
    case K_CONTROL:
        s->cfg.torques |= NADIR_TORQUE_CONTROL;
        return vec(c, ln, k, v, s->cmd.torque_body_N_m, 3);
    case K_DENSITY:
        return nonneg(c, ln, k, v, &s->env.density_kg_m3);
    case K_SUN: {
        double n;
        if (vec(c, ln, k, v, s->env.sun_icrf, 3) != 0) {
            return -EINVAL;
        }
        n = nadir_vec3_norm(s->env.sun_icrf);
        if (!(n > 0.0)) {
            return fail(c, ln, k, "must be a non-zero direction");
        }
        nadir_vec3_scale(s->env.sun_icrf, 1.0 / n, s->env.sun_icrf);
        return 0;
    }
    case K_FLUX:
        return nonneg(c, ln, k, v, &s->env.solar_flux_W_m2);
    case K_SUN_FRACTION:
        if (vec(c, ln, k, v, &s->env.sun_fraction, 1) != 0) {
            return -EINVAL;
        }
        if (s->env.sun_fraction < 0.0 || s->env.sun_fraction > 1.0) {
            return fail(c, ln, k, "must be in [0, 1]");
        }
        return 0;
    case K_GFILE:
        if (*v == '\0') {
            return fail(c, ln, k, "no value (want the path of an ICGEM .gfc file)");
        }
        memcpy(c->gfc_path, v, strlen(v) + 1);   /* v is shorter than a line */
        return 0;
    case K_RE:
        return positive(c, ln, k, v, &s->cfg.re_m);
    case K_J2:
        return within(c, ln, k, v, &s->cfg.zonal_j[0], SCN_J2_MAX, "");
    case K_DRAG:
        return on_off(c, ln, k, v, &s->cfg.drag);
    case K_SRP:
        return on_off(c, ln, k, v, &s->cfg.srp);
    case K_THIRD:
        return parse_third(c, ln, v, &s->cfg.third_body);
    case K_AREA:
        return positive(c, ln, k, v, &s->cfg.area_m2);
    case K_CD:
        return nonneg(c, ln, k, v, &s->cfg.cd);
    case K_CR:
        return nonneg(c, ln, k, v, &s->cfg.cr);
    case K_F107:
    case K_F107A: {
        double *f = (k == K_F107) ? &s->cfg.atmos.f107_sfu : &s->cfg.atmos.f107a_sfu;
        if (positive(c, ln, k, v, f) != 0) {
            return -EINVAL;
        }
        if (*f > NADIR_ATMOS_FLUX_MAX_SFU) {
            return fail(c, ln, k, "must be in (0, %g] sfu", NADIR_ATMOS_FLUX_MAX_SFU);
        }
        return 0;
    }
    case K_AP:
        if (nonneg(c, ln, k, v, &s->cfg.atmos.ap) != 0) {
            return -EINVAL;
        }
        if (s->cfg.atmos.ap > NADIR_ATMOS_AP_MAX) {
            return fail(c, ln, k, "must be in [0, %g]", NADIR_ATMOS_AP_MAX);
        }
        return 0;
    case K_DUT1:
        return within(c, ln, k, v, &s->cfg.eop.dut1_s, 2.0, "s");
    case K_XP:
        return within(c, ln, k, v, &s->cfg.eop.xp_rad, NADIR_EARTH_MAX_POLAR_RAD, "rad");
    case K_YP:
        return within(c, ln, k, v, &s->cfg.eop.yp_rad, NADIR_EARTH_MAX_POLAR_RAD, "rad");
    default:
        return fail(c, ln, k, "internal: unhandled key");
    }
}

static const char *wheel_problem(const nadir_wheel_t *w)
{
    if (fabs(nadir_vec3_norm(w->axis_body) - 1.0) > NADIR_UNIT_TOL) {
        return "spin axis is not a unit vector (to 1e-6)";
    }
    if (!(w->inertia_kg_m2 > 0.0)) {
        return "J_kg_m2 must be > 0";
    }
    if (!(w->max_torque_N_m > 0.0)) {
        return "max_torque_N_m must be > 0";
    }
    if (!(w->max_speed_rad_s > 0.0)) {
        return "max_speed_rad_s must be > 0";
    }
    if (w->coulomb_N_m < 0.0 || w->viscous_N_m_s < 0.0) {
        return "friction coefficients must be >= 0";
    }
    return NULL;
}

static const char *surface_problem(const nadir_surface_t *f)
{
    if (f->area_m2 < 0.0) {
        return "area_m2 must be >= 0";
    }
    if (fabs(nadir_vec3_norm(f->normal_body) - 1.0) > NADIR_UNIT_TOL) {
        return "normal is not a unit vector (to 1e-6)";
    }
    if (f->cd < 0.0) {
        return "cd must be >= 0";
    }
    if (f->rho_spec < 0.0 || f->rho_spec > 1.0 || f->rho_diff < 0.0
        || f->rho_diff > 1.0 || f->rho_spec + f->rho_diff > 1.0) {
        return "rho_spec and rho_diff must be in [0, 1] with a sum <= 1";
    }
    return NULL;
}

/* Epoch, duration, step and output interval. */
static int check_time(pctx_t *c, scn_t *s)
{
    double ratio;
    uint32_t flags = 0;
    nadir_time_t t_end;
    if (nadir_time_from_mjd_utc(s->epoch_mjd_utc, &s->t0, &flags) != NADIR_OK) {
        return fail(c, c->line[K_EPOCH], K_EPOCH,
                    "outside the supported span (UTC MJD %d to %d)",
                    NADIR_TIME_MJD_MIN, NADIR_TIME_MJD_MAX);
    }
    if (!given(c, K_OUTPUT)) {
        s->output_s = s->step_s;
    }
    if (s->step_s < SCN_MIN_STEP_S) {
        return fail(c, c->line[K_STEP], K_STEP,
                    "%.17g s is below %g s: steps are whole nanoseconds of TT "
                    "(step_s must be >= %g s)", s->step_s, SCN_MIN_STEP_S, SCN_MIN_STEP_S);
    }
    ratio = s->duration_s / s->step_s;
    if (!(ratio <= SCN_MAX_STEPS) || fabs(ratio - floor(ratio + 0.5)) > 1e-9 * ratio) {
        return fail(c, c->line[K_DURATION], K_DURATION,
                    "must be a whole number of step_s, at most %g steps "
                    "(%.17g / %.17g = %.17g)", SCN_MAX_STEPS,
                    s->duration_s, s->step_s, ratio);
    }
    s->n_steps = (long)floor(ratio + 0.5);    /* 1 .. 1e9: checked above */
    ratio = s->output_s / s->step_s;
    if (ratio < 0.5 || ratio > SCN_MAX_STEPS || fabs(ratio - floor(ratio + 0.5)) > 1e-9 * ratio) {
        return fail(c, c->line[K_OUTPUT], K_OUTPUT,
                    "must be a whole multiple of step_s, 1 to %g times it "
                    "(%.17g / %.17g = %.17g)", SCN_MAX_STEPS,
                    s->output_s, s->step_s, ratio);
    }
    s->output_every = (long)floor(ratio + 0.5);
    if (nadir_time_add(s->t0, s->duration_s, &t_end, NULL) != NADIR_OK
        || nadir_time_to_utc(t_end, &(int32_t){0}, &(double){0.0}, NULL) != NADIR_OK) {
        return fail(c, c->line[K_DURATION], K_DURATION,
                    "the run would end outside the supported time span");
    }
    return 0;
}

/* The gravity_file path: absolute, or relative to the scenario's
 * directory. */
static int gfc_path(const pctx_t *c, char *out, size_t size)
{
    const char *slash = strrchr(c->name, '/');
    int n;
    if (c->gfc_path[0] == '/' || slash == NULL || strcmp(c->name, "-") == 0) {
        n = snprintf(out, size, "%s", c->gfc_path);
    } else if ((size_t)(slash - c->name) >= size) {
        return -ENAMETOOLONG;  /* (and the int of %.*s below cannot overflow) */
    } else {
        n = snprintf(out, size, "%.*s/%s", (int)(slash - c->name), c->name, c->gfc_path);
    }
    return (n < 0 || (size_t)n >= size) ? -1 : 0;
}

/* Read an ICGEM file into s->cfg.field to degree s->cfg.degree. */
static int load_gfc(const pctx_t *c, scn_t *s)
{
    /* NADIR_GFC_MAX_LINE + 1: a '\r' before the '\n' is the parser's to
     * drop; it checks the length without it */
    static const in_limits_t lim = {NADIR_GFC_MAX_LINE + 1, SCN_GFC_MAX_LINES,
                                    SCN_GFC_MAX_BYTES};
    char path[SCN_MAX_PATH], why[IN_WHY_LEN + SCN_MAX_PATH];
    nadir_gfc_parser_t *ps;
    nadir_gravity_model_t *model;
    in_t *rd;
    int rc = 0, fd, got;
    size_t len = 0;
    long lg = c->line[K_GFILE];

    if (gfc_path(c, path, sizeof path) != 0) {
        return fail(c, lg, K_GFILE, "path too long");
    }
    fd = in_open(path, why, sizeof why);
    if (fd < 0) {
        return fail(c, lg, K_GFILE, "%s", why);
    }
    ps = malloc(sizeof *ps);
    model = malloc(sizeof *model);
    rd = malloc(sizeof *rd);
    if (ps == NULL || model == NULL || rd == NULL) {
        free(ps);
        free(model);
        free(rd);
        close(fd);
        return fail(c, lg, K_GFILE, "out of memory");
    }
    if (nadir_gravity_gfc_begin(ps, s->cfg.degree) != NADIR_OK) {   /* checked: 2..36 */
        rc = fail(c, c->line[K_GRAVITY], K_GRAVITY, "degree %d refused by the .gfc parser",
                  s->cfg.degree);
        close(fd);
        free(rd);
        free(ps);
        free(model);
        return rc;
    }
    if (in_init(rd, fd, NULL, &lim) != 0) {
        rc = fail(c, lg, K_GFILE, "'%s': %s", path, rd->why);
        goto out;
    }
    /* bound: SCN_GFC_MAX_LINES (in_line stops there); the parser ignores
     * nothing after an error */
    while ((got = in_line(rd, &len)) == 1) {
        if (nadir_gravity_gfc_line(ps, rd->buf, len) != NADIR_OK) {
            break;
        }
    }
    if (got < 0 && rd->err_long) {
        rc = fail(c, lg, K_GFILE, "%s:%lu: %s (over %d characters)", path, rd->err_line,
                  nadir_gfc_error_str(NADIR_GFC_ELONG), NADIR_GFC_MAX_LINE);
    } else if (got < 0 && rd->err_line > 0) {
        rc = fail(c, lg, K_GFILE, "%s:%lu: %s", path, rd->err_line, rd->why);
    } else if (got < 0) {
        rc = fail(c, lg, K_GFILE, "'%s': %s", path, rd->why);
    } else if (ps->error == NADIR_GFC_OK && nadir_gravity_gfc_finish(ps, model) == NADIR_OK) {
        s->cfg.field = *model;
    } else if (ps->error == NADIR_GFC_EDEGREE && !ps->in_data) {
        rc = fail(c, c->line[K_GRAVITY], K_GRAVITY,
                  "degree %d is above max_degree %d of '%s' (gravity_file, line %ld)",
                  s->cfg.degree, ps->max_degree, path, lg);
    } else if (ps->error_n >= 0 && ps->error_m >= 0) {
        rc = fail(c, lg, K_GFILE, "%s:%lu: %s (n = %d, m = %d)", path, ps->error_line,
                  nadir_gfc_error_str(ps->error), ps->error_n, ps->error_m);
    } else {
        rc = fail(c, lg, K_GFILE, "%s:%lu: %s", path, ps->error_line,
                  nadir_gfc_error_str(ps->error));
    }
out:
    close(fd);
    free(rd);
    free(ps);
    free(model);
    return rc;
}

/* The gravity model and the keys that go with it. */
static int check_gravity(const pctx_t *c, scn_t *s)
{
    nadir_gravity_t g = s->cfg.gravity;
    int zonal_like = (g == NADIR_GRAVITY_J2 || g == NADIR_GRAVITY_ZONAL);
    if (given(c, K_GM) && g == NADIR_GRAVITY_NONE) {
        return fail(c, c->line[K_GM], K_GM, "has no effect with gravity = none");
    }
    if (given(c, K_GM) && g == NADIR_GRAVITY_FIELD) {
        return fail(c, c->line[K_GM], K_GM,
                    "not allowed with gravity = field:N, which always uses the GM "
                    "of its model (%s)",
                    given(c, K_GFILE) ? "the gravity_file header's" : "EGM2008: 3.986004415e14");
    }
    if (given(c, K_RE) && g == NADIR_GRAVITY_FIELD) {
        return fail(c, c->line[K_RE], K_RE,
                    "not allowed with gravity = field:N, which always uses the "
                    "reference radius of its model (%s)",
                    given(c, K_GFILE) ? "the gravity_file header's" : "EGM2008: 6378136.3 m");
    }
    if (given(c, K_RE) && !zonal_like) {
        return fail(c, c->line[K_RE], K_RE, "only with gravity = j2 or zonal:N");
    }
    if (given(c, K_J2) && !zonal_like) {
        return fail(c, c->line[K_J2], K_J2, "only with gravity = j2 or zonal:N");
    }
    if (given(c, K_GFILE) && g != NADIR_GRAVITY_FIELD) {
        return fail(c, c->line[K_GFILE], K_GFILE, "only with gravity = field:N");
    }
    if (zonal_like && !given(c, K_GM)) {
        /* the J_n are EGM2008's: so is the GM that goes with them */
        s->cfg.gm_m3_s2 = s->cfg.field.gm_m3_s2;
    }
    if (g == NADIR_GRAVITY_FIELD) {
        if (given(c, K_GFILE)) {
            if (load_gfc(c, s) != 0) {
                return -EINVAL;
            }
        } else if (s->cfg.degree > s->cfg.field.degree) {
            return fail(c, c->line[K_GRAVITY], K_GRAVITY,
                        "degree %d is above %d, the degree of the compiled-in "
                        "EGM2008 model", s->cfg.degree, s->cfg.field.degree);
        }
        s->cfg.gm_m3_s2 = s->cfg.field.gm_m3_s2;
    }
    return 0;
}

/* Drag, radiation pressure and their cannonball. */
static int check_forces(const pctx_t *c, const scn_t *s)
{
    static const int sw[2] = {K_DRAG, K_SRP};
    int i;
    for (i = 0; i < 2; i++) {
        int on = (sw[i] == K_DRAG) ? s->cfg.drag : s->cfg.srp;
        if (on && !given(c, K_AREA)) {
            return fail(c, c->line[sw[i]], sw[i], "'on' needs area_m2 (the cannonball area, m^2)");
        }
        if (on && !given(c, K_MASS)) {
            return fail(c, c->line[sw[i]], sw[i], "'on' needs mass_kg");
        }
    }
    if (given(c, K_AREA) && !s->cfg.drag && !s->cfg.srp) {
        return fail(c, c->line[K_AREA], K_AREA, "has no effect: drag and srp are off");
    }
    if (given(c, K_CD) && !s->cfg.drag) {
        return fail(c, c->line[K_CD], K_CD, "has no effect: drag is off");
    }
    if (given(c, K_CR) && !s->cfg.srp) {
        return fail(c, c->line[K_CR], K_CR, "has no effect: srp is off");
    }
    return 0;
}

/* A density model is evaluated: orbit drag, or the aerodynamic torque
 * with the environment from the models. */
static int density_in_use(const scn_t *s)
{
    return s->cfg.drag
           || ((s->cfg.torques & NADIR_TORQUE_AERO) != 0 && !s->env_fixed);
}

/* The attitude environment: fixed by the file, or from the models. */
static int check_env(const pctx_t *c, scn_t *s)
{
    static const int ek[4] = {K_DENSITY, K_SUN, K_FLUX, K_SUN_FRACTION};
    static const int wk[3] = {K_F107, K_F107A, K_AP};
    int aero = (s->cfg.torques & NADIR_TORQUE_AERO) != 0;
    int srp = (s->cfg.torques & NADIR_TORQUE_SRP) != 0;
    int first = -1, i;
    double f;
    if ((aero || srp) && s->sc.n_surfaces == 0) {
        return fail(c, c->line[K_TORQUES], K_TORQUES, "aero and srp need at least one surface");
    }
    for (i = 0; i < 4; i++) {
        if (given(c, ek[i]) && (first < 0 || c->line[ek[i]] < c->line[first])) {
            first = ek[i];
        }
    }
    s->env_fixed = (first >= 0);
    if (first >= 0) {
        if (!aero && !srp) {
            return fail(c, c->line[first], first,
                        "has no effect: torques has neither aero nor srp");
        }
        if (given(c, K_DENSITY) && !aero) {
            return fail(c, c->line[K_DENSITY], K_DENSITY, "has no effect without torques = aero");
        }
        for (i = 1; i < 4; i++) {
            if (given(c, ek[i]) && !srp) {
                return fail(c, c->line[ek[i]], ek[i], "has no effect without torques = srp");
            }
        }
        if (aero && !given(c, K_DENSITY)) {
            return fail(c, c->line[K_TORQUES], K_TORQUES,
                        "aero needs density_kg_m3 when the environment is fixed "
                        "(%s on line %ld); give it, or remove the fixed values to "
                        "use the models", key_names[first], c->line[first]);
        }
        if (srp && !given(c, K_SUN)) {
            return fail(c, c->line[K_TORQUES], K_TORQUES,
                        "srp needs sun_icrf when the environment is fixed "
                        "(%s on line %ld); give it, or remove the fixed values to "
                        "use the models", key_names[first], c->line[first]);
        }
    }
    for (i = 0; i < 3; i++) {
        if (given(c, wk[i]) && !density_in_use(s)) {
            return fail(c, c->line[wk[i]], wk[i],
                        "has no effect: no density model is in use (drag is off%s)",
                        aero ? " and the aero torque takes the fixed density_kg_m3"
                             : ", no aero torque");
        }
    }
    if (nadir_atmos_hp_flux(&s->cfg.atmos, &f) != NADIR_OK) {
        return fail(c, c->line[K_F107], K_F107, "F10.7, F10.7a and Ap give no valid flux");
    }
    return 0;
}

/* What needs the Sun and Moon series, or NULL. */
static const char *ephem_user(const scn_t *s)
{
    int env_model = !s->env_fixed
                    && (s->cfg.torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) != 0;
    if (s->cfg.drag) {
        return "drag (the density's diurnal bulge)";
    }
    if (s->cfg.srp) {
        return "srp";
    }
    if (s->cfg.third_body != 0) {
        return "third_body";
    }
    if (env_model) {
        return "the torque environment from the models";
    }
    return NULL;
}

/* What needs the Earth orientation, or NULL. */
static const char *earth_user(const scn_t *s)
{
    if (s->cfg.gravity >= NADIR_GRAVITY_J2) {
        return "the gravity field in ITRS";
    }
    if (s->cfg.drag) {
        return "drag";
    }
    if ((s->cfg.torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) != 0 && !s->env_fixed) {
        return "the torque environment from the models";
    }
    if ((s->cfg.torques & NADIR_TORQUE_AERO) != 0) {
        return "the aero torque (the Earth's rotation axis)";
    }
    return NULL;
}

/* The epoch itself (jd0 = epoch - margin) is outside [lo, hi]. */
static int out_at_start(double jd0, double margin_d, double lo, double hi)
{
    return jd0 < lo || jd0 + 2.0 * margin_d > hi;
}

/* The run lies in the spans of the models it uses, with a margin of one
 * cache grid interval and one step at each end: the propagator's caches
 * read the grid point after the epoch. */
static int check_span(const pctx_t *c, const scn_t *s)
{
    double j1, j2, jd0, jd1, margin_d = (NADIR_ORBIT_CACHE_GRID_S + s->step_s) / 86400.0;
    nadir_time_t t_end;
    const char *eu = earth_user(s), *pu = ephem_user(s);
    double e_lo = SCN_JD_J2000 - SCN_DAYS_PER_CENTURY * NADIR_EARTH_MAX_CENTURIES;
    double e_hi = SCN_JD_J2000 + SCN_DAYS_PER_CENTURY * NADIR_EARTH_MAX_CENTURIES;
    nadir_time_tt_jd(s->t0, &j1, &j2);
    jd0 = j1 + j2 - margin_d;
    (void)nadir_time_add(s->t0, s->duration_s, &t_end, NULL);   /* checked */
    nadir_time_tt_jd(t_end, &j1, &j2);
    jd1 = j1 + j2 + margin_d;
    if (pu != NULL && (jd0 < NADIR_EPHEM_JD_MIN || jd1 > NADIR_EPHEM_JD_MAX)) {
        int k = out_at_start(jd0, margin_d, NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX)
                ? K_EPOCH : K_DURATION;
        return fail(c, c->line[k], k,
                    "the run (TT JD %.4f to %.4f, with a margin of %.0f s) leaves the "
                    "span of the Sun and Moon series (TT JD %.1f to %.1f, 1900-2050) "
                    "that %s needs", jd0 + margin_d, jd1 - margin_d,
                    margin_d * 86400.0, NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX, pu);
    }
    if (eu != NULL && (jd0 < e_lo || jd1 > e_hi)) {
        int k = out_at_start(jd0, margin_d, e_lo, e_hi) ? K_EPOCH : K_DURATION;
        return fail(c, c->line[k], k,
                    "the run (TT JD %.4f to %.4f, with a margin of %.0f s) leaves the "
                    "span of the Earth-orientation model (TT JD %.1f to %.1f, "
                    "1900-2100) that %s needs", jd0 + margin_d, jd1 - margin_d,
                    margin_d * 86400.0, e_lo, e_hi, eu);
    }
    return 0;
}

/* The initial position against the models that use it. */
static int check_start(const pctx_t *c, const scn_t *s)
{
    double rn = nadir_vec3_norm(s->r_icrf_m);
    nadir_gravity_t g = s->cfg.gravity;
    if (!(rn > 0.0)
        && (g != NADIR_GRAVITY_NONE || (s->cfg.torques & NADIR_TORQUE_GG) != 0)) {
        return fail(c, c->line[K_R], K_R, "must not be zero with gravity");
    }
    if (g >= NADIR_GRAVITY_J2) {
        double re = (g == NADIR_GRAVITY_FIELD) ? s->cfg.field.radius_m : s->cfg.re_m;
        if (rn < NADIR_GRAVITY_MIN_R_FRACTION * re) {
            return fail(c, c->line[K_R], K_R,
                        "|r| = %.9g m is below %g of the gravity model's reference "
                        "radius (%.9g m)", rn, NADIR_GRAVITY_MIN_R_FRACTION, re);
        }
    }
    if (density_in_use(s)) {
        double j1, j2, u1, u2, m[3][3], ri[3], lat, lon, h = -1.0e300;
        nadir_time_tt_jd(s->t0, &j1, &j2);
        if (rn >= NADIR_GEO_R_MIN_M
            && nadir_time_ut1_jd(s->t0, s->cfg.eop.dut1_s, &u1, &u2, NULL) == NADIR_OK
            && nadir_earth_icrf_to_itrs(j1, j2, u1, u2, s->cfg.eop.xp_rad, s->cfg.eop.yp_rad,
                                        s->cfg.eop.dx_rad, s->cfg.eop.dy_rad, m) == NADIR_OK) {
            nadir_mat3_mul_vec(m, s->r_icrf_m, ri);
            (void)nadir_geo_itrs_to_geodetic(ri, &lat, &lon, &h);
        }
        if (h < NADIR_ATMOS_HP_H_MIN_M) {
            return fail(c, c->line[K_R], K_R,
                        "below the density tables (%.0f km geodetic height) that %s needs",
                        NADIR_ATMOS_HP_H_MIN_M / 1e3,
                        s->cfg.drag ? "drag" : "the aero torque from the models");
        }
    }
    return 0;
}

/* The spacecraft, piece by piece, so that a message names its line. */
static int check_sc(const pctx_t *c, scn_t *s, const double *wheel_torque,
                    size_t n_wheel_torque)
{
    nadir_sc_t part = s->sc;
    size_t n;
    part.n_wheels = 0;
    part.n_surfaces = 0;
    if (nadir_body_check(&part) != NADIR_OK) {
        return fail(c, c->line[K_INERTIA], K_INERTIA,
                    "not a symmetric positive definite inertia whose principal "
                    "moments meet the triangle inequality");
    }
    for (n = 0; n < s->sc.n_wheels; n++) {        /* bound: NADIR_MAX_WHEELS */
        const char *why = wheel_problem(&s->sc.wheels[n]);
        if (why != NULL) {
            return fail(c, c->wheel_line[n], K_WHEEL, "%s", why);
        }
        part.n_wheels = n + 1;
        if (nadir_body_check(&part) != NADIR_OK) {
            return fail(c, c->wheel_line[n], K_WHEEL,
                        "the wheels' spin inertia leaves the body with a "
                        "non-positive-definite inertia");
        }
    }
    for (n = 0; n < s->sc.n_surfaces; n++) {      /* bound: NADIR_MAX_SURFACES */
        const char *why = surface_problem(&s->sc.surfaces[n]);
        if (why != NULL) {
            return fail(c, c->surface_line[n], K_SURFACE, "%s", why);
        }
    }
    if (s->have_wheel_torque) {
        if (n_wheel_torque != s->sc.n_wheels) {
            return fail(c, c->line[K_WHEEL_TORQUE], K_WHEEL_TORQUE,
                        "%zu torques for %zu wheels", n_wheel_torque, s->sc.n_wheels);
        }
        memcpy(s->cmd.wheel_torque_N_m, wheel_torque, n_wheel_torque * sizeof(double));
    }
    return 0;
}

/* ---- the library's input envelope (nadir/envelope.h) ------------------
 * Each value the library would refuse is named here with its key, its
 * line and the allowed range, before the library sees it. */

/* lo <= v <= hi, or an error naming what, v and the range. */
static int in_range(const pctx_t *c, long ln, int key, const char *what, double v,
                    double lo, double hi, const char *unit)
{
    if (v >= lo && v <= hi) {
        return 0;
    }
    return fail(c, ln, key, "%s%s%g is outside [%g, %g]%s%s", what, what[0] != '\0' ? " " : "",
                v, lo, hi, unit[0] != '\0' ? " " : "", unit);
}

/* |v| without overflow for any finite v (1e300 stays 1e300). */
static double norm3(const double v[3])
{
    double m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2]))), u[3];
    if (!(m > 0.0) || !isfinite(m)) {
        return m;
    }
    nadir_vec3_scale(v, 1.0 / m, u);
    return m * nadir_vec3_norm(u);
}

/* Every component of v[0..n) in [-lim, lim]. */
static int comps_in_range(const pctx_t *c, long ln, int key, const double *v, size_t n,
                          double lim, const char *unit)
{
    size_t i;
    for (i = 0; i < n; i++) {
        if (in_range(c, ln, key, "", v[i], -lim, lim, unit) != 0) {
            return -EINVAL;
        }
    }
    return 0;
}

/* A value the envelope bounds, once the sign checks (wheel_problem,
 * surface_problem, the inertia check) have had their say: only positive
 * values are compared here, so that their messages stay as they are. */
static int pos_in_range(const pctx_t *c, long ln, int key, const char *what, double v,
                        double lo, double hi, const char *unit)
{
    return (v > 0.0) ? in_range(c, ln, key, what, v, lo, hi, unit) : 0;
}

static int wheel_in_envelope(const pctx_t *c, const scn_t *s, size_t n)
{
    const nadir_wheel_t *w = &s->sc.wheels[n];
    long ln = c->wheel_line[n];
    if (pos_in_range(c, ln, K_WHEEL, "J_kg_m2", w->inertia_kg_m2, NADIR_MIN_WHEEL_INERTIA_KG_M2,
                     NADIR_MAX_WHEEL_INERTIA_KG_M2, "kg m^2") != 0
        || pos_in_range(c, ln, K_WHEEL, "max_torque_N_m", w->max_torque_N_m, 0.0,
                        NADIR_MAX_WHEEL_TORQUE_N_M, "N m") != 0
        || pos_in_range(c, ln, K_WHEEL, "max_speed_rad_s", w->max_speed_rad_s, 0.0,
                        NADIR_MAX_WHEEL_SPEED_RAD_S, "rad/s") != 0
        || pos_in_range(c, ln, K_WHEEL, "coulomb_N_m", w->coulomb_N_m, 0.0,
                        NADIR_MAX_COULOMB_N_M, "N m") != 0
        || pos_in_range(c, ln, K_WHEEL, "viscous_N_m_s", w->viscous_N_m_s, 0.0,
                        NADIR_MAX_VISCOUS_N_M_S, "N m s") != 0) {
        return -EINVAL;
    }
    if (!(fabs(s->wheel_speed_rad_s[n]) <= w->max_speed_rad_s)) {
        return fail(c, ln, K_WHEEL, "speed_rad_s %g is outside [%g, %g] rad/s (the wheel's "
                    "max_speed_rad_s)", s->wheel_speed_rad_s[n], -w->max_speed_rad_s,
                    w->max_speed_rad_s);
    }
    return 0;
}

static int surface_in_envelope(const pctx_t *c, const scn_t *s, size_t n)
{
    const nadir_surface_t *f = &s->sc.surfaces[n];
    long ln = c->surface_line[n];
    if (pos_in_range(c, ln, K_SURFACE, "area_m2", f->area_m2, 0.0, NADIR_MAX_AREA_M2, "m^2") != 0
        || pos_in_range(c, ln, K_SURFACE, "cd", f->cd, 0.0, NADIR_MAX_CD, "") != 0) {
        return -EINVAL;
    }
    return comps_in_range(c, ln, K_SURFACE, f->cp_body_m, 3, NADIR_MAX_ARM_M,
                          "m (centre of pressure)");
}

/* The scalars and vectors of the file against the envelope. */
static int check_envelope(const pctx_t *c, const scn_t *s, const double *wheel_torque,
                          size_t n_wheel_torque)
{
    double rn = norm3(s->r_icrf_m);
    int grav = s->cfg.gravity != NADIR_GRAVITY_NONE || (s->cfg.torques & NADIR_TORQUE_GG) != 0;
    size_t n;
    int i;
    if (in_range(c, c->line[K_STEP], K_STEP, "", s->step_s, NADIR_MIN_STEP_S,
                 NADIR_MAX_STEP_S, "s") != 0
        || in_range(c, c->line[K_R], K_R, "|r| =", rn, (grav && rn > 0.0) ? NADIR_MIN_RADIUS_M
                                                                          : 0.0,
                    NADIR_MAX_RADIUS_M, "m") != 0
        || in_range(c, c->line[K_V], K_V, "|v| =", norm3(s->v_icrf_m_s), 0.0,
                    NADIR_MAX_SPEED_M_S, "m/s") != 0
        || in_range(c, c->line[K_W], K_W, "|w| =", norm3(s->w_body_rad_s), 0.0,
                    NADIR_MAX_RATE_RAD_S, "rad/s") != 0
        || in_range(c, c->line[K_MASS], K_MASS, "", s->sc.mass_kg, NADIR_MIN_MASS_KG,
                    NADIR_MAX_MASS_KG, "kg") != 0) {
        return -EINVAL;
    }
    for (i = 0; i < 9; i++) {
        double v = s->sc.inertia_kg_m2[i / 3][i % 3];
        if (i % 4 == 0 ? pos_in_range(c, c->line[K_INERTIA], K_INERTIA, "moment", v,
                                  NADIR_MIN_INERTIA_KG_M2, NADIR_MAX_INERTIA_KG_M2, "kg m^2")
                       : in_range(c, c->line[K_INERTIA], K_INERTIA, "product", v,
                                  -NADIR_MAX_INERTIA_KG_M2, NADIR_MAX_INERTIA_KG_M2,
                                  "kg m^2")) {
            return -EINVAL;
        }
    }
    for (n = 0; n < s->sc.n_wheels; n++) {        /* bound: NADIR_MAX_WHEELS */
        if (wheel_in_envelope(c, s, n) != 0) {
            return -EINVAL;
        }
    }
    for (n = 0; n < s->sc.n_surfaces; n++) {      /* bound: NADIR_MAX_SURFACES */
        if (surface_in_envelope(c, s, n) != 0) {
            return -EINVAL;
        }
    }
    if ((s->have_wheel_torque
         && comps_in_range(c, c->line[K_WHEEL_TORQUE], K_WHEEL_TORQUE, wheel_torque,
                           n_wheel_torque, NADIR_MAX_WHEEL_TORQUE_N_M, "N m") != 0)
        || comps_in_range(c, c->line[K_CONTROL], K_CONTROL, s->cmd.torque_body_N_m, 3,
                          NADIR_MAX_TORQUE_N_M, "N m") != 0
        || in_range(c, c->line[K_DENSITY], K_DENSITY, "", s->env.density_kg_m3, 0.0,
                    NADIR_MAX_DENSITY_KG_M3, "kg/m^3") != 0
        || in_range(c, c->line[K_FLUX], K_FLUX, "", s->env.solar_flux_W_m2, 0.0,
                    NADIR_MAX_SOLAR_FLUX_W_M2, "W/m^2") != 0
        || in_range(c, c->line[K_GM], K_GM, "", s->cfg.gm_m3_s2, 0.0, NADIR_MAX_GM_M3_S2,
                    "m^3/s^2") != 0
        || in_range(c, c->line[K_RE], K_RE, "", s->cfg.re_m, 0.0, NADIR_MAX_RADIUS_M, "m") != 0
        || in_range(c, c->line[K_AREA], K_AREA, "", s->cfg.area_m2, 0.0, NADIR_MAX_AREA_M2,
                    "m^2") != 0
        || in_range(c, c->line[K_CD], K_CD, "", s->cfg.cd, 0.0, NADIR_MAX_CD, "") != 0
        || in_range(c, c->line[K_CR], K_CR, "", s->cfg.cr, 0.0, NADIR_MAX_CR, "") != 0) {
        return -EINVAL;
    }
    return 0;
}

/* One step from the initial state, as the run will take it. */
static int trial_step(const pctx_t *c, const scn_t *s)
{
    nadir_prop_t *p = malloc(sizeof *p);
    nadir_state_t *st = malloc(sizeof *st);
    nadir_env_t work;
    const nadir_env_t *env = NULL;
    nadir_status_t rc;
    int out = 0;
    if (p == NULL || st == NULL) {
        free(p);
        free(st);
        return fail(c, 0, -1, "out of memory");
    }
    rc = nadir_prop_init(p, &s->sc, &s->cfg);
    if (rc != NADIR_OK) {
        out = fail(c, 0, -1, "the spacecraft or force model was rejected (%s)",
                   nadir_status_str(rc));
    } else if ((rc = nadir_state_init(st, p, s->t0, s->r_icrf_m, s->v_icrf_m_s, s->q_icrf_body,
                                      s->w_body_rad_s, s->wheel_speed_rad_s)) != NADIR_OK) {
        out = fail(c, 0, -1, "the initial state was rejected (%s)", nadir_status_str(rc));
    } else if (scn_env(s, st, &work, &env) != 0
               || (rc = nadir_prop_step(p, st, env, &s->cmd, s->step_s)) < 0) {
        out = (rc == NADIR_ERESULT)
              ? fail(c, 0, -1, "the first step fails (ERESULT): its result leaves the "
                     "library's envelope (a rate, wheel speed, distance or speed beyond "
                     "the limits of docs/scenario.md)")
              : fail(c, 0, -1, "the first step fails (%s): the models cannot be "
                     "evaluated at the initial state with step_s = %.17g s",
                     nadir_status_str(rc), s->step_s);
    }
    free(p);
    free(st);
    return out;
}

/* Whole-scenario checks, after every line is read. */
static int finish(pctx_t *c, scn_t *s, const double *wheel_torque,
                  size_t n_wheel_torque)
{
    int k;
    for (k = 0; k < K_COUNT; k++) {
        if (key_required[k] && !given(c, k)) {
            return fail(c, 0, k, "missing (required)");
        }
    }
    if (check_envelope(c, s, wheel_torque, n_wheel_torque) != 0 || check_time(c, s) != 0) {
        return -EINVAL;
    }
    if (s->cfg.gravity == NADIR_GRAVITY_NONE && (s->cfg.torques & NADIR_TORQUE_GG) != 0) {
        return fail(c, c->line[K_TORQUES], K_TORQUES,
                    "gg needs a gravity model (gravity = none)");
    }
    if (check_gravity(c, s) != 0 || check_forces(c, s) != 0 || check_env(c, s) != 0
        || check_span(c, s) != 0 || check_start(c, s) != 0
        || check_sc(c, s, wheel_torque, n_wheel_torque) != 0) {
        return -EINVAL;
    }
    return trial_step(c, s);
}

int scn_env(const scn_t *s, const nadir_state_t *st, nadir_env_t *work,
            const nadir_env_t **env)
{
    if (!s->env_fixed) {
        *env = NULL;
        return 0;
    }
    *work = s->env;
    if ((s->cfg.torques & NADIR_TORQUE_AERO) != 0) {
        /* v_rel = v - w x r, w along the CIP at the rate of the Earth
         * rotation angle (IERS Conventions 2010, eq. 5.15).  The CIP in
         * ICRF is the third row of Q^T (GCRS -> CIRS: its z axis is the
         * CIP), so polar motion and the rotation angle do not enter. */
        double j1, j2, q[3][3], w[3], wxr[3];
        const nadir_pos_t *p = &st->pos[NADIR_FRAME_ICRF];
        int i;
        nadir_time_tt_jd(st->t, &j1, &j2);
        nadir_status_t st_q = nadir_earth_icrf_to_cirs(j1, j2, s->cfg.eop.dx_rad,
                                                       s->cfg.eop.dy_rad, q);
        if (st_q != NADIR_OK) {
            return nadir_adapter_errno(st_q);
        }
        for (i = 0; i < 3; i++) {
            w[i] = NADIR_EARTH_ERA_RATE_RAD_S * q[2][i];
        }
        nadir_vec3_cross(w, p->r_m, wxr);
        nadir_vec3_axpy(p->v_m_s, -1.0, wxr, work->v_rel_icrf_m_s);
    }
    *env = work;
    return 0;
}

int scn_parse(FILE *in, const char *name, scn_t *s, FILE *err)
{
    static const in_limits_t lim = {SCN_MAX_LINE, SCN_MAX_LINES, SCN_MAX_BYTES};
    pctx_t *c;
    in_t *rd;
    double wheel_torque[NADIR_MAX_WHEELS];
    size_t n_wheel_torque = 0, len = 0;
    long ln = 0;
    int rc = -EINVAL, got;

    memset(s, 0, sizeof *s);
    nadir_prop_cfg_default(&s->cfg);
    nadir_env_default(&s->env);
    s->env.solar_flux_W_m2 = NADIR_SOLAR_FLUX_1AU_W_M2;
    s->sc.mass_kg = 1.0;
    c = calloc(1, sizeof *c);
    rd = malloc(sizeof *rd);
    if (c == NULL || rd == NULL) {
        fprintf(err, "%s: out of memory\n", name);
        free(c);
        free(rd);
        return -EINVAL;
    }
    c->name = name;
    c->err = err;
    /* the stream is unread: its descriptor, when it has one, starts at
     * the same place */
    if (in_init(rd, fileno(in), in, &lim) != 0) {
        fail(c, 0, -1, "%s", rd->why);
        goto out;
    }
    /* bound: SCN_MAX_LINES lines (in_line stops there) */
    while ((got = in_line(rd, &len)) == 1) {
        char *line, *eq, *key, *val, *hash;
        ln = (long)rd->line;
        hash = strchr(rd->buf, '#');
        if (hash != NULL) {
            *hash = '\0';
        }
        line = scn_trim(rd->buf);
        if (*line == '\0') {
            continue;
        }
        eq = strchr(line, '=');
        if (eq == NULL) {
            fail(c, ln, -1, "expected 'key = value'");
            goto out;
        }
        *eq = '\0';
        key = scn_trim(line);
        val = scn_trim(eq + 1);
        if (*key == '\0') {
            fail(c, ln, -1, "missing key before '='");
            goto out;
        }
        if (parse_line(c, s, ln, key, val, wheel_torque, &n_wheel_torque) != 0) {
            goto out;
        }
    }
    if (got < 0) {
        fail(c, (long)rd->err_line, -1, "%s", rd->why);
        goto out;
    }
    rc = finish(c, s, wheel_torque, n_wheel_torque);
    if (rc == 0 && c->n_sil > 0) {
        fprintf(c->err, "%s:%ld: note: %ld sil_ key%s ignored (the SIL run's, read by "
                "nadir-fsw); q_icrf_body and w_body_rad_s are used as written\n",
                c->name, c->sil_line, c->n_sil, c->n_sil == 1 ? "" : "s");
    }
out:
    free(rd);
    free(c);
    return rc;
}
