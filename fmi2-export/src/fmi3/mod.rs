//! The FMI 3.0 Co-Simulation layer: a second thin ABI over the same
//! version-neutral core as the FMI 2.0 one (the instance, the state machine,
//! argument checks, FMU state and logging of this crate).
//!
//! - [`layout`]: the FMI 3.0 variables (arrays split by unit, `time`) derived
//!   from the model's one table;
//! - [`xml`]: modelDescription.xml (fmiVersion 3.0) and terminalsAndIcons.xml.

pub mod layout;
pub mod xml;

pub use layout::{Fmi3Spec, Split, Terminal, generalized_split};
