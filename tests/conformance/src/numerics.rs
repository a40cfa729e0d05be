//! The magnitude sweep of the FMI 2.0 and 3.0 suites: the magnitudes every
//! input is set to, the saturation parameters moved out of the way, and the
//! check of the message of a step that fails on a non-finite value.

/// The plant's parameters (base names) whose saturation would hide a
/// blow-up; set to 1e300 in the sweep. (The controller's parameters of the
/// same names are its model of the plant, and stay.)
pub const SATURATIONS: [&str; 2] = ["thrust_max", "tau_q_max"];

/// The name of a variable without its `[index]`.
pub fn base_name(name: &str) -> &str {
    name.split('[').next().unwrap()
}

/// Whether `name` (scalar `x[3]` or array `x`) of FMU `id` is one of
/// [`SATURATIONS`].
pub fn is_saturation(id: &str, name: &str) -> bool {
    id == "aiauv_plant" && SATURATIONS.contains(&base_name(name))
}

/// +-1e0 .. +-1e300 (every 20th decade; every 100th under valgrind).
pub fn magnitudes() -> Vec<f64> {
    (0..=300)
        .step_by(crate::budget::count(20, 100))
        .flat_map(|e| [10f64.powi(e), -(10f64.powi(e))])
        .collect()
}

/// Names a message may use for "the variable": the FMI variable names (base
/// names) and the state quantities of the dynamics library.
pub fn variable_names<'a>(names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut names: Vec<String> = names.map(|n| base_name(n).to_string()).collect();
    names.extend(["eta1", "orientation", "zeta", "thrust", "q["].map(String::from));
    names.sort();
    names.dedup();
    names
}

/// The message of a step from `t` that failed: it gives the time and names
/// the variable.
pub fn check_fault_message(id: &str, what: &str, text: &str, t: f64, names: &[String]) {
    let time = format!("{t}");
    assert!(
        text.contains(&time),
        "{id}: {what}: the message should give the time {time}: {text}"
    );
    assert!(
        names.iter().any(|n| text.contains(n.as_str())),
        "{id}: {what}: the message should name the variable: {text}"
    );
}
