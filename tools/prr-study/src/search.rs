//! The optimizers of the tuner: minimizers of an objective over positive parameters, searched
//! in the logarithms of the parameters, that spend an exact number of evaluations (the
//! budget) and evaluate their candidate points in parallel batches (rayon).
//!
//! - [`nelder_mead`]: the local simplex alone (to measure the default against): from a start point
//!   in a plateau or a penalty basin it stays there.
//! - [`minimize`]: a global phase, CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial",
//!   2016, its default parameters) with restarts of growing population (IPOP-CMA-ES, Auger and
//!   Hansen 2005): the first run from the start point with a wide step [`GLOBAL_SIGMA`], each
//!   restart from a point drawn uniformly in the box, for [`GLOBAL_SHARE`] of the budget (whole
//!   generations, one batch each); then the simplex from the best point found, with the rest
//!   of the budget. Both phases draw their random numbers
//!   from one [`SplitMix64`] stream of a given seed: the same seed, the same result.
//!
//! A point that cannot be scored counts as one evaluation like any other: the caller's
//! objective gives it a finite penalty.

use crate::sweep::SplitMix64;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rayon::prelude::*;

/// The objective as the optimizers see it: a point (the parameters themselves, not their
/// logarithms) to a value.
pub type Objective<'a> = &'a (dyn Fn(&[f64]) -> f64 + Sync);
/// Called after each step with the evaluations spent and the best value so far.
pub type Progress<'a> = &'a (dyn Fn(usize, f64) + Sync);

/// What a minimizer returns: the best point, its value and the evaluations spent (the budget).
pub type Found = (Vec<f64>, f64, usize);

/// A box of positive parameters: the lower and the upper end of each coordinate.
pub type Bounds = (Vec<f64>, Vec<f64>);

/// The evaluations of one search in log space, counted against the budget, with the best point
/// seen.
struct Evaluations<'a> {
    f: Objective<'a>,
    budget: usize,
    spent: usize,
    best: (Vec<f64>, f64),
    /// The box in log space every point is projected into before it is evaluated, if any.
    bounds: Option<(Vec<f64>, Vec<f64>)>,
}

impl<'a> Evaluations<'a> {
    fn new(f: Objective<'a>, budget: usize, y0: Vec<f64>) -> Self {
        Self {
            f,
            budget,
            spent: 0,
            best: (y0, f64::INFINITY),
            bounds: None,
        }
    }

    /// `y` projected into the box (each coordinate clamped), or `y` itself without one.
    fn project(&self, mut y: Vec<f64>) -> Vec<f64> {
        if let Some((lo, hi)) = &self.bounds {
            for ((v, l), h) in y.iter_mut().zip(lo).zip(hi) {
                *v = v.clamp(*l, *h);
            }
        }
        y
    }

    fn left(&self) -> usize {
        self.budget - self.spent
    }

    /// Evaluate `ys` (log space) in parallel, as many as the budget leaves room for; `None`
    /// when it cut the batch short (the search ends then, the budget spent exactly).
    fn batch(&mut self, ys: Vec<Vec<f64>>) -> Option<Vec<(Vec<f64>, f64)>> {
        let full = ys.len() <= self.left();
        let ys: Vec<Vec<f64>> = ys
            .into_iter()
            .take(self.left())
            .map(|y| self.project(y))
            .collect();
        self.spent += ys.len();
        let f = self.f;
        let r: Vec<(Vec<f64>, f64)> = ys
            .into_par_iter()
            .map(|y| {
                let x: Vec<f64> = y.iter().map(|v| v.exp()).collect();
                let v = f(&x);
                (y, v)
            })
            .collect();
        for p in &r {
            if p.1 < self.best.1 {
                self.best = p.clone();
            }
        }
        full.then_some(r)
    }

    fn found(self) -> Found {
        let x = self.best.0.iter().map(|v| v.exp()).collect();
        (x, self.best.1, self.spent)
    }
}

