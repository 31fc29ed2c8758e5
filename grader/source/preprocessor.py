"""The C preprocessor (pcpp) run over a student's source, for `grader.source.lines`.

A module of its own so that pcpp (with ply and argparse, about 5 ms) loads only when a
source has macros to expand: most submissions have none, and the pool's fork server
imports `grader.source.lines` with the engine.
"""

from __future__ import annotations

import io

from pcpp import Preprocessor


class _Quiet(Preprocessor):  # type: ignore[misc]
    """pcpp reports its errors on stderr; here they only mean "search the raw text"."""

    def __init__(self) -> None:
        super().__init__()
        self.failed = False
        self.line_directive = "#line"

    def on_error(self, file: str, line: int, msg: str) -> None:
        self.failed = True


def preprocessed(text: str) -> str | None:
    """pcpp's output (with `#line` markers), or None where it refuses the text."""
    try:
        pre = _Quiet()
        pre.parse(text, "student")
        out = io.StringIO()
        pre.write(out)
    except Exception:  # pcpp raises its own and ply's errors on odd input
        return None
    return None if pre.failed else out.getvalue()
