"""The result page's content from a stored report: verdict, the score's parts with their
frames, diagnoses on the student's lines, and the words for each state, in one language.

Everything here is plain data; the template only lays it out.  A report stored before a
field existed (no `score_parts`, no `lines`) still renders: what is missing is worked
out from what is there, or left out.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from markupsafe import Markup

from app.core.i18n import UI
from app.views.source_view import highlighted_lines

# The slide's nine polynomials, in the order of a term diagnosis's detail.measured and
# detail.expected (docs/grading.md, "What a diagnosis carries"): L20 is k3·z² − k5·1.
POLYNOMIALS = ("1", "y", "z", "x", "xy", "yz", "z²", "xz", "x²−y²")
COEFFICIENTS = ("L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22")
TERM_TOLERANCE = 0.02  # the diagnosis' own threshold for a term weight that differs
_SEVERITY_RANK = {"error": 3, "warning": 2, "info": 1}
# "Line 23, column 25: " / "23 行目 25 文字目: " at the start of a compiler message
_LOCATION = re.compile(r"^(?:Line (\d+)(?:, column \d+)?|(\d+) 行目(?: \d+ 文字目)?): ?")


def text(key: str, lang: str) -> str:
    entry = UI[key]
    return entry.get(lang, entry["en"])


@dataclass(frozen=True)
class Term:
    name: str
    weight: float
    differs: bool


@dataclass(frozen=True)
class Formula:
    """One coefficient's terms: the student's (measured) beside the slide's."""

    coefficient: str
    student: list[Term]
    slide: list[Term]


@dataclass
class DiagnosisItem:
    code: str
    severity: str
    severity_label: str
    location: str  # "23 行目 25 文字目" when the message began with it, else ""
    message: str
    lines: list[int]
    excerpt: str = ""
    formula: Formula | None = None


@dataclass(frozen=True)
class FrameCard:
    index: int
    label: str
    angle_deg: int
    max_error: float
    passed: bool
    hidden: bool
    has_images: bool


@dataclass
class ScorePart:
    key: str
    name: str
    points: float
    max_points: float
    frames: list[FrameCard] = field(default_factory=list)
    note: str = ""

    @property
    def full(self) -> bool:
        return self.points >= self.max_points - 1e-9


@dataclass(frozen=True)
class SourceLine:
    number: int
    html: Markup
    severity: str  # "", "error", "warning" or "info": the worst diagnosis on the line
    notes: tuple[str, ...]


@dataclass
class ResultView:
    verdict: str  # passed | failed | error
    status: str
    headline: str
    explanation: str
    score: float
    max_score: float
    parts: list[ScorePart]
    diagnoses: list[DiagnosisItem]
    source: list[SourceLine]
    course_frames: list[FrameCard]
    tolerance: float
    preview_missing: str  # why there is no animation ("" when there is one)


def verdict_of(report: dict[str, Any]) -> str:
    """passed / failed (graded, wrong) / error (never scored: it did not compile, link,
    load or finish)."""
    if report.get("status") != "graded":
        return "error"
    return "passed" if report.get("passed") else "failed"


def _message(d: dict[str, Any], lang: str) -> str:
    return str((d.get("message_ja") if lang == "ja" else d.get("message")) or d.get("message") or "")


def _legacy_formula(detail: dict[str, Any]) -> Formula | None:
    """One coefficient's measured and expected weights (reports before the transfer model)."""
    measured, expected, j = detail.get("measured"), detail.get("expected"), detail.get("coefficient")
    if not (isinstance(measured, list) and isinstance(expected, list) and isinstance(j, int)):
        return None
    if len(measured) != len(POLYNOMIALS) or len(expected) != len(POLYNOMIALS) or not 0 <= j < 9:
        return None
    student, slide = [], []
    for name, got, want in zip(POLYNOMIALS, measured, expected, strict=True):
        differs = abs(float(got) - float(want)) > TERM_TOLERANCE
        if abs(float(got)) > TERM_TOLERANCE:
            student.append(Term(name, float(got), differs))
        if abs(float(want)) > TERM_TOLERANCE:
            slide.append(Term(name, float(want), differs))
    return Formula(f"sh[{j}] ({COEFFICIENTS[j]})", student, slide)


def _term_name(entry: dict[str, Any]) -> str:
    name, term = str(entry.get("name", "")), str(entry.get("term", ""))
    channels = ""
    if entry.get("channel_in", "rgb") != "rgb" or entry.get("channel_out", "rgb") != "rgb":
        channels = f" [{entry.get('channel_in')}→{entry.get('channel_out')}]"
    return (name if term in ("", "1") else f"{name}·{term}") + channels


