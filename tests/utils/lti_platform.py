"""An LTI 1.3 platform on loopback for the tests, built on `lti1p3platform` (PyPI; nobody
here wrote it): its OIDC login initiation, its signed launch (id_token with the LTI,
AGS and NRPS claims), its access-token endpoint (which checks the tool's signed client
assertion against the tool's published JWKS), and its Assignment and Grade and Names
and Role services (bearer token checked, scopes checked).

What is written here is only what lti1p3platform leaves to a framework: the routes of a
FastAPI app, in-memory storage for line items, scores and members, and the launch form
(its own template imports `pkg_resources`).  lti1p3platform has no Dynamic Registration:
the two endpoints of it here (the OpenID configuration and the registration endpoint)
are this file's own, the smallest a platform needs, stated as such where a test uses them.
It runs in a real uvicorn in a thread; it can be stopped and started again on the same
port with its state kept (the platform going away and coming back).

`LaunchKnobs` changes the next launch the way an attacker or a broken platform would
(another audience, an expired token, another deployment); the browser side (tampering
with a token, replaying it, another state) is the tests' own.
"""

from __future__ import annotations

import html
import itertools
import re
import threading
import time
from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

import httpx
import uvicorn
from cryptography.hazmat.primitives import serialization
from cryptography.hazmat.primitives.asymmetric import rsa
from fastapi import FastAPI, Request
from fastapi.responses import HTMLResponse, JSONResponse, RedirectResponse, Response
from lti1p3platform.exceptions import (
    LtiException,
    LtiServiceException,
    MissingRequiredClaim,
    UnsupportedGrantType,
)
from lti1p3platform.ltiplatform import LTI1P3PlatformConfAbstract
from lti1p3platform.membership import Context
from lti1p3platform.message_launch import LTIAdvantageMessageLaunchAbstract
from lti1p3platform.oidc_login import OIDCLoginAbstract
from lti1p3platform.registration import Registration
from lti1p3platform.request import Request as PlatformRequest
from lti1p3platform.request import TRequest
from lti1p3platform.score import UpdateScoreStatus
from lti1p3platform.service_connector import AssignmentsGradesService, NamesRoleProvisioningService, TPage

from tests.utils.web import free_port

LEARNER = "http://purl.imsglobal.org/vocab/lis/v2/membership#Learner"
INSTRUCTOR = "http://purl.imsglobal.org/vocab/lis/v2/membership#Instructor"
CONTEXT = "course-cg2026"


def key_pair() -> tuple[str, str]:
    key = rsa.generate_private_key(public_exponent=65537, key_size=2048)
    private = key.private_bytes(
        serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption()
    ).decode()
    public = (
        key.public_key()
        .public_bytes(serialization.Encoding.PEM, serialization.PublicFormat.SubjectPublicKeyInfo)
        .decode()
    )
    return private, public


@dataclass
class LaunchKnobs:
    """What the next launch does differently (then it is forgotten)."""

    claims: dict[str, Any] = field(default_factory=dict)  # extra claims, replacing the usual ones
    expires_in_s: int = 300
    deep_linking: bool = False  # an LtiDeepLinkingRequest (the activity chooser) instead


@dataclass
class Person:
    sub: str
    name: str
    roles: list[str]
    locale: str | None = None  # the platform's language for them (Moodle's user setting)


@dataclass
class PlatformState:
    tool_url: str
    port: int = field(default_factory=free_port)
    client_id: str = "grader-client-1"
    deployment_id: str = "deployment-1"
    keys: tuple[str, str] = field(default_factory=key_pair)
    people: dict[str, Person] = field(default_factory=dict)
    line_items: dict[str, dict[str, Any]] = field(default_factory=dict)  # id (URL) -> line item
    scores: dict[str, list[dict[str, Any]]] = field(default_factory=dict)  # line item id -> posted
    knobs: LaunchKnobs = field(default_factory=LaunchKnobs)
    tokens_issued: int = 0
    placed: list[dict[str, Any]] = field(default_factory=list)  # content items deep linking returned
    registration_token: str = "registration-token-1"  # Dynamic Registration's one-time bearer
    registrations: list[dict[str, Any]] = field(default_factory=list)  # what tools asked to register
    _ids: itertools.count[int] = field(default_factory=lambda: itertools.count(1))

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.port}"

    @property
    def issuer(self) -> str:
        return self.url

    def registration_body(self) -> dict[str, Any]:
        """What an administrator enters in the tool for this platform."""
        return {
            "issuer": self.issuer,
            "client_id": self.client_id,
            "auth_login_url": f"{self.url}/authorize",
            "auth_token_url": f"{self.url}/token",
            "key_set_url": f"{self.url}/jwks",
            "deployment_ids": [self.deployment_id],
        }

    def line_items_url(self, context: str = CONTEXT) -> str:
        return f"{self.url}/lineitems/{context}"


