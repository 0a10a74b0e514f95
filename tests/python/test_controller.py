"""SyncController driven by fmpy's FMU2Slave with random inputs, compared with an independent
evaluation of the paper's equations written here (numpy, not calling the Rust code)."""
import numpy as np
import pytest

from conftest import Slave
from sync_reference import Reference, params

N = 3
# The controller FMUs and their number of joints (issue 11: n = 2, 4, 6 besides the P-R-R's 3).
CONTROLLERS = [("SyncController", 3), ("SyncController2", 2), ("SyncController4", 4),
               ("SyncController6", 6)]


def names_in(n):
    return [f"{b}_{i}" for b in ("q_ref", "v_ref", "a_ref", "q", "v") for i in range(1, n + 1)]


def names_out(n):
    return [f"{b}_{i}" for b in ("tau", "eps", "e") for i in range(1, n + 1)]


NAMES_IN = names_in(N)
NAMES_OUT = names_out(N)


@pytest.mark.parametrize("coupling", [1, 2], ids=["inverse_reference", "constant"])
@pytest.mark.parametrize("sat_width", [0.0, 0.004], ids=["sign", "tanh"])
@pytest.mark.parametrize("name,n", CONTROLLERS, ids=[c for c, _ in CONTROLLERS])
def test_tau_matches_independent_eq11(coupling, sat_width, name, n):
    rng = np.random.default_rng(1234 + coupling + int(sat_width * 1e3))
    p = params(rng, coupling, sat_width, n)
    ref = Reference(p, n)
    c = Slave(name)
    try:
        c.fmu.setupExperiment(startTime=0.0)
        c.set(**p)
        c.fmu.enterInitializationMode()
        c.fmu.exitInitializationMode()
        h, t, worst = 1e-3, 0.0, 0.0
        vr_in, vr_out = c.vr(names_in(n)), c.vr(names_out(n))
        for k in range(300):
            qd = rng.uniform(0.01, 0.12, n) * rng.choice([-1, 1], n)
            x = (qd, rng.uniform(-0.5, 0.5, n), rng.uniform(-150, 150, n),
                 qd + rng.uniform(-2e-3, 2e-3, n), rng.uniform(-0.5, 0.5, n))
            c.fmu.setReal(vr_in, list(np.concatenate(x)))
            got = np.array(c.fmu.getReal(vr_out))
            tau, eps, e = ref.output(x)
            want = np.concatenate([tau, eps, e])
            rel = np.abs(got - want) / np.maximum(np.abs(want), 1e-300)
            worst = max(worst, rel.max())
            assert rel.max() < 1e-9, f"step {k}: got {got}, want {want}, rel {rel}"
            c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            ref.advance(x, h)
            t += h
        print(f"{name}: worst relative difference {worst:.3e}")
    finally:
        c.close()


def test_pid_matches_independent_formula():
    rng = np.random.default_rng(7)
    kp, ki, kd = 2.0e4, 1.5e5, 400.0
    c = Slave("SyncController")
    try:
        c.fmu.setupExperiment(startTime=0.0)
        c.set(law=2, **{f"K{g}_{i}": v for g, v in (("p", kp), ("i", ki), ("d", kd)) for i in (1, 2, 3)})
        c.fmu.enterInitializationMode()
        c.fmu.exitInitializationMode()
        integral, h, t = np.zeros(N), 1e-3, 0.0
        for k in range(100):
            qd = rng.uniform(0.02, 0.1, N)
            x = (qd, rng.uniform(-0.3, 0.3, N), np.zeros(N), qd + rng.uniform(-1e-3, 1e-3, N), rng.uniform(-0.3, 0.3, N))
            c.fmu.setReal(c.vr(NAMES_IN), list(np.concatenate(x)))
            got = np.array(c.get([f"tau_{i}" for i in (1, 2, 3)]))
            dq, ddq = x[0] - x[3], x[1] - x[4]
            want = kp * dq + ki * integral + kd * ddq
            assert np.allclose(got, want, rtol=1e-9, atol=0), (k, got, want)
            c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            integral += h * dq
            t += h
    finally:
        c.close()


def test_fmpy_simulate_fmu_runs_with_defaults():
    from fmpy import simulate_fmu
    from conftest import fmu_path
    res = simulate_fmu(str(fmu_path("SyncController")), stop_time=0.1, output_interval=1e-3)
    assert len(res) > 50
    for name in ("tau_1", "eps_1", "e_1"):
        assert np.all(np.isfinite(res[name]))
