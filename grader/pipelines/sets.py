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


def submission_seed(installation_seed: int, drawn_from: str) -> int:
    """The seed of one submission's hidden sets: drawn from the installation's secret and
    `drawn_from`, the source's hash for a self-check (the same source gets the same sets,
    and no fixed target exists that repeated uploads could estimate) or the caller's
    `GradeConfig.hidden_draw` for a grade of record (the same participant gets the same
    sets whatever the file says: its comments cannot shop for easier ones)."""
    digest = hashlib.sha256(f"{installation_seed}:{drawn_from}".encode()).digest()
    return int.from_bytes(digest[:8], "big")


def coefficient_sets(
    scene: Scene, config: GradeConfig, source_sha256: str = ""
) -> tuple[CoefficientSet, ...]:
    """The sets a grade uses: the course's, the instructor's extra ones, then hidden ones
    (per participant when the config names one, else per source when its hash is given)."""
    course = load_coefficient_sets(scene.folder / scene.coefficients)
    extra = tuple(
        CoefficientSet(name, np.array(values, dtype=np.float64)) for name, values in config.extra_sets
    )
    # A name that is never a hex hash: a participant cannot collide with a source.
    drawn_from = f"record\0{config.hidden_draw}" if config.hidden_draw else source_sha256
    seed = submission_seed(config.hidden_seed, drawn_from) if drawn_from else config.hidden_seed
    hidden = hidden_sets(config.hidden_sets, seed) if grades_sh(scene) else ()
    return course + extra + hidden
