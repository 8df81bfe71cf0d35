"""The paper's statements of §3 (Wang et al.) as checkable claims, one dict each (evaluated by trends.py).

quote: the paper's words (shortened, typos kept); the withheld numbers are not used anywhere.
check: how the claim is tested on our tables (kinds in trends.py). Thresholds are choices written here once:
  a trend holds when it is strictly monotone or Spearman rho > 0.8 (< -0.8);
  "higher" holds when it holds at every paired point (margin min_ratio, 1.0 unless said);
  "little difference" means within 15 % at every paired point;
  "little influence" means a relative increase below 10 %.
substitute: False keeps a flexible-wheelset claim from being judged on the rigid wheelset (trends.py).
Tables: rigid_flexible, eccentricity, spectra (summary.csv of each study), lines (spectra/lines.csv).
"""

FLEX = {"wheelset": "flexible"}
RIGID = {"wheelset": "rigid"}
NO_ECC = {"pinion_eccentricity_m": 0.0, "gear_eccentricity_m": 0.0}
PIN100 = {"pinion_eccentricity_m": 1e-4, "gear_eccentricity_m": 0.0}
GEAR100 = {"pinion_eccentricity_m": 0.0, "gear_eccentricity_m": 1e-4}
ANG = ["pinion_ang_acc_rms_rad_s2", "gear_ang_acc_rms_rad_s2", "wheel_left_ang_acc_rms_rad_s2",
       "wheel_right_ang_acc_rms_rad_s2"]
PIN_LINES = ["f2", "fm", "fm-f2", "fm+f2", "2fm", "2fm-f2", "2fm+f2"]
GEAR_LINES = ["f1", "fm", "fm-f1", "fm+f1", "2fm", "2fm-f1", "2fm+f1"]


def _cmp(kind, table, y, a, b, pair_by=("speed_kmh",), **kw):
    return dict(kind=kind, table=table, a=dict(where=a, y=y if isinstance(y, str) else y[0]),
                b=dict(where=b, y=y if isinstance(y, str) else y[1]), pair_by=list(pair_by), **kw)


