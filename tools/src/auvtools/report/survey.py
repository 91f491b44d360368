"""The report beyond the paper on a waypoint mission (docs/waypoints.md):
the survey preset (`scenario = "survey"`, a lawnmower of 6 lines of 100 m,
20 m apart, at 1 m/s on the default turn radius; the last waypoint passed
at about 827 s) with the paper's law and the compensated law, without a
disturbance, with the paper's disturbance (5 N, 5 N, 2 N m) and in a
current of 0.2 m/s towards 90 deg (across the survey lines).

Each run steps at the report's communication step (0.01 s, the FMU's RK4
step) to STOP_TIME = 900 s whatever the report's stop time (the mission
ends at 827 s), the disturbance and the current set in initialization
mode and held; the measures are taken from every step, the figures keep
every 10th sample (0.1 s) with the leg tracked (output `leg`). Steady:
from STEADY_FROM = 100 s on, after the start transient. Written:
results_survey.csv (one row per run), a table in results.md and the
figures survey_paths.png, survey_errors.png, survey_thrust.png."""

import csv
import math
from typing import NamedTuple

import matplotlib
import numpy as np

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.session import Session
from auvtools.fmi.stepping import record
from auvtools.report.current import LAW_COLOR, LAWS
from auvtools.report.figures import save
from auvtools.report.runs import COMPENSATED, POS_LIMIT
from auvtools.report.tables import csv_value, md_number

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

