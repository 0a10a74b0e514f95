//! The HexapodTrajectory model: its table (value references in [`vr`]) and its equations, on
//! the version-free core `fmu-core`; the crate root exports it for each FMI version.

use fmu_core::{
    Context, Model, ModelError, ModelInfo, Restored, Store, Variability, Variable, real_parameter,
};
use hexapod::{HexapodTrajectory as Path, ParamKind, ParamTable, TrajectoryParams};

/// The table and its axes, below the model and the value references ([`vr`]) that both
/// read it.
mod table {
    use fmu_core::Row;
    use hexapod::{ParamTable, TrajectoryParams};

    /// The legs the references are for.
    pub(crate) const AXES: usize = hexapod::LEGS;

    /// The table: families over the legs (`{i}`), the reference pose, and the parameter
    /// block of `hexapod`'s trajectory table. Value references are the rows' positions.
    #[rustfmt::skip]
    pub const ROWS: &[Row] = &[
        Row::real("q_ref").axes().output().unit("m", "mm").describe("desired length of leg {i}"),
        Row::real("v_ref").axes().output().unit("m/s", "mm/s").describe("desired velocity of leg {i}"),
        Row::real("a_ref").axes().output().unit("m/s2", "").describe("desired acceleration of leg {i}"),
        Row::real("x_ref").output().unit("m", "mm").describe("desired platform position x, base frame"),
        Row::real("y_ref").output().unit("m", "mm").describe("desired platform position y, base frame"),
        Row::real("z_ref").output().unit("m", "mm").describe("desired platform position z, base frame"),
        Row::real("quat_w_ref").output().describe("desired platform orientation, unit quaternion, scalar part"),
        Row::real("quat_x_ref").output().describe("desired platform orientation, unit quaternion, x part"),
        Row::real("quat_y_ref").output().describe("desired platform orientation, unit quaternion, y part"),
        Row::real("quat_z_ref").output().describe("desired platform orientation, unit quaternion, z part"),
        Row::real("params").block(TrajectoryParams::TABLE.len() as u32),
    ];
}

use table::AXES;
pub use table::ROWS;

/// Value references, allocated by [`ROWS`].
pub mod vr {
    use super::table::{AXES, ROWS};
    use fmu_core::table::{family, scalar};
    /// `q_ref_1`: the first leg length reference.
    pub const Q_REF: u32 = family(ROWS, AXES, "q_ref").first;
    /// `v_ref_1`: the first leg velocity reference.
    pub const V_REF: u32 = family(ROWS, AXES, "v_ref").first;
    /// `a_ref_1`: the first leg acceleration reference.
    pub const A_REF: u32 = family(ROWS, AXES, "a_ref").first;
    /// `x_ref`, then `y_ref`, `z_ref`.
    pub const X_REF: u32 = scalar(ROWS, AXES, "x_ref");
    /// `quat_w_ref`, then the x, y and z parts.
    pub const QUAT_REF: u32 = scalar(ROWS, AXES, "quat_w_ref");
    /// First parameter; entry `k` of `TrajectoryParams::TABLE` is at `PARAMS + k`.
    pub const PARAMS: u32 = family(ROWS, AXES, "params").first;
}

/// The value reference of the parameter named `name`.
pub fn param_vr(name: &str) -> Option<u32> {
    TrajectoryParams::index_of(name).map(|k| vr::PARAMS + k as u32)
}

/// The parameter values, in table order (Integers as `f64`).
type Params = [f64; TRAJECTORY_PARAMS];

/// Entries of the trajectory's parameter table.
const TRAJECTORY_PARAMS: usize = TrajectoryParams::TABLE.len();

/// The trajectory, built from the parameters (outputs are a function of time only).
#[derive(Clone, Debug, Default)]
pub struct HexapodTrajectory {
    /// The path, or why there is none, with the parameter values it was built from: built
    /// again only when a value differs (a cache of the parameters, not a state: not saved).
    path: Option<(Params, Result<Path, String>)>,
}

fn param_values(v: &Store) -> Params {
    std::array::from_fn(|k| {
        let vr = vr::PARAMS + k as u32;
        match TrajectoryParams::TABLE[k].kind {
            ParamKind::Integer => v.int(vr) as f64,
            ParamKind::Boolean => f64::from(u8::from(v.boolean(vr))),
            ParamKind::Real => v.real(vr),
        }
    })
}

fn same_bits(a: &Params, b: &Params) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// The path of `values`, or the message why they give none.
fn build(values: &Params) -> Result<Path, String> {
    let params = TrajectoryParams::from_values(values).map_err(|e| e.to_string())?;
    Path::new(params).map_err(|e| e.to_string())
}

