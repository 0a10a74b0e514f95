"""fmpy's own SSP runner, `fmpy.ssp.simulation.simulate_ssp` (fmpy 0.3.32), on every shipped
FMI 2.0 SSP as it is (issue 29).

simulate_ssp gives every connected input 0.0 before its first exchange and applies none of the
SSP's parameter bindings. The controller's inverse-reference coupling s_i = 1/q_ref_i (eq. 23)
therefore sees q_ref = 0 at t = 0; it holds the coupling of the start values until a step has a
valid reference (docs/fmus.md, "Start-up").

1. Each SSP runs to the end at the shipped step (1 ms, 0.7 s) and at 2 ms (1 s), every recorded
   value finite; with simulate_ssp's defaults (10 ms) it stops where `cosim --method jacobi` at
   10 ms stops (the sampled loop, tuned at 1 ms, is unstable there).
2. With the SSP's own bindings passed as simulate_ssp's `parameter_set` (read by fmpy's
   read_ssd, each parameter named by its component: what a user of simulate_ssp does to get
   the SSP's law), compared with `cosim run <ssp> --method jacobi`: simulate_ssp exchanges as
   Jacobi does (every connection delayed one step) but for the first step, which it makes with
   every input at 0 (cosim with the outputs at t0). See the tolerances below.
"""
import subprocess

import numpy as np
import pytest

from conftest import ROOT

SSP_DIR = ROOT / "target" / "ssp"
COSIM = ROOT / "target" / "release" / "cosim"
SHIPPED = ["PrrTriangle.ssp", "PrrTriangle_pid.ssp", "PrrTriangle_adaptive.ssp"]
STOP, STEP = 0.7, 1e-3
POSITIONS = ["plant.x", "plant.y", "plant.q_true_1", "plant.q_true_2", "plant.q_true_3"]


def ssp_path(name):
    p = SSP_DIR / name
    if not p.exists():
        pytest.fail(f"{p} not found: run `cargo xtask ssp`")
    return p


