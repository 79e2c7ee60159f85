/*
 * bridge.c - the LCM bridge of the flight module (bridge.h).
 */
#include "bridge.h"

#include <errno.h>

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"
#include "nadir_wheel_report_t.h"

int64_t nadir_lcm_utime_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

/* Socket inodes among our file descriptors (at most max). */
#define DROPS_MAX_SOCKS 64
#define DROPS_MAX_FDS 4096
#define DROPS_MAX_LINES 65536
static size_t socket_inodes(unsigned long ino[], size_t max)
{
    DIR *d = opendir("/proc/self/fd");
    struct dirent *de;
    size_t n = 0, seen = 0;
    if (d == NULL) {
        return 0;
    }
    while (n < max && seen < DROPS_MAX_FDS && (de = readdir(d)) != NULL) {
        char path[64], link[64];
        ssize_t len;
        unsigned long v;
        seen++;
        if (de->d_name[0] < '0' || de->d_name[0] > '9'
            || snprintf(path, sizeof path, "/proc/self/fd/%.20s", de->d_name) >= (int)sizeof path) {
            continue;
        }
        len = readlink(path, link, sizeof link - 1);
        if (len <= 0) {
            continue;
        }
        link[len] = '\0';
        if (sscanf(link, "socket:[%lu]", &v) == 1) {
            ino[n++] = v;
        }
    }
    closedir(d);
    return n;
}

int64_t nadir_lcm_os_drops(void)
{
    static const char *const tables[] = {"/proc/self/net/udp", "/proc/self/net/udp6"};
    unsigned long ino[DROPS_MAX_SOCKS];
    size_t n = socket_inodes(ino, DROPS_MAX_SOCKS), t, k;
    int64_t sum = 0;
    int found = 0;
    if (n == 0) {
        return -1;
    }
    for (t = 0; t < 2; t++) {
        FILE *f = fopen(tables[t], "r");
        char line[512];
        long lines = 0;
        if (f == NULL) {
            continue;
        }
        while (lines < DROPS_MAX_LINES && fgets(line, sizeof line, f) != NULL) {
            unsigned long inode;
            long long drops;
            lines++;
            if (sscanf(line, "%*s %*s %*s %*s %*s %*s %*s %*s %*s %lu %*s %*s %lld",
                       &inode, &drops) != 2 || drops < 0) {
                continue;
            }
            for (k = 0; k < n; k++) {
                if (ino[k] == inode) {
                    found = 1;
                    if (drops < INT64_MAX - sum) {
                        sum += drops;
                    }
                }
            }
        }
        fclose(f);
    }
    return found ? sum : -1;
}

static int64_t wall_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000000 + (int64_t)ts.tv_nsec;
}

static void set_chan(char dst[NADIR_BRIDGE_CHAN_LEN], const char *src)
{
    size_t n = strlen(src);
    if (n >= NADIR_BRIDGE_CHAN_LEN) {
        n = NADIR_BRIDGE_CHAN_LEN - 1;
    }
    memcpy(dst, src, n);
    dst[n] = '\0';
}

void nadir_bridge_cfg_default(nadir_bridge_cfg_t *cfg)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->url = NULL;
    set_chan(cfg->chan_state, NADIR_CHAN_STATE);
    set_chan(cfg->chan_cmd, NADIR_CHAN_CMD);
    set_chan(cfg->chan_status, NADIR_CHAN_STATUS);
    set_chan(cfg->chan_event, NADIR_CHAN_EVENT);
    cfg->lim.timeout_max_s = 10.0;
    cfg->lim.seq_window = NADIR_BRIDGE_SEQ_WINDOW;
    cfg->lim.max_age_s = NADIR_BRIDGE_MAX_AGE_S;
}

static int chan_ok(const char *c)
{
    size_t n = strnlen(c, NADIR_BRIDGE_CHAN_LEN);
    return n > 0 && n < NADIR_BRIDGE_CHAN_LEN;
}

