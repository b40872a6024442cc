"""``armfatigue opensim``: an OpenSim trial on the FMU."""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

from .. import artefacts
from ..errors import CommandError, UsageError, number
from ..outputs import ResultDirectory
from . import coupling
from . import report as opensim_report

NAME = "opensim"
SUMMARY = "an OpenSim trial (inverse kinematics .mot, inverse dynamics .sto) on the FMU, against its own arm"

DESCRIPTION = """\
Drive the ArmFatigue FMU with an OpenSim trial: the arm coordinates of one side from an inverse-kinematics
motion (.mot) become the FMU's joints q1..q5 (velocities and accelerations from the filtered motion), and the
trial, repeated back to back with each frame held until the next, runs twice: with load_source = external,
loaded by the inverse dynamics' shoulder and elbow flexion moments (.sto), and with load_source = arm, the FMU's
own dynamics of the same motion and body. Writes opensim_fatigue.csv, opensim_joints.csv, opensim_report.md and
opensim_fatigue.png into --out (replaced whole, in one step) and prints the report: how far the FMU's own torques
are from OpenSim's, and why. The angles are checked against the ranges of a human arm, so that degrees read as
radians (or radians as degrees) are refused, not run."""


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="result directory (new, empty, or an earlier result of this command, which is replaced)")
    p.add_argument("--motion", type=Path, required=True, metavar="IK.mot", help="OpenSim coordinates (.mot)")
    p.add_argument("--moments", type=Path, required=True, metavar="ID.sto",
                   help="OpenSim inverse dynamics of that motion (.sto, columns <coordinate>_moment)")
    p.add_argument("--side", choices=("r", "l"), required=True, help="which arm")
    p.add_argument("--body-mass", type=float, required=True, metavar="KG", help="body mass M [kg] (Eq. 7)")
    p.add_argument("--body-height", type=float, required=True, metavar="M", help="body height H [m] (Eq. 8)")
    p.add_argument("--repeat", type=int, default=1, metavar="N", help="the trial N times back to back (default %(default)s)")
    p.add_argument("--angle-unit", choices=("header", "degrees", "radians"), default="header",
                   help="the unit of the motion's angles: as its header's inDegrees says (default), or this one when "
                        "the header is wrong; a motion that is implausible in the unit used is refused either way")
    p.add_argument("--load-mass", type=float, default=0.0, metavar="KG",
                   help="a mass in the hand, for the FMU's own dynamics only (OpenSim's moments are taken as they are; default %(default)s)")
    p.add_argument("--recovery", choices=tuple(coupling.RECOVERY), default="paper",
                   help="the FMU's recovery_mode: paper (recovery, Eq. 3, only while resting: never during the trial) "
                        "or simultaneous (Eq. 2 and 3 at once); default %(default)s")
    p.add_argument("--cutoff", type=float, default=6.0, metavar="HZ",
                   help="low-pass cutoff of the coordinates before differentiating (default %(default)s Hz, as OpenSim's inverse dynamics of the data)")
    p.add_argument("--osim-model", choices=("auto", *opensim_report.OPENSIM_MODELS, "none"), default="auto",
                   help="whose segments to set beside the FMU's in the report (read from the model files; auto: by the "
                        "coordinate names, hamner for arm_flex_*, arm26 for *_shoulder_elev; default %(default)s)")
    p.add_argument("--fmu", type=Path, default=artefacts.FMU, help="the ArmFatigue FMU (built by `make fmu`; default %(default)s)")


def validate(a: argparse.Namespace) -> None:
    for name, x in (("--body-mass", a.body_mass), ("--body-height", a.body_height), ("--load-mass", a.load_mass),
                    ("--cutoff", a.cutoff)):
        if not math.isfinite(x):
            raise UsageError(f"{name} must be a finite number, got {number(x)}")
    # the FMU's limits (src/arm/segments.rs)
    if not 0 < a.body_mass <= 500:
        raise UsageError(f"--body-mass must be in (0, 500] kg, got {number(a.body_mass)}")
    if not 0.3 <= a.body_height <= 3.0:
        raise UsageError(f"--body-height must be in [0.3, 3.0] m, got {number(a.body_height)}")
    if not 0 <= a.load_mass <= 100:
        raise UsageError(f"--load-mass must be in [0, 100] kg, got {number(a.load_mass)}")
    if a.repeat < 1:
        raise UsageError(f"--repeat must be at least 1, got {number(a.repeat)}")


def run(a: argparse.Namespace) -> int:
    """Reads and checks the trial, checks --out, runs the FMU, then writes the result in one step."""
    from ..fmu import Fmu

    validate(a)
    t0 = time.monotonic()
    unit = None if a.angle_unit == "header" else a.angle_unit == "degrees"
    trial = coupling.load_trial(a.motion, a.moments, a.side, a.cutoff, in_degrees=unit)
    coupling.check_repeat(a.repeat, trial)
    n = len(trial.time)
    with ResultDirectory(a.out, NAME) as staging:
        with Fmu(a.fmu) as fmu:
            missing = [v for v in coupling.INPUTS + coupling.OUTPUTS + ["load_source"] if v not in fmu.variables]
            if missing:
                raise CommandError(f"{a.fmu}: variables missing from the FMU: {', '.join(missing)} "
                                   "(rebuild it with `make fmu`)")
            inst = fmu.instance("opensim")
            values = {src: coupling.start_values(trial, a.body_mass, a.body_height, a.load_mass, src, a.recovery)
                      for src in (coupling.LOAD_EXTERNAL, coupling.LOAD_ARM)}
            runs = {src: coupling.run(inst, trial, a.repeat, v) for src, v in values.items()}
            own = runs[coupling.LOAD_ARM].torque[:n]
            cmp = opensim_report.comparison(trial, own)
            check = opensim_report.torso_check(inst, trial, values[coupling.LOAD_ARM])
        coupling.check_finite(runs, check)
        check_stats = None if check is None else [(label, opensim_report.comparison(trial, tq)) for label, tq in check]

        key = opensim_report.MODEL_OF_SCHEME[trial.naming.scheme] if a.osim_model == "auto" else a.osim_model
        osim = opensim_report.OPENSIM_MODELS.get(key)
        segments = opensim_report.segments_md(opensim_report.fmu_segments(a.body_mass, a.body_height), osim,
                                              a.body_mass, a.body_height)
        torso = opensim_report.torso_md(trial, check_stats, cmp)

        from . import figure as opensim_figure

        opensim_report.fatigue_csv(staging / "opensim_fatigue.csv", trial, runs, a.repeat)
        opensim_report.joints_csv(staging / "opensim_joints.csv", trial)
        fig = opensim_figure.figure(staging, trial, runs, cmp, a.repeat, a.recovery)
        text = opensim_report.markdown(trial, a, runs, cmp, segments, torso, fig)
        (staging / opensim_report.REPORT).write_text(text, encoding="utf-8")
        written = sorted(p.name for p in staging.iterdir())
    print(text, end="")
    print(f"wrote {len(written)} files to {a.out} in {time.monotonic() - t0:.1f} s", file=sys.stderr)
    return 0
