//! Spatial (6D) vector algebra in the one convention of this crate: **[linear; angular]**,
//! the ordering of zeta in eq. (3) of the paper (Featherstone's book orders [angular; linear];
//! every formula here is his, with the blocks swapped).
//!
//! - [`Motion`] `[v; omega]`: a twist, the velocity of the frame's origin and the angular
//!   velocity, in that frame's coordinates.
//! - [`Force`] `[f; n]`: a wrench, the force and the moment about the frame's origin.
//! - [`SpatialInertia`] a symmetric 6x6 map from motion to momentum (force-like). It is a
//!   general symmetric matrix, not the 10-parameter rigid-body form, because the link inertia
//!   of this robot is M_RB,i + A_i (rigid body plus added mass).
//! - [`Transform`] a Plücker transform `a_to_b`: coordinates of frame b relative to frame a.
//! - [`JointTransform`] the same for the one shape every joint of the chain has (a translation
//!   along the parent's x axis, then a rotation about the parent's y or z axis), written out so
//!   that the recursions touch only the non-zero entries.
//!
//! Newtypes make a force/motion mix-up a compile error: motions transform with `X`, forces
//! with `X^-T`, inertias with `X^T I X`.

use std::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use nalgebra::{Matrix3, Matrix6, SMatrix, Vector3, Vector6};

/// The skew matrix of `r`: `skew(r) * x = r.cross(x)`.
pub fn skew(r: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -r.z, r.y, r.z, 0.0, -r.x, -r.y, r.x, 0.0)
}

/// A spatial motion vector (twist) `[v; omega]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion(pub Vector6<f64>);

/// A spatial force vector (wrench) `[f; n]`, the moment n about the frame origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Force(pub Vector6<f64>);

macro_rules! vector_ops {
    ($t:ident) => {
        impl $t {
            /// The zero vector.
            pub fn zero() -> Self {
                $t(Vector6::zeros())
            }
            /// From the linear and angular parts.
            pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
                $t(Vector6::new(
                    linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
                ))
            }
            /// The linear part (components 0..3).
            pub fn linear(&self) -> Vector3<f64> {
                Vector3::new(self.0[0], self.0[1], self.0[2])
            }
            /// The angular part (components 3..6).
            pub fn angular(&self) -> Vector3<f64> {
                Vector3::new(self.0[3], self.0[4], self.0[5])
            }
        }
        impl Add for $t {
            type Output = $t;
            fn add(self, o: $t) -> $t {
                $t(self.0 + o.0)
            }
        }
        impl Sub for $t {
            type Output = $t;
            fn sub(self, o: $t) -> $t {
                $t(self.0 - o.0)
            }
        }
        impl AddAssign for $t {
            fn add_assign(&mut self, o: $t) {
                self.0 += o.0;
            }
        }
        impl SubAssign for $t {
            fn sub_assign(&mut self, o: $t) {
                self.0 -= o.0;
            }
        }
        impl Neg for $t {
            type Output = $t;
            fn neg(self) -> $t {
                $t(-self.0)
            }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            fn mul(self, k: f64) -> $t {
                $t(self.0 * k)
            }
        }
    };
}
vector_ops!(Motion);
vector_ops!(Force);

impl Motion {
    /// Motion cross motion `self x m` (Featherstone's `crm`): the rate of change of `m` seen
    /// from a frame moving with `self`, `[w x v2 + v x w2; w x w2]`.
    pub fn cross_motion(&self, m: &Motion) -> Motion {
        let (v, w) = (self.linear(), self.angular());
        let (v2, w2) = (m.linear(), m.angular());
        Motion::new(w.cross(&v2) + v.cross(&w2), w.cross(&w2))
    }

    /// Motion cross force `self x* f` (Featherstone's `crf`, = -crm^T = -ad^T):
    /// `[w x f; w x n + v x f]`. For a body of inertia I moving with twist nu, the wrench that
    /// keeps its momentum I nu constant in inertial space is `nu x* (I nu)` = -ad(nu)^T (I nu).
    pub fn cross_force(&self, f: &Force) -> Force {
        let (v, w) = (self.linear(), self.angular());
        let (fl, n) = (f.linear(), f.angular());
        Force::new(w.cross(&fl), w.cross(&n) + v.cross(&fl))
    }

