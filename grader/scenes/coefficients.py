"""SH coefficient sets: the course's ten light probes, instructor sets and hidden sets.

Hidden sets are generated from a seed the instructor keeps, so a shader with one
probe's coefficients pasted in as constants fails them.  They are physically
plausible: each comes from a positive radiance distribution (a sky term plus a few
lights), and its order-2 irradiance is non-negative over the whole sphere.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.errors import SceneError
from grader.scenes.set_rules import order_problem
from grader.sh.coefficient_files import read_coefficient_file
from grader.sh.slide import K4, sh_basis_order2, slide_polynomials, slide_weights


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


def _fibonacci_sphere(count: int) -> NDArray[np.float64]:
    i = np.arange(count) + 0.5
    z = 1.0 - 2.0 * i / count
    r = np.sqrt(1.0 - z * z)
    phi = np.pi * (1.0 + 5.0**0.5) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


CHECK_NORMALS = _fibonacci_sphere(4096)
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
