/* Registry entries of the traction subsystem (see src/params/param_def.h): the traction/resistance
 * characteristic of one motor car and its train share (keys traction.*), read by vtg_traction_create.
 *
 * Source tags S1..S19 and K are defined in docs/references.md ("Parameter sources");
 * "estimate" marks an engineering choice without a primary source. docs/vehicle.md explains the
 * choices; docs/parameters.md is generated from this table (scripts/gen_params_doc.sh). The table follows
 * the vehicle's in the registry (src/params/tables.c). */
#include "params/param_def.h"

const vtg_param_def vtg__traction_param_table[] = {
  /* ================================================================ traction and resistance */
  /* ---------------------------------------------------------------- traction characteristic */
  VTG_CHOICE("traction.model", "force-power|s18", "force-power",
             "traction characteristic: constant force up to the base speed P/F, then constant power "
             "(force-power), or the three-region CRH2 form (s18)",
             "docs/vehicle.md §6.0 item 3 (constant force then constant power); s18 = S18 TractionForce.java"),
  VTG_REAL("traction.max_force", "N", 37142.0, 0.0, 2.0e5,
           "maximum tractive force of one motor car at the wheel rims (start force; all driven axles together)",
           "S9: CRH380AL 58.70 N/kN x 903 t x 9.81 m/s^2 = 520.0 kN over 14 motor cars "
           "= 37.14 kN (9.29 kN per axle)"),
  VTG_REAL("traction.power", "W", 1.46e6, 1.0e3, 1.0e7,
           "rim (wheel) power of one motor car in the constant-power region",
           "S8: CRH380AL wheel power 20,440 kW over 14 motor cars = 1.46 MW (365 kW per axle); "
           "CRH380A 8760 kW / 6 gives the same"),
  VTG_INT("traction.driven_axles", 4, 1, 8, "number of driven axles of the motor car (traction shared equally)",
          "paper Table 2: four motors, four gearboxes, four wheelsets per motor car"),
  VTG_REAL("traction.level", "ratio", 1.0, 0.0, 1.0,
           "traction notch: fraction of the characteristic's force applied (1 = full traction)",
           "the paper applies the full traction characteristic during the acceleration process (§3.2)"),
  VTG_REAL("traction.s18.v1", "m/s", 46.19, 0.1, 150.0,
           "s18 model: end of the linearly falling force region (the force there is power/v1)",
           "fitted so that the s18 line from max_force at 0 passes the S9 point 50.81 N/kN at 150 km/h "
           " with power = 1.46 MW: 166.3 km/h (S18 database values missing)"),
  VTG_REAL("traction.s18.v2", "m/s", 105.56, 0.1, 150.0,
           "s18 model: start of the region where the force falls as 1/v^2 (F = power/v2 * v2^2/v^2)",
           "estimate: S9's curve is still constant-power at 350 km/h (F*v = 19.4 MW at 290 and 350 km/h), so v2 "
           "is put at 380 km/h, above the paper's speed range"),
  VTG_REAL("traction.efficiency", "ratio", 0.97, 0.5, 1.0,
           "mechanical efficiency of the gear drive between motor shaft and wheel (motor torque = wheel torque / "
           "(ratio x efficiency))",
           "derivation (0.97, K): typical single-stage helical gear unit"),
  /* ---------------------------------------------------------------- adhesion */
  VTG_CHOICE("traction.adhesion", "s18-dry|s18-wet|constant|none", "s18-dry",
             "adhesion law that limits the tractive force per axle (mu x axle normal load)",
             "S18 (CRH2): dry mu = 0.25 below 100 km/h, 0.325 - 0.15 v/200 above (v in km/h)"),
  VTG_REAL("traction.adhesion_coefficient", "ratio", 0.25, 0.0, 1.0,
           "adhesion coefficient of the 'constant' adhesion law",
           "S18 dry value below 100 km/h"),
  VTG_REAL("traction.axle_load", "kg", 13150.0, 1000.0, 40000.0,
           "static axle load of the motor car used for the adhesion limit of the standalone traction functions "
           "(the coupled model uses the wheel-rail normal forces)",
           "sum of this registry's motor car (car body 37.2 t, 2 frames, 4 motors, 4 gearboxes), 4 pinions (~20 kg) "
           "and 4 wheelsets of paper Table 3 (1627 kg) = 52.6 t over 4 axles; within S8's <= 15 t (a test checks it)"),
  /* ---------------------------------------------------------------- longitudinal dynamics, resistance */
  VTG_REAL("traction.train_mass", "kg", 64500.0, 1000.0, 1.0e6,
           "share of the train's mass that one motor car accelerates (train mass / number of motor cars)",
           "S9: CRH380AL 903 t, 14 motor cars (14M2T, S8) -> 64.5 t"),
  VTG_REAL("traction.rotating_mass_factor", "ratio", 0.06, 0.0, 0.5,
           "rotating-mass factor rho: effective inertia = train_mass x (1 + rho)",
           "S9 (CRH380AL, rho = 0.06)"),
  VTG_REAL("traction.davis_a", "ratio", 3.7e-4, 0.0, 0.1,
           "Davis unit running resistance, constant term: w0 = a + b v + c v^2 (force / weight)",
           "S9: CRH380AL w0 = 0.37 + 0.0053 v + 0.000104 v^2 N/kN (v in km/h); 0.37 N/kN"),
  VTG_REAL("traction.davis_b", "s/m", 1.908e-5, 0.0, 0.01,
           "Davis unit running resistance, linear term b (w0 per m/s)",
           "S9: 0.0053 N/kN per km/h = 5.3e-6 x 3.6 s/m"),
  VTG_REAL("traction.davis_c", "s^2/m^2", 1.34784e-6, 0.0, 1.0e-3,
           "Davis unit running resistance, quadratic term c (w0 per (m/s)^2)",
           "S9: 0.000104 N/kN per (km/h)^2 = 1.04e-7 x 3.6^2 s^2/m^2 (14.97 N/kN at 350 km/h)"),
  VTG_REAL("traction.gradient", "ratio", 0.0, -0.05, 0.05,
           "track gradient, rise over run (> 0 uphill): adds train_mass x g x sin(atan(i)) to the resistance",
           "the paper runs on level tangent track"),
  VTG_PARAM_END
};
