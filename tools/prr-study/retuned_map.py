"""Where does synchronization pay, with every controller re-tuned for every condition: the law
ratio (synchronous / better of PID and adaptive) and the coupling ratio (synchronous / its
uncoupled form, beta = K_eps = 0) over one factor at a time around the demo plant, each level
with and without a one-step delay.

- Conditions: the demo plant (1 ms, 50 N pulse on axis 2, friction asymmetry a = 0.25, 1.5 um
  encoder) and each other level of one factor: the sample period, the load force, the
  friction asymmetry, the encoder resolution (see ``FACTORS``). Each at zero delay (``cosim``'s
  ordered loop) and at a one-step delay (Jacobi), the delay being a factor of its own.
- Controllers: synchronous, uncoupled (the synchronous law without its coupling, tuned on its
  own), PID, adaptive.
- Each (condition, delay, controller) is tuned with ``prr-study tune``'s procedure (the same
  objective, optimizer and exact budget, through ``cosim.Study.tune``; the optimizer CMA-ES
  then Nelder-Mead, or ``--optimizer simplex``: Nelder-Mead alone, the earlier tuner)
  from ``STARTS`` start points:
  the hand-picked one and ``STARTS - 1`` by the same rule around it
  (``prr_study::tune::start_point``). Every tuning is one Dask task (a LocalCluster, or
  ``--scheduler``).
- The ratios are taken per start point (start k of one controller against start k of the
  others); a cell shows their median and range. A verdict holds only when every start point
  agrees; otherwise it is "undecided".

Writes ``<out>/retuned_map/tunes.csv`` (one row per tuning), ``ratios.csv`` (one row per
condition, delay and start point), ``table.csv`` (the heat maps' cells), ``figures.csv`` (the
error-bar figures' points) and, through ``prr-study heatmap`` and ``prr-study ratios``, the PNGs;
prints the Markdown section (with ``--doc`` also replaces it in that page).

    target/venv/bin/python tools/prr-study/retuned_map.py --out-dir results --doc docs/study.md
"""

import argparse
import csv
import json
import os
import pathlib
import sys
import time

import numpy as np

import cosim
import cosim.dask

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from sync_map import draw, point, replace_section, shown  # noqa: E402  (shared with the fixed-gain map)

ROOT = pathlib.Path(__file__).resolve().parents[2]
# The demo plant's level of each factor, and the levels tried one factor at a time.
DEMO = {"period": 1e-3, "load": 50.0, "asym": 0.25, "enc": 1.5e-6}
FACTORS = {
    "period": ("sample period [ms]", [0.25e-3, 0.5e-3, 1e-3, 2e-3]),
    "load": ("load force [N]", [0.0, 50.0, 200.0]),
    "asym": ("friction asymmetry a", [0.0, 0.25, 0.5]),
    "enc": ("encoder resolution [um]", [0.0, 1.5e-6, 1e-5]),
}
# The heat maps' column labels.
SHORT = {"period": "T = {} ms", "load": "F = {} N", "asym": "a = {}", "enc": "enc {} um"}
DELAYS = ["none", "one-step"]
DELAY_NAMES = {"none": "no delay", "one-step": "one-step delay"}
CONTROLLERS = ["synchronous", "uncoupled", "pid", "adaptive"]
STARTS = 3
# The optimizers of ``--optimizer`` in words (an earlier run.json without the key: the simplex).
OPTIMIZERS = {"global": "CMA-ES then Nelder-Mead", "simplex": "Nelder-Mead alone"}
BUDGET = 1440  # prr-study tune's default: objective evaluations per tuning
# The smoke test's design: one factor at two levels, both delays, a small budget.
SMOKE = {"factors": {"period": [1e-3, 2e-3]}, "budget": 12}
STOP = 0.7
PULSE_AXIS = 2
# Ratio metrics: the tuned gains' run, in mm (platform: the larger of X and Y) and the largest
# synchronization error of any axis.
METRICS = {"x": "X error", "y": "Y error", "platform": "platform error", "sync": "synchronization error"}
RATIOS = {"law": "synchronous / better of PID and adaptive", "coupling": "synchronous / uncoupled"}