STOP_TIME = 900.0  # s: the mission's end (826.7 s) and a margin
STEADY_FROM = 100.0  # s: the steady measures leave out the start transient before
CURRENT = (0.2, 90)  # m/s, deg: towards +y, across the survey lines
CONDITIONS = (
    ("none", "no disturbance"),
    ("paper", "the paper's disturbance (5 N, 5 N, 2 N m)"),
    ("current", f"current {CURRENT[0]:g} m/s towards {CURRENT[1]} deg"),
)
FIGURE_STEP = 0.1  # s between the samples kept for the figures
# The survey preset's waypoints (core/src/reference/waypoints/presets.rs): the lines
# at y = 0, 20, ..., 100 m, the corners cut back c = 9.43 m outside
# [0, 100] m, the start at x = -34.8 m, the end at x = 0 on the last line.
_C = 9.428760399243224
_XS = (-34.8, 100 + _C, 100 + _C, -_C, -_C, 100 + _C, 100 + _C, -_C, -_C, 100 + _C, 100 + _C, 0.0)
WAYPOINTS = np.array([(x, 20.0 * (i // 2)) for i, x in enumerate(_XS)])
FIGURES = ["survey_paths.png", "survey_errors.png", "survey_thrust.png"]
OUTPUTS = ["pos_error", "heading_error", "n_p", "n_s", "x", "y", "x_d", "y_d"]
KEPT = ["pos_error", "x", "y", "x_d", "y_d", "thrust"]
CSV_COLUMNS = [
    "case",
    "law",
    "controller",
    "scenario",
    "condition",
    "tau_dis_u",
    "tau_dis_v",
    "tau_dis_r",
    "current_speed_mps",
    "current_direction_deg",
    "stop_time_s",
    "steady_from_s",
    "completed",
    "end_time_s",
    "last_leg",
    "steady_pos_error_max_m",
    "peak_pos_error_m",
    "steady_heading_error_max_deg",
    "peak_thrust_N",
    "steady_thrust_max_N",
    "rated_thrust_N",
    "time_over_rating_s",
    "message",
]


class Case(NamedTuple):
    law: str
    condition: str

    @property
    def name(self):
        return f"survey_{self.condition}_{self.law}"

    def start(self):
        """Start values: the selectors by name, and the disturbance or the
        current of the condition (direction in rad, as the FMU takes it)."""
        values = {"scenario": "survey", "controller": self.law}
        if self.condition == "paper":
            values.update(PAPER_DISTURBANCE)
        elif self.condition == "current":
            values.update(current_speed=float(CURRENT[0]), current_direction=math.radians(CURRENT[1]))
        return values


def cases():
    return [Case(law, condition) for law, _ in LAWS for condition, _ in CONDITIONS]


class SurveyRun(NamedTuple):
    case: Case
    controller: int
    scenario: int
    m: dict  # the measures, keyed as CSV_COLUMNS
    kept: dict  # every FIGURE_STEP: "t", "leg" and the series of KEPT


def simulate_survey(fmu, unzipdir, case, interval, stop_time=STOP_TIME):
    """One run to `stop_time`: the measures from every communication point
    (thrust of the busier thruster T = k_thrust n^2; the time over the
    rating counts the steps that end above it, as auvtools.report's)."""
    s = Session(fmu, unzipdir=unzipdir, name=case.name)
    s.start(case.start())
    k_thrust, max_thrust = s.get("k_thrust", "max_thrust")
    scenario, controller = s.fmu.getInteger([s.vr["scenario"], s.vr["controller"]])
    n = int(round(stop_time / interval))
    every = max(1, int(round(FIGURE_STEP / interval)))
    legs = np.zeros(n // every + 1, dtype=int)
    leg_vr = [s.vr["leg"]]
    legs[0] = s.fmu.getInteger(leg_vr)[0]

    def read_leg(i):
        if i % every == 0:
            legs[i // every] = s.fmu.getInteger(leg_vr)[0]

    values, last = record(s, OUTPUTS, n, interval, read_leg)
    completed = last == n
    message = " ".join(msg[2] for msg in s.errors())
    s.close()
    d = {name: values[: last + 1, j] for j, name in enumerate(OUTPUTS)}
    t = np.arange(last + 1) * interval
    d["thrust"] = k_thrust * np.maximum(np.abs(d["n_p"]), np.abs(d["n_s"])) ** 2
    steady = t >= STEADY_FROM - 1e-9
    m = {
        "completed": completed,
        "end_time_s": float(t[-1]),
        "rated_thrust_N": float(max_thrust),
        "last_leg": int(legs[last // every]),
        "peak_pos_error_m": float(np.max(d["pos_error"])),
        "peak_thrust_N": float(np.max(d["thrust"])),
        "time_over_rating_s": interval * int(np.count_nonzero(d["thrust"][1:] > max_thrust)),
        "steady_pos_error_max_m": None,
        "steady_heading_error_max_deg": None,
        "steady_thrust_max_N": None,
        "message": message,
    }
    if completed:
        m.update(
            steady_pos_error_max_m=float(np.max(d["pos_error"][steady])),
            steady_heading_error_max_deg=float(np.degrees(np.max(np.abs(d["heading_error"][steady])))),
            steady_thrust_max_N=float(np.max(d["thrust"][steady])),
        )
    kept = {
        "t": t[::every].copy(),
        "leg": legs[: len(t[::every])].copy(),
        **{name: d[name][::every].copy() for name in KEPT},
    }
    return SurveyRun(case, int(controller), int(scenario), m, kept)


def run_survey(fmu, unzipdir, interval):
    """Every case, in the order of cases(); one line printed per run."""
    runs = {}
    for case in cases():
        runs[case] = r = simulate_survey(fmu, unzipdir, case, interval)
        status = "completed" if r.m["completed"] else f"stopped at t = {r.m['end_time_s']:.2f} s: {r.m['message']}"
        print(f"{case.name:<36} {status}")
    return runs


# ---------------------------------------------------------------- tables

SURVEY_HEADER = (
    f"| Law | Condition | Steady pos. error from {STEADY_FROM:g} s [m] | Peak pos. error [m] "
    "| Steady heading error [deg] | Peak thrust [N] | Time over the rating [s] | Last leg | Completed |"
)


def survey_table(runs):
    lines = [SURVEY_HEADER, "|" + "---|" * (SURVEY_HEADER.count(" | ") + 1)]
    labels = dict(LAWS)
    short = {
        "none": "none",
        "paper": "paper's disturbance",
        "current": f"current {CURRENT[0]:g} m/s towards {CURRENT[1]} deg",
    }
    for c, r in runs.items():
        m = r.m
        lines.append(
            "| "
            + " | ".join(
                [
                    labels[c.law],
                    short[c.condition],
                    md_number(m["steady_pos_error_max_m"]),
                    md_number(m["peak_pos_error_m"]),
                    md_number(m["steady_heading_error_max_deg"]),
                    md_number(m["peak_thrust_N"]),
                    f"{m['time_over_rating_s']:.2f}",
                    str(m["last_leg"]),
                    "yes" if m["completed"] else "no",
                ]
            )
            + " |"
        )
    return "\n".join(lines)


def write_survey(out, runs):
    """results_survey.csv, and the lines results.md adds."""
    with open(out / "results_survey.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for c, r in runs.items():
            dis = PAPER_DISTURBANCE if c.condition == "paper" else dict.fromkeys(PAPER_DISTURBANCE, 0.0)
            speed, direction = CURRENT if c.condition == "current" else (0.0, 0)
            rec = {
                "case": c.name,
                "law": c.law,
                "controller": r.controller,
                "scenario": r.scenario,
                "condition": c.condition,
                **dis,
                "current_speed_mps": float(speed),
                "current_direction_deg": direction,
                "stop_time_s": STOP_TIME,
                "steady_from_s": STEADY_FROM,
                **r.m,
            }
            w.writerow([csv_value(key, rec[key]) for key in CSV_COLUMNS])
    r0 = next(iter(runs.values()))
    controller = next(r.controller for c, r in runs.items() if c.law == COMPENSATED)
    return [
        "",
        f"## Beyond the paper: the survey mission (scenario = {r0.scenario}; compensated: controller = {controller})",
        "",
        "<!-- survey:begin -->",
        survey_table(runs),
        "<!-- survey:end -->",
        "",
        "- Not in the paper, which has no waypoints (docs/waypoints.md): the survey preset, 6 lines of 100 m, "
        f"20 m apart, at 1 m/s; the last waypoint is passed at 826.7 s, each run goes to {STOP_TIME:g} s.",
        f"- Steady: over {STEADY_FROM:g}-{STOP_TIME:g} s, after the start transient; thrust: of the busier thruster, "
        f"T = k_thrust n^2, against the rating {r0.m['rated_thrust_N']:.2f} N (2.9 kgf); time over the rating: the "
        "total over the run; last leg: the output `leg` at the end.",
        f"- The current: {CURRENT[0]:g} m/s towards {CURRENT[1]} deg (across the lines), the inputs `current_speed` "
        "and `current_direction`, no body disturbance besides.",
        "- One row per run in results_survey.csv.",
    ]


# ---------------------------------------------------------------- figures


def _styles(runs, condition):
    paper, comp = (runs[Case(law, condition)] for law, _ in LAWS)
    return (
        paper,
        comp,
        (
            (
                paper,
                dict(
                    color=LAW_COLOR["backstepping"], lw=1.3, label=f"the paper's law (controller = {paper.controller})"
                ),
            ),
            (
                comp,
                dict(
                    color=LAW_COLOR[COMPENSATED],
                    lw=3.0,
                    alpha=0.5,
                    label=f"compensated law (controller = {comp.controller})",
                ),
            ),
        ),
    )


def _shade_legs(ax, kept):
    """Alternate legs shaded, each numbered at the top of the axes."""
    t, leg = kept["t"], kept["leg"]
    edges = np.flatnonzero(np.diff(leg)) + 1
    starts, ends = np.r_[0, edges], np.r_[edges, len(t) - 1]
    for a, b in zip(starts, ends):
        if leg[a] % 2 == 0:
            ax.axvspan(t[a], t[b], color="0.9", zorder=0)
        if t[b] - t[a] > 12:
            ax.text(
                0.5 * (t[a] + t[b]),
                0.985,
                str(leg[a]),
                transform=ax.get_xaxis_transform(),
                ha="center",
                va="top",
                fontsize=7,
                color="0.35",
            )


def fig_survey_paths(out, runs):
    """One panel per condition: the reference, both laws' paths and the
    waypoints; an enlarged inset where the paper's law is farthest off."""
    fig, axes = plt.subplots(1, 3, figsize=(17, 6.2))
    for ax, (condition, title) in zip(axes, CONDITIONS):
        paper, comp, styles = _styles(runs, condition)
        for run, style in styles[::-1]:
            ax.plot(run.kept["x"], run.kept["y"], **style)
        ref = paper.kept
        ax.plot(ref["x_d"], ref["y_d"], color="black", lw=0.9, ls="--", label="reference", zorder=5)
        ax.plot(
            WAYPOINTS[:, 0],
            WAYPOINTS[:, 1],
            "D",
            color="tab:orange",
            ms=5,
            mfc="none",
            mew=1.4,
            label="waypoints",
            zorder=6,
        )
        if condition == "current":
            ax.annotate("", xy=(-55, 28), xytext=(-55, 8), arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2.2))
            ax.text(-52, 18, f"current\n{CURRENT[0]:g} m/s", color="tab:blue", fontsize=9, va="center")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(True, lw=0.4)
        e = paper.m["steady_pos_error_max_m"]
        ax.set_title(
            f"{title}\nsteady error: paper's law {md_number(e)} m, "
            f"compensated {md_number(comp.m['steady_pos_error_max_m'])} m",
            fontsize=9.5,
        )
        steady = np.flatnonzero(paper.kept["t"] >= STEADY_FROM)
        j = int(steady[np.argmax(paper.kept["pos_error"][steady])])
        if paper.kept["pos_error"][j] > 0.05:
            w = max(1.5, 1.5 * float(paper.kept["pos_error"][j]))
            inset = ax.inset_axes([0.03, 0.42, 0.27, 0.27])
            for run, style in styles[::-1]:
                inset.plot(run.kept["x"], run.kept["y"], **dict(style, label=None))
            inset.plot(ref["x_d"], ref["y_d"], color="black", lw=0.9, ls="--", zorder=5)
            for run, style in styles:
                inset.plot(run.kept["x"][j], run.kept["y"][j], "o", color=style["color"], ms=6)
            inset.plot(ref["x_d"][j], ref["y_d"][j], "ks", ms=4, zorder=7)
            inset.set_xlim(ref["x_d"][j] - w, ref["x_d"][j] + w)
            inset.set_ylim(ref["y_d"][j] - w, ref["y_d"][j] + w)
            inset.set_aspect("equal", adjustable="box")
            inset.tick_params(labelsize=7)
            inset.set_title(f"enlarged at t = {paper.kept['t'][j]:.0f} s", fontsize=7.5)
    axes[0].legend(loc="lower left", fontsize=8, framealpha=0.9)
    fig.suptitle(
        "Beyond the paper: the survey mission through the FMU, the paper's law and the compensated law", fontsize=12
    )
    fig.tight_layout()
    save(fig, out, "survey_paths.png")


def fig_survey_errors(out, runs):
    fig, axes = plt.subplots(3, 1, figsize=(13, 10), sharex=True)
    for ax, (condition, title) in zip(axes, CONDITIONS):
        paper, _, styles = _styles(runs, condition)
        _shade_legs(ax, paper.kept)
        for run, style in styles:
            ax.semilogy(run.kept["t"], np.maximum(run.kept["pos_error"], 1e-12), **dict(style, lw=1.3, alpha=1.0))
        ax.axhline(POS_LIMIT, color="black", lw=1.0, ls="--", label=f"Table I limit, {POS_LIMIT} m")
        ax.axvline(STEADY_FROM, color="0.4", lw=0.9, ls=":", label=f"steady from {STEADY_FROM:g} s")
        ax.set_ylim(1e-10, 1e2)
        ax.set_xlim(0, STOP_TIME)
        ax.set_ylabel("pos_error [m] (log)")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="major", lw=0.4, alpha=0.6)
    axes[0].legend(loc="lower right", fontsize=8, ncol=2, framealpha=0.9)
    axes[-1].set_xlabel("time [s]  (shaded: every other leg; the numbers: the leg, output `leg`)")
    fig.suptitle("Beyond the paper: position error along the survey mission", fontsize=12)
    fig.tight_layout()
    save(fig, out, "survey_errors.png")


def fig_survey_thrust(out, runs):
    fig, axes = plt.subplots(3, 1, figsize=(13, 10), sharex=True)
    rated = next(iter(runs.values())).m["rated_thrust_N"]
    for ax, (condition, title) in zip(axes, CONDITIONS):
        paper, comp, styles = _styles(runs, condition)
        _shade_legs(ax, paper.kept)
        for run, style in styles:
            ax.plot(run.kept["t"], run.kept["thrust"], **dict(style, lw=1.1, alpha=0.85 if run is paper else 0.6))
        ax.axhline(rated, color="tab:purple", lw=1.1, ls="--", label=f"2.9 kgf rating, {rated:.2f} N")
        ax.set_xlim(0, STOP_TIME)
        ax.set_ylim(0, max(rated, paper.m["peak_thrust_N"], comp.m["peak_thrust_N"]) * 1.12)
        ax.set_ylabel("thrust of the busier thruster [N]")
        over = ", ".join(
            f"{lbl} {r.m['time_over_rating_s']:.1f} s" for (r, _), lbl in zip(styles, ("paper's law", "compensated"))
        )
        ax.set_title(f"{title}; time over the rating: {over}", fontsize=10)
        ax.grid(True, lw=0.4, alpha=0.6)
    axes[0].legend(loc="lower right", fontsize=8, ncol=3, framealpha=0.9)
    axes[-1].set_xlabel("time [s]  (shaded: every other leg; the numbers: the leg)")
    fig.suptitle(
        "Beyond the paper: thrust along the survey mission, T = k_thrust n^2 of the busier thruster", fontsize=12
    )
    fig.tight_layout()
    save(fig, out, "survey_thrust.png")