    /// Power `self . f` (a motion paired with a force).
    pub fn dot(&self, f: &Force) -> f64 {
        self.0.dot(&f.0)
    }

    /// 6x6 matrix of `self x` (acting on motions).
    pub fn cross_motion_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let w = skew(&self.angular());
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
        m.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&skew(&self.linear()));
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
        m
    }
}

/// A symmetric spatial inertia (rigid body, added mass, or their sum), mapping a twist to
/// the momentum `[p; h]` about the frame origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia(pub Matrix6<f64>);

impl SpatialInertia {
    /// The zero inertia.
    pub fn zero() -> Self {
        SpatialInertia(Matrix6::zeros())
    }

    /// A rigid body of `mass` with centre of mass `com` and rotational inertia `inertia_com`
    /// about the centre of mass (frame axes): `[m 1, -m c x; m c x, I_c - m c x c x]`.
    pub fn rigid_body(mass: f64, com: &Vector3<f64>, inertia_com: &Matrix3<f64>) -> Self {
        let c = skew(com);
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(Matrix3::identity() * mass));
        m.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-c * mass));
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(c * mass));
        m.fixed_view_mut::<3, 3>(3, 3)
            .copy_from(&(inertia_com - c * c * mass));
        SpatialInertia(m)
    }

    /// The same inertia seen from a frame whose origin is at `-offset`... precisely: `self` is
    /// given about a point P; the result is about the origin O where P = O + `offset` (axes
    /// unchanged). Used to move the added mass from the link centre to the link frame origin.
    pub fn shifted_from(&self, offset: &Vector3<f64>) -> Self {
        // X maps a twist at O to a twist at P: v_P = v_O + w x offset. I_O = X^T I_P X.
        let x = Transform::new(Matrix3::identity(), *offset);
        x.inertia_to_a(self)
    }

    /// Momentum of a body moving with twist `m`.
    pub fn mul_motion(&self, m: &Motion) -> Force {
        Force(self.0 * m.0)
    }
}

impl Add for SpatialInertia {
    type Output = SpatialInertia;
    fn add(self, o: SpatialInertia) -> SpatialInertia {
        SpatialInertia(self.0 + o.0)
    }
}

impl AddAssign for SpatialInertia {
    fn add_assign(&mut self, o: SpatialInertia) {
        self.0 += o.0;
    }
}

impl Mul<&Motion> for &SpatialInertia {
    type Output = Force;
    fn mul(self, m: &Motion) -> Force {
        self.mul_motion(m)
    }
}

/// A general Plücker transform `a_to_b`. Frame b has its origin at `translation` (r, in a's
/// coordinates) and `rotation` E maps a's coordinates to b's (E = R_ab^T, R_ab = axes of b in a).
///
/// As a 6x6 motion matrix ([linear; angular]): `X = [E, -E r x; 0, E]`; forces transform with
/// `X^-T = [E, 0; -E r x, E]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// E: coordinates in a -> coordinates in b.
    pub rotation: Matrix3<f64>,
    /// r: origin of b, in a's coordinates.
    pub translation: Vector3<f64>,
}

