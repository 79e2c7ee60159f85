/*
 * nadir/prop.h - the propagator: COSMOS §0.3, attitude with reaction wheels
 * and environmental torques, integrated together with the orbit.
 *
 * One outer step of length dt (nadir_prop_step):
 *  1. torques and wheel torques/momenta from the current state, the
 *     environment and the command (motor torques clamped to their limits);
 *  2. the equation of motion (docs/conventions.md §6, exact, Body axes)
 *       I' w_dot = tau_G + tau_A + tau_R + tau_C - sum hdot_n a_n - w x H,
 *       hdot_n = tau_m,n - tau_f,n,   H = I' w + sum h_n a_n,
 *     solved for the angular acceleration;
 *  3. q, w and the wheel momenta h_n integrated over n sub-steps,
 *       n = ceil(|w| dt / NADIR_SUBSTEP_ANGLE_RAD), 1 <= n <= NADIR_MAX_SUBSTEPS,
 *     so that no sub-step turns the body by more than 0.01 rad (COSMOS).
 *
 * Integrator: the fifth-order Runge-Kutta formula of Dormand & Prince
 * (J. Comp. Appl. Math. 6 (1980) 19-26, the 5th-order weights of RK5(4)7M)
 * with a fixed step, on y = (q, w_B, h_1..h_n); q is renormalised after
 * each sub-step.  Why: the sub-step rule already bounds the rotation per
 * sub-step, and with it this fifth-order method keeps the attitude error
 * of a 0.45 rad/s tumble over 600 s at 3e-11 rad (tests/test_prop.c),
 * where classic RK4 on the same sub-steps measures 9.4e-9 rad, at the
 * edge of the 1e-8 target, and lets the kinetic energy drift by 1.6e-10
 * per day; an explicit method has a fixed, countable cost (6 evaluations
 * per sub-step), unlike an implicit one.
 *
 * Difference from COSMOS: COSMOS evaluates the torques once per step
 * and holds them.  Here every attitude-dependent torque (gravity gradient,
 * aerodynamic, radiation) is evaluated again at every stage of every
 * sub-step from the current attitude, and the gravity gradient also from
 * the orbit position at that instant.  What is held for the outer step:
 * the environment (density, relative-velocity vector, Sun direction, flux
 * and illuminated fraction, all in ICRF), the commanded motor torques and
 * the control torque (Body).  Wheel speed limits are applied at the start
 * of each sub-step (a wheel may overshoot its limit by at most
 * max_torque * h / J within one sub-step); friction is evaluated at every
 * stage.
 *
 * Orbit: an 8th-order Gauss-Jackson (position) / summed Adams (velocity)
 * predictor-corrector with a fixed step on a grid of its own
 * (src/core/orbit.c).  Its step is chosen when it starts, for the call's
 * step dt: a call that turns more than NADIR_ORBIT_STEP_ANGLE_RAD of
 * orbital motion (at the fastest point of the osculating orbit) is split
 * into equal integrator steps; a shorter call gets the largest whole
 * multiple of dt that turns no more than that (at most
 * NADIR_ORBIT_MAX_NODE_CALLS), so that every m-th call ends on a node and
 * the calls in between take the quintic Hermite polynomial through the two
 * nodes around them (position, velocity, acceleration; error h^6 n^6 r /
 * 46080: 2e-8 m measured for a LEO at 10 Hz and 18 s nodes).  Why:
 * COSMOS uses Gauss-Jackson; a multistep method costs one full force
 * evaluation (plus one central term) per step where an 8th-order
 * Runge-Kutta costs 13, and at 10 Hz the force is then evaluated every
 * ~170 calls instead of every call.  The history is started by
 * integrating backwards over eight steps (fifth-order Dormand-Prince,
 * 0.001 rad sub-steps), by nadir_prop_start or else by the first step, and
 * again whenever the force model or the ICRF position/velocity no longer
 * match the point the integrator last gave out, or a call would need more
 * than NADIR_MAX_SUBSTEPS integrator steps (NADIR_FLAG_ORBIT_START); a new
 * call length keeps the grid.  Forces: nadir/orbit.h.  Slow-varying inputs
 * are cached on an hourly grid of TT (NADIR_ORBIT_CACHE_GRID_S): the
 * precession-nutation matrix interpolated linearly (error ~10 uas), the
 * Sun and Moon by cubic Hermite from the series' positions and velocities
 * (error ~1 cm for the Moon); the next grid point is computed a part per
 * call during the hour before it is needed, with the same values to the
 * bit as a direct evaluation, so no call pays for a whole refresh.
 * Results depend on the epoch and the integrator's grid, never on how the
 * work was spread over calls.  Measured over one day (tests/test_orbit.c):
 * two-body LEO 3e-7 m, Molniya 2.5e-6 m, GEO 1e-7 m; J2 LEO 0.6 mm against
 * an independent high-precision integration (also at 10 Hz calls);
 * EGM2008 21x21 LEO 0.6 mm against Orekit.  Inside the outer step the
 * attitude sub-steps read the position from the cubic Hermite interpolant
 * of the step's end points (error ~ dt^4 n^4 r / 384: 2e-8 m for a LEO and
 * dt = 1 s).
 *
 * Environment: with env == NULL the attitude torques take their
 * environment from the models at the step's start (Harris-Priester
 * density, velocity relative to the co-rotating atmosphere, the Sun's
 * direction from the object, the flux at its distance and the illuminated
 * fraction), the same values the orbit's forces use.  Between the orbit
 * integrator's nodes the density and the Sun's position are interpolated
 * linearly from the nodes (measured against the models at every call:
 * 9e-5 of the density, 0.25 m of the Sun's position, for a 500 km LEO at
 * 10 Hz); the flux and the shadow are evaluated at the object's position.
 *
 * Memory: the state (nadir_state_t, about 1 kB) is the physical state
 * only, copied and compared as a whole; the orbit integrator's memory
 * (its history, nodes and caches, nadir_orbit_work_t) is part of the
 * propagator, which is why nadir_prop_step takes p writable.  Why there:
 * the API keeps its two objects, a state can be copied, saved and
 * restored without its 3.5 kB of history, and the integrator needs no
 * care: it continues only from the point it last gave out, bit for bit,
 * and restarts by itself from any other state.  One propagator per
 * propagated object: states of several objects stepped in turn on one
 * propagator each restart the integrator (correct, but a start-up each
 * step).
 *
 * Time: the state's epoch advances in whole nanoseconds (nadir/time.h);
 * dt is rounded to 1 ns and the dynamics integrate exactly that length of
 * TT, so leap seconds never change the length of a step.
 */
