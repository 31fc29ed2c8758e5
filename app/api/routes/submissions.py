"""Students' submissions: upload, report, images, preview, source, Gradescope's shape."""

from __future__ import annotations

import logging
from dataclasses import fields, replace
from datetime import UTC, datetime
from typing import Annotated

import anyio.to_thread
from fastapi import APIRouter, File, Form, Query, Request, UploadFile
from fastapi.responses import PlainTextResponse, Response

from app.api.deps import AttemptsDep, FilesDep, RepositoryDep, RunnerDep, SettingsDep
from app.api.fieldrules import checked
from app.api.holds import release_hold, student_hold
from app.api.openapi import ErrorBody
from app.api.schemas import (
    AcceptedSubmission,
    GradedSubmission,
    GradescopeResults,
    PendingSubmission,
    SubmissionBody,
    SubmissionLinks,
)
from app.api.submitters import keep_attempt, launched_by, passes_so_far
from app.core.errors import APIError, not_found, storage_unavailable, too_large
from app.exports.gradescope import gradescope_results, gradescope_withheld
from app.exports.public import graded_report, image_names, public_report
from app.exports.release import Hold, holding, withheld, withheld_text
from app.grading.store import config_key, current_config
from app.storage.files import NO_PREVIEW, PREVIEW, ImageStore, image_item
from app.storage.health import storage_fault
from app.storage.models import STATE_DONE, Submission
from app.storage.repository import NewItem, Repository
from app.views.thumbnails import resized_webp, snap_size
from grader import GradeReport, RejectedSource, Text, decode_shader, preview_frames, public_frames

log = logging.getLogger("app.submissions")
router = APIRouter(prefix="/api/submissions", tags=["submissions"])


def links(request: Request, row: Submission, report: GradeReport | None) -> SubmissionLinks:
    base = str(request.base_url).rstrip("/")
    api = f"{base}/api/submissions/{row.id}"
    images = {name: f"{api}/images/{name}.png" for name in image_names(report)} if report else {}
    return SubmissionLinks(
        self=api,
        page=f"{base}/s/{row.id}",
        preview=f"{api}/preview",
        source=f"{api}/source",
        gradescope=f"{api}/gradescope.json",
        images=images,
    )


def release_note(hold: Hold) -> dict[str, str]:
    return {"hidden_sets": "withheld", "shown_after": hold.iso, **withheld_text(hold).by_language()}


def submission_body(request: Request, row: Submission, hold: Hold | None = None) -> SubmissionBody:
    """The one builder of a submission's answer: the engine's report (public part) plus id,
    state and links once graded, else the state.  The routes return it as it is; its model
    checks and serialises it (`note` only where there is one).  `hold`: the hidden sets'
    release for a student reader; before it, they are left out (app.exports.release)."""
    report = graded_report(row)
    held = holding(hold, report)
    if report is not None and held is not None:
        report = withheld(report)
    if report is None:
        return PendingSubmission(
            id=row.id,
            state=row.state,
            status=row.state,
            file=row.filename,
            student=row.student,
            created_at=row.created_at.isoformat(),
            links=links(request, row, None),
            # the service failed on it once: it is retried
            note=_RETRYING.by_language() if row.status == "internal_error" else None,
        )
    public = public_report(report)
    body = GradedSubmission(
        **{f.name: getattr(public, f.name) for f in fields(GradeReport) if f.name != "frames"},
        frames=public_frames(public),
        id=row.id,
        state="done",
        student=row.student,
        created_at=row.created_at.isoformat(),
        links=links(request, row, public),
    )
    if body.status == "internal_error":  # not a grade: neither passed nor failed
        body = replace(body, passed=None, score=None, note=_NOT_GRADED.by_language())
    if held is not None:  # a verdict or a total would tell how the hidden sets did
        body = replace(body, passed=None, score=None, release=release_note(held))
    return body


_RETRYING = Text(
    "Not graded yet: the service failed on this submission (not your mistake) and will retry it.",
    "まだ採点されていません: サービスがこの提出で失敗しました（あなたの誤りではありません）。"
    "自動的にやり直します。",
)
_NOT_GRADED = Text(
    "Not graded: the service failed on this submission several times (not your mistake). "
    "Tell your instructor.",
    "未採点: サービスがこの提出で何度か失敗しました（あなたの誤りではありません）。教員に知らせてください。",
)


async def _get(repository: Repository, submission_id: str) -> Submission:
    if len(submission_id) > 40:
        raise not_found()
    row = await anyio.to_thread.run_sync(repository.get_submission, submission_id)
    if row is None:
        raise not_found()
    return row


