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
figures current_errors.png, current_paths.png, current_thrust.png."""

import csv
import math
import time
from typing import NamedTuple

import matplotlib
import numpy as np

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.session import Session
from auvtools.fmi.stepping import record
from auvtools.report.figures import REF, broken, save, steady_span
from auvtools.report.runs import COMPENSATED, POS_LIMIT, STEADY_FRACTION, time_to_enter
from auvtools.report.tables import csv_value, md_number

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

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
    "case", "law", "controller", "scenario", "path", "disturbance", "tau_dis_u", "tau_dis_v", "tau_dis_r",
    "current_speed_mps", "current_direction_deg", "current_direction_rad", "stop_time_s", "completed", "end_time_s",
    "steady_pos_error_max_m", "peak_pos_error_m", "t_enter_pos_s", "steady_heading_error_max_deg",
    "steady_thrust_max_N", "peak_thrust_N", "rated_thrust_N", "steady_current_estimate_error_max_mps", "message",
]
LAW_COLOR = {"backstepping": "tab:red", COMPENSATED: "tab:green"}
SPEED_STYLE = {0.1: dict(ls=":", marker="v", ms=4), 0.2: dict(ls="-", marker="o", ms=5), 0.3: dict(ls="--", marker="s", ms=4)}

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
            "scenario": self.shape, "controller": self.law, **(PAPER_DISTURBANCE if self.disturbed else {}),
            "current_speed": float(self.speed), "current_direction": math.radians(self.direction_deg),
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
        "completed": completed, "end_time_s": float(t[-1]), "rated_thrust_N": float(max_thrust),
        "peak_pos_error_m": float(np.max(d["pos_error"])), "peak_thrust_N": float(np.max(thrust)),
        "steady_pos_error_max_m": None, "t_enter_pos_s": None, "steady_heading_error_max_deg": None,
        "steady_thrust_max_N": None, "steady_current_estimate_error_max_mps": None, "message": message,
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
            cx, cy = case.speed * math.cos(math.radians(case.direction_deg)), case.speed * math.sin(math.radians(case.direction_deg))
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
    print(f"current study: {len(runs)} runs of {stop_time:g} s in {time.perf_counter() - wall:.1f} s "
          f"({engine}), {stopped} stopped")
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
            "completed": done, "end_time_s": float(stop_time if done else b["stop_time"][i]),
            "rated_thrust_N": float(rated), "peak_pos_error_m": float(b["peak_pos_error"][i]),
            "peak_thrust_N": float(b["peak_thrust"][i]), "steady_pos_error_max_m": at("steady_pos_error_max"),
            "t_enter_pos_s": at("enter_time"), "steady_heading_error_max_deg": at("steady_heading_error_max"),
            "steady_thrust_max_N": at("steady_thrust_max"),
            "steady_current_estimate_error_max_mps": at("steady_current_estimate_error_max") if c.law == COMPENSATED else None,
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
                    sub = [r for c, r in runs.items() if (c.law, c.shape, c.disturbed, c.speed) == (law, shape, disturbed, speed)]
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
    return {"pos": pos, "direction": None if at is None else at.case.direction_deg,
            "enter": None if None in enters else max(enters), "thrust": thrust, "estimate": est,
            "stopped": sum(not r.m["completed"] for r in sub), "runs": len(sub)}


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
        lines.append("| " + " | ".join([
            label, shape, "paper's" if disturbed else "none", "0 (still water)" if speed == 0 else f"{speed:g}",
            md_number(s["pos"]), "n/a" if speed == 0 or s["direction"] is None else str(s["direction"]),
            "never" if s["enter"] is None else f"{s['enter']:.2f}", md_number(s["thrust"]),
            md_number(s["estimate"]), f"{s['stopped']} of {s['runs']}",
        ]) + " |")
    return "\n".join(lines)


def write_current(out, runs, stop_time):
    """results_current.csv, and the lines results.md adds."""
    with open(out / "results_current.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for c, r in runs.items():
            dis = PAPER_DISTURBANCE if c.disturbed else dict.fromkeys(PAPER_DISTURBANCE, 0.0)
            rec = {
                "case": c.name, "law": c.law, "controller": r.controller, "scenario": r.scenario, "path": c.shape,
                "disturbance": "paper" if c.disturbed else "none", **dis, "current_speed_mps": c.speed,
                "current_direction_deg": c.direction_deg, "current_direction_rad": math.radians(c.direction_deg),
                "stop_time_s": float(stop_time), **r.m,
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
        "direction it comes from; within 0.5 m from: the latest entry over the directions (\"never\": some run is "
        "outside at the end); steady thrust: of the busier thruster, T = k_thrust n^2, the largest over the steady "
        "window and the directions; current estimate error: max |c_hat - c| (outputs `current_x_hat`, "
        "`current_y_hat`) over the steady window, the compensated law only.",
        "- One row per run in results_current.csv.",
    ]


# ---------------------------------------------------------------- figures


def _panels(title):
    fig, axes = plt.subplots(2, 2, figsize=(13, 9), sharex=True)
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            ax.set_title(f"{shape}, {'with the paper disturbance (5 N, 5 N, 2 N m)' if disturbed else 'no body disturbance'}",
                         fontsize=10)
            ax.set_xticks(DIRECTIONS_DEG)
            ax.set_xlim(-10, 325)
            ax.grid(True, which="both", lw=0.4, alpha=0.6)
    for ax in axes[1]:
        ax.set_xlabel("direction the current flows towards [deg from the x axis]")
    fig.suptitle(title, fontsize=12)
    return fig, axes


def _curves(ax, runs, shape, disturbed, key, floor=0.0, ceiling=None):
    """One curve per law and speed of `key` against the direction (on a log
    scale unless a `ceiling` is given: then linear, and the values above it
    drawn at it as a triangle with their number); the still-water value of
    each law as a thin horizontal line."""
    plot = ax.semilogy if ceiling is None else ax.plot
    for law, label in LAWS:
        color = LAW_COLOR[law]
        for speed in SPEEDS:
            sub = [runs[Case(law, shape, disturbed, speed, d)] for d in DIRECTIONS_DEG]
            y = np.array([np.nan if r.m[key] is None else max(r.m[key], floor) for r in sub])
            shown = y if ceiling is None else np.minimum(y, ceiling)
            plot(DIRECTIONS_DEG, shown, color=color, lw=1.4, label=f"{label}, {speed:g} m/s", **SPEED_STYLE[speed])
            if ceiling is not None and np.any(y > ceiling):
                above = np.flatnonzero(y > ceiling)
                ax.plot(np.asarray(DIRECTIONS_DEG)[above], shown[above], "^", color=color, ms=9)
                lo, hi = (f"{v:.0f}" for v in (np.min(y[above]), np.max(y[above])))
                ax.annotate(f"off scale at {speed:g} m/s: {lo if lo == hi else f'{lo}-{hi}'} N",
                            xy=(0.5, 0.97 - 0.06 * SPEEDS.index(speed)), xycoords="axes fraction", ha="center",
                            va="top", fontsize=8, color=color)
        still = runs[Case(law, shape, disturbed, 0.0, 0)].m[key]
        if still is not None and still > floor:
            ax.axhline(still, color=color, lw=0.9, ls="-.", alpha=0.8, label=f"{label}, still water")


def _legend_below(fig, ax):
    """One legend for the four panels, under them (the panel `ax` has
    every kind of line)."""
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8.5, frameon=False)


def fig_current_errors(out, runs, stop_time):
    t_from = (1 - STEADY_FRACTION) * stop_time
    fig, axes = _panels(f"Beyond the paper: steady position error (max over {t_from:g}-{stop_time:g} s) in a current, "
                        "against its direction")
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            _curves(ax, runs, shape, disturbed, "steady_pos_error_max_m", floor=1e-4)
            ax.axhline(POS_LIMIT, color="black", lw=1.0, ls="--", label=f"Table I limit, {POS_LIMIT} m")
            ax.axhline(GOAL, color="tab:blue", lw=1.2, ls="--", label=f"goal at 0.2 m/s, {GOAL} m")
            ax.set_ylim(1e-4, 1e2)
            ax.set_ylabel("steady pos_error [m] (log)")
    _legend_below(fig, axes[0, 1])
    save(fig, out, "current_errors.png")


def fig_current_thrust(out, runs, stop_time):
    t_from = (1 - STEADY_FRACTION) * stop_time
    fig, axes = _panels(f"Beyond the paper: what the current costs, steady thrust of the busier thruster "
                        f"(max over {t_from:g}-{stop_time:g} s), against its direction")
    rated = next(iter(runs.values())).m["rated_thrust_N"]
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            _curves(ax, runs, shape, disturbed, "steady_thrust_max_N", ceiling=THRUST_SCALE)
            ax.axhline(rated, color="tab:purple", lw=1.0, ls="--", label=f"2.9 kgf rating, {rated:.2f} N")
            ax.set_ylim(0, THRUST_SCALE * 1.04)
            ax.set_ylabel("steady thrust of one thruster [N]")
    _legend_below(fig, axes[0, 1])
    save(fig, out, "current_thrust.png")


def fig_current_paths(out, runs, stop_time):
    """The path case: both laws' paths against the reference with the
    current as an arrow, an enlarged view, and the position error."""
    shape, disturbed, speed, direction = PATH_CASE
    paper, comp = (runs[Case(law, shape, disturbed, speed, direction)] for law, _ in LAWS)
    styles = ((paper, dict(color=LAW_COLOR["backstepping"], lw=1.5, label=f"the paper's law (controller = {paper.controller})")),
              (comp, dict(color=LAW_COLOR[COMPENSATED], lw=3.4, alpha=0.5, label=f"compensated law (controller = {comp.controller})")))
    fig, (ax, az, ae) = plt.subplots(1, 3, figsize=(16, 5.8), gridspec_kw=dict(width_ratios=[1.15, 1, 1.2]))
    k_ref = paper.kept
    for a in (ax, az):
        for run, style in styles[::-1]:
            a.plot(run.kept["x"], run.kept["y"], **style)
        a.plot(*broken(k_ref["x_d"], k_ref["y_d"]), **REF)
        a.set_xlabel("x [m]")
        a.set_ylabel("y [m]")
        a.grid(True, lw=0.4)
    ax.plot(k_ref["x"][0], k_ref["y"][0], "ko", ms=5, label="start")
    ax.set_aspect("equal", adjustable="datalim")
    # The current: an arrow of 50 m per m/s, centred on the mean of the
    # reference over the steady window (the circle's centre).
    t = paper.kept["t"]
    steady = np.flatnonzero(t >= (1 - STEADY_FRACTION) * stop_time - 1e-9)
    idx = steady if len(steady) else np.arange(len(t))
    d, length = math.radians(direction), 50.0 * speed
    xc, yc = float(np.mean(k_ref["x_d"][idx])), float(np.mean(k_ref["y_d"][idx]))
    x0, y0 = xc - 0.5 * length * math.cos(d), yc - 0.5 * length * math.sin(d)
    ax.annotate("", xy=(x0 + length * math.cos(d), y0 + length * math.sin(d)), xytext=(x0, y0),
                arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2.2))
    ax.text(xc, min(y0, yc) - 2.0, f"current {speed:g} m/s\ntowards {direction} deg", color="tab:blue", fontsize=9,
            va="top", ha="center")
    ax.set_title(f"{shape}, paper disturbance, current {speed:g} m/s towards {direction} deg: paths", fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    # Enlarged where the paper's law is farthest off in the steady window.
    j = int(idx[np.argmax(paper.kept["pos_error"][idx])])
    w = max(2.0, 1.4 * float(paper.kept["pos_error"][j]))
    cx, cy = k_ref["x_d"][j], k_ref["y_d"][j]
    for run, style in styles:
        az.plot([cx, run.kept["x"][j]], [cy, run.kept["y"][j]], color=style["color"], lw=0.8)
        az.plot(run.kept["x"][j], run.kept["y"][j], "o", color=style["color"], ms=8)
    az.plot(cx, cy, "ks", ms=5, zorder=6)
    az.set_xlim(cx - w, cx + w)
    az.set_ylim(cy - w, cy + w)
    az.set_aspect("equal", adjustable="box")
    az.set_title(f"enlarged at t = {t[j]:.1f} s: reference (square), vehicles (dots)", fontsize=10)
    az.annotate(f"position error: paper's law {paper.kept['pos_error'][j]:.2f} m,\n"
                f"compensated {comp.kept['pos_error'][j]:.1e} m", xy=(0.02, 0.97), xycoords="axes fraction",
                va="top", fontsize=8.5, bbox=dict(boxstyle="round", fc="white", ec="0.7"))
    for run, style in styles:
        ae.semilogy(run.kept["t"], np.maximum(run.kept["pos_error"], 1e-16), **dict(style, lw=1.5, alpha=1.0))
    ae.axhline(POS_LIMIT, color="black", lw=1.0, ls="--", label=f"Table I limit, {POS_LIMIT} m")
    ae.axhline(GOAL, color="tab:blue", lw=1.2, ls="--", label=f"goal, {GOAL} m")
    steady_span(ae, stop_time)
    ae.set_xlim(0, stop_time)
    ae.set_ylim(1e-5, 1e2)
    ae.set_xlabel("time [s]  (shaded: steady window)")
    ae.set_ylabel("pos_error [m] (log)")
    ae.set_title("position error", fontsize=10)
    ae.legend(loc="upper right", fontsize=8)
    ae.grid(True, which="both", lw=0.4, alpha=0.6)
    fig.suptitle("Beyond the paper: the paper's law and the compensated law in a current, with the paper's disturbance",
                 fontsize=12)
    fig.tight_layout()
    save(fig, out, "current_paths.png")
