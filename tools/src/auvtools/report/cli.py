"""Reproduces the paper's Figs. 4-9 and a results table through the packaged
FMU, and shows where the printed gain and the printed trajectories stop.

    .venv/bin/python -m auvtools.report --fmu dist/AuvTracking.fmu --out dist/report [--stop-time 500]

Every case is run through the FMU's FMI 2.0 co-simulation interface
(`fmi2DoStep` every `--interval` seconds, default 0.01 s, the FMU's internal
RK4 step) with a logger that records what the FMU reports, so a run that
the FMU stops ends with the FMU's own message. The work is split by job:
runs.py (the cases, their runs and measures),
tables.py, figures.py (the paper's cases),
compensated.py (the figures beyond the paper), current.py
(beyond the paper: both laws under an earth-fixed current) and
survey.py (beyond the paper: the survey mission).

Definitions used in the table (see docs/reproduction.md):

- steady window: the last 40 % of the run, [0.6 T, T] for stop time T
  (300-500 s for the default T = 500 s);
- steady errors: the maxima of `pos_error` and |`heading_error`|
  (psi - psi_d) over the steady window, "n/a" if the run stopped;
- peaks: maxima of |tau_u|, |tau_r|, |n_p|, |n_s| over every sample of the run;
- thruster speeds: the FMU's `n_p`, `n_s` (rad/s) in their display unit, rpm;
- time over the rating: total time during which a thruster's speed exceeds
  the speed at which it gives `max_thrust` (2.9 kgf), n = sqrt(max_thrust / k_thrust)
  (k_thrust in N/(rad/s)^2, so n in rad/s, shown in rpm);
- time to enter a limit: the first sample time from which the signal stays
  within the limit at every later sample up to T; "never" if the last
  sample is outside it or the run stopped before T. Limits of Table I:
  `pos_error` <= 0.5 m and |`heading_error`| <= 2 deg;
- thrust of one thruster: T = k_thrust n^2 from the larger of |n_p|, |n_s|
  (the peak over the run and the maximum over the steady window), against
  `max_thrust`.

Beyond the paper, the report also runs the four disturbed cases (circle and
sinusoid; the paper's constant disturbance and a slowly varying one, sway
5 N +- 2 N with a period of 100 s) with the paper's law and with the
compensated law (`controller = "compensated"`, docs/compensated.md). The
varying sway force is set as the input `tau_dis_v` before every
communication step, 5 + 2 sin(2 pi t / 100) at the step's start t, and
held over the step.

Beyond the paper too, the study of core/examples/current_study.rs through
the FMU: both laws on both paths, with and without the paper's
disturbance, in currents of 0.1, 0.2 and 0.3 m/s towards 8 directions
(every 45 deg) and in still water (200 runs; results_current.csv, a table
in results.md, and three figures).

Beyond the paper too, the survey mission (scenario = "survey", the
waypoint preset of docs/waypoints.md) with both laws, without a
disturbance, with the paper's and in a current of 0.2 m/s across the lines,
each run to 900 s whatever the stop time (the mission ends at 826.7 s);
steady there: from 100 s on (results_survey.csv, a table in results.md,
and three figures).
"""

import argparse
import pathlib
import sys
import tempfile
import time

from fmpy import extract

from auvtools.paths import ROOT
from auvtools.report.compensated import fig_compensated_errors, fig_compensated_paths, fig_observer
from auvtools.report.current import FIGURES as CURRENT_FIGURES
from auvtools.report.current import run_study, write_current
from auvtools.report.current_figures import fig_current_errors, fig_current_paths, fig_current_thrust
from auvtools.report.figures import (
    fig_errors,
    fig_limits,
    fig_paths_circle,
    fig_paths_sinusoid,
    fig_printed_gain,
    fig_printed_trajectories,
    fig_thrusters,
)
from auvtools.report.runs import CASES, REFERENCE_ONLY, SAME_RUN, VARYING, simulate
from auvtools.report.survey import FIGURES as SURVEY_FIGURES
from auvtools.report.survey import fig_survey_errors, fig_survey_paths, fig_survey_thrust, run_survey, write_survey
from auvtools.report.tables import write_tables

