"""Where the package finds the repository it is installed from (editable,
`make venv`): the committed model descriptions, the `osp/` and `ssp/`
sources, `dist/` with the built FMUs and `target/` for build products."""

import pathlib

# tools/src/auvtools/paths.py: three folders up is the repository's root.
ROOT = pathlib.Path(__file__).resolve().parents[3]
