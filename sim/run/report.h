/*
 * report.h - what a software-in-the-loop run leaves behind, made from its
 * LCM log: every message decoded with the generated types (by fingerprint,
 * whatever its channel), a CSV of the states, a summary, and the gnuplot
 * script of the plots (run when gnuplot is installed).
 */
#ifndef NADIR_SIM_REPORT_H
#define NADIR_SIM_REPORT_H

#include <stdint.h>
#include <stdio.h>

/** Message counts of a log. */
typedef struct {
    int64_t events;        /**< events in the log */
    int64_t state, command, report, event;   /**< decoded, by type */
    int64_t undecoded;     /**< matched no type, or decoded to another size */
    int truncated;         /**< the log ended inside an event */
} report_counts_t;

/** Figures of a run. */
typedef struct {
    report_counts_t n;
    double t_end_s;
    double period_s;               /**< orbital period from the first state */
    double err0_rad;               /**< pointing error of the first state */
    double settle_band_rad;
    double settle_s;               /**< -1: never settled */
    double steady_from_s;          /**< start of the window of the next two */
    double steady_rms_rad, steady_max_rad;
    double rate_max_rad_s;         /**< largest |w| relative to LVLH after settling */
    double wheel_min_rad_s, wheel_max_rad_s;
    double torque_max_N_m;         /**< largest |wheel motor torque| */
    double cpu_step_mean_s, cpu_step_max_s;
    double lat_p50_s, lat_p99_s, lat_max_s;
    int64_t log_t0_us, log_t1_us;  /**< wall clock of the log's first, last event */
    int64_t n_lat, n_rejected, n_watchdog, n_limit_events, steps;
    int n_wheels;
} report_t;

/**
 * Decode every message of an LCM log with the generated types.  When csv
 * is not NULL, write one row per state.  Fills r (settle_band_rad must be
 * set by the caller).  Returns 0, or -1 when the log cannot be read (msg
 * on err).
 */
int report_scan(const char *log_path, FILE *csv, report_t *r, FILE *err);

/**
 * Everything: DIR/sil.csv, DIR/summary.txt, DIR/plots.gp and, when gnuplot
 * runs, DIR/pointing.png, rates.png, wheels.png, torques.png; the summary
 * also goes to out.  Returns 0, 1 (made, but a message failed to decode or
 * gnuplot failed), -1 (nothing could be made).
 */
int report_make(const char *log_path, const char *dir, double settle_band_rad,
                FILE *out, FILE *err);

/** Print the summary of r. */
void report_print(const report_t *r, FILE *out);

#endif /* NADIR_SIM_REPORT_H */
