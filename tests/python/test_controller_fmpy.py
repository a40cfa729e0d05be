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
    # A constant bent measurement: the controller runs, its outputs stay finite
    # and within the thrust limit.
    start = {f"xi[{i + 7}]": q for i, q in enumerate(BENT)}
    res = fmpy.simulate_fmu(str(fmus[0]), stop_time=0.5, step_size=1e-3, start_values=start,
                            output=[f"tau_thr[{i}]" for i in range(1, 8)] + ["tau_q[1]", "sigma[7]"])
    data = np.array([list(r) for r in res])
    assert np.all(np.isfinite(data))
    assert np.max(np.abs(data[:, 1:8])) <= 50.0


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
    max_thrust, err_late = 0.0, 0.0
    for k in range(10000):  # 10 s, Gauss-Seidel: controller first
        ctl.set("xi", plant.get("xi", 14))
        ctl.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        thr = ctl.get("tau_thr", 7)
        plant.set("tau_thr", thr)
        plant.set("tau_q", ctl.get("tau_q", 8))
        plant.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        max_thrust = max(max_thrust, float(np.max(np.abs(thr))))
        if k >= 8000:
            err_late = max(err_late, float(np.max(np.abs(plant.get("xi", 14) - ctl.get("xi_d", 14)))))
    ee_err = float(np.max(np.abs(ctl.get("ee_error", 6))))
    # The Rust closed-loop test measures ~3e-7 rad / ~1e-7 m after settling on
    # a similar scenario; 1e-4 leaves room for the different set-point.
    assert err_late < 1e-4, err_late
    assert max_thrust <= 50.0
    # 10 s: the head tip is within a few cm and still converging (0.36 m move).
    assert ee_err < 0.05, ee_err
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
