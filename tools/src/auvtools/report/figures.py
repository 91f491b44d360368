"""The report's figures of the paper's cases: the analogues of the paper's
Figs. 4-9, the allowable limits, and where the printed gain and the
printed trajectories stop; the drawing helpers the figures beyond the
paper (auvtools.report.compensated) share."""

import math
import textwrap

import matplotlib
import numpy as np
from matplotlib.patches import Rectangle

from auvtools.report.runs import (
    D_R_MIN,
    HEADING_LIMIT,
    JUBILEE_SPEED,
    POS_LIMIT,
    STEADY_FRACTION,
    metrics,
    rated_rpm,
)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

NO_DIST = dict(color="tab:blue", lw=1.6, label="without disturbance")
DIST = dict(color="tab:red", lw=1.6, label="with disturbance (5 N, 5 N, 2 N m)")
REF = dict(color="black", lw=1.0, ls="--", label="reference", zorder=5)
# The undisturbed path lies on the reference: drawn wide and light under it.
NO_DIST_PATH = dict(NO_DIST, lw=3.4, alpha=0.45)
DPI = 100
JUMP = 0.5  # m between samples: the reference is drawn broken there


def save(fig, out, name):
    fig.savefig(out / name, dpi=DPI)
    plt.close(fig)


def mark_curve_start(ax, run):
    t0 = run.params["accel_time"]
    if run.t[-1] > t0:
        ax.axvline(t0, color="0.5", lw=0.8, ls=":")


def steady_span(ax, stop_time):
    ax.axvspan((1 - STEADY_FRACTION) * stop_time, stop_time, color="0.92", zorder=0)


def zoom_point(run, stop_time):
    """Index of the largest position error in the steady window (or over
    the whole run if it stopped)."""
    steady = run.t >= (1 - STEADY_FRACTION) * stop_time - 1e-9 if run.completed else np.ones_like(run.t, bool)
    idx = np.flatnonzero(steady)
    return int(idx[np.argmax(run.d["pos_error"][idx])])


def broken(x, y):
    """x, y with NaN inserted where consecutive samples are more than JUMP apart."""
    gaps = np.flatnonzero(np.hypot(np.diff(x), np.diff(y)) > JUMP) + 1
    return np.insert(x, gaps, np.nan), np.insert(y, gaps, np.nan)


def draw_paths(ax, a, b, styles=(NO_DIST_PATH, DIST)):
    """The paths of runs `a` and `b` (in `styles`), the reference and the
    start (those of `a`; the two runs share them), on labelled axes."""
    ax.plot(a.d["x"], a.d["y"], **styles[0])
    ax.plot(b.d["x"], b.d["y"], **styles[1])
    ax.plot(*broken(a.d["x_d"], a.d["y_d"]), **REF)
    ax.plot(a.d["x"][0], a.d["y"][0], "ko", ms=5, label="start")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4)


def mark_instant(ax, ref, k, marked, text, fontsize, half_w, half_h):
    """An enlarged view around the reference point of sample `k`: each
    (run, style, marker size) of `marked` as a dot joined to that point,
    the point as a square, `text` in a box; returns the point."""
    cx, cy = ref.d["x_d"][k], ref.d["y_d"][k]
    for run, style, ms in marked:
        ax.plot([cx, run.d["x"][k]], [cy, run.d["y"][k]], color=style["color"], lw=0.8)
        ax.plot(run.d["x"][k], run.d["y"][k], "o", color=style["color"], ms=ms, alpha=0.8)
    ax.plot(cx, cy, "ks", ms=5, zorder=6)
    ax.annotate(
        text,
        xy=(0.02, 0.97),
        xycoords="axes fraction",
        va="top",
        fontsize=fontsize,
        bbox=dict(boxstyle="round", fc="white", ec="0.7"),
    )
    ax.set_xlim(cx - half_w, cx + half_w)
    ax.set_ylim(cy - half_h, cy + half_h)
    ax.set_aspect("equal", adjustable="box")
    return cx, cy


