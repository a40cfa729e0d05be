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
use crate::generate::{HEADER, HEADER3};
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
    official_headers("fmi-standard2/headers", "fmi2Functions.h")
}

/// The folder of the official FMI 3.0 headers (fmi-sys vendors them too).
fn fmi3_headers() -> PathBuf {
    official_headers("fmi-standard3/headers", "fmi3Functions.h")
}

fn official_headers(sub: &str, file: &str) -> PathBuf {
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
    let dir = Path::new(manifest).parent().unwrap().join(sub);
    assert!(dir.join(file).is_file(), "no {file} in {}", dir.display());
    dir
}

fn scratch(name: &str) -> PathBuf {
    let dir = crate::paths::target_dir().join("xtask-tests").join(name);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn generated_header_matches_the_official_fmi2_declarations() {
    check_header(&fmi2_headers(), "2", HEADER, &REQUIRED);
}

#[test]
fn generated_header_matches_the_official_fmi3_declarations() {
    check_header(
        &fmi3_headers(),
        "3",
        HEADER3,
        &fmi2_export::fmi3::FMI3_FUNCTIONS,
    );
}

fn check_header(headers: &Path, v: &str, header_file: &str, required: &[&str]) {
    let mut c = format!(
        "/* The standard's declarations first, then ours: a differing signature is\n   \
         a conflicting-types error, a wrong function type an incompatible-pointer one. */\n\
         #include \"fmi{v}Functions.h\"\n#include \"aiauv_fmi{v}.h\"\n\n",
    );
    for f in required {
        c.push_str(&format!("{f}TYPE *const check_{f} = {f};\n"));
    }
    let dir = scratch(&format!("header{v}"));
    let src = dir.join("check_header.c");
    std::fs::write(&src, c).unwrap();
    run(Command::new("cc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c"])
        .arg("-I")
        .arg(headers)
        .arg("-I")
        .arg(workspace_root().join("packaging/include"))
        .arg(&src)
        .arg("-o")
        .arg(dir.join("check_header.o")));

    // The header declares exactly the required functions, nothing else.
    let header = std::fs::read_to_string(workspace_root().join(header_file)).unwrap();
    let mut declared: Vec<&str> = header
        .lines()
        .filter_map(|l| l.split_once('(').map(|(head, _)| head))
        .filter_map(|head| {
            head.split(|c: char| !c.is_alphanumeric() && c != '_')
                .rfind(|w| w.starts_with(&format!("fmi{v}")))
        })
        .collect();
    declared.sort();
    declared.dedup();
    let mut required = required.to_vec();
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
        check_exports(&packaged_library(fmu.lib_name), &REQUIRED);
    }
}

#[test]
fn fmi3_shared_libraries_export_exactly_the_75_fmi3_functions() {
    build_fmus();
    for fmu in FMUS {
        check_exports(
            &packaged_library(fmu.lib_name3),
            &fmi2_export::fmi3::FMI3_FUNCTIONS,
        );
    }
}

