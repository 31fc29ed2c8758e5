"""Japanese or English: from `?lang=`, then the `lang` cookie, then Accept-Language."""

from __future__ import annotations

LANGUAGES = ("ja", "en")


def choose_language(query: str | None, cookie: str | None, accept_language: str | None) -> str:
    for explicit in (query, cookie):
        if explicit in LANGUAGES:
            return explicit
    best, best_q = "en", -1.0
    for part in (accept_language or "").split(","):
        pieces = part.strip().split(";")
        tag = pieces[0].strip().lower()
        q = 1.0
        for param in pieces[1:]:
            name, _, value = param.strip().partition("=")
            if name == "q":
                try:
                    q = float(value)
                except ValueError:
                    q = 0.0
        primary = tag.split("-")[0]
        if primary in LANGUAGES and q > best_q:
            best, best_q = primary, q
    return best


# Strings of the pages.  The result page's script takes the same table as JSON.
UI: dict[str, dict[str, str]] = {
    "title": {"en": "SH irradiance homework grader", "ja": "SH 放射照度 課題 自動採点"},
    "course": {"en": "ggsample10: shading by the environment", "ja": "ggsample10: 環境による陰影付け"},
    "task_heading": {"en": "The task", "ja": "課題"},
    "task": {
        "en": "Change the sample vertex shader, which shades the figure by Lambert's cosine law with "
        "one point light, to shade it by the spherical-harmonic approximation of the environment's "
        "irradiance. The coefficients are in the uniform array sh: sh[0] = L00, sh[1] = L1-1, "
        "sh[2] = L10, sh[3] = L11, sh[4] = L2-2, sh[5] = L2-1, sh[6] = L20, sh[7] = L21, sh[8] = L22. "
        "Upload ggsample10.vert.",
        "ja": "点光源 1 個のランバートの余弦則で陰影を付けているサンプルの頂点シェーダを、"
        "環境の放射照度マップの"
        "球面調和関数による近似で陰影を付けるように変更してください。係数は uniform 配列 sh に入っています: "
        "sh[0] = L00, sh[1] = L1-1, sh[2] = L10, sh[3] = L11, sh[4] = L2-2, sh[5] = L2-1, sh[6] = L20, "
        "sh[7] = L21, sh[8] = L22。ggsample10.vert をアップロードしてください。",
    },
    "formula_note": {
        "en": "with the unit eye-space normal n = (x, y, z) = normalize((mg * nv).xyz); "
        "the answer is idiff = kdiff * E.",
        "ja": "n = (x, y, z) は視点座標系の単位法線 normalize((mg * nv).xyz)。"
        "答えは idiff = kdiff * E です。",
    },
    "upload_heading": {"en": "Upload your shader", "ja": "シェーダを提出"},
    "drop": {
        "en": "Drop ggsample10.vert here, or choose the file",
        "ja": "ggsample10.vert をここにドロップするか、ファイルを選んでください",
    },
    "choose": {"en": "Choose file", "ja": "ファイルを選択"},
    "student": {"en": "Name or student number (optional)", "ja": "名前または学籍番号（任意）"},
    "submit": {"en": "Grade", "ja": "採点する"},
    "uploading": {"en": "Uploading…", "ja": "アップロード中…"},
    "no_file": {"en": "Choose a file first.", "ja": "先にファイルを選んでください。"},
    "queued": {"en": "Waiting for a grader…", "ja": "採点の順番待ち…"},
    "running": {"en": "Grading…", "ja": "採点中…"},
    "done": {"en": "Graded", "ja": "採点済み"},
    "passed": {"en": "PASSED", "ja": "合格"},
    "failed": {"en": "NOT PASSED", "ja": "不合格"},
    "score": {"en": "Score", "ja": "得点"},
    "diagnoses": {"en": "What the grader found", "ja": "採点結果の説明"},
    "no_diagnoses": {
        "en": "Nothing to report: the shader matches the reference.",
        "ja": "指摘はありません。正解と一致しています。",
    },
    "source": {"en": "Your shader", "ja": "あなたのシェーダ"},
    "frames": {"en": "Graded frames", "ja": "採点したフレーム"},
    "set": {"en": "Coefficient set", "ja": "係数セット"},
    "angle": {"en": "Angle", "ja": "角度"},
    "error": {"en": "Max error", "ja": "最大誤差"},
    "pass": {"en": "Pass", "ja": "判定"},
    "yours": {"en": "Yours", "ja": "あなたの画像"},
    "reference": {"en": "Reference", "ja": "正解"},
    "difference": {"en": "Difference", "ja": "差"},
    "hidden_note": {
        "en": "Hidden sets are graded too; their coefficients are not shown.",
        "ja": "非公開の係数セットでも採点しています。その係数は表示しません。",
    },
    "preview": {
        "en": "Animation (as the course program shows it)",
        "ja": "アニメーション（授業のプログラムと同じ表示）",
    },
    "preview_none": {
        "en": "No animation: the shader does not compile.",
        "ja": "シェーダがコンパイルできないためアニメーションはありません。",
    },
    "json": {"en": "JSON report", "ja": "JSON レポート"},
    "again": {"en": "Upload another", "ja": "もう一度提出"},
    "line": {"en": "line", "ja": "行"},
    "sev_error": {"en": "error", "ja": "エラー"},
    "sev_warning": {"en": "warning", "ja": "警告"},
    "sev_info": {"en": "note", "ja": "情報"},
    "yes": {"en": "yes", "ja": "○"},
    "no": {"en": "no", "ja": "×"},
    "close": {"en": "Click to close", "ja": "クリックで閉じる"},
    "status_compile_error": {"en": "The shader does not compile.", "ja": "シェーダがコンパイルできません。"},
    "status_link_error": {
        "en": "The shader does not link with the program.",
        "ja": "シェーダがプログラムとリンクできません。",
    },
    "status_rejected": {"en": "The file was not accepted.", "ja": "ファイルを受け付けられませんでした。"},
    "status_timeout": {"en": "The shader ran too long.", "ja": "シェーダの実行が長すぎました。"},
    "status_internal_error": {
        "en": "The grader failed (not your mistake).",
        "ja": "採点プログラムが失敗しました（あなたの誤りではありません）。",
    },
}


def strings(lang: str) -> dict[str, str]:
    return {key: value.get(lang, value["en"]) for key, value in UI.items()}
