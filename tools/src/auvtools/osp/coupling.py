"""Co-simulation of several FMUs through FMPy, in the order of calls of
libcosim's fixed-step algorithm (and of Ecos's), so that a system run
here and in those engines gives the same numbers:

- each instance is instantiated and its initial values are set (inputs
  among them) before fmi2SetupExperiment, which libcosim follows with
  fmi2EnterInitializationMode at once;
- in initialization mode, as many rounds as there are instances of:
  every instance gets its connected inputs set and its outputs read, then
  each connection is transferred;
- every instance gets its inputs set, leaves initialization mode and has
  its outputs read; the connections are transferred;
- each step from t: every instance gets the inputs transferred at t set
  and steps from t by h, then its outputs are read; only when all have
  stepped are the connections transferred (a Jacobi scheme: an input over
  the step from t is its source's output at t).

Time is counted as libcosim counts it, in integer nanoseconds: step k
goes from t_k = k n / 1e9 (n = round(h * 1e9)) by t_{k+1} - t_k, both
differences of doubles (libcosim's to_double_duration), so that an FMU
that keeps its own clock sees the same numbers. Connections are between
Real variables; each is given in either direction, the output being the
source. Each fmi2DoStep, fmi2GetReal and fmi2SetReal of the stepping loop
is one ctypes call (as in `auvtools.fmi.stepping`)."""

import ctypes

import numpy as np
from fmpy.fmi2 import fmi2ValueReference

from auvtools.fmi.session import Session
from auvtools.fmi.stepping import _DO_STEP, _FMI_WARNING, _GET_REAL, _address
from auvtools.osp.structure import system_structure

_SET_REAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)


class _Link:
    """The Real connections from one instance to another as two value
    reference arrays and the buffer that carries their values."""

    def __init__(self, source, target, pairs):
        self.source, self.target = source, target
        n = len(pairs)
        self.n = n
        self.out = (fmi2ValueReference * n)(*[source.vr[a] for a, _ in pairs])
        self.into = (fmi2ValueReference * n)(*[target.vr[b] for _, b in pairs])
        self.values = (ctypes.c_double * n)()
        self.pairs = pairs


