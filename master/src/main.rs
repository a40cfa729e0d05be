//! `aiauv-master`: the tracking scenario's command line.
//!
//! ```text
//! aiauv-master scenario   [--step H] [--stop T] [--out DIR] [--system FILE] [--set comp.var=value]...
//!                         [--ordering gauss-seidel|jacobi] [--csv-every N] [--settle P,A]
//!                         [--no-plots] [--quiet] [--fmu-logging]
//! aiauv-master step-study [--steps 0.01,0.005,...] [--stop T] [--out DIR] [--system FILE]
//!                         [--ordering gauss-seidel|jacobi]
//! aiauv-master system     [--fmu-dir DIR]     write aiauv_tracking.ssp and OspSystemStructure.xml
//! aiauv-master generate   [--check]           write/check the committed copies in master/system/
//! ```
//! Exit status: 0 success, 1 a run or output failed (partial results are kept),
//! 2 bad input (usage, missing or stale files, bad system file).

use std::path::PathBuf;
use std::process::ExitCode;

use aiauv_master::analysis::SettleCriterion;
use aiauv_master::cosim::RunOptions;
use aiauv_master::error::MasterError;
use aiauv_master::scenario::{ScenarioArgs, run_scenario, step_study};
use aiauv_master::system::{self, ParamValue, SSP_FILE};

const USAGE: &str = "usage: aiauv-master <command> [options]

commands:
  scenario     run the tracking scenario; write timeseries.csv, report.md and plots
      --step H          communication step [s] (default: the system file's, 0.001)
      --stop T          stop time [s] (default: the system file's, 20)
      --out DIR         output folder (default: out/scenario)
      --system FILE     .ssp or .ssd to run (default: target/fmu/aiauv_tracking.ssp)
      --set C.V=X       extra start value, e.g. --set controller.L[1]=8 (repeatable)
      --ordering O      gauss-seidel (default: controller, then plant, each fed the
                        outputs of the moment) or jacobi (as libcosim and fmpy's
                        simulate_ssp: all inputs from the outputs at t, then all step)
      --csv-every N     write every N-th row to the CSV (default: 1 ms resolution)
      --settle P,A      settled once the end-effector stays within P m and A rad of its
                        set-point (default 0.001,0.001)
      --no-plots        skip the PNG figures
      --quiet           no progress output
      --fmu-logging     instantiate the FMUs with logging on and print their messages
      --no-fresh-check  run FMUs whose GUID differs from the sources' (not recommended)
  step-study   run the scenario for several communication steps; write step_study.md
      --steps LIST      comma-separated steps [s] (default 0.01,0.005,0.002,0.001,0.0005,0.00025,0.0001)
      --stop T, --out DIR (default out/step-study), --system FILE, --set C.V=X, --settle P,A,
      --ordering O
  system       write aiauv_tracking.ssp and OspSystemStructure.xml beside the FMUs
      --fmu-dir DIR     folder of the packaged FMUs (default: target/fmu)
  generate     write the committed copies master/system/SystemStructure.ssd and
               master/system/OspSystemStructure.xml (--check: fail if they differ)";

fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(PathBuf::from)
        .unwrap_or_else(|| ".".into())
}

/// Cargo's target folder: CARGO_TARGET_DIR if set, as cargo itself does.
fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace_root().join(d)
            }
        }
        None => workspace_root().join("target"),
    }
}

struct Args {
    list: Vec<String>,
}

impl Args {
    fn flag(&mut self, name: &str) -> bool {
        match self.list.iter().position(|a| a == name) {
            Some(i) => {
                self.list.remove(i);
                true
            }
            None => false,
        }
    }

    fn values(&mut self, name: &str) -> Result<Vec<String>, MasterError> {
        let mut out = Vec::new();
        while let Some(i) = self
            .list
            .iter()
            .position(|a| a == name || a.starts_with(&format!("{name}=")))
        {
            let a = self.list.remove(i);
            if let Some(v) = a.strip_prefix(&format!("{name}=")) {
                out.push(v.to_string());
            } else if i < self.list.len() {
                out.push(self.list.remove(i));
            } else {
                return Err(MasterError::Usage(format!(
                    "{name} needs a value\n\n{USAGE}"
                )));
            }
        }
        Ok(out)
    }

    fn value(&mut self, name: &str) -> Result<Option<String>, MasterError> {
        let mut v = self.values(name)?;
        if v.len() > 1 {
            return Err(MasterError::Usage(format!(
                "{name} given {} times",
                v.len()
            )));
        }
        Ok(v.pop())
    }

    fn number(&mut self, name: &str) -> Result<Option<f64>, MasterError> {
        match self.value(name)? {
            None => Ok(None),
            Some(s) => s
                .parse::<f64>()
                .map(Some)
                .map_err(|_| MasterError::Usage(format!("{name} {s}: not a number"))),
        }
    }

    fn finish(&self) -> Result<(), MasterError> {
        match self.list.first() {
            None => Ok(()),
            Some(a) => Err(MasterError::Usage(format!(
                "unexpected argument '{a}'\n\n{USAGE}"
            ))),
        }
    }
}

fn parse_set(s: &str) -> Result<(String, String, ParamValue), MasterError> {
    let bad = || {
        MasterError::Usage(format!(
            "--set {s}: expected component.variable=value, e.g. controller.L[1]=8"
        ))
    };
    let (lhs, value) = s.split_once('=').ok_or_else(bad)?;
    let (comp, var) = lhs.split_once('.').ok_or_else(bad)?;
    let v = match value.trim() {
        "true" => ParamValue::Boolean(true),
        "false" => ParamValue::Boolean(false),
        t => match t.parse::<i32>() {
            Ok(i) if !t.contains('.') && !t.contains('e') => ParamValue::Integer(i),
            _ => ParamValue::Real(t.parse::<f64>().map_err(|_| bad())?),
        },
    };
    Ok((comp.to_string(), var.to_string(), v))
}

