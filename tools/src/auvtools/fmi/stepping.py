"""Many co-simulation steps of a Session, read fast: each fmi2DoStep and
fmi2GetReal is one ctypes call into the FMU's library, without FMPy's
per-call checks and logging, so a 500 s run at the 0.01 s step costs what
the FMU costs (the report's studies of hundreds of runs use it)."""

import ctypes

import numpy as np
from fmpy.fmi2 import fmi2ValueReference

_DO_STEP = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int)
_GET_REAL = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p)
_FMI_WARNING = 1


def _address(function):
    return ctypes.cast(function, ctypes.c_void_p).value


def record(session, names, n, interval, after_step=None):
    """Takes up to `n` steps of `interval` (s) from the communication point
    0, the k-th from k * interval, and reads the Reals `names` before the
    first and after each. Stops at the first step that returns worse than
    fmi2Warning. `after_step(i)`, if given, is called after step i (from 1)
    has been read. Returns the values, an array of n + 1 rows (those past
    the last step taken are not filled), and the number of steps taken."""
    k = len(names)
    values = np.empty((n + 1, k))
    vrs = (fmi2ValueReference * k)(*[session.vr[name] for name in names])
    do_step = _DO_STEP(_address(session.fmu.dll.fmi2DoStep))
    get_real = _GET_REAL(_address(session.fmu.dll.fmi2GetReal))
    c, vrs_a, base, row = session.fmu.component, ctypes.addressof(vrs), values.ctypes.data, 8 * k
    get_real(c, vrs_a, k, base)
    last = 0
    for i in range(n):
        if do_step(c, i * interval, interval, 1) > _FMI_WARNING:
            break
        get_real(c, vrs_a, k, base + (i + 1) * row)
        last = i + 1
        if after_step is not None:
            after_step(last)
    return values, last
