"""LTI platform storage (1EdTech "LTI Client Side postMessages", its `lti.put_data` and
`lti.get_data`): the state check of a launch inside the platform's frame when the
browser blocks the tool's third-party cookie (Safari, or any browser set so).

pylti1p3 has no part of it; this module is the tool's side, beside pylti1p3's cookie:

1. A login initiation that names `lti_storage_target` (the platform's frame that keeps
   the data) gets, besides the state cookie, a page (static/lti-storage.js) that puts a
   one-time secret under the state's key into the platform's storage, posting only to the
   platform's OIDC authorization origin, then goes on to the platform as the redirect
   would.  The secret is kept here, by the state, for the launch's few minutes.
2. The launch comes back without the cookie: instead of refusing it (bad_state), the tool
   answers a page that asks the platform's storage for that key (answers from any other
   window or origin are ignored) and posts the launch again to itself with what it got.
3. That second post is taken only from the tool's own page (its Origin, or
   Sec-Fetch-Site, says so: a form posted from another site is refused), only with the
   secret kept for that state, and only once; then the launch is checked by pylti1p3 as
   if the cookie had come (the nonce, signature, audience and expiry checks unchanged).

The storage answers to the tool's page only when that page sits in the platform's frame
that the login named, so a launch posted to the tool from anywhere else finds no secret
there and is refused as before.
"""

from __future__ import annotations

import hmac
import re
import secrets
from dataclasses import dataclass
from typing import Any
from urllib.parse import parse_qs, urlsplit

from app.storage.lti_registry import LaunchCache

TARGET = "lti_storage_target"
VALUE = "lti_storage_value"  # the secret the tool's page got back from the platform's storage
FAILED = "lti_storage_failed"  # the tool's page got nothing back: refuse as without storage
KEY_PREFIX = "shgrader-state-"  # the key in the platform's storage (with the state)
_TARGET = re.compile(r"[A-Za-z0-9_.-]{1,64}")
_CACHE = "lti-storage-"


@dataclass(frozen=True)
class StoredState:
    """What the login's page puts into the platform's storage, and where."""

    key: str
    secret: str
    target: str
    origin: str  # the platform's OIDC authorization origin: the only one posted to


def storage_target(params: dict[str, str]) -> str | None:
    """The frame the platform names for its storage, if it is a plain frame name."""
    target = params.get(TARGET, "")
    return target if _TARGET.fullmatch(target) else None


def state_in(location: str) -> str | None:
    """The state pylti1p3 put into its redirect to the platform's authorization URL."""
    values = parse_qs(urlsplit(location).query).get("state")
    return values[0] if values else None


def remember(cache: LaunchCache, state: str, target: str, origin: str, lifetime_s: float) -> StoredState:
    stored = StoredState(KEY_PREFIX + state, secrets.token_urlsafe(32), target, origin)
    cache.set(_CACHE + state, {"secret": stored.secret, "target": target, "origin": origin}, lifetime_s)
    return stored


def waiting(cache: LaunchCache, state: str) -> StoredState | None:
    """The storage step of a login this state came from (None: none was made)."""
    found: Any = cache.get(_CACHE + state[:200]) if state else None
    if not isinstance(found, dict):
        return None
    return StoredState(KEY_PREFIX + state, "", str(found["target"]), str(found["origin"]))


def take(cache: LaunchCache, state: str, secret: str) -> bool:
    """Whether `secret` is the one put into the storage for `state`; it works once."""
    found: Any = cache.get(_CACHE + state[:200]) if state else None
    if not isinstance(found, dict) or not secret:
        return False
    if not hmac.compare_digest(str(found["secret"]).encode(), secret.encode()):
        return False
    return cache.take(_CACHE + state[:200])


def from_own_page(headers: dict[str, str], own_origin: str) -> bool:
    """Posted by a page of this site: Sec-Fetch-Site where the browser sends it, else the
    Origin every browser sends with a form post."""
    site, origin = headers.get("sec-fetch-site"), headers.get("origin")
    if site is None and origin is None:
        return False
    return site in (None, "same-origin") and origin in (None, own_origin)
