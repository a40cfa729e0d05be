//! `cargo xtask <task>`: the project's build and packaging tasks, in Rust
//! (rust-analyzer style: a plain binary behind a cargo alias, one module per
//! task).
//!
//! - `package-fmu`: release-build the FMU crates and write `target/fmu/*.fmu`.
//! - `generate`: write the committed generated files (modelDescription/*.xml,
//!   packaging/include/aiauv_fmi2.h).
//! - `check`: fail if a committed generated file differs from what
//!   `generate` would write.
//! - `scenario [args]`: the main job: `package-fmu`, then the tracking
//!   scenario in the project's Rust master (`aiauv-master scenario [args]`).

#[cfg(test)]
mod c_tests;
mod fmus;
mod generate;
mod html;
mod package;
mod paths;
mod scenario;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask <task>

tasks:
  package-fmu   cargo build --release the FMU crates and write target/fmu/<modelIdentifier>.fmu
  generate      write modelDescription/*.xml and packaging/include/aiauv_fmi2.h
  check         fail if a generated file is not up to date
  scenario      package-fmu, then run the tracking scenario in the Rust master
                (report, CSV and plots in out/scenario/; extra arguments go to
                `aiauv-master scenario`, e.g. --step 0.0005 --stop 20)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args
        .iter()
        .map(String::as_str)
        .collect::<Vec<_>>()
        .as_slice()
    {
        ["package-fmu"] => package::run(),
        ["generate"] => generate::run(false),
        ["check"] => generate::run(true),
        ["scenario", rest @ ..] => package::run().and_then(|()| scenario::run(rest)),
        _ => {
            eprintln!("{USAGE}");
            return ExitCode::from(2);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
