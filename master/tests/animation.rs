//! The animation's frames are the plant's state: the joints drawn in a frame
//! are where aiauv-dynamics' forward kinematics (its public API, called here
//! independently of the animation's code) puts them at that frame's time, in
//! each of the three views; and the GIF decodes to the frames recorded, at
//! the picture's size.

mod motion;

use std::collections::HashMap;

use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::{Config, Joints, Params, Robot};
use aiauv_master::animation::{
    AnimationOptions, AnimationRecord, JOINT, Scene, frame_geometry, render,
};
use aiauv_master::cosim::{Observer, RunStart};
use motion::xi;
use nalgebra::{Point3, Translation3, Vector3};

fn columns() -> Vec<String> {
    let mut c = vec!["time".to_string()];
    c.extend((1..=14).map(|i| format!("xi[{i}]")));
    c.extend((1..=7).map(|i| format!("thrust_applied[{i}]")));
    c.extend((1..=6).map(|i| format!("ee_error[{i}]")));
    c
}

/// The animation's record of a 1 s run at 1 ms (no thrust: no arrows over
/// the joints; set-point 0.3 m north of the end effector).
fn record(options: AnimationOptions) -> AnimationRecord {
    let columns = columns();
    let start_values = HashMap::new();
    let mut r = AnimationRecord::new(options);
    r.start(&RunStart {
        columns: &columns,
        start_values: &start_values,
        changes: &[],
        start: 0.0,
        stop: 1.0,
        step: 1e-3,
    });
    for k in 0..=1000 {
        let t = k as f64 * 1e-3;
        let mut row = vec![t];
        row.extend(xi(t));
        row.extend([0.0; 7]);
        row.extend([0.3, 0.0, 0.0, 0.0, 0.0, 0.0]);
        r.row(&row);
    }
    r
}

/// The ten link ends by the dynamics crate's public kinematics: the tail
/// of link 1, the joints (the frames' origins of links 2..9), the end effector.
fn dynamics_points(robot: &Robot, xi: &[f64; 14]) -> Vec<Point3<f64>> {
    let c = Config {
        eta1: Vector3::new(xi[0], xi[1], xi[2]),
        orientation: quaternion_from_euler(&Vector3::new(xi[3], xi[4], xi[5])),
        q: Joints::from_column_slice(&xi[6..]),
    };
    let poses = robot.link_poses(&c);
    let tail = poses[0] * Translation3::new(-0.5 * robot.links()[0].length, 0.0, 0.0);
    let mut p = vec![Point3::from(tail.translation.vector)];
    p.extend(
        poses[1..]
            .iter()
            .map(|q| Point3::from(q.translation.vector)),
    );
    p.push(Point3::from(robot.end_effector_pose(&c).translation.vector));
    p
}

/// Every frame of a GIF composited into RGBA canvases.
fn decode(bytes: &[u8]) -> (u16, u16, Vec<Vec<u8>>) {
    let mut o = gif::DecodeOptions::new();
    o.set_color_output(gif::ColorOutput::RGBA);
    let mut d = o.read_info(bytes).unwrap();
    let (w, h) = (d.width(), d.height());
    let mut canvas = vec![0u8; 4 * w as usize * h as usize];
    let mut frames = Vec::new();
    while let Some(f) = d.read_next_frame().unwrap() {
        for y in 0..f.height as usize {
            for x in 0..f.width as usize {
                let s = 4 * (y * f.width as usize + x);
                if f.buffer[s + 3] != 0 {
                    let c = 4 * ((f.top as usize + y) * w as usize + f.left as usize + x);
                    canvas[c..c + 4].copy_from_slice(&f.buffer[s..s + 4]);
                }
            }
        }
        frames.push(canvas.clone());
    }
    (w, h, frames)
}

#[test]
fn the_drawn_joints_are_the_dynamics_kinematics_of_the_recorded_xi() {
    let options = AnimationOptions {
        width: 480,
        ..AnimationOptions::default()
    };
    let r = record(options);
    // A frame every 0.1 s of the 1 s run: t = 0, 0.1, ..., 1.
    assert_eq!(r.samples().len(), 11);
    let robot = Robot::new(&Params::default()).unwrap();
    let scene = Scene::new(&r).unwrap();
    let (bytes, stats) = render(&r, Some(0.5), Vec::new()).unwrap();
    let (w, h, frames) = decode(&bytes);
    assert_eq!((w as u32, h as u32), options.size());
    assert_eq!((stats.frames, frames.len()), (11, 11));
    for k in [0, 4, 10] {
        let s = &r.samples()[k];
        assert!(
            (s.t - 0.1 * k as f64).abs() < 1e-9,
            "frame {k} at t = {}",
            s.t
        );
        let want = dynamics_points(&robot, &xi(s.t));
        let got = frame_geometry(&robot, &s.xi).points;
        for (a, b) in want.iter().zip(&got) {
            assert!((a - b).norm() < 1e-12, "frame {k}: {a} against {b}");
        }
        for view in &scene.views {
            for p in &want[1..9] {
                let ((x, y), _) = view.project(p);
                let i = 4 * (y as usize * w as usize + x as usize);
                assert_eq!(
                    &frames[k][i..i + 3],
                    &[JOINT.0, JOINT.1, JOINT.2],
                    "frame {k}, {:?} view: a joint drawn at ({x}, {y})",
                    view.kind
                );
            }
        }
    }
}
