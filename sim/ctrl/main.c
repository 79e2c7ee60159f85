/*
 * main.c - nadir-ctrl, the example attitude controller as a process.
 *
 *   nadir-ctrl SCENARIO [options]
 *
 * Subscribes to the flight module's state, answers each state with a wheel
 * command (torque mode) computed by the law of ctrl.h, and exits when the
 * flight module reports STOP (or on SIGINT/SIGTERM).
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ctrl.h"
#include "host_clock.h"
#include "lcmopt.h"

static volatile sig_atomic_t g_stop;
static sil_cfg_t g_cfg;
static ctrl_node_t g_ctrl;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static const char k_usage[] =
    "usage: nadir-ctrl SCENARIO [options]\n"
    "  --ready              print 'ready' on stdout once subscribed\n"
    "  --no-exit-on-stop    keep running after the flight module's STOP\n";

int main(int argc, char **argv)
{
    nadir_bridge_cfg_t bc;
    const char *scn = NULL;
    int rc, ready = 0, exit_on_stop = 1;
    struct sigaction sa;
    double c0;
    const nadir_opt_t opts[] = {
        {"--ready", NADIR_OPT_FLAG, &ready, 1, 0.0},
        {"--no-exit-on-stop", NADIR_OPT_FLAG, &exit_on_stop, 0, 0.0},
    };

    nadir_bridge_cfg_default(&bc);
    rc = nadir_opt_parse(argc, argv, "nadir-ctrl", k_usage, opts, sizeof opts / sizeof opts[0],
                         &bc, &scn, stdout, stderr);
    if (rc != NADIR_OPT_RUN) {
        return rc == NADIR_OPT_DONE ? 0 : 2;
    }
    if (sil_cfg_load(scn, &g_cfg, stderr) != 0) {
        return 2;
    }
    if (ctrl_node_init(&g_ctrl, &g_cfg, &bc, NULL, stderr) != 0) {
        return 1;
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    if (ready) {
        fputs("ready\n", stdout);
        fflush(stdout);
    }
    c0 = nadir_clock_thread_cpu_s();
    rc = 0;
    while (!g_stop && !(exit_on_stop && g_ctrl.stop_seen)) {
        if (lcm_handle_timeout(g_ctrl.lcm, 200) < 0) {
            fprintf(stderr, "nadir-ctrl: LCM receive failed\n");
            rc = 1;
            break;
        }
    }
    fprintf(stderr, "nadir-ctrl: %lld states (%lld malformed), %lld commands, "
            "%.2f us CPU per state\n", (long long)g_ctrl.n_states,
            (long long)g_ctrl.n_bad, (long long)g_ctrl.n_cmds,
            g_ctrl.n_states > 0 ? 1e6 * (nadir_clock_thread_cpu_s() - c0) / (double)g_ctrl.n_states
                                : 0.0);
    ctrl_node_close(&g_ctrl);
    return rc;
}
