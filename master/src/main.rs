//! `aiauv-master`: the tracking scenario's command line (`aiauv-master --help`).
//!
//! Exit status: 0 success, 1 a run or output failed (partial results are kept),
//! 2 bad input (usage, missing or stale files, bad system file).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};

use aiauv_master::analysis::{OnlineAnalysis, SETTLE_DWELL, SettleCriterion};
use aiauv_master::animation::{AnimationOptions, AnimationRecord, write_animation};
use aiauv_master::case::{CaseStats, CaseWall, case_json};
use aiauv_master::cosim::{NamedPreset, Observer, Ordering, RunOptions, run_observed};
use aiauv_master::error::MasterError;
use aiauv_master::scenario::{ScenarioArgs, run_scenario, step_study};
use aiauv_master::schedule::{TimedSet, parse_set, parse_set_at};
use aiauv_master::viewer::{ViewerRecord, view, write_viewer};
use aiauv_system::layout::{fmu_dir, workspace_root};
use aiauv_system::{self as system, ParamValue, SSP_FILE};

/// The project's fixed-step FMI 2.0 and 3.0 co-simulation master for the AIAUV
/// tracking system (plant and super-twisting controller FMUs).
#[derive(Parser)]
#[command(name = "aiauv-master", version, arg_required_else_help = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the tracking scenario; write timeseries.csv, report.md and plots.
    Scenario(ScenarioCmd),
    /// Run one closed-loop case (no CSV, no figures); print its metrics as JSON.
    ///
    /// Exit status: 0 the case ran to the stop time (settled or not); 1 an FMU
    /// failed (the JSON, with "failed": true, the FMU's message and the time,
    /// holds the metrics up to there); 2 bad input (no JSON).
    Case(CaseCmd),
    /// Write viewer.html, a self-contained 3D page of a run, from its CSV.
    ///
    /// RUN_DIR_OR_CSV is a run folder (its timeseries.csv and settings.txt) or a CSV
    /// written by `scenario`; the settings.txt beside it, if there, gives the
    /// plant's geometry and the current. Open the page in any browser: it
    /// needs no network.
    View(ViewCmd),
    /// Run the scenario for several communication steps; write step_study.md.
    StepStudy(StepStudyCmd),
    /// Benchmark: time every FMU's doStep in the closed loop; print the mean,
    /// p50, p99, p99.9 and the maximum as a markdown table.
    ///
    /// Wall clock per call, pinned to one CPU where possible. The stop time
    /// is --steps communication steps (--stop is ignored). A last row times a
    /// fixed computation as long as the faster FMU's median: the machine's
    /// own jitter at that length.
    Latency(LatencyCmd),
    /// List the settings presets (the controller's, then the plant's sensor
    /// grades) and the FMU parameters each sets.
    ///
    /// With NAME, only that preset's parameters, one component.variable=value
    /// per line (what `--preset NAME` sets).
    Presets {
        /// A preset's name, e.g. real-robot.
        name: Option<String>,
    },
    /// Write aiauv_tracking.ssp and OspSystemStructure.xml beside the packaged FMUs.
    System {
        /// Folder of the packaged FMUs [default: target/fmu].
        #[arg(long, value_name = "DIR")]
        fmu_dir: Option<PathBuf>,
    },
}

