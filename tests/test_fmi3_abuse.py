"""The FMI 3.0 face of the FMU's shared library under abuse: every function
of the standard's header exported, the ones the model does not support
refused with a message and harmless, calls in the wrong state, NULL
pointers, NaN and infinite values, wrong sizes, corrupted and truncated
serialized states, 8 threads at once, FMI 2.0 and FMI 3.0 instances of one
library side by side, and a valgrind leak check over 1000 full cycles
(tests/leak/host3.c)."""

import ctypes as C
import math
import threading
import xml.etree.ElementTree as ET

import pytest

from auvtools.fmi import fmi2
from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.fmi3 import (
    CAUSALITY,
    ERROR,
    FMU,
    FUNCTIONS,
    MODEL_DESCRIPTION,
    N_STATES,
    OK,
    SIGNATURES,
    TOKEN,
    VARIABLES,
    VR,
    Host,
    extract,
    harmless_arguments,
    never_supported,
)

OUT = ["x", "y", "psi", "u", "v", "r", "tau_u", "tau_r", "delta"]


@pytest.fixture(scope="module")
def lib3(fmu_path, tmp_path_factory):
    """The x86_64-linux library of dist/AuvTracking-fmi3.fmu, extracted."""
    assert FMU.exists(), f"{FMU} is missing: run `make fmu`"
    return extract(FMU, tmp_path_factory.mktemp("fmi3"))


@pytest.fixture
def host(lib3):
    return Host(lib3)


def expect_error(host, status, *words):
    """`status` is fmi3Error and the messages logged since the call began
    (the host's `mark`) name each word; returns their text."""
    assert status == ERROR, (status, host.messages[host.mark :])
    text = host.errors_since(host.mark)
    for w in words:
        assert w in text, (w, text)
    return text


def refused(host, name, *args, words=()):
    """Calls `name` with `args`: fmi3Error, a message naming the function
    and each word."""
    host.mark = len(host.messages)
    return expect_error(host, host.f[name](*args), name, *words)


def run(host, c, t0, t1, h=1.0):
    """Steps `c` from t0 to t1; the outputs at t1."""
    for k in range(round((t1 - t0) / h)):
        s, event, terminate, early, last = host.step(c, t0 + k * h, h)
        assert (s, event, terminate, early) == (OK, False, False, False), host.messages[-3:]
        assert last == t0 + (k + 1) * h
    return host.get(c, OUT)


def reference(host, t1, start=None):
    """A fresh co-simulation instance's outputs at t1."""
    c = host.cs(b"reference")
    host.initialize(c, start)
    out = run(host, c, 0.0, t1)
    host.f["fmi3FreeInstance"](c)
    return out


def test_every_fmi3_function_is_exported_beside_fmi2(lib3):
    """The 75 functions of fmi3Functions.h as FMPy ships it, however few of
    them the model supports (the standard asks all of them), and the FMI
    2.0 functions still there."""
    assert len(FUNCTIONS) == 75 and len(set(FUNCTIONS)) == 75
    assert {"fmi3InstantiateCoSimulation", "fmi3DoStep", "fmi3GetClock", "fmi3ActivateModelPartition"} <= set(FUNCTIONS)
    lib = C.CDLL(str(lib3))
    assert [n for n in FUNCTIONS if not hasattr(lib, n)] == []
    assert [n for n in fmi2.FUNCTIONS if not hasattr(lib, n)] == []
    assert Host(lib3).f["fmi3GetVersion"]() == b"3.0"


def unsupported_in_step_mode():
    """The functions a co-simulation instance in Step Mode refuses: those
    the model never supports, Event Mode's and the discrete states' (no
    hasEventMode), and model exchange's own."""
    cs = ET.parse(MODEL_DESCRIPTION).getroot().find("CoSimulation")
    assert cs.get("hasEventMode") in (None, "false")
    return never_supported() + [
        "fmi3EvaluateDiscreteStates",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterEventMode",
        "fmi3EnterStepMode",
        "fmi3EnterContinuousTimeMode",
        "fmi3CompletedIntegratorStep",
        "fmi3SetTime",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetEventIndicators",
        "fmi3GetContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
    ]