CLAIMS = [
    # ---- 3.1 rigid vs flexible wheelset (no eccentricity) ----
    dict(id="6a", figure="Fig 6",
         quote="The RMS accelerations of the bogie frame in both the lateral and vertical directions increase with "
               "running speed",
         check=dict(kind="increasing", table="rigid_flexible", y=["bogie_lat_acc_rms_g", "bogie_vert_acc_rms_g"],
                    x="speed_kmh", where=NO_ECC, group_by=["wheelset"])),
    dict(id="6b", figure="Fig 6",
         quote="the RMS acceleration of the bogie frame in the vertical direction is higher than that in the lateral "
               "direction",
         check=_cmp("greater", "rigid_flexible", ["bogie_vert_acc_rms_g", "bogie_lat_acc_rms_g"], NO_ECC, NO_ECC,
                    pair_by=("speed_kmh", "wheelset"))),
    dict(id="6c", figure="Fig 6",
         quote="the RMS values of the bogie frame obtained with the rigid wheelset have little difference from those "
               "obtained with the flexible wheelset",
         check=dict(_cmp("similar", "rigid_flexible", "bogie_lat_acc_rms_g", dict(RIGID, **NO_ECC),
                         dict(FLEX, **NO_ECC)), also_y=["bogie_vert_acc_rms_g"], tol=0.15)),
    dict(id="7a", figure="Fig 7",
         quote="The RMS values of the gearbox change with running speed and show a similar tendency to that of the "
               "bogie frame",
         check=dict(kind="increasing", table="rigid_flexible", y=["gearbox_lat_acc_rms_g", "gearbox_vert_acc_rms_g"],
                    x="speed_kmh", where=NO_ECC, group_by=["wheelset"])),
    dict(id="7b", figure="Fig 7",
         quote="the RMS values of the gearbox are higher than those of the bogie frame",
         check=dict(_cmp("greater", "rigid_flexible", ["gearbox_lat_acc_rms_g", "bogie_lat_acc_rms_g"], NO_ECC,
                         NO_ECC, pair_by=("speed_kmh", "wheelset")),
                    also=[["gearbox_vert_acc_rms_g", "bogie_vert_acc_rms_g"]])),
    dict(id="7c", figure="Fig 7",
         quote="the lateral acceleration RMS values of the gearbox obtained with the rigid wheelset are higher than "
               "those obtained with the flexible wheelset",
         check=_cmp("greater", "rigid_flexible", "gearbox_lat_acc_rms_g", dict(RIGID, **NO_ECC), dict(FLEX, **NO_ECC))),
    dict(id="8a", figure="Fig 8",
         quote="The wheel-rail forces exhibit a similar tendency to the vibration acceleration, which increases with "
               "running speed",
         check=dict(kind="increasing", table="rigid_flexible",
                    y=["wr_left_long_rms_N", "wr_left_lat_rms_N", "wr_left_vert_rms_N"],
                    x="speed_kmh", where=NO_ECC, group_by=["wheelset"])),
    dict(id="8b", figure="Fig 8",
         quote="The longitudinal wheel-rail force obtained from the rigid wheelset is slightly higher than that on "
               "flexible wheelset, particularly at low running speed",
         check=_cmp("greater", "rigid_flexible", "wr_left_long_rms_N", dict(RIGID, **NO_ECC), dict(FLEX, **NO_ECC))),
    dict(id="8c", figure="Fig 8",
         quote="the RMS of the lateral wheel-rail force obtained with the rigid wheelset are higher than that using "
               "the flexible wheelset",
         check=_cmp("greater", "rigid_flexible", "wr_left_lat_rms_N", dict(RIGID, **NO_ECC), dict(FLEX, **NO_ECC))),
    dict(id="8d", figure="Fig 8",
         quote="The RMS of the vertical wheel-rail force obtained with the rigid wheelset are little higher than that "
               "obtained with flexible wheelset",
         check=_cmp("greater", "rigid_flexible", "wr_left_vert_rms_N", dict(RIGID, **NO_ECC), dict(FLEX, **NO_ECC))),
    dict(id="8e", figure="Fig 8",
         quote="the rigid wheelset causes higher wheel-rail forces than the flexible wheelset, especially the lateral "
               "wheel-rail forces (300 km/h, time histories)",
         check=dict(_cmp("greater", "rigid_flexible", "wr_left_lat_std_N", dict(RIGID, speed_kmh=300.0, **NO_ECC),
                         dict(FLEX, speed_kmh=300.0, **NO_ECC)),
                    also=[["wr_left_long_std_N", "wr_left_long_std_N"], ["wr_left_vert_std_N", "wr_left_vert_std_N"]])),
    # ---- 3.2 eccentricity, constant-speed sweeps ----
    dict(id="9a", figure="Fig 9",
         quote="the DMF and LCF are decreasing with an increase in running speed, which is due to the decrease in "
               "traction torque (pinion eccentricity 100 um)",
         check=dict(kind="decreasing", table="eccentricity", y=["dmf_rms_N", "lcf_left_rms_N", "lcf_right_rms_N"],
                    x="speed_kmh", where=PIN100, group_by=["wheelset"])),
    dict(id="9b", figure="Fig 9",
         quote="The RMS values of the DMF and LCF show little difference at low speeds",
         check=dict(_cmp("similar", "eccentricity", "dmf_rms_N", dict(RIGID, **PIN100), dict(FLEX, **PIN100)),
                    also_y=["lcf_left_rms_N"], tol=0.15, x_max=150.0)),
    dict(id="9c", figure="Fig 9",
         quote="the RMS of DMF using the rigid wheelset are higher than those obtained with the flexible wheelset at "
               "high speeds (>200 km/h)",
         check=dict(_cmp("greater", "eccentricity", "dmf_rms_N", dict(RIGID, **PIN100), dict(FLEX, **PIN100)),
                    x_min=200.1)),
    dict(id="9d", figure="Fig 9",
         quote="the RMS values of the LCF using the flexible wheelset are higher than those obtained with the [rigid] "
               "wheelset (the sentence is garbled in the paper; Fig 14(b) says the same)",
         check=dict(_cmp("greater", "eccentricity", "lcf_left_rms_N", dict(FLEX, **PIN100), dict(RIGID, **PIN100)),
                    x_min=200.1)),
    dict(id="10a", figure="Fig 10",
         quote="The vibration of the pinion with the rigid wheelset is more violent than that obtained with the "
               "flexible wheelset",
         check=_cmp("greater", "eccentricity", "pinion_ang_acc_rms_rad_s2", dict(RIGID, **PIN100), dict(FLEX, **PIN100))),
    dict(id="11a", figure="Fig 11",
         quote="the amplitude of the gear eccentricity has little influence on the DMF at speeds below 200 km/h "
               "[Fig 11 varies the pinion's eccentricity, so 'gear' means the gear pair here]",
         check=dict(kind="effect_small", table="eccentricity", y="dmf_rms_N", where=dict(FLEX, gear_eccentricity_m=0.0),
                    vary="pinion_eccentricity_m", baseline=0.0, x="speed_kmh", x_max=199.9, tol=0.10)),
    dict(id="11b", figure="Fig 11",
         quote="the eccentricity results in a significant increase in the DMF when the running speeds are higher than "
               "300 km/h",
         check=dict(kind="effect_high", table="eccentricity", y="dmf_rms_N", where=dict(FLEX, gear_eccentricity_m=0.0),
                    vary="pinion_eccentricity_m", baseline=0.0, x="speed_kmh", low_max=200.0, high_min=300.0)),
    dict(id="12a", figure="Fig 12",
         quote="the LCF shows a similar tendency to that of changes in the DMF with respect to running speed",
         check=dict(kind="effect_high", table="eccentricity", y="lcf_left_rms_N",
                    where=dict(FLEX, gear_eccentricity_m=0.0), vary="pinion_eccentricity_m", baseline=0.0,
                    x="speed_kmh", low_max=200.0, high_min=300.0)),
    dict(id="12b", figure="Figs 11-12",
         quote="the RMS values of the DMF and LCF are decreasing with increasing running speed",
         check=dict(kind="decreasing", table="eccentricity", y=["dmf_rms_N", "lcf_left_rms_N"], x="speed_kmh",
                    where=dict(FLEX, gear_eccentricity_m=0.0), group_by=["pinion_eccentricity_m"])),
    dict(id="13a", figure="Fig 13",
         quote="the torsional vibration of the pinion and wheelset are increasing with running speed",
         check=dict(kind="increasing", table="eccentricity", y=ANG, x="speed_kmh",
                    where=dict(FLEX, gear_eccentricity_m=0.0), group_by=["pinion_eccentricity_m"])),
    dict(id="13b", figure="Fig 13",
         quote="the torsional vibration amplitude of the pinion is clearly higher than that of the gear wheel",
         check=_cmp("greater", "eccentricity", ["pinion_ang_acc_rms_rad_s2", "gear_ang_acc_rms_rad_s2"],
                    dict(FLEX, gear_eccentricity_m=0.0), dict(FLEX, gear_eccentricity_m=0.0),
                    pair_by=("speed_kmh", "pinion_eccentricity_m"))),
    dict(id="13c", figure="Fig 13",
         quote="the eccentricity amplitude contributes significantly to the vibration at high speeds",
         check=dict(kind="effect_high", table="eccentricity", y="pinion_ang_acc_rms_rad_s2",
                    where=dict(FLEX, gear_eccentricity_m=0.0), vary="pinion_eccentricity_m", baseline=0.0,
                    x="speed_kmh", low_max=200.0, high_min=300.0)),
    dict(id="13d", figure="Fig 13",
         quote="the torsional vibration of the wheel near the gearbox is clearly higher than that of the wheel far "
               "from the gearbox",
         substitute=False,  # the paper: this "could not be reflected using the dynamics model with the rigid wheelset"
         check=_cmp("greater", "eccentricity", ["wheel_left_ang_acc_rms_rad_s2", "wheel_right_ang_acc_rms_rad_s2"],
                    dict(FLEX, gear_eccentricity_m=0.0), dict(FLEX, gear_eccentricity_m=0.0),
                    pair_by=("speed_kmh", "pinion_eccentricity_m"))),
    dict(id="13e", figure="Figs 11-13 (§4)",
         quote="the amplitudes of the vibration acceleration, DMF and LCF increased with increasing eccentricity "
               "(300 km/h)",
         check=dict(kind="increasing", table="eccentricity",
                    y=["dmf_rms_N", "lcf_left_rms_N", "pinion_ang_acc_rms_rad_s2"], x="pinion_eccentricity_m",
                    where=dict(FLEX, gear_eccentricity_m=0.0, speed_kmh=300.0), group_by=[])),
    # ---- 3.3 300 km/h, time histories and spectra ----
    dict(id="14a", figure="Fig 14",
         quote="The DMF and LCF reveals a clearly periodicity with 0.014 s caused by the pinion eccentricity, which "
               "is the pinion rotation period at 300 km/h",
         check=dict(kind="lines_present", table="lines", labels=["f2"], signals=["dmf_N", "lcf_left_N"],
                    where=dict(FLEX, speed_kmh=300.0, **PIN100))),
    dict(id="14b", figure="Fig 14",
         quote="the amplitude of the dynamic meshing force obtained with rigid wheelset is greater than that obtained "
               "with flexible wheelset",
         check=_cmp("greater", "eccentricity", "dmf_std_N", dict(RIGID, speed_kmh=300.0, **PIN100),
                    dict(FLEX, speed_kmh=300.0, **PIN100))),
    dict(id="14c", figure="Fig 14",
         quote="the flexible deformation of wheelset also contributes to a higher longitudinal creep force",
         check=_cmp("greater", "eccentricity", "lcf_left_std_N", dict(FLEX, speed_kmh=300.0, **PIN100),
                    dict(RIGID, speed_kmh=300.0, **PIN100))),
    dict(id="15a", figure="Fig 15",
         quote="the eccentricity of both the pinion and gear wheel contributes significantly to the vibration of the "
               "bogie frame in the lateral direction and especially in the vertical direction",
         check=dict(_cmp("greater", "spectra", "bogie_vert_acc_rms_g", dict(FLEX, speed_kmh=300.0, **PIN100),
                         dict(FLEX, speed_kmh=300.0, **NO_ECC), min_ratio=1.05),
                    also_a=[dict(FLEX, speed_kmh=300.0, **GEAR100)], also_y=["bogie_lat_acc_rms_g"])),
    dict(id="15b", figure="Fig 15",
         quote="the vibration in the bogie frame consists basically of frequency components at the excitation "
               "frequencies of 30 Hz (f1) and 70 Hz (f2) caused by the gear wheel and pinion eccentricity",
         check=dict(kind="lines_present", table="lines", labels=["f2"], signals=["bogie_vert_acc_m_s2"],
                    where=dict(FLEX, speed_kmh=300.0, **PIN100),
                    also=[dict(labels=["f1"], signals=["bogie_vert_acc_m_s2"],
                               where=dict(FLEX, speed_kmh=300.0, **GEAR100))])),
    dict(id="16a", figure="Fig 16",
         quote="When the system is excited by pinion eccentricity, the vibration frequencies include the f2, fm "
               "(mesh frequency), fm -+ f2, 2fm and 2fm -+ f2",
         check=dict(kind="lines_present", table="lines", labels=PIN_LINES,
                    signals=["pinion_vert_acc_m_s2", "pinion_ang_acc_rad_s2"],
                    where=dict(FLEX, speed_kmh=300.0, **PIN100))),
    dict(id="16b", figure="Fig 16",
         quote="The f1, fm, fm -+ f1, 2fm and 2fm -+ f1 frequencies appear when the gear wheel eccentricity occurs",
         check=dict(kind="lines_present", table="lines", labels=GEAR_LINES,
                    signals=["pinion_vert_acc_m_s2", "pinion_ang_acc_rad_s2"],
                    where=dict(FLEX, speed_kmh=300.0, **GEAR100))),
    dict(id="17a", figure="Fig 17",
         quote="the eccentricity leads to increasing amplitude of the DMF and LCF",
         check=dict(_cmp("greater", "spectra", "dmf_max_N", dict(FLEX, speed_kmh=300.0, **PIN100),
                         dict(FLEX, speed_kmh=300.0, **NO_ECC)),
                    also_a=[dict(FLEX, speed_kmh=300.0, **GEAR100)], also_y=["lcf_left_max_N", "lcf_right_max_N"])),
    dict(id="17b", figure="Fig 17",
         quote="the LCF of the left wheel fluctuates more violently than that of the right wheel",
         check=_cmp("greater", "spectra", ["lcf_left_std_N", "lcf_right_std_N"], FLEX, FLEX,
                    pair_by=("speed_kmh", "pinion_eccentricity_m", "gear_eccentricity_m"))),
    dict(id="18a", figure="Fig 18",
         quote="The frequency results of the LCF ... shows the frequency components of f1, f2 and fm",
         check=dict(kind="lines_present", table="lines", labels=["f2", "fm"], signals=["lcf_left_N"],
                    where=dict(FLEX, speed_kmh=300.0, **PIN100),
                    also=[dict(labels=["f1", "fm"], signals=["lcf_left_N"],
                               where=dict(FLEX, speed_kmh=300.0, **GEAR100))])),
    dict(id="19a", figure="Fig 19",
         quote="The amplitude of the DMF caused by the eccentricity is increasing with vehicle running speed",
         check=dict(kind="increasing", table="lines", y=["amplitude"], x="speed_kmh",
                    where=dict(FLEX, signal="dmf_N", label="f2", **PIN100), group_by=[],
                    also=[dict(where=dict(FLEX, signal="dmf_N", label="f1", **GEAR100))])),
    dict(id="19b", figure="Fig 19",
         quote="the pinion eccentricity has an obviously greater effect on the DMF than the gear wheel eccentricity",
         check=_cmp("greater", "spectra", "dmf_std_N", dict(FLEX, **PIN100), dict(FLEX, **GEAR100))),
    dict(id="19c", figure="Fig 19",
         quote="the amplitudes show higher components at frequency f2 than at f1",
         check=_cmp("greater", "lines", "amplitude", dict(FLEX, signal="dmf_N", label="f2", **PIN100),
                    dict(FLEX, signal="dmf_N", label="f1", **GEAR100))),
    dict(id="19d", figure="Fig 19",
         quote="The DMF also comprises the frequency components fm, 2fm, fm -+ f1 (with gear eccentricity) and "
               "fm -+ f2 (with pinion eccentricity)",
         check=dict(kind="lines_present", table="lines", labels=["fm", "2fm", "fm-f2", "fm+f2"], signals=["dmf_N"],
                    where=dict(FLEX, **PIN100),
                    also=[dict(labels=["fm", "2fm", "fm-f1", "fm+f1"], signals=["dmf_N"], where=dict(FLEX, **GEAR100))])),
]

