"""Model Exchange: fmpy integrates the FMU's derivatives with its own solvers,
and the result must be co-simulation's (which integrates Eq. 1-3 exactly):

* CVode (relative tolerance 1e-10) over 30 s work / 30 s rest agrees with
  co-simulation at every 30 s within 1e-6 relative;
* fmpy's explicit Euler converges to it with order 1;
* with stop_at_exhaustion the run ends at Table 6's endurance time;
* a posture change in posture mode (Γmax jumps, Γcem = x·Γmax with it) gives
  the same states in both interfaces;
* misuse through ctypes (raw_me_calls.py) is refused and changes nothing.

fmpy 0.3.32's CVode root function re-applies every input signal, discrete ones
included, in continuous-time mode (fmpy/sundials/__init__.py: `g` calls
`input.apply(t)`), which FMI 2.0 forbids. It sets them to the values they have
(the value from before an event, at the event time); the FMU passes such a call
over with fmi2OK (a message in the category logEvents) and refuses any other
value in that mode unless the model says the change moves no state. Once after each
input event fmpy's root function sets the value from before the event, at the
event time: the FMU refuses it (the event-mode value holds) and fmpy reports an
exception ignored in its root function (pytest: PytestUnraisableExceptionWarning,
filtered where expected). The tests run plain `simulate_fmu`.
"""

from __future__ import annotations

import json
import math
import numpy as np
import pytest
from fmpy import simulate_fmu

import raw_me_calls
import reference as ref
from armfmu import paper_case

STATES = ("shoulder.strength", "shoulder.U", "elbow.strength", "elbow.U")
WORK = REST = 30.0


def cosim_states(make_instance, values, plan):
    """Co-simulation: `plan` is a list of (duration, {inputs}); the states at the end of each phase."""
    inst = make_instance("cs")
    inst.initialize(values)
    ends = []
    for duration, inputs in plan:
        inst.set(inputs)
        inst.advance(duration, duration)
        ends.append({s: inst.get(s) for s in STATES})
    return ends


def input_signal(model, values, plan):
    """fmpy's structured input array for every input: `values`, changed
    piecewise-constantly by `plan` (an event at each change)."""
    names = [v.name for v in model.md.modelVariables if v.causality == "input"]
    dtype = [("time", np.double)] + [(n, np.bool_ if model.variables[n].type == "Boolean" else np.double) for n in names]
    def start(n):
        v = model.variables[n]
        return (str(v.start).lower() in ("true", "1")) if v.type == "Boolean" else float(v.start)

    rows, t, now = [], 0.0, {n: values[n] if n in values else start(n) for n in names}
    for duration, inputs in plan:
        now.update(inputs)
        rows.append((t, *[now[n] for n in names]))
        t += duration
        rows.append((t, *[now[n] for n in names]))
    return np.array(rows, dtype=dtype)


def simulate_me(model, values, plan, solver="CVode", **options):
    """fmpy's simulate_fmu in Model Exchange, the inputs as a signal (`values`
    changed by `plan`). fmpy makes the changes of the discrete inputs (q1, q4,
    resting) time events and sets them in event mode; its CVode root function
    also sets them in continuous-time mode, to the value they have, which the
    FMU passes over with fmi2OK (docs/fmu.md)."""
    signal = input_signal(model, values, plan)
    start = {k: v for k, v in values.items() if k not in signal.dtype.names}
    return simulate_fmu(
        model.unzipdir, fmi_type="ModelExchange", solver=solver, start_values=start,
        stop_time=sum(d for d, _ in plan), input=signal, output=list(STATES), model_description=model.md,
        **options,
    )


def at(result, t, before_event=False):
    """The states at time t: after the event there, if there is one (or before it)."""
    i = np.flatnonzero(np.isclose(result["time"], t, rtol=0, atol=1e-9))
    assert i.size, f"no sample at t = {t}"
    return {s: float(result[s][i[0] if before_event else i[-1]]) for s in STATES}


WORK_REST = [(WORK, {"resting": False}), (REST, {"resting": True})] * 2

# fmpy's CVode root function sets the pre-event value of a discrete input once
# after each input event; the FMU refuses it (see the module docstring)
stale_inputs_refused = pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")


@stale_inputs_refused
def test_cvode_agrees_with_cosimulation_over_work_and_rest(make_instance, model):
    values = paper_case(3.5, 0)
    expected = cosim_states(make_instance, values, WORK_REST)
    result = simulate_me(model, values, WORK_REST, relative_tolerance=1e-10, output_interval=1.0)
    for k, cs in enumerate(expected):
        me = at(result, 30.0 * (k + 1))
        for s in STATES:
            assert me[s] == pytest.approx(cs[s], rel=1e-6), f"{s} at {30 * (k + 1)} s"
    # and co-simulation is the closed form (Eq. 2, Eq. 4)
    gmax = ref.strength_max("shoulder", 0)
    g30 = ref.fatigue_strength(gmax, ref.TORQUE[3.5]["shoulder"], gmax, 30.0)
    assert expected[0]["shoulder.strength"] == pytest.approx(g30, rel=1e-4)


