"""The FMU as the tools built on the FMI Library (libcosim, OMSimulator,
PyFMI) read it: with both interfaces. The FMI Library reads the interface
elements in the order of the standard's schema and skips a <ModelExchange>
that follows <CoSimulation> ("XML element 'ModelExchange' cannot be placed
after element 'CoSimulation', skipping"); such a tool then sees a
co-simulation FMU only.

The FMI Library here is the one linked into libcosimpy's libcosimc: its own
reading (fmi2_import_get_fmu_kind and the model identifiers, through
ctypes), and libcosim's log when it loads the FMU as a local slave. Both
run in a subprocess, so that the log on stderr is the process's own and a
crash in the C library fails the test instead of ending pytest. The same
probe of a copy of the FMU with the elements in the other order shows that
the check can fail."""

import json
import re
import subprocess
import sys
import zipfile

import pytest
from fmpy import read_model_description

SKIPPED = "XML element 'ModelExchange' cannot be placed after element 'CoSimulation', skipping"
FMI2_CS, FMI2_ME_AND_CS = 2, 3  # fmi2_fmu_kind_enu_t

PROBE = r"""
import ctypes, json, pathlib, sys, tempfile, zipfile
import libcosimpy
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimSlave import CosimLocalSlave

fmu_path = sys.argv[1]
lib = ctypes.CDLL(str(pathlib.Path(libcosimpy.__file__).parent / "libcosimc" / "libcosimc.so"))
P = ctypes.c_void_p
for name, restype, argtypes in [
    ("jm_get_default_callbacks", P, []),
    ("fmi_import_allocate_context", P, [P]),
    ("fmi2_import_parse_xml", P, [P, ctypes.c_char_p, P]),
    ("fmi2_import_get_fmu_kind", ctypes.c_int, [P]),
    ("fmi2_import_get_model_identifier_ME", ctypes.c_char_p, [P]),
    ("fmi2_import_get_model_identifier_CS", ctypes.c_char_p, [P]),
    ("fmi2_import_free", None, [P]),
    ("fmi_import_free_context", None, [P]),
]:
    getattr(lib, name).restype = restype
    getattr(lib, name).argtypes = argtypes

# The FMI Library's own reading of the unpacked model description.
with tempfile.TemporaryDirectory() as unpacked:
    zipfile.ZipFile(fmu_path).extractall(unpacked)
    context = lib.fmi_import_allocate_context(lib.jm_get_default_callbacks())
    fmu = lib.fmi2_import_parse_xml(context, unpacked.encode(), None)
    assert fmu, "the FMI Library cannot parse the model description"
    out = {
        "kind": lib.fmi2_import_get_fmu_kind(fmu),
        "me": (lib.fmi2_import_get_model_identifier_ME(fmu) or b"").decode(),
        "cs": (lib.fmi2_import_get_model_identifier_CS(fmu) or b"").decode(),
    }
    lib.fmi2_import_free(fmu)
    lib.fmi_import_free_context(context)

# libcosim loading it, logging warnings and errors to stderr.
log_output_level(CosimLogLevel.WARNING)
execution = CosimExecution.from_step_size(10_000_000)
slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="auv"))
out["variables"] = len(execution.slave_variables(slave))
print(json.dumps(out))
"""


def probe(fmu_path):
    """What the FMI Library and libcosim make of `fmu_path`: the probe's
    answers, and the log it wrote to stderr."""
    pytest.importorskip("libcosimpy")
    run = subprocess.run([sys.executable, "-c", PROBE, str(fmu_path)], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout.strip().splitlines()[-1]), run.stderr


@pytest.fixture(scope="module")
def packaged(fmu_path):
    return probe(fmu_path)


def test_the_fmi_library_reads_both_interfaces(packaged, fmu_path):
    found, log = packaged
    assert found["kind"] == FMI2_ME_AND_CS, log
    assert found["me"] == found["cs"] == read_model_description(fmu_path).coSimulation.modelIdentifier


def test_libcosim_loads_it_without_skipping_or_errors(packaged, fmu_path):
    found, log = packaged
    assert SKIPPED not in log
    # Neither the FMI Library ("[ERROR]") nor libcosim ("[error]") reports one.
    assert not re.search(r"\[error\]", log, re.IGNORECASE), log
    assert found["variables"] == len(read_model_description(fmu_path).modelVariables)


def test_the_probe_sees_a_model_exchange_after_co_simulation_skipped(fmu_path, tmp_path):
    """The elements in the order the FMU once had: the same probe finds the
    skip and a co-simulation FMU only, so the tests above can fail."""
    with zipfile.ZipFile(fmu_path) as z:
        files = {name: z.read(name) for name in z.namelist()}
    xml = files["modelDescription.xml"].decode()
    me = re.search(r"  <ModelExchange\n.*?/>\n", xml, re.DOTALL).group(0)
    cs = re.search(r"  <CoSimulation\n.*?/>\n", xml, re.DOTALL).group(0)
    assert xml.index(me) < xml.index(cs)
    swapped = tmp_path / "swapped.fmu"
    with zipfile.ZipFile(swapped, "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            if name == "modelDescription.xml":
                data = xml.replace(me, "").replace(cs, cs + me).encode()
            z.writestr(name, data)
    found, log = probe(swapped)
    assert found["kind"] == FMI2_CS and found["me"] == ""
    assert SKIPPED in log
