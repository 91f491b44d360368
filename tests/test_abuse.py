"""The FMU's shared library under stress: every function present,
instantiation with NULL resource location and NULL memory callbacks,
8 threads at once, instances freed in any order, the library unloaded and
reloaded 50 times, and a valgrind leak check over 1000 full cycles."""

import _ctypes
import ctypes as C
import pathlib
import random
import re
import shutil
import threading

import fmpy
import pytest

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.fmi2 import (
    FUNCTIONS,
    GUID,
    LOGGER,
    N_STATES,
    SELECTOR_VALUES,
    VR,
    Callbacks,
    bind,
    read_model_description,
)
from auvtools.fmi.selectors import parse_choices

HERE = pathlib.Path(__file__).resolve().parent
LIB = HERE.parent / "dist" / "fmu" / "binaries" / "linux64" / "AuvTracking.so"
MISSION_LIB = HERE.parent / "dist" / "mission" / "binaries" / "linux64" / "AuvMission.so"
OUT = [VR[name] for name in ("x", "y", "psi", "u", "v", "r", "tau_u", "tau_r", "delta")]
DISTURBANCE_VR = [VR[name] for name in PAPER_DISTURBANCE]


def test_every_fmi_function_is_exported(fmu_path):
    """Every function the standard's header declares for export (FMI 2.0's
    fmi2Functions.h, as FMPy ships it): those of co-simulation, with those
    both interfaces share, and those of model exchange. The harness's
    prototypes cover the same functions."""
    header = (pathlib.Path(fmpy.__file__).parent / "c-code" / "fmi2Functions.h").read_text()
    standard = re.findall(r"FMI2_Export\s+fmi2\w+TYPE\s+(fmi2\w+);", header)
    # One of each part read: common, co-simulation, model exchange.
    assert {"fmi2Instantiate", "fmi2DoStep", "fmi2GetDerivatives"} <= set(standard)
    assert sorted(FUNCTIONS) == sorted(standard)
    lib = C.CDLL(str(LIB))
    missing = [n for n in standard if not hasattr(lib, n)]
    assert not missing


def _initialized(f, cb, fmu_type, scenario, disturbed):
    """An instance of `fmu_type` (0 model exchange, 1 co-simulation) of
    `scenario` (by name), with the paper's disturbance if `disturbed`,
    initialized."""
    c = f["fmi2Instantiate"](b"t", fmu_type, GUID, None, C.byref(cb), 0, 0)
    assert c
    assert f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == 0
    assert f["fmi2EnterInitializationMode"](c) == 0
    value = SELECTOR_VALUES.value("scenario", scenario)
    assert f["fmi2SetInteger"](c, (C.c_uint * 1)(VR["scenario"]), 1, (C.c_int * 1)(value)) == 0
    if disturbed:
        vrs = (C.c_uint * 3)(*DISTURBANCE_VR)
        assert f["fmi2SetReal"](c, vrs, 3, (C.c_double * 3)(*PAPER_DISTURBANCE.values())) == 0
    assert f["fmi2ExitInitializationMode"](c) == 0
    return c


def _run(f, cb, scenario, disturbed, steps=100, h=1.0):
    """One instance from instantiate to free; returns the outputs per step."""
    c = _initialized(f, cb, 1, scenario, disturbed)
    rows = []
    out = (C.c_double * len(OUT))()
    vrs = (C.c_uint * len(OUT))(*OUT)
    for i in range(steps):
        assert f["fmi2DoStep"](c, i * h, h, 1) == 0
        assert f["fmi2GetReal"](c, vrs, len(OUT), out) == 0
        rows.append(tuple(out))
    f["fmi2FreeInstance"](c)
    return rows


def test_null_resource_location_and_memory_callbacks(fmu_path, start_x):
    f = bind(C.CDLL(str(LIB)))
    seen = []
    log = LOGGER(lambda env, name, status, cat, msg: seen.append(msg))
    cb = Callbacks(log, None, None, None, None)  # NULL allocateMemory/freeMemory
    rows = _run(f, cb, "circle", False, steps=10)
    assert rows[-1][0] > start_x  # x has moved on from the start
    # And no logger at all: still works, errors simply go unreported.
    silent = Callbacks(LOGGER(), None, None, None, None)
    assert _run(f, silent, "sinusoid", False, steps=10)[-1][0] > start_x