def draw_zoom(ax, a, b, k, half_w, half_h):
    draw_paths(ax, a, b)
    text = (
        f"t = {a.t[k]:.1f} s: reference point (square) and\nvehicle positions (dots) at the same time;\n"
        f"position error with disturbance {b.d['pos_error'][k]:.2f} m"
    )
    return mark_instant(ax, a, k, ((a, NO_DIST, 11), (b, DIST, 7)), text, 8.5, half_w, half_h)


def fig_paths_circle(out, a, b, stop_time, fname, title):
    fig, (ax, az) = plt.subplots(1, 2, figsize=(12, 5.6), gridspec_kw=dict(width_ratios=[1.15, 1]))
    draw_paths(ax, a, b)
    ax.set_aspect("equal", adjustable="datalim")
    k = zoom_point(b, stop_time)
    w = max(2.5, 2.5 * float(b.d["pos_error"][k]))
    cx, cy = draw_zoom(az, a, b, k, w, w)
    ax.add_patch(Rectangle((cx - w, cy - w), 2 * w, 2 * w, fill=False, ec="tab:green", lw=1.4, zorder=7))
    ax.annotate(
        "enlarged (right)", (cx + w, cy + w), xytext=(6, 6), textcoords="offset points", color="tab:green", fontsize=9
    )
    ax.set_title("reference and actual paths")
    az.set_title(f"enlarged view ({2 * w:.1f} m x {2 * w:.1f} m)")
    ax.legend(loc="best", fontsize=8.5)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_paths_sinusoid(out, a, b, stop_time, fname, title):
    fig, (ax, az) = plt.subplots(2, 1, figsize=(12, 7.6), gridspec_kw=dict(height_ratios=[1, 1.15]))
    draw_paths(ax, a, b)
    k = zoom_point(b, stop_time)
    hh = max(2.0, 2.0 * float(b.d["pos_error"][k]))
    hw = 3.2 * hh
    cx, cy = draw_zoom(az, a, b, k, hw, hh)
    ax.add_patch(Rectangle((cx - hw, cy - hh), 2 * hw, 2 * hh, fill=False, ec="tab:green", lw=1.4, zorder=7))
    ax.annotate(
        "enlarged (below)",
        (cx - hw, cy + hh),
        xytext=(-4, 2),
        textcoords="offset points",
        ha="right",
        color="tab:green",
        fontsize=9,
    )
    ax.set_title("reference and actual paths (axes not to scale)")
    az.set_title(f"enlarged view ({2 * hw:.1f} m x {2 * hh:.1f} m, to scale)")
    ax.legend(loc="lower left", fontsize=8.5, ncol=4)
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_errors(out, a, b, stop_time, fname, title):
    """Errors over the run (left) and, enlarged, the undisturbed transient
    after the path starts to curve (right), which the disturbed run's scale
    hides."""
    fig, axes = plt.subplots(3, 2, figsize=(13, 8.2), gridspec_kw=dict(width_ratios=[1.6, 1]))
    series = [("x_e", "x_e [m]", 1.0), ("y_e", "y_e [m]", 1.0), ("psi_e", "psi_e [deg]", 180 / math.pi)]
    t0 = a.params["accel_time"]
    zoom = (max(0.0, t0 - 5.0), min(stop_time, t0 + 100.0))
    inside = (a.t >= zoom[0]) & (a.t <= zoom[1])
    for row, (key, ylabel, scale) in enumerate(series):
        ax = axes[row, 0]
        steady_span(ax, stop_time)
        ax.plot(a.t, a.d[key] * scale, **NO_DIST)
        ax.plot(b.t, b.d[key] * scale, **DIST)
        ax.axhline(0, color="0.4", lw=0.6)
        mark_curve_start(ax, a)
        ax.set_ylabel(ylabel)
        ax.set_xlim(0, stop_time)
        ax.grid(True, lw=0.4)
        zx = axes[row, 1]
        zx.plot(a.t[inside], a.d[key][inside] * scale, **NO_DIST)
        zx.axhline(0, color="0.4", lw=0.6)
        mark_curve_start(zx, a)
        zx.set_xlim(*zoom)
        zx.grid(True, lw=0.4)
    axes[0, 0].set_title(
        "tangential (x_e), cross-track (y_e) and heading (psi_e, eq. 16) errors of the transformed point", fontsize=10
    )
    axes[0, 1].set_title(f"without disturbance, enlarged: {zoom[0]:g}-{zoom[1]:g} s", fontsize=10)
    axes[0, 0].legend(loc="upper right", fontsize=8.5)
    axes[-1, 0].set_xlabel("time [s]  (dotted: the path starts to curve; shaded: steady window)")
    axes[-1, 1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_thrusters(out, a, b, stop_time, fname, title):
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), gridspec_kw=dict(width_ratios=[1.6, 1]), sharey="row")
    rated = rated_rpm(a)
    t0 = a.params["accel_time"]
    zoom = (max(0.0, t0 - 10.0), min(stop_time, t0 + 50.0))
    for row, (key, name) in enumerate((("n_p", "port n_p"), ("n_s", "starboard n_s"))):
        for col in range(2):
            ax = axes[row, col]
            ax.plot(a.t, a.d[key], **NO_DIST)
            ax.plot(b.t, b.d[key], **DIST)
            for sgn in (1, -1):
                ax.axhline(
                    sgn * rated,
                    color="tab:purple",
                    lw=1.0,
                    ls="--",
                    label=f"2.9 kgf rating ({rated:.0f} rpm)" if sgn > 0 else None,
                )
            mark_curve_start(ax, a)
            ax.grid(True, lw=0.4)
            if col == 0:
                ax.set_ylabel(f"{name} [rpm]")
                ax.set_xlim(0, stop_time)
            else:
                ax.set_xlim(*zoom)
        axes[row, 1].set_title(f"{name}, enlarged: {zoom[0]:g}-{zoom[1]:g} s", fontsize=10)
        axes[row, 0].set_title(f"{name}", fontsize=10)
    axes[0, 0].legend(loc="lower right", fontsize=8.5)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    save(fig, out, fname)


