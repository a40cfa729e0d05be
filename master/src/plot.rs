//! PNG figures like the paper's Figures 2-4, drawn with plotters' bitmap
//! backend: base position and orientation against the reference (Fig. 2),
//! joint angles against the reference (Fig. 3), thruster forces with the 50 N
//! limit (Fig. 4), plus the tracking errors on a log scale with t_s marked,
//! the end-effector error to the set-point, and the joint torques.
//!
//! Text needs a TrueType font: the file named by the environment variable
//! `AIAUV_FONT`, else DejaVu Sans from Debian's fonts-dejavu-core
//! (`/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf`), else the copy that
//! `cargo xtask setup` puts in `.tools/font/`.
//!
//! The figures are drawn from the run's [`PlotRecord`]: each line at most
//! [`MAX_POINTS`] points, the minimum and the maximum of each time bucket, so
//! chattering or a spike stays visible (plain striding would hide it) and a
//! run of any length costs the same memory.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};

use crate::analysis::{Analysis, THRUST_LIMIT};
pub use crate::record::MAX_POINTS;
use crate::record::{LOG_FLOOR, PlotRecord};

/// Width of data lines: 1 px. plotters draws wider polylines as polygons with
/// unbounded miter joins, which at the sharp corners of a chattering signal
/// (the thruster forces) paint spikes well beyond the data.
const DATA_LINE_WIDTH: u32 = 1;

pub(crate) const FONT: &str = "sans-serif";
/// Where Debian's fonts-dejavu-core puts DejaVu Sans.
pub const DEFAULT_FONT_PATH: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Registers the font once; the error says how to get one.
pub(crate) fn ensure_font() -> Result<(), String> {
    static RESULT: OnceLock<Result<(), String>> = OnceLock::new();
    RESULT
        .get_or_init(|| {
            // AIAUV_FONT, else Debian's, else the copy `cargo xtask setup`
            // takes from a PyPI wheel when Debian's is not installed.
            let path = std::env::var_os("AIAUV_FONT").map(PathBuf::from).unwrap_or_else(|| {
                let copy = aiauv_system::layout::workspace_root().join(".tools/font/DejaVuSans.ttf");
                if Path::new(DEFAULT_FONT_PATH).is_file() || !copy.is_file() {
                    DEFAULT_FONT_PATH.into()
                } else {
                    copy
                }
            });
            let bytes = std::fs::read(&path).map_err(|e| {
                format!(
                    "the plots need a TrueType font and {} cannot be read ({e}): run `cargo xtask setup`, \
                     install Debian's fonts-dejavu-core (apt-get install fonts-dejavu-core) or set AIAUV_FONT to a .ttf file",
                    path.display()
                )
            })?;
            // plotters keeps fonts for the life of the process.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            register_font(FONT, FontStyle::Normal, bytes)
                .map_err(|_| format!("{} is not a usable TrueType font", path.display()))
        })
        .clone()
}

fn y_range(series: &[&[(f64, f64)]]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for &(_, y) in s.iter() {
            if y.is_finite() {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
    }
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    // A flat line gets a band around it rather than a zero-height axis.
    let pad = if span < 1e-9 * (1.0 + lo.abs()) {
        1e-3 * (1.0 + lo.abs())
    } else {
        0.06 * span
    };
    (lo - pad, hi + pad)
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, plotters::coord::Shift>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing failed: {e:?}")
}

/// A chart against time, its y axis linear or logarithmic.
type Chart<'a, 'b, Y> = ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, Y>>;

/// The drawing area of a figure: `size` pixels, white, `title` on top.
fn figure<'a>(path: &'a Path, size: (u32, u32), title: &str) -> Result<Area<'a>, String> {
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    root.titled(title, (FONT, 24)).map_err(err)
}

/// Tick labels of a logarithmic axis.
fn power_of_ten(y: &f64) -> String {
    format!("{y:.0e}")
}

/// Axes and grid: tick labels `text` px high, axis descriptions one more;
/// `y_labels` formats the y ticks (plotters' default if `None`).
fn draw_mesh<Y>(
    chart: &mut Chart<'_, '_, Y>,
    y_desc: &str,
    text: u32,
    y_labels: Option<&dyn Fn(&f64) -> String>,
) -> Result<(), String>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut mesh = chart.configure_mesh();
    mesh.x_desc("t [s]")
        .y_desc(y_desc)
        .label_style((FONT, text))
        .axis_desc_style((FONT, text + 1))
        .light_line_style(RGBColor(238, 238, 238))
        .max_light_lines(2);
    if let Some(format) = y_labels {
        mesh.y_label_formatter(format);
    }
    mesh.draw().map_err(err)
}

