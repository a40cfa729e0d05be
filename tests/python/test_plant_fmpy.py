"""The packaged plant FMU (target/fmu/aiauv_plant.fmu) in fmpy 0.3.32.

Interface, physics and robustness, through the FMI API only: nothing here links against
the Rust crates, so these tests see what any FMI master sees. Expected numbers come from
the plant model of dynamics/README.md (geometry, thrusters, parameters), written out below,
not from the FMU.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import fmpy
from fmpy.validation import validate_fmu
import numpy as np
import pinocchio as pin
import pytest

import aiauv_pinocchio as ap
from plant_fmu import MODEL_IDENTIFIER, STRAIGHT, vec

HERE = Path(__file__).resolve().parent

# --- the documented plant model (dynamics/README.md) -------------------------------------------
RHO = 1025.0
GRAVITY = 9.81
RADIUS = 0.085
LINK_LENGTH = [0.620, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.370]
LINK_VOLUME = [0.0143, 0.0060, 0.0127, 0.0060, 0.0098, 0.0060, 0.0127, 0.0060, 0.0078]
ADDED_MASS_AXIAL = 0.1  # alpha
SKIN_FRICTION_CF = 0.004
AXIAL_FORM_CD = 0.2
THRUST_MAX = 50.0
TAU_Q_MAX = 20.0  # joint motor limit, every joint (dynamics/README.md, "Joint torque limit")
M_TOTAL = RHO * sum(LINK_VOLUME)  # neutrally buoyant modules, ~83.3 kg
M_AXIAL_ADDED = ADDED_MASS_AXIAL * RHO * math.pi * RADIUS**2 * sum(LINK_LENGTH)  # ~7.7 kg

DISSIPATIVE = [
    "drag_cross_cd", "drag_cross_linear", "skin_friction_cf", "axial_form_cd",
    "roll_damping_quadratic", "roll_damping_linear",
]  # fmt: skip
XI, ZETA = vec("xi", 14), vec("zeta", 14)


def state_params(xi0=None, zeta0=None) -> dict[str, float]:
    p = {}
    for names, values in ((vec("xi0", 14), xi0), (vec("zeta0", 14), zeta0)):
        if values is not None:
            p.update(zip(names, map(float, values)))
    return p


# --- interface -----------------------------------------------------------------------------


def test_fmpy_validate_reports_no_problems(plant_fmu_path):
    problems = validate_fmu(str(plant_fmu_path))
    assert problems == [], "\n".join(problems)


def test_interface_matches_the_contract(plant):
    md = plant.md
    assert md.fmiVersion == "2.0"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == MODEL_IDENTIFIER
    assert (plant.unzip_dir / "binaries" / "linux64" / f"{MODEL_IDENTIFIER}.so").is_file()
    expected = {
        "input": vec("tau_thr", 7) + vec("tau_q", 8) + vec("current_ned", 3),
        "output": XI + ZETA + vec("ee_position", 3) + vec("ee_euler", 3)
        + vec("thrust_applied", 7) + vec("tau_q_applied", 8) + ["energy", "energy_relative"],
        "parameter": vec("xi0", 14) + vec("zeta0", 14) + vec("link_length", 9)
        + vec("link_volume", 9)
        + ["rho", "gravity", "radius", "buoyancy_ratio", "cg_below_cb", "added_mass_axial",
           "added_mass_ca", *DISSIPATIVE, "thrust_max", "thruster_time_constant",
           "dt_internal", "quadrature_points"] + vec("tau_q_max", 8),
    }  # fmt: skip
    for causality, names in expected.items():
        for name in names:
            assert name in plant.variables, f"missing variable {name}"
            v = plant.variables[name]
            assert v.causality == causality, f"{name}: causality {v.causality}"
            assert v.description, f"{name} has no description"
            if causality != "output":
                assert v.start is not None, f"{name} has no start value"
    assert plant.variables["quadrature_points"].type == "Integer"
    for name in ["tau_thr[1]", "tau_q[1]", "current_ned[1]", "xi[1]", "xi[4]", "energy"]:
        assert plant.variables[name].unit, f"{name} has no unit"


def test_default_parameters_are_documented(plant):
    """The physics tests below compute their expectations from dynamics/README.md: the FMU's
    defaults must be those numbers (1e-12: they are the same decimals)."""
    for name, value in [
        *zip(vec("link_length", 9), LINK_LENGTH),
        *zip(vec("link_volume", 9), LINK_VOLUME),
        ("rho", RHO), ("gravity", GRAVITY), ("radius", RADIUS), ("buoyancy_ratio", 1.0),
        ("added_mass_axial", ADDED_MASS_AXIAL), ("skin_friction_cf", SKIN_FRICTION_CF),
        ("axial_form_cd", AXIAL_FORM_CD), ("thrust_max", THRUST_MAX),
        ("thruster_time_constant", 0.0), *zip(vec("tau_q_max", 8), [TAU_Q_MAX] * 8),
    ]:  # fmt: skip
        assert plant.start(name) == pytest.approx(value, rel=1e-12), name


# --- the fixed-step loop ---------------------------------------------------------------------

ALL_OUTPUTS = (
    XI + ZETA + vec("ee_position", 3) + vec("ee_euler", 3) + vec("thrust_applied", 7) + ["energy"]
)


def _manoeuvre(t: float, _y=None) -> dict[str, float]:
    """Thrusters and joint torques that excite all 14 DOF (smooth, bounded, deterministic)."""
    u = {f"tau_thr[{j}]": 15.0 * math.sin(0.7 * t + j) for j in range(1, 8)}
    u.update({f"tau_q[{i}]": 2.0 * math.cos(0.9 * t + 0.5 * i) for i in range(1, 9)})
    return u


@pytest.mark.parametrize("h", [0.001, 0.01])
def test_fixed_step_loop_runs_with_finite_outputs(plant, h):
    t, y = plant.run({"dt_internal": 0.001}, h, 2.0, ALL_OUTPUTS, _manoeuvre)
    assert np.all(np.isfinite(y))
    # Something happened: the base moved and the joints bent (a frozen FMU would pass the
    # finiteness check).
    assert np.abs(y[-1, :3] - y[0, :3]).max() > 1e-3
    assert np.abs(y[-1, 6:14]).max() > 1e-3


def test_communication_step_does_not_change_the_solution(plant):
    """With inputs held constant, 1 ms and 10 ms communication steps run the same 1 ms
    internal RK4 steps: results agree to rounding (1e-9 after 2 s; a plant that integrated
    with the communication step would differ by ~1e-6 or more)."""
    u = {"tau_thr[3]": 20.0, "tau_thr[4]": 12.0, "tau_thr[6]": 5.0, "tau_q[2]": 1.0,
         "tau_q[5]": -1.5}  # fmt: skip
    p = {"dt_internal": 0.001}
    _, fine = plant.run(p, 0.001, 2.0, XI + ZETA, u)
    _, coarse = plant.run(p, 0.01, 2.0, XI + ZETA, u)
    diff = np.abs(fine[::10] - coarse).max()
    assert diff <= 1e-9, f"max difference {diff:.3e}"


def test_simulate_fmu_agrees_with_the_hand_written_loop(plant, plant_fmu_path):
    start = {"dt_internal": 0.001, "tau_thr[3]": 20.0, "tau_thr[4]": 20.0, "tau_q[3]": 0.5}
    result = fmpy.simulate_fmu(
        str(plant_fmu_path), fmi_type="CoSimulation", start_time=0.0, stop_time=1.0,
        output_interval=0.01, start_values={**STRAIGHT, **start}, output=["xi[1]", "zeta[1]", "xi[9]"],
    )  # fmt: skip  (plant.run starts straight too)
    assert len(result) == 101
    np.testing.assert_allclose(result["time"], np.linspace(0.0, 1.0, 101), atol=1e-12)
    _, y = plant.run({"dt_internal": 0.001}, 0.01, 1.0, ["xi[1]", "zeta[1]", "xi[9]"],
                     {k: v for k, v in start.items() if k != "dt_internal"})  # fmt: skip
    # Same FMU, same steps: identical up to rounding in the master's time bookkeeping.
    for k, name in enumerate(["xi[1]", "zeta[1]", "xi[9]"]):
        np.testing.assert_allclose(result[name], y[:, k], rtol=0, atol=1e-10, err_msg=name)
    assert result["zeta[1]"][-1] > 0.1  # the surge thrusters pushed it forward


# --- physics -------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "xi0",
    [
        [1.0, -2.0, 5.0, 0, 0, 0.3] + [0.0] * 8,  # straight and level, some yaw
        # bent in the horizontal plane (odd joints turn about z): each link's CG is still
        # straight below its CB, so this is an equilibrium too
        [0.0, 0.0, 3.0, 0, 0, -1.0, 0.4, 0, -0.3, 0, 0.2, 0, -0.5, 0],
    ],
    ids=["straight", "bent_in_horizontal_plane"],
)
def test_at_rest_stays_at_rest(plant, xi0):
    """Neutral buoyancy, CG below CB, no input: an equilibrium. Bound 1e-9 over 5 s: the
    only forcing is rounding of m g - rho V g (~1e-15 m/s^2); a 1e-6 relative buoyancy
    imbalance would already move it ~1e-4 m, a hydrostatic moment of the wrong sign tips it
    over."""
    _, y = plant.run(state_params(xi0), 0.01, 5.0, XI + ZETA)
    dev_xi = np.abs(y[:, :14] - np.array(xi0)).max()
    dev_zeta = np.abs(y[:, 14:]).max()
    assert dev_xi <= 1e-9 and dev_zeta <= 1e-9, f"xi moved {dev_xi:.3e}, zeta {dev_zeta:.3e}"


def _initial_acceleration(generalized_force) -> np.ndarray:
    """zeta_dot at rest, straight and level, from the Pinocchio model of the plant plus the
    cylinder added mass assembled as sum J^T A J (aiauv_pinocchio): M^-1 tau. At rest the
    Coriolis and drag terms vanish, so this is the exact initial acceleration."""
    model = ap.build_model()
    q = pin.neutral(model)
    m = ap.mass_matrix(model, model.createData(), q) + ap.added_mass_matrix(model, q)
    return np.linalg.solve(m, generalized_force(model, q))


def _no_drag() -> dict[str, float]:
    return {k: 0.0 for k in DISSIPATIVE} | {"dt_internal": 0.001}


def test_heavy_robot_sinks_at_g_times_excess_weight(plant):
    """The at-rest test cannot tell hydrostatics from no gravity at all: make the robot 10%
    heavy (buoyancy_ratio = B / W = 0.9): a net 0.1 W_i down through each link centre (W at
    the CG straight below B at the CB: no moment when level).

    - lumped: w_dot = 0.1 m g / (m + A_heave), A_heave = Ca rho pi r^2 sum L; it ignores
      that the links, with different A/m ratios, bend the chain: 1.25e-3 off, tolerance 2e-3;
    - exact (Pinocchio + added mass, every DOF): tolerance 1e-4. Drag is off, so over the
      10 ms window zeta_dot changes only through the configuration (~1e-5 rad) and
      velocity products (~1e-6)."""
    _, y = plant.run(_no_drag() | {"buoyancy_ratio": 0.9}, 0.001, 0.01, ZETA)
    measured = y[-1] / 0.01
    m_heave_added = 1.0 * RHO * math.pi * RADIUS**2 * sum(LINK_LENGTH)
    lumped = 0.1 * M_TOTAL * GRAVITY / (M_TOTAL + m_heave_added)  # ~0.51 m/s^2, downward
    assert measured[2] == pytest.approx(lumped, rel=2e-3)
    w = ap.link_mass() * ap.GRAVITY
    exact = _initial_acceleration(
        lambda model, q: sum(
            ap.point_force(model, q, i, ap.link_centre(i), [0, 0, 0.1 * w[i]]) for i in range(9)
        )
    )
    np.testing.assert_allclose(measured, exact, rtol=0, atol=1e-4 * np.abs(exact).max())


SURGE = {"tau_thr[3]": 20.0, "tau_thr[4]": 20.0}  # port + starboard surge thrusters
A0 = 40.0 / (M_TOTAL + M_AXIAL_ADDED)  # initial surge acceleration, ~0.44 m/s^2
# Terminal speed where thrust = axial drag: skin friction on 2 pi r L of every link plus form
# drag on pi r^2 of each of the two end links (dynamics/README.md, params.rs).
DRAG_K = 0.5 * RHO * (SKIN_FRICTION_CF * 2 * math.pi * RADIUS * sum(LINK_LENGTH)
                      + AXIAL_FORM_CD * 2 * math.pi * RADIUS**2)  # fmt: skip
U_TERMINAL = math.sqrt(40.0 / DRAG_K)  # ~2.2 m/s


def test_surge_thrust_initial_acceleration(plant):
    """Before drag matters, du/dt = 2F / (m_total + axial added mass) (dynamics README). That lumped
    formula leaves out the surge-pitch coupling of the CG 0.015 m below the thrust line,
    4.2e-4 here: tolerance 1e-3 (leaving out the added mass is 9% off, Ca instead of alpha
    90%). Against the exact M^-1 tau of every DOF: 1e-4, as in the heave test."""
    _, y = plant.run(_no_drag(), 0.001, 0.01, XI + ZETA, SURGE)
    measured = y[-1, 14:] / 0.01
    assert measured[0] == pytest.approx(A0, rel=1e-3)
    exact = _initial_acceleration(
        lambda model, q: sum(
            ap.point_force(model, q, 4, [0.278, side, 0.0], [20.0, 0, 0]) for side in (-0.1, 0.1)
        )
    )
    np.testing.assert_allclose(measured, exact, rtol=0, atol=1e-4 * np.abs(exact).max())
    # Symmetric thrusters (y = +-0.1 m): no sway, yaw or roll, no yaw-joint motion.
    lateral = np.abs(y[:, [1, 3, 5, 6, 8, 10, 12, 15, 17, 19]]).max()
    assert lateral <= 1e-12, f"asymmetric response {lateral:.3e}"


def _surge_with_joint_servo(t: float, y: np.ndarray) -> dict[str, float]:
    """Master-side PD servo holding the joints straight (y = XI + ZETA at t), plus the surge
    thrust. Free joints would let the chain ahead of the thrusters buckle under compression.
    Gains: Kd h / I = 0.14 and Kp h^2 / I = 0.014 for the lightest link (I ~ 0.37 kg m^2
    about joint 8) at h = 10 ms: well inside the sampled-data stability region."""
    u = dict(SURGE)
    for i in range(8):
        u[f"tau_q[{i + 1}]"] = -50.0 * y[6 + i] - 5.0 * y[20 + i]
    return u


def test_surge_thrust_reaches_terminal_speed(plant):
    """u(t) from rest under constant thrust against quadratic axial drag with constant
    effective mass is U tanh(a0 t / U), U where thrust = drag: check the whole curve, the
    monotone approach, the plateau and U from the documented coefficients.

    Transverse added mass is switched off (added_mass_ca = 0): with it, the Munk moment
    (A_heave - A_surge) u w ~ 330 N m/rad at 2 m/s dwarfs the hydrostatic 12 N m/rad, and a
    finless body, like this one, diverges in pitch. That is physics, but it is not the
    balance under test. Tolerances: U 1e-3 (30 s is 6 time constants, tanh(6) = 1 - 1.2e-5);
    the curve 2e-3 U (the quasi-static pitch of the CG offset, ~0.035 rad, couples ~1e-4)."""
    t, y = plant.run({"added_mass_ca": 0.0}, 0.01, 30.0, XI + ZETA, _surge_with_joint_servo)
    u = y[:, 14]
    assert np.all(np.diff(u) >= -1e-9), f"surge speed is not monotone ({np.diff(u).min():.3e})"
    assert abs(u[-1] - u[-201]) <= 1e-4 * U_TERMINAL, "no plateau after 30 s"
    assert u[-1] == pytest.approx(U_TERMINAL, rel=1e-3)
    curve = U_TERMINAL * np.tanh(A0 * t / U_TERMINAL)
    dev = np.abs(u - curve).max()
    assert dev <= 2e-3 * U_TERMINAL, f"u(t) off the tanh curve by {dev:.3e} m/s"
    # Accelerating, the CG hangs back like a pendulum in a braking car (~a/g at the start).
    assert np.abs(y[:, 4]).max() < 0.1, "pitched over"
    assert np.abs(y[:, 6:14]).max() < 0.01, "the servo did not hold the joints straight"


def test_thrust_beyond_limit_is_saturated(plant):
    cmd = [80.0, -80.0, 30.0, 0.0, -49.0, 51.0, -1e6]
    names = vec("tau_thr", 7)
    _, y = plant.run({}, 0.01, 0.01, vec("thrust_applied", 7) + XI, dict(zip(names, cmd)))
    np.testing.assert_allclose(y[-1, :7], np.clip(cmd, -THRUST_MAX, THRUST_MAX), atol=1e-12)
    # Lower the limit through the parameter.
    _, y = plant.run(
        {"thrust_max": 20.0}, 0.01, 0.01, vec("thrust_applied", 7), dict(zip(names, cmd))
    )
    np.testing.assert_allclose(y[-1], np.clip(cmd, -20.0, 20.0), atol=1e-12)


def test_joint_torque_beyond_limit_is_saturated(plant):
    """tau_q_applied is the command clamped at +-tau_q_max[j], per joint, and the clamped
    torque is what moves the robot."""
    cmd = [25.0, -25.0, 3.0, 0.0, -19.5, 20.0, -1e6, 1.0]
    names = vec("tau_q", 8)
    _, y = plant.run({}, 0.01, 0.01, vec("tau_q_applied", 8), dict(zip(names, cmd)))
    np.testing.assert_array_equal(y[-1], np.clip(cmd, -TAU_Q_MAX, TAU_Q_MAX))
    limits = dict(zip(vec("tau_q_max", 8), [1.0, 2.0, 2.5, 4.0, 5.0, 6.0, 7.0, 0.5]))
    _, y = plant.run(limits, 0.01, 0.01, vec("tau_q_applied", 8), dict(zip(names, cmd)))
    lim = np.array(list(limits.values()))
    np.testing.assert_array_equal(y[-1], np.clip(cmd, -lim, lim))
    runs = {}
    for f in (30.0, 20.0, 19.0):
        _, y = plant.run({}, 0.01, 0.5, XI + ZETA, {"tau_q[4]": f})
        runs[f] = y[-1]
    assert np.abs(runs[30.0] - runs[20.0]).max() <= 1e-12
    assert np.abs(runs[20.0] - runs[19.0]).max() > 1e-4


def test_saturation_acts_on_the_physics(plant):
    """80 N on thruster 1 must move the robot exactly like 50 N, and unlike 49 N."""
    runs = {}
    for f in (80.0, 50.0, 49.0):
        _, y = plant.run({}, 0.01, 0.5, XI + ZETA, {"tau_thr[1]": f})
        runs[f] = y[-1]
    assert np.abs(runs[80.0] - runs[50.0]).max() <= 1e-12
    assert np.abs(runs[50.0] - runs[49.0]).max() > 1e-4


ZETA0 = [0.5, 0.1, -0.05, 0.1, -0.05, 0.2, 0.3, -0.2, 0.1, 0.2, -0.1, 0.3, 0.05, -0.2]
XI0_BENT = [0, 0, 2.0, 0.05, -0.1, 0.4, 0.2, -0.1, 0.3, 0.1, -0.2, 0.15, 0.1, -0.3]


def test_energy_is_conserved_without_dissipation(plant):
    """Every dissipative coefficient 0, no input, moving and bent: kinetic (rigid + added
    mass) + potential energy constant within 1e-6 relative over 20 s. RK4 at 1 ms drifts
    ~1e-10 here; a missing added-mass Coriolis term breaks it at order 1 within a second."""
    p = {**state_params(XI0_BENT, ZETA0), **{k: 0.0 for k in DISSIPATIVE}}
    _, y = plant.run(p, 0.01, 20.0, ["energy", "zeta[1]", "xi[7]"])
    e = y[:, 0]
    assert abs(e[0]) > 1.0, "energy output is (nearly) zero"
    drift = np.abs(e - e[0]).max() / abs(e[0])
    assert drift <= 1e-6, f"relative energy drift {drift:.3e}"
    assert np.ptp(y[:, 2]) > 0.05, "the joints did not move: a weak test"


def test_energy_relative_is_conserved_in_a_current(plant):
    """The same conservative run in a constant current (all three components): the energy of
    the motion relative to the water stays constant within 1e-6 relative over 20 s (RK4 at
    1 ms: integration error only, measured 3e-8 in dynamics/tests/conservation.rs), while
    `energy`, with absolute velocities, drifts by orders of magnitude more."""
    current = {"current_ned[1]": 0.4, "current_ned[2]": -0.3, "current_ned[3]": 0.2}
    p = {**state_params(XI0_BENT, ZETA0), **{k: 0.0 for k in DISSIPATIVE}}
    # The current as an initial input (set before initialisation), so y[0] already sees it.
    _, y = plant.run({**p, **current}, 0.01, 20.0, ["energy_relative", "energy", "xi[7]"])
    e, a = y[:, 0], y[:, 1]
    assert abs(e[0]) > 1.0, "energy_relative output is (nearly) zero"
    drift = np.abs(e - e[0]).max() / abs(e[0])
    drift_abs = np.abs(a - a[0]).max() / abs(a[0])
    print(f"energy_relative drift {drift:.3e}, energy drift {drift_abs:.3e}")
    assert drift <= 1e-6, f"relative drift of energy_relative {drift:.3e}"
    assert drift_abs > 1e3 * drift, f"energy drifts only {drift_abs:.3e}"
    assert np.ptp(y[:, 2]) > 0.05, "the joints did not move: a weak test"
    # Without current the two outputs are the same number.
    _, y0 = plant.run(p, 0.01, 0.1, ["energy_relative", "energy"])
    np.testing.assert_array_equal(y0[:, 0], y0[:, 1])


def test_energy_decreases_with_drag(plant):
    """The same motion with the default drag loses energy, and never gains any: the energy
    output is live and the dissipative terms dissipate."""
    _, y = plant.run(state_params(XI0_BENT, ZETA0), 0.01, 5.0, ["energy"])
    e = y[:, 0]
    assert np.all(np.diff(e) <= 1e-9 * abs(e[0]))
    assert e[0] - e[-1] > 1e-2 * abs(e[0])


# --- robustness through fmpy, in a child process so that a crash is a failure, not the end
#     of the test session -------------------------------------------------------------------


@pytest.fixture(scope="module")
def bad_input_report(plant) -> dict:
    proc = subprocess.run(
        [sys.executable, str(HERE / "bad_input_child.py"), str(plant.fmu_path),
         str(plant.unzip_dir)],
        capture_output=True, text=True, timeout=300,
    )  # fmt: skip
    assert proc.returncode == 0, f"child died ({proc.returncode}):\n{proc.stderr[-4000:]}"
    return json.loads(proc.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize(
    "case",
    ["nan_thrust", "inf_joint_torque", "nan_current", "wrong_communication_point",
     "negative_step", "set_output", "set_fixed_parameter_after_init"],
)  # fmt: skip
def test_bad_call_is_an_error_status(bad_input_report, case):
    r = bad_input_report[case]
    assert r["raised"], f"{case}: no error status ({r})"
    assert r["status"] in (3, 4), f"{case}: status {r['status']} (3 = error, 4 = fatal)"
    if "state_finite" in r:
        assert r["state_finite"], f"{case}: the non-finite input reached the state"


def test_fmu_usable_after_errors(bad_input_report):
    r = bad_input_report["after_errors"]
    assert r["fresh_instance_ok"], r
    assert r["reset_ok"], r


def test_accumulated_communication_points_are_accepted(bad_input_report):
    """Masters that do t += h hand over points off by rounding: the FMU must accept them."""
    assert bad_input_report["accumulated_time"]["ok"], bad_input_report["accumulated_time"]
