"""Two oracles for the arm's inverse dynamics on a moving torso, written
without any of the library's code (tests/base_motion.rs runs this script).

Reads on stdin a JSON object {"gravity": g, "cases": [...]}, each case the
arm's two segments (mass, length, centre of mass from the proximal joint,
principal moments (Ixx, Iyy, Izz) in the link axes, z along the segment), a
posture q, qd, qdd, the loads at the hand (a point-mass tool on the forearm
axis tool_offset beyond the wrist, the thrust pushing the hand toward the
elbow, a force in torso coordinates) and the torso's motion (pitch, roll,
acceleration of the shoulder, angular velocity and acceleration, all in
torso coordinates; the torso's orientation to gravity R = Ry(pitch) Rx(roll)).
Writes on stdout {"mujoco_version": ..., "rnea": [...], "mujoco": [...]}, the
joint torques of each case by

- "rnea": a textbook recursive Newton-Euler on a fixed base, every vector in
  base coordinates (the Luh-Walker-Paul form, not the link-coordinate form
  of the library), with gravity replaced by the equivalent field
  g_eq = R^T (0, 0, -g) - a. It holds only while the torso does not turn,
  so it is null for the cases where it does.
- "mujoco": MuJoCo (PyPI mujoco-core) inverse dynamics, mj_rne, of the same
  chain under a free-floating torso: a free joint whose position,
  quaternion, velocity and acceleration are the torso's; the arm's five
  hinges are read from the result, the hand forces added as -J^T F with
  mj_applyFT.

The chain is Table 3 of Ma et al. (2010), retyped here: modified
Denavit-Hartenberg (Khalil-Kleinfinger) T = Rx(alpha) Tx(d) Rz(theta) Tz(r),
alpha = (-pi/2, -pi/2, -pi/2, -pi/2, pi/2), d = 0,
r = (0, 0, -upper arm length, 0, 0), theta = q + (-pi/2, -pi/2, -pi/2, 0, 0);
the upper arm on link 3 from the shoulder (o3 + h_u z3) to the elbow (o3),
the forearm on link 5 from the elbow along -z5 to the wrist.
"""

from __future__ import annotations

import json
import math
import sys

import numpy as np

ALPHA = (-math.pi / 2, -math.pi / 2, -math.pi / 2, -math.pi / 2, math.pi / 2)
THETA_INI = (-math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0, 0.0)


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def frames(q, h_u: float):
    """Axes (columns) and origins of frames 1..5 in base coordinates."""
    r_dh = (0.0, 0.0, -h_u, 0.0, 0.0)
    rot, pos = np.eye(3), np.zeros(3)
    out = []
    for j in range(5):
        step = rot_x(ALPHA[j]) @ rot_z(q[j] + THETA_INI[j])
        # Tz(r) after the rotations: the origin moves along the new z.
        rot = rot @ step
        pos = pos + rot[:, 2] * r_dh[j]
        out.append((rot.copy(), pos.copy()))
    return out


def bodies(case, q):
    """(link index, mass, centre, inertia tensor) in base coordinates, and
    the hand point and the force on it."""
    up, fa = case["upper_arm"], case["forearm"]
    f = frames(q, up["length"])
    shoulder, elbow = f[0][1], f[2][1]
    along_upper = (elbow - shoulder) / np.linalg.norm(elbow - shoulder)
    forearm_axis = -f[4][0][:, 2]
    r3, r5 = f[2][0], f[4][0]
    result = [
        (2, up["mass"], shoulder + up["com"] * along_upper, r3 @ np.diag(up["inertia"]) @ r3.T),
        (4, fa["mass"], elbow + fa["com"] * forearm_axis, r5 @ np.diag(fa["inertia"]) @ r5.T),
        (4, case["tool_mass"], elbow + (fa["length"] + case["tool_offset"]) * forearm_axis, np.zeros((3, 3))),
    ]
    hand = elbow + fa["length"] * forearm_axis
    force = -case["thrust"] * forearm_axis + np.array(case["hand_force"])
    return f, result, hand, force


def equivalent_gravity(case, g: float) -> np.ndarray:
    r = rot_y(case["pitch"]) @ rot_x(case["roll"])
    return r.T @ np.array([0.0, 0.0, -g]) - np.array(case["acceleration"])


def rnea_fixed_base(case, g_eq: np.ndarray) -> list[float]:
    """Recursive Newton-Euler in base coordinates, base still, field g_eq."""
    q, qd, qdd = case["q"], case["qd"], case["qdd"]
    f, body_list, hand, hand_force = bodies(case, q)
    z = [fr[0][:, 2] for fr in f]
    o = [fr[1] for fr in f]
    w, wd, acc = np.zeros(3), np.zeros(3), -g_eq
    prev = np.zeros(3)
    ws, wds, accs = [], [], []
    for j in range(5):
        acc = acc + np.cross(wd, o[j] - prev) + np.cross(w, np.cross(w, o[j] - prev))
        wd = wd + qdd[j] * z[j] + qd[j] * np.cross(w, z[j])
        w = w + qd[j] * z[j]
        prev = o[j]
        ws.append(w)
        wds.append(wd)
        accs.append(acc)
    force, moment = np.zeros(3), np.zeros(3)
    tau = [0.0] * 5
    for j in reversed(range(5)):
        if j < 4:
            moment = moment + np.cross(o[j + 1] - o[j], force)
        for link, m, c, inertia in body_list:
            if link != j:
                continue
            rc = c - o[j]
            a_c = accs[j] + np.cross(wds[j], rc) + np.cross(ws[j], np.cross(ws[j], rc))
            fb = m * a_c
            force = force + fb
            moment = moment + np.cross(rc, fb) + inertia @ wds[j] + np.cross(ws[j], inertia @ ws[j])
        if j == 4:
            force = force - hand_force
            moment = moment - np.cross(hand - o[4], hand_force)
        tau[j] = float(moment @ z[j])
    return tau


