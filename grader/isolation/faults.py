"""What a student reads when the pool, not the engine, ends a job: a timeout (saying
which stage the time went to) or a driver that crashed twice."""

from __future__ import annotations

from grader.errors import RejectedSource
from grader.report import Diagnosis
from grader.source.decode import decode_shader
from grader.source.macros import expanded_tokens, is_preprocessor_bomb
from grader.text import Text

# What a worker was doing, as it tells the pool (a shared integer): the last stage that
# ended decides.  A timeout tells compiling from running (scoring counts as running: the
# time went to the shader's output); the service shows all four while it waits.
STARTED, COMPILING, RUNNING, SCORING = 0, 1, 2, 3
# What a student is told of each: the worker has the job from STARTED on, and its first
# step (decoding the bytes) takes microseconds, so that is "compiling" too.
STAGE_NAMES = {STARTED: "compiling", COMPILING: "compiling", RUNNING: "running", SCORING: "scoring"}
_BEFORE_THE_CAPTURE = ("compile", "reference")  # the engine's stages that end before its run


def stage_code(ended: str) -> int:
    """The stage that begins when the engine's stage `ended` ends."""
    if ended == "decode":
        return COMPILING
    return RUNNING if ended in _BEFORE_THE_CAPTURE else SCORING


def _preprocessing(data: bytes, max_bytes: int) -> int | None:
    """The estimated expansion when the source is a preprocessor bomb, else None."""
    try:
        text = decode_shader(data, max_bytes=max_bytes).text
    except RejectedSource:
        return None
    return expanded_tokens(text) if is_preprocessor_bomb(text) else None


def timeout_diagnosis(limit: float, stage: int, data: bytes, max_bytes: int) -> Diagnosis:
    """Grading stopped after `limit` seconds in `stage`: say where the time went."""
    detail: dict[str, object] = {"limit_s": limit}
    if stage in (RUNNING, SCORING):
        return Diagnosis.of(
            "timeout",
            "error",
            Text(
                f"Grading stopped after {limit:g} seconds while running the shader: it runs too long. "
                "Look for a loop that never ends or runs far more often than needed; the expected "
                "shader needs no loop.",
                f"シェーダの実行中に {limit:g} 秒で採点を打ち切りました。実行に時間がかかりすぎます。"
                "終わらないループや必要以上に回るループがないか確認してください。"
                "正解のシェーダにループは要りません。",
            ),
            detail={**detail, "stage": "running"},
        )
    tokens = _preprocessing(data, max_bytes)
    if tokens is not None:
        return Diagnosis.of(
            "timeout",
            "error",
            Text(
                f"Grading stopped after {limit:g} seconds while preprocessing: the #define macros "
                f"expand to about {tokens:.3g} tokens (macros that repeat other macros multiply). "
                "The driver's preprocessor cannot finish; write the formula without such macros.",
                f"プリプロセス中に {limit:g} 秒で採点を打ち切りました。#define のマクロが約 "
                f"{tokens:.3g} 個のトークンに展開されます（マクロを繰り返すマクロは掛け算で増えます）。"
                "ドライバのプリプロセッサが終わりません。このようなマクロを使わずに式を書いてください。",
            ),
            detail={**detail, "stage": "preprocessing", "tokens": tokens},
        )
    return Diagnosis.of(
        "timeout",
        "error",
        Text(
            f"Grading stopped after {limit:g} seconds while compiling: the driver's compiler did not "
            "finish. Look for very long or deeply nested code, huge arrays, or long loops the "
            "compiler unrolls; the expected shader is a few lines.",
            f"コンパイル中に {limit:g} 秒で採点を打ち切りました。ドライバのコンパイラが終わりません。"
            "非常に長い・深く入れ子になったコード、巨大な配列、コンパイラが展開する長いループがないか"
            "確認してください。正解のシェーダは数行です。",
        ),
        detail={**detail, "stage": "compiling"},
    )


def crash_diagnosis(exitcodes: list[int | None]) -> Diagnosis:
    return Diagnosis.of(
        "driver_crash",
        "error",
        Text(
            "The graphics driver crashed (or ran out of memory) while running this shader, twice, "
            "on two fresh workers. Look for what a driver cannot run: recursion, very large "
            "arrays or loops indexing past an array's end. The expected shader needs none of them.",
            "このシェーダの実行中にグラフィックスドライバが 2 回（別々のワーカーで）停止しました"
            "（クラッシュまたはメモリ不足）。ドライバが実行できないもの（再帰、非常に大きな配列、"
            "配列の範囲外を読むループ）がないか確認してください。正解のシェーダにはどれも要りません。",
        ),
        detail={"exitcodes": exitcodes},
    )
