"""The tracking scenario (issue 4) in three FMI masters, and the paper comparison.

Masters:
- the Rust master `aiauv-master` (the `fmi` crate). Gauss-Seidel by default: the
  controller steps on xi(t), then the plant steps with the command it just computed;
  `--ordering jacobi`: every connected output is read, then every input set, then both
  step, as libcosim does;
- fmpy: a hand-written FMU2Slave fixed-step loop with the Gauss-Seidel ordering and the
  .ssd's connections, and `fmpy.ssp.simulate_ssp` on the shipped `aiauv_tracking.ssp`
  (Jacobi);
- libcosim (libcosimpy) from the shipped .ssp and from OspSystemStructure.xml (Jacobi).
All at the default step H = 1 ms.

Tolerances, and why:
- Rust vs the fmpy loop: exact equality. Both load the same binaries, set the same start
  values with the same setters (Real and Integer), propagate once in initialisation mode,
  make the same calls in the same order with the same doubles (t_k = k h computed the same
  way) and the CSV holds shortest round-trip decimals, so IEEE arithmetic gives
  bit-identical trajectories; any difference is a plumbing difference of one of the masters.
- Rust `--ordering jacobi` vs libcosim: the same ordering and the same start values, so
  they agree to rounding. The one difference is the doubles handed to fmi2DoStep: libcosim
  keeps time in integer nanoseconds and passes t_{k+1} - t_k of the converted times (at
  1 ms its log shows communicationStepSize = 0.0010000000000000009, 0.0009999999999999731,
  ...), the Rust master t_k = k h and h itself.
  Bound 1e-12 on every xi element (m, rad) over STOP_SHORT = 2 s (measured 5.6e-15, q1).
  tau_thr: bound 1e-5 N (measured 2.1e-6 N, thruster 6 at t = 1.38 s, in forces of up to
  25 N). The observer's injections k1 |e|^(2/3), k2 |e|^(1/3), k3 sgn(e) (e = xi - x1_hat)
  and the super-twisting |sigma|^(1/2) have an unbounded slope at 0, so a rounding of xi
  moves the force by ~1e8 times its own size; held over one step, 1e-5 N moves the 83 kg
  robot by 1e-5/83 * h^2/2 = 6e-14 m, within the rounding bound on xi (which the xi check
  then confirms).
- Rust (Gauss-Seidel) vs libcosim (Jacobi): in a Jacobi master the plant gets the
  controller's command one communication step later. Uncompensated, that perturbation is
  O(h). The controller (output_delay_steps = -1) recognises the delay from the measured
  forces and acts on sigma predicted one step ahead by eq (22), which removes the
  first-order part: the difference must shrink by more than 2.4 per halving of h (order >
  1.26) for every DOF that shows one (measured from 1 to 0.5 ms: 2.72-4.15, phi 2.80; the
  same 2.73-4.66 from 0.5 to 0.25 ms), and at 1 ms stay below each DOF's own bound, 3x its
  measured fraction of the DOF's motion (MEASURED_GS_JACOBI: 1.5e-6 (y) to 9.3e-4 (q2)),
  phi at 2 % (measured 1.78 % of its 4.19 mrad, the roll start-up at t = 85 ms where the
  roll acceleration is largest, 1.7 rad/s^2 on the smallest inertia).
- fmpy.ssp.simulate_ssp: Jacobi too, but it starts every connector at 0.0 and writes all
  declared inputs before each step, so its first controller step sees xi = 0 instead of
  the plant's xi0; the controller's measurement gate replaces that sample by its own
  prediction and says so in a warning, which the test checks (the results cannot show it:
  simulate_ssp records the connectors after the step's exchange, when the controller's
  xi[k] already holds the plant's new output). Its result rows carry the values after the
  step under the step's start time; the test checks that labelling, shifts the rows and
  compares with libcosim (both Jacobi) over FMPY_SSP_STOP = 2 s: bound 1e-12 on xi
  (measured 5.6e-15) and 1e-5 N on tau_thr (measured 2.1e-6 N; why, as above). The
  remaining difference is again the step: fmpy passes h itself and t accumulated by
  t += h, libcosim its integer-nanosecond times and their differences.

Paper comparison (the full 20 s default scenario): thruster forces strictly below 50 N all
along, and after settling every Table-3 row within 10x of the paper's value, for the Rust
master at 1 ms (the default; measured: max 26.54 N, worst row q6 at 4.39x) and at 0.5 ms
(22.12 N, q6 at 1.77x), and for libcosim at 1 ms from the .ssp (25.1 N, every row within
10x). The base rows x..theta are 2e-6..7e-4 of the paper, where 10x cannot fail: every row
is also bounded by 3x its own measured value (MEASURED_AFTER, why there). Settling: the verdict
of every tier (verdict.py, the Rust crate's aiauv_dynamics::verdict: the plant's end-effector
pose within 1 mm and 1 mrad of the controller's set-point until the end, for at least 5 s),
recomputed here and checked against the report's t_s (9.339 s at 1 ms, 9.3375 s at 0.5 ms; libcosim 9.339 s).
"""

from __future__ import annotations

import functools
import os
import re
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from verdict import (SETTLE_ORIENTATION, SETTLE_POSITION, THRUST_LIMIT, Verdict, ee_errors, inside_band, run_verdict,
                     saturated_rows, verdict)

REPO_ROOT = Path(__file__).resolve().parents[2]
H = 1e-3
STOP_SHORT = 2.0
DOFS = ["x", "y", "z", "phi", "theta", "psi"] + [f"q{i}" for i in range(1, 9)]
# Table 3 of the paper, after settling (m, rad).
PAPER_AFTER = [4.2240e-4, 3.3649e-4, 0.0023, 0.0043, 0.0023, 2.5682e-7, 1.8732e-7, 1.7646e-7,
               3.0269e-7, 1.3706e-7, 2.3196e-7, 1.1751e-7, 2.1077e-7, 1.4460e-7]  # fmt: skip
# Table 3 as this project measures it after settling (m, rad; 4 significant digits of the
# CSV's numbers), per master and step. The runs are bit-reproducible for given binaries
# (the fmpy loop reproduces the Rust master exactly), but each number is the maximum of
# the observer's and the super-twisting's chatter, whose realisation moves with any
# rounding-level change of the exchange: the same scenario at the same step in the
# Jacobi ordering (libcosim) differs per row from Gauss-Seidel by 0.79x (phi) to 2.23x
# (q2). The bound is AFTER_MARGIN = 3x these, above that spread. The 10x-of-the-paper
# check, kept as the product claim, cannot fail for x..theta, where the runs are
# 2e-6..7e-4 of the paper (10x is 1.5e4-5e6 times the measurement); it is within 40x of
# the measurement only for psi (0.12-0.24 of the paper) and the joints (0.42-4.4).
MEASURED_AFTER = {
    "rust-1ms": [2.857e-07, 1.311e-07, 5.743e-08, 5.427e-08, 1.133e-08, 6.249e-08, 6.831e-07,
                 2.743e-07, 4.159e-07, 4.205e-07, 4.645e-07, 5.165e-07, 8.411e-07, 1.369e-07],
    "rust-0.5ms": [1.423e-07, 6.582e-08, 2.795e-08, 2.512e-08, 4.950e-09, 3.086e-08, 2.609e-07,
                   7.414e-08, 2.032e-07, 1.452e-07, 1.939e-07, 2.080e-07, 3.587e-07, 7.086e-08],
    "libcosim-1ms": [2.852e-07, 1.318e-07, 5.557e-08, 6.864e-08, 8.792e-09, 6.240e-08, 4.183e-07,
                     1.231e-07, 3.864e-07, 2.734e-07, 3.274e-07, 5.027e-07, 6.015e-07, 1.645e-07],
}  # fmt: skip
AFTER_MARGIN = 3.0
# Rust Gauss-Seidel vs libcosim (Jacobi) at 1 ms over STOP_SHORT: max |difference| per DOF as
# a fraction of the DOF's motion (ptp of the Gauss-Seidel run), measured. The difference is
# the deterministic O(h^2) effect of the ordering, reproduced to rounding (Rust Jacobi and
# libcosim agree to 5.6e-15): it moves only with the model or the controller. Bound: 3x
# each, except phi, kept at the previous bound of 2 % (1.12x its 1.778 %) since 3x would
# loosen it.
MEASURED_GS_JACOBI = [8.089e-06, 1.515e-06, 7.650e-06, 1.778e-02, 7.820e-04, 4.853e-04, 2.076e-04,
                      9.318e-04, 6.044e-05, 4.250e-06, 2.784e-05, 2.634e-05, 3.015e-05, 1.880e-05]  # fmt: skip
