"""cosim: the co-simulation master of syncfmu from Python.

- ``run(system, ...)``: one co-simulation of an SSP system or a bare FMU, as ``cosim run``
  does; a ``Result`` with ``names``, ``time``, ``values`` (numpy) and ``status``/``message``.
- ``sweep(system, ...)``: the sweep of ``prr-study sweep`` (grid plus seeded randomized
  plants), in threads; ``cosim.dask.sweep`` runs the same plan on a Dask cluster.
- ``CosimError``: setup failures and runs an FMU stopped, with the FMU's message.

The GIL is released while co-simulating.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Optional, Sequence, Union

import numpy as np

from ._cosim import CosimError, Result, Study, run

__all__ = ["CosimError", "Result", "Study", "SweepResult", "run", "sweep", "grid_specs"]


def _text(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def grid_specs(grid: Union[None, Mapping[str, Sequence], Sequence[str]]) -> list:
    """Grids as ``prr-study sweep --grid`` takes them: ``{"comp.var": [v1, v2]}`` or texts
    ``"comp.var=v1,v2"``."""
    if grid is None:
        return []
    if isinstance(grid, Mapping):
        return [f"{k}={','.join(_text(v) for v in vs)}" for k, vs in grid.items()]
    return [str(g) for g in grid]


@dataclass
class SweepResult:
    """The rows of a sweep in plan order: ``columns`` as in the CSV, ``metrics`` an array of
    the metric columns (NaN where the run failed), ``status`` "ok" or the error per row."""

    columns: list
    rows: list = field(repr=False)
    metric_names: list = field(default_factory=list)
    #: Dask tasks that failed as a whole: (chunk index, error) (see cosim.dask).
    task_errors: list = field(default_factory=list)

    @property
    def metrics(self) -> np.ndarray:
        n = len(self.metric_names)
        return np.array(
            [r[3] if r[3] is not None else [np.nan] * n for r in self.rows], dtype=float
        ).reshape(len(self.rows), n)

    @property
    def status(self) -> list:
        return [r[4] for r in self.rows]

    @property
    def failed(self) -> list:
        """The rows whose run failed."""
        return [r for r in self.rows if r[3] is None]


def _open(system) -> Study:
    return Study(str(system))


def plan(system, sets=None, grid=None, plants: int = 0, seed: int = 1, study: Optional[Study] = None):
    """The tasks of a sweep, in the CSV's order (see ``Study.plan``)."""
    study = study or _open(system)
    sets = list(sets) if sets else Study.controllers()
    return study.plan(sets, grid_specs(grid), plants, seed)


def _result(study: Study, rows: list, out=None) -> SweepResult:
    point_names = [f"{c}.{v}" for c, v, _ in rows[0][2]] if rows else []
    columns = study.header(point_names)
    if out is not None:
        study.write_csv(rows, str(out))
    metric_names = columns[2 + len(point_names) : -1]
    return SweepResult(columns=columns, rows=rows, metric_names=metric_names)


def sweep(
    system,
    sets: Optional[Sequence[str]] = None,
    grid=None,
    plants: int = 0,
    seed: int = 1,
    stop: float = 0.7,
    step: float = 1e-3,
    threads: Optional[int] = None,
    out=None,
) -> SweepResult:
    """``prr-study sweep`` from Python: the same plan, the same rows (and, with ``out``, the
    same CSV). A failed run is a row with its error, it does not stop the others."""
    study = _open(system)
    tasks = plan(system, sets, grid, plants, seed, study=study)
    rows = study.run(tasks, stop, step, threads)
    return _result(study, rows, out)
