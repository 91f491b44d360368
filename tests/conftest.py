"""Session fixtures: the packaged FMU and the core's own reference runs."""

import pathlib
import subprocess

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU = ROOT / "dist" / "AuvTracking.fmu"
MISSION = ROOT / "dist" / "AuvMission.fmu"
FMU3 = ROOT / "dist" / "AuvTracking-fmi3.fmu"


@pytest.fixture(scope="session")
def fmu_path():
    """dist/AuvTracking.fmu, built if missing."""
    if not FMU.exists():
        subprocess.run(["make", "-C", str(ROOT), "fmu"], check=True)
    return str(FMU)


@pytest.fixture(scope="session")
def fmu3_path(fmu_path):
    """dist/AuvTracking-fmi3.fmu, which `make fmu` writes with the FMI 2.0
    FMU (docs/fmi3.md)."""
    assert FMU3.exists(), f"{FMU3} is missing: run `make fmu`"
    return str(FMU3)


@pytest.fixture(scope="session")
def mission_path(fmu_path):
    """dist/AuvMission.fmu, the mission FMU, which `make fmu` builds with
    the vehicle's."""
    assert MISSION.exists(), f"{MISSION} is missing: run `make fmu`"
    return str(MISSION)


@pytest.fixture(scope="session")
def start_x(fmu_path):
    """x (m) at t = 0 with start_on_reference = true and the default
    parameters: the transformed point on the reference, x = -eps = -m23 / m22
    (eq. 10) with m23 = m xg - Y_rdot and m22 = m - Y_vdot (eq. 2), from the
    model description's start values (1.04 / 73.84 = 1/71 m)."""
    start = {
        v.name: float(v.start)
        for v in read_model_description(fmu_path).modelVariables
        if v.name in ("m", "xg", "Y_rdot", "Y_vdot")
    }
    return -((start["m"] * start["xg"] - start["Y_rdot"]) / (start["m"] - start["Y_vdot"]))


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


def _expect_error(session, call, *words):
    """`call` fails with fmi2Error and the session's logger names each word
    at error status; returns the text logged there."""
    before = len(session.messages)
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status == 3
    text = " ".join(m[2] for m in session.messages[before:] if m[0] == 3)
    for w in words:
        assert w in text, (w, text)
    return text


@pytest.fixture
def expect_error():
    """`expect_error(session, call, *words)`: `call` fails with fmi2Error
    and the session's logger names each word; returns the logged text."""
    return _expect_error


@pytest.fixture(scope="session")
def vehicle_leak_defines():
    """The vehicle's number of states and the value references the leak
    hosts (tests/leak/host.c, host3.c) are compiled with as -D options, by
    name from the committed model description."""
    from auvtools.fmi.fmi2 import N_STATES, SELECTOR_VALUES, VR

    return {
        "NX": N_STATES,
        "VR_X": VR["x"],
        "VR_K2": VR["K2"],
        "VR_TAU_DIS_U": VR["tau_dis_u"],
        "VR_CONTROLLER": VR["controller"],
        "COMPENSATED": SELECTOR_VALUES.value("controller", "compensated"),
        "VR_CURRENT_SPEED": VR["current_speed"],
        "VR_CURRENT_DIRECTION": VR["current_direction"],
        "VR_K_INT": VR["K_int"],
        "VR_K_CUR": VR["K_cur"],
    }


@pytest.fixture
def valgrind_cycles(tmp_path):
    """`run(source, defines, lib, token, cflags=())`: compiles
    tests/leak/`source` with the -D options `defines`, runs its 1000
    cycles of the library `lib` (instantiated with `token`) under
    valgrind, asserts that valgrind found no error and nothing was lost,
    and returns the host's output."""
    import re

    def run(source, defines, lib, token, cflags=()):
        exe = tmp_path / pathlib.Path(source).stem
        options = [f"-D{k}={v}" for k, v in defines.items()]
        source_path = ROOT / "tests" / "leak" / source
        subprocess.run(
            ["gcc", "-O1", "-g", "-Wall", *cflags, *options, "-o", str(exe), str(source_path), "-ldl", "-lm"],
            check=True,
        )
        p = subprocess.run(
            [
                "valgrind",
                "--leak-check=full",
                "--show-leak-kinds=definite,indirect",
                "--errors-for-leak-kinds=definite,indirect",
                "--error-exitcode=2",
                str(exe),
                str(lib),
                "1000",
                token,
            ],
            capture_output=True,
            text=True,
        )
        report = p.stderr
        print(p.stdout, report)
        assert p.returncode == 0, report
        assert "cycles=1000" in p.stdout
        assert "ERROR SUMMARY: 0 errors" in report, report
        for kind in ("definitely", "indirectly"):
            m = re.search(kind + r" lost: ([\d,]+) bytes", report)
            assert m is None or m.group(1) == "0", report
        assert "All heap blocks were freed" in report or re.search(r"definitely lost: 0 bytes", report), report
        return p.stdout

    return run
