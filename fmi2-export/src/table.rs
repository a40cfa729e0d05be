//! A builder for a model's variable table ([`ModelInfo::variables`]) that hands
//! out the value references itself.
//!
//! The export layer indexes [`Values`] by value reference, contiguous from 0 per
//! base type in table order ([`ValueRef`], checked by [`crate::validate`]). An
//! FMU crate also names those value references as constants (its `vr` module)
//! to read and write `Values` without a lookup. The builder numbers each
//! variable it pushes with the next free value reference of its base type, so
//! the table is contiguous by construction, and the `expect_*_at` checks tie
//! the constants to it: when a variable is added, removed or moved without the
//! constants following, building the table panics (at the first `info()`, in
//! every test) instead of writing a modelDescription.xml whose value references
//! no longer mean what the model reads.
//!
//! [`ModelInfo::variables`]: crate::ModelInfo::variables
//! [`Values`]: crate::Values
//! [`ValueRef`]: crate::ValueRef

use crate::model::{Causality, Initial, ValueRef, VarType, Variability, Variable};

/// The variable table under construction: the rows pushed so far and the next
/// value reference of each base type.
///
/// ```
/// use fmi2_export::{Causality, TableBuilder, VarType, Variability};
///
/// let mut b = TableBuilder::new();
/// b.expect_real_at(0, "x");
/// b.real("x", "Position", Causality::Output, Variability::Continuous, None, Some("m"));
/// b.expect_real_at(1, "k");
/// b.real("k", "Stiffness", Causality::Parameter, Variability::Fixed, Some(4.0), Some("N/m"));
/// b.expect_integer_at(0, "steps");
/// b.push(
///     "steps",
///     "Internal steps per communication step",
///     Causality::Parameter,
///     Variability::Fixed,
///     VarType::Integer { start: Some(1), min: Some(1), max: None },
/// );
/// let vars = b.finish();
/// assert_eq!(vars[2].value_reference, 0); // the first Integer
/// ```
#[derive(Clone, Debug, Default)]
pub struct TableBuilder {
    vars: Vec<Variable>,
    next_real: ValueRef,
    next_integer: ValueRef,
    next_boolean: ValueRef,
}

impl TableBuilder {
    /// An empty table: the first variable of each base type gets value reference 0.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a variable of any base type with the next value reference of that
    /// type.
    ///
    /// `initial` is written out as `calculated` for an output, which the model
    /// computes (legal for discrete and continuous outputs, not for constant
    /// ones), and left out otherwise, so that the FMI 2.0 table "default of
    /// initial" applies ([`crate::validate::default_initial`]; an input takes
    /// none).
    pub fn push(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        var_type: VarType,
    ) {
        let next = match var_type {
            VarType::Real { .. } => &mut self.next_real,
            VarType::Integer { .. } => &mut self.next_integer,
            VarType::Boolean { .. } => &mut self.next_boolean,
        };
        let value_reference = *next;
        *next += 1;
        let initial = match causality {
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        };
        self.vars.push(Variable {
            name: name.into(),
            value_reference,
            description: description.into(),
            causality,
            variability,
            initial,
            var_type,
        });
    }

    /// Appends a Real without `min`/`max`, the common case (see [`Self::push`]).
    /// `unit` must be one of the model's [`crate::ModelInfo::units`].
    pub fn real(
        &mut self,
        name: impl Into<String>,
        description: impl Into<String>,
        causality: Causality,
        variability: Variability,
        start: Option<f64>,
        unit: Option<&'static str>,
    ) {
        let var_type = VarType::Real {
            start,
            unit,
            min: None,
            max: None,
        };
        self.push(name, description, causality, variability, var_type)
    }

    /// Panics unless the next Real gets value reference `offset`: the layout
    /// check of the model's constant for `what` (see the module documentation).
    pub fn expect_real_at(&self, offset: usize, what: &str) {
        expect_at("Real", self.next_real, offset, what);
    }

    /// As [`Self::expect_real_at`], for the next Integer.
    pub fn expect_integer_at(&self, offset: usize, what: &str) {
        expect_at("Integer", self.next_integer, offset, what);
    }

    /// As [`Self::expect_real_at`], for the next Boolean.
    pub fn expect_boolean_at(&self, offset: usize, what: &str) {
        expect_at("Boolean", self.next_boolean, offset, what);
    }

    /// The table, in the order the variables were pushed (the order of
    /// modelDescription.xml's ModelVariables and of the GUID's input).
    pub fn finish(self) -> Vec<Variable> {
        self.vars
    }
}

