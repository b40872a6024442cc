"""A small driver of the ArmFatigue FMI 2.0 co-simulation FMU over fmpy.fmi2.

One :class:`Fmu` extracts the archive once and reads its model description;
:class:`Instance` wraps one ``FMU2Slave`` with set/get by variable name, a
``step`` that reports ``fmi2Discard`` instead of raising, and ``restart`` (via
``fmi2Reset``) so that one instance serves many short runs.
"""

from __future__ import annotations

import shutil
import tempfile
from ctypes import byref
from pathlib import Path

from .errors import CommandError

FMI2_OK = 0
FMI2_DISCARD = 2
FMI2_LAST_SUCCESSFUL_TIME = 2  # fmi2StatusKind

# every variable the study uses (checked against the model description)
REQUIRED = (
    [f"{p}{i}" for p in ("q", "qd", "qdd") for i in range(1, 6)]
    + ["load_mass", "thrust", "force_x", "force_y", "force_z", "resting"]
    + ["body_mass", "body_height", "gravity", "tool_offset"]
    + ["strength_mode", "recovery_mode", "stop_at_exhaustion"]
    + [
        f"{j}.{x}"
        for j in ("shoulder", "elbow")
        for x in ("fatigue_rate", "recovery_rate", "strength_z", "strength_mean", "strength_sd")
    ]
    + [f"tau{i}" for i in range(1, 6)]
    + [
        f"{j}.{x}"
        for j in ("shoulder", "elbow")
        for x in ("load", "strength_max", "strength", "U", "fatigue_level", "load_ratio", "endurance", "exhausted", "discomfort")
    ]
    + ["stress_index", "discomfort", "hand_x", "hand_y", "hand_z"]
)


