//! Small fixed-size linear algebra shared by the control chain: a Cholesky
//! factorisation for the 14x14 M(q) and the 6x6 Gram matrices, the smallest
//! eigenvalue of a 6x6 Gram matrix (to schedule the damping of a damped
//! least-squares solve) and the damping schedule itself.

use nalgebra::{Cholesky, Const, Matrix6, SMatrix, SVector, Vector6};

/// The Gram matrix a a^T of a 6 x C matrix (see [`symmetric_product`]):
/// bit-identical to nalgebra's `a * a.transpose()` (tested).
pub fn gram<const C: usize>(a: &SMatrix<f64, 6, C>) -> Matrix6<f64> {
    symmetric_product(a, a)
}

/// a b^T for 6 x C matrices whose product is symmetric (a = b, or a = b W
/// with W diagonal): the lower triangle by the same sums in the same order
/// as nalgebra's `a * b.transpose()`, mirrored into the upper one, at about
/// half the multiplications.
pub fn symmetric_product<const C: usize>(
    a: &SMatrix<f64, 6, C>,
    b: &SMatrix<f64, 6, C>,
) -> Matrix6<f64> {
    // Accumulated column by column (outer products in k order): the same
    // sum, k = 0 first, for every entry, with fixed-size inner loops.
    let mut lower = [[0.0; 6]; 6];
    for k in 0..C {
        let ak = a.fixed_view::<6, 1>(0, k);
        let bk = b.fixed_view::<6, 1>(0, k);
        for (i, row) in lower.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate().take(i + 1) {
                let p = ak[i] * bk[j];
                *x = if k == 0 { p } else { *x + p };
            }
        }
    }
    let mut g = Matrix6::zeros();
    for (i, row) in lower.iter().enumerate() {
        for (j, &x) in row.iter().enumerate().take(i + 1) {
            g[(i, j)] = x;
            g[(j, i)] = x;
        }
    }
    g
}

/// A solve with a symmetric positive definite matrix through its
/// factorisation: implemented by [`CholeskyFactor`] and by nalgebra's
/// `Cholesky`, so [`min_eigenvalue`] takes either.
pub trait SpdSolve<const N: usize> {
    /// x with A x = b.
    fn solve_spd(&self, b: &SVector<f64, N>) -> SVector<f64, N>;
}

impl<const N: usize> SpdSolve<N> for Cholesky<f64, Const<N>> {
    fn solve_spd(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        self.solve(b)
    }
}

/// Cholesky factor L (A = L L^T) of a fixed-size symmetric positive definite
/// matrix, for the controller's hot path: M(q) (14x14, once per step, one or
/// two solves) and the 6x6 Gram matrices of the IK and the allocation (up to
/// five solves each).
///
/// Why not nalgebra's `Cholesky`: at these sizes the time goes into chains of
/// dependent divisions (nalgebra divides by the pivot for every entry of L
/// and every unknown of a solve) and into its dynamically sized column views.
/// Here the factorisation is right-looking on fixed-size arrays, and the
/// reciprocals of the pivots are kept so that the factor's columns and a
/// solve's unknowns are multiplied instead of divided (as LAPACK's dpotf2
/// scales by 1/l_jj). Measured in isolation (nalgebra -> this): 6x6 factor
/// 90 -> 30 ns, 6-vector solve 28 -> 15 ns, 14-vector solve 255 -> 95 ns;
/// the 14x14 factor stays at ~0.42 us (too large for the compiler to unroll,
/// its short variable-length loops cost what nalgebra's views do). Same
/// factor to rounding (tested against nalgebra).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CholeskyFactor<const N: usize> {
    /// Rows of L: `l[i][k]` = L(i, k) for k < i (the rest is zero).
    l: [[f64; N]; N],
    /// 1 / L(i, i).
    inv_diag: [f64; N],
}

