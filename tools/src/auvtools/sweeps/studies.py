"""The studies of auvtools.sweeps: what they read from the FMU's model
description, and the specs (auvtools.sweeps.run) and table rows of the gain
maps and the Monte Carlo draws (docs/sweeps.md)."""

import hashlib
import math
import pathlib

import numpy as np

from auvtools.fmi.selectors import Selectors, choices_of
from auvtools.sweeps.run import DAMPING

STOP_TIME = 500.0  # s
STEADY_FROM = 300.0  # s: steady window [300, 500] s, as in docs/paper-notes.md
D_R_MIN = 0.1  # the FMU stops the controller below this margin
PAPER_DISTURBANCE = (5.0, 5.0, 2.0)  # N, N, N m, body frame
GAINS_INTERVAL = 0.1  # s, communication step where the inputs stay constant
MISMATCH_INTERVAL = 0.01  # s, = the FMU's RK4 step: the equivalent damping force is updated every substep
REL_ERROR = 0.2  # +-20 % on Table II's coefficients
SLOW_PERIODS = (60.0, 300.0)  # s, range of the periods of a slowly varying disturbance
MAX_CURRENT = 0.3  # m/s: a draw's current speed is uniform in [0, MAX_CURRENT], its direction in [0, 2 pi)
CURRENT_INPUTS = ("current_speed", "current_direction")  # m/s, rad (docs/current.md)
DISTURBANCE_KINDS = ("paper", "constant", "slow")
MODES = ("shared", "plant")
DEFAULT_RUNS = {"gains": 600, "montecarlo": 600, "robustness": 1200}
PATHS = ("circle", "sinusoid", "survey")  # the robustness study's paths
START_OFFSET = (1.0, 10.0)  # m across the path, deg of heading: a draw's start, uniform within +-
# Where each path's start is, before the transformed point's offset eps
# along the heading: the circle and the sinusoid at the origin, the survey
# at its first waypoint (docs/waypoints.md), all heading along x.
PATH_START = {"circle": 0.0, "sinusoid": 0.0, "survey": -34.8}

# ---------------------------------------------------------------- the FMU


