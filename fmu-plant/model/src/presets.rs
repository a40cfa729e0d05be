//! Named sensor presets of the plant (fmu-plant/README.md, "Sensor grades") as FMU parameter
//! values, for masters and study files, as the controller's presets are: the Rust
//! [`SensorParams`] of [`Preset::sensor`] are the one source, the parameters are what they
//! change from the FMU's own defaults, read back through the variable table.

pub use fmi2_export::instance::ParameterValue;
use fmi2_export::instance::{changed_parameters, start_values};
use fmi2_export::{Model, Values};

use crate::PlantModel;
use crate::sensor::SensorParams;

/// A named preset of the plant's sensor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// A DVL-aided INS with a navigation-grade (fibre-optic gyro) motion sensor and 14-bit
    /// joint encoders.
    NavigationGrade,
    /// A MEMS AHRS-based navigation and 12-bit joint encoders.
    Mems,
}

/// Quantum of an n-bit absolute encoder over one turn: 2 pi / 2^n [rad].
pub fn encoder_quantum(bits: u32) -> f64 {
    std::f64::consts::TAU / f64::from(1u32 << bits)
}

/// The sensor of a grade: white noise of `position` [m] on x y z, `attitude` [rad] on roll and
/// pitch, `heading` [rad] on yaw, `joint` [rad] on the joints, joints quantised to `bits`, the
/// pose (xi[1..6]) held at `pose_rate` [Hz] and the joints sampled every step, `latency` [s].
fn grade(
    position: f64,
    attitude: f64,
    heading: f64,
    (joint, bits): (f64, u32),
    pose_rate: f64,
    latency: f64,
) -> SensorParams {
    let mut p = SensorParams::none();
    p.noise_std[..3].fill(position);
    p.noise_std[3..5].fill(attitude);
    p.noise_std[5] = heading;
    p.noise_std[6..].fill(joint);
    p.quantum[6..].fill(encoder_quantum(bits));
    p.sample_period[..6].fill(1.0 / pose_rate);
    p.latency = latency;
    p
}

impl Preset {
    pub const ALL: [Preset; 2] = [Preset::NavigationGrade, Preset::Mems];

    /// The name masters and study files use.
    pub fn name(self) -> &'static str {
        match self {
            Preset::NavigationGrade => "navigation-grade",
            Preset::Mems => "mems",
        }
    }

    pub fn from_name(name: &str) -> Option<Preset> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// One line on what the preset is.
    pub fn description(self) -> &'static str {
        match self {
            Preset::NavigationGrade => {
                "plant sensor of a DVL-aided INS with a navigation-grade motion sensor: 1 mm (x y z), \
                 5e-4 rad roll/pitch, 1e-3 rad heading, pose held at 100 Hz, 14-bit joint encoders \
                 (3.8e-4 rad) + 1e-4 rad, 10 ms latency (fmu-plant/README.md, \"Sensor grades\")"
            }
            Preset::Mems => {
                "plant sensor of a MEMS AHRS: 1 cm (x y z), 3.5e-3 rad roll/pitch, 1.7e-2 rad heading, \
                 pose held at 50 Hz, 12-bit joint encoders (1.5e-3 rad), 20 ms latency \
                 (fmu-plant/README.md, \"Sensor grades\")"
            }
        }
    }

    /// The preset's sensor parameters (the seed 0, no bias, dropout or drift).
    pub fn sensor(self) -> SensorParams {
        match self {
            Preset::NavigationGrade => grade(1e-3, 5e-4, 1e-3, (1e-4, 14), 100.0, 0.01),
            Preset::Mems => grade(1e-2, 3.5e-3, 1.7e-2, (0.0, 12), 50.0, 0.02),
        }
    }

    /// The FMU values `base` with the preset's sensor parameters.
    pub fn values(self, base: &Values) -> Values {
        let mut v = base.clone();
        self.sensor().write(&mut v);
        v
    }

    /// The FMU parameters (name, value) the preset changes from the FMU's defaults, in the
    /// variable table's order.
    pub fn parameters(self) -> Vec<(&'static str, ParameterValue)> {
        let info = PlantModel::info();
        let defaults = start_values(info);
        changed_parameters(info, &defaults, &self.values(&defaults))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_presets_are_valid_and_name_their_parameters() {
        assert!((encoder_quantum(14) - 3.835e-4).abs() < 1e-7);
        assert!((encoder_quantum(12) - 1.534e-3).abs() < 1e-6);
        for p in Preset::ALL {
            p.sensor().check().unwrap();
            assert_eq!(Preset::from_name(p.name()), Some(p));
            let values = p.values(&start_values(PlantModel::info()));
            assert_eq!(SensorParams::from_values(&values), p.sensor());
        }
        let nav = Preset::NavigationGrade.parameters();
        // 14 noise, 8 quanta, 6 periods, the latency.
        assert_eq!(nav.len(), 29);
        assert_eq!(nav[0], ("xi_noise_std[1]", ParameterValue::Real(1e-3)));
        assert_eq!(nav[28], ("xi_latency", ParameterValue::Real(0.01)));
        let mems = Preset::Mems.parameters();
        // No white noise on the joints: 6 noise, 8 quanta, 6 periods, the latency.
        assert_eq!(mems.len(), 21);
        assert!(mems.contains(&("xi_sample_period[6]", ParameterValue::Real(0.02))));
        assert!(mems.contains(&("xi_noise_std[6]", ParameterValue::Real(1.7e-2))));
        assert_eq!(Preset::from_name("paper"), None);
    }
}
