"""OpenSim in: `armfatigue opensim` and its parts (armfatigue/opensim/storage.py,
motion.py, coupling.py) on the data of ../shared/data/opensim (hamner:
running, arm26: one elbow flexion), which `make test` and CI have: without
them these tests fail.

References, independent of the code under test: the files' own text (parsed
again here in a few lines), the FMU's hand position at postures whose hand
position is known in closed form or from OpenSim's rotation sequence written
below, a sine and its derivatives, and Eq. 2 (with Eq. 3 in the simultaneous
rule) integrated exactly over the held moments.
"""

from __future__ import annotations

import csv
import math
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

import reference as ref
from commands import armfatigue

REPO = Path(__file__).resolve().parents[2]
DATA = REPO.parent / "shared" / "data" / "opensim"
HAMNER = {"motion": DATA / "hamner" / "subject02_running_ik.mot", "moments": DATA / "hamner" / "subject02_running_id.sto"}
ARM26 = {"motion": DATA / "arm26" / "arm26_ik.mot", "moments": DATA / "arm26" / "arm26_id.sto"}
HAMNER_BODY = ("65.9", "1.83")  # the data README: Setup_Scale.xml

from armfatigue.errors import CommandError  # noqa: E402
from armfatigue.opensim.motion import find_naming, fmu_joints, smooth, to_fmu  # noqa: E402
from armfatigue.opensim.storage import read_storage  # noqa: E402

DOF = {"shoulder": "shoulder_flexion", "elbow": "elbow_flexion"}  # the flexion degrees of freedom and groups
COLUMNS = ["time_s", "repeat", "frame"] + [f"{d}.{x}" for d in DOF.values()
                                           for x in ("moment_opensim", "moment_before", "strength_external",
                                                     "strength_before", "strength_max")]


@pytest.fixture(scope="module")
def data() -> Path:
    missing = [str(p) for p in (*HAMNER.values(), *ARM26.values()) if not p.is_file()]
    if missing:
        pytest.fail(f"the OpenSim data are missing: {', '.join(missing)} (../shared/data/opensim from the repository "
                    "root, which make test and CI have)", pytrace=False)
    return DATA


def plain(path: Path):
    """The file parsed again, simply: header keys, labels, rows."""
    lines = path.read_text().splitlines()
    end = lines.index("endheader")
    header = dict(s.split("=", 1) for s in lines[:end] if "=" in s)
    labels = lines[end + 1].split("\t")
    rows = np.array([[float(x) for x in s.split()] for s in lines[end + 2:] if s.strip()])
    return header, labels, rows


def command(*args, timeout=120) -> subprocess.CompletedProcess:
    return armfatigue("opensim", *args, timeout=timeout)


def read_csv(path: Path) -> tuple[list[str], dict]:
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    head = rows[0]
    return head, {name: np.array([float(r[k]) for r in rows[1:]]) for k, name in enumerate(head)}


# --------------------------------------------------------------------------
# the Storage reader
# --------------------------------------------------------------------------

@pytest.mark.parametrize("which", ["hamner-motion", "hamner-moments", "arm26-motion", "arm26-moments"])
def test_storage_files_parse(data, which):
    trial, kind = which.split("-")
    path = (HAMNER if trial == "hamner" else ARM26)[kind]
    header, labels, rows = plain(path)
    s = read_storage(path)
    assert ("time",) + s.labels == tuple(labels)
    assert len(s) == int(header["nRows"]) == len(rows)
    assert len(s.labels) + 1 == int(header["nColumns"])
    assert s.in_degrees is (header["inDegrees"] == "yes")
    assert np.array_equal(s.time, rows[:, 0])
    for k, label in enumerate(labels[1:], start=1):
        assert np.array_equal(s.column(label), rows[:, k]), label
    # degrees -> radians where the header says degrees, unchanged otherwise
    label = labels[-1]
    expected = [math.radians(x) for x in rows[:, -1]] if header["inDegrees"] == "yes" else rows[:, -1]
    assert s.angle(label) == pytest.approx(expected, rel=1e-15, abs=0)


