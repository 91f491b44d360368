"""The report beyond the paper under an earth-fixed ocean current
(docs/current.md): both laws on both paths, with and without the paper's
body disturbance, in currents of 0.1, 0.2 and 0.3 m/s towards 8
directions (every 45 deg), and in still water; the same study as
core/examples/current_study.rs, through the FMU.

Each run steps at the report's communication step (0.01 s, the FMU's RK4
step) with the current set as the inputs `current_speed` and
`current_direction` in initialization mode and held; the measures are
taken from every step, and the figures keep every 10th sample (0.1 s) of
the one case they draw over time. Written: results_current.csv (one row
per run), a table in results.md (worst over the directions), and the
figures current_errors.png, current_paths.png, current_thrust.png
(auvtools.report.current_figures draws them)."""

import csv
import math
import time
from typing import NamedTuple

import numpy as np

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.session import Session
from auvtools.fmi.stepping import record
from auvtools.report.runs import COMPENSATED, POS_LIMIT, STEADY_FRACTION, time_to_enter
from auvtools.report.tables import csv_value, md_number

SPEEDS = (0.1, 0.2, 0.3)  # m/s
DIRECTIONS_DEG = tuple(45 * k for k in range(8))  # where the water flows, from the x axis like psi
LAWS = (("backstepping", "paper's law"), (COMPENSATED, "compensated"))
SHAPES = ("circle", "sinusoid")
GOAL = 0.01  # m: the compensated law's goal at 0.2 m/s (docs/compensated.md section 9)
FIGURE_STEP = 0.1  # s between the samples kept for the figures
THRUST_SCALE = 30.0  # N, the top of the thrust figure's scale (the rating is 28.44 N)
# The case drawn over time: the circle, 0.2 m/s towards 90 deg, with the disturbance.
PATH_CASE = ("circle", True, 0.2, 90)
FIGURES = ["current_errors.png", "current_paths.png", "current_thrust.png"]
OUTPUTS = ["pos_error", "heading_error", "n_p", "n_s", "current_x_hat", "current_y_hat", "x", "y", "x_d", "y_d"]
KEPT = ["pos_error", "x", "y", "x_d", "y_d", "current_x_hat", "current_y_hat"]
CSV_COLUMNS = [
    "case",
    "law",
    "controller",
    "scenario",
    "path",
    "disturbance",
    "tau_dis_u",
    "tau_dis_v",
    "tau_dis_r",
    "current_speed_mps",
    "current_direction_deg",
    "current_direction_rad",
    "stop_time_s",
    "completed",
    "end_time_s",
    "steady_pos_error_max_m",
    "peak_pos_error_m",
    "t_enter_pos_s",
    "steady_heading_error_max_deg",
    "steady_thrust_max_N",
    "peak_thrust_N",
    "rated_thrust_N",
    "steady_current_estimate_error_max_mps",
    "message",
]
LAW_COLOR = {"backstepping": "tab:red", COMPENSATED: "tab:green"}
SPEED_STYLE = {
    0.1: dict(ls=":", marker="v", ms=4),
    0.2: dict(ls="-", marker="o", ms=5),
    0.3: dict(ls="--", marker="s", ms=4),
}

# fmi2DoStep and fmi2GetReal called with plain addresses: no ctypes array
# is made per step (the functions are those of the library FMPy loaded).


class Case(NamedTuple):
    law: str
    shape: str
    disturbed: bool
    speed: float  # m/s, 0 for still water
    direction_deg: int

    @property
    def name(self):
        water = "still" if self.speed == 0 else f"{self.speed:g}mps_{self.direction_deg}deg"
        return f"current_{self.shape}{'_disturbed' if self.disturbed else ''}_{water}_{self.law}"

    def start(self):
        """Start values: the selectors by name, the paper's disturbance if
        disturbed, and the current (direction in rad, as the FMU takes it)."""
        return {
            "scenario": self.shape,
            "controller": self.law,
            **(PAPER_DISTURBANCE if self.disturbed else {}),
            "current_speed": float(self.speed),
            "current_direction": math.radians(self.direction_deg),
        }


