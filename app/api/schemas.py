"""The JSON bodies the API answers, as pydantic models: each route returns its model,
FastAPI validates the answer against the route's `response_model` (a bogus body is a 500,
never sent) and serialises it, and `/openapi.json` lists every field.

JSON has no spelling for a float that is not finite (a student's shader can write NaN
and infinity, and a report carries the errors it measured): every model holding floats
says `ser_json_inf_nan="null"` (FINITE), so such a number goes out as `null`; each frame
counts its non-finite outputs (`non_finite`), which says why a number is missing.

The report itself is the engine's (`grader.GradeReport`); here are the app's own
shapes around it: health, batches, results, coefficient sets, Gradescope.  Errors have
one shape for every route, documented by `app.api.openapi`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated, Literal

from pydantic import AwareDatetime, BaseModel, ConfigDict, Field, TypeAdapter

from app.storage.counts import BatchCounts
from app.storage.models import Batch
from grader import FrameResult, GradeReport, HiddenFrame

FINITE = ConfigDict(ser_json_inf_nan="null")
"""A non-finite float is `null` in JSON (pydantic's default since 2.5, said here)."""


class WorkerHost(BaseModel):
    """One queue worker process, from its last heartbeat."""

    id: str
    size: int
    busy: int
    restarts: int
    # No configuration key: it hashed the hidden seed, which a short seed let anyone recover.
    gl_renderer: str | None
    seen_at: str


class Workers(BaseModel):
    model_config = ConfigDict(extra="allow")  # a pool's further counters pass through

    size: int = Field(description="grading processes in all")
    idle: int
    busy: int
    completed: int = Field(description="jobs graded since the processes started")
    restarts: int = Field(description="grading processes replaced (time or memory limit, crash)")
    queued_jobs: int | None = Field(description="jobs waiting (None: the broker is unreachable)")
    processes: int | None = Field(None, description="queue backend: worker processes alive")
    hosts: list[WorkerHost] | None = Field(None, description="queue backend: each worker process")


class Health(BaseModel):
    model_config = ConfigDict(extra="allow")

    status: Literal["ok", "degraded"]
    reasons: list[Literal["storage_unreachable", "disk_full", "workers_down", "broker_unreachable"]] = Field(
        default_factory=list, description="why it is degraded (empty when ok); 503 while there is one"
    )
    storage: Literal["ok", "storage_unreachable", "disk_full"] = Field(
        "ok", description="the last probe of the database and the data dir (every 2 s), or the last fault met"
    )
    gl_renderer: str | None
    gl_version: str | None
    workers: Workers
    backend: Literal["celery"] | None = Field(None, description="set when the queue backend grades")
    broker: str | None = Field(None, description="queue backend: the broker, password removed")
    queue: str | None = Field(None, description="queue backend: the queue's name")


class BatchProgress(BatchCounts):
    """A batch's counts (app.storage.counts.BatchCounts, declared there once) and the
    batch's own fields."""

    id: str
    kind: str = Field(description="moodle (Moodle's download), zip (any zip) or files")
    regrades: int

    @classmethod
    def of(cls, batch: Batch, counts: BatchCounts) -> BatchProgress:
        return cls(id=batch.id, kind=batch.kind, regrades=batch.regrades, **dict(counts))


class ReleaseSetting(BaseModel):
    """`PUT /api/batches/{id}/release`: when students see the hidden sets' results."""

    release_at: AwareDatetime | None = Field(
        None,
        description="ISO 8601 with its zone (2027-01-20T09:00+09:00); a time now or past releases "
        "at once; null: the installation's default (GRADER_RELEASE_HIDDEN_AT)",
    )
    zone: str | None = Field(
        None, max_length=64, description="the IANA zone it was chosen in (Asia/Tokyo), shown without script"
    )
    now: bool = Field(False, description="release now, by the server's clock (release_at is then ignored)")


class BatchRelease(BaseModel):
    """A batch's release of the hidden sets, as it applies."""

    batch_release_at: str | None = Field(description="the batch's own (ISO 8601 in its zone), or null")
    installation_release_at: str | None = Field(description="GRADER_RELEASE_HIDDEN_AT, or null")
    release_at: str | None = Field(description="the one that applies: the batch's, else the installation's")
    released: bool = Field(description="students see the hidden sets now")


class NewBatchLinks(BaseModel):
    self: str
    events: str
    results_csv: str
    results_json: str


class BatchCreated(BaseModel):
    id: str
    status: Literal["queued"]
    total: int
    kind: str = Field(description="moodle (Moodle's download), zip (any zip) or files")
    links: NewBatchLinks


class ResultRow(BaseModel):
    model_config = FINITE

    participant_id: str = Field(description="Moodle's participant id, '' outside Moodle")
    name: str = Field(description="Moodle's full name, '' outside Moodle")
    file: str
    submission_id: str
    state: str = Field(description="queued, running or done")
    status: str = Field(description="the engine's status once done, else the state")
    passed: bool | None
    score: float | None
    feedback: str = Field(description="one line for a gradebook")
    url: str = Field(description="the result page")


class BatchResults(BatchProgress):
    results: list[ResultRow]


class IgnoredSet(BaseModel):
    message: str
    message_ja: str


class CoefficientSetInfo(BaseModel):
    name: str
    origin: Literal["course", "instructor"]
    coefficients: dict[str, list[float]] | None = Field(
        None, description="instructor sets: sh[0..8] by name (L00 ... L22), [r, g, b] each"
    )
    ignored: IgnoredSet | None = Field(
        None,
        description="a set stored before the rules of grader.set_problem that breaks them: "
        "grading leaves it out until it is replaced or removed; why, in both languages",
    )


class CoefficientSets(BaseModel):
    sets: list[CoefficientSetInfo]
    hidden_sets: int = Field(description="hidden sets graded per submission, never listed")


class ProjectedProbeInfo(BaseModel):
    layout: str
    width: int
    height: int
    order: int
    # How the probe was read (issue 20): the factor applied and what a reader should know.
    exposure: float = Field(1.0, description="the factor the coefficients were multiplied by")
    notes: list[dict[str, str]] = Field(
        default_factory=list, description="each {en, ja}: layout hint, caption ignored, frame, exposure"
    )


class SetsAdded(BaseModel):
    added: list[str]
    probe: ProjectedProbeInfo | None = Field(None, description="a light probe: how it was read")


class GradescopeTest(BaseModel):
    model_config = FINITE

    name: str
    score: float
    max_score: float
    status: Literal["passed", "failed"]
    output: str
    visibility: str


class GradescopeResults(BaseModel):
    """Gradescope's results.json."""

    model_config = FINITE

    score: float | None = Field(description="None before the hidden sets' release (students' copy)")
    output: str
    visibility: str
    stdout_visibility: str
    tests: list[GradescopeTest]


# -- submissions: the engine's report and the app's fields around it ------------------


@dataclass
class SubmissionLinks:
    self: str
    page: str
    preview: str
    source: str
    gradescope: str
    images: dict[str, str] = field(default_factory=dict)  # picture name -> PNG URL


def _absent(value: object) -> bool:
    return value is None


@dataclass(kw_only=True)
class GradedSubmission(GradeReport):
    """A graded submission: every field of the engine's report (the hidden sets' secrets
    removed) and the service's own around it."""

    # Checked field by field on the way out, the engine's dataclasses inside it too (a
    # dataclass instance is otherwise passed through as it is), non-finite floats as null.
    __pydantic_config__ = ConfigDict(revalidate_instances="always", ser_json_inf_nan="null")

    id: str
    state: Literal["done"]
    student: str | None
    created_at: str  # ISO 8601, UTC
    links: SubmissionLinks
    # An internal error of the service is not a grade: passed and score are None then,
    # and `note` says so in English and Japanese.
    frames: list[FrameResult | HiddenFrame] = field(default_factory=list)  # type: ignore[assignment]
    passed: bool | None = False  # type: ignore[assignment]  # wider than the engine's: None
    score: float | None = 0.0  # type: ignore[assignment]  # for "not a grade"
    note: Annotated[dict[str, str] | None, Field(exclude_if=_absent)] = None  # only where there is one
    # Before the hidden sets' release (app.exports.release): {"hidden_sets": "withheld",
    # "shown_after": ISO 8601 with its zone, "en": ..., "ja": ...}; passed and score are None.
    release: Annotated[dict[str, str] | None, Field(exclude_if=_absent)] = None


class PendingSubmission(BaseModel):
    """A submission not graded yet: its state (queued or running) and where to look."""

    id: str
    state: str
    status: str = Field(description="the state, until the engine's status replaces it")
    file: str
    student: str | None
    created_at: str
    links: SubmissionLinks
    note: dict[str, str] | None = Field(
        None, exclude_if=_absent, description="en/ja: the service failed once, retrying"
    )


class AcceptedSubmission(BaseModel):
    """`POST /api/submissions` without `wait`: stored and queued."""

    id: str
    state: str
    status: str
    links: SubmissionLinks


SubmissionBody = GradedSubmission | PendingSubmission
SUBMISSION_SCHEMA: TypeAdapter[GradedSubmission | PendingSubmission] = TypeAdapter(SubmissionBody)


# -- students' attempts (app/api/routes/students.py) ----------------------------------


class AttemptInfo(BaseModel):
    """One attempt, with the grade its submission has now."""

    model_config = FINITE

    id: str = Field(description="the submission")
    file: str
    created_at: str = Field(description="ISO 8601 with its zone (UTC)")
    origin: Literal["upload", "batch", "lti"] | str = Field(description="upload, batch or lti")
    state: str = Field(description="queued, running or done")
    status: str = Field(description="the engine's status once done, else the state")
    verdict: Literal["passed", "failed", "pending", "not_graded", "withheld"] = Field(
        description="a compile error or a timeout is failed with 0 points; not_graded: the service failed; "
        "withheld: the hidden sets are not released yet (students' own list only)"
    )
    score: float | None
    max_score: float | None
    release_at: str | None = Field(description="withheld: when the hidden sets are shown")
    url: str = Field(description="the result page")


class MyAttempts(BaseModel):
    student: str | None = Field(description="the name this browser gave first, or null without the cookie")
    attempts: list[AttemptInfo] = Field(description="newest first")


class StudentSummaryInfo(BaseModel):
    key: str = Field(description="the student key (docs/architecture.md, 'Student keys')")
    name: str
    attempts: int
    latest: AttemptInfo | None
    best: AttemptInfo | None = Field(description="the highest score; the first of equal ones")


class StudentList(BaseModel):
    students: list[StudentSummaryInfo]


class OneStudent(StudentSummaryInfo):
    all: list[AttemptInfo] = Field(description="every attempt, oldest first")
