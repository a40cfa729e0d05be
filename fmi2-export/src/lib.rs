//! FMI 2.0 Co-Simulation export layer (being written).
pub mod model;
pub use model::*;
