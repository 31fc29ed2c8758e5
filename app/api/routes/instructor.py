"""The instructor's pages: login, the batch list, one batch (progress, table, charts,
similar pairs with their diff).  Thin: the data comes from the batch API, which the
pages' script calls with the session cookie.

Every page needs the session (a browser is sent to the login form; anything else gets
401).  State changes are POSTs only; the cookie is SameSite=Strict (app.auth.session).
"""

from __future__ import annotations

from typing import Annotated, Any
from urllib.parse import quote

import anyio.to_thread
from fastapi import APIRouter, Depends, FastAPI, Form, Query, Request
from fastapi.responses import HTMLResponse, RedirectResponse, Response

from app.api.deps import LanguageDep, RepositoryDep, SettingsDep, client_address
from app.api.routes.batch_insights import TooLargeToCompare, find_batch, main_diagnosis, similar_in, summary
from app.auth.session import clear_cookie, end_session, from_other_site, has_session, set_cookie
from app.auth.throttle import LoginThrottle
from app.core.errors import APIError, not_found
from app.core.security import token_matches
from app.exports.public import graded_report
from app.http.bounded_work import off_loop
from app.storage.models import Submission
from app.views.diagnosis_names import diagnosis_name, status_name
from app.views.diff_view import DIFF_BOUND_S, MAX_DIFF_LINES, compared
from app.views.i18n import UI, strings
from app.views.instructor_text import instructor_strings, owner_of
from app.views.templating import page_templates
from grader import GradeReport, Text

router = APIRouter(prefix="/instructor", include_in_schema=False)
templates = page_templates()
HOME = "/instructor/batches"
SHOWN_PAIRS = 200  # the most similar; the API lists them all


class LoginRequired(Exception):
    """A page asked for without the session cookie."""


async def _login_required(request: Request, _exc: Exception) -> Response:
    if "text/html" in request.headers.get("accept", ""):
        target = request.url.path + (f"?{request.url.query}" if request.url.query else "")
        return RedirectResponse(f"/instructor/login?next={quote(target, safe='/')}", status_code=303)
    return APIError(
        401,
        "unauthorized",
        Text("Log in at /instructor/login first.", "先に /instructor/login でログインしてください。"),
    ).response()


def install(app: FastAPI) -> None:
    """The pages' router and what turns a missing session into the login page."""
    app.add_exception_handler(LoginRequired, _login_required)
    app.include_router(router)


def _session(request: Request) -> None:
    if not has_session(request):
        raise LoginRequired()


Session = Depends(_session)


def _safe_next(target: str | None) -> str:
    """Only a path of the instructor area (no other host: no open redirect)."""
    if target and target.startswith("/instructor/") and not target.startswith("//") and "\\" not in target:
        return target
    return HOME


def _page(request: Request, name: str, lang: str, status_code: int = 200, **context: Any) -> HTMLResponse:
    response = templates.TemplateResponse(
        request,
        name,
        {"lang": lang, "t": strings(lang), "ui": UI, "it": instructor_strings(lang), **context},
        status_code=status_code,
    )
    response.headers["Cache-Control"] = "no-store"
    if request.query_params.get("lang") in ("ja", "en"):  # as the students' pages keep it
        response.set_cookie("lang", lang, max_age=365 * 86400, samesite="lax")
    return response


instructor_page = _page  # the students' pages (app/api/routes/students.py) are drawn the same way


@router.get("", response_class=RedirectResponse)
async def instructor_home() -> RedirectResponse:
    return RedirectResponse(HOME, status_code=303)


@router.get("/login", response_class=HTMLResponse)
async def login_form(request: Request, lang: LanguageDep, next: str | None = None) -> Response:
    if await anyio.to_thread.run_sync(has_session, request):
        return RedirectResponse(_safe_next(next), status_code=303)
    return _page(request, "instructor/login.html", lang, next=_safe_next(next), wrong=False)


