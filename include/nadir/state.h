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

/**
 * The full state of one object: only the physical state (about 1 kB),
 * copied and compared as a whole.  The orbit integrator's memory is the
 * propagator's (nadir_orbit_work_t in nadir/prop.h).
 */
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
} nadir_state_t;

#ifdef __cplusplus
}
#endif

#endif /* NADIR_STATE_H */
