"""The sweep's runs through the Python package auvtrack (docs/python.md):
the task auvtools.sweeps sends to Dask workers with --engine auvtrack (the
default), one task a chunk of runs.

A chunk of specs (auvtools.sweeps.run describes them) goes to one
auvtrack.run_batch call per stop time and steady window: the start values
as they are, the disturbance as the inputs tau_dis_* with their sines
(tau_dis_*_amp, _period, _phase), the plant-only errors as plant_own and
plant_<name>, the communication step as output_interval. The rows are
those of sweep_run.run, the FMU engine, for the same specs: the same
communication points, the same inputs held over the same steps, the same
plant (tests/test_sweep.py compares them). A worker needs numpy and the
auvtrack wheel; the FMU is used only for a spec that auvtrack refuses,
which sweep_run.run then runs so that its row carries the FMU's message.
"""

import math

DISTURBANCE_INPUTS = ["tau_dis_u", "tau_dis_v", "tau_dis_r"]
_DEFAULTS = None


def _defaults():
    """The start value of every parameter and input, by name (auvtrack's
    variables, the FMU's)."""
    global _DEFAULTS
    if _DEFAULTS is None:
        import auvtrack

        _DEFAULTS = {
            v["name"]: v["start"]
            for v in auvtrack.variables()
            if v["causality"] in ("parameter", "input") and v["type"] != "String"
        }
    return _DEFAULTS


def batch_start(spec):
    """The run_batch specs of one sweep spec: {name: scalar}."""
    from auvtools.sweeps.run import plant_start

    start = dict(spec["start"])
    delta = spec.get("plant_delta") or {}
    if delta:
        table2 = {n[len("plant_") :]: v for n, v in _defaults().items() if n.startswith("plant_") and n != "plant_own"}
        start.update(plant_start(start, delta, {n: _defaults()[n] for n in table2}))
    dis = spec.get("disturbance")
    if dis is not None:
        for j, name in enumerate(DISTURBANCE_INPUTS):
            start[name] = float(dis["mean"][j])
            if float(dis["amp"][j]) != 0.0:
                start[f"{name}_amp"] = float(dis["amp"][j])
                start[f"{name}_period"] = float(dis["period"][j])
                start[f"{name}_phase"] = float(dis["phase"][j])
    return start


def row(m, i, spec):
    """sweep_run's result fields of run `i` of run_batch's metrics `m`."""
    h = float(spec["interval"])
    done = bool(m["completed"][i])
    nan = float("nan")
    stop = float(m["stop_time"][i])
    steps = int(round(float(spec["stop_time"]) / h)) if done else int(round(stop / h))
    message = "" if done else f"fmi2DoStep: {m['message'][i]}"
    return {
        "completed": done,
        "stop_reason": "completed" if done else ("margin" if str(m["stop_reason"][i]) == "margin" else "error"),
        "stop_time_s": nan if done else steps * h,
        "end_time_s": steps * h,
        "steps": steps,
        "message": message,
        "steady_pos_error_max_m": float(m["steady_pos_error_max"][i]) if done else nan,
        "steady_heading_error_max_deg": float(m["steady_heading_error_max"][i]) if done else nan,
        "peak_pos_error_m": float(m["peak_pos_error"][i]),
        "peak_n_p_rpm": float(m["peak_n_p"][i]),
        "peak_n_s_rpm": float(m["peak_n_s"][i]),
        "min_D_r": float(m["min_D_r"][i]),
    }


def run_chunk(specs, fmu=None, threads=1):
    """The results of `specs` (sweep_run.run's fields), in order, through
    auvtrack.run_batch on `threads` threads (1: a Dask worker is one
    core). `fmu` (bytes or a path) runs a spec that auvtrack refuses."""
    results = [None] * len(specs)
    groups = {}
    for k, spec in enumerate(specs):
        key = (float(spec["stop_time"]), float(spec["steady_from"]), float(spec["interval"]))
        groups.setdefault(key, []).append(k)
    for ks in groups.values():
        try:
            m = _batch([specs[k] for k in ks], threads)
        except ValueError:  # one spec refused: each alone, to name it
            for k in ks:
                results[k] = _one(specs[k], fmu, threads)
            continue
        for j, k in enumerate(ks):
            results[k] = row(m, j, specs[k])
    return results


def _batch(specs, threads):
    """auvtrack.run_batch's metrics of `specs`, which share their stop time,
    steady window and communication step; ValueError if it refuses one."""
    import auvtrack

    starts = [batch_start(s) for s in specs]
    names = list(dict.fromkeys(n for s in starts for n in s))
    table = {n: [s.get(n, _default(n)) for s in starts] for n in names}
    stop = float(specs[0]["stop_time"])
    return auvtrack.run_batch(
        table,
        stop_time=stop,
        steady_window=(float(specs[0]["steady_from"]), stop),
        threads=threads,
        output_interval=float(specs[0]["interval"]),
    )


def _default(name):
    """The value a spec that does not set `name` has: the FMU's start, or
    0 for a disturbance sine's part (amplitude 0: none; its period then
    unused)."""
    if name.endswith(("_amp", "_phase")):
        return 0.0
    if name.endswith("_period"):
        return 1.0
    return _defaults()[name]


def _one(spec, fmu, threads):
    """One spec: through auvtrack if it takes it alone, otherwise (it
    refuses a start value) through the FMU, whose row names the refusal."""
    try:
        return row(_batch([spec], threads), 0, spec)
    except ValueError as e:
        if fmu is None:
            nan = float("nan")
            return {
                "completed": False,
                "stop_reason": "error",
                "stop_time_s": 0.0,
                "end_time_s": 0.0,
                "steps": 0,
                "message": str(e),
                "steady_pos_error_max_m": nan,
                "steady_heading_error_max_deg": nan,
                "peak_pos_error_m": nan,
                "peak_n_p_rpm": nan,
                "peak_n_s_rpm": nan,
                "min_D_r": nan,
            }
        from auvtools.sweeps import run as sweep_run

        return sweep_run.run(spec, fmu)


def agree(a, b, rel=1e-12):
    """Whether two results are the same row: equal flags, reasons, steps
    and times; floats within `rel` relative (NaN where both are)."""
    for k, x in a.items():
        y = b[k]
        if isinstance(x, float) and isinstance(y, float):
            if math.isnan(x) != math.isnan(y) or (not math.isnan(x) and abs(x - y) > rel * max(abs(y), 1e-300)):
                return False
        elif x != y:
            return False
    return True
