/*
 * main.c - nadir-fsw, the flight module as a process.
 *
 *   nadir-fsw SCENARIO [options]
 *
 * Propagates the scenario's spacecraft (the plant of a software-in-the-loop
 * run), publishes its state on LCM, takes wheel commands from LCM (checked
 * by the bridge) and drives the wheels through the wheel interface.
 * Exit status: 0 done, 1 a failure while running, 2 bad usage or input.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fsw.h"
#include "lcmopt.h"

static fsw_t g_fsw;
static sil_cfg_t g_cfg;

static void on_signal(int sig)
{
    (void)sig;
    g_fsw.stop = 1;
}

static const char k_usage[] =
    "usage: nadir-fsw SCENARIO [options]\n"
    "  --wheels SPEC        wheel backend: model (default), can:IFACE (a CAN\n"
    "                       interface: implies --realtime)\n"
    "  --wheels-wait S      can: longest wait for the wheels at the start (5)\n"
    "  --log PATH           also write an LCM log (file:// provider)\n"
    "  --realtime           pace the steps to the wall clock\n"
    "  --lockstep           wait for the command answering each state\n"
    "  --lockstep-wait-ms N longest such wait (default 2000)\n"
    "  --duration S         run S seconds (default: the scenario's)\n"
    "  --rate HZ            state publication rate (default: sil_state_hz)\n"
    "  --progress           progress line on stderr\n"
    "  -v                   print every event on stderr\n";

int main(int argc, char **argv)
{
    fsw_opts_t o;
    nadir_bridge_cfg_t bc;
    const char *scn = NULL;
    int rc;
    int realtime = 0, lockstep = 0, progress = 0, verbose = 0;
    struct sigaction sa;

    fsw_opts_default(&o);
    nadir_bridge_cfg_default(&bc);
    {
        int wait_ms = o.lockstep_wait_ms;
        const nadir_opt_t opts[] = {
            {"--realtime", NADIR_OPT_FLAG, &realtime, 1, 0.0},
            {"--lockstep", NADIR_OPT_FLAG, &lockstep, 1, 0.0},
            {"--progress", NADIR_OPT_FLAG, &progress, 1, 0.0},
            {"-v", NADIR_OPT_FLAG, &verbose, 1, 0.0},
            {"--wheels", NADIR_OPT_STR, &o.wheels, 0, 0.0},
            {"--wheels-wait", NADIR_OPT_NUM, &o.wheels_wait_s, 0, 3600.0},
            {"--log", NADIR_OPT_STR, &o.log_path, 0, 0.0},
            {"--lockstep-wait-ms", NADIR_OPT_INT, &wait_ms, 0, 600000.0},
            {"--duration", NADIR_OPT_NUM, &o.duration_s, 0, 1e12},
            {"--rate", NADIR_OPT_NUM, &o.state_hz, 0, 1e12},
        };
        rc = nadir_opt_parse(argc, argv, "nadir-fsw", k_usage, opts, sizeof opts / sizeof opts[0],
                             &bc, &scn, stdout, stderr);
        if (rc != NADIR_OPT_RUN) {
            return rc == NADIR_OPT_DONE ? 0 : 2;
        }
        o.lockstep_wait_ms = wait_ms;
    }
    /* the flags are copied, not pointed at: fsw_opts_t may hold them as bool */
    if (realtime) {
        o.realtime = 1;
    }
    if (lockstep) {
        o.lockstep = 1;
    }
    if (progress) {
        o.progress = 1;
    }
    if (verbose) {
        o.verbose = 1;
    }
    if (bc.keys.n == 0 && !bc.insecure) {
        fputs("nadir-fsw: no command key: give --key-file [ID:]PATH (docs/security.md), "
              "or --insecure to accept unauthenticated wheel commands\n", stderr);
        return 2;
    }
    if (bc.keys.n > 0 && bc.insecure) {
        fputs("nadir-fsw: --insecure with --key-file: choose one\n", stderr);
        nadir_keyring_wipe(&bc.keys);
        return 2;
    }
    if (bc.insecure) {
        fputs("nadir-fsw: INSECURE: wheel commands are NOT authenticated; every state "
              "and event says so\n", stderr);
    }
    if (sil_cfg_load(scn, &g_cfg, stderr) != 0) {
        return 2;
    }
    rc = fsw_init(&g_fsw, &g_cfg, &o, &bc, NULL, stderr);
    nadir_keyring_wipe(&bc.keys);   /* the bridge holds its own copy */
    if (rc != 0) {
        return 1;
    }
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    rc = fsw_run(&g_fsw, stderr);
    fsw_finish(&g_fsw, stderr);
    return rc == 0 ? 0 : 1;
}
