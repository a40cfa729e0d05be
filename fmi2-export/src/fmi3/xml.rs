//! The FMI 3.0 modelDescription.xml and terminalsAndIcons.xml, from the same
//! [`ModelInfo`] as the FMI 2.0 file (through [`super::layout`]).
//!
//! Same choices as the FMI 2.0 writer ([`crate::xml`]): no
//! generationDateAndTime, capabilities exactly as implemented, every
//! `initial` the table gives, shortest round-trip reals. In FMI 3.0 terms:
//! Co-Simulation only, no Event Mode (`hasEventMode="false"`), no early
//! return, no intermediate update, no clocks. ModelStructure lists every
//! output and the initial unknowns by value reference, without dependencies.
//! The instantiationToken is derived like the FMI 2.0 GUID, from this
//! document rendered with an empty token.

use std::io;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use sha2::{Digest, Sha256};

use super::layout::{Base, Layout, Var3, layout};
use crate::logging::all_log_categories;
use crate::model::{Causality, ModelInfo, VarType};
use crate::validate::validate;
use crate::xml::{
    Attrs, default_experiment, element, empty, flag, initial_attr, is_initial_unknown, model_attrs,
    real, unit_definitions,
};

/// `generationTool` attribute of the FMI 3.0 files.
pub const GENERATION_TOOL: &str = concat!(
    "fmi2-export ",
    env!("CARGO_PKG_VERSION"),
    " (Rust, FMI 3.0 layer)"
);

fn root_attrs(info: &ModelInfo, token: &str) -> Attrs<'static> {
    let mut a = vec![
        ("fmiVersion", "3.0".into()),
        ("modelName", info.model_name.into()),
        ("instantiationToken", token.into()),
    ];
    a.extend(model_attrs(info, GENERATION_TOOL));
    a
}

fn co_simulation_attrs(info: &ModelInfo) -> Attrs<'static> {
    let caps = &info.capabilities;
    vec![
        ("modelIdentifier", info.model_identifier.into()),
        ("needsExecutionTool", "false".into()),
        ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
        (
            "canGetAndSetFMUState",
            flag(caps.can_get_and_set_fmu_state).into(),
        ),
        (
            "canSerializeFMUState",
            flag(caps.can_serialize_fmu_state).into(),
        ),
        ("providesDirectionalDerivatives", "false".into()),
        ("providesAdjointDerivatives", "false".into()),
        ("providesPerElementDependencies", "false".into()),
        (
            "canHandleVariableCommunicationStepSize",
            flag(caps.can_handle_variable_communication_step_size).into(),
        ),
        ("maxOutputDerivativeOrder", "0".into()),
        ("providesIntermediateUpdate", "false".into()),
        ("mightReturnEarlyFromDoStep", "false".into()),
        ("canReturnEarlyAfterIntermediateUpdate", "false".into()),
        ("hasEventMode", "false".into()),
    ]
}

/// The start attribute of an array or scalar: the elements' starts separated
/// by spaces, or none when no element has one.
fn start_attr(info: &ModelInfo, var: &Var3) -> Result<Option<String>, String> {
    let starts: Vec<Option<String>> = var
        .rows
        .iter()
        .map(|&i| match &info.variables[i].var_type {
            VarType::Real { start, .. } => start.map(real),
            VarType::Integer { start, .. } => start.map(|x| x.to_string()),
            VarType::Boolean { start } => start.map(|b| flag(b).to_string()),
        })
        .collect();
    if starts.iter().all(Option::is_none) {
        return Ok(None);
    }
    let all: Option<Vec<String>> = starts.into_iter().collect();
    match all {
        Some(s) => Ok(Some(s.join(" "))),
        None => Err(format!(
            "FMI 3.0 array `{}`: some elements have a start value, some not",
            var.name
        )),
    }
}

fn variable<W: io::Write>(w: &mut Writer<W>, info: &ModelInfo, var: &Var3) -> io::Result<()> {
    let mut a: Attrs = vec![
        ("name", var.name.clone()),
        ("valueReference", var.value_reference.to_string()),
        ("description", var.description.clone()),
    ];
    let Some(first) = var.first(info) else {
        // time
        a.push(("causality", "independent".into()));
        a.push(("variability", "continuous".into()));
        return empty(w, "Float64", &a);
    };
    a.push(("causality", first.causality.as_str().into()));
    a.push(("variability", first.variability.as_str().into()));
    if let Some(i) = first.initial {
        a.push(("initial", initial_attr(i).into()));
    }
    match &first.var_type {
        VarType::Real { unit, min, max, .. } => {
            if let Some(u) = unit {
                a.push(("unit", u.to_string()));
            }
            if let Some(x) = min {
                a.push(("min", real(*x)));
            }
            if let Some(x) = max {
                a.push(("max", real(*x)));
            }
        }
        VarType::Integer { min, max, .. } => {
            for (k, v) in [("min", min), ("max", max)] {
                if let Some(x) = v {
                    a.push((k, x.to_string()));
                }
            }
        }
        VarType::Boolean { .. } => {}
    }
    if let Some(s) = start_attr(info, var).map_err(io::Error::other)? {
        a.push(("start", s));
    }
    match var.dimension {
        None => empty(w, var.base.element(), &a),
        Some(n) => element(w, var.base.element(), &a, |w| {
            empty(w, "Dimension", &vec![("start", n.to_string())])
        }),
    }
}

