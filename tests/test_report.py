"""The report (auvtools.report) on a short horizon: every figure and table is
written, and the table's numbers are those of separate FMPy runs of the same
cases; the table in docs/reproduction.md is that of a full 500 s run."""

import csv
import hashlib
import math
import os
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from PIL import Image

from auvtools.fmi.cases import PAPER_CASES
from auvtools.fmi.cases import PAPER_DISTURBANCE as DISTURBANCE
from auvtools.fmi.session import selectors, simulate

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
STOP = 120.0
INTERVAL = 0.01  # the report's default communication step

FIGURES = [
    "fig4_circle_paths.png",
    "fig5_circle_errors.png",
    "fig6_circle_thrusters.png",
    "fig7_sinusoid_paths.png",
    "fig8_sinusoid_errors.png",
    "fig9_sinusoid_thrusters.png",
    "allowable_limits.png",
    "printed_gain.png",
    "printed_trajectories.png",
    "compensated_paths.png",
    "compensated_errors.png",
    "compensated_observer.png",
    "current_errors.png",
    "current_paths.png",
    "current_thrust.png",
    "survey_paths.png",
    "survey_errors.png",
    "survey_thrust.png",
]

# Cases that run to the end, with their start values, written out here
# rather than taken from the script.
COMPLETED = {
    **PAPER_CASES,
    "circle_disturbed_K2_2": {"scenario": "circle", "K2": 2.0, **DISTURBANCE},
    "circle_as_printed": {"scenario": "circle_as_printed"},
    "circle_as_printed_disturbed": {"scenario": "circle_as_printed", **DISTURBANCE},
}
# Beyond the paper: the compensated law and a slowly varying sway force,
# 5 N +- 2 N with a period of 100 s, the input tau_dis_v set at every
# 0.01 s communication point.
PAPER_LAW_RUNS, COMPENSATED_RUNS = set(), set()
for _shape in ("circle", "sinusoid"):
    _base = PAPER_CASES[f"{_shape}_disturbed"]
    COMPLETED.update(
        {
            f"{_shape}_disturbed_paper_law": _base,
            f"{_shape}_disturbed_compensated": {**_base, "controller": "compensated"},
            f"{_shape}_varying": _base,
            f"{_shape}_varying_compensated": {**_base, "controller": "compensated"},
        }
    )
    PAPER_LAW_RUNS |= {f"{_shape}_disturbed", f"{_shape}_disturbed_paper_law", f"{_shape}_varying"}
    COMPENSATED_RUNS |= {f"{_shape}_disturbed_compensated", f"{_shape}_varying_compensated"}
VARYING = {c for c in COMPLETED if "_varying" in c}
ESTIMATES = {
    "u": "steady_dis_u_hat_error_max_N",
    "v": "steady_dis_v_hat_error_max_N",
    "r": "steady_dis_r_hat_error_max_Nm",
}
# Cases the FMU stops, with the stop time the FMU's own tests establish.
STOPPED = {
    "circle_K2_2": ({"scenario": "circle", "K2": 2.0}, 34.03),
    "sinusoid_K2_2": ({"scenario": "sinusoid", "K2": 2.0}, 34.03),
    "sinusoid_disturbed_K2_2": ({"scenario": "sinusoid", "K2": 2.0, **DISTURBANCE}, None),
    "sinusoid_as_printed": ({"scenario": "sinusoid_as_printed"}, 49.99),
    "sinusoid_as_printed_disturbed": ({"scenario": "sinusoid_as_printed", **DISTURBANCE}, None),
}
OUTPUT = [
    "pos_error",
    "heading_error",
    "x_e",
    "y_e",
    "psi_e",
    "tau_u",
    "tau_r",
    "n_p",
    "n_s",
    "D_r",
    "tau_dis_u",
    "tau_dis_v",
    "tau_dis_r",
    "tau_dis_u_hat",
    "tau_dis_v_hat",
    "tau_dis_r_hat",
]

# Both runs take the same 0.01 s communication points, so they see the same
# numbers; the CSV holds 12 significant digits.
REL = 1e-9


def sway_input(stop):
    """The varying sway force as FMPy's input signal: a sample at every
    communication point, so that FMPy sets exactly 5 + 2 sin(2 pi t / 100)
    before the step from t."""
    t = np.arange(round(stop / INTERVAL) + 1) * INTERVAL
    signal = np.zeros(len(t), dtype=[("time", np.float64), ("tau_dis_v", np.float64)])
    signal["time"] = t
    signal["tau_dis_v"] = 5.0 + 2.0 * np.sin(2.0 * np.pi * t / 100.0)
    return signal


