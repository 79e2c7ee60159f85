/*
 * propagate.c - `nadir propagate SCENARIO [-o OUT.csv]`: run a scenario and
 * write the trajectory as CSV.
 *
 * Output goes to a temporary file beside OUT.csv that is renamed only when
 * the run is complete, so a failed or interrupted run (SIGINT, SIGTERM,
 * SIGHUP, SIGQUIT: the temporary file is removed before the signal ends
 * the process) never leaves a partial file.  OUT.csv must be a regular
 * file or not exist: a symbolic link, fifo, device, directory or socket is
 * refused, never replaced.  The file gets mode 0666 less the umask.  On
 * stdout nothing is printed before the scenario has passed every check.
 */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "commands.h"
#include "input.h"
#include "scenario.h"

/* The temporary output file, for the signal handler to remove (the CLI's
 * one piece of process state: a signal handler has no other way in). */
static char *volatile g_tmp_path;

static void on_signal(int sig)
{
    char *t = g_tmp_path;
    if (t != NULL) {
        (void)unlink(t);             /* async-signal-safe */
    }
    /* the default action back and the signal raised again: it ends the
     * process as it would have without the handler (delivered when this
     * returns; signal() and raise() are async-signal-safe) */
    (void)signal(sig, SIG_DFL);
    (void)raise(sig);
}

static const int g_sigs[4] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

static void catch_signals(void)
{
    struct sigaction sa;
    size_t i;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sa.sa_flags = 0;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof g_sigs / sizeof g_sigs[0]; i++) {
        struct sigaction old;
        /* a signal ignored by the parent (nohup, &) stays ignored */
        if (sigaction(g_sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN) {
            (void)sigaction(g_sigs[i], &sa, NULL);
        }
    }
}

static void block_signals(int block, sigset_t *old)
{
    sigset_t set;
    size_t i;
    if (!block) {
        (void)sigprocmask(SIG_SETMASK, old, NULL);
        return;
    }
    sigemptyset(&set);
    for (i = 0; i < sizeof g_sigs / sizeof g_sigs[0]; i++) {
        sigaddset(&set, g_sigs[i]);
    }
    (void)sigprocmask(SIG_BLOCK, &set, old);
}

/* 0 when path does not exist or is a regular file (not a link to one);
 * else -1, reported. */
static int target_ok(const char *path)
{
    struct stat st;
    if (path[0] == '\0') {
        fprintf(stderr, "nadir propagate: -o: empty path\n");
        return -EINVAL;
    }
    if (lstat(path, &st) != 0) {
        int e = errno;
        if (e == ENOENT) {
            return 0;
        }
        fprintf(stderr, "nadir propagate: -o '%s': %s\n", path, strerror(e));
        return -e;
    }
    if (!S_ISREG(st.st_mode)) {
        fprintf(stderr, "nadir propagate: -o '%s' is %s: only a regular file is "
                        "replaced (remove it, or give another path)\n", path,
                in_file_kind(st.st_mode));
        return -EINVAL;
    }
    return 0;
}

/* Create the temporary file beside out_path with mode 0666 less the
 * umask; the stream, or NULL (reported).  *tmp_path is the new name. */
static FILE *open_tmp(const char *out_path, char **tmp_path)
{
    size_t len = strlen(out_path) + sizeof ".tmpXXXXXX";
    mode_t um;
    sigset_t old;
    FILE *f = NULL;
    int fd, e;
    char *t = malloc(len);
    if (t == NULL) {
        fprintf(stderr, "nadir propagate: out of memory\n");
        return NULL;
    }
    snprintf(t, len, "%s.tmpXXXXXX", out_path);
    um = umask(0);
    (void)umask(um);
    block_signals(1, &old);          /* created and registered as one */
    fd = mkstemp(t);
    e = errno;
    if (fd >= 0) {
        g_tmp_path = t;
        if (fchmod(fd, (mode_t)(0666 & ~um)) != 0 || (f = fdopen(fd, "w")) == NULL) {
            e = errno;
            close(fd);
            (void)unlink(t);
            g_tmp_path = NULL;
        }
    }
    block_signals(0, &old);
    if (f == NULL) {
        fprintf(stderr, "nadir propagate: cannot write '%s' (temporary file '%s'): %s\n",
                out_path, t, strerror(e));
        free(t);
        return NULL;
    }
    *tmp_path = t;
    return f;
}

/* Close the temporary file and, when ok, rename it to out_path; 0 done,
 * -1 (reported; the temporary file is removed). */
static int finish_tmp(FILE *out, char *tmp_path, const char *out_path, int ok)
{
    sigset_t old;
    int rc = 0;
    if (fclose(out) != 0 && ok) {
        fprintf(stderr, "nadir propagate: cannot write '%s': %s\n", tmp_path,
                strerror(errno));
        ok = 0;
    }
    if (ok && target_ok(out_path) != 0) {      /* again: it may have changed */
        ok = 0;
    }
    block_signals(1, &old);
    if (ok && rename(tmp_path, out_path) != 0) {
        fprintf(stderr, "nadir propagate: cannot write '%s': %s\n", out_path,
                strerror(errno));
        ok = 0;
    }
    if (!ok) {
        (void)unlink(tmp_path);
        rc = -EIO;
    }
    g_tmp_path = NULL;
    block_signals(0, &old);
    free(tmp_path);
    return rc;
}

