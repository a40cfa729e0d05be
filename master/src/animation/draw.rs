//! One frame of the animation, drawn with plotters into an RGB buffer: per
//! view the end effector's path so far, the links as capsules of the link
//! radius (far ones first), the thrust arrows and the set-point; the caption
//! below.

use plotters::prelude::*;

use super::geometry::{FrameGeometry, View};
use crate::plot::FONT;

/// Colours, all of the GIF palette's colour cube (exact in the file).
const BACKGROUND: RGBColor = WHITE;
const PANEL: RGBColor = RGBColor(204, 204, 204);
const LONG_LINK: RGBColor = RGBColor(0, 102, 153);
const JOINT_MODULE: RGBColor = RGBColor(102, 153, 204);
const HEAD: RGBColor = RGBColor(204, 102, 0);
const PATH: RGBColor = RGBColor(153, 0, 204);
const SET_POINT: RGBColor = RGBColor(204, 0, 0);
/// The dot drawn at every joint, on top of the links.
pub const JOINT: RGBColor = RGBColor(0, 0, 51);

/// Length of the arrow of a thruster at its force limit (m).
pub const ARROW_AT_LIMIT: f64 = 0.8;

/// The colour of a force at `fraction` of the limit: green (0), yellow
/// (half), red (at the limit).
pub fn thrust_colour(fraction: f64) -> RGBColor {
    let f = fraction.clamp(0.0, 1.0);
    let step = |x: f64| ((x * 5.0).round() * 51.0) as u8;
    if f < 0.5 {
        RGBColor(step(2.0 * f), 204, 0)
    } else {
        RGBColor(255, step(0.8 * (2.0 - 2.0 * f)), 0)
    }
}

/// The colour of link i (0 = base).
fn link_colour(i: usize) -> RGBColor {
    match i {
        8 => HEAD,
        i if i % 2 == 1 => JOINT_MODULE,
        _ => LONG_LINK,
    }
}

/// What one frame shows besides the robot.
pub struct FrameExtras<'a> {
    /// Thruster forces (N), as applied.
    pub thrust: &'a [f64; 7],
    pub thrust_max: f64,
    /// The set-point's position, if known.
    pub set_point: Option<nalgebra::Point3<f64>>,
    /// The end effector's positions so far.
    pub path: &'a [nalgebra::Point3<f64>],
    pub caption: &'a str,
}

type Area<'b> = DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>;

fn err<E: std::fmt::Debug>(e: E) -> String {
    format!("drawing the animation failed: {e:?}")
}

/// A capsule: the segment a-b swept by a disc of `r` px.
fn capsule(
    area: &Area<'_>,
    a: (i32, i32),
    b: (i32, i32),
    r: f64,
    c: RGBColor,
) -> Result<(), String> {
    let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
    let len = dx.hypot(dy);
    if len > 0.5 {
        let (nx, ny) = (-dy / len * r, dx / len * r);
        let corner = |p: (i32, i32), s: f64| {
            (
                (p.0 as f64 + s * nx).round() as i32,
                (p.1 as f64 + s * ny).round() as i32,
            )
        };
        let quad = vec![
            corner(a, 1.0),
            corner(b, 1.0),
            corner(b, -1.0),
            corner(a, -1.0),
        ];
        area.draw(&Polygon::new(quad, c.filled())).map_err(err)?;
    }
    let rr = r.round().max(1.0) as i32;
    for p in [a, b] {
        area.draw(&Circle::new(p, rr, c.filled())).map_err(err)?;
    }
    Ok(())
}

/// An arrow from a to b, 3 px wide with a head.
fn arrow(area: &Area<'_>, a: (i32, i32), b: (i32, i32), c: RGBColor) -> Result<(), String> {
    let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
    let len = dx.hypot(dy);
    if len < 3.0 {
        return area.draw(&Circle::new(a, 3, c.filled())).map_err(err);
    }
    let (ux, uy) = (dx / len, dy / len);
    let head = len.min(9.0);
    let base = (b.0 as f64 - ux * head, b.1 as f64 - uy * head);
    let at = |x: f64, y: f64| (x.round() as i32, y.round() as i32);
    capsule(area, a, at(base.0, base.1), 1.5, c)?;
    let tri = vec![
        b,
        at(base.0 - uy * 0.6 * head, base.1 + ux * 0.6 * head),
        at(base.0 + uy * 0.6 * head, base.1 - ux * 0.6 * head),
    ];
    area.draw(&Polygon::new(tri, c.filled())).map_err(err)
}

