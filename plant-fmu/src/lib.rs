//! PrrPlant: the P-R-R manipulator of `prr` as an FMI 2.0 Co-Simulation FMU. The table maps
//! `prr`'s flat parameter list (one source of names, units and defaults) onto value
//! references; the equations are `prr::Plant`'s.
#![allow(non_snake_case)]

use fmi2::{Context, Model, ModelError, ModelInfo, Store, Variability, Variable, real_parameter};
use nalgebra::Vector3;
use prr::{Plant, PlantParam, PlantParams, PlantState};

/// Value references.
pub mod vr {
    pub const TAU: u32 = 0;
    pub const Q: u32 = 3;
    pub const V: u32 = 6;
    pub const Q_TRUE: u32 = 9;
    pub const X: u32 = 12;
    pub const Y: u32 = 13;
    pub const PHI: u32 = 14;
    /// First parameter; parameter `p` is at `PARAMS + p.index()`.
    pub const PARAMS: u32 = 15;
}

/// Parameters that are whole numbers, declared as Integer.
const INTEGER_PARAMS: [PlantParam; 2] = [PlantParam::VelMode, PlantParam::DistAxis];

fn param_vr(p: PlantParam) -> u32 {
    vr::PARAMS + p.index() as u32
}

/// The plant FMU's internal state: the plant, built from the parameters.
#[derive(Clone, Debug, Default)]
pub struct PrrPlant {
    plant: Option<Plant>,
}

fn params_from(v: &Store) -> Result<PlantParams, ModelError> {
    PlantParams::from_fn(|name| {
        let p = PlantParam::from_name(name).expect("names come from PlantParam itself");
        if INTEGER_PARAMS.contains(&p) {
            v.int(param_vr(p)) as f64
        } else {
            v.real(param_vr(p))
        }
    })
    .map_err(|e| ModelError::error(format!("PrrPlant: {e}")))
}

fn build(v: &Store, t0: f64) -> Result<Plant, ModelError> {
    let params = params_from(v)?;
    let mut plant = Plant::new(params)
        .map_err(|e| ModelError::error(format!("PrrPlant: initial pose: {e}")))?;
    plant
        .reset_to(t0, params.initial_pose, Vector3::zeros())
        .map_err(|e| ModelError::error(format!("PrrPlant: initial pose (x0, y0, phi0): {e}")))?;
    Ok(plant)
}

impl Model for PrrPlant {
    const MODEL_IDENTIFIER: &'static str = "PrrPlant";

