"""A low-level FMI 2.0 co-simulation session over FMPy that records what
the FMU sends to the logger, and FMPy's `simulate_fmu` with the selectors
given by name."""

import ctypes
import functools
import itertools
import os
import weakref

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    printLogMessage,
)
from fmpy.logging import addLoggerProxy

from auvtools.fmi.selectors import Selectors

_libc = ctypes.CDLL(None)
_libc.calloc.restype = ctypes.c_void_p
_libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
_libc.free.argtypes = [ctypes.c_void_p]

# FMPy's native logger proxy (addLoggerProxy), which formats the variadic
# message, keeps a single process-wide target that each call replaces. A
# callback per session would be freed with its session while the proxy still
# calls it (a crash at the next message of any instance, simulate_fmu's
# included), and with two sessions alive every message would reach the newer
# one. So all sessions share one logger that lives as long as this module
# and hands each message to the session named by its component environment;
# other instances' messages go to FMPy's printer, as without sessions.
_SESSIONS = weakref.WeakValueDictionary()
_ENVIRONMENTS = itertools.count(1)


def _dispatch(env, instance, status, category, message):
    session = _SESSIONS.get(env)
    if session is None:
        printLogMessage(env, instance, status, category, message)
    else:
        session.messages.append((status, category.decode(), message.decode()))


_LOGGER = fmi2CallbackLoggerTYPE(_dispatch)


def display_unit(model_description, name):
    """The display unit of variable `name` and the factor that takes its
    value there from the variable's unit (rad/s to rpm: 30/pi), as the
    model description declares them."""
    var = next(v for v in model_description.modelVariables if v.name == name)
    unit = next(u for u in model_description.unitDefinitions if u.name == var.unit)
    shown = next(d for d in unit.displayUnits if d.name == var.displayUnit)
    assert shown.offset == 0.0, shown
    return shown.name, shown.factor


@functools.cache
def _selectors(path, mtime_ns):
    return Selectors.from_model_description(read_model_description(path))


def selectors(fmu_path):
    """The selectors of the FMU at `fmu_path` (read once per file version)."""
    path = os.fspath(fmu_path)
    return _selectors(path, os.stat(path).st_mtime_ns)


def simulate(fmu_path, start_values=None, **kwargs):
    """FMPy's simulate_fmu with `start_values` whose selectors may be given
    by name (`{"controller": "compensated"}`)."""
    return simulate_fmu(fmu_path, start_values=selectors(fmu_path).resolve(start_values), **kwargs)


class Session:
    """One instance of the FMU with a recording logger.

    `messages` holds (status, category, text) tuples in arrival order.
    """

    def __init__(self, fmu_path, unzipdir=None, name="auv", guid=None, logging_on=False, instantiate=True):
        self.md = read_model_description(fmu_path)
        self.selectors = Selectors.from_model_description(self.md)
        self.unzipdir = unzipdir or extract(fmu_path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        self.messages = []
        self._env = next(_ENVIRONMENTS)
        _SESSIONS[self._env] = self
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = _LOGGER
        self.callbacks.componentEnvironment = self._env
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(_libc.free)
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu = FMU2Slave(
            guid=guid or self.md.guid,
            unzipDirectory=self.unzipdir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.logging_on = logging_on
        self.time = 0.0
        if instantiate:
            self.instantiate()

    def instantiate(self):
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=self.logging_on)

    def start(self, start_values=None, stop=None):
        """Setup, set start values (selectors by name or Integer), initialize."""
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()
        for name, value in (start_values or {}).items():
            self.set(name, value)
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def set(self, name, value):
        """Sets one variable by the type of `value`; a string is the text of
        a String variable, or else a choice of a selector, set as its
        Integer."""
        vr = [self.vr[name]]
        if isinstance(value, str):
            if self.types[name] == "String":
                self.fmu.setString(vr, [value])
                return
            value = self.selectors.value(name, value)
        if isinstance(value, bool):
            self.fmu.setBoolean(vr, [value])
        elif isinstance(value, int):
            self.fmu.setInteger(vr, [value])
        else:
            self.fmu.setReal(vr, [float(value)])

    def get(self, *names):
        values = self.fmu.getReal([self.vr[n] for n in names])
        return values[0] if len(names) == 1 else values

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def run_to(self, t_end, h):
        n = round((t_end - self.time) / h)
        t0 = self.time
        for i in range(n):
            self.fmu.doStep(currentCommunicationPoint=t0 + i * h, communicationStepSize=h)
        self.time = t0 + n * h

    def trace(self, names, t_end, h=0.5):
        """Steps by `h` (s) until `t_end` (s), reading the Reals `names`
        after each step: an array of one row per step."""
        rows = []
        while self.time < t_end - 1e-9:
            self.step(h)
            rows.append(self.get(*names))
        return np.array(rows)

    def errors(self):
        return [m for m in self.messages if m[0] >= 3]

    def state_into_new_session(self, fmu_path, state, name):
        """A second, started session of `fmu_path` set to this session's FMU
        state `state` through its serialized bytes; `state` is freed."""
        blob = self.fmu.serializeFMUState(state)
        self.fmu.freeFMUState(state)
        other = Session(fmu_path, name=name)
        other.start()
        restored = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUState(restored)
        other.fmu.freeFMUState(restored)
        return other

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:
            pass
        self.fmu.freeInstance()
