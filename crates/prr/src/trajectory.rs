//! The paper's closed triangular trajectory (section 4, Fig. 3).
//!
//! Waypoints `W_1 -> W_2 -> W_3 -> W_1`; each segment is a straight line with a trapezoidal
//! speed profile along it (triangular if the segment is too short to reach `v_max`),
//! starting and ending at rest (the corners are sharp); `phi` follows the same normalised
//! profile. Joint references use the analytic IK, `J` and `J'X'` (no finite differences):
//! `q_d = IK(X_d)`, `q_d' = J X_d'`, `q_d'' = J X_d'' + J'X_d'`.
//! Before t = 0 and after the end the first waypoint is held at rest.

use nalgebra::Vector3;

use crate::error::{ParamError, TrajectoryError};
use crate::geometry::{DEFAULT_HOME_PHI_DEG, Geometry};
use crate::kinematics::{Kinematics, SingularityLimits};
use crate::params::ranges::*;
use crate::params::{ParamSpec, ParamValue};

/// Default waypoints `(x, y, phi)` (m, m, rad): (5 mm, 5 mm, 44.3 deg),
/// (45 mm, 70 mm, 44.3 deg), (60 mm, 30 mm, 42.3 deg) — paper section 4.
pub fn default_waypoints() -> [Vector3<f64>; 3] {
    let phi = DEFAULT_HOME_PHI_DEG.to_radians();
    [
        Vector3::new(0.005, 0.005, phi),
        Vector3::new(0.045, 0.070, phi),
        Vector3::new(0.060, 0.030, 42.3_f64.to_radians()),
    ]
}

/// Maximum path speed, 0.3 m/s (paper section 4).
pub const DEFAULT_V_MAX: f64 = 0.3;
/// Maximum path acceleration, 100 m/s^2 (paper section 4).
pub const DEFAULT_A_MAX: f64 = 100.0;

/// Trajectory parameters (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectoryParams {
    /// The same geometry as the plant (same names, same defaults).
    pub geometry: Geometry,
    /// Waypoints `W_k = (x, y, phi)`.
    pub waypoints: [Vector3<f64>; 3],
    /// Maximum path speed (m/s) of the platform centre.
    pub v_max: f64,
    /// Maximum path acceleration (m/s^2).
    pub a_max: f64,
    /// Singularity thresholds for the reference poses.
    pub limits: SingularityLimits,
}

impl Default for TrajectoryParams {
    fn default() -> Self {
        Self {
            geometry: Geometry::default(),
            waypoints: default_waypoints(),
            v_max: DEFAULT_V_MAX,
            a_max: DEFAULT_A_MAX,
            limits: SingularityLimits::default(),
        }
    }
}

with_geometry_params! {
    param_table! {
        /// Trajectory FMU parameters, in value-slice order (geometry first, same as the plant).
        enum TrajectoryParam for TrajectoryParams;
    }
    {
        Wp1X => "wp_1_x", "m", POSITION, "Waypoint 1 (start and end) x", |p| p.waypoints[0].x;
        Wp1Y => "wp_1_y", "m", POSITION, "Waypoint 1 (start and end) y", |p| p.waypoints[0].y;
        Wp1Phi => "wp_1_phi", "rad", ANGLE, "Waypoint 1 (start and end) attitude", |p| p.waypoints[0].z;
        Wp2X => "wp_2_x", "m", POSITION, "Waypoint 2 x", |p| p.waypoints[1].x;
        Wp2Y => "wp_2_y", "m", POSITION, "Waypoint 2 y", |p| p.waypoints[1].y;
        Wp2Phi => "wp_2_phi", "rad", ANGLE, "Waypoint 2 attitude", |p| p.waypoints[1].z;
        Wp3X => "wp_3_x", "m", POSITION, "Waypoint 3 x", |p| p.waypoints[2].x;
        Wp3Y => "wp_3_y", "m", POSITION, "Waypoint 3 y", |p| p.waypoints[2].y;
        Wp3Phi => "wp_3_phi", "rad", ANGLE, "Waypoint 3 attitude", |p| p.waypoints[2].z;
        VMax => "v_max", "m/s", PATH_SPEED, "Maximum path speed", |p| p.v_max;
        AMax => "a_max", "m/s2", PATH_ACCELERATION, "Maximum path acceleration", |p| p.a_max;
    }
}

