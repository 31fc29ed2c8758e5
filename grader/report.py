"""What a grading run returns: one typed schema for the engine's `--json`, the stored
report and the service's responses.

Every run ends in a `GradeReport`, whatever went wrong: a compile error, a runaway
shader and a crash of the engine itself are statuses with messages, never exceptions
that would take a batch down with them.  The report states what a reader would
otherwise restate: the tolerances it was judged by, each rubric part's points, and
the names of the pictures it can show.

The types are dataclasses; `REPORT_SCHEMA` (a pydantic TypeAdapter) validates a stored
report back into them, dumps them, and gives the JSON schema a web framework shows.
The JSON field names are those of the first stored reports: add fields, never rename.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import ConfigDict, PlainSerializer, TypeAdapter, with_config

from grader.text import Text

if TYPE_CHECKING:
    from grader.config import GradeConfig

Status = Literal["graded", "compile_error", "link_error", "rejected", "timeout", "internal_error"]
Severity = Literal["error", "warning", "info"]
RubricPartName = Literal["course_sets", "hidden_sets", "positions"]
PictureKind = Literal["student", "reference", "difference"]
PICTURE_KINDS: tuple[PictureKind, ...] = ("student", "reference", "difference")

# Timings are shown, never computed with: a microsecond is precision enough.
Milliseconds = Annotated[
    dict[str, float], PlainSerializer(lambda timings: {k: round(v, 3) for k, v in timings.items()})
]


# The schemas below are built on first use, not at import: the pool's workers import
# this module with the engine and send their reports pickled, never dumped, and
# building the four at import was 8 ms of `import grader.engine`.
_SCHEMA_ON_FIRST_USE = ConfigDict(defer_build=True)


def picture_name(kind: PictureKind, frame: int) -> str:
    """The name of frame `frame`'s picture of one kind, e.g. ``difference-3``."""
    return f"{kind}-{frame}"


@with_config(_SCHEMA_ON_FIRST_USE)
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

    @classmethod
    def of(
        cls,
        code: str,
        severity: Severity,
        text: Text,
        *,
        column: int | None = None,
        detail: dict[str, Any] | None = None,
    ) -> Diagnosis:
        """A diagnosis saying `text` (on its line, if it has one)."""
        return cls(code, severity, text.en, text.ja, line=text.line, column=column, detail=detail or {})

    @property
    def text(self) -> Text:
        return Text(self.message, self.message_ja, self.line)

    def with_text(self, text: Text) -> Diagnosis:
        """The same diagnosis saying `text` instead (on the line it was on)."""
        return replace(self, message=text.en, message_ja=text.ja)

    def to_dict(self) -> dict[str, Any]:
        return DIAGNOSIS_SCHEMA.dump_python(self)


@with_config(_SCHEMA_ON_FIRST_USE)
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
    # Where a failed course frame's largest error lies (grader.pipelines.far_side): whether
    # its vertex faces the camera at `angle`, and the model's turn (radians, as `angle`)
    # at which it faces the camera most; None where nothing failed or it is not shown.
    worst_in_view: bool | None = None
    worst_turn: float | None = None

    def to_dict(self) -> dict[str, Any]:
        return FRAME_SCHEMA.dump_python(self)


@with_config(_SCHEMA_ON_FIRST_USE)
@dataclass(frozen=True)
class ScorePart:
    """One part of the rubric as graded: its points out of its share of max_score."""

    key: str  # course_sets | hidden_sets | positions
    name: str
    name_ja: str
    points: float
    max_points: float

    @property
    def text(self) -> Text:
        return Text(self.name, self.name_ja)

    def to_dict(self) -> dict[str, Any]:
        return SCORE_PART_SCHEMA.dump_python(self)


@with_config(_SCHEMA_ON_FIRST_USE)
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
    timings_ms: Milliseconds = field(default_factory=dict)
    engine: dict[str, Any] = field(default_factory=dict)
    # The colour tolerance the frames were judged by (a scene may set its own) and the
    # gl_Position tolerance; None where the report judged nothing.
    tolerance: float | None = None
    position_tolerance: float | None = None
    # Every picture this grade can show, drawn now (`images`) or on demand: three per
    # course frame of a graded report, none of a hidden set's frames.
    pictures: list[str] = field(default_factory=list)

    def to_dict(self) -> dict[str, Any]:
        return REPORT_SCHEMA.dump_python(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> GradeReport:
        """A stored report (any version since the first) as the typed report."""
        return REPORT_SCHEMA.validate_python(data)

    @property
    def codes(self) -> list[str]:
        return [d.code for d in self.diagnoses]


def course_pictures(frames: list[FrameResult]) -> list[str]:
    """The pictures of a graded report's course frames, sorted as `images` is."""
    return sorted(
        picture_name(kind, k) for k, frame in enumerate(frames) if not frame.hidden for kind in PICTURE_KINDS
    )


@dataclass
class GradeOutcome:
    """A report and the images that go with it (PNG bytes by name)."""

    report: GradeReport
    images: dict[str, bytes] = field(default_factory=dict)


def failure_report(
    data: bytes, filename: str, config: GradeConfig, status: str, diagnosis: Diagnosis
) -> GradeReport:
    """The report of a grade that ended without a verdict of its own (a timeout, a crash,
    a job the service lost): the status, the source's hash and the one diagnosis."""
    report = GradeReport(file=filename, status=status, scene=config.scene)  # type: ignore[arg-type]
    report.source_sha256 = hashlib.sha256(data).hexdigest()
    report.diagnoses.append(diagnosis)
    return report


DIAGNOSIS_SCHEMA: TypeAdapter[Diagnosis] = TypeAdapter(Diagnosis)
FRAME_SCHEMA: TypeAdapter[FrameResult] = TypeAdapter(FrameResult)
SCORE_PART_SCHEMA: TypeAdapter[ScorePart] = TypeAdapter(ScorePart)
REPORT_SCHEMA: TypeAdapter[GradeReport] = TypeAdapter(GradeReport)
