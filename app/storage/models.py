"""The tables: submissions (a batch's items are its submissions), batches, the images of
grades when they live in the database, and the queue workers' heartbeats.

Portable SQLAlchemy 2 types only, so the same models run on SQLite and PostgreSQL.  The
schema is built and upgraded by the Alembic migrations in `app/storage/migrations`; a
change here needs a new revision there (a test compares the two).
"""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy import (
    Boolean,
    DateTime,
    Float,
    ForeignKey,
    Index,
    Integer,
    LargeBinary,
    String,
    Text,
    UniqueConstraint,
)
from sqlalchemy.orm import DeclarativeBase, Mapped, mapped_column

STATE_QUEUED, STATE_RUNNING, STATE_DONE = "queued", "running", "done"
PENDING_STATES = (STATE_QUEUED, STATE_RUNNING)


def utcnow() -> datetime:
    return datetime.now(UTC)


class Base(DeclarativeBase):
    pass


class Batch(Base):
    __tablename__ = "batches"

    id: Mapped[str] = mapped_column(String(40), primary_key=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    kind: Mapped[str] = mapped_column(String(16))  # moodle, zip, files
    archive_name: Mapped[str | None] = mapped_column(String(255), nullable=True)
    total: Mapped[int] = mapped_column(Integer, default=0)
    regrades: Mapped[int] = mapped_column(Integer, default=0)
    # When students see the hidden sets' results (None: the installation's default).  The
    # moment in UTC, and the zone the instructor gave it in (an offset such as "+09:00" or
    # an IANA name), so a page without script still shows it as they meant it.
    release_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    release_zone: Mapped[str | None] = mapped_column(String(64), nullable=True)


class Submission(Base):
    __tablename__ = "submissions"
    __table_args__ = (
        Index("ix_submissions_state_created", "state", "created_at"),
        Index("ix_submissions_batch_position", "batch_id", "position"),
    )

    id: Mapped[str] = mapped_column(String(40), primary_key=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    updated_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow, onupdate=utcnow)
    filename: Mapped[str] = mapped_column(String(512))
    sha256: Mapped[str] = mapped_column(String(64))
    source: Mapped[bytes] = mapped_column(LargeBinary)
    student: Mapped[str | None] = mapped_column(String(200), nullable=True)
    state: Mapped[str] = mapped_column(String(16), default=STATE_QUEUED)
    priority: Mapped[int] = mapped_column(Integer, default=0)  # 0: a student waiting; 1: batch
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    status: Mapped[str | None] = mapped_column(String(32), nullable=True)  # the engine's status
    passed: Mapped[bool | None] = mapped_column(Boolean, nullable=True)
    score: Mapped[float | None] = mapped_column(Float, nullable=True)
    report: Mapped[str | None] = mapped_column(Text, nullable=True)  # the engine's JSON report
    config_key: Mapped[str | None] = mapped_column(String(64), nullable=True)
    images_ready: Mapped[bool] = mapped_column(Boolean, default=False)
    batch_id: Mapped[str | None] = mapped_column(ForeignKey("batches.id"), nullable=True)
    position: Mapped[int] = mapped_column(Integer, default=0)
    participant_id: Mapped[str | None] = mapped_column(String(64), nullable=True)
    participant_name: Mapped[str | None] = mapped_column(String(255), nullable=True)
    # Queue backend: who graded it last, and until when a claim keeps other workers off.
    claimed_by: Mapped[str | None] = mapped_column(String(200), nullable=True)
    lease_until: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)
    # While running: the stage the worker is in (grader.WorkerPool's `on_stage`), shown
    # to the student who waits.
    stage: Mapped[str | None] = mapped_column(String(16), nullable=True)


class Blob(Base):
    """An image or preview of one grade, when they are kept in the database (workers elsewhere)."""

    __tablename__ = "blobs"

    submission_id: Mapped[str] = mapped_column(String(40), primary_key=True)
    config_key: Mapped[str] = mapped_column(String(64), primary_key=True)
    name: Mapped[str] = mapped_column(String(80), primary_key=True)
    data: Mapped[bytes] = mapped_column(LargeBinary)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class WorkerBeat(Base):
    """A queue worker's last heartbeat: what /healthz reports when the web process does not grade."""

    __tablename__ = "workers"

    id: Mapped[str] = mapped_column(String(200), primary_key=True)  # celery's hostname
    started_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    seen_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    pid: Mapped[int] = mapped_column(Integer, default=0)
    gl_renderer: Mapped[str | None] = mapped_column(String(200), nullable=True)
    gl_version: Mapped[str | None] = mapped_column(String(200), nullable=True)
    config_key: Mapped[str | None] = mapped_column(String(64), nullable=True)
    size: Mapped[int] = mapped_column(Integer, default=0)
    busy: Mapped[int] = mapped_column(Integer, default=0)
    completed: Mapped[int] = mapped_column(Integer, default=0)
    restarts: Mapped[int] = mapped_column(Integer, default=0)


