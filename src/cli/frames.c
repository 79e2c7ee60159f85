/*
 * frames.c - two commands of the `nadir` tool (docs/cli.md):
 *
 *   nadir frames --mjd-utc T [--dut1-s X --xp-rad X --yp-rad X]
 *                [--r-icrf-m X Y Z --v-icrf-m-s X Y Z]
 *                [--site LAT_RAD LON_RAD H_M]
 *       time scales, the ICRF -> ITRS (GEOC) and ICRF -> SELC matrices, the
 *       geocentric Sun and Moon, and the LVLH and TOPO frames at one epoch;
 *   nadir geodetic --itrs-m X Y Z
 *   nadir geodetic --lat-rad A --lon-rad B --h-m C
 *       WGS84 geodetic coordinates <-> ITRS Cartesian position.
 *
 * Both print `key = values` lines, numbers with %.17g (enough digits to
 * read back the same double) separated by single spaces.  Every argument
 * is checked, and everything computed, before anything is printed: on bad
 * input a message naming the option goes to stderr, the exit status is 2
 * and stdout stays empty.  Numbers are parsed strictly: strtod must
 * consume the whole argument and the value must be finite and normal (or
 * zero): an overflow or an underflow is an error, not a rounded value.
 */
#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "input.h"
#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/geo.h"
#include "nadir/time.h"
#include "nadir/vecmath.h"

/* Most numbers an option takes. */
#define OPT_MAX_N 3

/* One command-line option: its name, how many numbers follow it, whether
 * it was given, and its values. */
typedef struct {
    const char *name;
    size_t n;
    int given;
    double v[OPT_MAX_N];
    const char *txt[OPT_MAX_N];   /* the arguments as given, for messages */
} opt_t;

/* An option not yet given: values 0 (the default of every optional one). */
#define OPT(name, n) {name, n, 0, {0.0, 0.0, 0.0}, {"0", "0", "0"}}

static void frames_usage(FILE *f)
{
    fputs("usage: nadir frames --mjd-utc T [--dut1-s X --xp-rad X --yp-rad X]\n"
          "                    [--r-icrf-m X Y Z --v-icrf-m-s X Y Z]\n"
          "                    [--site LAT_RAD LON_RAD H_M]\n"
          "  Time scales, ICRF->ITRS (icrf_to_geoc), ICRF->Moon-fixed (icrf_to_selc),\n"
          "  geocentric Moon and Sun at UTC MJD T; with r and v the LVLH frame, with a\n"
          "  site (WGS84 geodetic) the TOPO frame and the site's ICRF position.\n"
          "  EOP default to 0 (dUT1 in s, pole xp, yp in rad).  See docs/cli.md.\n", f);
}

static void geodetic_usage(FILE *f)
{
    fputs("usage: nadir geodetic --itrs-m X Y Z\n"
          "       nadir geodetic --lat-rad A --lon-rad B --h-m C\n"
          "  WGS84 geodetic latitude, east longitude (rad) and height (m) of an ITRS\n"
          "  position (m), or the ITRS position of geodetic coordinates.\n"
          "  See docs/cli.md.\n", f);
}

/* Report bad input on stderr; returns the exit status for it, 2. */
#if defined(__GNUC__)
static int bad(const char *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
#endif

static int bad(const char *cmd, const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, "nadir %s: ", cmd);
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, " (see 'nadir %s --help')\n", cmd);
    return 2;
}

/* NUM_OK when s is one whole number (strtod consumes all of it, no
 * leading space) that is finite and normal or zero; else why not. */
static num_class_t number(const char *s, double *out)
{
    const char *end;
    num_class_t c;
    if (*s == '\0' || isspace((unsigned char)*s)) {
        return NUM_NOT_A_NUMBER;
    }
    c = cli_number(s, &end, out);
    if (c != NUM_NOT_A_NUMBER && *end != '\0') {
        return NUM_NOT_A_NUMBER;
    }
    return c;
}

/* Parse argv[1..argc-1] against the options.  Returns 0 done, 1 help
 * asked for, 2 bad input (reported). */
