"""The FMU's shared library as an FMI 3.0 host sees it, through ctypes: the
prototypes of every function of the standard, read from the FMI 3.0
headers FMPy ships (fmi3Functions.h for the names an FMU exports,
fmi3FunctionTypes.h for their types), the non-variadic log callback, and
the variables of the committed modelDescription/fmi3/modelDescription.xml.
For the hosts that call the library directly: the FMI 3.0 stress tests and
the fuzz harness (auvtools.fuzz.fmi3).

Types as the standard's platform header defines them: fmi3Boolean is C
`bool` (one byte), fmi3ValueReference `uint32_t`, fmi3Int32 `int32_t`;
every pointer and array is passed as `void *`, so a host may pass NULL or
any ctypes array."""

import ctypes as C
import math
import pathlib
import re
import xml.etree.ElementTree as ET
import zipfile

import fmpy

from auvtools.fmi.fmi2 import Variable
from auvtools.fmi.selectors import SELECTORS, Selectors, parse_choices
from auvtools.paths import ROOT

HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"
MODEL_DESCRIPTION = ROOT / "modelDescription" / "fmi3" / "modelDescription.xml"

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
    "Float32": C.c_float,
    "Float64": C.c_double,
    "Int8": C.c_int8,
    "UInt8": C.c_uint8,
    "Int16": C.c_int16,
    "UInt16": C.c_uint16,
    "Int32": C.c_int32,
    "UInt32": C.c_uint32,
    "Int64": C.c_int64,
    "UInt64": C.c_uint64,
    "Boolean": C.c_bool,
    "String": C.c_char_p,
    "Enumeration": C.c_int64,
}
# The Get/Set functions of each variable type.
ACCESS_TYPES = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
]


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
    SELECTOR_VALUES = Selectors(
        {
            name: parse_choices(VARIABLES[VR[name]].description, VARIABLES[VR[name]].min, VARIABLES[VR[name]].max)
            for name in SELECTORS
        }
    )


def function_of(verb, typ):
    """fmi3Get or fmi3Set (`verb`) of a variable type: an Enumeration
    through the Int64 functions, as the standard has it."""
    return f"fmi3{verb}{'Int64' if typ == 'Enumeration' else typ}"


# Parameters that name one or more variables by value reference.
_REFERENCES = {
    "valueReferences",
    "valueReference",
    "unknowns",
    "knowns",
    "dependent",
    "clockReference",
    "requiredIntermediateVariables",
}


def harmless_arguments(name, instance, vr):
    """Arguments for any function `name` of the standard that no correct
    FMU can misread: `instance` for the instance, the value reference `vr`
    wherever variables are named, counts of 1, zeros, and for every other
    pointer a zeroed buffer of 256 bytes (more than one element of any
    type). Returns the arguments; the buffers live as long as the list."""
    _, types, names = SIGNATURES[name]
    args = []
    for typ, arg in zip(types, names):
        if arg == "instance":
            args.append(instance)
        elif arg in _REFERENCES:
            args.append(vr if typ is C.c_uint32 else (C.c_uint32 * 1)(vr))
        elif typ is C.c_void_p:
            args.append(C.create_string_buffer(256))
        elif typ is C.c_size_t:
            args.append(1)
        elif typ is C.c_char_p:
            args.append(b"x")
        else:
            args.append(typ(0).value)
    return args


