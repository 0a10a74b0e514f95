#![allow(dead_code)]
//! Shared test helpers.

use nalgebra::Vector3;
use prr::*;

/// Deterministic pseudo-random numbers (xorshift64*), uniform in [0, 1).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.max(1))
    }
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

/// Random pose in or near the paper's triangle: a random convex combination of the three
/// waypoints plus up to +-5 mm and +-2 deg.
pub fn random_pose(rng: &mut Rng) -> Vector3<f64> {
    let w = prr::trajectory::default_waypoints();
    let (a, b) = (rng.next(), rng.next());
    let (a, b) = if a + b > 1.0 {
        (1.0 - a, 1.0 - b)
    } else {
        (a, b)
    };
    let x = w[0] + a * (w[1] - w[0]) + b * (w[2] - w[0]);
    x + Vector3::new(
        rng.range(-5e-3, 5e-3),
        rng.range(-5e-3, 5e-3),
        rng.range(-2.0, 2.0).to_radians(),
    )
}

/// Random pose velocity (|p'| ~ 0.5 m/s, |phi'| ~ 3 rad/s).
pub fn random_velocity(rng: &mut Rng) -> Vector3<f64> {
    Vector3::new(
        rng.range(-0.5, 0.5),
        rng.range(-0.5, 0.5),
        rng.range(-3.0, 3.0),
    )
}

pub fn kin() -> Kinematics {
    Kinematics::new(Geometry::default(), SingularityLimits::default())
}

/// Max |a - b| over entries.
pub fn max_abs_diff(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a - b).amax()
}

/// Joint PD gains for the test controller: ~30 Hz bandwidth on ~3 kg axes.
pub const KP: f64 = 1.0e5;
pub const KD: f64 = 1.1e3;

/// Result of a closed-loop run along the default triangle.
pub struct Run {
    /// Pose at the end of every communication step.
    pub poses: Vec<Vector3<f64>>,
    /// True joint positions at the end of every communication step.
    pub q: Vec<Vector3<f64>>,
    /// Joint tracking error q_ref - q (true) at the end of every communication step.
    pub err: Vec<Vector3<f64>>,
    /// Times at the end of every step.
    pub t: Vec<f64>,
}

/// Closed loop on the triangle: inverse-dynamics feedforward (incl. friction) + joint PD on
/// the measured q, v, force held over each communication step `h` (ZOH), for `t_end` s.
pub fn run_triangle(params: PlantParams, h: f64, t_end: f64) -> Run {
    let tr = Trajectory::new(TrajectoryParams {
        geometry: params.geometry,
        ..Default::default()
    })
    .unwrap();
    let mut plant = Plant::new(params).unwrap();
    let n = (t_end / h).round() as usize;
    let mut run = Run {
        poses: vec![],
        q: vec![],
        err: vec![],
        t: vec![],
    };
    for k in 0..n {
        let t = k as f64 * h;
        let s = tr.sample(t).unwrap();
        let ks = plant.kinematics().checked_state(&s.x_ref).unwrap();
        let ff = required_force(&params, &ks, &s.xd, &s.xdd).unwrap();
        let tau = ff + KP * (s.q_ref - plant.q_measured()) + KD * (s.v_ref - plant.v_measured());
        plant.step(t, h, [tau.x, tau.y, tau.z]).unwrap();
        let s1 = tr.sample(t + h).unwrap();
        run.poses.push(plant.pose());
        run.q.push(plant.q_true());
        run.err.push(s1.q_ref - plant.q_true());
        run.t.push(t + h);
    }
    run
}

/// Max over time of the position (x, y) difference, m.
pub fn max_position_diff(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p.xy() - q.xy()).norm())
        .fold(0.0, f64::max)
}

/// Exact sensing (no quantization, true velocity): makes runs smooth in the parameters.
pub fn exact_sensing(mut p: PlantParams) -> PlantParams {
    p.sensing = Sensing {
        enc_res: 0.0,
        velocity: VelocityMode::True,
    };
    p
}

pub fn no_friction(mut p: PlantParams) -> PlantParams {
    p.friction.fc = [0.0; 3];
    p.friction.b = [0.0; 3];
    p
}
