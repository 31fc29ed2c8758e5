"""The result page's content from a stored report: verdict, the score's parts with their
frames, diagnoses on the student's lines, and the words for each state, in one language.

Everything here is plain data; the template only lays it out.  It reads the engine's
typed report (`grader.GradeReport`, as `exports.public.public_report` shows it); a report
stored before a field existed (no `score_parts`, no `lines`) still renders: the engine
works out its score's parts (`grader.score_parts_of`), the rest is left out.  Hidden
sets' frames show pass or fail only: their errors are never read here.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from markupsafe import Markup

from app.exports.release import Hold, holding, withheld
from app.views.i18n import UI
from app.views.source_view import PlainReason, highlighted
from grader import (
    DEFAULT_TOLERANCE,
    FrameResult,
    GradeReport,
    picture_name,
    preview_frames,
    public_frames,
    score_parts_of,
)

# The slide's nine polynomials, in the order of a term diagnosis's detail.measured and
# detail.expected (docs/grading.md, "What a diagnosis carries"): L20 is k3·z² − k5·1.
POLYNOMIALS = ("1", "y", "z", "x", "xy", "yz", "z²", "xz", "x²−y²")
COEFFICIENTS = ("L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22")
TERM_TOLERANCE = 0.02  # the diagnosis' own threshold for a term weight that differs
_SEVERITY_RANK = {"error": 3, "warning": 2, "info": 1}
# "Line 23, column 25: " / "23 行目 25 文字目: " at the start of a compiler message
_LOCATION = re.compile(r"^(?:Line (\d+)(?:, column \d+)?|(\d+) 行目(?: \d+ 文字目)?): ?")


def text(key: str, lang: str) -> str:
    return UI.text(key, lang)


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
    far_side: str = ""  # where the largest error lies when these pictures do not show it
    far_short: str = ""  # the same on a card, in few words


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
    source_plain: PlainReason = ""  # why the source is not highlighted ("" when it is)
    # Before the hidden sets' release: when they are shown (ISO with its zone, and as a
    # page without script shows it); "" once released.
    release_iso: str = ""
    release_shown: str = ""
    # The animation's frames, one set a second, in its order (its first is the poster)
    preview_cards: list[FrameCard] = field(default_factory=list)


def verdict_of(report: GradeReport) -> str:
    """passed / failed (graded, wrong) / error (never scored: it did not compile, link,
    load or finish)."""
    if report.status != "graded":
        return "error"
    return "passed" if report.passed else "failed"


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
    if term in ("", "1"):
        return name + channels
    grouped = f"({term})" if any(sign in term[1:] for sign in "+-−") else term  # L22·(x²−y²)
    return f"{name}·{grouped}" + channels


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


def diagnosis_items(report: GradeReport, lang: str, line_count: int) -> list[DiagnosisItem]:
    items = []
    for d in report.diagnoses:
        message = d.text.in_language(lang)
        location = ""
        match = _LOCATION.match(message)
        if match:  # the location is shown once: as the link to the line
            location, message = match.group(0).rstrip(": "), message[match.end() :]
        lines = sorted({n for n in [d.line, *d.lines] if isinstance(n, int)})
        lines = [n for n in lines if 1 <= n <= line_count]
        detail = d.detail
        excerpt = detail.get("excerpt")
        severity = d.severity
        items.append(
            DiagnosisItem(
                code=d.code,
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


def source_lines(source: str, items: list[DiagnosisItem]) -> tuple[list[SourceLine], PlainReason]:
    """The lines with their marks, and why they are plain text ("" when highlighted)."""
    shown = highlighted(source)
    marks: dict[int, list[DiagnosisItem]] = {}
    for item in items:
        for number in item.lines:
            marks.setdefault(number, []).append(item)
    out = []
    for number, html in enumerate(shown.lines, start=1):
        on_line = marks.get(number, [])
        worst = max(on_line, key=lambda i: _SEVERITY_RANK.get(i.severity, 0)).severity if on_line else ""
        out.append(SourceLine(number, html, worst, tuple(i.message for i in on_line)))
    return out, shown.plain


def frame_cards(report: GradeReport, lang: str) -> list[FrameCard]:
    cards, hidden_count = [], 0
    images = set(report.images)
    graded = report.status == "graded"
    for k, f in enumerate(public_frames(report)):  # a hidden frame: pass or fail only
        if f.hidden:
            hidden_count += 1
            label = text("hidden_set", lang).format(n=hidden_count)
        else:
            label = f.set
        degrees = round(math.degrees(f.angle)) % 360
        has_images = not f.hidden and graded and (not images or picture_name("student", k) in images)
        if isinstance(f, FrameResult):
            error = f.max_abs_error
            far = _far_side(f.worst_in_view, f.worst_turn, error, degrees, lang)
        else:  # a hidden frame: pass or fail only
            error, far = 0.0, ("", "")
        cards.append(FrameCard(k, label, degrees, error, f.passed, f.hidden, has_images, *far))
    return cards


def _far_side(
    in_view: bool | None, turn: float | None, error: float, degrees: int, lang: str
) -> tuple[str, str]:
    """The sentence (and a card's few words) on a failed frame whose largest error faces
    away from the camera (the pictures show only the side facing it): where it is, and
    the turn that shows it; ("", "") otherwise."""
    if in_view is not False or turn is None:
        return "", ""
    turned = round(math.degrees(turn)) % 360
    said = text("far_side", lang).format(error=f"{error:.3g}", angle=degrees, turn=turned)
    return said, text("far_side_short", lang).format(turn=turned)


def score_parts(report: GradeReport, cards: list[FrameCard], lang: str) -> list[ScorePart]:
    if report.status != "graded":
        return []
    parts = []
    for p in score_parts_of(report):
        part = ScorePart(p.key, p.text.in_language(lang) or p.key, p.points, p.max_points)
        if p.key == "course_sets":
            part.frames = [c for c in cards if not c.hidden]
        elif p.key == "hidden_sets":
            part.frames = [c for c in cards if c.hidden]
            part.note = text("hidden_note", lang)
        elif p.key == "positions" and report.frames:
            # the course frames' worst (a hidden set's error is not shown)
            worst = max((f.position_error for f in report.frames if not f.hidden), default=0.0)
            part.note = text("positions_note", lang).format(error=f"{worst:.2g}")
        parts.append(part)
    return parts


def _engine_config(report: GradeReport) -> dict[str, Any]:
    config = report.engine.get("config")
    return config if isinstance(config, dict) else {}


def _limit(report: GradeReport) -> float | None:
    for d in report.diagnoses:
        limit = d.detail.get("limit_s")
        if isinstance(limit, int | float):
            return float(limit)
    limit = _engine_config(report).get("timeout_s")
    return float(limit) if isinstance(limit, int | float) else None


def headline(report: GradeReport, lang: str) -> tuple[str, str]:
    """The verdict's words and one sentence on what that state means."""
    status: str = report.status
    if status == "graded":
        matched = sum(1 for f in report.frames if f.passed)
        key = "passed" if report.passed else "failed"
        if not report.passed and report.frames and matched == len(report.frames):
            key = "failed_all_frames"  # never "NOT PASSED · 14 of 14 frames match" alone
        explained = text(f"{key}_explained", lang)
        return text("passed" if report.passed else "failed", lang), explained.format(
            matched=matched, total=len(report.frames)
        )
    codes = set(report.codes)
    for code in ("driver_crash", "loop_limit", "output_not_written"):
        if code in codes and f"state_{code}" in UI:
            status = code
    if f"state_{status}" not in UI:
        status = "internal_error"
    limit = _limit(report)
    seconds = f"{limit:g}" if limit is not None else "?"
    words = (text(f"state_{status}", lang), text(f"status_{status}", lang))
    return words[0].format(seconds=seconds), words[1].format(seconds=seconds)


def tolerance_of(report: GradeReport) -> float:
    """The colour tolerance the frames were judged by, as the report states it (its
    engine config's, or the default, for a report stored before it did)."""
    if report.tolerance is not None:
        return report.tolerance
    stated = _engine_config(report).get("tolerance")
    return float(stated) if isinstance(stated, int | float) else DEFAULT_TOLERANCE


def _withheld_view(view: ResultView, report: GradeReport, hold: Hold, lang: str) -> ResultView:
    """The view before the hidden sets' release (`report` is `release.withheld`): the
    course sets' frames and parts, no verdict and no total."""
    matched = sum(1 for f in report.frames if f.passed)
    view.verdict = "withheld"
    view.headline = text("withheld_title", lang).format(matched=matched, total=len(report.frames))
    view.explanation = ""
    view.release_iso, view.release_shown = hold.iso, hold.shown()
    return view


def build_view(report: GradeReport, source: str, lang: str, hold: Hold | None = None) -> ResultView:
    """The page's content; `hold`: the hidden sets' release still to come for this reader."""
    held = holding(hold, report)
    if held is not None:
        report = withheld(report)
    line_count = len(source.split("\n"))
    items = diagnosis_items(report, lang, line_count)
    cards = frame_cards(report, lang)
    status = report.status
    title, explanation = headline(report, lang)
    missing = (
        ""
        if status == "graded"
        else text(f"no_preview_{status}" if f"no_preview_{status}" in UI else "no_preview_other", lang)
    )
    lines, plain = source_lines(source, items)
    view = ResultView(
        verdict=verdict_of(report),
        status=status,
        headline=title,
        explanation=explanation,
        score=report.score,
        max_score=report.max_score,
        parts=score_parts(report, cards, lang),
        diagnoses=items,
        source=lines,
        course_frames=[c for c in cards if c.has_images],
        tolerance=tolerance_of(report),
        preview_missing=missing,
        source_plain=plain,
        preview_cards=[cards[k] for k in preview_frames(report.frames) if cards[k].has_images]
        if status == "graded"
        else [],
    )
    return view if held is None else _withheld_view(view, report, held, lang)
