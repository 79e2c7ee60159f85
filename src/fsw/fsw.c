/*
 * fsw.c - the flight module (fsw.h).
 */
#include "fsw.h"
#include "adapter_errno.h"
#include "host_clock.h"

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "nadir_fsw_event_t.h"
#include "nadir_fsw_state_t.h"

void fsw_opts_default(fsw_opts_t *o)
{
    memset(o, 0, sizeof *o);
    o->wheels = "model";
    o->log_path = NULL;
    o->lockstep_wait_ms = 2000;
    o->wheels_wait_s = 5.0;
}

/* Steps between two events of a rate, at least 1. */
static long every(double hz, double dt_s)
{
    double n = floor(1.0 / (hz * dt_s) + 0.5);
    return n < 1.0 ? 1 : (long)n;
}

/* Bus wheels: wait for them, then start the plant's rotors at the speeds
 * the wheels report (the rotors are where they are, not where the
 * scenario put them).  A wheel that does not come up keeps the scenario's
 * speed; the run goes on (the flight software runs with failed wheels). */
static int adopt_bus_speeds(fsw_t *f, FILE *err)
{
    nadir_wheel_status_t st[NADIR_MAX_WHEELS];
    double sp[NADIR_MAX_WHEELS], r[3], v[3], q[4], wb[3];
    size_t i, n = f->prop.sc.n_wheels;
    int ready;
    nadir_status_t rs;
    ready = fsw_wheels_wait_ready(&f->wheels, f->opt.wheels_wait_s, st, n);
    if (ready < 0) {
        fprintf(err, "nadir-fsw: wheels '%s': %s\n", f->opt.wheels, strerror(-ready));
        return ready;
    }
    for (i = 0; i < n; i++) {
        int up = st[i].state == NADIR_WHEEL_STATE_OP && st[i].t_status_ns != 0;
        sp[i] = up ? st[i].speed_rad_s : f->s.wheel_speed_rad_s[i];
        fprintf(err, "nadir-fsw: wheel %zu: %s, speed %.4f rad/s (scenario %.4f)\n",
                i + 1, up ? "operational" : "NOT operational", sp[i],
                f->s.wheel_speed_rad_s[i]);
    }
    if ((size_t)ready < n) {
        fprintf(err, "nadir-fsw: %d of %zu wheels operational after %.1f s; going on\n",
                ready, n, f->opt.wheels_wait_s);
    }
    /* copies: nadir_state_init builds the state in place */
    memcpy(r, f->s.pos[NADIR_FRAME_ICRF].r_m, sizeof r);
    memcpy(v, f->s.pos[NADIR_FRAME_ICRF].v_m_s, sizeof v);
    memcpy(q, f->s.att[NADIR_FRAME_ICRF].q_frame_body, sizeof q);
    nadir_quat_to_body(q, f->s.att[NADIR_FRAME_ICRF].w_rad_s, wb);
    rs = nadir_state_init(&f->s, &f->prop, f->s.t, r, v, q, wb, sp);
    if (rs != NADIR_OK) {
        fprintf(err, "nadir-fsw: initial state with the bus speeds rejected (%s)\n",
                nadir_status_str(rs));
        return nadir_adapter_errno(rs);
    }
    return 0;
}

/* After every poll of the wheels: new fault bits of each wheel are an
 * event, and any fault or FAILED wheel latches FAULT_WHEEL for the next
 * state. */
static void note_wheel_faults(fsw_t *f, const nadir_wheel_status_t st[], size_t n)
{
    size_t i;
    int any = 0;
    for (i = 0; i < n; i++) {
        uint32_t fresh = st[i].faults & ~f->wheel_faults_seen[i];
        if (fresh != 0) {
            (void)nadir_bridge_event(&f->bridge, NADIR_FSW_EVENT_T_KIND_WHEEL_FAULT, 0,
                                     f->bridge.last_seq, (int)i, 0.0, (int32_t)fresh);
        }
        f->wheel_faults_seen[i] = st[i].faults;
        if (st[i].faults != 0 || st[i].state == NADIR_WHEEL_STATE_FAILED) {
            any = 1;
        }
    }
    if (any) {
        f->wheel_fault_latch = 1;
        f->faults |= NADIR_FSW_STATE_T_FAULT_WHEEL;
    }
}

