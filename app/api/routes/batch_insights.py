"""What an instructor reads about batches: the list, the charts, the similar pairs.

Beside `batches.py` (which creates, grades and exports them) and under the same auth:
the bearer token for scripts, the session cookie for the instructor's pages.
"""

from __future__ import annotations

import threading
from collections import Counter
from datetime import UTC, datetime
from typing import Annotated

import anyio.to_thread
from fastapi import APIRouter, Query, Request
from fastapi.responses import Response
from pydantic import BaseModel, Field

from app.api.deps import Instructor, LanguageDep, RepositoryDep, SettingsDep
from app.core.errors import not_found
from app.core.instructor_text import instructor_strings
from app.exports.public import graded_report
from app.storage.models import Batch, Submission
from app.storage.repository import BatchCounts, Repository
from app.views.diagnosis_names import diagnosis_name
from grader import Diagnosis, GradeReport, template_source

router = APIRouter(prefix="/api/batches", tags=["batches"], dependencies=[Instructor])


class BatchLinks(BaseModel):
    self: str
    page: str
    events: str
    results_csv: str
    results_json: str
    similar: str


class BatchSummary(BaseModel):
    id: str
    created_at: datetime
    kind: str = Field(description="moodle, zip or files")
    archive_name: str | None
    status: str = Field(description="queued, running or done")
    total: int
    queued: int
    running: int
    done: int
    passed: int
    failed: int
    regrades: int
    links: BatchLinks


class SimilarPairBody(BaseModel):
    a: str = Field(description="submission id of the first file")
    b: str = Field(description="submission id of the second file")
    similarity: float = Field(ge=0.0, le=1.0, description="the smaller of the two files' shared fraction")
    file_a: str
    file_b: str


def summary(request: Request, batch: Batch, counts: BatchCounts) -> BatchSummary:
    base = str(request.base_url).rstrip("/")
    api = f"{base}/api/batches/{batch.id}"
    created = batch.created_at if batch.created_at.tzinfo else batch.created_at.replace(tzinfo=UTC)
    return BatchSummary(
        id=batch.id,
        created_at=created,
        kind=batch.kind,
        archive_name=batch.archive_name,
        status=counts.status,
        total=counts.total,
        queued=counts.queued,
        running=counts.running,
        done=counts.done,
        passed=counts.passed,
        failed=counts.failed,
        regrades=batch.regrades,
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


def _template(scene: str) -> str:
    return template_source(scene).decode("utf-8", "replace")


def _similar(repository: Repository, scene: str, batch_id: str, threshold: float) -> list[SimilarPairBody]:
    from app.similarity import Document, similar_pairs  # copydetect takes 0.5 s to import

    items = repository.batch_sources(batch_id)
    version = ",".join(f"{i.id}:{i.sha256}" for i in items)
    key = (batch_id, threshold, scene + "|" + version)
    with _cache_lock:
        if key in _cache:
            return _cache[key]
    documents = [
        Document(i.id, i.filename, i.participant_id or i.student, i.source.decode("utf-8", "replace"))
        for i in items
    ]
    pairs = similar_pairs(documents, _template(scene), threshold)
    found = [SimilarPairBody(a=p.a, b=p.b, similarity=p.similarity, file_a=p.file_a, file_b=p.file_b)
             for p in pairs]  # fmt: skip
    with _cache_lock:
        if len(_cache) >= 64:
            _cache.pop(next(iter(_cache)))
        _cache[key] = found
    return found


def similar_in(repository: Repository, scene: str, batch_id: str, threshold: float) -> list[SimilarPairBody]:
    """The pairs (shared with the batch page); call it from a thread."""
    return _similar(repository, scene, batch_id, round(threshold, 3))


@router.get("/{batch_id}/similar", summary="Pairs of submissions that are the same modulo names")
async def similar(
    settings: SettingsDep,
    repository: RepositoryDep,
    batch_id: str,
    minimum: Annotated[float, Query(alias="min", ge=0.0, le=1.0, description="the lowest similarity")] = 0.8,
) -> list[SimilarPairBody]:
    """Pairs of a batch's submissions whose own code (the template's lines left out) is the
    same apart from comments, whitespace and identifier names, most similar first.

    Fingerprints: pygments' GLSL tokens with every name made one letter, winnowed k-grams
    (copydetect).  `similarity` is the smaller of the two files' shared fractions, so a short
    file inside a long one is not a copy of it.  Two files of one participant are no pair."""
    await find_batch(repository, batch_id)
    return await anyio.to_thread.run_sync(similar_in, repository, settings.scene, batch_id, minimum)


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
    scores = [(float(i.score or 0.0), bool(i.passed)) for i, _ in _graded(items)]
    svg = await anyio.to_thread.run_sync(score_histogram, scores, _chart_labels(lang))
    return Response(svg, media_type=SVG, headers=SVG_HEADERS)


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
    codes: Counter[str] = Counter()
    for _item, report in _graded(items):
        main = main_diagnosis(report)
        if main is not None:
            codes[diagnosis_name(main, lang)] += 1
    svg = await anyio.to_thread.run_sync(code_chart, codes, _chart_labels(lang))
    return Response(svg, media_type=SVG, headers=SVG_HEADERS)
