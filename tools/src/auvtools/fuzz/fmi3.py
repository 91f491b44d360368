"""Random FMI 3.0 call sequences against the FMU's shared library: the FMI
2.0 harness (auvtools.fuzz.fmi2, its children, seeds, traces and summary)
driving the library's FMI 3.0 functions.

The calls whose FMI 3.0 functions take the FMI 2.0 ones' arguments (FMU
states and their serialization, debug logging, model exchange's time,
arrays and mode changes, exit, terminate, reset and free) are the FMI 2.0
harness's own (auvtools.fuzz.calls), made of the FMI 3.0 functions; the
rest is FMI 3.0's: the three instantiations (Scheduled Execution refused),
initialization with its experiment, Get/Set with nValues, right and wrong,
for every type of the standard, fmi3DoStep with its out-pointers (NULL at
times), fmi3UpdateDiscreteStates, fmi3CompletedIntegratorStep, and every
function the model never supports, which must never claim success.
Arguments are as hostile as in the FMI 2.0 harness, and pointers are only
ever NULL or valid.

    python -m auvtools.fuzz.fmi3 --lib dist/fmu/binaries/linux64/AuvTracking.so \\
        --seed 1 --children 10 --calls 2000

The instantiation token and the variables come from the committed
modelDescription/fmi3/modelDescription.xml.
"""

import ctypes as C
import math
import re
import sys

from auvtools.fmi.fmi3 import (
    ACCESS_TYPES,
    CTYPES,
    FUNCTIONS,
    LOG_MESSAGE,
    SELECTOR_VALUES,
    TOKEN,
    VARIABLES,
    VR,
    bind,
    function_of,
    harmless_arguments,
    never_supported,
)
from auvtools.fuzz import fmi2 as fuzz_fmi
from auvtools.fuzz.calls import number

# The FMI 2.0 functions whose FMI 3.0 counterparts take the same arguments:
# the FMI 2.0 harness's calls of them are made of these.
ALIASES = {
    "fmi2GetFMUstate": "fmi3GetFMUState",
    "fmi2SetFMUstate": "fmi3SetFMUState",
    "fmi2FreeFMUstate": "fmi3FreeFMUState",
    "fmi2SerializedFMUstateSize": "fmi3SerializedFMUStateSize",
    "fmi2SerializeFMUstate": "fmi3SerializeFMUState",
    "fmi2DeSerializeFMUstate": "fmi3DeserializeFMUState",
    "fmi2SetDebugLogging": "fmi3SetDebugLogging",
    "fmi2EnterEventMode": "fmi3EnterEventMode",
    "fmi2EnterContinuousTimeMode": "fmi3EnterContinuousTimeMode",
    "fmi2SetTime": "fmi3SetTime",
    "fmi2SetContinuousStates": "fmi3SetContinuousStates",
    "fmi2GetDerivatives": "fmi3GetContinuousStateDerivatives",
    "fmi2GetContinuousStates": "fmi3GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates": "fmi3GetNominalsOfContinuousStates",
    "fmi2GetEventIndicators": "fmi3GetEventIndicators",
    "fmi2ExitInitializationMode": "fmi3ExitInitializationMode",
    "fmi2Terminate": "fmi3Terminate",
    "fmi2Reset": "fmi3Reset",
    "fmi2FreeInstance": "fmi3FreeInstance",
}
_FMI2_NAME = re.compile(r"fmi2\w+")

TYPES = sorted({v.type for v in VARIABLES.values()})
POOLS = {t: [vr for vr, v in VARIABLES.items() if v.type == t] for t in TYPES}
# Types the model has no variable of: each Get/Set of them is refused.
ABSENT = [t for t in ACCESS_TYPES if t not in {"Int64" if x == "Enumeration" else x for x in TYPES}]
NEVER = never_supported()
SCENARIO = VARIABLES[VR["scenario"]]
SCENARIOS = list(range(int(SCENARIO.min), int(SCENARIO.max) + 1))
OPEN_LOOP = SELECTOR_VALUES.value("controller", "open_loop")
COMPENSATED = SELECTOR_VALUES.value("controller", "compensated")


