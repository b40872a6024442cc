"""`armfatigue opensim`, the arm's ten muscle groups in external mode: all five of OpenSim's generalized forces
(arm_flex, arm_add, arm_rot, elbow_flex, pro_sup) load the FMU, each group by the moment that pulls on it. On
../shared/data/opensim (hamner: five minutes of running, both arms; arm26: one elbow flexion), which `make test`
and CI have: without them these tests fail. The opensim package is not needed.

References, independent of the code under test: the .sto files parsed again here (test_opensim.plain), each
group's Γmax from its published default (Table 5 of Ma et al. 2010 for the two flexion groups,
resources/muscle_groups.json for the other eight, at z = 0), and Eq. 2 (with Eq. 3 in the simultaneous rule)
solved exactly here over each held moment (test_opensim.exact_strength).

Tolerance. The FMU, too, solves Eq. 2 in closed form over each hold (src/muscle/fatigue.rs: x(t) = a + (x₀ − a)
e^{−bt}), so the two differ only by rounding: about one ulp (2.2e-16) per step and 17 970 steps (30 × 599) bound
the difference by 4e-12 relative (measured: 1.4e-14 at most over both arms and ten groups); 1e-11 is above that
bound and far below any real difference (the largest frame's shoulder moment left out changes the end Γcem by
6.6e-5 relative).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

import reference as ref
from test_opensim import ARM26, HAMNER, HAMNER_BODY, command, exact_strength, held_schedule, plain, read_csv
from test_opensim import data as opensim_data  # noqa: F401 (a fixture)

REPO = Path(__file__).resolve().parents[2]
REPEAT = 30  # five minutes of running (30 × 9.983 s)
REL = 1e-11  # see the module's docstring
# the group, the OpenSim coordinate (without its side) whose moment loads it, and the sign of that moment
GROUPS = [
    ("shoulder_flexion", "arm_flex", 1), ("shoulder_extension", "arm_flex", -1),
    ("shoulder_adduction", "arm_add", 1), ("shoulder_abduction", "arm_add", -1),
    ("shoulder_internal_rotation", "arm_rot", 1), ("shoulder_external_rotation", "arm_rot", -1),
    ("elbow_flexion", "elbow_flex", 1), ("elbow_extension", "elbow_flex", -1),
    ("forearm_pronation", "pro_sup", 1), ("forearm_supination", "pro_sup", -1),
]
NAMES = [g for g, _, _ in GROUPS]
# arm26's coordinates (shoulder elevation = flexion, elbow flexion); its other degrees of freedom have no moment
ARM26_COORDINATE = {"arm_flex": "r_shoulder_elev", "elbow_flex": "r_elbow_flex"}
SIDE_TEXT = {"r": "right", "l": "left"}


def strength_max(group: str) -> float:
    """Γmax of a group at z = 0: Table 5's fixed mean for the flexion groups, the published mean of
    resources/muscle_groups.json for the others."""
    if group in ("shoulder_flexion", "elbow_flexion"):
        return ref.strength_max(group.split("_")[0], 0)
    data = json.loads((REPO / "resources" / "muscle_groups.json").read_text())
    return next(float(g["mean"]) for g in data["groups"] if g["name"] == group)


def sto_moments(path: Path) -> dict:
    _, labels, rows = plain(path)
    return {label: rows[:, k] for k, label in enumerate(labels)}


def motion_time(path: Path) -> np.ndarray:
    """The motion's times, which the command holds each frame by (the .sto's are written slightly off)."""
    return plain(path)[2][:, 0]


@pytest.fixture(scope="module", params=[("paper", "both"), ("simultaneous", "r")], ids=["paper", "simultaneous"])
def running(request, opensim_data, fmu_path, tmp_path_factory):
    rule, side = request.param
    out = tmp_path_factory.mktemp(f"groups_{rule}") / "out"
    proc = command("--motion", HAMNER["motion"], "--moments", HAMNER["moments"], "--side", side, "--body-mass",
                   HAMNER_BODY[0], "--body-height", HAMNER_BODY[1], "--repeat", REPEAT, "--recovery", rule,
                   "--fmu", fmu_path, "--out", out, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return rule, ("r", "l") if side == "both" else (side,), out


def test_every_group_follows_eq2_over_the_repeated_trial(running):
    """Each group's Γcem over the 30 repetitions, at every communication point and at the end, is Eq. 2 (and
    Eq. 3 in the simultaneous rule) solved over its own signed moment with its own Γmax: the five moments all
    reach the FMU, and each loads its group only."""
    rule, sides, out = running
    sto = sto_moments(HAMNER["moments"])
    points, frames = held_schedule(motion_time(HAMNER["motion"]), REPEAT)
    holds = np.diff(points)
    for side in sides:
        _, col = read_csv(out / f"opensim_fatigue_{side}.csv")
        assert col["time_s"] == pytest.approx(points, rel=1e-15, abs=1e-15)
        for group, coordinate, sign in GROUPS:
            moment = sto[f"{coordinate}_{side}_moment"][frames]
            gmax = strength_max(group)
            expected = exact_strength(gmax, sign * moment, holds, rule=rule)
            got = col[f"{group}.strength_external"]
            assert np.all(col[f"{group}.strength_max"] == gmax), (side, group)
            assert got[-1] == pytest.approx(expected[-1], rel=REL), (side, group)
            assert got == pytest.approx(expected, rel=REL), (side, group)
            # every group of the running arm is loaded some of the time and fatigues
            assert 0 < np.mean(sign * moment > 0) < 1, (side, group)
            assert got[-1] < gmax, (side, group)


ROW = re.compile(r"^\| ([a-z ]*) \| (external|before|after) \| ([\d.]+) \| ([\d.]+) \| ([\d.]+) % \| ([\d.]+) \| "
                 r"([\d.]+) s \(([\d.]+) %\) \|$", re.M)


def report_rows(md: str, side: str) -> dict:
    """The fatigue table's rows of one arm's section: {(group, run): (Γmax, end, loss %, min ratio, s, %)}."""
    section = md.split(f"## The {SIDE_TEXT[side]} arm", 1)[1].split("\n## ", 1)[0]
    rows, group = {}, None
    for m in ROW.finditer(section):
        group = m.group(1).replace(" ", "_") or group
        rows[(group, m.group(2))] = tuple(float(x) for x in m.groups()[2:])
    return rows


def test_report_table_per_group(running):
    """The report's table per group, recomputed from the .sto: Γmax, Γcem at the end and the loss (Eq. 2 here),
    the lowest Γcem/Γmax and the time under load (the frames whose moment has the group's sign, each held 1/60 s
    but the last, held for the mean interval)."""
    rule, sides, out = running
    md = (out / "opensim_report.md").read_text()
    sto = sto_moments(HAMNER["moments"])
    points, frames = held_schedule(motion_time(HAMNER["motion"]), REPEAT)
    holds = np.diff(points)
    for side in sides:
        rows = report_rows(md, side)
        assert {g for g, _ in rows} == set(NAMES) and {r for _, r in rows} == {"external", "before"}, side
        for group, coordinate, sign in GROUPS:
            moment = sign * sto[f"{coordinate}_{side}_moment"][frames]
            gmax = strength_max(group)
            g = exact_strength(gmax, moment, holds, rule=rule)
            under = holds[moment > 0].sum()
            got = rows[(group, "external")]
            assert got[0] == pytest.approx(gmax, abs=5e-4) and got[1] == pytest.approx(g[-1], abs=5e-4)
            assert got[2] == pytest.approx(100 * (1 - g[-1] / gmax), abs=5e-3)
            assert got[3] == pytest.approx((g / gmax).min(), abs=5e-5)
            assert got[4] == pytest.approx(under, abs=0.05) and got[5] == pytest.approx(100 * under / points[-1],
                                                                                        abs=0.05)
            if rule == "paper":  # no recovery while working: the lowest is the end
                assert (g / gmax).min() == g[-1] / gmax


@pytest.fixture(scope="module")
def arm26(opensim_data, fmu_path, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("groups_arm26") / "out"
    proc = command("--motion", ARM26["motion"], "--moments", ARM26["moments"], "--side", "r", "--body-mass", "75",
                   "--body-height", "1.80", "--repeat", 3, "--recovery", "simultaneous", "--fmu", fmu_path, "--out",
                   out)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out


def test_groups_whose_moment_never_pulls_stay_at_strength_max(arm26):
    """arm26 has shoulder elevation and elbow flexion only, and its shoulder moment is positive throughout: the
    shoulder's extensors and the six groups of the three degrees of freedom it lacks are never loaded and stay at
    Γmax exactly (simultaneous rule: recovery toward Γmax, which they never leave); the three loaded groups follow
    Eq. 2 + 3."""
    sto = sto_moments(ARM26["moments"])
    points, frames = held_schedule(motion_time(ARM26["motion"]), 3)
    _, col = read_csv(arm26 / "opensim_fatigue_r.csv")
    assert sto["r_shoulder_elev_moment"].min() > 0  # the premise, from the file
    never = {g for g, c, s in GROUPS if c not in ARM26_COORDINATE or not np.any(s * sto[f"{ARM26_COORDINATE[c]}_moment"] > 0)}
    assert never == set(NAMES) - {"shoulder_flexion", "elbow_flexion", "elbow_extension"}
    for group, coordinate, sign in GROUPS:
        got, gmax = col[f"{group}.strength_external"], strength_max(group)
        if group in never:
            assert np.all(got == gmax), group
        else:
            moment = sign * sto[f"{ARM26_COORDINATE[coordinate]}_moment"][frames]
            expected = exact_strength(gmax, moment, np.diff(points), rule="simultaneous")
            assert got == pytest.approx(expected, rel=REL), group
            assert got.min() < gmax, group