/* Emergency messages from a bus: one event each. */
static void bus_events(fsw_t *f)
{
    nadir_rw_event_t ev[16];
    size_t k, m, guard;
    for (guard = 0; guard < NADIR_RW_EVENTS / 16 + 1; guard++) {
        m = fsw_wheels_events(&f->wheels, ev, sizeof ev / sizeof ev[0]);
        for (k = 0; k < m; k++) {
            if (ev[k].kind == NADIR_RW_EV_EMCY && ev[k].node >= 1) {
                (void)nadir_bridge_event(&f->bridge, NADIR_FSW_EVENT_T_KIND_WHEEL_FAULT, 0,
                                         f->bridge.last_seq, (int)ev[k].node - 1,
                                         (double)ev[k].code, (int32_t)ev[k].faults);
                f->wheel_fault_latch = 1;
                f->faults |= NADIR_FSW_STATE_T_FAULT_WHEEL;
            }
            if (f->opt.verbose) {
                fprintf(stderr, "nadir-fsw: bus event kind %u node %u code 0x%04x "
                        "faults 0x%04x\n", (unsigned)ev[k].kind, (unsigned)ev[k].node,
                        (unsigned)ev[k].code, (unsigned)ev[k].faults);
            }
        }
        if (m < sizeof ev / sizeof ev[0]) {
            break;
        }
    }
}

/* Between steps (realtime): poll the bus wheels, surface their faults. */
static void service_bus(fsw_t *f)
{
    nadir_wheel_status_t st[NADIR_MAX_WHEELS];
    size_t n = f->prop.sc.n_wheels;
    if (!fsw_wheels_realtime(&f->wheels)) {
        return;
    }
    if (f->wheels.wif.poll(f->wheels.wif.ctx, f->now_ns, st, n) != 0) {
        f->bridge.cnt.wheel_if_errors++;
        return;
    }
    note_wheel_faults(f, st, n);
    bus_events(f);
}

