//! `cargo xtask <task>`: the project's build and packaging tasks, in Rust
//! (rust-analyzer style: a plain binary behind a cargo alias, one module per
//! task). `cargo xtask --help` lists them.
//!
//! xtask links the model crates (no exported symbols) and the system crate,
//! never an FMU's shared library nor the master: the master's FMU importer
//! needs libclang to build, which `setup` provides first.

#[cfg(test)]
mod c_tests;
mod fmus;
mod generate;
mod html;
mod package;
mod paths;
mod readme_animation;
mod scenario;
mod setup;
mod study;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(name = "cargo xtask", version, arg_required_else_help = true)]
/// Build, package, generate and run the AIAUV FMUs.
struct Cli {
    #[command(subcommand)]
    task: Task,
}

#[derive(Subcommand)]
enum Task {
    /// Check the C compiler; install libclang (for the master's FMU importer),
    /// zig and cargo-zigbuild (for the glibc 2.17 FMU libraries) and a font
    /// (for the figures) into .tools/ when missing.
    Setup,
    /// Release-build the FMU libraries for glibc 2.17 (cargo zigbuild); write
    /// target/fmu/<modelIdentifier>.fmu,
    /// aiauv_tracking.ssp and OspSystemStructure.xml.
    PackageFmu,
    /// Write every committed generated file (modelDescription/*.xml, the C
    /// header, system/generated/*).
    Generate,
    /// Fail if a committed generated file is not what `generate` (or, for
    /// docs/figures/scenario.gif, `readme-animation`) would write.
    Check,
    /// Setup, package-fmu, then the default scenario in the Rust master:
    /// write its animation to docs/figures/scenario.gif (the README's) with
    /// the digests `check` compares in docs/figures/scenario.gif.txt.
    ReadmeAnimation,
    /// The main job: setup, package-fmu, then the tracking scenario in the Rust
    /// master (report, CSV and figures in out/scenario/).
    Scenario {
        /// Options of `aiauv-master scenario`, e.g. --step 0.0005 --stop 20
        /// --ordering jacobi (`cargo run --release -p aiauv-master -- scenario --help`).
        #[arg(
            trailing_var_arg = true,
            allow_hyphen_values = true,
            value_name = "MASTER OPTIONS"
        )]
        args: Vec<String>,
    },
    /// A robustness study on Dask: setup, package-fmu, the master, the Python
    /// environment (.venv), then `python -m aiauv_study STUDY_FILE` (study/README.md).
    Study {
        /// The study file (TOML), e.g. studies/quick.toml.
        file: std::path::PathBuf,
        /// An existing Dask scheduler, e.g. tcp://10.0.0.5:8786 [default: a local cluster].
        #[arg(long, value_name = "ADDRESS")]
        scheduler: Option<String>,
        /// Worker processes of the local cluster [default: one per core].
        #[arg(long, value_name = "N")]
        workers: Option<u32>,
        /// Results folder [default: out/study/<study name>].
        #[arg(long, value_name = "DIR")]
        out: Option<std::path::PathBuf>,
        /// Further options of `python -m aiauv_study` (--no-dashboard, --batch N, --timeout S, --check).
        #[arg(last = true, value_name = "STUDY OPTIONS")]
        extra: Vec<String>,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.task {
        Task::Setup => setup::run(),
        Task::PackageFmu => setup::run().and_then(|()| package::run()),
        Task::Generate => generate::run(false),
        Task::Check => generate::run(true).and_then(|()| readme_animation::check()),
        Task::ReadmeAnimation => setup::run()
            .and_then(|()| package::run())
            .and_then(|()| readme_animation::run()),
        Task::Scenario { args } => setup::run()
            .and_then(|()| package::run())
            .and_then(|()| scenario::run(&args)),
        Task::Study {
            file,
            scheduler,
            workers,
            out,
            extra,
        } => setup::run().and_then(|()| package::run()).and_then(|()| {
            study::run(&study::StudyArgs {
                file,
                scheduler,
                workers,
                out,
                extra,
            })
        }),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