def conditions(factors):
    """The demo plant, then each other level of each factor: [(factor, level, values)], the
    demo plant once with factor None."""
    out = [(None, None, dict(DEMO))]
    for f, levels in factors.items():
        out += [(f, v, dict(DEMO, **{f: v})) for v in levels if v != DEMO[f]]
    return out


def run(system, factors, budget, client, optimizer="global"):
    """Every tuning on the cluster: rows (condition index, delay, controller, start, result)."""
    study = cosim.Study(str(system))
    base = study.plant_base()
    conds = conditions(factors)
    jobs = []
    for k, (_, _, c) in enumerate(conds):
        fixed = point(study, base, dict(c, axis=PULSE_AXIS))
        for d in DELAYS:
            for ctrl in CONTROLLERS:
                for s in range(STARTS):
                    jobs.append((k, d, ctrl, s, dict(controller=ctrl, start=s, budget=budget, delay=d, fixed=fixed,
                                                     stop=STOP, step=c["period"], optimizer=optimizer)))
    # The longest first (the shortest sample period has the most steps): a balanced end.
    jobs.sort(key=lambda j: j[4]["step"])
    rows = []
    for (k, d, ctrl, s, _), r in zip(jobs, cosim.dask.run_tunings(client, system, [j[4] for j in jobs])):
        if isinstance(r, str):  # a tuning that failed as a whole: reported, the rest goes on
            print(f"warning: tuning {ctrl} start {s} ({d} delay) of condition {k} failed: {r}", file=sys.stderr)
            r = None
        rows.append((k, d, ctrl, s, record(study, r)))
    rows.sort(key=lambda r: (r[0], DELAYS.index(r[1]), CONTROLLERS.index(r[2]), r[3]))
    return study, conds, rows


def record(study, result):
    """A tuning's row: its J, budget, time and gains, and the errors of its assessed run (x, y
    and the platform error in mm, sync the largest synchronization error; None if it failed)."""
    if result is None:
        return None
    r = {k: result[k] for k in ("objective", "assessed", "uncoupled_objective", "evaluations", "cosimulations",
                                "seconds", "gains")}
    r["errors"] = None
    if result["metrics"] is not None:
        m = dict(zip(study.metric_names(), result["metrics"]))
        eps = [v for n, v in m.items() if n.startswith("max_eps_")]
        r["errors"] = {"x": m["max_x_mm"], "y": m["max_y_mm"], "sync": max(eps)}
    return r


def errors(r):
    """The ratio metrics of a row (None if its tuning or its assessed run failed)."""
    if r is None or r["errors"] is None:
        return None
    e = r["errors"]
    return dict(e, platform=max(e["x"], e["y"]))


def ratios(conds, rows):
    """Per (condition, delay, start): both ratios of every metric (NaN where a run failed)."""
    by = {(k, d, c, s): errors(r) for k, d, c, s, r in rows}
    out = []
    for k in range(len(conds)):
        for d in DELAYS:
            for s in range(STARTS):
                m = {c: by.get((k, d, c, s)) for c in CONTROLLERS}
                e = {"cond": k, "delay": d, "start": s}
                for metric in METRICS:
                    ok = all(m[c] is not None for c in CONTROLLERS)
                    sync = m["synchronous"][metric] if ok else np.nan
                    e[f"law_{metric}"] = sync / min(m["pid"][metric], m["adaptive"][metric]) if ok else np.nan
                    e[f"coupling_{metric}"] = sync / m["uncoupled"][metric] if ok else np.nan
                out.append(e)
    return out


def summary(entries, k, d, key):
    """Median, min and max over the start points of one ratio; NaN if any start failed."""
    v = np.array([e[key] for e in entries if e["cond"] == k and e["delay"] == d])
    if len(v) == 0 or not np.all(np.isfinite(v)):
        return np.nan, np.nan, np.nan
    return float(np.median(v)), float(v.min()), float(v.max())


