"""Independent Pinocchio model of the Eelume-class AIAUV chain (rigid body only).

Built directly from the geometry tables of dynamics/README.md, never from numbers that
the Rust crate prints, so that agreement with `aiauv-dynamics` is a real cross-check:

- links 1..9 from tail (base) to head, lengths and volumes of that table;
- neutrally buoyant modules: m_i = rho * V_i with rho = 1025 kg/m^3;
- CG z_g = 0.015 m below the link centre (+z in the link frame, z down);
- solid-cylinder inertia about the CG: Ixx = m r^2 / 2, Iyy = Izz = m L^2 / 12 + m r^2 / 4;
- base frame (link 1) at the centre of link 1, frames of links 2..9 at their tail-side
  joint; joint i at the head end of link i, axis z of link i for odd i, y for even i;
- JointModelFreeFlyer for the base (velocity [v_local; omega_local], quaternion x y z w),
  gravity +9.81 along z (NED).

With this model, `pin.crba` gives M(q) of the paper's equation of motion without added
mass, and `pin.nonLinearEffects` gives C(q, zeta) zeta + g(q) for gravity only (no
buoyancy), i.e. what `Params::rigid_body_only()` describes on the Rust side.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

# --- dynamics/README.md numbers (source / default) -----------------------------------------
RHO = 1025.0  # kg/m^3, water density (default)
GRAVITY = 9.81  # m/s^2
RADIUS = 0.085  # m, every module (source)
Z_G = 0.015  # m, CG below the link centre (default within the documented 0.01-0.02 m)
LINK_LENGTH = np.array([0.620, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.370])
LINK_VOLUME = np.array([0.0143, 0.0060, 0.0127, 0.0060, 0.0098, 0.0060, 0.0127, 0.0060, 0.0078])
N_LINKS = 9
N_JOINTS = 8
# Joint i (1-based) turns about z of link i for odd i, y for even i (paper, Table 2).
JOINT_AXIS = ["z" if (i % 2 == 1) else "y" for i in range(1, N_JOINTS + 1)]


def link_mass() -> np.ndarray:
    """m_i = rho V_i: every module is neutrally buoyant (dynamics/README.md)."""
    return RHO * LINK_VOLUME


def link_com() -> np.ndarray:
    """CoM of each link in its own frame: link 1's frame sits at its centre, the others at
    their tail-side joint, so the centre is at x = L_i / 2 for i >= 2."""
    com = np.zeros((N_LINKS, 3))
    for i in range(N_LINKS):
        com[i, 0] = 0.0 if i == 0 else LINK_LENGTH[i] / 2.0
        com[i, 2] = Z_G
    return com


def link_inertia_com() -> np.ndarray:
    """Solid-cylinder rotational inertia about the CoM, in the link frame (x along the link)."""
    out = np.zeros((N_LINKS, 3, 3))
    for i, (m, length) in enumerate(zip(link_mass(), LINK_LENGTH)):
        ixx = m * RADIUS**2 / 2.0
        iyy = m * length**2 / 12.0 + m * RADIUS**2 / 4.0
        out[i] = np.diag([ixx, iyy, iyy])
    return out


def joint_placement() -> np.ndarray:
    """Position of joint i in link i's frame: the head end of link i."""
    p = np.zeros((N_JOINTS, 3))
    for i in range(N_JOINTS):
        p[i, 0] = LINK_LENGTH[0] / 2.0 if i == 0 else LINK_LENGTH[i]
    return p


