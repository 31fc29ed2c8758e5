"""What a grading run returns: plain dataclasses with `to_dict()`.

Every run ends in a `GradeReport`, whatever went wrong: a compile error, a runaway
shader and a crash of the engine itself are statuses with messages, never exceptions
that would take a batch down with them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, Literal

Status = Literal["graded", "compile_error", "link_error", "rejected", "timeout", "internal_error"]
Severity = Literal["error", "warning", "info"]
STATUSES: tuple[Status, ...] = (
    "graded", "compile_error", "link_error", "rejected", "timeout", "internal_error",
)  # fmt: skip


@dataclass(frozen=True)
class Diagnosis:
    code: str
    severity: Severity
    message: str
    message_ja: str
    line: int | None = None
    column: int | None = None
    detail: dict[str, Any] = field(default_factory=dict)
    # Every line of the student's file the diagnosis points at, `line` first.
    lines: tuple[int, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class FrameResult:
    set: str
    set_index: int  # index into the report's sets; hidden sets follow the course's
    hidden: bool
    angle: float
    max_abs_error: float
    max_abs_error_rgb: tuple[float, float, float]
    rms_error: float
    rms_error_rgb: tuple[float, float, float]
    non_finite: int
    position_error: float
    passed: bool
    image_max_abs_error: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class ScorePart:
    """One part of the rubric as graded: its points out of its share of max_score."""

    key: str  # course_sets | hidden_sets | positions
    name: str
    name_ja: str
    points: float
    max_points: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass
class GradeReport:
    file: str
    status: Status
    passed: bool = False
    score: float = 0.0
    max_score: float = 100.0
    scene: str = "ggsample10"
    diagnoses: list[Diagnosis] = field(default_factory=list)
    frames: list[FrameResult] = field(default_factory=list)
    score_parts: list[ScorePart] = field(default_factory=list)  # add up to score
    compiler_log: str = ""
    source_sha256: str = ""
    images: list[str] = field(default_factory=list)  # names of the PNGs produced
    timings_ms: dict[str, float] = field(default_factory=dict)
    engine: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {
            "file": self.file,
            "status": self.status,
            "passed": self.passed,
            "score": self.score,
            "max_score": self.max_score,
            "scene": self.scene,
            "diagnoses": [d.to_dict() for d in self.diagnoses],
            "frames": [f.to_dict() for f in self.frames],
            "score_parts": [p.to_dict() for p in self.score_parts],
            "compiler_log": self.compiler_log,
            "source_sha256": self.source_sha256,
            "images": list(self.images),
            "timings_ms": {k: round(v, 3) for k, v in self.timings_ms.items()},
            "engine": dict(self.engine),
        }

    @property
    def codes(self) -> list[str]:
        return [d.code for d in self.diagnoses]


@dataclass
class GradeOutcome:
    """A report and the images that go with it (PNG bytes by name)."""

    report: GradeReport
    images: dict[str, bytes] = field(default_factory=dict)
