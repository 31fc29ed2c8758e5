"""What launches told the tool (contexts, activities, people), the launch tickets of the
students' pages, which submission is whose, and the outbox of scores owed to platforms.

A student is known by the identity key "lti:<issuer>|<deployment>|<context>|<sub>"
(`LaunchFacts.student_key`), stored with every submission made through a launch.
"""

from __future__ import annotations

import hashlib
import json
import secrets
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import Any

from sqlalchemy import delete, select, update
from sqlalchemy.orm import Session, sessionmaker

from app.storage.lti_registry import aware
from app.storage.models import (
    LtiContext,
    LtiLaunch,
    LtiPlatform,
    LtiResourceLink,
    LtiSubmission,
    LtiUser,
)
from app.storage.student_keys import lti_key

STAFF_ROLES = ("Instructor", "ContentDeveloper", "Administrator")
POLICIES = ("latest", "best")


def digest(*parts: str) -> str:
    """A fixed-length key for names of any length (issuer URLs, ids chosen by platforms)."""
    return hashlib.sha256("\x1f".join(parts).encode("utf-8")).hexdigest()


def role_words(roles: Iterable[str]) -> set[str]:
    """LIS role URIs by their last word: "…/membership#Instructor" is "Instructor",
    "…/membership/Instructor#TeachingAssistant" is "TeachingAssistant"."""
    return {str(role).rsplit("#", 1)[-1].rsplit("/", 1)[-1] for role in roles}


def is_staff(roles: Iterable[str]) -> bool:
    return bool(role_words(roles) & set(STAFF_ROLES))


@dataclass(frozen=True)
class LaunchFacts:
    """What a validated launch says, as the tool keeps it."""

    platform_id: int
    issuer: str
    client_id: str
    deployment_id: str
    message_type: str
    sub: str
    name: str | None
    roles: tuple[str, ...]
    context_id: str
    context_title: str | None
    resource_link_id: str
    resource_link_title: str | None
    ags: Mapping[str, Any] | None
    memberships_url: str | None
    deep_linking: Mapping[str, Any] | None
    locale: str | None = None  # the platform's language for this user ("ja", "en-US", ...)

    @property
    def student_key(self) -> str:
        return lti_key(self.issuer, self.deployment_id, self.context_id, self.sub)  # one rule for keys

    @property
    def is_staff(self) -> bool:
        """Instructor, ContentDeveloper or Administrator, by the role URI's last word
        ("…/membership#Instructor"; "…/membership/Instructor#TeachingAssistant" is not)."""
        return is_staff(self.roles)

    @property
    def context_key(self) -> str:
        return digest(self.issuer, self.deployment_id, self.context_id)

    @property
    def link_key(self) -> str:
        return digest(self.issuer, self.deployment_id, self.resource_link_id)

    @property
    def user_key(self) -> str:
        return digest(self.student_key)


@dataclass(frozen=True)
class Activity:
    """A resource link with its context: what the workspace and the outbox need."""

    key: str
    title: str | None
    context_key: str
    context_title: str | None
    platform_id: int
    lineitems_url: str | None
    lineitem_url: str | None
    scopes: tuple[str, ...]
    memberships_url: str | None
    score_policy: str
    resource_link_id: str


@dataclass(frozen=True)
class Holder:
    """Whose launch ticket a page carries."""

    user_key: str
    student_key: str
    name: str | None
    activity: Activity


def activity_of(link: LtiResourceLink, context: LtiContext) -> Activity:
    return Activity(
        key=link.id,
        title=link.title,
        context_key=context.id,
        context_title=context.title,
        platform_id=context.platform_id,
        lineitems_url=link.lineitems_url,
        lineitem_url=link.lineitem_url,
        scopes=tuple(json.loads(link.ags_scopes or "[]")),
        memberships_url=context.memberships_url,
        score_policy=link.score_policy,
        resource_link_id=link.resource_link_id,
    )


def _upsert_context(session: Session, facts: LaunchFacts) -> None:
    context = session.get(LtiContext, facts.context_key)
    if context is None:
        context = LtiContext(
            id=facts.context_key,
            platform_id=facts.platform_id,
            deployment_id=facts.deployment_id,
            context_id=facts.context_id[:255],
        )
        session.add(context)
    context.title = facts.context_title
    context.memberships_url = facts.memberships_url or context.memberships_url


