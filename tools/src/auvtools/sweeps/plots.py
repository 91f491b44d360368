"""Figures of auvtools.sweeps: the gain maps with the margin-stop region and
the analytic bound on K2, and the Monte Carlo distributions of the steady
errors for each law."""

import math

import matplotlib
import numpy as np
from matplotlib.colors import LogNorm, Normalize
from matplotlib.patches import Patch, Rectangle
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 -- pyplot only once the backend is chosen

DPI = 100
D_R_MIN = 0.1
LAW_STYLE = {
    "backstepping": dict(color="tab:red", label="paper's law (backstepping)"),
    "compensated": dict(color="tab:blue", label="compensated law"),
}
KIND_TITLE = {
    "paper": "paper's disturbance (5 N, 5 N, 2 N m)",
    "constant": "random constant disturbance",
    "slow": "random slowly varying disturbance",
}
MODES_SHOWN = ("shared", "plant")
MODE_TITLE = {
    "shared": "coefficients shared by plant and controller",
    "plant": "damping errors in the plant only",
}


def _edges(values, log):
    v = np.asarray(values, dtype=float)
    if len(v) == 1:
        return np.array([v[0] * 0.9, v[0] * 1.1])
    if log:
        lv = np.log(v)
        mid = (lv[1:] + lv[:-1]) / 2
        return np.exp(np.concatenate([[2 * lv[0] - mid[0]], mid, [2 * lv[-1] - mid[-1]]]))
    mid = (v[1:] + v[:-1]) / 2
    return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])


def _grid(rows, ykey, value):
    xs = sorted({r["K2"] for r in rows})
    ys = sorted({r[ykey] for r in rows})
    z = np.full((len(ys), len(xs)), np.nan)
    stopped = np.zeros_like(z, dtype=bool)
    for r in rows:
        i, j = ys.index(r[ykey]), xs.index(r["K2"])
        stopped[i, j] = not r["completed"]
        if r["completed"]:
            z[i, j] = value(r)
    return np.array(xs), np.array(ys), z, stopped


def _hatch_stops(ax, xe, ye, stopped):
    for i, j in zip(*np.nonzero(stopped)):
        ax.add_patch(
            Rectangle(
                (xe[j], ye[i]),
                xe[j + 1] - xe[j],
                ye[i + 1] - ye[i],
                facecolor="0.82",
                edgecolor="0.45",
                hatch="xx",
                lw=0.0,
            )
        )


def _bound_curves(ax, info, speeds, vertical_at=None):
    if vertical_at is not None:
        b = float(info.bound(vertical_at))
        ax.axvline(b, color="black", lw=1.8, label=f"D_r = 0: K2 = {b:.2f} (Delta = 1)")
        ax.axvline(
            (1 - D_R_MIN) * b,
            color="black",
            lw=1.4,
            ls="--",
            label=f"FMU stop, D_r = {D_R_MIN}: K2 = {(1 - D_R_MIN) * b:.2f}",
        )
        return
    u = np.linspace(min(speeds) * 0.8, max(speeds) * 1.05, 200)
    b = info.bound(u)
    ax.plot(b, u, color="black", lw=1.8, label="D_r = 0: K2 = beta/(alpha u_d - gamma)")
    ax.plot((1 - D_R_MIN) * b, u, color="black", lw=1.4, ls="--", label=f"FMU stop line, D_r = {D_R_MIN}")


def _marks(ax, y_default):
    ax.plot([0.5], [y_default], marker="*", ms=13, color="white", mec="black", ls="none", label="default K2 = 0.5")
    ax.plot([2.0], [y_default], marker="^", ms=9, color="white", mec="black", ls="none", label="printed K2 = 2")


def _colorbar(fig, pc, ax, label):
    cb = fig.colorbar(pc, ax=ax, label=label)
    if isinstance(pc.norm, LogNorm):
        cb.ax.yaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
        cb.ax.yaxis.set_minor_formatter(FuncFormatter(lambda x, _: f"{x:g}" if f"{x:g}"[0] in "2345" else ""))


def _legend_below(ax, *extra):
    """The legend under the axes, where it hides no cell."""
    h, lab = ax.get_legend_handles_labels()
    ax.legend(
        h + list(extra),
        lab + [e.get_label() for e in extra],
        loc="upper center",
        bbox_to_anchor=(0.5, -0.11),
        ncol=2,
        fontsize=8,
        frameon=False,
    )


