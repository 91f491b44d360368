"""The packaged FMU through FMPy: validation, the paper cases against the
core's own numbers, open loop, communication-step independence, state
save/restore, instance isolation, reset, logging and bad input."""

import math
import pathlib
import re
import subprocess
import sys
import tomllib
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from auvtools.fmi.cases import PAPER_CASES
from auvtools.fmi.session import Session, display_unit, selectors, simulate

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The FMU's thruster speeds are in rad/s, the core's in rpm.
RAD_S_PER_RPM = math.pi / 30.0

COLUMNS = [
    "x",
    "y",
    "psi",
    "u",
    "v",
    "r",
    "x_e",
    "y_e",
    "psi_e",
    "pos_error",
    "tau_u",
    "tau_r",
    "n_p",
    "n_s",
    "delta",
    "D_r",
]


def test_validate_fmu_reports_no_problem(fmu_path):
    """For both interfaces: the model description declares co-simulation
    and model exchange (tests/test_model_exchange.py runs the latter)."""
    assert validate_fmu(fmu_path) == []
    md = read_model_description(fmu_path)
    assert md.coSimulation is not None and md.modelExchange is not None


def test_fmutool_check_passes(fmu_path):
    out = subprocess.run(
        [str(pathlib.Path(sys.executable).parent / "fmutool"), "-input", fmu_path, "-check"],
        capture_output=True,
        text=True,
        check=True,
    )
    text = out.stdout + out.stderr
    assert "compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    # The check covers the model-exchange part: its states and derivatives.
    assert "ModelExchange" in _model_description_text(fmu_path)


def _model_description_text(fmu_path):
    with zipfile.ZipFile(fmu_path) as z:
        return z.read("modelDescription.xml").decode()


@pytest.mark.parametrize("case", PAPER_CASES)
def test_paper_cases_match_the_core(fmu_path, core_reference, case):
    ref = core_reference[case]
    res = simulate(fmu_path, stop_time=500.0, output_interval=1.0, start_values=PAPER_CASES[case], output=COLUMNS)
    assert np.allclose(res["time"], ref["time"])
    for c in COLUMNS:
        want = ref[c] * RAD_S_PER_RPM if c in ("n_p", "n_s") else ref[c]
        err = np.max(np.abs(res[c] - want))
        assert err <= 1e-9 * (1.0 + np.max(np.abs(want))), f"{c}: {err}"
    steady = res["time"] >= 300.0
    pos = np.max(res["pos_error"][steady])
    if case.endswith("disturbed"):
        # Bounded, about a metre: the law does not compensate the disturbance.
        assert 0.5 < pos < 2.0, pos
    else:
        assert pos < 1e-6, pos


def test_open_loop_matches_the_core_plant(fmu_path, core_reference):
    ref = core_reference["open_loop"]
    res = simulate(
        fmu_path,
        stop_time=200.0,
        output_interval=1.0,
        start_values={"controller": "open_loop", "tau_u_in": 9.53, "tau_r_in": 0.5},
        output=["x", "y", "psi", "u", "v", "r", "tau_u", "tau_r"],
    )
    for c in ["x", "y", "psi", "u", "v", "r", "tau_u", "tau_r"]:
        assert np.max(np.abs(res[c] - ref[c])) <= 1e-9 * (1.0 + np.max(np.abs(ref[c]))), c
    # Constant thrust and moment: a steady turn.
    assert abs(res["r"][-1] - res["r"][-2]) < 1e-9 and res["r"][-1] > 0.01


def test_every_output_is_finite_in_open_loop_and_the_margins_read_zero(fmu_path):
    """No law runs in open loop: D_r and delta_den are 0, not NaN, and
    every other output is a number too."""
    outputs = [
        v.name for v in read_model_description(fmu_path).modelVariables if v.causality == "output" and v.type == "Real"
    ]
    res = simulate(
        fmu_path,
        stop_time=60.0,
        output_interval=1.0,
        start_values={"controller": "open_loop", "tau_u_in": 5.0},
        output=outputs,
    )
    for name in outputs:
        assert np.all(np.isfinite(res[name])), name
    assert np.all(res["D_r"] == 0.0) and np.all(res["delta_den"] == 0.0)
    # In closed loop the margin is that of a running law.
    closed = simulate(fmu_path, stop_time=60.0, output_interval=1.0, output=["D_r", "delta_den"])
    assert np.all(closed["D_r"] > 0.5)


