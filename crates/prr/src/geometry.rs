//! Geometry of the P-R-R manipulator and its default (proposed) design.
//!
//! The paper (Sun et al., IJRR 2006, section 4) does not publish the rig's dimensions; the
//! default design is the proposal of `shared/notes/prr-physics.md`, checked numerically along
//! the paper's triangle (see `DEFAULTS.md` and the tests in `tests/geometry_defaults.rs`).
//!
//! Frames: base frame at the base centre, platform frame at the platform mass centre.
//! `u_i = (cos alpha_i, sin alpha_i)` is the unit direction of guide i, `n_i = E u_i` its
//! inward normal (`E` = rotation by +90 deg).

use nalgebra::{Matrix2, Vector2};

use crate::error::ParamError;

/// Rotation by +90 deg, `E = [[0, -1], [1, 0]]`.
pub const E: Matrix2<f64> = Matrix2::new(0.0, -1.0, 1.0, 0.0);

/// Planar rotation matrix `R(phi)`.
#[inline]
pub fn rot(phi: f64) -> Matrix2<f64> {
    let (s, c) = phi.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// `E v = (-v_y, v_x)`.
#[inline]
pub fn perp(v: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-v.y, v.x)
}

/// Planar cross product `a x b = a_x b_y - a_y b_x`.
#[inline]
pub fn cross2(a: &Vector2<f64>, b: &Vector2<f64>) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Geometry from primitive parameters (per leg i = 0..3 in code, 1..3 in FMU names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geometry {
    /// `A_i` (m, base frame): the point on guide i where `q_i = 0`.
    pub a: [Vector2<f64>; 3],
    /// `alpha_i` (rad): direction angle of guide i from the base X axis.
    pub alpha: [f64; 3],
    /// `c_i` (m, platform frame): platform vertex i (revolute joint to link i).
    pub c: [Vector2<f64>; 3],
    /// `l_i` (m): link length (joint to joint).
    pub l: [f64; 3],
}

impl Geometry {
    /// Unit direction of guide i.
    #[inline]
    pub fn u(&self, i: usize) -> Vector2<f64> {
        let (s, c) = self.alpha[i].sin_cos();
        Vector2::new(c, s)
    }

    /// Inward normal of guide i, `n_i = E u_i`.
    #[inline]
    pub fn n(&self, i: usize) -> Vector2<f64> {
        perp(&self.u(i))
    }

    /// Characteristic platform length `r_p` = mean `|c_i|`, used to homogenise the Jacobian
    /// (0.06 m for the default design).
    pub fn platform_radius(&self) -> f64 {
        (self.c[0].norm() + self.c[1].norm() + self.c[2].norm()) / 3.0
    }

    /// Check that every value is finite and the link lengths and platform size are positive.
    pub fn validate(&self) -> Result<(), ParamError> {
        const A_NAMES: [[&str; 2]; 3] =
            [["A_1_x", "A_1_y"], ["A_2_x", "A_2_y"], ["A_3_x", "A_3_y"]];
        const C_NAMES: [[&str; 2]; 3] =
            [["c_1_x", "c_1_y"], ["c_2_x", "c_2_y"], ["c_3_x", "c_3_y"]];
        const ALPHA: [&str; 3] = ["alpha_1", "alpha_2", "alpha_3"];
        const L: [&str; 3] = ["l_1", "l_2", "l_3"];
        let finite = |name, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(ParamError::Invalid {
                    name,
                    value: v,
                    reason: "must be finite",
                })
            }
        };
        for i in 0..3 {
            finite(A_NAMES[i][0], self.a[i].x)?;
            finite(A_NAMES[i][1], self.a[i].y)?;
            finite(C_NAMES[i][0], self.c[i].x)?;
            finite(C_NAMES[i][1], self.c[i].y)?;
            finite(ALPHA[i], self.alpha[i])?;
            if !(self.l[i] > 0.0 && self.l[i].is_finite()) {
                return Err(ParamError::Invalid {
                    name: L[i],
                    value: self.l[i],
                    reason: "must be > 0",
                });
            }
        }
        if !(self.platform_radius() > 0.0) {
            return Err(ParamError::Invalid {
                name: "c_1_x",
                value: self.c[0].x,
                reason: "platform vertices must not all be at the platform centre",
            });
        }
        Ok(())
    }
}

impl Default for Geometry {
    /// The default design, [`SymmetricDesign::default`].
    fn default() -> Self {
        SymmetricDesign::default().geometry()
    }
}

