"""The FMU driven by an OpenSim trial: a motion (.mot) and its inverse dynamics (.sto).

The trial is repeated back to back and each sample is held until the next
(zero-order hold): sample i of repetition r is the FMU's input from
T = r·P + (t_i − t_0) for t_{i+1} − t_i, the last sample for the mean
interval, so one repetition lasts P = n × the mean interval. Velocities and
accelerations are computed on one trial (armfatigue.opensim.motion), not across the
seam between repetitions, where the posture jumps back to the first frame.

Two runs: ``external`` (the fatigue loads are OpenSim's flexion moments) and
``arm`` (the FMU's own inverse dynamics of the same motion and body). Both
read the FMU's own torques −τ1, −τ4 (flexion moments), which depend on the
motion only and so are the same in both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..drilling import case
from ..errors import CommandError, UsageError, number
from .motion import Naming, check_angles, check_uniform, find_naming, fmu_joints, sample_interval, smooth
from .storage import Storage, read_storage

LOAD_ARM = 1
LOAD_EXTERNAL = 2
RECOVERY = {"paper": case.RECOVERY_PAPER, "simultaneous": 2}  # the FMU's recovery_mode items
ROLES = ("flexion", "elbow")  # the coordinates whose moments load shoulder and elbow
TIME_MATCH = 0.01  # the moments' times must match the motion's to 1 % of the sampling interval
# the torso's coordinates, when the model has them (reported as a reason for differences)
TORSO = ("pelvis_ty", "pelvis_tilt", "lumbar_extension")
# what the torso's coordinates can be (a rotation [deg] about a horizontal axis, the pelvis's height [m])
TORSO_RANGES = {"pelvis_ty": (-10.0, 10.0), "pelvis_tilt": (-180.0, 180.0), "lumbar_extension": (-180.0, 180.0)}
# |moment| above this at a human shoulder or elbow is not a human arm's [N.m]: the strongest flexion of
# Table 5 (Ma et al. 2010), 75.6 + 4 x 17.5 = 146 N.m at +4 SD, is a seventh of it
MAX_MOMENT = 1000.0


@dataclass(frozen=True)
class Trial:
    """One trial, as the FMU's inputs."""

    motion_path: Path
    moments_path: Path
    side: str
    naming: Naming
    cutoff: float  # Hz
    time: np.ndarray  # (n,) the motion's times [s]
    q: np.ndarray  # (n, 5) filtered joint angles [rad]
    qd: np.ndarray  # (n, 5) [rad/s]
    qdd: np.ndarray  # (n, 5) [rad/s2]
    moments: np.ndarray  # (n, 2) OpenSim's shoulder and elbow flexion moments [N.m]
    moment_names: tuple[str, str]
    torso: dict  # name -> (values, second derivative) of the torso's coordinates in the file

    @property
    def hold(self) -> np.ndarray:
        """How long each sample is held [s]."""
        return np.append(np.diff(self.time), sample_interval(self.time))

    @property
    def period(self) -> float:
        return float(self.time[-1] - self.time[0] + self.hold[-1])

    def schedule(self, repeat: int) -> tuple[np.ndarray, np.ndarray]:
        """Communication points T (n·repeat + 1,) and the sample held from each (n·repeat,)."""
        n = len(self.time)
        starts = self.time - self.time[0]
        times = np.concatenate([r * self.period + starts for r in range(repeat)] + [[repeat * self.period]])
        return times, np.tile(np.arange(n), repeat)


def _span(s: Storage) -> str:
    return f"{s.time[0]:.6g}…{s.time[-1]:.6g} s ({len(s)} rows)"


def _check_torso(motion: Storage, name: str, x: np.ndarray, degrees: bool) -> None:
    lo, hi = TORSO_RANGES[name]
    rotation = not name.endswith(("_tx", "_ty", "_tz"))
    with np.errstate(over="ignore"):  # 1e308 rad is inf degrees: outside the range
        v = (x if degrees else np.degrees(x)) if rotation else x
    bad = (v < lo) | (v > hi)
    if bad.any():
        k = int(np.argmax(bad))
        unit = ("°" if degrees else " rad") if rotation else " m"
        raise UsageError(f"{motion.path}: {name} reaches {number(float(x[k]))}{unit} (data row {k + 1}), outside "
                         f"{lo:g}…{hi:g}{'°' if rotation else ' m'}")