#ifndef NADIR_PROP_H
#define NADIR_PROP_H

#include <stdbool.h>
#include <stdint.h>

#include "nadir/atmos.h"
#include "nadir/body.h"
#include "nadir/envelope.h"
#include "nadir/gravity.h"
#include "nadir/state.h"
#include "nadir/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Orbit gravity model. */
typedef enum {
    NADIR_GRAVITY_NONE = 0,   /**< free flight: no acceleration */
    NADIR_GRAVITY_POINT = 1,  /**< point mass, a = -mu r / |r|^3 */
    NADIR_GRAVITY_J2 = 2,     /**< point mass + J2 (gm_m3_s2, re_m, zonal_j[0]) */
    NADIR_GRAVITY_ZONAL = 3,  /**< zonal J2..J_degree, degree 2..6 */
    NADIR_GRAVITY_FIELD = 4   /**< spherical harmonics degree x degree of
                                   cfg.field (its own GM and radius) */
} nadir_gravity_t;

/** Third-body selection bits for nadir_prop_cfg_t.third_body. */
#define NADIR_THIRD_SUN  UINT32_C(0x1)
#define NADIR_THIRD_MOON UINT32_C(0x2)

/** GM of the Sun, m^3/s^2 (IAU 2009 / DE421, docs/conventions.md §10). */
#define NADIR_GM_SUN_M3_S2 1.32712440018e20
/** GM of the Moon, m^3/s^2 (docs/conventions.md §10). */
#define NADIR_GM_MOON_M3_S2 4.9028e12

