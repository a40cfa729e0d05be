//! The main job: run the tracking scenario and write its CSV, report and plots
//! to an output folder; and the communication-step study built on it.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::analysis::{Analysis, OnlineAnalysis, SettleCriterion};
use crate::animation::{ANIMATION_FILE, AnimationOptions, AnimationRecord, AnimationStats};
use crate::cosim::{Observer, RunOptions, RunOutcome, run_observed};
use crate::error::MasterError;
use crate::record::PlotRecord;
pub use crate::report::CSV_DEFAULT_INTERVAL;
use crate::report::{CsvWriter, ReportContext, report_markdown};
use crate::viewer::{
    RunSettings, SETTINGS_FILE, VIEWER_FILE, ViewerStats, read_csv, write_settings, write_viewer,
};
use aiauv_system::{Scenario, describe_scenario};

/// Everything `aiauv-master scenario` does.
#[derive(Clone, Debug)]
pub struct ScenarioArgs {
    pub run: RunOptions,
    pub out: PathBuf,
    /// Write every n-th row to the CSV; `None` = rows [`CSV_DEFAULT_INTERVAL`]
    /// apart (the analysis uses every row).
    pub csv_every: Option<usize>,
    pub plots: bool,
    /// Write `animation.gif` (None: no animation).
    pub animation: Option<AnimationOptions>,
    /// Write `viewer.html` (from the CSV written) and `settings.txt`.
    pub viewer: bool,
    pub settle: SettleCriterion,
    /// The command line, quoted in the report.
    pub command: String,
}

impl ScenarioArgs {
    pub fn new(system: impl Into<PathBuf>, out: impl Into<PathBuf>) -> ScenarioArgs {
        ScenarioArgs {
            run: RunOptions::new(system),
            out: out.into(),
            csv_every: None,
            plots: true,
            animation: Some(AnimationOptions::default()),
            viewer: true,
            settle: SettleCriterion::default(),
            command: String::new(),
        }
    }
}

pub struct ScenarioResult {
    pub outcome: RunOutcome,
    pub analysis: Option<Analysis>,
    /// Files written, relative to the output folder: (name, what it holds).
    pub files: Vec<(String, String)>,
    /// Why the plots are missing, if they are.
    pub plot_error: Option<String>,
    /// The animation written, or why it is missing (None: not asked for).
    pub animation: Option<Result<AnimationStats, String>>,
    /// The viewer written, or why it is missing (None: not asked for).
    pub viewer: Option<Result<ViewerStats, String>>,
    pub analysis_error: Option<String>,
}

impl ScenarioResult {
    /// The first problem of the run, for the exit status.
    pub fn problem(&self) -> Option<String> {
        if let Some(e) = &self.outcome.failure {
            return Some(e.to_string());
        }
        if let Some(e) = &self.analysis_error {
            return Some(format!("analysis: {e}"));
        }
        if let Some(e) = &self.plot_error {
            return Some(format!("plots: {e}"));
        }
        if let Some(Err(e)) = &self.animation {
            return Some(format!("animation: {e}"));
        }
        match &self.viewer {
            Some(Err(e)) => Some(format!("viewer: {e}")),
            _ => None,
        }
    }
}

/// Describes the default scenario when the system carries its start values,
/// otherwise lists the controller's set-point as bound in the system file.
fn scenario_text(o: &RunOutcome) -> String {
    let default = Scenario::default();
    let sys_default = aiauv_system::tracking_system(&default);
    let same = sys_default.components.iter().all(|c| {
        o.system
            .component(&c.name)
            .is_some_and(|oc| oc.parameters == c.parameters)
    }) && o
        .start_values
        .iter()
        .all(|(k, v)| o.system.component(k).is_some_and(|c| c.parameters == *v))
        && o.changes.is_empty();
    let mut s = String::new();
    if same {
        let _ = writeln!(
            s,
            "The default scenario (master/README.md explains the choices):\n"
        );
        s.push_str(&describe_scenario(&default));
    } else {
        let _ = writeln!(
            s,
            "Start values from the system file and the command line:\n"
        );
        let mut names: Vec<&String> = o.start_values.keys().collect();
        names.sort();
        for c in names {
            let list: Vec<String> = o.start_values[c]
                .iter()
                .map(|(n, v)| format!("`{n} = {v}`"))
                .collect();
            let _ = writeln!(s, "- {c}: {}", list.join(", "));
        }
    }
    if !o.changes.is_empty() {
        let _ = writeln!(s, "\nTimed changes (`--set-at`), in time order:\n");
        for c in &o.changes {
            let when = c.applied_at.map_or("never reached".to_string(), |t| {
                format!("applied at t = {t} s")
            });
            let _ = writeln!(
                s,
                "- t = {} s: `{}.{} = {}` ({when})",
                c.set.time, c.set.component, c.set.variable, c.set.value
            );
        }
    }
    let order = o
        .system
        .components
        .iter()
        .map(|c| c.name.as_str())
        .collect::<Vec<_>>()
        .join(" then ");
    let ordering = match o.ordering {
        crate::cosim::Ordering::GaussSeidel => format!("Gauss-Seidel ordering: {order}"),
        crate::cosim::Ordering::Jacobi => {
            "Jacobi ordering (every input set from the outputs at t, then every component steps)"
                .to_string()
        }
    };
    let _ = writeln!(
        s,
        "\nThis run: communication step {} s, from {} s to {} s, {ordering} (master/src/cosim.rs).\n",
        o.step, o.start, o.stop,
    );
    for w in &o.warnings {
        let _ = writeln!(s, "**Warning:** {w}\n");
    }
    s
}

