"""What every page template may call beyond Jinja's own: versioned static URLs and
file names that break only between their words.

Static files are named by their content (`/static/style.css?v=<hash>`), so a browser
keeps them a year (`VersionedStatic` says so) and still gets a changed file at once:
its address changed with it.
"""

from __future__ import annotations

import hashlib
import re
from functools import lru_cache
from pathlib import Path

from fastapi.staticfiles import StaticFiles
from fastapi.templating import Jinja2Templates
from markupsafe import Markup, escape
from starlette.responses import Response
from starlette.types import Scope

STATIC = Path(__file__).resolve().parent.parent / "static"
TEMPLATES = Path(__file__).resolve().parent.parent / "templates"
YEAR_S = 365 * 86400
# Between the words of a file name: after _ - . (never inside "ggsample10" or a number).
_WORD_END = re.compile(r"(?<=[_\-.])(?=[^_\-.])")


@lru_cache(maxsize=64)
def _version(path: str) -> str:
    try:
        return hashlib.sha256((STATIC / path).read_bytes()).hexdigest()[:12]
    except OSError:
        return "missing"


def static_url(path: str) -> str:
    """`/static/<path>?v=<its content's hash>` (computed once per process: files ship with it)."""
    return f"/static/{path}?v={_version(path)}"


@lru_cache(maxsize=8)
def inline_css(path: str) -> Markup:
    """A stylesheet of /static as the text of a page's <style nonce> (read once per process).

    The pages' own style is a few kilobytes (style.css: 3.4 KB gzipped, less than the first
    round trip carries), so it rides in each page instead of a request the first paint
    would wait on (Lighthouse's render-blocking CSS); the hashed /static file stays for
    every other reader of it."""
    css = (STATIC / path).read_text(encoding="utf-8")
    if "</" in css:  # it could close the element early: never inline such a file
        raise ValueError(f"{path} holds '</' and cannot be inlined")
    return Markup(css)


def breakable(text: str) -> Markup:
    """`text` escaped, with a line-break opportunity (<wbr>) after each _ - . only."""
    return Markup("<wbr>").join(escape(part) for part in _WORD_END.split(str(text)))


def page_templates() -> Jinja2Templates:
    """The pages' templates with these helpers."""
    templates = Jinja2Templates(directory=str(TEMPLATES))
    templates.env.globals["static_url"] = static_url
    templates.env.globals["inline_css"] = inline_css
    templates.env.filters["breakable"] = breakable
    templates.env.filters["num"] = lambda value: f"{float(value):g}"
    return templates


class VersionedStatic(StaticFiles):
    """A versioned address (`?v=`) is cached a year, immutable; a bare one is revalidated."""

    async def get_response(self, path: str, scope: Scope) -> Response:
        response = await super().get_response(path, scope)
        if response.status_code == 200:
            versioned = b"v=" in scope.get("query_string", b"")
            response.headers["Cache-Control"] = (
                f"public, max-age={YEAR_S}, immutable" if versioned else "no-cache"
            )
        return response
