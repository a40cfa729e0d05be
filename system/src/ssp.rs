//! The SSP archive `aiauv_tracking.ssp` (the .ssd with both FMUs inside) and
//! `OspSystemStructure.xml`, written beside the packaged FMUs, and whether an
//! archive on disk is still what they give.

use std::io::{self, Write as _};
use std::path::{Path, PathBuf};

use crate::description::{
    SystemDescription, source_file_name, tracking_system, tracking_system_with,
};
use crate::osp::osp_xml;
use crate::scenario::Scenario;
use crate::ssd::ssd_xml;
use crate::table::{COMPONENTS, Measurement};
use crate::{OSP_FILE, SSP_FILE};

/// Why the system files could not be written.
#[derive(Debug)]
pub enum SystemFilesError {
    /// An FMU the system needs is not in the folder.
    MissingFmu(PathBuf),
    Io(PathBuf, io::Error),
    Zip(PathBuf, zip::result::ZipError),
}

impl std::fmt::Display for SystemFilesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SystemFilesError::MissingFmu(p) => write!(
                f,
                "{} does not exist: build and package the FMUs first (cargo xtask package-fmu)",
                p.display()
            ),
            SystemFilesError::Io(p, e) => write!(f, "{}: {e}", p.display()),
            SystemFilesError::Zip(p, e) => write!(f, "{}: {e}", p.display()),
        }
    }
}

impl std::error::Error for SystemFilesError {}

/// The SSP archive of `sys` as bytes: `SystemStructure.ssd` first, then the
/// FMUs under `resources/`, read from `fmu_dir` (stored uncompressed: an FMU is
/// already a deflated zip). Entries carry a fixed timestamp so that the archive
/// depends only on its content.
pub fn ssp_bytes(sys: &SystemDescription, fmu_dir: &Path) -> Result<Vec<u8>, SystemFilesError> {
    use zip::write::SimpleFileOptions;
    let mut fmus = Vec::new();
    for c in &sys.components {
        let path = fmu_dir.join(source_file_name(&c.source));
        if !path.is_file() {
            return Err(SystemFilesError::MissingFmu(path));
        }
        let bytes = std::fs::read(&path).map_err(|e| SystemFilesError::Io(path.clone(), e))?;
        fmus.push((c.source.clone(), bytes));
    }
    let ssp_path = fmu_dir.join(SSP_FILE);
    let zerr = |e| SystemFilesError::Zip(ssp_path.clone(), e);
    let ierr = |e| SystemFilesError::Io(ssp_path.clone(), e);
    let mut zip = zip::ZipWriter::new(io::Cursor::new(Vec::new()));
    let when = zip::DateTime::from_date_and_time(2000, 1, 1, 0, 0, 0).expect("a valid date");
    let deflated = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(when);
    let stored = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .last_modified_time(when);
    zip.start_file("SystemStructure.ssd", deflated)
        .map_err(zerr)?;
    zip.write_all(ssd_xml(sys).as_bytes()).map_err(ierr)?;
    zip.add_directory("resources/", stored).map_err(zerr)?;
    for (name, bytes) in fmus {
        zip.start_file(name, stored).map_err(zerr)?;
        zip.write_all(&bytes).map_err(ierr)?;
    }
    Ok(zip.finish().map_err(zerr)?.into_inner())
}

/// Writes `aiauv_tracking.ssp` and `OspSystemStructure.xml` of the default
/// scenario into `fmu_dir`, beside `aiauv_plant.fmu` and
/// `aiauv_controller.fmu`, which must exist, then the sensed variant
/// (`aiauv_tracking_sensed.ssp`, `OspSystemStructure_sensed.xml`: the
/// controller measures `plant.xi_measured`). Returns the written paths, the
/// default system's two first. Called by `cargo xtask package-fmu` after the
/// FMUs are packaged.
pub fn write_system_files(fmu_dir: &Path) -> Result<Vec<PathBuf>, SystemFilesError> {
    let mut written = Vec::new();
    for m in Measurement::ALL {
        let (ssp, osp) = m.file_names();
        let sys = tracking_system_with(&Scenario::default(), m);
        written.extend(write_named(&sys, fmu_dir, ssp, osp)?);
    }
    Ok(written)
}

/// [`write_system_files`] for any system description, under the default
/// system's names (`aiauv_tracking.ssp`, `OspSystemStructure.xml`).
pub fn write_system_files_for(
    sys: &SystemDescription,
    fmu_dir: &Path,
) -> Result<Vec<PathBuf>, SystemFilesError> {
    write_named(sys, fmu_dir, SSP_FILE, OSP_FILE)
}

fn write_named(
    sys: &SystemDescription,
    fmu_dir: &Path,
    ssp_name: &str,
    osp_name: &str,
) -> Result<Vec<PathBuf>, SystemFilesError> {
    let ssp = ssp_bytes(sys, fmu_dir)?;
    let ssp_path = fmu_dir.join(ssp_name);
    let osp_path = fmu_dir.join(osp_name);
    write_atomically(&ssp_path, &ssp)?;
    write_atomically(&osp_path, osp_xml(sys).as_bytes())?;
    Ok(vec![ssp_path, osp_path])
}

/// Writes through a temporary file and a rename, so that a master reading the
/// file concurrently never sees half of it.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), SystemFilesError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes).map_err(|e| SystemFilesError::Io(tmp.clone(), e))?;
    std::fs::rename(&tmp, path).map_err(|e| SystemFilesError::Io(path.to_path_buf(), e))
}

/// Whether the .ssp at `ssp` is what [`write_system_files`] would write now:
/// the default system's `SystemStructure.ssd` and byte-identical copies of the
/// FMUs in `fmu_dir`.
pub fn ssp_is_current(ssp: &Path, fmu_dir: &Path) -> bool {
    let Ok(bytes) = std::fs::read(ssp) else {
        return false;
    };
    let Ok(mut zip) = zip::ZipArchive::new(io::Cursor::new(bytes)) else {
        return false;
    };
    let mut ssd = String::new();
    match zip.by_name("SystemStructure.ssd") {
        Ok(mut f) => {
            if io::Read::read_to_string(&mut f, &mut ssd).is_err() {
                return false;
            }
        }
        Err(_) => return false,
    }
    if ssd != ssd_xml(&tracking_system(&Scenario::default())) {
        return false;
    }
    for (_, id) in COMPONENTS {
        let Ok(beside) = std::fs::read(fmu_dir.join(format!("{id}.fmu"))) else {
            return false;
        };
        let Ok(mut entry) = zip.by_name(&format!("resources/{id}.fmu")) else {
            return false;
        };
        let mut inside = Vec::new();
        if io::Read::read_to_end(&mut entry, &mut inside).is_err() || inside != beside {
            return false;
        }
    }
    true
}