class PlatformConfig(LTI1P3PlatformConfAbstract):
    def init_platform_config(self, **kwargs: Any) -> None:
        self.state: PlatformState = kwargs["state"]

    def get_registration_by_params(self, **kwargs: Any) -> Registration:
        state = self.state
        private, public = state.keys
        return (
            Registration()
            .set_iss(state.issuer)
            .set_client_id(state.client_id)
            .set_deployment_id(state.deployment_id)
            .set_oidc_login_url(f"{state.tool_url}/lti/login")
            .set_launch_url(f"{state.tool_url}/lti/launch")
            .set_deeplink_launch_url(f"{state.tool_url}/lti/launch")
            .set_tool_key_set_url(f"{state.tool_url}/lti/jwks")
            .set_platform_private_key(private)
            .set_platform_public_key(public)
        )


class Login(OIDCLoginAbstract):
    def set_lti_message_hint(self, **kwargs: Any) -> None:
        self._lti_message_hint = kwargs["hint"]

    def get_redirect(self, url: str) -> RedirectResponse:
        return RedirectResponse(url, status_code=302)


class Launch(LTIAdvantageMessageLaunchAbstract):
    def get_preflight_response(self) -> dict[str, Any]:
        return dict(self._request.query_params)  # type: ignore[union-attr]

    def render_launch_form(self, launch_data: dict[str, Any], **kwargs: Any) -> HTMLResponse:
        inputs = "".join(
            f'<input type="hidden" name="{k}" value="{html.escape(str(launch_data[k]))}">'
            for k in ("id_token", "state")
        )
        return HTMLResponse(
            f'<form method="post" id="launch" action="{html.escape(str(launch_data["launch_url"]))}">'
            f"{inputs}</form><script>document.getElementById('launch').submit()</script>"
        )


class _Metadata(PlatformRequest):
    def __init__(self, metadata: TRequest) -> None:
        self.request = metadata


async def _metadata(request: Request) -> _Metadata:
    body = await request.body()
    return _Metadata({
        "method": request.method,
        "form_data": {},
        "get_data": dict(request.query_params),
        "headers": request.headers,
        "content_type": request.headers.get("content-type"),
        "path": request.url.path,
        "json": httpx.Response(200, content=body).json() if body else None,
    })  # fmt: skip


class Grades(AssignmentsGradesService):
    def __init__(self, request: _Metadata, config: PlatformConfig, context: str) -> None:
        self.state = config.state
        super().__init__(request, config, config.state.line_items_url(context))

    def find_lineitems(self, page: int = 1, limit: int | None = None, **kwargs: Any) -> TPage:
        return {"content": list(self.state.line_items.values()), "has_next": False, "next": None}

    def find_lineitem(self, line_item_id: str) -> Any:
        return self.state.line_items[line_item_id]

    def create_lineitem(self, creation_data: Any) -> Any:
        item = {**creation_data, "id": f"{self.ags.lineitems_url}/{next(self.state._ids)}"}
        self.state.line_items[item["id"]] = item
        return item

    def update_lineitem(self, update_data: Any) -> Any:
        self.state.line_items[update_data["id"]].update(update_data)
        return self.state.line_items[update_data["id"]]

    def delete_lineitem(self, line_item_id: str) -> None:
        self.state.line_items.pop(line_item_id, None)

    def update_score(self, line_item_id: str, score: Any) -> UpdateScoreStatus:
        """As AGS says a platform must: a score older than the user's last is not applied."""
        taken = self.state.scores.setdefault(line_item_id, [])
        last = [s["timestamp"] for s in taken if s.get("userId") == score.get("userId")]
        if last and datetime.fromisoformat(score["timestamp"]) <= datetime.fromisoformat(last[-1]):
            return UpdateScoreStatus.OLD_TIMESTAMP
        taken.append(dict(score))
        return UpdateScoreStatus.SUCCESS

    def get_results(
        self, line_item_id: str, page: int = 1, limit: int | None = None, user_id: str | None = None
    ) -> TPage:
        return {"content": self.state.scores.get(line_item_id, []), "has_next": False, "next": None}


