"""Verdict first: a staged grade answers its report before any picture is drawn, and the
pictures and the preview come from what that grade captured, without running the
student's program through the grading again."""

from __future__ import annotations

import io
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from PIL import Image

from grader import GradeConfig, GradeOutcome, PoolConfig, WorkerPool
from grader.engine import Engine

ROOT = Path(__file__).resolve().parents[2]
CORRECT = (ROOT / "examples" / "ggsample10.vert").read_bytes()
WRONG = (ROOT / "examples" / "wrong-cosine.vert").read_bytes()
BROKEN = (ROOT / "examples" / "wrong-xor.vert").read_bytes()
SLOW = (Path(__file__).parent / "corpus" / "slow_loop.vert").read_bytes()
IMAGES = GradeConfig(images=True)


def test_the_staged_report_matches_a_plain_grade_and_carries_no_pictures(engine: Engine) -> None:
    plain = engine.grade(WRONG, "w.vert", IMAGES)
    staged = engine.grade_staged(WRONG, "w.vert", IMAGES)
    assert staged.images == {}  # nothing drawn before the report is out
    assert "images" not in staged.report.timings_ms
    assert staged.report.score == plain.report.score and staged.report.passed == plain.report.passed
    assert [d.code for d in staged.report.diagnoses] == [d.code for d in plain.report.diagnoses]
    assert staged.report.images == sorted(plain.images)  # the names the pictures will have
    shown = sum(not f.hidden for f in plain.report.frames)
    assert engine.touched["images:frames"] == 0  # the report went out before any was drawn
    captured = engine.touched["capture:vertex_frames"]
    pictures = engine.draw_pending()
    assert engine.touched["capture:vertex_frames"] == captured  # no second capture of the grade
    assert 0 < shown == engine.touched["images:frames"] < len(plain.report.frames)  # hidden: not drawn
    assert sorted(pictures) == sorted(plain.images)
    for name in ("student-0", "difference-3"):
        assert Image.open(io.BytesIO(pictures[name])).size == Image.open(io.BytesIO(plain.images[name])).size
    assert pictures["reference-2"] == plain.images["reference-2"]
    assert pictures["student-5"] == plain.images["student-5"]  # drawn from the same captured values
    assert engine.draw_pending() == {}  # drawn once


def test_the_preview_shows_yours_beside_the_reference(engine: Engine) -> None:
    drawn = engine.preview(WRONG, IMAGES)
    assert drawn is not None
    animation = Image.open(io.BytesIO(drawn[0]))
    width, height = IMAGES.image_size
    assert animation.size == (2 * width, height) and animation.n_frames >= 10
    animation.seek(3)
    frame = animation.convert("RGB")
    left = frame.crop((0, 0, width, height))
    right = frame.crop((width, 0, 2 * width, height))
    assert left.tobytes() != right.tobytes()  # the wrong shader's half differs from the reference's
    correct = engine.preview(CORRECT, IMAGES)
    assert correct is not None
    good = Image.open(io.BytesIO(correct[0]))
    good.seek(3)
    same = good.convert("RGB")
    reference_half = np.asarray(same.crop((width, 0, 2 * width, height)), dtype=np.int16)
    # one reference for both (up to the lossy encoding of the frames it sits in)
    assert np.abs(reference_half - np.asarray(right, dtype=np.int16)).mean() < 2.0
    assert np.abs(np.asarray(left, dtype=np.int16) - np.asarray(right, dtype=np.int16)).mean() > 5.0


def test_a_shader_that_does_not_compile_keeps_nothing(engine: Engine) -> None:
    outcome = engine.grade_staged(BROKEN, "x.vert", IMAGES)
    assert outcome.report.status == "compile_error"
    assert engine.draw_pending() == {}


STAGES = ["compiling", "running", "scoring"]


def in_order(told: list[str]) -> bool:
    """Each stage told once, in the order a grade goes through them."""
    return len(set(told)) == len(told) and told == sorted(told, key=STAGES.index)


@pytest.fixture(scope="module")
def pool() -> Iterator[WorkerPool]:
    with WorkerPool(PoolConfig(workers=1, warm_up=None)) as p:
        yield p


def test_the_pool_hands_over_the_report_before_it_draws(pool: WorkerPool) -> None:
    events: list[str] = []
    reports: list[GradeOutcome] = []

    def on_report(outcome: GradeOutcome) -> None:
        events.append("report")
        reports.append(outcome)

    stages: list[str] = []
    images = pool.grade_staged(CORRECT, "a.vert", IMAGES, on_report, stages.append)
    events.append("pictures")
    assert events == ["report", "pictures"]
    assert in_order(stages) and stages[0] == "compiling"  # told as they come, never backwards
    assert reports[0].report.passed and reports[0].report.score == 100.0
    assert sum(p.points for p in reports[0].report.score_parts) == 100.0
    assert images is not None and len(images) == 30 and all(png[:4] == b"\x89PNG" for png in images.values())
    assert pool.grade(CORRECT, "a.vert", GradeConfig(images=False)).report.passed  # the worker is back


def test_a_runaway_shader_gets_its_timeout_report_and_no_pictures(pool: WorkerPool) -> None:
    got: list[Any] = []
    stages: list[str] = []
    limit = GradeConfig(images=True, timeout_s=1.5)
    images = pool.grade_staged(SLOW, "slow.vert", limit, got.append, stages.append)
    assert images is None
    assert [o.report.status for o in got] == ["timeout"]
    assert in_order(stages) and stages[-1] == "running"  # the time went to running it
    assert got[0].report.diagnoses[0].detail["stage"] == "running"
    broken: list[Any] = []
    assert pool.grade_staged(BROKEN, "x.vert", IMAGES, broken.append) == {}
    assert [o.report.status for o in broken] == ["compile_error"]


def test_a_staged_grade_with_pictures_still_fails_a_loop_the_driver_cut(engine: Engine) -> None:
    """The deferred picture step returns before the plain one: the loop check must come first
    (it once came after, and a cut loop passed on every upload that asked for pictures)."""
    plain = engine.grade(SLOW, "slow.vert", IMAGES)
    staged = engine.grade_staged(SLOW, "slow.vert", IMAGES)
    assert plain.report.status == staged.report.status == "timeout"
    assert [d.code for d in staged.report.diagnoses] == [d.code for d in plain.report.diagnoses]
    assert "loop_limit" in [d.code for d in staged.report.diagnoses]
    engine.draw_pending()
