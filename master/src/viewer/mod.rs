//! `viewer.html`: a self-contained page that shows a run in 3D in any
//! browser, with no network at view time (a `default-src 'none'`
//! Content-Security-Policy; the drawing code is the page's own, Canvas2D,
//! in `page.html`).
//!
//! What the page holds, all computed here from the run's rows:
//! - the frames, at most [`MAX_FRAMES`] rows evenly spread over the run (the
//!   animation's [`AnimationRecord`] picks them): per frame the ten link
//!   ends, each thruster's point and axis and force, the end-effector
//!   set-point, and the reference shape `xi_d` as a ghost, all placed by
//!   aiauv-dynamics' forward kinematics ([`Scene`], [`frame_geometry`]; the
//!   page itself does no kinematics), as JSON numbers rounded to 10 um;
//! - the plots' data at the full resolution of the rows it was given (every
//!   row of the CSV; every step of a `case --viewer`): the time as f64 and,
//!   per DOF, `xi` and `xi - xi_d` as f32, base64 (about 5.3 bytes a number);
//! - the plant's radius, link colours, the thrust colour scale of the 50 N
//!   limit (the animation's), and the current over the run when the run's
//!   settings are known ([`RunSettings`], `settings.txt` beside the CSV).

use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::time::Instant;

use aiauv_dynamics::{N_LINKS, Robot};
use aiauv_system::ParamValue;

use crate::analysis::columns_of;
use crate::animation::{
    ARROW_AT_LIMIT, AnimationOptions, AnimationRecord, FrameGeometry, Scene, frame_geometry,
    thrust_colour,
};
use crate::cosim::{Observer, RunStart};
use crate::schedule::{AppliedChange, TimedSet, parse_set, parse_set_at};

/// The page's file name in a run's folder.
pub const VIEWER_FILE: &str = "viewer.html";
/// The run's start values and timed changes, beside its CSV.
pub const SETTINGS_FILE: &str = "settings.txt";
/// At most this many frames of 3D geometry in a page.
pub const MAX_FRAMES: usize = 2000;

const PAGE: &str = include_str!("page.html");
const DATA_MARK: &str = "__VIEWER_DATA__";
const TITLE_MARK: &str = "__VIEWER_TITLE__";

/// The links' colours, base first: the animation's (long links dark blue,
/// joint modules light blue, the head orange).
const LINK_COLOURS: [&str; N_LINKS] = [
    "#006699", "#6699cc", "#006699", "#6699cc", "#006699", "#6699cc", "#006699", "#6699cc",
    "#cc6600",
];

const DOF_NAMES: [&str; 14] = [
    "x", "y", "z", "phi", "theta", "psi", "q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8",
];

/// The settings of a run the viewer needs: every component's start values
/// (the plant's geometry, the current) and the timed changes as applied.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunSettings {
    pub start_values: HashMap<String, Vec<(String, ParamValue)>>,
    /// At the communication point each was applied.
    pub changes: Vec<TimedSet>,
}

impl RunSettings {
    /// The settings of a run: its start values and the changes it applied.
    pub fn of_run(
        start_values: &HashMap<String, Vec<(String, ParamValue)>>,
        changes: &[AppliedChange],
    ) -> RunSettings {
        RunSettings {
            start_values: start_values.clone(),
            changes: changes.iter().filter_map(applied).collect(),
        }
    }

    /// `settings.txt`: a comment, then one `component.variable=value` per
    /// start value (the form of `--set`) and one
    /// `time:component.variable=value` per applied change (of `--set-at`).
    pub fn text(&self) -> String {
        let mut s = String::from(
            "# The run's start values (component.variable=value, as --set) and its timed\n\
             # changes at the communication point they were applied (time:component.variable=value,\n\
             # as --set-at); `aiauv-master view` reads them for the plant's geometry and the current.\n",
        );
        let mut names: Vec<&String> = self.start_values.keys().collect();
        names.sort();
        for c in names {
            for (v, x) in &self.start_values[c] {
                let _ = writeln!(s, "{c}.{v}={x}");
            }
        }
        for c in &self.changes {
            let _ = writeln!(s, "{c}");
        }
        s
    }

