/*
 * wheel_model.c - in-process reaction-wheel model (wheel_model.h).
 */
#include "wheel_model.h"

#include <errno.h>
#include <math.h>
#include <string.h>

int nadir_wheel_model_init(nadir_wheel_model_t *m, const nadir_sc_t *sc)
{
    size_t i;
    if (m == NULL || sc == NULL || sc->n_wheels == 0
        || sc->n_wheels > NADIR_MAX_WHEELS) {
        return -EINVAL;
    }
    memset(m, 0, sizeof *m);
    m->n = sc->n_wheels;
    for (i = 0; i < m->n; i++) {
        m->wheel[i] = sc->wheels[i];
        m->sp[i].mode = NADIR_WHEEL_MODE_IDLE;
        m->sp[i].setpoint = 0.0;
    }
    return 0;
}

int nadir_wheel_model_set_speeds(nadir_wheel_model_t *m,
                                 const double speed_rad_s[])
{
    size_t i;
    if (m == NULL || speed_rad_s == NULL) {
        return -EINVAL;
    }
    for (i = 0; i < m->n; i++) {
        if (!isfinite(speed_rad_s[i])) {
            return -EINVAL;
        }
    }
    for (i = 0; i < m->n; i++) {
        m->speed_rad_s[i] = speed_rad_s[i];
    }
    return 0;
}

static int model_command(void *ctx, const nadir_wheel_cmd_t *cmd, uint64_t now_ns)
{
    nadir_wheel_model_t *m = ctx;
    size_t i;
    if (m == NULL || cmd == NULL || cmd->n != m->n || !(cmd->timeout_s > 0.0)
        || !isfinite(cmd->timeout_s)) {
        return -EINVAL;
    }
    for (i = 0; i < m->n; i++) {
        if (!isfinite(cmd->sp[i].setpoint)
            || (cmd->sp[i].mode != NADIR_WHEEL_MODE_IDLE
                && cmd->sp[i].mode != NADIR_WHEEL_MODE_SPEED
                && cmd->sp[i].mode != NADIR_WHEEL_MODE_TORQUE
                && cmd->sp[i].mode != NADIR_WHEEL_MODE_BRAKE)) {
            return -EINVAL;
        }
    }
    for (i = 0; i < m->n; i++) {
        m->sp[i] = cmd->sp[i];
    }
    m->seq = cmd->seq;
    m->timeout_s = cmd->timeout_s;
    m->t_cmd_ns = now_ns;
    m->have_cmd = 1;
    m->n_commands++;
    return 0;
}

static int model_poll(void *ctx, uint64_t now_ns, nadir_wheel_status_t st[],
                      size_t n)
{
    nadir_wheel_model_t *m = ctx;
    size_t i;
    int timed_out;
    if (m == NULL || st == NULL || n > m->n) {
        return -EINVAL;
    }
    /* The command holds for timeout_s after it arrived (a clock that went
     * backwards counts as age 0). */
    timed_out = m->have_cmd
        && now_ns > m->t_cmd_ns
        && (double)(now_ns - m->t_cmd_ns) * 1e-9 > m->timeout_s;
    for (i = 0; i < n; i++) {
        const nadir_wheel_t *w = &m->wheel[i];
        double om = m->speed_rad_s[i], tau = 0.0;
        nadir_wheel_mode_t mode = timed_out ? NADIR_WHEEL_MODE_IDLE : m->sp[i].mode;
        switch (mode) {
        case NADIR_WHEEL_MODE_TORQUE:
            tau = m->sp[i].setpoint;
            break;
        case NADIR_WHEEL_MODE_SPEED:
            tau = w->inertia_kg_m2 * NADIR_WHEEL_MODEL_K_SPEED_1_S
                * (m->sp[i].setpoint - om);
            break;
        case NADIR_WHEEL_MODE_BRAKE:
            tau = -w->inertia_kg_m2 * NADIR_WHEEL_MODEL_K_SPEED_1_S * om;
            break;
        case NADIR_WHEEL_MODE_IDLE:
        default:
            tau = 0.0;
            break;
        }
        tau = nadir_wheel_clamp(tau, w->max_torque_N_m);
        memset(&st[i], 0, sizeof st[i]);
        st[i].state = NADIR_WHEEL_STATE_OP;
        st[i].faults = 0;
        if (timed_out) {
            st[i].faults |= NADIR_WHEEL_FAULT_CMD_TIMEOUT;
        }
        if (fabs(om) > w->max_speed_rad_s) {
            st[i].faults |= NADIR_WHEEL_FAULT_OVERSPEED;
        }
        st[i].speed_rad_s = om;
        st[i].torque_N_m = tau;
        st[i].current_A = tau / NADIR_WHEEL_MODEL_KT_N_M_A;
        st[i].temp_C = NADIR_WHEEL_MODEL_TEMP_C;
        st[i].bus_V = NADIR_WHEEL_MODEL_BUS_V;
        st[i].echo_seq = m->seq;
        st[i].t_status_ns = now_ns == 0 ? 1 : now_ns;
    }
    return 0;
}

nadir_wheel_if_t nadir_wheel_model_if(nadir_wheel_model_t *m)
{
    nadir_wheel_if_t w;
    w.ctx = m;
    w.command = model_command;
    w.poll = model_poll;
    return w;
}
