"""Our SSPs, unchanged, in the Open Simulation Platform's masters (docs/interop.md):
- Ecos (`ecospy`) and libcosim (`libcosimpy`) run PrrTriangle.ssp, PrrTriangle_pid.ssp and
  PrrTriangle_adaptive.ssp (one law bound each, as `cargo xtask ssp` packs them);
- the law selector read back from the running controller is the law of the file;
- x, y, phi and the joint positions agree with `cosim run --method jacobi` (both masters step
  Jacobi-style) on the common communication points, within TOL;
- the FMI 3.0 triangle: what each master does with PrrTriangle3.ssp;
- the hexapod's circle, HexapodCircle.ssp, _pid and _adaptive (FMI 2.0), the same way over its
  first HEX_STOP seconds: the platform's position and orientation and the six leg lengths.
A master whose package cannot be loaded is skipped with one line naming it."""
import subprocess

import numpy as np
import pytest

from conftest import ROOT
import osp_masters

SSP_DIR = ROOT / "target" / "ssp"
COSIM = ROOT / "target" / "release" / "cosim"
STOP, STEP = 0.7, 1e-3
LAWS = [("synchronous", 1, "PrrTriangle.ssp"), ("pid", 2, "PrrTriangle_pid.ssp"),
        ("adaptive", 3, "PrrTriangle_adaptive.ssp")]
# The masters run the same FMUs with the same parameters and the same stepping (Jacobi, the
# initial exchange repeated once per component), so what is left is the communication times
# they pass to fmi2DoStep (Ecos accumulates t += h, 5.6e-16 s late at 0.7 s; libcosim counts
# integer nanoseconds; cosim computes t0 + k h) and the order of their own arithmetic, which the
# closed loop carries on: measured 1.7e-12 (phi, rad) and 6.1e-13 m at most (Ecos, PID set).
# TOL keeps a factor 6 over that; a difference in the semantics (one initial exchange instead
# of three) moves x by up to 8.7e-7 m, 9e4 times TOL, and a parameter set not applied by far
# more.
TOL = 1e-11  # m, and rad for phi
# The hexapod's circle: its first 0.5 s (the 0.25 s ramp and a quarter turn at full speed), with
# the same TOL for the same reasons: measured 5.4e-13 at most (a quaternion component, Ecos), 1.7e-13 m
# on the legs, a factor 18 below TOL. The closed loop carries the masters' rounding on and grows
# it while the platform moves: 2.0e-12 at 0.75 s, 7.5e-12 at the end of the motion (1.25 s), then
# flat at rest (Ecos, pid), too close to TOL to tell rounding from a change of semantics, so the
# comparison stops at 0.5 s (a run's cost is mostly loading the FMUs: 0.5 s of Ecos or libcosim
# per law either way).
HEX_STOP = 0.5
HEX_LAWS = [("synchronous", 1, "HexapodCircle.ssp"), ("pid", 2, "HexapodCircle_pid.ssp"),
            ("adaptive", 3, "HexapodCircle_adaptive.ssp")]


_JACOBI = {}  # (ssp_name, stop) -> the results of cosim_jacobi: each run once for both masters


def cosim_jacobi(tmp_path, ssp_name, stop=STOP):
    """`cosim run --method jacobi` of the plant's outputs (run once per file and stop time)."""
    key = (ssp_name, stop)
    if key not in _JACOBI:
        _JACOBI[key] = _run_cosim_jacobi(tmp_path, ssp_name, stop)
    return _JACOBI[key]


