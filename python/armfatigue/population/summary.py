"""The population study's tables: one row per worker and task
(results.parquet, with the muscle group that gave out first), and per task
the share completing, how many workers each group stopped, and, per load,
the shortest rests that protect 90, 95 and 99 % of the sampled workers
(summary.csv, summary.md)."""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass

import numpy as np

from ..capi import GROUPS, group_names
from .shifts import REST_TOLERANCE, ShiftSpec

PROTECT = (0.90, 0.95, 0.99)


def results_table(workers: dict, spec: ShiftSpec, res: dict):
    """One row per (worker, load, rest), in that order (pyarrow.Table)."""
    import pyarrow as pa

    n, n_loads, n_rests = len(workers["worker"]), len(spec.loads), len(spec.rests)
    per_worker = n_loads * n_rests
    names = {b: group_names(int(b)) or None for b in np.unique(res["exhausted_groups"])}
    return pa.table({
        "worker": pa.array(np.repeat(workers["worker"], per_worker), pa.int64()),
        "sex": pa.array(np.repeat(workers["sex"], per_worker).tolist(), pa.string()),
        "load_mass": np.tile(np.repeat(np.asarray(spec.loads, float), n_rests), n),
        "rest_s": np.tile(np.asarray(spec.rests, float), n * n_loads),
        **{f"z_{name}": np.repeat(workers["z"][:, g], per_worker) for g, name in enumerate(GROUPS)},
        "body_height": np.repeat(workers["body_height"], per_worker),
        "body_mass": np.repeat(workers["body_mass"], per_worker),
        "completed": res["completed"],
        "exhausted_at_s": res["exhausted_at_s"],
        "limiting_group": pa.array([names[b] for b in res["exhausted_groups"]], pa.string()),
        "holes_completed": res["holes_completed"],
        "holes_planned": res["holes_planned"],
        "shortest_rest_s": np.repeat(res["shortest_rest_s"], n_rests),
    })


@dataclass
class TaskRow:
    load: float
    rest: float
    workers: int
    completed: int
    share: float
    share_se: float  # binomial SD of the share, √(p(1 − p)/n)
    median_exhaustion_s: float  # among those exhausted; NaN if none
    by_group: dict  # group name -> workers exhausted with that group giving out first (alone or with others)


def protecting_rest(shortest: np.ndarray, p: float) -> float:
    """The shortest rest with which at least a share p of the workers complete:
    the ⌈p n⌉-th smallest of their shortest rests (inf when that one has none)."""
    s = np.sort(shortest)
    k = max(1, math.ceil(p * len(s) - 1e-9))
    return float(s[k - 1])


def summarize(table) -> tuple[list[TaskRow], dict]:
    """Per task rows, and per load {p: protecting rest}."""
    cols = {c: table.column(c).to_numpy(zero_copy_only=False) for c in
            ("worker", "load_mass", "rest_s", "completed", "exhausted_at_s", "limiting_group", "shortest_rest_s")}
    rows, protect = [], {}
    for load in np.unique(cols["load_mass"]):
        at_load = cols["load_mass"] == load
        for rest in np.unique(cols["rest_s"][at_load]):
            m = at_load & (cols["rest_s"] == rest)
            n, done = int(m.sum()), int(cols["completed"][m].sum())
            t = cols["exhausted_at_s"][m & ~cols["completed"]]
            limiting = [set(j.split("+")) for j in cols["limiting_group"][m & ~cols["completed"]]]
            p = done / n
            rows.append(TaskRow(float(load), float(rest), n, done, p, math.sqrt(p * (1 - p) / n),
                                float(np.median(t)) if len(t) else math.nan,
                                {g: sum(g in j for j in limiting) for g in GROUPS}))
        first_rest = at_load & (cols["rest_s"] == cols["rest_s"][at_load].min())
        protect[float(load)] = {q: protecting_rest(cols["shortest_rest_s"][first_rest], q) for q in PROTECT}
    return rows, protect


def _num(x: float, fmt: str = ".6g") -> str:
    return "inf" if x == math.inf else ("" if math.isnan(x) else format(x, fmt))


def summary_csv(rows: list[TaskRow], protect: dict) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["load_kg", "rest_s", "workers", "completed", "share_completed", "share_se", "median_exhaustion_s",
                *[f"exhausted_{g}" for g in GROUPS]] + [f"rest_protecting_{round(q * 100)}_s" for q in PROTECT])
    for r in rows:
        w.writerow([f"{r.load:g}", f"{r.rest:g}", r.workers, r.completed, f"{r.share:.6f}", f"{r.share_se:.6f}",
                    _num(r.median_exhaustion_s, ".3f"), *[r.by_group[g] for g in GROUPS]]
                   + [_num(protect[r.load][q], ".3f") for q in PROTECT])
    return buf.getvalue()


def _rest_md(x: float) -> str:
    return "no rest suffices" if x == math.inf else f"{x:.2f} s"


def summary_md(rows: list[TaskRow], protect: dict, settings: list[str], notes: list[str], figures: list[str]) -> str:
    loads = sorted({r.load for r in rows})
    rests = sorted({r.rest for r in rows})
    cell = {(r.load, r.rest): r for r in rows}
    n = rows[0].workers
    md = ["# Population study: who gets through the shift", "", *[f"- {s}" for s in settings], "",
          "## Share of the workers completing the shift without exhaustion", "",
          "Rows: tool mass; columns: rest after each hole. Each cell: share completing (± its binomial SD, "
          f"√(p(1 − p)/n), n = {n}).", "",
          "| load | " + " | ".join(f"rest {r:g} s" for r in rests) + " |",
          "|---|" + "---|" * len(rests)]
    for m in loads:
        md.append(f"| {m:g} kg | " + " | ".join(
            f"{cell[(m, r)].share:.3f} ± {cell[(m, r)].share_se:.3f}" for r in rests) + " |")
    md += ["", "## Shortest rest per hole that protects a share of the workers", "",
           f"Each worker's shortest rest for the shift is found by bisection on whole shifts to "
           f"{REST_TOLERANCE:g} s; the rest that protects a share p is the ⌈p·n⌉-th smallest of them.", "",
           "| load | " + " | ".join(f"{round(q * 100)} %" for q in PROTECT) + " |",
           "|---|" + "---|" * len(PROTECT)]
    for m in loads:
        md.append(f"| {m:g} kg | " + " | ".join(_rest_md(protect[m][q]) for q in PROTECT) + " |")
    md += ["", "## Continuous work (no rest)", "",
           "The group that binds: for each worker exhausted, the muscle group that gave out first (two when they "
           "gave out at the same instant); counted per group, groups that stopped nobody left out.", "",
           "| load | completed | median exhaustion time | exhausted first (workers) |", "|---|---|---|---|"]
    for m in loads:
        r = cell[(m, rests[0])]
        med = "" if math.isnan(r.median_exhaustion_s) else f"{r.median_exhaustion_s / 60:.2f} min"
        binding = ", ".join(f"{g} {k}" for g, k in r.by_group.items() if k) or "none"
        md.append(f"| {m:g} kg | {r.completed} of {r.workers} | {med} | {binding} |")
    md += ["", "## Notes", "", *[f"- {s}" for s in notes], ""]
    if figures:
        md += ["## Figures", "", *[f"![{f}]({f})" for f in figures], ""]
    return "\n".join(md)
