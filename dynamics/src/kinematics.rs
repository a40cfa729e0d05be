//! Euler angles, quaternions and the velocity transformation J(eta2) of eq. (5).
//!
//! eta2 = (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi), R mapping base-frame vectors
//! to NED (erratum 5 in README.md: the paper calls it the inverse). The plant integrates a
//! quaternion and reports eta2 with [`euler_from_quaternion`]; T(eta2) is singular at
//! theta = +-pi/2 (paper, Remark 1), which only the Euler-angle users (the controller) meet.
//!
//! J(eta2) = blockdiag(R(eta2), T(eta2), I_8), T(eta2) = J_ko^-1 the Euler-angle rate matrix
//! (Fossen's T_Theta): [`VelocityTransform`] evaluates it once for the several products a
//! controller step needs; [`apply_j`], [`apply_j_inverse`] and [`apply_j_dot`] apply it
//! without forming the 14 x 14 matrix, [`velocity_transform`] forms it. All are the
//! controller's arithmetic: the same formulas, bit for bit, in every form (tested).
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::{Mat14, Vec14};

/// `angle` + 2 pi k nearest to `reference`.
fn wrap_near(angle: f64, reference: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    reference + (angle - reference - two_pi * ((angle - reference) / two_pi).round())
}

/// (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi), theta in [-pi/2, pi/2].
///
/// With `previous` (the angles reported one step earlier), phi and psi are shifted by
/// multiples of 2 pi to the value nearest to it, so they stay continuous (no +-pi jumps) and
/// tracking errors stay meaningful; without it they lie in (-pi, pi].
pub fn euler_from_quaternion(
    q: &UnitQuaternion<f64>,
    previous: Option<&Vector3<f64>>,
) -> Vector3<f64> {
    let r = q.to_rotation_matrix();
    let m = r.matrix();
    let theta = (-m[(2, 0)]).clamp(-1.0, 1.0).asin();
    let mut phi = m[(2, 1)].atan2(m[(2, 2)]);
    let mut psi = m[(1, 0)].atan2(m[(0, 0)]);
    if let Some(p) = previous {
        phi = wrap_near(phi, p.x);
        psi = wrap_near(psi, p.z);
    }
    Vector3::new(phi, theta, psi)
}

/// The quaternion of R = Rz(psi) Ry(theta) Rx(phi).
pub fn quaternion_from_euler(eta2: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), eta2.z)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), eta2.y)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), eta2.x)
}

/// |cos(theta)| below which the Euler-rate matrix T(eta2) is taken as singular
/// (theta within 0.06 deg of +-90 deg, Remark 1 of the paper).
pub const EULER_SINGULARITY_COS: f64 = 1e-3;

/// R(eta2) = Rz(psi) Ry(theta) Rx(phi), body to NED.
pub fn rotation(eta2: &Vector3<f64>) -> Matrix3<f64> {
    *Rotation3::from_euler_angles(eta2[0], eta2[1], eta2[2]).matrix()
}

/// T(eta2): omega (body) -> eta2_dot.
pub fn euler_rate(eta2: &Vector3<f64>) -> Matrix3<f64> {
    let (sp, cp) = eta2[0].sin_cos();
    let (st, ct) = eta2[1].sin_cos();
    euler_rate_from(sp, cp, st, ct)
}

fn euler_rate_from(sp: f64, cp: f64, st: f64, ct: f64) -> Matrix3<f64> {
    let tt = st / ct;
    Matrix3::new(1.0, sp * tt, cp * tt, 0.0, cp, -sp, 0.0, sp / ct, cp / ct)
}

/// T(eta2)^-1 = J_ko: eta2_dot -> omega. Defined everywhere (no division).
pub fn euler_rate_inverse(eta2: &Vector3<f64>) -> Matrix3<f64> {
    let (sp, cp) = eta2[0].sin_cos();
    let (st, ct) = eta2[1].sin_cos();
    euler_rate_inverse_from(sp, cp, st, ct)
}

fn euler_rate_inverse_from(sp: f64, cp: f64, st: f64, ct: f64) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, -st, 0.0, cp, sp * ct, 0.0, -sp, cp * ct)
}

/// dT/dt for the Euler rates `eta2_dot`.
pub fn euler_rate_derivative(eta2: &Vector3<f64>, eta2_dot: &Vector3<f64>) -> Matrix3<f64> {
    let (sp, cp) = eta2[0].sin_cos();
    let (st, ct) = eta2[1].sin_cos();
    euler_rate_derivative_from(sp, cp, st, ct, eta2_dot)
}

fn euler_rate_derivative_from(
    sp: f64,
    cp: f64,
    st: f64,
    ct: f64,
    eta2_dot: &Vector3<f64>,
) -> Matrix3<f64> {
    let tt = st / ct;
    let c2 = 1.0 / (ct * ct);
    let d_phi = Matrix3::new(
        0.0,
        cp * tt,
        -sp * tt,
        0.0,
        -sp,
        -cp,
        0.0,
        cp / ct,
        -sp / ct,
    );
    let d_theta = Matrix3::new(
        0.0,
        sp * c2,
        cp * c2,
        0.0,
        0.0,
        0.0,
        0.0,
        sp * st * c2,
        cp * st * c2,
    );
    d_phi * eta2_dot[0] + d_theta * eta2_dot[1]
}

