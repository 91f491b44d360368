"""The JUBILEE AUV's tracking simulation: one run, or batches of runs on all
cores, with the FMU's vocabulary (docs/python.md)."""

from typing import Callable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Scalar = Union[float, int, bool, str]
Spec = Union[Scalar, Sequence[Scalar], npt.NDArray[np.generic]]

def simulate(
    stop_time: float = 500.0, output_interval: float = 0.1, **start_values: Scalar
) -> dict[str, npt.NDArray[np.float64]]:
    """One run as the FMU's co-simulation with communication step
    `output_interval` (s) gives it, bit for bit: "time" (s) and every output
    by the FMU's name. RuntimeError when the run stops, ValueError for a
    refused start value."""

def run_batch(
    specs: Mapping[str, Spec],
    stop_time: float = 500.0,
    steady_window: Tuple[float, float] = (300.0, 500.0),
    threads: Optional[int] = None,
    progress: Optional[Callable[[int, int], object]] = None,
) -> dict[str, Union[npt.NDArray[np.generic], list[str]]]:
    """Runs one run per index of the per-run specs (scalars apply to all)
    on `threads` cores and returns their metrics: completed (bool),
    stop_time (s), stop_reason (completed, margin, error),
    steady_pos_error_max (m), steady_heading_error_max (deg),
    peak_pos_error (m), peak_thrust (N), peak_shaft_speed (rpm),
    time_over_rating (s), min_D_r, final_leg, message (list of str)."""

def variables() -> list[dict[str, object]]:
    """Every variable: name, causality, type, unit, start, min, max,
    description; the FMU's, then the plant-only plant_<name>."""
