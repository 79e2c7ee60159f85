/*
 * nadir/nadir.h - everything public: include this one header.
 *
 * The algorithm is that of "Orbit and Attitude Propagation Algorithms",
 * E. J. Pilger, 2015 (COSMOS), cited in these headers as "COSMOS §0.x";
 * docs/algorithm.md restates it and says where nadir differs, and
 * docs/conventions.md holds the frames, units, signs and formulas.
 */
#ifndef NADIR_NADIR_H
#define NADIR_NADIR_H

#include "nadir/version.h"
#include "nadir/config.h"
#include "nadir/envelope.h"
#include "nadir/status.h"
#include "nadir/vecmath.h"
#include "nadir/time.h"
#include "nadir/state.h"
#include "nadir/body.h"
#include "nadir/gravity.h"
#include "nadir/earth.h"
#include "nadir/ephem.h"
#include "nadir/geo.h"
#include "nadir/atmos.h"
#include "nadir/prop.h"
#include "nadir/orbit.h"
#include "nadir/frames.h"

#endif /* NADIR_NADIR_H */
