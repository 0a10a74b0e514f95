"""Both validators on every FMU: fmpy validate (exit code = number of problems) and
fmutool -check (fmu-manipulation-toolbox)."""
import pathlib
import subprocess
import sys

import pytest

from conftest import fmu_path

FMUS = ["SyncController", "PrrPlant", "PrrTrajectory",
        "SyncController2", "SyncController4", "SyncController6",
        "HexapodPlant", "HexapodTrajectory"]


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validate(name):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(fmu_path(name)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("name", FMUS)
def test_fmpy_validate_cli(name):
    r = subprocess.run([str(pathlib.Path(sys.executable).parent / "fmpy"), "validate", str(fmu_path(name))],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "No problems found" in r.stdout


@pytest.mark.parametrize("name", FMUS)
def test_fmutool_check(name):
    r = subprocess.run([str(pathlib.Path(sys.executable).parent / "fmutool"), "-check", "-input", str(fmu_path(name))], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "No semantic error" in out and "compliant with FMI-2.0" in out, out
    assert "ERROR" not in out, out


# The FMI 3.0 FMUs (target/fmu/3.0/, the same model identifiers).
FMUS3 = ["3.0/SyncController", "3.0/PrrPlant", "3.0/PrrTrajectory",
         "3.0/HexapodPlant", "3.0/HexapodTrajectory"]


@pytest.mark.parametrize("name", FMUS3)
def test_fmpy_validate_fmi3(name):
    from fmpy.validation import validate_fmu
    problems = validate_fmu(str(fmu_path(name)))
    assert problems == [], "\n".join(problems)


@pytest.mark.parametrize("name", FMUS3)
def test_fmutool_check_fmi3(name):
    r = subprocess.run([str(pathlib.Path(sys.executable).parent / "fmutool"), "-check", "-input", str(fmu_path(name))], capture_output=True, text=True)
    out = r.stdout + r.stderr
    assert r.returncode == 0, out
    assert "No semantic error" in out and "compliant with FMI-3.0" in out, out
    assert "ERROR" not in out, out


# The platforms `cargo xtask test` built (SYNCFMU_PLATFORMS: their FMI 3.0 folders, e.g.
# "x86_64-windows,aarch64-linux"): every FMU must carry their binaries, so the validators above
# ran on the multi-platform FMUs. FMI 2.0 folder of each (None: no FMI 2.0 binary).
FMI2_FOLDER = {"x86_64-windows": "win64", "aarch64-linux": "aarch64-linux",
               "x86_64-darwin": "darwin64", "aarch64-darwin": None}
SUFFIX = {"windows": ".dll", "linux": ".so", "darwin": ".dylib"}


@pytest.mark.parametrize("name", FMUS + FMUS3)
def test_every_fmu_carries_the_built_platforms(name):
    import os
    import zipfile
    platforms = [p for p in os.environ.get("SYNCFMU_PLATFORMS", "").split(",") if p]
    if not platforms:
        pytest.skip("SYNCFMU_PLATFORMS unset: run under cargo xtask test")
    names = set(zipfile.ZipFile(fmu_path(name)).namelist())
    ident = name.split("/")[-1]
    fmi3 = name.startswith("3.0/")
    for p in ["x86_64-linux"] + platforms:
        folder = p if fmi3 else {"x86_64-linux": "linux64", **FMI2_FOLDER}[p]
        if folder is None:
            continue
        entry = f"binaries/{folder}/{ident}{SUFFIX[p.split('-')[1]]}"
        assert entry in names, f"{name} lacks {entry}: {sorted(n for n in names if n.startswith('binaries/'))}"
