/*
 * sil.c - nadir-sil, the software-in-the-loop run of `make run`.
 *
 *   nadir-sil SCENARIO -o DIR [--url URL] [--realtime] [--duration S]
 *                             [--rate HZ] [--no-netns]
 *
 * Runs the flight module (nadir-fsw) and the example controller (nadir-ctrl)
 * on LCM, then makes the CSV, plots and summary from the LCM log the flight
 * module wrote (DIR/sil.lcm, file:// provider).  Where the loop runs:
 *   no --url    both as separate processes over UDP multicast inside a
 *               private network namespace that has only loopback (needs
 *               `unshare -n`, i.e. root); where that is not possible, both
 *               in this process over memq://.  Nothing leaves the machine.
 *   --url memq://   in this process.
 *   --url OTHER     separate processes on that bus, live (e.g. udpm://...:
 *                   then the traffic goes where that URL sends it).
 * Faster than real time, each state waits for its command (lockstep);
 * --realtime paces the flight module to the wall clock instead.
 * Commands are authenticated (docs/security.md): each run makes a fresh
 * random key in a private temporary directory (mode 0700, the key file
 * 0600), hands its path (never the key) to both programs with --key-file,
 * and removes it when the run ends, also on SIGINT/SIGTERM.
 */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <sodium.h>

#include "cmd_auth.h"
#include "ctrl.h"
#include "fsw.h"
#include "host_clock.h"
#include "netns.h"
#include "nadir/version.h"
#include "report.h"

#define MAX_ARGS 40

typedef struct {
    const char *scn, *dir, *url;
    int realtime, no_netns, in_netns;
    const char *duration, *rate;
} opts_t;

static sil_cfg_t g_cfg;
static fsw_t g_fsw;

/* the run's key: its directory and file, removed at the end or on a signal */
static char g_key_dir[512];
static char g_key_path[528];
static volatile sig_atomic_t g_key_made;

static void key_remove(void)
{
    if (g_key_made) {
        (void)unlink(g_key_path);
        (void)rmdir(g_key_dir);
        g_key_made = 0;
    }
}

static void on_signal(int sig)
{
    /* async-signal-safe: unlink, rmdir, _exit */
    if (g_key_made) {
        (void)unlink(g_key_path);
        (void)rmdir(g_key_dir);
    }
    _exit(128 + sig);
}

static int key_make(void)
{
    struct sigaction sa;
    int rc;
    /* under $TMPDIR when it names a directory by an absolute path (as
     * mktemp does), else /tmp; mkdtemp makes it 0700 */
    const char *tmp = getenv("TMPDIR");
    int n;
    if (tmp == NULL || tmp[0] != '/') {
        tmp = "/tmp";
    }
    n = snprintf(g_key_dir, sizeof g_key_dir, "%s/nadir-sil-key-XXXXXX", tmp);
    if (n < 0 || (size_t)n >= sizeof g_key_dir) {
        fprintf(stderr, "nadir-sil: TMPDIR is too long for the key directory\n");
        return -1;
    }
    if (mkdtemp(g_key_dir) == NULL) {
        fprintf(stderr, "nadir-sil: cannot make a key directory: %s\n", strerror(errno));
        return -1;
    }
    snprintf(g_key_path, sizeof g_key_path, "%s/cmd.key", g_key_dir);
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    g_key_made = 1;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    rc = nadir_key_file_create(g_key_path);
    if (rc != 0) {
        fprintf(stderr, "nadir-sil: cannot write the run's key: %s\n", strerror(-rc));
        (void)rmdir(g_key_dir);
        g_key_made = 0;
        return -1;
    }
    return 0;
}

/* Writable copies of the strings of an argv, in the caller's buffer. */
#define ARG_BUF 8192
typedef struct {
    char buf[ARG_BUF];
    size_t used;
    int full;            /* a string did not fit */
} argbuf_t;

