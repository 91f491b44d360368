"""One run of the packaged FMU for a sweep: the task that auvtools.sweeps
sends to Dask workers, and runs in process for the serial reference.

This module needs only FMPy and numpy, so that `Client.upload_file` can ship
it to workers that do not have this repository. The FMU reaches a worker as
the bytes of the .fmu file (scattered once to every worker, unpacked once per
worker process into a cache directory named by its SHA-256) or as a path that
is valid on the workers.

A run is described by a plain, JSON-serializable dict (a "spec"):

    run_id         int
    start          {FMU variable name: value}, set in initialization mode
                   (int for Enumeration/Integer, bool for Boolean, float for Real);
                   the inputs current_speed (m/s) and current_direction (rad)
                   of an earth-fixed current among them, held over the run
    disturbance    None or {"mean", "amp", "period", "phase"}: three numbers
                   each (surge N, sway N, yaw N m); the body-frame disturbance
                   tau_k(t) = mean_k + amp_k sin(2 pi t / period_k + phase_k),
                   written to the inputs tau_dis_u, tau_dis_v, tau_dis_r before
                   every fmi2DoStep and held over the step (the FMU cannot
                   interpolate inputs); amp = 0 is a constant disturbance
    plant_delta    {Table II damping derivative: plant value - controller value}
                   (SNAME sign): the plant-only coefficient error; set as the
                   FMU's plant_own and plant_<name> (the controller's value
                   of each, from `start` or the model description, plus the
                   difference) where the FMU has them, otherwise applied as
                   the equivalent body-frame force through the same inputs,
                   evaluated from the velocity relative to the water u_r,
                   v_r, r at the start of every step (the force the extra
                   damping exerts: -D(nu_r) nu_r of docs/paper-notes.md
                   section 1 and docs/current.md (K3) with d = -derivative,
                   for the differences; u, v for an FMU without u_r, v_r,
                   the same in still water); {} for none
    stop_time      s (500)
    interval       s, the communication step (each doStep takes
                   ceil(interval / step) RK4 substeps inside the FMU)
    steady_from    s: the steady window is [steady_from, stop_time]

`run(spec, fmu)` returns the results as a dict of plain Python values; the
same spec gives the same numbers, bit for bit, in any process.
"""

import ctypes
import hashlib
import io
import itertools
import math
import os
import pathlib
import shutil
import tempfile
import threading
import time
import zipfile

import numpy as np
from fmpy import read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

# Outputs sampled at every communication point; the velocity relative to
# the water only when the plant has its own damping coefficients (the
# damping acts on it; an FMU without a current has u and v alone).
SAMPLED = ["pos_error", "heading_error", "n_p", "n_s", "D_r"]
VELOCITIES = ["u_r", "v_r", "r"]
VELOCITIES_STILL_WATER = ["u", "v", "r"]
DISTURBANCE_INPUTS = ["tau_dis_u", "tau_dis_v", "tau_dis_r"]
# The damping derivatives of Table II a plant-only error may change, and the
# velocity each multiplies: X = X_u u + X_uu |u| u, Y = (Y_v + Y_vv |v|) v +
# (Y_r + Y_rr |r|) r, N = (N_v + N_vv |v|) v + (N_r + N_rr |r|) r.
DAMPING = ["X_u", "X_uu", "Y_v", "Y_r", "Y_vv", "Y_rr", "N_v", "N_r", "N_vv", "N_rr"]

RESULT_FIELDS = [
    "completed",
    "stop_reason",
    "stop_time_s",
    "end_time_s",
    "steps",
    "message",
    "steady_pos_error_max_m",
    "steady_heading_error_max_deg",
    "peak_pos_error_m",
    "peak_n_p_rpm",
    "peak_n_s_rpm",
    "min_D_r",
]

_FMI_OK, _FMI_WARNING, _FMI_DISCARD = 0, 1, 2
_TWO_PI = 2.0 * math.pi
_RPM = _TWO_PI / 60.0  # rad/s per rpm

# ---------------------------------------------------------------- the FMU


class Model:
    """An unpacked FMU: directory, model description, value references, and
    the factor from the unit of n_p, n_s to rpm (read from the model
    description: rpm now, possibly rad/s with display unit rpm later)."""

    def __init__(self, unzipdir):
        self.unzipdir = str(unzipdir)
        self.md = read_model_description(self.unzipdir)
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.vr = {name: v.valueReference for name, v in self.variables.items()}
        self.to_rpm = speed_to_rpm(self.md, self.variables["n_p"].unit)
        self.velocities = VELOCITIES if all(n in self.variables for n in VELOCITIES) else VELOCITIES_STILL_WATER