impl Transform {
    /// Frame b = frame a.
    pub fn identity() -> Self {
        Transform {
            rotation: Matrix3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// From E (a -> b coordinates) and r (b's origin in a).
    pub fn new(rotation: Matrix3<f64>, translation: Vector3<f64>) -> Self {
        Transform {
            rotation,
            translation,
        }
    }

    /// A twist at a's origin in a's coordinates -> the same twist at b's origin in b's.
    pub fn motion(&self, m: &Motion) -> Motion {
        let (v, w) = (m.linear(), m.angular());
        Motion::new(
            self.rotation * (v + w.cross(&self.translation)),
            self.rotation * w,
        )
    }

    /// A wrench about a's origin in a's coordinates -> the same wrench about b's origin in b's.
    pub fn force(&self, f: &Force) -> Force {
        let (fl, n) = (f.linear(), f.angular());
        Force::new(
            self.rotation * fl,
            self.rotation * (n - self.translation.cross(&fl)),
        )
    }

    /// b -> a for twists (`X^-1`).
    pub fn inv_motion(&self, m: &Motion) -> Motion {
        let w = self.rotation.tr_mul(&m.angular());
        let v = self.rotation.tr_mul(&m.linear()) - w.cross(&self.translation);
        Motion::new(v, w)
    }

    /// b -> a for wrenches (`X^T`).
    pub fn inv_force(&self, f: &Force) -> Force {
        let fl = self.rotation.tr_mul(&f.linear());
        let n = self.rotation.tr_mul(&f.angular()) + self.translation.cross(&fl);
        Force::new(fl, n)
    }

    /// An inertia about b's origin in b's axes -> about a's origin in a's axes (`X^T I X`).
    pub fn inertia_to_a(&self, i_b: &SpatialInertia) -> SpatialInertia {
        let x = self.motion_matrix();
        SpatialInertia(x.transpose() * i_b.0 * x)
    }

    /// `self` is a_to_b, `b_to_c` is b_to_c: returns a_to_c.
    pub fn then(&self, b_to_c: &Transform) -> Transform {
        Transform {
            rotation: b_to_c.rotation * self.rotation,
            translation: self.translation + self.rotation.tr_mul(&b_to_c.translation),
        }
    }

    /// b_to_a.
    pub fn inverse(&self) -> Transform {
        Transform {
            rotation: self.rotation.transpose(),
            translation: -(self.rotation * self.translation),
        }
    }

    /// The 6x6 matrix acting on motion vectors.
    pub fn motion_matrix(&self) -> Matrix6<f64> {
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.rotation);
        x.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-self.rotation * skew(&self.translation)));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.rotation);
        x
    }
}

/// The axis of a revolute joint (in the parent's and the child's frame alike).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// Rotation about y (pitch joints, even joints of the paper).
    Y,
    /// Rotation about z (yaw joints, odd joints of the paper).
    Z,
}

impl Axis {
    /// 0-based component of the axis in a 3-vector (y = 1, z = 2).
    pub const fn index(self) -> usize {
        match self {
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The plane (i, j) that the rotation turns: R e_i = c e_i + s e_j, R e_j = -s e_i + c e_j.
    const fn plane(self) -> (usize, usize) {
        match self {
            Axis::Z => (0, 1),
            Axis::Y => (2, 0),
        }
    }

    /// The unit vector.
    pub fn unit(self) -> Vector3<f64> {
        let mut e = Vector3::zeros();
        e[self.index()] = 1.0;
        e
    }
}

/// The parent-to-child transform of one joint of the chain, X_up = X_J(q) X_T: the child frame
/// sits at `offset` along the parent's x axis and is rotated by `q` about `axis`.
///
/// Same meaning as [`Transform`] with E = R_axis(q)^T and r = (offset, 0, 0), but every
/// operation touches only the entries that are not structurally zero (about a quarter of the
/// flops of a general 6x6 transform, README.md "Benchmarks").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointTransform {
    /// The joint axis.
    pub axis: Axis,
    /// cos q.
    pub cos: f64,
    /// sin q.
    pub sin: f64,
    /// Joint position along the parent's x axis (m).
    pub offset: f64,
}

impl JointTransform {
    /// Joint at `offset` on the parent's x axis, rotated by `q` about `axis`.
    pub fn new(axis: Axis, q: f64, offset: f64) -> Self {
        let (sin, cos) = q.sin_cos();
        JointTransform {
            axis,
            cos,
            sin,
            offset,
        }
    }

    /// The general form (for tests and non-hot code).
    pub fn to_transform(&self) -> Transform {
        Transform::new(
            self.rotation_child_to_parent().transpose(),
            Vector3::new(self.offset, 0.0, 0.0),
        )
    }

    /// R = R_axis(q): child coordinates -> parent coordinates.
    pub fn rotation_child_to_parent(&self) -> Matrix3<f64> {
        let (i, j) = self.axis.plane();
        let mut r = Matrix3::identity();
        r[(i, i)] = self.cos;
        r[(j, j)] = self.cos;
        r[(j, i)] = self.sin;
        r[(i, j)] = -self.sin;
        r
    }