static int cfg_ok(const nadir_bridge_cfg_t *cfg)
{
    size_t i;
    if (!chan_ok(cfg->chan_state) || !chan_ok(cfg->chan_cmd)
        || !chan_ok(cfg->chan_status) || !chan_ok(cfg->chan_event)
        || cfg->lim.n_wheels < 1 || cfg->lim.n_wheels > NADIR_MAX_WHEELS
        || !(cfg->lim.timeout_max_s > 0.0) || !isfinite(cfg->lim.timeout_max_s)
        || cfg->lim.seq_window < 1 || !(cfg->lim.max_age_s > 0.0)
        || !(cfg->lim.max_age_s <= 1e6) || cfg->keys.n > NADIR_KEYRING_MAX
        || (cfg->keys.n == 0 && !cfg->insecure)) {
        return 0;
    }
    for (i = 0; i < cfg->lim.n_wheels; i++) {
        if (!(cfg->lim.max_torque_N_m[i] > 0.0) || !isfinite(cfg->lim.max_torque_N_m[i])
            || !(cfg->lim.max_speed_rad_s[i] > 0.0)
            || !isfinite(cfg->lim.max_speed_rad_s[i])) {
            return 0;
        }
    }
    return 1;
}

static int publish(nadir_bridge_t *b, const char *chan, int len)
{
    int rc = 0;
    if (len < 0) {
        b->cnt.publish_errors++;
        return -EINVAL;     /* the message did not encode */
    }
    if (lcm_publish(b->lcm, chan, b->buf, (unsigned int)len) != 0) {
        b->cnt.publish_errors++;
        rc = -EIO;
    }
    if (b->log != NULL && lcm_publish(b->log, chan, b->buf, (unsigned int)len) != 0) {
        b->cnt.publish_errors++;
        rc = -EIO;
    }
    return rc;
}

static void latency_note(nadir_bridge_t *b, int64_t utime_us)
{
    int64_t lat_ns, now_ns = wall_ns();
    /* only a stamp within the last hour: no overflow below (the stamp
     * comes from the bus) */
    if (utime_us <= 0 || utime_us > now_ns / 1000 + 1
        || now_ns / 1000 - utime_us > INT64_C(3600000000)) {
        return;   /* clocks of different hosts, or a nonsense stamp */
    }
    lat_ns = now_ns - utime_us * 1000;
    nadir_bridge_latency_record_ns(b, lat_ns);
}

void nadir_bridge_latency_record_ns(nadir_bridge_t *b, int64_t lat_ns)
{
    double l2;
    long bin;
    if (lat_ns < 0 || lat_ns > INT64_C(3600000000000)) {
        return;
    }
    if (lat_ns < 1) {
        lat_ns = 1;
    }
    l2 = log2((double)lat_ns);
    bin = (long)floor(l2 * NADIR_BRIDGE_LAT_BINS_PER_OCTAVE);
    if (bin < 0) {
        bin = 0;
    }
    if (bin >= NADIR_BRIDGE_LAT_BINS) {
        bin = NADIR_BRIDGE_LAT_BINS - 1;
    }
    b->lat_hist[bin]++;
    b->n_lat++;
    if ((double)lat_ns * 1e-9 > b->lat_max_s) {
        b->lat_max_s = (double)lat_ns * 1e-9;
    }
}

double nadir_bridge_latency_pct(const nadir_bridge_t *b, double pct)
{
    int64_t want, acc = 0;
    long i;
    if (b->n_lat == 0) {
        return 0.0;
    }
    want = (int64_t)ceil(pct * (double)b->n_lat);
    if (want < 1) {
        want = 1;
    }
    for (i = 0; i < NADIR_BRIDGE_LAT_BINS; i++) {
        acc += b->lat_hist[i];
        if (acc >= want) {
            /* the geometric centre of the bin (within half a bin, 2.2 %, of
               every value in it), but never above the largest latency seen:
               the top bin's centre may lie above all of its values */
            double c = exp2(((double)i + 0.5) / NADIR_BRIDGE_LAT_BINS_PER_OCTAVE) * 1e-9;
            return c < b->lat_max_s ? c : b->lat_max_s;
        }
    }
    return b->lat_max_s;
}

