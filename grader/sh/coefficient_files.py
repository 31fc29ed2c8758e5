"""Coefficient sets read from JSON: the course's shcoeff.json and project-env's output.

Two layouts are accepted:
* the course's: {"sets": [{"name": ..., "coefficients": [[r, g, b] × 9]}, ...]}
* project-env --json's: {"order": L, "coefficients": [[r, g, b] × (L+1)²]} (one set)
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from grader.sh.basis import FloatArray
from grader.sh.envmap import EnvMapError

# The course's ten sets, shipped with the repository next to the package.
COURSE_COEFFICIENTS = (
    Path(__file__).resolve().parents[2] / "shaders" / "ggsample10" / "shcoeff.json"
)


def _as_set(name: str, raw: object) -> tuple[str, FloatArray]:
    c = np.asarray(raw, dtype=np.float64)
    order = math.isqrt(c.shape[0]) - 1 if c.ndim == 2 else -1
    if c.ndim != 2 or c.shape[1] != 3 or (order + 1) ** 2 != c.shape[0]:
        raise EnvMapError(f"set {name!r}: need ((L+1)², 3) coefficients, got {c.shape}")
    if not np.isfinite(c).all():
        raise EnvMapError(f"set {name!r}: coefficients must be finite")
    return name, c


def load_coefficient_sets(path: str | Path = COURSE_COEFFICIENTS) -> list[tuple[str, FloatArray]]:
    """(name, ((L+1)², 3) coefficients) of every set in a JSON file."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
        if "sets" in data:
            return [_as_set(str(s["name"]), s["coefficients"]) for s in data["sets"]]
        return [_as_set(str(data.get("name", p.stem)), data["coefficients"])]
    except EnvMapError:
        raise
    except (OSError, KeyError, TypeError, ValueError, AttributeError) as exc:
        raise EnvMapError(f"coefficient file {p.name}: {exc}") from exc