def fmpy_run(fmu_path, case, stop):
    """FMPy's simulate_fmu of a completed case, thruster speeds in rpm."""
    extra = {"input": sway_input(stop)} if case in VARYING else {}
    return in_rpm(
        simulate(
            fmu_path, stop_time=stop, output_interval=INTERVAL, start_values=COMPLETED[case], output=OUTPUT, **extra
        )
    )


def run_report(fmu_path, out, stop):
    return subprocess.run(
        [sys.executable, "-m", "auvtools.report", "--fmu", fmu_path, "--out", str(out), "--stop-time", str(stop)],
        check=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
    )


@pytest.fixture(scope="module")
def report(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    proc = run_report(fmu_path, out, STOP)
    rows = {r["case"]: r for r in csv.DictReader(open(out / "results.csv", newline=""))}
    return out, rows, proc.stdout


def number(text):
    return None if text in ("never", "n/a") else float(text)


def close(a, b, rel=REL, abs_=1e-12):
    if a is None or b is None:
        return a is None and b is None
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_)


RPM_PER_RAD_S = 30.0 / math.pi


def rated_rpm(fmu_path):
    """k_thrust is in N/(rad/s)^2: the root is in rad/s."""
    start = {
        v.name: float(v.start)
        for v in read_model_description(fmu_path).modelVariables
        if v.name in ("k_thrust", "max_thrust")
    }
    return math.sqrt(start["max_thrust"] / start["k_thrust"]) * RPM_PER_RAD_S


def in_rpm(res):
    """FMPy's result with the thruster speeds (rad/s) in rpm, as the report shows them."""
    return {k: res[k] * RPM_PER_RAD_S if k in ("n_p", "n_s") else res[k] for k in res.dtype.names}


def entry_time(t, inside):
    """Earliest sample time t_k with `inside` true at every sample from k on."""
    holds_to_end = np.logical_and.accumulate(inside[::-1])[::-1]
    return float(t[np.argmax(holds_to_end)]) if holds_to_end[-1] else None


def start_value(fmu_path, name):
    return next(float(v.start) for v in read_model_description(fmu_path).modelVariables if v.name == name)


def expected(res, stop, rated, k_thrust=None, compensated=False):
    t = res["time"]
    head = np.degrees(np.abs(res["heading_error"]))
    steady = t >= 0.6 * stop - 1e-6
    n = np.maximum(np.abs(res["n_p"]), np.abs(res["n_s"]))
    steady_max = (lambda a: a[steady].max()) if steady.any() else (lambda a: None)
    want = {
        "steady_pos_error_max_m": steady_max(res["pos_error"]),
        "steady_heading_error_max_deg": steady_max(head),
        "steady_x_e_max_m": steady_max(np.abs(res["x_e"])),
        "steady_y_e_max_m": steady_max(np.abs(res["y_e"])),
        "steady_psi_e_max_deg": steady_max(np.degrees(np.abs(res["psi_e"]))),
        "peak_pos_error_m": res["pos_error"].max(),
        "peak_heading_error_deg": head.max(),
        "min_D_r": res["D_r"].min(),
        "peak_tau_u_N": np.abs(res["tau_u"]).max(),
        "peak_tau_r_Nm": np.abs(res["tau_r"]).max(),
        "peak_n_p_rpm": np.abs(res["n_p"]).max(),
        "peak_n_s_rpm": np.abs(res["n_s"]).max(),
        "peak_rpm": n.max(),
        "rated_rpm": rated,
        "time_over_rating_s": INTERVAL * np.count_nonzero(n[1:] > rated),
        "t_enter_pos_s": entry_time(t, res["pos_error"] <= 0.5),
        "t_enter_heading_s": entry_time(t, head <= 2.0),
        "t_enter_limits_s": entry_time(t, (res["pos_error"] <= 0.5) & (head <= 2.0)),
    }
    if k_thrust is not None:
        # T = k n^2 with n in rad/s.
        thrust = k_thrust * (n / RPM_PER_RAD_S) ** 2
        want["peak_thrust_N"] = thrust.max()
        want["steady_thrust_max_N"] = steady_max(thrust)
    for axis, key in ESTIMATES.items():
        error = np.abs(res[f"tau_dis_{axis}_hat"] - res[f"tau_dis_{axis}"])
        want[key] = steady_max(error) if compensated else None
    return want


