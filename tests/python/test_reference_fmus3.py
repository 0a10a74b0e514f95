"""Conformance of `cosim run` with fmpy on the Modelica Reference FMUs' FMI 3.0 builds
(target/reference-fmus/3.0, built by `cargo xtask test`; skipped with one line where
REFERENCE_FMUS is unset, as test_reference_fmus.py).

Each case runs `cosim run` and fmpy's simulate_fmu (fmi_type="CoSimulation", no event mode, no
early return: fmpy's defaults, which are also cosim's only mode) at the same communication
step, start and stop time. fmpy records an array output as one column of arrays; it is
compared element by element with cosim's columns `y[1]`, `y[2]`, ... (row-major `A[i,j]` for
matrices). Tolerance: none, as for FMI 2.0: both masters make the same calls in the same
order (fmi3EnterInitializationMode(no tolerance, start, stop), the inputs of t set before each
fmi3DoStep(t, h), the outputs read after it; an FMU that sets terminateSimulation recorded at
the end of that step). Feedthrough with inputs differs by design exactly as in FMI 2.0 (the
ordered method sets the inputs of t before recording t; see test_reference_fmus.py), and
`--method jacobi` equals fmpy row for row.

Not compared: Feedthrough_in.csv (it drives Int64/UInt32/UInt64 inputs to their extremes;
cosim moves integers as 32-bit values, so those values are refused, see docs/master.md).

StateSpace with a non-default structural parameter cannot be run by either master: this
snapshot's StateSpace rejects every fmi3SetUInt64 call with one value ("Expected nValues >= 2
but was 1": its setUInt64 increments the index before checking nValues). Both masters are
asserted to fail with that message; structural parameters are exercised on the master's own
test FMU (master/tests/fmi3.rs).

A connected FMI 3.0 system: two StateSpace instances, the first one's output array `y` to
the second one's input array `u` by one whole-array SSD connection, against an independent
loop over fmpy's FMU3Slave written here. A mixed system: FMI 2.0 Dahlquist's `x` into FMI 3.0
Feedthrough's `Float64_continuous_input`, against the same kind of loop (FMU2Slave and
FMU3Slave).

The table "Reference FMUs in FMI 3.0 through cosim" of docs/conformance.md is rendered from
these results and checked (SYNCFMU_UPDATE_DOCS=1 rewrites it).
"""
import os
import pathlib
import zipfile

import numpy as np
import pytest

from conftest import ROOT

if not os.environ.get("REFERENCE_FMUS"):
    pytest.skip("REFERENCE_FMUS is not set (`cargo xtask test` builds the Reference FMUs with cmake)",
                allow_module_level=True)

from test_reference_fmus import (  # noqa: E402
    COSIM, DOC, SIGNALS, SRC, Case, compare_out_csv, cosim, max_diff, need_source, plural, times)

FMUS3 = pathlib.Path(os.environ["REFERENCE_FMUS"]) / "3.0"
FMUS2 = pathlib.Path(os.environ["REFERENCE_FMUS"]) / "2.0"
BEGIN = "<!-- BEGIN conformance3 (checked by tests/python/test_reference_fmus3.py) -->\n"
END = "<!-- END conformance3 -->"

CASES = [
    Case("BouncingBall", "BouncingBall", 0, 3, 0.01, default_experiment=True, out_csv=True),
    Case("Dahlquist", "Dahlquist", 0, 10, 0.1, default_experiment=True, out_csv=True),
    Case("VanDerPol", "VanDerPol", 0, 20, 0.01, default_experiment=True, out_csv=True),
    Case("VanDerPol, last step shortened (`--step 0.03 --stop 1`)", "VanDerPol", 0, 1, 0.03),
    Case("Stair (ends itself at t = 9: terminateSimulation)", "Stair", 0, 10, 0.2, default_experiment=True,
         out_csv=True),
    Case("Feedthrough, no inputs (every type but String, Binary)", "Feedthrough", 0, 2, 0.1, out_csv=True),
    Case("Feedthrough, `tests/python/data/Feedthrough_signals.csv`, `--method jacobi`", "Feedthrough", 0, 2, 0.01,
         inputs=SIGNALS, method="jacobi"),
    Case("Feedthrough, `tests/python/data/Feedthrough_signals.csv`, ordered", "Feedthrough", 0, 2, 0.01,
         inputs=SIGNALS, shifted=True),
    Case("StateSpace (m = n = r = 3: arrays `u[3]`, `y[3]`, 3x3 matrices)", "StateSpace", 0, 10, 0.01),
]