def test_storage_facts_from_the_data_readme(data):
    mot, sto = read_storage(HAMNER["motion"]), read_storage(HAMNER["moments"])
    assert len(mot) == 599 and mot.time[-1] == pytest.approx(9.967, abs=1e-3)
    assert np.diff(mot.time) == pytest.approx(1 / 60, rel=1e-5)
    for side in "rl":
        for c in ("arm_flex", "arm_add", "arm_rot", "elbow_flex", "pro_sup"):
            assert mot.has(f"{c}_{side}")
        for c in ("arm_flex", "elbow_flex"):
            assert sto.has(f"{c}_{side}_moment")
    # elbow flexion 60.8...137.2 degrees (the README's ranges over the trial, rounded)
    elbow = np.degrees(mot.angle("elbow_flex_r"))
    assert 59 < elbow.min() < 63 and 135 < elbow.max() < 139
    a_mot, a_sto = read_storage(ARM26["motion"]), read_storage(ARM26["moments"])
    assert (a_mot.labels, a_sto.labels) == (("r_shoulder_elev", "r_elbow_flex"),
                                            ("r_shoulder_elev_moment", "r_elbow_flex_moment"))
    assert a_mot.time[0] == 0.0 and a_sto.time[0] == -2e-7  # the README: the .sto starts at -2e-7
    assert math.degrees(a_mot.angle("r_elbow_flex")[-1]) == pytest.approx(90, abs=0.5)


GOOD = "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\ntime\ta\tb\n0 1 2\n0.1 3 4\n"


@pytest.mark.parametrize("text, message", [
    ("", "no 'endheader'"),
    ("Coordinates\nnRows=2\n0 1 2\n", "no 'endheader'"),
    (GOOD.replace("nRows=2", "nRows=3"), "nRows=3 but the file has 2 data rows"),
    (GOOD.replace("nColumns=3", "nColumns=4"), "nColumns=4"),
    (GOOD.replace("0.1 3 4", "0.1 3"), "line 9: 2 values where the labels give 3 columns"),
    (GOOD.replace("0.1 3 4", "0.1 x 4"), "line 9: 'x' is not a number"),
    (GOOD.replace("0.1 3 4", "0.1 nan 4"), "not finite"),
    (GOOD.replace("0.1 3 4", "0 3 4"), "time does not increase"),
    (GOOD.replace("time\t", "t\t"), "the first column must be 'time'"),
    (GOOD.replace("inDegrees=yes", "inDegrees=maybe"), "expected yes or no"),
    (GOOD.replace("nRows=2", "nRows=two"), "not a whole number"),
    (GOOD.replace("\t", "\ta\t", 1), "repeated column"),
    ("x\nendheader\n", "no column labels"),
    (GOOD.split("time")[0] + "time\ta\tb\n", "no data rows"),
])
def test_storage_refuses_bad_files(tmp_path, text, message):
    path = tmp_path / "bad.mot"
    path.write_text(text)
    with pytest.raises(CommandError) as e:
        read_storage(path)
    assert message in str(e.value) and str(path) in str(e.value)
    assert e.value.exit_code == 2


def test_storage_reads_a_good_file_and_refuses_unreadable_ones(tmp_path):
    path = tmp_path / "good.mot"
    path.write_text(GOOD)
    s = read_storage(path)
    assert s.labels == ("a", "b") and s.angle("b") == pytest.approx([math.radians(2), math.radians(4)])
    path.write_text(GOOD.replace("inDegrees=yes\n", ""))
    with pytest.raises(CommandError, match="no inDegrees"):
        read_storage(path).angle("a")
    (tmp_path / "bin.mot").write_bytes(b"\x89PNG\r\n\x1a\n\xff\xfe")
    for bad, message in ((tmp_path / "none.mot", "no such file"), (tmp_path, "is a directory"),
                         (tmp_path / "bin.mot", "not a text file")):
        with pytest.raises(CommandError, match=message):
            read_storage(bad)


# --------------------------------------------------------------------------
# the mapping, at known postures, through the FMU's hand position
# --------------------------------------------------------------------------

H = 1.83
LU, LF = 0.186 * H, 0.146 * H  # Eq. 8: shoulder -> elbow, elbow -> hand
S30, C30 = 0.5, math.sqrt(3) / 2