/** Largest angle of orbital motion in one orbit-integrator step, rad
 *  (measured at the fastest point of the osculating orbit). */
#define NADIR_ORBIT_STEP_ANGLE_RAD 0.02
/** Most calls of nadir_prop_step per orbit-integrator step (when the
 *  call's step is much shorter than the integrator's). */
#define NADIR_ORBIT_MAX_NODE_CALLS 1000
/** Grid of the Earth-orientation (Q) and Sun/Moon caches, s. */
#define NADIR_ORBIT_CACHE_GRID_S 3600

/** Earth-orientation inputs (docs/conventions.md §5): zero when unknown. */
typedef struct {
    double dut1_s;   /**< UT1 - UTC, s, |dUT1| <= 2 */
    double xp_rad;   /**< polar motion x, rad, |xp| <= NADIR_EARTH_MAX_POLAR_RAD */
    double yp_rad;   /**< polar motion y, rad */
    double dx_rad;   /**< celestial pole offset dX, rad (IAU 2006/2000A) */
    double dy_rad;   /**< celestial pole offset dY, rad */
} nadir_eop_t;

/** Torque selection bits for nadir_prop_cfg_t.torques. */
#define NADIR_TORQUE_GG      UINT32_C(0x1)  /**< gravity gradient */
#define NADIR_TORQUE_AERO    UINT32_C(0x2)  /**< atmospheric, per surface */
#define NADIR_TORQUE_SRP     UINT32_C(0x4)  /**< solar radiation, per surface */
#define NADIR_TORQUE_CONTROL UINT32_C(0x8)  /**< commanded body torque */
#define NADIR_TORQUE_ALL     UINT32_C(0xF)

/** GM of the Earth, m^3/s^2 (WGS84 / IERS, docs/conventions.md §10). */
#define NADIR_GM_EARTH_M3_S2 3.986004418e14
/** Speed of light, m/s (exact, SI). */
#define NADIR_C_M_S 299792458.0
/** Solar flux at 1 au, W/m^2 (Kopp & Lean 2011, GRL 38, L01706). */
#define NADIR_SOLAR_FLUX_1AU_W_M2 1361.0

/** Propagator configuration. */
typedef struct {
    double gm_m3_s2;          /**< central body mu for POINT, J2, ZONAL and
                                   the gravity gradient, > 0 (FIELD uses
                                   field.gm_m3_s2 for both) */
    nadir_gravity_t gravity;  /**< orbit gravity model */
    uint32_t torques;         /**< NADIR_TORQUE_* mask */
    int degree;               /**< ZONAL: 2..6; FIELD: 2..field.degree */
    double re_m;              /**< reference radius of zonal_j, m, > 0 */
    double zonal_j[NADIR_GRAVITY_ZONAL_MAX - 1];  /**< J2..J6 */
    nadir_gravity_model_t field;   /**< coefficients for FIELD */
    bool drag;                /**< atmospheric drag on the orbit */
    bool srp;                 /**< solar radiation pressure on the orbit */
    uint32_t third_body;      /**< NADIR_THIRD_* mask */
    double area_m2;           /**< cannonball area for drag and srp, >= 0 */
    double cd;                /**< cannonball drag coefficient, >= 0 */
    double cr;                /**< radiation-pressure coefficient, >= 0 */
    nadir_atmos_indices_t atmos;  /**< F10.7, F10.7a, Ap for the density */
    double hp_exponent;       /**< Harris-Priester cosine exponent, 2..6 */
    nadir_eop_t eop;          /**< Earth orientation */
} nadir_prop_cfg_t;

/** Accelerations kept by the orbit integrator (8th order: nine). */
#define NADIR_ORBIT_HISTORY 9
/** Partial sums kept while the next cache grid point is computed. */
#define NADIR_ORBIT_PRE_WORK 24

