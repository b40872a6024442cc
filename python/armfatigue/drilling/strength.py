"""Flexion strength over the joint range (paper Fig. 5), from the FMU's posture regression.

strength_mode = 1: the FMU's posture regression (an assumption, docs/model.md:
the form attributed to Stobbe (1982) in Chaffin's Occupational Biomechanics,
scaled to Table 5 at α_E = α_S = 90°). The
study reads `J.strength_max` at t = 0 while sweeping one joint's flexion
with the other held at a few angles.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..fmu import Fmu
from . import case
from .case import Config


@dataclass
class StrengthSweep:
    joint: str  # whose strength
    swept: str  # which flexion is swept ("elbow" or "shoulder")
    angles_deg: np.ndarray
    other_deg: float  # the other joint's flexion
    zs: tuple
    values: np.ndarray  # (n_angles, n_z) Γmax [N.m]


ELBOW_RANGE = (0.0, 150.0)
SHOULDER_RANGE = (0.0, 180.0)
SHOULDER_FOR_ELBOW = (0.0, 30.0, 60.0, 90.0)  # shoulder flexion held while sweeping the elbow
ELBOW_FOR_SHOULDER = (0.0, 45.0, 90.0, 135.0)  # elbow flexion held while sweeping the shoulder


def strength_sweeps(fmu: Fmu, cfg: Config, progress=None) -> list[StrengthSweep]:
    inst = fmu.instance("strength")
    step = 15.0 if cfg.fast else 2.5
    zs = tuple(cfg.zs)
    out = []
    plan = [("elbow", ELBOW_RANGE, s) for s in SHOULDER_FOR_ELBOW] + [("shoulder", SHOULDER_RANGE, e) for e in ELBOW_FOR_SHOULDER]
    for joint, (lo, hi), other in plan:
        angles = np.arange(lo, hi + 1e-9, step)
        vals = np.zeros((len(angles), len(zs)))
        for i, a in enumerate(angles):
            elbow, shoulder = (a, other) if joint == "elbow" else (other, a)
            for k, z in enumerate(zs):
                inst.start(case.values(cfg, cfg.loads[0], z, q1=-math.radians(shoulder), q4=-math.radians(elbow),
                                       strength_mode=case.STRENGTH_POSTURE))
                vals[i, k] = inst.real(f"{joint}.strength_max")
        out.append(StrengthSweep(joint, joint, angles, other, zs, vals))
        if progress:
            progress.update()
    return out
