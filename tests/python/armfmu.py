"""A thin driver of the ArmFatigue FMU over fmpy's low-level FMI 2.0 API, and
of the FMI 3.0 FMU over fmpy's FMI 3.0 API (Model3, Instance3: the same
interface, so that a test runs either).

Used by the pytest suite and by the scripts it runs in subprocesses, so it
depends on fmpy and the standard library only.
"""

from __future__ import annotations

import ctypes
import math
import struct
from ctypes import byref
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
    fmi2OK,
)
from fmpy import calloc, free

try:
    from fmpy.logging import addLoggerProxy
except Exception:  # pragma: no cover - fmpy ships it for linux64
    addLoggerProxy = None

REPO = Path(__file__).resolve().parents[2]
FMU_PATH = REPO / "target" / "fmu" / "ArmFatigue.fmu"
FMU3_PATH = REPO / "target" / "fmu" / "ArmFatigue-fmi3.fmu"

INT_TYPES = ("Integer", "Enumeration")

fmi2Discard = 2
fmi2LastSuccessfulTime = 2


class Model:
    """The extracted FMU and its model description."""

    def __init__(self, fmu_path: Path | str = FMU_PATH, unzipdir: Path | str | None = None):
        self.fmu_path = str(fmu_path)
        self.md = read_model_description(self.fmu_path)
        self.unzipdir = str(unzipdir) if unzipdir is not None else extract(self.fmu_path)
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.guid = self.md.guid
        self.model_identifier = self.md.coSimulation.modelIdentifier
        self.library_path = str(Path(self.unzipdir) / "binaries" / "linux64" / (self.model_identifier + ".so"))

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def of_type(self, *types: str) -> list:
        return [v for v in self.md.modelVariables if v.type in types]

    def instance(self, name: str = "arm", logging_on: bool = True, model_exchange: bool = False) -> "Instance":
        return Instance(self, name=name, logging_on=logging_on, model_exchange=model_exchange)


class Instance:
    """One FMU instance (co-simulation, or with `model_exchange` Model Exchange:
    `slave` is then fmpy's FMU2Model), with a logger callback that records every
    message."""

    def __init__(self, model: Model, name: str = "arm", logging_on: bool = True, model_exchange: bool = False):
        self.model = model
        self.messages: list[tuple[int, str, str]] = []
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        if addLoggerProxy is not None:
            addLoggerProxy(byref(self.callbacks))
        kind, identifier = ((FMU2Model, model.md.modelExchange.modelIdentifier) if model_exchange
                            else (FMU2Slave, model.model_identifier))
        self.slave = kind(
            guid=model.guid,
            modelIdentifier=identifier,
            unzipDirectory=model.unzipdir,
            instanceName=name,
        )
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.time = 0.0
        self.freed = False

    # -- logging ---------------------------------------------------------
    def _log(self, env, instance_name, status, category, message):
        def text(b):
            return b.decode("utf-8", "replace") if b else ""

        self.messages.append((int(status), text(category), text(message)))

    def errors_logged(self, since: int = 0) -> list[tuple[int, str, str]]:
        return [m for m in self.messages[since:] if m[0] >= fmi2Error]

    # -- values ------------------------------------------------------------
    def set(self, values: dict) -> None:
        """Set variables by name, by their FMI type."""
        for name, value in values.items():
            v = self.model.variables[name]
            if v.type == "Real":
                self.slave.setReal([v.valueReference], [float(value)])
            elif v.type in INT_TYPES:
                self.slave.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(value)])
            elif v.type == "String":
                self.slave.setString([v.valueReference], [str(value)])
            else:  # pragma: no cover
                raise TypeError(f"{name}: unsupported type {v.type}")

    def get(self, name: str):
        v = self.model.variables[name]
        if v.type == "Real":
            return self.slave.getReal([v.valueReference])[0]
        if v.type in INT_TYPES:
            return self.slave.getInteger([v.valueReference])[0]
        if v.type == "Boolean":
            return bool(self.slave.getBoolean([v.valueReference])[0])
        if v.type == "String":
            return self.slave.getString([v.valueReference])[0]
        raise TypeError(f"{name}: unsupported type {v.type}")  # pragma: no cover

    def get_many(self, names) -> dict:
        return {n: self.get(n) for n in names}

    def snapshot(self) -> dict:
        """Every variable's value (Real, Integer/Enumeration, Boolean, String)."""
        out = {}
        reals = self.model.of_type("Real")
        if reals:
            values = self.slave.getReal([v.valueReference for v in reals])
            out.update({v.name: x for v, x in zip(reals, values)})
        ints = self.model.of_type(*INT_TYPES)
        if ints:
            values = self.slave.getInteger([v.valueReference for v in ints])
            out.update({v.name: x for v, x in zip(ints, values)})
        bools = self.model.of_type("Boolean")
        if bools:
            values = self.slave.getBoolean([v.valueReference for v in bools])
            out.update({v.name: bool(x) for v, x in zip(bools, values)})
        strings = self.model.of_type("String")
        if strings:
            values = self.slave.getString([v.valueReference for v in strings])
            out.update({v.name: x for v, x in zip(strings, values)})
        return out

    # -- life cycle ------------------------------------------------------------
    def initialize(self, values: dict | None = None, start_time: float = 0.0, init_values: dict | None = None):
        """setupExperiment, set `values` (instantiated mode), enter init, set
        `init_values` (initialization mode), exit init."""
        self._setup_experiment(start_time)
        if values:
            self.set(values)
        self._enter_initialization_mode(start_time)
        if init_values:
            self.set(init_values)
        self.slave.exitInitializationMode()
        self.time = start_time
        return self

    def _setup_experiment(self, start_time: float) -> None:
        self.slave.setupExperiment(startTime=start_time)

    def _enter_initialization_mode(self, start_time: float) -> None:
        self.slave.enterInitializationMode()

    def step(self, h: float) -> int:
        """One doStep from the current time; returns the FMI status (raises nothing
        for status discard/error, which fmpy would raise)."""
        try:
            self.slave.doStep(self.time, h)
        except FMICallException as e:
            return e.status
        self.time += h
        return fmi2OK

    def advance(self, duration: float, h: float) -> None:
        """Steps of h (and a final partial one) for `duration` seconds; asserts OK.

        The communication points are t0 + i·h computed by multiplication, so
        runs with different h meet exactly at common multiples."""
        t0 = self.time
        n = int(round(duration / h))
        if not math.isclose(n * h, duration, rel_tol=1e-12, abs_tol=1e-12):
            raise ValueError("duration must be a multiple of h")
        for i in range(n):
            t = t0 + i * h
            t_next = t0 + duration if i == n - 1 else t0 + (i + 1) * h
            self._do_step(t, t_next - t)
            self.time = t_next

    def _do_step(self, t: float, h: float) -> None:
        self.slave.doStep(t, h)

    def last_successful_time(self) -> float:
        return self.slave.getRealStatus(fmi2LastSuccessfulTime)

    def free(self) -> None:
        if not self.freed:
            self.freed = True
            try:
                self.slave.terminate()
            except Exception:
                pass
            self.slave.freeInstance()


