"""The Python package `cosim` (python/, installed into the venv by `cargo xtask test`):
1. `cosim.run` gives the values of `cosim run`'s CSV bit for bit (every parameter set, the
   other methods, overrides, a bare FMU, a run an FMU ends early);
2. errors are `cosim.CosimError` with the master's and the FMU's message (a bad path, a bad
   parameter set, a bad override, an FMU that fails mid-run: its rows are kept);
3. the GIL is released while co-simulating: a Python thread keeps running during a run;
4. `cosim.sweep` writes the CSV of `prr-study sweep`, byte for byte; failed runs are rows;
5. the same for FMI 3.0 (target/ssp/PrrTriangle3.ssp, the FMI 3.0 FMUs): `cosim.run` equals the
   CLI's CSV bit for bit (arrays as `comp.var[i]` columns, an element set with `var[i]`, the
   structural parameter `n` set on a bare FMU, a size mismatch raised), and equals the FMI 2.0
   triangle's values bit for bit;
6. `output=` selects the columns of `cosim run --output`, bit for bit."""
import os
import subprocess
import threading
import time

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT

try:
    import cosim
except ImportError:
    # `cargo xtask test` installs the package: there, its absence fails.
    if os.environ.get("SYNCFMU_REQUIRE_ARTIFACTS"):
        raise
    pytest.skip("the cosim package is not installed (cargo xtask test builds and installs it)", allow_module_level=True)

SSP = ROOT / "target" / "ssp" / "PrrTriangle.ssp"
SSP3 = ROOT / "target" / "ssp" / "PrrTriangle3.ssp"
FMU3_DIR = FMU_DIR / "3.0"
COSIM = ROOT / "target" / "release" / "cosim"
STUDY = ROOT / "target" / "release" / "prr-study"
# A reference of joint 2 comes within 0.0203 m of zero at t = 0.256 s: the synchronous
# controller's inverse-reference coupling refuses it there (fmi2Error from fmi2GetReal).
FAIL_MID_RUN = {"controller.q_ref_min": 0.0203}


def need(path, how):
    if not path.exists():
        pytest.fail(f"{path} not found: {how}")


def cli(tmp_path, system, *args, ok=True):
    need(COSIM, "build it with `cargo build --release -p cosim`")
    out = tmp_path / "cli.csv"
    r = subprocess.run([str(COSIM), "run", str(system), "--out", str(out), *args],
                       capture_output=True, text=True)
    assert (r.returncode == 0) == ok, r.stdout + r.stderr
    lines = out.read_text().splitlines()
    names = [n.strip('"') for n in lines[0].split(",")]
    rows = np.array([[float(x) for x in line.split(",")] for line in lines[1:]]).reshape(-1, len(names))
    return names, rows, r.stderr


def assert_bit_equal(res, names, rows):
    assert ["time"] + res.names == names
    assert res.values.shape == (rows.shape[0], len(names) - 1)
    # Bit for bit: the CSV holds the shortest text that reads back to the same f64.
    assert np.array_equal(res.time.view(np.uint64), rows[:, 0].view(np.uint64))
    assert np.array_equal(res.values.view(np.uint64), np.ascontiguousarray(rows[:, 1:]).view(np.uint64))


@pytest.mark.parametrize("set_name", ["synchronous", "pid", "adaptive"])
def test_run_equals_the_cli_csv_bit_for_bit(tmp_path, set_name):
    need(SSP, "run `cargo xtask ssp`")
    names, rows, _ = cli(tmp_path, SSP, "--parameter-set", set_name)
    res = cosim.run(SSP, parameter_set=set_name)
    assert res.status == "completed" and "stop time" in res.message
    assert rows.shape[0] == 701
    assert_bit_equal(res, names, rows)
    assert np.array_equal(res["plant.x"], rows[:, names.index("plant.x")])


def test_run_with_overrides_methods_and_times_equals_the_cli(tmp_path):
    need(SSP, "run `cargo xtask ssp`")
    names, rows, _ = cli(tmp_path, SSP, "--method", "gauss-seidel", "--step", "0.002", "--start", "0.1",
                         "--stop", "0.5", "--set", "plant.dist_force=150.5", "--set", "controller.Kp_1=12345.0")
    res = cosim.run(str(SSP), set={"plant.dist_force": 150.5, "controller.Kp_1": 12345.0},
                    step=0.002, start=0.1, stop=0.5, method="gauss-seidel")
    assert_bit_equal(res, names, rows)
    assert res.time[0] == 0.1 and res.time[-1] == 0.5
    jac = cosim.run(SSP, method="jacobi", stop=0.2)
    names, rows, _ = cli(tmp_path, SSP, "--method", "jacobi", "--stop", "0.2")
    assert_bit_equal(jac, names, rows)


