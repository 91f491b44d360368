"""The figures of the report under an earth-fixed current
(auvtools.report.current runs the study): current_errors.png,
current_paths.png and current_thrust.png."""

import math

import matplotlib
import numpy as np

from auvtools.report.current import (
    DIRECTIONS_DEG,
    GOAL,
    LAW_COLOR,
    LAWS,
    PATH_CASE,
    SHAPES,
    SPEED_STYLE,
    SPEEDS,
    THRUST_SCALE,
    Case,
)
from auvtools.report.figures import REF, broken, save, steady_span
from auvtools.report.runs import COMPENSATED, POS_LIMIT, STEADY_FRACTION

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen


def _panels(title):
    fig, axes = plt.subplots(2, 2, figsize=(13, 9), sharex=True)
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            ax.set_title(
                f"{shape}, {'with the paper disturbance (5 N, 5 N, 2 N m)' if disturbed else 'no body disturbance'}",
                fontsize=10,
            )
            ax.set_xticks(DIRECTIONS_DEG)
            ax.set_xlim(-10, 325)
            ax.grid(True, which="both", lw=0.4, alpha=0.6)
    for ax in axes[1]:
        ax.set_xlabel("direction the current flows towards [deg from the x axis]")
    fig.suptitle(title, fontsize=12)
    return fig, axes


def _curves(ax, runs, shape, disturbed, key, floor=0.0, ceiling=None):
    """One curve per law and speed of `key` against the direction (on a log
    scale unless a `ceiling` is given: then linear, and the values above it
    drawn at it as a triangle with their number); the still-water value of
    each law as a thin horizontal line."""
    plot = ax.semilogy if ceiling is None else ax.plot
    for law, label in LAWS:
        color = LAW_COLOR[law]
        for speed in SPEEDS:
            sub = [runs[Case(law, shape, disturbed, speed, d)] for d in DIRECTIONS_DEG]
            y = np.array([np.nan if r.m[key] is None else max(r.m[key], floor) for r in sub])
            shown = y if ceiling is None else np.minimum(y, ceiling)
            plot(DIRECTIONS_DEG, shown, color=color, lw=1.4, label=f"{label}, {speed:g} m/s", **SPEED_STYLE[speed])
            if ceiling is not None and np.any(y > ceiling):
                above = np.flatnonzero(y > ceiling)
                ax.plot(np.asarray(DIRECTIONS_DEG)[above], shown[above], "^", color=color, ms=9)
                lo, hi = (f"{v:.0f}" for v in (np.min(y[above]), np.max(y[above])))
                ax.annotate(
                    f"off scale at {speed:g} m/s: {lo if lo == hi else f'{lo}-{hi}'} N",
                    xy=(0.5, 0.97 - 0.06 * SPEEDS.index(speed)),
                    xycoords="axes fraction",
                    ha="center",
                    va="top",
                    fontsize=8,
                    color=color,
                )
        still = runs[Case(law, shape, disturbed, 0.0, 0)].m[key]
        if still is not None and still > floor:
            ax.axhline(still, color=color, lw=0.9, ls="-.", alpha=0.8, label=f"{label}, still water")


def _legend_below(fig, ax):
    """One legend for the four panels, under them (the panel `ax` has
    every kind of line)."""
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8.5, frameon=False)


def fig_current_errors(out, runs, stop_time):
    t_from = (1 - STEADY_FRACTION) * stop_time
    fig, axes = _panels(
        f"Beyond the paper: steady position error (max over {t_from:g}-{stop_time:g} s) in a current, "
        "against its direction"
    )
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            _curves(ax, runs, shape, disturbed, "steady_pos_error_max_m", floor=1e-4)
            ax.axhline(POS_LIMIT, color="black", lw=1.0, ls="--", label=f"Table I limit, {POS_LIMIT} m")
            ax.axhline(GOAL, color="tab:blue", lw=1.2, ls="--", label=f"goal at 0.2 m/s, {GOAL} m")
            ax.set_ylim(1e-4, 1e2)
            ax.set_ylabel("steady pos_error [m] (log)")
    _legend_below(fig, axes[0, 1])
    save(fig, out, "current_errors.png")


def fig_current_thrust(out, runs, stop_time):
    t_from = (1 - STEADY_FRACTION) * stop_time
    fig, axes = _panels(
        f"Beyond the paper: what the current costs, steady thrust of the busier thruster "
        f"(max over {t_from:g}-{stop_time:g} s), against its direction"
    )
    rated = next(iter(runs.values())).m["rated_thrust_N"]
    for i, shape in enumerate(SHAPES):
        for j, disturbed in enumerate((False, True)):
            ax = axes[i, j]
            _curves(ax, runs, shape, disturbed, "steady_thrust_max_N", ceiling=THRUST_SCALE)
            ax.axhline(rated, color="tab:purple", lw=1.0, ls="--", label=f"2.9 kgf rating, {rated:.2f} N")
            ax.set_ylim(0, THRUST_SCALE * 1.04)
            ax.set_ylabel("steady thrust of one thruster [N]")
    _legend_below(fig, axes[0, 1])
    save(fig, out, "current_thrust.png")


