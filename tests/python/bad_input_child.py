"""Child process of test_plant_fmpy.py: feeds the plant FMU bad calls through fmpy and prints
one JSON line with what happened. Run apart from pytest so that an FMU that aborts the host
process (a panic across the FFI boundary, a segfault) shows up as a failed test with the
child's stderr instead of killing the whole test session.

Usage: python bad_input_child.py FMU_PATH UNZIP_DIR
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
from fmpy.fmi1 import FMICallException

from plant_fmu import PlantFmu, vec

H = 0.01


def _attempt(fn) -> dict:
    try:
        fn()
    except FMICallException as e:
        return {"raised": True, "status": e.status, "function": e.function}
    return {"raised": False, "status": 0}


def non_finite_input(plant: PlantFmu, name: str, value: float) -> dict:
    """The bad value may be refused by fmi2SetReal or by the next fmi2DoStep; either way an
    error status, and it must never get into the state."""
    fmu = plant.start_instance()
    try:
        fmu.doStep(0.0, H)
        r = _attempt(lambda: fmu.setReal(plant.vr(name), [value]))
        r["at"] = "setReal"
        if not r["raised"]:
            r = _attempt(lambda: fmu.doStep(H, H))
            r["at"] = "doStep"
        try:  # getters stay allowed after an error (FMI 2.0, for diagnostics)
            state = fmu.getReal(plant.vr(vec("xi", 14) + vec("zeta", 14)))
            r["state_finite"] = bool(np.all(np.isfinite(state)))
        except FMICallException:
            pass
    finally:
        fmu.freeInstance()
    return r


def in_step_mode(plant: PlantFmu, action) -> dict:
    fmu = plant.start_instance()
    try:
        fmu.doStep(0.0, H)
        return _attempt(lambda: action(fmu))
    finally:
        fmu.freeInstance()


def after_errors(plant: PlantFmu) -> dict:
    """After all the errors above, the library still works: a fresh instance steps, and an
    instance in the error state comes back with fmi2Reset (allowed after fmi2Error)."""
    out = {}
    fmu = plant.start_instance()
    try:
        for k in range(10):
            fmu.doStep(k * H, H)
        out["fresh_instance_ok"] = bool(np.all(np.isfinite(fmu.getReal(plant.vr(vec("xi", 14))))))
    except FMICallException as e:
        out["fresh_instance_ok"], out["fresh_error"] = False, str(e)
    finally:
        fmu.freeInstance()

    fmu = plant.start_instance()
    try:
        fmu.doStep(0.0, H)
        _attempt(lambda: fmu.doStep(0.7, H))  # wrong communication point: error state
        fmu.reset()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        for k in range(5):
            fmu.doStep(k * H, H)
        out["reset_ok"] = True
    except FMICallException as e:
        out["reset_ok"], out["reset_error"] = False, str(e)
    finally:
        fmu.freeInstance()
    return out


def accumulated_time(plant: PlantFmu) -> dict:
    """1000 steps of 1 ms with t += h as some masters do (t ends ~1e-13 off 1.0)."""
    fmu = plant.start_instance()
    t = 0.0
    try:
        for _ in range(1000):
            fmu.doStep(t, 0.001)
            t += 0.001
        return {"ok": True, "t": t}
    except FMICallException as e:
        return {"ok": False, "t": t, "error": str(e)}
    finally:
        fmu.freeInstance()


def main() -> None:
    plant = PlantFmu(Path(sys.argv[1]), Path(sys.argv[2]))
    report = {
        "nan_thrust": non_finite_input(plant, "tau_thr[1]", math.nan),
        "inf_joint_torque": non_finite_input(plant, "tau_q[2]", math.inf),
        "nan_current": non_finite_input(plant, "current_ned[1]", math.nan),
        "wrong_communication_point": in_step_mode(plant, lambda f: f.doStep(0.5, H)),
        "negative_step": in_step_mode(plant, lambda f: f.doStep(H, -H)),
        "set_output": in_step_mode(plant, lambda f: f.setReal(plant.vr("xi[1]"), [1.0])),
        "set_fixed_parameter_after_init": in_step_mode(
            plant, lambda f: f.setReal(plant.vr("rho"), [1000.0])
        ),
    }
    report["after_errors"] = after_errors(plant)
    report["accumulated_time"] = accumulated_time(plant)
    print(json.dumps(report))


if __name__ == "__main__":
    main()
