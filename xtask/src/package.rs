//! `cargo xtask package-fmu`: release-build every FMU crate for glibc 2.17
//! and write `target/fmu/<modelIdentifier>.fmu` with modelDescription.xml,
//! binaries/linux64/<modelIdentifier>.so and documentation/index.html.
//!
//! The libraries are built by `cargo zigbuild --release --target
//! x86_64-unknown-linux-gnu.2.17`: the same rustc, target, profile and
//! sources as a plain `cargo build --release`, linked by zig against stubs
//! of glibc 2.17's libraries, so every glibc symbol binds to the version it
//! had in 2.17 and the FMUs load on any Linux with glibc >= 2.17 (RHEL 7
//! onwards). The tests in this module check that of the packaged binaries.
//! Zip entries carry a fixed timestamp (1980-01-01, zip's epoch), so the same
//! sources give the same archive.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::fmus::{FMUS, FmuCrate};
use crate::paths::{PACKAGE_TARGET, cargo, fmu_dir, packaged_library, workspace_root};
use crate::setup::{cargo_zigbuild, zig};

/// `cargo zigbuild --release --target x86_64-unknown-linux-gnu.2.17 -p <every
/// FMU crate>`, with the zig and cargo-zigbuild that `cargo xtask setup`
/// installs into `.tools/zig/`.
pub fn build_release() -> Result<(), String> {
    let (zigbuild, zig) = (cargo_zigbuild(), zig());
    if !(zigbuild.is_file() && zig.is_file()) {
        return Err(format!(
            "{} or {} is missing: run `cargo xtask setup`",
            zigbuild.display(),
            zig.display()
        ));
    }
    let mut cmd = Command::new(&zigbuild);
    cmd.current_dir(workspace_root())
        .env("CARGO", cargo())
        .env("CARGO_ZIGBUILD_ZIG_PATH", &zig)
        .args(["zigbuild", "--release", "--target", PACKAGE_TARGET]);
    for fmu in FMUS {
        cmd.args(["-p", fmu.package, "-p", fmu.package3]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("running {}: {e}", zigbuild.display()))?;
    if !status.success() {
        return Err(format!(
            "cargo zigbuild --release --target {PACKAGE_TARGET} failed ({status})"
        ));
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
    let so_path = packaged_library(fmu.lib_name);
    let so = std::fs::read(&so_path).map_err(|e| format!("reading {}: {e}", so_path.display()))?;

    let entries = vec![
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        (format!("binaries/linux64/{id}.so"), &so[..], 0o755),
        ("documentation/index.html".into(), html.as_bytes(), 0o644),
    ];
    let path = write_zip(&dir.join(format!("{id}.fmu")), entries)?;
    Ok((path, guid))
}

/// Writes an FMU archive: the entries (name, bytes, unix mode) deflated, with
/// a fixed date, so that the same inputs give the same bytes.
fn write_zip(path: &Path, entries: Vec<(String, &[u8], u32)>) -> Result<PathBuf, String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("creating {}: {e}", dir.display()))?;
    }
    let file =
        std::fs::File::create(path).map_err(|e| format!("creating {}: {e}", path.display()))?;
    let mut zip = ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default());
    for (name, data, mode) in entries {
        zip.start_file(name.as_str(), options.unix_permissions(mode))
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("finishing {}: {e}", path.display()))?;
    Ok(path.to_path_buf())
}

