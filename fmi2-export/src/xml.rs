//! modelDescription.xml, generated from [`ModelInfo`] with quick-xml
//! (FMI 2.0.4 chapter 2.2 and section 4.3.1).
//!
//! Choices:
//! - `generationDateAndTime` is omitted (it is optional). A real date would make
//!   the committed file drift on every regeneration, and a fixed one would be
//!   false; without it the file depends only on the model table and this
//!   crate's version (in `generationTool`).
//! - The capability flags are exactly what the export layer implements:
//!   no directional derivatives, no input interpolation, output derivatives of
//!   order 0, synchronous steps, many instances per process, no use of the
//!   master's memory callbacks; FMU state support as the model claims.
//! - Every `initial` the table gives is written; left-out ones take the
//!   standard's default, which the runtime uses too (`validate::effective_initial`).
//! - `ModelStructure`: every output under `Outputs`, and under `InitialUnknowns`
//!   the outputs and calculated parameters whose initial is approx or
//!   calculated; `dependencies` are left out, which means "depends on all".
//! - Reals are written with Rust's shortest round-trip formatting, so the
//!   value parsed back is bit-identical.

use std::io;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};

use crate::logging::all_log_categories;
use crate::model::{Causality, Initial, ModelInfo, Unit, VarType, Variable};
use crate::validate::{effective_initial, validate};

/// `generationTool` attribute.
pub const GENERATION_TOOL: &str = concat!("fmi2-export ", env!("CARGO_PKG_VERSION"), " (Rust)");

pub(crate) fn real(x: f64) -> String {
    // Debug is the shortest representation that parses back to the same f64
    // (e.g. "0.1", "1e-9"), which is valid xs:double.
    format!("{x:?}")
}

pub(crate) fn flag(b: bool) -> &'static str {
    if b { "true" } else { "false" }
}

pub fn initial_attr(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Whether a variable appears in `ModelStructure/InitialUnknowns`.
pub fn is_initial_unknown(var: &Variable) -> bool {
    matches!(
        var.causality,
        Causality::Output | Causality::CalculatedParameter
    ) && matches!(
        effective_initial(var),
        Some(Initial::Approx | Initial::Calculated)
    )
}

pub(crate) type Attrs<'a> = Vec<(&'a str, String)>;

pub(crate) fn empty<W: io::Write>(
    w: &mut Writer<W>,
    name: &str,
    attrs: &Attrs<'_>,
) -> io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
        .write_empty()?;
    Ok(())
}

pub(crate) fn element<W: io::Write>(
    w: &mut Writer<W>,
    name: &str,
    attrs: &Attrs<'_>,
    inner: impl FnOnce(&mut Writer<W>) -> io::Result<()>,
) -> io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())))
        .write_inner_content(inner)?;
    Ok(())
}

pub(crate) fn unit_attrs(u: &Unit) -> Attrs<'static> {
    [
        ("kg", u.kg),
        ("m", u.m),
        ("s", u.s),
        ("A", u.a),
        ("K", u.k),
        ("mol", u.mol),
        ("cd", u.cd),
        ("rad", u.rad),
    ]
    .into_iter()
    .filter(|(_, e)| *e != 0)
    .map(|(k, e)| (k, e.to_string()))
    .collect()
}

fn type_element<W: io::Write>(w: &mut Writer<W>, var: &Variable) -> io::Result<()> {
    let mut a: Attrs = Vec::new();
    match &var.var_type {
        VarType::Real {
            start,
            unit,
            min,
            max,
        } => {
            if let Some(u) = unit {
                a.push(("unit", u.to_string()));
            }
            if let Some(x) = min {
                a.push(("min", real(*x)));
            }
            if let Some(x) = max {
                a.push(("max", real(*x)));
            }
            if let Some(x) = start {
                a.push(("start", real(*x)));
            }
            empty(w, "Real", &a)
        }
        VarType::Integer { start, min, max } => {
            for (k, v) in [("min", min), ("max", max), ("start", start)] {
                if let Some(x) = v {
                    a.push((k, x.to_string()));
                }
            }
            empty(w, "Integer", &a)
        }
        VarType::Boolean { start } => {
            if let Some(b) = start {
                a.push(("start", flag(*b).to_string()));
            }
            empty(w, "Boolean", &a)
        }
    }
}

/// The document: fmiModelDescription's children in the order the FMI 2.0
/// schema requires.
fn write_document<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo, guid: &str) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    element(w, "fmiModelDescription", &root_attrs(info, guid), |w| {
        empty(w, "CoSimulation", &co_simulation_attrs(info))?;
        if !info.units.is_empty() {
            unit_definitions(w, info)?;
        }
        log_categories(w, info)?;
        default_experiment(w, info)?;
        model_variables(w, info)?;
        model_structure(w, info)
    })
}

