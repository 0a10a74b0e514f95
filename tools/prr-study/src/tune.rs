//! `prr-study tune`: the same tuning procedure for every controller. One objective, one optimizer
//! (in the logarithms of the gains), the same number of co-simulations; candidate points are
//! co-simulated in parallel (rayon, one set of FMU instances per task).
//!
//! Objective: J = max(max |e_X|, max |e_Y|) in mm over the triangle, plus 1 mm for every
//! percent by which the peak force of any axis exceeds 95 % of the actuator limit
//! (`tau_max`), and 1000 for a run that fails. For the synchronous law the paper's strategy is
//! followed (section 3): first beta = K_eps = 0 (two thirds of the budget), then the coupling is
//! opened and all gains move together (the rest).
//!
//! Optimizer ([`Optimizer::Global`], the default): each stage is a global phase, CMA-ES with
//! restarts (IPOP: the first run from the stage's start point with a step of e^1.5 per gain and
//! twice the default population, each restart from a random point of the box with twice the
//! population before) for three quarters of the stage's budget, then Nelder-Mead from the best point found for the rest
//! ([`crate::search`]), every point within [`BOX_FACTOR`] of the hand-picked gains. The
//! simplex alone ([`Optimizer::Simplex`], the tuner before) stays where a start point lies in
//! the force-limit region: there the force is clamped at `tau_max`, the penalty is its ceiling
//! (5 mm) and no step of the simplex finds the way out. Every controller spends exactly the
//! budget, whatever the optimizer, its number of gains or where the search ends.

use crate::metrics::Metrics;
use crate::search;
use crate::sweep::SplitMix64;
use crate::triangle::{CONTROLLERS, Roles};
use cosim::system::{Method, Options, Outcome, Prepared, SimError};

/// A tuned gain: a controller parameter, or a family `name_1..name_n` (one per axis) set to
/// one value.
#[derive(Clone, Debug)]
pub struct Gain {
    /// The parameter (or family) name.
    pub name: &'static str,
    /// True when the value goes to `name_1` .. `name_n`.
    pub per_joint: bool,
    /// The start value of the search.
    pub start: f64,
}

/// The gains tuned for each controller and their starting values (the hand-picked sets).
pub fn gains(controller: &str) -> Option<Vec<Gain>> {
    let g = |name, per_joint, start| Gain {
        name,
        per_joint,
        start,
    };
    Some(match controller {
        "pid" => vec![
            g("Kp", true, 1.8e5),
            g("Ki", true, 3.4e6),
            g("Kd", true, 1300.0),
        ],
        "adaptive" => vec![
            g("Lambda_a", false, 140.0),
            g("Ka", true, 1300.0),
            g("Gamma_m", false, 20.0),
            g("Gamma_b", false, 200.0),
            g("Gamma_c", false, 2000.0),
        ],
        "synchronous" => vec![
            g("Lambda", false, 140.0),
            g("KH", true, 4.0),
            g("KC", true, 20.0),
            g("Kr", true, 1300.0),
            g("DeltaH", false, 0.5),
            g("DeltaC", false, 5.0),
        ],
        _ => return None,
    })
}

/// The coupling gains opened in the second stage of the synchronous tuning.
pub fn coupling_gains() -> Vec<Gain> {
    vec![
        Gain {
            name: "beta",
            per_joint: false,
            start: 1.0,
        },
        Gain {
            name: "Keps",
            per_joint: false,
            start: 1.0,
        },
    ]
}

/// `controller.name[_i]=value` overrides for a point (`i` over `axes`).
pub fn overrides(
    component: &str,
    axes: usize,
    gains: &[Gain],
    x: &[f64],
) -> Vec<(String, String, String)> {
    let mut o = Vec::new();
    for (g, v) in gains.iter().zip(x) {
        if g.per_joint {
            for i in 1..=axes {
                o.push((
                    component.to_string(),
                    format!("{}_{i}", g.name),
                    format!("{v:?}"),
                ));
            }
        } else {
            o.push((component.to_string(), g.name.to_string(), format!("{v:?}")));
        }
    }
    o
}

/// How a candidate is scored: one co-simulation per loop ordering of `delays`, each scored by
/// [`Objective::score`], J the worst of them.
#[derive(Clone, Debug)]
pub struct Objective {
    /// The actuators' force limit [N]: peaks above 95 % of it are penalized.
    pub tau_limit: f64,
    /// Stop time of each run [s].
    pub stop: f64,
    /// Communication step of each run [s].
    pub step: f64,
    /// The loop orderings a candidate must work in: [`Delay::None`] (`cosim`'s default, the
    /// force acts in the step of its measurement) and/or [`Delay::OneStep`] (Jacobi, as the
    /// Open Simulation Platform's masters and a controller with computation delay).
    pub delays: Vec<Delay>,
    /// Overrides every evaluation starts from (`component`, `variable`, `value`): the
    /// condition tuned for, such as a plant's load or friction (empty: the system's own).
    pub fixed: Vec<(String, String, String)>,
}

