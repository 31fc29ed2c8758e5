"""Hidden sets are drawn per submission from the installation's secret and the source's
hash (issue 11, item 10): the same source gets the same sets, another source others."""

from __future__ import annotations

from pathlib import Path

from grader.config import GradeConfig
from grader.pipelines.sets import coefficient_sets
from grader.reference.catalog import load_scene

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
SCENE = load_scene("ggsample10")


def hidden(sha: str, seed: int = 20240610) -> list[bytes]:
    sets = coefficient_sets(SCENE, GradeConfig(hidden_seed=seed), sha)
    return [s.coefficients.tobytes() for s in sets if s.hidden]


def test_the_same_source_and_secret_draw_the_same_sets_and_others_differ() -> None:
    assert hidden("a" * 64) == hidden("a" * 64)
    assert len(hidden("a" * 64)) == 4
    assert hidden("a" * 64) != hidden("b" * 64)
    assert hidden("a" * 64) != hidden("a" * 64, seed=1)  # another installation


def test_a_regrade_is_reproducible_and_a_changed_comment_moves_the_hidden_sets(engine) -> None:  # type: ignore[no-untyped-def]
    wrong = (CORPUS / "term_swapped_x_y.vert").read_bytes()
    first = engine.grade(wrong, "w.vert", CONFIG).report
    again = engine.grade(wrong, "w.vert", CONFIG).report
    moved = engine.grade(wrong + b"\n// resubmitted\n", "w.vert", CONFIG).report

    def errors(report) -> list[float]:  # type: ignore[no-untyped-def]
        return [f.max_abs_error for f in report.frames if f.hidden]

    assert errors(first) == errors(again) and first.score == again.score
    assert errors(first) != errors(moved)  # other hidden sets: no fixed target to estimate
    course = [f.max_abs_error for f in first.frames if not f.hidden]
    assert course == [f.max_abs_error for f in moved.frames if not f.hidden]
