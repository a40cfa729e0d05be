//! The physical coefficients of the plant (README.md, "Parameters"), with their defaults,
//! and their validation.

use std::fmt;

use crate::{N_JOINTS, N_LINKS, N_THRUSTERS};

/// Largest number of Gauss-Legendre points per link that [`Params::quadrature_points`] accepts.
pub const MAX_QUADRATURE_POINTS: usize = 8;

/// Default torque limit of every joint motor (N m), [`Params::tau_q_max`] (README.md,
/// "Parameters": a compact electric joint module; 4x the default scenario's largest command).
pub const TAU_Q_MAX_DEFAULT: f64 = 20.0;

/// One thruster: a point force along `direction` at `position`, both in the frame of `link`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterSpec {
    /// 0-based index of the link that carries the thruster (links 3, 5, 7 of the paper are 2, 4, 6).
    pub link: usize,
    /// Point of application (m) in that link's frame (x from the link's tail-side joint).
    pub position: [f64; 3],
    /// Direction of a positive force in that link's frame (normalised by [`crate::Robot::new`]).
    pub direction: [f64; 3],
}

/// Every coefficient of the plant model. `Default` gives the values of README.md.
///
/// Indices of arrays are 0-based links (index 0 = link 1 = the base, index 8 = link 9, the head).
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Water density rho (kg/m^3). Default 1025 (sea water).
    pub rho: f64,
    /// Gravitational acceleration g (m/s^2), along +z of NED. Default 9.81.
    pub gravity: f64,
    /// Radius r of every module (m). Default 0.085 (diameter 0.17 m), Eelume parameters.
    pub radius: f64,
    /// Link lengths L_i (m). Default [0.62, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.37],
    /// paper Table 1.
    pub link_length: [f64; N_LINKS],
    /// Link volumes V_i (m^3). Default [0.0143, 0.006, 0.0127, 0.006, 0.0098, 0.006, 0.0127, 0.006,
    /// 0.0078]: paper Table 1 divided by 10 (erratum 1 in README.md). The link mass is
    /// m_i = rho V_i (neutrally buoyant modules).
    pub link_volume: [f64; N_LINKS],
    /// Buoyancy over weight B_i / W_i (dimensionless), the same for every link: 1 = neutral, > 1 light,
    /// 0 = no buoyancy. Default 1 (all modules neutrally buoyant).
    pub buoyancy_ratio: f64,
    /// z_g (m): distance of each link's centre of gravity below its centre of buoyancy
    /// (the geometric centre), along the link's z axis. Default 0.015 (a choice in 0.01-0.02).
    pub cg_below_cb: f64,
    /// alpha (dimensionless): axial added mass as a fraction of the displaced mass rho pi r^2 L.
    /// Default 0.1 (cylinder approximation of Schjolberg and Fossen 1994).
    pub added_mass_axial: f64,
    /// Ca (dimensionless): transverse added-mass coefficient of the cylinder. Default 1.0 (same).
    pub added_mass_ca: f64,
    /// Cd (dimensionless): quadratic cross-flow drag coefficient, force per metre
    /// -1/2 rho (2 r) Cd |v_perp| v_perp. Default 1.0.
    pub drag_cross_cd: f64,
    /// Linear cross-flow damping per metre of link (N s/m^2), force per metre -d v_perp.
    /// Default 1.0 (engineering choice: a small term, a tenth of the quadratic one at 0.1 m/s).
    pub drag_cross_linear: f64,
    /// Cf (dimensionless): axial skin-friction coefficient on the wetted surface 2 pi r L of every link,
    /// axial force -1/2 rho Cf (2 pi r L) |u| u. Default 0.004.
    pub skin_friction_cf: f64,
    /// Cd (dimensionless): axial form-drag coefficient on the frontal area pi r^2 of each of the two end
    /// links (1 and 9), force -1/2 rho Cd (pi r^2) |u| u. Default 0.2.
    pub axial_form_cd: f64,
    /// Quadratic roll damping per metre of link (N s^2 = N m s^2 per metre): roll moment per
    /// metre -k |p| p, so link i feels -k L_i |p| p. Default 0.008, an engineering choice about
    /// 12 times the skin friction of the bare spinning cylinder, pi rho Cf r^4 = 6.7e-4 N s^2
    /// (wall shear 1/2 rho Cf (p r)^2 on the circumference 2 pi r at the lever r); the rest
    /// stands for the appendages (thrusters, joint flanges), whose pressure drag dominates roll
    /// damping. README.md, "Parameters".
    pub roll_damping_quadratic: f64,
    /// Linear roll damping per metre of link (N s = N m s per metre): roll moment per metre
    /// -d p, so link i feels -d L_i p. Default 0.01 (engineering choice: small, so roll still
    /// decays at low rates).
    pub roll_damping_linear: f64,
    /// The seven thrusters. Default: the thruster table of README.md (paper's thruster layout).
    pub thrusters: [ThrusterSpec; N_THRUSTERS],
    /// Force limit of every thruster (N): the applied force saturates at +-thrust_max.
    /// Default 50, paper Section 4.3.
    pub thrust_max: f64,
    /// Time constant of the first-order thruster lag (s); 0 = ideal (the applied force is the
    /// saturated command). Default 0.
    pub thruster_time_constant: f64,
    /// Torque limit of each joint motor (N m), index 0 = joint 1: the applied torque saturates
    /// at +-tau_q_max[j]. Default 20 for every joint (engineering choice for a compact electric
    /// joint module, 4 times the largest torque of the default scenario; README.md).
    pub tau_q_max: [f64; N_JOINTS],
    /// Gauss-Legendre points per link for the cross-flow drag integral, 1..=8 (dimensionless).
    /// Default 4 (see the crate README for the quadrature error).
    pub quadrature_points: usize,
}

