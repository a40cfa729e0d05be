"""Rigid-body M(q) and bias forces of `aiauv-dynamics` against Pinocchio (one of the
independent checks of dynamics/README.md, "Tests").

The Rust side prints its parameters and, for random states, M(q) and the bias
C(q, zeta) zeta + g(q) of `Params::rigid_body_only()` (gravity only, no buoyancy, no
hydrodynamics) through `cargo run --release -p aiauv-dynamics --example oracle_dump`.
The Pinocchio model is built here from the documented geometry (aiauv_pinocchio.py, from the
tables of dynamics/README.md), so the test checks both the numbers the Rust crate derives
from those tables and its algorithms.

Tolerances:
- parameters 1e-12 (relative, with a 1e-12 absolute floor): both sides compute the same
  few products of the documented decimals, so they differ by a few ulps at most;
- M and bias 1e-9 relative (Frobenius / 2-norm, relative to the norm of Pinocchio's
  value): two double-precision O(n) recursions over 9 bodies differ by summation order only,
  ~1e-14 relative in practice; a modelling mistake (a CoM off by 1 mm, a wrong joint axis,
  a missing Coriolis term) changes them by 1e-4 or more.
"""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

import aiauv_pinocchio as ap

REPO_ROOT = Path(__file__).resolve().parents[2]

N_STATES = 128
SEED = 20240917
PARAM_TOL = 1e-12
DYN_TOL = 1e-9


@pytest.fixture(scope="module")
def dump() -> dict:
    cmd = [
        "cargo", "run", "--quiet", "--release", "-p", "aiauv-dynamics",
        "--example", "oracle_dump", "--", str(N_STATES), str(SEED),
    ]  # fmt: skip
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=1800)
    if proc.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed ({proc.returncode}):\n{proc.stderr[-4000:]}")
    return json.loads(proc.stdout)


@pytest.fixture(scope="module")
def model() -> pin.Model:
    return ap.build_model()


def _close(actual, expected, name: str, tol: float = PARAM_TOL) -> None:
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{name}: shape {actual.shape} != {expected.shape}"
    err = np.abs(actual - expected)
    bound = tol * np.maximum(np.abs(expected), 1.0)
    assert np.all(err <= bound), (
        f"{name}: Rust {actual.tolist()} vs docs {expected.tolist()} (max err {err.max():.3e})"
    )


def test_params_agree_with_documented_model(dump):
    p = dump["params"]
    _close(p["link_length"], ap.LINK_LENGTH, "link_length")
    _close(p["link_mass"], ap.link_mass(), "link_mass")
    _close(p["link_com"], ap.link_com(), "link_com")
    _close(p["link_inertia_com"], ap.link_inertia_com(), "link_inertia_com")
    _close(p["joint_placement"], ap.joint_placement(), "joint_placement")
    assert [a.lower() for a in p["joint_axis"]] == ap.JOINT_AXIS
    _close(p["gravity"], ap.GRAVITY, "gravity")


def test_states_cover_the_configuration_space(dump):
    """The comparison is only as good as the states: many, varied, unit quaternions."""
    states = dump["states"]
    assert len(states) >= 100
    q = np.array([s["q_pin"] for s in states])
    v = np.array([s["v_pin"] for s in states])
    assert q.shape == (len(states), 15) and v.shape == (len(states), 14)
    np.testing.assert_allclose(np.linalg.norm(q[:, 3:7], axis=1), 1.0, atol=1e-12)
    # Joint angles and velocities must actually vary (not all zero, not all equal).
    assert np.all(np.ptp(q[:, 7:], axis=0) > 0.5), "joint angles barely vary"
    assert np.all(np.ptp(v, axis=0) > 0.5), "velocities barely vary"
    assert np.all(np.ptp(q[:, 3:7], axis=0) > 0.5), "base orientations barely vary"


def _relative_errors(dump, model, which: str) -> np.ndarray:
    data = model.createData()
    errs = []
    for s in dump["states"]:
        q, v = np.array(s["q_pin"]), np.array(s["v_pin"])
        if which == "M":
            ref = ap.mass_matrix(model, data, q)
            got = np.array(s["M"])
            assert got.shape == (14, 14)
            errs.append(np.linalg.norm(got - ref, "fro") / np.linalg.norm(ref, "fro"))
        else:
            ref = ap.bias(model, data, q, v)
            got = np.array(s["bias"])
            assert got.shape == (14,)
            errs.append(np.linalg.norm(got - ref) / np.linalg.norm(ref))
    return np.array(errs)


def test_mass_matrix_matches_pinocchio_crba(dump, model):
    errs = _relative_errors(dump, model, "M")
    worst = int(np.argmax(errs))
    print(f"M(q): max relative Frobenius error {errs.max():.3e} over {len(errs)} states")
    assert errs.max() <= DYN_TOL, f"state {worst}: relative error {errs[worst]:.3e}"


def test_rust_mass_matrix_is_symmetric(dump):
    for i, s in enumerate(dump["states"]):
        m = np.array(s["M"])
        asym = np.linalg.norm(m - m.T, "fro") / np.linalg.norm(m, "fro")
        assert asym <= 1e-12, f"state {i}: M not symmetric ({asym:.3e})"


def test_bias_matches_pinocchio_rnea(dump, model):
    errs = _relative_errors(dump, model, "bias")
    worst = int(np.argmax(errs))
    print(f"bias: max relative 2-norm error {errs.max():.3e} over {len(errs)} states")
    assert errs.max() <= DYN_TOL, f"state {worst}: relative error {errs[worst]:.3e}"


# --- checks of the oracle itself against hand-worked facts (independent of Rust) -----------


def _rot(axis: str, angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    if axis == "z":
        return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def test_oracle_model_against_hand_kinematics(model):
    """The Pinocchio model encodes the documented plant: total mass, CoM from a hand-written forward
    kinematics, and the gravity bias -m_total g along z at any configuration (NED)."""
    data = model.createData()
    rng = np.random.default_rng(7)
    m_total = ap.RHO * ap.LINK_VOLUME.sum()
    for _ in range(20):
        q, v = ap.random_state(rng)
        # Hand forward kinematics of the link frames in the inertial frame.
        r_base = pin.Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix()
        rot, pos = r_base, q[:3].copy()
        com_sum = ap.link_mass()[0] * (pos + rot @ ap.link_com()[0])
        for j in range(ap.N_JOINTS):
            pos = pos + rot @ ap.joint_placement()[j]
            rot = rot @ _rot(ap.JOINT_AXIS[j], q[7 + j])
            com_sum = com_sum + ap.link_mass()[j + 1] * (pos + rot @ ap.link_com()[j + 1])
        com = com_sum / m_total
        np.testing.assert_allclose(pin.centerOfMass(model, data, q), com, rtol=0, atol=1e-12)
        mm = ap.mass_matrix(model, data, q)
        np.testing.assert_allclose(mm[:3, :3], m_total * np.eye(3), rtol=1e-13, atol=1e-11)
        # Gravity-only bias, base force part, expressed in the base frame: -R^T m g e_z.
        g_base = ap.bias(model, data, q, np.zeros(14))[:3]
        np.testing.assert_allclose(
            g_base, -r_base.T @ np.array([0, 0, m_total * ap.GRAVITY]), rtol=0, atol=1e-10
        )
