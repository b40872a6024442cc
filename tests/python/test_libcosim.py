"""Another importer: libcosim (through libcosimpy) runs the FMU for the paper's
case and agrees with fmpy. libcosim aborts its process when an FMU call returns
an error, so it runs in a subprocess."""

from __future__ import annotations

import json

import pytest

import reference as ref
from armfmu import paper_case

OBSERVED = ["shoulder.strength", "elbow.strength", "shoulder.U", "elbow.U", "shoulder.load", "elbow.load", "tau1", "tau4"]

SCRIPT = r"""
import json, sys
fmu_path, values_json, observed_json, t_end, step = sys.argv[1:6]
values = json.loads(values_json)
observed = json.loads(observed_json)
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimLogging import log_output_level, CosimLogLevel

log_output_level(CosimLogLevel.ERROR)
ns = 1_000_000_000
execution = CosimExecution.from_step_size(step_size=int(float(step) * ns))
slave = CosimLocalSlave(fmu_path=fmu_path, instance_name="arm")
index = execution.add_local_slave(local_slave=slave)
assert index >= 0, "libcosim could not load the FMU"
variables = {v.name.decode(): (v.reference, CosimVariableType(v.type)) for v in execution.slave_variables(index)}
for name, value in values.items():
    vr, kind = variables[name]
    if kind == CosimVariableType.REAL:
        ok = execution.real_initial_value(index, vr, float(value))
    elif kind == CosimVariableType.INTEGER:
        ok = execution.integer_initial_value(index, vr, int(value))
    elif kind == CosimVariableType.BOOLEAN:
        ok = execution.boolean_initial_value(index, vr, bool(value))
    else:
        raise SystemExit(f"unexpected type for {name}: {kind}")
    assert ok, f"could not set {name}"
observer = CosimObserver.create_last_value()
execution.add_observer(observer=observer)
assert execution.simulate_until(target_time=int(float(t_end) * ns)), "simulation failed"
vrs = [variables[n][0] for n in observed]
print(json.dumps({"values": dict(zip(observed, observer.last_real_values(index, vrs))),
                  "types": {n: variables[n][1].name for n in ("resting", "stop_at_exhaustion")}}))
"""


def fmpy_values(make_instance, values, t_end, step):
    inst = make_instance("fmpy")
    inst.initialize(values)
    inst.advance(t_end, step)
    return {n: inst.get(n) for n in OBSERVED}


@pytest.mark.parametrize("load_mass,z", [(3.5, 0), (2.5, -2)])
def test_libcosim_agrees_with_fmpy(make_instance, run_python, fmu_path, model, load_mass, z):
    # libcosimpy is a requirement (python/requirements.txt): without it this test fails
    import libcosimpy  # noqa: F401
    values = paper_case(load_mass, z)
    # libcosim does not expose FMI 2.0 Enumeration variables: the paper's case
    # uses their declared start values (strength_mode = fixed, recovery_mode = paper)
    cosim_values = dict(values)
    for name in ("strength_mode", "recovery_mode"):
        assert int(model.variables[name].start) == values[name], f"{name}: the paper's case is not the default"
        del cosim_values[name]
    proc = run_python(SCRIPT, str(fmu_path), json.dumps(cosim_values), json.dumps(OBSERVED), "30", "1", timeout=300)
    assert proc.returncode == 0, f"libcosim run failed (returncode {proc.returncode}):\n{proc.stdout[-2000:]}\n{proc.stderr[-4000:]}"
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    got = result["values"]
    expected = fmpy_values(make_instance, values, 30.0, 1.0)
    for name in OBSERVED:
        assert got[name] == pytest.approx(expected[name], rel=1e-9, abs=1e-12), name
    # and both agree with the paper's case
    gmax = ref.strength_max("shoulder", z)
    assert got["shoulder.strength"] == pytest.approx(
        ref.fatigue_strength(gmax, got["shoulder.load"], gmax, 30.0), rel=1e-9
    )
    assert got["shoulder.load"] == pytest.approx(ref.TORQUE[load_mass]["shoulder"], abs=0.002)
