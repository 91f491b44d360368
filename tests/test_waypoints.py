"""Waypoint missions through the packaged FMU (docs/waypoints.md, "In the
FMU"): the survey tracked by the paper's law within the thrust rating, the
leg counted along it, the reference's speed and yaw rate, a custom mission
through the String parameter waypoints (fmi2SetString, fmi2GetString),
malformed text and missions the core refuses named where they go wrong,
a state saved mid-mission replayed in a second instance, and model
exchange with CVode through the survey's turns, restarted at the joints of
its reference."""

import numpy as np
import pytest
from fmpy import read_model_description

from auvtools.fmi.session import Session, simulate

RATED_THRUST = 2.9 * 9.80665  # N, one thruster
SURVEY_END = 900.0  # s, past the survey's last waypoint (about 800 s)
TURN_RADIUS = 5.7408  # m, the model's default at 1 m/s (docs/waypoints.md)


@pytest.fixture(scope="module")
def survey(fmu_path):
    """The survey through co-simulation with the paper's law, every 0.1 s."""
    return simulate(
        fmu_path,
        stop_time=SURVEY_END,
        output_interval=0.1,
        start_values={"scenario": "survey"},
        output=["x", "y", "x_d", "y_d", "pos_error", "n_p", "n_s", "ubar_d", "rbar_d", "r", "psi_d", "leg"],
    )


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


def test_leg_counts_up_along_the_survey(survey):
    """leg runs 1, 2, ..., 11 in order (12 waypoints), each leg once; it
    changes where a turn begins (x = 100 m after the first line, 160 s)."""
    leg = survey["leg"].astype(int)
    changes = np.flatnonzero(np.diff(leg)) + 1
    assert list(leg[np.r_[0, changes]]) == list(range(1, 12))
    assert survey["time"][changes[0]] == pytest.approx(160.0, abs=0.15)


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


@pytest.mark.parametrize("rtol,bound", [(1e-6, 1e-3), (1e-8, 1e-5)])
def test_model_exchange_with_cvode_follows_cosimulation_through_the_survey_turns(fmu_path, survey, rtol, bound):
    """The survey's time events are the joints of its reference, not the
    end of an acceleration phase at 50 s: the starts and ends of its turns
    among them (two samples at each). Without them CVode stepped into the
    first turn (160 s) from the straight leg's v = r = 0, built its Jacobian
    across the jump of the law's exact rates there and left r at 0: 1.3 m
    off by 167 s at rtol 1e-6, and at 1e-8 its error test failed at 165 s.
    Measured over the whole mission: 1.4e-4 m at 1e-6, 2.7e-6 m at 1e-8."""
    me = simulate(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=rtol,
        stop_time=SURVEY_END,
        output_interval=1.0,
        start_values={"scenario": "survey"},
        output=["x", "y", "pos_error"],
    )
    assert me["time"][-1] == SURVEY_END
    events = me["time"][1:][np.diff(me["time"]) == 0.0]
    assert 50.0 not in events
    assert np.any((events > 159.0) & (events < 161.0)), events
    # Co-simulation's samples every 0.1 s at ME's whole seconds.
    t = me["time"]
    whole = np.abs(t - np.round(t)) < 1e-9
    i = np.round(10.0 * t[whole]).astype(int)
    assert np.allclose(survey["time"][i], t[whole], rtol=0, atol=1e-9)
    gap = max(np.abs(me[k][whole] - survey[k][i]).max() for k in ("x", "y"))
    print(
        f"rtol {rtol:g}: largest |x, y| difference from co-simulation {gap:.3e} m, "
        f"largest pos_error {np.max(me['pos_error']):.3e} m"
    )
    assert gap < bound
    assert np.max(me["pos_error"]) < bound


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
    assert a.fmu.getInteger([a.vr["leg"]]) == [1]
    a.run_to(140.0, 0.5)
    state = a.fmu.getFMUState()
    b = a.state_into_new_session(fmu_path, state, "b")
    b.time = a.time
    names = ("x", "y", "psi", "pos_error", "ubar_d", "rbar_d")
    a.run_to(240.0, 0.5)
    b.run_to(240.0, 0.5)
    assert a.get(*names) == b.get(*names)
    assert a.fmu.getInteger([a.vr["leg"]]) == b.fmu.getInteger([b.vr["leg"]]) == [3]
    assert a.get("x") != 0.0
    a.close()
    b.close()


def _waypoints_session(fmu_path, text, name="w", **start):
    """A session in initialization mode with scenario = waypoints and the
    text `text` set through fmi2SetString (its status returned)."""
    s = Session(fmu_path, name=name)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.set("scenario", "waypoints")
    for k, v in start.items():
        s.set(k, v)
    return s