def cases():
    """Every run: for each law, path and disturbance, still water, then each
    speed in each direction."""
    out = []
    for law, _ in LAWS:
        for shape in SHAPES:
            for disturbed in (False, True):
                out.append(Case(law, shape, disturbed, 0.0, 0))
                out += [Case(law, shape, disturbed, v, d) for v in SPEEDS for d in DIRECTIONS_DEG]
    return out


class CurrentRun(NamedTuple):
    case: Case
    controller: int
    scenario: int
    m: dict  # the measures, keyed as CSV_COLUMNS
    kept: dict  # every FIGURE_STEP: "t" and the outputs of KEPT (the path case only)


def simulate_current(fmu, unzipdir, case, stop_time, interval, keep=False):
    """One run to `stop_time`, its measures from every communication point
    (definitions as auvtools.report's; the steady current estimate error is
    max |c_hat - c| over the steady window, the compensated law only)."""
    s = Session(fmu, unzipdir=unzipdir, name=case.name)
    s.start(case.start())
    k_thrust, max_thrust = s.get("k_thrust", "max_thrust")
    scenario, controller = s.fmu.getInteger([s.vr["scenario"], s.vr["controller"]])
    n = int(round(stop_time / interval))
    # The communication points are i * interval, as in auvtools.report.runs.
    values, last = record(s, OUTPUTS, n, interval)
    completed = last == n
    message = " ".join(msg[2] for msg in s.errors())
    s.close()
    d = {name: values[: last + 1, j] for j, name in enumerate(OUTPUTS)}
    t = np.arange(last + 1) * interval
    n_max = np.maximum(np.abs(d["n_p"]), np.abs(d["n_s"]))
    thrust = k_thrust * n_max**2
    m = {
        "completed": completed,
        "end_time_s": float(t[-1]),
        "rated_thrust_N": float(max_thrust),
        "peak_pos_error_m": float(np.max(d["pos_error"])),
        "peak_thrust_N": float(np.max(thrust)),
        "steady_pos_error_max_m": None,
        "t_enter_pos_s": None,
        "steady_heading_error_max_deg": None,
        "steady_thrust_max_N": None,
        "steady_current_estimate_error_max_mps": None,
        "message": message,
    }
    if completed:
        steady = t >= (1.0 - STEADY_FRACTION) * stop_time - 1e-9 * max(1.0, stop_time)
        m.update(
            steady_pos_error_max_m=float(np.max(d["pos_error"][steady])),
            t_enter_pos_s=time_to_enter(t, d["pos_error"] <= POS_LIMIT),
            steady_heading_error_max_deg=float(np.degrees(np.max(np.abs(d["heading_error"][steady])))),
            steady_thrust_max_N=float(np.max(thrust[steady])),
        )
        if case.law == COMPENSATED:
            cx, cy = (
                case.speed * math.cos(math.radians(case.direction_deg)),
                case.speed * math.sin(math.radians(case.direction_deg)),
            )
            err = np.hypot(d["current_x_hat"][steady] - cx, d["current_y_hat"][steady] - cy)
            m["steady_current_estimate_error_max_mps"] = float(np.max(err))
    kept = {}
    if keep:
        every = max(1, int(round(FIGURE_STEP / interval)))
        kept = {"t": t[::every].copy(), **{name: d[name][::every].copy() for name in KEPT}}
    return CurrentRun(case, int(controller), int(scenario), m, kept)


