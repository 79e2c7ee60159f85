/*
 * report.c - CSV, summary and plots of a SIL run from its LCM log
 * (report.h).
 */
#include "report.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <lcm/eventlog.h>

#include "nadir/nadir.h"
#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"
#include "nadir_wheel_report_t.h"

#define DEG (180.0 / NADIR_PI)

/* Most events read from one log (bounds the loops; 3 orbits at the
 * default rates are ~70 000). */
#define REPORT_MAX_EVENTS 100000000L

static void csv_header(FILE *f, int nw)
{
    int i;
    fputs("t_s,mjd_utc,pointing_error_deg,qx_lvlh_body,qy_lvlh_body,qz_lvlh_body,"
          "qw_lvlh_body,wx_lvlh_rad_s,wy_lvlh_rad_s,wz_lvlh_rad_s,wx_body_rad_s,"
          "wy_body_rad_s,wz_body_rad_s", f);
    for (i = 0; i < nw; i++) {
        fprintf(f, ",wheel%d_rad_s", i + 1);
    }
    for (i = 0; i < nw; i++) {
        fprintf(f, ",wheel%d_torque_N_m", i + 1);
    }
    for (i = 0; i < nw; i++) {
        fprintf(f, ",wheel%d_h_N_m_s", i + 1);
    }
    fputs(",gg_x_N_m,gg_y_N_m,gg_z_N_m,aero_x_N_m,aero_y_N_m,aero_z_N_m,"
          "srp_x_N_m,srp_y_N_m,srp_z_N_m,density_kg_m3,sun_fraction,lat_deg,lon_deg,"
          "h_m,substeps,flags,faults,cmd_seq\n", f);
}

static void csv_row(FILE *f, const nadir_fsw_state_t *m)
{
    int i, nw = m->n_wheels;
    fprintf(f, "%.3f,%.10f,%.6e,%.9f,%.9f,%.9f,%.9f,%.6e,%.6e,%.6e,%.6e,%.6e,%.6e",
            m->t_s, m->mjd_utc, m->pointing_error_rad * DEG, m->q_lvlh_body[0],
            m->q_lvlh_body[1], m->q_lvlh_body[2], m->q_lvlh_body[3], m->w_lvlh_rad_s[0],
            m->w_lvlh_rad_s[1], m->w_lvlh_rad_s[2], m->w_body_rad_s[0], m->w_body_rad_s[1],
            m->w_body_rad_s[2]);
    for (i = 0; i < nw; i++) {
        fprintf(f, ",%.6f", m->wheel_speed_rad_s[i]);
    }
    for (i = 0; i < nw; i++) {
        fprintf(f, ",%.6e", m->wheel_torque_N_m[i]);
    }
    for (i = 0; i < nw; i++) {
        fprintf(f, ",%.6e", m->wheel_h_N_m_s[i]);
    }
    for (i = 0; i < 3; i++) {
        fprintf(f, ",%.6e", m->torque_gg_body_N_m[i]);
    }
    for (i = 0; i < 3; i++) {
        fprintf(f, ",%.6e", m->torque_aero_body_N_m[i]);
    }
    for (i = 0; i < 3; i++) {
        fprintf(f, ",%.6e", m->torque_srp_body_N_m[i]);
    }
    fprintf(f, ",%.6e,%.4f,%.6f,%.6f,%.3f,%d,%d,%d,%lld\n", m->density_kg_m3,
            m->sun_fraction, m->lat_rad * DEG, m->lon_rad * DEG, m->h_m, m->substeps,
            m->flags, m->faults, (long long)m->cmd_seq);
}

/* Decode one event with whichever type matches; returns the type index
 * (0 state, 1 command, 2 report, 3 event) or -1.  The decoded state goes
 * to *st, an event to *ev. */
static int decode_any(const lcm_eventlog_event_t *e, nadir_fsw_state_t *st,
                      nadir_fsw_event_t *ev)
{
    nadir_wheel_command_t c;
    nadir_wheel_report_t w;
    int len = e->datalen;
    if (nadir_fsw_state_t_decode(e->data, 0, len, st) == len) {
        return 0;
    }
    if (nadir_wheel_command_t_decode(e->data, 0, len, &c) == len) {
        return 1;
    }
    if (nadir_wheel_report_t_decode(e->data, 0, len, &w) == len) {
        return 2;
    }
    if (nadir_fsw_event_t_decode(e->data, 0, len, ev) == len) {
        return 3;
    }
    return -1;
}

