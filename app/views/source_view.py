"""The student's shader as highlighted lines, on the server (pygments' GLSL lexer, no CDN).

The lexer's tokens are cut at line ends here, so every source line is one element of
its own: the page marks and scrolls to single lines, and a multi-line comment stays
highlighted on each of its lines.  Token classes are pygments' short names (`k`, `c1`,
...), styled by `highlight_css()`.
"""

from __future__ import annotations

from functools import lru_cache

from markupsafe import Markup, escape
from pygments.formatters import HtmlFormatter
from pygments.lexers import get_lexer_by_name
from pygments.token import STANDARD_TYPES, _TokenType

from app.views.contrast import readable_css

_MAX_LINES = 2000  # a shader file is at most 64 KiB; past this the view stops highlighting


def _css_class(kind: _TokenType) -> str:
    while kind not in STANDARD_TYPES and kind.parent is not None:
        kind = kind.parent
    return STANDARD_TYPES.get(kind, "")


def highlighted_lines(text: str) -> list[Markup]:
    """One HTML fragment per source line (tags never cross a line end)."""
    lines: list[list[str]] = [[]]
    if text.count("\n") > _MAX_LINES:
        return [Markup(escape(line)) for line in text.split("\n")]
    lexer = get_lexer_by_name("glsl", stripnl=False, ensurenl=False)
    for kind, value in lexer.get_tokens(text):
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
    return [Markup("".join(parts)) for parts in lines]


@lru_cache(maxsize=1)
def highlight_css() -> str:
    """The token colours, scoped to the source view, each readable on every line's background."""
    css = str(HtmlFormatter(style="friendly").get_style_defs(".source .code"))
    return readable_css(css)
