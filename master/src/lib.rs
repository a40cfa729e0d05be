//! # aiauv-master: the AIAUV tracking scenario in any FMI master
//!
//! The system of Borlaug, Pettersen and Gravdahl, "Trajectory tracking for an
//! articulated intervention AUV using a super-twisting algorithm in 6 DOF", as
//! two FMI 2.0 Co-Simulation FMUs: the plant `aiauv_plant` (eq. 1, the
//! dynamics with the (6+8)x7 thruster matrix of eq. 2 and the kinematics of
//! eq. 5) and the controller `aiauv_controller` (CLIK reference, observer
//! eqs. 10-11, adaptive super-twisting eqs. 16-19, control law eq. 21,
//! allocation). This crate connects them:
//!
//! - [`system`]: the one connection table (plant `xi` -> controller `xi`,
//!   controller `tau_thr`, `tau_q` -> plant), the scenario of Section 4.2 and
//!   the system files generated from them: SSP 1.0 `SystemStructure.ssd`
//!   (zipped with the FMUs into `aiauv_tracking.ssp`) and libcosim's
//!   `OspSystemStructure.xml` ([`system::write_system_files`]).
//! - [`ssd`]: reads an .ssd back; the Rust master runs from the same file as
//!   every other master.
//! - `cosim` (feature `master`): the fixed-step Gauss-Seidel master on the
//!   `fmi` crate, with timing of every FMU call.
//! - `analysis`, `report`, `plot`, `scenario`: the report's Table 3 (maximum
//!   tracking errors of eq. 7 before and after settling, beside the paper's),
//!   thruster forces against the 50 N limit, wall time and real-time factor,
//!   and PNG figures like the paper's Figures 2-4.
//!
//! The binary `aiauv-master` is the command line (`scenario`, `step-study`,
//! `system`, `generate`); see master/README.md.

pub mod error;
pub mod ssd;
pub mod system;

#[cfg(feature = "master")]
pub mod analysis;
#[cfg(feature = "master")]
pub mod cosim;
#[cfg(feature = "master")]
pub mod fmu;
#[cfg(feature = "master")]
pub mod plot;
#[cfg(feature = "master")]
pub mod report;
#[cfg(feature = "master")]
pub mod scenario;
