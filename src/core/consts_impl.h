/*
 * consts_impl.h - the constants the core's modules share, each defined
 * once.  Private to src/core.
 */
#ifndef NADIR_CONSTS_IMPL_H
#define NADIR_CONSTS_IMPL_H

#include "nadir/vecmath.h"

/** 2 pi (the double nearest to it: twice the double nearest to pi). */
#define NADIR_TWO_PI (2.0 * NADIR_PI)
/** Julian Date of J2000.0 (2000-01-01 12:00 TT). */
#define NADIR_JD_J2000 2451545.0
/** Days per Julian century. */
#define NADIR_DAYS_PER_CENTURY 36525.0

#endif /* NADIR_CONSTS_IMPL_H */
