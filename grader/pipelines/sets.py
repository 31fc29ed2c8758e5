"""The coefficient sets a grade uses: the course's, the instructor's, then hidden ones."""

from __future__ import annotations

import numpy as np

from grader.config import GradeConfig
from grader.reference.effects import scene_needs
from grader.scenes.coefficients import CoefficientSet, hidden_sets, load_coefficient_sets
from grader.scenes.model import Scene


def grades_sh(scene: Scene) -> bool:
    """Whether any effect reads the SH coefficients: only then do hidden sets and the
    coefficient probes tell anything, so only then are they drawn."""
    return "sh_coefficients" in scene_needs(scene)


def coefficient_sets(scene: Scene, config: GradeConfig) -> tuple[CoefficientSet, ...]:
    """The sets a grade uses: the course's, the instructor's extra ones, then hidden ones."""
    course = load_coefficient_sets(scene.folder / scene.coefficients)
    extra = tuple(
        CoefficientSet(name, np.array(values, dtype=np.float64)) for name, values in config.extra_sets
    )
    hidden = hidden_sets(config.hidden_sets, config.hidden_seed) if grades_sh(scene) else ()
    return course + extra + hidden
