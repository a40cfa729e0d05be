//! One closed-loop episode of the default scenario against the dynamics
//! crate's plant (RK4 at the communication step), as a master exchanging
//! every `h` seconds would run it, with the figures the criteria
//! name: the end-effector settling time (1 mm / 1 mrad, staying there to the
//! end), the after-settling tracking error per DOF, the largest forces and
//! the at-rest thrust variation.

use aiauv_controller_model::controller::{Controller, ControllerSettings, MeasuredForces};
use aiauv_controller_model::reference::config_from_xi;
use aiauv_controller_model::types::{Thrusts, Vec14};
use aiauv_dynamics::plant::{self, PlantInputs, PlantState};
use aiauv_dynamics::verdict::{VerdictTrack, inside_band};
use aiauv_dynamics::{Params, Robot, State};
use nalgebra::{Isometry3, Vector3};

/// Paper Table 3, after settling (x y z phi theta psi q1..q8).
pub const TABLE3_AFTER: [f64; 14] = {
    let mut a = [0.0; 14];
    let mut i = 0;
    while i < 14 {
        a[i] = aiauv_dynamics::scenario::TABLE3[i].after;
        i += 1;
    }
    a
};

#[derive(Debug)]
pub struct Episode {
    /// First time from which the end-effector stays within 1 mm and 1 mrad
    /// of the set-point to the end, at least 5 s before it (the verdict of
    /// every tier, aiauv_dynamics::verdict; None: never, or the run failed).
    pub t_s: Option<f64>,
    /// Largest after-settling |xi - xi_d| per element.
    pub err_after: Option<Vec14>,
    /// Largest |thrust applied| [N], |thrust commanded| (what the plant
    /// was given) [N] and |joint torque applied| [N.m].
    pub max_thrust: f64,
    pub max_commanded: f64,
    pub max_joint_torque: f64,
    /// Largest |q_i| of the plant [rad].
    pub max_joint_angle: f64,
    /// Steps on which the controller's allocation clipped a thrust or a
    /// joint torque (its demand beyond the limit, counted before the clamp),
    /// and the time of the last one [s].
    pub saturated_steps: usize,
    pub last_saturated: Option<f64>,
    /// Of those, the steps from t_s on (0 when it never settled): the end
    /// effector held with an actuator at its limit.
    pub saturated_after_settling: usize,
    /// Per thruster, over the last 5 s: peak-to-peak [N] and total variation [N/s].
    pub p2p_last5: Thrusts,
    pub tv_last5: Thrusts,
    /// The same for the commanded thrust (chattering of the command).
    pub p2p_commanded_last5: Thrusts,
    pub tv_commanded_last5: Thrusts,
    /// Largest |xi - xi_d| per element over the last 5 s.
    pub err_last5: Vec14,
    /// Largest end-effector position [m] and angle [rad] error after t_s.
    pub ee_after: Option<(f64, f64)>,
    /// The same over the last 5 s, settled or not.
    pub ee_last5: (f64, f64),
    /// The controller's output delay at the end, and the smallest and
    /// largest in use from the third step on (the first two cannot tell).
    pub delay: usize,
    pub delay_range: (usize, usize),
    /// The reference xi_d at the end (to compare laws on the same reference).
    pub xi_d_end: Vec14,
    /// Thrusters the controller found failed by the end (crate health), and
    /// each thruster's effectiveness then.
    pub thrusters_found_failed: Vec<usize>,
    pub effectiveness_end: Thrusts,
    pub failed: Option<String>,
}

impl Episode {
    /// Worst after-settling error over Table 3's, across the 14 DOFs.
    pub fn worst_table3_ratio(&self) -> Option<f64> {
        self.err_after
            .map(|e| aiauv_dynamics::verdict::worst_table3_ratio(&e.into()).1)
    }
}

