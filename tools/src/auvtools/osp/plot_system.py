"""The two-FMU system of osp/ (the survey mission flying the vehicle,
docs/system.md) run through FMPy, against the vehicle FMU alone:

    .venv/bin/python -m auvtools.osp.plot_system [--osp dist/osp] [--fmu dist/AuvTracking.fmu]

The system is run by `auvtools.osp.coupling` (libcosim's order of calls) at
communication steps of 0.01, 0.05 and 0.1 s, the vehicle alone (scenario
survey, its reference computed inside) at 0.01 s; the largest distance
between their positions is printed per step size, over the whole run, in
the start from rest (before the first turn) and on the straight legs
SETTLE s past a turn. Writes docs/figures/system.png: the
vehicle's track over the survey's reference and waypoints, and the
distance against time at each step size. `make osp` writes dist/osp/."""

import argparse
import pathlib
import sys

import matplotlib
import numpy as np

from auvtools.fmi.session import Session
from auvtools.fmi.stepping import record
from auvtools.osp.coupling import Coupling
from auvtools.paths import ROOT
from auvtools.report.figures import save
from auvtools.report.survey import WAYPOINTS

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

STOP = 900.0  # s: past the survey's last waypoint (826.7 s)
STEPS = (0.01, 0.05, 0.1)  # s, the communication steps compared
SAMPLE = 0.1  # s: every run is compared at the multiples of this
SETTLE = 15.0  # s after a turn, when the straight legs are told apart
VEHICLE = ["x", "y", "psi", "pos_error", "x_d", "y_d", "rbar_d"]
MISSION = ["x_ref", "y_ref"]


def system_run(osp, h, stop=STOP, mission=None, sequential=False):
    """The system of the folder `osp` through FMPy at step `h` (s) to
    `stop`: (times, {instance: array}), the vehicle ("auv") with VEHICLE,
    the mission with MISSION, a row before the first step and after each.
    `mission`: the mission's initial values instead of the system's;
    `sequential`: see `Coupling.run`."""
    c = Coupling.from_osp(osp)
    if mission is not None:
        c.start_values["mission"] = mission
    try:
        c.initialize()
        n = round(stop / h)
        out = c.run(n, h, {"auv": VEHICLE, "mission": MISSION}, sequential)
    finally:
        c.close()
    return np.arange(n + 1) * h, out


def single_run(fmu, h=0.01, stop=STOP, scenario="survey"):
    """The vehicle FMU alone on `scenario` at step `h` (s): (times, array
    of VEHICLE)."""
    s = Session(str(fmu), name="alone")
    try:
        s.start({"scenario": scenario})
        n = round(stop / h)
        values, done = record(s, VEHICLE, n, h)
    finally:
        s.close()
    if done != n:
        raise RuntimeError(f"the vehicle alone stopped at step {done} of {n}: {s.errors()}")
    return np.arange(n + 1) * h, values


def at_samples(t, values, every=SAMPLE):
    """The rows of `values` at the multiples of `every` (s)."""
    k = round(every / (t[1] - t[0]))
    return values[::k]


def distance(a, b):
    """|(x, y) of a - (x, y) of b| per row, m (x, y the first two columns)."""
    return np.hypot(a[:, 0] - b[:, 0], a[:, 1] - b[:, 1])


def parts(t, alone):
    """Masks over the samples `t` of the vehicle alone's run `alone`
    (VEHICLE): {"start": before the first turn, "settled": on a straight
    leg SETTLE s past a turn, "turns": the rest}."""
    turning = alone[:, VEHICLE.index("rbar_d")] != 0.0
    last_turn = np.maximum.accumulate(np.where(turning, t, -np.inf))
    start = t < t[np.argmax(turning)]
    settled = ~turning & (t - last_turn > SETTLE)
    return {"start": start, "settled": settled, "turns": ~start & ~settled}


def step_study(osp, fmu, steps=STEPS, stop=STOP):
    """{h: (sample times, distance from the vehicle alone at 0.01 s)},
    the masks of `parts` at the samples, and the runs at each step ({h:
    (t, out)})."""
    t1, alone = single_run(fmu, 0.01, stop)
    ref, ts = at_samples(t1, alone), at_samples(t1, t1)
    runs, gaps = {}, {}
    for h in steps:
        runs[h] = t, out = system_run(osp, h, stop)
        gaps[h] = (at_samples(t, t), distance(at_samples(t, out["auv"]), ref))
    return gaps, parts(ts, ref), runs


def figure(out, gaps, runs):
    h0 = min(runs)
    t, run = runs[h0]
    auv = run["auv"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(13, 5.2), gridspec_kw={"width_ratios": [1.15, 1]})
    ax.plot(run["mission"][:, 0], run["mission"][:, 1], color="0.6", lw=3.0, label="reference (mission FMU)")
    ax.plot(auv[:, 0], auv[:, 1], color="tab:blue", lw=1.0, label="vehicle (vehicle FMU)")
    ax.plot(WAYPOINTS[:, 0], WAYPOINTS[:, 1], "ks", ms=4, mfc="none", label="waypoints")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal")
    ax.grid(True, lw=0.4)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3, fontsize=9)
    ax.set_title(f"Survey through the system, step {h0:g} s")
    for h, (ts, d) in sorted(gaps.items()):
        bx.semilogy(ts[1:], np.maximum(d[1:], 1e-16), lw=0.8, label=f"step {h:g} s (largest {d.max():.2g} m)")
    bx.set_xlabel("t [s]")
    bx.set_ylabel("distance from the vehicle FMU alone [m]")
    bx.grid(True, which="both", lw=0.3)
    bx.legend(fontsize=9)
    bx.set_title("The system against the vehicle alone (its own survey, 0.01 s)")
    fig.tight_layout()
    save(fig, out.parent, out.name)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--osp", default=str(ROOT / "dist" / "osp"))
    ap.add_argument("--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"))
    ap.add_argument("--out", default=str(ROOT / "docs" / "figures" / "system.png"))
    args = ap.parse_args()
    gaps, masks, runs = step_study(pathlib.Path(args.osp), args.fmu)
    print("largest distance from the vehicle alone, m")
    print("step (s) | whole run | start | turns | straight legs past the turns")
    for h, (_, d) in sorted(gaps.items()):
        print(
            f"{h:g} | {d.max():.2e} | " + " | ".join(f"{d[masks[k]].max():.2e}" for k in ("start", "turns", "settled"))
        )
    figure(pathlib.Path(args.out), gaps, runs)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
