/* Running stability of the motor car on the slab track (docs/vehicle.md §6.0: "stable running, no hunting, at 350 km/h"):
 * the car with its transmission (rigid wheelsets, paper Table 3) on the default case's slab track, every
 * wheelset displaced 3 mm laterally at the static start; prints the largest lateral displacement of wheelset
 * 1 (relative to the rail's lateral deflection under it is not subtracted: the rail moves by tens of um) per
 * 0.5 s window. Stable = the windows' maxima fall. White-box (links vtgear_testing; the model is the test
 * fixture of tests/vehicle). Takes a minute of CPU per simulated 4 s.
 *
 * usage: stability_slab [SPEED_KMH [SECONDS [OFFSET_M [key=value ...]]]]   (defaults 350 3 0.003) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vtgear/vtgear.h"
#include "vehicle/vehicle_internal.h"
#include "vehicle/model_fixture.h"

int main(int argc, char **argv)
{
  const double V = (argc > 1 ? atof(argv[1]) : 350.0) / 3.6, T = argc > 2 ? atof(argv[2]) : 3.0;
  const double y0 = argc > 3 ? atof(argv[3]) : 0.003, win = 0.5;
  vtg_context *ctx = NULL;
  vtg_params *p = NULL;
  if (vtg_context_create(&ctx) || vtg_params_create(ctx, &p) || vtg_vehicle_default_case(p)) return 1;
  vtg_params_set(p, "vehicle.run.speed", V);
  for (int i = 4; i < argc; ++i) {
    char key[128];
    const char *eq = strchr(argv[i], '=');
    if (!eq || (size_t)(eq - argv[i]) >= sizeof key) return 2;
    memcpy(key, argv[i], (size_t)(eq - argv[i]));
    key[eq - argv[i]] = 0;
    if (vtg_params_set_text(p, key, eq + 1)) {
      fprintf(stderr, "%s\n", vtg_context_last_message(ctx));
      return 2;
    }
  }
  model m;
  if (fixture_build(ctx, p, V, FIXTURE_SLAB_TRACK, 1, &m)) return 1;
  size_t n = vtg_system_dof_count(m.sys);
  double *q = calloc(n, sizeof *q);
  if (fixture_static_start(&m, q, NULL)) return 1;
  vtg__vehicle_transmission_start(m.tr, q, n);
  for (int j = 0; j < 4; ++j) q[m.car.wheelset[j] + 1] = y0;
  vtg_system_set_state(m.sys, 0.0, q, NULL);
  vtg_integrator *it = NULL;
  if (vtg_integrator_create(ctx, p, m.sys, &it)) {
    fprintf(stderr, "%s\n", vtg_context_last_message(ctx));
    return 1;
  }
  double dt = 0;
  vtg_params_get(p, "solver.dt", &dt);
  size_t iy, ib, ic;
  vtg_system_find_dof(m.sys, "wheelset1.y", &iy);
  vtg_system_find_dof(m.sys, "bogie1.y", &ib);
  vtg_system_find_dof(m.sys, "carbody.y", &ic);
  const size_t nw = (size_t)(T / win + 0.5), steps = (size_t)(T / dt + 0.5);
  double *amp = calloc(3 * nw, sizeof *amp);
  clock_t c0 = clock();
  int rc = 0;
  for (size_t k = 1; k <= steps && !rc; ++k) {
    if (k % 200 == 1 && (rc = vtg_wheel_rail_coupling_follow(m.wr, m.sys, NULL))) break;
    if ((rc = vtg_integrator_step(it))) break;
    vtg_system_get_state(m.sys, NULL, q, NULL);
    size_t w = (size_t)(k * dt / win);
    if (w >= nw) w = nw - 1;
    const size_t idx[3] = {iy, ib, ic};
    for (int c = 0; c < 3; ++c)
      if (fabs(q[idx[c]]) > amp[3 * w + c]) amp[3 * w + c] = fabs(q[idx[c]]);
  }
  if (rc) printf("failed: %s\n", vtg_context_last_message(ctx));
  printf("speed %.1f km/h, offset %.3f mm, %.2f s simulated, %.1f s CPU\n", V * 3.6, 1e3 * y0, T,
         (double)(clock() - c0) / CLOCKS_PER_SEC);
  printf("window_s  wheelset1_y_max_mm  bogie1_y_max_mm  carbody_y_max_mm\n");
  for (size_t w = 0; w < nw; ++w)
    printf("%4.1f-%4.1f  %8.4f  %8.4f  %8.4f\n", w * win, (w + 1) * win, 1e3 * amp[3 * w], 1e3 * amp[3 * w + 1],
           1e3 * amp[3 * w + 2]);
  free(amp);
  free(q);
  vtg_integrator_destroy(it);
  fixture_destroy(&m);
  vtg_params_destroy(p);
  vtg_context_destroy(ctx);
  return rc ? 1 : 0;
}
