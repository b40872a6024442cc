"""External joint torques through the packaged FMU: with `load_source = external`
the fatigue loads are Γ = max(0, torque) of the inputs `shoulder.torque` and
`elbow.torque`; the strength still follows the posture (posture mode) or the
fixed mean and SD; `tau1..5` are still the built-in arm's and drive nothing.

The reference is Eq. 2-3 (and Eq. 1 for U) integrated exactly over
piecewise-constant torques, written below in Γcem and Γmax, independently of
the model's code.
"""

from __future__ import annotations

import math

import pytest

import reference as ref
from armfmu import paper_case
from test_errors import refused

ARM, EXTERNAL = 1, 2

# duration [s], shoulder and elbow flexion moments [N.m], resting
SCHEDULE = [
    (20.0, 30.0, 10.0, False),
    (15.0, -5.0, 12.5, False),
    (10.0, 40.0, 40.0, True),
    (25.0, 42.0, -3.0, False),
    (30.0, 0.0, 0.0, False),
    (45.0, 22.0, 8.0, True),
    (200.0, 55.0, 60.0, False),
]


def exact_phase(strength, u, gmax, moment, resting, t, k=ref.K, r=ref.R):
    """Γcem and U after t seconds of one phase (closed forms of Eq. 2, Eq. 4, Eq. 1)."""
    load = max(0.0, moment)
    if resting:
        return gmax + (strength - gmax) * math.exp(-r * t), u
    if load == 0.0:
        return strength, u
    a = k * load / gmax
    u += gmax * load / strength**2 * math.expm1(2.0 * a * t) / (2.0 * a)
    return strength * math.exp(-a * t), u


def test_load_source_enumeration(model):
    v = model.variables["load_source"]
    assert v.causality == "parameter" and v.variability == "fixed"
    assert int(v.start) == ARM
    assert {int(item.value): item.name for item in v.declaredType.items} == {ARM: "arm", EXTERNAL: "external"}
    for d in ("shoulder_flexion", "shoulder_adduction", "shoulder_internal_rotation", "elbow_flexion",
              "forearm_pronation"):
        t = model.variables[f"moment.{d}"]
        assert (t.causality, t.variability, t.unit, float(t.start)) == ("input", "continuous", "N.m", 0.0)
    # the earlier names of the two flexion moments are their aliases: the same value
    # reference, local (FMI 2.0: at most one input in an alias set), no start of their own
    for j in ref.JOINTS:
        t, m = model.variables[f"{j}.torque"], model.variables[f"moment.{j}_flexion"]
        assert t.valueReference == m.valueReference
        assert (t.causality, t.variability, t.unit, t.start) == ("local", "continuous", "N.m", None)


def test_external_mode_integrates_eq_2_and_3_exactly(make_instance):
    z = {"shoulder": -1.0, "elbow": 0.5}
    inst = make_instance()
    inst.initialize(paper_case(2.5, 0, load_source=EXTERNAL, **{f"{j}.strength_z": z[j] for j in ref.JOINTS}))
    gmax = {j: ref.strength_max(j, z[j]) for j in ref.JOINTS}
    state = {j: (gmax[j], 0.0) for j in ref.JOINTS}
    for i, (duration, shoulder, elbow, resting) in enumerate(SCHEDULE):
        moments = {"shoulder": shoulder, "elbow": elbow}
        inst.set({"shoulder.torque": shoulder, "elbow.torque": elbow, "resting": resting})
        for j in ref.JOINTS:
            assert inst.get(f"{j}.load") == max(0.0, moments[j]), (i, j)
        inst.advance(duration, duration / 4)
        # the built-in arm's torques are still Table 5's (2.5 kg, the paper's posture)
        assert -inst.get("tau1") == pytest.approx(ref.TORQUE[2.5]["shoulder"], abs=2e-3)
        assert -inst.get("tau4") == pytest.approx(ref.TORQUE[2.5]["elbow"], abs=2e-3)
        for j in ref.JOINTS:
            state[j] = exact_phase(*state[j], gmax[j], moments[j], resting, duration)
            assert inst.get(f"{j}.strength_max") == pytest.approx(gmax[j], rel=1e-15)
            assert inst.get(f"{j}.strength") == pytest.approx(state[j][0], rel=1e-12), (i, j)
            assert inst.get(f"{j}.U") == pytest.approx(state[j][1], rel=1e-12, abs=0.0), (i, j)
    # the last phase drove both joints below their loads
    assert all(inst.get(f"{j}.exhausted") for j in ref.JOINTS)


def test_exhaustion_stop_at_the_external_load(make_instance):
    """A constant 30 N.m on the mean shoulder stops at ET = -ln f / (k f), f = 30/75.620."""
    inst = make_instance()
    inst.initialize(paper_case(2.5, 0, load_source=EXTERNAL, stop_at_exhaustion=True, **{"shoulder.torque": 30.0}))
    f = 30.0 / ref.strength_max("shoulder", 0)
    status = 0
    while status == 0:
        status = inst.step(50.0)
    assert status == 2
    assert inst.last_successful_time() == pytest.approx(-math.log(f) / (ref.K * f), rel=1e-12)
    assert inst.get("elbow.load") == 0.0 and inst.get("elbow.strength") == ref.strength_max("elbow", 0)


def test_posture_mode_strength_follows_the_posture(make_instance):
    """External mode changes the loads only: Γmax at a posture is the arm mode's."""
    posture = {"q1": math.radians(-50), "q4": math.radians(-70)}
    moments = {"shoulder.torque": 12.0, "elbow.torque": 9.0}
    got = {}
    for mode in (ARM, EXTERNAL):
        inst = make_instance(f"mode{mode}")
        inst.initialize(paper_case(2.5, 0.5, strength_mode=1, load_source=mode, **posture, **moments))
        got[mode] = inst.get_many(["shoulder.strength_max", "elbow.strength_max", "shoulder.load", "elbow.load", "tau1"])
    for name in ("shoulder.strength_max", "elbow.strength_max", "tau1"):
        assert got[EXTERNAL][name] == got[ARM][name]
    assert got[ARM]["shoulder.load"] == -got[ARM]["tau1"]
    assert (got[EXTERNAL]["shoulder.load"], got[EXTERNAL]["elbow.load"]) == (12.0, 9.0)


def test_arm_mode_ignores_the_torques(make_instance):
    inst = make_instance()
    inst.initialize(paper_case(2.5, 0, **{"shoulder.torque": 500.0, "elbow.torque": -500.0}))
    assert inst.get("shoulder.load") == pytest.approx(ref.TORQUE[2.5]["shoulder"], abs=2e-3)
    assert inst.get("elbow.load") == pytest.approx(ref.TORQUE[2.5]["elbow"], abs=2e-3)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", ["shoulder.torque", "elbow.torque"])
def test_non_finite_torque_refused_in_external_mode(make_instance, model, name, value):
    inst = make_instance()
    inst.initialize(paper_case(2.5, 0, load_source=EXTERNAL, **{"shoulder.torque": 25.0, "elbow.torque": 8.0}))
    assert inst.step(12.0) == 0
    refused(inst, inst.slave.setReal, [model.vr(name)], [value])
