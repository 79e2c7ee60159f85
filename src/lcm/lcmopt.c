/*
 * lcmopt.c - shared LCM command-line options (lcmopt.h).
 */
#include "lcmopt.h"

#include <errno.h>

#include <string.h>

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