class Fmu:
    """The extracted FMU and its variables."""

    def __init__(self, path: Path | str):
        try:
            from fmpy import extract, read_model_description
        except ImportError as e:  # pragma: no cover - the venv has fmpy
            raise CommandError(f"fmpy is not installed ({e}); pip install fmpy") from e
        self.path = Path(path)
        if not self.path.is_file():
            raise CommandError(f"{self.path}: FMU not found (build it with `make fmu`)")
        try:
            self.md = read_model_description(str(self.path))
        except Exception as e:
            raise CommandError(f"{self.path}: cannot read the model description: {e}") from e
        if self.md.coSimulation is None:
            raise CommandError(f"{self.path}: not a co-simulation FMU")
        self.variables = {v.name: v for v in self.md.modelVariables}
        missing = [n for n in REQUIRED if n not in self.variables]
        if missing:
            raise CommandError(f"{self.path}: variables missing from the FMU: {', '.join(missing)}")
        self._tmp = tempfile.mkdtemp(prefix="armfatigue-study-")
        self.unzipdir = extract(str(self.path), self._tmp)
        self.model_identifier = self.md.coSimulation.modelIdentifier
        self.instances: list[Instance] = []

    def instance(self, name: str = "study") -> "Instance":
        inst = Instance(self, name)
        self.instances.append(inst)
        return inst

    def close(self) -> None:
        for inst in reversed(self.instances):
            inst.free()
        self.instances.clear()
        shutil.rmtree(self._tmp, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class Instance:
    """One FMU instance."""

    def __init__(self, fmu: Fmu, name: str):
        from fmpy.fmi2 import (
            FMU2Slave,
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        from fmpy import calloc, free

        self.fmu = fmu
        self.vars = fmu.variables
        self.messages: list[tuple[int, str]] = []
        self._logger = fmi2CallbackLoggerTYPE(self._log)
        self._callbacks = fmi2CallbackFunctions()
        self._callbacks.logger = self._logger
        self._callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self._callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy

            addLoggerProxy(byref(self._callbacks))
        except Exception:  # pragma: no cover - only the message formatting is lost
            pass
        self.slave = FMU2Slave(
            guid=fmu.md.guid,
            unzipDirectory=fmu.unzipdir,
            modelIdentifier=fmu.model_identifier,
            instanceName=name,
        )
        self.slave.instantiate(callbacks=self._callbacks, loggingOn=False)
        self.time = 0.0
        self.initialized = False
        self._freed = False

    # ------------------------------------------------------------------
    def _log(self, env, instance_name, status, category, message):
        text = message.decode("utf-8", "replace") if message else ""
        self.messages.append((int(status), text))

    def last_error(self) -> str:
        errors = [m for s, m in self.messages if s >= 3]
        return errors[-1] if errors else (self.messages[-1][1] if self.messages else "no message logged")

    def _fail(self, what: str, exc: Exception) -> CommandError:
        return CommandError(f"FMU {what} failed: {self.last_error()} ({exc})")

    # ------------------------------------------------------------------
    def set(self, values: dict) -> None:
        """Set variables by name (grouped by FMI type)."""
        reals, ints, bools = ([], []), ([], []), ([], [])
        for name, value in values.items():
            v = self.vars.get(name)
            if v is None:
                raise CommandError(f"FMU has no variable {name!r}")
            if v.type == "Real":
                reals[0].append(v.valueReference)
                reals[1].append(float(value))
            elif v.type in ("Integer", "Enumeration"):
                ints[0].append(v.valueReference)
                ints[1].append(int(value))
            elif v.type == "Boolean":
                bools[0].append(v.valueReference)
                bools[1].append(bool(value))
            else:  # pragma: no cover
                raise CommandError(f"{name}: unsupported type {v.type}")
        try:
            if reals[0]:
                self.slave.setReal(*reals)
            if ints[0]:
                self.slave.setInteger(*ints)
            if bools[0]:
                self.slave.setBoolean(*bools)
        except Exception as e:
            raise self._fail(f"set {', '.join(values)}", e) from e

    def vrs(self, names) -> list[int]:
        return [self.vars[n].valueReference for n in names]

    def reals(self, names) -> list[float]:
        return list(self.slave.getReal(self.vrs(names)))

    def real(self, name: str) -> float:
        return self.slave.getReal([self.vars[name].valueReference])[0]

    def boolean(self, name: str) -> bool:
        return bool(self.slave.getBoolean([self.vars[name].valueReference])[0])

    def set_resting(self, resting: bool) -> None:
        self.slave.setBoolean([self.vars["resting"].valueReference], [bool(resting)])

    # ------------------------------------------------------------------
    def start(self, values: dict) -> "Instance":
        """setupExperiment(0), set `values` (parameters and inputs), initialize."""
        if self.initialized:
            self.slave.reset()
            self.initialized = False
        try:
            self.slave.setupExperiment(startTime=0.0)
            self.set(values)
            self.slave.enterInitializationMode()
            self.slave.exitInitializationMode()
        except CommandError:
            raise
        except Exception as e:
            raise self._fail("initialization", e) from e
        self.initialized = True
        self.time = 0.0
        return self

    def step(self, h: float) -> bool:
        """doStep from the current time by h. True when the step completed; False on
        fmi2Discard (the model stopped at exhaustion: see :meth:`stop_time`)."""
        from fmpy.fmi1 import FMICallException

        try:
            self.slave.doStep(self.time, h)
        except FMICallException as e:
            if e.status == FMI2_DISCARD:
                return False
            raise self._fail(f"doStep(t={self.time}, h={h})", e) from e
        self.time += h
        return True

    def stop_time(self) -> float:
        """fmi2LastSuccessfulTime after a Discard."""
        return self.slave.getRealStatus(FMI2_LAST_SUCCESSFUL_TIME)

    def free(self) -> None:
        if self._freed:
            return
        self._freed = True
        try:
            if self.initialized:
                self.slave.terminate()
        except Exception:
            pass
        try:
            self.slave.freeInstance()
        except Exception:
            pass