static const char *kind_str(int kind)
{
    static const char *const names[] = {
        "health", "cmd-rejected", "watchdog-trip", "watchdog-clear", "limit",
        "wheel-fault", "wheel-if-error", "start", "stop", "insecure"};
    if (kind < 0 || (size_t)kind >= sizeof names / sizeof names[0]) {
        return "?";
    }
    return names[kind];
}

int nadir_bridge_event(nadir_bridge_t *b, int kind, int reason, int64_t seq,
                       int wheel, double value, int32_t flags)
{
    nadir_fsw_event_t e;
    size_t i;
    memset(&e, 0, sizeof e);
    e.utime = nadir_lcm_utime_now();
    e.seq = ++b->seq_event;
    e.t_tt_ns = b->t_tt_ns;
    e.kind = (int16_t)kind;
    e.reason = (int16_t)reason;
    e.cmd_seq = seq;
    e.wheel = (int16_t)wheel;
    e.value = isfinite(value) ? value : 0.0;
    e.flags = flags;
    e.n_cmd_received = b->cnt.received;
    e.n_cmd_accepted = b->cnt.accepted;
    e.n_cmd_rejected = b->cnt.rejected;
    for (i = 0; i < NADIR_BRIDGE_N_REASONS; i++) {
        e.n_rejected[i] = b->cnt.by_reason[i];
    }
    e.n_watchdog_trips = b->cnt.watchdog_trips;
    e.n_limit_substep = b->cnt.limit_substep;
    e.n_limit_torque = b->cnt.limit_torque;
    e.n_limit_speed = b->cnt.limit_speed;
    e.n_wheel_if_errors = b->cnt.wheel_if_errors;
    e.n_steps = b->cnt.steps;
    e.insecure = (int8_t)(b->cfg.keys.n == 0 ? 1 : 0);
    e.n_cmd_seq_gap = b->cnt.seq_gap;
    e.n_events_suppressed = b->rej_events_suppressed;
    if (kind == NADIR_FSW_EVENT_T_KIND_HEALTH || kind == NADIR_FSW_EVENT_T_KIND_STOP
        || kind == NADIR_FSW_EVENT_T_KIND_START) {
        /* the drop counter: only at these rates (it reads /proc) */
        /* our sockets were opened by this process: their count is ours */
        b->cnt.os_drops = nadir_lcm_os_drops();
    }
    e.n_os_drops = b->cnt.os_drops;
    e.safe = (int8_t)(b->safe ? 1 : 0);
    e.cpu_step_mean_s = b->cnt.steps > 0 ? b->cpu_step_sum_s / (double)b->cnt.steps : 0.0;
    e.cpu_step_max_s = b->cpu_step_max_s;
    e.cmd_latency_p50_s = nadir_bridge_latency_pct(b, 0.50);
    e.cmd_latency_p99_s = nadir_bridge_latency_pct(b, 0.99);
    e.cmd_latency_max_s = b->lat_max_s;
    e.n_latency = b->n_lat;
    if (b->cfg.verbose && kind != NADIR_FSW_EVENT_T_KIND_HEALTH) {
        fprintf(stderr, "nadir-fsw: event %s%s%s seq %lld wheel %d value %g\n",
                kind_str(kind), reason != 0 ? " " : "",
                reason != 0 ? nadir_lcm_reject_str(reason) : "", (long long)seq, wheel,
                e.value);
    }
    return publish(b, b->cfg.chan_event,
                   nadir_fsw_event_t_encode(b->buf, 0, (int)sizeof b->buf, &e));
}

