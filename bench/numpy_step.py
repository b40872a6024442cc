#!/usr/bin/env python3
"""A straightforward NumPy implementation of one ArmFatigue step, timed
beside the FMU's step.

The step is bench/drive.c's: the drilling posture (q1 = -30 deg, q4 = -90 deg,
3.5 kg tool 0.02 m beyond the wrist, 24.525 N thrust), 30 s work / 30 s rest,
0.1 s steps, and the same 10 outputs. Each NumPy step does what the FMU does
for it, from scratch, as a plain script would:

* the inverse dynamics at the posture: the modified-DH chain of Table 3 as
  five 4x4 homogeneous matrices, the frames' origins and axes, and the static
  torques tau = -sum_b J_b^T F_b of gravity on the upper arm, forearm and tool
  and the thrust on the hand (the arm is still, so Newton-Euler reduces to this);
* the flexion loads of shoulder and elbow against Table 5's strengths;
* the exact fatigue/recovery step of both joints (Eq. 1-3 solved over the step);
* the outputs: tau1, tau4, strengths, U, fatigue levels, shoulder endurance,
  stress index.

Timed beside it: the same steps through fmpy's FMU2Slave (setReal x 7,
setBoolean, doStep, getReal x 10), and, with --driver, bench/drive.c's raw C
loop on the FMU's shared library. The final outputs of NumPy and FMU2Slave are
compared.

    .venv/bin/python bench/numpy_step.py [--fmu target/fmu/ArmFatigue.fmu]
        [--driver /tmp/target-bench/drive --library /tmp/target-bench/bench-callgrind/libarmfatigue.so]
"""

from __future__ import annotations

import argparse
import math
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

REPO = Path(__file__).resolve().parents[1]

# ---- the paper's worker and task (Table 5; src/arm_model/mod.rs defaults) ----
BODY_MASS, BODY_HEIGHT, GRAVITY, TOOL_OFFSET = 70.0, 1.70, 9.81, 0.02
LOAD_MASS, THRUST = 3.5, 24.525
K, R = 1.0 / 60.0, 2.4 / 60.0  # fatigue and recovery rates, 1/s
GMAX = np.array([75.620, 75.141])  # shoulder, elbow flexion strength (Table 5, z = 0)
ENDURANCE_CAP = 86_400.0
Q = np.array([math.radians(-30.0), 0.0, 0.0, math.radians(-90.0), 0.0])
DT = 0.1
STEPS_PER_CYCLE, WORK_STEPS = 600, 300

# ---- the chain: Table 3 (modified DH), Eq. 7-8 ----
ALPHA = np.array([-1, -1, -1, -1, 1]) * (math.pi / 2)
THETA_INI = np.array([-math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0, 0.0])
ARM = 0.051 * BODY_MASS
M_U, M_F = 0.549 * ARM, 0.451 * ARM
H_U, H_F = 0.186 * BODY_HEIGHT, 0.146 * BODY_HEIGHT
R_L = np.array([0.0, 0.0, -H_U, 0.0, 0.0])

OUTPUTS = [
    "tau1", "tau4", "shoulder.strength", "elbow.strength", "shoulder.U", "elbow.U",
    "shoulder.fatigue_level", "elbow.fatigue_level", "shoulder.endurance", "stress_index",
]
INPUTS = ["q1", "q2", "q3", "q4", "q5", "load_mass", "thrust"]


def dh(alpha: float, theta: float, r: float) -> np.ndarray:
    """T = Rx(alpha) Rz(theta) Tz(r), d = 0 (Eq. 6)."""
    ca, sa, ct, st = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return np.array([
        [ct, -st, 0.0, 0.0],
        [ca * st, ca * ct, -sa, -sa * r],
        [sa * st, sa * ct, ca, ca * r],
        [0.0, 0.0, 0.0, 1.0],
    ])


def torques(q: np.ndarray, load_mass: float, thrust: float) -> np.ndarray:
    """Static actuator torques (robotics sign) at posture q."""
    t = np.eye(4)
    origins, axes = np.empty((5, 3)), np.empty((5, 3))
    for j in range(5):
        t = t @ dh(ALPHA[j], THETA_INI[j] + q[j], R_L[j])
        origins[j], axes[j] = t[:3, 3], t[:3, 2]
    shoulder, elbow = origins[0], origins[2]
    forearm = -axes[4]
    hand = elbow + H_F * forearm
    g = np.array([0.0, 0.0, -GRAVITY])
    # (point, force, number of joints that carry it)
    bodies = (
        (shoulder + 0.5 * (elbow - shoulder), M_U * g, 3),
        (elbow + 0.5 * H_F * forearm, M_F * g, 5),
        (hand + TOOL_OFFSET * forearm, load_mass * g, 5),
        (hand, -thrust * forearm, 5),
    )
    tau = np.zeros(5)
    for point, force, n in bodies:
        jv = np.cross(axes[:n], point - origins[:n])  # linear Jacobian columns, as rows
        tau[:n] -= jv @ force
    return tau