class FmuInfo:
    """What the studies read from the model description: nominal start
    values, Table II's coefficients, the selectors' values (the
    controller's laws, the circle's scenario)."""

    def __init__(self, fmu_path):
        from fmpy import read_model_description

        self.path = str(fmu_path)
        self.data = pathlib.Path(fmu_path).read_bytes()
        self.md = read_model_description(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.start = {n: _start_value(v) for n, v in self.vars.items() if v.start is not None}
        # The coefficients of Table II, in the model description's order.
        self.table2 = [
            v.name for v in self.md.modelVariables if v.causality == "parameter" and "Table II" in (v.description or "")
        ]
        self.damping = [n for n in DAMPING if n in self.table2]
        self.selectors = Selectors.from_model_description(self.md)
        self.laws = controller_laws(self.vars["controller"])
        self.circle = self.selectors.value("scenario", "circle")
        self.n_unit = self.vars["n_p"].unit
        self.sha256 = hashlib.sha256(self.data).hexdigest()

    def law(self, name):
        return self.laws.get(name)

    def bound(self, speed, delta2=1.0):
        """The analytic bound on K2 at surge speed u_d with nominal
        coefficients at v = r = 0: D_r = 1 - K2 (alpha u_d - gamma) /
        (beta Delta^2) is zero at K2 = beta Delta^2 / (alpha u_d - gamma)
        (docs/paper-notes.md section 3)."""
        alpha, beta, gamma = self.model_constants()
        return beta * delta2 / (alpha * np.asarray(speed, dtype=float) - gamma)

    def model_constants(self):
        s = self.start
        m11 = s["m"] - s["X_udot"]
        m22 = s["m"] - s["Y_vdot"]
        m23 = s["m"] * s.get("xg", 0.0) - s["Y_rdot"]
        d22, d23 = -s["Y_v"], -s["Y_r"]
        return m11 / m22, d22 / m22, d22 * m23 / m22**2 - d23 / m22


def _start_value(v):
    if v.type == "Real":
        return float(v.start)
    if v.type == "Boolean":
        return str(v.start).lower() in ("true", "1")
    if v.type == "String":
        return v.start
    return int(v.start)


def controller_laws(var):
    """{name: value} of the `controller` variable: the items of its
    enumeration type if it has one, else the "N name" pairs of its
    description ("who sets tau_u and tau_r: 1 backstepping, 2 open_loop"),
    values within its min and max; the paper's law alone, 1, if it lists
    none."""
    return choices_of(var) or {"backstepping": 1}


# ---------------------------------------------------------------- studies


def _disturbance(mean, amp=(0.0, 0.0, 0.0), period=(0.0, 0.0, 0.0), phase=(0.0, 0.0, 0.0)):
    return {
        "mean": [float(x) for x in mean],
        "amp": [float(x) for x in amp],
        "period": [float(x) for x in period],
        "phase": [float(x) for x in phase],
    }


def _spec(run_id, start, disturbance, plant_delta, interval):
    return {
        "run_id": int(run_id),
        "start": start,
        "disturbance": disturbance,
        "plant_delta": plant_delta,
        "stop_time": STOP_TIME,
        "interval": float(interval),
        "steady_from": STEADY_FROM,
    }


def gains_grid(runs):
    """Axes of the three maps for about `runs` runs in all."""
    per_map = max(4, runs / 3)
    n_k2 = max(2, int(round(math.sqrt(per_map * 1.5))))
    n_other = max(2, int(round(per_map / n_k2)))
    k2 = np.round(np.linspace(0.1, 3.5, n_k2), 6)
    c3 = np.round(np.geomspace(0.05, 100.0, n_other), 6)
    speed = np.round(np.linspace(0.25, 2.0, n_other), 6)
    return k2, c3, speed


def gains_study(info, runs):
    """Specs and table rows of the gain maps (no random draws: seed -1)."""
    k2s, c3s, speeds = gains_grid(runs)
    s = info.start
    accel_time, radius, rate0 = s["accel_time"], s["radius"], s["rate"]
    c3_default = s["C3"]
    backstepping = info.law("backstepping") or 1
    maps = [
        ("K2xC3", True, [(k2, c3, 1.0) for c3 in c3s for k2 in k2s]),
        ("K2xspeed", True, [(k2, c3_default, u) for u in speeds for k2 in k2s]),
        ("K2xspeed_undisturbed", False, [(k2, c3_default, u) for u in speeds for k2 in k2s]),
    ]
    specs, rows = [], []
    for name, disturbed, cells in maps:
        for k2, c3, u in cells:
            run_id = len(specs)
            start = {
                "scenario": info.circle,
                "controller": backstepping,
                "K2": float(k2),
                "C3": float(c3),
                # speed u: the acceleration phase ends at u, the circle of the same radius turns at u / R
                "accel": float(u) / accel_time,
                "rate": math.copysign(float(u) / radius, rate0),
            }
            dis = _disturbance(PAPER_DISTURBANCE) if disturbed else None
            spec = _spec(run_id, start, dis, {}, GAINS_INTERVAL)
            specs.append(spec)
            mean = dis["mean"] if dis else [0.0, 0.0, 0.0]
            rows.append(
                {
                    "run_id": run_id,
                    "study": "gains",
                    "map": name,
                    "law": "backstepping",
                    "controller": backstepping,
                    "seed": -1,
                    "scenario": info.circle,
                    "K2": float(k2),
                    "C3": float(c3),
                    "speed_mps": float(u),
                    "accel": start["accel"],
                    "rate": start["rate"],
                    "tau_dis_u": mean[0],
                    "tau_dis_v": mean[1],
                    "tau_dis_r": mean[2],
                    "k2_bound": float(info.bound(u)),
                    "k2_stop": float((1.0 - D_R_MIN) * info.bound(u)),
                    "interval_s": GAINS_INTERVAL,
                }
            )
    return specs, rows


def montecarlo_laws(info):
    """The laws compared: the paper's, and the compensated one if the FMU
    offers it."""
    laws = [("backstepping", info.law("backstepping") or 1)]
    if info.law("compensated") is not None:
        laws.append(("compensated", info.law("compensated")))
    return laws


def draw(info, seed, draw_index, bound=PAPER_DISTURBANCE, max_current=MAX_CURRENT):
    """The random inputs of one draw, from its seed alone: relative errors
    of Table II's coefficients (uniform in +-REL_ERROR, in the model
    description's order), then the disturbance of kind
    DISTURBANCE_KINDS[draw_index % 3] (12 numbers drawn whatever the kind),
    then the earth-fixed current (speed m/s uniform in [0, max_current],
    direction rad uniform in [0, 2 pi); drawn after the rest, so the
    coefficients and the disturbance of a seed are those it had before the
    current was drawn)."""
    rng = np.random.default_rng(seed)
    errs = rng.uniform(-REL_ERROR, REL_ERROR, size=len(info.table2))
    u = rng.uniform(size=(4, 3))
    b = np.asarray(bound, dtype=float)
    kind = DISTURBANCE_KINDS[draw_index % len(DISTURBANCE_KINDS)]
    if kind == "paper":
        dis = _disturbance(b)
    elif kind == "constant":  # each component uniform in +-bound
        dis = _disturbance((2.0 * u[0] - 1.0) * b)
    else:  # slow: mean in +-bound/2, amplitude up to bound/2, so |tau| <= bound
        lo, hi = SLOW_PERIODS
        dis = _disturbance((u[0] - 0.5) * b, 0.5 * u[1] * b, lo + (hi - lo) * u[2], 2.0 * math.pi * u[3])
    c = rng.uniform(size=2)
    current = (float(max_current * c[0]), float(2.0 * math.pi * c[1]))
    return dict(zip(info.table2, (float(e) for e in errs))), kind, dis, current


def montecarlo_study(info, runs, seed, max_current=MAX_CURRENT):
    """Specs and rows of the Monte Carlo draws, and of the nominal
    coefficients with the paper's disturbance in still water. The current
    is set through the FMU's inputs current_speed and current_direction
    (start values, held over the run) when the FMU has them; without them
    every run is in still water."""
    laws = montecarlo_laws(info)
    per_draw = len(MODES) * len(laws)
    n_draws = max(len(DISTURBANCE_KINDS), int(math.ceil(runs / per_draw)))
    has_current = all(name in info.vars for name in CURRENT_INPUTS)
    draws = [(-1, "nominal", {n: 0.0 for n in info.table2}, "paper", _disturbance(PAPER_DISTURBANCE), (0.0, 0.0))]
    for j in range(n_draws):
        s = int(seed) * 1_000_000 + j
        errs, kind, dis, current = draw(info, s, j, max_current=max_current if has_current else 0.0)
        draws.append((j, s, errs, kind, dis, current))
    specs, rows = [], []
    for j, s, errs, kind, dis, current in draws:
        group = "nominal" if j < 0 else "draw"
        run_seed = -1 if j < 0 else s
        for mode in MODES:
            applied = errs if mode == "shared" else {n: (errs[n] if n in info.damping else 0.0) for n in info.table2}
            plant = {n: info.start[n] * (1.0 + applied[n]) for n in info.table2}
            for law, value in laws:
                run_id = len(specs)
                start = {"scenario": info.circle, "controller": value}
                if j >= 0 and has_current:
                    start.update(zip(CURRENT_INPUTS, current))
                if mode == "shared":
                    start.update(plant)
                    delta, interval = {}, GAINS_INTERVAL
                else:
                    delta = {n: plant[n] - info.start[n] for n in info.damping}
                    interval = MISMATCH_INTERVAL
                spec = _spec(run_id, start, dis, delta, interval)
                specs.append(spec)
                row = {
                    "run_id": run_id,
                    "study": "montecarlo",
                    "group": group,
                    "mode": mode,
                    "law": law,
                    "controller": value,
                    "seed": run_seed,
                    "draw": j,
                    "scenario": info.circle,
                    "dis_kind": kind,
                }
                for key in ("mean", "amp", "period", "phase"):
                    for axis, x in zip("uvr", dis[key]):
                        row[f"dis_{key}_{axis}"] = x
                row["current_speed_mps"], row["current_direction_rad"] = current
                row.update({f"err_{n}": applied[n] for n in info.table2})
                row.update({f"plant_{n}": plant[n] for n in info.table2})
                row["interval_s"] = interval
                rows.append(row)
    return specs, rows


def robustness_study(info, runs, seed, max_current=MAX_CURRENT):
    """Specs and rows of the robustness study: each draw has the plant's
    own Table II coefficients (+-REL_ERROR uniform, the plant alone: the
    laws keep the nominal model), one of the three disturbances, a current
    (speed uniform in [0, max_current], any direction) and a start off the
    path (across it within +-START_OFFSET[0] m, heading within
    +-START_OFFSET[1] deg, at rest), and runs on each of PATHS with each
    law. The draws' seeds are seed * 1000000 + 500000 + j, apart from the
    Monte Carlo study's."""
    laws = montecarlo_laws(info)
    paths = [(p, info.selectors.value("scenario", p)) for p in PATHS]
    per_draw = len(paths) * len(laws)
    n_draws = max(len(DISTURBANCE_KINDS), int(math.ceil(runs / per_draw)))
    has_current = all(name in info.vars for name in CURRENT_INPUTS)
    s0 = info.start
    eps = (s0["m"] * s0.get("xg", 0.0) - s0["Y_rdot"]) / (s0["m"] - s0["Y_vdot"])
    specs, rows = [], []
    for j in range(n_draws):
        seed_j = int(seed) * 1_000_000 + 500_000 + j
        errs, kind, dis, current = draw(info, seed_j, j, max_current=max_current if has_current else 0.0)
        rng = np.random.default_rng([seed_j, 1])
        dy, dpsi = rng.uniform(-1.0, 1.0, size=2) * np.asarray(START_OFFSET)
        delta = {n: info.start[n] * errs[n] for n in info.table2}
        for path, scenario in paths:
            for law, value in laws:
                run_id = len(specs)
                start = {
                    "scenario": scenario,
                    "controller": value,
                    "start_on_reference": False,
                    "x0": PATH_START[path] - eps,
                    "y0": float(dy),
                    "psi0": math.radians(float(dpsi)),
                }
                if has_current:
                    start.update(zip(CURRENT_INPUTS, current))
                specs.append(_spec(run_id, start, dis, delta, MISMATCH_INTERVAL))
                row = {
                    "run_id": run_id,
                    "study": "robustness",
                    "path": path,
                    "law": law,
                    "controller": value,
                    "seed": seed_j,
                    "draw": j,
                    "scenario": scenario,
                    "dis_kind": kind,
                    "start_offset_m": float(dy),
                    "start_heading_deg": float(dpsi),
                }
                for key in ("mean", "amp", "period", "phase"):
                    for axis, x in zip("uvr", dis[key]):
                        row[f"dis_{key}_{axis}"] = x
                row["current_speed_mps"], row["current_direction_rad"] = current
                row.update({f"err_{n}": errs[n] for n in info.table2})
                row["interval_s"] = MISMATCH_INTERVAL
                rows.append(row)
    return specs, rows


def build(info, study, runs, seed, max_current=MAX_CURRENT):
    if study == "gains":
        return gains_study(info, runs)
    if study == "robustness":
        return robustness_study(info, runs, seed, max_current)
    return montecarlo_study(info, runs, seed, max_current)