def test_output_selects_the_clis_columns_bit_for_bit(tmp_path):
    need(SSP, "run `cargo xtask ssp`")
    names, rows, _ = cli(tmp_path, SSP, "--output", "plant.*,controller.tau_*", "--stop", "0.2")
    assert names[0] == "time" and all(n.startswith(("plant.", "controller.tau_")) for n in names[1:])
    for output in (["plant.*", "controller.tau_*"], "plant.*, controller.tau_*"):
        assert_bit_equal(cosim.run(SSP, output=output, stop=0.2), names, rows)
    # Empty: time only; a name that selects nothing raises, naming it.
    assert cosim.run(SSP, output=[], stop=0.01).names == []
    with pytest.raises(cosim.CosimError, match="'plant.nothing' selects no variable"):
        cosim.run(SSP, output=["plant.x", "plant.nothing"], stop=0.01)
    with pytest.raises(TypeError, match="output"):
        cosim.run(SSP, output=3, stop=0.01)


def test_a_bare_fmu_runs_as_the_cli_runs_it(tmp_path):
    fmu = FMU_DIR / "PrrTrajectory.fmu"
    need(fmu, "run `cargo xtask fmu`")
    names, rows, _ = cli(tmp_path, fmu, "--stop", "0.3")
    res = cosim.run(fmu, stop=0.3)
    assert_bit_equal(res, names, rows)
    assert "x_ref" in res.names  # a bare FMU's columns carry no component prefix


def test_a_plant_singularity_mid_run_raises_with_component_time_and_reason(tmp_path):
    # Until issue 18 the engine set fmi2Terminated on every Discard, and this crash was a
    # result with status "terminated"; the plant's singularity is a failure, not an end.
    need(SSP, "run `cargo xtask ssp`")
    sets = ["--set", "plant.dist_force=2000", "--set", "plant.dist_start=0.1", "--stop", "0.3"]
    names, rows, _ = cli(tmp_path, SSP, *sets, ok=False)
    with pytest.raises(cosim.CosimError) as e:
        cosim.run(SSP, set={"plant.dist_force": 2000, "plant.dist_start": 0.1}, stop=0.3)
    text = str(e.value)
    assert "component 'plant' could not complete the step" in text and "at t = 0.1" in text
    # The FMU's own words (logged by the plant) come with it.
    assert "type-II singularity" in text and any("type-II singularity" in m for m in e.value.result.log)
    assert e.value.result.status == "error"
    assert_bit_equal(e.value.result, names, rows)


def test_a_missing_system_raises_with_the_path():
    with pytest.raises(cosim.CosimError, match="no/such/system.ssp") as e:
        cosim.run("/no/such/system.ssp")
    assert e.value.result is None


def test_a_bad_parameter_set_raises_naming_it():
    need(SSP, "run `cargo xtask ssp`")
    with pytest.raises(cosim.CosimError, match="nonexistent") as e:
        cosim.run(SSP, parameter_set="nonexistent")
    assert "PrrTriangle.ssp" in str(e.value)
    with pytest.raises(cosim.CosimError, match="no variable 'no_such_gain'"):
        cosim.run(SSP, set={"controller.no_such_gain": 1.0})
    with pytest.raises(cosim.CosimError, match="expected component.variable=value"):
        cosim.run(SSP, set={"nodot": 1.0})
    with pytest.raises(ValueError, match="expected 'ordered', 'gauss-seidel' or 'jacobi'"):
        cosim.run(SSP, method="newton")
    with pytest.raises(TypeError, match="bool, int, float or str"):
        cosim.run(SSP, set={"plant.dist_force": [1.0]})
    with pytest.raises(cosim.CosimError, match="bare FMU"):
        cosim.run(FMU_DIR / "PrrTrajectory.fmu", parameter_set="pid")


def test_an_fmu_failing_mid_run_raises_its_message_and_keeps_the_rows(tmp_path):
    need(SSP, "run `cargo xtask ssp`")
    names, rows, err = cli(tmp_path, SSP, "--parameter-set", "synchronous",
                           "--set", "controller.q_ref_min=0.0203", ok=False)
    assert "too close to zero" in err
    with pytest.raises(cosim.CosimError) as e:
        cosim.run(SSP, parameter_set="synchronous", set=FAIL_MID_RUN)
    text = str(e.value)
    assert "at t = 0.256" in text and "fmi2GetReal" in text and "'controller'" in text
    assert "reference of joint 2 is too close to zero" in text  # the FMU's message
    partial = e.value.result
    assert partial.status == "error" and rows.shape[0] == 256
    assert_bit_equal(partial, names, rows)


def test_the_gil_is_released_while_co_simulating():
    need(SSP, "run `cargo xtask ssp`")
    done = {}

    def long_run():
        t0 = time.perf_counter()
        done["result"] = cosim.run(SSP, stop=60.0)
        done["seconds"] = time.perf_counter() - t0

    worker = threading.Thread(target=long_run)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        sum(range(1000))  # Python work that needs the GIL
    worker.join()
    assert done["result"].status == "completed" and done["result"].time[-1] == 60.0
    assert done["seconds"] > 0.3, done
    gaps = np.diff(ticks)
    # Holding the GIL would freeze this loop for the whole run; released, it ticks on.
    assert len(ticks) > 100 and gaps.max() < 0.5 * done["seconds"], (len(ticks), gaps.max(), done["seconds"])