# ---- reasons: why a claim is not (or only partly) reproduced, with the evidence ----
# Written by hand. Every reason that says "From the run at d188d0e" takes its figures from the full run of
# scripts/studies.sh at d188d0e (2026-12-18: dt 1e-5 s with the linearly-implicit creep update, docs/timestep.md
# section 8; the paper case with Sato roughness and Table 3 wheelset masses): its tables (build/studies/*/summary.csv,
# spectra/lines.csv) and band and line amplitudes computed from its channels.csv files. Figures that run does not
# give keep their mark: "at 929f072" (the full run of 2026-12-12 at the creep_limit step, or its short diagnostic
# runs, "0.3 s" = 0.15 s settling + 0.3 s, listed in docs/studies.md "Why the misses"), "at 067f543" (the earlier
# run, dt 1e-5 s with the explicit creep forces, before the dampers and the pinion roll). `when` is the verdict the
# reason explains (reproduced / partly / not reproduced); render_reasons() flags a reason whose claim's verdict
# has moved since. `change` says what would change the verdict. A reason on a reproduced claim (when =
# "reproduced") is a caveat: the verdict is fragile. "2 s" = the studies' own runs.
REASONS_RUN = ("the full run at d188d0e (2026-12-18, dt 1e-5 s, implicit creep update) where a reason says so, "
               "else the runs it marks (929f072, 067f543)")
