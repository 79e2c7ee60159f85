/*
 * input.c - bounded text input of the `nadir` tool (input.h).
 *
 * One reader for every file: it reads raw bytes (no stdio line functions,
 * which cut a line at a NUL without saying so), splits them into lines
 * itself, and stops with a reason at the first byte that breaks a limit.
 * A pipe or fifo is polled before each read, so that one with no writer,
 * or a writer that stops, ends the run with a timeout instead of a hang.
 */
#include "input.h"

#include <errno.h>
#include <fcntl.h>
#include <float.h>
#include <math.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int in_open(const char *path, char *why, size_t why_len)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) {
        int e = errno;
        snprintf(why, why_len, "cannot open '%s': %s", path, strerror(e));
        return -e;
    }
    return fd;
}

const char *in_file_kind(mode_t m)
{
    if (S_ISLNK(m)) {
        return "a symbolic link";
    }
    if (S_ISDIR(m)) {
        return "a directory";
    }
    if (S_ISFIFO(m)) {
        return "a fifo";
    }
    if (S_ISCHR(m)) {
        return "a character device";
    }
    if (S_ISBLK(m)) {
        return "a block device";
    }
    if (S_ISSOCK(m)) {
        return "a socket";
    }
    return "not a regular file";
}

int in_init(in_t *r, int fd, FILE *fp, const in_limits_t *lim)
{
    struct stat st;
    r->fd = fd;
    r->fp = fp;
    r->timed = 0;
    r->lim = *lim;
    if (r->lim.max_line > IN_MAX_LINE) {
        r->lim.max_line = IN_MAX_LINE;
    }
    r->nbytes = 0;
    r->line = 0;
    r->err_line = 0;
    r->err_long = 0;
    r->rb = r->re = 0;
    r->eof = 0;
    r->why[0] = '\0';
    if (fd < 0) {
        return (fp != NULL) ? 0 : -EINVAL;
    }
    if (fstat(fd, &st) != 0) {
        int e = errno;
        snprintf(r->why, sizeof r->why, "cannot examine the input: %s", strerror(e));
        return -e;
    }
    if (S_ISREG(st.st_mode)) {
        if (st.st_size < 0 || (unsigned long long)st.st_size > r->lim.max_bytes) {
            snprintf(r->why, sizeof r->why,
                     "%lld bytes, more than the limit of %llu bytes",
                     (long long)st.st_size, r->lim.max_bytes);
            return -E2BIG;
        }
        return 0;
    }
    if (S_ISFIFO(st.st_mode)) {
        r->timed = 1;
        (void)clock_gettime(CLOCK_MONOTONIC, &r->t0);
        return 0;
    }
    snprintf(r->why, sizeof r->why, "%s%s, not a regular file or a pipe", in_file_kind(st.st_mode),
             isatty(fd) ? " (a terminal)" : "");
    return -EINVAL;
}

static long elapsed_ms(const struct timespec *t0)
{
    struct timespec t;
    (void)clock_gettime(CLOCK_MONOTONIC, &t);
    return (long)(t.tv_sec - t0->tv_sec) * 1000L + (long)(t.tv_nsec - t0->tv_nsec) / 1000000L;
}

/* Wait until fd has data or its writer is gone; 0 ready, -ETIMEDOUT or
 * -errno of poll (reason set). */
static int wait_ready(in_t *r)
{
    /* bound: each pass waits >= 1 ms of IN_TOTAL_MS, or is an EINTR */
    for (;;) {
        struct pollfd pfd;
        long left = IN_TOTAL_MS - elapsed_ms(&r->t0), wait = IN_IDLE_MS;
        int n;
        if (left <= 0) {
            snprintf(r->why, sizeof r->why,
                     "timeout: a pipe or fifo must deliver its input within %d s",
                     IN_TOTAL_MS / 1000);
            return -ETIMEDOUT;
        }
        if (wait > left) {
            wait = left;
        }
        pfd.fd = r->fd;
        pfd.events = POLLIN;
        pfd.revents = 0;
        n = poll(&pfd, 1, (int)wait);
        if (n > 0) {
            return 0;
        }
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            int e = errno;
            snprintf(r->why, sizeof r->why, "read error: %s", strerror(e));
            return -e;
        }
        if (wait == IN_IDLE_MS) {
            snprintf(r->why, sizeof r->why,
                     "timeout: no data for %d s from a pipe or fifo (no writer?)",
                     IN_IDLE_MS / 1000);
            return -ETIMEDOUT;
        }
    }
}