/// The delay between the measurement and the force it produces.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Delay {
    /// `cosim run`'s default ordering: plant -> controller -> plant in the same step.
    None,
    /// `--method jacobi`: every connection delayed one communication step.
    OneStep,
}

impl Delay {
    /// The master's stepping that gives this delay.
    pub fn method(self) -> Method {
        match self {
            Delay::None => Method::Ordered,
            Delay::OneStep => Method::Jacobi,
        }
    }

    /// The CLI's `--delay` values: `none`, `one-step`, `both`.
    pub fn parse_list(s: &str) -> Option<Vec<Delay>> {
        match s {
            "none" => Some(vec![Delay::None]),
            "one-step" => Some(vec![Delay::OneStep]),
            "both" => Some(vec![Delay::None, Delay::OneStep]),
            _ => None,
        }
    }
}

impl Objective {
    /// J of one co-simulation: the larger of the platform's X and Y errors (mm), plus a
    /// penalty of 1 mm per percent of peak force above 95 % of the limit.
    pub fn score(&self, m: &Metrics) -> f64 {
        let peak = m.peak_tau.iter().cloned().fold(0.0, f64::max);
        let over = ((peak / self.tau_limit - 0.95) * 100.0).max(0.0);
        m.max_x.max(m.max_y) * 1e3 + over
    }
}

/// Penalty of a run that does not finish.
pub const FAILED: f64 = 1000.0;

/// Co-simulate the triangle with parameter set `set` and these overrides, once per ordering of
/// `obj.delays`; J (the worst) and the metrics of the first ordering.
pub fn evaluate(
    p: &Prepared,
    roles: &Roles,
    set: &str,
    extra: &[(String, String, String)],
    obj: &Objective,
) -> Result<(f64, Option<Metrics>), SimError> {
    let system = p.system(Some(set))?;
    let (mut j, mut first) = (f64::NEG_INFINITY, None);
    for d in &obj.delays {
        let opts = Options {
            stop: obj.stop,
            step: obj.step,
            method: d.method(),
            overrides: [&obj.fixed[..], extra].concat(),
            ..Options::default()
        };
        let mut sim = p.simulation(&system, opts)?;
        let (r, outcome) = sim.run_to_results();
        if !matches!(outcome, Ok(Outcome::Completed)) {
            return Ok((FAILED, None));
        }
        let m = Metrics::from_results(&r, roles).map_err(|e| SimError::Setup(e.to_string()))?;
        j = j.max(obj.score(&m));
        first.get_or_insert(m);
    }
    Ok((j, first))
}

/// The result of tuning one controller.
#[derive(Clone, Debug)]
pub struct Tuned {
    /// The tuned gains.
    pub gains: Vec<Gain>,
    /// Their values, in the order of `gains`.
    pub values: Vec<f64>,
    /// J of the tuned values.
    pub objective: f64,
    /// Objective evaluations (co-simulations of candidates) made.
    pub evaluations: usize,
    /// For the synchronous law: the objective after the first stage (beta = K_eps = 0).
    pub uncoupled_objective: Option<f64>,
}

/// The fourth controller of the re-tuned map: the synchronous law without its coupling
/// (beta = K_eps = 0 throughout), tuned on its own with the whole budget.
pub const UNCOUPLED: &str = "uncoupled";

/// How far the other start points lie from the hand-picked one: each gain times
/// e^(u * START_SPREAD), u uniform in [-1, 1].
pub const START_SPREAD: f64 = 0.5;

/// Start point `k` of `gains`: k = 0 the hand-picked starts of [`gains`]; k > 0 each gain
/// scaled by e^(u * [`START_SPREAD`]), u in [-1, 1] a fixed function of (k, gain index), so
/// every controller and condition gets the same start point rule.
pub fn start_point(gains: &[Gain], k: usize) -> Vec<f64> {
    gains
        .iter()
        .enumerate()
        .map(|(i, g)| {
            if k == 0 {
                return g.start;
            }
            // The first number of the SplitMix64 stream of (k, i): a reproducible u in [-1, 1].
            let u =
                SplitMix64::from_state((k as u64) << 32 | i as u64).uniform(0.0, 1.0) * 2.0 - 1.0;
            g.start * (u * START_SPREAD).exp()
        })
        .collect()
}

/// The optimizer of every stage of a tuning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Optimizer {
    /// CMA-ES, then Nelder-Mead ([`search::minimize`]): the default.
    Global,
    /// Nelder-Mead alone ([`search::nelder_mead`]): the earlier tuner, kept to measure
    /// the new one against.
    Simplex,
}