    /// R x on components (base + I, base + J) of a 6-vector: child -> parent coordinates.
    #[inline(always)]
    fn rot<const I: usize, const J: usize>(&self, x: &mut Vector6<f64>, base: usize) {
        let (a, b) = (x[base + I], x[base + J]);
        x[base + I] = self.cos * a - self.sin * b;
        x[base + J] = self.sin * a + self.cos * b;
    }

    /// E x = R^T x: parent -> child coordinates.
    #[inline(always)]
    fn rot_t<const I: usize, const J: usize>(&self, x: &mut Vector6<f64>, base: usize) {
        let (a, b) = (x[base + I], x[base + J]);
        x[base + I] = self.cos * a + self.sin * b;
        x[base + J] = -self.sin * a + self.cos * b;
    }

    #[inline(always)]
    fn motion_in<const I: usize, const J: usize>(&self, m: &Motion) -> Motion {
        let l = self.offset;
        let mut x = m.0;
        // w x (l e_x) = l (0, w_z, -w_y)
        x[1] += l * m.0[5];
        x[2] -= l * m.0[4];
        self.rot_t::<I, J>(&mut x, 0);
        self.rot_t::<I, J>(&mut x, 3);
        Motion(x)
    }

    /// Parent twist -> child twist: `v_c = E (v_p + w_p x r)`, `w_c = E w_p`.
    #[inline]
    pub fn motion(&self, m: &Motion) -> Motion {
        match self.axis {
            Axis::Z => self.motion_in::<0, 1>(m),
            Axis::Y => self.motion_in::<2, 0>(m),
        }
    }

    #[inline(always)]
    fn inv_motion_in<const I: usize, const J: usize>(&self, m: &Motion) -> Motion {
        let l = self.offset;
        let mut x = m.0;
        self.rot::<I, J>(&mut x, 0);
        self.rot::<I, J>(&mut x, 3);
        // (l e_x) x w = l (0, -w_z, w_y)
        x[1] -= l * x[5];
        x[2] += l * x[4];
        Motion(x)
    }

    /// Child twist -> parent twist (`X^-1`): `w_p = R w_c`, `v_p = R v_c + r x w_p`.
    #[inline]
    pub fn inv_motion(&self, m: &Motion) -> Motion {
        match self.axis {
            Axis::Z => self.inv_motion_in::<0, 1>(m),
            Axis::Y => self.inv_motion_in::<2, 0>(m),
        }
    }

    #[inline(always)]
    fn force_in<const I: usize, const J: usize>(&self, f: &Force) -> Force {
        let l = self.offset;
        let mut x = f.0;
        x[4] += l * f.0[2];
        x[5] -= l * f.0[1];
        self.rot_t::<I, J>(&mut x, 0);
        self.rot_t::<I, J>(&mut x, 3);
        Force(x)
    }

    /// Parent wrench -> child wrench (`X^-T`): `f_c = E f_p`, `n_c = E (n_p - r x f_p)`.
    #[inline]
    pub fn force(&self, f: &Force) -> Force {
        match self.axis {
            Axis::Z => self.force_in::<0, 1>(f),
            Axis::Y => self.force_in::<2, 0>(f),
        }
    }

    #[inline(always)]
    fn inv_force_in<const I: usize, const J: usize>(&self, f: &Force) -> Force {
        let l = self.offset;
        let mut x = f.0;
        self.rot::<I, J>(&mut x, 0);
        self.rot::<I, J>(&mut x, 3);
        // (l e_x) x f = l (0, -f_z, f_y)
        x[4] -= l * x[2];
        x[5] += l * x[1];
        Force(x)
    }

    /// Child wrench -> parent wrench (`X^T`): `f_p = R f_c`, `n_p = R n_c + r x f_p`.
    #[inline]
    pub fn inv_force(&self, f: &Force) -> Force {
        match self.axis {
            Axis::Z => self.inv_force_in::<0, 1>(f),
            Axis::Y => self.inv_force_in::<2, 0>(f),
        }
    }

