//! The conformance suite (one test binary, so that valgrind runs it once).
mod suite;
