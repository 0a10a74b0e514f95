"""Both validators on every FMU: fmpy validate (exit code = number of problems) and
fmutool -check (fmu-manipulation-toolbox)."""
import pathlib
import subprocess
import sys

import pytest

from conftest import fmu_path

FMUS = ["SyncController", "PrrPlant", "PrrTrajectory",
        "SyncController2", "SyncController4", "SyncController6"]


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
FMUS3 = ["3.0/SyncController", "3.0/PrrPlant", "3.0/PrrTrajectory"]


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