    /// [`JointTransform::inv_force`] applied to rows `first..` of `rows`, each row one wrench
    /// (columns = the six components, so each component is a contiguous column).
    #[inline]
    pub fn inv_force_rows<const N: usize>(&self, rows: &mut SMatrix<f64, N, 6>, first: usize) {
        match self.axis {
            Axis::Z => self.inv_force_rows_in::<0, 1, N>(rows, first),
            Axis::Y => self.inv_force_rows_in::<2, 0, N>(rows, first),
        }
    }

    #[inline(always)]
    fn inv_force_rows_in<const I: usize, const J: usize, const N: usize>(
        &self,
        rows: &mut SMatrix<f64, N, 6>,
        first: usize,
    ) {
        let (c, s, l) = (self.cos, self.sin, self.offset);
        let x = rows.as_mut_slice();
        for base in [0, 3] {
            for r in first..N {
                let (a, b) = (x[(base + I) * N + r], x[(base + J) * N + r]);
                x[(base + I) * N + r] = c * a - s * b;
                x[(base + J) * N + r] = s * a + c * b;
            }
        }
        for r in first..N {
            x[4 * N + r] -= l * x[2 * N + r];
            x[5 * N + r] += l * x[N + r];
        }
    }

    /// A free vector in parent coordinates -> child coordinates (E x).
    #[inline]
    pub fn rotate_to_child(&self, v: &Vector3<f64>) -> Vector3<f64> {
        let (i, j) = self.axis.plane();
        let mut x = *v;
        let (a, b) = (x[i], x[j]);
        x[i] = self.cos * a + self.sin * b;
        x[j] = -self.sin * a + self.cos * b;
        x
    }

    /// Child inertia (about the child origin, child axes) -> parent (`X^T I X`).
    ///
    /// With I = [A B; B^T C] (A, C symmetric 3x3), first the axes are turned,
    /// A' = R A R^T, B' = R B R^T, C' = R C R^T (only the plane the joint turns changes), then
    /// the origin moves by r, `T^T I T` with `T = [1, -r x; 0, 1]`:
    /// A'' = A', B'' = B' - A' [r x], C'' = C' + [r x] B' + ([r x] B')^T - [r x] A' [r x].
    /// With r = l e_x, [r x] has two non-zero entries and each product is a handful of terms.
    /// Only the 21 independent entries are computed (about 90 flops instead of ~430 for
    /// X^T I X with dense 6x6 products).
    #[inline]
    pub fn inertia_to_parent(&self, i_c: &SpatialInertia) -> SpatialInertia {
        self.inertia_to_parent_plus(i_c, &SpatialInertia::zero())
    }

    /// `parent + X^T i_c X`: the composite / articulated inertia step of the recursions, with
    /// the sum formed while the result is written (one pass over the 36 entries).
    #[inline]
    pub fn inertia_to_parent_plus(
        &self,
        i_c: &SpatialInertia,
        parent: &SpatialInertia,
    ) -> SpatialInertia {
        match self.axis {
            Axis::Z => self.inertia_to_parent_in::<0, 1>(i_c, parent),
            Axis::Y => self.inertia_to_parent_in::<2, 0>(i_c, parent),
        }
    }

