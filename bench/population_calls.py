#!/usr/bin/env python3
"""What one worker-shift costs from Python, by each path the population study could take.

An 8-hour shift of 30 s holes (the paper's drilling posture, 30 s rest unless
--rest), with exact stepping: one step per work or rest phase.

1. the cost of one call: fmpy's FMU2Slave.doStep, ctypes af_arm_step, and
   (when cffi imports) cffi af_arm_step, each a 0.5 s rest step repeated;
2. whole shifts of a worker who completes them (2.5 kg, z = +2: all 480
   holes, 959 phases) and of one who gives out early (3.5 kg, z = -2):
   - the FMU through fmpy, phase by phase (armfatigue.drilling.cycles.run_shift, as the
     drilling study runs its schedules);
   - the C API through ctypes, phase by phase (af_arm_set_inputs to switch
     `resting`, af_arm_step);
   - the C API through ctypes, one af_arm_run_shift per shift.

    .venv/bin/python bench/population_calls.py [--library target/release/libarmfatigue.so]
        [--fmu target/fmu/ArmFatigue.fmu] [--rest 30] [--repeat 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from armfatigue import capi  # noqa: E402
from armfatigue.drilling import case  # noqa: E402

SHIFT_HOURS = 8.0
WORK = 30.0


def best(f, repeat: int) -> float:
    """Median wall time of `repeat` calls of f()."""
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def arm_for(lib, z: float, load: float):
    p = lib.parameters_default()
    for g in range(capi.AF_N_GROUPS):  # one z per worker, every muscle group
        p.groups[g].strength_z = z
    arm = lib.arm(p)
    inputs = lib.inputs_default()
    inputs.load_mass = load
    arm.set_inputs(inputs)
    return arm, inputs


def capi_phase_by_phase(lib, arm, inputs, rest: float, shift: float) -> float | None:
    """The shift through af_arm_step, one call per phase; the exhaustion time or None."""
    from armfatigue.drilling import cycles

    arm.rest_fully()
    cfg = case.Config(fmu_path=Path(), out=Path(), shift_hours=shift / 3600.0)
    n = cycles.holes_in_shift(cfg, rest)
    t = 0.0
    for i in range(n):
        inputs.resting = 0
        arm.set_inputs(inputs)
        elapsed = arm.step(WORK, True)
        if elapsed < WORK:
            return t + elapsed
        t += WORK
        if i < n - 1 and rest > 0:
            inputs.resting = 1
            arm.set_inputs(inputs)
            arm.step(rest, True)
            t += rest
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--library", type=Path, default=REPO / "target" / "release" / "libarmfatigue.so")
    ap.add_argument("--fmu", type=Path, default=REPO / "target" / "fmu" / "ArmFatigue.fmu")
    ap.add_argument("--rest", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--calls-only", action="store_true",
                    help="part 1 without fmpy (runs in any Python with ctypes, and cffi if it imports)")
    a = ap.parse_args()
    shift = SHIFT_HOURS * 3600.0
    lib = capi.load(a.library)
    print(f"load average {os.getloadavg()[0]:.2f} {os.getloadavg()[1]:.2f} {os.getloadavg()[2]:.2f}; "
          f"{os.cpu_count()} CPUs; {a.library}; {a.fmu}")

    # 1. one call
    n_calls = 20000
    arm, inputs = arm_for(lib, 0.0, 2.5)
    inputs.resting = 1
    arm.set_inputs(inputs)
    dll, h = lib.dll, arm.handle
    t = best(lambda: [dll.af_arm_step(h, 0.5, 1, None) for _ in range(n_calls)], a.repeat)
    print(f"one call: ctypes af_arm_step            {t / n_calls * 1e6:7.2f} us")
    try:
        import cffi

        ffi = cffi.FFI()
        ffi.cdef("typedef struct AfArm AfArm; int af_arm_step(AfArm *arm, double dt, int stop, double *elapsed);")
        cl = ffi.dlopen(str(a.library))
        ch = ffi.cast("AfArm *", h.value)
        null = ffi.NULL
        t = best(lambda: [cl.af_arm_step(ch, 0.5, 1, null) for _ in range(n_calls)], a.repeat)
        print(f"one call: cffi (ABI mode) af_arm_step   {t / n_calls * 1e6:7.2f} us")
    except ImportError:
        print("one call: cffi not installed, not measured")
    if a.calls_only:
        arm.free()
        return 0
    from armfatigue.drilling import cycles
    from armfatigue.fmu import Fmu

    with Fmu(a.fmu) as fmu:
        inst = fmu.instance("calls")
        inst.start(case.values(case.Config(fmu_path=a.fmu, out=Path()), 2.5, 0.0))
        inst.set_resting(True)
        slave = inst.slave
        t_fmpy = 0.0

        def fmpy_calls():
            nonlocal t_fmpy
            for _ in range(n_calls // 10):
                slave.doStep(t_fmpy, 0.5)
                t_fmpy += 0.5

        t = best(fmpy_calls, a.repeat)
        print(f"one call: fmpy FMU2Slave.doStep         {t / (n_calls // 10) * 1e6:7.2f} us")

        # 2. whole shifts
        cfg = case.Config(fmu_path=a.fmu, out=Path(), shift_hours=SHIFT_HOURS)
        for z, load in ((2.0, 2.5), (-2.0, 3.5)):
            arm_z, inputs_z = arm_for(lib, z, load)
            ref = cycles.run_shift(inst, cfg, load, z, a.rest)
            if ref.exhausted_at is None:
                phases, label = 2 * ref.holes - 1, f"{load:g} kg, z = {z:+g}, completes"
            else:
                phases, label = 2 * ref.holes + 1, f"{load:g} kg, z = {z:+g}, gives out at {ref.exhausted_at:.0f} s"
            t_fmu = best(lambda: cycles.run_shift(inst, cfg, load, z, a.rest), a.repeat)
            t_pp = best(lambda: capi_phase_by_phase(lib, arm_z, inputs_z, a.rest, shift), a.repeat)

            def whole():
                for _ in range(100):
                    arm_z.rest_fully()
                    arm_z.run_shift(WORK, a.rest, shift)

            t_whole = best(whole, a.repeat) / 100
            arm_z.rest_fully()
            r = arm_z.run_shift(WORK, a.rest, shift)
            assert bool(r.completed) == (ref.exhausted_at is None)
            assert capi_phase_by_phase(lib, arm_z, inputs_z, a.rest, shift) == ref.exhausted_at
            print(f"{label}, rest {a.rest:g} s, {phases} phases:")
            for name, tt in (("fmpy FMU, phase by phase", t_fmu), ("ctypes C API, phase by phase", t_pp),
                             ("ctypes af_arm_run_shift", t_whole)):
                print(f"  {name:<30} {tt * 1e3:9.3f} ms per shift = {1 / tt:9.0f} shifts/s")
            arm_z.free()
    arm.free()
    return 0


if __name__ == "__main__":
    sys.exit(main())
