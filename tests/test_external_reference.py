"""The external reference (scenario = external, docs/external-reference.md):
driven every 0.01 s by the circle preset's closed form computed in Python
(docs/examples/external_reference.py, run here as the docs show it), the
FMU makes the run it makes with the circle inside to within 1e-5 m but in
the seconds after the acceleration phase ends, where within 1e-3 m; the
snap inputs left at 0, the cubic's run; inputs
that are not numbers are refused by name; a reference that comes to rest on
a curve stops with the margin message; model exchange takes the inputs as
continuous inputs, at the time of each evaluation."""

import ctypes
import importlib.util
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model

from auvtools.fmi.session import Session

EXAMPLE = pathlib.Path(__file__).resolve().parent.parent / "docs" / "examples" / "external_reference.py"
_spec = importlib.util.spec_from_file_location("external_reference", EXAMPLE)
example = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(example)

H = 0.01
# The seconds after the jump in the circle's acceleration at 50 s (the
# core's test measures 1.06e-5 m at 60.0 s, below 1e-5 m from 60.2 s on).
JUMP = (50.0, 61.0)


def _worst(t, d):
    """The largest of d outside JUMP and within it."""
    inside = (t >= JUMP[0]) & (t < JUMP[1])
    return d[~inside].max(), d[inside].max()


@pytest.fixture(scope="module")
def circle_inside(fmu_path):
    """The circle preset stepped by 0.01 s to 120 s: t, x, y, x_d, y_d."""
    s = Session(fmu_path)
    s.start({"scenario": "circle"})
    rows = s.trace(["x", "y", "x_d", "y_d"], 120.0, H)
    s.close()
    return np.column_stack([H * np.arange(1, len(rows) + 1), rows])


@pytest.fixture(scope="module")
def circle_fed(fmu_path):
    """The example's run to 120 s: t, x, y, x_d, y_d, pos_error."""
    return np.array(example.run(fmu_path, t_end=120.0, h=H))


def test_the_circle_fed_from_python_is_the_circle_inside(circle_inside, circle_fed):
    """Measured: 8.35e-6 m outside [50, 61) s (at 61 s: the transient of
    the jump), 9.01e-5 m within (a quadratic extension leaves 2.1e-4 m,
    the core's test). The reference outputs x_d, y_d are the quartic
    extension at each step's end: the
    circle to rounding (measured 2.6e-14 m; the jump at 50 s is in the
    acceleration, not in the position)."""
    assert np.array_equal(circle_fed[:, 0], circle_inside[:, 0])
    t = circle_fed[:, 0]
    d = np.hypot(*(circle_fed[:, 1:3] - circle_inside[:, 1:3]).T)
    outside, within = _worst(t, d)
    print(f"position: {outside:.3e} m outside [50, 61) s, {within:.3e} m within")
    assert outside < 1e-5 and within < 1e-3
    assert d[t < 50.0].max() < 1e-12, "the acceleration phase is a quadratic: exact to rounding"
    ref = np.hypot(*(circle_fed[:, 3:5] - circle_inside[:, 3:5]).T)
    assert ref.max() < 1e-9


def test_the_snap_left_at_zero_is_the_cubic(fmu_path, circle_inside, circle_fed):
    """A host that sends no snap (sx_ref, sy_ref at their start, 0) gets
    the cubic extension: on the circle from 100 s on 1.6e-6 m from the
    circle inside, where the quartic is 1.0e-7 m (the core's test gives
    the same numbers)."""
    cubic = np.array(example.run(fmu_path, t_end=120.0, h=H, reference=lambda t: example.guidance(t)[:8] + [0.0, 0.0]))
    late = circle_inside[:, 0] >= 100.0
    d = {
        name: np.hypot(*(run[late, 1:3] - circle_inside[late, 1:3]).T).max()
        for name, run in (("cubic", cubic), ("quartic", circle_fed))
    }
    print({k: f"{v:.3e}" for k, v in d.items()})
    assert d["cubic"] > 1e-6 and d["quartic"] < 2e-7


