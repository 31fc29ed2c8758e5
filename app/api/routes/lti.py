"""LTI 1.3 (docs/lti.md): login initiation, the launch, the tool's key set, the student's
launched upload page, and the platforms' registrations (instructor API).

A student's launch lands on the upload page of that activity, which carries a ticket
naming them (no cookie is needed inside the platform's frame); an instructor's (LTI role
Instructor, ContentDeveloper or Administrator) opens an instructor session and lands on
the activity's workspace.  A refused launch is a page saying why, in the reader's
language, with a 4xx status.
"""

from __future__ import annotations

import hashlib
import logging
import secrets
from typing import Annotated, Any

import anyio.to_thread
from fastapi import APIRouter, Query, Request
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse, Response
from pydantic import BaseModel, Field

from app.api.deps import Instructor, LanguageDep, SettingsDep
from app.auth.session import set_cookie
from app.http.headers import framed_by
from app.lti import platform_storage
from app.lti.adapters import LaunchRequest
from app.lti.deep_linking import Placement, placement, plain_origin
from app.lti.launch import LAUNCH_DATA_S, LtiTool
from app.lti.refusals import REASONS, Refusal
from app.lti.registration import register as register_dynamically
from app.lti.registration import registration_secret, secret_matches
from app.storage.lti_people import LaunchFacts, LtiPeople
from app.storage.lti_registry import NewPlatform
from app.views.i18n import LANGUAGES, UI, strings
from app.views.instructor_text import instructor_strings
from app.views.lti_text import lti_strings
from app.views.templating import page_templates

log = logging.getLogger("app.lti")
router = APIRouter(include_in_schema=False)
api = APIRouter(prefix="/api/lti", tags=["lti"], dependencies=[Instructor])
templates = page_templates()
ENTRY_S = 300.0  # how long a framed instructor's link to a window of their own works


def _tool(request: Request) -> LtiTool:
    tool: LtiTool = request.app.state.lti
    return tool


def _people(request: Request) -> LtiPeople:
    people: LtiPeople = request.app.state.lti_people
    return people


def page(request: Request, name: str, lang: str, status_code: int = 200, **context: Any) -> HTMLResponse:
    response = templates.TemplateResponse(
        request,
        name,
        {"lang": lang, "t": strings(lang), "ui": UI, "l": lti_strings(lang), "it": instructor_strings(lang),
         **context},
        status_code=status_code,
    )  # fmt: skip
    response.headers["Cache-Control"] = "no-store"
    return response


def refused(request: Request, lang: str, refusal: Refusal) -> HTMLResponse:
    """The refusal's page.  The launch may have come inside a platform's frame, where the
    browser would show nothing of a page that refuses every frame: the registered
    platforms may frame this one (it carries nothing of anyone's)."""
    log.info("LTI refused %s %s: %s", request.method, request.url.path, refusal.code)
    response = page(
        request, "lti/refused.html", lang, refusal.status,
        code=refusal.code, reason=refusal.text.in_language(lang), advice=refusal.advice.in_language(lang),
    )  # fmt: skip
    if refusal.retry_after_s is not None:
        response.headers["Retry-After"] = str(refusal.retry_after_s)
    origins = sorted({o for r in _tool(request).registry.all() if (o := plain_origin(r.issuer))})
    if origins:
        response.headers["Content-Security-Policy"] = framed_by(request, " ".join(origins))
    return response


async def _launch_request(request: Request) -> LaunchRequest:
    """The parameters of a login (GET or POST) or launch (POST), read once for pylti1p3."""
    params = {k: v for k, v in request.query_params.items()}
    if request.method == "POST":
        form = await request.form()
        params.update({k: v for k, v in form.items() if isinstance(v, str)})
    return LaunchRequest(params, request.cookies, secure=request.url.scheme == "https")


@router.api_route("/lti/login", methods=["GET", "POST"], name="lti_login")
async def lti_login(request: Request, lang: LanguageDep) -> Response:
    """OIDC login initiation: off to the platform's authorization URL, a state cookie set."""
    launch_request = await _launch_request(request)
    launch_url = str(request.url_for("lti_launch"))
    try:
        answer: Response = await anyio.to_thread.run_sync(_tool(request).login, launch_request, launch_url)
    except Refusal as refusal:
        return refused(request, lang, refusal)
    target = platform_storage.storage_target(launch_request.params)
    if target is None or "location" not in answer.headers:
        return answer
    return await anyio.to_thread.run_sync(_storage_login, request, lang, launch_request, answer, target)