# A tie: the ratio's whole range over the start points within 1/TIE..TIE. The band is the
# issue's target for the agreement of J over the start points (5 %), fixed before the map was
# run with the new tuner: a ratio closer to 1 than the start points agree is no verdict.
TIE = 1.05


def verdict(lo, hi, better, worse):
    if not (np.isfinite(lo) and np.isfinite(hi)):
        return "failed"
    if 1 / TIE <= lo and hi <= TIE:
        return "tie"
    return better if hi < 1 else worse if lo > 1 else "undecided"


def spread(rows, k, d):
    """The largest relative spread of J over the start points, over the controllers."""
    worst = 0.0
    for c in CONTROLLERS:
        j = [r["objective"] for kk, dd, cc, _, r in rows if (kk, dd, cc) == (k, d, c) and r is not None]
        if len(j) == STARTS:
            worst = max(worst, (max(j) - min(j)) / min(j))
    return worst


def label(conds, k):
    f, v, _ = conds[k]
    return ("demo plant", "") if f is None else (FACTORS[f][0], shown(f, v))


def factor_levels(conds, f):
    """The conditions of factor f in level order, the demo plant at its level."""
    ks = [(DEMO[f], 0)] + [(v, k) for k, (ff, v, _) in enumerate(conds) if ff == f]
    return sorted(ks)


TUNES_HEADER = ["factor", "level", "delay", "controller", "start", "objective", "assessed", "uncoupled_objective",
                "evaluations", "cosimulations", "seconds", "max_x_mm", "max_y_mm", "max_sync", "gains"]


def write_rows(conds, rows, path):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(TUNES_HEADER)
        for k, d, c, s, r in rows:
            f, v = label(conds, k)
            if r is None:
                w.writerow([f, v, d, c, s] + [""] * (len(TUNES_HEADER) - 5))
                continue
            e = r["errors"] or {}
            gains = ";".join(f"{n}={g!r}" for n, g in r["gains"].items())
            w.writerow([f, v, d, c, s, repr(r["objective"]), repr(r["assessed"]), repr(r["uncoupled_objective"]),
                        r["evaluations"], r["cosimulations"], f"{r['seconds']:.3f}", repr(e.get("x")),
                        repr(e.get("y")), repr(e.get("sync")), gains])


def read_rows(conds, path):
    """The rows of a tunes.csv that `write_rows` wrote for `conds`."""
    index = {label(conds, k): k for k in range(len(conds))}
    num = lambda t: None if t in ("", "None") else float(t)  # noqa: E731
    rows = []
    for t in csv.DictReader(open(path)):
        k = index[(t["factor"], t["level"])]
        r = None
        if t["objective"] != "":
            r = {"objective": num(t["objective"]), "assessed": num(t["assessed"]),
                 "uncoupled_objective": num(t["uncoupled_objective"]), "evaluations": int(t["evaluations"]),
                 "cosimulations": int(t["cosimulations"]), "seconds": float(t["seconds"]),
                 "gains": {n: float(g) for n, g in (x.split("=") for x in t["gains"].split(";"))},
                 "errors": None if t["max_x_mm"] == "None" else
                 {"x": num(t["max_x_mm"]), "y": num(t["max_y_mm"]), "sync": num(t["max_sync"])}}
        rows.append((k, t["delay"], t["controller"], int(t["start"]), r))
    return rows


def write_ratios(conds, entries, path):
    keys = [f"{r}_{m}" for r in RATIOS for m in METRICS]
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["factor", "level", "delay", "start"] + keys)
        for e in entries:
            w.writerow(list(label(conds, e["cond"])) + [e["delay"], e["start"]] + [repr(e[k]) for k in keys])


def heat_table(conds, entries):
    """The heat maps' cells: x the condition, y the delay, one map per ratio and metric."""
    lines = ["map,x_name,x_value,y_name,y_value,ratio,n"]
    for r in RATIOS:
        for m in ("platform", "sync"):
            for d in DELAYS:
                for k, (f, v, _) in enumerate(conds):
                    x = "demo" if f is None else SHORT[f].format(shown(f, v))
                    med, _, _ = summary(entries, k, d, f"{r}_{m}")
                    lines.append(f"{r}_{m}_retuned,condition,{x},delay,{d},{med!r},{STARTS}")
    return "\n".join(lines) + "\n"


