"""The Python package auvtrack (python/, docs/python.md): one run bit for
bit the FMU's co-simulation, batches whose metrics are those of the runs,
plant-only coefficients, every bad input refused naming the variable and
the run before anything runs, and the wheel in a fresh virtualenv."""

import pathlib
import subprocess
import sys

import auvtrack
import numpy as np
import pytest
from fmpy import simulate_fmu

from auvtools.fmi.session import selectors

ROOT = pathlib.Path(__file__).resolve().parent.parent
RATED_THRUST = 2.9 * 9.80665  # N, one thruster

CASES = {
    "circle, paper disturbance": {"scenario": "circle", "tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0},
    "sinusoid, compensated, current": {
        "scenario": "sinusoid",
        "controller": "compensated",
        "current_speed": 0.2,
        "current_direction": 1.2,
    },
    "mission at 5.7 deg, compensated": {
        "scenario": "waypoints",
        "waypoints": "0, 0; 100, 10; 140, 60",
        "controller": "compensated",
        "tau_dis_v": 5.0,
    },
    "survey, saturated": {"scenario": "survey", "saturate": True, "K2": 0.4},
    "circle, a plant of its own": {
        "scenario": "circle",
        "controller": "compensated",
        "plant_own": True,
        "plant_X_u": -2.12 * 1.2,
        "plant_N_r": -31.25 * 0.8,
        "plant_m": 42.0,
    },
}


@pytest.mark.parametrize("name", CASES)
def test_simulate_is_the_fmu_co_simulation_bit_for_bit(fmu_path, name):
    """Every output at every 0.1 s of 300 s, as FMPy's co-simulation of the
    FMU gives it with the same start values (selectors by name)."""
    start = CASES[name]
    ours = auvtrack.simulate(stop_time=300.0, output_interval=0.1, **start)
    names = [k for k in ours if k != "time"]
    fmu = simulate_fmu(
        fmu_path, stop_time=300.0, output_interval=0.1, start_values=selectors(fmu_path).resolve(start), output=names
    )
    assert np.array_equal(ours["time"], fmu["time"])
    for k in names:
        assert np.array_equal(ours[k], fmu[k].astype(float)), k
    assert len(names) == 33 and "leg" in names and "saturated" in names


def test_run_batch_metrics_are_those_of_the_runs():
    """Mixed scenarios, laws, currents and plants in one batch: each run's
    metrics are what its own outputs give at the internal step (simulate
    at 0.01 s), and the printed gain set stops at the margin at 34 s."""
    specs = {
        "scenario": ["circle", "sinusoid", "survey", "circle", "waypoints"],
        "controller": ["compensated", "backstepping", "compensated", "backstepping", "backstepping"],
        "current_speed": [0.2, 0.0, 0.1, 0.0, 0.0],
        "K2": [0.5, 0.5, 0.5, 2.0, 0.5],
        "plant_X_u": [-2.5, -2.12, -2.0, -2.12, -2.12],
        "waypoints": ["0, 0; 100, 0"] * 4 + ["0, 0; 100, 10; 150, 80"],
    }
    m = auvtrack.run_batch(specs, stop_time=200.0, steady_window=(150.0, 200.0))
    assert list(m["stop_reason"]) == ["completed", "completed", "completed", "margin", "completed"]
    assert list(m["completed"]) == [True, True, True, False, True]
    assert 33.5 < m["stop_time"][3] < 34.5 and "D_r" in m["message"][3] and m["message"][0] == ""
    assert np.isnan(m["stop_time"][0]) and np.isnan(m["steady_pos_error_max"][3])
    for i in (0, 1, 2, 4):
        one = {k: v[i] for k, v in specs.items() if k != "plant_X_u"}
        if i in (1, 4):  # the law's own plant: simulate can give the same run
            r = auvtrack.simulate(stop_time=200.0, output_interval=0.01, **one)
            steady = (r["time"] >= 150.0) & (r["time"] <= 200.0)
            assert m["steady_pos_error_max"][i] == r["pos_error"][steady].max()
            assert m["peak_pos_error"][i] == r["pos_error"].max()
            assert m["min_D_r"][i] == r["D_r"].min()
            rpm = 30.0 / np.pi * np.maximum(np.abs(r["n_p"]), np.abs(r["n_s"]))
            assert m["peak_shaft_speed"][i] == pytest.approx(rpm.max(), rel=1e-12)
            assert m["final_leg"][i] == r["leg"][-1]
    assert m["final_leg"][4] == 2 and m["final_leg"][0] == 0
    assert np.all(m["peak_thrust"][[0, 1, 2, 4]] > 0.0)


def test_a_plant_off_by_twenty_percent_is_a_study_of_its_own():
    """plant_* moves the plant alone: the paper's law is moved off the
    circle, the compensated law's observer takes most of it out; the
    law's own values as plant change nothing."""
    base = {"scenario": "circle", "controller": ["backstepping", "compensated", "backstepping"]}
    off = {**base, "plant_X_u": [-2.12 * 1.2, -2.12 * 1.2, -2.12], "plant_N_r": [-31.25 * 1.2, -31.25 * 1.2, -31.25]}
    m = auvtrack.run_batch(off, stop_time=500.0)
    exact = auvtrack.run_batch({"scenario": "circle"}, stop_time=500.0)
    print(
        f"steady error, 20 % off: paper {m['steady_pos_error_max'][0]:.3e} m, "
        f"compensated {m['steady_pos_error_max'][1]:.3e} m"
    )
    assert m["steady_pos_error_max"][2] == exact["steady_pos_error_max"][0]
    assert m["steady_pos_error_max"][0] > 1e-3
    assert m["steady_pos_error_max"][1] < 0.2 * m["steady_pos_error_max"][0]


@pytest.mark.parametrize(
    "specs,words",
    [
        ({"K9": 1.0}, ["K9", "no such parameter"]),
        ({"K2": [0.5, float("nan")]}, ["run 1", "K2", "finite"]),
        ({"current_speed": [0.1, 3.0]}, ["run 1", "current_speed"]),
        ({"K2": [0.5, 0.4], "K1": [1.0, 2.0, 3.0]}, ["K1 has 3 values but K2 has 2"]),
        (
            {"scenario": "waypoints", "waypoints": ["0,0; 100,0", "0,0; 100 0"]},
            ["run 1", "character 5 (point 2)", "no comma"],
        ),
        ({"scenario": "waypoints", "waypoints": "0,0; 20,0; 20,100"}, ["run 0", "waypoints[1]", "too close"]),
        ({"controller": ["backstepping", "nonsense"]}, ["run 1", "controller", "expected one of", "compensated"]),
        ({"plant_m": [116.0, -1.0]}, ["run 1", "plant_m"]),
        ({"scenario": "external"}, ["run 0", "external", "through the FMU"]),
        ({"K2": []}, ["empty"]),
    ],
)
def test_bad_input_is_refused_naming_the_variable_and_run(specs, words):
    """ValueError before anything runs, the message naming what is wrong."""
    with pytest.raises(ValueError) as e:
        auvtrack.run_batch(specs, stop_time=10.0)
    for w in words:
        assert w in str(e.value), (w, str(e.value))


def test_simulate_refuses_bad_arguments_and_reports_a_stop():
    with pytest.raises(ValueError, match="output_interval"):
        auvtrack.simulate(output_interval=0.0)
    with pytest.raises(ValueError, match="K2"):
        auvtrack.simulate(K2=float("inf"))
    with pytest.raises(RuntimeError, match=r"D_r .*the step from t = 34 "):
        auvtrack.simulate(stop_time=100.0, output_interval=1.0, K2=2.0)


def test_variables_are_the_fmus_and_the_plant_only_ones(fmu_path):
    from fmpy import read_model_description

    fmu = {v.name for v in read_model_description(fmu_path).modelVariables}
    ours = auvtrack.variables()
    names = [v["name"] for v in ours]
    assert set(names) == fmu | {
        f"plant_{n}"
        for n in [
            "m",
            "Iz",
            "xg",
            "X_udot",
            "Y_vdot",
            "Y_rdot",
            "N_vdot",
            "N_rdot",
            "X_u",
            "X_uu",
            "Y_v",
            "Y_r",
            "Y_vv",
            "Y_rr",
            "N_v",
            "N_r",
            "N_vv",
            "N_rr",
        ]
    }
    k2 = next(v for v in ours if v["name"] == "K2")
    assert (k2["causality"], k2["type"], k2["start"]) == ("parameter", "Real", 0.5)
    scenario = next(v for v in ours if v["name"] == "scenario")
    assert "1 circle" in scenario["description"] and scenario["type"] == "Integer"
    assert auvtrack.__version__ == "0.1.0"


def test_progress_is_reported_and_an_exception_in_it_stops_the_batch():
    calls = []
    m = auvtrack.run_batch(
        {"K2": np.linspace(0.3, 0.6, 8)},
        stop_time=100.0,
        threads=2,
        progress=lambda done, total: calls.append((done, total)),
    )
    assert calls and calls[-1] == (8, 8) and m["completed"].all()

    def stop(done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        auvtrack.run_batch({"K2": np.full(64, 0.5)}, stop_time=500.0, progress=stop)


def test_the_wheel_installs_and_runs_in_a_fresh_virtualenv(tmp_path):
    """No Rust toolchain needed to use it: a new virtualenv, the wheel of
    target/wheels/ with numpy, a batch of four runs."""
    wheels = sorted((ROOT / "target" / "wheels").glob("auvtrack-*.whl"))
    assert wheels, "no wheel in target/wheels: run `make python-package`"
    env = tmp_path / "env"
    subprocess.run([sys.executable, "-m", "venv", str(env)], check=True)
    py = env / "bin" / "python"
    numpy = f"numpy=={np.__version__}"
    subprocess.run(
        [str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check", str(wheels[-1]), numpy], check=True
    )
    code = (
        "import auvtrack; m = auvtrack.run_batch({'K2': [0.3, 0.4, 0.5, 0.6]}, stop_time=60.0); "
        "print([str(r) for r in m['stop_reason']])"
    )
    out = subprocess.run([str(py), "-c", code], check=True, capture_output=True, text=True, cwd=tmp_path)
    assert out.stdout.strip() == "['completed', 'completed', 'completed', 'completed']"


def test_the_fmus_plant_of_its_own_is_the_cores(fmu_path):
    """plant_own = true with every plant_* at its start (Table II) is the
    run without it, bit for bit; plant_* set while plant_own = false is not
    used, and exitInitializationMode says so; the FMU's plant 20 % off
    gives what auvtrack's plant_* give."""
    from auvtools.fmi.session import Session

    base = simulate_fmu(fmu_path, stop_time=100.0, output_interval=1.0, output=["x", "y", "pos_error"])
    own = simulate_fmu(
        fmu_path, stop_time=100.0, output_interval=1.0, start_values={"plant_own": True}, output=["x", "y", "pos_error"]
    )
    assert np.array_equal(base["x"], own["x"]) and np.array_equal(base["pos_error"], own["pos_error"])
    s = Session(fmu_path)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set("plant_X_u", -3.0)
    assert s.fmu.exitInitializationMode() == 1
    assert s.messages == [(1, "logStatusWarning", "plant_X_u = -3 is ignored because plant_own = false")]
    s.close()
    fmu = simulate_fmu(
        fmu_path,
        stop_time=200.0,
        output_interval=0.5,
        start_values={"plant_own": True, "plant_X_u": -2.544},
        output=["pos_error"],
    )
    ours = auvtrack.simulate(stop_time=200.0, output_interval=0.5, plant_X_u=-2.544)
    assert np.array_equal(ours["pos_error"], fmu["pos_error"])
    assert fmu["pos_error"][-1] > 1e-6  # the mismatch moves the paper's law off the circle
