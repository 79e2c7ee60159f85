/*
 * fuzz_scenario.c - libFuzzer target: the scenario-file parser of
 * `nadir propagate` (src/scenario/scenario.c), from arbitrary bytes.
 *
 * The input is handed to scn_parse as the file's content (fmemopen).  The
 * parser must return 0 or -1 without a memory error, a leak or undefined
 * behaviour, and a scenario it accepts must survive its first steps: a
 * parse that succeeds promises that the first step does not fail.
 * Inputs that name a gravity_file by an absolute path or through ".." are
 * skipped (the fuzzer reads no file outside tests/fuzz/data, whose
 * small.gfc relative names resolve to).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario.h"

#ifndef FUZZ_DATA_DIR
#define FUZZ_DATA_DIR "tests/fuzz/data"
#endif

/** Steps run on an accepted scenario. */
#define FUZZ_STEPS 3

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size);

static int unsafe_path(const unsigned char *data, size_t size)
{
    const char key[] = "gravity_file";
    size_t i, j;
    for (i = 0; i + sizeof key - 1 <= size; i++) {
        if (memcmp(data + i, key, sizeof key - 1) != 0) {
            continue;
        }
        for (j = i + sizeof key - 1; j < size && data[j] != '\n'; j++) {
            if (data[j] == '/' || (data[j] == '.' && j + 1 < size && data[j + 1] == '.')) {
                return 1;
            }
        }
    }
    return 0;
}

int LLVMFuzzerTestOneInput(const unsigned char *data, size_t size)
{
    static scn_t s;
    static FILE *devnull;
    FILE *in;
    int rc, k;
    if (size == 0 || unsafe_path(data, size)) {
        return 0;
    }
    if (devnull == NULL) {
        devnull = fopen("/dev/null", "w");
        if (devnull == NULL) {
            abort();
        }
    }
    in = fmemopen((void *)(size_t)data, size, "r");
    if (in == NULL) {
        return 0;
    }
    rc = scn_parse(in, FUZZ_DATA_DIR "/fuzz.scn", &s, devnull);
    fclose(in);
    if (rc != 0 && rc != -EINVAL) {   /* scn_parse: -EINVAL for any refusal */
        abort();
    }
    if (rc == 0) {
        nadir_prop_t p;
        nadir_state_t st;
        nadir_env_t work;
        const nadir_env_t *env;
        if (nadir_prop_init(&p, &s.sc, &s.cfg) != NADIR_OK
            || nadir_state_init(&st, &p, s.t0, s.r_icrf_m, s.v_icrf_m_s, s.q_icrf_body,
                                s.w_body_rad_s, s.wheel_speed_rad_s) != NADIR_OK) {
            abort();     /* accepted, yet the propagator refuses it */
        }
        for (k = 0; k < FUZZ_STEPS && k < s.n_steps; k++) {
            if (scn_env(&s, &st, &work, &env) != 0) {
                break;
            }
            if (nadir_prop_step(&p, &st, env, &s.cmd, s.step_s) < 0) {
                if (k == 0) {
                    abort();   /* the first step was promised */
                }
                break;
            }
        }
    }
    return 0;
}