def _platform_origins(issuer: str, auth_login_url: str) -> tuple[str | None, str]:
    """The platform's OIDC authorization origin (where its storage answers), and the
    origins that may frame the tool's page (its issuer's and that one)."""
    auth = plain_origin(auth_login_url)
    framing = " ".join(sorted({o for o in (auth, plain_origin(issuer)) if o}))
    return auth, framing


def _storage_login(
    request: Request, lang: str, launch_request: LaunchRequest, answer: Response, target: str
) -> Response:
    """A login that names the platform's storage: the page that puts the state's secret
    there, then goes on to the platform (the state cookie set as well, for a browser
    that keeps it)."""
    location = answer.headers["location"]
    state = platform_storage.state_in(location)
    params = launch_request.params
    record = _tool(request).registry.find(params.get("iss", ""), params.get("client_id") or None)
    if state is None or record is None:
        return answer
    origin, framing = _platform_origins(record.issuer, record.auth_login_url)
    if origin is None:
        return answer
    stored = platform_storage.remember(_tool(request).cache, state, target, origin, LAUNCH_DATA_S)
    response = page(request, "lti/storage.html", lang, step="put", stored=stored, next=location)
    response.raw_headers.extend((k, v) for k, v in answer.raw_headers if k == b"set-cookie")
    response.headers["Content-Security-Policy"] = framed_by(request, framing)
    return response


def _through_storage(request: Request, lang: str, launch_request: LaunchRequest) -> LaunchRequest | Response:
    """The launch as pylti1p3 is to check it, or the platform storage's page first: a
    framed launch whose state cookie the browser blocked (app.lti.platform_storage)."""
    params, state = launch_request.params, launch_request.get_param("state")
    cookie = f"lti1p3-{state}"
    if not state or launch_request.cookies.get(cookie) == state or platform_storage.FAILED in params:
        return launch_request
    cache = _tool(request).cache
    if platform_storage.VALUE in params:
        own = f"{request.url.scheme}://{request.url.netloc}"
        if not platform_storage.from_own_page(dict(request.headers), own) or not platform_storage.take(
            cache, state, params[platform_storage.VALUE]
        ):
            raise REASONS["bad_state"]
        return LaunchRequest(params, {**launch_request.cookies, cookie: state}, launch_request.secure)
    stored = platform_storage.waiting(cache, state)
    if stored is None:
        return launch_request
    response = page(request, "lti/storage.html", lang, step="get", stored=stored,
                    id_token=params.get("id_token", ""), state=state)  # fmt: skip
    framing = " ".join(sorted({o for r in _tool(request).registry.all() if (o := plain_origin(r.issuer))}))
    response.headers["Content-Security-Policy"] = framed_by(request, f"{framing} {stored.origin}".strip())
    return response


@router.post("/lti/launch", name="lti_launch")
async def lti_launch(request: Request, lang: LanguageDep, settings: SettingsDep) -> Response:
    """The platform's signed launch: checked, remembered, then the student's upload page or
    the instructor's workspace."""
    launch_request = await _launch_request(request)
    try:
        checking = await anyio.to_thread.run_sync(_through_storage, request, lang, launch_request)
        if isinstance(checking, Response):
            return checking
        facts, checked = await anyio.to_thread.run_sync(_tool(request).launch, checking)
    except Refusal as refusal:
        return refused(request, lang, refusal)
    people = _people(request)
    await anyio.to_thread.run_sync(people.remember, facts)
    lang = _launch_language(request, facts, lang)
    if facts.message_type == "LtiDeepLinkingRequest":
        if not facts.is_staff:
            return refused(request, lang, REASONS["not_staff"])
        placed = await anyio.to_thread.run_sync(placement, checked, str(request.url_for("lti_launch")))
        return _placement_page(request, lang, placed)
    if facts.is_staff:
        return await _instructor_lands(request, lang, facts)
    ticket = await anyio.to_thread.run_sync(people.open_ticket, facts, settings.lti_ticket_hours * 3600)
    return RedirectResponse(f"/lti/a/{ticket}?lang={lang}", status_code=303)


