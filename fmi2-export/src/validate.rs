//! The FMI 2.0 rules a variable table must obey (FMI 2.0.4 section 2.2.7, the
//! causality/variability/initial tables), checked in Rust before any XML is
//! written and again at fmi2Instantiate, so an illegal table can never ship.

use std::collections::HashSet;

use crate::logging::STANDARD_LOG_CATEGORIES;
use crate::model::{Causality, Initial, ModelInfo, VarType, Variability, Variable};

/// The `initial` a variable has when the attribute is left out (FMI 2.0 table
/// "default of initial"), `None` where the attribute is not allowed at all.
pub fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Parameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Local, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(Initial::Calculated),
        _ => None,
    }
}

/// The values of `initial` the standard allows for a combination (empty: the
/// combination itself is illegal or takes no `initial`).
pub fn allowed_initials(causality: Causality, variability: Variability) -> &'static [Initial] {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (causality, variability) {
        (C::Parameter, V::Fixed | V::Tunable) => &[I::Exact],
        (C::CalculatedParameter | C::Local, V::Fixed | V::Tunable) => &[I::Calculated, I::Approx],
        (C::Output | C::Local, V::Constant) => &[I::Exact],
        (C::Output | C::Local, V::Discrete | V::Continuous) => {
            &[I::Calculated, I::Exact, I::Approx]
        }
        _ => &[],
    }
}

/// Whether a causality/variability combination is legal (FMI 2.0 table of
/// combinations: e.g. an input cannot be fixed, a parameter cannot be continuous).
pub fn legal_combination(causality: Causality, variability: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    matches!(
        (causality, variability),
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable)
            | (C::Input, V::Discrete | V::Continuous)
            | (C::Output, V::Constant | V::Discrete | V::Continuous)
            | (C::Local, _)
            | (C::Independent, V::Continuous)
    )
}

/// `initial` as written or, if absent, its default.
pub fn effective_initial(var: &Variable) -> Option<Initial> {
    var.initial
        .or_else(|| default_initial(var.causality, var.variability))
}

/// Whether the standard requires a start value (initial exact/approx, or an
/// input), forbids one (initial calculated, independent), or neither applies.
fn start_required(var: &Variable) -> Option<bool> {
    match (var.causality, effective_initial(var)) {
        (Causality::Input, _) => Some(true),
        (Causality::Independent, _) => Some(false),
        (_, Some(Initial::Exact | Initial::Approx)) => Some(true),
        (_, Some(Initial::Calculated)) => Some(false),
        (_, None) => None,
    }
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `variableNamingConvention="structured"` without quoted names:
/// `ident([n](,n)*)?(.ident([n])?)*` with 1-based indices written without
/// leading zeros, e.g. `xi[3]`, `body.v[1]`.
pub fn is_structured_name(name: &str) -> bool {
    !name.is_empty()
        && name.split('.').all(|part| {
            let (ident, rest) = match part.find('[') {
                Some(i) => (&part[..i], &part[i..]),
                None => (part, ""),
            };
            if !is_identifier(ident) {
                return false;
            }
            if rest.is_empty() {
                return true;
            }
            let Some(inner) = rest.strip_prefix('[').and_then(|r| r.strip_suffix(']')) else {
                return false;
            };
            inner.split(',').all(|n| {
                !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()) && !n.starts_with('0')
            })
        })
}

fn check_range<T: PartialOrd + Copy + std::fmt::Debug>(
    name: &str,
    start: Option<T>,
    min: Option<T>,
    max: Option<T>,
) -> Result<(), String> {
    if let (Some(lo), Some(hi)) = (min, max)
        && lo > hi
    {
        return Err(format!("variable `{name}`: min {lo:?} > max {hi:?}"));
    }
    if let Some(s) = start
        && (min.is_some_and(|lo| s < lo) || max.is_some_and(|hi| s > hi))
    {
        return Err(format!(
            "variable `{name}`: start {s:?} outside [min {min:?}, max {max:?}]"
        ));
    }
    Ok(())
}

