//! The tracking system in one place: which FMU variables are connected, which
//! outputs are worth observing, the scenario's parameter values, and the two
//! system files generated from them (SSP 1.0 `SystemStructure.ssd`, zipped with
//! the FMUs into `aiauv_tracking.ssp`, and libcosim's `OspSystemStructure.xml`).
//!
//! Nothing here is kept by hand: [`tracking_system`] builds a
//! [`SystemDescription`] from [`CONNECTIONS`], [`OBSERVED`] and
//! [`Scenario::default`], and [`ssd_xml`] / [`osp_xml`] render it with
//! quick-xml. The master itself reads the connections back from the `.ssd`
//! ([`crate::ssd::parse_ssd`]), so the file every master uses is the one the
//! Rust master is tested with.
//!
//! Choices made for the masters this project is run in (see `fmi.md`):
//! - literal `ssd:`/`ssc:`/`ssv:`/`osp:` prefixes (libcosim's SSP parser matches
//!   element names, not namespaces);
//! - the default experiment carries the OSP annotation
//!   `osp:Algorithm/osp:FixedStepAlgorithm baseStepSize`, which libcosim needs to
//!   choose its step;
//! - parameter values are inline `ssv:ParameterSet`s in each component's
//!   `ParameterBindings` (libcosim and fmpy both read them there);
//! - only connected inputs are declared as connectors: fmpy's `simulate_ssp`
//!   writes every declared input connector before each step (0.0 when nothing
//!   drives it), so the controller's set-point inputs are bound as start values
//!   but not declared;
//! - the controller's measurement inputs `xi[i]` get the plant's initial state
//!   as start values, so a master that does not propagate outputs during
//!   initialisation still hands the controller the right first configuration;
//! - no date or time in either file: regenerating them gives the same bytes.

use std::fmt::Write as _;
use std::io::{self, Write as _};
use std::path::{Path, PathBuf};

use aiauv_dynamics::kinematics::{euler_from_quaternion, quaternion_from_euler};
use aiauv_dynamics::{Config, Joints, Params, Robot};
use nalgebra::Vector3;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesText, Event};

/// Instance name of the plant FMU in the system files.
pub const PLANT: &str = "plant";
/// Instance name of the controller FMU in the system files.
pub const CONTROLLER: &str = "controller";
/// modelIdentifier of the plant FMU (`aiauv_plant.fmu`).
pub const PLANT_ID: &str = "aiauv_plant";
/// modelIdentifier of the controller FMU (`aiauv_controller.fmu`).
pub const CONTROLLER_ID: &str = "aiauv_controller";

/// Name of the SSP archive written beside the FMUs.
pub const SSP_FILE: &str = "aiauv_tracking.ssp";
/// Name of libcosim's system file written beside the FMUs.
pub const OSP_FILE: &str = "OspSystemStructure.xml";
/// Name of the system (SSD `name`, and the SSP's system element).
pub const SYSTEM_NAME: &str = "aiauv_tracking";

/// The components: (instance name, modelIdentifier). The order is the Rust
/// master's Gauss-Seidel stepping order (see `cosim`): the controller first,
/// so that it samples xi(t) and its command acts on the plant over the same
/// step. Jacobi masters ignore the order.
pub const COMPONENTS: [(&str, &str); 2] = [(CONTROLLER, CONTROLLER_ID), (PLANT, PLANT_ID)];

/// THE connection table: (start element, start array, end element, end array,
/// length). Array `a` of length `n` stands for the FMI structured names
/// `a[1]` .. `a[n]`, connected element by element.
pub const CONNECTIONS: [(&str, &str, &str, &str, usize); 5] = [
    // The controller measures the configuration xi = [eta1; eta2; q] (eq. 4);
    // velocities are not measured (the observer of eqs. 10-11 estimates them).
    (PLANT, "xi", CONTROLLER, "xi", 14),
    // The forces the plant applied over the last step, for the observer's
    // J M^-1 tau of eq. (10): with them (and observer_force_source = 1) the
    // observer is right in a Jacobi master, where the plant applies each
    // command one step later than in a Gauss-Seidel one.
    (PLANT, "thrust_applied", CONTROLLER, "thrust_measured", 7),
    (PLANT, "tau_q_applied", CONTROLLER, "tau_q_measured", 8),
    // Thruster forces and joint torques of eq. (2).
    (CONTROLLER, "tau_thr", PLANT, "tau_thr", 7),
    (CONTROLLER, "tau_q", PLANT, "tau_q", 8),
];