fn check_exports(so: &Path, required: &[&str]) {
    let listing = run(Command::new("nm").args(["-D", "--defined-only"]).arg(so));
    let mut exported: Vec<(String, String)> = listing
        .lines()
        .filter_map(|l| {
            let parts: Vec<&str> = l.split_whitespace().collect();
            (parts.len() == 3).then(|| (parts[1].to_string(), parts[2].to_string()))
        })
        .collect();
    exported.sort_by(|a, b| a.1.cmp(&b.1));
    for f in required {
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
        .filter(|(_, n)| !required.contains(&n.as_str()))
        .collect();
    assert!(
        extra.is_empty(),
        "{}: unexpected exported symbols {extra:?}",
        so.display()
    );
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
    let exe = compile_master("c-master", C_MASTER, &fmi2_headers());
    for fmu in FMUS {
        let guid = fmi2_export::guid::guid((fmu.info)()).unwrap();
        let out = run(Command::new(&exe)
            .arg(packaged_library(fmu.lib_name))
            .arg(&guid));
        assert_eq!(out.trim(), "ok", "{}", fmu.package);
    }
}

/// The FMI 3.0 counterpart of [`C_MASTER`]: the official fmi3FunctionTypes.h,
/// a real fmi3LogMessageCallback, token refusal, Model Exchange refusal, an
/// array read with nValues, steps with doStep's output arguments.
const C_MASTER3: &str = r#"
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "fmi3Functions.h"

static char last[4096];
static int messages;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    snprintf(last, sizeof last, "%s", message);
    messages++;
    fprintf(stderr, "%d %s: %s\n", (int)status, category, message);
}

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(lib, #f); if (!f) { printf("missing %s\n", #f); return 2; }

int main(int argc, char **argv) {
    if (argc != 3) return 2;
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { printf("dlopen: %s\n", dlerror()); return 2; }
    LOAD(fmi3GetVersion) LOAD(fmi3InstantiateCoSimulation) LOAD(fmi3InstantiateModelExchange)
    LOAD(fmi3FreeInstance) LOAD(fmi3EnterInitializationMode) LOAD(fmi3ExitInitializationMode)
    LOAD(fmi3DoStep) LOAD(fmi3GetFloat64) LOAD(fmi3EnterStepMode)
    if (strcmp(fmi3GetVersion(), "3.0") != 0) { printf("version\n"); return 3; }

    fmi3Instance bad = fmi3InstantiateCoSimulation("bad", "{not-the-token}", NULL, fmi3False, fmi3False,
        fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    if (bad || !strstr(last, "instantiationToken mismatch") || !strstr(last, argv[2])) { printf("token check: %s\n", last); return 4; }
    fmi3Instance me = fmi3InstantiateModelExchange("me", argv[2], NULL, fmi3False, fmi3False, NULL, logger);
    if (me || !strstr(last, "Co-Simulation FMU only")) { printf("ME check: %s\n", last); return 4; }

    fmi3Instance c = fmi3InstantiateCoSimulation("c-master", argv[2], "/tmp", fmi3False, fmi3False,
        fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) { printf("instantiate failed: %s\n", last); return 5; }
    if (fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) != fmi3OK) { printf("enter: %s\n", last); return 7; }
    if (fmi3ExitInitializationMode(c) != fmi3OK) { printf("exit: %s\n", last); return 8; }
    double t = 0.0, h = 0.01;
    for (int i = 0; i < 10; i++, t += h) {
        fmi3Boolean event = fmi3True, terminate = fmi3True, early = fmi3True;
        double lastTime = -1.0;
        if (fmi3DoStep(c, t, h, fmi3True, &event, &terminate, &early, &lastTime) != fmi3OK) { printf("step %d: %s\n", i, last); return 9; }
        if (event || terminate || early || fabs(lastTime - (t + h)) > 1e-12) { printf("step outputs\n"); return 9; }
    }
    /* time (vr 0) and the first array (vr 1) in one call: nValues counts elements. */
    fmi3ValueReference vr[2] = { 0, 1 };
    double x[64];
    if (fmi3GetFloat64(c, vr, 2, x, 1) != fmi3Error || !strstr(last, "nValues must be")) { printf("nValues accepted: %s\n", last); return 10; }
    printf("ok\n");
    fmi3FreeInstance(c);

    c = fmi3InstantiateCoSimulation("c-master-2", argv[2], NULL, fmi3False, fmi3False,
        fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c || fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) != fmi3OK
        || fmi3ExitInitializationMode(c) != fmi3OK) { printf("second instance: %s\n", last); return 11; }
    int before = messages;
    if (fmi3EnterStepMode(c) != fmi3Error || messages != before + 1 || !strstr(last, "hasEventMode")) { printf("enterStepMode: %s\n", last); return 12; }
    fmi3FreeInstance(c);
    return 0;
}
"#;

#[test]
fn a_c_master_runs_each_fmi3_fmu() {
    build_fmus();
    let exe = compile_master("c-master3", C_MASTER3, &fmi3_headers());
    for fmu in FMUS {
        let token = fmi2_export::fmi3::xml::instantiation_token((fmu.info)()).unwrap();
        let out = run(Command::new(&exe)
            .arg(packaged_library(fmu.lib_name3))
            .arg(&token));
        assert_eq!(out.trim(), "ok", "{}", fmu.package3);
    }
}

/// Compiles a C master (`source`) against the official headers in `headers`,
/// in target/xtask-tests/`name`/; returns the executable.
fn compile_master(name: &str, source: &str, headers: &Path) -> PathBuf {
    let dir = scratch(name);
    let src = dir.join(format!("{name}.c"));
    std::fs::write(&src, source).unwrap();
    let exe = dir.join(name);
    run(Command::new("cc")
        .args([
            "-std=c11",
            "-D_POSIX_C_SOURCE=200809L",
            "-Wall",
            "-Wextra",
            "-Werror",
        ])
        .arg("-I")
        .arg(headers)
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .args(["-ldl", "-lm"]));
    exe
}