impl TrajectoryParams {
    /// Every parameter within its range ([`TrajectoryParam::range`]) and the geometry valid.
    pub fn validate(&self) -> Result<(), ParamError> {
        for &id in TrajectoryParam::ALL {
            crate::params::check_range(id.name(), id.unit(), self.get(id), id.range())?;
        }
        self.geometry.validate()
    }
}

/// One reference sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectorySample {
    /// Time (s).
    pub t: f64,
    /// Reference pose `X_d = (x, y, phi)`.
    pub x_ref: Vector3<f64>,
    /// `X_d'`.
    pub xd: Vector3<f64>,
    /// `X_d''`.
    pub xdd: Vector3<f64>,
    /// `q_d = IK(X_d)` (m).
    pub q_ref: Vector3<f64>,
    /// `q_d' = J X_d'` (m/s).
    pub v_ref: Vector3<f64>,
    /// `q_d'' = J X_d'' + J'X_d'` (m/s^2).
    pub a_ref: Vector3<f64>,
    /// Segment index 0..3, or 3 after the end.
    pub segment: usize,
}

/// A rest-to-rest trapezoidal (or triangular) profile of length `length`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedProfile {
    /// Path length (m).
    pub length: f64,
    /// Acceleration used (m/s^2).
    pub accel: f64,
    /// Peak speed reached, `min(v_max, sqrt(L a_max))` (m/s).
    pub v_peak: f64,
    /// Acceleration phase duration `v_peak / a` (s).
    pub t_acc: f64,
    /// Total duration `2 t_acc + (L - v_peak t_acc) / v_peak` (s).
    pub duration: f64,
}

impl SpeedProfile {
    /// Trapezoid if `L >= v_max^2 / a_max`, else triangle with `v_peak = sqrt(L a_max)`.
    pub fn new(length: f64, v_max: f64, a_max: f64) -> Self {
        if length <= 0.0 {
            return Self {
                length: 0.0,
                accel: a_max,
                v_peak: 0.0,
                t_acc: 0.0,
                duration: 0.0,
            };
        }
        let v_peak = v_max.min((length * a_max).sqrt());
        let t_acc = v_peak / a_max;
        let t_cruise = ((length - v_peak * t_acc) / v_peak).max(0.0);
        Self {
            length,
            accel: a_max,
            v_peak,
            t_acc,
            duration: 2.0 * t_acc + t_cruise,
        }
    }

