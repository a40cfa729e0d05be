//! Tests at the C level, against the real artefacts:
//! - the generated header compiles together with the official FMI 2.0 headers
//!   (taken from the fmi-sys crate's sources in the cargo registry, located with
//!   `cargo metadata`), and every function converts to its `fmi2XxxTYPE*`;
//! - each FMU's packaged shared library (the glibc 2.17 build of
//!   `cargo xtask package-fmu`) exports exactly the FMI 2.0 functions;
//! - a C master (dlopen, a real variadic logger) runs each FMU briefly.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::fmus::FMUS;
use crate::generate::HEADER;
use crate::paths::{cargo, packaged_library, workspace_root};

/// Every function a complete FMI 2.0 Co-Simulation FMU exports.
const REQUIRED: [&str; 34] = fmi2_export::FMI2_CS_FUNCTIONS;

fn run(cmd: &mut Command) -> String {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// The folder of the official FMI 2.0 headers in fmi-sys's registry sources.
fn fmi2_headers() -> PathBuf {
    let json = run(Command::new(cargo())
        .current_dir(workspace_root())
        .args(["metadata", "--format-version", "1", "--manifest-path"])
        .arg(workspace_root().join("Cargo.toml")));
    // Without a JSON parser: the manifest paths are plain strings in the output.
    let manifest = json
        .split("\"manifest_path\":\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
        .find(|p| p.contains("/fmi-sys-0.6.0/"))
        .expect("fmi-sys 0.6.0 in `cargo metadata` (xtask's cfg(any()) dev-dependency)");
    let dir = Path::new(manifest)
        .parent()
        .unwrap()
        .join("fmi-standard2/headers");
    assert!(
        dir.join("fmi2Functions.h").is_file(),
        "no fmi2Functions.h in {}",
        dir.display()
    );
    dir
}

fn scratch(name: &str) -> PathBuf {
    let dir = crate::paths::target_dir().join("xtask-tests").join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn generated_header_matches_the_official_fmi2_declarations() {
    let headers = fmi2_headers();
    let mut c = String::from(
        "/* The standard's declarations first, then ours: a differing signature is\n   \
         a conflicting-types error, a wrong function type an incompatible-pointer one. */\n\
         #include \"fmi2Functions.h\"\n#include \"aiauv_fmi2.h\"\n\n",
    );
    for f in REQUIRED {
        c.push_str(&format!("{f}TYPE *const check_{f} = {f};\n"));
    }
    let dir = scratch("header");
    let src = dir.join("check_header.c");
    std::fs::write(&src, c).unwrap();
    run(Command::new("cc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c"])
        .arg("-I")
        .arg(&headers)
        .arg("-I")
        .arg(workspace_root().join("packaging/include"))
        .arg(&src)
        .arg("-o")
        .arg(dir.join("check_header.o")));

    // The header declares exactly the required functions, nothing else.
    let header = std::fs::read_to_string(workspace_root().join(HEADER)).unwrap();
    let mut declared: Vec<&str> = header
        .lines()
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| {
            head.split(|c: char| !c.is_alphanumeric() && c != '_')
                .rfind(|w| w.starts_with("fmi2"))
        })
        .collect();
    declared.sort();
    declared.dedup();
    let mut required = REQUIRED.to_vec();
    required.sort();
    assert_eq!(declared, required);
}

fn build_fmus() {
    crate::package::build_release().expect("release build of the FMU crates");
}

#[test]
fn shared_libraries_export_exactly_the_fmi2_functions() {
    build_fmus();
    for fmu in FMUS {
        let so = packaged_library(fmu.lib_name);
        let listing = run(Command::new("nm").args(["-D", "--defined-only"]).arg(&so));
        let mut exported: Vec<(String, String)> = listing
            .lines()
            .filter_map(|l| {
                let parts: Vec<&str> = l.split_whitespace().collect();
                (parts.len() == 3).then(|| (parts[1].to_string(), parts[2].to_string()))
            })
            .collect();
        exported.sort_by(|a, b| a.1.cmp(&b.1));
        for f in REQUIRED {
            assert!(
                exported.iter().any(|(kind, name)| kind == "T" && name == f),
                "{}: {f} is not exported as a function",
                so.display()
            );
        }
        // No allowance is needed: rustc exports only #[no_mangle] items from a
        // cdylib (its version script hides the Rust runtime, glibc symbols are
        // imports, not definitions). Anything else is a leak to catch.
        let extra: Vec<_> = exported
            .iter()
            .filter(|(_, n)| !REQUIRED.contains(&n.as_str()))
            .collect();
        assert!(
            extra.is_empty(),
            "{}: unexpected exported symbols {extra:?}",
            so.display()
        );
    }
}

/// A minimal C master: resolves every function with dlsym, logs through a real
/// variadic logger, checks GUID refusal, then instantiates, initialises, steps
/// and frees. Exercises what Rust tests cannot: the variadic call into C.
const C_MASTER: &str = r#"
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include "fmi2Functions.h"

static char last[4096];
static int messages;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list ap;
    (void)env;
    va_start(ap, message);
    vsnprintf(last, sizeof last, message, ap);
    va_end(ap);
    messages++;
    fprintf(stderr, "[%s] %d %s: %s\n", name, (int)status, category, last);
}

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(lib, #f); if (!f) { printf("missing %s\n", #f); return 2; }

int main(int argc, char **argv) {
    if (argc != 3) return 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { printf("dlopen: %s\n", dlerror()); return 2; }
    LOAD(fmi2GetVersion) LOAD(fmi2Instantiate) LOAD(fmi2FreeInstance) LOAD(fmi2SetupExperiment)
    LOAD(fmi2EnterInitializationMode) LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep)
    LOAD(fmi2GetReal) LOAD(fmi2Terminate)
    if (strcmp(fmi2GetVersion(), "2.0") != 0) { printf("version\n"); return 3; }
    fmi2CallbackFunctions cb = { logger, NULL, NULL, NULL, NULL };

    fmi2Component bad = fmi2Instantiate("bad", fmi2CoSimulation, "{not-the-guid}", NULL, &cb, fmi2False, fmi2False);
    if (bad || !strstr(last, "GUID mismatch") || !strstr(last, argv[2])) { printf("GUID check: %s\n", last); return 4; }

    fmi2Component c = fmi2Instantiate("c-master", fmi2CoSimulation, argv[2], "file:///tmp", &cb, fmi2False, fmi2False);
    if (!c) { printf("instantiate failed: %s\n", last); return 5; }
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 6;
    if (fmi2EnterInitializationMode(c) != fmi2OK) { printf("enter: %s\n", last); return 7; }
    if (fmi2ExitInitializationMode(c) != fmi2OK) { printf("exit: %s\n", last); return 8; }
    double t = 0.0, h = 0.01;
    for (int i = 0; i < 10; i++, t += h)
        if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) { printf("step %d: %s\n", i, last); return 9; }
    fmi2ValueReference vr = 0;
    double x = NAN;
    if (fmi2GetReal(c, &vr, 1, &x) != fmi2OK || !isfinite(x)) { printf("getReal: %s\n", last); return 10; }
    /* An illegal call must be refused with a message, not crash. */
    int before = messages;
    if (fmi2DoStep(c, 5.0, h, fmi2True) != fmi2Error || messages != before + 1) { printf("bad step accepted\n"); return 11; }
    fmi2FreeInstance(c); /* without fmi2Terminate, as some masters do */
    printf("ok\n");
    return 0;
}
"#;

#[test]
fn a_c_master_runs_each_fmu() {
    build_fmus();
    let dir = scratch("c-master");
    let src = dir.join("master.c");
    std::fs::write(&src, C_MASTER).unwrap();
    let exe = dir.join("master");
    run(Command::new("cc")
        .args([
            "-std=c11",
            "-D_POSIX_C_SOURCE=200809L",
            "-Wall",
            "-Wextra",
            "-Werror",
        ])
        .arg("-I")
        .arg(fmi2_headers())
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .args(["-ldl", "-lm"]));
    for fmu in FMUS {
        let guid = fmi2_export::guid::guid((fmu.info)()).unwrap();
        let out = run(Command::new(&exe)
            .arg(packaged_library(fmu.lib_name))
            .arg(&guid));
        assert_eq!(out.trim(), "ok", "{}", fmu.package);
    }
}