    #[inline(always)]
    fn inertia_to_parent_in<const I: usize, const J: usize>(
        &self,
        i_c: &SpatialInertia,
        parent: &SpatialInertia,
    ) -> SpatialInertia {
        // Blocks of the symmetric input, [A B; B^T C] (A, C symmetric).
        let m = &i_c.0;
        let mut a = [[0.0; 3]; 3];
        let mut b = [[0.0; 3]; 3];
        let mut cc = [[0.0; 3]; 3];
        for r in 0..3 {
            for col in 0..3 {
                a[r][col] = m[(r, col)];
                b[r][col] = m[(r, 3 + col)];
                cc[r][col] = m[(3 + r, 3 + col)];
            }
        }
        // Turn the axes: A' = R A R^T, B' = R B R^T, C' = R C R^T, R a rotation in plane (I, J).
        let (c, s) = (self.cos, self.sin);
        let rot = Plane::<I, J> {
            c,
            s,
            c2: c * c,
            s2: s * s,
            cs: c * s,
        };
        rot.symmetric(&mut a);
        rot.symmetric(&mut cc);
        rot.general(&mut b);
        // Move the origin by r = l e_x (derivation in the function's doc):
        // B'' = B' - A' [r x],  C'' = C' + [r x] B' + ([r x] B')^T - [r x] A' [r x].
        let l = self.offset;
        let l2 = l * l;
        let c01 = cc[0][1] - l * b[2][0];
        let c02 = cc[0][2] + l * b[1][0];
        let c11 = cc[1][1] - 2.0 * l * b[2][1] + l2 * a[2][2];
        let c12 = cc[1][2] - l * b[2][2] + l * b[1][1] - l2 * a[2][1];
        let c22 = cc[2][2] + 2.0 * l * b[1][2] + l2 * a[1][1];
        let cn = [[cc[0][0], c01, c02], [c01, c11, c12], [c02, c12, c22]];
        let mut bn = b;
        for r in 0..3 {
            bn[r][1] -= l * a[r][2];
            bn[r][2] += l * a[r][1];
        }
        let mut out = parent.0;
        for r in 0..3 {
            for col in 0..3 {
                out[(r, col)] += a[r][col];
                out[(r, 3 + col)] += bn[r][col];
                out[(3 + col, r)] += bn[r][col];
                out[(3 + r, 3 + col)] += cn[r][col];
            }
        }
        SpatialInertia(out)
    }
}

/// A rotation R in the coordinate plane (I, J): R e_I = c e_I + s e_J, R e_J = -s e_I + c e_J,
/// the third axis K fixed; with c^2, s^2 and cs precomputed.
struct Plane<const I: usize, const J: usize> {
    c: f64,
    s: f64,
    c2: f64,
    s2: f64,
    cs: f64,
}

impl<const I: usize, const J: usize> Plane<I, J> {
    const K: usize = 3 - I - J;

    /// S <- R S R^T for a symmetric S (only the entries that change are computed).
    #[inline(always)]
    fn symmetric(&self, m: &mut [[f64; 3]; 3]) {
        let k = Self::K;
        let (c, s) = (self.c, self.s);
        let (ik, jk) = (m[I][k], m[J][k]);
        let (ii, jj, ij) = (m[I][I], m[J][J], m[I][J]);
        let new_ik = c * ik - s * jk;
        let new_jk = s * ik + c * jk;
        let new_ii = self.c2 * ii - 2.0 * self.cs * ij + self.s2 * jj;
        let new_jj = self.s2 * ii + 2.0 * self.cs * ij + self.c2 * jj;
        let new_ij = self.cs * (ii - jj) + (self.c2 - self.s2) * ij;
        m[I][k] = new_ik;
        m[k][I] = new_ik;
        m[J][k] = new_jk;
        m[k][J] = new_jk;
        m[I][I] = new_ii;
        m[J][J] = new_jj;
        m[I][J] = new_ij;
        m[J][I] = new_ij;
    }

    /// B <- R B R^T for a general B.
    #[inline(always)]
    fn general(&self, m: &mut [[f64; 3]; 3]) {
        let k = Self::K;
        let (c, s) = (self.c, self.s);
        // Row K and column K each turn as a vector (the (K, K) entry stays).
        let (ik, jk) = (m[I][k], m[J][k]);
        m[I][k] = c * ik - s * jk;
        m[J][k] = s * ik + c * jk;
        let (ki, kj) = (m[k][I], m[k][J]);
        m[k][I] = c * ki - s * kj;
        m[k][J] = s * ki + c * kj;
        // The 2x2 block in the plane turns from both sides.
        let (ii, ij, ji, jj) = (m[I][I], m[I][J], m[J][I], m[J][J]);
        let (r_ii, r_ij) = (c * ii - s * ji, c * ij - s * jj);
        let (r_ji, r_jj) = (s * ii + c * ji, s * ij + c * jj);
        m[I][I] = c * r_ii - s * r_ij;
        m[I][J] = s * r_ii + c * r_ij;
        m[J][I] = c * r_ji - s * r_jj;
        m[J][J] = s * r_ji + c * r_jj;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    fn v3(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z)
    }