impl Optimizer {
    /// The names of the CLI's and `cosim.Study.tune`'s `optimizer`: `global`, `simplex`.
    pub fn parse(s: &str) -> Option<Optimizer> {
        match s {
            "global" => Some(Optimizer::Global),
            "simplex" => Some(Optimizer::Simplex),
            _ => None,
        }
    }

    /// In words, for the parameter sets' descriptions.
    pub fn describe(self) -> &'static str {
        match self {
            Optimizer::Global => "CMA-ES then Nelder-Mead",
            Optimizer::Simplex => "Nelder-Mead",
        }
    }

    /// Minimize `f` from `x0` with exactly `budget` evaluations, the global optimizer within
    /// `bounds` (the simplex alone, as before, unbounded); `seed` chooses the global phase's
    /// samples (the simplex has none).
    fn run(
        self,
        x0: &[f64],
        bounds: &search::Bounds,
        budget: usize,
        seed: u64,
        f: search::Objective,
        progress: search::Progress,
    ) -> search::Found {
        match self {
            Optimizer::Global => search::minimize(x0, bounds, budget, seed, f, progress),
            Optimizer::Simplex => search::nelder_mead(x0, budget, f, progress),
        }
    }
}

/// How one tuning searches: its optimizer, its budget (objective evaluations, exactly) and its
/// start point (see [`start_point`]; it also seeds the global phase).
#[derive(Clone, Copy, Debug)]
pub struct Plan {
    /// The optimizer of every stage.
    pub optimizer: Optimizer,
    /// Objective evaluations, spent exactly.
    pub budget: usize,
    /// The start point's number: 0 the hand-picked gains.
    pub start: usize,
}

/// The box the global optimizer searches: each gain within this factor of its hand-picked
/// start value, either way (two decades: wide enough for every tuned set of the map, narrow
/// enough that a gain the objective hardly sees, such as PID's Ki under the one-step delay,
/// cannot wander off by many decades along a flat valley).
pub const BOX_FACTOR: f64 = 100.0;

/// The box of [`BOX_FACTOR`] around the hand-picked start values of `gains`.
pub fn bounds(gains: &[Gain]) -> search::Bounds {
    (
        gains.iter().map(|g| g.start / BOX_FACTOR).collect(),
        gains.iter().map(|g| g.start * BOX_FACTOR).collect(),
    )
}

/// The default budget of `prr-study tune` and the re-tuned map: objective evaluations per
/// controller.
pub const BUDGET: usize = 1440;

/// The parameter set a controller of [`tune`] runs with.
pub fn parameter_set(controller: &str) -> &str {
    if controller == UNCOUPLED {
        crate::triangle::CLAIMED
    } else {
        controller
    }
}

/// Tune `controller` (the parameter set of that name, or [`UNCOUPLED`]) as `plan` says: its
/// optimizer, exactly its budget of objective evaluations, from its start point. The global
/// phase of stage s (0, or 1 for the synchronous law's coupled stage) is seeded with
/// 2 start + s: the same seeds for every controller.
pub fn tune(
    p: &Prepared,
    roles: &Roles,
    controller: &str,
    plan: &Plan,
    obj: &Objective,
    progress: &(dyn Fn(usize, f64) + Sync),
) -> Result<Tuned, SimError> {
    let budget = plan.budget;
    let comp = roles.controller.as_str();
    let axes = roles.axes;
    let set = parameter_set(controller);
    let base = gains(set).ok_or_else(|| {
        SimError::Setup(format!(
            "cannot tune '{controller}': the tunable controllers are {}, {UNCOUPLED}",
            CONTROLLERS.join(", ")
        ))
    })?;
    let x0 = start_point(&base, plan.start);
    // Fail early, with the message, if the set does not even run.
    evaluate(p, roles, set, &overrides(comp, axes, &base, &x0), obj)?;
    let run = |gs: &[Gain], fixed: &[(String, String, String)], x0: &[f64], budget, stage| {
        let f = |x: &[f64]| {
            let mut o = fixed.to_vec();
            o.extend(overrides(comp, axes, gs, x));
            let j = evaluate(p, roles, set, &o, obj).map_or(FAILED, |r| r.0);
            if j.is_finite() { j } else { FAILED }
        };
        let seed = 2 * plan.start as u64 + stage;
        plan.optimizer
            .run(x0, &bounds(gs), budget, seed, &f, progress)
    };
    let off = vec![
        (comp.to_string(), "beta".to_string(), "0.0".to_string()),
        (comp.to_string(), "Keps".to_string(), "0.0".to_string()),
    ];
    let with_coupling = || {
        let mut all = base.clone();
        all.extend(coupling_gains());
        all
    };
    if controller == UNCOUPLED {
        let (mut values, objective, evaluations) = run(&base, &off, &x0, budget, 0);
        values.extend([0.0, 0.0]);
        return Ok(Tuned {
            gains: with_coupling(),
            values,
            objective,
            evaluations,
            uncoupled_objective: Some(objective),
        });
    }
    if controller != crate::triangle::CLAIMED {
        let (values, objective, evaluations) = run(&base, &[], &x0, budget, 0);
        return Ok(Tuned {
            gains: base,
            values,
            objective,
            evaluations,
            uncoupled_objective: None,
        });
    }
    let (x1, j1, e1) = run(&base, &off, &x0, budget * 2 / 3, 0);
    let mut x0 = x1.clone();
    x0.extend(coupling_gains().iter().map(|g| g.start));
    let (x2, j2, e2) = run(&with_coupling(), &[], &x0, budget.saturating_sub(e1), 1);
    // Opening the coupling is kept only if it helps (the paper's strategy starts from the
    // uncoupled law); otherwise the uncoupled gains with beta = K_eps = 0 are the result.
    let (values, objective) = if j2 < j1 {
        (x2, j2)
    } else {
        let mut v = x1;
        v.extend([0.0, 0.0]);
        (v, j1)
    };
    Ok(Tuned {
        gains: with_coupling(),
        values,
        objective,
        evaluations: e1 + e2,
        uncoupled_objective: Some(j1),
    })
}