/* Command every wheel IDLE (zero motor torque). */
static int send_safe(nadir_bridge_t *b)
{
    nadir_wheel_cmd_t c;
    size_t i;
    int rc;
    memset(&c, 0, sizeof c);
    c.n = b->cfg.lim.n_wheels;
    for (i = 0; i < c.n; i++) {
        c.sp[i].mode = NADIR_WHEEL_MODE_IDLE;
        c.sp[i].setpoint = 0.0;
    }
    c.seq = (uint32_t)((uint64_t)b->last_seq & UINT32_C(0xFFFFFFFF));
    c.timeout_s = b->cfg.lim.timeout_max_s;
    b->applied = c;
    b->t_safe_sent_ns = b->now_ns;
    if (b->wif.command == NULL) {
        return 0;
    }
    rc = b->wif.command(b->wif.ctx, &c, b->now_ns);
    if (rc != 0) {
        b->cnt.wheel_if_errors++;
        (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_WHEEL_IF_ERROR, 0,
                                 b->last_seq, -1, 0.0, 0);
        return rc < 0 ? rc : -EIO;
    }
    return 0;
}

static void on_cmd(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    nadir_bridge_t *b = user;
    nadir_wheel_cmd_t c;
    nadir_cmd_verdict_t v;
    nadir_cmd_ctx_t ctx;
    nadir_cmd_info_t info;
    int r;

    b->cnt.received++;
    if (b->log != NULL) {
        (void)lcm_publish(b->log, channel, rbuf->data, rbuf->data_size);
    }
    ctx.keys = b->cfg.keys.n > 0 ? &b->cfg.keys : NULL;
    ctx.session = b->session;
    ctx.last_seq = b->last_seq;
    ctx.last_utime_us = b->last_utime_us;
    ctx.now_us = nadir_lcm_utime_now();
    memset(&info, 0, sizeof info);
    r = nadir_lcm_cmd_check(rbuf->data, rbuf->data_size, &b->cfg.lim, &ctx, &c, &info, &v);
    if (r != 0) {
        b->cnt.rejected++;
        if (r > 0 && r < NADIR_BRIDGE_N_REASONS) {
            b->cnt.by_reason[r]++;
        }
        if (b->now_ns < b->rej_window_ns
            || b->now_ns - b->rej_window_ns >= UINT64_C(1000000000)) {
            b->rej_window_ns = b->now_ns;
            b->rej_in_window = 0;
        }
        if (b->rej_in_window < NADIR_BRIDGE_MAX_REJECT_EVENTS_PER_S) {
            b->rej_in_window++;
            (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_CMD_REJECTED, r, v.seq,
                                     v.wheel, v.value, 0);
        } else {
            b->rej_events_suppressed++;
        }
        return;
    }
    b->cnt.accepted++;
    if (b->session != 0 && b->session == info.session && info.seq - b->last_seq > 1) {
        /* same session: seq > last_seq >= 1, no overflow; the step is at
         * most the window */
        b->cnt.seq_gap += info.seq - b->last_seq - 1;
    }
    b->session = info.session;
    b->last_seq = info.seq;
    b->last_utime_us = info.utime_us;
    b->last_state_seq = info.state_seq;
    if (b->wif.command != NULL && b->wif.command(b->wif.ctx, &c, b->now_ns) != 0) {
        b->cnt.wheel_if_errors++;
        (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_WHEEL_IF_ERROR, 0, v.seq,
                                 -1, 0.0, 0);
        return;
    }
    latency_note(b, info.utime_us);
    b->applied = c;
    b->t_last_valid_ns = b->now_ns;
    b->timeout_s = c.timeout_s;
    b->have_cmd = 1;
    if (b->safe) {
        b->safe = 0;
        (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_WATCHDOG_CLEAR, 0, v.seq,
                                 -1, 0.0, 0);
    }
}

