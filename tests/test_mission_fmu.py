"""The mission FMU, dist/AuvMission.fmu, and its FMI 3.0 twin
dist/AuvMission-fmi3.fmu, each test run against both: it validates, its
outputs are the vehicle FMU's own reference bit for bit (x_ref, y_ref,
psi_d, leg against the vehicle's x_d, y_d, psi_d, leg, stepped together at
0.01 s), `done` turns true at the step the reference passes the last
waypoint and not before, and bad waypoints are refused with the core's
message."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi3 import FMU3Model, FMU3Slave, fmi3LogMessageCallback
from fmpy.validation import validate_fmu

from auvtools.fmi.selectors import Selectors
from auvtools.fmi.session import Session
from auvtools.fmi.stepping import record

STEP = 0.01
# A mission of three waypoints: east 60 m, then north 40 m.
L_MISSION = "0, 0; 60, 0; 60, 40"
MISSION3 = pathlib.Path(__file__).resolve().parent.parent / "dist" / "AuvMission-fmi3.fmu"


@pytest.fixture(scope="session", params=["2.0", "3.0"])
def mission(request, mission_path):
    """(path, FMI version) of the mission FMU under each standard: `make
    fmu` writes dist/AuvMission-fmi3.fmu with dist/AuvMission.fmu."""
    if request.param == "2.0":
        return mission_path, "2.0"
    assert MISSION3.exists(), f"{MISSION3} is missing: run `make fmu`"
    return str(MISSION3), "3.0"


class Session3:
    """One co-simulation instance of an FMI 3.0 FMU with a recording
    logger: what the tests ask of `Session` (FMI 2.0), under FMI 3.0.
    `messages` holds (status, category, text) tuples in arrival order."""

    def __init__(self, fmu_path, name="auv", kind=FMU3Slave, instantiate=True):
        self.md = read_model_description(fmu_path)
        self.selectors = Selectors.from_model_description(self.md)
        self.unzipdir = extract(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.messages = []
        # FMPy passes no instance environment: the session's own callback,
        # alive as long as the instance.
        self._log = fmi3LogMessageCallback(
            lambda env, status, cat, msg: self.messages.append((status, cat.decode(), msg.decode()))
        )
        self.fmu = kind(
            guid=self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        if instantiate:
            self.instantiate()

    def instantiate(self):
        self.fmu.instantiate(logMessage=self._log)

    def start(self, start_values=None, stop=None):
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
        for name, value in (start_values or {}).items():
            self.set(name, value)
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        vr = [self.vr[name]]
        if isinstance(value, str):
            if self.types[name] == "String":
                self.fmu.setString(vr, [value])
                return
            value = self.selectors.value(name, value)
        if isinstance(value, bool):
            self.fmu.setBoolean(vr, [value])
        elif isinstance(value, int):
            self.fmu.setInt32(vr, [value])
        else:
            self.fmu.setFloat64(vr, [float(value)])

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()


def _session(path, version, name):
    return Session(path, name=name) if version == "2.0" else Session3(path, name=name)


def _record(s, names, n, interval, after_step=None):
    """`auvtools.fmi.stepping.record` under either standard: the Reals `names`
    before the first of `n` steps of `interval` (s) and after each."""
    if isinstance(s, Session):
        return record(s, names, n, interval, after_step=after_step)
    vrs = [s.vr[name] for name in names]
    values = np.empty((n + 1, len(names)))
    values[0] = s.fmu.getFloat64(vrs)
    last = 0
    for i in range(n):
        try:
            s.fmu.doStep(currentCommunicationPoint=i * interval, communicationStepSize=interval)
        except FMICallException:
            break
        values[i + 1] = s.fmu.getFloat64(vrs)
        last = i + 1
        if after_step is not None:
            after_step(last)
    return values, last


def test_validate_fmu_reports_no_problem(mission):
    path, _ = mission
    assert validate_fmu(path) == []


def test_fmutool_check_passes(mission):
    path, version = mission
    out = subprocess.run(
        [str(pathlib.Path(sys.executable).parent / "fmutool"), "-input", path, "-check"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    assert f"This FMU seems to be compliant with FMI-{version}." in text, text
    assert "No semantic error" in text, text
    assert "ERROR" not in text, text


# The FMI 2.0 type names of the outputs, as FMI 3.0 names them.
TYPES3 = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


def test_co_simulation_only_with_the_reference_outputs(mission):
    path, version = mission
    md = read_model_description(path)
    assert md.modelExchange is None and md.coSimulation.modelIdentifier == "AuvMission"
    assert md.fmiVersion == version
    outputs = [(v.name, v.unit, v.type) for v in md.modelVariables if v.causality == "output"]
    named = (lambda t: t) if version == "2.0" else TYPES3.get
    assert outputs == [
        (n, u, named(t))
        for n, u, t in [
            ("x_ref", "m", "Real"),
            ("y_ref", "m", "Real"),
            ("vx_ref", "m/s", "Real"),
            ("vy_ref", "m/s", "Real"),
            ("ax_ref", "m/s2", "Real"),
            ("ay_ref", "m/s2", "Real"),
            ("jx_ref", "m/s3", "Real"),
            ("jy_ref", "m/s3", "Real"),
            ("psi_d", "rad", "Real"),
            ("leg", None, "Integer"),
            ("done", None, "Boolean"),
            ("sx_ref", "m/s4", "Real"),
            ("sy_ref", "m/s4", "Real"),
        ]
    ]
    if version == "3.0":
        time = [v for v in md.modelVariables if v.causality == "independent"]
        assert [(v.name, v.valueReference, v.unit) for v in time] == [("time", 10_000, "s")]


def test_the_reference_outputs_are_the_vehicles_inputs_of_the_same_names_and_units(fmu_path, mission):
    path, _ = mission
    vehicle = {v.name: v for v in read_model_description(fmu_path).modelVariables}
    references = [v for v in read_model_description(path).modelVariables if v.name.endswith("_ref")]
    assert len(references) == 10
    # x_ref .. jy_ref and the snap sx_ref, sy_ref.
    for v in references:
        assert vehicle[v.name].causality == "input" and vehicle[v.name].unit == v.unit, v.name
    # And the scenarios are the vehicle's, numbered alike, but external.
    listing = {v.name: v.description for v in read_model_description(path).modelVariables}["scenario"]
    assert vehicle["scenario"].description.startswith(listing + ", 9 external"), listing


def _run(path, start, n, names, flags, version="2.0"):
    """Steps a started session of `path` (FMI `version`) n times by STEP;
    the Reals `names` and the Integer/Boolean `flags` before the first step
    and after each."""
    s = _session(path, version, pathlib.Path(path).stem)
    s.start(start, stop=n * STEP)
    integer = s.fmu.getInteger if version == "2.0" else s.fmu.getInt32
    read = {"leg": integer, "done": s.fmu.getBoolean}
    ints = np.empty((n + 1, len(flags)), dtype=np.int64)

    def flags_at(i):
        ints[i] = [read[f]([s.vr[f]])[0] for f in flags]

    flags_at(0)
    values, taken = _record(s, names, n, STEP, after_step=flags_at)
    assert taken == n, s.errors()
    s.close()
    return values, ints


# (vehicle's start values, mission's, steps, the last waypoint, the last leg's
# direction): the survey past its end (826.7 s), the circle, and a mission
# of the String parameter.
CASES = {
    "survey": ({"scenario": "survey"}, {"scenario": "survey"}, 83_000, (0.0, 100.0), (-1.0, 0.0)),
    "circle": ({"scenario": "circle"}, {"scenario": "circle"}, 20_000, None, None),
    "waypoints": (
        {"scenario": "waypoints", "waypoints": L_MISSION},
        {"scenario": "waypoints", "waypoints": L_MISSION},
        20_000,
        (60.0, 40.0),
        (0.0, 1.0),
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_outputs_are_the_vehicles_reference_bit_for_bit_and_done_at_the_end(fmu_path, mission, case):
    path, version = mission
    vehicle_start, mission_start, n, last, direction = CASES[case]
    auv, auv_leg = _run(fmu_path, vehicle_start, n, ["x_d", "y_d", "psi_d"], ["leg"])
    names = ["x_ref", "y_ref", "psi_d", "vx_ref", "vy_ref"]
    ref, flags = _run(path, mission_start, n, names, ["leg", "done"], version)
    # Bit for bit, at every one of the n + 1 communication points.
    assert np.array_equal(auv.view(np.uint64), ref[:, :3].view(np.uint64))
    assert np.array_equal(auv_leg[:, 0], flags[:, 0])
    # psi_d is the heading of the reference's velocity.
    moving = np.hypot(ref[:, 3], ref[:, 4]) > 0.1
    assert np.allclose(np.arctan2(ref[moving, 4], ref[moving, 3]), ref[moving, 2], atol=1e-12)
    done = flags[:, 1].astype(bool)
    if last is None:
        assert not done.any() and not flags[:, 0].any()
        return
    # done from the first point where the reference is at or past the last
    # waypoint along the last leg, and at every point after it.
    beyond = (ref[:, 0] - last[0]) * direction[0] + (ref[:, 1] - last[1]) * direction[1]
    first = int(np.argmax(done))
    assert done[first:].all() and not done[:first].any()
    assert beyond[first] >= -1e-9 and beyond[first - 1] < 0, (beyond[first - 1], beyond[first])
    assert flags[-1, 0] == flags[:, 0].max() == (12 - 1 if case == "survey" else 2)
    print(f"{case}: done from t = {first * STEP:.2f} s, {beyond[first]:.4f} m past the last waypoint")


@pytest.mark.parametrize("scenario", ["survey", "circle"])
def test_the_snap_is_the_jerks_derivative_but_at_the_joints(mission, scenario):
    """sx_ref, sy_ref against the central difference of jx_ref, jy_ref at
    0.01 s over 900 s: equal within 1e-6 m/s4 at all points but those next
    to a joint of the reference's pieces, where the snap jumps: two points
    at each of the survey's 22 joints (two in its start, two at each of its
    10 turns), the circle's one (the end of the acceleration)."""
    path, version = mission
    s = _session(path, version, "snap")
    s.start({"scenario": scenario}, stop=900.0)
    v, taken = _record(s, ["jx_ref", "jy_ref", "sx_ref", "sy_ref"], 90_000, STEP)
    s.close()
    assert taken == 90_000
    difference = (v[2:, :2] - v[:-2, :2]) / (2 * STEP)
    off = np.abs(difference - v[1:-1, 2:]).max(axis=1) > 1e-6
    print(f"{scenario}: {off.sum()} of {len(off)} points off, max |snap| {np.abs(v[:, 2:]).max():.3g} m/s4")
    assert np.abs(v[:, 2:]).max() > 1e-5
    assert off.sum() <= 2 * (22 if scenario == "survey" else 1)


