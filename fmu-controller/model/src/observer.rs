//! Third-order sliding-mode (Levant) observer, eqs (10)-(12) of the paper.
//!
//! With the change of variables x1 = xi, x2 = J(eta2) zeta of eq (8), the
//! measured configuration x1 is the only input and the observer reconstructs
//! the velocity x2 and the lumped unknown acceleration x3 = F of eq (12):
//!
//! ```text
//! e1 = x1 - x1_hat
//! z1 = k1 |e1|^(2/3) sgn(e1),  z2 = k2 |e1|^(1/3) sgn(e1),  z3 = k3 sgn(e1)   (11)
//! x1_hat_dot = x2_hat + z1
//! x2_hat_dot = x3_hat + z2 + J(eta2) M(q)^-1 tau                            (10, corrected)
//! x3_hat_dot = z3
//! ```
//!
//! **Erratum 3**: the paper prints `M(q)^-1 J(eta2) tau` in (10); differentiating
//! x2 = J zeta with zeta_dot = M^-1 (tau - f) gives `J M^-1 tau`, which is what
//! the argument `known_accel` of [`SlidingModeObserver::step`] must hold.
//!
//! Gains follow Chalanga et al. (2016) as the paper does: k1 = 6 L^(1/3),
//! k2 = 11 L^(1/2), k3 = 6 L, element-wise, with L a bound on |F_dot|.
//!
//! The implementation is element-wise over a fixed-size vector of any length N,
//! so the same code serves the 14-DOF controller and scalar unit tests.

use crate::config::Discretization;
use nalgebra::SVector;

/// Observer gains k1, k2, k3 of eq (11) for every channel, and the
/// half-width of the linear band of the implicit step (0: none, the
/// paper's observer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverGains<const N: usize> {
    pub k1: SVector<f64, N>,
    pub k2: SVector<f64, N>,
    pub k3: SVector<f64, N>,
    /// delta [m or rad]: inside |e1| < delta the injections (11) are
    /// replaced by their secants through e1 = +-delta (see
    /// [`SlidingModeObserver::step_implicit_injections`]).
    pub band: SVector<f64, N>,
    /// delta^(1/3), precomputed.
    pub band_cbrt: SVector<f64, N>,
}

impl<const N: usize> ObserverGains<N> {
    /// The gain family of Chalanga et al. (2016) used by the paper (Section 3.1):
    /// k1 = 6 L^(1/3), k2 = 11 L^(1/2), k3 = 6 L. `l` must be positive.
    pub fn from_l(l: &SVector<f64, N>) -> Self {
        Self {
            k1: l.map(|l| 6.0 * l.cbrt()),
            k2: l.map(|l| 11.0 * l.sqrt()),
            k3: l.map(|l| 6.0 * l),
            band: SVector::zeros(),
            band_cbrt: SVector::zeros(),
        }
    }

    /// [`Self::from_l`] with a linear band of half-width `band` (>= 0) per
    /// channel.
    pub fn with_band(l: &SVector<f64, N>, band: &SVector<f64, N>) -> Self {
        Self {
            band: *band,
            band_cbrt: band.map(f64::cbrt),
            ..Self::from_l(l)
        }
    }

    /// The linear gains of the band, l1 = k1 delta^(-1/3),
    /// l2 = k2 delta^(-2/3), l3 = k3 / delta, of channel `i` (delta > 0):
    /// inside it the observer is the linear one with the characteristic
    /// polynomial s^3 + l1 s^2 + l2 s + l3.
    pub fn band_gains(&self, i: usize) -> (f64, f64, f64) {
        let d = self.band[i];
        let c = self.band_cbrt[i];
        (self.k1[i] / c, self.k2[i] / (c * c), self.k3[i] / d)
    }
}

/// The half-width delta = L / omega_o^3 of the observer's linear band per
/// channel (0 where omega_o is 0): the band in which the homogeneous
/// injections (11), linearised through +-delta, give the characteristic
/// polynomial s^3 + 6 omega_o s^2 + 11 L^(-1/6) omega_o^2 s + 6 omega_o^3
/// ([`ObserverGains::band_gains`]), so omega_o sets the linear observer's
/// bandwidth whatever L is.
pub fn observer_band<const N: usize>(
    l: &SVector<f64, N>,
    omega_o: &SVector<f64, N>,
) -> SVector<f64, N> {
    SVector::from_fn(|i, _| {
        let w = omega_o[i];
        if w > 0.0 { l[i] / (w * w * w) } else { 0.0 }
    })
}

/// The innovation schedule of the linear band (README, "Real sensors"): the
/// one-step prediction error r of each channel, low-passed over `time`, is
/// its innovation's mean m, which noise averages away and a disturbance the
/// observer has not yet learnt does not. The band's bandwidth is scaled by
/// g = min(1 + (m / c)^2, gain_max) (its linear gains l1, l2, l3 by g, g^2,
/// g^3), c = max(threshold, [`SPREAD_MULTIPLE`] RMS(r)): near omega_o at
/// rest, up to gain_max omega_o while the estimate lags, and never raised by
/// a sensor noisier than the threshold's design.
///
/// **The band follows the noise** (`noise_design` > 0): the sensor's noise
/// s is the RMS of the change of r between new samples, estimated in the
/// logarithm ([`Innovation::noise`]), and where it is below the design's
/// the band quickens by q = min((noise_design / s)^(1/2), [`QUIET_MAX`])
/// (the median over each group of channels, [`Self::groups`]): its
/// bandwidth by q and L by up to q (to at most [`QUIET_L`], the paper's), so
/// that its half-width L / omega^3 shrinks by q^2 at least and a noiseless
/// sensor meets the paper's observer, outside any band; the control law
/// quickens its STA with the smallest q ([`Innovation::quickening`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InnovationSchedule<const N: usize> {
    /// m at which g = 2 [m or rad]; 0: that channel's bandwidth is fixed.
    pub threshold: SVector<f64, N>,
    pub gain_max: f64,
    /// Low-pass time of m [s].
    pub time: f64,
    /// The noise s the band is designed for [m or rad]; 0: q = 1.
    pub noise_design: SVector<f64, N>,
    /// The channels measured by one instrument (x y z, the attitude, the
    /// encoders), whose quickenings are their median: the noise is the
    /// sensor's, and a channel whose prediction error a load or a clipped
    /// actuator stirs must not leave its band apart from its neighbours'
    /// (one joint's band alone at 1x among 1000x ones lost a 0.55 m/s current
    /// from 45 deg in a limit cycle).
    pub groups: &'static [std::ops::Range<usize>],
}

/// The schedule's memory of each channel's innovation: its mean m over the
/// schedule's `time`, its spread, the mean of r^2 (the prediction error
/// squared) over [`SPREAD_TIMES`] times as long, and the noise estimate of
/// the band that follows the noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Innovation<const N: usize> {
    pub mean: SVector<f64, N>,
    pub spread: SVector<f64, N>,
    /// r of the last step.
    pub previous: SVector<f64, N>,
    /// The measurement of the last step: a step whose sample is bit for
    /// bit the last one (a held sample) brings no new noise to judge.
    pub sample: SVector<f64, N>,
    /// ln of the mean square of r's change between new samples, low-passed
    /// over [`NOISE_TIME`] in the logarithm (a geometric mean: a few large
    /// changes, a clipped step or a load's transient, move it by little,
    /// and it crosses decades in a few NOISE_TIME), corrected by
    /// [`LN_CHI2_MEAN`] to the RMS of Gaussian noise.
    pub noise: SVector<f64, N>,
    /// The band's quickening q of the step, >= 1.
    pub quickening: SVector<f64, N>,
}

impl<const N: usize> Innovation<N> {
    pub fn zeros() -> Self {
        Self {
            mean: SVector::zeros(),
            spread: SVector::zeros(),
            previous: SVector::zeros(),
            sample: SVector::zeros(),
            noise: SVector::zeros(),
            quickening: SVector::repeat(1.0),
        }
    }
}

