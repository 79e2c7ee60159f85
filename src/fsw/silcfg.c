/*
 * silcfg.c - the SIL scenario file (silcfg.h).
 */
#include "silcfg.h"

#include "input.h"
#include "scenario.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "nadir/geo.h"

/* One sil_ key: its name, how many numbers, the accepted range of each. */
typedef struct {
    const char *name;
    size_t nmin, nmax;
    double lo, hi;
} sil_key_t;

enum {
    SK_ERR_DEG, SK_AXIS, SK_F107, SK_F107A, SK_AP, SK_ATMOS_N, SK_ENV_PERIOD,
    SK_STATE_HZ, SK_STATUS_HZ, SK_HEALTH_HZ, SK_TIMEOUT_MAX, SK_BW, SK_DAMP,
    SK_HLIM, SK_NULL, SK_BIAS, SK_CTRL_TIMEOUT, SK_FRICTION, SK_SETTLE, SK_COUNT
};

static const sil_key_t keys[SK_COUNT] = {
    {"sil_init_lvlh_error_deg", 1, 1, 0.0, 180.0},
    {"sil_init_lvlh_axis", 3, 3, -1e9, 1e9},
    {"sil_f107_sfu", 1, 1, 1e-3, NADIR_ATMOS_FLUX_MAX_SFU},
    {"sil_f107a_sfu", 1, 1, 1e-3, NADIR_ATMOS_FLUX_MAX_SFU},
    {"sil_ap", 1, 1, 0.0, NADIR_ATMOS_AP_MAX},
    {"sil_atmos_n", 1, 1, NADIR_ATMOS_HP_N_MIN, NADIR_ATMOS_HP_N_MAX},
    {"sil_env_period_s", 1, 1, 1e-6, 3600.0},
    {"sil_state_hz", 1, 1, 1e-3, 1e4},
    {"sil_status_hz", 1, 1, 1e-3, 1e4},
    {"sil_health_hz", 1, 1, 1e-3, 1e4},
    {"sil_cmd_timeout_max_s", 1, 1, 1e-3, 3600.0},
    {"sil_ctrl_bandwidth_rad_s", 1, 1, 1e-6, 100.0},
    {"sil_ctrl_damping", 1, 1, 1e-3, 100.0},
    {"sil_ctrl_h_limit_frac", 1, 1, 0.0, 1.0},
    {"sil_ctrl_null_gain_1_s", 1, 1, 0.0, 100.0},
    {"sil_ctrl_bias_rad_s", 1, NADIR_MAX_WHEELS, -1e6, 1e6},
    {"sil_ctrl_cmd_timeout_s", 1, 1, 1e-3, 3600.0},
    {"sil_ctrl_friction_ff", 1, 1, 0.0, 1.0},
    {"sil_settle_band_deg", 1, 1, 1e-9, 180.0},
};

/* Key lines are read with the scenario parser's own number and white-space
 * rules (src/cli/scenario.h), so both files of a run agree on them. */
static int numbers(const char *v, double *out, size_t nmax, size_t *got)
{
    const char *why = "";
    return scn_numbers(v, out, 0, nmax, got, &why);
}

static void defaults(sil_cfg_t *c)
{
    size_t n;
    c->have_init_lvlh = 0;
    c->init_lvlh_error_rad = 0.0;
    c->init_lvlh_axis[0] = 1.0;
    c->init_lvlh_axis[1] = 0.0;
    c->init_lvlh_axis[2] = 0.0;
    c->indices.f107_sfu = 150.0;
    c->indices.f107a_sfu = 150.0;
    c->indices.ap = 15.0;
    c->atmos_n = 6.0;
    c->env_period_s = 1.0;
    c->state_hz = 1.0;
    c->status_hz = 1.0;
    c->health_hz = 0.1;
    c->cmd_timeout_max_s = 10.0;
    c->ctrl_bandwidth_rad_s = 0.1;
    c->ctrl_damping = 0.9;
    c->ctrl_h_limit_frac = 0.9;
    c->ctrl_null_gain_s = 0.01;
    for (n = 0; n < NADIR_MAX_WHEELS; n++) {
        c->ctrl_bias_rad_s[n] = 0.0;
    }
    c->have_ctrl_bias = 0;
    c->ctrl_cmd_timeout_s = 2.0;
    c->ctrl_friction_ff = 1;
    c->settle_band_rad = 0.1 * NADIR_PI / 180.0;
}

