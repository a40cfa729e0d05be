"""The FMI 3.0 FMUs (target/fmu/3.0/) in fmpy: validation, and the paper's scenario through
the 3.0 pair against the 2.0 pair, to the bit.

Both pairs are built from the same model crates; the 3.0 layer only maps its arrays (eta1,
eta2, q, ...) onto the same values the 2.0 layer addresses one by one (xi[1] ..). The
scenario comes from the shipped 2.0 system (aiauv_tracking.ssp: start values, connections,
recorded outputs, in 2.0 names); for the 3.0 pair every 2.0 name is mapped to its array
element by the layout rule of fmi2-export/src/fmi3/layout.rs (the 3.0 variables after
`time` take the 2.0 scalars in table order, an array of n the next n), checked against
the element descriptions. Both orderings are run: Gauss-Seidel (the Rust master's, the
controller first) and Jacobi (every output read before any input is set).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

from test_scenario_masters import ssd_connections, ssd_order_and_outputs, ssd_start_values, ssd_stop_time

H = 1e-3
FILES = {"plant": "aiauv_plant.fmu", "controller": "aiauv_controller.fmu"}


@pytest.fixture(scope="module")
def fmu_dirs(plant_fmu_path) -> tuple[Path, Path]:
    d = plant_fmu_path.parent
    for name in FILES.values():
        for f in (d / name, d / "3.0" / name):
            if not f.exists():
                pytest.fail(f"{f} is missing: run cargo xtask package-fmu")
    return d, d / "3.0"


@pytest.fixture(scope="module")
def ssp(fmu_dirs) -> Path:
    return fmu_dirs[0] / "aiauv_tracking.ssp"


@pytest.mark.parametrize("name", sorted(FILES.values()))
def test_validate_fmu_reports_nothing(fmu_dirs, name):
    assert validate_fmu(str(fmu_dirs[1] / name)) == []


def element_map(md2, md3) -> dict[str, tuple[int, int, str]]:
    """{2.0 name: (3.0 value reference, element index, 3.0 type)}."""
    scalars = list(md2.modelVariables)
    out, k = {}, 0
    for v in md3.modelVariables:
        if v.causality == "independent":
            continue
        n = int(v.dimensions[0].start) if v.dimensions else 1
        for e in range(n):
            s = scalars[k + e]
            if v.dimensions:
                assert f"[{e + 1}] {s.description}" in v.description, (s.name, v.name)
            assert {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}[s.type] == v.type
            out[s.name] = (v.valueReference, e, v.type)
        k += n
    assert k == len(scalars)
    return out


class Slave2:
    def __init__(self, path: Path, name: str):
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)  # fmt: skip
        self.fmu.instantiate()

    def set(self, ty: str, names: list[str], values: list):
        setter = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean}[ty]
        setter([self.vr[n] for n in names], values)

    def get(self, names: list[str]) -> list[float]:
        return self.fmu.getReal([self.vr[n] for n in names])

    def init(self, stop: float):
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()

    def step(self, t: float, h: float):
        assert self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h) is None


class Slave3:
    """The 3.0 FMU addressed by 2.0 names: a setter writes whole arrays, the untouched
    elements at their current values (kept here, from the start values on)."""

    def __init__(self, path: Path, name: str, md2):
        self.md = read_model_description(str(path))
        self.map = element_map(md2, self.md)
        self.size = {v.valueReference: (int(v.dimensions[0].start) if v.dimensions else 1)
                     for v in self.md.modelVariables}  # fmt: skip
        conv = {"Float64": float, "Int32": int, "Boolean": lambda s: s == "true"}
        self.shadow = {}
        for v in self.md.modelVariables:
            if v.start is not None and v.type in conv:
                self.shadow[v.valueReference] = [conv[v.type](x) for x in str(v.start).split()]
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)  # fmt: skip
        self.fmu.instantiate()

    def set(self, ty: str, names: list[str], values: list):
        touched = []
        for n, x in zip(names, values):
            vr, e, _ = self.map[n]
            self.shadow[vr][e] = x
            if vr not in touched:
                touched.append(vr)
        flat = [x for vr in touched for x in self.shadow[vr]]
        setter = {"Real": self.fmu.setFloat64, "Integer": self.fmu.setInt32, "Boolean": self.fmu.setBoolean}[ty]
        setter(touched, flat)

    def get(self, names: list[str]) -> list[float]:
        vrs = sorted({self.map[n][0] for n in names})
        values = self.fmu.getFloat64(vrs, sum(self.size[v] for v in vrs))
        at, k = {}, 0
        for v in vrs:
            at[v] = k
            k += self.size[v]
        return [values[at[self.map[n][0]] + self.map[n][1]] for n in names]

    def init(self, stop: float):
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)

    def step(self, t: float, h: float):
        event, terminate, early, last = self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        assert (event, terminate, early, last) == (False, False, False, t + h)


def run(version: int, fmu_dir: Path, ssp: Path, ordering: str, stop: float) -> dict[str, np.ndarray]:
    start_values = ssd_start_values(ssp)
    order, outputs = ssd_order_and_outputs(ssp)
    if version == 2:
        slaves = {n: Slave2(fmu_dir / FILES[n], n) for n in order}
    else:
        md2 = {n: read_model_description(str(fmu_dir.parent / FILES[n])) for n in order}
        slaves = {n: Slave3(fmu_dir / FILES[n], n, md2[n]) for n in order}
    into: dict[str, dict[str, tuple[list[str], list[str]]]] = {n: {} for n in order}
    for src, out, dst, inp in ssd_connections(ssp):
        outs, ins = into[dst].setdefault(src, ([], []))
        outs.append(out)
        ins.append(inp)
    for n in order:  # per type, one call each, as the Rust master
        for ty in ["Real", "Integer", "Boolean"]:
            given = [(k, v) for k, (t, v) in start_values[n].items() if t == ty]
            if given:
                slaves[n].set(ty, [k for k, _ in given], [v for _, v in given])
    for n in order:
        slaves[n].init(stop)

    def read_inputs(name):
        return [(ins, slaves[src].get(outs)) for src, (outs, ins) in into[name].items()]

    def write_inputs(name, pending):
        for ins, values in pending:
            slaves[name].set("Real", ins, values)

    for n in order:
        write_inputs(n, read_inputs(n))
    for n in order:
        slaves[n].fmu.exitInitializationMode()

    def row(t):
        return [t] + [x for n in order for x in slaves[n].get(outputs[n])]

    rows = [row(0.0)]
    for k in range(int(round(stop / H))):
        t = k * H
        if ordering == "gauss-seidel":
            for n in order:
                write_inputs(n, read_inputs(n))
                slaves[n].step(t, H)
        else:
            pending = {n: read_inputs(n) for n in order}
            for n in order:
                write_inputs(n, pending[n])
                slaves[n].step(t, H)
        rows.append(row((k + 1) * H))
    for s in slaves.values():
        s.fmu.terminate()
        s.fmu.freeInstance()
    data = np.array(rows)
    columns = ["time"] + [c for n in order for c in outputs[n]]
    return {c: data[:, j] for j, c in enumerate(columns)}


@pytest.mark.parametrize("ordering", ["gauss-seidel", "jacobi"])
def test_the_fmi3_pair_gives_the_fmi2_time_series_to_the_bit(fmu_dirs, ssp, ordering):
    stop = ssd_stop_time(ssp)  # the whole scenario
    fmi2 = run(2, fmu_dirs[0], ssp, ordering, stop)
    fmi3 = run(3, fmu_dirs[1], ssp, ordering, stop)
    assert set(fmi2) == set(fmi3)
    assert len(fmi2["time"]) == int(round(stop / H)) + 1
    moved = max(np.ptp(fmi2[c]) for c in fmi2 if c.startswith("xi["))
    assert moved > 1e-3, "the scenario moves the vehicle"
    worst = max((np.max(np.abs(fmi2[c] - fmi3[c])), c) for c in fmi2)
    print(f"{ordering}: max |FMI 2.0 - FMI 3.0| = {worst[0]:.3e} ({worst[1]}) over {len(fmi2)} columns")
    for c in fmi2:
        assert np.array_equal(fmi2[c].view(np.uint64), fmi3[c].view(np.uint64)), c