impl Default for Params {
    fn default() -> Self {
        const fn thruster(link: usize, position: [f64; 3], direction: [f64; 3]) -> ThrusterSpec {
            ThrusterSpec {
                link,
                position,
                direction,
            }
        }
        Params {
            rho: 1025.0,
            gravity: 9.81,
            radius: 0.085,
            link_length: [0.62, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.37],
            link_volume: [
                0.0143, 0.006, 0.0127, 0.006, 0.0098, 0.006, 0.0127, 0.006, 0.0078,
            ],
            buoyancy_ratio: 1.0,
            cg_below_cb: 0.015,
            added_mass_axial: 0.1,
            added_mass_ca: 1.0,
            drag_cross_cd: 1.0,
            drag_cross_linear: 1.0,
            skin_friction_cf: 0.004,
            axial_form_cd: 0.2,
            roll_damping_quadratic: 0.008,
            roll_damping_linear: 0.01,
            thrusters: [
                thruster(2, [0.237, 0.0, 0.0], [0.0, 0.0, 1.0]),
                thruster(2, [0.347, 0.0, 0.0], [0.0, 1.0, 0.0]),
                thruster(4, [0.278, -0.1, 0.0], [1.0, 0.0, 0.0]),
                thruster(4, [0.278, 0.1, 0.0], [1.0, 0.0, 0.0]),
                thruster(4, [0.488, 0.0, 0.0], [0.0, 0.0, 1.0]),
                thruster(6, [0.237, 0.0, 0.0], [0.0, 1.0, 0.0]),
                thruster(6, [0.347, 0.0, 0.0], [0.0, 0.0, 1.0]),
            ],
            thrust_max: 50.0,
            thruster_time_constant: 0.0,
            tau_q_max: [TAU_Q_MAX_DEFAULT; N_JOINTS],
            quadrature_points: 4,
        }
    }
}

impl Params {
    /// Pure rigid body under gravity: no added mass, no drag, no buoyancy (the Pinocchio oracle's
    /// model). The centre of gravity stays z_g below the link centre.
    pub fn rigid_body_only() -> Params {
        Params {
            buoyancy_ratio: 0.0,
            added_mass_axial: 0.0,
            added_mass_ca: 0.0,
            ..Params::conservative()
        }
    }

    /// Every dissipative coefficient zero; added mass and hydrostatics kept. Energy is conserved.
    pub fn conservative() -> Params {
        Params {
            drag_cross_cd: 0.0,
            drag_cross_linear: 0.0,
            skin_friction_cf: 0.0,
            axial_form_cd: 0.0,
            roll_damping_quadratic: 0.0,
            roll_damping_linear: 0.0,
            ..Params::default()
        }
    }