def _run_cosim_jacobi(tmp_path, ssp_name, stop):
    out = tmp_path / f"{ssp_name}.csv"
    r = subprocess.run([str(COSIM), "run", str(SSP_DIR / ssp_name), "--method", "jacobi", "--out", str(out),
                        "--stop", str(stop), "--step", str(STEP), "--output", "plant.*"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    return np.genfromtxt(out, delimiter=",", names=True, deletechars="")


def need(ssp_name):
    p = SSP_DIR / ssp_name
    if not p.exists():
        pytest.fail(f"{p} not found: run `cargo xtask ssp`")
    if not COSIM.exists():
        pytest.fail(f"{COSIM} not found: build it with `cargo build --release -p cosim`")
    return p


def worst_difference(ours, times, cols):
    """The largest |theirs - ours| over the outputs at the common communication points."""
    t_ours = ours["time"]
    worst = {}
    for name, values in cols.items():
        at = np.searchsorted(t_ours, times - 1e-9)
        common = np.abs(t_ours[np.minimum(at, len(t_ours) - 1)] - times) < 1e-9
        assert common.sum() >= len(times) - 1, f"{common.sum()} common points of {len(times)}"
        worst[name] = float(np.abs(values[common] - ours[name][at[common]]).max())
    return worst


# Each master: (its name and package, whether it loads, how it runs a system file for a time
# with the plant outputs given).
MASTERS = {
    "Ecos": ("ecospy", osp_masters.ecos_available,
             lambda ssp, law, stop, outputs: osp_masters.run_ecos(ssp, law, stop, STEP, outputs)),
    "libcosim": ("libcosimpy", osp_masters.libcosim_available,
                 lambda ssp, law, stop, outputs: osp_masters.run_libcosim(ssp, stop, STEP, outputs)),
}


def check_master_runs_unchanged(tmp_path, master, law, value, ssp_name, stop, outputs):
    """`master` runs `ssp_name` with the law of the file and agrees with cosim --method jacobi."""
    package, available, run = MASTERS[master]
    why = available()
    if why:
        pytest.skip(f"{master} ({package}) not available: {why}")
    ssp = need(ssp_name)
    times, cols, got_law = run(ssp, law, stop, outputs)
    assert got_law == value, f"{master} ran law {got_law}, the file binds {value} ({law})"
    worst = worst_difference(cosim_jacobi(tmp_path, ssp_name, stop), times, cols)
    print(f"{master}, {ssp_name}: largest difference from cosim --method jacobi: {max(worst.values()):.3e} ({worst})")
    assert max(worst.values()) <= TOL, worst


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("law,value,ssp_name", LAWS, ids=[l[0] for l in LAWS])
def test_master_runs_each_law_unchanged(tmp_path, master, law, value, ssp_name):
    check_master_runs_unchanged(tmp_path, master, law, value, ssp_name, STOP, osp_masters.OUTPUTS)


@pytest.mark.parametrize("master", list(MASTERS))
@pytest.mark.parametrize("law,value,ssp_name", HEX_LAWS, ids=[l[0] for l in HEX_LAWS])
def test_master_runs_the_hexapod_circle_unchanged(tmp_path, master, law, value, ssp_name):
    check_master_runs_unchanged(tmp_path, master, law, value, ssp_name, HEX_STOP, osp_masters.HEXAPOD_OUTPUTS)


@pytest.mark.xfail(strict=True, reason="Ecos 0.7.2 reads an FMI 3.0 array as one scalar: controller::tau reads 0.0 "
                   "and tau[1] does not exist, so the plant never receives the force (docs/interop.md)")
def test_ecos_runs_the_fmi3_triangle(tmp_path):
    why = osp_masters.ecos_available()
    if why:
        pytest.skip(f"Ecos (ecospy) not available: {why}")
    ssp = need("PrrTriangle3.ssp")
    times, cols, _ = osp_masters.run_ecos(ssp, "synchronous", STOP, STEP, outputs=["x", "y", "phi"])
    worst = worst_difference(cosim_jacobi(tmp_path, "PrrTriangle3.ssp"), times, cols)
    assert max(worst.values()) <= TOL, worst


@pytest.mark.xfail(strict=True, raises=AssertionError,
                   reason="libcosim 0.0.6 does not load an SSP of FMI 3.0 FMUs (docs/interop.md)")
def test_libcosim_loads_the_fmi3_triangle():
    why = osp_masters.libcosim_available()
    if why:
        pytest.skip(f"libcosim (libcosimpy) not available: {why}")
    from libcosimpy.CosimExecution import CosimExecution
    CosimExecution.from_ssp_file(str(need("PrrTriangle3.ssp")), step_size=int(STEP * 1e9))
