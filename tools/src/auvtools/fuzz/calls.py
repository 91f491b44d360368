"""The fuzz harness's calls on FMU states and model exchange
(auvtools.fuzz.fmi2): fmi2GetFMUstate ... fmi2DeSerializeFMUstate, the
model-exchange mode changes, time and arrays. A mixin of `auvtools.fuzz.fmi2.Child`,
which provides `f`, `rng`, `comp`, `status`, `note` and the instance and
state lists these calls use and keep."""

import ctypes as C
import math

from auvtools.fmi.fmi2 import N_STATES

NX = N_STATES  # continuous states of model exchange


def number(x):
    """A float as a person reads it in the trace, 10 significant digits
    (a time summed from steps shows as 0.3, not 0.30000000000000004);
    the seed gives the exact values."""
    return f"{x:.10g}"


class StateAndExchangeCalls:
    """Random calls of FMU states and model exchange with hostile
    arguments; every status is checked by `self.status`."""

    def get_state(self):
        inst = self.comp()
        null = self.rng.random() < 0.05
        reuse = self.states and self.rng.random() < 0.3
        entry = self.rng.choice(self.states) if reuse else None
        box = C.c_void_p(entry[0] if reuse else None)
        self.note(
            f"fmi2GetFMUstate({'NULL' if inst is None else hex(inst[0])}, {'NULL' if null else ('reuse' if reuse else 'new')})"
        )
        s = self.status(
            "fmi2GetFMUstate", self.f["fmi2GetFMUstate"](inst[0] if inst else None, None if null else C.byref(box))
        )
        # A state is [pointer, owning instance, the time it was saved at].
        if s == 0 and not reuse and box.value:
            self.states.append([box.value, inst[0], inst[1]])
        elif s == 0 and reuse:
            entry[2] = inst[1]

    def set_state(self):
        inst = self.comp()
        st = self.rng.choice(self.states)[0] if self.states and self.rng.random() < 0.9 else None
        self.note(f"fmi2SetFMUstate({'NULL' if inst is None else hex(inst[0])}, {st})")
        s = self.status("fmi2SetFMUstate", self.f["fmi2SetFMUstate"](inst[0] if inst else None, st))
        if inst and s == 0:
            inst[1] = self.time_of(inst[0], st)

    def time_of(self, c, st):
        """The time of instance `c` just restored to the state `st`: its
        last successful time (fmi2GetRealStatus), NaN if unknown (DoStep
        with it is refused)."""
        t = C.c_double()
        return t.value if self.f["fmi2GetRealStatus"](c, 2, C.byref(t)) == 0 else math.nan

    def free_state(self):
        inst = self.comp()
        entry = self.rng.choice(self.states) if self.states and self.rng.random() < 0.9 else None
        st = entry[0] if entry else None
        box = C.c_void_p(st)
        self.note(f"fmi2FreeFMUstate({'NULL' if inst is None else hex(inst[0])}, {st})")
        s = self.status("fmi2FreeFMUstate", self.f["fmi2FreeFMUstate"](inst[0] if inst else None, C.byref(box)))
        if entry and s == 0:
            if entry[1] != inst[0]:
                raise AssertionError("freed a state through an instance that does not own it")
            self.states.remove(entry)

    def serialize(self):
        inst = self.comp()
        st = self.rng.choice(self.states)[0] if self.states and self.rng.random() < 0.9 else None
        size = C.c_size_t()
        self.note(f"fmi2SerializedFMUstateSize({'NULL' if inst is None else hex(inst[0])}, {st})")
        s = self.status(
            "fmi2SerializedFMUstateSize",
            self.f["fmi2SerializedFMUstateSize"](inst[0] if inst else None, st, C.byref(size)),
        )
        n = size.value if s == 0 else 64
        n = self.rng.choice([n, n, n - 1, 0, n + 10])
        buf = C.create_string_buffer(max(n, 1))
        null = self.rng.random() < 0.05
        self.note(
            f"fmi2SerializeFMUstate({'NULL' if inst is None else hex(inst[0])}, {st}, buffer={'NULL' if null else n})"
        )
        s = self.status(
            "fmi2SerializeFMUstate",
            self.f["fmi2SerializeFMUstate"](inst[0] if inst else None, st, None if null else buf, n),
        )
        if s == 0:
            self.blobs.append(buf.raw[: size.value])
            self.blobs = self.blobs[-5:]

    def deserialize(self):
        inst = self.comp()
        if self.blobs and self.rng.random() < 0.8:
            blob = bytearray(self.rng.choice(self.blobs))
            how = self.rng.choice(["intact", "intact", "truncate", "extend", "flip", "header", "version"])
            if how == "truncate":
                blob = blob[: self.rng.randrange(len(blob))]
            elif how == "extend":
                blob += bytes(self.rng.randrange(1, 50))
            elif how == "flip":
                i = self.rng.randrange(len(blob))
                blob[i] ^= 1 << self.rng.randrange(8)
            elif how == "header":
                blob[0:8] = b"NOTASTAT"
            elif how == "version":
                blob[8] ^= 0x7F
        else:
            how = "random"
            blob = bytearray(self.rng.randbytes(self.rng.choice([0, 10, 36, 1000, 1500])))
        null = self.rng.random() < 0.05
        buf = None if null else (C.c_char * max(len(blob), 1)).from_buffer_copy(bytes(blob) or b"\0")
        box = C.c_void_p()
        self.note(
            f"fmi2DeSerializeFMUstate({'NULL' if inst is None else hex(inst[0])}, {how}, {len(blob)} bytes{', NULL' if null else ''})"
        )
        s = self.status(
            "fmi2DeSerializeFMUstate",
            self.f["fmi2DeSerializeFMUstate"](inst[0] if inst else None, buf, len(blob), C.byref(box)),
        )
        if s == 0:
            if how != "intact":
                raise AssertionError(f"modified state accepted ({how})")
            self.states.append([box.value, inst[0], math.nan])

    def logging(self):
        inst = self.comp()
        cats = self.rng.choice([[], [b"logCalls"], [b"logStatusWarning", b"logCalls"], [b"logNothing"], [None]])
        arr = (C.c_char_p * max(len(cats), 1))(*cats)
        null = cats and self.rng.random() < 0.1
        self.note(f"fmi2SetDebugLogging({'NULL' if inst is None else hex(inst[0])}, {cats}{', NULL' if null else ''})")
        self.status(
            "fmi2SetDebugLogging",
            self.f["fmi2SetDebugLogging"](
                inst[0] if inst else None, self.rng.random() < 0.5, len(cats), None if null else arr
            ),
        )

    def unsupported(self):
        inst = self.comp()
        c = inst[0] if inst else None
        vr = (C.c_uint * 2)(60, 61)
        val = (C.c_double * 2)()
        order = (C.c_int * 2)(1, 1)
        name = self.rng.choice(
            [
                "fmi2GetDirectionalDerivative",
                "fmi2SetRealInputDerivatives",
                "fmi2GetRealOutputDerivatives",
                "fmi2CancelStep",
            ]
        )
        self.note(f"{name}({'NULL' if c is None else hex(c)})")
        if name == "fmi2GetDirectionalDerivative":
            s = self.f[name](c, vr, 2, vr, 2, val, val)
        elif name == "fmi2CancelStep":
            s = self.f[name](c)
        else:
            s = self.f[name](c, vr, 2, order, val)
        if self.status(name, s) == 0 and name != "fmi2CancelStep":
            raise AssertionError(f"{name} claims success")

    def statuses_call(self):
        inst = self.comp()
        name = self.rng.choice(
            [
                "fmi2GetStatus",
                "fmi2GetRealStatus",
                "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus",
                "fmi2GetStringStatus",
            ]
        )
        kind = self.rng.choice([0, 1, 2, 3, -1, 99])
        out = (C.c_double * 1)() if name == "fmi2GetRealStatus" else (C.c_int * 2)()
        null = self.rng.random() < 0.1
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])}, {kind}{', NULL' if null else ''})")
        self.status(name, self.f[name](inst[0] if inst else None, kind, None if null else out))

    def version(self):
        self.note("fmi2GetVersion/fmi2GetTypesPlatform()")
        self.ncalls += 2
        assert self.f["fmi2GetVersion"]() == b"2.0"
        assert self.f["fmi2GetTypesPlatform"]() == b"default"

    # --- model exchange ----------------------------------------------------

    def me_mode(self):
        """fmi2EnterEventMode, fmi2EnterContinuousTimeMode, fmi2NewDiscreteStates
        (event info or NULL) and fmi2CompletedIntegratorStep (out-pointers or NULL)."""
        r = self.rng.random()
        if r < 0.3:
            return self._simple("fmi2EnterContinuousTimeMode")
        if r < 0.5:
            return self._simple("fmi2EnterEventMode")
        inst = self.comp()
        c = inst[0] if inst else None
        shown = "NULL" if inst is None else hex(inst[0])
        if r < 0.75:
            info = None if self.rng.random() < 0.1 else (C.c_int * 8)()
            self.note(f"fmi2NewDiscreteStates({shown}, {'NULL' if info is None else 'info'})")
            s = self.status("fmi2NewDiscreteStates", self.f["fmi2NewDiscreteStates"](c, info))
            if s == 0:
                flags = list(info)[:5]
                if any(f not in (0, 1) for f in flags):
                    raise AssertionError(f"fmi2NewDiscreteStates: flags {flags}")
            return
        enter = None if self.rng.random() < 0.1 else C.c_int(7)
        stop = None if self.rng.random() < 0.1 else C.c_int(7)
        self.note(
            f"fmi2CompletedIntegratorStep({shown}, enter={'NULL' if enter is None else 'p'}, stop={'NULL' if stop is None else 'p'})"
        )

        def ref(p):
            return None if p is None else C.byref(p)

        s = self.status(
            "fmi2CompletedIntegratorStep", self.f["fmi2CompletedIntegratorStep"](c, 1, ref(enter), ref(stop))
        )
        if s in (0, 1) and (enter.value, stop.value) != (0, 0):
            raise AssertionError(f"fmi2CompletedIntegratorStep: {enter.value}, {stop.value}")

    def me_time(self):
        inst = self.comp()
        r = self.rng.random()
        t = self.real() if r < 0.3 else ((inst[1] if inst else 0.0) + self.rng.choice([0.0, 0.01, 0.5, 1.0, 60.0]))
        self.note(f"fmi2SetTime({'NULL' if inst is None else hex(inst[0])}, {number(t)})")
        s = self.status("fmi2SetTime", self.f["fmi2SetTime"](inst[0] if inst else None, t))
        if inst and s == 0:
            inst[1] = t

    def me_array(self):
        """The array functions with sizes right and wrong, NULL, and states
        from the FMU itself, perturbed, or hostile."""
        name = self.rng.choice(
            [
                "fmi2SetContinuousStates",
                "fmi2SetContinuousStates",
                "fmi2GetDerivatives",
                "fmi2GetDerivatives",
                "fmi2GetContinuousStates",
                "fmi2GetNominalsOfContinuousStates",
                "fmi2GetEventIndicators",
            ]
        )
        inst = self.comp()
        c = inst[0] if inst else None
        right = 0 if name == "fmi2GetEventIndicators" else NX
        n = right if self.rng.random() < 0.8 else self.rng.choice([0, 1, NX - 1, NX + 1, 2**40])
        buf = (C.c_double * max(n if n < 100 else NX + 1, 1))()
        if name == "fmi2SetContinuousStates":
            got = (C.c_double * NX)()
            if c is not None and self.f["fmi2GetContinuousStates"](c, got, NX) == 0:
                self.ncalls += 1
            for i in range(min(len(buf), NX)):
                r = self.rng.random()
                buf[i] = got[i] + (0.0 if r < 0.6 else (self.rng.uniform(-1, 1) if r < 0.9 else self.real()))
        arr = None if self.rng.random() < 0.05 else buf
        if n >= 100 and arr is not None:
            n = 2**40  # only ever with an array the FMU must refuse by size
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])}, {'NULL' if arr is None else 'buf'}, {n})")
        s = self.status(name, self.f[name](c, arr, n))
        if s == 0 and name.startswith("fmi2Get") and arr is not None:
            for i in range(n):
                if not math.isfinite(buf[i]):
                    raise AssertionError(f"{name}: [{i}] = {buf[i]}")