int report_scan(const char *log_path, FILE *csv, report_t *r, FILE *err)
{
    lcm_eventlog_t *log;
    lcm_eventlog_event_t *e;
    nadir_fsw_state_t st;
    nadir_fsw_event_t ev;
    double band = r->settle_band_rad, last_bad_t = -1.0, first_t = -1.0;
    double after_bad_t = -1.0;
    int header = 0, pass;
    long k;

    memset(r, 0, sizeof *r);
    r->settle_band_rad = band;
    r->wheel_min_rad_s = INFINITY;
    r->wheel_max_rad_s = -INFINITY;
    r->settle_s = -1.0;
    /* pass 0: counts, CSV, span, settling; pass 1: the steady window */
    for (pass = 0; pass < 2; pass++) {
        double sum2 = 0.0;
        long n_steady = 0;
        log = lcm_eventlog_create(log_path, "r");
        if (log == NULL) {
            fprintf(err, "%s: %s\n", log_path, strerror(errno));
            return -1;
        }
        for (k = 0; k < REPORT_MAX_EVENTS; k++) {
            int type;
            e = lcm_eventlog_read_next_event(log);
            if (e == NULL) {
                break;
            }
            type = decode_any(e, &st, &ev);
            if (pass == 0) {
                if (r->n.events == 0) {
                    r->log_t0_us = e->timestamp;
                }
                r->log_t1_us = e->timestamp;
                r->n.events++;
                switch (type) {
                case 0: r->n.state++; break;
                case 1: r->n.command++; break;
                case 2: r->n.report++; break;
                case 3: r->n.event++; break;
                default: r->n.undecoded++; break;
                }
            }
            if (type == 3 && pass == 0) {
                if (ev.kind == NADIR_FSW_EVENT_T_KIND_LIMIT) {
                    r->n_limit_events++;
                }
                r->cpu_step_mean_s = ev.cpu_step_mean_s;
                r->cpu_step_max_s = ev.cpu_step_max_s;
                r->lat_p50_s = ev.cmd_latency_p50_s;
                r->lat_p99_s = ev.cmd_latency_p99_s;
                r->lat_max_s = ev.cmd_latency_max_s;
                r->n_lat = ev.n_latency;
                r->n_rejected = ev.n_cmd_rejected;
                r->n_watchdog = ev.n_watchdog_trips;
                r->steps = ev.n_steps;
            }
            if (type == 0 && pass == 0) {
                int i;
                if (first_t < 0.0) {
                    double rr = nadir_vec3_norm(st.r_icrf_m), vv = nadir_vec3_norm(st.v_icrf_m_s);
                    double a = 1.0 / (2.0 / rr - vv * vv / NADIR_GM_EARTH_M3_S2);
                    first_t = st.t_s;
                    r->err0_rad = st.pointing_error_rad;
                    r->period_s = a > 0.0 ? 2.0 * NADIR_PI * sqrt(a * a * a / NADIR_GM_EARTH_M3_S2)
                                          : 0.0;
                    r->n_wheels = st.n_wheels;
                }
                if (csv != NULL) {
                    if (!header) {
                        csv_header(csv, st.n_wheels);
                        header = 1;
                    }
                    csv_row(csv, &st);
                }
                r->t_end_s = st.t_s;
                if (st.pointing_error_rad > band) {
                    last_bad_t = st.t_s;
                    after_bad_t = -1.0;
                } else if (after_bad_t < 0.0) {
                    after_bad_t = st.t_s;
                }
                for (i = 0; i < st.n_wheels && i < 8; i++) {
                    if (st.wheel_speed_rad_s[i] < r->wheel_min_rad_s) {
                        r->wheel_min_rad_s = st.wheel_speed_rad_s[i];
                    }
                    if (st.wheel_speed_rad_s[i] > r->wheel_max_rad_s) {
                        r->wheel_max_rad_s = st.wheel_speed_rad_s[i];
                    }
                    if (fabs(st.wheel_torque_N_m[i]) > r->torque_max_N_m) {
                        r->torque_max_N_m = fabs(st.wheel_torque_N_m[i]);
                    }
                }
            }
            if (type == 0 && pass == 1 && st.t_s >= r->steady_from_s) {
                double w = nadir_vec3_norm(st.w_lvlh_rad_s);
                sum2 += st.pointing_error_rad * st.pointing_error_rad;
                n_steady++;
                if (st.pointing_error_rad > r->steady_max_rad) {
                    r->steady_max_rad = st.pointing_error_rad;
                }
                if (w > r->rate_max_rad_s) {
                    r->rate_max_rad_s = w;
                }
            }
            lcm_eventlog_free_event(e);
        }
        lcm_eventlog_destroy(log);
        if (pass == 0) {
            double span = r->t_end_s - (first_t > 0.0 ? first_t : 0.0);
            if (r->n.state == 0) {
                break;
            }
            if (last_bad_t < 0.0) {
                r->settle_s = first_t;
            } else if (after_bad_t >= 0.0) {
                r->settle_s = after_bad_t;
            }
            /* steady window: the last orbit, or the last third of a short run */
            r->steady_from_s = r->t_end_s - (r->period_s > 0.0 && r->period_s < 0.75 * span
                                             ? r->period_s : span / 3.0);
        } else {
            r->steady_rms_rad = n_steady > 0 ? sqrt(sum2 / (double)n_steady) : 0.0;
        }
    }
    if (r->n.state == 0) {
        r->wheel_min_rad_s = r->wheel_max_rad_s = 0.0;
    }
    return 0;
}

