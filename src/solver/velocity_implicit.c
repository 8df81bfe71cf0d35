/* The components' linearly-implicit correction of the accelerations (src/solver/component.h, ops->implicit):
 * Zhai's method calls it after each evaluation so that stiff damping inside a component (the wheel-rail creep
 * forces on the rail head's modal mass, docs/timestep.md §8) does not set the step. */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "solver/component.h"
#include "solver/profile.h"
#include "solver/system_impl.h"

int vtg__builder_component_implicit(vtg_system_builder *b, size_t index, vtg_component_implicit_fn fn)
{
  static const char *f = "vtg__builder_component_implicit";
  if (!b || !fn) return vtg__fail(b ? b->m.ctx : NULL, VTG_E_INVALID_ARG, "%s: NULL builder or function", f);
  if (b->built) return vtg__fail(b->m.ctx, VTG_E_STATE, "%s: the system is already built", f);
  if (index >= b->m.n_el || b->m.el[index].kind != VTG__EL_COMPONENT)
    return vtg__fail(b->m.ctx, VTG_E_INVALID_ARG, "%s: element %zu is not a component", f, index);
  b->m.el[index].implicit = fn;
  return VTG_OK;
}

int vtg__system_implicit(vtg_system *sys, double t, const double *q, const double *qd, double dt, double *qdd,
                         const char *func)
{
  const vtg__model *m = &sys->m;
  for (size_t i = 0; i < m->n_el; ++i) {
    vtg__element *e = &m->el[i];
    if (e->kind != VTG__EL_COMPONENT || !e->implicit) continue;
    vtg_component_eval ev;
    memset(&ev, 0, sizeof ev);
    ev.t = t;
    ev.n_dof = m->n_dof;
    ev.q = q;
    ev.qd = qd;
    ev.out = e->n_out ? sys->out + e->out0 : NULL;
    int before = m->ctx->last_error;
    m->ctx->last_error = VTG_OK;
    const double t0 = sys->prof_on ? vtg__profile_now() : 0.0;
    int rc = e->implicit(e->self, m->ctx, &ev, sys->inv_mass, dt, qdd);
    if (sys->prof_on) sys->prof[3 * i + 1] += vtg__profile_now() - t0;
    if (rc != VTG_OK) {
      if (m->ctx->last_error == VTG_OK)
        vtg__fail(m->ctx, rc, "%s: component '%s' implicit update failed (status %d) at t = %.9g s", func, e->name, rc, t);
      return rc;
    }
    m->ctx->last_error = before;
  }
  return VTG_OK;
}