int nadir_bridge_init(nadir_bridge_t *b, const nadir_bridge_cfg_t *cfg,
                      lcm_t *lcm, nadir_wheel_if_t wif)
{
    nadir_fsw_state_t s;
    nadir_wheel_report_t w;
    nadir_fsw_event_t e;
    if (b == NULL || cfg == NULL || !cfg_ok(cfg)) {
        return -EINVAL;
    }
    if (nadir_auth_init() != 0) {
        return -EIO;
    }
    memset(&s, 0, sizeof s);
    memset(&w, 0, sizeof w);
    memset(&e, 0, sizeof e);
    if (nadir_fsw_state_t_encoded_size(&s) > NADIR_BRIDGE_BUF_LEN
        || nadir_wheel_report_t_encoded_size(&w) > NADIR_BRIDGE_BUF_LEN
        || nadir_fsw_event_t_encoded_size(&e) > NADIR_BRIDGE_BUF_LEN) {
        return -E2BIG;
    }
    memset(b, 0, sizeof *b);
    b->cfg = *cfg;
    b->wif = wif;
    if (lcm != NULL) {
        b->lcm = lcm;
        b->own_lcm = 0;
    } else {
        b->lcm = lcm_create(cfg->url);
        b->own_lcm = 1;
        if (b->lcm == NULL) {
            return -EIO;
        }
    }
    b->sub = lcm_subscribe(b->lcm, b->cfg.chan_cmd, on_cmd, b);
    if (b->sub == NULL) {
        if (b->own_lcm) {
            lcm_destroy(b->lcm);
        }
        b->lcm = NULL;
        return -EIO;
    }
    /* liblcm drops what exceeds a subscription's queue (30 by default)
     * without telling anyone: make room for a burst, so that every
     * message on the command channel is seen and counted */
    (void)lcm_subscription_set_queue_capacity(b->sub, NADIR_BRIDGE_MAX_PER_POLL);
    b->safe = 1;
    b->cnt.os_drops = -1;
    (void)send_safe(b);
    if (b->cfg.keys.n == 0) {
        (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_INSECURE, 0, 0, -1, 0.0, 0);
        if (b->cfg.verbose) {
            fprintf(stderr, "nadir-fsw: INSECURE: wheel commands are not authenticated\n");
        }
    }
    return 0;
}

int nadir_bridge_open_log(nadir_bridge_t *b, const char *path)
{
    char url[4200];
    int n;
    if (b == NULL || path == NULL || path[0] == '\0') {
        return -EINVAL;
    }
    if (b->log != NULL) {
        return -EBUSY;
    }
    /* liblcm opens the log with fopen: refuse what that would replace or
     * write through (a link, fifo or device), and a '?' that would read as
     * a URL option */
    {
        struct stat st;
        if (strchr(path, '?') != NULL) {
            return -EINVAL;
        }
        if (lstat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
            return -EEXIST;
        }
    }
    n = snprintf(url, sizeof url, "file://%s?mode=w", path);
    if (n < 0 || (size_t)n >= sizeof url) {
        return -ENAMETOOLONG;
    }
    b->log = lcm_create(url);
    return b->log == NULL ? -EIO : 0;
}

void nadir_bridge_close(nadir_bridge_t *b)
{
    if (b == NULL) {
        return;
    }
    nadir_keyring_wipe(&b->cfg.keys);
    if (b->log != NULL) {
        lcm_destroy(b->log);
        b->log = NULL;
    }
    if (b->lcm != NULL) {
        if (b->sub != NULL) {
            (void)lcm_unsubscribe(b->lcm, b->sub);
            b->sub = NULL;
        }
        if (b->own_lcm) {
            lcm_destroy(b->lcm);
        }
        b->lcm = NULL;
    }
}

void nadir_bridge_set_time(nadir_bridge_t *b, uint64_t now_ns, int64_t t_tt_ns)
{
    b->now_ns = now_ns;
    b->t_tt_ns = t_tt_ns;
}

int nadir_bridge_poll(nadir_bridge_t *b, int timeout_ms)
{
    int n = 0, rc, i;
    rc = lcm_handle_timeout(b->lcm, timeout_ms < 0 ? 0 : timeout_ms);
    if (rc < 0) {
        return -EIO;
    }
    if (rc == 0) {
        return 0;
    }
    n = 1;
    for (i = 1; i < NADIR_BRIDGE_MAX_PER_POLL; i++) {
        rc = lcm_handle_timeout(b->lcm, 0);
        if (rc < 0) {
            return -EIO;
        }
        if (rc == 0) {
            break;
        }
        n++;
    }
    return n;
}

