"""The compensated controller (`controller = "compensated"`,
docs/compensated.md) through FMPy: its targets under the paper's
disturbance and a slowly varying one, the paper's numbers without
disturbance, its observer's estimates as outputs and FMU state, reset,
and refused values. With its defaults the law estimates a current too
(K_int, K_cur; tests/test_current.py has it in one); `PREVIOUS` is the law
without that extension, bit for bit the law before it, where a test pins
that law's numbers."""

import math

import numpy as np
import pytest

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.session import Session, simulate

RATED_THRUST = 2.9 * 9.80665  # N, one thruster
OUT = ["pos_error", "heading_error", "tau_u", "tau_r", "tau_dis_u_hat", "tau_dis_v_hat", "tau_dis_r_hat"]
# The compensated law without the integral part and the current estimate,
# at the observer bandwidth it had before them: the previous law bit for bit.
PREVIOUS = {"L_obs": 1.0, "K_int": 0.0, "K_cur": 0.0}


def run(fmu_path, start, inputs=None):
    res = simulate(
        fmu_path,
        stop_time=500.0,
        output_interval=0.1,
        start_values=start,
        output=OUT,
        input=inputs,
    )
    t = res["time"]
    steady = t >= 300.0
    lever = 0.15
    t_p = 0.5 * (res["tau_u"] + res["tau_r"] / lever)
    t_s = 0.5 * (res["tau_u"] - res["tau_r"] / lever)
    outside = t[res["pos_error"] > 0.5]
    return {
        "steady": float(np.max(res["pos_error"][steady])),
        "peak": float(np.max(res["pos_error"])),
        "within_from": float(outside[-1]) if len(outside) else 0.0,
        "heading_deg": float(np.degrees(np.max(np.abs(res["heading_error"][steady])))),
        "thrust": float(max(np.max(np.abs(t_p[steady])), np.max(np.abs(t_s[steady])))),
        "estimate": [float(res[c][-1]) for c in OUT[4:]],
    }


@pytest.mark.parametrize("scenario", ["circle", "sinusoid"])
def test_meets_the_specification_under_the_papers_disturbance(fmu_path, scenario):
    """With the defaults: until the heading has turned enough the estimate
    cannot tell the body force from a current and takes part of it for one,
    so the error is not at the numerical floor, but within the goal."""
    paper = run(fmu_path, {"scenario": scenario, **PAPER_DISTURBANCE})
    comp = run(fmu_path, {"scenario": scenario, "controller": "compensated", **PAPER_DISTURBANCE})
    assert paper["steady"] > 1.0, paper  # the paper's law: 1.14 m / 1.11 m
    assert comp["steady"] <= 0.01, comp  # measured 3.1e-3 m (circle), 1.9e-3 m (sinusoid)
    # Within Table I's 0.5 m over the whole run (measured peak 0.463 m).
    assert comp["peak"] <= 0.49 and comp["within_from"] == 0.0, comp
    assert comp["thrust"] <= RATED_THRUST, comp  # measured 7.1 N (circle), 4.6 N (sinusoid)
    # It crabs into the side force: beyond the +-2 deg heading limit
    # (measured 5.2 deg, 4.4 deg).
    assert 4.0 < comp["heading_deg"] < 6.0, comp


@pytest.mark.parametrize("scenario", ["circle", "sinusoid"])
def test_without_its_extension_it_cancels_the_papers_disturbance_to_the_floor(fmu_path, scenario):
    """The previous law's numbers (`PREVIOUS`): the estimate is the force
    itself, and the error is at the numerical floor."""
    comp = run(fmu_path, {"scenario": scenario, "controller": "compensated", **PAPER_DISTURBANCE, **PREVIOUS})
    assert comp["steady"] <= 1e-9, comp  # measured 7.4e-13 m (circle), 1.5e-12 m (sinusoid)
    # Within Table I's 0.5 m over the whole run (measured peak 0.479 m).
    assert comp["peak"] <= 0.49 and comp["within_from"] == 0.0, comp
    assert comp["thrust"] <= RATED_THRUST, comp  # measured about 7 N
    assert comp["estimate"] == pytest.approx([5.0, 5.0, 2.0], abs=1e-9)
    assert 4.0 < comp["heading_deg"] < 6.0, comp


@pytest.mark.parametrize("scenario", ["circle", "sinusoid"])
def test_without_disturbance_it_is_the_papers_law(fmu_path, scenario):
    paper = run(fmu_path, {"scenario": scenario})
    comp = run(fmu_path, {"scenario": scenario, "controller": "compensated"})
    assert comp["steady"] <= 1e-6 and abs(comp["steady"] - paper["steady"]) <= 1e-6
    assert abs(comp["peak"] - paper["peak"]) <= 1e-6
    if scenario == "circle":
        assert comp["peak"] <= 0.05, comp  # measured 0.036 m
    assert np.max(np.abs(comp["estimate"])) < 1e-9


