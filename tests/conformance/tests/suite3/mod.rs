//! The longer parts of the FMI 2.0 suite on the FMI 3.0 libraries, on the
//! same shared pieces of src/ (corrupt, forms, parallel, fuzz, numerics):
//! every damaged serialized state, the instantiate-argument forms, many
//! instances and threads, a seeded fuzz of call sequences, and the magnitude
//! sweep.

mod fmu_state;
mod fuzz;
mod instances;
mod instantiate;
mod numerics;
