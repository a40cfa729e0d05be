"""The plant's measured configuration `xi_measured` and the sensed system variant, in fmpy.

- The packaged plant FMU alone (a hand-written FMU2Slave loop, plant_fmu.PlantFmu): with the
  default parameters `xi_measured == xi` bit for bit; with noise on, `xi_measured - xi` has
  the configured mean (the bias) and standard deviation in every DOF.
- The shipped `aiauv_tracking_sensed.ssp` (controller.xi <- plant.xi_measured) in
  `fmpy.ssp.simulate_ssp`: without noise it is the default system's run bit for bit; with
  0.5 mm / 0.5 mrad of noise on every element of xi it stays finite and close to the
  noise-free run over a short horizon (bounds from the measured run, see the test).
- libcosim (libcosimpy) loads `OspSystemStructure_sensed.xml` by its path and the sensed
  .ssp; without noise both run like the default OspSystemStructure.xml, bit for bit.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np
import pytest

from plant_fmu import vec
from verdict import saturated_rows

XI, XI_MEASURED = vec("xi", 14), vec("xi_measured", 14)
DOFS = ["x", "y", "z", "phi", "theta", "psi"] + [f"q{j}" for j in range(1, 9)]


def test_default_measurement_is_xi_bit_for_bit(plant):
    """The default noise parameters (all 0) leave xi exactly as it is."""
    u = {name: 3.0 for name in vec("tau_thr", 7)} | {name: 0.5 for name in vec("tau_q", 8)}
    _, y = plant.run({}, 0.01, 1.0, XI + XI_MEASURED, u)
    xi, measured = y[:, :14], y[:, 14:]
    assert np.array_equal(xi.view(np.uint64), measured.view(np.uint64))
    assert np.ptp(xi, axis=0).max() > 1e-3, "xi moves"


def test_measured_xi_has_the_configured_noise_statistics(plant):
    """N = 20000 samples (1 ms steps, the start sample included) of e = xi_measured - xi
    with per-DOF standard deviations s_i (0.5 .. 4 mm / mrad) and biases b_i. For Gaussian
    noise the sample mean has standard error s_i / sqrt(N) and the sample standard deviation
    s_i / sqrt(2 (N - 1)); each is asserted within 5 of its standard errors (a correct
    generator exceeds that with probability 5.7e-7 per check). The seed is fixed, so the
    test is deterministic; a second run with the same seed gives the same samples."""
    n_steps = 19_999
    std = np.array([1, 2, 3, 1, 2, 3, 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4]) * 1e-3
    bias = np.array([0.01 * i if i % 3 else 0.0 for i in range(14)])
    p = {f"xi_noise_std[{i + 1}]": std[i] for i in range(14)}
    p |= {f"xi_bias[{i + 1}]": bias[i] for i in range(14)}
    p["noise_seed"] = 20261217
    u = {name: 2.0 for name in vec("tau_thr", 7)}
    _, y = plant.run(p, 0.001, n_steps * 0.001, XI + XI_MEASURED, u)
    e = y[:, 14:] - y[:, :14]
    n = e.shape[0]
    assert n == n_steps + 1
    mean, s = e.mean(axis=0), e.std(axis=0, ddof=1)
    se_mean, se_std = std / np.sqrt(n), std / np.sqrt(2 * (n - 1))
    for i in range(14):
        print(f"{DOFS[i]}: mean - bias {(mean[i] - bias[i]) / se_mean[i]:+.2f} SE, "
              f"std {s[i]:.4e} vs {std[i]:.1e} ({(s[i] - std[i]) / se_std[i]:+.2f} SE)")
    assert np.all(np.abs(mean - bias) <= 5 * se_mean), (mean - bias) / se_mean
    assert np.all(np.abs(s - std) <= 5 * se_std), (s - std) / se_std
    # Same seed, same samples (a shorter run is a prefix of the longer one).
    _, y2 = plant.run(p, 0.001, 0.2, XI + XI_MEASURED, u)
    assert np.array_equal(y2, y[: y2.shape[0]])


def test_held_samples_and_latency_on_the_packaged_plant(plant):
    """The packaged plant with `xi_sample_period` and `xi_latency` set through fmpy, 1 ms
    steps, 0.3 s, the robot moving: the pose (xi[1..6]) held at 100 Hz and joint 1 (xi[7]) at
    50 Hz are the true xi of their last sample point (steps 0, 10, 20, ... and 0, 20, 40, ...)
    15 steps (xi_latency = 15 ms) before it, bit for bit; the joints sampled every step are
    xi of 15 steps ago; before 15 ms the start state. Then the drift, with the packaged
    plant: xi_measured - xi is never 0 and moves slowly (correlation time 30 s)."""
    h, n, delay = 1e-3, 300, 15
    p = {f"xi_sample_period[{i}]": 0.01 for i in range(1, 7)}
    p |= {"xi_sample_period[7]": 0.02, "xi_latency": delay * h}
    u = {name: 3.0 for name in vec("tau_thr", 7)} | {name: 0.5 for name in vec("tau_q", 8)}
    _, y = plant.run(p, h, n * h, XI + XI_MEASURED, u)
    xi, measured = y[:, :14], y[:, 14:]
    assert xi.shape[0] == n + 1
    for k in range(n + 1):
        for i in range(14):
            period = 10 if i < 6 else 20 if i == 6 else 1
            sampled = k - k % period
            d = max(sampled - delay, 0)
            assert measured[k, i].view(np.uint64) == xi[d, i].view(np.uint64), (k, i)
    # Held: the pose changes only at the sample points, the other joints at every step.
    changes = np.nonzero(np.any(np.diff(measured[:, :6], axis=0) != 0, axis=1))[0] + 1
    assert set(changes) <= set(range(0, n + 1, 10)) and len(changes) >= 25, changes
    assert np.all(np.diff(measured[delay:, 7]) != 0)
    # The drift on the packaged plant: seeded, slow against the 1 ms step.
    q = {f"xi_drift_std[{i}]": 5e-3 for i in range(1, 15)} | {"xi_drift_time": 30.0}
    _, y = plant.run(q, h, 0.1, XI + XI_MEASURED, u)
    e = y[:, 14:] - y[:, :14]
    assert np.all(e != 0)
    assert np.abs(np.diff(e, axis=0)).max() < 5e-3 * 0.05, "moves by far less than its std per step"


# ---------------------------------------------------------------------------------------
# The sensed system variant in fmpy.ssp.simulate_ssp

SSP_STOP = 2.0
# Rows of the noisy 2 s sensed loop with a command at thrust_max: 1965 measured (seed 7),
# bounded at half.
SAT_NOISY_MIN = 980
H = 1e-3
NOISE = 5e-4  # 0.5 mm on x, y, z; 0.5 mrad on the angles and joints


def _ssd_parameter_set(ssp: Path, extra: dict[str, tuple[str, str]]):
    """fmpy's ParameterSet of the .ssd's own bindings (simulate_ssp applies only the set it
    is given, names prefixed by the component) plus `extra` {"plant.name": (type, text)}."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    ssd = read_ssd(str(ssp))
    ps = ParameterSet(name="scenario")
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for values in b.parameterValues:
                for p in values.parameters:
                    ps.parameters.append(Parameter(name=f"{c.name}.{p.name}", type=p.type, value=p.value))
    for name, (typ, value) in extra.items():
        ps.parameters.append(Parameter(name=name, type=typ, value=value))
    return ps