class InstructorSet(Base):
    """A coefficient set an instructor added (e.g. projected from their own light probe):
    graded with the course's sets, shown by name."""

    __tablename__ = "coefficient_sets"

    name: Mapped[str] = mapped_column(String(200), primary_key=True)
    coefficients: Mapped[str] = mapped_column(Text)  # JSON: nine [r, g, b] rows, sh[0..8]
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class InstructorSession(Base):
    """An instructor's browser session: the cookie names it (signed), logout deletes it, so
    a copied cookie stops working the moment its owner logs out."""

    __tablename__ = "instructor_sessions"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)  # sha256 of the cookie's id
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    expires_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), index=True)


# -- LTI 1.3 (docs/lti.md): the platforms registered, what their launches told us, and the
# scores owed to them.  Kept apart from `submissions`: a submission made through a launch
# has one `lti_submissions` row naming who made it, under the identity key
# "lti:<issuer>|<deployment>|<context>|<sub>" that a generic attempts table can join on.


class LtiPlatform(Base):
    """A platform registration (Moodle's "External tool" with this tool's URLs): issuer and
    client id identify it; the URLs are where its login, tokens and keys are."""

    __tablename__ = "lti_platforms"
    __table_args__ = (UniqueConstraint("issuer", "client_id", name="uq_lti_platforms_issuer_client"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    issuer: Mapped[str] = mapped_column(String(255))
    client_id: Mapped[str] = mapped_column(String(255))
    auth_login_url: Mapped[str] = mapped_column(String(1024))
    auth_token_url: Mapped[str] = mapped_column(String(1024))
    key_set_url: Mapped[str] = mapped_column(String(1024))
    auth_audience: Mapped[str | None] = mapped_column(String(1024), nullable=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class LtiDeployment(Base):
    __tablename__ = "lti_deployments"

    platform_id: Mapped[int] = mapped_column(ForeignKey("lti_platforms.id"), primary_key=True)
    deployment_id: Mapped[str] = mapped_column(String(255), primary_key=True)


class LtiCacheEntry(Base):
    """pylti1p3's launch data (nonces, states, the platforms' key sets) with an expiry:
    in the database, so every web process sees a login another one answered."""

    __tablename__ = "lti_cache"

    key: Mapped[str] = mapped_column(String(255), primary_key=True)
    value: Mapped[str] = mapped_column(Text)  # JSON
    expires_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), index=True)


class LtiContext(Base):
    """A course on a platform, as its launches name it."""

    __tablename__ = "lti_contexts"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)  # sha256 of issuer|deployment|context
    platform_id: Mapped[int] = mapped_column(ForeignKey("lti_platforms.id"))
    deployment_id: Mapped[str] = mapped_column(String(255))
    context_id: Mapped[str] = mapped_column(String(255))
    title: Mapped[str | None] = mapped_column(String(255), nullable=True)
    memberships_url: Mapped[str | None] = mapped_column(String(1024), nullable=True)  # NRPS


class LtiResourceLink(Base):
    """An activity placed in a course: where its line item is and how its grade is chosen."""

    __tablename__ = "lti_resource_links"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)  # sha256 of issuer|deployment|link
    context_key: Mapped[str] = mapped_column(ForeignKey("lti_contexts.id"))
    resource_link_id: Mapped[str] = mapped_column(String(255))
    title: Mapped[str | None] = mapped_column(String(255), nullable=True)
    lineitems_url: Mapped[str | None] = mapped_column(String(1024), nullable=True)
    lineitem_url: Mapped[str | None] = mapped_column(String(1024), nullable=True)
    ags_scopes: Mapped[str | None] = mapped_column(Text, nullable=True)  # JSON list
    score_policy: Mapped[str] = mapped_column(String(8), default="latest")  # latest or best
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class LtiUser(Base):
    """A person in one context of one platform (the same person in two courses is two keys)."""

    __tablename__ = "lti_users"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)  # sha256 of student_key
    student_key: Mapped[str] = mapped_column(Text)  # lti:<issuer>|<deployment>|<context>|<sub>
    context_key: Mapped[str] = mapped_column(ForeignKey("lti_contexts.id"), index=True)
    sub: Mapped[str] = mapped_column(String(255))
    name: Mapped[str | None] = mapped_column(String(255), nullable=True)
    roles: Mapped[str] = mapped_column(Text, default="[]")  # JSON list of role URIs
    seen_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class LtiLaunch(Base):
    """A student's launch: the upload page carries its ticket (no third-party cookie is
    needed inside the platform's frame), and an upload that sends it is theirs."""

    __tablename__ = "lti_launches"

    id: Mapped[str] = mapped_column(String(64), primary_key=True)  # sha256 of the ticket
    user_key: Mapped[str] = mapped_column(ForeignKey("lti_users.id"))
    link_key: Mapped[str] = mapped_column(ForeignKey("lti_resource_links.id"))
    expires_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), index=True)


