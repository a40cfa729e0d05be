//! The system's names resolved against the loaded FMUs, once before the loop:
//! the transfers of the connections, the recorded columns, and the start
//! values grouped per base type. The loop then works on value references only.

use std::collections::HashMap;

use aiauv_system::{ConnectorKind, ParamValue, SystemDescription};

use crate::error::MasterError;
use crate::fmu::{Causality, Fmu, Slave, VarType};

/// A component-to-component transfer: one get on the source, one set on the target.
pub(crate) struct Transfer {
    pub from: usize,
    pub to: usize,
    pub src: Vec<u32>,
    pub dst: Vec<u32>,
    pub buf: Vec<f64>,
}

/// What the loop reads into each row: per component, the value references
/// and the column where they start.
pub(crate) struct Recording {
    pub per_slave: Vec<(usize, Vec<u32>, usize)>,
    pub ncols: usize,
}

/// Start values per component: component -> [(variable, value)], in the order set.
pub(crate) type StartValueMap = HashMap<String, Vec<(String, ParamValue)>>;

/// Start values of one component, split by base type: (value references, values).
#[derive(Default)]
pub(crate) struct StartValues {
    pub reals: (Vec<u32>, Vec<f64>),
    pub ints: (Vec<u32>, Vec<i32>),
    pub bools: (Vec<u32>, Vec<i32>),
}

/// Transfers, grouped per (source, target) pair in connection order.
pub(crate) fn transfers(
    sys: &SystemDescription,
    fmus: &[Fmu],
) -> Result<Vec<Transfer>, MasterError> {
    let index = component_index(sys);
    let mut transfers: Vec<Transfer> = Vec::new();
    for conn in &sys.connections {
        let (from, to) = (
            index[conn.start_element.as_str()],
            index[conn.end_element.as_str()],
        );
        let out = fmus[from].var(
            &conn.start_connector,
            "connection source",
            &[Causality::Output],
        )?;
        let inp = fmus[to].var(
            &conn.end_connector,
            "connection target",
            &[Causality::Input],
        )?;
        for (v, f, name) in [
            (out, &fmus[from], &conn.start_connector),
            (inp, &fmus[to], &conn.end_connector),
        ] {
            if v.ty != VarType::Real {
                return Err(MasterError::Other(format!(
                    "{}.{name} is not a Real: this master connects Real variables only",
                    f.component
                )));
            }
        }
        match transfers.iter_mut().find(|t| t.from == from && t.to == to) {
            Some(t) => {
                t.src.push(out.vr);
                t.dst.push(inp.vr);
                t.buf.push(0.0);
            }
            None => transfers.push(Transfer {
                from,
                to,
                src: vec![out.vr],
                dst: vec![inp.vr],
                buf: vec![0.0],
            }),
        }
    }
    Ok(transfers)
}

fn component_index(sys: &SystemDescription) -> HashMap<&str, usize> {
    sys.components
        .iter()
        .enumerate()
        .map(|(i, c)| (c.name.as_str(), i))
        .collect()
}

/// Recorded columns: `time`, then every Real output connector in .ssd order;
/// a name two components record is prefixed with its component.
pub(crate) fn recording(
    sys: &SystemDescription,
    fmus: &[Fmu],
) -> Result<(Vec<String>, Recording), MasterError> {
    let mut columns = vec!["time".to_string()];
    let mut per_slave = Vec::new();
    let mut names: Vec<(usize, String)> = Vec::new();
    for (i, c) in sys.components.iter().enumerate() {
        let mut vrs = Vec::new();
        let first = columns.len();
        for k in c
            .connectors
            .iter()
            .filter(|k| k.kind == ConnectorKind::Output)
        {
            let v = fmus[i].var(&k.name, "recorded output", &[Causality::Output])?;
            if v.ty != VarType::Real {
                continue;
            }
            vrs.push(v.vr);
            names.push((i, k.name.clone()));
            columns.push(k.name.clone());
        }
        per_slave.push((i, vrs, first));
    }
    for j in 0..names.len() {
        let clash = names.iter().filter(|(_, n)| *n == names[j].1).count() > 1;
        if clash {
            columns[1 + j] = format!("{}.{}", sys.components[names[j].0].name, names[j].1);
        }
    }
    let ncols = columns.len();
    Ok((columns, Recording { per_slave, ncols }))
}