def gain_maps(rows, info, out):
    """gain_map.png: three panels; returns the file names written."""
    maps = {name: [r for r in rows if r["map"] == name] for name in ("K2xC3", "K2xspeed", "K2xspeed_undisturbed")}
    fig, axes = plt.subplots(1, 3, figsize=(19.5, 7.6), constrained_layout=True)
    disturbed_err = [r["steady_pos_error_max_m"] for n in ("K2xC3", "K2xspeed") for r in maps[n] if r["completed"]]
    norm = LogNorm(vmin=min(disturbed_err), vmax=max(disturbed_err)) if disturbed_err else LogNorm(0.1, 10)
    stop_patch = Patch(facecolor="0.82", edgecolor="0.45", hatch="xx", label="stopped by the FMU (D_r < 0.1)")

    # K2 x C3 at 1 m/s, disturbed
    ax = axes[0]
    xs, ys, z, stopped = _grid(maps["K2xC3"], "C3", lambda r: r["steady_pos_error_max_m"])
    xe, ye = _edges(xs, False), _edges(ys, True)
    pc = ax.pcolormesh(xe, ye, np.ma.masked_invalid(z), norm=norm, cmap="viridis")
    _hatch_stops(ax, xe, ye, stopped)
    ax.set_yscale("log")
    _bound_curves(ax, info, None, vertical_at=1.0)
    ax.plot(
        [0.5],
        [info.start["C3"]],
        marker="*",
        ms=13,
        color="white",
        mec="black",
        ls="none",
        label="default (K2 0.5, C3 1.5)",
    )
    ax.plot(
        [2.0],
        [info.start["C3"]],
        marker="^",
        ms=9,
        color="white",
        mec="black",
        ls="none",
        label="printed (K2 2, C3 1.5)",
    )
    ax.set(xlabel="K2 [1/m]", ylabel="C3 [1/s]", title="steady position error at 1 m/s, paper's disturbance")
    _colorbar(fig, pc, ax, "max pos_error over 300-500 s [m]")
    _legend_below(ax, stop_patch)

    # K2 x speed, disturbed and undisturbed
    for ax, name in zip(axes[1:], ("K2xspeed", "K2xspeed_undisturbed")):
        sub = maps[name]
        undisturbed = name.endswith("undisturbed")
        value = (lambda r: r["min_D_r"]) if undisturbed else (lambda r: r["steady_pos_error_max_m"])
        xs, ys, z, stopped = _grid(sub, "speed_mps", value)
        xe, ye = _edges(xs, False), _edges(ys, False)
        if undisturbed:
            pc = ax.pcolormesh(xe, ye, np.ma.masked_invalid(z), norm=Normalize(0.0, 1.0), cmap="magma")
            worst = max((r["steady_pos_error_max_m"] for r in sub if r["completed"]), default=float("nan"))
            title = f"no disturbance: smallest D_r over the run\n(steady position error <= {worst:.1e} m where it runs)"
            cb_label = "min D_r over the run"
        else:
            pc = ax.pcolormesh(xe, ye, np.ma.masked_invalid(z), norm=norm, cmap="viridis")
            title = f"steady position error, paper's disturbance, C3 = {info.start['C3']:g}"
            cb_label = "max pos_error over 300-500 s [m]"
        _hatch_stops(ax, xe, ye, stopped)
        _bound_curves(ax, info, ys)
        _marks(ax, 1.0)
        ax.set_xlim(xe[0], xe[-1])
        ax.set_ylim(ye[0], ye[-1])
        ax.set(xlabel="K2 [1/m]", ylabel="speed after the acceleration phase u_d [m/s]", title=title)
        _colorbar(fig, pc, ax, cb_label)
        _legend_below(ax, stop_patch)
    axes[0].set_xlim(_edges(sorted({r["K2"] for r in maps["K2xC3"]}), False)[[0, -1]])
    fig.suptitle(
        "Where the margin D_r stays positive: circle of 25 m radius, backstepping law, 500 s runs; "
        "bound from Table II at v = r = 0 (docs/paper-notes.md section 3)"
    )
    fig.savefig(out / "gain_map.png", dpi=DPI)
    plt.close(fig)
    return ["gain_map.png"]


def spearman(x, y):
    """Rank correlation of x and y (no ties expected in continuous draws)."""
    rx = np.argsort(np.argsort(x)).astype(float)
    ry = np.argsort(np.argsort(y)).astype(float)
    rx -= rx.mean()
    ry -= ry.mean()
    d = math.sqrt(float(np.sum(rx * rx) * np.sum(ry * ry)))
    return float(np.sum(rx * ry) / d) if d else float("nan")


