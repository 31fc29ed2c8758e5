"""Instructors' batches: a Moodle zip (or any zip, or several files) in; progress, results,
the filled Moodle worksheet out; regrade without uploading again."""

from __future__ import annotations

import asyncio
import logging
from collections.abc import AsyncIterator
from datetime import UTC, datetime
from typing import Annotated, Any
from urllib.parse import quote

import anyio.to_thread
from fastapi import APIRouter, File, Query, Request, UploadFile
from fastapi.responses import Response
from sse_starlette import EventSourceResponse, ServerSentEvent

from app.api.deps import AttemptsDep, Instructor, RepositoryDep, RunnerDep, SettingsDep
from app.api.fieldrules import checked_items
from app.api.schemas import (
    BatchCreated,
    BatchProgress,
    BatchRelease,
    BatchResults,
    NewBatchLinks,
    ReleaseSetting,
)
from app.api.sse import KEEP_ALIVE_S, event, event_stream
from app.core.errors import APIError, not_found, too_large
from app.exports import moodle, results
from app.exports import worksheet as sheets
from app.exports.archive import ArchiveError, ArchiveLimits, read_zip
from app.exports.release import Hold, batch_hold, installation_hold, zone_name
from app.grading.progress import batch_key
from app.http.bounded_work import off_loop
from app.storage.attempts import AttemptBook
from app.storage.counts import BatchCounts
from app.storage.health import storage_fault
from app.storage.models import Batch, Submission
from app.storage.releases import set_release
from app.storage.repository import NewItem, Repository
from app.storage.student_keys import moodle_key
from grader import Text

log = logging.getLogger("app.batches")
router = APIRouter(prefix="/api/batches", tags=["batches"], dependencies=[Instructor])


def _progress(batch: Batch, counts: BatchCounts) -> BatchProgress:
    return BatchProgress.of(batch, counts)


async def _batch(repository: Repository, batch_id: str) -> Batch:
    batch = await anyio.to_thread.run_sync(repository.get_batch, batch_id) if len(batch_id) <= 40 else None
    if batch is None:
        raise not_found("batch")
    return batch


async def _read_limited(upload: UploadFile, limit: int, what: str) -> bytes:
    data = await upload.read(limit + 1)
    if len(data) > limit:
        raise too_large(limit, what)
    return data


async def _keep_attempts(attempts: AttemptBook, batch_id: str, items: list[NewItem], ids: list[str]) -> None:
    """Moodle's participants: each file is an attempt of theirs (the per-student view)."""
    participants = [
        (moodle_key(item.participant_id), item.participant_name or item.participant_id, submission_id)
        for item, submission_id in zip(items, ids, strict=True)
        if item.participant_id
    ]
    try:
        await anyio.to_thread.run_sync(attempts.record_batch, participants)
    except Exception as error:  # the grades come first: a storage fault loses the per-student view only
        if storage_fault(error) is None:
            raise
        log.warning("attempts of batch %s not kept: %s", batch_id, error)


@router.post(
    "",
    status_code=202,
    response_model=BatchCreated,
    summary="Grade a Moodle zip, any zip of .vert files, or several files",
)
async def create_batch(
    request: Request,
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    attempts: AttemptsDep,
    archive: Annotated[
        UploadFile | None, File(description="one zip (Moodle's 'Download all submissions')")
    ] = None,
    files: Annotated[list[UploadFile] | None, File(description="several shader files")] = None,
) -> BatchCreated:
    """Grade a whole class: Moodle's "Download all submissions" zip as `archive` (one
    folder per participant; participants are read from the names), any zip of .vert files,
    or several files as `files`.  Answers 202 at once; follow `links.events` or poll
    `links.self` until `status` is `done`."""
    if archive is None and not files:
        raise APIError(
            422,
            "invalid_request",
            Text(
                "Missing field: send multipart field 'archive' (a zip) or 'files'.",
                "項目がありません。マルチパートの 'archive'（zip）または 'files' を送ってください。",
            ),
        )
    items: list[NewItem] = []
    kind = "files"
    name = None
    if archive is not None:
        data = await _read_limited(archive, settings.max_archive_bytes, "batch")
        limits = ArchiveLimits(settings.max_zip_members, settings.max_zip_bytes, settings.max_file_bytes)
        try:
            members = await anyio.to_thread.run_sync(read_zip, data, limits, (".vert",))
        except ArchiveError as exc:
            detail = None if exc.member is None else {"member": exc.member}
            raise APIError(400, exc.code, exc.text, detail=detail) from exc
        kind, entries = moodle.entries(members)
        name = archive.filename
        items += [NewItem(e.filename, e.data, None, e.participant_id, e.participant_name) for e in entries]
    total = 0
    for upload in files or []:
        data = await upload.read(settings.max_file_bytes + 1)
        total += len(data)
        if total > settings.max_archive_bytes:
            raise too_large(settings.max_archive_bytes, "batch")
        items.append(
            NewItem(upload.filename or f"file-{len(items)}.vert", data[: settings.max_file_bytes + 1])
        )
    if not items:
        raise APIError(
            400,
            "empty_batch",
            Text(
                "The upload contains no .vert file to grade.",
                "採点する .vert ファイルがアップロードに含まれていません。",
            ),
        )
    checked_items(items, name)  # the same on every database
    batch, ids = await anyio.to_thread.run_sync(repository.create_batch, kind, name, items)
    await anyio.to_thread.run_sync(runner.submit_many, ids, 1, f"batch:{batch.id}")
    await _keep_attempts(attempts, batch.id, items, ids)
    api = f"{str(request.base_url).rstrip('/')}/api/batches/{batch.id}"
    return BatchCreated(
        id=batch.id,
        status="queued",
        total=len(ids),
        kind=kind,
        links=NewBatchLinks(
            self=api,
            events=f"{api}/events",
            results_csv=f"{api}/results.csv",
            results_json=f"{api}/results.json",
        ),
    )