def test_unsupported_functions_are_refused_with_a_message_and_harm_nothing(host):
    names = unsupported_in_step_mode()
    assert len(names) >= 30, names
    c = host.cs()
    host.initialize(c)
    run(host, c, 0.0, 2.0)
    for name in names:
        refused(host, name, *harmless_arguments(name, c, VR["x"]))
    # The instance steps on as one never abused.
    assert run(host, c, 2.0, 5.0) == reference(host, 5.0)
    host.f["fmi3FreeInstance"](c)
    # Scheduled Execution is not an interface of this model: no instance.
    n = len(host.messages)
    f = host.f["fmi3InstantiateScheduledExecution"]
    assert not f(b"se", TOKEN, None, False, False, None, host.log, None, None, None)
    assert "Scheduled" in host.errors_since(n), host.messages[n:]


def test_calls_in_the_wrong_state_are_refused(host):
    """Each refused with a message naming the function; the instance then
    runs as a fresh one."""
    c = host.cs()

    def args(name):
        return harmless_arguments(name, c, VR["x"])

    for name in ["fmi3DoStep", "fmi3ExitInitializationMode", "fmi3EnterStepMode"]:  # instantiated
        refused(host, name, *args(name))
    assert host.f["fmi3EnterInitializationMode"](c, False, 0.0, 0.0, False, 0.0) == OK
    for name in ["fmi3DoStep", "fmi3EnterInitializationMode"]:  # initialization mode
        refused(host, name, *args(name))
    assert host.f["fmi3ExitInitializationMode"](c) == OK
    for name in ["fmi3EnterInitializationMode", "fmi3ExitInitializationMode"]:  # step mode
        refused(host, name, *args(name))
    # A fixed parameter after initialization, named.
    host.mark = len(host.messages)
    expect_error(host, host.set(c, "m", 40.0), "m")
    assert run(host, c, 0.0, 5.0) == reference(host, 5.0)
    assert host.f["fmi3Terminate"](c) == OK
    refused(host, "fmi3DoStep", *args("fmi3DoStep"))
    host.f["fmi3FreeInstance"](c)

    # Co-simulation's functions on a model-exchange instance.
    m = host.me()
    for name in ["fmi3DoStep", "fmi3EnterStepMode", "fmi3SetTime", "fmi3GetContinuousStateDerivatives"]:
        refused(host, name, *harmless_arguments(name, m, VR["x"]))
    host.initialize(m)
    for name in ["fmi3DoStep", "fmi3EnterStepMode", "fmi3CompletedIntegratorStep"]:  # event mode
        refused(host, name, *harmless_arguments(name, m, VR["x"]))
    host.f["fmi3FreeInstance"](m)


