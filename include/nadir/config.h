/*
 * nadir/config.h - compile-time capacities and fixed numerical rules.
 *
 * Every array in nadir has its size here.  A platform may override a
 * capacity by defining it before this header is included (for example with
 * -DNADIR_MAX_WHEELS=6); the values below are the defaults the library is
 * tested with.  Larger capacities cost memory in every nadir_state_t and
 * nadir_sc_t, never time on the wheels or surfaces that are not configured.
 */
#ifndef NADIR_CONFIG_H
#define NADIR_CONFIG_H

/** Most reaction wheels on one spacecraft (node ids 1..NADIR_MAX_WHEELS). */
#ifndef NADIR_MAX_WHEELS
#define NADIR_MAX_WHEELS 8
#endif

/** Most flat surfaces for the atmospheric and radiation torques. */
#ifndef NADIR_MAX_SURFACES
#define NADIR_MAX_SURFACES 16
#endif

/** Most sub-steps in one outer step (the cap is reported, never hidden). */
#ifndef NADIR_MAX_SUBSTEPS
#define NADIR_MAX_SUBSTEPS 1000
#endif

/** Highest degree and order of the spherical-harmonic gravity field. */
#ifndef NADIR_MAX_GRAVITY_DEGREE
#define NADIR_MAX_GRAVITY_DEGREE 36
#endif

/**
 * Largest rotation of the body frame in one sub-step, rad (COSMOS §0.3:
 * "an angular motion of the frame of no more than .01 radians").
 */
#define NADIR_SUBSTEP_ANGLE_RAD 0.01

#if NADIR_MAX_WHEELS < 1 || NADIR_MAX_SURFACES < 1 || NADIR_MAX_SUBSTEPS < 1
#error "nadir capacities must be at least 1"
#endif

#endif /* NADIR_CONFIG_H */
