//! Floating-base articulated dynamics of the Eelume-class AIAUV of Borlaug, Pettersen and
//! Gravdahl, "Trajectory tracking for an articulated intervention AUV using a super-twisting
//! algorithm in 6 DOF", with the plant model described in the crate's README.md.
//!
//! Both FMUs use it: the plant integrates eq. (1) and (5); the controller needs M(q), T(q),
//! J(eta2) and the end-effector kinematics.
//!
//! # The model
//! Nine links (link 1 = base, link 9 = head with the end-effector at its tip), eight revolute
//! joints (about z for joints 1, 3, 5, 7 and y for 2, 4, 6, 8: paper Table 2), seven thrusters.
//!
//! - Eq. (1): `M(q) zeta_dot + C(q, zeta) zeta + D(q, zeta) zeta + g(q, eta2) = tau`, with
//!   M(q) including added mass ([`Robot::mass_matrix`], CRBA) and the bias
//!   C zeta + D zeta + g ([`Robot::bias`], RNEA); [`Robot::forward_dynamics`] solves for
//!   zeta_dot with the articulated-body algorithm.
//! - Eq. (2) with erratum 2: `tau = T(q) tau_thr + [0; tau_q]`, T(q) being (6 + 8) x 7
//!   because a thruster on link 3, 5 or 7 also loads the joints between it and the base
//!   ([`Robot::thruster_matrix`]).
//! - Eq. (3)-(4): zeta = [v; omega; q_dot] (body-fixed base velocities, linear first),
//!   xi = [eta1; eta2; q].
//! - Eq. (5) (erratum 5: R maps body to NED): [`kinematics::velocity_transform`]. The plant
//!   integrates the base orientation as a unit quaternion and reports Euler angles
//!   ([`kinematics::euler_from_quaternion`], psi kept continuous).
//! - Link inertia `M_RB,i + A_i` (solid cylinder + strip-theory cylinder added mass, about the
//!   link frame origin) inside every recursion; the link bias wrench is
//!   `-ad(nu_i)^T (M_i nu_i)` on the velocity relative to the water, so the added mass acts on
//!   the relative acceleration (including omega x c of the current seen from the body).
//! - Strip-theory drag by Gauss-Legendre quadrature in the physical coordinate along each
//!   link, axial skin friction and end-link form drag, roll damping; gravity at the centre of
//!   gravity, buoyancy at the centre of buoyancy.
//!
//! # Conventions (one place: [`spatial`])
//! NED inertial frame (z down, gravity +z). Link frames: x toward the head, z down when
//! straight and level; the base frame at the centre of link 1, the others at their tail-side
//! joint. Spatial vectors are `[linear; angular]`, like zeta. Indices are 0-based.
//!
//! # Modules
//! - [`spatial`]: motion/force/inertia newtypes and Plücker transforms.
//! - [`Robot`]: constants precomputed from [`Params`]; CRBA, RNEA, ABA, kinematics, energy and
//!   momentum.
//! - [`kinematics`]: Euler angles, quaternions, J(eta2).
//! - [`plant`]: the plant state and its RK4 integration (no heap allocation).
//! - [`rng`]: the seeded SplitMix64 generator (uniform and normal draws) of the plant's sensor
//!   noise and of the tests.
//! - [`scenario`]: the paper's tracking scenario (bent start, set-point offsets), the FMUs'
//!   defaults and the system files' scenario.
//! - [`verdict`]: the closed-loop verdict every test tier and report applies (settled with a
//!   5 s dwell, saturated steps counted before the clamp, Table-3 ratios after settling).
//! - [`names`]: names and units of the elements of xi, zeta and the thrusters, for the FMUs'
//!   variable descriptions.
#![forbid(unsafe_code)]

pub mod kinematics;
pub mod names;
mod params;
pub mod plant;
pub mod rng;
mod robot;
pub mod scenario;
pub mod spatial;
pub mod verdict;

pub use params::{MAX_QUADRATURE_POINTS, ParamError, Params, TAU_Q_MAX_DEFAULT, ThrusterSpec};
pub use robot::{Joint, Link, Robot, Thruster};

use nalgebra::{SMatrix, SVector, UnitQuaternion, Vector3};

/// Number of links (link 1 = base ... link 9 = head).
pub const N_LINKS: usize = 9;
/// Number of revolute joints.
pub const N_JOINTS: usize = 8;
/// Degrees of freedom: 6 for the base + 8 joints.
pub const N_DOF: usize = 14;
/// Number of thrusters.
pub const N_THRUSTERS: usize = 7;

/// A vector in the 14 generalized coordinates / velocities / forces.
pub type Vec14 = SVector<f64, 14>;
/// A 14 x 14 matrix, e.g. M(q).
pub type Mat14 = SMatrix<f64, 14, 14>;
/// The thruster configuration matrix T(q), (6 + 8) x 7.
pub type Mat14x7 = SMatrix<f64, 14, 7>;
/// The end-effector Jacobian, 6 x 14.
pub type Mat6x14 = SMatrix<f64, 6, 14>;
/// One value per joint.
pub type Joints = SVector<f64, 8>;
/// One value per thruster.
pub type Thrusts = SVector<f64, 7>;

/// The configuration of the robot: base position and orientation, joint angles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Config {
    /// eta1: position of the base frame origin in NED (m).
    pub eta1: Vector3<f64>,
    /// Orientation of the base: rotation from the base frame to NED.
    pub orientation: UnitQuaternion<f64>,
    /// q: joint angles (rad).
    pub q: Joints,
}

/// The full mechanical state: configuration and body-fixed velocities zeta = [v; omega; dq].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// The configuration.
    pub config: Config,
    /// zeta = [v; omega; q_dot], v and omega of the base in the base frame (eq. 3).
    pub zeta: Vec14,
}

impl Config {
    /// The straight robot at the NED origin, level, heading north.
    pub fn straight() -> Config {
        Config {
            eta1: Vector3::zeros(),
            orientation: UnitQuaternion::identity(),
            q: Joints::zeros(),
        }
    }
}

impl State {
    /// The configuration `config` at rest.
    pub fn at_rest(config: Config) -> State {
        State {
            config,
            zeta: Vec14::zeros(),
        }
    }
}
