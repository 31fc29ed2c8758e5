"""A light term computed into a variable and combined with the irradiance where the
output is written: the combining statement is where the fix goes.

`vec3 lambert = max(dot(n, l), 0.0) * kdiff * ldiff;` is right as the point light's
term; the mistake is `idiff = lambert + kdiff * E;` (or `mix(lambert, kdiff * e, 0.5)`),
which puts it in the output; so for the point light's cosine multiplied in (`float c =
max(dot(n, l), 0.0);` then `idiff = c * kdiff * e;`).  The measurement points at the
`dot` call first; where that call's statement only makes a variable other than the
output, and a later listed line writes the output from that variable, that line goes
first (heldout7's ng46, heldout4's ng44)."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.reading import Reading
from grader.text import Text

_LIGHT_KINDS = frozenset({"lambert"})


def light_term_used(d: Diagnosis, reading: Reading, output: str) -> Diagnosis:
    """The extra light term on the statement that adds it to the output."""
    light = d.code == "point_light_term" or (d.code == "extra_term" and d.detail.get("kind") in _LIGHT_KINDS)
    if not light or d.line is None:
        return d
    made = [w for w in reading.writes_on(d.line) if w.variable != output]
    if len(made) != 1 or any(w.variable == output for w in reading.writes_on(d.line)):
        return d
    name = made[0].variable
    if sum(1 for w in reading.writes if w.variable == name) != 1:
        return d  # `e *= max(dot(n, l), 0.0)`: the irradiance itself changed there, not a term made apart
    using = [
        w for n in d.lines if n != d.line for w in reading.writes_on(n)
        if w.variable == output and re.search(rf"(?<![\w.]){re.escape(name)}\b", w.text)
    ]  # fmt: skip
    if not using:
        return d
    use = using[0]
    lines = (use.line, *(n for n in d.lines if n != use.line))
    named = [expression(use.line, use.text), expression(made[0].line, made[0].text)]
    said = Text(
        f" Line {use.line} ({use.text}) puts it in the output: '{name}' (line {made[0].line}) is the point "
        "light's term. Write the output from the irradiance alone.",
        f" {use.line} 行目（{use.text}）でそれが出力に入っています。'{name}'（{made[0].line} 行目）は"
        "点光源の項です。出力は放射照度だけから書いてください。",
    )
    moved = replace(d, line=use.line, lines=lines, detail={**d.detail, "expressions": named})
    return moved.with_text(d.text + said)
