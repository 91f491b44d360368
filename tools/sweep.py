"""Gain and Monte Carlo sweeps of the packaged FMU on Dask (dask.distributed).

    .venv/bin/python tools/sweep.py [--study gains|montecarlo|all] [--runs N] [--out DIR]
        [--scheduler tcp://HOST:PORT | --workers N] [--fmu FMU] [--fmu-on-workers PATH]
        [--seed S] [--batch B] [--no-progress]
    .venv/bin/python tools/sweep.py --rerun DIR/montecarlo.parquet --run-id K

Without --scheduler it starts a LocalCluster on 127.0.0.1 (one single-threaded
worker process per core, or --workers N) and stops it at the end. Every run
is one FMU simulation (tools/sweep_run.py, shipped to the workers with
Client.upload_file); the FMU goes to the workers as the bytes of the .fmu
file, or as a path valid on every worker with --fmu-on-workers. The studies
(docs/sweeps.md):

- gains: three maps on the default circle, backstepping law: K2 x C3 at
  1 m/s and K2 x speed (C3 = 1.5) with the paper's constant disturbance
  (5 N, 5 N, 2 N m), and K2 x speed without disturbance; the analytic bound
  on K2 (docs/paper-notes.md section 3) is drawn over them.
- montecarlo: each draw has uniform +-20 % errors on Table II's coefficients
  and one of three disturbances (the paper's, random constant, random slowly
  varying); each draw is run with each law the FMU offers (backstepping and,
  when the model description lists it, compensated) and in two ways of
  applying the errors: "shared" (set as FMU parameters: plant and controller
  change together) and "plant" (the ten damping derivatives change in the
  plant only; the controller keeps the nominal ones).

Output in DIR: gains.parquet / montecarlo.parquet (and .csv) with one row
per run (inputs, seed, results, and `spec`, the JSON of the run, which
--rerun runs again), the figures, summary.md and summary.json.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import sys
import time
import uuid

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tools"))

import sweep_run  # noqa: E402
from auvfmu.selectors import Selectors, choices_of  # noqa: E402

STOP_TIME = 500.0  # s
STEADY_FROM = 300.0  # s: steady window [300, 500] s, as in docs/paper-notes.md
D_R_MIN = 0.1  # the FMU stops the controller below this margin
PAPER_DISTURBANCE = (5.0, 5.0, 2.0)  # N, N, N m, body frame
GAINS_INTERVAL = 0.1  # s, communication step where the inputs stay constant
MISMATCH_INTERVAL = 0.01  # s, = the FMU's RK4 step: the equivalent damping force is updated every substep
REL_ERROR = 0.2  # +-20 % on Table II's coefficients
SLOW_PERIODS = (60.0, 300.0)  # s, range of the periods of a slowly varying disturbance
DISTURBANCE_KINDS = ("paper", "constant", "slow")
MODES = ("shared", "plant")
DEFAULT_RUNS = {"gains": 600, "montecarlo": 600}
RESULT_FIELDS = sweep_run.RESULT_FIELDS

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
        self.table2 = [v.name for v in self.md.modelVariables if v.causality == "parameter" and "Table II" in (v.description or "")]
        self.damping = [n for n in sweep_run.DAMPING if n in self.table2]
        self.selectors = Selectors.from_model_description(self.md)
        self.laws = controller_laws(self.vars["controller"])
        self.circle = self.selectors.value("scenario", "circle")
        self.n_unit = self.vars["n_p"].unit
        import hashlib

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
    return {"mean": [float(x) for x in mean], "amp": [float(x) for x in amp],
            "period": [float(x) for x in period], "phase": [float(x) for x in phase]}


def _spec(run_id, start, disturbance, plant_delta, interval):
    return {
        "run_id": int(run_id), "start": start, "disturbance": disturbance, "plant_delta": plant_delta,
        "stop_time": STOP_TIME, "interval": float(interval), "steady_from": STEADY_FROM,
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
                "scenario": info.circle, "controller": backstepping, "K2": float(k2), "C3": float(c3),
                # speed u: the acceleration phase ends at u, the circle of the same radius turns at u / R
                "accel": float(u) / accel_time, "rate": math.copysign(float(u) / radius, rate0),
            }
            dis = _disturbance(PAPER_DISTURBANCE) if disturbed else None
            spec = _spec(run_id, start, dis, {}, GAINS_INTERVAL)
            specs.append(spec)
            mean = dis["mean"] if dis else [0.0, 0.0, 0.0]
            rows.append({
                "run_id": run_id, "study": "gains", "map": name, "law": "backstepping",
                "controller": backstepping, "seed": -1, "scenario": info.circle,
                "K2": float(k2), "C3": float(c3), "speed_mps": float(u),
                "accel": start["accel"], "rate": start["rate"],
                "tau_dis_u": mean[0], "tau_dis_v": mean[1], "tau_dis_r": mean[2],
                "k2_bound": float(info.bound(u)), "k2_stop": float((1.0 - D_R_MIN) * info.bound(u)),
                "interval_s": GAINS_INTERVAL,
            })
    return specs, rows


def montecarlo_laws(info):
    """The laws compared: the paper's, and the compensated one if the FMU
    offers it."""
    laws = [("backstepping", info.law("backstepping") or 1)]
    if info.law("compensated") is not None:
        laws.append(("compensated", info.law("compensated")))
    return laws


def draw(info, seed, draw_index, bound=PAPER_DISTURBANCE):
    """The random inputs of one draw, from its seed alone: relative errors
    of Table II's coefficients (uniform in +-REL_ERROR, in the model
    description's order), then the disturbance of kind
    DISTURBANCE_KINDS[draw_index % 3] (12 numbers drawn whatever the kind)."""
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
    return dict(zip(info.table2, (float(e) for e in errs))), kind, dis


def montecarlo_study(info, runs, seed):
    laws = montecarlo_laws(info)
    per_draw = len(MODES) * len(laws)
    n_draws = max(len(DISTURBANCE_KINDS), int(math.ceil(runs / per_draw)))
    draws = [(-1, "nominal", {n: 0.0 for n in info.table2}, "paper", _disturbance(PAPER_DISTURBANCE))]
    for j in range(n_draws):
        s = int(seed) * 1_000_000 + j
        errs, kind, dis = draw(info, s, j)
        draws.append((j, s, errs, kind, dis))
    specs, rows = [], []
    for j, s, errs, kind, dis in draws:
        group = "nominal" if j < 0 else "draw"
        run_seed = -1 if j < 0 else s
        for mode in MODES:
            applied = errs if mode == "shared" else {n: (errs[n] if n in info.damping else 0.0) for n in info.table2}
            plant = {n: info.start[n] * (1.0 + applied[n]) for n in info.table2}
            for law, value in laws:
                run_id = len(specs)
                start = {"scenario": info.circle, "controller": value}
                if mode == "shared":
                    start.update(plant)
                    delta, interval = {}, GAINS_INTERVAL
                else:
                    delta = {n: plant[n] - info.start[n] for n in info.damping}
                    interval = MISMATCH_INTERVAL
                spec = _spec(run_id, start, dis, delta, interval)
                specs.append(spec)
                row = {
                    "run_id": run_id, "study": "montecarlo", "group": group, "mode": mode, "law": law,
                    "controller": value, "seed": run_seed, "draw": j, "scenario": info.circle, "dis_kind": kind,
                }
                for key in ("mean", "amp", "period", "phase"):
                    for axis, x in zip("uvr", dis[key]):
                        row[f"dis_{key}_{axis}"] = x
                row.update({f"err_{n}": applied[n] for n in info.table2})
                row.update({f"plant_{n}": plant[n] for n in info.table2})
                row["interval_s"] = interval
                rows.append(row)
    return specs, rows


def build(info, study, runs, seed):
    if study == "gains":
        return gains_study(info, runs)
    return montecarlo_study(info, runs, seed)


# ---------------------------------------------------------------- running


def run_serial(specs, fmu):
    """The runs one after the other in this process: the reference the
    distributed results must equal."""
    return [sweep_run.run(spec, fmu) for spec in specs]


def local_cluster(workers=None, **kwargs):
    """A LocalCluster on 127.0.0.1 without dashboard: `workers` processes
    (default: one per core) of one thread each."""
    from dask.distributed import LocalCluster

    return LocalCluster(
        n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
        host="127.0.0.1", dashboard_address=None, **kwargs,
    )


def prepare_client(client):
    """Ships tools/sweep_run.py to every worker, present and future."""
    client.upload_file(str(ROOT / "tools" / "sweep_run.py"))


def failed_result(exc):
    r = {k: float("nan") for k in RESULT_FIELDS}
    r.update(completed=False, stop_reason="task_failed", end_time_s=float("nan"), steps=0,
             message=f"{type(exc).__name__}: {exc}")
    return r


def run_dask(client, specs, fmu, show_progress=True, batch=1, on_submitted=None):
    """Runs the specs as Dask tasks and returns their results in spec order.
    `fmu`: bytes (scattered once to every worker) or a path valid on the
    workers. A task whose worker dies is run again elsewhere by the
    scheduler; one that still fails (after distributed's allowed failures)
    gives a row with stop_reason "task_failed" instead of stopping the
    study. `on_submitted(futures)`, if given, is called once the tasks are
    submitted (the tests kill a worker there)."""
    from dask.distributed import progress, wait

    fmu_arg = client.scatter(fmu, broadcast=True, hash=False) if isinstance(fmu, (bytes, bytearray)) else str(fmu)
    token = uuid.uuid4().hex[:8]
    if batch <= 1:
        futures = client.map(sweep_run.run, specs, fmu=fmu_arg, key=[f"auv-run-{token}-{s['run_id']}" for s in specs], pure=False)
        chunks = [[s] for s in specs]
    else:
        chunks = [specs[i:i + batch] for i in range(0, len(specs), batch)]
        futures = client.map(sweep_run.run_batch, chunks, fmu=fmu_arg, key=[f"auv-batch-{token}-{i}" for i in range(len(chunks))], pure=False)
    if on_submitted is not None:
        on_submitted(futures)
    if show_progress:
        progress(futures)
        print()
    wait(futures)
    results = []
    for f, chunk in zip(futures, chunks):
        if f.status == "finished":
            r = f.result()
            results.extend([r] if batch <= 1 else r)
        else:
            exc = f.exception()
            results.extend(failed_result(exc) for _ in chunk)
    return results


def merge(rows, specs, results):
    """Table rows: the inputs, the results and the spec as JSON (floats
    written with repr, which reads back to the same float)."""
    out = []
    for row, spec, res in zip(rows, specs, results):
        r = dict(row)
        r.update(res)
        r["spec"] = json.dumps(spec, separators=(",", ":"))
        out.append(r)
    return out


# ---------------------------------------------------------------- tables


def write_table(rows, path_stem, metadata):
    """path_stem.parquet (float64 columns; metadata: the FMU's SHA-256 and
    the study's settings) and path_stem.csv (floats as repr, which reads
    back to the same float). Columns are the union of the rows' keys; a row
    without one has null there (empty in the CSV)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    columns = list(dict.fromkeys(k for r in rows for k in r))
    table = pa.Table.from_pylist(rows, schema=_schema(rows, columns))
    table = table.replace_schema_metadata({k: json.dumps(v) for k, v in metadata.items()})
    pq.write_table(table, f"{path_stem}.parquet")
    with open(f"{path_stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([repr(v) if isinstance(v, float) else ("" if v is None else v) for v in (r.get(c) for c in columns)])


def _schema(rows, columns):
    import pyarrow as pa

    kinds = {bool: pa.bool_(), int: pa.int64(), float: pa.float64(), str: pa.string()}
    fields = []
    for c in columns:
        types = {type(r[c]) for r in rows if r.get(c) is not None}
        if types == {int, float}:
            types = {float}
        (t,) = types or {float}
        fields.append(pa.field(c, kinds[t]))
    return pa.schema(fields)


def read_table(path):
    """Rows (list of dicts) of a table written by write_table."""
    path = str(path)
    if path.endswith(".parquet"):
        import pyarrow.parquet as pq

        return pq.read_table(path).to_pylist()
    with open(path, newline="") as f:
        return [dict(r) for r in csv.DictReader(f)]


def same_bits(a, b):
    """Equality that tells NaN from NaN by bits and never rounds: floats
    compare as their IEEE 754 bit patterns."""
    if isinstance(a, float) and isinstance(b, float):
        return np.float64(a).view(np.uint64) == np.float64(b).view(np.uint64)
    return type(a) is type(b) and a == b


# ---------------------------------------------------------------- summary


def _nanq(x, q):
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    return float(np.quantile(x, q)) if len(x) else float("nan")


def gains_summary(rows, info):
    def fmt(x):
        return "-" if x is None else f"{x:.3g}"

    lines = ["## Gain maps", ""]
    lines.append(
        f"Circle, backstepping law, {STOP_TIME:g} s, steady window {STEADY_FROM:g}-{STOP_TIME:g} s. "
        f"Analytic bound at v = r = 0, Delta = 1: K2 < {info.bound(1.0):.3f} 1/m at 1 m/s "
        f"(the FMU stops at D_r < {D_R_MIN}, i.e. K2 > {(1 - D_R_MIN) * info.bound(1.0):.3f}), {info.bound(2.0):.3f} at 2 m/s."
    )
    lines += ["", "Largest K2 of the grid that runs 500 s, and the smallest that stops, at each speed (C3 = "
              f"{info.start['C3']:g}; '-': none):", "",
              "| speed [m/s] | bound [1/m] | stop line [1/m] | no disturbance: runs to | stops from | paper's disturbance: runs to | stops from |",
              "|---|---|---|---|---|---|---|"]
    by_map = {name: [r for r in rows if r["map"] == name] for name in ("K2xspeed_undisturbed", "K2xspeed", "K2xC3")}
    for u in sorted({r["speed_mps"] for r in by_map["K2xspeed"]}):
        cells = []
        for name in ("K2xspeed_undisturbed", "K2xspeed"):
            sub = [r for r in by_map[name] if r["speed_mps"] == u]
            ok = [r["K2"] for r in sub if r["completed"]]
            stop = [r["K2"] for r in sub if not r["completed"]]
            cells += [fmt(max(ok) if ok else None), fmt(min(stop) if stop else None)]
        lines.append(f"| {u:.3g} | {info.bound(u):.3f} | {(1 - D_R_MIN) * info.bound(u):.3f} | " + " | ".join(cells) + " |")
    sub = [r for r in by_map["K2xC3"] if r["completed"]]
    if sub:
        best = min(sub, key=lambda r: r["steady_pos_error_max_m"])
        default = min(sub, key=lambda r: (abs(r["K2"] - 0.5), abs(math.log(r["C3"] / info.start["C3"]))))
        lines += ["",
                  f"K2 x C3 at 1 m/s with the paper's disturbance: {len(by_map['K2xC3']) - len(sub)} of {len(by_map['K2xC3'])} "
                  f"cells stop; steady position error from {best['steady_pos_error_max_m']:.3f} m (K2 = {best['K2']:.3g}, "
                  f"C3 = {best['C3']:.3g}, heading {best['steady_heading_error_max_deg']:.2f} deg) to "
                  f"{max(r['steady_pos_error_max_m'] for r in sub):.3f} m; the cell nearest the default gains "
                  f"(K2 = {default['K2']:.3g}, C3 = {default['C3']:.3g}) has {default['steady_pos_error_max_m']:.3f} m."]
        for k2 in sorted({r["K2"] for r in by_map["K2xC3"]}):
            col = [r for r in by_map["K2xC3"] if r["K2"] == k2]
            stop = [r["C3"] for r in col if not r["completed"]]
            if stop:
                lines.append(f"- K2 = {k2:.3g}: {len(stop)} of {len(col)} values of C3 stop, C3 = {min(stop):.3g} to {max(stop):.3g}")
    return lines


def montecarlo_summary(rows, info):
    laws = sorted({r["law"] for r in rows}, key=["backstepping", "compensated"].index)
    lines = ["## Monte Carlo", ""]
    if "compensated" not in laws:
        lines.append("The FMU offers no `compensated` controller (its model description lists "
                     f"{', '.join(f'{k} = {v}' for k, v in info.laws.items())}): the paper's law runs alone.")
        lines.append("")
    n = len({r["draw"] for r in rows if r["group"] == "draw"})
    lines.append(f"{n} draws (+-{REL_ERROR:.0%} on {len(info.table2)} Table II coefficients), each with every law in both modes; "
                 "steady maxima over 300-500 s; quantiles over the draws that ran to 500 s.")
    lines.append("")
    lines.append("| mode | disturbance | law | runs | stopped | pos. error median [m] | 90 % [m] | max [m] | heading 90 % [deg] | peak thruster 90 % [rpm] |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for mode in MODES:
        for kind in DISTURBANCE_KINDS:
            for law in laws:
                sub = [r for r in rows if r["group"] == "draw" and r["mode"] == mode and r["dis_kind"] == kind and r["law"] == law]
                if not sub:
                    continue
                pos = [r["steady_pos_error_max_m"] for r in sub]
                head = [r["steady_heading_error_max_deg"] for r in sub]
                peak = [max(r["peak_n_p_rpm"], r["peak_n_s_rpm"]) for r in sub]
                lines.append(
                    f"| {mode} | {kind} | {law} | {len(sub)} | {sum(not r['completed'] for r in sub)} | "
                    f"{_nanq(pos, 0.5):.3g} | {_nanq(pos, 0.9):.3g} | {np.nanmax(pos) if not all(np.isnan(pos)) else float('nan'):.3g} | "
                    f"{_nanq(head, 0.9):.3g} | {_nanq(peak, 0.9):.0f} |"
                )
    nominal = [r for r in rows if r["group"] == "nominal"]
    lines.append("")
    for r in nominal:
        lines.append(f"- nominal coefficients, paper disturbance, {r['mode']}, {r['law']}: "
                     f"{r['steady_pos_error_max_m']:.4g} m, {r['steady_heading_error_max_deg']:.3g} deg")
    return lines


# ---------------------------------------------------------------- main


def execute(study, info, args, client):
    specs, rows = build(info, study, args.runs or DEFAULT_RUNS[study], args.seed)
    fmu = info.data if args.fmu_on_workers is None else args.fmu_on_workers
    print(f"{study}: {len(specs)} runs")
    if study == "montecarlo":
        laws = [name for name, _ in montecarlo_laws(info)]
        print(f"montecarlo: laws {', '.join(laws)}" + ("" if "compensated" in laws else
              f" alone: this FMU offers no compensated controller (controller: {info.laws})"))
    t0 = time.perf_counter()
    results = run_dask(client, specs, fmu, show_progress=not args.no_progress, batch=args.batch)
    wall = time.perf_counter() - t0
    return merge(rows, specs, results), wall


def rerun(args):
    rows = read_table(args.rerun)
    match = [r for r in rows if int(r["run_id"]) == args.run_id]
    if not match:
        print(f"no run_id {args.run_id} in {args.rerun}", file=sys.stderr)
        return 2
    row = match[0]
    spec = json.loads(row["spec"])
    res = sweep_run.run(spec, pathlib.Path(args.fmu).read_bytes())
    differ = []
    for k, v in res.items():
        stored = row[k]
        if isinstance(stored, str) and not isinstance(v, str):  # from CSV
            stored = type(v)(float(stored)) if not isinstance(v, bool) else stored == "True"
        if not same_bits(v, stored):
            differ.append(f"  {k}: stored {stored!r}, now {v!r}")
    for k in RESULT_FIELDS:
        print(f"{k} = {res[k]!r}")
    if differ:
        print("differs from the stored row:\n" + "\n".join(differ))
        return 1
    print(f"run {args.run_id}: identical to the stored row, bit for bit")
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"), help="the FMU (default: dist/AuvTracking.fmu)")
    p.add_argument("--out", default=str(ROOT / "dist" / "sweep"), help="output directory (default: dist/sweep)")
    p.add_argument("--study", choices=["gains", "montecarlo", "all"], default="all")
    p.add_argument("--runs", type=int, default=None, help="runs per study (default: gains 600, montecarlo 600)")
    p.add_argument("--seed", type=int, default=1, help="Monte Carlo seed; draw j uses seed * 1000000 + j (default 1)")
    p.add_argument("--scheduler", default=None, help="address of a running Dask scheduler, tcp://HOST:PORT (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    p.add_argument("--fmu-on-workers", default=None, help="path of the FMU valid on every worker (default: send its bytes)")
    p.add_argument("--batch", type=int, default=1, help="runs per Dask task (default 1)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--rerun", default=None, help="a table written by this tool: run --run-id again and compare")
    p.add_argument("--run-id", type=int, default=None)
    args = p.parse_args(argv)
    if args.rerun:
        if args.run_id is None:
            p.error("--rerun needs --run-id")
        return rerun(args)

    from dask.distributed import Client

    info = FmuInfo(args.fmu)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    studies = ["gains", "montecarlo"] if args.study == "all" else [args.study]
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = local_cluster(args.workers)
        client = Client(cluster)
    summary = {"fmu": args.fmu, "fmu_sha256": info.sha256, "controller_laws": info.laws,
               "n_unit_in_fmu": info.n_unit, "studies": {}}
    text = ["# Sweep results", ""]
    try:
        workers = len(client.scheduler_info(n_workers=-1)["workers"]) if args.scheduler else len(cluster.workers)
        print(f"Dask: {client.scheduler.address}, {workers} workers; FMU {args.fmu} (sha256 {info.sha256[:12]})")
        prepare_client(client)
        import sweep_plots

        for study in studies:
            rows, wall = execute(study, info, args, client)
            meta = {"study": study, "runs": len(rows), "seed": args.seed, "fmu_sha256": info.sha256,
                    "controller_laws": info.laws, "n_unit_in_fmu": info.n_unit, "speeds_in": "rpm"}
            write_table(rows, out / study, meta)
            counts = {k: sum(r["stop_reason"] == k for r in rows) for k in sorted({r["stop_reason"] for r in rows})}
            summary["studies"][study] = {"runs": len(rows), "wall_s": wall, "runs_per_s": len(rows) / wall,
                                         "workers": workers, "stop_reasons": counts}
            print(f"{study}: {len(rows)} runs in {wall:.1f} s ({len(rows) / wall:.1f} runs/s on {workers} workers); {counts}")
            if study == "gains":
                figs = sweep_plots.gain_maps(rows, info, out)
                text += gains_summary(rows, info)
            else:
                figs = sweep_plots.montecarlo_figures(rows, info, out)
                text += montecarlo_summary(rows, info)
                for mode in MODES:
                    for law, _ in montecarlo_laws(info):
                        sens = sweep_plots.sensitivity(rows, info, mode, law)
                        top = sorted(sens.items(), key=lambda kv: -abs(kv[1]))[:4]
                        text.append(f"- rank correlation of the steady position error with the coefficient errors "
                                    f"({mode}, {law}, paper disturbance): " + ", ".join(f"{n} {c:+.2f}" for n, c in top))
            text += [""] + [f"![{f}]({f})" for f in figs] + [""]
            print("wrote " + ", ".join([f"{study}.parquet", f"{study}.csv"] + figs))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    (out / "summary.md").write_text("\n".join(text) + "\n")
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print("\n".join(text))
    print(f"wrote {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
