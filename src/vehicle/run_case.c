/* The reference case of the paper's studies and the names of the run summary (one list for the C API,
 * the vtgear command and the Python binding). */
#include <stddef.h>
#include "core/internal.h"
#include "vtgear/vehicle.h"

/* Wang et al. §3.3: 300 km/h, 100 um pinion eccentricity; track irregularity of a Chinese high-speed line in
 * the paper: here TB/T 3352-2014 (2-120 m) plus Sato's short-wave rail roughness at the good-track level
 * (0.01-2 m, contact filter; docs/studies.md "The paper case"); the studies run the same case (their grids add
 * only vehicle.run.dt_policy = creep_limit, which keeps solver.dt while the implicit creep update is on); flexible wheelsets (docs/vehicle.md §5.2); the
 * rails' bending branches only (track.rail.shear_branch = dropped: every summary figure within 0.11 % of the
 * full Timoshenko rail at the same dt, docs/performance.md) and dt = 1.25e-5 s. The creep forces' velocity
 * dependence is integrated linearly-implicitly at each contact (contact.creep.implicit = on), so the step is not
 * bound by the creep-damping limit (1.014e-5 s explicit at 300 km/h); its error (about like dt^2) sets the step: at
 * 1.25e-5 s every summary figure is within 0.59 % of explicit runs at 1.25e-6-2.5e-6 s at 100-350 km/h with both
 * wheelset models, 1.5e-5 s reaches 0.86 % and 2e-5 s 1.5 % (docs/timestep.md §9); 1.25e-5 s is 4 steps per
 * 20 kHz sample.
 * Every rail torsion mode is kept (track.rail.modes_torsion from the cut-off, 1433): 400 modes would keep the
 * summary within 0.63 % and raise the creep limit to 2.7e-5 s, but leave the rail head's lateral receptance
 * 2-3 times off above 2 kHz, and even 1000 modes 17-22 % off below 2.5 kHz (docs/track.md, "Torsion modes of
 * the coupled run").
 * The calculation window is 10 slabs (65 m) instead of the registry's 12: the outermost wheel then comes within
 * 18.85 m of a window end, where the vertical and head-lateral receptances stay within 1.4 % (8.5 % at one
 * head-lateral anti-resonance at mid-span, 476 Hz) of a 24-slab window, inside the bounds that the modal
 * truncation itself keeps; every summary figure within 0.04 % of the 12-slab window at 100-350 km/h with both
 * wheelset models; 17 % less CPU per step (docs/performance.md, "A shorter window"). */
static const char *const DEFAULT_CASE[] = {"vehicle.run.speed=83.33333333333333", "gear.pinion.eccentricity=1e-4",
                                           "track.irregularity.spectrum=chinese-hsr",
                                           "track.roughness.spectrum=sato", "wheelset.model=flexible",
                                           "track.rail.shear_branch=dropped", "solver.dt=1.25e-5",
                                           "track.window_slabs=10", "track.window_start=-32.5"};

static const char *const SUMMARY[] = {
  "speed_kmh", "pinion_eccentricity_m", "gear_eccentricity_m", "duration_s", "dt_s", "bogie_lat_acc_rms_g",
  "bogie_vert_acc_rms_g", "gearbox_lat_acc_rms_g", "gearbox_vert_acc_rms_g", "dmf_rms_N", "dmf_max_N",
  "lcf_left_rms_N", "lcf_right_rms_N", "lcf_left_max_N", "lcf_right_max_N", "pinion_ang_acc_rms_rad_s2",
  "gear_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rms_rad_s2", "wheel_right_ang_acc_rms_rad_s2", "wall_time_s",
  "realtime_factor", "acceleration_m_s2", "mesh_separation_fraction", "mesh_back_contact_fraction",
  "mesh_separations", "mesh_back_contacts", "bogie_box_lat_acc_rms_g", "bogie_box_vert_acc_rms_g",
  "gearbox_hanger_lat_acc_rms_g", "gearbox_hanger_vert_acc_rms_g"};

int vtg_vehicle_default_case(vtg_params *params)
{
  if (!params) return VTG_E_INVALID_ARG;
  for (size_t k = 0; k < sizeof DEFAULT_CASE / sizeof DEFAULT_CASE[0]; ++k) {
    int rc = vtg_params_assign(params, DEFAULT_CASE[k]);
    if (rc) return rc;
  }
  return VTG_OK;
}

size_t vtg_vehicle_run_summary_count(void) { return sizeof SUMMARY / sizeof SUMMARY[0]; }

const char *vtg_vehicle_run_summary_name(size_t i)
{
  return i < sizeof SUMMARY / sizeof SUMMARY[0] ? SUMMARY[i] : NULL;
}