/// Runs `t_end` seconds at step `h` from `xi0` towards `sp` with the
/// controller `settings` and the plant `params`; `jacobi`: the plant gets
/// the controller's previous output (a Jacobi master), otherwise the one of
/// the same step (Gauss-Seidel, controller first).
pub fn run(
    xi0: &Vec14,
    sp: &Isometry3<f64>,
    settings: ControllerSettings,
    params: &Params,
    h: f64,
    t_end: f64,
    jacobi: bool,
) -> Episode {
    run_with(
        xi0,
        sp,
        settings,
        params,
        h,
        t_end,
        jacobi,
        &Conditions::default(),
    )
}

/// What the plant's world adds: a constant current and white Gaussian
/// noise on the measured xi (the plant FMU's `xi_measured`, std per element,
/// one draw per step from `seed`).
#[derive(Clone, Debug, Default)]
pub struct Conditions {
    pub current: Vector3<f64>,
    pub noise_std: Vec14,
    pub seed: u64,
    /// A thruster that fails: (index 0..7, time [s], factor), as the plant
    /// FMU's `thruster_failure_*`: from that time it applies factor x its
    /// (saturated) command, and its lag state drops to factor x its value.
    pub thruster_failure: Option<(usize, f64, f64)>,
}

/// [`run`] under `conditions`.
#[allow(clippy::too_many_arguments, reason = "one per knob of the episode")]
pub fn run_with(
    xi0: &Vec14,
    sp: &Isometry3<f64>,
    settings: ControllerSettings,
    params: &Params,
    h: f64,
    t_end: f64,
    jacobi: bool,
    conditions: &Conditions,
) -> Episode {
    let current = &conditions.current;
    let mut rng = aiauv_dynamics::rng::SplitMix64::new(conditions.seed);
    let robot = Robot::new(params).unwrap();
    let mut ctl = Controller::new(settings).unwrap();
    let mut s = PlantState {
        rigid: State::at_rest(config_from_xi(xi0)),
        thrust: nalgebra::zero(),
    };
    let mut euler = Vector3::zeros();
    let mut inputs = PlantInputs::zero();
    inputs.current_ned = *current;
    let n = (t_end / h).round() as usize;
    let n5 = n.saturating_sub((5.0 / h).round() as usize);
    let mut rows: Vec<Row> = Vec::with_capacity(n);
    let mut ep = Episode {
        t_s: None,
        err_after: None,
        max_thrust: 0.0,
        max_commanded: 0.0,
        max_joint_torque: 0.0,
        max_joint_angle: 0.0,
        saturated_steps: 0,
        last_saturated: None,
        saturated_after_settling: 0,
        p2p_last5: Thrusts::zeros(),
        tv_last5: Thrusts::zeros(),
        p2p_commanded_last5: Thrusts::zeros(),
        tv_commanded_last5: Thrusts::zeros(),
        err_last5: Vec14::zeros(),
        ee_after: None,
        ee_last5: (0.0, 0.0),
        delay: 0,
        delay_range: (usize::MAX, 0),
        xi_d_end: Vec14::zeros(),
        thrusters_found_failed: Vec::new(),
        effectiveness_end: Thrusts::repeat(1.0),
        failed: None,
    };
    let (mut applied_window, mut commanded_window) = (Window::default(), Window::default());
    // The verdict of every tier (aiauv_dynamics::verdict), step by step:
    // settled from the last entry into the band, held for at least the 5 s
    // dwell; the steps the allocation clipped.
    let mut track = VerdictTrack::default();
    for k in 0..n {
        let xi = super::xi_of(&s, &mut euler);
        let ee = robot.end_effector_pose(&s.rigid.config);
        let dp = (sp.translation.vector - ee.translation.vector).norm();
        let da = (sp.rotation * ee.rotation.inverse()).angle();
        let previous = *ctl.output();
        let measured = MeasuredForces {
            thrust: plant::applied_thrust(&robot, &s, &inputs),
            tau_q: plant::applied_joint_torque(&robot, &inputs),
        };
        ep.max_thrust = ep.max_thrust.max(measured.thrust.amax());
        ep.max_joint_torque = ep.max_joint_torque.max(measured.tau_q.amax());
        ep.max_joint_angle = ep.max_joint_angle.max(s.rigid.config.q.amax());
        if k >= n5 {
            applied_window.push(&measured.thrust);
        }
        let mut sensed = xi;
        if conditions.noise_std != Vec14::zeros() {
            for i in (0..14).step_by(2) {
                let (a, b) = rng.normal_pair();
                sensed[i] += conditions.noise_std[i] * a;
                sensed[i + 1] += conditions.noise_std[i + 1] * b;
            }
        }
        let out = match ctl.step_with(&sensed, sp, Some(&measured), h) {
            Ok(o) => *o,
            Err(e) => {
                ep.failed = Some(format!("controller at step {k}: {e}"));
                break;
            }
        };
        let clipped = out.allocation_status.saturated || out.allocation_status.joint_saturated;
        let inside = inside_band(dp, da);
        track.push(k as f64 * h, inside, clipped);
        let st = ctl.state().expect("started");
        if k >= 2 {
            ep.delay_range = (
                ep.delay_range.0.min(st.delay),
                ep.delay_range.1.max(st.delay),
            );
        }
        let err = (xi - st.reference.xi_d).abs();
        // A large error is a run that does not settle, not a failure; only
        // a non-finite one ends the run.
        if !err.iter().all(|e| e.is_finite()) {
            ep.failed = Some(format!("non-finite |xi - xi_d| at step {k}"));
            break;
        }
        rows.push((k as f64 * h, err, dp, da));
        let applied = if jacobi { previous } else { out };
        ep.max_commanded = ep.max_commanded.max(applied.tau_thr.amax());
        if k >= n5 {
            commanded_window.push(&applied.tau_thr);
        }
        inputs.tau_thr = applied.tau_thr;
        inputs.tau_q = applied.tau_q;
        if let Some((i, t_fail, factor)) = conditions.thruster_failure {
            let t = k as f64 * h;
            if t >= t_fail - 0.5 * h {
                let m = params.thrust_max;
                inputs.tau_thr[i] = factor * inputs.tau_thr[i].clamp(-m, m);
                if t < t_fail + 0.5 * h {
                    s.thrust[i] *= factor;
                }
            }
        }
        if let Err(e) = plant::advance(&robot, &mut s, &inputs, h, h) {
            ep.failed = Some(format!("plant at step {k}: {e:?}"));
            break;
        }
    }
    ep.xi_d_end = ctl.state().map(|st| st.reference.xi_d).unwrap_or_default();
    if let Some(st) = ctl.state() {
        ep.thrusters_found_failed = (0..7).filter(|&k| st.health.failed[k]).collect();
        ep.effectiveness_end = st.health.effectiveness;
    }
    ep.delay = ctl.state().map_or(usize::MAX, |st| st.delay);
    let verdict = track.finish(true);
    ep.saturated_steps = verdict.saturated_steps as usize;
    ep.last_saturated = verdict.last_saturated;
    if ep.failed.is_some() {
        return ep;
    }
    (ep.p2p_last5, ep.tv_last5) = applied_window.p2p_and_tv(5.0);
    (ep.p2p_commanded_last5, ep.tv_commanded_last5) = commanded_window.p2p_and_tv(5.0);
    (ep.err_last5, ep.ee_last5) = largest(&rows[n5.min(rows.len())..]);
    ep.t_s = verdict.t_s;
    ep.saturated_after_settling = verdict.saturated_after_settling as usize;
    if let Some(t_s) = verdict.t_s {
        let k = rows
            .iter()
            .position(|r| r.0 >= t_s)
            .expect("t_s is a row's time");
        let (err, ee) = largest(&rows[k..]);
        (ep.err_after, ep.ee_after) = (Some(err), Some(ee));
    }
    ep
}