class Coupling:
    """Instances of FMUs, {name: Session}, connected output to input.

    `fmus` is {name: FMU path}, `start` {name: {variable: value}} (the
    initial values, selectors by name or Integer), `connections`
    [(instance, variable, instance, variable)] in either direction."""

    def __init__(self, fmus, start, connections):
        self.sessions = {name: Session(str(path), name=name) for name, path in fmus.items()}
        self.start_values = start
        by_pair = {}
        for a, va, b, vb in connections:
            sa, sb = self.sessions[a], self.sessions[b]
            causality = {v.name: v.causality for v in sa.md.modelVariables}
            if va not in causality:
                raise KeyError(f"{a} has no variable {va!r}")
            if causality[va] != "output":
                (a, va, b, vb) = (b, vb, a, va)
                sa, sb = sb, sa
            for s, v, side in ((sa, va, "output"), (sb, vb, "input")):
                var = next((x for x in s.md.modelVariables if x.name == v), None)
                if var is None or var.causality != side or var.type != "Real":
                    got = "missing" if var is None else f"a {var.causality} {var.type}"
                    raise ValueError(
                        f"connection {a}.{va} -> {b}.{vb}: {s.fmu.instanceName}.{v} should be a Real {side}, it is {got}"
                    )
            by_pair.setdefault((a, b), []).append((va, vb))
        self.links = [_Link(self.sessions[a], self.sessions[b], pairs) for (a, b), pairs in by_pair.items()]
        self._fn = {}
        for name, s in self.sessions.items():
            dll = s.fmu.dll
            self._fn[name] = (
                _DO_STEP(_address(dll.fmi2DoStep)),
                _GET_REAL(_address(dll.fmi2GetReal)),
                _SET_REAL(_address(dll.fmi2SetReal)),
            )
        self.steps = 0
        self.step_ns = None

    @classmethod
    def from_osp(cls, path):
        """The system of an OspSystemStructure.xml (a file or its folder)
        with its group connections expanded as libcosim pairs them; its
        base step is `structure.step`."""
        structure = system_structure(path)
        coupling = cls(
            {n: fmu for n, (fmu, _) in structure.simulators.items()},
            {n: values for n, (_, values) in structure.simulators.items()},
            structure.connections,
        )
        coupling.structure = structure
        return coupling

    def _set_inputs(self, name):
        for link in self.links:
            if link.target is self.sessions[name]:
                self._check(
                    name, "fmi2SetReal", self._fn[name][2](link.target.fmu.component, link.into, link.n, link.values)
                )

    def _get_outputs(self, name):
        for link in self.links:
            if link.source is self.sessions[name]:
                self._check(
                    name, "fmi2GetReal", self._fn[name][1](link.source.fmu.component, link.out, link.n, link.values)
                )

    def _check(self, name, call, status):
        if status > _FMI_WARNING:
            text = "; ".join(m[2] for m in self.sessions[name].errors()) or "nothing logged"
            raise RuntimeError(f"{name}: {call} failed with status {status} at step {self.steps}: {text}")

    def _round(self):
        # Every instance's inputs before any output is read: the values
        # set are those of the last transfer, as in libcosim.
        for name in self.sessions:
            self._set_inputs(name)
        for name in self.sessions:
            self._get_outputs(name)

    def initialize(self):
        """Initial values, initialization mode and its rounds, as libcosim."""
        for name, s in self.sessions.items():
            for variable, value in (self.start_values.get(name) or {}).items():
                s.set(variable, value)
            s.fmu.setupExperiment(startTime=0.0)
            s.fmu.enterInitializationMode()
        for _ in self.sessions:
            self._round()
        for name in self.sessions:
            self._set_inputs(name)
        for s in self.sessions.values():
            s.fmu.exitInitializationMode()
        for name in self.sessions:
            self._get_outputs(name)

    def run(self, n, h, record, sequential=False):
        """Takes `n` steps of `h` (s) and reads the Reals `record`
        ({instance: [names]}) before the first and after each: {instance:
        array of n + 1 rows}. A step or a call worse than fmi2Warning
        raises a RuntimeError naming the instance, the step and what its
        FMU logged. `sequential`: instead of libcosim's order, each
        instance in turn (in the order given) has its inputs set, steps
        and has its outputs transferred at once (Gauss-Seidel: an instance
        after its source gets the source's output at t + h)."""
        ns = round(h * 1e9)
        if self.step_ns not in (None, ns):
            raise ValueError(f"step {h} s after steps of {self.step_ns} ns: keep one step size")
        self.step_ns = ns
        reads = {}
        for name, names in record.items():
            s = self.sessions[name]
            vrs = (fmi2ValueReference * len(names))(*[s.vr[v] for v in names])
            reads[name] = (vrs, len(names), np.empty((n + 1, len(names))))
        k0 = self.steps

        def read(i):
            for name, (vrs, m, out) in reads.items():
                self._check(
                    name,
                    "fmi2GetReal",
                    self._fn[name][1](self.sessions[name].fmu.component, vrs, m, out.ctypes.data + 8 * m * i),
                )

        read(0)
        for i in range(n):
            t, dt = (k0 + i) * ns / 1e9, (k0 + i + 1) * ns / 1e9 - (k0 + i) * ns / 1e9
            if sequential:
                for name, s in self.sessions.items():
                    self._set_inputs(name)
                    self._check(name, "fmi2DoStep", self._fn[name][0](s.fmu.component, t, dt, 1))
                    self._get_outputs(name)
            else:
                for name in self.sessions:
                    self._set_inputs(name)
                for name, s in self.sessions.items():
                    self._check(name, "fmi2DoStep", self._fn[name][0](s.fmu.component, t, dt, 1))
                for name in self.sessions:
                    self._get_outputs(name)
            self.steps += 1
            read(i + 1)
        return {name: out for name, (_, _, out) in reads.items()}

    def close(self):
        for s in self.sessions.values():
            s.close()
