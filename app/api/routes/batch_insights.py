"""What an instructor reads about batches: the list, the charts, the similar pairs.

Beside `batches.py` (which creates, grades and exports them) and under the same auth:
the bearer token for scripts, the session cookie for the instructor's pages.
"""

from __future__ import annotations

import threading
import time
from collections import Counter
from dataclasses import asdict
from datetime import UTC, datetime
from typing import Annotated

import anyio.to_thread
from fastapi import APIRouter, Query, Request
from fastapi.responses import Response
from pydantic import BaseModel, Field

from app.api.deps import Instructor, LanguageDep, RepositoryDep, SettingsDep
from app.core.errors import APIError, not_found
from app.exports.public import graded_report
from app.http.bounded_work import in_child
from app.storage.counts import BatchCounts
from app.storage.models import Batch, Submission
from app.storage.repository import Repository
from app.views.diagnosis_names import diagnosis_name
from app.views.instructor_text import instructor_strings
from grader import BoundExceeded, Diagnosis, GradeReport, Text, template_source

router = APIRouter(prefix="/api/batches", tags=["batches"], dependencies=[Instructor])


class BatchLinks(BaseModel):
    self: str
    page: str
    events: str
    results_csv: str
    results_json: str
    similar: str


class BatchSummary(BatchCounts):
    """One batch of the list: its counts (declared once, app.storage.counts) and more."""

    id: str
    created_at: datetime
    kind: str = Field(description="moodle, zip or files")
    archive_name: str | None
    regrades: int
    links: BatchLinks


class SimilarPairBody(BaseModel):
    a: str = Field(description="submission id of the first file")
    b: str = Field(description="submission id of the second file")
    similarity: float = Field(ge=0.0, le=1.0, description="the smaller of the two files' shared fraction")
    file_a: str
    file_b: str
    # -- who, and what to read the figure against (issue 22) --
    participant_a: str | None = Field(None, description="the first file's participant id (or student)")
    participant_b: str | None = Field(None, description="the second file's participant id (or student)")
    name_a: str | None = Field(None, description="the first file's student (Moodle's full name)")
    name_b: str | None = Field(None, description="the second file's student (Moodle's full name)")
    class_median: float = Field(0.0, description="the median similarity of the batch's pairs")
    unusual: float = Field(0.0, description="the share of what they share that few others have")
    shared_comments: list[str] = Field(
        default_factory=list, description="comments both have, not the template's"
    )
    same_mistake: bool = Field(False, description="both failed with the same diagnosis")


def summary(request: Request, batch: Batch, counts: BatchCounts) -> BatchSummary:
    base = str(request.base_url).rstrip("/")
    api = f"{base}/api/batches/{batch.id}"
    created = batch.created_at if batch.created_at.tzinfo else batch.created_at.replace(tzinfo=UTC)
    return BatchSummary(
        id=batch.id,
        created_at=created,
        kind=batch.kind,
        archive_name=batch.archive_name,
        regrades=batch.regrades,
        **dict(counts),
        links=BatchLinks(
            self=api,
            page=f"{base}/instructor/batches/{batch.id}",
            events=f"{api}/events",
            results_csv=f"{api}/results.csv",
            results_json=f"{api}/results.json",
            similar=f"{api}/similar",
        ),
    )


async def find_batch(repository: Repository, batch_id: str) -> Batch:
    batch = await anyio.to_thread.run_sync(repository.get_batch, batch_id) if len(batch_id) <= 40 else None
    if batch is None:
        raise not_found("batch")
    return batch


@router.get("", summary="Every batch, newest first, with its counts and status")
async def list_batches(request: Request, repository: RepositoryDep) -> list[BatchSummary]:
    """The batches this installation graded, newest first: how many items each has, how many
    are graded, passed and not passed, and links to its progress, results and page."""
    rows = await anyio.to_thread.run_sync(repository.list_batches)
    return [summary(request, batch, counts) for batch, counts in rows]


# -- similar submissions --------------------------------------------------------------

_cache: dict[tuple[str, float, str], list[SimilarPairBody]] = {}
_cache_lock = threading.Lock()
# Comparing a class of 300 took seconds (benchmarks/bench_instructor.py); a class of
# crafted files (the GLSL lexer is quadratic on some) could take hours.  The comparison
# runs in a child process killed at this bound; a batch past it is "too large to
# compare" for _OVERRUN_KEPT_S, then tried again.
SIMILARITY_BOUND_S = 60.0
_OVERRUN_KEPT_S = 600.0
_overruns: dict[tuple[str, float, str], float] = {}


class TooLargeToCompare(Exception):
    """The batch's comparison ran past SIMILARITY_BOUND_S."""

    text = Text(
        f"Too large to compare: comparing this batch's submissions took longer than "
        f"{SIMILARITY_BOUND_S:g} s. The grades are not affected; try again in a few minutes.",
        f"大きすぎて比較できません。このバッチの提出の比較が {SIMILARITY_BOUND_S:g} 秒を超えました。"
        "採点には影響しません。数分後にもう一度お試しください。",
    )


def _template(scene: str) -> str:
    return template_source(scene).decode("utf-8", "replace")


