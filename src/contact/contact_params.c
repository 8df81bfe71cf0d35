/* Registry entries of the contact subsystem (see src/params/param_def.h). */
#include "params/param_def.h"

const vtg_param_def vtg__contact_param_table[] = {
  /* geometry of wheelset and track */
  /* the nominal rolling radius is wheelset.wheel.radius (paper Table 3: 0.46 m), one key for the wheelset, the
   * contact geometry and the car */
  VTG_REAL("contact.wheel.radius_difference", "m", 0.0, -0.01, 0.01,
           "rolling radius of the left wheel minus that of the right wheel (left r0 + d/2, right r0 - d/2)",
           "0: new wheels of equal diameter; EN 15302 E5-E8 use 920/918 mm wheels (d = -0.001 m)"),
  VTG_REAL("contact.wheelset.back_to_back", "m", 1.353, 1.3, 1.4,
           "distance between the inner faces (flange backs) of the two wheels",
           "1353 mm (S2, CRH-type); EN 15302 benchmarks use 1360 mm"),
  VTG_REAL("contact.wheel.flange_back_offset", "m", 0.070, 0.05, 0.09,
           "lateral distance from the flange back (inner face) to the taping line",
           "S1002 / EN 13715 profile definition: taping line 70 mm from the inner face (y = -70)"),
  VTG_REAL("contact.wheel.flange_split", "m", -0.025, -0.045, -0.005,
           "wheel profile coordinate separating tread-side and flange-side contact points",
           "S1002 flange root begins at y = -26 mm (section B/C boundary); -25 mm chosen"),
  VTG_REAL("contact.track.gauge", "m", 1.435, 1.4, 1.5, "track gauge between the gauge faces",
           "standard gauge 1435 mm (S1, S7)"),
  VTG_REAL("contact.track.gauge_depth", "m", 0.014, 0.0, 0.03,
           "depth below the top of rail at which the gauge is measured",
           "EN 13848-1: gauge measured 14 mm below the running surface"),
  VTG_REAL("contact.track.rail_inclination", "ratio", 0.025, 0.0, 0.1,
           "rail inclination (cant towards the track centre) as a slope, 1/40 = 0.025",
           "rail cant 1/40 (S1, S7); China and UIC standard"),
  VTG_REAL("contact.rail.torsion_centre_depth", "m", 0.09453, 0.0, 0.2,
           "depth of the rail's torsion centre below the top of the rail head",
           "CHN60, torsion centre below railhead 0.09453 m (S1 'hr')"),
  /* profiles */
  VTG_STRING("contact.wheel.profile", "S1002",
             "wheel profile: a standard name (S1002) or a path to a two-column y z file in mm",
             "S1002 chosen: the paper's LMA coordinates (TB/T 449) are not public; LMA by file"),
  VTG_STRING("contact.rail.profile", "CHN60",
             "rail profile: a standard name (60E1, CHN60) or a path to a two-column y z file in mm",
             "the paper's track uses CHN60 rail (S1, S2)"),
  VTG_REAL("contact.profile.knot_spacing", "m", 5.0e-4, 5.0e-5, 5.0e-3,
           "knot spacing of the least-squares cubic B-spline that smooths a profile",
           "choice: 0.5 mm keeps the R13 gauge corner (13 mm radius) and removes measurement noise of ~0.1 mm spacing"),
  VTG_REAL("contact.profile.sample_step", "m", 5.0e-5, 1.0e-5, 5.0e-4, "resampling step of a smoothed profile",
           "choice: 0.05 mm, half the 0.1 mm spacing of the EN 15302 benchmark files"),
  /* material */
  VTG_REAL("contact.material.young", "Pa", 2.059e11, 1.0e11, 3.0e11, "Young's modulus of wheel and rail steel",
           "CHN60 rail E = 2.059e11 Pa (S1)"),
  VTG_REAL("contact.material.poisson", "ratio", 0.3, 0.0, 0.5, "Poisson's ratio of wheel and rail steel",
           "docs/track.md, Rails rail table: nu = 0.3 for steel"),
  /* normal contact */
  VTG_CHOICE("contact.normal.model", "hertz|zhai", "hertz",
             "normal force law: Hertz from the local curvatures, or Zhai's simplified constant G",
             "the paper applies nonlinear Hertz contact (Wang et al. §2.2); Zhai's G as an option (docs/contact.md, Normal contact)"),
  VTG_CHOICE("contact.normal.zhai_tread", "conical|worn", "worn",
             "tread type for Zhai's constant G", "worn-type (LM/LMA) tread: the paper's wheel is LMA"),
  VTG_REAL("contact.normal.damping", "N*s/m", 0.0, 0.0, 1.0e7,
           "linear damping of the normal contact (active only in contact; 0 = off)",
           "off by default (the paper's Hertz law has none); S7 uses 1e5 N s/m"),
  VTG_REAL("contact.normal.min_curvature", "1/m", 0.05, 1.0e-4, 10.0,
           "floor of the lateral relative curvature B for conformal contacts (B <= 0 is non-Hertzian)",
           "choice: 0.05 1/m (R = 10 m) keeps the Hertz ellipse finite; documented limitation"),
  /* creep */
  VTG_CHOICE("contact.creep.model", "she|fastsim|linear", "she", "creep-force model",
             "Shen-Hedrick-Elkins saturation of Kalker's linear theory is the paper's model (Wang et al. §2.2)"),
  VTG_REAL("contact.creep.friction", "ratio", 0.35, 0.01, 1.0, "wheel-rail friction coefficient mu",
           "0.35 in the co-running CRH3/slab-track model S7"),
  VTG_REAL("contact.creep.min_speed", "m/s", 0.1, 1.0e-3, 10.0,
           "lower bound of the reference speed used to divide slip velocities into creepages",
           "choice: regularisation for start-up; no effect above 0.1 m/s"),
  VTG_INT("contact.creep.fastsim_nx", 20, 4, 400, "FASTSIM elements along the rolling direction per strip",
          "choice: 20 x 20 gives ~0.5% of Kalker's linear forces (tests/contact/test_creep.c)"),
  VTG_INT("contact.creep.fastsim_ny", 20, 4, 400, "FASTSIM strips across the contact",
          "choice: see contact.creep.fastsim_nx"),
  VTG_CHOICE("contact.creep.implicit", "off|on", "on",
             "Zhai's method: on = the creep forces' damping in the slip velocity treated linearly-implicitly at each "
             "contact (the step is then set by the stiffnesses, not by the creep damping on the rail head's modal "
             "mass); off = fully explicit creep forces (step limit 2 / ((1 + 2 phi) lambda), measured at run creation)",
             "numerical method, not physics (docs/timestep.md §8): Rosenbrock / linearly-implicit Euler in the slip "
             "velocity (Hairer & Wanner 1996, IV.7; docs/references.md) with the contact's local mobility; at dt = 1e-5 s "
             "every summary figure within 0.33 % of explicit runs at dt <= 0.5 x the creep limit, 100-350 km/h"),
  VTG_REAL("contact.creep.implicit_target", "ratio", 0.5, 0.05, 0.9,
           "contact.creep.implicit = on: the creep damping's rate x dt at a contact after the implicit update; a "
           "contact whose rate x dt is below it is left explicit",
           "numerical choice (docs/timestep.md §8): half of Zhai's limit 2 / (1 + 2 phi) = 1 for phi = 0.5, leaving "
           "room for the fastener pads' damping (0.24 at dt = 1e-5 s); a smaller value adds error (target 0.25: "
           "+3.7 % at dt = 2e-5 s, docs/timestep.md §9)"),
  /* tables and conicity */
  VTG_REAL("contact.table.y_max", "m", 0.02, 0.002, 0.05,
           "half range of the wheel's lateral offset relative to its rail in the contact table",
           "choice: 20 mm exceeds the flange clearance (~7 mm for S1002 / 60E1) with margin"),
  VTG_REAL("contact.table.y_step", "m", 1.0e-4, 1.0e-5, 1.0e-3, "lateral step of the contact table",
           "choice: 0.1 mm, the EN 15302 step"),
  VTG_REAL("contact.table.roll_max", "rad", 0.02, 0.001, 0.1,
           "half range of the wheel's roll relative to its rail in the contact table",
           "choice: 0.02 rad covers wheelset roll (< 0.005 rad) plus rail torsion"),
  VTG_INT("contact.table.roll_points", 21, 3, 401, "number of relative-roll nodes of the contact table",
          "choice: 0.002 rad spacing"),
  VTG_REAL("contact.conicity.step", "m", 1.0e-4, 1.0e-5, 1.0e-3, "step of the Delta r function for conicity",
           "EN 15302 benchmark step 0.1 mm"),
  VTG_INT("contact.conicity.roll", 0, 0, 1,
          "1: the Delta r function for conicity includes the rigid-contact wheelset roll; 0: roll held at zero",
          "0 reproduces the EN 15302 Annex E reference results (E1: within 0.005 up to 7 mm, docs/validation.md); "
          "with roll the E1 result is up to 0.03 higher"),
  VTG_PARAM_END
};
