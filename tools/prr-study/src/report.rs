//! `prr-study report`: the comparison as Markdown, generated (not typed): Table 2 on the demo plant
//! next to the paper's numbers, control effort, the figures, robustness over randomized plants
//! and the control experiment on a symmetric, undisturbed plant. Deterministic output (no
//! timings), so docs/study.md (and the README's Table 2) can be checked against it.
use std::path::Path;

use anyhow::{Context, Result};
use cosim::results::Results;
use cosim::system::{Options, Prepared};
use prr_study::metrics::{Metrics, paper_value};
use prr_study::sweep::{self, Share, Task};
use prr_study::triangle::{CLAIMED, CONTROLLERS, Roles};

fn run(
    p: &Prepared,
    set: &str,
    stop: f64,
    overrides: Vec<(String, String, String)>,
) -> Result<Results> {
    let system = p.system(Some(set))?;
    let opts = Options {
        stop,
        step: 1e-3,
        overrides,
        ..Options::default()
    };
    let mut sim = p.simulation(&system, opts)?;
    let (r, outcome) = sim.run_to_results();
    prr_study::triangle::completed(outcome).map_err(|e| anyhow::anyhow!("{set}: {e}"))?;
    Ok(r)
}

/// Rows of Table 2 where the claimed controller beats the better of the others (`m` in
/// [`CONTROLLERS`] order).
fn sync_wins(m: &[Metrics]) -> usize {
    let claimed = CONTROLLERS
        .iter()
        .position(|c| *c == CLAIMED)
        .expect("listed");
    let rows = m[claimed].table2_rows().len();
    (0..rows)
        .filter(|&r| {
            let v = |j: usize| m[j].table2_rows()[r].1;
            let best_other = (0..m.len())
                .filter(|j| *j != claimed)
                .map(v)
                .fold(f64::INFINITY, f64::min);
            v(claimed) < best_other
        })
        .count()
}

fn table(m: &[Metrics], with_paper: bool) -> String {
    let mut s = String::new();
    if with_paper {
        s.push_str("| maximum absolute error | adaptive | (paper) | PID | (paper) | synchronous | (paper) |\n|---|---|---|---|---|---|---|\n");
    } else {
        s.push_str(
            "| maximum absolute error | adaptive | PID | synchronous |\n|---|---|---|---|\n",
        );
    }
    let rows = m[0].table2_rows();
    for (row, (label, _)) in rows.iter().enumerate() {
        let v: Vec<f64> = m.iter().map(|x| x.table2_rows()[row].1).collect();
        let best = v.iter().cloned().fold(f64::INFINITY, f64::min);
        s.push_str(&format!("| {label} |"));
        for (j, x) in v.iter().enumerate() {
            let cell = if *x == best {
                format!(" **{x:.4}** |")
            } else {
                format!(" {x:.4} |")
            };
            s.push_str(&cell);
            if with_paper {
                match paper_value(row, j, rows.len()) {
                    Some(p) => s.push_str(&format!(" ({p:.4}) |")),
                    None => s.push_str(" (-) |"),
                }
            }
        }
        s.push('\n');
    }
    s
}

pub fn robustness_table(shares: &[Share], failed: usize) -> String {
    let mut s = String::from(
        "| quantity (Table 2 row) | synchronous beats the better of PID and adaptive | ratio synchronous / better other: median [25 %, 75 %] |\n|---|---|---|\n",
    );
    for sh in shares {
        s.push_str(&format!(
            "| {} | {} of {} plants ({:.0} %) | {:.3} [{:.3}, {:.3}] |\n",
            sh.label,
            sh.wins,
            sh.plants,
            100.0 * sh.wins as f64 / sh.plants.max(1) as f64,
            sh.median_ratio,
            sh.q25,
            sh.q75
        ));
    }
    if failed > 0 {
        s.push_str(&format!(
            "\n{failed} plants left out: a run stopped early (see the sweep CSV).\n"
        ));
    }
    s
}

/// The symmetric, undisturbed plant: equal friction and inertia on every axis, no load pulse.
fn symmetric_overrides(roles: &Roles) -> Vec<(String, String, String)> {
    let mut o = Vec::new();
    let mut put = |v: String, x: &str| o.push((roles.plant.clone(), v, x.to_string()));
    for i in 1..=roles.axes {
        put(format!("Fc_{i}"), "20.0");
        put(format!("b_{i}"), "20.0");
        put(format!("m_act_{i}"), "2.4");
        put(format!("m_slider_{i}"), "0.65");
    }
    put("dist_axis".into(), "0");
    o
}

/// Forces per axis as `a / b / c` [N, one decimal].
pub fn per_axis(v: &[f64]) -> String {
    v.iter()
        .map(|x| format!("{x:.1}"))
        .collect::<Vec<_>>()
        .join(" / ")
}

