"""Similar submissions in a batch: the same shader modulo comments, whitespace and names.

Fingerprints are copydetect's: pygments' GLSL lexer drops comments and whitespace and
turns every identifier into one letter, then winnowing keeps a robust sample of the
k-grams of what is left (Schleimer, Wilkerson and Aiken 2003).  Only the part a student
wrote counts: lines that are the template's own (after normalizing whitespace) are cut
before fingerprinting, and the template's fingerprints are copydetect's boilerplate, so a
template line with a renamed variable does not count either.

A pair's similarity is the smaller of its two coverages (copydetect's per-file
similarities: how much of each file's fingerprinted text the other file shares).  The
smaller one, so that a short submission inside a long one is not called a copy of it.
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations

import numpy as np
from copydetect import CodeFingerprint, compare_files

# copydetect's noise threshold is 25 characters of filtered code; GLSL filtered this way is
# dense ("V=V*V[8]*(V*V-V*V)"), so 25 characters are 12 to 20 tokens, a statement or so.
NOISE_CHARACTERS = 25
# Every k-gram is a fingerprint (window 1): shaders are short, so the sample is affordable.
GUARANTEE_CHARACTERS = 25
# Under this much fingerprinted text of their own (about three statements) a submission is
# left out: two students who changed the same one line of the template are not a finding.
MIN_OWN_CHARACTERS = 60
LANGUAGE = "glsl"


@dataclass(frozen=True)
class Document:
    """One submission to compare: its id, file name, who sent it and its text."""

    id: str
    filename: str
    owner: str | None
    text: str


@dataclass(frozen=True)
class SimilarPair:
    a: str
    b: str
    similarity: float
    file_a: str
    file_b: str


def _normalized(line: str) -> str:
    return " ".join(line.split())


def own_lines(text: str, template: str) -> str:
    """The text without the lines that are the template's (blank lines dropped too)."""
    shared = {_normalized(line) for line in template.splitlines()}
    kept = [line for line in text.splitlines() if _normalized(line) not in shared]
    return "\n".join(kept) + "\n"


def closed_comments(text: str) -> str:
    """The text with `*/` appended where a `/*` after the last `*/` may open a comment.

    pygments' GLSL lexer, on a `/*` with no `*/` after it, tries again from every later
    `/*`: 63 KB of `/*x` took it minutes (issue 24).  Closed at the end, the comment runs
    to the end in one scan, as the compiler reads it; a `/*` that was inside a `//`
    comment only gains two operator characters at the end, too few to fingerprint."""
    return text + "\n*/" if "/*" in text[text.rfind("*/") + 1 :] else text


def _fingerprint(text: str, boilerplate: np.ndarray | None) -> CodeFingerprint:
    text = closed_comments(text)
    return CodeFingerprint(
        "submission.vert",
        NOISE_CHARACTERS,
        GUARANTEE_CHARACTERS - NOISE_CHARACTERS + 1,
        boilerplate=boilerplate,
        language=LANGUAGE,
        fp=io.StringIO(text),
    )


def similarity(a: CodeFingerprint, b: CodeFingerprint) -> float:
    _overlap, (first, second), _slices = compare_files(a, b)
    return float(min(first, second))


def _cannot_reach(a: CodeFingerprint, b: CodeFingerprint, threshold: float) -> bool:
    """True when the pair is surely under `threshold`, without comparing it.

    A file's shared text is covered by its shared k-grams, each at most k characters long
    and each at most as often in the file as its most repeated k-gram, so it is at most
    k * shared * that.  Comparing costs about 0.2 ms a pair (copydetect's numpy on tiny
    arrays), 45 000 pairs in a class of 300; pairs that share a few k-grams stop here."""
    shared = len(a.hashes & b.hashes)
    if not shared:
        return True
    return any(
        NOISE_CHARACTERS * shared * _most_repeated(mine) < threshold * mine.token_coverage for mine in (a, b)
    )


def _most_repeated(fingerprint: CodeFingerprint) -> int:
    cached: int | None = getattr(fingerprint, "most_repeated", None)
    if cached is None:
        cached = max((len(v) for v in fingerprint.hash_idx.values()), default=1)
        fingerprint.most_repeated = cached
    return cached


def _grouped(documents: Sequence[Document], template: str) -> list[tuple[list[Document], CodeFingerprint]]:
    """Files with the same text after filtering (copies modulo comments, spaces and names)
    share one fingerprint: they are 1.0 to each other and compared with the rest once."""
    boilerplate = np.array(sorted(_fingerprint(template, None).hashes))
    groups: dict[str, tuple[list[Document], CodeFingerprint]] = {}
    for document in documents:
        fingerprint = _fingerprint(own_lines(document.text, template), boilerplate)
        if fingerprint.token_coverage < MIN_OWN_CHARACTERS:
            continue
        found = groups.setdefault(fingerprint.filtered_code, ([], fingerprint))
        found[0].append(document)
    return list(groups.values())


def _pairs_of(
    first: Sequence[Document], second: Sequence[Document] | None, value: float
) -> list[SimilarPair]:
    matches = combinations(first, 2) if second is None else ((a, b) for a in first for b in second)
    return [
        SimilarPair(a.id, b.id, round(value, 4), a.filename, b.filename)
        for a, b in matches
        if a.owner is None or a.owner != b.owner
    ]


def similar_pairs(documents: Sequence[Document], template: str, threshold: float) -> list[SimilarPair]:
    """Pairs at or above `threshold`, most similar first; two files of one owner are no pair."""
    groups = _grouped(documents, template)
    pairs = [pair for members, _print in groups for pair in _pairs_of(members, None, 1.0)]
    for (members_a, a), (members_b, b) in combinations(groups, 2):
        if _cannot_reach(a, b, threshold):
            continue
        value = similarity(a, b)
        if value >= threshold:
            pairs += _pairs_of(members_a, members_b, value)
    pairs.sort(key=lambda p: (-p.similarity, p.file_a, p.file_b))
    return pairs
