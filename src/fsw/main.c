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

static void usage(FILE *f)
{
    fputs("usage: nadir-fsw SCENARIO [options]\n"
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
          "  -v                   print every event on stderr\n"
          NADIR_LCM_OPT_HELP, f);
}

static int num(const char *s, double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0.0) || v > 1e12) {
        return -1;
    }
    *out = v;
    return 0;
}

int main(int argc, char **argv)
{
    fsw_opts_t o;
    nadir_bridge_cfg_t bc;
    const char *scn = NULL;
    int i = 1, rc;
    struct sigaction sa;

    fsw_opts_default(&o);
    nadir_bridge_cfg_default(&bc);
    while (i < argc) {
        const char *a = argv[i];
        double v = 0.0;
        rc = nadir_lcm_opt(argc, argv, &i, &bc, stderr);
        if (rc < 0) {
            return 2;
        }
        if (rc > 0) {
            continue;
        }
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--realtime") == 0) {
            o.realtime = 1;
        } else if (strcmp(a, "--lockstep") == 0) {
            o.lockstep = 1;
        } else if (strcmp(a, "--progress") == 0) {
            o.progress = 1;
        } else if (strcmp(a, "-v") == 0) {
            o.verbose = 1;
        } else if (i + 1 < argc && strcmp(a, "--wheels") == 0) {
            o.wheels = argv[++i];
        } else if (i + 1 < argc && strcmp(a, "--wheels-wait") == 0) {
            if (num(argv[++i], &o.wheels_wait_s) != 0 || o.wheels_wait_s > 3600.0) {
                fprintf(stderr, "nadir-fsw: bad --wheels-wait '%s'\n", argv[i]);
                return 2;
            }
        } else if (i + 1 < argc && strcmp(a, "--log") == 0) {
            o.log_path = argv[++i];
        } else if (i + 1 < argc && strcmp(a, "--lockstep-wait-ms") == 0) {
            if (num(argv[++i], &v) != 0 || v > 600000.0) {
                fprintf(stderr, "nadir-fsw: bad --lockstep-wait-ms '%s'\n", argv[i]);
                return 2;
            }
            o.lockstep_wait_ms = (int)v;
        } else if (i + 1 < argc && strcmp(a, "--duration") == 0) {
            if (num(argv[++i], &o.duration_s) != 0) {
                fprintf(stderr, "nadir-fsw: bad --duration '%s'\n", argv[i]);
                return 2;
            }
        } else if (i + 1 < argc && strcmp(a, "--rate") == 0) {
            if (num(argv[++i], &o.state_hz) != 0) {
                fprintf(stderr, "nadir-fsw: bad --rate '%s'\n", argv[i]);
                return 2;
            }
        } else if (a[0] != '-' && scn == NULL) {
            scn = a;
        } else {
            fprintf(stderr, "nadir-fsw: unexpected argument '%s'\n", a);
            usage(stderr);
            return 2;
        }
        i++;
    }
    if (scn == NULL) {
        usage(stderr);
        nadir_keyring_wipe(&bc.keys);
        return 2;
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