def test_every_figure_is_a_distinct_legible_png(report):
    out, _, stdout = report
    digests = set()
    for name in FIGURES:
        path = out / name
        assert path.exists(), name
        assert 30_000 < path.stat().st_size < 300_000, (name, path.stat().st_size)
        with Image.open(path) as im:
            assert im.format == "PNG"
            assert im.size[0] >= 1000 and im.size[1] >= 500, (name, im.size)
            pixels = np.asarray(im.convert("RGB"))
        # Drawn on: a good share of non-white pixels, in many colours
        # (lines in several colours, anti-aliased text).
        inked = np.any(pixels < 200, axis=2).mean()
        assert 0.02 < inked < 0.6, (name, inked)
        assert len(np.unique(pixels.reshape(-1, 3), axis=0)) > 200, name
        digests.add(hashlib.sha256(path.read_bytes()).hexdigest())
    assert len(digests) == len(FIGURES)
    assert f"wrote {len(FIGURES)} figures" in stdout


def test_table_has_every_case_and_the_short_run_window(report):
    _, rows, _ = report
    assert set(rows) == set(COMPLETED) | set(STOPPED)
    for r in rows.values():
        assert float(r["stop_time_s"]) == STOP
        assert float(r["steady_from_s"]) == pytest.approx(0.6 * STOP)
        assert float(r["steady_to_s"]) == STOP


@pytest.mark.parametrize("case", COMPLETED)
def test_completed_cases_match_a_separate_fmpy_run(fmu_path, report, case):
    _, rows, _ = report
    row = rows[case]
    assert row["completed"] == "yes" and float(row["end_time_s"]) == pytest.approx(STOP)
    res = fmpy_run(fmu_path, case, STOP)
    want = expected(res, STOP, rated_rpm(fmu_path), start_value(fmu_path, "k_thrust"), case in COMPENSATED_RUNS)
    for key, value in want.items():
        assert close(number(row[key]), value), (key, row[key], value)
    want = {"scenario": "circle", "controller": "backstepping", **COMPLETED[case]}
    assert [int(row["scenario"]), int(row["controller"])] == [
        selectors(fmu_path).value(k, want[k]) for k in ("scenario", "controller")
    ]
    assert float(row["tau_dis_v_amplitude"]) == (2.0 if case in VARYING else 0.0)
    # What the numbers say about the physics, on this 120 s horizon.
    pos = float(row["steady_pos_error_max_m"])
    disturbed = "tau_dis_v" in COMPLETED[case]
    if disturbed and case not in COMPENSATED_RUNS:
        assert 0.5 < pos < 2.0 and row["t_enter_pos_s"] == "never", (pos, row["t_enter_pos_s"])
    elif case in COMPENSATED_RUNS:
        assert_compensated_targets(row, settled=False)
    else:
        assert pos < 0.1 and row["t_enter_pos_s"] != "never"
    if disturbed:
        # 5 N of side force: the heading is never within 2 deg for good,
        # whichever the law.
        assert row["t_enter_heading_s"] == "never" and float(row["steady_heading_error_max_deg"]) > 2.0


def assert_compensated_targets(row, settled=True):
    """The compensated law's targets (docs/compensated.md), with margins;
    `settled`: the steady window is the goal's, 300-500 s.

    With its defaults the law also estimates a current, and its estimate of
    the body force is not the force: until the heading has turned it takes
    part of the force for a current (docs/compensated.md section 9;
    measured up to 0.7 N off on the circle, 5.5 N on the sinusoid), so the
    estimate is no target of these runs. tests/test_compensated.py checks
    the law without that extension, whose estimate is the force."""
    pos = float(row["steady_pos_error_max_m"])
    if settled:
        # Measured 3.1e-3 m (circle), 1.9e-3 m (sinusoid); varying 4.7e-3 m,
        # 7.6e-3 m.
        assert pos <= (0.1 if row["case"] in VARYING else 0.01), (row["case"], pos)
    else:
        # On the short run the steady window is 72-120 s, where the integral
        # part and the current estimate (rates 0.02 and 0.05 1/s) have not
        # settled: measured 0.0117 m (circle), 6.2e-3 m (sinusoid); varying
        # 0.014 m, 6.0e-3 m. The goal is checked in its own window by
        # test_compensated_law_meets_its_targets_over_500_s.
        assert pos <= (0.1 if row["case"] in VARYING else 0.02), (row["case"], pos)
    assert row["t_enter_pos_s"] != "never" and float(row["t_enter_pos_s"]) <= 60.0, row["t_enter_pos_s"]
    # Thrust: within the 2.9 kgf rating in the steady window; over the run
    # too on the circle (the sinusoid's reference turns at 50 s, where the
    # paper's law exceeds the rating as well).
    assert float(row["steady_thrust_max_N"]) <= float(row["rated_thrust_N"]), row["steady_thrust_max_N"]
    if row["case"].startswith("circle"):
        assert float(row["peak_thrust_N"]) <= float(row["rated_thrust_N"]), row["peak_thrust_N"]
    if settled and row["case"] == "circle_disturbed_compensated":
        # The circle turns the heading all the way round, which lets the
        # estimate tell the body force from a current: within 1 N of it
        # (measured 0.29 N, 0.70 N, 0.14 N m).
        assert all(float(row[k]) < 1.0 for k in ESTIMATES.values()), [row[k] for k in ESTIMATES.values()]


