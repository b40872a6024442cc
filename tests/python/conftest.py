"""Fixtures for the FMU tests.

The FMU is built by `make fmu` (a prerequisite of `make test`); these tests
only locate target/fmu/ArmFatigue.fmu and fail clearly if it is absent.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parent
PYTHON_DIR = HERE.parents[1] / "python"
# this checkout's armfatigue package first (a .venv shared with another checkout
# has that one installed); the commands the tests start get it from commands.py
for entry in (str(HERE), str(PYTHON_DIR)):
    if entry not in sys.path:
        sys.path.insert(0, entry)

import armfmu  # noqa: E402

REPO = armfmu.REPO
FMU_PATH = armfmu.FMU_PATH


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    if not FMU_PATH.is_file():
        pytest.fail(
            f"{FMU_PATH} not found: build it with `make fmu` (make test does this first)",
            pytrace=False,
        )
    return FMU_PATH


@pytest.fixture(scope="session")
def model(fmu_path, tmp_path_factory) -> armfmu.Model:
    from fmpy import extract

    unzipdir = tmp_path_factory.mktemp("fmu")
    extract(str(fmu_path), str(unzipdir))
    return armfmu.Model(fmu_path, unzipdir)


@pytest.fixture
def make_instance(model):
    """Factory of FMU instances, freed at the end of the test."""
    created: list[armfmu.Instance] = []

    def make(name: str = "arm", logging_on: bool = True, model_exchange: bool = False) -> armfmu.Instance:
        inst = model.instance(name=name, logging_on=logging_on, model_exchange=model_exchange)
        created.append(inst)
        return inst

    yield make
    for inst in reversed(created):
        inst.free()


@pytest.fixture
def run_python():
    """Run a Python script in a fresh interpreter (the venv's), with this
    directory importable; returns the CompletedProcess."""

    def run(script: str, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join([str(HERE)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
        return subprocess.run(
            [sys.executable, "-c", script, *args],
            capture_output=True,
            text=True,
            timeout=timeout,
            env=env,
            cwd=str(REPO),
        )

    return run