int nadir_bridge_tick(nadir_bridge_t *b)
{
    double age_s;
    if (b->safe) {
        if (b->now_ns > b->t_safe_sent_ns
            && (double)(b->now_ns - b->t_safe_sent_ns) * 1e-9
                   > 0.5 * b->cfg.lim.timeout_max_s) {
            (void)send_safe(b);
        }
        return 0;
    }
    if (!b->have_cmd || b->now_ns <= b->t_last_valid_ns) {
        return 0;
    }
    age_s = (double)(b->now_ns - b->t_last_valid_ns) * 1e-9;
    if (age_s <= b->timeout_s) {
        return 0;
    }
    b->safe = 1;
    b->cnt.watchdog_trips++;
    (void)send_safe(b);
    (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_WATCHDOG_TRIP, 0, b->last_seq,
                             -1, age_s, 0);
    return 1;
}

void nadir_bridge_note_step(nadir_bridge_t *b, uint32_t flags, double cpu_s)
{
    static const uint32_t bits[3] = {NADIR_FLAG_SUBSTEP_CAP,
                                     NADIR_FLAG_WHEEL_TORQUE_CLAMP,
                                     NADIR_FLAG_WHEEL_SPEED_LIMIT};
    int64_t *counts[3];
    size_t i;
    counts[0] = &b->cnt.limit_substep;
    counts[1] = &b->cnt.limit_torque;
    counts[2] = &b->cnt.limit_speed;
    b->cnt.steps++;
    if (isfinite(cpu_s) && cpu_s >= 0.0) {
        b->cpu_step_sum_s += cpu_s;
        if (cpu_s > b->cpu_step_max_s) {
            b->cpu_step_max_s = cpu_s;
        }
    }
    for (i = 0; i < 3; i++) {
        if ((flags & bits[i]) != 0) {
            (*counts[i])++;
            if ((b->last_flags & bits[i]) == 0) {
                (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_LIMIT, 0, b->last_seq,
                                         -1, 0.0, (int32_t)bits[i]);
            }
        }
    }
    b->last_flags = flags;
}

int nadir_bridge_publish_state(nadir_bridge_t *b, const nadir_state_t *s,
                               size_t n_wheels, const nadir_state_extra_t *x)
{
    nadir_fsw_state_t m;
    const nadir_pos_t *pi = &s->pos[NADIR_FRAME_ICRF];
    const nadir_att_t *ai = &s->att[NADIR_FRAME_ICRF];
    size_t i;
    if (n_wheels > NADIR_MAX_WHEELS) {
        return -E2BIG;
    }
    memset(&m, 0, sizeof m);
    m.utime = nadir_lcm_utime_now();
    m.seq = ++b->seq_state;
    m.t_tt_ns = s->t.tt_ns;
    m.mjd_utc = x->mjd_utc;
    m.t_s = x->t_s;
    memcpy(m.r_icrf_m, pi->r_m, sizeof m.r_icrf_m);
    memcpy(m.v_icrf_m_s, pi->v_m_s, sizeof m.v_icrf_m_s);
    memcpy(m.a_icrf_m_s2, pi->a_m_s2, sizeof m.a_icrf_m_s2);
    if ((s->valid & NADIR_FRAME_BIT(NADIR_FRAME_GEOC)) != 0) {
        memcpy(m.r_geoc_m, s->pos[NADIR_FRAME_GEOC].r_m, sizeof m.r_geoc_m);
        memcpy(m.v_geoc_m_s, s->pos[NADIR_FRAME_GEOC].v_m_s, sizeof m.v_geoc_m_s);
    }
    m.lat_rad = x->lat_rad;
    m.lon_rad = x->lon_rad;
    m.h_m = x->h_m;
    memcpy(m.q_icrf_body, ai->q_frame_body, sizeof m.q_icrf_body);
    memcpy(m.w_icrf_rad_s, ai->w_rad_s, sizeof m.w_icrf_rad_s);
    memcpy(m.wdot_icrf_rad_s2, ai->wdot_rad_s2, sizeof m.wdot_icrf_rad_s2);
    if ((s->valid & NADIR_FRAME_BIT(NADIR_FRAME_LVLH)) != 0) {
        memcpy(m.q_lvlh_body, s->att[NADIR_FRAME_LVLH].q_frame_body, sizeof m.q_lvlh_body);
        memcpy(m.w_lvlh_rad_s, s->att[NADIR_FRAME_LVLH].w_rad_s, sizeof m.w_lvlh_rad_s);
    }
    nadir_quat_to_body(ai->q_frame_body, ai->w_rad_s, m.w_body_rad_s);
    nadir_quat_to_body(ai->q_frame_body, ai->wdot_rad_s2, m.wdot_body_rad_s2);
    m.pointing_error_rad = x->pointing_error_rad;
    m.n_wheels = (int8_t)n_wheels;
    for (i = 0; i < n_wheels; i++) {
        m.wheel_speed_rad_s[i] = s->wheel_speed_rad_s[i];
        m.wheel_h_N_m_s[i] = s->wheel_h_N_m_s[i];
        m.wheel_torque_N_m[i] = s->wheel_torque_N_m[i];
    }
    m.density_kg_m3 = x->density_kg_m3;
    m.sun_fraction = x->sun_fraction;
    memcpy(m.torque_gg_body_N_m, x->torque_gg_body_N_m, sizeof m.torque_gg_body_N_m);
    memcpy(m.torque_aero_body_N_m, x->torque_aero_body_N_m, sizeof m.torque_aero_body_N_m);
    memcpy(m.torque_srp_body_N_m, x->torque_srp_body_N_m, sizeof m.torque_srp_body_N_m);
    m.substeps = (int32_t)s->substeps;
    m.flags = (int32_t)s->flags;
    m.faults = x->faults | (b->safe ? NADIR_FSW_STATE_T_FAULT_SAFE_MODE : 0)
               | (b->cfg.keys.n == 0 ? NADIR_FSW_STATE_T_FAULT_INSECURE : 0);
    m.cmd_seq = b->last_seq;
    return publish(b, b->cfg.chan_state,
                   nadir_fsw_state_t_encode(b->buf, 0, (int)sizeof b->buf, &m));
}

