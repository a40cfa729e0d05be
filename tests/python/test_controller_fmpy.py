"""The packaged controller FMU (target/fmu/aiauv_controller.fmu) in fmpy:
validation, a run on its own, the closed loop with the packaged plant, and a
non-finite measurement refused with an error status instead of NaN forces."""

from __future__ import annotations

import math
import os
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

REPO = Path(__file__).resolve().parents[2]
FMU_DIR = REPO / "target" / "fmu"
CTL = FMU_DIR / "aiauv_controller.fmu"
PLANT = FMU_DIR / "aiauv_plant.fmu"
BENT = [0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0]


@pytest.fixture(scope="module")
def fmus() -> tuple[Path, Path]:
    if os.environ.get("AIAUV_FMU_FRESH") != "1" or not CTL.exists():
        subprocess.run(["cargo", "xtask", "package-fmu"], cwd=REPO, check=True, timeout=1800)
    assert CTL.exists() and PLANT.exists()
    return CTL, PLANT


class Slave:
    def __init__(self, path: Path, tmp: Path, name: str):
        self.md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.types = {v.name: v.type for v in self.md.modelVariables}
        unzip = fmpy.extract(str(path), str(tmp / name))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()

    def refs(self, name: str, n: int) -> list[int]:
        return [self.vr[f"{name}[{i}]"] for i in range(1, n + 1)]

    def get(self, name: str, n: int) -> np.ndarray:
        return np.array(self.fmu.getReal(self.refs(name, n)))

    def set(self, name: str, values) -> None:
        self.fmu.setReal(self.refs(name, len(values)), list(values))


def test_fmpy_validate_reports_no_problems(fmus):
    problems = validate_fmu(str(fmus[0]))
    assert problems == [], problems


def test_interface_and_paper_defaults(fmus):
    md = fmpy.read_model_description(str(fmus[0]))
    names = {v.name: v for v in md.modelVariables}
    for base, n, causality in [
        ("xi", 14, "input"),
        ("ee_setpoint_position", 3, "input"),
        ("ee_setpoint_euler", 3, "input"),
        ("tau_thr", 7, "output"),
        ("tau_q", 8, "output"),
        ("xi_d", 14, "output"),
        ("zeta_d", 14, "output"),
        ("x1_hat", 14, "output"),
        ("x2_hat", 14, "output"),
        ("x3_hat", 14, "output"),
        ("sigma", 14, "output"),
        ("alpha", 14, "output"),
        ("ee_error", 6, "output"),
    ]:
        for i in range(1, n + 1):
            assert names[f"{base}[{i}]"].causality == causality
    assert float(names["L[1]"].start) == 6.0
    assert float(names["lambda[1]"].start) == 0.1 and float(names["lambda[7]"].start) == 5.0
    assert float(names["omega1[3]"].start) == 8.0
    assert float(names["alpha_m[14]"].start) == 0.005
    assert float(names["epsilon[2]"].start) == 1e-4
    assert float(names["thrust_max"].start) == 50.0
    plant_md = fmpy.read_model_description(str(fmus[1]))
    assert md.guid != plant_md.guid


def test_runs_alone_in_simulate_fmu(fmus):
    # A constant bent measurement that never moves toward the default set-point: the
    # error never shrinks, the demand grows and the allocator saturates (measured: every
    # thruster at the limit from t = 28 ms at the default thrust_max = 50 N, from 21 ms at
    # 20 N). Outputs must stay finite, and the peak must be the limit exactly: above it
    # the clamp is broken, below it the command never saturated (or the parameter did not
    # reach the allocator, hence the second run at 20 N). A bound "<= 50" alone could not
    # fail: the clamp guarantees it.
    start = {f"xi[{i + 7}]": q for i, q in enumerate(BENT)}
    for extra, thrust_max in (({}, 50.0), ({"thrust_max": 20.0}, 20.0)):  # the default, then 20 N
        res = fmpy.simulate_fmu(str(fmus[0]), stop_time=0.5, step_size=1e-3, start_values=start | extra,
                                output=[f"tau_thr[{i}]" for i in range(1, 8)] + ["tau_q[1]", "sigma[7]"])
        data = np.array([list(r) for r in res])
        assert np.all(np.isfinite(data)), thrust_max
        peak = float(np.max(np.abs(data[:, 1:8])))
        assert peak == thrust_max, (thrust_max, peak)


