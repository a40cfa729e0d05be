//! Timed changes of FMU variables during a run (`--set-at T:C.V=X`): the
//! one place the concept lives. The changes are resolved against the FMUs and
//! the connections before any FMU code runs, sorted by time once, and then
//! walked with a cursor by the stepping loop (no allocation in the loop).
//!
//! When: a change for time T is applied at the first communication point
//! t_k >= T - h/2 (the one nearest T; so T = 20 with h = 1 ms is applied at
//! t_20000 whatever its rounding), right before the step from t_k, before any
//! output is read or input set for that step. Both orderings call the same
//! [`Schedule::apply_due`] at the top of the communication step, so they
//! apply a change at the same t_k. Changes due at the same point are applied
//! in the order given. A change at or before the start time is applied before
//! the first step, after initialisation.
//!
//! What: an input, or a parameter with variability tunable, of one component
//! (fixed parameters can change only before initialisation: `--set`). An
//! input that a connection drives is refused: the connection would set it
//! again before the next step.

use aiauv_system::{ParamValue, SystemDescription};

use crate::error::MasterError;
use crate::fmu::{Causality, Fmu, Slave, Variability};
use crate::wiring::{Typed, typed};

/// One requested change: from time `time` [s], `component.variable = value`.
#[derive(Clone, Debug, PartialEq)]
pub struct TimedSet {
    pub time: f64,
    pub component: String,
    pub variable: String,
    pub value: ParamValue,
}

impl std::fmt::Display for TimedSet {
    /// The command-line form, `20:plant.current_ned[1]=0.0`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}:{}.{}={}",
            self.time, self.component, self.variable, self.value
        )
    }
}

/// `component.variable=value` (the form of `--set`): a Boolean for
/// true/false, an Integer for a number without '.' or 'e', else a Real.
pub fn parse_set(s: &str) -> Result<(String, String, ParamValue), String> {
    let bad = || format!("'{s}': expected component.variable=value, e.g. controller.L[1]=8");
    let (lhs, value) = s.split_once('=').ok_or_else(bad)?;
    let (comp, var) = lhs.split_once('.').ok_or_else(bad)?;
    let v = match value.trim() {
        "true" => ParamValue::Boolean(true),
        "false" => ParamValue::Boolean(false),
        t => match t.parse::<i32>() {
            Ok(i) if !t.contains('.') && !t.contains('e') => ParamValue::Integer(i),
            _ => ParamValue::Real(t.parse::<f64>().map_err(|_| bad())?),
        },
    };
    Ok((comp.to_string(), var.to_string(), v))
}

/// `time:component.variable=value` (the form of `--set-at` and of
/// [`TimedSet`]'s Display), a time >= 0 s.
pub fn parse_set_at(s: &str) -> Result<TimedSet, String> {
    let bad = |why: &str| {
        format!(
            "'{s}': {why}; expected time:component.variable=value with a time >= 0 s, \
             e.g. 20:plant.current_ned[1]=0"
        )
    };
    let (t, set) = s
        .split_once(':')
        .ok_or_else(|| bad("no ':' after the time"))?;
    let time = t
        .trim()
        .parse::<f64>()
        .map_err(|_| bad(&format!("'{t}' is not a number")))?;
    if !(time.is_finite() && time >= 0.0) {
        return Err(bad(&format!("the time {t} is not a finite number >= 0")));
    }
    let (component, variable, value) =
        parse_set(set).map_err(|_| bad("no component.variable=value after the ':'"))?;
    Ok(TimedSet {
        time,
        component,
        variable,
        value,
    })
}

/// A change as the run made it: the request (the value converted to the
/// variable's type) and the communication point it was applied at.
#[derive(Clone, Debug, PartialEq)]
pub struct AppliedChange {
    pub set: TimedSet,
    /// None: the run ended (or failed) before the change was due.
    pub applied_at: Option<f64>,
}

struct Change {
    time: f64,
    slave: usize,
    vr: [u32; 1],
    value: Typed,
}

/// The resolved changes in time order and the cursor of the next one due.
pub(crate) struct Schedule {
    changes: Vec<Change>,
    /// The requests, in the same order as `changes`, with their application times.
    record: Vec<AppliedChange>,
    next: usize,
}

