"""The FMI 3.0 FMU, dist/AuvTracking-fmi3.fmu (docs/fmi3.md), through FMPy:
FMPy's validation and the FMU Manipulation Toolbox's check are clean; it
ships the FMI 2.0 FMU's binaries; co-simulation of the paper's four cases,
the compensated law and a waypoint mission gives the FMI 2.0 FMU's outputs
bit for bit; model exchange with CVode and Euler follows co-simulation
within the FMI 2.0 tests' margins, through the time event at the end of the
acceleration phase; FMU states round-trip through their serialization; a
refused value is named through FMI 3.0's log callback."""

import itertools
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu
from lxml import etree

from auvtools.fmi.cases import PAPER_CASES, PAPER_DISTURBANCE
from auvtools.fmi.selectors import Selectors
from auvtools.fmi.session import simulate

STOP = 500.0
# The paper's four cases and the compensated law on both, undisturbed and disturbed.
CASES = {
    **PAPER_CASES,
    **{
        f"{shape}{'_disturbed' if dis else ''}_compensated": {
            "scenario": shape,
            "controller": "compensated",
            **(PAPER_DISTURBANCE if dis else {}),
        }
        for shape in ("circle", "sinusoid")
        for dis in (False, True)
    },
}
TRACKED = ["x", "y", "pos_error", "heading_error"]

# The FMU's messages, (status, category, text), through FMI 3.0's callback:
# one for the module, alive as long as the instances that call it.
_MESSAGES = []
_LOG = fmi3LogMessageCallback(lambda env, status, cat, msg: _MESSAGES.append((status, cat.decode(), msg.decode())))


def _outputs(fmu_path):
    """The names of every Float64/Real, Int32/Integer and Boolean output."""
    md = read_model_description(fmu_path)
    return [v.name for v in md.modelVariables if v.causality == "output" and v.type != "String"]


def test_validate_fmu_reports_no_problem(fmu3_path):
    assert validate_fmu(fmu3_path) == []
    md = read_model_description(fmu3_path)
    assert md.fmiVersion == "3.0"
    assert md.coSimulation is not None and md.modelExchange is not None
    assert md.coSimulation.modelIdentifier == md.modelExchange.modelIdentifier == "AuvTracking"
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert not md.coSimulation.hasEventMode
    assert not md.coSimulation.providesIntermediateUpdate
    assert not md.coSimulation.mightReturnEarlyFromDoStep
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.numberOfContinuousStates == 15
    time = [v for v in md.modelVariables if v.causality == "independent"]
    assert [v.name for v in time] == ["time"]
    assert {v.type for v in md.modelVariables} == {"Float64", "Int32", "Boolean", "String"}


def test_fmutool_check_passes(fmu3_path):
    out = subprocess.run(
        [str(pathlib.Path(sys.executable).parent / "fmutool"), "-input", fmu3_path, "-check"],
        capture_output=True,
        text=True,
        check=True,
    )
    text = out.stdout + out.stderr
    assert "compliant with FMI-3.0" in text, text
    assert "No semantic error" in text, text


def test_same_variables_units_and_binaries_as_the_fmi2_fmu(fmu_path, fmu3_path):
    """One table, one library: every FMI 2.0 variable is in the FMI 3.0
    description with its value reference, causality, variability, unit,
    display unit and start; the binaries are the same bytes."""
    fmi2 = {v.name: v for v in read_model_description(fmu_path).modelVariables}
    fmi3 = {v.name: v for v in read_model_description(fmu3_path).modelVariables if v.causality != "independent"}
    assert fmi2.keys() == fmi3.keys()
    types = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "String": "String"}
    for name, a in fmi2.items():
        b = fmi3[name]
        assert (b.valueReference, b.causality, b.variability, b.type) == (
            a.valueReference,
            a.causality,
            a.variability,
            types[a.type],
        ), name
        assert (b.unit, b.displayUnit, b.start) == (a.unit, a.displayUnit, a.start), name
    with zipfile.ZipFile(fmu_path) as z2, zipfile.ZipFile(fmu3_path) as z3:
        pairs = [
            ("binaries/linux64/AuvTracking.so", "binaries/x86_64-linux/AuvTracking.so"),
            ("binaries/win64/AuvTracking.dll", "binaries/x86_64-windows/AuvTracking.dll"),
        ]
        shipped = [(a, b) for a, b in pairs if a in z2.namelist()]
        assert shipped, z2.namelist()
        for a, b in shipped:
            assert z2.read(a) == z3.read(b), b
        assert "terminalsAndIcons/terminalsAndIcons.xml" in z3.namelist()


