//! The HexapodPlant model: its table (value references in [`vr`]) and its equations, on the
//! version-free core `fmu-core`; the crate root exports it for each FMI version.

use fmu_core::time::Time;
use fmu_core::{
    Context, Model, ModelError, ModelInfo, Restored, Store, Variability, Variable, real_parameter,
};
use hexapod::{ParamKind, ParamTable, Plant, PlantError, PlantParams, PlantState, VelocityMode};

/// The table and its axes, below the model and the value references ([`vr`]) that both
/// read it.
mod table {
    use fmu_core::Row;
    use hexapod::{ParamTable, PlantParams};

    /// The plant's axes: its six legs.
    pub(crate) const AXES: usize = hexapod::LEGS;

    /// The table: families over the legs (`{i}`), the pose and twist, the parameter block of
    /// `hexapod`'s flat table (names, units, defaults, ranges from there), then the Model
    /// Exchange derivatives. Value references are the rows' positions.
    #[rustfmt::skip]
    pub const ROWS: &[Row] = &[
        Row::real("tau").axes().input(0.0).unit("N", "").describe("actuator force command of leg {i} (saturated at f_max_{i}; start: the static force that holds the default platform at rest)"),
        Row::real("q").axes().output().unit("m", "mm").describe("measured length of leg {i} (encoder, enc_res)"),
        Row::real("v").axes().output().unit("m/s", "mm/s").describe("measured velocity of leg {i} (vel_mode; Model Exchange: the true one)"),
        Row::real("q_true").axes().output().unit("m", "mm").describe("true length of leg {i}"),
        Row::real("x").output().unit("m", "mm").describe("true platform mass-centre position x, base frame"),
        Row::real("y").output().unit("m", "mm").describe("true platform mass-centre position y, base frame"),
        Row::real("z").output().unit("m", "mm").describe("true platform mass-centre position z, base frame"),
        Row::real("quat_w").output().describe("true platform orientation, unit quaternion (platform to base frame), scalar part"),
        Row::real("quat_x").output().describe("true platform orientation, unit quaternion, x part"),
        Row::real("quat_y").output().describe("true platform orientation, unit quaternion, y part"),
        Row::real("quat_z").output().describe("true platform orientation, unit quaternion, z part"),
        Row::real("vx").output().unit("m/s", "mm/s").describe("true platform velocity x, base frame"),
        Row::real("vy").output().unit("m/s", "mm/s").describe("true platform velocity y, base frame"),
        Row::real("vz").output().unit("m/s", "mm/s").describe("true platform velocity z, base frame"),
        Row::real("wx").output().unit("rad/s", "deg/s").describe("true platform angular velocity x, base frame"),
        Row::real("wy").output().unit("rad/s", "deg/s").describe("true platform angular velocity y, base frame"),
        Row::real("wz").output().unit("rad/s", "deg/s").describe("true platform angular velocity z, base frame"),
        Row::real("tilt").output().unit("rad", "deg").describe("tilt of the platform normal from the base normal"),
        Row::real("yaw").output().unit("rad", "deg").describe("rotation about the platform normal (swing-twist)"),
        Row::real("params").block(PlantParams::TABLE.len() as u32),
        // Model Exchange: the derivatives that are not states themselves.
        Row::real("der(quat_w)").local().unit("1/s", "").describe("quaternion rate, scalar part (Model Exchange)"),
        Row::real("der(quat_x)").local().unit("1/s", "").describe("quaternion rate, x part (Model Exchange)"),
        Row::real("der(quat_y)").local().unit("1/s", "").describe("quaternion rate, y part (Model Exchange)"),
        Row::real("der(quat_z)").local().unit("1/s", "").describe("quaternion rate, z part (Model Exchange)"),
        Row::real("der(vx)").local().unit("m/s2", "").describe("platform acceleration x (Model Exchange)"),
        Row::real("der(vy)").local().unit("m/s2", "").describe("platform acceleration y (Model Exchange)"),
        Row::real("der(vz)").local().unit("m/s2", "").describe("platform acceleration z (Model Exchange)"),
        Row::real("der(wx)").local().unit("rad/s2", "").describe("platform angular acceleration x (Model Exchange)"),
        Row::real("der(wy)").local().unit("rad/s2", "").describe("platform angular acceleration y (Model Exchange)"),
        Row::real("der(wz)").local().unit("rad/s2", "").describe("platform angular acceleration z (Model Exchange)"),
    ];
}

use table::AXES;
pub use table::ROWS;

