"""More places a basis polynomial is written before the term reads it, for
`grader.diagnosis.program_basis`: a component of a `vec3(...)` of products (`cross.y`
of `vec3 cross = vec3(n.x * n.y, n.x * n.y, n.x * n.z)`), a struct's field set to a
product (`b.yz = n.x * n.y;` in a helper filling a basis struct), and a function-like
macro numbered as the coefficient or named as a product (`#define P5(v) ((v).x *
(v).y)`).  Each place comes with the coefficient its name says, if any; the caller
evaluates the polynomial and keeps only a place that gives the measured one, and one
named for another product only where it does not hold that product (else the place is
right and the use is the typo)."""

from __future__ import annotations

import re

from grader.source.number_macros import top_level_parts
from grader.source.reading import Reading

# (line, text as on its line, polynomial, the coefficient its name says or None)
Place = tuple[int, str, str, int | None]

_COMPONENT = {"x": 0, "y": 1, "z": 2, "r": 0, "g": 1, "b": 2}
_FUNCTION_MACRO = re.compile(r"^\s*#\s*define\s+([A-Za-z_]\w*)\(\s*([A-Za-z_]\w*)\s*\)\s+(.+?)\s*(?://.*)?$")
_NUMBERED = re.compile(r"^[A-Za-z]+_?(\d)$")
_PRODUCT = re.compile(r"^(?:Y_?|N_?)?([xyz])_?([xyz]|2)$", re.IGNORECASE)
_PRODUCT_INDEX = {"xy": 4, "yz": 5, "zz": 6, "xz": 7}


def _term_texts(k: int, reading: Reading) -> list[str]:
    return [t.text for t in reading.terms_of(k)]


def component_places(k: int, reading: Reading) -> list[Place]:
    """`v.c` in the coefficient's term, v made by `vec3(a, b, c)`: the picked argument."""
    found: list[Place] = []
    for text in _term_texts(k, reading):
        for name, letter in re.findall(r"\b([A-Za-z_]\w*)\s*\.\s*([xyzrgb])\b", text):
            defined = reading.definitions.get(name)
            made = (
                re.fullmatch(r"\s*\w+\s*=\s*vec3\s*\((.*)\)\s*", defined.text, re.DOTALL) if defined else None
            )
            parts = top_level_parts(made.group(1)) if made else []
            alone = len(
                re.findall(rf"\b{re.escape(name)}\s*\.\s*{letter}\b", " ".join(reading.rows.values()))
            )
            if defined is not None and len(parts) == 3 and alone == 1:  # picked by this term only
                row = defined.text.split("\n", 1)[0].strip()
                found.append((defined.line, row, parts[_COMPONENT[letter]], None))
    return found


def field_places(k: int, reading: Reading, source: str) -> list[Place]:
    """`s.f` in the coefficient's term, the field set once in the program (`b.f = ...;`)."""
    found: list[Place] = []
    rows = source.split("\n")
    for text in _term_texts(k, reading):
        for field in dict.fromkeys(re.findall(r"\b[A-Za-z_]\w*\s*\.\s*([A-Za-z_]\w*)\b", text)):
            pattern = re.compile(rf"\b[A-Za-z_]\w*\s*\.\s*{re.escape(field)}\s*=(?!=)\s*([^;]+);")
            sets = [
                (n, m) for n, row in enumerate(rows, start=1) for m in pattern.finditer(row.split("//")[0])
            ]
            if len(sets) == 1:
                number, match = sets[0]
                found.append((number, match.group(0).strip(), match.group(1), said_index(field)))
    return found


def function_macro_places(k: int, reading: Reading, source: str) -> list[Place]:
    """A one-parameter macro called on the coefficient's term line, numbered as the
    coefficient (`P5(n)`) or named as a product (`XY(n)`), its body with the parameter
    as a vector (`(v).x` read as a component)."""
    rows = source.split("\n")
    used = " ".join(rows[t.line - 1] for t in reading.terms_of(k) if 0 < t.line <= len(rows))
    found: list[Place] = []
    for number, row in enumerate(rows, start=1):
        match = _FUNCTION_MACRO.match(row)
        if match is None or not re.search(rf"\b{re.escape(match.group(1))}\s*\(", used):
            continue
        meant = said_index(match.group(1))
        if meant is not None:
            bare = re.sub(r"\(\s*([A-Za-z_]\w*)\s*\)", r"\1", match.group(3))
            found.append((number, row.split("//", 1)[0].strip(), bare, meant))
    return found


def said_index(name: str) -> int | None:
    """The basis slot a name says: numbered (`P5`, `y_4`) or a product (`XY`, `yz`, `z2`)."""
    product = _PRODUCT.match(name)
    if product is not None:
        second = product.group(1) if product.group(2) == "2" else product.group(2)
        return _PRODUCT_INDEX.get("".join(sorted(product.group(1).lower() + second.lower())))
    numbered = _NUMBERED.match(name)
    return int(numbered.group(1)) if numbered else None