def test_the_example_runs_as_the_docs_show_it(fmu_path, tmp_path):
    out = tmp_path / "run.csv"
    done = subprocess.run(
        [sys.executable, str(EXAMPLE), fmu_path, str(out)], check=True, capture_output=True, text=True
    )
    worst = float(done.stdout.split(": ")[1].split()[0])
    rows = np.genfromtxt(out, delimiter=",", names=True)
    assert len(rows) == 20000 and rows["t"][-1] == 200.0
    assert worst == pytest.approx(rows["pos_error"][rows["t"] >= 60.0].max(), rel=1e-3)
    assert worst < 0.01


def _external(fmu_path, t=0.0):
    s = Session(fmu_path)
    s.start({"scenario": "external", **dict(zip(example.INPUTS, example.guidance(0.0)))})
    return s


@pytest.mark.parametrize("name,value", [("vy_ref", math.nan), ("jx_ref", math.inf), ("x_ref", -math.inf)])
def test_an_input_that_is_not_a_number_is_refused_by_name(fmu_path, expect_error, name, value):
    s = _external(fmu_path)
    s.run_to(1.0, H)
    shown = {math.nan: "NaN", math.inf: "inf", -math.inf: "-inf"}[value]
    expect_error(s, lambda: s.set(name, value), f"{name} = {shown} refused: must be a finite number")
    s.close()


def _slowing(t):
    """The circle, slowed along its arc from 1 m/s at 100 s to rest at 110 s,
    then held there: a reference at rest on a curve, with its first three
    derivatives and the snap at 0 from 100 s on. (With the slowing's own
    snap, r (sin om^4 - 6 cos om^2 al - 3 sin al^2) in x, the run gets
    past 110 s, and the step from 110.02 s, the reference at rest with no
    acceleration, ends with "control torque is not finite" instead of the
    margin's message.)"""
    if t < 100.0:
        return example.guidance(t)
    tau = min(t - 100.0, 10.0)
    speed, accel = 1.0 - tau / 10.0, -0.1 if t < 110.0 else 0.0
    th, om, al, r = 2.0 + (tau - tau * tau / 20.0) / 25.0, speed / 25.0, accel / 25.0, 25.0
    sn, cs = math.sin(th), math.cos(th)
    return [
        r * sn + 25.0,
        r * cs - 25.0,
        r * cs * om,
        -r * sn * om,
        r * (cs * al - sn * om * om),
        -r * (sn * al + cs * om * om),
        -r * (cs * om**3 + 3 * sn * om * al),
        r * (sn * om**3 - 3 * cs * om * al),
        0.0,
        0.0,
    ]


def test_a_reference_that_comes_to_rest_on_a_curve_stops_with_the_margin_message(fmu_path, expect_error):
    s = _external(fmu_path)
    reached = []

    def drive():
        for n in range(12000):
            reached[:] = [n * H]
            for name, v in zip(example.INPUTS, _slowing(n * H)):
                s.set(name, v)
            s.fmu.doStep(n * H, H)

    text = expect_error(s, drive, "denominator of eq. (6)", "the reference is too slow")
    print(text)
    assert 109.0 < reached[0] < 111.0 and f"the step from t = {reached[0]:g} " in text, (reached, text)
    s.close()


