"""LTI Dynamic Registration (Moodle 4.x: the administrator pastes the tool's registration
URL): the platform opens it with its OpenID configuration's address and a registration
token; the tool reads the configuration, registers itself at the platform's
registration endpoint (its login, launch and key-set URLs, the messages and scopes it
uses), and keeps the platform's answer (client id, deployment id) as a registration.

The URL carries a secret derived from the instructor token: a platform registered here
can launch instructors into the instructor area, so only the administrator who was
given the URL may register one (changing the token changes the URL).
"""

from __future__ import annotations

import hashlib
import hmac
from typing import Any
from urllib.parse import urlsplit

import requests

from app.lti.adapters import TimedSession
from app.lti.launch import LtiTool
from app.lti.refusals import Refusal
from app.storage.lti_registry import NewPlatform, PlatformRecord
from grader import Text

TOOL_CONFIGURATION = "https://purl.imsglobal.org/spec/lti-tool-configuration"
PLATFORM_CONFIGURATION = "https://purl.imsglobal.org/spec/lti-platform-configuration"
SCOPES = (
    "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem",
    "https://purl.imsglobal.org/spec/lti-ags/scope/lineitem.readonly",
    "https://purl.imsglobal.org/spec/lti-ags/scope/result.readonly",
    "https://purl.imsglobal.org/spec/lti-ags/scope/score",
    "https://purl.imsglobal.org/spec/lti-nrps/scope/contextmembership.readonly",
)


def registration_secret(instructor_token: str) -> str:
    return hmac.new(
        instructor_token.encode(), b"grader-lti-dynamic-registration", hashlib.sha256
    ).hexdigest()[:32]


def secret_matches(given: str, instructor_token: str) -> bool:
    return hmac.compare_digest(given.encode(), registration_secret(instructor_token).encode())


def _failed(said: Text) -> Refusal:
    return Refusal(
        "registration_failed",
        said,
        Text(
            "Check the tool URL pasted into the platform, or register the tool by hand (docs/lti.md).",
            "プラットフォームに貼り付けたツール URL を確認するか、手動で登録してください（docs/lti.md）。",
        ),
    )


def tool_configuration(base_url: str) -> dict[str, Any]:
    """What the tool asks the platform to register (LTI Dynamic Registration, section 3.3)."""
    base = base_url.rstrip("/")
    launch = f"{base}/lti/launch"
    return {
        "application_type": "web",
        "response_types": ["id_token"],
        "grant_types": ["implicit", "client_credentials"],
        "initiate_login_uri": f"{base}/lti/login",
        "redirect_uris": [launch],
        "client_name": "SH irradiance grader (ggsample10)",
        "jwks_uri": f"{base}/lti/jwks",
        "token_endpoint_auth_method": "private_key_jwt",
        "scope": " ".join(SCOPES),
        TOOL_CONFIGURATION: {
            "domain": urlsplit(base).netloc,
            "target_link_uri": launch,
            "claims": ["iss", "sub", "name", "given_name", "family_name"],
            "messages": [
                {"type": "LtiDeepLinkingRequest", "target_link_uri": launch, "label": "SH irradiance grader"}
            ],
            "description": "Grades GLSL vertex shaders of the SH-irradiance homework.",
        },
    }


def _platform_configuration(url: str, session: requests.Session) -> dict[str, Any]:
    try:
        answer = session.get(url)
        answer.raise_for_status()
        config = answer.json()
    except (requests.RequestException, ValueError) as error:
        raise _failed(
            Text(
                f"The platform's configuration could not be read ({error}).",
                f"プラットフォームの設定を読めませんでした（{error}）。",
            )
        ) from error
    needed = ("issuer", "authorization_endpoint", "token_endpoint", "jwks_uri", "registration_endpoint")
    if not isinstance(config, dict) or any(not isinstance(config.get(k), str) for k in needed):
        raise _failed(
            Text(
                "The platform's configuration lacks " + ", ".join(needed) + ".",
                "プラットフォームの設定に " + ", ".join(needed) + " がありません。",
            )
        )
    # The configuration must come from the issuer it names (Dynamic Registration, 3.5.1).
    if not url.startswith(config["issuer"].rstrip("/") + "/"):
        raise _failed(
            Text(
                "The platform's configuration names an issuer it does not come from.",
                "プラットフォームの設定が、その取得元ではない issuer を名乗っています。",
            )
        )
    return config


def register(
    tool: LtiTool, base_url: str, openid_configuration: str, registration_token: str | None
) -> PlatformRecord:
    """Register the tool at the platform and keep the platform's registration."""
    session = TimedSession()
    config = _platform_configuration(openid_configuration, session)
    headers = {"Authorization": f"Bearer {registration_token}"} if registration_token else {}
    try:
        answer = session.post(
            config["registration_endpoint"],
            json=tool_configuration(base_url),
            headers=headers,
        )
        answer.raise_for_status()
        registered = answer.json()
        client_id = str(registered["client_id"])
        deployment = (registered.get(TOOL_CONFIGURATION) or {}).get("deployment_id")
    except (requests.RequestException, ValueError, KeyError, TypeError) as error:
        raise _failed(
            Text(
                f"The platform did not take the registration ({error}).",
                f"プラットフォームが登録を受け付けませんでした（{error}）。",
            )
        ) from error
    return tool.registry.register(
        NewPlatform(
            issuer=config["issuer"],
            client_id=client_id,
            auth_login_url=config["authorization_endpoint"],
            auth_token_url=config["token_endpoint"],
            key_set_url=config["jwks_uri"],
            deployments=(str(deployment),) if deployment else (),
            auth_audience=config.get("authorization_server") or None,
        )
    )
