"""The drilling study's figures (Fig. 5-14 of the paper, and the shortest rests), PNG."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import paper
from ..plotting import matplotlib, note, plt, save
from .posture import forward

HOLDING_FIG = {(2.5, "elbow"): 6, (3.5, "elbow"): 7, (2.5, "shoulder"): 8, (3.5, "shoulder"): 9}
SCHEDULE_FIG = {30.0: 10, 60.0: 11}


STANDARD_COLORS = {-2.0: "#b2182b", -1.0: "#ef8a62", 0.0: "#222222", 1.0: "#67a9cf", 2.0: "#2166ac"}


def z_colors(zs) -> dict:
    zs = sorted(zs)
    if all(z in STANDARD_COLORS for z in zs):
        return {z: STANDARD_COLORS[z] for z in zs}
    cmap = plt.get_cmap("viridis")
    if len(zs) == 1:
        return {zs[0]: cmap(0.5)}
    return {z: cmap(0.9 * i / (len(zs) - 1)) for i, z in enumerate(zs)}


# --------------------------------------------------------------------------
# Fig. 6-9
# --------------------------------------------------------------------------

def holding_name(load: float, joint: str) -> str:
    n = HOLDING_FIG.get((load, joint))
    return (f"fig{n:02d}_" if n else "") + f"holding_{joint}_{load:g}kg.png"


def _holding_axes(ax, curves, load, joint, colors, compact=False):
    cs = [c for c in curves if c.load == load and c.joint == joint]
    jl = cs[0].joint_load
    for c in sorted(cs, key=lambda c: c.z):
        col = colors[c.z]
        alive = c.t <= c.t_exhausted if math.isfinite(c.t_exhausted) else np.ones_like(c.t, bool)
        # draw solid up to the exhaustion time (closing the curve exactly there), dotted after it
        ta, ga = c.t[alive], c.g[alive]
        if math.isfinite(c.t_exhausted):
            ta = np.append(ta, c.t_exhausted)
            ga = np.append(ga, jl)
        ax.plot(ta, ga, color=col, lw=1.8, label=f"{paper.z_label(c.z)} (Γmax {c.gmax:.1f} N·m)")
        if (~alive).any():
            ax.plot(np.insert(c.t[~alive], 0, c.t_exhausted), np.insert(c.g[~alive], 0, jl), color=col, lw=1.0, ls=":")
        if math.isfinite(c.t_exhausted):
            ax.plot([c.t_exhausted], [jl], "o", color=col, mec="k", ms=6, zorder=5)
            if not compact:
                ax.annotate(f"{c.t_exhausted:.1f} s", (c.t_exhausted, jl), xytext=(0, -16), textcoords="offset points",
                            fontsize=7.5, color=col, ha="center",
                            bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.85))
    ax.axhline(jl, color="k", ls="--", lw=1.0, label=f"load Γ = {jl:.3f} N·m")
    ax.set_xlim(0, max(c.t[-1] for c in cs))
    ax.set_ylim(0, 1.05 * max(c.gmax for c in cs))
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{joint} strength Γcem [N·m]")
    ax.grid(alpha=0.3)
    return jl


def holding_figures(out: Path, curves, cfg) -> list[Path]:
    colors = z_colors(cfg.zs)
    paths = []
    for load in cfg.loads:
        for joint in paper.JOINTS:
            fig, ax = plt.subplots(figsize=(7.5, 4.8))
            _holding_axes(ax, curves, load, joint, colors)
            n = HOLDING_FIG.get((load, joint))
            ax.set_title((f"Fig. {n}: " if n else "") + f"{joint} strength while holding a {load:g} kg drill (continuous)")
            ax.legend(fontsize=8, loc="upper right")
            note(fig, "Exact integration on the FMU; dots: exhaustion (Γcem = Γ) by stop_at_exhaustion (fmi2Discard at "
                       "the exact time); dotted: the model continued past exhaustion. Strength fixed (Table 5), "
                       "Δq1 = −30°, Δq4 = −90°.")
            fig.tight_layout(rect=(0, 0.05, 1, 1))
            paths.append(save(fig, out / holding_name(load, joint)))
    # the four panels together
    loads = list(cfg.loads)
    fig, axes = plt.subplots(len(paper.JOINTS), len(loads), figsize=(5.2 * len(loads), 7.6), squeeze=False)
    for i, joint in enumerate(("elbow", "shoulder")):
        for k, load in enumerate(loads):
            ax = axes[i][k]
            _holding_axes(ax, curves, load, joint, colors, compact=True)
            n = HOLDING_FIG.get((load, joint))
            ax.set_title((f"Fig. {n}: " if n else "") + f"{joint}, {load:g} kg", fontsize=10)
            ax.legend(fontsize=6.5, loc="upper right")
    fig.suptitle("Strength while holding the drill (exhaustion dots at Γcem = Γ)", fontsize=11)
    fig.tight_layout()
    paths.append(save(fig, out / "fig06-09_holding.png"))
    return paths


# --------------------------------------------------------------------------
# Fig. 10-11
# --------------------------------------------------------------------------

def schedule_name(cfg, load: float, rest: float) -> str:
    n = SCHEDULE_FIG.get(rest) if (math.isclose(load, 3.5) and math.isclose(cfg.work, 30.0)) else None
    return (f"fig{n:02d}_" if n else "") + f"schedule_{load:g}kg_{cfg.work:g}s_work_{rest:g}s_rest.png"


def schedule_figures(out: Path, traces, cfg, shift_runs, n_cycles: int) -> list[Path]:
    colors = z_colors(cfg.zs)
    paths = []
    load = cfg.schedule_load
    for rest in cfg.rests:
        ts = sorted([t for t in traces if t.rest == rest], key=lambda t: t.z)
        if not ts:
            continue
        fig, ax = plt.subplots(figsize=(11, 4.8))
        period = cfg.work + rest
        t_end = n_cycles * period
        c = 0
        while c * period < t_end and rest > 0:
            ax.axvspan(c * period + cfg.work, (c + 1) * period, color="0.92", lw=0, zorder=0)
            c += 1
        for tr in ts:
            col = colors[tr.z]
            s = shift_runs.get((load, rest, tr.z))
            if tr.exhausted_at is not None:
                what = f"exhausted in hole {tr.holes + 1} ({tr.exhausted_at:.1f} s)"
            elif s is not None and s.exhausted_at is None:
                what = f"all {s.holes} holes of the {cfg.shift_hours:g} h shift"
            elif s is not None:
                what = f"exhausted in hole {s.holes + 1} of the shift"
            else:
                what = ""
            ax.plot(tr.t, tr.g["shoulder"], color=col, lw=1.5, label=f"{paper.z_label(tr.z)}: {what}")
            if tr.exhausted_at is not None:
                ax.plot([tr.exhausted_at], [tr.joint_load["shoulder"]], "X", color=col, mec="k", ms=9, zorder=5)
        jl = ts[0].joint_load["shoulder"]
        ax.axhline(jl, color="k", ls="--", lw=1.0, label=f"load Γ = {jl:.3f} N·m")
        ax.set_xlim(0, t_end)
        ax.set_ylim(0, 1.05 * max(t.gmax["shoulder"] for t in ts))
        ax.set_xlabel("time [s]  (grey: rest)")
        ax.set_ylabel("shoulder strength Γcem [N·m]")
        n = SCHEDULE_FIG.get(rest) if (math.isclose(load, 3.5) and math.isclose(cfg.work, 30.0)) else None
        ax.set_title((f"Fig. {n}: " if n else "") + f"{load:g} kg, shoulder: {cfg.work:g} s drilling / {rest:g} s rest")
        ax.legend(fontsize=7.5, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="over the shift", title_fontsize=8)
        ax.grid(alpha=0.3)
        note(fig, "Paper recovery mode (fatigue while drilling, Eq. 3 while resting); exact FMU integration; X: exhaustion "
                   "(stop_at_exhaustion). Legend: outcome over the whole shift.")
        fig.tight_layout(rect=(0, 0.04, 1, 1))
        paths.append(save(fig, out / schedule_name(cfg, load, rest)))
    return paths


def rest_figure(out: Path, rests, cfg) -> Path | None:
    if not rests:
        return None
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    for k, load in enumerate(cfg.loads):
        rs = [r for r in rests if math.isclose(r.load, load) and math.isfinite(r.r_shift) and r.r_shift > 0]
        if not rs:
            continue
        zs = [r.z for r in rs]
        ax.plot(zs, [r.r_shift for r in rs], "o-", color=f"C{k}",
                label=f"{load:g} kg: shortest rest, {cfg.shift_hours:g} h shift (FMU bisection)")
        ax.plot(zs, [r.r_long for r in rs], "x", ms=10, color="k" if k == 0 else "0.45",
                label=f"{load:g} kg: long-run closed form")
        for r in rs:
            ax.annotate(f"{r.r_shift:.2f} s", (r.z, r.r_shift), xytext=(5, 4), textcoords="offset points", fontsize=7,
                        color=f"C{k}")
    for rest in cfg.rests:
        if rest > 0:
            ax.axhline(rest, color="0.5", lw=0.8, ls=":")
            ax.text(max(cfg.zs), rest, f"{rest:g} s schedule ", va="bottom", ha="right", fontsize=8, color="0.4")
    ax.set_yscale("log")
    ax.set_xlim(min(cfg.zs) - 0.3, max(cfg.zs) + 0.45)
    ax.set_xticks(list(cfg.zs), [paper.z_label(z) for z in cfg.zs])
    ax.set_xlabel("population position")
    ax.set_ylabel(f"rest per {cfg.work:g} s hole [s] (log scale)")
    ax.set_title("Shortest rest per hole so that the worker never reaches exhaustion")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7.5)
    fig.tight_layout()
    return save(fig, out / "rest_needed.png")


# --------------------------------------------------------------------------
# Fig. 12-14
# --------------------------------------------------------------------------

def distance_figure(out: Path, sw, cfg, assumptions: str) -> Path:
    colors = z_colors(sw.stress.keys())
    d = sw.distance
    i = sw.optimum()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.6))
    ax = axes[0][0]
    zs = sorted(sw.stress)
    lo = np.min([sw.stress[z] for z in zs], axis=0)
    hi = np.max([sw.stress[z] for z in zs], axis=0)
    ax.fill_between(d, lo, hi, color="C0", alpha=0.15, label=f"{paper.z_label(zs[0])} … {paper.z_label(zs[-1])}")
    for z in zs:
        ax.plot(d, sw.stress[z], color=colors[z], lw=2.2 if z == 0 else 1.0, label=paper.z_label(z))
    ax.set_ylabel("stress index (Eq. 11)")
    ax.set_title("stress index of the population")
    ax.legend(fontsize=7, ncol=2)
    ax = axes[0][1]
    ax.plot(d, sw.d_shoulder, label="shoulder")
    ax.plot(d, sw.d_elbow, label="elbow")
    ax.set_ylabel("discomfort (Eq. 12), log scale")
    ax.set_title("discomfort of each joint")
    ax.legend(fontsize=8)
    ax.set_yscale("log")
    ax = axes[1][0]
    ax.plot(d, sw.d_total, color="C2")
    ax.set_ylabel("discomfort, shoulder + elbow, log scale")
    ax.set_title("total discomfort (the rise at short distance: elbow limit penalty)", fontsize=10)
    ax.set_yscale("log")
    ax = axes[1][1]
    obj = sw.objective()
    ax.plot(d, obj, color="C3", label="Eq. 10, w1 = w2 = 1")
    ax.plot(d, sw.mean_stress / sw.mean_stress.max(), color="C0", lw=0.8, ls="--", label="stress / max")
    ax.plot(d, sw.d_total / sw.d_total.max(), color="C2", lw=0.8, ls="--", label="discomfort / max")
    ax.plot([d[i]], [obj[i]], "o", color="C3", mec="k", ms=8, zorder=5)
    ax.annotate(f"optimum {d[i]:.3f} m\nshoulder {math.degrees(sw.shoulder[i]):.1f}°, elbow {math.degrees(sw.elbow[i]):.1f}°",
                (d[i], obj[i]), xytext=(0.41, 0.12), textcoords="axes fraction", ha="left", fontsize=8,
                arrowprops=dict(arrowstyle="-", color="0.4"))
    ax.axvline(paper.OPTIMUM_DISTANCE, color="0.4", ls=":", lw=1.0)
    ax.text(paper.OPTIMUM_DISTANCE, ax.get_ylim()[1], " paper 0.53 m", fontsize=7, va="top", color="0.35")
    ax.set_title("combined objective")
    ax.legend(fontsize=7, loc="center right")
    for row in axes:
        for ax in row:
            ax.set_xlabel("working distance shoulder–hole [m]")
            ax.grid(alpha=0.3)
            sec = ax.secondary_xaxis("top")
            ticks = np.linspace(d[0], d[-1], 5)
            sec.set_xticks(ticks)
            sec.set_xticklabels([f"{math.degrees(np.interp(t, d, sw.shoulder)):.0f}°/{math.degrees(np.interp(t, d, sw.elbow)):.0f}°"
                                 for t in ticks], fontsize=6.5)
    fig.suptitle(f"Fig. 12: working distance, {sw.load:g} kg drill (top axis: shoulder/elbow flexion)", fontsize=11)
    note(fig, assumptions, size=6.5)
    fig.tight_layout(rect=(0, 0.07, 1, 0.97))
    return save(fig, out / "fig12_distance.png")


def pareto_figure(out: Path, sw, pts) -> Path:
    s = sw.mean_stress / sw.mean_stress.max()
    dn = sw.d_total / sw.d_total.max()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.4))
    ax = axes[0]
    ax.plot(s, dn, color="0.6", lw=1.0, label="every distance of the sweep")
    w = np.array([p.w1 for p in pts])
    sc = ax.scatter([p.stress_norm for p in pts], [p.discomfort_norm for p in pts], c=w, cmap="viridis", s=36,
                    zorder=5, edgecolors="k", linewidths=0.4, label="optimum for w1 (w2 = 1 − w1)")
    i = sw.optimum()
    ax.plot([s[i]], [dn[i]], "*", color="C3", ms=14, mec="k", zorder=6, label="w1 = w2 (Fig. 12)")
    for k in (0, len(sw.distance) - 1):
        ax.annotate(f"{sw.distance[k]:.2f} m", (s[k], dn[k]), fontsize=7, xytext=(4, 4), textcoords="offset points")
    fig.colorbar(sc, ax=ax, label="w1")
    ax.set_xlabel("stress / max(stress)")
    ax.set_ylabel("discomfort / max(discomfort)")
    ax.set_title("Pareto front along the optimum")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    ax = axes[1]
    ax.plot(w, [p.distance for p in pts], "o-", ms=3)
    ax.axhline(paper.OPTIMUM_DISTANCE, color="0.4", ls=":", lw=1.0)
    ax.text(0.0, paper.OPTIMUM_DISTANCE, "paper 0.53 m (w1 = w2)", fontsize=7, va="bottom", color="0.35")
    ax.set_xlabel("w1 (stress weight), w2 = 1 − w1")
    ax.set_ylabel("optimal working distance [m]")
    ax.set_title("optimum vs weights")
    ax.grid(alpha=0.3)
    fig.suptitle(f"Fig. 13: weighting stress against discomfort ({sw.load:g} kg, population mean)", fontsize=11)
    fig.tight_layout()
    return save(fig, out / "fig13_pareto.png")


def posture_figure(out: Path, sw, cfg, assumptions: str) -> Path:
    i = sw.optimum()
    s, e = float(sw.shoulder[i]), float(sw.elbow[i])
    p = forward(s, e, cfg.upper_arm, cfg.forearm, cfg.tool_length)
    pp = forward(math.radians(paper.OPTIMUM_SHOULDER_DEG), math.radians(paper.OPTIMUM_ELBOW_DEG), cfg.upper_arm,
                 cfg.forearm, cfg.tool_length)
    fig, ax = plt.subplots(figsize=(7.6, 6.6))
    # torso and head (schematic)
    ax.plot([0, -0.02], [0, -0.55], color="0.75", lw=10, solid_capstyle="round", zorder=1)
    ax.add_patch(plt.Circle((-0.02, 0.2), 0.1, color="0.8", zorder=1))
    # the fuselage and the hole
    d = float(sw.distance[i])
    ax.plot([d + 0.005, d + 0.005], [-0.6, 0.35], color="0.5", lw=6, alpha=0.5, zorder=1)
    ax.plot([d], [cfg.hole_height], "o", color="k", ms=7, zorder=6)
    ax.annotate("hole", (d, cfg.hole_height), xytext=(8, 8), textcoords="offset points", fontsize=9)
    ax.axhline(cfg.hole_height, color="0.6", lw=0.7, ls=":")
    # the paper's angles under the same geometry (ghost)
    ax.plot([pp["shoulder"][0], pp["elbow"][0], pp["wrist"][0]], [pp["shoulder"][1], pp["elbow"][1], pp["wrist"][1]],
            color="C1", lw=2, ls="--", alpha=0.7, label="paper's angles 22°/98°, same geometry")
    ax.plot([pp["wrist"][0], pp["tip"][0]], [pp["wrist"][1], pp["tip"][1]], color="C1", lw=4, ls="--", alpha=0.4)
    # the optimum
    ax.plot([p["shoulder"][0], p["elbow"][0]], [p["shoulder"][1], p["elbow"][1]], color="C0", lw=7, solid_capstyle="round",
            label=f"upper arm {cfg.upper_arm:.3f} m")
    ax.plot([p["elbow"][0], p["wrist"][0]], [p["elbow"][1], p["wrist"][1]], color="C2", lw=6, solid_capstyle="round",
            label=f"forearm + hand {cfg.forearm:.3f} m")
    ax.plot([p["wrist"][0], p["tip"][0]], [p["wrist"][1], p["tip"][1]], color="0.25", lw=4,
            label=f"drill, tip {cfg.tool_length:g} m beyond the wrist")
    for k, name, off in (("shoulder", "shoulder", (8, 6)), ("elbow", "elbow", (-44, -4)), ("wrist", "hand", (-10, -18))):
        ax.plot(*p[k], "o", color="w", mec="k", ms=8, zorder=7)
        ax.annotate(name, p[k], xytext=off, textcoords="offset points", fontsize=9)
    # angle arcs
    r = 0.07
    a0 = -90.0
    a1, a2 = sorted((a0, a0 + math.degrees(s)))
    ax.add_patch(matplotlib.patches.Arc((0, 0), 2 * r, 2 * r, theta1=a1, theta2=a2, color="C0", lw=1.5))
    ax.annotate(f"{math.degrees(s):.1f}°", (r * math.sin(s / 2) + 0.01, -r * math.cos(s / 2) - 0.02), fontsize=9, color="C0")
    ua = math.degrees(s) - 90.0
    ax.add_patch(matplotlib.patches.Arc(p["elbow"], 2 * r, 2 * r, theta1=ua, theta2=ua + math.degrees(e), color="C2", lw=1.5))
    ax.annotate(f"{math.degrees(e):.1f}°", p["elbow"] + np.array([0.04, -0.045]), fontsize=9, color="C2")
    ax.annotate("", xy=(d, -0.5), xytext=(0, -0.5), arrowprops=dict(arrowstyle="<->", color="0.3"))
    ax.text(d / 2, -0.49, f"{d:.3f} m", ha="center", va="bottom", fontsize=9)
    ax.set_aspect("equal")
    ax.set_xlim(-0.2, max(d, pp["tip"][0]) + 0.1)
    ax.set_ylim(-0.62, 0.35)
    ax.set_xlabel("x forward from the shoulder [m]")
    ax.set_ylabel("z up [m]")
    ax.legend(fontsize=8, loc="upper right")
    ax.set_title(f"Fig. 14: optimal posture (w1 = w2 = 1): {d:.3f} m, shoulder {math.degrees(s):.1f}°, "
                 f"elbow {math.degrees(e):.1f}°\n(paper: 0.53 m, 22°, 98°)", fontsize=10)
    ax.grid(alpha=0.2)
    note(fig, assumptions, size=6.5)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    return save(fig, out / "fig14_posture.png")


# --------------------------------------------------------------------------
# Fig. 5
# --------------------------------------------------------------------------

def strength_figure(out: Path, sweeps, cfg) -> Path:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6))
    zs = list(sweeps[0].zs)
    colors = z_colors(zs)
    mid = zs.index(0.0) if 0.0 in zs else len(zs) // 2
    for ax, joint, ref_other in ((axes[0], "elbow", 30.0), (axes[1], "shoulder", 90.0)):
        ss = [s for s in sweeps if s.joint == joint]
        ref = next((s for s in ss if s.other_deg == ref_other), ss[0])
        a = ref.angles_deg
        ax.fill_between(a, ref.values[:, 0], ref.values[:, -1], color="C0", alpha=0.15,
                        label=f"{paper.z_label(zs[0])} … {paper.z_label(zs[-1])}")
        for k, z in enumerate(zs):
            ax.plot(a, ref.values[:, k], color=colors[z], lw=2.0 if k == mid else 0.9, label=paper.z_label(z))
        other = "shoulder" if joint == "elbow" else "elbow"
        ax.annotate(f"{other} {ref.other_deg:g}°", (a[-1], ref.values[-1, mid]), fontsize=7, fontweight="bold",
                    xytext=(2, 0), textcoords="offset points", va="center")
        for s in ss:
            if s is ref:
                continue
            ax.plot(s.angles_deg, s.values[:, mid], color="0.35", lw=0.9, ls="--")
            ax.annotate(f"{other} {s.other_deg:g}°", (s.angles_deg[-1], s.values[-1, mid]), fontsize=7, color="0.3",
                        xytext=(2, 0), textcoords="offset points", va="center")
        pm = paper.STRENGTH[joint][0]
        px = 90.0 if joint == "elbow" else 30.0
        ax.plot([px], [pm], "*", color="k", ms=12, zorder=6, label=f"Table 5: {pm} N·m")
        ax.set_xlabel(f"{joint} flexion [°]")
        ax.set_ylabel(f"{joint} flexion strength Γmax [N·m]")
        ax.set_title(f"{joint} flexion strength ({other} flexion {ref_other:g}°; dashed: mean at other {other} angles)",
                     fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower left")
        ax.set_xlim(a[0], a[-1] + (18 if joint == "elbow" else 22))
        ax.set_ylim(bottom=0)
    fig.suptitle("Fig. 5: flexion strength over the joint range (posture regression: an assumption, scaled to Table 5)",
                 fontsize=10)
    fig.tight_layout()
    return save(fig, out / "fig05_strength.png")
