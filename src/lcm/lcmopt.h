/*
 * lcmopt.h - the LCM options shared by nadir-fsw, nadir-ctrl and nadir-sil:
 *   --url URL            LCM URL (default: LCM_DEFAULT_URL, else liblcm's)
 *   --chan-state NAME    state channel          (NADIR_STATE)
 *   --chan-cmd NAME      wheel command channel  (NADIR_WHEEL_CMD)
 *   --chan-status NAME   wheel status channel   (NADIR_WHEEL_STATUS)
 *   --chan-event NAME    event/health channel   (NADIR_EVENT)
 *   --key-file [ID:]PATH a pre-shared command key (cmd_auth.h; ID 1 by
 *                        default; up to 4, distinct ids)
 *   --insecure           no key: commands without a MAC (said everywhere)
 * and the one argument parser of nadir-fsw and nadir-ctrl (nadir_opt_parse):
 * a table of the program's own options, the options above, --help,
 * --version and one positional argument (the scenario).
 */
#ifndef NADIR_LCM_LCMOPT_H
#define NADIR_LCM_LCMOPT_H

#include <stdio.h>

#include "bridge.h"

/** Help text of the options above. */
#define NADIR_LCM_OPT_HELP \
    "  --url URL            LCM URL (default: $LCM_DEFAULT_URL, else liblcm's)\n" \
    "  --chan-state NAME    state channel (" NADIR_CHAN_STATE ")\n" \
    "  --chan-cmd NAME      wheel command channel (" NADIR_CHAN_CMD ")\n" \
    "  --chan-status NAME   wheel status channel (" NADIR_CHAN_STATUS ")\n" \
    "  --chan-event NAME    event and health channel (" NADIR_CHAN_EVENT ")\n" \
    "  --key-file [ID:]PATH command key: 64 hex characters, mode 0600, yours\n" \
    "                       (ID 1..65535, default 1; up to 4 keys)\n" \
    "  --insecure           run without a key: commands NOT authenticated\n"

/**
 * If argv[*i] is one of the options above, take it (and its value) into
 * cfg, advance *i past it and return 1; return 0 when it is another
 * argument; a negative errno value (message on err, never key bytes):
 * -EINVAL when its value is missing or a channel name empty or too long,
 * what nadir_keyring_add_arg returns when a key file is refused.
 */
int nadir_lcm_opt(int argc, char **argv, int *i, nadir_bridge_cfg_t *cfg, FILE *err);

/** Kind of a program option of nadir_opt_parse(). */
typedef enum {
    NADIR_OPT_FLAG,   /**< no value: *(int *)dst = flag_value */
    NADIR_OPT_STR,    /**< a value, kept as given: *(const char **)dst */
    NADIR_OPT_NUM,    /**< a number in (0, max]: *(double *)dst */
    NADIR_OPT_INT     /**< a whole number in [1, max]: *(int *)dst */
} nadir_opt_kind_t;

/** One program option of nadir_opt_parse(). */
typedef struct {
    const char *name;         /**< "--realtime" */
    nadir_opt_kind_t kind;
    void *dst;                /**< where the value goes (type: see the kind) */
    int flag_value;           /**< NADIR_OPT_FLAG: the value stored */
    double max;               /**< NADIR_OPT_NUM, NADIR_OPT_INT: largest value */
} nadir_opt_t;

/** nadir_opt_parse(): the arguments were taken, run the program. */
#define NADIR_OPT_RUN 0
/** nadir_opt_parse(): --help or --version was printed: exit 0. */
#define NADIR_OPT_DONE 1
/** nadir_opt_parse(): bad usage, said on err (and the usage): exit 2. */
#define NADIR_OPT_USAGE (-1)

/**
 * Parse argv of program prog (its name in messages and in --version):
 * each of opts[0..n_opts), the LCM options above (into cfg), -h/--help
 * (usage_head then NADIR_LCM_OPT_HELP on out), --version ("prog VERSION"
 * on out, nadir_version()) and exactly one positional argument (into
 * *positional).  A number out of its range, a missing value, an unknown
 * option or a second positional is refused with its name on err; on
 * NADIR_OPT_DONE and NADIR_OPT_USAGE the keys already read are wiped.
 * Values may be given as "--name VALUE" only.
 */
int nadir_opt_parse(int argc, char **argv, const char *prog, const char *usage_head,
                    const nadir_opt_t *opts, size_t n_opts, nadir_bridge_cfg_t *cfg,
                    const char **positional, FILE *out, FILE *err);

#endif /* NADIR_LCM_LCMOPT_H */