/// Nelder-Mead on `f` from `x0` (in the logarithm of every coordinate; the first simplex
/// scales each coordinate by e^0.5), candidate points evaluated in parallel batches, until
/// `budget` evaluations are spent. Returns the best point, its value and the evaluations spent.
pub fn nelder_mead(x0: &[f64], budget: usize, f: Objective, progress: Progress) -> Found {
    let y0: Vec<f64> = x0.iter().map(|v| v.ln()).collect();
    let mut e = Evaluations::new(f, budget, y0.clone());
    simplex(&mut e, y0, None, SIMPLEX_STEP, 0, progress);
    e.found()
}

/// The first simplex's step in ln of each coordinate (x1.65) when the simplex runs alone.
pub const SIMPLEX_STEP: f64 = 0.5;

/// The simplex from `y0` (its value `v0` if known), the first simplex `y0` plus `step` along
/// each axis; until the budget of `e` is spent. `offset`: evaluations spent before (progress).
fn simplex(
    e: &mut Evaluations,
    y0: Vec<f64>,
    v0: Option<f64>,
    step: f64,
    offset: usize,
    progress: Progress,
) {
    let n = y0.len();
    let mut init = Vec::new();
    if v0.is_none() {
        init.push(y0.clone());
    }
    for i in 0..n {
        let mut y = y0.clone();
        y[i] += step;
        init.push(y);
    }
    let Some(mut s) = e.batch(init) else {
        return;
    };
    if let Some(v) = v0 {
        s.insert(0, (y0, v));
    }
    let (alpha, gamma, rho, sigma) = (1.0, 2.0, 0.5, 0.5);
    while e.left() > 0 {
        s.sort_by(|a, b| a.1.total_cmp(&b.1));
        progress(offset + e.spent, s[0].1);
        let worst = s[n].clone();
        let centroid: Vec<f64> = (0..n)
            .map(|j| s[..n].iter().map(|p| p.0[j]).sum::<f64>() / n as f64)
            .collect();
        let along = |t: f64| {
            centroid
                .iter()
                .zip(&worst.0)
                .map(|(c, w)| c + t * (c - w))
                .collect::<Vec<f64>>()
        };
        // Reflection and expansion together (two cores): one extra evaluation per iteration.
        let Some(re) = e.batch(vec![along(alpha), along(gamma)]) else {
            return;
        };
        let (r, x) = (&re[0], &re[1]);
        if r.1 < s[0].1 {
            s[n] = if x.1 < r.1 { x.clone() } else { r.clone() };
        } else if r.1 < s[n - 1].1 {
            s[n] = r.clone();
        } else {
            let c = if r.1 < worst.1 {
                along(rho * alpha)
            } else {
                along(-rho)
            };
            let Some(mut c) = e.batch(vec![c]) else {
                return;
            };
            let c = c.remove(0);
            if c.1 < worst.1.min(r.1) {
                s[n] = c;
            } else {
                // Shrink towards the best point.
                let b = s[0].0.clone();
                let ys: Vec<Vec<f64>> = s[1..]
                    .iter()
                    .map(|p| {
                        b.iter()
                            .zip(&p.0)
                            .map(|(b, y)| b + sigma * (y - b))
                            .collect()
                    })
                    .collect();
                let Some(shrunk) = e.batch(ys) else {
                    return;
                };
                for (k, p) in shrunk.into_iter().enumerate() {
                    s[k + 1] = p;
                }
            }
        }
    }
}

/// The global phase's initial step size in ln of each coordinate: one standard deviation
/// scales a gain by e^1.5 (x4.5), so the first generations reach gains 20 times smaller or
/// larger than the start point's, well past the spread of the start points (e^0.5) and out of
/// a force-limit basin around any of them.
pub const GLOBAL_SIGMA: f64 = 1.5;

/// The share of a search's budget the global phase may spend (in whole generations).
pub const GLOBAL_SHARE: f64 = 0.75;

