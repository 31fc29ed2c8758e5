"""Similar submissions in a batch: what two students wrote, compared as tokens.

Each file is read as canonical statements (app.similarity_tokens: pygments' GLSL tokens,
comments cut, declared names made `V`, numbers by value, the terms of sums and the
factors of products sorted).  Pygments because it is the GLSL lexer the service already
keeps for highlighting and it tokenizes what does not compile; copydetect (its winnowing
over the same lexer) was the previous engine, but it fingerprints the file as one text,
so a swapped pair of statements or a reordered sum broke its k-grams, and its template
cut went by raw lines with their comments, so deleting the comments of a copy made its
declarations equal the template's and they were cut from one file and not the other.

What counts is the student's own code: a statement whose canonical form is one of the
template's is cut, whatever its comments, spacing and names, and so are the template's
k-grams.  A file's features are the k-grams of its remaining statements (a statement
shorter than k is one feature), never across statements, so swapping independent
statements changes nothing.  A pair's similarity is the smaller of the two coverages,
|A ∩ B| / max(|A|, |B|): a short answer inside a long one is not a copy of it.

Correct answers to this homework are short and alike, so beside each pair: the class's
median similarity (what two unrelated answers of this class share), the part of what the
pair shares that at most a few others of the class have, the comments both have that
the template does not, and whether both failed with the same diagnosis.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from scipy import sparse

from app.similarity_tokens import Shader, global_names, read_shader

K = 6  # words a feature holds: "idiff = V * kdiff" is five, a sum's term about six
# Under this many features of their own (about two statements) a file is left out: two
# students who changed the same line of the template are not a finding.
MIN_OWN_FEATURES = 12
# A shared feature is unusual when at most this share of the class (and at least the
# pair itself) has it.
RARE_SHARE = 0.05
MIN_COMMENT = 12  # characters: "// normal" is no evidence, a sentence is


@dataclass(frozen=True)
class Document:
    """One submission to compare: its id, file name, who sent it and its text."""

    id: str
    filename: str
    owner: str | None
    text: str
    name: str | None = None  # the student's name (Moodle's full name), when known
    mistake: str | None = None  # what its grade found wrong (a diagnosis), when it failed


@dataclass(frozen=True)
class SimilarPair:
    a: str
    b: str
    similarity: float  # three decimals, rounded down: 1.000 only for the same code
    file_a: str
    file_b: str
    participant_a: str | None = None  # the owners: a participant id or a student
    participant_b: str | None = None
    name_a: str | None = None
    name_b: str | None = None
    class_median: float = 0.0  # the class's usual similarity, to read this one against
    unusual: float = 0.0  # the share of what they share that few others have
    shared_comments: tuple[str, ...] = ()
    same_mistake: bool = False  # both failed, with the same diagnosis


@dataclass(frozen=True)
class _Own:
    document: Document
    features: frozenset[str]
    comments: frozenset[str]


def features(shader: Shader, template: Shader) -> frozenset[str]:
    """The k-grams of a file's own statements, less the template's statements and k-grams."""
    cut = set(template.statements)
    own = _grams(s for s in shader.statements if s not in cut)
    return own - _grams(template.statements)


def _grams(statements: Iterable[str]) -> frozenset[str]:
    found: set[str] = set()
    for statement in statements:
        words = statement.split()
        if len(words) <= K:
            found.add(statement)
        else:
            found.update(" ".join(words[i : i + K]) for i in range(len(words) - K + 1))
    return frozenset(found)


def _read(documents: Sequence[Document], template: str) -> list[_Own]:
    keep = global_names(template)
    base = read_shader(template, keep)
    template_comments = set(base.comments)
    owns = []
    for document in documents:
        shader = read_shader(document.text, keep)
        own = features(shader, base)
        if len(own) >= MIN_OWN_FEATURES:
            comments = frozenset(c for c in shader.comments if len(c) >= MIN_COMMENT) - template_comments
            owns.append(_Own(document, own, comments))
    return owns


def _matrix(owns: Sequence[_Own]) -> np.ndarray:
    """Every pair's similarity, files x files: one sparse product for the whole class."""
    vocabulary: dict[str, int] = {}
    rows, columns = [], []
    for row, own in enumerate(owns):
        for feature in own.features:
            rows.append(row)
            columns.append(vocabulary.setdefault(feature, len(vocabulary)))
    shape = (len(owns), len(vocabulary))
    x = sparse.csr_matrix((np.ones(len(rows), dtype=np.float32), (rows, columns)), shape=shape)
    shared = (x @ x.T).toarray()
    sizes = np.diag(shared).copy()
    similarity = shared / np.maximum(np.maximum.outer(sizes, sizes), 1.0)
    return similarity


def _three_decimals(value: float) -> float:
    return math.floor(value * 1000 + 1e-6) / 1000


def _pair(a: _Own, b: _Own, value: float, median: float, unusual: float) -> SimilarPair:
    first, second = a.document, b.document
    return SimilarPair(
        first.id, second.id, _three_decimals(value), first.filename, second.filename,
        first.owner, second.owner, first.name, second.name, _three_decimals(median),
        _three_decimals(unusual), tuple(sorted(a.comments & b.comments))[:5],
        first.mistake is not None and first.mistake == second.mistake,
    )  # fmt: skip


def similar_pairs(documents: Sequence[Document], template: str, threshold: float) -> list[SimilarPair]:
    """Pairs at or above `threshold`, most similar first; two files of one owner are no pair."""
    owns = _read(documents, template)
    if len(owns) < 2:
        return []
    similarity = _matrix(owns)
    first, second = _candidates(owns)
    if not len(first):
        return []
    values = similarity[first, second]
    median = float(np.median(values))
    rare = _rare_features(owns)
    pairs = []
    for k in np.nonzero(values + 1e-6 >= threshold)[0]:
        a, b = owns[first[k]], owns[second[k]]
        shared = a.features & b.features
        unusual = len(shared & rare) / len(shared) if shared else 0.0
        pairs.append(_pair(a, b, float(values[k]), median, unusual))
    pairs.sort(key=lambda p: (-p.similarity, p.file_a, p.file_b, p.a, p.b))
    return pairs


def _candidates(owns: Sequence[_Own]) -> tuple[np.ndarray, np.ndarray]:
    """Every pair of files (i < j) of two owners, as two index arrays: 45,000 for a class
    of 300, found by numpy rather than a Python loop."""
    codes: dict[str, int] = {}
    owner = np.array(
        [codes.setdefault(o.document.owner, len(codes)) if o.document.owner is not None else -1 - k
         for k, o in enumerate(owns)]
    )  # fmt: skip
    first, second = np.triu_indices(len(owns), 1)
    keep = owner[first] != owner[second]
    return first[keep], second[keep]


def _rare_features(owns: Sequence[_Own]) -> frozenset[str]:
    """The features at most RARE_SHARE of the class has (and never fewer than two files)."""
    limit = max(2, math.floor(RARE_SHARE * len(owns)))
    seen = Counter(feature for own in owns for feature in own.features)
    return frozenset(f for f, n in seen.items() if n <= limit)