/// True when T(eta2) is defined to working accuracy.
pub fn euler_regular(eta2: &Vector3<f64>) -> bool {
    eta2[1].cos().abs() > EULER_SINGULARITY_COS
}

/// J(eta2) of eq (5) evaluated once for one eta2: R, T and T^-1 from one
/// sine and cosine per angle, for the several products a step needs with the
/// same eta2 (the functions below recompute them on every call).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VelocityTransform {
    /// R(eta2), body to NED.
    pub r: Matrix3<f64>,
    /// T(eta2), omega -> eta2_dot (infinite entries at theta = +-90 deg:
    /// check [`VelocityTransform::regular`]).
    pub t: Matrix3<f64>,
    /// T(eta2)^-1 = J_ko.
    pub t_inv: Matrix3<f64>,
    sin_phi: f64,
    cos_phi: f64,
    sin_theta: f64,
    cos_theta: f64,
}

impl VelocityTransform {
    /// The same values as [`rotation`], [`euler_rate`] and
    /// [`euler_rate_inverse`] (same formulas, bit for bit).
    pub fn new(eta2: &Vector3<f64>) -> Self {
        let (sp, cp) = eta2[0].sin_cos();
        let (st, ct) = eta2[1].sin_cos();
        let (sy, cy) = eta2[2].sin_cos();
        // Rotation3::from_euler_angles, written out so the sines are shared.
        let r = Matrix3::new(
            cy * ct,
            cy * st * sp - sy * cp,
            cy * st * cp + sy * sp,
            sy * ct,
            sy * st * sp + cy * cp,
            sy * st * cp - cy * sp,
            -st,
            ct * sp,
            ct * cp,
        );
        Self {
            r,
            t: euler_rate_from(sp, cp, st, ct),
            t_inv: euler_rate_inverse_from(sp, cp, st, ct),
            sin_phi: sp,
            cos_phi: cp,
            sin_theta: st,
            cos_theta: ct,
        }
    }

    /// True when T(eta2) is defined to working accuracy (as [`euler_regular`]).
    pub fn regular(&self) -> bool {
        self.cos_theta.abs() > EULER_SINGULARITY_COS
    }

    /// J(eta2) zeta.
    pub fn apply(&self, zeta: &Vec14) -> Vec14 {
        let mut out = *zeta;
        out.fixed_rows_mut::<3>(0)
            .copy_from(&(self.r * zeta.fixed_rows::<3>(0)));
        out.fixed_rows_mut::<3>(3)
            .copy_from(&(self.t * zeta.fixed_rows::<3>(3)));
        out
    }

    /// J(eta2)^-1 x.
    pub fn apply_inverse(&self, x: &Vec14) -> Vec14 {
        let mut out = *x;
        out.fixed_rows_mut::<3>(0)
            .copy_from(&(self.r.transpose() * x.fixed_rows::<3>(0)));
        out.fixed_rows_mut::<3>(3)
            .copy_from(&(self.t_inv * x.fixed_rows::<3>(3)));
        out
    }

    /// d/dt(J(eta2)) zeta, as [`apply_j_dot`].
    pub fn apply_dot(&self, zeta: &Vec14) -> Vec14 {
        let v = zeta.fixed_rows::<3>(0).into_owned();
        let omega = zeta.fixed_rows::<3>(3).into_owned();
        let eta2_dot = self.t * omega;
        let t_dot = euler_rate_derivative_from(
            self.sin_phi,
            self.cos_phi,
            self.sin_theta,
            self.cos_theta,
            &eta2_dot,
        );
        let mut out = Vec14::zeros();
        out.fixed_rows_mut::<3>(0)
            .copy_from(&(self.r * omega.cross(&v)));
        out.fixed_rows_mut::<3>(3).copy_from(&(t_dot * omega));
        out
    }
}

/// J(eta2) zeta.
pub fn apply_j(eta2: &Vector3<f64>, zeta: &Vec14) -> Vec14 {
    let mut out = *zeta;
    out.fixed_rows_mut::<3>(0)
        .copy_from(&(rotation(eta2) * zeta.fixed_rows::<3>(0)));
    out.fixed_rows_mut::<3>(3)
        .copy_from(&(euler_rate(eta2) * zeta.fixed_rows::<3>(3)));
    out
}

/// J(eta2)^-1 x.
pub fn apply_j_inverse(eta2: &Vector3<f64>, x: &Vec14) -> Vec14 {
    let mut out = *x;
    out.fixed_rows_mut::<3>(0)
        .copy_from(&(rotation(eta2).transpose() * x.fixed_rows::<3>(0)));
    out.fixed_rows_mut::<3>(3)
        .copy_from(&(euler_rate_inverse(eta2) * x.fixed_rows::<3>(3)));
    out
}