# --------------------------------------------------------------------------
# FMI 3.0
# --------------------------------------------------------------------------

fmi3OK, fmi3Warning, fmi3Discard, fmi3Error = 0, 1, 2, 3


class Model3(Model):
    """The extracted FMI 3.0 FMU (binaries/x86_64-linux) and its model description."""

    def __init__(self, fmu_path: Path | str = FMU3_PATH, unzipdir: Path | str | None = None):
        super().__init__(fmu_path, unzipdir)
        self.library_path = str(Path(self.unzipdir) / "binaries" / "x86_64-linux" / (self.model_identifier + ".so"))

    def instance(self, name: str = "arm", logging_on: bool = True, model_exchange: bool = False,
                 early_return_allowed: bool = True) -> "Instance3":
        return Instance3(self, name=name, logging_on=logging_on, model_exchange=model_exchange,
                         early_return_allowed=early_return_allowed)


# FMI 3.0 element -> fmpy's getter/setter suffix (an enumeration is read and written as Int64)
FMI3_ACCESS = {"Float64": "Float64", "Int32": "Int32", "Enumeration": "Int64", "Boolean": "Boolean"}


class Instance3(Instance):
    """One FMI 3.0 instance (fmpy's FMU3Slave, or with `model_exchange` FMU3Model),
    with a logger callback that records every message. `step` returns fmi3OK for
    a step the model ended early, as fmi3DoStep does; its output arguments are
    in `last_step` (eventHandlingNeeded, terminateSimulation, earlyReturn,
    lastSuccessfulTime)."""

    def __init__(self, model: Model3, name: str = "arm", logging_on: bool = True, model_exchange: bool = False,
                 early_return_allowed: bool = True):
        from fmpy.fmi3 import FMU3Model, FMU3Slave

        self.model = model
        self.messages: list[tuple[int, str, str]] = []
        kind, identifier = ((FMU3Model, model.md.modelExchange.modelIdentifier) if model_exchange
                            else (FMU3Slave, model.model_identifier))
        self.slave = kind(guid=model.guid, modelIdentifier=identifier, unzipDirectory=model.unzipdir,
                          instanceName=name)
        if model_exchange:
            self.slave.instantiate(loggingOn=logging_on, logMessage=self._log3)
        else:
            self.slave.instantiate(loggingOn=logging_on, earlyReturnAllowed=early_return_allowed,
                                   logMessage=self._log3)
        self.time = 0.0
        self.last_step = None
        self.freed = False

    def _log3(self, env, status, category, message):
        self._log(env, None, status, category, message)

    def _access(self, v, kind: str):
        return getattr(self.slave, kind + FMI3_ACCESS[v.type])

    def set(self, values: dict) -> None:
        for name, value in values.items():
            v = self.model.variables[name]
            cast = {"Float64": float, "Boolean": bool}.get(v.type, int)
            self._access(v, "set")([v.valueReference], [cast(value)])

    def get(self, name: str):
        v = self.model.variables[name]
        x = self._access(v, "get")([v.valueReference])[0]
        return bool(x) if v.type == "Boolean" else x

    def snapshot(self) -> dict:
        """Every variable's value (Float64, Int32, Enumeration, Boolean)."""
        out = {}
        for t in FMI3_ACCESS:
            vs = self.model.of_type(t)
            if vs:
                values = self._access(vs[0], "get")([v.valueReference for v in vs])
                out.update({v.name: (bool(x) if t == "Boolean" else x) for v, x in zip(vs, values)})
        return out

    def _setup_experiment(self, start_time: float) -> None:
        pass  # FMI 3.0 has no fmi3SetupExperiment: the start time goes to fmi3EnterInitializationMode

    def _enter_initialization_mode(self, start_time: float) -> None:
        self.slave.enterInitializationMode(startTime=start_time)

    def step(self, h: float) -> int:
        """One fmi3DoStep from the current time; the time advances to
        lastSuccessfulTime. Returns the status (raises nothing)."""
        try:
            self.last_step = self.slave.doStep(self.time, h)
        except FMICallException as e:
            return e.status
        self.time = self.last_step[3]
        return fmi3OK

    def last_successful_time(self) -> float:
        return self.last_step[3]

    def _do_step(self, t: float, h: float) -> None:
        self.last_step = self.slave.doStep(t, h)
        if self.last_step[1]:
            raise AssertionError(f"fmi3DoStep({t}, {h}): terminateSimulation at {self.last_step[3]}")