# The figures, in the order they are drawn.
FIGURES = [
    "fig4_circle_paths.png",
    "fig5_circle_errors.png",
    "fig6_circle_thrusters.png",
    "fig7_sinusoid_paths.png",
    "fig8_sinusoid_errors.png",
    "fig9_sinusoid_thrusters.png",
    "allowable_limits.png",
    "printed_gain.png",
    "printed_trajectories.png",
    "compensated_paths.png",
    "compensated_errors.png",
    "compensated_observer.png",
    *CURRENT_FIGURES,
    *SURVEY_FIGURES,
]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"), help="the FMU (default: dist/AuvTracking.fmu)"
    )
    p.add_argument("--out", default=str(ROOT / "dist" / "report"), help="output directory (default: dist/report)")
    p.add_argument("--stop-time", type=float, default=500.0, help="simulated time T in s (default 500)")
    p.add_argument("--interval", type=float, default=0.01, help="communication step in s (default 0.01)")
    p.add_argument(
        "--engine",
        choices=("auvtrack", "fmu"),
        default="auvtrack",
        help="the current study's runs through auvtrack.run_batch (default) or the FMU one by one",
    )
    args = p.parse_args(argv)
    if not (args.stop_time > 0 and args.interval > 0 and args.interval <= args.stop_time):
        p.error("need 0 < interval <= stop-time")
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    wall = time.perf_counter()
    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        unzipdir = extract(args.fmu, unzipdir=tmp)
        for name, label, _, start in CASES:
            if name in SAME_RUN:
                runs[name] = runs[SAME_RUN[name]]
                continue
            runs[name] = r = simulate(args.fmu, unzipdir, name, start, args.stop_time, args.interval, name in VARYING)
            status = "completed" if r.completed else f"stopped at t = {r.t[-1]:.2f} s: {r.message}"
            print(f"{label:<36} {status}")
        ref_name, ref_start = REFERENCE_ONLY
        reference = simulate(args.fmu, unzipdir, ref_name, ref_start, min(args.stop_time, 100.0), args.interval)
        current = run_study(args.fmu, unzipdir, args.stop_time, args.interval, args.engine)
        survey = run_survey(args.fmu, unzipdir, args.interval)
    T = args.stop_time
    write_tables(out, runs, T, args.interval)
    current_lines = write_current(out, current, T)
    survey_lines = write_survey(out, survey)
    with open(out / "results.md", "a") as f:
        f.write("\n".join(current_lines) + "\n")
        f.write("\n".join(survey_lines) + "\n")
    fig_paths_circle(
        out,
        runs["circle"],
        runs["circle_disturbed"],
        T,
        FIGURES[0],
        "Fig. 4 analogue: circular tracking, reference and actual paths",
    )
    fig_errors(
        out,
        runs["circle"],
        runs["circle_disturbed"],
        T,
        FIGURES[1],
        "Fig. 5 analogue: tracking errors, circular tracking",
    )
    fig_thrusters(
        out,
        runs["circle"],
        runs["circle_disturbed"],
        T,
        FIGURES[2],
        "Fig. 6 analogue: port and starboard thruster rotations, circular tracking",
    )
    fig_paths_sinusoid(
        out,
        runs["sinusoid"],
        runs["sinusoid_disturbed"],
        T,
        FIGURES[3],
        "Fig. 7 analogue: sinusoidal tracking, reference and actual paths",
    )
    fig_errors(
        out,
        runs["sinusoid"],
        runs["sinusoid_disturbed"],
        T,
        FIGURES[4],
        "Fig. 8 analogue: tracking errors, sinusoidal tracking",
    )
    fig_thrusters(
        out,
        runs["sinusoid"],
        runs["sinusoid_disturbed"],
        T,
        FIGURES[5],
        "Fig. 9 analogue: port and starboard thruster rotations, sinusoidal tracking",
    )
    fig_limits(out, runs, T)
    fig_printed_gain(out, runs, T)
    fig_printed_trajectories(out, runs, reference, T)
    fig_compensated_paths(out, runs, T)
    fig_compensated_errors(out, runs, T)
    fig_observer(out, runs, T)
    fig_current_errors(out, current, T)
    fig_current_paths(out, current, T)
    fig_current_thrust(out, current, T)
    fig_survey_paths(out, survey)
    fig_survey_errors(out, survey)
    fig_survey_thrust(out, survey)
    text = (out / "results.md").read_text()
    for marker in ("results", "current", "survey"):
        print(text.split(f"<!-- {marker}:begin -->\n")[1].split(f"\n<!-- {marker}:end -->")[0])
    print(
        f"wrote {len(FIGURES)} figures, results.csv, results_current.csv, results_survey.csv and results.md to {out} in {time.perf_counter() - wall:.1f} s"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
