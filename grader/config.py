"""Configuration of a grading run, passed in by the caller (never read from the environment)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

# The scenes shipped with the package (data files beside the code, not configuration).
SHADERS_DIR = Path(__file__).resolve().parent.parent / "shaders"

# Tolerances are justified in docs/grading.md from measurements: correct shaders written
# in different algebraic forms differ by at most a few 1e-6 in float32; the smallest
# real mistake moves some vertex of some set by 0.05 or more; half an 8-bit display
# step is 0.002.  1e-3 sits a factor of about 100 from both sides.
DEFAULT_TOLERANCE = 1e-3
# gl_Position in clip space, relative to |w|: float32 matrix products round at ~1e-7.
DEFAULT_POSITION_TOLERANCE = 1e-4


@dataclass(frozen=True)
class Rubric:
    """Points for each part of a grade; they add up to the maximum score (100).

    A part scores its weight times the fraction of its frames that pass, so under
    any rubric with positive weights a passing submission scores 100 and a failing
    one less.
    """

    course_sets: float = 60.0
    hidden_sets: float = 30.0
    positions: float = 10.0

    @property
    def total(self) -> float:
        return self.course_sets + self.hidden_sets + self.positions

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


@dataclass(frozen=True)
class GradeConfig:
    scene: str = "ggsample10"
    mesh: Path | None = None  # an OBJ to grade on instead of the scene's own mesh
    max_source_bytes: int = 64 * 1024
    timeout_s: float = 10.0
    tolerance: float = DEFAULT_TOLERANCE
    position_tolerance: float = DEFAULT_POSITION_TOLERANCE
    hidden_sets: int = 4
    hidden_seed: int = 20240610
    # What a submission's hidden sets are drawn from besides the seed: the caller's name
    # for a grade of record (a batch's participant and assignment), so that nothing in
    # the file (a comment, a space) can draw other sets; empty: the source's hash.
    hidden_draw: str = ""
    extra_angles: tuple[float, ...] = ()  # radians, graded for each course set too
    images: bool = True
    image_size: tuple[int, int] = (320, 240)
    diagnose: bool = True
    repair: bool = True  # a failing grade's main line checked by repair (grader.repair)
    values: bool = True  # then by the statements' values (grader.values)
    strict_compiler: bool = True  # also run glslangValidator where installed
    extra_sets: tuple[tuple[str, tuple[tuple[float, float, float], ...]], ...] = field(
        default=()
    )  # instructor sets (name, nine RGB coefficients), graded like the course sets
    rubric: Rubric = field(default_factory=Rubric)

    def to_dict(self) -> dict[str, Any]:
        """The settings a report may show a student: no seed, no coefficients, no paths."""
        data = asdict(self)
        del data["hidden_seed"]  # with the seed, anyone could regenerate the hidden sets
        del data["hidden_draw"]  # whose grade it is: the caller knows, the report need not say
        data["extra_sets"] = [name for name, _ in self.extra_sets]
        data["mesh"] = self.mesh.name if self.mesh else None
        return data
