"""The study "where does synchronization pay?" (study/sync_map.py) in its smoke version: two
levels per factor on a LocalCluster of two workers. The table's cells are the medians of the
ratios recomputed here from the rows, and the demo plant's condition gives the ratio of three
independent `cosim.run`s of the demo system."""
import csv
import os
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT

try:
    import cosim
except ImportError:
    if os.environ.get("SYNCFMU_REQUIRE_ARTIFACTS"):
        raise
    pytest.skip("the cosim package is not installed (cargo xtask test installs it)", allow_module_level=True)

SSP = ROOT / "target" / "ssp" / "PrrTriangle.ssp"


def position_error_mm(res):
    return 1e3 * max(np.abs(res["plant.x"] - res["trajectory.x_ref"]).max(),
                     np.abs(res["plant.y"] - res["trajectory.y_ref"]).max())


def test_the_smoke_study_runs_on_dask_and_its_numbers_hold(tmp_path):
    if not SSP.exists():
        pytest.fail(f"{SSP} not found: run `cargo xtask ssp`")
    r = subprocess.run([sys.executable, str(ROOT / "tools" / "prr-study" / "sync_map.py"), "--smoke", "--workers", "2",
                        "--out-dir", str(tmp_path)], capture_output=True, text=True, timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "48 co-simulations (16 conditions x 3 controllers)" in r.stdout and "on Dask" in r.stdout
    maps = ["position_load_asym_at_1ms", "position_enc_period", "sync_load_asym_at_1ms", "sync_enc_period"]
    for m in maps:
        png = tmp_path / f"sync_map_{m}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    table = list(csv.DictReader(open(tmp_path / "sync_map" / "table.csv")))
    assert len(table) == 4 * 4 and all(float(c["ratio"]) > 0 for c in table)

    # The demo plant's condition at 1 ms (load 50 N on axis 2, a = 0.25, 1.5 um) is the demo
    # system itself: its rows give the ratio of three plain runs.
    rows = list(csv.DictReader(open(tmp_path / "sync_map" / "rows_T1ms.csv")))
    demo = [row for row in rows if row["plant.dist_force"] == "50.0" and row["plant.Fc_1"] == "15.0"
            and row["plant.enc_res"] == "1.5e-06"]
    assert sorted(row["set"] for row in demo) == ["adaptive", "pid", "synchronous"]
    direct = {s: position_error_mm(cosim.run(SSP, parameter_set=s)) for s in ("synchronous", "pid", "adaptive")}
    for row in demo:
        pos = max(float(row["max_x_mm"]), float(row["max_y_mm"]))
        assert pos == pytest.approx(direct[row["set"]], rel=1e-12), (row["set"], pos, direct)
    ratio = direct["synchronous"] / min(direct["pid"], direct["adaptive"])

    # The map cell (load 50, a = 0.25) is the median over the other factors' levels at 1 ms.
    cells = {(c["map"], c["x_value"], c["y_value"]): c for c in table}
    cell = cells[("position_load_asym_at_1ms", "50", "0.25")]
    ratios = []
    for period in ("1",):
        by = {}
        for row in csv.DictReader(open(tmp_path / "sync_map" / f"rows_T{period}ms.csv")):
            if row["plant.dist_force"] == "50.0" and row["plant.Fc_1"] == "15.0":
                pos = max(float(row["max_x_mm"]), float(row["max_y_mm"]))
                by.setdefault(row["sample"], {})[row["set"]] = pos
        for k, v in by.items():
            ratios.append(v["synchronous"] / min(v["pid"], v["adaptive"]))
            if period == "1" and k == demo[0]["sample"]:
                assert ratios[-1] == pytest.approx(ratio, rel=1e-12)
    assert int(cell["n"]) == len(ratios) == 2
    assert float(cell["ratio"]) == np.median(ratios)