/** Phase of the next node's evaluation (nadir_orbit_memory_t.next_phase). */
typedef enum {
    NADIR_ORBIT_NEXT_NONE = 0,    /**< not started (predicted at the next call) */
    NADIR_ORBIT_NEXT_FIELD = 1,   /**< predicted; the gravity field in parts */
    NADIR_ORBIT_NEXT_FORCES = 2,  /**< the field done; drag, radiation, third
                                       bodies to add */
    NADIR_ORBIT_NEXT_DONE = 3     /**< its acceleration is ready */
} nadir_orbit_next_t;

/** What the cache grid point in preparation holds (pre_holds). */
#define NADIR_ORBIT_PRE_Q     UINT32_C(0x1)  /**< the matrix ICRF -> CIRS */
#define NADIR_ORBIT_PRE_EPHEM UINT32_C(0x2)  /**< the Sun (and the Moon's series) */
#define NADIR_ORBIT_PRE_MOON  UINT32_C(0x4)  /**< the Moon kept (third body) */

/** What the environment kept at a node holds (env_valid). */
#define NADIR_ORBIT_ENV_SUN     UINT32_C(0x1)  /**< the Sun and the Earth's rotation */
#define NADIR_ORBIT_ENV_DENSITY UINT32_C(0x2)  /**< the density */

/**
 * The orbit integrator's memory and its slow-varying caches.  Zeroed by
 * nadir_prop_init; it needs no other care: the integrator restarts its
 * history by itself when the force model or the ICRF position/velocity
 * of the state it is given no longer match the point it last gave out,
 * or when a step would need more than NADIR_MAX_SUBSTEPS integrator steps.
 *
 * The integrator runs on its own grid of nodes, h_s apart; the state
 * between nodes is interpolated from the two nodes around it.
 */
typedef struct {
    uint32_t valid;                /**< history usable */
    uint32_t substeps;             /**< integrator steps taken by the last call */
    uint32_t force_sig;            /**< signature of the force model */
    double h_s;                    /**< integrator step, s */
    int64_t h_ns;                  /**< the same in ns (exact) */
    int64_t t_ns;                  /**< epoch of the newest node (TT ns) */
    double r_m[3], v_m_s[3];       /**< newest node (acceleration: f[last]) */
    int64_t tp_ns;                 /**< epoch of the node before it */
    double rp_m[3], vp_m_s[3], ap_m_s2[3];  /**< that node */
    double f[NADIR_ORBIT_HISTORY][3];  /**< accelerations, oldest first */
    double s1[3], s1c[3];          /**< first sum and its compensation */
    double s2[3], s2c[3];          /**< second sum and its compensation */
    /* the last point given out, bit for bit (a different state restarts) */
    int64_t out_t_ns;
    double out_r_m[3], out_v_m_s[3];
    /* caches on a fixed time grid (results do not depend on call history) */
    int64_t q_k;                   /**< grid index of q0 (q1 at q_k + 1) */
    uint32_t q_valid;
    double q0[3][3], q1[3][3];     /**< ICRF->CIRS at the grid points */
    int64_t e_k;                   /**< grid index of the ephemeris pair */
    uint32_t e_valid;
    double sun0[6], sun1[6];       /**< Sun r, v at the grid points */
    double moon0[6], moon1[6];     /**< Moon r, v at the grid points */
    /* the next grid point, computed a part per call ahead of its use */
    int64_t pre_k;                 /**< grid index being prepared */
    uint32_t pre_part;             /**< parts done (0: not started) */
    uint32_t pre_holds;            /**< NADIR_ORBIT_PRE_* */
    double pre_q[3][3];            /**< ICRF->CIRS at pre_k */
    double pre_sun[6], pre_moon[6];/**< Sun and Moon at pre_k */
    double pre_work[NADIR_ORBIT_PRE_WORK]; /**< partial sums of the series */
    /* the next node, evaluated a part per call ahead of its use: its
     * predicted point, its environment and its acceleration (the gravity
     * field's part runs on nadir_orbit_work_t.field) */
    uint32_t next_phase;           /**< nadir_orbit_next_t */
    int32_t next_err;              /**< first error of its evaluation */
    uint32_t next_flags;           /**< flags raised by its evaluation */
    uint32_t next_have_density;
    double next_r_m[3], next_v_m_s[3], next_a_m_s2[3];
    double next_rot[3][3];         /**< ICRF -> ITRS */
    double next_w_earth[3], next_sun_m[3], next_moon_m[3], next_density_kg_m3;
    /* the environment at the two nodes (index 0: the older), for the
     * attitude torques between them (NADIR_ORBIT_ENV_*) */
    uint32_t env_valid[2];
    double env_sun_m[2][3];        /**< geocentric Sun, ICRF */
    double env_w_earth[3];         /**< Earth rotation vector, ICRF (newest) */
    double env_rho_kg_m3[2];       /**< density at the node */
} nadir_orbit_memory_t;