def speed_to_rpm(md, unit_name):
    """Factor from a rotational speed in `unit_name` to rpm: exactly 1 for
    rpm, otherwise from the unit's SI factor (rad/s: 60 / 2 pi)."""
    if unit_name == "rpm":
        return 1.0
    for unit in md.unitDefinitions:
        if unit.name == unit_name:
            base = unit.baseUnit
            if base is None or base.rad != 1 or base.s != -1 or base.offset != 0:
                raise ValueError(f"n_p has unit {unit_name!r}, not a rotational speed")
            return base.factor / _RPM
    raise ValueError(f"unit {unit_name!r} of n_p is not defined in the model description")


_MODELS = {}
_MODELS_LOCK = threading.Lock()


def model(fmu):
    """The unpacked FMU for `fmu`: the bytes of a .fmu file, the path of one,
    or the path of an unpacked FMU directory. Unpacked once per process (and
    once per machine for bytes and .fmu files: into a cache directory under
    the temporary directory, named by the archive's SHA-256)."""
    if isinstance(fmu, (str, os.PathLike)) and pathlib.Path(fmu).is_dir():
        key = ("dir", str(pathlib.Path(fmu).resolve()))
    else:
        data = bytes(fmu) if isinstance(fmu, (bytes, bytearray, memoryview)) else pathlib.Path(fmu).read_bytes()
        key = ("sha256", hashlib.sha256(data).hexdigest())
    with _MODELS_LOCK:
        m = _MODELS.get(key)
        if m is not None and key[0] == "sha256" and not os.path.isdir(m.unzipdir):
            m = None  # pruned by another process after a week unused here
        if m is None:
            unzipdir = key[1] if key[0] == "dir" else _unpack(data, key[1])
            m = _MODELS[key] = Model(unzipdir)
    return m


# An unpacked FMU not used for this long is removed when another is
# unpacked: each build of the FMU has its own directory, and nothing else
# would clear them.
_UNUSED_FOR_S = 7 * 24 * 3600


def _unpack(data, digest):
    root = pathlib.Path(tempfile.gettempdir()) / "auv-sweep-fmu"
    target = root / digest[:24]
    if (target / "modelDescription.xml").exists():
        try:
            os.utime(target)  # in use: the mark _prune reads
        except OSError:
            pass  # another user's cache entry: read it, leave its mark
        return target
    root.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="unpack-", dir=root))
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        z.extractall(tmp)
    try:
        os.rename(tmp, target)  # atomic; another process may have won
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
    _prune(root, keep=target)
    return target


def _prune(root, keep, now=None):
    """Removes the unpacked FMUs under `root`, other than `keep`, that no
    process has taken for `_UNUSED_FOR_S` (the directory's mtime, set at
    each use). Returns the names removed."""
    now = time.time() if now is None else now
    removed = []
    for entry in root.iterdir():
        try:
            stale = entry != keep and entry.is_dir() and now - entry.stat().st_mtime > _UNUSED_FOR_S
        except OSError:
            continue  # removed by another process meanwhile
        if stale:
            shutil.rmtree(entry, ignore_errors=True)
            removed.append(entry.name)
    return sorted(removed)


# ---------------------------------------------------------------- logging

# FMPy's native logger proxy keeps one process-wide target, so every
# instance shares this logger, which hands each message to the run named by
# its component environment (as tests/fmu_session.py does).
_RUN_MESSAGES = {}
_ENVIRONMENTS = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    messages = _RUN_MESSAGES.get(env)
    if messages is not None and status >= _FMI_DISCARD and len(messages) < 20:
        messages.append(message.decode(errors="replace"))


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)
_libc = ctypes.CDLL(None)
_libc.calloc.restype = ctypes.c_void_p
_libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
_libc.free.argtypes = [ctypes.c_void_p]
_CALLOC = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
_FREE = fmi2CallbackFreeMemoryTYPE(_libc.free)

# The stepping loop calls fmi2DoStep, fmi2GetReal and fmi2SetReal through
# these prototypes with plain integer addresses, so that no ctypes array
# is made per step; the functions are FMPy's, from the library it loaded.
_DO_STEP = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)
_GET_SET_REAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)


def _address(function):
    return ctypes.cast(function, ctypes.c_void_p).value


# ---------------------------------------------------------------- physics


def disturbance_at(dis, t):
    """The external body-frame disturbance (X, Y, N) at time t: for each
    axis mean + amp sin(w t + phase) with w = 2 pi / period (just the mean
    where amp = 0)."""
    return tuple(_axis(dis, j)(t) for j in range(3))


