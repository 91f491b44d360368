"""Random FMI 2.0 call sequences against the FMU's shared library.

Each batch of calls runs in a child process, so that a crash (signal) or a
hang (timeout) is caught and reported with the seed and the calls that led
to it. Everything is deterministic by seed. Arguments are hostile on
purpose: NULL pointers, NaN, infinite, huge and subnormal numbers,
out-of-range value references and enumeration items, calls in the wrong
state, truncated, extended and corrupted serialized states. The ocean
current and the compensated law's rates are set often, in and out of their
bounds, and a refused value must leave the one read back as it was.
Pointers are only ever NULL or valid: no host can expect safety from a
wild pointer.

    python -m auvtools.fuzz.fmi2 --lib dist/fmu/binaries/linux64/AuvTracking.so \\
        --seed 1 --children 10 --calls 2000

Exit status 0 when every child finished its calls; otherwise the failing
seed, the kind of failure and the tail of the call trace are printed. The
GUID, the variables, their types and the bounds of the Integers come from
the committed modelDescription/modelDescription.xml (the packaged one is
checked equal to it by `make fmu`), or for another FMU of the project from
the model description given with --model-description (the mission FMU's:
modelDescription/AuvMission/modelDescription.xml); what that FMU lacks
(model exchange, a controller, the current) is left out.
"""

import argparse
import ctypes as C
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

from auvtools.fmi.fmi2 import GUID, LOGGER, SELECTOR_VALUES, VARIABLES, VR, Callbacks, bind, read_model_description
from auvtools.fuzz import calls as fuzz_calls
from auvtools.fuzz.calls import StateAndExchangeCalls, number

N_VARS = len(VARIABLES)
assert sorted(VARIABLES) == list(range(N_VARS))
REALS = [vr for vr, v in VARIABLES.items() if v.type == "Real"]
INTS = [vr for vr, v in VARIABLES.items() if v.type == "Integer"]
BOOLS = [vr for vr, v in VARIABLES.items() if v.type == "Boolean"]
SCENARIO = VARIABLES[VR["scenario"]]
# Every scenario; and the open loop, whose thrust the host sets.
SCENARIOS = list(range(SCENARIO.min, SCENARIO.max + 1))
OPEN_LOOP = SELECTOR_VALUES.value("controller", "open_loop")
COMPENSATED = SELECTOR_VALUES.value("controller", "compensated")
# The current's inputs and the compensated law's extension rates, set by
# an operation of their own.
CURRENT_AND_RATES = ["current_speed", "current_direction", "K_int", "K_cur"]
CURRENT = [VR[n] for n in CURRENT_AND_RATES[:2]]
# Whether fmi2Instantiate accepts fmi2ModelExchange.
MODEL_EXCHANGE = True


def use_model_description(path):
    """Fuzzes the FMU of the model description at `path` instead of the
    vehicle's: its GUID and variables; without a controller or a current
    the Real parameters are the values set and read back on their own, and
    without <ModelExchange> an instance for it must be refused."""
    global GUID, VARIABLES, VR, N_VARS, REALS, INTS, BOOLS, SCENARIOS, OPEN_LOOP, COMPENSATED
    global CURRENT_AND_RATES, CURRENT, MODEL_EXCHANGE
    GUID, VARIABLES, fuzz_calls.NX = read_model_description(path)
    VR = {v.name: vr for vr, v in VARIABLES.items()}
    N_VARS = len(VARIABLES)
    REALS, INTS, BOOLS = ([vr for vr, v in VARIABLES.items() if v.type == t] for t in ("Real", "Integer", "Boolean"))
    scenario = VARIABLES[VR["scenario"]]
    SCENARIOS = list(range(scenario.min, scenario.max + 1))
    OPEN_LOOP = COMPENSATED = None
    if not all(n in VR for n in CURRENT_AND_RATES):
        CURRENT_AND_RATES = [v.name for v in VARIABLES.values() if v.type == "Real" and v.min is not None]
        CURRENT = []
    MODEL_EXCHANGE = ET.parse(path).getroot().find("ModelExchange") is not None
    Child.n_vars, Child.variables, Child.vr = N_VARS, VARIABLES, VR


