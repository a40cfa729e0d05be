//! What a frame shows, in NED: the plant's links and thrusters placed by the
//! dynamics crate's forward kinematics ([`Robot::link_poses`], the FMUs'
//! own), and the fixed views that project them onto the picture.

use std::collections::HashMap;

use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::{Config, Joints, N_LINKS, N_THRUSTERS, Params, Robot};
use aiauv_plant_model::variables::SCALAR_PARAMS;
use aiauv_system::ParamValue;
use nalgebra::{Point3, Vector3};

/// The plant's parameters as this run set them: the dynamics crate's
/// defaults (the plant FMU's start values) with the run's start values of
/// the scalar parameters and of `link_length[i]` over them.
pub fn plant_params(start_values: &HashMap<String, Vec<(String, ParamValue)>>) -> Params {
    let mut p = Params::default();
    let Some(values) = start_values.get(aiauv_system::PLANT) else {
        return p;
    };
    for (name, value) in values {
        let ParamValue::Real(x) = *value else {
            continue;
        };
        if let Some((_, _, _, field)) = SCALAR_PARAMS.iter().find(|s| s.0 == name) {
            *field(&mut p) = x;
        } else if let Some(i) = name
            .strip_prefix("link_length[")
            .and_then(|r| r.strip_suffix(']'))
            .and_then(|i| i.parse::<usize>().ok())
            .filter(|i| (1..=N_LINKS).contains(i))
        {
            p.link_length[i - 1] = x;
        }
    }
    p
}

/// The configuration of `xi` = [eta1; eta2; q] as the plant integrates it
/// (the orientation from the Euler angles of eq. 5).
pub fn config_from_xi(xi: &[f64; 14]) -> Config {
    Config {
        eta1: Vector3::new(xi[0], xi[1], xi[2]),
        orientation: quaternion_from_euler(&Vector3::new(xi[3], xi[4], xi[5])),
        q: Joints::from_column_slice(&xi[6..14]),
    }
}

/// The robot of one frame in NED.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameGeometry {
    /// The ten ends of the nine links: the tail of link 1, joints 1 to 8,
    /// the end effector (the tip of link 9).
    pub points: [Point3<f64>; N_LINKS + 1],
    /// Each thruster's point of application and unit direction.
    pub thrusters: [(Point3<f64>, Vector3<f64>); N_THRUSTERS],
}

impl FrameGeometry {
    /// The end effector.
    pub fn end_effector(&self) -> Point3<f64> {
        self.points[N_LINKS]
    }
}

/// The links and thrusters of the configuration `xi`, placed by
/// [`Robot::link_poses`]: link i spans its frame's x axis from its tail to
/// tail + L_i.
pub fn frame_geometry(robot: &Robot, xi: &[f64; 14]) -> FrameGeometry {
    let poses = robot.link_poses(&config_from_xi(xi));
    let links = robot.links();
    let mut points = [Point3::origin(); N_LINKS + 1];
    points[0] = poses[0] * Point3::new(links[0].tail, 0.0, 0.0);
    for i in 0..N_LINKS {
        points[i + 1] = poses[i] * Point3::new(links[i].tail + links[i].length, 0.0, 0.0);
    }
    let thrusters = std::array::from_fn(|k| {
        let t = &robot.thrusters()[k];
        let pose = &poses[t.link];
        (pose * Point3::from(t.position), pose * t.direction)
    });
    FrameGeometry { points, thrusters }
}

/// The three fixed views.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewKind {
    /// Orthographic 3D view from the south-east, 30 degrees above the horizontal.
    Oblique,
    /// From above: north to the right, east down (the robot's length
    /// along the panel's width).
    Top,
    /// From the east (starboard of a north-heading robot): north to the
    /// right, up (-z) up.
    Side,
}

impl ViewKind {
    pub const ALL: [ViewKind; 3] = [ViewKind::Oblique, ViewKind::Top, ViewKind::Side];

    pub fn title(self) -> &'static str {
        match self {
            ViewKind::Oblique => "3D (from south-east, 30 deg above)",
            ViewKind::Top => "top (north right, east down)",
            ViewKind::Side => "side (from east: north right, up up)",
        }
    }

    /// (right, up, towards the viewer) of a NED point in this view.
    pub fn coordinates(self, p: &Point3<f64>) -> (f64, f64, f64) {
        match self {
            ViewKind::Top => (p.x, -p.y, -p.z),
            ViewKind::Side => (p.x, -p.z, p.y),
            ViewKind::Oblique => {
                // The camera's direction d (target to camera) and its right
                // r = (-d) x up and up' = r x (-d), with up = -z (NED).
                let (az, el) = (135f64.to_radians(), 30f64.to_radians());
                let d = Vector3::new(el.cos() * az.cos(), el.cos() * az.sin(), -el.sin());
                let up = Vector3::new(0.0, 0.0, -1.0);
                let r = (-d).cross(&up).normalize();
                let u = r.cross(&-d);
                let v = p.coords;
                (v.dot(&r), v.dot(&u), v.dot(&d))
            }
        }
    }
}

/// A view placed in the picture: a panel and a fixed scale and centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    pub kind: ViewKind,
    /// Left, top, width, height of the panel (px).
    pub panel: (i32, i32, i32, i32),
    /// Pixels per metre.
    pub scale: f64,
    /// The view coordinates (right, up) at the panel's centre (m).
    pub centre: (f64, f64),
}

impl View {
    /// The view of `kind` in `panel` that shows every point of `points`
    /// (with `margin` metres around them) at one scale.
    pub fn fit(
        kind: ViewKind,
        panel: (i32, i32, i32, i32),
        points: impl IntoIterator<Item = Point3<f64>>,
        margin: f64,
    ) -> View {
        let (mut lo, mut hi) = (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        );
        for p in points {
            let (u, v, _) = kind.coordinates(&p);
            if u.is_finite() && v.is_finite() {
                lo = (lo.0.min(u), lo.1.min(v));
                hi = (hi.0.max(u), hi.1.max(v));
            }
        }
        if !lo.0.is_finite() {
            (lo, hi) = ((-1.0, -1.0), (1.0, 1.0));
        }
        let span = (
            (hi.0 - lo.0 + 2.0 * margin).max(1e-3),
            (hi.1 - lo.1 + 2.0 * margin).max(1e-3),
        );
        // The title's line at the top of the panel stays clear.
        let scale = (panel.2 as f64 / span.0).min((panel.3 - TITLE_PX) as f64 / span.1);
        View {
            kind,
            panel,
            scale,
            centre: (0.5 * (lo.0 + hi.0), 0.5 * (lo.1 + hi.1)),
        }
    }

    /// The pixel of a NED point and its depth (larger = nearer the viewer).
    pub fn project(&self, p: &Point3<f64>) -> ((i32, i32), f64) {
        let (u, v, depth) = self.kind.coordinates(p);
        let (x0, y0, w, h) = self.panel;
        let cx = x0 as f64 + 0.5 * w as f64;
        let cy = y0 as f64 + TITLE_PX as f64 + 0.5 * (h - TITLE_PX) as f64;
        let x = cx + (u - self.centre.0) * self.scale;
        let y = cy - (v - self.centre.1) * self.scale;
        ((x.round() as i32, y.round() as i32), depth)
    }
}

/// Height of a panel's title line (px).
pub const TITLE_PX: i32 = 18;