class Roster(NamesRoleProvisioningService):
    def __init__(self, request: _Metadata, config: PlatformConfig, context: str) -> None:
        self.state = config.state
        self.context = context
        super().__init__(request, config, f"{config.state.url}/memberships/{context}")

    def get_member_data_page(self, page: int = 1, limit: int | None = None, **kwargs: Any) -> TPage:
        members = [{"user_id": p.sub, "name": p.name, "roles": p.roles, "status": "Active"}
                   for p in self.state.people.values()]  # fmt: skip
        return {"content": members, "has_next": False, "next": None}

    def get_context_by_id(self) -> Context:
        return Context(id=self.context, label="CG", title="Computer Graphics 2026")


def _answer(result: Any) -> Response:
    """lti1p3platform's service Response as HTTP (a page of line items is its list)."""
    body = result.result
    if isinstance(body, dict) and "content" in body and "has_next" in body:
        body = body["content"]
    if body is None:
        return Response(status_code=result.code, media_type=result.media_type)
    return JSONResponse(body, status_code=result.code, media_type=result.media_type)


def platform_app(state: PlatformState) -> FastAPI:
    app = FastAPI()

    def config() -> PlatformConfig:
        made = PlatformConfig(state=state)
        made.get_registration()
        return made

    @app.get("/start")
    async def start(user: str, link: str = "activity-1") -> Response:
        """What the course page's link does: the login initiation to the tool."""
        login = Login(None, config())
        login.set_lti_message_hint(hint=link)
        return login.initiate_login(user)  # type: ignore[no-any-return]

    @app.get("/course")
    async def course(user: str, link: str = "activity-1") -> HTMLResponse:
        """A course page that shows the activity inside itself (Moodle's "Embed")."""
        return HTMLResponse(
            f'<!doctype html><title>Course</title><iframe id="course-frame" title="activity" '
            f'src="/start?user={html.escape(user)}&amp;link={html.escape(link)}" width="1000" height="800">'
            "</iframe>"
        )

    @app.get("/authorize")
    async def authorize(request: Request) -> Response:
        return _launch(request, config(), state)

    @app.get("/jwks")
    async def jwks() -> JSONResponse:
        return JSONResponse(config().get_jwks())

    @app.post("/token")
    async def token(request: Request) -> JSONResponse:
        form = {k: v for k, v in (await request.form()).items() if isinstance(v, str)}
        try:
            answer = config().get_access_token(form)
        except (LtiException, MissingRequiredClaim, UnsupportedGrantType, Exception) as error:
            return JSONResponse({"error": "invalid_client", "said": str(error)}, status_code=400)
        state.tokens_issued += 1
        return JSONResponse(answer)

    @app.api_route("/lineitems/{context}", methods=["GET", "POST"])
    async def line_items(request: Request, context: str) -> Response:
        service = Grades(await _metadata(request), config(), context)
        handler = service.handle_get_lineitems if request.method == "GET" else service.handle_create_lineitem
        return _serve(handler)

    @app.get("/lineitems/{context}/{item}")
    async def line_item(request: Request, context: str, item: str) -> Response:
        service = Grades(await _metadata(request), config(), context)
        return _serve(service.handle_get_lineitem, f"{state.line_items_url(context)}/{item}")

    @app.post("/lineitems/{context}/{item}/scores")
    async def scores(request: Request, context: str, item: str) -> Response:
        service = Grades(await _metadata(request), config(), context)
        return _serve(service.handle_update_score, f"{state.line_items_url(context)}/{item}")

    @app.get("/.well-known/openid-configuration")
    async def openid_configuration() -> JSONResponse:
        """Dynamic Registration (this file's own, not lti1p3platform's): the platform's configuration."""
        return JSONResponse({
            "issuer": state.issuer,
            "authorization_endpoint": f"{state.url}/authorize",
            "token_endpoint": f"{state.url}/token",
            "jwks_uri": f"{state.url}/jwks",
            "registration_endpoint": f"{state.url}/register",
            "https://purl.imsglobal.org/spec/lti-platform-configuration": {
                "product_family_code": "lti1p3platform-loopback",
                "messages_supported": [{"type": "LtiResourceLinkRequest"}, {"type": "LtiDeepLinkingRequest"}],
            },
        })  # fmt: skip

    @app.post("/register")
    async def register(request: Request) -> JSONResponse:
        """Dynamic Registration (this file's own): the tool's registration, given a client id."""
        if request.headers.get("authorization") != f"Bearer {state.registration_token}":
            return JSONResponse({"error": "invalid_token"}, status_code=401)
        asked = await request.json()
        state.registrations.append(asked)
        state.client_id, state.deployment_id = "dynamic-client-1", "dynamic-deployment-1"
        key = "https://purl.imsglobal.org/spec/lti-tool-configuration"
        tool_configuration = {**asked[key], "deployment_id": state.deployment_id}
        return JSONResponse({**asked, "client_id": state.client_id, key: tool_configuration})

    @app.post("/deep-link-return")
    async def deep_link_return(request: Request) -> JSONResponse:
        """The tool's answer to the chooser: its signature checked against the tool's JWKS."""
        form = {k: v for k, v in (await request.form()).items() if isinstance(v, str)}
        try:
            items = config().validate_deeplinking_resp(form)
        except Exception as error:
            return JSONResponse({"error": str(error)}, status_code=400)
        state.placed.extend(items)
        return JSONResponse({"placed": len(items)})

    @app.get("/memberships/{context}")
    async def memberships(request: Request, context: str) -> Response:
        return _serve(Roster(await _metadata(request), config(), context).handle_get_members)

    return app