    /// Reads [`RunSettings::text`] back ('#' lines and blank lines skipped).
    pub fn parse(text: &str) -> Result<RunSettings, String> {
        let mut out = RunSettings::default();
        for (n, line) in text.lines().enumerate() {
            let line = line.trim();
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let timed = line
                .split_once('=')
                .is_some_and(|(lhs, _)| lhs.contains(':'));
            let bad = |e: String| format!("line {}: {e}", n + 1);
            if timed {
                out.changes.push(parse_set_at(line).map_err(bad)?);
            } else {
                let (c, v, x) = parse_set(line).map_err(bad)?;
                out.start_values.entry(c).or_default().push((v, x));
            }
        }
        Ok(out)
    }

    /// The plant's current in NED [m/s] over the run: (from time, value),
    /// the first from the start values (the plant's default is none), then
    /// one per timed change of `plant.current_ned[i]`.
    pub fn current(&self) -> Vec<(f64, [f64; 3])> {
        let index = |var: &str| {
            var.strip_prefix("current_ned[")
                .and_then(|r| r.strip_suffix(']'))
                .and_then(|i| i.parse::<usize>().ok())
                .filter(|i| (1..=3).contains(i))
        };
        let mut c = [0.0; 3];
        for (var, x) in self
            .start_values
            .get(aiauv_system::PLANT)
            .into_iter()
            .flatten()
        {
            if let (Some(i), Some(x)) = (index(var), number(x)) {
                c[i - 1] = x;
            }
        }
        let mut out = vec![(f64::NEG_INFINITY, c)];
        let mut changes: Vec<&TimedSet> = self
            .changes
            .iter()
            .filter(|s| s.component == aiauv_system::PLANT)
            .collect();
        changes.sort_by(|a, b| a.time.total_cmp(&b.time));
        for s in changes {
            if let (Some(i), Some(x)) = (index(&s.variable), number(&s.value)) {
                c[i - 1] = x;
                out.push((s.time, c));
            }
        }
        out
    }
}

fn number(x: &ParamValue) -> Option<f64> {
    match *x {
        ParamValue::Real(x) => Some(x),
        ParamValue::Integer(i) => Some(i as f64),
        ParamValue::Boolean(_) => None,
    }
}

fn applied(c: &AppliedChange) -> Option<TimedSet> {
    c.applied_at.map(|t| TimedSet {
        time: t,
        ..c.set.clone()
    })
}

/// Writes the run's settings as `settings.txt` to `path`.
pub fn write_settings(settings: &RunSettings, path: &Path) -> Result<(), String> {
    std::fs::write(path, settings.text()).map_err(|e| format!("writing {}: {e}", path.display()))
}

/// What the page shows of a run: an [`Observer`] that keeps the frames (at
/// most [`MAX_FRAMES`]) and every row's `xi` and `xi - xi_d` for the plots.
#[derive(Clone, Debug)]
pub struct ViewerRecord {
    frames: AnimationRecord,
    settings: Option<RunSettings>,
    xi_cols: Option<Vec<usize>>,
    xi_d_cols: Option<Vec<usize>>,
    /// `xi_d` of each frame's row (the ghost).
    frame_xi_d: Vec<[f64; 14]>,
    t: Vec<f64>,
    xi: Vec<Vec<f32>>,
    err: Vec<Vec<f32>>,
}

impl Default for ViewerRecord {
    fn default() -> Self {
        ViewerRecord::new()
    }
}

