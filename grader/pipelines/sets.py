"""The coefficient sets a grade uses: the course's, the instructor's, then hidden ones."""

from __future__ import annotations

import numpy as np

from grader.config import GradeConfig
from grader.pipelines.hidden_sets import submission_hidden_sets
from grader.scenes.coefficients import CoefficientSet, load_coefficient_sets
from grader.scenes.model import Scene


def coefficient_sets(
    scene: Scene, config: GradeConfig, source_sha256: str = ""
) -> tuple[CoefficientSet, ...]:
    """The sets a grade uses: the course's, the instructor's extra ones, then the hidden
    ones this submission meets (grader/pipelines/hidden_sets.py decides which)."""
    course = load_coefficient_sets(scene.folder / scene.coefficients)
    extra = tuple(
        CoefficientSet(name, np.array(values, dtype=np.float64)) for name, values in config.extra_sets
    )
    return course + extra + submission_hidden_sets(scene, config, source_sha256)