@pytest.mark.parametrize("scenario", ["circle", "sinusoid"])
def test_a_slowly_varying_sway_force_is_tracked(fmu_path, scenario):
    t = np.arange(0.0, 500.01, 0.01)
    inputs = np.zeros(len(t), dtype=[("time", np.float64), ("tau_dis_v", np.float64)])
    inputs["time"] = t
    inputs["tau_dis_v"] = 5.0 + 2.0 * np.sin(2.0 * math.pi * t / 100.0)
    start = {"scenario": scenario, "controller": "compensated", "tau_dis_u": 5.0, "tau_dis_r": 2.0}
    comp = run(fmu_path, start, inputs)
    # Measured 4.7e-3 m (circle), 7.6e-3 m (sinusoid); without the
    # extension 0.012 m, 0.013 m.
    assert comp["steady"] <= 0.1, comp


def test_without_its_extension_the_estimate_follows_a_varying_force_with_its_lag(fmu_path):
    """The previous law's numbers (`PREVIOUS`), on the circle under the
    varying sway force: the observer finds the constant surge force and yaw
    moment to rounding, and the sway force with the lag
    max|dY/dt| / L_obs = 2 * 2 pi / 100 N/s / 1 1/s = 0.126 N."""
    t = np.arange(0.0, 500.01, 0.01)
    inputs = np.zeros(len(t), dtype=[("time", np.float64), ("tau_dis_v", np.float64)])
    inputs["time"] = t
    inputs["tau_dis_v"] = 5.0 + 2.0 * np.sin(2.0 * math.pi * t / 100.0)
    start = {"controller": "compensated", "tau_dis_u": 5.0, "tau_dis_r": 2.0, **PREVIOUS}
    res = simulate(
        fmu_path,
        stop_time=500.0,
        output_interval=0.01,
        start_values=start,
        input=inputs,
        output=["tau_dis_v", "tau_dis_u_hat", "tau_dis_v_hat", "tau_dis_r_hat"],
    )
    steady = res["time"] >= 300.0
    errors = [
        float(np.max(np.abs(res[f"tau_dis_{k}_hat"][steady] - want[steady])))
        for k, want in [("u", np.full(len(steady), 5.0)), ("v", res["tau_dis_v"]), ("r", np.full(len(steady), 2.0))]
    ]
    print(errors)
    assert errors[0] < 1e-9 and errors[2] < 1e-9, errors
    assert 0.1 < errors[1] < 0.13, errors


TRACED = [
    "x",
    "y",
    "psi",
    "delta",
    "tau_u",
    "tau_dis_u_hat",
    "tau_dis_v_hat",
    "tau_dis_r_hat",
]  # the outputs the replay tests compare


def test_the_estimates_are_fmu_state_replayed_bit_for_bit_and_cleared_by_reset(fmu_path):
    a = Session(fmu_path, name="comp_a")
    a.start({"controller": "compensated", **PAPER_DISTURBANCE})
    a.run_to(5.0, 0.5)
    # On its way: well off zero and not settled (5.027 N at 5 s, 5.045 N
    # after 500 s).
    assert 1.0 < a.get("tau_dis_u_hat") and abs(a.get("tau_dis_u_hat") - 5.0) > 1e-3
    state = a.fmu.getFMUState()
    first = a.trace(TRACED, 40.0)
    a.fmu.setFMUState(state)
    a.time = 5.0
    assert np.array_equal(first, a.trace(TRACED, 40.0))
    b = a.state_into_new_session(fmu_path, state, "comp_b")
    b.time = 5.0
    assert np.array_equal(first, b.trace(TRACED, 40.0))
    # fmi2Reset clears the observer with everything else.
    a.fmu.reset()
    a.start({"controller": "compensated"})
    assert a.get("tau_dis_u_hat", "tau_dis_v_hat", "tau_dis_r_hat") == [0.0, 0.0, 0.0]
    a.run_to(5.0, 0.5)
    assert max(abs(v) for v in a.get("tau_dis_u_hat", "tau_dis_v_hat", "tau_dis_r_hat")) < 1e-9
    a.close()
    b.close()


def test_observer_parameters_are_tunable_and_bad_values_refused(fmu_path, expect_error):
    """Without the extension (`PREVIOUS`), so that the estimate is the force
    itself."""
    s = Session(fmu_path, name="comp_bad")
    s.start({"controller": "compensated", **PAPER_DISTURBANCE, **PREVIOUS})
    s.run_to(10.0, 1.0)
    for name in ("L_obs", "dis_max_force", "dis_max_moment"):
        before = s.get(name)
        for bad in (0.0, -1.0, math.nan, math.inf):
            expect_error(s, lambda: s.set(name, bad), name)
            assert s.get(name) == before
    # The extension's rates may be 0 (off), not negative.
    for name in ("K_int", "K_cur"):
        for bad in (-1e-9, -1.0, math.nan, math.inf, 1e300):
            expect_error(s, lambda: s.set(name, bad), name)
            assert s.get(name) == 0.0
    # A tighter bound takes effect at once: the sway estimate used is
    # clipped, the estimate itself (the output) still converges.
    s.set("dis_max_force", 1.0)
    s.run_to(60.0, 1.0)
    assert s.get("tau_dis_v_hat") == pytest.approx(5.0, abs=1e-3)
    s.close()
