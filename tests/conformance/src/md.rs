//! What a master knows about an FMU: its modelDescription.xml, read with
//! quick-xml (GUID, the CoSimulation capability flags, the DefaultExperiment,
//! the log categories and the variable table).

use std::collections::BTreeMap;

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub base: BaseType,
    /// FMI defaults applied: "local" and "continuous" when absent.
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Variable {
    pub fn start_real(&self) -> Option<f64> {
        self.start
            .as_deref()
            .map(|s| s.parse().expect("a Real start value"))
    }
    pub fn start_integer(&self) -> Option<i32> {
        self.start
            .as_deref()
            .map(|s| s.parse().expect("an Integer start value"))
    }
}

#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub guid: String,
    pub model_identifier: String,
    /// Every attribute of the CoSimulation element.
    pub co_simulation: BTreeMap<String, String>,
    pub has_model_exchange: bool,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub log_categories: Vec<String>,
    pub variables: Vec<Variable>,
}

impl ModelDescription {
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let mut reader = Reader::from_str(xml);
        let mut md = ModelDescription {
            guid: String::new(),
            model_identifier: String::new(),
            co_simulation: BTreeMap::new(),
            has_model_exchange: false,
            start_time: 0.0,
            stop_time: f64::NAN,
            step_size: f64::NAN,
            log_categories: Vec::new(),
            variables: Vec::new(),
        };
        // The attributes of the open ScalarVariable.
        let mut current: Option<Attrs> = None;
        loop {
            let event = reader
                .read_event()
                .map_err(|e| format!("malformed XML at {}: {e}", reader.buffer_position()))?;
            let (e, empty) = match event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    if e.name().as_ref() == "ScalarVariable" {
                        current = None;
                    }
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attrs = attributes(&e)?;
            match e.name().as_ref() {
                "ScalarVariable" => {
                    if empty {
                        return Err("ScalarVariable without a type element".into());
                    }
                    current = Some(attrs);
                }
                t @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                    if let Some(sv) = &current {
                        md.variables.push(variable(sv, t, &attrs)?);
                    }
                }
                element => md.read(element, attrs)?,
            }
        }
        if md.guid.is_empty() || md.model_identifier.is_empty() {
            return Err("no guid or no CoSimulation element".into());
        }
        Ok(md)
    }

    /// What an element outside ModelVariables says about the FMU.
    fn read(&mut self, element: &str, attrs: Attrs) -> Result<(), String> {
        let get = |k: &str| attrs.get(k).cloned();
        match element {
            "fmiModelDescription" => self.guid = get("guid").ok_or("no guid")?,
            "CoSimulation" => {
                self.model_identifier = get("modelIdentifier").ok_or("no modelIdentifier")?;
                self.co_simulation = attrs;
            }
            "ModelExchange" => self.has_model_exchange = true,
            "DefaultExperiment" => {
                self.start_time = num(&attrs, "startTime")?.unwrap_or(0.0);
                self.stop_time = num(&attrs, "stopTime")?.unwrap_or(f64::NAN);
                self.step_size = num(&attrs, "stepSize")?.unwrap_or(f64::NAN);
            }
            "Category" => self
                .log_categories
                .push(get("name").ok_or("Category without name")?),
            _ => {}
        }
        Ok(())
    }

    /// A CoSimulation flag; FMI's default (false) when absent.
    pub fn flag(&self, name: &str) -> bool {
        self.co_simulation.get(name).is_some_and(|v| v == "true")
    }

    pub fn of(&self, base: BaseType) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(move |v| v.base == base)
    }

    pub fn count(&self, base: BaseType) -> usize {
        self.of(base).count()
    }

    pub fn by_name(&self, name: &str) -> &Variable {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no variable `{name}`", self.model_identifier))
    }

    /// Real variables with this causality.
    pub fn reals(&self, causality: &str) -> Vec<&Variable> {
        self.of(BaseType::Real)
            .filter(|v| v.causality == causality)
            .collect()
    }

    /// Value references of every Real variable.
    pub fn all_real_vrs(&self) -> Vec<u32> {
        self.of(BaseType::Real).map(|v| v.value_reference).collect()
    }

    pub fn output_vrs(&self) -> Vec<u32> {
        self.reals("output")
            .iter()
            .map(|v| v.value_reference)
            .collect()
    }
}

pub(crate) type Attrs = BTreeMap<String, String>;

/// The attributes of a start tag, unescaped.
pub(crate) fn attributes(e: &BytesStart<'_>) -> Result<Attrs, String> {
    let mut attrs = BTreeMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("malformed attribute: {e}"))?;
        let value = a
            .normalized_value(XmlVersion::Explicit1_0)
            .map_err(|e| format!("bad escape: {e}"))?
            .into_owned();
        attrs.insert(a.key.as_ref().to_string(), value);
    }
    Ok(attrs)
}

/// The attribute `k` as a number, if present.
fn num(attrs: &Attrs, k: &str) -> Result<Option<f64>, String> {
    attrs
        .get(k)
        .map(|v| {
            v.parse::<f64>()
                .map_err(|e| format!("attribute {k}={v}: {e}"))
        })
        .transpose()
}

/// A ScalarVariable from its attributes `sv` and those of its type element
/// `base` (`ty`), with FMI's defaults for causality and variability.
fn variable(sv: &Attrs, base: &str, ty: &Attrs) -> Result<Variable, String> {
    let base = match base {
        "Real" => BaseType::Real,
        "Integer" | "Enumeration" => BaseType::Integer,
        "Boolean" => BaseType::Boolean,
        _ => BaseType::String,
    };
    let name = sv
        .get("name")
        .cloned()
        .ok_or("ScalarVariable without name")?;
    let vr = sv
        .get("valueReference")
        .ok_or_else(|| format!("{name}: no valueReference"))?
        .parse::<u32>()
        .map_err(|e| format!("{name}: valueReference: {e}"))?;
    Ok(Variable {
        name,
        value_reference: vr,
        base,
        causality: sv
            .get("causality")
            .cloned()
            .unwrap_or_else(|| "local".into()),
        variability: sv
            .get("variability")
            .cloned()
            .unwrap_or_else(|| "continuous".into()),
        initial: sv.get("initial").cloned(),
        start: ty.get("start").cloned(),
        unit: ty.get("unit").cloned(),
        min: num(ty, "min")?,
        max: num(ty, "max")?,
    })
}
