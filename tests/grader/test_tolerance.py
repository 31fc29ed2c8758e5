"""The tolerance never fails a correct shader, and never passes a real mistake.

Correct shaders in different algebraic forms run in float32 on the driver; the
reference is float64.  Hypothesis draws physically plausible coefficient sets
(hidden-set generator with arbitrary seeds, plus arbitrary global scales) and every
correct form must stay inside the tolerance on each of them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from grader.config import GradeConfig
from grader.pipelines.hidden_sets import hidden_sets

CORPUS = Path(__file__).parent / "corpus"
CORRECT = sorted(CORPUS.glob("correct_*.vert"))
MISTAKES = [
    "term_swapped_x_y.vert", "term_missing_factor2.vert", "term_k5_sign.vert", "scale_no_kdiff.vert",
    "normal_space.vert", "point_light_term.vert", "uses_sh9.vert", "clamped_output.vert",
]  # fmt: skip
BASE = GradeConfig(images=False, diagnose=False, strict_compiler=False, hidden_sets=0)


def _sets(seed: int, scale: float) -> tuple[tuple[str, tuple[tuple[float, float, float], ...]], ...]:
    out = []
    for s in hidden_sets(3, seed):
        values = s.coefficients * scale
        out.append((s.name, tuple(tuple(float(v) for v in row) for row in values)))
    return tuple(out)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31 - 1), scale=st.floats(0.05, 4.0))
def test_correct_forms_pass_on_random_plausible_sets(engine, seed: int, scale: float) -> None:  # type: ignore[no-untyped-def]
    config = GradeConfig(**{**BASE.__dict__, "extra_sets": _sets(seed, scale)})
    for path in CORRECT:
        report = engine.grade(path.read_bytes(), path.name, config).report
        assert report.passed, (path.name, max(f.max_abs_error for f in report.frames))
        # Measured margin: float32 errors stay 100 times under the tolerance.
        assert max(f.max_abs_error for f in report.frames) < config.tolerance / 100


def test_every_real_mistake_misses_by_far_more_than_the_tolerance(engine) -> None:  # type: ignore[no-untyped-def]
    config = GradeConfig(images=False, diagnose=False, strict_compiler=False)
    for name in MISTAKES:
        report = engine.grade((CORPUS / name).read_bytes(), name, config).report
        worst = max(f.max_abs_error for f in report.frames)
        assert not report.passed
        # Measured (docs/grading.md): the smallest mistake, clamping at 0, misses by
        # 7.4e-3 on Grace Cathedral; all others by 0.28 and more.
        assert worst > 3 * config.tolerance, name


def test_tolerance_sits_between_float_noise_and_mistakes(engine) -> None:  # type: ignore[no-untyped-def]
    config = GradeConfig(images=False, diagnose=False, strict_compiler=False)
    correct = [
        max(f.max_abs_error for f in engine.grade(p.read_bytes(), p.name, config).report.frames)
        for p in CORRECT
    ]
    assert max(correct) < 1e-5 < config.tolerance
    assert np.isfinite(correct).all()