def _axis(dis, j):
    mean, amp = float(dis["mean"][j]), float(dis["amp"][j])
    if amp == 0.0:
        return lambda t: mean
    w, phase = _TWO_PI / float(dis["period"][j]), float(dis["phase"][j])
    return lambda t: mean + amp * math.sin(w * t + phase)


# ---------------------------------------------------------------- a run


def _set_start(slave, m, name, value):
    var = m.variables[name]
    vr = [m.vr[name]]
    if var.type == "Real":
        slave.setReal(vr, [float(value)])
    elif var.type == "Boolean":
        slave.setBoolean(vr, [bool(value)])
    else:  # Integer, Enumeration
        slave.setInteger(vr, [int(value)])


def plant_start(start, delta, defaults):
    """The start values that give the plant its own damping: plant_own and
    plant_<name> = the controller's value of <name> (from `start`, else
    `defaults`) + delta[name], for every Table II name of `defaults`."""
    out = {"plant_own": True}
    for name in defaults:
        law = float(start.get(name, defaults[name]))
        out[f"plant_{name}"] = law + float(delta.get(name, 0.0))
    return out


def stop_reason(message):
    """ "margin" when the FMU's message names a controller margin (D_r, or
    the denominator of eq. 6), "error" otherwise."""
    return "margin" if "D_r" in message or "denominator of eq. (6)" in message else "error"


def run(spec, fmu):
    """Runs one spec through the FMU's FMI 2.0 co-simulation interface and
    returns its results (see RESULT_FIELDS):

    - completed, stop_reason ("completed", "margin" when the FMU's message
      names D_r, "error" otherwise), stop_time_s (the communication point
      whose step the FMU refused; NaN if completed), end_time_s (the last
      good communication point), steps, message (the FMU's error messages);
    - steady_pos_error_max_m, steady_heading_error_max_deg: maxima of
      pos_error and |heading_error| over the steady window (NaN if stopped);
    - peak_pos_error_m, peak_n_p_rpm, peak_n_s_rpm, min_D_r: over every
      communication point of the run, including a stopped one.
    """
    m = model(fmu)
    delta = spec.get("plant_delta") or {}
    start = dict(spec["start"])
    if delta and "plant_own" in m.variables:
        # The FMU's own plant coefficients: nothing to emulate per step.
        table2 = [
            v.name[len("plant_") :]
            for v in m.md.modelVariables
            if v.name.startswith("plant_") and v.name != "plant_own"
        ]
        start.update(plant_start(start, delta, {n: float(m.variables[n].start) for n in table2}))
        delta = {}
    dis = spec.get("disturbance")
    varying = bool(delta) or (dis is not None and any(dis["amp"]))
    names = SAMPLED + (m.velocities if delta else [])
    k = len(names)
    h = float(spec["interval"])
    n = int(round(float(spec["stop_time"]) / h))
    out = np.full((n + 1, k), np.nan)

    env = next(_ENVIRONMENTS)
    messages = _RUN_MESSAGES[env] = []
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _LOGGER
    callbacks.componentEnvironment = env
    callbacks.allocateMemory = _CALLOC
    callbacks.freeMemory = _FREE
    addLoggerProxy(ctypes.byref(callbacks))
    slave = FMU2Slave(
        guid=m.md.guid,
        unzipDirectory=m.unzipdir,
        modelIdentifier=m.md.coSimulation.modelIdentifier,
        instanceName=f"sweep{spec['run_id']}",
    )
    steps, refused, error, message = 0, False, None, ""
    try:
        slave.instantiate(callbacks=callbacks, loggingOn=False)
        try:
            slave.setupExperiment(startTime=0.0, stopTime=float(spec["stop_time"]))
            slave.enterInitializationMode()
            for name, value in start.items():
                _set_start(slave, m, name, value)
            if dis is not None:
                for name, value in zip(DISTURBANCE_INPUTS, disturbance_at(dis, 0.0)):
                    _set_start(slave, m, name, value)
            slave.exitInitializationMode()
        except Exception as e:  # refused start values: FMPy raises, the logger has the reason
            error = e
        if error is None:
            c = slave.component
            do_step = _DO_STEP(_address(slave.dll.fmi2DoStep))
            get_real = _GET_SET_REAL(_address(slave.dll.fmi2GetReal))
            set_real = _GET_SET_REAL(_address(slave.dll.fmi2SetReal))
            out_vr = (ctypes.c_uint * k)(*[m.vr[x] for x in names])
            in_vr = (ctypes.c_uint * 3)(*[m.vr[x] for x in DISTURBANCE_INPUTS])
            in_val = (ctypes.c_double * 3)()
            out_vr_a, in_vr_a, in_val_a = ctypes.addressof(out_vr), ctypes.addressof(in_vr), ctypes.addressof(in_val)
            base, row = out.ctypes.data, 8 * k
            get_real(c, out_vr_a, k, base)
            dis_u, dis_v, dis_r = (_axis(dis, j) for j in range(3)) if dis is not None else (lambda t: 0.0,) * 3
            g = {name: float(delta.get(name, 0.0)) for name in DAMPING}
            xu, xuu, yv, yr, yvv, yrr = g["X_u"], g["X_uu"], g["Y_v"], g["Y_r"], g["Y_vv"], g["Y_rr"]
            nv, nr, nvv, nrr = g["N_v"], g["N_r"], g["N_vv"], g["N_rr"]
            flat = memoryview(out.reshape(-1))  # Python floats without numpy scalars
            for i in range(n):
                t = i * h
                if varying:
                    x, y, z = dis_u(t), dis_v(t), dis_r(t)
                    if delta:  # the plant's extra damping force, SNAME signs (DAMPING)
                        u, v, r = flat[i * k + k - 3], flat[i * k + k - 2], flat[i * k + k - 1]
                        au, av, ar = abs(u), abs(v), abs(r)
                        x += (xu + xuu * au) * u
                        y += (yv + yvv * av) * v + (yr + yrr * ar) * r
                        z += (nv + nvv * av) * v + (nr + nrr * ar) * r
                    in_val[0], in_val[1], in_val[2] = x, y, z
                    set_real(c, in_vr_a, 3, in_val_a)
                if do_step(c, t, h, 1) > _FMI_WARNING:
                    refused = True
                    break
                get_real(c, out_vr_a, k, base + (i + 1) * row)
                steps = i + 1
            message = " ".join(messages)  # before fmi2Terminate adds its own
    finally:
        try:
            if error is None and not refused:
                slave.terminate()
        except Exception:
            pass
        try:
            slave.freeInstance()
        except Exception:
            pass
        _RUN_MESSAGES.pop(env, None)

    if error is not None:
        message = " ".join(messages)
    if error is not None and not message:
        message = f"{type(error).__name__}: {error}"
    return summarize(
        spec, m, out[: steps + 1] if error is None else out[:0], steps, refused or error is not None, message
    )


