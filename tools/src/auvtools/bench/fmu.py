"""Benchmark of the FMU through FMPy: fmi2DoStep calls per second and the
real-time factor of the 500 s circle, beside the core's own rate, so that
the cost of the FMI layer shows as a ratio; fmi3DoStep against fmi2DoStep
from one C host on the same library when dist/AuvTracking-fmi3.fmu is
beside the FMU; and for model exchange, the
derivative evaluations per second (fmi2SetTime, fmi2SetContinuousStates,
fmi2GetDerivatives, as a solver's right-hand side calls them) from FMPy and
from Rust, beside the core's own closed-loop evaluation
(`Simulation::rhs`), and the 500 s circle under FMPy's CVode.

    .venv/bin/python -m auvtools.bench.fmu dist/AuvTracking.fmu
"""

import argparse
import pathlib
import subprocess
import sys
import time
import zipfile

from auvtools.fmi.session import Session
from auvtools.paths import ROOT


def _example(package, name):
    """The standard output of the release build of example `name` of
    `package`."""
    return subprocess.run(
        ["cargo", "run", "-q", "--release", "-p", package, "--example", name],
        cwd=ROOT,
        check=True,
        capture_output=True,
        text=True,
    ).stdout


def _figures(out):
    """The `key=value` figures of a benchmark's output, as floats; a line
    that starts with a bare name (`sample_ns circle=21.7 ...`) gives keys
    prefixed with it (`sample_ns_circle`)."""
    figures = {}
    for line in out.splitlines():
        words = line.split()
        prefix = f"{words.pop(0)}_" if words and "=" not in words[0] else ""
        for kv in words:
            k, v = kv.split("=")
            figures[prefix + k] = float(v)
    return figures


def core_rate():
    """The core's own figures: `step_ns`, `run_ms`, `steps_per_second`, ..."""
    return _figures(_example("auv-core", "core_rate"))


def c_host_dostep_ns(fmu, fmu3=None):
    """{"dostep_ns": ns per fmi2DoStep(h = 0.01 s) called from C in a loop,
    no outputs read} (bench_dostep.c beside this module, built here against the unpacked
    FMU); with the FMI 3.0 FMU `fmu3` also "dostep3_ns", fmi3DoStep of the
    same library run the same way, and "ratio", the FMI 3.0 time over the
    FMI 2.0 time."""
    fmu = pathlib.Path(fmu).resolve()
    unpacked = fmu.parent / "fmu"
    lib = unpacked / "binaries" / "linux64" / "AuvTracking.so"
    xml = (unpacked / "modelDescription.xml").read_text()
    ids = [xml.split('guid="', 1)[1].split('"', 1)[0]]
    if fmu3 is not None:
        with zipfile.ZipFile(fmu3) as z:
            xml3 = z.read("modelDescription.xml").decode()
        ids.append(xml3.split('instantiationToken="', 1)[1].split('"', 1)[0])
    exe = ROOT / "target" / "bench_dostep"  # a build product, not for dist/
    exe.parent.mkdir(exist_ok=True)
    subprocess.run(
        ["cc", "-O2", "-o", str(exe), str(pathlib.Path(__file__).with_name("bench_dostep.c")), "-ldl"], check=True
    )
    out = subprocess.run([str(exe), str(lib), *ids], check=True, capture_output=True, text=True).stdout
    return _figures(out)


def me_rates():
    """The core's `rhs_ns` and the FMU's `fmi_eval_ns` (time, states and
    derivatives set and got through the exported functions, from Rust)
    from fmu/vehicle/examples/me_rate.rs."""
    return _figures(_example("auv-fmu", "me_rate"))


def fmpy_derivative_rate(fmu, n=200_000):
    """Derivative evaluations per second from FMPy's own FMI 2.0 wrapper in
    continuous-time mode: what its CVode right-hand side calls each time."""
    import ctypes

    import numpy as np
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model

    md = read_model_description(fmu)
    unzipdir = extract(fmu)
    m = FMU2Model(
        guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.modelExchange.modelIdentifier, instanceName="rate"
    )
    m.instantiate(loggingOn=False)
    m.setupExperiment(startTime=0.0)
    m.enterInitializationMode()
    m.exitInitializationMode()
    m.enterContinuousTimeMode()
    nx = md.numberOfContinuousStates
    x, dx = np.zeros(nx), np.zeros(nx)
    px, pdx = x.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), dx.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
    m.getContinuousStates(px, nx)
    set_time, set_x, get_dx = m.setTime, m.setContinuousStates, m.getDerivatives
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        for i in range(n):
            set_time(i * 1e-6)
            set_x(px, nx)
            get_dx(pdx, nx)
        best = min(best, time.perf_counter() - t0)
    m.terminate()
    m.freeInstance()
    return n / best