class Child(StateAndExchangeCalls):
    """Runs `calls` random calls with `rng`, writing each to `trace` first."""

    # Value references past the last one are unknown to the FMU.
    n_vars = N_VARS

    def __init__(self, lib_path, rng, trace):
        self.f = self.load(lib_path)
        self.rng = rng
        self.trace = trace
        self.messages = 0
        self.log = LOGGER(self._log)
        self.cb = Callbacks(self.log, None, None, None, None)
        self.cb_nolog = Callbacks(LOGGER(), None, None, None, None)
        self.instances = []  # [pointer, time]
        self.states = []  # [pointer, owning instance pointer]
        self.blobs = []
        self.statuses = {}
        self.per_fn = {}
        self.ncalls = 0  # FMI function calls made
        self.current_sets = [0, 0]  # current or extension rate: accepted, refused, read back

    def load(self, lib_path):
        """{name: function} of the library at `lib_path`."""
        return bind(C.CDLL(lib_path))

    def _log(self, env, name, status, category, message):
        assert category is not None and message is not None
        self.messages += 1

    def note(self, text):
        self.trace.write(text + "\n")
        self.trace.flush()

    def status(self, name, s):
        if not (0 <= s <= 4):
            raise AssertionError(f"{name} returned status {s}")
        if s == 4:
            # Fatal is for the FMU's own faults (an internal error, a
            # panic caught): no argument of a host's may lead to it.
            raise AssertionError(f"{name} returned Fatal")
        self.ncalls += 1
        self.statuses[s] = self.statuses.get(s, 0) + 1
        per = self.per_fn.setdefault(name, [0, 0, 0, 0, 0])
        per[s] += 1
        return s

    # --- argument generators -------------------------------------------------

    def real(self):
        r = self.rng.random()
        if r < 0.5:
            return self.rng.choice([0.0, 0.5, 1.0, 2.0, 5.0, -5.0, 0.01, 25.0, 100.0])
        return self.rng.choice(
            [math.nan, math.inf, -math.inf, 1e300, -1e300, 5e-324, -5e-324, 1e7, -1.0, 0.0, 1e-9, 1e6]
        )

    def comp(self):
        if self.instances and self.rng.random() < 0.9:
            return self.rng.choice(self.instances)
        return None

    def vrs(self, pool):
        n = self.rng.choice([0, 1, 1, 2, 3, 5])
        out = []
        for _ in range(n):
            r = self.rng.random()
            if r < 0.8:
                out.append(self.rng.choice(pool))
            elif r < 0.9:
                out.append(self.rng.randrange(self.n_vars))
            else:
                out.append(self.rng.choice([self.n_vars, 1000, 2**31, 2**32 - 1]))
        return out

    def array(self, ctype, values, null_ok=True):
        if null_ok and values and self.rng.random() < 0.05:
            return None, "NULL"
        return (ctype * max(len(values), 1))(*values), repr(values)

    # --- calls ---------------------------------------------------------------

    def call(self):
        op = self.rng.choices(
            [
                self.boot,
                self.instantiate,
                self.free,
                self.setup,
                self.enter,
                self.exit,
                self.terminate,
                self.reset,
                self.set_real,
                self.get_real,
                self.set_int,
                self.get_int,
                self.set_bool,
                self.get_bool,
                self.strings,
                self.do_step,
                self.get_state,
                self.set_state,
                self.free_state,
                self.serialize,
                self.deserialize,
                self.logging,
                self.unsupported,
                self.statuses_call,
                self.version,
                self.me_mode,
                self.me_array,
                self.me_time,
                self.current,
            ],
            weights=[6, 4, 2, 4, 5, 5, 2, 2, 10, 10, 3, 3, 3, 3, 2, 14, 3, 3, 2, 3, 4, 2, 2, 2, 1, 4, 10, 4, 5],
        )[0]
        op()

    def instantiate(self):
        if len(self.instances) >= 3:
            return self.free()
        r = self.rng.random()
        name = None if r < 0.05 else b"fuzz"
        guid = None if 0.05 <= r < 0.1 else (b"{wrong}" if 0.1 <= r < 0.15 else GUID)
        # A third of the valid instances are for model exchange.
        kind = 7 if 0.15 <= r < 0.2 else (0 if self.rng.random() < 0.35 else 1)
        cb = None if 0.2 <= r < 0.25 else (self.cb_nolog if 0.25 <= r < 0.3 else self.cb)
        res = None if self.rng.random() < 0.5 else b"file:///nonexistent"
        self.note(
            f"fmi2Instantiate(name={name}, type={kind}, guid={guid}, resources={res}, callbacks={'NULL' if cb is None else 'set'})"
        )
        self.ncalls += 1
        c = self.f["fmi2Instantiate"](
            name, kind, guid, res, C.byref(cb) if cb is not None else None, 0, self.rng.random() < 0.3
        )
        valid = name and guid == GUID and kind in ((0, 1) if MODEL_EXCHANGE else (1,)) and cb is not None
        if bool(c) != bool(valid):
            raise AssertionError(f"fmi2Instantiate returned {c} for valid={valid}")
        if c:
            self.instances.append([c, 0.0])

    def boot(self):
        """The regular start-up sequence, so that deep states are reached."""
        if not self.instances:
            return self.instantiate()
        inst = self.rng.choice(self.instances)
        self.note(
            f"boot {inst[0]:#x}: fmi2Reset, fmi2SetupExperiment, fmi2EnterInitializationMode, [set], fmi2ExitInitializationMode"
        )
        for name in ["fmi2Reset"]:
            self.status(name, self.f[name](inst[0]))
        self.status("fmi2SetupExperiment", self.f["fmi2SetupExperiment"](inst[0], 0, 0.0, 0.0, 0, 0.0))
        self.status("fmi2EnterInitializationMode", self.f["fmi2EnterInitializationMode"](inst[0]))
        if self.rng.random() < 0.5:
            value = (C.c_int * 1)(self.rng.choice(SCENARIOS))
            self.status("fmi2SetInteger", self.f["fmi2SetInteger"](inst[0], (C.c_uint * 1)(VR["scenario"]), 1, value))
        r = self.rng.random()
        if r < 0.6 and OPEN_LOOP is not None:
            law = OPEN_LOOP if r < 0.3 else COMPENSATED
            controller = (C.c_uint * 1)(VR["controller"])
            self.status("fmi2SetInteger", self.f["fmi2SetInteger"](inst[0], controller, 1, (C.c_int * 1)(law)))
        if CURRENT and self.rng.random() < 0.5:
            current = (C.c_double * 2)(self.rng.uniform(0.0, 0.5), self.rng.uniform(-4.0, 4.0))
            self.status("fmi2SetReal", self.f["fmi2SetReal"](inst[0], (C.c_uint * 2)(*CURRENT), 2, current))
        self.status("fmi2ExitInitializationMode", self.f["fmi2ExitInitializationMode"](inst[0]))
        inst[1] = 0.0
        if self.rng.random() < 0.5:
            # Continuous-time mode for model exchange (refused in co-simulation).
            self.note("fmi2EnterContinuousTimeMode")
            self.status("fmi2EnterContinuousTimeMode", self.f["fmi2EnterContinuousTimeMode"](inst[0]))

    def free(self):
        if not self.instances:
            self.note("fmi2FreeInstance(NULL)")
            self.ncalls += 1
            self.f["fmi2FreeInstance"](None)
            return
        inst = self.instances.pop(self.rng.randrange(len(self.instances)))
        self.note(f"fmi2FreeInstance({inst[0]:#x})")
        self.ncalls += 1
        self.f["fmi2FreeInstance"](inst[0])
        # The instance frees the states it made; using them now would be a
        # use-after-free by the host, which no FMU can guard against.
        self.states = [st for st in self.states if st[1] != inst[0]]

    def _simple(self, name):
        inst = self.comp()
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])})")
        s = self.status(name, self.f[name](inst[0] if inst else None))
        if inst and name == "fmi2Reset" and s == 0:
            inst[1] = 0.0
        return inst, s

    def setup(self):
        inst = self.comp()
        start = self.rng.choice([0.0, 0.0, 10.0, math.nan, -1.0, 1e300])
        stop_def = self.rng.random() < 0.5
        stop = self.rng.choice([500.0, 1.0, math.nan, -5.0, math.inf])
        self.note(
            f"fmi2SetupExperiment({'NULL' if inst is None else hex(inst[0])}, start={number(start)}, stop={number(stop) if stop_def else 'undefined'})"
        )
        s = self.status(
            "fmi2SetupExperiment",
            self.f["fmi2SetupExperiment"](inst[0] if inst else None, 0, 0.0, start, stop_def, stop),
        )
        if inst and s == 0:
            inst[1] = start

    def enter(self):
        self._simple("fmi2EnterInitializationMode")

    def exit(self):
        self._simple("fmi2ExitInitializationMode")

    def terminate(self):
        self._simple("fmi2Terminate")

    def reset(self):
        self._simple("fmi2Reset")

    def _set(self, name, pool, ctype, gen):
        inst = self.comp()
        vrs = self.vrs(pool)
        vals = [gen() for _ in vrs]
        va, vs = self.array(C.c_uint, vrs)
        xa, xs = self.array(ctype, vals)
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])}, vr={vs}, value={xs})")
        self.status(name, self.f[name](inst[0] if inst else None, va, len(vrs), xa))

    def _get(self, name, pool, ctype, check):
        inst = self.comp()
        vrs = self.vrs(pool)
        va, vs = self.array(C.c_uint, vrs)
        out, os_ = self.array(ctype, [0] * len(vrs))
        self.note(
            f"{name}({'NULL' if inst is None else hex(inst[0])}, vr={vs}, value={'NULL' if out is None else 'buf'})"
        )
        s = self.status(name, self.f[name](inst[0] if inst else None, va, len(vrs), out))
        if s == 0 and out is not None:
            for v, x in zip(vrs, out):
                check(v, x)

    def set_real(self):
        self._set("fmi2SetReal", REALS, C.c_double, self.real)

    def current(self):
        """One of the current's inputs or the extension's rates set on its
        own, in or out of its bounds, and read back: the value set if it
        was accepted, the one before if it was refused."""
        inst = self.comp()
        c = inst[0] if inst else None
        vr = self.rng.choice([self.vr[n] for n in CURRENT_AND_RATES])
        if self.rng.random() < 0.6:
            x = self.rng.uniform(0.0, 2.0) if vr != self.vr.get("current_direction") else self.rng.uniform(-10.0, 10.0)
        else:
            x = self.rng.choice(
                [-0.1, -5e-324, 2.0, 2.0000000001, 3.0, 100.0, 1e300, math.nan, math.inf, -math.inf, 0.0]
            )
        va = (C.c_uint * 1)(vr)
        before, after = (C.c_double * 1)(), (C.c_double * 1)()

        def read(out):
            return c is not None and self.get_reals(c, va, 1, out) == 0

        had = read(before)
        self.note(
            f"{self.SET_REAL}({'NULL' if c is None else hex(c)}, vr=[{vr}] ({self.variables[vr].name}), value=[{number(x)}])"
        )
        s = self.status(self.SET_REAL, self.set_reals(c, va, 1, (C.c_double * 1)(x)))
        if had and read(after):
            self.current_sets[0 if s == 0 else 1] += 1
            want = x if s == 0 else before[0]
            if not (after[0] == want or (math.isnan(want) and math.isnan(after[0]))):
                raise AssertionError(
                    f"{self.variables[vr].name}: set {x} (status {s}), was {before[0]}, reads {after[0]}"
                )
            if s == 0 and not math.isfinite(x):
                raise AssertionError(f"{self.variables[vr].name} = {x} accepted")

    # The function that sets Reals, and the variables, as the operations
    # above name them; a harness of FMI 3.0 has its own.
    SET_REAL = "fmi2SetReal"
    variables = VARIABLES
    vr = VR

    def get_reals(self, c, vrs, n, out):
        """fmi2GetReal of `n` value references into `out`: the status."""
        return self.f["fmi2GetReal"](c, vrs, n, out)

    def set_reals(self, c, vrs, n, values):
        """fmi2SetReal of `n` value references: the status."""
        return self.f["fmi2SetReal"](c, vrs, n, values)

    def get_real(self):
        def check(v, x):
            # Every Real, outputs included, is a finite number in every mode.
            if not math.isfinite(x):
                raise AssertionError(f"fmi2GetReal: vr {v} = {x}")

        self._get("fmi2GetReal", REALS, C.c_double, check)

    def set_int(self):
        self._set("fmi2SetInteger", INTS, C.c_int, lambda: self.rng.choice([1, 2, 3, 5, 0, -1, 6, 2**31 - 1, -(2**31)]))

    def get_int(self):
        def check(v, x):
            lo, hi = VARIABLES[v].min, VARIABLES[v].max
            if not (lo <= x <= hi):
                raise AssertionError(f"fmi2GetInteger: vr {v} = {x} outside [{lo}, {hi}]")

        self._get("fmi2GetInteger", INTS, C.c_int, check)

    def set_bool(self):
        self._set("fmi2SetBoolean", BOOLS, C.c_int, lambda: self.rng.choice([0, 1, 1, 0, 2, -1]))

    def get_bool(self):
        def check(v, x):
            if x not in (0, 1):
                raise AssertionError(f"fmi2GetBoolean: vr {v} = {x}")

        self._get("fmi2GetBoolean", BOOLS, C.c_int, check)

    def strings(self):
        inst = self.comp()
        vrs = self.vrs(REALS)
        va, vs = self.array(C.c_uint, vrs)
        name = self.rng.choice(["fmi2GetString", "fmi2SetString"])
        if name == "fmi2GetString":
            buf = (C.c_char_p * max(len(vrs), 1))()
        else:
            buf = (C.c_char_p * max(len(vrs), 1))(*([b"x"] * len(vrs)))
        self.note(f"{name}({'NULL' if inst is None else hex(inst[0])}, vr={vs})")
        self.status(name, self.f[name](inst[0] if inst else None, va, len(vrs), buf))

    def do_step(self):
        inst = self.comp()
        t = inst[1] if inst and self.rng.random() < 0.85 else self.rng.choice([0.0, 1.0, math.nan, -1.0, 1e300])
        h = self.rng.choice([0.01, 0.1, 0.5, 1.0, 1.0, 2.5, 0.0, -1.0, math.nan, math.inf, 5e-324, 1e300, 1e7, 100.0])
        self.note(f"fmi2DoStep({'NULL' if inst is None else hex(inst[0])}, t={number(t)}, h={number(h)})")
        s = self.status("fmi2DoStep", self.f["fmi2DoStep"](inst[0] if inst else None, t, h, 0))
        if inst and s == 0:
            inst[1] = t + h

    def finish(self):
        for inst in self.instances:
            self.f["fmi2FreeInstance"](inst[0])


