"""Where does synchronization pay? The ratio synchronous / better of PID and adaptive control
(platform position error, synchronization error) over four factors of the triangle:

- the load disturbance (the 50 ms pulse's force, on each axis in turn),
- the friction asymmetry between the axes a: Fc_i = mean(Fc) (1 + a s_i), b_i likewise, with
  s = -1, 0, +1 (the demo plant, 15/20/25, is a = 0.25),
- the encoder resolution (0: exact),
- the controller's sample period (the communication step),

every controller with its gains from systems/*.ssv (all tuned by `prr-study tune`, the same
objective and budget), all runs on Dask (a LocalCluster, or --scheduler). Writes the rows
(one sweep CSV per sample period), the table of the maps and, through `prr-study heatmap`, the
PNG heat maps; prints the Markdown section (and with --doc replaces it in that page, the
figure links made relative to it).

    target/venv/bin/python tools/prr-study/sync_map.py --out-dir results --doc docs/study.md
"""

import argparse
import itertools
import os
import pathlib
import subprocess
import sys
import time

import numpy as np

import cosim
import cosim.dask

ROOT = pathlib.Path(__file__).resolve().parents[2]
FACTORS = {
    "load": ("load force [N]", [0.0, 25.0, 50.0, 100.0, 200.0]),
    "asym": ("friction asymmetry a", [0.0, 0.125, 0.25, 0.375, 0.5]),
    "enc": ("encoder resolution [um]", [0.0, 1.5e-6, 5e-6, 1e-5]),
    "period": ("sample period [ms]", [0.25e-3, 0.5e-3, 1e-3, 2e-3]),
}
# Two levels per factor, one of them the demo plant's (50 N on axis 2, a = 0.25, 1.5 um, 1 ms).
SMOKE = {"load": [0.0, 50.0], "asym": [0.25, 0.5], "enc": [1.5e-6, 1e-5], "period": [0.5e-3, 1e-3]}
# The maps: (x factor, y factor), the cells pooled over the other factors' levels, except the
# sample period, which is held at the one the gains were tuned at where it is not on an axis.
MAPS = [("load", "asym"), ("enc", "period")]
TUNED_PERIOD = 1e-3
METRICS = {"position": "platform position error", "sync": "synchronization error"}
STOP = 0.7


def shown(factor, v):
    if factor == "enc":
        return f"{v * 1e6:g}"
    if factor == "period":
        return f"{v * 1e3:g}"
    return f"{v:g}"


def conditions(levels, axes):
    """Every combination of the levels but the period, each with every disturbed axis."""
    names = ["load", "asym", "enc"]
    return [dict(zip(names + ["axis"], c)) for c in itertools.product(*(levels[n] for n in names), axes)]


def point(study, base, c):
    plant = study.plant
    n = len(base["Fc"])
    s = np.linspace(-1.0, 1.0, n)
    p = [(plant, "dist_force", repr(float(c["load"]))), (plant, "dist_axis", str(c["axis"]))]
    for stem in ("Fc", "b"):
        mean = float(np.mean(base[stem]))
        p += [(plant, f"{stem}_{i + 1}", repr(float(mean * (1.0 + c["asym"] * s[i])))) for i in range(n)]
    p.append((plant, "enc_res", repr(float(c["enc"]))))
    return p


def run(system, levels, axes, out_dir, client, chunk):
    study = cosim.Study(str(system))
    base = study.plant_base()
    conds = conditions(levels, axes)
    sets = cosim.Study.controllers()
    rows_by_period = {}
    for period in levels["period"]:
        tasks = [(k, s, point(study, base, c)) for k, c in enumerate(conds) for s in sets]
        rows, errors = cosim.dask.run_tasks(client, system, tasks, STOP, period, chunk)
        for i, e in errors:
            print(f"warning: task {i} (period {period}): {e}", file=sys.stderr)
        study.write_csv(rows, str(out_dir / "sync_map" / f"rows_T{shown('period', period)}ms.csv"))
        rows_by_period[period] = rows
    return study, conds, rows_by_period


def ratios(study, conds, rows_by_period):
    """Per (condition, period): the two ratios, NaN where a run of the condition failed."""
    names = study.header([])[2:-1]
    col = {n: i for i, n in enumerate(names)}
    eps = [i for n, i in col.items() if n.startswith("max_eps_")]
    out = []
    for period, rows in rows_by_period.items():
        by = {}
        for sample, s, _, m, _ in rows:
            if m is None:
                by.setdefault(sample, {})[s] = None
                continue
            pos = max(m[col["max_x_mm"]], m[col["max_y_mm"]])
            by.setdefault(sample, {})[s] = (pos, max(m[i] for i in eps))
        for k, c in enumerate(conds):
            r = by.get(k, {})
            ok = all(r.get(s) is not None for s in cosim.Study.controllers())
            entry = dict(c, period=period)
            for j, metric in enumerate(METRICS):
                if ok:
                    other = min(r[s][j] for s in r if s != "synchronous")
                    entry[metric] = r["synchronous"][j] / other
                else:
                    entry[metric] = float("nan")
            out.append(entry)
    return out


def at_tuned_period(entries, *factors):
    """The entries at the tuned sample period unless the period is one of `factors`."""
    if "period" in factors or not any(e["period"] == TUNED_PERIOD for e in entries):
        return entries
    return [e for e in entries if e["period"] == TUNED_PERIOD]


