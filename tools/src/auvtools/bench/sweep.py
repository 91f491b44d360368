"""Scaling of the sweeps (auvtools.sweeps) on this machine: the cost of one
run in process, runs per second on a LocalCluster of 1 and 2 worker
processes, the scheduler's rate for empty tasks, and what these mean for a
cluster of 100 workers. Prints the load average before and after, since
other work on the machine changes the numbers.

    .venv/bin/python -m auvtools.bench.sweep dist/AuvTracking.fmu [--runs 80]
"""

import argparse
import math
import os
import statistics
import sys
import time

from auvtools.paths import ROOT
from auvtools.sweeps import cli as sweep
from auvtools.sweeps import run as sweep_run
from auvtools.sweeps import studies as sweep_studies


def specs_of(info, n):
    """n copies of the gain maps' default cell (circle, K2 = 0.5, C3 = 1.5,
    1 m/s, the paper's disturbance): 500 s, communication step 0.1 s."""
    specs, _ = sweep_studies.gains_study(info, 3)
    base = next(s for s in specs if s["disturbance"] is not None)
    base = dict(base, start=dict(base["start"], K2=0.5, C3=1.5, accel=0.02, rate=0.04))
    return [dict(base, run_id=i) for i in range(n)]


def plant_spec(info):
    specs, _ = sweep_studies.montecarlo_study(info, 3, seed=1)
    return next(s for s in specs if s["plant_delta"])


def per_run(spec, fmu, repeat):
    times = []
    for i in range(repeat):
        t0 = time.perf_counter()
        sweep_run.run(dict(spec, run_id=i), fmu)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times)


def noop(x):
    return x


def machine_parallelism(spec, fmu, repeat=10):
    """Throughput of two plain processes running the same runs at once,
    against one alone: what the machine gives two workers right now (2.0
    on two free cores; less when other work shares them)."""
    import multiprocessing as mp

    alone = sum(sweep_run.timed_runs(spec, fmu, repeat))
    with mp.get_context("spawn").Pool(2) as pool:
        pool.starmap(sweep_run.timed_runs, [(spec, fmu, 1)] * 2)  # warm up
        t0 = time.perf_counter()
        pool.starmap(sweep_run.timed_runs, [(spec, fmu, repeat)] * 2)
        both = time.perf_counter() - t0
    return 2 * alone / both


def cluster_rate(info, workers, n):
    from dask.distributed import Client

    with sweep.local_cluster(workers) as cluster, Client(cluster) as client:
        sweep.prepare_client(client)
        sweep.run_dask(client, specs_of(info, 2 * workers), info.data, show_progress=False)  # warm up
        specs = specs_of(info, n)
        t0 = time.perf_counter()
        results = sweep.run_dask(client, specs, info.data, show_progress=False)
        wall = time.perf_counter() - t0
        assert all(r["completed"] for r in results)
        in_worker = statistics.median(client.submit(sweep_run.timed_runs, specs[0], info.data, 15, pure=False).result())
        sched = None
        if workers == 2:
            m = 2000
            t0 = time.perf_counter()
            futures = client.map(noop, range(m), pure=False)
            client.gather(futures)
            sched = m / (time.perf_counter() - t0)
    return n / wall, sched, in_worker


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("fmu", nargs="?", default=str(ROOT / "dist" / "AuvTracking.fmu"))
    p.add_argument("--runs", type=int, default=80, help="runs timed per cluster size (default 80)")
    args = p.parse_args(argv)
    info = sweep_studies.FmuInfo(args.fmu)
    load0 = os.getloadavg()
    spec = specs_of(info, 1)[0]
    med, best = per_run(spec, info.data, 15)
    pmed, _ = per_run(plant_spec(info), info.data, 5)
    cap0 = machine_parallelism(spec, info.data)
    r1, _, w1 = cluster_rate(info, 1, args.runs)
    r2, sched, _ = cluster_rate(info, 2, args.runs)
    cap1 = machine_parallelism(spec, info.data)
    load1 = os.getloadavg()
    cores = os.cpu_count()
    print(
        f"sweep: one 500 s run in process {med * 1e3:.1f} ms median ({best * 1e3:.1f} ms best; communication step "
        f"0.1 s), {pmed * 1e3:.0f} ms with the plant-only damping error (step 0.01 s, inputs set every step)"
    )
    print(
        f"sweep on a LocalCluster, {args.runs} runs: 1 worker {r1:.1f} runs/s, 2 workers {r2:.1f} runs/s, "
        f"speed-up {r2 / r1:.2f} on {cores} cores (1 worker: {1e3 / r1:.1f} ms per run, of which "
        f"{w1 * 1e3:.1f} ms inside the task, {(1 / r1 - w1) * 1e3:+.1f} ms the difference: scheduling and transfer, or noise)"
    )
    print(
        f"sweep: the machine's own parallelism (2 plain processes against 1) {cap0:.2f} before, {cap1:.2f} after; "
        f"scheduler {sched:.0f} empty tasks/s; load average {load0[0]:.2f} before, {load1[0]:.2f} after (1 min)"
    )
    per_worker = r2 / 2
    demand = 100 * per_worker
    batch = max(1, math.ceil(demand / (0.5 * sched)))
    print(
        f"sweep: 100 workers at this per-worker rate would ask for {demand:.0f} runs/s "
        f"({1e5 / demand:.0f} s for 100 000 runs); one scheduler like this one serves about {sched:.0f} tasks/s, "
        f"so use --batch {batch} or more there to keep it under half its rate"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
