//! Reading an SSP 1.0 `SystemStructure.ssd` back into a
//! [`SystemDescription`]: the Rust master takes its connections, start values
//! and default experiment from the same file every other master gets.
//!
//! Supported (what [`crate::ssd_xml`] writes, and what a user editing
//! the file by hand is likely to write): one flat `ssd:System` of FMU
//! components; connectors of kind input, output, parameter; inline
//! `ssv:ParameterSet`s with Real, Integer and Boolean values; connections
//! between component connectors; `ssd:DefaultExperiment` with the OSP
//! `FixedStepAlgorithm baseStepSize` annotation. Anything else that changes
//! the meaning of the system (nested systems, system-level connectors,
//! external .ssv files, linear transformations on connections) is refused with
//! a message naming it, rather than silently ignored. Element names are matched
//! by their local name, so any namespace prefix is accepted on input.

use quick_xml::Reader;
use quick_xml::events::{BytesStart, Event};

use crate::description::{
    Component, Connection, Connector, ConnectorKind, ParamValue, SystemDescription,
};
use crate::ssd::OSP_ANNOTATION_TYPE;

/// What is wrong with an .ssd, with the line it was found on.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdError {
    pub line: Option<usize>,
    pub message: String,
}

impl std::fmt::Display for SsdError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

impl std::error::Error for SsdError {}

fn local(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name)
}

struct Attrs(Vec<(String, String)>);

impl Attrs {
    fn of(e: &BytesStart<'_>, line: usize) -> Result<Attrs, SsdError> {
        let mut v = Vec::new();
        for a in e.attributes() {
            let a = a.map_err(|err| SsdError {
                line: Some(line),
                message: format!("bad attribute: {err}"),
            })?;
            let key = a.key.as_ref().to_owned();
            let value = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|err| SsdError {
                    line: Some(line),
                    message: format!("bad attribute value: {err}"),
                })?
                .into_owned();
            v.push((key, value));
        }
        Ok(Attrs(v))
    }

    fn get(&self, key: &str) -> Option<&str> {
        self.0
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn required(&self, element: &str, key: &str, line: usize) -> Result<String, SsdError> {
        self.get(key).map(str::to_owned).ok_or_else(|| SsdError {
            line: Some(line),
            message: format!("<{element}> without the required attribute '{key}'"),
        })
    }
}

fn parse_f64(element: &str, key: &str, text: &str, line: usize) -> Result<f64, SsdError> {
    text.trim().parse::<f64>().map_err(|_| SsdError {
        line: Some(line),
        message: format!("<{element} {key}=\"{text}\">: not a number"),
    })
}

