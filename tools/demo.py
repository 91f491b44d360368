"""Runs both paper scenarios, with and without the paper's disturbance,
through the packaged FMU with FMPy and prints steady errors and peak
controls; then shows how the printed gain set stops.

    .venv/bin/python tools/demo.py dist/AuvTracking.fmu
"""

import math
import sys

import numpy as np
from fmpy import simulate_fmu

RPM_PER_RAD_S = 30.0 / math.pi  # the FMU's thruster speeds are in rad/s
DISTURBANCE = {"tau_dis_u": 5.0, "tau_dis_v": 5.0, "tau_dis_r": 2.0}
CASES = [
    ("circle", {"scenario": 1}),
    ("circle + disturbance", {"scenario": 1, **DISTURBANCE}),
    ("sinusoid", {"scenario": 2}),
    ("sinusoid + disturbance", {"scenario": 2, **DISTURBANCE}),
]


def main(fmu):
    print(f"{'case':<24}{'pos_err [m]':>13}{'head_err [deg]':>16}{'|tau_u| [N]':>13}{'|tau_r| [N m]':>15}{'|n| [rpm]':>11}")
    for name, start in CASES:
        r = simulate_fmu(
            fmu,
            stop_time=500.0,
            output_interval=0.1,
            start_values=start,
            output=["pos_error", "heading_error", "tau_u", "tau_r", "n_p", "n_s"],
        )
        steady = r["time"] >= 300.0
        print(
            f"{name:<24}{np.max(r['pos_error'][steady]):>13.3e}"
            f"{np.degrees(np.max(np.abs(r['heading_error'][steady]))):>16.3f}"
            f"{np.max(np.abs(r['tau_u'])):>13.2f}{np.max(np.abs(r['tau_r'])):>15.3f}"
            f"{max(np.max(np.abs(r['n_p'])), np.max(np.abs(r['n_s']))) * RPM_PER_RAD_S:>11.0f}"
        )
    print("\nprinted gain set (K2 = 2) on the circle; the FMU stops with:")
    try:
        simulate_fmu(fmu, stop_time=500.0, output_interval=0.1, start_values={"K2": 2.0})
    except Exception as e:  # the message has been printed by FMPy's logger above
        print(f"  -> {e}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "dist/AuvTracking.fmu")
