"""A third-party FMU that declares no dependencies, in a loop, run by cosim's default and by fmpy.

IntegratorNoDeps is the C test FMU of tests/c-fmu (passthrough.c with -DINTEGRATOR: y_i = x_i,
dx_i/dt = gain u_i) with tests/c-fmu/integrator_nodeps.xml: its ModelStructure lists the outputs
without `dependencies` and has no InitialUnknowns, which FMI 2.0 reads as "every output depends
on every input". In a loop with Passthrough (y_i = gain u_i, declared feedthrough) cosim's
default (ordered) finds a loop only through that missing information, so it runs Gauss-Seidel
in connection order and warns once. fmpy has no SSP loop master of that kind, so the same
Gauss-Seidel loop is written here with fmpy's FMU2Slave: nd steps with p's outputs at t, then p
with nd's outputs at t + h; outputs recorded at each communication point.
"""
import csv
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ROOT

COSIM = ROOT / "target" / "release" / "cosim"
C_FMU = ROOT / "tests" / "c-fmu"
STOP, STEP = 1.0, 0.1
OUTPUTS = ["y_1", "y_2", "y_3"]

SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="Loop">
  <ssd:System name="Loop">
    <ssd:Elements>
      <ssd:Component name="nd" source="IntegratorNoDeps.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="u_2" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y_1" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="p" source="Passthrough.fmu" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>
          <ssd:Connector name="u_1" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="y_1" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="nd" startConnector="y_1" endElement="p" endConnector="u_1"/>
      <ssd:Connection startElement="p" startConnector="y_1" endElement="nd" endConnector="u_2"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>
"""


def build_fmu(tmp, name, xml, defines):
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler (cc) to build the C test FMUs")
    so = tmp / f"{name}.so"
    subprocess.run([cc, "-shared", "-fPIC", "-O2", "-std=c99", *defines, "-o", str(so), str(C_FMU / "passthrough.c"), "-lm"],
                   check=True)
    fmu = tmp / f"{name}.fmu"
    ident = "Integrator" if "-DINTEGRATOR" in defines else "Passthrough"
    with zipfile.ZipFile(fmu, "w") as z:
        z.write(xml, "modelDescription.xml")
        z.write(so, f"binaries/linux64/{ident}.so")
    return fmu


class Slave:
    def __init__(self, path, name):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()

    def set(self, name, value):
        self.fmu.setReal([self.vr[name]], [value])

    def get(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def fmpy_gauss_seidel(nd_fmu, p_fmu):
    nd, p = Slave(nd_fmu, "nd"), Slave(p_fmu, "p")
    try:
        for s in (nd, p):
            s.fmu.setupExperiment(startTime=0.0, stopTime=STOP)
        nd.set("u_1", 1.0)
        p.set("gain", -0.5)
        for s in (nd, p):
            s.fmu.enterInitializationMode()
        nd.set("u_2", p.get("y_1"))  # one pass in the stepping order
        p.set("u_1", nd.get("y_1"))
        for s in (nd, p):
            s.fmu.exitInitializationMode()
        n = round(STOP / STEP)
        rows = []
        for k in range(n + 1):
            t = k * STEP
            rows.append([t] + [nd.get(o) for o in OUTPUTS] + [p.get(o) for o in OUTPUTS])
            if k == n:
                break
            h = (k + 1) * STEP - t
            nd.set("u_2", p.get("y_1"))
            nd.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            p.set("u_1", nd.get("y_1"))
            p.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return np.array(rows)
    finally:
        nd.close()
        p.close()


def test_an_fmu_without_dependencies_in_a_loop_runs_by_default_and_matches_fmpy(tmp_path):
    if not COSIM.exists():
        pytest.fail(f"{COSIM} not found: build it with `cargo build --release -p cosim`")
    nd = build_fmu(tmp_path, "IntegratorNoDeps", C_FMU / "integrator_nodeps.xml", ["-DINTEGRATOR"])
    p = build_fmu(tmp_path, "Passthrough", C_FMU / "modelDescription.xml", [])
    (tmp_path / "Loop.ssd").write_text(SSD)
    out = tmp_path / "cosim.csv"
    r = subprocess.run([str(COSIM), "run", str(tmp_path / "Loop.ssd"), "--stop", str(STOP), "--step", str(STEP),
                        "--set", "nd.u_1=1", "--set", "p.gain=-0.5", "--out", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stderr.count("warning: ") == 1, r.stderr
    assert "component 'nd' (IntegratorNoDeps) declares no dependencies" in r.stderr, r.stderr
    with open(out, newline="") as f:
        rows = csv.reader(f)
        header = next(rows)
        data = np.array([[float(x) for x in row] for row in rows])
    names = ["time"] + [f"nd.{o}" for o in OUTPUTS] + [f"p.{o}" for o in OUTPUTS]
    cosim = data[:, [header.index(n) for n in names]]
    fm = fmpy_gauss_seidel(nd, p)
    assert cosim.shape == fm.shape
    diff = np.max(np.abs(cosim - fm))
    print(f"largest difference cosim vs fmpy: {diff:.3e} over {cosim.shape[0]} rows x {cosim.shape[1] - 1} columns")
    assert diff == 0.0, (cosim, fm)
    # The loop did something: p.y_1(1 s) = -0.5 x_1(1 s) = -0.5.
    assert abs(cosim[-1, 4] + 0.5) < 1e-12
