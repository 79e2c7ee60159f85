/* propagate.c - one orbit of a 12 kg 6U CubeSat, 500 km sun-synchronous,
 * EGM2008 8x8 gravity and the gravity-gradient torque, one reaction wheel
 * on +Z spun up by a constant motor torque, at 10 Hz; a line every 10 min.
 *   cc -std=c99 propagate.c $(pkg-config --cflags --libs nadir) -o propagate */
#include <math.h>
#include <stdio.h>
#include <nadir/nadir.h>

int main(void)
{
    static nadir_sc_t sc;          /* static: zeroed, and these are kilobytes */
    static nadir_prop_t prop;
    static nadir_state_t s;
    static nadir_cmd_t cmd;        /* motor torques (N m) and control torque */
    static nadir_frames_cfg_t fc;  /* zero Earth orientation, no ground site */
    nadir_prop_cfg_t cfg;
    nadir_time_t t0;
    const double a_m = 6378137.0 + 500e3, inc_rad = 97.4 * NADIR_PI / 180.0;
    const double v_m_s = sqrt(NADIR_GM_EARTH_M3_S2 / a_m), dt_s = 0.1;
    const double r_icrf_m[3] = { a_m, 0.0, 0.0 };
    const double v_icrf_m_s[3] = { 0.0, v_m_s * cos(inc_rad), v_m_s * sin(inc_rad) };
    const double q_icrf_body[4] = { 0.0, 0.0, 0.0, 1.0 };   /* [x y z w] */
    const double w_body_rad_s[3] = { 0.0, 0.0, 0.0 };
    const double wheel_speed_rad_s[1] = { 0.0 };
    const long steps = 57000, every = 6000;         /* 5700 s: one orbit */
    long k;

    sc.mass_kg = 12.0;
    sc.inertia_kg_m2[0][0] = 0.13; sc.inertia_kg_m2[1][1] = 0.15; sc.inertia_kg_m2[2][2] = 0.06;
    sc.n_wheels = 1;
    sc.wheels[0].axis_body[2] = 1.0;
    sc.wheels[0].inertia_kg_m2 = 2e-5;
    sc.wheels[0].max_torque_N_m = 2e-3;
    sc.wheels[0].max_speed_rad_s = 650.0;
    cmd.wheel_torque_N_m[0] = 1e-6;

    nadir_prop_cfg_default(&cfg);
    cfg.gravity = NADIR_GRAVITY_FIELD;  cfg.degree = 8;       /* EGM2008 8x8 */
    cfg.torques = NADIR_TORQUE_GG;
    if (nadir_prop_init(&prop, &sc, &cfg) != NADIR_OK             /* checks everything */
        || nadir_time_from_mjd_utc(60676.0, &t0, NULL) != NADIR_OK  /* 2025-01-01 UTC */
        || nadir_state_init(&s, &prop, t0, r_icrf_m, v_icrf_m_s, q_icrf_body,
                            w_body_rad_s, wheel_speed_rad_s) != NADIR_OK
        || nadir_prop_start(&prop, &s, dt_s) != NADIR_OK) {  /* optional start-up */
        fprintf(stderr, "propagate: bad spacecraft, configuration or state\n");
        return 1;
    }
    printf("t_s r_km alt_km lat_deg lon_deg v_m_s qnorm_err wz_body_rad_s wheel_h_N_m_s"
           " wheel_rad_s\n");
    for (k = 0; k <= steps; k++) {
        if (k % every == 0 || k == steps) {
            /* ICRF parts: what a step writes; other frames: nadir_frames_sync */
            const double *r = s.pos[NADIR_FRAME_ICRF].r_m, *v = s.pos[NADIR_FRAME_ICRF].v_m_s;
            const double *q = s.att[NADIR_FRAME_ICRF].q_frame_body;
            double w_body[3], lat_rad, lon_rad, h_m;
            if (nadir_frames_sync(&fc, &s, NADIR_FRAME_ICRF) != NADIR_OK
                || nadir_geo_itrs_to_geodetic(s.pos[NADIR_FRAME_GEOC].r_m, &lat_rad,
                                              &lon_rad, &h_m) != NADIR_OK
                || nadir_state_w_body(&s, w_body) != NADIR_OK) {
                return 1;
            }
            printf("%.1f %.3f %.3f %.3f %.3f %.3f %.1e %.6f %.6e %.3f\n",
                   nadir_time_diff_s(s.t, t0), nadir_vec3_norm(r) / 1e3, h_m / 1e3,
                   lat_rad * 180.0 / NADIR_PI, lon_rad * 180.0 / NADIR_PI,
                   nadir_vec3_norm(v), nadir_quat_norm(q) - 1.0, w_body[2],
                   s.wheel_h_N_m_s[0], s.wheel_speed_rad_s[0]);
        }
        if (k < steps) {
            nadir_status_t st = nadir_prop_step(&prop, &s, NULL, &cmd, dt_s);
            if (st < 0) {                      /* the state is unchanged */
                fprintf(stderr, "propagate: %s\n", nadir_status_str(st));
                return 1;
            }                                  /* NADIR_LIMITED: see s.flags */
        }
    }
    return 0;
}
