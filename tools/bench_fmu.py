"""Benchmark of the FMU through FMPy: fmi2DoStep calls per second and the
real-time factor of the 500 s circle, beside the core's own rate, so that
the cost of the FMI layer shows as a ratio.

    .venv/bin/python tools/bench_fmu.py dist/AuvTracking.fmu
"""

import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))  # fmu_session: the FMI session the tests use too

from fmu_session import Session  # noqa: E402


def core_rate():
    """The core's own figures: `step_ns`, `run_ms`, `steps_per_second`."""
    out = subprocess.run(
        ["cargo", "run", "-q", "--release", "-p", "auv-core", "--example", "core_rate"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    ).stdout
    return {k: float(v) for k, v in (kv.split("=") for kv in out.split())}


def c_host_dostep_ns(fmu):
    """ns per fmi2DoStep(h = 0.01 s) called from C in a loop, no outputs
    read (tools/bench_dostep.c, built here against the unpacked FMU)."""
    fmu = pathlib.Path(fmu).resolve()
    unpacked = fmu.parent / "fmu"
    lib = unpacked / "binaries" / "linux64" / "AuvTracking.so"
    xml = (unpacked / "modelDescription.xml").read_text()
    guid = xml.split('guid="', 1)[1].split('"', 1)[0]
    exe = fmu.parent / "bench_dostep"
    subprocess.run(["cc", "-O2", "-o", str(exe), str(ROOT / "tools" / "bench_dostep.c"), "-ldl"], check=True)
    out = subprocess.run([str(exe), str(lib), guid], check=True, capture_output=True, text=True).stdout
    return float(out.split("=", 1)[1])


def fmu_run(fmu, h, outputs, repeat=3):
    """Best wall time of the 500 s circle with communication step h, reading
    `outputs` after every step as a master would."""
    best = float("inf")
    for k in range(repeat):
        s = Session(fmu, name=f"bench{k}")
        s.start()
        vrs = [s.vr[n] for n in outputs]
        n = round(500.0 / h)
        do_step, get_real = s.fmu.doStep, s.fmu.getReal
        t0 = time.perf_counter()
        for i in range(n):
            do_step(i * h, h)
            if vrs:
                get_real(vrs)
        best = min(best, time.perf_counter() - t0)
        s.close()
    return best, n


def main(fmu):
    figures = core_rate()
    core = figures["steps_per_second"]
    print(
        f"core: {figures['step_ns']:.0f} ns per RK4 step without outputs; 500 s circle with outputs "
        f"every step {figures['run_ms']:.1f} ms ({core:.3e} steps/s, real-time factor {core * 0.01:.0f})"
    )
    dostep = c_host_dostep_ns(fmu)
    print(
        f"FMU from C: {dostep:.0f} ns per fmi2DoStep(h = 0.01 s), no outputs read: "
        f"{dostep / figures['step_ns']:.2f} x the core's step"
    )
    for h, outputs in [(0.01, []), (0.01, ["x", "y", "pos_error", "n_p", "n_s"]), (0.1, ["x", "y", "pos_error", "n_p", "n_s"])]:
        wall, n = fmu_run(fmu, h, outputs)
        steps_per_s = 500.0 / 0.01 / wall
        print(
            f"FMU via FMPy, h = {h} s, {len(outputs)} outputs read per step: "
            f"{n / wall:.3e} doStep/s, real-time factor {500.0 / wall:.0f}, "
            f"core/FMU rate ratio {core / steps_per_s:.2f}"
        )


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "dist" / "AuvTracking.fmu"))
