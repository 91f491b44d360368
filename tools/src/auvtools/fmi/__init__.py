"""Support shared by the tools and the tests: the packaged FMU as the
hosts see it.

- `session`: one co-simulation instance through FMPy with a recording
  logger (`Session`), FMPy's `simulate_fmu` with the selectors by name
  (`simulate`), display units;
- `selectors`: the values of the Integer selectors `scenario` and
  `controller` by name, read from the model description's own
  descriptions of those variables;
- `cases`: the paper's disturbance and its four cases;
- `fmi2`: ctypes prototypes of the FMI 2.0 functions and the committed
  model description's variables, for hosts that call the shared library
  directly (the fuzz harness, the stress tests); `fmi3` the same for FMI
  3.0, with a `Host` of the FMI 3.0 stress tests;
- `stepping`: many co-simulation steps of a session read through ctypes.
"""