def cvode_circle(fmu):
    """Wall time of the 500 s circle in model exchange under FMPy's CVode
    (relative tolerance 1e-8, outputs every second), and in co-simulation."""
    from fmpy import simulate_fmu

    out = {}
    for kind, extra in [("ModelExchange", {"solver": "CVode", "relative_tolerance": 1e-8}), ("CoSimulation", {})]:
        best = float("inf")
        for _ in range(3):
            t0 = time.perf_counter()
            simulate_fmu(fmu, fmi_type=kind, stop_time=500.0, output_interval=1.0, output=["pos_error"], **extra)
            best = min(best, time.perf_counter() - t0)
        out[kind] = best
    return out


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
    fmu3 = pathlib.Path(fmu).with_name("AuvTracking-fmi3.fmu")
    c_host = c_host_dostep_ns(fmu, fmu3 if fmu3.exists() else None)
    dostep = c_host["dostep_ns"]
    print(
        f"FMU from C: {dostep:.0f} ns per fmi2DoStep(h = 0.01 s), no outputs read: "
        f"{dostep / figures['step_ns']:.2f} x the core's step"
    )
    if "dostep3_ns" in c_host:
        print(
            f"FMI 3.0 from the same C host and library: {c_host['dostep3_ns']:.0f} ns per fmi3DoStep(h = 0.01 s) "
            f"({1e9 / c_host['dostep3_ns']:.3e} steps/s against {1e9 / dostep:.3e} for fmi2DoStep), "
            f"fmi3/fmi2 time ratio {c_host['ratio']:.3f}"
        )
    for h, outputs in [
        (0.01, []),
        (0.01, ["x", "y", "pos_error", "n_p", "n_s"]),
        (0.1, ["x", "y", "pos_error", "n_p", "n_s"]),
    ]:
        wall, n = fmu_run(fmu, h, outputs)
        steps_per_s = 500.0 / 0.01 / wall
        print(
            f"FMU via FMPy, h = {h} s, {len(outputs)} outputs read per step: "
            f"{n / wall:.3e} doStep/s, real-time factor {500.0 / wall:.0f}, "
            f"core/FMU rate ratio {core / steps_per_s:.2f}"
        )
    me = me_rates()
    rhs_rate = 1e9 / me["rhs_ns"]
    print(
        f"model exchange, core: Simulation::rhs {me['rhs_ns']:.0f} ns ({rhs_rate:.3e} evaluations/s); "
        f"FMU from Rust (fmi2SetTime + fmi2SetContinuousStates + fmi2GetDerivatives): {me['fmi_eval_ns']:.0f} ns, "
        f"{me['fmi_eval_ns'] / me['rhs_ns']:.2f} x the core's evaluation"
    )
    rate = fmpy_derivative_rate(fmu)
    print(
        f"model exchange, FMU via FMPy (the same three calls): {rate:.3e} evaluations/s, "
        f"core/FMPy rate ratio {rhs_rate / rate:.1f}"
    )
    walls = cvode_circle(fmu)
    print(
        f"500 s circle through FMPy: model exchange with CVode (rtol 1e-8) {walls['ModelExchange'] * 1e3:.0f} ms, "
        f"co-simulation (RK4, h = 0.01 s inside, outputs every 1 s) {walls['CoSimulation'] * 1e3:.0f} ms"
    )


def cli(argv=None):
    """The command line: the FMU's path, default dist/AuvTracking.fmu."""
    p = argparse.ArgumentParser(
        description=__doc__.splitlines()[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog=__doc__.split("\n\n", 1)[1],
    )
    p.add_argument(
        "fmu", nargs="?", default=str(ROOT / "dist" / "AuvTracking.fmu"), help="the FMU (default: dist/AuvTracking.fmu)"
    )
    main(p.parse_args(argv).fmu)
    return 0


if __name__ == "__main__":
    sys.exit(cli())