static int parse_opts(const char *cmd, int argc, char **argv, opt_t *opts,
                      size_t nopts)
{
    const opt_t *last = NULL;
    int i = 1;
    while (i < argc) {
        const char *a = argv[i];
        opt_t *o = NULL;
        double x;
        size_t k;
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            return 1;
        }
        for (k = 0; k < nopts; k++) {
            if (strcmp(a, opts[k].name) == 0) {
                o = &opts[k];
                break;
            }
        }
        if (o == NULL) {
            if (last != NULL && number(a, &x) != NUM_NOT_A_NUMBER) {
                return bad(cmd, "option '%s': takes %zu number%s; extra argument '%s'",
                           last->name, last->n, last->n == 1 ? "" : "s", a);
            }
            if (a[0] == '-') {
                return bad(cmd, "unknown option '%s'", a);
            }
            return bad(cmd, "unexpected argument '%s'", a);
        }
        if (o->given) {
            return bad(cmd, "option '%s': given twice", o->name);
        }
        for (k = 0; k < o->n; k++) {
            const char *s;
            num_class_t r;
            if (i + 1 + (int)k >= argc || strncmp(argv[i + 1 + (int)k], "--", 2) == 0) {
                return bad(cmd, "option '%s': needs %zu number%s, got %zu", o->name,
                           o->n, o->n == 1 ? "" : "s", k);
            }
            s = argv[i + 1 + (int)k];
            o->txt[k] = s;
            r = number(s, &o->v[k]);
            if (r != NUM_OK) {
                return bad(cmd, "option '%s': '%s' is %s", o->name, s, cli_number_why(r));
            }
        }
        o->given = 1;
        last = o;
        i += 1 + (int)o->n;
    }
    return 0;
}

static void print_vec(const char *key, const double *x, size_t n)
{
    size_t k;
    printf("%s =", key);
    for (k = 0; k < n; k++) {
        printf(" %.17g", x[k] + 0.0); /* + 0.0: -0 prints as 0 */
    }
    putchar('\n');
}

static void print_mat(const char *key, double m[3][3])
{
    int i, j;
    printf("%s =", key);
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            printf(" %.17g", m[i][j] + 0.0);
        }
    }
    putchar('\n');
}

/* Everything `nadir frames` prints, computed before any of it is. */
typedef struct {
    double dat_s, era_rad;
    double icrf_to_geoc[3][3], icrf_to_selc[3][3];
    double moon_icrf_m[3], sun_icrf_m[3];
    double icrf_to_lvlh[3][3];
    double icrf_to_topo[3][3], site_icrf_m[3];
    uint32_t flags;
} frames_out_t;

enum { F_MJD, F_DUT1, F_XP, F_YP, F_R, F_V, F_SITE, F_COUNT };

/* Compute the output of `nadir frames`; 0 done, 2 input rejected by the
 * core (reported, naming the option). */
