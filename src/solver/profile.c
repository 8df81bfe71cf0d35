/* CPU time per component of a system's evaluations (profile.h). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "solver/profile.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "core/internal.h"
#include "solver/system_impl.h"

double vtg__profile_now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int vtg__system_profile_enable(vtg_system *sys, int on)
{
  if (!sys) return vtg__fail(NULL, VTG_E_INVALID_ARG, "vtg__system_profile_enable: sys is NULL");
  if (on) {
    const size_t n = 3 * sys->m.n_el + 2; /* per element 3, then the right-hand side and the elements' loop */
    if (!sys->prof) {
      sys->prof = vtg__calloc(sys->m.ctx, n, sizeof(double));
      if (!sys->prof) return VTG_E_NOMEM;
    }
    memset(sys->prof, 0, n * sizeof(double));
  }
  sys->prof_on = on != 0;
  return VTG_OK;
}

static vtg__profile_row row(const char *name, double e, double i, double c)
{
  vtg__profile_row r = {"", e, i, c};
  snprintf(r.name, sizeof r.name, "%s", name ? name : "");
  return r;
}

size_t vtg__system_profile_rows(const vtg_system *sys, vtg__profile_row *rows, size_t cap, double *rhs_s)
{
  if (rhs_s) *rhs_s = 0.0;
  if (!sys || !sys->prof) return 0;
  const vtg__model *m = &sys->m;
  const double *p = sys->prof, *tot = p + 3 * m->n_el; /* [0] rhs, [1] elements loop */
  size_t n = 0;
  double comp = 0.0;
  for (size_t i = 0; i < m->n_el; ++i) {
    if (m->el[i].kind != VTG__EL_COMPONENT) continue;
    comp += p[3 * i];
    if (n < cap) rows[n] = row(m->el[i].name, p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    ++n;
  }
  if (n < cap) rows[n] = row("elements (springs, dampers, stops, callbacks)", tot[1] - comp, 0.0, 0.0);
  ++n;
  if (n < cap) rows[n] = row("linear part, 1/M, finite check", tot[0] - tot[1], 0.0, 0.0);
  ++n;
  if (rhs_s) *rhs_s = tot[0];
  return n;
}
