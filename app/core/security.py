"""Secrets of an installation (the instructor token, the hidden-set seed): from the
settings, or generated once and kept in the data dir, readable by its owner only."""

from __future__ import annotations

import contextlib
import os
import secrets
from collections.abc import Callable
from pathlib import Path

TOKEN_FILE = "instructor-token"


SEED_FILE = "hidden-seed"


def ensure_secret(
    configured: str | None, data_dir: Path, filename: str, make: Callable[[], str]
) -> tuple[str, bool]:
    """The configured value, else the one kept in `data_dir/filename`, else a new one
    made now and kept there (0600).  Also says whether it was made just now."""
    if configured:
        return configured, False
    path = data_dir / filename
    with contextlib.suppress(FileNotFoundError):
        value = path.read_text(encoding="ascii").strip()
        if value:
            return value, False
    value = make()
    data_dir.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(f".{filename}.{os.getpid()}.tmp")
    fd = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w", encoding="ascii") as handle:
        handle.write(value + "\n")
    try:
        os.link(temporary, path)  # fails if another process won the race: use its value
    except FileExistsError:
        return path.read_text(encoding="ascii").strip(), False
    finally:
        temporary.unlink(missing_ok=True)
    return value, True


def ensure_instructor_token(configured: str | None, data_dir: Path) -> tuple[str, bool]:
    """The token to accept and whether it was generated just now (then print it once)."""
    return ensure_secret(configured, data_dir, TOKEN_FILE, lambda: secrets.token_urlsafe(24))


def ensure_hidden_seed(configured: int | None, data_dir: Path) -> int:
    """The hidden sets' seed: a public default would let anyone regenerate them."""
    given = None if configured is None else str(configured)
    value, _ = ensure_secret(given, data_dir, SEED_FILE, lambda: str(secrets.randbelow(2**62)))
    return int(value)


def token_matches(given: str, expected: str) -> bool:
    return secrets.compare_digest(given.encode("utf-8"), expected.encode("utf-8"))