static char *sdup(argbuf_t *b, const char *s)
{
    size_t n = strlen(s) + 1;
    char *d;
    if (n > ARG_BUF - 1 - b->used) {          /* the last byte stays NUL */
        b->full = 1;
        return b->buf + ARG_BUF - 1;   /* the terminating NUL: an empty string */
    }
    d = b->buf + b->used;
    memcpy(d, s, n);
    b->used += n;
    return d;
}

static void sleep_s(double s)
{
    struct timespec ts;
    ts.tv_sec = (time_t)s;
    ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
}
static ctrl_node_t g_ctrl;

static void usage(FILE *f)
{
    fputs("usage: nadir-sil SCENARIO -o DIR [options]\n"
          "  Runs nadir-fsw and nadir-ctrl on LCM (by default in a private network\n"
          "  namespace, or in one process over memq://), then writes DIR/sil.lcm,\n"
          "  sil.csv, summary.txt and the plots.\n"
          "  -o DIR               the run's directory (made if missing)\n"
          "  --url URL            run on this LCM bus, live (memq://: in this process;\n"
          "                       udpm://...?ttl=0: seen by lcm-spy on this machine)\n"
          "  --realtime           pace the flight module to the wall clock\n"
          "  --duration S         run S seconds (default: the scenario's)\n"
          "  --rate HZ            state publication rate (default: sil_state_hz)\n"
          "  --no-netns           no private namespace: both in this process (memq://)\n"
          "  --version            print the version and exit\n"
          "  -h, --help           this text\n", f);
}

/* Directory of this program (for nadir-fsw and nadir-ctrl beside it). */
static int self_dir(char *out, size_t len)
{
    char exe[PATH_MAX];
    ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
    char *slash;
    if (n <= 0) {
        return -1;
    }
    exe[n] = '\0';
    slash = strrchr(exe, '/');
    if (slash == NULL || (size_t)(slash - exe) + 1 > len) {
        return -1;
    }
    *slash = '\0';
    memcpy(out, exe, (size_t)(slash - exe) + 1);
    return 0;
}

