/*
 * lcmopt.c - shared LCM command-line options (lcmopt.h).
 */
#include "lcmopt.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

#include <string.h>

#include "nadir/version.h"

int nadir_lcm_opt(int argc, char **argv, int *i, nadir_bridge_cfg_t *cfg, FILE *err)
{
    static const char *const names[] = {"--url", "--chan-state", "--chan-cmd",
                                        "--chan-status", "--chan-event"};
    char *dst[5];
    const char *a = argv[*i];
    const char *v;
    size_t k;
    dst[0] = NULL;
    dst[1] = cfg->chan_state;
    dst[2] = cfg->chan_cmd;
    dst[3] = cfg->chan_status;
    dst[4] = cfg->chan_event;
    if (strcmp(a, "--insecure") == 0) {
        cfg->insecure = 1;
        *i += 1;
        return 1;
    }
    if (strcmp(a, "--key-file") == 0) {
        char why[512];
        int rc;
        if (*i + 1 >= argc) {
            fprintf(err, "%s needs a value\n", a);
            return -EINVAL;
        }
        rc = nadir_keyring_add_arg(&cfg->keys, argv[*i + 1], why, sizeof why);
        if (rc != 0) {
            fprintf(err, "key refused: %s\n", why);
            return rc;
        }
        *i += 2;
        return 1;
    }
    for (k = 0; k < 5; k++) {
        if (strcmp(a, names[k]) == 0) {
            break;
        }
    }
    if (k == 5) {
        return 0;
    }
    if (*i + 1 >= argc) {
        fprintf(err, "%s needs a value\n", a);
        return -EINVAL;
    }
    v = argv[*i + 1];
    if (k == 0) {
        cfg->url = v;
    } else {
        size_t n = strlen(v);
        if (n == 0 || n >= NADIR_BRIDGE_CHAN_LEN) {
            fprintf(err, "%s: channel name must have 1 to %d characters\n", a,
                    NADIR_BRIDGE_CHAN_LEN - 1);
            return -EINVAL;
        }
        memcpy(dst[k], v, n + 1);
    }
    *i += 2;
    return 1;
}

/* a number of kind k (NADIR_OPT_NUM, NADIR_OPT_INT) in its range, or -1 */
static int opt_number(const nadir_opt_t *o, const char *s)
{
    char *end;
    double v;
    /* decimal only: strtod would skip leading white space and take
       "0x1p3" and "inf" */
    if (!((s[0] >= '0' && s[0] <= '9') || s[0] == '.')
        || s[strspn(s, "0123456789.eE+-")] != '\0') {
        return -1;
    }
    v = strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0.0) || !(v <= o->max)) {
        return -1;
    }
    if (o->kind == NADIR_OPT_INT) {
        if (v != floor(v)) {
            return -1;
        }
        *(int *)o->dst = (int)v;
    } else {
        *(double *)o->dst = v;
    }
    return 0;
}

static void opt_usage(const char *usage_head, FILE *f)
{
    fputs(usage_head, f);
    fputs(NADIR_LCM_OPT_HELP, f);
    fputs("  --version            print the version and exit\n"
          "  -h, --help           this text\n", f);
}

int nadir_opt_parse(int argc, char **argv, const char *prog, const char *usage_head,
                    const nadir_opt_t *opts, size_t n_opts, nadir_bridge_cfg_t *cfg,
                    const char **positional, FILE *out, FILE *err)
{
    int i = 1;
    *positional = NULL;
    while (i < argc) {
        const char *a = argv[i];
        size_t k;
        int rc = nadir_lcm_opt(argc, argv, &i, cfg, err);
        if (rc < 0) {
            fprintf(err, "%s: bad option '%s'\n", prog, a);
            nadir_keyring_wipe(&cfg->keys);
            return NADIR_OPT_USAGE;
        }
        if (rc > 0) {
            continue;
        }
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            opt_usage(usage_head, out);
            nadir_keyring_wipe(&cfg->keys);
            return NADIR_OPT_DONE;
        }
        if (strcmp(a, "--version") == 0) {
            fprintf(out, "%s %s\n", prog, nadir_version());
            nadir_keyring_wipe(&cfg->keys);
            return NADIR_OPT_DONE;
        }
        for (k = 0; k < n_opts; k++) {
            if (strcmp(a, opts[k].name) == 0) {
                break;
            }
        }
        if (k < n_opts) {
            const nadir_opt_t *o = &opts[k];
            if (o->kind == NADIR_OPT_FLAG) {
                *(int *)o->dst = o->flag_value;
                i++;
                continue;
            }
            if (i + 1 >= argc) {
                fprintf(err, "%s: %s needs a value\n", prog, a);
                nadir_keyring_wipe(&cfg->keys);
                return NADIR_OPT_USAGE;
            }
            if (o->kind == NADIR_OPT_STR) {
                *(const char **)o->dst = argv[i + 1];
            } else if (opt_number(o, argv[i + 1]) != 0) {
                fprintf(err, "%s: bad %s '%s' (a number in (0, %g]%s)\n", prog, a,
                        argv[i + 1], o->max, o->kind == NADIR_OPT_INT ? ", whole" : "");
                nadir_keyring_wipe(&cfg->keys);
                return NADIR_OPT_USAGE;
            }
            i += 2;
            continue;
        }
        if (a[0] != '-' && *positional == NULL) {
            *positional = a;
            i++;
            continue;
        }
        fprintf(err, "%s: unexpected argument '%s'\n", prog, a);
        opt_usage(usage_head, err);
        nadir_keyring_wipe(&cfg->keys);
        return NADIR_OPT_USAGE;
    }
    if (*positional == NULL) {
        fprintf(err, "%s: no scenario given\n", prog);
        opt_usage(usage_head, err);
        nadir_keyring_wipe(&cfg->keys);
        return NADIR_OPT_USAGE;
    }
    return NADIR_OPT_RUN;
}