/// Value references, allocated by [`ROWS`].
pub mod vr {
    use super::table::{AXES, ROWS};
    use fmu_core::table::{family, scalar};
    /// `tau_1`: the first actuator force input (one per leg).
    pub const TAU: u32 = family(ROWS, AXES, "tau").first;
    /// `q_1`: the first measured (encoder) leg length.
    pub const Q: u32 = family(ROWS, AXES, "q").first;
    /// `v_1`: the first measured leg velocity.
    pub const V: u32 = family(ROWS, AXES, "v").first;
    /// `q_true_1`: the first true leg length.
    pub const Q_TRUE: u32 = family(ROWS, AXES, "q_true").first;
    /// `x`, then `y`, `z`: the platform position.
    pub const X: u32 = scalar(ROWS, AXES, "x");
    /// `quat_w`, then `quat_x`, `quat_y`, `quat_z`: the orientation.
    pub const QUAT: u32 = scalar(ROWS, AXES, "quat_w");
    /// `vx`, then `vy`, `vz`, `wx`, `wy`, `wz`: the twist.
    pub const TWIST: u32 = scalar(ROWS, AXES, "vx");
    /// `tilt`.
    pub const TILT: u32 = scalar(ROWS, AXES, "tilt");
    /// `yaw`.
    pub const YAW: u32 = scalar(ROWS, AXES, "yaw");
    /// First parameter; entry `k` of `PlantParams::TABLE` is at `PARAMS + k`.
    pub const PARAMS: u32 = family(ROWS, AXES, "params").first;
    /// `der(quat_w)`, then the other three quaternion rates.
    pub const DQUAT: u32 = scalar(ROWS, AXES, "der(quat_w)");
    /// `der(vx)`, then the other five twist rates.
    pub const DTWIST: u32 = scalar(ROWS, AXES, "der(vx)");
    /// One past the last value reference.
    pub const COUNT: u32 = fmu_core::table::count(ROWS, AXES);
}

/// The value reference of the parameter named `name`.
pub fn param_vr(name: &str) -> Option<u32> {
    PlantParams::index_of(name).map(|k| vr::PARAMS + k as u32)
}

/// The plant FMU's internal state: the plant, built from the parameters, and (Model
/// Exchange) the states the importer integrates.
#[derive(Clone, Debug, Default)]
pub struct HexapodPlant {
    pub(crate) plant: Option<Plant>,
    pub(crate) me: crate::me_state::MeState,
}

/// The parameters from the store (Integer and Boolean entries from their own storage).
pub(crate) fn params_from(v: &Store) -> Result<PlantParams, ModelError> {
    PlantParams::from_fn(|k, _| {
        let vr = vr::PARAMS + k as u32;
        match PlantParams::TABLE[k].kind {
            ParamKind::Real => v.real(vr),
            ParamKind::Integer => v.int(vr) as f64,
            ParamKind::Boolean => f64::from(u8::from(v.boolean(vr))),
        }
    })
    .map_err(|e| ModelError::error(format!("HexapodPlant: {e}")))
}

/// The plant of the parameters in `v`, at rest at its initial pose at `t0`.
pub(crate) fn build(v: &Store, t0: f64) -> Result<Plant, ModelError> {
    let params = params_from(v)?;
    let mut plant = Plant::new(params)
        .map_err(|e| ModelError::error(format!("HexapodPlant: initial pose: {e}")))?;
    plant
        .reset_to(t0, params.initial_pose, nalgebra::Vector6::zeros())
        .map_err(|e| ModelError::error(format!("HexapodPlant: initial pose: {e}")))?;
    Ok(plant)
}

/// The parameter block as variables, with the table's defaults, units and ranges.
fn parameter_variables() -> impl Iterator<Item = Variable> {
    PlantParams::specs().into_iter().map(|spec| {
        let vr = param_vr(spec.name).expect("spec names are table names");
        let var = match spec.kind {
            ParamKind::Real => real_parameter(
                spec.name,
                vr,
                spec.default,
                spec.unit,
                spec.description,
                Variability::Fixed,
            ),
            ParamKind::Integer => Variable::integer(spec.name, vr),
            ParamKind::Boolean => Variable::boolean(spec.name, vr),
        };
        let var = var.fixed(spec.default).describe(spec.description);
        match spec.kind {
            ParamKind::Boolean => var,
            _ => var.min(spec.min).max(spec.max),
        }
    })
}

/// The start values of the forces: the static leg forces that hold the default platform at
/// rest at its initial pose (so that a master that sets no input runs a plant at rest, not
/// one falling out of its workspace).
pub fn holding_forces() -> [f64; AXES] {
    let p = PlantParams::default();
    let ls = hexapod::LegState::new(&p.geometry, &p.initial_pose);
    let f = hexapod::static_forces(&ls, &p.inertia, &p.gravity);
    f.expect("the default initial pose is regular").into()
}