def test_bad_waypoints_are_refused_with_the_cores_message(mission, expect_error):
    path, version = mission
    s = _session(path, version, "bad")
    if version == "2.0":
        s.fmu.setupExperiment(startTime=0.0)
        s.fmu.enterInitializationMode()
    else:
        s.fmu.enterInitializationMode(startTime=0.0)
    expect_error(
        s,
        lambda: s.set("waypoints", "0,0; 100,abc"),
        'waypoints refused at character 9 (point 2): "abc" is not a number',
    )
    expect_error(s, lambda: s.set("scenario", 9), "scenario = 9 refused: not one of 1..8")
    expect_error(s, lambda: s.set("cruise_speed", 5.0), "cruise_speed = 5 refused: above its maximum 2")
    # Text that parses but a mission the core refuses: at the end of
    # initialization, naming the waypoint.
    s.set("scenario", "waypoints")
    s.set("waypoints", "0, 0; 100, 0; 0, 1")
    text = expect_error(s, s.fmu.exitInitializationMode, "waypoint")
    print(text)
    s.fmu.freeInstance()


def test_model_exchange_is_refused_at_instantiation(mission):
    from fmpy.fmi2 import FMU2Model

    path, version = mission
    if version == "2.0":
        s = Session(path, name="me", instantiate=False)
        model = FMU2Model(guid=s.md.guid, unzipDirectory=s.unzipdir, modelIdentifier="AuvMission", instanceName="me")
        with pytest.raises(Exception, match="Failed to instantiate model"):  # FMPy's, when fmi2Instantiate gives NULL
            model.instantiate(callbacks=s.callbacks)
    else:
        s = Session3(path, name="me", kind=FMU3Model, instantiate=False)
        with pytest.raises(Exception, match="Failed to instantiate FMU"):  # FMPy's, when fmi3Instantiate* gives NULL
            s.instantiate()
    assert any("provides co-simulation only" in m[2] for m in s.messages), s.messages
