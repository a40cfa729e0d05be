//! The controller FMU's state as a fixed-length list of f64 words
//! (fmi2GetFMUstate / fmi2SerializeFMUstate through `fmi2_export`).
//!
//! Layout, [`STATE_LEN`] words:
//!
//! ```text
//! [tag] [started controller: STARTED_WORDS] [reported: REPORTED_WORDS]
//! ```
//!
//! - tag 0: not initialised, 1: initialised but not started (no measurement
//!   yet), 2: started. With 0 and 1 the controller words are zeros, so every
//!   state has the same length.
//! - the started controller's words and the reported-status flags are each
//!   described ONCE, by a [`words!`] table below: the same table gives the
//!   number of words (from each field's codec, checked by the compiler
//!   against the field's type), writes them and reads them back, so a field
//!   added to the table cannot desynchronise the count. A field of
//!   [`ControllerState`] left out of the table is caught by the round-trip
//!   test (a restored controller must continue bit-identically).
//!
//! The order of the words is the format of saved states: keep it (the
//! layout test pins every offset).

use crate::allocation::{AllocationStatus, Allocator};
use crate::controller::{Controller, ControllerOutput, ControllerState, MeasurementStatus, Vec15};
use crate::health::ThrusterHealth;
use crate::observer::{Innovation, SlidingModeObserver};
use crate::reference::{ReferenceState, ReferenceStatus};
use crate::settings::build_controller;
use crate::sta::AdaptiveSuperTwisting;
use crate::status::Reported;
use crate::types::{Joints, Thrusts, Vec14};
use fmi2_export::{ModelError, Values};
use nalgebra::{SVector, Vector6};

/// How one field becomes words and back. The codec, not the field, knows the
/// number of words; its `Value` must be the field's type.
trait Codec {
    type Value;
    /// Number of words.
    const LEN: usize;
    fn put(v: &Self::Value, out: &mut Vec<f64>);
    /// From exactly `LEN` finite words; `Err` says what is wrong with them.
    fn take(v: &mut Self::Value, w: &[f64]) -> Result<(), String>;
}

/// A fixed-size vector, element by element.
struct Reals<const N: usize>;

impl<const N: usize> Codec for Reals<N> {
    type Value = SVector<f64, N>;
    const LEN: usize = N;
    fn put(v: &Self::Value, out: &mut Vec<f64>) {
        out.extend_from_slice(v.as_slice());
    }
    fn take(v: &mut Self::Value, w: &[f64]) -> Result<(), String> {
        v.as_mut_slice().copy_from_slice(w);
        Ok(())
    }
}

/// One number.
struct Real;

impl Codec for Real {
    type Value = f64;
    const LEN: usize = 1;
    fn put(v: &f64, out: &mut Vec<f64>) {
        out.push(*v);
    }
    fn take(v: &mut f64, w: &[f64]) -> Result<(), String> {
        *v = w[0];
        Ok(())
    }
}

/// A flag: 1.0 or 0.0; any non-zero word reads as true.
struct Flag;

impl Codec for Flag {
    type Value = bool;
    const LEN: usize = 1;
    fn put(v: &bool, out: &mut Vec<f64>) {
        out.push(if *v { 1.0 } else { 0.0 });
    }
    fn take(v: &mut bool, w: &[f64]) -> Result<(), String> {
        *v = w[0] != 0.0;
        Ok(())
    }
}

/// N flags, one word each.
struct Flags<const N: usize>;

impl<const N: usize> Codec for Flags<N> {
    type Value = [bool; N];
    const LEN: usize = N;
    fn put(v: &[bool; N], out: &mut Vec<f64>) {
        out.extend(v.iter().map(|&b| if b { 1.0 } else { 0.0 }));
    }
    fn take(v: &mut [bool; N], w: &[f64]) -> Result<(), String> {
        for (b, x) in v.iter_mut().zip(w) {
            *b = *x != 0.0;
        }
        Ok(())
    }
}

/// A count in 0..=MAX, as an integral word.
struct Count<const MAX: usize>;

impl<const MAX: usize> Codec for Count<MAX> {
    type Value = usize;
    const LEN: usize = 1;
    fn put(v: &usize, out: &mut Vec<f64>) {
        out.push(*v as f64);
    }
    fn take(v: &mut usize, w: &[f64]) -> Result<(), String> {
        let x = w[0];
        if !((0.0..=MAX as f64).contains(&x) && x.fract() == 0.0) {
            return Err(format!("{x}, expected an integer in 0..={MAX}"));
        }
        *v = x as usize;
        Ok(())
    }
}

