"""The coefficient sets a grade uses: the course's, the instructor's, then hidden ones."""

from __future__ import annotations

import hashlib

import numpy as np

from grader.config import GradeConfig
from grader.reference.effects import scene_needs
from grader.scenes.coefficients import CoefficientSet, hidden_sets, load_coefficient_sets
from grader.scenes.model import Scene


def grades_sh(scene: Scene) -> bool:
    """Whether any effect reads the SH coefficients: only then do hidden sets and the
    coefficient probes tell anything, so only then are they drawn."""
    return "sh_coefficients" in scene_needs(scene)


def submission_seed(installation_seed: int, source_sha256: str) -> int:
    """The seed of one submission's hidden sets: drawn from the installation's secret and
    the source's hash, so the same source gets the same sets (a regrade reproduces its
    grade) and no fixed target exists that repeated uploads could estimate."""
    digest = hashlib.sha256(f"{installation_seed}:{source_sha256}".encode()).digest()
    return int.from_bytes(digest[:8], "big")


def coefficient_sets(
    scene: Scene, config: GradeConfig, source_sha256: str = ""
) -> tuple[CoefficientSet, ...]:
    """The sets a grade uses: the course's, the instructor's extra ones, then hidden ones
    (per submission when its source's hash is given)."""
    course = load_coefficient_sets(scene.folder / scene.coefficients)
    extra = tuple(
        CoefficientSet(name, np.array(values, dtype=np.float64)) for name, values in config.extra_sets
    )
    seed = submission_seed(config.hidden_seed, source_sha256) if source_sha256 else config.hidden_seed
    hidden = hidden_sets(config.hidden_sets, seed) if grades_sh(scene) else ()
    return course + extra + hidden