def _check_moments(moments: Storage, names: tuple[str, ...]) -> None:
    for name in names:
        x = moments.column(name)
        k = int(np.argmax(np.abs(x)))
        if abs(x[k]) > MAX_MOMENT:
            raise UsageError(f"{moments.path}: {name} is {number(float(x[k]))} N·m at data row {k + 1}: more than "
                             f"{MAX_MOMENT:g} N·m is no human arm's moment")


def load_trial(motion_path: Path, moments_path: Path, side: str, cutoff: float,
               in_degrees: bool | None = None) -> Trial:
    """Reads and checks both files; every problem is a UsageError (exit code 2).
    `in_degrees` overrides the motion header's unit of the angles."""
    motion = read_storage(motion_path)
    moments = read_storage(moments_path)
    names = find_naming(motion.labels, side, motion_path)
    h = check_uniform(motion.time, motion_path)
    nyquist = 0.5 / h
    if not 0 < cutoff < nyquist:
        raise UsageError(f"--cutoff {number(cutoff)} Hz must lie in (0, {nyquist:g}) Hz, the Nyquist frequency of "
                         f"{motion_path}")
    moment_names = tuple(names.moment(r) for r in ROLES)
    missing = [m for m in moment_names if not moments.has(m)]
    if missing:
        raise UsageError(f"{moments_path}: no column {', '.join(repr(m) for m in missing)} (side {side!r}); "
                         "is it the inverse dynamics of this motion?")
    if len(moments) != len(motion) or np.abs(moments.time - motion.time).max() > TIME_MATCH * h:
        raise UsageError(f"time ranges differ: motion {motion_path} {_span(motion)}, moments {moments_path} "
                         f"{_span(moments)}; the moments must be the inverse dynamics of this motion, frame by frame")
    check_angles(motion, names, in_degrees)
    _check_moments(moments, moment_names)
    q, qd, qdd = smooth(motion.time, fmu_joints(motion, names, in_degrees), cutoff)
    torso = {}
    degrees = motion.degrees(in_degrees)
    for name in TORSO:
        if motion.has(name):
            _check_torso(motion, name, motion.column(name), degrees)
            # translations stay in metres; rotations in radians
            x = motion.column(name) if name.endswith(("_tx", "_ty", "_tz")) else motion.angle(name, in_degrees)
            xf, _, xdd = smooth(motion.time, x, cutoff)
            torso[name] = (xf, xdd)
    return Trial(
        motion_path=Path(motion_path), moments_path=Path(moments_path), side=side, naming=names, cutoff=cutoff,
        time=motion.time, q=q, qd=qd, qdd=qdd,
        moments=np.column_stack([moments.column(m) for m in moment_names]),
        moment_names=moment_names, torso=torso,
    )


@dataclass(frozen=True)
class Run:
    """One FMU run over the repeated trial, at the communication points."""

    load_source: int
    time: np.ndarray  # (m + 1,) [s]
    torque: np.ndarray  # (m + 1, 2) the FMU's own flexion moments −τ1, −τ4 [N.m]
    load: np.ndarray  # (m + 1, 2) Γ that drove the fatigue [N.m]
    strength: np.ndarray  # (m + 1, 2) Γcem [N.m]
    strength_max: np.ndarray  # (m + 1, 2) Γmax [N.m]


INPUTS = [f"{p}{i}" for p in ("q", "qd", "qdd") for i in range(1, 6)] + ["shoulder.torque", "elbow.torque"]
OUTPUTS = ["tau1", "tau4", "shoulder.load", "elbow.load", "shoulder.strength", "elbow.strength",
           "shoulder.strength_max", "elbow.strength_max"]