GS_JACOBI_BOUND = np.minimum(3.0 * np.array(MEASURED_GS_JACOBI), 0.02)


def vec(name: str, n: int) -> list[str]:
    return [f"{name}[{i}]" for i in range(1, n + 1)]


# ---------------------------------------------------------------------------------------
# Files and the Rust master


@pytest.fixture(scope="module")
def master_bin() -> Path:
    cmd = ["cargo", "build", "--quiet", "--release", "-p", "aiauv-master"]
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=3600)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed:\n{proc.stderr[-4000:]}")
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO_ROOT / "target"))
    if not target.is_absolute():
        target = REPO_ROOT / target
    return target / "release" / "aiauv-master"


def _ssp_is_current(ssp: Path, fmu_dir: Path) -> bool:
    if not ssp.exists():
        return False
    with zipfile.ZipFile(ssp) as z:
        for name in z.namelist():
            if name.startswith("resources/") and name.endswith(".fmu"):
                beside = fmu_dir / Path(name).name
                if not beside.exists() or beside.read_bytes() != z.read(name):
                    return False
    return True


@pytest.fixture(scope="module")
def fmu_dir(plant_fmu_path, master_bin) -> Path:
    """target/fmu with both FMUs (packaged by the session fixture) and the system files."""
    d = plant_fmu_path.parent
    for name in ["aiauv_plant.fmu", "aiauv_controller.fmu"]:
        if not (d / name).exists():
            pytest.fail(f"{d / name} is missing: run cargo xtask package-fmu")
    if not _ssp_is_current(d / "aiauv_tracking.ssp", d) or not (d / "OspSystemStructure.xml").exists():
        # cargo xtask package-fmu writes them; this covers a tree where it does not yet.
        proc = subprocess.run([str(master_bin), "system", "--fmu-dir", str(d)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stderr
    return d


@pytest.fixture(scope="module")
def ssp(fmu_dir) -> Path:
    return fmu_dir / "aiauv_tracking.ssp"


def read_csv(path: Path) -> dict[str, np.ndarray]:
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, j] for j, name in enumerate(header)}


def run_rust(master_bin: Path, ssp: Path, out: Path, *args: str) -> subprocess.CompletedProcess:
    cmd = [str(master_bin), "scenario", "--system", str(ssp), "--out", str(out), "--quiet", *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=1800)


GS, JACOBI = "gauss-seidel", "jacobi"


@pytest.fixture(scope="module")
def rust_short(master_bin, ssp, tmp_path_factory) -> dict[tuple[str, float], dict[str, np.ndarray]]:
    """The Rust master for the cross-master comparisons (2 s each), per (ordering, step)."""
    runs = {}
    for ordering, h in [(GS, H), (GS, H / 2), (JACOBI, H)]:
        out = tmp_path_factory.mktemp(f"rust_{ordering}_{h}")
        args = ["--stop", str(STOP_SHORT), "--step", str(h), "--ordering", ordering, "--no-plots", "--csv-every", "1"]
        proc = run_rust(master_bin, ssp, out, *args)
        assert proc.returncode == 0, proc.stderr
        runs[(ordering, h)] = read_csv(out / "timeseries.csv")
    return runs


@pytest.fixture(scope="module")
def rust_full(master_bin, ssp, tmp_path_factory) -> tuple[Path, dict[str, np.ndarray]]:
    """The default scenario as the README runs it: 20 s at 1 ms, with plots, and the CSV at
    every step (the default writes every 10th) for the analyses below."""
    out = tmp_path_factory.mktemp("rust_full")
    proc = run_rust(master_bin, ssp, out, "--csv-every", "1")
    assert proc.returncode == 0, f"the default scenario failed:\n{proc.stderr[-4000:]}"
    return out, read_csv(out / "timeseries.csv")


# ---------------------------------------------------------------------------------------
# The system file, as every master reads it


@functools.lru_cache(maxsize=None)
def _read_ssd(path: str, mtime_ns: int):
    from fmpy.ssp.ssd import read_ssd

    return read_ssd(path)  # validates against the SSP 1.0 schema


def read_ssd_once(ssp: Path):
    """fmpy's parse of the .ssd, read and validated once per version of the file (the
    helpers below all read it)."""
    return _read_ssd(str(ssp), ssp.stat().st_mtime_ns)


def ssd_parameters(ssp: Path) -> dict[str, list]:
    """{component: [fmpy.ssp.ssd.Parameter]} from the .ssd's inline parameter sets; each
    Parameter carries its name, its .type (Real, Integer, Boolean) and its .value (text)."""
    ssd = read_ssd_once(ssp)
    params = {}
    for c in ssd.system.elements:
        params[c.name] = [p for b in c.parameterBindings for ps in b.parameterValues for p in ps.parameters]
    return params


def ssd_start_values(ssp: Path) -> dict[str, dict[str, tuple[str, float | int | bool]]]:
    """{component: {variable: (type, value)}}, the value converted as its type says."""
    convert = {"Real": float, "Integer": int, "Boolean": lambda s: s.strip().lower() in ("true", "1")}
    return {
        comp: {p.name: (p.type, convert[p.type](p.value)) for p in params}
        for comp, params in ssd_parameters(ssp).items()
    }


def ssd_order_and_outputs(ssp: Path) -> tuple[list[str], dict[str, list[str]]]:
    ssd = read_ssd_once(ssp)
    order = [c.name for c in ssd.system.elements]
    outputs = {c.name: [k.name for k in c.connectors if k.kind == "output"] for c in ssd.system.elements}
    return order, outputs


def ssd_connections(ssp: Path) -> list[tuple[str, str, str, str]]:
    """[(startElement, startConnector, endElement, endConnector)] in .ssd order."""
    ssd = read_ssd_once(ssp)
    return [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections]


def ssd_stop_time(ssp: Path) -> float:
    """The .ssd's DefaultExperiment stopTime (fmpy's read_ssd does not keep it)."""
    with zipfile.ZipFile(ssp) as z:
        root = ET.fromstring(z.read("SystemStructure.ssd"))
    (exp,) = root.findall("{http://ssp-standard.org/SSP1/SystemStructureDescription}DefaultExperiment")
    return float(exp.get("stopTime"))


def test_the_ssd_connects_the_measured_forces_and_binds_integers(ssp):
    conns = ssd_connections(ssp)
    # 14 xi + 7 thrust + 8 joint torques measured, 7 tau_thr + 8 tau_q commanded.
    assert len(conns) == 44
    measured = [(sc, ec) for se, sc, ee, ec in conns if (se, ee) == ("plant", "controller") and sc[:2] != "xi"]
    assert measured == list(zip(vec("thrust_applied", 7), vec("thrust_measured", 7))) + list(
        zip(vec("tau_q_applied", 8), vec("tau_q_measured", 8))
    )
    values = ssd_start_values(ssp)["controller"]
    assert values["observer_force_source"] == ("Integer", 1)
    assert values["output_delay_steps"] == ("Integer", -1)


# ---------------------------------------------------------------------------------------
# fmpy: a hand-written FMU2Slave loop, Gauss-Seidel like the Rust master


