#!/usr/bin/env python3
"""An alias of the ``armfatigue`` command, for the command lines of earlier versions.

    python python/drilling_study.py [OPTIONS]           = armfatigue drilling [OPTIONS]
    python python/drilling_study.py COMMAND [OPTIONS]   = armfatigue COMMAND [OPTIONS]
                                                          (COMMAND: drilling, population, opensim, met)

The package is python/armfatigue (installed into .venv by `make`); this file
finds it beside itself, so it works without the installation too.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from armfatigue.cli import COMMANDS, main  # noqa: E402


def armfatigue_argv(argv: list[str]) -> list[str]:
    """The ``armfatigue`` arguments of this alias's arguments."""
    return argv if argv and argv[0] in COMMANDS else ["drilling", *argv]


if __name__ == "__main__":
    sys.exit(main(armfatigue_argv(sys.argv[1:])))
