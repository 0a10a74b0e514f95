//! The continuous and discrete states of HexapodPlant's Model Exchange run and their saved
//! form: what the Co-Simulation model holds for it, and the Model Exchange interface (states,
//! nominals): a module of its own, below both `model` and `me`.

use fmu_core::ModelError;
use hexapod::Pose;
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

use crate::model::vr;

/// The number of continuous states.
pub const STATES: usize = 13;

/// The states' nominal values: position in m (the platform is some 0.6 m above the base), the
/// quaternion 1, the velocities in m/s and rad/s.
const NOMINALS: [f64; STATES] = [
    0.1, 0.1, 1.0, 1.0, 1.0, 1.0, 1.0, 0.1, 0.1, 0.1, 1.0, 1.0, 1.0,
];

/// The Model Exchange interface: 13 states, no event indicators.
pub(crate) fn interface() -> fmu_core::ModelExchange {
    let states: Vec<u32> = (vr::X..vr::X + 7).chain(vr::TWIST..vr::TWIST + 6).collect();
    let derivatives: Vec<u32> = (vr::TWIST..vr::TWIST + 3)
        .chain(vr::DQUAT..vr::DQUAT + 4)
        .chain(vr::DTWIST..vr::DTWIST + 6)
        .collect();
    fmu_core::ModelExchange {
        states,
        derivatives,
        nominals: NOMINALS.to_vec(),
        event_indicators: 0,
    }
}

/// The first number of a saved Model Exchange state (a Co-Simulation one has
/// [`hexapod::STATE_LEN`] numbers).
const ME_TAG: f64 = 613.0;

/// Numbers in a saved Model Exchange state: the tag, the 13 states, `load_on`.
pub(crate) const SAVED_LEN: usize = 15;

/// The states of a Model Exchange run (unused in Co-Simulation: `active` false).
#[derive(Clone, Debug, Default)]
pub struct MeState {
    /// Running as Model Exchange (set when initialized).
    pub(crate) active: bool,
    /// `[p, quaternion (w, x, y, z), twist]`, as the importer last set them.
    pub(crate) x: [f64; STATES],
    /// The load pulse is on (discrete: changed at its time events).
    pub(crate) load_on: bool,
}

impl MeState {
    /// The pose of the states (the quaternion normalised); Error if the quaternion is far
    /// from unit length (an importer's state gone wrong).
    pub(crate) fn pose(&self) -> Result<Pose, ModelError> {
        let q = self.quaternion();
        let n = q.norm();
        if !(n > 0.5 && n < 2.0) {
            return Err(ModelError::error(format!(
                "HexapodPlant: the orientation quaternion has norm {n}, far from 1: the simulation cannot go on from this state"
            )));
        }
        let p = Vector3::new(self.x[0], self.x[1], self.x[2]);
        Ok(Pose::new(p, UnitQuaternion::new_normalize(q)))
    }

    pub(crate) fn quaternion(&self) -> Quaternion<f64> {
        Quaternion::new(self.x[3], self.x[4], self.x[5], self.x[6])
    }

    pub(crate) fn twist(&self) -> Vector6<f64> {
        Vector6::from_column_slice(&self.x[7..])
    }

    pub(crate) fn save(&self, out: &mut Vec<f64>) {
        out.push(ME_TAG);
        out.extend_from_slice(&self.x);
        out.push(f64::from(u8::from(self.load_on)));
    }

    /// The inverse of [`MeState::save`], checked: the tag, every number finite, the flag 0 or 1.
    pub(crate) fn load(d: &[f64]) -> Result<MeState, String> {
        if d.len() != SAVED_LEN || d[0] != ME_TAG {
            return Err("not a Model Exchange state of HexapodPlant".into());
        }
        if let Some(x) = d.iter().find(|x| !x.is_finite()) {
            return Err(format!("a number of the state is not finite ({x})"));
        }
        if !(d[14] == 0.0 || d[14] == 1.0) {
            return Err("load_on is not 0 or 1".into());
        }
        Ok(MeState {
            active: true,
            x: d[1..14].try_into().expect("13 numbers"),
            load_on: d[14] == 1.0,
        })
    }
}
