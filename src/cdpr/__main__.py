"""``python -m cdpr``: see :mod:`cdpr.cli`."""

import sys

from .cli import main

sys.exit(main())
