"""The random-call fuzz harnesses of the FMU's shared library: `fmi2`
(`python -m auvtools.fuzz.fmi2`), `fmi3` (the same harness through the FMI
3.0 functions) and `calls`, the calls on FMU states and model exchange
they share."""
