"""A thin fmpy driver for the packaged plant FMU `aiauv_plant` (FMI 2.0 Co-Simulation).

Used by the pytest fixtures (conftest.py) and by the crash-isolated child process of the
bad-input tests (bad_input_child.py). Names are FMI structured names, 1-based:
`xi[1]` is x, `zeta[1]` is u, `tau_thr[3]` is the port surge thruster.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping, Sequence

import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Slave

MODEL_IDENTIFIER = "aiauv_plant"


def vec(name: str, n: int) -> list[str]:
    """`vec("xi", 3)` -> ["xi[1]", "xi[2]", "xi[3]"]."""
    return [f"{name}[{i}]" for i in range(1, n + 1)]


# The plant's cases start straight and level at the origin unless a test gives xi0: the
# FMU's own default xi0 is the tracking scenario's bent start (aiauv_dynamics::scenario).
STRAIGHT = {name: 0.0 for name in vec("xi0", 14)}


@dataclass
class PlantFmu:
    """One extracted FMU: its model description and name -> variable lookup."""

    fmu_path: Path
    unzip_dir: Path
    md: object = field(init=False)
    variables: dict = field(init=False)

    def __post_init__(self) -> None:
        self.md = fmpy.read_model_description(str(self.fmu_path))
        self.variables = {v.name: v for v in self.md.modelVariables}

    def vr(self, names: str | Sequence[str]) -> list[int]:
        names = [names] if isinstance(names, str) else names
        return [self.variables[n].valueReference for n in names]

    def start(self, name: str) -> float:
        return float(self.variables[name].start)

    def instantiate(self, instance_name: str = "plant") -> FMU2Slave:
        fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=str(self.unzip_dir),
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        fmu.instantiate()
        return fmu

    def set_values(self, fmu: FMU2Slave, values: Mapping[str, float]) -> None:
        reals = {k: v for k, v in values.items() if self.variables[k].type == "Real"}
        ints = {k: v for k, v in values.items() if self.variables[k].type == "Integer"}
        if reals:
            fmu.setReal(self.vr(list(reals)), [float(v) for v in reals.values()])
        if ints:
            fmu.setInteger(self.vr(list(ints)), [int(v) for v in ints.values()])

    def start_instance(self, parameters: Mapping[str, float] = {}, t0: float = 0.0) -> FMU2Slave:
        """Instantiate, set parameters and initial inputs, initialise: ready for doStep.
        Starts straight (STRAIGHT) unless `parameters` give xi0."""
        fmu = self.instantiate()
        fmu.setupExperiment(startTime=t0)
        self.set_values(fmu, {**STRAIGHT, **parameters})
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        return fmu

    def run(
        self,
        parameters: Mapping[str, float],
        h: float,
        t_end: float,
        outputs: Sequence[str],
        inputs: Mapping[str, float] | Callable[[float, np.ndarray], Mapping[str, float]] = {},
    ) -> tuple[np.ndarray, np.ndarray]:
        """Fixed-step loop: inputs held over each step, either constant or computed by the
        master from t and the outputs at t (`inputs(t, y)`, y in the order of `outputs`),
        which closes a feedback loop the way a co-simulation master does.
        Returns (t, Y) with Y[k] the outputs at t[k], t[0] = 0 after initialisation."""
        fmu = self.start_instance(parameters)
        out_vr = self.vr(outputs)
        n = int(round(t_end / h))
        ts = np.empty(n + 1)
        ys = np.empty((n + 1, len(outputs)))
        try:
            ts[0], ys[0] = 0.0, fmu.getReal(out_vr)
            for k in range(n):
                t = k * h  # computed, not accumulated: the communication point is exact
                u = inputs(t, ys[k]) if callable(inputs) else inputs
                if u:
                    self.set_values(fmu, u)
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
                ts[k + 1], ys[k + 1] = (k + 1) * h, fmu.getReal(out_vr)
            fmu.terminate()
        finally:
            fmu.freeInstance()
        return ts, ys