static int frames_compute(opt_t *o, frames_out_t *out)
{
    static const char cmd[] = "frames";
    const double mjd = o[F_MJD].v[0];
    const double dut1_s = o[F_DUT1].v[0], xp = o[F_XP].v[0], yp = o[F_YP].v[0];
    double tt1, tt2, ut1_1, ut1_2, probe[3][3];
    nadir_time_t t;

    out->flags = 0;
    /* The int32_t cast runs only after nadir_time_from_mjd_utc accepted
     * mjd, i.e. within NADIR_TIME_MJD_MIN..MAX: it is defined. */
    if (nadir_time_from_mjd_utc(mjd, &t, &out->flags) != NADIR_OK
        || nadir_time_tai_minus_utc((int32_t)floor(mjd), &out->dat_s, &out->flags)
               != NADIR_OK) {
        return bad(cmd, "option '--mjd-utc': %s is outside the span of the time "
                        "scales (UTC MJD %d to %d)",
                   o[F_MJD].txt[0], NADIR_TIME_MJD_MIN, NADIR_TIME_MJD_MAX);
    }
    nadir_time_tt_jd(t, &tt1, &tt2);
    if (nadir_time_ut1_jd(t, dut1_s, &ut1_1, &ut1_2, &out->flags) != NADIR_OK) {
        return bad(cmd, "option '--dut1-s': %s is out of range (|UT1-UTC| <= 2 s)",
                   o[F_DUT1].txt[0]);
    }
    /* The Sun and Moon series span the shortest time (TT 1900-2050), so
     * they decide the epoch range first. */
    if (nadir_ephem_sun_moon(tt1, tt2, out->sun_icrf_m, NULL, out->moon_icrf_m, NULL)
            != NADIR_OK
        || nadir_ephem_moon_orientation(tt1, tt2, out->icrf_to_selc, NULL) != NADIR_OK) {
        return bad(cmd, "option '--mjd-utc': %s is outside the span of the Sun and "
                        "Moon series (TT JD %.1f to %.1f)",
                   o[F_MJD].txt[0], NADIR_EPHEM_JD_MIN, NADIR_EPHEM_JD_MAX);
    }
    /* Polar motion alone, to name the pole coordinate that is refused. */
    if (nadir_earth_tirs_to_itrs(tt1, tt2, xp, 0.0, probe) != NADIR_OK) {
        return bad(cmd, "option '--xp-rad': %s is out of range (|xp| <= %g rad)",
                   o[F_XP].txt[0], NADIR_EARTH_MAX_POLAR_RAD);
    }
    if (nadir_earth_tirs_to_itrs(tt1, tt2, 0.0, yp, probe) != NADIR_OK) {
        return bad(cmd, "option '--yp-rad': %s is out of range (|yp| <= %g rad)",
                   o[F_YP].txt[0], NADIR_EARTH_MAX_POLAR_RAD);
    }
    if (nadir_earth_icrf_to_itrs(tt1, tt2, ut1_1, ut1_2, xp, yp, 0.0, 0.0,
                                 out->icrf_to_geoc) != NADIR_OK) {
        return bad(cmd, "option '--mjd-utc': %s rejected by the Earth orientation "
                        "model (TT 1900-2100, |TT-UT1| <= %g s)",
                   o[F_MJD].txt[0], NADIR_EARTH_MAX_TT_UT1_S);
    }
    out->era_rad = nadir_earth_era(ut1_1, ut1_2);
    if (o[F_R].given
        && nadir_geo_icrf_to_lvlh(o[F_R].v, o[F_V].v, out->icrf_to_lvlh) != NADIR_OK) {
        return bad(cmd, "options '--r-icrf-m', '--v-icrf-m-s': the LVLH frame is "
                        "undefined (r zero, or v zero or parallel to r)");
    }
    if (o[F_SITE].given) {
        double r_site_itrs_m[3], itrs_to_topo[3][3];
        const double *s = o[F_SITE].v;
        if (nadir_geo_itrs_to_topo(s[0], s[1], itrs_to_topo) != NADIR_OK) {
            return bad(cmd, "option '--site': latitude %s rad is outside "
                            "[-pi/2, pi/2]", o[F_SITE].txt[0]);
        }
        if (nadir_geo_topo_site(s[0], s[1], s[2], r_site_itrs_m, itrs_to_topo)
                != NADIR_OK) {
            return bad(cmd, "option '--site': height %s m is outside [%g, %g] m",
                       o[F_SITE].txt[2], NADIR_GEO_H_MIN_M, NADIR_GEO_R_MAX_M);
        }
        nadir_geo_icrf_to_topo(out->icrf_to_geoc, itrs_to_topo, out->icrf_to_topo);
        /* r_icrf = R^T r_itrs: the site is fixed in the ITRS. */
        nadir_mat3_tmul_vec(out->icrf_to_geoc, r_site_itrs_m, out->site_icrf_m);
    }
    return 0;
}

