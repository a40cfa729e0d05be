//! The synthetic motion of the animation's and the viewer's tests: a
//! moving, bent, rolled robot.

/// xi at time t.
pub fn xi(t: f64) -> [f64; 14] {
    let mut x = [0.0; 14];
    x[0] = 0.3 * t;
    x[1] = -0.2 * t;
    x[2] = 0.1 * (t * 2.0).sin();
    x[3] = 0.2 * t;
    x[4] = -0.1;
    x[5] = 0.4 + 0.3 * t;
    for j in 0..8 {
        x[6 + j] = 0.35 * ((j as f64) + 2.0 * t).sin();
    }
    x
}
