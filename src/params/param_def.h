/* Private: how a subsystem declares its registry entries.
 *
 * Each subsystem keeps one table in src/<sub>/<sub>_params.c:
 *
 *   const vtg_param_def vtg__gear_param_table[] = {
 *     VTG_REAL("gear.backlash", "m", 1.0e-4, 0.0, 1.0e-3, "total backlash along the line of action",
 *              "0.1-0.3 mm typical (T); chosen 0.1 mm (estimate)"),
 *     VTG_PARAM_END
 *   };
 *
 * and src/params/tables.c lists the tables. Keys are unique over all tables (a test checks). */
#ifndef VTGEAR_SRC_PARAMS_PARAM_DEF_H
#define VTGEAR_SRC_PARAMS_PARAM_DEF_H

#include <math.h>
#include <stddef.h>
#include "vtgear/params.h"

typedef struct vtg_param_def {
  const char *key;
  const char *unit;
  int kind;            /* VTG_PARAM_* */
  double def;          /* default (REAL/INT); NaN for CHOICE/STRING */
  double min, max;     /* bounds; -INFINITY / INFINITY when unbounded */
  const char *choices; /* CHOICE: "a|b|c"; else NULL */
  const char *def_text;/* CHOICE: default name; STRING: default text; else NULL */
  const char *description;
  const char *source;
} vtg_param_def;

#define VTG_UNBOUNDED_LO (-INFINITY)
#define VTG_UNBOUNDED_HI (INFINITY)

#define VTG_REAL(key, unit, def, lo, hi, desc, src) {key, unit, VTG_PARAM_REAL, def, lo, hi, NULL, NULL, desc, src}
#define VTG_INT(key, def, lo, hi, desc, src) {key, "1", VTG_PARAM_INT, def, lo, hi, NULL, NULL, desc, src}
/* choices "a|b|c"; defname one of them (a test checks it is) */
#define VTG_CHOICE(key, choices, defname, desc, src) {key, "", VTG_PARAM_CHOICE, NAN, 0, 0, choices, defname, desc, src}
#define VTG_STRING(key, def, desc, src) {key, "", VTG_PARAM_STRING, NAN, 0, 0, NULL, def, desc, src}
#define VTG_PARAM_END {NULL, NULL, 0, 0, 0, 0, NULL, NULL, NULL, NULL}

/* Tables of the subsystems (each ends with VTG_PARAM_END). */
extern const vtg_param_def vtg__core_param_table[];
extern const vtg_param_def vtg__solver_param_table[];
extern const vtg_param_def vtg__gear_param_table[];
extern const vtg_param_def vtg__contact_param_table[];
extern const vtg_param_def vtg__track_param_table[];
extern const vtg_param_def vtg__wheelset_param_table[];
extern const vtg_param_def vtg__vehicle_param_table[];
extern const vtg_param_def vtg__traction_param_table[];

/* The merged registry (built once, read-only). */
size_t vtg__param_registry_size(void);
const vtg_param_def *vtg__param_registry_entry(size_t i);

/* Read access for subsystem constructors: the key must exist and be REAL/INT/CHOICE; otherwise the status
 * (VTG_E_UNKNOWN_KEY, VTG_E_STATE) is returned and recorded on the set's context. */
int vtg__param_get(const vtg_params *p, const char *key, double *out);
/* STRING/CHOICE value as text owned by the set (valid until the set changes); NULL if unknown. */
const char *vtg__param_text(const vtg_params *p, const char *key);

/* Index of name in a '|' separated choice list, or -1. */
int vtg__choice_index(const char *choices, const char *name);
/* The n-th name of a choice list into buf; 0 when n is out of range or buf too small. */
int vtg__choice_name(const char *choices, size_t n, char *buf, size_t size);

#endif