    /// Checks every field; the error names the parameter, what was expected and what was found.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.validate_bodies()?;
        self.validate_hydrodynamics()?;
        self.validate_thrusters()?;
        self.validate_joints_and_quadrature()
    }

    /// The water, gravity and the links' geometry, mass and buoyancy.
    fn validate_bodies(&self) -> Result<(), ParamError> {
        positive("rho", self.rho)?;
        non_negative("gravity", self.gravity)?;
        positive("radius", self.radius)?;
        for (i, &l) in self.link_length.iter().enumerate() {
            positive(&format!("link_length[{i}]"), l)?;
        }
        for (i, &v) in self.link_volume.iter().enumerate() {
            positive(&format!("link_volume[{i}]"), v)?;
        }
        non_negative("buoyancy_ratio", self.buoyancy_ratio)?;
        check(
            self.cg_below_cb.is_finite() && self.cg_below_cb.abs() < self.radius,
            "cg_below_cb".to_string(),
            "a finite value with |z_g| < radius",
            self.cg_below_cb,
        )
    }

    /// Added mass, drag and damping coefficients: none may be negative.
    fn validate_hydrodynamics(&self) -> Result<(), ParamError> {
        non_negative("added_mass_axial", self.added_mass_axial)?;
        non_negative("added_mass_ca", self.added_mass_ca)?;
        non_negative("drag_cross_cd", self.drag_cross_cd)?;
        non_negative("drag_cross_linear", self.drag_cross_linear)?;
        non_negative("skin_friction_cf", self.skin_friction_cf)?;
        non_negative("axial_form_cd", self.axial_form_cd)?;
        non_negative("roll_damping_quadratic", self.roll_damping_quadratic)?;
        non_negative("roll_damping_linear", self.roll_damping_linear)
    }

    /// Each thruster's link, position and direction, then the force limit and the lag.
    fn validate_thrusters(&self) -> Result<(), ParamError> {
        for (k, t) in self.thrusters.iter().enumerate() {
            check(
                t.link < N_LINKS,
                format!("thrusters[{k}].link"),
                "a 0-based link index < 9",
                t.link as f64,
            )?;
            finite_elements(&format!("thrusters[{k}].position"), &t.position)?;
            finite_elements(&format!("thrusters[{k}].direction"), &t.direction)?;
            let norm = t.direction.iter().map(|x| x * x).sum::<f64>().sqrt();
            check(
                norm > 1e-12,
                format!("thrusters[{k}].direction"),
                "a non-zero vector",
                norm,
            )?;
        }
        positive("thrust_max", self.thrust_max)?;
        non_negative("thruster_time_constant", self.thruster_time_constant)
    }

    /// The joint motors' torque limits and the drag quadrature.
    fn validate_joints_and_quadrature(&self) -> Result<(), ParamError> {
        for (j, &m) in self.tau_q_max.iter().enumerate() {
            positive(&format!("tau_q_max[{j}]"), m)?;
        }
        check(
            (1..=MAX_QUADRATURE_POINTS).contains(&self.quadrature_points),
            "quadrature_points".to_string(),
            "an integer in 1..=8",
            self.quadrature_points as f64,
        )
    }
}

/// `Ok` if `ok`, else the error naming `parameter`, what was `expected` and the `actual` value.
fn check(
    ok: bool,
    parameter: String,
    expected: &'static str,
    actual: f64,
) -> Result<(), ParamError> {
    if ok {
        Ok(())
    } else {
        Err(ParamError {
            parameter,
            expected,
            actual: format!("{actual}"),
        })
    }
}

fn positive(name: &str, x: f64) -> Result<(), ParamError> {
    check(
        x.is_finite() && x > 0.0,
        name.to_string(),
        "a finite value > 0",
        x,
    )
}

fn non_negative(name: &str, x: f64) -> Result<(), ParamError> {
    check(
        x.is_finite() && x >= 0.0,
        name.to_string(),
        "a finite value >= 0",
        x,
    )
}

/// Every element of `v` finite; the error names the element, `name[c]`.
fn finite_elements(name: &str, v: &[f64]) -> Result<(), ParamError> {
    for (c, &x) in v.iter().enumerate() {
        check(x.is_finite(), format!("{name}[{c}]"), "a finite value", x)?;
    }
    Ok(())
}

/// A parameter that [`crate::Robot::new`] rejected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ParamError {
    /// The field, as written in [`Params`] (e.g. `link_length[3]`).
    pub parameter: String,
    /// What a valid value looks like.
    pub expected: &'static str,
    /// The value found.
    pub actual: String,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid parameter {}: expected {}, got {}",
            self.parameter, self.expected, self.actual
        )
    }
}