def _launch_language(request: Request, facts: LaunchFacts, lang: str) -> str:
    """The platform's language for this user (Moodle's own setting), unless the reader
    chose one here (`?lang=` or the cookie)."""
    chosen = request.query_params.get("lang") or request.cookies.get("lang")
    said = (facts.locale or "").split("-")[0].split("_")[0].lower()
    return lang if chosen in LANGUAGES or said not in LANGUAGES else said


def _placement_page(request: Request, lang: str, placed: Placement) -> Response:
    """The chooser's answer: one button posting the signed content item back.  Its form
    goes to the platform and the page opens in the platform's dialog, so this page's
    policy names the platform where every other page says 'self' and 'none'."""
    response = page(request, "lti/deep_link.html", lang, placed=placed)
    origin = placed.return_origin
    response.headers["Content-Security-Policy"] = (
        "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data:; object-src 'none'; "
        f"base-uri 'none'; form-action {origin}; frame-ancestors {origin}"
    )
    return response


async def _instructor_lands(request: Request, lang: str, facts: LaunchFacts) -> Response:
    """An instructor session, then the workspace.  Through a page of this site rather
    than a redirect: the session cookie is SameSite=Strict, and a browser does not send
    it on a redirect that the platform's cross-site POST started.

    Inside the platform's frame (Moodle's "Embed"; the browser says so in
    Sec-Fetch-Dest) no session cookie can be set or sent, so the page offers the
    workspace in a window of its own, through a one-time link that opens the session
    there."""
    target = f"/instructor/lti/{facts.link_key}?lang={lang}"
    if request.headers.get("sec-fetch-dest") != "iframe":
        response = page(request, "lti/opening.html", lang, target=target, framed=False)
        await anyio.to_thread.run_sync(set_cookie, response, request)
        return response
    one_time = secrets.token_urlsafe(32)
    await anyio.to_thread.run_sync(_tool(request).cache.set, _entry_key(one_time), target, ENTRY_S)
    response = page(request, "lti/opening.html", lang, target=f"/lti/enter/{one_time}", framed=True)
    origin = plain_origin(facts.issuer)
    if origin is not None:
        response.headers["Content-Security-Policy"] = framed_by(request, origin)
    return response


def _entry_key(one_time: str) -> str:
    return "lti-enter-" + hashlib.sha256(one_time.encode()).hexdigest()


@router.get("/lti/enter/{one_time}")
async def enter_workspace(request: Request, lang: LanguageDep, one_time: str) -> Response:
    """The framed instructor's way out to a window of their own: the link works once,
    within ENTRY_S of the launch, and opens the instructor session there."""
    cache = _tool(request).cache
    target = await anyio.to_thread.run_sync(cache.get, _entry_key(one_time[:128]))
    if not isinstance(target, str) or not await anyio.to_thread.run_sync(
        cache.take, _entry_key(one_time[:128])
    ):
        return refused(request, lang, REASONS["ticket_expired"])
    response = page(request, "lti/opening.html", lang, target=target, framed=False)
    await anyio.to_thread.run_sync(set_cookie, response, request)
    return response


@router.get("/lti/a/{ticket}", response_class=HTMLResponse)
async def launched_upload_page(
    request: Request, lang: LanguageDep, settings: SettingsDep, ticket: str
) -> Response:
    """The upload page of the activity a student launched, with their name."""
    holder = await anyio.to_thread.run_sync(_people(request).holder, ticket)
    if holder is None:
        return refused(request, lang, REASONS["ticket_expired"])
    lti = {
        "ticket": ticket,
        "name": holder.name or holder.student_key.rsplit("|", 1)[-1],
        "activity": holder.activity.title,
        "text": lti_strings(lang),
    }
    response = page(request, "index.html", lang, max_file_bytes=settings.max_file_bytes, lti=lti)
    issuer = await anyio.to_thread.run_sync(_people(request).issuer_of_activity, holder.activity)
    origin = plain_origin(issuer or "")
    if origin is not None:  # the platform may show it inside the course (Moodle's "Embed")
        response.headers["Content-Security-Policy"] = framed_by(request, origin)
    return response


