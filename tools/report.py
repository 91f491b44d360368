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
  `pos_error` <= 0.5 m and |`heading_error`| <= 2 deg;
- thrust of one thruster: T = k_thrust n^2 from the larger of |n_p|, |n_s|
  (the peak over the run and the maximum over the steady window), against
  `max_thrust`.

Beyond the paper, the report also runs the four disturbed cases (circle and
sinusoid; the paper's constant disturbance and a slowly varying one, sway
5 N +- 2 N with a period of 100 s) with the paper's law and with the
compensated law (`controller = 3`, docs/compensated.md). The varying sway
force is set as the input `tau_dis_v` before every communication step,
5 + 2 sin(2 pi t / 100) at the step's start t, and held over the step.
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
from fmpy.fmi2 import fmi2Real, fmi2ValueReference  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from auvfmu.session import Session, display_unit  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent

DISTURBANCE = {"tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0}
PRINTED_K2 = {"K2": 2.0}
POS_LIMIT = 0.5  # m, Table I: allowable error in linear displacements
HEADING_LIMIT = 2.0  # deg, Table I: allowable error in angular displacements
STEADY_FRACTION = 0.4  # the steady window is the last 40 % of the run
D_R_MIN = 0.1  # the FMU stops the controller below this margin (docs/paper-notes.md section 3)
JUBILEE_SPEED = 2.0  # m/s, Table I
COMPENSATED = {"controller": 3}  # the compensated law (docs/compensated.md), beyond the paper
# The slowly varying disturbance: sway SWAY_MEAN +- SWAY_AMPLITUDE with
# period SWAY_PERIOD, surge and yaw as in the paper.
SWAY_MEAN, SWAY_AMPLITUDE, SWAY_PERIOD = 5.0, 2.0, 100.0

OUTPUTS = [
    "x", "y", "psi", "u", "v", "r", "x_d", "y_d", "psi_d", "x_e", "y_e", "psi_e",
    "heading_error", "pos_error", "tau_u", "tau_r", "n_p", "n_s", "delta", "D_r",
    "tau_dis_u_hat", "tau_dis_v_hat", "tau_dis_r_hat",
    # The inputs: the disturbance in effect over the step that ends at the sample.
    "tau_dis_u", "tau_dis_v", "tau_dis_r",
]
ESTIMATES = [("tau_dis_u", "tau_dis_u_hat"), ("tau_dis_v", "tau_dis_v_hat"), ("tau_dis_r", "tau_dis_r_hat")]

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
BEYOND = "beyond the paper: the compensated law (controller = 3)"
for _shape, _scenario in (("circle", 1), ("sinusoid", 2)):
    CASES += [
        (f"{_shape}_disturbed_paper_law", f"{_shape} + disturbance, paper's law", BEYOND, {"scenario": _scenario, **DISTURBANCE}),
        (f"{_shape}_disturbed_compensated", f"{_shape} + disturbance, compensated", BEYOND,
         {"scenario": _scenario, **DISTURBANCE, **COMPENSATED}),
        (f"{_shape}_varying", f"{_shape} + varying disturbance, paper's law", BEYOND, {"scenario": _scenario, **DISTURBANCE}),
        (f"{_shape}_varying_compensated", f"{_shape} + varying disturbance, compensated", BEYOND,
         {"scenario": _scenario, **DISTURBANCE, **COMPENSATED}),
    ]
# Cases whose sway force varies (the input tau_dis_v is driven), and cases
# that repeat another's run: the group beyond the paper shows the paper's
# law under the constant disturbance beside the compensated law.
VARYING = {"circle_varying", "circle_varying_compensated", "sinusoid_varying", "sinusoid_varying_compensated"}
SAME_RUN = {"circle_disturbed_paper_law": "circle_disturbed", "sinusoid_disturbed_paper_law": "sinusoid_disturbed"}
# The printed sinusoid's reference over the whole horizon, sampled from the
# FMU in open loop with zero thrust (the closed-loop runs stop at 50 s).
REFERENCE_ONLY = ("sinusoid_as_printed_reference", {"scenario": 4, "controller": 2})

CSV_COLUMNS = [
    "case", "group", "scenario", "controller", "K2", "tau_dis_u", "tau_dis_v", "tau_dis_r",
    "tau_dis_v_amplitude", "tau_dis_v_period_s",
    "stop_time_s", "completed", "end_time_s", "steady_from_s", "steady_to_s",
    "steady_pos_error_max_m", "steady_heading_error_max_deg",
    "steady_x_e_max_m", "steady_y_e_max_m", "steady_psi_e_max_deg",
    "peak_pos_error_m", "peak_heading_error_deg", "min_D_r",
    "peak_tau_u_N", "peak_tau_r_Nm", "peak_n_p_rpm", "peak_n_s_rpm", "peak_rpm",
    "rated_rpm", "time_over_rating_s", "peak_thrust_N", "steady_thrust_max_N", "rated_thrust_N",
    "steady_dis_u_hat_error_max_N", "steady_dis_v_hat_error_max_N", "steady_dis_r_hat_error_max_Nm",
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


def sway_force(t):
    """The slowly varying sway disturbance at time(s) t."""
    return SWAY_MEAN + SWAY_AMPLITUDE * np.sin(2.0 * np.pi * np.asarray(t) / SWAY_PERIOD)


def simulate(fmu, unzipdir, name, start, stop_time, interval, varying=False):
    """Runs one case; with `varying`, the input tau_dis_v is set to
    sway_force(t0) before the step from each communication point t0."""
    s = Session(fmu, unzipdir=unzipdir, name=name)
    s.start(start)
    names = ["k_thrust", "max_thrust", "accel_time", "K2", "L_obs"]
    params = dict(zip(names, s.get(*names)))
    n = int(round(stop_time / interval))
    # The communication points are i * interval, as FMPy's simulate_fmu takes them.
    sway = sway_force(np.arange(n) * interval) if varying else None
    # Every output at every communication point, read by one fmi2GetReal
    # into a buffer kept for the run (FMPy's getReal builds its arrays anew
    # on every call, which would be most of the report's time).
    vrs = (fmi2ValueReference * len(OUTPUTS))(*[s.vr[k] for k in OUTPUTS])
    buf = (fmi2Real * len(OUTPUTS))()
    view = np.ctypeslib.as_array(buf)
    vr_sway = (fmi2ValueReference * 1)(s.vr["tau_dis_v"])
    sway_buf = (fmi2Real * 1)()
    values = np.empty((n + 1, len(OUTPUTS)))

    def sample(j):
        s.fmu.fmi2GetReal(s.fmu.component, vrs, len(OUTPUTS), buf)
        values[j] = view

    sample(0)
    completed, last = True, 0
    for i in range(n):
        t0, t1 = i * interval, (i + 1) * interval
        if varying:
            sway_buf[0] = float(sway[i])
            s.fmu.fmi2SetReal(s.fmu.component, vr_sway, 1, sway_buf)
        try:
            s.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
        except FMICallException:
            completed = False
            break
        sample(i + 1)
        last = i + 1
    times = np.arange(last + 1) * interval
    message = " ".join(m[2] for m in s.errors())
    s.close()
    d = {k: values[: last + 1, j].copy() for j, k in enumerate(OUTPUTS)}
    # The thruster speeds in rpm, their display unit: the tables and figures
    # are in rpm, as the paper's Figs. 6 and 9.
    for key in ("n_p", "n_s"):
        unit, factor = display_unit(s.md, key)
        assert unit == "rpm", unit
        d[key] = d[key] * factor
    params["rpm_per_rad_s"] = factor
    params["controller"] = start.get("controller", 1)
    params["varying"] = varying
    return Run(name, start, times, d, completed, message, params)


def thrust(run, rpm):
    """Thrust (N) of a thruster turning at `rpm`: T = k_thrust n^2, n in rad/s."""
    return run.params["k_thrust"] * (np.asarray(rpm) / run.params["rpm_per_rad_s"]) ** 2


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
        "peak_thrust_N": float(thrust(run, np.max(n_max))),
        "steady_thrust_max_N": None,
        "rated_thrust_N": float(run.params["max_thrust"]),
        "steady_dis_u_hat_error_max_N": None,
        "steady_dis_v_hat_error_max_N": None,
        "steady_dis_r_hat_error_max_Nm": None,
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
            steady_thrust_max_N=float(thrust(run, np.max(n_max[steady]))),
        )
        if run.params["controller"] == COMPENSATED["controller"]:
            for (true, est), key in zip(ESTIMATES, ("steady_dis_u_hat_error_max_N", "steady_dis_v_hat_error_max_N",
                                                    "steady_dis_r_hat_error_max_Nm")):
                m[key] = float(np.max(np.abs(d[est][steady] - d[true][steady])))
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
    "| Peak tau_r [N m] | Peak thruster [rpm] | Peak thrust [N] | Time over 2.9 kgf [s] "
    "| Within 0.5 m from [s] | Within 2 deg from [s] | Within both from [s] |"
)


