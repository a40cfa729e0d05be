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

/// The target `cargo zigbuild` builds the packaged FMU libraries for: the
/// host's x86_64 Linux GNU target, linked against glibc 2.17's symbol
/// versions (zig's glibc stubs), so the FMUs load on any glibc >= 2.17.
pub const PACKAGE_TARGET: &str = "x86_64-unknown-linux-gnu.2.17";

/// The rustc target behind [`PACKAGE_TARGET`]: cargo's output folder for it.
pub const PACKAGE_TRIPLE: &str = "x86_64-unknown-linux-gnu";

/// The packaged library `lib<lib_name>.so`, as `cargo zigbuild --release
/// --target PACKAGE_TARGET` writes it (target/<triple>/release; the native
/// build in target/release, which the Rust tests load, is a separate file).
pub fn packaged_library(lib_name: &str) -> PathBuf {
    target_dir()
        .join(PACKAGE_TRIPLE)
        .join("release")
        .join(format!("lib{lib_name}.so"))
}
