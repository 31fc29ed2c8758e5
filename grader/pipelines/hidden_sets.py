"""The hidden-set policy, all of it: which grades meet hidden sets, the seed each
submission's come from, how a set is drawn, and what a student may see of them.

Hidden sets are drawn from a seed the instructor keeps, so a shader with one probe's
coefficients pasted in as constants fails them.  They are physically plausible: each
comes from a positive radiance distribution (a sky term plus a few lights), and its
order-2 irradiance is non-negative over the whole sphere.  A student sees a hidden
frame as pass or fail only and never the seed or the instructor's coefficients: with
either, or with a hidden frame's errors over repeated uploads, the sets could be
computed or estimated (docs/grading.md, "Hidden sets").
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.reference.effects import scene_needs
from grader.report import FrameResult, GradeReport
from grader.scenes.coefficients import CoefficientSet
from grader.scenes.mesh import fibonacci_directions
from grader.scenes.model import Scene
from grader.sh.slide import K4, sh_basis_order2, slide_polynomials, slide_weights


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


def submission_hidden_sets(
    scene: Scene, config: GradeConfig, source_sha256: str = ""
) -> tuple[CoefficientSet, ...]:
    """The hidden sets one grade meets: per participant when the config names one, else
    per source when its hash is given, else the installation's own; none for a scene
    whose shading reads no SH coefficients."""
    if not grades_sh(scene):
        return ()
    # A name that is never a hex hash: a participant cannot collide with a source.
    drawn_from = f"record\0{config.hidden_draw}" if config.hidden_draw else source_sha256
    seed = submission_seed(config.hidden_seed, drawn_from) if drawn_from else config.hidden_seed
    return hidden_sets(config.hidden_sets, seed)


CHECK_NORMALS = fibonacci_directions(4096)  # where a drawn set's irradiance is checked
_CHECK_POLYNOMIALS = slide_polynomials(CHECK_NORMALS)  # one product per set checks it
_L00_IRRADIANCE = K4  # the irradiance of L00 = 1, the same in every direction


def min_irradiance(coefficients: NDArray[np.float64]) -> float:
    """The smallest order-2 irradiance over the sphere (dense sampling), any channel."""
    return float(_check_irradiance(coefficients).min())


def _check_irradiance(coefficients: NDArray[np.float64]) -> NDArray[np.float64]:
    return _CHECK_POLYNOMIALS @ (slide_weights() @ coefficients[:9])


@lru_cache(maxsize=32)
def hidden_sets(count: int, seed: int) -> tuple[CoefficientSet, ...]:
    """`count` plausible sets, the same for the same seed on every machine."""
    rng = np.random.default_rng(seed)
    out = []
    for index in range(count):
        sky = rng.uniform(0.05, 0.6, size=3)
        coefficients = np.zeros((9, 3))
        coefficients[0] = sky * 2.0 * np.sqrt(np.pi)  # a constant radiance `sky`
        for _ in range(rng.integers(2, 5)):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            power = rng.uniform(0.2, 2.0) * rng.dirichlet([2.0, 2.0, 2.0]) * 3.0
            coefficients += np.outer(sh_basis_order2(direction[None, :])[0], power)
        # Truncated to order 2, a light's irradiance rings slightly negative opposite
        # it; lift the constant term until the darkest direction gets 2 % of the peak.
        irradiance = _check_irradiance(coefficients)
        peak = float(irradiance.max())
        shortfall = 0.02 * peak - float(irradiance.min())
        if shortfall > 0:
            coefficients[0] += shortfall / _L00_IRRADIANCE
            peak += shortfall  # L00 adds k4·L00 in every direction: the peak moves as much
        # Bring the brightest direction into the course probes' range (about 0.6 to 2.3).
        coefficients *= rng.uniform(0.8, 2.2) / peak
        coefficients.setflags(write=False)  # cached and shared: nobody may change them
        out.append(CoefficientSet(f"hidden-{seed}-{index}", coefficients, hidden=True))
    return tuple(out)


# What of a grade's configuration would let a student compute the hidden sets: the seed,
# whose draw it was, the instructor's sets.  A stored report of any version is cut so.
_SECRET_CONFIG_KEYS = ("hidden_seed", "hidden_draw", "extra_sets")


def public_config(config: Mapping[str, Any]) -> dict[str, Any]:
    """A report's recorded configuration without what would give the hidden sets away."""
    return {k: v for k, v in config.items() if k not in _SECRET_CONFIG_KEYS}


@dataclass(frozen=True)
class HiddenFrame:
    """A hidden set's frame as students see it: pass or fail only.  Its errors, over
    repeated uploads, would let a student estimate the hidden coefficients; instructors
    see them in batch results."""

    set: str
    set_index: int
    hidden: bool
    angle: float
    passed: bool


def public_frames(report: GradeReport) -> list[FrameResult | HiddenFrame]:
    """The report's frames, the hidden sets' ones cut to pass or fail."""
    return [
        HiddenFrame(f.set, f.set_index, f.hidden, f.angle, f.passed) if f.hidden else f for f in report.frames
    ]