/// The first run's population: this many times the tutorial's default 4 + 3 ln n (14 for
/// PID's 3 gains, 18 for the synchronous law's 6); each restart doubles it (IPOP). A larger
/// population is CMA-ES's own remedy for a rugged objective (Hansen and Kern 2004). Measured
/// on the five conditions of the map with the largest spreads of J over the start points
/// (docs/study.md, "The tuner from every start point"), at 1440 evaluations: the largest
/// spread per condition 28, 27, 3, 8 and 9 % with 2 (restarts), 4, 41, 5, 9 and 18 % with 1;
/// with one run of 4 times the default at 720 evaluations (the tuner before) 56, 39, 31, 18
/// and 17 %.
pub const POPULATION_FACTOR: usize = 2;

/// The simplex's first step after the global phase: the phase's final step size (its largest
/// axis), within these bounds.
const POLISH_STEP: (f64, f64) = (0.02, SIMPLEX_STEP);

/// CMA-ES, then the simplex from its best point, within `bounds` (every point projected into
/// the box before it is evaluated): see the [module](self). `budget` evaluations exactly,
/// whatever the dimension; `seed` chooses the random samples.
pub fn minimize(
    x0: &[f64],
    bounds: &Bounds,
    budget: usize,
    seed: u64,
    f: Objective,
    progress: Progress,
) -> Found {
    let mut e = Evaluations::new(f, budget, Vec::new());
    let ln = |v: &[f64]| v.iter().map(|v| v.ln()).collect::<Vec<f64>>();
    e.bounds = Some((ln(&bounds.0), ln(&bounds.1)));
    let y0 = e.project(ln(x0));
    e.best.0 = y0.clone();
    let global = (budget as f64 * GLOBAL_SHARE) as usize;
    let mut rng = SplitMix64::from_state(seed);
    let step = cma_es(&mut e, &y0, global, &mut rng, progress);
    let (yb, vb) = e.best.clone();
    let v0 = vb.is_finite().then_some(vb);
    let step = step.clamp(POLISH_STEP.0, POLISH_STEP.1);
    simplex(&mut e, yb, v0, step, 0, progress);
    e.found()
}

/// CMA-ES's strategy parameters for dimension n (the tutorial's defaults, table 1).
struct Strategy {
    lambda: usize,
    weights: Vec<f64>,
    mueff: f64,
    cc: f64,
    cs: f64,
    c1: f64,
    cmu: f64,
    damps: f64,
    chi_n: f64,
}

impl Strategy {
    /// The defaults for dimension `n`, the population `factor` times the default.
    fn new(n: usize, factor: usize) -> Self {
        let nf = n as f64;
        let lambda = (4 + (3.0 * nf.ln()).floor() as usize) * factor;
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let sum: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / sum).collect();
        let mueff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = 2.0 / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(2.0 * (mueff - 2.0 + 1.0 / mueff) / ((nf + 2.0).powi(2) + mueff));
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        Self {
            lambda,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
        }
    }
}

/// The search distribution N(m, sigma^2 C), C = B diag(d)^2 B^T.
struct Distribution {
    m: DVector<f64>,
    sigma: f64,
    c: DMatrix<f64>,
    b: DMatrix<f64>,
    d: DVector<f64>,
    pc: DVector<f64>,
    ps: DVector<f64>,
}

impl Distribution {
    fn new(y0: &[f64], sigma: f64) -> Self {
        let n = y0.len();
        Self {
            m: DVector::from_column_slice(y0),
            sigma,
            c: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            pc: DVector::zeros(n),
            ps: DVector::zeros(n),
        }
    }

    /// One sample: m + sigma B (d .* z), z standard normal.
    fn sample(&self, rng: &mut SplitMix64) -> Vec<f64> {
        let z = DVector::from_fn(self.m.len(), |_, _| rng.normal());
        let y = &self.b * self.d.component_mul(&z);
        (&self.m + y * self.sigma).iter().copied().collect()
    }

