"""Rates of the Python package auvtrack (docs/python.md): a Monte Carlo
batch through auvtrack.run_batch on 1 and 2 threads, against the core's
scalar step (core_rate), and one run through auvtrack.simulate against
FMPy's co-simulation of the FMU.

    .venv/bin/python -m auvtools.bench.batch [--runs N] [--fmu dist/AuvTracking.fmu]

The batch is the sweeps' Monte Carlo kind on the circle with the
compensated law: a current of 0-0.3 m/s towards any direction, the ten
damping derivatives of the plant alone +-20 % uniform, the paper's
disturbance, 500 s at h = 0.01 s (50 000 steps a run). Printed: runs per
second, vehicle-steps per second per thread, ns per vehicle-step, and the
scaling from 1 to 2 threads; the load average, since other work on the
machine changes the numbers.
"""

import argparse
import os
import time

import auvtrack
import numpy as np

from auvtools.bench.fmu import core_rate
from auvtools.paths import ROOT

DAMPING = ["X_u", "X_uu", "Y_v", "Y_r", "Y_vv", "Y_rr", "N_v", "N_r", "N_vv", "N_rr"]
STEPS = 50_000  # a 500 s run at 0.01 s


def draws(n, seed=1):
    """The specs of `n` Monte Carlo draws."""
    rng = np.random.default_rng(seed)
    start = {v["name"]: v["start"] for v in auvtrack.variables()}
    specs = {
        "scenario": "circle",
        "controller": "compensated",
        "tau_dis_u": 5.0,
        "tau_dis_v": 5.0,
        "tau_dis_r": 2.0,
        "current_speed": rng.uniform(0.0, 0.3, n),
        "current_direction": rng.uniform(0.0, 2 * np.pi, n),
    }
    for name in DAMPING:
        specs[f"plant_{name}"] = start[name] * rng.uniform(0.8, 1.2, n)
    return specs


def core_step_ns():
    """The core's scalar step on the still-water circle (core_rate's
    step_ns), ns."""
    return core_rate()["step_ns"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=400, help="runs per batch (default 400)")
    p.add_argument("--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"))
    args = p.parse_args(argv)
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    specs = draws(args.runs)
    auvtrack.run_batch(
        {k: v[:4] if isinstance(v, np.ndarray) else v for k, v in specs.items()}, stop_time=50.0
    )  # warm-up
    rates = {}
    for threads in (1, 2):
        t0 = time.perf_counter()
        m = auvtrack.run_batch(specs, stop_time=500.0, threads=threads)
        wall = time.perf_counter() - t0
        rates[threads] = args.runs / wall
        per_thread = args.runs * STEPS / wall / threads
        print(
            f"run_batch, {threads} thread(s): {args.runs} runs of 500 s in {wall:.2f} s = {rates[threads]:.1f} runs/s; "
            f"{per_thread / 1e6:.2f} M vehicle-steps/s per thread ({1e9 / per_thread:.0f} ns a vehicle-step); "
            f"{int(m['completed'].sum())} completed"
        )
    print(f"scaling 1 -> 2 threads: {rates[2] / rates[1]:.2f}")
    print(f"10 000 such runs at the 2-thread rate: {10_000 / rates[2]:.0f} s")
    step = core_step_ns()
    print(f"core scalar step (core_rate, still-water circle, paper's law): {step:.0f} ns")
    from fmpy import simulate_fmu

    t0 = time.perf_counter()
    auvtrack.simulate(stop_time=500.0, output_interval=0.1)
    ours = time.perf_counter() - t0
    t0 = time.perf_counter()
    simulate_fmu(args.fmu, stop_time=500.0, output_interval=0.1, output=["x", "y", "pos_error"])
    fmpy = time.perf_counter() - t0
    print(
        f"simulate, 500 s at 0.1 s: {ours * 1e3:.1f} ms; FMPy co-simulation of the FMU: {fmpy * 1e3:.1f} ms "
        f"({fmpy / ours:.2f}x); the core's run: {step * STEPS / 1e6:.1f} ms ({ours / (step * STEPS * 1e-9):.2f}x)"
    )
    print(f"load average after: {os.getloadavg()[0]:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
