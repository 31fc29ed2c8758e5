"""Student keys: the one text that names a student across their attempts.

A key is `<scheme>:<value>`, opaque to the storage (docs/architecture.md, "Student keys"):

- `moodle:<participant id>`: a Moodle batch's participant, or a student who typed their
  participant id on the upload page as Moodle shows it (`参加者1234`, `Participant 1234`);
- `name:<text>`: whatever else a student typed (a name, a student number), normalised so
  that the same person typing it again gets the same key: Unicode NFKC (full-width
  letters and digits, the ideographic space), case folded, every space removed (a
  Japanese name is typed `田中 太郎`, `田中　太郎` or `田中太郎`);
- `lti:<issuer>|<deployment>|<context>|<sub>`: an LTI 1.3 launch (made by `lti_key`).

Names are declared, not proved: two students typing one name share a key.  Who may
read a key's attempts back is the claim's business (app.storage.attempts).
"""

from __future__ import annotations

import re
import unicodedata

MAX_KEY = 512
_PARTICIPANT = re.compile(r"(?:参加者|participant)\s*(\d{1,18})", re.IGNORECASE)
_SPACES = re.compile(r"\s+")


def typed_key(typed: str | None) -> str | None:
    """The key of what a student typed in the name field; None for nothing."""
    text = unicodedata.normalize("NFKC", typed or "").strip()
    if not text:
        return None
    participant = _PARTICIPANT.fullmatch(text)
    if participant:
        return moodle_key(participant[1])
    return ("name:" + _SPACES.sub("", text.casefold()))[:MAX_KEY]


def moodle_key(participant_id: str) -> str:
    return f"moodle:{int(participant_id)}"


def lti_key(issuer: str, deployment: str, context: str, subject: str) -> str:
    """An LTI 1.3 launch's student: the platform (issuer), its deployment, the course
    (context) and the user (sub); `|` inside a part is escaped, so parts never run together."""
    parts = (p.replace("%", "%25").replace("|", "%7C") for p in (issuer, deployment, context, subject))
    return ("lti:" + "|".join(parts))[:MAX_KEY]