    /// The update from a generation ranked best first (the tutorial's eq. 39-47), generation
    /// number `g` (from 1).
    fn update(&mut self, s: &Strategy, ranked: &[Vec<f64>], g: i32) {
        let n = self.m.len();
        let old = self.m.clone();
        let steps: Vec<DVector<f64>> = ranked
            .iter()
            .take(s.weights.len())
            .map(|y| (DVector::from_column_slice(y) - &old) / self.sigma)
            .collect();
        let yw = steps
            .iter()
            .zip(&s.weights)
            .fold(DVector::zeros(n), |acc, (y, w)| acc + y * *w);
        self.m = &old + &yw * self.sigma;
        // C^(-1/2) yw = B diag(1/d) B^T yw.
        let inv = &self.b * (self.b.transpose() * &yw).component_div(&self.d);
        self.ps = &self.ps * (1.0 - s.cs) + inv * (s.cs * (2.0 - s.cs) * s.mueff).sqrt();
        let ps_norm = self.ps.norm();
        let hsig = ps_norm / (1.0 - (1.0 - s.cs).powi(2 * g)).sqrt() / s.chi_n
            < 1.4 + 2.0 / (n as f64 + 1.0);
        let h = if hsig { 1.0 } else { 0.0 };
        self.pc = &self.pc * (1.0 - s.cc) + &yw * (h * (s.cc * (2.0 - s.cc) * s.mueff).sqrt());
        let rank_mu = steps
            .iter()
            .zip(&s.weights)
            .fold(DMatrix::zeros(n, n), |acc, (y, w)| {
                acc + y * y.transpose() * *w
            });
        let rank_one = &self.pc * self.pc.transpose();
        let keep = 1.0 - s.c1 - s.cmu + (1.0 - h) * s.c1 * s.cc * (2.0 - s.cc);
        self.c = &self.c * keep + rank_one * s.c1 + rank_mu * s.cmu;
        self.sigma *= ((s.cs / s.damps) * (ps_norm / s.chi_n - 1.0)).exp();
        self.decompose();
    }

    /// B and d of C (C made exactly symmetric first; eigenvalues kept positive).
    fn decompose(&mut self) {
        self.c = (&self.c + self.c.transpose()) * 0.5;
        let eig = SymmetricEigen::new(self.c.clone());
        self.b = eig.eigenvectors;
        self.d = eig.eigenvalues.map(|l| l.max(1e-20).sqrt());
    }

    /// The step size of the largest axis: sigma times the largest d.
    fn largest_step(&self) -> f64 {
        self.sigma * self.d.max()
    }
}

/// A run of the global phase ends when its largest step (ln of a gain) falls below this: the
/// gains move by less than 1 % and the simplex takes over.
const TOL_STEP: f64 = 0.01;

/// A run also ends when its best value has improved by less than this share over the last
/// 10 + 30 n / lambda generations (the tutorial's TolHistFun length): a rugged plateau.
const STALL_GAIN: f64 = 1e-3;

/// CMA-ES with restarts (IPOP-CMA-ES, Auger and Hansen 2005): the first run from `y0` with
/// step [`GLOBAL_SIGMA`] and [`POPULATION_FACTOR`] times the default population; when a run
/// has converged ([`TOL_STEP`]) or stalls ([`STALL_GAIN`]), the next starts from a point drawn
/// uniformly in the box (from `y0` without one) with twice the population, until `share`
/// evaluations are spent (whole generations; each generation one batch). Returns the final
/// step size of the largest axis of the run that found the best point ([`GLOBAL_SIGMA`] if
/// none ran).
fn cma_es(
    e: &mut Evaluations,
    y0: &[f64],
    share: usize,
    rng: &mut SplitMix64,
    progress: Progress,
) -> f64 {
    let stop = e.spent + share.min(e.left());
    let mut factor = POPULATION_FACTOR;
    let mut mean = y0.to_vec();
    let mut best_step = GLOBAL_SIGMA;
    loop {
        let s = Strategy::new(y0.len(), factor);
        if e.spent + s.lambda > stop {
            break;
        }
        let before = e.best.1;
        let step = cma_run(e, &s, &mean, stop, rng, progress);
        if e.best.1 < before {
            best_step = step;
        }
        factor *= 2;
        mean = match &e.bounds {
            Some((lo, hi)) => lo
                .iter()
                .zip(hi)
                .map(|(l, h)| rng.uniform(*l, *h))
                .collect(),
            _ => y0.to_vec(),
        };
    }
    best_step
}

