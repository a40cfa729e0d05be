// A damped mass-spring oscillator, m x'' + c x' + k x = F, as the export
// layer's test model: parameters (fixed and tunable), an input, continuous
// outputs, a calculated parameter, Integer and Boolean variables, internal
// state, log messages, and a `fault` input that makes the next step discard,
// fail or panic after it has already advanced its state (so rollback is
// observable). Integrated with RK4 (or explicit Euler) at the fixed internal
// step `h_int`, subdividing each communication step.
//
// Included (not a module) by the tests that need it.

use std::sync::OnceLock;

use fmi2_export::units::si;
use fmi2_export::{
    Capabilities, Causality, DefaultExperiment, Initial, Log, Model, ModelError, ModelInfo,
    Severity, Values, VarType, Variability, Variable,
};

pub mod vr {
    pub const K: u32 = 0;
    pub const C: u32 = 1;
    pub const M: u32 = 2;
    pub const X0: u32 = 3;
    pub const V0: u32 = 4;
    pub const H_INT: u32 = 5;
    pub const F: u32 = 6;
    pub const X: u32 = 7;
    pub const V: u32 = 8;
    pub const ENERGY: u32 = 9;
    pub const OMEGA_N: u32 = 10;
    pub const X_PEAK: u32 = 11;
    pub const PERIOD: u32 = 12;
    pub const N_REAL: usize = 13;
    // Integer
    pub const FAULT: u32 = 0;
    pub const STEPS: u32 = 1;
    // Boolean
    pub const RK4: u32 = 0;
    pub const AT_REST: u32 = 1;
}

pub const FAULT_DISCARD: i32 = 1;
pub const FAULT_ERROR: i32 = 2;
pub const FAULT_PANIC: i32 = 3;

#[allow(clippy::too_many_arguments)]
fn real(
    name: &str,
    vr: u32,
    description: &str,
    causality: Causality,
    variability: Variability,
    initial: Option<Initial>,
    start: Option<f64>,
    unit: &'static str,
    min: Option<f64>,
) -> Variable {
    Variable {
        name: name.into(),
        value_reference: vr,
        description: description.into(),
        causality,
        variability,
        initial,
        var_type: VarType::Real {
            start,
            unit: Some(unit),
            min,
            max: None,
        },
    }
}