def test_a_start_value_that_is_not_used_is_reported(fmu_path, start_x):
    """x0..r0 are not used while start_on_reference = true: exitInitializationMode
    returns fmi2Warning and says so in logStatusWarning, with logging off."""
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set("x0", 5.0)
    s.set("scenario", "sinusoid")
    s.set("radius", 30.0)
    assert s.fmu.exitInitializationMode() == 1
    sinusoid = s.selectors.value("scenario", "sinusoid")
    assert s.messages == [
        # In value-reference order.
        (1, "logStatusWarning", f"radius = 30 is ignored because scenario = {sinusoid} (sinusoid)"),
        (1, "logStatusWarning", "x0 = 5 is ignored because start_on_reference = true"),
    ]
    assert s.get("x") == start_x  # x0 = 5 not used: the start on the reference
    s.close()
    # Used when start_on_reference = false: no warning, the vehicle starts there.
    s = Session(fmu_path)
    s.start({"x0": 5.0, "psi0": 0.5, "start_on_reference": False})
    assert s.messages == []
    assert s.get("x", "psi") == [5.0, 0.5]
    s.close()


def test_model_description_metadata_units_and_selectors(fmu_path):
    md = read_model_description(fmu_path)
    workspace = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]
    assert md.version == workspace["version"]
    assert md.license == workspace["license"] == "MIT OR Apache-2.0"
    assert md.generationTool == f"auv-fmu {workspace['version']}"
    assert md.author and md.copyright and md.description
    vars_ = {v.name: v for v in md.modelVariables}
    # Integers with bounds, not Enumerations (which libcosim and Ecos ignore).
    assert not md.typeDefinitions
    assert all(v.type in ("Real", "Integer", "Boolean", "String") for v in md.modelVariables)
    assert [v.name for v in md.modelVariables if v.type == "String"] == ["waypoints"]
    scenario, controller = vars_["scenario"], vars_["controller"]
    assert (scenario.type, scenario.min, scenario.max, scenario.start) == ("Integer", "1", "9", "1")
    assert scenario.description.endswith(
        "1 circle, 2 sinusoid, 3 circle_as_printed, 4 sinusoid_as_printed, 5 straight, 6 survey, 7 zigzag, 8 waypoints, 9 external"
    )
    assert (controller.type, controller.min, controller.start) == ("Integer", "1", "1")
    assert "1 backstepping, 2 open_loop" in controller.description
    assert len(re.findall(r"\d+ \w+", controller.description.split(":")[1])) == int(controller.max)
    # SI units, human units for display.
    for name in ("psi", "psi_d", "psi_e", "heading_error", "delta", "psi0"):
        assert (vars_[name].unit, display_unit(md, name)) == ("rad", ("deg", 180.0 / math.pi)), name
    for name in ("r", "r0", "rate"):
        assert (vars_[name].unit, display_unit(md, name)) == ("rad/s", ("deg/s", 180.0 / math.pi)), name
    for name in ("n_p", "n_s"):
        assert vars_[name].unit == "rad/s"
        unit, factor = display_unit(md, name)
        assert unit == "rpm" and factor == pytest.approx(30.0 / math.pi, rel=1e-15)
    k = vars_["k_thrust"]
    base = next(u for u in md.unitDefinitions if u.name == k.unit).baseUnit
    assert (base.kg, base.m, base.s, base.rad, base.factor) == (1, 1, 0, -2, 1.0)  # N s^2 / rad^2
    unit, factor = display_unit(md, "k_thrust")
    assert unit == "N/rpm2" and factor == pytest.approx(RAD_S_PER_RPM**2, rel=1e-15)
    # 2.9 kgf at 1500 rpm, in N/(rad/s)^2, as the core's default in N/rpm^2.
    assert float(k.start) * (1500 * RAD_S_PER_RPM) ** 2 == pytest.approx(2.9 * 9.80665, rel=1e-14)
    assert float(k.start) * factor == pytest.approx(2.9 * 9.80665 / 1500**2, rel=1e-15)
    assert all(v.unit is not None for v in md.modelVariables if v.type == "Real" and v.name != "D_r")