/// How much longer than m's time the spread is averaged over (30 s at the
/// real-sensor settings' 0.5 s): the sensor's noise, not a disturbance's
/// transient of a few seconds.
pub const SPREAD_TIMES: f64 = 60.0;
/// The threshold a channel's m must pass is at least this many times the
/// RMS of its prediction error (README, "Real sensors"): where the sensor
/// is noisier than the threshold was designed for, its noise raises the
/// threshold instead of the band. With the MEMS grade the fixed thresholds
/// alone raised the band on noise and lost the robot (2 m off, thrusters at
/// their limit); 1x left 32 steps at the limit, 2x none, 3x slowed a 45 deg
/// current's settling with the navigation grade from 14.5 s to 22.4 s.
pub const SPREAD_MULTIPLE: f64 = 2.0;
/// Low-pass time of the noise estimate [s]: 100 new samples at 1 kHz, 10
/// at 100 Hz; from the design's noise to a noiseless sensor's (1e-12 of it)
/// the quickening reaches [`QUIET_MAX`] in about 1.2 NOISE_TIME.
pub const NOISE_TIME: f64 = 0.1;
/// Largest quickening of the band: its half-width at 1e-6 of the designed
/// one at least (the paper's observer outside it).
pub const QUIET_MAX: f64 = 1000.0;
/// The observer gain L the quickening raises L towards: the paper's.
pub const QUIET_L: f64 = 6.0;
/// The quickening is at most QUIET_LAG / T where the thrusters lag by T
/// more than the controller models ([`Actuators::unmodelled_lag`]): a
/// 20 ms lag keeps the band as designed. At 10 ms steps with a 20 ms lag
/// and a perfect sensor the fully quickened band varied the thrust by
/// 4.5 N peak-to-peak at rest (0.01 N as designed); at 1 ms it held either
/// way (0.10 N quickened, 0.17 N as designed).
pub const QUIET_LAG: f64 = 0.02;

/// What the actuators tell the band that follows the noise about a step.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Actuators {
    /// The allocation clipped the last output: the step's prediction error
    /// carries the actuators' limit, not the sensor's noise.
    pub clipped: bool,
    /// The thrusters' lag the controller does not model [s]
    /// (`ThrusterHealth::unmodelled_lag`), which bounds the quickening by
    /// [`QUIET_LAG`].
    pub unmodelled_lag: f64,
}
/// E[ln x^2] - ln sigma^2 for Gaussian x of RMS sigma: -(Euler's gamma +
/// ln 2).
pub const LN_CHI2_MEAN: f64 = -1.270_362_845_461_478;

impl<const N: usize> InnovationSchedule<N> {
    /// The memory of a start at the measurement `x1`: the noise as designed
    /// (q = 1), so that a noisy sensor never meets a quickened band, and `x1`
    /// the last sample (the first step's prediction error has no change).
    pub fn start(&self, x1: &SVector<f64, N>) -> Innovation<N> {
        Innovation {
            noise: self
                .noise_design
                .map(|d| if d > 0.0 { (d * d).ln() } else { 0.0 }),
            sample: *x1,
            ..Innovation::zeros()
        }
    }

    /// Advances the innovation's mean and spread with the prediction error
    /// `r` over `dt` and returns each channel's bandwidth scale g.
    pub fn scale(&self, inn: &mut Innovation<N>, r: &SVector<f64, N>, dt: f64) -> SVector<f64, N> {
        let a = (dt / self.time).min(1.0);
        let b = (dt / (SPREAD_TIMES * self.time)).min(1.0);
        SVector::from_fn(|i, _| {
            let m = &mut inn.mean[i];
            *m += a * (r[i] - *m);
            let s = &mut inn.spread[i];
            *s += b * (r[i] * r[i] - *s);
            let thr = self.threshold[i];
            if thr > 0.0 {
                let thr = thr.max(SPREAD_MULTIPLE * s.sqrt());
                (1.0 + (*m / thr).powi(2)).min(self.gain_max)
            } else {
                1.0
            }
        })
    }

    /// Advances the noise estimate with the prediction error `r` of the
    /// measurement `x1` over `dt` and sets the quickening q of the band that
    /// follows the noise ([`Innovation::noise`], [`Innovation::quickening`]),
    /// as far as the `actuators` allow.
    pub fn follow_noise(
        &self,
        inn: &mut Innovation<N>,
        r: &SVector<f64, N>,
        x1: &SVector<f64, N>,
        actuators: Actuators,
        dt: f64,
    ) {
        let c = (dt / NOISE_TIME).min(1.0);
        let lag = actuators.unmodelled_lag;
        let most = if lag > 0.0 {
            QUIET_MAX.min(QUIET_LAG / lag).max(1.0)
        } else {
            QUIET_MAX
        };
        for i in 0..N {
            let d = self.noise_design[i];
            if d > 0.0 {
                if x1[i] != inn.sample[i] && !actuators.clipped {
                    let change = r[i] - inn.previous[i];
                    // The floor keeps ln finite where r does not change.
                    let ln = (change * change + f64::MIN_POSITIVE).ln() - LN_CHI2_MEAN;
                    inn.noise[i] += c * (ln - inn.noise[i]);
                }
                // (d / s)^(1/2) with s = exp(noise / 2).
                let q = (0.5 * d.ln() - 0.25 * inn.noise[i]).exp();
                inn.quickening[i] = q.clamp(1.0, most);
            }
            inn.previous[i] = r[i];
            inn.sample[i] = x1[i];
        }
        for g in self.groups {
            let mut v = [0.0; N];
            let v = &mut v[..g.len()];
            v.copy_from_slice(&inn.quickening.as_slice()[g.clone()]);
            v.sort_unstable_by(f64::total_cmp);
            let median = v[v.len() / 2];
            for i in g.clone() {
                inn.quickening[i] = median;
            }
        }
    }
}

/// The channels of xi measured by one instrument: the position fix, the
/// attitude, the joint encoders ([`InnovationSchedule::groups`]).
pub const XI_GROUPS: [std::ops::Range<usize>; 3] = [0..3, 3..6, 6..14];

/// The observer stage of the controller's step: the gains with their band,
/// the discretisation, and the channels whose band keeps their injections
/// out of the control law, all fixed at construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ObserverStage<const N: usize> {
    pub gains: ObserverGains<N>,
    scheme: Discretization,
    /// Channels with a linear band (omega_o > 0): there z1 and z2 are the
    /// linear observer's corrections of measurement noise, which the law
    /// (21) would pass straight into the thrust, so it leaves them out.
    banded: [bool; N],
    /// The band's innovation schedule (implicit scheme only), if any.
    schedule: Option<InnovationSchedule<N>>,
}

impl<const N: usize> ObserverStage<N> {
    /// Gains L, bandwidths omega_o (0: the paper's observer on that channel).
    pub fn new(l: &SVector<f64, N>, omega_o: &SVector<f64, N>, scheme: Discretization) -> Self {
        Self {
            gains: ObserverGains::with_band(l, &observer_band(l, omega_o)),
            scheme,
            banded: std::array::from_fn(|i| omega_o[i] > 0.0),
            schedule: None,
        }
    }

    /// [`Self::new`] with the band's bandwidth scheduled on the innovation.
    pub fn with_schedule(self, schedule: Option<InnovationSchedule<N>>) -> Self {
        Self { schedule, ..self }
    }

    /// The schedule's memory at a start at `x1` ([`InnovationSchedule::start`]).
    pub fn start_innovation(&self, x1: &SVector<f64, N>) -> Innovation<N> {
        self.schedule
            .map_or_else(Innovation::zeros, |s| s.start(x1))
    }

    /// Advance `observer` over the step `dt` with the measurement `x1` and
    /// the known input acceleration held, and return the injections z1, z2
    /// at the end of the step, as the control law (21) takes them.
    /// `innovation` is the schedule's memory (untouched without one).
    pub fn step(
        &self,
        observer: &mut SlidingModeObserver<N>,
        innovation: &mut Innovation<N>,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        actuators: Actuators,
        dt: f64,
    ) -> (SVector<f64, N>, SVector<f64, N>) {
        let z = match self.scheme {
            // The implicit step solves for the end-of-step error, so it also
            // gives the injections at the end of the step.
            Discretization::Implicit => {
                let scale = |r: &SVector<f64, N>| {
                    self.schedule.map(|s| {
                        s.follow_noise(innovation, r, x1, actuators, dt);
                        (s.scale(innovation, r, dt), innovation.quickening)
                    })
                };
                observer.step_implicit_scaled(x1, known_accel, &self.gains, dt, scale)
            }
            Discretization::Explicit => {
                observer.step(x1, known_accel, &self.gains, dt);
                observer.injections(x1, &self.gains)
            }
        };
        let (mut z1, mut z2) = (z.z1, z.z2);
        for i in 0..N {
            if self.banded[i] {
                z1[i] = 0.0;
                z2[i] = 0.0;
            }
        }
        (z1, z2)
    }
}

/// Output injections z1, z2, z3 of eq (11).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Injections<const N: usize> {
    pub z1: SVector<f64, N>,
    pub z2: SVector<f64, N>,
    pub z3: SVector<f64, N>,
}

impl<const N: usize> Injections<N> {
    pub fn zeros() -> Self {
        Self {
            z1: SVector::zeros(),
            z2: SVector::zeros(),
            z3: SVector::zeros(),
        }
    }
}

