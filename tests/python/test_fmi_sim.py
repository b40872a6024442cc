"""A second FMI 3.0 importer: fmi-sim (the Rust FMI simulator from crates.io,
version 0.7.0; `make fmi-sim` installs a debug build into target/fmi-sim)
runs the fmi layer's example model in co-simulation and agrees with fmpy and
with the closed form y(t) = k exp(-a t).
"""

from __future__ import annotations

import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from test_fmi3_decay import _pack, REPO

FMI_SIM = Path(os.environ.get("FMI_SIM", REPO / "target" / "fmi-sim" / "bin" / "fmi-sim"))


def test_fmi_sim_co_simulation_agrees_with_fmpy(tmp_path):
    import fmpy

    if not FMI_SIM.is_file():
        pytest.fail(f"{FMI_SIM} missing: `make fmi-sim` installs it (make test does)", pytrace=False)
    fmu = _pack(tmp_path, 3)
    out = tmp_path / "fmi-sim.csv"
    run = subprocess.run(
        [str(FMI_SIM), "--model", str(fmu), "-o", str(out), "co-simulation", "--init-values", "a=2.0",
         "--init-values", "k=3.0", "-s", "0", "-f", "2", "--step", "0.1", "-n", "0"],
        capture_output=True, text=True, timeout=300, env=dict(os.environ, RUST_BACKTRACE="0"),
    )
    assert run.returncode == 0, run.stderr
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time"]) for r in rows])
    y = np.array([float(r["y"]) for r in rows])
    steps = [int(r["steps"]) for r in rows]
    assert len(rows) == 21 and t[-1] == pytest.approx(2.0)
    assert steps == list(range(21))
    # the closed form, and fmpy's run of the same FMU at the same points
    assert np.allclose(y, 3.0 * np.exp(-2.0 * t), rtol=1e-13, atol=0)
    res = fmpy.simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.1, start_values={"a": 2.0, "k": 3.0},
                            output=["y"])
    assert np.allclose(res["time"], t, rtol=0, atol=1e-12)
    assert np.allclose(res["y"], y, rtol=1e-13, atol=0)