# OpenSim coordinates [deg] and where the right hand must be (FMU base frame: x forward, y to the left, z up)
POSTURES = [
    ({}, (0, 0, -(LU + LF))),                                         # hanging
    ({"flexion": 90}, (LU + LF, 0, 0)),                               # forward at shoulder height
    ({"flexion": 180}, (0, 0, LU + LF)),                              # overhead
    ({"flexion": -30}, (-(LU + LF) * S30, 0, -(LU + LF) * C30)),      # extension: behind
    ({"adduction": -90}, (0, -(LU + LF), 0)),                         # abduction: out to the right
    ({"adduction": 30}, (0, (LU + LF) * S30, -(LU + LF) * C30)),      # adduction: across the body
    ({"elbow": 90}, (LF, 0, -LU)),                                    # forearm forward
    ({"flexion": 90, "elbow": 90}, (LU, 0, LF)),                      # forearm up
    ({"elbow": 90, "rotation": 90}, (0, LF, -LU)),                    # internal rotation: forearm across the body
    ({"elbow": 90, "rotation": -90}, (0, -LF, -LU)),                  # external rotation: forearm out
    ({"flexion": 90, "adduction": 90}, (0, LU + LF, 0)),              # body-fixed X after Z: horizontal adduction
    ({"elbow": 90, "pronation": 70}, (LF, 0, -LU)),                   # pronation moves no point of the axis
]


def fmu_hand(make_instance, q_rows):
    inst = make_instance("mapping")
    hands = []
    for q in q_rows:
        if hands:
            inst.slave.reset()
        inst.initialize({"body_height": H, **{f"q{i + 1}": float(q[i]) for i in range(5)}})
        hands.append([inst.get("hand_x"), inst.get("hand_y"), inst.get("hand_z")])
    return np.array(hands)


def write_motion(path: Path, labels: list[str], rows: list[list[float]]) -> Path:
    body = "\n".join("\t".join(repr(float(x)) for x in [0.1 * i, *r]) for i, r in enumerate(rows))
    path.write_text(f"Coordinates\nversion=1\nnRows={len(rows)}\nnColumns={len(labels) + 1}\ninDegrees=yes\n"
                    f"endheader\ntime\t" + "\t".join(labels) + "\n" + body + "\n")
    return path


@pytest.mark.parametrize("scheme", ["gait", "arm26"])
def test_mapping_at_known_postures(make_instance, tmp_path, scheme):
    roles = ("flexion", "adduction", "rotation", "elbow", "pronation")
    names = {"gait": dict(zip(roles, ("arm_flex_r", "arm_add_r", "arm_rot_r", "elbow_flex_r", "pro_sup_r"))),
             "arm26": {"flexion": "r_shoulder_elev", "elbow": "r_elbow_flex"}}[scheme]
    cases = [(p, hand) for p, hand in POSTURES if set(p) <= set(names)]
    labels = list(names.values())
    role_of = {c: r for r, c in names.items()}
    path = write_motion(tmp_path / "postures.mot", labels, [[p.get(role_of[c], 0.0) for c in labels] for p, _ in cases])
    motion = read_storage(path)
    naming = find_naming(motion.labels, "r", path)
    assert naming.scheme == scheme
    got = fmu_hand(make_instance, fmu_joints(motion, naming))
    for (posture, hand), g in zip(cases, got):
        assert g == pytest.approx(hand, abs=1e-12), posture


