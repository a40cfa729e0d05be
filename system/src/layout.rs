//! Where the workspace puts things: the one definition of the workspace root,
//! cargo's target folder and the folder of the packaged FMUs, for xtask (which
//! writes them) and the master (which runs them by default).

use std::path::{Path, PathBuf};

/// The workspace root (this crate's parent folder, fixed at compile time).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| ".".into())
}

/// Cargo's target folder: CARGO_TARGET_DIR if set (relative to the workspace
/// root when relative), as cargo itself does; else `<root>/target`.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace_root().join(d)
            }
        }
        None => workspace_root().join("target"),
    }
}

/// Where `cargo xtask package-fmu` writes the FMUs and the system files.
pub fn fmu_dir() -> PathBuf {
    target_dir().join("fmu")
}