fn model_structure<W: io::Write>(
    w: &mut Writer<W>,
    info: &ModelInfo,
    layout: &Layout,
) -> io::Result<()> {
    let refs = |pred: &dyn Fn(&Var3) -> bool| -> Vec<u32> {
        layout
            .vars
            .iter()
            .filter(|v| pred(v))
            .map(|v| v.value_reference)
            .collect()
    };
    let outputs = refs(&|v| {
        v.first(info)
            .is_some_and(|f| f.causality == Causality::Output)
    });
    let initial = refs(&|v| v.first(info).is_some_and(is_initial_unknown));
    element(w, "ModelStructure", &vec![], |w| {
        for vr in outputs {
            empty(w, "Output", &vec![("valueReference", vr.to_string())])?;
        }
        for vr in initial {
            empty(
                w,
                "InitialUnknown",
                &vec![("valueReference", vr.to_string())],
            )?;
        }
        Ok(())
    })
}

fn write_document<W: io::Write>(
    w: &mut Writer<W>,
    info: &ModelInfo,
    layout: &Layout,
    token: &str,
) -> io::Result<()> {
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    element(w, "fmiModelDescription", &root_attrs(info, token), |w| {
        empty(w, "CoSimulation", &co_simulation_attrs(info))?;
        if !info.units.is_empty() {
            unit_definitions(w, info)?;
        }
        element(w, "LogCategories", &vec![], |w| {
            for (name, description) in all_log_categories(info) {
                // The standard categories name the FMI 2.0 statuses; here the 3.0 ones.
                let description = description.replace("fmi2", "fmi3");
                empty(
                    w,
                    "Category",
                    &vec![("name", name.into()), ("description", description)],
                )?;
            }
            Ok(())
        })?;
        default_experiment(w, info)?;
        element(w, "ModelVariables", &vec![], |w| {
            layout.vars.iter().try_for_each(|v| variable(w, info, v))
        })?;
        model_structure(w, info, layout)
    })
}

fn finish(w: Writer<Vec<u8>>, what: &str) -> Result<String, String> {
    let mut bytes = w.into_inner();
    bytes.push(b'\n');
    String::from_utf8(bytes).map_err(|e| format!("{what} is not UTF-8: {e}"))
}

fn render(info: &ModelInfo, layout: &Layout, token: &str) -> Result<String, String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut w, info, layout, token)
        .map_err(|e| format!("writing the FMI 3.0 modelDescription.xml: {e}"))?;
    finish(w, "modelDescription.xml")
}

/// The instantiationToken: as the FMI 2.0 GUID ([`crate::guid`]), the hash
/// of the FMI 3.0 document rendered with an empty token.
pub fn instantiation_token(info: &ModelInfo) -> Result<String, String> {
    let layout = layout(info)?;
    let canonical = render(info, &layout, "")?;
    Ok(crate::guid::format_uuid(
        &Sha256::digest(canonical.as_bytes()).as_slice()[..16],
    ))
}

/// The FMI 3.0 modelDescription.xml of a model.
pub fn model_description(info: &ModelInfo) -> Result<String, String> {
    validate(info)?;
    let layout = layout(info)?;
    let token = instantiation_token(info)?;
    render(info, &layout, &token)
}

/// terminalsAndIcons/terminalsAndIcons.xml: the model's terminals, or `None`
/// when it declares none.
pub fn terminals_and_icons(info: &ModelInfo) -> Result<Option<String>, String> {
    if info.fmi3.terminals.is_empty() {
        return Ok(None);
    }
    layout(info)?; // every member exists
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let doc = |w: &mut Writer<Vec<u8>>| -> io::Result<()> {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        element(
            w,
            "fmiTerminalsAndIcons",
            &vec![("fmiVersion", "3.0".into())],
            |w| {
                element(w, "Terminals", &vec![], |w| {
                    for t in &info.fmi3.terminals {
                        let attrs = vec![
                            ("name", t.name.into()),
                            ("matchingRule", "bus".into()),
                            ("description", t.description.into()),
                        ];
                        element(w, "Terminal", &attrs, |w| {
                            for (variable, member) in &t.members {
                                empty(
                                    w,
                                    "TerminalMemberVariable",
                                    &vec![
                                        ("variableName", variable.clone()),
                                        ("memberName", member.clone()),
                                        ("variableKind", "signal".into()),
                                    ],
                                )?;
                            }
                            Ok(())
                        })?;
                    }
                    Ok(())
                })
            },
        )
    };
    doc(&mut w).map_err(|e| format!("writing terminalsAndIcons.xml: {e}"))?;
    finish(w, "terminalsAndIcons.xml").map(Some)
}

impl Base {
    /// Whether a value of this base type is read by fmi3Get`name`.
    pub fn is(self, other: Base) -> bool {
        self == other || (self == Base::Time && other == Base::Float64)
    }
}