def test_terminals_are_the_osp_groups(fmu3_path):
    """The terminals valid against the standard's schema (FMPy ships it),
    named and grouped as the OSP model description's groups."""
    with zipfile.ZipFile(fmu3_path) as z:
        text = z.read("terminalsAndIcons/terminalsAndIcons.xml").decode()
    schema = etree.XMLSchema(
        etree.parse(str(pathlib.Path(fmpy.__file__).parent / "schema" / "fmi3" / "fmi3TerminalsAndIcons.xsd"))
    )
    assert schema.validate(etree.fromstring(text.encode())), schema.error_log
    md = read_model_description(fmu3_path)
    names = {v.name for v in md.modelVariables}
    terminals = {
        t.get("name"): [m.get("variableName") for m in t.findall("TerminalMemberVariable")]
        for t in ET.fromstring(text).find("Terminals")
    }
    assert terminals["position_3dof"] == ["x", "y", "psi"]
    assert terminals["velocity_3dof"] == ["u", "v", "r"]
    assert terminals["disturbance_3dof"] == ["tau_dis_u", "tau_dis_v", "tau_dis_r"]
    assert terminals["current"] == ["current_speed", "current_direction"]
    if "x_ref" in names:
        assert terminals["reference"][:8] == [
            "x_ref",
            "y_ref",
            "vx_ref",
            "vy_ref",
            "ax_ref",
            "ay_ref",
            "jx_ref",
            "jy_ref",
        ]
        assert terminals["reference"][8:] == [n for n in ("sx_ref", "sy_ref") if n in names]
    for members in terminals.values():
        assert set(members) <= names


@pytest.mark.parametrize("name", CASES)
def test_cosimulation_is_the_fmi2_fmu_bit_for_bit(fmu_path, fmu3_path, name):
    out = _outputs(fmu_path)
    a = simulate(fmu_path, stop_time=STOP, output_interval=1.0, start_values=CASES[name], output=out)
    b = simulate(fmu3_path, stop_time=STOP, output_interval=1.0, start_values=CASES[name], output=out)
    assert np.array_equal(a["time"], b["time"])
    differ = [k for k in out if not np.array_equal(a[k], b[k])]
    assert differ == [], differ
    print(f"{name}: {len(out)} outputs at {len(a)} points identical; final pos_error {b['pos_error'][-1]:.6e} m")


def _steady(res):
    """Median position error and |heading error| over the last 100 s."""
    s = res["time"] >= STOP - 100.0
    return np.median(res["pos_error"][s]), np.median(np.abs(res["heading_error"][s]))


@pytest.mark.parametrize("name", CASES)
def test_model_exchange_follows_cosimulation(fmu3_path, name):
    """CVode at rtol 1e-8 and Euler at co-simulation's 0.01 s, with the
    margins of tests/test_model_exchange.py; the time event at the end of
    the acceleration phase (50 s) gives CVode's results two samples there."""
    start = CASES[name]
    cs = simulate(fmu3_path, stop_time=STOP, output_interval=1.0, start_values=start, output=TRACKED)
    cv = simulate(
        fmu3_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-8,
        stop_time=STOP,
        output_interval=1.0,
        start_values=start,
        output=TRACKED,
    )
    eu = simulate(
        fmu3_path,
        fmi_type="ModelExchange",
        solver="Euler",
        step_size=0.01,
        stop_time=STOP,
        output_interval=0.01,
        start_values=start,
        output=TRACKED,
    )
    (cs_pos, cs_head), (cv_pos, cv_head), (eu_pos, _) = _steady(cs), _steady(cv), _steady(eu)
    gap = max(np.abs(np.interp(cs["time"], cv["time"], cv[k]) - cs[k]).max() for k in ("x", "y"))
    print(
        f"{name}: steady pos_error CS {cs_pos:.3e} m, CVode {cv_pos:.3e} m, Euler {eu_pos:.3e} m; "
        f"CVode's largest |x, y| gap {gap:.3e} m"
    )
    assert np.count_nonzero(cv["time"] == 50.0) == 2
    assert gap < 1e-3
    assert abs(cv_head - cs_head) <= 0.01 * cs_head
    undisturbed = "tau_dis_u" not in start
    if undisturbed:
        assert cv_pos <= 1e-6 and eu_pos <= 2e-3
    else:
        assert abs(cv_pos - cs_pos) <= 0.01 * cs_pos
        if start["controller"] == "compensated":
            assert eu_pos <= 2e-3 and abs(eu_pos - cs_pos) <= 1e-3
        else:
            assert abs(eu_pos - cs_pos) <= 0.01 * cs_pos


