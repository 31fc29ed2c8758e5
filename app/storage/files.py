"""Where images and previews of grades live: files under the data dir, or the database.

Both stores keep one item per (submission, configuration key, name), so a regrade
under another configuration never shows the older images, and writing the same item
twice (a job run again) overwrites it.  Names are `student-0.png`, `preview.webp`,
`preview.none` (the marker of a shader with no preview).

`FileStore` (the default) writes atomically: a file appears under its final name only
when it is complete, so a crash never leaves half an image to be served.
`DatabaseStore` is used when grading runs on other machines (the queue backend): they
share the database, not a disk.
"""

from __future__ import annotations

import os
import re
import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any, Protocol

from sqlalchemy import delete
from sqlalchemy.dialects import postgresql, sqlite
from sqlalchemy.orm import Session, sessionmaker

from app.storage.models import Blob, utcnow

_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")
_ITEM = re.compile(r"^[A-Za-z0-9_-]{1,64}\.(png|webp|none)$")
PREVIEW, NO_PREVIEW = "preview.webp", "preview.none"


def write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def _check(submission_id: str, config_key: str) -> None:
    if not (_ID.match(submission_id) and _ID.match(config_key)):
        raise ValueError("bad id")


def valid_item(name: str) -> bool:
    return bool(_ITEM.match(name))


class ImageStore(Protocol):
    def read(self, submission_id: str, config_key: str, name: str) -> bytes | None:
        """The item, or None when it is not there (or the name is not one of ours)."""

    def write(self, submission_id: str, config_key: str, items: Mapping[str, bytes]) -> None:
        """Store items; one already there under the same key and name is replaced."""


class FileStore:
    def __init__(self, root: Path) -> None:
        self.root = root

    def _folder(self, submission_id: str, config_key: str) -> Path:
        _check(submission_id, config_key)
        return self.root / "images" / submission_id[:2] / submission_id / config_key[:16]

    def read(self, submission_id: str, config_key: str, name: str) -> bytes | None:
        if not valid_item(name):
            return None
        try:
            return (self._folder(submission_id, config_key) / name).read_bytes()
        except FileNotFoundError:
            return None

    def write(self, submission_id: str, config_key: str, items: Mapping[str, bytes]) -> None:
        folder = self._folder(submission_id, config_key)
        for name, data in items.items():
            if valid_item(name):
                write_atomic(folder / name, data)


class DatabaseStore:
    """Items in the `blobs` table: one upsert per write, so concurrent writers are harmless."""

    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def read(self, submission_id: str, config_key: str, name: str) -> bytes | None:
        if not valid_item(name):
            return None
        _check(submission_id, config_key)
        with self.sessions() as session:
            row = session.get(Blob, (submission_id, config_key[:64], name))
            return None if row is None else row.data

    def write(self, submission_id: str, config_key: str, items: Mapping[str, bytes]) -> None:
        _check(submission_id, config_key)
        rows: list[dict[str, Any]] = [
            {"submission_id": submission_id, "config_key": config_key[:64], "name": name, "data": data,
             "created_at": utcnow()}
            for name, data in items.items()
            if valid_item(name)
        ]  # fmt: skip
        if not rows:
            return
        with self.sessions.begin() as session:
            dialect = session.get_bind().dialect.name
            if dialect in ("postgresql", "sqlite"):
                insert = postgresql.insert if dialect == "postgresql" else sqlite.insert
                statement = insert(Blob).values(rows)
                session.execute(
                    statement.on_conflict_do_update(
                        index_elements=["submission_id", "config_key", "name"],
                        set_={"data": statement.excluded.data, "created_at": statement.excluded.created_at},
                    )
                )
                return
            for row in rows:  # elsewhere: replace by hand
                session.execute(
                    delete(Blob).where(
                        Blob.submission_id == submission_id,
                        Blob.config_key == row["config_key"],
                        Blob.name == row["name"],
                    )
                )
                session.add(Blob(**row))


def image_item(name: str) -> str:
    """A report's image name (`student-0`) as a stored item."""
    return f"{name}.png"


def make_store(in_database: bool, data_dir: Path, sessions: sessionmaker[Session]) -> ImageStore:
    """The database when workers may run elsewhere (they share no disk), else the data dir."""
    return DatabaseStore(sessions) if in_database else FileStore(data_dir)