/// The robot, path, arrows and set-point in one view.
fn draw_view(
    area: &Area<'_>,
    view: &View,
    g: &FrameGeometry,
    radius: f64,
    x: &FrameExtras<'_>,
) -> Result<(), String> {
    let (x0, y0, w, h) = view.panel;
    area.draw(&Rectangle::new([(x0, y0), (x0 + w - 1, y0 + h - 1)], PANEL))
        .map_err(err)?;
    area.draw(&Text::new(
        view.kind.title(),
        (x0 + 6, y0 + 3),
        (FONT, 13).into_font(),
    ))
    .map_err(err)?;
    let path: Vec<(i32, i32)> = x.path.iter().map(|p| view.project(p).0).collect();
    area.draw(&PathElement::new(path, PATH.stroke_width(1)))
        .map_err(err)?;
    let mut links: Vec<(f64, usize)> = (0..9)
        .map(|i| {
            (
                0.5 * (view.project(&g.points[i]).1 + view.project(&g.points[i + 1]).1),
                i,
            )
        })
        .collect();
    links.sort_by(|a, b| a.0.total_cmp(&b.0));
    let r = radius * view.scale;
    for &(_, i) in &links {
        let (a, b) = (
            view.project(&g.points[i]).0,
            view.project(&g.points[i + 1]).0,
        );
        capsule(area, a, b, r, link_colour(i))?;
    }
    for p in &g.points[1..9] {
        area.draw(&Circle::new(view.project(p).0, 2, JOINT.filled()))
            .map_err(err)?;
    }
    for (k, (p, d)) in g.thrusters.iter().enumerate() {
        let f = x.thrust[k] / x.thrust_max;
        if f.abs() < 0.01 || !f.is_finite() {
            continue;
        }
        let tip = p + d * (f.clamp(-1.0, 1.0) * ARROW_AT_LIMIT);
        arrow(
            area,
            view.project(p).0,
            view.project(&tip).0,
            thrust_colour(f.abs()),
        )?;
    }
    if let Some(sp) = &x.set_point {
        let c = view.project(sp).0;
        area.draw(&Circle::new(c, 6, SET_POINT.stroke_width(2)))
            .map_err(err)?;
        let cross =
            |a: (i32, i32), b: (i32, i32)| PathElement::new(vec![a, b], SET_POINT.stroke_width(1));
        area.draw(&cross((c.0 - 9, c.1), (c.0 + 9, c.1)))
            .map_err(err)?;
        area.draw(&cross((c.0, c.1 - 9), (c.0, c.1 + 9)))
            .map_err(err)?;
    }
    Ok(())
}

/// Draws one frame into `rgb` (`size` pixels, RGB).
pub fn draw_frame(
    rgb: &mut [u8],
    size: (u32, u32),
    views: &[View],
    g: &FrameGeometry,
    radius: f64,
    extras: &FrameExtras<'_>,
) -> Result<(), String> {
    let area = BitMapBackend::with_buffer(rgb, size).into_drawing_area();
    area.fill(&BACKGROUND).map_err(err)?;
    for v in views {
        draw_view(&area, v, g, radius, extras)?;
    }
    let y = views
        .iter()
        .map(|v| v.panel.1 + v.panel.3)
        .max()
        .unwrap_or(0);
    area.draw(&Text::new(
        extras.caption,
        (8, y + 6),
        (FONT, 15).into_font(),
    ))
    .map_err(err)?;
    let legend = format!(
        "thrust arrows: length and colour |F| / {:.0} N (green 0, yellow half, red at the limit); + set-point; purple: end-effector path",
        extras.thrust_max
    );
    area.draw(&Text::new(legend, (8, y + 26), (FONT, 12).into_font()))
        .map_err(err)?;
    area.present().map_err(err)
}
