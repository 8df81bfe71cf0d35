#!/usr/bin/env python3
"""Study (a), Wang et al. §3.1, Figs 6-8: rigid vs flexible wheelset, 100-350 km/h, no eccentricity.

Runs grids/rigid_flexible.json through the sweep runner and draws
  studies_fig6_bogie_rms.png        RMS of the bogie-frame lateral and vertical accelerations vs speed
  studies_fig7_gearbox_rms.png      the same for the gearbox
  studies_fig8_wheel_rail_rms.png   RMS of the longitudinal, lateral, vertical wheel-rail forces (wheelset 1)
  studies_fig8_wheel_rail_300.png   their time histories at 300 km/h
Plotting needs matplotlib (/usr/bin/python3 with Debian's python3-matplotlib); the runs do not.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import magnitudes  # noqa: E402
import plotting  # noqa: E402
import studylib  # noqa: E402

PROG = "study_rigid_flexible.py"
GRID = os.path.join(os.path.dirname(os.path.abspath(__file__)), "grids", "rigid_flexible.json")
STYLE = plotting.WHEELSET_STYLE
NO_ECC = {"pinion_eccentricity_m": 0.0, "gear_eccentricity_m": 0.0}


def main(argv=None):
    got = plotting.start(PROG, __doc__, GRID, argv)
    if isinstance(got, int):
        return got
    a, grid, results, rows, plt = got
    written = []
    if plt:
        plotting.save(plt, plotting.wheelset_figure(
            plt, rows, [("bogie_lat_acc_rms_g", 1.0, "RMS acceleration [g]", "(a) lateral"),
                        ("bogie_vert_acc_rms_g", 1.0, "RMS acceleration [g]", "(b) vertical")],
            "Bogie frame 1 (Fig 6; stars: the paper's values at 300 km/h)", NO_ECC, magnitudes.paper_marks()),
                      a.figures, "studies_fig6_bogie_rms.png", written)
        plotting.save(plt, plotting.wheelset_figure(
            plt, rows, [("gearbox_lat_acc_rms_g", 1.0, "RMS acceleration [g]", "(a) lateral"),
                        ("gearbox_vert_acc_rms_g", 1.0, "RMS acceleration [g]", "(b) vertical")],
            "Gearbox of wheelset 1 (Fig 7; stars: the paper's values at 300 km/h)", NO_ECC, magnitudes.paper_marks()),
                      a.figures, "studies_fig7_gearbox_rms.png", written)
        if any("wr_left_long_rms_N" in r for r in rows):
            plotting.save(plt, plotting.wheelset_figure(
                plt, rows, [("wr_left_long_rms_N", 1e-3, "RMS force [kN]", "(a) longitudinal"),
                            ("wr_left_lat_rms_N", 1e-3, "RMS force [kN]", "(b) lateral"),
                            ("wr_left_vert_rms_N", 1e-3, "RMS force [kN]", "(c) vertical")],
                "Wheel-rail forces, wheelset 1, left (gear-side) wheel (Fig 8 a-c)", NO_ECC),
                          a.figures, "studies_fig8_wheel_rail_rms.png", written)
            fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
            drawn = False
            for ws in ("flexible", "rigid"):
                c = [r["case"] for r in results if r["case"]["wheelset"] == ws and r["status"] != "failed"
                     and abs(r["case"]["speed_kmh"] - 300) < 1e-9]
                if not c:
                    continue
                _, ch = plotting.load_case(a.out, c[0])
                cols = studylib.resolve_wheel_rail(list(ch))
                t0 = ch["time_s"][0]
                for ax, d, name in zip(axes, ("long", "lat", "vert"), ("longitudinal", "lateral", "vertical")):
                    col = cols.get("wr_left_%s_N" % d)
                    if col:
                        st = dict(STYLE[ws])
                        st.pop("marker")
                        ax.plot([t - t0 for t in ch["time_s"]], [v * 1e-3 for v in ch[col]], lw=0.7, **st)
                        ax.set_ylabel("%s [kN]" % name)
                        drawn = True
            for ax in axes:
                ax.grid(True, alpha=0.3)
                if drawn:
                    plotting.legend(ax, loc="upper right")
            axes[-1].set_xlabel("time after settling [s]")
            fig.suptitle("Wheel-rail forces at 300 km/h, wheelset 1 left wheel (Fig 8 c-e)")
            if drawn:
                plotting.save(plt, fig, a.figures, "studies_fig8_wheel_rail_300.png", written)
            else:
                plt.close(fig)
        else:
            sys.stderr.write("%s: the channel file has no wheel-rail force columns (wr_<side>_<long|lat|vert>_N): "
                             "Fig 8 not drawn\n" % PROG)
    return plotting.finish(PROG, a, grid, results, written, plt)


if __name__ == "__main__":
    sys.exit(main())
