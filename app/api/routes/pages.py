"""The pages students see: the upload page and the result page (Jinja2, no build step).

The result page is drawn on the server: verdict, the score's parts, the diagnoses on the
student's highlighted source.  While a submission is still being graded the page says
which stage it is in, and `/s/{id}/events` (server-sent events) sends the graded part
of the page the moment the report is stored, then says when the pictures are there.
Scripts and styles are files of their own (no inline script or style: strict CSP).
"""

from __future__ import annotations

import asyncio
import hashlib
from collections.abc import AsyncIterator
from datetime import UTC
from functools import lru_cache
from typing import Any

import anyio.to_thread
from fastapi import APIRouter, Request
from fastapi.responses import HTMLResponse, Response
from sse_starlette import EventSourceResponse, ServerSentEvent

from app.api.deps import LanguageDep, RepositoryDep, RunnerDep, SettingsDep
from app.api.holds import student_hold
from app.api.sse import event, event_stream
from app.core.errors import not_found
from app.exports.public import graded_report, public_report
from app.exports.release import Hold
from app.grading.progress import WORKER_STAGES, shown_stage
from app.http.bounded_work import off_loop
from app.http.headers import framed_by
from app.lti.deep_linking import plain_origin
from app.storage.lti_people import LtiPeople
from app.storage.models import STATE_DONE, STATE_RUNNING, Submission
from app.storage.repository import Repository
from app.views.favicon import favicon_ico
from app.views.i18n import UI, strings
from app.views.instructor_text import instructor_strings, owner_of
from app.views.legend import legend_svg
from app.views.result_view import build_view
from app.views.source_view import HIGHLIGHT_BOUND_S, MAX_LINES, highlight_css
from app.views.templating import YEAR_S, page_templates
from grader import RejectedSource, decode_shader

router = APIRouter(include_in_schema=False)
templates = page_templates()
_IMAGES_WAIT_S = 15.0  # how long the event stream waits for the pictures after the verdict


def _context(lang: str, **context: object) -> dict[str, Any]:
    return {"lang": lang, "t": strings(lang), "ui": UI, **context}


def _page(request: Request, name: str, lang: str, status_code: int = 200, **context: object) -> HTMLResponse:
    response = templates.TemplateResponse(request, name, _context(lang, **context), status_code=status_code)
    if request.query_params.get("lang") in ("ja", "en"):
        response.set_cookie("lang", lang, max_age=365 * 86400, samesite="lax")
    return response


def student_source(row: Submission) -> str:
    """The student's file as text, the way the grader read it (BOM and CRLF removed)."""
    try:
        return decode_shader(row.source, max_bytes=max(len(row.source), 1)).text
    except RejectedSource:
        return row.source.decode("utf-8", errors="replace").replace("\r\n", "\n")


def body_context(row: Submission, lang: str, hold: Hold | None = None) -> dict[str, Any]:
    """What the graded part of the page needs (empty while the row is not graded); `hold`:
    the hidden sets' release for a student reader (app.exports.release).

    Up to seconds of work on a pathological source (the highlighting, bounded in
    app.views.source_view): call it from a thread, never on the event loop."""
    graded = graded_report(row)
    if graded is None:
        return {"view": None, "images_ready": False}
    report = public_report(graded)  # the view shows hidden frames as pass or fail only
    source = "" if report.status == "rejected" and not row.source.strip() else student_source(row)
    view = build_view(report, source, lang, hold)
    t = strings(lang)
    return {
        "view": view,
        "images_ready": bool(row.images_ready) or not view.course_frames,
        "legend_svg": legend_svg(view.tolerance, t["tolerance"]),
        "source_bound_s": HIGHLIGHT_BOUND_S,
        "source_max_lines": MAX_LINES,
    }


def waiting_stage(row: Submission) -> str:
    """What a student waits on (app.grading.progress.shown_stage of the row)."""
    return shown_stage(row.state, row.stage)


async def _row(repository: Repository, submission_id: str) -> Submission | None:
    if len(submission_id) > 40:
        return None
    return await anyio.to_thread.run_sync(repository.get_submission, submission_id)


@router.get("/", response_class=HTMLResponse)
async def upload_page(request: Request, lang: LanguageDep, settings: SettingsDep) -> HTMLResponse:
    return _page(
        request, "index.html", lang, max_file_bytes=settings.max_file_bytes, it=instructor_strings(lang)
    )