def map_name(metric, xf, yf, entries):
    tail = "" if at_tuned_period(entries, xf, yf) is entries else f"_at_{shown('period', TUNED_PERIOD)}ms"
    return f"{metric}_{xf}_{yf}{tail}"


def table(entries, levels):
    lines = ["map,x_name,x_value,y_name,y_value,ratio,n"]
    for metric in METRICS:
        for xf, yf in MAPS:
            pool = at_tuned_period(entries, xf, yf)
            for yv in levels[yf]:
                for xv in levels[xf]:
                    v = [e[metric] for e in pool if e[xf] == xv and e[yf] == yv and np.isfinite(e[metric])]
                    med = float(np.median(v)) if v else float("nan")
                    lines.append(f"{map_name(metric, xf, yf, entries)},{FACTORS[xf][0]},{shown(xf, xv)},"
                                 f"{FACTORS[yf][0]},{shown(yf, yv)},{med!r},{len(v)}")
    return "\n".join(lines) + "\n"


def markdown(entries, levels, n_runs, seconds, where, figures):
    ok = [e for e in entries if all(np.isfinite(e[m]) for m in METRICS)]
    s = [f"{n_runs} co-simulations ({len(entries)} conditions x {len(cosim.Study.controllers())} controllers) "
         f"in {seconds:.0f} s on Dask ({where}); {len(entries) - len(ok)} conditions where a run failed are left out.\n",
         f"Load, asymmetry and encoder rows at the tuned sample period ({shown('period', TUNED_PERIOD)} ms); "
         "the period rows over all the other levels. Ratio: synchronous / better of PID and adaptive.\n",
         "| factor | level | position error: synchronous better in | median ratio | synchronization error: synchronous better in | median ratio |",
         "|---|---|---|---|---|---|"]
    for f, (label, _) in FACTORS.items():
        for v in levels[f]:
            sub = [e for e in at_tuned_period(ok, f) if e[f] == v]
            if not sub:
                continue
            cells = []
            for m in METRICS:
                r = np.array([e[m] for e in sub])
                cells += [f"{np.mean(r < 1) * 100:.0f} % of {len(r)}", f"{np.median(r):.3f}"]
            s.append(f"| {label} | {shown(f, v)} | " + " | ".join(cells) + " |")
    s.append("")
    s += [f"![{p.stem}]({p})" for p in figures]
    return "\n".join(s) + "\n"


def draw(study_bin, what, table, out):
    """`prr-study <what> <table> --out-dir <out>` (heatmap, ratios): the PNGs it wrote."""
    r = subprocess.run([study_bin, what, str(table), "--out-dir", str(out)], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"prr-study {what} failed: {r.stderr}")
    return [pathlib.Path(line.split(" ", 1)[1]) for line in r.stdout.splitlines() if line.startswith("wrote ")]


def replace_section(doc, body, section="sync-map"):
    """Replace what stands between `<!-- BEGIN section -->` and `<!-- END section -->` in doc."""
    text = doc.read_text()
    begin, end = f"<!-- BEGIN {section} -->\n", f"<!-- END {section} -->"
    a, b = text.find(begin), text.find(end)
    if a < 0 or b < 0:
        raise SystemExit(f"{doc} lacks the markers {begin.strip()} ... {end}")
    doc.write_text(text[: a + len(begin)] + body + text[b:])


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--system", default=str(ROOT / "target" / "ssp" / "PrrTriangle.ssp"))
    p.add_argument("--out-dir", default="results")
    p.add_argument("--scheduler", help="tcp://host:port of a Dask scheduler (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    p.add_argument("--chunk", type=int, default=16)
    p.add_argument("--smoke", action="store_true", help="two levels per factor, axis 2 only (a test)")
    p.add_argument("--doc", help="replace the sync-map section of this Markdown page (docs/study.md)")
    p.add_argument("--study-bin", default=str(ROOT / "target" / "release" / "prr-study"))
    a = p.parse_args(argv)
    levels = SMOKE if a.smoke else {f: v for f, (_, v) in FACTORS.items()}
    axes = [2] if a.smoke else [1, 2, 3]
    out = pathlib.Path(a.out_dir)
    (out / "sync_map").mkdir(parents=True, exist_ok=True)
    client, cluster = cosim.dask._client(a.scheduler, a.workers)
    where = a.scheduler or f"a LocalCluster of {a.workers} worker processes"
    try:
        t0 = time.perf_counter()
        study, conds, rows = run(a.system, levels, axes, out, client, a.chunk)
        seconds = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    n_runs = sum(len(r) for r in rows.values())
    entries = ratios(study, conds, rows)
    (out / "sync_map" / "table.csv").write_text(table(entries, levels))
    figures = draw(a.study_bin, "heatmap", out / "sync_map" / "table.csv", out)
    md = markdown(entries, levels, n_runs, seconds, where, figures)
    print(md)
    if a.doc:
        doc = pathlib.Path(a.doc)
        links = [pathlib.Path(os.path.relpath(f, doc.parent)) for f in figures]
        replace_section(doc, markdown(entries, levels, n_runs, seconds, where, links))
    return 0


if __name__ == "__main__":
    sys.exit(main())