def figure_table(conds, entries, factors):
    """The error-bar figures' points: one figure per factor and metric, x the factor's level."""
    lines = ["figure,x_name,x_value,series,median,lo,hi"]
    for f in factors:
        for m in ("platform", "sync"):
            for r in RATIOS:
                for d in DELAYS:
                    for v, k in factor_levels(conds, f):
                        med, lo, hi = summary(entries, k, d, f"{r}_{m}")
                        if np.isfinite(med):
                            lines.append(f"{f}_{m},{FACTORS[f][0]},{shown(f, v)},{r} ({DELAY_NAMES[d]}),"
                                         f"{med!r},{lo!r},{hi!r}")
    return "\n".join(lines) + "\n"


def share(law, coupling):
    """How much of the law's advantage (as a log ratio) the coupling accounts for."""
    if not (np.isfinite(law) and np.isfinite(coupling)) or law >= 1:
        return "-"
    return f"{round(np.log(coupling) / np.log(law) * 100) + 0:d} %"


def fmt(t):
    med, lo, hi = t
    return "-" if not np.isfinite(med) else f"{med:.2f} [{lo:.2f}-{hi:.2f}]"


def markdown(conds, rows, entries, factors, stats, figures):
    n_ok = sum(r is not None for *_, r in rows)
    s = [f"{len(rows)} tunings ({len(conds)} conditions x {len(DELAYS)} delays x {len(CONTROLLERS)} controllers "
         f"x {STARTS} start points, {stats['budget']} evaluations each, {OPTIMIZERS[stats.get('optimizer', 'simplex')]}; "
         f"{len(rows) - n_ok} failed): "
         f"{stats['cosims']} co-simulations in {stats['seconds']:.0f} s on Dask ({stats['where']}), "
         f"{stats['cosims'] / stats['seconds']:.0f} per second; the in-process sweep (`Study.run`) on the same mix of "
         f"sample periods, in the same run: {stats['inproc']:.0f} per second on {stats['threads']} threads.\n",
         "Each cell: median [range] over the start points of the ratio; a verdict only where every start point "
         "agrees. Law: synchronous / better of PID and adaptive; coupling: synchronous / uncoupled. "
         "Platform error = the larger of the X and Y errors. The coupling's share of the advantage: "
         "ln(coupling ratio) / ln(law ratio), of the medians, where the law ratio is below 1. J spread: the largest (max - min) / min of J over "
         "the start points, over the four controllers.\n",
         "| factor | level | delay | law ratio (platform) | verdict | coupling ratio (platform) | verdict | coupling's share | J spread |",
         "|---|---|---|---|---|---|---|---|---|"]
    for k in range(len(conds)):
        for d in DELAYS:
            f, v = label(conds, k)
            law, cpl = summary(entries, k, d, "law_platform"), summary(entries, k, d, "coupling_platform")
            s.append(f"| {f} | {v} | {d} | {fmt(law)} | {verdict(law[1], law[2], 'synchronous', 'PID/adaptive')} | "
                     f"{fmt(cpl)} | {verdict(cpl[1], cpl[2], 'coupling helps', 'coupling hurts')} | "
                     f"{share(law[0], cpl[0])} | {spread(rows, k, d) * 100:.0f} % |")
    s += ["", "The same ratios by metric (medians over the start points):\n",
          "| factor | level | delay | law X | law Y | law sync | coupling X | coupling Y | coupling sync |",
          "|---|---|---|---|---|---|---|---|---|"]
    for k in range(len(conds)):
        for d in DELAYS:
            f, v = label(conds, k)
            cells = [f"{summary(entries, k, d, f'{r}_{m}')[0]:.2f}" for r in RATIOS for m in ("x", "y", "sync")]
            s.append(f"| {f} | {v} | {d} | " + " | ".join(cells) + " |")
    s.append("")
    s += [f"![{p.stem}]({p})" for p in figures]
    return "\n".join(s) + "\n"