def _upsert_link(session: Session, facts: LaunchFacts) -> None:
    link = session.get(LtiResourceLink, facts.link_key)
    if link is None:
        link = LtiResourceLink(
            id=facts.link_key,
            context_key=facts.context_key,
            resource_link_id=facts.resource_link_id[:255],
            score_policy="latest",
        )
        session.add(link)
    link.title = facts.resource_link_title or link.title
    ags = facts.ags or {}
    if ags:  # a launch without the claim (a student's, on some platforms) keeps what one had
        link.lineitems_url = ags.get("lineitems") or link.lineitems_url
        link.lineitem_url = ags.get("lineitem") or link.lineitem_url
        link.ags_scopes = json.dumps([str(s) for s in ags.get("scope") or ()])


class LtiPeople:
    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def remember(self, facts: LaunchFacts) -> None:
        """The context, activity and person a launch names, made or brought up to date."""
        with self.sessions.begin() as session:
            _upsert_context(session, facts)
            session.flush()
            _upsert_link(session, facts)
            user = session.get(LtiUser, facts.user_key)
            if user is None:
                user = LtiUser(
                    id=facts.user_key,
                    student_key=facts.student_key,
                    context_key=facts.context_key,
                    sub=facts.sub[:255],
                )
                session.add(user)
            user.name = facts.name or user.name
            user.roles = json.dumps(list(facts.roles))
            user.seen_at = datetime.now(UTC)

    def open_ticket(self, facts: LaunchFacts, ttl_s: float) -> str:
        """A ticket for the upload page of this launch (256 random bits; only its hash kept)."""
        ticket = secrets.token_urlsafe(32)
        now = datetime.now(UTC)
        with self.sessions.begin() as session:
            session.execute(delete(LtiLaunch).where(LtiLaunch.expires_at < now))
            session.add(
                LtiLaunch(
                    id=digest(ticket),
                    user_key=facts.user_key,
                    link_key=facts.link_key,
                    expires_at=now + timedelta(seconds=ttl_s),
                )
            )
        return ticket

    def holder(self, ticket: str) -> Holder | None:
        if not ticket or len(ticket) > 128:
            return None
        with self.sessions() as session:
            launch = session.get(LtiLaunch, digest(ticket))
            if launch is None or aware(launch.expires_at) <= datetime.now(UTC):
                return None
            user = session.get(LtiUser, launch.user_key)
            link = session.get(LtiResourceLink, launch.link_key)
            context = session.get(LtiContext, link.context_key) if link is not None else None
            if user is None or link is None or context is None:
                return None
            return Holder(user.id, user.student_key, user.name, activity_of(link, context))

    def attach(self, submission_id: str, holder: Holder) -> None:
        with self.sessions.begin() as session:
            session.add(
                LtiSubmission(
                    submission_id=submission_id,
                    user_key=holder.user_key,
                    link_key=holder.activity.key,
                    student_key=holder.student_key,
                    scored=False,
                )
            )

    def activity(self, link_key: str) -> Activity | None:
        with self.sessions() as session:
            link = session.get(LtiResourceLink, link_key)
            context = session.get(LtiContext, link.context_key) if link is not None else None
            return None if link is None or context is None else activity_of(link, context)

    def set_policy(self, link_key: str, policy: str) -> None:
        """Latest or best; every student of the activity is owed their grade again under it."""
        if policy not in POLICIES:
            raise ValueError(policy)
        with self.sessions.begin() as session:
            link = session.get(LtiResourceLink, link_key)
            if link is None or link.score_policy == policy:
                return
            link.score_policy = policy
            session.execute(
                update(LtiSubmission).where(LtiSubmission.link_key == link_key).values(scored=False)
            )

    def set_line_item(self, link_key: str, lineitem_url: str) -> None:
        """The line item the tool found or made for the activity: scores go there from now on."""
        with self.sessions.begin() as session:
            link = session.get(LtiResourceLink, link_key)
            if link is not None:
                link.lineitem_url = lineitem_url[:1024]

    def issuer_of(self, submission_id: str) -> str | None:
        """The issuer of the platform a submission was launched from (None for others)."""
        with self.sessions() as session:
            row = session.execute(
                select(LtiPlatform.issuer)
                .join(LtiContext, LtiContext.platform_id == LtiPlatform.id)
                .join(LtiResourceLink, LtiResourceLink.context_key == LtiContext.id)
                .join(LtiSubmission, LtiSubmission.link_key == LtiResourceLink.id)
                .where(LtiSubmission.submission_id == submission_id)
            ).first()
            return None if row is None else str(row[0])

    def issuer_of_activity(self, activity: Activity) -> str | None:
        with self.sessions() as session:
            platform = session.get(LtiPlatform, activity.platform_id)
            return None if platform is None else platform.issuer
