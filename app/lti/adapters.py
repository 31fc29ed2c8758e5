"""What pylti1p3 needs from a web framework, for Starlette: the request's parameters and
cookies, the cookies it sets, its redirects, a cache for nonces and states, and the
registrations.  pylti1p3 is synchronous (it fetches key sets with `requests`): the
routes run it in a thread, so these read the database directly.

The request is read once, before pylti1p3 runs (Starlette's form is async), into a
`LaunchRequest`; the cookies pylti1p3 sets are kept in a `CookieJar` and written onto
whatever response the route returns.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import requests
from pylti1p3.cookie import CookieService
from pylti1p3.deployment import Deployment
from pylti1p3.launch_data_storage.base import LaunchDataStorage
from pylti1p3.message_launch import MessageLaunch
from pylti1p3.oidc_login import OIDCLogin
from pylti1p3.redirect import Redirect
from pylti1p3.registration import Registration
from pylti1p3.request import Request
from pylti1p3.session import SessionService
from pylti1p3.tool_config.abstract import ToolConfAbstract
from starlette.responses import HTMLResponse, RedirectResponse, Response

from app.lti.keys import ToolKeys
from app.storage.lti_registry import LaunchCache, PlatformRecord, PlatformRegistry

COOKIE_PATH = "/lti/"
TIMEOUT_S = 10.0  # every call to a platform: a platform that hangs must not hold a thread
_COOKIE_PREFIX = "lti1p3"


class TimedSession(requests.Session):
    """requests has no session-wide timeout, and pylti1p3 passes none: this one has."""

    def request(self, *args: Any, **kwargs: Any) -> requests.Response:
        kwargs.setdefault("timeout", TIMEOUT_S)
        return super().request(*args, **kwargs)


class LaunchRequest(Request):
    """A login or launch request as pylti1p3 reads it: parameters (query and form), cookies."""

    def __init__(self, params: Mapping[str, str], cookies: Mapping[str, str], secure: bool) -> None:
        self.params = dict(params)
        self.cookies = dict(cookies)
        self.secure = secure

    @property
    def session(self) -> dict[str, Any]:  # never used: DatabaseStorage replaces the session
        raise NotImplementedError("launch data lives in DatabaseStorage")

    def is_secure(self) -> bool:
        return self.secure

    def get_param(self, key: str) -> str:
        return self.params.get(key, "")


@dataclass
class CookieJar(CookieService):
    """pylti1p3's cookies (the OIDC state): read from the request, written on the response.

    The launch is a cross-site POST from the platform, so over https the cookie must be
    SameSite=None (and therefore Secure); over plain http (a test on loopback) browsers
    drop SameSite=None without Secure, so it is Lax there (docs/lti.md: use https)."""

    request: LaunchRequest
    to_set: list[tuple[str, str, int | None]] = field(default_factory=list)

    def _name(self, name: str) -> str:
        return f"{_COOKIE_PREFIX}-{name}"

    def get_cookie(self, name: str) -> str | None:
        return self.request.cookies.get(self._name(name))

    def set_cookie(self, name: str, value: str | int, exp: int | None = 3600) -> None:
        self.to_set.append((self._name(name), str(value), exp))

    def write(self, response: Response) -> Response:
        secure = self.request.is_secure()
        for name, value, max_age in self.to_set:
            response.set_cookie(
                name, value, max_age=max_age, path=COOKIE_PATH, httponly=True,
                secure=secure, samesite="none" if secure else "lax",
            )  # fmt: skip
        return response


class DatabaseStorage(LaunchDataStorage[Any]):
    """pylti1p3's launch data in the database (app.storage.lti_registry.LaunchCache).

    `check_value` is asked only whether a nonce was issued; it takes the nonce away as it
    answers, so an id_token can be used once: pylti1p3 alone would accept the same token
    and state again (it keeps the nonce, and remembers the state as valid for that token)."""

    def __init__(self, cache: LaunchCache) -> None:
        super().__init__()
        self.cache = cache

    def get_session_cookie_name(self) -> str | None:
        return None  # the state cookie already ties a launch to the browser that logged in

    def can_set_keys_expiration(self) -> bool:
        return True

    def get_value(self, key: str) -> Any:
        return self.cache.get(self._prepare_key(key))

    def set_value(self, key: str, value: Any, exp: int | None = None) -> None:
        self.cache.set(self._prepare_key(key), value, exp or 3600)

    def check_value(self, key: str) -> bool:
        return self.cache.take(self._prepare_key(key))


class Redirection(Redirect[Response]):
    def __init__(self, location: str, cookies: CookieJar) -> None:
        self.location = location
        self.cookies = cookies

    def do_redirect(self) -> Response:
        return self.cookies.write(RedirectResponse(self.location, status_code=302))

    def do_js_redirect(self) -> Response:  # not used: the plain redirect needs no script
        return self.do_redirect()

    def set_redirect_url(self, location: str) -> None:
        self.location = location

    def get_redirect_url(self) -> str:
        return self.location


class ToolConfig(ToolConfAbstract[LaunchRequest]):
    """Registrations from the database; several client ids per issuer (one per tool
    registered on a platform), so pylti1p3 always asks by issuer and client id."""

    def __init__(
        self, registry: PlatformRegistry, keys: ToolKeys, key_sets: Mapping[str, Any] | None = None
    ) -> None:
        self.registry = registry
        self.keys = keys
        self.key_sets = dict(key_sets or {})  # key set URL -> the set to check this launch with

    def check_iss_has_one_client(self, iss: str) -> bool:
        return False

    def check_iss_has_many_clients(self, iss: str) -> bool:
        return True

    def registration(self, record: PlatformRecord) -> Registration:
        registration = (
            Registration()
            .set_issuer(record.issuer)
            .set_client_id(record.client_id)
            .set_auth_login_url(record.auth_login_url)
            .set_auth_token_url(record.auth_token_url)
            .set_key_set_url(record.key_set_url)
            .set_tool_private_key(self.keys.private_pem)
            .set_tool_public_key(self.keys.public_pem)
        )
        if record.auth_audience:
            registration.set_auth_audience(record.auth_audience)
        if record.key_set_url in self.key_sets:
            registration.set_key_set(self.key_sets[record.key_set_url])
        return registration

    def find_registration_by_issuer(self, iss: str, *args: Any, **kwargs: Any) -> Registration:
        return self.find_registration_by_params(iss, "", *args, **kwargs)

    def find_registration_by_params(
        self, iss: str, client_id: str, *args: Any, **kwargs: Any
    ) -> Registration:
        record = self.registry.find(iss, client_id or None)
        return self.registration(record) if record is not None else None  # type: ignore[return-value]

    def find_deployment(self, iss: str, deployment_id: str) -> Deployment | None:
        return self.find_deployment_by_params(iss, deployment_id, "")

    def find_deployment_by_params(
        self, iss: str, deployment_id: str, client_id: str, *args: Any, **kwargs: Any
    ) -> Deployment | None:
        record = self.registry.find(iss, client_id or None)
        if record is None or deployment_id not in record.deployments:
            return None
        return Deployment().set_deployment_id(deployment_id)


class Login(OIDCLogin[LaunchRequest, ToolConfig, SessionService, CookieJar, Response]):
    def get_redirect(self, url: str) -> Redirect[Response]:
        return Redirection(url, self._cookie_service)

    def get_response(self, html: str) -> Response:
        return self._cookie_service.write(HTMLResponse(html))


class Launch(MessageLaunch[LaunchRequest, ToolConfig, SessionService, CookieJar]):
    def _get_request_param(self, key: str) -> str:
        return self._request.get_param(key)


def services(request: LaunchRequest, cache: LaunchCache) -> tuple[SessionService, CookieJar, DatabaseStorage]:
    """pylti1p3's session service on the database cache, and the cookie jar of `request`."""
    storage = DatabaseStorage(cache)
    storage.set_request(request)
    session = SessionService(request)
    session.set_data_storage(storage)
    return session, CookieJar(request), storage
