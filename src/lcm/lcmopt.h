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

#endif /* NADIR_LCM_LCMOPT_H */
