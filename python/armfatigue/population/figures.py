"""The population study's two figures (PNG, matplotlib Agg)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..plotting import DPI, note, plt
from .summary import PROTECT

SHARE_FIGURE = "share_completing.png"
EXHAUSTION_FIGURE = "exhaustion_times_continuous.png"
COLORS = ("#2166ac", "#b2182b", "#1b7837", "#762a83", "#e08214", "#4d4d4d")
MARKERS = {0.90: "o", 0.95: "s", 0.99: "^"}


def _columns(table, *names):
    return [table.column(c).to_numpy(zero_copy_only=False) for c in names]


def share_figure(path: Path, table, rows, protect, caption: str) -> Path:
    """Share completing against rest per hole, one curve per load: the grid's
    shares (points) and the share whose own shortest rest is at most r (line),
    with the rests that protect 90/95/99 % marked."""
    load, rest, shortest = _columns(table, "load_mass", "rest_s", "shortest_rest_s")
    loads = sorted({r.load for r in rows})
    finite = [v for m in loads for v in protect[m].values() if math.isfinite(v)]
    x_max = 1.08 * max([max(r.rest for r in rows)] + finite + [1.0])
    fig, ax = plt.subplots(figsize=(8.0, 5.2))
    fig.subplots_adjust(bottom=0.2)
    marks = []
    for i, m in enumerate(loads):
        c = COLORS[i % len(COLORS)]
        first = (load == m) & (rest == rest[load == m].min())
        s = np.sort(shortest[first])
        x = np.concatenate([[0.0], s[np.isfinite(s)], [x_max]])
        y = np.concatenate([[0.0], np.arange(1, np.isfinite(s).sum() + 1) / len(s),
                            [np.isfinite(s).sum() / len(s)]])
        ax.step(x, y, where="post", color=c, lw=1.4, label=f"{m:g} kg: share whose shortest rest ≤ r")
        pts = [r for r in rows if r.load == m]
        ax.errorbar([r.rest for r in pts], [r.share for r in pts], yerr=[r.share_se for r in pts], fmt="o", ms=5,
                    color=c, mfc="white", capsize=2, label=f"{m:g} kg: shifts at the grid's rests")
        for q in PROTECT:
            v = protect[m][q]
            if math.isfinite(v):
                ax.plot([v, v], [0, q], color=c, lw=0.7, ls="--", alpha=0.7)
                ax.plot([v], [q], MARKERS[q], color=c, ms=8, mec="black", mew=0.6)
        marks.append(f"{m:g} kg: " + ", ".join(
            f"{round(q * 100)} % {protect[m][q]:.1f} s" if math.isfinite(protect[m][q])
            else f"{round(q * 100)} % none" for q in PROTECT))
    for q in PROTECT:
        ax.axhline(q, color="0.6", lw=0.6, ls=":")
    ax.set_xlim(0, x_max)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("rest after each hole r [s]")
    ax.set_ylabel("share of workers completing the shift")
    ax.set_title("Share of the sampled workers who get through the shift without exhaustion")
    ax.legend(fontsize=7.5, loc="lower right")
    ax.text(0.98, 0.42, "rests that protect (○ 90 %, □ 95 %, △ 99 %):\n" + "\n".join(marks), transform=ax.transAxes,
            ha="right", va="bottom", fontsize=7.5, bbox={"fc": "white", "ec": "0.7", "alpha": 0.9})
    ax.grid(alpha=0.25)
    note(fig, caption)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def exhaustion_figure(path: Path, table, caption: str) -> Path:
    """Histogram of the exhaustion times under continuous work (rest 0), per load."""
    load, rest, done, t = _columns(table, "load_mass", "rest_s", "completed", "exhausted_at_s")
    loads = sorted(set(load.tolist()))
    cont = rest == 0.0
    fig, ax = plt.subplots(figsize=(8.0, 5.0))
    fig.subplots_adjust(bottom=0.2)
    times = [t[cont & (load == m) & ~done] / 60.0 for m in loads]
    hi = max([float(x.max()) for x in times if len(x)] + [1.0])
    bins = np.linspace(0.0, hi * 1.02, 61)
    for i, (m, x) in enumerate(zip(loads, times)):
        n = int(np.count_nonzero(cont & (load == m)))
        med = f", median {np.median(x):.1f} min" if len(x) else ""
        ax.hist(x, bins=bins, histtype="step", lw=1.5, color=COLORS[i % len(COLORS)],
                label=f"{m:g} kg: {len(x)} of {n} exhausted{med}")
    ax.set_xlabel("exhaustion time under continuous work [min]")
    ax.set_ylabel("workers")
    ax.set_title("When the sampled workers give out, drilling without rest")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.25)
    note(fig, caption)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path