class Functions(dict):
    """The bound FMI 3.0 functions, also reachable by the FMI 2.0 names of
    ALIASES."""

    def __getitem__(self, name):
        return super().__getitem__(ALIASES.get(name, name))


class Child(fuzz_fmi.Child):
    """The FMI 2.0 harness's child through the FMI 3.0 functions."""

    n_vars = max(VARIABLES) + 1
    SET_REAL = "fmi3SetFloat64"
    variables = VARIABLES
    vr = VR

    def __init__(self, lib_path, rng, trace):
        super().__init__(lib_path, rng, trace)
        self.log3 = LOG_MESSAGE(self._log3)

    def load(self, lib_path):
        return Functions(bind(C.CDLL(lib_path)))

    def _log3(self, env, status, category, message):
        assert category is not None and message is not None
        self.messages += 1

    def note(self, text):
        super().note(_FMI2_NAME.sub(lambda m: ALIASES.get(m.group(0), m.group(0)), text))

    def status(self, name, s):
        return super().status(ALIASES.get(name, name), s)

    def get_reals(self, c, vrs, n, out):
        return self.f["fmi3GetFloat64"](c, vrs, n, out, n)

    def set_reals(self, c, vrs, n, values):
        return self.f["fmi3SetFloat64"](c, vrs, n, values, n)

    def time_of(self, c, st):
        # FMI 3.0 has no status functions: the time the state was saved at,
        # NaN for one deserialized (DoStep with it is refused).
        return next((e[2] for e in self.states if e[0] == st), math.nan)

    def call(self):
        op = self.rng.choices(
            [
                self.boot,
                self.instantiate,
                self.free,
                self.enter,
                self.exit,
                self.terminate,
                self.reset,
                self.set_values,
                self.get_values,
                self.do_step,
                self.get_state,
                self.set_state,
                self.free_state,
                self.serialize,
                self.deserialize,
                self.logging,
                self.unsupported,
                self.version,
                self.me_mode,
                self.me_array,
                self.me_time,
                self.current,
            ],
            weights=[6, 4, 2, 5, 5, 2, 2, 14, 12, 14, 3, 3, 2, 3, 4, 2, 4, 1, 4, 10, 4, 5],
        )[0]
        op()

    def instantiate(self):
        if len(self.instances) >= 3:
            return self.free()
        r = self.rng.random()
        name = None if r < 0.05 else b"fuzz"
        token = None if 0.05 <= r < 0.1 else (b"{wrong}" if 0.1 <= r < 0.15 else TOKEN)
        log = None if 0.2 <= r < 0.25 else self.log3
        logging = self.rng.random() < 0.3
        kind = self.rng.choice(
            ["ModelExchange", "CoSimulation", "CoSimulation", "ScheduledExecution"] if r >= 0.15 else ["CoSimulation"]
        )
        event_mode = kind == "CoSimulation" and self.rng.random() < 0.05
        self.note(
            f"fmi3Instantiate{kind}(name={name}, token={token}, logMessage={'NULL' if log is None else 'set'}, eventModeUsed={event_mode})"
        )
        self.ncalls += 1
        if kind == "ModelExchange":
            c = self.f["fmi3InstantiateModelExchange"](name, token, None, False, logging, None, log)
        elif kind == "CoSimulation":
            c = self.f["fmi3InstantiateCoSimulation"](
                name, token, None, False, logging, event_mode, False, None, 0, None, log, None
            )
        else:
            c = self.f["fmi3InstantiateScheduledExecution"](
                name, token, None, False, logging, None, log, None, None, None
            )
        valid = name and token == TOKEN and kind != "ScheduledExecution"
        if c and not valid:
            raise AssertionError(f"fmi3Instantiate{kind} returned an instance for name={name}, token={token}")
        if valid and not c and not event_mode:
            raise AssertionError(f"fmi3Instantiate{kind} returned NULL for valid arguments")
        if c:
            self.instances.append([c, 0.0])

    def _enter(self, c, start, stop_defined, stop):
        tol_defined = self.rng.random() < 0.3
        tol = self.rng.choice([1e-6, 0.0, -1.0, math.nan])
        self.note(
            f"fmi3EnterInitializationMode({'NULL' if c is None else hex(c)}, tolerance={number(tol) if tol_defined else 'undefined'}, "
            f"start={number(start)}, stop={number(stop) if stop_defined else 'undefined'})"
        )
        return self.status(
            "fmi3EnterInitializationMode",
            self.f["fmi3EnterInitializationMode"](c, tol_defined, tol, start, stop_defined, stop),
        )

    def boot(self):
        """The regular start-up sequence, so that deep states are reached."""
        if not self.instances:
            return self.instantiate()
        inst = self.rng.choice(self.instances)
        c = inst[0]
        self.note(f"boot {c:#x}: fmi3Reset, fmi3EnterInitializationMode, [set], fmi3ExitInitializationMode")
        self.status("fmi3Reset", self.f["fmi3Reset"](c))
        self._enter(c, 0.0, False, 0.0)

        def one(vr):
            return (C.c_uint32 * 1)(vr)

        if self.rng.random() < 0.5:
            self.status(
                "fmi3SetInt32",
                self.f["fmi3SetInt32"](c, one(VR["scenario"]), 1, (C.c_int32 * 1)(self.rng.choice(SCENARIOS)), 1),
            )
        r = self.rng.random()
        if r < 0.6:
            law = OPEN_LOOP if r < 0.3 else COMPENSATED
            self.status("fmi3SetInt32", self.f["fmi3SetInt32"](c, one(VR["controller"]), 1, (C.c_int32 * 1)(law), 1))
        if self.rng.random() < 0.5:
            current = (C.c_double * 2)(self.rng.uniform(0.0, 0.5), self.rng.uniform(-4.0, 4.0))
            vrs = (C.c_uint32 * 2)(VR["current_speed"], VR["current_direction"])
            self.status("fmi3SetFloat64", self.f["fmi3SetFloat64"](c, vrs, 2, current, 2))
        self.status("fmi3ExitInitializationMode", self.f["fmi3ExitInitializationMode"](c))
        inst[1] = 0.0
        if self.rng.random() < 0.5:
            # Model exchange's event iteration, then continuous-time mode
            # (refused in co-simulation).
            self._update(inst)
            self.note("fmi3EnterContinuousTimeMode")
            self.status("fmi3EnterContinuousTimeMode", self.f["fmi3EnterContinuousTimeMode"](c))

    def enter(self):
        inst = self.comp()
        start = self.rng.choice([0.0, 0.0, 10.0, math.nan, -1.0, 1e300])
        stop_defined = self.rng.random() < 0.5
        stop = self.rng.choice([500.0, 1.0, math.nan, -5.0, math.inf])
        s = self._enter(inst[0] if inst else None, start, stop_defined, stop)
        if inst and s == 0:
            inst[1] = start

    def _values(self, typ, n, fill):
        """An array of `n` values of `typ` (`fill()` each), NULL at times."""
        if typ == "Binary":
            return (C.c_void_p * max(n, 1))()
        values = [fill(typ) for _ in range(n)]
        if n and self.rng.random() < 0.05:
            return None
        return (CTYPES[typ] * max(n, 1))(*values)

    def _value(self, typ):
        if typ.startswith("Float"):
            return self.real()
        if typ == "Boolean":
            return self.rng.random() < 0.5
        if typ == "String":
            return self.rng.choice([b"", b"x", b"1.0, 2.0; 3.0, 4.0", b"0, 0; 100, 0; 100, 100", None])
        return self.rng.choice([0, 1, 2, 3, 5, 6, -1, 127])

    def _typed(self):
        """A variable type, the model's mostly, and value references (mostly
        of that type)."""
        typ = self.rng.choice(TYPES * 4 + ABSENT)
        vrs = self.vrs(POOLS.get(typ) or list(VARIABLES))
        n_values = len(vrs) if self.rng.random() < 0.9 else self.rng.choice([0, len(vrs) + 1, max(len(vrs) - 1, 0)])
        return typ, vrs, n_values

    def set_values(self):
        inst = self.comp()
        typ, vrs, nv = self._typed()
        name = function_of("Set", typ)
        va, vs = self.array(C.c_uint32, vrs)
        xa = self._values(typ, max(nv, len(vrs)), self._value)
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])}, vr={vs}, nValues={nv})")
        if typ == "Binary":
            s = self.f[name](inst[0] if inst else None, va, len(vrs), (C.c_size_t * max(nv, 1))(), xa, nv)
        else:
            s = self.f[name](inst[0] if inst else None, va, len(vrs), xa, nv)
        if self.status(name, s) == 0 and ((typ in ABSENT and vrs) or nv != len(vrs)):
            raise AssertionError(f"{name} of {len(vrs)} references, nValues = {nv}, accepted")

    def get_values(self):
        inst = self.comp()
        typ, vrs, nv = self._typed()
        name = function_of("Get", typ)
        va, vs = self.array(C.c_uint32, vrs)
        ctype = C.c_void_p if typ == "Binary" else CTYPES[typ]
        out = None if vrs and self.rng.random() < 0.05 else (ctype * max(nv, len(vrs), 1))()
        self.note(
            f"{name}({'NULL' if inst is None else hex(inst[0])}, vr={vs}, nValues={nv}, values={'NULL' if out is None else 'buf'})"
        )
        if typ == "Binary":
            s = self.f[name](inst[0] if inst else None, va, len(vrs), (C.c_size_t * max(nv, 1))(), out, nv)
        else:
            s = self.f[name](inst[0] if inst else None, va, len(vrs), out, nv)
        if self.status(name, s) != 0:
            return
        if (typ in ABSENT and vrs) or nv != len(vrs):
            raise AssertionError(f"{name} of {len(vrs)} references, nValues = {nv}, succeeded")
        for vr, x in zip(vrs, out):
            v = VARIABLES[vr]
            if typ.startswith("Float") and not math.isfinite(x):
                raise AssertionError(f"{name}: {v.name} = {x}")
            if typ in ("Int32", "Int64") and v.min is not None and not (v.min <= x <= v.max):
                raise AssertionError(f"{name}: {v.name} = {x} outside [{v.min}, {v.max}]")

    def do_step(self):
        inst = self.comp()
        c = inst[0] if inst else None
        t = inst[1] if inst and self.rng.random() < 0.85 else self.rng.choice([0.0, 1.0, math.nan, -1.0, 1e300])
        h = self.rng.choice([0.01, 0.1, 0.5, 1.0, 1.0, 2.5, 0.0, -1.0, math.nan, math.inf, 5e-324, 1e300, 1e7, 100.0])
        flags = [C.c_uint8(7) for _ in range(3)]
        last = C.c_double(math.nan)
        outs = [C.byref(x) for x in flags] + [C.byref(last)]
        nulls = [k for k in range(4) if self.rng.random() < 0.03]
        for k in nulls:
            outs[k] = None
        self.note(
            f"fmi3DoStep({'NULL' if c is None else hex(c)}, t={number(t)}, h={number(h)}{', NULL at ' + str(nulls) if nulls else ''})"
        )
        s = self.status("fmi3DoStep", self.f["fmi3DoStep"](c, t, h, self.rng.random() < 0.5, *outs))
        if s in (0, 1):
            if nulls:
                raise AssertionError(f"fmi3DoStep with NULL out-pointers {nulls} returned {s}")
            event, terminate, early = (x.value for x in flags)
            if (event, early) != (0, 0) or terminate not in (0, 1) or last.value != t + h:
                raise AssertionError(
                    f"fmi3DoStep: event {event}, terminate {terminate}, early {early}, last {last.value} after {t} + {h}"
                )
            inst[1] = t + h

    def _update(self, inst):
        c = inst[0] if inst else None
        outs = [C.c_uint8(7) for _ in range(5)]
        nxt = C.c_double(math.nan)
        ptrs = [C.byref(x) for x in outs] + [C.byref(nxt)]
        if self.rng.random() < 0.1:
            ptrs[self.rng.randrange(6)] = None
        self.note(f"fmi3UpdateDiscreteStates({'NULL' if c is None else hex(c)}{', a NULL' if None in ptrs else ''})")
        s = self.status("fmi3UpdateDiscreteStates", self.f["fmi3UpdateDiscreteStates"](c, *ptrs))
        if s == 0:
            if None in ptrs:
                raise AssertionError("fmi3UpdateDiscreteStates with a NULL out-pointer succeeded")
            flags = [x.value for x in outs]
            late = flags[4] and math.isfinite(inst[1]) and not nxt.value > inst[1]
            if any(f not in (0, 1) for f in flags) or late:
                raise AssertionError(f"fmi3UpdateDiscreteStates: flags {flags}, next event {nxt.value} at {inst[1]}")

    def me_mode(self):
        """fmi3EnterEventMode, fmi3EnterContinuousTimeMode,
        fmi3UpdateDiscreteStates and fmi3CompletedIntegratorStep
        (out-pointers or NULL)."""
        r = self.rng.random()
        if r < 0.3:
            return self._simple("fmi3EnterContinuousTimeMode")
        if r < 0.5:
            return self._simple("fmi3EnterEventMode")
        inst = self.comp()
        if r < 0.75:
            return self._update(inst)
        c = inst[0] if inst else None
        enter = None if self.rng.random() < 0.1 else C.c_uint8(7)
        stop = None if self.rng.random() < 0.1 else C.c_uint8(7)
        self.note(
            f"fmi3CompletedIntegratorStep({'NULL' if c is None else hex(c)}, enter={'NULL' if enter is None else 'p'}, stop={'NULL' if stop is None else 'p'})"
        )

        def ref(p):
            return None if p is None else C.byref(p)

        s = self.status(
            "fmi3CompletedIntegratorStep", self.f["fmi3CompletedIntegratorStep"](c, True, ref(enter), ref(stop))
        )
        if s in (0, 1) and (enter is None or stop is None or (enter.value, stop.value) != (0, 0)):
            raise AssertionError(f"fmi3CompletedIntegratorStep: {s}, {enter}, {stop}")

    def unsupported(self):
        """A function the model never supports, with harmless arguments:
        never a success."""
        inst = self.comp()
        c = inst[0] if inst else None
        name = self.rng.choice(NEVER)
        self.note(f"{name}({'NULL' if c is None else hex(c)})")
        if self.status(name, self.f[name](*harmless_arguments(name, c, self.rng.choice(list(VARIABLES))))) == 0:
            raise AssertionError(f"{name} claims success")

    def version(self):
        self.note("fmi3GetVersion()")
        self.ncalls += 1
        assert self.f["fmi3GetVersion"]() == b"3.0"

    def finish(self):
        for inst in self.instances:
            self.f["fmi3FreeInstance"](inst[0])


assert set(ALIASES.values()) <= set(FUNCTIONS)


def main():
    """The command line: the FMI 2.0 harness's, with this module's children."""
    return fuzz_fmi.main(Child, __spec__.name, __doc__)


if __name__ == "__main__":
    sys.exit(main())
