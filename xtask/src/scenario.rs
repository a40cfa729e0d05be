//! `cargo xtask scenario`: the main job. Packages the FMUs, then runs the
//! tracking scenario in the project's Rust master, which loads the packaged
//! FMUs and the shipped .ssd like any other master would.

use std::process::Command;

use crate::paths::{cargo, workspace_root};

pub fn run(args: &[&str]) -> Result<(), String> {
    let status = Command::new(cargo())
        .current_dir(workspace_root())
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            "aiauv-master",
            "--",
            "scenario",
        ])
        .args(args)
        .status()
        .map_err(|e| format!("running the master: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "the scenario failed ({status}); its partial results are kept in its output folder"
        ))
    }
}
