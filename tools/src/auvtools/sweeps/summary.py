"""The summary of auvtools.sweeps (summary.md): the gain maps against the
analytic bound on K2, and the Monte Carlo quantiles per mode, disturbance
and law."""

import math

import numpy as np

from auvtools.sweeps.studies import D_R_MIN, DISTURBANCE_KINDS, MODES, REL_ERROR, STEADY_FROM, STOP_TIME

# Bins of the current's speed in the summary, m/s (the last one closed).
CURRENT_BINS = (0.0, 0.1, 0.2, 0.3)


def _nanq(x, q):
    x = np.asarray(x, dtype=float)
    x = x[~np.isnan(x)]
    return float(np.quantile(x, q)) if len(x) else float("nan")


def gains_summary(rows, info):
    def fmt(x):
        return "-" if x is None else f"{x:.3g}"

    lines = ["## Gain maps", ""]
    lines.append(
        f"Circle, backstepping law, {STOP_TIME:g} s, steady window {STEADY_FROM:g}-{STOP_TIME:g} s. "
        f"Analytic bound at v = r = 0, Delta = 1: K2 < {info.bound(1.0):.3f} 1/m at 1 m/s "
        f"(the FMU stops at D_r < {D_R_MIN}, i.e. K2 > {(1 - D_R_MIN) * info.bound(1.0):.3f}), {info.bound(2.0):.3f} at 2 m/s."
    )
    lines += [
        "",
        "Largest K2 of the grid that runs 500 s, and the smallest that stops, at each speed (C3 = "
        f"{info.start['C3']:g}; '-': none):",
        "",
        "| speed [m/s] | bound [1/m] | stop line [1/m] | no disturbance: runs to | stops from | paper's disturbance: runs to | stops from |",
        "|---|---|---|---|---|---|---|",
    ]
    by_map = {name: [r for r in rows if r["map"] == name] for name in ("K2xspeed_undisturbed", "K2xspeed", "K2xC3")}
    for u in sorted({r["speed_mps"] for r in by_map["K2xspeed"]}):
        cells = []
        for name in ("K2xspeed_undisturbed", "K2xspeed"):
            sub = [r for r in by_map[name] if r["speed_mps"] == u]
            ok = [r["K2"] for r in sub if r["completed"]]
            stop = [r["K2"] for r in sub if not r["completed"]]
            cells += [fmt(max(ok) if ok else None), fmt(min(stop) if stop else None)]
        lines.append(
            f"| {u:.3g} | {info.bound(u):.3f} | {(1 - D_R_MIN) * info.bound(u):.3f} | " + " | ".join(cells) + " |"
        )
    sub = [r for r in by_map["K2xC3"] if r["completed"]]
    if sub:
        best = min(sub, key=lambda r: r["steady_pos_error_max_m"])
        default = min(sub, key=lambda r: (abs(r["K2"] - 0.5), abs(math.log(r["C3"] / info.start["C3"]))))
        lines += [
            "",
            f"K2 x C3 at 1 m/s with the paper's disturbance: {len(by_map['K2xC3']) - len(sub)} of {len(by_map['K2xC3'])} "
            f"cells stop; steady position error from {best['steady_pos_error_max_m']:.3f} m (K2 = {best['K2']:.3g}, "
            f"C3 = {best['C3']:.3g}, heading {best['steady_heading_error_max_deg']:.2f} deg) to "
            f"{max(r['steady_pos_error_max_m'] for r in sub):.3f} m; the cell nearest the default gains "
            f"(K2 = {default['K2']:.3g}, C3 = {default['C3']:.3g}) has {default['steady_pos_error_max_m']:.3f} m.",
        ]
        for k2 in sorted({r["K2"] for r in by_map["K2xC3"]}):
            col = [r for r in by_map["K2xC3"] if r["K2"] == k2]
            stop = [r["C3"] for r in col if not r["completed"]]
            if stop:
                lines.append(
                    f"- K2 = {k2:.3g}: {len(stop)} of {len(col)} values of C3 stop, C3 = {min(stop):.3g} to {max(stop):.3g}"
                )
    return lines


def montecarlo_summary(rows, info):
    laws = sorted({r["law"] for r in rows}, key=["backstepping", "compensated"].index)
    lines = ["## Monte Carlo", ""]
    if "compensated" not in laws:
        lines.append(
            "The FMU offers no `compensated` controller (its model description lists "
            f"{', '.join(f'{k} = {v}' for k, v in info.laws.items())}): the paper's law runs alone."
        )
        lines.append("")
    draws = [r for r in rows if r["group"] == "draw"]
    n = len({r["draw"] for r in draws})
    top = max((r.get("current_speed_mps", 0.0) for r in draws), default=0.0)
    water = f"a current of up to {top:.3g} m/s (uniform speed and direction)" if top > 0 else "still water"
    lines.append(
        f"{n} draws (+-{REL_ERROR:.0%} on {len(info.table2)} Table II coefficients, {water}), each with every law "
        "in both modes; steady maxima over 300-500 s; quantiles over the draws that ran to 500 s."
    )
    lines.append("")
    lines.append(
        "| mode | disturbance | law | runs | stopped | pos. error median [m] | 90 % [m] | max [m] | heading 90 % [deg] | peak thruster 90 % [rpm] |"
    )
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for mode in MODES:
        for kind in DISTURBANCE_KINDS:
            for law in laws:
                sub = [
                    r
                    for r in rows
                    if r["group"] == "draw" and r["mode"] == mode and r["dis_kind"] == kind and r["law"] == law
                ]
                if not sub:
                    continue
                pos = [r["steady_pos_error_max_m"] for r in sub]
                head = [r["steady_heading_error_max_deg"] for r in sub]
                peak = [max(r["peak_n_p_rpm"], r["peak_n_s_rpm"]) for r in sub]
                lines.append(
                    f"| {mode} | {kind} | {law} | {len(sub)} | {sum(not r['completed'] for r in sub)} | "
                    f"{_nanq(pos, 0.5):.3g} | {_nanq(pos, 0.9):.3g} | {np.nanmax(pos) if not all(np.isnan(pos)) else float('nan'):.3g} | "
                    f"{_nanq(head, 0.9):.3g} | {_nanq(peak, 0.9):.0f} |"
                )
    if top > 0:
        lines += current_summary(draws, laws)
    nominal = [r for r in rows if r["group"] == "nominal"]
    lines.append("")
    for r in nominal:
        lines.append(
            f"- nominal coefficients, paper disturbance, {r['mode']}, {r['law']}: "
            f"{r['steady_pos_error_max_m']:.4g} m, {r['steady_heading_error_max_deg']:.3g} deg"
        )
    return lines


