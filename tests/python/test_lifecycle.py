"""Instances: many create/free cycles, independence of concurrent instances,
reset, and the calling sequence of the FMI 2.0 co-simulation state machine."""

from __future__ import annotations

import ctypes
from ctypes import byref, c_double, c_uint, c_void_p

import pytest
import raw_calls
from armfmu import paper_case, same_bits


def rss_kib() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0  # pragma: no cover


def test_thousand_instantiate_free_cycles(model):
    lib = raw_calls.prototypes(ctypes.CDLL(model.library_path))
    messages = []

    def log(env, name, status, category, message):
        messages.append(status)

    cb = raw_calls.make_callbacks(log)
    from pathlib import Path

    resources = Path(model.unzipdir, "resources").as_uri().encode()
    guid = model.guid.encode()
    vr_tau = (c_uint * 2)(model.vr("tau1"), model.vr("shoulder.strength"))
    out = (c_double * 2)()
    first = None
    rss = []
    for i in range(1000):
        c = lib.fmi2Instantiate(f"arm{i}".encode(), 1, guid, resources, ctypes.cast(byref(cb), c_void_p), 0, 0)
        assert c, f"instantiation {i} failed"
        assert lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0
        assert lib.fmi2EnterInitializationMode(c) == 0
        assert lib.fmi2ExitInitializationMode(c) == 0
        assert lib.fmi2DoStep(c, 0.0, 10.0, 1) == 0
        assert lib.fmi2GetReal(c, vr_tau, 2, out) == 0
        values = (out[0], out[1])
        if first is None:
            first = values
        assert values == first, f"instance {i} differs from instance 0"
        assert lib.fmi2Terminate(c) == 0
        lib.fmi2FreeInstance(c)
        if i in (99, 999):
            rss.append(rss_kib())
    assert not [s for s in messages if s >= 3]
    # no leak worth the name: under 4 MiB over 900 cycles
    assert rss[1] - rss[0] < 4096, f"RSS grew by {rss[1] - rss[0]} KiB over 900 cycles"


PLAN = [(5.0, {}), (10.0, {"resting": True}), (2.5, {"resting": False, "load_mass": 3.5}), (30.0, {}), (12.0, {"resting": True})]


def run_plan(inst):
    """Steps an initialized instance through PLAN; its snapshot after each step."""
    out = []
    for h, inputs in PLAN:
        if inputs:
            inst.set(inputs)
        assert inst.step(h) == 0
        out.append(inst.snapshot())
    return out


def run_alone(make_instance, name, values):
    inst = make_instance(name)
    inst.initialize(values)
    return run_plan(inst)


def test_two_instances_alternately(make_instance):
    va = paper_case(2.5, -2)
    vb = paper_case(3.5, 1, q1=-0.6, thrust=0.0, recovery_mode=2)
    alone_a = run_alone(make_instance, "alone-a", va)
    alone_b = run_alone(make_instance, "alone-b", vb)
    a = make_instance("a")
    b = make_instance("b")
    a.initialize(va)
    b.initialize(vb)
    got_a, got_b = [], []
    for h, inputs in PLAN:
        if inputs:
            a.set(inputs)
        assert a.step(h) == 0
        if inputs:
            b.set(inputs)
        assert b.step(h / 2) == 0
        assert b.step(h / 2) == 0
        got_a.append(a.snapshot())
        got_b.append(b.snapshot())
    for k in range(len(PLAN)):
        assert same_bits(got_a[k], alone_a[k]) == [], k
        # b took two half steps; the exact integration makes it equal to 1e-12, and the
        # alternation must not have leaked anything from a
        for name, value in alone_b[k].items():
            if isinstance(value, float):
                assert got_b[k][name] == pytest.approx(value, rel=1e-12, abs=1e-12), name
            else:
                assert got_b[k][name] == value, name
    assert got_a[0]["shoulder.strength"] != got_b[0]["shoulder.strength"]


def test_two_instances_alternately_bit_identical(make_instance):
    va = paper_case(2.5, -2)
    vb = paper_case(3.5, 1, q1=-0.6)
    alone_a = run_alone(make_instance, "alone-a", va)
    alone_b = run_alone(make_instance, "alone-b", vb)
    a = make_instance("a")
    b = make_instance("b")
    a.initialize(va)
    b.initialize(vb)
    for k, (h, inputs) in enumerate(PLAN):
        for inst, alone in ((b, alone_b), (a, alone_a)):
            if inputs:
                inst.set(inputs)
            assert inst.step(h) == 0
        assert same_bits(a.snapshot(), alone_a[k]) == []
        assert same_bits(b.snapshot(), alone_b[k]) == []


def test_reset_gives_a_fresh_instance(make_instance):
    values = paper_case(2.5, 0)
    fresh = run_alone(make_instance, "fresh", values)
    inst = make_instance("reset")
    inst.initialize(paper_case(3.5, 2, q1=-1.0))
    inst.step(100.0)
    inst.slave.reset()
    inst.initialize(values)
    out = run_plan(inst)
    for k in range(len(PLAN)):
        assert same_bits(out[k], fresh[k]) == [], k


def test_default_start_values_give_a_running_instance(make_instance):
    """With every start value as declared, the FMU initializes and steps."""
    inst = make_instance()
    inst.initialize()
    for _ in range(3):
        assert inst.step(10.0) == 0
    snap = inst.snapshot()
    assert all(v == v for v in snap.values() if isinstance(v, float)), "NaN in an output"


def test_start_time_not_zero(make_instance):
    """A simulation that starts at t0 = 100 s gives the same states as one at 0."""
    a = make_instance("a")
    a.initialize(paper_case(2.5, 0))
    a.step(30.0)
    b = make_instance("b")
    b.initialize(paper_case(2.5, 0), start_time=100.0)
    b.step(30.0)
    for name in ("shoulder.strength", "elbow.strength", "shoulder.U", "elbow.U"):
        assert b.get(name) == pytest.approx(a.get(name), rel=1e-12)


def test_debug_logging_categories(make_instance, model):
    inst = make_instance()
    for cat in model.md.logCategories:
        inst.slave.setDebugLogging(True, [cat.name])
    inst.slave.setDebugLogging(False, [])
    inst.slave.setDebugLogging(True, [])
    inst.initialize(paper_case(2.5, 0))
    assert inst.step(1.0) == 0


def test_unknown_log_category_refused(make_instance):
    inst = make_instance()
    n = len(inst.messages)
    from fmpy.fmi1 import FMICallException

    with pytest.raises(FMICallException) as e:
        inst.slave.setDebugLogging(True, ["noSuchCategory"])
    assert e.value.status == 3
    assert inst.errors_logged(n)



def test_terminated_instance(make_instance):
    """After fmi2Terminate the values can be read, but not stepped."""
    from fmpy.fmi1 import FMICallException

    inst = make_instance()
    inst.initialize(paper_case(2.5, 0))
    assert inst.step(30.0) == 0
    before = inst.snapshot()
    inst.slave.terminate()
    assert same_bits(inst.snapshot(), before) == []
    n = len(inst.messages)
    with pytest.raises(FMICallException) as e:
        inst.slave.doStep(30.0, 1.0)
    assert e.value.status == 3
    assert inst.errors_logged(n)
    assert same_bits(inst.snapshot(), before) == []
