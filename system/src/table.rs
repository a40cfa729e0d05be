//! THE connection table of the tracking system: which FMU variables are
//! connected, and which outputs are declared so that every master can record
//! them. Everything else (the .ssd, the OSP file, the Rust master's wiring)
//! is derived from these tables.

use crate::{CONTROLLER, CONTROLLER_ID, PLANT, PLANT_ID};

/// The components: (instance name, modelIdentifier). The order is the Rust
/// master's Gauss-Seidel stepping order (see `cosim`): the controller first,
/// so that it samples xi(t) and its command acts on the plant over the same
/// step. Jacobi masters ignore the order.
pub const COMPONENTS: [(&str, &str); 2] = [(CONTROLLER, CONTROLLER_ID), (PLANT, PLANT_ID)];

/// THE connection table: (start element, start array, end element, end array,
/// length). Array `a` of length `n` stands for the FMI structured names
/// `a[1]` .. `a[n]`, connected element by element.
pub const CONNECTIONS: [(&str, &str, &str, &str, usize); 5] = [
    // The controller measures the configuration xi = [eta1; eta2; q] (eq. 4);
    // velocities are not measured (the observer of eqs. 10-11 estimates them).
    (PLANT, "xi", CONTROLLER, "xi", 14),
    // The forces the plant applied over the last step, for the observer's
    // J M^-1 tau of eq. (10): with them (and observer_force_source = 1) the
    // observer is right in a Jacobi master, where the plant applies each
    // command one step later than in a Gauss-Seidel one.
    (PLANT, "thrust_applied", CONTROLLER, "thrust_measured", 7),
    (PLANT, "tau_q_applied", CONTROLLER, "tau_q_measured", 8),
    // Thruster forces and joint torques of eq. (2).
    (CONTROLLER, "tau_thr", PLANT, "tau_thr", 7),
    (CONTROLLER, "tau_q", PLANT, "tau_q", 8),
];

/// Which plant output drives the controller's measurement input `xi`: the one variant
/// parameter of [`CONNECTIONS`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Measurement {
    /// `plant.xi[i] -> controller.xi[i]`: the true configuration (the default system,
    /// `aiauv_tracking.ssp`).
    True,
    /// `plant.xi_measured[i] -> controller.xi[i]`: xi through the plant's sensor model
    /// (noise, bias, quantisation, dropout; all off by default, when it equals xi bit for
    /// bit), `aiauv_tracking_sensed.ssp`.
    Sensed,
}

impl Measurement {
    pub const ALL: [Measurement; 2] = [Measurement::True, Measurement::Sensed];

    /// The plant output (array) connected to `controller.xi`.
    pub fn plant_output(self) -> &'static str {
        match self {
            Measurement::True => "xi",
            Measurement::Sensed => "xi_measured",
        }
    }
}

/// [`CONNECTIONS`] with the controller's measurement `xi` driven by `m`'s plant output: the
/// same table, one start array swapped.
pub fn connections(
    m: Measurement,
) -> [(
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    usize,
); 5] {
    CONNECTIONS.map(|c| match c {
        (PLANT, "xi", CONTROLLER, "xi", n) => (PLANT, m.plant_output(), CONTROLLER, "xi", n),
        other => other,
    })
}

/// [`OBSERVED`] for `m`: with the sensed measurement the true `plant.xi` is no longer
/// connected, so it is declared here, for every master to record it beside what the
/// controller saw.
pub fn observed(m: Measurement) -> Vec<(&'static str, &'static str, usize)> {
    let mut o = OBSERVED.to_vec();
    if m == Measurement::Sensed {
        o.insert(0, (PLANT, "xi", 14));
    }
    o
}

/// Outputs declared as connectors (beyond the connected ones) so that every
/// master can record them: (element, array, length, with the index range).
pub const OBSERVED: [(&str, &str, usize); 8] = [
    (PLANT, "zeta", 14),
    (PLANT, "ee_position", 3),
    (PLANT, "ee_euler", 3),
    (CONTROLLER, "xi_d", 14),
    (CONTROLLER, "zeta_d", 14),
    (CONTROLLER, "sigma", 14),
    (CONTROLLER, "alpha", 14),
    (CONTROLLER, "ee_error", 6),
];

/// The element names `name[1]` .. `name[n]`.
pub fn array_names(name: &str, n: usize) -> Vec<String> {
    (1..=n).map(|i| format!("{name}[{i}]")).collect()
}
