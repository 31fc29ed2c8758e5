"""Coefficient files: the one reader of both JSON layouts, and the toolkit's view of it."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from grader.config import SHADERS_DIR
from grader.errors import EnvMapError, SceneError

if TYPE_CHECKING:  # the basis itself is not needed to read a file, and every grade reads one
    from grader.sh.basis import FloatArray

# The course's ten sets, shipped with the repository.
COURSE_COEFFICIENTS = SHADERS_DIR / "ggsample10" / "shcoeff.json"


def parse_coefficient_json(
    data: bytes, file_name: str, finite: bool = True
) -> list[tuple[str, NDArray[np.float64]]]:
    """(name, ((L+1)², 3) coefficients) of every set in the JSON text `data` of either
    layout: the course's `{"sets": [{"name", "coefficients"}, ...]}`, or one set as
    `python -m grader project-env --json` prints it, `{"order": L, "coefficients"}`
    (named after `file_name` when it has no name).  The one reader of coefficient
    files: the course's, the toolkit's and an instructor's upload (bytes, no file).

    Python's JSON reads `NaN`, `Infinity` and an overflowing `1e999` as non-finite
    floats; with `finite=False` they are returned as such, for a caller that names the
    entry itself (the service's 422), instead of refusing the whole file."""
    try:
        parsed = json.loads(data.decode("utf-8-sig"))  # an editor on Windows may save a BOM
        default_name = Path(file_name).stem
        raw = parsed["sets"] if "sets" in parsed else [{"name": parsed.get("name", default_name), **parsed}]
        sets = [(str(entry["name"]), np.array(entry["coefficients"], dtype=np.float64)) for entry in raw]
    except (KeyError, TypeError, ValueError, AttributeError) as exc:  # UnicodeDecodeError is a ValueError
        raise SceneError(f"coefficient file {file_name} is invalid: {exc}") from exc
    for name, c in sets:
        order = math.isqrt(c.shape[0]) - 1 if c.ndim == 2 and c.shape[0] else -1
        if c.ndim != 2 or c.shape[1] != 3 or (order + 1) ** 2 != c.shape[0]:
            raise SceneError(f"set {name!r} in {file_name}: need ((L+1)², 3) coefficients, got {c.shape}")
        if finite and not np.isfinite(c).all():
            raise SceneError(f"set {name!r} in {file_name}: coefficients must be finite")
    return sets


def read_coefficient_file(path: Path, finite: bool = True) -> list[tuple[str, NDArray[np.float64]]]:
    """parse_coefficient_json of a file's bytes."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise SceneError(f"coefficient file {path.name} is invalid: {exc}") from exc
    return parse_coefficient_json(data, path.name, finite)


def environment_sets(path: str | Path = COURSE_COEFFICIENTS) -> list[tuple[str, FloatArray]]:
    """The toolkit's view of a coefficient file: the same sets, where a bad file is a
    bad environment (EnvMapError)."""
    try:
        return read_coefficient_file(Path(path))
    except SceneError as exc:  # to the toolkit, a bad set file is a bad environment
        raise EnvMapError(str(exc)) from exc
