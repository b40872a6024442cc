"""Running the `armfatigue` command from a test: this checkout's package
(python/armfatigue) in a fresh interpreter, from the repository root."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PYTHON_DIR = REPO / "python"
ALIAS = PYTHON_DIR / "drilling_study.py"


def command_env() -> dict:
    """The environment of a command a test starts: this checkout's package first
    (a .venv shared with another checkout has that one installed)."""
    env = dict(os.environ)
    rest = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    env["PYTHONPATH"] = os.pathsep.join([str(PYTHON_DIR), *rest])
    return env


def armfatigue(*args, timeout: float = 600) -> subprocess.CompletedProcess:
    """`armfatigue ARGS` as `python -m armfatigue ARGS`."""
    return subprocess.run([sys.executable, "-m", "armfatigue", *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=str(REPO), env=command_env())


def alias(*args, timeout: float = 600) -> subprocess.CompletedProcess:
    """`python python/drilling_study.py ARGS`, the alias of earlier versions."""
    return subprocess.run([sys.executable, str(ALIAS), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=str(REPO), env=command_env())
