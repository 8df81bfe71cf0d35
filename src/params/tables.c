/* The list of subsystem parameter tables that make up the registry (read-only, no global state). */
#include "params/param_def.h"

static const vtg_param_def *const tables[] = {
  vtg__core_param_table,
  vtg__solver_param_table,
  vtg__gear_param_table,
  vtg__contact_param_table,
  vtg__track_param_table,
  vtg__wheelset_param_table,
  vtg__vehicle_param_table,
  vtg__traction_param_table, /* after the vehicle's: the registry order of the keys is unchanged */
};

size_t vtg__param_registry_size(void)
{
  size_t n = 0;
  for (size_t t = 0; t < sizeof tables / sizeof tables[0]; ++t)
    for (const vtg_param_def *d = tables[t]; d->key; ++d) ++n;
  return n;
}

const vtg_param_def *vtg__param_registry_entry(size_t i)
{
  for (size_t t = 0; t < sizeof tables / sizeof tables[0]; ++t)
    for (const vtg_param_def *d = tables[t]; d->key; ++d)
      if (i-- == 0) return d;
  return NULL;
}