    fn close6(a: &Vector6<f64>, b: &Vector6<f64>, tol: f64) {
        assert!((a - b).amax() <= tol, "{a} vs {b}");
    }

    // Round-off of a handful of flops on numbers of order 1.
    const TIGHT: f64 = 1e-13;

    #[test]
    fn cross_products_by_hand() {
        // [v; w] = [(1,0,0); (0,0,1)]: spinning about z while moving along x.
        let m = Motion::new(v3(1.0, 0.0, 0.0), v3(0.0, 0.0, 1.0));
        // m x m2 with m2 = [(0,1,0); (1,0,0)]:
        // w x v2 + v x w2 = z x y + x x x = (-1,0,0); w x w2 = z x x = (0,1,0).
        let m2 = Motion::new(v3(0.0, 1.0, 0.0), v3(1.0, 0.0, 0.0));
        close6(
            &m.cross_motion(&m2).0,
            &Vector6::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0),
            TIGHT,
        );
        // m x* f with f = [(0,1,0); (0,0,2)]:
        // w x f = z x y = (-1,0,0); w x n + v x f = 0 + x x y = (0,0,1).
        let f = Force::new(v3(0.0, 1.0, 0.0), v3(0.0, 0.0, 2.0));
        close6(
            &m.cross_force(&f).0,
            &Vector6::new(-1.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            TIGHT,
        );
        // Duality: crf = -crm^T, so (m x m2) . f = -m2 . (m x* f).
        let a = Motion::new(v3(0.3, -1.2, 0.7), v3(-0.4, 0.9, 1.1));
        let b = Motion::new(v3(1.5, 0.2, -0.6), v3(0.8, -0.3, 0.25));
        let g = Force::new(v3(-0.7, 0.4, 1.3), v3(0.2, 0.6, -0.9));
        let lhs = a.cross_motion(&b).dot(&g);
        let rhs = -b.dot(&a.cross_force(&g));
        assert!((lhs - rhs).abs() < TIGHT);
        // A motion crossed with itself vanishes.
        close6(&a.cross_motion(&a).0, &Vector6::zeros(), TIGHT);
    }

    #[test]
    fn ad_transpose_of_a_spinning_rigid_body() {
        // A body with its centre of mass at the origin, principal inertia diag(1, 2, 3),
        // spinning with w = (1, 1, 0): the gyroscopic moment is w x (I w) = (1,1,0) x (1,2,0)
        // = (0, 0, 1), and a body moving with v = (1, 0, 0) and w = (0, 0, 1) needs the
        // centripetal force w x (m v) = m (0, 1, 0) and no moment (w x I w = 0, v x m v = 0).
        let i = SpatialInertia::rigid_body(
            2.0,
            &Vector3::zeros(),
            &Matrix3::from_diagonal(&v3(1.0, 2.0, 3.0)),
        );
        let nu = Motion::new(Vector3::zeros(), v3(1.0, 1.0, 0.0));
        close6(
            &nu.cross_force(&i.mul_motion(&nu)).0,
            &Vector6::new(0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            TIGHT,
        );
        let nu = Motion::new(v3(1.0, 0.0, 0.0), v3(0.0, 0.0, 1.0));
        close6(
            &nu.cross_force(&i.mul_motion(&nu)).0,
            &Vector6::new(0.0, 2.0, 0.0, 0.0, 0.0, 0.0),
            TIGHT,
        );
    }

    #[test]
    fn transform_of_a_pure_translation_by_hand() {
        // b at r = (1, 0, 0), same axes. A spin w = (0,0,1) at a's origin moves b's origin
        // with w x r = (0, 1, 0). A force f = (0, 1, 0) at a's origin has, about b's origin,
        // the moment -r x f = (0, 0, -1).
        let x = Transform::new(Matrix3::identity(), v3(1.0, 0.0, 0.0));
        let m = Motion::new(Vector3::zeros(), v3(0.0, 0.0, 1.0));
        close6(
            &x.motion(&m).0,
            &Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
            TIGHT,
        );
        let f = Force::new(v3(0.0, 1.0, 0.0), Vector3::zeros());
        close6(
            &x.force(&f).0,
            &Vector6::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0),
            TIGHT,
        );
        // Power is frame independent.
        let m = Motion::new(v3(0.2, -0.5, 0.9), v3(1.0, 0.3, -0.2));
        let f = Force::new(v3(-0.3, 0.8, 0.1), v3(0.4, -0.6, 0.5));
        let x = Transform::new(
            *Rotation3::from_euler_angles(0.3, -0.7, 1.1).matrix(),
            v3(0.4, -0.2, 0.9),
        );
        assert!((m.dot(&f) - x.motion(&m).dot(&x.force(&f))).abs() < TIGHT);
        close6(&x.inv_motion(&x.motion(&m)).0, &m.0, TIGHT);
        close6(&x.inv_force(&x.force(&f)).0, &f.0, TIGHT);
        close6(&x.motion(&m).0, &(x.motion_matrix() * m.0), TIGHT);
        // Composition and inverse.
        let y = Transform::new(
            *Rotation3::from_euler_angles(-0.5, 0.2, 0.4).matrix(),
            v3(-0.1, 0.7, 0.3),
        );
        close6(&x.then(&y).motion(&m).0, &y.motion(&x.motion(&m)).0, TIGHT);
        close6(&x.inverse().motion(&x.motion(&m)).0, &m.0, TIGHT);
    }

