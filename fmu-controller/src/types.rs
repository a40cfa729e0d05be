//! Dimensions and fixed-size types of the controller (the dynamics crate's
//! names, so the two crates exchange values without conversion).

use nalgebra::{SMatrix, SVector};

pub const N_JOINTS: usize = 8;
pub const N_DOF: usize = 14;
pub const N_THRUSTERS: usize = 7;

pub type Vec14 = SVector<f64, N_DOF>;
pub type Mat14 = SMatrix<f64, N_DOF, N_DOF>;
pub type Mat14x7 = SMatrix<f64, N_DOF, N_THRUSTERS>;
pub type Mat6x14 = SMatrix<f64, 6, N_DOF>;
pub type Joints = SVector<f64, N_JOINTS>;
pub type Thrusts = SVector<f64, N_THRUSTERS>;
pub type Vec6 = SVector<f64, 6>;