_MODEL_OF_STATUS = {"model": SubmissionBody}
_REPORT_OR_ERROR = {"model": SubmissionBody | ErrorBody}  # fail_on_error's report, or an error


@router.post(
    "",
    status_code=201,
    response_model=SubmissionBody | AcceptedSubmission,
    summary="Upload a vertex shader",
    responses={
        202: {
            **_MODEL_OF_STATUS,
            "description": "wait=true: not graded within GRADER_WAIT_TIMEOUT_S (Retry-After)",
        },
        413: {"description": "file too large"},
        422: {**_REPORT_OR_ERROR, "description": "missing field; fail_on_error: the report, not passed"},
        429: {"description": "too many uploads"},
        503: {
            **_REPORT_OR_ERROR,
            "description": "storage down or disk full (Retry-After); fail_on_error: not graded in time",
        },
    },
)
async def create_submission(
    request: Request,
    response: Response,
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    attempts: AttemptsDep,
    file: Annotated[UploadFile, File(description="the vertex shader, e.g. ggsample10.vert")],
    student: Annotated[
        str | None,
        Form(
            max_length=200,
            description="name, student number or Moodle participant id ('参加者1234'): the "
            "attempt is kept on the server for that student",
        ),
    ] = None,
    wait: Annotated[bool, Query(description="answer when graded, with the report")] = False,
    fail_on_error: Annotated[
        bool, Query(description="with wait: 422 unless it passes (for curl -f)")
    ] = False,
    lti_ticket: Annotated[
        str | None, Form(max_length=128, description="the ticket of a page launched from the course (LTI)")
    ] = None,
) -> SubmissionBody | AcceptedSubmission:
    """Store the shader and grade it.  Without `wait` the answer is 201 at once with the
    id and links (poll the submission or open its page); with `wait=true` it comes when the
    grade is stored, with the whole report.  `fail_on_error=true` makes a shader that does
    not pass a 422, so `curl -f` fails in CI.  Uploads are rate-limited per client address
    (429 with Retry-After), the token taken before the body is read (app.api.bodyrules).
    Every answer is its model, checked by FastAPI; only the status (and Retry-After) vary."""
    client = request.client.host if request.client else "unknown"
    known = getattr(runner, "storage", None)  # the storage's last word (app.storage.health)
    if known is not None and not known.ok:  # it would not be stored, or never graded
        raise storage_unavailable(known.state()["storage"])
    data = await file.read(settings.max_file_bytes + 1)
    if len(data) > settings.max_file_bytes:
        raise too_large(settings.max_file_bytes, "shader")
    item = NewItem(
        filename=file.filename or "upload.vert", source=data, student=(student or "").strip() or None
    )
    holder = await launched_by(request, lti_ticket)
    if holder is not None:  # the course said who this is: their name, not a typed one
        item = replace(item, student=(holder.name or holder.student_key)[:200])
    checked("file", item.filename)  # the same rules on every database (app.api.fieldrules)
    checked("student", item.student)

    def store_and_submit() -> Submission:  # one thread for the three: each hop is a wait
        row = repository.create_submission(item)
        if holder is not None:  # before it is graded, so its grade is owed to the platform
            request.app.state.lti_people.attach(row.id, holder)
        runner.submit(row.id, 0, client)
        return row

    row = await anyio.to_thread.run_sync(store_and_submit)
    await keep_attempt(request, response, attempts, item, row, holder)
    if not wait:
        return AcceptedSubmission(
            id=row.id, state=row.state, status=row.state, links=links(request, row, None)
        )
    graded = await runner.wait(row.id, settings.upload_wait_s)
    row = await _get(repository, row.id)
    body = submission_body(request, row, await student_hold(request, settings, repository, row))
    if not graded or row.state != STATE_DONE:  # past the bound: not a grade, so not a 201 or a 422
        response.status_code = 503 if fail_on_error else 202
        response.headers["Retry-After"] = "5"
    elif fail_on_error and not passes_so_far(body):
        response.status_code = 422
    return body


