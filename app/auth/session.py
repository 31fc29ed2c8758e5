"""The instructor's browser session: a signed, expiring, HttpOnly, SameSite=Strict cookie.

The cookie carries no secret, only a timestamped claim naming a session, signed with
HMAC (itsdangerous) under a key derived from the instructor token: changing the token
ends every session.  The session itself is a row in the database (app.storage.sessions):
logging out deletes it, so the cookie, even copied, no longer opens anything.
Scripts keep using the bearer token; the cookie only stands in for it in a browser.

Cross-site requests: the cookie is SameSite=Strict, so the browser does not send it
from another site, and every state change is a POST.  As a second fence a request that
comes with the cookie but says it was sent from another site (Sec-Fetch-Site, Origin) is
refused before it does anything.  The Origin is compared with the Host, and with
X-Forwarded-Host only when the request came through a proxy of GRADER_TRUSTED_PROXIES
(`PROXIED`, set by app.http.server.TrustedProxies): from anyone else that header is
the sender's choice.
"""

from __future__ import annotations

import hashlib
from urllib.parse import urlsplit

from itsdangerous import BadSignature, URLSafeTimedSerializer
from starlette.requests import Request
from starlette.responses import Response

from app.storage.sessions import SessionBook

COOKIE = "grader_instructor"
MAX_AGE_S = 8 * 3600  # one working day: a lab computer left logged in does not stay so
_SALT = "grader.instructor-session.v1"
_SAFE_METHODS = ("GET", "HEAD", "OPTIONS")
PROXIED = "grader.proxied"  # ASGI scope key: the peer is one of the trusted proxies


def _serializer(instructor_token: str) -> URLSafeTimedSerializer:
    # A key of its own, so the HMAC key is not the token that the API accepts.
    key = hashlib.sha256(b"grader-session-key\0" + instructor_token.encode("utf-8")).digest()
    return URLSafeTimedSerializer(key, salt=_SALT, signer_kwargs={"digest_method": hashlib.sha256})


def issue(instructor_token: str, session_id: str) -> str:
    """A new cookie value for `session_id` (the time of issue is inside, signed)."""
    return _serializer(instructor_token).dumps({"role": "instructor", "sid": session_id})


def session_id(value: str | None, instructor_token: str, max_age_s: int = MAX_AGE_S) -> str | None:
    """The session a value this installation signed less than `max_age_s` ago names."""
    if not value or len(value) > 512:
        return None
    try:
        claim = _serializer(instructor_token).loads(value, max_age=max_age_s)
    except BadSignature:  # SignatureExpired is a BadSignature too
        return None
    if not isinstance(claim, dict) or claim.get("role") != "instructor":
        return None
    sid = claim.get("sid")
    return sid if isinstance(sid, str) and sid else None


def is_valid(value: str | None, instructor_token: str, max_age_s: int = MAX_AGE_S) -> bool:
    """The signature and age only (whether the session is still open is `has_session`'s)."""
    return session_id(value, instructor_token, max_age_s) is not None


def _book(request: Request) -> SessionBook:
    book: SessionBook = request.app.state.session_book
    return book


def has_session(request: Request) -> bool:
    """The cookie is signed and its session not ended.  Reads the database: call it from
    a thread (sync dependencies run in one)."""
    token: str = request.app.state.instructor_token
    sid = session_id(request.cookies.get(COOKIE), token)
    return sid is not None and _book(request).alive(sid)


def from_other_site(request: Request) -> bool:
    """True for an unsafe request that the browser says another site sent."""
    if request.method in _SAFE_METHODS:
        return False
    site = request.headers.get("sec-fetch-site")
    if site is not None and site not in ("same-origin", "none"):
        return True
    if site is not None:
        return False
    # Browsers without Fetch Metadata: the Origin must name this host (as the client or
    # a proxy in front of us saw it).
    origin = request.headers.get("origin")
    if origin is None:
        return False
    named = ("host", "x-forwarded-host") if request.scope.get(PROXIED) else ("host",)
    hosts = {request.headers.get(h, "").lower() for h in named} - {""}
    return origin == "null" or urlsplit(origin).netloc.lower() not in hosts


def set_cookie(response: Response, request: Request) -> None:
    """Open a session and hand its cookie out.  Reads the database: call it from a thread."""
    token: str = request.app.state.instructor_token
    response.set_cookie(
        COOKIE,
        issue(token, _book(request).open()),
        max_age=MAX_AGE_S,
        path="/",
        httponly=True,
        samesite="strict",
        secure=request.url.scheme == "https",
    )


def end_session(request: Request) -> None:
    """End the session the request's cookie names (nothing if it names none)."""
    token: str = request.app.state.instructor_token
    sid = session_id(request.cookies.get(COOKIE), token)
    if sid is not None:
        _book(request).end(sid)


def clear_cookie(response: Response, request: Request) -> None:
    response.delete_cookie(
        COOKIE, path="/", httponly=True, samesite="strict", secure=request.url.scheme == "https"
    )
