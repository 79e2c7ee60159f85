/*
 * soak.c - the closed loop for days: the full coupled model (EGM2008 8x8,
 * Sun and Moon, drag, radiation pressure, every torque, four wheels, six
 * surfaces, environment from the models) stepped at 10 Hz under the
 * nadir-pointing controller of bench/scene.h, with the invariants checked
 * at every step.
 *
 *   soak [--days D] [--progress]      (make soak: 30 days; make test: 1)
 *
 * Invariants, every step:
 *  - the step returns NADIR_OK or NADIR_LIMITED, and NADIR_LIMITED exactly
 *    when a limit flag is raised (no limit silently hit, none reported
 *    without one); the scene is built to reach no limit, so any limit
 *    reached is a failure, with the step and the flags printed;
 *  - every number of the ICRF state and the wheels is finite;
 *  - the quaternion is a unit quaternion to 1e-12 (w >= 0);
 *  - the epoch is exactly t0 + k * 0.1 s (integer nanoseconds of TT);
 *  - momentum budget: no wheel above SOAK_WHEEL_BUDGET of its capacity
 *    J * max_speed, and the wheels' total momentum within the same
 *    fraction of one wheel's capacity times the number of wheels;
 *  - the orbit stays a LEO: 300 km < altitude < 700 km;
 * and after the first orbit (settling) the pointing error stays below
 * SOAK_POINTING_RAD.  Prints the extremes and "N passed, N failed" (one
 * check per invariant).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "scene.h"

#define DT_S 0.1
#define DT_NS INT64_C(100000000)
#define STEPS_PER_DAY 864000L
/** Largest fraction of a wheel's momentum capacity the loop may use. */
#define SOAK_WHEEL_BUDGET 0.5
/** Pointing error allowed after settling, rad (about 0.6 deg). */
#define SOAK_POINTING_RAD 0.01
/** Settling time before the pointing check, steps (one orbit ~ 94.5 min). */
#define SOAK_SETTLE_STEPS 60000L
#define SOAK_QNORM_TOL 1e-12
#define SOAK_ALT_MIN_M 300e3
#define SOAK_ALT_MAX_M 700e3
#define EARTH_RADIUS_M 6378137.0
#define MAX_REPORTS 5

enum { I_STATUS, I_LIMIT, I_FINITE, I_QNORM, I_EPOCH, I_WHEEL, I_TOTAL, I_ALT, I_POINT, I_RESTART, I_N };
static const char *const inv_names[I_N] = {
    "every step returns OK or LIMITED",
    "no limit reached (and LIMITED exactly when a limit flag is raised)",
    "state and wheels finite",
    "unit quaternion to 1e-12",
    "epoch exact to the nanosecond",
    "each wheel within its momentum budget",
    "total wheel momentum within budget",
    "altitude within 300..700 km",
    "pointing error below 0.01 rad after the first orbit",
    "no orbit-integrator restart after nadir_prop_start"};

static long failures[I_N];

static void report(int inv, long k, const char *fmt, double a, double b)
{
    if (failures[inv]++ < MAX_REPORTS) {
        printf("FAIL step %ld: %s: ", k, inv_names[inv]);
        printf(fmt, a, b);
        printf("\n");
    }
}

static int finite_state(const nadir_state_t *s, size_t nw)
{
    const nadir_pos_t *ps = &s->pos[NADIR_FRAME_ICRF];
    const nadir_att_t *as = &s->att[NADIR_FRAME_ICRF];
    size_t i;
    for (i = 0; i < 3; i++) {
        if (!isfinite(ps->r_m[i]) || !isfinite(ps->v_m_s[i]) || !isfinite(ps->a_m_s2[i])
            || !isfinite(as->w_rad_s[i]) || !isfinite(as->wdot_rad_s2[i])) {
            return 0;
        }
    }
    for (i = 0; i < 4; i++) {
        if (!isfinite(as->q_frame_body[i])) {
            return 0;
        }
    }
    for (i = 0; i < nw; i++) {
        if (!isfinite(s->wheel_speed_rad_s[i]) || !isfinite(s->wheel_h_N_m_s[i])
            || !isfinite(s->wheel_torque_N_m[i])) {
            return 0;
        }
    }
    return 1;
}