def fig_current_paths(out, runs, stop_time):
    """The path case: both laws' paths against the reference with the
    current as an arrow, an enlarged view, and the position error."""
    shape, disturbed, speed, direction = PATH_CASE
    paper, comp = (runs[Case(law, shape, disturbed, speed, direction)] for law, _ in LAWS)
    styles = (
        (
            paper,
            dict(color=LAW_COLOR["backstepping"], lw=1.5, label=f"the paper's law (controller = {paper.controller})"),
        ),
        (
            comp,
            dict(
                color=LAW_COLOR[COMPENSATED],
                lw=3.4,
                alpha=0.5,
                label=f"compensated law (controller = {comp.controller})",
            ),
        ),
    )
    fig, (ax, az, ae) = plt.subplots(1, 3, figsize=(16, 5.8), gridspec_kw=dict(width_ratios=[1.15, 1, 1.2]))
    k_ref = paper.kept
    for a in (ax, az):
        for run, style in styles[::-1]:
            a.plot(run.kept["x"], run.kept["y"], **style)
        a.plot(*broken(k_ref["x_d"], k_ref["y_d"]), **REF)
        a.set_xlabel("x [m]")
        a.set_ylabel("y [m]")
        a.grid(True, lw=0.4)
    ax.plot(k_ref["x"][0], k_ref["y"][0], "ko", ms=5, label="start")
    ax.set_aspect("equal", adjustable="datalim")
    # The current: an arrow of 50 m per m/s, centred on the mean of the
    # reference over the steady window (the circle's centre).
    t = paper.kept["t"]
    steady = np.flatnonzero(t >= (1 - STEADY_FRACTION) * stop_time - 1e-9)
    idx = steady if len(steady) else np.arange(len(t))
    d, length = math.radians(direction), 50.0 * speed
    xc, yc = float(np.mean(k_ref["x_d"][idx])), float(np.mean(k_ref["y_d"][idx]))
    x0, y0 = xc - 0.5 * length * math.cos(d), yc - 0.5 * length * math.sin(d)
    ax.annotate(
        "",
        xy=(x0 + length * math.cos(d), y0 + length * math.sin(d)),
        xytext=(x0, y0),
        arrowprops=dict(arrowstyle="-|>", color="tab:blue", lw=2.2),
    )
    ax.text(
        xc,
        min(y0, yc) - 2.0,
        f"current {speed:g} m/s\ntowards {direction} deg",
        color="tab:blue",
        fontsize=9,
        va="top",
        ha="center",
    )
    ax.set_title(f"{shape}, paper disturbance, current {speed:g} m/s towards {direction} deg: paths", fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    # Enlarged where the paper's law is farthest off in the steady window.
    j = int(idx[np.argmax(paper.kept["pos_error"][idx])])
    w = max(2.0, 1.4 * float(paper.kept["pos_error"][j]))
    cx, cy = k_ref["x_d"][j], k_ref["y_d"][j]
    for run, style in styles:
        az.plot([cx, run.kept["x"][j]], [cy, run.kept["y"][j]], color=style["color"], lw=0.8)
        az.plot(run.kept["x"][j], run.kept["y"][j], "o", color=style["color"], ms=8)
    az.plot(cx, cy, "ks", ms=5, zorder=6)
    az.set_xlim(cx - w, cx + w)
    az.set_ylim(cy - w, cy + w)
    az.set_aspect("equal", adjustable="box")
    az.set_title(f"enlarged at t = {t[j]:.1f} s: reference (square), vehicles (dots)", fontsize=10)
    az.annotate(
        f"position error: paper's law {paper.kept['pos_error'][j]:.2f} m,\n"
        f"compensated {comp.kept['pos_error'][j]:.1e} m",
        xy=(0.02, 0.97),
        xycoords="axes fraction",
        va="top",
        fontsize=8.5,
        bbox=dict(boxstyle="round", fc="white", ec="0.7"),
    )
    for run, style in styles:
        ae.semilogy(run.kept["t"], np.maximum(run.kept["pos_error"], 1e-16), **dict(style, lw=1.5, alpha=1.0))
    ae.axhline(POS_LIMIT, color="black", lw=1.0, ls="--", label=f"Table I limit, {POS_LIMIT} m")
    ae.axhline(GOAL, color="tab:blue", lw=1.2, ls="--", label=f"goal, {GOAL} m")
    steady_span(ae, stop_time)
    ae.set_xlim(0, stop_time)
    ae.set_ylim(1e-5, 1e2)
    ae.set_xlabel("time [s]  (shaded: steady window)")
    ae.set_ylabel("pos_error [m] (log)")
    ae.set_title("position error", fontsize=10)
    ae.legend(loc="upper right", fontsize=8)
    ae.grid(True, which="both", lw=0.4, alpha=0.6)
    fig.suptitle(
        "Beyond the paper: the paper's law and the compensated law in a current, with the paper's disturbance",
        fontsize=12,
    )
    fig.tight_layout()
    save(fig, out, "current_paths.png")
