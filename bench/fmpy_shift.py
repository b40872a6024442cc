#!/usr/bin/env python3
"""The 8-hour drilling shift through fmpy's FMU2Slave, timed.

28 800 s in 1 s steps, 30 s work / 30 s rest (t mod 60 >= 30 rests), the
drilling posture of bench/drive.c (q1 = -30 deg, q4 = -90 deg, 3.5 kg tool,
24.525 N thrust). Every step, as an importer does it: setReal of the 5 q's +
load_mass + thrust, setBoolean(resting), doStep(t, 1 s), getReal of the same
10 outputs as bench/drive.c.

Reports the total wall time of the loop (plain FMU2Slave calls) and, from
separate runs with every FMU2Slave call wrapped in time.perf_counter
accumulators, the share of the wall time spent inside those calls (that time
includes fmpy's ctypes marshalling as well as the FMU's own code). With
--driver-ns (the per-step time bench/drive.c printed), also the share that is
the FMU's own code, estimated as steps x that time.

    .venv/bin/python bench/fmpy_shift.py [--fmu target/fmu/ArmFatigue.fmu] [--repeat 5]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[1]

INPUTS = ["q1", "q2", "q3", "q4", "q5", "load_mass", "thrust"]
OUTPUTS = [
    "tau1", "tau4", "shoulder.strength", "elbow.strength", "shoulder.U", "elbow.U",
    "shoulder.fatigue_level", "elbow.fatigue_level", "shoulder.endurance", "stress_index",
]
INPUT_VALUES = [math.radians(-30.0), 0.0, 0.0, math.radians(-90.0), 0.0, 3.5, 24.525]

SHIFT = 28_800.0  # s
DT = 1.0  # s


class Timed:
    """Wraps the FMU2Slave methods used in the loop, accumulating their wall time."""

    def __init__(self, slave: FMU2Slave):
        self.slave = slave
        self.inside = 0.0

    def _call(self, f, *args):
        t0 = time.perf_counter()
        r = f(*args)
        self.inside += time.perf_counter() - t0
        return r

    def setReal(self, vrs, values):
        return self._call(self.slave.setReal, vrs, values)

    def setBoolean(self, vrs, values):
        return self._call(self.slave.setBoolean, vrs, values)

    def doStep(self, t, h):
        return self._call(self.slave.doStep, t, h)

    def getReal(self, vrs):
        return self._call(self.slave.getReal, vrs)


def run_shift(md, unzipdir: str, timed: bool) -> tuple[float, float, int, list[float]]:
    """One shift: (loop wall time, time inside FMU2Slave calls or NaN, steps, final outputs)."""
    var = {v.name: v for v in md.modelVariables}
    in_vr = [var[n].valueReference for n in INPUTS]
    out_vr = [var[n].valueReference for n in OUTPUTS]
    resting_vr = [var["resting"].valueReference]
    assert var["resting"].type == "Boolean" and all(var[n].type == "Real" for n in INPUTS + OUTPUTS)

    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="shift")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal(in_vr, INPUT_VALUES)
    slave.exitInitializationMode()

    fmu = Timed(slave) if timed else slave
    steps = int(round(SHIFT / DT))
    out = []
    t0 = time.perf_counter()
    for i in range(steps):
        t = i * DT
        fmu.setReal(in_vr, INPUT_VALUES)
        fmu.setBoolean(resting_vr, [t % 60.0 >= 30.0])
        fmu.doStep(t, DT)
        out = fmu.getReal(out_vr)
    wall = time.perf_counter() - t0
    slave.terminate()
    slave.freeInstance()
    return wall, fmu.inside if timed else math.nan, steps, out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "ArmFatigue.fmu"))
    ap.add_argument("--repeat", type=int, default=5, help="shifts to run (median reported)")
    ap.add_argument("--driver-ns", type=float, default=None,
                    help="per-step time of bench/drive.c [ns], to estimate the FMU's own share")
    args = ap.parse_args()

    md = read_model_description(args.fmu)
    unzipdir = extract(args.fmu)
    plain = [run_shift(md, unzipdir, timed=False) for _ in range(args.repeat)]
    timed = [run_shift(md, unzipdir, timed=True) for _ in range(args.repeat)]
    walls = sorted(r[0] for r in plain)
    shares = sorted(r[1] / r[0] for r in timed)
    timed_walls = sorted(r[0] for r in timed)
    steps, out = plain[-1][2], plain[-1][3]
    assert out == timed[-1][3]
    wall = statistics.median(walls)
    share = statistics.median(shares)

    print(f"fmpy {sys.modules['fmpy'].__version__}, {args.fmu}")
    print(f"8-hour shift: {steps} steps of {DT} s, {args.repeat} runs plain + {args.repeat} runs timed")
    print(f"wall time of the loop: median {wall * 1e3:.1f} ms  (min {walls[0] * 1e3:.1f}, max {walls[-1] * 1e3:.1f})"
          f"  = {wall / steps * 1e6:.2f} us per step")
    print(f"inside FMU2Slave calls (fmpy + ctypes + FMU): median {share * 100:.1f} % of the wall time"
          f"  (min {shares[0] * 100:.1f}, max {shares[-1] * 100:.1f}; timed runs' wall median"
          f" {statistics.median(timed_walls) * 1e3:.1f} ms)")
    if args.driver_ns is not None:
        own = steps * args.driver_ns * 1e-9
        print(f"the FMU's own code (steps x {args.driver_ns:.1f} ns from bench/drive.c): {own * 1e3:.2f} ms"
              f" = {own / wall * 100:.2f} % of the wall time")
    print("outputs at the end of the shift:")
    for name, value in zip(OUTPUTS, out):
        print(f"  {name:<24} {value:.10g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