def test_selectors_by_name_are_the_integers_the_descriptions_list(fmu_path):
    """The hosts' names for the selectors' values come from the model
    description (auvtools.fmi.selectors), in the order of the core's lists; an
    unknown name is refused with the valid ones."""
    sel = selectors(fmu_path)
    assert sel.table == {
        "scenario": {
            "circle": 1,
            "sinusoid": 2,
            "circle_as_printed": 3,
            "sinusoid_as_printed": 4,
            "straight": 5,
            "survey": 6,
            "zigzag": 7,
            "waypoints": 8,
            "external": 9,
        },
        "controller": {"backstepping": 1, "open_loop": 2, "compensated": 3},
    }
    # Names become Integers; Integers and every other value pass as they are.
    start = {"scenario": 2, "controller": "compensated", "K2": 0.5}
    assert sel.resolve(start) == {"scenario": 2, "controller": 3, "K2": 0.5}
    with pytest.raises(ValueError) as info:
        sel.resolve({"controller": "compensate"})
    assert str(info.value) == (
        "controller = 'compensate' is not one of the model description's choices: "
        "backstepping (1), open_loop (2), compensated (3)"
    )
    with pytest.raises(ValueError, match="'K2' is not a selector; the selectors are scenario, controller"):
        sel.value("K2", "high")
    # A String variable's text is not a selector's name.
    mission = "0, 0; 100, 0; 100, 40"
    assert sel.resolve({"scenario": "waypoints", "waypoints": mission}) == {"scenario": 8, "waypoints": mission}
    # A session sets a name as its Integer, and a String variable's text.
    s = Session(fmu_path)
    s.start({"scenario": "straight"})
    assert s.fmu.getInteger([s.vr["scenario"]]) == [5]
    s.close()
    s = Session(fmu_path)
    s.start({"scenario": "waypoints", "waypoints": mission})
    assert s.fmu.getString([s.vr["waypoints"]]) == [mission.encode()]
    s.close()


def test_documentation_is_self_contained_and_names_platforms_version_and_license(fmu_path):
    md = read_model_description(fmu_path)
    with zipfile.ZipFile(fmu_path) as z:
        html = z.read("documentation/index.html").decode()
        platforms = {n.split("/")[1] for n in z.namelist() if n.startswith("binaries/") and n.count("/") >= 2}
    assert platforms and {"linux64"} <= platforms
    for p in platforms | {"linux64", "win64"}:
        assert f"<code>{p}</code>" in html, p
    assert f"Version {md.version}" in html and f"License: {md.license}" in html
    # Nothing points outside the FMU.
    assert "docs/" not in html and ".md" not in html and "href" not in html and "src=" not in html
    for name in ("scenario", "controller", "k_thrust", "n_p", "D_r", "start_on_reference"):
        assert f"<td>{name}</td>" in html, name


def test_results_do_not_depend_on_the_communication_step(fmu_path):
    t_end = 99.9
    finals = {}
    for h in [0.01, 0.1, 0.333, 0.9]:
        s = Session(fmu_path, name=f"h{h}")
        s.start({"scenario": "sinusoid"})
        s.run_to(t_end, h)
        finals[h] = np.array(s.get("x", "y", "psi", "u", "v", "r", "delta"))
        s.close()
    # Multiples of the 0.01 s internal step follow the same grid: identical.
    assert np.array_equal(finals[0.01], finals[0.1])
    assert np.array_equal(finals[0.01], finals[0.9])
    # 0.333 s is cut into 34 equal substeps: same solution within RK4 accuracy.
    assert np.max(np.abs(finals[0.333] - finals[0.01])) < 1e-7


TRACED = ["x", "y", "psi", "u", "v", "r", "tau_u", "tau_r", "delta"]  # the outputs the replay tests compare


def test_state_save_restore_and_serialization_replay_exactly(fmu_path):
    a = Session(fmu_path, name="a")
    a.start({"scenario": "sinusoid", "tau_dis_v": 5.0})
    a.run_to(100.0, 0.5)
    state = a.fmu.getFMUState()
    first = a.trace(TRACED, 150.0)
    a.fmu.setFMUState(state)
    a.time = 100.0
    again = a.trace(TRACED, 150.0)
    assert np.array_equal(first, again)
    # Serialized into a second instance of another process-wide handle.
    b = a.state_into_new_session(fmu_path, state, "b")
    b.time = 100.0
    assert b.get("tau_dis_v") == 5.0
    assert np.array_equal(first, b.trace(TRACED, 150.0))
    a.close()
    b.close()


