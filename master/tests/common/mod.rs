//! Test FMUs packaged from the current sources: the shared libraries cargo
//! builds for the FMU crates (a crate with crate-type cdylib + rlib is
//! compiled to both, next to this test binary in target/<profile>/deps), with
//! the modelDescription.xml the export layer generates. So the master is
//! always tested against the code in the tree, never a stale target/fmu.

#![allow(dead_code)]

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use aiauv_system::{CONTROLLER_ID, PLANT_ID};
use fmi2_export::{Model, ModelInfo};

pub fn fmu_infos() -> [(&'static str, &'static ModelInfo); 2] {
    [
        (PLANT_ID, aiauv_plant_model::PlantModel::info()),
        (
            CONTROLLER_ID,
            aiauv_controller_model::ControllerModel::info(),
        ),
    ]
}

/// The release shared library `lib<id>.so` of an FMU (`lib<id>_fmi3.so`: its
/// FMI 3.0 build), built once per test process by `cargo build --release -p
/// fmu-plant -p fmu-controller` and their `-fmi3` packages (cargo
/// decides from the sources, so a test never runs a stale library). This is
/// the native build; `cargo xtask package-fmu` links the same sources for
/// glibc 2.17 into target/x86_64-unknown-linux-gnu/release, a separate
/// output, so neither rebuilds the other.
pub fn shared_library(id: &str) -> PathBuf {
    static BUILT: std::sync::OnceLock<()> = std::sync::OnceLock::new();
    BUILT.get_or_init(|| {
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = std::process::Command::new(cargo)
            .current_dir(aiauv_system::layout::workspace_root())
            .args([
                "build",
                "--release",
                "--quiet",
                "-p",
                "fmu-plant",
                "-p",
                "fmu-controller",
                "-p",
                "fmu-plant-fmi3",
                "-p",
                "fmu-controller-fmi3",
            ])
            .status()
            .expect("cargo runs");
        assert!(
            status.success(),
            "building the FMU libraries failed ({status})"
        );
    });
    let p = aiauv_system::layout::target_dir()
        .join("release")
        .join(format!("lib{id}.so"));
    assert!(p.is_file(), "cargo did not build {}", p.display());
    p
}

/// Writes `<dir>/<id>.fmu` from a modelDescription text and a shared library.
pub fn write_fmu(dir: &Path, id: &str, model_description: &str, so: &Path) {
    write_fmu_with(dir, id, model_description, so, "linux64");
}

/// The FMI 3.0 FMUs, as `cargo xtask package-fmu` writes them, in `3.0/`
/// of [`fmu_dir`] (where `RunOptions::fmi3` looks for them).
pub fn fmi3_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = fmu_dir().join("3.0");
        std::fs::create_dir_all(&d).unwrap();
        for (id, info) in fmu_infos() {
            let xml = fmi2_export::fmi3::xml::model_description(info).expect("model description");
            let so = shared_library(&format!("{id}_fmi3"));
            write_fmu_with(&d, id, &xml, &so, "x86_64-linux");
        }
        d
    })
}

fn write_fmu_with(dir: &Path, id: &str, model_description: &str, so: &Path, platform: &str) {
    use zip::write::SimpleFileOptions;
    let f = std::fs::File::create(dir.join(format!("{id}.fmu"))).unwrap();
    let mut zip = zip::ZipWriter::new(f);
    let o = SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", o).unwrap();
    zip.write_all(model_description.as_bytes()).unwrap();
    zip.start_file(
        format!("binaries/{platform}/{id}.so"),
        o.unix_permissions(0o755),
    )
    .unwrap();
    zip.write_all(&std::fs::read(so).unwrap()).unwrap();
    zip.finish().unwrap();
}

/// A fresh folder under the system temp dir.
pub fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aiauv-master-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Packages both FMUs into `dir`, plus the system files of both variants
/// (`aiauv_tracking.ssp`; `aiauv_tracking_sensed.ssp`, whose controller
/// measures `plant.xi_measured`), as `cargo xtask package-fmu` writes them.
pub fn package_into(dir: &Path) {
    for (id, info) in fmu_infos() {
        let xml = fmi2_export::xml::model_description(info).expect("model description");
        write_fmu(dir, id, &xml, &shared_library(id));
    }
    aiauv_system::write_system_files(dir).expect("system files");
}

/// The sensed variant's .ssp of the test FMUs.
pub fn sensed_ssp() -> PathBuf {
    fmu_dir().join(aiauv_system::SSP_SENSED_FILE)
}

/// A folder with both test FMUs and the default system files, made once per test binary.
pub fn fmu_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let d = temp_dir("fmus");
        package_into(&d);
        d
    })
}

/// The default .ssp of the test FMUs.
pub fn ssp() -> PathBuf {
    fmu_dir().join(aiauv_system::SSP_FILE)
}

/// A loose-.ssd layout (`<dir>/SystemStructure.ssd`, FMUs in `<dir>/resources/`)
/// with the given .ssd text.
pub fn loose_ssd(name: &str, ssd: &str) -> PathBuf {
    let d = temp_dir(name);
    std::fs::create_dir_all(d.join("resources")).unwrap();
    for (id, _) in fmu_infos() {
        std::fs::copy(
            fmu_dir().join(format!("{id}.fmu")),
            d.join("resources").join(format!("{id}.fmu")),
        )
        .unwrap();
    }
    let p = d.join("SystemStructure.ssd");
    std::fs::write(&p, ssd).unwrap();
    p
}

/// The `--set` arguments of a run whose plant FMU fails within a few steps:
/// pitched up by 1.5 rad at 1 rad/s with the joint motors' limits lifted
/// (with them, 20 N m, the loop stays bounded), the demanded joint torques
/// make the plant's state non-finite, which it refuses.
pub fn failing_fmu_sets() -> Vec<String> {
    let mut args: Vec<String> = [
        "--set",
        "plant.xi0[5]=1.5",
        "--set",
        "plant.zeta0[5]=1.0",
        "--set",
        "controller.xi[5]=1.5",
    ]
    .map(String::from)
    .to_vec();
    for j in 1..=8 {
        for c in ["plant", "controller"] {
            args.push("--set".into());
            args.push(format!("{c}.tau_q_max[{j}]=1e300"));
        }
    }
    args
}
