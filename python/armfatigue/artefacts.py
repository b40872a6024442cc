"""Where the repository's build puts what the commands run: the FMU (`make fmu`),
the shared library (`make build`) and the MET comparison binary
(`make met-example`). The package is installed from the repository in place
(`pip install -e python`, as `make venv` does), so these are found from here."""

from __future__ import annotations

from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TARGET = REPO / "target"
FMU = TARGET / "fmu" / "ArmFatigue.fmu"
LIBRARY = TARGET / "release" / "libarmfatigue.so"
MET_BINARY = TARGET / "release" / "examples" / "met_comparison"