static void usage(FILE *f)
{
    fputs("usage: nadir propagate SCENARIO [-o OUT.csv]\n"
          "  Runs the scenario file and writes CSV (stdout without -o).\n"
          "  Scenario keys: docs/scenario.md\n", f);
}

static void header(FILE *f, size_t nw)
{
    size_t n;
    fputs("t_s,mjd_utc,rx_icrf_m,ry_icrf_m,rz_icrf_m,vx_icrf_m_s,vy_icrf_m_s,"
          "vz_icrf_m_s,qx_icrf_body,qy_icrf_body,qz_icrf_body,qw_icrf_body,"
          "wx_body_rad_s,wy_body_rad_s,wz_body_rad_s,substeps", f);
    for (n = 0; n < nw; n++) {
        fprintf(f, ",wheel%zu_rad_s", n + 1);
    }
    fputc('\n', f);
}

static int row(FILE *f, const scn_t *sc, const nadir_state_t *s)
{
    double mjd = 0.0, wb[3];
    const nadir_pos_t *p = &s->pos[NADIR_FRAME_ICRF];
    const double *q = s->att[NADIR_FRAME_ICRF].q_frame_body;
    size_t n;
    if (nadir_time_to_mjd_utc(s->t, &mjd, NULL) != NADIR_OK
        || nadir_state_w_body(s, wb) != NADIR_OK) {
        fprintf(stderr, "nadir propagate: the row at t = %.17g s cannot be computed\n",
                nadir_time_diff_s(s->t, sc->t0));
        return -EDOM;
    }
    fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
               "%.17g,%.17g,%.17g,%.17g,%.17g,%u",
            nadir_time_diff_s(s->t, sc->t0), mjd, p->r_m[0], p->r_m[1], p->r_m[2],
            p->v_m_s[0], p->v_m_s[1], p->v_m_s[2], q[0], q[1], q[2], q[3],
            wb[0], wb[1], wb[2], (unsigned)s->substeps);
    for (n = 0; n < sc->sc.n_wheels; n++) {
        fprintf(f, ",%.17g", s->wheel_speed_rad_s[n]);
    }
    return (fputc('\n', f) == EOF || ferror(f)) ? -EIO : 0;
}

static void warn_flags(uint32_t new_flags, double t_s)
{
    static const struct {
        uint32_t bit;
        const char *what;
    } msgs[] = {
        {NADIR_FLAG_SUBSTEP_CAP, "the sub-step count reached NADIR_MAX_SUBSTEPS: "
                                 "sub-steps turn the body by more than 0.01 rad"},
        {NADIR_FLAG_WHEEL_TORQUE_CLAMP, "a wheel torque command exceeded its limit and was clamped"},
        {NADIR_FLAG_WHEEL_SPEED_LIMIT, "a wheel reached its speed limit and withheld torque"},
        {NADIR_FLAG_LEAP_TABLE_EXPIRED, "the epoch is past the leap-second table's validity "
                                        "(TAI-UTC assumed unchanged)"},
        {NADIR_FLAG_ATMOS_FLUX_CLAMP, "the space-weather flux is outside the Harris-Priester "
                                      "tables (65 to 275 sfu): the nearest table is used"},
    };
    /* NADIR_FLAG_ORBIT_START is information (the orbit integrator started
     * its history), not a warning: not printed. */
    size_t i;
    for (i = 0; i < sizeof msgs / sizeof msgs[0]; i++) {
        if ((new_flags & msgs[i].bit) != 0) {
            fprintf(stderr, "nadir: warning: from t = %.17g s: %s\n", t_s, msgs[i].what);
        }
    }
}

