"""Every bad call is refused with fmi2Error, logs an error message, and leaves
every variable as it was."""

from __future__ import annotations

import json
import math

import pytest
from fmpy.fmi1 import FMICallException

import raw_calls
from armfmu import declared_variables, paper_case, same_bits
from reference import ALIASES, GROUP_PARAMETERS, GROUPS

fmi2Error = 3
NAN, INF = math.nan, math.inf

REAL_INPUTS = sorted(
    {"q1", "q4", "qd2", "qdd5", "load_mass", "thrust", "force_x", "force_y", "force_z", "shoulder.torque", "elbow.torque"}
    | {v.name for v in declared_variables() if v.causality == "input" and v.type == "Real"}
)


def status_of(call, *args):
    try:
        call(*args)
    except FMICallException as e:
        return e.status
    return 0


@pytest.fixture
def stepping(make_instance):
    """An instance of the paper's case, 5 s into the simulation."""
    inst = make_instance()
    inst.initialize(paper_case(2.5, 0))
    assert inst.step(5.0) == 0
    return inst


def refused(inst, call, *args):
    """Run a bad call; assert fmi2Error, an error logged, and nothing changed."""
    before = inst.snapshot()
    n = len(inst.messages)
    status = status_of(call, *args)
    assert status == fmi2Error, f"expected fmi2Error (3), got {status}"
    assert inst.errors_logged(n), f"no error message logged; messages: {inst.messages[n:]}"
    after = inst.snapshot()
    assert same_bits(before, after) == [], "values changed by a refused call"


# --------------------------------------------------------------------------
# setting values
# --------------------------------------------------------------------------

def test_set_fixed_parameter_after_initialization(stepping, model):
    v = model.variables["body_mass"]
    assert v.variability == "fixed"
    refused(stepping, stepping.slave.setReal, [v.valueReference], [80.0])


# docs/fmu.md: every parameter is fixed but stop_at_exhaustion (tunable)
TUNABLE = {"stop_at_exhaustion"}


def test_only_stop_at_exhaustion_is_tunable(model):
    params = {v.name: v for v in model.md.modelVariables if v.causality == "parameter"}
    assert {n for n, v in params.items() if v.variability == "tunable"} == TUNABLE
    assert {v.variability for n, v in params.items() if n not in TUNABLE} == {"fixed"}
    assert params["stop_at_exhaustion"].type == "Boolean"


@pytest.mark.parametrize(
    "name", ["body_height", "gravity", "tool_offset", "shoulder_flexion.strength_z", "elbow_flexion.strength_z",
             "shoulder_flexion.strength_mean", "forearm_supination.strength_z", "shoulder_abduction.strength_sd",
             "elbow_extension.fatigue_rate",
             # the earlier names: aliases of the flexion groups' parameters, refused the same
             "shoulder.strength_z", "elbow.strength_z", "shoulder.strength_mean"]
)
def test_set_other_fixed_parameters_after_initialization(stepping, model, name):
    v = model.variables[name]
    assert v.variability == "fixed", name
    start = float(model.variables[ALIASES.get(name, name)].start)  # an alias has no start of its own
    refused(stepping, stepping.slave.setReal, [v.valueReference], [start * 1.1 + 0.1])


@pytest.mark.parametrize("name", ["strength_mode", "recovery_mode", "load_source"])
def test_set_fixed_enumeration_after_initialization(stepping, model, name):
    v = model.variables[name]
    assert v.variability == "fixed", name
    current = stepping.get(name)
    refused(stepping, stepping.slave.setInteger, [v.valueReference], [2 if current == 1 else 1])


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", REAL_INPUTS)
def test_non_finite_input(stepping, model, name, value):
    refused(stepping, stepping.slave.setReal, [model.vr(name)], [value])


def test_non_finite_input_in_a_batch_changes_nothing(stepping, model):
    """A batch with one bad value is refused whole."""
    refused(stepping, stepping.slave.setReal, [model.vr("q1"), model.vr("load_mass"), model.vr("q4")], [0.1, 3.0, NAN])


def test_negative_load_mass(stepping, model):
    refused(stepping, stepping.slave.setReal, [model.vr("load_mass")], [-1.0])


def test_the_tunable_parameter_is_set_while_stepping(make_instance, model):
    """stop_at_exhaustion, set after initialization (where only tunable parameters and
    inputs may be set), is accepted with fmi2OK and no message, reads back, and takes
    effect at the next step: the 3.5 kg, -2 SD worker's shoulder gives out at
    Table 6's 37.623 s (ET = -ln f / (k f), Eq. 2) and the step ends there with
    fmi2Discard; switched off again, a step runs through the exhaustion."""
    vr = model.vr("stop_at_exhaustion")
    for on, expect in ((True, 2), (False, 0)):
        inst = make_instance()
        inst.initialize(paper_case(3.5, -2, stop_at_exhaustion=not on))
        assert inst.step(10.0) == 0
        n = len(inst.messages)
        assert status_of(inst.slave.setBoolean, [vr], [on]) == 0
        assert inst.messages[n:] == [] and inst.get("stop_at_exhaustion") is on
        assert inst.step(50.0) == expect
        if on:
            assert inst.last_successful_time() == pytest.approx(37.623, rel=5e-4)
        else:
            assert inst.get("shoulder.exhausted") is True