/// One CMA-ES run from `y0` with strategy `s`, until it converges, stalls or the next
/// generation would pass `stop` evaluations. Returns its final step of the largest axis.
fn cma_run(
    e: &mut Evaluations,
    s: &Strategy,
    y0: &[f64],
    stop: usize,
    rng: &mut SplitMix64,
    progress: Progress,
) -> f64 {
    let mut dist = Distribution::new(y0, GLOBAL_SIGMA);
    let n = y0.len();
    let window = 10 + (30 * n).div_ceil(s.lambda);
    let mut history: Vec<f64> = Vec::new();
    let mut g = 0;
    while e.spent + s.lambda <= stop {
        let ys: Vec<Vec<f64>> = (0..s.lambda).map(|_| dist.sample(rng)).collect();
        let Some(mut r) = e.batch(ys) else {
            break;
        };
        r.sort_by(|a, b| a.1.total_cmp(&b.1));
        g += 1;
        let run_best = history.last().map_or(r[0].1, |b: &f64| b.min(r[0].1));
        history.push(run_best);
        let ranked: Vec<Vec<f64>> = r.into_iter().map(|p| p.0).collect();
        dist.update(s, &ranked, g);
        progress(e.spent, e.best.1);
        let stalled = history.len() > window
            && history[history.len() - 1 - window] - run_best
                <= STALL_GAIN * history[history.len() - 1 - window].abs();
        if dist.largest_step() < TOL_STEP || stalled {
            break;
        }
    }
    dist.largest_step()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    /// A box that does not bind: 1e-9..1e9 on each of `n` coordinates.
    fn wide(n: usize) -> Bounds {
        (vec![1e-9; n], vec![1e9; n])
    }

    #[test]
    fn every_point_evaluated_lies_in_the_box_and_a_minimum_outside_ends_on_its_edge() {
        // The bowl's minimum (3, 0.02, 500) lies outside the box in its second coordinate.
        let b: Bounds = (vec![0.5, 0.1, 100.0], vec![10.0, 1.0, 1000.0]);
        let inside = std::sync::atomic::AtomicBool::new(true);
        let f = |x: &[f64]| {
            // exp(ln x) within a rounding of x.
            let ok = x
                .iter()
                .zip(&b.0)
                .zip(&b.1)
                .all(|((x, l), h)| l * (1.0 - 1e-12) <= *x && *x <= h * (1.0 + 1e-12));
            if !ok {
                inside.store(false, Ordering::Relaxed);
            }
            bowl([3.0, 0.02, 500.0])(x)
        };
        // A start point outside the box too: it is projected before it is evaluated.
        let (x, _, spent) = minimize(&[20.0, 0.5, 50.0], &b, 300, 5, &f, &|_, _| {});
        assert_eq!(spent, 300);
        assert!(
            inside.load(Ordering::Relaxed),
            "a point outside the box was evaluated"
        );
        assert!((x[1] / 0.1 - 1.0).abs() < 1e-9, "{x:?}");
    }

    /// A skewed quadratic in log space with its minimum (0) at `c`.
    fn bowl(c: [f64; 3]) -> impl Fn(&[f64]) -> f64 + Sync {
        move |x: &[f64]| {
            let d: Vec<f64> = x.iter().zip(&c).map(|(x, c)| (x / c).ln()).collect();
            d[0] * d[0] + 4.0 * d[1] * d[1] + 0.5 * d[2] * d[2] + d[0] * d[1]
        }
    }

    #[test]
    fn nelder_mead_finds_the_minimum_of_a_skewed_quadratic_in_log_space() {
        let c = [3.0, 0.02, 500.0];
        let (x, v, evals) = nelder_mead(&[1.0, 1.0, 1.0], 400, &bowl(c), &|_, _| {});
        assert_eq!(evals, 400, "exactly the budget");
        assert!(v < 1e-8, "{v}");
        for (x, c) in x.iter().zip(&c) {
            assert!((x / c - 1.0).abs() < 1e-3, "{x} vs {c}");
        }
    }

    #[test]
    fn minimize_finds_the_minimum_of_a_skewed_quadratic_in_log_space() {
        let c = [3.0, 0.02, 500.0];
        // Three quarters of the budget go to CMA-ES: twice the simplex's budget above.
        let (x, v, evals) = minimize(&[1.0, 1.0, 1.0], &wide(3), 800, 7, &bowl(c), &|_, _| {});
        assert_eq!(evals, 800, "exactly the budget");
        assert!(v < 1e-8, "{v}");
        for (x, c) in x.iter().zip(&c) {
            assert!((x / c - 1.0).abs() < 1e-3, "{x} vs {c}");
        }
    }

    #[test]
    fn every_budget_is_spent_exactly_whatever_the_dimension() {
        for n in [1, 3, 6, 8] {
            for budget in [1, 5, 12, 13, 50, 97, 240, 401] {
                let calls = AtomicUsize::new(0);
                let f = |x: &[f64]| {
                    calls.fetch_add(1, Ordering::Relaxed);
                    x.iter().map(|x| x.ln().powi(2)).sum::<f64>()
                };
                let x0 = vec![2.0; n];
                let (_, _, spent) = minimize(&x0, &wide(n), budget, 1, &f, &|_, _| {});
                assert_eq!(
                    (spent, calls.load(Ordering::Relaxed)),
                    (budget, budget),
                    "{n} {budget}"
                );
                calls.store(0, Ordering::Relaxed);
                let (_, _, spent) = nelder_mead(&x0, budget, &f, &|_, _| {});
                assert_eq!(
                    (spent, calls.load(Ordering::Relaxed)),
                    (budget, budget),
                    "{n} {budget}"
                );
            }
        }
    }

    #[test]
    fn the_same_seed_gives_the_same_result_and_another_seed_another_path() {
        let f = trap;
        let x0 = [1.0; 6];
        let a = minimize(&x0, &wide(6), 200, 3, &f, &|_, _| {});
        let b = minimize(&x0, &wide(6), 200, 3, &f, &|_, _| {});
        let c = minimize(&x0, &wide(6), 200, 4, &f, &|_, _| {});
        assert_eq!(a.0, b.0);
        assert_eq!(a.1.to_bits(), b.1.to_bits());
        assert_ne!(a.0, c.0);
    }

    /// A force-limit trap in 6 gains, shaped like the tuner's objective under the one-step
    /// delay: with gains too high (the mean of ln x above -0.2) the force saturates, the
    /// penalty is its ceiling (5) and the error (0.40-0.45) grows slightly as the gains fall (a
    /// limit cycle that stiffer gains ride better), so every step out of the basin looks worse;
    /// below, the penalty ramps down to 0 over 0.1 in the mean of ln x and the error is a bowl
    /// with its minimum 0.4 at ln x = -0.8 on every axis.
    fn trap(x: &[f64]) -> f64 {
        let y: Vec<f64> = x.iter().map(|v| v.ln()).collect();
        let mean = y.iter().sum::<f64>() / y.len() as f64;
        if mean > -0.2 {
            return 5.0 + 0.4 + 0.05 * (-(mean + 0.2)).exp();
        }
        let error = 0.4 + 0.1 * y.iter().map(|y| (y + 0.8).powi(2)).sum::<f64>();
        error + (50.0 * (mean + 0.3)).clamp(0.0, 5.0)
    }

    #[test]
    fn the_simplex_stays_in_the_force_limit_trap_and_minimize_escapes_from_every_start() {
        // Start points: the trap's inside (ln x = 0) and two more by the tuner's rule.
        let starts: Vec<Vec<f64>> = (0..3)
            .map(|k| {
                (0..6)
                    .map(|i| {
                        let u = SplitMix64::from_state((k as u64) << 32 | i).uniform(0.0, 1.0)
                            * 2.0
                            - 1.0;
                        (0.3 * u).exp()
                    })
                    .collect()
            })
            .collect();
        let mut found = Vec::new();
        for (k, x0) in starts.iter().enumerate() {
            assert!(trap(x0) > 5.0, "start {k} lies in the trap");
            let (_, v, _) = nelder_mead(x0, 720, &trap, &|_, _| {});
            assert!(v > 5.0, "the simplex from start {k} left the trap: {v}");
            // The tuner's budget (crate::tune::BUDGET).
            let (x, v, spent) = minimize(x0, &wide(6), 720, k as u64, &trap, &|_, _| {});
            assert_eq!(spent, 720);
            assert!(v < 0.41, "minimize from start {k}: {v} at {x:?}");
            found.push(v);
        }
        let (lo, hi) = found
            .iter()
            .fold((f64::MAX, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
        assert!((hi - lo) / lo < 0.01, "{found:?}");
    }

    #[test]
    fn a_stalled_run_restarts_with_twice_the_population_until_the_share_is_spent() {
        // On a flat objective every run stalls after its window: the generations' sizes
        // (the progress calls' steps) are 14 (2 x (4 + 3 ln 3 rounded down)), then 28, then 56.
        let spent = std::sync::Mutex::new(Vec::new());
        let progress = |n: usize, _: f64| spent.lock().unwrap().push(n);
        let b: Bounds = (vec![0.1; 3], vec![10.0; 3]);
        let (_, _, total) = minimize(&[1.0; 3], &b, 1440, 9, &|_: &[f64]| 1.0, &progress);
        assert_eq!(total, 1440);
        let marks = spent.into_inner().unwrap();
        let mut sizes: Vec<usize> = marks.windows(2).map(|w| w[1] - w[0]).collect();
        sizes.insert(0, marks[0]);
        let global: Vec<usize> = sizes
            .iter()
            .copied()
            .take_while(|&s| s % 14 == 0 && s >= 14)
            .collect();
        let runs: Vec<usize> = global.chunk_by(|a, b| a == b).map(|c| c[0]).collect();
        assert!(runs.starts_with(&[14, 28, 56]), "{sizes:?}");
        // The window of the first run: 10 + 30 * 3 / 14 rounded up = 17 generations after the
        // first, so 18 generations of 14 before the first restart.
        assert_eq!(
            global.iter().take_while(|&&s| s == 14).count(),
            18,
            "{sizes:?}"
        );
    }

    #[test]
    fn split_mix_is_uniform_and_normal_in_its_moments() {
        let mut r = SplitMix64::from_state(11);
        let u: Vec<f64> = (0..20000).map(|_| r.uniform(0.0, 1.0)).collect();
        let z: Vec<f64> = (0..20000).map(|_| r.normal()).collect();
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        assert!(u.iter().all(|u| (0.0..1.0).contains(u)));
        assert!((mean(&u) - 0.5).abs() < 0.01);
        assert!(mean(&z).abs() < 0.02);
        let var = z.iter().map(|z| z * z).sum::<f64>() / z.len() as f64;
        assert!((var - 1.0).abs() < 0.03, "{var}");
    }
}
