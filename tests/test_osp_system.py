"""The two-FMU system of osp/ (docs/system.md): the mission FMU's survey
reference into the vehicle FMU (scenario external), as the files
describe it and as libcosim, Ecos and FMPy run it.

- The variable groups: libcosim pairs two connected groups by position
  and checks neither names nor units, so the pairing is checked here from
  the two FMUs' own model descriptions.
- The runs, over the whole survey (900 s at 0.01 s): libcosim from
  dist/osp/ (`from_osp_config_file`), Ecos and libcosim from the SSP,
  and `auvtools.osp.coupling` (FMPy, libcosim's order of calls and clock) must
  agree within 1e-6 m (measured: libcosim bit for bit, Ecos 3.8e-13 m); the vehicle's
  track is compared with the vehicle FMU's own survey (its reference
  computed inside). The survey's reference has no jump of its
  acceleration (its start eases into the cruise speed, its corners are
  C3), and with its snap the vehicle extends it over each step by the
  quartic: the track is within 1e-5 m of the vehicle alone over the
  whole survey (measured 1.21e-6 m, in the turns; the cubic, the snap
  left out, 2.40e-4 m), 7.0e-9 m on the straight legs SETTLE s past a
  turn. The distance grows as the square of the step in the turns
  (measured at 0.01, 0.05 and 0.1 s: the jerk within a step is then
  second order in it).
- The paper's circle and sinusoid from the mission, which jump at 50 s
  (the circle's acceleration, the sinusoid's velocity): within 1e-3 m in
  the seconds after the jump, then 1e-5 m (from 61 s on the circle, 63 s
  on the sinusoid). A sequential (Gauss-Seidel) coupling sends the
  reference a step late: 0.01 m.
- A connection in the wrong order (x and y swapped in every group)
  loads and runs in libcosim, the vehicle tracks what it is given, and
  only the checks above fail.
"""

import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description

from auvtools.fmi.session import Session, selectors
from auvtools.fmi.stepping import record
from auvtools.osp import make_osp, plot_system
from auvtools.osp.coupling import Coupling
from auvtools.osp.structure import find_group, pair_groups, system_structure, variable_groups

ROOT = pathlib.Path(__file__).resolve().parent.parent
OSP = ROOT / "osp"
H = 0.01  # s, the OspSystemStructure's BaseStepSize
STOP = plot_system.STOP  # s, the whole survey (last waypoint at 826.7 s)
EVERY = 10  # steps between the samples the engines are read at (0.1 s)
SETTLE = plot_system.SETTLE  # s after a turn, when the straight legs' bound applies
# The vehicle's track against the vehicle alone, m: over the whole survey
# the requirement (measured 1.21e-6 m, in the turns) and on the straight
# legs SETTLE s past a turn (measured 7.0e-9 m); docs/system.md, "The step
# size".
TRACK_BOUND = 1e-5
SETTLED_BOUND = 1e-7
REFERENCE = ["x_ref", "y_ref", "vx_ref", "vy_ref", "ax_ref", "ay_ref", "jx_ref", "jy_ref", "sx_ref", "sy_ref"]
# The order of the child elements of a Generic group in the OSP-IS 1.0.1
# schema (a sequence), for the group types these files use.
SCHEMA_ORDER = [
    "Variable",
    "Generic",
    "Force",
    "Torque",
    "LinearVelocity",
    "AngularVelocity",
    "LinearDisplacement",
    "AngularDisplacement",
    "LinearAcceleration",
]


@pytest.fixture(scope="module")
def systems(fmu_path, mission_path, tmp_path_factory):
    """`make osp`'s outputs: the OSP folder and the SSP archive (and the
    container FMU beside them)."""
    out = tmp_path_factory.mktemp("osp")
    subprocess.run(
        [
            sys.executable,
            "-m",
            "auvtools.osp.make_osp",
            "--fmus",
            str(mission_path),
            fmu_path,
            "--out",
            str(out / "osp"),
            "--ssp",
            str(out / "AuvSystem.ssp"),
            "--container",
            str(out / "AuvSystem.fmu"),
        ],
        check=True,
        cwd=ROOT,
    )
    return out / "osp", out / "AuvSystem.ssp"


def model_variables(fmu):
    return {v.name: v for v in read_model_description(str(fmu)).modelVariables}