int fsw_init(fsw_t *f, const sil_cfg_t *cfg, const fsw_opts_t *o,
             const nadir_bridge_cfg_t *bcfg, lcm_t *lcm, FILE *err)
{
    nadir_bridge_cfg_t bc;
    nadir_status_t st;
    size_t i;
    int rc;
    double dur;

    memset(f, 0, sizeof *f);
    f->cfg = cfg;
    f->opt = *o;
    rc = fsw_wheels_open(&f->wheels, o->wheels, &cfg->scn.sc);
    if (rc != 0) {
        fprintf(err, "nadir-fsw: wheels '%s': %s%s\n", o->wheels,
                rc == -ENOTSUP ? "backend not built into this program" : strerror(-rc),
                rc == -ENOTSUP ? "" : nadir_can_open_hint(rc));
        return rc;
    }
    if (fsw_wheels_realtime(&f->wheels) && !f->opt.realtime) {
        /* the wheels on a bus run on the wall clock, so must the plant */
        f->opt.realtime = 1;
        fprintf(err, "nadir-fsw: wheels on %s run in real time: --realtime implied\n",
                o->wheels);
    }
    if (fsw_wheels_realtime(&f->wheels) && f->opt.lockstep) {
        /* the bus is served between steps, not while waiting for an answer */
        f->opt.lockstep = 0;
        fprintf(err, "nadir-fsw: --lockstep ignored with wheels on %s\n", o->wheels);
    }
    {
        /* the plant: for bus wheels without friction of its own */
        nadir_sc_t sc;
        fsw_wheels_plant_sc(&f->wheels, &cfg->scn.sc, &sc);
        st = nadir_prop_init(&f->prop, &sc, &cfg->scn.cfg);
    }
    if (st != NADIR_OK) {
        fprintf(err, "nadir-fsw: spacecraft rejected (%s)\n", nadir_status_str(st));
        fsw_wheels_close(&f->wheels);
        return nadir_adapter_errno(st);
    }
    rc = sil_cfg_initial_state(cfg, &f->prop, &f->s, err);
    if (rc != 0) {
        fsw_wheels_close(&f->wheels);
        return rc;
    }
    f->dt_s = cfg->scn.step_s;
    dur = o->duration_s > 0.0 ? o->duration_s : cfg->scn.duration_s;
    f->n_steps = (long)floor(dur / f->dt_s + 0.5);
    if (f->n_steps < 1) {
        fprintf(err, "nadir-fsw: duration %g s is shorter than one step (%g s)\n", dur,
                f->dt_s);
        fsw_wheels_close(&f->wheels);
        return -ERANGE;
    }
    /* the integrator's start-up before the loop, not in its first period */
    st = nadir_prop_start(&f->prop, &f->s, f->dt_s);
    if (st != NADIR_OK) {
        fprintf(err, "nadir-fsw: initial state rejected (%s)\n", nadir_status_str(st));
        fsw_wheels_close(&f->wheels);
        return nadir_adapter_errno(st);
    }
    f->every_state = every(o->state_hz > 0.0 ? o->state_hz : cfg->state_hz, f->dt_s);
    f->every_status = every(cfg->status_hz, f->dt_s);
    f->every_health = every(cfg->health_hz, f->dt_s);
    f->every_env = every(1.0 / cfg->env_period_s, f->dt_s);
    f->env_cfg.indices = f->prop.cfg.atmos;
    f->env_cfg.atmos_n = f->prop.cfg.hp_exponent;
    f->env_cfg.eop = f->prop.cfg.eop;
    nadir_env_default(&f->env);
    rc = fsw_wheels_realtime(&f->wheels) ? adopt_bus_speeds(f, err) : 0;
    if (rc != 0) {
        fsw_wheels_close(&f->wheels);
        return rc;
    }

    bc = *bcfg;
    bc.lim.n_wheels = cfg->scn.sc.n_wheels;
    for (i = 0; i < bc.lim.n_wheels; i++) {
        bc.lim.max_torque_N_m[i] = cfg->scn.sc.wheels[i].max_torque_N_m;
        bc.lim.max_speed_rad_s[i] = cfg->scn.sc.wheels[i].max_speed_rad_s;
    }
    bc.lim.timeout_max_s = cfg->cmd_timeout_max_s;
    bc.verbose = o->verbose;
    nadir_bridge_set_time(&f->bridge, 0, f->s.t.tt_ns);
    rc = nadir_bridge_init(&f->bridge, &bc, lcm, f->wheels.wif);
    nadir_keyring_wipe(&bc.keys);
    if (rc != 0) {
        fprintf(err, "nadir-fsw: LCM bridge failed to start (URL %s%s)\n",
                bc.url != NULL ? bc.url : "default",
                bcfg->keys.n == 0 && !bcfg->insecure ? "; no command key and not insecure"
                                                     : "");
        fsw_wheels_close(&f->wheels);
        return rc;
    }
    nadir_bridge_set_time(&f->bridge, 0, f->s.t.tt_ns);
    rc = o->log_path != NULL ? nadir_bridge_open_log(&f->bridge, o->log_path) : 0;
    if (rc != 0) {
        fprintf(err, "nadir-fsw: cannot write the LCM log %s: %s\n", o->log_path,
                rc == -EINVAL ? "an empty path, or a '?' in it"
                : rc == -EEXIST ? "it exists and is not a regular file"
                : strerror(-rc));
        nadir_bridge_close(&f->bridge);
        fsw_wheels_close(&f->wheels);
        return rc;
    }
    f->wall_start_s = nadir_clock_mono_s();
    f->cpu_start_s = nadir_clock_process_cpu_s();
    (void)nadir_bridge_event(&f->bridge, NADIR_FSW_EVENT_T_KIND_START, 0, 0, -1,
                             (double)f->n_steps, 0);
    return 0;
}

