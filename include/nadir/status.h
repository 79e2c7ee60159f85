/*
 * nadir/status.h - status codes returned by nadir functions, and the flags
 * that report limits reached while a call still succeeded.
 */
#ifndef NADIR_STATUS_H
#define NADIR_STATUS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/**
 * Result of a nadir call that can fail.  Zero and positive values mean the
 * call did its work; negative values mean it changed nothing.
 */
typedef enum {
    NADIR_OK = 0,          /**< done */
    NADIR_LIMITED = 1,     /**< done, but a limit was reached: see the flags */
    NADIR_EINVAL = -1,     /**< invalid argument: NULL, NaN/Inf, malformed */
    NADIR_ERANGE = -2,     /**< argument outside the model's valid range */
    NADIR_ELIMIT = -3,     /**< the request exceeds a compile-time capacity */
    NADIR_ERESULT = -4     /**< the result would leave the input envelope
                                (nadir/envelope.h: non-finite, a rate, speed
                                or distance beyond its limit); nothing was
                                written */
} nadir_status_t;

/*
 * Flags (bit mask, uint32_t).  A step clears the per-step flags of the
 * state it advances and sets those that applied to that step.
 */
/** The sub-step count was capped at NADIR_MAX_SUBSTEPS: sub-steps turned
 *  the body by more than NADIR_SUBSTEP_ANGLE_RAD. */
#define NADIR_FLAG_SUBSTEP_CAP      UINT32_C(0x0001)
/** A commanded wheel motor torque exceeded its limit and was clamped. */
#define NADIR_FLAG_WHEEL_TORQUE_CLAMP UINT32_C(0x0002)
/** A wheel was at its speed limit: torque pushing it further was withheld. */
#define NADIR_FLAG_WHEEL_SPEED_LIMIT  UINT32_C(0x0004)
/** The epoch lies past the validity date of the leap-second table. */
#define NADIR_FLAG_LEAP_TABLE_EXPIRED UINT32_C(0x0008)

/** The space-weather flux was outside the density tables: the nearest
 *  table was used. */
#define NADIR_FLAG_ATMOS_FLUX_CLAMP   UINT32_C(0x0010)
/** Information, not a limit: the orbit integrator (re)started its history
 *  in this step (first step without nadir_prop_start, a state changed from
 *  outside, another force model, or a step longer than NADIR_MAX_SUBSTEPS
 *  integrator steps). */
#define NADIR_FLAG_ORBIT_START        UINT32_C(0x0100)
/** The flags that are limits: a step that raises one returns
 *  NADIR_LIMITED. */
#define NADIR_FLAGS_LIMITS (NADIR_FLAG_SUBSTEP_CAP | NADIR_FLAG_WHEEL_TORQUE_CLAMP \
                            | NADIR_FLAG_WHEEL_SPEED_LIMIT \
                            | NADIR_FLAG_LEAP_TABLE_EXPIRED \
                            | NADIR_FLAG_ATMOS_FLUX_CLAMP)

/** Short, static, human-readable name of a status code ("EINVAL", ...). */
const char *nadir_status_str(int status);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_STATUS_H */
