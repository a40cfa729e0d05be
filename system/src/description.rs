//! The system as data: components with their connectors and start values,
//! connections, and the default experiment; [`tracking_system`] builds it
//! from the tables and a scenario.

use crate::scenario::Scenario;
use crate::table::{self, COMPONENTS, Measurement, array_names, observed};
use crate::{CONTROLLER, PLANT, SYSTEM_NAME};

/// Kind of an SSD connector; for FMI 2.0 it equals the variable's causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
}

impl ConnectorKind {
    pub fn as_str(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
}

/// A start value of a parameter binding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamValue {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The value as a user writes it: `0.35`, `1e-5`, `0.0` (Real), `3`, `true`.
impl std::fmt::Display for ParamValue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.xml().1)
    }
}

impl ParamValue {
    /// (element name in ssv/OSP files, value text).
    pub(crate) fn xml(self) -> (&'static str, String) {
        match self {
            ParamValue::Real(x) => ("Real", xml_real(x)),
            ParamValue::Integer(i) => ("Integer", i.to_string()),
            ParamValue::Boolean(b) => ("Boolean", b.to_string()),
        }
    }
}

/// One FMU instance of the system.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Instance name (`plant`, `controller`).
    pub name: String,
    /// Path of the FMU inside the SSP (`resources/<id>.fmu`).
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Start values applied before initialisation: (variable, value).
    pub parameters: Vec<(String, ParamValue)>,
}

/// A directed connection: output `start_element.start_connector` drives input
/// `end_element.end_connector`.
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
}

/// Everything the system files say.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemDescription {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub start_time: f64,
    pub stop_time: f64,
    /// Communication step (the OSP annotation's baseStepSize) [s].
    pub step_size: f64,
}

impl SystemDescription {
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

/// Builds the tracking system from the connection table, the observed
/// outputs and `scenario`: the default system, whose controller measures the
/// true xi ([`Measurement::True`]).
pub fn tracking_system(scenario: &Scenario) -> SystemDescription {
    tracking_system_with(scenario, Measurement::True)
}

/// The name of the system (SSD `name`) with measurement `m`: `aiauv_tracking`,
/// `aiauv_tracking_sensed`.
pub fn system_name(m: Measurement) -> String {
    match m {
        Measurement::True => SYSTEM_NAME.to_string(),
        Measurement::Sensed => format!("{SYSTEM_NAME}_sensed"),
    }
}

/// [`tracking_system`] with the controller's measurement `xi` taken from the
/// plant output of `m` (the same table, scenario and parameter values
/// otherwise).
pub fn tracking_system_with(scenario: &Scenario, m: Measurement) -> SystemDescription {
    let mut components: Vec<Component> = COMPONENTS
        .iter()
        .map(|(name, id)| Component {
            name: name.to_string(),
            source: format!("resources/{id}.fmu"),
            connectors: Vec::new(),
            parameters: Vec::new(),
        })
        .collect();
    let mut connections = Vec::new();
    let find = |cs: &mut Vec<Component>, name: &str| -> usize {
        cs.iter()
            .position(|c| c.name == name)
            .expect("element of the tables is a component")
    };

    for (from, out, to, inp, n) in table::connections(m) {
        let (i_from, i_to) = (find(&mut components, from), find(&mut components, to));
        for (o, i) in array_names(out, n).into_iter().zip(array_names(inp, n)) {
            components[i_from].connectors.push(Connector {
                name: o.clone(),
                kind: ConnectorKind::Output,
            });
            components[i_to].connectors.push(Connector {
                name: i.clone(),
                kind: ConnectorKind::Input,
            });
            connections.push(Connection {
                start_element: from.to_string(),
                start_connector: o,
                end_element: to.to_string(),
                end_connector: i,
            });
        }
    }
    for (element, out, n) in observed(m) {
        let i = find(&mut components, element);
        for o in array_names(out, n) {
            components[i].connectors.push(Connector {
                name: o,
                kind: ConnectorKind::Output,
            });
        }
    }

    // Parameter values of the scenario.
    let plant = find(&mut components, PLANT);
    for (name, v) in array_names("xi0", 14).into_iter().zip(scenario.xi0) {
        components[plant].connectors.push(Connector {
            name: name.clone(),
            kind: ConnectorKind::Parameter,
        });
        components[plant]
            .parameters
            .push((name, ParamValue::Real(v)));
    }
    let controller = find(&mut components, CONTROLLER);
    let (p_sp, e_sp) = scenario.ee_setpoint();
    let c = &mut components[controller];
    for (name, v) in array_names("ee_setpoint_position", 3).into_iter().zip(p_sp) {
        c.parameters.push((name, ParamValue::Real(v)));
    }
    for (name, v) in array_names("ee_setpoint_euler", 3).into_iter().zip(e_sp) {
        c.parameters.push((name, ParamValue::Real(v)));
    }
    for (name, v) in array_names("xi", 14).into_iter().zip(scenario.xi0) {
        c.parameters.push((name, ParamValue::Real(v)));
    }
    // The observer takes the applied forces from the connections above, and
    // the controller recognises from them whether the master applies its
    // output at once (Gauss-Seidel, controller first) or one step later
    // (Jacobi), so the same file serves both kinds of master.
    c.parameters
        .push(("observer_force_source".to_string(), ParamValue::Integer(1)));
    c.parameters
        .push(("output_delay_steps".to_string(), ParamValue::Integer(-1)));
    // Not bound: the controller's `thruster_time_constant` (default 0, ideal
    // thrusters). A scenario whose plant has a thruster lag (the plant's
    // `thruster_time_constant` > 0) should bind the controller's to the same
    // value (a factor 2 off either way still settles; without it a lag beyond
    // ~2 ms never settles): fmu-controller/README.md, "Thruster lag". The
    // default scenario's plant has no lag.

    SystemDescription {
        name: system_name(m),
        components,
        connections,
        start_time: 0.0,
        stop_time: scenario.stop_time,
        step_size: scenario.step_size,
    }
}

/// xs:double text that parses back to the same f64 ("0.0", "0.35", "1e-5").
pub fn xml_real(x: f64) -> String {
    format!("{x:?}")
}

/// The FMU file name of an SSP component source (`resources/x.fmu` -> `x.fmu`).
pub fn source_file_name(source: &str) -> &str {
    source.rsplit('/').next().unwrap_or(source)
}
