/*
 * nadir/state.h - the propagated state (COSMOS §0.1, docs/algorithm.md §1.1).
 *
 * A state is a time, the object's position and velocity, and its attitude,
 * attitude rate and attitude acceleration, each kept in every supported
 * frame.  The attitude quaternion q of the Body relative to a Source frame
 * rotates the Source axes into the Body axes (scalar-last,
 * docs/conventions.md §3); the rate w and acceleration wdot of the Body
 * relative to that Source are expressed in Source coordinates, as COSMOS
 * stores them:
 *   w_B = q* (x) [w, 0] (x) q.
 *
 * The propagator advances the ICRF parts (pos[NADIR_FRAME_ICRF],
 * att[NADIR_FRAME_ICRF]); the `valid` mask says which frames hold values
 * consistent with them.  Synchronisation of the other frames from any one
 * updated frame is the job of the frames module.
 */
#ifndef NADIR_STATE_H
#define NADIR_STATE_H

#include <stdint.h>

#include "nadir/config.h"
#include "nadir/time.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Frames of COSMOS (docs/conventions.md §4). */
typedef enum {
    NADIR_FRAME_ICRF = 0, /**< ICRF (GCRS) axes, Earth centre */
    NADIR_FRAME_GEOC = 1, /**< ITRS axes at the epoch, Earth centre */
    NADIR_FRAME_SELC = 2, /**< Moon-fixed axes (IAU/WGCCRE), Moon centre */
    NADIR_FRAME_LVLH = 3, /**< +Z nadir, +Y = Z x v-hat, +X = Y x Z; the object */
    NADIR_FRAME_TOPO = 4, /**< +Z zenith, +X east, +Y north; a ground site */
    NADIR_FRAME_COUNT = 5
} nadir_frame_t;

/** Bit of a frame in nadir_state_t.valid. */
#define NADIR_FRAME_BIT(f) (UINT32_C(1) << (unsigned)(f))

/** Position part of a state in one frame (origin and axes of that frame). */
typedef struct {
    double r_m[3];     /**< position, m */
    double v_m_s[3];   /**< velocity relative to the frame, m/s */
    double a_m_s2[3];  /**< acceleration relative to the frame, m/s^2 */
} nadir_pos_t;

/** Attitude part of a state relative to one frame. */
typedef struct {
    double q_frame_body[4];  /**< Body relative to the frame, [x y z w] */
    double w_rad_s[3];       /**< rate of Body relative to the frame, frame
                                  coordinates, rad/s */
    double wdot_rad_s2[3];   /**< its time derivative, frame coordinates,
                                  rad/s^2 */
} nadir_att_t;

/** Accelerations kept by the orbit integrator (8th order: nine). */
#define NADIR_ORBIT_HISTORY 9
/** Partial sums kept while the next cache grid point is computed. */
#define NADIR_ORBIT_PRE_WORK 24

/**
 * Working memory of one gravity-field evaluation: three orders of the
 * recursion (Vbar, Wbar) and the sums, so that the orbit integrator can
 * run an evaluation a few orders per call (src/core/gravity.c).
 */
typedef struct {
    double v[3][NADIR_MAX_GRAVITY_DEGREE + 2];
    double w[3][NADIR_MAX_GRAVITY_DEGREE + 2];
    double x, y, z, rn, xt, yt, zt, rho2, rr;
    double ax, ay, az, u;
    int32_t degree, order, m, want_u;
} nadir_gravity_work_t;

/**
 * Working memory of the orbit integrator and its slow-varying caches.
 * Part of the state so that everything a step needs is caller-owned; it is
 * zeroed by nadir_state_init and needs no other care: the propagator
 * restarts the history by itself when the force model or the ICRF
 * position/velocity no longer match the point it last gave out, or when a
 * step would need more than NADIR_MAX_SUBSTEPS integrator steps.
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
    uint32_t pre_what;             /**< 1 Q, 2 Sun and Moon, 4 Moon kept */
    double pre_q[3][3];            /**< ICRF->CIRS at pre_k */
    double pre_sun[6], pre_moon[6];/**< Sun and Moon at pre_k */
    double pre_work[NADIR_ORBIT_PRE_WORK]; /**< partial sums of the series */
    /* the next node, evaluated a part per call ahead of its use: its
     * predicted point, its environment and its acceleration */
    uint32_t pend;                 /**< 0 none, 1 field, 2 other forces, 3 done */
    int32_t pend_err;              /**< first error of its evaluation */
    uint32_t pend_flags;           /**< flags raised by its evaluation */
    uint32_t pend_have_rho;
    double pend_r_m[3], pend_v_m_s[3], pend_a_m_s2[3];
    double pend_rot[3][3];         /**< ICRF -> ITRS */
    double pend_w[3], pend_sun[3], pend_moon[3], pend_rho;
    nadir_gravity_work_t gwork;    /**< its gravity field, in parts */
    /* the environment at the two nodes (index 0: the older), for the
     * attitude torques between them (valid bits: 1 Sun and Earth rotation,
     * 2 density) */
    uint32_t env_valid[2];
    double env_sun_m[2][3];        /**< geocentric Sun, ICRF */
    double env_w_earth[3];         /**< Earth rotation vector, ICRF (newest) */
    double env_rho_kg_m3[2];       /**< density at the node */
} nadir_orbit_mem_t;

/** The full state of one object. */
typedef struct {
    nadir_time_t t;                          /**< epoch (TT ns, see time.h) */
    nadir_pos_t pos[NADIR_FRAME_COUNT];      /**< position by frame */
    nadir_att_t att[NADIR_FRAME_COUNT];      /**< attitude by frame */
    uint32_t valid;                          /**< NADIR_FRAME_BIT mask */
    /** wheel speed relative to the body (tachometer), rad/s */
    double wheel_speed_rad_s[NADIR_MAX_WHEELS];
    /** wheel absolute axial momentum h = J (Omega + a . w_B), N m s */
    double wheel_h_N_m_s[NADIR_MAX_WHEELS];
    /** motor torque applied in the last step (after limits), N m */
    double wheel_torque_N_m[NADIR_MAX_WHEELS];
    uint32_t substeps;  /**< sub-steps used by the last step */
    uint32_t flags;     /**< NADIR_FLAG_* raised by the last step */
    nadir_orbit_mem_t orbit;  /**< integrator memory (see above); the last
                                   member, after the physical state */
} nadir_state_t;

#ifdef __cplusplus
}
#endif

#endif /* NADIR_STATE_H */
