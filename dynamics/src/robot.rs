//! The robot: model constants precomputed from [`Params`] and the recursive algorithms
//! (CRBA for M(q), RNEA for the bias terms, ABA for the forward dynamics) on the floating-base
//! chain of README.md, with added mass inside the link inertias and the fluid forces of strip
//! theory as external link wrenches.
//!
//! Loop names follow Featherstone (Rigid Body Dynamics Algorithms, 2008): `x_up[j]` is the
//! parent-to-child transform of joint j, `S` the joint's motion subspace (a unit angular axis
//! in the child frame), `nu` link twists, `c` velocity-product accelerations, `i_a`/`p_a`
//! articulated inertias and bias forces, `u_col`/`d`/`u` the ABA projections.
//!
//! Link index i = 0..9 (link i+1 of the paper), joint index j = 0..8 joins link j (parent) to
//! link j+1 (child). Generalized coordinate order is zeta = [v; omega; q_dot] (eq. 3).

use nalgebra::{
    Cholesky, Isometry3, Matrix3, Matrix6, Point3, SMatrix, Translation3, Unit, UnitQuaternion,
    Vector3, Vector6,
};

use crate::params::MAX_QUADRATURE_POINTS;
use crate::spatial::{Axis, Force, JointTransform, Motion, SpatialInertia, Transform};
use crate::{
    Config, Joints, Mat6x14, Mat14, Mat14x7, N_JOINTS, N_LINKS, N_THRUSTERS, ParamError, Params,
    State, Thrusts, Vec14,
};

/// Constants of one link, in the link's frame (origin at the tail-side joint; for the base,
/// link index 0, at the centre of the link).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// L (m).
    pub length: f64,
    /// x coordinate of the tail end: -L/2 for the base, 0 for the others.
    pub tail: f64,
    /// Centre of buoyancy = geometric centre (m).
    pub centre: Vector3<f64>,
    /// Centre of gravity, `cg_below_cb` below the centre (m).
    pub com: Vector3<f64>,
    /// m = rho V (kg).
    pub mass: f64,
    /// Rotational inertia about the centre of gravity, link axes (kg m^2) (solid cylinder).
    pub inertia_com: Matrix3<f64>,
    /// M_RB about the frame origin.
    pub rigid_inertia: SpatialInertia,
    /// A (added mass) about the frame origin.
    pub added_mass: SpatialInertia,
    /// M_RB + A about the frame origin: the inertia the recursions use.
    pub inertia: SpatialInertia,
    /// Weight m g (N).
    pub weight: f64,
    /// Buoyancy B = ratio * m g (N).
    pub buoyancy: f64,
    /// Axial drag coefficient k (kg/m): axial force -k |u| u (skin friction, plus form drag on
    /// the end links).
    pub axial_drag: f64,
    /// Gauss-Legendre nodes s_k (m) along the link axis (physical coordinate, link frame).
    nodes: [f64; MAX_QUADRATURE_POINTS],
    /// Gauss-Legendre weights (m) (sum to L).
    weights: [f64; MAX_QUADRATURE_POINTS],
}

/// One revolute joint: position on the parent's x axis and rotation axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Joint {
    /// Rotation axis (z for joints 1, 3, 5, 7 of the paper, y for 2, 4, 6, 8).
    pub axis: Axis,
    /// Joint position along the parent link's x axis (m) (L1/2 for joint 1, L_i otherwise).
    pub placement: f64,
}

/// One thruster, its direction normalised, with its unit-force wrench about the link origin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Thruster {
    /// 0-based link index.
    pub link: usize,
    /// Point of application in the link frame (m).
    pub position: Vector3<f64>,
    /// Unit direction in the link frame.
    pub direction: Vector3<f64>,
    /// [t; p x t]: the wrench of a 1 N force, about the link origin, link frame.
    pub unit_wrench: Force,
}