    #[test]
    fn inertia_shift_is_the_parallel_axis_theorem() {
        // A point-like body (no rotational inertia about its centre) of mass 2 at P = (0, 3, 0)
        // seen from O: I_zz about O = m d^2 = 18, I_xx = 18, I_yy = 0, and the momentum of a
        // spin w_z = 1 about O is m (w x P) = 2 (-3, 0, 0).
        let i_p = SpatialInertia::rigid_body(2.0, &Vector3::zeros(), &Matrix3::zeros());
        let i_o = i_p.shifted_from(&v3(0.0, 3.0, 0.0));
        let expected = SpatialInertia::rigid_body(2.0, &v3(0.0, 3.0, 0.0), &Matrix3::zeros());
        assert!((i_o.0 - expected.0).amax() < TIGHT);
        assert!((i_o.0[(5, 5)] - 18.0).abs() < TIGHT && (i_o.0[(3, 3)] - 18.0).abs() < TIGHT);
        assert!(i_o.0[(4, 4)].abs() < TIGHT);
        let h = i_o.mul_motion(&Motion::new(Vector3::zeros(), v3(0.0, 0.0, 1.0)));
        close6(&h.0, &Vector6::new(-6.0, 0.0, 0.0, 0.0, 0.0, 18.0), TIGHT);
    }

    #[test]
    fn joint_transform_equals_general_transform() {
        let m = Motion::new(v3(0.2, -0.5, 0.9), v3(1.0, 0.3, -0.2));
        let f = Force::new(v3(-0.3, 0.8, 0.1), v3(0.4, -0.6, 0.5));
        let mut a = Matrix6::<f64>::zeros();
        for r in 0..6 {
            for c in 0..6 {
                a[(r, c)] = ((r * 7 + c * 3) % 11) as f64 * 0.1 + if r == c { 2.0 } else { 0.0 };
            }
        }
        let inertia = SpatialInertia(a + a.transpose());
        for axis in [Axis::Y, Axis::Z] {
            for q in [0.0, 0.7, -2.1] {
                let x = JointTransform::new(axis, q, 0.37);
                let g = x.to_transform();
                // The rotation is right-handed about the axis.
                let r = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis.unit()), q);
                assert!((r.matrix() - x.rotation_child_to_parent()).amax() < TIGHT);
                close6(&x.motion(&m).0, &g.motion(&m).0, TIGHT);
                close6(&x.inv_motion(&m).0, &g.inv_motion(&m).0, TIGHT);
                close6(&x.force(&f).0, &g.force(&f).0, TIGHT);
                close6(&x.inv_force(&f).0, &g.inv_force(&f).0, TIGHT);
                let d = x.inertia_to_parent(&inertia).0 - g.inertia_to_a(&inertia).0;
                assert!(d.amax() < 1e-12, "{d}");
            }
        }
    }
}
