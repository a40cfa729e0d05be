//! The FMI 3.0 view of a model's one variable table ([`ModelInfo::variables`]).
//!
//! FMI 2.0 knows only scalars, so the table spells a vector as the structured
//! names `xi[1]` .. `xi[14]`, one row each. FMI 3.0 has arrays; this module
//! groups the rows into FMI 3.0 variables, without a second table:
//! - consecutive rows `a[1]`, `a[2]`, ... `a[n]` become one array `a` with
//!   `<Dimension start="n"/>`, when all elements share unit, type, causality,
//!   variability, initial, min and max;
//! - a vector that mixes units (xi = [eta1; eta2; q] is m, rad, rad) is split
//!   into the parts the model names in [`Fmi3Spec::splits`] (the paper's
//!   eta1 [m], eta2 [rad], q [rad]), each with one unit;
//! - scalars stay scalars with their name;
//! - the independent variable `time` (which FMI 3.0 requires) comes first,
//!   with value reference 0.
//!
//! FMI 3.0 value references are unique across all types; they are numbered
//! 0 (time), 1, 2, ... in table order. Each FMI 3.0 variable keeps the list of
//! the table's per-type value references of its elements ([`Var3::flat`]), so
//! that fmi3Get/SetFloat64 read and write exactly the same [`crate::Values`]
//! the FMI 2.0 layer does: the model sees no difference.

use crate::model::{Causality, Initial, ModelInfo, VarType, Variability, Variable};

/// One split of a mixed-unit vector: the table's array `array` (rows
/// `array[1]`.. in order) becomes the FMI 3.0 arrays `parts`, each (name,
/// number of elements, description of the whole part).
#[derive(Clone, Debug, PartialEq)]
pub struct Split {
    pub array: &'static str,
    pub parts: Vec<(String, usize, String)>,
}

/// A terminal (FMI 3.0 section 2.4.9): a named group of variables that a tool
/// connects in one line. `members` are (FMI 3.0 variable name, member name):
/// each becomes a `TerminalMemberVariable`; with matchingRule "bus" the
/// members of two terminals connect by member name (the plant's
/// `thrust_applied` and the controller's `thrust_measured` are both member
/// `thrust` of the sensor bus).
#[derive(Clone, Debug, PartialEq)]
pub struct Terminal {
    pub name: &'static str,
    pub description: &'static str,
    pub members: Vec<(String, String)>,
}

/// What the FMI 3.0 description adds to the table: the splits and terminals.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Fmi3Spec {
    pub splits: Vec<Split>,
    pub terminals: Vec<Terminal>,
}

/// The base type of an FMI 3.0 variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Base {
    /// The independent variable `time` (Float64, read from the instance's clock).
    Time,
    Float64,
    Int32,
    Boolean,
}

impl Base {
    pub fn element(self) -> &'static str {
        match self {
            Base::Time | Base::Float64 => "Float64",
            Base::Int32 => "Int32",
            Base::Boolean => "Boolean",
        }
    }
}

/// One FMI 3.0 variable.
#[derive(Clone, Debug, PartialEq)]
pub struct Var3 {
    pub name: String,
    pub value_reference: u32,
    pub description: String,
    pub base: Base,
    /// `Some(n)`: an array of n elements; `None`: a scalar.
    pub dimension: Option<usize>,
    /// Indices into [`ModelInfo::variables`] of the elements, in order (empty for time).
    pub rows: Vec<usize>,
    /// The table's per-type value references of the elements, in order.
    pub flat: Vec<u32>,
}

impl Var3 {
    /// Number of values the variable has in fmi3Get*/fmi3Set* (1 for a scalar).
    pub fn len(&self) -> usize {
        self.dimension.unwrap_or(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The first element's row: causality, variability, initial, unit and
    /// range are the same for all elements (checked when the layout is built).
    pub fn first<'a>(&self, info: &'a ModelInfo) -> Option<&'a Variable> {
        self.rows.first().map(|&i| &info.variables[i])
    }

    /// The name of element `k` (0-based) as a master sees it: `eta1[2]`.
    pub fn element_name(&self, k: usize) -> String {
        match self.dimension {
            Some(_) => format!("{}[{}]", self.name, k + 1),
            None => self.name.clone(),
        }
    }
}

/// The FMI 3.0 variables of a model, indexed by their value reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    pub vars: Vec<Var3>,
}

impl Layout {
    pub fn get(&self, vr: u32) -> Option<&Var3> {
        self.vars.get(vr as usize)
    }

    pub fn by_name(&self, name: &str) -> Option<&Var3> {
        self.vars.iter().find(|v| v.name == name)
    }
}

/// `a[k]` as (`a`, k).
fn split_name(name: &str) -> Option<(&str, usize)> {
    let open = name.strip_suffix(']')?.rfind('[')?;
    let k = name[open + 1..name.len() - 1].parse().ok()?;
    Some((&name[..open], k))
}

fn unit_of(v: &Variable) -> Option<&'static str> {
    match v.var_type {
        VarType::Real { unit, .. } => unit,
        _ => None,
    }
}

fn base_of(v: &Variable) -> Base {
    match v.var_type {
        VarType::Real { .. } => Base::Float64,
        VarType::Integer { .. } => Base::Int32,
        VarType::Boolean { .. } => Base::Boolean,
    }
}

/// What must be equal in all elements of one FMI 3.0 array (the start value
/// may differ: arrays carry one start per element).
fn shape(v: &Variable) -> (Base, Causality, Variability, Option<Initial>, String) {
    let range = match v.var_type {
        VarType::Real { unit, min, max, .. } => format!("{unit:?} {min:?} {max:?}"),
        VarType::Integer { min, max, .. } => format!("{min:?} {max:?}"),
        VarType::Boolean { .. } => String::new(),
    };
    (base_of(v), v.causality, v.variability, v.initial, range)
}