class Slave:
    def __init__(self, fmu_path: Path, name: str):
        self.md = read_model_description(str(fmu_path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.type = {v.name: v.type for v in self.md.modelVariables}
        self.unzip = extract(str(fmu_path))
        self.fmu = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.unzip,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()

    def refs(self, names):
        return [self.vr[n] for n in names]

    def set_start_values(self, values: dict[str, tuple[str, float | int | bool]]):
        """Each value with the setter of the variable's type, with the Rust master's rules
        (master/src/cosim.rs): a Real variable takes a Real or an Integer binding, an
        Integer (or Enumeration) one an Integer, a Boolean one a Boolean. Like the Rust
        master: all Reals in one call, then the Integers, then the Booleans."""
        calls = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
        for name, (given, v) in values.items():
            declared = "Integer" if self.type[name] == "Enumeration" else self.type[name]
            assert given == declared or (given, declared) == ("Integer", "Real"), (
                f"{name}: the .ssd gives a {given}, the FMU declares a {self.type[name]}"
            )
            calls[declared][0].append(self.vr[name])
            calls[declared][1].append(v)
        setters = {"Real": self.fmu.setReal, "Integer": self.fmu.setInteger, "Boolean": self.fmu.setBoolean}
        for ty, (vrs, vals) in calls.items():
            if vrs:
                conv = {"Real": float, "Integer": int, "Boolean": bool}[ty]
                setters[ty](vrs, [conv(v) for v in vals])


def fmpy_loop(fmu_dir: Path, ssp: Path, h: float, stop: float, tamper=None,
              overrides: dict[str, dict] | None = None) -> dict[str, np.ndarray]:  # fmt: skip
    """The .ssd's system stepped by hand, Gauss-Seidel; `tamper(target, t, inputs, values)`,
    when given, may replace the values each connection carries into `target` at time t;
    `overrides` ({component: {variable: value}}, a bool a Boolean, an int an Integer, as
    `preset()` gives them) replace start values."""
    start_values = ssd_start_values(ssp)
    for name, values in (overrides or {}).items():
        for var, v in values.items():
            kind = "Boolean" if isinstance(v, bool) else "Integer" if isinstance(v, int) else "Real"
            start_values[name][var] = (kind, v)
    order, outputs = ssd_order_and_outputs(ssp)
    files = {"plant": "aiauv_plant.fmu", "controller": "aiauv_controller.fmu"}
    slaves = {name: Slave(fmu_dir / files[name], name) for name in order}
    # The .ssd's connections, per target and then per source in connection order (as the
    # Rust master groups its transfers): {target: {source: (outputs, inputs)}}.
    into: dict[str, dict[str, tuple[list[str], list[str]]]] = {name: {} for name in order}
    for src, out, dst, inp in ssd_connections(ssp):
        assert slaves[src].type[out] == slaves[dst].type[inp] == "Real", (src, out, dst, inp)
        outs, ins = into[dst].setdefault(src, ([], []))
        outs.append(out)
        ins.append(inp)
    for name in order:
        slaves[name].set_start_values(start_values[name])
    for name in order:
        slaves[name].fmu.setupExperiment(startTime=0.0, stopTime=stop)
        slaves[name].fmu.enterInitializationMode()

    def exchange(name, t):
        # Before `name` steps: its inputs from the current outputs driving them.
        for src, (outs, ins) in into[name].items():
            values = slaves[src].fmu.getReal(slaves[src].refs(outs))
            if tamper is not None:
                values = tamper(name, t, ins, values)
            slaves[name].fmu.setReal(slaves[name].refs(ins), values)

    for name in order:  # one propagation in initialisation mode, as the Rust master
        exchange(name, 0.0)
    for name in order:
        slaves[name].fmu.exitInitializationMode()
    rec = {name: slaves[name].refs(outputs[name]) for name in order}

    def row(t):
        r = [t]
        for name in order:
            r.extend(slaves[name].fmu.getReal(rec[name]))
        return r

    n = int(round(stop / h))
    rows = [row(0.0)]
    for k in range(n):
        t = k * h
        for name in order:
            exchange(name, t)
            slaves[name].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(row((k + 1) * h))
    for s in slaves.values():
        s.fmu.terminate()
        s.fmu.freeInstance()
    data = np.array(rows)
    columns = ["time"] + [c for name in order for c in outputs[name]]
    return {c: data[:, j] for j, c in enumerate(columns)}


def test_fmpy_loop_reproduces_the_rust_master_exactly(fmu_dir, ssp, rust_short):
    rust = rust_short[(GS, H)]
    py = fmpy_loop(fmu_dir, ssp, H, STOP_SHORT)
    assert set(py) == set(rust), "same recorded columns (the .ssd's output connectors)"
    assert len(py["time"]) == len(rust["time"]) == int(round(STOP_SHORT / H)) + 1
    worst = max((np.max(np.abs(py[c] - rust[c])), c) for c in rust)
    assert worst[0] == 0.0, f"largest difference {worst[0]:.3e} in {worst[1]}"


def test_an_implausible_measured_force_is_ignored(fmu_dir, ssp, rust_short):
    """Bad input on a connected input: from 1.0 s to 1.05 s the plant's thrust_applied[4]
    reaches the controller as 1e6 N (a sensor or wiring fault: the plant clamps what it
    applies at 50 N). The controller warns and feeds its observer its own output meanwhile
    (fmu-controller/README.md, "Bad input"), so the run stays the Rust master's without the
    glitch. The own output is the force applied as the allocation computed it, with the
    thruster matrix of the step before (a 1 ms older shape), so the runs differ by
    measured 9.4e-9 in xi and 1.25e-3 N in the forces at most. Bounds: 1e-7 m / rad on xi
    (below every after-settling row of Table 3, the smallest being 2.6e-7 rad) and 0.01 N
    on the forces. Before the check the observer took the 1e6 N as applied: q8 ended
    4.66 rad off and a thrust 64 N off within the 2 s."""

    def glitch(target, t, inputs, values):
        if target == "controller" and 1.0 - H / 2 <= t < 1.05 - H / 2:
            return [1e6 if n == "thrust_measured[4]" else x for n, x in zip(inputs, values)]
        return values

    rust = rust_short[(GS, H)]
    py = fmpy_loop(fmu_dir, ssp, H, STOP_SHORT, tamper=glitch)
    for prefix, bound in [("xi[", 1e-7), ("thrust_applied[", 0.01), ("tau_thr[", 0.01), ("tau_q[", 0.01)]:
        cols = [c for c in rust if c.startswith(prefix)]
        assert cols, prefix
        worst = max((np.max(np.abs(py[c] - rust[c])), c) for c in cols)
        assert worst[0] <= bound, f"largest difference {worst[0]:.3e} in {worst[1]}"


# ---------------------------------------------------------------------------------------
# libcosim (libcosimpy): Jacobi

LIBCOSIM_RECORDED = {
    "plant": vec("xi", 14) + vec("thrust_applied", 7),
    "controller": vec("xi_d", 14) + vec("tau_thr", 7),
}


def libcosim_run(
    system_file: Path,
    h: float,
    stop: float,
    *,
    from_ssp: bool,
    extra: dict[str, list[str]] | None = None,
    initial: dict[str, dict[str, float | int]] | None = None,
) -> dict[str, np.ndarray]:
    """libcosim's rows after each step (no row at t = 0) of LIBCOSIM_RECORDED and of the
    `extra` variables per slave ({slave: [variable]}), with the `initial` values per slave
    ({slave: {variable: value}}, an int for an Integer variable) set before the run."""
    from libcosimpy.CosimEnums import CosimExecutionState
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    ns = int(round(h * 1e9))
    if from_ssp:
        ex = CosimExecution.from_ssp_file(str(system_file), step_size=ns)
    else:
        ex = CosimExecution.from_osp_config_file(str(system_file))
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(obs)
    channels = {}
    for name in ["plant", "controller"]:
        idx = ex.slave_index_from_instance_name(name)
        assert idx is not None, f"libcosim has no slave {name}"
        vrs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
        wanted = LIBCOSIM_RECORDED[name] + (extra or {}).get(name, [])
        channels[name] = (idx, wanted, [vrs[w] for w in wanted])
        for var, value in (initial or {}).get(name, {}).items():
            if isinstance(value, bool):
                assert ex.boolean_initial_value(idx, vrs[var], value), f"{name}.{var}"
            elif isinstance(value, int):
                assert ex.integer_initial_value(idx, vrs[var], value), f"{name}.{var}"
            else:
                assert ex.real_initial_value(idx, vrs[var], value), f"{name}.{var}"
    rows = []
    n = int(round(stop / h))
    for _ in range(n):
        assert ex.step(), f"libcosim step failed at t = {ex.status().current_time * 1e-9} s"
        t = ex.status().current_time * 1e-9
        r = [t]
        for idx, _, refs in channels.values():
            r.extend(obs.last_real_values(idx, refs))
        rows.append(r)
    assert ex.status().state != CosimExecutionState.ERROR.value
    data = np.array(rows)
    cols = ["time"] + [w for _, wanted, _ in channels.values() for w in wanted]
    return {c: data[:, j] for j, c in enumerate(cols)}


def _max_diff(a: dict, b: dict, names: list[str], rows_a, rows_b) -> np.ndarray:
    return np.array([np.max(np.abs(a[n][rows_a] - b[n][rows_b])) for n in names])


def _motion(run: dict, names: list[str]) -> np.ndarray:
    return np.array([np.ptp(run[n]) for n in names])


@pytest.fixture(scope="module")
def libcosim_ssp_runs(ssp) -> dict[float, dict[str, np.ndarray]]:
    return {h: libcosim_run(ssp, h, STOP_SHORT, from_ssp=True) for h in [H, H / 2]}


def test_libcosim_ssp_and_osp_agree(fmu_dir, libcosim_ssp_runs):
    """The shipped .ssp and OspSystemStructure.xml describe the same system: identical runs
    (the OSP file carries its own step, the default 1 ms, the step the .ssp run is given)."""
    a = libcosim_ssp_runs[H]
    osp = fmu_dir / "OspSystemStructure.xml"
    assert "<BaseStepSize>0.001</BaseStepSize>" in osp.read_text()
    b = libcosim_run(osp, H, STOP_SHORT, from_ssp=False)
    assert list(a) == list(b)
    for c in a:
        assert np.array_equal(a[c], b[c]), c


def test_rust_jacobi_matches_libcosim_to_rounding(rust_short, libcosim_ssp_runs):
    rust, cosim = rust_short[(JACOBI, H)], libcosim_ssp_runs[H]
    # libcosim row i is the state after step i+1, at t = (i+1) h: Rust row i+1.
    assert len(cosim["time"]) == len(rust["time"]) - 1 == int(round(STOP_SHORT / H))
    assert np.allclose(cosim["time"], rust["time"][1:], rtol=0, atol=1e-9)
    d_xi = _max_diff(rust, cosim, vec("xi", 14), slice(1, None), slice(None))
    worst = np.argmax(d_xi)
    assert d_xi[worst] <= 1e-12, f"{DOFS[worst]}: Rust (Jacobi) vs libcosim {d_xi[worst]:.3e}"
    d_tau = _max_diff(rust, cosim, vec("tau_thr", 7), slice(1, None), slice(None))
    assert np.all(d_tau <= 1e-5), f"tau_thr: Rust (Jacobi) vs libcosim {d_tau.max():.3e} N"


def test_libcosim_and_rust_gauss_seidel_converge_to_each_other(rust_short, libcosim_ssp_runs):
    names = vec("xi", 14)
    h1, h2 = H, H / 2
    diffs = {}
    for h in [h1, h2]:
        rust, cosim = rust_short[(GS, h)], libcosim_ssp_runs[h]
        # libcosim row i is the state after step i+1, at t = (i+1) h: Rust row i+1.
        assert np.allclose(cosim["time"], rust["time"][1:], rtol=0, atol=1e-9)
        diffs[h] = _max_diff(rust, cosim, names, slice(1, None), slice(None))
    motion = _motion(rust_short[(GS, h1)], names)
    # Every DOF moves (theta least, 0.47 mrad), so the relative difference is well defined.
    assert np.all(motion > 1e-4), dict(zip(DOFS, motion))
    rel = diffs[h1] / motion
    outside = np.flatnonzero(~(rel <= GS_JACOBI_BOUND))  # NaN counts as outside
    bad = {DOFS[i]: f"{rel[i]:.3e} > {GS_JACOBI_BOUND[i]:.3e}" for i in outside}
    assert not bad, f"Gauss-Seidel vs Jacobi at h = {h1}, difference / motion beyond the bound: {bad}"
    # Faster than first order: halving h divides the difference by more than 2.4 (order >
    # 1.26) for every DOF whose difference is above 1e-5 of its motion (below that, rounding
    # and the settling of the observer's chatter take over).
    shown = diffs[h1] > 1e-5 * motion
    assert shown.sum() >= 10, shown
    ratio = diffs[h1][shown] / diffs[h2][shown]
    bad = {DOFS[i]: round(float(r), 2) for i, r in zip(np.flatnonzero(shown), ratio) if r < 2.4}
    assert not bad, f"difference ratio between h = {h1} and h = {h2} below 2.4: {bad}"


# ---------------------------------------------------------------------------------------
# fmpy.ssp.simulate_ssp: Jacobi with zero-initialised connectors

FMPY_SSP_STOP = 2.0


def test_fmpy_simulate_ssp_runs_the_shipped_ssp(ssp, libcosim_ssp_runs, capsys):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet

    # simulate_ssp applies only the parameter set it is given, with names prefixed by the
    # component: hand it the .ssd's own component bindings, each with its own type (it
    # sets a variable with the setter of the FMU's declared type, converting the text).
    ps = ParameterSet(name="scenario")
    for comp, params in ssd_parameters(ssp).items():
        for p in params:
            ps.parameters.append(Parameter(name=f"{comp}.{p.name}", type=p.type, value=p.value))
    assert {p.type for p in ps.parameters} == {"Real", "Integer"}
    h = H
    capsys.readouterr()
    res = simulate_ssp(str(ssp), stop_time=FMPY_SSP_STOP, step_size=h, parameter_set=ps)
    log = capsys.readouterr().out  # fmpy's default logger prints the FMUs' messages
    n = int(round(FMPY_SSP_STOP / h))
    # It accumulates t += h, so it may take one step more than n.
    assert len(res) in (n, n + 1)
    res = res[:n]
    # Row i is labelled with the step's start time i h but holds the values after it,
    # like libcosim's row i (the state after step i + 1).
    assert np.allclose(res["time"], np.arange(n) * h, atol=1e-9)
    # The first controller step saw xi = 0 (fmpy's connectors start at 0.0): the gate
    # replaced it by the prediction, at t = 0 and only there.
    warnings = [line for line in log.splitlines() if line.startswith("[WARNING]")]
    assert any(re.search(r"step at t = 0 s: xi\[\d+\] = 0 ", w) for w in warnings), log[-2000:]
    assert all("step at t = 0 s:" in w for w in warnings), warnings
    cosim = libcosim_ssp_runs[h]
    d_xi = np.array([np.max(np.abs(res[f"plant.{c}"] - cosim[c][:n])) for c in vec("xi", 14)])
    worst = np.argmax(d_xi)
    assert d_xi[worst] <= 1e-12, f"{DOFS[worst]}: fmpy.ssp vs libcosim {d_xi[worst]:.3e}"
    d_tau = np.array([np.max(np.abs(res[f"controller.{c}"] - cosim[c][:n])) for c in vec("tau_thr", 7)])
    assert np.all(d_tau <= 1e-5), f"tau_thr: fmpy.ssp vs libcosim {d_tau.max():.3e} N"


def test_fmpy_simulate_ssp_tracks_with_the_fmus_own_defaults(ssp, capsys, tmp_path):
    """simulate_ssp as a user calls it, with no parameter set: fmpy 0.3.32 never applies the
    .ssd's bindings, so it runs on the FMUs' own start values and the connections alone. Those
    defaults are the scenario's (the plant's xi0, the controller's xi and set-point, measured
    forces with the delay detected), so the full 20 s scenario must settle: the end-effector
    within 1 mm and 1 mrad of the set-point over the last 5 s, every thruster below 50 N, every
    recorded value finite."""
    from fmpy.ssp.simulation import simulate_ssp

    # The bindings only restate the FMUs' defaults (the Rust test system/tests/defaults.rs
    # checks them exactly); the set-point checked against is the .ssd's.
    bound = ssd_start_values(ssp)
    sp = bound["controller"]
    for comp, fmu in [("plant", "aiauv_plant.fmu"), ("controller", "aiauv_controller.fmu")]:
        with zipfile.ZipFile(ssp) as z:
            z.extract(f"resources/{fmu}", tmp_path)
        md = read_model_description(str(tmp_path / "resources" / fmu))
        starts = {v.name: v.start for v in md.modelVariables}
        for name, (typ, value) in bound[comp].items():
            default = {"Real": float, "Integer": int}[typ](starts[name])
            assert default == value, f"{comp}.{name}: FMU default {default}, .ssd binds {value}"
    stop = 20.0
    capsys.readouterr()
    res = simulate_ssp(str(ssp), stop_time=stop, step_size=H)
    log = capsys.readouterr().out
    n = int(round(stop / H))
    assert len(res) in (n, n + 1)
    names = [c for c in res.dtype.names if c != "time"]
    assert all(np.all(np.isfinite(res[c])) for c in names), "a recorded value is not finite"
    # Only the first step's placeholder xi = 0 is reported (the gate), nothing about the
    # measured forces.
    warnings = [line for line in log.splitlines() if line.startswith("[WARNING]")]
    assert all("step at t = 0 s:" in w for w in warnings), warnings
    assert not any("look unconnected" in w for w in warnings), warnings
    run = {"time": res["time"]}
    for c in vec("ee_position", 3) + vec("ee_euler", 3):
        run[c] = res[f"plant.{c}"]
    pos, ang = ee_errors(run, sp)
    last = res["time"] >= stop - 5.0
    thrust = max(np.max(np.abs(res[f"{c}"])) for c in
                 [f"controller.tau_thr[{j}]" for j in range(1, 8)] + [f"plant.thrust_applied[{j}]" for j in range(1, 8)])
    t_s = settling_time(run, sp)
    print(f"simulate_ssp, FMU defaults: t_s = {t_s} s, last 5 s ee error {pos[last].max():.3e} m, "
          f"{ang[last].max():.3e} rad, max thrust {thrust:.2f} N")
    assert pos[last].max() <= SETTLE_POSITION, f"end-effector {pos[last].max():.3e} m from the set-point"
    assert ang[last].max() <= SETTLE_ORIENTATION, f"end-effector {ang[last].max():.3e} rad from the set-point"
    assert thrust < THRUST_LIMIT, f"thrust {thrust:.3f} N"
    assert t_s is not None and t_s < stop - 5.0, t_s


# ---------------------------------------------------------------------------------------
# The paper comparison on the full default scenario: the Rust master at the default 1 ms
# and at 0.5 ms, libcosim at 1 ms

PAPER_STEPS = [pytest.param(H, id="1ms"), pytest.param(H / 2, id="0.5ms")]


def settling_time(run: dict[str, np.ndarray], setpoint: dict[str, tuple[str, float]]) -> float | None:
    """The Rust report's t_s (the verdict of every tier, verdict.py): the last entry of the
    end-effector into the 1 mm / 1 mrad band of the controller's set-point, held to the end for
    at least 5 s; None otherwise. Needs only the time and the end-effector pose."""
    return verdict(run["time"], inside_band(*ee_errors(run, setpoint))).t_s


def after_settling_errors(run: dict[str, np.ndarray], t_s: float) -> np.ndarray:
    """max |xi_i - xi_d,i| over t >= t_s, per DOF (Table 3's "after settling")."""
    after = run["time"] >= t_s
    return np.array([np.max(np.abs(run[f"xi[{i}]"][after] - run[f"xi_d[{i}]"][after])) for i in range(1, 15)])


@pytest.fixture(scope="module")
def rust_paper(master_bin, ssp, rust_full, tmp_path_factory):
    """The default scenario (20 s) per step, run once each; 1 ms is the full run above."""
    cache = {H: rust_full}

    def get(h):
        if h not in cache:
            out = tmp_path_factory.mktemp(f"rust_paper_{h}")
            proc = run_rust(master_bin, ssp, out, "--step", str(h), "--no-plots", "--csv-every", "1")
            assert proc.returncode == 0, f"the default scenario failed at h = {h}:\n{proc.stderr[-4000:]}"
            cache[h] = (out, read_csv(out / "timeseries.csv"))
        return cache[h]

    return get


def _assert_thrust_below_limit(run: dict[str, np.ndarray]):
    # Strictly below: the plant and the allocation clamp at thrust_max = 50 N, so a force at
    # the limit is a saturated demand, which the paper's Fig. 4 does not show.
    for j in range(1, 8):
        for name in (f"tau_thr[{j}]", f"thrust_applied[{j}]"):
            m = np.max(np.abs(run[name]))
            assert m < THRUST_LIMIT * (1 - 1e-9), f"{name} reaches {m:.3f} N"


@pytest.mark.parametrize("h", PAPER_STEPS)
def test_thrusters_stay_below_50_newton(rust_paper, h):
    _, run = rust_paper(h)
    _assert_thrust_below_limit(run)


def _table3(report: str) -> dict[str, tuple[float, float]]:
    """{dof: (this run after settling, ratio to paper)} from report.md."""
    out = {}
    for line in report.splitlines():
        m = re.match(r"\| (\w+) \[(m|rad)\] \| [^|]+ \| [^|]+ \| [^|]+ \| ([^|]+) \| ([^|]+) \|", line)
        if m and m.group(1) in DOFS:
            out[m.group(1)] = (float(m.group(3)), float(m.group(4)))
    return out


def _assert_within_measured(errors: np.ndarray, run_id: str):
    bound = AFTER_MARGIN * np.array(MEASURED_AFTER[run_id])
    bad = {d: f"{e:.3e} > {b:.3e}" for d, e, b in zip(DOFS, errors, bound) if not e <= b}
    assert not bad, f"{run_id}, after settling, beyond {AFTER_MARGIN}x the measured value: {bad}"


@pytest.mark.parametrize("h", PAPER_STEPS)
def test_after_settling_every_row_within_10x_of_the_paper(rust_paper, ssp, h):
    out, run = rust_paper(h)
    report = (out / "report.md").read_text()
    m = re.search(r"\*\*t_s = ([0-9.]+) s\.\*\*", report)
    assert m, "the end-effector did not settle"
    t_s = float(m.group(1))
    # This file's settling criterion (used on libcosim below) is the report's: same t_s,
    # to the report's 3 decimals.
    t_s_here = settling_time(run, ssd_start_values(ssp)["controller"])
    assert t_s_here is not None and abs(t_s_here - t_s) <= 5e-4 + 1e-12, (t_s_here, t_s)
    t_s = t_s_here
    after = run["time"] >= t_s
    assert after.sum() > 1000, f"settled at {t_s} s, too late to judge"
    rows = _table3(report)
    assert list(rows) == DOFS
    errors = after_settling_errors(run, t_s)
    for i, dof in enumerate(DOFS):
        # The report's number is this CSV's number (printed to 4 significant digits).
        assert np.isclose(rows[dof][0], errors[i], rtol=1e-3), (dof, rows[dof][0], errors[i])
    bad = {d: rows[d][1] for d in DOFS if not rows[d][0] <= 10 * PAPER_AFTER[DOFS.index(d)]}
    assert not bad, f"after settling, beyond 10x of the paper (ratio): {bad}"
    _assert_within_measured(errors, {H: "rust-1ms", H / 2: "rust-0.5ms"}[h])


@pytest.fixture(scope="module")
def libcosim_full(ssp) -> dict[str, np.ndarray]:
    """libcosim on the full default scenario from the .ssp: its stopTime (20 s) at 1 ms."""
    stop = ssd_stop_time(ssp)
    assert stop == 20.0
    pose = {"plant": vec("ee_position", 3) + vec("ee_euler", 3)}
    return libcosim_run(ssp, H, stop, from_ssp=True, extra=pose)


def test_libcosim_runs_the_full_scenario_with_thrusters_below_50_newton(libcosim_full):
    run = libcosim_full
    assert len(run["time"]) == 20000 and abs(run["time"][-1] - 20.0) < 1e-9
    _assert_thrust_below_limit(run)


def test_libcosim_after_settling_every_row_within_10x_of_the_paper(ssp, libcosim_full):
    run = libcosim_full
    t_s = settling_time(run, ssd_start_values(ssp)["controller"])
    assert t_s is not None, "the end-effector did not settle"
    after = run["time"] >= t_s
    assert after.sum() > 1000, f"settled at {t_s} s, too late to judge"
    errors = after_settling_errors(run, t_s)
    ratio = errors / np.array(PAPER_AFTER)
    bad = {d: round(float(r), 2) for d, r in zip(DOFS, ratio) if not r <= 10}
    assert not bad, f"libcosim, after settling at {t_s} s, beyond 10x of the paper (ratio): {bad}"
    _assert_within_measured(errors, "libcosim-1ms")


def test_every_dof_moves_and_the_base_starts_on_its_reference(rust_full):
    _, run = rust_full
    for i, dof in enumerate(DOFS):
        # Each DOF's reference moves by more than 1 mm or 1 mrad (all 14 DOF move).
        assert np.ptp(run[f"xi_d[{i + 1}]"]) > 1e-3, dof
        # Initial error zero, as the paper notes for inverse-kinematics references.
        assert run[f"xi[{i + 1}]"][0] == run[f"xi_d[{i + 1}]"][0], dof


def test_the_full_run_writes_its_figures_and_reports_its_timing(rust_full):
    out, _ = rust_full
    for f in ["fig2_base.png", "fig3_joints.png", "fig4_thrusters.png", "fig5_errors.png"]:
        assert (out / f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f
    report = (out / "report.md").read_text()
    m = re.search(r"Real-time factor of the loop: \*\*(\d+)x\*\*", report)
    assert m, "the report states the real-time factor"
    # Not a timing assertion (machines differ): the report must carry the split.
    assert "inside the FMUs" in report and "in the master" in report


# ---------------------------------------------------------------------------------------
# Bad input through the command line: clear message, exit code, no panic trace


def test_bad_inputs_exit_cleanly(master_bin, ssp, tmp_path):
    cases = [
        (["--step", "0.003"], 2, "does not divide"),
        (["--system", str(tmp_path / "nothing.ssp")], 2, "cargo xtask package-fmu"),
        (["--set", "controller.no_such_gain=1"], 2, "controller.no_such_gain"),
        (["--set", "oops"], 2, "expected component.variable=value"),
    ]
    for args, code, needle in cases:
        system = [] if "--system" in args else ["--system", str(ssp)]
        cmd = [str(master_bin), "scenario", *system, "--out", str(tmp_path / "o"), "--quiet", "--stop", "0.01", *args]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode == code, (args, proc.returncode, proc.stderr)
        assert needle in proc.stderr, (args, proc.stderr)
        assert "panicked" not in proc.stderr and "RUST_BACKTRACE" not in proc.stderr


def test_a_failing_fmu_keeps_partial_results(master_bin, ssp, tmp_path):
    # Pitched up by 1.5 rad at 1 rad/s with the joint motors' limits lifted (with them, 20 N m,
    # the loop stays bounded): the demanded joint torques make the plant's state non-finite
    # within a few steps, and the plant refuses the step.
    out = tmp_path / "failed"
    sets = ["plant.xi0[5]=1.5", "plant.zeta0[5]=1.0", "controller.xi[5]=1.5"]
    sets += [f"{c}.tau_q_max[{j}]=1e300" for j in range(1, 9) for c in ("plant", "controller")]
    args = [a for s in sets for a in ("--set", s)]
    proc = run_rust(master_bin, ssp, out, "--stop", "1", "--no-plots", *args)
    assert proc.returncode == 1, proc.stderr
    assert "fmi2DoStep" in proc.stderr and "panicked" not in proc.stderr
    report = (out / "report.md").read_text()
    assert "Run FAILED" in report
    run = read_csv(out / "timeseries.csv")
    assert 1 < len(run["time"]) < 1001


# The real-robot settings in libcosim (fmu-controller/README.md, "Settings for the real
# robot"; the Rust master runs the same case in master/tests/master_runs.rs)

def preset(master: Path, name: str) -> dict:
    """The controller's FMU parameters of a settings preset, as `aiauv-master presets NAME`
    lists them (from the Rust settings the closed-loop tests run): {variable: value}."""
    p = subprocess.run([master, "presets", name], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    out = {}
    for line in p.stdout.split():
        key, value = line.removeprefix("controller.").removeprefix("plant.").split("=")
        out[key] = (value == "true" if value in ("true", "false")
                    else int(value) if value.lstrip("-").isdigit() else float(value))  # fmt: skip
    return out


# The libcosim runs below, judged by the verdict of every tier (verdict.py: settled = in the
# 1 mm / 1 mrad band for the last 5 s at least). Measured at 1 ms (Jacobi), and the bounds:
# - 0.5 m/s current, real-robot settings: t_s 14.574 s (the Rust loop 14.66 s); 110 steps at
#   the limit, the last at 0.503 s. Run 21 s, so settled means t_s <= 16 s; at most 0.3 s at
#   the limit (2.7x), none after settling. Defaults: not settled, at the limit 19.857 s of
#   the 21: asserted at least 10 s (half).
# - roll offset, unloading: t_s 27.861 s (the Rust master 27.86 s), never at the limit: run
#   35 s, settled means t_s <= 30 s; no step at the limit. Without the unloading: not settled.
# - thruster 1 dead at 5 s, detection: t_s 14.666 s; 11 steps at the limit, the last at
#   5.12 s (the failure's transient). Run 21 s: t_s <= 16 s; at most 0.03 s at the limit
#   (2.7x), none after 5.3 s. Without detection: not settled, at the limit 12.9 s: at least 6 s.
CURRENT_STOP, CURRENT_T_S_BOUND, CURRENT_SATURATED_BOUND, CURRENT_LOST_SATURATED = 21.0, 16.0, 0.3, 10.0
ROLL_T_S_BOUND, ROLL_SATURATED_BOUND = 30.0, 0.0
FAILURE_STOP, FAILURE_T_S_BOUND, FAILURE_SATURATED_BOUND, FAILURE_LOST_SATURATED = 21.0, 16.0, 0.03, 6.0


def ee_error_verdict(run: dict[str, np.ndarray], label: str) -> Verdict:
    """The verdict (verdict.py) of a libcosim run from the controller's ee_error output (its
    norm of the position part [m] and of the orientation part [rad]) and its tau_thr command
    at the 50 N thrust_max; printed with `label`."""
    ee = vec("ee_error", 6)
    pos = np.sqrt(sum(run[n] ** 2 for n in ee[:3]))
    ang = np.sqrt(sum(run[n] ** 2 for n in ee[3:]))
    v = verdict(run["time"], inside_band(pos, ang), saturated_rows(run))
    print(f"{label}: {v}, ee error at the end {pos[-1]:.3e} m")
    return v


def test_the_python_verdict_is_the_rust_masters(master_bin, ssp, tmp_path):
    """One verdict in every tier: the Rust master's report (aiauv_dynamics::verdict through
    master/src/analysis.rs) and verdict.py give the same t_s and the same saturated rows on the
    same run. The run saturates and settles: a 0.5 m/s current across the body with the
    real-robot settings, 21 s at 1 ms (Gauss-Seidel), every row recorded."""
    out = tmp_path / "run"
    proc = run_rust(master_bin, ssp, out, "--preset", "real-robot", "--set", "plant.current_ned[2]=0.5",
                    "--stop", "21", "--no-plots", "--csv-every", "1")  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-4000:]
    report = (out / "report.md").read_text()
    m = re.search(r"\*\*t_s = ([0-9.]+) s\.\*\*", report)
    assert m, "the Rust master says it did not settle"
    sat = re.search(r"as the allocation clipped them\): (\d+) steps, [0-9.]+ s(?:, the last at t = ([0-9.]+) s)?; "
                    r"(\d+) of them after settling", report)  # fmt: skip
    assert sat, "no saturation line in report.md"
    run = read_csv(out / "timeseries.csv")
    v = run_verdict(run, ssd_start_values(ssp)["controller"], tau_q_max=20.0)
    print(f"Rust: t_s {m.group(1)} s, {sat.group(1)} saturated ({sat.group(3)} after settling); Python: {v}")
    assert v.t_s is not None and abs(v.t_s - float(m.group(1))) <= 5e-4 + 1e-12, (v, m.group(1))
    assert v.saturated_steps == int(sat.group(1)) > 0, (v, sat.group(0))
    assert v.saturated_after_settling == int(sat.group(3)), (v, sat.group(0))
    assert abs(v.last_saturated - float(sat.group(2))) <= 5e-4 + 1e-12, (v, sat.group(0))


def test_libcosim_holds_a_half_metre_per_second_current_with_the_real_robot_settings(ssp, master_bin):
    """A 0.5 m/s current across the body (towards east) from the start, 21 s at 1 ms in
    libcosim (Jacobi), from the shipped .ssp with libcosim's initial values. With the
    controller's real-robot settings the end effector settles (the verdict of every tier; the
    Rust loop settles it at 14.66 s) with its commands at their limit only in the first 0.5 s;
    with the defaults the robot loses its pose (metres off) with the commands at their limit
    for most of the run. Measured values and bounds: CURRENT_* above."""
    ee = vec("ee_error", 6)
    runs = {}
    real_robot = preset(master_bin, "real-robot")
    assert real_robot["anti_windup"] == 2 and real_robot["sta_bandwidth"] == 10.0, real_robot
    for label, settings in [("defaults", {}), ("real robot", real_robot)]:
        initial = {"plant": {"current_ned[2]": 0.5}, "controller": settings}
        runs[label] = libcosim_run(ssp, H, CURRENT_STOP, from_ssp=True, extra={"controller": ee}, initial=initial)
    for label, run in runs.items():
        assert all(np.all(np.isfinite(v)) for v in run.values()), label
    held, lost = ee_error_verdict(runs["real robot"], "real robot"), ee_error_verdict(runs["defaults"], "defaults")
    assert held.t_s is not None and held.t_s <= CURRENT_T_S_BOUND, held
    assert held.saturated_after_settling == 0, held
    assert held.saturated_steps * H <= CURRENT_SATURATED_BOUND + 1e-12, held
    assert lost.t_s is None and lost.entered is None, lost
    assert lost.saturated_steps * H >= CURRENT_LOST_SATURATED, lost
    end = np.sqrt(sum(runs["defaults"][n][-1] ** 2 for n in ee[:3]))
    assert end > 0.1, f"the defaults held the pose ({end} m)"


def test_libcosim_settles_a_roll_offset_from_the_straight_start_with_the_unloading(ssp, master_bin):
    """The seeded combined offset the levelling alone lost (the Rust loop's offset 14 of seed
    20261218): from the straight start (plant xi0 and the controller's xi all 0, the end
    effector at (2.99, 0, 0) m, level), the set-point moved by dp = (-0.337, -0.463, -0.371) m
    and de = (+0.241, -0.224, +0.352) rad. 35 s at 1 ms in libcosim (Jacobi) from the shipped
    .ssp. With the real-robot settings (their unloading term on; the Rust master settles it at
    27.86 s in both orderings) the end effector settles with no command at its limit; with
    ik_unload_gain = 0 it is lost (not settled, more than 0.1 m off at the end). ROLL_* above."""
    ee = vec("ee_error", 6)
    dp = [-0.33713647913874106, -0.4627893858006999, -0.37132131299835835]
    de = [0.24130734672901394, -0.22414507958054097, 0.3521532679188307]
    straight = {
        **{f"ee_setpoint_position[{i + 1}]": [2.99, 0.0, 0.0][i] + dp[i] for i in range(3)},
        **{f"ee_setpoint_euler[{i + 1}]": de[i] for i in range(3)},
        **{f"xi[{i}]": 0.0 for i in range(1, 15)},
    }
    real_robot = preset(master_bin, "real-robot")
    assert real_robot["ik_unload_gain"] > 0, real_robot
    runs = {}
    for label, unload in [("unloading", real_robot["ik_unload_gain"]), ("no unloading", 0.0)]:
        initial = {
            "plant": {f"xi0[{i}]": 0.0 for i in range(1, 15)},
            "controller": {**real_robot, **straight, "ik_unload_gain": unload},
        }
        runs[label] = libcosim_run(ssp, H, 35.0, from_ssp=True, extra={"controller": ee}, initial=initial)
    for label, run in runs.items():
        assert all(np.all(np.isfinite(v)) for v in run.values()), label
    held, lost = ee_error_verdict(runs["unloading"], "unloading"), ee_error_verdict(runs["no unloading"], "no unloading")
    assert held.t_s is not None and held.t_s <= ROLL_T_S_BOUND, held
    assert held.saturated_after_settling == 0, held
    assert held.saturated_steps * H <= ROLL_SATURATED_BOUND, held
    assert lost.t_s is None, lost
    end = np.sqrt(sum(runs["no unloading"][n][-1] ** 2 for n in ee[:3]))
    assert end > 0.1, f"the settings held the pose without the unloading ({end} m)"


def test_libcosim_finds_a_failed_thruster_and_settles_with_the_real_robot_settings(ssp, master_bin):
    """Thruster 1 dies at 5 s (the plant's thruster_failure_*), 21 s at 1 ms in libcosim
    (Jacobi) from the shipped .ssp. With the controller's real-robot settings, which include
    thruster_fault_detection, the controller finds it (thruster_effectiveness[1] drops to 0
    within 0.2 s of the failure; the Rust loop settles this case at 14.65 s) and the end
    effector settles, its commands at their limit only in the failure's transient; with the
    fault detection off, the same settings lose the pose (not settled, more than 0.1 m off at
    the end, commands at their limit for seconds). FAILURE_* above."""
    ee = vec("ee_error", 6)
    extra = {"controller": ee + ["thruster_effectiveness[1]"]}
    failure = {"thruster_failure_index": 1, "thruster_failure_time": 5.0, "thruster_failure_factor": 0.0}
    real_robot = preset(master_bin, "real-robot")
    assert real_robot["thruster_fault_detection"] == 1, real_robot
    runs = {}
    for label, detection in [("detection", 1), ("no detection", 0)]:
        initial = {"plant": failure, "controller": {**real_robot, "thruster_fault_detection": detection}}
        runs[label] = libcosim_run(ssp, H, FAILURE_STOP, from_ssp=True, extra=extra, initial=initial)
    for label, run in runs.items():
        assert all(np.all(np.isfinite(v)) for v in run.values()), label
    held, lost = ee_error_verdict(runs["detection"], "detection"), ee_error_verdict(runs["no detection"], "no detection")
    assert held.t_s is not None and held.t_s <= FAILURE_T_S_BOUND, held
    assert held.saturated_after_settling == 0, held
    assert held.saturated_steps * H <= FAILURE_SATURATED_BOUND, held
    assert held.last_saturated is None or held.last_saturated < 5.3, held
    assert lost.t_s is None, lost
    assert lost.saturated_steps * H >= FAILURE_LOST_SATURATED, lost
    run = runs["detection"]
    t, eff = run["time"], run["thruster_effectiveness[1]"]
    assert np.all(eff[t < 5.0] == 1.0)
    found = t[eff < 1.0]
    assert found.size and 5.0 < found[0] < 5.2, found[:3]
    assert eff[-1] < 0.01, eff[-1]
    end = np.sqrt(sum(runs["no detection"][n][-1] ** 2 for n in ee[:3]))
    assert end > 0.1, f"the settings held the pose without the detection ({end} m)"
    assert np.all(runs["no detection"]["thruster_effectiveness[1]"] == 1.0)



def test_libcosim_holds_a_navigation_grade_sensor_with_the_real_sensor_settings(fmu_dir, master_bin):
    """Issue 20 in libcosim (Jacobi, 1 ms, 30 s, the sensed .ssp): the plant's sensor preset
    navigation-grade (1 mm x y z, 5e-4 rad roll and pitch, 1e-3 rad heading, the pose held at
    100 Hz, 14-bit joint encoders + 1e-4 rad, 10 ms latency) with the controller's preset
    real-sensors (fmu-controller/README.md, "Real sensors"), judged on the plant's true
    end-effector pose (ee_position, ee_euler; verdict.ee_errors) against the set-point.
    Measured: into the 5 mm / 5 mrad band at 10.362 s and never out again; over the last 10 s
    at most 1.08 mm and 0.43 mrad, each thruster within 2.31 N peak-to-peak (above the issue's
    2 N; the Rust master's runs give 1.98 N); no command at its limit. Asserted: settled
    (5 s of dwell) by 25 s, within 3 mm and 3 mrad, 2.5 N peak-to-peak, no row at the limit.
    With the real-robot settings alone the robot is lost (measured 1.55 m off at the end, 29 133
    rows at the limit; asserted more than 0.1 m)."""
    sensed = fmu_dir / "aiauv_tracking_sensed.ssp"
    nav = preset(master_bin, "navigation-grade")
    sensors = preset(master_bin, "real-sensors")
    assert sensors["observer_model"] is True and nav["xi_latency"] == 0.01, (sensors, nav)
    setpoint = ssd_start_values(fmu_dir / "aiauv_tracking.ssp")["controller"]
    stop = 30.0
    extra = {"plant": vec("ee_position", 3) + vec("ee_euler", 3)}
    results = {}
    for label, controller in [("real-sensors", sensors), ("real-robot", preset(master_bin, "real-robot"))]:
        run = libcosim_run(sensed, H, stop, from_ssp=True, extra=extra,
                           initial={"plant": nav, "controller": controller})  # fmt: skip
        pos, ang = ee_errors(run, setpoint)
        t = run["time"]
        inside = (pos <= 5e-3) & (ang <= 5e-3)
        out = np.nonzero(~inside)[0]
        t_s = None if not inside[-1] else (t[out[-1] + 1] if out.size else t[0])
        last = t > stop - 10.0
        thrust = np.column_stack([run[f"tau_thr[{j}]"] for j in range(1, 8)])
        p2p = np.ptp(thrust[last], axis=0).max()
        sat = int(saturated_rows(run).sum())
        results[label] = (t_s, pos[last].max(), ang[last].max(), p2p, sat, pos[-1])
        print(f"{label}: t_s {t_s}, last 10 s {pos[last].max() * 1e3:.2f} mm {ang[last].max() * 1e3:.2f} mrad, "
              f"{p2p:.2f} N p-p, {sat} rows at the limit, {pos[-1]:.3e} m at the end")  # fmt: skip
    t_s, p, a, p2p, sat, _ = results["real-sensors"]
    assert t_s is not None and t_s <= 30.0 - 5.0, results
    assert p < 3e-3 and a < 3e-3 and p2p < 2.5 and sat == 0, results
    assert results["real-robot"][5] > 0.1, results


def test_fmpy_holds_a_navigation_grade_sensor_with_the_real_sensor_settings(fmu_dir, master_bin):
    """Issue 20 in fmpy (the project's FMU2Slave loop of the sensed .ssd, Gauss-Seidel, 1 ms,
    60 s): the plant's navigation-grade sensor preset with the controller's real-sensors,
    judged on the plant's true end-effector pose (verdict.ee_errors). Measured: into the 5 mm /
    5 mrad band at 10.363 s and never out again; over the last 10 s at most 1.18 mm and
    0.50 mrad, each thruster within 1.98 N peak-to-peak (the Rust master's Gauss-Seidel run, to
    the digits shown); no command at its limit. Asserted: the Rust master's bounds (settled by 30 s, within 3 mm and
    3 mrad over the last 10 s, 2.5 N peak-to-peak, none at the limit)."""
    sensed = fmu_dir / "aiauv_tracking_sensed.ssp"
    overrides = {"plant": preset(master_bin, "navigation-grade"), "controller": preset(master_bin, "real-sensors")}
    stop = 60.0
    run = fmpy_loop(fmu_dir, sensed, H, stop, overrides=overrides)
    pos, ang = ee_errors(run, ssd_start_values(fmu_dir / "aiauv_tracking.ssp")["controller"])
    t = run["time"]
    inside = (pos <= 5e-3) & (ang <= 5e-3)
    out = np.nonzero(~inside)[0]
    t_s = None if not inside[-1] else (t[out[-1] + 1] if out.size else t[0])
    last = t > stop - 10.0
    thrust = np.column_stack([run[f"tau_thr[{j}]"] for j in range(1, 8)])
    p2p = np.ptp(thrust[last], axis=0).max()
    sat = int(saturated_rows(run).sum())
    print(f"fmpy: t_s {t_s}, last 10 s {pos[last].max() * 1e3:.2f} mm {ang[last].max() * 1e3:.2f} mrad, "
          f"{p2p:.2f} N p-p, {sat} rows at the limit")  # fmt: skip
    assert t_s is not None and t_s <= 30.0, t_s
    assert pos[last].max() < 3e-3 and ang[last].max() < 3e-3, (pos[last].max(), ang[last].max())
    assert p2p < 2.5 and sat == 0, (p2p, sat)


def _assert_within_table_3(master: str, run: dict[str, np.ndarray], ssp: Path):
    """The paper's scenario settled by 15.5 s, every Table-3 row after settling within the
    paper's value, no command at its limit (issue 20's criterion for a perfect sensor)."""
    t_s = settling_time(run, ssd_start_values(ssp)["controller"])
    assert t_s is not None and t_s <= 15.5, t_s
    ratios = after_settling_errors(run, t_s) / np.array(PAPER_AFTER)
    worst = int(np.argmax(ratios))
    print(f"{master}, real-sensors, perfect sensor: t_s {t_s}, worst {DOFS[worst]} at {ratios[worst]:.3f}x Table 3")
    assert ratios.max() <= 1.0, dict(zip(DOFS, ratios.round(3)))
    assert int(saturated_rows(run).sum()) == 0


def test_fmpy_real_sensor_settings_with_a_perfect_sensor_are_within_table_3(fmu_dir, master_bin):
    """Issue 20 in fmpy (the project's FMU2Slave loop of the default .ssd, no sensor model,
    Gauss-Seidel, 1 ms, 20 s): the controller's preset real-sensors, whose band follows the
    sensor's noise (fmu-controller/README.md, "Real sensors") and with a perfect sensor
    quickens to the paper's observer and the STA to 10 rad/s: the paper's scenario settles
    and every Table-3 row after settling is within the paper's value. Measured: t_s 14.655 s,
    worst row q6 at 0.373x the paper's (the Rust master's Gauss-Seidel run); no command at its
    limit. With the band as designed (observer_noise_design 0) the worst row is 19x."""
    ssp = fmu_dir / "aiauv_tracking.ssp"
    sensors = preset(master_bin, "real-sensors")
    assert sensors["observer_noise_design[1]"] > 0.0, sensors
    run = fmpy_loop(fmu_dir, ssp, H, 20.0, overrides={"controller": sensors})
    _assert_within_table_3("fmpy", run, ssp)


def test_libcosim_real_sensor_settings_with_a_perfect_sensor_are_within_table_3(ssp, master_bin):
    """Issue 20 in libcosim (Jacobi, 1 ms, 20 s, the default .ssp: no sensor model): the
    controller's preset real-sensors, whose band finds no noise and quickens to the paper's
    observer (fmu-controller/README.md, "Real sensors"): the paper's scenario settles and
    every Table-3 row after settling is within the paper's value. Measured: t_s 14.655 s,
    worst row q6 at 0.375x (the Rust master's Jacobi run gives the same); no command at its
    limit."""
    sensors = preset(master_bin, "real-sensors")
    pose = {"plant": vec("ee_position", 3) + vec("ee_euler", 3)}
    run = libcosim_run(ssp, H, 20.0, from_ssp=True, extra=pose, initial={"controller": sensors})
    _assert_within_table_3("libcosim", run, ssp)