def _similar(repository: Repository, scene: str, batch_id: str, threshold: float) -> list[SimilarPairBody]:
    from app.similarity import Document, similar_pairs  # scipy and pygments load on first use

    items = repository.batch_sources(batch_id)
    version = ",".join(f"{i.id}:{i.sha256}" for i in items)
    key = (batch_id, threshold, scene + "|" + version)
    with _cache_lock:
        if key in _cache:
            return _cache[key]
        if time.monotonic() < _overruns.get(key, 0.0):
            raise TooLargeToCompare()
    documents = [
        Document(
            i.id,
            i.filename,
            i.participant_id or i.student,
            i.source.decode("utf-8", "replace"),
            i.participant_name or i.student,
            _mistake(i),
        )
        for i in items
    ]
    try:
        pairs = in_child(similar_pairs, documents, _template(scene), threshold, timeout_s=SIMILARITY_BOUND_S)
    except BoundExceeded as exc:
        with _cache_lock:
            _overruns[key] = time.monotonic() + _OVERRUN_KEPT_S
        raise TooLargeToCompare() from exc
    found = [SimilarPairBody.model_validate(asdict(p)) for p in pairs]
    with _cache_lock:
        if len(_cache) >= 64:
            _cache.pop(next(iter(_cache)))
        _cache[key] = found
    return found


def _mistake(item: Submission) -> str | None:
    """What a failed submission's grade found (its main diagnosis, in full), for pairs."""
    report = graded_report(item)
    found = main_diagnosis(report) if report is not None and not report.passed else None
    return None if found is None else f"{found.code}|{found.text.en}"


def similar_in(repository: Repository, scene: str, batch_id: str, threshold: float) -> list[SimilarPairBody]:
    """The pairs (shared with the batch page), or TooLargeToCompare; call it from a thread."""
    return _similar(repository, scene, batch_id, round(threshold, 3))


@router.get("/{batch_id}/similar", summary="Pairs of submissions that are the same modulo names")
async def similar(
    settings: SettingsDep,
    repository: RepositoryDep,
    batch_id: str,
    minimum: Annotated[float, Query(alias="min", ge=0.0, le=1.0, description="the lowest similarity")] = 0.8,
) -> list[SimilarPairBody]:
    """Pairs of a batch's submissions whose own code (the template's statements left out) is
    the same apart from comments, layout, names and order, most similar first, each named
    with both students.

    Compared as pygments' GLSL tokens: comments cut, declared names made one, numbers by
    value, sums and products in sorted order, statement by statement (app.similarity).
    `similarity` (three decimals, rounded down) is the smaller of the two files' shared
    fractions, so a short file inside a long one is not a copy of it; `class_median` is the
    batch's usual similarity to read it against.  Two files of one participant are no pair."""
    await find_batch(repository, batch_id)
    try:
        return await anyio.to_thread.run_sync(similar_in, repository, settings.scene, batch_id, minimum)
    except TooLargeToCompare as exc:
        raise APIError(422, "too_large_to_compare", exc.text) from exc


# -- charts ---------------------------------------------------------------------------

SVG = "image/svg+xml"
# The charts are ours and drawn as images (no script runs in an <img>), but matplotlib
# styles every shape inline: a page's strict policy would leave them unpainted.
SVG_HEADERS = {
    "Cache-Control": "no-store",
    "Content-Security-Policy": "default-src 'none'; style-src 'unsafe-inline'",
}


def main_diagnosis(report: GradeReport) -> Diagnosis | None:
    """A report's first error, else its first diagnosis."""
    diagnoses = report.diagnoses
    return next((d for d in diagnoses if d.severity == "error"), diagnoses[0] if diagnoses else None)


def _graded(items: list[Submission]) -> list[tuple[Submission, GradeReport]]:
    return [(i, report) for i in items if (report := graded_report(i)) is not None]


def _chart_labels(lang: str) -> dict[str, str]:
    t = instructor_strings(lang)
    return {k: t[k] for k in ("passed", "failed", "score", "count", "empty")}


@router.get(
    "/{batch_id}/scores.svg",
    summary="Histogram of the batch's scores (SVG)",
    response_class=Response,
    responses={200: {"content": {SVG: {}}, "description": "an SVG image"}},
)
async def scores_chart(repository: RepositoryDep, batch_id: str, lang: LanguageDep) -> Response:
    """Scores of the graded items in ten bins of 0 to 100, passed and not passed stacked,
    drawn on the server (matplotlib), so the page needs no script library."""
    from app.plots import score_histogram

    await find_batch(repository, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)

    def draw() -> bytes:  # every report parsed, then matplotlib: off the loop
        scores = [(float(i.score or 0.0), bool(i.passed)) for i, _ in _graded(items)]
        return score_histogram(scores, _chart_labels(lang))

    return Response(await anyio.to_thread.run_sync(draw), media_type=SVG, headers=SVG_HEADERS)


@router.get(
    "/{batch_id}/codes.svg",
    summary="Chart of the diagnosis codes in the batch (SVG)",
    response_class=Response,
    responses={200: {"content": {SVG: {}}, "description": "an SVG image"}},
)
async def codes_chart(repository: RepositoryDep, batch_id: str, lang: LanguageDep) -> Response:
    """How many graded items have each main diagnosis (the first error, else the first
    finding: its root cause, not the warnings that follow from it), by readable name in
    `lang`, the most common first: what this class gets wrong most often."""
    from app.plots import code_chart

    await find_batch(repository, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)

    def draw() -> bytes:  # off the loop: it grows with the class
        codes: Counter[str] = Counter()
        for _item, report in _graded(items):
            main = main_diagnosis(report)
            if main is not None:
                codes[diagnosis_name(main, lang)] += 1
        return code_chart(codes, _chart_labels(lang))

    return Response(await anyio.to_thread.run_sync(draw), media_type=SVG, headers=SVG_HEADERS)
