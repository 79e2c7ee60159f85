/*
 * ctrl.c - example nadir-pointing controller (ctrl.h).
 */
#include "ctrl.h"

#include <sodium.h>

#include <math.h>
#include <string.h>

#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"
#include "nadir_wheel_command_t.h"

/* Inverse of a symmetric 3x3 matrix by cofactors; -1 when singular
 * (determinant below 1e-12 of the cube of its largest element). */
static int inv3(double m[3][3], double out[3][3])
{
    double c[3][3], det, big = 0.0;
    size_t i, j;
    c[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    c[0][1] = m[0][2] * m[2][1] - m[0][1] * m[2][2];
    c[0][2] = m[0][1] * m[1][2] - m[0][2] * m[1][1];
    c[1][0] = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    c[1][1] = m[0][0] * m[2][2] - m[0][2] * m[2][0];
    c[1][2] = m[0][2] * m[1][0] - m[0][0] * m[1][2];
    c[2][0] = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    c[2][1] = m[0][1] * m[2][0] - m[0][0] * m[2][1];
    c[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    det = m[0][0] * c[0][0] + m[0][1] * c[1][0] + m[0][2] * c[2][0];
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            if (fabs(m[i][j]) > big) {
                big = fabs(m[i][j]);
            }
        }
    }
    if (!(fabs(det) > 1e-12 * big * big * big)) {
        return -1;
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            out[i][j] = c[i][j] / det;
        }
    }
    return 0;
}

int ctrl_law_init(ctrl_law_t *c, const sil_cfg_t *cfg, FILE *err)
{
    const nadir_sc_t *sc = &cfg->scn.sc;
    double aat[3][3], aat_inv[3][3];
    double wn = cfg->ctrl_bandwidth_rad_s, z = cfg->ctrl_damping;
    size_t i, j, k;

    memset(c, 0, sizeof *c);
    if (sc->n_wheels < 3 || sc->n_wheels > NADIR_MAX_WHEELS) {
        fprintf(err, "nadir-ctrl: needs 3 to %d wheels, the scenario has %zu\n",
                NADIR_MAX_WHEELS, sc->n_wheels);
        return -1;
    }
    c->n = sc->n_wheels;
    memcpy(c->inertia_rf, sc->inertia_kg_m2, sizeof c->inertia_rf);
    memset(aat, 0, sizeof aat);
    for (k = 0; k < c->n; k++) {
        const nadir_wheel_t *w = &sc->wheels[k];
        memcpy(c->axis[k], w->axis_body, sizeof c->axis[k]);
        c->j_kg_m2[k] = w->inertia_kg_m2;
        c->max_torque_N_m[k] = w->max_torque_N_m;
        c->coulomb_N_m[k] = w->coulomb_N_m;
        c->viscous_N_m_s[k] = w->viscous_N_m_s;
        c->h_limit_N_m_s[k] = cfg->ctrl_h_limit_frac * w->inertia_kg_m2 * w->max_speed_rad_s;
        c->bias_rad_s[k] = cfg->have_ctrl_bias ? cfg->ctrl_bias_rad_s[k]
                                               : cfg->scn.wheel_speed_rad_s[k];
        for (i = 0; i < 3; i++) {
            for (j = 0; j < 3; j++) {
                aat[i][j] += w->axis_body[i] * w->axis_body[j];
                c->inertia_rf[i][j] -= w->inertia_kg_m2 * w->axis_body[i] * w->axis_body[j];
            }
        }
    }
    if (inv3(aat, aat_inv) != 0) {
        fprintf(err, "nadir-ctrl: the wheel axes do not span three dimensions\n");
        return -1;
    }
    /* A+ = A^T (A A^T)^-1: row k = a_k^T (A A^T)^-1 */
    for (k = 0; k < c->n; k++) {
        for (j = 0; j < 3; j++) {
            c->pinv[k][j] = 0.0;
            for (i = 0; i < 3; i++) {
                c->pinv[k][j] += c->axis[k][i] * aat_inv[i][j];
            }
        }
    }
    /* P = I - A+ A */
    for (k = 0; k < c->n; k++) {
        for (j = 0; j < c->n; j++) {
            double s = 0.0;
            for (i = 0; i < 3; i++) {
                s += c->pinv[k][i] * c->axis[j][i];
            }
            c->null_proj[k][j] = (k == j ? 1.0 : 0.0) - s;
        }
    }
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            c->kp[i][j] = wn * wn * sc->inertia_kg_m2[i][j];
            c->kd[i][j] = 2.0 * z * wn * sc->inertia_kg_m2[i][j];
        }
    }
    c->k_null_1_s = cfg->ctrl_null_gain_s;
    c->friction_ff = cfg->ctrl_friction_ff;
    c->timeout_s = cfg->ctrl_cmd_timeout_s;
    return 0;
}