def _model_exchange(fmu_path, tmp_path, t_end, at_stages=True):
    """RK4 by 0.01 s over fmi2GetDerivatives with scenario = external, the
    inputs set from the example's guidance at the time of each stage (or,
    with at_stages false, only at each step's start: held); x, y after each
    step."""
    md = read_model_description(fmu_path)
    fmu = FMU2Model(
        guid=md.guid,
        unzipDirectory=extract(fmu_path, str(tmp_path / "me")),
        modelIdentifier="AuvTracking",
        instanceName="me",
    )
    fmu.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inputs = [vr[n] for n in example.INPUTS]
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setInteger([vr["scenario"]], [example.EXTERNAL])
    fmu.setReal(inputs, example.guidance(0.0))
    fmu.exitInitializationMode()
    info = fmu.newDiscreteStates()
    assert info[4] == 0, "no time event of its own"
    fmu.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    x, dx = np.zeros(nx), np.zeros(nx)
    px, pdx = (a.ctypes.data_as(ctypes.POINTER(ctypes.c_double)) for a in (x, dx))
    fmu.getContinuousStates(px, nx)

    def rhs(t, state, given):
        fmu.setTime(t)
        x[:] = state
        fmu.setContinuousStates(px, nx)
        fmu.setReal(inputs, example.guidance(given))
        fmu.getDerivatives(pdx, nx)
        return dx.copy()

    out = []
    for n in range(round(t_end / H)):
        t, x0 = n * H, x.copy()
        at = (lambda s: s) if at_stages else (lambda s: t)
        k1 = rhs(t, x0, at(t))
        k2 = rhs(t + H / 2, x0 + H / 2 * k1, at(t + H / 2))
        k3 = rhs(t + H / 2, x0 + H / 2 * k2, at(t + H / 2))
        k4 = rhs(t + H, x0 + H * k3, at(t + H))
        x[:] = x0 + H / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        fmu.setTime((n + 1) * H)
        fmu.setContinuousStates(px, nx)
        fmu.completedIntegratorStep()
        out.append(x[:2].copy())
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


def test_model_exchange_takes_the_inputs_at_each_evaluation(fmu_path, tmp_path, circle_inside, circle_fed):
    """RK4 over the derivatives with the inputs set at each stage's time is
    the circle inside, to rounding (measured 1.0e-14 m over 120 s), and so
    as far from co-simulation fed every 0.01 s as the circle inside is
    (8.35e-6 m, 9.01e-5 m after 50 s); inputs held over each step instead
    leave 5.0e-3 m."""
    me = _model_exchange(fmu_path, tmp_path, 120.0)
    t = circle_inside[:, 0]
    to_inside = np.hypot(*(me - circle_inside[:, 1:3]).T).max()
    to_fed = _worst(t, np.hypot(*(me - circle_fed[:, 1:3]).T))
    held = np.hypot(*(_model_exchange(fmu_path, tmp_path, 120.0, at_stages=False) - circle_inside[:, 1:3]).T)
    print(
        f"model exchange: {to_inside:.3e} m from the circle inside, {to_fed[0]:.3e} m / {to_fed[1]:.3e} m "
        f"from co-simulation fed; held inputs {held.max():.3e} m"
    )
    assert to_inside < 1e-9
    assert to_fed[0] < 1e-5 and to_fed[1] < 1e-3
    assert held.max() > 1e-3


def test_a_saved_state_carries_the_reference(fmu_path):
    """Serialized after a step, the inputs still those of its start (the
    segment given 0.01 s ago), and restored into a new instance: the same
    outputs there, and the same run from there bit for bit."""
    a = _external(fmu_path)
    for n in range(5500):
        for name, v in zip(example.INPUTS, example.guidance(n * H)):
            a.set(name, v)
        a.fmu.doStep(n * H, H)
    names = ["x", "y", "psi", "x_d", "y_d", "psi_d", "tau_u", "tau_r"]
    assert a.get("x_d") != a.get("x_ref")
    b = a.state_into_new_session(fmu_path, a.fmu.getFMUState(), "restored")
    assert b.get(*names) == a.get(*names)
    assert b.get(*example.INPUTS) == a.get(*example.INPUTS)
    b.time = a.time = 55.0
    for s in (a, b):
        for n in range(5500, 6000):
            for name, v in zip(example.INPUTS, example.guidance(n * H)):
                s.set(name, v)
            s.fmu.doStep(n * H, H)
    assert b.get(*names) == a.get(*names)
    a.close()
    b.close()
