"""Model exchange of the packaged FMU through FMPy: the model description
declares both interfaces, FMPy's CVode and fixed-step Euler integrate the
paper's cases close to co-simulation, the end of the acceleration phase is
a time event, and a violated margin stops the run with co-simulation's
message."""

import ctypes
import re

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.validation import validate_fmu

from auvtools.fmi.cases import PAPER_DISTURBANCE as DISTURBANCE
from auvtools.fmi.session import simulate

STOP = 500.0
CASES = [
    (
        f"{shape}{', disturbed' if dis else ''}, {law}",
        {"scenario": shape, "controller": law, **(DISTURBANCE if dis else {})},
    )
    for law in ("backstepping", "compensated")
    for shape in ("circle", "sinusoid")
    for dis in (False, True)
]
STATES = ["x", "y", "psi", "u", "v", "r", "delta", "z_u", "z_v", "z_r", "b_u", "b_v", "b_r", "c_x", "c_y"]


def _steady(res):
    """Median position error and median |heading error| over the last 100 s
    (the median: CVode's error at 1e-8 comes and goes with its steps)."""
    s = res["time"] >= STOP - 100.0
    return np.median(res["pos_error"][s]), np.median(np.abs(res["heading_error"][s]))


def _cosimulation(fmu_path, start):
    return simulate(
        fmu_path,
        stop_time=STOP,
        output_interval=1.0,
        start_values=start,
        output=["x", "y", "pos_error", "heading_error"],
    )


def _undisturbed(start):
    """Cases whose steady error is zero in exact arithmetic: no disturbance.
    (With its default estimate of a current, the compensated law leaves
    about a millimetre under the paper's disturbance, 5.4e-4 m on the circle
    and 1.2e-3 m on the sinusoid (medians of the last 100 s): until the
    heading has turned, it takes part of the body force for a current.)"""
    return "tau_dis_u" not in start


def test_model_description_declares_both_interfaces_and_fifteen_states(fmu_path):
    assert validate_fmu(fmu_path) == []
    md = read_model_description(fmu_path)
    assert md.coSimulation is not None and md.modelExchange is not None
    assert md.coSimulation.modelIdentifier == md.modelExchange.modelIdentifier == "AuvTracking"
    assert md.numberOfEventIndicators == 0
    assert md.numberOfContinuousStates == 15
    assert [d.variable.name for d in md.derivatives] == [f"der_{s}" for s in STATES]
    assert [d.variable.derivative.name for d in md.derivatives] == STATES
    for d in md.derivatives:
        state = d.variable.derivative
        assert state.variability == "continuous" and state.causality in ("output", "local")
        assert float(state.nominal) > 0


@pytest.mark.parametrize("name,start", CASES, ids=[c[0] for c in CASES])
def test_cvode_matches_cosimulation(fmu_path, name, start):
    me = simulate(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-8,
        stop_time=STOP,
        output_interval=1.0,
        start_values=start,
        output=["x", "y", "pos_error", "heading_error"],
    )
    cs = _cosimulation(fmu_path, start)
    (me_pos, me_head), (cs_pos, cs_head) = _steady(me), _steady(cs)
    # The event at the end of the acceleration phase adds a sample at 50 s.
    gap = max(np.abs(np.interp(cs["time"], me["time"], me[k]) - cs[k]).max() for k in ("x", "y"))
    print(
        f"{name}: steady pos_error ME {me_pos:.3e} m, CS {cs_pos:.3e} m; heading ME {me_head:.3e}, "
        f"CS {cs_head:.3e} rad; largest |x, y| difference {gap:.3e} m"
    )
    assert np.count_nonzero(me["time"] == 50.0) == 2  # before and after the event
    if _undisturbed(start):
        assert me_pos <= 1e-6
    else:
        assert abs(me_pos - cs_pos) <= 0.01 * cs_pos
    # The vehicle crabs: the steady heading error is not zero.
    assert abs(me_head - cs_head) <= 0.01 * cs_head
    assert gap < 1e-3