static int sil_line(sil_cfg_t *c, const char *path, long ln, char *key,
                    char *val, long seen[SK_COUNT], FILE *err)
{
    double v[NADIR_MAX_WHEELS];
    size_t k, got = 0, i;
    for (k = 0; k < SK_COUNT; k++) {
        if (strcmp(key, keys[k].name) == 0) {
            break;
        }
    }
    if (k == SK_COUNT) {
        fprintf(err, "%s:%ld: unknown key '%s'\n", path, ln, key);
        return -1;
    }
    if (seen[k] != 0) {
        fprintf(err, "%s:%ld: key '%s': given twice (first on line %ld)\n",
                path, ln, key, seen[k]);
        return -1;
    }
    seen[k] = ln;
    if (numbers(val, v, keys[k].nmax, &got) != 0 || got < keys[k].nmin) {
        fprintf(err, "%s:%ld: key '%s': want %zu%s finite number%s\n", path, ln,
                key, keys[k].nmin, keys[k].nmax > keys[k].nmin ? " or more" : "",
                keys[k].nmin == 1 && keys[k].nmax == 1 ? "" : "s");
        return -1;
    }
    for (i = 0; i < got; i++) {
        if (!(v[i] >= keys[k].lo && v[i] <= keys[k].hi)) {
            fprintf(err, "%s:%ld: key '%s': %.17g outside [%g, %g]\n", path, ln,
                    key, v[i], keys[k].lo, keys[k].hi);
            return -1;
        }
    }
    switch (k) {
    case SK_ERR_DEG:
        c->have_init_lvlh = 1;
        c->init_lvlh_error_rad = v[0] * NADIR_PI / 180.0;
        break;
    case SK_AXIS: {
        double n = nadir_vec3_norm(v);
        if (!(n > 0.0)) {
            fprintf(err, "%s:%ld: key '%s': must not be zero\n", path, ln, key);
            return -1;
        }
        nadir_vec3_scale(v, 1.0 / n, c->init_lvlh_axis);
        break;
    }
    case SK_F107: c->indices.f107_sfu = v[0]; break;
    case SK_F107A: c->indices.f107a_sfu = v[0]; break;
    case SK_AP: c->indices.ap = v[0]; break;
    case SK_ATMOS_N: c->atmos_n = v[0]; break;
    case SK_ENV_PERIOD: c->env_period_s = v[0]; break;
    case SK_STATE_HZ: c->state_hz = v[0]; break;
    case SK_STATUS_HZ: c->status_hz = v[0]; break;
    case SK_HEALTH_HZ: c->health_hz = v[0]; break;
    case SK_TIMEOUT_MAX: c->cmd_timeout_max_s = v[0]; break;
    case SK_BW: c->ctrl_bandwidth_rad_s = v[0]; break;
    case SK_DAMP: c->ctrl_damping = v[0]; break;
    case SK_HLIM: c->ctrl_h_limit_frac = v[0]; break;
    case SK_NULL: c->ctrl_null_gain_s = v[0]; break;
    case SK_BIAS:
        for (i = 0; i < got; i++) {
            c->ctrl_bias_rad_s[i] = v[i];
        }
        c->have_ctrl_bias = (int)got;
        break;
    case SK_CTRL_TIMEOUT: c->ctrl_cmd_timeout_s = v[0]; break;
    case SK_FRICTION:
        if (v[0] != 0.0 && v[0] != 1.0) {
            fprintf(err, "%s:%ld: key '%s': must be 0 or 1\n", path, ln, key);
            return -1;
        }
        c->ctrl_friction_ff = v[0] != 0.0;
        break;
    case SK_SETTLE: c->settle_band_rad = v[0] * NADIR_PI / 180.0; break;
    default: break;
    }
    return 0;
}