impl<const N: usize> CholeskyFactor<N> {
    /// Factor the lower triangle of `a`; `None` unless every pivot is > 0
    /// (not positive definite, or not finite), as nalgebra's `Cholesky::new`.
    pub fn new(a: &SMatrix<f64, N, N>) -> Option<Self> {
        // Right-looking on columns (contiguous: the updates vectorise): once
        // column k is scaled, it is subtracted from the trailing lower
        // triangle at once, so the next pivot is ready one multiply-subtract
        // after column k (the pivot chain, a square root and a division per
        // column, is the critical path).
        let mut col = [[0.0; N]; N];
        for (j, c) in col.iter_mut().enumerate() {
            c.copy_from_slice(a.column(j).as_slice());
        }
        let mut inv_diag = [0.0; N];
        for k in 0..N {
            let (done, trailing) = col.split_at_mut(k + 1);
            let col_k = &mut done[k];
            let d = col_k[k];
            if d.is_nan() || d <= 0.0 {
                return None;
            }
            // 1 / sqrt(d) as sqrt(d) (1 / d): the square root and the
            // division run side by side instead of one after the other.
            let inv = d.sqrt() * (1.0 / d);
            inv_diag[k] = inv;
            for x in &mut col_k[k + 1..] {
                *x *= inv;
            }
            for (jj, col_j) in trailing.iter_mut().enumerate() {
                let j = k + 1 + jj;
                let ljk = col_k[j];
                for (x, &lik) in col_j[j..].iter_mut().zip(&col_k[j..]) {
                    *x -= lik * ljk;
                }
            }
        }
        // Rows of L for the solves.
        let mut l = [[0.0; N]; N];
        for (i, row) in l.iter_mut().enumerate() {
            for (k, x) in row.iter_mut().enumerate().take(i) {
                *x = col[k][i];
            }
        }
        Some(Self { l, inv_diag })
    }

    /// x with L L^T x = b.
    pub fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut x = [0.0; N];
        x.copy_from_slice(b.as_slice());
        // L y = b: y_i final, it leaves the unknowns below it (column i of L).
        for i in 0..N {
            let yi = x[i] * self.inv_diag[i];
            x[i] = yi;
            for (xr, row) in x[i + 1..].iter_mut().zip(&self.l[i + 1..]) {
                *xr -= row[i] * yi;
            }
        }
        // L^T x = y, last unknown first; x_i then leaves the other unknowns
        // through row i of L.
        for i in (0..N).rev() {
            let xi = x[i] * self.inv_diag[i];
            x[i] = xi;
            for (xk, &lik) in x[..i].iter_mut().zip(&self.l[i][..i]) {
                *xk -= lik * xi;
            }
        }
        SVector::from(x)
    }
}

impl<const N: usize> CholeskyFactor<N> {
    /// A^-1 = L^-T L^-1, explicitly.
    ///
    /// For repeated solves whose accuracy does not matter but whose latency
    /// does: the inverse iteration of [`min_eigenvalue`] is a chain of
    /// dependent solves, and a product with A^-1 has no dependency chain,
    /// while two triangular substitutions are N dependent steps each. Exact
    /// solves (a computed inverse is only as accurate as cond(A) eps in
    /// every entry) keep using [`CholeskyFactor::solve`].
    // Index loops on purpose: the triangular ranges over two arrays read as
    // the formulas, and at N = 6 they unroll completely, which the iterator
    // form (split_at_mut, zip over sub-slices) defeats: 3.6x the
    // instructions (callgrind, the benchmark's scenario).
    #[allow(
        clippy::needless_range_loop,
        reason = "triangular index ranges over two arrays; the iterator form does not unroll"
    )]
    pub fn inverse(&self) -> SpdInverse<N> {
        // Z = L^-1, lower triangular, column by column.
        let mut z = [[0.0; N]; N];
        for j in 0..N {
            z[j][j] = self.inv_diag[j];
            for i in j + 1..N {
                let mut sum = 0.0;
                for k in j..i {
                    sum += self.l[i][k] * z[k][j];
                }
                z[i][j] = -sum * self.inv_diag[i];
            }
        }
        let mut inv = SMatrix::<f64, N, N>::zeros();
        for a in 0..N {
            for b in 0..=a {
                let mut sum = 0.0;
                for row in &z[a..] {
                    sum += row[a] * row[b];
                }
                inv[(a, b)] = sum;
                inv[(b, a)] = sum;
            }
        }
        SpdInverse(inv)
    }
}

