"""The ocean current through the packaged FMU (docs/current.md): a vehicle
at rest in the water drifts with it; the open loop under a current against
an independent integration of (K1)-(K4) with scipy; model exchange against
co-simulation; the compensated law's goal under a current; bad currents
refused; a state saved under a current replayed in a second instance."""

import math

import numpy as np
import pytest
from fmpy import read_model_description
from scipy.integrate import solve_ivp

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.fmi.session import Session, simulate

STATES = ["x", "y", "psi", "u", "v", "r"]
RATED_THRUST = 2.9 * 9.80665  # N, one thruster
LEVER = 0.15  # m, the default lever arm of the thrusters


def _body(speed, direction, psi):
    """The current's body-frame velocity [u_c, v_c] (K1), m/s:
    R(psi)^T [V cos b, V sin b]."""
    cx, cy = speed * math.cos(direction), speed * math.sin(direction)
    return math.cos(psi) * cx + math.sin(psi) * cy, -math.sin(psi) * cx + math.cos(psi) * cy


@pytest.mark.parametrize(
    "speed,direction,psi", [(0.3, 0.7, 0.0), (0.2, -2.0, 1.2), (1.5, 3.0, -2.5), (2.0, math.pi / 2, math.pi)]
)
def test_at_rest_in_the_water_it_drifts_with_the_current(fmu_path, speed, direction, psi):
    """With no thrust and nu = nu_c nothing acts on the vehicle: it drifts,
    x = x0 + V cos(b) t, y = y0 + V sin(b) t, its heading fixed."""
    u_c, v_c = _body(speed, direction, psi)
    start = {
        "controller": "open_loop",
        "start_on_reference": False,
        "x0": 3.0,
        "y0": -4.0,
        "psi0": psi,
        "u0": u_c,
        "v0": v_c,
        "r0": 0.0,
        "current_speed": speed,
        "current_direction": direction,
    }
    res = simulate(
        fmu_path, stop_time=100.0, output_interval=1.0, start_values=start, output=["x", "y", "psi", "r", "u_r", "v_r"]
    )
    t = res["time"]
    assert t[-1] == 100.0
    assert np.max(np.abs(res["x"] - (3.0 + speed * math.cos(direction) * t))) <= 1e-9
    assert np.max(np.abs(res["y"] - (-4.0 + speed * math.sin(direction) * t))) <= 1e-9
    assert np.max(np.abs(res["psi"] - psi)) <= 1e-12 and np.max(np.abs(res["r"])) <= 1e-12
    # At rest in the water.
    assert np.max(np.abs(res["u_r"])) <= 1e-12 and np.max(np.abs(res["v_r"])) <= 1e-12


class Plant:
    """(K1)-(K4) with eq. (2)'s M, C(nu), D(nu) as docs/paper-notes.md
    section 1 writes them, from Table II's derivatives in SNAME form (the
    FMU's parameter start values; damping coefficients d = -derivative)."""

    def __init__(self, p):
        m, xg = p["m"], p["xg"]
        self.m11, self.m22 = m - p["X_udot"], m - p["Y_vdot"]
        self.m23, self.m32 = m * xg - p["Y_rdot"], m * xg - p["N_vdot"]
        self.M = np.array([[self.m11, 0.0, 0.0], [0.0, self.m22, self.m23], [0.0, self.m32, p["Iz"] - p["N_rdot"]]])
        self.lin = np.array([[-p["X_u"], 0.0, 0.0], [0.0, -p["Y_v"], -p["Y_r"]], [0.0, -p["N_v"], -p["N_r"]]])
        # The quadratic terms: row i, column j is multiplied by |nu_j|.
        self.quad = np.array([[-p["X_uu"], 0.0, 0.0], [0.0, -p["Y_vv"], -p["Y_rr"]], [0.0, -p["N_vv"], -p["N_rr"]]])

    def coriolis(self, nu):
        u, v, r = nu
        c13 = -self.m22 * v - (self.m23 + self.m32) * r / 2.0
        c23 = self.m11 * u
        return np.array([[0.0, 0.0, c13], [0.0, 0.0, c23], [-c13, -c23, 0.0]])

    def damping(self, nu):
        return self.lin + self.quad * np.abs(nu)[None, :]

    def rhs(self, t, s, tau, current):
        x, y, psi, u, v, r = s
        c, sn = math.cos(psi), math.sin(psi)
        u_c, v_c = c * current[0] + sn * current[1], -sn * current[0] + c * current[1]  # (K1)
        nu_r = np.array([u - u_c, v - v_c, r])  # (K2)
        nu_r_dot = np.linalg.solve(self.M, tau - self.coriolis(nu_r) @ nu_r - self.damping(nu_r) @ nu_r)  # (K3)
        # (K4), and eq. (1) in the velocity over the ground.
        return [c * u - sn * v, sn * u + c * v, r, nu_r_dot[0] + r * v_c, nu_r_dot[1] - r * u_c, nu_r_dot[2]]


