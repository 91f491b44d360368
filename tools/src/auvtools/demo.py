"""Runs both paper scenarios, with and without the paper's disturbance,
through the packaged FMU with FMPy, with the paper's law and with the
compensated law (docs/compensated.md) side by side, and prints steady
errors and peak controls; then shows how the printed gain set stops.

    .venv/bin/python -m auvtools.demo dist/AuvTracking.fmu
"""

import argparse
import sys

import numpy as np
from fmpy import read_model_description

from auvtools.fmi.cases import PAPER_CASES, PAPER_LABELS
from auvtools.fmi.session import display_unit, selectors, simulate

STOP = 500.0  # s
STEADY_FROM = 300.0  # s: the steady window is [300, 500] s
LAWS = ("backstepping", "compensated")  # the paper's law, and the one beyond the paper
OUTPUTS = ["pos_error", "heading_error", "tau_u", "tau_r", "n_p", "n_s"]
# (heading, unit, format of one value) of each measure.
COLUMNS = [
    ("steady pos. error", "m", "{:.2e}"),
    ("steady heading error", "deg", "{:.3f}"),
    ("peak |tau_u|", "N", "{:.2f}"),
    ("peak |tau_r|", "N m", "{:.3f}"),
    ("peak |n|", "rpm", "{:.0f}"),
]
CASE_WIDTH, VALUE_WIDTH = 24, 12


def measures(res, rpm_per_speed_unit):
    """The values of COLUMNS for one run."""
    steady = res["time"] >= STEADY_FROM
    n = np.maximum(np.abs(res["n_p"]), np.abs(res["n_s"]))
    return [
        np.max(res["pos_error"][steady]),
        np.degrees(np.max(np.abs(res["heading_error"][steady]))),
        np.max(np.abs(res["tau_u"])),
        np.max(np.abs(res["tau_r"])),
        np.max(n) * rpm_per_speed_unit,
    ]


def widths():
    """Width of each measure's pair of columns: two values, or its heading."""
    return [max(2 * VALUE_WIDTH, len(f"{name} [{unit}]") + 2) for name, unit, _ in COLUMNS]


def header():
    """Two lines: each measure over its pair of columns, then the laws."""
    first = " " * CASE_WIDTH + "".join(f"{f'{name} [{unit}]':>{w}}" for (name, unit, _), w in zip(COLUMNS, widths()))
    second = f"{'case':<{CASE_WIDTH}}" + "".join(
        f"{'paper':>{w - VALUE_WIDTH}}{'compensated':>{VALUE_WIDTH}}" for w in widths()
    )
    return first + "\n" + second


def main(fmu):
    md = read_model_description(fmu)
    unit, rpm_per_speed_unit = display_unit(md, "n_p")
    assert unit == "rpm", unit
    values = {law: selectors(fmu).value("controller", law) for law in LAWS}
    print(
        f"the paper's law (controller = {values['backstepping']}) beside the compensated law "
        f"(controller = {values['compensated']}); {STOP:g} s, steady window {STEADY_FROM:g}-{STOP:g} s"
    )
    print(header())
    for case, start in PAPER_CASES.items():
        row = {}
        for law in LAWS:
            res = simulate(
                fmu, stop_time=STOP, output_interval=0.1, start_values={**start, "controller": law}, output=OUTPUTS
            )
            row[law] = measures(res, rpm_per_speed_unit)
        cells = "".join(
            f"{fmt.format(row[LAWS[0]][j]):>{w - VALUE_WIDTH}}{fmt.format(row[LAWS[1]][j]):>{VALUE_WIDTH}}"
            for j, ((_, _, fmt), w) in enumerate(zip(COLUMNS, widths()))
        )
        print(f"{PAPER_LABELS[case]:<{CASE_WIDTH}}{cells}")
    print("\nprinted gain set (K2 = 2) on the circle; the FMU stops with:")
    try:
        simulate(fmu, stop_time=STOP, output_interval=0.1, start_values={"K2": 2.0})
    except Exception as e:  # the message has been printed by FMPy's logger above
        print(f"  -> {e}")


def cli(argv=None):
    """The command line: the FMU's path, default dist/AuvTracking.fmu."""
    p = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__.split("\n\n", 1)[1],
    )
    p.add_argument("fmu", nargs="?", default="dist/AuvTracking.fmu", help="the FMU (default: dist/AuvTracking.fmu)")
    main(p.parse_args(argv).fmu)
    return 0


if __name__ == "__main__":
    sys.exit(cli())
