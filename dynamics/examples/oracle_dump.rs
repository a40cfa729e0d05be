//! Dumps the rigid-body model and M(q), bias(q, zeta) at random states as JSON, for the
//! Pinocchio oracle (README.md, "Tests" and "Oracle dump").
//!
//! ```text
//! cargo run --release -p aiauv-dynamics --example oracle_dump -- <n_states> <seed>
//! ```
//!
//! Model: `Params::rigid_body_only()`: nine rigid links under gravity, no buoyancy, no added
//! mass, no hydrodynamics. Frames and conventions of the numbers:
//! - World frame: NED, z down. Gravity is +9.81 m/s^2 along world +z, i.e. in Pinocchio
//!   `model.gravity.linear = [0, 0, +9.81]` (Pinocchio's default is -9.81: z up).
//! - `link_com[i]`, `link_inertia_com[i]`: centre of mass and rotational inertia about it, in
//!   link i's frame (link 1's frame is at the link's centre; links 2..9 at their tail joint).
//! - `joint_placement[i]`: origin of the frame of link i+1 (= joint i+1 of the paper) in the
//!   frame of link i, with identity rotation at q = 0; `joint_axis[i]` its axis ("z" or "y").
//!   In Pinocchio: a JointModelFreeFlyer for link 1, then JointModelRZ / JointModelRY with
//!   placement SE3(identity, joint_placement[i]), each carrying the inertia of the next link.
//! - `q_pin` = [x, y, z, qx, qy, qz, qw, q1..q8]: base position in NED, the unit quaternion of
//!   the base-to-NED rotation (Pinocchio's (x, y, z, w) order), joint angles.
//! - `v_pin` = zeta = [v (base frame), omega (base frame), q_dot]: Pinocchio's free-flyer
//!   velocity is likewise [v_local; omega_local].
//! - `M` (14 x 14, rows) and `bias` (14) are in the same generalized coordinates: `bias` is
//!   C(q, zeta) zeta + g(q), Pinocchio's `nle(model, data, q_pin, v_pin)`.

use std::fmt::Write as _;

use aiauv_dynamics::{Config, Joints, N_DOF, Params, Robot, State, Vec14};
use nalgebra::Vector3;

// The seeded generator of the integration tests (SplitMix64), one copy for both.
#[path = "../tests/common/mod.rs"]
mod common;

fn vec_json(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
    format!("[{}]", items.join(", "))
}

fn usage() -> ! {
    eprintln!("usage: oracle_dump <n_states> <seed>");
    std::process::exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 2 {
        usage();
    }
    let (Ok(n_states), Ok(seed)) = (args[0].parse::<usize>(), args[1].parse::<u64>()) else {
        usage();
    };
    let params = Params::rigid_body_only();
    let robot = match Robot::new(&params) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1)
        }
    };

    let mut out = String::new();
    let links = robot.links();
    let masses: Vec<f64> = links.iter().map(|l| l.mass).collect();
    let coms: Vec<String> = links.iter().map(|l| vec_json(l.com.as_slice())).collect();
    let inertias: Vec<String> = links
        .iter()
        .map(|l| {
            let rows: Vec<String> = (0..3)
                .map(|r| {
                    vec_json(&[
                        l.inertia_com[(r, 0)],
                        l.inertia_com[(r, 1)],
                        l.inertia_com[(r, 2)],
                    ])
                })
                .collect();
            format!("[{}]", rows.join(", "))
        })
        .collect();
    let placements: Vec<String> = robot
        .joints()
        .iter()
        .map(|j| vec_json(&[j.placement, 0.0, 0.0]))
        .collect();
    let axes: Vec<String> = robot
        .joints()
        .iter()
        .map(|j| match j.axis {
            aiauv_dynamics::spatial::Axis::Y => "\"y\"".to_string(),
            aiauv_dynamics::spatial::Axis::Z => "\"z\"".to_string(),
        })
        .collect();
    let _ = write!(
        out,
        "{{\"params\": {{\"link_length\": {}, \"link_mass\": {}, \"link_com\": [{}], \"link_inertia_com\": [{}], \
         \"joint_placement\": [{}], \"joint_axis\": [{}], \"gravity\": {:?}, \"gravity_vector_world\": [0.0, 0.0, {:?}], \
         \"frames\": \"world NED (z down, gravity +z); link_com, link_inertia_com in each link's frame; joint_placement = joint i in link i's frame; q_pin quaternion (x, y, z, w) base to world; v_pin = [v_body, omega_body, dq]\"}}, \"states\": [",
        vec_json(&params.link_length),
        vec_json(&masses),
        coms.join(", "),
        inertias.join(", "),
        placements.join(", "),
        axes.join(", "),
        params.gravity,
        params.gravity,
    );

    let mut rng = common::Rng::new(seed);
    for n in 0..n_states {
        let eta1 = Vector3::new(rng.sym(5.0), rng.sym(5.0), rng.sym(5.0));
        let orientation = rng.orientation();
        let q = Joints::from_fn(|_, _| rng.sym(1.2));
        let zeta = Vec14::from_fn(|_, _| rng.sym(1.0));
        let s = State {
            config: Config {
                eta1,
                orientation,
                q,
            },
            zeta,
        };
        let m = robot.mass_matrix(&q);
        let bias = robot.bias(&s, &Vector3::zeros());
        let quat = orientation.quaternion();
        let mut q_pin = vec![eta1.x, eta1.y, eta1.z, quat.i, quat.j, quat.k, quat.w];
        q_pin.extend_from_slice(q.as_slice());
        let rows: Vec<String> = (0..N_DOF)
            .map(|r| vec_json(&(0..N_DOF).map(|c| m[(r, c)]).collect::<Vec<_>>()))
            .collect();
        let _ = write!(
            out,
            "{}{{\"q_pin\": {}, \"v_pin\": {}, \"M\": [{}], \"bias\": {}}}",
            if n == 0 { "" } else { ", " },
            vec_json(&q_pin),
            vec_json(zeta.as_slice()),
            rows.join(", "),
            vec_json(bias.as_slice()),
        );
    }
    out.push_str("]}");
    println!("{out}");
}