/// Checks a model description against the FMI 2.0 rules; the message names the
/// first offending item and the rule.
pub fn validate(info: &ModelInfo) -> Result<(), String> {
    check_model_attributes(info)?;
    let unit_names = declared_units(info)?;
    check_log_categories(info)?;
    check_variables(info, &unit_names)
}

/// The attributes of fmiModelDescription, CoSimulation and DefaultExperiment.
fn check_model_attributes(info: &ModelInfo) -> Result<(), String> {
    if !is_identifier(info.model_identifier) {
        return Err(format!(
            "modelIdentifier `{}` is not a C identifier (it names the shared library and may prefix its functions)",
            info.model_identifier
        ));
    }
    if info.model_name.is_empty() {
        return Err("modelName is empty".into());
    }
    let de = &info.default_experiment;
    if !(de.start_time.is_finite() && de.stop_time.is_finite() && de.stop_time > de.start_time) {
        return Err(format!(
            "DefaultExperiment: expected finite startTime < stopTime, got {} and {}",
            de.start_time, de.stop_time
        ));
    }
    if !(de.step_size.is_finite() && de.step_size > 0.0) {
        return Err(format!(
            "DefaultExperiment: expected stepSize > 0, got {}",
            de.step_size
        ));
    }
    if info.capabilities.can_serialize_fmu_state && !info.capabilities.can_get_and_set_fmu_state {
        return Err("canSerializeFMUstate requires canGetAndSetFMUstate".into());
    }
    Ok(())
}

/// The names of UnitDefinitions, each non-empty and declared once.
fn declared_units(info: &ModelInfo) -> Result<HashSet<&'static str>, String> {
    let mut unit_names = HashSet::new();
    for u in &info.units {
        if u.name.is_empty() || !unit_names.insert(u.name) {
            return Err(format!("unit `{}` is empty or declared twice", u.name));
        }
    }
    Ok(unit_names)
}

/// The model's log categories and the standard ones the export layer adds:
/// each non-empty and declared once.
fn check_log_categories(info: &ModelInfo) -> Result<(), String> {
    let mut categories = HashSet::new();
    for (name, _) in info
        .log_categories
        .iter()
        .chain(STANDARD_LOG_CATEGORIES.iter())
    {
        if name.is_empty() || !categories.insert(*name) {
            return Err(format!(
                "log category `{name}` is empty or declared twice (the export layer adds {:?})",
                STANDARD_LOG_CATEGORIES.map(|c| c.0)
            ));
        }
    }
    Ok(())
}

/// Every ModelVariable, in table order, then the table as a whole (at most one
/// independent variable).
fn check_variables(info: &ModelInfo, unit_names: &HashSet<&str>) -> Result<(), String> {
    let mut names = HashSet::new();
    // The value reference the next Real, Integer and Boolean must have.
    let mut next = [0u32; 3];
    let mut independent = 0;
    for var in &info.variables {
        let name = var.name.as_str();
        if !is_structured_name(name) {
            return Err(format!(
                "variable name `{name}` does not follow the structured naming convention"
            ));
        }
        if !names.insert(name) {
            return Err(format!("variable name `{name}` is used twice"));
        }
        if var.description.trim().is_empty() {
            return Err(format!("variable `{name}` has no description"));
        }
        check_value_reference(var, &mut next)?;
        check_causality(var)?;
        if var.causality == Causality::Independent {
            independent += 1;
        }
        let has_start = check_type(var, unit_names)?;
        check_start(var, has_start)?;
    }
    if independent > 1 {
        return Err("at most one variable can be independent".into());
    }
    Ok(())
}

/// Value references are contiguous from 0 per base type in table order (what
/// [`crate::Values`] is indexed by); `next` holds the next one of each type.
fn check_value_reference(var: &Variable, next: &mut [u32; 3]) -> Result<(), String> {
    let (next, type_name) = match var.var_type {
        VarType::Real { .. } => (&mut next[0], "Real"),
        VarType::Integer { .. } => (&mut next[1], "Integer"),
        VarType::Boolean { .. } => (&mut next[2], "Boolean"),
    };
    if var.value_reference != *next {
        return Err(format!(
            "variable `{}`: {type_name} value references must be contiguous from 0 in table order; expected {}, got {}",
            var.name, *next, var.value_reference
        ));
    }
    *next += 1;
    Ok(())
}