# --------------------------------------------------------------------------
# the paper's case
# --------------------------------------------------------------------------

def paper_case(load_mass: float, z: float, **overrides) -> dict:
    """Inputs and parameters of the paper's drilling case (Table 5), both
    joints at population position z.

    The rates k and R are left at their declared defaults (the paper's values;
    test_package checks them in whatever unit the model description declares);
    use `rate_values` to set others."""
    from reference import GRAVITY, BODY_HEIGHT, BODY_MASS, Q_DRILL, THRUST, TOOL_OFFSET

    values = {f"{p}{i}": 0.0 for p in ("q", "qd", "qdd") for i in range(1, 6)}
    values.update(Q_DRILL)
    values.update(
        body_mass=BODY_MASS,
        body_height=BODY_HEIGHT,
        gravity=GRAVITY,
        tool_offset=TOOL_OFFSET,
        strength_mode=2,
        recovery_mode=1,
        stop_at_exhaustion=False,
        load_mass=float(load_mass),
        thrust=THRUST,
        force_x=0.0,
        force_y=0.0,
        force_z=0.0,
        resting=False,
    )
    # the flexion groups by their names (parameters); shoulder.strength_z and
    # elbow.strength_z are their aliases, local variables an importer such as
    # fmpy's simulate_fmu does not set
    for g in ("shoulder_flexion", "elbow_flexion"):
        values[f"{g}.strength_z"] = float(z)
    values.update(overrides)
    return values


def rate_values(model: "Model", k_per_min: float, r_per_min: float,
                joints=("shoulder_flexion", "elbow_flexion")) -> dict:
    """J.fatigue_rate and J.recovery_rate of each muscle group J in `joints` for k and R
    given per minute, in the unit the model description declares for them
    (1/min, or 1/s)."""
    out = {}
    for j in joints:
        for name, value in ((f"{j}.fatigue_rate", k_per_min), (f"{j}.recovery_rate", r_per_min)):
            out[name] = value * per_minute_factor(model, name)
    return out


def per_minute_factor(model: "Model", name: str) -> float:
    v = model.variables[name]
    unit = v.unit if v.unit is not None else getattr(v.declaredType, "unit", None)
    if unit == "1/min":
        return 1.0
    if unit in ("1/s", "Hz", "s-1"):
        return 1.0 / 60.0
    raise ValueError(f"{name}: unexpected unit {unit!r}")


def declared_variables() -> list:
    """The model variables of the repository's modelDescription.xml (committed, and
    kept equal to the model's own by a Rust test), for parametrizing tests at
    collection time. An unreadable file fails the collection, never an empty list."""
    return list(read_model_description(str(REPO / "modelDescription.xml"), validate=False).modelVariables)


def bits(x: float) -> bytes:
    """The IEEE 754 bytes of a double, for bit-identical comparisons (NaN-safe)."""
    return struct.pack("<d", float(x))


def same_bits(a: dict, b: dict) -> list[str]:
    """Names whose values differ (bit for bit for floats)."""
    diff = []
    for name in sorted(set(a) | set(b)):
        x, y = a.get(name), b.get(name)
        if isinstance(x, float) or isinstance(y, float):
            if x is None or y is None or bits(x) != bits(y):
                diff.append(name)
        elif x != y:
            diff.append(name)
    return diff


def load_library(path: str) -> ctypes.CDLL:
    return ctypes.CDLL(path)