def pairing_errors(groups_a, fmu_a, groups_b, fmu_b, name):
    """What is wrong with the pairs connecting group `name` of the two
    files: a name or a unit that differs, a unit other than the FMU's, a
    causality other than output into input, a type that differs."""
    va, vb = model_variables(fmu_a), model_variables(fmu_b)
    errors = []
    for (ra, ua), (rb, ub) in pair_groups(find_group(groups_a, name), find_group(groups_b, name)):
        a, b = va.get(ra), vb.get(rb)
        if a is None or b is None:
            errors.append(f"{ra} -> {rb}: missing from its FMU")
            continue
        if ra != rb:
            errors.append(f"{ra} -> {rb}: names differ")
        if not (ua == a.unit == ub == b.unit):
            errors.append(f"{ra} -> {rb}: units {ua} ({a.unit} in the FMU) and {ub} ({b.unit})")
        if (a.causality, b.causality) != ("output", "input") or a.type != b.type:
            errors.append(f"{ra} -> {rb}: a {a.causality} {a.type} into a {b.causality} {b.type}")
    return errors


def test_the_reference_groups_pair_the_same_names_and_units_from_output_to_input(fmu_path, mission_path):
    """The mission's group reference into the vehicle's: the core's ten
    names (PathSample::FIELDS and SNAP_FIELDS, as the vehicle's model
    description has them) in the same order, each with its FMU's unit on both sides, a
    Real output into a Real input; the nested groups of the same types."""
    mission = variable_groups(OSP / "AuvMission_OspModelDescription.xml")
    auv = variable_groups(OSP / "AuvTracking_OspModelDescription.xml")
    assert pairing_errors(mission, mission_path, auv, fmu_path, "reference") == []
    pairs = pair_groups(mission["reference"], auv["reference"])
    assert sorted(r for (r, _), _ in pairs) == sorted(REFERENCE)
    assert [g.kind for g in mission["reference"].groups] == [g.kind for g in auv["reference"].groups]
    vehicle = model_variables(fmu_path)
    assert {n: vehicle[n].unit for n in REFERENCE} == dict(
        zip(REFERENCE, ["m", "m", "m/s", "m/s", "m/s2", "m/s2", "m/s3", "m/s3", "m/s4", "m/s4"])
    )


@pytest.mark.parametrize("model", ["AuvTracking", "AuvMission"])
def test_every_group_names_variables_of_its_fmu_with_their_units_and_one_causality(fmu_path, mission_path, model):
    """Every ref exists in the FMU, with the unit the FMU declares; the
    variables of a group share one causality (the vehicle's position and
    velocity are outputs, its reference, disturbance and current inputs);
    the children of each group come in the schema's order."""
    fmu = {"AuvTracking": fmu_path, "AuvMission": mission_path}[model]
    variables = model_variables(fmu)
    groups = variable_groups(OSP / f"{model}_OspModelDescription.xml")
    assert read_model_description(str(fmu)).modelName == model
    causalities = {}
    for name, group in groups.items():
        refs = group.flat()
        for ref, unit in refs:
            assert ref in variables, (name, ref)
            assert unit == variables[ref].unit, (name, ref, unit, variables[ref].unit)
        (causalities[name],) = {variables[ref].causality for ref, _ in refs}
    expected = {
        "AuvTracking": {
            "reference": "input",
            "position_3dof": "output",
            "velocity_3dof": "output",
            "disturbance_3dof": "input",
            "current": "input",
        },
        "AuvMission": {"reference": "output", "mission_status": "output"},
    }[model]
    assert causalities == expected
    root = ET.parse(OSP / f"{model}_OspModelDescription.xml").getroot()
    for group in list(root)[0].iter():
        kinds = [re.sub(r"\{.*\}", "", c.tag) for c in group]
        assert kinds == sorted(kinds, key=SCHEMA_ORDER.index), (group.get("name"), kinds)