/// Outputs declared as connectors (beyond the connected ones) so that every
/// master can record them: (element, array, length, with the index range).
pub const OBSERVED: [(&str, &str, usize); 8] = [
    (PLANT, "zeta", 14),
    (PLANT, "ee_position", 3),
    (PLANT, "ee_euler", 3),
    (CONTROLLER, "xi_d", 14),
    (CONTROLLER, "zeta_d", 14),
    (CONTROLLER, "sigma", 14),
    (CONTROLLER, "alpha", 14),
    (CONTROLLER, "ee_error", 6),
];

/// The element names `name[1]` .. `name[n]`.
pub fn array_names(name: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{name}[{i}]")).collect()
}

/// The default scenario: end-effector set-point regulation as in Section 4.2
/// of the paper (see master/README.md for why these numbers).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// Initial configuration xi0 = [x y z phi theta psi q1..q8] of the plant
    /// (at rest). The base starts at the NED origin, level, heading north; the
    /// joints are bent because the straight shape is singular for the
    /// end-effector's roll and surge from the joints alone.
    pub xi0: [f64; 14],
    /// Set-point minus initial end-effector position, in NED [m].
    pub ee_position_offset: [f64; 3],
    /// Set-point minus initial end-effector Euler angles (phi, theta, psi) [rad].
    pub ee_euler_offset: [f64; 3],
    /// Duration of the run [s].
    pub stop_time: f64,
    /// Communication step [s].
    pub step_size: f64,
}

impl Default for Scenario {
    fn default() -> Self {
        Scenario {
            xi0: [
                0.0, 0.0, 0.0, // base at the origin
                0.0, 0.0, 0.0, // level, heading north
                0.35, -0.25, 0.3, 0.25, -0.3, -0.2, 0.25, 0.2, // bent: 11..20 deg per joint
            ],
            ee_position_offset: [0.2, -0.15, 0.1],
            ee_euler_offset: [0.05, -0.05, 0.1],
            stop_time: 20.0,
            step_size: 1e-3,
        }
    }
}

/// Rounds to 1e-6 (m or rad): the set-point written into the system files
/// is then short and stable against last-bit changes of the kinematics code.
fn round_micro(x: f64) -> f64 {
    let r = (x * 1e6).round() / 1e6;
    if r == 0.0 { 0.0 } else { r }
}

impl Scenario {
    /// End-effector pose of xi0 with the plant's nominal geometry:
    /// (position NED [m], Euler angles [rad]).
    pub fn initial_ee_pose(&self) -> ([f64; 3], [f64; 3]) {
        let robot = Robot::new(&Params::default()).expect("the nominal parameters are valid");
        let x = &self.xi0;
        let c = Config {
            eta1: Vector3::new(x[0], x[1], x[2]),
            orientation: quaternion_from_euler(&Vector3::new(x[3], x[4], x[5])),
            q: Joints::from_column_slice(&x[6..14]),
        };
        let pose = robot.end_effector_pose(&c);
        let p = pose.translation.vector;
        let e = euler_from_quaternion(&pose.rotation, None);
        ([p.x, p.y, p.z], [e.x, e.y, e.z])
    }

    /// The end-effector set-point: initial pose plus the offsets, rounded to
    /// 1e-6. (position NED [m], Euler angles [rad]).
    pub fn ee_setpoint(&self) -> ([f64; 3], [f64; 3]) {
        let (p0, e0) = self.initial_ee_pose();
        let p = std::array::from_fn(|i| round_micro(p0[i] + self.ee_position_offset[i]));
        let e = std::array::from_fn(|i| round_micro(e0[i] + self.ee_euler_offset[i]));
        (p, e)
    }
}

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