SYSTEM_STEP, SYSTEM_STOP = 0.01, 2.0


def fmu3(model):
    p = FMUS3 / f"{model}.fmu"
    if not p.exists():
        pytest.fail(f"{p} not found although REFERENCE_FMUS is set: run `cargo xtask reference-fmus`")
    return p


def fmpy_flat(result):
    """fmpy's structured result with every array column spread into `name[i]` columns."""
    names, cols = [], []
    for n in result.dtype.names:
        col = np.asarray(result[n])
        if col.ndim == 1:
            names.append(n)
            cols.append(col.astype(float))
            continue
        for idx in np.ndindex(*col.shape[1:]):
            names.append(f"{n}[{','.join(str(i + 1) for i in idx)}]")
            cols.append(col[(slice(None),) + idx].astype(float))
    return names, np.column_stack(cols)


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    from fmpy import read_csv, read_model_description, simulate_fmu
    work = tmp_path_factory.mktemp("reference3")
    table = {}
    for i, c in enumerate(CASES):
        path = fmu3(c.model)
        args = ["--method", c.method]
        if c.default_experiment:
            d = read_model_description(str(path)).defaultExperiment
            assert (float(d.startTime or 0), float(d.stopTime), float(d.stepSize)) == (c.start, c.stop, c.step)
        else:
            args += ["--start", str(c.start), "--stop", str(c.stop), "--step", str(c.step)]
        if c.inputs is not None:
            args += ["--input", str(c.inputs)]
        names, ours = cosim(work / f"case{i}.csv", path, *args)
        kw = {"input": read_csv(str(c.inputs))} if c.inputs is not None else {}
        theirs_names, theirs = fmpy_flat(simulate_fmu(str(path), fmi_type="CoSimulation", start_time=c.start,
                                                      stop_time=c.stop, output_interval=c.step, **kw))
        row = {"case": c, "names": names, "shape": ours.shape, "same_columns": names == theirs_names,
               "theirs_names": theirs_names, "same_shape": ours.shape == theirs.shape}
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


# ---- connected systems ------------------------------------------------------------------------

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="{name}">
  <ssd:System name="{name}">
    <ssd:Elements>
{elements}
    </ssd:Elements>
    <ssd:Connections>
{connections}
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""


def component(name, source, connectors):
    ks = "\n".join(f'          <ssd:Connector name="{n}" kind="{k}"><ssc:Real/></ssd:Connector>'
                   for n, k in connectors)
    return (f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="{source}">\n'
            f'        <ssd:Connectors>\n{ks}\n        </ssd:Connectors>\n      </ssd:Component>')


def pack(work, name, comps, connections, fmus):
    ssd = SSD.format(name=name, elements="\n".join(component(*c) for c in comps),
                     connections="\n".join(
                         f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" '
                         f'endConnector="{d}"/>' for a, b, c, d in connections))
    ssp = work / f"{name}.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.writestr("SystemStructure.ssd", ssd)
        for arc, p in fmus.items():
            z.write(p, arc)
    return ssp


class Slave3:
    """fmpy's FMU3Slave with the calls the loop needs, outputs by type as cosim records them."""

    TYPES = ["Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
             "Boolean"]

    def __init__(self, path, name):
        from fmpy import extract, read_model_description
        from fmpy.fmi3 import FMU3Slave
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.name = name

    def get(self, var):
        v = self.vars[var]
        return list(getattr(self.fmu, "get" + ("Int64" if v.type == "Enumeration" else v.type))(
            [v.valueReference], nValues=self.size(v)))

    def set(self, var, values):
        v = self.vars[var]
        getattr(self.fmu, "set" + v.type)([v.valueReference], list(values))

    def size(self, v):
        return int(np.prod(v.shape)) if v.shape else 1

    def columns(self):
        outs = [v for v in self.md.modelVariables if v.causality == "output" and v.type in self.TYPES + ["Enumeration"]]
        rank = lambda v: self.TYPES.index("Int64" if v.type == "Enumeration" else v.type)  # noqa: E731
        outs.sort(key=rank)
        names = []
        for v in outs:
            names += [f"{self.name}.{v.name}[{i + 1}]" for i in range(self.size(v))] if v.dimensions else \
                [f"{self.name}.{v.name}"]
        return names, [v.name for v in outs]

    def init(self, stop):
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)

    def exit_init(self):
        self.fmu.exitInitializationMode()

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


