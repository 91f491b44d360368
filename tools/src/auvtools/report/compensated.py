"""The report's figures beyond the paper: the paper's law and the
compensated law under the constant and the varying disturbance, paths
and errors, and the compensated law's disturbance observer."""

import matplotlib
import numpy as np

from auvtools.report.figures import (
    REF,
    broken,
    draw_paths,
    mark_curve_start,
    mark_instant,
    save,
    steady_span,
    zoom_point,
)
from auvtools.report.runs import (
    ESTIMATES,
    HEADING_LIMIT,
    POS_LIMIT,
    STEADY_FRACTION,
    SWAY_AMPLITUDE,
    SWAY_MEAN,
    SWAY_PERIOD,
    metrics,
)

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

PAPER_LAW = dict(color="tab:red", lw=1.5, label="the paper's law")
COMP_LAW = dict(color="tab:green", lw=1.5)
# The compensated path lies on the reference: drawn wide and light under it.
COMP_PATH = dict(COMP_LAW, lw=3.6, alpha=0.5)
TRUE_DIS = dict(color="black", lw=1.1, ls="--", label="true disturbance")
SHAPES = (("circle", "circle"), ("sinusoid", "sinusoid"))
DISTURBANCES = (
    ("disturbed", "constant disturbance (5 N, 5 N, 2 N m)"),
    ("varying", f"varying: sway {SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s"),
)


def comp_style(comp, style=COMP_LAW):
    """`style` labelled with the compensated law's value of `controller`,
    as the FMU reports it for the run `comp`."""
    return dict(style, label=f"compensated law (controller = {comp.params['controller']})")


def law_pair(runs, shape, kind):
    """(the paper's law, the compensated law) for a disturbed case."""
    return runs[f"{shape}_{kind}" if kind == "varying" else f"{shape}_disturbed"], runs[f"{shape}_{kind}_compensated"]


def draw_law_zoom(ax, paper, comp, k, half_w, half_h):
    ax.plot(comp.d["x"], comp.d["y"], **comp_style(comp, COMP_PATH))
    ax.plot(paper.d["x"], paper.d["y"], **PAPER_LAW)
    ax.plot(*broken(paper.d["x_d"], paper.d["y_d"]), **REF)
    text = (
        f"t = {paper.t[k]:.1f} s: reference (square), vehicles (dots)\n"
        f"position error: paper's law {paper.d['pos_error'][k]:.2f} m,\ncompensated {comp.d['pos_error'][k]:.1e} m"
    )
    mark_instant(ax, paper, k, ((comp, COMP_LAW, 11), (paper, PAPER_LAW, 7)), text, 8, half_w, half_h)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.grid(True, lw=0.4)


def fig_compensated_paths(out, runs, stop_time):
    fig, axes = plt.subplots(2, 3, figsize=(14, 8.8), gridspec_kw=dict(width_ratios=[1.25, 1, 1]))
    for row, (shape, name) in enumerate(SHAPES):
        paper, comp = law_pair(runs, shape, "disturbed")
        ax = axes[row, 0]
        draw_paths(ax, comp, paper, (comp_style(comp, COMP_PATH), PAPER_LAW))
        if shape == "circle":
            ax.set_aspect("equal", adjustable="datalim")
            ax.set_title(f"{name}, constant disturbance: paths")
        else:
            ax.set_title(f"{name}, constant disturbance: paths (axes not to scale)")
        for col, (kind, label) in enumerate(DISTURBANCES, start=1):
            paper, comp = law_pair(runs, shape, kind)
            k = zoom_point(paper, stop_time)
            w = max(2.0, 2.5 * float(paper.d["pos_error"][k]))
            draw_law_zoom(axes[row, col], paper, comp, k, w, w)
            axes[row, col].set_title(
                f"{name}, {label.split(':')[0].split(' (')[0]}: enlarged ({2 * w:.1f} m)", fontsize=10
            )
    axes[0, 0].legend(loc="best", fontsize=8.5)
    fig.suptitle(
        "Beyond the paper: the paper's law and the compensated law under disturbance\n"
        f"(enlarged where the paper's law is farthest off in the steady window; "
        f"varying: sway {SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s)",
        fontsize=12,
    )
    fig.tight_layout()
    save(fig, out, "compensated_paths.png")


