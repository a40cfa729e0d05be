//! Smooth thrust: over the last 5 s of the default scenario (the system
//! files' scenario: bent start, end-effector set-point 0.27 m and 0.12 rad
//! away, 20 s at 1 ms), with the settings the system files give the
//! controller (measured forces, output delay detected), every thruster force
//! must be steady in both master orderings: peak-to-peak at most 0.5 N and
//! total variation (sum of |F_k+1 - F_k| over the window, per second) at most
//! 20 N/s. The closed loop is the controller against the dynamics crate's
//! plant integrator, exchanged every 1 ms, as in `closed_loop.rs`.

use aiauv_controller_model::controller::{Controller, ControllerSettings, MeasuredForces};
use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::Vec14;
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::Vector3;

mod common;

use common::{default_scenario, system_settings, xi_of};

const H: f64 = 1e-3;
const T_END: f64 = 20.0;
const WINDOW: f64 = 5.0;

/// One run, every step recorded.
struct Trace {
    /// Thrust applied to the plant over each step.
    thrust: Vec<[f64; 7]>,
    /// Largest |xi - xi_d| per element over the window.
    max_err_window: Vec14,
    /// Per step: the controller's internal signals after its step (only
    /// when asked for).
    signals: Vec<Signals>,
}

#[derive(Clone, Copy)]
struct Signals {
    x3_hat: Vec14,
    sigma: Vec14,
    u_sta: Vec14,
    v: Vec14,
    tau_thr: [f64; 7],
}

