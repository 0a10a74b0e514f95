"""An independent co-simulation master in Python over fmpy's FMU2Slave, for cross-checking
`cosim run` and for the benchmark. It reads the SSP with fmpy's own reader (which validates
against the SSP 1.0 XSDs), applies the parameter bindings (.ssv and inline), orders the
connections by the FMUs' declared direct feedthrough (its own implementation of the
ordering), and steps. Real, Integer, Enumeration and Boolean connections and outputs; FMI 3.0
FMUs through FMU3Slave (Float64, the integer types, Boolean; arrays connected as a whole and
recorded element by element as `name[i]`, 1-based; structural parameters set in configuration
mode).

Methods (the same names and meanings as `cosim run --method`):
- ordered: at each communication point the outputs are propagated in feedthrough order, then
  every FMU steps from t to t+h;
- gauss-seidel: the FMUs step one after the other (a component after those that feed it),
  each taking its inputs just before its step;
- jacobi: the outputs are recorded, then all read, then all inputs set (one step of delay).

usage: python fmpy_master.py SYSTEM.ssp [--parameter-set NAME] [--stop T] [--step H]
       [--method M] [--out FILE.csv] [--repeat N]   (prints the wall time per run)
"""
import argparse
import math
import os
import shutil
import tempfile
import time
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.ssp.ssd import read_ssd, read_ssv

# The FMI 2.0 type a value travels as (Enumeration as Integer), in the order of the columns.
KINDS = ("Real", "Integer", "Boolean")
# FMI 3.0: Enumerations travel as Int64.
KINDS3 = ("Float64", "Float32", "Int64", "Int32", "UInt64", "UInt32", "Int16", "UInt16", "Int8", "UInt8", "Boolean")


def element(name):
    """`x[2]` -> ("x", 1), `x` -> ("x", None): an FMI 3.0 array element, 1-based in the name."""
    if name.endswith("]") and "[" in name:
        base, i = name[:-1].split("[", 1)
        return base, int(i) - 1
    return name, None