def test_a_custom_mission_string_is_tracked(fmu_path):
    """ "10, 5; 10, 105; 60, 105" (spaces allowed): the vehicle starts on
    the first waypoint heading north, tracks the mission to 1e-6 m, turns
    east, and fmi2GetString gives the text back as set."""
    text = "10, 5;10,105 ;  60, 105"
    s = _waypoints_session(fmu_path, text)
    s.fmu.setString([s.vr["waypoints"]], [text])
    s.fmu.exitInitializationMode()
    assert s.fmu.getString([s.vr["waypoints"]]) == [text.encode()]
    assert s.get("x_d", "y_d") == [10.0, 5.0]
    assert s.get("psi_d") == pytest.approx(np.pi / 2, abs=1e-15)
    worst = 0.0
    legs = []
    for _ in range(250):
        s.step(1.0)
        worst = max(worst, s.get("pos_error"))
        legs.append(s.fmu.getInteger([s.vr["leg"]])[0])
    assert worst <= 1e-6
    assert legs[0] == 1 and legs[-1] == 2 and sorted(legs) == legs
    assert s.get("y_d") == pytest.approx(105.0, abs=1e-9) and s.get("x_d") > 100.0
    assert s.get("ubar_d") == 1.0 and s.get("rbar_d") == 0.0
    s.close()


def test_the_default_text_is_the_survey(fmu_path):
    """The start value of waypoints is the survey's points: scenario =
    waypoints with it runs what scenario = survey runs, bit for bit."""
    md = read_model_description(fmu_path)
    start = next(v.start for v in md.modelVariables if v.name == "waypoints")
    assert start.startswith("-34.8, 0; 109.42876039924323, 0;") and start.endswith("0, 100")
    a = simulate(
        fmu_path, stop_time=300.0, output_interval=1.0, start_values={"scenario": "waypoints"}, output=["x", "y", "leg"]
    )
    b = simulate(
        fmu_path, stop_time=300.0, output_interval=1.0, start_values={"scenario": "survey"}, output=["x", "y", "leg"]
    )
    assert np.array_equal(a["x"], b["x"]) and np.array_equal(a["y"], b["y"]) and np.array_equal(a["leg"], b["leg"])


many = "; ".join(f"{10 * i}, 0" for i in range(65))


@pytest.mark.parametrize(
    "text,words",
    [
        ("0,0; 100 0", ["waypoints refused at character 5 (point 2)", "no comma"]),
        ("0,0; 100,abc", ["waypoints refused at character 9 (point 2)", '"abc" is not a number']),
        ("0,0; NaN,100", ["waypoints refused at character 5 (point 2)", '"NaN" is not a finite number']),
        (many, [f"waypoints refused at character {len(many) - len('640, 0')} (point 65)", "more than 64 waypoints"]),
    ],
)
def test_malformed_text_is_refused_naming_the_position(fmu_path, expect_error, text, words):
    """fmi2SetString refuses malformed text with fmi2Error, the message
    naming the character (from 0) and the point (from 1); the text before
    stays."""
    s = _waypoints_session(fmu_path, text)
    expect_error(s, lambda: s.fmu.setString([s.vr["waypoints"]], [text]), *words)
    assert s.fmu.getString([s.vr["waypoints"]])[0].startswith(b"-34.8, 0;")
    s.close()


@pytest.mark.parametrize(
    "text,words",
    [
        ("0, 0", ["invalid waypoints = 1", "a mission needs 2 to 64 waypoints"]),
        ("0,0; 20,0; 20,100", ["invalid waypoints[1] = 20", "too close (m) to the waypoint before"]),
        ("0,0; 100,0; 0,5", ["invalid waypoints[1]", "sharper than 150 deg"]),
    ],
)
def test_a_mission_the_core_refuses_is_refused_naming_the_waypoint(fmu_path, expect_error, text, words):
    """Text that parses but makes no mission (one point, a pair too close
    for the start, a reversal) is refused at fmi2ExitInitializationMode
    with the core's message, naming the waypoint (from 0)."""
    s = _waypoints_session(fmu_path, text)
    s.fmu.setString([s.vr["waypoints"]], [text])
    expect_error(s, s.fmu.exitInitializationMode, *words)
    s.close()


def test_a_custom_mission_in_a_saved_state_replays_bit_for_bit(fmu_path):
    """A state of a custom mission, serialized mid-mission and restored in
    a new instance, carries the text and replays bit for bit."""
    text = "0,0; 100,0; 100,80; 0,80"
    a = _waypoints_session(fmu_path, text, name="wa")
    a.fmu.setString([a.vr["waypoints"]], [text])
    a.fmu.exitInitializationMode()
    a.run_to(150.0, 1.0)
    b = a.state_into_new_session(fmu_path, a.fmu.getFMUState(), "wb")
    b.time = a.time
    assert b.fmu.getString([b.vr["waypoints"]]) == [text.encode()]
    a.run_to(250.0, 1.0)
    b.run_to(250.0, 1.0)
    names = ("x", "y", "psi", "rbar_d")
    assert a.get(*names) == b.get(*names)
    assert a.fmu.getInteger([a.vr["leg"]]) == b.fmu.getInteger([b.vr["leg"]]) == [3]
    a.close()
    b.close()


