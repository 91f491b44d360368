"""Reproduces the paper's Figs. 4-9 and a results table through the packaged
FMU, and shows where the printed gain and the printed trajectories stop.

    .venv/bin/python tools/report.py --fmu dist/AuvTracking.fmu --out dist/report [--stop-time 500]

Every case is run through the FMU's FMI 2.0 co-simulation interface
(`fmi2DoStep` every `--interval` seconds, default 0.01 s, the FMU's internal
RK4 step) with a logger that records what the FMU reports, so a run that
the FMU stops ends with the FMU's own message.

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
  `pos_error` <= 0.5 m and |`heading_error`| <= 2 deg.
"""

import argparse
import csv
import math
import pathlib
import sys
import tempfile
import textwrap
import time

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # fmu_session: the FMI session the tests use too

from fmu_session import Session, display_unit  # noqa: E402

DISTURBANCE = {"tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0}
PRINTED_K2 = {"K2": 2.0}
POS_LIMIT = 0.5  # m, Table I: allowable error in linear displacements
HEADING_LIMIT = 2.0  # deg, Table I: allowable error in angular displacements
STEADY_FRACTION = 0.4  # the steady window is the last 40 % of the run
D_R_MIN = 0.1  # the FMU stops the controller below this margin (docs/paper-notes.md section 3)
JUBILEE_SPEED = 2.0  # m/s, Table I

OUTPUTS = [
    "x", "y", "psi", "u", "v", "r", "x_d", "y_d", "psi_d", "x_e", "y_e", "psi_e",
    "heading_error", "pos_error", "tau_u", "tau_r", "n_p", "n_s", "delta", "D_r",
]

# (name, label, group, start values)
CASES = [
    ("circle", "circle", "paper cases", {"scenario": 1}),
    ("circle_disturbed", "circle + disturbance", "paper cases", {"scenario": 1, **DISTURBANCE}),
    ("sinusoid", "sinusoid", "paper cases", {"scenario": 2}),
    ("sinusoid_disturbed", "sinusoid + disturbance", "paper cases", {"scenario": 2, **DISTURBANCE}),
    ("circle_K2_2", "circle, K2 = 2", "printed gain", {"scenario": 1, **PRINTED_K2}),
    ("circle_disturbed_K2_2", "circle + disturbance, K2 = 2", "printed gain", {"scenario": 1, **DISTURBANCE, **PRINTED_K2}),
    ("sinusoid_K2_2", "sinusoid, K2 = 2", "printed gain", {"scenario": 2, **PRINTED_K2}),
    ("sinusoid_disturbed_K2_2", "sinusoid + disturbance, K2 = 2", "printed gain", {"scenario": 2, **DISTURBANCE, **PRINTED_K2}),
    ("circle_as_printed", "circle as printed", "printed trajectories", {"scenario": 3}),
    ("circle_as_printed_disturbed", "circle as printed + disturbance", "printed trajectories", {"scenario": 3, **DISTURBANCE}),
    ("sinusoid_as_printed", "sinusoid as printed", "printed trajectories", {"scenario": 4}),
    ("sinusoid_as_printed_disturbed", "sinusoid as printed + disturbance", "printed trajectories", {"scenario": 4, **DISTURBANCE}),
]
# The printed sinusoid's reference over the whole horizon, sampled from the
# FMU in open loop with zero thrust (the closed-loop runs stop at 50 s).
REFERENCE_ONLY = ("sinusoid_as_printed_reference", {"scenario": 4, "controller": 2})

CSV_COLUMNS = [
    "case", "group", "scenario", "K2", "tau_dis_u", "tau_dis_v", "tau_dis_r",
    "stop_time_s", "completed", "end_time_s", "steady_from_s", "steady_to_s",
    "steady_pos_error_max_m", "steady_heading_error_max_deg",
    "steady_x_e_max_m", "steady_y_e_max_m", "steady_psi_e_max_deg",
    "peak_pos_error_m", "peak_heading_error_deg", "min_D_r",
    "peak_tau_u_N", "peak_tau_r_Nm", "peak_n_p_rpm", "peak_n_s_rpm", "peak_rpm",
    "rated_rpm", "time_over_rating_s",
    "t_enter_pos_s", "t_enter_heading_s", "t_enter_limits_s", "message",
]

NO_DIST = dict(color="tab:blue", lw=1.6, label="without disturbance")
DIST = dict(color="tab:red", lw=1.6, label="with disturbance (5 N, 5 N, 2 N m)")
REF = dict(color="black", lw=1.0, ls="--", label="reference", zorder=5)
# The undisturbed path lies on the reference: drawn wide and light under it.
NO_DIST_PATH = dict(NO_DIST, lw=3.4, alpha=0.45)
DPI = 100
JUMP = 0.5  # m between samples: the reference is drawn broken there


class Run:
    """The samples of one case: `t` and `d[name]` arrays, whether it reached
    the stop time, and what the FMU logged at status error or worse."""

    def __init__(self, name, start, t, d, completed, message, params):
        self.name, self.start, self.t, self.d = name, start, t, d
        self.completed, self.message, self.params = completed, message, params


def simulate(fmu, unzipdir, name, start, stop_time, interval):
    s = Session(fmu, unzipdir=unzipdir, name=name)
    s.start(start)
    params = dict(zip(["k_thrust", "max_thrust", "accel_time", "K2"], s.get("k_thrust", "max_thrust", "accel_time", "K2")))
    n = int(round(stop_time / interval))
    times, rows = [0.0], [s.get(*OUTPUTS)]
    completed = True
    # The communication points are i * interval, as FMPy's simulate_fmu takes them.
    for i in range(n):
        t0, t1 = i * interval, (i + 1) * interval
        try:
            s.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
        except FMICallException:
            completed = False
            break
        times.append(t1)
        rows.append(s.get(*OUTPUTS))
    message = " ".join(m[2] for m in s.errors())
    s.close()
    values = np.array(rows)
    d = {k: values[:, j] for j, k in enumerate(OUTPUTS)}
    # The thruster speeds in rpm, their display unit: the tables and figures
    # are in rpm, as the paper's Figs. 6 and 9.
    for key in ("n_p", "n_s"):
        unit, factor = display_unit(s.md, key)
        assert unit == "rpm", unit
        d[key] = d[key] * factor
    params["rpm_per_rad_s"] = factor
    return Run(name, start, np.array(times), d, completed, message, params)


def rated_rpm(run):
    """The speed (rpm) at which a thruster gives max_thrust: k_thrust is in
    N/(rad/s)^2, so the root is in rad/s."""
    return math.sqrt(run.params["max_thrust"] / run.params["k_thrust"]) * run.params["rpm_per_rad_s"]


def time_to_enter(t, inside):
    """First sample time from which `inside` holds at every later sample;
    None if it does not hold at the last one."""
    if len(inside) == 0 or not inside[-1]:
        return None
    outside = np.flatnonzero(~inside)
    return float(t[0] if len(outside) == 0 else t[outside[-1] + 1])


def metrics(run, stop_time):
    t, d = run.t, run.d
    t_from = (1.0 - STEADY_FRACTION) * stop_time
    heading_deg = np.degrees(np.abs(d["heading_error"]))
    n_max = np.maximum(np.abs(d["n_p"]), np.abs(d["n_s"]))
    rated = rated_rpm(run)
    over = n_max[1:] > rated
    m = {
        "completed": run.completed,
        "end_time_s": float(t[-1]),
        "steady_from_s": t_from,
        "steady_to_s": stop_time,
        "peak_pos_error_m": float(np.max(d["pos_error"])),
        "peak_heading_error_deg": float(np.max(heading_deg)),
        "min_D_r": float(np.min(d["D_r"])),
        "peak_tau_u_N": float(np.max(np.abs(d["tau_u"]))),
        "peak_tau_r_Nm": float(np.max(np.abs(d["tau_r"]))),
        "peak_n_p_rpm": float(np.max(np.abs(d["n_p"]))),
        "peak_n_s_rpm": float(np.max(np.abs(d["n_s"]))),
        "peak_rpm": float(np.max(n_max)),
        "rated_rpm": rated,
        "time_over_rating_s": float(np.sum(np.diff(t)[over])),
        "steady_pos_error_max_m": None,
        "steady_heading_error_max_deg": None,
        "steady_x_e_max_m": None,
        "steady_y_e_max_m": None,
        "steady_psi_e_max_deg": None,
        "t_enter_pos_s": None,
        "t_enter_heading_s": None,
        "t_enter_limits_s": None,
    }
    if run.completed:
        steady = t >= t_from - 1e-9 * max(1.0, stop_time)
        pos_in = d["pos_error"] <= POS_LIMIT
        head_in = heading_deg <= HEADING_LIMIT
        m.update(
            steady_pos_error_max_m=float(np.max(d["pos_error"][steady])),
            steady_heading_error_max_deg=float(np.max(heading_deg[steady])),
            steady_x_e_max_m=float(np.max(np.abs(d["x_e"][steady]))),
            steady_y_e_max_m=float(np.max(np.abs(d["y_e"][steady]))),
            steady_psi_e_max_deg=float(np.degrees(np.max(np.abs(d["psi_e"][steady])))),
            t_enter_pos_s=time_to_enter(t, pos_in),
            t_enter_heading_s=time_to_enter(t, head_in),
            t_enter_limits_s=time_to_enter(t, pos_in & head_in),
        )
    return m


# ---------------------------------------------------------------- tables


def csv_value(key, v):
    if v is None:
        return "never" if key.startswith("t_enter") else "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.12g}"
    return str(v)


def md_number(v):
    if v is None:
        return "n/a"
    if v == 0:
        return "0"
    if abs(v) < 1e-3:
        return f"{v:.1e}"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.3g}"