@pytest.mark.parametrize("name,start", CASES, ids=[c[0] for c in CASES])
def test_cvode_at_a_tight_tolerance_runs_through_the_straight_start(fmu_path, name, start):
    """At rtol 1e-10 CVode's corrector leaves delta at about 1e-24 rad on the
    straight start, where the disturbance drives the denominator of eq. (6)
    through zero; the law takes that for the exact 0 it is (it stopped the
    disturbed cases with the compensated law at t = 1.1 s before), and the
    steady errors are those of co-simulation."""
    me = simulate(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        stop_time=STOP,
        output_interval=1.0,
        start_values=start,
        output=["x", "y", "pos_error", "heading_error"],
    )
    assert me["time"][-1] == STOP
    me_pos, _ = _steady(me)
    print(f"{name}: steady pos_error ME (rtol 1e-10) {me_pos:.3e} m")
    if _undisturbed(start):
        assert me_pos <= 1e-7
    else:
        cs_pos, _ = _steady(_cosimulation(fmu_path, start))
        assert abs(me_pos - cs_pos) <= 1e-4 * cs_pos, (me_pos, cs_pos)


@pytest.mark.parametrize("name,start", CASES, ids=[c[0] for c in CASES])
def test_fixed_step_euler_follows_cosimulation(fmu_path, name, start):
    """FMPy's Euler takes one step per output interval: 0.01 s, co-simulation's own step."""
    me = simulate(
        fmu_path,
        fmi_type="ModelExchange",
        solver="Euler",
        step_size=0.01,
        stop_time=STOP,
        output_interval=0.01,
        start_values=start,
        output=["x", "y", "pos_error", "heading_error"],
    )
    cs = _cosimulation(fmu_path, start)
    (me_pos, me_head), (cs_pos, _) = _steady(me), _steady(cs)
    print(f"{name}: Euler steady pos_error {me_pos:.3e} m (CS {cs_pos:.3e} m), heading {me_head:.3e} rad")
    if _undisturbed(start):
        assert me_pos <= 2e-3
    elif start["controller"] == "compensated":
        # The law's millimetre is of the size of Euler's first-order error
        # at 0.01 s (measured 7.6e-4 m against 5.4e-4 m on the circle,
        # 1.09e-3 m against 1.25e-3 m on the sinusoid).
        assert me_pos <= 2e-3 and abs(me_pos - cs_pos) <= 1e-3
    else:
        assert abs(me_pos - cs_pos) <= 0.01 * cs_pos


def _instance(fmu_path, tmp_path):
    md = read_model_description(fmu_path)
    unzipdir = extract(fmu_path, str(tmp_path / "fmu"))
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="AuvTracking", instanceName="me")
    fmu.instantiate(loggingOn=False, callbacks=None)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return fmu, vr


@pytest.mark.parametrize("start_time,accel_time", [(0.0, 50.0), (10.0, 30.0)])
def test_the_end_of_the_acceleration_phase_is_a_time_event(fmu_path, tmp_path, start_time, accel_time):
    fmu, vr = _instance(fmu_path, tmp_path)
    fmu.setupExperiment(startTime=start_time)
    fmu.enterInitializationMode()
    fmu.setReal([vr["accel_time"]], [accel_time])
    fmu.exitInitializationMode()
    info = fmu.newDiscreteStates()
    # (newDiscreteStatesNeeded, terminate, nominalsChanged, valuesChanged, nextEventTimeDefined, nextEventTime)
    assert info[0] == 0 and info[1] == 0 and info[4] == 1 and info[5] == start_time + accel_time
    fmu.enterContinuousTimeMode()
    fmu.setTime(start_time + accel_time)
    fmu.enterEventMode()
    assert fmu.newDiscreteStates()[4] == 0  # passed: no further event
    fmu.terminate()
    fmu.freeInstance()


# A logger that lives as long as this module, passed without FMPy's logger
# proxy (whose single process-wide target would dangle once a callback made
# for one run is freed; see auvtools.fmi.session): the FMU passes its text
# as the format, with every % doubled and no argument.
_MESSAGES = []
_LOGGER = fmi2CallbackLoggerTYPE(
    lambda env, name, status, cat, msg: _MESSAGES.append((status, cat.decode(), msg.decode()))
)
_CALLBACKS = fmi2CallbackFunctions()
_CALLBACKS.logger = _LOGGER