class Slave2:
    """fmpy's FMU2Slave with the same interface (Real outputs only: enough for Dahlquist)."""

    def __init__(self, path, name):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        self.md = read_model_description(str(path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.name = name

    def get(self, var):
        return list(self.fmu.getReal([self.vars[var].valueReference]))

    def columns(self):
        outs = [v.name for v in self.md.modelVariables if v.causality == "output"]
        assert all(self.vars[n].type == "Real" for n in outs)
        return [f"{self.name}.{n}" for n in outs], outs

    def init(self, stop):
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()

    def exit_init(self):
        self.fmu.exitInitializationMode()

    def step(self, t, h):
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def fmpy_loop(slaves, links, stop, h):
    """The ordered method for a chain (links in feedthrough order): at each communication
    point the outputs go to the inputs, then every FMU records and steps."""
    for s in slaves:
        s.init(stop)
    n = round(stop / h)

    def exchange():
        for (a, out), (b, inp) in links:
            b.set(inp, a.get(out))

    exchange()
    for s in slaves:
        s.exit_init()
    names, rows = ["time"], []
    for s in slaves:
        names += s.columns()[0]
    for k in range(n + 1):
        t = k * h if k < n else stop
        if k > 0:
            exchange()
        row = [t]
        for s in slaves:
            for var in s.columns()[1]:
                row += [float(x) for x in s.get(var)]
        rows.append(row)
        if k < n:
            for s in slaves:
                s.step(t, (k + 1) * h - t if k + 1 < n else stop - t)
    for s in slaves:
        s.close()
    return names, np.array(rows)


def system_results(work):
    out = {}
    ss = fmu3("StateSpace")
    ssp = pack(work, "StateSpaceChain", [("ss1", "resources/StateSpace.fmu", [("y", "output")]),
                                         ("ss2", "resources/StateSpace.fmu", [("u", "input")])],
               [("ss1", "y", "ss2", "u")], {"resources/StateSpace.fmu": ss})
    names, ours = cosim(work / "sschain.csv", ssp, "--stop", str(SYSTEM_STOP), "--step", str(SYSTEM_STEP))
    a, b = Slave3(ss, "ss1"), Slave3(ss, "ss2")
    theirs_names, theirs = fmpy_loop([a, b], [((a, "y"), (b, "u"))], SYSTEM_STOP, SYSTEM_STEP)
    out["StateSpace -> StateSpace (`ss1.y` -> `ss2.u`: one whole-array SSD connection, 3 elements)"] = \
        system_row(names, ours, theirs_names, theirs)

    dq2, ft3 = FMUS2 / "Dahlquist.fmu", fmu3("Feedthrough")
    ssp = pack(work, "Mixed", [("dq", "resources/Dahlquist.fmu", [("x", "output")]),
                               ("ft", "resources/Feedthrough.fmu", [("Float64_continuous_input", "input")])],
               [("dq", "x", "ft", "Float64_continuous_input")],
               {"resources/Dahlquist.fmu": dq2, "resources/Feedthrough.fmu": ft3})
    names, ours = cosim(work / "mixed.csv", ssp, "--stop", str(SYSTEM_STOP), "--step", str(SYSTEM_STEP))
    a, b = Slave2(dq2, "dq"), Slave3(ft3, "ft")
    theirs_names, theirs = fmpy_loop([a, b], [((a, "x"), (b, "Float64_continuous_input"))], SYSTEM_STOP,
                                     SYSTEM_STEP)
    out["Dahlquist (FMI 2.0) -> Feedthrough (FMI 3.0)"] = system_row(names, ours, theirs_names, theirs)
    return out


def system_row(names, ours, theirs_names, theirs):
    row = {"names": names, "theirs_names": theirs_names, "shape": ours.shape, "same_columns": names == theirs_names,
           "same_shape": ours.shape == theirs.shape, "data": ours,
           "times": f"0, {SYSTEM_STOP:g}, {SYSTEM_STEP:g}"}
    if row["same_columns"] and row["same_shape"]:
        row["diff"] = max_diff(names, ours, theirs, ours[:, 0])
        row["times_equal"] = np.array_equal(ours[:, 0], theirs[:, 0])
    return row


# ---- tests -----------------------------------------------------------------------------------

@pytest.mark.parametrize("label", [c.label for c in CASES])
def test_cosim_equals_fmpy_simulate_fmu_on_fmi3(results, label):
    r = results[label]
    assert r["same_columns"], f"columns differ: cosim {r['names']}, fmpy {r['theirs_names']}"
    assert r["same_shape"], f"cosim has {r['shape']} rows x columns, fmpy does not"
    assert r["times_equal"]
    if r["case"].shifted:
        assert r["shifted_equal"], "fmpy's row k must equal cosim's row k-1"
        assert r["diff"].value > 0
    else:
        assert r["diff"].value == 0, r["diff"].text()


@pytest.mark.parametrize("label", [c.label for c in CASES if c.out_csv])
def test_cosim_equals_the_reference_results_on_fmi3(results, label):
    worst, rows, _ = results[label]["out"]
    assert rows >= 2
    assert worst.value == 0, worst.text()


@pytest.mark.parametrize("label", ["StateSpace -> StateSpace", "Dahlquist (FMI 2.0)"])
def test_connected_fmi3_systems_equal_the_fmpy_loop(results, label):
    (key,) = [k for k in results if k.startswith(label)]
    r = results[key]
    assert r["same_columns"], f"columns differ: cosim {r['names']}, fmpy {r['theirs_names']}"
    assert r["same_shape"] and r["times_equal"]
    assert r["diff"].value == 0, r["diff"].text()
    data, names = r["data"], r["names"]
    if label.startswith("StateSpace"):
        # The connection carries a changing array: ss2's outputs are not its start response.
        for i in (1, 2, 3):
            assert len(np.unique(data[:, names.index(f"ss2.y[{i}]")])) > 10
    else:
        np.testing.assert_array_equal(data[:, names.index("ft.Float64_continuous_output")],
                                      data[:, names.index("dq.x")])


def test_statespace_structural_parameter_fails_in_both_masters_with_the_fmus_message(tmp_path):
    """The snapshot's StateSpace refuses fmi3SetUInt64 with nValues = 1 (see the module docs)."""
    import subprocess
    path = fmu3("StateSpace")
    r = subprocess.run([str(COSIM), "run", str(path), "--set", "n=2", "--out", str(tmp_path / "x.csv")],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "fmi3SetUInt64" in r.stderr and "Expected nValues >= 2 but was 1" in r.stderr, r.stderr
    # fmpy's simulate_fmu sets start values in the instantiated state, where StateSpace
    # refuses structural parameters; so drive its FMU3Slave through configuration mode.
    from fmpy import extract, read_model_description
    from fmpy.fmi3 import FMU3Slave
    md = read_model_description(str(path))
    messages = []
    slave = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="ss")
    slave.instantiate(logMessage=lambda env, status, category, message: messages.append(message))
    try:
        slave.enterConfigurationMode()
        n = next(v for v in md.modelVariables if v.name == "n")
        with pytest.raises(Exception):
            slave.setUInt64([n.valueReference], [2])
    finally:
        slave.freeInstance()
    assert any(b"Expected nValues >= 2 but was 1" in m for m in messages), messages


def render(results):
    lines = [
        "| Reference FMU (FMI 3.0) or system | start, stop, step [s] | rows x columns | "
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


def test_docs_fmi3_conformance_table_is_current(results):
    for c in CASES:
        if c.out_csv:
            need_source(SRC / c.model)
    table = render(results)
    doc = DOC.read_text()
    a, b = doc.find(BEGIN), doc.find(END)
    assert a >= 0 and b > a, f"{DOC} lacks the markers {BEGIN.strip()} ... {END}"
    current = doc[a + len(BEGIN):b]
    if current != table and os.environ.get("SYNCFMU_UPDATE_DOCS") == "1":
        DOC.write_text(doc[:a + len(BEGIN)] + table + doc[b:])
        current = table
    assert current == table, (f"the FMI 3.0 conformance table in {DOC} is out of date (rerun with "
                              "SYNCFMU_UPDATE_DOCS=1):\n" + table)
