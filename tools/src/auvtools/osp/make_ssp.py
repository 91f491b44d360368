"""Packages the SSP example of ssp/ with the FMU into an .ssp archive.

    .venv/bin/python -m auvtools.osp.make_ssp --fmu dist/AuvTracking.fmu --out dist/AuvTracking.ssp

The archive (SSP 1.0, a zip) holds

- SystemStructure.ssd: the system, one component `auv` of
  resources/AuvTracking.fmu, with the four parameter sets bound
  (circle, circle_disturbed, sinusoid, sinusoid_disturbed);
- resources/AuvTracking.fmu and resources/<case>.ssv;
- <case>.ssd for each case: variants of the system (SSP allows further SSD
  files in the root) whose only parameter binding is that case. libcosim's
  C API, and so libcosimpy, applies the first binding of a component and
  cannot choose a parameter set by name; loading a variant chooses the case
  there. Ecos chooses by name (`init(parameter_set=...)`, `ecos simulate
  --parameterSet`).
"""

import argparse
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

from auvtools.paths import ROOT

SOURCE = ROOT / "ssp"
NAMESPACES = {
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
    "osp": "http://opensimulationplatform.com/SSP/OSPAnnotations",
}
for prefix, uri in NAMESPACES.items():
    ET.register_namespace(prefix, uri)


def parameter_sets(ssd_text):
    """(binding source, parameter set name) of each ParameterBinding, in order."""
    root = ET.fromstring(ssd_text)
    out = []
    for binding in root.iter(f"{{{NAMESPACES['ssd']}}}ParameterBinding"):
        source = binding.get("source")
        name = ET.parse(SOURCE / source).getroot().get("name")
        out.append((source, name))
    return out


def variant(ssd_text, keep):
    """The system of `ssd_text` with only the ParameterBinding of `keep`."""
    root = ET.fromstring(ssd_text)
    for bindings in root.iter(f"{{{NAMESPACES['ssd']}}}ParameterBindings"):
        for binding in list(bindings):
            if binding.get("source") != keep:
                bindings.remove(binding)
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def build(fmu, out):
    ssd = (SOURCE / "SystemStructure.ssd").read_text()
    sets = parameter_sets(ssd)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for source, name in sets:
            if pathlib.PurePosixPath(source).stem != name:
                raise SystemExit(f"{source}: parameter set {name!r} should be named as its file")
            z.write(SOURCE / source, source)
            z.writestr(f"{name}.ssd", variant(ssd, source))
        z.write(fmu, "resources/AuvTracking.fmu")
    return [name for _, name in sets]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=str(ROOT / "dist" / "AuvTracking.fmu"))
    ap.add_argument("--out", default=str(ROOT / "dist" / "AuvTracking.ssp"))
    args = ap.parse_args()
    names = build(pathlib.Path(args.fmu), pathlib.Path(args.out))
    print(f"wrote {args.out}: parameter sets {', '.join(names)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
