"""A timeout says where the time went: preprocessing, compiling or running (issue 11,
item 10) — a preprocessor bomb is not told to look for a loop."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.isolation.pool import PoolConfig, WorkerPool
from grader.source.macros import expanded_tokens, is_preprocessor_bomb

CORPUS = Path(__file__).parent / "corpus"
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
SLOW = (CORPUS / "slow_loop.vert").read_bytes()
LIMIT = GradeConfig(timeout_s=2.0, images=False, strict_compiler=False)


def bomb(levels: int) -> str:
    """Each macro is ten of the one before: 10**levels tokens after preprocessing."""
    macros = "#define A0 x\n" + "".join(
        f"#define A{k} ({' + '.join([f'A{k - 1}'] * 10)})\n" for k in range(1, levels + 1)
    )
    return CORRECT.replace("void main(void)", f"{macros}void main(void)").replace(
        "  idiff = kdiff * e;", f"  idiff = kdiff * e + vec3(A{levels} * 0.0);"
    )


@pytest.fixture(scope="module")
def pool() -> Iterator[WorkerPool]:
    with WorkerPool(PoolConfig(workers=1, warm_up=None)) as p:
        yield p


def test_macro_expansion_is_estimated_without_expanding() -> None:
    assert expanded_tokens("#define A x x x\nA A\n") == 6
    assert expanded_tokens("#define A A x\nA\n") == 2  # a macro is not expanded in itself
    assert 10**9 < expanded_tokens(bomb(9)) < 10**10
    assert is_preprocessor_bomb(bomb(7)) and not is_preprocessor_bomb(CORRECT)
    deep = "".join(f"#define B{k} B{k - 1} B{k - 1}\n" for k in range(1, 3000)) + "B2999\n"
    assert is_preprocessor_bomb("#define B0 x\n" + deep)  # deeper than Python's stack


def test_a_preprocessor_bomb_times_out_while_preprocessing(pool: WorkerPool) -> None:
    report = pool.grade(bomb(9).encode(), "bomb.vert", LIMIT).report
    assert report.status == "timeout" and not report.passed
    (said,) = report.diagnoses
    assert said.detail["stage"] == "preprocessing"
    assert "#define" in said.message and "loop" not in said.message.lower()
    assert "ループ" not in said.message_ja


def test_a_runaway_loop_times_out_while_running(pool: WorkerPool) -> None:
    report = pool.grade(SLOW, "slow.vert", LIMIT).report
    assert report.status == "timeout"
    assert report.diagnoses[0].detail["stage"] == "running" and "loop" in report.diagnoses[0].message


def test_a_slow_preview_is_not_called_a_compile_error(pool: WorkerPool) -> None:
    outcome = pool.preview_outcome(SLOW, LIMIT)
    assert outcome.animation is None and outcome.reason == "timeout"
    broken = pool.preview_outcome(CORRECT.replace("n.x;", "n.q;").encode(), LIMIT)
    assert broken.animation is None and broken.reason == "compile_error"
    fine = pool.preview_outcome(CORRECT.encode(), GradeConfig(timeout_s=120.0))
    assert fine.animation is not None and fine.reason == ""