def test_euler_converges_with_order_one(make_instance, model):
    values = paper_case(3.5, 0)
    plan = WORK_REST[:2]
    exact = cosim_states(make_instance, values, plan)[-1]
    errors, runs = [], []
    for h in (0.5, 0.25, 0.125):
        result = simulate_me(model, values, plan, solver="Euler", step_size=h, output_interval=h * 4)
        runs.append(at(result, 60.0))
        errors.append(max(abs(runs[-1][s] / exact[s] - 1.0) for s in STATES))
    for coarse, fine in zip(errors, errors[1:]):
        assert math.log2(coarse / fine) == pytest.approx(1.0, abs=0.1), errors
    # Richardson: 2 v(h/2) - v(h) removes the first-order term
    for s in STATES:
        extrapolated = 2 * runs[2][s] - runs[1][s]
        assert abs(extrapolated / exact[s] - 1.0) < errors[-1] / 10, s


def test_stop_at_exhaustion_ends_at_table6_endurance(model):
    values = paper_case(3.5, 0, stop_at_exhaustion=True)
    result = simulate_fmu(
        model.unzipdir, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10, start_values=values,
        stop_time=300.0, output_interval=1.0, output=list(STATES), model_description=model.md,
    )
    t_end = float(result["time"][-1])
    assert t_end == pytest.approx(ref.ENDURANCE[(3.5, "shoulder")][2], rel=5e-4)
    # the event indicator's zero: Γcem = Γ (Table 5's load)
    assert float(result["shoulder.strength"][-1]) == pytest.approx(ref.TORQUE[3.5]["shoulder"], abs=0.002)


@stale_inputs_refused
def test_posture_change_agrees_with_cosimulation(make_instance, model):
    """Posture mode: Γmax follows q1 and q4. Co-simulation carries x = Γcem/Γmax
    across the change; Model Exchange must jump Γcem the same way."""
    values = paper_case(3.5, 0, strength_mode=1)
    a, b = ref.Q_DRILL, {"q1": math.radians(-50.0), "q4": math.radians(-70.0)}
    plan = [(40.0, {**a, "resting": False}), (30.0, {**b, "resting": False}), (30.0, {**b, "resting": True})]
    expected = cosim_states(make_instance, values, plan)
    result = simulate_me(model, values, plan, relative_tolerance=1e-10, output_interval=1.0)
    for t, cs in zip((40.0, 70.0, 100.0), expected):
        me = at(result, t, before_event=True)  # co-simulation: the end of the phase
        for s in STATES:
            assert me[s] == pytest.approx(cs[s], rel=1e-6), f"{s} at {t} s"
    # the jump at 40 s: Γcem after the event is co-simulation's at the start of phase 2
    inst = make_instance("cs-jump")
    inst.initialize(values)
    inst.advance(40.0, 40.0)
    inst.set(plan[1][1])
    after = at(result, 40.0)
    assert after["shoulder.strength"] == pytest.approx(inst.get("shoulder.strength"), rel=1e-6)
    assert abs(after["shoulder.strength"] / expected[0]["shoulder.strength"] - 1.0) > 0.01, "Γmax moved with the posture"


def test_validate_and_declarations(model):
    md = model.md
    assert md.modelExchange is not None and md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
    assert md.numberOfEventIndicators == 2
    assert [u.variable.derivative.name for u in md.derivatives] == list(STATES)
    for u in md.derivatives:
        assert u.dependencies, u.variable.name
        names = {v.name for v in u.dependencies}
        joint = u.variable.name[4:].split(".")[0]
        assert f"{joint}.strength" in names and f"{joint}.U" not in names
    for name in ("q1", "q4", "resting"):
        assert model.variables[name].variability == "discrete"


_RAW: dict = {}


@pytest.fixture
def raw_results(fmu_path, run_python):
    """All of raw_me_calls.py's cases, run once in a process of their own."""
    if not _RAW:
        script = "import sys, json, raw_me_calls; print(json.dumps(raw_me_calls.main(sys.argv[1])))"
        proc = run_python(script, str(fmu_path), timeout=300)
        assert proc.returncode == 0, f"process died (returncode {proc.returncode}): {proc.stderr[-3000:]}"
        _RAW.update({r["case"]: r for r in json.loads(proc.stdout.strip().splitlines()[-1])})
    return _RAW


@pytest.mark.parametrize("case", raw_me_calls.CASES)
def test_raw_model_exchange_call(raw_results, case):
    r = raw_results[case]
    assert r["status"] == r["expected"], r
    if r["expected"] != 0:
        assert r["logged"], r
        assert r["unchanged"], r
