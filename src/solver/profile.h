/* CPU time per component of a system's evaluations (bench/vehicle/bench_components, docs/performance.md): off by
 * default; when on, the elements' evaluation, the components' evaluate, implicit and commit calls, and the whole
 * right-hand side are timed with CLOCK_MONOTONIC (about 20 ns per reading, two per timed call). Internal: for
 * benchmarks and white-box tests, not part of the C ABI. */
#ifndef VTG_SOLVER_PROFILE_H
#define VTG_SOLVER_PROFILE_H

#include <stddef.h>
#include "vtgear/system.h"

/* One row of the profile: seconds accumulated since vtg__system_profile_enable. */
typedef struct vtg__profile_row {
  char name[64]; /* the component's name (cut to 63 bytes), or a group: "elements (springs, dampers, stops,
                    callbacks)", "linear part, 1/M, finite check" */
  double eval_s, implicit_s, commit_s;
} vtg__profile_row;

/* Start (on = 1: counters zeroed) or stop (on = 0: counters kept) timing. */
int vtg__system_profile_enable(vtg_system *sys, int on);

/* The rows (every component, then the two groups) into rows[0 .. cap); returns how many there are (may exceed cap).
 * *rhs_s: the whole right-hand side evaluations, seconds. */
size_t vtg__system_profile_rows(const vtg_system *sys, vtg__profile_row *rows, size_t cap, double *rhs_s);

/* now, seconds (CLOCK_MONOTONIC) */
double vtg__profile_now(void);

#endif
