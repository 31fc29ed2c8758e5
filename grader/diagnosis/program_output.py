"""What the program does to the output on its way out (issue 19): a clamp at 1 written on
the output's path, and a test of the normal that changes the output on part of the
vertices (`if (n.z < 0.0) return vec3(0.0);`, a ternary, `step`, `max(dot(...), 0.0)`).

The measurement decides whether such a thing is the cause (the output is the right one
clipped at 1 everywhere it is graded; or it is right on part of the vertices and no single
model explains the rest); the parse tree says which statement does it."""

from __future__ import annotations

import re
from dataclasses import replace
from functools import lru_cache

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.reading import Reading
from grader.source.swizzles import identifiers
from grader.source.syntax import Node, parse, text_of
from grader.text import Text

_NAME = re.compile(r"[A-Za-z_]\w*")
_ONE = re.compile(r"^\s*(?:vec[34]\s*\(\s*)?1(?:\.0*)?f?\s*\)?\s*$")
_ZERO = re.compile(r"^\s*(?:vec[34]\s*\(\s*)?0?\.?0*f?\s*\)?\s*$")
_AGAINST_ONE = re.compile(r"[<>]=?\s*1(?:\.0*)?f?(?![\w.])|(?<![\w.])1(?:\.0*)?f?\s*[<>]")
_GATES = frozenset({"step", "smoothstep", "sign"})
# A share of the graded vertices right beside a share wrong: a test that changes part of them.
RIGHT_SHARE = (0.02, 0.98)


def output_path(reading: Reading) -> set[str]:
    """The variables and helpers whose values flow into the output."""
    found = {w.variable for w in reading.outputs}
    todo = [w.text for w in reading.outputs]
    while todo:
        for name in set(_NAME.findall(todo.pop())) - found:
            writes = [w for w in reading.writes if w.variable == name]
            if writes:
                found.add(name)
                todo += [w.text for w in writes]
    return found | {"main"}


@lru_cache(maxsize=16)
def _tree(text: str) -> tuple[Node, tuple[int, ...]]:
    code, line_map = expanded_rows(text)
    return parse(code).root_node, line_map


def _line(node: Node, line_map: tuple[int, ...]) -> int:
    row = int(node.start_point[0])
    return line_map[row] if row < len(line_map) else row + 1


def _of_types(root: Node, types: frozenset[str]) -> list[Node]:
    return [node for node in descendants(root) if node.type in types]


def _function(node: Node) -> str | None:
    parent = node.parent
    while parent is not None and parent.type != "function_definition":
        parent = parent.parent
    declarator = parent.child_by_field_name("declarator") if parent is not None else None
    name = declarator.child_by_field_name("declarator") if declarator is not None else None
    return text_of(name) if name is not None else None


def _arguments(call: Node) -> list[Node]:
    arguments = call.child_by_field_name("arguments")
    return list(arguments.named_children) if arguments is not None else []


def _callee(call: Node) -> str:
    function = call.child_by_field_name("function")
    return text_of(function) if function is not None else ""


def _first_row(node: Node) -> str:
    return text_of(node).split("\n", 1)[0].strip()


def _clips_at_one(node: Node) -> bool:
    """`min(c, vec3(1.0))`, `clamp(c, 0.0, 1.0)`, or a test against 1 (`if (c.r > 1.0) c.r = 1.0;`)."""
    if node.type == "call_expression":
        arguments = _arguments(node)
        return (
            _callee(node) in ("min", "clamp")
            and len(arguments) >= 2
            and bool(_ONE.match(text_of(arguments[-1])))
        )
    condition = node.child_by_field_name("condition")
    return condition is not None and _AGAINST_ONE.search(text_of(condition)) is not None


