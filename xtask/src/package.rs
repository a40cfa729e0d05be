//! `cargo xtask package-fmu`: release-build every FMU crate and write
//! `target/fmu/<modelIdentifier>.fmu` with modelDescription.xml,
//! binaries/linux64/<modelIdentifier>.so and documentation/index.html.
//! Zip entries carry a fixed timestamp (1980-01-01, zip's epoch), so the same
//! sources give the same archive.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::fmus::{FMUS, FmuCrate};
use crate::paths::{cargo, fmu_dir, release_library, workspace_root};

/// `cargo build --release -p <every FMU crate>`.
pub fn build_release() -> Result<(), String> {
    let mut cmd = Command::new(cargo());
    cmd.current_dir(workspace_root())
        .args(["build", "--release"]);
    for fmu in FMUS {
        cmd.args(["-p", fmu.package]);
    }
    let status = cmd.status().map_err(|e| format!("running cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --release failed ({status})"));
    }
    Ok(())
}

/// Writes `<dir>/<modelIdentifier>.fmu` from the already built library.
pub fn package_one(fmu: &FmuCrate, dir: &Path) -> Result<(PathBuf, String), String> {
    let info = (fmu.info)();
    let id = info.model_identifier;
    if fmu.lib_name != id {
        return Err(format!(
            "{}: lib name {} differs from modelIdentifier {id}",
            fmu.package, fmu.lib_name
        ));
    }
    let xml =
        fmi2_export::xml::model_description(info).map_err(|e| format!("{}: {e}", fmu.package))?;
    let guid = fmi2_export::guid::guid(info)?;
    let html = crate::html::documentation(info, &guid, fmu.documentation_html);
    let so_path = release_library(fmu.lib_name);
    let so = std::fs::read(&so_path).map_err(|e| format!("reading {}: {e}", so_path.display()))?;

    std::fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    let path = dir.join(format!("{id}.fmu"));
    let file =
        std::fs::File::create(&path).map_err(|e| format!("creating {}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    let entries: [(String, &[u8], u32); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), &so, 0o755),
        ("documentation/index.html".into(), html.as_bytes(), 0o644),
    ];
    for (name, data, mode) in entries {
        zip.start_file(name.as_str(), options.unix_permissions(mode))
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("finishing {}: {e}", path.display()))?;
    Ok((path, guid))
}

pub fn run() -> Result<(), String> {
    build_release()?;
    let dir = fmu_dir();
    for fmu in FMUS {
        let (path, guid) = package_one(fmu, &dir)?;
        println!("wrote {} (GUID {guid})", path.display());
    }
    // The system description (SSP with both FMUs inside, OspSystemStructure.xml)
    // comes from the one connection table (aiauv-system), so it is written after the
    // FMUs it embeds.
    let written = aiauv_system::write_system_files(&dir)
        .map_err(|e| format!("writing the system files: {e}"))?;
    for path in written {
        println!("wrote {}", path.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use std::io::Read;

    use super::*;

    /// The archive has the FMI 2.0 layout, and its files are the generated
    /// XML, the built library and the documentation, byte for byte.
    #[test]
    fn packaged_fmus_have_the_standard_layout() {
        build_release().unwrap();
        let dir = crate::paths::target_dir().join("xtask-tests/package");
        for fmu in FMUS {
            let (path, guid) = package_one(fmu, &dir).unwrap();
            let info = (fmu.info)();
            let id = info.model_identifier;
            let mut zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
            let mut names: Vec<String> =
                zip.file_names().map(|n| n.unwrap().into_owned()).collect();
            names.sort();
            assert_eq!(
                names,
                [
                    format!("binaries/linux64/{id}.so"),
                    "documentation/index.html".into(),
                    "modelDescription.xml".into()
                ]
            );
            let mut read = |name: &str| {
                let mut buf = Vec::new();
                zip.by_name(name).unwrap().read_to_end(&mut buf).unwrap();
                buf
            };
            let xml = String::from_utf8(read("modelDescription.xml")).unwrap();
            assert_eq!(xml, fmi2_export::xml::model_description(info).unwrap());
            assert!(xml.contains(&guid));
            assert_eq!(
                read(&format!("binaries/linux64/{id}.so")),
                std::fs::read(release_library(fmu.lib_name)).unwrap()
            );
            let html = String::from_utf8(read("documentation/index.html")).unwrap();
            assert!(html.contains(&guid) && html.contains(fmu.documentation_html));
            for v in &info.variables {
                assert!(
                    html.contains(&format!("<code>{}</code>", crate::html::escape(&v.name))),
                    "{}",
                    v.name
                );
            }
            // Packaging twice gives the same bytes (fixed timestamps).
            let first = std::fs::read(&path).unwrap();
            package_one(fmu, &dir).unwrap();
            assert_eq!(std::fs::read(&path).unwrap(), first);
        }
    }
}