/// The one description of a group of words: `name: Codec = |s| place` rows,
/// in word order. Generates `LEN` (the sum of the codecs' lengths),
/// `FIELDS` (name and length of each row, for the layout test), `write` and
/// `read`, all from the same rows.
macro_rules! words {
    (
        $(#[$meta:meta])*
        $desc:ident for $ty:ty {
            $($name:literal : $codec:ty = |$s:ident| $place:expr),* $(,)?
        }
    ) => {
        $(#[$meta])*
        struct $desc;

        impl $desc {
            const LEN: usize = 0 $(+ <$codec as Codec>::LEN)*;
            #[cfg(test)]
            const FIELDS: &'static [(&'static str, usize)] = &[$(($name, <$codec as Codec>::LEN)),*];

            fn write(x: &$ty, out: &mut Vec<f64>) {
                $({
                    let $s = x;
                    <$codec as Codec>::put(&$place, out);
                })*
            }

            /// From exactly `LEN` words.
            fn read(x: &mut $ty, data: &[f64]) -> Result<(), String> {
                debug_assert_eq!(data.len(), Self::LEN);
                let mut k = 0;
                $({
                    let $s = &mut *x;
                    let n = <$codec as Codec>::LEN;
                    <$codec as Codec>::take(&mut $place, &data[k..k + n])
                        .map_err(|e| format!("{} {e}", $name))?;
                    k += n;
                })*
                debug_assert_eq!(k, Self::LEN);
                Ok(())
            }
        }
    };
}

/// What a started controller integrates and last output (the output is
/// restored too: it is what the outputs read until the next step).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Started {
    state: ControllerState,
    output: ControllerOutput,
}

impl Started {
    /// All zeros, to be overwritten by [`StartedWords::read`]. The
    /// measurement status is not saved: a restored output reads Accepted.
    fn zeroed() -> Self {
        let z = Vec14::zeros();
        let mut allocator = Allocator::default();
        allocator.set_state(Vector6::zeros());
        Started {
            state: ControllerState {
                observer: SlidingModeObserver {
                    x1_hat: z,
                    x2_hat: z,
                    x3_hat: z,
                },
                sta: AdaptiveSuperTwisting { alpha: z, v: z },
                reference: ReferenceState {
                    xi_d: z,
                    zeta_d: z,
                    zeta_d_dot: z,
                    u_min: Vector6::zeros(),
                },
                allocator,
                tau_applied: z,
                tau_applied_previous: z,
                gated: 0,
                sent: [Vec15::zeros(); 2],
                delay: 0,
                u_sta_sent: z,
                health: ThrusterHealth::default(),
                innovation: Innovation::zeros(),
            },
            output: ControllerOutput {
                tau_thr: Thrusts::zeros(),
                tau_q: Joints::zeros(),
                tau: z,
                sigma: z,
                reference_status: ReferenceStatus::default(),
                allocation_status: AllocationStatus::default(),
                measurement: MeasurementStatus::Accepted,
                measured_forces_unconnected: false,
                measured_forces_implausible: None,
                thrusters_found_failed: [false; 7],
            },
        }
    }
}

