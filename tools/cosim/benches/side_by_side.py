"""cosim, Ecos and libcosim side by side, in one run: microseconds per macro step, no result files.

usage: python side_by_side.py --cosim target/release/cosim SYSTEM.ssp[:STEP[:PARAMETER_SET[:SHORT:LONG]]] ...

For each system, every master runs it `--rounds` times, interleaved (each round runs all three,
so that all see the same machine load), and the median is printed. Every master is timed over
the same macro steps, from step SHORT to step LONG (default `--short` and `--long`):
- cosim: `cosim run SYSTEM --output ''` (no result file, nothing recorded) for SHORT and for
  LONG macro steps, the fastest of 3 runs of each, each timed by cosim itself (its closing
  line: initialization and the steps); the time per step is the difference over LONG - SHORT,
  so initialization is subtracted;
- Ecos (`ecospy`): after `init` and `step(SHORT)`, `EcosSimulation.step(LONG - SHORT)` timed
  alone (no CSV writer);
- libcosim (`libcosimpy`): after `step(SHORT)`, `CosimExecution.step(LONG - SHORT)` timed
  alone (no observer, so no values are read back).
A master whose package cannot be loaded is skipped with one line naming it. Called by
`cargo bench -p cosim --bench master`, which writes the Passthrough chain's SSP first.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import time


def cosim_per_step(exe, ssp, step, pset, short, long):
    def run(n):
        args = [exe, "run", ssp, "--stop", f"{n * step:.9g}", "--step", repr(step), "--output", ""]
        if pset:
            args += ["--parameter-set", pset]
        err = subprocess.run(args, check=True, capture_output=True, text=True).stderr
        # The run's own time from its closing line ("... computed; ... (2.314 ms); completed"):
        # initialization and the steps, without process start and loading, which vary by about
        # a millisecond, as much as 300 macro steps of the triangle.
        m = re.search(r"\(([0-9.]+) (ms|s)\); ", err)
        if not m:
            raise SystemExit(f"side_by_side.py: no run time in cosim's output: {err.strip()}")
        return float(m.group(1)) * (1e-3 if m.group(2) == "ms" else 1.0)

    best = lambda n: min(run(n) for _ in range(3))
    return (best(long) - best(short)) / (long - short)


def ecos_per_step(ssp, step, pset, short, long):
    from ecospy import EcosSimulation
    with EcosSimulation(step_size=step, ssp_path=ssp) as sim:
        sim.init(parameter_set=pset) if pset else sim.init()
        sim.step(short)
        t = time.perf_counter()
        sim.step(long - short)
        dt = time.perf_counter() - t
        sim.terminate()
    return dt / (long - short)


def libcosim_per_step(ssp, step, short, long):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp, step_size=int(round(step * 1e9)))
    assert ex.step(short)
    t = time.perf_counter()
    assert ex.step(long - short)
    return (time.perf_counter() - t) / (long - short)


def available(module):
    try:
        __import__(module)
        return None
    except Exception as e:  # noqa: BLE001 - an OSError for a missing libtbb, an ImportError ...
        return f"{type(e).__name__}: {str(e).splitlines()[0]}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("systems", nargs="+", help="SYSTEM.ssp[:STEP[:PARAMETER_SET]]")
    ap.add_argument("--cosim", required=True)
    ap.add_argument("--rounds", type=int, default=7)
    ap.add_argument("--short", type=int, default=1000)
    ap.add_argument("--long", type=int, default=20000)
    a = ap.parse_args()
    masters = {"cosim": None, "Ecos": available("ecospy"), "libcosim": available("libcosimpy.CosimExecution")}
    for name, why in masters.items():
        if why:
            print(f"  ({name} skipped: its package cannot be loaded: {why})")
    print(f"  median of {a.rounds} interleaved rounds, us per macro step, no result files; load average "
          f"{os.getloadavg()[0]:.1f}:")
    print(f"  {'system, macro steps timed':<44} {'cosim':>9} {'Ecos':>9} {'libcosim':>9} {'Ecos/cosim':>11} {'libcosim/cosim':>15}")
    for spec in a.systems:
        parts = spec.split(":")
        ssp, step, pset = parts[0], float(parts[1]) if len(parts) > 1 else 1e-3, parts[2] if len(parts) > 2 else ""
        short, long = (int(parts[3]), int(parts[4])) if len(parts) > 4 else (a.short, a.long)
        times = {m: [] for m in masters if not masters[m]}
        for _ in range(a.rounds):
            for m in times:
                if m == "cosim":
                    times[m].append(cosim_per_step(a.cosim, ssp, step, pset, short, long))
                elif m == "Ecos":
                    times[m].append(ecos_per_step(ssp, step, pset, short, long))
                else:
                    times[m].append(libcosim_per_step(ssp, step, short, long))
        med = {m: statistics.median(v) * 1e6 for m, v in times.items()}
        cell = lambda m: f"{med[m]:9.2f}" if m in med else f"{'-':>9}"
        ratio = lambda m: f"{med[m] / med['cosim']:.1f}" if m in med else "-"
        label = os.path.basename(ssp) + (f" ({pset})" if pset else "") + f" {short}-{long}"
        print(f"  {label:<44} {cell('cosim')} {cell('Ecos')} {cell('libcosim')} {ratio('Ecos'):>11} {ratio('libcosim'):>15}")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
