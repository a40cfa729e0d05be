//! `cargo xtask study STUDY_FILE`: a robustness study on Dask. Packages the FMUs,
//! builds the master, makes sure the Python environment (`.venv`, from
//! tests/requirements.txt) is there, then runs `python -m aiauv_study` (study/).

use std::path::PathBuf;
use std::process::Command;

use crate::paths::workspace_root;

pub struct StudyArgs {
    pub file: PathBuf,
    pub scheduler: Option<String>,
    pub workers: Option<u32>,
    pub out: Option<PathBuf>,
    /// Passed through to `python -m aiauv_study`.
    pub extra: Vec<String>,
}

pub fn run(a: &StudyArgs) -> Result<(), String> {
    crate::scenario::build_master()?;
    let root = workspace_root();
    let status = Command::new("bash")
        .arg(root.join("tests/setup_venv.sh"))
        .status()
        .map_err(|e| format!("running tests/setup_venv.sh: {e}"))?;
    if !status.success() {
        return Err(format!("tests/setup_venv.sh failed ({status})"));
    }
    let python = root.join(".venv/bin/python");
    let mut cmd = Command::new(&python);
    // Paths as the user gave them, relative to where cargo was run.
    let abs = |p: &PathBuf| std::path::absolute(p).unwrap_or_else(|_| p.clone());
    cmd.env("PYTHONPATH", root.join("study"))
        .args(["-m", "aiauv_study"])
        .arg(abs(&a.file));
    if let Some(s) = &a.scheduler {
        cmd.args(["--scheduler", s]);
    }
    if let Some(n) = a.workers {
        cmd.args(["--workers", &n.to_string()]);
    }
    if let Some(o) = &a.out {
        cmd.arg("--out").arg(abs(o));
    }
    cmd.args(&a.extra);
    let status = cmd
        .status()
        .map_err(|e| format!("running {}: {e}", python.display()))?;
    match status.code() {
        Some(0) => Ok(()),
        Some(2) => Err("nothing ran: fix what the message above names".into()),
        _ => Err(format!(
            "the study did not complete ({status}); the cases done are kept, a rerun computes the rest"
        )),
    }
}