void report_print(const report_t *r, FILE *out)
{
    fprintf(out, "log: %lld messages: %lld states, %lld wheel commands, %lld wheel "
            "reports, %lld events; %lld not decoded\n", (long long)r->n.events,
            (long long)r->n.state, (long long)r->n.command, (long long)r->n.report,
            (long long)r->n.event, (long long)r->n.undecoded);
    if (r->n.state == 0) {
        fprintf(out, "no state in the log\n");
        return;
    }
    fprintf(out, "span %.0f s (%.2f orbits of %.0f s)\n", r->t_end_s,
            r->period_s > 0.0 ? r->t_end_s / r->period_s : 0.0, r->period_s);
    fprintf(out, "initial pointing error %.3f deg\n", r->err0_rad * DEG);
    if (r->settle_s >= 0.0) {
        fprintf(out, "settling time (error stays below %.3g deg) %.0f s\n",
                r->settle_band_rad * DEG, r->settle_s);
    } else {
        fprintf(out, "settling time: not settled within %.3g deg\n", r->settle_band_rad * DEG);
    }
    fprintf(out, "steady pointing error (from t = %.0f s): RMS %.5f deg, max %.5f deg\n",
            r->steady_from_s, r->steady_rms_rad * DEG, r->steady_max_rad * DEG);
    fprintf(out, "steady rate relative to LVLH: max %.3e rad/s\n", r->rate_max_rad_s);
    fprintf(out, "wheel speeds %.1f .. %.1f rad/s (%.0f .. %.0f rpm); largest motor "
            "torque %.3e N m\n", r->wheel_min_rad_s, r->wheel_max_rad_s,
            r->wheel_min_rad_s * 30.0 / NADIR_PI, r->wheel_max_rad_s * 30.0 / NADIR_PI,
            r->torque_max_N_m);
    fprintf(out, "CPU per propagator step (with environment and wheels): mean %.2f us, "
            "max %.1f us over %lld steps\n", r->cpu_step_mean_s * 1e6,
            r->cpu_step_max_s * 1e6, (long long)r->steps);
    if (r->n_lat > 0) {
        fprintf(out, "command latency (publication to applied): p50 %.1f us, p99 %.1f us, "
                "max %.1f us over %lld commands\n", r->lat_p50_s * 1e6, r->lat_p99_s * 1e6,
                r->lat_max_s * 1e6, (long long)r->n_lat);
    }
    {
        /* lcm-spy replays a log at its wall-clock pace times speed: to see
           the run's own rates (states at sil_state_hz) it needs the ratio
           of the wall span to the simulated one */
        double wall_s = (double)(r->log_t1_us - r->log_t0_us) * 1e-6;
        if (wall_s > 0.0 && r->t_end_s > 0.0) {
            double sp = wall_s / r->t_end_s;
            fprintf(out, "log: %.0f s of flight time written in %.3f s of wall time; "
                    "lcm-spy at the flight rates: speed=%.3g (replay %.0f s), 60 times "
                    "faster: speed=%.3g\n", r->t_end_s, wall_s, sp, r->t_end_s, 60.0 * sp);
        }
    }
    fprintf(out, "rejected commands %lld, watchdog trips %lld, limit events %lld\n",
            (long long)r->n_rejected, (long long)r->n_watchdog,
            (long long)r->n_limit_events);
}

