"""OpenSim's inverse dynamics of a motion, computed in place.

``tool`` runs OpenSim's ``InverseDynamicsTool`` as the data's inverse
dynamics was run: the model as it is, the motion's coordinates padded,
low-pass filtered (the cutoff given) and splined by the tool itself, every
actuator excluded (the keywords ``Muscles`` and ``Actuators``: the model's
passive forces stay), no external loads (they act on the feet, outside the
arm's chain, and do not change the arm's moments). It writes the
generalized forces (``<coordinate>_moment``) into a Storage file.

``solve`` computes the same generalized forces frame by frame with OpenSim's
``InverseDynamicsSolver`` from coordinates prepared once
(armfatigue.opensim.kinematics.prepare), for variants of a model
(armfatigue.opensim.idealise) without running the tool again.
"""

from __future__ import annotations

import contextlib
import os
import sys
from pathlib import Path

import numpy as np

from ..errors import CommandError
from .kinematics import Prepared, u_order
from .model import Loaded, opensim, reason

EXCLUDED = ("Muscles", "Actuators")
FILE = "opensim_inverse_dynamics.sto"


@contextlib.contextmanager
def quiet_stdout():
    """File descriptor 1 to /dev/null for the block: the tool prints the model's summary there whatever its
    log level, and the command's standard output is its report."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


def tool(model_path: Path, raw, cutoff: float, out_dir: Path, name: str = FILE) -> Path:
    """Runs the InverseDynamicsTool on the motion `raw` (an ``opensim.Storage``, kinematics.storage) with a fresh
    copy of the model; returns the file written into `out_dir`."""
    osim = opensim()
    try:
        model = osim.Model(str(model_path))
        t = osim.InverseDynamicsTool()
        t.setModel(model)
        t.setCoordinateValues(raw)
        t.setLowpassCutoffFrequency(float(cutoff))
        t.setStartTime(raw.getFirstTime())
        t.setEndTime(raw.getLastTime())
        excluded = osim.ArrayStr()
        for e in EXCLUDED:
            excluded.append(e)
        t.setExcludedForces(excluded)
        t.setResultsDir(str(Path(out_dir).resolve()))
        t.setOutputGenForceFileName(name)
        with quiet_stdout():
            ok = t.run()
    except Exception as e:
        raise CommandError(f"OpenSim's InverseDynamicsTool failed on {model_path}: {reason(e)}") from None
    path = Path(out_dir) / name
    if not ok or not path.is_file():
        raise CommandError(f"OpenSim's InverseDynamicsTool wrote no result for {model_path}")
    return path


def solve(loaded: Loaded, prepared: Prepared, coordinates) -> dict:
    """The generalized forces of `coordinates` (name -> (n,) [N.m]) of the model `loaded` over the prepared
    frames, every actuator disabled, as the tool computes them."""
    osim, model, s = loaded.osim, loaded.model, loaded.state
    for c in model.getCoordinateSet():
        c.setLocked(s, False)
    acts = model.updActuators()
    for i in range(acts.getSize()):
        acts.get(i).setAppliesForce(s, False)
    names = prepared.names
    order = u_order(loaded, names)
    cs = model.getCoordinateSet()
    coords = [cs.get(c) for c in names]
    slot = {names[k]: i for i, k in enumerate(order) if k >= 0}
    solver = osim.InverseDynamicsSolver(model)
    udot = osim.Vector(s.getNU(), 0.0)
    n = len(prepared.time)
    out = {c: np.empty(n) for c in coordinates}
    for i in range(n):
        s.setTime(float(prepared.time[i]))
        for k, c in enumerate(coords):
            c.setValue(s, float(prepared.q[i, k]), False)
            c.setSpeedValue(s, float(prepared.u[i, k]))
        for j, k in enumerate(order):
            udot.set(j, float(prepared.udot[i, k]) if k >= 0 else 0.0)
        model.realizeVelocity(s)
        tau = solver.solve(s, udot)
        for c in coordinates:
            out[c][i] = tau.get(slot[c])
    return out