/// The legend of the labelled series, labels `text` px high.
fn draw_legend<'a, 'b: 'a, Y>(
    chart: &mut Chart<'a, 'b, Y>,
    text: u32,
    position: SeriesLabelPosition,
) -> Result<(), String>
where
    Y: Ranged<ValueType = f64>,
{
    chart
        .configure_series_labels()
        .label_font((FONT, text))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .position(position)
        .draw()
        .map_err(err)
}

/// What the legend shows for a line drawn in `color`.
fn swatch(color: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
}

/// A solid data line, labelled in the legend.
fn draw_line<Y>(
    chart: &mut Chart<'_, '_, Y>,
    points: &[(f64, f64)],
    color: RGBColor,
    label: impl Into<String>,
) -> Result<(), String>
where
    Y: Ranged<ValueType = f64>,
{
    chart
        .draw_series(LineSeries::new(
            points.iter().copied(),
            color.stroke_width(DATA_LINE_WIDTH),
        ))
        .map_err(err)?
        .label(label)
        .legend(swatch(color));
    Ok(())
}

/// A dashed 1 px straight line between two points, not in the legend.
fn draw_dashed<Y>(
    chart: &mut Chart<'_, '_, Y>,
    ends: [(f64, f64); 2],
    (dash, gap): (u32, u32),
    color: RGBColor,
) -> Result<(), String>
where
    Y: Ranged<ValueType = f64>,
{
    chart
        .draw_series(DashedLineSeries::new(
            ends,
            dash,
            gap,
            color.stroke_width(1),
        ))
        .map_err(err)?;
    Ok(())
}

/// One panel: measured (solid) against reference (dashed).
fn panel_pair(
    area: &Area<'_>,
    title: &str,
    unit: &str,
    measured: &[(f64, f64)],
    reference: &[(f64, f64)],
    t_end: f64,
) -> Result<(), String> {
    let (lo, hi) = y_range(&[measured, reference]);
    let t0 = measured.first().map(|p| p.0).unwrap_or(0.0);
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 18))
        .margin(6)
        .margin_right(28)
        .x_label_area_size(32)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t_end.max(t0 + 1e-9), lo..hi)
        .map_err(err)?;
    draw_mesh(&mut chart, unit, 13, None)?;
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    draw_line(&mut chart, measured, blue, "measured")?;
    chart
        .draw_series(DashedLineSeries::new(
            reference.iter().copied(),
            7,
            4,
            red.stroke_width(DATA_LINE_WIDTH),
        ))
        .map_err(err)?
        .label("reference")
        .legend(swatch(red));
    draw_legend(&mut chart, 12, SeriesLabelPosition::LowerRight)
}

fn figure_pairs(
    o: &PlotRecord,
    path: &Path,
    title: &str,
    dofs: &[(usize, &str, &str)],
    grid: (usize, usize),
    size: (u32, u32),
) -> Result<(), String> {
    let (_, t_end) = o.span();
    let root = figure(path, size, title)?;
    let areas = root.split_evenly(grid);
    for (area, &(i, name, unit)) in areas.iter().zip(dofs) {
        let m = o.series(&format!("xi[{i}]"))?;
        let r = o.series(&format!("xi_d[{i}]"))?;
        panel_pair(area, name, unit, &m, &r, t_end)?;
    }
    root.present().map_err(err)
}

const PALETTE: [RGBColor; 14] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(128, 0, 0),
    RGBColor(0, 100, 0),
    RGBColor(0, 0, 0),
];

/// The lines `array[1..=n]` of one figure (thruster forces, joint torques),
/// with dashed +-`limit` lines when the values come near it.
struct Lines<'a> {
    array: &'a str,
    n: usize,
    title: &'a str,
    y_desc: &'a str,
    label: &'a str,
    limit: Option<f64>,
}

