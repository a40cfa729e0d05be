//! The run's files: the time series as CSV (written as the run goes) and
//! the markdown report.

use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write as _};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::analysis::{Analysis, THRUST_LIMIT};
use crate::cosim::{Observer, RunOutcome, RunStart, replay};
use crate::error::MasterError;

/// Time between CSV rows when no interval is given [s].
pub const CSV_DEFAULT_INTERVAL: f64 = 0.01;

/// Writes the time series as the run goes: a header with the column names,
/// then one row per recorded communication point (every `every`-th, and
/// always the last), through a 1 MB buffer. Values use Rust's shortest
/// round-trip formatting, so a reader gets back the exact f64 the FMU
/// returned. The file (and its folder) is created when the run starts, so
/// bad input writes nothing.
pub struct CsvWriter {
    path: PathBuf,
    w: Option<BufWriter<File>>,
    every: Option<usize>,
    rows: usize,
    line: String,
    /// The last row, kept until the next one arrives when it was not written.
    last: Vec<f64>,
    last_written: bool,
    error: Option<std::io::Error>,
    busy: Duration,
}

impl CsvWriter {
    /// Every `every`-th row; `None`: rows [`CSV_DEFAULT_INTERVAL`] apart.
    pub fn new(path: &Path, every: Option<usize>) -> CsvWriter {
        CsvWriter {
            path: path.to_path_buf(),
            w: None,
            every: every.map(|n| n.max(1)),
            rows: 0,
            line: String::new(),
            last: Vec::new(),
            last_written: true,
            error: None,
            busy: Duration::ZERO,
        }
    }

    /// Rows apart of the written rows (known once the run started).
    pub fn every(&self) -> usize {
        self.every.unwrap_or(1)
    }

    fn open(&mut self) -> std::io::Result<()> {
        if let Some(dir) = self.path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        self.w = Some(BufWriter::with_capacity(1 << 20, File::create(&self.path)?));
        Ok(())
    }

    fn write_line(&mut self, values: &[f64]) {
        self.line.clear();
        for (j, x) in values.iter().enumerate() {
            if j > 0 {
                self.line.push(',');
            }
            let _ = write!(self.line, "{x:?}");
        }
        self.line.push('\n');
        self.put();
    }

    /// Writes `line`, keeping the first error (nothing more is written after it).
    fn put(&mut self) {
        if self.error.is_none()
            && let Some(w) = self.w.as_mut()
            && let Err(e) = w.write_all(self.line.as_bytes())
        {
            self.error = Some(e);
        }
    }

    /// Writes the last row if it was not, and flushes; returns the time
    /// spent writing [s].
    pub fn finish(mut self) -> Result<f64, MasterError> {
        let t0 = Instant::now();
        if !self.last_written {
            let last = std::mem::take(&mut self.last);
            self.write_line(&last);
        }
        let flushed = self.w.as_mut().map_or(Ok(()), |w| w.flush());
        let error = self.error.take().map_or(flushed, Err);
        error.map_err(|error| MasterError::Io {
            path: self.path.clone(),
            error,
        })?;
        Ok((self.busy + t0.elapsed()).as_secs_f64())
    }
}

impl Observer for CsvWriter {
    fn start(&mut self, run: &RunStart<'_>) {
        if let Err(e) = self.open() {
            self.error = Some(e);
        }
        let default = ((CSV_DEFAULT_INTERVAL / run.step).round() as usize).max(1);
        self.every = Some(self.every.unwrap_or(default));
        self.line = run.columns.join(",");
        self.line.push('\n');
        self.put();
        self.line.reserve(run.columns.len() * 24);
        self.last = vec![0.0; run.columns.len()];
    }

    fn row(&mut self, row: &[f64]) {
        let t0 = Instant::now();
        if self.rows.is_multiple_of(self.every()) {
            self.write_line(row);
            self.last_written = true;
        } else {
            self.last.copy_from_slice(row);
            self.last_written = false;
        }
        self.rows += 1;
        self.busy += t0.elapsed();
    }
}

/// Writes the rows of a recorded outcome as [`CsvWriter`] does during a run.
pub fn write_csv(o: &RunOutcome, path: &Path, every: usize) -> Result<(), MasterError> {
    let mut w = CsvWriter::new(path, Some(every));
    replay(o, &mut w);
    w.finish().map(|_| ())
}

fn sci(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    if (1e-3..1e3).contains(&x.abs()) {
        format!("{x:.4}")
    } else {
        format!("{x:.3e}")
    }
}

fn secs(d: std::time::Duration) -> String {
    format!("{:.3} s", d.as_secs_f64())
}

/// Extra facts for the report that the outcome does not hold.
pub struct ReportContext<'a> {
    /// The command line that produced the run.
    pub command: &'a str,
    /// Scenario text (initial shape, set-point) from the system module.
    pub scenario: &'a str,
    /// Files written beside the report: (file name, what it shows).
    pub files: &'a [(String, String)],
    /// Time spent writing the CSV [s], measured by the writer.
    pub csv_seconds: Option<f64>,
}