@router.get(
    "/{batch_id}", response_model=BatchProgress, summary="Progress: status, total, done, passed, failed"
)
async def get_batch(repository: RepositoryDep, batch_id: str) -> BatchProgress:
    """How far the batch is: total items, how many are queued, running, done, passed and
    not passed, and how often it was regraded."""
    batch = await _batch(repository, batch_id)
    return _progress(batch, await anyio.to_thread.run_sync(repository.batch_counts, batch_id))


@router.get(
    "/{batch_id}/events",
    summary="The same progress as server-sent events",
    response_class=EventSourceResponse,
)
async def batch_events(
    request: Request,
    repository: RepositoryDep,
    runner: RunnerDep,
    batch_id: str,
    interval: Annotated[
        float, Query(ge=0.05, le=10.0, description="at most one progress event in this many seconds")
    ] = 0.5,
) -> EventSourceResponse:
    """The progress as server-sent events: a `progress` event whenever the counts change
    (at most one per `interval`) and a final `done` event; comments keep the connection
    alive while nothing changes."""
    batch = await _batch(repository, batch_id)
    key = batch_key(batch_id)

    async def stream() -> AsyncIterator[ServerSentEvent]:
        last: BatchProgress | None = None
        seen = runner.progress.snapshot(key).version
        while True:
            counts = await anyio.to_thread.run_sync(repository.batch_counts, batch_id)  # after `seen`
            progress = _progress(batch, counts)
            if progress != last:
                last = progress
                data = progress.model_dump_json()
                yield event("progress", data)
                if counts.status == "done":
                    yield event("done", data)
                    return
                await asyncio.sleep(interval)  # a burst of grades is one event
            seen = (await runner.progress.next(key, seen, KEEP_ALIVE_S)).version

    return event_stream(request, stream(), retry_ms=2000)  # 429 past the caps (app.http.streams)


def _rows(request: Request, items: list[Submission], lang: str) -> list[dict[str, Any]]:
    return results.result_rows(items, str(request.base_url).rstrip("/"), lang)


Lang = Annotated[str, Query(pattern="^(ja|en|both)$", description="language of the feedback text")]


@router.get("/{batch_id}/results.json", response_model=BatchResults, summary="One row per submission")
async def results_json(
    request: Request, repository: RepositoryDep, batch_id: str, lang: Lang = "both"
) -> BatchResults:
    """One row per item: participant, file, status, passed, score, a one-line feedback in
    the chosen language and the link to the item's result page."""
    batch = await _batch(repository, batch_id)
    counts = await anyio.to_thread.run_sync(repository.batch_counts, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)
    rows = await off_loop(request, _rows, request, items, lang)  # every report parsed: off the loop
    return BatchResults.model_validate({**dict(_progress(batch, counts)), "results": rows})


@router.get(
    "/{batch_id}/results.csv",
    summary="One row per submission, as CSV (UTF-8 with BOM, for Excel)",
    response_class=Response,
)
async def results_csv(
    request: Request, repository: RepositoryDep, batch_id: str, lang: Lang = "both"
) -> Response:
    """The rows of results.json as CSV, UTF-8 with a byte-order mark so Excel reads the
    Japanese names."""
    await _batch(repository, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)
    text = await off_loop(request, lambda: results.results_csv(_rows(request, items, lang)))
    return Response(
        text,
        media_type="text/csv; charset=utf-8",
        headers={"Content-Disposition": f'attachment; filename="results-{batch_id}.csv"'},
    )


def _download_name(batch: Batch) -> str:
    """The filled worksheet's file name: the batch's (its zip's name, `.csv`), so the week's
    worksheets are told apart in Downloads; ASCII for old clients, UTF-8 for the rest."""
    stem = (batch.archive_name or f"batch-{batch.id}").replace("/", "_").replace("\\", "_")
    stem = stem[:-4] if stem.lower().endswith(".zip") else stem
    name = "".join(c for c in stem if c.isprintable()).strip() or f"batch-{batch.id}"
    ascii_name = "".join(c if c.isascii() and c not in '"%;' else "_" for c in name)
    return f"attachment; filename=\"{ascii_name}.csv\"; filename*=UTF-8''{quote(name + '.csv')}"