/* Refill raw; 0 (eof set at the end), or a negative errno value (reason
 * set). */
static int fill(in_t *r)
{
    ssize_t n;
    r->rb = r->re = 0;
    if (r->fd < 0) {
        size_t k = fread(r->raw, 1, sizeof r->raw, r->fp);
        if (k == 0) {
            if (ferror(r->fp)) {
                snprintf(r->why, sizeof r->why, "read error");
                return -EIO;
            }
            r->eof = 1;
        }
        n = (ssize_t)k;
    } else {
        /* bound: EINTR and EAGAIN repeat a wait that is bounded in time */
        for (;;) {
            if (r->timed) {
                int rc = wait_ready(r);
                if (rc != 0) {
                    return rc;
                }
            }
            n = read(r->fd, r->raw, sizeof r->raw);
            if (n >= 0) {
                break;
            }
            if (errno == EINTR || (r->timed && (errno == EAGAIN || errno == EWOULDBLOCK))) {
                continue;
            }
            {
                int e = errno;
                snprintf(r->why, sizeof r->why, "read error: %s", strerror(e));
                return -e;
            }
        }
        if (n == 0) {
            r->eof = 1;
        }
    }
    r->re = (size_t)n;
    r->nbytes += (unsigned long long)n;
    if (r->nbytes > r->lim.max_bytes) {
        snprintf(r->why, sizeof r->why, "more than the limit of %llu bytes", r->lim.max_bytes);
        return -E2BIG;
    }
    return 0;
}

int in_line(in_t *r, size_t *len)
{
    size_t n = 0;
    int any = 0;
    /* bound: lim.max_line + 1 bytes, then an error */
    for (;;) {
        char ch;
        if (r->rb == r->re) {
            if (r->eof) {
                break;
            }
            int rc = fill(r);
            if (rc != 0) {
                r->err_line = 0;
                return rc;
            }
            continue;
        }
        ch = r->raw[r->rb++];
        if (!any && r->line >= r->lim.max_lines) {
            r->err_line = r->line + 1;
            snprintf(r->why, sizeof r->why, "more than %lu lines", r->lim.max_lines);
            return -E2BIG;
        }
        any = 1;
        if (ch == '\n') {
            break;
        }
        if (ch == '\0') {
            r->err_line = r->line + 1;
            snprintf(r->why, sizeof r->why, "NUL byte (column %zu)", n + 1);
            return -EINVAL;
        }
        if (n >= r->lim.max_line) {
            r->err_line = r->line + 1;
            r->err_long = 1;
            snprintf(r->why, sizeof r->why, "line longer than %zu bytes", r->lim.max_line);
            return -E2BIG;
        }
        r->buf[n++] = ch;
    }
    if (!any) {
        return 0;
    }
    r->line++;
    r->buf[n] = '\0';
    *len = n;
    return 1;
}

num_class_t cli_number(const char *s, const char **end, double *out)
{
    char *e;
    double x;
    errno = 0;
    x = strtod(s, &e);
    if (end != NULL) {
        *end = e;
    }
    if (e == s) {
        return NUM_NOT_A_NUMBER;
    }
    if (!isfinite(x)) {
        return (errno == ERANGE) ? NUM_OVERFLOW : NUM_NOT_FINITE;
    }
    if ((errno == ERANGE && fabs(x) < 1.0) || (x != 0.0 && fabs(x) < DBL_MIN)) {
        return NUM_UNDERFLOW;
    }
    *out = x;
    return NUM_OK;
}

const char *cli_number_why(num_class_t c)
{
    switch (c) {
    case NUM_OK:
        return "a number";
    case NUM_NOT_A_NUMBER:
        return "not a number";
    case NUM_NOT_FINITE:
        return "not a finite number";
    case NUM_OVERFLOW:
        return "too large for a double (|x| > 1.7976931348623157e308)";
    default:
        return "too small: below the smallest normal double (2.2250738585072014e-308), "
               "a subnormal or underflow; write 0 for zero";
    }
}
