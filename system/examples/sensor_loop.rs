//! Design tool: the sensed loop of the two models (as system/tests/sensed_loop.rs drives it)
//! with a plant sensor preset, controller presets and parameter overrides, printing what the
//! sensor issue judges: settling (5 mm / 5 mrad), the end-effector error over the last 10 s
//! (max and RMS), and each thruster's peak-to-peak and total variation per second at rest.
//!
//! cargo run --release -p aiauv-system --example sensor_loop -- \
//!     [--plant navigation-grade|mems] [--ctrl real-robot,...] [--set name=value]... \
//!     [--pset name=value]... [--jacobi] [--t 60] [--h 0.001]

use aiauv_controller_model::ControllerModel;
use aiauv_controller_model::presets::{ParameterValue, Preset as CPreset};
use aiauv_dynamics::kinematics::quaternion_from_euler;
use aiauv_plant_model::PlantModel;
use aiauv_plant_model::presets::Preset as PPreset;
use aiauv_system::{CONTROLLER, Measurement, PLANT, Scenario, connections};
use fmi2_export::{Log, Model, Severity, Values};
use nalgebra::Vector3;
use std::fmt;

// The in-process loop's pieces the system tests use (variable lookup, links, exchange).
#[path = "../tests/common/mod.rs"]
mod common;
use common::{exchange, info, scalar_links, vr};

struct Quiet(usize);
impl Log for Quiet {
    fn log(&mut self, s: Severity, _c: &'static str, m: fmt::Arguments<'_>) {
        if s != Severity::Info {
            if self.0 < 5 {
                eprintln!("log: {m}");
            }
            self.0 += 1;
        }
    }
}

fn set(c: &str, v: &mut Values, name: &str, value: &str) {
    let var = info(c)
        .variable(name)
        .unwrap_or_else(|| panic!("{c} has no {name}"));
    let r = var.value_reference as usize;
    let value = value.trim();
    if let Ok(x) = value.parse::<i32>()
        && v.integer.len() > r
        && format!("{:?}", var.var_type).contains("Integer")
    {
        v.integer[r] = x;
        return;
    }
    match value {
        "true" => v.boolean[r] = true,
        "false" => v.boolean[r] = false,
        _ => v.real[r] = value.parse().unwrap(),
    }
}