/// Causality, variability and initial together (the FMI 2.0 tables of
/// combinations and of initial).
fn check_causality(var: &Variable) -> Result<(), String> {
    let name = var.name.as_str();
    if !legal_combination(var.causality, var.variability) {
        return Err(format!(
            "variable `{name}`: causality {:?} with variability {:?} is not allowed by FMI 2.0",
            var.causality, var.variability
        ));
    }
    if var.variability == Variability::Continuous && !matches!(var.var_type, VarType::Real { .. }) {
        return Err(format!(
            "variable `{name}`: only Real variables can be continuous"
        ));
    }
    if var.causality == Causality::Independent
        && (!matches!(var.var_type, VarType::Real { start: None, .. }) || var.initial.is_some())
    {
        return Err(format!(
            "variable `{name}`: the independent variable must be Real, without start or initial"
        ));
    }
    if let Some(initial) = var.initial {
        let allowed = allowed_initials(var.causality, var.variability);
        if !allowed.contains(&initial) {
            return Err(format!(
                "variable `{name}`: initial {initial:?} not allowed for causality {:?}, variability {:?}; allowed: {allowed:?}",
                var.causality, var.variability
            ));
        }
    }
    Ok(())
}

/// The type element's attributes: finite Real values, a declared unit, start
/// within [min, max]. Returns whether the variable has a start value.
fn check_type(var: &Variable, unit_names: &HashSet<&str>) -> Result<bool, String> {
    let name = var.name.as_str();
    match &var.var_type {
        VarType::Real {
            start,
            unit,
            min,
            max,
        } => {
            for (what, v) in [("start", start), ("min", min), ("max", max)] {
                if v.is_some_and(|v| !v.is_finite()) {
                    return Err(format!("variable `{name}`: {what} must be finite"));
                }
            }
            if let Some(u) = unit
                && !unit_names.contains(u)
            {
                return Err(format!(
                    "variable `{name}`: unit `{u}` is not declared in UnitDefinitions"
                ));
            }
            check_range(name, *start, *min, *max)?;
            Ok(start.is_some())
        }
        VarType::Integer { start, min, max } => {
            check_range(name, *start, *min, *max)?;
            Ok(start.is_some())
        }
        VarType::Boolean { start } => Ok(start.is_some()),
    }
}

/// A start value exactly where the standard requires one ([`start_required`]).
fn check_start(var: &Variable, has_start: bool) -> Result<(), String> {
    let problem = match start_required(var) {
        Some(true) if !has_start => "needs a start value",
        Some(false) if has_start => "must not have a start value",
        _ => return Ok(()),
    };
    Err(format!(
        "variable `{}` ({:?}, initial {:?}) {problem}",
        var.name,
        var.causality,
        effective_initial(var)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn structured_names() {
        for ok in ["x", "xi[1]", "tau_thr[7]", "a.b[2].c", "m[1,2]", "_x"] {
            assert!(is_structured_name(ok), "{ok}");
        }
        for bad in [
            "", "1x", "xi[0]", "xi[01]", "xi[]", "xi[1", "a..b", "x y", "xi[1]x",
        ] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }

    #[test]
    fn combinations_follow_the_standard() {
        use Causality as C;
        use Variability as V;
        assert!(!legal_combination(C::Input, V::Fixed));
        assert!(!legal_combination(C::Parameter, V::Continuous));
        assert!(!legal_combination(C::Independent, V::Discrete));
        assert!(legal_combination(C::Output, V::Continuous));
        assert_eq!(default_initial(C::Input, V::Continuous), None);
        assert_eq!(
            default_initial(C::Output, V::Continuous),
            Some(Initial::Calculated)
        );
        assert_eq!(
            default_initial(C::Parameter, V::Tunable),
            Some(Initial::Exact)
        );
        assert!(allowed_initials(C::Parameter, V::Fixed) == [Initial::Exact]);
    }
}
