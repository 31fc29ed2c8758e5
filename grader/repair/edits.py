"""What a repair tries: an edit, and the node (site) it edits."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Edit:
    """One mutant: `text` in place of the node's text."""

    text: str
    said: str  # what was changed, e.g. "x -> y"
    pair: str = ""  # an exchange's two halves share it (`grader.repair.pairs`)
    replaced: str = ""  # the name a name edit replaces
    defines: str = ""  # the names (a,b) whose whole values (literals) the edit replaces where defined
    retyped: bool = False  # of another type than the node (an int division made float): may not link


@dataclass(frozen=True)
class Site:
    start: int  # byte range of the node edited
    end: int
    line: int  # 1-based
    edits: tuple[Edit, ...]
    written: str = ""  # the expression it is part of, as written from its line on