fn settle_criterion(a: &mut Args) -> Result<SettleCriterion, MasterError> {
    let Some(v) = a.value("--settle")? else {
        return Ok(SettleCriterion::default());
    };
    let bad = || {
        MasterError::Usage(format!(
            "--settle {v}: expected two thresholds > 0, e.g. 0.001,0.001"
        ))
    };
    let (p, o) = v.split_once(',').ok_or_else(bad)?;
    let (p, o) = (
        p.trim().parse::<f64>().map_err(|_| bad())?,
        o.trim().parse::<f64>().map_err(|_| bad())?,
    );
    if !(p > 0.0 && o > 0.0) {
        return Err(bad());
    }
    Ok(SettleCriterion {
        position: p,
        orientation: o,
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
    for (fmu, krate) in fmus {
        let Some(built) = std::fs::metadata(fmu_dir.join(fmu))
            .ok()
            .and_then(|m| m.modified().ok())
        else {
            continue;
        };
        for dir in [krate, "dynamics", "fmi2-export"] {
            if let Some((t, path)) = newest_source(&root.join(dir).join("src"))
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
    let dir = target_dir().join("fmu");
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

fn run_options(a: &mut Args) -> Result<RunOptions, MasterError> {
    let system = match a.value("--system")? {
        Some(p) => PathBuf::from(p),
        None => default_system()?,
    };
    let mut o = RunOptions::new(system);
    o.stop = a.number("--stop")?;
    o.overrides = a
        .values("--set")?
        .iter()
        .map(|s| parse_set(s))
        .collect::<Result<_, _>>()?;
    o.check_fresh = !a.flag("--no-fresh-check");
    if let Some(v) = a.value("--ordering")? {
        o.ordering = aiauv_master::cosim::Ordering::parse(&v).ok_or_else(|| {
            MasterError::Usage(format!("--ordering {v}: expected gauss-seidel or jacobi"))
        })?;
    }
    o.fmu_logging = a.flag("--fmu-logging");
    Ok(o)
}

fn cmd_scenario(mut a: Args, command: String) -> Result<(), MasterError> {
    let mut run = run_options(&mut a)?;
    run.step = a.number("--step")?;
    let out = a
        .value("--out")?
        .map(PathBuf::from)
        .unwrap_or_else(|| "out/scenario".into());
    let csv_every = match a.number("--csv-every")? {
        None => None,
        Some(n) if n >= 1.0 && n.fract() == 0.0 => Some(n as usize),
        Some(n) => {
            return Err(MasterError::Usage(format!(
                "--csv-every {n}: expected a whole number >= 1"
            )));
        }
    };
    let settle = settle_criterion(&mut a)?;
    let plots = !a.flag("--no-plots");
    let quiet = a.flag("--quiet");
    a.finish()?;
    run.progress = !quiet;
    let args = ScenarioArgs {
        run,
        out: out.clone(),
        csv_every,
        plots,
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

fn cmd_step_study(mut a: Args) -> Result<(), MasterError> {
    let mut run = run_options(&mut a)?;
    let steps: Vec<f64> = match a.value("--steps")? {
        None => vec![0.01, 0.005, 0.002, 0.001, 0.0005, 0.00025, 0.0001],
        Some(s) => s
            .split(',')
            .map(|x| {
                x.trim()
                    .parse::<f64>()
                    .map_err(|_| MasterError::Usage(format!("--steps {s}: not a list of numbers")))
            })
            .collect::<Result<_, _>>()?,
    };
    let out = a
        .value("--out")?
        .map(PathBuf::from)
        .unwrap_or_else(|| "out/step-study".into());
    let settle = settle_criterion(&mut a)?;
    a.finish()?;
    run.progress = false;
    let rows = step_study(&run, &steps, settle, &out)?;
    print!("{}", aiauv_master::scenario::step_study_markdown(&rows));
    eprintln!(
        "aiauv-master: wrote {}",
        out.join("step_study.md").display()
    );
    Ok(())
}

fn cmd_system(mut a: Args) -> Result<(), MasterError> {
    let dir = a
        .value("--fmu-dir")?
        .map(PathBuf::from)
        .unwrap_or_else(|| target_dir().join("fmu"));
    a.finish()?;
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

fn cmd_generate(mut a: Args) -> Result<(), MasterError> {
    let check = a.flag("--check");
    a.finish()?;
    let dir = workspace_root().join("master").join("system");
    let stale = system::write_committed_copies(&dir, check).map_err(MasterError::Other)?;
    if check && !stale.is_empty() {
        return Err(MasterError::Other(format!(
            "not up to date: {}; run `cargo run -p aiauv-master -- generate`",
            stale.join(", ")
        )));
    }
    Ok(())
}

fn main() -> ExitCode {
    let mut list: Vec<String> = std::env::args().skip(1).collect();
    let command = format!("aiauv-master {}", list.join(" "));
    if list.is_empty() || matches!(list[0].as_str(), "help" | "--help" | "-h") {
        println!("{USAGE}");
        return if list.is_empty() {
            ExitCode::from(2)
        } else {
            ExitCode::SUCCESS
        };
    }
    let sub = list.remove(0);
    let args = Args { list };
    let result = match sub.as_str() {
        "scenario" => cmd_scenario(args, command),
        "step-study" => cmd_step_study(args),
        "system" => cmd_system(args),
        "generate" => cmd_generate(args),
        other => Err(MasterError::Usage(format!(
            "unknown command '{other}'\n\n{USAGE}"
        ))),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("aiauv-master: error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