impl ViewerRecord {
    pub fn new() -> ViewerRecord {
        // Frames evenly spread: the interval is span / (MAX_FRAMES - 1), or
        // 1 us for a run of a single row.
        let frames = AnimationRecord::new(AnimationOptions {
            fps: 1,
            speed: 1e-6,
            max_frames: MAX_FRAMES,
            ..AnimationOptions::default()
        });
        ViewerRecord {
            frames,
            settings: None,
            xi_cols: None,
            xi_d_cols: None,
            frame_xi_d: Vec::new(),
            t: Vec::new(),
            xi: Vec::new(),
            err: Vec::new(),
        }
    }

    /// The frames' rows.
    pub fn frames(&self) -> &AnimationRecord {
        &self.frames
    }

    /// Rows kept for the plots.
    pub fn rows(&self) -> usize {
        self.t.len()
    }

    /// The run's settings, if known.
    pub fn settings(&self) -> Option<&RunSettings> {
        self.settings.as_ref()
    }
}

impl Observer for ViewerRecord {
    fn start(&mut self, run: &RunStart<'_>) {
        self.frames.start(run);
        self.settings = Some(RunSettings::of_run(run.start_values, &[]));
        self.xi_cols = columns_of(run.columns, "xi", 14);
        self.xi_d_cols = columns_of(run.columns, "xi_d", 14);
        self.frame_xi_d.clear();
        let n = run.rows().min(10_000_000);
        self.t = Vec::with_capacity(n);
        self.xi = (0..14).map(|_| Vec::with_capacity(n)).collect();
        self.err = match self.xi_d_cols {
            Some(_) => (0..14).map(|_| Vec::with_capacity(n)).collect(),
            None => Vec::new(),
        };
    }

    fn change(&mut self, change: &AppliedChange) {
        if let (Some(s), Some(c)) = (self.settings.as_mut(), applied(change)) {
            s.changes.push(c);
        }
    }

    fn row(&mut self, row: &[f64]) {
        let before = self.frames.samples().len();
        self.frames.row(row);
        if let Some(xd) = &self.xi_d_cols
            && self.frames.samples().len() > before
        {
            self.frame_xi_d.push(std::array::from_fn(|i| row[xd[i]]));
        }
        let Some(xi) = &self.xi_cols else { return };
        self.t.push(row[0]);
        for (i, &c) in xi.iter().enumerate() {
            self.xi[i].push(row[c] as f32);
        }
        if let Some(xd) = &self.xi_d_cols {
            for i in 0..14 {
                self.err[i].push((row[xi[i]] - row[xd[i]]) as f32);
            }
        }
    }
}

/// The CSV of a run folder or file, and the settings file beside it.
pub fn run_files(path: &Path) -> (PathBuf, PathBuf) {
    let csv = if path.is_dir() {
        path.join("timeseries.csv")
    } else {
        path.to_path_buf()
    };
    let dir = csv.parent().map_or_else(PathBuf::new, Path::to_path_buf);
    (csv, dir.join(SETTINGS_FILE))
}

/// Which of `columns` the page uses: time, xi, xi_d, the thrusts and the
/// end-effector error.
fn wanted_columns(columns: &[String]) -> Vec<bool> {
    let mut wanted = vec![false; columns.len()];
    wanted[0] = true;
    for (name, n) in [
        ("xi", 14),
        ("xi_d", 14),
        ("thrust_applied", 7),
        ("tau_thr", 7),
        ("ee_error", 6),
    ] {
        for c in columns_of(columns, name, n).into_iter().flatten() {
            wanted[c] = true;
        }
    }
    wanted
}

