"""The random-call fuzz harness (auvtools.fuzz.fmi2) on a short budget: at
least 20,000 FMI calls with fixed seeds, no crash, no hang, no broken
invariant. Run it for longer with more children or calls by hand."""

import pathlib
import re
import subprocess
import sys

from auvtools.fmi.fmi2 import FUNCTIONS

HERE = pathlib.Path(__file__).resolve().parent
LIB = HERE.parent / "dist" / "fmu" / "binaries" / "linux64" / "AuvTracking.so"
FUZZ = ["-m", "auvtools.fuzz.fmi2"]
MISSION_LIB = HERE.parent / "dist" / "mission" / "binaries" / "linux64" / "AuvMission.so"
MISSION_MD = HERE.parent / "modelDescription" / "AuvMission" / "modelDescription.xml"


def test_random_call_sequences_neither_crash_nor_hang(fmu_path):
    out = subprocess.run(
        [
            sys.executable,
            *FUZZ,
            "--lib",
            str(LIB),
            "--seed",
            "1",
            "--children",
            "10",
            "--calls",
            "2000",
            "--timeout",
            "60",
        ],
        capture_output=True,
        text=True,
    )
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    calls = int(re.search(r"fuzz: (\d+) FMI calls in 10 of 10 children", out.stdout).group(1))
    assert calls >= 20_000
    # Both successes and refusals occur: the harness reaches deep states.
    ok = int(re.search(r"OK (\d+)", out.stdout).group(1))
    err = int(re.search(r"Error (\d+)", out.stdout).group(1))
    assert ok > 5000 and err > 5000, out.stdout
    # The current and the extension's rates are set both ways and read back.
    accepted, refused = map(
        int, re.search(r"read back after a set: (\d+) accepted, (\d+) refused", out.stdout).groups()
    )
    assert accepted > 50 and refused > 50, out.stdout


def test_the_mission_fmu_neither_crashes_nor_hangs(mission_path):
    """The same harness on the mission FMU, its variables from its model
    description: its parameters set and read back, model exchange refused
    at instantiation."""
    out = subprocess.run(
        [
            sys.executable,
            *FUZZ,
            "--lib",
            str(MISSION_LIB),
            "--model-description",
            str(MISSION_MD),
            "--seed",
            "1",
            "--children",
            "10",
            "--calls",
            "2000",
            "--timeout",
            "60",
            "--verbose",
        ],
        capture_output=True,
        text=True,
    )
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    calls = int(re.search(r"fuzz: (\d+) FMI calls in 10 of 10 children", out.stdout).group(1))
    assert calls >= 20_000
    accepted, refused = map(
        int, re.search(r"read back after a set: (\d+) accepted, (\d+) refused", out.stdout).groups()
    )
    assert accepted > 20 and refused > 20, out.stdout
    # Steps are taken and outputs read, not only refused.
    for name in ["fmi2DoStep", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2ExitInitializationMode"]:
        ok = int(re.search(rf"{name} +OK +(\d+)", out.stdout).group(1))
        assert ok > 100, (name, ok)
    # No instance of model exchange: its functions never succeed.
    ok = int(re.search(r"fmi2GetDerivatives +OK +(\d+)", out.stdout).group(1))
    assert ok == 0


def test_the_model_exchange_functions_are_reached_and_succeed(fmu_path):
    """Model-exchange instances reach continuous-time mode: states are set
    and derivatives computed, not only refused."""
    out = subprocess.run(
        [sys.executable, *FUZZ, "--lib", str(LIB), "--seed", "1", "--children", "10", "--calls", "2000", "--verbose"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    for name in [
        "fmi2SetContinuousStates",
        "fmi2GetDerivatives",
        "fmi2SetTime",
        "fmi2CompletedIntegratorStep",
        "fmi2NewDiscreteStates",
        "fmi2GetNominalsOfContinuousStates",
    ]:
        ok, err = map(int, re.search(rf"{name} +OK +(\d+) +Discard +\d+ +Error +(\d+)", out.stdout).groups())
        assert ok > 0 and err > 0, (name, ok, err)


def test_the_harness_detects_a_crash(tmp_path):
    """A library that dies on its first call is reported as a crash with the
    seed and the trace: the harness can fail."""
    src = tmp_path / "crash.c"
    src.write_text(
        "#include <signal.h>\n"
        'const char* fmi2GetVersion(void) { raise(SIGSEGV); return "2.0"; }\n'
        + "".join(f"int {n}(void) {{ raise(SIGSEGV); return 0; }}\n" for n in FUNCTIONS if n != "fmi2GetVersion")
    )
    lib = tmp_path / "libcrash.so"
    subprocess.run(["gcc", "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    out = subprocess.run(
        [sys.executable, *FUZZ, "--lib", str(lib), "--seed", "7", "--children", "1", "--calls", "50"],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 1
    assert "FAILED seed 7: crash (signal 11)" in out.stdout, out.stdout