REASONS = {
    "6a": dict(when="partly", why=(
        "From the run at d188d0e (2026-12-18, dt 1e-5 s, implicit creep): the vertical RMS rises for both "
        "wheelsets (rho +0.83 flexible, +0.94 rigid; both dip at 300 km/h: flexible 0.069, 0.058, 0.116 g at "
        "250, 300, 350 km/h). The lateral RMS rises to 250-300 km/h and falls at 350 km/h for both (flexible "
        "0.066, 0.070, 0.092, 0.095, 0.097, 0.090 g at 100-350 km/h, rho +0.66; rigid 0.066, 0.074, 0.090, "
        "0.092, 0.090, 0.086 g, rho +0.60). The bogie's lateral acceleration is its 5-40 Hz response to the "
        "lateral irregularity (300 km/h, flexible: 0.87 of 0.96 m/s^2); the short-wave roughness is vertical "
        "and does not add to it. Why the lateral response turns down above 250-300 km/h is not explained (not"
        " isolated; the two wheelsets differ by 7 % at most, claim 6c)."),
        change=("not known; the estimated lateral suspension values (docs/vehicle.md section 4) are the candidates, "
                "not tested.")),
    "6b": dict(when="not reproduced", why=(
        "From the run at d188d0e: lateral exceeds vertical at 10 of 12 points (vertical/lateral 0.48-0.74 at "
        "100-300 km/h); only at 350 km/h is the vertical the higher (flexible 0.116 vs 0.090 g, rigid 0.105 "
        "vs 0.086 g). The lateral energy lies at 5-40 Hz (300 km/h, flexible: 0.87 of 0.96 m/s^2), the "
        "vertical at 20-80 Hz (0.45 of 0.57 m/s^2; 5-10 Hz 0.29, above 80 Hz 0.03 m/s^2): the primary "
        "suspension keeps the short-wave roughness above 100 Hz off the frame (the bound of row P3 of the "
        "magnitude table). At 350 km/h the 20-80 Hz part doubles (1.08 of 1.14 m/s^2). It is not the low "
        "conicity of S1002 on CHN60 with the 1353 mm back-to-back (0.015 at 3 mm; 0.160 with 1360 mm; LMA on "
        "60 kg rail, the CRH380A pair, is quoted at 0.04 nominal by Zhang, Chi et al., J. Mech. Eng. "
        "61(24):180, 2025): with 1360 mm the bogie lateral RMS at 300 km/h rose from 0.092 to 0.120 g, the "
        "vertical stayed 0.044 g (0.3 s, at 067f543, without the roughness). Not isolated further; the "
        "lateral suspension values that are estimates (stoppers, anti-roll bar, traction rod, yaw damper "
        "height, one lateral damper per bogie: docs/vehicle.md section 4) are the candidates."),
        change=("a stronger vertical input at 20-80 Hz (a rougher rail or wheel out-of-roundness: Sato's poor level "
                "gives the frame 0.172 g vertical against 0.176 g lateral at 300 km/h, the excitation sensitivity "
                "table of docs/studies.md, measured at an older commit) or sourced lateral suspension values in place"
                " of the estimates.")),
    "7a": dict(when="reproduced", why=(
        "From the run at d188d0e: the gearbox's vertical RMS rises strictly for both wheelsets (flexible "
        "0.43, 0.70, 0.82, 1.06, 1.29, 1.59 g at 100-350 km/h, rigid 0.44-1.77 g, rho +1.00 each): the "
        "short-wave roughness carries it (rows P7, P8 of the magnitude table), and the dip at 200 km/h of the"
        " run at 929f072 (TB/T 3352 alone, where the fastener-passing line V/0.65 m dominated at 100-200 "
        "km/h) is gone. The rigid wheelset's lateral RMS rises strictly too (rho +1.00); the flexible one's "
        "holds by the rank rule only (0.082, 0.126, 0.160, 0.183, 0.217, 0.215 g, rho +0.94): it falls by 1 %"
        " from 300 to 350 km/h."),
        change=("three more neighbouring speeds out of order in the flexible lateral series (rho < 0.8); the vertical"
                " part is far from failing.")),
    "7b": dict(when="reproduced", why=(
        "From the run at d188d0e: the gearbox leads the bogie frame at every paired point, lateral "
        "x1.20-2.50, vertical x12.6-23.9. The smallest lead is lateral at 100 km/h (flexible 0.082 against "
        "0.066 g, rigid 0.079 against 0.066 g), where the frame's 5-40 Hz motion sets its lateral RMS (0.64 "
        "of 0.65 m/s^2) and the gearbox's 20-40 Hz part is small (0.51 of 0.81 m/s^2). Fragile there: at "
        "929f072, without the roughness, the lateral part failed at 100 km/h (gearbox 0.047 g against the "
        "frame's 0.061 g)."),
        change=("a smoother rail (no short-wave roughness) brings back the 100 km/h lateral miss (at 929f072).")),
    "7c": dict(when="not reproduced", why=(
        "From the run at d188d0e: the gearbox's lateral RMS is nearly the same for both wheelsets "
        "(rigid/flexible 0.965, 0.977, 0.990, 1.039, 0.974, 0.999 at 100-350 km/h): the rigid one is the "
        "higher only at 250 km/h (0.190 vs 0.183 g). Both wheelsets carry the same rigid-body mass properties"
        " (docs/wheelset.md section 2), so the differences come from the elastic modes alone, and they are a "
        "few per cent: the 20-40 Hz part that carries the lateral RMS is within 4 % (300 km/h: 1.52 against "
        "1.53 m/s^2 flexible/rigid, of 2.13 and 2.08). At 929f072, when the rigid wheelset still had other "
        "mass properties, the flexible one's gearbox was the livelier by 3-12 %."),
        change=("a mechanism that makes the rigid wheelset's gearbox the livelier laterally; in this model the two "
                "differ only by the elastic modes, which leave the gearbox's lateral RMS within 4 %.")),
    "8a": dict(when="partly", why=(
        "From the run at d188d0e: the vertical force rises (its RMS holds the static load). The longitudinal "
        "and lateral RMS fall (rho -1.00) because our RMS contains the mean and both means follow the "
        "traction torque (M2): the longitudinal force is the creep force that carries the traction (left "
        "wheel mean 5.6 kN at 100 km/h, 2.6 kN at 300 km/h; constant force to 141.5 km/h, then constant "
        "power), the lateral mean is the reaction to the helical mesh's axial force (2.9 kN at 100 km/h, 1.4 "
        "kN at 350). The fluctuation (standard deviation) rises laterally (flexible 1.29, 1.36, 1.65, 1.77, "
        "1.85, 1.88 kN at 100-350 km/h, rigid 1.37-1.85 kN, rho +1.00 each) and vertically (rho +1.00 each); "
        "the longitudinal one rises with the flexible wheelset (0.60, 0.75, 0.81, 0.86, 0.86, 0.91 kN, rho "
        "+0.94) and stays flat with the rigid one (0.68, 0.75, 0.77, 0.74, 0.72, 0.75 kN, rho +0.09). The "
        "paper defines no RMS; its section 3.2 explains the falling DMF and LCF RMS by the traction torque, "
        "so its RMS keeps the mean, but its section 3.1 mentions no traction (introduced in 3.2), so its Fig "
        "8 may have none."),
        change=("the forces judged by their standard deviation (wr_*_std_N) give 5 of 6 (lateral and vertical rise "
                "for both wheelsets, the longitudinal for the flexible one, not for the rigid one).")),
    "8b": dict(when="not reproduced", why=(
        "From the run at d188d0e: the longitudinal force RMS is the creep force's traction mean (M2), the "
        "same for both wheelsets: rigid/flexible 0.977-1.001 (the rigid one higher only at 100 km/h, by 0.1 "
        "%). Its fluctuation follows the paper at low speed: the rigid wheelset's standard deviation is x1.13"
        " and x1.005 the flexible one's at 100 and 150 km/h (677 vs 601 N at 100 km/h), x0.95, 0.85, 0.84, "
        "0.82 at 200-350 km/h: the flexible wheelset's rises with speed (601 to 911 N), the rigid one's stays"
        " at 680-770 N. Both share the rigid-body mass properties (docs/wheelset.md section 2), so the "
        "elastic modes make the flexible one the livelier at speed; at 929f072 the flexible formulation "
        "without its elastic modes gave the rigid wheelset's figure at 300 km/h (751 vs 751 N, flexible 834 "
        "N; 100 um, 0.3 s). Why the rigid one is the livelier at 100 km/h is not explained."),
        change=("judged by the standard deviation it holds at 100 and 150 km/h, 'particularly at low running speed' "
                "as the paper says, not at 200-350 km/h; the RMS could lead only with a fluctuation of the order of "
                "the mean.")),
    "8c": dict(when="not reproduced", why=(
        "From the run at d188d0e: the lateral RMS holds the mean lateral force (the helical mesh's axial "
        "reaction, M2), larger with the flexible wheelset (left wheel, 100 km/h: 2.86 vs 2.68 kN; 350 km/h: "
        "1.37 vs 1.19 kN), so the rigid wheelset's RMS is the lower one at every speed (rigid/flexible 0.961,"
        " 0.963, 0.969, 0.975, 0.964, 0.947 at 100-350 km/h). The fluctuation (standard deviation) is the "
        "rigid one's at 100-250 km/h (x1.06, 1.05, 1.03, 1.03), as the paper says, and the flexible one's at "
        "300 and 350 km/h (x0.996, 0.986). With equal rigid-body mass properties the larger mean comes from "
        "the elastic modes; how is not isolated. (At 067f543 the check passed through the creep-force "
        "chatter.)"),
        change=("judging the force by its standard deviation (wr_left_lat_std_N): it then holds at 100-250 km/h, 4 of"
                " 6 points.")),
    "8e": dict(when="not reproduced", why=(
        "From the run at d188d0e: at 300 km/h the rigid/flexible ratio of the left wheel's force standard "
        "deviation is 0.996 lateral, 0.836 longitudinal and 0.993 vertical, so the rigid wheelset is nowhere "
        "the livelier. Both wheelsets carry Table 3's mass, inertias and centre-of-mass offset "
        "(docs/wheelset.md section 2), so the lateral and vertical fluctuations are equal within 1 % (at "
        "929f072, with 236 kg less on the FE wheelset, they were x1.06 and x1.16); the longitudinal part "
        "contradicts claim 14c as before (the elastic modes raise the flexible wheelset's longitudinal "
        "fluctuation: 861 vs 720 N)."),
        change=("a difference between the wheelsets other than their mass properties; in our model only the elastic "
                "modes differ, and they raise the flexible wheelset's forces.")),
    "9c": dict(when="not reproduced", why=(
        "From the run at d188d0e: the DMF RMS is the traction mean (T_m/r_b1 = 8.3 kN at 300 km/h) plus a "
        "fluctuation of 1.8 kN (standard deviation, 100 um, flexible); the mean is the same for both "
        "wheelsets, so the RMS ratio rigid/flexible is 0.996-1.000 at 250-350 km/h and takes the sign of the "
        "fluctuation. The rigid wheelset's DMF fluctuates less at all three speeds (standard deviation 1219 "
        "vs 1222 N at 250 km/h, 1683 vs 1808 N at 300, 2362 vs 2445 N at 350); the RMS holds at 250 km/h only"
        " by less than 0.01 %. The gap is largest at 300 km/h, where the flexible wheelset's mesh resonance "
        "lies (see 10a)."),
        change=("a mesh mode away from the fm of 250-350 km/h (see 10a); judged by the standard deviation it fails at"
                " all three speeds (rigid/flexible 0.997, 0.931, 0.966).")),
    "10a": dict(when="not reproduced", why=(
        "The pinion's torsional RMS is dominated by its response at fm, which resonates where fm (or 2fm) "
        "meets the drive's mesh mode (M3). The elastic modes move that resonance up: at 929f072, with "
        "wheelset.n_modes = 0 the flexible run equalled the rigid one (DMF at fm 886 vs 890 N at 250 km/h, "
        "838 vs 834 N at 300; pinion RMS 580 vs 582, 566 vs 565 rad/s^2; 100 um, 0.3 s), with them it gave "
        "629 N at 250 and 1003 N at 300 km/h. From the run at d188d0e (2 s cases, 100 um): the rigid DMF line"
        " at fm is the larger at 200, 250 km/h (322 vs 269 N, 758 vs 574 N) and the smaller at 300, 350 (846 "
        "vs 997 N, 448 vs 500 N); the pinion RMS ratio rigid/flexible is 0.94, 0.88, 1.07, 1.29, 0.86, 0.90 "
        "at 100-350 km/h: the rigid pinion is the livelier below the flexible resonance and the calmer at and"
        " above it, and at 100-150 km/h the same happens around the 2fm resonance."),
        change=("a mesh mode far from the fm of the studied speeds; it is set by the pinion inertia (0.121 kg m^2, "
                "derived from Table 1) and the mesh stiffness, neither given as a mode by the paper (see 13a).")),
    "13a": dict(when="partly", why=(
        "From the run at d188d0e: the wheels' torsion rises with speed at every eccentricity (flexible, left "
        "wheel 1.63, 3.20, 3.82, 4.36, 5.27, 6.25 rad/s^2 at 100-350 km/h without eccentricity, 1.70-13.9 "
        "rad/s^2 with 200 um; rho +1.00 for both wheels at every eccentricity): these 10 checks hold. Pinion "
        "and gear wheel fail at 0-150 um (rho +0.43 and +0.54) and hold at 200 um (+0.89 each): their "
        "torsional RMS follows the mesh resonance, not the speed (pinion 214, 457, 249, 451, 661, 352 rad/s^2"
        " at 100-350 km/h without eccentricity; 213, 464, 230, 416, 663, 332 at 929f072), with peaks where fm"
        " (272 km/h) or 2fm (136 km/h) meets the 2223 Hz mesh mode of the gear rig (M3); with 200 um the "
        "eccentric forcing lifts the 350 km/h value (494 rad/s^2) above the 150 and 250 km/h ones. The pinion"
        " inertia places the mode: with 0.06 kg m^2 instead of the 0.121 kg m^2 derived from Table 1 the "
        "car's pinion RMS rose from 250 to 350 km/h (406, 640, 1253 rad/s^2, 100 um, 0.3 s, at 067f543)."),
        change=("for pinion and gear at 0-150 um, a mesh mode above the fm of 350 km/h (2859 Hz), e.g. a pinion "
                "inertia of 0.06 kg m^2, below its plausible range (0.08-0.15).")),
    "13d": dict(when="not reproduced", why=(
        "From the run at d188d0e: it holds at 25 of the 30 points (left/right up to 1.71, flexible wheelset; "
        "the rigid wheelset's two wheels turn as one body). It fails at 300 and 350 km/h without eccentricity"
        " and with 50 um (left/right 0.89, 0.95 at 300 km/h; 0.86, 0.95 at 350) and at 100 km/h with 200 um "
        "by 0.2 % (1.697 vs 1.701 rad/s^2). Without eccentricity the track drives both wheels' torsion "
        "through their creep forces: the left wheel leads at 100-250 km/h (x1.08-1.11, x1.003 at 250), the "
        "right one at 300-350 km/h. The eccentricity adds mostly to the left (gear-side) wheel at speed (350 "
        "km/h, 0 -> 200 um: left 6.25 -> 13.88, right 7.25 -> 8.10 rad/s^2), but at 100 km/h the right one "
        "gains more (+0.19 against +0.07 rad/s^2): not explained. At 929f072 the check failed at 100 km/h at "
        "every eccentricity instead."),
        change=("restricting the claim to the torsion that the eccentricity drives (>= 100 um) gives 17 of 18 points "
                "(100 km/h, 200 um fails by 0.2 %); for the track-driven ordering at 300-350 km/h no change is known.")),
    "14b": dict(when="not reproduced", why=(
        "From the run at d188d0e: at 300 km/h the flexible wheelset's DMF fluctuation is the larger (standard"
        " deviation 1808 vs 1683 N, 100 um): 300 km/h lies at the flexible wheelset's mesh resonance (DMF "
        "line at fm 997 vs 846 N), which the elastic modes move up from the rigid one's (at 250 km/h 574 vs "
        "758 N; see 10a). At 250 and 350 km/h the flexible wheelset's DMF fluctuates slightly more as well "
        "(1222 vs 1219 N, 2445 vs 2362 N), so in this run the paper's ordering holds at none of the three "
        "speeds by the standard deviation."),
        change=("as 10a: a mesh mode away from the fm of 300 km/h.")),
    "15a": dict(when="partly", why=(
        "From the run at d188d0e: both eccentricities raise the bogie's vertical RMS at 300 km/h (x1.16 "
        "pinion, x1.15 gear wheel) but not its lateral one (x1.000, x0.999): the mesh force acts along a line"
        " of action in the x-z plane (eq. 2), so the eccentric mesh and inertia forces reach the bogie "
        "laterally only through the helical axial share and the lateral motion of axle and gearbox. The f2 "
        "line in the bogie's lateral acceleration is 0.016 m/s^2 against 0.45 m/s^2 vertically (pinion, 300 "
        "km/h, 2 s), beside 0.87 m/s^2 of track-driven lateral vibration at 5-40 Hz."),
        change=("none within eq. 2; a far smaller track-driven lateral bogie vibration would let the lateral effect "
                "reach 5 %.")),
    "16b": dict(when="partly", why=(
        "From the run at d188d0e: with the gear wheel's 100 um eccentricity at 300 km/h, 9 of the 14 lines "
        "are found; the five missing ones stand just below the detection rule of 6 x the local median: pinion"
        " vertical acceleration f1 (3.1 m/s^2, SNR 5.67), fm+f1 (SNR 4.84), 2fm+f1 (5.59), pinion angular "
        "acceleration fm+f1 (4.83), 2fm+f1 (5.58). The gear wheel forces the mesh about 0.12 times as much as"
        " the pinion (docs/gear.md section 3a: the light pinion side sets the effective mass, and f1 < f2), "
        "so its lines are weak on the random track-driven background that the roughness raised."),
        change=("a detection threshold of 4.5 x the local median, or a smoother rail.")),
    "17a": dict(when="reproduced", why=(
        "From the run at d188d0e, judged by the maximum over 2 s at 300 km/h: the pinion eccentricity raises "
        "the DMF, left and right LCF maxima x1.155, x1.094, x1.012, the gear wheel's x1.033, x1.039, x1.029. "
        "Fragile: the gear wheel's f1 line is small against the track-driven peaks that set the maximum (the "
        "f1 line in the left LCF is 127 N, SNR 1.6; at 929f072 it moved the maxima by +0.3 %, -0.1 % and -1.9"
        " %), so another seed can turn a ratio below 1."),
        change=("another irregularity seed or record length, for the gear-wheel part.")),
    "17b": dict(when="not reproduced", why=(
        "From the run at d188d0e: the left LCF fluctuates more than the right at 3 of the 12 points, all with"
        " the pinion eccentricity (standard deviation 900 vs 897 N at 250 km/h, 947 vs 924 N at 300, 1063 vs "
        "965 N at 350); with it at 200 km/h (812 vs 829 N), without eccentricity and with the gear wheel's "
        "the right LCF is the livelier by 0.4-4.5 % at every speed (without: 809 vs 812, 864 vs 887, 861 vs "
        "902, 911 vs 952 N at 200-350 km/h). That part comes from the track through both wheels' creep "
        "forces, and why the right wheel's is the larger is not explained. The gear path adds to the left "
        "(gear-side) wheel with the pinion's eccentric forcing, which outgrows the track's share from 250 "
        "km/h on."),
        change=("restricting the claim to the pinion eccentricity gives 3 of 4 speeds (250-350 km/h); at 200 km/h the"
                " left wheel led at 067f543 only through the creep-force chatter.")),
    "18a": dict(when="partly", why=(
        "From the run at d188d0e: of the four checks only f2 is found (pinion 100 um, left LCF at 300 km/h: "
        "533 N at 70.1 Hz, SNR 11.5). The mesh line fm is there in both cases but tiny (1.8 N, SNR 2.0): the "
        "LCF is a force in the wheelset's torsion, which the mesh reaches only through the drive's torsional "
        "compliance. The gear eccentricity's f1 line is buried (127 N at 28.8 Hz, SNR 1.6; 1.0-1.6 at 200-350"
        " km/h): the track-driven LCF fluctuation fills the 20-40 Hz band (left LCF standard deviation 865 N "
        "at 300 km/h). At 929f072, without the roughness, the same f1 line stood at SNR 4.2 (300 km/h) and 52"
        " (200 km/h)."),
        change=("a quieter 20-40 Hz band (less track-driven LCF, e.g. a smoother rail) for f1; a stiffer torsional "
                "path for fm - the detection factor 6 was fixed before the results and is kept.")),
    "19a": dict(when="partly", why=(
        "From the run at d188d0e: the pinion eccentricity's f2 line in the DMF rises with speed (640, 1063, "
        "1794, 2471 N at 200-350 km/h); the gear wheel's f1 line peaks at 300 km/h (133, 447, 690, 424 N), "
        "where f1 = 28.8 Hz meets the drive's low-frequency response: the gearbox on its hanger, the 20-40 Hz"
        " band that also carries most of the gearbox's lateral acceleration (1.55 of 2.16 m/s^2 at 300 km/h)."
        " The hanger stiffness is an estimate (gear.housing.link_stiffness = 5e6 N/m, a rubber-bushed link): "
        "with 2e7 N/m the f1 line rose monotonically (106, 316, 488, 734 N at 200-350 km/h; the studies' 2 s "
        "cases rerun with that value at 067f543, not repeated since)."),
        change=("a gearbox hanger of 2e7 N/m instead of the estimated 5e6 N/m (the paper gives no value).")),
    "19d": dict(when="partly", why=(
        "From the run at d188d0e: fm, 2fm and the pinion's fm -+ f2 are found at every speed; of the gear "
        "wheel's fm -+ f1 only fm - f1 at 300 km/h is found (53 N, SNR 6.5); the others stand below the rule "
        "(fm + f1 at 300 km/h 41 N, SNR 4.8; at 250 km/h 17 / 18 N, SNR 4.3 / 3.5; at 200 and 350 km/h SNR "
        "2.3-3.2). These sidebands are the fm response modulated by the gear wheel's eccentric motion: they "
        "come near the floor only where fm is near the mesh resonance (250-300 km/h) and are half the "
        "pinion's (fm -+ f2: 109 / 104 N at 300 km/h). At 929f072, without the roughness, the 250 and 300 km/h "
        "pairs were found (SNR 8.0-14); with the gearbox hanger at 2e7 N/m (see 19a, at "
        "067f543) the 350 km/h pair cleared the rule (SNR 12 / 6.4)."),
        change=("as 10a and 13a: where the mesh resonance lies decides at which speeds the sidebands show; a smoother"
                " rail lowers the floor they stand on.")),
}
for _c in CLAIMS:
    if _c["id"] in REASONS:
        _c["reason"] = REASONS[_c["id"]]