/// State of the observer: the estimates x1_hat (configuration), x2_hat
/// (x1's time derivative) and x3_hat (the unknown part F of x2's derivative).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SlidingModeObserver<const N: usize> {
    pub x1_hat: SVector<f64, N>,
    pub x2_hat: SVector<f64, N>,
    pub x3_hat: SVector<f64, N>,
}

impl<const N: usize> SlidingModeObserver<N> {
    /// Start at the first measurement, at rest and with no disturbance estimate:
    /// e1 = 0, so the injections start at zero and nothing steps.
    pub fn new(x1: &SVector<f64, N>) -> Self {
        Self {
            x1_hat: *x1,
            x2_hat: SVector::zeros(),
            x3_hat: SVector::zeros(),
        }
    }

    /// The injections of eq (11) for the measurement `x1`.
    ///
    /// |e|^(2/3) is computed as (|e|^(1/3))^2: one cube root per channel, which
    /// matters because this runs several times per communication step.
    pub fn injections(&self, x1: &SVector<f64, N>, gains: &ObserverGains<N>) -> Injections<N> {
        let mut z = Injections::zeros();
        for i in 0..N {
            let e1 = x1[i] - self.x1_hat[i];
            let s = sgn(e1);
            let c = e1.abs().cbrt();
            z.z1[i] = gains.k1[i] * c * c * s;
            z.z2[i] = gains.k2[i] * c * s;
            z.z3[i] = gains.k3[i] * s;
        }
        z
    }

    /// One forward-Euler step of eq (10) over `dt` with the measurement `x1`
    /// and the known input acceleration `known_accel` = J(eta2) M(q)^-1 tau held.
    ///
    /// Forward Euler is the baseline (eq. (10) sampled); the sign injection makes
    /// a higher-order scheme pointless (the right-hand side is discontinuous),
    /// and the discretisation error is the known O(dt^3), O(dt^2), O(dt)
    /// chattering of e1, e2, e3 of a Levant differentiator.
    pub fn step(
        &mut self,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        gains: &ObserverGains<N>,
        dt: f64,
    ) {
        let z = self.injections(x1, gains);
        let x1_hat_dot = self.x2_hat + z.z1;
        let x2_hat_dot = self.x3_hat + z.z2 + known_accel;
        self.x1_hat += x1_hat_dot * dt;
        self.x2_hat += x2_hat_dot * dt;
        self.x3_hat += z.z3 * dt;
    }
}

impl<const N: usize> SlidingModeObserver<N> {
    /// One implicit step of eq (10) over `dt`: the observer's own model
    /// (x1_hat'' = x3_hat + u with the known input u and x3_hat held over the
    /// step, as the plant holds the force) is predicted exactly, and the
    /// output injections are implicit (backward Euler): evaluated at the new
    /// error e1' = x1 - x1_hat(t + dt), with sgn(0) the set [-1, 1] (Acary and
    /// Brogliato, 2010; for this differentiator see Mojallizadeh, Brogliato
    /// et al., 2021).
    ///
    /// Why implicit: with forward Euler the estimate x3_hat chatters by k3 dt
    /// around F whatever the accuracy of the measurement, and the control law
    /// (21) feeds x3_hat and z2 straight into the thrusters: at dt = 1 ms that
    /// is k3 dt = 0.036 rad/s^2 of chatter on every channel, times M(q), which
    /// saturates the thrusters. The implicit step has no numerical chattering
    /// and the same continuous-time limit.
    ///
    /// Why the exact prediction: once e1' = 0 (the sliding phase, where the
    /// loop spends its time at rest) the step is a dead-beat estimator: x3_hat
    /// takes the whole one-step prediction error r / dt^2. A plant under a
    /// zero-order hold moves by dt^2 u / 2 over the step, not the dt^2 u of
    /// plain backward Euler (x1' = x1 + dt x2', x2' = x2 + dt (x3' + u)), so
    /// that scheme estimated x3_hat = F - (u_k - u_{k-1}) / 2: every change of
    /// the command came back half into the disturbance estimate, which the
    /// control law cancels. Closed through (21) this is a pole pair at
    /// |z| = 0.71, 193 Hz at 1 ms with the output applied at once, and a pole
    /// at z = -1 with one step of output delay: the 170 Hz chatter of the
    /// thrusters in a Gauss-Seidel master and the period-2 one in a Jacobi
    /// master. With the prediction exact, x3_hat = F whatever u does, and
    /// x2_hat is the velocity at the end of the step.
    ///
    /// Per channel, with r = x1 - x1_hat - dt x2_hat - dt^2 (x3_hat + u) / 2
    /// and z' the injections at e1':
    ///
    /// ```text
    /// x1_hat' = x1_hat + dt x2_hat + dt^2 (x3_hat + u) / 2 + dt z1' + dt^2 z2' + dt^3 z3'
    /// x2_hat' = x2_hat + dt (x3_hat + u) + dt z2' + 3/2 dt^2 z3'
    /// x3_hat' = x3_hat + dt z3'
    /// ```
    ///
    /// so e1' + dt k1 |e1'|^(2/3) sgn + dt^2 k2 |e1'|^(1/3) sgn + dt^3 k3 s = r,
    /// s in sgn(e1'). If |r| <= dt^3 k3 then e1' = 0 and s = r / (dt^3 k3);
    /// otherwise c = |e1'|^(1/3) is the unique positive root of
    /// c^3 + dt k1 c^2 + dt^2 k2 c = |r| - dt^3 k3 (Newton from above). The
    /// weights of the injections are backward Euler's, except 3/2 dt^2 z3' in
    /// x2_hat': it makes the estimation error of the sliding phase vanish in
    /// two steps (both poles at 0); with dt^2 z3' they sit at |z| = 0.71,
    /// 193 Hz, and with the weights of an exact hold of z3' (dt^3 / 6 in
    /// x1_hat', dt^2 / 2 in x2_hat') one is at -3.7 (unstable).
    pub fn step_implicit(
        &mut self,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        gains: &ObserverGains<N>,
        dt: f64,
    ) {
        self.step_implicit_injections(x1, known_accel, gains, dt);
    }

    /// [`Self::step_implicit`], returning the injections of eq (11) at the
    /// new error e1' = x1 - x1_hat(t + dt), which the step has just solved
    /// for: |e1'|^(1/3) = c and sgn(e1') = sgn(r), or 0 when e1' = 0. These
    /// are the values [`Self::injections`] gives after the step, up to the
    /// rounding of x1 - x1_hat, without its cube root per channel (the
    /// controller's end-of-step z1, z2).
    ///
    /// The Newton iterations of all channels run in lock-step, each channel
    /// stopping exactly where [`positive_root_cubic`] would (the same bits):
    /// the channels' divisions then overlap instead of waiting on each other.
    pub fn step_implicit_injections(
        &mut self,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        gains: &ObserverGains<N>,
        dt: f64,
    ) -> Injections<N> {
        self.step_implicit_scaled(x1, known_accel, gains, dt, |_| None)
    }

    /// The one-step prediction error r = x1 - x1_hat - dt x2_hat -
    /// dt^2 (x3_hat + u) / 2 of every channel, before the step.
    pub fn prediction_error(
        &self,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        dt: f64,
    ) -> SVector<f64, N> {
        SVector::from_fn(|i, _| {
            x1[i]
                - self.x1_hat[i]
                - dt * self.x2_hat[i]
                - 0.5 * dt * dt * (self.x3_hat[i] + known_accel[i])
        })
    }