fn apply(c: &str, v: &mut Values, params: &[(&'static str, ParameterValue)]) {
    for (name, p) in params {
        let r = vr(c, name);
        match *p {
            ParameterValue::Real(x) => v.real[r] = x,
            ParameterValue::Integer(x) => v.integer[r] = x,
            ParameterValue::Boolean(x) => v.boolean[r] = x,
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut pv = fmi2_export::instance::start_values(PlantModel::info());
    let mut cv = fmi2_export::instance::start_values(ControllerModel::info());
    let (mut seconds, mut h, mut jacobi) = (60.0f64, 1e-3f64, false);
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        let next = args.get(i + 1).cloned().unwrap_or_default();
        match a {
            "--plant" => apply(
                PLANT,
                &mut pv,
                &PPreset::from_name(&next).unwrap().parameters(),
            ),
            "--ctrl" => {
                for n in next.split(',') {
                    apply(
                        CONTROLLER,
                        &mut cv,
                        &CPreset::from_name(n).unwrap().parameters(),
                    );
                }
            }
            "--set" | "--pset" => {
                let (n, x) = next.split_once('=').unwrap();
                let c = if a == "--set" { CONTROLLER } else { PLANT };
                // name[1..k]=x sets every element.
                if let Some((base, range)) = n.split_once('[')
                    && let Some((lo, hi)) = range.trim_end_matches(']').split_once("..")
                {
                    let (lo, hi): (usize, usize) = (lo.parse().unwrap(), hi.parse().unwrap());
                    for k in lo..=hi {
                        set(
                            c,
                            if c == PLANT { &mut pv } else { &mut cv },
                            &format!("{base}[{k}]"),
                            x,
                        );
                    }
                } else {
                    set(c, if c == PLANT { &mut pv } else { &mut cv }, n, x);
                }
            }
            "--jacobi" => {
                jacobi = true;
                i += 1;
                continue;
            }
            "--t" => seconds = next.parse().unwrap(),
            "--h" => h = next.parse().unwrap(),
            _ => panic!("unknown argument {a}"),
        }
        i += 2;
    }
    let links = scalar_links(connections(Measurement::Sensed).iter());
    let mut plant = PlantModel::new();
    let mut ctrl = ControllerModel::new();
    let mut log = Quiet(0);
    plant.exit_initialization(&mut pv, &mut log).unwrap();
    ctrl.exit_initialization(&mut cv, &mut log).unwrap();
    let (p_sp, e_sp) = Scenario::default().ee_setpoint();
    let q_sp = quaternion_from_euler(&Vector3::from(e_sp));
    let (ee_p, ee_e) = (vr(PLANT, "ee_position[1]"), vr(PLANT, "ee_euler[1]"));
    let thr = vr(CONTROLLER, "tau_thr[1]");
    let thrust_max = cv.real[vr(CONTROLLER, "thrust_max")];
    let steps = (seconds / h).round() as usize;
    let rest_from = seconds - 10.0;
    let (mut t_in, mut inside) = (None::<f64>, false);
    let (mut pmax, mut amax, mut p2, mut a2, mut n) = (0.0f64, 0.0f64, 0.0, 0.0, 0usize);
    let (mut lo, mut hi, mut tv) = ([f64::MAX; 7], [f64::MIN; 7], [0.0f64; 7]);
    let mut prev = [0.0f64; 7];
    let mut sat = 0usize;
    let mut max_err = 0.0f64;
    for k in 0..steps {
        let t = k as f64 * h;
        if jacobi {
            exchange(&links, &mut pv, &mut cv, CONTROLLER);
            exchange(&links, &mut pv, &mut cv, PLANT);
            ctrl.do_step(&mut cv, t, h, &mut log).unwrap();
            plant.do_step(&mut pv, t, h, &mut log).unwrap();
        } else {
            exchange(&links, &mut pv, &mut cv, CONTROLLER);
            ctrl.do_step(&mut cv, t, h, &mut log).unwrap();
            exchange(&links, &mut pv, &mut cv, PLANT);
            plant.do_step(&mut pv, t, h, &mut log).unwrap();
        }
        let te = (k + 1) as f64 * h;
        let p = &pv.real[ee_p..ee_p + 3];
        let e = &pv.real[ee_e..ee_e + 3];
        let dp = (Vector3::from(p_sp) - Vector3::new(p[0], p[1], p[2])).norm();
        let da = q_sp.angle_to(&quaternion_from_euler(&Vector3::new(e[0], e[1], e[2])));
        if !dp.is_finite() {
            println!("non-finite at {te}");
            return;
        }
        max_err = max_err.max(dp);
        let now_in = dp < 5e-3 && da < 5e-3;
        if now_in && !inside {
            t_in = Some(te);
        }
        if !now_in {
            t_in = None;
        }
        inside = now_in;
        let cmd: [f64; 7] = std::array::from_fn(|j| cv.real[thr + j]);
        if cmd.iter().any(|f| f.abs() >= thrust_max) {
            sat += 1;
        }
        if te > rest_from {
            pmax = pmax.max(dp);
            amax = amax.max(da);
            p2 += dp * dp;
            a2 += da * da;
            n += 1;
            for j in 0..7 {
                lo[j] = lo[j].min(cmd[j]);
                hi[j] = hi[j].max(cmd[j]);
                tv[j] += (cmd[j] - prev[j]).abs();
            }
        }
        prev = cmd;
        if k % (steps / 6).max(1) == 0 && std::env::var("TRACE").is_ok() {
            eprintln!("t {te:.2} ee {dp:.3e} m {da:.3e} rad cmd {cmd:.1?}");
        }
    }
    let pp = (0..7).map(|j| hi[j] - lo[j]).fold(0.0, f64::max);
    let tvs = tv.iter().fold(0.0f64, |m, x| m.max(*x)) / 10.0;
    println!(
        "settled5 {} | last10 max {:.2} mm {:.2} mrad rms {:.2} mm {:.2} mrad | thr p-p {:.2} N tv {:.1} N/s | sat {} | max err {:.3} m | warnings {}",
        t_in.map_or("never".into(), |t| format!("{t:.2}s")),
        pmax * 1e3,
        amax * 1e3,
        (p2 / n as f64).sqrt() * 1e3,
        (a2 / n as f64).sqrt() * 1e3,
        pp,
        tvs,
        sat,
        max_err,
        log.0
    );
}
