/* Registry entries of the core keys, shared by every subsystem (see src/params/param_def.h). They sit in the
 * registry's folder: core is below params and includes nothing of it. */
#include "params/param_def.h"

const vtg_param_def vtg__core_param_table[] = {
  VTG_REAL("core.gravity", "m/s^2", 9.81, 9.7, 9.9, "gravitational acceleration",
           "standard value for China's high-speed lines (9.78-9.83 m/s^2 by latitude); 9.81 chosen"),
  VTG_STRING("core.case_name", "default", "label of the case, written into every output",
             "a label, not physics"),
  VTG_PARAM_END
};