def rot(axis: int, a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


def opensim_hand(flex, add, rot_, elbow) -> np.ndarray:
    """OpenSim's right arm (x forward, y up, z right): body-fixed Z (flexion) ->
    X (adduction) -> Y (rotation) at the shoulder, elbow flexion about the
    humerus' z; the segments hang along −y. Returned in the FMU's frame
    (x forward, y left, z up)."""
    shoulder = rot(2, flex) @ rot(0, add) @ rot(1, rot_)
    down = np.array([0.0, -1.0, 0.0])
    p = shoulder @ (LU * down + rot(2, elbow) @ (LF * down))
    return np.array([p[0], -p[2], p[1]])


def test_mapping_random_postures_against_opensims_sequence(make_instance):
    rng = np.random.default_rng(12)
    post = np.radians(rng.uniform([-60, -90, -60, 0], [150, 30, 60, 140], size=(25, 4)))
    q = to_fmu({"flexion": post[:, 0], "adduction": post[:, 1], "rotation": post[:, 2], "elbow": post[:, 3]})
    got = fmu_hand(make_instance, q)
    for p, g in zip(post, got):
        assert g == pytest.approx(opensim_hand(*p), abs=1e-12)


def test_left_side_maps_like_the_right(tmp_path):
    rows = [[10.0, -25.0, 15.0, 80.0, 9.0], [-30.0, -40.0, 0.0, 120.0, 12.0]]
    q = {}
    for side in "rl":
        labels = [f"{c}_{side}" for c in ("arm_flex", "arm_add", "arm_rot", "elbow_flex", "pro_sup")]
        path = write_motion(tmp_path / f"{side}.mot", labels, rows)
        motion = read_storage(path)
        q[side] = fmu_joints(motion, find_naming(motion.labels, side, path))
    assert np.array_equal(q["r"], q["l"])
    assert q["r"][0] == pytest.approx(np.radians([-10, -25, 15, -80, 9]), rel=1e-15)


# --------------------------------------------------------------------------
# derivatives
# --------------------------------------------------------------------------

@pytest.mark.parametrize("freq", [1.4, 2.9])  # the arm swing's rate and the running step's
def test_derivatives_of_a_sine(freq):
    """A sine sampled at 60 Hz for 10 s, filtered at 6 Hz. The 3rd-order
    Butterworth by the bilinear transform, run forward and backward, has the
    gain G = 1/(1 + (tan(πf/fs)/tan(πfc/fs))⁶) at f and no phase; away from
    the ends the filtered values, velocities and accelerations are G times the
    exact ones (relative to A, Aω, Aω²): to 2e-5 beyond 1 s of the ends, 3e-3
    beyond 0.3 s. Nearer the ends the padding (a guess) shows."""
    fs, fc = 60.0, 6.0
    t = np.arange(600) / fs
    a, w, phase = math.radians(40.0), 2 * math.pi * freq, 1.3
    gain = 1 / (1 + (math.tan(math.pi * freq / fs) / math.tan(math.pi * fc / fs)) ** 6)
    xf, xd, xdd = smooth(t, 0.3 + a * np.sin(w * t + phase), fc)
    errors = (np.abs(xf - 0.3 - gain * a * np.sin(w * t + phase)) / a,
              np.abs(xd - gain * a * w * np.cos(w * t + phase)) / (a * w),
              np.abs(xdd + gain * a * w * w * np.sin(w * t + phase)) / (a * w * w))
    for margin, tol in ((1.0, 2e-5), (0.3, 3e-3)):
        inner = (t >= margin) & (t <= t[-1] - margin)
        for e in errors:
            assert e[inner].max() < tol, (margin, e[inner].max())
    assert errors[2].max() > 0.1  # the ends are not reliable


# --------------------------------------------------------------------------
# the command on the running trial
# --------------------------------------------------------------------------

REPEAT = 2


@pytest.fixture(scope="module")
def hamner_run(data, fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("hamner")
    proc = command("--motion", HAMNER["motion"], "--moments", HAMNER["moments"], "--side", "r", "--body-mass",
                   HAMNER_BODY[0], "--body-height", HAMNER_BODY[1], "--repeat", REPEAT, "--fmu", fmu_path, "--out", out)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out, proc


def exact_strength(gmax: float, moments, holds, rule: str = "paper", k=ref.K, r=ref.R) -> np.ndarray:
    """Γcem at every communication point from Γmax, each moment held for its hold:
    Eq. 2 (paper rule, never resting), or Eq. 2 and 3 at once (simultaneous),
    solved exactly over each hold."""
    g = [gmax]
    for m, h in zip(moments, holds):
        f = max(0.0, m) / gmax
        if rule == "paper":
            g.append(g[-1] * math.exp(-k * f * h))
        else:
            b = k * f + r
            target = gmax * r / b
            g.append(target + (g[-1] - target) * math.exp(-b * h))
    return np.array(g)


def held_schedule(time: np.ndarray, repeat: int) -> tuple[np.ndarray, np.ndarray]:
    """Communication points and held frames of the trial repeated back to back."""
    n = len(time)
    step = (time[-1] - time[0]) / (n - 1)
    period = time[-1] - time[0] + step
    points = np.concatenate([r * period + (time - time[0]) for r in range(repeat)] + [[repeat * period]])
    return points, np.tile(np.arange(n), repeat)


def test_hamner_files_and_columns(hamner_run):
    out, proc = hamner_run
    for name in ("opensim_fatigue_r.csv", "opensim_joints_r.csv", "opensim_report.md", "opensim_fatigue.png",
                 "opensim_moments.png"):
        assert (out / name).is_file(), name
    for name in ("opensim_fatigue.png", "opensim_moments.png"):
        assert (out / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    head, _ = read_csv(out / "opensim_fatigue_r.csv")
    assert set(COLUMNS) <= set(head)
    assert proc.stdout.startswith("# OpenSim trial on the ArmFatigue FMU")


def test_hamner_external_strength_follows_the_sto(hamner_run):
    out, _ = hamner_run
    _, col = read_csv(out / "opensim_fatigue_r.csv")
    _, mot_labels, mot = plain(HAMNER["motion"])
    _, sto_labels, sto = plain(HAMNER["moments"])
    points, frames = held_schedule(mot[:, 0], REPEAT)
    assert len(col["time_s"]) == len(points) == REPEAT * len(mot) + 1
    assert col["time_s"] == pytest.approx(points, rel=1e-15, abs=1e-15)
    for joint, name in (("shoulder", "arm_flex_r_moment"), ("elbow", "elbow_flex_r_moment")):
        moments = sto[:, sto_labels.index(name)][frames]
        g = DOF[joint]
        # the OpenSim moments, written at full precision, are the .sto's exactly
        assert np.array_equal(col[f"{g}.moment_opensim"][:-1], moments)
        expected = exact_strength(ref.strength_max(joint, 0), moments, np.diff(points))
        assert col[f"{g}.strength_external"] == pytest.approx(expected, rel=1e-12)
        # the arm run follows the FMU's own torques the same way
        own = exact_strength(ref.strength_max(joint, 0), col[f"{g}.moment_before"][:-1], np.diff(points))
        assert col[f"{g}.strength_before"] == pytest.approx(own, rel=1e-12)
        assert np.all(col[f"{g}.strength_max"] == ref.strength_max(joint, 0))
        # both runs fatigue: the running arm is loaded in flexion part of the time
        assert col[f"{g}.strength_external"][-1] < 0.99 * ref.strength_max(joint, 0)


def test_hamner_report_numbers_are_the_csvs(hamner_run):
    """RMS and correlation in the report recomputed here from the CSV's first repetition."""
    out, proc = hamner_run
    _, col = read_csv(out / "opensim_fatigue_r.csv")
    n = len(col["time_s"]) // REPEAT
    md = (out / "opensim_report.md").read_text()
    assert md.strip() == proc.stdout.strip()
    for joint in ("shoulder", "elbow"):
        g = DOF[joint]
        a, b = col[f"{g}.moment_opensim"][:n], col[f"{g}.moment_before"][:n]
        rms = math.sqrt(np.mean((b - a) ** 2))
        r = np.corrcoef(a, b)[0, 1]
        row = re.search(rf"^\| {joint} flexion \| before \| ([-\d.]+) \| ([-\d.]+) \| ([-\d.]+) %", md, re.M)
        assert row, md
        assert float(row.group(1)) == pytest.approx(r, abs=5e-5)
        assert float(row.group(2)) == pytest.approx(rms, abs=5e-4)
        assert float(row.group(3)) == pytest.approx(100 * rms / math.sqrt(np.mean(a * a)), abs=0.05)
    # the paper's segments (Eq. 7-8 for 65.9 kg, 1.83 m); no model given, none guessed
    for text in ("| upper arm: mass [kg] | 1.8451 | — |", "| upper arm: length, joint to joint [m] | 0.3404 | — |",
                 "| forearm + hand: mass [kg] | 1.5158 | — |", "no model;"):
        assert text in md, text


def test_hamner_joint_inputs_are_the_mapped_motion(hamner_run):
    """opensim_joints.csv: q = the mapping of the (filtered) coordinates. The 6 Hz
    filter takes out the motion capture's noise (RMS up to 1° here) but adds no
    offset, and the velocities integrate back to the angles."""
    out, _ = hamner_run
    _, q = read_csv(out / "opensim_joints_r.csv")
    _, labels, mot = plain(HAMNER["motion"])
    for i, (name, sign) in enumerate((("arm_flex_r", -1), ("arm_add_r", 1), ("arm_rot_r", 1), ("elbow_flex_r", -1),
                                      ("pro_sup_r", 1)), start=1):
        raw = sign * np.radians(mot[:, labels.index(name)])
        assert abs(np.mean(q[f"q{i}"] - raw)) < math.radians(0.05), name
        assert np.corrcoef(q[f"q{i}"], raw)[0, 1] > 0.95, name
        # the velocity integrates back to the angle (trapezoid rule, 60 Hz)
        dt = np.diff(mot[:, 0])
        integral = q[f"q{i}"][0] + np.concatenate([[0], np.cumsum(0.5 * (q[f"qd{i}"][1:] + q[f"qd{i}"][:-1]) * dt)])
        assert np.abs(integral - q[f"q{i}"]).max() < math.radians(0.5), name


# --------------------------------------------------------------------------
# the command on arm26: a fixed shoulder and a slow flexion
# --------------------------------------------------------------------------

ARM26_BODY = (75.0, 1.80)


def arm26_command(motion: Path, fmu_path: Path, out: Path, *extra) -> subprocess.CompletedProcess:
    return command("--motion", motion, "--moments", ARM26["moments"], "--side", "r", "--body-mass", ARM26_BODY[0],
                   "--body-height", ARM26_BODY[1], "--recovery", "simultaneous", "--fmu", fmu_path, "--out", out,
                   *extra)


@pytest.fixture(scope="module")
def arm26_run(data, fmu_path, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("arm26") / "out"
    proc = arm26_command(ARM26["motion"], fmu_path, out)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return out


def test_arm26_elbow_is_gravity_and_scales_with_the_segments(arm26_run):
    """arm26's shoulder is fixed and its flexion slow, so both elbow moments are
    nearly the forearm's weight moment m·g·c·sin(elbow): OpenSim ≈ s·FMU with s the
    ratio of the forearm first moments m·c, 1.5343 × 0.1815 (the data README)
    over the FMU's 0.451·0.051 M × 0.146 H / 2 (Eq. 7-8), and at the end (90°,
    at rest) the FMU's moment is m·g·c."""
    body_mass, body_height = ARM26_BODY
    _, col = read_csv(arm26_run / "opensim_fatigue_r.csv")
    mc_fmu = 0.451 * 0.051 * body_mass * 0.146 * body_height / 2
    elbow = col["elbow_flexion.moment_before"]
    final = read_storage(ARM26["motion"]).angle("r_elbow_flex")[-1]
    assert elbow[-1] == pytest.approx(mc_fmu * ref.GRAVITY * math.sin(final), rel=2e-3)
    a = col["elbow_flexion.moment_opensim"][:-1]
    s = np.dot(a, elbow[:-1]) / np.dot(elbow[:-1], elbow[:-1])
    assert s == pytest.approx(1.5343 * 0.1815 / mc_fmu, rel=0.05)
    assert np.corrcoef(a, elbow[:-1])[0, 1] > 0.99
    # the simultaneous rule: Eq. 2 and 3 at once over the held moments
    points = col["time_s"]
    for joint in ("shoulder", "elbow"):
        expected = exact_strength(ref.strength_max(joint, 0), col[f"{DOF[joint]}.moment_opensim"][:-1],
                                  np.diff(points), rule="simultaneous")
        assert col[f"{DOF[joint]}.strength_external"] == pytest.approx(expected, rel=1e-12)


# --------------------------------------------------------------------------
# bad input: exit code 2, one message, nothing written
# --------------------------------------------------------------------------

def _without_column(src: Path, dst: Path, column: str) -> Path:
    lines = src.read_text().splitlines()
    end = lines.index("endheader")
    k = lines[end + 1].split("\t").index(column)
    out = [s.replace(f"nColumns={int(s.split('=')[1])}", f"nColumns={int(s.split('=')[1]) - 1}")
           if s.startswith("nColumns=") else s for s in lines[:end + 1]]
    for s in lines[end + 1:]:
        fields = s.split("\t")
        out.append("\t".join(fields[:k] + fields[k + 1:]))
    dst.write_text("\n".join(out) + "\n")
    return dst


def _first_rows(src: Path, dst: Path, n: int) -> Path:
    lines = src.read_text().splitlines()
    end = lines.index("endheader")
    head = [f"nRows={n}" if s.startswith("nRows=") else s for s in lines[:end + 2]]
    dst.write_text("\n".join(head + lines[end + 2:end + 2 + n]) + "\n")
    return dst


def _written(path: Path, content: bytes) -> Path:
    path.write_bytes(content)
    return path


def _shifted(src: Path, dst: Path, dt: float) -> Path:
    lines = src.read_text().splitlines()
    end = lines.index("endheader")
    rows = []
    for s in lines[end + 2:]:
        fields = s.split("\t")
        rows.append("\t".join([repr(float(fields[0]) + dt)] + fields[1:]))
    dst.write_text("\n".join(lines[:end + 2] + rows) + "\n")
    return dst


def _edited(src: Path, dst: Path, header: tuple[str, str] | None = None, column: str | None = None, fn=None,
            row: int | None = None) -> Path:
    """A copy of a Storage file with a header line replaced (old, new) and, in one
    column, fn applied to every value (or, with `row`, to that data row's only)."""
    lines = src.read_text().splitlines()
    end = lines.index("endheader")
    head = [header[1] if header and s == header[0] else s for s in lines[:end + 2]]
    rows = lines[end + 2:]
    if column is not None:
        k = lines[end + 1].split("\t").index(column)
        for i, s in enumerate(rows):
            if row is None or i == row:
                fields = s.split()
                fields[k] = repr(fn(float(fields[k])))
                rows[i] = "\t".join(fields)
    dst.write_text("\n".join(head + rows) + "\n")
    return dst


def _radians(src: Path, dst: Path, columns) -> Path:
    for c in columns:
        _edited(src, dst, column=c, fn=math.radians)
        src = dst
    return dst


BAD = {
    "missing coordinate column": (lambda d: {"motion": _without_column(ARM26["motion"], d / "m.mot", "r_elbow_flex")},
                                  "no column 'r_elbow_flex'"),
    "missing moment column": (lambda d: {"moments": _without_column(ARM26["moments"], d / "m.sto",
                                                                    "r_elbow_flex_moment")},
                              "no column 'r_elbow_flex_moment'"),
    "side absent from the file": (lambda d: {"side": "l"}, "no arm coordinates of side 'l'"),
    "side not r or l": (lambda d: {"side": "x"}, "invalid choice: 'x'"),
    "motion file missing": (lambda d: {"motion": d / "none.mot"}, "no such file"),
    "moments file is a directory": (lambda d: {"moments": d}, "is a directory"),
    "binary motion file": (lambda d: {"motion": _written(d / "b.mot", b"\x00\xff\xfe" * 50)}, "not a text file"),
    "not a storage file": (lambda d: {"motion": _written(d / "t.mot", b"time a\n0 1\n")}, "no 'endheader'"),
    "moments shorter than the motion": (lambda d: {"moments": _first_rows(ARM26["moments"], d / "s.sto", 60)},
                                        "time ranges differ"),
    "moments shifted in time": (lambda d: {"moments": _shifted(ARM26["moments"], d / "s.sto", 0.5)},
                                "time ranges differ"),
    "repeat 0": (lambda d: {"repeat": 0}, "--repeat must be at least 1"),
    "body mass 0": (lambda d: {"body-mass": 0}, "--body-mass"),
    "body height nan": (lambda d: {"body-height": "nan"}, "--body-height"),
    "cutoff above Nyquist": (lambda d: {"cutoff": 61}, "Nyquist"),
    # plausible files, wrong units or impossible values
    "degrees under inDegrees=no": (
        lambda d: {"motion": _edited(ARM26["motion"], d / "deg.mot", ("inDegrees=yes", "inDegrees=no"))},
        "r_elbow_flex reaches 90.17066638 rad (5166.4°) (data row 121), outside a human elbow flexion range "
        "-30…180°, reading the angles in radians as the header says (inDegrees=no); read as degrees the motion "
        "fits: --angle-unit degrees if the header is wrong"),
    "radians under inDegrees=yes": (
        lambda d: {"motion": _radians(ARM26["motion"], d / "rad.mot", ("r_shoulder_elev", "r_elbow_flex"))},
        "the header says inDegrees=yes, but no arm angle moves more than 3.2° from zero (the largest, "
        "1.5737750170483564, at r_elbow_flex): these look like radians; --angle-unit radians reads them so"),
    "degrees given as radians": (
        lambda d: {"angle-unit": "radians"}, "r_elbow_flex reaches 90.17066638 rad (5166.4°)"),
    "a 1e308 N·m row": (
        lambda d: {"moments": _edited(ARM26["moments"], d / "big.sto", column="r_elbow_flex_moment",
                                      fn=lambda x: 1e308, row=40)},
        "r_elbow_flex_moment is 1e+308 N·m at data row 41: more than 1000 N·m is no human arm's moment"),
    "a 1e308 degree coordinate": (
        lambda d: {"motion": _edited(ARM26["motion"], d / "big.mot", column="r_elbow_flex", fn=lambda x: 1e308,
                                     row=40)},
        "r_elbow_flex reaches 1e+308° (data row 41), outside a human elbow flexion range -30…180°"),
    "a 1e308 degree torso coordinate": (
        lambda d: {"motion": _edited(HAMNER["motion"], d / "big.mot", column="pelvis_tilt", fn=lambda x: 1e308,
                                     row=7),
                   "moments": HAMNER["moments"]},
        "pelvis_tilt reaches 1e+308° (data row 8), outside -180…180°"),
    "a 1e308 s time": (
        lambda d: {"motion": _edited(ARM26["motion"], d / "t.mot", column="time", fn=lambda x: 1e308, row=120)},
        "the time frames are not evenly spaced"),
}


@pytest.mark.parametrize("case", list(BAD), ids=list(BAD))
def test_bad_input_exit_2_one_message_nothing_written(data, fmu_path, tmp_path, capsys, case):
    """In this process (armfatigue.cli.main, as the command runs it; test_cli.py runs
    the command itself on bad input)."""
    from armfatigue import cli

    make, message = BAD[case]
    args = {"motion": ARM26["motion"], "moments": ARM26["moments"], "side": "r", "body-mass": 70, "body-height": 1.7,
            "repeat": 1, "cutoff": 6, "fmu": fmu_path}
    args.update(make(tmp_path))
    out = tmp_path / "out"
    code = cli.main(["opensim", *[str(x) for k, v in args.items() for x in (f"--{k}", v)], "--out", str(out)])
    std = capsys.readouterr()
    assert code == 2, std.err
    assert std.err.count("\n") == 1 and std.err.startswith("armfatigue opensim: error: "), std.err
    assert message in std.err, std.err
    assert std.out == ""
    assert not out.exists()


def test_angle_unit_states_what_the_header_gets_wrong(arm26_run, fmu_path, tmp_path):
    """arm26 with its header saying inDegrees=no, read with --angle-unit degrees,
    gives the original's result bit for bit; converted to radians under
    inDegrees=yes and read with --angle-unit radians, the original's joints to the
    rounding of the conversion."""
    from armfatigue.opensim import coupling

    wrong_header = _edited(ARM26["motion"], tmp_path / "deg.mot", ("inDegrees=yes", "inDegrees=no"))
    proc = arm26_command(wrong_header, fmu_path, tmp_path / "out", "--angle-unit", "degrees")
    assert proc.returncode == 0, proc.stderr
    for name in ("opensim_joints_r.csv", "opensim_fatigue_r.csv"):
        assert (tmp_path / "out" / name).read_bytes() == (arm26_run / name).read_bytes(), name
    radians = _radians(ARM26["motion"], tmp_path / "rad.mot", ("r_shoulder_elev", "r_elbow_flex"))
    as_is = coupling.scipy_joints(coupling.read_motion(ARM26["motion"], "r", 6.0))
    read = coupling.scipy_joints(coupling.read_motion(radians, "r", 6.0, in_degrees=False))
    for k in range(3):
        assert read[k] == pytest.approx(as_is[k], rel=1e-9, abs=1e-12), k