static void refresh_env(fsw_t *f, FILE *err)
{
    const char *model = "";
    if ((f->prop.cfg.torques & (NADIR_TORQUE_AERO | NADIR_TORQUE_SRP)) == 0) {
        f->env_ok = 1;
        return;
    }
    if (fsw_env_compute(&f->env_cfg, &f->s, &f->env, &model) != 0) {
        if (f->env_ok || f->k == 0) {
            fprintf(err, "nadir-fsw: environment (%s) failed at t = %.3f s: its "
                    "telemetry (density, aero and radiation torques) off until it "
                    "recovers\n", model,
                    (double)f->k * f->dt_s);
        }
        f->env_ok = 0;
        f->faults |= NADIR_FSW_STATE_T_FAULT_ENV;
        return;
    }
    f->env_ok = 1;
    f->faults &= ~NADIR_FSW_STATE_T_FAULT_ENV;
}

static int publish_state(fsw_t *f)
{
    fsw_tel_t tel;
    nadir_state_extra_t x;
    memset(&x, 0, sizeof x);
    if (fsw_frames_sync(&f->prop, f->env_ok ? &f->env : NULL, &f->s, &tel) != 0) {
        f->faults |= NADIR_FSW_STATE_T_FAULT_FRAMES;
    } else {
        f->faults &= ~NADIR_FSW_STATE_T_FAULT_FRAMES;
    }
    x.mjd_utc = tel.mjd_utc;
    x.t_s = (double)f->k * f->dt_s;
    x.lat_rad = tel.lat_rad;
    x.lon_rad = tel.lon_rad;
    x.h_m = tel.h_m;
    x.pointing_error_rad = tel.pointing_error_rad;
    f->pointing_error_rad = tel.pointing_error_rad;
    x.density_kg_m3 = f->env.density_kg_m3;
    x.sun_fraction = f->env.sun_fraction;
    memcpy(x.torque_gg_body_N_m, tel.torque_gg_body_N_m, sizeof x.torque_gg_body_N_m);
    memcpy(x.torque_aero_body_N_m, tel.torque_aero_body_N_m, sizeof x.torque_aero_body_N_m);
    memcpy(x.torque_srp_body_N_m, tel.torque_srp_body_N_m, sizeof x.torque_srp_body_N_m);
    x.faults = f->faults;
    if (f->wheel_fault_latch) {
        x.faults |= NADIR_FSW_STATE_T_FAULT_WHEEL;
    }
    f->wheel_fault_latch = 0;
    return nadir_bridge_publish_state(&f->bridge, &f->s, f->prop.sc.n_wheels, &x);
}

/* Wait, serving the bus, until the monotonic time deadline_s. */
static int serve_until(fsw_t *f, double deadline_s)
{
    int guard;
    /* bounded: each round either handles a message or waits out the rest */
    for (guard = 0; guard < 100000 && !f->stop; guard++) {
        double left = deadline_s - nadir_clock_mono_s();
        int ms;
        struct pollfd pfd;
        if (left <= 0.0) {
            return 0;
        }
        pfd.fd = lcm_get_fileno(f->bridge.lcm);
        pfd.events = POLLIN;
        pfd.revents = 0;
        ms = (int)ceil(left * 1e3);
        if (fsw_wheels_realtime(&f->wheels) && ms > FSW_BUS_SERVICE_MS) {
            ms = FSW_BUS_SERVICE_MS;
        }
        if (poll(&pfd, 1, ms) > 0) {
            int rc = nadir_bridge_poll(&f->bridge, 0);
            if (rc < 0) {
                return rc;
            }
        }
        service_bus(f);
    }
    return 0;
}