def test_make_osp_writes_the_folder_and_the_archive_of_the_same_system(fmu_path, mission_path, systems):
    folder, ssp = systems
    assert sorted(p.name for p in folder.iterdir()) == sorted(
        [
            "OspSystemStructure.xml",
            "AuvTracking.fmu",
            "AuvMission.fmu",
            "AuvTracking_OspModelDescription.xml",
            "AuvMission_OspModelDescription.xml",
        ]
    )
    assert (folder / "AuvTracking.fmu").read_bytes() == pathlib.Path(fmu_path).read_bytes()
    structure = system_structure(folder)
    assert structure.step == H and structure.end == STOP
    assert {n: v for n, (_, v) in structure.simulators.items()} == {"mission": {"scenario": 6}, "auv": {"scenario": 9}}
    # The eight connections of the reference, name to name.
    assert sorted(structure.connections) == sorted(("mission", n, "auv", n) for n in REFERENCE)
    with zipfile.ZipFile(ssp) as z:
        assert sorted(z.namelist()) == sorted(
            [
                "SystemStructure.ssd",
                "resources/AuvMission.fmu",
                "resources/AuvTracking.fmu",
                "resources/mission.ssv",
                "resources/auv.ssv",
            ]
        )
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
        ssv = {n: ET.fromstring(z.read(f"resources/{n}.ssv")) for n in ("mission", "auv")}
    ns = make_osp.NAMESPACES
    pairs = sorted(
        (c.get("startElement"), c.get("startConnector"), c.get("endElement"), c.get("endConnector"))
        for c in ssd.iter(f"{{{ns['ssd']}}}Connection")
    )
    assert pairs == sorted(structure.connections)
    for name, root in ssv.items():
        assert root.get("name") == make_osp.PARAMETER_SET
        values = {p.get("name"): int(p[0].get("value")) for p in root.iter(f"{{{ns['ssv']}}}Parameter")}
        assert values == structure.simulators[name][1]
    step = next(ssd.iter(f"{{{ns['osp']}}}FixedStepAlgorithm")).get("baseStepSize")
    assert float(step) == H


def libcosim_run(path, stop=STOP):
    """libcosim's run of an OSP folder or an SSP to `stop`, read every
    EVERY steps: the vehicle's x, y, pos_error and the mission's x_ref,
    y_ref, each an array of a row per sample (from the first step's end)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    path = pathlib.Path(path)
    ex = (
        CosimExecution.from_ssp_file(str(path))
        if path.suffix == ".ssp"
        else CosimExecution.from_osp_config_file(str(path))
    )
    index = {n: ex.slave_index_from_instance_name(n) for n in ("auv", "mission")}
    refs = {n: {v.name.decode(): v.reference for v in ex.slave_variables(i)} for n, i in index.items()}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    reads = {"auv": ["x", "y", "pos_error"], "mission": ["x_ref", "y_ref"]}
    rows = []
    for _ in range(round(stop / H) // EVERY):
        assert ex.step(EVERY)
        rows.append(sum((observer.last_real_values(index[n], [refs[n][v] for v in vs]) for n, vs in reads.items()), []))
    assert ex.status().current_time == round(stop * 1e9)
    rows = np.array(rows)
    return rows[:, :3], rows[:, 3:]


def ecos_run(ssp, stop=STOP):
    """Ecos's run of the SSP with the parameter set `initial`, read as
    libcosim_run is."""
    from ecospy import EcosSimulation

    sim = EcosSimulation(ssp_path=str(ssp), step_size=H)
    assert sim.init(parameter_set=make_osp.PARAMETER_SET)
    assert sim.get_integer("auv::scenario") == 9 and sim.get_integer("mission::scenario") == 6
    rows = []
    for _ in range(round(stop / H) // EVERY):
        sim.step(EVERY)
        rows.append(
            [sim.get_real(f"auv::{n}") for n in ("x", "y", "pos_error")]
            + [sim.get_real(f"mission::{n}") for n in ("x_ref", "y_ref")]
        )
    assert sim.get_time() == pytest.approx(stop, abs=1e-9)
    sim.terminate()
    sim.free()
    rows = np.array(rows)
    return rows[:, :3], rows[:, 3:]


@pytest.fixture(scope="module")
def coupling(systems):
    """The system through FMPy (auvtools.osp.coupling) at the base step, at the
    engines' samples: (vehicle x, y, pos_error), (mission x_ref, y_ref)."""
    folder, _ = systems
    t, out = plot_system.system_run(folder, H)
    return out["auv"][EVERY::EVERY][:, [0, 1, 3]], out["mission"][EVERY::EVERY]