impl HexapodTrajectory {
    /// The path of the parameter values in `v`, built unless the one kept (or the error) was
    /// built from the same values (`hexapod::HexapodTrajectory::new` checks 4000 poses).
    fn build_for(&mut self, v: &Store) -> Result<&Path, ModelError> {
        let values = param_values(v);
        if !self
            .path
            .as_ref()
            .is_some_and(|(p, _)| same_bits(p, &values))
        {
            self.path = Some((values, build(&values)));
        }
        match &self.path.as_ref().expect("built above").1 {
            Ok(path) => Ok(path),
            Err(e) => Err(ModelError::error(format!("HexapodTrajectory: {e}"))),
        }
    }
}

/// The parameter block as variables, with the table's defaults, units and ranges.
fn parameter_variables() -> impl Iterator<Item = Variable> {
    TrajectoryParams::specs().into_iter().map(|spec| {
        let vr = param_vr(spec.name).expect("spec names are table names");
        let var = match spec.kind {
            ParamKind::Integer => Variable::integer(spec.name, vr).fixed(spec.default),
            _ => real_parameter(
                spec.name,
                vr,
                spec.default,
                spec.unit,
                spec.description,
                Variability::Fixed,
            ),
        };
        var.describe(spec.description).min(spec.min).max(spec.max)
    })
}

impl Model for HexapodTrajectory {
    const MODEL_IDENTIFIER: &'static str = "HexapodTrajectory";

    fn info() -> ModelInfo {
        let none: [u32; 0] = [];
        let all: Vec<u32> = (0..TRAJECTORY_PARAMS as u32)
            .map(|k| vr::PARAMS + k)
            .collect();
        let mut v = fmu_core::table::variables(ROWS, AXES);
        for var in v.iter_mut() {
            *var = var.clone().depends_on(none).initial_depends_on(all.clone());
        }
        v.extend(parameter_variables());
        ModelInfo {
            model_name: "HexapodTrajectory",
            description: "A circle with heave, tilt and yaw of the Stewart-Gough platform (smooth start and stop, continuous acceleration) as the six leg references q_ref = l(X), v_ref = J t, a_ref = l'' (analytic); holds the start pose at rest before and after the motion",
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
        HexapodTrajectory::default()
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        self.build_for(ctx.values).map(|_| ())
    }

    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        // Parameters may still change while initializing (built again when one did); a
        // restored instance builds it anew (`restore` drops the path); after that the fixed
        // parameters cannot change and the path kept is the one.
        let t = ctx.time;
        if ctx.initializing || !matches!(self.path, Some((_, Ok(_)))) {
            self.build_for(ctx.values)?;
        }
        let Some((_, Ok(path))) = &self.path else {
            return Err(ModelError::error("HexapodTrajectory: no path"));
        };
        let s = path.sample(t);
        let s = s.map_err(|e| ModelError::error(format!("HexapodTrajectory: {e}")))?;
        let q = s.pose.r.quaternion();
        let v = &mut *ctx.values;
        v.set_reals_at(vr::Q_REF, &s.q_ref.into());
        v.set_reals_at(vr::V_REF, &s.v_ref.into());
        v.set_reals_at(vr::A_REF, &s.a_ref.into());
        v.set_reals_at(vr::X_REF, &s.pose.p.into());
        v.set_reals_at(vr::QUAT_REF, &[q.w, q.i, q.j, q.k]);
        Ok(())
    }

    fn do_step(&mut self, _ctx: &mut Context, _h: f64) -> Result<(), ModelError> {
        Ok(())
    }

    fn save(&self, _out: &mut Vec<f64>) {}

    /// Model Exchange: no states; the outputs are exact functions of time at any time the
    /// importer sets (the acceleration is continuous: no time events).
    fn model_exchange() -> Option<fmu_core::ModelExchange> {
        Some(fmu_core::ModelExchange {
            states: vec![],
            derivatives: vec![],
            nominals: vec![],
            event_indicators: 0,
        })
    }

    fn set_continuous_states(&mut self, _ctx: &mut Context, _x: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn derivatives(&mut self, _ctx: &mut Context, _dx: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn event_indicators(&mut self, _ctx: &mut Context, _z: &mut [f64]) -> Result<(), ModelError> {
        Ok(())
    }

    fn update_discrete_states(
        &mut self,
        ctx: &mut Context,
    ) -> Result<fmu_core::EventUpdate, ModelError> {
        self.build_for(ctx.values)?;
        Ok(fmu_core::EventUpdate::default())
    }

    fn restore(&mut self, _values: &Store, d: &[f64], _at: &Restored) -> Result<(), String> {
        match d.is_empty() {
            true => {
                // The restored parameters may differ: the next output builds their path.
                self.path = None;
                Ok(())
            }
            false => Err(format!(
                "{} numbers, but HexapodTrajectory has no states",
                d.len()
            )),
        }
    }
}
