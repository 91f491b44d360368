"""The sweeps of auvtools.sweeps (its studies: auvtools.sweeps.studies): a
small study on a LocalCluster of two single-threaded worker processes
gives the same rows, bit for bit, as the same runs done one after the
other in this process; a study during which a worker is killed still
returns every row, unchanged; the table reads back exactly and a row runs
again to the same numbers; the plant-only damping error, applied as a
force through the disturbance inputs, matches the FMU run with the
perturbed coefficients.

The clusters listen on 127.0.0.1 only and are closed by the tests."""

import json
import math
import os
import shutil
import signal
import time

import pytest

from auvtools.sweeps import batch as sweep_batch
from auvtools.sweeps import cli as sweep
from auvtools.sweeps import run as sweep_run
from auvtools.sweeps import studies as sweep_studies

Client = pytest.importorskip("dask.distributed").Client


@pytest.fixture(scope="module")
def info(fmu_path):
    return sweep_studies.FmuInfo(fmu_path)


@pytest.fixture(scope="module")
def study(info):
    """About 16 runs: 6 cells of the gain maps (stops included) and the
    Monte Carlo runs of three draws and the nominal case (8 with one law, 16
    with two; both modes, all three kinds of disturbance)."""
    g_specs, g_rows = sweep_studies.gains_study(info, 60)
    pick = [0, 9, 15, 25, 40, 59]  # runs and margin stops, all three maps
    assert len(g_specs) >= 60
    specs = [g_specs[i] for i in pick]
    rows = [g_rows[i] for i in pick]
    m_specs, m_rows = sweep_studies.montecarlo_study(info, 6, seed=7)
    specs += m_specs
    rows += m_rows
    # Fresh run ids (the table's key) in the order of the list.
    for k, (s, r) in enumerate(zip(specs, rows)):
        s["run_id"] = r["run_id"] = k
    return specs, rows


@pytest.fixture(scope="module")
def serial(study, info):
    specs, rows = study
    return sweep.merge(rows, specs, sweep.run_serial(specs, info.data))


def assert_same_rows(a, b):
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        assert list(ra) == list(rb)
        differ = [k for k in ra if not sweep.same_bits(ra[k], rb[k])]
        assert not differ, f"run {ra['run_id']}: {[(k, ra[k], rb[k]) for k in differ]}"


def test_study_covers_stops_and_all_kinds(serial):
    reasons = {r["stop_reason"] for r in serial}
    assert {"completed", "margin"} <= reasons
    margin = [r for r in serial if r["stop_reason"] == "margin"]
    assert all("D_r" in r["message"] and r["stop_time_s"] == r["end_time_s"] for r in margin)
    assert all(math.isnan(r["steady_pos_error_max_m"]) for r in margin)
    mc = [r for r in serial if r["study"] == "montecarlo"]
    assert {r["mode"] for r in mc} == {"shared", "plant"}
    assert {r["dis_kind"] for r in mc} == {"paper", "constant", "slow"}
    done = [r for r in serial if r["completed"]]
    assert all(r["steady_pos_error_max_m"] >= 0 and r["peak_n_p_rpm"] > 0 for r in done)
    # Each draw in its own current; the nominal run in still water.
    draws = [r for r in mc if r["group"] == "draw"]
    assert all(0 <= r["current_speed_mps"] <= sweep_studies.MAX_CURRENT for r in draws)
    assert len({r["current_speed_mps"] for r in draws}) == 3 and max(r["current_speed_mps"] for r in draws) > 0.05
    assert all(r["current_speed_mps"] == 0 for r in mc if r["group"] == "nominal")


def assert_agreeing_rows(a, b):
    """The same rows, as the two engines give them: every field equal, the
    floats to 1e-12 relative (the shaft-speed peaks differ in their last
    bit: the FMU engine converts the FMU's rad/s back to rpm)."""
    assert len(a) == len(b)
    for ra, rb in zip(a, b):
        assert list(ra) == list(rb)
        assert sweep_batch.agree(ra, rb), f"run {ra['run_id']}: " + ", ".join(
            f"{k} {ra[k]!r} vs {rb[k]!r}" for k in ra if not sweep_batch.agree({k: ra[k]}, {k: rb[k]})
        )


def test_the_engines_give_the_same_rows(info):
    """About 200 specs of both studies (gain maps with their margin stops;
    Monte Carlo draws in both modes, the plant-only errors among them, with
    all three kinds of disturbance, the slowly varying one set at every
    communication point, and currents): auvtrack.run_batch gives the rows
    the FMU gives run by run."""
    g_specs, _ = sweep_studies.gains_study(info, 120)
    m_specs, _ = sweep_studies.montecarlo_study(info, 96, seed=11)
    specs = g_specs[::2] + m_specs
    assert len(specs) >= 150
    assert any(s["plant_delta"] for s in specs) and any(
        s["disturbance"] and any(s["disturbance"]["amp"]) for s in specs
    )
    fmu = [sweep_run.run(s, info.data) for s in specs]
    ours = sweep_batch.run_chunk(specs, info.data, threads=2)
    stops = [r["stop_reason"] for r in fmu]
    assert "margin" in stops and "completed" in stops
    for s, a, b in zip(specs, ours, fmu):
        assert sweep_batch.agree(a, b), (s["run_id"], a, b)