/* An output file of the run directory: created or truncated with the
 * user's umask, never through a symbolic link, and only a regular file
 * (a fifo, a device or a directory of that name is refused). */
static FILE *open_out(const char *path)
{
    struct stat st;
    FILE *f;
    int fd = open(path, O_WRONLY | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666);
    if (fd < 0) {
        return NULL;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || ftruncate(fd, 0) != 0) {
        (void)close(fd);
        errno = EINVAL;
        return NULL;
    }
    f = fdopen(fd, "w");
    if (f == NULL) {
        (void)close(fd);
    }
    return f;
}

static int write_plots(const char *dir, int nw, FILE *err)
{
    char path[4200];
    FILE *g;
    int i, n;
    n = snprintf(path, sizeof path, "%s/plots.gp", dir);
    if (n < 0 || (size_t)n >= sizeof path || (g = open_out(path)) == NULL) {
        fprintf(err, "cannot write %s/plots.gp: %s\n", dir,
                errno == EINVAL ? "not a regular file"
                : errno == ELOOP ? "a symbolic link (not written through)" : strerror(errno));
        return -1;
    }
    /* the script finds sil.csv beside itself (ARG0: its own path), so
       that `gnuplot DIR/plots.gp` works from any directory */
    fprintf(g, "# gnuplot script written by nadir-sil-report: gnuplot %s/plots.gp\n"
               "# (from any directory: it reads sil.csv beside itself)\n"
               "d = ARG0; i = strlen(d)\n"
               "while (i > 0 && d[i:i] ne '/') { i = i - 1 }\n"
               "if (i > 0) { cd d[1:i] }\n"
               "set datafile separator ','\n"
               "set terminal pngcairo size 1000,600 noenhanced\n"
               "set key outside right\nset grid\nset xlabel 't (s)'\n"
               "set lmargin 12\nset rmargin 22\n", dir);
    /* each figure: the first 300 s (the acquisition transient) on a linear
       scale, then the whole run on a logarithmic one (magnitudes), where
       the steady state, orders of magnitude smaller, can be seen */
    fputs("set output 'pointing.png'\n"
          "set multiplot layout 2,1 title 'Pointing error: angle between the Body and LVLH axes'\n"
          "set title 'first 300 s'\nset ylabel 'deg'\nset xrange [0:300]\n"
          "plot 'sil.csv' using 1:3 with lines title 'error'\n"
          "set title 'whole run'\nset xrange [*:*]\nset logscale y\n"
          "plot 'sil.csv' using 1:3 with lines title 'error'\nunset logscale y\n"
          "unset multiplot\n", g);
    fputs("set output 'rates.png'\n"
          "set multiplot layout 2,1 title 'Body rate relative to LVLH (LVLH axes)'\n"
          "set title 'first 300 s'\nset ylabel 'rad/s'\nset xrange [0:300]\n"
          "plot 'sil.csv' using 1:8 with lines title 'x', '' using 1:9 with lines title 'y', "
          "'' using 1:10 with lines title 'z'\n"
          "set title 'whole run, magnitude'\nset xrange [*:*]\nset logscale y\n"
          "plot 'sil.csv' using 1:(sqrt($8**2+$9**2+$10**2)+1e-15) with lines title '|w|'\n"
          "unset logscale y\nunset multiplot\n", g);
    fputs("set output 'wheels.png'\nset title 'Wheel speeds (relative to the body)'\n"
          "set ylabel 'rad/s'\nplot ", g);
    for (i = 0; i < nw; i++) {
        fprintf(g, "%s'sil.csv' using 1:%d with lines title 'wheel %d'", i ? ", " : "",
                14 + i, i + 1);
    }
    fputs("\nset output 'torques.png'\nset terminal pngcairo size 1000,900 noenhanced\n"
          "set multiplot layout 3,1 title 'Torques'\n"
          "set title 'wheel motor torques, first 300 s'\nset ylabel 'N m'\n"
          "set xrange [0:300]\nplot ", g);
    for (i = 0; i < nw; i++) {
        fprintf(g, "%s'sil.csv' using 1:%d with lines title 'wheel %d'", i ? ", " : "",
                14 + nw + i, i + 1);
    }
    /* after the transient the motor torques hold friction and the slow
       environmental torques: a linear scale of their own shows them */
    fputs("\nstats 'sil.csv' using 1 nooutput\n"
          "set title (STATS_max > 600 ? 'wheel motor torques after the first 300 s' "
          ": 'wheel motor torques, whole run')\n"
          "set xrange [(STATS_max > 600 ? 300 : 0):*]\nplot ", g);
    for (i = 0; i < nw; i++) {
        fprintf(g, "%s'sil.csv' using 1:%d with lines title 'wheel %d'", i ? ", " : "",
                14 + nw + i, i + 1);
    }
    fputs("\nset xrange [*:*]\nset logscale y", g);
    {
        int c = 14 + 3 * nw;   /* first environmental torque column */
        fprintf(g, "\nset title 'environmental torques, magnitude'\n"
                   "plot 'sil.csv' using 1:(sqrt($%d**2+$%d**2+$%d**2)) with lines title "
                   "'gravity gradient', '' using 1:(sqrt($%d**2+$%d**2+$%d**2)) with lines "
                   "title 'aerodynamic', '' using 1:(sqrt($%d**2+$%d**2+$%d**2)+1e-12) with "
                   "lines title 'radiation'\nunset logscale y\nunset multiplot\n",
                c, c + 1, c + 2, c + 3, c + 4, c + 5, c + 6, c + 7, c + 8);
    }
    if (fclose(g) != 0) {
        return -1;
    }
    return 0;
}