def fig_compensated_errors(out, runs, stop_time):
    fig, axes = plt.subplots(4, 2, figsize=(13, 12.5), sharex=True)
    row = 0
    for shape, name in SHAPES:
        for kind, label in DISTURBANCES:
            paper, comp = law_pair(runs, shape, kind)
            ax_p, ax_h = axes[row]
            for run, style in ((paper, PAPER_LAW), (comp, comp_style(comp))):
                m = metrics(run, stop_time)
                ax_p.semilogy(run.t, np.maximum(run.d["pos_error"], 1e-16), **style)
                ax_h.plot(run.t, np.degrees(run.d["heading_error"]), **style)
                if m["t_enter_pos_s"] is not None and m["t_enter_pos_s"] > 0:
                    ax_p.axvline(m["t_enter_pos_s"], color=style["color"], lw=0.9, ls="-.")
            ax_p.axhline(POS_LIMIT, color="k", lw=1.0, ls="--", label=f"limit {POS_LIMIT} m")
            for sgn in (1, -1):
                ax_h.axhline(
                    sgn * HEADING_LIMIT,
                    color="k",
                    lw=1.0,
                    ls="--",
                    label=f"limit ±{HEADING_LIMIT:g} deg" if sgn > 0 else None,
                )
            ax_p.set_ylim(1e-14, 1e2)
            ax_p.set_ylabel("pos_error [m] (log)")
            ax_h.set_ylabel("psi - psi_d [deg]")
            ax_p.set_title(f"{name}, {label}: position error", fontsize=9.5)
            ax_h.set_title(f"{name}, {label}: heading error", fontsize=9.5)
            for ax in (ax_p, ax_h):
                steady_span(ax, stop_time)
                mark_curve_start(ax, paper)
                ax.grid(True, lw=0.4)
                ax.set_xlim(0, stop_time)
            row += 1
    axes[0, 0].legend(loc="center right", fontsize=8)
    axes[0, 1].legend(loc="lower right", fontsize=8)
    axes[-1, 0].set_xlabel(
        "time [s]  (dash-dot: within 0.5 m for good; dotted: the path starts to curve; shaded: steady window)",
        fontsize=8.5,
    )
    axes[-1, 1].set_xlabel("time [s]")
    fig.suptitle(
        "Beyond the paper: errors under disturbance, the paper's law and the compensated law\n"
        "(the heading limit is out of reach for any law: against the side force the vehicle crabs)",
        fontsize=12,
    )
    fig.tight_layout()
    save(fig, out, "compensated_errors.png")