/// Runs the scenario and writes `timeseries.csv` (as the run goes),
/// `report.md` and the figures into `args.out`. A run that fails part-way
/// still writes what it reached (the report says where it stopped); `Err`
/// only when nothing ran.
pub fn run_scenario(args: &ScenarioArgs) -> Result<ScenarioResult, MasterError> {
    let csv = "timeseries.csv";
    // Default: rows 10 ms apart (2001 rows for the 20 s scenario, enough for
    // plots and post-processing; the analysis sees every step). `--csv-every
    // 1` writes every step.
    let mut writer = CsvWriter::new(&args.out.join(csv), args.csv_every);
    let mut online = OnlineAnalysis::new(args.settle);
    let mut record = PlotRecord::new();
    let mut frames = args.animation.map(AnimationRecord::new);
    // Bad input fails in `run_observed`, before anything is written.
    let outcome = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut writer, &mut online];
        if args.plots {
            observers.push(&mut record);
        }
        if let Some(f) = frames.as_mut() {
            observers.push(f);
        }
        run_observed(&args.run, &mut observers)?
    };
    std::fs::create_dir_all(&args.out).map_err(|error| MasterError::Io {
        path: args.out.clone(),
        error,
    })?;
    let every = writer.every();
    let csv_seconds = writer.finish()?;
    let mut files = vec![(
        csv.to_string(),
        format!(
            "time series, {} columns, every {} communication step(s)",
            outcome.columns.len(),
            every
        ),
    )];

    let (analysis, analysis_error) = match online.finish(outcome.failure.is_none()) {
        Ok(a) => (Some(a), None),
        Err(e) => (None, Some(e)),
    };
    let mut plot_error = None;
    if args.plots
        && let Some(a) = &analysis
    {
        match crate::plot::write_plots(&record, a, &args.out) {
            Ok(names) => files.extend(names),
            Err(e) => plot_error = Some(e),
        }
    }
    let animation = frames.map(|f| {
        let t_s = analysis
            .as_ref()
            .and_then(|a| a.settling.as_ref().and_then(|s| s.t_s));
        let stats = crate::animation::write_animation(&f, t_s, &args.out.join(ANIMATION_FILE))?;
        // First of the figures.
        files.insert(1, (ANIMATION_FILE.to_string(), animation_text(&stats)));
        Ok(stats)
    });
    let viewer = args.viewer.then(|| {
        let settings = RunSettings::of_run(&outcome.start_values, &outcome.changes);
        write_settings(&settings, &args.out.join(SETTINGS_FILE))?;
        files.push((
            SETTINGS_FILE.to_string(),
            "the run's start values and timed changes (as --set / --set-at), for `aiauv-master view`".to_string(),
        ));
        let record = read_csv(&args.out.join(csv), Some(settings))?;
        let title = args.out.join(csv).display().to_string();
        let stats = write_viewer(&record, &title, &args.out.join(VIEWER_FILE))?;
        files.insert(1, (VIEWER_FILE.to_string(), viewer_text(&stats)));
        Ok(stats)
    });
    let report = "report.md";
    files.insert(0, (report.to_string(), "this report".to_string()));
    let text = report_markdown(
        &outcome,
        analysis.as_ref(),
        &ReportContext {
            command: &args.command,
            scenario: &scenario_text(&outcome),
            files: &files,
            csv_seconds: Some(csv_seconds),
        },
    );
    let path = args.out.join(report);
    std::fs::write(&path, text).map_err(|error| MasterError::Io { path, error })?;
    Ok(ScenarioResult {
        outcome,
        analysis,
        files,
        plot_error,
        animation,
        viewer,
        analysis_error,
    })
}

