"""Gain and Monte Carlo sweeps of the packaged FMU on Dask (dask.distributed).

    .venv/bin/python -m auvtools.sweeps [--study gains|montecarlo|robustness|all] [--runs N] [--out DIR]
        [--scheduler tcp://HOST:PORT | --workers N] [--fmu FMU] [--fmu-on-workers PATH]
        [--seed S] [--max-current V] [--engine auvtrack|fmu] [--batch B] [--no-progress]
    .venv/bin/python -m auvtools.sweeps --rerun DIR/montecarlo.parquet --run-id K

Without --scheduler it starts a LocalCluster on 127.0.0.1 (one single-threaded
worker process per core, or --workers N) and stops it at the end. With
--engine auvtrack (the default) a Dask task is a chunk of runs (--batch,
default a few thousand or the study split over the workers) through the
Python package auvtrack's run_batch (auvtools.sweeps.batch; a worker needs
the wheel); with --engine fmu every run is one FMU simulation
(auvtools.sweeps.run). Both modules go to the workers with
Client.upload_file; the FMU goes to the workers as the bytes of the .fmu
file, or as a path valid on every worker with --fmu-on-workers. Both
engines give the same rows for the same specs. The studies
(docs/sweeps.md):

- gains: three maps on the default circle, backstepping law: K2 x C3 at
  1 m/s and K2 x speed (C3 = 1.5) with the paper's constant disturbance
  (5 N, 5 N, 2 N m), and K2 x speed without disturbance; the analytic bound
  on K2 (docs/paper-notes.md section 3) is drawn over them.
- montecarlo: each draw has uniform +-20 % errors on Table II's coefficients,
  one of three disturbances (the paper's, random constant, random slowly
  varying) and an earth-fixed current (speed uniform in [0, --max-current],
  default 0.3 m/s, direction uniform in [0, 2 pi), through the FMU's inputs
  current_speed and current_direction); each draw is run with each law the FMU offers (backstepping and,
  when the model description lists it, compensated) and in two ways of
  applying the errors: "shared" (set as FMU parameters: plant and controller
  change together) and "plant" (the ten damping derivatives change in the
  plant only, the FMU's plant_own and plant_<name>; the controller keeps
  the nominal ones).

- robustness: each draw has the plant's own Table II coefficients (+-20 %,
  the plant alone), one of the three disturbances, a current and a start
  off the path, and runs on the circle, the sinusoid and the survey with
  each law; its summary gives the failure rate (stopped, or outside 0.5 m
  in the steady window) with its 95 % Wilson interval.

auvtools.sweeps.studies builds the studies' runs, summary.py the
summary and plots.py the figures. Output in DIR: gains.parquet /
montecarlo.parquet (and .csv) with one row per run (inputs, seed,
results, and `spec`, the JSON of the run, which --rerun runs again), the
figures, summary.md and summary.json.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import sys
import tempfile
import time
import uuid
import zipfile

import numpy as np

from auvtools.paths import ROOT
from auvtools.sweeps import batch as sweep_batch
from auvtools.sweeps import run as sweep_run
from auvtools.sweeps.studies import DEFAULT_RUNS, MAX_CURRENT, MODES, FmuInfo, build, montecarlo_laws
from auvtools.sweeps.summary import gains_summary, montecarlo_summary, robustness_summary

RESULT_FIELDS = sweep_run.RESULT_FIELDS

# ---------------------------------------------------------------- running


def run_serial(specs, fmu):
    """The runs one after the other in this process: the reference the
    distributed results must equal."""
    return [sweep_run.run(spec, fmu) for spec in specs]


def local_cluster(workers=None, **kwargs):
    """A LocalCluster on 127.0.0.1 without dashboard: `workers` processes
    (default: one per core) of one thread each."""
    from dask.distributed import LocalCluster

    return LocalCluster(
        n_workers=workers or os.cpu_count() or 1,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        **kwargs,
    )


# What a worker imports of this package: the two task modules and the
# package files above them (none imports anything else of the package).
WORKER_FILES = ("__init__.py", "sweeps/__init__.py", "sweeps/run.py", "sweeps/batch.py")


def prepare_client(client):
    """Ships auvtools.sweeps.run and auvtools.sweeps.batch to every worker,
    present and future, as a zip of those modules and their packages (a
    worker needs no copy of this repository)."""
    package = pathlib.Path(__file__).resolve().parents[1]
    with tempfile.TemporaryDirectory() as tmp:
        archive = pathlib.Path(tmp) / "auvtools_sweeps.zip"
        with zipfile.ZipFile(archive, "w") as z:
            for name in WORKER_FILES:
                z.write(package / name, f"auvtools/{name}")
        client.upload_file(str(archive))


ENGINES = ("auvtrack", "fmu")
# Runs per task of the auvtrack engine: at most this many, and the study
# split so that each worker has a few tasks (the engine's cost is per task).
CHUNK = 2000


def chunk_size(n, workers, engine):
    """Runs per Dask task: 1 for the FMU engine; for auvtrack the study in
    about 4 tasks per worker, at most CHUNK each."""
    if engine == "fmu":
        return 1
    return max(1, min(CHUNK, math.ceil(n / (4 * max(1, workers)))))


def failed_result(exc):
    r = {k: float("nan") for k in RESULT_FIELDS}
    r.update(
        completed=False,
        stop_reason="task_failed",
        end_time_s=float("nan"),
        steps=0,
        message=f"{type(exc).__name__}: {exc}",
    )
    return r


def run_dask(client, specs, fmu, show_progress=True, batch=1, on_submitted=None, engine="fmu"):
    """Runs the specs as Dask tasks and returns their results in spec order,
    `batch` runs a task, through the FMU one by one (engine "fmu") or
    through auvtrack.run_batch (engine "auvtrack", a chunk a task).
    `fmu`: bytes (scattered once to every worker) or a path valid on the
    workers. A task whose worker dies is run again elsewhere by the
    scheduler; one that still fails (after distributed's allowed failures)
    gives a row with stop_reason "task_failed" instead of stopping the
    study. `on_submitted(futures)`, if given, is called once the tasks are
    submitted (the tests kill a worker there)."""
    from dask.distributed import progress, wait

    fmu_arg = client.scatter(fmu, broadcast=True, hash=False) if isinstance(fmu, (bytes, bytearray)) else str(fmu)
    token = uuid.uuid4().hex[:8]
    if engine == "auvtrack":
        chunks = [specs[i : i + batch] for i in range(0, len(specs), max(1, batch))]
        futures = client.map(
            sweep_batch.run_chunk,
            chunks,
            fmu=fmu_arg,
            key=[f"auv-chunk-{token}-{i}" for i in range(len(chunks))],
            pure=False,
        )
        batch = max(2, batch)  # results come as lists
    elif batch <= 1:
        futures = client.map(
            sweep_run.run, specs, fmu=fmu_arg, key=[f"auv-run-{token}-{s['run_id']}" for s in specs], pure=False
        )
        chunks = [[s] for s in specs]
    else:
        chunks = [specs[i : i + batch] for i in range(0, len(specs), batch)]
        futures = client.map(
            sweep_run.run_batch,
            chunks,
            fmu=fmu_arg,
            key=[f"auv-batch-{token}-{i}" for i in range(len(chunks))],
            pure=False,
        )
    if on_submitted is not None:
        on_submitted(futures)
    if show_progress:
        progress(futures)
        print()
    wait(futures)
    results = []
    for f, chunk in zip(futures, chunks):
        if f.status == "finished":
            r = f.result()
            results.extend([r] if batch <= 1 else r)
        else:
            exc = f.exception()
            results.extend(failed_result(exc) for _ in chunk)
    return results


def merge(rows, specs, results):
    """Table rows: the inputs, the results and the spec as JSON (floats
    written with repr, which reads back to the same float)."""
    out = []
    for row, spec, res in zip(rows, specs, results):
        r = dict(row)
        r.update(res)
        r["spec"] = json.dumps(spec, separators=(",", ":"))
        out.append(r)
    return out


# ---------------------------------------------------------------- tables


def write_table(rows, path_stem, metadata):
    """path_stem.parquet (float64 columns; metadata: the FMU's SHA-256 and
    the study's settings) and path_stem.csv (floats as repr, which reads
    back to the same float). Columns are the union of the rows' keys; a row
    without one has null there (empty in the CSV)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    columns = list(dict.fromkeys(k for r in rows for k in r))
    table = pa.Table.from_pylist(rows, schema=_schema(rows, columns))
    table = table.replace_schema_metadata({k: json.dumps(v) for k, v in metadata.items()})
    pq.write_table(table, f"{path_stem}.parquet")
    with open(f"{path_stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow(
                [repr(v) if isinstance(v, float) else ("" if v is None else v) for v in (r.get(c) for c in columns)]
            )


def _schema(rows, columns):
    import pyarrow as pa

    kinds = {bool: pa.bool_(), int: pa.int64(), float: pa.float64(), str: pa.string()}
    fields = []
    for c in columns:
        types = {type(r[c]) for r in rows if r.get(c) is not None}
        if types == {int, float}:
            types = {float}
        (t,) = types or {float}
        fields.append(pa.field(c, kinds[t]))
    return pa.schema(fields)


def read_table(path):
    """Rows (list of dicts) of a table written by write_table."""
    path = str(path)
    if path.endswith(".parquet"):
        import pyarrow.parquet as pq

        return pq.read_table(path).to_pylist()
    with open(path, newline="") as f:
        return [dict(r) for r in csv.DictReader(f)]


def same_bits(a, b):
    """Equality that tells NaN from NaN by bits and never rounds: floats
    compare as their IEEE 754 bit patterns."""
    if isinstance(a, float) and isinstance(b, float):
        return np.float64(a).view(np.uint64) == np.float64(b).view(np.uint64)
    return type(a) is type(b) and a == b


# ---------------------------------------------------------------- main


def execute(study, info, args, client):
    specs, rows = build(info, study, args.runs or DEFAULT_RUNS[study], args.seed, args.max_current)
    fmu = info.data if args.fmu_on_workers is None else args.fmu_on_workers
    print(f"{study}: {len(specs)} runs")
    if study == "montecarlo":
        laws = [name for name, _ in montecarlo_laws(info)]
        print(
            f"montecarlo: laws {', '.join(laws)}"
            + (
                ""
                if "compensated" in laws
                else f" alone: this FMU offers no compensated controller (controller: {info.laws})"
            )
        )
    t0 = time.perf_counter()
    batch = args.batch if args.batch is not None else chunk_size(len(specs), args.workers_n, args.engine)
    results = run_dask(client, specs, fmu, show_progress=not args.no_progress, batch=batch, engine=args.engine)
    wall = time.perf_counter() - t0
    return merge(rows, specs, results), wall


def shown(v):
    """A result as a person reads it: floats to 6 significant digits."""
    return f"{v:.6g}" if isinstance(v, float) else str(v)


def rerun(args):
    rows = read_table(args.rerun)
    match = [r for r in rows if int(r["run_id"]) == args.run_id]
    if not match:
        print(f"no run_id {args.run_id} in {args.rerun}", file=sys.stderr)
        return 2
    row = match[0]
    spec = json.loads(row["spec"])
    if args.engine == "auvtrack":
        res = sweep_batch.run_chunk([spec], pathlib.Path(args.fmu).read_bytes())[0]
    else:
        res = sweep_run.run(spec, pathlib.Path(args.fmu).read_bytes())
    differ = []
    for k, v in res.items():
        stored = row[k]
        if isinstance(stored, str) and not isinstance(v, str):  # from CSV
            stored = type(v)(float(stored)) if not isinstance(v, bool) else stored == "True"
        if not same_bits(v, stored):
            line = f"  {k}: stored {shown(stored)}, now {shown(v)}"
            if shown(stored) == shown(v):  # they differ beyond the digits shown
                line += f" (in full {stored!r} and {v!r})"
            differ.append(line)
    for k in RESULT_FIELDS:
        print(f"{k} = {shown(res[k])}")
    if differ:
        print("differs from the stored row:\n" + "\n".join(differ))
        return 1
    print(f"run {args.run_id}: identical to the stored row, bit for bit")
    return 0


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument(
        "--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"), help="the FMU (default: dist/AuvTracking.fmu)"
    )
    p.add_argument("--out", default=str(ROOT / "dist" / "sweep"), help="output directory (default: dist/sweep)")
    p.add_argument("--study", choices=["gains", "montecarlo", "robustness", "all"], default="all")
    p.add_argument(
        "--runs", type=int, default=None, help="runs per study (default: gains 600, montecarlo 600, robustness 1200)"
    )
    p.add_argument("--seed", type=int, default=1, help="Monte Carlo seed; draw j uses seed * 1000000 + j (default 1)")
    p.add_argument(
        "--max-current",
        type=float,
        default=MAX_CURRENT,
        help=f"Monte Carlo: largest current speed in m/s (default {MAX_CURRENT:g}; 0: still water)",
    )
    p.add_argument(
        "--scheduler",
        default=None,
        help="address of a running Dask scheduler, tcp://HOST:PORT (default: a LocalCluster)",
    )
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes (default: one per core)")
    p.add_argument(
        "--fmu-on-workers", default=None, help="path of the FMU valid on every worker (default: send its bytes)"
    )
    p.add_argument(
        "--engine",
        choices=ENGINES,
        default="auvtrack",
        help="auvtrack.run_batch, a chunk of runs a task (default), or the FMU, a run a task",
    )
    p.add_argument(
        "--batch",
        type=int,
        default=None,
        help=f"runs per Dask task (default: fmu 1; auvtrack the study in 4 tasks a worker, at most {CHUNK})",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--rerun", default=None, help="a table written by this tool: run --run-id again and compare")
    p.add_argument("--run-id", type=int, default=None)
    args = p.parse_args(argv)
    if not 0.0 <= args.max_current <= 2.0:
        p.error("--max-current: a speed in [0, 2] m/s, the FMU's range of current_speed")
    if args.rerun:
        if args.run_id is None:
            p.error("--rerun needs --run-id")
        return rerun(args)

    from dask.distributed import Client

    info = FmuInfo(args.fmu)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    studies = ["gains", "montecarlo", "robustness"] if args.study == "all" else [args.study]
    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = local_cluster(args.workers)
        client = Client(cluster)
    summary = {
        "fmu": args.fmu,
        "fmu_sha256": info.sha256,
        "controller_laws": info.laws,
        "n_unit_in_fmu": info.n_unit,
        "studies": {},
    }
    text = ["# Sweep results", ""]
    try:
        workers = len(client.scheduler_info(n_workers=-1)["workers"]) if args.scheduler else len(cluster.workers)
        args.workers_n = workers
        print(f"Dask: {client.scheduler.address}, {workers} workers; FMU {args.fmu} (sha256 {info.sha256[:12]})")
        prepare_client(client)
        from auvtools.sweeps import plots as sweep_plots

        for study in studies:
            rows, wall = execute(study, info, args, client)
            meta = {
                "study": study,
                "runs": len(rows),
                "seed": args.seed,
                "max_current_mps": args.max_current,
                "fmu_sha256": info.sha256,
                "engine": args.engine,
                "controller_laws": info.laws,
                "n_unit_in_fmu": info.n_unit,
                "speeds_in": "rpm",
            }
            write_table(rows, out / study, meta)
            counts = {k: sum(r["stop_reason"] == k for r in rows) for k in sorted({r["stop_reason"] for r in rows})}
            summary["studies"][study] = {
                "runs": len(rows),
                "engine": args.engine,
                "wall_s": wall,
                "runs_per_s": len(rows) / wall,
                "workers": workers,
                "stop_reasons": counts,
            }
            print(
                f"{study}: {len(rows)} runs in {wall:.1f} s ({len(rows) / wall:.1f} runs/s on {workers} workers); {counts}"
            )
            if study == "gains":
                figs = sweep_plots.gain_maps(rows, info, out)
                text += gains_summary(rows, info)
            elif study == "robustness":
                figs = sweep_plots.robustness_figure(rows, out)
                text += robustness_summary(rows, info)
            else:
                figs = sweep_plots.montecarlo_figures(rows, info, out)
                text += montecarlo_summary(rows, info)
                for mode in MODES:
                    for law, _ in montecarlo_laws(info):
                        sens = sweep_plots.sensitivity(rows, info, mode, law)
                        top = sorted(sens.items(), key=lambda kv: -abs(kv[1]))[:4]
                        text.append(
                            f"- rank correlation of the steady position error with the coefficient errors "
                            f"({mode}, {law}, paper disturbance): " + ", ".join(f"{n} {c:+.2f}" for n, c in top)
                        )
            text += [""] + [f"![{f}]({f})" for f in figs] + [""]
            print("wrote " + ", ".join([f"{study}.parquet", f"{study}.csv"] + figs))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    (out / "summary.md").write_text("\n".join(text) + "\n")
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print("\n".join(text))
    print(f"wrote {out}/")
    return 0


if __name__ == "__main__":
    sys.exit(main())
