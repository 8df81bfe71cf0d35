/* The wheel-rail coupling (include/vtgear/coupling.h, docs/vehicle.md §5.1): wheelsets of a coupled system on a
 * track through the contact element of src/contact/wheel_rail.c. This file: the object, its wheelsets and the
 * choice of track; the forces are in coupling_eval.c, the slab track's rail in coupling_slab.c, the flexible
 * wheelset's contact points in coupling_flex.c, the static start in coupling_statics.c, the creep-damping step
 * limit in creep_step.c. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact/coupling_internal.h"
#include "core/internal.h"
#include "params/param_def.h"
#include "vtgear/track.h"
#include "vtgear/wheelset.h"

/* The contact element from contact.wheel.profile / contact.rail.profile: a standard name or a file path
 * (docs/contact.md: the paper's LMA wheel comes as a file). The table is built once (the costly part); the
 * wheelsets get copies. */
static int make_contact(vtg_context *ctx, const vtg_params *p, const char *func, vtg_wheel_rail **out)
{
  *out = NULL;
  const char *wname = vtg__param_text(p, "contact.wheel.profile"), *rname = vtg__param_text(p, "contact.rail.profile");
  if (!wname || !rname)
    return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: cannot read contact.wheel.profile / contact.rail.profile", func);
  vtg_profile *wp = NULL, *rp = NULL;
  vtg_contact_geometry *geom = NULL;
  int rc = vtg_profile_create(ctx, p, VTG_PROFILE_WHEEL, wname, &wp);
  if (!rc) rc = vtg_profile_create(ctx, p, VTG_PROFILE_RAIL, rname, &rp);
  if (!rc) rc = vtg_contact_geometry_create(ctx, p, wp, rp, &geom);
  if (!rc) rc = vtg_wheel_rail_create(ctx, p, geom, out);
  vtg_contact_geometry_destroy(geom);
  vtg_profile_destroy(wp);
  vtg_profile_destroy(rp);
  return rc;
}

int vtg_wheel_rail_coupling_create(vtg_context *ctx, const vtg_params *params, double speed, double wheel_radius,
                                   vtg_wheel_rail_coupling **out)
{
  static const char *func = "vtg_wheel_rail_coupling_create";
  if (out) *out = NULL;
  VTG__REQUIRE_CTX(ctx);
  int rc = vtg__check_ptr(ctx, params, func, "params");
  if (!rc) rc = vtg__check_ptr(ctx, out, func, "out");
  if (!rc) rc = vtg__check_positive(ctx, speed, func, "speed");
  if (!rc) rc = vtg__check_positive(ctx, wheel_radius, func, "wheel_radius");
  if (rc) return rc;
  vtg_wheel_rail_coupling *c = vtg__calloc(ctx, 1, sizeof *c);
  if (!c) return VTG_E_NOMEM;
  c->ctx = ctx;
  c->speed = speed;
  c->r0 = wheel_radius;
  /* the first wheelset takes this element, the others copies of it */
  if ((rc = make_contact(ctx, params, func, &c->ws[0].e))) {
    vtg_wheel_rail_coupling_destroy(c);
    return rc;
  }
  *out = c;
  return VTG_OK;
}

void vtg_wheel_rail_coupling_destroy(vtg_wheel_rail_coupling *c)
{
  if (!c) return;
  for (size_t j = 0; j < VTG__COUPLING_MAX_WS; ++j) {
    vtg_wheel_rail_destroy(c->ws[j].e);
    vtg__flex_contact_free(&c->ws[j].flex);
  }
  vtg_irregularity_destroy(c->irr);
  vtg__free(c->wf);
  vtg__free(c->tw);
  vtg__free(c->names);
  vtg__free(c);
}

