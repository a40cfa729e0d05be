//! Where things are: the workspace layout is `aiauv_system::layout`'s; this
//! adds what only xtask needs.

use std::path::PathBuf;

pub use aiauv_system::layout::{fmu_dir, target_dir, workspace_root};

/// The cargo that runs us (set by cargo for `cargo run` and tests).
pub fn cargo() -> PathBuf {
    std::env::var_os("CARGO")
        .map(PathBuf::from)
        .unwrap_or_else(|| "cargo".into())
}

pub fn release_library(lib_name: &str) -> PathBuf {
    target_dir()
        .join("release")
        .join(format!("lib{lib_name}.so"))
}
