"""The FMI 3.0 fuzz harness (auvtools.fuzz.fmi3) on a short budget: at
least 20,000 FMI 3.0 calls with fixed seeds, no crash, no hang, no broken
invariant, deep states reached; and a library that crashes is reported as
a crash."""

import pathlib
import re
import subprocess
import sys

import pytest

from auvtools.fmi.fmi3 import FMU, FUNCTIONS, extract

HERE = pathlib.Path(__file__).resolve().parent
FUZZ = ["-m", "auvtools.fuzz.fmi3"]


@pytest.fixture(scope="module")
def lib3(fmu_path, tmp_path_factory):
    """The x86_64-linux library of dist/AuvTracking-fmi3.fmu, extracted."""
    assert FMU.exists(), f"{FMU} is missing: run `make fmu`"
    return extract(FMU, tmp_path_factory.mktemp("fuzz3"))


def _fuzz(lib, *extra):
    return subprocess.run(
        [
            sys.executable,
            *FUZZ,
            "--lib",
            str(lib),
            "--seed",
            "1",
            "--children",
            "10",
            "--calls",
            "2000",
            "--timeout",
            "60",
            *extra,
        ],
        capture_output=True,
        text=True,
    )


def test_random_fmi3_call_sequences_neither_crash_nor_hang(lib3):
    out = _fuzz(lib3, "--verbose")
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    calls = int(re.search(r"fuzz: (\d+) FMI calls in 10 of 10 children", out.stdout).group(1))
    assert calls >= 20_000
    ok = int(re.search(r"OK (\d+)", out.stdout).group(1))
    err = int(re.search(r"Error (\d+)", out.stdout).group(1))
    assert ok > 5000 and err > 5000, out.stdout
    accepted, refused = map(
        int, re.search(r"read back after a set: (\d+) accepted, (\d+) refused", out.stdout).groups()
    )
    assert accepted > 50 and refused > 50, out.stdout
    # Both interfaces reach their deep states: each of these succeeds and
    # is refused, and only FMI 3.0 functions are called.
    per_fn = {
        m[0]: (int(m[1]), int(m[2])) for m in re.findall(r"(fmi\w+) +OK +(\d+) +Discard +\d+ +Error +(\d+)", out.stdout)
    }
    assert set(per_fn) <= set(FUNCTIONS), set(per_fn) - set(FUNCTIONS)
    for name in [
        "fmi3DoStep",
        "fmi3SetFloat64",
        "fmi3GetFloat64",
        "fmi3SetInt32",
        "fmi3GetFMUState",
        "fmi3SetFMUState",
        "fmi3DeserializeFMUState",
        "fmi3SetContinuousStates",
        "fmi3GetContinuousStateDerivatives",
        "fmi3SetTime",
        "fmi3CompletedIntegratorStep",
        "fmi3UpdateDiscreteStates",
        "fmi3EnterContinuousTimeMode",
    ]:
        ok, err = per_fn[name]
        assert ok > 0 and err > 0, (name, ok, err)
    # The functions the model never supports were called and never succeeded.
    never = [n for n in per_fn if re.search(r"Clock|Interval|Shift|Adjoint|Directional", n)]
    assert len(never) >= 10 and all(per_fn[n][0] == 0 for n in never), {n: per_fn[n] for n in never}


def test_the_fmi3_harness_detects_a_crash(tmp_path):
    """A library whose every FMI 3.0 function dies is reported as a crash
    with the seed: the harness can fail."""
    src = tmp_path / "crash.c"
    src.write_text(
        "#include <signal.h>\n" + "".join(f"int {n}(void) {{ raise(SIGSEGV); return 0; }}\n" for n in FUNCTIONS)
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
