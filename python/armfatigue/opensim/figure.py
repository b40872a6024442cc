"""The OpenSim coupling's figure: both torque histories and both strength histories."""

from __future__ import annotations

from pathlib import Path

from .. import paper
from ..plotting import note, plt, save
from . import coupling

NAME = "opensim_fatigue.png"


def figure(out: Path, trial: coupling.Trial, runs: dict, cmp: dict, repeat: int, recovery: str) -> Path:
    ext, arm = runs[coupling.LOAD_EXTERNAL], runs[coupling.LOAD_ARM]
    n = len(trial.time)
    t1 = ext.time[:n]
    minutes = ext.time[-1] > 300
    ts = ext.time / 60 if minutes else ext.time
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.6))
    for k, joint in enumerate(paper.JOINTS):
        ax = axes[0][k]
        s = cmp[(joint, "all")]
        ax.plot(t1, trial.moments[:, k], color="#1b7837", lw=1.4, label=f"OpenSim `{trial.moment_names[k]}`")
        ax.plot(t1, arm.torque[:n, k], color="#762a83", lw=1.4, label="FMU's own, −τ" + ("1" if k == 0 else "4"))
        ax.axhline(0, color="0.5", lw=0.7)
        ax.set_title(f"{joint} flexion moment, one repetition: RMS diff {s['rms_diff']:.2f} N·m, r = "
                     f"{s['correlation']:.3f}", fontsize=10)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("flexion moment [N·m]")
        ax.set_xlim(t1[0], t1[-1])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")

        ax = axes[1][k]
        ax.plot(ts, ext.strength[:, k], color="#1b7837", lw=1.6, label="load_source = external (OpenSim's moments)")
        ax.plot(ts, arm.strength[:, k], color="#762a83", lw=1.6, label="load_source = arm (the FMU's own torques)")
        ax.plot(ts, arm.strength_max[:, k], color="0.4", lw=1.0, ls="--", label="Γmax")
        ax.set_title(f"{joint} strength Γcem over {repeat} repetition{'s' if repeat > 1 else ''}", fontsize=10)
        ax.set_xlabel("time [min]" if minutes else "time [s]")
        ax.set_ylabel("strength Γcem [N·m]")
        ax.set_xlim(ts[0], ts[-1])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
    fig.suptitle(f"{trial.motion_path.name}, side {trial.side}: OpenSim's inverse dynamics and the FMU's own arm",
                 fontsize=11)
    rule = "paper's recovery rule (no recovery while working)" if recovery == "paper" else "recovery_mode simultaneous"
    note(fig, "Flexion moments positive = flexion; only positive moments load the flexors (Γ = max(0, moment)). "
               f"Each frame held until the next (zero-order hold); {rule}; Table 5's fixed strengths. The FMU's arm "
               "has a fixed, upright shoulder and segments from body mass and height (Eq. 7–8); OpenSim's torso moves.")
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    return save(fig, out / NAME)
