/*
 * input.h - bounded text input of the `nadir` tool (ground side: uses
 * POSIX I/O): every file the tool reads goes through one reader that stops,
 * with a reason, at a size limit, a line-length limit, a line-count limit,
 * a NUL byte, or a time limit on a pipe or fifo.  Limits: docs/cli.md.
 */
#ifndef NADIR_SCENARIO_INPUT_H
#define NADIR_SCENARIO_INPUT_H

#include <stddef.h>
#include <sys/types.h>
#include <stdio.h>
#include <time.h>

/** Longest line any reader can be asked to keep, bytes. */
#define IN_MAX_LINE 4096
/** A pipe or fifo that delivers no byte for this long is given up, ms. */
#define IN_IDLE_MS 5000
/** A pipe or fifo must deliver its whole input within this time, ms. */
#define IN_TOTAL_MS 60000
/** Length of a reason (in_t.why), bytes. */
#define IN_WHY_LEN 160

/** What to accept from one input. */
typedef struct {
    size_t max_line;               /* bytes of a line, without its '\n' */
    unsigned long max_lines;       /* lines */
    unsigned long long max_bytes;  /* bytes of the whole input */
} in_limits_t;

/** A reader (caller-owned; about 70 kB: allocate it). */
typedef struct {
    int fd;                        /* -1: read through fp (no descriptor) */
    FILE *fp;
    int timed;                     /* a pipe or fifo: poll, bounded in time */
    in_limits_t lim;
    unsigned long long nbytes;     /* bytes read so far */
    unsigned long line;            /* lines returned so far */
    unsigned long err_line;        /* line of the error, 0 if none applies */
    int err_long;                  /* 1: the error is a line over max_line */
    struct timespec t0;            /* when reading started (timed only) */
    size_t rb, re;                 /* unread part of raw */
    int eof;
    char why[IN_WHY_LEN];          /* the reason of the last error */
    char raw[65536];
    char buf[IN_MAX_LINE + 1];
} in_t;

/**
 * Open path for reading without blocking on a fifo that has no writer and
 * without taking a terminal as controlling one.  Returns the descriptor,
 * or the negative errno value of open(2) with the reason in why.
 */
int in_open(const char *path, char *why, size_t why_len);

/**
 * Start reading from fd (fp may be NULL), or from fp alone when fd < 0
 * (a memory stream).  The descriptor must be a regular file within
 * lim->max_bytes, or a pipe or fifo; a directory, a device, a terminal or
 * a socket is refused.  Returns 0, or with the reason in r->why: -EINVAL
 * (not a regular file or a pipe, or no input given), -E2BIG (a file above
 * lim->max_bytes), the negative errno value of fstat(2).
 */
int in_init(in_t *r, int fd, FILE *fp, const in_limits_t *lim);

/**
 * The next line, without its '\n', NUL-terminated, in r->buf.  Returns 1
 * and its length through len, 0 at the end of the input, or a negative
 * errno value (reason in r->why, its line in r->err_line, 0 if none
 * applies): -EINVAL a NUL byte; -E2BIG a line longer than lim.max_line,
 * more than lim.max_lines lines or lim.max_bytes bytes; -ETIMEDOUT a pipe
 * or fifo too slow; -EIO or the errno of read(2) or poll(2).
 */
int in_line(in_t *r, size_t *len);

/** What a path that exists and is not a regular file is, for a message
 *  ("a symbolic link", "a fifo", "a character device", ...). */
const char *in_file_kind(mode_t m);

/** How a text became a number (cli_number). */
typedef enum {
    NUM_OK = 0,
    NUM_NOT_A_NUMBER,   /* nothing, or something after the number */
    NUM_NOT_FINITE,     /* nan or inf written as such */
    NUM_OVERFLOW,       /* finite text beyond the largest double */
    NUM_UNDERFLOW       /* non-zero text below the smallest normal double */
} num_class_t;

/**
 * strtod at s, strictly: returns the class and, for NUM_OK, the value in
 * *out; *end (may be NULL) is where the number's text ends.  The caller
 * checks what follows it.
 */
num_class_t cli_number(const char *s, const char **end, double *out);

/** A short reason for a class other than NUM_OK ("too large for a double"). */
const char *cli_number_why(num_class_t c);

#endif /* NADIR_SCENARIO_INPUT_H */
