"""A shader as what its author wrote: canonical statements of pygments' GLSL tokens.

Comments are cut first (by a linear scan, and kept aside: identical comments are
evidence of their own), then pygments' GLSL lexer splits the code into tokens and the
statements (at `;`, `{`, `}` outside brackets) are written in one canonical form:

- every name the file declares is `V` (a renamed variable changes nothing), while the
  names it uses without declaring (GLSL's functions, `gl_Position`) and the template's
  global names (`sh`, `kdiff`, `idiff`) stay, so that what a statement does still shows;
- numbers by value (`2`, `2.0` and `2.0f` are one);
- the terms of every sum and the factors of every product in sorted order, at each level
  of brackets (`a*b + c` and `c + b*a` are one statement).

Whitespace and layout never reach the tokens.  Statements are compared one by one
(app.similarity), so swapping two independent statements changes nothing either.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

from pygments.lexer import Lexer
from pygments.lexers import get_lexer_by_name
from pygments.token import Comment, Keyword, Name, Number, Text, _TokenType

# A comment to its end, or to the end of the file when it is never closed: one pass,
# never quadratic (pygments' own comment rule is on a `/*x/*x...` source).
_COMMENT = re.compile(r"//[^\n]*|/\*.*?(?:\*/|\Z)|^[ \t]*#[^\n]*", re.DOTALL | re.MULTILINE)
# Where an expression ends at its own level: sums and products are sorted between these.
_SEPARATORS = frozenset(
    (
        ",", "=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^=",
        "<", ">", "<=", ">=", "==", "!=", "&&", "||", "^^", "?", ":", "&", "|", "^", "<<", ">>",
        "return",
    )
)  # fmt: skip
_QUALIFIERS = frozenset(
    ("const", "in", "out", "inout", "uniform", "highp", "mediump", "lowp", "flat", "smooth", "layout")
)
_OPEN = {"(": ")", "[": "]"}
# Brackets nested deeper than this (no shader of this course has ten) are not sorted inside.
MAX_DEPTH = 40
_SUFFIX = re.compile(r"^[fFuUlL]{1,2}$")


@dataclass(frozen=True)
class Shader:
    """One file's canonical statements (in order) and its comments, normalized."""

    statements: tuple[str, ...]
    comments: tuple[str, ...]


@cache
def _lexer() -> Lexer:
    return get_lexer_by_name("glsl", stripnl=False, ensurenl=False)


def split_comments(text: str) -> tuple[str, list[str]]:
    """The code with its comments and preprocessor lines blanked, and the comments' text."""
    comments: list[str] = []

    def cut(match: re.Match[str]) -> str:
        found = match.group(0)
        if not found.lstrip().startswith("#"):
            body = " ".join(found.strip("/*").split()).casefold()
            if body:
                comments.append(body)
        return " "

    return _COMMENT.sub(cut, text), comments


@cache
def _kind(token: _TokenType) -> str:
    """The token type's kind; "" for what is not code (whitespace, comments)."""
    if token in Text or token in Comment:
        return ""
    if token in Number:
        return "number"
    if token in Keyword.Type:
        return "type"
    if token in Keyword:
        return "keyword"
    if token in Name:
        return "name"
    return "other"


def _tokens(code: str) -> list[tuple[str, str]]:
    found: list[tuple[str, str]] = []
    previous = ""  # the number just before, when the token before was one
    for token, value in _lexer().get_tokens(code):
        kind = _kind(token)
        if previous and kind == "name" and _SUFFIX.match(value):
            found[-1] = ("number", previous + value)  # 2.0f: the lexer's name `f` is the suffix
        elif kind and value.strip():
            found.append((kind, value))
        previous = value if kind == "number" else ""
    return found


def _statements(tokens: list[tuple[str, str]]) -> list[tuple[int, list[tuple[str, str]]]]:
    """(brace depth, tokens) per statement: split at `;`, `{`, `}` outside brackets."""
    found: list[tuple[int, list[tuple[str, str]]]] = []
    current: list[tuple[str, str]] = []
    depth = brackets = 0
    for kind, value in tokens:
        if value in ("(", "["):
            brackets += 1
        elif value in (")", "]"):
            brackets = max(0, brackets - 1)
        if brackets == 0 and value in (";", "{", "}"):
            if current:
                found.append((depth, current))
            current = []
            depth = max(0, depth + (1 if value == "{" else -1 if value == "}" else 0))
            continue
        current.append((kind, value))
    if current:
        found.append((depth, current))
    return found