def run_study(fmu, unzipdir, stop_time, interval, engine="auvtrack"):
    """Every case of cases(); {Case: CurrentRun}. With engine "auvtrack"
    (at the FMU's own step, interval = 0.01 s) the runs go through
    auvtrack.run_batch on all cores and the drawn cases through
    auvtrack.simulate; with "fmu", or at another interval, through the FMU
    one after the other (the same measures: tests/test_report.py)."""
    wall = time.perf_counter()
    path = [c for c in cases() if (c.shape, c.disturbed, c.speed, c.direction_deg) == PATH_CASE]
    if engine == "auvtrack" and interval == FMU_STEP:
        runs = study_batch(fmu, cases(), stop_time, keep=path)
    else:
        engine = "fmu"
        runs = {c: simulate_current(fmu, unzipdir, c, stop_time, interval, keep=c in path) for c in cases()}
    stopped = sum(not r.m["completed"] for r in runs.values())
    print(
        f"current study: {len(runs)} runs of {stop_time:g} s in {time.perf_counter() - wall:.1f} s "
        f"({engine}), {stopped} stopped"
    )
    return runs


FMU_STEP = 0.01  # s, the FMU's internal step (its parameter `step`)


def study_batch(fmu, study, stop_time, keep=()):
    """The runs of `study` through auvtrack.run_batch, their measures as
    simulate_current takes them from the FMU at every step; the runs in
    `keep` also through auvtrack.simulate for their samples."""
    import auvtrack

    from auvtools.fmi.session import selectors

    starts = [c.start() for c in study]
    specs = {k: [s.get(k, 0.0) for s in starts] for k in {k for s in starts for k in s}}
    t_from = (1.0 - STEADY_FRACTION) * stop_time
    b = auvtrack.run_batch(specs, stop_time=stop_time, steady_window=(t_from, stop_time))
    sel = selectors(fmu)
    rated = next(v["start"] for v in auvtrack.variables() if v["name"] == "max_thrust")
    runs = {}
    for i, c in enumerate(study):
        done = bool(b["completed"][i])

        def at(key, i=i, done=done):
            v = float(b[key][i])
            return None if not done or math.isnan(v) else v

        m = {
            "completed": done,
            "end_time_s": float(stop_time if done else b["stop_time"][i]),
            "rated_thrust_N": float(rated),
            "peak_pos_error_m": float(b["peak_pos_error"][i]),
            "peak_thrust_N": float(b["peak_thrust"][i]),
            "steady_pos_error_max_m": at("steady_pos_error_max"),
            "t_enter_pos_s": at("enter_time"),
            "steady_heading_error_max_deg": at("steady_heading_error_max"),
            "steady_thrust_max_N": at("steady_thrust_max"),
            "steady_current_estimate_error_max_mps": at("steady_current_estimate_error_max")
            if c.law == COMPENSATED
            else None,
            "message": b["message"][i],
        }
        kept = {}
        if c in keep:
            r = auvtrack.simulate(stop_time=stop_time, output_interval=FMU_STEP, **c.start())
            every = max(1, int(round(FIGURE_STEP / FMU_STEP)))
            kept = {"t": r["time"][::every].copy(), **{name: r[name][::every].copy() for name in KEPT}}
        resolved = sel.resolve({"scenario": c.shape, "controller": c.law})
        runs[c] = CurrentRun(c, int(resolved["controller"]), int(resolved["scenario"]), m, kept)
    return runs


# ---------------------------------------------------------------- tables


def groups(runs):
    """(law, label, shape, disturbed, speed, [runs]) for each row of the
    table: still water, then each speed with its 8 directions."""
    out = []
    for law, label in LAWS:
        for shape in SHAPES:
            for disturbed in (False, True):
                for speed in (0.0, *SPEEDS):
                    sub = [
                        r
                        for c, r in runs.items()
                        if (c.law, c.shape, c.disturbed, c.speed) == (law, shape, disturbed, speed)
                    ]
                    out.append((law, label, shape, disturbed, speed, sub))
    return out


def worst(sub, key):
    """The largest value of `key` over the runs that completed, and its run;
    (None, None) if none did."""
    done = [r for r in sub if r.m[key] is not None]
    if not done:
        return None, None
    r = max(done, key=lambda r: r.m[key])
    return r.m[key], r