def child(args, make=Child):
    """Runs one child's calls (`make` builds it) and prints its counts as
    JSON."""
    with open(args.trace, "w") as trace:
        ch = make(args.lib, random.Random(args.seed), trace)
        for _ in range(args.calls):
            ch.call()
        ch.finish()
    print(
        json.dumps(
            {
                "calls": ch.ncalls,
                "statuses": ch.statuses,
                "messages": ch.messages,
                "per_fn": ch.per_fn,
                "current_sets": ch.current_sets,
            }
        )
    )


def parent(args, module=__spec__.name):
    """Runs the children, each `python -m module --child`, and prints the summary;
    the exit status."""
    total, statuses, failures, messages, per_fn, current_sets = 0, {}, [], 0, {}, [0, 0]
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.children):
            seed = args.seed + k
            trace = os.path.join(tmp, f"trace{seed}.txt")
            cmd = [
                sys.executable,
                "-m",
                module,
                "--child",
                "--lib",
                args.lib,
                "--seed",
                str(seed),
                "--calls",
                str(args.calls),
                "--trace",
                trace,
            ]
            if args.model_description:
                cmd += ["--model-description", args.model_description]
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=args.timeout)
                kind = None
                if p.returncode < 0:
                    kind = f"crash (signal {-p.returncode})"
                elif p.returncode != 0:
                    kind = f"invariant violated (exit {p.returncode}): {p.stderr.strip().splitlines()[-1] if p.stderr.strip() else ''}"
            except subprocess.TimeoutExpired:
                kind = f"hang (no exit within {args.timeout} s)"
                p = None
            if kind:
                with open(trace) as f:
                    tail = f.read().splitlines()[-25:]
                failures.append((seed, kind, tail))
                continue
            res = json.loads(p.stdout.strip().splitlines()[-1])
            total += res["calls"]
            messages += res["messages"]
            current_sets = [a + b for a, b in zip(current_sets, res["current_sets"])]
            for s, n in res["statuses"].items():
                statuses[s] = statuses.get(s, 0) + n
            for name, counts in res["per_fn"].items():
                acc = per_fn.setdefault(name, [0] * 5)
                for i, n in enumerate(counts):
                    acc[i] += n
    names = {"0": "OK", "1": "Warning", "2": "Discard", "3": "Error", "4": "Fatal"}
    print(
        f"fuzz: {total} FMI calls in {args.children - len(failures)} of {args.children} children, seeds {args.seed}..{args.seed + args.children - 1}"
    )
    print(
        "statuses: " + ", ".join(f"{names[s]} {n}" for s, n in sorted(statuses.items())) + f"; {messages} log messages"
    )
    print(f"current and extension rates read back after a set: {current_sets[0]} accepted, {current_sets[1]} refused")
    if args.verbose:
        for name, c in sorted(per_fn.items()):
            print(f"  {name:<32} OK {c[0]:>6}  Discard {c[2]:>5}  Error {c[3]:>6}  Fatal {c[4]:>3}")
    for seed, kind, tail in failures:
        print(f"\nFAILED seed {seed}: {kind}\nlast calls:\n  " + "\n  ".join(tail))
    return 1 if failures else 0


def main(make=Child, module=__spec__.name, doc=__doc__):
    """The command line of a harness: its children built by `make`, run
    as `python -m module --child`; `doc` its help."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--children", type=int, default=10)
    ap.add_argument(
        "--calls", type=int, default=2000, help="random operations per child (an operation is one or more FMI calls)"
    )
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--child", action="store_true")
    ap.add_argument("--verbose", action="store_true", help="statuses per function")
    ap.add_argument("--trace")
    ap.add_argument(
        "--model-description", help="the model description of the FMU whose --lib is fuzzed (default: the vehicle's)"
    )
    args = ap.parse_args()
    if args.model_description:
        use_model_description(args.model_description)
    if args.child:
        child(args, make)
        return 0
    return parent(args, module)


if __name__ == "__main__":
    sys.exit(main())