/// The markdown report of a run (also of a failed one: it says where it stopped).
pub fn report_markdown(o: &RunOutcome, a: Option<&Analysis>, ctx: &ReportContext<'_>) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# AIAUV tracking scenario: report\n");
    let _ = writeln!(s, "Command: `{}`\n", ctx.command);
    run_status(&mut s, o);
    let _ = writeln!(s, "## Scenario\n\n{}", ctx.scenario);

    let Some(a) = a else {
        let _ = writeln!(s, "No analysis: not enough data was recorded.");
        return s;
    };
    let _ = writeln!(s, "## Tracking errors (Table 3 of the paper)\n");
    settling_text(&mut s, a);
    error_table(&mut s, a);
    thruster_table(&mut s, a);
    motion_table(&mut s, a);
    timing_table(&mut s, o, ctx.csv_seconds);
    files_list(&mut s, ctx.files);
    s
}

/// Whether the run completed, or where it failed.
fn run_status(s: &mut String, o: &RunOutcome) {
    match &o.failure {
        None => {
            let _ = writeln!(
                s,
                "Run: completed, {} communication steps of {} s from {} s to {} s.\n",
                o.steps_done, o.step, o.start, o.stop
            );
        }
        Some(e) => {
            let _ = writeln!(
                s,
                "**Run FAILED** after {} of {} communication steps (t = {} s): {e}\n\nThe tables below cover the part that ran.\n",
                o.steps_done,
                o.steps_total,
                o.start + o.steps_done as f64 * o.step
            );
        }
    }
}

/// The settling criterion and t_s.
fn settling_text(s: &mut String, a: &Analysis) {
    let Some(st) = &a.settling else {
        let _ = writeln!(
            s,
            "No settling time: the run did not record the end-effector pose or the controller has no set-point start value.\n"
        );
        return;
    };
    let _ = writeln!(
        s,
        "Settling criterion: t_s is the first time from which the end-effector stays within {} m of its set-point position and within {} rad of its set-point orientation until the end of the run (initial errors {} m, {} rad). End-effector pose from the plant's `ee_position`/`ee_euler`, set-point from the controller's start values.\n",
        sci(st.criterion.position),
        sci(st.criterion.orientation),
        sci(st.initial_position),
        sci(st.initial_orientation),
    );
    let (pf, af) = (sci(st.final_position), sci(st.final_orientation));
    match st.t_s {
        Some(t) => {
            let _ = writeln!(
                s,
                "**t_s = {t:.3} s.** Final end-effector error: {pf} m, {af} rad.\n"
            );
        }
        None => {
            let _ = writeln!(
                s,
                "**The end-effector did not settle** by the end of the run (final error {pf} m, {af} rad): every sample counts as before settling.\n"
            );
        }
    }
}

/// Table 3 beside the paper's, and how many rows come near it.
fn error_table(s: &mut String, a: &Analysis) {
    let _ = writeln!(
        s,
        "Maximum absolute tracking error |xi - xi_d| (eq. 7), angles in rad:\n"
    );
    let _ = writeln!(
        s,
        "| DOF | paper, before settling | this run, before | paper, after settling | this run, after | after / paper |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for r in &a.errors {
        let after = r.after.map(sci).unwrap_or_else(|| "-".into());
        let ratio = r.ratio_after().map(ratio).unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            "| {} [{}] | {} | {} | {} | {} | {} |",
            r.paper.name,
            r.paper.unit,
            sci(r.paper.before),
            sci(r.before),
            sci(r.paper.after),
            after,
            ratio
        );
    }
    let rows_within = |limit: f64| -> Vec<&str> {
        a.errors
            .iter()
            .filter(|r| r.ratio_after().is_some_and(|x| x <= limit))
            .map(|r| r.paper.name)
            .collect()
    };
    let (within, beat) = (rows_within(10.0), rows_within(1.0));
    let _ = writeln!(
        s,
        "\nAfter settling, {} of 14 rows are within 10x of the paper's value and {} match or beat it ({}).\n",
        within.len(),
        beat.len(),
        if beat.is_empty() {
            "none".to_string()
        } else {
            beat.join(", ")
        }
    );
}