def fig_limits(out, runs, stop_time):
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for col, (a, b, name) in enumerate(
        (
            (runs["circle"], runs["circle_disturbed"], "circle"),
            (runs["sinusoid"], runs["sinusoid_disturbed"], "sinusoid"),
        )
    ):
        ax_p, ax_h = axes[0, col], axes[1, col]
        for run, style in ((a, NO_DIST), (b, DIST)):
            m = metrics(run, stop_time)
            ax_p.semilogy(run.t, np.maximum(run.d["pos_error"], 1e-16), **style)
            ax_h.plot(run.t, np.degrees(np.abs(run.d["heading_error"])), **style)
            for ax, key in ((ax_p, "t_enter_pos_s"), (ax_h, "t_enter_heading_s")):
                if m[key] is not None and m[key] > 0:
                    ax.axvline(m[key], color=style["color"], lw=0.9, ls="-.")
        ax_p.axhline(POS_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {POS_LIMIT} m")
        ax_h.axhline(HEADING_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {HEADING_LIMIT:g} deg")
        ax_p.set_ylim(1e-14, 1e2)
        ax_p.set_title(f"{name}: position error")
        ax_h.set_title(f"{name}: heading error")
        ax_h.set_xlabel("time [s]  (dash-dot: enters the limit for good)")
        for ax in (ax_p, ax_h):
            steady_span(ax, stop_time)
            ax.grid(True, lw=0.4)
            ax.set_xlim(0, stop_time)
        ax_p.set_ylabel("pos_error [m] (log)")
        ax_h.set_ylabel("|psi - psi_d| [deg]")
    axes[0, 0].legend(loc="center right", fontsize=8.5)
    axes[1, 0].legend(loc="upper right", fontsize=8.5)
    fig.suptitle("JUBILEE's allowable errors (Table I): 0.5 m and 2 deg")
    fig.tight_layout()
    save(fig, out, "allowable_limits.png")


def path_speed(run):
    return np.hypot(np.gradient(run.d["x_d"], run.t), np.gradient(run.d["y_d"], run.t))


def stop_label(run):
    return f"stops at t = {run.t[-1]:.2f} s" if not run.completed else "runs to the end"


def fig_printed_gain(out, runs, stop_time):
    t_max = min(stop_time, 100.0)
    shown = [
        ("circle_K2_2", "circle, K2 = 2 (sinusoid identical: same straight start)", "tab:red", "-"),
        ("sinusoid_disturbed_K2_2", "sinusoid + disturbance, K2 = 2 (as the circle's before 50 s)", "tab:orange", "-"),
        ("circle_disturbed_K2_2", "circle + disturbance, K2 = 2", "tab:green", "-"),
        ("circle", "circle, default K2 = 0.5", "tab:blue", "--"),
    ]
    fig, axes = plt.subplots(3, 1, figsize=(11, 10), sharex=True)
    ref = runs["circle"]
    cut = ref.t <= t_max + 1e-9
    axes[1].plot(
        ref.t[cut], path_speed(ref)[cut], color="black", lw=1.0, ls=":", label="path speed U = |p'| (from x_d, y_d)"
    )
    for name, label, color, ls in shown:
        run = runs[name]
        sel = run.t <= t_max + 1e-9
        t, d_r = run.t[sel], run.d["D_r"][sel]
        k2 = run.params["K2"]
        lab = f"{label}: {stop_label(run)}"
        axes[0].plot(t, d_r, color=color, ls=ls, lw=1.5)
        axes[1].plot(t, run.d["u"][sel], color=color, ls=ls, lw=1.5, label=lab)
        axes[2].plot(t, k2 / (1.0 - d_r), color=color, ls=ls, lw=1.5)
        if not run.completed:
            for ax, y in ((axes[0], d_r[-1]), (axes[1], run.d["u"][sel][-1]), (axes[2], k2 / (1.0 - d_r[-1]))):
                ax.axvline(t[-1], color=color, lw=0.8, ls=":")
                ax.plot(t[-1], y, "x", color=color, ms=10, mew=2)
    axes[0].axhline(D_R_MIN, color="k", lw=1.0, ls="--", label=f"the FMU stops below D_r = {D_R_MIN}")
    axes[0].set_ylabel("margin D_r [-] (eq. 20)")
    axes[0].set_ylim(-0.05, 1.05)
    axes[0].legend(loc="upper right", fontsize=8.5)
    axes[0].set_title("margin D_r = 1 - K2 (alpha u_d - gamma) / (beta Delta^2): the law divides by it")
    axes[1].set_ylabel("surge velocity u [m/s]")
    axes[1].legend(loc="lower right", fontsize=8.5)
    axes[2].axhline(2.0, color="tab:red", lw=1.0, ls="--", label="printed K2 = 2")
    axes[2].axhline(0.5, color="tab:blue", lw=1.0, ls="--", label="default K2 = 0.5")
    axes[2].set_ylim(0, 6)
    axes[2].set_ylabel("bound on K2 = K2 / (1 - D_r) [1/m]")
    axes[2].set_title("largest K2 with D_r > 0 at the current state; it falls as the speed rises", fontsize=10)
    axes[2].legend(loc="upper right", fontsize=8.5)
    axes[2].set_xlabel("time [s]  (x: last sample before the FMU stopped)")
    axes[2].set_xlim(0, t_max)
    for ax in axes:
        ax.grid(True, lw=0.4)
    msgs = [f'{label}: "{runs[name].message}"' for name, label, _, _ in shown if not runs[name].completed]
    note = "\n".join(textwrap.fill(m, 150) for m in msgs) if msgs else "no run stopped within this horizon"
    fig.suptitle("The printed gain K2 = 2: where and why the controller stops")
    # Room at the bottom for the messages: about 0.125 in per line of 7.6 pt text.
    bottom = (0.15 + 0.125 * (note.count("\n") + 2)) / fig.get_figheight()
    fig.tight_layout(rect=(0, bottom, 1, 1))
    fig.text(
        0.01,
        0.01,
        "FMU messages (fmi2DoStep returned fmi2Error):\n" + note,
        fontsize=7.6,
        va="bottom",
        family="monospace",
    )
    save(fig, out, "printed_gain.png")


def fig_printed_trajectories(out, runs, reference, stop_time):
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    a, b = runs["circle_as_printed"], runs["circle_as_printed_disturbed"]
    ax = axes[0, 0]
    draw_paths(ax, a, b)
    ax.set_aspect("equal", adjustable="datalim")
    steps = np.hypot(np.diff(a.d["x_d"]), np.diff(a.d["y_d"]))
    j = int(np.argmax(steps)) + 1
    if steps[j - 1] > JUMP:
        ax.annotate(
            f"reference jumps {steps[j - 1]:.0f} m\nat t = {a.t[j]:g} s",
            (a.d["x_d"][j], a.d["y_d"][j]),
            xytext=(0.02, 0.97),
            textcoords="axes fraction",
            arrowprops=dict(arrowstyle="->"),
            fontsize=9,
            va="top",
        )
    ax.set_title("circle as printed: paths (default gains)")
    ax.legend(loc="lower center", bbox_to_anchor=(0.45, 0.12), fontsize=8)

    ax = axes[0, 1]
    rated = rated_rpm(a)
    for run, style in ((a, NO_DIST), (b, DIST)):
        ax.semilogy(run.t, np.maximum(np.maximum(np.abs(run.d["n_p"]), np.abs(run.d["n_s"])), 1.0), **style)
    ax.axhline(rated, color="tab:purple", lw=1.0, ls="--", label=f"2.9 kgf rating ({rated:.0f} rpm)")
    ax.set_ylim(10, 1e5)
    ax.set_xlim(0, stop_time)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("max(|n_p|, |n_s|) [rpm] (log)")
    ax.set_title("circle as printed: thruster speed")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(True, lw=0.4)

    c, e = runs["sinusoid_as_printed"], runs["sinusoid_as_printed_disturbed"]
    t_max = min(stop_time, 100.0)
    sel = reference.t <= t_max + 1e-9
    ax = axes[1, 0]
    ax.plot(
        reference.d["x_d"][sel],
        reference.d["y_d"][sel],
        color="black",
        lw=1.0,
        ls="--",
        label=f"reference to t = {t_max:g} s",
    )
    for run, style in ((c, NO_DIST), (e, DIST)):
        ax.plot(run.d["x"], run.d["y"], **style)
        if not run.completed:
            ax.plot(run.d["x"][-1], run.d["y"][-1], "x", color=style["color"], ms=10, mew=2)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("sinusoid as printed: the vehicle stops at x (default gains)")
    ax.legend(loc="lower left", fontsize=8)
    ax.grid(True, lw=0.4)

    ax = axes[1, 1]
    ax.plot(reference.t[sel], path_speed(reference)[sel], color="black", lw=1.2, label="printed sinusoid: path speed U")
    default = runs["sinusoid"]
    dsel = default.t <= t_max + 1e-9
    ax.plot(
        default.t[dsel], path_speed(default)[dsel], color="0.5", lw=1.2, ls="-.", label="default sinusoid: path speed U"
    )
    ax.axhline(
        JUBILEE_SPEED, color="tab:purple", lw=1.0, ls="--", label=f"JUBILEE's speed, {JUBILEE_SPEED:g} m/s (Table I)"
    )
    for run, style in ((c, NO_DIST), (e, DIST)):
        if not run.completed:
            ax.axvline(
                run.t[-1],
                color=style["color"],
                lw=1.0,
                ls=":",
                label=f"{style['label'].split(' (')[0]}: {stop_label(run)}",
            )
    ax.set_xlim(0, t_max)
    ax.set_ylim(0, 4.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("U [m/s]")
    ax.set_title("sinusoid as printed: the speed it asks for", fontsize=11)
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(True, lw=0.4)
    fig.suptitle("The trajectories as printed (scenarios circle_as_printed, sinusoid_as_printed)")
    fig.tight_layout()
    save(fig, out, "printed_trajectories.png")