def current_summary(draws, laws):
    """The steady position error by the speed of the current, over every
    disturbance and both modes; the runs that stopped, with their current."""
    lines = [
        "",
        "By the current's speed (every disturbance, both modes):",
        "",
        "| current [m/s] | law | runs | stopped | pos. error median [m] | 90 % [m] | max [m] |",
        "|---|---|---|---|---|---|---|",
    ]
    edges = list(CURRENT_BINS[:-1]) + [max(CURRENT_BINS[-1], max(r["current_speed_mps"] for r in draws))]
    for k, (lo, hi) in enumerate(zip(edges[:-1], edges[1:])):
        last = k == len(edges) - 2
        for law in laws:
            sub = [
                r
                for r in draws
                if r["law"] == law
                and lo <= r["current_speed_mps"]
                and (r["current_speed_mps"] <= hi if last else r["current_speed_mps"] < hi)
            ]
            if not sub:
                continue
            pos = [r["steady_pos_error_max_m"] for r in sub]
            done = [x for x in pos if not math.isnan(x)]
            lines.append(
                f"| {lo:g}-{hi:g} | {law} | {len(sub)} | {sum(not r['completed'] for r in sub)} | "
                f"{_nanq(pos, 0.5):.3g} | {_nanq(pos, 0.9):.3g} | {max(done) if done else float('nan'):.3g} |"
            )
    stopped = [r for r in draws if not r["completed"]]
    if stopped:
        lines.append("")
    for r in stopped:
        lines.append(
            f"- run {r['run_id']} ({r['mode']}, {r['law']}, {r['dis_kind']} disturbance) stopped at "
            f"{r['stop_time_s']:.2f} s in a current of {r['current_speed_mps']:.3f} m/s towards "
            f"{math.degrees(r['current_direction_rad']):.0f} deg: {r['message'][:160]}"
        )
    return lines


POS_LIMIT = 0.5  # m, Table I's allowable error in linear displacements


def wilson(k, n, z=1.959963984540054):
    """The 95 % Wilson score interval of a rate of k in n, (low, high)."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


def failed(r):
    """A run fails when it stops or leaves Table I's 0.5 m in the steady window."""
    return not r["completed"] or not (r["steady_pos_error_max_m"] <= POS_LIMIT)


def robustness_summary(rows, info):
    laws = [law for law in ("backstepping", "compensated") if any(r["law"] == law for r in rows)]
    paths = list(dict.fromkeys(r["path"] for r in rows))
    n = len({r["draw"] for r in rows})
    top = max((r.get("current_speed_mps", 0.0) for r in rows), default=0.0)
    lines = [
        "## Robustness",
        "",
        f"{n} draws, each on {', '.join(paths)} with every law: the plant's own Table II coefficients "
        f"(+-{REL_ERROR:.0%}, the plant alone), one of the three disturbances, a current of up to {top:.3g} m/s "
        "in any direction, a start off the path (+-1 m across, +-10 deg of heading, at rest); steady maxima "
        f"over {STEADY_FROM:g}-{STOP_TIME:g} s. A run fails when it stops or its steady position error is above "
        f"Table I's {POS_LIMIT:g} m; the failure rate's interval is the 95 % Wilson interval.",
        "",
        "| path | law | runs | stopped | failure rate | 95 % interval | pos. error median [m] | 95 % [m] | max [m] |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for path in paths:
        for law in laws:
            sub = [r for r in rows if r["path"] == path and r["law"] == law]
            if not sub:
                continue
            k = sum(failed(r) for r in sub)
            lo, hi = wilson(k, len(sub))
            pos = [r["steady_pos_error_max_m"] for r in sub]
            top_pos = np.nanmax(pos) if not all(np.isnan(pos)) else float("nan")
            lines.append(
                f"| {path} | {law} | {len(sub)} | {sum(not r['completed'] for r in sub)} | "
                f"{k / len(sub):.1%} | {lo:.1%} - {hi:.1%} | {_nanq(pos, 0.5):.3g} | {_nanq(pos, 0.95):.3g} | "
                f"{top_pos:.3g} |"
            )
    return lines
