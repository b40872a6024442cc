"""The drilling study with per-joint fatigue rates: the k fitted to the evidence beside the paper's k = 1.

The fitted shoulder and elbow k come from the Rust MET comparison (armfatigue.met.results: Frey-Law & Avin 2010's
shoulder and elbow power models, fitted on Ma et al. 2011's grid); they are set on the FMU as the
per-joint parameters `shoulder.fatigue_rate` and `elbow.fatigue_rate` (1/s), the recovery rate stays
the paper's 2.4 min^-1. Each joint's endurance time, the worker's (the first joint to give out) and the
shortest safe rest per hole are recomputed on the FMU exactly as for the paper's k (tables, cycles).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from .. import paper
from ..fmu import Fmu
from . import case, cycles
from .case import Config
from .tables import discard_time


@dataclass
class RatesRow:
    load: float
    z: float
    k_per_min: dict  # joint -> k [1/min] used
    et: dict  # joint -> endurance time of that joint alone [s]
    worker_et: float  # the first joint to give out [s]
    worker_joint: str
    rest: cycles.RestResult


def with_rates(cfg: Config, k_per_min: dict) -> Config:
    """cfg whose FMU runs use these per-joint fatigue rates (1/min, converted to the FMU's 1/s)."""
    extra = dict(cfg.extra)
    for j, k in k_per_min.items():
        extra[f"{j}.fatigue_rate"] = k / 60.0
    return dataclasses.replace(cfg, extra=extra)


def recompute(fmu: Fmu, cfg: Config, k_per_min: dict, tol: float, progress=None) -> list[RatesRow]:
    """Endurance times and shortest safe rests on the FMU with per-joint k [1/min]."""
    cfg_k = with_rates(cfg, k_per_min)
    inst = fmu.instance("fitted rates")
    rows = []
    for load in cfg.loads:
        for z in cfg.zs:
            inst.start(case.values(cfg_k, load, z, stop=True))
            worker = discard_time(inst)
            which = "+".join(j for j in paper.JOINTS if inst.boolean(f"{j}.exhausted")) if math.isfinite(worker) else "-"
            et = {}
            for j in paper.JOINTS:
                inst.start(case.values(cfg_k, load, z, stop=True, isolate=j))
                et[j] = discard_time(inst)
            rest = cycles.shortest_rest(inst, cfg_k, load, z, tol, progress)
            rows.append(RatesRow(load, z, dict(k_per_min), et, worker, which or "?", rest))
    return rows
