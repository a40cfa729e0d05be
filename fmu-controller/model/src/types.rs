//! Dimensions and fixed-size types of the controller: the dynamics crate's
//! own (one definition, so the two crates exchange values without
//! conversion).

pub use aiauv_dynamics::{
    Joints, Mat6x14, Mat14, Mat14x7, N_DOF, N_JOINTS, N_THRUSTERS, Thrusts, Vec14,
};