int vtg_wheel_rail_coupling_add_wheelset(vtg_wheel_rail_coupling *c, vtg_system_builder *b,
                                         const vtg_coupling_wheelset *w)
{
  static const char *func = "vtg_wheel_rail_coupling_add_wheelset";
  if (!c) return VTG_E_INVALID_ARG;
  vtg_context *ctx = c->ctx;
  int rc = vtg__check_ptr(ctx, b, func, "b");
  if (!rc) rc = vtg__check_ptr(ctx, w, func, "w");
  if (!rc) rc = vtg__check_ptr(ctx, w->name, func, "w->name");
  if (!rc) rc = vtg__check_ptr(ctx, w->body, func, "w->body");
  if (!rc) rc = vtg__check_finite(ctx, w->x0, func, "w->x0");
  if (!rc) rc = vtg__check_finite(ctx, w->cgy, func, "w->cgy");
  if (!rc) rc = vtg__check_positive(ctx, w->load_left, func, "w->load_left");
  if (!rc) rc = vtg__check_positive(ctx, w->load_right, func, "w->load_right");
  if (rc) return rc;
  if (c->rail_kind != VTG__RAIL_NONE)
    return vtg__fail(ctx, VTG_E_STATE, "%s: the track is added already; add every wheelset first", func);
  if (c->nws >= VTG__COUPLING_MAX_WS)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: at most %d wheelsets per coupling", func, VTG__COUPLING_MAX_WS);
  if (strlen(w->name) + 16 > VTG__COUPLING_NAME)
    return vtg__fail(ctx, VTG_E_RANGE, "%s: name '%s' too long (at most %d characters)", func, w->name,
                     VTG__COUPLING_NAME - 16);
  char dof[128];
  snprintf(dof, sizeof dof, "%s.x", w->body);
  vtg__coupling_ws *s = &c->ws[c->nws];
  if (vtg_system_builder_find_dof(b, dof, &s->first))
    return vtg__fail(ctx, VTG_E_UNKNOWN_KEY, "%s: no body '%s' (DOF %s) in the builder", func, w->body, dof);
  s->n = w->flex ? vtg_wheelset_dof_count(w->flex) : 6;
  if (s->n < 6 || s->n > VTG__COUPLING_MAX_WS_DOFS || s->first + s->n > vtg_system_builder_dof_count(b))
    return vtg__fail(ctx, VTG_E_RANGE, "%s: wheelset '%s' has %zu coordinates from DOF %zu (6..%d registered)", func,
                     w->body, s->n, s->first, VTG__COUPLING_MAX_WS_DOFS);
  if (c->nws > 0 && (rc = vtg_wheel_rail_copy(c->ws[0].e, &s->e))) return rc;
  s->c = c;
  snprintf(s->name, sizeof s->name, "%s", w->name);
  s->x0 = w->x0;
  s->cgy = w->cgy;
  s->load[0] = w->load_left;
  s->load[1] = w->load_right;
  s->absolute_spin = w->absolute_spin != 0;
  if (w->flex && (rc = vtg__flex_contact_init(ctx, &s->flex, w->flex, s->absolute_spin ? 0.0 : c->speed / c->r0,
                                              w->cgy))) {
    vtg__flex_contact_free(&s->flex);
    if (c->nws > 0) {
      vtg_wheel_rail_destroy(s->e);
      s->e = NULL;
    }
    return rc;
  }
  if (s->n > c->ws_n_max) c->ws_n_max = s->n;
  ++c->nws;
  return VTG_OK;
}

static int check_track_call(vtg_wheel_rail_coupling *c, vtg_system_builder *b, const char *func)
{
  if (!c) return VTG_E_INVALID_ARG;
  int rc = vtg__check_ptr(c->ctx, b, func, "b");
  if (rc) return rc;
  if (c->nws == 0) return vtg__fail(c->ctx, VTG_E_STATE, "%s: no wheelset added", func);
  if (c->rail_kind != VTG__RAIL_NONE) return vtg__fail(c->ctx, VTG_E_STATE, "%s: a track is added already", func);
  return VTG_OK;
}