/* Realtime: wait (serving the bus) until step k_next is due; a step that
 * starts late is counted and not waited for (absolute deadlines: no drift). */
static int pace(fsw_t *f, long k_next, FILE *err)
{
    double deadline = f->wall_start_s + (double)k_next * f->dt_s;
    int rc;
    if (nadir_clock_mono_s() > deadline) {
        f->overruns++;
        return 0;
    }
    rc = serve_until(f, deadline);
    if (rc != 0) {
        fprintf(err, "nadir-fsw: LCM receive failed\n");
        return rc;
    }
    return 0;
}

static void progress(fsw_t *f, int last)
{
    static int tty = -1;
    double t = (double)f->k * f->dt_s, total = (double)f->n_steps * f->dt_s;
    long pct = (long)(100.0 * (double)f->k / (double)f->n_steps);
    long step10 = f->n_steps / 10 > 0 ? f->n_steps / 10 : 1;
    if (tty < 0) {
        tty = isatty(STDERR_FILENO) ? 1 : 0;
    }
    if (tty) {
        long step100 = f->n_steps / 200 > 0 ? f->n_steps / 200 : 1;
        if (!last && f->k % step100 != 0) {
            return;
        }
        fprintf(stderr, "\r  t %8.0f / %.0f s  %3ld%%  pointing error %8.4f deg  "
                "wall %6.1f s%s", t, total, pct, f->pointing_error_rad * 180.0 / NADIR_PI,
                nadir_clock_mono_s() - f->wall_start_s, last ? "\n" : "");
    } else if (last || f->k % step10 == 0) {
        fprintf(stderr, "  t %8.0f / %.0f s  %3ld%%  pointing error %8.4f deg  "
                "wall %6.1f s\n", t, total, pct, f->pointing_error_rad * 180.0 / NADIR_PI,
                nadir_clock_mono_s() - f->wall_start_s);
    }
    fflush(stderr);
}