/// Options of every run.
#[derive(Args)]
struct RunArgs {
    /// Stop time [s] [default: the system file's, 20].
    #[arg(long, value_name = "T", value_parser = number)]
    stop: Option<f64>,
    /// The .ssp or .ssd to run [default: target/fmu/aiauv_tracking.ssp].
    #[arg(long, value_name = "FILE")]
    system: Option<PathBuf>,
    /// Start from a settings preset: the controller's real-robot,
    /// noisy-measurements or real-sensors, the plant's sensor grade
    /// navigation-grade or mems (`aiauv-master presets` lists what each sets);
    /// repeatable, applied in order (`--preset navigation-grade --preset
    /// real-sensors`: a sensor grade and the controller made for it). Set
    /// before every --set, which may change them.
    #[arg(long, value_name = "NAME", value_parser = parse_preset)]
    preset: Vec<NamedPreset>,
    /// Extra start value, e.g. --set controller.L[1]=8 (repeatable).
    #[arg(long = "set", value_name = "C.V=X", value_parser = parse_set)]
    set: Vec<(String, String, ParamValue)>,
    /// Change an input during the run, e.g. --set-at 20:plant.current_ned[1]=0
    /// (repeatable): set at the communication point nearest T [s] (the first
    /// t >= T - step/2), before that step. Inputs no connection drives and
    /// tunable parameters only.
    #[arg(long = "set-at", value_name = "T:C.V=X", value_parser = parse_set_at, allow_hyphen_values = true)]
    set_at: Vec<TimedSet>,
    /// gauss-seidel: controller, then plant, each fed the outputs of the moment;
    /// jacobi (as libcosim and fmpy's simulate_ssp): all inputs from the outputs
    /// at t, then all step.
    #[arg(long, value_enum, default_value_t = Ordering::GaussSeidel)]
    ordering: Ordering,
    /// Settled once the end-effector stays within P m and A rad of its set-point
    /// to the end of the run, for at least DWELL s (default 5).
    #[arg(long, value_name = "P,A[,DWELL]", value_parser = parse_settle, default_value = "0.001,0.001")]
    settle: SettleCriterion,
    /// Instantiate the FMUs with logging on and print their messages.
    #[arg(long)]
    fmu_logging: bool,
    /// Run FMUs whose GUID differs from the sources' (not recommended).
    #[arg(long)]
    no_fresh_check: bool,
    /// FMI version of the FMUs to run: 3 runs the FMI 3.0 builds in 3.0/
    /// beside the system file (target/fmu/3.0/*.fmu) through the same
    /// connections. An FMI 3.0 FMU the system file names runs as 3.0 anyway.
    #[arg(long, value_name = "VERSION", default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    fmi: u8,
}

#[derive(Args)]
struct ScenarioCmd {
    /// Communication step [s] [default: the system file's, 0.001].
    #[arg(long, value_name = "H", value_parser = number)]
    step: Option<f64>,
    #[command(flatten)]
    run: RunArgs,
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "out/scenario")]
    out: PathBuf,
    /// Write every N-th step to the CSV [default: the rows 10 ms apart; 1 = every step].
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..))]
    csv_every: Option<u64>,
    /// Skip the PNG figures.
    #[arg(long)]
    no_plots: bool,
    /// Skip animation.gif (the robot in 3D, top and side views, 10 s for
    /// the 20 s scenario, embedded in report.md).
    #[arg(long)]
    no_animation: bool,
    /// Skip viewer.html (the run in 3D in a browser, from timeseries.csv).
    #[arg(long)]
    no_viewer: bool,
    /// No progress output.
    #[arg(long)]
    quiet: bool,
}

/// Start shape of `case`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum StartShape {
    /// The system file's start (the scenario's bent xi0).
    Bent,
    /// Straight and level at the origin: plant.xi0[*] = 0 and controller.xi[*] = 0.
    Straight,
}

#[derive(Args)]
struct CaseCmd {
    /// Communication step [s] [default: the system file's, 0.001].
    #[arg(long, value_name = "H", value_parser = number)]
    step: Option<f64>,
    #[command(flatten)]
    run: RunArgs,
    /// End-effector set-point as an offset from the plant's end-effector pose
    /// at the start: dx,dy,dz [m],droll,dpitch,dyaw [rad] added to ee_position
    /// and ee_euler after initialisation, set as the controller's
    /// ee_setpoint_position/ee_setpoint_euler before the first step.
    #[arg(long, value_name = "DX,DY,DZ,DROLL,DPITCH,DYAW", value_parser = parse_offset, allow_hyphen_values = true)]
    ee_offset: Option<[f64; 6]>,
    /// Start shape (applied before the --set values).
    #[arg(long, value_enum, default_value_t = StartShape::Bent)]
    start: StartShape,
    /// Write the JSON to FILE instead of stdout.
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// Also write the case's animation (as `scenario`'s animation.gif) to FILE.
    #[arg(long, value_name = "FILE")]
    animate: Option<PathBuf>,
    /// Also write the case's 3D viewer (as `scenario`'s viewer.html, from
    /// every step's row) to FILE.
    #[arg(long, value_name = "FILE")]
    viewer: Option<PathBuf>,
}