def _formula(detail: dict[str, Any]) -> Formula | None:
    """The student's reconstructed E(n) beside the slide's, term by term (docs/grading.md:
    `detail.formula.terms`, each `ok`, `wrong`, `missing` or `extra`)."""
    formula = detail.get("formula")
    terms = formula.get("terms") if isinstance(formula, dict) else None
    if not isinstance(terms, list):
        return _legacy_formula(detail)
    student, slide = [], []
    for entry in terms:
        if not isinstance(entry, dict):
            continue
        differs = entry.get("status", "ok") != "ok"
        name = _term_name(entry)
        theirs, ours = entry.get("student"), entry.get("slide")
        if isinstance(theirs, int | float) and abs(theirs) > TERM_TOLERANCE:
            student.append(Term(name, float(theirs), differs))
        if isinstance(ours, int | float) and abs(ours) > TERM_TOLERANCE:
            slide.append(Term(name, float(ours), differs))
    return Formula("E(n)", student, slide) if student or slide else None


def diagnosis_items(report: dict[str, Any], lang: str, line_count: int) -> list[DiagnosisItem]:
    items = []
    for d in report.get("diagnoses", []):
        message = _message(d, lang)
        location = ""
        match = _LOCATION.match(message)
        if match:  # the location is shown once: as the link to the line
            location, message = match.group(0).rstrip(": "), message[match.end() :]
        lines = sorted({n for n in [d.get("line"), *(d.get("lines") or [])] if isinstance(n, int)})
        lines = [n for n in lines if 1 <= n <= line_count]
        detail = d.get("detail") if isinstance(d.get("detail"), dict) else {}
        excerpt = detail.get("excerpt")
        severity = str(d.get("severity", "info"))
        items.append(
            DiagnosisItem(
                code=str(d.get("code", "")),
                severity=severity,
                severity_label=text(f"sev_{severity}", lang) if f"sev_{severity}" in UI else severity,
                location=location,
                message=message,
                lines=lines,
                excerpt=excerpt if isinstance(excerpt, str) else "",
                formula=_formula(detail),
            )
        )
    items.sort(key=lambda item: -_SEVERITY_RANK.get(item.severity, 0))
    shown: set[tuple[Term, ...]] = set()
    for item in items:  # every transfer-model diagnosis carries the whole formula: show it once
        if item.formula is not None:
            seen = tuple(item.formula.student + item.formula.slide)
            if seen in shown:
                item.formula = None
            shown.add(seen)
    return items


def source_lines(source: str, items: list[DiagnosisItem]) -> list[SourceLine]:
    marks: dict[int, list[DiagnosisItem]] = {}
    for item in items:
        for number in item.lines:
            marks.setdefault(number, []).append(item)
    out = []
    for number, html in enumerate(highlighted_lines(source), start=1):
        on_line = marks.get(number, [])
        worst = max(on_line, key=lambda i: _SEVERITY_RANK.get(i.severity, 0)).severity if on_line else ""
        out.append(SourceLine(number, html, worst, tuple(i.message for i in on_line)))
    return out


def frame_cards(report: dict[str, Any], lang: str) -> list[FrameCard]:
    cards, hidden_count = [], 0
    images = set(report.get("images") or [])
    graded = report.get("status") == "graded"
    for k, f in enumerate(report.get("frames", [])):
        hidden = bool(f.get("hidden"))
        if hidden:
            hidden_count += 1
            label = text("hidden_set", lang).format(n=hidden_count)
        else:
            label = str(f.get("set", ""))
        degrees = round(math.degrees(float(f.get("angle", 0.0)))) % 360
        has_images = not hidden and graded and (not images or f"student-{k}" in images)
        cards.append(
            FrameCard(
                k,
                label,
                degrees,
                float(f.get("max_abs_error", 0.0)),
                bool(f.get("passed")),
                hidden,
                has_images,
            )
        )
    return cards


_PART_NAMES = {
    "course_sets": ("Course coefficient sets", "授業の係数セット"),
    "hidden_sets": ("Hidden coefficient sets", "非公開の係数セット"),
    "positions": ("gl_Position = mc * pv", "gl_Position = mc * pv"),
}


