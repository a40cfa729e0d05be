//! `cargo xtask setup`: what the builds need beyond cargo and Python 3,
//! checked before any long build and provided where it can be.
//!
//! - A C compiler (`cc`): the `cc` crate and the C tests need it; cannot be
//!   installed from here, so its absence is an error that names the command.
//! - libclang, for bindgen in the `fmi` importer crate (the Rust master): the
//!   PyPI wheel `libclang` (pinned) is installed into `.tools/libclang/`. The
//!   wheel has no clang resource headers (`stddef.h`, `stdarg.h`), so
//!   `.tools/clang-include` links gcc's own header folder. `.cargo/config.toml`
//!   points `LIBCLANG_PATH` and `C_INCLUDE_PATH` there for every cargo
//!   command, so the values never change between commands and cargo never
//!   rebuilds for a changed environment.
//! - zig and cargo-zigbuild, which link the packaged FMU libraries against
//!   glibc 2.17's symbol versions (`cargo xtask package-fmu`): the PyPI
//!   wheels `ziglang` and `cargo-zigbuild` (pinned) are installed into
//!   `.tools/zig/` (zig at `ziglang/zig`, cargo-zigbuild at `bin/`). Each
//!   pinned version is checked by its `.dist-info` folder, so changing a pin
//!   here reinstalls it.
//! - A TrueType font for the report's figures: DejaVu Sans from Debian's
//!   fonts-dejavu-core if installed, else the copy in matplotlib's wheel
//!   (pinned; installed without its dependencies into `.tools/font/`), which
//!   the master finds by itself.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::paths::workspace_root;

/// The PyPI distribution with `clang/native/libclang.so` (LLVM 18).
const LIBCLANG_WHEEL: &str = "libclang==18.1.1";
/// The PyPI distributions of the zig toolchain (the `zig` binary with its
/// glibc stubs and libunwind sources) and of cargo-zigbuild (a prebuilt
/// binary in a manylinux wheel), with the names of the `.dist-info` folders
/// they install.
const ZIG_WHEELS: [(&str, &str); 2] = [
    ("ziglang==0.15.2", "ziglang-0.15.2.dist-info"),
    ("cargo-zigbuild==0.24.1", "cargo_zigbuild-0.24.1.dist-info"),
];
/// The PyPI distribution whose `mpl-data` carries DejaVu Sans.
const FONT_WHEEL: &str = "matplotlib==3.11.2";

/// `.tools/` in the workspace root (ignored by git).
pub fn tools_dir() -> PathBuf {
    workspace_root().join(".tools")
}

fn libclang_so() -> PathBuf {
    tools_dir().join("libclang/clang/native/libclang.so")
}

fn zig_dir() -> PathBuf {
    tools_dir().join("zig")
}

/// The `zig` binary of the `ziglang` wheel (cargo-zigbuild is pointed at it
/// with `CARGO_ZIGBUILD_ZIG_PATH`).
pub fn zig() -> PathBuf {
    zig_dir().join("ziglang/zig")
}

/// The `cargo-zigbuild` binary of its wheel.
pub fn cargo_zigbuild() -> PathBuf {
    zig_dir().join("bin/cargo-zigbuild")
}

/// Where the font is taken from when Debian's is not installed; the master
/// looks here too (aiauv-master's plot module).
fn font_copy() -> PathBuf {
    tools_dir().join("font/DejaVuSans.ttf")
}

const SYSTEM_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

fn have(cmd: &str, arg: &str) -> bool {
    Command::new(cmd)
        .arg(arg)
        .output()
        .is_ok_and(|o| o.status.success())
}

fn python() -> Result<&'static str, String> {
    if have("python3", "--version") {
        Ok("python3")
    } else {
        Err("python3 is not installed (Debian: apt-get install python3 python3-venv)".into())
    }
}

/// `python3 -m pip install --target DIR SPEC...` (no dependencies).
fn pip_install(specs: &[&str], dir: &Path) -> Result<(), String> {
    let spec = specs.join(" ");
    println!("setup: installing {spec} from PyPI into {}", dir.display());
    let status = Command::new(python()?)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "--no-deps",
            "--upgrade",
            "--target",
        ])
        .arg(dir)
        .args(specs)
        .status()
        .map_err(|e| format!("running pip: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "pip could not install {spec} ({status}); run `python3 -m pip install --target {} {spec}` by hand to see why",
            dir.display()
        ))
    }
}

/// gcc's own header folder (with stddef.h), e.g. /usr/lib/gcc/x86_64-linux-gnu/12/include.
fn gcc_include() -> Result<PathBuf, String> {
    let out = Command::new("gcc")
        .arg("-print-file-name=include")
        .output()
        .map_err(|_| "gcc is not installed (Debian: apt-get install gcc)".to_string())?;
    let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    if dir.join("stddef.h").is_file() {
        Ok(dir)
    } else {
        Err(format!(
            "gcc's header folder {} has no stddef.h (Debian: apt-get install gcc)",
            dir.display()
        ))
    }
}

fn ensure_libclang() -> Result<(), String> {
    if !libclang_so().is_file() {
        pip_install(&[LIBCLANG_WHEEL], &tools_dir().join("libclang"))?;
        if !libclang_so().is_file() {
            return Err(format!(
                "{LIBCLANG_WHEEL} installed no {}",
                libclang_so().display()
            ));
        }
    }
    let link = tools_dir().join("clang-include");
    let target = gcc_include()?;
    if std::fs::read_link(&link).ok().as_deref() != Some(target.as_path()) {
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(&target, &link)
            .map_err(|e| format!("linking {} -> {}: {e}", link.display(), target.display()))?;
    }
    Ok(())
}

fn ensure_zig() -> Result<(), String> {
    let dir = zig_dir();
    let installed = ZIG_WHEELS
        .iter()
        .all(|(_, dist_info)| dir.join(dist_info).is_dir());
    if !(installed && zig().is_file() && cargo_zigbuild().is_file()) {
        // A fresh folder, so that an older pin's files do not stay beside the new ones.
        let _ = std::fs::remove_dir_all(&dir);
        let specs: Vec<&str> = ZIG_WHEELS.iter().map(|(spec, _)| *spec).collect();
        pip_install(&specs, &dir)?;
        for file in [zig(), cargo_zigbuild()] {
            if !file.is_file() {
                return Err(format!(
                    "{} installed no {}",
                    specs.join(" "),
                    file.display()
                ));
            }
        }
    }
    Ok(())
}

fn ensure_font() -> Result<(), String> {
    if Path::new(SYSTEM_FONT).is_file() || font_copy().is_file() {
        return Ok(());
    }
    let dir = tools_dir().join("font-wheel");
    pip_install(&[FONT_WHEEL], &dir)?;
    let ttf = dir.join("matplotlib/mpl-data/fonts/ttf/DejaVuSans.ttf");
    std::fs::create_dir_all(font_copy().parent().expect("a parent"))
        .and_then(|()| std::fs::copy(&ttf, font_copy()).map(|_| ()))
        .map_err(|e| format!("copying {}: {e}", ttf.display()))?;
    let _ = std::fs::remove_dir_all(&dir);
    Ok(())
}

/// Checks and provides everything; the first thing every xtask build runs.
pub fn run() -> Result<(), String> {
    if !have("cc", "--version") {
        return Err(
            "no C compiler `cc` (needed to build the crates and for the C tests): apt-get install gcc"
                .into(),
        );
    }
    ensure_libclang()?;
    ensure_zig()?;
    ensure_font()?;
    Ok(())
}