#[derive(Args)]
struct ViewCmd {
    /// A run folder (with timeseries.csv) or a run's CSV.
    #[arg(value_name = "RUN_DIR_OR_CSV")]
    run: PathBuf,
    /// The page to write [default: viewer.html beside the CSV].
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

#[derive(Args)]
struct LatencyCmd {
    /// Communication steps to time.
    #[arg(long, value_name = "N", default_value_t = 1_000_000)]
    steps: u64,
    /// Communication step [s] [default: 0.001].
    #[arg(long, value_name = "H", value_parser = number)]
    step: Option<f64>,
    /// Pin to this CPU [default: the last one].
    #[arg(long, value_name = "K")]
    cpu: Option<usize>,
    /// Do not pin to a CPU.
    #[arg(long)]
    no_pin: bool,
    #[command(flatten)]
    run: RunArgs,
}

#[derive(Args)]
struct StepStudyCmd {
    /// Comma-separated communication steps [s].
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        value_parser = number,
        default_value = "0.01,0.005,0.002,0.001,0.0005,0.00025,0.0001"
    )]
    steps: Vec<f64>,
    #[command(flatten)]
    run: RunArgs,
    /// Output folder.
    #[arg(long, value_name = "DIR", default_value = "out/step-study")]
    out: PathBuf,
}

fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("'{s}' is not a number"))
}

fn parse_preset(s: &str) -> Result<NamedPreset, String> {
    NamedPreset::from_name(s.trim()).ok_or_else(|| {
        let names: Vec<_> = NamedPreset::all().map(|p| p.name()).collect();
        format!(
            "'{s}' is not a preset; expected one of {}",
            names.join(", ")
        )
    })
}

fn parse_offset(v: &str) -> Result<[f64; 6], String> {
    let bad =
        || format!("'{v}': expected six numbers dx,dy,dz,droll,dpitch,dyaw, e.g. 0.2,0,0,0,0,0.1");
    let parts: Vec<f64> = v
        .split(',')
        .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    let arr: [f64; 6] = parts.try_into().map_err(|_| bad())?;
    if arr.iter().any(|x| !x.is_finite()) {
        return Err(bad());
    }
    Ok(arr)
}

fn parse_settle(v: &str) -> Result<SettleCriterion, String> {
    let bad = || {
        format!(
            "'{v}': expected two thresholds > 0 and optionally a dwell >= 0 [s], e.g. 0.001,0.001 or 0.001,0.001,5"
        )
    };
    let parts: Vec<f64> = v
        .split(',')
        .map(|p| p.trim().parse::<f64>().map_err(|_| bad()))
        .collect::<Result<_, _>>()?;
    let (p, o, dwell) = match parts[..] {
        [p, o] => (p, o, SETTLE_DWELL),
        [p, o, d] => (p, o, d),
        _ => return Err(bad()),
    };
    if !(p > 0.0 && o > 0.0 && dwell >= 0.0 && dwell.is_finite()) {
        return Err(bad());
    }
    Ok(SettleCriterion {
        position: p,
        orientation: o,
        dwell,
    })
}

/// Newest modification time of the Rust sources under `dir` (recursively).
fn newest_source(dir: &std::path::Path) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let path = entry.path();
        let candidate = if path.is_dir() {
            newest_source(&path)
        } else if path.extension().is_some_and(|e| e == "rs") {
            entry
                .metadata()
                .ok()
                .and_then(|m| m.modified().ok())
                .map(|t| (t, path.clone()))
        } else {
            None
        };
        if let Some(c) = candidate
            && newest.as_ref().is_none_or(|n| c.0 > n.0)
        {
            newest = Some(c);
        }
    }
    newest
}

