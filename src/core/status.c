/*
 * status.c - names of status codes (nadir/status.h).
 */
#include "nadir/status.h"

const char *nadir_status_str(int status)
{
    switch (status) {
    case NADIR_OK:
        return "OK";
    case NADIR_LIMITED:
        return "LIMITED";
    case NADIR_EINVAL:
        return "EINVAL";
    case NADIR_ERANGE:
        return "ERANGE";
    case NADIR_ELIMIT:
        return "ELIMIT";
    case NADIR_ERESULT:
        return "ERESULT";
    default:
        return "unknown status";
    }
}