def in_process_rate(system, threads, factors):
    """Co-simulations per second of the in-process sweep on the map's mix of sample periods
    (each period as often as the map's conditions have it; every controller, the demo plant)."""
    study = cosim.Study(str(system))
    tasks = study.plan(cosim.Study.controllers(), [], 0, 1) * 8
    n, t0 = 0, time.perf_counter()
    for _, _, c in conditions(factors):
        study.run(tasks, STOP, c["period"], threads)
        n += len(tasks)
    return n / (time.perf_counter() - t0)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--system", default=str(ROOT / "target" / "ssp" / "PrrTriangle.ssp"))
    p.add_argument("--out-dir", default="results")
    p.add_argument("--scheduler", help="tcp://host:port of a Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--budget", type=int, help=f"objective evaluations per tuning (default {BUDGET}; smoke "
                                             f"{SMOKE['budget']})")
    p.add_argument("--optimizer", choices=["global", "simplex"], default="global",
                   help="CMA-ES then Nelder-Mead (default), or Nelder-Mead alone (to measure the default against)")
    p.add_argument("--smoke", action="store_true", help="one factor at two levels and a small budget (a test)")
    p.add_argument("--doc", help="replace the retuned-map section of this Markdown page (docs/study.md)")
    p.add_argument("--study-bin", default=str(ROOT / "target" / "release" / "prr-study"))
    p.add_argument("--from-rows", metavar="DIR", help="no tuning: redraw the table, figures and section from "
                                                       "DIR/tunes.csv and DIR/run.json of an earlier run")
    a = p.parse_args(argv)
    factors = SMOKE["factors"] if a.smoke else {f: v for f, (_, v) in FACTORS.items()}
    budget = a.budget or (SMOKE["budget"] if a.smoke else BUDGET)
    out = pathlib.Path(a.out_dir)
    d = out / "retuned_map"
    d.mkdir(parents=True, exist_ok=True)
    conds = conditions(factors)
    if a.from_rows:
        src = pathlib.Path(a.from_rows)
        missing = [f for f in ("tunes.csv", "run.json") if not (src / f).is_file()]
        if missing:
            raise SystemExit(f"--from-rows {src}: no {' or '.join(missing)} there (the retuned_map/ folder of an "
                             "earlier run, e.g. results/retuned_map)")
        rows, stats = read_rows(conds, src / "tunes.csv"), json.loads((src / "run.json").read_text())
    else:
        rows, stats = tune_all(a, factors, budget)
    write_rows(conds, rows, d / "tunes.csv")
    (d / "run.json").write_text(json.dumps(stats, indent=1) + "\n")
    entries = ratios(conds, rows)
    write_ratios(conds, entries, d / "ratios.csv")
    (d / "table.csv").write_text(heat_table(conds, entries))
    (d / "figures.csv").write_text(figure_table(conds, entries, factors))
    figures = draw(a.study_bin, "heatmap", d / "table.csv", out) + draw(a.study_bin, "ratios", d / "figures.csv", out)
    print(markdown(conds, rows, entries, factors, stats, figures))
    if a.doc:
        doc = pathlib.Path(a.doc)
        links = [pathlib.Path(os.path.relpath(f, doc.parent)) for f in figures]
        replace_section(doc, markdown(conds, rows, entries, factors, stats, links), "retuned-map")
    return 0


def tune_all(a, factors, budget):
    """Every tuning on the cluster, then the in-process sweep's rate: the rows and the run's
    numbers (kept in run.json)."""
    client, cluster = cosim.dask._client(a.scheduler, a.workers)
    where = a.scheduler or f"a LocalCluster of {a.workers} worker processes"
    try:
        t0 = time.perf_counter()
        _, _, rows = run(a.system, factors, budget, client, a.optimizer)
        seconds = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    stats = {"budget": budget, "optimizer": a.optimizer, "seconds": seconds, "where": where, "threads": a.workers,
             "cosims": sum(r["cosimulations"] for *_, r in rows if r is not None),
             "inproc": in_process_rate(a.system, a.workers, factors)}
    return rows, stats


if __name__ == "__main__":
    sys.exit(main())
