"""The FMU's shared library through ctypes, without FMPy: the prototypes of
the FMI 2.0 functions, the callback structure, and the variables of the
committed modelDescription/modelDescription.xml (the packaged one is
checked equal to it by `make fmu`). For hosts that call the library
directly: the fuzz harness (auvtools.fuzz.fmi2) and the stress tests."""

import ctypes as C
import xml.etree.ElementTree as ET
from typing import NamedTuple

from auvtools.fmi.selectors import SELECTORS, Selectors, parse_choices
from auvtools.paths import ROOT

MODEL_DESCRIPTION = ROOT / "modelDescription" / "modelDescription.xml"

_P, _I, _D, _S = C.c_void_p, C.c_int, C.c_double, C.c_size_t
_STR = C.c_char_p

# (result type, argument types) of each function, by the part of the FMI
# 2.0 standard that defines it.
COMMON = {
    "fmi2GetTypesPlatform": (_STR, []),
    "fmi2GetVersion": (_STR, []),
    "fmi2SetDebugLogging": (_I, [_P, _I, _S, _P]),
    "fmi2Instantiate": (_P, [_STR, _I, _STR, _STR, _P, _I, _I]),
    "fmi2FreeInstance": (None, [_P]),
    "fmi2SetupExperiment": (_I, [_P, _I, _D, _D, _I, _D]),
    "fmi2EnterInitializationMode": (_I, [_P]),
    "fmi2ExitInitializationMode": (_I, [_P]),
    "fmi2Terminate": (_I, [_P]),
    "fmi2Reset": (_I, [_P]),
    "fmi2GetReal": (_I, [_P, _P, _S, _P]),
    "fmi2GetInteger": (_I, [_P, _P, _S, _P]),
    "fmi2GetBoolean": (_I, [_P, _P, _S, _P]),
    "fmi2GetString": (_I, [_P, _P, _S, _P]),
    "fmi2SetReal": (_I, [_P, _P, _S, _P]),
    "fmi2SetInteger": (_I, [_P, _P, _S, _P]),
    "fmi2SetBoolean": (_I, [_P, _P, _S, _P]),
    "fmi2SetString": (_I, [_P, _P, _S, _P]),
    "fmi2GetFMUstate": (_I, [_P, _P]),
    "fmi2SetFMUstate": (_I, [_P, _P]),
    "fmi2FreeFMUstate": (_I, [_P, _P]),
    "fmi2SerializedFMUstateSize": (_I, [_P, _P, _P]),
    "fmi2SerializeFMUstate": (_I, [_P, _P, _P, _S]),
    "fmi2DeSerializeFMUstate": (_I, [_P, _P, _S, _P]),
    "fmi2GetDirectionalDerivative": (_I, [_P, _P, _S, _P, _S, _P, _P]),
}
COSIMULATION = {
    "fmi2SetRealInputDerivatives": (_I, [_P, _P, _S, _P, _P]),
    "fmi2GetRealOutputDerivatives": (_I, [_P, _P, _S, _P, _P]),
    "fmi2DoStep": (_I, [_P, _D, _D, _I]),
    "fmi2CancelStep": (_I, [_P]),
    "fmi2GetStatus": (_I, [_P, _I, _P]),
    "fmi2GetRealStatus": (_I, [_P, _I, _P]),
    "fmi2GetIntegerStatus": (_I, [_P, _I, _P]),
    "fmi2GetBooleanStatus": (_I, [_P, _I, _P]),
    "fmi2GetStringStatus": (_I, [_P, _I, _P]),
}
MODEL_EXCHANGE = {
    "fmi2EnterEventMode": (_I, [_P]),
    "fmi2NewDiscreteStates": (_I, [_P, _P]),
    "fmi2EnterContinuousTimeMode": (_I, [_P]),
    "fmi2CompletedIntegratorStep": (_I, [_P, _I, _P, _P]),
    "fmi2SetTime": (_I, [_P, _D]),
    "fmi2SetContinuousStates": (_I, [_P, _P, _S]),
    "fmi2GetDerivatives": (_I, [_P, _P, _S]),
    "fmi2GetEventIndicators": (_I, [_P, _P, _S]),
    "fmi2GetContinuousStates": (_I, [_P, _P, _S]),
    "fmi2GetNominalsOfContinuousStates": (_I, [_P, _P, _S]),
}
SIGNATURES = {**COMMON, **COSIMULATION, **MODEL_EXCHANGE}
# Every function an FMU of both interfaces exports.
FUNCTIONS = list(SIGNATURES)

LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p)


class Callbacks(C.Structure):
    """fmi2CallbackFunctions."""

    _fields_ = [
        ("logger", LOGGER),
        ("allocateMemory", C.c_void_p),
        ("freeMemory", C.c_void_p),
        ("stepFinished", C.c_void_p),
        ("componentEnvironment", C.c_void_p),
    ]


def bind(lib):
    """{name: function} of every function of FUNCTIONS in the loaded
    library `lib`, with its prototype."""
    fns = {}
    for name, (res, args) in SIGNATURES.items():
        f = getattr(lib, name)
        f.restype = res
        f.argtypes = args
        fns[name] = f
    return fns


class Variable(NamedTuple):
    """A scalar variable: name, type (Real, Integer, Boolean), bounds
    (None where undeclared) and description."""

    name: str
    type: str
    min: float | int | None
    max: float | int | None
    description: str


def read_model_description(path):
    """(GUID as bytes, {value reference: Variable}, number of continuous
    states) of a model description file."""
    root = ET.parse(path).getroot()
    variables = {}
    for sv in root.iter("ScalarVariable"):
        (typ,) = list(sv)
        lo, hi = typ.get("min"), typ.get("max")
        conv = int if typ.tag == "Integer" else float
        variables[int(sv.get("valueReference"))] = Variable(
            sv.get("name"), typ.tag, lo and conv(lo), hi and conv(hi), sv.get("description") or ""
        )
    derivatives = root.find("ModelStructure/Derivatives")
    n_states = 0 if derivatives is None else len(derivatives.findall("Unknown"))
    return root.get("guid").encode(), variables, n_states


GUID, VARIABLES, N_STATES = read_model_description(MODEL_DESCRIPTION)
# Value references by name.
VR = {v.name: vr for vr, v in VARIABLES.items()}
SELECTOR_VALUES = Selectors(
    {
        name: parse_choices(VARIABLES[VR[name]].description, VARIABLES[VR[name]].min, VARIABLES[VR[name]].max)
        for name in SELECTORS
    }
)
