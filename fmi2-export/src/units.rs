//! The SI units the FMUs of this project declare, in one catalogue, so that
//! a unit name means the same base-unit exponents in every modelDescription.xml.
//!
//! Each FMU lists the names it uses, in the order its `UnitDefinitions` shows
//! them ([`units`]); the exponents come from [`CATALOGUE`].

use crate::model::Unit;

/// A unit from its exponents of kg, m, s and rad (A, K, mol and cd 0), the
/// only base units mechanics needs.
pub const fn si(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Unit {
    Unit {
        name,
        kg,
        m,
        s,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad,
    }
}

/// Every unit a model of this project may declare: name, then the exponents
/// of kg, m, s and rad (A, K, mol and cd are 0 throughout).
pub const CATALOGUE: &[Unit] = &[
    si("m", 0, 1, 0, 0),
    si("m/s", 0, 1, -1, 0),
    si("m/s2", 0, 1, -2, 0),
    si("m3", 0, 3, 0, 0),
    si("rad", 0, 0, 0, 1),
    si("rad/s", 0, 0, -1, 1),
    si("rad/s2", 0, 0, -2, 1),
    si("s", 0, 0, 1, 0),
    si("1/s", 0, 0, -1, 0),
    si("1/s2", 0, 0, -2, 0),
    si("kg/m3", 1, -3, 0, 0),
    si("N", 1, 1, -2, 0),
    si("N.m", 1, 2, -2, 0),
    si("N.s/m2", 1, -1, -1, 0),
    si("N.s", 1, 1, -1, 0),
    si("N.s2", 1, 1, 0, 0),
    si("N.m.s", 1, 2, -1, 0),
    si("N.m.s2", 1, 2, 0, 0),
    si("J", 1, 2, -2, 0),
];

/// The catalogue's definitions of `names`, in that order.
///
/// # Panics
/// On a name the catalogue does not have: a model's table is built once, at
/// its first `info()`, so every test of the model reports it.
pub fn units(names: &[&str]) -> Vec<Unit> {
    names
        .iter()
        .map(|n| {
            CATALOGUE
                .iter()
                .find(|u| u.name == *n)
                .cloned()
                .unwrap_or_else(|| panic!("unit {n} is not in fmi2_export::units::CATALOGUE"))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_kept_in_the_order_asked() {
        for (i, a) in CATALOGUE.iter().enumerate() {
            assert!(
                CATALOGUE[i + 1..].iter().all(|b| b.name != a.name),
                "{}",
                a.name
            );
        }
        let v = units(&["N.m", "m"]);
        assert_eq!(v[0].name, "N.m");
        assert_eq!((v[0].kg, v[0].m, v[0].s), (1, 2, -2));
        assert_eq!(v[1].name, "m");
    }

    #[test]
    #[should_panic(expected = "unit furlong is not in")]
    fn an_unknown_unit_panics_with_its_name() {
        units(&["furlong"]);
    }

    #[test]
    fn derived_units_agree_with_their_definition() {
        let get = |n: &str| units(&[n]).remove(0);
        let mul = |a: &Unit, b: &Unit| (a.kg + b.kg, a.m + b.m, a.s + b.s, a.rad + b.rad);
        let e = |a: &Unit| (a.kg, a.m, a.s, a.rad);
        // N.m = N * m, J = N * m, N.m.s = N.m * s.
        assert_eq!(e(&get("N.m")), mul(&get("N"), &get("m")));
        assert_eq!(e(&get("J")), e(&get("N.m")));
        assert_eq!(e(&get("N.m.s")), mul(&get("N.m"), &get("s")));
        assert_eq!(e(&get("N.m.s2")), mul(&get("N.m.s"), &get("s")));
        // N.s = N * s, N.s2 = N.s * s (moments per metre of a rate and a squared rate).
        assert_eq!(e(&get("N.s")), mul(&get("N"), &get("s")));
        assert_eq!(e(&get("N.s2")), mul(&get("N.s"), &get("s")));
        // N.s/m2 = N * s / m^2.
        let n = get("N");
        assert_eq!(e(&get("N.s/m2")), (n.kg, n.m - 2, n.s + 1, 0));
    }
}
