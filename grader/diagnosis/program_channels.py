"""Where the channels go wrong in the program (issue 19), beside the swizzles of a
coefficient (`sh[3].bgr`) that `grader.diagnosis.program` reads:

* every channel the same mix of the irradiance's channels (a grey, or one channel for
  all): the statement that folds a vector made from the coefficients into one value
  (`float lum = dot(e, vec3(0.299, 0.587, 0.114));`, `(e.r + e.g + e.b) / 3.0`,
  `vec3(e.g)`), where there is exactly one;
* a channel measured as 0 while the others are right: the per-channel loop whose bound
  stops before it (`for (int c = 0; c < 2; ++c) e[c] = ...;`)."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.linear_messages import CHANNELS
from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.lines import expanded_rows
from grader.source.reading import Reading
from grader.source.statements import Statement, statements
from grader.source.syntax import Node, parse, text_of
from grader.text import Text

_FOLDS = re.compile(r"\b(?:dot|length)\s*\(")


def _same_rows(d: Diagnosis) -> bool:
    matrix = d.detail.get("matrix")
    if not isinstance(matrix, list) or len(matrix) != 3:
        return False
    return all(
        abs(float(a) - float(b)) < 1e-3 for row in matrix[1:] for a, b in zip(row, matrix[0], strict=True)
    )


def _folds(s: Statement, carrying: frozenset[str]) -> bool:
    """Whether a statement makes one value of a vector made from the coefficients."""
    names = [n for n in carrying if re.search(rf"\b{re.escape(n)}\b", s.value)]
    if not names:
        return False
    if _FOLDS.search(s.value):
        return True
    for n in names:
        picked = re.findall(rf"\b{re.escape(n)}\s*(?:\.\s*([rgbxyz]+)\b|\[\s*([0-2])\s*\])", s.value)
        parts = {a or b for a, b in picked}
        one = {c for p in parts for c in p}
        if len(parts) >= 2 or any(len(p) > 1 and len(set(p)) == 1 for p in parts):
            return True
        if len(parts) == 1 and len(one) == 1 and re.search(r"\bvec3\s*\(", s.value):
            return True
    return False


def channels_folded(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """Every channel the same: the statement that folds the irradiance's channels."""
    out: list[Diagnosis] = []
    for d in found:
        if d.code != "channel_mismatch" or not _same_rows(d):
            out.append(d)
            continue
        hits = [s for s in statements(pointers.text) if s.variable and _folds(s, reading.carrying)]
        if len(hits) != 1 or hits[0].line == d.line:
            out.append(d)
            continue
        s = hits[0]
        said = Text(
            f" Line {s.line}: '{s.text}' makes one value of the channels: keep the vec3 (one value "
            "per channel).",
            f" {s.line} 行目の '{s.text}' がチャンネルを一つの値にまとめています。vec3 のまま"
            "（チャンネルごとに一つの値）にしてください。",
        )
        lines = list(dict.fromkeys([s.line, *d.lines]))
        detail = {**d.detail, "expressions": [expression(s.line, s.text)]}
        out.append(replace(d.with_text(d.text + said), line=s.line, lines=tuple(lines), detail=detail))
    return out


def _channel_loops(text: str) -> list[tuple[int, str, str, int]]:
    """For loops over a channel index (`for (int c = 0; c < N; ...)` whose body indexes
    something by c): (line, header, counter, N)."""
    code, numbers = expanded_rows(text)
    found: list[tuple[int, str, str, int]] = []

    def walk(node: Node) -> None:
        if node.type == "for_statement":
            body = node.child_by_field_name("body")
            condition = node.child_by_field_name("condition")
            start = node.child_by_field_name("initializer")
            head = text_of(node)[: (body.start_byte if body else node.end_byte) - node.start_byte].strip()
            bound = re.fullmatch(r"\s*(\w+)\s*(<=?)\s*(\d+)\s*", text_of(condition)) if condition else None
            if bound and body is not None and start is not None:
                c, n = bound.group(1), int(bound.group(3)) + (bound.group(2) == "<=")
                zero = re.search(rf"\b{c}\s*=\s*0\b", text_of(start))
                if zero and n < 3 and re.search(rf"\[\s*{c}\s*\]", text_of(body)):
                    row = node.start_point[0]
                    found.append((numbers[row] if row < len(numbers) else row + 1, head, c, n))
        for child in node.children:
            walk(child)

    walk(parse(code).root_node)
    return found


def channel_loop_short(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """A channel measured as 0 (the others right) and a per-channel loop that stops
    before it: the loop's header, as a channel mistake."""
    out: list[Diagnosis] = []
    for d in found:
        factors = d.detail.get("factors")
        zero = [i for i, f in enumerate(factors or []) if abs(float(f)) < 1e-6]
        if d.code != "scale" or not isinstance(factors, list) or len(factors) != 3 or not zero:
            out.append(d)
            continue
        loops = [loop for loop in _channel_loops(pointers.text) if min(zero) >= loop[3]]
        if len(loops) != 1:
            out.append(d)
            continue
        line, head, c, n = loops[0]
        names = Text(" and ".join(CHANNELS[i].en for i in zero), "と".join(CHANNELS[i].ja for i in zero))
        which = f"{names.en} channels are" if len(zero) > 1 else f"{names.en} channel is"
        text = Text(
            f"The {which} always 0: the loop on line {line} ({head}) runs over channels "
            f"0 to {n - 1} only, so it never computes them. Make it run over all three "
            f"({c} < 3).",
            f"{names.ja}のチャンネルが常に 0 です。{line} 行目のループ（{head}）はチャンネル 0 から "
            f"{n - 1} までしか回らないので、{names.ja}のチャンネルを計算しません。3 つすべてを回して"
            f"ください（{c} < 3）。",
        )
        detail = {**d.detail, "kind": "channel_loop", "expressions": [expression(line, head)]}
        out.append(located("channel_mismatch", text, list(dict.fromkeys([line, *d.lines])), detail))
    return out