class LtiSubmission(Base):
    """Who made a submission through a launch, and for which activity."""

    __tablename__ = "lti_submissions"
    __table_args__ = (Index("ix_lti_submissions_link_user", "link_key", "user_key"),)

    submission_id: Mapped[str] = mapped_column(ForeignKey("submissions.id"), primary_key=True)
    user_key: Mapped[str] = mapped_column(ForeignKey("lti_users.id"))
    link_key: Mapped[str] = mapped_column(ForeignKey("lti_resource_links.id"))
    student_key: Mapped[str] = mapped_column(Text)
    scored: Mapped[bool] = mapped_column(Boolean, default=False)  # its grade is in the outbox
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class LtiScore(Base):
    """The outbox: the score owed to the platform for one student and activity, kept until
    the platform accepts it (a newer grade replaces one not yet sent)."""

    __tablename__ = "lti_scores"

    link_key: Mapped[str] = mapped_column(ForeignKey("lti_resource_links.id"), primary_key=True)
    user_key: Mapped[str] = mapped_column(ForeignKey("lti_users.id"), primary_key=True)
    submission_id: Mapped[str] = mapped_column(String(40))
    score_given: Mapped[float] = mapped_column(Float)
    score_maximum: Mapped[float] = mapped_column(Float)
    comment: Mapped[str] = mapped_column(Text)
    owed_at: Mapped[datetime] = mapped_column(DateTime(timezone=True))  # the score's timestamp
    state: Mapped[str] = mapped_column(String(8), default="pending", index=True)  # pending, sent
    tries: Mapped[int] = mapped_column(Integer, default=0)
    next_try_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    last_error: Mapped[str | None] = mapped_column(Text, nullable=True)
    sent_at: Mapped[datetime | None] = mapped_column(DateTime(timezone=True), nullable=True)


class Student(Base):
    """A student whose attempts are kept, by key (docs/architecture.md, "Student keys"):
    `name:<the normalised name or number they typed>`, `moodle:<participant id>`, and
    later `lti:<issuer>|<deployment>|<context>|<sub>`.  The key is opaque text to the
    storage: a new way of knowing students is a new prefix, not a new table."""

    __tablename__ = "students"

    student_key: Mapped[str] = mapped_column(String(512), primary_key=True)
    display_name: Mapped[str] = mapped_column(String(255))
    # sha256 of the claim a browser's cookie carries: the one browser that may read this
    # student's attempts back (None: no browser yet; a Moodle participant from a batch).
    claim_hash: Mapped[str | None] = mapped_column(String(64), nullable=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
    seen_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)


class Attempt(Base):
    """One submission of one student.  Its grade is read from the submission, so a
    regrade or a grade stored after the student left shows without writing here."""

    __tablename__ = "attempts"
    __table_args__ = (Index("ix_attempts_student_created", "student_key", "created_at"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    student_key: Mapped[str] = mapped_column(ForeignKey("students.student_key", ondelete="CASCADE"))
    submission_id: Mapped[str] = mapped_column(ForeignKey("submissions.id", ondelete="CASCADE"), unique=True)
    origin: Mapped[str] = mapped_column(String(16))  # upload (the student's own), batch, lti
    # The claim of the browser that sent it (its hash), when that browser holds the
    # student's claim: only those attempts are read back, so neither a classmate typing
    # the name nor one who typed it first sees the other's files.
    claim_hash: Mapped[str | None] = mapped_column(String(64), nullable=True)
    created_at: Mapped[datetime] = mapped_column(DateTime(timezone=True), default=utcnow)