/**
 * The orbit integrator's working memory, part of the propagator (why:
 * nadir/prop.h, "Memory").  `memory` and `field` are what the next step
 * continues from; `saved`, `saved_field` and `saved_parts` are the scratch
 * of the step in progress: each of the two as it was before the step, when
 * the step changes it, put back when the step is refused.
 */
typedef struct {
    nadir_orbit_memory_t memory;        /**< history, nodes, caches */
    nadir_gravity_work_t field;         /**< the next node's gravity field
                                             (used while next_phase is
                                             FIELD or FORCES) */
    nadir_orbit_memory_t saved;         /**< memory before the step (scratch) */
    nadir_gravity_work_t saved_field;   /**< field before the step (scratch) */
    uint32_t saved_parts;               /**< which of them the step saved (scratch) */
} nadir_orbit_work_t;

/**
 * A prepared propagator: the checked spacecraft, derived constants, and
 * the orbit integrator's working memory (the last member).
 */
typedef struct {
    nadir_sc_t sc;                 /**< copy of the spacecraft */
    nadir_prop_cfg_t cfg;          /**< copy of the configuration */
    double inertia_reduced_kg_m2[3][3];     /**< I' = I - sum J a a^T */
    double inertia_reduced_inv_per_kg_m2[3][3];       /**< (I')^-1 */
    double gm_central_m3_s2;       /**< GM of the central term in use */
    uint32_t force_sig;            /**< signature of the orbit force model */
    /** per surface: cd A, A (1 - rs), 2 A rs, 2 A rd / 3 (torque sums) */
    double surface_coef_m2[NADIR_MAX_SURFACES][4];
    /** per surface: centre of pressure x normal, m (Body) */
    double surface_cp_cross_normal_m[NADIR_MAX_SURFACES][3];
    /** per wheel: 1 / J_n */
    double wheel_inv_inertia_per_kg_m2[NADIR_MAX_WHEELS];
    nadir_orbit_work_t work;       /**< the orbit integrator's memory */
} nadir_prop_t;

/**
 * Environment of one step, held for its length.  The orbit and frames
 * modules compute it from models; a caller may also set it directly.
 */
typedef struct {
    double density_kg_m3;       /**< atmospheric density, >= 0 */
    double v_rel_icrf_m_s[3];   /**< velocity relative to the co-rotating
                                     atmosphere, ICRF axes */
    double sun_icrf[3];         /**< unit vector towards the Sun, ICRF (unit
                                     when the radiation torque is on) */
    double solar_flux_W_m2;     /**< Phi at the object's distance, >= 0 */
    double sun_fraction;        /**< illuminated fraction of the solar
                                     disc: 1 sunlit, 0 umbra */
} nadir_env_t;

/** Commands held for one step. */
typedef struct {
    double wheel_torque_N_m[NADIR_MAX_WHEELS]; /**< motor torque commands */
    double torque_body_N_m[3];   /**< control torque (magnetic, thrusters or
                                      direct), Body */
} nadir_cmd_t;

/**
 * Defaults: GM of the Earth (WGS84), point-mass gravity, no torques;
 * re_m, zonal_j and field from the compiled-in EGM2008 (degree 36,
 * J_n = -sqrt(2n+1) Cbar_n0), no drag, srp or third bodies, area 0,
 * cd 2.2, cr 1.3, F10.7 = F10.7a = 150 sfu, Ap = 15, exponent 4, zero EOP.
 */
void nadir_prop_cfg_default(nadir_prop_cfg_t *cfg);

