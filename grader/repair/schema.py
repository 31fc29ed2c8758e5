"""Every mutant in one program (a mutant schema): each edited node's text becomes

    (gl_InstanceID == K ? edited : ... original)

so instance 0 runs the student's program unchanged and instance K runs mutant K alone.
An edit's own text is the node's original text changed once (only one mutant is live in
an instance), so the program grows with the number of edits, not with their nesting."""

from __future__ import annotations

from dataclasses import dataclass

from grader.repair.definitions import definitions, global_rewrite, without_const
from grader.repair.edits import Edit, Site
from grader.repair.sites import mutation_sites

SELECTOR = "gl_InstanceID"


@dataclass(frozen=True)
class Mutant:
    number: int  # its instance: 1, 2, ...
    line: int
    edit: Edit
    written: str = ""  # the expression the edit is in (`Site.written`)


@dataclass(frozen=True)
class Schema:
    text: str
    mutants: tuple[Mutant, ...]


def build_schema(text: str, sites: list[Site] | None = None, limit: int | None = None) -> Schema | None:
    """The program with every site's edits behind the instance number; None when it holds
    no site or more than `limit` mutants."""
    sites = mutation_sites(text) if sites is None else sites
    total = (
        sum(1 for s in sites for e in s.edits if not e.pair)
        + sum(1 for s in sites for e in s.edits if e.pair) // 2
    )
    if not sites or (limit is not None and total > limit):
        return None
    data = text.encode("utf-8")
    numbered: list[tuple[Site, list[Mutant]]] = []
    listed: list[Mutant] = []
    halves: dict[str, Mutant] = {}  # an exchange's first half, by its pair
    for site in sites:
        made = []
        for edit in site.edits:
            first = halves.get(edit.pair) if edit.pair else None
            mutant = Mutant(first.number if first else len(listed) + 1, site.line, edit, site.written)
            if first is None:
                listed.append(mutant)
                if edit.pair:
                    halves[edit.pair] = mutant
            made.append(mutant)
        numbered.append((site, made))
    ordered = sorted(numbered, key=lambda pair: (pair[0].start, -pair[0].end))
    return Schema(_rewritten(text, data, ordered), tuple(listed))


def _rewritten(text: str, data: bytes, ordered: list[tuple[Site, list[Mutant]]]) -> str:
    """The schema's text: the sites rendered, each hoisted global declared without its
    initializer and assigned at the start of `main`, each edited `const` local without
    `const` (`grader.repair.definitions`)."""
    plan = definitions(text)
    cuts: list[tuple[int, int, str]] = []
    assignments: list[str] = []
    for declaration in plan.unconst:
        cuts += without_const(declaration)
    for declaration in plan.hoisted:
        ranges, values = global_rewrite(declaration)
        cuts += ranges
        for name, value in values:
            assignments.append(f" {name} = {_render(data, ordered, value.start_byte, value.end_byte, 0)[0]};")
    if assignments and plan.main is not None:
        cuts.append((plan.main.start_byte + 1, plan.main.start_byte + 1, "".join(assignments)))
    out: list[str] = []
    cursor = 0
    for start, end, replacement in sorted(cuts):
        out += [_render(data, ordered, cursor, start, 0)[0], replacement]
        cursor = end
    out.append(_render(data, ordered, cursor, len(data), 0)[0])
    return "".join(out)


def _render(
    data: bytes, sites: list[tuple[Site, list[Mutant]]], start: int, end: int, at: int
) -> tuple[str, int]:
    """The text of data[start:end] with the sites from `at` on that lie inside it
    rendered; returns it and the first site not inside."""
    out: list[str] = []
    cursor = start
    while at < len(sites) and sites[at][0].start < end:
        site, made = sites[at]
        if site.start < cursor or site.end > end:  # overlapping without nesting: left as is
            at += 1
            continue
        out.append(data[cursor : site.start].decode("utf-8", errors="replace"))
        inner, at = _render(data, sites, site.start, site.end, at + 1)
        out.append(_choice(made, inner))
        cursor = site.end
    out.append(data[cursor:end].decode("utf-8", errors="replace"))
    return "".join(out), at


def _choice(made: list[Mutant], original: str) -> str:
    text = f"({original})"
    for mutant in reversed(made):
        text = f"({SELECTOR} == {mutant.number} ? {mutant.edit.text} : {text})"
    return text