int cmd_frames(int argc, char **argv)
{
    static const char cmd[] = "frames";
    opt_t o[F_COUNT] = {OPT("--mjd-utc", 1),  OPT("--dut1-s", 1),
                        OPT("--xp-rad", 1),   OPT("--yp-rad", 1),
                        OPT("--r-icrf-m", 3), OPT("--v-icrf-m-s", 3),
                        OPT("--site", 3)};
    frames_out_t out;
    int rc = parse_opts(cmd, argc, argv, o, F_COUNT);
    if (rc == 1) {
        frames_usage(stdout);
        return 0;
    }
    if (rc != 0) {
        return rc;
    }
    if (!o[F_MJD].given) {
        return bad(cmd, "option '--mjd-utc' is required");
    }
    if (o[F_R].given != o[F_V].given) {
        return bad(cmd, "option '%s' needs '%s' too", o[F_R].given ? "--r-icrf-m" : "--v-icrf-m-s",
                   o[F_R].given ? "--v-icrf-m-s" : "--r-icrf-m");
    }
    rc = frames_compute(o, &out);
    if (rc != 0) {
        return rc;
    }
    if ((out.flags & NADIR_FLAG_LEAP_TABLE_EXPIRED) != 0) {
        fprintf(stderr, "nadir frames: warning: UTC MJD %s is past the leap-second "
                        "table (valid before MJD %d): TAI-UTC assumed unchanged\n",
                o[F_MJD].txt[0], NADIR_TIME_LEAP_VALID_UNTIL_MJD);
    }
    print_vec("tai_minus_utc_s", &out.dat_s, 1);
    printf("tt_minus_utc_s = %.17g\n", out.dat_s + NADIR_TT_MINUS_TAI_S);
    printf("leap_table_expired = %d\n", (out.flags & NADIR_FLAG_LEAP_TABLE_EXPIRED) != 0);
    print_vec("era_rad", &out.era_rad, 1);
    print_mat("icrf_to_geoc", out.icrf_to_geoc);
    print_mat("icrf_to_selc", out.icrf_to_selc);
    print_vec("moon_icrf_m", out.moon_icrf_m, 3);
    print_vec("sun_icrf_m", out.sun_icrf_m, 3);
    if (o[F_R].given) {
        print_mat("icrf_to_lvlh", out.icrf_to_lvlh);
    }
    if (o[F_SITE].given) {
        print_mat("icrf_to_topo", out.icrf_to_topo);
        print_vec("site_icrf_m", out.site_icrf_m, 3);
    }
    return (fflush(stdout) != 0) ? 1 : 0;
}

enum { G_ITRS, G_LAT, G_LON, G_H, G_COUNT };

int cmd_geodetic(int argc, char **argv)
{
    static const char cmd[] = "geodetic";
    opt_t o[G_COUNT] = {OPT("--itrs-m", 3), OPT("--lat-rad", 1), OPT("--lon-rad", 1),
                        OPT("--h-m", 1)};
    int rc = parse_opts(cmd, argc, argv, o, G_COUNT), k;
    if (rc == 1) {
        geodetic_usage(stdout);
        return 0;
    }
    if (rc != 0) {
        return rc;
    }
    if (o[G_ITRS].given) {
        double lat, lon, h;
        for (k = G_LAT; k <= G_H; k++) {
            if (o[k].given) {
                return bad(cmd, "option '%s' cannot be combined with '--itrs-m'",
                           o[k].name);
            }
        }
        if (nadir_geo_itrs_to_geodetic(o[G_ITRS].v, &lat, &lon, &h) != NADIR_OK) {
            return bad(cmd, "option '--itrs-m': |r| = %g m is outside [%g, %g] m",
                       nadir_vec3_norm(o[G_ITRS].v), NADIR_GEO_R_MIN_M, NADIR_GEO_R_MAX_M);
        }
        printf("lat_rad = %.17g\nlon_rad = %.17g\nh_m = %.17g\n", lat, lon, h);
    } else {
        double r[3], probe[3][3];
        for (k = G_LAT; k <= G_H; k++) {
            if (!o[k].given) {
                return bad(cmd, "option '%s' is missing (give --itrs-m, or --lat-rad, "
                                "--lon-rad and --h-m)",
                           o[k].name);
            }
        }
        if (nadir_geo_itrs_to_topo(o[G_LAT].v[0], o[G_LON].v[0], probe) != NADIR_OK) {
            return bad(cmd, "option '--lat-rad': %s is outside [-pi/2, pi/2]",
                       o[G_LAT].txt[0]);
        }
        if (nadir_geo_geodetic_to_itrs(o[G_LAT].v[0], o[G_LON].v[0], o[G_H].v[0], r)
            != NADIR_OK) {
            return bad(cmd, "option '--h-m': %s is outside [%g, %g] m", o[G_H].txt[0],
                       NADIR_GEO_H_MIN_M, NADIR_GEO_R_MAX_M);
        }
        print_vec("itrs_m", r, 3);
    }
    return (fflush(stdout) != 0) ? 1 : 0;
}