def _declared(statement: list[tuple[str, str]]) -> list[str]:
    """The names a statement declares: after a type (`vec3 n`, `mat4 f(int c)`), and after
    a comma at the top level of a declaration (`float x = n.x, y = n.y`)."""
    names = [
        v for (k, v), (pk, _pv) in zip(statement[1:], statement, strict=False) if k == "name" and pk == "type"
    ]
    first = next((k for k, v in statement if v not in _QUALIFIERS), "")
    if first == "type":
        depth = 0
        for (kind, value), (_pk, previous) in zip(statement[1:], statement, strict=False):
            depth += value in _OPEN
            depth -= value in _OPEN.values()
            if kind == "name" and previous == "," and depth == 0:
                names.append(value)
    return names


def global_names(template: str) -> frozenset[str]:
    """The names a template declares outside every function: the homework's interface."""
    statements = _statements(_tokens(split_comments(template)[0]))
    return frozenset(name for depth, s in statements if depth == 0 for name in _declared(s))


def _number(value: str) -> str:
    try:
        return repr(float(value.rstrip("fFuUlL")))
    except ValueError:
        return value


def _words(statement: list[tuple[str, str]], renamed: frozenset[str]) -> list[str]:
    words: list[str] = []
    for kind, value in statement:
        after_dot = bool(words) and words[-1] == "."
        if kind == "name" and value in renamed and not after_dot:  # a swizzle or field stays
            words.append("V")
        elif kind == "number":
            words.append(_number(value))
        else:
            words.append(value)
    return words


def _nest(words: list[str], start: int = 0, close: str = "", depth: int = 0) -> tuple[list[object], int]:
    """The words as nested lists, one per pair of brackets (the bracket words kept); past
    MAX_DEPTH levels brackets are plain words, so a `((((...` source cannot recurse deep."""
    items: list[object] = []
    i = start
    while i < len(words):
        word = words[i]
        if word == close:
            return items, i + 1
        if word in _OPEN and depth < MAX_DEPTH:
            inner, i = _nest(words, i + 1, _OPEN[word], depth + 1)
            items.append([word, *inner, _OPEN[word]])
            continue
        items.append(word)
        i += 1
    return items, i


_OPERAND_ENDS = frozenset(("V", ")", "]"))


def _is_operand(item: object) -> bool:
    if isinstance(item, list):
        return True
    text = str(item)
    return text in _OPERAND_ENDS or text[:1].isalnum() or text[:1] in "_."


def _flat(item: object) -> list[str]:
    if not isinstance(item, list):
        return [str(item)]
    return [word for part in item for word in _flat(part)]


def _split(items: list[object], operators: tuple[str, ...], default: str) -> list[list[object]]:
    """Items cut at the binary `operators`, each part led by its operator."""
    parts: list[list[object]] = [[default]]
    for k, item in enumerate(items):
        if item in operators and k > 0 and _is_operand(items[k - 1]):
            parts.append([item])
        elif k == 0 and item in operators:
            parts[0] = [item]
        else:
            parts[-1].append(item)
    return parts


def _sorted_expression(items: list[object]) -> list[str]:
    """A segment (no separator in it) with its terms and each term's factors sorted."""
    terms = []
    for term in _split(items, ("+", "-"), "+"):
        factors = sorted(" ".join(_flat(f)) for f in _split(term[1:], ("*", "/"), "*") if len(f) > 1)
        product = " ".join(factors).removeprefix("* ")
        terms.append(product if term[0] == "+" else f"- {product}")
    terms.sort()
    return " ".join(t if k == 0 or t.startswith("- ") else f"+ {t}" for k, t in enumerate(terms)).split()


def _canonical(items: list[object]) -> list[str]:
    inner = [[i[0], *_canonical(i[1:-1]), i[-1]] if isinstance(i, list) else i for i in items]
    out: list[str] = []
    segment: list[object] = []
    for item in inner:
        if isinstance(item, str) and item in _SEPARATORS:
            out += _sorted_expression(segment) if segment else []
            out.append(item)
            segment = []
        else:
            segment.append(item)
    return out + (_sorted_expression(segment) if segment else [])


def read_shader(text: str, keep: frozenset[str] = frozenset()) -> Shader:
    """`text` as canonical statements; `keep`: declared names that are not renamed."""
    code, comments = split_comments(text)
    statements = _statements(_tokens(code))
    renamed = frozenset(n for _d, s in statements for n in _declared(s)) - keep
    canonical = tuple(" ".join(_canonical(_nest(_words(s, renamed))[0])) for _d, s in statements)
    return Shader(canonical, tuple(comments))