def _first_failure(fmu_path, tmp_path, kind):
    """The status, the status returned and the log category, and the message
    of the first failed call of the 60 s circle with the printed gain
    K2 = 2, stepped by 0.01 s (fmi2DoStep, or explicit Euler on
    fmi2GetDerivatives)."""
    md = read_model_description(fmu_path)
    unzipdir = extract(fmu_path, str(tmp_path / kind))
    cls = FMU2Slave if kind == "cs" else FMU2Model
    fmu = cls(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="AuvTracking", instanceName=kind)
    fmu.instantiate(callbacks=_CALLBACKS)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr["K2"]], [2.0])
    fmu.exitInitializationMode()
    del _MESSAGES[:]
    h = 0.01
    try:
        if kind == "cs":
            for k in range(6000):
                fmu.doStep(k * h, h)
        else:
            fmu.enterContinuousTimeMode()
            nx = md.numberOfContinuousStates
            x, dx = np.zeros(nx), np.zeros(nx)
            px = x.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
            pdx = dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
            fmu.getContinuousStates(px, nx)
            for k in range(6000):
                fmu.getDerivatives(pdx, nx)
                x += h * dx
                fmu.setTime((k + 1) * h)
                fmu.setContinuousStates(px, nx)
    except FMICallException as e:
        returned = e.status
    else:
        pytest.fail(f"{kind}: no failure")
    finally:
        fmu.freeInstance()
    status, category, message = _MESSAGES[-1]
    assert status == returned
    return status, category, message


def test_a_violated_margin_stops_model_exchange_with_the_message_of_cosimulation(fmu_path, tmp_path):
    """The printed gain K2 = 2 violates D_r during the acceleration phase:
    RK4's stages and Euler's steps reach the bound at slightly different
    times, and each message names its call; the reason is the core's.
    Co-simulation's step is an error (rolled back); model exchange's
    derivatives are discarded (fmi2Discard: the standard's advice to a
    solver is a smaller step), each logged in its status category."""
    (cs_status, cs_category, cs), (me_status, me_category, me) = (
        _first_failure(fmu_path, tmp_path, "cs"),
        _first_failure(fmu_path, tmp_path, "me"),
    )
    print(cs, me, sep="\n")
    assert (cs_status, cs_category) == (3, "logStatusError")
    assert (me_status, me_category) == (2, "logStatusDiscard")
    assert cs.startswith("fmi2DoStep: controller margin D_r")
    assert me.startswith("fmi2GetDerivatives: controller margin D_r")

    def reason(m):
        return re.sub(r"-?[\d.]+", "#", m.split(": controller margin", 1)[1].split(" (scenario time;")[0])

    assert reason(cs) == reason(me)
    assert "(scenario time; the derivatives at t = " in me


def test_a_thruster_at_its_limit_is_a_warning_in_both_interfaces(fmu_path, capfd):
    """The disturbed sinusoid with clipped thrust reaches the rating in the
    turn at 50 s: fmi2DoStep, and in model exchange
    fmi2CompletedIntegratorStep (which the model description therefore
    declares needed, so that FMPy calls it), return fmi2Warning once, with
    the same message, at the first point where a thruster is at its limit."""
    start = {"scenario": "sinusoid", "saturate": True, **DISTURBANCE}
    found = {}
    for kind in ("CoSimulation", "ModelExchange"):
        res = simulate(
            fmu_path,
            fmi_type=kind,
            relative_tolerance=1e-8,
            stop_time=60.0,
            output_interval=0.01,
            start_values=start,
            output=["saturated"],
        )
        out = capfd.readouterr().out
        found[kind] = [float(t) for t in re.findall(r"a thruster reached max_thrust at t = ([\d.]+)", out)]
        first = res["time"][res["saturated"]][0]
        assert found[kind] == [pytest.approx(first, abs=1e-9)], (kind, out)
    print(found)
    assert read_model_description(fmu_path).modelExchange.needsCompletedIntegratorStep
    assert abs(found["CoSimulation"][0] - found["ModelExchange"][0]) <= 0.02