def numpy_step(x: np.ndarray, u: np.ndarray, resting: bool, dt: float, tau=None):
    """One step from capacities x = Gcem/Gmax and indices U (both joints); the new
    state and the 10 outputs. `tau`: torques computed beforehand (else computed here)."""
    if tau is None:
        tau = torques(Q, LOAD_MASS, THRUST)
    load = np.maximum(0.0, -tau[[0, 3]])
    f = load / GMAX
    if resting:  # Eq. 3: recovery towards Gmax; U constant
        x1 = 1.0 + (x - 1.0) * np.exp(-R * dt)
        u1 = u
        endurance = ENDURANCE_CAP
    else:  # Eq. 2: x = x0 exp(-k f t); Eq. 1: dU/dt = f/x^2, integrated exactly
        b = K * f
        x1 = x * np.exp(-b * dt)
        u1 = u + f * np.expm1(2.0 * b * dt) / (2.0 * b * x * x)
        # time until x falls to f (shoulder), capped
        endurance = min(math.log(x1[0] / f[0]) / b[0], ENDURANCE_CAP) if x1[0] > f[0] else 0.0
    x1 = np.minimum(x1, 1.0)
    level = -np.log(x1)
    out = (tau[0], tau[3], x1[0] * GMAX[0], x1[1] * GMAX[1], u1[0], u1[1], level[0], level[1],
           endurance, float(np.sum(f * f)))
    return x1, u1, out


def run_numpy(n: int, cached: bool = False):
    """n steps; with `cached`, the torques are computed once, as the FMU caches them."""
    x, u = np.ones(2), np.zeros(2)
    out = ()
    t0 = time.perf_counter()
    tau = torques(Q, LOAD_MASS, THRUST) if cached else None
    for i in range(n):
        x, u, out = numpy_step(x, u, (i % STEPS_PER_CYCLE) >= WORK_STEPS, DT, tau)
    return time.perf_counter() - t0, out


def run_fmpy(md, unzipdir: str, n: int):
    var = {v.name: v for v in md.modelVariables}
    in_vr = [var[k].valueReference for k in INPUTS]
    out_vr = [var[k].valueReference for k in OUTPUTS]
    resting_vr = [var["resting"].valueReference]
    values = [float(v) for v in Q] + [LOAD_MASS, THRUST]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="numpy_step")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.setReal(in_vr, values)
    slave.exitInitializationMode()
    out = []
    t0 = time.perf_counter()
    for i in range(n):
        slave.setReal(in_vr, values)
        slave.setBoolean(resting_vr, [(i % STEPS_PER_CYCLE) >= WORK_STEPS])
        slave.doStep(i * DT, DT)
        out = slave.getReal(out_vr)
    wall = time.perf_counter() - t0
    slave.terminate()
    slave.freeInstance()
    return wall, out


def run_driver(driver: str, library: str, n: int) -> float:
    text = subprocess.run([driver, library, str(n)], check=True, capture_output=True, text=True).stdout
    return float(re.search(r"per step ([0-9.]+) ns", text).group(1)) * 1e-9


def median_per_step(runs, n):
    per = sorted(r[0] / n for r in runs)
    return statistics.median(per), per[0], per[-1]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(REPO / "target" / "fmu" / "ArmFatigue.fmu"))
    ap.add_argument("--steps", type=int, default=20_000, help="steps per timed run (NumPy and FMU2Slave)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--driver", help="bench/drive.c binary, for the raw C-driver cost")
    ap.add_argument("--library", help="the FMU's shared library, for --driver")
    ap.add_argument("--driver-steps", type=int, default=1_000_000)
    args = ap.parse_args()

    n = args.steps
    md = read_model_description(args.fmu)
    unzipdir = extract(args.fmu)

    np_runs = [run_numpy(n) for _ in range(args.repeat)]
    cached_runs = [run_numpy(n, cached=True) for _ in range(args.repeat)]
    fmu_runs = [run_fmpy(md, unzipdir, n) for _ in range(args.repeat)]
    np_med, np_min, np_max = median_per_step(np_runs, n)
    nc_med, nc_min, nc_max = median_per_step(cached_runs, n)
    fmu_med, fmu_min, fmu_max = median_per_step(fmu_runs, n)

    print(f"numpy {np.__version__}, {n} steps of {DT} s (30 s work / 30 s rest), {args.repeat} runs each")
    print(f"NumPy step:       median {np_med * 1e6:9.3f} us  (min {np_min * 1e6:.3f}, max {np_max * 1e6:.3f})")
    print(f"  torques cached: median {nc_med * 1e6:9.3f} us  (min {nc_min * 1e6:.3f}, max {nc_max * 1e6:.3f})"
          f"   (the fatigue step and outputs alone)")
    print(f"FMU2Slave step:   median {fmu_med * 1e6:9.3f} us  (min {fmu_min * 1e6:.3f}, max {fmu_max * 1e6:.3f})"
          f"   NumPy / FMU2Slave = {np_med / fmu_med:.1f}")
    if args.driver:
        per = sorted(run_driver(args.driver, args.library, args.driver_steps) for _ in range(args.repeat))
        c_med = statistics.median(per)
        print(f"C driver step:    median {c_med * 1e6:9.3f} us  (min {per[0] * 1e6:.3f}, max {per[-1] * 1e6:.3f};"
              f" {args.driver_steps} steps a run)   NumPy / C driver = {np_med / c_med:.0f}"
              f" (torques cached: {nc_med / c_med:.0f})")

    assert np_runs[-1][1] == cached_runs[-1][1]
    a, b = np.array(np_runs[-1][1]), np.array(fmu_runs[-1][1])
    rel = np.abs(a - b) / np.maximum(np.abs(b), 1e-300)
    print(f"final outputs after {n} steps, NumPy vs FMU (largest relative difference {rel.max():.1e}):")
    for name, x, y in zip(OUTPUTS, a, b):
        print(f"  {name:<24} {x:.12g}  {y:.12g}")
    return 0 if rel.max() < 1e-9 else 1


if __name__ == "__main__":
    sys.exit(main())