/// An explicit inverse of a symmetric positive definite matrix (from
/// [`CholeskyFactor::inverse`]); solves by one matrix-vector product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpdInverse<const N: usize>(pub SMatrix<f64, N, N>);

impl<const N: usize> SpdSolve<N> for SpdInverse<N> {
    fn solve_spd(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        self.0 * b
    }
}

impl<const N: usize> SpdSolve<N> for CholeskyFactor<N> {
    fn solve_spd(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        self.solve(b)
    }
}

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
///
/// The iterates are normalised once, after the last solve: only the
/// direction of a^-k u matters, and it grows by at most cond(a) per solve,
/// far from overflow for the two or three solves used here (an overflow
/// would show as a non-finite norm, treated as a singular matrix). Each
/// solve then waits only for the previous one, not for a norm as well.
pub fn min_eigenvalue<C: SpdSolve<6>>(
    a: &Matrix6<f64>,
    chol: &C,
    u: &mut Vector6<f64>,
    iterations: usize,
) -> f64 {
    // NaN-safe: a NaN norm resets the direction too.
    let usable = u.norm_squared() > 0.0 && u.iter().all(|x| x.is_finite());
    if !usable {
        reset_direction(u);
    }
    if iterations == 0 {
        return (u.transpose() * a * *u)[(0, 0)].max(0.0);
    }
    let mut w = *u;
    for _ in 0..iterations {
        w = chol.solve_spd(&w);
    }
    let n = w.norm();
    if !(n.is_finite() && n > 0.0) {
        // Numerically singular factorisation: the smallest eigenvalue is 0
        // to working precision.
        reset_direction(u);
        return 0.0;
    }
    *u = w * (1.0 / n);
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

/// The factorisation behind a damped least-squares solve with the 6x6 Gram
/// matrix `a` (the IK's J W^-1 J^T, the allocation's T_b T_b^T), and how it
/// was damped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DampedFactor {
    /// Factor of a + mu^2 I; `None` only for a non-finite `a`.
    pub factor: Option<CholeskyFactor<6>>,
    /// Estimate of the smallest eigenvalue of `a` (0 when it is singular).
    pub s2_min: f64,
    /// mu^2 of the [`damping`] schedule (0 away from singularities).
    pub damping: f64,
}