impl std::error::Error for ParamError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_model_md() {
        let p = Params::default();
        assert_eq!(
            p.link_length,
            [0.62, 0.104, 0.584, 0.104, 0.726, 0.104, 0.584, 0.104, 0.37]
        );
        // Erratum 1: the volumes of the paper's Table 1 divided by 10.
        assert_eq!(
            p.link_volume,
            [
                0.0143, 0.006, 0.0127, 0.006, 0.0098, 0.006, 0.0127, 0.006, 0.0078
            ]
        );
        // Total mass about 83 kg (README.md).
        let m: f64 = p.link_volume.iter().map(|v| v * p.rho).sum();
        assert!((m - 83.33).abs() < 0.01, "{m}");
        // Thrusters on links 3, 5, 7 (0-based 2, 4, 6): 2 + 3 + 2.
        let on = |link| p.thrusters.iter().filter(|t| t.link == link).count();
        assert_eq!((on(2), on(4), on(6)), (2, 3, 2));
        assert_eq!(p.thrusters[2].direction, [1.0, 0.0, 0.0]);
        assert_eq!(p.thrusters[2].position, [0.278, -0.1, 0.0]);
        assert_eq!(p.thrust_max, 50.0);
        assert_eq!(p.tau_q_max, [20.0; 8]);
        assert!(p.validate().is_ok());
    }

    #[test]
    fn special_parameter_sets() {
        let c = Params::conservative();
        assert_eq!(
            [
                c.drag_cross_cd,
                c.drag_cross_linear,
                c.skin_friction_cf,
                c.axial_form_cd,
                c.roll_damping_quadratic,
                c.roll_damping_linear
            ],
            [0.0; 6]
        );
        assert_eq!(
            (c.added_mass_axial, c.added_mass_ca, c.buoyancy_ratio),
            (0.1, 1.0, 1.0)
        );
        let r = Params::rigid_body_only();
        assert_eq!(
            (
                r.added_mass_axial,
                r.added_mass_ca,
                r.buoyancy_ratio,
                r.drag_cross_cd
            ),
            (0.0, 0.0, 0.0, 0.0)
        );
        assert_eq!(r.gravity, 9.81);
        assert!(c.validate().is_ok() && r.validate().is_ok());
    }

    #[test]
    fn invalid_values_are_named() {
        let cases: Vec<(Params, &str)> = vec![
            (
                Params {
                    rho: 0.0,
                    ..Params::default()
                },
                "rho",
            ),
            (
                Params {
                    gravity: f64::NAN,
                    ..Params::default()
                },
                "gravity",
            ),
            (
                Params {
                    radius: -0.1,
                    ..Params::default()
                },
                "radius",
            ),
            (
                Params {
                    link_length: [0.62, 0.104, 0.584, 0.0, 0.726, 0.104, 0.584, 0.104, 0.37],
                    ..Params::default()
                },
                "link_length[3]",
            ),
            (
                Params {
                    link_volume: [
                        0.0143,
                        0.006,
                        0.0127,
                        0.006,
                        0.0098,
                        0.006,
                        0.0127,
                        0.006,
                        f64::INFINITY,
                    ],
                    ..Params::default()
                },
                "link_volume[8]",
            ),
            (
                Params {
                    buoyancy_ratio: -1.0,
                    ..Params::default()
                },
                "buoyancy_ratio",
            ),
            (
                Params {
                    cg_below_cb: 0.2,
                    ..Params::default()
                },
                "cg_below_cb",
            ),
            (
                Params {
                    drag_cross_cd: -0.5,
                    ..Params::default()
                },
                "drag_cross_cd",
            ),
            (
                Params {
                    thrust_max: 0.0,
                    ..Params::default()
                },
                "thrust_max",
            ),
            (
                Params {
                    thruster_time_constant: -1.0,
                    ..Params::default()
                },
                "thruster_time_constant",
            ),
            (
                Params {
                    quadrature_points: 0,
                    ..Params::default()
                },
                "quadrature_points",
            ),
            (
                Params {
                    quadrature_points: 9,
                    ..Params::default()
                },
                "quadrature_points",
            ),
        ];
        for (p, name) in cases {
            let e = p.validate().unwrap_err();
            assert_eq!(e.parameter, name);
            assert!(
                e.to_string()
                    .starts_with(&format!("invalid parameter {name}: expected ")),
                "{e}"
            );
        }
        let mut p = Params::default();
        p.thrusters[4].link = 9;
        assert_eq!(p.validate().unwrap_err().parameter, "thrusters[4].link");
        let mut p = Params::default();
        p.thrusters[1].direction = [0.0; 3];
        let e = p.validate().unwrap_err();
        assert_eq!(e.parameter, "thrusters[1].direction");
        assert_eq!(
            e.to_string(),
            "invalid parameter thrusters[1].direction: expected a non-zero vector, got 0"
        );
        for (j, bad) in [(0, 0.0), (3, -1.0), (7, f64::NAN), (5, f64::INFINITY)] {
            let mut p = Params::default();
            p.tau_q_max[j] = bad;
            let e = p.validate().unwrap_err();
            assert_eq!(e.parameter, format!("tau_q_max[{j}]"));
            assert_eq!(
                e.to_string(),
                format!("invalid parameter tau_q_max[{j}]: expected a finite value > 0, got {bad}")
            );
        }
        let mut p = Params::default();
        p.thrusters[6].position[2] = f64::NAN;
        assert_eq!(
            p.validate().unwrap_err().parameter,
            "thrusters[6].position[2]"
        );
    }
}
