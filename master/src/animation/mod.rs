//! The report's animation, `animation.gif`: the robot of the recorded `xi`
//! in three fixed views (3D, top, side), the links as capsules of the
//! plant's radius and link lengths, the thrusters' forces as arrows along
//! their axes (length and colour by the force limit), the end-effector
//! set-point and the end effector's path; the time, the end-effector error
//! and whether it has settled in the caption.
//!
//! The frames are the plant's state: [`AnimationRecord`] keeps the rows at
//! the frame times as the run goes (a frame every [`AnimationOptions::speed`]
//! / [`AnimationOptions::fps`] s of simulated time, at most
//! [`AnimationOptions::max_frames`]: memory bounded whatever the run's
//! length), and [`frame_geometry`] places the links with the dynamics
//! crate's forward kinematics, the FMUs' own.

mod draw;
mod encode;
mod geometry;

use std::path::Path;
use std::time::Instant;

use aiauv_dynamics::{Params, Robot};
use nalgebra::Point3;

use crate::analysis::columns_of;
use crate::cosim::{Observer, RunStart};
pub use draw::{ARROW_AT_LIMIT, JOINT, thrust_colour};
pub use encode::{index_of, palette};
pub use geometry::{
    FrameGeometry, TITLE_PX, View, ViewKind, config_from_xi, frame_geometry, plant_params,
};

/// The animation's file name in a run's folder.
pub const ANIMATION_FILE: &str = "animation.gif";

/// Size and pace of the animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimationOptions {
    /// Width of the picture (px); the height is 11/24 of it.
    pub width: u32,
    /// Frames per second of the GIF.
    pub fps: u32,
    /// Simulated seconds per second of animation.
    pub speed: f64,
    /// At most this many frames (a longer run plays faster).
    pub max_frames: usize,
}

impl Default for AnimationOptions {
    /// 960 px wide, 20 frames per second, twice real time (10 s for the
    /// 20 s scenario), at most 400 frames.
    fn default() -> Self {
        AnimationOptions {
            width: 960,
            fps: 20,
            speed: 2.0,
            max_frames: 400,
        }
    }
}

impl AnimationOptions {
    /// The picture's size (px).
    pub fn size(&self) -> (u32, u32) {
        let w = self.width.max(240);
        (w, (w * 11 / 24) & !1)
    }

    /// Simulated time between frames for a run of `span` seconds.
    pub fn frame_interval(&self, span: f64) -> f64 {
        let dt = self.speed / self.fps.max(1) as f64;
        dt.max(span / (self.max_frames.max(2) - 1) as f64)
    }
}

/// One frame's data, a row of the run.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    pub t: f64,
    pub xi: [f64; 14],
    /// Thruster forces as applied (`thrust_applied`, else the commanded `tau_thr`).
    pub thrust: [f64; 7],
    /// The controller's `ee_error`: [p_sp - p_ee; rotation vector] in NED.
    pub ee_error: Option<[f64; 6]>,
}

#[derive(Clone, Debug)]
struct Cols {
    xi: Vec<usize>,
    thrust: Vec<usize>,
    ee_error: Option<Vec<usize>>,
}

/// The rows at the frame times: an [`Observer`] of bounded size.
#[derive(Clone, Debug)]
pub struct AnimationRecord {
    options: AnimationOptions,
    cols: Option<Cols>,
    params: Params,
    start: f64,
    step: f64,
    interval: f64,
    next: u64,
    samples: Vec<Sample>,
}

impl AnimationRecord {
    pub fn new(options: AnimationOptions) -> AnimationRecord {
        AnimationRecord {
            options,
            cols: None,
            params: Params::default(),
            start: 0.0,
            step: 0.0,
            interval: 1.0,
            next: 0,
            samples: Vec::new(),
        }
    }

    /// The frames' rows so far.
    pub fn samples(&self) -> &[Sample] {
        &self.samples
    }

    /// The plant's parameters of the run (its start values over the defaults).
    pub fn params(&self) -> &Params {
        &self.params
    }

    pub fn options(&self) -> &AnimationOptions {
        &self.options
    }
}

impl Observer for AnimationRecord {
    fn start(&mut self, run: &RunStart<'_>) {
        self.params = plant_params(run.start_values);
        self.start = run.start;
        self.step = run.step;
        self.interval = self.options.frame_interval(run.stop - run.start);
        self.samples = Vec::with_capacity(self.options.max_frames.min(4096));
        let c = run.columns;
        self.cols = columns_of(c, "xi", 14).map(|xi| Cols {
            xi,
            thrust: columns_of(c, "thrust_applied", 7)
                .or_else(|| columns_of(c, "tau_thr", 7))
                .unwrap_or_default(),
            ee_error: columns_of(c, "ee_error", 6),
        });
    }

    fn row(&mut self, row: &[f64]) {
        let Some(c) = &self.cols else { return };
        let t = row[0];
        if t + 0.5 * self.step < self.start + self.next as f64 * self.interval
            || self.samples.len() >= self.options.max_frames
        {
            return;
        }
        while self.start + self.next as f64 * self.interval <= t + 0.5 * self.step {
            self.next += 1;
        }
        self.samples.push(Sample {
            t,
            xi: std::array::from_fn(|i| row[c.xi[i]]),
            thrust: std::array::from_fn(|k| c.thrust.get(k).map_or(0.0, |&j| row[j])),
            ee_error: c
                .ee_error
                .as_ref()
                .map(|e| std::array::from_fn(|i| row[e[i]])),
        });
    }
}

