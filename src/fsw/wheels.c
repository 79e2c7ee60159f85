/*
 * wheels.c - wheel backend selection and the plant's coupling to it
 * (wheels.h).
 */
#include "wheels.h"

#include <errno.h>
#include <math.h>
#include <string.h>
#include <time.h>

/* Polling period of fsw_wheels_wait_ready, ns. */
#define WAIT_POLL_NS 10000000L

static uint64_t mono_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (uint64_t)ts.tv_sec * UINT64_C(1000000000) + (uint64_t)ts.tv_nsec;
}

/* The bus runs on the wall clock: whatever time the flight loop passes,
 * the driver gets CLOCK_MONOTONIC (its timers are the wheels' timers). */
static int bus_command(void *ctx, const nadir_wheel_cmd_t *cmd, uint64_t now_ns)
{
    fsw_wheels_t *w = ctx;
    (void)now_ns;
    if (w == NULL || w->kind != FSW_WHEELS_CAN) {
        return -EINVAL;
    }
    return w->can_if.command(w->can_if.ctx, cmd, mono_ns());
}

static int bus_poll(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[], size_t n)
{
    fsw_wheels_t *w = ctx;
    (void)now_ns;
    if (w == NULL || w->kind != FSW_WHEELS_CAN) {
        return -EINVAL;
    }
    return w->can_if.poll(w->can_if.ctx, mono_ns(), st, n);
}

int fsw_wheels_open(fsw_wheels_t *w, const char *spec, const nadir_sc_t *sc)
{
    size_t i;
    int rc;
    if (w == NULL || spec == NULL || sc == NULL) {
        return -EINVAL;
    }
    memset(w, 0, sizeof *w);
    w->kind = FSW_WHEELS_NONE;
    w->can.sock.fd = -1;
    if (sc->n_wheels == 0 || sc->n_wheels > NADIR_MAX_WHEELS) {
        return -EINVAL;
    }
    w->n = sc->n_wheels;
    for (i = 0; i < w->n; i++) {
        w->wheel[i] = sc->wheels[i];
    }
    if (strcmp(spec, "model") == 0) {
        rc = nadir_wheel_model_init(&w->model, sc);
        if (rc != 0) {
            return rc;
        }
        w->wif = nadir_wheel_model_if(&w->model);
        w->kind = FSW_WHEELS_MODEL;
        return 0;
    }
    if (strncmp(spec, "can:", 4) == 0 && spec[4] != '\0') {
        /* the driver checks every status against the scenario's wheels
         * (speed limit, torque limit, inertia); current, voltage and
         * temperature ranges are not in the scenario: the driver's
         * defaults (rw_master.h) */
        nadir_rw_master_cfg_t cfg;
        nadir_rw_master_cfg_default(&cfg);
        for (i = 0; i < w->n; i++) {
            cfg.sheet[i].max_speed_rad_s = sc->wheels[i].max_speed_rad_s;
            cfg.sheet[i].max_torque_N_m = sc->wheels[i].max_torque_N_m;
            cfg.sheet[i].inertia_kg_m2 = sc->wheels[i].inertia_kg_m2;
        }
        rc = nadir_can_wheels_open_cfg(&w->can, spec + 4, w->n, &cfg, &w->can_if);
        if (rc != 0) {
            w->can.sock.fd = -1;
            return rc;
        }
        w->t0_mono_ns = mono_ns();
        w->wif.ctx = w;
        w->wif.command = bus_command;
        w->wif.poll = bus_poll;
        w->kind = FSW_WHEELS_CAN;
        return 0;
    }
    return -EINVAL;
}

void fsw_wheels_close(fsw_wheels_t *w)
{
    if (w != NULL && w->kind == FSW_WHEELS_CAN) {
        nadir_can_wheels_close(&w->can);
    }
}

int fsw_wheels_realtime(const fsw_wheels_t *w)
{
    return w != NULL && w->kind == FSW_WHEELS_CAN;
}

void fsw_wheels_plant_sc(const fsw_wheels_t *w, const nadir_sc_t *sc,
                         nadir_sc_t *out)
{
    size_t i;
    if (out != sc) {
        *out = *sc;
    }
    if (w != NULL && w->kind == FSW_WHEELS_CAN) {
        for (i = 0; i < out->n_wheels && i < NADIR_MAX_WHEELS; i++) {
            out->wheels[i].coulomb_N_m = 0.0;
            out->wheels[i].viscous_N_m_s = 0.0;
        }
    }
}

int fsw_wheels_plant_speeds(fsw_wheels_t *w, const double speed_rad_s[])
{
    if (w == NULL) {
        return -EINVAL;
    }
    if (w->kind == FSW_WHEELS_MODEL) {
        return nadir_wheel_model_set_speeds(&w->model, speed_rad_s);
    }
    return 0;
}

/* The scenario's friction model (src/core/prop.c, sim/rw_emu/rw_node.h). */
static double friction(const nadir_wheel_t *wh, double om)
{
    double sgn = om > 0.0 ? 1.0 : (om < 0.0 ? -1.0 : 0.0);
    return wh->coulomb_N_m * sgn + wh->viscous_N_m_s * om;
}