def fig_observer(out, runs, stop_time):
    """The body-force estimates (tau_dis_*_hat) against the true
    disturbance over the run, constant (left) and varying (middle); right:
    the current the estimate infers though there is none (current_x_hat,
    current_y_hat), the sway estimate's error, and the steady numbers. The
    estimate of the compensated law's defaults splits the force between a
    body force and a current (docs/compensated.md section 9), which it
    tells apart only as the heading turns."""
    fig, axes = plt.subplots(3, 3, figsize=(15, 9.5), gridspec_kw=dict(width_ratios=[1.2, 1.2, 1.2]))
    units = (("surge X", "N"), ("sway Y", "N"), ("yaw N", "N m"))
    shape_style = {
        "circle": dict(color="tab:green", lw=1.5),
        "sinusoid": dict(color="tab:olive", lw=1.3, ls=(0, (4, 2))),
    }
    kind_style = {"disturbed": {}, "varying": dict(lw=1.0, alpha=0.75)}
    params = runs["circle_disturbed_compensated"].params
    for row, ((true, est), (axis, unit)) in enumerate(zip(ESTIMATES, units)):
        for col, (kind, _) in enumerate(DISTURBANCES):
            ax = axes[row, col]
            for shape, name in SHAPES:
                comp = runs[f"{shape}_{kind}_compensated"]
                ax.plot(comp.t, comp.d[est], label=f"estimate, {name}", **shape_style[shape])
            ref = runs[f"circle_{kind}_compensated"]
            ax.plot(ref.t, ref.d[true], **TRUE_DIS)
            ax.set_xlim(0, stop_time)
            ax.set_ylabel(f"{axis} [{unit}]")
            ax.grid(True, lw=0.4)
    # Right, top: the current the estimate infers; there is none.
    ax = axes[0, 2]
    for shape, name in SHAPES:
        for kind, label in (("disturbed", "constant"), ("varying", "varying")):
            comp = runs[f"{shape}_{kind}_compensated"]
            ax.plot(
                comp.t,
                np.hypot(comp.d["current_x_hat"], comp.d["current_y_hat"]),
                label=f"{name}, {label}",
                **dict(shape_style[shape], **kind_style[kind]),
            )
    ax.set_xlim(0, stop_time)
    ax.set_ylabel("|c_hat| [m/s]")
    ax.set_title("no current in these runs: the current the estimate infers", fontsize=10)
    ax.legend(loc="upper right", fontsize=7.5, ncol=2)
    ax.grid(True, lw=0.4)
    # Right, middle: the sway estimate's error, log scale.
    ax = axes[1, 2]
    for shape, name in SHAPES:
        for kind, label in (("disturbed", "constant"), ("varying", "varying")):
            comp = runs[f"{shape}_{kind}_compensated"]
            err = np.abs(comp.d["tau_dis_v_hat"] - comp.d["tau_dis_v"])
            ax.semilogy(
                comp.t, np.maximum(err, 1e-6), label=f"{name}, {label}", **dict(shape_style[shape], **kind_style[kind])
            )
    ax.set_ylim(1e-3, 20)
    ax.set_xlim(0, stop_time)
    ax.set_ylabel("|estimate - true|, sway [N] (log)")
    ax.set_title("sway: what the estimate puts down to a current instead", fontsize=10)
    ax.legend(loc="lower right", fontsize=7.5, ncol=2)
    ax.grid(True, which="both", lw=0.4, alpha=0.6)
    # Right, bottom: the steady numbers.
    ax = axes[2, 2]
    ax.axis("off")
    lines = [
        f"steady window {(1 - STEADY_FRACTION) * stop_time:g}-{stop_time:g} s: max |estimate - true|, max |c_hat|",
        "",
        f"{'':<20} {'X [N]':<9}{'Y [N]':<9}{'N [N m]':<9}{'|c_hat| [m/s]'}",
    ]
    for shape, name in SHAPES:
        for kind, label in (("disturbed", "constant"), ("varying", "varying")):
            run = runs[f"{shape}_{kind}_compensated"]
            m = metrics(run, stop_time)
            vals = [
                m["steady_dis_u_hat_error_max_N"],
                m["steady_dis_v_hat_error_max_N"],
                m["steady_dis_r_hat_error_max_Nm"],
            ]
            steady = run.t >= (1 - STEADY_FRACTION) * stop_time - 1e-9
            c_hat = (
                float(np.max(np.hypot(run.d["current_x_hat"], run.d["current_y_hat"])[steady]))
                if run.completed
                else None
            )
            lines.append(
                f"{name + ', ' + label + ':':<20} "
                + "  ".join("n/a" if v is None else f"{v:.1e}" for v in [*vals, c_hat])
            )
    lines += ["", f"L_obs = {params['L_obs']:g} 1/s, K_int = {params['K_int']:g} 1/s, K_cur = {params['K_cur']:g} 1/s"]
    ax.text(0.0, 0.95, "\n".join(lines), va="top", family="monospace", fontsize=8.5, transform=ax.transAxes)
    axes[0, 0].set_title("constant disturbance", fontsize=10)
    axes[0, 1].set_title(
        f"varying sway force ({SWAY_MEAN:g} N ± {SWAY_AMPLITUDE:g} N, period {SWAY_PERIOD:g} s)", fontsize=10
    )
    axes[0, 0].legend(loc="lower right", fontsize=8)
    for ax in (axes[2, 0], axes[2, 1], axes[1, 2]):
        ax.set_xlabel("time [s]")
    fig.suptitle(
        "Beyond the paper: the compensated law's estimates of the body force (tau_dis_*_hat) against the true "
        "disturbance,\nand of a current (current_x_hat, current_y_hat) where there is none",
        fontsize=12,
    )
    fig.tight_layout()
    save(fig, out, "compensated_observer.png")