/// The written animation.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimationStats {
    pub frames: usize,
    pub size: (u32, u32),
    pub bytes: usize,
    pub seconds: f64,
}

/// The three views of the picture of `size`, fitted to every point of
/// every frame (and the set-points) with room for the link radius and the
/// thrust arrows.
pub fn views(size: (u32, u32), points: &[Point3<f64>], radius: f64) -> [View; 3] {
    let (w, h) = (size.0 as i32, size.1 as i32);
    let hp = h - 46;
    let panels = [
        (0, 0, w / 2, hp),
        (w / 2, 0, w - w / 2, hp / 2),
        (w / 2, hp / 2, w - w / 2, hp - hp / 2),
    ];
    let margin = radius + 0.6 * ARROW_AT_LIMIT;
    std::array::from_fn(|i| View::fit(ViewKind::ALL[i], panels[i], points.iter().copied(), margin))
}

/// The caption of a frame: time, end-effector error, settled or not
/// (`t_s` the run's settling time).
pub fn caption(s: &Sample, t_s: Option<f64>) -> String {
    let err = s
        .ee_error
        .map_or("end-effector error unknown".to_string(), |e| {
            let p = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt();
            let a = (e[3] * e[3] + e[4] * e[4] + e[5] * e[5]).sqrt();
            format!("end-effector error {:.1} mm, {:.1} mrad", 1e3 * p, 1e3 * a)
        });
    let settled = match t_s {
        Some(ts) if s.t >= ts => format!("settled (t_s = {ts:.2} s)"),
        Some(ts) => format!("not settled yet (t_s = {ts:.2} s)"),
        None => "not settled".to_string(),
    };
    format!("t = {:6.2} s    {err}    {settled}", s.t)
}

/// What the animation draws, every frame's geometry at once (a few
/// hundred frames of a few dozen points).
#[derive(Clone, Debug)]
pub struct Scene {
    pub frames: Vec<FrameGeometry>,
    /// The end-effector set-point of each frame, where known.
    pub set_points: Vec<Option<Point3<f64>>>,
    /// The fixed views, fitted to every frame.
    pub views: [View; 3],
    pub size: (u32, u32),
    pub radius: f64,
    pub thrust_max: f64,
}

impl Scene {
    /// The scene of the recorded frames.
    pub fn new(record: &AnimationRecord) -> Result<Scene, String> {
        let p = record.params();
        let robot = Robot::new(p).map_err(|e| format!("the plant's parameters: {e}"))?;
        let frames: Vec<FrameGeometry> = record
            .samples()
            .iter()
            .map(|s| frame_geometry(&robot, &s.xi))
            .collect();
        let set_points: Vec<Option<Point3<f64>>> = record
            .samples()
            .iter()
            .zip(&frames)
            .map(|(s, g)| {
                s.ee_error
                    .map(|e| g.end_effector() + nalgebra::Vector3::new(e[0], e[1], e[2]))
            })
            .collect();
        let all: Vec<Point3<f64>> = frames
            .iter()
            .flat_map(|g| g.points)
            .chain(set_points.iter().flatten().copied())
            .collect();
        let size = record.options().size();
        Ok(Scene {
            views: views(size, &all, p.radius),
            frames,
            set_points,
            size,
            radius: p.radius,
            thrust_max: p.thrust_max,
        })
    }
}

/// Renders the recorded frames as a GIF into `out`.
pub fn render<W: std::io::Write>(
    record: &AnimationRecord,
    t_s: Option<f64>,
    out: W,
) -> Result<(W, AnimationStats), String> {
    let t0 = Instant::now();
    crate::plot::ensure_font()?;
    let samples = record.samples();
    if samples.is_empty() {
        return Err("no frames were recorded".into());
    }
    let scene = Scene::new(record)?;
    let path: Vec<Point3<f64>> = scene
        .frames
        .iter()
        .map(FrameGeometry::end_effector)
        .collect();
    let size = scene.size;
    let delay = (100 / record.options().fps.max(1)) as u16;
    let mut gif = encode::GifWriter::new(out, size, delay)?;
    let mut rgb = vec![0u8; 3 * size.0 as usize * size.1 as usize];
    for (k, (s, g)) in samples.iter().zip(&scene.frames).enumerate() {
        let text = caption(s, t_s);
        let extras = draw::FrameExtras {
            thrust: &s.thrust,
            thrust_max: scene.thrust_max,
            set_point: scene.set_points[k],
            path: &path[..=k],
            caption: &text,
        };
        draw::draw_frame(&mut rgb, size, &scene.views, g, scene.radius, &extras)?;
        gif.frame(&rgb)?;
    }
    let out = gif.finish()?;
    let stats = AnimationStats {
        frames: samples.len(),
        size,
        bytes: 0,
        seconds: t0.elapsed().as_secs_f64(),
    };
    Ok((out, stats))
}

/// Renders the recorded frames into the file `path`.
pub fn write_animation(
    record: &AnimationRecord,
    t_s: Option<f64>,
    path: &Path,
) -> Result<AnimationStats, String> {
    let (bytes, mut stats) = render(record, t_s, Vec::new())?;
    std::fs::write(path, &bytes).map_err(|e| format!("writing {}: {e}", path.display()))?;
    stats.bytes = bytes.len();
    Ok(stats)
}