/// Per step: time, |xi - xi_d|, end-effector position and angle errors.
type Row = (f64, Vec14, f64, f64);

/// The largest |xi - xi_d| per element and the largest end-effector
/// position and angle errors over `rows`.
fn largest(rows: &[Row]) -> (Vec14, (f64, f64)) {
    rows.iter()
        .fold((Vec14::zeros(), (0.0, 0.0)), |(e, (p, a)), r| {
            (e.sup(&r.1), (r.2.max(p), r.3.max(a)))
        })
}

/// Per-thruster range and total variation of a thrust signal over a window.
struct Window {
    lo: Thrusts,
    hi: Thrusts,
    variation: Thrusts,
    last: Option<Thrusts>,
}

impl Default for Window {
    fn default() -> Self {
        Self {
            lo: Thrusts::repeat(f64::INFINITY),
            hi: Thrusts::repeat(f64::NEG_INFINITY),
            variation: Thrusts::zeros(),
            last: None,
        }
    }
}

impl Window {
    fn push(&mut self, f: &Thrusts) {
        self.lo = self.lo.inf(f);
        self.hi = self.hi.sup(f);
        if let Some(l) = self.last {
            self.variation += (f - l).abs();
        }
        self.last = Some(*f);
    }

    /// Peak-to-peak [N] and total variation per second [N/s] over `seconds`.
    fn p2p_and_tv(&self, seconds: f64) -> (Thrusts, Thrusts) {
        (self.hi - self.lo, self.variation / seconds)
    }
}