    fn info() -> ModelInfo {
        let mut v = Vec::new();
        for i in 0..3u32 {
            v.push(
                Variable::real(format!("tau_{}", i + 1), vr::TAU + i)
                    .input(0.0)
                    .unit("N")
                    .describe(format!(
                        "actuator force command of axis {} (saturated at tau_max_{})",
                        i + 1,
                        i + 1
                    )),
            );
        }
        let none: [u32; 0] = [];
        for i in 0..3u32 {
            v.push(
                Variable::real(format!("q_{}", i + 1), vr::Q + i)
                    .output()
                    .unit("m")
                    .display_unit("mm")
                    .depends_on(none)
                    .describe(format!(
                        "measured position of joint {} (encoder, enc_res)",
                        i + 1
                    )),
            );
        }
        for i in 0..3u32 {
            v.push(
                Variable::real(format!("v_{}", i + 1), vr::V + i)
                    .output()
                    .unit("m/s")
                    .display_unit("mm/s")
                    .depends_on(none)
                    .describe(format!("measured velocity of joint {} (vel_mode)", i + 1)),
            );
        }
        for i in 0..3u32 {
            v.push(
                Variable::real(format!("q_true_{}", i + 1), vr::Q_TRUE + i)
                    .output()
                    .unit("m")
                    .display_unit("mm")
                    .depends_on(none)
                    .describe(format!("true position of joint {}", i + 1)),
            );
        }
        v.push(
            Variable::real("x", vr::X)
                .output()
                .unit("m")
                .display_unit("mm")
                .depends_on(none)
                .describe("true platform position x"),
        );
        v.push(
            Variable::real("y", vr::Y)
                .output()
                .unit("m")
                .display_unit("mm")
                .depends_on(none)
                .describe("true platform position y"),
        );
        v.push(
            Variable::real("phi", vr::PHI)
                .output()
                .unit("rad")
                .display_unit("deg")
                .depends_on(none)
                .describe("true platform attitude phi"),
        );
        for spec in PlantParams::specs() {
            let p = PlantParam::from_name(spec.name).expect("spec names are PlantParam names");
            let vr = param_vr(p);
            if INTEGER_PARAMS.contains(&p) {
                let mut var = Variable::integer(spec.name, vr)
                    .fixed(spec.default)
                    .describe(spec.description);
                if p == PlantParam::DistAxis {
                    var = var.min(0.0).max(3.0);
                } else {
                    var = var.min(0.0).max(1.0);
                }
                v.push(var);
            } else {
                v.push(real_parameter(
                    spec.name,
                    vr,
                    spec.default,
                    spec.unit,
                    spec.description,
                    Variability::Fixed,
                ));
            }
        }
        ModelInfo {
            model_name: "PrrPlant",
            description: "3-DOF P-R-R planar parallel manipulator: coupled rigid-body dynamics of seven bodies (natural orthogonal complement), reflected actuator inertia, force saturation, Coulomb + viscous friction, encoder quantization, load disturbance; RK4 with a fixed internal substep",
            author: "syncfmu developers",
            version: env!("CARGO_PKG_VERSION"),
            start_time: 0.0,
            stop_time: Some(0.8),
            step_size: 1e-3,
            variables: v,
            enum_types: vec![],
        }
    }

    fn new(_values: &Store) -> Self {
        PrrPlant::default()
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        self.plant = Some(build(ctx.values, ctx.time)?);
        Ok(())
    }

    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        if ctx.initializing {
            // Parameters may still change; the outputs follow them.
            self.plant = Some(build(ctx.values, ctx.time)?);
        }
        let Some(p) = &self.plant else {
            return Err(ModelError::error("PrrPlant: not initialized"));
        };
        let v = &mut *ctx.values;
        v.set_reals_at(vr::Q, &p.q_measured().into());
        v.set_reals_at(vr::V, &p.v_measured().into());
        v.set_reals_at(vr::Q_TRUE, &p.q_true().into());
        let x = p.pose();
        v.set_real(vr::X, x.x);
        v.set_real(vr::Y, x.y);
        v.set_real(vr::PHI, x.z);
        Ok(())
    }

    fn do_step(&mut self, ctx: &mut Context, h: f64) -> Result<(), ModelError> {
        let tau: [f64; 3] = ctx.values.reals_at(vr::TAU);
        let Some(p) = &mut self.plant else {
            return Err(ModelError::error("PrrPlant: not initialized"));
        };
        // An unreachable or near-singular pose ends the run: fmi2Discard with the time, pose
        // and leg in the message. The state goes back to the start of the step, so that the
        // outputs belong to fmi2LastSuccessfulTime (no NaN anywhere).
        let before = *p.state();
        p.step(ctx.time, h, tau).map_err(|e| {
            let _ = p.set_state(before);
            ModelError::discard(format!("PrrPlant: {e}; outputs stay at t = {}", ctx.time))
        })
    }

    fn save(&self, out: &mut Vec<f64>) {
        if let Some(p) = &self.plant {
            out.extend_from_slice(&p.state().to_array());
        }
    }

    fn restore(&mut self, values: &Store, d: &[f64]) -> Option<()> {
        if d.is_empty() {
            self.plant = None;
            return Some(());
        }
        let state = PlantState::from_slice(d)?;
        if self.plant.is_none() {
            // A fresh instance (fmi2DeSerializeFMUstate): the plant from the restored parameters.
            self.plant = Some(build(values, state.t).ok()?);
        }
        self.plant.as_mut()?.set_state(state).ok()
    }
}

#[cfg(feature = "export")]
fmi2::export_fmu!(crate::PrrPlant);
