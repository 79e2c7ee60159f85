/*
 * nadir/frames.h - synchronising a state across the frames of COSMOS:
 * ICRF, GEOC, SELC, LVLH, TOPO (docs/conventions.md §4).
 *
 * "Synchronising" a state (COSMOS §0.1, docs/algorithm.md §1.1): one
 * frame's part of nadir_state_t (pos[f], att[f]) was set or updated; one
 * call recomputes every other frame's position, velocity, acceleration,
 * attitude, rate and angular acceleration from it, consistently.
 *
 * Each frame F is an origin o(t) (position, velocity, acceleration in ICRF
 * axes from the Earth's centre), a rotation M = icrf_to_F, and the frame's
 * angular velocity w_F and acceleration alpha_F (ICRF axes):
 *   ICRF  o = 0, M = 1, w = 0;
 *   GEOC  o = 0, M = ICRF->ITRS (IAU 2006/2000A, nadir/earth.h, with the
 *         given Earth orientation), w = Earth rotation along the CIP,
 *         alpha = 0;
 *   SELC  o = the Moon (nadir/ephem.h; its acceleration from the
 *         Earth-Moon attraction and the Sun's tidal term, to ~1e-8 m/s^2),
 *         M = ICRF->Moon-fixed (IAU/WGCCRE),
 *         w from the same model, alpha = 0;
 *   LVLH  o = the object itself (so pos[LVLH] is zero by definition),
 *         M from its ICRF r, v; w exact for any orbit (nadir/geo.h);
 *         alpha = -2 (r . v) / r^2 w, the two-body value;
 *   TOPO  o = the ground site (WGS84), co-rotating with GEOC.
 * Position part, with w, alpha in F axes (w' = M w, alpha' = M alpha):
 *   r_F = M (r - o),  v_F = M (v - o') - w' x r_F,
 *   a_F = M (a - o'') - 2 w' x v_F - w' x (w' x r_F) - alpha' x r_F.
 * Attitude part (q of Body relative to F; rate of Body relative to F in F
 * axes, and its derivative as seen in F):
 *   q_F = q(M)* (x) q_icrf,  w_F = M (w_body - w),
 *   wdot_F = M (wdot_body - alpha) - w' x w_F.
 */
#ifndef NADIR_FRAMES_H
#define NADIR_FRAMES_H

#include "nadir/prop.h"
#include "nadir/state.h"

#ifdef __cplusplus
extern "C" {
#endif

/** What synchronisation needs besides the state. */
typedef struct {
    nadir_eop_t eop;     /**< Earth orientation (zeros when unknown) */
    bool have_site;      /**< the TOPO frame is defined by the site */
    double site_lat_rad; /**< geodetic latitude, [-pi/2, pi/2] */
    double site_lon_rad; /**< east longitude */
    double site_h_m;     /**< height above the WGS84 ellipsoid */
} nadir_frames_cfg_t;

/**
 * Recompute every frame of a state from one updated frame.
 *
 * Given:   fc    Earth orientation and the TOPO site
 *          s     the state: s->t and the parts pos[from], att[from]; for
 *                from = LVLH also pos[ICRF] (the LVLH frame is made from
 *                the object's own orbit), and pos[LVLH] must be zero
 *          from  the frame that was updated
 * Returned: s    pos[] and att[] of every frame but `from`, recomputed;
 *                att[from].q_frame_body normalised (w >= 0); valid = all
 *                frames (TOPO only with a site)
 * Returns: NADIR_OK;
 *          NADIR_EINVAL  NULL, unknown frame, non-finite values, a
 *                        quaternion norm more than 1e-6 from 1, from = TOPO
 *                        without a site, from = LVLH with a non-zero
 *                        pos[LVLH] or an ICRF position that is not valid,
 *                        an object at the Earth's centre;
 *          NADIR_ERANGE  Earth orientation out of range, the epoch outside
 *                        the ephemeris range (1900-2050), a degenerate LVLH
 *                        frame (r x v = 0).
 *          On error the state is untouched.
 * Notes:   cost ~16 us (the Moon's position and orientation ~8 us, the
 *          Sun ~4 us, the Earth's orientation ~2.5 us).  Round trips between any two frames return
 *          the input to ~1e-15 relative (tests/test_frames.c).
 */
nadir_status_t nadir_frames_sync(const nadir_frames_cfg_t *fc,
                                 nadir_state_t *s, nadir_frame_t from);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_FRAMES_H */