# Each instance from its own extracted copy: extracting over a loaded library
# would change the code under the running instance.
_EXTRACTED = itertools.count()


def _instance(fmu_path, tmp_path, kind=FMU3Slave, **instantiate):
    """An instance of `kind` logging into _MESSAGES, its value references
    and selectors."""
    md = read_model_description(fmu_path)
    unzipdir = extract(fmu_path, str(tmp_path / f"fmu3-{next(_EXTRACTED)}"))
    fmu = kind(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="AuvTracking", instanceName="fmi3")
    fmu.instantiate(logMessage=_LOG, **instantiate)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr, Selectors.from_model_description(md)


@pytest.mark.parametrize("start_time,accel_time", [(0.0, 50.0), (10.0, 30.0)])
def test_the_time_event_is_reported_by_update_discrete_states(fmu3_path, tmp_path, start_time, accel_time):
    fmu, vr, _ = _instance(fmu3_path, tmp_path, FMU3Model)
    assert (fmu.getNumberOfContinuousStates(), fmu.getNumberOfEventIndicators()) == (15, 0)
    fmu.enterInitializationMode(startTime=start_time)
    fmu.setFloat64([vr["accel_time"]], [accel_time])
    fmu.exitInitializationMode()
    # (discreteStatesNeedUpdate, terminate, nominalsChanged, valuesChanged, nextEventTimeDefined, nextEventTime)
    info = fmu.updateDiscreteStates()
    assert info[:5] == (False, False, False, False, True) and info[5] == start_time + accel_time
    fmu.enterContinuousTimeMode()
    fmu.setTime(start_time + accel_time)
    assert fmu.getFloat64([vr["time"]]) == [start_time + accel_time]  # the independent variable
    fmu.enterEventMode()
    assert fmu.updateDiscreteStates()[4] is False  # passed: no further event
    _refused(fmu.enterEventMode, "fmi3EnterEventMode: Illegal call sequence (instance is in state EventMode")
    fmu.terminate()
    fmu.freeInstance()


MISSION = "0, 0; 60, 0; 60, 40; 0, 40"


def test_a_mission_by_string_and_int32_scenario_is_the_fmi2_fmu_bit_for_bit(fmu_path, fmu3_path, tmp_path):
    start = {"scenario": "waypoints", "controller": "backstepping", "waypoints": MISSION}
    out = ["x", "y", "pos_error", "leg", "saturated"]
    a = simulate(fmu_path, stop_time=300.0, output_interval=1.0, start_values=start, output=out)
    b = simulate(fmu3_path, stop_time=300.0, output_interval=1.0, start_values=start, output=out)
    assert all(np.array_equal(a[k], b[k]) for k in out)
    assert list(np.unique(b["leg"])) == [1, 2, 3]
    # The same through the getters: fmi3SetString, fmi3SetInt32, fmi3GetString, fmi3GetInt32.
    fmu, vr, sel = _instance(fmu3_path, tmp_path)
    fmu.enterInitializationMode()
    fmu.setInt32([vr["scenario"]], [sel.value("scenario", "waypoints")])
    fmu.setString([vr["waypoints"]], [MISSION])
    fmu.exitInitializationMode()
    assert fmu.getString([vr["waypoints"]]) == [MISSION]
    assert fmu.getInt32([vr["scenario"]]) == [sel.value("scenario", "waypoints")]
    t = 0.0
    while t < 100.0:
        fmu.doStep(t, 1.0)
        t += 1.0
    assert fmu.getInt32([vr["leg"]]) == [int(b["leg"][b["time"] == 100.0][0])]
    assert fmu.getFloat64([vr["time"], vr["x"]])[0] == 100.0
    assert fmu.getFloat64([vr["x"]]) == [b["x"][b["time"] == 100.0][0]]
    assert fmu.getBoolean([vr["saturated"]]) == [bool(b["saturated"][b["time"] == 100.0][0])]
    fmu.terminate()
    fmu.freeInstance()


