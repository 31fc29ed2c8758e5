"""The platforms' key sets (JWKS), cached in the database and fetched again when a launch
is signed with a key the cached set does not have: a platform that rotated its key is
believed at once, not after the cache runs out (pylti1p3's own caching would refuse its
launches until then).  A fetch for an unknown key happens at most every
`REFETCH_S` per platform, so forged tokens naming made-up keys cannot make the tool
hammer the platform."""

from __future__ import annotations

import hashlib
from typing import Any

import jwt
import requests

from app.lti.adapters import TimedSession
from app.lti.refusals import REASONS
from app.storage.lti_registry import LaunchCache

LIFETIME_S = 3600.0
REFETCH_S = 30.0


def token_key_id(id_token: str) -> str | None:
    """The key id a token's header names (unverified: only to pick the key set)."""
    try:
        kid = jwt.get_unverified_header(id_token).get("kid")
    except jwt.PyJWTError:
        return None
    return str(kid) if kid else None


class PlatformKeySets:
    def __init__(self, cache: LaunchCache) -> None:
        self.cache = cache

    @staticmethod
    def _key(url: str) -> str:
        return "lti-keyset-" + hashlib.sha256(url.encode()).hexdigest()[:40]

    def for_token(self, url: str, kid: str | None) -> dict[str, Any] | None:
        """The key set to check a token naming `kid` with; None leaves it to pylti1p3."""
        cached = self.cache.get(self._key(url))
        if isinstance(cached, dict) and kid in {k.get("kid") for k in cached.get("keys", [])}:
            return cached
        if cached is not None and self.cache.get(self._key(url) + "-fresh"):
            return cached  # fetched again moments ago for a key it lacked: this one is not the platform's
        try:
            answer = TimedSession().get(url)
            answer.raise_for_status()
            fetched = answer.json()
        except (requests.RequestException, ValueError) as error:
            if cached is not None:
                return cached
            raise REASONS["platform_unreachable"] from error
        if not isinstance(fetched, dict) or not isinstance(fetched.get("keys"), list):
            raise REASONS["platform_unreachable"]
        self.cache.set(self._key(url), fetched, LIFETIME_S)
        if cached is not None:  # fetched again for a key it lacked: not again for a while
            self.cache.set(self._key(url) + "-fresh", True, REFETCH_S)
        return fetched
