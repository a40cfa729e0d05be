//! The FMUs under test: each row is a shared library and its
//! modelDescription.xml. The suite is table-driven over these rows; what it
//! knows of a model comes from its XML, as for any master.
//!
//! The libraries are the native release builds `target/release/lib<id>.so`,
//! from the same sources as the glibc 2.17 builds `cargo xtask package-fmu`
//! puts into the .fmu archives. Before the first use, [`fmus`] runs `cargo
//! build --release -p fmu-plant -p fmu-controller` (a no-op when they are up
//! to date; cargo decides, from the sources), so the suite never tests a
//! stale binary. `AIAUV_CONFORMANCE_NO_BUILD=1` skips the build
//! (tests/valgrind.sh builds first and sets it, so that cargo does not run
//! under valgrind's process). `AIAUV_CONFORMANCE_LIB_DIR=DIR` (relative to
//! the workspace root) loads `DIR/lib<id>.so` instead and builds nothing,
//! e.g. the packaged builds in `target/x86_64-unknown-linux-gnu/release`
//! after `cargo xtask package-fmu`.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use crate::ffi::Api;
use crate::md::ModelDescription;

/// (cargo package, modelIdentifier = lib name) of every FMU of the workspace.
pub const FMU_CRATES: [(&str, &str); 2] = [
    ("fmu-plant", "aiauv_plant"),
    ("fmu-controller", "aiauv_controller"),
];

pub struct Fmu {
    pub id: &'static str,
    pub so: PathBuf,
    pub md: ModelDescription,
    pub api: Api,
}

pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("tests/conformance is two levels below the workspace root")
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if Path::new(&d).is_absolute() => PathBuf::from(d),
        Some(d) => workspace_root().join(d),
        None => workspace_root().join("target"),
    }
}

/// The folder of the libraries under test: `AIAUV_CONFORMANCE_LIB_DIR`, or
/// target/release after `cargo build --release -p <packages>` (unless
/// `AIAUV_CONFORMANCE_NO_BUILD` is set).
pub(crate) fn lib_dir(packages: &[&str]) -> Result<PathBuf, String> {
    if let Some(dir) = std::env::var_os("AIAUV_CONFORMANCE_LIB_DIR") {
        return Ok(workspace_root().join(dir));
    }
    if std::env::var_os("AIAUV_CONFORMANCE_NO_BUILD").is_none() {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(workspace_root())
            .args(["build", "--release", "--quiet"]);
        for package in packages {
            cmd.args(["-p", package]);
        }
        let status = cmd
            .status()
            .map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
        if !status.success() {
            return Err(format!("{cmd:?} failed ({status})"));
        }
    }
    Ok(target_dir().join("release"))
}

/// The library `so` (an error that says to run `cargo <build>` if it is
/// missing) and the text of the modelDescription `xml` (relative to the
/// workspace root) with its path.
pub(crate) fn library_and_description(
    so: PathBuf,
    build: &str,
    xml: &str,
) -> Result<(PathBuf, PathBuf, String), String> {
    if !so.is_file() {
        return Err(format!("{} is missing: run `{build}`", so.display()));
    }
    let xml_path = workspace_root().join(xml);
    let text =
        std::fs::read_to_string(&xml_path).map_err(|e| format!("{}: {e}", xml_path.display()))?;
    Ok((so, xml_path, text))
}

fn load() -> Result<Vec<Fmu>, String> {
    let lib_dir = lib_dir(&FMU_CRATES.map(|(package, _)| package))?;
    let mut out = Vec::new();
    for (_, id) in FMU_CRATES {
        let (so, xml_path, xml) = library_and_description(
            lib_dir.join(format!("lib{id}.so")),
            "cargo build --release -p fmu-plant -p fmu-controller` (or `cargo xtask package-fmu",
            &format!("modelDescription/{id}.xml"),
        )?;
        let md =
            ModelDescription::parse(&xml).map_err(|e| format!("{}: {e}", xml_path.display()))?;
        if md.model_identifier != id {
            return Err(format!(
                "{}: modelIdentifier {} != {id}",
                xml_path.display(),
                md.model_identifier
            ));
        }
        let api = Api::load(&so)?;
        out.push(Fmu { id, so, md, api });
    }
    Ok(out)
}

/// Both FMUs, built, loaded and described (once per process).
pub fn fmus() -> &'static [Fmu] {
    static FMUS: OnceLock<Result<Vec<Fmu>, String>> = OnceLock::new();
    match FMUS.get_or_init(load) {
        Ok(f) => f,
        Err(e) => panic!("cannot load the FMUs under test: {e}"),
    }
}

pub fn fmu(id: &str) -> &'static Fmu {
    fmus()
        .iter()
        .find(|f| f.id == id)
        .unwrap_or_else(|| panic!("no FMU {id}"))
}