@router.get(
    "/{submission_id}", response_model=SubmissionBody, summary="The report (or the state while grading)"
)
async def get_submission(
    request: Request, settings: SettingsDep, repository: RepositoryDep, submission_id: str
) -> SubmissionBody:
    """The engine's report: status, passed, score, the diagnoses (each with its line and a
    message in English and Japanese), one row per frame, links to the images; while the
    submission waits or is graded, only its id, state and links.  Before the hidden sets'
    release (its batch's, else GRADER_RELEASE_HIDDEN_AT), a student's answer leaves them
    out: `passed` and `score` are null and `release` says when they are shown; the
    instructor's (bearer token or session) has everything."""
    row = await _get(repository, submission_id)
    return submission_body(request, row, await student_hold(request, settings, repository, row))


@router.get(
    "/{submission_id}/gradescope.json",
    response_model=GradescopeResults,
    summary="The result in Gradescope's results.json shape",
    responses={409: {"description": "not graded yet"}},
)
async def gradescope(
    request: Request, settings: SettingsDep, repository: RepositoryDep, submission_id: str
) -> GradescopeResults:
    """The grade as Gradescope's autograder `results.json`: the score, one test per
    coefficient set and the position check.  409 until graded.  Before the hidden sets'
    release a student's copy has the course sets' tests only, one test saying when the
    hidden sets are shown and no score; the instructor's copy (bearer token) has every
    test, the hidden sets' marked `after_published` for Gradescope to hold."""
    row = await _get(repository, submission_id)
    report = graded_report(row)
    if report is None:
        raise APIError(409, "not_graded", Text("Not graded yet.", "まだ採点されていません。"))
    hold = await student_hold(request, settings, repository, row)
    held = holding(hold, report)
    if held is not None:
        return GradescopeResults.model_validate(gradescope_withheld(public_report(withheld(report)), held))
    instructor_view = holding(await anyio.to_thread.run_sync(release_hold, settings, repository, row), report)
    results = gradescope_results(public_report(report), hidden_after_published=instructor_view is not None)
    return GradescopeResults.model_validate(results)


@router.get(
    "/{submission_id}/source", summary="The student's own source, as text", response_class=PlainTextResponse
)
async def source(repository: RepositoryDep, submission_id: str) -> PlainTextResponse:
    """The student's file as text (UTF-8; a byte-order mark and CRLF line ends removed)."""
    row = await _get(repository, submission_id)
    try:
        text = decode_shader(row.source, max_bytes=max(len(row.source), 1)).text
    except RejectedSource:
        text = row.source.decode("utf-8", errors="replace").replace("\r\n", "\n")
    return PlainTextResponse(text, headers={"Cache-Control": "private, max-age=3600"})


def _pictures_coming(row: Submission) -> bool:
    """A student's graded upload: its worker draws the pictures right after the report."""
    return row.batch_id is None and row.state == STATE_DONE and row.config_key is not None


async def _ensure_images(
    row: Submission, settings: SettingsDep, runner: RunnerDep, repository: Repository
) -> None:
    """A student's images come from the worker that graded it: wait for its picture
    step, up to that step's time limit (a grade of long ago has had it); a batch item's,
    or a student's that did not come, are drawn the first time someone looks at them."""
    if row.images_ready or row.config_key is None:
        return
    if _pictures_coming(row):
        stored = row.updated_at if row.updated_at.tzinfo else row.updated_at.replace(tzinfo=UTC)
        left = settings.timeout_s + 5.0 - max((datetime.now(UTC) - stored).total_seconds(), 0.0)
        if left > 0 and await runner.wait_pictures(row.id, left):
            latest = await anyio.to_thread.run_sync(repository.get_submission, row.id)
            if latest is not None and latest.images_ready:
                return
    await runner.render_images(row.id, row.config_key, settings.timeout_s + 30.0)


_CACHED = {"Cache-Control": "private, max-age=86400"}


@router.get(
    "/{submission_id}/images/{name}.png", summary="One of the report's images", response_class=Response
)
async def image(
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    files: FilesDep,
    submission_id: str,
    name: str,
) -> Response:
    """A PNG of one course frame: `student-K`, `reference-K` or `difference-K`.  Batch
    items' images are drawn the first time they are asked for."""
    row = await _get(repository, submission_id)
    report = graded_report(row)
    if report is None or row.config_key is None or name not in image_names(report):
        raise not_found("image")
    key = row.config_key
    data = await anyio.to_thread.run_sync(files.read, row.id, key, image_item(name))
    if data is None:
        await _ensure_images(row, settings, runner, repository)
        data = await anyio.to_thread.run_sync(files.read, row.id, key, image_item(name))
    if data is None:
        raise not_found("image")
    return Response(data, media_type="image/png", headers=_CACHED)