/// The description of an array: the part's own (if any), then every element's.
fn array_description(info: &ModelInfo, rows: &[usize], part: Option<&str>) -> String {
    let elements: Vec<String> = rows
        .iter()
        .enumerate()
        .map(|(k, &i)| format!("[{}] {}", k + 1, info.variables[i].description))
        .collect();
    match part {
        Some(p) if !p.is_empty() => format!("{p}: {}", elements.join("; ")),
        _ => elements.join("; "),
    }
}

/// The rows of the table that make one FMI 3.0 variable, from row `i`: the
/// elements `a[1]`, `a[2]`, ... of an array in order, or the scalar alone.
fn element_group(rows: &[Variable], i: usize) -> Result<Vec<usize>, String> {
    let v = &rows[i];
    match split_name(&v.name) {
        Some((array, 1)) => {
            let mut g = vec![i];
            while let Some(next) = rows.get(i + g.len()) {
                match split_name(&next.name) {
                    Some((a, k)) if a == array && k == g.len() + 1 => g.push(i + g.len()),
                    _ => break,
                }
            }
            Ok(g)
        }
        Some((array, k)) => Err(format!(
            "`{}`: element {k} of `{array}` does not follow `{array}[{}]`",
            v.name,
            k - 1
        )),
        None => Ok(vec![i]),
    }
}

/// An FMI 3.0 array has one unit, type, causality, variability and range:
/// the rows `part` of the array `name` must share them.
fn check_one_shape(info: &ModelInfo, name: &str, part: &[usize]) -> Result<(), String> {
    let first = &info.variables[part[0]];
    let Some(other) = part
        .iter()
        .map(|&r| &info.variables[r])
        .find(|e| shape(e) != shape(first))
    else {
        return Ok(());
    };
    let what = if unit_of(other) != unit_of(first) {
        format!(
            "mixes units ({} is {:?}, {} is {:?}): name its parts in the model's FMI 3.0 splits",
            first.name,
            unit_of(first),
            other.name,
            unit_of(other)
        )
    } else {
        format!(
            "mixes types, causalities, variabilities or ranges ({} and {})",
            first.name, other.name
        )
    };
    Err(format!("FMI 3.0 array `{name}` {what}"))
}

/// The layout of `info`: validated (one unit and shape per array, every split
/// matching its vector, names unique, terminal members existing).
pub fn layout(info: &ModelInfo) -> Result<Layout, String> {
    let spec = &info.fmi3;
    let mut vars = vec![Var3 {
        name: "time".into(),
        value_reference: 0,
        description: "Simulation time".into(),
        base: Base::Time,
        dimension: None,
        rows: vec![],
        flat: vec![],
    }];
    let mut used_splits = vec![false; spec.splits.len()];
    let rows = &info.variables;
    let mut i = 0;
    while i < rows.len() {
        let v = &rows[i];
        let group = element_group(rows, i)?;
        i += group.len();
        let mut push = |name: String, rows_of: &[usize], description: String, array: bool| {
            let vr = vars.len() as u32;
            vars.push(Var3 {
                name,
                value_reference: vr,
                description,
                base: base_of(&info.variables[rows_of[0]]),
                dimension: array.then_some(rows_of.len()),
                rows: rows_of.to_vec(),
                flat: rows_of
                    .iter()
                    .map(|&r| info.variables[r].value_reference)
                    .collect(),
            });
        };
        let Some((array, _)) = split_name(&v.name) else {
            push(v.name.clone(), &group, v.description.clone(), false);
            continue;
        };
        let parts: Vec<(String, usize, String)> =
            match spec.splits.iter().position(|s| s.array == array) {
                Some(s) => {
                    used_splits[s] = true;
                    spec.splits[s].parts.clone()
                }
                None => vec![(array.to_string(), group.len(), String::new())],
            };
        let total: usize = parts.iter().map(|p| p.1).sum();
        if total != group.len() {
            return Err(format!(
                "the FMI 3.0 split of `{array}` covers {total} elements, the table has {}",
                group.len()
            ));
        }
        let mut at = 0;
        for (name, n, description) in parts {
            let part = &group[at..at + n];
            at += n;
            check_one_shape(info, &name, part)?;
            let description = array_description(info, part, Some(&description));
            push(name, part, description, true);
        }
    }
    if let Some(s) = used_splits.iter().position(|u| !u) {
        return Err(format!(
            "the FMI 3.0 split of `{}` matches no array of the table",
            spec.splits[s].array
        ));
    }
    let mut names: Vec<&str> = vars.iter().map(|v| v.name.as_str()).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(format!("two FMI 3.0 variables are called `{}`", w[0]));
    }
    let layout = Layout { vars };
    for t in &spec.terminals {
        for (m, _) in &t.members {
            if layout.by_name(m).is_none() {
                return Err(format!(
                    "terminal `{}`: member `{m}` is no FMI 3.0 variable",
                    t.name
                ));
            }
        }
    }
    Ok(layout)
}

/// The base pose and joint angles xi = [eta1; eta2; q] and the velocities
/// zeta = [nu1; nu2; dq] of the paper (eq. 1-4) split by unit, for a model
/// with `n_joints` joints: `parts("xi", ...)` for a vector laid out like xi.
/// `names` are the three part names, `what` the descriptions of the parts.
pub fn generalized_split(
    array: &'static str,
    names: [String; 3],
    what: [String; 3],
    n_joints: usize,
) -> Split {
    let [n1, n2, n3] = names;
    let [w1, w2, w3] = what;
    Split {
        array,
        parts: vec![(n1, 3, w1), (n2, 3, w2), (n3, n_joints, w3)],
    }
}
