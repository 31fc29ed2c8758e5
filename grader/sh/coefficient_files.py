"""Coefficient sets for the SH toolkit, of any order, from the engine's one reader."""

from __future__ import annotations

from pathlib import Path

from grader.coefficients import read_coefficient_file
from grader.errors import EnvMapError, SceneError
from grader.scene import SHADERS_DIR
from grader.sh.basis import FloatArray

# The course's ten sets, shipped with the repository.
COURSE_COEFFICIENTS = SHADERS_DIR / "ggsample10" / "shcoeff.json"


def load_coefficient_sets(path: str | Path = COURSE_COEFFICIENTS) -> list[tuple[str, FloatArray]]:
    """(name, ((L+1)², 3) coefficients) of every set in a JSON file."""
    try:
        return read_coefficient_file(Path(path))
    except SceneError as exc:  # to the toolkit, a bad set file is a bad environment
        raise EnvMapError(str(exc)) from exc