/// Reads a run's CSV (as `scenario` writes it: a header of column names,
/// `time` first, then one row per line) into a [`ViewerRecord`], with the
/// run's settings if known (None: the plant's defaults, current unknown).
/// Only the columns the page uses are parsed.
pub fn read_csv(csv: &Path, settings: Option<RunSettings>) -> Result<ViewerRecord, String> {
    let open = || {
        std::fs::File::open(csv)
            .map(|f| BufReader::with_capacity(1 << 20, f))
            .map_err(|e| format!("reading {}: {e}", csv.display()))
    };
    let bad = |what: String| format!("{}: {what}", csv.display());
    // First pass: the columns, the rows' count and their times' span.
    let mut lines = open()?.lines();
    let header = lines
        .next()
        .ok_or_else(|| bad("empty file".into()))?
        .map_err(|e| bad(e.to_string()))?;
    let columns: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    if columns.first().map(String::as_str) != Some("time") {
        return Err(bad("the first column is not `time`".into()));
    }
    if columns_of(&columns, "xi", 14).is_none() {
        return Err(bad("no columns xi[1]..xi[14] (the plant's state)".into()));
    }
    let (mut rows, mut first, mut second, mut last) = (0usize, 0.0, f64::NAN, 0.0);
    for line in lines {
        let line = line.map_err(|e| bad(e.to_string()))?;
        if line.trim().is_empty() {
            continue;
        }
        let t: f64 = line
            .split(',')
            .next()
            .and_then(|x| x.trim().parse().ok())
            .ok_or_else(|| bad(format!("row {}: no time", rows + 1)))?;
        match rows {
            0 => first = t,
            1 => second = t,
            _ => {}
        }
        last = t;
        rows += 1;
    }
    if rows == 0 {
        return Err(bad("no rows".into()));
    }
    let wanted = wanted_columns(&columns);
    let step = if second.is_finite() {
        second - first
    } else {
        1.0
    };
    let settings_known = settings.is_some();
    let settings = settings.unwrap_or_default();
    let mut record = ViewerRecord::new();
    record.start(&RunStart {
        columns: &columns,
        start_values: &settings.start_values,
        changes: &[],
        start: first,
        stop: last,
        step,
    });
    // Second pass: the rows.
    let mut values = vec![0.0; columns.len()];
    for (k, line) in open()?.lines().skip(1).enumerate() {
        let line = line.map_err(|e| bad(e.to_string()))?;
        if line.trim().is_empty() {
            continue;
        }
        let mut n = 0;
        for (j, x) in line.split(',').enumerate() {
            if j < values.len() && wanted[j] {
                values[j] = x
                    .trim()
                    .parse()
                    .map_err(|_| bad(format!("row {}, column {}: '{x}'", k + 1, columns[j])))?;
            }
            n = j + 1;
        }
        if n != columns.len() {
            return Err(bad(format!(
                "row {} has {n} values for {} columns",
                k + 1,
                columns.len()
            )));
        }
        record.row(&values);
    }
    record.settings = if settings_known {
        Some(RunSettings {
            changes: settings.changes,
            ..record.settings.take().unwrap_or_default()
        })
    } else {
        None
    };
    Ok(record)
}

/// The written page.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewerStats {
    pub frames: usize,
    pub rows: usize,
    pub bytes: usize,
    pub seconds: f64,
}

/// Appends `x` rounded to `decimals` (trailing zeros dropped; `null` for
/// a NaN or an infinity).
fn num(s: &mut String, x: f64, decimals: usize) {
    if !x.is_finite() {
        s.push_str("null");
        return;
    }
    let start = s.len();
    let _ = write!(s, "{x:.decimals$}");
    if s[start..].contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if &s[start..] == "-0" {
        s.truncate(start);
        s.push('0');
    }
}

fn nums(s: &mut String, xs: impl IntoIterator<Item = f64>, decimals: usize) {
    list(s, xs, |s, x| num(s, x, decimals));
}

/// A JSON string; `<` escaped, so that the data cannot close its script element.
fn json_str(s: &mut String, text: &str) {
    s.push_str(&crate::case::string(text).replace('<', "\\u003c"));
}

/// A JSON array of `items`, each written by `put`.
fn list<T>(
    s: &mut String,
    items: impl IntoIterator<Item = T>,
    mut put: impl FnMut(&mut String, T),
) {
    s.push('[');
    for (i, x) in items.into_iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        put(s, x);
    }
    s.push(']');
}

fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [
            chunk[0],
            *chunk.get(1).unwrap_or(&0),
            *chunk.get(2).unwrap_or(&0),
        ];
        let n = (b[0] as u32) << 16 | (b[1] as u32) << 8 | b[2] as u32;
        for k in 0..4 {
            if k <= chunk.len() {
                out.push(A[(n >> (18 - 6 * k) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

fn f32_base64(xs: &[f32]) -> String {
    let bytes: Vec<u8> = xs.iter().flat_map(|x| x.to_le_bytes()).collect();
    base64(&bytes)
}

fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// Decimals of the embedded positions (m) and directions: 10 um.
pub const DECIMALS: usize = 5;

/// The page's data as JSON (what `page.html` reads).
pub fn data_json(record: &ViewerRecord, title: &str) -> Result<String, String> {
    let frames = record.frames();
    let samples = frames.samples();
    if samples.is_empty() {
        return Err("no frames: the rows have no xi".into());
    }
    let scene = Scene::new(frames)?;
    let params = frames.params();
    let robot = Robot::new(params).map_err(|e| format!("the plant's parameters: {e}"))?;
    let d = DECIMALS;
    let points = |s: &mut String, g: &FrameGeometry| {
        nums(s, g.points.iter().flat_map(|p| [p.x, p.y, p.z]), d);
    };
    let mut s = String::with_capacity(64 * 1024 + 12 * record.rows() * 30);
    s.push_str("{\"title\":");
    json_str(&mut s, title);
    for (key, x) in [
        ("radius", params.radius),
        ("thrust_max", params.thrust_max),
        ("arrow_at_limit", ARROW_AT_LIMIT),
    ] {
        let _ = write!(s, ",\"{key}\":");
        num(&mut s, x, d);
    }
    s.push_str(",\"link_colours\":");
    list(&mut s, LINK_COLOURS, json_str);
    s.push_str(",\"thrust_colours\":");
    list(&mut s, 0..=20, |s, k| {
        json_str(s, &hex(thrust_colour(k as f64 / 20.0)));
    });
    s.push_str(",\"dofs\":");
    list(&mut s, DOF_NAMES, json_str);
    s.push_str(",\"current\":");
    match record.settings() {
        None => s.push_str("null"),
        Some(settings) => list(&mut s, settings.current(), |s, (t, c)| {
            nums(s, [t, c[0], c[1], c[2]], 6);
        }),
    }
    // The frames.
    s.push_str(",\"frames\":{\"t\":");
    nums(&mut s, samples.iter().map(|x| x.t), 6);
    s.push_str(",\"links\":");
    list(&mut s, &scene.frames, |s, g| points(s, g));
    s.push_str(",\"thrusters\":");
    list(&mut s, &scene.frames, |s, g| {
        let values = g
            .thrusters
            .iter()
            .flat_map(|(p, a)| [p.x, p.y, p.z, a.x, a.y, a.z]);
        nums(s, values, d);
    });
    s.push_str(",\"thrust\":");
    list(&mut s, samples, |s, x| nums(s, x.thrust, 3));
    s.push_str(",\"set_point\":");
    list(&mut s, &scene.set_points, |s, p| match p {
        Some(p) => nums(s, [p.x, p.y, p.z], d),
        None => s.push_str("null"),
    });
    s.push_str(",\"ghost\":");
    if record.frame_xi_d.len() == samples.len() {
        list(&mut s, &record.frame_xi_d, |s, x| {
            points(s, &frame_geometry(&robot, x));
        });
    } else {
        s.push_str("null");
    }
    // The plots, every row.
    let _ = write!(s, "}},\"plot\":{{\"rows\":{},\"t\":\"", record.rows());
    let tb: Vec<u8> = record.t.iter().flat_map(|x| x.to_le_bytes()).collect();
    s.push_str(&base64(&tb));
    let series = |s: &mut String, x: &Vec<f32>| {
        let _ = write!(s, "\"{}\"", f32_base64(x));
    };
    s.push_str("\",\"xi\":");
    list(&mut s, &record.xi, series);
    s.push_str(",\"err\":");
    if record.err.is_empty() {
        s.push_str("null");
    } else {
        list(&mut s, &record.err, series);
    }
    s.push_str("}}");
    Ok(s)
}

fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page of a run.
pub fn page(record: &ViewerRecord, title: &str) -> Result<String, String> {
    let data = data_json(record, title)?;
    Ok(PAGE
        .replacen(TITLE_MARK, &html_escape(title), 1)
        .replacen(DATA_MARK, &data, 1))
}

/// Writes the page of a run to `path`.
pub fn write_viewer(
    record: &ViewerRecord,
    title: &str,
    path: &Path,
) -> Result<ViewerStats, String> {
    let t0 = Instant::now();
    let text = page(record, title)?;
    std::fs::write(path, &text).map_err(|e| format!("writing {}: {e}", path.display()))?;
    Ok(ViewerStats {
        frames: record.frames().samples().len(),
        rows: record.rows(),
        bytes: text.len(),
        seconds: t0.elapsed().as_secs_f64(),
    })
}

/// `aiauv-master view`: the page of a run folder's (or a CSV's) rows and
/// settings, written to `out` [default: viewer.html beside the CSV].
pub fn view(path: &Path, out: Option<&Path>) -> Result<(PathBuf, ViewerStats), String> {
    let t0 = Instant::now();
    let (csv, settings_path) = run_files(path);
    let settings = if settings_path.is_file() {
        let text = std::fs::read_to_string(&settings_path)
            .map_err(|e| format!("reading {}: {e}", settings_path.display()))?;
        Some(RunSettings::parse(&text).map_err(|e| format!("{}: {e}", settings_path.display()))?)
    } else {
        None
    };
    let record = read_csv(&csv, settings)?;
    let out = out.map_or_else(
        || {
            csv.parent()
                .map_or_else(PathBuf::new, Path::to_path_buf)
                .join(VIEWER_FILE)
        },
        Path::to_path_buf,
    );
    let mut stats = write_viewer(&record, &csv.display().to_string(), &out)?;
    stats.seconds = t0.elapsed().as_secs_f64();
    Ok((out, stats))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_of_the_rfc_examples() {
        for (a, b) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(a.as_bytes()), b);
        }
    }

    #[test]
    fn numbers_are_rounded_and_trimmed() {
        let mut s = String::new();
        nums(&mut s, [1.0, -0.000001, 2.5, 1.234567, f64::NAN, -3.1], 5);
        assert_eq!(s, "[1,0,2.5,1.23457,null,-3.1]");
        let mut j = String::new();
        json_str(&mut j, "a\"</script>\n");
        assert_eq!(j, "\"a\\\"\\u003c/script>\\n\"");
    }

    #[test]
    fn settings_round_trip_and_give_the_current() {
        let mut sv = HashMap::new();
        sv.insert(
            "plant".to_string(),
            vec![
                ("current_ned[1]".to_string(), ParamValue::Real(0.3)),
                ("link_length[2]".to_string(), ParamValue::Real(0.5)),
                ("n".to_string(), ParamValue::Integer(3)),
                ("b".to_string(), ParamValue::Boolean(true)),
            ],
        );
        let s = RunSettings {
            start_values: sv,
            changes: vec![TimedSet {
                time: 2.5,
                component: "plant".into(),
                variable: "current_ned[2]".into(),
                value: ParamValue::Real(-0.1),
            }],
        };
        let back = RunSettings::parse(&s.text()).unwrap();
        assert_eq!(back, s);
        assert_eq!(
            back.current(),
            vec![
                (f64::NEG_INFINITY, [0.3, 0.0, 0.0]),
                (2.5, [0.3, -0.1, 0.0])
            ]
        );
    }
}