@pytest.fixture(scope="module")
def plant(fmu_path):
    md = read_model_description(fmu_path)
    return Plant({v.name: float(v.start) for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"})


@pytest.mark.parametrize(
    "speed,direction,tau_u,tau_r", [(0.2, 0.7, 9.53, 0.5), (0.5, -2.0, 5.0, -0.3), (1.0, 3.0, 20.0, 1.0)]
)
def test_the_open_loop_in_a_current_is_an_independent_integration_of_the_model(
    fmu_path, plant, speed, direction, tau_u, tau_r
):
    """From rest over the ground under constant thrust in a current: the
    FMU's RK4 (step 1 ms) against scipy's DOP853 at rtol = atol = 1e-13, at
    every communication point over 100 s. Measured at most 1.0e-10 m and
    4.5e-12 m/s (at the default 10 ms step, 1.5e-8 m: RK4's own error)."""
    start = {
        "controller": "open_loop",
        "tau_u_in": tau_u,
        "tau_r_in": tau_r,
        "current_speed": speed,
        "current_direction": direction,
        "step": 0.001,
    }
    res = simulate(
        fmu_path, stop_time=100.0, output_interval=1.0, start_values=start, output=STATES + ["tau_u", "tau_r"]
    )
    # The thrusters deliver what is commanded (no saturation).
    assert np.max(np.abs(res["tau_u"] - tau_u)) <= 1e-12 * tau_u and np.max(np.abs(res["tau_r"] - tau_r)) <= 1e-12
    current = (speed * math.cos(direction), speed * math.sin(direction))
    x0 = [float(res[k][0]) for k in STATES]
    assert x0[1:] == [0.0] * 5
    sol = solve_ivp(
        plant.rhs,
        (0.0, 100.0),
        x0,
        method="DOP853",
        rtol=1e-13,
        atol=1e-13,
        t_eval=res["time"],
        args=(np.array([tau_u, 0.0, tau_r]), current),
    )
    assert sol.success
    errors = {k: float(np.max(np.abs(sol.y[i] - res[k]))) for i, k in enumerate(STATES)}
    print(errors)
    for k in STATES:
        assert errors[k] <= 1e-8, (k, errors)
    # The run is not trivial: the vehicle moved tens of metres and turned.
    assert math.hypot(res["x"][-1], res["y"][-1]) > 10.0 and abs(res["psi"][-1]) > 0.5


def _compensated(scenario, direction, disturbed, speed=0.2):
    return {
        "scenario": scenario,
        "controller": "compensated",
        "current_speed": speed,
        "current_direction": direction,
        **(PAPER_DISTURBANCE if disturbed else {}),
    }


@pytest.mark.parametrize("disturbed", [False, True], ids=["still", "disturbed"])
@pytest.mark.parametrize("k", [1, 5])
def test_cvode_matches_cosimulation_in_a_current(fmu_path, k, disturbed):
    """Model exchange integrates the derivatives under the current input
    in force: CVode at rtol 1e-8 on the circle with 0.2 m/s from 45 or 225
    deg, against co-simulation, as tests/test_model_exchange.py requires of
    the disturbed cases. Measured: steady errors agree to 0.09 % at most,
    |x, y| within 9e-5 m."""
    start = _compensated("circle", k * math.pi / 4, disturbed)
    out = ["x", "y", "pos_error", "heading_error"]
    me = simulate(
        fmu_path,
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-8,
        stop_time=500.0,
        output_interval=1.0,
        start_values=start,
        output=out,
    )
    cs = simulate(fmu_path, stop_time=500.0, output_interval=1.0, start_values=start, output=out)

    def last(res):
        return res["time"] >= 400.0

    me_pos, cs_pos = np.median(me["pos_error"][last(me)]), np.median(cs["pos_error"][last(cs)])
    me_head, cs_head = (
        np.median(np.abs(me["heading_error"][last(me)])),
        np.median(np.abs(cs["heading_error"][last(cs)])),
    )
    gap = max(np.abs(np.interp(cs["time"], me["time"], me[c]) - cs[c]).max() for c in ("x", "y"))
    print(
        f"steady pos_error ME {me_pos:.4e}, CS {cs_pos:.4e} m; heading ME {me_head:.4e}, CS {cs_head:.4e} rad; gap {gap:.2e} m"
    )
    assert me["time"][-1] == 500.0
    # Under a current the steady error is not zero: it is the law's, not
    # the solver's.
    assert cs_pos > 1e-4
    assert abs(me_pos - cs_pos) <= 0.01 * cs_pos
    # The vehicle crabs into the current.
    assert cs_head > 0.05 and abs(me_head - cs_head) <= 0.01 * cs_head
    assert gap < 1e-3


@pytest.mark.parametrize("disturbed", [False, True], ids=["still", "disturbed"])
@pytest.mark.parametrize("scenario", ["circle", "sinusoid"])
def test_the_compensated_law_holds_the_track_in_a_current(fmu_path, scenario, disturbed):
    """The goal of core/tests/current.rs through the FMU: under 0.2 m/s from
    each of 8 directions, with and without the paper's disturbance, the
    steady position error (max over 300-500 s) is at most 0.01 m, the error
    stays within 0.5 m from 60 s at the latest, and the steady thrust is
    within the rating. Measured at most 9.23e-3 m (sinusoid without the
    disturbance, current along x), within 0.5 m from 53.8 s, 8.8 N; on the
    circle the estimate of the current is off by at most 8.7e-3 m/s."""
    worst = 0.0
    for k in range(8):
        direction = k * math.pi / 4
        res = simulate(
            fmu_path,
            stop_time=500.0,
            output_interval=0.1,
            start_values=_compensated(scenario, direction, disturbed),
            output=["pos_error", "tau_u", "tau_r", "current_x_hat", "current_y_hat"],
        )
        t = res["time"]
        steady = t >= 300.0
        pos = float(np.max(res["pos_error"][steady]))
        outside = t[res["pos_error"] > 0.5]
        t_p = 0.5 * (res["tau_u"] + res["tau_r"] / LEVER)
        t_s = 0.5 * (res["tau_u"] - res["tau_r"] / LEVER)
        thrust = max(np.max(np.abs(t_p[steady])), np.max(np.abs(t_s[steady])))
        miss = math.hypot(
            res["current_x_hat"][-1] - 0.2 * math.cos(direction), res["current_y_hat"][-1] - 0.2 * math.sin(direction)
        )
        print(
            f"{scenario} {k * 45} deg: steady {pos:.3e} m, within 0.5 m from {outside[-1] if len(outside) else 0.0:.1f} s, "
            f"thrust {thrust:.2f} N, estimate off by {miss:.1e} m/s"
        )
        assert pos <= 0.01, (k, pos)
        assert len(outside) == 0 or outside[-1] <= 60.0, (k, outside[-1])
        assert thrust <= RATED_THRUST, (k, thrust)
        if scenario == "circle":
            # The heading turns all the way round: the current is told from
            # a body force.
            assert miss <= 0.01, (k, miss)
        worst = max(worst, pos)
    # Not trivially small: the current leaves an error of millimetres.
    assert worst > 1e-3


def test_bad_currents_are_refused_naming_the_variable_and_change_nothing(fmu_path, expect_error):
    s = Session(fmu_path, name="current_bad")
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    expect_error(s, lambda: s.set("current_speed", -0.1), "current_speed = -0.1 refused: below its minimum 0")
    assert s.get("current_speed") == 0.0
    s.set("controller", "compensated")
    s.set("current_speed", 0.2)
    s.set("current_direction", 1.0)
    s.fmu.exitInitializationMode()
    reference = Session(fmu_path, name="current_ref")
    reference.start({"controller": "compensated", "current_speed": 0.2, "current_direction": 1.0})
    s.run_to(20.0, 1.0)
    reference.run_to(20.0, 1.0)
    cases = [
        ("current_speed", math.nan, "current_speed = NaN refused: must be a finite number"),
        ("current_speed", math.inf, "current_speed = inf refused: must be a finite number"),
        ("current_speed", -1e-9, "current_speed = -1e-9 refused: below its minimum 0"),
        ("current_speed", 2.5, "current_speed = 2.5 refused: above its maximum 2"),
        ("current_direction", math.nan, "current_direction = NaN refused: must be a finite number"),
        ("current_direction", -math.inf, "current_direction = -inf refused: must be a finite number"),
        ("current_direction", 1e300, "current_direction = 1e300 refused: above its maximum 1000"),
        ("K_int", -0.01, "K_int = -0.01 refused: below its minimum 0"),
        ("K_cur", math.nan, "K_cur = NaN refused: must be a finite number"),
    ]
    for name, bad, message in cases:
        before = s.get(name)
        expect_error(s, lambda: s.set(name, bad), message)
        assert s.get(name) == before
    # Four turns more is the same water.
    s.set("current_direction", 1.0 + 8.0 * math.pi)
    s.set("current_direction", 1.0)
    # Nothing changed: the run goes on bit for bit as one that never saw them.
    s.run_to(60.0, 1.0)
    reference.run_to(60.0, 1.0)
    names = STATES + ["u_r", "v_r", "current_x_hat", "current_y_hat"]
    assert s.get(*names) == reference.get(*names)
    assert s.get("current_speed", "current_direction") == [0.2, 1.0]
    s.close()
    reference.close()


TRACED = [
    "x",
    "y",
    "psi",
    "u_r",
    "v_r",
    "crab_angle",
    "current_x_hat",
    "current_y_hat",
    "tau_dis_u_hat",
]  # the outputs the replay tests compare


def test_a_state_saved_in_a_current_replays_bit_for_bit_in_a_second_instance(fmu_path, expect_error):
    """The current's inputs and the extension's states are FMU state: a
    state serialized under a current and loaded into an instance started in
    still water replays bit for bit, current included; a state of the
    previous format is refused by its version."""
    a = Session(fmu_path, name="current_a")
    a.start({"controller": "compensated", "current_speed": 0.2, "current_direction": 2.5, **PAPER_DISTURBANCE})
    a.run_to(30.0, 0.5)
    state = a.fmu.getFMUState()
    blob = a.fmu.serializeFMUState(state)
    first = a.trace(TRACED, 80.0)
    # A different current after the save is not part of the state.
    a.set("current_speed", 0.4)
    a.run_to(85.0, 0.5)
    b = a.state_into_new_session(fmu_path, state, "current_b")
    assert b.get("current_speed", "current_direction") == [0.2, 2.5]
    b.time = 30.0
    second = b.trace(TRACED, 80.0)
    assert np.array_equal(first, second)
    # The estimate of the current has moved off zero by then.
    assert abs(first[-1, 6]) > 0.01 or abs(first[-1, 7]) > 0.01
    # The envelope's format version (bytes 8..12) is the layout's: an older
    # one is refused, saying so.
    old = bytearray(blob)
    version = int.from_bytes(blob[8:12], "little")
    assert version > 2
    old[8:12] = (2).to_bytes(4, "little")
    c = Session(fmu_path, name="current_c")
    c.start()
    expect_error(
        c, lambda: c.fmu.deSerializeFMUstate(bytes(old)), f"format version 2, this FMU reads version {version}"
    )
    for s in (a, b, c):
        s.close()