/// The declared dependencies: no output depends on an input (no direct feedthrough); in
/// Model Exchange the outputs are functions of the continuous states (each state output of
/// itself), the derivatives of the forces and the states. In initialization the outputs
/// follow from the parameters (the twist and the velocities are 0 whatever they are).
fn declare_dependencies(vars: &mut [Variable]) {
    let params: Vec<u32> = (vr::PARAMS..vr::DQUAT).collect();
    let states = crate::me_state::interface().states;
    let forces: Vec<u32> = (vr::TAU..vr::TAU + AXES as u32).collect();
    let at_rest = |vr: u32| (vr::V..vr::V + 6).contains(&vr) || (vr::TWIST..vr::TILT).contains(&vr);
    for var in vars.iter_mut() {
        let vr = var.vr;
        let (knowns, initial): (Vec<u32>, Vec<u32>) = if vr >= vr::DQUAT {
            let both = forces.iter().chain(&states).copied().collect();
            (both, forces.iter().chain(&params).copied().collect())
        } else if var.causality != fmu_core::Causality::Output {
            continue;
        } else if states.contains(&vr) {
            (vec![vr], if at_rest(vr) { vec![] } else { params.clone() })
        } else {
            (
                states.clone(),
                if at_rest(vr) { vec![] } else { params.clone() },
            )
        };
        *var = var.clone().depends_on(knowns).initial_depends_on(initial);
    }
}

impl Model for HexapodPlant {
    const MODEL_IDENTIFIER: &'static str = "HexapodPlant";

    fn info() -> ModelInfo {
        let mut v = fmu_core::table::variables(ROWS, AXES);
        let hold = holding_forces();
        for (var, f) in v[vr::TAU as usize..].iter_mut().zip(hold) {
            var.start = Some(f);
        }
        v.extend(parameter_variables());
        v.sort_by_key(|v| v.vr);
        declare_dependencies(&mut v);
        ModelInfo {
            model_name: "HexapodPlant",
            description: "6-UPS Stewart-Gough platform: task-space rigid-body dynamics of the platform and twelve leg bodies (virtual work), reflected actuator inertia, force saturation, Coulomb + viscous friction, encoder quantization, load pulse; unit-quaternion orientation; fixed-step RK4 substeps of h_int; workspace (stroke, tilt, yaw, condition number) checked at every stage",
            author: "syncfmu developers",
            version: env!("CARGO_PKG_VERSION"),
            license: Some(env!("CARGO_PKG_LICENSE")),
            copyright: None,
            capabilities: fmu_core::Capabilities::ALL,
            start_time: 0.0,
            stop_time: Some(1.25),
            step_size: 1e-3,
            variables: v,
            enum_types: vec![],
        }
    }