fn figure_lines(o: &PlotRecord, path: &Path, f: &Lines<'_>) -> Result<(), String> {
    let (t0, t_end) = o.span();
    let series: Vec<Vec<(f64, f64)>> = (1..=f.n)
        .map(|j| o.series(&format!("{}[{j}]", f.array)))
        .collect::<Result<_, _>>()?;
    let refs: Vec<&[(f64, f64)]> = series.iter().map(Vec::as_slice).collect();
    let (lo, hi) = y_range(&refs);
    // Show the limit when the values come near it, otherwise zoom on them.
    let (lo, hi) = match f.limit {
        Some(limit) if hi.abs().max(lo.abs()) > 0.5 * limit => {
            (lo.min(-1.1 * limit), hi.max(1.1 * limit))
        }
        _ => (lo, hi),
    };
    let root = figure(path, (1400, 700), f.title)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .margin_right(32)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .build_cartesian_2d(t0..t_end.max(t0 + 1e-9), lo..hi)
        .map_err(err)?;
    draw_mesh(&mut chart, f.y_desc, 14, None)?;
    for (j, s) in series.iter().enumerate() {
        draw_line(&mut chart, s, PALETTE[j], format!("{} {}", f.label, j + 1))?;
    }
    if let Some(limit) = f.limit
        && (hi >= limit || lo <= -limit)
    {
        for lim in [limit, -limit] {
            draw_dashed(&mut chart, [(t0, lim), (t_end, lim)], (10, 6), BLACK)?;
        }
    }
    draw_legend(&mut chart, 13, SeriesLabelPosition::UpperRight)?;
    root.present().map_err(err)
}

/// The end-effector pose error of the controller's `ee_error` (set-point minus
/// pose, position and rotation vector), as magnitudes on a log scale.
fn figure_ee_error(o: &PlotRecord, a: &Analysis, path: &Path) -> Result<(), String> {
    let (t0, t_end) = o.span();
    let floor = LOG_FLOOR;
    let series = [
        ("|position error| [m]", o.series("ee_position_error")?),
        (
            "|orientation error| [rad]",
            o.series("ee_orientation_error")?,
        ),
    ];
    let hi = series
        .iter()
        .flat_map(|(_, s)| s.iter().map(|p| p.1))
        .filter(|x| x.is_finite())
        .fold(floor * 10.0, f64::max);
    let criterion = a.settling.as_ref().map(|s| s.criterion);
    let title = match a.settling.as_ref().and_then(|s| s.t_s) {
        Some(ts) => format!("End-effector error to the set-point (t_s = {ts:.2} s, dashed)"),
        None => "End-effector error to the set-point (did not settle)".to_string(),
    };
    let root = figure(path, (1400, 700), &title)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .margin_right(32)
        .x_label_area_size(36)
        .y_label_area_size(80)
        .build_cartesian_2d(t0..t_end.max(t0 + 1e-9), (floor..hi * 2.0).log_scale())
        .map_err(err)?;
    draw_mesh(&mut chart, "error [m], [rad]", 14, Some(&power_of_ten))?;
    for (j, (label, s)) in series.iter().enumerate() {
        draw_line(&mut chart, s, PALETTE[j], *label)?;
    }
    if let Some(c) = criterion {
        for (j, level) in [c.position, c.orientation].into_iter().enumerate() {
            draw_dashed(
                &mut chart,
                [(t0, level), (t_end, level)],
                (4, 4),
                PALETTE[j],
            )?;
        }
    }
    if let Some(ts) = a.settling.as_ref().and_then(|s| s.t_s) {
        draw_dashed(&mut chart, [(ts, floor), (ts, hi * 2.0)], (8, 6), BLACK)?;
    }
    draw_legend(&mut chart, 13, SeriesLabelPosition::UpperRight)?;
    root.present().map_err(err)
}