int sil_cfg_load(const char *path, sil_cfg_t *c, FILE *err)
{
    /* the same limits as the scenario reader: the text goes on to scn_parse */
    static const in_limits_t lim = {SCN_MAX_LINE, SCN_MAX_LINES, SIL_MAX_FILE};
    static char text[SIL_MAX_FILE + 2];   /* every line and a last newline */
    static in_t rd;
    char why[IN_WHY_LEN];
    long seen[SK_COUNT];
    size_t len = 0, l = 0;
    FILE *mem;
    int rc, fd, got;

    memset(c, 0, sizeof *c);
    memset(seen, 0, sizeof seen);
    defaults(c);
    fd = in_open(path, why, sizeof why);
    if (fd < 0) {
        fprintf(err, "%s: %s\n", path, why);
        return -1;
    }
    if (in_init(&rd, fd, NULL, &lim) != 0) {
        fprintf(err, "%s: %s\n", path, rd.why);
        (void)close(fd);
        return -1;
    }
    /* Copy the file, blanking the sil_ lines (after parsing them); bound:
     * SCN_MAX_LINES lines and SIL_MAX_FILE bytes (in_line stops there). */
    while ((got = in_line(&rd, &l)) == 1) {
        char work[SCN_MAX_LINE + 1];
        char *p, *eq, *hash;
        const long ln = (long)rd.line;
        memcpy(work, rd.buf, l + 1);
        hash = strchr(work, '#');
        if (hash != NULL) {
            *hash = '\0';
        }
        p = scn_trim(work);
        if (strncmp(p, "sil_", 4) == 0) {
            eq = strchr(p, '=');
            if (eq == NULL) {
                fprintf(err, "%s:%ld: expected 'key = value'\n", path, ln);
                (void)close(fd);
                return -1;
            }
            *eq = '\0';
            if (sil_line(c, path, ln, scn_trim(p), scn_trim(eq + 1), seen, err) != 0) {
                (void)close(fd);
                return -1;
            }
            l = 0;
        }
        /* in_line holds the whole input within SIL_MAX_FILE: this fits */
        memcpy(text + len, rd.buf, l);
        len += l;
        text[len++] = '\n';
    }
    (void)close(fd);
    if (got < 0) {
        if (rd.err_line != 0) {
            fprintf(err, "%s:%lu: %s\n", path, rd.err_line, rd.why);
        } else {
            fprintf(err, "%s: %s\n", path, rd.why);
        }
        return -1;
    }
    text[len] = '\0';
    if (len == 0) {
        fprintf(err, "%s: empty\n", path);
        return -1;
    }
    mem = fmemopen(text, len, "r");
    if (mem == NULL) {
        fprintf(err, "%s: %s\n", path, strerror(errno));
        return -1;
    }
    rc = scn_parse(mem, path, &c->scn, err);
    fclose(mem);
    if (rc != 0) {
        return -1;
    }
    if (c->have_ctrl_bias != 0 && (size_t)c->have_ctrl_bias != c->scn.sc.n_wheels) {
        fprintf(err, "%s:%ld: key 'sil_ctrl_bias_rad_s': %d speeds for %zu wheels\n",
                path, seen[SK_BIAS], c->have_ctrl_bias, c->scn.sc.n_wheels);
        return -1;
    }
    if (c->ctrl_cmd_timeout_s > c->cmd_timeout_max_s) {
        fprintf(err, "%s: sil_ctrl_cmd_timeout_s (%g s) above sil_cmd_timeout_max_s (%g s)\n",
                path, c->ctrl_cmd_timeout_s, c->cmd_timeout_max_s);
        return -1;
    }
    return 0;
}

int sil_cfg_initial_state(const sil_cfg_t *c, const nadir_prop_t *p,
                          nadir_state_t *s, FILE *err)
{
    double q[4], w_body[3];
    nadir_status_t st;
    memcpy(q, c->scn.q_icrf_body, sizeof q);
    memcpy(w_body, c->scn.w_body_rad_s, sizeof w_body);
    if (c->have_init_lvlh) {
        double m[3][3], q_icrf_lvlh[4], q_err[4], w_lvlh_icrf[3], w_l[3],
            w_lvlh_body[3];
        st = nadir_geo_icrf_to_lvlh(c->scn.r_icrf_m, c->scn.v_icrf_m_s, m);
        if (st == NADIR_OK) {
            double a0[3] = {0.0, 0.0, 0.0};
            st = nadir_geo_lvlh_rate(c->scn.r_icrf_m, c->scn.v_icrf_m_s, a0,
                                     w_lvlh_icrf, w_l);
        }
        if (st != NADIR_OK) {
            fprintf(err, "initial state: no LVLH frame (%s)\n", nadir_status_str(st));
            return -1;
        }
        /* q of LVLH relative to ICRF; the body is LVLH turned by the error
         * about an LVLH axis: q_icrf_body = q_icrf_lvlh (x) q_lvlh_body. */
        nadir_quat_from_dcm(m, q_icrf_lvlh);
        nadir_quat_from_axis_angle(c->init_lvlh_axis, c->init_lvlh_error_rad, q_err);
        nadir_quat_mul(q_icrf_lvlh, q_err, q);
        nadir_quat_normalize(q, q);
        /* body rate = LVLH rate (in Body axes) + the given rate relative to
         * LVLH (Body axes) */
        nadir_quat_to_body(q, w_lvlh_icrf, w_lvlh_body);
        nadir_vec3_axpy(w_lvlh_body, 1.0, c->scn.w_body_rad_s, w_body);
    }
    st = nadir_state_init(s, p, c->scn.t0, c->scn.r_icrf_m, c->scn.v_icrf_m_s, q,
                          w_body, c->scn.wheel_speed_rad_s);
    if (st != NADIR_OK) {
        fprintf(err, "initial state rejected (%s)\n", nadir_status_str(st));
        return -1;
    }
    return 0;
}