@pytest.mark.parametrize("case", STOPPED)
def test_stopped_cases_end_where_the_fmu_stops(fmu_path, report, case):
    _, rows, _ = report
    row = rows[case]
    start, stop_at = STOPPED[case]
    end = float(row["end_time_s"])
    assert row["completed"] == "no"
    if stop_at is not None:
        assert end == pytest.approx(stop_at, abs=1e-9)
    assert "D_r" in row["message"] and "fell below 0.1" in row["message"], row["message"]
    assert f"K2 = {start.get('K2', 0.5):g}" in row["message"], row["message"]
    for key in ("steady_pos_error_max_m", "steady_heading_error_max_deg", "steady_x_e_max_m"):
        assert row[key] == "n/a"
    for key in ("t_enter_pos_s", "t_enter_heading_s", "t_enter_limits_s"):
        assert row[key] == "never"
    # FMPy alone: the same case runs up to the last sample of the report ...
    res = in_rpm(simulate(fmu_path, stop_time=end, output_interval=INTERVAL, start_values=start, output=OUTPUT))
    want = expected(res, STOP, rated_rpm(fmu_path))
    for key in (
        "peak_tau_u_N",
        "peak_tau_r_Nm",
        "peak_n_p_rpm",
        "peak_n_s_rpm",
        "min_D_r",
        "peak_pos_error_m",
        "time_over_rating_s",
    ):
        assert close(number(row[key]), want[key]), (key, row[key], want[key])
    # ... and fails on the next step.
    with pytest.raises(FMICallException):
        simulate(fmu_path, stop_time=end + INTERVAL, output_interval=INTERVAL, start_values=start, output=OUTPUT)


def table_rows(text, marker="results"):
    """The data rows of the table between its markers, as lists of cells."""
    body = text.split(f"<!-- {marker}:begin -->")[1].split(f"<!-- {marker}:end -->")[0]
    cells = [[c.strip() for c in line.strip().strip("|").split("|")] for line in body.strip().splitlines()]
    return [c for c in cells[2:] if not c[0].startswith("*")]


def test_markdown_table_shows_the_csv_numbers(report):
    out, rows, _ = report
    md = table_rows((out / "results.md").read_text())
    assert len(md) == len(rows)
    order = list(rows.values())
    columns = [
        "steady_pos_error_max_m",
        "steady_heading_error_max_deg",
        "peak_tau_u_N",
        "peak_tau_r_Nm",
        "peak_rpm",
        "peak_thrust_N",
        "time_over_rating_s",
        "t_enter_pos_s",
        "t_enter_heading_s",
        "t_enter_limits_s",
    ]
    for cells, row in zip(md, order):
        assert len(cells) == 12, cells
        if row["completed"] == "yes":
            assert cells[1] == f"to {STOP:g} s"
        else:
            assert cells[1] == f"**stopped at {float(row['end_time_s']):.2f} s**"
        for text, key in zip(cells[2:], columns):
            v = number(row[key])
            if v is None:
                assert text == row[key], (key, text, row[key])
                continue
            shown = float(text)
            # Rounded to 0.01 s for times; otherwise to integers from 100 up,
            # 3 significant digits down to 1e-3, 2 below.
            if key.startswith("t_enter"):
                tol = 0.005
            else:
                tol = 0.5 if abs(v) >= 100 else (0.006 if abs(v) >= 1e-3 else 0.05) * abs(v)
            assert abs(shown - v) <= tol + 1e-12, (row["case"], key, text, v)
    assert "fmi2Error" in (out / "results.md").read_text()
    # The table of the laws: the CSV's numbers of the cases beyond the paper.
    laws = table_rows((out / "results.md").read_text(), "compensated")
    beyond = [r for r in order if r["group"].startswith("beyond the paper")]
    assert len(laws) == len(beyond) == 8
    for cells, row in zip(laws, beyond):
        assert len(cells) == 10, cells
        assert cells[1] == ("compensated" if row["case"] in COMPENSATED_RUNS else "paper's law"), (cells, row["case"])
        for text, key in zip(
            cells[3:],
            [
                "steady_pos_error_max_m",
                "t_enter_pos_s",
                "steady_heading_error_max_deg",
                "peak_thrust_N",
                "steady_thrust_max_N",
                "time_over_rating_s",
                "steady_dis_v_hat_error_max_N",
            ],
        ):
            v = number(row[key])
            if v is None:
                assert text == row[key], (key, text, row[key])
            else:
                tol = 0.005 if key.startswith("t_enter") else (0.006 if abs(v) >= 1e-3 else 0.05) * abs(v)
                assert abs(float(text) - v) <= tol + 1e-12, (row["case"], key, text, v)


