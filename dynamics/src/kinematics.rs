//! Euler angles, quaternions and the velocity transformation J(eta2) of eq. (5).
//!
//! eta2 = (phi, theta, psi) with R = Rz(psi) Ry(theta) Rx(phi), R mapping base-frame vectors
//! to NED (erratum 5 of controller.md: the paper calls it the inverse). The plant integrates a
//! quaternion and reports eta2 with [`euler_from_quaternion`]; T(eta2) is singular at
//! theta = +-pi/2 (paper, Remark 1), which only the Euler-angle users (the controller) meet.
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

use crate::Mat14;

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

/// T(eta2) = J_ko^-1 of eq. (5): eta2_dot = T omega, omega the body-frame angular velocity.
/// Singular at theta = +-pi/2.
pub fn euler_rate_matrix(eta2: &Vector3<f64>) -> Matrix3<f64> {
    let (sp, cp) = eta2.x.sin_cos();
    let (st, ct) = eta2.y.sin_cos();
    let tt = st / ct;
    Matrix3::new(1.0, sp * tt, cp * tt, 0.0, cp, -sp, 0.0, sp / ct, cp / ct)
}

/// J(eta2) of eq. (5), 14 x 14: xi_dot = J zeta, blocks R (body -> NED), T(eta2), identity.
pub fn velocity_transform(eta2: &Vector3<f64>) -> Mat14 {
    let r: Rotation3<f64> = quaternion_from_euler(eta2).to_rotation_matrix();
    let mut j = Mat14::identity();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
    j.fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&euler_rate_matrix(eta2));
    j
}
