"""A constant off where a struct's constructor sets it: the constructor's line.

`const Weights W = Weights(0.429043, 0.743125, 0.511664, 0.886227, 0.247708);` with the
fields declared k1, k2, k3, k4, k5 puts k3's value in W.k2 and k2's in W.k3: the terms
`2.0 * W.k2 * (...)` are right as written, the constructor's arguments are in another
order than the fields (heldout7's ng63).  Where a measured "k is f times" finding's terms
read one field of one struct variable, and the argument the constructor passes for that
field is the measured value, the constructor is the main line, said by field and
position, with the slide's value's own position where another argument holds it; a
second finding on another field of the same constructor is folded in."""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grader.diagnosis.program_terms import SLIDE_CONSTANTS, expression
from grader.report import Diagnosis
from grader.source.number_macros import fold, top_level_parts
from grader.source.reading import Reading
from grader.text import Text

_STRUCT = re.compile(r"\bstruct\s+([A-Za-z_]\w*)\s*\{([^{}]*)\}")
_MATCH = 1e-4


@dataclass(frozen=True)
class Built:
    variable: str
    line: int
    text: str  # the constructor as written
    fields: dict[str, float | None]  # each field, in order, with the argument's value


def _fields(body: str) -> list[str]:
    names: list[str] = []
    for declaration in body.split(";"):
        parts = declaration.split()
        if len(parts) >= 2:
            names += [n.strip() for n in " ".join(parts[1:]).split(",") if n.strip()]
    return names


def _value(text: str, reading: Reading) -> float | None:
    for name, constant in reading.constants.items():
        if constant.value is not None:
            text = re.sub(rf"(?<![\w.]){re.escape(name)}\b", f"({constant.value!r})", text)
    folded = fold(text.strip())
    return None if folded is None else folded[0]


def built(source: str, reading: Reading) -> list[Built]:
    """The struct variables made by one constructor of the struct's fields."""
    found: list[Built] = []
    source = re.sub(r"/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group(0)), source, flags=re.S)
    source = re.sub(r"//[^\n]*", "", source)
    for struct in _STRUCT.finditer(source):
        name, fields = struct.group(1), _fields(struct.group(2))
        made = re.compile(rf"\b{name}\s+([A-Za-z_]\w*)\s*=\s*({name}\s*\(([^;]*)\))\s*;")
        for match in made.finditer(source):
            arguments = top_level_parts(match.group(3))
            if len(arguments) != len(fields):
                continue
            line = source.count("\n", 0, match.start(2)) + 1
            values = {f: _value(a, reading) for f, a in zip(fields, arguments, strict=True)}
            found.append(Built(match.group(1), line, " ".join(match.group(2).split()), values))
    return found


def _fields_used(d: Diagnosis, reading: Reading, made: Built) -> set[str]:
    """The fields of the struct variable read on the lines of the finding's terms."""
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    lines = {t.line for k in coefficients for t in reading.terms_of(k)}
    field = re.compile(rf"\b{re.escape(made.variable)}\s*\.\s*(\w+)")
    return {f for n in lines for f in field.findall(reading.rows.get(n, "")) if f in made.fields}


_CONSTANT_OF = {0: ("k4",), 1: ("k2",), 2: ("k2",), 3: ("k2",), 4: ("k1",), 5: ("k1",), 6: ("k3", "k5"),
                7: ("k1",), 8: ("k1",)}  # fmt: skip


def _measured(d: Diagnosis) -> list[tuple[str, float]]:
    """The slide constants the finding measures off, each with its measured value: "k is
    f times", or a term f times the slide's (the constant written in it)."""
    name, factor, kind = d.detail.get("constant"), d.detail.get("factor"), d.detail.get("kind")
    if not isinstance(factor, float) or d.code != "term_mismatch":
        return []
    if kind == "constant" and name in SLIDE_CONSTANTS:
        return [(str(name), SLIDE_CONSTANTS[str(name)] * factor)]
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if kind != "factor" or len(coefficients) != 1:
        return []
    return [(k, SLIDE_CONSTANTS[k] * factor) for k in _CONSTANT_OF.get(coefficients[0], ())]


def _explaining(d: Diagnosis, reading: Reading, made: Built) -> tuple[str, str, float] | None:
    """(field, slide name, measured value): the one field read on the finding's lines
    whose argument is the measured value."""
    found = [
        (f, name, value) for f in _fields_used(d, reading, made) for name, value in _measured(d)
        if (v := made.fields.get(f)) is not None and abs(v - value) <= _MATCH * abs(value)
    ]  # fmt: skip
    return found[0] if len(found) == 1 else None


def _said(made: Built, field: str, name: str, value: float) -> Text:
    order = list(made.fields)
    position = order.index(field) + 1
    slide = SLIDE_CONSTANTS[name]
    holder = next(
        (f for f, v in made.fields.items() if v is not None and abs(v - slide) <= _MATCH * slide), None
    )
    where = Text("", "")
    if holder is not None and holder != field:
        where = Text(
            f" The slide's {name} ({slide:.6g}) is argument {order.index(holder) + 1}, for field {holder}.",
            f" スライドの {name}（{slide:.6g}）は {order.index(holder) + 1} 番目の引数で、"
            f"フィールド {holder} に入ります。",
        )
    fields = ", ".join(order)
    return Text(
        f"{made.variable}.{field} is {value:.6g} instead of {slide:.6g} (the slide's {name}): "
        f"line {made.line} ({made.text}) sets it by argument {position}, and the arguments go to the "
        f"fields in their declared order ({fields}).{where.en} Write the arguments in the order of the "
        "fields.",
        f"{made.variable}.{field} が {slide:.6g}（スライドの {name}）ではなく {value:.6g} です: "
        f"{made.line} 行目（{made.text}）の {position} 番目の引数で設定され、引数は宣言された"
        f"フィールドの順（{fields}）に"
        f"入ります。{where.ja}フィールドの順に引数を書いてください。",
    )


def struct_constant(found: list[Diagnosis], reading: Reading, source: str) -> list[Diagnosis]:
    """The first "k is f times" finding explained by a constructor's argument, on it."""
    if "struct" not in source:
        return found
    makes = built(source, reading)
    for i, d in enumerate(found):
        for made in makes:
            explained = _explaining(d, reading, made)
            if explained is None:
                continue
            field, name, value = explained
            lines = (made.line, *(n for n in d.lines if n != made.line))
            detail = {
                **d.detail,
                "kind": "struct_argument",
                "expressions": [expression(made.line, made.text)],
            }
            moved = replace(d, line=made.line, lines=lines, detail=detail).with_text(
                _said(made, field, name, value)
            )
            rest = [e for e in found[i + 1 :] if not _same_constructor(e, reading, made)]
            return [*found[:i], moved, *rest]
    return found


def _same_constructor(d: Diagnosis, reading: Reading, made: Built) -> bool:
    """A term finding on another field this constructor sets off from the slide's."""
    if d.code != "term_mismatch":
        return False
    for field in _fields_used(d, reading, made):
        value = made.fields.get(field)
        named = re.fullmatch(r"[kKcC]_?([1-5])", field)
        slide = SLIDE_CONSTANTS.get(f"k{named.group(1)}") if named is not None else None
        if value is not None and slide is not None and abs(value - slide) > _MATCH * slide:
            return True
    return False
