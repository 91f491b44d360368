"""Writes the two-FMU system of osp/ for the OSP engines: the folder that
libcosim runs, and the same system as an SSP archive for Ecos.

    .venv/bin/python -m auvtools.osp.make_osp --fmus dist/AuvMission.fmu dist/AuvTracking.fmu \\
        --out dist/osp --ssp dist/AuvSystem.ssp

- `--out` (dist/osp/): osp/OspSystemStructure.xml, the FMUs it names and
  their `<modelName>_OspModelDescription.xml` side by side, where libcosim
  looks for them (`cosim run dist/osp`, libcosimpy's
  `CosimExecution.from_osp_config_file`).
- `--container` (dist/AuvSystem.fmu): the system joined into one FMI 2.0
  co-simulation FMU by the FMU Manipulation Toolbox's `fmucontainer`,
  which FMPy runs as one FMU: the same connections and initial values at
  the base step, the variables of the output groups as its outputs and
  those of the unconnected input groups as its inputs, named
  `<instance>.<variable>` (`auv.x`, `auv.tau_dis_u`).
- `--ssp` (dist/AuvSystem.ssp, SSP 1.0): the system written from the same
  files: a component per simulator (resources/<FMU>), a connector for each
  variable of its variable groups and each initial value, the group
  connections expanded into the variable pairs libcosim makes, and each
  component's initial values as its parameter set `initial`
  (resources/<component>.ssv), the first and only binding, which libcosim
  applies and Ecos applies by name (`init(parameter_set="initial")`). The
  experiment's times and base step are the OspSystemStructure's.
"""

import argparse
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile

from fmpy import read_model_description

from auvtools.osp.make_ssp import NAMESPACES
from auvtools.osp.structure import model_description_beside, simulators, system_structure, variable_groups
from auvtools.paths import ROOT

SOURCE = ROOT / "osp"
PARAMETER_SET = "initial"
SSC, SSD, SSV, OSP = (f"{{{NAMESPACES[k]}}}" for k in ("ssc", "ssd", "ssv", "osp"))


def write_folder(fmus, out):
    """Copies osp/'s system and the FMUs it names (from `fmus`, matched by
    file name) with their OspModelDescription files into `out`."""
    by_name = {pathlib.Path(f).name: pathlib.Path(f) for f in fmus}
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    shutil.copy(SOURCE / "OspSystemStructure.xml", out)
    for name, (source, _) in simulators(SOURCE).items():
        if source.name not in by_name:
            raise SystemExit(f"simulator {name} runs {source.name}, which is not among --fmus ({', '.join(by_name)})")
        shutil.copy(by_name[source.name], out / source.name)
        shutil.copy(model_description_beside(by_name[source.name], SOURCE), out)
    return system_structure(out)


def _typed(parent, ns, kind, value=None):
    e = ET.SubElement(parent, f"{ns}{kind}")
    if value is not None:
        e.set(
            "value",
            str(value).lower() if isinstance(value, bool) else repr(value) if isinstance(value, float) else str(value),
        )
    return e


def _connectors(fmu, groups, initial):
    """(name, kind, type) of each connector of a component: its initial
    values as parameters, then the variables of its variable groups, in
    order, with the model description's causality and type."""
    variables = {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    names = list(initial) + [ref for g in groups.values() for ref, _ in g.flat() if ref not in initial]
    out = []
    for name in names:
        v = variables.get(name)
        if v is None:
            raise SystemExit(f"{fmu.name} has no variable {name!r}, which osp/ names")
        kind = "parameter" if name in initial else v.causality
        out.append((name, kind, v.type))
    return out


def ssd_text(structure, folder):
    """The SSD of the system in `structure`, FMUs as resources/<file>."""
    root = ET.Element(f"{SSD}SystemStructureDescription", {"name": "AuvSystem", "version": "1.0"})
    system = ET.SubElement(
        root,
        f"{SSD}System",
        {
            "name": "AuvSystem",
            "description": "the survey mission flown by the vehicle: the mission FMU's reference into the vehicle FMU",
        },
    )
    elements = ET.SubElement(system, f"{SSD}Elements")
    for name, (fmu, initial) in structure.simulators.items():
        component = ET.SubElement(
            elements,
            f"{SSD}Component",
            {"name": name, "source": f"resources/{fmu.name}", "type": "application/x-fmu-sharedlibrary"},
        )
        connectors = ET.SubElement(component, f"{SSD}Connectors")
        groups = variable_groups(model_description_beside(fmu, folder))
        for cname, kind, vtype in _connectors(fmu, groups, initial):
            c = ET.SubElement(connectors, f"{SSD}Connector", {"name": cname, "kind": kind})
            _typed(c, SSC, vtype)
        if initial:
            bindings = ET.SubElement(component, f"{SSD}ParameterBindings")
            ET.SubElement(bindings, f"{SSD}ParameterBinding", {"source": f"resources/{name}.ssv"})
    connections = ET.SubElement(system, f"{SSD}Connections")
    for a, va, b, vb in structure.connections:
        outputs = {
            v.name
            for v in read_model_description(str(structure.simulators[a][0])).modelVariables
            if v.causality == "output"
        }
        if va not in outputs:
            a, va, b, vb = b, vb, a, va
        ET.SubElement(
            connections,
            f"{SSD}Connection",
            {"startElement": a, "startConnector": va, "endElement": b, "endConnector": vb},
        )
    experiment = ET.SubElement(root, f"{SSD}DefaultExperiment", {"startTime": repr(structure.start)})
    if structure.end is not None:
        experiment.set("stopTime", repr(structure.end))
    annotations = ET.SubElement(experiment, f"{SSD}Annotations")
    annotation = ET.SubElement(annotations, f"{SSC}Annotation", {"type": "com.opensimulationplatform"})
    algorithm = ET.SubElement(annotation, f"{OSP}Algorithm")
    ET.SubElement(algorithm, f"{OSP}FixedStepAlgorithm", {"baseStepSize": repr(structure.step)})
    return _document(root)


def ssv_text(fmu, initial):
    """The parameter set `initial` of a component: its initial values,
    typed as its model description declares them."""
    types = {v.name: v.type for v in read_model_description(str(fmu)).modelVariables}
    root = ET.Element(f"{SSV}ParameterSet", {"version": "1.0", "name": PARAMETER_SET})
    parameters = ET.SubElement(root, f"{SSV}Parameters")
    for name, value in initial.items():
        p = ET.SubElement(parameters, f"{SSV}Parameter", {"name": name})
        _typed(p, SSV, types[name], value)
    return _document(root)


def _document(root):
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_ssp(structure, folder, out):
    """The archive of the system in `structure` (read from `folder`)."""
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd_text(structure, folder))
        for name, (fmu, initial) in structure.simulators.items():
            z.write(fmu, f"resources/{fmu.name}")
            if initial:
                z.writestr(f"resources/{name}.ssv", ssv_text(fmu, initial))