def clamp_located(d: Diagnosis, reading: Reading, text: str) -> Diagnosis:
    """A measured clamp at 1 on what clips at 1 on the output's path."""
    if d.code != "nonlinear" or d.detail.get("kind") not in ("clamp_one", "clamp_both"):
        return d
    root, line_map = _tree(text)
    path = output_path(reading)
    kinds = frozenset({"call_expression", "if_statement", "conditional_expression"})
    found = [
        (_line(node, line_map), _first_row(node))
        for node in _of_types(root, kinds)
        if _function(node) in path and _clips_at_one(node)
    ]
    found = list(dict.fromkeys(found))
    if not found or found[0][0] == d.line:
        return d
    lines = list(dict.fromkeys([n for n, _ in found] + list(d.lines)))
    detail = {**d.detail, "expressions": [expression(n, t) for n, t in found]}
    return replace(d, line=lines[0], lines=tuple(lines), detail=detail)


_AGAINST_ZERO = re.compile(r"[<>]=?\s*0?\.?0*f?\s*$|^\s*0?\.?0*f?\s*[<>]")


def _clips_at_zero(node: Node) -> bool:
    """`e.r > 0.0 ? e.r : 0.0`, `if (e.g < 0.0) e.g = 0.0;`: a test against 0 that gives 0."""
    condition = node.child_by_field_name("condition")
    test = text_of(condition).strip("() ") if condition is not None else ""
    if not re.search(r"\d", test) or _AGAINST_ZERO.search(test) is None:
        return False
    sides = [node.child_by_field_name(f) for f in ("consequence", "alternative")]
    given = [re.sub(r"^.*=(?!=)|;$", "", text_of(n)).strip() if n is not None else "" for n in sides]
    return any(_ZERO.match(g) for g in given if g)


def zero_clamp_located(d: Diagnosis, reading: Reading, text: str) -> Diagnosis:
    """A measured clamp at zero written as a test (a ternary, an `if`), not `max`: there."""
    if d.code != "clamped" or "max(" in reading.rows.get(d.line or 0, ""):
        return d
    root, line_map = _tree(text)
    path = output_path(reading)
    kinds = frozenset({"if_statement", "conditional_expression"})
    found = [
        (_line(node, line_map), _first_row(node))
        for node in _of_types(root, kinds)
        if _function(node) in path | {"main"} and _clips_at_zero(node)
    ]
    found = list(dict.fromkeys(found))
    if not found or found[0][0] == d.line:
        return d
    lines = list(dict.fromkeys([n for n, _ in found] + list(d.lines)))
    detail = {**d.detail, "expressions": [expression(n, t) for n, t in found]}
    where = "; ".join(f"line {n}: {t}" for n, t in found)
    said = Text(
        "The output is the expected irradiance clamped at zero. The assignment grades the formula itself, "
        "which is slightly negative for some environments and normals (the order-2 approximation rings): "
        f"remove the test that makes negative values 0 ({where}).",
        "出力が期待される放射照度を 0 で打ち切ったものになっています。課題は式そのものを採点します。"
        "2 次までの近似は環境と法線によってはわずかに負になります。負の値を 0 にしている判定を"
        f"取り除いてください（{where}）。",
    )
    return replace(d, line=lines[0], lines=tuple(lines), detail=detail).with_text(said)


def _normal_names(reading: Reading) -> set[str]:
    """The normal, the vectors it is made from, its components' variables, and pv's."""
    names = {w.variable for w in reading.normal_chain} | {v for t in reading.terms for v in t.vectors}
    if reading.normal is not None:
        names.add(reading.normal.variable)
    names.add("pv")
    for _ in range(2):
        for w in reading.writes:
            value = w.text.split("=", 1)[-1]
            component = re.fullmatch(r"\s*-?\s*(\w+)\s*\.\s*[xyzw]\s*;?\s*", value)
            if (component and set(_NAME.findall(value)) & names) or re.search(r"\bpv\b", value):
                names.add(w.variable)
    return names