int vtg_wheel_rail_coupling_add_slab_track(vtg_wheel_rail_coupling *c, vtg_system_builder *b,
                                           const vtg_params *params, const char *name)
{
  static const char *func = "vtg_wheel_rail_coupling_add_slab_track";
  int rc = check_track_call(c, b, func);
  if (!rc) rc = vtg__check_ptr(c->ctx, params, func, "params");
  if (!rc) rc = vtg__check_ptr(c->ctx, name, func, "name");
  if (rc) return rc;
  if (strlen(name) >= sizeof c->track_name) return vtg__fail(c->ctx, VTG_E_RANGE, "%s: track name too long", func);
  double spec = 0.0, rough = 0.0;
  if ((rc = vtg__param_get(params, "track.irregularity.spectrum", &spec))) return rc;
  if ((rc = vtg__param_get(params, "track.roughness.spectrum", &rough))) return rc;
  /* spectrum 0 = none for both: the design geometry */
  if ((spec != 0.0 || rough != 0.0) && (rc = vtg_irregularity_create(c->ctx, params, &c->irr))) return rc;
  /* the track inside the system (its modal block, linear parts, stiffness hints and fastener component) */
  const size_t before = vtg_system_builder_dof_count(b);
  size_t first = 0;
  if ((rc = vtg_track_add_to_system(b, params, name, &first))) return rc;
  snprintf(c->track_name, sizeof c->track_name, "%s", name);
  c->rail = (vtg_rail_interface){vtg__coupling_slab_state, vtg__coupling_slab_load, c, first,
                                 vtg_system_builder_dof_count(b) - before};
  c->rail_kind = VTG__RAIL_SLAB;
  return vtg__coupling_add_component(c, b);
}

int vtg_wheel_rail_coupling_add_rigid_track(vtg_wheel_rail_coupling *c, vtg_system_builder *b)
{
  int rc = check_track_call(c, b, "vtg_wheel_rail_coupling_add_rigid_track");
  if (rc) return rc;
  memset(&c->rail, 0, sizeof c->rail);
  c->rail_kind = VTG__RAIL_RIGID;
  return vtg__coupling_add_callbacks(c, b);
}

int vtg_wheel_rail_coupling_add_rail(vtg_wheel_rail_coupling *c, vtg_system_builder *b, const vtg_rail_interface *rail)
{
  static const char *func = "vtg_wheel_rail_coupling_add_rail";
  int rc = check_track_call(c, b, func);
  if (!rc) rc = vtg__check_ptr(c->ctx, rail, func, "rail");
  if (!rc && !rail->state) rc = vtg__fail(c->ctx, VTG_E_INVALID_ARG, "%s: rail->state is NULL", func);
  if (rc) return rc;
  if (rail->n > 0 && (!rail->load || rail->first + rail->n > vtg_system_builder_dof_count(b)))
    return vtg__fail(c->ctx, VTG_E_DIM, "%s: rail block %zu..%zu beyond the builder's %zu DOFs, or no load function",
                     func, rail->first, rail->first + rail->n, vtg_system_builder_dof_count(b));
  c->rail = *rail;
  c->rail_kind = VTG__RAIL_USER;
  return rail->n > 0 ? vtg__coupling_add_component(c, b) : vtg__coupling_add_callbacks(c, b);
}

int vtg_wheel_rail_coupling_bind(vtg_wheel_rail_coupling *c, vtg_system *sys)
{
  if (!c || !sys) return VTG_E_INVALID_ARG;
  if (c->rail_kind != VTG__RAIL_SLAB) return VTG_OK;
  c->track = vtg_track_of_system(sys, c->track_name);
  return c->track ? VTG_OK : vtg__fail(vtg_system_context(sys), VTG_E_UNKNOWN_KEY, "no track '%s' in the system",
                                       c->track_name);
}

int vtg_wheel_rail_coupling_follow(vtg_wheel_rail_coupling *c, vtg_system *sys, int *shifted)
{
  if (!c || !sys) return VTG_E_INVALID_ARG;
  if (shifted) *shifted = 0;
  if (c->rail_kind != VTG__RAIL_SLAB) return VTG_OK;
  const double t = vtg_system_time(sys);
  double xmin = INFINITY, xmax = -INFINITY;
  for (size_t j = 0; j < c->nws; ++j) {
    double x = c->ws[j].x0 + c->speed * t;
    if (x < xmin) xmin = x;
    if (x > xmax) xmax = x;
  }
  return vtg_track_system_follow(sys, c->track_name, xmin, xmax, shifted);
}
