"""Shared helpers for the fmpy-based tests. FMU_DIR points at target/fmu (set by `cargo xtask test`)."""
import os
import pathlib
import shutil

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR", ROOT / "target" / "fmu"))


def fmu_path(name):
    p = FMU_DIR / f"{name}.fmu"
    if not p.exists():
        pytest.fail(f"{p} not found: run `cargo xtask fmu` first")
    return p


class Slave:
    """A thin wrapper of fmpy's FMU2Slave with name-based access."""

    def __init__(self, name, instance="inst"):
        self.path = fmu_path(name)
        self.md = read_model_description(str(self.path))
        self.dir = extract(str(self.path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance)
        self.fmu.instantiate()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, **values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type in ("Integer", "Enumeration"):
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setReal([v.valueReference], [float(value)])

    def get(self, names):
        return self.fmu.getReal(self.vr(names))

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)