/// All constants of the model, precomputed from [`Params`] by [`Robot::new`].
#[derive(Clone, Debug)]
pub struct Robot {
    params: Params,
    links: [Link; N_LINKS],
    joints: [Joint; N_JOINTS],
    thrusters: [Thruster; N_THRUSTERS],
    n_quad: usize,
    /// 1/2 rho (2 r) Cd: quadratic cross-flow drag per metre (kg/m^2).
    cross_quadratic: f64,
    /// Linear cross-flow damping per metre (N s/m^2).
    cross_linear: f64,
    /// Roll damping per metre of link.
    roll_quadratic: f64,
    roll_linear: f64,
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton iteration on P_n, Golub-Welsch free).
fn gauss_legendre(n: usize) -> ([f64; MAX_QUADRATURE_POINTS], [f64; MAX_QUADRATURE_POINTS]) {
    let mut x = [0.0; MAX_QUADRATURE_POINTS];
    let mut w = [0.0; MAX_QUADRATURE_POINTS];
    for k in 0..n {
        // Tricomi's initial guess, then Newton; converges to machine precision in < 10 steps.
        let mut z = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            // Legendre recurrence: (m+1) P_{m+1} = (2m+1) z P_m - m P_{m-1}.
            let (mut p0, mut p1) = (1.0, z);
            for m in 1..n {
                let p2 = ((2 * m + 1) as f64 * z * p1 - m as f64 * p0) / (m + 1) as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { z } else { p1 };
            let pn1 = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (z * pn - pn1) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[k] = z;
        w[k] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
    (x, w)
}

/// The motion subspace S of a joint, scaled by `rate`: [0; axis * rate] in the child frame.
#[inline]
fn joint_motion(axis: Axis, rate: f64) -> Motion {
    let mut m = Vector6::zeros();
    m[3 + axis.index()] = rate;
    Motion(m)
}

impl Robot {
    /// Validates `p` (finite, positive lengths, radius, density, ...) and precomputes the link
    /// inertias (rigid + added mass, about each frame origin), joint placements, thruster
    /// wrenches and quadrature nodes.
    pub fn new(p: &Params) -> Result<Robot, ParamError> {
        p.validate()?;
        let r = p.radius;
        let area = std::f64::consts::PI * r * r;
        let n_quad = p.quadrature_points;
        let (gl_x, gl_w) = gauss_legendre(n_quad);
        let links: [Link; N_LINKS] = std::array::from_fn(|i| {
            let length = p.link_length[i];
            let tail = if i == 0 { -0.5 * length } else { 0.0 };
            let centre = Vector3::new(tail + 0.5 * length, 0.0, 0.0);
            let com = centre + Vector3::new(0.0, 0.0, p.cg_below_cb);
            let mass = p.rho * p.link_volume[i];
            // Solid cylinder about its centre of gravity (README.md).
            let i_xx = 0.5 * mass * r * r;
            let i_yy = mass * length * length / 12.0 + 0.25 * mass * r * r;
            let inertia_com = Matrix3::from_diagonal(&Vector3::new(i_xx, i_yy, i_yy));
            let rigid_inertia = SpatialInertia::rigid_body(mass, &com, &inertia_com);
            // Cylinder added mass about the link centre (Schjolberg and Fossen 1994, README.md).
            let displaced = p.rho * area * length;
            let a_t = p.added_mass_ca * displaced;
            let a_r = p.added_mass_ca * displaced * length * length / 12.0;
            let a_centre = SpatialInertia(Matrix6::from_diagonal(&Vector6::new(
                p.added_mass_axial * displaced,
                a_t,
                a_t,
                0.0,
                a_r,
                a_r,
            )));
            let added_mass = a_centre.shifted_from(&centre);
            let weight = mass * p.gravity;
            let end_link = i == 0 || i == N_LINKS - 1;
            let axial_drag =
                0.5 * p.rho * p.skin_friction_cf * 2.0 * std::f64::consts::PI * r * length
                    + if end_link {
                        0.5 * p.rho * p.axial_form_cd * area
                    } else {
                        0.0
                    };
            let mut nodes = [0.0; MAX_QUADRATURE_POINTS];
            let mut weights = [0.0; MAX_QUADRATURE_POINTS];
            for k in 0..n_quad {
                nodes[k] = tail + 0.5 * length * (1.0 + gl_x[k]);
                weights[k] = 0.5 * length * gl_w[k];
            }
            Link {
                length,
                tail,
                centre,
                com,
                mass,
                inertia_com,
                rigid_inertia,
                added_mass,
                inertia: rigid_inertia + added_mass,
                weight,
                buoyancy: p.buoyancy_ratio * weight,
                axial_drag,
                nodes,
                weights,
            }
        });
        let joints: [Joint; N_JOINTS] = std::array::from_fn(|j| Joint {
            // Joints 1, 3, 5, 7 (j even) about z, 2, 4, 6, 8 about y (paper Table 2).
            axis: if j % 2 == 0 { Axis::Z } else { Axis::Y },
            placement: if j == 0 {
                0.5 * p.link_length[0]
            } else {
                p.link_length[j]
            },
        });
        let thrusters: [Thruster; N_THRUSTERS] = std::array::from_fn(|k| {
            let t = &p.thrusters[k];
            let position = Vector3::from(t.position);
            let direction = Vector3::from(t.direction).normalize();
            Thruster {
                link: t.link,
                position,
                direction,
                unit_wrench: Force::new(direction, position.cross(&direction)),
            }
        });
        Ok(Robot {
            params: p.clone(),
            links,
            joints,
            thrusters,
            n_quad,
            cross_quadratic: 0.5 * p.rho * 2.0 * r * p.drag_cross_cd,
            cross_linear: p.drag_cross_linear,
            roll_quadratic: p.roll_damping_quadratic,
            roll_linear: p.roll_damping_linear,
        })
    }

    /// The parameters this robot was built from.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The link constants (index 0 = base).
    pub fn links(&self) -> &[Link; N_LINKS] {
        &self.links
    }

    /// The joint constants.
    pub fn joints(&self) -> &[Joint; N_JOINTS] {
        &self.joints
    }

    /// The thrusters, directions normalised.
    pub fn thrusters(&self) -> &[Thruster; N_THRUSTERS] {
        &self.thrusters
    }

    /// Total mass sum m_i (kg).
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.mass).sum()
    }

    /// X_up of every joint at q.
    #[inline]
    fn x_up(&self, q: &Joints) -> [JointTransform; N_JOINTS] {
        std::array::from_fn(|j| {
            JointTransform::new(self.joints[j].axis, q[j], self.joints[j].placement)
        })
    }

    /// Link twists nu_i (link frames) from the base twist `nu0` and the joint rates.
    #[inline]
    fn link_twists(
        &self,
        x_up: &[JointTransform; N_JOINTS],
        nu0: Motion,
        qd: &[f64],
    ) -> [Motion; N_LINKS] {
        let mut nu = [nu0; N_LINKS];
        for j in 0..N_JOINTS {
            nu[j + 1] = x_up[j].motion(&nu[j]) + joint_motion(self.joints[j].axis, qd[j]);
        }
        nu
    }

    /// The NED down direction e_z in every link frame: R_i^T e_z.
    #[inline]
    fn down_directions(
        &self,
        x_up: &[JointTransform; N_JOINTS],
        down_base: Vector3<f64>,
    ) -> [Vector3<f64>; N_LINKS] {
        let mut d = [down_base; N_LINKS];
        for j in 0..N_JOINTS {
            d[j + 1] = x_up[j].rotate_to_child(&d[j]);
        }
        d
    }

    /// Gravity at the centre of gravity and buoyancy at the centre of buoyancy, as a wrench about
    /// the link origin (the g(q, eta2) of eq. 1, with the opposite sign: a force on the link).
    #[inline]
    fn hydrostatic_wrench(&self, i: usize, down: &Vector3<f64>) -> Force {
        let l = &self.links[i];
        let w = down * l.weight;
        let b = down * (-l.buoyancy);
        Force::new(w + b, l.com.cross(&w) + l.centre.cross(&b))
    }

    /// Dissipative fluid forces on link i moving with twist `nu_r` relative to the water, about
    /// the link origin (the -D(zeta) zeta of eq. 1, per link).
    #[inline]
    fn damping_wrench(&self, i: usize, nu_r: &Motion) -> Force {
        let l = &self.links[i];
        let x = &nu_r.0;
        let (u, v, w, p, q, r) = (x[0], x[1], x[2], x[3], x[4], x[5]);
        // Cross flow: strip theory, integrated in the physical coordinate s (README.md).
        let (mut fy, mut fz, mut ny, mut nz) = (0.0, 0.0, 0.0, 0.0);
        for k in 0..self.n_quad {
            let s = l.nodes[k];
            let vy = v + r * s;
            let vz = w - q * s;
            let speed = (vy * vy + vz * vz).sqrt();
            let c = (self.cross_quadratic * speed + self.cross_linear) * l.weights[k];
            let (dfy, dfz) = (-c * vy, -c * vz);
            fy += dfy;
            fz += dfz;
            // (s e_x) x (0, dfy, dfz) = (0, -s dfz, s dfy)
            ny -= s * dfz;
            nz += s * dfy;
        }
        // Axial: skin friction (+ form drag on the end links) acting on the axis: no moment.
        let fx = -l.axial_drag * u.abs() * u;
        let nx = -(self.roll_quadratic * p.abs() + self.roll_linear) * l.length * p;
        Force(Vector6::new(fx, fy, fz, nx, ny, nz))
    }

    /// Base quantities shared by the algorithms: the base twist relative to the water
    /// (nu_r0 = [v - R^T c; omega]), the current c_b in the base frame and the down direction.
    #[inline]
    fn base_terms(
        &self,
        s: &State,
        current_ned: &Vector3<f64>,
    ) -> (Motion, Vector3<f64>, Vector3<f64>) {
        let rot = s.config.orientation.to_rotation_matrix();
        let c_b = rot.matrix().tr_mul(current_ned);
        let down = rot.matrix().tr_mul(&Vector3::z());
        let z = &s.zeta;
        let nu_r0 = Motion(Vector6::new(
            z[0] - c_b.x,
            z[1] - c_b.y,
            z[2] - c_b.z,
            z[3],
            z[4],
            z[5],
        ));
        (nu_r0, c_b, down)
    }

    /// External link wrenches from hydrostatics and damping.
    #[inline]
    fn fluid_and_gravity_wrenches(
        &self,
        x_up: &[JointTransform; N_JOINTS],
        nu_r: &[Motion; N_LINKS],
        down_base: Vector3<f64>,
    ) -> [Force; N_LINKS] {
        let down = self.down_directions(x_up, down_base);
        std::array::from_fn(|i| {
            self.hydrostatic_wrench(i, &down[i]) + self.damping_wrench(i, &nu_r[i])
        })
    }

    /// M(q): rigid body + added mass (CRBA, Featherstone Table 6.2 with a floating base).
    ///
    /// On a chain the composite inertia I^c is a running sum from the tip (no array of them),
    /// and the forces F_j = I^c_j S_j of all joints beyond link i are carried towards the base
    /// together, as the rows of one 8 x 6 matrix, so that each spatial component is a
    /// contiguous vector.
    pub fn mass_matrix(&self, q: &Joints) -> Mat14 {
        let x_up = self.x_up(q);
        let mut m = Mat14::zeros();
        let mut i_c = self.links[N_LINKS - 1].inertia;
        // Row jj: F of joint jj, in the frame reached so far (zero until joint jj is met).
        let mut f_rows = SMatrix::<f64, N_JOINTS, 6>::zeros();
        for i in (1..N_LINKS).rev() {
            let j = i - 1;
            // F = I^c_i S_i: S is a unit angular axis, so F is one column of I^c_i.
            let k = 3 + self.joints[j].axis.index();
            for r in 0..6 {
                f_rows[(j, r)] = i_c.0[(r, k)];
            }
            // Joint j's row and column of the joint block: S_j^T F_jj for jj >= j.
            for jj in j..N_JOINTS {
                let v = f_rows[(jj, k)];
                m[(6 + j, 6 + jj)] = v;
                m[(6 + jj, 6 + j)] = v;
            }
            x_up[j].inv_force_rows(&mut f_rows, j);
            i_c = x_up[j].inertia_to_parent_plus(&i_c, &self.links[j].inertia);
        }
        // The rows are now base-frame wrenches: the base-joint blocks.
        for jj in 0..N_JOINTS {
            for r in 0..6 {
                m[(r, 6 + jj)] = f_rows[(jj, r)];
                m[(6 + jj, r)] = f_rows[(jj, r)];
            }
        }
        m.fixed_view_mut::<6, 6>(0, 0).copy_from(&i_c.0);
        m
    }

    /// Inverse dynamics (RNEA): the generalized force tau = M(q) zeta_dot + C zeta + D zeta + g
    /// for the given acceleration, with the current `current_ned` (NED, constant).
    ///
    /// The recursion runs on velocities relative to the water: by Galilean invariance the rigid
    /// body terms are unchanged, and the added mass then acts on the relative acceleration,
    /// which for the base is `zeta_dot[0..6] + [omega x c_b; 0]` (c_b = R^T c, whose body-frame
    /// derivative is -omega x c_b). The link bias wrench is nu_r x* (M_i nu_r) =
    /// -ad(nu_r)^T (M_i nu_r), the Kirchhoff / C_RB + C_A term (README.md).
    pub fn inverse_dynamics(
        &self,
        s: &State,
        zeta_dot: &Vec14,
        current_ned: &Vector3<f64>,
    ) -> Vec14 {
        let x_up = self.x_up(&s.config.q);
        let (nu_r0, c_b, down) = self.base_terms(s, current_ned);
        let qd = &s.zeta.as_slice()[6..];
        let nu_r = self.link_twists(&x_up, nu_r0, qd);
        let f_ext = self.fluid_and_gravity_wrenches(&x_up, &nu_r, down);
        let omega = nu_r0.angular();
        let mut a = Motion::new(
            Vector3::new(zeta_dot[0], zeta_dot[1], zeta_dot[2]) + omega.cross(&c_b),
            Vector3::new(zeta_dot[3], zeta_dot[4], zeta_dot[5]),
        );
        let mut f = [Force::zero(); N_LINKS];
        for i in 0..N_LINKS {
            if i > 0 {
                let j = i - 1;
                let axis = self.joints[j].axis;
                a = x_up[j].motion(&a)
                    + joint_motion(axis, zeta_dot[6 + j])
                    + nu_r[i].cross_motion(&joint_motion(axis, qd[j]));
            }
            let inertia = &self.links[i].inertia;
            f[i] = inertia.mul_motion(&a) + nu_r[i].cross_force(&inertia.mul_motion(&nu_r[i]))
                - f_ext[i];
        }
        self.backward_pass(&x_up, f)
    }

    /// The inverse dynamics' backward pass: the generalized force of the link wrenches `f`
    /// (each link's net wrench, link frame), carried from the tip to the base.
    #[inline]
    fn backward_pass(&self, x_up: &[JointTransform; N_JOINTS], mut f: [Force; N_LINKS]) -> Vec14 {
        let mut tau = Vec14::zeros();
        for i in (1..N_LINKS).rev() {
            let j = i - 1;
            tau[6 + j] = f[i].0[3 + self.joints[j].axis.index()];
            let to_parent = x_up[j].inv_force(&f[i]);
            f[j] += to_parent;
        }
        tau.fixed_rows_mut::<6>(0).copy_from(&f[0].0);
        tau
    }

    /// The bias terms C(zeta) zeta + D(zeta) zeta + g(q, eta2) of eq. (1), so that
    /// M zeta_dot + bias = tau. Equal to [`Robot::inverse_dynamics`] with zero acceleration.
    pub fn bias(&self, s: &State, current_ned: &Vector3<f64>) -> Vec14 {
        self.inverse_dynamics(s, &Vec14::zeros(), current_ned)
    }

    /// T(q), (6 + 8) x 7: column k is J_k(q)^T [t_k; p_k x t_k] for a 1 N force of thruster k,
    /// which loads the base and every joint between the base and the thruster (erratum 2).
    pub fn thruster_matrix(&self, q: &Joints) -> Mat14x7 {
        self.thruster_matrix_at(&self.x_up(q))
    }

    /// The restoring force g(q, eta2) of eq. (1): gravity and buoyancy alone, [`Robot::bias`]
    /// at rest in still water (equal to the bit) without the damping terms' strip integrals,
    /// which are zero at rest.
    pub fn restoring_force(&self, c: &Config) -> Vec14 {
        self.restoring_force_at(&self.x_up(&c.q), c)
    }

    /// [`Robot::restoring_force`] and T(q) from one set of joint transforms: what a
    /// controller needs to find the thrusts that hold a configuration.
    pub fn restoring_and_thruster_matrix(&self, c: &Config) -> (Vec14, Mat14x7) {
        let x_up = self.x_up(&c.q);
        (
            self.restoring_force_at(&x_up, c),
            self.thruster_matrix_at(&x_up),
        )
    }

    fn restoring_force_at(&self, x_up: &[JointTransform; N_JOINTS], c: &Config) -> Vec14 {
        let down_base = c
            .orientation
            .to_rotation_matrix()
            .matrix()
            .tr_mul(&Vector3::z());
        let down = self.down_directions(x_up, down_base);
        // The inverse dynamics' link wrenches at rest: f_i = -f_ext,i.
        let f = std::array::from_fn(|i| Force(-self.hydrostatic_wrench(i, &down[i]).0));
        self.backward_pass(x_up, f)
    }

    fn thruster_matrix_at(&self, x_up: &[JointTransform; N_JOINTS]) -> Mat14x7 {
        let mut t = Mat14x7::zeros();
        for (k, th) in self.thrusters.iter().enumerate() {
            let mut f = th.unit_wrench;
            let mut link = th.link;
            while link > 0 {
                let j = link - 1;
                t[(6 + j, k)] = f.0[3 + self.joints[j].axis.index()];
                f = x_up[j].inv_force(&f);
                link = j;
            }
            t.fixed_view_mut::<6, 1>(0, k).copy_from(&f.0);
        }
        t
    }

    /// zeta_dot for the generalized force `tau` (articulated-body algorithm, no heap).
    /// Returns NaNs if the base articulated inertia is not positive definite.
    pub fn forward_dynamics(&self, s: &State, tau: &Vec14, current_ned: &Vector3<f64>) -> Vec14 {
        self.aba(s, tau, None, current_ned)
    }

    /// zeta_dot for applied thruster forces `thrust` (N) and joint torques `tau_q` (N m):
    /// the same as `forward_dynamics(s, T(q) thrust + [0; tau_q], c)`, with the thrusts applied
    /// as link wrenches inside the recursion (T(q) is never formed).
    pub fn forward_dynamics_thrusters(
        &self,
        s: &State,
        thrust: &Thrusts,
        tau_q: &Joints,
        current_ned: &Vector3<f64>,
    ) -> Vec14 {
        let mut tau = Vec14::zeros();
        tau.fixed_rows_mut::<8>(6).copy_from(tau_q);
        self.aba(s, &tau, Some(thrust), current_ned)
    }

    // The passes index several per-link arrays with Featherstone's i and j = i - 1.
    #[allow(clippy::needless_range_loop)]
    fn aba(
        &self,
        s: &State,
        tau: &Vec14,
        thrust: Option<&Thrusts>,
        current_ned: &Vector3<f64>,
    ) -> Vec14 {
        let x_up = self.x_up(&s.config.q);
        let (nu_r0, c_b, down) = self.base_terms(s, current_ned);
        let qd = &s.zeta.as_slice()[6..];
        let nu_r = self.link_twists(&x_up, nu_r0, qd);
        let mut f_ext = self.fluid_and_gravity_wrenches(&x_up, &nu_r, down);
        if let Some(thrust) = thrust {
            for (k, th) in self.thrusters.iter().enumerate() {
                f_ext[th.link] += th.unit_wrench * thrust[k];
            }
        }
        // Pass 1: velocity-product accelerations c and bias forces p of the isolated links.
        let mut c = [Motion::zero(); N_LINKS];
        let mut p = [Force::zero(); N_LINKS];
        for i in 0..N_LINKS {
            let inertia = &self.links[i].inertia;
            p[i] = nu_r[i].cross_force(&inertia.mul_motion(&nu_r[i])) - f_ext[i];
            if i > 0 {
                let j = i - 1;
                c[i] = nu_r[i].cross_motion(&joint_motion(self.joints[j].axis, qd[j]));
            }
        }
        // Pass 2: articulated inertias, tip to base. On a chain I_A and p_A of link i are
        // complete once its one child is folded in, so they are running values.
        let mut u_col = [Vector6::<f64>::zeros(); N_JOINTS];
        let mut d = [0.0; N_JOINTS];
        let mut u = [0.0; N_JOINTS];
        let mut i_a = self.links[N_LINKS - 1].inertia;
        let mut p_a = p[N_LINKS - 1];
        for i in (1..N_LINKS).rev() {
            let j = i - 1;
            let k = 3 + self.joints[j].axis.index();
            // U = I_A S is one column of I_A; d = S^T U; u = tau - S^T p_A.
            let col: Vector6<f64> = i_a.0.column(k).into_owned();
            d[j] = col[k];
            u[j] = tau[6 + j] - p_a.0[k];
            let mut ia = i_a.0;
            ia.ger(-1.0 / d[j], &col, &col, 1.0);
            let ia = SpatialInertia(ia);
            let pa = p_a + ia.mul_motion(&c[i]) + Force(col * (u[j] / d[j]));
            u_col[j] = col;
            i_a = x_up[j].inertia_to_parent_plus(&ia, &self.links[j].inertia);
            p_a = p[j] + x_up[j].inv_force(&pa);
        }
        // The free base: I_A a_0 + p_A = tau_base.
        let rhs = Vector6::new(tau[0], tau[1], tau[2], tau[3], tau[4], tau[5]) - p_a.0;
        let mut zeta_dot = Vec14::zeros();
        let Some(chol) = Cholesky::new(i_a.0) else {
            return Vec14::from_element(f64::NAN);
        };
        let mut a = Motion(chol.solve(&rhs));
        // a_0 is the acceleration relative to the water; the base's own is a_0 - [omega x c_b; 0].
        let corr = nu_r0.angular().cross(&c_b);
        for r in 0..3 {
            zeta_dot[r] = a.0[r] - corr[r];
            zeta_dot[3 + r] = a.0[3 + r];
        }
        // Pass 3: accelerations, base to tip.
        for i in 1..N_LINKS {
            let j = i - 1;
            let k = 3 + self.joints[j].axis.index();
            a = x_up[j].motion(&a) + c[i];
            let qdd = (u[j] - u_col[j].dot(&a.0)) / d[j];
            a.0[k] += qdd;
            zeta_dot[6 + j] = qdd;
        }
        zeta_dot
    }

    /// The frames of the nine links in NED (link frame -> NED).
    pub fn link_poses(&self, c: &Config) -> [Isometry3<f64>; N_LINKS] {
        let mut poses = [Isometry3::from_parts(Translation3::from(c.eta1), c.orientation); N_LINKS];
        for j in 0..N_JOINTS {
            let joint = &self.joints[j];
            let step = Isometry3::from_parts(
                Translation3::new(joint.placement, 0.0, 0.0),
                UnitQuaternion::from_axis_angle(&Unit::new_unchecked(joint.axis.unit()), c.q[j]),
            );
            poses[j + 1] = poses[j] * step;
        }
        poses
    }

    /// The end-effector frame in NED: the tip of link 9 (x = L9 in its frame), oriented as link 9.
    pub fn end_effector_pose(&self, c: &Config) -> Isometry3<f64> {
        let poses = self.link_poses(c);
        poses[N_LINKS - 1] * Translation3::new(self.links[N_LINKS - 1].length, 0.0, 0.0)
    }

    /// J_ee(q), 6 x 14: the end-effector twist [v; omega] in the end-effector frame is J_ee zeta.
    pub fn end_effector_jacobian(&self, q: &Joints) -> Mat6x14 {
        let x_up = self.x_up(q);
        let mut jac = Mat6x14::zeros();
        // link 9 -> end-effector: a translation along x.
        let mut to_ee = Transform::new(
            Matrix3::identity(),
            Vector3::new(self.links[N_LINKS - 1].length, 0.0, 0.0),
        );
        for j in (0..N_JOINTS).rev() {
            // Joint j moves link j+1 about its axis; to_ee is (j+1) -> ee.
            let col = to_ee.motion(&joint_motion(self.joints[j].axis, 1.0));
            jac.fixed_view_mut::<6, 1>(0, 6 + j).copy_from(&col.0);
            to_ee = x_up[j].to_transform().then(&to_ee);
        }
        jac.fixed_view_mut::<6, 6>(0, 0)
            .copy_from(&to_ee.motion_matrix());
        jac
    }

    /// Kinetic energy 1/2 sum nu_i^T (M_RB,i + A_i) nu_i (= 1/2 zeta^T M zeta) plus the potential
    /// of gravity and buoyancy, sum (-W_i z_CG,i + B_i z_CB,i) with z positive down (NED).
    ///
    /// With absolute velocities: in a current this is not conserved even without dissipation
    /// (the added mass exchanges momentum with the moving water); see [`Robot::energy_relative`].
    pub fn energy(&self, s: &State) -> f64 {
        let nu0 = Motion(s.zeta.fixed_rows::<6>(0).into_owned());
        self.kinetic_energy(&s.config.q, nu0, &s.zeta.as_slice()[6..])
            + self.potential_energy(&s.config)
    }

    /// The energy of the motion relative to the water: 1/2 sum nu_r,i^T (M_RB,i + A_i) nu_r,i
    /// (= 1/2 nu_r^T M nu_r, nu_r = zeta - [R^T c; 0]) plus the same potential as
    /// [`Robot::energy`]. With every dissipative coefficient 0, no input and a constant
    /// current it is constant: the motion is then the still-water motion carried along with
    /// the water, whose energy this is (the potential term is the still-water one as long as
    /// the vertical current does not move a robot of net buoyancy B - W != 0 through the
    /// field, i.e. for c_z = 0 or a neutrally buoyant robot, the default). Equals
    /// [`Robot::energy`] without current.
    pub fn energy_relative(&self, s: &State, current_ned: &Vector3<f64>) -> f64 {
        let (nu_r0, _, _) = self.base_terms(s, current_ned);
        self.kinetic_energy(&s.config.q, nu_r0, &s.zeta.as_slice()[6..])
            + self.potential_energy(&s.config)
    }

    /// 1/2 sum nu_i^T (M_RB,i + A_i) nu_i for the base twist `nu0` and joint rates `qd`.
    fn kinetic_energy(&self, q: &Joints, nu0: Motion, qd: &[f64]) -> f64 {
        let x_up = self.x_up(q);
        let nu = self.link_twists(&x_up, nu0, qd);
        (0..N_LINKS)
            .map(|i| 0.5 * nu[i].dot(&self.links[i].inertia.mul_motion(&nu[i])))
            .sum()
    }

    /// Potential energy of gravity and buoyancy (J) (zero when every centre is at z = 0).
    pub fn potential_energy(&self, c: &Config) -> f64 {
        let poses = self.link_poses(c);
        (0..N_LINKS)
            .map(|i| {
                let l = &self.links[i];
                let z_cg = (poses[i] * Point3::from(l.com)).z;
                let z_cb = (poses[i] * Point3::from(l.centre)).z;
                -l.weight * z_cg + l.buoyancy * z_cb
            })
            .sum()
    }

    /// Total momentum of the bodies and their added fluid mass, [linear; angular] in NED about
    /// the NED origin: sum over links of (M_RB,i + A_i) nu_i, moved to the NED frame.
    pub fn momentum(&self, s: &State) -> Vector6<f64> {
        let x_up = self.x_up(&s.config.q);
        let nu = self.link_twists(
            &x_up,
            Motion(s.zeta.fixed_rows::<6>(0).into_owned()),
            &s.zeta.as_slice()[6..],
        );
        let poses = self.link_poses(&s.config);
        let mut total = Vector6::zeros();
        for i in 0..N_LINKS {
            let h = self.links[i].inertia.mul_motion(&nu[i]);
            let rot = poses[i].rotation;
            let p = rot * h.linear();
            let l = rot * h.angular() + poses[i].translation.vector.cross(&p);
            total += Vector6::new(p.x, p.y, p.z, l.x, l.y, l.z);
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_restoring_force_and_thruster_matrix_are_bias_at_rest_and_t() {
        // restoring_force() and restoring_and_thruster_matrix(): the same arithmetic as
        // bias() at rest in still water (whose damping and inertia terms are exactly zero
        // there) and thruster_matrix(), equal to the bit,
        // in the bent start, a rolled straight body and a pitched, yawed, twisted one.
        let robot = Robot::new(&Params::default()).unwrap();
        let configs = [
            (
                Vector3::zeros(),
                [0.35, -0.25, 0.3, 0.25, -0.3, -0.2, 0.25, 0.2],
            ),
            (
                Vector3::new(0.13, 0.0, 0.0),
                [0.05, -0.04, 0.06, 0.03, -0.05, 0.04, 0.02, -0.03],
            ),
            (
                Vector3::new(-0.4, 0.7, 2.1),
                [1.1, -0.9, 0.2, -1.0, 0.6, 0.8, -1.1, 0.4],
            ),
        ];
        for (eta2, q) in configs {
            let c = Config {
                eta1: Vector3::new(1.0, -2.0, 3.0),
                orientation: crate::kinematics::quaternion_from_euler(&eta2),
                q: Joints::from_row_slice(&q),
            };
            let (g, t) = robot.restoring_and_thruster_matrix(&c);
            assert_eq!(
                g,
                robot.bias(&State::at_rest(c), &Vector3::zeros()),
                "{eta2:?}"
            );
            assert_eq!(g, robot.restoring_force(&c), "{eta2:?}");
            assert_eq!(t, robot.thruster_matrix(&c.q), "{eta2:?}");
        }
    }

    #[test]
    fn gauss_legendre_integrates_polynomials_exactly() {
        // n points integrate degree 2n - 1 exactly: check x^(2n-2) and x^(2n-1) on [-1, 1].
        for n in 1..=MAX_QUADRATURE_POINTS {
            let (x, w) = gauss_legendre(n);
            let sum_w: f64 = w[..n].iter().sum();
            assert!((sum_w - 2.0).abs() < 1e-14, "n = {n}");
            let deg = 2 * n - 2;
            let q: f64 = (0..n).map(|k| w[k] * x[k].powi(deg as i32)).sum();
            let exact = 2.0 / (deg as f64 + 1.0);
            assert!((q - exact).abs() < 1e-14, "n = {n}: {q} vs {exact}");
            let odd: f64 = (0..n).map(|k| w[k] * x[k].powi(deg as i32 + 1)).sum();
            assert!(odd.abs() < 1e-14);
        }
    }
}