@pytest.fixture(scope="module")
def sensed_ssp(plant_fmu_path) -> Path:
    d = plant_fmu_path.parent
    ssp = d / "aiauv_tracking_sensed.ssp"
    if not ssp.exists():
        pytest.fail(f"{ssp} is missing: cargo xtask package-fmu writes it beside the FMUs")
    # It embeds the FMUs packaged beside it.
    with zipfile.ZipFile(ssp) as z:
        for fmu in ["aiauv_plant.fmu", "aiauv_controller.fmu"]:
            assert z.read(f"resources/{fmu}") == (d / fmu).read_bytes(), f"{ssp} holds a stale {fmu}"
    return ssp


def _simulate(ssp: Path, stop: float, extra: dict[str, tuple[str, str]] = {}):
    from fmpy.ssp.simulation import simulate_ssp

    res = simulate_ssp(str(ssp), stop_time=stop, step_size=H, parameter_set=_ssd_parameter_set(ssp, extra))
    n = int(round(stop / H))
    assert len(res) in (n, n + 1)  # it accumulates t += h
    return res[:n]


def test_sensed_ssp_without_noise_is_the_default_system(sensed_ssp):
    """xi_measured == xi bit for bit with the default noise parameters, so the sensed loop
    is the default loop exactly."""
    default = sensed_ssp.parent / "aiauv_tracking.ssp"
    a = _simulate(default, 0.3)
    b = _simulate(sensed_ssp, 0.3)
    for name in [f"plant.{c}" for c in XI + vec("ee_position", 3)] + [f"controller.{c}" for c in vec("tau_thr", 7)]:
        assert np.array_equal(a[name], b[name]), name
    assert np.array_equal(b["plant.xi_measured[3]"], b["plant.xi[3]"])