def test_null_pointers_are_refused(host):
    """A NULL instance for every function that takes one; NULL arrays and
    out-pointers where values are read or written; instantiation without a
    name or token, or with another model's token, gives no instance; NULL
    resource path and log callback are allowed."""
    for name in FUNCTIONS:
        _, _, names = SIGNATURES[name]
        if names[:1] == ["instance"] and name != "fmi3FreeInstance":
            assert host.f[name](*harmless_arguments(name, None, VR["x"])) == ERROR, name
    host.f["fmi3FreeInstance"](None)
    inst = host.f["fmi3InstantiateCoSimulation"]
    for name, token in [(None, TOKEN), (b"n", None), (b"n", b"{00000000-0000-0000-0000-000000000000}")]:
        n = len(host.messages)
        assert not inst(name, token, None, False, False, False, False, None, 0, None, host.log, None)
        assert host.errors_since(n) or name is None, (name, token)
    silent = inst(b"silent", TOKEN, None, False, False, False, False, None, 0, None, None, None)
    assert silent
    assert host.f["fmi3DoStep"](silent, 0.0, 1.0, True, None, None, None, None) == ERROR  # not initialized, unreported
    host.f["fmi3FreeInstance"](silent)

    c = host.cs()
    host.initialize(c)
    vr, val = (C.c_uint32 * 1)(VR["K2"]), (C.c_double * 1)(1.0)
    refused(host, "fmi3SetFloat64", c, None, 1, val, 1, words=["NULL"])
    refused(host, "fmi3SetFloat64", c, vr, 1, None, 1, words=["NULL"])
    refused(host, "fmi3GetFloat64", c, vr, 1, None, 1, words=["NULL"])
    refused(host, "fmi3GetFMUState", c, None)
    state = C.c_void_p()
    assert host.f["fmi3GetFMUState"](c, C.byref(state)) == OK
    refused(host, "fmi3SerializedFMUStateSize", c, state, None)
    refused(host, "fmi3SerializeFMUState", c, state, None, 10)
    refused(host, "fmi3DeserializeFMUState", c, None, 10, C.byref(C.c_void_p()))
    refused(host, "fmi3DeserializeFMUState", c, C.create_string_buffer(10), 10, None)
    refused(host, "fmi3SetFMUState", c, None)
    flags = [C.byref(C.c_bool()) for _ in range(3)]
    last = C.byref(C.c_double())
    for k in range(4):
        outs = flags + [last]
        outs[k] = None
        refused(host, "fmi3DoStep", c, 0.0, 1.0, True, *outs)
    # Nothing was set or stepped: the run is a fresh one's.
    assert run(host, c, 0.0, 5.0) == reference(host, 5.0)
    host.f["fmi3FreeInstance"](c)


def settable(in_step_mode):
    """The Float64 variables a host may set in Step Mode (inputs and
    tunable parameters) or in Initialization Mode (all but outputs and
    calculated ones)."""
    root = ET.parse(MODEL_DESCRIPTION).getroot()
    out = []
    for v in root.find("ModelVariables"):
        if v.tag != "Float64" or v.get("causality") not in ("input", "parameter"):
            continue
        if in_step_mode and not (v.get("causality") == "input" or v.get("variability") == "tunable"):
            continue
        out.append(v.get("name"))
    return out


def test_nan_and_infinite_values_are_refused_naming_the_variable(host):
    c = host.cs()
    assert host.f["fmi3EnterInitializationMode"](c, False, 0.0, 0.0, False, 0.0) == OK
    fixed = [n for n in settable(False) if n not in settable(True)]
    assert {"m", "K2"} <= set(settable(False)) and "m" in fixed
    for name in settable(False):
        before = host.get(c, [name])
        for bad in (math.nan, math.inf, -math.inf):
            host.mark = len(host.messages)
            expect_error(host, host.set(c, name, bad), name)
            assert host.get(c, [name]) == before
    assert host.f["fmi3ExitInitializationMode"](c) == OK
    run(host, c, 0.0, 2.0)
    for name in settable(True):
        before = host.get(c, [name])
        for bad in (math.nan, math.inf, -math.inf):
            host.mark = len(host.messages)
            expect_error(host, host.set(c, name, bad), name)
            assert host.get(c, [name]) == before
    for h in (math.nan, math.inf, -1.0, 0.0):
        refused(
            host,
            "fmi3DoStep",
            c,
            2.0,
            h,
            True,
            *(C.byref(C.c_bool()) for _ in range(3)),
            C.byref(C.c_double()),
            words=["communicationStepSize"],
        )
    assert run(host, c, 2.0, 5.0) == reference(host, 5.0)
    host.f["fmi3FreeInstance"](c)

    # Model exchange: time and states.
    m = host.me()
    host.initialize(m)
    assert host.f["fmi3EnterContinuousTimeMode"](m) == OK
    for t in (math.nan, math.inf):
        refused(host, "fmi3SetTime", m, t, words=["time"])
    x = (C.c_double * N_STATES)()
    assert host.f["fmi3GetContinuousStates"](m, x, N_STATES) == OK
    good = list(x)
    for k in (0, N_STATES - 1):
        bad = (C.c_double * N_STATES)(*good)
        bad[k] = math.nan
        refused(host, "fmi3SetContinuousStates", m, bad, N_STATES)
    assert host.f["fmi3GetContinuousStates"](m, x, N_STATES) == OK and list(x) == good
    host.f["fmi3FreeInstance"](m)


