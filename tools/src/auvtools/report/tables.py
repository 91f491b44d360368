"""The report's tables: results.csv (every measure of every case) and
results.md (the table docs/reproduction.md quotes, and the two laws side
by side)."""

import csv

from auvtools.fmi.cases import PAPER_DISTURBANCE
from auvtools.report.runs import (
    BEYOND,
    CASES,
    HEADING_LIMIT,
    POS_LIMIT,
    STEADY_FRACTION,
    SWAY_AMPLITUDE,
    SWAY_MEAN,
    SWAY_PERIOD,
    metrics,
    rated_rpm,
)

CSV_COLUMNS = [
    "case",
    "group",
    "scenario",
    "controller",
    "K2",
    "tau_dis_u",
    "tau_dis_v",
    "tau_dis_r",
    "tau_dis_v_amplitude",
    "tau_dis_v_period_s",
    "stop_time_s",
    "completed",
    "end_time_s",
    "steady_from_s",
    "steady_to_s",
    "steady_pos_error_max_m",
    "steady_heading_error_max_deg",
    "steady_x_e_max_m",
    "steady_y_e_max_m",
    "steady_psi_e_max_deg",
    "peak_pos_error_m",
    "peak_heading_error_deg",
    "min_D_r",
    "peak_tau_u_N",
    "peak_tau_r_Nm",
    "peak_n_p_rpm",
    "peak_n_s_rpm",
    "peak_rpm",
    "rated_rpm",
    "time_over_rating_s",
    "peak_thrust_N",
    "steady_thrust_max_N",
    "rated_thrust_N",
    "steady_dis_u_hat_error_max_N",
    "steady_dis_v_hat_error_max_N",
    "steady_dis_r_hat_error_max_Nm",
    "t_enter_pos_s",
    "t_enter_heading_s",
    "t_enter_limits_s",
    "message",
]


def csv_value(key, v):
    if v is None:
        return "never" if key.startswith("t_enter") else "n/a"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return f"{v:.12g}"
    return str(v)


def md_number(v):
    if v is None:
        return "n/a"
    if v == 0:
        return "0"
    if abs(v) < 1e-3:
        return f"{v:.1e}"
    if abs(v) >= 100:
        return f"{v:.0f}"
    return f"{v:.3g}"


def md_time(m, key):
    v = m[key]
    if v is None:
        return "never"
    return f"{v:.2f}"


def md_run(m, stop_time):
    if m["completed"]:
        return f"to {stop_time:g} s"
    return f"**stopped at {m['end_time_s']:.2f} s**"


MD_HEADER = (
    "| Case | Run | Steady pos. error [m] | Steady heading error [deg] | Peak tau_u [N] "
    "| Peak tau_r [N m] | Peak thruster [rpm] | Peak thrust [N] | Time over 2.9 kgf [s] "
    "| Within 0.5 m from [s] | Within 2 deg from [s] | Within both from [s] |"
)


def results_table(rows, stop_time):
    lines = [MD_HEADER, "|" + "---|" * MD_HEADER.count(" | ") + "---|"]
    group = None
    for label, grp, m in rows:
        if grp != group:
            group = grp
            lines.append(f"| *{grp}* |" + " |" * MD_HEADER.count(" | "))
        lines.append(
            "| "
            + " | ".join(
                [
                    label,
                    md_run(m, stop_time),
                    md_number(m["steady_pos_error_max_m"]),
                    md_number(m["steady_heading_error_max_deg"]),
                    md_number(m["peak_tau_u_N"]),
                    md_number(m["peak_tau_r_Nm"]),
                    md_number(m["peak_rpm"]),
                    md_number(m["peak_thrust_N"]),
                    md_number(m["time_over_rating_s"]),
                    md_time(m, "t_enter_pos_s"),
                    md_time(m, "t_enter_heading_s"),
                    md_time(m, "t_enter_limits_s"),
                ]
            )
            + " |"
        )
    return "\n".join(lines)


LAWS_HEADER = (
    "| Case | Law | Run | Steady pos. error [m] | Within 0.5 m from [s] | Steady heading error [deg] "
    "| Peak thrust [N] | Steady thrust [N] | Time over 2.9 kgf [s] | Steady sway estimate error [N] |"
)


def laws_table(rows, stop_time):
    """Beyond the paper: the disturbed cases, the paper's law beside the
    compensated one; thrust of one thruster against the 2.9 kgf rating."""
    lines = [LAWS_HEADER, "|" + "---|" * (LAWS_HEADER.count(" | ") + 1)]
    for _name, label, m in rows:
        case, law = label.rsplit(", ", 1)
        lines.append(
            "| "
            + " | ".join(
                [
                    case,
                    law,
                    md_run(m, stop_time),
                    md_number(m["steady_pos_error_max_m"]),
                    md_time(m, "t_enter_pos_s"),
                    md_number(m["steady_heading_error_max_deg"]),
                    md_number(m["peak_thrust_N"]),
                    md_number(m["steady_thrust_max_N"]),
                    md_number(m["time_over_rating_s"]),
                    md_number(m["steady_dis_v_hat_error_max_N"]),
                ]
            )
            + " |"
        )
    return "\n".join(lines)


