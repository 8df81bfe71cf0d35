/* The step-by-step oscillation of the creep forces on the slab track (docs/timestep.md §3): the RMS of the second
 * difference / 4 of the left lateral wheel-rail force of wheelset 1 over the rows of an executed run (the period-2
 * part), N. NAN when the channel is missing or the run has fewer than 10 rows. */
#ifndef VTG_TESTS_CREEP_CHATTER_H
#define VTG_TESTS_CREEP_CHATTER_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vtgear/vtgear.h"

static inline double vtg_test_creep_chatter(vtg_vehicle_run *run)
{
  size_t nc = vtg_vehicle_run_channel_count(run), rows = vtg_vehicle_run_rows(run), col = nc;
  for (size_t c = 0; c < nc; ++c)
    if (strcmp(vtg_vehicle_run_channel_name(run, c), "wheel_left_lat_force_N") == 0) col = c;
  double out = NAN, *d = malloc(rows * nc * sizeof *d);
  if (col < nc && rows >= 10 && d && !vtg_vehicle_run_channels(run, d, rows * nc)) {
    double s = 0.0;
    for (size_t i = 2; i < rows; ++i) {
      double e = 0.25 * (d[i * nc + col] - 2.0 * d[(i - 1) * nc + col] + d[(i - 2) * nc + col]);
      s += e * e;
    }
    out = sqrt(s / (double)(rows - 2));
  }
  free(d);
  return out;
}

#endif