@pytest.fixture(scope="module")
def alone(fmu_path):
    """The vehicle FMU alone on its own survey at the same step and
    samples: x, y, pos_error, x_d, y_d, and whether the sample is past
    SETTLE seconds after the last turn (rbar_d = 0 on the straight legs)."""
    t, values = plot_system.single_run(fmu_path, H)
    t, values = t[EVERY::EVERY], values[EVERY::EVERY]
    return np.c_[values[:, [0, 1, 3, 4, 5]], plot_system.parts(t, values)["settled"]]


def survey_checks(vehicle, mission, alone):
    """The largest distances of the system's run from the vehicle alone,
    m: the vehicle's position over the whole run, and on the straight legs
    SETTLE s past a turn; the mission's reference from the vehicle's own."""
    d = np.hypot(*(vehicle[:, :2] - alone[:, :2]).T)
    settled = alone[:, 5] == 1.0
    return float(d.max()), float(d[settled].max()), float(np.max(np.hypot(*(mission - alone[:, 3:5]).T)))


def test_the_fmpy_coupling_flies_the_survey_as_the_vehicle_alone(coupling, alone):
    """The mission's reference is the vehicle's own survey reference to
    1e-9 m (measured 1.3e-13 m: the mission keeps the clock of libcosim's
    nanoseconds, the vehicle alone that of FMPy's 0.01 s steps); the
    vehicle follows it, its track the vehicle's alone within
    TRACK_BOUND, within SETTLED_BOUND on the straight legs past the turns,
    its position error as small."""
    vehicle, mission = coupling
    track, settled, reference = survey_checks(vehicle, mission, alone)
    print(
        f"coupling vs the vehicle alone: track {track:.3e} m, {settled:.3e} m settled, reference {reference:.3e} m, "
        f"pos_error {vehicle[:, 2].max():.3e} m"
    )
    assert reference <= 1e-9
    assert track <= TRACK_BOUND and settled <= SETTLED_BOUND
    assert vehicle[:, 2].max() <= TRACK_BOUND
    # The six lines of the survey, y = 0 to 100 m, x from 0 to 100 m.
    assert np.min(vehicle[:, 1]) == pytest.approx(0.0, abs=1e-3) and np.max(vehicle[:, 1]) == pytest.approx(
        100.0, abs=1e-3
    )
    assert np.max(vehicle[:, 0]) > 100.0 and np.min(vehicle[:, 0]) < 0.0


@pytest.mark.parametrize("engine", ["libcosim, OSP", "libcosim, SSP", "Ecos, SSP"])
def test_the_engines_run_the_system_as_the_fmpy_coupling(systems, coupling, alone, engine):
    """libcosim from the OSP folder and from the SSP, and Ecos from the
    SSP, against the FMPy coupling (libcosim bit for bit, Ecos within
    1e-6 m) and the vehicle alone (as the coupling), over the whole
    survey."""
    folder, ssp = systems
    run = {
        "libcosim, OSP": lambda: libcosim_run(folder),
        "libcosim, SSP": lambda: libcosim_run(ssp),
        "Ecos, SSP": lambda: ecos_run(ssp),
    }[engine]
    vehicle, mission = run()
    gap = float(np.max(np.abs(np.c_[vehicle, mission] - np.c_[coupling[0], coupling[1]])))
    track, settled, reference = survey_checks(vehicle, mission, alone)
    print(f"{engine}: from the coupling {gap:.3e}, from the vehicle alone {track:.3e} m ({settled:.3e} m settled)")
    # libcosim: bit for bit (the coupling keeps its order and its clock).
    assert gap == 0.0 if engine.startswith("libcosim") else gap <= 1e-6
    assert track <= TRACK_BOUND and settled <= SETTLED_BOUND and reference <= 1e-9