/// The start values of every component: the .ssd's, then the overrides (a
/// later value of the same variable replaces the earlier one). An override
/// of a connected input is kept but warned about: the connection sets that
/// input again before every step.
pub(crate) fn merged_start_values(
    sys: &SystemDescription,
    overrides: &[(String, String, ParamValue)],
) -> Result<(StartValueMap, Vec<String>), MasterError> {
    let mut start_values = StartValueMap::new();
    for c in &sys.components {
        start_values.insert(c.name.clone(), c.parameters.clone());
    }
    let mut warnings = Vec::new();
    for (comp, var, v) in overrides {
        let Some(list) = start_values.get_mut(comp) else {
            return Err(MasterError::Usage(format!(
                "--set {comp}.{var}: the system has no component '{comp}'"
            )));
        };
        if let Some(conn) = sys
            .connections
            .iter()
            .find(|c| c.end_element == *comp && c.end_connector == *var)
        {
            warnings.push(format!(
                "--set {comp}.{var}: this input is connected to {}.{}, which sets it again \
                 before every step; the start value holds only until the first step",
                conn.start_element, conn.start_connector
            ));
        }
        list.retain(|(n, _)| n != var);
        list.push((var.clone(), *v));
    }
    Ok((start_values, warnings))
}

/// Resolves the start values of every component against its FMU. An Integer
/// given for a Real variable (`--set plant.tau_thr[1]=0`) becomes that Real in
/// `values` too, so the report lists what the FMU was given.
pub(crate) fn start_values(
    sys: &SystemDescription,
    fmus: &[Fmu],
    values: &mut StartValueMap,
) -> Result<Vec<StartValues>, MasterError> {
    let mut settable = Vec::new();
    for (i, c) in sys.components.iter().enumerate() {
        let mut s = StartValues::default();
        let list = values.get_mut(&c.name).expect("every component has a list");
        for (name, v) in list.iter_mut() {
            let info = fmus[i].var(
                name,
                "start value",
                &[Causality::Parameter, Causality::Input],
            )?;
            match typed(info.ty, *v) {
                Some(Typed::Real(x)) => {
                    s.reals.0.push(info.vr);
                    s.reals.1.push(x);
                    *v = ParamValue::Real(x);
                }
                Some(Typed::Integer(x)) => {
                    s.ints.0.push(info.vr);
                    s.ints.1.push(x);
                }
                Some(Typed::Boolean(b)) => {
                    s.bools.0.push(info.vr);
                    s.bools.1.push(b);
                }
                None => {
                    return Err(MasterError::UnknownVariable {
                        component: c.name.clone(),
                        fmu: fmus[i].file.clone(),
                        variable: name.clone(),
                        role: "start value".into(),
                        reason: format!("declares it as {:?}, but the system gives {v}", info.ty),
                    });
                }
            }
        }
        settable.push(s);
    }
    Ok(settable)
}

/// A value in the base type of the variable it is for (Booleans as fmi2Boolean).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Typed {
    Real(f64),
    Integer(i32),
    Boolean(i32),
}

/// `v` as a value of a variable of type `ty`: an Integer given for a Real
/// becomes that Real; None when the two do not fit.
pub(crate) fn typed(ty: VarType, v: ParamValue) -> Option<Typed> {
    match (ty, v) {
        (VarType::Real, ParamValue::Real(x)) => Some(Typed::Real(x)),
        (VarType::Real, ParamValue::Integer(x)) => Some(Typed::Real(x as f64)),
        (VarType::Integer | VarType::Enumeration, ParamValue::Integer(x)) => {
            Some(Typed::Integer(x))
        }
        (VarType::Boolean, ParamValue::Boolean(b)) => Some(Typed::Boolean(b as i32)),
        _ => None,
    }
}

/// Sets the inputs of component `to` from the outputs driving them.
pub(crate) fn apply_transfers_into(
    to: usize,
    transfers: &mut [Transfer],
    slaves: &mut [Slave],
    t: f64,
) -> Result<(), MasterError> {
    for tr in transfers.iter_mut().filter(|tr| tr.to == to) {
        slaves[tr.from].get_real(&tr.src, &mut tr.buf, t)?;
        slaves[tr.to].set_real(&tr.dst, &tr.buf, t)?;
    }
    Ok(())
}

/// Reads one row at time `t` into `row` (`rec.ncols` values).
pub(crate) fn record(
    rec: &Recording,
    slaves: &mut [Slave],
    row: &mut [f64],
    t: f64,
) -> Result<(), MasterError> {
    row[0] = t;
    for (i, vrs, first) in &rec.per_slave {
        if vrs.is_empty() {
            continue;
        }
        slaves[*i].get_real(vrs, &mut row[*first..first + vrs.len()], t)?;
    }
    Ok(())
}