/// The FMI 3.0 FMU of `fmu` in `dir` (target/fmu/3.0/<id>.fmu): the FMI 3.0
/// modelDescription.xml and terminalsAndIcons.xml of the same table, the FMI
/// 3.0 library of the same model (glibc 2.17 build) under
/// `binaries/x86_64-linux/` (FMI 3.0's platform tuple), the documentation.
pub fn package_one3(fmu: &FmuCrate, dir: &Path) -> Result<(PathBuf, String), String> {
    let info = (fmu.info)();
    let id = info.model_identifier;
    let xml = fmi2_export::fmi3::xml::model_description(info)
        .map_err(|e| format!("{} (FMI 3.0): {e}", fmu.package3))?;
    let terminals = fmi2_export::fmi3::xml::terminals_and_icons(info)?;
    let token = fmi2_export::fmi3::xml::instantiation_token(info)?;
    let html = crate::html::documentation(info, &token, fmu.documentation_html);
    let so_path = packaged_library(fmu.lib_name3);
    let so = std::fs::read(&so_path).map_err(|e| format!("reading {}: {e}", so_path.display()))?;

    let mut entries: Vec<(String, &[u8], u32)> = vec![
        ("modelDescription.xml".into(), xml.as_bytes(), 0o644),
        (format!("binaries/x86_64-linux/{id}.so"), &so, 0o755),
        ("documentation/index.html".into(), html.as_bytes(), 0o644),
    ];
    if let Some(t) = &terminals {
        entries.push((
            "terminalsAndIcons/terminalsAndIcons.xml".into(),
            t.as_bytes(),
            0o644,
        ));
    }
    let path = write_zip(&dir.join(format!("{id}.fmu")), entries)?;
    Ok((path, token))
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
    let dir3 = dir.join("3.0");
    for fmu in FMUS {
        let (path, token) = package_one3(fmu, &dir3)?;
        println!(
            "wrote {} (FMI 3.0, instantiationToken {token})",
            path.display()
        );
    }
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

    /// Packages `fmu` into `dir` (after building every FMU library) and opens
    /// the archive; with its GUID.
    fn package_and_open(fmu: &FmuCrate, dir: &Path) -> (zip::ZipArchive<std::fs::File>, String) {
        build_release().unwrap();
        let (path, guid) = package_one(fmu, dir).unwrap();
        let zip = zip::ZipArchive::new(std::fs::File::open(&path).unwrap()).unwrap();
        (zip, guid)
    }

    /// The archive has the FMI 2.0 layout, and its files are the generated
    /// XML, the built library and the documentation, byte for byte.
    #[test]
    fn packaged_fmus_have_the_standard_layout() {
        let dir = crate::paths::target_dir().join("xtask-tests/package");
        for fmu in FMUS {
            let (mut zip, guid) = package_and_open(fmu, &dir);
            let info = (fmu.info)();
            let id = info.model_identifier;
            let path = dir.join(format!("{id}.fmu"));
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
                std::fs::read(packaged_library(fmu.lib_name)).unwrap()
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

    /// The highest glibc version a packaged binary may need: the FMUs must
    /// load on every Linux since glibc 2.17 (RHEL 7, Ubuntu 14.04, Debian 8).
    const MAX_GLIBC: (u32, u32) = (2, 17);

    /// The libraries a packaged binary may load (DT_NEEDED): libc, libm, the
    /// unwinder and the dynamic loader; and libpthread, libdl and librt,
    /// which Rust's std links on x86_64-unknown-linux-gnu and which were
    /// separate parts of glibc until 2.34 (stubs there since), so a glibc
    /// 2.17 system has them as glibc's own files. zig links LLVM's libunwind
    /// statically in place of libgcc_s, which is allowed but not required.
    const ALLOWED_NEEDED: [&str; 7] = [
        "libc.so.6",
        "libm.so.6",
        "libgcc_s.so.1",
        "ld-linux-x86-64.so.2",
        "libpthread.so.0",
        "libdl.so.2",
        "librt.so.1",
    ];

    fn tool_output(tool: &str, args: &[&str], file: &Path) -> String {
        let out = Command::new(tool)
            .args(args)
            .arg(file)
            .output()
            .unwrap_or_else(|e| {
                panic!("cannot run {tool} (Debian: apt-get install binutils): {e}")
            });
        assert!(
            out.status.success(),
            "{tool} {args:?} {} failed: {}",
            file.display(),
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).expect("UTF-8 output")
    }

    /// Every `GLIBC_x.y[.z]` version named in a text, as (major, minor);
    /// anything else after `GLIBC_` (GLIBC_PRIVATE) is an error.
    fn glibc_versions(text: &str) -> Result<Vec<(u32, u32)>, String> {
        text.split("GLIBC_")
            .skip(1)
            .map(|rest| {
                let v: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_digit() || *c == '.')
                    .collect();
                let mut parts = v.split('.').map(str::parse::<u32>);
                match (parts.next(), parts.next()) {
                    (Some(Ok(major)), Some(Ok(minor))) => Ok((major, minor)),
                    _ => Err(format!(
                        "GLIBC_{}",
                        rest.split_whitespace().next().unwrap_or("")
                    )),
                }
            })
            .collect()
    }

    #[test]
    fn glibc_versions_are_read_from_objdump_lines() {
        let lines = "0000000000000000      DF *UND*\t0000000000000000 (GLIBC_2.14) memcpy\n\
                     0000000000000000      DF *UND*\t0000000000000000  GLIBC_2.2.5 free\n\
                     0000000000000000  w   D  *UND*\t0000000000000000  Base        gettid\n";
        assert_eq!(glibc_versions(lines).unwrap(), [(2, 14), (2, 2)]);
        assert_eq!(glibc_versions("x GLIBC_2.34 y").unwrap(), [(2, 34)]);
        assert!(glibc_versions("(GLIBC_PRIVATE) _dl_x").is_err());
    }

    /// Every dynamic symbol of each packaged binary, imported or exported,
    /// needs at most GLIBC_2.17, and the binary loads only the libraries of
    /// [`ALLOWED_NEEDED`]: the binary read is the one inside the .fmu.
    #[test]
    fn packaged_binaries_need_at_most_glibc_2_17() {
        let dir = crate::paths::target_dir().join("xtask-tests/glibc");
        for fmu in FMUS {
            let (mut zip, _) = package_and_open(fmu, &dir);
            let id = (fmu.info)().model_identifier;
            let mut so = Vec::new();
            zip.by_name(&format!("binaries/linux64/{id}.so"))
                .unwrap()
                .read_to_end(&mut so)
                .unwrap();
            let so_path = dir.join(format!("{id}.so"));
            std::fs::write(&so_path, &so).unwrap();

            // objdump -T: one line per dynamic symbol with its version, e.g.
            // `(GLIBC_2.14) memcpy` (imports) or `Base fmi2DoStep` (exports).
            let symbols = tool_output("objdump", &["-T", "-w"], &so_path);
            let mut checked = 0;
            for line in symbols.lines().filter(|l| l.contains("GLIBC_")) {
                for v in glibc_versions(line).unwrap_or_else(|e| panic!("{id}: {e} in {line:?}")) {
                    assert!(v <= MAX_GLIBC, "{id}: needs GLIBC_{}.{}: {line}", v.0, v.1);
                    checked += 1;
                }
            }
            assert!(
                checked > 10,
                "{id}: objdump -T listed {checked} glibc symbols:\n{symbols}"
            );
            // readelf -V: the versions required of each library (a version
            // can be required without a symbol objdump shows).
            let needs = tool_output("readelf", &["-V", "-W"], &so_path);
            for v in glibc_versions(&needs).unwrap_or_else(|e| panic!("{id}: {e}")) {
                assert!(
                    v <= MAX_GLIBC,
                    "{id}: readelf -V requires GLIBC_{}.{}",
                    v.0,
                    v.1
                );
            }

            let dynamic = tool_output("readelf", &["-d", "-W"], &so_path);
            let needed: Vec<&str> = dynamic
                .lines()
                .filter(|l| l.contains("(NEEDED)"))
                .filter_map(|l| l.split('[').nth(1)?.split(']').next())
                .collect();
            assert!(needed.contains(&"libc.so.6"), "{id}: NEEDED {needed:?}");
            for lib in &needed {
                assert!(
                    ALLOWED_NEEDED.contains(lib),
                    "{id}: needs {lib} (NEEDED {needed:?}), beyond {ALLOWED_NEEDED:?}"
                );
            }
        }
    }
}
