"""Waypoint missions through the packaged FMU (docs/waypoints.md, "In the
FMU"): the survey tracked by the paper's law within the thrust rating, the
reference's speed and yaw rate, and a state saved mid-mission replayed
in a second instance."""

import numpy as np
import pytest
from fmpy import read_model_description

from auvfmu.session import Session, simulate

RATED_THRUST = 2.9 * 9.80665  # N, one thruster
SURVEY_END = 900.0  # s, past the survey's last waypoint (about 800 s)
TURN_RADIUS = 5.7408  # m, the model's default at 1 m/s (docs/waypoints.md)


@pytest.fixture(scope="module")
def survey(fmu_path):
    """The survey through co-simulation with the paper's law, every 0.1 s."""
    return simulate(fmu_path, stop_time=SURVEY_END, output_interval=0.1,
                    start_values={"scenario": "survey"},
                    output=["x", "y", "x_d", "y_d", "pos_error", "n_p", "n_s", "ubar_d", "rbar_d", "r", "psi_d"])


def test_the_paper_law_tracks_the_survey_within_the_rating(fmu_path, survey):
    """It starts on the reference (no transient to leave out) and stays
    within 1e-6 m of it over the whole mission, each thruster within its
    2.9 kgf; the reference ends west of the first line's start, past the
    last waypoint (0, 100)."""
    k = float(next(v.start for v in read_model_description(fmu_path).modelVariables if v.name == "k_thrust"))
    assert np.max(survey["pos_error"]) <= 1e-6
    thrust = k * np.maximum(np.abs(survey["n_p"]), np.abs(survey["n_s"])) ** 2
    assert 0.7 * RATED_THRUST < np.max(thrust) <= RATED_THRUST
    # The first waypoint, (-34.8, 0), then east along y = 0.
    assert survey["x_d"][0] == pytest.approx(-34.8, abs=1e-9) and survey["y_d"][0] == 0.0
    # The six lines span y = 0 to 100.
    assert np.min(survey["y_d"]) == pytest.approx(0.0, abs=1e-9)
    assert np.max(survey["y_d"]) == pytest.approx(100.0, abs=1e-9)


def test_the_reference_speed_and_yaw_rate_on_a_leg_and_in_a_turn(survey):
    """ubar_d = 1 m/s and rbar_d = 0 on the first line (after the start at
    60 s at x = 0, before the first turn at x = 100, 160 s); in the first
    turn (a left turn, north, 160-176 s) rbar_d is positive and at most U / R, and psi_d turns at
    that rate."""
    t = survey["time"]
    line = (t > 65) & (t < 155)
    assert np.all(survey["ubar_d"][line] == 1.0)
    assert np.all(survey["rbar_d"][line] == 0.0)
    turn = (t > 160) & (t < 176)
    rate = survey["rbar_d"][turn]
    assert np.max(rate) > 0.5 / TURN_RADIUS
    assert np.all(rate <= 1.0 / TURN_RADIUS + 1e-9) and np.min(rate) >= 0.0
    # rbar_d is the rate of psi_d (central differences, 0.1 s).
    psi_d = np.unwrap(survey["psi_d"])
    rate_fd = (psi_d[2:] - psi_d[:-2]) / 0.2
    assert np.max(np.abs(rate_fd - survey["rbar_d"][1:-1])) < 2e-3
    # Its speed stays above the floor (0.97 m/s in the survey's turns).
    after = t > 60
    assert np.min(survey["ubar_d"][after]) > 0.97


def test_other_scenarios_have_the_reference_speed_and_no_waypoints(fmu_path):
    """On the circle ubar_d = 1 m/s and rbar_d = -0.04 rad/s after the
    acceleration phase."""
    res = simulate(fmu_path, stop_time=100.0, output_interval=1.0, output=["ubar_d", "rbar_d"])
    assert res["ubar_d"][-1] == pytest.approx(1.0, abs=1e-12)
    assert res["rbar_d"][-1] == pytest.approx(-0.04, abs=1e-12)
    assert res["ubar_d"][0] == 0.0


def test_a_state_saved_mid_mission_replays_bit_for_bit(fmu_path):
    """A state serialized in the survey's first turn and restored in a new
    instance gives the same outputs, bit for bit, 100 s later."""
    a = Session(fmu_path, name="a")
    a.start({"scenario": "survey", "cruise_speed": 1.0})
    a.run_to(140.0, 0.5)
    state = a.fmu.getFMUState()
    b = a.state_into_new_session(fmu_path, state, "b")
    b.time = a.time
    names = ("x", "y", "psi", "pos_error", "ubar_d", "rbar_d")
    a.run_to(240.0, 0.5)
    b.run_to(240.0, 0.5)
    assert a.get(*names) == b.get(*names)
    assert a.get("x") != 0.0
    a.close()
    b.close()