def md_time(m, key):
    v = m[key]
    if v is None:
        return "never"
    return f"{v:.2f}"


def md_run(m, stop_time):
    if m["completed"]:
        return f"to {stop_time:g} s"
    return f"**stopped at {m['end_time_s']:.2f} s**"


MD_HEADER = (
    "| Case | Run | Steady pos. error [m] | Steady heading error [deg] | Peak tau_u [N] "
    "| Peak tau_r [N m] | Peak thruster [rpm] | Time over 2.9 kgf [s] "
    "| Within 0.5 m from [s] | Within 2 deg from [s] | Within both from [s] |"
)


def results_table(rows, stop_time):
    lines = [MD_HEADER, "|" + "---|" * MD_HEADER.count(" | ") + "---|"]
    group = None
    for label, grp, m in rows:
        if grp != group:
            group = grp
            lines.append(f"| *{grp}* | | | | | | | | | | |")
        lines.append(
            "| " + " | ".join([
                label,
                md_run(m, stop_time),
                md_number(m["steady_pos_error_max_m"]),
                md_number(m["steady_heading_error_max_deg"]),
                md_number(m["peak_tau_u_N"]),
                md_number(m["peak_tau_r_Nm"]),
                md_number(m["peak_rpm"]),
                md_number(m["time_over_rating_s"]),
                md_time(m, "t_enter_pos_s"),
                md_time(m, "t_enter_heading_s"),
                md_time(m, "t_enter_limits_s"),
            ]) + " |"
        )
    return "\n".join(lines)


