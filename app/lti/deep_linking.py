"""Deep Linking: an instructor places the activity in a course from the platform's
activity chooser (Moodle: "Select content").  The platform launches the tool with an
LtiDeepLinkingRequest; the tool answers with one content item, the grader's activity
as an LTI resource link with its line item (out of 100), signed with the tool's key
(pylti1p3's DeepLink) and posted back to the platform's return URL."""

from __future__ import annotations

import re
from dataclasses import dataclass
from urllib.parse import urlsplit

from pylti1p3.deep_link_resource import DeepLinkResource
from pylti1p3.lineitem import LineItem

from app.lti.adapters import Launch
from app.lti.outbox import LINE_ITEM_TAG
from app.lti.refusals import REASONS

ACTIVITY_TITLE = "ggsample10: SH irradiance"
ACTIVITY_ID = "ggsample10"
_HOST = re.compile(r"[A-Za-z0-9.-]+(:[0-9]{1,5})?")


def plain_origin(url: str) -> str | None:
    """ "scheme://host[:port]" of an http(s) URL whose host is a plain name, else None: what
    may go into a Content-Security-Policy (no ';' or space to start another directive)."""
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not _HOST.fullmatch(parts.netloc):
        return None
    return f"{parts.scheme}://{parts.netloc}"


@dataclass(frozen=True)
class Placement:
    """The signed answer and where it goes."""

    return_url: str
    jwt: str
    title: str

    @property
    def return_origin(self) -> str:
        return plain_origin(self.return_url) or "'none'"


def placement(launch: Launch, launch_url: str, max_score: float = 100.0) -> Placement:
    """The content item placing the activity, for a validated deep-linking launch."""
    deep_link = launch.get_deep_link()
    resource = (
        DeepLinkResource()
        .set_url(launch_url)
        .set_title(ACTIVITY_TITLE)
        .set_custom_params({"activity": ACTIVITY_ID})
        .set_lineitem(
            LineItem()
            .set_score_maximum(max_score)
            .set_label(ACTIVITY_TITLE)
            .set_resource_id(ACTIVITY_ID)
            .set_tag(LINE_ITEM_TAG)
        )
    )
    settings = launch.get_launch_data().get(
        "https://purl.imsglobal.org/spec/lti-dl/claim/deep_linking_settings"
    )
    return_url = str((settings or {}).get("deep_link_return_url", ""))
    if plain_origin(return_url) is None:  # its origin goes into the page's policy
        raise REASONS["bad_message"]
    return Placement(return_url, deep_link.get_response_jwt([resource]), ACTIVITY_TITLE)