static int finite_in(const ctrl_law_t *c, const ctrl_in_t *in)
{
    size_t i;
    for (i = 0; i < 4; i++) {
        if (!isfinite(in->q_lvlh_body[i])) {
            return 0;
        }
    }
    for (i = 0; i < 3; i++) {
        if (!isfinite(in->w_lvlh_rad_s[i]) || !isfinite(in->w_body_rad_s[i])) {
            return 0;
        }
    }
    for (i = 0; i < c->n; i++) {
        if (!isfinite(in->wheel_speed_rad_s[i]) || !isfinite(in->wheel_h_N_m_s[i])) {
            return 0;
        }
    }
    return nadir_quat_norm(in->q_lvlh_body) > 0.5;
}

void ctrl_law_step(const ctrl_law_t *c, const ctrl_in_t *in, ctrl_out_t *out)
{
    double q[4], e[3], we[3], tp[3], td[3], h[3], wxh[3], need[3], dh[NADIR_MAX_WHEELS];
    double scale = 1.0;
    double kp[3][3], kd[3][3], irf[3][3];
    size_t i, k;

    memset(out, 0, sizeof *out);
    if (!finite_in(c, in)) {
        return;
    }
    memcpy(kp, c->kp, sizeof kp);
    memcpy(kd, c->kd, sizeof kd);
    memcpy(irf, c->inertia_rf, sizeof irf);
    nadir_quat_normalize(in->q_lvlh_body, q);     /* w >= 0: the short way */
    for (i = 0; i < 3; i++) {
        e[i] = 2.0 * q[i];
    }
    out->error_rad = 2.0 * atan2(sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]), q[3]);
    nadir_quat_to_body(q, in->w_lvlh_rad_s, we);
    nadir_mat3_mul_vec(kp, e, tp);
    nadir_mat3_mul_vec(kd, we, td);
    for (i = 0; i < 3; i++) {
        out->tau_body_N_m[i] = -tp[i] - td[i];
    }
    /* H = I' w + sum h_n a_n */
    nadir_mat3_mul_vec(irf, in->w_body_rad_s, h);
    for (k = 0; k < c->n; k++) {
        nadir_vec3_axpy(h, in->wheel_h_N_m_s[k], c->axis[k], h);
    }
    nadir_vec3_cross(in->w_body_rad_s, h, wxh);
    for (i = 0; i < 3; i++) {
        need[i] = -(out->tau_body_N_m[i] + wxh[i]);
    }
    for (k = 0; k < c->n; k++) {
        dh[k] = c->j_kg_m2[k] * (in->wheel_speed_rad_s[k] - c->bias_rad_s[k]);
    }
    for (k = 0; k < c->n; k++) {
        double t = nadir_vec3_dot(c->pinv[k], need), tn = 0.0;
        size_t j;
        for (j = 0; j < c->n; j++) {
            tn += c->null_proj[k][j] * dh[j];
        }
        out->torque_N_m[k] = t - c->k_null_1_s * tn;
        if (c->friction_ff) {
            double om = in->wheel_speed_rad_s[k];
            out->torque_N_m[k] += (om > 0.0 ? c->coulomb_N_m[k] : (om < 0.0 ? -c->coulomb_N_m[k] : 0.0))
                + c->viscous_N_m_s[k] * om;
        }
    }
    /* momentum limits, then the torque limits with a common scale */
    for (k = 0; k < c->n; k++) {
        double hk = c->j_kg_m2[k] * in->wheel_speed_rad_s[k];
        if (fabs(hk) >= c->h_limit_N_m_s[k] && out->torque_N_m[k] * hk > 0.0) {
            out->torque_N_m[k] = 0.0;
            out->h_limited = 1;
        }
        if (fabs(out->torque_N_m[k]) / c->max_torque_N_m[k] > scale) {
            scale = fabs(out->torque_N_m[k]) / c->max_torque_N_m[k];
        }
    }
    if (scale > 1.0) {
        out->torque_scaled = 1;
        for (k = 0; k < c->n; k++) {
            out->torque_N_m[k] /= scale;
            /* rounding must not leave a torque a hair above its limit */
            if (fabs(out->torque_N_m[k]) > c->max_torque_N_m[k]) {
                out->torque_N_m[k] = out->torque_N_m[k] > 0.0 ? c->max_torque_N_m[k]
                                                               : -c->max_torque_N_m[k];
            }
        }
    }
}

