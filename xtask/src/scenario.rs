//! `cargo xtask scenario`: the main job. Packages the FMUs, then runs the
//! tracking scenario in the project's Rust master, which loads the packaged
//! FMUs and the shipped .ssp like any other master would.

use std::process::Command;

use crate::paths::{cargo, target_dir, workspace_root};

/// `cargo build --release -p aiauv-master --bin aiauv-master`.
pub fn build_master() -> Result<(), String> {
    // A native release build (the FMU libraries of `package-fmu` are a
    // separate build for glibc 2.17); a second run reuses every artefact.
    let status = Command::new(cargo())
        .current_dir(workspace_root())
        .args([
            "build",
            "--release",
            "-p",
            "aiauv-master",
            "--bin",
            "aiauv-master",
        ])
        .status()
        .map_err(|e| format!("running cargo: {e}"))?;
    if !status.success() {
        return Err(format!("building the master failed ({status})"));
    }
    Ok(())
}

pub fn run(args: &[String]) -> Result<(), String> {
    build_master()?;
    let master = target_dir().join("release/aiauv-master");
    let status = Command::new(&master)
        .current_dir(workspace_root())
        .arg("scenario")
        .args(args)
        .status()
        .map_err(|e| format!("running {}: {e}", master.display()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "the scenario failed ({status}); its partial results are kept in its output folder"
        ))
    }
}
