"""Conformance of `cosim run` with fmpy on the Modelica Reference FMUs (their FMI 2.0 builds).

`cargo xtask test` builds them with cmake from ../shared/reference-fmus (third-party test data,
BSD-2, never copied into the project) into target/reference-fmus/{2.0,3.0}/ and passes that
folder in REFERENCE_FMUS; where it is unset the module is skipped with one line.

Each case runs `cosim run` and fmpy's simulate_fmu (fmi_type="CoSimulation"; for the connected
system the independent fmpy loop of fmpy_master.py) at the same communication step (fmpy's
output interval), start and stop time, and compares every output column (both record the same
columns: every non-String output), and the model's <Model>_out.csv from the source folder
where there is one, row by row at the reference's times.

Tolerance: none; the results must be bit-identical. Both masters make the same FMI calls with
the same arguments in the same order: setupExperiment(start, stop), communication points
start + k h with the last step shortened to the stop time, the same linear interpolation of
input signals (cosim uses fmpy's weights), an FMU that terminates recorded at its last
successful time. Any difference is a finding, not noise.

The one difference by design is asserted as such: fmpy reads the outputs right after doStep,
before it sets the inputs of the new communication point, while `cosim --method ordered` (the
default) sets the inputs of t first. For Feedthrough, whose outputs depend directly on its
inputs, fmpy's row k (k >= 1) therefore equals cosim's row k-1 exactly; the rows differ where
an input changes. `cosim --method jacobi` (record, then set the inputs) makes fmpy's calls in
fmpy's order and equals it row for row.

Every input change of the signal files lies on the communication grid: fmpy adds a
communication point at an input event between grid points, cosim does not (master/src/input.rs).

The conformance table of docs/conformance.md is rendered from these results and checked
against it (SYNCFMU_UPDATE_DOCS=1 rewrites it).
"""
import csv
import os
import pathlib
import subprocess
import sys
import zipfile
from xml.etree import ElementTree
from dataclasses import dataclass, field

import numpy as np
import pytest

from conftest import ROOT

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import fmpy_master  # noqa: E402

if not os.environ.get("REFERENCE_FMUS"):
    pytest.skip("REFERENCE_FMUS is not set (`cargo xtask test` builds the Reference FMUs with cmake)",
                allow_module_level=True)

FMUS = pathlib.Path(os.environ["REFERENCE_FMUS"]) / "2.0"
SRC = pathlib.Path(os.environ.get("REFERENCE_FMUS_SRC", ROOT.parent / "shared" / "reference-fmus"))
DATA = pathlib.Path(__file__).parent / "data"
COSIM = ROOT / "target" / "release" / "cosim"
DOC = ROOT / "docs" / "conformance.md"
BEGIN = "<!-- BEGIN conformance (checked by tests/python/test_reference_fmus.py) -->\n"
END = "<!-- END conformance -->"

# The connected system: its SSD, the FMUs it packs, the values set on the command line.
CHAIN_SSD = DATA / "ReferenceChain" / "SystemStructure.ssd"
CHAIN_FMUS = ["Dahlquist", "BouncingBall", "Stair", "Feedthrough"]
CHAIN_SETS = {"ft1.Boolean_input": "true", "ft1.Enumeration_input": "2"}
CHAIN_STEP = 0.1


@dataclass
class Case:
    label: str
    model: str
    start: float
    stop: float
    step: float
    # cosim run without --start/--stop/--step: the FMU's DefaultExperiment (fmpy gets the values).
    default_experiment: bool = False
    inputs: pathlib.Path | None = None
    method: str = "ordered"
    # Ordered with feedthrough inputs: fmpy's row k equals cosim's row k-1 (module docs).
    shifted: bool = False
    out_csv: bool = False
    args: list = field(default_factory=list)


FEEDTHROUGH_IN = SRC / "Feedthrough" / "Feedthrough_in.csv"
SIGNALS = DATA / "Feedthrough_signals.csv"

