//! The full-resolution time series of the configurations users run, pinned
//! bit for bit: the default scenario in both orderings, the PD baseline, a
//! known 100 ms thruster lag, and the two presets, each 20 s at 1 ms through
//! the packaged FMUs (`aiauv-master scenario --csv-every 1`). A change that
//! moves any of these numbers, by as little as the last bit of one sample,
//! fails here and must say in its commit which runs it moves and why;
//! a refactor must leave them all as they are.
//!
//! The runs go through FMUs packaged from the native release build of the
//! current sources (tests/common). `AIAUV_PINNED_SYSTEM=target/fmu/aiauv_tracking.ssp`
//! runs them through that .ssp instead, i.e. through the glibc 2.17
//! binaries `cargo xtask package-fmu` ships, which must give the same bits.
//!
//! The digests are those of x86_64 Linux with glibc's libm: another libm may
//! round exp, sin, cbrt or pow differently in the last bit, and the loop
//! (chaotic over 20 000 steps at that precision) carries that into every
//! column. Elsewhere the test still runs the six and checks that each
//! completes with every row, and prints the digests it got.

mod common;

use sha2::{Digest, Sha256};
use std::process::Command;

/// (name, master arguments, sha256 of timeseries.csv).
const PINNED: [(&str, &[&str], &str); 6] = [
    (
        "default",
        &[],
        "f8b84c6c01d4ee0763a9319a8f980ca1c44b01cac45a8cc3e2d173c63a0ebccc",
    ),
    (
        "jacobi",
        &["--ordering", "jacobi"],
        "3a0088d7c9e0b58a40b69f56f8b7afe320330511533f9f4ab2b20bc67ac75416",
    ),
    (
        "pd",
        &["--set", "controller.control_law=1"],
        "fb1ccf5ed8ae8f077d0b82d1db15d689e3f103dad1812bb19bcac708bf369ddb",
    ),
    (
        "lag",
        &[
            "--set",
            "plant.thruster_time_constant=0.1",
            "--set",
            "controller.thruster_time_constant=0.1",
        ],
        "513c011bcd4ec87ef8e09a96a6d3b0b83cb84ba3fe6bbe856daceac99e456873",
    ),
    (
        "real-robot",
        &["--preset", "real-robot"],
        "2926fc83d3a56fdeba31a3c56a03db7c372afc3fca4e5967427b4969760ec605",
    ),
    (
        "noisy-measurements",
        &["--preset", "noisy-measurements"],
        "766c60f9d36962a9782a0442e3ae672e62b041ba169bba5b42c20f22171f65ac",
    ),
];

/// The platform the digests were recorded on.
const PINNED_PLATFORM: bool = cfg!(all(
    target_arch = "x86_64",
    target_os = "linux",
    target_env = "gnu"
));

/// The system the six run: `AIAUV_PINNED_SYSTEM` (relative to the workspace
/// root) if set, else the test FMUs' .ssp.
fn system() -> std::path::PathBuf {
    match std::env::var_os("AIAUV_PINNED_SYSTEM") {
        Some(ssp) => {
            let ssp = aiauv_system::layout::workspace_root().join(ssp);
            assert!(ssp.is_file(), "AIAUV_PINNED_SYSTEM: no {}", ssp.display());
            ssp
        }
        None => common::ssp(),
    }
}

fn run(name: &str, args: &[&str]) -> (String, usize) {
    let out = common::temp_dir(&format!("pinned-{name}"));
    let p = Command::new(env!("CARGO_BIN_EXE_aiauv-master"))
        .args([
            "scenario",
            "--quiet",
            "--no-plots",
            "--no-animation",
            "--csv-every",
            "1",
            "--system",
        ])
        .arg(system())
        .arg("--out")
        .arg(&out)
        .args(args)
        .output()
        .unwrap();
    assert!(
        p.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&p.stderr)
    );
    let csv = std::fs::read(out.join("timeseries.csv")).unwrap();
    let rows = csv.iter().filter(|&&b| b == b'\n').count();
    let digest: String = Sha256::digest(&csv)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect();
    let _ = std::fs::remove_dir_all(&out);
    (digest, rows)
}

#[test]
fn the_six_pinned_runs_are_bit_for_bit_what_they_were() {
    let got: Vec<(&str, String, usize)> = std::thread::scope(|s| {
        let handles: Vec<_> = PINNED
            .iter()
            .map(|(name, args, _)| s.spawn(move || run(name, args)))
            .collect();
        PINNED
            .iter()
            .zip(handles)
            .map(|((name, _, _), h)| {
                let (d, rows) = h.join().unwrap();
                (*name, d, rows)
            })
            .collect()
    });
    for (name, digest, rows) in &got {
        eprintln!("{name}: {digest} ({rows} lines)");
        // The header and one row per step, t = 0 .. 20 s.
        assert_eq!(*rows, 20_002, "{name}: lines of timeseries.csv");
    }
    if !PINNED_PLATFORM {
        eprintln!("not x86_64 Linux/glibc: the digests are not compared (see the module docs)");
        return;
    }
    let moved: Vec<String> = PINNED
        .iter()
        .zip(&got)
        .filter(|((_, _, want), (_, digest, _))| digest != want)
        .map(|((name, _, want), (_, digest, _))| format!("{name}: {digest}, pinned {want}"))
        .collect();
    assert!(
        moved.is_empty(),
        "these runs moved (a change of behaviour: pin the new digests only with a reason):\n{}",
        moved.join("\n")
    );
}