def test_fmu_state_round_trips_through_its_serialization(fmu3_path, tmp_path):
    """Saved at 20 s, serialized, deserialized into a second instance and
    resumed: the 20 s after are those of the first instance, bit for bit;
    and so are 40 s after fmi3Reset."""
    a, vr, _ = _instance(fmu3_path, tmp_path)
    a.enterInitializationMode()
    a.exitInitializationMode()
    for k in range(20):
        a.doStep(float(k), 1.0)
    state = a.getFMUState()
    data = a.serializeFMUState(state)
    for k in range(20, 40):
        a.doStep(float(k), 1.0)
    names = ["x", "y", "psi", "n_p", "n_s"]
    expected = a.getFloat64([vr[n] for n in names])
    b = FMU3Slave(guid=a.guid, unzipDirectory=a.unzipDirectory, modelIdentifier="AuvTracking", instanceName="b")
    b.instantiate(logMessage=_LOG)
    b.setFMUState(b.deserializeFMUState(data))
    event, terminate, early, last = b.doStep(20.0, 1.0)
    assert (event, terminate, early, last) == (False, False, False, 21.0)
    for k in range(21, 40):
        b.doStep(float(k), 1.0)
    assert b.getFloat64([vr[n] for n in names]) == expected
    a.setFMUState(state)
    a.freeFMUState(state)
    # fmi3Reset: start values again, and the same 40 s.
    a.reset()
    a.enterInitializationMode()
    a.exitInitializationMode()
    for k in range(40):
        a.doStep(float(k), 1.0)
    assert a.getFloat64([vr[n] for n in names]) == expected
    for fmu in (a, b):
        fmu.terminate()
        fmu.freeInstance()


def _refused(call, *words):
    """`call` fails with fmi3Error and FMI 3.0's callback names each word
    at error status in logStatusError."""
    before = len(_MESSAGES)
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == 3
    logged = [m for m in _MESSAGES[before:] if m[0] == 3]
    text = " ".join(m[2] for m in logged)
    assert logged and all(m[1] == "logStatusError" for m in logged), logged
    for w in words:
        assert w in text, (w, text)
    return text


def test_refusals_name_the_function_the_variable_and_the_value(fmu3_path, tmp_path):
    fmu, vr, _ = _instance(fmu3_path, tmp_path)
    fmu.enterInitializationMode()
    print(_refused(lambda: fmu.setFloat64([vr["m"]], [-39.0]), "fmi3SetFloat64", "m = -39 refused"))
    _refused(lambda: fmu.setInt32([vr["scenario"]], [99]), "fmi3SetInt32", "scenario")
    _refused(lambda: fmu.setFloat64([vr["x"]], [1.0]), "fmi3SetFloat64", "x", "output")
    _refused(lambda: fmu.setFloat64([9999], [1.0]), "unknown value reference 9999")
    _refused(
        lambda: fmu.setFloat64([vr["time"]], [1.0]),
        "fmi3SetFloat64: value reference 10000 is the independent variable time",
    )
    _refused(lambda: fmu.setString([vr["waypoints"]], ["0, 0; 1, x"]), "fmi3SetString", "waypoints")
    _refused(lambda: fmu.getFloat32([vr["m"]]), "fmi3GetFloat32", "m", "Float64", "no Float32 variables")
    _refused(lambda: fmu.getInt32([vr["m"]]), "fmi3GetInt32: value reference 8 (m) is a Float64, not a Int32")
    # Refused capabilities, each with its flag.
    _refused(lambda: fmu.enterStepMode(), "fmi3EnterStepMode", "hasEventMode = false")
    _refused(lambda: fmu.getClock([0]), "fmi3GetClock", "no Clock variables")
    _refused(lambda: fmu.enterConfigurationMode(), "fmi3EnterConfigurationMode", "structural parameters")
    _refused(lambda: fmu.getOutputDerivatives([vr["x"]], [1]), "maxOutputDerivativeOrder = 0")
    _refused(
        lambda: fmu.getDirectionalDerivative([vr["x"]], [vr["m"]], [1.0]), "providesDirectionalDerivatives = false"
    )
    # The instance is unharmed by any of them.
    fmu.exitInitializationMode()
    _refused(lambda: fmu.enterEventMode(), "fmi3EnterEventMode: Illegal call sequence (instance is in state StepMode")
    fmu.doStep(0.0, 1.0)
    m = next(v for v in read_model_description(fmu3_path).modelVariables if v.name == "m")
    assert fmu.getFloat64([vr["m"]]) == [float(m.start)]
    fmu.terminate()
    fmu.freeInstance()


