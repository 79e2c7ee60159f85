/*
 * step_kind.h - what kind of step a nadir_prop_step was, from the orbit
 * integrator's memory (in the propagator) before and after it: the same
 * classification for the host benchmark (bench/bench.c) and the boards'
 * (sim/target/bench.c).
 */
#ifndef NADIR_BENCH_STEP_KIND_H
#define NADIR_BENCH_STEP_KIND_H

#include <stdint.h>

#include "nadir/nadir.h"

/* What step_kind compares of the integrator's memory. */
typedef struct {
    int64_t q_k, e_k, pre_k;
    uint32_t q_valid, e_valid, valid, substeps, next_phase, pre_part;
    int32_t field_m;
} step_mark_t;

static inline void step_mark(const nadir_prop_t *p, step_mark_t *m)
{
    const nadir_orbit_memory_t *o = &p->work.memory;
    m->q_k = o->q_k;
    m->e_k = o->e_k;
    m->pre_k = o->pre_k;
    m->q_valid = o->q_valid;
    m->e_valid = o->e_valid;
    m->valid = o->valid;
    m->substeps = o->substeps;
    m->next_phase = o->next_phase;
    m->pre_part = o->pre_part;
    m->field_m = p->work.field.m;
}

/* "start", "refresh", "node", "ahead", "prepare" or "plain": the step from
 * the mark before it to the propagator p and state s after it. */
static inline const char *step_kind(const step_mark_t *before, const nadir_prop_t *p,
                                    const nadir_state_t *s)
{
    step_mark_t after;
    step_mark(p, &after);
    if ((s->flags & NADIR_FLAG_ORBIT_START) != 0) {
        return "start";
    }
    if (before->q_k != after.q_k || before->e_k != after.e_k
        || before->q_valid != after.q_valid || before->e_valid != after.e_valid) {
        return "refresh";
    }
    if (after.valid && after.substeps > 0) {
        return "node";
    }
    if (before->next_phase != after.next_phase || before->field_m != after.field_m) {
        return "ahead";
    }
    if (before->pre_part != after.pre_part || before->pre_k != after.pre_k) {
        return "prepare";
    }
    return "plain";
}

#endif /* NADIR_BENCH_STEP_KIND_H */