/// Co-simulate the tuned gains `t` of `controller` once more: J and the metrics of the first
/// ordering of `obj.delays` (the same numbers the tuner saw for its best point).
pub fn assess(
    p: &Prepared,
    roles: &Roles,
    controller: &str,
    t: &Tuned,
    obj: &Objective,
) -> Result<(f64, Option<Metrics>), SimError> {
    let o = overrides(&roles.controller, roles.axes, &t.gains, &t.values);
    evaluate(p, roles, parameter_set(controller), &o, obj)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delays_name_the_orderings() {
        assert_eq!(Delay::parse_list("none"), Some(vec![Delay::None]));
        assert_eq!(Delay::parse_list("one-step"), Some(vec![Delay::OneStep]));
        assert_eq!(
            Delay::parse_list("both"),
            Some(vec![Delay::None, Delay::OneStep])
        );
        assert_eq!(Delay::parse_list("jacobi"), None);
        assert_eq!(Delay::OneStep.method(), Method::Jacobi);
        assert_eq!(Delay::None.method(), Method::Ordered);
    }

    #[test]
    fn start_points_follow_one_rule() {
        let g = gains("synchronous").unwrap();
        let s0 = start_point(&g, 0);
        assert_eq!(s0, g.iter().map(|g| g.start).collect::<Vec<_>>());
        let (s1, s2) = (start_point(&g, 1), start_point(&g, 2));
        assert_eq!(s1, start_point(&g, 1), "reproducible");
        assert_ne!(s1, s2);
        for s in [&s1, &s2] {
            for (x, g) in s.iter().zip(&g) {
                let r = (x / g.start).ln().abs();
                assert!(r > 0.0 && r <= START_SPREAD, "{} scaled by e^{r}", g.name);
            }
        }
        // The same rule for every controller: the factor depends on (k, index) only.
        let p = gains("pid").unwrap();
        let f = |s: &[f64], g: &[Gain]| s[0] / g[0].start;
        assert_eq!(f(&start_point(&p, 1), &p), f(&s1, &g));
        assert_eq!(parameter_set(UNCOUPLED), "synchronous");
        assert_eq!(parameter_set("pid"), "pid");
    }

    #[test]
    fn overrides_expand_families() {
        let g = gains("pid").unwrap();
        let o = overrides("controller", 3, &g, &[1.0, 2.0, 3.0]);
        assert_eq!(o.len(), 9);
        assert_eq!(o[0], ("controller".into(), "Kp_1".into(), "1.0".into()));
        assert_eq!(o[8], ("controller".into(), "Kd_3".into(), "3.0".into()));
    }

    #[test]
    fn objective_penalizes_forces_near_the_limit() {
        let obj = Objective {
            tau_limit: 1000.0,
            stop: 0.7,
            step: 1e-3,
            delays: vec![Delay::None],
            fixed: Vec::new(),
        };
        let mut m = Metrics {
            max_x: 3e-4,
            max_y: 2e-4,
            ..Default::default()
        };
        m.peak_tau = vec![900.0, 100.0, 0.0];
        assert!((obj.score(&m) - 0.3).abs() < 1e-12);
        m.peak_tau[1] = 970.0;
        assert!((obj.score(&m) - 2.3).abs() < 1e-9, "{}", obj.score(&m));
    }
}
