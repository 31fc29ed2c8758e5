"""A correct answer passes on every coefficient set the service accepts (issue 24, item 4):
the colour tolerance grows with a set's magnitude (grader.pipelines.scoring.frame_tolerance),
since float32 rounding does.  Property-style: Hypothesis draws sets up to the largest
|coefficient| POST /api/sets accepts, the reference and the corpus's correct forms must
pass them all, and real mistakes must still fail them.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from grader import GradeConfig
from grader.engine import Engine
from grader.pipelines.scoring import frame_tolerance
from grader.scenes.frames import Frame
from grader.scenes.set_rules import MAX_ABS_COEFFICIENT, set_problem
from tests.utils.web import ROOT

CORPUS = ROOT / "tests" / "grader" / "corpus"
# correct_clamp_high clamps at 1000, which a set this bright exceeds: correct for the course's
# probes only.  correct_slow is the same algebra as the others, at many times their cost.
CORRECT = [ROOT / "shaders" / "ggsample10" / "reference.vert"] + [
    p for p in sorted(CORPUS.glob("correct_*.vert")) if p.stem not in ("correct_clamp_high", "correct_slow")
]
MISTAKES = ["term_swapped_x_y.vert", "term_missing_factor2.vert", "term_k5_sign.vert", "scale_no_kdiff.vert"]
BASE = GradeConfig(images=False, diagnose=False, strict_compiler=False, hidden_sets=0)
Rows = tuple[tuple[float, float, float], ...]


def _accepted(name: str, values: np.ndarray) -> tuple[str, Rows]:
    rows = tuple((float(r[0]), float(r[1]), float(r[2])) for r in values)
    assert set_problem(name, rows) is None, "the service accepts this set"
    return name, rows


def _extreme_sets(seed: int, largest: float) -> tuple[tuple[str, Rows], ...]:
    """Three sets whose largest |coefficient| is `largest`: random signs, a bright L00 with
    small others, and one bright order-2 term (the rounding of each form differs)."""
    rng = np.random.default_rng(seed)
    spread = rng.uniform(-1.0, 1.0, size=(9, 3))
    ambient = np.vstack([np.full((1, 3), 1.0), rng.uniform(-0.01, 0.01, size=(8, 3))])
    one_term = rng.uniform(-0.001, 0.001, size=(9, 3))
    one_term[int(rng.integers(4, 9))] = rng.choice([-1.0, 1.0], size=3)
    return tuple(
        _accepted(f"extreme-{k}", values * (largest / np.abs(values).max()))
        for k, values in enumerate((spread, ambient, one_term))
    )


def _failing(engine: Engine, source: bytes, config: GradeConfig) -> list[str]:
    report = engine.grade(source, "s.vert", config).report
    assert report.status == "graded", report.status
    return [f"{f.set}: {f.max_abs_error:.3g}" for f in report.frames if not f.passed]


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31 - 1), share=st.floats(0.5, 1.0))
def test_correct_forms_pass_on_the_brightest_accepted_sets(engine: Engine, seed: int, share: float) -> None:
    config = replace(BASE, extra_sets=_extreme_sets(seed, share * MAX_ABS_COEFFICIENT))
    for path in CORRECT:
        assert _failing(engine, path.read_bytes(), config) == [], path.name


@pytest.mark.parametrize("largest", [MAX_ABS_COEFFICIENT, 50.0])
def test_real_mistakes_still_fail_on_bright_sets(engine: Engine, largest: float) -> None:
    config = replace(BASE, extra_sets=_extreme_sets(7, largest))
    for name in MISTAKES:
        failing = [
            f for f in _failing(engine, (CORPUS / name).read_bytes(), config) if f.startswith("extreme")
        ]
        assert failing, f"{name} passed every bright set"


def test_the_course_sets_keep_the_absolute_tolerance(engine: Engine) -> None:
    """Below the course's magnitudes nothing changed: a frame off by 2e-3 still fails."""
    report = engine.grade((CORPUS / "correct_matrix_form.vert").read_bytes(), "s.vert", BASE).report
    assert report.tolerance == BASE.tolerance and all(f.passed for f in report.frames)
    frame = Frame("x", 0, False, 0.0, np.full((9, 3), 9.0), np.eye(4), np.eye(4))
    assert frame_tolerance(1e-3, frame) == 1e-3
    assert frame_tolerance(1e-3, replace(frame, sh=np.full((9, 3), 9000.0))) == pytest.approx(0.9)