/// The default scenario's closed loop; `jacobi`: the plant gets the
/// controller's previous output (a Jacobi master), else the one just
/// computed (Gauss-Seidel, controller first).
fn run(settings: ControllerSettings, jacobi: bool, record: bool) -> Trace {
    let (xi0, sp) = default_scenario();
    let robot = Robot::new(&Params::default()).unwrap();
    let mut ctl = Controller::new(settings).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(&xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = Vector3::zeros();
    let mut inputs = PlantInputs::zero();
    let n = (T_END / H).round() as usize;
    let n_window = ((T_END - WINDOW) / H).round() as usize;
    let mut trace = Trace {
        thrust: Vec::with_capacity(n),
        max_err_window: Vec14::zeros(),
        signals: Vec::new(),
    };
    for k in 0..n {
        let xi = xi_of(&s, &mut euler);
        if k >= n_window {
            let st = ctl.state().expect("started");
            trace.max_err_window = trace.max_err_window.sup(&(xi - st.reference.xi_d).abs());
        }
        let previous = *ctl.output();
        let measured = MeasuredForces {
            thrust: plant::applied_thrust(&robot, &s, &inputs),
            tau_q: inputs.tau_q,
        };
        let out = *ctl
            .step_with(&xi, &sp, Some(&measured), H)
            .unwrap_or_else(|e| panic!("step {k}: {e}"));
        if record {
            let st = ctl.state().unwrap();
            trace.signals.push(Signals {
                x3_hat: st.observer.x3_hat,
                sigma: out.sigma,
                u_sta: st.u_sta_sent,
                v: st.sta.v,
                tau_thr: out.tau_thr.into(),
            });
        }
        let applied = if jacobi { previous } else { out };
        inputs.tau_thr = applied.tau_thr;
        inputs.tau_q = applied.tau_q;
        trace.thrust.push(applied.tau_thr.into());
        plant::advance(&robot, &mut s, &inputs, H, H).unwrap_or_else(|e| panic!("plant: {e:?}"));
    }
    trace
}

/// (peak-to-peak, total variation per second) of `x` over its samples.
fn pp_tv(x: impl Iterator<Item = f64> + Clone, seconds: f64) -> (f64, f64) {
    let (lo, hi) = x
        .clone()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    let mut tv = 0.0;
    let mut prev = None;
    for v in x {
        if let Some(p) = prev {
            tv += f64::abs(v - p);
        }
        prev = Some(v);
    }
    (hi - lo, tv / seconds)
}

/// (p-p, TV per second) of each thruster over the window.
fn thruster_steadiness(t: &Trace) -> [(f64, f64); 7] {
    let n0 = t.thrust.len() - (WINDOW / H).round() as usize;
    std::array::from_fn(|i| pp_tv(t.thrust[n0..].iter().map(|f| f[i]), WINDOW))
}

/// The required steadiness at rest: every thruster within 0.5 N peak to
/// peak and 20 N/s total variation (a real thruster follows that).
const PP_MAX: f64 = 0.5;
const TV_MAX: f64 = 20.0;
/// Bounds of the_loop_signals_are_steady_after_settling [unit per second]:
/// 10x the measured worst channel of either ordering (x3_hat 7.68e-5 in
/// both, the slow drift of the disturbance estimate; sigma 1.88e-10 and
/// u_sta, v 1.88e-7 in Jacobi, 1.35e-10 and 1.35e-7 in Gauss-Seidel).
const BOUND_X3: f64 = 7.7e-4;
const BOUND_SIGMA: f64 = 1.9e-9;
const BOUND_U: f64 = 1.9e-6;

#[test]
fn thrusters_are_steady_after_settling_in_both_orderings() {
    let mut failures = Vec::new();
    for (name, jacobi) in [("Gauss-Seidel", false), ("Jacobi", true)] {
        let t = run(system_settings(), jacobi, false);
        let st = thruster_steadiness(&t);
        for (i, &(pp, tv)) in st.iter().enumerate() {
            eprintln!(
                "{name}: thruster {}: p-p {pp:.4} N, TV {tv:.3} N/s over the last {WINDOW} s",
                i + 1
            );
            if !(pp <= PP_MAX && tv <= TV_MAX) {
                failures.push(format!(
                    "{name} thruster {}: p-p {pp:.3} N, TV {tv:.1} N/s",
                    i + 1
                ));
            }
        }
        eprintln!(
            "{name}: max |xi - xi_d| over the window: {:.3e}",
            t.max_err_window.transpose()
        );
    }
    assert!(
        failures.is_empty(),
        "not steady (bounds p-p {PP_MAX} N, TV {TV_MAX} N/s): {failures:#?}"
    );
}

/// Amplitude and frequency of the largest spectral line (above 2 Hz) of `x`
/// sampled at 1/H, mean removed: a plain DFT at 1/WINDOW resolution.
fn dominant_line(x: &[f64]) -> (f64, f64) {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut best = (0.0, 0.0);
    for m in (2.0 * WINDOW) as usize..n / 2 {
        let w = 2.0 * std::f64::consts::PI * m as f64 / n as f64;
        let (mut re, mut im) = (0.0, 0.0);
        for (k, &v) in x.iter().enumerate() {
            let (s, c) = (w * k as f64).sin_cos();
            re += (v - mean) * c;
            im += (v - mean) * s;
        }
        let a = 2.0 * (re * re + im * im).sqrt() / n as f64;
        if a > best.0 {
            best = (a, m as f64 / (n as f64 * H));
        }
    }
    best
}

/// The loop's inner signals are steady too, in both orderings: the largest
/// total variation per second over the last 5 s, over the 14 channels, of
/// x3_hat, sigma, u_sta and v. The chattering loop had x3_hat at 4.5 /s and
/// u_sta switching every step (v's total variation was beta per second: 5.0
/// on the joints); the bounds are 10x the values measured with the exact
/// hold prediction (printed by the test).
#[test]
fn the_loop_signals_are_steady_after_settling() {
    type Get = fn(&Signals) -> Vec14;
    let sig: [(&str, Get, f64); 4] = [
        ("x3_hat", |s| s.x3_hat, BOUND_X3),
        ("sigma", |s| s.sigma, BOUND_SIGMA),
        ("u_sta", |s| s.u_sta, BOUND_U),
        ("v", |s| s.v, BOUND_U),
    ];
    let mut failures = Vec::new();
    for (name, jacobi) in [("Gauss-Seidel", false), ("Jacobi", true)] {
        let t = run(system_settings(), jacobi, true);
        let n0 = t.signals.len() - (WINDOW / H).round() as usize;
        let w = &t.signals[n0..];
        for (label, get, bound) in sig {
            let worst = (0..14)
                .map(|c| pp_tv(w.iter().map(|s| get(s)[c]), WINDOW).1)
                .fold(0.0, f64::max);
            eprintln!("{name}: {label}: largest TV {worst:.3e} /s (bound {bound:e})");
            if worst.is_nan() || worst > bound {
                failures.push(format!("{name} {label}: TV {worst:e} /s > {bound:e}"));
            }
        }
        let (a, f) = dominant_line(&w.iter().map(|s| s.tau_thr[4]).collect::<Vec<_>>());
        eprintln!("{name}: thruster 5's largest spectral line {a:.2e} N at {f:.0} Hz");
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