int report_make(const char *log_path, const char *dir, double settle_band_rad,
                FILE *out, FILE *err)
{
    char path[4200], cmd[8600];
    FILE *csv, *sum;
    report_t r;
    int n, rc = 0, st;

    n = snprintf(path, sizeof path, "%s/sil.csv", dir);
    if (n < 0 || (size_t)n >= sizeof path || (csv = open_out(path)) == NULL) {
        fprintf(err, "cannot write %s/sil.csv: %s\n", dir,
                errno == EINVAL ? "not a regular file"
                : errno == ELOOP ? "a symbolic link (not written through)" : strerror(errno));
        return -1;
    }
    memset(&r, 0, sizeof r);
    r.settle_band_rad = settle_band_rad;
    if (report_scan(log_path, csv, &r, err) != 0) {
        fclose(csv);
        return -1;
    }
    if (fclose(csv) != 0) {
        fprintf(err, "error writing %s\n", path);
        return -1;
    }
    report_print(&r, out);
    n = snprintf(path, sizeof path, "%s/summary.txt", dir);
    if (n < 0 || (size_t)n >= sizeof path || (sum = open_out(path)) == NULL) {
        fprintf(err, "cannot write %s/summary.txt: %s\n", dir,
                errno == EINVAL ? "not a regular file"
                : errno == ELOOP ? "a symbolic link (not written through)" : strerror(errno));
        return 1;
    }
    report_print(&r, sum);
    if (fclose(sum) != 0) {
        fprintf(err, "error writing %s\n", path);
        return 1;
    }
    if (r.n.undecoded != 0) {
        rc = 1;
    }
    if (r.n.state == 0 || write_plots(dir, r.n_wheels, err) != 0) {
        return 1;
    }
    {
        static const char *const png[] = {"pointing.png", "rates.png", "wheels.png",
                                          "torques.png"};
        struct stat pst;
        size_t k;
        for (k = 0; k < sizeof png / sizeof png[0]; k++) {
            n = snprintf(path, sizeof path, "%s/%s", dir, png[k]);
            if (n > 0 && (size_t)n < sizeof path && lstat(path, &pst) == 0 &&
                !S_ISREG(pst.st_mode)) {
                fprintf(err, "%s exists and is not a regular file: no plots written\n", path);
                return 1;
            }
        }
    }
    n = snprintf(cmd, sizeof cmd, "command -v gnuplot >/dev/null 2>&1 && gnuplot '%s/plots.gp'",
                 dir);
    if (n < 0 || (size_t)n >= sizeof cmd || strchr(dir, '\'') != NULL) {
        return 1;
    }
    st = system(cmd);
    if (st != 0 || !WIFEXITED(st)) {
        fprintf(err, "gnuplot did not run (plots.gp is in %s)\n", dir);
        return 1;
    }
    fprintf(out, "plots: %s/pointing.png rates.png wheels.png torques.png\n", dir);
    return rc;
}