def _what(node: Node, names: set[str]) -> Text | None:
    """What a test of the normal does to the value it is in; None where it tests no normal."""
    if node.type != "call_expression":
        condition = node.child_by_field_name("condition")
        if condition is None or not identifiers(condition) & names:
            return None
        test = text_of(condition).strip("() ")
        taken = node.child_by_field_name("consequence")
        if taken is not None and taken.type == "compound_statement" and taken.named_children:
            taken = taken.named_children[0]  # `{ E = vec3(0.0); }`: what it runs
        then = _first_row(taken) if taken is not None else ""
        return Text(f"where {test}, {then}", f"{test} のとき {then}")
    callee, arguments = _callee(node), _arguments(node)
    read = [a for a in arguments if identifiers(a) & names]
    if callee in _GATES and read:
        return Text(f"{callee}() is 0 or 1 by the normal", f"{callee}() は法線によって 0 か 1")
    if callee == "max" and read and any(_ZERO.match(text_of(a)) for a in arguments if a not in read):
        return Text("0 where what it reads of the normal is negative", "法線から読んだ値が負のところで 0")
    return None


def _tests(root: Node, names: set[str], path: set[str]) -> list[tuple[Node, Text]]:
    """The tests of the normal on the output's path, each with what it does."""
    kinds = frozenset({"if_statement", "conditional_expression", "call_expression"})
    found = [(node, _what(node, names)) for node in _of_types(root, kinds) if _function(node) in path]
    return [(node, what) for node, what in found if what is not None]


def _measured_part(share: object, factor: object) -> Text:
    if isinstance(factor, list):
        low, high = float(factor[0]), float(factor[1])
        return Text(
            f"The output is the expected one times a factor that changes from vertex to vertex (from "
            f"{low:.2f} to {high:.2f}).",
            f"出力は期待される値に頂点ごとに変わる係数（{low:.2f}〜{high:.2f}）を掛けたものです。",
        )
    part = float(share) if isinstance(share, float) else 0.0
    return Text(
        f"The output is right on {part:.0%} of the graded vertices and wrong on the rest, and no single "
        "mistake explains it.",
        f"出力は採点した頂点の {part:.0%} で正しく、残りで誤っています。単一の誤りでは説明できません。",
    )


def condition_on_normal(d: Diagnosis, reading: Reading, text: str) -> Diagnosis | None:
    """No single model, the output right on part of the vertices only, and the program
    testing the normal on the output's path: that test, said with what it does."""
    share, factor = d.detail.get("right_share"), d.detail.get("vertex_factor")
    partly = isinstance(share, float) and RIGHT_SHARE[0] <= share <= RIGHT_SHARE[1]
    if d.code != "wrong_output" or not (partly or isinstance(factor, list)):
        return None
    root, line_map = _tree(text)
    tests = _tests(root, _normal_names(reading), output_path(reading))
    if not tests:
        return None
    named = [(_line(node, line_map), _first_row(node), what) for node, what in tests][:4]
    where = Text(
        "; ".join(f"line {n}: {t} ({w.en})" for n, t, w in named),
        "; ".join(f"{n} 行目: {t}（{w.ja}）" for n, t, w in named),
    )
    several = len(named) > 1
    measured = _measured_part(share, factor)
    said = Text(
        f"{measured.en} The program tests the normal (or the position) on the output's path, which "
        f"changes the output on part of the vertices{': one of these is it' if several else ''}: {where.en}. "
        "The irradiance formula holds for every normal: compute it the same way everywhere, with no test.",
        f"{measured.ja}出力までの計算で法線（または位置）を判定していて、一部の頂点で出力が変わります"
        f"{'（次のどれか）' if several else ''}: "
        f"{where.ja}。放射照度の式はどの法線でも同じです。判定をせずに、どこでも同じ式で計算してください。",
    )
    detail = {**d.detail, "kind": "condition", "expressions": [expression(n, t) for n, t, _ in named]}
    return located("wrong_output", said, list(dict.fromkeys(n for n, _, _ in named)), detail)