def bound_parameters(ssp, overrides=()):
    """The SSP's parameter bindings as one fmpy ParameterSet, each name prefixed by its
    component (simulate_ssp's `parameter_set` matches names by the component's path), with
    `overrides` (`component.variable=value`, Real) replacing or added to them."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd
    ps = ParameterSet(name="bindings")
    for c in find_components(read_ssd(str(ssp)).system):
        for binding in c.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    q = Parameter(name=f"{c.name}.{p.name}")
                    q.type, q.value = p.type, p.value
                    ps.parameters.append(q)
    for o in overrides:
        name, value = o.split("=")
        ps.parameters = [p for p in ps.parameters if p.name != name]
        q = Parameter(name=name)
        q.type, q.value = "Real", value
        ps.parameters.append(q)
    return ps


@pytest.mark.parametrize("name", SHIPPED)
@pytest.mark.parametrize("stop,step", [(STOP, STEP), (1.0, 2e-3)])
def test_simulate_ssp_runs_the_shipped_ssp_unchanged(name, stop, step):
    from fmpy.ssp.simulation import simulate_ssp
    r = simulate_ssp(str(ssp_path(name)), stop_time=stop, step_size=step)
    assert abs(len(r) - round(stop / step)) <= 1, len(r)
    for n in r.dtype.names:
        assert np.isfinite(r[n]).all(), (name, n)
    assert np.abs(r["plant.x"]).max() > 0, "the platform moved"


def cosim(*args):
    if not COSIM.exists():
        pytest.fail(f"{COSIM} not found: build it with `cargo build --release -p cosim`")
    return subprocess.run([str(COSIM), "run", *map(str, args)], capture_output=True, text=True)


def test_simulate_ssp_defaults_stop_where_cosim_jacobi_stops_at_that_step(tmp_path):
    """simulate_ssp's defaults (stop 1 s, step 10 ms: ten times the period the shipped gains are
    tuned for, with Jacobi's one-step delay) get past the start-up, and the loop then leaves the
    workspace: the plant refuses the step from t = 0.1 s near a singularity (fmi2Discard, rolled
    back). cosim --method jacobi at the same step stops at the same instant for the same reason:
    the sampled loop's physics, not the way simulate_ssp starts (which failed with fmi2Error at
    t = 0 before the start-up hold)."""
    from fmpy.fmi1 import FMICallException
    from fmpy.ssp.simulation import simulate_ssp
    ssp = ssp_path("PrrTriangle.ssp")
    with pytest.raises(FMICallException, match="status 2"):
        simulate_ssp(str(ssp))
    r = cosim(ssp, "--out", tmp_path / "jacobi10ms.csv", "--stop", 1, "--step", 0.01, "--method", "jacobi",
              "--ignore-bindings")
    assert r.returncode != 0 and "stopped early" in r.stderr and "at t = 0.1 s" in r.stderr, r.stderr


# simulate_ssp and `cosim --method jacobi` run the same algorithm but for simulate_ssp's first
# step, made with every input at 0 (the controller's start-up hold). With an exact encoder
# (plant.enc_res = 0) that step changes nothing: over 0.7 s at 1 ms the two agree to 2.7e-15 m
# and 1.6e-14 rad at most (every shipped SSP), asserted within EXACT_BOUND. With the shipped 1.5 um
# encoder the first step's sub-count difference of the measured positions is enough for the
# two loops to read a different count now and then, and each such flip is fed back (the
# switching term of eq. (11), the PID's integral, the adaptive estimates): measured over 0.7 s,
# PrrTriangle 2.2e-6 m and 1.4e-5 rad, _pid 1.2e-5 m and 6.4e-5 rad, _adaptive 1.1e-4 m
# (growing about linearly with time) and 6.7e-4 rad. The same loop in cosim alone parts as much
# from a change that flips a count: the plant's m_platform changed by 1e-6 relative moves
# q_true_3 of the adaptive run by 2.6e-5 m, of the PID run by 1.0e-5 m. So the quantized runs
# are compared with the error they are used to measure: the difference stays below
# FLIP_SHARE of the run's own largest joint (phi) error, about twice the worst measured share
# (adaptive: 1.1e-4 m of 0.83 mm, 13 %; phi 6.7e-4 of 5.3e-3 rad, 13 %).
EXACT_BOUND = 1e-12
FLIP_SHARE = 0.25
LAW = {"PrrTriangle.ssp": "1", "PrrTriangle_pid.ssp": "2", "PrrTriangle_adaptive.ssp": "3"}


def simulate_ssp_against_cosim_jacobi(tmp_path, name, overrides=()):
    """The largest |simulate_ssp - cosim --method jacobi| of each position (and phi) over the
    run of the shipped SSP `name`, both given the SSP's bindings and `overrides`
    (`component.variable=value`), and cosim's run."""
    from fmpy.ssp.simulation import simulate_ssp
    ssp = ssp_path(name)
    out = tmp_path / "jacobi.csv"
    sets = [a for o in overrides for a in ("--set", o)]
    r = cosim(ssp, "--out", out, "--stop", STOP, "--step", STEP, "--method", "jacobi", *sets)
    assert r.returncode == 0, r.stdout + r.stderr
    ours = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    params = bound_parameters(ssp, overrides)
    # The law the SSP binds is the one simulate_ssp runs (alone it would run the start values').
    assert {p.name: p.value for p in params.parameters}["controller.law"] == LAW[name]
    theirs = simulate_ssp(str(ssp), stop_time=STOP, step_size=STEP, parameter_set=params)
    # simulate_ssp's row k (time t_k) holds the values after the step, i.e. at t_{k+1}.
    n = len(theirs)
    assert n == len(ours) - 1
    worst = {k: float(np.abs(theirs[k] - ours[k][1:n + 1]).max()) for k in POSITIONS + ["plant.phi"]}
    print(f"{name} {list(overrides)}: max |simulate_ssp - cosim --method jacobi|: {worst}")
    return worst, ours


@pytest.mark.parametrize("name", SHIPPED)
def test_simulate_ssp_with_the_ssp_bindings_equals_cosim_jacobi_with_an_exact_encoder(tmp_path, name):
    worst, _ = simulate_ssp_against_cosim_jacobi(tmp_path, name, ["plant.enc_res=0"])
    assert max(worst.values()) <= EXACT_BOUND, worst


@pytest.mark.parametrize("name", SHIPPED)
def test_simulate_ssp_with_the_ssp_bindings_agrees_with_cosim_jacobi(tmp_path, name):
    worst, ours = simulate_ssp_against_cosim_jacobi(tmp_path, name)
    joint_error = max(float(np.abs(ours[f"plant.q_true_{i}"] - ours[f"trajectory.q_ref_{i}"]).max())
                      for i in (1, 2, 3))
    phi_error = float(np.abs(ours["plant.phi"] - ours["trajectory.phi_ref"]).max())
    print(f"{name}: largest joint error {joint_error:.3e} m, phi error {phi_error:.3e} rad")
    for k in POSITIONS:
        assert worst[k] <= FLIP_SHARE * joint_error, (k, worst[k], joint_error)
    assert worst["plant.phi"] <= FLIP_SHARE * phi_error, (worst["plant.phi"], phi_error)