def write_tables(out, runs, stop_time, interval):
    rows = []
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for name, label, group, start in CASES:
            run = runs[name]
            m = metrics(run, stop_time)
            rows.append((label, group, m))
            rec = {
                "case": name,
                "group": group,
                "scenario": start["scenario"],
                "K2": run.params["K2"],
                **{k: float(start.get(k, 0.0)) for k in DISTURBANCE},
                "stop_time_s": float(stop_time),
                "message": run.message,
                **m,
            }
            w.writerow([csv_value(k, rec[k]) for k in CSV_COLUMNS])
    rated = rated_rpm(runs["circle"])
    stops = [(label, runs[name]) for name, label, _, _ in CASES if not runs[name].completed]
    text = [
        "# Results",
        "",
        f"Simulated through the FMU to T = {stop_time:g} s, communication step {interval:g} s, "
        f"default parameters except the case's start values. Steady window: "
        f"{(1 - STEADY_FRACTION) * stop_time:g}-{stop_time:g} s (the last 40 % of the run).",
        "",
        "<!-- results:begin -->",
        results_table(rows, stop_time),
        "<!-- results:end -->",
        "",
        "- Steady errors: maxima of `pos_error` and |psi - psi_d| (`heading_error`) over the steady window.",
        "- Peaks: over the whole run (up to the stop, for a run the FMU stopped); thruster: the larger of |n_p|, |n_s|.",
        f"- Time over 2.9 kgf: total time during which a thruster turns faster than {rated:.0f} rpm, "
        "the speed at which the FMU's thruster model (`k_thrust`) gives `max_thrust`.",
        "- Within ... from: the first sample time after which the error stays within the limit "
        f"(`pos_error` <= {POS_LIMIT} m, |`heading_error`| <= {HEADING_LIMIT:g} deg, JUBILEE's "
        "allowable errors, Table I) up to the end of the run; \"never\" if it is outside at the end "
        "or the run stopped.",
        "- The disturbance is the paper's: 5 N in surge, 5 N in sway, 2 N m in yaw, constant, body frame.",
    ]
    if stops:
        text += ["", "The FMU stopped these runs (`fmi2DoStep` returned `fmi2Error`) with the messages:", ""]
        for label, run in stops:
            text.append(f"- {label}: {run.message}")
    (out / "results.md").write_text("\n".join(text) + "\n")


