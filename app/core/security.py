"""The instructor token: from the settings, or generated once and kept in the data dir."""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path

TOKEN_FILE = "instructor-token"


def ensure_instructor_token(configured: str | None, data_dir: Path) -> tuple[str, bool]:
    """The token to accept and whether it was generated just now (then print it once)."""
    if configured:
        return configured, False
    path = data_dir / TOKEN_FILE
    with contextlib.suppress(FileNotFoundError):
        token = path.read_text(encoding="ascii").strip()
        if token:
            return token, False
    token = secrets.token_urlsafe(24)
    data_dir.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{TOKEN_FILE}.{os.getpid()}.tmp")
    fd = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w", encoding="ascii") as handle:
        handle.write(token + "\n")
    try:
        os.link(temporary, path)  # fails if another process won the race: use its token
    except FileExistsError:
        token = path.read_text(encoding="ascii").strip()
        return token, False
    finally:
        temporary.unlink(missing_ok=True)
    return token, True


def token_matches(given: str, expected: str) -> bool:
    return secrets.compare_digest(given.encode("utf-8"), expected.encode("utf-8"))