def results_table(rows, stop_time):
    lines = [MD_HEADER, "|" + "---|" * MD_HEADER.count(" | ") + "---|"]
    group = None
    for label, grp, m in rows:
        if grp != group:
            group = grp
            lines.append(f"| *{grp}* |" + " |" * MD_HEADER.count(" | "))
        lines.append(
            "| " + " | ".join([
                label,
                md_run(m, stop_time),
                md_number(m["steady_pos_error_max_m"]),
                md_number(m["steady_heading_error_max_deg"]),
                md_number(m["peak_tau_u_N"]),
                md_number(m["peak_tau_r_Nm"]),
                md_number(m["peak_rpm"]),
                md_number(m["peak_thrust_N"]),
                md_number(m["time_over_rating_s"]),
                md_time(m, "t_enter_pos_s"),
                md_time(m, "t_enter_heading_s"),
                md_time(m, "t_enter_limits_s"),
            ]) + " |"
        )
    return "\n".join(lines)


LAWS_HEADER = (
    "| Case | Law | Run | Steady pos. error [m] | Within 0.5 m from [s] | Steady heading error [deg] "
    "| Peak thrust [N] | Steady thrust [N] | Time over 2.9 kgf [s] | Steady sway estimate error [N] |"
)


def laws_table(rows, stop_time):
    """Beyond the paper: the disturbed cases, the paper's law beside the
    compensated one; thrust of one thruster against the 2.9 kgf rating."""
    lines = [LAWS_HEADER, "|" + "---|" * (LAWS_HEADER.count(" | ") + 1)]
    for name, label, m in rows:
        case, law = label.rsplit(", ", 1)
        lines.append("| " + " | ".join([
            case, law, md_run(m, stop_time),
            md_number(m["steady_pos_error_max_m"]),
            md_time(m, "t_enter_pos_s"),
            md_number(m["steady_heading_error_max_deg"]),
            md_number(m["peak_thrust_N"]),
            md_number(m["steady_thrust_max_N"]),
            md_number(m["time_over_rating_s"]),
            md_number(m["steady_dis_v_hat_error_max_N"]),
        ]) + " |")
    return "\n".join(lines)