@router.get("/s/{submission_id}", response_class=HTMLResponse)
async def result_page(
    request: Request,
    lang: LanguageDep,
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    submission_id: str,
) -> HTMLResponse:
    told = runner.progress.snapshot(submission_id).stage  # before the row: the newer word
    row = await _row(repository, submission_id)
    if row is None:
        return _page(request, "not_found.html", lang, status_code=404)
    hold = await student_hold(request, settings, repository, row)
    stage = told if row.state == STATE_RUNNING and told in WORKER_STAGES else waiting_stage(row)
    created = row.created_at  # SQLite gives it back without its zone, which is UTC
    created = created if created.tzinfo else created.replace(tzinfo=UTC)

    def draw() -> HTMLResponse:  # the highlighting and the page's thousands of lines: off the loop
        return _page(
            request,
            "result.html",
            lang,
            submission_id=row.id,
            filename=row.filename,
            # a batch's file has its Moodle owner, a student's upload the name typed in
            student=owner_of(row.participant_name or row.student, row.participant_id, lang),
            state=row.state,
            stage=stage,
            created_at=created.isoformat(),
            created_display=created.strftime("%Y-%m-%d %H:%M UTC"),
            **body_context(row, lang, hold),
        )

    response = await off_loop(request, draw)
    people: LtiPeople = request.app.state.lti_people
    issuer = await anyio.to_thread.run_sync(people.issuer_of, row.id)
    origin = plain_origin(issuer or "")
    if origin is not None:  # launched from a course: its platform may show it in its frame
        response.headers["Content-Security-Policy"] = framed_by(request, origin)
    return response


def _graded_part(row: Submission, lang: str, hold: Hold | None) -> tuple[dict[str, Any], str]:
    """The graded part of the page as HTML, for the event stream (call it from a thread)."""
    context = body_context(row, lang, hold)
    html = templates.env.get_template("result_body.html").render(
        _context(lang, submission_id=row.id, **context)
    )
    return context, html


@router.get("/s/{submission_id}/events")
async def result_events(
    request: Request,
    lang: LanguageDep,
    settings: SettingsDep,
    repository: RepositoryDep,
    runner: RunnerDep,
    submission_id: str,
) -> EventSourceResponse:
    """`state` while grading (queued, compiling, running, scoring: each stage once, as it
    begins), `done` with the graded part of the page as HTML, then `images` once the
    pictures are stored (or are left to be drawn when the page asks for them)."""
    row = await _row(repository, submission_id)
    if row is None:
        raise not_found()
    t = strings(lang)
    hold = await student_hold(request, settings, repository, row)  # the page's own reader's

    async def stream() -> AsyncIterator[ServerSentEvent]:
        loop = asyncio.get_running_loop()
        deadline = loop.time() + settings.timeout_s + 60.0
        now = runner.progress.snapshot(submission_id)
        current: Submission | None = await _row(repository, submission_id)  # after the snapshot: none missed
        last = ""
        while current is not None and current.state != STATE_DONE:
            stage = now.stage or waiting_stage(current)
            if stage != last and stage != "done":
                last = stage
                yield event("state", {"state": last, "text": t.get(f"stage_{last}", last)})
            if loop.time() > deadline:
                yield event("lost", {"text": t["stage_lost"]})
                return
            now = await runner.progress.next(submission_id, now.version, deadline - loop.time())
            if now.graded or now.stage is None:  # graded, or queued again: the row says
                current = await _row(repository, submission_id)
        if current is None:
            return
        context, html = await off_loop(request, _graded_part, current, lang, hold)
        yield event("done", {"verdict": context["view"].verdict, "html": html,
                             "headline": context["view"].headline,
                             "images_ready": context["images_ready"]})  # fmt: skip
        ready = bool(context["images_ready"])
        if not ready and await runner.wait_pictures(submission_id, _IMAGES_WAIT_S):
            latest = await _row(repository, submission_id)
            ready = latest is not None and bool(latest.images_ready)
        yield event("images", {"ready": ready})

    return event_stream(request, stream())  # 429 past the caps (app.http.streams)


@lru_cache(maxsize=1)
def _highlight_css() -> bytes:
    rules = [
        line
        for line in highlight_css().splitlines()
        if line.startswith(".source .code ") and not line.startswith(".source .code {")
    ]
    return "\n".join(rules).encode()


def highlight_css_url() -> str:
    """The stylesheet's address, named by its content (cached a year, like /static's)."""
    return f"/assets/highlight.css?v={hashlib.sha256(_highlight_css()).hexdigest()[:12]}"


templates.env.globals["highlight_css_url"] = highlight_css_url


@router.get("/assets/highlight.css")
async def highlight_stylesheet() -> Response:
    cache = f"public, max-age={YEAR_S}, immutable"
    return Response(_highlight_css(), media_type="text/css", headers={"Cache-Control": cache})


@router.get("/favicon.ico")
async def favicon() -> Response:
    return Response(
        favicon_ico(), media_type="image/x-icon", headers={"Cache-Control": "public, max-age=604800"}
    )