def container_description(structure, folder):
    """fmucontainer's JSON description of the system in `structure` (read
    from `folder`): the FMUs by file name, the connections as links, the
    initial values as start values, the variables of the output groups as
    outputs and those of the input groups left unconnected as inputs."""
    fmu = {name: source.name for name, (source, _) in structure.simulators.items()}
    links, connected = [], set()
    for a, va, b, vb in structure.connections:
        outputs = {
            v.name
            for v in read_model_description(str(structure.simulators[a][0])).modelVariables
            if v.causality == "output"
        }
        if va not in outputs:
            a, va, b, vb = b, vb, a, va
        links.append([fmu[a], va, fmu[b], vb])
        connected.add((b, vb))
    inputs, outputs = [], []
    for name, (source, _) in structure.simulators.items():
        causality = {v.name: v.causality for v in read_model_description(str(source)).modelVariables}
        for group in variable_groups(model_description_beside(source, folder)).values():
            for ref, _ in group.flat():
                if causality[ref] == "output":
                    outputs.append([fmu[name], ref, f"{name}.{ref}"])
                elif causality[ref] == "input" and (name, ref) not in connected:
                    inputs.append([f"{name}.{ref}", fmu[name], ref])
    start = [
        [fmu[name], variable, value]
        for name, (_, values) in structure.simulators.items()
        for variable, value in values.items()
    ]
    return {
        "name": "AuvSystem.fmu",
        "step_size": structure.step,
        "auto_link": False,
        "auto_input": False,
        "auto_output": False,
        "fmu": list(fmu.values()),
        "link": links,
        "input": inputs,
        "output": outputs,
        "start": start,
    }


def write_container(structure, folder, out):
    """The container FMU of the system, built by fmucontainer (the
    virtualenv's, beside this Python) in a scratch folder."""
    tool = pathlib.Path(sys.executable).parent / "fmucontainer"
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        for source, _ in structure.simulators.values():
            shutil.copy(source, scratch)
        (scratch / "AuvSystem.json").write_text(json.dumps(container_description(structure, folder), indent=1))
        run = subprocess.run(
            [str(tool), "-container", "AuvSystem.json", "-fmu-directory", str(scratch)],
            cwd=scratch,
            capture_output=True,
            text=True,
        )
        built = scratch / "AuvSystem.fmu"
        if run.returncode != 0 or not built.exists():
            raise SystemExit(f"fmucontainer failed ({run.returncode}):\n{run.stdout}{run.stderr}")
        out.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(built, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument(
        "--fmus", nargs="+", default=[str(ROOT / "dist" / "AuvMission.fmu"), str(ROOT / "dist" / "AuvTracking.fmu")]
    )
    ap.add_argument("--out", default=str(ROOT / "dist" / "osp"))
    ap.add_argument("--ssp", default=str(ROOT / "dist" / "AuvSystem.ssp"))
    ap.add_argument("--container", default=str(ROOT / "dist" / "AuvSystem.fmu"))
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    structure = write_folder(args.fmus, out)
    write_ssp(structure, out, pathlib.Path(args.ssp))
    write_container(structure, out, pathlib.Path(args.container))
    print(
        f"wrote {out}/ ({', '.join(sorted(p.name for p in out.iterdir()))}), {args.ssp} and {args.container}: "
        f"{len(structure.simulators)} FMUs, {len(structure.connections)} connections"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
