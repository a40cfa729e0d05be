//! viewer.html holds the plant's state: the link ends, thrusters and ghost
//! embedded for a frame are where aiauv-dynamics' forward kinematics (its
//! public API, called here, not the viewer's code) puts them at that frame's
//! time, for the plant geometry of the run's settings.txt; the current is the
//! settings'; the plots keep every row; and a long run keeps at most
//! MAX_FRAMES frames. (The page in a browser: tests/python/test_viewer.py.)

mod motion;

use std::fmt::Write as _;
use std::path::Path;

use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_dynamics::{Config, Joints, Params, Robot};
use aiauv_master::viewer::{MAX_FRAMES, SETTINGS_FILE, VIEWER_FILE, view};
use motion::xi;
use nalgebra::{Point3, Vector3};
use serde_json::Value;

/// The reference: another shape.
fn xi_d(t: f64) -> [f64; 14] {
    let mut x = xi(t + 0.5);
    x[2] += 0.2;
    x
}

/// A run's CSV as `scenario` writes it (other columns between), `rows`
/// rows `step` apart.
fn write_csv(path: &Path, rows: usize, step: f64) {
    let mut s = String::from("time");
    for (name, n) in [
        ("tau_thr", 7),
        ("xi_d", 14),
        ("ee_error", 6),
        ("xi", 14),
        ("thrust_applied", 7),
    ] {
        for i in 1..=n {
            let _ = write!(s, ",{name}[{i}]");
        }
    }
    s.push('\n');
    for k in 0..rows {
        let t = k as f64 * step;
        let mut row = vec![t];
        row.extend((0..7).map(|j| 40.0 * (t + j as f64).sin()));
        row.extend(xi_d(t));
        row.extend([0.3, 0.0, 0.0, 0.0, 0.0, 0.0]);
        row.extend(xi(t));
        row.extend((0..7).map(|j| 60.0 * (t + j as f64).sin()));
        let text: Vec<String> = row.iter().map(|x| format!("{x:?}")).collect();
        s.push_str(&text.join(","));
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

/// The page's embedded data.
fn data(page: &str) -> Value {
    let open = "<script id=\"data\" type=\"application/json\">";
    let a = page.find(open).expect("the data element") + open.len();
    let b = a + page[a..].find("</script>").unwrap();
    serde_json::from_str(&page[a..b]).unwrap()
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn unbase64(s: &str) -> Vec<u8> {
    let value = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut out = Vec::new();
    for chunk in s.as_bytes().chunks(4) {
        let n = chunk
            .iter()
            .enumerate()
            .filter(|(_, c)| **c != b'=')
            .fold(0u32, |n, (i, &c)| n | (value(c) as u32) << (18 - 6 * i));
        let kept = chunk.iter().filter(|c| **c != b'=').count() - 1;
        out.extend(n.to_be_bytes()[1..1 + kept].iter());
    }
    out
}

fn config(x: &[f64; 14]) -> Config {
    Config {
        eta1: Vector3::new(x[0], x[1], x[2]),
        orientation: quaternion_from_euler(&Vector3::new(x[3], x[4], x[5])),
        q: Joints::from_column_slice(&x[6..]),
    }
}

/// Joints 1..8 and the end effector by the dynamics crate: the origins of
/// link frames 2..9 and the end-effector pose.
fn joints_and_end_effector(robot: &Robot, x: &[f64; 14]) -> Vec<Point3<f64>> {
    let c = config(x);
    let mut p: Vec<Point3<f64>> = robot.link_poses(&c)[1..]
        .iter()
        .map(|q| Point3::from(q.translation.vector))
        .collect();
    p.push(Point3::from(robot.end_effector_pose(&c).translation.vector));
    p
}

fn close(a: &[f64], b: &Point3<f64>, tol: f64, what: &str) {
    let d = (Point3::new(a[0], a[1], a[2]) - b).norm();
    assert!(
        d < tol,
        "{what}: drawn {a:?}, dynamics {b} ({d:.2e} m apart)"
    );
}

#[test]
fn the_embedded_robot_is_the_dynamics_kinematics_of_the_run() {
    let dir = std::env::temp_dir().join(format!("aiauv-viewer-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // 2 s at 10 ms; a longer link 3 and a current changed at t = 1 s.
    write_csv(&dir.join("timeseries.csv"), 201, 0.01);
    std::fs::write(
        dir.join(SETTINGS_FILE),
        "# settings\nplant.link_length[3]=0.9\nplant.current_ned[1]=0.25\n1.0:plant.current_ned[3]=-0.1\n",
    )
    .unwrap();
    let (path, stats) = view(&dir, None).unwrap();
    assert_eq!(path, dir.join(VIEWER_FILE));
    let page = std::fs::read_to_string(&path).unwrap();
    assert!(page.contains("content=\"default-src 'none';"));
    assert!(!page.contains("http://") && !page.contains("https://"));
    let d = data(&page);
    let mut params = Params::default();
    params.link_length[2] = 0.9;
    assert_ne!(params.link_length, Params::default().link_length);
    let robot = Robot::new(&params).unwrap();
    assert_eq!(d["radius"].as_f64().unwrap(), params.radius);
    let f = &d["frames"];
    let times = numbers(&f["t"]);
    // Every row is a frame (201 < MAX_FRAMES).
    assert_eq!((times.len(), stats.frames), (201, 201));
    for k in [0, 57, 200] {
        let t = times[k];
        assert!((t - 0.01 * k as f64).abs() < 1e-9, "frame {k} at {t}");
        let links = numbers(&f["links"][k]);
        assert_eq!(links.len(), 30);
        let ghost = numbers(&f["ghost"][k]);
        // 10 um rounding.
        let tol = 1e-5;
        for (i, p) in joints_and_end_effector(&robot, &xi(t)).iter().enumerate() {
            close(
                &links[3 * (i + 1)..],
                p,
                tol,
                &format!("frame {k}, point {}", i + 1),
            );
        }
        for (i, p) in joints_and_end_effector(&robot, &xi_d(t)).iter().enumerate() {
            close(
                &ghost[3 * (i + 1)..],
                p,
                tol,
                &format!("ghost {k}, point {}", i + 1),
            );
        }
        // The tail: a link length behind joint 1 along link 1's axis.
        let poses = robot.link_poses(&config(&xi(t)));
        let l1 = robot.links()[0].length;
        let tail =
            Point3::from(poses[1].translation.vector) - poses[0] * Vector3::new(l1, 0.0, 0.0);
        close(&links, &tail, tol, &format!("frame {k}, tail"));
        let thr = numbers(&f["thrusters"][k]);
        for (j, th) in robot.thrusters().iter().enumerate() {
            let pose = &poses[th.link];
            close(
                &thr[6 * j..],
                &(pose * Point3::from(th.position)),
                tol,
                "thruster",
            );
            let axis = pose * th.direction;
            close(&thr[6 * j + 3..], &Point3::from(axis), tol, "thruster axis");
        }
        let thrust = numbers(&f["thrust"][k]);
        for (j, x) in thrust.iter().enumerate() {
            assert!((x - 60.0 * (t + j as f64).sin()).abs() < 1e-3, "thrust");
        }
        let sp = numbers(&f["set_point"][k]);
        let ee = robot.end_effector_pose(&config(&xi(t))).translation.vector;
        close(
            &sp,
            &Point3::from(ee + Vector3::new(0.3, 0.0, 0.0)),
            tol,
            "set-point",
        );
    }
    // The current of the settings, from its timed change on.
    let current: Vec<Vec<Option<f64>>> = d["current"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e.as_array().unwrap().iter().map(Value::as_f64).collect())
        .collect();
    assert_eq!(
        current,
        vec![
            vec![None, Some(0.25), Some(0.0), Some(0.0)],
            vec![Some(1.0), Some(0.25), Some(0.0), Some(-0.1)]
        ]
    );
    // The plots: every row, xi and xi - xi_d as f32.
    let plot = &d["plot"];
    assert_eq!(plot["rows"].as_u64(), Some(201));
    let t: Vec<f64> = unbase64(plot["t"].as_str().unwrap())
        .chunks(8)
        .map(|b| f64::from_le_bytes(b.try_into().unwrap()))
        .collect();
    let q3: Vec<f32> = unbase64(plot["xi"][8].as_str().unwrap())
        .chunks(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect();
    let e3: Vec<f32> = unbase64(plot["err"][8].as_str().unwrap())
        .chunks(4)
        .map(|b| f32::from_le_bytes(b.try_into().unwrap()))
        .collect();
    assert_eq!((t.len(), q3.len(), e3.len()), (201, 201, 201));
    for k in 0..201 {
        assert_eq!(t[k], k as f64 * 0.01);
        assert_eq!(q3[k], xi(t[k])[8] as f32);
        assert_eq!(e3[k], (xi(t[k])[8] - xi_d(t[k])[8]) as f32);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// 60 s at 1 ms: at most MAX_FRAMES frames spread over the run, every row
/// in the plots, and no settings: the plant's defaults, the current unknown.
#[test]
fn a_long_run_is_decimated_for_display_and_kept_whole_for_the_plots() {
    let dir = std::env::temp_dir().join(format!("aiauv-viewer-long-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("run.csv");
    write_csv(&csv, 60_001, 1e-3);
    let out = dir.join("page.html");
    let (path, stats) = view(&csv, Some(&out)).unwrap();
    assert_eq!(path, out);
    assert_eq!(stats.rows, 60_001);
    assert!(
        (MAX_FRAMES - 2..=MAX_FRAMES).contains(&stats.frames),
        "{}",
        stats.frames
    );
    let d = data(&std::fs::read_to_string(&out).unwrap());
    let times = numbers(&d["frames"]["t"]);
    assert_eq!(times[0], 0.0);
    assert!(*times.last().unwrap() > 59.9, "{:?}", times.last());
    let gaps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let (lo, hi) = gaps
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &g| (a.min(g), b.max(g)));
    assert!(lo > 0.029 && hi < 0.032, "frame gaps {lo} to {hi}");
    assert!(d["current"].is_null());
    assert_eq!(d["radius"].as_f64().unwrap(), Params::default().radius);
    // The page: a few MB (the f32 series), not the 60 MB of the CSV's text.
    assert!(stats.bytes < 12_000_000, "{} bytes", stats.bytes);
    std::fs::remove_dir_all(&dir).unwrap();
}