def test_distributed_rows_equal_serial_rows(study, serial, info, tmp_path):
    specs, rows = study
    with sweep.local_cluster(2) as cluster, Client(cluster) as client:
        sweep.prepare_client(client)
        pids = client.run(os.getpid)
        assert len(set(pids.values())) == 2 and os.getpid() not in pids.values()
        results = sweep.run_dask(client, specs, info.data, show_progress=False)
        batched = sweep.run_dask(client, specs, info.data, show_progress=False, batch=3)
        chunked = sweep.run_dask(client, specs, info.data, show_progress=False, batch=5, engine="auvtrack")
    distributed = sweep.merge(rows, specs, results)
    assert_same_rows(distributed, serial)
    assert_same_rows(sweep.merge(rows, specs, batched), serial)
    assert_agreeing_rows(sweep.merge(rows, specs, chunked), serial)

    # The tables read back to the same values; a row runs again from its spec.
    for name in ("gains", "montecarlo"):
        part = [r for r in distributed if r["study"] == name]
        expected = [r for r in serial if r["study"] == name]
        sweep.write_table(part, tmp_path / name, {"study": name})
        assert_same_rows(sweep.read_table(tmp_path / f"{name}.parquet"), expected)
        for r, s in zip(sweep.read_table(tmp_path / f"{name}.csv"), expected):
            assert list(r) == list(s)
            for k, v in s.items():
                if isinstance(v, float):
                    assert sweep.same_bits(float(r[k]), v), (k, r[k], v)
    stopped = next(r for r in serial if not r["completed"])
    slow_plant = next(r for r in serial if r.get("mode") == "plant" and r.get("dis_kind") == "slow")
    # A draw's current, as the row records it, is what its spec sets through the FMU's inputs.
    in_current = next(r for r in serial if r.get("mode") == "shared" and r.get("current_speed_mps", 0) > 0.05)
    for row in (slow_plant, in_current):
        start = json.loads(row["spec"])["start"]
        assert (start["current_speed"], start["current_direction"]) == (
            row["current_speed_mps"],
            row["current_direction_rad"],
        )
    for row in (stopped, slow_plant, in_current):
        table = tmp_path / f"{row['study']}.parquet"
        assert (
            sweep.main(["--rerun", str(table), "--run-id", str(row["run_id"]), "--fmu", info.path, "--engine", "fmu"])
            == 0
        )


@pytest.mark.parametrize("engine", sweep.ENGINES)
def test_killed_worker_loses_no_row(study, serial, info, engine):
    """Three copies of the study (48 tasks through the FMU, 12 chunks of 4
    through auvtrack); once four are done, the worker process running a
    task is killed with SIGKILL. Its nanny starts a new one, the scheduler
    runs the lost tasks again, and every row comes back equal to the
    serial one."""
    specs, rows = study
    n = len(specs)
    copies = [dict(s, run_id=s["run_id"] + k * n) for k in range(3) for s in specs]
    seen = {}

    def kill_one(futures):
        deadline = time.monotonic() + 60
        busy = []
        while sum(f.done() for f in futures) < 4 or not busy:
            assert time.monotonic() < deadline, "no task finished, or no worker busy"
            time.sleep(0.01)
            busy = [addr for addr, keys in client.processing().items() if keys]
        victim = busy[0]
        seen["done_at_kill"] = sum(f.done() for f in futures)
        seen["pid"] = pids[victim]
        os.kill(pids[victim], signal.SIGKILL)

    with sweep.local_cluster(2) as cluster, Client(cluster) as client:
        sweep.prepare_client(client)
        pids = client.run(os.getpid)
        results = sweep.run_dask(
            client,
            copies,
            info.data,
            show_progress=False,
            on_submitted=kill_one,
            engine=engine,
            batch=4 if engine == "auvtrack" else 1,
        )
        after = client.run(os.getpid)
    assert seen["done_at_kill"] < len(copies), "the study ended before the kill"
    assert seen["pid"] not in after.values()
    assert len(results) == len(copies)
    assert not [r for r in results if r["stop_reason"] == "task_failed"]
    for k in range(3):
        got = sweep.merge(rows, specs, results[k * n : (k + 1) * n])
        if engine == "fmu":
            assert_same_rows(got, serial)
        else:
            assert_agreeing_rows(got, serial)


