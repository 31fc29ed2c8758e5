"""Where a call is the mistake (issue 19): the helper is right, what is passed to it or
when it is called is not.

* the normal made at the call, wrong there: the attribute passed as it is
  (`irradiance(nv.xyz)` beside a right `n`), or its components passed in the wrong
  order (`irradiance(n.y, n.x, n.z)` for a helper taking x, y, z);
* the normal's matrix made wrong in a statement of its own (`mat3 nm =
  transpose(mat3(mg));` then `normalize(nm * nv.xyz)`): that statement;
* a helper that writes the output, called before the last terms are added to what it
  is passed (`shade(e); e += band2;`): the call."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_normals import made_from, normal_made
from grader.diagnosis.program_overwrite import explained, missing_coefficients
from grader.diagnosis.program_terms import expression, named_lines
from grader.report import Diagnosis
from grader.source.lines import expanded_rows
from grader.source.paths import functions_of
from grader.source.reading import Reading, Write
from grader.source.statements import Statement, statements
from grader.source.syntax import line_of, parse, text_of
from grader.text import Text

_NAME = re.compile(r"[A-Za-z_]\w*")
_CONSTRUCTORS = frozenset({"vec3", "vec4", "vec2", "normalize", "mat3", "mat4", "float"})
_PERMUTED = re.compile(r"\b(\w+)\s*\(\s*(\w+)\.([xyz])\s*,\s*\2\.([xyz])\s*,\s*\2\.([xyz])\s*\)")


def _moved(d: Diagnosis, line: int, text: str) -> Diagnosis:
    lines = list(dict.fromkeys([line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(line, text)]}
    return replace(d, line=line, lines=tuple(lines), detail=detail)


def _statement_on(reading: Reading, line: int) -> Write | None:
    return next(iter(reading.writes_on(line)), None)


def normal_at_call(d: Diagnosis, reading: Reading, pointers: Pointers) -> Diagnosis:
    """A normal finding on the call (or the matrix statement) that makes the normal wrong."""
    if d.code not in ("normal_vector", "normal_space"):
        return d
    normal = reading.normal
    kind = d.detail.get("kind")
    if kind == "axes_permuted":
        axes = "".join(str(a) for a in d.detail.get("axes", []))
        calls = [
            (s, m) for s in statements(pointers.text) for m in _PERMUTED.finditer(s.text)
            if m.group(1) not in _CONSTRUCTORS and "".join(m.group(3, 4, 5)) == axes
        ]  # fmt: skip
        if len(calls) == 1 and calls[0][0].line != d.line:
            return _moved(d, calls[0][0].line, calls[0][0].text)
        return d
    if normal is None:
        return d
    passed = normal.text.strip()
    inside = _made_in_helper(re.sub(r"^[A-Za-z_]\w*\s*=(?!=)\s*", "", passed), pointers.text)
    if inside is not None and inside.line != d.line:  # `eyeNormal(nv)`: the helper makes it wrong
        said = Text(
            f" The helper makes it on line {inside.line} ({inside.text}); the call on line {normal.line} "
            f"({normal.text.strip()}) passes the normal's attribute as it should.",
            f" ヘルパーが {inside.line} 行目（{inside.text}）でそれを作っています。{normal.line} 行目の"
            f"呼び出し（{normal.text.strip()}）は法線の属性を正しく渡しています。",
        )
        return _moved(d, inside.line, inside.text).with_text(d.text + said)
    if "=" not in passed and not _NAME.fullmatch(passed) and normal.line != d.line:
        at = _statement_on(reading, normal.line)
        return _moved(d, normal.line, at.text if at is not None else passed) if at or passed else d
    if kind == "wrong_transform":
        made = normal_made(reading) or normal
        matrices = [
            w for w in made_from(reading, made, 1)
            if re.search(rf"\b{re.escape(w.variable)}\s*\*", made.text) and re.search(r"\bm[gw]\b", w.text)
        ]  # fmt: skip
        if len(matrices) == 1 and matrices[0].line != d.line:
            return _moved(d, matrices[0].line, matrices[0].text)
    return d


def _made_in_helper(passed: str, text: str) -> Write | None:
    """The one return statement of a helper of the program that the normal is the call
    of, passing the attribute nv (`eyeNormal(nv)`, `toEye(nv.xyz)`): the helper's body
    makes the normal, not the call; None where something else is passed (then the call
    is what is wrong) or the helper's body is more than that return."""
    call = re.fullmatch(r"([A-Za-z_]\w*)\s*\((.*)\)", passed, re.S)
    if call is None or call.group(1) in _CONSTRUCTORS or not re.search(r"\bnv\b", call.group(2)):
        return None
    helper = functions_of(parse(text).root_node).get(call.group(1))
    body = helper.child_by_field_name("body") if helper is not None else None
    if body is None or len(body.named_children) != 1:  # one statement: the return makes it
        return None
    returns, pending = [], [body]
    while pending:
        node = pending.pop()
        if node.type == "return_statement":
            returns.append(node)
        pending.extend(node.named_children)
    if len(returns) != 1:
        return None
    written = text_of(returns[0]).rstrip(";").strip()
    return Write("", line_of(returns[0]), written)