def test_sweep_writes_the_csv_of_prr_study_sweep(tmp_path):
    need(SSP, "run `cargo xtask ssp`")
    need(STUDY, "build it with `cargo build --release -p prr-study`")
    cli_out = tmp_path / "cli.csv"
    args = ["--grid", "plant.dist_force=0,2000", "--grid", "plant.dist_start=0.1",
            "--plants", "3", "--seed", "7", "--stop", "0.3"]
    r = subprocess.run([str(STUDY), "sweep", str(SSP), *args, "--out", str(cli_out)],
                       capture_output=True, text=True)
    # The 2 kN load drives the platform out of its workspace: those runs fail, the CLI says so.
    assert r.returncode == 1 and "stopped early" in r.stderr, r.stdout + r.stderr
    py_out = tmp_path / "py.csv"
    s = cosim.sweep(SSP, grid={"plant.dist_force": [0, 2000], "plant.dist_start": [0.1]},
                    plants=3, seed=7, stop=0.3, out=py_out, threads=2)
    assert py_out.read_bytes() == cli_out.read_bytes()
    assert len(s.rows) == 3 * 2 * 3 and s.columns == cli_out.read_text().splitlines()[0].split(",")
    failed = s.failed
    # Only 2 kN loads fail (the randomized plants draw their own load start), as many as the CLI told.
    assert failed and all(r[2][0][2] == "2000" for r in failed)
    assert f"error: {len(failed)} of the runs stopped early" in r.stderr
    assert all(st == "ok" for st, r in zip(s.status, s.rows) if r[2][0][2] == "0")
    assert np.isnan(s.metrics[[i for i, r in enumerate(s.rows) if r[3] is None]]).all()
    # The plan does not depend on the threads: one thread, the same rows.
    assert cosim.sweep(SSP, grid={"plant.dist_force": [0, 2000], "plant.dist_start": [0.1]},
                       plants=3, seed=7, stop=0.3, threads=1).rows == s.rows


@pytest.mark.parametrize("set_name", ["synchronous", "pid", "adaptive"])
def test_fmi3_run_equals_the_cli_csv_and_the_fmi2_triangle_bit_for_bit(tmp_path, set_name):
    need(SSP3, "run `cargo xtask ssp`")
    names, rows, _ = cli(tmp_path, SSP3, "--parameter-set", set_name)
    res = cosim.run(SSP3, parameter_set=set_name)
    assert res.status == "completed" and "stop time" in res.message
    assert rows.shape[0] == 701
    assert_bit_equal(res, names, rows)
    assert "controller.tau[3]" in res.names and "controller.tau_3" not in res.names
    assert np.array_equal(res["plant.q[2]"], rows[:, names.index("plant.q[2]")])
    # The FMI 2.0 triangle's values, column by column (FMI 2.0 names `var_i` for `var[i]`).
    res2 = cosim.run(SSP, parameter_set=set_name)
    flat = [n.replace("[", "_").rstrip("]") for n in res.names]
    assert sorted(flat) == sorted(res2.names)
    for n, f in zip(res.names, flat):
        assert np.array_equal(res[n].view(np.uint64), res2[f].view(np.uint64)), n


def test_fmi3_overrides_of_elements_methods_and_times_equal_the_cli(tmp_path):
    need(SSP3, "run `cargo xtask ssp`")
    names, rows, _ = cli(tmp_path, SSP3, "--parameter-set", "pid", "--method", "gauss-seidel", "--step", "0.002",
                         "--start", "0.1", "--stop", "0.5", "--set", "plant.dist_force=150.5",
                         "--set", "controller.Kp[1]=12345.0")
    res = cosim.run(SSP3, parameter_set="pid", set={"plant.dist_force": 150.5, "controller.Kp[1]": 12345.0},
                    step=0.002, start=0.1, stop=0.5, method="gauss-seidel")
    assert_bit_equal(res, names, rows)
    plain = cosim.run(SSP3, parameter_set="pid", set={"plant.dist_force": 150.5},
                      step=0.002, start=0.1, stop=0.5, method="gauss-seidel")
    assert not np.array_equal(plain["controller.tau[1]"], res["controller.tau[1]"])  # the set reached Kp[1]
    names, rows, _ = cli(tmp_path, SSP3, "--method", "jacobi", "--stop", "0.2")
    assert_bit_equal(cosim.run(SSP3, method="jacobi", stop=0.2), names, rows)


def test_fmi3_structural_parameter_on_a_bare_fmu_and_a_size_mismatch(tmp_path):
    fmu = FMU3_DIR / "SyncController.fmu"
    need(fmu, "run `cargo xtask fmu`")
    names, rows, _ = cli(tmp_path, fmu, "--stop", "0.05", "--set", "n=5")
    res = cosim.run(fmu, stop=0.05, set={"n": 5})
    assert_bit_equal(res, names, rows)
    assert [n for n in res.names if n.startswith("tau[")] == [f"tau[{i}]" for i in range(1, 6)]
    need(SSP3, "run `cargo xtask ssp`")
    with pytest.raises(cosim.CosimError, match="the arrays differ in size"):
        cosim.run(SSP3, set={"controller.n": 4}, stop=0.01)
