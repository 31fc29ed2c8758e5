"""The student's shader as highlighted lines, on the server (pygments' GLSL lexer, no CDN).

The lexer's tokens are cut at line ends here, so every source line is one element of
its own: the page marks and scrolls to single lines, and a multi-line comment stays
highlighted on each of its lines.  Token classes are pygments' short names (`k`, `c1`,
...), styled by `highlight_css()`.

The source is anyone's, so the work is bounded (issue 24): pygments' GLSL lexer looks
for the end of a `/*` comment from every `/*` again, so 63 KB of `/*x` with no `*/`
took it 28 s (quadratic).  Here an unterminated comment runs to the end of the file, as
the compiler reads it (one scan: linear), and the token loop stops at a deadline
(`HIGHLIGHT_BOUND_S`): one token is one regular-expression match, which scans at most
the 64 KiB file, so the bound holds to about a millisecond whatever the lexer does.  Past
it, or past `MAX_LINES`, the lines are shown as plain escaped text and the view says why.
A file larger than a course's shaders is highlighted in a child process, killed past
the bound (and its start), so its seconds of Python never hold the interpreter lock
the web process's event loop needs.
Results are cached by the text's hash, so viewing a page again costs nothing.
"""

from __future__ import annotations

import hashlib
import time
from collections import OrderedDict
from dataclasses import dataclass
from functools import lru_cache
from threading import Lock
from typing import Any, ClassVar, Literal

from markupsafe import Markup, escape
from pygments.formatters import HtmlFormatter
from pygments.lexers.graphics import GLShaderLexer
from pygments.token import STANDARD_TYPES, Comment, _TokenType

from app.http.bounded_work import in_child
from app.views.contrast import readable_css
from grader import BoundExceeded

MAX_LINES = 2000  # a shader file is at most 64 KiB; past this the view stops highlighting
# The linear lexer's slowest 64 KiB files (30 000 one-character tokens) took 0.6 s on a
# loaded machine (docs/service.md); the bound leaves room for the GIL's waits under load.
HIGHLIGHT_BOUND_S = 2.0
# The cache holds this many characters of HTML: a 64 KiB file highlights to 1.5 MB at
# worst, a course-sized shader to about 30 kB.
_CACHED_CHARACTERS = 48_000_000
# Up to this many characters the highlighting runs in the calling thread; a course
# shader has 2 to 10 KB (at most some 50 ms of the interpreter lock).
IN_PROCESS_CHARACTERS = 16_384
CHILD_START_S = 5.0  # a child's start, imports and answer, on top of the bound
PlainReason = Literal["", "too_long", "too_slow"]


class LinearGLSLLexer(GLShaderLexer):  # type: ignore[misc]  # pygments has no type hints
    """pygments' GLSL lexer with a comment rule that scans once: `/*` to `*/` or, with no
    `*/`, to the end of the file (pygments' rule fails there and is tried again at the next
    `/*`)."""

    name = "GLSL (linear comments)"
    aliases: ClassVar[list[str]] = []
    tokens: ClassVar[dict[str, Any]] = {
        "root": [
            (r"/(\\\n)?[*][\w\W]*?(?:[*](\\\n)?/|\Z)", Comment.Multiline)
            if rule[1] is Comment.Multiline
            else rule
            for rule in GLShaderLexer.tokens["root"]
        ]
    }


@dataclass(frozen=True)
class Highlighted:
    lines: tuple[Markup, ...]
    plain: PlainReason  # why the lines are plain text ("" when highlighted)


def _css_class(kind: _TokenType) -> str:
    while kind not in STANDARD_TYPES and kind.parent is not None:
        kind = kind.parent
    return STANDARD_TYPES.get(kind, "")


_cache: OrderedDict[str, Highlighted] = OrderedDict()
_cache_lock = Lock()
_cached_characters = 0


def highlighted(text: str, bound_s: float = HIGHLIGHT_BOUND_S) -> Highlighted:
    """The lines, highlighted or plain with the reason; from the cache when seen before.
    Call it from a thread: up to `bound_s` of work."""
    global _cached_characters
    key = hashlib.sha256(text.encode("utf-8", "surrogatepass")).hexdigest()
    with _cache_lock:
        found = _cache.get(key)
        if found is not None:
            _cache.move_to_end(key)
            return found
    result = _drawn(text, bound_s)
    with _cache_lock:
        if key not in _cache:  # another thread may have drawn it meanwhile
            _cache[key] = result
            _cached_characters += _size(result)
        while _cached_characters > _CACHED_CHARACTERS and len(_cache) > 1:
            _cached_characters -= _size(_cache.popitem(last=False)[1])
    return result


def _drawn(text: str, bound_s: float) -> Highlighted:
    """A course-sized file highlighted in this thread (tens of milliseconds), a larger one
    in a child process (app.http.bounded_work.in_child): its Python would otherwise hold
    the interpreter lock the event loop needs for up to the whole bound."""
    if len(text) <= IN_PROCESS_CHARACTERS or text.count("\n") > MAX_LINES:
        return _highlight(text, bound_s)
    try:
        return in_child(_highlight, text, bound_s, timeout_s=bound_s + CHILD_START_S)
    except BoundExceeded:
        return _plain(text, "too_slow")


def _size(result: Highlighted) -> int:
    return sum(len(line) for line in result.lines)


def _plain(text: str, reason: PlainReason) -> Highlighted:
    lines = text.split("\n")
    if len(lines) > 1 and text.endswith("\n"):
        lines.pop()
    return Highlighted(tuple(Markup(escape(line)) for line in lines), reason)


def highlighted_lines(text: str) -> list[Markup]:
    """One HTML fragment per source line (tags never cross a line end)."""
    return list(highlighted(text).lines)


def _highlight(text: str, bound_s: float) -> Highlighted:
    if text.count("\n") > MAX_LINES:
        return _plain(text, "too_long")
    deadline = time.monotonic() + bound_s
    lines: list[list[str]] = [[]]
    lexer = LinearGLSLLexer(stripnl=False, ensurenl=False)
    for count, (kind, value) in enumerate(lexer.get_tokens(text)):
        if count % 64 == 0 and time.monotonic() > deadline:
            return _plain(text, "too_slow")
        css = _css_class(kind)
        for k, piece in enumerate(value.split("\n")):
            if k:
                lines.append([])
            if not piece:
                continue
            escaped = str(escape(piece))
            lines[-1].append(f'<span class="{css}">{escaped}</span>' if css else escaped)
    if len(lines) > 1 and not lines[-1] and text.endswith("\n"):
        lines.pop()  # the newline ending the file starts no line of its own
    return Highlighted(tuple(Markup("".join(parts)) for parts in lines), "")


@lru_cache(maxsize=1)
def highlight_css() -> str:
    """The token colours, scoped to the source view, each readable on every line's background."""
    css = str(HtmlFormatter(style="friendly").get_style_defs(".source .code"))
    return readable_css(css)
