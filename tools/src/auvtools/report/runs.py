"""The report's cases, their runs through the FMU, and what is measured
on a run (auvtools.report; the definitions are in its docstring)."""

import math

import numpy as np
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import fmi2Real, fmi2ValueReference

from auvtools.fmi.cases import PAPER_CASES, PAPER_DISTURBANCE, PAPER_LABELS
from auvtools.fmi.session import Session, display_unit

PRINTED_K2 = {"K2": 2.0}
POS_LIMIT = 0.5  # m, Table I: allowable error in linear displacements
HEADING_LIMIT = 2.0  # deg, Table I: allowable error in angular displacements
STEADY_FRACTION = 0.4  # the steady window is the last 40 % of the run
D_R_MIN = 0.1  # the FMU stops the controller below this margin (docs/paper-notes.md section 3)
JUBILEE_SPEED = 2.0  # m/s, Table I
COMPENSATED = "compensated"  # the law beyond the paper (docs/compensated.md)
# The slowly varying disturbance: sway SWAY_MEAN +- SWAY_AMPLITUDE with
# period SWAY_PERIOD, surge and yaw as in the paper.
SWAY_MEAN, SWAY_AMPLITUDE, SWAY_PERIOD = 5.0, 2.0, 100.0

OUTPUTS = [
    "x",
    "y",
    "psi",
    "u",
    "v",
    "r",
    "x_d",
    "y_d",
    "psi_d",
    "x_e",
    "y_e",
    "psi_e",
    "heading_error",
    "pos_error",
    "tau_u",
    "tau_r",
    "n_p",
    "n_s",
    "delta",
    "D_r",
    "tau_dis_u_hat",
    "tau_dis_v_hat",
    "tau_dis_r_hat",
    "current_x_hat",
    "current_y_hat",
    # The inputs: the disturbance in effect over the step that ends at the sample.
    "tau_dis_u",
    "tau_dis_v",
    "tau_dis_r",
]
ESTIMATES = [("tau_dis_u", "tau_dis_u_hat"), ("tau_dis_v", "tau_dis_v_hat"), ("tau_dis_r", "tau_dis_r_hat")]


def _start(scenario, controller="backstepping", **values):
    """Start values: the selectors by name, then the rest."""
    return {"scenario": scenario, "controller": controller, **values}


# (name, label, group, start values)
CASES = [(name, PAPER_LABELS[name], "paper cases", start) for name, start in PAPER_CASES.items()]
for _shape in ("circle", "sinusoid"):
    CASES += [
        (f"{_shape}_K2_2", f"{_shape}, K2 = 2", "printed gain", _start(_shape, **PRINTED_K2)),
        (
            f"{_shape}_disturbed_K2_2",
            f"{_shape} + disturbance, K2 = 2",
            "printed gain",
            _start(_shape, **PAPER_DISTURBANCE, **PRINTED_K2),
        ),
    ]
for _shape in ("circle", "sinusoid"):
    _printed = f"{_shape}_as_printed"
    CASES += [
        (_printed, f"{_shape} as printed", "printed trajectories", _start(_printed)),
        (
            f"{_printed}_disturbed",
            f"{_shape} as printed + disturbance",
            "printed trajectories",
            _start(_printed, **PAPER_DISTURBANCE),
        ),
    ]
# The group beyond the paper; the tables and figures add the compensated
# law's value of `controller`, as the FMU reports it.
BEYOND = "beyond the paper: the compensated law"
for _shape in ("circle", "sinusoid"):
    CASES += [
        (
            f"{_shape}_disturbed_paper_law",
            f"{_shape} + disturbance, paper's law",
            BEYOND,
            _start(_shape, **PAPER_DISTURBANCE),
        ),
        (
            f"{_shape}_disturbed_compensated",
            f"{_shape} + disturbance, compensated",
            BEYOND,
            _start(_shape, COMPENSATED, **PAPER_DISTURBANCE),
        ),
        (
            f"{_shape}_varying",
            f"{_shape} + varying disturbance, paper's law",
            BEYOND,
            _start(_shape, **PAPER_DISTURBANCE),
        ),
        (
            f"{_shape}_varying_compensated",
            f"{_shape} + varying disturbance, compensated",
            BEYOND,
            _start(_shape, COMPENSATED, **PAPER_DISTURBANCE),
        ),
    ]
# Cases whose sway force varies (the input tau_dis_v is driven), and cases
# that repeat another's run: the group beyond the paper shows the paper's
# law under the constant disturbance beside the compensated law.
VARYING = {"circle_varying", "circle_varying_compensated", "sinusoid_varying", "sinusoid_varying_compensated"}
SAME_RUN = {"circle_disturbed_paper_law": "circle_disturbed", "sinusoid_disturbed_paper_law": "sinusoid_disturbed"}
# The printed sinusoid's reference over the whole horizon, sampled from the
# FMU in open loop with zero thrust (the closed-loop runs stop at 50 s).
REFERENCE_ONLY = ("sinusoid_as_printed_reference", _start("sinusoid_as_printed", "open_loop"))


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
    names = ["k_thrust", "max_thrust", "accel_time", "K2", "L_obs", "K_int", "K_cur"]
    params = dict(zip(names, s.get(*names)))
    # The selectors' Integers, as the FMU holds them (the table shows them).
    params["scenario"], params["controller"] = s.fmu.getInteger([s.vr["scenario"], s.vr["controller"]])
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
    """The measures of one run, keyed as the table's columns (the
    definitions are auvtools.report's); None where a run that stopped
    has none."""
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
        if run.start["controller"] == COMPENSATED:
            for (true, est), key in zip(
                ESTIMATES,
                ("steady_dis_u_hat_error_max_N", "steady_dis_v_hat_error_max_N", "steady_dis_r_hat_error_max_Nm"),
            ):
                m[key] = float(np.max(np.abs(d[est][steady] - d[true][steady])))
    return m