fn figure_errors(o: &PlotRecord, a: &Analysis, path: &Path) -> Result<(), String> {
    let (t0, t_end) = o.span();
    let floor = LOG_FLOOR;
    let names = [
        "x", "y", "z", "phi", "theta", "psi", "q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8",
    ];
    let title = match a.settling.as_ref().and_then(|s| s.t_s) {
        Some(ts) => format!("Tracking errors |xi - xi_d| (t_s = {ts:.2} s, dashed)"),
        None => "Tracking errors |xi - xi_d| (did not settle)".to_string(),
    };
    let root = figure(path, (1400, 900), &title)?;
    let halves = root.split_evenly((1, 2));
    for (h, (range, what)) in halves
        .iter()
        .zip([(0..6, "base: m, rad"), (6..14, "joints: rad")])
    {
        let mut series = Vec::new();
        let mut hi = floor * 10.0;
        for i in range.clone() {
            let e = o.series(&format!("error[{}]", i + 1))?;
            hi = e
                .iter()
                .map(|p| p.1)
                .filter(|x| x.is_finite())
                .fold(hi, f64::max);
            series.push((i, e));
        }
        let mut chart = ChartBuilder::on(h)
            .caption(what, (FONT, 18))
            .margin(10)
            .margin_right(28)
            .x_label_area_size(36)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t_end.max(t0 + 1e-9), (floor..hi * 2.0).log_scale())
            .map_err(err)?;
        draw_mesh(&mut chart, "|error|", 13, Some(&power_of_ten))?;
        for (i, s) in &series {
            draw_line(&mut chart, s, PALETTE[*i], names[*i])?;
        }
        if let Some(ts) = a.settling.as_ref().and_then(|s| s.t_s) {
            draw_dashed(&mut chart, [(ts, floor), (ts, hi * 2.0)], (8, 6), BLACK)?;
        }
        draw_legend(&mut chart, 12, SeriesLabelPosition::UpperRight)?;
    }
    root.present().map_err(err)
}

/// Writes the figures into `dir`; returns (file name, what it shows).
pub fn write_plots(
    o: &PlotRecord,
    a: &Analysis,
    dir: &Path,
) -> Result<Vec<(String, String)>, String> {
    ensure_font()?;
    if o.rows() < 2 {
        return Err("fewer than two samples: nothing to plot".into());
    }
    let mut written = Vec::new();
    // Draws the figure `file` and lists it.
    let mut draw = |file: &str, what: &str, figure: &dyn Fn(&Path) -> Result<(), String>| {
        figure(&dir.join(file))?;
        written.push((file.to_string(), what.to_string()));
        Ok::<(), String>(())
    };
    let base = [
        (1, "x", "[m]"),
        (2, "y", "[m]"),
        (3, "z", "[m]"),
        (4, "phi", "[rad]"),
        (5, "theta", "[rad]"),
        (6, "psi", "[rad]"),
    ];
    draw(
        "fig2_base.png",
        "Fig. 2: base position and orientation against the reference",
        &|p| {
            let title = "Position and orientation of the base (cf. paper Fig. 2)";
            figure_pairs(o, p, title, &base, (3, 2), (1400, 1100))
        },
    )?;
    let joints: Vec<(usize, String)> = (1..=8).map(|i| (6 + i, format!("q{i}"))).collect();
    let joints: Vec<(usize, &str, &str)> = joints
        .iter()
        .map(|(i, n)| (*i, n.as_str(), "[rad]"))
        .collect();
    draw(
        "fig3_joints.png",
        "Fig. 3: joint angles against the reference",
        &|p| {
            let title = "Joint angles (cf. paper Fig. 3)";
            figure_pairs(o, p, title, &joints, (4, 2), (1400, 1300))
        },
    )?;
    let thrusters = Lines {
        array: "tau_thr",
        n: 7,
        title: "Thruster forces tau_thr (commanded by the controller, applied by the plant)",
        y_desc: "force [N]",
        label: "thruster",
        limit: Some(THRUST_LIMIT),
    };
    draw(
        "fig4_thrusters.png",
        "Fig. 4: thruster forces with the 50 N limit",
        &|p| figure_lines(o, p, &thrusters),
    )?;
    draw(
        "fig5_errors.png",
        "Tracking errors |xi - xi_d| on a log scale",
        &|p| figure_errors(o, a, p),
    )?;
    draw(
        "fig6_ee_error.png",
        "End-effector error to the set-point, with the settling band",
        &|p| figure_ee_error(o, a, p),
    )?;
    let torques = Lines {
        array: "tau_q",
        n: 8,
        title: "Joint torques tau_q (commanded by the controller)",
        y_desc: "torque [N.m]",
        label: "joint",
        limit: None,
    };
    draw(
        "fig7_joint_torques.png",
        "Joint torques commanded by the controller",
        &|p| figure_lines(o, p, &torques),
    )?;
    Ok(written)
}