VERDICT_KINDS = ("reproduced", "partly", "not reproduced", "not yet run")


def verdict_kind(verdict):
    """'reproduced', 'partly', 'not reproduced' or 'not yet run' of a verdict string of trends.py."""
    for k in ("not reproduced", "not yet run", "partly", "reproduced"):
        if verdict.startswith(k):
            return k
    raise ValueError("unknown verdict '%s'" % verdict)


def render_reasons(rows):
    """Markdown of the reasons for (claim, verdict) rows: every claim not reproduced with its reason and what
    would change it, the caveats of reproduced claims, and reasons whose claim's verdict has moved."""
    miss, caveats, stale, ran = [], [], [], 0
    for cl, v in rows:
        kind, r = verdict_kind(v), cl.get("reason")
        ran += kind != "not yet run"
        if kind == "reproduced" and not (r and r["when"] == "reproduced"):
            if r:
                stale.append("- **%s**: a reason recorded for the verdict '%s' no longer applies (now %s); "
                             "update `claims.py`." % (cl["id"], r["when"], v))
            continue
        if kind == "not yet run":
            continue
        if not r:
            miss.append("- **%s** (%s, %s): no reason recorded yet." % (cl["id"], cl["figure"], v))
            continue
        moved = "" if r["when"] == kind else (" *(Written for the verdict '%s'; the verdict is now %s: check "
                                              "it.)*" % (r["when"], v))
        item = "- **%s** (%s, %s): %s *Would change the verdict:* %s%s" % (cl["id"], cl["figure"], v, r["why"],
                                                                          r["change"], moved)
        (caveats if kind == "reproduced" else miss).append(item)
    out = ["### Why not reproduced", "",
           "Reasons recorded in `examples/studies/claims.py` from %s; the figures are theirs." % REASONS_RUN, ""]
    out += miss or ["Every claim that ran is reproduced." if ran else "No claim has run yet."]
    if caveats:
        out += ["", "### Reproduced, but fragile", ""] + caveats
    if stale:
        out += ["", "### Reasons that no longer apply", ""] + stale
    return "\n".join(out)
