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
    let (a, b) = if a + b > 1.0 { (1.0 - a, 1.0 - b) } else { (a, b) };
    let x = w[0] + a * (w[1] - w[0]) + b * (w[2] - w[0]);
    x + Vector3::new(rng.range(-5e-3, 5e-3), rng.range(-5e-3, 5e-3), rng.range(-2.0, 2.0).to_radians())
}

/// Random pose velocity (|p'| ~ 0.5 m/s, |phi'| ~ 3 rad/s).
pub fn random_velocity(rng: &mut Rng) -> Vector3<f64> {
    Vector3::new(rng.range(-0.5, 0.5), rng.range(-0.5, 0.5), rng.range(-3.0, 3.0))
}

pub fn kin() -> Kinematics {
    Kinematics::new(Geometry::default(), SingularityLimits::default())
}

/// Max |a - b| over entries.
pub fn max_abs_diff(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a - b).amax()
}