def test_wrong_sizes_and_references_are_refused(host):
    c = host.cs()
    host.initialize(c)
    two = (C.c_uint32 * 2)(VR["x"], VR["y"])
    buf = (C.c_double * 4)()
    for n in (1, 3, 0):
        refused(host, "fmi3GetFloat64", c, two, 2, buf, n, words=["nValues"])
        refused(host, "fmi3SetFloat64", c, (C.c_uint32 * 2)(VR["K2"], VR["C1"]), 2, buf, n, words=["nValues"])
    refused(host, "fmi3GetFloat64", c, (C.c_uint32 * 1)(99999), 1, buf, 1, words=["99999"])
    ints = [n for n, v in zip(VR, VARIABLES.values()) if v.type == "Int32"]
    if ints:
        refused(host, "fmi3GetFloat64", c, (C.c_uint32 * 1)(VR[ints[0]]), 1, buf, 1)
    refused(host, "fmi3GetInt32", c, (C.c_uint32 * 1)(VR["x"]), 1, (C.c_int32 * 4)(), 1)
    host.f["fmi3FreeInstance"](c)

    m = host.me()
    host.initialize(m)
    assert host.f["fmi3EnterContinuousTimeMode"](m) == OK
    n = C.c_size_t()
    assert host.f["fmi3GetNumberOfContinuousStates"](m, C.byref(n)) == OK and n.value == N_STATES
    big = (C.c_double * (N_STATES + 1))()
    for name in [
        "fmi3GetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3GetNominalsOfContinuousStates",
        "fmi3SetContinuousStates",
    ]:
        for k in (N_STATES - 1, N_STATES + 1, 0):
            refused(host, name, m, big, k, words=[str(k)])
    host.f["fmi3FreeInstance"](m)


def test_requests_of_no_variables_change_nothing(host):
    """Regression (found by auvtools.fuzz.fmi3): fmi3SetString of no
    variables after initialization, like fmi2SetString, returned Fatal ("a
    String changed after initialization") and lost the instance. A Set of
    no variables is OK in every mode and changes nothing; with nValues
    above 0 it is refused."""
    empty, buf = (C.c_uint32 * 1)(), (C.c_char * 64)()
    c = host.cs()
    host.initialize(c)
    run(host, c, 0.0, 2.0)
    n = len(host.messages)
    for typ in ("Float64", "Int32", "Boolean", "String"):
        name = f"fmi3Set{typ}"
        assert host.f[name](c, empty, 0, buf, 0) == OK, (name, host.messages[n:])
        refused(host, name, c, empty, 0, buf, 1, words=["nValues"])
    assert run(host, c, 2.0, 5.0) == reference(host, 5.0)
    host.f["fmi3FreeInstance"](c)
    m = host.me()
    host.initialize(m)  # event mode
    assert host.f["fmi3SetString"](m, empty, 0, buf, 0) == OK
    assert host.f["fmi3EnterContinuousTimeMode"](m) == OK
    host.f["fmi3FreeInstance"](m)

    f2 = fmi2.bind(host.lib)
    seen = []
    cb = fmi2.Callbacks(
        fmi2.LOGGER(lambda env, name, status, cat, msg: seen.append((status, msg))), None, None, None, None
    )
    a = f2["fmi2Instantiate"](b"two", 1, fmi2.GUID, None, C.byref(cb), 0, 0)
    assert f2["fmi2SetupExperiment"](a, 0, 0.0, 0.0, 0, 0.0) == 0
    assert f2["fmi2EnterInitializationMode"](a) == 0 and f2["fmi2ExitInitializationMode"](a) == 0
    assert f2["fmi2SetString"](a, empty, 0, buf) == 0
    assert f2["fmi2DoStep"](a, 0.0, 1.0, 1) == 0 and not seen, seen
    f2["fmi2FreeInstance"](a)


