"""An independent Gauss-Seidel master in Python over fmpy's FMU2Slave, for cross-checking
`cosim run` and for the benchmark. It reads the SSP with fmpy's own reader (which validates
against the SSP 1.0 XSDs), applies the parameter bindings (.ssv), orders the connections by
the FMUs' declared direct feedthrough (its own implementation of the ordering), and steps.

usage: python fmpy_master.py SYSTEM.ssp [--parameter-set NAME] [--stop T] [--step H]
       [--out FILE.csv] [--repeat N]   (prints the wall time per run)
"""
import argparse
import os
import shutil
import tempfile
import time
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd, read_ssv


class Comp:
    def __init__(self, name, source, root):
        self.name = name
        path = os.path.join(root, source)
        self.md = read_model_description(path, validate=False)
        self.dir = extract(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output" and v.type == "Real"]
        self.out_vrs = [v.valueReference for v in self.outputs]

    def set_parameter(self, name, ptype, text):
        v = self.vars[name]
        if v.type == "Real":
            self.fmu.setReal([v.valueReference], [float(text)])
        elif v.type == "Enumeration":
            items = {i.name: int(i.value) for i in v.declaredType.items}
            self.fmu.setInteger([v.valueReference], [items[text] if text in items else int(text)])
        elif v.type == "Integer":
            self.fmu.setInteger([v.valueReference], [int(text)])
        elif v.type == "Boolean":
            self.fmu.setBoolean([v.valueReference], [text in ("true", "1")])
        else:
            raise ValueError(f"{self.name}.{name}: unsupported type {v.type}")

    def feedthrough(self, output):
        """Inputs (variable names) the output depends on directly."""
        idx = self.md.modelVariables.index(output) + 1
        inputs = [v.name for v in self.md.modelVariables if v.causality == "input"]
        for u in self.md.outputs:
            if u.variable is output:
                if u.dependencies is None:
                    return inputs
                return [d.name for d in u.dependencies if d.causality == "input"]
        return inputs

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


class System:
    def __init__(self, ssp, parameter_set=None):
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
                sets = [read_ssv(os.path.join(self.tmp, source), validate=False)] if source else b.parameterValues
                for ps in sets:
                    for p in ps.parameters:
                        comp.set_parameter((b.prefix or "") + p.name, p.type, p.value)
        # Component-to-component connections (system outputs only expose component outputs).
        conns = [(c.startElement, c.startConnector, c.endElement, c.endConnector) for c in ssd.system.connections
                 if c.startElement is not None and c.endElement is not None]
        self.stages = []
        for st in order_connections(self.comps, conns):
            batch = {}
            for k in st:
                sc, sv, dc, dv = conns[k]
                key = (sc, dc)
                batch.setdefault(key, ([], []))
                batch[key][0].append(self.comps[sc].vars[sv].valueReference)
                batch[key][1].append(self.comps[dc].vars[dv].valueReference)
            self.stages.append([(self.comps[s], self.comps[d], a, b) for (s, d), (a, b) in batch.items()])
        self.names = ["time"] + [f"{n}.{v.name}" for n in self.order for v in self.comps[n].outputs]

    def propagate(self):
        for st in self.stages:
            for src, dst, svr, dvr in st:
                dst.fmu.setReal(dvr, src.fmu.getReal(svr))

    def run(self, stop, step, record=True):
        comps = [self.comps[n] for n in self.order]
        for c in comps:
            c.fmu.setupExperiment(startTime=0.0, stopTime=stop + step)
        for c in comps:
            c.fmu.enterInitializationMode()
        self.propagate()
        for c in comps:
            c.fmu.exitInitializationMode()
        n = int(np.ceil(stop / step - 1e-9))
        rows = []
        for k in range(n + 1):
            t = k * step
            if k > 0:
                self.propagate()
            if record:
                row = [t]
                for c in comps:
                    row.extend(c.fmu.getReal(c.out_vrs))
                rows.append(row)
            if k == n:
                break
            h = (k + 1) * step - t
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
    ap.add_argument("--out")
    ap.add_argument("--repeat", type=int, default=1)
    a = ap.parse_args()
    best = float("inf")
    for _ in range(a.repeat):
        s = System(a.ssp, a.parameter_set)
        t0 = time.perf_counter()
        data = s.run(a.stop, a.step, record=a.out is not None)
        best = min(best, time.perf_counter() - t0)
        s.close()
    if a.out:
        write_csv(a.out, s.names, data)
    print(f"fmpy_master: {a.ssp} {int(round(a.stop / a.step))} steps, best of {a.repeat}: {best:.6f} s")
