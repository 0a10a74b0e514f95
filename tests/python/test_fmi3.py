"""The FMI 3.0 SyncController (target/fmu/3.0/SyncController.fmu) driven by fmpy's FMU3Slave:
n = 2, 3 and 6 set in configuration mode, random inputs, tau (and eps, e) compared with the
independent evaluation of sync_reference.py (eq. 6-12) and with the PID formula; relative
difference < 1e-9. Then the structural parameter's guards (range, state) through fmpy."""
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

from conftest import fmu_path
from sync_reference import Reference, params, pid_tau


class Slave3:
    """FMU3Slave with name-based access to the array variables."""

    def __init__(self, n, name="3.0/SyncController"):
        self.path = fmu_path(name)
        self.md = read_model_description(str(self.path))
        self.dir = extract(str(self.path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.n = n
        self.fmu = FMU3Slave(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName="c3")
        self.fmu.instantiate()
        self.fmu.enterConfigurationMode()
        self.fmu.setUInt64([self.vars["n"].valueReference], [n])
        self.fmu.exitConfigurationMode()

    def vr(self, name):
        return self.vars[name].valueReference

    def set_params(self, p):
        """Flat FMI 2.0-style names (KH_1, ..) onto the arrays (KH) and the scalars."""
        arrays = {}
        for key, value in p.items():
            base, _, i = key.rpartition("_")
            if base in self.vars and i.isdigit() and self.vars[base].dimensions:
                arrays.setdefault(base, [0.0] * self.n)[int(i) - 1] = value
            elif self.vars[key].type == "Int32":  # the selectors law and coupling
                self.fmu.setInt32([self.vr(key)], [int(value)])
            else:
                self.fmu.setFloat64([self.vr(key)], [float(value)])
        for base, values in arrays.items():
            self.fmu.setFloat64([self.vr(base)], values)

    def close(self):
        try:
            self.fmu.terminate()
        finally:
            self.fmu.freeInstance()
            shutil.rmtree(self.dir, ignore_errors=True)


INPUTS = ["q_ref", "v_ref", "a_ref", "q", "v"]
OUTPUTS = ["tau", "eps", "e"]


def random_inputs(rng, n):
    qd = rng.uniform(0.01, 0.12, n) * rng.choice([-1, 1], n)
    return (qd, rng.uniform(-0.5, 0.5, n), rng.uniform(-150, 150, n),
            qd + rng.uniform(-2e-3, 2e-3, n), rng.uniform(-0.5, 0.5, n))


@pytest.mark.parametrize("coupling", [1, 2], ids=["inverse_reference", "constant"])
@pytest.mark.parametrize("sat_width", [0.0, 0.004], ids=["sign", "tanh"])
@pytest.mark.parametrize("n", [2, 3, 6])
def test_synchronous_tau_matches_independent_eq6_12(n, coupling, sat_width):
    rng = np.random.default_rng(4321 + 10 * n + coupling + int(sat_width * 1e3))
    p = params(rng, coupling, sat_width, n)
    ref = Reference(p, n)
    c = Slave3(n)
    try:
        assert c.fmu.getUInt64([c.vr("n")]) == [n]
        c.fmu.enterInitializationMode(startTime=0.0)
        c.set_params(p)
        c.fmu.exitInitializationMode()
        vr_in, vr_out = [c.vr(x) for x in INPUTS], [c.vr(x) for x in OUTPUTS]
        h, t, worst = 1e-3, 0.0, 0.0
        for k in range(200):
            x = random_inputs(rng, n)
            c.fmu.setFloat64(vr_in, list(np.concatenate(x)))
            got = np.array(c.fmu.getFloat64(vr_out, nValues=3 * n))
            want = np.concatenate(ref.output(x))
            rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-300)
            worst = max(worst, rel.max())
            assert rel.max() < 1e-9, f"n = {n}, step {k}: got {got}, want {want}, rel {rel}"
            c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            ref.advance(x, h)
            t += h
        print(f"FMI 3.0 n = {n}: worst relative difference {worst:.3e}")
    finally:
        c.close()


@pytest.mark.parametrize("n", [2, 3, 6])
def test_pid_tau_matches_independent_formula(n):
    rng = np.random.default_rng(77 + n)
    kp, ki, kd = 2.0e4, 1.5e5, 400.0
    c = Slave3(n)
    try:
        c.fmu.enterInitializationMode(startTime=0.0)
        c.fmu.setInt32([c.vr("law")], [2])
        for g, v in (("Kp", kp), ("Ki", ki), ("Kd", kd)):
            c.fmu.setFloat64([c.vr(g)], [v] * n)
        c.fmu.exitInitializationMode()
        integral, h, t = np.zeros(n), 1e-3, 0.0
        for k in range(100):
            x = random_inputs(rng, n)
            c.fmu.setFloat64([c.vr(v) for v in INPUTS], list(np.concatenate(x)))
            got = np.array(c.fmu.getFloat64([c.vr("tau")], nValues=n))
            want = pid_tau(x, integral, kp, ki, kd)
            rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-300)
            assert rel.max() < 1e-9, (n, k, got, want)
            c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            integral += h * (x[0] - x[3])
            t += h
    finally:
        c.close()


def test_structural_parameter_guards():
    from fmpy.fmi1 import FMICallException
    c = Slave3(3)
    try:
        # Outside configuration mode n cannot change; outside [2, 16] neither.
        with pytest.raises(FMICallException):
            c.fmu.setUInt64([c.vr("n")], [4])
        c.fmu.enterConfigurationMode()
        with pytest.raises(FMICallException):
            c.fmu.setUInt64([c.vr("n")], [17])
        with pytest.raises(FMICallException):
            c.fmu.setUInt64([c.vr("n")], [1])
        c.fmu.exitConfigurationMode()
        assert c.fmu.getUInt64([c.vr("n")]) == [3]
        # A wrong nValues is an error, not a partial read.
        c.fmu.enterInitializationMode(startTime=0.0)
        c.fmu.exitInitializationMode()
        with pytest.raises(FMICallException):
            c.fmu.getFloat64([c.vr("tau")], nValues=2)
    finally:
        c.close()
