"""The project's Python tools and the library they and the tests share.

- `fmi`: the packaged FMU as the hosts see it (FMPy sessions, the
  selectors by name, the paper's cases, ctypes bindings of FMI 2.0 and 3.0,
  many co-simulation steps read through ctypes);
- `osp`: the two-FMU OSP system (its files as libcosim reads them, the
  coupling through FMPy, `make_osp`, `make_ssp`, `plot_system`);
- `report`: the reproduction report (`python -m auvtools.report`);
- `sweeps`: the gain and Monte Carlo sweeps on Dask (`python -m auvtools.sweeps`);
- `fuzz`: the random-call fuzz harnesses (`python -m auvtools.fuzz.fmi2`, `.fmi3`);
- `bench`: the benchmarks of `make bench`;
- `demo`: the scenarios of `make demo` (`python -m auvtools.demo`).

Every tool answers `--help`. The package is installed editable into the
project's virtualenv (`make venv`) and reads the repository it lives in
(`auvtools.paths.ROOT`).
"""