CASES = [
    Case("BouncingBall", "BouncingBall", 0, 3, 0.01, default_experiment=True, out_csv=True),
    Case("Dahlquist", "Dahlquist", 0, 10, 0.1, default_experiment=True, out_csv=True),
    Case("Dahlquist from t = 2 (`--start 2 --stop 5`)", "Dahlquist", 2, 5, 0.1),
    Case("VanDerPol", "VanDerPol", 0, 20, 0.01, default_experiment=True, out_csv=True),
    Case("VanDerPol, last step shortened (`--step 0.03 --stop 1`)", "VanDerPol", 0, 1, 0.03),
    Case("Stair (ends itself at t = 9)", "Stair", 0, 10, 0.2, default_experiment=True, out_csv=True),
    Case("Resource (reads `resources/y.txt`)", "Resource", 0, 1, 0.1, out_csv=True),
    Case("Feedthrough, no inputs", "Feedthrough", 0, 2, 0.1, out_csv=True),
    Case("Feedthrough, `Feedthrough_in.csv`, `--method jacobi`", "Feedthrough", 0, 2, 0.1,
         inputs=FEEDTHROUGH_IN, method="jacobi"),
    Case("Feedthrough, `Feedthrough_in.csv`, ordered", "Feedthrough", 0, 2, 0.1,
         inputs=FEEDTHROUGH_IN, shifted=True),
    Case("Feedthrough, `tests/python/data/Feedthrough_signals.csv`, `--method jacobi`", "Feedthrough", 0, 2, 0.01,
         inputs=SIGNALS, method="jacobi"),
    Case("Feedthrough, `tests/python/data/Feedthrough_signals.csv`, ordered", "Feedthrough", 0, 2, 0.01,
         inputs=SIGNALS, shifted=True),
]

METHODS = ["ordered", "gauss-seidel", "jacobi"]


def fmu(model):
    p = FMUS / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} not found although REFERENCE_FMUS is set: run `cargo xtask reference-fmus`")
    return p


def need_source(path):
    if not path.exists():
        pytest.skip(f"{path} not found: the Reference FMU source is absent (set REFERENCE_FMUS_SRC)")


