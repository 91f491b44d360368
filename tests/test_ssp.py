"""The SSP example (ssp/, packaged by auvtools.osp.make_ssp): the archive's
layout, its parameter sets against the paper's four cases written out here,
and the four cases run from the archive in libcosim (libcosimpy) and Ecos
(ecospy, and its `ecos simulate` command), against FMPy.

Tolerance: none for the libraries. Every host steps the FMU by the SSD's
0.01 s base step, so the outputs are expected bit for bit those of FMPy
with the same step; they are compared every second. The command's CSV holds
6 decimals, so it is compared to 1e-6."""

import csv
import pathlib
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest

from auvtools.fmi.cases import PAPER_CASES, PAPER_DISTURBANCE
from auvtools.fmi.session import Session, selectors

ROOT = pathlib.Path(__file__).resolve().parent.parent
H = 0.01  # s, the SSD's osp:FixedStepAlgorithm baseStepSize
EVERY = 100  # steps between compared samples (1 s)
STOP = 500.0
OUTPUTS = [
    "x",
    "y",
    "psi",
    "u",
    "v",
    "r",
    "x_d",
    "y_d",
    "pos_error",
    "heading_error",
    "tau_u",
    "tau_r",
    "n_p",
    "n_s",
    "delta",
    "D_r",
]
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


@pytest.fixture(scope="module")
def ssp(fmu_path, tmp_path_factory):
    """The archive, built from ssp/ and the packaged FMU, and its contents
    unpacked beside it."""
    out = tmp_path_factory.mktemp("ssp")
    archive = out / "AuvTracking.ssp"
    subprocess.run(
        [sys.executable, "-m", "auvtools.osp.make_ssp", "--fmu", fmu_path, "--out", str(archive)], check=True
    )
    unpacked = out / "unpacked"
    with zipfile.ZipFile(archive) as z:
        z.extractall(unpacked)
    return archive, unpacked


@pytest.fixture(scope="module")
def fmpy_reference(fmu_path):
    """FMPy's run of each case with the SSP's step, sampled every second."""
    runs = {}
    for case, start in PAPER_CASES.items():
        s = Session(fmu_path, name=case)
        s.start(start)
        rows = []
        for i in range(round(STOP / H)):
            s.fmu.doStep(currentCommunicationPoint=i * H, communicationStepSize=H)
            if (i + 1) % EVERY == 0:
                rows.append(s.get(*OUTPUTS))
        s.close()
        runs[case] = np.array(rows)
    return runs


def parameters(path):
    """Name and value of each parameter of an .ssv file, typed."""
    out = {}
    for p in ET.parse(path).getroot().iter(f"{SSV}Parameter"):
        (typed,) = list(p)
        kind = typed.tag.removeprefix(SSV)
        out[p.get("name")] = int(typed.get("value")) if kind == "Integer" else float(typed.get("value"))
    return out


def test_archive_layout_and_parameter_sets(fmu_path, ssp):
    archive, unpacked = ssp
    with zipfile.ZipFile(archive) as z:
        names = set(z.namelist())
        assert z.read("resources/AuvTracking.fmu") == pathlib.Path(fmu_path).read_bytes()
    assert names == {"SystemStructure.ssd", "resources/AuvTracking.fmu"} | {
        f"resources/{c}.ssv" for c in PAPER_CASES
    } | {f"{c}.ssd" for c in PAPER_CASES}
    for case, start in PAPER_CASES.items():
        ssv = ET.parse(unpacked / "resources" / f"{case}.ssv").getroot()
        assert ssv.get("name") == case
        # The selectors as Integers, as every host sets them.
        assert parameters(unpacked / "resources" / f"{case}.ssv") == selectors(fmu_path).resolve(start)
        # The variant binds that case only.
        variant = (unpacked / f"{case}.ssd").read_text()
        assert variant.count("<ssd:ParameterBinding ") == 1 and f'source="resources/{case}.ssv"' in variant
    default = (unpacked / "SystemStructure.ssd").read_text()
    assert default.index("resources/circle.ssv") < min(
        default.index(f"resources/{c}.ssv") for c in PAPER_CASES if c != "circle"
    )