def test_event_mode_in_cosimulation_is_refused_at_instantiation(fmu3_path, tmp_path):
    before = len(_MESSAGES)
    with pytest.raises(Exception, match="Failed to instantiate"):
        _instance(fmu3_path, tmp_path, eventModeUsed=True)
    text = " ".join(m[2] for m in _MESSAGES[before:])
    assert "fmi3InstantiateCoSimulation: eventModeUsed = true" in text and "hasEventMode = false" in text, text
    # Nor can variables be required for an intermediate update it does not have.
    before = len(_MESSAGES)
    with pytest.raises(Exception, match="Failed to instantiate"):
        _instance(fmu3_path, tmp_path, requiredIntermediateVariables=[0])
    text = " ".join(m[2] for m in _MESSAGES[before:])
    assert "requiredIntermediateVariables names variables" in text and "providesIntermediateUpdate = false" in text, (
        text
    )
    # An early return allowed is not taken, and nothing else changes.
    fmu, vr, _ = _instance(fmu3_path, tmp_path, earlyReturnAllowed=True)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    assert fmu.doStep(0.0, 0.5) == (False, False, False, 0.5)
    fmu.terminate()
    fmu.freeInstance()


def test_start_values_read_before_initialization_and_nothing_set_after_termination(fmu3_path, tmp_path):
    """FMI 3.0's masks: the start values can be read in Instantiated (FMI 2.0
    refuses it) and are the model description's; after fmi3Terminate a set
    is refused as a call sequence and the results stay readable."""
    md = read_model_description(fmu3_path)
    fmu, vr, _ = _instance(fmu3_path, tmp_path)
    starts = {
        v.name: float(v.start)
        for v in md.modelVariables
        if v.type == "Float64" and v.start is not None and v.causality in ("parameter", "input")
    }
    assert len(starts) > 40
    assert fmu.getFloat64([vr[n] for n in starts]) == list(starts.values())
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 2.0)
    x = fmu.getFloat64([vr["x"]])
    fmu.terminate()
    _refused(lambda: fmu.setFloat64([vr["tau_dis_u"]], [3.0]), "fmi3SetFloat64: Illegal call sequence", "Terminated")
    assert fmu.getFloat64([vr["x"]]) == x != [starts.get("x", 0.0)]
    fmu.freeInstance()
    me, _, _ = _instance(fmu3_path, tmp_path, FMU3Model)
    nominals = (fmpy.fmi3.fmi3Float64 * 15)()
    _refused(
        lambda: me.getNominalsOfContinuousStates(nominals, 15),
        "fmi3GetNominalsOfContinuousStates",
        "Illegal call sequence",
        "Instantiated",
    )
    me.freeInstance()


def test_a_type_without_variables_counts_its_values_too(fmu3_path, tmp_path):
    """fmi3GetUInt64 and the other getters and setters of types the FMU has
    no variables of accept none, but refuse nValues other than
    nValueReferences like those of its own types."""
    import ctypes as C

    from auvtools.fmi.fmi3 import ERROR, Host

    lib = pathlib.Path(extract(fmu3_path, str(tmp_path / "absent"))) / "binaries" / "x86_64-linux" / "AuvTracking.so"
    host = Host(lib)
    c = host.cs()
    values = (C.c_uint64 * 2)()
    assert host.f["fmi3GetUInt64"](c, None, 0, values, 0) == 0
    assert host.f["fmi3GetUInt64"](c, None, 0, values, 1) == ERROR
    assert "fmi3GetUInt64: nValues = 1 differs from nValueReferences = 0" in host.errors_since(0)
    assert host.f["fmi3SetFloat32"](c, None, 0, (C.c_float * 1)(), 1) == ERROR
    # Nothing else changed: the instance initializes and steps.
    host.initialize(c)
    assert host.step(c, 0.0, 0.5)[0] == 0
    host.f["fmi3FreeInstance"](c)