    /// [`Self::step_implicit_injections`] with the linear band's bandwidth of
    /// each channel scaled by what `scale` returns for the step's prediction
    /// error ([`Self::prediction_error`], computed once here; [`InnovationSchedule`]):
    /// g (its gains l1, l2, l3 by g, g^2, g^3) and the quickening q
    /// ([`quickened`]); None or g = q = 1: the band as it is.
    pub fn step_implicit_scaled(
        &mut self,
        x1: &SVector<f64, N>,
        known_accel: &SVector<f64, N>,
        gains: &ObserverGains<N>,
        dt: f64,
        scale: impl FnOnce(&SVector<f64, N>) -> Option<(SVector<f64, N>, SVector<f64, N>)>,
    ) -> Injections<N> {
        let r = self.prediction_error(x1, known_accel, dt);
        let scaled = scale(&r);
        let quick =
            scaled.and_then(|(_, q)| q.iter().any(|&q| q != 1.0).then(|| quickened(gains, &q)));
        let gains = quick.as_ref().unwrap_or(gains);
        let scale = scaled.map(|(g, _)| g);
        let mut g = [1.0; N];
        let mut s = [0.0; N];
        let mut c = [0.0; N];
        let mut a = [0.0; N];
        let mut b = [0.0; N];
        let mut rhs = [0.0; N];
        let mut active = [false; N];
        let mut band = [false; N];
        for i in 0..N {
            let thr = dt * dt * dt * gains.k3[i];
            let d = gains.band[i];
            if d > 0.0 {
                // The left-hand side e1' + dt z1' + dt^2 z2' + dt^3 z3' at
                // e1' = delta; below it the injections are linear in e1'.
                let dc = gains.band_cbrt[i];
                let r_band = d + dt * gains.k1[i] * dc * dc + dt * dt * gains.k2[i] * dc + thr;
                if r[i].abs() <= r_band {
                    // e1' = delta r / r_band; the secants of (11) through
                    // +-delta give z1' = k1 delta^(2/3) e1' / delta, ...,
                    // z3' = k3 e1' / delta, written below through c and s.
                    s[i] = r[i] / r_band;
                    if let Some(scale) = &scale
                        && scale[i] != 1.0
                    {
                        g[i] = scale[i];
                        s[i] = scaled_band_share(gains, i, r[i], dt, g[i]);
                    }
                    band[i] = true;
                    continue;
                }
            }
            if r[i].abs() <= thr {
                s[i] = if thr > 0.0 { r[i] / thr } else { 0.0 };
            } else {
                s[i] = sgn(r[i]);
                a[i] = dt * gains.k1[i];
                b[i] = dt * dt * gains.k2[i];
                rhs[i] = r[i].abs() - thr;
                c[i] = cubic_start(a[i], b[i], rhs[i]);
                active[i] = true;
            }
        }
        for _ in 0..CUBIC_MAX_ITERATIONS {
            let mut any = false;
            for i in 0..N {
                let (next, more) = cubic_newton(c[i], a[i], b[i], rhs[i]);
                if active[i] {
                    c[i] = next;
                    active[i] = more;
                    any |= more;
                }
            }
            if !any {
                break;
            }
        }
        let mut z = Injections::zeros();
        for i in 0..N {
            let (k1, k2, k3) = (gains.k1[i], gains.k2[i], gains.k3[i]);
            if band[i] {
                // e1' = delta s with s = r / r_band in [-1, 1]; the
                // injections are k_i delta^((3 - i) / 3) s.
                let d = gains.band[i];
                let (z1, z2, z3) = band_injections(gains, i, s[i], g[i]);
                let x3 = self.x3_hat[i];
                self.x2_hat[i] += dt * (x3 + known_accel[i] + z2) + 1.5 * dt * dt * z3;
                self.x3_hat[i] = x3 + dt * z3;
                self.x1_hat[i] = x1[i] - d * s[i];
                z.z1[i] = z1;
                z.z2[i] = z2;
                z.z3[i] = z3;
                continue;
            }
            let c = c[i].max(0.0);
            let sr = sgn(r[i]);
            let x3 = self.x3_hat[i];
            self.x2_hat[i] += dt * (x3 + known_accel[i] + k2 * c * sr) + 1.5 * dt * dt * k3 * s[i];
            self.x3_hat[i] = x3 + dt * k3 * s[i];
            self.x1_hat[i] = x1[i] - sr * c * c * c;
            let se = if c > 0.0 { sr } else { 0.0 };
            z.z1[i] = k1 * c * c * se;
            z.z2[i] = k2 * c * se;
            z.z3[i] = k3 * se;
        }
        z
    }
}

/// The gains of a band quickened by q per channel (>= 1; the noise-following
/// band of [`InnovationSchedule`]): L raised by lambda = min(q, QUIET_L / L)
/// (1 where L >= QUIET_L), so k1, k2, k3 by lambda^(1/3), lambda^(1/2),
/// lambda, and the bandwidth omega_o by q, so the half-width
/// delta = L / omega_o^3 by lambda / q^3 (the band's linear gains
/// l1 = 6 omega_o, l2 = 11 L^(-1/6) omega_o^2, l3 = 6 omega_o^3 by q,
/// q^2 lambda^(-1/6), q^3: with L at the paper's, its band's polynomial).
pub fn quickened<const N: usize>(
    gains: &ObserverGains<N>,
    q: &SVector<f64, N>,
) -> ObserverGains<N> {
    let mut out = *gains;
    for i in 0..N {
        let q = q[i];
        if q == 1.0 || gains.band[i] == 0.0 {
            continue;
        }
        // k3 = 6 L (ObserverGains::from_l).
        let l = gains.k3[i] / 6.0;
        let lambda = if l < QUIET_L { q.min(QUIET_L / l) } else { 1.0 };
        let cbrt = lambda.cbrt();
        out.k1[i] *= cbrt;
        out.k2[i] *= lambda.sqrt();
        out.k3[i] *= lambda;
        out.band[i] *= lambda / (q * q * q);
        out.band_cbrt[i] *= cbrt / q;
    }
    out
}

/// The band's e1' / delta of channel `i` for the prediction error `r` with
/// its linear gains scaled to g l1, g^2 l2, g^3 l3 ([`InnovationSchedule`]):
/// e1' (1 + dt g l1 + dt^2 g^2 l2 + dt^3 g^3 l3) = r.
fn scaled_band_share<const N: usize>(
    gains: &ObserverGains<N>,
    i: usize,
    r: f64,
    dt: f64,
    g: f64,
) -> f64 {
    let (l1, l2, l3) = gains.band_gains(i);
    let (a, b, c) = (dt * g * l1, (dt * g).powi(2) * l2, (dt * g).powi(3) * l3);
    r / (1.0 + a + b + c) / gains.band[i]
}

/// The band's injections of channel `i` at e1' = delta s: k_i delta^((3 - i)
/// / 3) s, each scaled by g^i under the innovation schedule (g = 1: as the
/// band is, to the bit).
fn band_injections<const N: usize>(
    gains: &ObserverGains<N>,
    i: usize,
    s: f64,
    g: f64,
) -> (f64, f64, f64) {
    let (k1, k2, k3) = (gains.k1[i], gains.k2[i], gains.k3[i]);
    let dc = gains.band_cbrt[i];
    if g == 1.0 {
        (k1 * dc * dc * s, k2 * dc * s, k3 * s)
    } else {
        (
            g * k1 * dc * dc * s,
            g * g * k2 * dc * s,
            g * g * g * k3 * s,
        )
    }
}

/// Newton iterations of [`positive_root_cubic`] at most.
const CUBIC_MAX_ITERATIONS: usize = 60;

/// Newton's start for [`positive_root_cubic`]: the smallest of three upper
/// bounds of the root, each term of the cubic alone equal to `rhs`:
/// rhs / b, sqrt(rhs / a), cbrt(rhs). Which one is smallest follows from
/// products (rhs / b <= sqrt(rhs / a) iff a rhs <= b^2, rhs / b <= cbrt(rhs)
/// iff rhs^2 <= b^3, sqrt(rhs / a) <= cbrt(rhs) iff rhs <= a^3), so only that
/// one is computed: the divisions, not the multiplications, set the time of
/// the observer's step. (Were a comparison to round the wrong way, the
/// start would be the second smallest bound: still above the root.)
fn cubic_start(a: f64, b: f64, rhs: f64) -> f64 {
    let has_lin = b > 0.0;
    let has_quad = a > 0.0;
    let lin_below_quad = !has_quad || a * rhs <= b * b;
    let lin_below_cube = rhs * rhs <= b * b * b;
    let quad_below_cube = rhs <= a * a * a;
    if has_lin && lin_below_quad && lin_below_cube {
        rhs / b
    } else if has_quad && quad_below_cube && !(has_lin && lin_below_quad) {
        (rhs / a).sqrt()
    } else {
        cbrt_upper(rhs)
    }
}

/// cbrt(x) for x > 0 from above, to about 1e-6 relative: a start that only
/// has to bound the cubic's root, without the ~150 instructions of the
/// correctly rounded `cbrt` (14 of them per step were 5 % of a doStep's
/// instructions).
///
/// The exponent divided by three through the bit pattern (to a few per cent),
/// then two Newton steps y <- (2 y + x / y^2) / 3 on y^3 = x, each of which
/// lands at or above cbrt(x) (arithmetic-geometric mean inequality, up to
/// rounding) and about squares the relative error. The cubic's root lies
/// below cbrt(x); were the start ever below it, Newton on the convex cubic
/// would still converge (its first step overshoots above the root).
fn cbrt_upper(x: f64) -> f64 {
    let y = f64::from_bits(x.to_bits() / 3 + 0x2a9f_7893_782d_a1ce);
    let y = (2.0 * y + x / (y * y)) / 3.0;
    (2.0 * y + x / (y * y)) / 3.0
}