def test_sensed_ssp_with_small_noise_stays_finite_and_bounded(sensed_ssp, capsys):
    """The closed loop with 0.5 mm / 0.5 mrad of white noise on every element of the
    measurement (seed 7), 2 s at 1 ms in simulate_ssp (Jacobi), against the same loop without
    noise. The controller as it is does not track with this noise: its observer's
    injections have an unbounded slope at zero error, and the loop leaves the set-point after
    about 0.2 s (5 cm / 50 mrad from the noise-free run at t = 0.18 s here;
    system/tests/sensed_loop.rs maps it: exact and 1e-10 track, 1e-8 and more do not). What
    is asserted is what was measured, so it says the failure is clean and bounded over this
    horizon, not that it tracks:
    - every recorded value finite; the measurement noise as configured (its standard
      deviation over the 14 x 2000 samples within 5 standard errors, NOISE / sqrt(2 (n - 1)));
    - the loss asserted: 5 cm / 50 mrad away from the noise-free run by 0.5 s (measured
      0.18 s), the commands at thrust_max (the allocation clipped them; the verdict of every
      tier, verdict.py) on at least SAT_NOISY_MIN rows, on none without the noise;
    - the true xi within 3x the deviation from the noise-free run measured with this seed and
      binary (the run is deterministic): base position 0.0652 m, base angles 0.230 rad,
      joints 1.515 rad (q7), measured; bounds 0.2 m, 0.7 rad, 4.5 rad."""
    extra = {f"plant.xi_noise_std[{i}]": ("Real", repr(NOISE)) for i in range(1, 15)}
    extra["plant.noise_seed"] = ("Integer", "7")
    capsys.readouterr()
    noisy = _simulate(sensed_ssp, SSP_STOP, extra)
    clean = _simulate(sensed_ssp, SSP_STOP)
    capsys.readouterr()
    names = [c for c in noisy.dtype.names if c != "time"]
    assert all(np.all(np.isfinite(noisy[c])) for c in names), "a recorded value is not finite"
    e = np.column_stack([noisy[f"plant.xi_measured[{i}]"] - noisy[f"plant.xi[{i}]"] for i in range(1, 15)])
    n = e.size
    s = e.std(ddof=1)
    assert abs(s - NOISE) <= 5 * NOISE / np.sqrt(2 * (n - 1)), s
    command = np.column_stack([noisy[f"controller.tau_thr[{j}]"] for j in range(1, 8)])
    run = {f"tau_thr[{j}]": noisy[f"controller.tau_thr[{j}]"] for j in range(1, 8)}
    sat_noisy, sat_clean = saturated_rows(run).sum(), saturated_rows(
        {k: clean[f"controller.{k}"] for k in run}).sum()
    dev = np.array([np.abs(noisy[f"plant.xi[{i}]"] - clean[f"plant.xi[{i}]"]).max() for i in range(1, 15)])
    away = np.array([np.abs(noisy[f"plant.xi[{i}]"] - clean[f"plant.xi[{i}]"]) for i in range(1, 15)]).max(axis=0)
    first = np.argmax(away > 0.05) if np.any(away > 0.05) else None
    with capsys.disabled():
        print(f"\nsensed loop, {NOISE} noise, {SSP_STOP} s: |xi - xi_clean| max per DOF "
              f"{np.array2string(dev, precision=3)}; first 5 cm / 50 mrad away at "
              f"t = {None if first is None else noisy['time'][first]} s; max |tau_thr| {np.abs(command).max():.2f} N; "
              f"rows with a command at thrust_max: {sat_noisy} noisy, {sat_clean} clean")
    assert first is not None and noisy["time"][first] <= 0.5, "the loop did not leave the set-point early"
    assert sat_clean == 0 and sat_noisy >= SAT_NOISY_MIN, (sat_noisy, sat_clean)
    for group, sl, bound in [("base position", slice(0, 3), 0.2), ("base angles", slice(3, 6), 0.7),
                             ("joints", slice(6, 14), 4.5)]:  # fmt: skip
        worst = sl.start + int(np.argmax(dev[sl]))
        assert dev[sl].max() <= bound, f"{group}: {DOFS[worst]} {dev[worst]:.3e} > {bound}"


def _libcosim_xi(system_file: Path, from_ssp: bool, steps: int) -> np.ndarray:
    """libcosim's plant xi after each of `steps` 1 ms steps."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    if from_ssp:
        ex = CosimExecution.from_ssp_file(str(system_file), step_size=int(round(H * 1e9)))
    else:
        ex = CosimExecution.from_osp_config_file(str(system_file))
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(obs)
    idx = ex.slave_index_from_instance_name("plant")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(idx)}
    xi_refs = [refs[n] for n in XI]
    rows = []
    for _ in range(steps):
        assert ex.step()
        rows.append(obs.last_real_values(idx, xi_refs))
    return np.array(rows)


def test_libcosim_loads_the_sensed_files_by_their_paths(sensed_ssp):
    """libcosim reads OspSystemStructure_sensed.xml (a file name other than its default) and
    the sensed .ssp, and without noise both run like the default OspSystemStructure.xml, bit
    for bit, over 0.2 s."""
    d = sensed_ssp.parent
    default = _libcosim_xi(d / "OspSystemStructure.xml", False, 200)
    osp = _libcosim_xi(d / "OspSystemStructure_sensed.xml", False, 200)
    ssp = _libcosim_xi(sensed_ssp, True, 200)
    assert np.ptp(default, axis=0).max() > 1e-4, "the robot moves"
    assert np.array_equal(osp, default)
    assert np.array_equal(ssp, default)