def test_two_instances_do_not_interfere(fmu_path):
    alone = {}
    for scen in ("circle", "sinusoid"):
        s = Session(fmu_path, name=f"alone_{scen}")
        s.start({"scenario": scen})
        alone[scen] = s.trace(TRACED, 60.0)
        s.close()
    a = Session(fmu_path, name="c1")
    b = Session(fmu_path, name="c2")
    a.start({"scenario": "circle"})
    b.start({"scenario": "sinusoid"})
    ra, rb = [], []
    while a.time < 60.0 - 1e-9:
        a.step(0.5)
        b.step(0.5)
        ra.append(a.get("x", "y", "psi", "u", "v", "r", "tau_u", "tau_r", "delta"))
        rb.append(b.get("x", "y", "psi", "u", "v", "r", "tau_u", "tau_r", "delta"))
    assert np.array_equal(np.array(ra), alone["circle"])
    assert np.array_equal(np.array(rb), alone["sinusoid"])
    a.close()
    b.close()


def test_reset_restores_start_values(fmu_path, start_x):
    s = Session(fmu_path)
    s.start({"K2": 0.3, "tau_dis_u": 5.0})
    s.run_to(20.0, 1.0)
    moved = s.get("x")
    s.fmu.reset()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    assert s.get("K2") == 0.5
    assert s.get("tau_dis_u") == 0.0
    s.fmu.exitInitializationMode()
    s.time = 0.0
    assert s.get("x") == start_x
    s.run_to(20.0, 1.0)
    fresh = Session(fmu_path, name="fresh")
    fresh.start()
    fresh.run_to(20.0, 1.0)
    assert s.get("x") == fresh.get("x") != moved
    s.close()
    fresh.close()


def test_nan_and_inf_are_refused_on_every_real_and_state_is_kept(fmu_path, expect_error):
    s = Session(fmu_path)
    s.start()
    s.run_to(10.0, 1.0)
    settable = [
        v.name
        for v in s.md.modelVariables
        if v.type == "Real" and (v.causality == "input" or v.variability == "tunable")
    ]
    assert {"C1", "K2", "tau_dis_u", "tau_u_in"} <= set(settable)
    for name in settable:
        before = s.get(name)
        for bad in (math.nan, math.inf, -math.inf, 1e300, -1e300):
            expect_error(s, lambda: s.set(name, bad), name)
            assert s.get(name) == before
    s.step(1.0)  # the instance goes on
    assert s.get("x") > 0
    s.close()


def test_fixed_parameters_are_checked_before_initialization(fmu_path, expect_error):
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    fixed_reals = [v.name for v in s.md.modelVariables if v.type == "Real" and v.variability == "fixed"]
    # Each value on its own: refused by fmi2SetReal.
    for name in fixed_reals:
        for bad in (math.nan, math.inf, 1e300, -1e300):
            expect_error(s, lambda: s.set(name, bad), name)
    for name, bad in [
        ("m", -39.0),
        ("step", 0.0),
        ("step", 2.0),
        ("radius", -1.0),
        # found by the fuzz harness: a subnormal thrust coefficient or
        # lever arm made the thruster speeds infinite
        ("k_thrust", 5e-324),
        ("lever", 5e-324),
    ]:
        expect_error(s, lambda: s.set(name, bad), name)
    expect_error(s, lambda: s.set("scenario", 10), "scenario")
    expect_error(s, lambda: s.set("controller", -2147483648), "controller")
    expect_error(s, lambda: s.fmu.setReal([9999], [1.0]), "unknown value reference 9999")
    expect_error(s, lambda: s.fmu.setReal([s.vr["x"]], [1.0]), "output")
    s.fmu.exitInitializationMode()
    # After initialization a fixed parameter cannot change.
    expect_error(s, lambda: s.set("m", 40.0), "fixed parameter")
    s.close()


@pytest.mark.parametrize(
    "name, bad, word",
    [("Iz", 0.0, "Iz"), ("Y_v", 10.0, "Y_v"), ("Y_vdot", 50.0, "Y_vdot"), ("N_rr", 1.0, "N_rr"), ("rate", 0.0, "rate")],
)
def test_values_that_do_not_fit_together_are_refused_at_exit(fmu_path, name, bad, word, expect_error):
    """How values fit together (M positive definite, damping dissipative, a
    circle that turns) is checked when initialization ends, so the order of
    the set calls does not matter."""
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set(name, bad)
    expect_error(s, lambda: s.fmu.exitInitializationMode(), word)
    s.fmu.freeInstance()