pub fn report(system: &Path, plants: usize, seed: u64, out_dir: &Path) -> Result<String> {
    let p = Prepared::open(system).with_context(|| format!("cannot open {}", system.display()))?;
    let stop = p
        .archive
        .system()
        .default_experiment
        .as_ref()
        .and_then(|d| d.stop_time)
        .unwrap_or(0.7);
    let roles = Roles::find(&p)?;

    // 1. The demo plant.
    let mut runs = Vec::new();
    let mut m = Vec::new();
    for set in CONTROLLERS {
        let r = run(&p, set, stop, vec![])?;
        r.write_csv(&out_dir.join(format!("{set}.csv")))?;
        m.push(Metrics::from_results(&r, &roles)?);
        runs.push((set, r));
    }
    let plot_runs: Vec<(&str, &Results)> = runs.iter().rev().map(|(s, r)| (*s, r)).collect();
    prr_study::plots::write_figures(&plot_runs, &roles, out_dir).context("writing the figures")?;

    // 2. Randomized plants.
    let base = sweep::PlantBase::from_system(&p, &roles)?;
    let mut tasks = Vec::new();
    for k in 0..plants {
        for set in CONTROLLERS {
            tasks.push(Task {
                sample: Some(k),
                set: set.to_string(),
                point: sweep::random_plant(&base, &roles.plant, seed, k as u64),
            });
        }
    }
    let rows = sweep::run(&p, &roles, tasks, stop, 1e-3, &|| {});
    sweep::write_csv(&rows, roles.axes, &out_dir.join("robustness.csv"))?;
    let (shares, failed) = sweep::robustness(&rows);

    // 3. The symmetric, undisturbed plant.
    let sym: Vec<Metrics> = CONTROLLERS
        .iter()
        .map(|set| {
            Ok(Metrics::from_results(
                &run(&p, set, stop, symmetric_overrides(&roles))?,
                &roles,
            )?)
        })
        .collect::<Result<_>>()?;

    let mut s = String::new();
    s.push_str(&format!(
        "Generated by `prr-study report {} --plants {plants} --seed {seed}` (run by `cargo xtask demo`), with the gains of `systems/*.ssv`.\n\n",
        system.display()
    ));
    s.push_str("### Table 2 on the demo plant (ours, the paper's experiment in parentheses; best of ours in bold)\n\n");
    s.push_str("The demo plant: PrrPlant's defaults (friction 15/20/25 N and N s/m, actuator masses 2.4/2.8/2.0 kg) and a 50 N load pulse on axis 2 from 0.20 s to 0.25 s (`systems/plant.ssv`).\n\n");
    s.push_str(&table(&m, true));
    s.push_str("\n### Control effort on the demo plant\n\n| controller | peak force per axis [N] | RMS force per axis [N] |\n|---|---|---|\n");
    for (set, x) in CONTROLLERS.iter().zip(&m) {
        s.push_str(&format!(
            "| {set} | {} | {} |\n",
            per_axis(&x.peak_tau),
            per_axis(&x.rms_tau)
        ));
    }
    s.push_str("\nFigures (the analogues of the paper's Fig. 3-7): `results/fig3_path.png`, `results/fig4_joint_trajectories.png`, `results/fig5_attitude_errors.png`, `results/fig6_joint_errors.png`, `results/fig7_sync_errors.png`.\n");
    s.push_str(&format!(
        "\n### Robustness over {} randomized plants\n\nFriction x U(0.7, 1.3) and actuator inertia x U(0.9, 1.1) per axis, the 50 N pulse on a random axis starting at U(0.05, 0.55) s; seed {seed}; every plant run with all three controllers (`results/robustness.csv`).\n\n",
        shares.first().map(|x| x.plants).unwrap_or(0)
    ));
    s.push_str(&robustness_table(&shares, failed));
    s.push_str("\n### Control experiment: symmetric, undisturbed plant\n\nEqual friction (20 N, 20 N s/m), actuator (2.4 kg) and slider (0.65 kg) on every axis, no load pulse.\n\n");
    s.push_str(&table(&sym, false));

    // 4. What the numbers say about the claim.
    let (k_demo, k_sym) = (sync_wins(&m), sync_wins(&sym));
    let shares_pct: Vec<f64> = shares
        .iter()
        .map(|x| 100.0 * x.wins as f64 / x.plants.max(1) as f64)
        .collect();
    let (lo, hi) = shares_pct
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let majority = shares_pct.iter().filter(|v| **v > 50.0).count();
    let n_rows = m[0].table2_rows().len();
    let verdict = if k_demo == n_rows && majority == n_rows {
        "On this plant the results support the paper's claim that the synchronous controller gives the smallest errors on every row."
    } else if k_demo > n_rows / 2 && majority > n_rows / 2 {
        "The results support the paper's claim only in part: the synchronous controller is better on most rows, not on all."
    } else {
        "The results do not support the paper's claim that the synchronous controller gives the smallest errors on every row of Table 2."
    };
    s.push_str(&format!(
        "\n**What this says about the paper's claim.** On the demo plant the synchronous controller has the smallest maximum error in {k_demo} of the {n_rows} rows of Table 2 (in the paper: 9 of 9). Over the randomized plants it beats the better of PID and adaptive control in {lo:.0} % to {hi:.0} % of the plants depending on the row (more than half of the plants in {majority} of {n_rows} rows). On the symmetric, undisturbed plant it has the smallest error in {k_sym} of {n_rows} rows. {verdict}\n"
    ));
    Ok(s)
}