/// Warns when a source the FMUs are built from is newer than the packaged
/// FMUs: their interface may be unchanged (the GUID check passes) while
/// their code is not.
fn warn_if_sources_are_newer(fmu_dir: &std::path::Path) {
    let root = workspace_root();
    let fmus = [
        ("aiauv_plant.fmu", "fmu-plant"),
        ("aiauv_controller.fmu", "fmu-controller"),
    ];
    for (fmu, folder) in fmus {
        let Some(built) = std::fs::metadata(fmu_dir.join(fmu))
            .ok()
            .and_then(|m| m.modified().ok())
        else {
            continue;
        };
        for dir in [folder, "dynamics", "fmi2-export"] {
            if let Some((t, path)) = newest_source(&root.join(dir))
                && t > built
            {
                eprintln!(
                    "aiauv-master: warning: {} changed after {fmu} was packaged; run `cargo xtask package-fmu` to run the current code",
                    path.strip_prefix(&root).unwrap_or(&path).display()
                );
                break;
            }
        }
    }
}

/// The default system file `target/fmu/aiauv_tracking.ssp`, (re)written from
/// the packaged FMUs beside it when it is missing or not what the connection
/// table and those FMUs give: it is derived from them only. Whether the
/// FMUs themselves are current is checked when they are loaded.
fn default_system() -> Result<PathBuf, MasterError> {
    let dir = fmu_dir();
    let ssp = dir.join(SSP_FILE);
    let fmus_there = ["aiauv_plant.fmu", "aiauv_controller.fmu"]
        .iter()
        .all(|f| dir.join(f).is_file());
    if fmus_there {
        warn_if_sources_are_newer(&dir);
    }
    if fmus_there && !system::ssp_is_current(&ssp, &dir) {
        for p in system::write_system_files(&dir).map_err(|e| MasterError::Other(e.to_string()))? {
            eprintln!("aiauv-master: wrote {} from the packaged FMUs", p.display());
        }
    }
    Ok(ssp)
}

impl RunArgs {
    fn options(self) -> Result<(RunOptions, SettleCriterion), MasterError> {
        let system = match self.system {
            Some(p) => p,
            None => default_system()?,
        };
        let mut o = RunOptions::new(system);
        o.stop = self.stop;
        o.overrides = self
            .preset
            .into_iter()
            .flat_map(NamedPreset::overrides)
            .collect();
        o.overrides.extend(self.set);
        o.set_at = self.set_at;
        o.check_fresh = !self.no_fresh_check;
        o.ordering = self.ordering;
        o.fmu_logging = self.fmu_logging;
        o.fmi3 = self.fmi == 3;
        Ok((o, self.settle))
    }
}

fn cmd_scenario(a: ScenarioCmd, command: String) -> Result<(), MasterError> {
    let (mut run, settle) = a.run.options()?;
    run.step = a.step;
    run.progress = !a.quiet;
    let quiet = a.quiet;
    let out = a.out;
    let args = ScenarioArgs {
        run,
        out: out.clone(),
        csv_every: a.csv_every.map(|n| n as usize),
        plots: !a.no_plots,
        animation: (!a.no_animation).then(AnimationOptions::default),
        viewer: !a.no_viewer,
        settle,
        command,
    };
    if !quiet {
        eprintln!(
            "aiauv-master: running {} -> {}",
            args.run.system.display(),
            out.display()
        );
    }
    let r = run_scenario(&args)?;
    if !quiet {
        let o = &r.outcome;
        eprintln!(
            "aiauv-master: {} steps in {:.3} s ({:.0}x real time; {:.0} % inside the FMUs)",
            o.steps_done,
            o.timing.lp.as_secs_f64(),
            o.real_time_factor(),
            100.0 * o.timing.in_fmus().as_secs_f64() / o.timing.lp.as_secs_f64().max(1e-12)
        );
        if let Some(an) = &r.analysis {
            match an.settling.as_ref().and_then(|s| s.t_s) {
                Some(t) => eprintln!(
                    "aiauv-master: settled at t_s = {t:.3} s; max thruster force {:.2} N",
                    an.max_thrust()
                ),
                None => eprintln!(
                    "aiauv-master: the end-effector did not settle; max thruster force {:.2} N",
                    an.max_thrust()
                ),
            }
        }
        eprintln!("aiauv-master: wrote {}", out.join("report.md").display());
    }
    match r.problem() {
        None => Ok(()),
        Some(p) => Err(MasterError::Other(format!(
            "{p}\n(the results up to there are in {})",
            out.display()
        ))),
    }
}

