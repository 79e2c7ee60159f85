/*
 * host_clock.h - the host's clocks, in seconds, for the programs that
 * measure themselves (nadir-fsw, nadir-ctrl, nadir-sil and their tests).
 *
 * A module of its own so that a program that only wants a clock depends on
 * nothing else: POSIX clock_gettime, no state.  Flight logic never reads a
 * clock behind its caller's back; these are for the programs' main loops,
 * deadlines and CPU figures.  The functions cannot fail on the clocks used
 * (CLOCK_MONOTONIC, CLOCK_THREAD_CPUTIME_ID and CLOCK_PROCESS_CPUTIME_ID
 * exist on every POSIX.1-2008 system with the Thread CPU-Time option); if
 * the call fails anyway they return 0.
 */
#ifndef NADIR_CLOCK_HOST_CLOCK_H
#define NADIR_CLOCK_HOST_CLOCK_H

/** CPU time of the calling thread, s. */
double nadir_clock_thread_cpu_s(void);
/** CPU time of the process, s. */
double nadir_clock_process_cpu_s(void);
/** Monotonic wall clock, s (arbitrary origin). */
double nadir_clock_mono_s(void);

#endif /* NADIR_CLOCK_HOST_CLOCK_H */
