/*
 * nadir/version.h - the version of nadir, at compile time (macros) and at
 * run time (nadir_version()), so that a program can tell which library it
 * was built against and which one it runs with.
 *
 * The numbers follow semantic versioning: MAJOR changes break the API,
 * MINOR adds to it, PATCH fixes without changing it.  nadir.pc and the
 * CMake package config carry the same string.
 */
#ifndef NADIR_VERSION_H
#define NADIR_VERSION_H

#ifdef __cplusplus
extern "C" {
#endif

#define NADIR_VERSION_MAJOR 0
#define NADIR_VERSION_MINOR 1
#define NADIR_VERSION_PATCH 0
/** "MAJOR.MINOR.PATCH" of the macros above. */
#define NADIR_VERSION_STRING "0.1.0"
/** One integer that orders versions: MAJOR * 10000 + MINOR * 100 + PATCH. */
#define NADIR_VERSION_NUMBER \
    (NADIR_VERSION_MAJOR * 10000 + NADIR_VERSION_MINOR * 100 + NADIR_VERSION_PATCH)

/**
 * The version of the library linked in, "MAJOR.MINOR.PATCH" (a string
 * constant: never NULL, never to be freed).  Equal to NADIR_VERSION_STRING
 * when the headers and the library come from the same build.
 */
const char *nadir_version(void);

#ifdef __cplusplus
}
#endif

#endif /* NADIR_VERSION_H */
