"""The simplex alone against the default tuner (CMA-ES then the simplex), on the worst conditions of the re-tuned map:
J per start point and controller with the simplex alone (``optimizer="simplex"``) and with
CMA-ES then the simplex (``optimizer="global"``, the default), the same budget and start points,
and the spread of J over the start points.

- Cases: ``CASES``, the five conditions whose J spread over the start points was largest in the
  map tuned with one CMA-ES run (population 4 times the default) then the simplex at 720
  evaluations (four under the one-step delay, no load without delay).
- Every tuning is ``cosim.Study.tune`` as in ``retuned_map.py`` (the same objective, conditions,
  start points and budget), one Dask task each.
- The rows of the optimizer that made ``results/retuned_map/tunes.csv`` (its ``run.json``) are
  compared with that file's, where its budget was the same: the same tunings, so the same J.

Writes ``<out>/tuner_spread/tunes.csv`` and prints the Markdown section (with ``--doc`` also
replaces it in that page).

    target/venv/bin/python tools/prr-study/tuner_spread.py --out-dir results --doc docs/study.md
"""

import argparse
import csv
import json
import os
import pathlib
import sys
import time

import cosim
import cosim.dask

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import retuned_map as rm  # noqa: E402
from sync_map import point, replace_section, shown  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
# (factor, level, delay): factor None is the demo plant.
CASES = [("load", 0.0, "one-step"), ("load", 200.0, "one-step"), ("enc", 0.0, "one-step"), ("enc", 1e-5, "one-step"),
         ("load", 0.0, "none")]
OPTIMIZERS = ["simplex", "global"]


def condition(factor, level):
    return dict(rm.DEMO) if factor is None else dict(rm.DEMO, **{factor: level})


def name(factor, level):
    return "demo plant" if factor is None else f"{rm.FACTORS[factor][0]} {shown(factor, level)}"


def jobs(study, budget):
    base = study.plant_base()
    out = []
    for case, (f, v, d) in enumerate(CASES):
        c = condition(f, v)
        fixed = point(study, base, dict(c, axis=rm.PULSE_AXIS))
        for opt in OPTIMIZERS:
            for ctrl in rm.CONTROLLERS:
                for s in range(rm.STARTS):
                    out.append(((case, opt, ctrl, s), dict(controller=ctrl, start=s, budget=budget, delay=d,
                                                          fixed=fixed, stop=rm.STOP, step=c["period"],
                                                          optimizer=opt)))
    return out


def spread(js):
    return (max(js) - min(js)) / min(js)


def map_rows(path):
    """J of the map's tunings by (factor label, level, delay, controller, start), if the file
    is there."""
    if not path.is_file():
        return {}
    return {(t["factor"], t["level"], t["delay"], t["controller"], int(t["start"])): float(t["objective"])
            for t in csv.DictReader(open(path)) if t["objective"]}


def markdown(rows, budget, seconds, where, same):
    j = {k: r["objective"] for k, r in rows.items()}
    s = [f"{len(rows)} tunings ({len(CASES)} conditions x {len(OPTIMIZERS)} optimizers x {len(rm.CONTROLLERS)} "
         f"controllers x {rm.STARTS} start points, {budget} evaluations each) in {seconds:.0f} s on Dask ({where}). "
         "J in mm per start point (0, 1, 2); spread: (max - min) / min over the start points.\n",
         "| condition | delay | controller | simplex alone: J | spread | CMA-ES then simplex: J | spread |",
         "|---|---|---|---|---|---|---|"]
    for case, (f, v, d) in enumerate(CASES):
        for ctrl in rm.CONTROLLERS:
            cells = []
            for opt in OPTIMIZERS:
                js = [j[(case, opt, ctrl, k)] for k in range(rm.STARTS)]
                cells += [" / ".join(f"{x:.3f}" for x in js), f"{spread(js) * 100:.0f} %"]
            s.append(f"| {name(f, v)} | {d} | {ctrl} | " + " | ".join(cells) + " |")
    s.append("")
    for opt in OPTIMIZERS:
        worst = [max(spread([j[(case, opt, c, k)] for k in range(rm.STARTS)]) for c in rm.CONTROLLERS)
                 for case in range(len(CASES))]
        s.append(f"- {opt}: the largest spread per condition "
                 + ", ".join(f"{w * 100:.0f} %" for w in worst) + ".")
    if same is not None:
        s.append(f"- The {same[0]} rows against the map's (`results/retuned_map/tunes.csv`): {same[1]} of {same[2]} the same J "
                 "to the last bit.")
    return "\n".join(s) + "\n"


def compare_with_map(rows, path, budget):
    """(optimizer, equal, compared): this run's rows of the map's optimizer against the map's
    rows of the same tunings, where the map (its run.json beside tunes.csv) had this budget;
    None otherwise."""
    run = path.parent / "run.json"
    if not run.is_file():
        return None
    made = json.loads(run.read_text())
    if made.get("budget") != budget:
        return None
    optimizer = made.get("optimizer", "simplex")  # a run.json from before the key: the simplex
    old = map_rows(path)
    n = eq = 0
    for (case, opt, ctrl, s), r in rows.items():
        f, v, d = CASES[case]
        key = ("demo plant", "", d, ctrl, s) if f is None else (rm.FACTORS[f][0], shown(f, v), d, ctrl, s)
        if opt == optimizer and key in old:
            n += 1
            eq += old[key] == r["objective"]
    return (optimizer, eq, n) if n else None


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--system", default=str(ROOT / "target" / "ssp" / "PrrTriangle.ssp"))
    p.add_argument("--out-dir", default="results")
    p.add_argument("--scheduler", help="tcp://host:port of a Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--budget", type=int, default=rm.BUDGET)
    p.add_argument("--map-rows", default=str(ROOT / "results" / "retuned_map" / "tunes.csv"),
                   help="the re-tuned map's tunes.csv (its rows compared, at the same budget)")
    p.add_argument("--doc", help="replace the tuner-spread section of this Markdown page (docs/study.md)")
    a = p.parse_args(argv)
    study = cosim.Study(a.system)
    js = jobs(study, a.budget)
    client, cluster = cosim.dask._client(a.scheduler, a.workers)
    where = a.scheduler or f"a LocalCluster of {a.workers} worker processes"
    try:
        t0 = time.perf_counter()
        results = cosim.dask.run_tunings(client, a.system, [j for _, j in js])
        seconds = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    failed = [(k, r) for (k, _), r in zip(js, results) if isinstance(r, str)]
    if failed:
        raise SystemExit(f"{len(failed)} tunings failed, the first: {failed[0]}")
    rows = {k: r for (k, _), r in zip(js, results)}
    d = pathlib.Path(a.out_dir) / "tuner_spread"
    d.mkdir(parents=True, exist_ok=True)
    with open(d / "tunes.csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["condition", "delay", "optimizer", "controller", "start", "objective", "evaluations", "seconds",
                    "gains"])
        for (case, opt, ctrl, s), r in rows.items():
            f, v, dl = CASES[case]
            gains = ";".join(f"{n}={g!r}" for n, g in r["gains"].items())
            w.writerow([name(f, v), dl, opt, ctrl, s, repr(r["objective"]), r["evaluations"], f"{r['seconds']:.3f}",
                        gains])
    text = markdown(rows, a.budget, seconds, where, compare_with_map(rows, pathlib.Path(a.map_rows), a.budget))
    print(text)
    if a.doc:
        replace_section(pathlib.Path(a.doc), text, "tuner-spread")
    return 0


if __name__ == "__main__":
    sys.exit(main())