class Comp:
    """One FMU of the system, FMI 2.0 (FMU2Slave) or FMI 3.0 (FMU3Slave). FMI 3.0 arrays are
    recorded element by element as `name[i]` (1-based) and connected as a whole."""

    def __init__(self, name, source, root):
        self.name = name
        path = os.path.join(root, source)
        self.md = read_model_description(path, validate=False)
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.dir = extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.structural = {v.valueReference: int(v.start) for v in self.md.modelVariables
                           if v.causality == "structuralParameter"}
        args = dict(guid=self.md.guid, unzipDirectory=self.dir,
                    modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu = FMU3Slave(**args) if self.fmi3 else FMU2Slave(**args)
        self.fmu.instantiate()
        self.kinds = KINDS3 if self.fmi3 else KINDS
        outs = [v for v in self.md.modelVariables if v.causality == "output" and v.type not in ("String", "Binary")]
        # Columns by kind, each in declaration order.
        self.outputs = [v for k in self.kinds for v in outs if self.kind(v) == k]
        self.probe()

    def probe(self):
        """The getters of the outputs by kind, with their element counts."""
        outs = self.outputs
        self.probes = [(self.getter(k), [v.valueReference for v in outs if self.kind(v) == k],
                        sum(self.size(v) for v in outs if self.kind(v) == k))
                       for k in self.kinds if any(self.kind(v) == k for v in outs)]

    def kind(self, v):
        if v.type == "Enumeration":
            return "Int64" if self.fmi3 else "Integer"
        return v.type

    def getter(self, k):
        return getattr(self.fmu, "get" + k)

    def setter(self, k):
        return getattr(self.fmu, "set" + k)

    def size(self, v):
        """The number of elements of v (1 for a scalar), structural parameters at their values."""
        n = 1
        for d in v.dimensions:
            n *= int(d.start) if d.start is not None else self.structural[d.valueReference]
        return n

    def columns(self):
        for v in self.outputs:
            if v.dimensions:
                yield from (f"{v.name}[{i + 1}]" for i in range(self.size(v)))
            else:
                yield v.name

    def set_parameter(self, name, text):
        base, i = element(name)
        v = self.vars[base]
        k = self.kind(v)
        if v.type in ("Real", "Float64", "Float32"):
            x = float(text)
        elif v.type == "Enumeration":
            items = {it.name: int(it.value) for it in v.declaredType.items}
            x = items[text] if text in items else int(text)
        elif v.type == "Boolean":
            x = text in ("true", "1")
        elif v.type not in ("String", "Binary"):
            x = int(text)
        else:
            raise ValueError(f"{self.name}.{name}: unsupported type {v.type}")
        values = [x]
        if i is not None:
            values = self.getter(k)([v.valueReference], nValues=self.size(v))
            values[i] = x
        if v.causality == "structuralParameter":
            self.fmu.enterConfigurationMode()
            self.setter(k)([v.valueReference], values)
            self.fmu.exitConfigurationMode()
            self.structural[v.valueReference] = int(x)
            self.probe()
        else:
            self.setter(k)([v.valueReference], values)

    def feedthrough(self, output):
        """Inputs (variable names) the output depends on directly."""
        inputs = [v.name for v in self.md.modelVariables if v.causality == "input"]
        for u in self.md.outputs:
            if u.variable is output:
                if u.dependencies is None:
                    return inputs
                return [d.name for d in u.dependencies if d.causality == "input"]
        return inputs

    def setup(self, start, stop):
        if self.fmi3:
            self.fmu.enterInitializationMode(startTime=start, stopTime=stop)
        else:
            self.fmu.setupExperiment(startTime=start, stopTime=stop)
            self.fmu.enterInitializationMode()

    def record(self, row):
        for getter, vrs, n in self.probes:
            row.extend(float(x) for x in (getter(vrs, nValues=n) if self.fmi3 else getter(vrs)))

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def order_connections(comps, conns):
    """Kahn's algorithm: a connection whose source output depends on an input fed by another
    connection comes after it. Returns stages (lists of connections)."""
    after = {i: [] for i in range(len(conns))}
    indeg = [0] * len(conns)
    for j, (sc, sv, _, _) in enumerate(conns):
        deps = comps[sc].feedthrough(comps[sc].vars[sv])
        for i, (_, _, dc, dv) in enumerate(conns):
            if dc == sc and dv in deps:
                after[i].append(j)
                indeg[j] += 1
    stages, ready = [], [i for i in range(len(conns)) if indeg[i] == 0]
    while ready:
        stages.append(ready)
        nxt = []
        for i in ready:
            for j in after[i]:
                indeg[j] -= 1
                if indeg[j] == 0:
                    nxt.append(j)
        ready = sorted(nxt)
    if sum(len(s) for s in stages) != len(conns):
        raise RuntimeError("algebraic loop")
    return stages


def stepping_order(names, conns):
    """Gauss-Seidel: each component after the ones that feed it, ties in the SSD's order; where
    every remaining component waits for another (a loop), the first remaining one goes."""
    feeds = {n: {sc for sc, _, dc, _ in conns if dc == n and sc != n} for n in names}
    order = []
    while len(order) < len(names):
        rest = [n for n in names if n not in order]
        ready = [n for n in rest if feeds[n] <= set(order)]
        order.append((ready or rest)[0])
    return order


def grid(start, stop, step):
    """The communication points start + k step, the last one landing on stop."""
    q = (stop - start) / step
    n = round(q) if abs(q - round(q)) <= 1e-9 * max(round(q), 1) else math.ceil(q)
    return [start + k * step for k in range(n)] + [stop]


class Transfer:
    """Outputs of one kind of component src to inputs of component dst."""

    def __init__(self, src, dst, k):
        self.src, self.dst = src, dst
        self.get = src.getter(k)
        self.set = dst.setter(k)
        self.svr, self.dvr, self.n = [], [], 0
        self.fmi3 = src.fmi3

    def __call__(self):
        self.set(self.dvr, self.read())

    def read(self):
        return self.get(self.svr, nValues=self.n) if self.fmi3 else self.get(self.svr)


class System:
    def __init__(self, ssp, parameter_set=None, sets=None):
        """`sets`: {"component.variable": "value"} applied after the bindings (cosim's --set)."""
        self.tmp = tempfile.mkdtemp()
        with zipfile.ZipFile(ssp) as z:
            z.extractall(self.tmp)
        ssd = read_ssd(ssp)
        self.comps = {}
        self.order = []
        for c in ssd.system.elements:
            comp = Comp(c.name, c.source, self.tmp)
            self.comps[c.name] = comp
            self.order.append(c.name)
            for b in c.parameterBindings:
                source = b.source
                if parameter_set is not None and source is not None and source.endswith(".ssv"):
                    cand = f"resources/{parameter_set}.ssv"
                    cur = read_ssv(os.path.join(self.tmp, source), validate=False)
                    new = read_ssv(os.path.join(self.tmp, cand), validate=False)
                    if {p.name for p in cur.parameters} & {p.name for p in new.parameters}:
                        source = cand
                sets_ = [read_ssv(os.path.join(self.tmp, source), validate=False)] if source else b.parameterValues
                for ps in sets_:
                    for p in ps.parameters:
                        comp.set_parameter((b.prefix or "") + p.name, p.value)
        for key, value in (sets or {}).items():
            cname, var = key.split(".", 1)
            self.comps[cname].set_parameter(var, value)
        # Component-to-component connections (system outputs only expose component outputs).
        conns = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections
                 if c.startElement is not None and c.endElement is not None]
        self.stages = []
        for st in order_connections(self.comps, conns):
            self.stages.append(self._transfers(conns[k] for k in st))
        self.into = {n: self._transfers(c for c in conns if c[2] == n) for n in self.order}
        self.sequence = stepping_order(self.order, conns)
        self.names = ["time"] + [f"{n}.{col}" for n in self.order for col in self.comps[n].columns()]

    def _transfers(self, conns):
        batch = {}
        for sc, sv, dc, dv in conns:
            src, dst = self.comps[sc], self.comps[dc]
            sv_, dv_ = src.vars[sv], dst.vars[dv]
            k = src.kind(sv_)
            if dst.kind(dv_) != k or src.size(sv_) != dst.size(dv_):
                raise ValueError(f"{sc}.{sv} -> {dc}.{dv}: different types or sizes")
            t = batch.setdefault((sc, dc, k), Transfer(src, dst, k))
            t.svr.append(sv_.valueReference)
            t.dvr.append(dv_.valueReference)
            t.n += src.size(sv_)
        return list(batch.values())

    def propagate(self):
        for st in self.stages:
            for t in st:
                t()

    def jacobi(self):
        values = [(t, t.read()) for st in self.stages for t in st]
        for t, v in values:
            t.set(t.dvr, v)

    def run(self, stop, step, record=True, method="ordered", start=0.0):
        comps = [self.comps[n] for n in self.order]
        exchange = self.jacobi if method == "jacobi" else self.propagate
        for c in comps:
            c.setup(start, stop)
        # jacobi: the exchange once per component in initialization mode, so that values reach
        # the end of every feedthrough chain (as cosim, libcosim and Ecos do).
        for _ in range(len(comps) if method == "jacobi" else 1):
            exchange()
        for c in comps:
            c.fmu.exitInitializationMode()
        times = grid(start, stop, step)
        rows = []

        def sample(t):
            if record:
                row = [t]
                for c in comps:
                    c.record(row)
                rows.append(row)

        for k, t in enumerate(times):
            if method == "jacobi":
                sample(t)
                if 0 < k < len(times) - 1:
                    exchange()
            else:
                if method == "ordered" and k > 0:
                    exchange()
                sample(t)
            if k == len(times) - 1:
                break
            h = times[k + 1] - t
            if method == "gauss-seidel":
                for n in self.sequence:
                    for tr in self.into[n]:
                        tr()
                    self.comps[n].fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            else:
                for c in comps:
                    c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return np.array(rows)

    def close(self):
        for c in self.comps.values():
            c.free()
        shutil.rmtree(self.tmp, ignore_errors=True)


def write_csv(path, names, data):
    with open(path, "w") as f:
        f.write(",".join(f'"{n}"' for n in names) + "\n")
        for row in data:
            f.write(",".join(repr(float(x)) for x in row) + "\n")


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("ssp")
    ap.add_argument("--parameter-set")
    ap.add_argument("--stop", type=float, default=0.7)
    ap.add_argument("--step", type=float, default=1e-3)
    ap.add_argument("--method", default="ordered", choices=["ordered", "gauss-seidel", "jacobi"])
    ap.add_argument("--out")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    best = float("inf")
    for _ in range(a.repeat):
        s = System(a.ssp, a.parameter_set)
        t0 = time.perf_counter()
        data = s.run(a.stop, a.step, record=a.out is not None, method=a.method)
        best = min(best, time.perf_counter() - t0)
        s.close()
    if a.out:
        write_csv(a.out, s.names, data)
    print(f"fmpy_master: {a.ssp} {len(grid(0.0, a.stop, a.step)) - 1} steps, best of {a.repeat}: {best:.6f} s")