/// One factorisation of `a` serves the eigenvalue estimate ([`min_eigenvalue`]
/// with `iterations` inverse iterations through the explicit inverse, warm
/// started from `u`) and, away from singularities (mu = 0, the common case),
/// the solve itself; otherwise a + mu^2 I is factored. `known_singular`: `a`
/// has rank < 6 by construction (then s2_min = 0 without trying to factor).
/// When `a` is singular with damping switched off (threshold 0), the maximum
/// damping is used rather than failing.
///
/// Inlined into its two callers so the returned factor is built in place
/// (measured: without it, copying it costs 0.8 % of a controller doStep).
#[inline(always)]
pub fn damped_factor(
    a: &Matrix6<f64>,
    known_singular: bool,
    u: &mut Vector6<f64>,
    iterations: usize,
    singular_threshold: f64,
    damping_max: f64,
) -> DampedFactor {
    let plain = if known_singular {
        None
    } else {
        CholeskyFactor::new(a)
    };
    let s2_min = match &plain {
        Some(c) => min_eigenvalue(a, &c.inverse(), u, iterations),
        None => 0.0,
    };
    let mu2 = damping(s2_min, singular_threshold, damping_max);
    let factor = match plain {
        Some(c) if mu2 == 0.0 => Some(c),
        _ => {
            let d = if mu2 > 0.0 {
                mu2
            } else {
                damping_max.max(1e-300)
            };
            CholeskyFactor::new(&(a + Matrix6::identity() * d))
        }
    };
    DampedFactor {
        factor,
        s2_min,
        damping: mu2,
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

    /// Deterministic pseudo-random numbers in [-1, 1) (no dependency).
    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (*seed >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// The factor itself and the solve, against nalgebra's.
    fn check_against_nalgebra<const N: usize>(a: &SMatrix<f64, N, N>, b: &SVector<f64, N>) {
        let ours = CholeskyFactor::new(a).expect("positive definite");
        let theirs = a.cholesky().expect("positive definite");
        let l_ref = theirs.l();
        let scale = l_ref.amax();
        for i in 0..N {
            for k in 0..i {
                assert!(
                    (ours.l[i][k] - l_ref[(i, k)]).abs() < 1e-13 * scale,
                    "L({i},{k})"
                );
            }
            let d = 1.0 / ours.inv_diag[i] - l_ref[(i, i)];
            assert!(
                d.abs() < 1e-13 * scale,
                "L({i},{i}) off by {d:e} of {scale:e}"
            );
            for k in i + 1..N {
                assert_eq!(ours.l[i][k], 0.0);
            }
        }
        let x = ours.solve(b);
        let x_ref = theirs.solve(b);
        // Both backward stable: they differ by ~ cond(a) eps relative
        // (cond <= ~1e4 here), and each solves a x = b to that residual.
        assert!(
            (x - x_ref).amax() < 1e-11 * x_ref.amax(),
            "{:e}",
            (x - x_ref).amax()
        );
        assert_eq!(ours.solve_spd(b), x);
        assert!((a * x - b).amax() < 1e-11 * (a.amax() * x.amax()).max(b.amax()));
    }

    #[test]
    fn cholesky_factor_agrees_with_nalgebra() {
        let mut seed = 7;
        for trial in 0..50 {
            let g = SMatrix::<f64, 14, 14>::from_fn(|_, _| lcg(&mut seed));
            // Spread the scales like M(q): base mass ~ 1e3, joint inertia ~ 1.
            let scale = SVector::<f64, 14>::from_fn(|i, _| if i < 6 { 30.0 } else { 1.0 });
            let d = SMatrix::<f64, 14, 14>::from_diagonal(&scale);
            let a = d * (g * g.transpose()) * d
                + SMatrix::<f64, 14, 14>::identity() * (0.1 + trial as f64 * 0.01);
            let b = SVector::<f64, 14>::from_fn(|_, _| 100.0 * lcg(&mut seed));
            check_against_nalgebra(&a, &b);
            let g6 = Matrix6::from_fn(|_, _| lcg(&mut seed));
            let a6 = g6 * g6.transpose() + Matrix6::identity() * 1e-3;
            let b6 = Vector6::from_fn(|_, _| lcg(&mut seed));
            check_against_nalgebra(&a6, &b6);
        }
        // The controller's own M(q).
        let robot = aiauv_dynamics::Robot::new(&aiauv_dynamics::Params::default()).unwrap();
        let q = aiauv_dynamics::Joints::from_column_slice(&[
            0.2, 0.1, -0.25, -0.1, 0.25, 0.1, -0.2, 0.0,
        ]);
        let m = robot.mass_matrix(&q);
        check_against_nalgebra(&m, &SVector::<f64, 14>::from_fn(|i, _| i as f64 - 6.5));
    }

    #[test]
    fn explicit_inverse_is_the_inverse() {
        let mut seed = 5;
        for trial in 0..50 {
            let g6 = Matrix6::from_fn(|_, _| lcg(&mut seed));
            let a = g6 * g6.transpose() + Matrix6::identity() * (1e-2 + 0.1 * trial as f64);
            let f = CholeskyFactor::new(&a).unwrap();
            let inv = f.inverse();
            assert_eq!(inv.0, inv.0.transpose());
            let cond = a.norm() * inv.0.norm();
            assert!(
                (inv.0 * a - Matrix6::identity()).amax() < 1e-15 * cond,
                "trial {trial}"
            );
            let b = Vector6::from_fn(|_, _| lcg(&mut seed));
            let x = f.solve(&b);
            assert!((inv.solve_spd(&b) - x).amax() < 1e-15 * cond * x.amax());
        }
        // Drives the inverse iteration as the factor does.
        let q = Matrix6::from_fn(|i, j| {
            ((i * 7 + j * 3) % 11) as f64 - 5.0 + if i == j { 9.0 } else { 0.0 }
        })
        .qr()
        .q();
        let d = Vector6::new(5.0, 3.0, 2.0, 1.0, 0.5, 1e-3);
        let a = q * Matrix6::from_diagonal(&d) * q.transpose();
        let mut u = Vector6::zeros();
        let est = min_eigenvalue(&a, &CholeskyFactor::new(&a).unwrap().inverse(), &mut u, 3);
        assert!((est - 1e-3).abs() < 1e-9, "{est}");
    }

    #[test]
    fn gram_matches_nalgebra_bit_for_bit() {
        let mut seed = 3;
        for _ in 0..50 {
            let mut t = SMatrix::<f64, 6, 7>::from_fn(|_, _| 10.0 * lcg(&mut seed));
            assert_eq!(gram(&t), t * t.transpose());
            // With zeroed columns, as the allocation's redistribution uses it.
            t.column_mut(2).fill(0.0);
            t.column_mut(5).fill(0.0);
            assert_eq!(gram(&t), t * t.transpose());
            // a W a^T: the lower triangle as nalgebra's, the upper mirrored.
            let j = SMatrix::<f64, 6, 14>::from_fn(|_, _| lcg(&mut seed));
            let w = SVector::<f64, 14>::from_fn(|_, _| 1.5 + lcg(&mut seed));
            let jw = j * SMatrix::<f64, 14, 14>::from_diagonal(&w);
            let ours = symmetric_product(&jw, &j);
            let theirs = jw * j.transpose();
            assert_eq!(ours, ours.transpose());
            for c in 0..6 {
                for r in c..6 {
                    assert_eq!(ours[(r, c)], theirs[(r, c)]);
                }
            }
            assert!((ours - theirs).amax() < 1e-14 * theirs.amax());
        }
    }

    #[test]
    fn cholesky_factor_refuses_what_nalgebra_refuses() {
        let mut a = Matrix6::identity();
        a[(3, 3)] = 0.0;
        assert!(CholeskyFactor::new(&a).is_none() && a.cholesky().is_none());
        a[(3, 3)] = -1.0;
        assert!(CholeskyFactor::new(&a).is_none() && a.cholesky().is_none());
        a[(3, 3)] = f64::NAN;
        assert!(CholeskyFactor::new(&a).is_none() && a.cholesky().is_none());
        // Indefinite with positive diagonal: fails at the second pivot.
        let b = nalgebra::Matrix2::new(1.0, 2.0, 2.0, 1.0);
        assert!(CholeskyFactor::new(&b).is_none() && b.cholesky().is_none());
    }

    #[test]
    fn damping_schedule() {
        assert_eq!(damping(1.0, 0.5, 0.1), 0.0);
        assert_eq!(damping(0.5, 0.5, 0.1), 0.0);
        assert!((damping(0.25, 0.5, 0.1) - 0.05).abs() < 1e-15);
        assert_eq!(damping(0.0, 0.5, 0.1), 0.1);
    }
}
