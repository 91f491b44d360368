"""The report (tools/report.py) on a short horizon: every figure and table is
written, and the table's numbers are those of separate FMPy runs of the same
cases; the table in docs/reproduction.md is that of a full 500 s run."""

import csv
import hashlib
import math
import pathlib
import re
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from PIL import Image

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent
STOP = 120.0
INTERVAL = 0.01  # the report's default communication step
DISTURBANCE = {"tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0}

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
]

# Cases that run to the end, with their start values, written out here
# rather than taken from the script.
COMPLETED = {
    "circle": {"scenario": 1},
    "circle_disturbed": {"scenario": 1, **DISTURBANCE},
    "sinusoid": {"scenario": 2},
    "sinusoid_disturbed": {"scenario": 2, **DISTURBANCE},
    "circle_disturbed_K2_2": {"scenario": 1, "K2": 2.0, **DISTURBANCE},
    "circle_as_printed": {"scenario": 3},
    "circle_as_printed_disturbed": {"scenario": 3, **DISTURBANCE},
}
# Cases the FMU stops, with the stop time the FMU's own tests establish.
STOPPED = {
    "circle_K2_2": ({"scenario": 1, "K2": 2.0}, 34.03),
    "sinusoid_K2_2": ({"scenario": 2, "K2": 2.0}, 34.03),
    "sinusoid_disturbed_K2_2": ({"scenario": 2, "K2": 2.0, **DISTURBANCE}, None),
    "sinusoid_as_printed": ({"scenario": 4}, 49.99),
    "sinusoid_as_printed_disturbed": ({"scenario": 4, **DISTURBANCE}, None),
}
OUTPUT = ["pos_error", "heading_error", "x_e", "y_e", "psi_e", "tau_u", "tau_r", "n_p", "n_s", "D_r"]

# Both runs take the same 0.01 s communication points, so they see the same
# numbers; the CSV holds 12 significant digits.
REL = 1e-9


def run_report(fmu_path, out, stop):
    return subprocess.run(
        [sys.executable, str(ROOT / "tools" / "report.py"), "--fmu", fmu_path, "--out", str(out), "--stop-time", str(stop)],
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
    start = {v.name: float(v.start) for v in read_model_description(fmu_path).modelVariables if v.name in ("k_thrust", "max_thrust")}
    return math.sqrt(start["max_thrust"] / start["k_thrust"]) * RPM_PER_RAD_S


def in_rpm(res):
    """FMPy's result with the thruster speeds (rad/s) in rpm, as the report shows them."""
    return {k: res[k] * RPM_PER_RAD_S if k in ("n_p", "n_s") else res[k] for k in res.dtype.names}


def entry_time(t, inside):
    """Earliest sample time t_k with `inside` true at every sample from k on."""
    holds_to_end = np.logical_and.accumulate(inside[::-1])[::-1]
    return float(t[np.argmax(holds_to_end)]) if holds_to_end[-1] else None


def expected(res, stop, rated):
    t = res["time"]
    head = np.degrees(np.abs(res["heading_error"]))
    steady = t >= 0.6 * stop - 1e-6
    n = np.maximum(np.abs(res["n_p"]), np.abs(res["n_s"]))
    steady_max = (lambda a: a[steady].max()) if steady.any() else (lambda a: None)
    return {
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


def test_every_figure_is_a_distinct_legible_png(report):
    out, _, stdout = report
    digests = set()
    for name in FIGURES:
        path = out / name
        assert path.exists(), name
        assert 30_000 < path.stat().st_size < 200_000, (name, path.stat().st_size)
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
    res = in_rpm(simulate_fmu(fmu_path, stop_time=STOP, output_interval=INTERVAL, start_values=COMPLETED[case], output=OUTPUT))
    want = expected(res, STOP, rated_rpm(fmu_path))
    for key, value in want.items():
        assert close(number(row[key]), value), (key, row[key], value)
    # What the numbers say about the physics, on this 120 s horizon.
    pos = float(row["steady_pos_error_max_m"])
    if case.endswith("disturbed") or case.endswith("disturbed_K2_2"):
        assert 0.5 < pos < 2.0 and row["t_enter_pos_s"] == "never", (pos, row["t_enter_pos_s"])
        # 5 N of side force: the heading is never within 2 deg for good.
        assert row["t_enter_heading_s"] == "never" and float(row["steady_heading_error_max_deg"]) > 2.0
    else:
        assert pos < 0.1 and row["t_enter_pos_s"] != "never"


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
    res = in_rpm(simulate_fmu(fmu_path, stop_time=end, output_interval=INTERVAL, start_values=start, output=OUTPUT))
    want = expected(res, STOP, rated_rpm(fmu_path))
    for key in ("peak_tau_u_N", "peak_tau_r_Nm", "peak_n_p_rpm", "peak_n_s_rpm", "min_D_r", "peak_pos_error_m", "time_over_rating_s"):
        assert close(number(row[key]), want[key]), (key, row[key], want[key])
    # ... and fails on the next step.
    with pytest.raises(FMICallException):
        simulate_fmu(fmu_path, stop_time=end + INTERVAL, output_interval=INTERVAL, start_values=start, output=OUTPUT)


def table_rows(text):
    """The data rows of the results table between its markers, as lists of cells."""
    body = text.split("<!-- results:begin -->")[1].split("<!-- results:end -->")[0]
    cells = [[c.strip() for c in line.strip().strip("|").split("|")] for line in body.strip().splitlines()]
    return [c for c in cells[2:] if not c[0].startswith("*")]


def test_markdown_table_shows_the_csv_numbers(report):
    out, rows, _ = report
    md = table_rows((out / "results.md").read_text())
    assert len(md) == len(rows)
    order = list(rows.values())
    columns = [
        "steady_pos_error_max_m", "steady_heading_error_max_deg", "peak_tau_u_N", "peak_tau_r_Nm",
        "peak_rpm", "time_over_rating_s", "t_enter_pos_s", "t_enter_heading_s", "t_enter_limits_s",
    ]
    for cells, row in zip(md, order):
        assert len(cells) == 11, cells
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


def test_reproduction_doc_shows_the_table_of_a_full_run(fmu_path, tmp_path):
    """docs/reproduction.md quotes the table of `make report` (T = 500 s)
    exactly, and embeds every figure from docs/figures/."""
    run_report(fmu_path, tmp_path, 500.0)
    doc = (ROOT / "docs" / "reproduction.md").read_text()
    assert table_rows(doc) == table_rows((tmp_path / "results.md").read_text())
    for name in FIGURES:
        assert re.search(r"\]\(figures/" + re.escape(name) + r"\)", doc), name
        assert (ROOT / "docs" / "figures" / name).exists(), name
