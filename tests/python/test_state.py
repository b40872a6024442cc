"""FMU state: get/set in the same process and serialize/deserialize into a
fresh process give bit-identical continuations."""

from __future__ import annotations

import json

import pytest

from armfmu import paper_case, same_bits

PLAN_BEFORE = [(5.0, {}), (10.0, {"resting": True}), (2.5, {"resting": False, "load_mass": 3.5})]
PLAN_AFTER = [(7.5, {}), (20.0, {"resting": True}), (3.0, {"resting": False, "q1": -0.7, "thrust": 10.0}), (40.0, {})]


def run_plan(inst, plan):
    out = []
    for h, inputs in plan:
        if inputs:
            inst.set(inputs)
        status = inst.step(h)
        assert status == 0
        out.append(inst.snapshot())
    return out


def start(make_instance, name="arm"):
    inst = make_instance(name)
    inst.initialize(paper_case(2.5, -1))
    return inst


def assert_identical(a, b):
    assert len(a) == len(b)
    for k, (x, y) in enumerate(zip(a, b)):
        diff = same_bits(x, y)
        assert diff == [], f"step {k}: differ in {diff}"


def test_get_set_state_same_process(make_instance):
    ref_inst = start(make_instance, "reference")
    run_plan(ref_inst, PLAN_BEFORE)
    expected = run_plan(ref_inst, PLAN_AFTER)

    inst = start(make_instance, "restored")
    run_plan(inst, PLAN_BEFORE)
    at_save = inst.snapshot()
    t_save = inst.time
    state = inst.slave.getFMUstate()
    # wander off: different inputs, parameters are fixed so only inputs
    run_plan(inst, [(100.0, {"load_mass": 7.0}), (3.0, {"resting": True})])
    inst.slave.setFMUstate(state)
    inst.time = t_save
    assert same_bits(inst.snapshot(), at_save) == []
    got = run_plan(inst, PLAN_AFTER)
    assert_identical(got, expected)
    # the state can be restored more than once
    inst.slave.setFMUstate(state)
    inst.time = t_save
    assert_identical(run_plan(inst, PLAN_AFTER), expected)
    inst.slave.freeFMUstate(state)


def test_state_into_another_instance(make_instance):
    a = start(make_instance, "a")
    run_plan(a, PLAN_BEFORE)
    state = a.slave.getFMUstate()
    data = a.slave.serializeFMUstate(state)
    a.slave.freeFMUstate(state)
    expected = run_plan(a, PLAN_AFTER)

    b = make_instance("b")
    b.initialize(paper_case(3.5, 2))  # different start; the state overrides all
    s = b.slave.deSerializeFMUstate(data)
    b.slave.setFMUstate(s)
    b.slave.freeFMUstate(s)
    b.time = sum(h for h, _ in PLAN_BEFORE)
    assert_identical(run_plan(b, PLAN_AFTER), expected)


def test_serialized_state_is_stable(make_instance):
    a = start(make_instance, "a")
    run_plan(a, PLAN_BEFORE)
    s1 = a.slave.getFMUstate()
    d1 = a.slave.serializeFMUstate(s1)
    s2 = a.slave.getFMUstate()
    d2 = a.slave.serializeFMUstate(s2)
    assert d1 == d2
    # round trip through deserialization serializes to the same bytes
    s3 = a.slave.deSerializeFMUstate(d1)
    assert a.slave.serializeFMUstate(s3) == d1
    for s in (s1, s2, s3):
        a.slave.freeFMUstate(s)


CHILD = r"""
import json, sys
from armfmu import Model, paper_case
state_file, fmu_path, t_save, out_file = sys.argv[1:5]
plan = json.loads(sys.argv[5])
model = Model(fmu_path)
inst = model.instance("child")
inst.initialize(paper_case(2.5, -1))
with open(state_file, "rb") as f:
    data = f.read()
s = inst.slave.deSerializeFMUstate(data)
inst.slave.setFMUstate(s)
inst.slave.freeFMUstate(s)
inst.time = float(t_save)
out = [{k: (v.hex() if isinstance(v, float) else v) for k, v in inst.snapshot().items()}]
for h, inputs in plan:
    if inputs:
        inst.set(inputs)
    inst.slave.doStep(inst.time, h)
    inst.time += h
    out.append({k: (v.hex() if isinstance(v, float) else v) for k, v in inst.snapshot().items()})
inst.free()
with open(out_file, "w") as f:
    json.dump(out, f)
"""


def test_serialized_state_in_a_fresh_process(make_instance, fmu_path, tmp_path, run_python):
    inst = start(make_instance, "parent")
    run_plan(inst, PLAN_BEFORE)
    t_save = inst.time
    at_save = inst.snapshot()
    state = inst.slave.getFMUstate()
    data = inst.slave.serializeFMUstate(state)
    inst.slave.freeFMUstate(state)
    expected = [at_save] + run_plan(inst, PLAN_AFTER)

    state_file = tmp_path / "state.bin"
    state_file.write_bytes(data)
    out_file = tmp_path / "out.json"
    proc = run_python(CHILD, str(state_file), str(fmu_path), repr(t_save), str(out_file), json.dumps(PLAN_AFTER))
    assert proc.returncode == 0, proc.stderr
    got = json.loads(out_file.read_text())
    got = [{k: (float.fromhex(v) if isinstance(v, str) else v) for k, v in snap.items()} for snap in got]
    # integers/booleans come back as JSON ints/bools; floats bit for bit
    assert_identical(got, expected)


def test_redo_a_discarded_step(make_instance):
    """FMI 2.0: after fmi2Discard the importer may restore the state saved before
    the step and retry with a shorter step."""
    import reference as ref

    inst = make_instance()
    inst.initialize(paper_case(3.5, 0, stop_at_exhaustion=True))
    assert inst.step(170.0) == 0
    state = inst.slave.getFMUstate()
    at_170 = inst.snapshot()
    assert inst.step(10.0) == 2
    t_exhausted = inst.last_successful_time()
    assert t_exhausted == pytest.approx(ref.ENDURANCE[(3.5, "shoulder")][2], rel=5e-4)
    inst.slave.setFMUstate(state)
    inst.time = 170.0
    assert same_bits(inst.snapshot(), at_170) == []
    assert inst.step(t_exhausted - 170.0 - 0.5) == 0
    assert inst.get("shoulder.exhausted") is False
    inst.slave.freeFMUstate(state)
