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

/// A start tag: its local name, its attributes and the line it is on.
struct Tag {
    name: String,
    attrs: Vec<(String, String)>,
    line: usize,
}

impl Tag {
    fn of(e: &BytesStart<'_>, line: usize) -> Result<Tag, SsdError> {
        let mut attrs = Vec::new();
        for a in e.attributes() {
            let a = a.map_err(|err| at(line, format!("bad attribute: {err}")))?;
            let key = a.key.as_ref().to_owned();
            let value = a
                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                .map_err(|err| at(line, format!("bad attribute value: {err}")))?
                .into_owned();
            attrs.push((key, value));
        }
        let name = local(e.name().as_ref()).to_owned();
        Ok(Tag { name, attrs, line })
    }

    fn get(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    fn required(&self, key: &str) -> Result<String, SsdError> {
        self.get(key).map(str::to_owned).ok_or_else(|| {
            let element = &self.name;
            self.error(format!(
                "<{element}> without the required attribute '{key}'"
            ))
        })
    }

    /// The attribute `key`, whose value is `text`, as a number.
    fn number(&self, key: &str, text: &str) -> Result<f64, SsdError> {
        let element = &self.name;
        text.trim()
            .parse::<f64>()
            .map_err(|_| self.error(format!("<{element} {key}=\"{text}\">: not a number")))
    }

    fn error(&self, message: String) -> SsdError {
        at(self.line, message)
    }
}

fn at(line: usize, message: String) -> SsdError {
    SsdError {
        line: Some(line),
        message,
    }
}

/// The 1-based line of byte offset `pos` of `xml`.
fn line_of(xml: &str, pos: usize) -> usize {
    xml.as_bytes()[..pos.min(xml.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Parses an .ssd document and checks its internal consistency (every
/// connection joins an output connector to an input connector of existing
/// components). Whether the names exist in the FMUs is checked when the FMUs
/// are loaded (by the master).
pub fn parse_ssd(xml: &str) -> Result<SystemDescription, SsdError> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut parser = SsdParser::default();
    loop {
        let line = line_of(xml, reader.buffer_position() as usize);
        let event = reader
            .read_event()
            .map_err(|e| at(line, format!("not well-formed XML: {e}")))?;
        match &event {
            Event::Start(e) => parser.open(Tag::of(e, line)?, false)?,
            Event::Empty(e) => parser.open(Tag::of(e, line)?, true)?,
            Event::End(_) => parser.close(),
            Event::Eof => break,
            _ => {}
        }
    }
    if !parser.seen_root {
        return Err(SsdError {
            line: None,
            message: "no <ssd:SystemStructureDescription> root element".into(),
        });
    }
    check_consistency(&parser.sys)?;
    Ok(parser.sys)
}

/// The system read so far and where in the document the reader is.
struct SsdParser {
    sys: SystemDescription,
    /// Open elements by local name.
    stack: Vec<String>,
    /// The name of the open `ssv:Parameter`.
    current_param: Option<String>,
    seen_root: bool,
    system_depth: Option<usize>,
    /// Whether the open `ssc:Annotation` is OSP's (its `FixedStepAlgorithm`
    /// gives the step size).
    annotation_is_osp: bool,
}

impl Default for SsdParser {
    fn default() -> Self {
        SsdParser {
            sys: SystemDescription {
                name: String::new(),
                components: Vec::new(),
                connections: Vec::new(),
                start_time: 0.0,
                stop_time: f64::NAN,
                step_size: f64::NAN,
            },
            stack: Vec::new(),
            current_param: None,
            seen_root: false,
            system_depth: None,
            annotation_is_osp: false,
        }
    }
}

impl SsdParser {
    fn inside(&self, element: &str) -> bool {
        self.stack.iter().any(|s| s == element)
    }

    /// A start (or empty) tag: what it adds to the system, or why it is refused.
    fn open(&mut self, tag: Tag, empty: bool) -> Result<(), SsdError> {
        let parent = self.stack.last().map(String::as_str);
        match tag.name.as_str() {
            "SystemStructureDescription" if self.stack.is_empty() => self.root(&tag)?,
            "System" => self.system(&tag)?,
            "Component" => self.component(&tag)?,
            "SignalDictionaryReference" => {
                return Err(tag.error("signal dictionaries are not supported".into()));
            }
            "Connector" => self.connector(&tag)?,
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" | "Binary"
                if parent == Some("Parameter") =>
            {
                self.parameter_value(&tag)?
            }
            "ParameterBinding" => parameter_binding(&tag)?,
            "ParameterMapping" => {
                return Err(tag.error("parameter mappings are not supported".into()));
            }
            "Parameter" if parent == Some("Parameters") => {
                self.current_param = Some(tag.required("name")?);
            }
            "Connection" => self.connection(&tag)?,
            "LinearTransformation"
            | "BooleanMappingTransformation"
            | "IntegerMappingTransformation"
            | "EnumerationMappingTransformation"
                if self.inside("Connection") =>
            {
                let name = &tag.name;
                return Err(tag.error(format!("<{name}> on a connection is not supported")));
            }
            "DefaultExperiment" => self.default_experiment(&tag)?,
            "Annotation" => {
                self.annotation_is_osp = tag.get("type") == Some(OSP_ANNOTATION_TYPE);
            }
            "FixedStepAlgorithm" if self.annotation_is_osp && self.inside("DefaultExperiment") => {
                let s = tag.required("baseStepSize")?;
                self.sys.step_size = tag.number("baseStepSize", &s)?;
            }
            _ => {}
        }
        if !empty {
            self.stack.push(tag.name);
        }
        Ok(())
    }

    /// An end tag: the element it closes no longer applies.
    fn close(&mut self) {
        match self.stack.pop().as_deref() {
            Some("Parameter") => self.current_param = None,
            Some("Annotation") => self.annotation_is_osp = false,
            _ => {}
        }
    }

    fn root(&mut self, tag: &Tag) -> Result<(), SsdError> {
        self.seen_root = true;
        self.sys.name = tag.required("name")?;
        let version = tag.required("version")?;
        if !version.starts_with("1.") {
            return Err(tag.error(format!(
                "SSD version {version} is not supported (expected 1.x)"
            )));
        }
        Ok(())
    }

    fn system(&mut self, tag: &Tag) -> Result<(), SsdError> {
        if self.system_depth.is_some() {
            return Err(tag.error(
                "nested <ssd:System> elements are not supported: put every component in the top-level system"
                    .into(),
            ));
        }
        self.system_depth = Some(self.stack.len());
        Ok(())
    }

    fn component(&mut self, tag: &Tag) -> Result<(), SsdError> {
        let cname = tag.required("name")?;
        let source = tag.required("source")?;
        if let Some(ty) = tag.get("type")
            && ty != "application/x-fmu-sharedlibrary"
        {
            return Err(tag.error(format!(
                "component '{cname}' has type '{ty}': only FMUs are supported"
            )));
        }
        if self.sys.component(&cname).is_some() {
            return Err(tag.error(format!("two components are named '{cname}'")));
        }
        self.sys.components.push(Component {
            name: cname,
            source,
            connectors: Vec::new(),
            parameters: Vec::new(),
        });
        Ok(())
    }

    fn connector(&mut self, tag: &Tag) -> Result<(), SsdError> {
        let in_component = self.inside("Component");
        let cname = tag.required("name")?;
        if !in_component {
            return Err(tag.error(format!(
                "system-level connector '{cname}' is not supported: connect component connectors directly"
            )));
        }
        let kind = match tag.required("kind")?.as_str() {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            other => {
                return Err(tag.error(format!(
                    "connector '{cname}' has kind '{other}': expected input, output or parameter"
                )));
            }
        };
        let comp = self.sys.components.last_mut().expect("inside a component");
        comp.connectors.push(Connector { name: cname, kind });
        Ok(())
    }

    /// The typed value (`ssv:Real` and co.) of the open `ssv:Parameter`, bound
    /// in the component it is inside.
    fn parameter_value(&mut self, tag: &Tag) -> Result<(), SsdError> {
        let pname = self.current_param.clone().expect("inside a parameter");
        let v = tag.required("value")?;
        let value = match tag.name.as_str() {
            "Real" => ParamValue::Real(tag.number("value", &v)?),
            "Integer" => {
                ParamValue::Integer(v.trim().parse().map_err(|_| {
                    tag.error(format!("parameter '{pname}': '{v}' is not an integer"))
                })?)
            }
            "Boolean" => ParamValue::Boolean(match v.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => {
                    return Err(tag.error(format!("parameter '{pname}': '{v}' is not a boolean")));
                }
            }),
            other => {
                return Err(tag.error(format!(
                    "parameter '{pname}' of type {other} is not supported"
                )));
            }
        };
        let Some(comp) = self
            .inside("Component")
            .then(|| self.sys.components.last_mut())
            .flatten()
        else {
            return Err(tag.error(format!(
                "system-level parameter '{pname}' is not supported: bind it in its component"
            )));
        };
        if comp.parameters.iter().any(|(n, _)| *n == pname) {
            return Err(tag.error(format!(
                "parameter '{pname}' of '{}' is bound twice",
                comp.name
            )));
        }
        comp.parameters.push((pname, value));
        Ok(())
    }

    fn connection(&mut self, tag: &Tag) -> Result<(), SsdError> {
        let (Some(_), Some(_)) = (tag.get("startElement"), tag.get("endElement")) else {
            return Err(tag.error(
                "a connection without startElement/endElement (to a system connector) is not supported".into(),
            ));
        };
        self.sys.connections.push(Connection {
            start_element: tag.required("startElement")?,
            start_connector: tag.required("startConnector")?,
            end_element: tag.required("endElement")?,
            end_connector: tag.required("endConnector")?,
        });
        Ok(())
    }

    fn default_experiment(&mut self, tag: &Tag) -> Result<(), SsdError> {
        if let Some(t) = tag.get("startTime") {
            self.sys.start_time = tag.number("startTime", t)?;
        }
        if let Some(t) = tag.get("stopTime") {
            self.sys.stop_time = tag.number("stopTime", t)?;
        }
        Ok(())
    }
}

/// Inline values are supported, an external .ssv file or a prefix is not.
fn parameter_binding(tag: &Tag) -> Result<(), SsdError> {
    if let Some(src) = tag.get("source") {
        return Err(tag.error(format!(
            "ParameterBinding source=\"{src}\": external parameter files are not supported, put the \
             values inline (ssd:ParameterValues)"
        )));
    }
    if let Some(prefix) = tag.get("prefix")
        && !prefix.is_empty()
    {
        return Err(tag.error(format!(
            "ParameterBinding prefix=\"{prefix}\" is not supported"
        )));
    }
    Ok(())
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