def _serialized(host, c):
    """The serialized bytes of `c`'s state now."""
    st = C.c_void_p()
    assert host.f["fmi3GetFMUState"](c, C.byref(st)) == OK
    size = C.c_size_t()
    assert host.f["fmi3SerializedFMUStateSize"](c, st, C.byref(size)) == OK
    buf = C.create_string_buffer(size.value)
    assert host.f["fmi3SerializeFMUState"](c, st, buf, size.value) == OK
    refused(host, "fmi3SerializeFMUState", c, st, buf, size.value - 1)  # too small a buffer
    assert host.f["fmi3FreeFMUState"](c, C.byref(st)) == OK and not st.value
    return buf.raw


def test_corrupted_and_truncated_serialized_states_are_refused(host):
    """Every single-bit flip of a serialized state (one per byte, the bit
    moving along), every truncation length in steps, and extensions are
    refused with a message; the intact bytes restore the state bit for
    bit, in a new instance too."""
    c = host.cs()
    host.initialize(c, {"scenario": "sinusoid", **PAPER_DISTURBANCE})
    at2 = run(host, c, 0.0, 2.0)
    blob = _serialized(host, c)
    assert len(blob) > 100
    at5 = run(host, c, 2.0, 5.0)
    box = C.c_void_p()

    def deserialize(data):
        buf = (C.c_char * max(len(data), 1)).from_buffer_copy(data or b"\0")
        return host.f["fmi3DeserializeFMUState"](c, buf, len(data), C.byref(box))

    changed = [blob[:k] for k in range(0, len(blob), 7)] + [blob[:-1], blob + b"\0", blob + bytes(64)]
    changed += [blob[:i] + bytes([blob[i] ^ (1 << (i % 8))]) + blob[i + 1 :] for i in range(len(blob))]
    for data in changed:
        host.mark = len(host.messages)
        expect_error(host, deserialize(data), "fmi3DeserializeFMUState")
        assert not box.value
    assert host.get(c, OUT) == at5  # the refusals changed nothing
    assert deserialize(blob) == OK and box.value
    assert host.f["fmi3SetFMUState"](c, box) == OK
    assert host.get(c, OUT) == at2
    assert run(host, c, 2.0, 5.0) == at5
    # Into another instance, which had stepped elsewhere.
    other = host.cs(b"other")
    host.initialize(other)
    run(host, other, 0.0, 1.0)
    st = C.c_void_p()
    buf = (C.c_char * len(blob)).from_buffer_copy(blob)
    assert host.f["fmi3DeserializeFMUState"](other, buf, len(blob), C.byref(st)) == OK
    assert host.f["fmi3SetFMUState"](other, st) == OK
    assert run(host, other, 2.0, 5.0) == at5
    for inst in (c, other):
        host.f["fmi3FreeInstance"](inst)


def _run_cs(host, scenario, disturbed, steps=100, h=1.0):
    """One co-simulation instance from instantiate to free; the outputs
    after every step."""
    c = host.cs(b"t")
    host.initialize(c, {"scenario": scenario, **(PAPER_DISTURBANCE if disturbed else {})})
    rows = [tuple(run(host, c, i * h, (i + 1) * h, h)) for i in range(steps)]
    host.f["fmi3FreeInstance"](c)
    return rows


