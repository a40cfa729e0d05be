//! `cargo xtask readme-animation`: the README's animation of the paper's
//! scenario, `docs/figures/scenario.gif`, the `animation.gif` that
//! `aiauv-master scenario` writes for the default scenario; and its drift
//! check in `cargo xtask check`.
//!
//! The check does not render (the bytes depend on the font installed): the
//! file `docs/figures/scenario.gif.txt` beside the GIF records the SHA-256
//! of the GIF, of the run's `timeseries.csv` at every step and of the
//! renderer's sources (`master/src/animation/`). The GIF is current while
//! its own digest matches, the renderer is unchanged, and the run's digest
//! is the default run pinned in `master/tests/pinned_runs.rs` (which any
//! change of the FMUs' behaviour must re-pin).

use std::path::{Path, PathBuf};
use std::process::Command;

use sha2::{Digest, Sha256};

use crate::paths::{target_dir, workspace_root};

pub const GIF: &str = "docs/figures/scenario.gif";
pub const RECORD: &str = "docs/figures/scenario.gif.txt";
const RENDERER: &str = "master/src/animation";
const PINNED: &str = "master/tests/pinned_runs.rs";

fn hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn read(rel: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(workspace_root().join(rel)).map_err(|e| format!("reading {}: {e}", rel.display()))
}

/// The SHA-256 of the renderer's sources, file names and contents in name order.
fn renderer_digest() -> Result<String, String> {
    let dir = workspace_root().join(RENDERER);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map_err(|e| format!("reading {RENDERER}: {e}"))?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    files.sort();
    let mut all = Vec::new();
    for f in files {
        all.extend(f.file_name().unwrap_or_default().as_encoded_bytes());
        all.push(0);
        all.extend(std::fs::read(&f).map_err(|e| format!("reading {}: {e}", f.display()))?);
    }
    Ok(hex(&all))
}

/// The digest of the default run pinned in master/tests/pinned_runs.rs.
fn pinned_default() -> Result<String, String> {
    let text = String::from_utf8_lossy(&read(Path::new(PINNED))?).into_owned();
    let after = text
        .split_once("\"default\",")
        .map(|(_, r)| r)
        .ok_or_else(|| format!("{PINNED} pins no \"default\" run"))?;
    after
        .split('"')
        .find(|s| s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit()))
        .map(str::to_string)
        .ok_or_else(|| format!("{PINNED}: no digest after \"default\""))
}

fn record_text(gif: &str, timeseries: &str, renderer: &str) -> String {
    format!(
        "# Written by `cargo xtask readme-animation` with {GIF}; checked by `cargo xtask check`.\n\
         # The animation of `aiauv-master scenario --csv-every 1` (the default scenario),\n\
         # whose timeseries.csv is the \"default\" run pinned in {PINNED}.\n\
         gif_sha256 {gif}\n\
         timeseries_sha256 {timeseries}\n\
         renderer_sha256 {renderer}\n"
    )
}

fn recorded(text: &str, key: &str) -> Option<String> {
    text.lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(' ').map(str::to_string))
}

/// Fails if the committed GIF is not what `readme-animation` would write now.
pub fn check() -> Result<(), String> {
    let stale = |why: String| {
        format!("{GIF} is not up to date ({why}): run `cargo xtask readme-animation`")
    };
    let text = String::from_utf8_lossy(&read(Path::new(RECORD))?).into_owned();
    let field = |k: &str| recorded(&text, k).ok_or_else(|| format!("{RECORD}: no {k}"));
    if hex(&read(Path::new(GIF))?) != field("gif_sha256")? {
        return Err(stale(format!("it is not the file {RECORD} records")));
    }
    if renderer_digest()? != field("renderer_sha256")? {
        return Err(stale(format!("{RENDERER} changed")));
    }
    if pinned_default()? != field("timeseries_sha256")? {
        return Err(stale(format!("the default run pinned in {PINNED} changed")));
    }
    println!("{GIF} is up to date");
    Ok(())
}

/// Runs the default scenario in the built master and commits its animation.
pub fn run() -> Result<(), String> {
    crate::scenario::build_master()?;
    let out = target_dir().join("readme-animation");
    let master = target_dir().join("release/aiauv-master");
    let status = Command::new(&master)
        .current_dir(workspace_root())
        .args([
            "scenario",
            "--quiet",
            "--no-plots",
            "--csv-every",
            "1",
            "--out",
        ])
        .arg(&out)
        .status()
        .map_err(|e| format!("running {}: {e}", master.display()))?;
    if !status.success() {
        return Err(format!("the scenario failed ({status})"));
    }
    let csv =
        std::fs::read(out.join("timeseries.csv")).map_err(|e| format!("timeseries.csv: {e}"))?;
    let timeseries = hex(&csv);
    let pinned = pinned_default()?;
    if timeseries != pinned {
        return Err(format!(
            "the default scenario's timeseries.csv ({timeseries}) is not the run pinned in {PINNED} ({pinned}): \
             pin the current run first (or this platform's libm differs from the pinned one's)"
        ));
    }
    let gif =
        std::fs::read(out.join("animation.gif")).map_err(|e| format!("animation.gif: {e}"))?;
    let root = workspace_root();
    std::fs::create_dir_all(root.join("docs/figures")).map_err(|e| format!("docs/figures: {e}"))?;
    std::fs::write(root.join(GIF), &gif).map_err(|e| format!("writing {GIF}: {e}"))?;
    let text = record_text(&hex(&gif), &timeseries, &renderer_digest()?);
    std::fs::write(root.join(RECORD), text).map_err(|e| format!("writing {RECORD}: {e}"))?;
    println!("wrote {GIF} ({} bytes) and {RECORD}", gif.len());
    Ok(())
}

#[cfg(test)]
mod tests {
    /// The committed animation is current (no rendering: the recorded digests).
    #[test]
    fn the_readme_animation_is_up_to_date() {
        if let Err(e) = super::check() {
            panic!("{e}");
        }
    }
}