int fsw_iterate(fsw_t *f, FILE *err)
{
    nadir_cmd_t cmd;
    nadir_status_t st;
    size_t i, n = f->prop.sc.n_wheels;
    double c0, cpu_pre;
    int rc, bus = fsw_wheels_realtime(&f->wheels);

    if (f->k >= f->n_steps || f->stop) {
        return 0;
    }
    f->now_ns = (uint64_t)llround((double)f->k * f->dt_s * 1e9);
    nadir_bridge_set_time(&f->bridge, f->now_ns, f->s.t.tt_ns);
    rc = nadir_bridge_poll(&f->bridge, 0);
    if (rc < 0) {
        fprintf(err, "nadir-fsw: LCM receive failed\n");
        return rc;
    }
    (void)nadir_bridge_tick(&f->bridge);

    /* CPU time of a step: environment, wheels and propagator */
    c0 = nadir_clock_thread_cpu_s();
    if (f->k % f->every_env == 0) {
        refresh_env(f, err);
    }
    /* wheels: plant speeds in, status out */
    rc = fsw_wheels_plant_speeds(&f->wheels, f->s.wheel_speed_rad_s);
    if (rc == 0 && !f->bus_polled) {
        rc = f->wheels.wif.poll(f->wheels.wif.ctx, f->now_ns, f->wst, n);
    }
    /* (bus: polled at the end of the last step, at this instant: the state
     * and the wheel status published now are those the plant matched) */
    f->bus_polled = 0;
    if (rc != 0) {
        f->bridge.cnt.wheel_if_errors++;
        (void)nadir_bridge_event(&f->bridge, NADIR_FSW_EVENT_T_KIND_WHEEL_IF_ERROR, 0,
                                 f->bridge.last_seq, -1, (double)rc, 0);
        for (i = 0; i < n; i++) {
            f->wst[i].torque_N_m = 0.0;   /* nothing known: no torque */
        }
    } else {
        /* FAULT_WHEEL follows the wheels (and the latch of publish_state) */
        f->faults &= ~NADIR_FSW_STATE_T_FAULT_WHEEL;
        note_wheel_faults(f, f->wst, n);
        bus_events(f);
    }
    cpu_pre = nadir_clock_thread_cpu_s() - c0;

    if (f->k % f->every_state == 0) {
        int64_t seq;
        if (publish_state(f) != 0) {
            fprintf(err, "nadir-fsw: state publication failed\n");
        }
        seq = f->bridge.seq_state;
        if (f->opt.lockstep) {
            double deadline = nadir_clock_mono_s() + f->opt.lockstep_wait_ms * 1e-3;
            int guard;
            for (guard = 0; guard < 1000000 && f->bridge.last_state_seq < seq && !f->stop;
                 guard++) {
                double left = deadline - nadir_clock_mono_s();
                if (left <= 0.0) {
                    f->lockstep_misses++;
                    break;
                }
                /* (its own variable: rc holds the wheels' answer for the
                 * plant below) */
                int rp = nadir_bridge_poll(&f->bridge, (int)ceil(left * 1e3));
                if (rp < 0) {
                    fprintf(err, "nadir-fsw: LCM receive failed\n");
                    return rp;
                }
            }
            /* the answer may have changed the wheels' setpoints */
            if (f->wheels.wif.poll(f->wheels.wif.ctx, f->now_ns, f->wst, n) != 0) {
                f->bridge.cnt.wheel_if_errors++;
            }
        }
    }
    if (f->k % f->every_status == 0) {
        (void)nadir_bridge_publish_status(&f->bridge, f->wst, n);
    }
    if (f->k % f->every_health == 0 && f->k > 0) {
        (void)nadir_bridge_event(&f->bridge, NADIR_FSW_EVENT_T_KIND_HEALTH, 0,
                                 f->bridge.last_seq, -1, 0.0, 0);
    }

    /* the plant */
    if (bus) {
        /* bus wheels: the step's torques are the momentum the wheels
         * exchange over it, known at its end: wait it out on the wall
         * clock (serving LCM and the bus), then poll */
        rc = pace(f, f->k + 1, err);
        if (rc != 0) {
            return rc;
        }
        rc = f->wheels.wif.poll(f->wheels.wif.ctx, f->now_ns, f->wst, n);
        if (rc != 0) {
            f->bridge.cnt.wheel_if_errors++;
        } else {
            note_wheel_faults(f, f->wst, n);
            bus_events(f);
            f->bus_polled = 1;
        }
    }
    c0 = nadir_clock_thread_cpu_s();
    memset(&cmd, 0, sizeof cmd);
    if (rc != 0 || fsw_wheels_plant_torques(&f->wheels, f->wst, n, f->s.wheel_speed_rad_s,
                                            f->dt_s, cmd.wheel_torque_N_m) != 0) {
        for (i = 0; i < n; i++) {
            cmd.wheel_torque_N_m[i] = 0.0;   /* nothing known: no torque */
        }
    }
    /* the core's own environment (env NULL): one atmosphere, Sun and Earth
     * orientation for the orbit's forces and the attitude's torques, the
     * same as `nadir propagate` of the scenario; f->env is telemetry only */
    st = nadir_prop_step(&f->prop, &f->s, NULL, &cmd, f->dt_s);
    if (st < 0) {
        fprintf(err, "nadir-fsw: propagator step %ld failed (%s)\n", f->k,
                nadir_status_str(st));
        return nadir_adapter_errno(st);
    }
    nadir_bridge_note_step(&f->bridge, f->s.flags, cpu_pre + nadir_clock_thread_cpu_s() - c0);
    f->k++;
    if (f->opt.progress) {
        progress(f, f->k == f->n_steps);
    }
    if (f->opt.realtime && !bus) {
        int rp = pace(f, f->k, err);
        if (rp != 0) {
            return rp;
        }
    }
    return f->k < f->n_steps ? 1 : 0;
}

