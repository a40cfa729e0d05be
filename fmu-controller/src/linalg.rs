//! Small fixed-size linear algebra shared by the reference generator and the
//! allocation: the smallest eigenvalue of a 6x6 Gram matrix (to schedule the
//! damping of a damped least-squares solve) and the damping schedule itself.

use nalgebra::{Cholesky, Const, Matrix6, Vector6};

/// Estimate the smallest eigenvalue of the symmetric positive semi-definite
/// `a` by inverse iteration with the factorisation `chol` of `a` (or of `a`
/// plus a small shift), warm-started from `u` and leaving the new estimate of
/// the eigenvector there.
///
/// Why inverse iteration: the configuration changes little between two
/// communication steps, so two or three solves with a factorisation the caller
/// needs anyway track the eigenvector; a full 6x6 eigen-decomposition every
/// step would cost more than the rest of the controller. The Rayleigh
/// quotient u^T a u / u^T u returned is never below the true smallest
/// eigenvalue and converges to it quadratically in the eigenvector error.
pub fn min_eigenvalue(
    a: &Matrix6<f64>,
    chol: &Cholesky<f64, Const<6>>,
    u: &mut Vector6<f64>,
    iterations: usize,
) -> f64 {
    if !(u.norm_squared() > 0.0) || !u.iter().all(|x| x.is_finite()) {
        reset_direction(u);
    }
    for _ in 0..iterations {
        let w = chol.solve(u);
        let n = w.norm();
        if !(n.is_finite() && n > 0.0) {
            // Numerically singular factorisation: the smallest eigenvalue is 0
            // to working precision.
            reset_direction(u);
            return 0.0;
        }
        *u = w / n;
    }
    (u.transpose() * a * *u)[(0, 0)].max(0.0)
}

/// A start vector with a component along every eigenvector in general position.
pub fn reset_direction(u: &mut Vector6<f64>) {
    *u = Vector6::new(1.0, 0.9, 0.8, 0.7, 0.6, 0.5).normalize();
}

/// Damping schedule of Nakamura/Chiaverini: zero when the smallest squared
/// singular value `s2_min` is at or above `s2_threshold` (exact least squares,
/// no loss of accuracy away from singularities), rising smoothly to
/// `lambda2_max` as the matrix becomes singular. Returns lambda^2.
pub fn damping(s2_min: f64, s2_threshold: f64, lambda2_max: f64) -> f64 {
    if s2_min >= s2_threshold || s2_threshold <= 0.0 {
        0.0
    } else {
        lambda2_max * (1.0 - s2_min / s2_threshold)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix6;

    #[test]
    fn inverse_iteration_finds_the_smallest_eigenvalue() {
        // a = Q diag(..) Q^T with a known spectrum; Q from a QR of a fixed matrix.
        let b = Matrix6::from_fn(|i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0 + if i == j { 9.0 } else { 0.0 }
        });
        let q = b.qr().q();
        let d = Vector6::new(5.0, 3.0, 2.0, 1.0, 0.5, 1e-3);
        let a = q * Matrix6::from_diagonal(&d) * q.transpose();
        let chol = a.cholesky().unwrap();
        let mut u = Vector6::zeros();
        let mut est = min_eigenvalue(&a, &chol, &mut u, 3);
        // Ratio 1e-3/0.5 per iteration: three iterations give ~1e-8 relative.
        assert!((est - 1e-3).abs() < 1e-9, "{est}");
        // Warm start: one more iteration keeps it.
        est = min_eigenvalue(&a, &chol, &mut u, 1);
        assert!((est - 1e-3).abs() < 1e-12);
    }

    #[test]
    fn damping_schedule() {
        assert_eq!(damping(1.0, 0.5, 0.1), 0.0);
        assert_eq!(damping(0.5, 0.5, 0.1), 0.0);
        assert!((damping(0.25, 0.5, 0.1) - 0.05).abs() < 1e-15);
        assert_eq!(damping(0.0, 0.5, 0.1), 0.1);
    }
}