def test_the_tunable_parameter_in_model_exchange(make_instance, model):
    """Model Exchange (docs/fmu.md): a tunable parameter may be set in event mode
    (fmi2OK, no message), not in continuous-time mode, where only continuous inputs
    may change: there fmi2Error, an error logged, and the value stays."""
    inst = make_instance("me", model_exchange=True)
    inst.initialize(paper_case(3.5, 0))  # exitInitializationMode: event mode
    vr = model.vr("stop_at_exhaustion")
    n = len(inst.messages)
    assert status_of(inst.slave.setBoolean, [vr], [True]) == 0
    assert inst.messages[n:] == [] and inst.get("stop_at_exhaustion") is True
    inst.slave.enterContinuousTimeMode()
    refused(inst, inst.slave.setBoolean, [vr], [False])
    assert inst.get("stop_at_exhaustion") is True


def real_parameters(model):
    return [v.name for v in model.md.modelVariables if v.causality == "parameter" and v.type == "Real"]


CONTRACT_PARAMETERS = ["body_mass", "body_height", "gravity", "tool_offset"] + [
    f"{g}.{p}" for g in GROUPS for p in GROUP_PARAMETERS
]
# every Real parameter the model declares (the contract's at least)
PARAMETERS = sorted(
    set(CONTRACT_PARAMETERS)
    | {v.name for v in declared_variables() if v.causality == "parameter" and v.type == "Real"}
)


@pytest.mark.parametrize("value", [NAN, INF, -INF], ids=["nan", "inf", "-inf"])
@pytest.mark.parametrize("name", PARAMETERS)
def test_non_finite_parameter_in_initialization_mode(make_instance, model, name, value):
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    inst.set(paper_case(2.5, 0))
    inst.slave.enterInitializationMode()
    refused(inst, inst.slave.setReal, [model.vr(name)], [value])
    # the instance is still usable
    inst.slave.exitInitializationMode()
    assert inst.step(1.0) == 0


def test_every_real_parameter_is_covered(model):
    assert set(real_parameters(model)) >= set(CONTRACT_PARAMETERS)
    assert set(real_parameters(model)) <= set(PARAMETERS), "modelDescription.xml in the FMU differs from the repository's"


@pytest.mark.parametrize("name,value", [("body_mass", -70.0), ("body_mass", 0.0), ("body_height", -1.7), ("body_height", 0.0)])
def test_non_positive_body_at_initialization(make_instance, model, name, value):
    """Refused when set in initialization mode, or at the latest by exitInitializationMode."""
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    inst.set(paper_case(2.5, 0))
    inst.slave.enterInitializationMode()
    before = inst.snapshot()
    n = len(inst.messages)
    status = status_of(inst.slave.setReal, [model.vr(name)], [value])
    if status == fmi2Error:
        assert inst.errors_logged(n)
        assert same_bits(before, inst.snapshot()) == []
    else:
        assert status == 0
        status = status_of(inst.slave.exitInitializationMode)
        assert status == fmi2Error, f"exitInitializationMode accepted {name} = {value}"
        assert inst.errors_logged(n)


def test_negative_body_mass_before_initialization(make_instance, model):
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    inst.set(paper_case(2.5, 0))
    n = len(inst.messages)
    status = status_of(inst.slave.setReal, [model.vr("body_mass")], [-70.0])
    if status == 0:
        status = status_of(inst.slave.enterInitializationMode)
        if status == 0:
            status = status_of(inst.slave.exitInitializationMode)
    assert status == fmi2Error
    assert inst.errors_logged(n)


@pytest.mark.parametrize(
    "name,value",
    [(name, value) for name in ("strength_mode", "recovery_mode", "load_source") for value in (0, 3)],
)
def test_enumeration_out_of_range(make_instance, model, name, value):
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    inst.set(paper_case(2.5, 0))
    inst.slave.enterInitializationMode()
    refused(inst, inst.slave.setInteger, [model.vr(name)], [value])


def test_set_output(stepping, model):
    refused(stepping, stepping.slave.setReal, [model.vr("tau1")], [1.0])


def test_set_state_output(stepping, model):
    refused(stepping, stepping.slave.setReal, [model.vr("shoulder.strength")], [1.0])


def test_set_boolean_output(stepping, model):
    refused(stepping, stepping.slave.setBoolean, [model.vr("shoulder.exhausted")], [True])


def unknown_vr(model):
    return max(v.valueReference for v in model.md.modelVariables) + 1000


