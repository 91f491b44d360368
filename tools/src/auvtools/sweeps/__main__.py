"""`python -m auvtools.sweeps`: the sweeps (auvtools.sweeps.cli)."""

import sys

from auvtools.sweeps.cli import main

sys.exit(main())