@pytest.fixture(scope="module")
def full_report(fmu_path, tmp_path_factory):
    """The report of `make report`: T = 500 s."""
    out = tmp_path_factory.mktemp("full_report")
    run_report(fmu_path, out, 500.0)
    rows = {r["case"]: r for r in csv.DictReader(open(out / "results.csv", newline=""))}
    return out, rows


def test_reproduction_doc_shows_the_table_of_a_full_run(full_report):
    """docs/reproduction.md quotes the table of `make report` (T = 500 s)
    exactly, and embeds every figure from docs/figures/."""
    out, _ = full_report
    doc = (ROOT / "docs" / "reproduction.md").read_text()
    assert table_rows(doc) == table_rows((out / "results.md").read_text())
    assert table_rows(doc, "compensated") == table_rows((out / "results.md").read_text(), "compensated")
    for name in FIGURES:
        assert re.search(r"\]\(figures/" + re.escape(name) + r"\)", doc), name
        assert (ROOT / "docs" / "figures" / name).exists(), name


def test_compensated_law_meets_its_targets_over_500_s(full_report):
    """Beyond the paper, on the report's own 500 s runs (steady window
    300-500 s): the compensated law meets the targets of
    docs/compensated.md under both disturbances, the paper's law does not,
    and the heading error stays at the crab angle the side force needs."""
    _, rows = full_report
    for case in COMPENSATED_RUNS:
        row = rows[case]
        assert row["completed"] == "yes", case
        assert_compensated_targets(row)
        heading = float(row["steady_heading_error_max_deg"])
        # About 4 deg of crab against 5 N of side force (5.2 deg on the
        # circle, which needs 1.4 deg undisturbed; 4.4 deg on the sinusoid),
        # more at the varying force's 7 N peak.
        assert (4.0 if case.endswith("disturbed_compensated") else 5.0) < heading < 7.0, (case, heading)
    for case in PAPER_LAW_RUNS:
        row = rows[case]
        assert row["completed"] == "yes" and float(row["steady_pos_error_max_m"]) > 1.0, (
            case,
            row["steady_pos_error_max_m"],
        )
        assert row["t_enter_pos_s"] == "never", case
    # The rows of the paper's law under the constant disturbance repeat the paper cases'.
    for shape in ("circle", "sinusoid"):
        a, b = dict(rows[f"{shape}_disturbed"]), dict(rows[f"{shape}_disturbed_paper_law"])
        for r in (a, b):
            del r["case"], r["group"]
        assert a == b


def test_varying_disturbance_reaches_the_fmu_as_an_input(fmu_path, report):
    """FMPy's input sets tau_dis_v before every step, as the report does:
    the value in effect over the step that ends at a sample is the force at
    that step's start."""
    _, rows, _ = report
    res = simulate(
        fmu_path,
        stop_time=1.0,
        output_interval=INTERVAL,
        start_values=COMPLETED["circle_varying"],
        output=["tau_dis_v"],
        input=sway_input(1.0),
    )
    t = res["time"][1:] - INTERVAL
    assert np.array_equal(res["tau_dis_v"][1:], 5.0 + 2.0 * np.sin(2.0 * np.pi * t / 100.0))
    assert "circle_varying" in rows


# Beyond the paper: the report's study under an earth-fixed current (the
# cases of core/examples/current_study.rs, and still water).
CURRENT_SPEEDS, CURRENT_DIRECTIONS = (0.1, 0.2, 0.3), tuple(range(0, 360, 45))


def current_rows(out):
    return list(csv.DictReader(open(out / "results_current.csv", newline="")))


def current_start(law, path, disturbed, speed, direction_deg):
    return {
        "scenario": path,
        "controller": law,
        **(DISTURBANCE if disturbed else {}),
        "current_speed": speed,
        "current_direction": math.radians(direction_deg),
    }