def build_model() -> pin.Model:
    """The 14-DOF floating-base chain as a Pinocchio model (nq = 15, nv = 14)."""
    model = pin.Model()
    model.name = "aiauv_rigid_body"
    masses, coms, inertias = link_mass(), link_com(), link_inertia_com()
    placements = joint_placement()

    parent = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "base")
    base_inertia = pin.Inertia(masses[0], coms[0], inertias[0])
    model.appendBodyToJoint(parent, base_inertia, pin.SE3.Identity())
    for j in range(N_JOINTS):
        joint = pin.JointModelRZ() if JOINT_AXIS[j] == "z" else pin.JointModelRY()
        # Link frames are parallel to their parent's when q = 0 (straight robot).
        placement = pin.SE3(np.eye(3), placements[j])
        parent = model.addJoint(parent, joint, placement, f"joint{j + 1}")
        link = j + 1
        model.appendBodyToJoint(
            parent, pin.Inertia(masses[link], coms[link], inertias[link]), pin.SE3.Identity()
        )
    # NED: gravity points along +z of the inertial frame.
    model.gravity = pin.Motion(np.array([0.0, 0.0, GRAVITY]), np.zeros(3))
    return model


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A random configuration (position, unit quaternion x y z w, joint angles in +-pi) and
    a random velocity, used to make development dumps and for the timing benchmark."""
    quat = rng.normal(size=4)
    quat /= np.linalg.norm(quat)
    q = np.concatenate([rng.uniform(-5.0, 5.0, 3), quat, rng.uniform(-np.pi, np.pi, N_JOINTS)])
    v = rng.uniform(-1.0, 1.0, 6 + N_JOINTS)
    return q, v


def mass_matrix(model: pin.Model, data: pin.Data, q: np.ndarray) -> np.ndarray:
    """CRBA fills the upper triangle only: symmetrise."""
    m = pin.crba(model, data, q).copy()
    return np.triu(m) + np.triu(m, 1).T


def bias(model: pin.Model, data: pin.Data, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """C(q, v) v + g(q): RNEA with zero acceleration."""
    return pin.nonLinearEffects(model, data, q, v).copy()


# --- hydrodynamic added mass and point forces (for expectations of the plant FMU tests) ------

ADDED_MASS_AXIAL = 0.1  # alpha (default)
ADDED_MASS_CA = 1.0  # Ca (default)


def link_centre(i: int) -> np.ndarray:
    """Geometric centre (centre of buoyancy) of link i (0-based) in its own frame."""
    return np.array([0.0 if i == 0 else LINK_LENGTH[i] / 2.0, 0.0, 0.0])


def _frame_jacobian(model: pin.Model, q: np.ndarray, link: int, point: np.ndarray) -> np.ndarray:
    """6 x 14 body Jacobian [linear; angular] of a frame parallel to link `link` (0-based)
    at `point` of that link's frame."""
    m = model.copy()
    fid = m.addFrame(
        pin.Frame("probe", link + 1, 0, pin.SE3(np.eye(3), np.asarray(point, float)),
                  pin.FrameType.OP_FRAME)
    )  # fmt: skip
    d = m.createData()
    pin.computeJointJacobians(m, d, q)
    pin.updateFramePlacements(m, d)
    return pin.getFrameJacobian(m, d, fid, pin.LOCAL)


def added_mass_matrix(model: pin.Model, q: np.ndarray, alpha=ADDED_MASS_AXIAL, ca=ADDED_MASS_CA):
    """M_A(q) = sum_i J_i^T A_i J_i with the documented cylinder added mass A_i about the link
    centre, A_i = diag(alpha m_d, Ca m_d, Ca m_d, 0, Ca m_d L^2/12, Ca m_d L^2/12),
    m_d = rho pi r^2 L. Assembled outside any recursion: valid for accelerations from rest
    (the J_dot terms vanish with zero velocity)."""
    out = np.zeros((model.nv, model.nv))
    for i in range(N_LINKS):
        length = LINK_LENGTH[i]
        md = RHO * np.pi * RADIUS**2 * length
        a = np.diag([alpha * md, ca * md, ca * md, 0.0, ca * md * length**2 / 12,
                     ca * md * length**2 / 12])  # fmt: skip
        j = _frame_jacobian(model, q, i, link_centre(i))
        out += j.T @ a @ j
    return out


def point_force(model: pin.Model, q: np.ndarray, link: int, point, force_link) -> np.ndarray:
    """Generalized force J^T [f; 0] of a force `force_link` (in link `link`'s frame) at
    `point` of that link's frame."""
    j = _frame_jacobian(model, q, link, point)
    return j[:3].T @ np.asarray(force_link, float)