def quaternion(r: np.ndarray) -> np.ndarray:
    """(w, x, y, z) of a rotation matrix (Shepperd's method, largest pivot)."""
    t = np.trace(r)
    k = int(np.argmax([t, r[0, 0], r[1, 1], r[2, 2]]))
    if k == 0:
        w = math.sqrt(1.0 + t) / 2
        v = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]]) / (4 * w)
        return np.array([w, *v])
    i, j, l = k - 1, k % 3, (k + 1) % 3
    x = math.sqrt(1.0 + r[i, i] - r[j, j] - r[l, l]) / 2
    quat = np.zeros(4)
    quat[0] = (r[l, j] - r[j, l]) / (4 * x)
    quat[1 + i] = x
    quat[1 + j] = (r[j, i] + r[i, j]) / (4 * x)
    quat[1 + l] = (r[l, i] + r[i, l]) / (4 * x)
    return quat


def fmt(v) -> str:
    return " ".join(repr(float(x)) for x in v)


def mjcf(case, g: float) -> str:
    """The chain at q = 0 under a free torso: joint axes and points in torso
    (= base) coordinates; bodies world-aligned at q = 0; the tool merged into
    the forearm's inertia (parallel axes)."""
    up, fa = case["upper_arm"], case["forearm"]
    f0, body_list, _, _ = bodies(case, [0.0] * 5)
    elbow = f0[2][1]
    axes = [fr[0][:, 2] for fr in f0]
    _, m_u, c_u, i_u = body_list[0]
    parts = [(m, c, i) for _, m, c, i in body_list[1:]]
    m_f = sum(m for m, _, _ in parts)
    c_f = sum(m * c for m, c, _ in parts) / m_f
    i_f = sum(i + m * ((c - c_f) @ (c - c_f) * np.eye(3) - np.outer(c - c_f, c - c_f)) for m, c, i in parts)

    def full(i):
        return fmt([i[0, 0], i[1, 1], i[2, 2], i[0, 1], i[0, 2], i[1, 2]])

    joints_u = "".join(
        f'<joint name="q{j + 1}" type="hinge" pos="0 0 0" axis="{fmt(axes[j])}"/>' for j in range(3)
    )
    joints_f = "".join(
        f'<joint name="q{j + 1}" type="hinge" pos="0 0 0" axis="{fmt(axes[j])}"/>' for j in range(3, 5)
    )
    return (
        f'<mujoco model="arm on a free torso"><option gravity="0 0 {-g!r}"/><worldbody>'
        '<body name="torso"><freejoint name="torso"/>'
        '<inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>'
        f'<body name="upper_arm" pos="0 0 0">{joints_u}'
        f'<inertial pos="{fmt(c_u)}" mass="{m_u!r}" fullinertia="{full(i_u)}"/>'
        f'<body name="forearm" pos="{fmt(elbow)}">{joints_f}'
        f'<inertial pos="{fmt(c_f - elbow)}" mass="{m_f!r}" fullinertia="{full(i_f)}"/>'
        "</body></body></body></worldbody></mujoco>"
    )


def mujoco_torques(mujoco, models: dict, case, g: float) -> list[float]:
    xml = mjcf(case, g)
    if xml not in models:
        model = mujoco.MjModel.from_xml_string(xml)
        models[xml] = (model, mujoco.MjData(model))
    model, data = models[xml]
    r = rot_y(case["pitch"]) @ rot_x(case["roll"])
    # Free joint: position and quaternion in the world; linear velocity and
    # acceleration of its origin in world coordinates, angular ones in the
    # torso's own (MuJoCo's convention for free joints).
    data.qpos[:] = [0.0, 0.0, 0.0, *quaternion(r), *case["q"]]
    data.qvel[:] = [*case["shoulder_velocity"], *case["angular_velocity"], *case["qd"]]
    data.qacc[:] = [*(r @ np.array(case["acceleration"])), *case["angular_acceleration"], *case["qdd"]]
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    mujoco.mj_comVel(model, data)
    # The inputs as MuJoCo reads them: the torso's orientation and its
    # angular velocity in its own frame.
    torso = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "torso")
    assert np.allclose(data.xmat[torso].reshape(3, 3), r, atol=1e-14), "torso orientation"
    vel = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, torso, vel, 1)
    assert np.allclose(vel[:3], case["angular_velocity"], atol=1e-12), "torso angular velocity"
    tau = np.zeros(model.nv)
    mujoco.mj_rne(model, data, 1, tau)
    # The hand forces: -J^T F at the wrist, o5 - h_f z5.
    j5 = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "q5")
    forearm = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "forearm")
    z5 = data.xaxis[j5].copy()
    hand = data.xanchor[j5] - case["forearm"]["length"] * z5
    force = case["thrust"] * z5 + r @ np.array(case["hand_force"])
    mujoco.mj_applyFT(model, data, -force, np.zeros(3), hand, forearm, tau)
    return [float(t) for t in tau[6:]]


def main() -> None:
    import mujoco

    request = json.load(sys.stdin)
    g = request["gravity"]
    rnea, mj, models = [], [], {}
    for case in request["cases"]:
        turning = any(case["angular_velocity"]) or any(case["angular_acceleration"])
        rnea.append(None if turning else rnea_fixed_base(case, equivalent_gravity(case, g)))
        mj.append(mujoco_torques(mujoco, models, case, g))
    json.dump({"mujoco_version": mujoco.__version__, "rnea": rnea, "mujoco": mj}, sys.stdout)


if __name__ == "__main__":
    main()