void ctrl_new_session(ctrl_node_t *c)
{
    int64_t s = 0;
    int guard;
    for (guard = 0; guard < 64 && s == 0; guard++) {
        uint64_t u;
        randombytes_buf(&u, sizeof u);
        s = (int64_t)(u & (uint64_t)INT64_MAX);
    }
    c->session = s != 0 ? s : 1;
    c->seq = 0;
}

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    ctrl_node_t *c = user;
    nadir_fsw_state_t m;
    nadir_wheel_command_t cmd;
    ctrl_in_t in;
    ctrl_out_t out;
    size_t k;
    int len;
    (void)channel;
    memset(&m, 0, sizeof m);
    if (rbuf->data_size != (uint32_t)nadir_fsw_state_t_encoded_size(&m)
        || nadir_fsw_state_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) < 0
        || m.n_wheels < 0 || (size_t)m.n_wheels != c->law.n) {
        c->n_bad++;
        return;
    }
    c->n_states++;
    memcpy(in.q_lvlh_body, m.q_lvlh_body, sizeof in.q_lvlh_body);
    memcpy(in.w_lvlh_rad_s, m.w_lvlh_rad_s, sizeof in.w_lvlh_rad_s);
    memcpy(in.w_body_rad_s, m.w_body_rad_s, sizeof in.w_body_rad_s);
    memcpy(in.wheel_speed_rad_s, m.wheel_speed_rad_s, sizeof in.wheel_speed_rad_s);
    memcpy(in.wheel_h_N_m_s, m.wheel_h_N_m_s, sizeof in.wheel_h_N_m_s);
    ctrl_law_step(&c->law, &in, &out);

    memset(&cmd, 0, sizeof cmd);
    /* a session's seq runs 1, 2, ...; at its end (never in practice) a new
     * session starts at 1, which the flight module takes as a restart */
    if (c->seq >= INT64_MAX - 1) {
        ctrl_new_session(c);
    }
    cmd.seq = ++c->seq;
    cmd.session = c->session;
    cmd.state_seq = m.seq;
    cmd.n_wheels = (int8_t)c->law.n;
    for (k = 0; k < c->law.n; k++) {
        cmd.mode[k] = NADIR_WHEEL_COMMAND_T_MODE_TORQUE;
        cmd.setpoint[k] = out.torque_N_m[k];
    }
    cmd.timeout_s = c->law.timeout_s;
    cmd.utime = nadir_lcm_utime_now();
    if (c->bc.keys.n > 0
        && nadir_lcm_cmd_sign(&cmd, c->bc.keys.id[0], c->bc.keys.key[0]) != 0) {
        c->n_sign_errors++;
        return;
    }
    len = nadir_wheel_command_t_encode(c->buf, 0, (int)sizeof c->buf, &cmd);
    if (len > 0 && lcm_publish(c->lcm, c->bc.chan_cmd, c->buf, (unsigned int)len) == 0) {
        c->n_cmds++;
    }
}

static void on_event(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    ctrl_node_t *c = user;
    nadir_fsw_event_t e;
    (void)channel;
    if (nadir_fsw_event_t_decode(rbuf->data, 0, (int)rbuf->data_size, &e) < 0) {
        return;
    }
    if (e.kind == NADIR_FSW_EVENT_T_KIND_STOP) {
        c->stop_seen = 1;
    }
}

int ctrl_node_init(ctrl_node_t *c, const sil_cfg_t *cfg,
                   const nadir_bridge_cfg_t *bc, lcm_t *lcm, FILE *err)
{
    memset(c, 0, sizeof *c);
    if (ctrl_law_init(&c->law, cfg, err) != 0) {
        return -1;
    }
    if (bc->keys.n == 0 && !bc->insecure) {
        fprintf(err, "nadir-ctrl: no command key: give --key-file [ID:]PATH (or "
                     "--insecure to send unauthenticated commands)\n");
        return -1;
    }
    if (nadir_auth_init() != 0) {
        fprintf(err, "nadir-ctrl: libsodium failed to start\n");
        return -1;
    }
    c->bc = *bc;
    ctrl_new_session(c);
    if (lcm != NULL) {
        c->lcm = lcm;
    } else {
        c->lcm = lcm_create(bc->url);
        c->own_lcm = 1;
        if (c->lcm == NULL) {
            fprintf(err, "nadir-ctrl: cannot open LCM (URL %s)\n",
                    bc->url != NULL ? bc->url : "default");
            return -1;
        }
    }
    c->sub_state = lcm_subscribe(c->lcm, c->bc.chan_state, on_state, c);
    c->sub_event = lcm_subscribe(c->lcm, c->bc.chan_event, on_event, c);
    if (c->sub_state == NULL || c->sub_event == NULL) {
        fprintf(err, "nadir-ctrl: cannot subscribe\n");
        ctrl_node_close(c);
        return -1;
    }
    return 0;
}

void ctrl_node_close(ctrl_node_t *c)
{
    nadir_keyring_wipe(&c->bc.keys);
    if (c->lcm == NULL) {
        return;
    }
    if (c->sub_state != NULL) {
        (void)lcm_unsubscribe(c->lcm, c->sub_state);
    }
    if (c->sub_event != NULL) {
        (void)lcm_unsubscribe(c->lcm, c->sub_event);
    }
    c->sub_state = c->sub_event = NULL;
    if (c->own_lcm) {
        lcm_destroy(c->lcm);
    }
    c->lcm = NULL;
}
