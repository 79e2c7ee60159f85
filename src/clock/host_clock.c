/*
 * host_clock.c - the host's clocks in seconds (host_clock.h).
 */
#include "host_clock.h"

#include <time.h>

static double seconds(clockid_t id)
{
    struct timespec ts;
    if (clock_gettime(id, &ts) != 0) {
        return 0.0;
    }
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

double nadir_clock_thread_cpu_s(void)
{
    return seconds(CLOCK_THREAD_CPUTIME_ID);
}

double nadir_clock_process_cpu_s(void)
{
    return seconds(CLOCK_PROCESS_CPUTIME_ID);
}

double nadir_clock_mono_s(void)
{
    return seconds(CLOCK_MONOTONIC);
}