def summary(sub):
    """The measures of one row: worst steady position error and its
    direction, the latest entry into 0.5 m (None if a run never enters),
    the largest steady thrust, the worst estimate error, runs stopped."""
    pos, at = worst(sub, "steady_pos_error_max_m")
    enters = [r.m["t_enter_pos_s"] for r in sub]
    thrust, _ = worst(sub, "steady_thrust_max_N")
    est, _ = worst(sub, "steady_current_estimate_error_max_mps")
    return {
        "pos": pos,
        "direction": None if at is None else at.case.direction_deg,
        "enter": None if None in enters else max(enters),
        "thrust": thrust,
        "estimate": est,
        "stopped": sum(not r.m["completed"] for r in sub),
        "runs": len(sub),
    }


CURRENT_HEADER = (
    "| Law | Path | Disturbance | Current [m/s] | Worst steady pos. error [m] | Worst towards [deg] "
    "| Within 0.5 m from [s] | Steady thrust [N] | Current estimate error [m/s] | Stopped |"
)


def current_table(runs):
    """Worst over the 8 directions per law, path, disturbance and speed;
    still water (one run) first. Thrust of the busier thruster."""
    lines = [CURRENT_HEADER, "|" + "---|" * (CURRENT_HEADER.count(" | ") + 1)]
    for _, label, shape, disturbed, speed, sub in groups(runs):
        s = summary(sub)
        lines.append(
            "| "
            + " | ".join(
                [
                    label,
                    shape,
                    "paper's" if disturbed else "none",
                    "0 (still water)" if speed == 0 else f"{speed:g}",
                    md_number(s["pos"]),
                    "n/a" if speed == 0 or s["direction"] is None else str(s["direction"]),
                    "never" if s["enter"] is None else f"{s['enter']:.2f}",
                    md_number(s["thrust"]),
                    md_number(s["estimate"]),
                    f"{s['stopped']} of {s['runs']}",
                ]
            )
            + " |"
        )
    return "\n".join(lines)


def write_current(out, runs, stop_time):
    """results_current.csv, and the lines results.md adds."""
    with open(out / "results_current.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for c, r in runs.items():
            dis = PAPER_DISTURBANCE if c.disturbed else dict.fromkeys(PAPER_DISTURBANCE, 0.0)
            rec = {
                "case": c.name,
                "law": c.law,
                "controller": r.controller,
                "scenario": r.scenario,
                "path": c.shape,
                "disturbance": "paper" if c.disturbed else "none",
                **dis,
                "current_speed_mps": c.speed,
                "current_direction_deg": c.direction_deg,
                "current_direction_rad": math.radians(c.direction_deg),
                "stop_time_s": float(stop_time),
                **r.m,
            }
            w.writerow([csv_value(key, rec[key]) for key in CSV_COLUMNS])
    t_from = (1 - STEADY_FRACTION) * stop_time
    controller = next(r.controller for c, r in runs.items() if c.law == COMPENSATED)
    return [
        "",
        f"## Beyond the paper: both laws under an earth-fixed current (compensated: controller = {controller})",
        "",
        "<!-- current:begin -->",
        current_table(runs),
        "<!-- current:end -->",
        "",
        f"- Not in the paper, which has no current (docs/current.md). The current flows towards the direction given, "
        f"from the earth x axis like psi; {len(DIRECTIONS_DEG)} directions every 45 deg, set as the inputs "
        "`current_speed` and `current_direction`; disturbance \"paper's\": the paper's 5 N, 5 N, 2 N m besides.",
        f"- Worst over the directions: the largest steady position error (max over {t_from:g}-{stop_time:g} s) and the "
        'direction it comes from; within 0.5 m from: the latest entry over the directions ("never": some run is '
        "outside at the end); steady thrust: of the busier thruster, T = k_thrust n^2, the largest over the steady "
        "window and the directions; current estimate error: max |c_hat - c| (outputs `current_x_hat`, "
        "`current_y_hat`) over the steady window, the compensated law only.",
        "- One row per run in results_current.csv.",
    ]
