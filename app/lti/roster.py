"""The course's roster through Names and Role Provisioning Services (pylti1p3's client):
who of the learners has not submitted to an activity yet."""

from __future__ import annotations

from dataclasses import dataclass

import requests
from pylti1p3.exception import LtiException, LtiServiceException
from pylti1p3.names_roles import NamesRolesProvisioningService
from pylti1p3.service_connector import ServiceConnector

from app.lti.adapters import TimedSession
from app.lti.launch import LtiTool
from app.storage.lti_people import Activity, is_staff, role_words
from app.storage.lti_scores import StudentRow


class RosterUnavailable(Exception):
    """The platform did not give the roster (down, refused, no such service)."""


@dataclass(frozen=True)
class Member:
    sub: str
    name: str | None


def _is_learner(roles: list[str]) -> bool:
    return "Learner" in role_words(roles) and not is_staff(roles)


def learners(tool: LtiTool, activity: Activity) -> list[Member]:
    """The active learners of the activity's course."""
    record = tool.registry.get(activity.platform_id)
    if record is None or not activity.memberships_url:
        raise RosterUnavailable()
    connector = ServiceConnector(tool.config.registration(record), TimedSession())
    service = NamesRolesProvisioningService(connector, {"context_memberships_url": activity.memberships_url})
    try:
        members = service.get_members()
    except (LtiException, LtiServiceException, requests.RequestException, ValueError, KeyError) as error:
        raise RosterUnavailable() from error
    return [
        Member(str(m["user_id"]), m.get("name"))
        for m in members
        if m.get("status", "Active") == "Active" and _is_learner(list(m.get("roles") or []))
    ]


def not_submitted(tool: LtiTool, activity: Activity, students: list[StudentRow]) -> list[Member]:
    """The roster's learners with no submission to this activity."""
    submitted = {row.sub for row in students if row.attempts > 0}
    return [m for m in learners(tool, activity) if m.sub not in submitted]
