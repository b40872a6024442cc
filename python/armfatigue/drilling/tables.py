"""Tables 5 and 6 recomputed on the FMU."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import paper
from ..fmu import Fmu, Instance
from . import case
from .case import Config

ENDURANCE_STEP = 1000.0  # s: any step is exact; Discard ends the step at the exhaustion time
ENDURANCE_LIMIT = 1.0e6  # s: "never" beyond this


def exhausted_now(inst: Instance) -> list[str]:
    """The joints already exhausted (Γcem <= Γ) at the current time."""
    return [j for j in paper.JOINTS if inst.boolean(f"{j}.exhausted")]


def discard_time(inst: Instance, step: float = ENDURANCE_STEP, limit: float = ENDURANCE_LIMIT) -> float:
    """Step until fmi2Discard (stop_at_exhaustion) and return fmi2LastSuccessfulTime; inf if none by `limit`.

    A joint exhausted before the first step (load >= Γmax) gives the current time: the FMU
    discards only a step *inside* which exhaustion is reached, not one that starts exhausted."""
    if exhausted_now(inst):
        return inst.time
    while inst.time < limit:
        if not inst.step(step):
            return inst.stop_time()
    return math.inf


def euler_strength(gmax: float, load_ratio: float, work: float, k: float = case.K_PER_S, dt: float = 1.0) -> float:
    """Γcem after `work` seconds of Eq. 2 by explicit Euler with step dt (the paper's own integration)."""
    g = gmax
    t = 0.0
    while t < work - 1e-12:
        h = min(dt, work - t)
        g *= 1.0 - k * load_ratio * h
        t += h
    return g


def recovery_time(g0: float, gmax: float, p: float = paper.RECOVERY_FRACTION, r: float = case.R_PER_S) -> float:
    """Eq. 5 with the missing ln restored: t = -(1/R) ln((1-p) Γmax / (Γmax - Γcem0))."""
    if g0 >= p * gmax:
        return 0.0
    return -math.log((1.0 - p) * gmax / (gmax - g0)) / r


@dataclass
class Table5Row:
    load: float
    tau: list  # tau1..tau5 [N.m], robotics sign
    shoulder_load: float
    elbow_load: float
    hand: list  # wrist position [m]


@dataclass
class StrengthRow:
    joint: str
    mode: str  # "fixed" or "posture"
    at_z: dict  # z -> Γmax


@dataclass
class Table6Cell:
    load: float
    joint: str
    z: float
    gmax: float
    joint_load: float
    load_ratio: float
    et_discard: float  # stop_at_exhaustion, this joint alone
    et_output: float  # J.endurance at t = 0
    level30: float  # ln(Γmax/Γcem) after W
    u30: float  # Eq. 1 integrated, s
    g30: float
    rec_exact: float  # Eq. 5 from the FMU's Γcem(W)
    rec_check: float  # Γcem/Γmax after resting rec_exact on the FMU
    rec_euler: float  # Eq. 5 from the Euler Γcem(W) with the FMU's load ratio


@dataclass
class WorkerCell:
    load: float
    z: float
    et: float  # stop_at_exhaustion with both joints: the first to give out
    joint: str  # which one
    holes_floor: int
    holes_round: int


def table5(fmu: Fmu, cfg: Config) -> tuple[list[Table5Row], list[StrengthRow]]:
    inst = fmu.instance("table5")
    rows = []
    for load in cfg.loads:
        inst.start(case.values(cfg, load, 0.0))
        tau = inst.reals([f"tau{i}" for i in range(1, 6)])
        sl, el = inst.reals(["shoulder.load", "elbow.load"])
        hand = inst.reals(["hand_x", "hand_y", "hand_z"])
        rows.append(Table5Row(load, tau, sl, el, hand))
    strengths = []
    zs = sorted(set(cfg.zs) | {-2.0, -1.0, 0.0, 1.0, 2.0})
    for mode_name, mode in (("fixed", case.STRENGTH_FIXED), ("posture", case.STRENGTH_POSTURE)):
        at = {j: {} for j in paper.JOINTS}
        for z in zs:
            inst.start(case.values(cfg, cfg.loads[0], z, strength_mode=mode))
            for j, g in zip(paper.JOINTS, inst.reals([f"{j}.strength_max" for j in paper.JOINTS])):
                at[j][z] = g
        strengths += [StrengthRow(j, mode_name, at[j]) for j in paper.JOINTS]
    return rows, strengths


def table6(fmu: Fmu, cfg: Config, progress=None) -> tuple[list[Table6Cell], list[WorkerCell]]:
    inst = fmu.instance("table6")
    cells, workers = [], []
    for load in cfg.loads:
        for z in cfg.zs:
            # the worker: both joints, the first to reach its load stops the run
            inst.start(case.values(cfg, load, z, stop=True))
            et = discard_time(inst)
            which = "-"
            if math.isfinite(et):
                flags = [inst.boolean(f"{j}.exhausted") for j in paper.JOINTS]
                which = "+".join(j for j, f in zip(paper.JOINTS, flags) if f) or "?"
            holes_f = int(math.floor(et / cfg.work + 1e-12)) if math.isfinite(et) else -1
            holes_r = int(math.floor(et / cfg.work + 0.5)) if math.isfinite(et) else -1
            workers.append(WorkerCell(load, z, et, which, holes_f, holes_r))
            for joint in paper.JOINTS:
                inst.start(case.values(cfg, load, z, stop=True, isolate=joint))
                et_d = discard_time(inst)
                inst.start(case.values(cfg, load, z))
                gmax, jl, f, et_o = inst.reals([f"{joint}.{x}" for x in ("strength_max", "load", "load_ratio", "endurance")])
                inst.step(cfg.work)
                level, u, g30 = inst.reals([f"{joint}.{x}" for x in ("fatigue_level", "U", "strength")])
                t_r = recovery_time(g30, gmax)
                inst.set_resting(True)
                if t_r > 0:
                    inst.step(t_r)
                check = inst.real(f"{joint}.strength") / inst.real(f"{joint}.strength_max")
                t_e = recovery_time(euler_strength(gmax, f, cfg.work), gmax)
                cells.append(Table6Cell(load, joint, z, gmax, jl, f, et_d, et_o, level, u, g30, t_r, check, t_e))
                if progress:
                    progress.update()
    return cells, workers
