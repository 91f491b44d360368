"""The benchmarks of `make bench` (docs/performance.md): `fmu` (the FMU
through FMPy and from a C host, bench_dostep.c), `sweep` (the sweeps' cost
per run and per cluster size) and `batch` (auvtrack's run_batch)."""