def _run_me(host, scenario, disturbed, steps=1400, h=0.05):
    """One model-exchange instance integrated by explicit Euler from
    instantiate to free, to 70 s (the shapes differ after 50 s); the states
    every 100 steps."""
    m = host.me(b"t")
    host.initialize(m, {"scenario": scenario, **(PAPER_DISTURBANCE if disturbed else {})})
    flags = [C.c_bool() for _ in range(5)]
    assert host.f["fmi3UpdateDiscreteStates"](m, *(C.byref(x) for x in flags), C.byref(C.c_double())) == OK
    assert host.f["fmi3EnterContinuousTimeMode"](m) == OK
    x, dx = (C.c_double * N_STATES)(), (C.c_double * N_STATES)()
    enter, stop = C.c_bool(), C.c_bool()
    assert host.f["fmi3GetContinuousStates"](m, x, N_STATES) == OK
    rows = []
    for i in range(steps):
        assert host.f["fmi3GetContinuousStateDerivatives"](m, dx, N_STATES) == OK
        for k in range(N_STATES):
            x[k] += h * dx[k]
        assert host.f["fmi3SetTime"](m, (i + 1) * h) == OK
        assert host.f["fmi3SetContinuousStates"](m, x, N_STATES) == OK
        assert host.f["fmi3CompletedIntegratorStep"](m, True, C.byref(enter), C.byref(stop)) == OK
        if i % 100 == 99:
            rows.append(tuple(x))
    host.f["fmi3FreeInstance"](m)
    return rows


@pytest.mark.parametrize("run_one", [_run_cs, _run_me], ids=["co-simulation", "model exchange"])
def test_eight_threads_match_one_thread(host, run_one):
    configs = [(("circle", "sinusoid")[k % 2], k % 4 >= 2) for k in range(8)]
    serial = [run_one(host, *cfg) for cfg in configs]
    results = [None] * 8

    def worker(k):
        results[k] = run_one(host, *configs[k])

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == serial
    assert len({r[-1] for r in serial}) == 4


def test_fmi2_and_fmi3_instances_of_one_library_side_by_side(host, lib3):
    """An FMI 2.0 and an FMI 3.0 instance of the same library stepped in
    turn give the same numbers, bit for bit, and the FMI 2.0 one logs
    nothing."""
    f2 = fmi2.bind(host.lib)
    seen = []
    cb = fmi2.Callbacks(
        fmi2.LOGGER(lambda env, name, status, cat, msg: seen.append((status, msg.decode()))), None, None, None, None
    )
    a = f2["fmi2Instantiate"](b"two", 1, fmi2.GUID, None, C.byref(cb), 0, 0)
    assert a
    assert f2["fmi2SetupExperiment"](a, 0, 0.0, 0.0, 0, 0.0) == 0
    assert f2["fmi2EnterInitializationMode"](a) == 0
    assert f2["fmi2ExitInitializationMode"](a) == 0
    b = host.cs(b"three")
    host.initialize(b)
    vrs2 = (C.c_uint * len(OUT))(*(fmi2.VR[n] for n in OUT))
    out2 = (C.c_double * len(OUT))()
    for k in range(50):
        assert f2["fmi2DoStep"](a, k * 1.0, 1.0, 1) == 0
        assert f2["fmi2GetReal"](a, vrs2, len(OUT), out2) == 0
        assert run(host, b, k * 1.0, k + 1.0) == list(out2)
    assert not seen, seen
    f2["fmi2FreeInstance"](a)
    host.f["fmi3FreeInstance"](b)


def test_valgrind_1000_cycles_lose_nothing(lib3, vehicle_leak_defines, valgrind_cycles):
    """tests/leak/host3.c: co-simulation and model exchange of the
    compensated law under a current that changes between steps, states
    saved, serialized, corrupted and restored, bad values refused, 1000
    times under valgrind."""
    assert [VR[n] for n in PAPER_DISTURBANCE] == [VR["tau_dis_u"] + i for i in range(3)]
    assert VARIABLES[VR["controller"]].type == "Int32"  # set by fmi3SetInt32
    assert CAUSALITY[VR["x"]] == "output"
    valgrind_cycles("host3.c", vehicle_leak_defines, lib3, TOKEN.decode(), cflags=("-Wextra", "-Werror"))