@pytest.mark.parametrize("current", [{}, {"current_speed": 0.3, "current_direction": 1.0}], ids=["still", "current"])
def test_plant_only_damping_force_matches_perturbed_fmu(info, current):
    """In open loop (fixed thrust) the plant with its Table II damping
    derivatives changed by +-20 % (set as FMU parameters) and the plant-only
    error of plant_delta (the FMU's plant_own and plant_<name>) follow the
    same path to a small fraction of the change the coefficients make, in
    still water and in a current; a zero error is the nominal run bit for
    bit."""
    open_loop = info.laws["open_loop"]
    thrust = {"scenario": info.circle, "controller": open_loop, "tau_u_in": 10.0, "tau_r_in": 0.4, **current}
    factors = dict(zip(info.damping, [1.2, 0.8, 1.2, 0.8, 0.8, 1.2, 0.8, 1.2, 1.2, 0.8]))
    plant = {n: info.start[n] * f for n, f in factors.items()}

    def spec(start, delta):
        return {
            "run_id": 0,
            "start": start,
            "disturbance": None,
            "plant_delta": delta,
            "stop_time": 60.0,
            "interval": sweep_studies.MISMATCH_INTERVAL,
            "steady_from": 30.0,
        }

    nominal = sweep_run.run(spec(thrust, {}), info.data)
    perturbed = sweep_run.run(spec({**thrust, **plant}, {}), info.data)
    forced = sweep_run.run(spec(thrust, {n: plant[n] - info.start[n] for n in info.damping}), info.data)
    zero = sweep_run.run(spec(thrust, {n: 0.0 for n in info.damping}), info.data)
    # Distance from the circle's reference and heading error over 30-60 s.
    for key, least in (("steady_pos_error_max_m", 0.3), ("steady_heading_error_max_deg", 5.0)):
        change = abs(perturbed[key] - nominal[key])
        assert change > least
        assert abs(forced[key] - perturbed[key]) < 0.01 * change
    assert all(sweep.same_bits(zero[k], nominal[k]) for k in sweep.RESULT_FIELDS)


def test_laws_and_units_from_model_description(info):
    assert info.laws["backstepping"] == 1
    laws = dict(sweep_studies.montecarlo_laws(info))
    assert ("compensated" in laws) == ("compensated" in info.laws)
    assert len(info.table2) == 17 and {"m", "Iz", "X_udot", "N_rr"} <= set(info.table2)
    assert sweep_run.speed_to_rpm(info.md, "rpm") == 1.0
    assert sweep_run.speed_to_rpm(info.md, "rad/s") == pytest.approx(60 / (2 * math.pi), rel=1e-15)
    # The analytic bound of docs/paper-notes.md section 3.
    assert info.bound(1.0) == pytest.approx(1.53, abs=0.01)
    assert info.bound(2.0) == pytest.approx(0.77, abs=0.01)
    assert info.bound(0.681) == pytest.approx(2.2222, abs=2e-3)


def test_laws_from_a_description_or_an_enumeration():
    """The compensated law is found however the model description lists
    the controllers: as "N name" pairs in an Integer's description (within
    its max) or as enumeration items."""
    from types import SimpleNamespace as NS

    integer = NS(
        declaredType=None,
        min="1",
        max="3",
        description="who sets tau_u and tau_r: 1 backstepping, 2 open_loop, 3 compensated",
    )
    assert sweep_studies.controller_laws(integer) == {"backstepping": 1, "open_loop": 2, "compensated": 3}
    assert "compensated" not in sweep_studies.controller_laws(NS(**{**vars(integer), "max": "2"}))
    items = [NS(name="backstepping", value="1"), NS(name="open_loop", value="2"), NS(name="compensated", value="3")]
    enum = NS(declaredType=NS(items=items), min=None, max=None, description="who sets tau_u and tau_r")
    assert sweep_studies.controller_laws(enum)["compensated"] == 3
    fake = NS(
        laws={"backstepping": 1, "compensated": 3}, law=lambda name: {"backstepping": 1, "compensated": 3}.get(name)
    )
    assert sweep_studies.montecarlo_laws(fake) == [("backstepping", 1), ("compensated", 3)]


def test_draws_depend_on_seed_only(info):
    a = sweep_studies.draw(info, 1_000_003, 3)
    b = sweep_studies.draw(info, 1_000_003, 3)
    c = sweep_studies.draw(info, 1_000_004, 3)
    assert a == b and a[0] != c[0] and a[3] != c[3]
    errs, kind, dis, (speed, direction) = sweep_studies.draw(info, 5, 2)
    assert kind == "slow" and all(abs(e) <= sweep_studies.REL_ERROR for e in errs.values())
    assert all(abs(m) + a <= b + 1e-12 for m, a, b in zip(dis["mean"], dis["amp"], sweep_studies.PAPER_DISTURBANCE))
    assert 0 <= speed <= sweep_studies.MAX_CURRENT and 0 <= direction < 2 * math.pi
    # The current is drawn last: without it, the rest of the draw is the same.
    assert sweep_studies.draw(info, 5, 2, max_current=0.0) == (errs, kind, dis, (0.0, direction))
    currents = [sweep_studies.draw(info, 1_000_000 + j, j)[3] for j in range(60)]
    assert max(v for v, _ in currents) > 0.25 and min(v for v, _ in currents) < 0.05
    assert max(d for _, d in currents) > 5.5 and min(d for _, d in currents) < 0.8


