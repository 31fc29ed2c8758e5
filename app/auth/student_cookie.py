"""The student's cookie: which student's attempts this browser may read back.

It carries a student key and that student's claim (app.storage.attempts), signed with
HMAC under a key derived from the instructor token (so it cannot be made up), HttpOnly,
SameSite=Lax, a year long.  It proves only that this browser was the first to name the
student (or, later, an LTI launch that names them): names are declared, not proved.
"""

from __future__ import annotations

import hashlib

from itsdangerous import BadSignature, URLSafeSerializer
from starlette.requests import Request
from starlette.responses import Response

COOKIE = "grader_student"
MAX_AGE_S = 365 * 86400
_SALT = "grader.student-claim.v1"


def _serializer(instructor_token: str) -> URLSafeSerializer:
    key = hashlib.sha256(b"grader-student-key\0" + instructor_token.encode("utf-8")).digest()
    return URLSafeSerializer(key, salt=_SALT, signer_kwargs={"digest_method": hashlib.sha256})


def claimed(request: Request) -> tuple[str, str] | None:
    """(student key, claim) the request's cookie carries, when this installation signed it."""
    value = request.cookies.get(COOKIE)
    if not value or len(value) > 2048:
        return None
    try:
        data = _serializer(request.app.state.instructor_token).loads(value)
    except BadSignature:
        return None
    if not isinstance(data, dict):
        return None
    key, claim = data.get("k"), data.get("c")
    return (key, claim) if isinstance(key, str) and isinstance(claim, str) else None


def hand_out(response: Response, request: Request, key: str, claim: str) -> None:
    value = _serializer(request.app.state.instructor_token).dumps({"k": key, "c": claim})
    response.set_cookie(
        COOKIE,
        value,
        max_age=MAX_AGE_S,
        path="/",
        httponly=True,
        samesite="lax",
        secure=request.url.scheme == "https",
    )