impl Schedule {
    /// Resolves `sets` against the system's FMUs and connections; every
    /// problem is a usage error naming the change, before the run starts.
    pub(crate) fn resolve(
        sys: &SystemDescription,
        fmus: &[Fmu],
        sets: &[TimedSet],
    ) -> Result<Schedule, MasterError> {
        let mut order: Vec<usize> = (0..sets.len()).collect();
        // Stable: changes at one time keep the order they were given in.
        order.sort_by(|&a, &b| sets[a].time.total_cmp(&sets[b].time));
        let mut changes = Vec::with_capacity(sets.len());
        let mut record = Vec::with_capacity(sets.len());
        for &i in &order {
            let s = &sets[i];
            let (change, value) = resolve_one(sys, fmus, s)?;
            changes.push(change);
            record.push(AppliedChange {
                set: TimedSet { value, ..s.clone() },
                applied_at: None,
            });
        }
        Ok(Schedule {
            changes,
            record,
            next: 0,
        })
    }

    /// Applies every change due at the communication point `t` (step `h`);
    /// returns the changes applied.
    pub(crate) fn apply_due(
        &mut self,
        slaves: &mut [Slave],
        t: f64,
        h: f64,
    ) -> Result<&[AppliedChange], MasterError> {
        let first = self.next;
        while let Some(c) = self.changes.get(self.next)
            && c.time <= t + 0.5 * h
        {
            let s = &mut slaves[c.slave];
            match c.value {
                Typed::Real(x) => s.set_real(&c.vr, &[x], t)?,
                Typed::Integer(x) => s.set_integer(&c.vr, &[x], t)?,
                Typed::Boolean(x) => s.set_boolean(&c.vr, &[x], t)?,
            }
            self.record[self.next].applied_at = Some(t);
            self.next += 1;
        }
        Ok(&self.record[first..self.next])
    }

    /// The changes in time order, as applied so far.
    pub(crate) fn record(&self) -> &[AppliedChange] {
        &self.record
    }

    /// The changes in time order, with where they were applied.
    pub(crate) fn into_record(self) -> Vec<AppliedChange> {
        self.record
    }
}

/// One change against the FMU of its component: the loop's form and the
/// value as the FMU takes it.
fn resolve_one(
    sys: &SystemDescription,
    fmus: &[Fmu],
    s: &TimedSet,
) -> Result<(Change, ParamValue), MasterError> {
    let what = format!("--set-at {s}");
    let Some(slave) = sys.components.iter().position(|c| c.name == s.component) else {
        let names: Vec<&str> = sys.components.iter().map(|c| c.name.as_str()).collect();
        return Err(MasterError::Usage(format!(
            "{what}: the system has no component '{}' (it has {})",
            s.component,
            names.join(", ")
        )));
    };
    let fmu = &fmus[slave];
    let Some(info) = fmu.variables.get(&s.variable) else {
        return Err(MasterError::Usage(format!(
            "{what}: {} has no variable '{}'{}",
            fmu.file,
            s.variable,
            fmu.similar_names(&s.variable)
        )));
    };
    let changeable = info.causality == Causality::Input
        || (info.causality == Causality::Parameter && info.variability == Variability::Tunable);
    if !changeable {
        return Err(MasterError::Usage(format!(
            "{what}: {}.{} has causality {} and variability {}; a timed change needs an input or a \
             tunable parameter (a fixed parameter can only be given a start value, with --set)",
            s.component,
            s.variable,
            info.causality.as_str(),
            info.variability.as_str()
        )));
    }
    if let Some(conn) = sys
        .connections
        .iter()
        .find(|c| c.end_element == s.component && c.end_connector == s.variable)
    {
        return Err(MasterError::Usage(format!(
            "{what}: {}.{} is connected to {}.{}, which sets it before every step and would \
             overwrite the change; only inputs no connection drives can be changed",
            s.component, s.variable, conn.start_element, conn.start_connector
        )));
    }
    let Some(value) = typed(info.ty, s.value) else {
        return Err(MasterError::Usage(format!(
            "{what}: {}.{} is {:?}, but the value {} is not",
            s.component, s.variable, info.ty, s.value
        )));
    };
    let as_given = match value {
        Typed::Real(x) => ParamValue::Real(x),
        Typed::Integer(x) => ParamValue::Integer(x),
        Typed::Boolean(b) => ParamValue::Boolean(b != 0),
    };
    Ok((
        Change {
            time: s.time,
            slave,
            vr: [info.vr],
            value,
        },
        as_given,
    ))
}