/// `case`: exit 0 ran to the end, 1 an FMU failed (JSON written), 2 bad input.
fn cmd_case(a: CaseCmd) -> Result<u8, MasterError> {
    let t0 = std::time::Instant::now();
    let straight = a.start == StartShape::Straight;
    let mut run_args = a.run;
    if straight {
        let mut shape: Vec<(String, String, ParamValue)> = Vec::new();
        for i in 1..=14 {
            shape.push(("plant".into(), format!("xi0[{i}]"), ParamValue::Real(0.0)));
            shape.push((
                "controller".into(),
                format!("xi[{i}]"),
                ParamValue::Real(0.0),
            ));
        }
        shape.append(&mut run_args.set);
        run_args.set = shape;
    }
    let (mut run, settle) = run_args.options()?;
    run.step = a.step;
    run.progress = false;
    run.ee_offset = a.ee_offset;
    // Into the JSON instead (the start shape's own are dropped below).
    run.print_warnings = false;
    let mut online = OnlineAnalysis::new(settle);
    let mut stats = CaseStats::new();
    let mut frames = AnimationRecord::new(AnimationOptions::default());
    let mut viewer = ViewerRecord::new();
    let mut observers: Vec<&mut dyn Observer> = vec![&mut online, &mut stats];
    if a.animate.is_some() {
        observers.push(&mut frames);
    }
    if a.viewer.is_some() {
        observers.push(&mut viewer);
    }
    let (outcome, error) = match run_observed(&run, &mut observers) {
        Ok(o) => (Some(o), None),
        // The FMUs refused something before the first step (a start value
        // out of their range): a failed case, not bad input.
        Err(e @ MasterError::FmiCall { .. }) => (None, Some(e)),
        Err(e) => return Err(e),
    };
    let mut outcome = outcome;
    if straight && let Some(o) = outcome.as_mut() {
        // The start shape sets the controller's connected xi inputs on purpose.
        o.warnings
            .retain(|w| !(w.starts_with("--set controller.xi[") && w.contains("connected")));
    }
    let analysis = outcome
        .as_ref()
        .and_then(|o| online.finish(o.failure.is_none()).ok());
    let metrics = outcome.as_ref().map(|_| stats.finish());
    if let Some(path) = &a.animate
        && outcome.is_some()
    {
        let t_s = analysis
            .as_ref()
            .and_then(|a| a.settling.as_ref().and_then(|s| s.t_s));
        write_animation(&frames, t_s, path).map_err(MasterError::Other)?;
    }
    if let Some(path) = &a.viewer
        && outcome.is_some()
    {
        write_viewer(&viewer, "aiauv-master case", path).map_err(MasterError::Other)?;
    }
    let wall = CaseWall {
        total: t0.elapsed().as_secs_f64(),
    };
    let text = case_json(
        outcome.as_ref(),
        analysis.as_ref(),
        metrics.as_ref(),
        error.as_ref(),
        wall,
    );
    write_case_json(a.json.as_ref(), &text)?;
    let failure = error
        .as_ref()
        .or(outcome.as_ref().and_then(|o| o.failure.as_ref()));
    Ok(match failure {
        Some(e) => {
            eprintln!("aiauv-master: the case failed: {e}");
            1
        }
        None => 0,
    })
}

/// The case's JSON into `path`, or onto stdout without one.
fn write_case_json(path: Option<&PathBuf>, text: &str) -> Result<(), MasterError> {
    match path {
        Some(path) => std::fs::write(path, text).map_err(|error| MasterError::Io {
            path: path.clone(),
            error,
        }),
        None => {
            use std::io::Write as _;
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes())
                .and_then(|()| out.flush())
                .map_err(|error| MasterError::Io {
                    path: "<stdout>".into(),
                    error,
                })
        }
    }
}

fn cmd_step_study(a: StepStudyCmd) -> Result<(), MasterError> {
    let (mut run, settle) = a.run.options()?;
    run.progress = false;
    let rows = step_study(&run, &a.steps, settle, &a.out)?;
    print!("{}", aiauv_master::scenario::step_study_markdown(&rows));
    eprintln!(
        "aiauv-master: wrote {}",
        a.out.join("step_study.md").display()
    );
    Ok(())
}