impl ParamValue {
    /// (element name in ssv/OSP files, value text).
    fn xml(self) -> (&'static str, String) {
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
/// outputs and `scenario`.
pub fn tracking_system(scenario: &Scenario) -> SystemDescription {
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

    for (from, out, to, inp, n) in CONNECTIONS {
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
    for (element, out, n) in OBSERVED {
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

    SystemDescription {
        name: SYSTEM_NAME.to_string(),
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

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// Namespace of libcosim's SSP annotations.
pub const NS_OSP_SSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";
/// Namespace of OspSystemStructure.xml.
pub const NS_OSP_SYSTEM: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";
/// Annotation type libcosim looks for.
pub const OSP_ANNOTATION_TYPE: &str = "com.opensimulationplatform";

const GENERATOR: &str = concat!("aiauv-master ", env!("CARGO_PKG_VERSION"));

fn comment(w: &mut Writer<Vec<u8>>, text: &str) -> io::Result<()> {
    w.write_event(Event::Comment(BytesText::from_escaped(format!(" {text} "))))
}

/// The SSP 1.0 `SystemStructure.ssd` of `sys`.
pub fn ssd_xml(sys: &SystemDescription) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_ssd(&mut w, sys).expect("writing to a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

fn write_ssd(w: &mut Writer<Vec<u8>>, sys: &SystemDescription) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    comment(
        w,
        &format!(
            "Generated by {GENERATOR} from its connection table (master/src/system.rs); do not edit."
        ),
    )?;
    w.create_element("ssd:SystemStructureDescription")
        .with_attributes([
            ("xmlns:ssd", NS_SSD),
            ("xmlns:ssc", NS_SSC),
            ("xmlns:ssv", NS_SSV),
            ("xmlns:osp", NS_OSP_SSP),
            ("version", "1.0"),
            ("name", sys.name.as_str()),
            ("generationTool", GENERATOR),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:System")
                .with_attributes([
                    ("name", sys.name.as_str()),
                    (
                        "description",
                        "Eelume-class AIAUV plant and its super-twisting tracking controller (Borlaug, Pettersen, Gravdahl)",
                    ),
                ])
                .write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        for c in &sys.components {
                            write_component(w, c)?;
                        }
                        Ok(())
                    })?;
                    w.create_element("ssd:Connections").write_inner_content(|w| {
                        for c in &sys.connections {
                            w.create_element("ssd:Connection")
                                .with_attributes([
                                    ("startElement", c.start_element.as_str()),
                                    ("startConnector", c.start_connector.as_str()),
                                    ("endElement", c.end_element.as_str()),
                                    ("endConnector", c.end_connector.as_str()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
            let start = xml_real(sys.start_time);
            let stop = xml_real(sys.stop_time);
            let step = xml_real(sys.step_size);
            w.create_element("ssd:DefaultExperiment")
                .with_attributes([("startTime", start.as_str()), ("stopTime", stop.as_str())])
                .write_inner_content(|w| {
                    w.create_element("ssd:Annotations").write_inner_content(|w| {
                        w.create_element("ssc:Annotation")
                            .with_attribute(("type", OSP_ANNOTATION_TYPE))
                            .write_inner_content(|w| {
                                w.create_element("osp:Algorithm").write_inner_content(|w| {
                                    w.create_element("osp:FixedStepAlgorithm")
                                        .with_attribute(("baseStepSize", step.as_str()))
                                        .write_empty()?;
                                    Ok(())
                                })?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write_component(w: &mut Writer<Vec<u8>>, c: &Component) -> io::Result<()> {
    w.create_element("ssd:Component")
        .with_attributes([
            ("name", c.name.as_str()),
            ("type", "application/x-fmu-sharedlibrary"),
            ("source", c.source.as_str()),
        ])
        .write_inner_content(|w| {
            w.create_element("ssd:Connectors")
                .write_inner_content(|w| {
                    for k in &c.connectors {
                        w.create_element("ssd:Connector")
                            .with_attributes([("name", k.name.as_str()), ("kind", k.kind.as_str())])
                            .write_inner_content(|w| {
                                w.create_element("ssc:Real").write_empty()?;
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
            if !c.parameters.is_empty() {
                w.create_element("ssd:ParameterBindings")
                    .write_inner_content(|w| {
                        w.create_element("ssd:ParameterBinding")
                            .write_inner_content(|w| {
                                w.create_element("ssd:ParameterValues")
                                    .write_inner_content(|w| {
                                        w.create_element("ssv:ParameterSet")
                                            .with_attributes([
                                                ("version", "1.0"),
                                                ("name", "scenario"),
                                            ])
                                            .write_inner_content(|w| {
                                                w.create_element("ssv:Parameters")
                                                    .write_inner_content(|w| {
                                                        for (name, v) in &c.parameters {
                                                            let (ty, v) = v.xml();
                                                            w.create_element("ssv:Parameter")
                                                                .with_attribute((
                                                                    "name",
                                                                    name.as_str(),
                                                                ))
                                                                .write_inner_content(|w| {
                                                                    w.create_element(format!(
                                                                        "ssv:{ty}"
                                                                    ))
                                                                    .with_attribute((
                                                                        "value",
                                                                        v.as_str(),
                                                                    ))
                                                                    .write_empty()?;
                                                                    Ok(())
                                                                })?;
                                                        }
                                                        Ok(())
                                                    })?;
                                                Ok(())
                                            })?;
                                        Ok(())
                                    })?;
                                Ok(())
                            })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The FMU file name of an SSP component source (`resources/x.fmu` -> `x.fmu`).
pub fn source_file_name(source: &str) -> &str {
    source.rsplit('/').next().unwrap_or(source)
}

/// libcosim's `OspSystemStructure.xml` of `sys`, for a file that lies in the
/// folder of the FMUs (sources are the bare FMU file names).
pub fn osp_xml(sys: &SystemDescription) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_osp(&mut w, sys).expect("writing to a Vec cannot fail");
    let mut s = String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8");
    s.push('\n');
    s
}

fn write_osp(w: &mut Writer<Vec<u8>>, sys: &SystemDescription) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    comment(
        w,
        &format!(
            "Generated by {GENERATOR} from its connection table (master/src/system.rs); do not edit."
        ),
    )?;
    let text = |w: &mut Writer<Vec<u8>>, name: &str, value: String| -> io::Result<()> {
        w.create_element(name)
            .write_text_content(BytesText::new(&value))?;
        Ok(())
    };
    w.create_element("OspSystemStructure")
        .with_attributes([("xmlns", NS_OSP_SYSTEM), ("version", "0.1")])
        .write_inner_content(|w| {
            text(w, "StartTime", xml_real(sys.start_time))?;
            text(w, "EndTime", xml_real(sys.stop_time))?;
            text(w, "BaseStepSize", xml_real(sys.step_size))?;
            text(w, "Algorithm", "fixedStep".to_string())?;
            w.create_element("Simulators").write_inner_content(|w| {
                for c in &sys.components {
                    w.create_element("Simulator")
                        .with_attributes([
                            ("name", c.name.as_str()),
                            ("source", source_file_name(&c.source)),
                        ])
                        .write_inner_content(|w| {
                            if c.parameters.is_empty() {
                                return Ok(());
                            }
                            w.create_element("InitialValues").write_inner_content(|w| {
                                for (name, v) in &c.parameters {
                                    let (ty, v) = v.xml();
                                    w.create_element("InitialValue")
                                        .with_attribute(("variable", name.as_str()))
                                        .write_inner_content(|w| {
                                            w.create_element(ty)
                                                .with_attribute(("value", v.as_str()))
                                                .write_empty()?;
                                            Ok(())
                                        })?;
                                }
                                Ok(())
                            })?;
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
            w.create_element("Connections").write_inner_content(|w| {
                for c in &sys.connections {
                    w.create_element("VariableConnection")
                        .write_inner_content(|w| {
                            w.create_element("Variable")
                                .with_attributes([
                                    ("simulator", c.start_element.as_str()),
                                    ("name", c.start_connector.as_str()),
                                ])
                                .write_empty()?;
                            w.create_element("Variable")
                                .with_attributes([
                                    ("simulator", c.end_element.as_str()),
                                    ("name", c.end_connector.as_str()),
                                ])
                                .write_empty()?;
                            Ok(())
                        })?;
                }
                Ok(())
            })?;
            Ok(())
        })?;
    Ok(())
}

/// Why the system files could not be written.
#[derive(Debug)]
pub enum SystemFilesError {
    /// An FMU the system needs is not in the folder.
    MissingFmu(PathBuf),
    Io(PathBuf, io::Error),
    Zip(PathBuf, zip::result::ZipError),
}

impl std::fmt::Display for SystemFilesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SystemFilesError::MissingFmu(p) => write!(
                f,
                "{} does not exist: build and package the FMUs first (cargo xtask package-fmu)",
                p.display()
            ),
            SystemFilesError::Io(p, e) => write!(f, "{}: {e}", p.display()),
            SystemFilesError::Zip(p, e) => write!(f, "{}: {e}", p.display()),
        }
    }
}

impl std::error::Error for SystemFilesError {}

/// The SSP archive of `sys` as bytes: `SystemStructure.ssd` first, then the
/// FMUs under `resources/`, read from `fmu_dir` (stored uncompressed: an FMU is
/// already a deflated zip). Entries carry a fixed timestamp so that the archive
/// depends only on its content.
pub fn ssp_bytes(sys: &SystemDescription, fmu_dir: &Path) -> Result<Vec<u8>, SystemFilesError> {
    use zip::write::SimpleFileOptions;
    let mut fmus = Vec::new();
    for c in &sys.components {
        let path = fmu_dir.join(source_file_name(&c.source));
        if !path.is_file() {
            return Err(SystemFilesError::MissingFmu(path));
        }
        let bytes = std::fs::read(&path).map_err(|e| SystemFilesError::Io(path.clone(), e))?;
        fmus.push((c.source.clone(), bytes));
    }
    let ssp_path = fmu_dir.join(SSP_FILE);
    let zerr = |e| SystemFilesError::Zip(ssp_path.clone(), e);
    let ierr = |e| SystemFilesError::Io(ssp_path.clone(), e);
    let mut zip = zip::ZipWriter::new(io::Cursor::new(Vec::new()));
    let when = zip::DateTime::from_date_and_time(2000, 1, 1, 0, 0, 0).expect("a valid date");
    let deflated = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(when);
    let stored = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .last_modified_time(when);
    zip.start_file("SystemStructure.ssd", deflated)
        .map_err(zerr)?;
    zip.write_all(ssd_xml(sys).as_bytes()).map_err(ierr)?;
    zip.add_directory("resources/", stored).map_err(zerr)?;
    for (name, bytes) in fmus {
        zip.start_file(name, stored).map_err(zerr)?;
        zip.write_all(&bytes).map_err(ierr)?;
    }
    Ok(zip.finish().map_err(zerr)?.into_inner())
}

/// Writes `aiauv_tracking.ssp` and `OspSystemStructure.xml` of the default
/// scenario into `fmu_dir`, beside `aiauv_plant.fmu` and
/// `aiauv_controller.fmu`, which must exist. Returns the written paths.
/// Called by `cargo xtask package-fmu` after the FMUs are packaged.
pub fn write_system_files(fmu_dir: &Path) -> Result<Vec<PathBuf>, SystemFilesError> {
    write_system_files_for(&tracking_system(&Scenario::default()), fmu_dir)
}

/// [`write_system_files`] for any system description.
pub fn write_system_files_for(
    sys: &SystemDescription,
    fmu_dir: &Path,
) -> Result<Vec<PathBuf>, SystemFilesError> {
    let ssp = ssp_bytes(sys, fmu_dir)?;
    let ssp_path = fmu_dir.join(SSP_FILE);
    let osp_path = fmu_dir.join(OSP_FILE);
    write_atomically(&ssp_path, &ssp)?;
    write_atomically(&osp_path, osp_xml(sys).as_bytes())?;
    Ok(vec![ssp_path, osp_path])
}

/// Writes through a temporary file and a rename, so that a master reading the
/// file concurrently never sees half of it.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), SystemFilesError> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes).map_err(|e| SystemFilesError::Io(tmp.clone(), e))?;
    std::fs::rename(&tmp, path).map_err(|e| SystemFilesError::Io(path.to_path_buf(), e))
}

/// A human-readable list of the scenario (for the README and the report).
pub fn describe_scenario(s: &Scenario) -> String {
    let (p0, e0) = s.initial_ee_pose();
    let (p, e) = s.ee_setpoint();
    let mut out = String::new();
    let f = |v: &[f64]| {
        v.iter()
            .map(|x| format!("{x:.4}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(out, "- initial configuration xi0 = [{}]", f(&s.xi0));
    let _ = writeln!(
        out,
        "- initial end-effector position [{}] m, Euler angles [{}] rad",
        f(&p0),
        f(&e0)
    );
    let _ = writeln!(
        out,
        "- end-effector set-point position [{}] m, Euler angles [{}] rad",
        f(&p),
        f(&e)
    );
    let _ = writeln!(
        out,
        "- set-point offset [{}] m, [{}] rad; duration {} s; communication step {} s",
        f(&s.ee_position_offset),
        f(&s.ee_euler_offset),
        s.stop_time,
        s.step_size
    );
    out
}

/// File names of the committed copies in `master/system/`.
pub const COMMITTED_COPIES: [&str; 2] = ["SystemStructure.ssd", OSP_FILE];

/// The committed copies of the default system's files, as (file name, text).
pub fn committed_copies() -> Vec<(&'static str, String)> {
    let sys = tracking_system(&Scenario::default());
    vec![
        (COMMITTED_COPIES[0], ssd_xml(&sys)),
        (COMMITTED_COPIES[1], osp_xml(&sys)),
    ]
}

/// Writes the committed copies into `dir`, or with `check` only compares
/// them; returns the names of the files that were (or would be) changed.
pub fn write_committed_copies(dir: &Path, check: bool) -> Result<Vec<String>, String> {
    let mut changed = Vec::new();
    for (name, text) in committed_copies() {
        let path = dir.join(name);
        let current = std::fs::read_to_string(&path).ok();
        if current.as_deref() != Some(text.as_str()) {
            changed.push(path.display().to_string());
            if !check {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
                std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
            }
        }
    }
    Ok(changed)
}

/// Whether the .ssp at `ssp` is what [`write_system_files`] would write now:
/// the default system's `SystemStructure.ssd` and byte-identical copies of the
/// FMUs in `fmu_dir`.
pub fn ssp_is_current(ssp: &Path, fmu_dir: &Path) -> bool {
    let Ok(bytes) = std::fs::read(ssp) else {
        return false;
    };
    let Ok(mut zip) = zip::ZipArchive::new(io::Cursor::new(bytes)) else {
        return false;
    };
    let mut ssd = String::new();
    match zip.by_name("SystemStructure.ssd") {
        Ok(mut f) => {
            if io::Read::read_to_string(&mut f, &mut ssd).is_err() {
                return false;
            }
        }
        Err(_) => return false,
    }
    if ssd != ssd_xml(&tracking_system(&Scenario::default())) {
        return false;
    }
    for (_, id) in COMPONENTS {
        let Ok(beside) = std::fs::read(fmu_dir.join(format!("{id}.fmu"))) else {
            return false;
        };
        let Ok(mut entry) = zip.by_name(&format!("resources/{id}.fmu")) else {
            return false;
        };
        let mut inside = Vec::new();
        if io::Read::read_to_end(&mut entry, &mut inside).is_err() || inside != beside {
            return false;
        }
    }
    true
}