/** Zero density and flux, Sun along +X of ICRF, fully sunlit. */
void nadir_env_default(nadir_env_t *env);

/**
 * Prepare a propagator.
 *
 * Given:   sc   the spacecraft (checked with nadir_body_check)
 *          cfg  the configuration
 * Returned: p   the propagator (untouched on error)
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, invalid cfg: gm not finite and
 *          > 0, unknown gravity model or torque bits; invalid sc);
 *          NADIR_ERANGE (a value of sc or cfg outside the envelope,
 *          nadir/envelope.h: gm above NADIR_MAX_GM_M3_S2, re_m above
 *          NADIR_MAX_RADIUS_M (also the field's GM and radius with
 *          NADIR_GRAVITY_FIELD), |J_n| above NADIR_MAX_ZONAL_J, area, cd or cr
 *          above NADIR_MAX_AREA_M2, NADIR_MAX_CD, NADIR_MAX_CR; as
 *          nadir_body_check); NADIR_ELIMIT (as nadir_body_check).
 */
nadir_status_t nadir_prop_init(nadir_prop_t *p, const nadir_sc_t *sc,
                               const nadir_prop_cfg_t *cfg);

/**
 * Set the ICRF parts of a state.
 *
 * Given:   p                  the propagator (for the wheel count)
 *          t                  the epoch
 *          r_icrf_m, v_icrf_m_s  position and velocity, ICRF
 *          q_icrf_body        attitude, norm within 1e-6 of 1 (normalised
 *                             on the way in, w >= 0)
 *          w_body_rad_s       body rate relative to ICRF, Body axes
 *          wheel_speed_rad_s  p->sc.n_wheels speeds (may be NULL when
 *                             there are no wheels)
 * Returned: s   everything zeroed, then the ICRF parts, the wheels, and
 *               valid = NADIR_FRAME_BIT(NADIR_FRAME_ICRF)
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, non-finite, bad quaternion norm,
 *          zero position with gravity or the gravity gradient);
 *          NADIR_ERANGE (outside the envelope, nadir/envelope.h: the epoch
 *          outside NADIR_TIME_TT_NS_MIN..MAX, |r| above NADIR_MAX_RADIUS_M
 *          or, with gravity or the gravity gradient, below
 *          NADIR_MIN_RADIUS_M, |v| above NADIR_MAX_SPEED_M_S, |w| above
 *          NADIR_MAX_RATE_RAD_S, a wheel speed above that wheel's own
 *          max_speed_rad_s).  On error s is untouched.
 * Notes:   the inputs may point into *s (they are read before s is
 *          written).
 */
nadir_status_t nadir_state_init(nadir_state_t *s, const nadir_prop_t *p,
                                nadir_time_t t, const double r_icrf_m[3],
                                const double v_icrf_m_s[3],
                                const double q_icrf_body[4],
                                const double w_body_rad_s[3],
                                const double wheel_speed_rad_s[]);