def test_a_connection_in_the_wrong_order_loads_and_runs_but_fails_the_checks(
    fmu_path, mission_path, systems, tmp_path, alone
):
    """x and y swapped in every nested group of the mission's reference:
    the same units, the same counts, so libcosim loads the system and runs
    it, and the vehicle tracks the mirrored survey it is given (its
    position error as small). The pairing check names the swap, and the
    track is tens of metres from the vehicle alone."""
    folder, _ = systems
    wrong = tmp_path / "osp"
    shutil.copytree(folder, wrong)
    path = wrong / "AuvMission_OspModelDescription.xml"
    text = path.read_text()
    for a, b in (
        ("x_ref", "y_ref"),
        ("vx_ref", "vy_ref"),
        ("ax_ref", "ay_ref"),
        ("jx_ref", "jy_ref"),
        ("sx_ref", "sy_ref"),
    ):
        text = (
            text.replace(f'ref="{a}"', 'ref="@"').replace(f'ref="{b}"', f'ref="{a}"').replace('ref="@"', f'ref="{b}"')
        )
    path.write_text(text)
    stop = 200.0
    vehicle, mission = libcosim_run(wrong, stop)
    assert vehicle[:, 2].max() <= TRACK_BOUND
    errors = pairing_errors(
        variable_groups(path),
        mission_path,
        variable_groups(wrong / "AuvTracking_OspModelDescription.xml"),
        fmu_path,
        "reference",
    )
    assert errors == [
        f"{a} -> {b}: names differ"
        for a, b in (
            ("jy_ref", "jx_ref"),
            ("jx_ref", "jy_ref"),
            ("sy_ref", "sx_ref"),
            ("sx_ref", "sy_ref"),
            ("vy_ref", "vx_ref"),
            ("vx_ref", "vy_ref"),
            ("y_ref", "x_ref"),
            ("x_ref", "y_ref"),
            ("ay_ref", "ax_ref"),
            ("ax_ref", "ay_ref"),
        )
    ]
    track, _, _ = survey_checks(vehicle, mission, alone[: len(vehicle)])
    print(f"swapped x and y: track {track:.1f} m from the vehicle alone")
    assert track > 10.0


def test_the_error_grows_with_the_step_size_second_order_in_the_turns(systems, fmu_path):
    """The system at communication steps of 0.01, 0.05 and 0.1 s against the
    vehicle alone at 0.01 s (docs/system.md, "The step size"): in the turns
    the distance grows as the square of the step (measured 1.21e-6,
    2.72e-5, 1.23e-4 m; the cubic's grew as the step, 2.40e-4, 1.22e-3,
    2.50e-3 m), in the start from rest as its cube (1.7e-11, 2.1e-9,
    1.7e-8 m)."""
    folder, _ = systems
    gaps, masks, _ = plot_system.step_study(folder, fmu_path)
    worst = {part: {h: float(d[m].max()) for h, (_, d) in gaps.items()} for part, m in masks.items()}
    print(worst)
    turns, start = worst["turns"], worst["start"]
    assert turns[0.01] <= TRACK_BOUND
    assert 18.0 < turns[0.05] / turns[0.01] < 32.0 and 70.0 < turns[0.1] / turns[0.01] < 130.0
    assert 80.0 < start[0.05] / start[0.01] < 200.0 and 500.0 < start[0.1] / start[0.01] < 2000.0
    assert worst["settled"][0.01] <= SETTLED_BOUND


@pytest.mark.parametrize("scenario,settled", [("circle", 61.0), ("sinusoid", 63.0)])
def test_after_the_paper_references_jump(systems, fmu_path, mission_path, scenario, settled):
    """The paper's circle and sinusoid (500 s) from the mission FMU: at 50
    s, the end of the acceleration phase, the circle's acceleration jumps
    and the sinusoid's velocity (its heading, by 17.7 deg), which the
    vehicle learns at the next communication point. Before 50 s the track
    is the vehicle alone's to 1e-13 m; from 50 s to `settled` within 1e-3
    m (measured 9.0e-5 m on the circle, 4.5e-4 m on the sinusoid), then
    within 1e-5 m (8.4e-6 m on the circle from 61 s, below 1e-5 m on the
    sinusoid from 62.5 s; the snap changes neither: these are the jump's
    transients, 1.0e-7 m and 3.0e-8 m from 100 s on)."""
    folder, _ = systems
    number = selectors(mission_path).value("scenario", scenario)
    t, out = plot_system.system_run(folder, H, 500.0, mission={"scenario": number})
    _, alone = plot_system.single_run(fmu_path, H, 500.0, scenario=scenario)
    d = plot_system.distance(out["auv"], alone)
    parts = {
        "before": d[t < 50.0].max(),
        "jump": d[(t >= 50.0) & (t < settled)].max(),
        "after": d[t >= settled].max(),
        "late": d[t >= 100.0].max(),
    }
    print(scenario, {k: f"{v:.2e}" for k, v in parts.items()})
    assert parts["before"] <= 1e-13 and parts["jump"] <= 1e-3 and parts["after"] <= 1e-5
    assert parts["late"] <= 1e-6