int nadir_bridge_publish_status(nadir_bridge_t *b,
                                const nadir_wheel_status_t st[], size_t n)
{
    nadir_wheel_report_t m;
    size_t i;
    if (n > NADIR_MAX_WHEELS) {
        return -E2BIG;
    }
    if (n > 0 && st == NULL) {
        return -EINVAL;
    }
    memset(&m, 0, sizeof m);
    m.utime = nadir_lcm_utime_now();
    m.seq = ++b->seq_status;
    m.t_tt_ns = b->t_tt_ns;
    m.n_wheels = (int8_t)n;
    for (i = 0; i < n; i++) {
        m.state[i] = (int8_t)st[i].state;
        m.faults[i] = (int32_t)st[i].faults;
        switch (b->applied.sp[i].mode) {
        case NADIR_WHEEL_MODE_SPEED:
            m.mode[i] = NADIR_WHEEL_COMMAND_T_MODE_SPEED;
            break;
        case NADIR_WHEEL_MODE_TORQUE:
            m.mode[i] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;
            break;
        default:
            m.mode[i] = NADIR_WHEEL_COMMAND_T_MODE_IDLE;
            break;
        }
        m.setpoint[i] = b->applied.sp[i].setpoint;
        m.speed_rad_s[i] = st[i].speed_rad_s;
        m.torque_N_m[i] = st[i].torque_N_m;
        m.current_A[i] = st[i].current_A;
        m.temp_C[i] = st[i].temp_C;
        m.bus_V[i] = st[i].bus_V;
    }
    m.cmd_seq = b->last_seq;
    m.safe = (int8_t)(b->safe ? 1 : 0);
    m.cmd_age_s = b->have_cmd && b->now_ns >= b->t_last_valid_ns
        ? (double)(b->now_ns - b->t_last_valid_ns) * 1e-9 : -1.0;
    return publish(b, b->cfg.chan_status,
                   nadir_wheel_report_t_encode(b->buf, 0, (int)sizeof b->buf, &m));
}