def write_tables(out, runs, stop_time, interval):
    rows, beyond = [], []
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for name, label, group, start in CASES:
            run = runs[name]
            m = metrics(run, stop_time)
            rows.append((label, group, m))
            if group == BEYOND:
                beyond.append((name, label, m))
            rec = {
                "case": name,
                "group": group,
                "scenario": start["scenario"],
                "controller": run.params["controller"],
                "K2": run.params["K2"],
                **{k: float(start.get(k, 0.0)) for k in DISTURBANCE},
                "tau_dis_v_amplitude": SWAY_AMPLITUDE if run.params["varying"] else 0.0,
                "tau_dis_v_period_s": SWAY_PERIOD if run.params["varying"] else None,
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
        f"- Peak thrust: T = k_thrust n^2 of the faster thruster at its peak; the rating is "
        f"{runs['circle'].params['max_thrust']:.2f} N (2.9 kgf).",
        "- The disturbance is the paper's: 5 N in surge, 5 N in sway, 2 N m in yaw, constant, body frame.",
        f"- {BEYOND[0].upper() + BEYOND[1:]}, docs/compensated.md: not in the paper. \"varying\": the sway "
        f"force is {SWAY_MEAN:g} N +- {SWAY_AMPLITUDE:g} N, a sinusoid of period {SWAY_PERIOD:g} s "
        "(the input `tau_dis_v`, set before every step); surge and yaw as in the paper. The rows of the paper's "
        "law under the constant disturbance repeat those of the paper cases.",
    ]
    text += [
        "",
        "## Beyond the paper: the paper's law and the compensated law under disturbance",
        "",
        "<!-- compensated:begin -->",
        laws_table(beyond, stop_time),
        "<!-- compensated:end -->",
        "",
        f"- Thrust: of the faster thruster, T = k_thrust n^2; peak over the run, steady: the maximum over "
        f"the steady window; the rating is {runs['circle'].params['max_thrust']:.2f} N (2.9 kgf).",
        "- Steady sway estimate error: max |tau_dis_v - tau_dis_v_hat| over the steady window "
        "(the compensated law's observer; n/a for the paper's law, which has none).",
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


def mark_instant(ax, ref, k, marked, text, fontsize, half_w, half_h):
    """An enlarged view around the reference point of sample `k`: each
    (run, style, marker size) of `marked` as a dot joined to that point,
    the point as a square, `text` in a box; returns the point."""
    cx, cy = ref.d["x_d"][k], ref.d["y_d"][k]
    for run, style, ms in marked:
        ax.plot([cx, run.d["x"][k]], [cy, run.d["y"][k]], color=style["color"], lw=0.8)
        ax.plot(run.d["x"][k], run.d["y"][k], "o", color=style["color"], ms=ms, alpha=0.8)
    ax.plot(cx, cy, "ks", ms=5, zorder=6)
    ax.annotate(
        text, xy=(0.02, 0.97), xycoords="axes fraction", va="top", fontsize=fontsize,
        bbox=dict(boxstyle="round", fc="white", ec="0.7"),
    )
    ax.set_xlim(cx - half_w, cx + half_w)
    ax.set_ylim(cy - half_h, cy + half_h)
    ax.set_aspect("equal", adjustable="box")
    return cx, cy


def draw_zoom(ax, a, b, k, half_w, half_h):
    draw_paths(ax, a, b)
    text = (f"t = {a.t[k]:.1f} s: reference point (square) and\nvehicle positions (dots) at the same time;\n"
            f"position error with disturbance {b.d['pos_error'][k]:.2f} m")
    return mark_instant(ax, a, k, ((a, NO_DIST, 11), (b, DIST, 7)), text, 8.5, half_w, half_h)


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


# ---------------------------------------------------------------- beyond the paper: the compensated law

PAPER_LAW = dict(color="tab:red", lw=1.5, label="the paper's law")
COMP_LAW = dict(color="tab:green", lw=1.5, label="compensated law (controller = 3)")
# The compensated path lies on the reference: drawn wide and light under it.
COMP_PATH = dict(COMP_LAW, lw=3.6, alpha=0.5)
TRUE_DIS = dict(color="black", lw=1.1, ls="--", label="true disturbance")
SHAPES = (("circle", "circle"), ("sinusoid", "sinusoid"))
DISTURBANCES = (("disturbed", "constant disturbance (5 N, 5 N, 2 N m)"),
                ("varying", f"varying: sway {SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s"))


def law_pair(runs, shape, kind):
    """(the paper's law, the compensated law) for a disturbed case."""
    return runs[f"{shape}_{kind}" if kind == "varying" else f"{shape}_disturbed"], runs[f"{shape}_{kind}_compensated"]


def draw_law_zoom(ax, paper, comp, k, half_w, half_h):
    ax.plot(comp.d["x"], comp.d["y"], **COMP_PATH)
    ax.plot(paper.d["x"], paper.d["y"], **PAPER_LAW)
    ax.plot(*broken(paper.d["x_d"], paper.d["y_d"]), **REF)
    text = (f"t = {paper.t[k]:.1f} s: reference (square), vehicles (dots)\n"
            f"position error: paper's law {paper.d['pos_error'][k]:.2f} m,\ncompensated {comp.d['pos_error'][k]:.1e} m")
    mark_instant(ax, paper, k, ((comp, COMP_LAW, 11), (paper, PAPER_LAW, 7)), text, 8, half_w, half_h)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4)