/**
 * Advance a state by one outer step (see the top of this header).
 *
 * Given:   p     prepared propagator
 *          s     state; its ICRF parts are read
 *          env   environment for the step, held for its length; NULL:
 *                computed from the models (see "Environment" above)
 *          cmd   commands (may be NULL: zero motor and control torque)
 *          dt_s  step, s, in [NADIR_MIN_STEP_S, NADIR_MAX_STEP_S] (rounded
 *                to 1 ns)
 * Returned: s    epoch, ICRF position/velocity/acceleration, ICRF
 *                attitude/rate/acceleration, wheel speeds, momenta and
 *                applied torques, sub-steps used, flags; valid = ICRF only
 * Returns: NADIR_OK;
 *          NADIR_LIMITED  the step was taken, and s->flags says which limit
 *                         applied (sub-step cap, wheel torque clamp, wheel
 *                         speed limit, leap-table expiry, density-table
 *                         flux clamp: NADIR_FLAGS_LIMITS);
 *          NADIR_EINVAL   NULL p or s, non-finite anything, dt below
 *                         NADIR_MIN_STEP_S (1 ns), a state quaternion whose
 *                         norm is more than 1e-6 from 1, zero position with
 *                         gravity or the gravity-gradient torque, negative
 *                         density, flux or a sun fraction outside [0, 1], a
 *                         Sun direction that is not a unit vector
 *                         (radiation torque on);
 *          NADIR_ERANGE   an input outside the envelope (nadir/envelope.h):
 *                         dt above NADIR_MAX_STEP_S; the state's |r|, |v|,
 *                         |w| or a wheel speed (above
 *                         NADIR_MAX_WHEEL_SPEED_RAD_S); a control torque
 *                         component above NADIR_MAX_TORQUE_N_M, a wheel
 *                         command above NADIR_MAX_WHEEL_TORQUE_N_M; a
 *                         density, |v_rel| or flux above its limit; the
 *                         epoch outside or leaving the time range; a model
 *                         outside its range (below the density tables with
 *                         drag, an epoch outside 1900-2050 with the Sun or
 *                         Moon, inside half the Earth's radius);
 *          NADIR_ERESULT  the step's result would leave the envelope (a
 *                         non-finite value, |r|, |v|, |w| or a wheel speed
 *                         beyond its limit): nothing of it is written.
 *          On a negative return nothing at all is written: *s and *p are
 *          as they were (but for the scratch p->work.saved*), whether the
 *          inputs were refused, a model failed, or the result was
 *          (NADIR_ERESULT): the integrator saves what the step changes of
 *          its memory before it changes it and puts it back on a refusal.
 *          A step without an integrator step (most steps at 10 Hz) saves
 *          nothing; one with an integrator step saves the memory (1.6 kB),
 *          and the field's working memory (1.9 kB) too when it evaluates
 *          a node's forces itself (a restart, or calls of an integrator
 *          step or more), about 2 % of such a step (docs/performance.md).
 * Notes:   the body rate is read from att[ICRF].w_rad_s (ICRF axes).
 */
nadir_status_t nadir_prop_step(nadir_prop_t *p, nadir_state_t *s,
                               const nadir_env_t *env, const nadir_cmd_t *cmd,
                               double dt_s);

/**
 * Start the orbit integrator for steps of dt_s from the state as it is:
 * the start-up of its history (a backward integration over eight of its
 * steps), the hourly caches and the next grid point of the caches, all of
 * which the first nadir_prop_step would otherwise do.  Call it before a
 * loop whose every step must take about the same time: a step after it
 * costs what any other step costs.  Optional: without it the first step
 * starts the integrator (NADIR_FLAG_ORBIT_START).
 *
 * Given:   p     prepared propagator
 *          s     state; its epoch and ICRF position/velocity are read
 *          dt_s  the step the loop will use, s, > 0
 * Returned: p    p->work only (the integrator's memory)
 * Returns: NADIR_OK (also when the configuration has no orbit forces:
 *          nothing to start); NADIR_EINVAL and NADIR_ERANGE as
 *          nadir_prop_step for the step and the state; a model error.
 *          On error p is as it was (but for the scratch p->work.saved*).
 */
nadir_status_t nadir_prop_start(nadir_prop_t *p, const nadir_state_t *s, double dt_s);

/**
 * Change the torque selection of a prepared propagator, keeping the orbit
 * integrator's history (the torques are not part of the orbit's force
 * model).  For a step without the environment-driven torques when their
 * environment is missing, and back.
 *
 * Given:   torques  NADIR_TORQUE_* mask
 * Returned: p       p->cfg.torques; the next node's evaluation is
 *                   started again if the aerodynamic or radiation bit
 *                   changed (what its environment holds depends on them)
 * Returns: NADIR_OK; NADIR_EINVAL (NULL, unknown bits; p unchanged).
 */
nadir_status_t nadir_prop_set_torques(nadir_prop_t *p, uint32_t torques);

/**
 * Body rate relative to ICRF in Body axes, from a state's ICRF attitude.
 * Returns: NADIR_OK; NADIR_EINVAL (NULL).
 */
nadir_status_t nadir_state_w_body(const nadir_state_t *s,
                                  double w_body_rad_s[3]);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_PROP_H */