def summarize(spec, m, out, steps, stopped, message):
    h = float(spec["interval"])
    nan = float("nan")
    res = {
        "completed": not stopped,
        "stop_reason": "completed" if not stopped else stop_reason(message),
        "stop_time_s": steps * h if stopped else nan,
        "end_time_s": steps * h,
        "steps": steps,
        "message": message,
        "steady_pos_error_max_m": nan,
        "steady_heading_error_max_deg": nan,
        "peak_pos_error_m": nan,
        "peak_n_p_rpm": nan,
        "peak_n_s_rpm": nan,
        "min_D_r": nan,
    }
    if len(out) == 0:
        return res
    col = {name: out[:, j] for j, name in enumerate(SAMPLED)}
    res.update(
        peak_pos_error_m=float(np.max(col["pos_error"])),
        peak_n_p_rpm=float(np.max(np.abs(col["n_p"]))) * m.to_rpm,
        peak_n_s_rpm=float(np.max(np.abs(col["n_s"]))) * m.to_rpm,
        min_D_r=float(np.min(col["D_r"])),
    )
    if not stopped:
        stop = float(spec["stop_time"])
        t = np.arange(len(out)) * h
        steady = t >= float(spec["steady_from"]) - 1e-9 * max(1.0, stop)
        res.update(
            steady_pos_error_max_m=float(np.max(col["pos_error"][steady])),
            steady_heading_error_max_deg=math.degrees(float(np.max(np.abs(col["heading_error"][steady])))),
        )
    return res


def run_batch(specs, fmu):
    """`run` for each spec of a list, in order: one Dask task for several
    runs when the scheduler's per-task cost matters (auvtools.sweeps --batch)."""
    return [run(spec, fmu) for spec in specs]


def timed_runs(spec, fmu, repeat):
    """Wall time of each of `repeat` runs of one spec, measured where it
    runs (auvtools.bench.sweep: the cost of a run inside a worker)."""
    times = []
    for i in range(repeat):
        t0 = time.perf_counter()
        run(dict(spec, run_id=i), fmu)
        times.append(time.perf_counter() - t0)
    return times
