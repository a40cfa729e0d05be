//! The run's files: the time series as CSV and the markdown report.

use std::fmt::Write as _;
use std::io::{BufWriter, Write as _};
use std::path::Path;

use crate::analysis::{Analysis, THRUST_LIMIT};
use crate::cosim::RunOutcome;
use crate::error::MasterError;

/// Writes the recorded time series: a header with the column names, then
/// one row per recorded communication point (every `every`-th, and always the
/// last). Values use Rust's shortest round-trip formatting, so a reader gets
/// back the exact f64 the FMU returned.
pub fn write_csv(o: &RunOutcome, path: &Path, every: usize) -> Result<(), MasterError> {
    let io = |error| MasterError::Io {
        path: path.to_path_buf(),
        error,
    };
    let f = std::fs::File::create(path).map_err(io)?;
    let mut w = BufWriter::with_capacity(1 << 20, f);
    writeln!(w, "{}", o.columns.join(",")).map_err(io)?;
    let rows = o.rows();
    let every = every.max(1);
    let mut line = String::with_capacity(o.columns.len() * 24);
    for r in (0..rows).filter(|r| r % every == 0 || *r + 1 == rows) {
        line.clear();
        for (j, x) in o.row(r).iter().enumerate() {
            if j > 0 {
                line.push(',');
            }
            let _ = write!(line, "{x:?}");
        }
        line.push('\n');
        w.write_all(line.as_bytes()).map_err(io)?;
    }
    w.flush().map_err(io)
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
    /// Time spent writing the CSV [s], measured by the caller.
    pub csv_seconds: Option<f64>,
}

/// The markdown report of a run (also of a failed one: it says where it stopped).
pub fn report_markdown(o: &RunOutcome, a: Option<&Analysis>, ctx: &ReportContext<'_>) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# AIAUV tracking scenario: report\n");
    let _ = writeln!(s, "Command: `{}`\n", ctx.command);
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
    let _ = writeln!(s, "## Scenario\n\n{}", ctx.scenario);

    let Some(a) = a else {
        let _ = writeln!(s, "No analysis: not enough data was recorded.");
        return s;
    };

    let _ = writeln!(s, "## Tracking errors (Table 3 of the paper)\n");
    match &a.settling {
        Some(st) => {
            let _ = writeln!(
                s,
                "Settling criterion: t_s is the first time from which the end-effector stays within {} m of its set-point position and within {} rad of its set-point orientation until the end of the run (initial errors {} m, {} rad). End-effector pose from the plant's `ee_position`/`ee_euler`, set-point from the controller's start values.\n",
                sci(st.criterion.position),
                sci(st.criterion.orientation),
                sci(st.initial_position),
                sci(st.initial_orientation),
            );
            match st.t_s {
                Some(t) => {
                    let _ = writeln!(
                        s,
                        "**t_s = {t:.3} s.** Final end-effector error: {} m, {} rad.\n",
                        sci(st.final_position),
                        sci(st.final_orientation)
                    );
                }
                None => {
                    let _ = writeln!(
                        s,
                        "**The end-effector did not settle** by the end of the run (final error {} m, {} rad): every sample counts as before settling.\n",
                        sci(st.final_position),
                        sci(st.final_orientation)
                    );
                }
            }
        }
        None => {
            let _ = writeln!(
                s,
                "No settling time: the run did not record the end-effector pose or the controller has no set-point start value.\n"
            );
        }
    }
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
    let within: Vec<&str> = a
        .errors
        .iter()
        .filter(|r| r.ratio_after().is_some_and(|x| x <= 10.0))
        .map(|r| r.paper.name)
        .collect();
    let beat: Vec<&str> = a
        .errors
        .iter()
        .filter(|r| r.ratio_after().is_some_and(|x| x <= 1.0))
        .map(|r| r.paper.name)
        .collect();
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
        "| - master (exchange, recording, progress) | {} |",
        secs(t.in_master())
    );
    if let Some(c) = ctx.csv_seconds {
        let _ = writeln!(s, "| writing the CSV (after the loop) | {c:.3} s |");
    }
    let fmu_share = t.in_fmus().as_secs_f64() / t.lp.as_secs_f64().max(1e-12);
    let _ = writeln!(
        s,
        "\nReal-time factor of the loop: **{:.0}x** (simulated time / wall time of the loop); {:.1} % of the loop is spent inside the FMUs, {:.1} % in the master.\n",
        o.real_time_factor(),
        100.0 * fmu_share,
        100.0 * (1.0 - fmu_share)
    );

    let figures: Vec<&(String, String)> = ctx
        .files
        .iter()
        .filter(|(name, _)| name.ends_with(".png"))
        .collect();
    if !figures.is_empty() {
        let _ = writeln!(s, "## Figures\n");
        for (name, what) in figures {
            let _ = writeln!(s, "### {what}\n\n![{what}]({name})\n");
        }
    }
    if !ctx.files.is_empty() {
        let _ = writeln!(s, "## Files\n");
        for (name, what) in ctx.files {
            let _ = writeln!(s, "- [{name}]({name}): {what}");
        }
    }
    s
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