def _throttled_text(retry: float) -> Text:
    wait = max(1, round(retry))
    return Text(
        f"Too many wrong tokens from your address; try again in {wait} s.",
        f"このアドレスからのトークンの誤りが多すぎます。{wait} 秒後にもう一度試してください。",
    )


@router.post("/login", response_class=HTMLResponse)
async def login(
    request: Request,
    lang: LanguageDep,
    token: Annotated[str, Form(max_length=1024)],
    next: Annotated[str | None, Form(max_length=2048)] = None,
) -> Response:
    """The form's login: wrong tokens are throttled per address and in all (429 with
    Retry-After, app.auth.throttle), a right one opens a session kept in the database."""
    if from_other_site(request):  # not counted: another site must not throttle the instructor
        return _page(request, "instructor/login.html", lang, 403, next=_safe_next(next), wrong=True)
    throttle: LoginThrottle = request.app.state.login_throttle
    address = client_address(request)
    retry = throttle.wait(address)
    if retry > 0:
        page = _page(
            request, "instructor/login.html", lang, 429,
            next=_safe_next(next), wrong=_throttled_text(retry).in_language(lang),
        )  # fmt: skip
        page.headers["Retry-After"] = str(max(1, round(retry)))
        return page
    if not token_matches(token.strip(), request.app.state.instructor_token):
        throttle.failed(address)
        return _page(request, "instructor/login.html", lang, 401, next=_safe_next(next), wrong=True)
    throttle.succeeded(address)
    response = RedirectResponse(_safe_next(next), status_code=303)
    await anyio.to_thread.run_sync(set_cookie, response, request)
    return response


@router.post("/logout", response_class=RedirectResponse)
async def logout(request: Request) -> RedirectResponse:
    """Ends the session server-side (its cookie no longer opens anything, even copied).
    A POST; one another site sends is refused, so a cross-site form cannot log anyone out."""
    if from_other_site(request):
        raise APIError(
            403,
            "cross_site",
            Text(
                "Refused: this request was sent from another site.",
                "他のサイトから送られたリクエストなので拒否しました。",
            ),
        )
    await anyio.to_thread.run_sync(end_session, request)
    response = RedirectResponse("/instructor/login", status_code=303)
    clear_cookie(response, request)
    return response


@router.get("/batches", response_class=HTMLResponse, dependencies=[Session])
async def batches_page(request: Request, lang: LanguageDep, repository: RepositoryDep) -> HTMLResponse:
    rows = await anyio.to_thread.run_sync(repository.list_batches)
    return _page(request, "instructor/batches.html", lang, batches=[summary(request, b, c) for b, c in rows])


def _verdict_text(item: Submission, report: GradeReport | None, it: dict[str, str], lang: str) -> str:
    """The verdict as the instructor reads it: passed, not passed and why (a compile error,
    a timeout), or the queue's state while it grades; never an engine code."""
    if report is None:
        return it.get(item.state, it["pending"])
    if item.passed:
        return it["passed"]
    if report.status == "graded":
        return it["failed"]
    return f"{it['failed']} · {status_name(report.status, lang)}"


def table_rows(items: list[Submission], lang: str) -> list[dict[str, Any]]:
    """What the batch table shows of each item."""
    it = instructor_strings(lang)
    out = []
    for item in items:
        report = graded_report(item)
        diagnosis = None
        first = main_diagnosis(report) if report is not None else None
        if first is not None:
            line = f" (L{first.line})" if first.line else ""
            diagnosis = {
                "code": first.code,
                "name": diagnosis_name(first, lang),
                "text": f"{first.text.in_language(lang)}{line}",
            }
        out.append(
            {
                "id": item.id,
                "student": item.participant_name or item.student or item.participant_id or "",
                "participant_id": item.participant_id or "",
                "file": item.filename,
                "state": item.state,
                "status": report.status if report is not None else item.state,
                "verdict": _verdict_text(item, report, it, lang),
                "passed": None if report is None else bool(item.passed),
                "score": None if report is None else float(item.score or 0.0),
                "diagnosis": diagnosis,
            }
        )
    return out