/// d/dt(J(eta2)) zeta for eta2_dot = T(eta2) omega: R_dot v = R (omega x v),
/// T_dot omega from [`euler_rate_derivative`]; the joint block is constant.
pub fn apply_j_dot(eta2: &Vector3<f64>, zeta: &Vec14) -> Vec14 {
    let v = zeta.fixed_rows::<3>(0).into_owned();
    let omega = zeta.fixed_rows::<3>(3).into_owned();
    let eta2_dot = euler_rate(eta2) * omega;
    let mut out = Vec14::zeros();
    out.fixed_rows_mut::<3>(0)
        .copy_from(&(rotation(eta2) * omega.cross(&v)));
    out.fixed_rows_mut::<3>(3)
        .copy_from(&(euler_rate_derivative(eta2, &eta2_dot) * omega));
    out
}

/// J(eta2) of eq. (5) as a 14 x 14 matrix: xi_dot = J zeta, blocks R (body -> NED), T(eta2),
/// identity (the entries of [`VelocityTransform`]).
pub fn velocity_transform(eta2: &Vector3<f64>) -> Mat14 {
    let jt = VelocityTransform::new(eta2);
    let mut j = Mat14::identity();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&jt.r);
    j.fixed_view_mut::<3, 3>(3, 3).copy_from(&jt.t);
    j
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eta2() -> Vector3<f64> {
        Vector3::new(0.3, -0.4, 1.2)
    }

    #[test]
    fn inverse_is_inverse() {
        let x = Vec14::from_fn(|i, _| i as f64 * 0.37 - 2.0);
        let y = apply_j_inverse(&eta2(), &apply_j(&eta2(), &x));
        assert!((y - x).amax() < 1e-14);
        assert!(
            (euler_rate(&eta2()) * euler_rate_inverse(&eta2()) - Matrix3::identity()).amax()
                < 1e-14
        );
    }

    #[test]
    fn euler_rate_matches_quaternion_kinematics() {
        // Independent check of T(eta2): rotate by a small body-frame omega dt
        // and difference the Euler angles (nalgebra's own extraction).
        let e = eta2();
        let omega = Vector3::new(0.2, -0.5, 0.7);
        let dt = 1e-7;
        let q = UnitQuaternion::from_euler_angles(e[0], e[1], e[2]);
        let half = |s: f64| {
            let q2 = q * UnitQuaternion::from_scaled_axis(omega * s);
            let (r, p, y) = q2.euler_angles();
            Vector3::new(r, p, y)
        };
        let fd = (half(dt) - half(-dt)) / (2.0 * dt);
        // Central difference: O(dt^2) truncation, O(eps/dt) = 1e-9 rounding.
        assert!((fd - euler_rate(&e) * omega).amax() < 1e-7);
    }

    #[test]
    fn velocity_transform_equals_the_functions_bit_for_bit() {
        // The controller uses VelocityTransform where it used the functions:
        // the same formulas must give the same bits, so nothing moves.
        for e in [
            eta2(),
            Vector3::new(-2.9, 1.2, -0.4),
            Vector3::new(0.0, 0.0, 0.0),
            Vector3::new(1e-9, -1.5, 3.1),
        ] {
            let j = VelocityTransform::new(&e);
            assert_eq!(j.r, rotation(&e));
            assert_eq!(j.t, euler_rate(&e));
            assert_eq!(j.t_inv, euler_rate_inverse(&e));
            assert_eq!(j.regular(), euler_regular(&e));
            let zeta = Vec14::from_fn(|i, _| 0.3 * i as f64 - 1.7);
            assert_eq!(j.apply(&zeta), apply_j(&e, &zeta));
            assert_eq!(j.apply_inverse(&zeta), apply_j_inverse(&e, &zeta));
            assert_eq!(j.apply_dot(&zeta), apply_j_dot(&e, &zeta));
        }
        // Near the singularity the check agrees too.
        let e = Vector3::new(0.1, std::f64::consts::FRAC_PI_2 - 1e-4, 0.2);
        assert!(!VelocityTransform::new(&e).regular() && !euler_regular(&e));
    }

    #[test]
    fn j_dot_matches_finite_difference() {
        // Along a trajectory eta2(t) driven by a constant zeta, d/dt (J zeta).
        let zeta = Vec14::from_fn(|i, _| 0.1 * i as f64 - 0.4);
        let e = eta2();
        let omega = zeta.fixed_rows::<3>(3).into_owned();
        let rate = euler_rate(&e) * omega;
        let dt = 1e-6;
        let fd = (apply_j(&(e + rate * dt), &zeta) - apply_j(&(e - rate * dt), &zeta)) / (2.0 * dt);
        assert!((fd - apply_j_dot(&e, &zeta)).amax() < 1e-7);
    }
}