def test_fmi2_string_calls_refuse_null_wrong_types_and_fixed_changes(fmu_path, expect_error):
    """fmi2SetString refuses a NULL string, a Real through
    fmi2SetString, the String through fmi2GetReal, and a change after
    initialization (waypoints is fixed); fmi2GetString reads the start value
    before anything is set."""
    s = Session(fmu_path, name="strings")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    wp = s.vr["waypoints"]
    assert s.fmu.getString([wp])[0].startswith(b"-34.8, 0; 109.42876039924323, 0;")
    expect_error(s, lambda: s.fmu.setString([wp], [None]), "fmi2SetString: the value of waypoints is NULL")
    expect_error(s, lambda: s.fmu.setString([s.vr["K2"]], ["1"]), "is a Real, not a String")
    expect_error(s, lambda: s.fmu.getReal([wp]), "is a String, not a Real")
    s.fmu.exitInitializationMode()
    expect_error(s, lambda: s.fmu.setString([wp], ["0,0; 100,0"]), "waypoints is a fixed parameter")
    s.close()


def _drawn_missions(count, seed=26):
    """`count` random missions as the page's editor or a script makes
    them (docs/waypoints.md, "Every drawn mission runs"): 2 to 12 points,
    a first leg at any angle, turns of up to 140 deg either way, cruise
    speeds 0.3-1.5 m/s (default radius at most 6.9 m), half on the default
    radius and half on an explicit 8-15 m, every leg long enough for its
    turns and the first for the start; with each, its text, the time to
    run (past its last waypoint) and a current direction."""
    rng = np.random.default_rng(seed)
    missions = []
    for _ in range(count):
        n = int(rng.integers(2, 13))
        speed = float(rng.uniform(0.3, 1.5))
        radius = float(rng.uniform(8.0, 15.0)) if rng.uniform() < 0.5 else 0.0
        r = radius or 7.0
        headings = np.cumsum(
            np.concatenate([[rng.uniform(-np.pi, np.pi)], rng.uniform(-np.radians(140), np.radians(140), n - 2)])
        )
        turns = np.abs(np.diff(headings))
        points = [np.array([rng.uniform(-200, 200), rng.uniform(-200, 200)])]
        for i, h in enumerate(headings):
            need = sum(2.0 * r * np.tan(0.5 * t) + 2.0 * r for t in turns[max(i - 1, 0) : i + 1][-2:])
            length = need * rng.uniform(1.0, 1.5) + (0.7 * speed**2 / 0.02 + 10.0 if i == 0 else 5.0)
            points.append(points[-1] + length * np.array([np.cos(h), np.sin(h)]))
        text = "; ".join(f"{float(p[0])!r}, {float(p[1])!r}" for p in points)
        length = sum(np.linalg.norm(b - a) for a, b in zip(points, points[1:]))
        missions.append(
            (text, speed, radius, length / speed + 1.2 * speed / 0.02 + 30.0, float(rng.uniform(-np.pi, np.pi)))
        )
    return missions


@pytest.mark.parametrize("controller", ["backstepping", "compensated"])
def test_drawn_missions_complete_through_the_fmu(fmu_path, controller):
    """A sample of drawn missions (the core's test runs 1 000): each runs
    through co-simulation past its last waypoint in still water and in a
    0.2 m/s current from a random direction, with either law; tracked to
    1e-6 m in still water. Before, a first leg off the axes and diagonals
    stopped every one at 1.02 s."""
    worst = 0.0
    for text, speed, radius, stop, direction in _drawn_missions(8):
        for current in (0.0, 0.2):
            res = simulate(
                fmu_path,
                stop_time=round(stop),
                output_interval=1.0,
                start_values={
                    "scenario": "waypoints",
                    "waypoints": text,
                    "cruise_speed": speed,
                    "turn_radius": radius,
                    "controller": controller,
                    "current_speed": current,
                    "current_direction": direction,
                },
                output=["pos_error"],
            )
            assert res["time"][-1] == round(stop), text
            assert np.all(np.isfinite(res["pos_error"]))
            if current == 0.0:
                worst = max(worst, float(res["pos_error"].max()))
    print(f"{controller}: largest position error in still water {worst:.3e} m")
    assert worst <= 1e-6


def test_the_first_leg_at_a_generic_angle_runs(fmu_path):
    """ "0, 0; 100, 10" (a first leg at 5.7 deg) stopped in fmi2DoStep at
    1.02 s with the denominator of eq. (6); it runs to its end, its yaw
    rate on the straight start exactly 0."""
    res = simulate(
        fmu_path,
        stop_time=160.0,
        output_interval=0.1,
        start_values={"scenario": "waypoints", "waypoints": "0, 0; 100, 10"},
        output=["pos_error", "rbar_d", "delta"],
    )
    assert res["time"][-1] == 160.0
    assert np.all(res["rbar_d"] == 0.0) and np.all(res["delta"] == 0.0)
    assert res["pos_error"].max() <= 1e-6