@router.get(
    "/{submission_id}/images/{name}.webp",
    summary="One of the report's images as WebP, at a width the page shows (?size=120, 240, 320, 640)",
    response_class=Response,
)
async def image_webp(
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    files: FilesDep,
    submission_id: str,
    name: str,
    size: Annotated[int | None, Query(ge=16, le=4096, description="width in pixels")] = None,
) -> Response:
    """The same image as the PNG, as WebP scaled to one of the widths the pages use (a size
    asked for snaps up to the next one, so each image has a few cached sizes at most)."""
    width = snap_size(size)
    row = await _get(repository, submission_id)
    report = graded_report(row)
    if report is None or row.config_key is None or name not in image_names(report):
        raise not_found("image")
    key, item = row.config_key, f"thumb-{name}-{width}.webp"
    data = await anyio.to_thread.run_sync(files.read, row.id, key, item)
    if data is not None:
        return Response(data, media_type="image/webp", headers=_CACHED)
    png = await anyio.to_thread.run_sync(files.read, row.id, key, image_item(name))
    if png is None:
        await _ensure_images(row, settings, runner, repository)
        png = await anyio.to_thread.run_sync(files.read, row.id, key, image_item(name))
    if png is None:
        raise not_found("image")
    size_config = report.engine.get("config", {}).get("image_size") or [320, 240]
    crop = int(size_config[1]) if name.startswith("difference-") else None  # drop the legend strip
    data = await anyio.to_thread.run_sync(resized_webp, png, width, crop)
    try:
        await anyio.to_thread.run_sync(files.write, row.id, key, {item: data})
    except Exception as error:  # a cache: a full disk or a database away must not fail the read
        if storage_fault(error) is None:
            raise
        log.warning("thumbnail %s of %s not kept: %s", item, row.id, error)
    return Response(data, media_type="image/webp", headers=_CACHED)


async def _read_preview(files: ImageStore, submission_id: str, key: str) -> tuple[bytes | None, bool]:
    """(the preview, whether it is known that there is none)."""
    data = await anyio.to_thread.run_sync(files.read, submission_id, key, PREVIEW)
    if data is not None:
        return data, False
    return None, await anyio.to_thread.run_sync(files.read, submission_id, key, NO_PREVIEW) is not None


@router.get(
    "/{submission_id}/preview",
    summary="The animated preview (WebP), drawn on first request",
    response_class=Response,
)
async def preview(
    settings: SettingsDep, repository: RepositoryDep, runner: RunnerDep, files: FilesDep, submission_id: str
) -> Response:
    """An animated WebP of yours beside the reference, one coefficient set a second, made
    on first request from the grade's own pictures (the shader is not run again) and
    kept.  404 when the shader cannot be previewed."""
    row = await _get(repository, submission_id)
    key = row.config_key or config_key(
        await anyio.to_thread.run_sync(lambda: current_config(settings, repository, images=False))
    )
    data, none = await _read_preview(files, row.id, key)
    if data is None and not none:
        report = graded_report(row)
        if report is not None and preview_frames(report.frames):
            await _ensure_images(row, settings, runner, repository)  # a student's: drawn already
        await runner.render_preview(row.id, key, settings.timeout_s + 30.0)  # one at a time per id
        data, none = await _read_preview(files, row.id, key)
    if data is not None:
        return Response(data, media_type="image/webp", headers=_CACHED)
    if not none:
        raise APIError(
            503,
            "preview_pending",
            Text(
                "The preview is not drawn yet; try again in a moment.",
                "プレビューはまだ描かれていません。少し待ってからもう一度試してください。",
            ),
            headers={"Retry-After": "5"},
        )
    why = await anyio.to_thread.run_sync(files.read, row.id, key, NO_PREVIEW)
    if why in (b"timeout", b"driver_crash"):
        raise APIError(
            404,
            "no_preview",
            Text(
                f"No preview: the shader did not run to the end within the {settings.timeout_s:g} s "
                "grading limit (it is slow, or it crashed the driver).",
                f"プレビューはありません: シェーダが採点の制限時間 {settings.timeout_s:g} 秒以内に"
                "最後まで実行できませんでした（遅いか、ドライバを停止させました）。",
            ),
        )
    if why == b"rejected":
        raise APIError(
            404,
            "no_preview",
            Text(
                "No preview: the file was not accepted.",
                "ファイルを受け付けなかったためプレビューはありません。",
            ),
        )
    raise APIError(
        404,
        "no_preview",
        Text(
            "No preview: the shader does not compile.",
            "シェーダがコンパイルできないためプレビューはありません。",
        ),
    )
