//! HexapodPlant as Model Exchange: the importer integrates the pose and the twist with its
//! own solver; the right-hand side is `hexapod`'s [`Plant::acceleration`], the function every
//! RK4 stage of the Co-Simulation side calls (no second copy of the physics).
//!
//! - Continuous states (13): the position `p`, the orientation quaternion `(w, x, y, z)` (not
//!   constrained to unit length by the importer: the pose uses it normalised, the rate
//!   `q' = 1/2 [0; omega] q` is the core's) and the twist `t = [v; omega]`; derivatives
//!   `v`, `q'` and `t' = M^-1 (...)` of the saturated forces and the load.
//! - Time events: the load pulse's start and end (the discrete state `load_on`).
//! - No event indicators: the measured lengths are the encoder reading of the true ones as
//!   an output function (the same value at each communication point as a co-simulation
//!   master reads it), and the measured velocities are the true leg velocities (the CS side
//!   differences the encoder over each communication step when `vel_mode` = 1).
//! - A pose the kinematics rejects (stroke, tilt, yaw in the derivatives; also the condition
//!   number at each completed integrator step) is Error naming the cause: the importer
//!   stops; no derivative is ever NaN.

use fmu_core::engine::time_tolerance;
use fmu_core::{EventUpdate, ModelError, Restored, Store};
use hexapod::Plant;
use nalgebra::{Vector3, Vector6};

use crate::me_state::MeState;
pub use crate::me_state::STATES;
use crate::model::{HexapodPlant, build, vr, write_pose};

/// An error of the plant's physics at `pose`: the importer must stop.
fn physics_error(e: impl std::fmt::Display) -> ModelError {
    ModelError::error(format!(
        "HexapodPlant: {e}; the simulation cannot go on from this state"
    ))
}

impl HexapodPlant {
    fn plant(&self) -> Result<&Plant, ModelError> {
        (self.plant.as_ref()).ok_or_else(|| ModelError::error("HexapodPlant: not initialized"))
    }

    /// At rest in the plant's present pose at `ctx.time` (the plant just built).
    pub(crate) fn me_start(&mut self, ctx: &fmu_core::Context) {
        let Some(p) = &self.plant else { return };
        let s = p.state();
        let q = s.pose.r.quaternion();
        let mut x = [0.0; STATES];
        x[..3].copy_from_slice(s.pose.p.as_slice());
        x[3..7].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        x[7..].copy_from_slice(s.twist.as_slice());
        let t = ctx.time;
        self.me = MeState {
            active: ctx.model_exchange,
            x,
            load_on: p.params().load.active(t + time_tolerance(t)),
        };
    }

    /// The load wrench while the pulse is on.
    fn me_load(&self, p: &Plant) -> Vector6<f64> {
        let l = &p.params().load;
        match self.me.load_on {
            true => Vector6::new(
                l.force.x, l.force.y, l.force.z, l.torque.x, l.torque.y, l.torque.z,
            ),
            false => Vector6::zeros(),
        }
    }

    /// The twist rate at the current states and inputs.
    fn me_acceleration(&self, values: &Store) -> Result<Vector6<f64>, ModelError> {
        let p = self.plant()?;
        let pose = self.me.pose()?;
        let f = p.saturate(&values.reals_at(vr::TAU));
        (p.acceleration(&pose, &self.me.twist(), &f, &self.me_load(p))).map_err(physics_error)
    }

    pub(crate) fn me_derivatives(&self, values: &Store, dx: &mut [f64]) -> Result<(), ModelError> {
        let a = self.me_acceleration(values)?;
        let t = self.me.twist();
        let omega = Vector3::new(t[3], t[4], t[5]);
        let qd = hexapod::pose::quaternion_rate(&self.me.quaternion(), &omega);
        dx[..3].copy_from_slice(&self.me.x[7..10]);
        dx[3..7].copy_from_slice(&[qd.w, qd.i, qd.j, qd.k]);
        dx[7..].copy_from_slice(a.as_slice());
        Ok(())
    }

    /// The outputs (and the derivative locals) at the current states.
    pub(crate) fn me_outputs(&mut self, ctx: &mut fmu_core::Context) -> Result<(), ModelError> {
        let mut dx = [0.0; STATES];
        self.me_derivatives(ctx.values, &mut dx)?;
        let p = self.plant()?;
        let pose = self.me.pose()?;
        let twist = self.me.twist();
        let ls = p.kinematics().state(&pose).map_err(physics_error)?;
        let l = Vector6::from_row_slice(&ls.l);
        let v = &mut *ctx.values;
        v.set_reals_at(
            vr::Q,
            &hexapod::quantize(&l, p.params().sensing.enc_res).into(),
        );
        v.set_reals_at(vr::V, &ls.leg_velocities(&twist).into());
        v.set_reals_at(vr::Q_TRUE, &l.into());
        write_pose(v, &pose, &twist);
        // The states as the importer set them (the quaternion not normalised).
        v.set_reals_at(
            vr::QUAT,
            &[self.me.x[3], self.me.x[4], self.me.x[5], self.me.x[6]],
        );
        let dq: [f64; 4] = dx[3..7].try_into().expect("four");
        let dt: [f64; 6] = dx[7..].try_into().expect("six");
        v.set_reals_at(vr::DQUAT, &dq);
        v.set_reals_at(vr::DTWIST, &dt);
        Ok(())
    }

    /// At each completed integrator step: the pose passes every check (the condition number
    /// as well).
    pub(crate) fn me_check_pose(&self) -> Result<(), ModelError> {
        let pose = self.me.pose()?;
        let kin = self.plant()?.kinematics();
        kin.checked_state(&pose).map(|_| ()).map_err(physics_error)
    }

    /// Event mode at `t`: the load pulse and its next switching time.
    pub(crate) fn me_update(&mut self, t: f64) -> Result<EventUpdate, ModelError> {
        let load = self.plant()?.params().load;
        let tol = time_tolerance(t);
        self.me.load_on = load.active(t + tol);
        let end = match load.duration > 0.0 {
            true => load.start + load.duration,
            false => f64::INFINITY,
        };
        let next = [load.start, end]
            .into_iter()
            .filter(|e| load.enabled && *e > t + tol && e.is_finite())
            .reduce(f64::min);
        Ok(EventUpdate {
            next_event_time: next,
            ..EventUpdate::default()
        })
    }

    pub(crate) fn me_restore(
        &mut self,
        values: &Store,
        d: &[f64],
        at: &Restored,
    ) -> Result<(), String> {
        let me = MeState::load(d)?;
        let plant = build(values, at.time).map_err(|e| e.message)?;
        let pose = me.pose().map_err(|e| e.message)?;
        (plant.kinematics().checked_state(&pose)).map_err(|e| format!("pose: {e}"))?;
        self.plant = Some(plant);
        self.me = me;
        Ok(())
    }
}
