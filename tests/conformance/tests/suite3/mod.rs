//! The longer parts of the FMI 2.0 suite on the FMI 3.0 libraries: every
//! damaged serialized state, the instantiate-argument forms, many instances
//! and threads, and a seeded fuzz of call sequences.

mod fmu_state;
mod fuzz;
mod instances;
mod instantiate;
mod numerics;