def sensitivity(rows, info, mode, law, kind="paper"):
    """Spearman rank correlation of the steady position error with each
    coefficient's relative error, over the draws with the paper's
    disturbance (where only the coefficients vary)."""
    sub = [
        r
        for r in rows
        if r["group"] == "draw" and r["mode"] == mode and r["law"] == law and r["dis_kind"] == kind and r["completed"]
    ]
    if len(sub) < 3:
        return {}
    y = np.array([r["steady_pos_error_max_m"] for r in sub])
    out = {}
    for n in info.table2:
        x = np.array([r[f"err_{n}"] for r in sub])
        if np.all(x == 0):
            continue
        out[n] = spearman(x, y)
    return out


def _cdf(ax, values, n_total, **style):
    v = np.sort(np.asarray([x for x in values if not math.isnan(x)], dtype=float))
    if len(v) == 0:
        return
    y = np.arange(1, len(v) + 1) / n_total
    ax.step(np.concatenate([[v[0]], v]), np.concatenate([[0.0], y]), where="post", lw=1.8, **style)


def montecarlo_figures(rows, info, out):
    laws = [law for law in ("backstepping", "compensated") if any(r["law"] == law for r in rows)]
    note = "" if "compensated" in laws else "  (this FMU offers no compensated law: the paper's law alone)"
    draws = [r for r in rows if r["group"] == "draw"]
    nominal = {(r["mode"], r["law"]): r for r in rows if r["group"] == "nominal"}
    top = max((r.get("current_speed_mps", 0.0) for r in draws), default=0.0)
    water = f", a current of up to {top:.2g} m/s" if top > 0 else ""
    written = []
    for key, fname, xlabel, title, limit in [
        (
            "steady_pos_error_max_m",
            "montecarlo_pos_error.png",
            "max pos_error over 300-500 s [m]",
            "steady position error",
            0.5,
        ),
        (
            "steady_heading_error_max_deg",
            "montecarlo_heading_error.png",
            "max |psi - psi_d| over 300-500 s [deg]",
            "steady heading error",
            2.0,
        ),
    ]:
        fig, axes = plt.subplots(2, 3, figsize=(17, 8.6), constrained_layout=True, sharey=True)
        for i, mode in enumerate(("shared", "plant")):
            for j, kind in enumerate(("paper", "constant", "slow")):
                ax = axes[i, j]
                values = []
                for law in laws:
                    sub = [r for r in draws if r["mode"] == mode and r["dis_kind"] == kind and r["law"] == law]
                    if not sub:
                        continue
                    stopped = sum(not r["completed"] for r in sub)
                    style = dict(LAW_STYLE[law])
                    style["label"] += f" ({len(sub)} runs" + (f", {stopped} stopped)" if stopped else ")")
                    _cdf(ax, [r[key] for r in sub], len(sub), **style)
                    values += [r[key] for r in sub if r["completed"]]
                    if kind == "paper" and (mode, law) in nominal and nominal[(mode, law)]["completed"]:
                        ax.axvline(
                            nominal[(mode, law)][key],
                            color=LAW_STYLE[law]["color"],
                            lw=1.0,
                            ls=":",
                            label="nominal coefficients",
                        )
                ax.axvline(limit, color="0.3", lw=1.2, ls="--", label=f"Table I limit, {limit:g}")
                values = [v for v in values if v > 0] + [limit]
                if max(values) / min(values) > 4:  # log scale only where the values span a wide range
                    ax.set_xscale("log")
                    ax.xaxis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))
                    ax.xaxis.set_major_formatter(FuncFormatter(lambda x, _: f"{x:g}"))
                    ax.xaxis.set_minor_formatter(NullFormatter())
                ax.grid(True, which="both", alpha=0.3)
                ax.set_title(f"{KIND_TITLE[kind]}\n{MODE_TITLE[mode]}", fontsize=10)
                if i == 1:
                    ax.set_xlabel(xlabel)
                if j == 0:
                    ax.set_ylabel("fraction of runs")
                ax.legend(fontsize=8, loc="upper left")
        fig.suptitle(f"Monte Carlo, {title}: +-20 % errors on Table II's coefficients{water}, circle, 500 s{note}")
        fig.savefig(out / fname, dpi=DPI)
        plt.close(fig)
        written.append(fname)

    # Which coefficients matter: rank correlation under the paper's disturbance.
    fig, axes = plt.subplots(1, 2, figsize=(15, 5.2), constrained_layout=True, sharey=True)
    for ax, mode in zip(axes, ("shared", "plant")):
        names = info.table2 if mode == "shared" else info.damping
        width = 0.8 / max(1, len(laws))
        for k, law in enumerate(laws):
            sens = sensitivity(rows, info, mode, law)
            vals = [sens.get(n, 0.0) for n in names]
            x = np.arange(len(names)) + (k - (len(laws) - 1) / 2) * width
            ax.bar(x, vals, width=width, color=LAW_STYLE[law]["color"], label=LAW_STYLE[law]["label"])
        ax.set_xticks(np.arange(len(names)), names, rotation=60, fontsize=9)
        ax.axhline(0, color="black", lw=0.8)
        ax.set_ylim(-1, 1)
        ax.grid(True, axis="y", alpha=0.3)
        ax.set_title(MODE_TITLE[mode], fontsize=10)
        ax.set_ylabel("Spearman correlation with the steady position error")
        ax.legend(fontsize=8)
    fig.suptitle("Sensitivity to each coefficient's error (draws with the paper's disturbance)" + note)
    fig.savefig(out / "montecarlo_sensitivity.png", dpi=DPI)
    plt.close(fig)
    written.append("montecarlo_sensitivity.png")
    if any(r.get("current_speed_mps", 0.0) > 0 for r in draws):
        written.append(current_figure(draws, laws, out, note))
    return written


