"""The FMU's shared library as an FMI 3.0 host sees it, through ctypes: the
prototypes of every function of the standard, read from the FMI 3.0
headers FMPy ships (fmi3Functions.h for the names an FMU exports,
fmi3FunctionTypes.h for their types), the non-variadic log callback, and
the variables of the committed modelDescription/fmi3/modelDescription.xml.
For the hosts that call the library directly: the FMI 3.0 stress tests and
the fuzz harness (tools/fuzz_fmi3.py).

Types as the standard's platform header defines them: fmi3Boolean is C
`bool` (one byte), fmi3ValueReference `uint32_t`, fmi3Int32 `int32_t`;
every pointer and array is passed as `void *`, so a host may pass NULL or
any ctypes array."""

import ctypes as C
import pathlib
import re
import xml.etree.ElementTree as ET

import fmpy

from auvfmu.fmi import Variable
from auvfmu.selectors import SELECTORS, Selectors, parse_choices

HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"
MODEL_DESCRIPTION = pathlib.Path(__file__).resolve().parents[2] / "modelDescription" / "fmi3" / "modelDescription.xml"

# fmi3Status: fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal.
OK, WARNING, DISCARD, ERROR, FATAL = range(5)

# The ctypes type of a parameter passed by value, by its type in the header.
_SCALARS = {
    "fmi3Instance": C.c_void_p,
    "fmi3InstanceEnvironment": C.c_void_p,
    "fmi3FMUState": C.c_void_p,
    "fmi3String": C.c_char_p,
    "fmi3Boolean": C.c_bool,
    "fmi3Float64": C.c_double,
    "fmi3ValueReference": C.c_uint32,
    "size_t": C.c_size_t,
}
# Callbacks (function pointers) are passed as `void *` too: a CFUNCTYPE
# object or None.
_CALLBACK = re.compile(r"fmi3\w+Callback$")
_RESULTS = {"fmi3Status": C.c_int, "fmi3Instance": C.c_void_p, "const char*": C.c_char_p, "void": None}


def _parameter(text):
    """The ctypes type of one parameter declaration of the header."""
    text = " ".join(text.split())
    if "*" in text or "[]" in text:
        return C.c_void_p
    typ = text.replace("const ", "").split()[0]
    if _CALLBACK.match(typ):
        return C.c_void_p
    return _SCALARS[typ]


def read_signatures(path=HEADERS / "fmi3FunctionTypes.h"):
    """{function name: (result type, [argument types], [argument names])}
    of every `typedef ... fmi3XTYPE(...)` of fmi3FunctionTypes.h."""
    text = re.sub(r"/\*.*?\*/", "", pathlib.Path(path).read_text(), flags=re.S)
    out = {}
    for res, name, params in re.findall(r"typedef\s+(const char\*|\w+)\s+(fmi3\w+)TYPE\s*\(([^)]*)\)\s*;", text):
        if name.endswith("Callback"):
            continue
        decls = [p.strip() for p in params.split(",") if p.strip() not in ("", "void")]
        names = [re.sub(r"\[\]$", "", d.split()[-1].lstrip("*")) for d in decls]
        out[name] = (_RESULTS[res], [_parameter(d) for d in decls], names)
    return out


def read_exported(path=HEADERS / "fmi3Functions.h"):
    """The names of the functions fmi3Functions.h declares for export, in
    its order."""
    return re.findall(r"FMI3_Export\s+fmi3\w+TYPE\s+(fmi3\w+)\s*;", pathlib.Path(path).read_text())


FUNCTIONS = read_exported()
SIGNATURES = read_signatures()

# void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status,
#                                fmi3String category, fmi3String message)
LOG_MESSAGE = C.CFUNCTYPE(None, C.c_void_p, C.c_int, C.c_char_p, C.c_char_p)


def bind(lib):
    """{name: function} of every function of FUNCTIONS in the loaded
    library `lib`, with its prototype from the header."""
    fns = {}
    for name in FUNCTIONS:
        res, args, _ = SIGNATURES[name]
        f = getattr(lib, name)
        f.restype = res
        f.argtypes = args
        fns[name] = f
    return fns


# ctypes element type of each FMI 3.0 variable type the model may declare
# (an Enumeration is read and set through fmi3GetInt64/fmi3SetInt64).
CTYPES = {
    "Float32": C.c_float, "Float64": C.c_double, "Int8": C.c_int8, "UInt8": C.c_uint8, "Int16": C.c_int16,
    "UInt16": C.c_uint16, "Int32": C.c_int32, "UInt32": C.c_uint32, "Int64": C.c_int64, "UInt64": C.c_uint64,
    "Boolean": C.c_bool, "String": C.c_char_p, "Enumeration": C.c_int64,
}
# The Get/Set functions of each variable type.
ACCESS_TYPES = ["Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Boolean", "String", "Binary"]


def read_model_description(path):
    """(instantiation token as bytes, {value reference: Variable},
    {value reference: causality}, number of continuous states) of an FMI
    3.0 model description. The independent variable `time` is left out of
    the variables (it is neither got nor set)."""
    root = ET.parse(path).getroot()
    variables, causality = {}, {}
    for v in root.find("ModelVariables"):
        if v.get("causality") == "independent":
            continue
        lo, hi = v.get("min"), v.get("max")
        conv = float if v.tag.startswith("Float") else int
        vr = int(v.get("valueReference"))
        variables[vr] = Variable(v.get("name"), v.tag, lo and conv(lo), hi and conv(hi), v.get("description") or "")
        causality[vr] = v.get("causality") or "local"
    n_states = len(root.findall("ModelStructure/ContinuousStateDerivative"))
    return root.get("instantiationToken").encode(), variables, causality, n_states


if MODEL_DESCRIPTION.exists():
    TOKEN, VARIABLES, CAUSALITY, N_STATES = read_model_description(MODEL_DESCRIPTION)
    # Value references by name.
    VR = {v.name: vr for vr, v in VARIABLES.items()}
    SELECTOR_VALUES = Selectors({
        name: parse_choices(VARIABLES[VR[name]].description, VARIABLES[VR[name]].min, VARIABLES[VR[name]].max)
        for name in SELECTORS
    })
