"""What remains between the FMU's arm and an OpenSim model's, one cause at a time.

The FMU's arm (Table 3 of Ma et al. 2010, with the model's segments) is an
idealisation of the model's: its joint axes are those of Table 3, its joints
lie on two straight segments, and each segment's mass sits on its line with
a diagonal inertia. ``variants`` makes that idealisation in OpenSim itself,
step by step and cumulatively, on copies of the model, so that OpenSim's
inverse dynamics of each copy (armfatigue.opensim.inverse_dynamics.solve)
says how much of the difference each step takes away:

1. ``axes``: every arm coordinate turns about the FMU's axis (at the zero
   posture, in the base frame: flexion about −y, adduction about +x, rotation
   and pronation about +z, elbow flexion about −y), through its own joint
   centre;
2. ``centres``: the elbow straight below the shoulder at the upper arm's
   length, and every joint below the elbow (the radioulnar joint, the wrist)
   on the straight line below the elbow, at its distance along the model's
   forearm line (no carrying angle);
3. ``masses``: each segment's mass, centre of mass (on its line) and diagonal
   inertia as the FMU takes them (armfatigue.opensim.model.Segment), the whole
   forearm's on the body that the pronation coordinate turns (the FMU's
   forearm turns whole about its axis), the other bodies massless.

After the three the model's arm is the FMU's, and the two inverse dynamics
agree to the solver's precision (tests/python/test_opensim.py).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import CommandError
from .model import DOWN, FMU_AXIS, Arm, Loaded, mat, reason, to_base, vec

STEPS = ("axes", "centres", "masses")
TEXT = {
    "axes": "the FMU's joint axes",
    "centres": "the FMU's joint centres (elbow below the shoulder, the forearm straight)",
    "masses": "the FMU's segments (centres of mass on the lines, diagonal inertia symmetric about the line, the forearm turning whole)",
}


class _Pose:
    """The zero posture's base frame of a loaded model: B coordinates <-> ground."""

    def __init__(self, loaded: Loaded, arm: Arm):
        loaded.zero_arm(arm.naming.coordinates.values())
        s = loaded.state
        frame_p = loaded.model.getJointSet().get(arm.shoulder_joint).getParentFrame()
        self.r = mat(frame_p.getTransformInGround(s).R())
        self.p = vec(frame_p.getPositionInGround(s))
        self.t, self.det = to_base(arm.side)

    def point(self, p_base: np.ndarray) -> np.ndarray:
        return self.p + self.r @ (self.t.T @ p_base)

    def base_point(self, p_ground: np.ndarray) -> np.ndarray:
        return self.t @ (self.r.T @ (p_ground - self.p))

    def axial(self, a_base: np.ndarray) -> np.ndarray:
        return self.det * (self.r @ (self.t.T @ a_base))

    def tensor(self, i_base: np.ndarray) -> np.ndarray:
        m = self.r @ self.t.T
        return m @ i_base @ m.T


def _reinit(loaded: Loaded) -> None:
    loaded.model.finalizeFromProperties()
    loaded.state = loaded.model.initSystem()


def _offset_frame(joint, which: str):
    """The joint's own offset frame that is its parent (`which` = "parent") frame, writable."""
    name = (joint.getParentFrame() if which == "parent" else joint.getChildFrame()).getName()
    for i in range(joint.getPropertyByName("frames").size()):
        if joint.get_frames(i).getName() == name:
            return joint.upd_frames(i)
    raise CommandError(f"joint {joint.getName()}: its {which} frame is not an offset frame of its own")


def _axes(loaded: Loaded, arm: Arm) -> None:
    osim, model = loaded.osim, loaded.model
    pose = _Pose(loaded, arm)
    s = loaded.state
    for role, name in arm.naming.coordinates.items():
        joint = model.getCoordinateSet().get(name).getJoint()
        custom = osim.CustomJoint.safeDownCast(joint)
        if custom is None:
            raise CommandError(f"{arm.path}: {name}'s joint {joint.getName()} is a {joint.getConcreteClassName()}, "
                               "not a CustomJoint: its axis cannot be set")
        r_gj = mat(joint.getParentFrame().getTransformInGround(s).R())
        a_j = r_gj.T @ pose.axial(FMU_AXIS[role])
        st = custom.updSpatialTransform()
        for k in range(3):
            ta = st.updTransformAxis(k)
            if name in _names(ta):
                linear = osim.LinearFunction.safeDownCast(ta.getFunction())
                sign = 1.0 if linear is None or linear.getSlope() >= 0 else -1.0
                ta.setAxis(osim.Vec3(*(sign * a_j)))
                break
    for joint in {model.getCoordinateSet().get(c).getJoint().getName() for c in arm.naming.coordinates.values()}:
        _complete_rotations(osim, osim.CustomJoint.safeDownCast(model.getJointSet().get(joint)).updSpatialTransform())
    _reinit(loaded)


def _names(transform_axis) -> list[str]:
    names = transform_axis.getCoordinateNames()
    return [names.getValue(i) for i in range(names.size())]


