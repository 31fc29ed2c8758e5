"""LTI platform registrations and pylti1p3's launch cache (nonces, states, key sets).

A registration is an issuer and a client id with the platform's three URLs and its
deployment ids; the cache holds what one step of a launch leaves for the next, with an
expiry, in the database so that any web process can answer the step after.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from typing import Any

from sqlalchemy import delete, select
from sqlalchemy.orm import Session, sessionmaker

from app.storage.models import LtiCacheEntry, LtiDeployment, LtiPlatform


def aware(moment: datetime) -> datetime:
    return moment if moment.tzinfo else moment.replace(tzinfo=UTC)  # SQLite drops the zone


@dataclass(frozen=True)
class PlatformRecord:
    id: int
    issuer: str
    client_id: str
    auth_login_url: str
    auth_token_url: str
    key_set_url: str
    auth_audience: str | None
    deployments: tuple[str, ...]


@dataclass(frozen=True)
class NewPlatform:
    issuer: str
    client_id: str
    auth_login_url: str
    auth_token_url: str
    key_set_url: str
    deployments: tuple[str, ...] = ()
    auth_audience: str | None = None


def _record(session: Session, row: LtiPlatform) -> PlatformRecord:
    ids = session.scalars(
        select(LtiDeployment.deployment_id).where(LtiDeployment.platform_id == row.id)
    ).all()
    return PlatformRecord(
        id=row.id,
        issuer=row.issuer,
        client_id=row.client_id,
        auth_login_url=row.auth_login_url,
        auth_token_url=row.auth_token_url,
        key_set_url=row.key_set_url,
        auth_audience=row.auth_audience,
        deployments=tuple(sorted(ids)),
    )


class PlatformRegistry:
    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def register(self, platform: NewPlatform) -> PlatformRecord:
        """Add a platform, or update the URLs of one already registered under its issuer
        and client id; its deployments are added to those it has."""
        with self.sessions.begin() as session:
            row = session.scalars(
                select(LtiPlatform).where(
                    LtiPlatform.issuer == platform.issuer, LtiPlatform.client_id == platform.client_id
                )
            ).first()
            if row is None:
                row = LtiPlatform(issuer=platform.issuer, client_id=platform.client_id)
                session.add(row)
            row.auth_login_url = platform.auth_login_url
            row.auth_token_url = platform.auth_token_url
            row.key_set_url = platform.key_set_url
            row.auth_audience = platform.auth_audience
            session.flush()
            known = set(
                session.scalars(
                    select(LtiDeployment.deployment_id).where(LtiDeployment.platform_id == row.id)
                ).all()
            )
            for deployment in dict.fromkeys(platform.deployments):
                if deployment not in known:
                    session.add(LtiDeployment(platform_id=row.id, deployment_id=deployment))
            session.flush()
            return _record(session, row)

    def find(self, issuer: str, client_id: str | None) -> PlatformRecord | None:
        """The registration of `issuer` and `client_id`; without a client id (it is optional
        in a login request), the issuer's only registration."""
        with self.sessions() as session:
            query = select(LtiPlatform).where(LtiPlatform.issuer == issuer)
            if client_id:
                query = query.where(LtiPlatform.client_id == client_id)
            rows = session.scalars(query.limit(2)).all()
            return _record(session, rows[0]) if len(rows) == 1 else None

    def get(self, platform_id: int) -> PlatformRecord | None:
        with self.sessions() as session:
            row = session.get(LtiPlatform, platform_id)
            return None if row is None else _record(session, row)

    def all(self) -> list[PlatformRecord]:
        with self.sessions() as session:
            rows = session.scalars(select(LtiPlatform).order_by(LtiPlatform.id)).all()
            return [_record(session, row) for row in rows]


class LaunchCache:
    """Values with an expiry, shared by every web process through the database."""

    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def get(self, key: str) -> Any:
        with self.sessions() as session:
            row = session.get(LtiCacheEntry, key[:255])
            if row is None or aware(row.expires_at) <= datetime.now(UTC):
                return None
            return json.loads(row.value)

    def set(self, key: str, value: Any, expires_in_s: float) -> None:
        now = datetime.now(UTC)
        with self.sessions.begin() as session:
            session.execute(delete(LtiCacheEntry).where(LtiCacheEntry.expires_at < now))
            row = session.get(LtiCacheEntry, key[:255])
            if row is None:
                row = LtiCacheEntry(key=key[:255])
                session.add(row)
            row.value = json.dumps(value)
            row.expires_at = now + timedelta(seconds=expires_in_s)

    def take(self, key: str) -> bool:
        """Remove `key`; whether it was there and alive.  One DELETE, so of two launches
        racing with the same nonce only one sees True."""
        now = datetime.now(UTC)
        with self.sessions.begin() as session:
            result = session.execute(
                delete(LtiCacheEntry).where(LtiCacheEntry.key == key[:255], LtiCacheEntry.expires_at > now)
            )
            return bool(getattr(result, "rowcount", 0))