@router.get("/lti/jwks", name="lti_jwks")
async def lti_jwks(request: Request) -> JSONResponse:
    """The tool's public key set (JWKS): what platforms check the tool's signatures with."""
    return JSONResponse(_tool(request).keys.jwks(), headers={"Cache-Control": "public, max-age=300"})


@router.get("/lti/register/{secret}")
async def dynamic_registration(
    request: Request,
    lang: LanguageDep,
    secret: str,
    openid_configuration: Annotated[str, Query(pattern=r"^https?://", max_length=2048)],
    registration_token: Annotated[str | None, Query(max_length=4096)] = None,
) -> Response:
    """LTI Dynamic Registration: the platform opens this with its configuration's address."""
    if not secret_matches(secret, request.app.state.instructor_token):
        return refused(request, lang, REASONS["registration_denied"])
    base = str(request.base_url)
    try:
        record = await anyio.to_thread.run_sync(
            register_dynamically, _tool(request), base, openid_configuration, registration_token
        )
    except Refusal as refusal:
        return refused(request, lang, refusal)
    response = page(request, "lti/registered.html", lang, record=record)
    origin = plain_origin(record.issuer)
    if origin is not None:  # the page opens in the platform's registration dialog
        response.headers["Content-Security-Policy"] = (
            "default-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; "
            f"frame-ancestors {origin}"
        )
    return response


@api.get("/registration-url", summary="The URL a platform's administrator pastes to register the tool")
async def registration_url(request: Request) -> dict[str, str]:
    """Moodle 4.x: Site administration > Plugins > External tool > Manage tools > Tool URL
    (docs/lti.md).  It carries a secret derived from the instructor token."""
    secret = registration_secret(request.app.state.instructor_token)
    return {"url": f"{str(request.base_url).rstrip('/')}/lti/register/{secret}"}


class PlatformIn(BaseModel):
    """A platform's registration, with the values its tool settings page shows."""

    issuer: Annotated[str, Field(min_length=1, max_length=255, description="Platform ID (iss)")]
    client_id: Annotated[str, Field(min_length=1, max_length=255)]
    auth_login_url: Annotated[str, Field(pattern=r"^https?://", max_length=1024)]
    auth_token_url: Annotated[str, Field(pattern=r"^https?://", max_length=1024)]
    key_set_url: Annotated[str, Field(pattern=r"^https?://", max_length=1024)]
    deployment_ids: Annotated[
        list[Annotated[str, Field(min_length=1, max_length=255)]], Field(max_length=100)
    ]
    auth_audience: Annotated[str | None, Field(max_length=1024)] = None


class PlatformOut(PlatformIn):
    id: int


@api.post("/platforms", response_model=PlatformOut, status_code=201, summary="Register an LTI platform")
async def register_platform(request: Request, body: PlatformIn) -> PlatformOut:
    """Add a platform (or update one of the same issuer and client id; deployments add up)."""
    new = NewPlatform(
        body.issuer, body.client_id, body.auth_login_url, body.auth_token_url, body.key_set_url,
        tuple(body.deployment_ids), body.auth_audience,
    )  # fmt: skip
    record = await anyio.to_thread.run_sync(_tool(request).registry.register, new)
    return PlatformOut(id=record.id, deployment_ids=list(record.deployments),
                       **body.model_dump(exclude={"deployment_ids"}))  # fmt: skip


@api.get("/platforms", response_model=list[PlatformOut], summary="The registered LTI platforms")
async def list_platforms(request: Request) -> list[PlatformOut]:
    """Every platform registered, with its deployments (docs/lti.md)."""
    records = await anyio.to_thread.run_sync(_tool(request).registry.all)
    return [
        PlatformOut(id=r.id, issuer=r.issuer, client_id=r.client_id, auth_login_url=r.auth_login_url,
                    auth_token_url=r.auth_token_url, key_set_url=r.key_set_url,
                    deployment_ids=list(r.deployments), auth_audience=r.auth_audience)
        for r in records
    ]  # fmt: skip
