"""Which body each route may receive, what its limit applies to, and who may send it at
all: the rules of app.http.bodylimit for this service's routes.

The envelope over a file's own limit is for the multipart framing and the small fields
beside the file (a student's name); everything a route accepts is read within it.
"""

from __future__ import annotations

from app.api.deps import instructor_guard, upload_rate_guard
from app.core.config import Settings
from app.http.bodylimit import BodyRule

SET_FILE_BYTES = 1024 * 1024
_SMALL = 64 * 1024  # a body that carries no file: a form, a JSON object
# Instructor endpoints that take a body: /api/batches..., /api/sets..., /api/lti...
_INSTRUCTOR = r"/api/(batches|sets|lti)(/.*)?"


def body_rules(settings: Settings) -> tuple[list[BodyRule], BodyRule]:
    """(the rules, first match wins; the rule of every other request with a body)."""
    rules = [
        BodyRule(r"/api/submissions/?", settings.max_file_bytes, "shader", guard=upload_rate_guard),
        BodyRule(
            r"/api/batches/?",
            settings.max_archive_bytes,
            "batch",
            envelope=1024 * 1024,  # several files: a part header each
            guard=instructor_guard,
        ),
        BodyRule(
            r"/api/batches/[^/]+/moodle-worksheet",
            settings.max_worksheet_bytes,
            "worksheet",
            guard=instructor_guard,
        ),
        BodyRule(
            r"/api/sets(/.*)?",
            max(settings.max_map_bytes, SET_FILE_BYTES),
            "set_upload",
            guard=instructor_guard,
        ),
        BodyRule(_INSTRUCTOR, _SMALL, "request", envelope=0, guard=instructor_guard),
    ]
    return rules, BodyRule(r".*", _SMALL, "request", envelope=0)