def libcosim_run(path):
    """libcosim's execution of an SSP (archive, or an .ssd file of the
    unpacked archive) at the SSD's own base step: the default parameter
    set is the first binding."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    # libcosim logs every FMI call by default.
    log_output_level(CosimLogLevel.WARNING)

    ex = CosimExecution.from_ssp_file(str(path))
    slave = ex.slave_index_from_instance_name("auv")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(slave)}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    rows = []
    for _ in range(round(STOP / H) // EVERY):
        assert ex.step(EVERY)
        rows.append(observer.last_real_values(slave, [refs[n] for n in OUTPUTS]))
    assert ex.status().current_time == round(STOP * 1e9)
    applied = {
        n: v
        for n, v in zip(
            ("scenario", "controller"), observer.last_integer_values(slave, [refs["scenario"], refs["controller"]])
        )
    }
    applied.update(zip(PAPER_DISTURBANCE, observer.last_real_values(slave, [refs[n] for n in PAPER_DISTURBANCE])))
    return np.array(rows), applied


def ecos_run(archive, case):
    """Ecos's simulation of the archive with the parameter set `case`."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(archive), step_size=H)
    assert sim.init(parameter_set=case)
    rows = []
    for _ in range(round(STOP / H) // EVERY):
        sim.step(EVERY)
        rows.append([sim.get_real(f"auv::{n}") for n in OUTPUTS])
    assert sim.get_time() == pytest.approx(STOP, abs=1e-9)
    applied = {"scenario": sim.get_integer("auv::scenario"), "controller": sim.get_integer("auv::controller")}
    applied.update({n: sim.get_real(f"auv::{n}") for n in PAPER_DISTURBANCE})
    sim.terminate()
    sim.free()
    return np.array(rows), applied


def expected_applied(fmu_path, case):
    return {**dict.fromkeys(PAPER_DISTURBANCE, 0.0), **selectors(fmu_path).resolve(PAPER_CASES[case])}


@pytest.mark.parametrize("case", PAPER_CASES)
def test_each_case_runs_from_the_archive_in_libcosim_and_ecos(fmu_path, ssp, fmpy_reference, case):
    archive, unpacked = ssp
    ref = fmpy_reference[case]
    # libcosim: the archive itself gives the default set (circle); each
    # case through its variant.
    runs = {"libcosim": libcosim_run(unpacked / f"{case}.ssd"), "Ecos": ecos_run(archive, case)}
    if case == "circle":
        runs["libcosim, archive"] = libcosim_run(archive)
    for engine, (got, applied) in runs.items():
        assert applied == expected_applied(fmu_path, case), engine
        diff = {
            n: float(np.max(np.abs(got[:, j] - ref[:, j])))
            for j, n in enumerate(OUTPUTS)
            if not np.array_equal(got[:, j], ref[:, j])
        }
        assert diff == {}, engine


def test_ecos_command_runs_a_parameter_set_of_the_archive(fmu_path, ssp, fmpy_reference, tmp_path):
    """`ecos simulate` as the README shows it; the bundled binary needs its
    run bit, which `make venv` sets."""
    import ecospy

    ecos = pathlib.Path(ecospy.__file__).parent / "binaries" / "ecos"
    assert ecos.stat().st_mode & 0o111, f"{ecos} is not executable: run `make venv`"
    archive, _ = ssp
    stop = 60.0
    subprocess.run(
        [
            str(ecos),
            "simulate",
            "--path",
            str(archive),
            "--stepSize",
            str(H),
            "--stopTime",
            str(stop),
            "--parameterSet",
            "sinusoid_disturbed",
            "--logLevel",
            "warn",
        ],
        check=True,
        cwd=tmp_path,
        capture_output=True,
        text=True,
    )
    with open(tmp_path / "AuvTracking.csv", newline="") as f:
        rows = list(csv.DictReader(f, skipinitialspace=True))
    assert float(rows[-1]["time"]) == pytest.approx(stop)
    # Samples at whole seconds against FMPy's.
    ref = fmpy_reference["sinusoid_disturbed"]
    by_time = {round(float(r["time"]), 6): r for r in rows}
    for k in range(1, int(stop) + 1):
        row = by_time[float(k)]
        for j, n in enumerate(OUTPUTS):
            assert float(row[f"auv::{n}[REAL]"]) == pytest.approx(ref[k - 1, j], abs=1e-6), (k, n)
    applied = {name: int(rows[-1][f"auv::{name}[INT]"]) for name in ("scenario", "controller")}
    assert applied == selectors(fmu_path).resolve({"scenario": "sinusoid", "controller": "backstepping"})