# ---------------------------------------------------------------- figures


def save(fig, out, name):
    fig.savefig(out / name, dpi=DPI)
    plt.close(fig)


def mark_curve_start(ax, run):
    t0 = run.params["accel_time"]
    if run.t[-1] > t0:
        ax.axvline(t0, color="0.5", lw=0.8, ls=":")


def steady_span(ax, stop_time):
    ax.axvspan((1 - STEADY_FRACTION) * stop_time, stop_time, color="0.92", zorder=0)


def zoom_point(run, stop_time):
    """Index of the largest position error in the steady window (or over
    the whole run if it stopped)."""
    steady = run.t >= (1 - STEADY_FRACTION) * stop_time - 1e-9 if run.completed else np.ones_like(run.t, bool)
    idx = np.flatnonzero(steady)
    return int(idx[np.argmax(run.d["pos_error"][idx])])


def broken(x, y):
    """x, y with NaN inserted where consecutive samples are more than JUMP apart."""
    gaps = np.flatnonzero(np.hypot(np.diff(x), np.diff(y)) > JUMP) + 1
    return np.insert(x, gaps, np.nan), np.insert(y, gaps, np.nan)


def draw_paths(ax, a, b):
    ax.plot(a.d["x"], a.d["y"], **NO_DIST_PATH)
    ax.plot(b.d["x"], b.d["y"], **DIST)
    ax.plot(*broken(a.d["x_d"], a.d["y_d"]), **REF)
    ax.plot(a.d["x"][0], a.d["y"][0], "ko", ms=5, label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4)


def draw_zoom(ax, a, b, k, half_w, half_h):
    draw_paths(ax, a, b)
    cx, cy = a.d["x_d"][k], a.d["y_d"][k]
    for run, style, ms in ((a, NO_DIST, 11), (b, DIST, 7)):
        ax.plot([cx, run.d["x"][k]], [cy, run.d["y"][k]], color=style["color"], lw=0.8)
        ax.plot(run.d["x"][k], run.d["y"][k], "o", color=style["color"], ms=ms, alpha=0.8)
    ax.plot(cx, cy, "ks", ms=5, zorder=6)
    ax.annotate(
        f"t = {a.t[k]:.1f} s: reference point (square) and\nvehicle positions (dots) at the same time;\n"
        f"position error with disturbance {b.d['pos_error'][k]:.2f} m",
        xy=(0.02, 0.97), xycoords="axes fraction", va="top", fontsize=8.5,
        bbox=dict(boxstyle="round", fc="white", ec="0.7"),
    )
    ax.set_xlim(cx - half_w, cx + half_w)
    ax.set_ylim(cy - half_h, cy + half_h)
    ax.set_aspect("equal", adjustable="box")
    return cx, cy


