"""Γcem over time while holding the drill (paper Fig. 6-9)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper
from ..fmu import Fmu
from . import case
from .case import Config


@dataclass
class Curve:
    load: float
    joint: str
    z: float
    t: np.ndarray
    g: np.ndarray  # Γcem [N.m]
    joint_load: float  # Γ [N.m]
    gmax: float
    t_exhausted: float  # from the stop_at_exhaustion run (Table 6)


def holding_curves(fmu: Fmu, cfg: Config, endurance: dict, progress=None) -> list[Curve]:
    """One curve per (load, joint, z), sampled on a common grid up to 1.15 x the
    longest endurance of that (load, joint). `endurance[(load, joint, z)]` is the
    exact exhaustion time from Table 6."""
    n = 60 if cfg.fast else 240
    inst = fmu.instance("holding")
    curves = []
    for load in cfg.loads:
        for joint in paper.JOINTS:
            finite = [endurance[(load, joint, z)] for z in cfg.zs if np.isfinite(endurance[(load, joint, z)])]
            t_end = 1.15 * max(finite) if finite else 600.0
            t_end = max(t_end, 2.0 * cfg.work)
            h = t_end / n
            for z in cfg.zs:
                inst.start(case.values(cfg, load, z))
                gmax, jl = inst.reals([f"{joint}.strength_max", f"{joint}.load"])
                ts, gs = [0.0], [inst.real(f"{joint}.strength")]
                for _ in range(n):
                    inst.step(h)
                    ts.append(inst.time)
                    gs.append(inst.real(f"{joint}.strength"))
                curves.append(Curve(load, joint, z, np.array(ts), np.array(gs), jl, gmax, endurance[(load, joint, z)]))
                if progress:
                    progress.update()
    return curves
