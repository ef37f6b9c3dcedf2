"""``python -m solvers.cli``: the ``advcoord`` command."""

import sys

from . import main

sys.exit(main())