def group_title(group, runs):
    """A group as the tables name it: the group beyond the paper with the
    compensated law's value of `controller`, as the FMU reports it."""
    if group != BEYOND:
        return group
    return f"{BEYOND} (controller = {runs['circle_disturbed_compensated'].params['controller']})"


def write_tables(out, runs, stop_time, interval):
    """results.csv and results.md in the directory `out`."""
    rows, beyond = [], []
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(CSV_COLUMNS)
        for name, label, group, start in CASES:
            run = runs[name]
            m = metrics(run, stop_time)
            rows.append((label, group_title(group, runs), m))
            if group == BEYOND:
                beyond.append((name, label, m))
            rec = {
                "case": name,
                "group": group_title(group, runs),
                "scenario": run.params["scenario"],
                "controller": run.params["controller"],
                "K2": run.params["K2"],
                **{k: float(start.get(k, 0.0)) for k in PAPER_DISTURBANCE},
                "tau_dis_v_amplitude": SWAY_AMPLITUDE if run.params["varying"] else 0.0,
                "tau_dis_v_period_s": SWAY_PERIOD if run.params["varying"] else None,
                "stop_time_s": float(stop_time),
                "message": run.message,
                **m,
            }
            w.writerow([csv_value(k, rec[k]) for k in CSV_COLUMNS])
    rated = rated_rpm(runs["circle"])
    beyond_title = group_title(BEYOND, runs)
    stops = [(label, runs[name]) for name, label, _, _ in CASES if not runs[name].completed]
    text = [
        "# Results",
        "",
        f"Simulated through the FMU to T = {stop_time:g} s, communication step {interval:g} s, "
        f"default parameters except the case's start values. Steady window: "
        f"{(1 - STEADY_FRACTION) * stop_time:g}-{stop_time:g} s (the last 40 % of the run).",
        "",
        "<!-- results:begin -->",
        results_table(rows, stop_time),
        "<!-- results:end -->",
        "",
        "- Steady errors: maxima of `pos_error` and |psi - psi_d| (`heading_error`) over the steady window.",
        "- Peaks: over the whole run (up to the stop, for a run the FMU stopped); thruster: the larger of |n_p|, |n_s|.",
        f"- Time over 2.9 kgf: total time during which a thruster turns faster than {rated:.0f} rpm, "
        "the speed at which the FMU's thruster model (`k_thrust`) gives `max_thrust`.",
        "- Within ... from: the first sample time after which the error stays within the limit "
        f"(`pos_error` <= {POS_LIMIT} m, |`heading_error`| <= {HEADING_LIMIT:g} deg, JUBILEE's "
        'allowable errors, Table I) up to the end of the run; "never" if it is outside at the end '
        "or the run stopped.",
        f"- Peak thrust: T = k_thrust n^2 of the faster thruster at its peak; the rating is "
        f"{runs['circle'].params['max_thrust']:.2f} N (2.9 kgf).",
        "- The disturbance is the paper's: 5 N in surge, 5 N in sway, 2 N m in yaw, constant, body frame.",
        f'- {beyond_title[0].upper() + beyond_title[1:]}, docs/compensated.md: not in the paper. "varying": the sway '
        f"force is {SWAY_MEAN:g} N +- {SWAY_AMPLITUDE:g} N, a sinusoid of period {SWAY_PERIOD:g} s "
        "(the input `tau_dis_v`, set before every step); surge and yaw as in the paper. The rows of the paper's "
        "law under the constant disturbance repeat those of the paper cases.",
    ]
    text += [
        "",
        "## Beyond the paper: the paper's law and the compensated law under disturbance",
        "",
        "<!-- compensated:begin -->",
        laws_table(beyond, stop_time),
        "<!-- compensated:end -->",
        "",
        f"- Thrust: of the faster thruster, T = k_thrust n^2; peak over the run, steady: the maximum over "
        f"the steady window; the rating is {runs['circle'].params['max_thrust']:.2f} N (2.9 kgf).",
        "- Steady sway estimate error: max |tau_dis_v - tau_dis_v_hat| over the steady window "
        "(the compensated law's observer; n/a for the paper's law, which has none).",
    ]
    if stops:
        text += ["", "The FMU stopped these runs (`fmi2DoStep` returned `fmi2Error`) with the messages:", ""]
        for label, run in stops:
            text.append(f"- {label}: {run.message}")
    (out / "results.md").write_text("\n".join(text) + "\n")