/// Guide direction angles, 60 / 180 / 300 deg (notes, "Geometry (P)"): three guides
/// 120 deg apart, as in the paper's Fig. 1.
pub const DEFAULT_ALPHA_DEG: [f64; 3] = [60.0, 180.0, 300.0];
/// Distance of each guide line from the base centre, 0.25 m (notes, proposal).
pub const DEFAULT_GUIDE_DISTANCE: f64 = 0.25;
/// Link length, 0.30 m for all three links (notes, proposal).
pub const DEFAULT_LINK_LENGTH: f64 = 0.30;
/// Platform circumradius `r_p`, 0.06 m (notes, proposal).
pub const DEFAULT_PLATFORM_RADIUS: f64 = 0.06;
/// Home attitude 44.3 deg: the paper's first and second waypoints have phi = 44.3 deg, so
/// at home each vertex points straight at its guide with that attitude (notes).
pub const DEFAULT_HOME_PHI_DEG: f64 = 44.3;
/// Stroke offsets `delta_i` (m): `A_i` is moved back along `-u_i` by `delta_i` from the
/// point where `q_i = 0` at home, so `q_i = q_i^home + delta_i`.
///
/// With zero offsets the joints span 5.3..79.9, -87.8..-9.0 and 3.9..79.3 mm on the paper's
/// triangle (joint 2 negative, joints 1 and 3 within 4-5 mm of zero, where the paper's
/// coupling `s_i = 1/q_i^d` blows up). The offsets 15 / 108 / 17 mm (20 mm minus the smallest
/// `q_i`, rounded up to 1 mm) make every `q_i^d` positive with minima 20.34 / 20.21 /
/// 20.93 mm (>= 10 mm required). Computed by `examples/defaults_report.rs`, asserted in
/// `tests/geometry_defaults.rs`.
pub const DEFAULT_STROKE_OFFSET: [f64; 3] = [0.015, 0.108, 0.017];

/// A symmetric design described by the few numbers of the notes; [`SymmetricDesign::geometry`]
/// turns it into primitive [`Geometry`] parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SymmetricDesign {
    /// Guide direction angles (rad).
    pub alpha: [f64; 3],
    /// Distance `h` of the guide lines from the base centre (m).
    pub guide_distance: f64,
    /// Link length `l` (m), equal for the three links.
    pub link_length: f64,
    /// Platform circumradius `r_p` (m).
    pub platform_radius: f64,
    /// Home attitude `phi_h` (rad); home position is the base centre.
    pub home_phi: f64,
    /// Stroke offsets `delta_i` (m), see [`DEFAULT_STROKE_OFFSET`].
    pub stroke_offset: [f64; 3],
}

impl Default for SymmetricDesign {
    fn default() -> Self {
        Self {
            alpha: DEFAULT_ALPHA_DEG.map(f64::to_radians),
            guide_distance: DEFAULT_GUIDE_DISTANCE,
            link_length: DEFAULT_LINK_LENGTH,
            platform_radius: DEFAULT_PLATFORM_RADIUS,
            home_phi: DEFAULT_HOME_PHI_DEG.to_radians(),
            stroke_offset: DEFAULT_STROKE_OFFSET,
        }
    }
}

impl SymmetricDesign {
    /// Primitive geometry:
    /// - guide line i: points `-h n_i + s u_i`;
    /// - at home `X_h = (0, 0, phi_h)` vertex i is `C_i = -r_p n_i` (pointing at guide i), so
    ///   `c_i = R(phi_h)^T C_i`;
    /// - the slider position for `q_i = 0` at home on branch sigma = +1 is
    ///   `-h n_i - sqrt(l^2 - (h - r_p)^2) u_i`; `A_i` is that point moved by `-delta_i u_i`.
    pub fn geometry(&self) -> Geometry {
        let rt = rot(self.home_phi).transpose();
        let h = self.guide_distance;
        let l = self.link_length;
        let r = self.platform_radius;
        let along = (l * l - (h - r) * (h - r)).max(0.0).sqrt();
        let mut g = Geometry {
            a: [Vector2::zeros(); 3],
            alpha: self.alpha,
            c: [Vector2::zeros(); 3],
            l: [l; 3],
        };
        for i in 0..3 {
            let u = g.u(i);
            let n = g.n(i);
            g.c[i] = rt * (-r * n);
            g.a[i] = -h * n - (along + self.stroke_offset[i]) * u;
        }
        g
    }
}
