//! Named settings presets (fmu-controller/README.md, "Measurement noise" and
//! "Settings for the real robot") as FMU parameter values, for masters and
//! study files: the Rust constructors [`ControllerSettings::for_the_real_robot`]
//! and [`ControllerSettings::for_noisy_measurements`] are the one source; the
//! parameters are what they change from the FMU's own defaults, read back
//! through the variable table, so a preset cannot drift from the settings
//! the closed-loop tests run.

use crate::controller::ControllerSettings;
use crate::model::ControllerModel;
use crate::settings::{settings_from, values_of};
pub use fmi2_export::instance::ParameterValue;
use fmi2_export::instance::{changed_parameters, start_values};
use fmi2_export::{Model, Values};

/// A named preset of the controller's settings.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// [`ControllerSettings::for_the_real_robot`].
    RealRobot,
    /// [`ControllerSettings::for_noisy_measurements`].
    NoisyMeasurements,
    /// [`ControllerSettings::for_real_sensors`].
    RealSensors,
}

impl Preset {
    pub const ALL: [Preset; 3] = [
        Preset::RealRobot,
        Preset::NoisyMeasurements,
        Preset::RealSensors,
    ];

    /// The name masters and study files use.
    pub fn name(self) -> &'static str {
        match self {
            Preset::RealRobot => "real-robot",
            Preset::NoisyMeasurements => "noisy-measurements",
            Preset::RealSensors => "real-sensors",
        }
    }

    pub fn from_name(name: &str) -> Option<Preset> {
        Self::ALL.into_iter().find(|p| p.name() == name)
    }

    /// One line on what the preset is for.
    pub fn description(self) -> &'static str {
        match self {
            Preset::RealRobot => {
                "thruster lag, currents, large set-points and actuator limits: the STA bandwidth-limited, alpha \
                 held and v bled under saturation, a slower CLIK with a lighter base and the levelling and unloading on \
                 (fmu-controller/README.md, \"Settings for the real robot\")"
            }
            Preset::NoisyMeasurements => {
                "measured xi with white noise of 1e-4 to 1e-3: the observer's linear band and the STA \
                 bandwidth-limited (fmu-controller/README.md, \"Measurement noise\")"
            }
            Preset::RealSensors => {
                "the real-robot settings for a navigation-grade sensor suite (the plant preset \
                 navigation-grade: noise, held samples, latency): the observer given the model's dynamics, its \
                 linear band at 0.4 / 0.8 rad/s with binomial gains, the STA limited to 3 rad/s, both quickened \
                 towards the paper's observer and the real-robot STA where the measured noise is below the \
                 design (fmu-controller/README.md, \"Real sensors\")"
            }
        }
    }

    /// The preset applied to `settings`.
    pub fn apply(self, settings: ControllerSettings) -> ControllerSettings {
        match self {
            Preset::RealRobot => settings.for_the_real_robot(),
            Preset::NoisyMeasurements => settings.for_noisy_measurements(),
            Preset::RealSensors => settings.for_real_sensors(),
        }
    }

    /// The FMU values `base` (a full set, e.g. the start values) with the
    /// preset applied to the settings they hold; inputs are kept.
    pub fn values(self, base: &Values) -> Values {
        values_of(&self.apply(settings_from(base)), base)
    }

    /// The FMU parameters (name, value) the preset changes from the FMU's
    /// defaults, in the variable table's order.
    pub fn parameters(self) -> Vec<(&'static str, ParameterValue)> {
        let info = ControllerModel::info();
        let defaults = start_values(info);
        changed_parameters(info, &defaults, &self.values(&defaults))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_of_inverts_settings_from() {
        // At the defaults, and for every preset: what a master sets is what
        // the Rust constructors give.
        let info = ControllerModel::info();
        let defaults = start_values(info);
        let s0 = settings_from(&defaults);
        assert_eq!(values_of(&s0, &defaults), defaults);
        for p in Preset::ALL {
            let s = p.apply(s0.clone());
            assert_eq!(settings_from(&values_of(&s, &defaults)), s, "{p:?}");
        }
    }

    #[test]
    fn the_presets_name_their_parameters() {
        let real: Vec<_> = Preset::RealRobot.parameters();
        let names: Vec<_> = real.iter().map(|p| p.0).collect();
        assert_eq!(
            names,
            [
                "ik_weight_base_linear",
                "ik_max_speed",
                "ik_max_rate",
                "sta_bandwidth",
                "ik_level_gain",
                "ik_unload_gain",
                "anti_windup",
                "thruster_fault_detection"
            ]
        );
        // real-sensors: the real-robot values but the STA bandwidth, plus
        // L, the observer's bandwidths and its model terms.
        let sensors = Preset::RealSensors.parameters();
        // (observer_innovation_time keeps its default 0.5 s.)
        assert_eq!(sensors.len(), 8 + 14 + 14 + 14 + 14 + 1 + 1);
        for p in &real {
            if p.0 != "sta_bandwidth" {
                assert!(sensors.contains(p), "{p:?}");
            }
        }
        assert!(sensors.contains(&("sta_bandwidth", ParameterValue::Real(3.0))));
        assert!(sensors.contains(&("observer_model", ParameterValue::Boolean(true))));
        assert!(sensors.contains(&("observer_bandwidth[1]", ParameterValue::Real(0.4))));
        assert!(sensors.contains(&("observer_bandwidth[14]", ParameterValue::Real(0.8))));
        assert!(sensors.contains(&("L[7]", ParameterValue::Real(0.5933))));
        assert!(real.contains(&("anti_windup", ParameterValue::Integer(2))));
        let noisy = Preset::NoisyMeasurements.parameters();
        assert_eq!(noisy.len(), 15);
        assert_eq!(
            noisy[0],
            ("observer_bandwidth[1]", ParameterValue::Real(5.0))
        );
        assert_eq!(noisy[14], ("sta_bandwidth", ParameterValue::Real(4.0)));
        for p in Preset::ALL {
            assert_eq!(Preset::from_name(p.name()), Some(p));
        }
        assert_eq!(Preset::from_name("paper"), None);
    }
}