def test_current_study_has_every_case(report):
    out, _, _ = report
    rows = current_rows(out)
    keys = [
        (r["law"], r["path"], r["disturbance"], float(r["current_speed_mps"]), int(r["current_direction_deg"]))
        for r in rows
    ]
    want = [
        (law, path, dis, v, d)
        for law in ("backstepping", "compensated")
        for path in ("circle", "sinusoid")
        for dis in ("none", "paper")
        for v, d in [(0.0, 0), *((v, d) for v in CURRENT_SPEEDS for d in CURRENT_DIRECTIONS)]
    ]
    assert keys == want
    # The direction as the FMU takes it, to the CSV's 12 digits.
    assert all(
        math.isclose(float(r["current_direction_rad"]), math.radians(int(r["current_direction_deg"])), rel_tol=1e-11)
        for r in rows
    )


@pytest.mark.parametrize(
    "case",
    [
        ("compensated", "circle", True, 0.2, 90),
        ("backstepping", "circle", True, 0.2, 90),
        ("compensated", "sinusoid", False, 0.3, 0),
    ],
)
def test_current_study_matches_a_separate_fmpy_run(fmu_path, report, case):
    """A run of the current study against FMPy's simulate_fmu of the same
    case, the current set as a start value of the inputs."""
    out, _, _ = report
    law, path, disturbed, speed, direction = case
    row = next(
        r
        for r in current_rows(out)
        if (r["law"], r["path"], r["disturbance"], float(r["current_speed_mps"]), int(r["current_direction_deg"]))
        == (law, path, "paper" if disturbed else "none", speed, direction)
    )
    res = in_rpm(
        simulate(
            fmu_path,
            stop_time=STOP,
            output_interval=INTERVAL,
            start_values=current_start(*case),
            output=OUTPUT + ["current_x_hat", "current_y_hat"],
        )
    )
    want = expected(res, STOP, rated_rpm(fmu_path), start_value(fmu_path, "k_thrust"))
    for key in (
        "steady_pos_error_max_m",
        "steady_heading_error_max_deg",
        "peak_pos_error_m",
        "t_enter_pos_s",
        "peak_thrust_N",
        "steady_thrust_max_N",
    ):
        assert close(number(row[key]), want[key]), (key, row[key], want[key])
    steady = res["time"] >= 0.6 * STOP - 1e-6
    c = (speed * math.cos(math.radians(direction)), speed * math.sin(math.radians(direction)))
    estimate = np.hypot(res["current_x_hat"] - c[0], res["current_y_hat"] - c[1])[steady].max()
    assert close(number(row["steady_current_estimate_error_max_mps"]), estimate if law == "compensated" else None)


def test_current_table_over_500_s(full_report):
    """On the 500 s report: in 0.1-0.3 m/s of current from any of the 8
    directions the compensated law keeps the steady error within 0.01 m at
    0.2 m/s (within 0.016 m at 0.3 m/s on the sinusoid, which turns least),
    within 0.5 m from 60 s at the latest and its steady thrust within the
    rating; the paper's law is over 0.5 m in every group; no run stops;
    docs/reproduction.md quotes the table."""
    out, _ = full_report
    rows = current_rows(out)
    assert all(r["completed"] == "yes" for r in rows)
    for r in rows:
        pos, speed = float(r["steady_pos_error_max_m"]), float(r["current_speed_mps"])
        if r["law"] == "compensated":
            if speed > 0:
                assert pos <= (0.01 if speed <= 0.2 or r["path"] == "circle" else 0.016), (r["case"], pos)
                assert r["t_enter_pos_s"] != "never" and float(r["t_enter_pos_s"]) <= 60.0, (
                    r["case"],
                    r["t_enter_pos_s"],
                )
                if r["path"] == "circle":  # it turns: the estimate finds the current (docs/compensated.md section 9)
                    assert float(r["steady_current_estimate_error_max_mps"]) < 0.05, r["case"]
            assert float(r["steady_thrust_max_N"]) <= float(r["rated_thrust_N"]), (r["case"], r["steady_thrust_max_N"])
    for law, path, dis in [
        (law, path, dis)
        for law in ("backstepping", "compensated")
        for path in ("circle", "sinusoid")
        for dis in ("none", "paper")
    ]:
        for speed in CURRENT_SPEEDS:
            group = [
                float(r["steady_pos_error_max_m"])
                for r in rows
                if (r["law"], r["path"], r["disturbance"], float(r["current_speed_mps"])) == (law, path, dis, speed)
            ]
            assert len(group) == 8
            if law == "backstepping":
                assert max(group) > 0.5, (law, path, dis, speed, max(group))
    md = table_rows((out / "results.md").read_text(), "current")
    assert len(md) == 32
    at_02 = [c for c in md if c[3] == "0.2"]
    assert [c[0] for c in at_02] == ["paper's law"] * 4 + ["compensated"] * 4
    assert all(float(c[4]) <= 0.01 for c in at_02[4:]) and all(float(c[4]) > 0.5 for c in at_02[:4]), at_02
    doc = (ROOT / "docs" / "reproduction.md").read_text()
    assert table_rows(doc, "current") == md