int cmd_propagate(int argc, char **argv)
{
    static const char cmd[] = "nadir propagate";
    const char *scn_path = NULL, *out_path = NULL;
    char *tmp_path = NULL;
    char why[IN_WHY_LEN + 64];
    FILE *in, *out;
    scn_t sc;
    nadir_prop_t p;
    nadir_state_t s;
    uint32_t seen = 0;
    long k, rows = 0, pct = 0;
    int i, fd, rc = 0, wr_err = 0;
    /* progress on a terminal only: a percentage line on stderr, redrawn at
       each whole per cent of the steps and erased at the end */
    const int progress = isatty(STDERR_FILENO);

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "-o") == 0 && i + 1 < argc && out_path == NULL) {
            out_path = argv[++i];
        } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "%s: unknown or incomplete option '%s'\n", cmd, argv[i]);
            usage(stderr);
            return 2;
        } else if (scn_path == NULL) {
            scn_path = argv[i];
        } else {
            fprintf(stderr, "%s: more than one scenario given\n", cmd);
            usage(stderr);
            return 2;
        }
    }
    if (scn_path == NULL) {
        usage(stderr);
        return 2;
    }
    if (out_path != NULL && target_ok(out_path) != 0) {
        return 2;
    }
    if (strcmp(scn_path, "-") == 0) {
        in = stdin;
    } else {
        fd = in_open(scn_path, why, sizeof why);
        in = (fd >= 0) ? fdopen(fd, "r") : NULL;
        if (in == NULL) {
            if (fd >= 0) {
                snprintf(why, sizeof why, "cannot open '%s': %s", scn_path, strerror(errno));
                close(fd);
            }
            fprintf(stderr, "%s: %s\n", cmd, why);
            return 2;
        }
    }
    rc = scn_parse(in, scn_path, &sc, stderr);
    if (in != stdin) {
        fclose(in);
    }
    if (rc != 0) {
        return 2;
    }
    {
        nadir_status_t st = nadir_prop_init(&p, &sc.sc, &sc.cfg);
        if (st == NADIR_OK) {
            st = nadir_state_init(&s, &p, sc.t0, sc.r_icrf_m, sc.v_icrf_m_s, sc.q_icrf_body,
                                  sc.w_body_rad_s, sc.wheel_speed_rad_s);
        }
        if (st != NADIR_OK) {    /* scn_parse's trial step has passed: not expected */
            fprintf(stderr, "%s: the initial state was rejected (%s)\n", scn_path,
                    nadir_status_str(st));
            return 2;
        }
    }
    if (out_path != NULL) {
        catch_signals();
        out = open_tmp(out_path, &tmp_path);
        if (out == NULL) {
            return 2;
        }
    } else {
        out = stdout;
    }
    header(out, sc.sc.n_wheels);
    if ((i = row(out, &sc, &s)) != 0) {
        rc = 1;
        wr_err = (i == -EIO);
    } else {
        rows++;
    }
    for (k = 1; k <= sc.n_steps && rc == 0; k++) {
        nadir_status_t st = NADIR_ERANGE;
        nadir_env_t work;
        const nadir_env_t *env = NULL;
        /* NULL: the propagator computes the environment from its models */
        if (scn_env(&sc, &s, &work, &env) == 0) {
            st = nadir_prop_step(&p, &s, env, &sc.cmd, sc.step_s);
        }
        if (st < 0) {
            if (progress && pct > 0) {
                fputs("\r\033[K", stderr);   /* the message replaces the progress line */
            }
            fprintf(stderr, "%s: step %ld (from t = %.17g s) failed: %s%s\n", cmd, k,
                    nadir_time_diff_s(s.t, sc.t0), nadir_status_str(st),
                    st == NADIR_ERANGE ? " (a model left its range: e.g. the orbit fell "
                                         "below 110 km with drag, or a model's time span "
                                         "ended)"
                    : st == NADIR_ERESULT ? " (its result would leave the library's envelope: "
                                            "a body rate, wheel speed, distance or speed beyond "
                                            "the limits of docs/scenario.md)"
                    : "");
            rc = 1;
            break;
        }
        if ((s.flags & ~seen) != 0) {
            if (progress && pct > 0) {
                fputs("\r\033[K", stderr);   /* the message replaces the progress line */
            }
            warn_flags(s.flags & ~seen, nadir_time_diff_s(s.t, sc.t0));
            seen |= s.flags;
        }
        if (progress && k * 100 / sc.n_steps != pct) {
            pct = k * 100 / sc.n_steps;
            fprintf(stderr, "\r%s: %3ld%% (t = %.0f of %.0f s)", cmd, pct,
                    nadir_time_diff_s(s.t, sc.t0), sc.duration_s);
        }
        if (k % sc.output_every == 0) {
            if ((i = row(out, &sc, &s)) != 0) {
                rc = 1;
                wr_err = (i == -EIO);
            } else {
                rows++;
            }
        }
    }
    if (progress && pct > 0) {
        fputs("\r\033[K", stderr);
    }
    if (out != stdout) {
        if (wr_err) {
            fprintf(stderr, "%s: cannot write '%s': %s\n", cmd, tmp_path, strerror(errno));
        }
        if (finish_tmp(out, tmp_path, out_path, rc == 0) != 0) {
            rc = 1;
        }
        if (rc != 0) {
            fprintf(stderr, "%s: failed; '%s' not written (an existing file is left as "
                            "it was)\n", cmd, out_path);
        }
        return rc;
    }
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "%s: cannot write to stdout: %s\n", cmd, strerror(errno));
        rc = 1;
        wr_err = 1;
    }
    if (rc != 0) {
        fprintf(stderr, "%s: failed; stdout has the header and %ld of %ld rows%s\n",
                cmd, rows, sc.n_steps / sc.output_every + 1,
                wr_err ? " (some may be incomplete: writing failed)" : "");
    }
    return rc;
}
