"""Work-rest cycles (paper Sec. 5.1.2, Figs. 10-11: 3.5 kg, 30 s drilling and
30 s or 60 s rest): the states do not depend on the communication step size,
and follow the closed forms of Eqs. (2) and (4) phase by phase."""

from __future__ import annotations

import math

import pytest

import reference as ref
from armfmu import paper_case

STATES = ("shoulder.strength", "elbow.strength", "shoulder.U", "elbow.U")
WORK = 30.0


def run_cycles(make_instance, z, rest, n_cycles, h, recovery_mode=1):
    """States at the end of every phase, stepping with communication step h."""
    inst = make_instance(f"h{h}")
    inst.initialize(paper_case(3.5, z, recovery_mode=recovery_mode))
    ends = []
    loads = {j: inst.get(f"{j}.load") for j in ref.JOINTS}
    for _ in range(n_cycles):
        inst.set({"resting": False})
        inst.advance(WORK, h)
        ends.append({s: inst.get(s) for s in STATES})
        inst.set({"resting": True})
        inst.advance(rest, h)
        ends.append({s: inst.get(s) for s in STATES})
    return ends, loads


def assert_close_states(a, b, rel=1e-9):
    assert len(a) == len(b)
    for k, (x, y) in enumerate(zip(a, b)):
        for s in STATES:
            assert x[s] == pytest.approx(y[s], rel=rel, abs=1e-12), f"phase end {k}: {s}"


@pytest.mark.parametrize("z", [0, -2])
@pytest.mark.parametrize("rest", [30.0, 60.0])
def test_step_size_independence(make_instance, z, rest):
    coarse, _ = run_cycles(make_instance, z, rest, 10, 30.0)
    medium, _ = run_cycles(make_instance, z, rest, 10, 1.0)
    assert_close_states(medium, coarse)
    fine, _ = run_cycles(make_instance, z, rest, 4, 0.01)
    assert_close_states(fine, coarse[: len(fine)])


@pytest.mark.parametrize("z", [0, -2])
@pytest.mark.parametrize("rest", [30.0, 60.0])
def test_cycles_follow_closed_forms(make_instance, z, rest):
    ends, loads = run_cycles(make_instance, z, rest, 10, 30.0)
    for joint in ref.JOINTS:
        gmax = ref.strength_max(joint, z)
        load = loads[joint]
        assert load == pytest.approx(ref.TORQUE[3.5][joint], abs=0.002)
        g = gmax
        u = 0.0
        for c in range(10):
            u = ref.fatigue_index_u(u, g, load, gmax, WORK)
            g = ref.fatigue_strength(g, load, gmax, WORK)
            assert ends[2 * c][f"{joint}.strength"] == pytest.approx(g, rel=1e-9)
            assert ends[2 * c][f"{joint}.U"] == pytest.approx(u, rel=1e-9)
            g = ref.recovery_strength(g, gmax, rest)
            assert ends[2 * c + 1][f"{joint}.strength"] == pytest.approx(g, rel=1e-9)


def test_longer_rest_recovers_more(make_instance):
    """Fig. 10 vs Fig. 11: cumulative fatigue with 30 s rests, less with 60 s."""
    short, _ = run_cycles(make_instance, 0, 30.0, 10, 30.0)
    long, _ = run_cycles(make_instance, 0, 60.0, 10, 30.0)
    s = [e["shoulder.strength"] for e in short[1::2]]
    l_ = [e["shoulder.strength"] for e in long[1::2]]
    assert all(b < a for a, b in zip(s, s[1:])), "strength after each 30 s rest keeps falling"
    assert all(x < y for x, y in zip(s, l_))
    # the fixed point of a work-rest cycle: g* = g* e^{-a W} recovered over the rest
    gmax = ref.strength_max("shoulder", 0)
    a = ref.K * ref.TORQUE[3.5]["shoulder"] / gmax
    for rest, series in ((30.0, s), (60.0, l_)):
        e = math.exp(-ref.R * rest)
        g_star = gmax * (1 - e) / (1 - math.exp(-a * 30.0) * e)
        assert series[-1] > g_star * (1 - 1e-3)
        assert abs(series[-1] - g_star) < abs(series[0] - g_star)


@pytest.mark.parametrize("z", [0, -2])
def test_simultaneous_recovery_mode(make_instance, z):
    """recovery_mode = 2: fatigue (Eq. 2) and recovery (Eq. 3) act together while
    working, dΓcem/dt = -k Γcem Γ/Γmax + R (Γmax - Γcem); rest is Eq. 3 alone."""
    ends, loads = run_cycles(make_instance, z, 30.0, 3, 30.0, recovery_mode=2)
    fine, _ = run_cycles(make_instance, z, 30.0, 3, 0.5, recovery_mode=2)
    assert_close_states(fine, ends)
    for joint in ref.JOINTS:
        gmax = ref.strength_max(joint, z)
        g = gmax
        for c in range(3):
            g = ref.simultaneous_strength(g, loads[joint], gmax, WORK)
            assert ends[2 * c][f"{joint}.strength"] == pytest.approx(g, rel=1e-9)
            g = ref.recovery_strength(g, gmax, 30.0)
            assert ends[2 * c + 1][f"{joint}.strength"] == pytest.approx(g, rel=1e-9)


@pytest.mark.parametrize("load_mass,expect_exhaustion", [(3.5, False), (6.0, True)])
def test_simultaneous_endurance(make_instance, model, load_mass, expect_exhaustion):
    """Simultaneous mode: Γcem tends to Γmax R/(kf + R); the joint gives out only if
    that is below Γ, after ln((1 − a)/(f − a)) / (kf + R), a = R/(kf + R)."""
    inst = make_instance()
    inst.initialize(paper_case(load_mass, -2, recovery_mode=2))
    gmax = ref.strength_max("shoulder", -2)
    f = inst.get("shoulder.load") / gmax
    a = ref.R / (ref.K * f + ref.R)
    assert f < 1.0
    assert (f > a) == expect_exhaustion
    endurance = inst.get("shoulder.endurance")
    if expect_exhaustion:
        expected = math.log((1 - a) / (f - a)) / (ref.K * f + ref.R)
        assert endurance == pytest.approx(expected, rel=1e-9)
        inst.step(expected * (1 - 1e-6))
        assert inst.get("shoulder.exhausted") is False
        inst.step(expected * 2e-6)
        assert inst.get("shoulder.exhausted") is True
    else:
        cap = model.variables.get("endurance_cap")
        assert endurance == (float(cap.start) if cap is not None else endurance) and endurance >= 1e4
        inst.step(3600.0)
        assert inst.get("shoulder.strength") == pytest.approx(a * gmax, rel=1e-9)
        assert inst.get("shoulder.exhausted") is False
