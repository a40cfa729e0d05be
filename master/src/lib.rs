//! # aiauv-master: the AIAUV tracking scenario in any FMI master
//!
//! The system of Borlaug, Pettersen and Gravdahl, "Trajectory tracking for an
//! articulated intervention AUV using a super-twisting algorithm in 6 DOF", as
//! two FMI 2.0 Co-Simulation FMUs: the plant `aiauv_plant` (eq. 1, the
//! dynamics with the (6+8)x7 thruster matrix of eq. 2 and the kinematics of
//! eq. 5) and the controller `aiauv_controller` (CLIK reference, observer
//! eqs. 10-11, adaptive super-twisting eqs. 16-19, control law eq. 21,
//! allocation). This crate runs them from the same system file every other
//! master gets; the system itself (connection table, scenario, SSD/OSP/SSP
//! files) is the crate `aiauv-system`.
//!
//! - [`fmu`]: loading the packaged FMUs with the `fmi` crate, checking the
//!   system's names against their model descriptions.
//! - [`cosim`]: the fixed-step master (Gauss-Seidel or Jacobi ordering), with
//!   timing of every FMU call.
//! - [`cosim::Observer`]s see the rows as the run goes: the online
//!   [`analysis`], the case's statistics, the CSV writer and the figures'
//!   decimated [`record`], so a run's memory does not grow with its length.
//! - `analysis`, `report`, `plot`, `scenario`: the report's Table 3 (maximum
//!   tracking errors of eq. 7 before and after settling, beside the paper's),
//!   thruster forces against the 50 N limit, wall time and real-time factor,
//!   and PNG figures like the paper's Figures 2-4.
//!
//! - [`animation`], [`viewer`]: the report's `animation.gif` and the
//!   self-contained 3D page `viewer.html`, both from the recorded `xi`
//!   placed by aiauv-dynamics' forward kinematics.
//!
//! The binary `aiauv-master` is the command line (`scenario`, `case`,
//! `view`, `step-study`, `system`); see master/README.md.

pub mod analysis;
pub mod animation;
pub mod case;
pub mod cosim;
pub mod error;
pub mod files;
pub mod fmu;
pub mod latency;
pub mod plot;
mod progress;
pub mod record;
pub mod report;
pub mod scenario;
pub mod schedule;
pub mod viewer;
mod wiring;
