//! Names and units of the elements of xi, zeta and the thrusters, as both FMUs
//! write them into their modelDescription.xml (variable descriptions, per-channel
//! gain names): one list, so that the plant's `xi[3]` and the controller's
//! `xi[3]` cannot come to describe different coordinates.
//!
//! The strings end up in the generated modelDescription.xml files and so in the
//! GUIDs: changing one changes both FMUs' descriptions (`cargo xtask check`
//! shows it).

/// One element of xi or zeta: the unit (a unit both FMUs declare), the symbol
/// of the paper and what it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Coordinate {
    pub unit: &'static str,
    /// The paper's symbol, e.g. `phi` or `dq3`.
    pub symbol: &'static str,
    /// What the element is, e.g. `base roll (R = Rz(psi) Ry(theta) Rx(phi))`.
    pub meaning: &'static str,
}

const fn c(unit: &'static str, symbol: &'static str, meaning: &'static str) -> Coordinate {
    Coordinate {
        unit,
        symbol,
        meaning,
    }
}

/// xi = [eta1; eta2; q] (eq. 4): base position (NED), Euler angles, joint angles.
pub const XI: [Coordinate; crate::N_DOF] = [
    c("m", "x", "base position north (NED)"),
    c("m", "y", "base position east (NED)"),
    c("m", "z", "base position down (NED)"),
    c("rad", "phi", "base roll (R = Rz(psi) Ry(theta) Rx(phi))"),
    c("rad", "theta", "base pitch"),
    c("rad", "psi", "base yaw, continuous (no +-pi jumps)"),
    c("rad", "q1", "joint 1 (z axis of link 1)"),
    c("rad", "q2", "joint 2 (y axis of link 2)"),
    c("rad", "q3", "joint 3 (z axis of link 3)"),
    c("rad", "q4", "joint 4 (y axis of link 4)"),
    c("rad", "q5", "joint 5 (z axis of link 5)"),
    c("rad", "q6", "joint 6 (y axis of link 6)"),
    c("rad", "q7", "joint 7 (z axis of link 7)"),
    c("rad", "q8", "joint 8 (y axis of link 8)"),
];

/// zeta = [v; omega; q_dot] (eq. 3): body-fixed base velocities, joint rates.
pub const ZETA: [Coordinate; crate::N_DOF] = [
    c("m/s", "u", "base surge velocity (body frame)"),
    c("m/s", "v", "base sway velocity (body frame)"),
    c("m/s", "w", "base heave velocity (body frame)"),
    c("rad/s", "p", "base roll rate (body frame)"),
    c("rad/s", "q", "base pitch rate (body frame)"),
    c("rad/s", "r", "base yaw rate (body frame)"),
    c("rad/s", "dq1", "joint 1 rate"),
    c("rad/s", "dq2", "joint 2 rate"),
    c("rad/s", "dq3", "joint 3 rate"),
    c("rad/s", "dq4", "joint 4 rate"),
    c("rad/s", "dq5", "joint 5 rate"),
    c("rad/s", "dq6", "joint 6 rate"),
    c("rad/s", "dq7", "joint 7 rate"),
    c("rad/s", "dq8", "joint 8 rate"),
];

/// The thrusters of [`crate::Params::default`], in their order: link and
/// direction of a positive force (link frame).
pub const THRUSTERS: [&str; crate::N_THRUSTERS] = [
    "thruster 1: link 3, +z (down)",
    "thruster 2: link 3, +y (starboard)",
    "thruster 3: link 5, +x (forward), port",
    "thruster 4: link 5, +x (forward), starboard",
    "thruster 5: link 5, +z (down)",
    "thruster 6: link 7, +y (starboard)",
    "thruster 7: link 7, +z (down)",
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Params;

    #[test]
    fn thruster_names_match_the_default_thrusters() {
        let params = Params::default();
        for (k, (name, spec)) in THRUSTERS.iter().zip(&params.thrusters).enumerate() {
            let axis = match spec.direction {
                [1.0, 0.0, 0.0] => "+x",
                [0.0, 1.0, 0.0] => "+y",
                [0.0, 0.0, 1.0] => "+z",
                d => panic!("thruster {} has direction {d:?}", k + 1),
            };
            let expected = format!("thruster {}: link {}, {axis}", k + 1, spec.link + 1);
            assert!(name.starts_with(&expected), "{name} vs {expected}");
        }
    }

    #[test]
    fn xi_and_zeta_units_are_linear_then_angular() {
        for (k, (xi, zeta)) in XI.iter().zip(&ZETA).enumerate() {
            let (xi_unit, zeta_unit) = if k < 3 {
                ("m", "m/s")
            } else {
                ("rad", "rad/s")
            };
            assert_eq!((xi.unit, zeta.unit), (xi_unit, zeta_unit), "element {k}");
        }
    }
}
