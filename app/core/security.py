"""Secrets of an installation (the instructor token, the hidden-set seed): from the
settings, or generated once and kept in the data dir, readable by its owner only.

Each has at least `MIN_SECRET_BITS`: a six-digit seed was recovered offline in 9 s from
a hash that named it, and a short token falls to guessing.  What a person sets by hand
is measured by its length in the smallest alphabet its characters come from (the service
cannot know how it was chosen: words pass the count while being guessable, so docs/service.md
says to generate both), and the deploy example's placeholders are refused outright.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import secrets
import stat
import string
from collections.abc import Callable
from pathlib import Path

log = logging.getLogger("app.security")
MIN_SECRET_BITS = 128
MIN_DISTINCT_TOKEN_CHARS = 8  # a random token of 22+ characters has far more
PLACEHOLDERS = ("change-me", "changeme")  # deploy/grader.env.example's values
MAKE_SEED = "python3 -c 'import secrets; print(secrets.randbits(128) | 1 << 128)'"
MAKE_TOKEN = "python3 -c 'import secrets; print(secrets.token_urlsafe(24))'"

TOKEN_FILE = "instructor-token"


SEED_FILE = "hidden-seed"

# Everything the service writes is its owner's only: students' sources are in the database.
PRIVATE_UMASK = 0o077
# What older versions left readable by others (0755 folders, 0644 files), closed at start.
_KEPT = ("grader.db", "grader.db-wal", "grader.db-shm", "grader.db.migrate-lock", "images")


def keep_private(data_dir: Path) -> None:
    """From now on this process creates 0700 folders and 0600 files (the umask: the
    database and its journal, images, previews, secrets, whatever writes them), and the
    data dir, with what an older version made there at 0755/0644, is closed to others."""
    os.umask(PRIVATE_UMASK)
    data_dir.mkdir(parents=True, exist_ok=True, mode=0o700)
    for path in (data_dir, *(data_dir / name for name in _KEPT)):
        try:
            mode = stat.S_IMODE(path.lstat().st_mode)
            if mode & 0o077 and not path.is_symlink():
                path.chmod(mode & 0o700)
                log.warning("%s was readable by other users (mode %o): made %o", path, mode, mode & 0o700)
        except FileNotFoundError:
            continue
        except PermissionError as exc:  # not ours: say so, grade on
            log.warning("cannot make %s private: %s", path, exc)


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


def new_seed() -> int:
    """128 random bits, above a leading one so that it always counts as 128 bits long."""
    return secrets.randbits(MIN_SECRET_BITS) | 1 << MIN_SECRET_BITS


def seed_problem(seed: int) -> str | None:
    """Why a hand-set hidden seed is refused, or None."""
    if seed.bit_length() >= MIN_SECRET_BITS:
        return None
    return (
        f"GRADER_HIDDEN_SEED has {seed.bit_length()} bits; it needs at least {MIN_SECRET_BITS} "
        f"(a whole number of 2**{MIN_SECRET_BITS - 1} or more, 39 digits), or anyone can find it by "
        f"trying every value. Make one with: {MAKE_SEED}"
    )


def _alphabet_bits(value: str) -> float:
    """Bits a character of `value` can carry: the smallest usual alphabet holding them all
    (digits, one-case hex, base64url; more classes count no more than base64's 6 bits)."""
    if all(c in string.digits for c in value):
        return math.log2(10)
    if all(c in string.hexdigits for c in value) and (value == value.lower() or value == value.upper()):
        return 4.0
    classes = (string.ascii_lowercase, string.ascii_uppercase, string.digits)
    size = sum(len(chars) for chars in classes if any(c in chars for c in value))
    if any(not c.isascii() or c in string.punctuation for c in value):
        size += 32
    return min(math.log2(max(size, 2)), 6.0)


def token_problem(token: str) -> str | None:
    """Why a hand-set instructor token is refused, or None."""
    bits = len(token) * _alphabet_bits(token)
    if any(word in token.lower() for word in PLACEHOLDERS):
        reason = "is the example's placeholder"
    elif bits < MIN_SECRET_BITS:
        reason = f"has about {bits:.0f} bits ({len(token)} characters); it needs {MIN_SECRET_BITS}"
    elif len(set(token)) < MIN_DISTINCT_TOKEN_CHARS:
        reason = f"repeats {len(set(token))} characters; a random one has many more"
    else:
        return None
    return (
        f"GRADER_INSTRUCTOR_TOKEN {reason}: use a random token of at least {MIN_SECRET_BITS} bits "
        f"(22 base64url or 32 hex characters). Make one with: {MAKE_TOKEN}"
    )


def ensure_instructor_token(configured: str | None, data_dir: Path) -> tuple[str, bool]:
    """The token to accept and whether it was generated just now (then print it once)."""
    return ensure_secret(configured, data_dir, TOKEN_FILE, lambda: secrets.token_urlsafe(24))


def ensure_hidden_seed(configured: int | None, data_dir: Path) -> int:
    """The hidden sets' seed: a public default would let anyone regenerate them.  A seed
    kept by an older version (62 bits) still grades, so that an upgrade in term does not
    change every hidden set; the log says how to replace it."""
    given = None if configured is None else str(configured)
    value, _ = ensure_secret(given, data_dir, SEED_FILE, lambda: str(new_seed()))
    seed = int(value)
    if configured is None and seed.bit_length() < MIN_SECRET_BITS:
        log.warning(
            "the hidden seed kept in %s has %d bits, fewer than %d: delete the file between terms "
            "(a new one is made; the hidden sets change, so regrade) or set GRADER_HIDDEN_SEED",
            data_dir / SEED_FILE,
            seed.bit_length(),
            MIN_SECRET_BITS,
        )
    return seed


def token_matches(given: str, expected: str) -> bool:
    return secrets.compare_digest(given.encode("utf-8"), expected.encode("utf-8"))