def test_get_unknown_real(stepping, model):
    refused(stepping, stepping.slave.getReal, [unknown_vr(model)])


def test_set_unknown_real(stepping, model):
    refused(stepping, stepping.slave.setReal, [model.vr("q1"), unknown_vr(model)], [0.2, 1.0])


def test_get_unknown_integer(stepping, model):
    refused(stepping, stepping.slave.getInteger, [unknown_vr(model)])


def test_set_unknown_integer(stepping, model):
    refused(stepping, stepping.slave.setInteger, [unknown_vr(model)], [1])


def test_get_unknown_boolean(stepping, model):
    refused(stepping, stepping.slave.getBoolean, [unknown_vr(model)])


def test_set_unknown_boolean(stepping, model):
    refused(stepping, stepping.slave.setBoolean, [model.vr("resting"), unknown_vr(model)], [True, True])


def test_real_vr_as_boolean(stepping, model):
    """A Real's value reference is not a Boolean (unless a Boolean shares the number)."""
    bool_vrs = {v.valueReference for v in model.md.modelVariables if v.type == "Boolean"}
    real = next(v for v in model.md.modelVariables if v.type == "Real" and v.valueReference not in bool_vrs)
    refused(stepping, stepping.slave.getBoolean, [real.valueReference])


# --------------------------------------------------------------------------
# stepping
# --------------------------------------------------------------------------

@pytest.mark.parametrize("h", [0.0, -1.0, NAN, INF, -INF], ids=["zero", "negative", "nan", "inf", "-inf"])
def test_bad_step_size(stepping, h):
    refused(stepping, stepping.slave.doStep, stepping.time, h)
    # the instance's time did not move: the next step from it is accepted
    assert stepping.step(1.0) == 0


@pytest.mark.parametrize("offset", [1.0, -1.0, -5.0, 1e-3, NAN], ids=["later", "earlier", "start", "slightly-later", "nan"])
def test_step_from_the_wrong_time(stepping, offset):
    refused(stepping, stepping.slave.doStep, stepping.time + offset, 1.0)
    assert stepping.step(1.0) == 0


def test_step_before_initialization(make_instance):
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    n = len(inst.messages)
    assert status_of(inst.slave.doStep, 0.0, 1.0) == fmi2Error
    assert inst.errors_logged(n)


def test_step_in_initialization_mode(make_instance):
    inst = make_instance()
    inst.slave.setupExperiment(startTime=0.0)
    inst.slave.enterInitializationMode()
    refused(inst, inst.slave.doStep, 0.0, 1.0)


def test_enter_initialization_twice(stepping):
    refused(stepping, stepping.slave.enterInitializationMode)


def test_step_after_exhaustion_stop(make_instance):
    """After the discard at exhaustion, stepping on is refused (discard or error) and
    the exhausted state stays as it was."""
    inst = make_instance()
    inst.initialize(paper_case(3.5, -2, stop_at_exhaustion=True))
    status = 0
    while status == 0 and inst.time < 1000:
        status = inst.step(5.0)
    assert status == 2
    t = inst.slave.getRealStatus(2)
    before = inst.snapshot()
    again = status_of(inst.slave.doStep, t, 1.0)
    assert again in (2, 3)
    assert same_bits(before, inst.snapshot()) == []


# --------------------------------------------------------------------------
# raw C calls (NULL pointers, NULL instance, instantiation), each in its own process
# --------------------------------------------------------------------------

def run_case(run_python, fmu_path, name):
    script = "import sys, raw_calls; raw_calls.main(sys.argv)"
    proc = run_python(script, name, str(fmu_path), timeout=120)
    assert proc.returncode == 0, f"process died (returncode {proc.returncode}): {proc.stderr[-2000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("name", sorted(raw_calls.CASES))
def test_raw_call_refused(run_python, fmu_path, name):
    r = run_case(run_python, fmu_path, name)
    assert r["status"] == fmi2Error, r
    assert r["logged_error"], r
    assert r["unchanged"], r


@pytest.mark.parametrize("name", sorted(raw_calls.INSTANTIATE_CASES))
def test_bad_instantiate_returns_null(run_python, fmu_path, name):
    r = run_case(run_python, fmu_path, name)
    if name == "instantiate_null_callbacks":
        # no callbacks at all: the wrapper (fmi/src/ffi) takes a NULL functions
        # pointer as "no logger" (the memory callbacks are never called), so the
        # instance is made and works, silently
        assert r["instance_null"] is False and r["works"] is True, r
        return
    assert r["instance_null"] is True, r
    assert r["logged_error"], r


@pytest.mark.parametrize("function", sorted(raw_calls.NULL_INSTANCE_ARGS) + ["fmi2FreeInstance"])
def test_null_instance(run_python, fmu_path, function):
    r = run_case(run_python, fmu_path, "null_instance:" + function)
    if function != "fmi2FreeInstance":
        assert r["status"] == fmi2Error, r
