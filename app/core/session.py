"""The instructor's browser session: a signed, expiring, HttpOnly, SameSite=Strict cookie.

The cookie carries no secret, only a timestamped claim signed with HMAC (itsdangerous)
under a key derived from the instructor token: changing the token ends every session.
Scripts keep using the bearer token; the cookie only stands in for it in a browser.

Cross-site requests: the cookie is SameSite=Strict, so the browser does not send it
from another site, and every state change is a POST.  As a second fence a request that
comes with the cookie but says it was sent from another site (Sec-Fetch-Site, Origin) is
refused before it does anything.
"""

from __future__ import annotations

import hashlib
from urllib.parse import urlsplit

from itsdangerous import BadSignature, URLSafeTimedSerializer
from starlette.requests import Request
from starlette.responses import Response

COOKIE = "grader_instructor"
MAX_AGE_S = 8 * 3600  # one working day: a lab computer left logged in does not stay so
_SALT = "grader.instructor-session.v1"
_SAFE_METHODS = ("GET", "HEAD", "OPTIONS")


def _serializer(instructor_token: str) -> URLSafeTimedSerializer:
    # A key of its own, so the HMAC key is not the token that the API accepts.
    key = hashlib.sha256(b"grader-session-key\0" + instructor_token.encode("utf-8")).digest()
    return URLSafeTimedSerializer(key, salt=_SALT, signer_kwargs={"digest_method": hashlib.sha256})


def issue(instructor_token: str) -> str:
    """A new session value (the time of issue is inside, signed)."""
    return _serializer(instructor_token).dumps({"role": "instructor"})


def is_valid(value: str | None, instructor_token: str, max_age_s: int = MAX_AGE_S) -> bool:
    """True for a value this installation signed less than `max_age_s` ago."""
    if not value or len(value) > 512:
        return False
    try:
        claim = _serializer(instructor_token).loads(value, max_age=max_age_s)
    except BadSignature:  # SignatureExpired is a BadSignature too
        return False
    return isinstance(claim, dict) and claim.get("role") == "instructor"


def has_session(request: Request) -> bool:
    token: str = request.app.state.instructor_token
    return is_valid(request.cookies.get(COOKIE), token)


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
    hosts = {request.headers.get(h, "").lower() for h in ("host", "x-forwarded-host")} - {""}
    return origin == "null" or urlsplit(origin).netloc.lower() not in hosts


def set_cookie(response: Response, request: Request) -> None:
    token: str = request.app.state.instructor_token
    response.set_cookie(
        COOKIE,
        issue(token),
        max_age=MAX_AGE_S,
        path="/",
        httponly=True,
        samesite="strict",
        secure=request.url.scheme == "https",
    )


def clear_cookie(response: Response, request: Request) -> None:
    response.delete_cookie(
        COOKIE, path="/", httponly=True, samesite="strict", secure=request.url.scheme == "https"
    )