@router.get("/batches/{batch_id}", response_class=HTMLResponse, dependencies=[Session])
async def batch_page(
    request: Request,
    lang: LanguageDep,
    repository: RepositoryDep,
    batch_id: str,
    minimum: Annotated[float, Query(alias="min", ge=0.0, le=1.0)] = 0.8,
) -> HTMLResponse:
    batch = await find_batch(repository, batch_id)
    counts = await anyio.to_thread.run_sync(repository.batch_counts, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)
    rows = await off_loop(request, table_rows, items, lang)  # every report parsed: off the loop
    batch_summary = summary(request, batch, counts)
    return _page(request, "instructor/batch.html", lang, batch=batch_summary, rows=rows, minimum=minimum)


@router.get("/batches/{batch_id}/similar", response_class=HTMLResponse, dependencies=[Session])
async def similar_fragment(
    request: Request,
    lang: LanguageDep,
    settings: SettingsDep,
    repository: RepositoryDep,
    batch_id: str,
    minimum: Annotated[float, Query(alias="min", ge=0.0, le=1.0)] = 0.8,
) -> HTMLResponse:
    """The similar pairs' table alone, fetched after the page: comparing a large class takes
    seconds (benchmarks/bench_instructor.py), and the page should not wait for it."""
    await find_batch(repository, batch_id)
    try:
        pairs = await anyio.to_thread.run_sync(similar_in, repository, settings.scene, batch_id, minimum)
    except TooLargeToCompare as exc:
        return _page(request, "instructor/_similar.html", lang, pairs=[], more=0, too_large=exc.text)
    shown = pairs[:SHOWN_PAIRS]
    return _page(request, "instructor/_similar.html", lang, pairs=shown, more=len(pairs) - len(shown))


@router.get("/batches/{batch_id}/rows", response_class=HTMLResponse, dependencies=[Session])
async def batch_rows(
    request: Request, lang: LanguageDep, repository: RepositoryDep, batch_id: str
) -> HTMLResponse:
    """The table's body alone: the page's script swaps it in while the batch is graded."""
    await find_batch(repository, batch_id)
    items = await anyio.to_thread.run_sync(repository.batch_items, batch_id)
    rows = await off_loop(request, table_rows, items, lang)
    return _page(request, "instructor/_rows.html", lang, rows=rows)


@router.get("/batches/{batch_id}/diff", response_class=HTMLResponse, dependencies=[Session])
async def pair_diff(
    request: Request,
    lang: LanguageDep,
    repository: RepositoryDep,
    batch_id: str,
    a: Annotated[str, Query(max_length=40)],
    b: Annotated[str, Query(max_length=40)],
) -> HTMLResponse:
    """The two files side by side, the lines that differ marked (app.views.diff_view:
    bounded, off the event loop, line by line or "too large" past its bounds)."""
    await find_batch(repository, batch_id)
    first = await anyio.to_thread.run_sync(repository.get_submission, a)
    second = await anyio.to_thread.run_sync(repository.get_submission, b)
    if first is None or second is None or first.batch_id != batch_id or second.batch_id != batch_id:
        raise not_found()
    table, fallback = await off_loop(
        request,
        compared,
        first.source.decode("utf-8", "replace").splitlines(),
        second.source.decode("utf-8", "replace").splitlines(),
        # the headers say whose files these are: both are usually ggsample10.vert
        owner_of(first.participant_name or first.student, first.participant_id, lang) or first.filename,
        owner_of(second.participant_name or second.student, second.participant_id, lang) or second.filename,
    )
    note = instructor_strings(lang)[f"diff_{fallback}"] if fallback else ""
    note = note.format(bound=f"{DIFF_BOUND_S:g}", lines=MAX_DIFF_LINES)
    return _page(request, "instructor/_diff.html", lang, table=table, note=note, fallback=fallback)