int main(int argc, char **argv)
{
    static nadir_prop_t p;
    static nadir_state_t s;
    nadir_sc_t sc;
    nadir_prop_cfg_t cfg;
    nadir_cmd_t cmd;
    nadir_time_t t0;
    scene_opt_t o;
    double days = 30.0, r[3], v[3], q[4], w[3], ws[NADIR_MAX_WHEELS] = {0};
    double max_wheel = 0.0, max_total = 0.0, max_point = 0.0, max_qerr = 0.0;
    double alt_min = 1e30, alt_max = -1e30, cap, wall0, wall;
    long k, n, limited = 0;
    int progress = 0, i, npass = 0, nfail = 0;
    struct timespec ts;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--days") == 0 && i + 1 < argc) {
            days = atof(argv[++i]);
        } else if (strcmp(argv[i], "--progress") == 0) {
            progress = 1;
        } else {
            fprintf(stderr, "usage: soak [--days D] [--progress]\n");
            return 2;
        }
    }
    if (!(days > 0.0 && days <= 3650.0)) {
        fprintf(stderr, "soak: --days must be in (0, 3650]\n");
        return 2;
    }
    n = (long)(days * (double)STEPS_PER_DAY + 0.5);
    memset(&o, 0, sizeof o);
    o.gravity = NADIR_GRAVITY_FIELD;
    o.degree = 8;
    o.third_bodies = 1;
    o.drag = 1;
    o.srp = 1;
    o.torques = NADIR_TORQUE_ALL;
    o.n_wheels = 4;
    o.n_surfaces = 6;
    scene_sc(&o, &sc);
    scene_cfg(&o, &cfg);
    scene_initial(r, v, q, w);
    if (nadir_prop_init(&p, &sc, &cfg) != NADIR_OK
        || nadir_time_from_mjd_utc(SCENE_MJD_UTC, &t0, NULL) != NADIR_OK
        || nadir_state_init(&s, &p, t0, r, v, q, w, ws) != NADIR_OK
        || nadir_prop_start(&p, &s, DT_S) != NADIR_OK) {
        printf("FAIL the soak scene does not initialise\n0 passed, 1 failed\n");
        return 1;
    }
    cap = SCENE_WHEEL_J * SCENE_WHEEL_SPEED;
    printf("soak: %.3g days, %ld steps of %.1f s, full coupled model, wheel capacity %.3g N m s\n",
           days, n, DT_S, cap);
    fflush(stdout);
    clock_gettime(CLOCK_MONOTONIC, &ts);
    wall0 = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
    for (k = 0; k < n; k++) {
        nadir_status_t st;
        double pe, hw[3] = {0.0, 0.0, 0.0}, qn, alt, hn;
        size_t j;
        pe = scene_control(&p, &s, &cmd);
        if (k >= SOAK_SETTLE_STEPS) {
            if (pe > max_point) {
                max_point = pe;
            }
            if (!(pe >= 0.0 && pe < SOAK_POINTING_RAD)) {
                report(I_POINT, k, "%.3g rad%.0s", pe, 0.0);
            }
        }
        st = nadir_prop_step(&p, &s, NULL, &cmd, DT_S);
        if (st < 0) {
            report(I_STATUS, k, "status %.0f%.0s", (double)st, 0.0);
            break;
        }
        if ((st == NADIR_LIMITED) != ((s.flags & NADIR_FLAGS_LIMITS) != 0)) {
            report(I_LIMIT, k, "status %.0f with flags 0x%.0f (mismatch)", (double)st,
                   (double)s.flags);
        } else if (st == NADIR_LIMITED) {
            limited++;
            report(I_LIMIT, k, "flags 0x%04.0f%.0s", (double)(s.flags & NADIR_FLAGS_LIMITS), 0.0);
        }
        if ((s.flags & NADIR_FLAG_ORBIT_START) != 0) {
            report(I_RESTART, k, "flags 0x%04.0f%.0s", (double)s.flags, 0.0);
        }
        if (!finite_state(&s, p.sc.n_wheels)) {
            report(I_FINITE, k, "a non-finite number%.0s%.0s", 0.0, 0.0);
            break;
        }
        qn = fabs(nadir_quat_norm(s.att[NADIR_FRAME_ICRF].q_frame_body) - 1.0);
        if (qn > max_qerr) {
            max_qerr = qn;
        }
        if (qn > SOAK_QNORM_TOL || s.att[NADIR_FRAME_ICRF].q_frame_body[3] < 0.0) {
            report(I_QNORM, k, "|q| - 1 = %.3g, w = %.3g", qn, s.att[NADIR_FRAME_ICRF].q_frame_body[3]);
        }
        if (s.t.tt_ns != t0.tt_ns + (int64_t)(k + 1) * DT_NS) {
            report(I_EPOCH, k, "off by %.0f ns%.0s", (double)(s.t.tt_ns - t0.tt_ns
                                                               - (int64_t)(k + 1) * DT_NS), 0.0);
        }
        for (j = 0; j < p.sc.n_wheels; j++) {
            double h = fabs(s.wheel_h_N_m_s[j]);
            if (h > max_wheel) {
                max_wheel = h;
            }
            if (h > SOAK_WHEEL_BUDGET * cap) {
                report(I_WHEEL, k, "wheel momentum %.3g N m s of a budget %.3g", h,
                       SOAK_WHEEL_BUDGET * cap);
            }
            nadir_vec3_axpy(hw, s.wheel_h_N_m_s[j], p.sc.wheels[j].axis_body, hw);
        }
        hn = nadir_vec3_norm(hw);
        if (hn > max_total) {
            max_total = hn;
        }
        if (hn > SOAK_WHEEL_BUDGET * cap * (double)p.sc.n_wheels) {
            report(I_TOTAL, k, "total %.3g N m s of a budget %.3g", hn,
                   SOAK_WHEEL_BUDGET * cap * (double)p.sc.n_wheels);
        }
        alt = nadir_vec3_norm(s.pos[NADIR_FRAME_ICRF].r_m) - EARTH_RADIUS_M;
        if (alt < alt_min) {
            alt_min = alt;
        }
        if (alt > alt_max) {
            alt_max = alt;
        }
        if (!(alt > SOAK_ALT_MIN_M && alt < SOAK_ALT_MAX_M)) {
            report(I_ALT, k, "altitude %.0f m%.0s", alt, 0.0);
            break;
        }
        if (progress && (k + 1) % STEPS_PER_DAY == 0) {
            clock_gettime(CLOCK_MONOTONIC, &ts);
            wall = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - wall0;
            printf("day %ld: wheel %.3g, total %.3g N m s, pointing %.3g rad, alt %.0f..%.0f m,"
                   " %.1f s\n", (k + 1) / STEPS_PER_DAY, max_wheel, max_total, max_point,
                   alt_min, alt_max, wall);
            fflush(stdout);
        }
    }
    clock_gettime(CLOCK_MONOTONIC, &ts);
    wall = (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec - wall0;
    printf("soak: %ld of %ld steps in %.1f s (%.2f us per step with the controller)\n", k, n,
           wall, 1e6 * wall / (double)(k > 0 ? k : 1));
    printf("soak: largest wheel momentum %.3g N m s (%.1f %% of capacity), total %.3g N m s\n",
           max_wheel, 100.0 * max_wheel / cap, max_total);
    printf("soak: pointing error after settling <= %.3g rad; | |q| - 1 | <= %.2g;"
           " altitude %.0f..%.0f m; limits reached %ld\n",
           max_point, max_qerr, alt_min, alt_max, limited);
    if (k < n) {
        failures[I_STATUS] += (failures[I_STATUS] == 0 && failures[I_FINITE] == 0
                               && failures[I_ALT] == 0);
    }
    for (i = 0; i < I_N; i++) {
        if (failures[i] == 0) {
            npass++;
            printf("ok   %s\n", inv_names[i]);
        } else {
            nfail++;
            printf("FAIL %s: %ld steps\n", inv_names[i], failures[i]);
        }
    }
    printf("%d passed, %d failed\n", npass, nfail);
    return nfail == 0 ? 0 : 1;
}