pub fn oscillator_info() -> ModelInfo {
    use Causality::*;
    use Variability::*;
    let variables = vec![
        real(
            "k",
            vr::K,
            "spring stiffness",
            Parameter,
            Fixed,
            None,
            Some(4.0),
            "N/m",
            Some(0.0),
        ),
        real(
            "c",
            vr::C,
            "damping coefficient",
            Parameter,
            Tunable,
            None,
            Some(0.0),
            "N.s/m",
            Some(0.0),
        ),
        real(
            "m",
            vr::M,
            "mass",
            Parameter,
            Fixed,
            None,
            Some(1.0),
            "kg",
            Some(1e-6),
        ),
        real(
            "x0",
            vr::X0,
            "initial position",
            Parameter,
            Fixed,
            None,
            Some(1.0),
            "m",
            None,
        ),
        real(
            "v0",
            vr::V0,
            "initial velocity",
            Parameter,
            Fixed,
            None,
            Some(0.0),
            "m/s",
            None,
        ),
        real(
            "h_int",
            vr::H_INT,
            "internal integration step",
            Parameter,
            Fixed,
            None,
            Some(1e-3),
            "s",
            Some(1e-9),
        ),
        real(
            "F",
            vr::F,
            "external force",
            Input,
            Continuous,
            None,
            Some(0.0),
            "N",
            None,
        ),
        real(
            "x",
            vr::X,
            "position",
            Output,
            Continuous,
            None,
            None,
            "m",
            None,
        ),
        real(
            "v",
            vr::V,
            "velocity",
            Output,
            Continuous,
            None,
            None,
            "m/s",
            None,
        ),
        real(
            "energy",
            vr::ENERGY,
            "kinetic plus spring energy",
            Output,
            Continuous,
            None,
            None,
            "J",
            None,
        ),
        real(
            "omega_n",
            vr::OMEGA_N,
            "natural angular frequency sqrt(k/m)",
            CalculatedParameter,
            Fixed,
            None,
            None,
            "rad/s",
            None,
        ),
        real(
            "x_peak",
            vr::X_PEAK,
            "largest |x| so far",
            Output,
            Continuous,
            Some(Initial::Exact),
            Some(0.0),
            "m",
            None,
        ),
        real(
            "period",
            vr::PERIOD,
            "natural period 2 pi / omega_n",
            CalculatedParameter,
            Fixed,
            Some(Initial::Approx),
            Some(3.0),
            "s",
            None,
        ),
        Variable {
            name: "fault".into(),
            value_reference: vr::FAULT,
            description: "test hook: 1 discards, 2 fails, 3 panics in the next step".into(),
            causality: Input,
            variability: Discrete,
            initial: None,
            var_type: VarType::Integer {
                start: Some(0),
                min: Some(0),
                max: Some(3),
            },
        },
        Variable {
            name: "steps".into(),
            value_reference: vr::STEPS,
            description: "internal integration steps taken".into(),
            causality: Output,
            variability: Discrete,
            initial: None,
            var_type: VarType::Integer {
                start: None,
                min: None,
                max: None,
            },
        },
        Variable {
            name: "rk4".into(),
            value_reference: vr::RK4,
            description: "integrate with RK4 (false: explicit Euler)".into(),
            causality: Parameter,
            variability: Fixed,
            initial: None,
            var_type: VarType::Boolean { start: Some(true) },
        },
        Variable {
            name: "at_rest".into(),
            value_reference: vr::AT_REST,
            description: "x and v are both zero".into(),
            causality: Output,
            variability: Discrete,
            initial: None,
            var_type: VarType::Boolean { start: None },
        },
    ];
    ModelInfo {
        model_name: "Oscillator",
        model_identifier: "fmi2_test_oscillator",
        description: "Damped mass-spring oscillator: the export layer's test model",
        author: "AIAUV co-simulation team",
        version: "1.0",
        copyright: "none",
        license: "MIT OR Apache-2.0",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 0.01,
        },
        units: vec![
            si("N/m", 1, 0, -2, 0),
            si("N.s/m", 1, 0, -1, 0),
            si("kg", 1, 0, 0, 0),
            si("m", 0, 1, 0, 0),
            si("m/s", 0, 1, -1, 0),
            si("s", 0, 0, 1, 0),
            si("N", 1, 1, -2, 0),
            si("J", 1, 2, -2, 0),
            si("rad/s", 0, 0, -1, 1),
        ],
        log_categories: vec![("logSteps", "One message per communication step")],
        capabilities: Capabilities {
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
        },
        variables,
        fmi3: Default::default(),
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Oscillator {
    initialized: bool,
    x: f64,
    v: f64,
    x_peak: f64,
    steps: i64,
    k: f64,
    m: f64,
    h_int: f64,
    rk4: bool,
}

impl Oscillator {
    fn read_parameters(&mut self, values: &Values) {
        let r = &values.real;
        self.k = r[vr::K as usize];
        self.m = r[vr::M as usize];
        self.h_int = r[vr::H_INT as usize];
        self.rk4 = values.boolean[vr::RK4 as usize];
    }

    fn write_outputs(&self, values: &mut Values) {
        let r = &mut values.real;
        let omega = (self.k / self.m).sqrt();
        r[vr::X as usize] = self.x;
        r[vr::V as usize] = self.v;
        r[vr::ENERGY as usize] = 0.5 * self.m * self.v * self.v + 0.5 * self.k * self.x * self.x;
        r[vr::OMEGA_N as usize] = omega;
        r[vr::PERIOD as usize] = 2.0 * std::f64::consts::PI / omega;
        r[vr::X_PEAK as usize] = self.x_peak;
        values.integer[vr::STEPS as usize] = self.steps as i32;
        values.boolean[vr::AT_REST as usize] = self.x == 0.0 && self.v == 0.0;
    }

    fn accel(&self, x: f64, v: f64, c: f64, f: f64) -> f64 {
        (f - c * v - self.k * x) / self.m
    }
}

impl Model for Oscillator {
    fn info() -> &'static ModelInfo {
        static INFO: OnceLock<ModelInfo> = OnceLock::new();
        INFO.get_or_init(oscillator_info)
    }

    fn new() -> Self {
        Oscillator {
            initialized: false,
            x: 0.0,
            v: 0.0,
            x_peak: 0.0,
            steps: 0,
            k: 0.0,
            m: 1.0,
            h_int: 1e-3,
            rk4: true,
        }
    }

    fn exit_initialization(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        self.read_parameters(values);
        if !(self.m > 0.0 && self.h_int > 0.0) {
            return Err(ModelError::Error(format!(
                "m and h_int must be > 0, got {} and {}",
                self.m, self.h_int
            )));
        }
        self.x = values.real[vr::X0 as usize];
        self.v = values.real[vr::V0 as usize];
        self.x_peak = values.real[vr::X_PEAK as usize].max(self.x.abs());
        self.initialized = true;
        log.log(
            Severity::Info,
            "logSteps",
            format_args!("initialised at x = {}, v = {}", self.x, self.v),
        );
        self.write_outputs(values);
        Ok(())
    }

    fn calculate_values(
        &mut self,
        values: &mut Values,
        _log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        if !self.initialized {
            // Initialization mode: the outputs follow the initial conditions.
            self.read_parameters(values);
            self.x = values.real[vr::X0 as usize];
            self.v = values.real[vr::V0 as usize];
            self.x_peak = values.real[vr::X_PEAK as usize];
        }
        self.write_outputs(values);
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError> {
        let c = values.real[vr::C as usize];
        let f = values.real[vr::F as usize];
        let n = (h / self.h_int).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let (x, v) = (self.x, self.v);
            if self.rk4 {
                let (k1x, k1v) = (v, self.accel(x, v, c, f));
                let (k2x, k2v) = (
                    v + 0.5 * dt * k1v,
                    self.accel(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v, c, f),
                );
                let (k3x, k3v) = (
                    v + 0.5 * dt * k2v,
                    self.accel(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v, c, f),
                );
                let (k4x, k4v) = (v + dt * k3v, self.accel(x + dt * k3x, v + dt * k3v, c, f));
                self.x = x + dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
                self.v = v + dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            } else {
                self.x = x + dt * v;
                self.v = v + dt * self.accel(x, v, c, f);
            }
            self.x_peak = self.x_peak.max(self.x.abs());
            self.steps += 1;
        }
        // Faults strike after the state has advanced, so only a rollback by the
        // export layer can hide the partial step.
        self.write_outputs(values);
        match values.integer[vr::FAULT as usize] {
            FAULT_DISCARD => {
                return Err(ModelError::Discard(
                    "fault input asks to discard (e.g. step too large)".into(),
                ));
            }
            FAULT_ERROR => {
                return Err(ModelError::Error(
                    "fault input asks to fail (e.g. state diverged)".into(),
                ));
            }
            FAULT_PANIC => panic!("fault input asks to panic (a bug in the model)"),
            _ => {}
        }
        log.log(
            Severity::Info,
            "logSteps",
            format_args!("t = {t} -> {}: {n} substeps", t + h),
        );
        Ok(())
    }

    fn serialize_state(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&[
            f64::from(u8::from(self.initialized)),
            self.x,
            self.v,
            self.x_peak,
            self.steps as f64,
        ]);
    }

    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError> {
        let [init, x, v, x_peak, steps] = data else {
            return Err(ModelError::Error(format!(
                "expected 5 state words, got {}",
                data.len()
            )));
        };
        self.read_parameters(values);
        self.initialized = *init != 0.0;
        self.x = *x;
        self.v = *v;
        self.x_peak = *x_peak;
        self.steps = *steps as i64;
        Ok(())
    }
}