def read_cosim_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def cosim(out, target, *args):
    if not COSIM.exists():
        pytest.fail(f"{COSIM} not found: build it with `cargo build --release -p cosim`")
    r = subprocess.run([str(COSIM), "run", str(target), "--out", str(out), *args], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return read_cosim_csv(out)


def fmpy_table(result):
    names = list(result.dtype.names)
    return names, np.column_stack([np.asarray(result[n], dtype=float) for n in names])


@dataclass
class Diff:
    value: float = 0.0
    column: str = ""
    time: float = 0.0

    def text(self):
        if self.value == 0:
            return "0"
        return f"{self.value:.3g} (`{self.column}`, t = {self.time:g})"


def max_diff(names, a, b, times):
    d = np.abs(a - b)
    d[a == b] = 0.0  # equal infinities
    if d.size == 0 or d.max() == 0:
        return Diff()
    k, j = np.unravel_index(np.argmax(d), d.shape)
    return Diff(float(d[k, j]), names[j], float(times[k]))


def compare_out_csv(model, names, data):
    """Max |cosim - <Model>_out.csv| over the common columns at the reference's times."""
    path = SRC / model / f"{model}_out.csv"
    need_source(path)
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    common = [n for n in header[1:] if n in names]
    assert common, f"{path.name} shares no column with cosim's {names}"
    value = {"true": 1.0, "false": 0.0}
    worst, rows_matched = Diff(), 0
    for r in rows[1:]:
        t = float(r[0])
        k = np.flatnonzero(np.abs(data[:, 0] - t) <= 1e-12 * max(1.0, abs(t)))
        assert len(k) == 1, f"{path.name}: no cosim row at t = {t}"
        rows_matched += 1
        for n in common:
            cell = r[header.index(n)]
            ref = value[cell] if cell in value else float(cell)
            d = abs(ref - data[k[0], names.index(n)])
            if d > worst.value:
                worst = Diff(d, n, t)
    return worst, rows_matched, len(common)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """Every case run by both masters: label -> the row of the docs table."""
    from fmpy import read_csv, read_model_description, simulate_fmu
    work = tmp_path_factory.mktemp("reference")
    table = {}
    for i, c in enumerate(CASES):
        path = fmu(c.model)
        if c.inputs is not None:
            need_source(c.inputs)
        args = ["--method", c.method]
        if c.default_experiment:
            d = read_model_description(str(path)).defaultExperiment
            assert (float(d.startTime or 0), float(d.stopTime), float(d.stepSize)) == (c.start, c.stop, c.step), \
                f"{c.model}'s DefaultExperiment is not the one the case states"
        else:
            args += ["--start", str(c.start), "--stop", str(c.stop), "--step", str(c.step)]
        if c.inputs is not None:
            args += ["--input", str(c.inputs)]
        names, ours = cosim(work / f"case{i}.csv", path, *args)
        kw = {"input": read_csv(str(c.inputs))} if c.inputs is not None else {}
        theirs_names, theirs = fmpy_table(simulate_fmu(str(path), fmi_type="CoSimulation", start_time=c.start,
                                                       stop_time=c.stop, output_interval=c.step, **kw))
        row = {"case": c, "names": names, "shape": ours.shape, "same_columns": names == theirs_names,
               "same_shape": ours.shape == theirs.shape}
        if row["same_columns"] and row["same_shape"]:
            row["diff"] = max_diff(names, ours, theirs, ours[:, 0])
            row["times_equal"] = np.array_equal(ours[:, 0], theirs[:, 0])
            if c.shifted:
                row["shifted_equal"] = (np.array_equal(ours[0], theirs[0])
                                        and np.array_equal(ours[:-1, 1:], theirs[1:, 1:]))
        if c.out_csv:
            row["out"] = compare_out_csv(c.model, names, ours)
        table[c.label] = row
    table.update(system_results(work))
    return table


def chain_ssp(work):
    """The ReferenceChain SSD packed with the Reference FMUs it names."""
    ssp = work / "ReferenceChain.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(CHAIN_SSD, "SystemStructure.ssd")
        for m in CHAIN_FMUS:
            z.write(fmu(m), f"resources/{m}.fmu")
    return ssp


def system_results(work):
    ssp = chain_ssp(work)
    # fmpy's SSD reader skips DefaultExperiment; cosim takes its stop time from there.
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription"}
    stop = float(ElementTree.parse(CHAIN_SSD).getroot().find("ssd:DefaultExperiment", ns).get("stopTime"))
    sets = [a for k, v in CHAIN_SETS.items() for a in ("--set", f"{k}={v}")]
    out = {}
    for m in METHODS:
        names, ours = cosim(work / f"chain_{m}.csv", ssp, "--step", str(CHAIN_STEP), "--method", m, *sets)
        s = fmpy_master.System(str(ssp), sets=CHAIN_SETS)
        try:
            theirs = s.run(stop, CHAIN_STEP, method=m)
            theirs_names = s.names
        finally:
            s.close()
        row = {"names": names, "shape": ours.shape, "same_columns": names == theirs_names,
               "same_shape": ours.shape == theirs.shape, "times_equal": True, "data": ours}
        if row["same_columns"] and row["same_shape"]:
            row["diff"] = max_diff(names, ours, theirs, ours[:, 0])
            row["times_equal"] = np.array_equal(ours[:, 0], theirs[:, 0])
        row["times"] = f"0, {stop:g} (the SSD's), {CHAIN_STEP:g}"
        out[f"ReferenceChain (5 FMUs, 8 connections), `--method {m}`"] = row
    return out


@pytest.mark.parametrize("label", [c.label for c in CASES])
def test_cosim_equals_fmpy_simulate_fmu(results, label):
    r = results[label]
    assert r["same_columns"], f"columns differ: cosim {r['names']}"
    assert r["same_shape"], f"cosim has {r['shape']} rows x columns, fmpy does not"
    assert r["times_equal"]
    if r["case"].shifted:
        assert r["shifted_equal"], "fmpy's row k must equal cosim's row k-1 (module docs)"
        assert r["diff"].value > 0, "the inputs change, so the unshifted rows differ somewhere"
    else:
        assert r["diff"].value == 0, r["diff"].text()


@pytest.mark.parametrize("label", [c.label for c in CASES if c.out_csv])
def test_cosim_equals_the_reference_results(results, label):
    worst, rows, _ = results[label]["out"]
    assert rows >= 2
    assert worst.value == 0, worst.text()


@pytest.mark.parametrize("method", METHODS)
def test_connected_system_equals_the_fmpy_loop(results, method):
    r = results[f"ReferenceChain (5 FMUs, 8 connections), `--method {method}`"]
    assert r["same_columns"], f"columns differ: cosim {r['names']}"
    assert r["same_shape"] and r["times_equal"]
    assert r["diff"].value == 0, r["diff"].text()


def test_connected_system_moves_every_type_and_the_methods_differ_as_stated(results):
    """Not a trivial system: every connection type carries a changing value, ordered and
    gauss-seidel agree (the consumers are stateless), jacobi lags one step per link."""
    rows = {m: results[f"ReferenceChain (5 FMUs, 8 connections), `--method {m}`"] for m in METHODS}
    names = rows["ordered"]["names"]
    data = rows["ordered"]["data"]
    col = names.index
    for n in ["ft2.Float64_continuous_output", "ft2.Float64_discrete_output", "ft2.Int32_output"]:
        assert len(np.unique(data[:, col(n)])) > 2, n
    assert np.all(data[:, col("ft2.Boolean_output")] == 1.0)
    assert np.all(data[:, col("ft2.Enumeration_output")] == 2.0)
    np.testing.assert_array_equal(data[:, col("ft2.Float64_continuous_output")], data[:, col("dahlquist.x")])
    np.testing.assert_array_equal(data[:, col("ft2.Int32_output")], data[:, col("stair.counter")])
    np.testing.assert_array_equal(rows["gauss-seidel"]["data"], data)
    j = rows["jacobi"]["data"]
    np.testing.assert_array_equal(j[2:, col("ft2.Float64_continuous_output")], data[:-2, col("dahlquist.x")])


def plural(n, word):
    return f"{n} {word}" + ("" if n == 1 else "s")


def times(c):
    text = f"{c.start:g}, {c.stop:g}, {c.step:g}"
    return text + " (DefaultExperiment)" if c.default_experiment else text


def render(results):
    lines = [
        "| Reference FMU (FMI 2.0) or system | start, stop, step [s] | rows x columns | "
        "max \\|cosim - fmpy\\| | max \\|cosim - `<Model>_out.csv`\\| |",
        "|---|---|---|---|---|",
    ]
    for label, r in results.items():
        shape = f"{r['shape'][0]} x {r['shape'][1]}"
        run = times(r["case"]) if "case" in r else r["times"]
        d = r["diff"].text()
        if r.get("case") is not None and r["case"].shifted:
            d += "; cosim's row k-1 vs fmpy's row k: 0"
        if "out" in r:
            worst, rows, cols = r["out"]
            out = f"{worst.text()} ({plural(rows, 'row')} x {plural(cols, 'column')})"
        else:
            out = "-"
        lines.append(f"| {label} | {run} | {shape} | {d} | {out} |")
    return "\n".join(lines) + "\n"


def test_docs_conformance_table_is_current(results):
    for c in CASES:
        if c.out_csv or c.inputs == FEEDTHROUGH_IN:
            need_source(SRC / c.model)
    table = render(results)
    doc = DOC.read_text()
    a, b = doc.find(BEGIN), doc.find(END)
    assert a >= 0 and b > a, f"{DOC} lacks the markers {BEGIN.strip()} ... {END}"
    current = doc[a + len(BEGIN):b]
    if current != table and os.environ.get("SYNCFMU_UPDATE_DOCS") == "1":
        DOC.write_text(doc[:a + len(BEGIN)] + table + doc[b:])
        current = table
    assert current == table, (f"the conformance table in {DOC} is out of date (rerun with SYNCFMU_UPDATE_DOCS=1):\n"
                              + table)