def _output_writers(text: str, output: str) -> set[str]:
    """The helpers (not main) whose body writes the output."""
    code, _ = expanded_rows(text)
    found: set[str] = set()
    for node in parse(code).root_node.children:
        if node.type != "function_definition":
            continue
        declarator = node.child_by_field_name("declarator")
        name = declarator.child_by_field_name("declarator") if declarator is not None else None
        body = node.child_by_field_name("body")
        if name is None or body is None or text_of(name) == "main":
            continue
        if re.search(rf"(?<![\w.]){re.escape(output)}\s*(?:\.\w+\s*)?=(?!=)", text_of(body)):
            found.add(text_of(name))
    return found


def called_early(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """Terms measured missing, added to what a helper writing the output was passed,
    after the call: the call first."""
    missing = missing_coefficients(found)
    writers = _output_writers(pointers.text, pointers.output) if missing else set()
    if not writers:
        return found
    program = statements(pointers.text)
    hits: list[tuple[Statement, list[Statement]]] = []
    for s in program:
        for m in re.finditer(rf"\b({'|'.join(map(re.escape, sorted(writers)))})\s*\(([^()]*)\)", s.text):
            passed = set(_NAME.findall(m.group(2)))
            late = [
                t for t in program[s.index + 1 :]
                if t.function == s.function and t.variable in passed and t.operator in ("+=", "-=", "=")
            ]  # fmt: skip
            late_lines = {t.line for t in late}
            if late and {t.index for t in reading.terms if t.line in late_lines} & missing:
                hits.append((s, late))
    if len(hits) != 1:
        return found
    s, late = hits[0]
    at = named_lines([t.line for t in late])
    text = Text(
        f"'{s.text}' (line {s.line}) writes {pointers.output} before the terms on {at.en} are added "
        f"to what it is passed: the output never gets them (GLSL runs the statements in order). "
        "Call it after the last term.",
        f"'{s.text}'（{s.line} 行目）が、{at.ja}で項を足す前に {pointers.output} を書いています。"
        "出力にはその項が入りません（GLSL は文を順に実行します）。最後の項の後で呼んでください。",
    )
    detail = {
        **next((d.detail for d in found if d.code == "term_mismatch"), {}),
        "kind": "called_early",
        "coefficients": sorted(missing),
        "expressions": [expression(s.line, s.text)] + [expression(t.line, t.text) for t in late],
    }
    rest = [d for d in found if not (d.code == "term_mismatch" and explained(d, missing))]
    lines = list(dict.fromkeys([s.line, *(t.line for t in late)]))
    return [located("term_mismatch", text, lines, detail), *rest]
