"""The OpenSim coupling's output: the CSV files, the comparison of the FMU's own
torques with OpenSim's, and its reasons (segments, the moving torso), in Markdown."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from .. import paper
from ..formatting import md_table, num, write_csv
from . import coupling
from .motion import smooth

JOINTS = paper.JOINTS
END_MARGIN = 0.3  # s: the filtered derivatives (OpenSim's and ours) are unreliable nearer the ends (test_opensim)
REPORT = "opensim_report.md"

# The OpenSim models' arm segments in their default pose, read from the model files
# (the scaled subject02_registered.osim of Hamner, Seth & Delp 2010, J Biomech 43(14),
# and OpenSim's arm26.osim, both of the opensim-models distribution): upper arm mass
# and shoulder -> elbow length, forearm + hand mass, elbow -> wrist length and centre
# of mass from the elbow. None: not given.
OPENSIM_MODELS = {
    "hamner": {"label": "Hamner subject02_registered.osim", "upper_mass": 1.782, "upper_length": 0.2724,
               "forearm_mass": 1.466, "forearm_length": 0.2685, "forearm_com": 0.1905},
    "arm26": {"label": "arm26.osim", "upper_mass": 1.8646, "upper_length": 0.2907,
              "forearm_mass": 1.5343, "forearm_length": None, "forearm_com": 0.1815},
}
MODEL_OF_SCHEME = {"gait": "hamner", "arm26": "arm26"}
RECOVERY_TEXT = {
    "paper": "the paper's recovery rule (Eq. 3 only while resting, so no recovery during the trial)",
    "simultaneous": "recovery_mode simultaneous (Eq. 2 and Eq. 3 at once: recovery whenever a load is below the "
                    "steady state)",
}


def fmu_segments(body_mass: float, body_height: float) -> dict:
    """The FMU's segments (src/arm/segments.rs): Eq. 7 masses, Eq. 8 lengths, uniform
    solid cylinders of radius 0.125 h with the centre of mass at mid-length; the
    forearm's moment of inertia about the elbow m(3r² + h²)/12 + m(h/2)² (Eq. 9
    and the parallel axes)."""
    arm = 0.051 * body_mass
    h_u, h_f = 0.186 * body_height, 0.146 * body_height
    m_u, m_f = 0.549 * arm, 0.451 * arm
    r_f = 0.125 * h_f
    return {"upper_mass": m_u, "upper_length": h_u, "forearm_mass": m_f, "forearm_length": h_f,
            "forearm_com": h_f / 2, "forearm_inertia_elbow": m_f * (3 * r_f**2 + h_f**2) / 12 + m_f * (h_f / 2) ** 2}


def segments_md(fmu: dict, osim: dict | None, body_mass: float, body_height: float) -> str:
    def fmt(x, nd=4):
        return "—" if x is None else num(x, nd)

    def ratio(a, b):
        return "—" if a is None or b is None else f"{a / b:.3f}"

    o = osim or {}
    first = {k: (d["forearm_mass"] * d["forearm_com"] if d.get("forearm_com") else None) for k, d in
             (("fmu", fmu), ("osim", o))}
    rows = [
        ["upper arm mass [kg]", fmt(fmu["upper_mass"]), fmt(o.get("upper_mass")), ratio(o.get("upper_mass"), fmu["upper_mass"])],
        ["shoulder → elbow [m]", fmt(fmu["upper_length"]), fmt(o.get("upper_length")),
         ratio(o.get("upper_length"), fmu["upper_length"])],
        ["forearm + hand mass [kg]", fmt(fmu["forearm_mass"]), fmt(o.get("forearm_mass")),
         ratio(o.get("forearm_mass"), fmu["forearm_mass"])],
        ["elbow → wrist [m]", fmt(fmu["forearm_length"]), fmt(o.get("forearm_length")),
         ratio(o.get("forearm_length"), fmu["forearm_length"])],
        ["forearm centre of mass from the elbow [m]", fmt(fmu["forearm_com"]), fmt(o.get("forearm_com")),
         ratio(o.get("forearm_com"), fmu["forearm_com"])],
        ["forearm first moment m·c [kg·m] (elbow gravity moment / g at 90°)", fmt(first["fmu"]), fmt(first["osim"]),
         ratio(first["osim"], first["fmu"])],
        ["forearm inertia about the elbow [kg·m²]", fmt(fmu["forearm_inertia_elbow"]),
         "≥ " + fmt(o["forearm_mass"] * o["forearm_com"] ** 2) if o.get("forearm_com") else "—",
         "≥ " + ratio(o["forearm_mass"] * o["forearm_com"] ** 2, fmu["forearm_inertia_elbow"]) if o.get("forearm_com")
         else "—"],
    ]
    head = ["segment", f"FMU (Eq. 7–9, {body_mass:g} kg, {body_height:g} m)",
            f"OpenSim ({o['label']})" if osim else "OpenSim (not given)", "OpenSim / FMU"]
    text = md_table(head, rows, "lrrr")
    if osim and o.get("forearm_com"):
        text += ("\n\nThe OpenSim model's forearm inertia about the elbow is not among the segments above; m·c² is its lower "
                 "bound (the parallel-axis term alone). The hand's 0.4 kg at the far end puts OpenSim's forearm centre "
                 "of mass at " f"{o['forearm_com']:.4g} m where the FMU's uniform cylinder has it at mid-length "
                 f"({fmu['forearm_com']:.4g} m).")
    return text


def comparison(trial: coupling.Trial, fmu_torque: np.ndarray) -> dict:
    """coupling.stats per joint over the whole trial and without its first and last END_MARGIN seconds."""
    t = trial.time
    inner = (t >= t[0] + END_MARGIN) & (t <= t[-1] - END_MARGIN)
    return {
        (j, part): coupling.stats(trial.moments[mask, k], fmu_torque[mask, k])
        for k, j in enumerate(JOINTS) for part, mask in (("all", np.ones_like(inner)), ("inner", inner))
    }


def torso_check(inst, trial: coupling.Trial, values: dict) -> list | None:
    """What the FMU's fixed shoulder misses, put back in two approximate ways (only
    when the motion has the pelvis and lumbar coordinates):

    * the pelvis's vertical acceleration ÿ added to gravity (exact for a shoulder
      that translates vertically with the pelvis); the torques are affine in g,
      so one more run with 2g gives τ(g + ÿ) = τ(g) + ÿ·(τ(2g) − τ(g))/g;
    * the torso's pitch θ = pelvis_tilt + lumbar_extension (sagittal-plane sum)
      added to the shoulder flexion, q1 − θ, with its derivatives (the FMU's
      first axis is the torso's pitch axis), and the vertical acceleration.

    Returns [(label, torques (n, 2))] over one trial, or None."""
    if not all(name in trial.torso for name in coupling.TORSO):
        return None
    n = len(trial.time)
    g = values["gravity"]
    ydd = trial.torso["pelvis_ty"][1][:, None]
    pitch = trial.torso["pelvis_tilt"][0] + trial.torso["lumbar_extension"][0]
    _, pd, pdd = smooth(trial.time, pitch, trial.cutoff)
    q, qd, qdd = trial.q.copy(), trial.qd.copy(), trial.qdd.copy()
    q[:, 0] -= pitch
    qd[:, 0] -= pd
    qdd[:, 0] -= pdd
    tilted = dataclasses.replace(trial, q=q, qd=qd, qdd=qdd)
    out = []
    for label, tr in (("+ pelvis vertical acceleration in gravity", trial),
                      ("+ torso pitch in q1, and the vertical acceleration", tilted)):
        one = coupling.run(inst, tr, 1, {**values, "load_source": coupling.LOAD_ARM}).torque[:n]
        two = coupling.run(inst, tr, 1, {**values, "load_source": coupling.LOAD_ARM, "gravity": 2 * g}).torque[:n]
        out.append((label, one + ydd * (two - one) / g))
    return out


def torso_md(trial: coupling.Trial, check, base: dict) -> str:
    if check is None:
        return ("The motion has no pelvis or lumbar coordinates (`pelvis_ty`, `pelvis_tilt`, `lumbar_extension`): the "
                "model's shoulder is fixed like the FMU's, and the torso adds nothing.")
    y, ydd = trial.torso["pelvis_ty"]
    pitch = np.degrees(trial.torso["pelvis_tilt"][0] + trial.torso["lumbar_extension"][0])
    g = paper.GRAVITY
    lines = [
        f"The torso moves: the pelvis rises and falls {100 * (y.max() - y.min()):.1f} cm with vertical accelerations "
        f"{ydd.min():.1f}…{ydd.max():+.1f} m/s², so the shoulder feels an effective gravity of "
        f"{g + ydd.min():.1f}…{g + ydd.max():.1f} m/s² instead of {g:g}; the torso pitches "
        f"{pitch.min():.1f}…{pitch.max():.1f}° (pelvis_tilt + lumbar_extension; negative = leaning forward) and "
        "turns about the vertical. OpenSim's moments include all of this; the FMU's base is fixed and upright. "
        "Putting two parts of it back into the FMU's own torques (approximately: see docs/opensim.md):",
        "",
    ]
    rows = [["FMU's own torques (fixed shoulder)"] + _cells(base)]
    for label, st in check:
        rows.append([label] + _cells(st))
    lines.append(md_table(["FMU variant", "shoulder RMS diff [N·m]", "shoulder r", "shoulder factor",
                           "elbow RMS diff [N·m]", "elbow r", "elbow factor"], rows, "lrrrrrr"))
    return "\n".join(lines)


def _cells(st: dict) -> list[str]:
    return [num(st[(j, "all")][k], nd) for j in JOINTS for k, nd in (("rms_diff", 2), ("correlation", 3), ("factor", 2))]


def comparison_md(cmp: dict) -> str:
    rows = []
    for j in JOINTS:
        for part, label in (("all", "whole trial"), ("inner", f"without the first and last {END_MARGIN:g} s")):
            s = cmp[(j, part)]
            rows.append([j, label, str(s["n"]), num(s["rms_diff"], 3), num(s["mean_diff"], 3), num(s["correlation"], 4),
                         num(s["factor"], 3), num(s["rms_opensim"], 3), num(s["rms_fmu"], 3)])
    return md_table(["joint", "samples", "n", "RMS(FMU − OpenSim) [N·m]", "mean(FMU − OpenSim) [N·m]", "correlation r",
                     "factor s (OpenSim ≈ s·FMU)", "RMS OpenSim [N·m]", "RMS FMU [N·m]"], rows, "llrrrrrrr")


def markdown(trial, args, runs: dict, cmp: dict, segments: str, torso: str, figure: Path | None) -> str:
    ext, arm = runs[coupling.LOAD_EXTERNAL], runs[coupling.LOAD_ARM]
    duration = ext.time[-1]
    names = trial.naming.coordinates
    s0, e0 = trial.moment_names
    end = [[j, num(ext.strength_max[0, k], 3), num(ext.strength[-1, k], 3), num(arm.strength[-1, k], 3),
            num(100 * (1 - ext.strength[-1, k] / ext.strength_max[-1, k]), 2),
            num(100 * (1 - arm.strength[-1, k] / arm.strength_max[-1, k]), 2)] for k, j in enumerate(JOINTS)]
    text = [
        "# OpenSim trial on the ArmFatigue FMU",
        "",
        f"Motion `{trial.motion_path}` and its inverse dynamics `{trial.moments_path}`, side `{trial.side}` "
        f"({trial.naming.scheme} naming: {', '.join(f'{r} `{c}`' for r, c in names.items())}); "
        f"{len(trial.time)} frames, {trial.time[0]:.6g}…{trial.time[-1]:.6g} s, repeated {args.repeat} × back to back "
        f"({duration:.6g} s, zero-order hold: each frame held until the next). Body {args.body_mass:g} kg, "
        f"{args.body_height:g} m; load in the hand {args.load_mass:g} kg (FMU arm mode only: OpenSim's moments have "
        f"none). Strength: Table 5's fixed means; k = 1/min, R = 2.4/min; " + RECOVERY_TEXT[args.recovery] + ".",
        "",
        "Joints: q1 = −arm_flex, q2 = +arm_add, q3 = +arm_rot, q4 = −elbow_flex, q5 = +pro_sup (the same body-fixed "
        f"sequence as OpenSim's shoulder; docs/opensim.md). Angles low-pass filtered at {trial.cutoff:g} Hz "
        "(3rd-order Butterworth, forward and backward, after padding with the odd reflection, as OpenSim's "
        "inverse dynamics), velocities and accelerations from a quintic spline through them.",
        "",
        f"## Torques: the FMU's own (−τ1, −τ4) against OpenSim's (`{s0}`, `{e0}`)",
        "",
        "Flexion moments, positive = flexion, over one repetition (the others repeat it).",
        "",
        comparison_md(cmp),
        "",
        "## Why they differ",
        "",
        "**Segments.** The FMU's arm comes from body mass and height alone (Eq. 7–8), the OpenSim model's from its "
        "scaled bodies:",
        "",
        segments,
        "",
        "**A fixed shoulder against a moving torso.** " + torso,
        "",
        "**Rotation sequences.** They are the same: OpenSim's shoulder is body-fixed Z (flexion) → X (adduction) → "
        "Y (rotation) in the torso frame, the FMU's modified-DH chain turns about the same axes in the same order "
        "(lateral, forward, along the humerus; q = 0 both hanging), so the angles map one to one and the flexion "
        "moments are the same generalized forces (checked at known postures through the FMU's hand position). "
        "Beyond the shoulder the chains are not the same: the FMU's elbow axis is perpendicular to the humerus and "
        "its forearm a cylinder about its own axis, so q5 (pronation) moves no mass; the OpenSim forearm is ulna, "
        "radius and hand, each with its own mass and joint axes (their orientations were not read from the model and "
        "not checked here).",
        "",
        "## Fatigue",
        "",
        md_table(["joint", "Γmax [N·m]", "Γcem end, external [N·m]", "Γcem end, arm [N·m]", "loss external [%]",
                  "loss arm [%]"], end, "lrrrrr"),
        "",
        "`opensim_fatigue.csv`: the histories at every communication point, full precision; the last row is the end "
        "of the run (its inputs are the last frame's). `opensim_joints.csv`: the FMU's joint inputs over one "
        "repetition.",
    ]
    if figure is not None:
        text += ["", f"Figure: `{figure.name}`."]
    return "\n".join(text) + "\n"


FATIGUE_COLUMNS = [
    "time_s", "repeat", "frame",
    "shoulder.torque_opensim", "elbow.torque_opensim", "shoulder.torque_fmu", "elbow.torque_fmu",
    "shoulder.strength_external", "elbow.strength_external", "shoulder.strength_arm", "elbow.strength_arm",
    "shoulder.strength_max", "elbow.strength_max",
]


def fatigue_csv(path: Path, trial: coupling.Trial, runs: dict, repeat: int) -> None:
    ext, arm = runs[coupling.LOAD_EXTERNAL], runs[coupling.LOAD_ARM]
    _, index = trial.schedule(repeat)
    n = len(trial.time)
    frames = np.append(index, index[-1])
    reps = np.append(np.arange(len(index)) // n, repeat - 1)
    rows = []
    for k, t in enumerate(ext.time):
        i = frames[k]
        rows.append([t, int(reps[k]), int(i), trial.moments[i, 0], trial.moments[i, 1], arm.torque[k, 0],
                     arm.torque[k, 1], ext.strength[k, 0], ext.strength[k, 1], arm.strength[k, 0], arm.strength[k, 1],
                     arm.strength_max[k, 0], arm.strength_max[k, 1]])
    write_csv(path, FATIGUE_COLUMNS, rows)


def joints_csv(path: Path, trial: coupling.Trial) -> None:
    head = ["time_s"] + [f"{p}{i}" for p in ("q", "qd", "qdd") for i in range(1, 6)]
    rows = [[t, *trial.q[i], *trial.qd[i], *trial.qdd[i]] for i, t in enumerate(trial.time)]
    write_csv(path, head, rows)