words! {
    /// The words of a started controller, in the saved order.
    StartedWords for Started {
        "x1_hat": Reals<14> = |s| s.state.observer.x1_hat,
        "x2_hat": Reals<14> = |s| s.state.observer.x2_hat,
        "x3_hat": Reals<14> = |s| s.state.observer.x3_hat,
        "alpha": Reals<14> = |s| s.state.sta.alpha,
        "v": Reals<14> = |s| s.state.sta.v,
        "xi_d": Reals<14> = |s| s.state.reference.xi_d,
        "zeta_d": Reals<14> = |s| s.state.reference.zeta_d,
        "zeta_d_dot": Reals<14> = |s| s.state.reference.zeta_d_dot,
        "reference u_min": Reals<6> = |s| s.state.reference.u_min,
        "allocator u_min": Reals<6> = |s| s.state.allocator.u_min,
        "tau_applied": Reals<14> = |s| s.state.tau_applied,
        "tau_applied_previous": Reals<14> = |s| s.state.tau_applied_previous,
        "gated-sample count": Count<1000> = |s| s.state.gated,
        "sent[0]": Reals<15> = |s| s.state.sent[0],
        "sent[1]": Reals<15> = |s| s.state.sent[1],
        "output delay": Count<1> = |s| s.state.delay,
        "u_sta_sent": Reals<14> = |s| s.state.u_sta_sent,
        "tau_thr": Reals<7> = |s| s.output.tau_thr,
        "tau_q": Reals<8> = |s| s.output.tau_q,
        "tau": Reals<14> = |s| s.output.tau,
        "sigma": Reals<14> = |s| s.output.sigma,
        "reference s2_min": Real = |s| s.output.reference_status.s2_min,
        "reference damping": Real = |s| s.output.reference_status.damping,
        "allocation s2_min": Real = |s| s.output.allocation_status.s2_min,
        "allocation damping": Real = |s| s.output.allocation_status.damping,
        "saturated": Flag = |s| s.output.allocation_status.saturated,
        "thruster effectiveness": Reals<7> = |s| s.state.health.effectiveness,
        "thrusters failed": Flags<7> = |s| s.state.health.failed,
        "health fit n": Reals<7> = |s| s.state.health.num,
        "health fit d": Reals<7> = |s| s.state.health.den,
        "health expected thrust": Reals<7> = |s| s.state.health.expected,
        "health fit window": Real = |s| s.state.health.window,
        "health lag departure": Reals<7> = |s| s.state.health.departure,
        "health lag rate": Reals<7> = |s| s.state.health.rate,
        "observer innovation": Reals<14> = |s| s.state.innovation.mean,
        "observer innovation spread": Reals<14> = |s| s.state.innovation.spread,
        "observer innovation previous": Reals<14> = |s| s.state.innovation.previous,
        "observer innovation sample": Reals<14> = |s| s.state.innovation.sample,
        "observer noise": Reals<14> = |s| s.state.innovation.noise,
        "observer quickening": Reals<14> = |s| s.state.innovation.quickening,
    }
}

words! {
    /// The conditions already logged, after the controller's words.
    ReportedWords for Reported {
        "ik_damped": Flag = |r| r.ik_damped,
        "alloc_damped": Flag = |r| r.alloc_damped,
        "saturated reported": Flag = |r| r.saturated,
        "implausible measured forces reported": Flag = |r| r.measured_implausible,
        "saturated for": Real = |r| r.saturated_for,
    }
}

/// Length of every serialized state: the tag, the controller, the flags.
pub(crate) const STATE_LEN: usize = 1 + StartedWords::LEN + ReportedWords::LEN;

/// Appends the state of a model with `controller` (None: not initialised)
/// and the conditions it has `reported`.
pub(crate) fn serialize(controller: Option<&Controller>, reported: &Reported, out: &mut Vec<f64>) {
    let start = out.len();
    match controller.map(|c| (c, c.state())) {
        None | Some((_, None)) => {
            // Only the tag and the flags matter; zeros keep the length fixed.
            out.push(if controller.is_some() { 1.0 } else { 0.0 });
            out.resize(start + 1 + StartedWords::LEN, 0.0);
        }
        Some((c, Some(st))) => {
            out.push(2.0);
            let started = Started {
                state: *st,
                output: *c.output(),
            };
            StartedWords::write(&started, out);
        }
    }
    ReportedWords::write(reported, out);
    debug_assert_eq!(out.len(), start + STATE_LEN);
}