def _complete_rotations(osim, st) -> None:
    """The rotation axes without a coordinate made perpendicular to those with one and to each other
    (OpenSim refuses collinear axes; an axis without a coordinate does not turn)."""
    used = [vec(st.getTransformAxis(k).getAxis()) for k in range(3) if _names(st.getTransformAxis(k))]
    basis = [u / np.linalg.norm(u) for u in used]
    for k in range(3):
        ta = st.updTransformAxis(k)
        if _names(ta):
            continue
        for e in np.eye(3):
            v = e - sum((e @ b) * b for b in basis)
            if np.linalg.norm(v) > 0.5:
                v /= np.linalg.norm(v)
                basis.append(v)
                ta.setAxis(osim.Vec3(*v))
                break


def _move_parent_frame(loaded: Loaded, joint, p_ground: np.ndarray) -> None:
    frame = _offset_frame(joint, "parent")
    body = joint.getParentFrame().findBaseFrame()
    x = body.getTransformInGround(loaded.state)
    local = mat(x.R()).T @ (p_ground - vec(x.p()))
    frame.set_translation(loaded.osim.Vec3(*local))
    _reinit(loaded)


def _centres(loaded: Loaded, arm: Arm, forearm_line: np.ndarray) -> None:
    """forearm_line: the model's forearm direction (elbow -> distal end) in B, from the model as read."""
    model = loaded.model
    pose = _Pose(loaded, arm)
    elbow = model.getJointSet().get(arm.elbow_joint)
    old_elbow = pose.base_point(vec(elbow.getChildFrame().getPositionInGround(loaded.state)))
    new_elbow = arm.upper_arm.length * DOWN
    below = []
    tree = loaded.tree()
    fore_top = elbow.getChildFrame().findBaseFrame().getName()
    for body in arm.forearm.bodies:
        if body != fore_top:
            joint = model.getJointSet().get(tree[body][0])
            p = pose.base_point(vec(joint.getParentFrame().getPositionInGround(loaded.state)))
            below.append((joint.getName(), float((p - old_elbow) @ forearm_line)))
    _move_parent_frame(loaded, elbow, pose.point(new_elbow))
    for name, along in sorted(below, key=lambda x: x[1]):
        pose = _Pose(loaded, arm)
        _move_parent_frame(loaded, model.getJointSet().get(name), pose.point(new_elbow + along * DOWN))


def _masses(loaded: Loaded, arm: Arm) -> None:
    osim, model = loaded.osim, loaded.model
    pose = _Pose(loaded, arm)
    s = loaded.state
    coords = arm.naming.coordinates
    elbow = model.getJointSet().get(arm.elbow_joint)
    if "pronation" in coords:
        carrier = model.getCoordinateSet().get(coords["pronation"]).getJoint().getChildFrame().findBaseFrame().getName()
    else:
        carrier = elbow.getChildFrame().findBaseFrame().getName()
    segments = ((arm.upper_arm, arm.upper_arm.bodies[0], np.zeros(3)),
                (arm.forearm, carrier, arm.upper_arm.length * DOWN))
    for seg, carrier_body, proximal in segments:
        for name in seg.bodies:
            body = model.getBodySet().get(name)
            if name != carrier_body:
                body.setMass(0.0)
                body.setMassCenter(osim.Vec3(0.0, 0.0, 0.0))
                body.setInertia(osim.Inertia(0.0, 0.0, 0.0, 0.0, 0.0, 0.0))
                continue
            x = body.getTransformInGround(s)
            r_gb, p_gb = mat(x.R()), vec(x.p())
            com = r_gb.T @ (pose.point(proximal + seg.com * DOWN) - p_gb)
            i_b = r_gb.T @ pose.tensor(np.diag((seg.transverse, seg.transverse, seg.inertia[2]))) @ r_gb
            body.setMass(seg.mass)
            body.setMassCenter(osim.Vec3(*com))
            body.setInertia(osim.Inertia(i_b[0, 0], i_b[1, 1], i_b[2, 2], i_b[0, 1], i_b[0, 2], i_b[1, 2]))
    _reinit(loaded)


def forearm_line(loaded: Loaded, arm: Arm) -> np.ndarray:
    """The model's forearm direction (elbow -> distal end, the line its Segment was measured on) in B."""
    from .model import _distal_end

    pose = _Pose(loaded, arm)
    model, s = loaded.model, loaded.state
    elbow = model.getJointSet().get(arm.elbow_joint)
    e = pose.base_point(vec(elbow.getChildFrame().getPositionInGround(s)))
    tree = loaded.tree()
    fore_top = elbow.getChildFrame().findBaseFrame().getName()
    end, kind = _distal_end(loaded, tree, list(arm.forearm.bodies), fore_top, e, pose.base_point)
    if not kind.startswith("joint "):  # no joint below the elbow: nothing is placed on the line
        return DOWN.copy()
    d = end - e
    return d / np.linalg.norm(d)


def variants(model_path: Path, arm: Arm):
    """Yields (step, loaded model) for each step of STEPS, cumulatively, on one copy of the model."""
    loaded = Loaded(model_path)
    line = forearm_line(loaded, arm)
    for step in STEPS:
        try:
            if step == "axes":
                _axes(loaded, arm)
            elif step == "centres":
                _centres(loaded, arm, line)
            else:
                _masses(loaded, arm)
        except CommandError:
            raise
        except Exception as e:
            raise CommandError(f"{model_path}: making {TEXT[step]} in OpenSim failed: {reason(e)}") from None
        yield step, loaded
