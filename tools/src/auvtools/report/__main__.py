"""`python -m auvtools.report`: the reproduction report (auvtools.report.cli)."""

import sys

from auvtools.report.cli import main

sys.exit(main())
