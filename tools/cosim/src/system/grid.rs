//! The communication points of a run ([`TimeGrid`]).

use super::SimError;

/// The largest number of communication steps a run may have (10^12: at a microsecond per
/// step, more than eleven days). More is refused before the run starts.
pub const MAX_STEPS: u64 = 1_000_000_000_000;

/// The communication points: `start + k step` for `k < n`, and `stop` for `k = n`. The last
/// step is shortened to land on `stop` when the step does not divide the span (within 1e-9 of
/// a step, the span counts as divided).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid {
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s].
    pub step: f64,
    /// Number of steps.
    pub n: u64,
}

impl TimeGrid {
    /// A new value (see the type).
    pub fn new(start: f64, stop: f64, step: f64) -> Result<TimeGrid, SimError> {
        let setup = |m: String| Err(SimError::Setup(m));
        if !(step > 0.0 && step.is_finite()) {
            return setup(format!(
                "communication step {step} must be a positive number"
            ));
        }
        if !start.is_finite() || !stop.is_finite() {
            return setup(format!(
                "start time {start} and stop time {stop} must be finite numbers"
            ));
        }
        if stop <= start {
            return setup(format!("stop time {stop} must be after start time {start}"));
        }
        let q = (stop - start) / step;
        let n = if (q - q.round()).abs() <= 1e-9 * q.round().max(1.0) {
            q.round()
        } else {
            q.ceil()
        };
        if n > MAX_STEPS as f64 || n.is_nan() {
            return setup(format!(
                "{start} s to {stop} s in steps of {step} s is {n:e} communication steps, more than the limit of {MAX_STEPS:e}; use a larger --step or a shorter run"
            ));
        }
        if start + step == start || stop - step == stop {
            return setup(format!(
                "the step {step} s is below the resolution of time at {} s; use a larger --step",
                start.abs().max(stop.abs())
            ));
        }
        Ok(TimeGrid {
            start,
            stop,
            step,
            n: n as u64,
        })
    }

    /// Communication point `k` (time as `start + k step`: no drift over long runs).
    #[inline]
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.n {
            self.stop
        } else {
            self.start + k as f64 * self.step
        }
    }

    /// The size of the last step.
    pub fn last_step(&self) -> f64 {
        self.stop - self.time(self.n - 1)
    }

    /// Whether every step is `step` (up to rounding).
    pub fn is_uniform(&self) -> bool {
        (self.last_step() - self.step).abs() <= 1e-9 * self.step
    }
}