/// What the report says of the viewer.
fn viewer_text(s: &ViewerStats) -> String {
    format!(
        "3D viewer: open in a browser (no network needed) to orbit, zoom and play the run, with the reference shape xi_d as a ghost, the thrust arrows, the current and a plot of any DOF; {} frames, {} rows for the plots, {:.1} MB (`aiauv-master view` writes it for any run folder)",
        s.frames,
        s.rows,
        s.bytes as f64 / 1e6
    )
}

/// What the report says of the animation.
fn animation_text(s: &AnimationStats) -> String {
    format!(
        "Animation: the robot of the recorded xi (3D, top and side views), thrust arrows scaled to the force limit, the end-effector set-point and path; {} frames, {} x {} px, {:.1} MB",
        s.frames,
        s.size.0,
        s.size.1,
        s.bytes as f64 / 1e6
    )
}

/// One row of the communication-step study.
#[derive(Clone, Debug)]
pub struct StudyRow {
    pub step: f64,
    pub t_s: Option<f64>,
    /// After-settling maximum error per DOF (None if it did not settle).
    pub after: Vec<Option<f64>>,
    pub max_thrust: f64,
    pub loop_seconds: f64,
    pub real_time_factor: f64,
    pub failure: Option<String>,
}

/// Runs the system once per step (no CSV, no plots) and tabulates the
/// after-settling errors and the wall time; writes `step_study.md` into `out`.
pub fn step_study(
    base: &RunOptions,
    steps: &[f64],
    settle: SettleCriterion,
    out: &Path,
) -> Result<Vec<StudyRow>, MasterError> {
    std::fs::create_dir_all(out).map_err(|error| MasterError::Io {
        path: out.to_path_buf(),
        error,
    })?;
    let mut rows = Vec::new();
    for &h in steps {
        let mut opts = base.clone();
        opts.step = Some(h);
        eprintln!("step study: h = {h} s");
        let mut online = OnlineAnalysis::new(settle);
        let o = run_observed(&opts, &mut [&mut online])?;
        let a = online.finish(o.failure.is_none()).ok();
        rows.push(StudyRow {
            step: h,
            t_s: a
                .as_ref()
                .and_then(|a| a.settling.as_ref().and_then(|s| s.t_s)),
            after: a
                .as_ref()
                .map(|a| a.errors.iter().map(|e| e.after).collect())
                .unwrap_or_else(|| vec![None; 14]),
            max_thrust: a.as_ref().map(|a| a.max_thrust()).unwrap_or(f64::NAN),
            loop_seconds: o.timing.lp.as_secs_f64(),
            real_time_factor: o.real_time_factor(),
            failure: o.failure.as_ref().map(|e| e.to_string()),
        });
    }
    let path = out.join("step_study.md");
    std::fs::write(&path, step_study_markdown(&rows))
        .map_err(|error| MasterError::Io { path, error })?;
    Ok(rows)
}

pub fn step_study_markdown(rows: &[StudyRow]) -> String {
    let names = [
        "x", "y", "z", "phi", "theta", "psi", "q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8",
    ];
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Maximum absolute tracking error after settling (m, rad) per communication step h, with the settling time, the largest thruster force and the wall time of the stepping loop:\n"
    );
    let _ = write!(s, "| h [s] | t_s [s] |");
    for n in names {
        let _ = write!(s, " {n} |");
    }
    let _ = writeln!(
        s,
        " max thrust [N] | loop wall time [s] | real-time factor |"
    );
    let _ = write!(s, "|---|---|");
    for _ in names {
        let _ = write!(s, "---|");
    }
    let _ = writeln!(s, "---|---|---|");
    let mut notes = Vec::new();
    for r in rows {
        let ts = match (&r.failure, r.t_s) {
            (Some(_), _) => {
                notes.push(r);
                "failed (see below)".to_string()
            }
            (None, Some(t)) => format!("{t:.2}"),
            (None, None) => "not settled".into(),
        };
        let _ = write!(s, "| {} | {ts} |", r.step);
        for e in &r.after {
            let _ = write!(
                s,
                " {} |",
                e.map(|x| format!("{x:.2e}")).unwrap_or_else(|| "-".into())
            );
        }
        let _ = writeln!(
            s,
            " {:.1} | {:.2} | {:.0}x |",
            r.max_thrust, r.loop_seconds, r.real_time_factor
        );
    }
    if !notes.is_empty() {
        let _ = writeln!(
            s,
            "\nFailed runs (wall time and real-time factor up to the failure):\n"
        );
        for r in notes {
            let text: Vec<&str> = r
                .failure
                .as_deref()
                .unwrap_or("")
                .lines()
                .map(str::trim)
                .collect();
            let _ = writeln!(s, "- h = {} s: {}", r.step, text.join(" "));
        }
    }
    s
}
