/*
 * version.c - the version of the library linked in (nadir/version.h).
 */
#include "nadir/version.h"

const char *nadir_version(void)
{
    return NADIR_VERSION_STRING;
}