@router.post(
    "/{batch_id}/moodle-worksheet",
    summary="Moodle's grading worksheet with Grade and Feedback filled",
    response_class=Response,
)
async def moodle_worksheet(
    settings: SettingsDep,
    repository: RepositoryDep,
    batch_id: str,
    worksheet: Annotated[UploadFile, File(description="the CSV from Moodle's 'Download grading worksheet'")],
    lang: Lang = "both",
) -> Response:
    """Upload Moodle's grading worksheet CSV ("Download grading worksheet"); get it back
    with `Grade` and `Feedback comments` filled for each participant of this batch (the
    best file when one sent several), every other byte as it came, in the encoding it came
    in (UTF-8 with or without BOM, UTF-16, Shift_JIS, Windows-1252/Latin-1) and with its
    headers in any language Moodle writes.  422 `feedback_not_encodable` when a feedback
    cannot be written in that encoding.  Upload the result to Moodle ("Upload grading
    worksheet"); it downloads as the batch's name."""
    batch = await _batch(repository, batch_id)
    data = await _read_limited(worksheet, settings.max_worksheet_bytes, "worksheet")
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)

    def fill() -> sheets.Filled:  # seconds for a big worksheet: never on the event loop
        return sheets.fill_worksheet(data, moodle.worksheet_grades(items, lang))

    try:
        filled = await anyio.to_thread.run_sync(fill)
    except sheets.WorksheetError as exc:
        raise APIError(exc.status, exc.code, exc.text) from exc
    if filled.rows == 0:
        raise APIError(
            422,
            "no_matching_rows",
            Text(
                "No row of this worksheet belongs to a graded participant of this batch: is it the "
                "worksheet of another assignment or course, or a batch that is not Moodle's zip? "
                "Download the grading worksheet of the assignment whose submissions this batch graded.",
                "この成績ワークシートには、このバッチで採点した参加者の行が 1 つもありません。"
                "別の課題やコースのワークシートか、Moodle の zip ではないバッチではありませんか。"
                "このバッチで採点した提出の課題の評定ワークシートをダウンロードしてください。",
            ),
        )
    headers = {"Content-Disposition": _download_name(batch), "X-Rows-Filled": str(filled.rows)}
    return Response(filled.data, media_type=f"text/csv; charset={filled.encoding.charset}", headers=headers)


@router.post(
    "/{batch_id}/regrade",
    status_code=202,
    response_model=BatchProgress,
    summary="Grade every item again with the current settings",
)
async def regrade(repository: RepositoryDep, runner: RunnerDep, batch_id: str) -> BatchProgress:
    """Put every item back in the queue, graded again with the current settings and
    coefficient sets; old results stay until the new ones land."""
    batch = await _batch(repository, batch_id)
    ids = await anyio.to_thread.run_sync(repository.requeue_batch, batch_id)
    # Counted before the jobs go out: the answer says every item is queued again (read
    # after, a quick item could already be graded and a page never show the restart).
    counts = await anyio.to_thread.run_sync(repository.batch_counts, batch_id)
    await anyio.to_thread.run_sync(runner.submit_many, ids, 1, f"batch:{batch_id}")
    return _progress(batch, counts)


def release_of(settings: SettingsDep, batch: Batch) -> BatchRelease:
    default = installation_hold(settings.release_hidden_at)
    own = batch_hold(batch, None)
    applies: Hold | None = batch_hold(batch, default)
    return BatchRelease(
        batch_release_at=own.iso if own else None,
        installation_release_at=default.iso if default else None,
        release_at=applies.iso if applies else None,
        released=applies is None or applies.until <= datetime.now(UTC),
    )


@router.get("/{batch_id}/release", response_model=BatchRelease, summary="When students see the hidden sets")
async def get_release(settings: SettingsDep, repository: RepositoryDep, batch_id: str) -> BatchRelease:
    """The batch's own release time of the hidden sets' results, the installation's
    default, the one that applies and whether students see them now."""
    return release_of(settings, await _batch(repository, batch_id))


@router.put(
    "/{batch_id}/release", response_model=BatchRelease, summary="Set when students see the hidden sets"
)
async def put_release(
    settings: SettingsDep, repository: RepositoryDep, batch_id: str, setting: ReleaseSetting
) -> BatchRelease:
    """Before `release_at` a student reading a submission of this batch (its page, JSON,
    event stream, Gradescope's results.json) sees the course sets' results and when the
    hidden sets are shown; after it, everything.  A moment now or past releases at once
    (`now: true`: by the server's clock); null goes back to the installation's default.
    The instructor always sees everything."""
    await _batch(repository, batch_id)
    at = datetime.now(UTC) if setting.now else setting.release_at
    zone = setting.zone or (zone_name(at) if at is not None else None)
    await anyio.to_thread.run_sync(set_release, repository.sessions, batch_id, at, zone)
    return release_of(settings, await _batch(repository, batch_id))