int fsw_wheels_plant_torques(fsw_wheels_t *w, const nadir_wheel_status_t st[],
                             size_t n, const double plant_speed_rad_s[],
                             double dt_s, double tau_N_m[])
{
    fsw_wheels_bus_stats_t *b;
    size_t i;
    if (w == NULL || st == NULL || plant_speed_rad_s == NULL || tau_N_m == NULL
        || n != w->n || !(dt_s > 0.0) || !isfinite(dt_s)) {
        return -EINVAL;
    }
    if (w->kind != FSW_WHEELS_CAN) {
        for (i = 0; i < n; i++) {
            tau_N_m[i] = st[i].torque_N_m;
        }
        return 0;
    }
    b = &w->bus;
    b->n_steps++;
    for (i = 0; i < n; i++) {               /* bound: NADIR_MAX_WHEELS */
        const nadir_wheel_t *wh = &w->wheel[i];
        double j = wh->inertia_kg_m2, om = st[i].speed_rad_s, tau;
        int fresh = st[i].state == NADIR_WHEEL_STATE_OP && st[i].t_status_ns != 0
                    && st[i].t_status_ns != w->t_seen_ns[i] && isfinite(om);
        if (w->prev_fresh[i]) {
            /* the plant's rotor and the bus's at the start of the step */
            double r = plant_speed_rad_s[i] - w->om_prev[i];
            b->n_speed++;
            b->speed_sq_sum += r * r;
            if (fabs(r) > b->speed_max) {
                b->speed_max = fabs(r);
            }
            b->speed_last[i] = r;
        }
        if (!fresh) {
            /* nothing new from this wheel: assume it coasts */
            tau = -friction(wh, plant_speed_rad_s[i]);
            b->n_coast++;
            w->prev_fresh[i] = 0;
        } else {
            double p;
            w->t_seen_ns[i] = st[i].t_status_ns;
            b->n_fresh++;
            if (!w->have[i]) {
                /* no origin yet (the wheel was not up at the start) */
                w->have[i] = 1;
                w->om0[i] = w->om_prev[i] = om;
                w->impulse_plant[i] = 0.0;
            }
            if (w->prev_fresh[i]) {
                /* the wheel's own figure: motor torque minus friction, against
                 * the net torque from its speeds */
                double d = (st[i].torque_N_m - friction(wh, om))
                           - j * (om - w->om_prev[i]) / dt_s;
                b->n_torque++;
                b->torque_sum += d;
                b->torque_sq_sum += d * d;
                if (fabs(d) > b->torque_max) {
                    b->torque_max = fabs(d);
                }
            }
            /* what the plant missed up to the last status (a coast guess,
             * a clamped step): returned now */
            p = fabs(j * (w->om_prev[i] - w->om0[i]) - w->impulse_plant[i]) / j;
            if (p > b->impulse_max) {
                b->impulse_max = p;
            }
            p = j * (om - w->om0[i]);
            tau = (p - w->impulse_plant[i]) / dt_s;
            w->om_prev[i] = om;
            w->prev_fresh[i] = 1;
        }
        if (fabs(tau) > wh->max_torque_N_m) {
            b->n_clamped++;
        }
        tau = nadir_wheel_clamp(tau, wh->max_torque_N_m);
        tau_N_m[i] = tau;
        if (w->have[i]) {
            w->impulse_plant[i] += tau * dt_s;
        }
    }
    return 0;
}

int fsw_wheels_wait_ready(fsw_wheels_t *w, double wait_s,
                          nadir_wheel_status_t st[], size_t n)
{
    uint64_t t_end;
    long k, k_max;
    size_t i;
    int rc, ready = 0;
    if (w == NULL || st == NULL || n != w->n || !(wait_s >= 0.0) || wait_s > 3600.0) {
        return -EINVAL;
    }
    if (w->kind != FSW_WHEELS_CAN) {
        return w->wif.poll(w->wif.ctx, 0, st, n) == 0 ? (int)n : -EINVAL;
    }
    t_end = mono_ns() + (uint64_t)(wait_s * 1e9);
    k_max = (long)(wait_s * 1e9 / (double)WAIT_POLL_NS) + 1;
    for (k = 0; k <= k_max; k++) {          /* bound: wait_s / 10 ms */
        struct timespec d;
        rc = bus_poll(w, 0, st, n);
        if (rc != 0) {
            return rc;
        }
        ready = 0;
        for (i = 0; i < n; i++) {
            if (st[i].state == NADIR_WHEEL_STATE_OP && st[i].t_status_ns != 0) {
                ready++;
            }
        }
        if ((size_t)ready == n || mono_ns() >= t_end) {
            break;
        }
        d.tv_sec = 0;
        d.tv_nsec = WAIT_POLL_NS;
        nanosleep(&d, NULL);
    }
    /* the origin of the momentum the plant takes from the bus */
    for (i = 0; i < n; i++) {
        if (st[i].state == NADIR_WHEEL_STATE_OP && st[i].t_status_ns != 0
            && isfinite(st[i].speed_rad_s)) {
            w->have[i] = 1;
            w->prev_fresh[i] = 1;
            w->om0[i] = w->om_prev[i] = st[i].speed_rad_s;
            w->impulse_plant[i] = 0.0;
            w->t_seen_ns[i] = st[i].t_status_ns;
        }
    }
    return ready;
}

size_t fsw_wheels_events(fsw_wheels_t *w, nadir_rw_event_t ev[], size_t max)
{
    if (w == NULL || w->kind != FSW_WHEELS_CAN) {
        return 0;
    }
    return nadir_can_wheels_events(&w->can, ev, max);
}