def fig_paths_circle(out, a, b, stop_time, fname, title):
    fig, (ax, az) = plt.subplots(1, 2, figsize=(12, 5.6), gridspec_kw=dict(width_ratios=[1.15, 1]))
    draw_paths(ax, a, b)
    ax.set_aspect("equal", adjustable="datalim")
    k = zoom_point(b, stop_time)
    w = max(2.5, 2.5 * float(b.d["pos_error"][k]))
    cx, cy = draw_zoom(az, a, b, k, w, w)
    ax.add_patch(Rectangle((cx - w, cy - w), 2 * w, 2 * w, fill=False, ec="tab:green", lw=1.4, zorder=7))
    ax.annotate("enlarged (right)", (cx + w, cy + w), xytext=(6, 6), textcoords="offset points", color="tab:green", fontsize=9)
    ax.set_title("reference and actual paths")
    az.set_title(f"enlarged view ({2 * w:.1f} m x {2 * w:.1f} m)")
    ax.legend(loc="best", fontsize=8.5)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_paths_sinusoid(out, a, b, stop_time, fname, title):
    fig, (ax, az) = plt.subplots(2, 1, figsize=(12, 7.6), gridspec_kw=dict(height_ratios=[1, 1.15]))
    draw_paths(ax, a, b)
    k = zoom_point(b, stop_time)
    hh = max(2.0, 2.0 * float(b.d["pos_error"][k]))
    hw = 3.2 * hh
    cx, cy = draw_zoom(az, a, b, k, hw, hh)
    ax.add_patch(Rectangle((cx - hw, cy - hh), 2 * hw, 2 * hh, fill=False, ec="tab:green", lw=1.4, zorder=7))
    ax.annotate("enlarged (below)", (cx - hw, cy + hh), xytext=(-4, 2), textcoords="offset points", ha="right", color="tab:green", fontsize=9)
    ax.set_title("reference and actual paths (axes not to scale)")
    az.set_title(f"enlarged view ({2 * hw:.1f} m x {2 * hh:.1f} m, to scale)")
    ax.legend(loc="lower left", fontsize=8.5, ncol=4)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_errors(out, a, b, stop_time, fname, title):
    """Errors over the run (left) and, enlarged, the undisturbed transient
    after the path starts to curve (right), which the disturbed run's scale
    hides."""
    fig, axes = plt.subplots(3, 2, figsize=(13, 8.2), gridspec_kw=dict(width_ratios=[1.6, 1]))
    series = [("x_e", "x_e [m]", 1.0), ("y_e", "y_e [m]", 1.0), ("psi_e", "psi_e [deg]", 180 / math.pi)]
    t0 = a.params["accel_time"]
    zoom = (max(0.0, t0 - 5.0), min(stop_time, t0 + 100.0))
    inside = (a.t >= zoom[0]) & (a.t <= zoom[1])
    for row, (key, ylabel, scale) in enumerate(series):
        ax = axes[row, 0]
        steady_span(ax, stop_time)
        ax.plot(a.t, a.d[key] * scale, **NO_DIST)
        ax.plot(b.t, b.d[key] * scale, **DIST)
        ax.axhline(0, color="0.4", lw=0.6)
        mark_curve_start(ax, a)
        ax.set_ylabel(ylabel)
        ax.set_xlim(0, stop_time)
        ax.grid(True, lw=0.4)
        zx = axes[row, 1]
        zx.plot(a.t[inside], a.d[key][inside] * scale, **NO_DIST)
        zx.axhline(0, color="0.4", lw=0.6)
        mark_curve_start(zx, a)
        zx.set_xlim(*zoom)
        zx.grid(True, lw=0.4)
    axes[0, 0].set_title("tangential (x_e), cross-track (y_e) and heading (psi_e, eq. 16) errors of the transformed point",
                         fontsize=10)
    axes[0, 1].set_title(f"without disturbance, enlarged: {zoom[0]:g}-{zoom[1]:g} s", fontsize=10)
    axes[0, 0].legend(loc="upper right", fontsize=8.5)
    axes[-1, 0].set_xlabel("time [s]  (dotted: the path starts to curve; shaded: steady window)")
    axes[-1, 1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_thrusters(out, a, b, stop_time, fname, title):
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), gridspec_kw=dict(width_ratios=[1.6, 1]), sharey="row")
    rated = rated_rpm(a)
    t0 = a.params["accel_time"]
    zoom = (max(0.0, t0 - 10.0), min(stop_time, t0 + 50.0))
    for row, (key, name) in enumerate((("n_p", "port n_p"), ("n_s", "starboard n_s"))):
        for col in range(2):
            ax = axes[row, col]
            ax.plot(a.t, a.d[key], **NO_DIST)
            ax.plot(b.t, b.d[key], **DIST)
            for sgn in (1, -1):
                ax.axhline(sgn * rated, color="tab:purple", lw=1.0, ls="--",
                           label=f"2.9 kgf rating ({rated:.0f} rpm)" if sgn > 0 else None)
            mark_curve_start(ax, a)
            ax.grid(True, lw=0.4)
            if col == 0:
                ax.set_ylabel(f"{name} [rpm]")
                ax.set_xlim(0, stop_time)
            else:
                ax.set_xlim(*zoom)
        axes[row, 1].set_title(f"{name}, enlarged: {zoom[0]:g}-{zoom[1]:g} s", fontsize=10)
        axes[row, 0].set_title(f"{name}", fontsize=10)
    axes[0, 0].legend(loc="lower right", fontsize=8.5)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_limits(out, runs, stop_time):
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for col, (a, b, name) in enumerate(((runs["circle"], runs["circle_disturbed"], "circle"),
                                        (runs["sinusoid"], runs["sinusoid_disturbed"], "sinusoid"))):
        ax_p, ax_h = axes[0, col], axes[1, col]
        for run, style in ((a, NO_DIST), (b, DIST)):
            m = metrics(run, stop_time)
            ax_p.semilogy(run.t, np.maximum(run.d["pos_error"], 1e-16), **style)
            ax_h.plot(run.t, np.degrees(np.abs(run.d["heading_error"])), **style)
            for ax, key in ((ax_p, "t_enter_pos_s"), (ax_h, "t_enter_heading_s")):
                if m[key] is not None and m[key] > 0:
                    ax.axvline(m[key], color=style["color"], lw=0.9, ls="-.")
        ax_p.axhline(POS_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {POS_LIMIT} m")
        ax_h.axhline(HEADING_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {HEADING_LIMIT:g} deg")
        ax_p.set_ylim(1e-14, 1e2)
        ax_p.set_title(f"{name}: position error")
        ax_h.set_title(f"{name}: heading error")
        ax_h.set_xlabel("time [s]  (dash-dot: enters the limit for good)")
        for ax in (ax_p, ax_h):
            steady_span(ax, stop_time)
            ax.grid(True, lw=0.4)
            ax.set_xlim(0, stop_time)
        ax_p.set_ylabel("pos_error [m] (log)")
        ax_h.set_ylabel("|psi - psi_d| [deg]")
    axes[0, 0].legend(loc="center right", fontsize=8.5)
    axes[1, 0].legend(loc="upper right", fontsize=8.5)
    fig.suptitle("JUBILEE's allowable errors (Table I): 0.5 m and 2 deg")
    fig.tight_layout()
    save(fig, out, "allowable_limits.png")


def path_speed(run):
    return np.hypot(np.gradient(run.d["x_d"], run.t), np.gradient(run.d["y_d"], run.t))


def stop_label(run):
    return f"stops at t = {run.t[-1]:.2f} s" if not run.completed else "runs to the end"


def fig_printed_gain(out, runs, stop_time):
    t_max = min(stop_time, 100.0)
    shown = [
        ("circle_K2_2", "circle, K2 = 2 (sinusoid identical: same straight start)", "tab:red", "-"),
        ("sinusoid_disturbed_K2_2", "sinusoid + disturbance, K2 = 2 (as the circle's before 50 s)", "tab:orange", "-"),
        ("circle_disturbed_K2_2", "circle + disturbance, K2 = 2", "tab:green", "-"),
        ("circle", "circle, default K2 = 0.5", "tab:blue", "--"),
    ]
    fig, axes = plt.subplots(3, 1, figsize=(11, 10), sharex=True)
    ref = runs["circle"]
    cut = ref.t <= t_max + 1e-9
    axes[1].plot(ref.t[cut], path_speed(ref)[cut], color="black", lw=1.0, ls=":", label="path speed U = |p'| (from x_d, y_d)")
    for name, label, color, ls in shown:
        run = runs[name]
        sel = run.t <= t_max + 1e-9
        t, d_r = run.t[sel], run.d["D_r"][sel]
        k2 = run.params["K2"]
        lab = f"{label}: {stop_label(run)}"
        axes[0].plot(t, d_r, color=color, ls=ls, lw=1.5)
        axes[1].plot(t, run.d["u"][sel], color=color, ls=ls, lw=1.5, label=lab)
        axes[2].plot(t, k2 / (1.0 - d_r), color=color, ls=ls, lw=1.5)
        if not run.completed:
            for ax, y in ((axes[0], d_r[-1]), (axes[1], run.d["u"][sel][-1]), (axes[2], k2 / (1.0 - d_r[-1]))):
                ax.axvline(t[-1], color=color, lw=0.8, ls=":")
                ax.plot(t[-1], y, "x", color=color, ms=10, mew=2)
    axes[0].axhline(D_R_MIN, color="k", lw=1.0, ls="--", label=f"the FMU stops below D_r = {D_R_MIN}")
    axes[0].set_ylabel("margin D_r [-] (eq. 20)")
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].legend(loc="upper right", fontsize=8.5)
    axes[0].set_title("margin D_r = 1 - K2 (alpha u_d - gamma) / (beta Delta^2): the law divides by it")
    axes[1].set_ylabel("surge velocity u [m/s]")
    axes[1].legend(loc="lower right", fontsize=8.5)
    axes[2].axhline(2.0, color="tab:red", lw=1.0, ls="--", label="printed K2 = 2")
    axes[2].axhline(0.5, color="tab:blue", lw=1.0, ls="--", label="default K2 = 0.5")
    axes[2].set_ylim(0, 6)
    axes[2].set_ylabel("bound on K2 = K2 / (1 - D_r) [1/m]")
    axes[2].set_title("largest K2 with D_r > 0 at the current state; it falls as the speed rises", fontsize=10)
    axes[2].legend(loc="upper right", fontsize=8.5)
    axes[2].set_xlabel("time [s]  (x: last sample before the FMU stopped)")
    axes[2].set_xlim(0, t_max)
    for ax in axes:
        ax.grid(True, lw=0.4)
    msgs = [f"{label}: \"{runs[name].message}\"" for name, label, _, _ in shown if not runs[name].completed]
    note = "\n".join(textwrap.fill(m, 150) for m in msgs) if msgs else "no run stopped within this horizon"
    fig.suptitle("The printed gain K2 = 2: where and why the controller stops")
    # Room at the bottom for the messages: about 0.125 in per line of 7.6 pt text.
    bottom = (0.15 + 0.125 * (note.count("\n") + 2)) / fig.get_figheight()
    fig.tight_layout(rect=(0, bottom, 1, 1))
    fig.text(0.01, 0.01, "FMU messages (fmi2DoStep returned fmi2Error):\n" + note, fontsize=7.6, va="bottom", family="monospace")
    save(fig, out, "printed_gain.png")


def fig_printed_trajectories(out, runs, reference, stop_time):
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    a, b = runs["circle_as_printed"], runs["circle_as_printed_disturbed"]
    ax = axes[0, 0]
    draw_paths(ax, a, b)
    ax.set_aspect("equal", adjustable="datalim")
    steps = np.hypot(np.diff(a.d["x_d"]), np.diff(a.d["y_d"]))
    j = int(np.argmax(steps)) + 1
    if steps[j - 1] > JUMP:
        ax.annotate(f"reference jumps {steps[j - 1]:.0f} m\nat t = {a.t[j]:g} s",
                    (a.d["x_d"][j], a.d["y_d"][j]), xytext=(0.02, 0.97), textcoords="axes fraction",
                    arrowprops=dict(arrowstyle="->"), fontsize=9, va="top")
    ax.set_title("circle as printed: paths (default gains)")
    ax.legend(loc="lower center", bbox_to_anchor=(0.45, 0.12), fontsize=8)

    ax = axes[0, 1]
    rated = rated_rpm(a)
    for run, style in ((a, NO_DIST), (b, DIST)):
        ax.semilogy(run.t, np.maximum(np.maximum(np.abs(run.d["n_p"]), np.abs(run.d["n_s"])), 1.0), **style)
    ax.axhline(rated, color="tab:purple", lw=1.0, ls="--", label=f"2.9 kgf rating ({rated:.0f} rpm)")
    ax.set_ylim(10, 1e5)
    ax.set_xlim(0, stop_time)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("max(|n_p|, |n_s|) [rpm] (log)")
    ax.set_title("circle as printed: thruster speed")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(True, lw=0.4)

    c, e = runs["sinusoid_as_printed"], runs["sinusoid_as_printed_disturbed"]
    t_max = min(stop_time, 100.0)
    sel = reference.t <= t_max + 1e-9
    ax = axes[1, 0]
    ax.plot(reference.d["x_d"][sel], reference.d["y_d"][sel], color="black", lw=1.0, ls="--", label=f"reference to t = {t_max:g} s")
    for run, style in ((c, NO_DIST), (e, DIST)):
        ax.plot(run.d["x"], run.d["y"], **style)
        if not run.completed:
            ax.plot(run.d["x"][-1], run.d["y"][-1], "x", color=style["color"], ms=10, mew=2)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("sinusoid as printed: the vehicle stops at x (default gains)")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(True, lw=0.4)

    ax = axes[1, 1]
    ax.plot(reference.t[sel], path_speed(reference)[sel], color="black", lw=1.2, label="printed sinusoid: path speed U")
    default = runs["sinusoid"]
    dsel = default.t <= t_max + 1e-9
    ax.plot(default.t[dsel], path_speed(default)[dsel], color="0.5", lw=1.2, ls="-.", label="default sinusoid: path speed U")
    ax.axhline(JUBILEE_SPEED, color="tab:purple", lw=1.0, ls="--", label=f"JUBILEE's speed, {JUBILEE_SPEED:g} m/s (Table I)")
    for run, style in ((c, NO_DIST), (e, DIST)):
        if not run.completed:
            ax.axvline(run.t[-1], color=style["color"], lw=1.0, ls=":", label=f"{style['label'].split(' (')[0]}: {stop_label(run)}")
    ax.set_xlim(0, t_max)
    ax.set_ylim(0, 4.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("U [m/s]")
    ax.set_title("sinusoid as printed: the speed it asks for", fontsize=11)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, lw=0.4)
    fig.suptitle("The trajectories as printed (scenarios circle_as_printed, sinusoid_as_printed)")
    fig.tight_layout()
    save(fig, out, "printed_trajectories.png")


FIGURES = [
    "fig4_circle_paths.png", "fig5_circle_errors.png", "fig6_circle_thrusters.png",
    "fig7_sinusoid_paths.png", "fig8_sinusoid_errors.png", "fig9_sinusoid_thrusters.png",
    "allowable_limits.png", "printed_gain.png", "printed_trajectories.png",
]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"), help="the FMU (default: dist/AuvTracking.fmu)")
    p.add_argument("--out", default=str(ROOT / "dist" / "report"), help="output directory (default: dist/report)")
    p.add_argument("--stop-time", type=float, default=500.0, help="simulated time T in s (default 500)")
    p.add_argument("--interval", type=float, default=0.01, help="communication step in s (default 0.01)")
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
            runs[name] = r = simulate(args.fmu, unzipdir, name, start, args.stop_time, args.interval)
            status = "completed" if r.completed else f"stopped at t = {r.t[-1]:.2f} s: {r.message}"
            print(f"{label:<36} {status}")
        ref_name, ref_start = REFERENCE_ONLY
        reference = simulate(args.fmu, unzipdir, ref_name, ref_start, min(args.stop_time, 100.0), args.interval)
    T = args.stop_time
    write_tables(out, runs, T, args.interval)
    fig_paths_circle(out, runs["circle"], runs["circle_disturbed"], T, FIGURES[0], "Fig. 4 analogue: circular tracking, reference and actual paths")
    fig_errors(out, runs["circle"], runs["circle_disturbed"], T, FIGURES[1], "Fig. 5 analogue: tracking errors, circular tracking")
    fig_thrusters(out, runs["circle"], runs["circle_disturbed"], T, FIGURES[2], "Fig. 6 analogue: port and starboard thruster rotations, circular tracking")
    fig_paths_sinusoid(out, runs["sinusoid"], runs["sinusoid_disturbed"], T, FIGURES[3], "Fig. 7 analogue: sinusoidal tracking, reference and actual paths")
    fig_errors(out, runs["sinusoid"], runs["sinusoid_disturbed"], T, FIGURES[4], "Fig. 8 analogue: tracking errors, sinusoidal tracking")
    fig_thrusters(out, runs["sinusoid"], runs["sinusoid_disturbed"], T, FIGURES[5], "Fig. 9 analogue: port and starboard thruster rotations, sinusoidal tracking")
    fig_limits(out, runs, T)
    fig_printed_gain(out, runs, T)
    fig_printed_trajectories(out, runs, reference, T)
    print((out / "results.md").read_text().split("<!-- results:begin -->\n")[1].split("\n<!-- results:end -->")[0])
    print(f"wrote {len(FIGURES)} figures, results.csv and results.md to {out} in {time.perf_counter() - wall:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