fn expect_at(base_type: &str, next: ValueRef, offset: usize, what: &str) {
    assert!(
        next as usize == offset,
        "value-reference layout of {what} drifted: the next {base_type} gets value reference \
         {next}, the model's constant says {offset}"
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    fn integer(start: i32) -> VarType {
        VarType::Integer {
            start: Some(start),
            min: None,
            max: None,
        }
    }

    fn boolean(start: bool) -> VarType {
        VarType::Boolean { start: Some(start) }
    }

    /// Rows pushed with the base types interleaved, as a model may.
    fn mixed() -> TableBuilder {
        use Causality::*;
        use Variability::*;
        let mut b = TableBuilder::new();
        b.real("r0", "", Input, Continuous, Some(0.0), None);
        b.push("i0", "", Parameter, Fixed, integer(1));
        b.real("r1", "", Output, Continuous, None, Some("m"));
        b.push("b0", "", Parameter, Fixed, boolean(true));
        b.push("i1", "", Parameter, Fixed, integer(2));
        b.real("r2", "", Parameter, Fixed, Some(1.5), Some("m"));
        b.push("b1", "", Output, Discrete, boolean(false));
        b
    }

    #[test]
    fn value_references_are_consecutive_per_base_type_in_push_order() {
        let vars = mixed().finish();
        let names_and_refs: Vec<(&str, ValueRef)> = vars
            .iter()
            .map(|v| (v.name.as_str(), v.value_reference))
            .collect();
        assert_eq!(
            names_and_refs,
            [
                ("r0", 0),
                ("i0", 0),
                ("r1", 1),
                ("b0", 0),
                ("i1", 1),
                ("r2", 2),
                ("b1", 1),
            ]
        );
    }

    #[test]
    fn layout_checks_pass_on_the_next_value_reference_of_each_type() {
        let b = mixed();
        b.expect_real_at(3, "end of Real variables");
        b.expect_integer_at(2, "end of Integer variables");
        b.expect_boolean_at(2, "end of Boolean variables");
        let empty = TableBuilder::new();
        empty.expect_real_at(0, "first Real");
        empty.expect_integer_at(0, "first Integer");
        empty.expect_boolean_at(0, "first Boolean");
    }

    #[test]
    fn layout_checks_panic_naming_what_drifted_and_both_value_references() {
        let b = mixed();
        let checks: [(&dyn Fn(), &str); 3] = [
            (
                &|| b.expect_real_at(4, "zeta"),
                "value-reference layout of zeta drifted: the next Real gets value reference 3, \
                 the model's constant says 4",
            ),
            (
                &|| b.expect_integer_at(1, "steps"),
                "value-reference layout of steps drifted: the next Integer gets value reference 2, \
                 the model's constant says 1",
            ),
            (
                &|| TableBuilder::new().expect_boolean_at(1, "flag"),
                "value-reference layout of flag drifted: the next Boolean gets value reference 0, \
                 the model's constant says 1",
            ),
        ];
        for (check, expected) in checks {
            let payload =
                std::panic::catch_unwind(std::panic::AssertUnwindSafe(check)).expect_err(expected);
            assert_eq!(
                payload.downcast_ref::<String>().map(String::as_str),
                Some(expected)
            );
        }
    }

    #[test]
    fn outputs_are_calculated_and_other_causalities_leave_initial_out() {
        use Causality::*;
        use Variability::*;
        let mut b = TableBuilder::new();
        for (k, causality) in [Parameter, CalculatedParameter, Input, Output, Local]
            .into_iter()
            .enumerate()
        {
            b.real(format!("r{k}"), "", causality, Continuous, None, None);
            b.push(format!("i{k}"), "", causality, Discrete, integer(0));
            b.push(format!("b{k}"), "", causality, Discrete, boolean(false));
        }
        for v in b.finish() {
            let expected = (v.causality == Output).then_some(Initial::Calculated);
            assert_eq!(v.initial, expected, "{}", v.name);
        }
    }

    #[test]
    fn real_keeps_its_arguments_and_leaves_min_max_out() {
        let mut b = TableBuilder::new();
        b.real(
            "xi[1]",
            "x, base position north (NED)",
            Causality::Output,
            Variability::Continuous,
            None,
            Some("m"),
        );
        assert_eq!(
            b.finish(),
            [Variable {
                name: "xi[1]".into(),
                value_reference: 0,
                description: "x, base position north (NED)".into(),
                causality: Causality::Output,
                variability: Variability::Continuous,
                initial: Some(Initial::Calculated),
                var_type: VarType::Real {
                    start: None,
                    unit: Some("m"),
                    min: None,
                    max: None,
                },
            }]
        );
    }
}