def test_the_order_of_start_values_does_not_matter(fmu_path):
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set("rate", 0.0)  # meaningless for a circle, irrelevant for the sinusoid
    s.set("scenario", "sinusoid")
    s.fmu.exitInitializationMode()
    s.time = 0.0
    s.run_to(60.0, 1.0)
    assert s.get("y_d") != 0.0
    s.close()


def test_start_time_shifts_the_scenario(fmu_path, core_reference):
    """The path parameter is s = t - startTime: a run from t = 1000 s is the
    same run, shifted."""
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=1000.0)
    s.fmu.enterInitializationMode()
    s.fmu.exitInitializationMode()
    s.time = 1000.0
    s.run_to(1100.0, 1.0)
    ref = core_reference["circle"]
    for name in ("x", "y", "pos_error"):
        assert abs(s.get(name) - ref[name][100]) <= 1e-9 * (1 + abs(ref[name][100])), name
    s.close()


def test_illegal_call_sequences_are_refused(fmu_path, start_x, expect_error):
    s = Session(fmu_path)
    expect_error(s, lambda: s.fmu.doStep(0.0, 1.0), "fmi2DoStep", "Illegal call sequence")
    expect_error(s, lambda: s.fmu.getReal([s.vr["x"]]), "Illegal call sequence")
    expect_error(s, lambda: s.fmu.exitInitializationMode(), "Illegal call sequence")
    s.start()
    expect_error(s, lambda: s.fmu.setupExperiment(startTime=0.0), "Illegal call sequence")
    expect_error(s, lambda: s.fmu.doStep(5.0, 1.0), "does not match")
    expect_error(s, lambda: s.fmu.doStep(0.0, 0.0), "communicationStepSize")
    expect_error(s, lambda: s.fmu.doStep(0.0, -1.0), "communicationStepSize")
    expect_error(s, lambda: s.fmu.doStep(0.0, math.nan), "communicationStepSize")
    expect_error(s, lambda: s.fmu.doStep(0.0, 1e9), "internal steps")
    s.step(1.0)
    assert s.get("x") > start_x  # the refused calls left the instance able to step
    s.close()


def test_stop_time_is_enforced(fmu_path, expect_error):
    s = Session(fmu_path)
    s.start(stop=2.0)
    s.step(1.0)
    s.step(1.0)
    expect_error(s, lambda: s.fmu.doStep(2.0, 0.5), "stop time")
    s.close()


def test_wrong_guid_is_refused_with_a_message(fmu_path):
    s = Session(fmu_path, guid="{00000000-0000-0000-0000-000000000000}", instantiate=False)
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.instantiate()
    assert any(m[0] == 3 and "wrong GUID" in m[2] for m in s.messages), s.messages


def test_printed_gains_stop_at_the_margin_with_a_message(fmu_path, core_reference):
    s = Session(fmu_path)
    s.start({"K2": 2.0})
    with pytest.raises(FMICallException) as info:
        s.run_to(100.0, 0.1)
    assert info.value.status == 3
    text = " ".join(m[2] for m in s.errors())
    assert "D_r" in text and "K2 = 2" in text and "t = 34.0" in text, text
    # Outputs stay readable at the last good point, finite and small.
    tau_r, d_r = s.get("tau_r", "D_r")
    assert math.isfinite(tau_r) and abs(tau_r) < 1.0
    assert 0.1 <= d_r < 0.11
    # The failed step was not taken: the outputs are those of the last good
    # communication point, t = 34.0 s, as in the core.
    x = s.get("x")
    s.close()
    sim_x = [row["x"] for row in core_reference["circle"] if row["time"] == 34.0]
    assert x == pytest.approx(sim_x[0], rel=1e-12)


def test_debug_logging_categories_are_honoured(fmu_path, expect_error):
    s = Session(fmu_path)
    s.start()
    s.step(1.0)
    assert not [m for m in s.messages if m[1] == "logCalls"]
    s.fmu.setDebugLogging(True, ["logCalls"])
    s.step(1.0)
    calls = [m for m in s.messages if m[1] == "logCalls"]
    assert any("fmi2DoStep(currentCommunicationPoint = 1" in m[2] for m in calls), calls
    s.fmu.setDebugLogging(False, ["logCalls"])
    n = len(s.messages)
    s.step(1.0)
    assert len(s.messages) == n
    expect_error(s, lambda: s.fmu.setDebugLogging(True, ["logNothing"]), "unknown log category")
    s.close()