def fig_compensated_paths(out, runs, stop_time):
    fig, axes = plt.subplots(2, 3, figsize=(14, 8.8), gridspec_kw=dict(width_ratios=[1.25, 1, 1]))
    for row, (shape, name) in enumerate(SHAPES):
        paper, comp = law_pair(runs, shape, "disturbed")
        ax = axes[row, 0]
        ax.plot(comp.d["x"], comp.d["y"], **COMP_PATH)
        ax.plot(paper.d["x"], paper.d["y"], **PAPER_LAW)
        ax.plot(*broken(paper.d["x_d"], paper.d["y_d"]), **REF)
        ax.plot(paper.d["x"][0], paper.d["y"][0], "ko", ms=5, label="start")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(True, lw=0.4)
        if shape == "circle":
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_title(f"{name}, constant disturbance: paths")
        else:
            ax.set_title(f"{name}, constant disturbance: paths (axes not to scale)")
        for col, (kind, label) in enumerate(DISTURBANCES, start=1):
            paper, comp = law_pair(runs, shape, kind)
            k = zoom_point(paper, stop_time)
            w = max(2.0, 2.5 * float(paper.d["pos_error"][k]))
            draw_law_zoom(axes[row, col], paper, comp, k, w, w)
            axes[row, col].set_title(f"{name}, {label.split(':')[0].split(' (')[0]}: enlarged ({2 * w:.1f} m)", fontsize=10)
    axes[0, 0].legend(loc="best", fontsize=8.5)
    fig.suptitle("Beyond the paper: the paper's law and the compensated law under disturbance\n"
                 f"(enlarged where the paper's law is farthest off in the steady window; "
                 f"varying: sway {SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s)", fontsize=12)
    fig.tight_layout()
    save(fig, out, "compensated_paths.png")