/// The largest thruster forces against the real robot's limit.
fn thruster_table(s: &mut String, a: &Analysis) {
    let _ = writeln!(s, "## Thruster forces\n");
    let _ = writeln!(
        s,
        "| thruster | max commanded abs(tau_thr) [N] | max applied abs(thrust_applied) [N] |"
    );
    let _ = writeln!(s, "|---|---|---|");
    for (j, t) in a.thrusters.iter().enumerate() {
        let applied = t
            .max_applied
            .map(|x| format!("{x:.2}"))
            .unwrap_or_else(|| "-".into());
        let _ = writeln!(s, "| {} | {:.2} | {applied} |", j + 1, t.max_commanded);
    }
    let m = a.max_thrust();
    // Saturation puts a force exactly at the limit, up to rounding.
    let verdict = if m < THRUST_LIMIT * (1.0 - 1e-9) {
        "below"
    } else if m <= THRUST_LIMIT * (1.0 + 1e-9) {
        "**at** (saturated)"
    } else {
        "**above**"
    };
    let _ = writeln!(
        s,
        "\nLargest thruster force: {m:.2} N, {verdict} the {THRUST_LIMIT} N limit of the real robot (paper, Section 4.3: the forces stay below it).\n"
    );
    let sat = &a.saturation;
    let last = sat
        .last
        .map(|t| format!(", the last at t = {t:.3} s"))
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "Commands at their limit (a thrust at `thrust_max` = {} N or a joint torque at `tau_q_max`, as the allocation clipped them): {} steps, {:.3} s{last}; {} of them after settling.\n",
        sat.thrust_max, sat.steps, sat.seconds, sat.after_settling
    );
}

/// How far each DOF and its reference moved.
fn motion_table(s: &mut String, a: &Analysis) {
    let _ = writeln!(s, "## Motion of each DOF\n");
    let _ = writeln!(
        s,
        "Range (max - min) over the run, of the plant's xi and of the reference xi_d:\n"
    );
    let _ = writeln!(s, "| DOF | range of xi | range of xi_d |");
    let _ = writeln!(s, "|---|---|---|");
    for r in &a.errors {
        let _ = writeln!(
            s,
            "| {} [{}] | {} | {} |",
            r.paper.name,
            r.paper.unit,
            sci(r.range),
            sci(r.range_reference)
        );
    }
}

/// Wall time of the run's parts and the real-time factor.
fn timing_table(s: &mut String, o: &RunOutcome, csv_seconds: Option<f64>) {
    let t = &o.timing;
    let simulated = o.steps_done as f64 * o.step;
    let _ = writeln!(s, "\n## Timing\n");
    let _ = writeln!(s, "| what | wall time |");
    let _ = writeln!(s, "|---|---|");
    let _ = writeln!(
        s,
        "| loading and checking the system and FMUs | {} |",
        secs(t.load)
    );
    let _ = writeln!(s, "| instantiation and initialisation | {} |", secs(t.init));
    let _ = writeln!(
        s,
        "| stepping loop ({} steps, {simulated} s simulated) | {} |",
        o.steps_done,
        secs(t.lp)
    );
    for (name, st) in &t.slaves {
        let _ = writeln!(
            s,
            "| - inside {name}: fmi2DoStep ({} calls) | {} ({:.2} us per call) |",
            st.do_step_calls,
            secs(st.do_step),
            1e6 * st.do_step.as_secs_f64() / st.do_step_calls.max(1) as f64
        );
        let _ = writeln!(
            s,
            "| - inside {name}: fmi2GetReal/fmi2SetReal ({} calls) | {} |",
            st.get_calls + st.set_calls,
            secs(st.get + st.set)
        );
    }
    let _ = writeln!(
        s,
        "| - master (exchange, recording, analysis, CSV, progress) | {} |",
        secs(t.in_master())
    );
    if let Some(c) = csv_seconds {
        let _ = writeln!(
            s,
            "| - of which writing the CSV (buffered, during the loop) | {c:.3} s |"
        );
    }
    let fmu_share = t.in_fmus().as_secs_f64() / t.lp.as_secs_f64().max(1e-12);
    let _ = writeln!(
        s,
        "\nReal-time factor of the loop: **{:.0}x** (simulated time / wall time of the loop); {:.1} % of the loop is spent inside the FMUs, {:.1} % in the master.\n",
        o.real_time_factor(),
        100.0 * fmu_share,
        100.0 * (1.0 - fmu_share)
    );
}

/// The figures inline, then every file written.
fn files_list(s: &mut String, files: &[(String, String)]) {
    let figures: Vec<&(String, String)> = files
        .iter()
        .filter(|(name, _)| name.ends_with(".png") || name.ends_with(".gif"))
        .collect();
    if !figures.is_empty() {
        let _ = writeln!(s, "## Figures\n");
        for (name, what) in figures {
            let _ = writeln!(s, "### {what}\n\n![{what}]({name})\n");
        }
    }
    if !files.is_empty() {
        let _ = writeln!(s, "## Files\n");
        for (name, what) in files {
            let _ = writeln!(s, "- [{name}]({name}): {what}");
        }
    }
}

/// A ratio with three significant digits, in plain or scientific notation
/// (0.0123, 4.39, 98.1, 1.23e-3): never rounded to 0.00.
fn ratio(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor();
    if (-2.0..3.0).contains(&e) {
        let decimals = (2.0 - e).max(0.0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.2e}")
    }
}