/// The controller (built from the parameter `values`) and the reported
/// conditions of a state written by [`serialize`].
pub(crate) fn deserialize(
    data: &[f64],
    values: &Values,
) -> Result<(Option<Controller>, Reported), ModelError> {
    if data.len() != STATE_LEN {
        return Err(ModelError::Error(format!(
            "controller state has {} numbers, expected {STATE_LEN}",
            data.len()
        )));
    }
    if let Some(bad) = data.iter().position(|x| !x.is_finite()) {
        return Err(ModelError::Error(format!(
            "controller state element {bad} is {}, expected finite",
            data[bad]
        )));
    }
    let bad = |e: String| ModelError::Error(format!("controller state: {e}"));
    let mut reported = Reported::default();
    ReportedWords::read(&mut reported, &data[STATE_LEN - ReportedWords::LEN..]).map_err(bad)?;
    let controller = match data[0] as i64 {
        0 => None,
        1 => Some(build_controller(values)?),
        2 => {
            let mut c = build_controller(values)?;
            let mut started = Started::zeroed();
            StartedWords::read(&mut started, &data[1..1 + StartedWords::LEN]).map_err(bad)?;
            c.set_state(Some(started.state), started.output);
            Some(c)
        }
        other => {
            return Err(ModelError::Error(format!(
                "controller state tag {other}, expected 0, 1 or 2"
            )));
        }
    };
    Ok((controller, reported))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_is_the_saved_format() {
        // The format of saved states: 316 words, these fields at these
        // offsets. A change here is a change of the FMU state format (250
        // words before the sustained-saturation report added its one, the
        // thruster health its 35 and then its window 1, the observer's
        // innovation schedule 28, and the implausible-force report its one,
        // the band that follows the noise 56 and the unmodelled-lag estimate
        // 14; a state of an older format is
        // refused by its length).
        assert_eq!(STATE_LEN, 386);
        let expected: &[(&str, usize)] = &[
            ("x1_hat", 1),
            ("x2_hat", 15),
            ("x3_hat", 29),
            ("alpha", 43),
            ("v", 57),
            ("xi_d", 71),
            ("zeta_d", 85),
            ("zeta_d_dot", 99),
            ("reference u_min", 113),
            ("allocator u_min", 119),
            ("tau_applied", 125),
            ("tau_applied_previous", 139),
            ("gated-sample count", 153),
            ("sent[0]", 154),
            ("sent[1]", 169),
            ("output delay", 184),
            ("u_sta_sent", 185),
            ("tau_thr", 199),
            ("tau_q", 206),
            ("tau", 214),
            ("sigma", 228),
            ("reference s2_min", 242),
            ("reference damping", 243),
            ("allocation s2_min", 244),
            ("allocation damping", 245),
            ("saturated", 246),
            ("thruster effectiveness", 247),
            ("thrusters failed", 254),
            ("health fit n", 261),
            ("health fit d", 268),
            ("health expected thrust", 275),
            ("health fit window", 282),
            ("health lag departure", 283),
            ("health lag rate", 290),
            ("observer innovation", 297),
            ("observer innovation spread", 311),
            ("observer innovation previous", 325),
            ("observer innovation sample", 339),
            ("observer noise", 353),
            ("observer quickening", 367),
            ("ik_damped", 381),
            ("alloc_damped", 382),
            ("saturated reported", 383),
            ("implausible measured forces reported", 384),
            ("saturated for", 385),
        ];
        let mut offset = 1;
        let fields = StartedWords::FIELDS.iter().chain(ReportedWords::FIELDS);
        let actual: Vec<(&str, usize)> = fields
            .map(|&(name, len)| {
                let at = offset;
                offset += len;
                (name, at)
            })
            .collect();
        assert_eq!(actual, expected);
        assert_eq!(offset, STATE_LEN);
    }

    #[test]
    fn words_round_trip_and_counts_are_checked() {
        let mut s = Started::zeroed();
        s.state.observer.x2_hat[3] = 0.25;
        s.state.gated = 3;
        s.state.delay = 1;
        s.state.sent[1][14] = -7.5;
        s.output.allocation_status.saturated = true;
        s.output.reference_status.damping = 1e-3;
        let mut w = Vec::new();
        StartedWords::write(&s, &mut w);
        assert_eq!(w.len(), StartedWords::LEN);
        let mut back = Started::zeroed();
        StartedWords::read(&mut back, &w).unwrap();
        assert_eq!(back, s);
        // Counts outside their range, or not integral, are refused by name.
        for (offset, value, message) in [
            (
                152,
                2.5,
                "gated-sample count 2.5, expected an integer in 0..=1000",
            ),
            (
                152,
                1001.0,
                "gated-sample count 1001, expected an integer in 0..=1000",
            ),
            (183, 2.0, "output delay 2, expected an integer in 0..=1"),
            (183, -1.0, "output delay -1, expected an integer in 0..=1"),
        ] {
            let mut bad = w.clone();
            bad[offset] = value;
            let e = StartedWords::read(&mut Started::zeroed(), &bad).unwrap_err();
            assert_eq!(e, message);
        }
    }
}
