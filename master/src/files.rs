//! Reading a system file: the .ssd and the FMU archives it names, from an
//! .ssp archive or from beside an .ssd.

use std::collections::HashMap;
use std::io::Read as _;
use std::path::{Path, PathBuf};

use aiauv_system::{SystemDescription, parse_ssd, source_file_name};

use crate::error::{MasterError, PACKAGE_HINT};

/// The .ssd text and, per component, the FMU archive bytes.
pub struct SystemFiles {
    pub ssd_label: String,
    pub ssd: String,
    /// component source -> (label for messages, bytes)
    pub fmus: HashMap<String, (String, Vec<u8>)>,
}

impl SystemFiles {
    /// Replaces every FMU by the FMI 3.0 archive of the same name in `3.0/`
    /// beside the system file `system` (target/fmu/3.0/aiauv_plant.fmu).
    pub fn use_fmi3_beside(&mut self, system: &Path) -> Result<(), MasterError> {
        let dir = system.parent().unwrap_or(Path::new(".")).join("3.0");
        for (label, bytes) in self.fmus.values_mut() {
            let p = dir.join(&*label);
            if !p.is_file() {
                return Err(MasterError::Missing {
                    path: p,
                    what: format!("the FMI 3.0 build of {label} (--fmi 3)"),
                });
            }
            *bytes = std::fs::read(&p).map_err(io_err(&p))?;
            *label = format!("3.0/{label}");
        }
        Ok(())
    }
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> MasterError + '_ {
    move |error| MasterError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// Reads one FMU archive by its component source; `None` if it is absent.
type FmuReader = Box<dyn FnMut(&str) -> Result<Option<Vec<u8>>, MasterError>>;

/// The .ssd text of an .ssp archive and a reader of the FMUs it holds.
fn open_ssp(path: &Path, label: &str) -> Result<(String, FmuReader), MasterError> {
    let bytes = std::fs::read(path).map_err(io_err(path))?;
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes)).map_err(|e| {
        MasterError::Other(format!(
            "{label} is not a readable SSP archive ({e}); {}",
            PACKAGE_HINT
        ))
    })?;
    let mut ssd = String::new();
    zip.by_name("SystemStructure.ssd")
        .map_err(|_| {
            MasterError::Other(format!(
                "{label} has no SystemStructure.ssd; {}",
                PACKAGE_HINT
            ))
        })?
        .read_to_string(&mut ssd)
        .map_err(io_err(path))?;
    let p = path.to_path_buf();
    let reader: FmuReader = Box::new(move |source: &str| {
        let mut f = match zip.by_name(source) {
            Ok(f) => f,
            Err(_) => return Ok(None),
        };
        let mut v = Vec::new();
        f.read_to_end(&mut v).map_err(|error| MasterError::Io {
            path: p.clone(),
            error,
        })?;
        Ok(Some(v))
    });
    Ok((ssd, reader))
}

/// The text of a loose .ssd and a reader of the FMUs beside it.
fn open_ssd(path: &Path) -> Result<(String, FmuReader), MasterError> {
    let ssd = std::fs::read_to_string(path).map_err(io_err(path))?;
    let dir = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let reader: FmuReader = Box::new(move |source: &str| {
        let p = dir.join(source);
        if !p.is_file() {
            return Ok(None);
        }
        std::fs::read(&p)
            .map(Some)
            .map_err(|error| MasterError::Io {
                path: p.clone(),
                error,
            })
    });
    Ok((ssd, reader))
}

/// An .ssp carries copies of the FMUs: if the packaged FMU beside it
/// differs, the .ssp was not rewritten after the FMUs were.
fn check_ssp_is_current(
    path: &Path,
    label: &str,
    fmus: &HashMap<String, (String, Vec<u8>)>,
) -> Result<(), MasterError> {
    let Some(dir) = path.parent() else {
        return Ok(());
    };
    for (label_fmu, bytes) in fmus.values() {
        let beside = dir.join(label_fmu);
        if let Ok(current) = std::fs::read(&beside)
            && current != *bytes
        {
            return Err(MasterError::Other(format!(
                "{label} is stale: its copy of {label_fmu} differs from {} beside it; {}",
                beside.display(),
                PACKAGE_HINT
            )));
        }
    }
    Ok(())
}

/// Reads the .ssd and the FMU archives it names, from an .ssp or beside an .ssd.
pub fn read_system_files(path: &Path) -> Result<(SystemDescription, SystemFiles), MasterError> {
    if !path.exists() {
        return Err(MasterError::Missing {
            path: path.to_path_buf(),
            what: "the system file".into(),
        });
    }
    let is_ssp = path.extension().is_some_and(|e| e == "ssp");
    let label = path.display().to_string();
    let (ssd, mut reader) = if is_ssp {
        open_ssp(path, &label)?
    } else {
        open_ssd(path)?
    };
    let sys = parse_ssd(&ssd).map_err(|error| MasterError::Ssd {
        file: format!("{label} (SystemStructure.ssd)"),
        error,
    })?;
    let mut fmus = HashMap::new();
    for c in &sys.components {
        let Some(bytes) = reader(&c.source)? else {
            return Err(MasterError::Missing {
                path: if is_ssp {
                    PathBuf::from(format!("{label}!/{}", c.source))
                } else {
                    path.with_file_name(&c.source)
                },
                what: format!("the FMU of component '{}'", c.name),
            });
        };
        fmus.insert(
            c.source.clone(),
            (source_file_name(&c.source).to_string(), bytes),
        );
    }
    if is_ssp {
        check_ssp_is_current(path, &label, &fmus)?;
    }
    Ok((
        sys,
        SystemFiles {
            ssd_label: label,
            ssd,
            fmus,
        },
    ))
}