/// Parses an .ssd document and checks its internal consistency (every
/// connection joins an output connector to an input connector of existing
/// components). Whether the names exist in the FMUs is checked when the FMUs
/// are loaded (by the master).
pub fn parse_ssd(xml: &str) -> Result<SystemDescription, SsdError> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);

    let mut sys = SystemDescription {
        name: String::new(),
        components: Vec::new(),
        connections: Vec::new(),
        start_time: 0.0,
        stop_time: f64::NAN,
        step_size: f64::NAN,
    };
    // Open elements by local name.
    let mut stack: Vec<String> = Vec::new();
    let mut current_param: Option<String> = None;
    let mut seen_root = false;
    let mut system_depth: Option<usize> = None;
    let mut annotation_is_osp = false;

    loop {
        let pos = reader.buffer_position() as usize;
        let line = xml.as_bytes()[..pos.min(xml.len())]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
            + 1;
        let err = |message: String| SsdError {
            line: Some(line),
            message,
        };
        let event = reader
            .read_event()
            .map_err(|e| err(format!("not well-formed XML: {e}")))?;
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                let closed = stack.pop();
                if closed.as_deref() == Some("Parameter") {
                    current_param = None;
                }
                if closed.as_deref() == Some("Annotation") {
                    annotation_is_osp = false;
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = local(e.name().as_ref()).to_owned();
        let attrs = Attrs::of(e, line)?;
        let parent = stack.last().map(String::as_str);
        let depth = stack.len();

        match name.as_str() {
            "SystemStructureDescription" if depth == 0 => {
                seen_root = true;
                sys.name = attrs.required(&name, "name", line)?;
                let version = attrs.required(&name, "version", line)?;
                if !version.starts_with("1.") {
                    return Err(err(format!(
                        "SSD version {version} is not supported (expected 1.x)"
                    )));
                }
            }
            "System" => {
                if system_depth.is_some() {
                    return Err(err(
                        "nested <ssd:System> elements are not supported: put every component in the top-level system"
                            .into(),
                    ));
                }
                system_depth = Some(depth);
            }
            "Component" => {
                let cname = attrs.required(&name, "name", line)?;
                let source = attrs.required(&name, "source", line)?;
                if let Some(ty) = attrs.get("type")
                    && ty != "application/x-fmu-sharedlibrary"
                {
                    return Err(err(format!(
                        "component '{cname}' has type '{ty}': only FMUs are supported"
                    )));
                }
                if sys.component(&cname).is_some() {
                    return Err(err(format!("two components are named '{cname}'")));
                }
                sys.components.push(Component {
                    name: cname,
                    source,
                    connectors: Vec::new(),
                    parameters: Vec::new(),
                });
            }
            "SignalDictionaryReference" => {
                return Err(err("signal dictionaries are not supported".into()));
            }
            "Connector" => {
                let in_component = stack.iter().any(|s| s == "Component");
                let cname = attrs.required(&name, "name", line)?;
                if !in_component {
                    return Err(err(format!(
                        "system-level connector '{cname}' is not supported: connect component connectors directly"
                    )));
                }
                let kind = match attrs.required(&name, "kind", line)?.as_str() {
                    "input" => ConnectorKind::Input,
                    "output" => ConnectorKind::Output,
                    "parameter" => ConnectorKind::Parameter,
                    other => {
                        return Err(err(format!(
                            "connector '{cname}' has kind '{other}': expected input, output or parameter"
                        )));
                    }
                };
                let comp = sys.components.last_mut().expect("inside a component");
                comp.connectors.push(Connector { name: cname, kind });
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary"
                if parent == Some("Parameter") =>
            {
                let pname = current_param.clone().expect("inside a parameter");
                let v = attrs.required(&name, "value", line)?;
                let value = match name.as_str() {
                    "Real" => ParamValue::Real(parse_f64(&name, "value", &v, line)?),
                    "Integer" => ParamValue::Integer(v.trim().parse().map_err(|_| {
                        err(format!("parameter '{pname}': '{v}' is not an integer"))
                    })?),
                    "Boolean" => ParamValue::Boolean(match v.trim() {
                        "true" | "1" => true,
                        "false" | "0" => false,
                        _ => {
                            return Err(err(format!(
                                "parameter '{pname}': '{v}' is not a boolean"
                            )));
                        }
                    }),
                    other => {
                        return Err(err(format!(
                            "parameter '{pname}' of type {other} is not supported"
                        )));
                    }
                };
                let Some(comp) = stack
                    .iter()
                    .any(|s| s == "Component")
                    .then(|| sys.components.last_mut())
                    .flatten()
                else {
                    return Err(err(format!(
                        "system-level parameter '{pname}' is not supported: bind it in its component"
                    )));
                };
                if comp.parameters.iter().any(|(n, _)| *n == pname) {
                    return Err(err(format!(
                        "parameter '{pname}' of '{}' is bound twice",
                        comp.name
                    )));
                }
                comp.parameters.push((pname, value));
            }
            "ParameterBinding" => {
                if let Some(src) = attrs.get("source") {
                    return Err(err(format!(
                        "ParameterBinding source=\"{src}\": external parameter files are not supported, put the \
                         values inline (ssd:ParameterValues)"
                    )));
                }
                if let Some(prefix) = attrs.get("prefix")
                    && !prefix.is_empty()
                {
                    return Err(err(format!(
                        "ParameterBinding prefix=\"{prefix}\" is not supported"
                    )));
                }
            }
            "ParameterMapping" => {
                return Err(err("parameter mappings are not supported".into()));
            }
            "Parameter" if parent == Some("Parameters") => {
                current_param = Some(attrs.required(&name, "name", line)?);
            }
            "Connection" => {
                let get = |k: &str| attrs.required(&name, k, line);
                let (Some(_), Some(_)) = (attrs.get("startElement"), attrs.get("endElement"))
                else {
                    return Err(err(
                        "a connection without startElement/endElement (to a system connector) is not supported".into(),
                    ));
                };
                sys.connections.push(Connection {
                    start_element: get("startElement")?,
                    start_connector: get("startConnector")?,
                    end_element: get("endElement")?,
                    end_connector: get("endConnector")?,
                });
            }
            "LinearTransformation"
            | "BooleanMappingTransformation"
            | "IntegerMappingTransformation"
            | "EnumerationMappingTransformation"
                if stack.iter().any(|s| s == "Connection") =>
            {
                return Err(err(format!("<{name}> on a connection is not supported")));
            }
            "DefaultExperiment" => {
                if let Some(t) = attrs.get("startTime") {
                    sys.start_time = parse_f64(&name, "startTime", t, line)?;
                }
                if let Some(t) = attrs.get("stopTime") {
                    sys.stop_time = parse_f64(&name, "stopTime", t, line)?;
                }
            }
            "Annotation" => {
                annotation_is_osp = attrs.get("type") == Some(OSP_ANNOTATION_TYPE);
            }
            "FixedStepAlgorithm"
                if annotation_is_osp && stack.iter().any(|s| s == "DefaultExperiment") =>
            {
                let s = attrs.required(&name, "baseStepSize", line)?;
                sys.step_size = parse_f64(&name, "baseStepSize", &s, line)?;
            }
            _ => {}
        }
        if !empty {
            stack.push(name);
        }
    }
    if !seen_root {
        return Err(SsdError {
            line: None,
            message: "no <ssd:SystemStructureDescription> root element".into(),
        });
    }
    check_consistency(&sys)?;
    Ok(sys)
}

/// Every connection joins an output connector of one component to an input
/// connector of another, and each input is driven at most once.
pub fn check_consistency(sys: &SystemDescription) -> Result<(), SsdError> {
    let fail = |message: String| {
        Err(SsdError {
            line: None,
            message,
        })
    };
    if sys.components.is_empty() {
        return fail("the system has no components".into());
    }
    for c in &sys.connections {
        for (element, connector, kind, role) in [
            (
                &c.start_element,
                &c.start_connector,
                ConnectorKind::Output,
                "start",
            ),
            (
                &c.end_element,
                &c.end_connector,
                ConnectorKind::Input,
                "end",
            ),
        ] {
            let Some(comp) = sys.component(element) else {
                return fail(format!(
                    "connection {}.{} -> {}.{}: no component named '{element}'",
                    c.start_element, c.start_connector, c.end_element, c.end_connector
                ));
            };
            match comp.connectors.iter().find(|k| &k.name == connector) {
                None => {
                    return fail(format!(
                        "connection {}.{} -> {}.{}: '{connector}' is not a connector of '{element}'",
                        c.start_element, c.start_connector, c.end_element, c.end_connector
                    ));
                }
                Some(k) if k.kind != kind => {
                    return fail(format!(
                        "connection {}.{} -> {}.{}: the {role} connector '{element}.{connector}' has kind {}, \
                         expected {}",
                        c.start_element,
                        c.start_connector,
                        c.end_element,
                        c.end_connector,
                        k.kind.as_str(),
                        kind.as_str()
                    ));
                }
                Some(_) => {}
            }
        }
    }
    for (i, a) in sys.connections.iter().enumerate() {
        if let Some(b) = sys.connections[..i]
            .iter()
            .find(|b| b.end_element == a.end_element && b.end_connector == a.end_connector)
        {
            return fail(format!(
                "input {}.{} is driven twice (by {}.{} and {}.{})",
                a.end_element,
                a.end_connector,
                b.start_element,
                b.start_connector,
                a.start_element,
                a.start_connector
            ));
        }
    }
    Ok(())
}
