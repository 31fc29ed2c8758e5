"""The error tree drawn in grader/errors.py's docstring is the class tree in the code."""

from __future__ import annotations

import re

import grader
import grader.errors


def _drawn_tree() -> dict[str, str | None]:
    """name -> parent, read off the docstring's box drawing by indentation."""
    parents: dict[str, str | None] = {}
    stack: list[tuple[int, str]] = []
    for line in (grader.errors.__doc__ or "").splitlines():
        # A class is a capitalised name after the indent and the box drawing, then two
        # spaces or the line's end; prose starts at the margin, descriptions lower-case.
        match = re.match(r"^(\s+[│├└─ ]*)([A-Z][A-Za-z]+)(?:\s{2,}|$)", line)
        if match is None:
            continue
        depth = len(match.group(1))
        while stack and stack[-1][0] >= depth:
            stack.pop()
        parents[match.group(2)] = stack[-1][1] if stack else None
        stack.append((depth, match.group(2)))
    return parents


def test_the_docstring_tree_is_the_class_tree() -> None:
    drawn = _drawn_tree()
    assert "GraderError" in drawn and drawn["GraderError"] is None
    for name, parent in drawn.items():
        cls = getattr(grader, name)
        assert cls.__mro__[1].__name__ == (parent or "Exception"), name


def test_every_engine_exception_is_in_the_tree_and_exported() -> None:
    exported = {n for n in grader.__all__ if isinstance(getattr(grader, n), type)}
    errors = {n for n in exported if issubclass(getattr(grader, n), BaseException)}
    assert errors == set(_drawn_tree())
    assert all(issubclass(getattr(grader, n), grader.GraderError) for n in errors)
