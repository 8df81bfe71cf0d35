/* The benchmark case of bench_realtime and bench_components: the embedded default case of `vtgear run`
 * (vtg_vehicle_default_case), 0.1 s settling, then the track, duration, speed, wheelset model and any registry
 * assignments of the command line. */
#ifndef VTG_BENCH_CASE_H
#define VTG_BENCH_CASE_H

#include <stdio.h>
#include <stdlib.h>
#include "vtgear/vtgear.h"

/* the whole of text as a positive finite number (a trailing character, NaN, inf or a value <= 0: 0) */
static int positive_number(const char *text, double *v)
{
  char *e;
  *v = strtod(text, &e);
  return e != text && !*e && *v > 0 && *v < 1e300;
}

typedef struct {
  const char *track, *wheelset;
  double speed_kmh, duration;
  int nset;
  char **set;
} bench_case;

static int make_run(vtg_context *ctx, vtg_params *p, const bench_case *c, int creep_policy, vtg_vehicle_run **run)
{
  char wm[64];
  snprintf(wm, sizeof wm, "wheelset.model=%s", c->wheelset);
  if (vtg_vehicle_default_case(p) || vtg_params_assign(p, "vehicle.run.settle=0.1") || vtg_params_assign(p, wm))
    return 1;
  if (vtg_params_set_text(p, "vehicle.run.track", c->track) || vtg_params_set(p, "vehicle.run.duration", c->duration) ||
      vtg_params_set(p, "vehicle.run.speed", c->speed_kmh / 3.6))
    return 1;
  if (creep_policy && vtg_params_assign(p, "vehicle.run.dt_policy=creep_limit")) return 1;
  for (int i = 0; i < c->nset; ++i)
    if (vtg_params_assign(p, c->set[i])) return 1;
  return vtg_vehicle_run_create(ctx, p, run) != VTG_OK;
}

#endif
