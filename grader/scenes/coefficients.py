"""SH coefficient sets: what a set is, and the sets of a coefficient file (the course's
ten light probes).  Data only: hidden sets are drawn by the policy that decides them,
grader/pipelines/hidden_sets.py."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.errors import SceneError
from grader.scenes.coefficient_files import read_coefficient_file
from grader.scenes.set_rules import order_problem


@dataclass(frozen=True, eq=False)
class CoefficientSet:
    name: str
    coefficients: NDArray[np.float64]  # (9, 3): sh[0..8], RGB
    hidden: bool = False

    def public_name(self, index: int) -> str:
        return f"hidden #{index + 1}" if self.hidden else self.name


@lru_cache(maxsize=8)
def load_coefficient_sets(path: Path) -> tuple[CoefficientSet, ...]:
    """The sets of a file, for grading: each one's order-2 part (sh[0..8])."""
    sets = read_coefficient_file(path)
    for name, c in sets:
        if (problem := order_problem(name, c.shape[0])) is not None:
            raise SceneError(f"{path.name}: {problem.en}")
    frozen = []
    for name, c in sets:
        order2 = c[:9].copy()
        order2.setflags(write=False)  # cached and shared: nobody may change them
        frozen.append(CoefficientSet(name, order2))
    return tuple(frozen)
