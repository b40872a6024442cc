"""``python -m armfatigue`` is the ``armfatigue`` command."""

import sys

from .cli import main

sys.exit(main())
