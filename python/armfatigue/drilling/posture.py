"""Working distance, stress index, discomfort and Eq. 10 (paper Sec. 5.1.3, Fig. 12-14).

The paper says only that the right shoulder and the hole lie on one horizontal
line in the sagittal plane. Assumed here (stated on the figures and in the
Markdown): the drill is held along the forearm axis (the thrust acts along
it, as in Table 5), its tip `tool_length` (0.30 m) beyond the wrist touches the
hole `hole_height` (0) above the shoulder; two-link inverse kinematics in the
sagittal plane with the upper arm 0.186 H and forearm 0.146 H + tool, elbow
flexion >= 0 (the elbow below the shoulder-hole line); q2 = q3 = q5 = 0,
q1 = -shoulder flexion, q4 = -elbow flexion; the FMU at t = 0 gives the stress
index (Eq. 11) and the discomforts (Eq. 12).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .. import paper
from ..errors import CommandError
from ..fmu import Fmu
from . import case
from .case import Config


def inverse_kinematics(distance: float, l1: float, l2: float, height: float = 0.0) -> tuple[float, float]:
    """(shoulder flexion, elbow flexion) [rad] putting the end of a two-link arm
    (l1 upper arm, l2 forearm + tool) at `distance` forward, `height` above the shoulder."""
    c = (distance**2 + height**2 - l1**2 - l2**2) / (2.0 * l1 * l2)
    if not -1.0 <= c <= 1.0:
        raise CommandError(f"working distance {distance:.3f} m: the hole is out of reach", exit_code=2)
    elbow = math.acos(c)
    # segment directions (sin φ, -cos φ), φ measured from hanging down
    shoulder = math.atan2(distance, -height) - math.atan2(l2 * math.sin(elbow), l1 + l2 * math.cos(elbow))
    return shoulder, elbow


def forward(shoulder: float, elbow: float, l1: float, lf: float, tool: float) -> dict:
    """Points of the planar arm in the sagittal plane: (x forward, z up), shoulder at 0."""
    u = np.array([math.sin(shoulder), -math.cos(shoulder)])
    f = np.array([math.sin(shoulder + elbow), -math.cos(shoulder + elbow)])
    s = np.zeros(2)
    e = s + l1 * u
    w = e + lf * f
    return {"shoulder": s, "elbow": e, "wrist": w, "tip": w + tool * f}


@dataclass
class Sweep:
    label: str
    load: float
    strength_mode: int
    penalty_form: int
    distance: np.ndarray
    shoulder: np.ndarray  # flexion [rad]
    elbow: np.ndarray
    stress: dict  # z -> Eq. 11 along the distances
    d_shoulder: np.ndarray  # Eq. 12, shoulder
    d_elbow: np.ndarray
    d_total: np.ndarray  # the FMU's `discomfort`
    loads: np.ndarray  # (n, 2) flexion loads
    strength: np.ndarray  # (n, 2) Γmax at the reference z (0 when studied)
    hand_error: float  # max |FMU wrist - IK wrist| [m]
    extra: dict = field(default_factory=dict)

    @property
    def mean_stress(self) -> np.ndarray:
        zs = sorted(self.stress)
        return self.stress[0.0] if 0.0 in self.stress else self.stress[zs[len(zs) // 2]]

    def objective(self, w1: float = 1.0, w2: float = 1.0) -> np.ndarray:
        """Eq. 10: w1 stress/max(stress) + w2 discomfort/max(discomfort) (population mean)."""
        s = self.mean_stress
        d = self.d_total
        ms, md = s.max(), d.max()
        return (w1 * s / ms if ms > 0 else 0.0) + (w2 * d / md if md > 0 else 0.0)

    def optimum(self, w1: float = 1.0, w2: float = 1.0) -> int:
        return int(np.argmin(self.objective(w1, w2)))


def sweep(fmu: Fmu, cfg: Config, load: float, distances: np.ndarray, zs, *, strength_mode=case.STRENGTH_POSTURE,
          penalty_form=case.PENALTY_VANISHING, label="", progress=None, overrides: dict | None = None) -> Sweep:
    inst = fmu.instance(f"posture{label}")
    l1, lf = cfg.upper_arm, cfg.forearm
    l2 = lf + cfg.tool_length
    n = len(distances)
    sh, el = np.zeros(n), np.zeros(n)
    stress = {z: np.zeros(n) for z in zs}
    ds, de, dt = np.zeros(n), np.zeros(n), np.zeros(n)
    loads, strength = np.zeros((n, 2)), np.zeros((n, 2))
    hand_err = 0.0
    zs = list(zs)
    z_ref = 0.0 if 0.0 in zs else zs[len(zs) // 2]
    for i, d in enumerate(distances):
        s, e = inverse_kinematics(float(d), l1, l2, cfg.hole_height)
        sh[i], el[i] = s, e
        wrist = forward(s, e, l1, lf, cfg.tool_length)["wrist"]
        for z in zs:
            inst.start(case.values(cfg, load, z, q1=-s, q4=-e, strength_mode=strength_mode,
                                   **{"discomfort.penalty_form": penalty_form}, **(overrides or {})))
            stress[z][i] = inst.real("stress_index")
            if z == z_ref:
                vals = inst.reals(["shoulder.discomfort", "elbow.discomfort", "discomfort", "shoulder.load",
                                   "elbow.load", "shoulder.strength_max", "elbow.strength_max", "hand_x", "hand_y", "hand_z"])
                ds[i], de[i], dt[i] = vals[0:3]
                loads[i] = vals[3:5]
                strength[i] = vals[5:7]
                hx, hy, hz = vals[7:10]
                hand_err = max(hand_err, math.hypot(hx - wrist[0], hz - wrist[1]), abs(hy))
        if progress:
            progress.update()
    return Sweep(label, load, strength_mode, penalty_form, np.asarray(distances, float), sh, el, stress, ds, de, dt,
                 loads, strength, hand_err)


@dataclass
class ParetoPoint:
    w1: float
    index: int
    distance: float
    stress_norm: float
    discomfort_norm: float


def pareto(sw: Sweep, n: int) -> list[ParetoPoint]:
    s = sw.mean_stress / sw.mean_stress.max()
    d = sw.d_total / sw.d_total.max()
    out = []
    for w1 in np.linspace(0.0, 1.0, n):
        i = sw.optimum(w1, 1.0 - w1)
        out.append(ParetoPoint(float(w1), i, float(sw.distance[i]), float(s[i]), float(d[i])))
    return out


def paper_posture_point(cfg: Config) -> dict:
    """Where the paper's optimal angles (shoulder 22°, elbow 98°) put the wrist and drill tip under our geometry."""
    p = forward(math.radians(paper.OPTIMUM_SHOULDER_DEG), math.radians(paper.OPTIMUM_ELBOW_DEG), cfg.upper_arm,
                cfg.forearm, cfg.tool_length)
    return {k: v.copy() for k, v in p.items()}


def distance_grid(cfg: Config) -> np.ndarray:
    lo, hi = cfg.distances
    step = 0.01 if cfg.fast else 0.001
    n = int(round((hi - lo) / step)) + 1
    return np.linspace(lo, hi, n)