KIND_MARKER = {"paper": "o", "constant": "s", "slow": "^"}


def current_figure(draws, laws, out, note=""):
    """montecarlo_current.png: the steady position error of each draw
    against its current's speed, one panel per mode; a run that stopped is
    an x at the top."""
    fig, axes = plt.subplots(1, 2, figsize=(15, 5.8), constrained_layout=True, sharey=True)
    top = 200.0  # m: where the stopped runs are drawn
    for ax, mode in zip(axes, MODES_SHOWN):
        for law in laws:
            color = LAW_STYLE[law]["color"]
            for kind in KIND_TITLE:
                sub = [r for r in draws if r["mode"] == mode and r["law"] == law and r["dis_kind"] == kind]
                done = [r for r in sub if r["completed"]]
                ax.semilogy(
                    [r["current_speed_mps"] for r in done],
                    [max(r["steady_pos_error_max_m"], 1e-6) for r in done],
                    KIND_MARKER[kind],
                    color=color,
                    ms=5,
                    alpha=0.75,
                    mfc="none" if kind != "paper" else color,
                    label=f"{LAW_STYLE[law]['label']}, {KIND_TITLE[kind]}",
                )
                stopped = [r for r in sub if not r["completed"]]
                if stopped:
                    ax.plot(
                        [r["current_speed_mps"] for r in stopped],
                        [top] * len(stopped),
                        "x",
                        color=color,
                        ms=9,
                        mew=2,
                        label=f"{LAW_STYLE[law]['label']}: stopped ({len(stopped)})",
                    )
        ax.axhline(0.5, color="0.3", lw=1.2, ls="--", label="Table I limit, 0.5 m")
        ax.set_ylim(1e-4, 2 * top)
        ax.set_xlabel("speed of the current [m/s] (direction uniform in 0-360 deg)")
        ax.set_title(MODE_TITLE[mode], fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("max pos_error over 300-500 s [m] (log)")
    axes[1].legend(fontsize=7.5, loc="center right")
    fig.suptitle(
        "Monte Carlo: the steady position error against the speed of the earth-fixed current, "
        "+-20 % errors on Table II's coefficients, circle, 500 s" + note
    )
    fig.savefig(out / "montecarlo_current.png", dpi=DPI)
    plt.close(fig)
    return "montecarlo_current.png"


def robustness_figure(rows, out):
    """The distribution of the steady position error over the draws, one
    panel a path, a curve a law (stopped runs count as above every value)."""
    paths = list(dict.fromkeys(r["path"] for r in rows))
    laws = [law for law in ("backstepping", "compensated") if any(r["law"] == law for r in rows)]
    fig, axes = plt.subplots(1, len(paths), figsize=(5.6 * len(paths), 4.6), constrained_layout=True, sharey=True)
    axes = np.atleast_1d(axes)
    colors = {"backstepping": "tab:red", "compensated": "tab:green"}
    for ax, path in zip(axes, paths):
        for law in laws:
            sub = [r for r in rows if r["path"] == path and r["law"] == law]
            _cdf(ax, [r["steady_pos_error_max_m"] for r in sub], len(sub), color=colors[law], label=law)
        ax.axvline(0.5, color="0.3", ls="--", lw=1)
        ax.set_xscale("log")
        ax.set_title(path)
        ax.set_xlabel("max pos_error over 300-500 s [m]")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("share of the draws")
    axes[0].legend(loc="lower right")
    fig.suptitle("Robustness: plant +-20 %, disturbance, current, start off the path (dashed: Table I's 0.5 m)")
    fig.savefig(out / "robustness_pos_error.png", dpi=DPI)
    plt.close(fig)
    return ["robustness_pos_error.png"]