def test_unpacked_fmus_unused_for_a_week_are_pruned(tmp_path):
    """The cache of unpacked FMUs: an entry that nobody has taken for longer
    than the limit goes when another is unpacked; a recent one, the one just
    unpacked and a non-directory stay."""
    now = time.time()
    ages = {"old": sweep_run._UNUSED_FOR_S + 60, "recent": 3600, "new": sweep_run._UNUSED_FOR_S + 60}
    for name, age in ages.items():
        d = tmp_path / name
        d.mkdir()
        (d / "modelDescription.xml").write_text("<fmiModelDescription/>")
        os.utime(d, (now - age, now - age))
    (tmp_path / "note.txt").write_text("not an unpacked FMU")
    os.utime(tmp_path / "note.txt", (now - 10 * sweep_run._UNUSED_FOR_S,) * 2)
    assert sweep_run._prune(tmp_path, keep=tmp_path / "new", now=now) == ["old"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["new", "note.txt", "recent"]


def test_taking_an_unpacked_fmu_marks_it_used(fmu_path, tmp_path, monkeypatch):
    """_unpack of an archive already unpacked refreshes its mark, so a cache
    entry in use is never the one pruned."""
    monkeypatch.setattr(sweep_run.tempfile, "tempdir", str(tmp_path))
    with open(fmu_path, "rb") as f:
        data = f.read()
    digest = "ab" * 32
    first = sweep_run._unpack(data, digest)
    assert (first / "modelDescription.xml").exists()
    old = time.time() - 2 * sweep_run._UNUSED_FOR_S
    os.utime(first, (old, old))
    assert sweep_run._unpack(data, digest) == first
    assert time.time() - first.stat().st_mtime < sweep_run._UNUSED_FOR_S


def test_a_pruned_unpacked_fmu_is_unpacked_again(fmu_path, tmp_path, monkeypatch):
    """A process that holds an unpacked FMU which another process pruned
    unpacks it again instead of failing its next run."""
    monkeypatch.setattr(sweep_run.tempfile, "tempdir", str(tmp_path))
    monkeypatch.setattr(sweep_run, "_MODELS", {})
    with open(fmu_path, "rb") as f:
        data = f.read()
    first = sweep_run.model(data)
    assert first.unzipdir.startswith(str(tmp_path))
    shutil.rmtree(first.unzipdir)
    again = sweep_run.model(data)
    assert os.path.isfile(os.path.join(again.unzipdir, "modelDescription.xml"))


def test_the_robustness_study_on_three_paths(info):
    """Draws of the plant's own coefficients, a disturbance, a current and a
    start off the path, on the circle, the sinusoid and the survey with both
    laws: the specs start off the path as their rows say, a sample runs to
    the same rows through both engines, and the summary gives each path's
    failure rate with its Wilson interval."""
    from auvtools.sweeps import summary as sweep_summary

    specs, rows = sweep_studies.robustness_study(info, 24, seed=3)
    assert {r["path"] for r in rows} == set(sweep_studies.PATHS)
    assert all(s["start"]["start_on_reference"] is False and s["plant_delta"] for s in specs)
    for s, r in zip(specs, rows):
        assert s["start"]["y0"] == r["start_offset_m"] and abs(r["start_offset_m"]) <= 1.0
    ours = sweep_batch.run_chunk(specs, info.data, threads=2)
    for k in (0, 5, 10, 15, 20):
        assert sweep_batch.agree(ours[k], sweep_run.run(specs[k], info.data)), specs[k]["run_id"]
    merged = sweep.merge(rows, specs, ours)
    table = "\n".join(sweep_summary.robustness_summary(merged, info))
    for path in sweep_studies.PATHS:
        assert f"| {path} | compensated |" in table and f"| {path} | backstepping |" in table
    comp = [r for r in merged if r["law"] == "compensated"]
    assert not any(sweep_summary.failed(r) for r in comp), "the compensated law holds 0.5 m on every draw"
    lo, hi = sweep_summary.wilson(0, 10)
    assert lo == 0.0 and abs(hi - 0.2775) < 1e-3
    lo, hi = sweep_summary.wilson(5, 10)
    assert abs(lo - 0.2366) < 1e-3 and abs(hi - 0.7634) < 1e-3