class Host:
    """The FMI 3.0 functions of the library at `path`, loaded privately,
    and a logger that records every message as (status, category, text)
    in `messages`. Values are got and set by variable name with the
    function of the variable's type."""

    def __init__(self, path, token=None):
        self.lib = C.CDLL(str(path))
        self.f = bind(self.lib)
        self.token = token if token is not None else TOKEN
        self.messages = []
        self.log = LOG_MESSAGE(self._log)

    def _log(self, env, status, category, message):
        self.messages.append((status, category and category.decode(), message and message.decode()))

    def errors_since(self, n):
        """The text of the messages logged at fmi3Error or worse after the
        first `n`, joined."""
        return " ".join(m for s, _, m in self.messages[n:] if s >= ERROR)

    def cs(self, name=b"host", logging=False, event_mode=False):
        """A co-simulation instance (asserted not NULL)."""
        c = self.f["fmi3InstantiateCoSimulation"](
            name, self.token, None, False, logging, event_mode, False, None, 0, None, self.log, None
        )
        assert c, self.messages[-3:]
        return c

    def me(self, name=b"host", logging=False):
        """A model-exchange instance (asserted not NULL)."""
        c = self.f["fmi3InstantiateModelExchange"](name, self.token, None, False, logging, None, self.log)
        assert c, self.messages[-3:]
        return c

    def set(self, c, name, *values):
        """Sets the variables `name` (one name, or a list of names of one
        type) to `values`; returns the status."""
        names = [name] if isinstance(name, str) else name
        typ = VARIABLES[VR[names[0]]].type
        n = len(names)
        vrs = (C.c_uint32 * n)(*(VR[x] for x in names))
        if typ == "String":
            values = [v.encode() for v in values]
        return self.f[function_of("Set", typ)](c, vrs, n, (CTYPES[typ] * n)(*values), n)

    def get(self, c, names):
        """The values of the variables `names` (asserting fmi3OK), each
        read with the function of its type."""
        out = []
        for name in names:
            typ = VARIABLES[VR[name]].type
            value = (CTYPES[typ] * 1)()
            status = self.f[function_of("Get", typ)](c, (C.c_uint32 * 1)(VR[name]), 1, value, 1)
            assert status == OK, (name, self.messages[-3:])
            out.append(value[0])
        return out

    def initialize(self, c, start=None):
        """Enters and exits initialization mode, setting `start` ({name:
        value}, a selector's choice by name) in between; asserts each
        status."""
        assert self.f["fmi3EnterInitializationMode"](c, False, 0.0, 0.0, False, 0.0) == OK, self.messages[-3:]
        for name, value in SELECTOR_VALUES.resolve(start).items():
            assert self.set(c, name, value) == OK, (name, value, self.messages[-3:])
        assert self.f["fmi3ExitInitializationMode"](c) == OK, self.messages[-3:]

    def step(self, c, t, h):
        """fmi3DoStep(t, h): (status, eventHandlingNeeded,
        terminateSimulation, earlyReturn, lastSuccessfulTime)."""
        flags = [C.c_bool(), C.c_bool(), C.c_bool()]
        last = C.c_double(math.nan)
        s = self.f["fmi3DoStep"](c, t, h, True, *(C.byref(x) for x in flags), C.byref(last))
        return (s, *(x.value for x in flags), last.value)


def never_supported(path=MODEL_DESCRIPTION):
    """The functions an instance of the model described at `path` refuses
    in every state, from what the description declares: the clocks,
    Scheduled Execution's and configuration's (no clock, no structural
    parameter), the directional and adjoint derivatives and the output
    derivatives unless provided, and Get/Set of every type no variable
    has."""
    root = ET.parse(path).getroot()
    declared = {**root.find("CoSimulation").attrib, **root.find("ModelExchange").attrib}
    assert not list(root.iter("Clock")), "the model has clocks"
    names = [n for n in FUNCTIONS if re.search(r"Clock|Interval|Shift|ModelPartition|ConfigurationMode", n)]
    if declared.get("providesDirectionalDerivatives") != "true":
        names.append("fmi3GetDirectionalDerivative")
    if declared.get("providesAdjointDerivatives") != "true":
        names.append("fmi3GetAdjointDerivative")
    if int(declared.get("maxOutputDerivativeOrder") or 0) == 0:
        names.append("fmi3GetOutputDerivatives")
    _, variables, _, _ = read_model_description(path)
    present = {"Int64" if v.type == "Enumeration" else v.type for v in variables.values()}
    names += [function_of(verb, t) for t in ACCESS_TYPES if t not in present for verb in ("Get", "Set")]
    return sorted(set(names))


FMU = ROOT / "dist" / "AuvTracking-fmi3.fmu"


def extract(fmu, dest):
    """Extracts the FMI 3.0 FMU `fmu` into `dest`, checking that it ships
    the committed model description; the path of its x86_64-linux
    library."""
    dest = pathlib.Path(dest)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(dest)
        assert z.read("modelDescription.xml") == MODEL_DESCRIPTION.read_bytes(), (
            f"{fmu} ships another model description"
        )
    return dest / "binaries" / "x86_64-linux" / "AuvTracking.so"