/// One Newton step on c^3 + a c^2 + b c - rhs from `c`: the new iterate and
/// whether to go on (false once the step is below 1e-15 c, or if the
/// derivative is not positive, when `c` is kept). Branch-free, so the
/// lock-step loop of [`SlidingModeObserver::step_implicit_injections`] can
/// evaluate it for every channel and keep what it needs.
#[inline]
fn cubic_newton(c: f64, a: f64, b: f64, rhs: f64) -> (f64, bool) {
    let p = ((c + a) * c + b) * c - rhs;
    let dp = (3.0 * c + 2.0 * a) * c + b;
    let usable = dp > 0.0;
    let step = p / dp;
    let next = c - step;
    let converged = step.abs() <= 1e-15 * next.abs();
    if usable {
        (next, !converged)
    } else {
        (c, false)
    }
}

/// The positive root c of c^3 + a c^2 + b c = rhs for a, b >= 0, rhs > 0.
/// Newton's method on this increasing convex function, started above the
/// root, decreases monotonically to it (quadratic convergence near it).
/// One channel at a time: the reference the lock-step loop is tested against.
#[cfg(test)]
pub(crate) fn positive_root_cubic(a: f64, b: f64, rhs: f64) -> f64 {
    let mut c = cubic_start(a, b, rhs);
    for _ in 0..CUBIC_MAX_ITERATIONS {
        let (next, more) = cubic_newton(c, a, b, rhs);
        c = next;
        if !more {
            break;
        }
    }
    c.max(0.0)
}

