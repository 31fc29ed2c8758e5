"""The two steps of an LTI 1.3 launch, with pylti1p3 doing the checking.

1. Login initiation (`/lti/login`, GET or POST from the platform): the platform names
   itself (iss, client_id) and the user (login_hint); the tool answers with a redirect
   to the platform's authorization URL carrying a new state (also set as a cookie) and
   nonce.
2. The launch (`/lti/launch`, the platform's form POST): an id_token signed by the
   platform.  Refused unless the state matches the cookie, the nonce is one the tool
   issued and unused, the platform and client id are registered, the signature verifies
   against the platform's key set, it has not expired, its deployment is registered, and
   the message is one the tool takes.  What it says becomes `LaunchFacts`.

Synchronous (pylti1p3 fetches key sets with `requests`): run it in a thread.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import jwt
from pylti1p3.exception import LtiException, OIDCException
from starlette.responses import Response

from app.lti.adapters import Launch, LaunchRequest, Login, TimedSession, ToolConfig, services
from app.lti.key_sets import PlatformKeySets, token_key_id
from app.lti.keys import ToolKeys
from app.lti.refusals import REASONS, Refusal, refusal_of
from app.storage.lti_people import LaunchFacts
from app.storage.lti_registry import LaunchCache, PlatformRegistry

CLAIM = "https://purl.imsglobal.org/spec/lti/claim/"
AGS_CLAIM = "https://purl.imsglobal.org/spec/lti-ags/claim/endpoint"
NRPS_CLAIM = "https://purl.imsglobal.org/spec/lti-nrps/claim/namesroleservice"
DL_CLAIM = "https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"
LAUNCH_DATA_S = 900  # a login's nonce, a launch's state and data: the launch comes within seconds


def _name(body: Mapping[str, Any]) -> str | None:
    name = body.get("name") or " ".join(str(body[k]) for k in ("given_name", "family_name") if body.get(k))
    return str(name)[:255] if name else None


def _facts(body: Mapping[str, Any], platform_id: int) -> LaunchFacts:
    context = body.get(f"{CLAIM}context") or {}
    link = body.get(f"{CLAIM}resource_link") or {}
    nrps = body.get(NRPS_CLAIM) or {}
    message_type = str(body.get(f"{CLAIM}message_type", ""))
    deployment = str(body.get(f"{CLAIM}deployment_id", ""))
    aud = body.get("aud")
    # A deep-linking request names no resource link: the placement is made by its answer.
    link_id = str(link.get("id") or f"deep-linking:{context.get('id', '')}")
    return LaunchFacts(
        platform_id=platform_id,
        issuer=str(body["iss"]),
        client_id=str(aud[0] if isinstance(aud, list) else aud),
        deployment_id=deployment,
        message_type=message_type,
        sub=str(body["sub"]),
        name=_name(body),
        roles=tuple(str(r) for r in body.get(f"{CLAIM}roles") or ()),
        context_id=str(context.get("id") or f"deployment:{deployment}"),
        context_title=(str(context.get("title")) or None) if context.get("title") else None,
        resource_link_id=link_id,
        resource_link_title=str(link["title"])[:255] if link.get("title") else None,
        ags=body.get(AGS_CLAIM),
        memberships_url=nrps.get("context_memberships_url"),
        deep_linking=body.get(DL_CLAIM),
        locale=(body.get(f"{CLAIM}launch_presentation") or {}).get("locale"),
    )


class LtiTool:
    """The tool's side of LTI: its keys, the registrations, pylti1p3's cache."""

    def __init__(self, registry: PlatformRegistry, cache: LaunchCache, keys: ToolKeys) -> None:
        self.registry = registry
        self.cache = cache
        self.keys = keys
        self.config = ToolConfig(registry, keys)
        self.key_sets = PlatformKeySets(cache)

    def login(self, request: LaunchRequest, launch_url: str) -> Response:
        """The answer to a login initiation: the redirect to the platform, state cookie set."""
        session, cookies, storage = services(request, self.cache)
        login = Login(request, self.config, session, cookies, storage)
        # A nonce lives minutes, not pylti1p3's day: anyone may start logins, and each
        # one leaves a row until it expires.
        login.set_launch_data_lifetime(LAUNCH_DATA_S)
        try:
            return login.redirect(launch_url)
        except (OIDCException, LtiException) as error:
            raise refusal_of(error) from error

    def launch(self, request: LaunchRequest) -> tuple[LaunchFacts, Launch]:
        """The validated launch, or a `Refusal` saying which check failed."""
        session, cookies, storage = services(request, self.cache)
        config = ToolConfig(self.registry, self.keys, self._key_set(request.get_param("id_token")))
        launch = Launch(request, config, session, cookies, storage, requests_session=TimedSession())
        launch.set_launch_data_lifetime(LAUNCH_DATA_S)
        try:
            body = launch.get_launch_data()
        except (LtiException, OIDCException, AssertionError) as error:
            raise self._refusal(error, launch) from error
        client_id = self._audience(body)
        record = self.registry.find(str(body["iss"]), client_id)
        if record is None:  # validated a moment ago: only a registration removed meanwhile
            raise REASONS["unknown_platform"]
        facts = _facts(body, record.id)
        if facts.message_type not in ("LtiResourceLinkRequest", "LtiDeepLinkingRequest"):
            raise REASONS["bad_message"]
        return facts, launch

    def _key_set(self, id_token: str) -> dict[str, dict[str, Any]]:
        """The key set of the platform the token names, with the key it was signed with
        if the platform has it (app.lti.key_sets).  The token is not trusted here: only
        its issuer and audience pick the registration, which pylti1p3 then checks."""
        try:
            claims = jwt.decode(id_token, options={"verify_signature": False})
        except jwt.PyJWTError:
            return {}  # pylti1p3 says what is wrong with it
        aud = claims.get("aud")
        record = self.registry.find(str(claims.get("iss", "")), str(aud[0] if isinstance(aud, list) else aud))
        if record is None:
            return {}
        key_set = self.key_sets.for_token(record.key_set_url, token_key_id(id_token))
        return {record.key_set_url: key_set} if key_set is not None else {}

    @staticmethod
    def _audience(body: Mapping[str, Any]) -> str:
        """The client id the token is for.  pylti1p3 takes the first audience; with
        several, OpenID Connect says the authorized party (azp) must be this client."""
        aud = body.get("aud")
        audiences = [str(a) for a in aud] if isinstance(aud, list) else [str(aud)]
        if len(audiences) > 1 and body.get("azp") != audiences[0]:
            raise REASONS["wrong_audience"]
        return audiences[0]

    def _refusal(self, error: Exception, launch: Launch) -> Refusal:
        refusal = refusal_of(error)
        if refusal.code == "unknown_platform":
            # A registered issuer with a token for another client id: the audience is wrong.
            body = getattr(launch, "_jwt", {}).get("body") or {}
            issuer = str(body.get("iss", ""))
            if issuer and any(r.issuer == issuer for r in self.registry.all()):
                return REASONS["wrong_audience"]
        return refusal