fn cmd_latency(a: LatencyCmd, command: &str) -> Result<(), MasterError> {
    use aiauv_master::latency::{
        context_switches, latency, latency_markdown, machine, machine_jitter, pin_to_cpu,
    };
    let (mut run, _) = a.run.options()?;
    run.step = a.step;
    run.progress = false;
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    // Before pinning, which leaves one CPU available to the process.
    let machine = machine();
    let pinned = if a.no_pin {
        "not pinned".to_string()
    } else {
        let cpu = a.cpu.unwrap_or(cpus - 1);
        match pin_to_cpu(cpu) {
            Ok(()) => format!("pinned to CPU {cpu}"),
            Err(e) => format!("not pinned ({e})"),
        }
    };
    eprintln!("aiauv-master: timing {} steps ({pinned})", a.steps);
    let before = context_switches();
    let mut rows = latency(&run, a.steps)?;
    if let Some(p50) = rows.iter().map(|r| r.p50).reduce(f64::min) {
        rows.push(machine_jitter(a.steps as usize, p50));
    }
    let switches = context_switches()
        .zip(before)
        .map_or("unknown".into(), |(b, a)| {
            format!("{} involuntary, {} voluntary", b.1 - a.1, b.0 - a.0)
        });
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    let load = load.split(' ').take(3).collect::<Vec<_>>().join(" ");
    println!(
        "`{command}`: {machine}; {pinned}; load average {load}; context switches during the run: {switches}.\n"
    );
    print!("{}", latency_markdown(&rows));
    Ok(())
}

fn cmd_view(a: ViewCmd) -> Result<(), MasterError> {
    let (csv, _) = aiauv_master::viewer::run_files(&a.run);
    if !csv.is_file() {
        return Err(MasterError::Usage(format!(
            "{} does not exist: give a run folder of `aiauv-master scenario` (with timeseries.csv) or a CSV it wrote",
            csv.display()
        )));
    }
    let (path, s) = view(&a.run, a.out.as_deref()).map_err(MasterError::Other)?;
    eprintln!(
        "aiauv-master: wrote {} ({} frames, {} rows for the plots, {:.1} MB, {:.2} s)",
        path.display(),
        s.frames,
        s.rows,
        s.bytes as f64 / 1e6,
        s.seconds
    );
    Ok(())
}

fn cmd_presets(name: Option<String>) -> Result<(), MasterError> {
    match name {
        Some(n) => {
            let p = parse_preset(&n).map_err(MasterError::Usage)?;
            for (c, v, x) in p.overrides() {
                println!("{c}.{v}={x}");
            }
        }
        None => {
            for p in NamedPreset::all() {
                println!("{}: {}", p.name(), p.description());
                for (c, v, x) in p.overrides() {
                    println!("  {c}.{v}={x}");
                }
            }
        }
    }
    Ok(())
}

fn cmd_system(fmu_dir: Option<PathBuf>) -> Result<(), MasterError> {
    let dir = fmu_dir.unwrap_or_else(aiauv_system::layout::fmu_dir);
    let written = system::write_system_files(&dir).map_err(|e| match e {
        system::SystemFilesError::MissingFmu(path) => MasterError::Missing {
            path,
            what: "the FMU".into(),
        },
        other => MasterError::Other(other.to_string()),
    })?;
    for p in written {
        println!("wrote {}", p.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = format!("aiauv-master {}", args.join(" "));
    // clap prints --help/--version (exit 0) and usage errors naming the
    // wrong token (exit 2) itself.
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Case(a) => match cmd_case(a) {
            Ok(code) => return ExitCode::from(code),
            Err(e) => Err(e),
        },
        Command::Scenario(a) => cmd_scenario(a, command),
        Command::View(a) => cmd_view(a),
        Command::StepStudy(a) => cmd_step_study(a),
        Command::Latency(a) => cmd_latency(a, &command),
        Command::Presets { name } => cmd_presets(name),
        Command::System { fmu_dir } => cmd_system(fmu_dir),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("aiauv-master: error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
