"""Work-rest schedules (paper Sec. 5.1.2, Fig. 10-11).

A schedule is W seconds of drilling (one hole) and r seconds of rest, repeated.
In the paper's recovery mode Γcem falls by Eq. 2 while working and recovers by
Eq. 3 while resting, so the cycle map is

    g -> Γmax + (g E - Γmax) x,   E = exp(-k f W),  x = exp(-R r),  f = Γ/Γmax,

a contraction with fixed point (strength at the start of a cycle)

    g* = Γmax (1 - x) / (1 - E x),   lowest in the cycle g* E.

The worker never reaches exhaustion in the long run iff g* E > Γ, i.e.
x < (E - f) / (E (1 - f)): the long-run shortest rest is
r_long = -ln((E - f) / (E (1 - f))) / R, possible only when E > f (one hole
takes less than the endurance time). k and R are each joint's own, read back
from the FMU instance. The study finds the shortest rest for an
8-hour shift by bisection on FMU runs (one doStep per phase: exact) and
compares it with r_long.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .. import paper
from ..fmu import Fmu, Instance
from . import case
from .case import Config


def holes_in_shift(cfg: Config, rest: float) -> int:
    """Holes whose drilling fits in the shift: hole i spans [i(W+r), i(W+r)+W]."""
    if cfg.shift < cfg.work:
        return 0
    return int(math.floor((cfg.shift - cfg.work) / (cfg.work + rest) + 1e-12)) + 1


@dataclass
class ShiftRun:
    holes: int  # holes completed before exhaustion (or in the whole shift)
    exhausted_at: float | None  # time of exhaustion, None if the shift was completed
    joint: str | None
    holes_planned: int


def run_shift(inst: Instance, cfg: Config, load: float, z: float, rest: float) -> ShiftRun:
    """The schedule over the shift with stop_at_exhaustion: one doStep per phase."""
    n = holes_in_shift(cfg, rest)
    inst.start(case.values(cfg, load, z, stop=True))
    already = [j for j in paper.JOINTS if inst.boolean(f"{j}.exhausted")]
    if already:  # load >= Γmax: exhausted before the first hole (the FMU does not discard such a step)
        return ShiftRun(0, 0.0, "+".join(already), n)
    for i in range(n):
        if i > 0:
            inst.set_resting(False)
        if not inst.step(cfg.work):
            joint = "+".join(j for j in paper.JOINTS if inst.boolean(f"{j}.exhausted")) or "?"
            return ShiftRun(i, inst.stop_time(), joint, n)
        if i < n - 1 and rest > 0:
            inst.set_resting(True)
            inst.step(rest)
    return ShiftRun(n, None, None, n)


@dataclass
class Trace:
    load: float
    z: float
    rest: float
    t: np.ndarray
    g: dict  # joint -> Γcem samples
    joint_load: dict
    gmax: dict
    exhausted_at: float | None
    holes: int  # holes completed in the window before exhaustion


def trace(inst: Instance, cfg: Config, load: float, z: float, rest: float, n_cycles: int, dt: float) -> Trace:
    """Γcem sampled every ~dt seconds over n_cycles work-rest cycles (stops at exhaustion)."""
    inst.start(case.values(cfg, load, z, stop=True))
    names = [f"{j}.strength" for j in paper.JOINTS]
    jl = dict(zip(paper.JOINTS, inst.reals([f"{j}.load" for j in paper.JOINTS])))
    gm = dict(zip(paper.JOINTS, inst.reals([f"{j}.strength_max" for j in paper.JOINTS])))
    ts, gs = [0.0], [inst.reals(names)]
    exhausted, holes = None, 0
    if any(inst.boolean(f"{j}.exhausted") for j in paper.JOINTS):
        n_cycles, exhausted = 0, 0.0
    for c in range(n_cycles):
        for resting, phase in ((False, cfg.work), (True, rest)):
            if phase <= 0:
                continue
            inst.set_resting(resting)
            m = max(1, int(math.ceil(phase / dt - 1e-9)))
            t_phase0 = inst.time
            for i in range(m):
                h = (t_phase0 + phase * (i + 1) / m) - inst.time
                if not inst.step(h):
                    exhausted = inst.stop_time()
                    break
                ts.append(inst.time)
                gs.append(inst.reals(names))
            if exhausted is not None:
                break
            if not resting:
                holes += 1
        if exhausted is not None:
            break
    if exhausted is not None:
        # the state at the stop (Γcem = Γ of the joint that gave out)
        ts.append(exhausted)
        gs.append(inst.reals(names))
    g = np.array(gs)
    return Trace(load, z, rest, np.array(ts), {j: g[:, k] for k, j in enumerate(paper.JOINTS)}, jl, gm, exhausted, holes)


@dataclass
class SteadyState:
    g_start: dict  # joint -> Γcem at the start of a cycle (FMU, converged)
    g_low: dict  # joint -> lowest Γcem in a cycle (end of the work phase)
    cycles: int  # cycles until the change fell below 1e-12 Γmax
    closed_start: dict
    closed_low: dict


def joint_rates(inst: Instance) -> dict:
    """joint -> (k, R) [1/s] as the FMU instance has them (per-joint parameters)."""
    return {j: (inst.real(f"{j}.fatigue_rate"), inst.real(f"{j}.recovery_rate")) for j in paper.JOINTS}


def closed_form_steady(gmax: float, f: float, work: float, rest: float, k: float = case.K_PER_S,
                       r: float = case.R_PER_S) -> tuple[float, float]:
    e = math.exp(-k * f * work)
    x = math.exp(-r * rest)
    g = gmax * (1.0 - x) / (1.0 - e * x) if e * x < 1.0 else 0.0
    return g, g * e


def long_run_rest(f: float, work: float, k: float = case.K_PER_S, r: float = case.R_PER_S) -> float:
    """Shortest rest for which the lowest steady-state Γcem stays above the load; inf when E <= f."""
    e = math.exp(-k * f * work)
    if f <= 0.0:
        return 0.0
    if e <= f:
        return math.inf
    x = (e - f) / (e * (1.0 - f))
    if x >= 1.0:
        return 0.0
    return -math.log(x) / r


def steady_state(inst: Instance, cfg: Config, load: float, z: float, rest: float, max_cycles: int = 20000) -> SteadyState:
    """Run cycles (without stopping at exhaustion) until Γcem at cycle start converges."""
    inst.start(case.values(cfg, load, z))
    gmax = dict(zip(paper.JOINTS, inst.reals([f"{j}.strength_max" for j in paper.JOINTS])))
    ratio = dict(zip(paper.JOINTS, inst.reals([f"{j}.load_ratio" for j in paper.JOINTS])))
    rates = joint_rates(inst)
    names = [f"{j}.strength" for j in paper.JOINTS]
    prev = inst.reals(names)
    low = prev
    cycles = 0
    for cycles in range(1, max_cycles + 1):
        inst.set_resting(False)
        inst.step(cfg.work)
        low = inst.reals(names)
        if rest > 0:
            inst.set_resting(True)
            inst.step(rest)
        cur = inst.reals(names)
        if all(abs(a - b) <= 1e-12 * gmax[j] for a, b, j in zip(cur, prev, paper.JOINTS)):
            prev = cur
            break
        prev = cur
    closed = {j: closed_form_steady(gmax[j], ratio[j], cfg.work, rest, *rates[j]) for j in paper.JOINTS}
    return SteadyState(
        dict(zip(paper.JOINTS, prev)),
        dict(zip(paper.JOINTS, low)),
        cycles,
        {j: closed[j][0] for j in paper.JOINTS},
        {j: closed[j][1] for j in paper.JOINTS},
    )


@dataclass
class RestResult:
    load: float
    z: float
    r_shift: float  # shortest rest for the shift (bisection on the FMU), inf = impossible
    r_long: float  # closed form, worker (max over joints)
    r_long_joint: dict
    evaluations: int
    tol: float
    steady: SteadyState | None  # at r_shift
    binds: str
    shoulder_load: float


@dataclass
class ScheduleSteady:
    steady: SteadyState
    joint_load: float  # shoulder load [N.m]


def bisect_rest(ok, lo: float, hi: float, tol: float) -> float:
    """The boundary between a failing rest `lo` and a sufficient one `hi` (ok(hi)
    true), to `tol`; returns the upper end, a rest that suffices."""
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        if ok(mid):
            hi = mid
        else:
            lo = mid
    return hi


def shortest_rest(inst: Instance, cfg: Config, load: float, z: float, tol: float, progress=None) -> RestResult:
    """Bisection on FMU shift runs for the shortest rest per hole with no exhaustion in the shift."""
    inst.start(case.values(cfg, load, z))
    ratio = dict(zip(paper.JOINTS, inst.reals([f"{j}.load_ratio" for j in paper.JOINTS])))
    shoulder_load = inst.real("shoulder.load")
    rates = joint_rates(inst)
    r_long_j = {j: long_run_rest(ratio[j], cfg.work, *rates[j]) for j in paper.JOINTS}
    r_long = max(r_long_j.values())
    evals = 0

    def ok(rest: float) -> bool:
        nonlocal evals
        evals += 1
        if progress:
            progress.update()
        return run_shift(inst, cfg, load, z, rest).exhausted_at is None

    if ok(0.0):
        r_shift = 0.0
    elif not ok(1.0e6):
        # even a rest long enough for full recovery fails: one hole is longer than the endurance
        r_shift = math.inf
    else:
        lo = 0.0
        hi = r_long * 1.001 + tol if math.isfinite(r_long) else 60.0
        while not ok(hi):
            lo, hi = hi, 2.0 * hi
        r_shift = bisect_rest(ok, lo, hi, tol)
    steady = steady_state(inst, cfg, load, z, r_shift) if math.isfinite(r_shift) else None
    if not math.isfinite(r_shift):
        binds = "impossible: one hole outlasts the endurance time"
    elif r_shift == 0.0:
        binds = "no rest needed in the shift"
    elif math.isfinite(r_long) and abs(r_shift - r_long) <= 2.0 * tol:
        binds = f"long run (steady state reached within the shift, {steady.cycles} cycles to 1e-12)"
    elif r_shift < r_long:
        binds = "shift (ends before the steady state is reached)"
    else:
        binds = "? (shift needs more rest than the long run: check)"
    return RestResult(load, z, r_shift, r_long, r_long_j, evals, tol, steady, binds, shoulder_load)
