"""The fmi layer's FMI 3.0 functions, through fmpy, on its example model `decay`
(x' = -a*x + u, y = k*x; fmi/examples/decay/). One library carries both the
fmi2* and the fmi3* symbols; it is packed into an FMI 2.0 and an FMI 3.0 FMU.

Checked: fmpy validates the FMI 3.0 FMU; co-simulation gives the FMI 2.0 FMU's
outputs bit for bit, and the closed form y(t) = exp(-a t) (u = 0, exact method);
Model Exchange under CVode matches the closed form; a step the model ends
early (x above x_max) ends the FMI 3.0 run at the FMI 2.0 run's
lastSuccessfulTime, with earlyReturn; refused calls give fmi3Error with the
reason logged through fmi3LogMessageCallback; FMU states round trip.

`make decay` builds the library and the description writer (make test does).
"""

from __future__ import annotations

import math
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
LIB = REPO / "target" / "release" / "examples" / "libdecay.so"
XML = REPO / "target" / "release" / "examples" / "decay_xml"


def _pack(tmp: Path, version: int) -> Path:
    if not LIB.is_file() or not XML.is_file():
        pytest.fail(f"{LIB} or {XML} missing: `make decay` builds them (make test does)", pytrace=False)
    xml = subprocess.run([str(XML), str(version)], check=True, capture_output=True, text=True).stdout
    fmu = tmp / f"Decay{version}.fmu"
    platform = "linux64" if version == 2 else "x86_64-linux"
    with zipfile.ZipFile(fmu, "w") as z:
        z.writestr("modelDescription.xml", xml)
        z.write(LIB, f"binaries/{platform}/decay.so")
    return fmu


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("decay")
    return _pack(tmp, 2), _pack(tmp, 3)


def test_fmpy_validates_the_fmi3_description(fmus):
    from fmpy import read_model_description
    from fmpy.validation import validate_fmu

    assert validate_fmu(str(fmus[1])) == []
    md = read_model_description(str(fmus[1]))
    assert md.fmiVersion == "3.0"
    assert md.numberOfEventIndicators == 2
    assert [d.variable.name for d in md.derivatives] == ["der(x)"]
    names2 = [v.name for v in read_model_description(str(fmus[0])).modelVariables]
    names3 = [v.name for v in md.modelVariables]
    # the same variables, plus the two event indicators FMI 3.0 declares as variables
    assert names3 == names2 + ["eventIndicator_1", "eventIndicator_2"]
    types = {v.name: v.type for v in md.modelVariables}
    assert (types["x"], types["steps"], types["method"], types["enable"]) == ("Float64", "Int32", "Enumeration", "Boolean")


def _simulate(fmu, **kw):
    import fmpy

    return fmpy.simulate_fmu(str(fmu), stop_time=2.0, output_interval=0.1, output=["y", "steps", "small"], **kw)


def test_co_simulation_equals_fmi2_bit_for_bit(fmus):
    start = {"a": 2.0, "k": 3.0}
    r2, r3 = _simulate(fmus[0], start_values=start), _simulate(fmus[1], start_values=start)
    for name in ["time", "y", "steps", "small"]:
        assert r3[name].tobytes() == r2[name].tobytes(), name
    # y = k exp(-a t), the exact method with u = 0
    assert np.allclose(r3["y"], 3.0 * np.exp(-2.0 * r3["time"]), rtol=1e-14, atol=0)


def test_model_exchange_matches_the_closed_form(fmus):
    import fmpy

    logged = []
    res = fmpy.simulate_fmu(str(fmus[1]), fmi_type="ModelExchange", stop_time=1.0, output_interval=0.1,
                            relative_tolerance=1e-10, start_values={"a": 2.0}, output=["y"],
                            debug_logging=True, logger=lambda *args: logged.append(args))
    assert abs(res["y"][-1] - math.exp(-2.0)) < 1e-8
    assert all(a[1] <= 0 for a in logged if len(a) > 1 and isinstance(a[1], int)), logged


def test_a_step_the_model_ends_stops_the_run_where_fmi2_stops(fmus):
    # u = 30 drives x above x_max = 10: the step that would cross it ends at its start
    start = {"u": 30.0}
    r2 = _simulate(fmus[0], start_values=start)
    r3 = _simulate(fmus[1], start_values=start, early_return_allowed=True)
    assert r3["time"][-1] == r2["time"][-1] < 2.0
    assert r3["y"].tobytes() == r2["y"].tobytes()


def test_refusals_and_fmu_state_through_fmi3_calls(fmus):
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(str(fmus[1]))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []

    def log(env, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    s = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(fmus[1])), modelIdentifier="decay", instanceName="d3")
    s.instantiate(loggingOn=True, logMessage=log)
    with pytest.raises(FMICallException) as e:
        s.setFloat64([vr["a"]], [0.0])
    assert e.value.status == 3
    assert messages[-1][0] == 3 and "a must be positive" in messages[-1][2] and "fmi3SetFloat64" in messages[-1][2]
    with pytest.raises(FMICallException):
        s.doStep(0.0, 0.1)
    assert "fmi3DoStep: not allowed in state Instantiated" in messages[-1][2]
    s.enterInitializationMode(startTime=0.0)
    # an enumeration is read with fmi3GetInt64, not fmi3GetInt32
    with pytest.raises(FMICallException):
        s.getInt32([vr["method"]])
    assert "use fmi3Get/SetInt64" in messages[-1][2]
    assert s.getInt64([vr["method"]]) == [3]
    s.exitInitializationMode()
    for i in range(5):
        s.doStep(i * 0.1, 0.1)
    state = s.getFMUState()
    blob = s.serializeFMUState(state)
    ref = []
    for i in range(5, 10):
        s.doStep(i * 0.1, 0.1)
        ref.append(s.getFloat64([vr["y"]])[0])
    s.setFMUState(s.deserializeFMUState(blob))
    again = []
    for i in range(5, 10):
        s.doStep(i * 0.1, 0.1)
        again.append(s.getFloat64([vr["y"]])[0])
    assert ref == again
    # a corrupted state is refused with a message, the instance unchanged
    bad = bytearray(blob)
    bad[len(bad) // 2] ^= 0xFF
    with pytest.raises(FMICallException):
        s.deserializeFMUState(bytes(bad))
    assert "corrupted" in messages[-1][2] or "cannot be decoded" in messages[-1][2]
    assert s.getFloat64([vr["y"]])[0] == again[-1]
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()
