"""Session fixtures: the packaged FMU and the core's own reference runs.
Puts tools/ on the import path, for the fuzz harness's FMI bindings."""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = ROOT / "dist" / "AuvTracking.fmu"
sys.path.insert(0, str(ROOT / "tools"))


@pytest.fixture(scope="session")
def fmu_path():
    """dist/AuvTracking.fmu, built if missing."""
    if not FMU.exists():
        subprocess.run(["make", "-C", str(ROOT), "fmu"], check=True)
    return str(FMU)


@pytest.fixture(scope="session")
def core_reference(tmp_path_factory):
    """The core simulation of the paper cases, sampled every second, as
    structured arrays keyed by case name."""
    out = tmp_path_factory.mktemp("core")
    subprocess.run(
        ["cargo", "run", "-q", "--release", "-p", "auv-core", "--example", "reference_csv", "--", str(out)],
        check=True,
        cwd=ROOT,
    )
    return {p.stem: np.genfromtxt(p, delimiter=",", names=True) for p in out.glob("*.csv")}