def start_values(trial: Trial, body_mass: float, body_height: float, load_mass: float, load_source: int,
                 recovery: str = "paper") -> dict:
    """The FMU's parameters and first inputs: the drilling study's defaults (k, R,
    Table 5's fixed strengths at z = 0), the recovery rule (RECOVERY), no thrust,
    the trial's body and first sample."""
    cfg = case.Config(fmu_path=Path(), out=Path(), body_mass=body_mass, body_height=body_height, thrust=0.0)
    first = dict(zip(INPUTS, _inputs(trial, 0)))
    return case.values(cfg, load_mass, 0.0, q1=first.pop("q1"), q4=first.pop("q4"), load_source=load_source,
                       recovery_mode=RECOVERY[recovery], **first)


def _inputs(trial: Trial, i: int) -> list[float]:
    return [*trial.q[i], *trial.qd[i], *trial.qdd[i], *trial.moments[i]]


def run(inst, trial: Trial, repeat: int, values: dict) -> Run:
    """Steps the FMU instance `inst` (armfatigue.fmu.Instance) over the repeated trial."""
    from fmpy.fmi1 import FMICallException

    inst.start(values)
    times, index = trial.schedule(repeat)
    vin, vout = inst.vrs(INPUTS), inst.vrs(OUTPUTS)
    rows = np.empty((len(times), len(OUTPUTS)))
    inputs = np.column_stack([trial.q, trial.qd, trial.qdd, trial.moments])
    slave = inst.slave
    try:
        for k, i in enumerate(index):
            what = f"frame {i} (t = {number(float(times[k]))} s)"
            slave.setReal(vin, inputs[i].tolist())
            rows[k] = slave.getReal(vout)
            slave.doStep(times[k], times[k + 1] - times[k])
        what = "the end of the run"
        rows[-1] = slave.getReal(vout)  # the end of the run; the inputs are still the last sample's
    except FMICallException as e:
        raise inst._fail(what, e) from e
    return Run(
        load_source=values["load_source"], time=times, torque=-rows[:, 0:2], load=rows[:, 2:4],
        strength=rows[:, 4:6], strength_max=rows[:, 6:8],
    )


def check_repeat(repeat: int, trial: Trial, max_steps: int = 10_000_000) -> None:
    """At most `max_steps` FMU steps (the histories are kept in memory)."""
    if repeat * len(trial.time) > max_steps:
        raise UsageError(f"--repeat {number(repeat)}: {number(repeat * len(trial.time))} steps is more than "
                         f"{number(max_steps)}")


def check_finite(runs: dict, *more) -> None:
    """A run whose outputs are not all finite is a failure (exit code 1), never a report of inf or nan."""
    arrays = [(f"load_source {r.load_source}", a) for r in runs.values()
              for a in (r.torque, r.load, r.strength, r.strength_max)]
    arrays += [(label, np.asarray(t)) for extra in more if extra for label, t in extra]
    for label, a in arrays:
        if not np.all(np.isfinite(a)):
            raise CommandError(f"the FMU returned a value that is not finite ({label}); nothing was written")


def stats(a: np.ndarray, b: np.ndarray) -> dict:
    """How far b (the FMU) is from a (OpenSim): RMS of the difference, Pearson's
    correlation, the least-squares factor s of a ≈ s·b, and both RMS values."""
    d = b - a
    sa, sb = float(np.std(a)), float(np.std(b))
    r = float(np.mean((a - a.mean()) * (b - b.mean())) / (sa * sb)) if sa > 0 and sb > 0 else math.nan
    bb = float(np.dot(b, b))
    return {
        "rms_diff": float(np.sqrt(np.mean(d * d))),
        "mean_diff": float(np.mean(d)),
        "correlation": r,
        "factor": float(np.dot(a, b) / bb) if bb > 0 else math.nan,
        "rms_opensim": float(np.sqrt(np.mean(a * a))),
        "rms_fmu": float(np.sqrt(np.mean(b * b))),
        "n": int(len(a)),
    }
