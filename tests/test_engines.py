"""The FMU in the Open Simulation Platform's engines, loaded as their users
load it: libcosim (through libcosimpy) and Ecos (through ecospy), against
FMPy. The paper cases (default circle and sinusoid, with and without the
disturbance tau_dis = (5 N, 5 N, 2 N m)) and an open-loop run, with
`scenario` and `controller` set through each engine's own API.

Tolerance: none. All three hosts call fmi2DoStep with the same 0.1 s
communication step, a whole number of the FMU's 0.01 s internal steps, so
the FMU integrates on the same grid and every output at every
communication point is expected bit for bit the same."""

import numpy as np
import pytest
from fmpy import read_model_description

from auvtools.fmi.cases import PAPER_CASES
from auvtools.fmi.session import Session, selectors

H = 0.1  # s, communication step of every host
STOP = 500.0
CASES = {
    **PAPER_CASES,
    # The controller changes what happens: constant thrust, a steady turn.
    "open_loop": {"scenario": "circle", "controller": "open_loop", "tau_u_in": 9.53, "tau_r_in": 0.5},
}


@pytest.fixture(scope="module")
def outputs(fmu_path):
    """The Real outputs, in model-description order."""
    return [
        v.name for v in read_model_description(fmu_path).modelVariables if v.causality == "output" and v.type == "Real"
    ]


def steps():
    return round(STOP / H)


def fmpy_run(fmu_path, start, outputs):
    s = Session(fmu_path, name="fmpy")
    s.start(start)
    rows = []
    for i in range(steps()):
        s.fmu.doStep(currentCommunicationPoint=i * H, communicationStepSize=H)
        rows.append(s.get(*outputs))
    s.close()
    return np.array(rows)


def libcosim_run(fmu_path, start, outputs):
    """A fixed-step execution with the FMU as a local slave; start values
    through cosim_execution_{integer,real}_initial_value, outputs read back
    after every step from a last-value observer."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    # libcosim logs every FMI call by default.
    log_output_level(CosimLogLevel.WARNING)

    ex = CosimExecution.from_step_size(round(H * 1e9))  # ns
    slave = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="auv"))
    variables = {v.name.decode(): v for v in ex.slave_variables(slave)}
    # Every variable is visible, the selectors as Integers.
    assert len(variables) == len(read_model_description(fmu_path).modelVariables)
    for name, value in start.items():
        set_value = ex.integer_initial_value if isinstance(value, int) else ex.real_initial_value
        assert set_value(slave, variables[name].reference, value), name
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    refs = [variables[n].reference for n in outputs]
    rows = []
    for _ in range(steps()):
        assert ex.step()
        rows.append(observer.last_real_values(slave, refs))
    selectors = observer.last_integer_values(
        slave, [variables["scenario"].reference, variables["controller"].reference]
    )
    assert selectors == [start["scenario"], start["controller"]]
    assert ex.status().current_time == round(STOP * 1e9)
    return np.array(rows)


def ecos_run(fmu_path, start, outputs):
    """An Ecos simulation of a structure holding the FMU; start values
    through ecos_simulation_set_{integer,real} before init."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    structure = EcosSimulationStructure()
    structure.add_model("auv", fmu_path)
    sim = EcosSimulation(structure=structure, step_size=H)
    for name, value in start.items():
        (sim.set_integer if isinstance(value, int) else sim.set_real)(f"auv::{name}", value)
    assert sim.init()
    assert [sim.get_integer("auv::scenario"), sim.get_integer("auv::controller")] == [
        start["scenario"],
        start["controller"],
    ]
    rows = []
    for _ in range(steps()):
        sim.step()
        rows.append([sim.get_real(f"auv::{n}") for n in outputs])
    assert sim.get_time() == pytest.approx(STOP, abs=1e-9)
    sim.terminate()
    sim.free()
    structure.free()
    return np.array(rows)


def mismatch(a, b, outputs):
    """Outputs whose values differ anywhere, with the largest difference."""
    return {
        n: float(np.max(np.abs(a[:, j] - b[:, j])))
        for j, n in enumerate(outputs)
        if not np.array_equal(a[:, j], b[:, j])
    }


@pytest.mark.parametrize("case", CASES)
def test_libcosim_and_ecos_give_fmpys_numbers(fmu_path, outputs, case):
    # Start values as each engine gets them: the selectors as Integers.
    start = selectors(fmu_path).resolve(CASES[case])
    ref = fmpy_run(fmu_path, start, outputs)
    assert np.all(np.isfinite(ref))
    for engine, run in (("libcosim", libcosim_run), ("Ecos", ecos_run)):
        got = run(fmu_path, start, outputs)
        assert got.shape == ref.shape, engine
        assert mismatch(got, ref, outputs) == {}, engine
    # The selectors took effect: the disturbed cases keep an error of about
    # a metre, the undisturbed converge, the open loop does not track.
    pos = ref[:, outputs.index("pos_error")][round(300.0 / H) :]
    if case == "open_loop":
        assert pos.max() > 10.0
        assert np.all(ref[:, outputs.index("D_r")] == 0.0)
    elif case.endswith("disturbed"):
        assert 0.5 < pos.max() < 2.0
    else:
        assert pos.max() < 1e-6
    # The sinusoid runs on along x (to 475 m), the circle stays within 50 m.
    x_d = ref[:, outputs.index("x_d")]
    assert (x_d.max() > 400.0) if CASES[case]["scenario"] == "sinusoid" else (x_d.max() < 50.0 + 1e-9)
