"""The OSP files of a system read as libcosim reads them: the variable
groups of an `<modelName>_OspModelDescription.xml` (OSP-IS 1.0.1), the
pairing of two groups by position that a `<VariableGroupConnection>`
makes, and an `OspSystemStructure.xml` (its simulators, their initial
values, its connections, its step and end time).

libcosim pairs the nested groups of two connected groups by their
position, recursively, then the variables directly in each group by
their position; it refuses only groups whose counts differ, and checks
neither names nor units nor group types (docs/system.md). `pair_groups`
does the same, so that a test can check what libcosim leaves unchecked.
"""

import dataclasses
import pathlib
import xml.etree.ElementTree as ET

MODEL_NS = "https://open-simulation-platform.com/OspModelDescription/1.0.1"
SYSTEM_NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"


@dataclasses.dataclass
class Group:
    """A variable group: its name, its type (the element's tag, "Generic",
    "LinearVelocity", ...), its own variables as (ref, unit) in order
    (unit None where the file gives none), and its nested groups in order."""

    name: str
    kind: str
    variables: list
    groups: list

    def find(self, name):
        """This group or the first nested group named `name`, depth first
        (libcosim finds a nested group by name alone); None if none is."""
        if self.name == name:
            return self
        for g in self.groups:
            found = g.find(name)
            if found is not None:
                return found
        return None

    def flat(self):
        """Every (ref, unit) of the group and its nested groups, in the
        order `pair_groups` pairs them."""
        out = []
        for g in self.groups:
            out += g.flat()
        return out + list(self.variables)


def _group(element):
    kind = element.tag.removeprefix(f"{{{MODEL_NS}}}")
    variables, groups = [], []
    for child in element:
        if child.tag == f"{{{MODEL_NS}}}Variable":
            variables.append((child.get("ref"), child.get("unit")))
        else:
            groups.append(_group(child))
    return Group(element.get("name"), kind, variables, groups)


def variable_groups(path):
    """The top-level groups of an OspModelDescription file, {name: Group}
    in the file's order."""
    root = ET.parse(path).getroot()
    if root.tag != f"{{{MODEL_NS}}}OspModelDescription":
        raise ValueError(f"{path}: the root is {root.tag}, not an OspModelDescription of namespace {MODEL_NS}")
    groups = root.find(f"{{{MODEL_NS}}}VariableGroups")
    return {g.name: g for g in map(_group, [] if groups is None else groups)}


def find_group(groups, name):
    """The group `name` among `groups` ({name: Group}) or nested in one of
    them; a KeyError naming the group if there is none."""
    for g in groups.values():
        found = g.find(name)
        if found is not None:
            return found
    raise KeyError(f"no variable group {name!r} (top-level groups: {', '.join(groups)})")


def pair_groups(a, b):
    """The (variable of `a`, variable of `b`) pairs, each variable a
    (ref, unit), that connecting groups `a` and `b` makes: nested groups
    by position, recursively, then variables by position. A ValueError
    naming both groups where the counts differ, as libcosim refuses."""
    if len(a.groups) != len(b.groups):
        raise ValueError(f"groups {a.name!r} and {b.name!r} hold {len(a.groups)} and {len(b.groups)} nested groups")
    pairs = []
    for ga, gb in zip(a.groups, b.groups):
        pairs += pair_groups(ga, gb)
    if len(a.variables) != len(b.variables):
        raise ValueError(f"groups {a.name!r} and {b.name!r} hold {len(a.variables)} and {len(b.variables)} variables")
    return pairs + list(zip(a.variables, b.variables))


@dataclasses.dataclass
class SystemStructure:
    """An OspSystemStructure.xml: `simulators` {name: (FMU path, {variable:
    initial value})} in the file's order, `connections` [(simulator,
    variable, simulator, variable)] (variable pairs, group connections
    expanded through the simulators' OspModelDescription files, in
    neither direction: libcosim takes the output as the source),
    `step` (s), `start` and `end` (s, end None if the file has none)."""

    simulators: dict
    connections: list
    step: float
    start: float
    end: float | None


_TYPES = {"Real": float, "Integer": int, "String": str, "Boolean": lambda s: s.strip().lower() in ("true", "1")}


def _text(root, tag):
    e = root.find(f"{{{SYSTEM_NS}}}{tag}")
    return None if e is None else float(e.text)


def model_description_beside(fmu, config_dir):
    """The OspModelDescription file of `fmu` where libcosim looks for it:
    `<modelName>_OspModelDescription.xml` next to the FMU, else next to the
    configuration; a FileNotFoundError naming both places."""
    from fmpy import read_model_description

    name = f"{read_model_description(str(fmu)).modelName}_OspModelDescription.xml"
    for place in (pathlib.Path(fmu).parent, pathlib.Path(config_dir)):
        if (place / name).exists():
            return place / name
    raise FileNotFoundError(f"{name} is neither next to {fmu} nor in {config_dir}")


def _config(path):
    path = pathlib.Path(path)
    return path / "OspSystemStructure.xml" if path.is_dir() else path


def simulators(path):
    """The simulators of the OspSystemStructure.xml at `path` (a file, or
    the folder holding one): {name: (FMU path resolved from its folder,
    {variable: initial value})} in the file's order."""
    path = _config(path)
    ns = f"{{{SYSTEM_NS}}}"
    out = {}
    for sim in ET.parse(path).getroot().iter(f"{ns}Simulator"):
        values = {}
        for iv in sim.iter(f"{ns}InitialValue"):
            (typed,) = list(iv)
            values[iv.get("variable")] = _TYPES[typed.tag.removeprefix(ns)](typed.get("value"))
        out[sim.get("name")] = (path.parent / sim.get("source"), values)
    return out


def system_structure(path):
    """The OspSystemStructure.xml at `path` (a file, or the folder holding
    one) with its FMUs, which its group connections need."""
    path = _config(path)
    root = ET.parse(path).getroot()
    ns = f"{{{SYSTEM_NS}}}"
    simulators_ = simulators(path)
    connections = []
    for c in root.iter(f"{ns}VariableConnection"):
        (a, b) = c.findall(f"{ns}Variable")
        connections.append((a.get("simulator"), a.get("name"), b.get("simulator"), b.get("name")))
    for c in root.iter(f"{ns}VariableGroupConnection"):
        (a, b) = c.findall(f"{ns}VariableGroup")
        ga, gb = (
            find_group(
                variable_groups(model_description_beside(simulators_[e.get("simulator")][0], path.parent)),
                e.get("name"),
            )
            for e in (a, b)
        )
        for (ra, _), (rb, _) in pair_groups(ga, gb):
            connections.append((a.get("simulator"), ra, b.get("simulator"), rb))
    step = _text(root, "BaseStepSize")
    if step is None:
        raise ValueError(f"{path}: no BaseStepSize")
    return SystemStructure(simulators_, connections, step, _text(root, "StartTime") or 0.0, _text(root, "EndTime"))
