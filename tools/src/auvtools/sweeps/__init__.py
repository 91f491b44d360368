"""The gain, Monte Carlo and robustness sweeps on Dask (`make sweep`,
docs/sweeps.md): `cli` the command line (`python -m auvtools.sweeps`),
`run` and `batch` the tasks the workers run (shipped to them alone: they
import nothing else of the package), `studies`, `summary` and `plots`."""