def test_closed_loop_with_the_plant_tracks(fmus, tmp_path):
    ctl = Slave(fmus[0], tmp_path, "controller")
    plant = Slave(fmus[1], tmp_path, "plant")
    xi0 = [0.0] * 6 + BENT
    plant.fmu.setupExperiment(startTime=0.0)
    ctl.fmu.setupExperiment(startTime=0.0)
    plant.fmu.enterInitializationMode()
    ctl.fmu.enterInitializationMode()
    plant.set("xi0", xi0)
    plant.fmu.exitInitializationMode()
    xi = plant.get("xi", 14)
    ctl.set("xi", xi)
    # Set-point: the scenario of the Rust closed-loop test (head tip 0.3 m
    # forward, 0.2 m starboard, 0.1 m down, pitched 0.05 and turned 0.15 rad).
    ee = plant.get("ee_position", 3)
    eul = plant.get("ee_euler", 3)
    ctl.set("ee_setpoint_position", ee + np.array([0.3, 0.2, 0.1]))
    ctl.set("ee_setpoint_euler", eul + np.array([0.0, 0.05, 0.15]))
    ctl.fmu.exitInitializationMode()
    # Initialization-mode / initial outputs: zero forces before any measurement step.
    assert np.all(ctl.get("tau_thr", 7) == 0.0)
    h, t = 1e-3, 0.0
    max_thrust, err_late, thrust_finite = 0.0, 0.0, True
    for k in range(10000):  # 10 s, Gauss-Seidel: controller first
        ctl.set("xi", plant.get("xi", 14))
        ctl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        thr = ctl.get("tau_thr", 7)
        plant.set("tau_thr", thr)
        plant.set("tau_q", ctl.get("tau_q", 8))
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        thrust_finite = thrust_finite and bool(np.all(np.isfinite(thr)))
        max_thrust = max(max_thrust, float(np.max(np.abs(thr))))
        if k >= 8000:
            err_late = max(err_late, float(np.max(np.abs(plant.get("xi", 14) - ctl.get("xi_d", 14)))))
    ee_err = float(np.max(np.abs(ctl.get("ee_error", 6))))
    # Measured 8.21e-6 (x, m; every other DOF <= 4.7e-6) over t = 8..10 s. The set-point
    # is the Rust closed-loop test's (fmu-controller/tests/closed_loop.rs, bent_case: the
    # same bent shape and offsets; its 5 m depth does not enter the dynamics, measured
    # here 8.21e-6 as well); its ~3e-7 rad is the maximum over the last 5 s of a 20 s
    # run, this is over 8..10 s of a 10 s run, still converging (3.0e-6 over 9..10 s).
    # The run is bit-reproducible for given binaries; 3x leaves room for another
    # build's rounding of the chattering loop (two masters of the same scenario differ
    # per Table-3 row by up to 2.2x, test_scenario_masters.py) and still fails a slower
    # convergence (the old bound 1e-4 was 12x the measurement).
    assert err_late < 2.5e-5, err_late
    # Peak command: measured 43.32 N (thruster 5 at t = 7.463 s, chattering 35-43 N
    # about a slowly changing mean; the Rust test measures 43 N on the same case). The
    # allocator clamps at thrust_max = 50 N, so "<= 50" could not fail: 45 N is 4 %
    # above the measurement (bit-reproducible for given binaries) and 5 N below the
    # clamp, so a saturated demand fails. NaN compares false and max() would drop it:
    # finiteness is checked on its own.
    assert thrust_finite, "non-finite thruster command"
    assert max_thrust < 45.0, max_thrust
    # 10 s: the head tip is still converging (0.36 m move); measured 1.48e-3 (position,
    # m; orientation <= 2.6e-4 rad). 5e-3 = 3.4x the measurement.
    assert ee_err < 5e-3, ee_err
    ctl.fmu.terminate(); ctl.fmu.freeInstance()
    plant.fmu.terminate(); plant.fmu.freeInstance()


def test_non_finite_measurement_is_an_error_status(fmus, tmp_path):
    ctl = Slave(fmus[0], tmp_path, "controller")
    ctl.fmu.setupExperiment(startTime=0.0)
    ctl.fmu.enterInitializationMode()
    ctl.set("xi", [0.0] * 6 + BENT)
    ctl.fmu.exitInitializationMode()
    ctl.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    before = ctl.get("tau_thr", 7)
    # The export layer already refuses a NaN at fmi2SetReal (error status);
    # the forces stay the last finite ones.
    with pytest.raises(Exception):
        ctl.set("xi", [0.0] * 6 + BENT[:3] + [math.nan] + BENT[4:])
    after = ctl.get("tau_thr", 7)
    assert np.all(np.isfinite(after))
    assert np.array_equal(before, after)
    ctl.fmu.freeInstance()