/// The root element's attributes both FMI versions write, after the version,
/// model name and identity: the model's own, the tool that wrote the file and
/// the naming convention.
pub(crate) fn model_attrs(info: &ModelInfo, generation_tool: &str) -> Attrs<'static> {
    vec![
        ("description", info.description.into()),
        ("author", info.author.into()),
        ("version", info.version.into()),
        ("copyright", info.copyright.into()),
        ("license", info.license.into()),
        ("generationTool", generation_tool.into()),
        ("variableNamingConvention", "structured".into()),
    ]
}

fn root_attrs(info: &ModelInfo, guid: &str) -> Attrs<'static> {
    let mut a = vec![
        ("fmiVersion", "2.0".into()),
        ("modelName", info.model_name.into()),
        ("guid", guid.into()),
    ];
    a.extend(model_attrs(info, GENERATION_TOOL));
    a.push(("numberOfEventIndicators", "0".into()));
    a
}

fn co_simulation_attrs(info: &ModelInfo) -> Attrs<'static> {
    let caps = &info.capabilities;
    vec![
        ("modelIdentifier", info.model_identifier.into()),
        ("needsExecutionTool", "false".into()),
        (
            "canHandleVariableCommunicationStepSize",
            flag(caps.can_handle_variable_communication_step_size).into(),
        ),
        ("canInterpolateInputs", "false".into()),
        ("maxOutputDerivativeOrder", "0".into()),
        ("canRunAsynchronuously", "false".into()),
        ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
        ("canNotUseMemoryManagementFunctions", "true".into()),
        (
            "canGetAndSetFMUstate",
            flag(caps.can_get_and_set_fmu_state).into(),
        ),
        (
            "canSerializeFMUstate",
            flag(caps.can_serialize_fmu_state).into(),
        ),
        ("providesDirectionalDerivative", "false".into()),
    ]
}

pub(crate) fn unit_definitions<W: io::Write>(
    w: &mut Writer<W>,
    info: &ModelInfo,
) -> io::Result<()> {
    element(w, "UnitDefinitions", &vec![], |w| {
        for u in &info.units {
            element(w, "Unit", &vec![("name", u.name.into())], |w| {
                empty(w, "BaseUnit", &unit_attrs(u))
            })?;
        }
        Ok(())
    })
}

fn log_categories<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo) -> io::Result<()> {
    element(w, "LogCategories", &vec![], |w| {
        for (name, description) in all_log_categories(info) {
            empty(
                w,
                "Category",
                &vec![("name", name.into()), ("description", description.into())],
            )?;
        }
        Ok(())
    })
}

pub(crate) fn default_experiment<W: io::Write>(
    w: &mut Writer<W>,
    info: &ModelInfo,
) -> io::Result<()> {
    let de = &info.default_experiment;
    empty(
        w,
        "DefaultExperiment",
        &vec![
            ("startTime", real(de.start_time)),
            ("stopTime", real(de.stop_time)),
            ("stepSize", real(de.step_size)),
        ],
    )
}

fn model_variables<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo) -> io::Result<()> {
    element(w, "ModelVariables", &vec![], |w| {
        for var in &info.variables {
            let mut a: Attrs = vec![
                ("name", var.name.clone()),
                ("valueReference", var.value_reference.to_string()),
                ("description", var.description.clone()),
                ("causality", var.causality.as_str().into()),
                ("variability", var.variability.as_str().into()),
            ];
            if let Some(i) = var.initial {
                a.push(("initial", initial_attr(i).into()));
            }
            element(w, "ScalarVariable", &a, |w| type_element(w, var))?;
        }
        Ok(())
    })
}

/// `Outputs` and `InitialUnknowns`, without `dependencies` ("depends on all").
fn model_structure<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo) -> io::Result<()> {
    // 1-based indices into ModelVariables, ascending.
    let indices = |pred: &dyn Fn(&Variable) -> bool| -> Vec<usize> {
        info.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| pred(v))
            .map(|(i, _)| i + 1)
            .collect()
    };
    let outputs = indices(&|v| v.causality == Causality::Output);
    let initial_unknowns = indices(&is_initial_unknown);
    element(w, "ModelStructure", &vec![], |w| {
        unknowns(w, "Outputs", &outputs)?;
        unknowns(w, "InitialUnknowns", &initial_unknowns)
    })
}

/// A list of ModelStructure (`Outputs`, `InitialUnknowns`), left out when empty.
fn unknowns<W: io::Write>(w: &mut Writer<W>, list: &str, indices: &[usize]) -> io::Result<()> {
    if indices.is_empty() {
        return Ok(());
    }
    element(w, list, &vec![], |w| {
        indices
            .iter()
            .try_for_each(|i| empty(w, "Unknown", &vec![("index", i.to_string())]))
    })
}

/// The document with the given GUID, without validation.
pub(crate) fn render(info: &ModelInfo, guid: &str) -> Result<String, String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut w, info, guid).map_err(|e| format!("writing modelDescription.xml: {e}"))?;
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).map_err(|e| format!("modelDescription.xml is not UTF-8: {e}"))
}

/// modelDescription.xml for a model: validates the table first, then writes
/// the document with the GUID of [`crate::guid::guid`].
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    validate(info)?;
    let guid = crate::guid::guid(info)?;
    render(info, &guid)
}
