/*
 * adapter_errno.h - the error convention of every adapter (the scenario
 * parser, the CLI, the wheel bus, the LCM bridge, the flight module), and
 * its one boundary with the core.
 *
 * The core returns nadir_status_t (nadir/status.h).  An adapter function
 * that can fail returns int: 0 on success (or the non-negative value its
 * header states: a count, a descriptor, 1 for "more"), and on failure a
 * negative errno value of <errno.h> that names the class of the failure:
 *   -EINVAL    an argument or an input that is malformed or invalid
 *   -ERANGE    a value outside the range its header states
 *   -E2BIG     more than a capacity or a size limit allows
 *   -EDOM      a computation whose result would leave the valid envelope
 *   -ETIMEDOUT, -EAGAIN, -ENOBUFS, -ENOTSUP, -EPERM, -EBADMSG, -EIO, ...
 *              as their names say; a failed system call passes its own
 *              errno on, negated
 * and changes nothing its header does not say it changes.  Where an
 * adapter fails because a core call refused, it returns that call's
 * status through nadir_adapter_errno, the only place the two conventions
 * meet (docs/conventions.md, "Errors").
 *
 * Header only; C99; the E* macros of <errno.h> only (never errno itself),
 * so the pure parts (the CAN codec and master) stay free of any OS.
 */
#ifndef NADIR_ADAPTER_ADAPTER_ERRNO_H
#define NADIR_ADAPTER_ADAPTER_ERRNO_H

#include <errno.h>

#include "nadir/status.h"

/**
 * The adapter's return value for a core status: 0 for NADIR_OK and
 * NADIR_LIMITED (the call was done; its flags say what limit applied),
 * -EINVAL for NADIR_EINVAL, -ERANGE for NADIR_ERANGE, -E2BIG for
 * NADIR_ELIMIT, -EDOM for NADIR_ERESULT, and -EINVAL for any other
 * negative value.
 */
static inline int nadir_adapter_errno(nadir_status_t st)
{
    switch (st) {
    case NADIR_EINVAL:
        return -EINVAL;
    case NADIR_ERANGE:
        return -ERANGE;
    case NADIR_ELIMIT:
        return -E2BIG;
    case NADIR_ERESULT:
        return -EDOM;
    default:
        return (int)st < 0 ? -EINVAL : 0;
    }
}

#endif /* NADIR_ADAPTER_ADAPTER_ERRNO_H */