def test_a_blank_instance_name_is_refused_with_its_reason(fmu_path):
    """Both standards require an instance name with a character other than
    white space: fmi2Instantiate and fmi3InstantiateCoSimulation return
    NULL for "" and "  ", saying why, and accept " a "."""
    from auvtools.fmi.fmi3 import TOKEN, Host

    f = bind(C.CDLL(str(LIB)))
    seen = []
    cb = Callbacks(LOGGER(lambda env, name, status, cat, msg: seen.append(msg.decode())), None, None, None, None)
    host = Host(LIB)
    for name in (b"", b"  "):
        assert not f["fmi2Instantiate"](name, 1, GUID, None, C.byref(cb), 0, 0)
        assert f"fmi2Instantiate: instanceName {name.decode()!r}".replace("'", '"') in seen[-1], seen[-1:]
        assert "white space" in seen[-1]
        assert not host.f["fmi3InstantiateCoSimulation"](
            name, TOKEN, None, False, False, False, False, None, 0, None, host.log, None
        )
        assert "fmi3InstantiateCoSimulation: instanceName" in host.errors_since(
            0
        ) and "white space" in host.errors_since(0)
    c = f["fmi2Instantiate"](b" a ", 1, GUID, None, C.byref(cb), 0, 0)
    assert c
    f["fmi2FreeInstance"](c)
    host.f["fmi3FreeInstance"](host.cs(name=b" a "))


def _eight_threads_match_one_thread(run):
    """`run(f, cb, scenario, disturbed)` in 8 instances in 8 threads gives
    what it gives serially; the four configurations really differ."""
    f = bind(C.CDLL(str(LIB)))
    cb = Callbacks(LOGGER(lambda *a: None), None, None, None, None)
    configs = [(("circle", "sinusoid")[k % 2], k % 4 >= 2) for k in range(8)]
    serial = [run(f, cb, s, d) for s, d in configs]
    results = [None] * 8

    def worker(k):
        results[k] = run(f, cb, *configs[k])

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == serial
    assert len({r[-1] for r in serial}) == 4


def test_eight_threads_match_one_thread(fmu_path):
    _eight_threads_match_one_thread(_run)


def _run_me(f, cb, scenario, disturbed, steps=1400, h=0.05):
    """One model-exchange instance integrated by explicit Euler from
    instantiate to free, to 70 s (the shapes differ after 50 s); returns
    the states every 100 steps."""
    c = _initialized(f, cb, 0, scenario, disturbed)
    info = (C.c_int * 8)()
    assert f["fmi2NewDiscreteStates"](c, info) == 0
    assert f["fmi2EnterContinuousTimeMode"](c) == 0
    nx = N_STATES
    x, dx = (C.c_double * nx)(), (C.c_double * nx)()
    enter, stop = C.c_int(), C.c_int()
    assert f["fmi2GetContinuousStates"](c, x, nx) == 0
    rows = []
    for i in range(steps):
        assert f["fmi2GetDerivatives"](c, dx, nx) == 0
        for k in range(nx):
            x[k] += h * dx[k]
        assert f["fmi2SetTime"](c, (i + 1) * h) == 0
        assert f["fmi2SetContinuousStates"](c, x, nx) == 0
        assert f["fmi2CompletedIntegratorStep"](c, 1, C.byref(enter), C.byref(stop)) == 0
        if i % 100 == 99:
            rows.append(tuple(x))
    f["fmi2FreeInstance"](c)
    return rows


def test_eight_threads_of_model_exchange_match_one_thread(fmu_path):
    _eight_threads_match_one_thread(_run_me)