def test_current_study_agrees_with_the_core(full_report):
    """The FMU's runs at 0.2 m/s are the core's (core/examples/current_study.rs,
    the same core at the same 0.01 s step): the steady errors to the CSV's 12
    digits, the entry into 0.5 m one sample after the core's last sample
    outside it, the thrust to the example's 3 decimals."""
    out, _ = full_report
    native = subprocess.run(
        ["cargo", "run", "-q", "--release", "-p", "auv-core", "--example", "current_study", "--", "csv"],
        check=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
        env={**os.environ, "SPEEDS": "0.2"},
    ).stdout
    core = {
        (r["law"], r["path"], r["disturbance"] == "true", int(float(r["direction_deg"]))): r
        for r in csv.DictReader(native.splitlines())
    }
    rows = [r for r in current_rows(out) if float(r["current_speed_mps"]) == 0.2]
    assert len(core) == len(rows) == 64
    for r in rows:
        c = core[(r["law"], r["path"], r["disturbance"] == "paper", int(r["current_direction_deg"]))]
        assert math.isclose(float(r["steady_pos_error_max_m"]), float(c["steady_m"]), rel_tol=1e-11), (
            r["case"],
            c["steady_m"],
        )
        assert abs(float(r["steady_thrust_max_N"]) - float(c["steady_thrust_n"])) <= 5e-4 + 1e-9, r["case"]
        # The core gives the last time outside 0.5 m (0 if never; inf if outside after 499 s).
        last_out = float(c["within_0_5_m_from_s"])
        if r["t_enter_pos_s"] == "never" or last_out == math.inf:
            assert last_out == math.inf and (r["t_enter_pos_s"] == "never" or float(r["t_enter_pos_s"]) > 499), r[
                "case"
            ]
        else:
            assert abs(float(r["t_enter_pos_s"]) - (last_out + INTERVAL if last_out > 0 else 0.0)) < 1e-9, r["case"]


# Beyond the paper: the survey mission (the waypoint preset), both laws,
# without a disturbance, with the paper's and in a current of 0.2 m/s
# towards 90 deg; each run to 900 s whatever the report's stop time,
# steady from 100 s on.
SURVEY_STOP, SURVEY_STEADY_FROM = 900.0, 100.0
SURVEY_CONDITIONS = {
    "none": {},
    "paper": DISTURBANCE,
    "current": {"current_speed": 0.2, "current_direction": math.radians(90)},
}


def survey_rows(out):
    return {(r["law"], r["condition"]): r for r in csv.DictReader(open(out / "results_survey.csv", newline=""))}


def test_survey_has_every_case(fmu_path, report):
    """Six runs, every one to 900 s through the mission's 11 legs, on the
    FMU's survey scenario."""
    out, _, _ = report
    rows = survey_rows(out)
    assert list(rows) == [(law, c) for law in ("backstepping", "compensated") for c in SURVEY_CONDITIONS]
    survey = selectors(fmu_path).value("scenario", "survey")
    for r in rows.values():
        assert r["completed"] == "yes" and float(r["end_time_s"]) == SURVEY_STOP, r["case"]
        assert float(r["stop_time_s"]) == SURVEY_STOP and float(r["steady_from_s"]) == SURVEY_STEADY_FROM
        assert int(r["scenario"]) == survey and r["last_leg"] == "11", r["case"]