def computed_score_parts(report: dict[str, Any]) -> list[dict[str, Any]]:
    """The rubric's parts for a report stored without `score_parts`: each part's weight
    times the fraction of its frames that pass, scaled so the parts add up to 100 (the
    engine's rule); the positions part is left out where that is what the score says."""
    config = report.get("engine", {}).get("config", {})
    rubric = config.get("rubric") or {"course_sets": 60.0, "hidden_sets": 30.0, "positions": 10.0}
    tolerance = float(config.get("position_tolerance", 1e-4))
    frames = report.get("frames", [])
    outcomes = {
        "course_sets": [bool(f.get("passed")) for f in frames if not f.get("hidden")],
        "hidden_sets": [bool(f.get("passed")) for f in frames if f.get("hidden")],
        "positions": [all(float(f.get("position_error", 0.0)) <= tolerance for f in frames)]
        if frames
        else [],
    }
    for with_positions in (True, False):
        keys = [k for k in outcomes if outcomes[k] and float(rubric.get(k, 0.0)) > 0]
        if not with_positions:
            keys = [k for k in keys if k != "positions"]
        possible = sum(float(rubric[k]) for k in keys)
        if not possible:
            return []
        parts: list[dict[str, Any]] = []
        for key in keys:
            share = 100.0 * float(rubric[key]) / possible
            earned = share * sum(outcomes[key]) / len(outcomes[key])
            en, ja = _PART_NAMES[key]
            parts.append(
                {
                    "key": key,
                    "name": en,
                    "name_ja": ja,
                    "points": round(earned, 2),
                    "max_points": round(share, 2),
                }
            )
        if abs(sum(float(p["points"]) for p in parts) - float(report.get("score", 0.0))) < 0.05:
            return parts
    return parts


def score_parts(report: dict[str, Any], cards: list[FrameCard], lang: str) -> list[ScorePart]:
    if report.get("status") != "graded":
        return []
    raw = report.get("score_parts") or computed_score_parts(report)
    frames = report.get("frames", [])
    parts = []
    for p in raw:
        key = str(p.get("key", ""))
        name = str((p.get("name_ja") if lang == "ja" else p.get("name")) or p.get("name") or key)
        part = ScorePart(key, name, float(p.get("points", 0.0)), float(p.get("max_points", 0.0)))
        if key == "course_sets":
            part.frames = [c for c in cards if not c.hidden]
        elif key == "hidden_sets":
            part.frames = [c for c in cards if c.hidden]
            part.note = text("hidden_note", lang)
        elif key == "positions" and frames:
            worst = max(float(f.get("position_error", 0.0)) for f in frames)
            part.note = text("positions_note", lang).format(error=f"{worst:.2g}")
        parts.append(part)
    return parts


def _limit(report: dict[str, Any]) -> float | None:
    for d in report.get("diagnoses", []):
        limit = (d.get("detail") or {}).get("limit_s")
        if isinstance(limit, int | float):
            return float(limit)
    limit = report.get("engine", {}).get("config", {}).get("timeout_s")
    return float(limit) if isinstance(limit, int | float) else None


def headline(report: dict[str, Any], lang: str) -> tuple[str, str]:
    """The verdict's words and one sentence on what that state means."""
    status = str(report.get("status", ""))
    if status == "graded":
        frames = report.get("frames", [])
        matched = sum(1 for f in frames if f.get("passed"))
        key = "passed" if report.get("passed") else "failed"
        return text(key, lang), text(f"{key}_explained", lang).format(matched=matched, total=len(frames))
    codes = {d.get("code") for d in report.get("diagnoses", [])}
    for code in ("driver_crash", "loop_limit", "output_not_written"):
        if code in codes and f"state_{code}" in UI:
            status = code
    if f"state_{status}" not in UI:
        status = "internal_error"
    limit = _limit(report)
    seconds = f"{limit:g}" if limit is not None else "?"
    words = (text(f"state_{status}", lang), text(f"status_{status}", lang))
    return words[0].format(seconds=seconds), words[1].format(seconds=seconds)


def build_view(report: dict[str, Any], source: str, lang: str) -> ResultView:
    line_count = len(source.split("\n"))
    items = diagnosis_items(report, lang, line_count)
    cards = frame_cards(report, lang)
    status = str(report.get("status", ""))
    title, explanation = headline(report, lang)
    config = report.get("engine", {}).get("config", {})
    missing = (
        ""
        if status == "graded"
        else text(f"no_preview_{status}" if f"no_preview_{status}" in UI else "no_preview_other", lang)
    )
    return ResultView(
        verdict=verdict_of(report),
        status=status,
        headline=title,
        explanation=explanation,
        score=float(report.get("score", 0.0)),
        max_score=float(report.get("max_score", 100.0)),
        parts=score_parts(report, cards, lang),
        diagnoses=items,
        source=source_lines(source, items),
        course_frames=[c for c in cards if c.has_images],
        tolerance=float(config.get("tolerance", 1e-3)),
        preview_missing=missing,
    )