/// One single-axis set-point offset of the large set-points: the
/// start's name and xi0, the axis (0..6 = x y z roll pitch yaw) and the
/// offset [m or rad].
pub type Offset = (&'static str, Vec14, usize, f64);

/// The 48 single-axis offsets: from the bent start (the scenario's xi0) and
/// the straight one, each axis alone at +-0.5 and +-1.0 m (x, y, z) and
/// +-0.3 and +-0.5 rad (roll, pitch, yaw).
pub fn single_axis_offsets() -> Vec<Offset> {
    let bent = Vec14::from_row_slice(&aiauv_dynamics::scenario::XI0);
    let mut cases = Vec::new();
    for (start, xi0) in [("bent", bent), ("straight", Vec14::zeros())] {
        for axis in 0..6 {
            let mags = if axis < 3 {
                [0.5, -0.5, 1.0, -1.0]
            } else {
                [0.3, -0.3, 0.5, -0.5]
            };
            for m in mags {
                cases.push((start, xi0, axis, m));
            }
        }
    }
    cases
}

/// `f` of every case, on two threads (each takes half of the cases, in
/// order), the results in the cases' order.
pub fn on_two_threads<C: Sync, R: Send>(cases: &[C], f: impl Fn(&C) -> R + Sync) -> Vec<R> {
    let f = &f;
    std::thread::scope(|sc| {
        let handles: Vec<_> = cases
            .chunks(cases.len().div_ceil(2).max(1))
            .map(|chunk| sc.spawn(move || chunk.iter().map(f).collect::<Vec<_>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    })
}

/// Runs each offset for `t_end` s at 1 ms with `settings` and the default
/// plant, on two threads; each result is named "bent y +1, jacobi false".
pub fn run_offsets(
    cases: &[Offset],
    settings: &ControllerSettings,
    t_end: f64,
    jacobi: bool,
) -> Vec<(String, Episode)> {
    on_two_threads(cases, |&(start, xi0, axis, m)| {
        let (mut dp, mut de) = ([0.0; 3], [0.0; 3]);
        if axis < 3 {
            dp[axis] = m
        } else {
            de[axis - 3] = m
        }
        let sp = super::setpoint_offset(&xi0, dp, de);
        let ep = run(
            &xi0,
            &sp,
            settings.clone(),
            &Params::default(),
            1e-3,
            t_end,
            jacobi,
        );
        let name = ["x", "y", "z", "roll", "pitch", "yaw"][axis];
        (format!("{start} {name} {m:+}, jacobi {jacobi}"), ep)
    })
}