@pytest.mark.parametrize("case", [("backstepping", "paper"), ("compensated", "current")])
def test_survey_matches_a_separate_fmpy_run(fmu_path, report, case):
    """A survey run against FMPy's simulate_fmu of the same case over 900 s."""
    out, _, _ = report
    law, condition = case
    row = survey_rows(out)[case]
    res = in_rpm(
        simulate(
            fmu_path,
            stop_time=SURVEY_STOP,
            output_interval=INTERVAL,
            start_values={"scenario": "survey", "controller": law, **SURVEY_CONDITIONS[condition]},
            output=["pos_error", "heading_error", "n_p", "n_s"],
        )
    )
    t = res["time"]
    steady = t >= SURVEY_STEADY_FROM - 1e-6
    thrust = (
        start_value(fmu_path, "k_thrust") * (np.maximum(np.abs(res["n_p"]), np.abs(res["n_s"])) / RPM_PER_RAD_S) ** 2
    )
    rated = start_value(fmu_path, "max_thrust")
    want = {
        "steady_pos_error_max_m": res["pos_error"][steady].max(),
        "peak_pos_error_m": res["pos_error"].max(),
        "steady_heading_error_max_deg": np.degrees(np.abs(res["heading_error"][steady])).max(),
        "peak_thrust_N": thrust.max(),
        "steady_thrust_max_N": thrust[steady].max(),
        "time_over_rating_s": INTERVAL * np.count_nonzero(thrust[1:] > rated),
    }
    for key, value in want.items():
        assert close(number(row[key]), value), (key, row[key], value)


def test_survey_numbers(report):
    """From 100 s on: the paper's law without a disturbance tracks the
    survey to within 1e-6 m (the RK4 step's error at the turns), as does
    the compensated law; under the paper's disturbance and in the cross
    current the paper's law is over 0.5 m all along, the compensated law
    within 0.1 m (its largest errors at the turn-arounds, 0.076 m and
    0.084 m; on the lines they decay under 1e-3 m) and at least 10 times
    closer; the thrust stays within the rating except for the compensated
    law in the current (28.6 N, 3.5 s over the rating in the turns against
    the current); docs/reproduction.md quotes the table."""
    out, _, _ = report
    rows = survey_rows(out)
    steady = {k: float(r["steady_pos_error_max_m"]) for k, r in rows.items()}
    assert steady["backstepping", "none"] <= 1e-6 and steady["compensated", "none"] <= 1e-6, steady
    for condition in ("paper", "current"):
        assert steady["backstepping", condition] > 0.5, steady
        assert steady["compensated", condition] <= 0.1, steady
        assert steady["compensated", condition] * 10 < steady["backstepping", condition], steady
    for k, r in rows.items():
        over = float(r["time_over_rating_s"])
        if k == ("compensated", "current"):
            assert 0 < over < 10 and float(r["peak_thrust_N"]) < 1.05 * float(r["rated_thrust_N"]), (k, over)
        else:
            assert over == 0 and float(r["peak_thrust_N"]) <= float(r["rated_thrust_N"]), k
    md = table_rows((out / "results.md").read_text(), "survey")
    assert [c[:2] for c in md] == [
        [law, condition]
        for law in ("paper's law", "compensated")
        for condition in ("none", "paper's disturbance", "current 0.2 m/s towards 90 deg")
    ]
    for (k, r), cells in zip(rows.items(), md):
        for key, cell in (("steady_pos_error_max_m", cells[2]), ("peak_thrust_N", cells[5])):
            assert math.isclose(float(cell), float(r[key]), rel_tol=6e-3), (k, key, cell, r[key])
        assert math.isclose(float(cells[6]), float(r["time_over_rating_s"]), abs_tol=0.006), k
    doc = (ROOT / "docs" / "reproduction.md").read_text()
    assert table_rows(doc, "survey") == md


def test_the_current_study_is_the_same_through_auvtrack_and_the_fmu(fmu_path, tmp_path):
    """The report's current study runs through auvtrack.run_batch by
    default; a sample of its cases (both laws, both paths, with and without
    the disturbance, in still water and in currents) over 100 s gives the
    measures of the FMU path to 1e-12 relative, the drawn samples bit for
    bit, and the same table rows."""
    from fmpy import extract

    from auvtools.report import current as rc

    sample = [c for c in rc.cases() if c.speed in (0.0, 0.3) and c.direction_deg in (0, 135)][::3]
    sample += [c for c in rc.cases() if (c.shape, c.disturbed, c.speed, c.direction_deg) == rc.PATH_CASE]
    batch = rc.study_batch(fmu_path, sample, 100.0, keep=sample[-2:])
    unzipdir = extract(fmu_path, unzipdir=str(tmp_path / "fmu"))
    assert len(sample) >= 10
    for c in sample:
        one = rc.simulate_current(fmu_path, unzipdir, c, 100.0, rc.FMU_STEP, keep=c in sample[-2:])
        assert (batch[c].controller, batch[c].scenario) == (one.controller, one.scenario)
        for key, want in one.m.items():
            got = batch[c].m[key]
            if isinstance(want, float):
                assert got == pytest.approx(want, rel=1e-12, abs=1e-300), (c.name, key)
            else:
                assert got == want, (c.name, key)
        for key, want in one.kept.items():
            assert np.array_equal(batch[c].kept[key], want), (c.name, key)