def test_instances_freed_in_any_order(fmu_path, start_x):
    f = bind(C.CDLL(str(LIB)))
    seen = []
    cb = Callbacks(
        LOGGER(lambda env, name, status, cat, msg: seen.append((status, msg.decode()))), None, None, None, None
    )
    rng = random.Random(3)
    vrs = (C.c_uint * len(OUT))(*OUT)

    def outputs(c):
        out = (C.c_double * len(OUT))()
        assert f["fmi2GetReal"](c, vrs, len(OUT), out) == 0
        return tuple(out)

    def time(c):
        t = C.c_double()
        assert f["fmi2GetRealStatus"](c, 2, C.byref(t)) == 0  # fmi2LastSuccessfulTime
        return t.value

    for _ in range(20):
        live = [f["fmi2Instantiate"](b"o", 1, GUID, None, C.byref(cb), 0, 0) for _ in range(6)]
        assert all(live)
        assert len(set(live)) == 6
        saved = {}  # instance -> (its state at t = 1, outputs at t = 1, outputs at t = 2)
        for c in live[::2]:
            assert f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) == 0
            assert f["fmi2EnterInitializationMode"](c) == 0
            assert f["fmi2ExitInitializationMode"](c) == 0
            assert f["fmi2DoStep"](c, 0.0, 1.0, 1) == 0
            assert time(c) == 1.0
            at1 = outputs(c)
            st = C.c_void_p()
            assert f["fmi2GetFMUstate"](c, C.byref(st)) == 0  # freed with its instance
            assert st.value
            assert f["fmi2DoStep"](c, 1.0, 1.0, 1) == 0
            saved[c] = (st.value, at1, outputs(c))
        # Same start values, same run; the second step moved on.
        assert len({v[1:] for v in saved.values()}) == 1
        _, at1, at2 = next(iter(saved.values()))
        assert at1 != at2 and at1[0] > start_x
        assert len({v[0] for v in saved.values()}) == 3
        rng.shuffle(live)
        freed_states = []
        refused = 0
        assert not seen, seen  # set-up and steps logged nothing
        for c in live:
            if c in saved:
                st, at1, at2 = saved[c]
                # Freeing the others and their states left this one as it was...
                assert time(c) == 2.0 and outputs(c) == at2
                # ...refuses the states that died with them, changing nothing...
                for other in freed_states:
                    n = len(seen)
                    assert f["fmi2SetFMUstate"](c, other) == 3  # fmi2Error
                    assert len(seen) == n + 1 and seen[-1][0] == 3, seen[n:]
                    assert (
                        "fmi2SetFMUstate" in seen[-1][1] and "not made by this instance or was freed" in seen[-1][1]
                    ), seen[-1]
                    assert time(c) == 2.0 and outputs(c) == at2
                    refused += 1
                # ...and restores its own state bit for bit.
                assert f["fmi2SetFMUstate"](c, st) == 0
                assert time(c) == 1.0 and outputs(c) == at1
                freed_states.append(st)
            f["fmi2FreeInstance"](c)
        # Nothing but the refusals above was reported (0 + 1 + 2 of them).
        assert refused == 3 and len(seen) == refused, seen
        del seen[:]


def test_library_unloaded_and_reloaded_50_times(fmu_path, tmp_path):
    # A private copy, so that no other handle in this process keeps it loaded.
    path = tmp_path / "AuvTracking.so"
    shutil.copy(LIB, path)
    first = None
    unloaded = 0
    for _k in range(50):
        lib = C.CDLL(str(path))
        f = bind(lib)
        cb = Callbacks(LOGGER(lambda *a: None), None, None, None, None)
        rows = _run(f, cb, "sinusoid", True, steps=20)
        first = first or rows
        assert rows == first
        del f
        _ctypes.dlclose(lib._handle)
        maps = pathlib.Path("/proc/self/maps").read_text()
        unloaded += str(path) not in maps
    # glibc unmaps the library when the last handle closes.
    assert unloaded == 50


def _mission_host():
    """The mission FMU's library, GUID and host -D options (co-simulation
    only): the survey, a NaN refused for accel, x_ref read after a restore."""
    guid, variables, _ = read_model_description(
        HERE.parent / "modelDescription" / "AuvMission" / "modelDescription.xml"
    )
    vr = {v.name: k for k, v in variables.items()}
    survey = parse_choices(variables[vr["scenario"]].description, 1, variables[vr["scenario"]].max)["survey"]
    defines = {
        "CS_ONLY": 1,
        "VR_X": vr["x_ref"],
        "VR_K2": vr["accel"],
        "VR_SCENARIO": vr["scenario"],
        "SCENARIO": survey,
    }
    return MISSION_LIB, guid, defines


@pytest.mark.parametrize("model", ["AuvTracking", "AuvMission"])
def test_valgrind_1000_cycles_lose_nothing(fmu_path, mission_path, model, vehicle_leak_defines, valgrind_cycles):
    """Co-simulation and model exchange of the compensated law under a
    current that changes between steps (and, in model exchange, in
    continuous-time mode), with the extension's rates tuned and bad values
    refused, 1000 times under valgrind; the mission FMU's survey in
    co-simulation, saved, serialized and restored, with its refusals (of
    model exchange too), as many times."""
    # The disturbance's three value references are consecutive, as the host assumes.
    assert [VR[n] for n in PAPER_DISTURBANCE] == [VR["tau_dis_u"] + i for i in range(3)]
    lib, guid, host_defines = (LIB, GUID, vehicle_leak_defines) if model == "AuvTracking" else _mission_host()
    valgrind_cycles("host.c", host_defines, lib, guid.decode())
