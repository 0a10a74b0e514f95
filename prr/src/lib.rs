//! P-R-R planar parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, section 4): geometry,
//! closed-form kinematics, rigid-body dynamics of all seven bodies by the natural orthogonal
//! complement, the plant model (actuator saturation, friction, encoders, load disturbance,
//! fixed-step RK4) and the paper's triangular reference trajectory.
//!
//! Pure Rust, no FMI types; SI units everywhere (m, rad, kg, N, s). Equation references
//! are to `shared/notes/prr-physics.md` ("notes") and the paper. Legs/axes are 0..3 in code
//! and 1..3 in parameter names and error messages. Defaults: see `DEFAULTS.md`.

#[macro_use]
pub mod params;
pub mod dynamics;
pub mod error;
pub mod geometry;
pub mod kinematics;
pub mod plant;
pub mod trajectory;

pub use dynamics::{JointSpace, TaskSpace, inverse_dynamics, joint_space, kinetic_energy, task_space};
pub use error::{KinematicsError, ParamError, PlantError, TrajectoryError};
pub use geometry::{Geometry, SymmetricDesign};
pub use kinematics::{KinematicState, Kinematics, SingularityLimits};
pub use params::{
    Actuators, Disturbance, Friction, Inertia, ParamSpec, PlantParam, PlantParams, Sensing, VelocityMode,
};
pub use plant::{Plant, PlantState, STATE_LEN, friction_force, quantize, required_force};
pub use trajectory::{Trajectory, TrajectoryParam, TrajectoryParams, TrajectorySample};