    fn new(_values: &Store) -> Self {
        HexapodPlant::default()
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        self.plant = Some(build(ctx.values, ctx.time)?);
        self.me_start(ctx);
        Ok(())
    }

    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        if ctx.initializing {
            // Parameters may still change; the outputs follow them.
            self.plant = Some(build(ctx.values, ctx.time)?);
            self.me_start(ctx);
        }
        if ctx.model_exchange {
            return self.me_outputs(ctx);
        }
        let Some(p) = &self.plant else {
            return Err(ModelError::error("HexapodPlant: not initialized"));
        };
        let s = p.state();
        let v = &mut *ctx.values;
        v.set_reals_at(vr::Q, &s.l_meas.into());
        v.set_reals_at(vr::V, &s.v_meas.into());
        v.set_reals_at(vr::Q_TRUE, &s.l.into());
        write_pose(v, &s.pose, &s.twist);
        Ok(())
    }

    fn do_step(&mut self, ctx: &mut Context, h: f64) -> Result<(), ModelError> {
        let tau: [f64; AXES] = ctx.values.reals_at(vr::TAU);
        let Some(p) = &mut self.plant else {
            return Err(ModelError::error("HexapodPlant: not initialized"));
        };
        // Outside the workspace or near a singularity: Discard naming the cause; the state
        // goes back to the start of the step, so that the outputs belong to the last
        // successful time (no NaN anywhere).
        let t0 = ctx.time;
        let before = *p.state();
        p.step(t0, h, tau).map_err(|e| {
            let _ = p.set_state(before);
            step_error(e, t0, h)
        })
    }

    fn save(&self, out: &mut Vec<f64>) {
        match &self.plant {
            Some(_) if self.me.active => self.me.save(out),
            Some(p) => out.extend_from_slice(&p.state().to_array()),
            None => {}
        }
    }

    fn restore(&mut self, values: &Store, d: &[f64], at: &Restored) -> Result<(), String> {
        if d.len() == crate::me_state::SAVED_LEN {
            return self.me_restore(values, d, at);
        }
        if d.is_empty() {
            if at.initialized() {
                return Err(format!("no plant state in instance state {:?}", at.state));
            }
            self.plant = None;
            return Ok(());
        }
        let mut state = PlantState::from_slice(d).ok_or_else(|| {
            format!(
                "{} numbers, expected {} with a unit quaternion",
                d.len(),
                hexapod::STATE_LEN
            )
        })?;
        // The quaternion as saved (of unit length to 1e-9, checked above), not normalised
        // once more: the restored state is the saved one bit for bit.
        let q = nalgebra::Quaternion::new(d[4], d[5], d[6], d[7]);
        state.pose.r = nalgebra::UnitQuaternion::new_unchecked(q);
        let off = (state.t - at.time).abs();
        if off.is_nan() || off > fmu_core::engine::time_tolerance(at.time) {
            return Err(format!(
                "plant state time {} differs from the instance time {}",
                state.t, at.time
            ));
        }
        let mut plant = build(values, state.t).map_err(|e| e.message)?;
        plant.set_state(state).map_err(|e| e.to_string())?;
        check_measurements(&plant, &state)?;
        self.plant = Some(plant);
        self.me.active = false;
        Ok(())
    }

    fn model_exchange() -> Option<fmu_core::ModelExchange> {
        Some(crate::me_state::interface())
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.me.x);
    }

    fn set_continuous_states(&mut self, _ctx: &mut Context, x: &[f64]) -> Result<(), ModelError> {
        self.me.x.copy_from_slice(x);
        Ok(())
    }

    fn derivatives(&mut self, ctx: &mut Context, dx: &mut [f64]) -> Result<(), ModelError> {
        self.me_derivatives(ctx.values, dx)
    }

    fn event_indicators(&mut self, _ctx: &mut Context, _z: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn completed_integrator_step(&mut self, _ctx: &mut Context) -> Result<bool, ModelError> {
        self.me_check_pose().map(|_| false)
    }

    fn update_discrete_states(
        &mut self,
        ctx: &mut Context,
    ) -> Result<fmu_core::EventUpdate, ModelError> {
        self.me_update(ctx.time)
    }
}

/// The pose outputs (position, quaternion, twist, tilt, yaw).
pub(crate) fn write_pose(v: &mut Store, pose: &hexapod::Pose, twist: &nalgebra::Vector6<f64>) {
    let q = pose.r.quaternion();
    v.set_reals_at(vr::X, &pose.p.into());
    v.set_reals_at(vr::QUAT, &[q.w, q.i, q.j, q.k]);
    v.set_reals_at(vr::TWIST, &(*twist).into());
    v.set_real(vr::TILT, pose.tilt());
    v.set_real(vr::YAW, pose.yaw());
}

/// The status and message of a failed plant step from `t0` by `h`.
fn step_error(e: PlantError, t0: f64, h: f64) -> ModelError {
    match e {
        PlantError::Kinematics { t, source, .. } => ModelError::discard(format!(
            "HexapodPlant: the step from t = {} s to t = {} s failed at t = {t:.6} s: {source}; the plant was rolled back to the start of the step, t = {} s (its outputs and the last successful time)",
            Time(t0),
            Time(t0 + h),
            Time(t0)
        )),
        // Refused before anything changed (bounded work per call): the instance goes on.
        e @ PlantError::TooManySubsteps { .. } => ModelError::refused(format!(
            "HexapodPlant: the step from t = {} s by h = {h} s: {e}",
            Time(t0)
        )),
        e => ModelError::error(format!(
            "HexapodPlant: the step from t = {} s by h = {h} s: {e}",
            Time(t0)
        )),
    }
}

/// The measurements of a restored state must be the ones the plant takes at its time: the
/// encoder reading of the pose, and in true-velocity mode the true leg velocity.
fn check_measurements(plant: &Plant, saved: &PlantState) -> Result<(), String> {
    let p = plant.params();
    let s = plant.state();
    if hexapod::quantize(&s.l, p.sensing.enc_res) != saved.l_meas {
        return Err("measured leg lengths are not the encoder reading of the pose".into());
    }
    if p.sensing.velocity == VelocityMode::True && s.ld != saved.v_meas {
        return Err("measured velocities differ from the true ones (vel_mode = 0)".into());
    }
    Ok(())
}