def _serve(handler: Any, *args: Any) -> Response:
    try:
        return _answer(handler(*args))
    except LtiServiceException as error:
        return JSONResponse({"error": error.message}, status_code=error.status_code)
    except KeyError:
        return JSONResponse({"error": "not found"}, status_code=404)


def _launch(request: Request, config: PlatformConfig, state: PlatformState) -> Response:
    """The platform's answer to the tool's authorization request: the signed launch."""
    params = dict(request.query_params)
    person = state.people[params["login_hint"]]
    launch = Launch(request, config)  # type: ignore[arg-type]
    launch.set_user_data(person.sub, person.roles, full_name=person.name)
    launch.set_resource_link_claim(params.get("lti_message_hint", "activity-1"), title="SH irradiance")
    launch.set_launch_context_claim(CONTEXT, context_title="Computer Graphics 2026", context_label="CG")
    launch.set_launch_presentation_claim(document_target="window")
    if person.locale:  # lti1p3platform's claim has no locale: added beside it
        presentation = "https://purl.imsglobal.org/spec/lti/claim/launch_presentation"
        launch.lti_claim_launch_presentation[presentation]["locale"] = person.locale  # type: ignore[index]
    launch.set_ags(lineitems_url=state.line_items_url(), allow_creating_lineitems=True)
    launch.set_nrps(f"{state.url}/memberships/{CONTEXT}")
    knobs, state.knobs = state.knobs, LaunchKnobs()
    if knobs.deep_linking:
        launch.set_dl(
            f"{state.url}/deep-link-return", title="Choose an activity", accept_types={"ltiResourceLink"}
        )
    launch.set_extra_claims(knobs.claims)
    launch.set_id_token_expiration(knobs.expires_in_s)
    return launch.lti_launch()  # type: ignore[no-any-return]


class RunningPlatform:
    """The platform app in a real uvicorn on loopback, in a thread of the test."""

    def __init__(self, state: PlatformState) -> None:
        self.state = state
        self.server: uvicorn.Server | None = None
        self.thread: threading.Thread | None = None

    def start(self) -> RunningPlatform:
        config = uvicorn.Config(
            platform_app(self.state), host="127.0.0.1", port=self.state.port, log_level="warning"
        )
        self.server = uvicorn.Server(config)
        self.thread = threading.Thread(target=self.server.run, daemon=True)
        self.thread.start()
        deadline = time.monotonic() + 30
        while not self.server.started:
            if time.monotonic() > deadline or not self.thread.is_alive():
                raise AssertionError("the platform did not start")
            time.sleep(0.02)
        return self

    def stop(self) -> None:
        if self.server is not None and self.thread is not None:
            self.server.should_exit = True
            self.thread.join(timeout=30)


FORM_INPUT = re.compile(r'<input type="hidden" name="(\w+)" value="([^"]*)">')
FORM_ACTION = re.compile(r'<form method="post" id="launch" action="([^"]+)">')


def launch_form(page: str) -> tuple[str, dict[str, str]]:
    """The platform's auto-submitting form: where it posts, and its fields."""
    action = FORM_ACTION.search(page)
    assert action is not None, page[:500]
    return html.unescape(action.group(1)), {k: html.unescape(v) for k, v in FORM_INPUT.findall(page)}