/// sgn with sgn(0) = 0, as the set-valued sign of sliding-mode theory is
/// implemented in practice (so an exact zero error injects nothing).
#[inline]
pub(crate) fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    type V2 = SVector<f64, 2>;
    type V1 = SVector<f64, 1>;
    type V3 = SVector<f64, 3>;

    /// Measured signal with known derivatives: x1 = a sin(w t) + b t^2 / 2 in
    /// channel 0 (|x1'''| = a w^3), and a uniformly accelerating signal in
    /// channel 1 (x1''' = 0). No known input: the observer must estimate the
    /// whole second derivative in x3.
    fn signal(t: f64) -> (V2, V2, V2) {
        let (a, w, b) = (0.3, 1.5, 0.2);
        let x1 = V2::new(
            a * (w * t).sin() + 0.5 * b * t * t,
            0.5 - 0.1 * t + 0.25 * t * t,
        );
        let x2 = V2::new(a * w * (w * t).cos() + b * t, -0.1 + 0.5 * t);
        let x3 = V2::new(-a * w * w * (w * t).sin() + b, 0.5);
        (x1, x2, x3)
    }

    #[test]
    fn gains_follow_chalanga() {
        let g = ObserverGains::<1>::from_l(&SVector::from([6.0]));
        // Paper's L = 6: k1 = 6 * 6^(1/3) = 10.902, k2 = 11 sqrt(6) = 26.944, k3 = 36.
        assert!((g.k1[0] - 10.902_723_556_992_836).abs() < 1e-12);
        assert!((g.k2[0] - 26.944_387_170_614_96).abs() < 1e-12);
        assert_eq!(g.k3[0], 36.0);
    }

    #[test]
    fn x2_estimate_converges_in_finite_time_and_stays_bounded() {
        // L = 6 as in the paper; |x1'''| <= a w^3 = 1.01 < L, so Moreno (2012)
        // guarantees finite-time convergence of the continuous-time errors.
        let gains = ObserverGains::<2>::from_l(&V2::repeat(6.0));
        let dt = 1e-5; // the paper's Simulink step
        let (x1_0, _, _) = signal(0.0);
        // Start with a wrong configuration estimate as well as zero velocity.
        let mut obs = SlidingModeObserver::new(&(x1_0 + V2::new(0.05, -0.05)));
        let zero = V2::zeros();
        let mut t = 0.0;
        let mut converged_at = None;
        let mut max_err_after = 0.0_f64;
        // Steps counted in integers so the time grid is exact.
        for k in 0..800_000 {
            let (x1, x2, _) = signal(t);
            let err = (obs.x2_hat - x2).amax();
            // The discrete Levant differentiator has x2 error O(L dt^2)..O(dt)
            // depending on the sampling; 1e-3 is a bound well above the
            // steady chattering (measured ~1e-5 at dt = 1e-5) and far below the
            // initial error (0.5 in channel 0).
            if err < 1e-3 && converged_at.is_none() {
                converged_at = Some(t);
            }
            if t > 4.0 {
                max_err_after = max_err_after.max(err);
            }
            obs.step(&x1, &zero, &gains, dt);
            t = (k + 1) as f64 * dt;
        }
        let tc = converged_at.expect("x2 estimate never converged");
        // Finite-time convergence: within a few seconds for these gains/errors.
        assert!(tc < 4.0, "converged only at t = {tc}");
        assert!(
            max_err_after < 1e-3,
            "x2 error after convergence {max_err_after}"
        );
        // x3 estimates the second derivative; its discrete chattering is O(k3 dt).
        let (_, _, x3) = signal(t);
        assert!((obs.x3_hat - x3).amax() < 2e-2);
    }

    #[test]
    fn known_input_is_used_not_estimated() {
        // x1 = c t^3 / 6 has x1''' = c: with the acceleration fed as known
        // input the observer's x3 must stay near zero (F = 0).
        let gains = ObserverGains::<1>::from_l(&SVector::from([6.0]));
        let dt = 1e-4;
        let c = 2.0;
        let mut obs = SlidingModeObserver::<1>::new(&SVector::from([0.0]));
        for k in 0..50_000 {
            let t = k as f64 * dt;
            let x1 = SVector::from([c * t * t * t / 6.0]);
            let accel = SVector::from([c * t]);
            obs.step(&x1, &accel, &gains, dt);
        }
        let t = 5.0;
        assert!((obs.x2_hat[0] - 0.5 * c * t * t).abs() < 1e-3);
        // k3 dt = 3.6e-3 bounds the chattering of x3 around F = 0.
        assert!(obs.x3_hat[0].abs() < 1e-2, "x3 = {}", obs.x3_hat[0]);
    }

    /// A double integrator x'' = u + F under a zero-order hold, with u
    /// changing every step (what the control law does at rest).
    fn held_input(k: usize) -> f64 {
        let k = k as f64;
        (0.7 * k).sin() + if k % 2.0 == 0.0 { 0.5 } else { -0.5 }
    }

    #[test]
    fn implicit_step_keeps_the_known_input_out_of_x3() {
        // Started exact, the implicit observer stays exact: x3_hat = F and
        // x2_hat = the velocity at the sample, whatever the held input does.
        // (Plain backward Euler predicted dt^2 u for the dt^2 u / 2 the plant
        // moves and estimated x3_hat = F - (u_k - u_{k-1}) / 2: errors of
        // order 1 here, and in the closed loop the 170 Hz thrust chatter.)
        let gains = ObserverGains::<1>::from_l(&SVector::from([6.0]));
        let (dt, f) = (1e-3, 0.3);
        let (mut y, mut v) = (0.2, -0.1);
        let mut obs = SlidingModeObserver::<1>::new(&SVector::from([y]));
        obs.x2_hat[0] = v;
        obs.x3_hat[0] = f;
        let (mut e2, mut e3) = (0.0_f64, 0.0_f64);
        for k in 0..5000 {
            let u = held_input(k);
            y += dt * v + 0.5 * dt * dt * (u + f);
            v += dt * (u + f);
            obs.step_implicit(&SVector::from([y]), &SVector::from([u]), &gains, dt);
            e2 = e2.max((obs.x2_hat[0] - v).abs());
            e3 = e3.max((obs.x3_hat[0] - f).abs());
        }
        // Rounding only: |v| ~ 1, |x3| ~ 0.3 over 5000 steps.
        assert!(e2 < 1e-10 && e3 < 1e-7, "x2 error {e2:e}, x3 error {e3:e}");
    }

    #[test]
    fn implicit_step_is_dead_beat_in_the_sliding_phase() {
        // Small velocity and disturbance errors (|r| <= dt^3 k3: e1 stays 0)
        // are gone after two steps, not rung down over a 193 Hz resonance.
        let gains = ObserverGains::<1>::from_l(&SVector::from([6.0]));
        let (dt, f) = (1e-3, 0.3);
        let (mut y, mut v) = (0.2, -0.1);
        let mut obs = SlidingModeObserver::<1>::new(&SVector::from([y]));
        obs.x2_hat[0] = v + 1e-5;
        obs.x3_hat[0] = f - 1e-2;
        for k in 0..4 {
            let u = held_input(k);
            y += dt * v + 0.5 * dt * dt * (u + f);
            v += dt * (u + f);
            let z =
                obs.step_implicit_injections(&SVector::from([y]), &SVector::from([u]), &gains, dt);
            // Sliding: e1' = 0, no injection beyond the set-valued z3.
            assert_eq!((z.z1[0], z.z2[0], z.z3[0]), (0.0, 0.0, 0.0), "step {k}");
            if k >= 1 {
                let (e2, e3) = (obs.x2_hat[0] - v, obs.x3_hat[0] - f);
                assert!(
                    e2.abs() < 1e-12 && e3.abs() < 1e-9,
                    "step {k}: {e2:e} {e3:e}"
                );
            }
        }
    }

    /// One implicit step of the linear observer with the band's gains,
    /// written out as the linear system it is: (1 + h l1 + h^2 l2 + h^3 l3)
    /// e1' = r, then the updates of the implicit step with z_i = l_i e1'.
    fn linear_step(x: [f64; 3], y: f64, u: f64, l: (f64, f64, f64), h: f64) -> [f64; 3] {
        let (l1, l2, l3) = l;
        let r = y - x[0] - h * x[1] - 0.5 * h * h * (x[2] + u);
        let e = r / (1.0 + h * l1 + h * h * l2 + h * h * h * l3);
        [
            y - e,
            x[1] + h * (x[2] + u + l2 * e) + 1.5 * h * h * l3 * e,
            x[2] + h * l3 * e,
        ]
    }

    #[test]
    fn inside_its_band_the_observer_is_the_linear_one_and_outside_the_paper_s() {
        let h = 1e-3;
        let l = SVector::from([6.0]);
        let omega: f64 = 10.0;
        let delta = 6.0 / omega.powi(3);
        let banded = ObserverGains::<1>::with_band(&l, &SVector::from([delta]));
        let paper = ObserverGains::<1>::from_l(&l);
        let lin = banded.band_gains(0);
        // l1 = 6 omega, l3 = 6 omega^3 whatever L: omega sets the bandwidth.
        assert!((lin.0 - 6.0 * omega).abs() < 1e-9 && (lin.2 - 6.0 * omega.powi(3)).abs() < 1e-6);
        let start = |obs: &mut SlidingModeObserver<1>| {
            obs.x2_hat[0] = 0.01;
            obs.x3_hat[0] = -0.2;
        };
        for (y, inside) in [
            (1e-4, true),
            (-2e-3, true),
            (5e-3, true),
            (2e-2, false),
            (-0.3, false),
        ] {
            let (u, x1) = (0.05, SVector::from([y]));
            let mut a = SlidingModeObserver::<1>::new(&SVector::zeros());
            start(&mut a);
            let mut b = a;
            let z = a.step_implicit_injections(&x1, &SVector::from([u]), &banded, h);
            let zp = b.step_implicit_injections(&x1, &SVector::from([u]), &paper, h);
            let e = y - a.x1_hat[0];
            if inside {
                let want = linear_step([0.0, 0.01, -0.2], y, u, lin, h);
                let got = [a.x1_hat[0], a.x2_hat[0], a.x3_hat[0]];
                for k in 0..3 {
                    assert!(
                        (got[k] - want[k]).abs() <= 1e-12 * (1.0 + want[k].abs()),
                        "{y}: {got:?} {want:?}"
                    );
                }
                assert!(e.abs() <= delta);
                assert!((z.z3[0] - lin.2 * e).abs() <= 1e-9 * lin.2 * delta);
                assert!((z.z1[0] - lin.0 * e).abs() <= 1e-12);
            } else {
                // Outside the band the paper's step, bit for bit.
                assert_eq!(a, b, "{y}");
                assert_eq!(z, zp);
                assert!(e.abs() > delta);
            }
        }
        // Continuous across the band's edge.
        let edge = |y: f64| {
            let mut o = SlidingModeObserver::<1>::new(&SVector::zeros());
            o.step_implicit(&SVector::from([y]), &SVector::zeros(), &banded, h);
            o
        };
        let mut lo = 0.0;
        let mut hi = 0.1;
        for _ in 0..200 {
            // Bisect for the y at which |e1'| = delta.
            let mid = 0.5 * (lo + hi);
            if (mid - edge(mid).x1_hat[0]).abs() < delta {
                lo = mid
            } else {
                hi = mid
            }
        }
        let (a, b) = (edge(lo), edge(hi));
        assert!(
            (a.x2_hat[0] - b.x2_hat[0]).abs() < 1e-9 && (a.x3_hat[0] - b.x3_hat[0]).abs() < 1e-9
        );
    }

    #[test]
    fn the_band_filters_white_noise_as_the_linear_observer_does() {
        // A channel at rest measured with white noise of std sigma, well
        // inside the band: the std of x3_hat matches the linear observer's
        // stationary std (the discrete Lyapunov equation of the map of
        // `linear_step`), and it is far below the paper's.
        let (h, sigma, omega) = (1e-3, 1e-4, 10.0_f64);
        let l = SVector::from([6.0]);
        let banded = ObserverGains::<1>::with_band(&l, &SVector::from([6.0 / omega.powi(3)]));
        let lin = banded.band_gains(0);
        // Stationary covariance of x_hat under unit white y: X = A X A^T + b b^T.
        let col = |x: [f64; 3], y: f64| linear_step(x, y, 0.0, lin, h);
        let a = nalgebra::Matrix3::from_columns(&[
            col([1.0, 0.0, 0.0], 0.0).into(),
            col([0.0, 1.0, 0.0], 0.0).into(),
            col([0.0, 0.0, 1.0], 0.0).into(),
        ]);
        let b = nalgebra::Vector3::from(col([0.0; 3], 1.0));
        let mut x = nalgebra::Matrix3::zeros();
        for _ in 0..20_000 {
            x = a * x * a.transpose() + b * b.transpose();
        }
        let want = sigma * x[(2, 2)].sqrt();
        let std_of = |gains: &ObserverGains<1>| {
            let mut rng = aiauv_dynamics::rng::SplitMix64::new(3);
            let mut obs = SlidingModeObserver::<1>::new(&SVector::zeros());
            let (mut s, mut s2, n) = (0.0, 0.0, 200_000);
            for k in 0..n + 2000 {
                let y = sigma * rng.normal_pair().0;
                obs.step_implicit(&SVector::from([y]), &SVector::zeros(), gains, h);
                if k >= 2000 {
                    s += obs.x3_hat[0];
                    s2 += obs.x3_hat[0] * obs.x3_hat[0];
                }
            }
            let m = s / n as f64;
            (s2 / n as f64 - m * m).sqrt()
        };
        let got = std_of(&banded);
        let paper = std_of(&ObserverGains::<1>::from_l(&l));
        assert!(
            (got / want - 1.0).abs() < 0.05,
            "x3_hat std {got:e}, linear theory {want:e}"
        );
        // Measured: 9.5e-2 against 1.8e-3 (53x).
        assert!(paper > 20.0 * got, "paper {paper:e}, banded {got:e}");
    }

    /// The real-sensor band (L = 0.5933, omega_o = 0.8 rad/s) with and without
    /// its innovation schedule (threshold 3.2e-4 on channel 0, none on
    /// channel 1; gain_max 4, 0.5 s), fed `x1(t)` for `n` steps of 1 ms:
    /// returns each observer's x3_hat history and the mean scale of channel 0.
    fn scheduled_run(n: usize, x1: impl Fn(usize) -> V2) -> (Vec<V2>, Vec<V2>, f64) {
        let (l, w) = (V2::repeat(0.5933), V2::repeat(0.8));
        let fixed = ObserverStage::new(&l, &w, Discretization::Implicit);
        let schedule = InnovationSchedule {
            threshold: V2::new(3.2e-4, 0.0),
            gain_max: 4.0,
            time: 0.5,
            noise_design: V2::zeros(),
            groups: &[],
        };
        let scheduled = fixed.with_schedule(Some(schedule));
        let (mut a, mut b) = (
            SlidingModeObserver::<2>::new(&x1(0)),
            SlidingModeObserver::<2>::new(&x1(0)),
        );
        let (mut ma, mut mb) = (Innovation::zeros(), Innovation::zeros());
        let (mut xa, mut xb, mut g) = (Vec::new(), Vec::new(), 0.0);
        for k in 1..=n {
            let y = x1(k);
            let quiet = Actuators::default();
            fixed.step(&mut a, &mut ma, &y, &V2::zeros(), quiet, 1e-3);
            scheduled.step(&mut b, &mut mb, &y, &V2::zeros(), quiet, 1e-3);
            g += schedule.scale(&mut mb.clone(), &V2::zeros(), 0.0)[0];
            xa.push(a.x3_hat);
            xb.push(b.x3_hat);
        }
        assert_eq!(
            ma,
            Innovation::zeros(),
            "the fixed stage keeps no innovation"
        );
        (xa, xb, g / n as f64)
    }

    #[test]
    fn the_schedule_raises_the_band_for_a_disturbance_and_not_for_noise() {
        // An unknown constant acceleration of 0.05 from rest on both
        // channels: the scheduled channel 0 learns it (x3_hat within 10 %)
        // at least 1.5x sooner; channel 1, without a threshold, is the fixed
        // band's to the bit.
        let acc = 0.05;
        let (fixed, sched, _) = scheduled_run(30_000, |k| {
            let t = k as f64 * 1e-3;
            V2::repeat(0.5 * acc * t * t)
        });
        let learnt = |x: &[V2], i: usize| {
            let last_out = x.iter().rposition(|v| (v[i] - acc).abs() > 0.1 * acc);
            last_out.map_or(0.0, |k| (k + 1) as f64 * 1e-3)
        };
        let (tf, ts) = (learnt(&fixed, 0), learnt(&sched, 0));
        // Measured: 4.79 s fixed, 1.94 s scheduled.
        assert!(ts > 0.0 && ts * 1.5 < tf, "scheduled {ts} s, fixed {tf} s");
        assert!(fixed.iter().zip(&sched).all(|(a, b)| a[1] == b[1]));
        // White noise at rest (the navigation grade's 5e-4 rad): the scale
        // stays near 1 and x3_hat's spread is the fixed band's.
        let mut rng = aiauv_dynamics::rng::SplitMix64::new(7);
        let noise: Vec<f64> = (0..=60_000).map(|_| 5e-4 * rng.normal_pair().0).collect();
        let (fixed, sched, g) = scheduled_run(60_000, |k| V2::repeat(noise[k]));
        let std =
            |x: &[V2]| (x[10_000..].iter().map(|v| v[0] * v[0]).sum::<f64>() / 50_000.0).sqrt();
        let (sf, ss) = (std(&fixed), std(&sched));
        // Measured: mean scale 1.0002, x3_hat std 1.001x the fixed band's.
        assert!(g < 1.1, "mean scale {g}");
        assert!(ss < 1.2 * sf, "x3_hat std {ss:e} scheduled, {sf:e} fixed");
        // Ten times that noise held at 50 Hz (a MEMS unit where the
        // threshold was designed for the navigation grade): on the threshold
        // alone the mean scale is 2.10 (SPREAD_MULTIPLE = 0); the spread
        // keeps the band down.
        let (fixed, sched, g) = scheduled_run(60_000, |k| V2::repeat(10.0 * noise[k / 20 * 20]));
        let (sf, ss) = (std(&fixed), std(&sched));
        // Measured: mean scale 1.007, x3_hat std 1.012x the fixed band's.
        assert!(g < 1.2, "mean scale {g} at 10x the noise");
        assert!(
            ss < 1.2 * sf,
            "x3_hat std {ss:e} scheduled, {sf:e} fixed, 10x the noise"
        );
    }

    /// The three channels as one instrument.
    #[allow(clippy::single_range_in_vec_init)]
    const ONE_GROUP: [std::ops::Range<usize>; 1] = [0..3];

    /// The real-sensor band on three channels of one group with the band
    /// that follows the noise (design 1e-5), for `n` steps of 1 ms of a body
    /// under a known acceleration of 0.05 (as the observer with the model's
    /// terms knows it) and an unknown motion of 1e-6 sin(2 t), measured with
    /// the error `e(k)`, each sample held for `hold` steps, the thrusters
    /// lagging by `lag` more than modelled: the quickening of every step.
    fn quickening_run(n: usize, hold: usize, lag: f64, e: impl Fn(usize) -> V3) -> Vec<V3> {
        let actuators = Actuators {
            clipped: false,
            unmodelled_lag: lag,
        };
        let (l, w) = (V3::repeat(0.5933), V3::repeat(0.8));
        let stage = ObserverStage::new(&l, &w, Discretization::Implicit).with_schedule(Some(
            InnovationSchedule {
                threshold: V3::zeros(),
                gain_max: 1.0,
                time: 0.5,
                noise_design: V3::repeat(1e-5),
                groups: &ONE_GROUP,
            },
        ));
        let body = |k: usize| {
            let t = k as f64 * 1e-3;
            V3::repeat(0.025 * t * t + 1e-6 * (2.0 * t).sin())
        };
        let mut o = SlidingModeObserver::new(&body(0));
        let mut inn = stage.start_innovation(&body(0));
        assert_eq!(inn.quickening, V3::repeat(1.0), "a start is as designed");
        (1..=n)
            .map(|k| {
                let held = k / hold * hold;
                let x1 = body(held) + e(held);
                stage.step(&mut o, &mut inn, &x1, &V3::repeat(0.05), actuators, 1e-3);
                inn.quickening
            })
            .collect()
    }

    #[test]
    fn the_band_quickens_for_a_quiet_sensor_and_not_for_a_noisy_one() {
        let first_at = |q: &[V3], limit: f64| q.iter().position(|v| v[0] >= limit);
        // A noiseless sensor: the band reaches QUIET_MAX within 0.4 s
        // (measured 0.272 s: the unknown motion's prediction error shrinks
        // as the band quickens) and stays there.
        let quiet = |_: usize| V3::zeros();
        let q = quickening_run(2000, 1, 0.0, quiet);
        // The thrusters lagging unmodelled: at most QUIET_LAG / T (a 20 ms
        // lag: as designed).
        let lagged = |lag| quickening_run(2000, 1, lag, quiet)[1999][0];
        assert_eq!(lagged(0.02), 1.0);
        assert_eq!(lagged(0.002), 10.0);
        let at = first_at(&q, QUIET_MAX).expect("never quickened fully");
        assert!(at < 400, "QUIET_MAX at {} s", at as f64 * 1e-3);
        assert!(q[at..].iter().all(|v| *v == V3::repeat(QUIET_MAX)));
        // White noise of 1e-4 (the design's noise is 1e-5) every step, or
        // held at 100 Hz: the band stays as designed on every step.
        let mut rng = aiauv_dynamics::rng::SplitMix64::new(11);
        let noise: Vec<V3> = (0..=20_000)
            .map(|_| V3::from_fn(|_, _| 1e-4 * rng.normal_pair().0))
            .collect();
        for hold in [1, 10] {
            let q = quickening_run(20_000, hold, 0.0, |k| noise[k]);
            assert!(q.iter().all(|v| *v == V3::repeat(1.0)), "held {hold}");
        }
        // Noise only on one channel of the group: the median is the quiet
        // ones', so the noisy channel quickens with them; on two of three,
        // nothing quickens.
        let one = quickening_run(2000, 1, 0.0, |k| V3::new(0.0, 0.0, noise[k][2]));
        assert_eq!(one[1999], V3::repeat(QUIET_MAX));
        let two = quickening_run(2000, 1, 0.0, |k| V3::new(noise[k][0], 0.0, noise[k][2]));
        assert!(two.iter().all(|v| *v == V3::repeat(1.0)));
        // A quiet sensor with a jump of 1e-4 every 100 steps (a glitch, a
        // load's transient): the geometric mean keeps the band quickened,
        // if less (measured: at least 10.4; an arithmetic mean of the squares
        // would sit at 1: the glitches alone are 1e-5 RMS).
        let q = quickening_run(5000, 1, 0.0, |k| {
            V3::repeat(if k % 100 == 50 { 1e-4 } else { 0.0 })
        });
        let least = q[1000..].iter().map(|v| v[0]).fold(f64::INFINITY, f64::min);
        assert!(least > 5.0, "least {least}");
        // Noise that starts after 1 s of quiet: the band is back as
        // designed within 0.4 s (measured 0.23 s: from 1e-12 of the design's
        // noise to 10x it in the logarithm) and stays so.
        let q = quickening_run(
            3000,
            1,
            0.0,
            |k| if k > 1000 { noise[k] } else { V3::zeros() },
        );
        assert_eq!(q[999], V3::repeat(QUIET_MAX));
        let back = q[1000..]
            .iter()
            .position(|v| v[0] == 1.0)
            .expect("never back");
        assert!(
            back < 300,
            "back as designed after {} s",
            back as f64 * 1e-3
        );
        assert!(q[1000 + back..].iter().all(|v| v[0] == 1.0));
    }

    #[test]
    fn a_quickened_band_is_the_paper_observer_outside_a_narrow_band() {
        // q = 1000 on L = 0.5933, omega_o = 0.8: L becomes the paper's 6
        // (lambda = 10.1), the bandwidth 800 rad/s, the half-width
        // 0.5933 / 0.8^3 * 10.1 / 1e9 = 1.17e-8; the band's linear gains
        // l1 = 6 omega_o, l2 = 11 L^(-1/6) omega_o^2, l3 = 6 omega_o^3 are the
        // designed ones times q, q^2 lambda^(-1/6), q^3.
        let (l, w) = (V1::repeat(0.5933), V1::repeat(0.8));
        let g = ObserverGains::with_band(&l, &observer_band(&l, &w));
        let q = quickened(&g, &V1::repeat(1000.0));
        let paper = ObserverGains::from_l(&V1::repeat(QUIET_L));
        for (a, b) in [(q.k1, paper.k1), (q.k2, paper.k2), (q.k3, paper.k3)] {
            assert!((a[0] / b[0] - 1.0).abs() < 1e-12, "{a} vs {b}");
        }
        let want = observer_band(&V1::repeat(QUIET_L), &V1::repeat(800.0));
        assert!((q.band[0] / want[0] - 1.0).abs() < 1e-12);
        assert!((q.band_cbrt[0] / q.band[0].cbrt() - 1.0).abs() < 1e-12);
        let (l1, l2, l3) = g.band_gains(0);
        let (m1, m2, m3) = q.band_gains(0);
        let lambda: f64 = QUIET_L / 0.5933;
        for (a, b) in [
            (m1, l1 * 1e3),
            (m2, l2 * 1e6 * lambda.powf(-1.0 / 6.0)),
            (m3, l3 * 1e9),
        ] {
            assert!((a / b - 1.0).abs() < 1e-12, "{a} vs {b}");
        }
        // q = 1 or no band: unchanged, bit for bit.
        assert_eq!(quickened(&g, &V1::repeat(1.0)), g);
        let none = ObserverGains::from_l(&l);
        assert_eq!(quickened(&none, &V1::repeat(1000.0)), none);
    }

    #[test]
    fn lock_step_implicit_step_is_the_channel_by_channel_one() {
        // The implicit step as first written, one channel and one Newton
        // loop at a time: the lock-step version must give the same bits.
        fn reference<const N: usize>(
            o: &mut SlidingModeObserver<N>,
            x1: &SVector<f64, N>,
            known: &SVector<f64, N>,
            g: &ObserverGains<N>,
            dt: f64,
        ) {
            for i in 0..N {
                let (k1, k2, k3) = (g.k1[i], g.k2[i], g.k3[i]);
                let u = known[i];
                let r = x1[i] - o.x1_hat[i] - dt * o.x2_hat[i] - 0.5 * dt * dt * (o.x3_hat[i] + u);
                let thr = dt * dt * dt * k3;
                let (c, s) = if r.abs() <= thr {
                    (0.0, if thr > 0.0 { r / thr } else { 0.0 })
                } else {
                    (
                        positive_root_cubic(dt * k1, dt * dt * k2, r.abs() - thr),
                        sgn(r),
                    )
                };
                let sr = sgn(r);
                let x3 = o.x3_hat[i];
                o.x2_hat[i] += dt * (x3 + u + k2 * c * sr) + 1.5 * dt * dt * k3 * s;
                o.x3_hat[i] = x3 + dt * k3 * s;
                o.x1_hat[i] = x1[i] - sr * c * c * c;
            }
        }
        type V14 = SVector<f64, 14>;
        let gains = ObserverGains::<14>::from_l(&V14::from_fn(|i, _| 1.0 + i as f64));
        let mut seed = 11u64;
        let mut rnd = move || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        };
        let mut newton_channels = 0;
        let mut zero_channels = 0;
        for trial in 0..400 {
            // Errors from 1e-16 to 1 (both branches, short and long Newton
            // runs), steps from 1e-5 to 1e-1.
            let scale = 10f64.powi(-(trial % 17));
            let dt = 10f64.powi(-1 - (trial % 5));
            let x1 = V14::from_fn(|_, _| 3.0 * rnd());
            let mut obs = SlidingModeObserver::new(&(x1 + V14::from_fn(|_, _| scale * rnd())));
            obs.x2_hat = V14::from_fn(|_, _| scale * rnd());
            obs.x3_hat = V14::from_fn(|_, _| rnd());
            let known = V14::from_fn(|_, _| rnd());
            let mut expected = obs;
            reference(&mut expected, &x1, &known, &gains, dt);
            let z = obs.step_implicit_injections(&x1, &known, &gains, dt);
            assert_eq!(obs, expected, "trial {trial}");
            // The injections returned are those at the new error.
            let after = obs.injections(&x1, &gains);
            for i in 0..14 {
                if z.z3[i] == 0.0 {
                    // e1' = 0 exactly (x1_hat = x1 - 0).
                    zero_channels += 1;
                    assert_eq!((z.z1[i], z.z2[i]), (0.0, 0.0));
                    assert_eq!((after.z1[i], after.z2[i], after.z3[i]), (0.0, 0.0, 0.0));
                    continue;
                }
                let c = (z.z2[i] / gains.k2[i]).abs();
                if after.z3[i] == 0.0 {
                    // c^3 below the rounding of x1 - sgn c^3 (|x1| <= 3):
                    // the recomputed error is 0, the solved one is not.
                    assert!(c * c * c <= 1e-15, "trial {trial} channel {i}: c = {c:e}");
                    continue;
                }
                newton_channels += 1;
                assert_eq!(z.z3[i], after.z3[i], "trial {trial} channel {i}");
                // |e1'| recomputed is c^3 + d with |d| <= ulp(3) = 4.4e-16,
                // so its cube root differs by d / (3 |e1'|) relative.
                let e = (x1[i] - obs.x1_hat[i]).abs();
                let tol = (1e-15 / e).min(1.0) + 1e-14;
                let d2 = ((z.z2[i] - after.z2[i]) / after.z2[i]).abs();
                let d1 = ((z.z1[i] - after.z1[i]) / after.z1[i]).abs();
                assert!(
                    d2 < tol && d1 < 2.0 * tol,
                    "trial {trial} channel {i}: {d2:e} {d1:e} (e {e:e})"
                );
            }
        }
        assert!(newton_channels > 1000 && zero_channels > 100);
    }

    #[test]
    fn cube_root_start_is_an_upper_bound_and_close() {
        for k in -300..300 {
            for m in [1.0, 1.3, 2.0, 2.9, 5.5, 7.99] {
                let x = m * 10f64.powi(k);
                let y = cbrt_upper(x);
                let exact = x.cbrt();
                // Above to rounding, within 1e-5 (the start of a Newton
                // iteration that converges quadratically from there).
                assert!(y >= exact * (1.0 - 1e-15), "x {x:e}: {y:e} < {exact:e}");
                assert!(y <= exact * (1.0 + 1e-5), "x {x:e}: {y:e} vs {exact:e}");
            }
        }
    }

    #[test]
    fn cubic_start_is_the_smallest_bound() {
        for (a, b) in [
            (0.011, 2.7e-5),
            (0.1, 1e-2),
            (1e-4, 1e-8),
            (0.0, 0.0),
            (2.0, 0.0),
            (0.0, 3.0),
        ] {
            for k in -40..12 {
                let rhs = 2.3 * 10f64.powi(k);
                let mut smallest = rhs.cbrt();
                if b > 0.0 {
                    smallest = smallest.min(rhs / b);
                }
                if a > 0.0 {
                    smallest = smallest.min((rhs / a).sqrt());
                }
                let c = cubic_start(a, b, rhs);
                assert!(
                    (c - smallest).abs() <= 1e-5 * smallest,
                    "a {a} b {b} rhs {rhs:e}: {c:e} vs {smallest:e}"
                );
            }
        }
    }

    #[test]
    fn root_of_the_cubic() {
        // c^3 + a c^2 + b c = rhs, across the regimes of the implicit step
        // (linear, quadratic or cubic term dominant); checked by the residual.
        for (a, b) in [
            (0.011, 2.7e-5),
            (0.1, 1e-2),
            (1e-4, 1e-8),
            (0.0, 0.0),
            (2.0, 0.0),
        ] {
            for k in -20..6 {
                let rhs = 3.7 * 10f64.powi(k);
                let c = positive_root_cubic(a, b, rhs);
                let p = ((c + a) * c + b) * c;
                assert!(
                    c > 0.0 && ((p - rhs) / rhs).abs() < 1e-14,
                    "a {a} b {b} rhs {rhs:e}: c {c:e}"
                );
            }
        }
    }

    #[test]
    fn sgn_of_zero_is_zero() {
        assert_eq!(sgn(0.0), 0.0);
        assert_eq!(sgn(-0.0), 0.0);
        assert_eq!(sgn(-3.0), -1.0);
        assert_eq!(sgn(1e-300), 1.0);
    }
}
