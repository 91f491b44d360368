"""The reproduction report (`make report`, docs/reproduction.md): `cli`
the command line (`python -m auvtools.report`), `runs` the cases, their
runs and measures, `tables`, `figures` (the paper's cases), `compensated`,
`current` and `survey` (beyond the paper)."""
