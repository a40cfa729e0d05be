//! # aiauv-conformance: the AIAUV FMUs under a hostile master
//!
//! The two FMUs of the project (the plant `aiauv_plant` and the controller
//! `aiauv_controller` of Borlaug, Pettersen & Gravdahl's super-twisting
//! AIAUV system) are loaded, as their release shared libraries, with
//! `dlopen` and driven through the FMI 2.0 C API only, exactly as a foreign
//! master would; nothing of the Rust side is linked. The test binary
//! (`tests/conformance.rs`) is table-driven over [`fmus::fmus`]; everything
//! it knows about a model comes from its modelDescription.xml ([`md`]).
//!
//! This library is the master's toolkit: the C types and function table
//! ([`ffi`]), the variadic C logger and counting memory callbacks
//! ([`logging`]), the standard's state table used as oracle ([`standard`]),
//! an instance wrapper with input drive and bit-exact output capture
//! ([`inst`]), a seeded PRNG ([`rng`]) and the iteration budget ([`budget`]).
//! See README.md for what is tried and how to run fuzzing longer and
//! valgrind.

pub mod budget;
pub mod corrupt;
pub mod ffi;
pub mod fmi3;
pub mod fmus;
pub mod forms;
pub mod fuzz;
pub mod inst;
pub mod logging;
pub mod md;
pub mod numerics;
pub mod parallel;
pub mod rng;
pub mod standard;