static int run_wait(char *const argv[])
{
    pid_t pid = fork();
    int st = 0;
    if (pid < 0) {
        return -1;
    }
    if (pid == 0) {
        execvp(argv[0], argv);
        _exit(127);
    }
    if (waitpid(pid, &st, 0) != pid) {
        return -1;
    }
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

/* Can this process create a network namespace?  (`unshare -n true`) */
static int can_unshare(void)
{
    static argbuf_t b;
    char *argv[4];
    b.used = 0;
    b.full = 0;
    b.buf[ARG_BUF - 1] = '\0';
    argv[0] = sdup(&b, "unshare");
    argv[1] = sdup(&b, "-n");
    argv[2] = sdup(&b, "true");
    argv[3] = NULL;
    return run_wait(argv) == 0;
}

/* Re-run this program inside a new network namespace with loopback up and
 * a multicast route on it. */
static int rerun_in_netns(int argc, char **argv)
{
    static argbuf_t b;
    char *args[MAX_ARGS + 8];
    int i, n = 0;
    char exe[PATH_MAX];
    ssize_t len = readlink("/proc/self/exe", exe, sizeof exe - 1);
    if (len <= 0 || argc > MAX_ARGS) {
        return -1;
    }
    exe[len] = '\0';
    b.used = 0;
    b.full = 0;
    b.buf[ARG_BUF - 1] = '\0';
    args[n++] = sdup(&b, "unshare");
    args[n++] = sdup(&b, "-n");
    args[n++] = sdup(&b, "sh");
    args[n++] = sdup(&b, "-c");
    args[n++] = sdup(&b, NADIR_LCM_NETNS_SH);
    args[n++] = exe;
    for (i = 1; i < argc; i++) {
        args[n++] = argv[i];
    }
    args[n++] = sdup(&b, "--in-netns");
    args[n] = NULL;
    if (b.full) {
        fprintf(stderr, "nadir-sil: arguments too long\n");
        return -1;
    }
    return run_wait(args);
}

static pid_t spawn(char *const argv[], int *out_fd)
{
    int p[2] = {-1, -1};
    pid_t pid;
    if (out_fd != NULL && pipe(p) != 0) {
        return -1;
    }
    pid = fork();
    if (pid < 0) {
        return -1;
    }
    if (pid == 0) {
        if (out_fd != NULL) {
            dup2(p[1], STDOUT_FILENO);
            close(p[0]);
            close(p[1]);
        }
        execv(argv[0], argv);
        fprintf(stderr, "nadir-sil: cannot run %s: %s\n", argv[0], strerror(errno));
        _exit(127);
    }
    if (out_fd != NULL) {
        close(p[1]);
        *out_fd = p[0];
    }
    return pid;
}

/* Wait for a child by pid, up to timeout_s; then SIGTERM it (by its pid). */
static int reap(pid_t pid, double timeout_s)
{
    int st = 0, k;
    for (k = 0; k < (int)(timeout_s * 100.0); k++) {
        pid_t r = waitpid(pid, &st, WNOHANG);
        if (r == pid) {
            return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        }
        sleep_s(0.01);
    }
    kill(pid, SIGTERM);
    if (waitpid(pid, &st, 0) == pid) {
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    }
    return -1;
}

static int run_processes(const opts_t *o, const char *url, const char *log)
{
    char dir[PATH_MAX], fsw[PATH_MAX + 16], ctrl[PATH_MAX + 16];
    static argbuf_t b;
    char *fa[MAX_ARGS], *ca[MAX_ARGS];
    char line[64];
    int nf = 0, nc = 0, fd = -1, rc_f, rc_c;
    ssize_t got = 0;
    pid_t pc, pf;
    double t0;

    if (self_dir(dir, sizeof dir) != 0) {
        fprintf(stderr, "nadir-sil: cannot find my own directory\n");
        return -1;
    }
    snprintf(fsw, sizeof fsw, "%s/nadir-fsw", dir);
    snprintf(ctrl, sizeof ctrl, "%s/nadir-ctrl", dir);
    b.used = 0;
    b.full = 0;
    b.buf[ARG_BUF - 1] = '\0';
    ca[nc++] = ctrl;
    ca[nc++] = sdup(&b, o->scn);
    ca[nc++] = sdup(&b, "--url");
    ca[nc++] = sdup(&b, url);
    ca[nc++] = sdup(&b, "--ready");
    ca[nc++] = sdup(&b, "--key-file");
    ca[nc++] = sdup(&b, g_key_path);
    ca[nc] = NULL;
    fa[nf++] = fsw;
    fa[nf++] = sdup(&b, o->scn);
    fa[nf++] = sdup(&b, "--url");
    fa[nf++] = sdup(&b, url);
    fa[nf++] = sdup(&b, "--log");
    fa[nf++] = sdup(&b, log);
    fa[nf++] = sdup(&b, "--progress");
    fa[nf++] = sdup(&b, "--key-file");
    fa[nf++] = sdup(&b, g_key_path);
    fa[nf++] = sdup(&b, o->realtime ? "--realtime" : "--lockstep");
    if (o->duration != NULL) {
        fa[nf++] = sdup(&b, "--duration");
        fa[nf++] = sdup(&b, o->duration);
    }
    if (o->rate != NULL) {
        fa[nf++] = sdup(&b, "--rate");
        fa[nf++] = sdup(&b, o->rate);
    }
    fa[nf] = NULL;
    if (b.full) {
        fprintf(stderr, "nadir-sil: arguments too long\n");
        return -1;
    }

    pc = spawn(ca, &fd);
    if (pc < 0) {
        return -1;
    }
    /* the controller says "ready" once it is subscribed */
    t0 = nadir_clock_mono_s();
    while (got < (ssize_t)sizeof line - 1 && nadir_clock_mono_s() - t0 < 10.0) {
        ssize_t r = read(fd, line + got, sizeof line - 1 - (size_t)got);
        if (r <= 0) {
            break;
        }
        got += r;
        line[got] = '\0';
        if (strchr(line, '\n') != NULL) {
            break;
        }
    }
    close(fd);
    if (got <= 0 || strncmp(line, "ready", 5) != 0) {
        fprintf(stderr, "nadir-sil: nadir-ctrl did not start\n");
        (void)reap(pc, 0.0);
        return -1;
    }
    pf = spawn(fa, NULL);
    fprintf(stderr, "nadir-sil: nadir-fsw (pid %ld) and nadir-ctrl (pid %ld) on %s\n",
            (long)pf, (long)pc, url);
    if (pf < 0) {
        (void)reap(pc, 0.0);
        return -1;
    }
    rc_f = reap(pf, 1e7);
    rc_c = reap(pc, 5.0);
    if (rc_f != 0) {
        fprintf(stderr, "nadir-sil: nadir-fsw failed (exit %d)\n", rc_f);
        return -1;
    }
    if (rc_c != 0) {
        fprintf(stderr, "nadir-sil: nadir-ctrl exit %d\n", rc_c);
    }
    return 0;
}

static int run_in_process(const opts_t *o, const char *log)
{
    fsw_opts_t fo;
    nadir_bridge_cfg_t bc;
    lcm_t *lcm;
    int rc;
    fsw_opts_default(&fo);
    fo.log_path = log;
    fo.progress = 1;
    fo.realtime = o->realtime;
    fo.lockstep = !o->realtime;
    fo.duration_s = o->duration != NULL ? atof(o->duration) : 0.0;
    fo.state_hz = o->rate != NULL ? atof(o->rate) : 0.0;
    nadir_bridge_cfg_default(&bc);
    {
        /* one process: the key never leaves memory */
        unsigned char key[NADIR_KEY_LEN];
        if (nadir_auth_init() != 0) {
            return -1;
        }
        do {
            randombytes_buf(key, sizeof key);
        } while (sodium_is_zero(key, sizeof key));
        rc = nadir_keyring_add(&bc.keys, 1, key, NULL);
        sodium_memzero(key, sizeof key);
        if (rc != 0) {
            return -1;
        }
    }
    lcm = lcm_create("memq://");
    if (lcm == NULL) {
        fprintf(stderr, "nadir-sil: memq:// failed\n");
        return -1;
    }
    if (ctrl_node_init(&g_ctrl, &g_cfg, &bc, lcm, stderr) != 0) {
        nadir_keyring_wipe(&bc.keys);
        lcm_destroy(lcm);
        return -1;
    }
    rc = fsw_init(&g_fsw, &g_cfg, &fo, &bc, lcm, stderr);
    nadir_keyring_wipe(&bc.keys);
    if (rc != 0) {
        ctrl_node_close(&g_ctrl);
        lcm_destroy(lcm);
        return -1;
    }
    fprintf(stderr, "nadir-sil: nadir-fsw and nadir-ctrl in one process on memq://\n");
    rc = fsw_run(&g_fsw, stderr);
    fsw_finish(&g_fsw, stderr);
    /* the STOP event reaches the controller */
    (void)lcm_handle_timeout(lcm, 0);
    fprintf(stderr, "nadir-ctrl: %lld states, %lld commands\n", (long long)g_ctrl.n_states,
            (long long)g_ctrl.n_cmds);
    ctrl_node_close(&g_ctrl);
    lcm_destroy(lcm);
    return rc;
}

/* The run directory: others must not be able to plant files (symbolic
 * links) in it, so it is ours and writable by us alone. */
static int out_dir_ok(const char *dir)
{
    struct stat st;
    if (stat(dir, &st) != 0) {
        fprintf(stderr, "nadir-sil: %s: %s\n", dir, strerror(errno));
        return -1;
    }
    if (!S_ISDIR(st.st_mode)) {
        fprintf(stderr, "nadir-sil: %s is not a directory\n", dir);
        return -1;
    }
    if (st.st_uid != geteuid() || (st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
        fprintf(stderr, "nadir-sil: %s is not a directory of yours that only you can "
                        "write: refusing to write the run's files there\n", dir);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    opts_t o;
    char log[PATH_MAX + 16];
    struct stat lst;
    int i, rc;
    double t0 = nadir_clock_mono_s();

    memset(&o, 0, sizeof o);
    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--version") == 0) {
            printf("nadir-sil %s\n", nadir_version());
            return 0;
        } else if (strcmp(a, "--realtime") == 0) {
            o.realtime = 1;
        } else if (strcmp(a, "--no-netns") == 0) {
            o.no_netns = 1;
        } else if (strcmp(a, "--in-netns") == 0) {
            o.in_netns = 1;
        } else if (i + 1 < argc && strcmp(a, "-o") == 0) {
            o.dir = argv[++i];
        } else if (i + 1 < argc && strcmp(a, "--url") == 0) {
            o.url = argv[++i];
        } else if (i + 1 < argc && strcmp(a, "--duration") == 0) {
            o.duration = argv[++i];
        } else if (i + 1 < argc && strcmp(a, "--rate") == 0) {
            o.rate = argv[++i];
        } else if (a[0] != '-' && o.scn == NULL) {
            o.scn = a;
        } else {
            fprintf(stderr, "nadir-sil: unexpected argument '%s'\n", a);
            usage(stderr);
            return 2;
        }
    }
    if (o.scn == NULL || o.dir == NULL) {
        usage(stderr);
        return 2;
    }
    if (sil_cfg_load(o.scn, &g_cfg, stderr) != 0) {
        return 2;
    }
    if (o.duration != NULL && !(atof(o.duration) > 0.0)) {
        fprintf(stderr, "nadir-sil: bad --duration\n");
        return 2;
    }
    if (o.rate != NULL && !(atof(o.rate) > 0.0)) {
        fprintf(stderr, "nadir-sil: bad --rate\n");
        return 2;
    }
    if (!o.in_netns && o.url == NULL && !o.no_netns && can_unshare()) {
        /* the whole run, report included, inside the namespace */
        return rerun_in_netns(argc, argv);
    }
    if (mkdir(o.dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "nadir-sil: %s: %s\n", o.dir, strerror(errno));
        return 1;
    }
    if (out_dir_ok(o.dir) != 0) {
        return 1;
    }
    snprintf(log, sizeof log, "%s/sil.lcm", o.dir);
    if (lstat(log, &lst) == 0 && !S_ISREG(lst.st_mode)) {
        fprintf(stderr, "nadir-sil: %s exists and is not a regular file: not replaced\n", log);
        return 1;
    }
    remove(log);
    if (o.in_netns) {
        if (!nadir_lcm_only_loopback()) {
            fprintf(stderr, "nadir-sil: --in-netns outside a private network namespace: "
                            "refusing to send multicast\n");
            return 1;
        }
        rc = key_make() != 0 ? -1 : run_processes(&o, NADIR_LCM_NETNS_URL, log);
        key_remove();
    } else if (o.url != NULL && strncmp(o.url, "memq://", 7) != 0) {
        rc = key_make() != 0 ? -1 : run_processes(&o, o.url, log);
        key_remove();
    } else {
        rc = run_in_process(&o, log);
    }
    if (rc != 0) {
        return 1;
    }
    fprintf(stderr, "nadir-sil: run done in %.1f s wall; report:\n", nadir_clock_mono_s() - t0);
    rc = report_make(log, o.dir, g_cfg.settle_band_rad, stdout, stderr);
    fprintf(stdout, "LCM log: %s (replay: lcm-logplayer, or make spy "
            "LCM_URL=file://<absolute path>)\n", log);
    fprintf(stderr, "nadir-sil: total %.1f s wall\n", nadir_clock_mono_s() - t0);
    return rc == 0 ? 0 : 1;
}