    /// `(s, s', s'')` at time `tau` since the segment start (clamped to `[0, duration]`).
    pub fn eval(&self, tau: f64) -> (f64, f64, f64) {
        let (a, vp, ta, tt) = (self.accel, self.v_peak, self.t_acc, self.duration);
        if self.length <= 0.0 || tau <= 0.0 {
            (0.0, 0.0, 0.0)
        } else if tau >= tt {
            (self.length, 0.0, 0.0)
        } else if tau < ta {
            (0.5 * a * tau * tau, a * tau, a)
        } else if tau <= tt - ta {
            (0.5 * vp * ta + vp * (tau - ta), vp, 0.0)
        } else {
            let r = tt - tau;
            (self.length - 0.5 * a * r * r, a * r, -a)
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    from: Vector3<f64>,
    delta: Vector3<f64>,
    t0: f64,
    profile: SpeedProfile,
}

/// The triangular trajectory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trajectory {
    params: TrajectoryParams,
    kin: Kinematics,
    segments: [Segment; 3],
    duration: f64,
}

/// Points per segment at which [`Trajectory::new`] checks the reference poses.
const CHECK_POINTS: usize = 400;

impl Trajectory {
    /// Builds the trajectory and checks every reference pose (at `CHECK_POINTS` per segment
    /// plus the vertices) for reach and singularity.
    pub fn new(params: TrajectoryParams) -> Result<Self, TrajectoryError> {
        params.validate()?;
        let kin = Kinematics::new(params.geometry, params.limits);
        let mut segments = [Segment {
            from: Vector3::zeros(),
            delta: Vector3::zeros(),
            t0: 0.0,
            profile: SpeedProfile::new(0.0, 1.0, 1.0),
        }; 3];
        let mut t0 = 0.0;
        for (k, seg) in segments.iter_mut().enumerate() {
            let from = params.waypoints[k];
            let delta = params.waypoints[(k + 1) % 3] - from;
            let mut length = delta.xy().norm();
            if length < 1e-12 {
                // Pure rotation: use the platform-vertex arc r_p |dphi| as the path length.
                length = kin.r_p * delta.z.abs();
            }
            let profile = SpeedProfile::new(length, params.v_max, params.a_max);
            *seg = Segment {
                from,
                delta,
                t0,
                profile,
            };
            t0 += profile.duration;
        }
        let traj = Self {
            params,
            kin,
            segments,
            duration: t0,
        };
        for seg in &traj.segments {
            for j in 0..=CHECK_POINTS {
                let t = seg.t0 + seg.profile.duration * j as f64 / CHECK_POINTS as f64;
                traj.sample(t)?;
            }
        }
        Ok(traj)
    }

    /// The parameters.
    pub fn params(&self) -> &TrajectoryParams {
        &self.params
    }

    /// Total duration (s).
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// Times at which the waypoints 1, 2, 3, 1 are reached.
    pub fn vertex_times(&self) -> [f64; 4] {
        [
            self.segments[0].t0,
            self.segments[1].t0,
            self.segments[2].t0,
            self.duration,
        ]
    }

    /// Speed profile of segment `k` (0..3).
    pub fn profile(&self, k: usize) -> SpeedProfile {
        self.segments[k].profile
    }

    /// Reference pose and its derivatives `(X_d, X_d', X_d'', segment)` at `t`.
    pub fn pose(&self, t: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, usize) {
        if !(t > 0.0) {
            return (
                self.params.waypoints[0],
                Vector3::zeros(),
                Vector3::zeros(),
                0,
            );
        }
        for (k, seg) in self.segments.iter().enumerate() {
            if t < seg.t0 + seg.profile.duration {
                let (s, sd, sdd) = seg.profile.eval(t - seg.t0);
                let inv = if seg.profile.length > 0.0 {
                    1.0 / seg.profile.length
                } else {
                    0.0
                };
                return (
                    seg.from + (s * inv) * seg.delta,
                    (sd * inv) * seg.delta,
                    (sdd * inv) * seg.delta,
                    k,
                );
            }
        }
        (
            self.params.waypoints[0],
            Vector3::zeros(),
            Vector3::zeros(),
            3,
        )
    }

    /// Reference sample at `t` (pose, its derivatives and the joint references).
    pub fn sample(&self, t: f64) -> Result<TrajectorySample, TrajectoryError> {
        let (x, xd, xdd, segment) = self.pose(t);
        let ks = self
            .kin
            .checked_state(&x)
            .map_err(|source| TrajectoryError::Kinematics { t, source })?;
        let j = ks.jacobian();
        let v_ref = j * xd;
        let a_ref = j * xdd + ks.jdot_xdot_with(&xd, &v_ref);
        Ok(TrajectorySample {
            t,
            x_ref: x,
            xd,
            xdd,
            q_ref: ks.q,
            v_ref,
            a_ref,
            segment,
        })
    }
}