def fig_compensated_errors(out, runs, stop_time):
    fig, axes = plt.subplots(4, 2, figsize=(13, 12.5), sharex=True)
    row = 0
    for shape, name in SHAPES:
        for kind, label in DISTURBANCES:
            paper, comp = law_pair(runs, shape, kind)
            ax_p, ax_h = axes[row]
            for run, style in ((paper, PAPER_LAW), (comp, COMP_LAW)):
                m = metrics(run, stop_time)
                ax_p.semilogy(run.t, np.maximum(run.d["pos_error"], 1e-16), **style)
                ax_h.plot(run.t, np.degrees(run.d["heading_error"]), **style)
                if m["t_enter_pos_s"] is not None and m["t_enter_pos_s"] > 0:
                    ax_p.axvline(m["t_enter_pos_s"], color=style["color"], lw=0.9, ls="-.")
            ax_p.axhline(POS_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {POS_LIMIT} m")
            for sgn in (1, -1):
                ax_h.axhline(sgn * HEADING_LIMIT, color="k", lw=1.0, ls="--",
                             label=f"limit ±{HEADING_LIMIT:g} deg" if sgn > 0 else None)
            ax_p.set_ylim(1e-14, 1e2)
            ax_p.set_ylabel("pos_error [m] (log)")
            ax_h.set_ylabel("psi - psi_d [deg]")
            ax_p.set_title(f"{name}, {label}: position error", fontsize=9.5)
            ax_h.set_title(f"{name}, {label}: heading error", fontsize=9.5)
            for ax in (ax_p, ax_h):
                steady_span(ax, stop_time)
                mark_curve_start(ax, paper)
                ax.grid(True, lw=0.4)
                ax.set_xlim(0, stop_time)
            row += 1
    axes[0, 0].legend(loc="center right", fontsize=8)
    axes[0, 1].legend(loc="lower right", fontsize=8)
    axes[-1, 0].set_xlabel("time [s]  (dash-dot: within 0.5 m for good; dotted: the path starts to curve; shaded: steady window)",
                           fontsize=8.5)
    axes[-1, 1].set_xlabel("time [s]")
    fig.suptitle("Beyond the paper: errors under disturbance, the paper's law and the compensated law\n"
                 "(the heading limit is out of reach for any law: against the side force the vehicle crabs)", fontsize=12)
    fig.tight_layout()
    save(fig, out, "compensated_errors.png")


def fig_observer(out, runs, stop_time):
    """The estimates against the true disturbance (left: the constant one,
    over the first seconds; middle: the varying one, over the run), and the
    estimation error (right): exponential at the rate L_obs for the
    constant disturbance, a lag of about |d tau_dis_v / dt| / L_obs for the
    varying one (docs/compensated.md, C3)."""
    fig, axes = plt.subplots(3, 3, figsize=(15, 9.5), gridspec_kw=dict(width_ratios=[1, 1.4, 1.2]))
    t_early = min(stop_time, 40.0)
    units = (("surge X", "N"), ("sway Y", "N"), ("yaw N", "N m"))
    shape_style = {"circle": dict(color="tab:green", lw=1.5), "sinusoid": dict(color="tab:olive", lw=1.3, ls=(0, (4, 2)))}
    l_obs = runs["circle_disturbed_compensated"].params["L_obs"]
    for row, ((true, est), (axis, unit)) in enumerate(zip(ESTIMATES, units)):
        for col, (kind, _) in enumerate(DISTURBANCES):
            ax = axes[row, col]
            t_max = t_early if kind == "disturbed" else stop_time
            for shape, name in SHAPES:
                comp = runs[f"{shape}_{kind}_compensated"]
                sel = comp.t <= t_max + 1e-9
                ax.plot(comp.t[sel], comp.d[est][sel], label=f"estimate, {name}", **shape_style[shape])
            ref = runs[f"circle_{kind}_compensated"]
            sel = ref.t <= t_max + 1e-9
            ax.plot(ref.t[sel], ref.d[true][sel], **TRUE_DIS)
            ax.set_xlim(0, t_max)
            ax.set_ylabel(f"{axis} [{unit}]")
            ax.grid(True, lw=0.4)
    # Right, top: the constant disturbance's estimation error, log scale.
    ax = axes[0, 2]
    t_max = min(stop_time, 80.0)
    comp = runs["circle_disturbed_compensated"]
    sel = comp.t <= t_max + 1e-9
    for (true, est), (axis, unit), color in zip(ESTIMATES, units, ("tab:blue", "tab:green", "tab:purple")):
        err = np.abs(comp.d[est] - comp.d[true])[sel]
        ax.semilogy(comp.t[sel], np.maximum(err, 1e-16), color=color, lw=1.3, label=f"{axis} [{unit}]")
    ax.semilogy(comp.t[sel], 5.0 * np.exp(-l_obs * comp.t[sel]), color="black", lw=1.0, ls="--",
                label=f"5 exp(-L_obs t), L_obs = {l_obs:g} 1/s")
    ax.set_ylim(1e-16, 10)
    ax.set_xlim(0, t_max)
    ax.set_ylabel("|estimate - true| (log)")
    ax.set_title("constant disturbance, circle: estimation error", fontsize=10)
    ax.legend(loc="upper right", fontsize=7.5)
    # Right, middle: the varying sway force's estimation error, linear.
    ax = axes[1, 2]
    for shape, name in SHAPES:
        comp = runs[f"{shape}_varying_compensated"]
        ax.plot(comp.t, comp.d["tau_dis_v"] - comp.d["tau_dis_v_hat"], label=name, **shape_style[shape])
    lag = SWAY_AMPLITUDE * 2 * np.pi / SWAY_PERIOD / l_obs
    for sgn in (1, -1):
        ax.axhline(sgn * lag, color="black", lw=1.0, ls="--",
                   label=f"±max|dY/dt| / L_obs = ±{lag:.3f} N" if sgn > 0 else None)
    ax.set_ylim(-2.5 * lag, 2.5 * lag)
    ax.set_xlim(0, stop_time)
    ax.set_ylabel("true - estimate, sway [N]")
    ax.set_title("varying sway force: estimation error (a lag)", fontsize=10)
    ax.legend(loc="lower right", fontsize=7.5, ncol=3)
    ax.grid(True, lw=0.4)
    axes[0, 2].grid(True, lw=0.4)
    # Right, bottom: the steady numbers.
    ax = axes[2, 2]
    ax.axis("off")
    lines = [f"steady window {(1 - STEADY_FRACTION) * stop_time:g}-{stop_time:g} s: max |estimate - true|", ""]
    for shape, name in SHAPES:
        for kind, label in (("disturbed", "constant"), ("varying", "varying")):
            m = metrics(runs[f"{shape}_{kind}_compensated"], stop_time)
            vals = [m["steady_dis_u_hat_error_max_N"], m["steady_dis_v_hat_error_max_N"], m["steady_dis_r_hat_error_max_Nm"]]
            lines.append(f"{name + ', ' + label + ':':<20} " + "  ".join("n/a" if v is None else f"{v:.1e}" for v in vals))
    lines += ["", f"{'':<20} {'X [N]':<9}{'Y [N]':<9}{'N [N m]'}"]
    ax.text(0.0, 0.95, "\n".join(lines[:2] + lines[-1:] + lines[2:-2]), va="top", family="monospace", fontsize=9,
            transform=ax.transAxes)
    axes[0, 0].set_title(f"constant disturbance, first {t_early:g} s", fontsize=10)
    axes[0, 1].set_title(f"varying sway force ({SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s)", fontsize=10)
    axes[0, 0].legend(loc="lower right", fontsize=8)
    for ax in (axes[2, 0], axes[2, 1], axes[1, 2]):
        ax.set_xlabel("time [s]")
    axes[0, 2].set_xlabel("time [s]")
    fig.suptitle("Beyond the paper: the compensated law's disturbance observer (tau_dis_*_hat) against the true disturbance",
                 fontsize=12)
    fig.tight_layout()
    save(fig, out, "compensated_observer.png")


FIGURES = [
    "fig4_circle_paths.png", "fig5_circle_errors.png", "fig6_circle_thrusters.png",
    "fig7_sinusoid_paths.png", "fig8_sinusoid_errors.png", "fig9_sinusoid_thrusters.png",
    "allowable_limits.png", "printed_gain.png", "printed_trajectories.png",
    "compensated_paths.png", "compensated_errors.png", "compensated_observer.png",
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
            if name in SAME_RUN:
                runs[name] = runs[SAME_RUN[name]]
                continue
            runs[name] = r = simulate(args.fmu, unzipdir, name, start, args.stop_time, args.interval, name in VARYING)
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
    fig_compensated_paths(out, runs, T)
    fig_compensated_errors(out, runs, T)
    fig_observer(out, runs, T)
    print((out / "results.md").read_text().split("<!-- results:begin -->\n")[1].split("\n<!-- results:end -->")[0])
    print(f"wrote {len(FIGURES)} figures, results.csv and results.md to {out} in {time.perf_counter() - wall:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