int fsw_run(fsw_t *f, FILE *err)
{
    int rc;
    do {
        rc = fsw_iterate(f, err);
    } while (rc > 0);
    return rc < 0 ? rc : 0;
}

void fsw_finish(fsw_t *f, FILE *err)
{
    double wall = nadir_clock_mono_s() - f->wall_start_s;
    double cpu = nadir_clock_process_cpu_s() - f->cpu_start_s;
    nadir_bridge_t *b = &f->bridge;
    /* the final state and health, then STOP */
    nadir_bridge_set_time(b, (uint64_t)llround((double)f->k * f->dt_s * 1e9), f->s.t.tt_ns);
    (void)publish_state(f);
    (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_HEALTH, 0, b->last_seq, -1, 0.0, 0);
    (void)nadir_bridge_event(b, NADIR_FSW_EVENT_T_KIND_STOP, 0, b->last_seq, -1,
                             (double)f->k, 0);
    fprintf(err, "nadir-fsw: %ld steps of %g s (%.0f s) in %.2f s wall, %.2f s CPU; "
            "propagator step %.2f us CPU (max %.1f us); commands %lld accepted, "
            "%lld rejected; watchdog trips %lld; lockstep misses %ld; overruns %ld\n",
            f->k, f->dt_s, (double)f->k * f->dt_s, wall, cpu,
            b->cnt.steps > 0 ? 1e6 * b->cpu_step_sum_s / (double)b->cnt.steps : 0.0,
            1e6 * b->cpu_step_max_s, (long long)b->cnt.accepted,
            (long long)b->cnt.rejected, (long long)b->cnt.watchdog_trips,
            f->lockstep_misses, f->overruns);
    if (b->n_lat > 0) {
        fprintf(err, "nadir-fsw: command latency (publication to applied) p50 %.1f us, "
                "p99 %.1f us, max %.1f us over %lld commands\n",
                1e6 * nadir_bridge_latency_pct(b, 0.5), 1e6 * nadir_bridge_latency_pct(b, 0.99),
                1e6 * b->lat_max_s, (long long)b->n_lat);
    }
    if (fsw_wheels_realtime(&f->wheels)) {
        const fsw_wheels_bus_stats_t *bs = &f->wheels.bus;
        size_t i;
        fprintf(err, "nadir-fsw: bus wheels: %ld steps, %ld wheel-steps with a fresh "
                "status, %ld coasting (no status), %ld torque-limited\n", bs->n_steps,
                bs->n_fresh, bs->n_coast, bs->n_clamped);
        fprintf(err, "nadir-fsw: plant - bus wheel speed: rms %.3g rad/s, max %.3g rad/s, "
                "at the end", bs->n_speed > 0 ? sqrt(bs->speed_sq_sum / (double)bs->n_speed)
                : 0.0, bs->speed_max);
        for (i = 0; i < f->wheels.n; i++) {
            fprintf(err, " %.3g", bs->speed_last[i]);
        }
        fprintf(err, "; largest momentum returned after a gap %.3g rad/s\n",
                bs->impulse_max);
        fprintf(err, "nadir-fsw: reported motor torque - friction model - net torque "
                "from the speeds: mean %.3g N m, rms %.3g N m, max %.3g N m over %ld\n",
                bs->n_torque > 0 ? bs->torque_sum / (double)bs->n_torque : 0.0,
                bs->n_torque > 0 ? sqrt(bs->torque_sq_sum / (double)bs->n_torque) : 0.0,
                bs->torque_max, bs->n_torque);
    }
    nadir_bridge_close(b);
    fsw_wheels_close(&f->wheels);
}
