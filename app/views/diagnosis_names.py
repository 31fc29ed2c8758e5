"""What an instructor reads instead of the engine's codes: a short name for each diagnosis
code and each report status, in their language.

The engine's codes stay in the API and the exports (scripts key on them); a page never
shows them.  A code the engine adds later and this book lacks is named by its diagnosis's
own first sentence, shortened, so a page still reads in the instructor's language.
"""

from __future__ import annotations

from grader import Diagnosis, Text

DIAGNOSIS_NAMES: dict[str, Text] = {
    "compile_error": Text("Does not compile", "コンパイルエラー"),
    "compiler_warning": Text("Compiler warning", "コンパイラの警告"),
    "link_error": Text("Does not link", "リンクエラー"),
    "portability": Text("Not portable GLSL", "移植性の問題"),
    "non_ascii": Text("Non-ASCII characters", "ASCII 以外の文字"),
    "source_warning": Text("Source warning", "ソースの警告"),
    "rejected": Text("File not accepted", "受け付けられないファイル"),
    "timeout": Text("Time limit exceeded", "時間切れ"),
    "loop_limit": Text("Loop does not end", "終わらないループ"),
    "driver_crash": Text("GPU driver crashed", "GPU ドライバの異常終了"),
    "internal_error": Text("Grader failure", "採点システムの障害"),
    "output_not_written": Text("Output not written", "出力を書いていない"),
    "non_finite": Text("NaN or infinite output", "NaN・無限大の出力"),
    "position_changed": Text("Vertex position changed", "頂点位置が変わった"),
    "template_unchanged": Text("Template's Lambert left", "テンプレートのランバートのまま"),
    "point_light_term": Text("Point light multiplied in", "点光源の項を掛けている"),
    "ignores_sh": Text("SH coefficients unused", "SH 係数を使っていない"),
    "ignores_reflection": Text("Reflection unused", "反射を使っていない"),
    "uses_sh9": Text("Uses sh[9] or beyond", "sh[9] 以降を使っている"),
    "term_mismatch": Text("Wrong SH term", "SH の項の誤り"),
    "channel_mismatch": Text("Colour channels mixed", "色チャンネルの取り違え"),
    "scale": Text("Wrong overall scale", "全体の倍率の誤り"),
    "clamped": Text("Output clamped", "出力のクランプ"),
    "extra_term": Text("Extra term", "余分な項"),
    "nonlinear": Text("Not linear in the light", "光に対して線形でない"),
    "normal_space": Text("Normal in the wrong space", "法線の座標系の誤り"),
    "normal_vector": Text("Wrong normal vector", "法線ベクトルの誤り"),
    "wrong_output": Text("Wrong output", "出力の誤り"),
    "max_abs_error": Text("Error above tolerance", "許容誤差を超える誤差"),
}

STATUS_NAMES: dict[str, Text] = {
    "graded": Text("graded", "採点済み"),
    "compile_error": Text("does not compile", "コンパイルエラー"),
    "link_error": Text("does not link", "リンクエラー"),
    "rejected": Text("file not accepted", "受け付けられないファイル"),
    "timeout": Text("time limit exceeded", "時間切れ"),
    "internal_error": Text("grader failure", "採点システムの障害"),
}
_OTHER_STATUS = Text("other result", "その他の結果")

_SHORT = 40  # characters of a diagnosis's own sentence that name an unknown code


def _first_sentence(text: str) -> str:
    for stop in ("。", ". ", ": "):
        head, found, _ = text.partition(stop)
        if found:
            text = head
    return text if len(text) <= _SHORT else text[: _SHORT - 1].rstrip() + "…"


def diagnosis_name(diagnosis: Diagnosis, lang: str) -> str:
    """The diagnosis's short name in `lang` (never its raw code)."""
    known = DIAGNOSIS_NAMES.get(diagnosis.code)
    if known is not None:
        return known.in_language(lang)
    return _first_sentence(diagnosis.text.in_language(lang))


def status_name(status: str, lang: str) -> str:
    """A report status (graded, compile_error, ...) in `lang`."""
    return STATUS_NAMES.get(status, _OTHER_STATUS).in_language(lang)