def test_a_sequential_coupling_sends_the_reference_a_step_late(systems, fmu_path, alone):
    """Gauss-Seidel, the mission stepped first and its outputs passed on
    at once, sends the vehicle stepping from t the reference at t + h: on
    the first line, at 1 m/s, the track is a step's 0.01 m ahead of the
    vehicle alone's; libcosim's and Ecos's order (Jacobi) keeps it within
    the bounds above."""
    folder, _ = systems
    t, out = plot_system.system_run(folder, H, 150.0, sequential=True)
    track = plot_system.distance(out["auv"][EVERY::EVERY], alone[: len(t) // EVERY])
    line = (t[EVERY::EVERY] > 70.0) & (t[EVERY::EVERY] < 150.0)
    print(f"sequential: {track[line].min():.4e} to {track[line].max():.4e} m on the first line")
    assert track[line] == pytest.approx(0.01, abs=1e-5)


def test_fmucontainer_joins_the_system_into_one_fmu_that_fmpy_runs(systems, coupling):
    """dist/AuvSystem.fmu (fmucontainer, parallel mode): one FMU whose
    outputs are the groups' (`auv.x`, `mission.x_ref`, ...) and whose inputs
    the vehicle's unconnected groups (`auv.tau_dis_u`, ...). Through FMPy
    over the whole survey it is the coupling's run within 1e-6 m (measured
    1.6e-13 m: FMPy steps it by 0.01 s where the coupling counts libcosim's
    nanoseconds), and a disturbance set on its input `auv.tau_dis_v` moves
    the vehicle as the same disturbance set on the vehicle in the
    coupling does."""
    folder, _ = systems
    box = folder.parent / "AuvSystem.fmu"
    names = ["auv.x", "auv.y", "mission.x_ref", "mission.y_ref"]
    md = read_model_description(str(box))
    causality = {v.name: v.causality for v in md.modelVariables}
    assert {n: causality[n] for n in names + ["auv.tau_dis_v", "auv.current_speed"]} == {
        **dict.fromkeys(names, "output"),
        "auv.tau_dis_v": "input",
        "auv.current_speed": "input",
    }

    def run(start, stop):
        s = Session(str(box), name="box")
        try:
            s.start(start)
            values, done = record(s, names, round(stop / H), H)
        finally:
            s.close()
        assert done == round(stop / H)
        return values[EVERY::EVERY]

    got = run({}, STOP)
    gap = float(np.max(np.abs(got - np.c_[coupling[0][:, :2], coupling[1]])))
    print(f"container: {gap:.3e} from the coupling")
    assert gap <= 1e-6
    stop = 200.0
    pushed = run({"auv.tau_dis_v": 5.0}, stop)
    c = Coupling.from_osp(folder)
    c.start_values["auv"] = {**c.start_values["auv"], "tau_dis_v": 5.0}
    try:
        c.initialize()
        ref = c.run(round(stop / H), H, {"auv": ["x", "y"]})["auv"][EVERY::EVERY]
    finally:
        c.close()
    moved = float(np.max(np.hypot(*(pushed[:, :2] - got[: len(pushed), :2]).T)))
    print(
        f"container with tau_dis_v = 5 N: {moved:.3f} m from without, "
        f"{np.max(np.abs(pushed[:, :2] - ref)):.3e} from the coupling with it"
    )
    assert moved > 0.01
    assert np.max(np.abs(pushed[:, :2] - ref)) <= 1e-6


def test_the_fmi3_terminals_hold_the_variables_of_the_groups_of_the_same_names():
    """The FMI 3.0 FMU's terminals (modelDescription/fmi3/terminalsAndIcons.xml)
    are the vehicle's OSP variable groups under FMI 3.0: the same names,
    each holding the same variables (a terminal matches its members by
    name, so their order is free)."""
    terminals = ET.parse(ROOT / "modelDescription" / "fmi3" / "terminalsAndIcons.xml").getroot()
    members = {
        t.get("name"): {m.get("variableName") for m in t.iter("TerminalMemberVariable")}
        for t in terminals.iter("Terminal")
    }
    groups = variable_groups(OSP / "AuvTracking_OspModelDescription.xml")
    assert members == {name: {ref for ref, _ in g.flat()} for name, g in groups.items()}
