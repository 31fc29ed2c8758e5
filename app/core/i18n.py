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
        "en": "Animation (as the course program shows it: each set as graded, one a second)",
        "ja": "アニメーション（授業のプログラムと同じ表示: 採点した各セットを 1 秒ずつ）",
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
    "hidden_set": {"en": "hidden set {n}", "ja": "非公開セット {n}"},
    "positions_note": {
        "en": "gl_Position must stay mc * pv: its largest error over all frames is {error} (relative to w).",
        "ja": "gl_Position は mc * pv のままにします。"
        "全フレームでの最大誤差は {error}（w に対する相対値）です。",
    },
    "passed_explained": {
        "en": "All {total} frames match the reference.",
        "ja": "{total} 枚すべてが正解と一致しました。",
    },
    "failed_explained": {
        "en": "{matched} of {total} frames match the reference.",
        "ja": "{total} 枚中 {matched} 枚が正解と一致しました。",
    },
    "state_compile_error": {"en": "Compile error", "ja": "コンパイルエラー"},
    "state_link_error": {"en": "Link error", "ja": "リンクエラー"},
    "state_rejected": {"en": "File not accepted", "ja": "受け付けられないファイル"},
    "state_timeout": {"en": "Stopped after {seconds} s", "ja": "{seconds} 秒で停止"},
    "state_driver_crash": {"en": "The graphics driver stopped", "ja": "グラフィックスドライバが停止"},
    "state_loop_limit": {"en": "A loop does not end", "ja": "終わらないループ"},
    "state_output_not_written": {"en": "idiff is never written", "ja": "idiff が書かれていません"},
    "state_internal_error": {"en": "The grader failed", "ja": "採点プログラムの失敗"},
    "status_compile_error": {
        "en": "The shader does not compile, so it was not run: fix the marked line and upload again.",
        "ja": "シェーダがコンパイルできないため実行していません。"
        "印の付いた行を直してもう一度提出してください。",
    },
    "status_link_error": {
        "en": "The shader compiles but does not fit the course program (its inputs, outputs or "
        "uniforms differ from the template's): keep the template's declarations.",
        "ja": "コンパイルはできましたが、授業のプログラムとつながりません（入力・出力・uniform "
        "がテンプレートと違います）。テンプレートの宣言のままにしてください。",
    },
    "status_rejected": {
        "en": "The file was not accepted as a shader source, so it was not compiled.",
        "ja": "シェーダのソースとして受け付けられなかったため、コンパイルしていません。",
    },
    "status_timeout": {
        "en": "Grading stopped after {seconds} s: the shader runs too long (look for a loop that "
        "never ends). It compiled; nothing is wrong with its syntax.",
        "ja": "{seconds} 秒で採点を止めました。シェーダの実行に時間がかかりすぎます（終わらない"
        "ループがないか確認してください）。コンパイルはできています。",
    },
    "status_driver_crash": {
        "en": "The graphics driver stopped while running this shader (deep recursion or huge "
        "arrays can do that). It compiled; simplify the shader.",
        "ja": "このシェーダの実行中にグラフィックスドライバが停止しました（深い再帰や巨大な配列で"
        "起こります）。コンパイルはできています。シェーダを簡単にしてください。",
    },
    "status_loop_limit": {
        "en": "A loop in the shader did not end; the expected shader needs no loop.",
        "ja": "シェーダのループが終わりませんでした。正解のシェーダにループは要りません。",
    },
    "status_output_not_written": {
        "en": "The shader never writes its output idiff.",
        "ja": "シェーダが出力 idiff に値を書いていません。",
    },
    "status_internal_error": {
        "en": "The grader failed on this submission. This is not your mistake: upload again later "
        "or tell your instructor.",
        "ja": "採点プログラムがこの提出で失敗しました。あなたの誤りではありません。"
        "しばらくしてからもう一度提出するか、教員に知らせてください。",
    },
    "no_preview_compile_error": {
        "en": "No animation: the shader does not compile.",
        "ja": "シェーダがコンパイルできないためアニメーションはありません。",
    },
    "no_preview_link_error": {
        "en": "No animation: the shader does not link with the course program.",
        "ja": "シェーダが授業のプログラムとつながらないためアニメーションはありません。",
    },
    "no_preview_rejected": {
        "en": "No animation: the file was not accepted.",
        "ja": "ファイルを受け付けなかったためアニメーションはありません。",
    },
    "no_preview_timeout": {
        "en": "No animation: the shader ran past the time limit.",
        "ja": "シェーダが制限時間内に終わらなかったためアニメーションはありません。",
    },
    "no_preview_other": {
        "en": "No animation: the shader could not be run to the end.",
        "ja": "シェーダを最後まで実行できなかったためアニメーションはありません。",
    },
    "parts": {"en": "How the score is made", "ja": "得点の内訳"},
    "points": {"en": "{points} / {max} points", "ja": "{points} / {max} 点"},
    "frames_of_part": {"en": "{passed} of {total} frames pass", "ja": "{total} 枚中 {passed} 枚が一致"},
    "frame_passed": {"en": "matches", "ja": "一致"},
    "frame_failed": {"en": "differs", "ja": "不一致"},
    "alt_yours": {
        "en": "Your shader's picture for {set} at {angle}°",
        "ja": "{set}・{angle}° でのあなたのシェーダの画像",
    },
    "alt_reference": {
        "en": "The reference picture for {set} at {angle}°",
        "ja": "{set}・{angle}° での正解の画像",
    },
    "alt_difference": {
        "en": "Where yours differs from the reference for {set} at {angle}° (log scale heat map)",
        "ja": "{set}・{angle}° であなたの画像が正解と違う場所（対数目盛のヒートマップ）",
    },
    "compare": {"en": "Yours, the reference and the difference", "ja": "あなたの画像・正解・差"},
    "compare_choose": {"en": "Show the set", "ja": "表示するセット"},
    "legend_caption": {
        "en": "Difference per pixel: the largest of R, G and B, on a log scale from 10⁻⁴ (black) "
        "to 1 (pale yellow). The green mark is the tolerance {tolerance}: a frame matches when "
        "every vertex is within it.",
        "ja": "画素ごとの差（R・G・B のうち最大のもの）。10⁻⁴（黒）から 1（淡黄）までの対数目盛です。"
        "緑の印は許容誤差 {tolerance} で、すべての頂点がこれ以内ならそのフレームは一致です。",
    },
    "tolerance": {"en": "tolerance", "ja": "許容誤差"},
    "enlarge": {"en": "Enlarge", "ja": "拡大"},
    "close_button": {"en": "Close", "ja": "閉じる"},
    "previous": {"en": "Previous", "ja": "前へ"},
    "next": {"en": "Next", "ja": "次へ"},
    "play": {"en": "Play", "ja": "再生"},
    "pause": {"en": "Pause", "ja": "一時停止"},
    "preview_yours": {"en": "Your shader", "ja": "あなたのシェーダ"},
    "preview_reference": {"en": "Reference", "ja": "正解"},
    "preview_loading": {"en": "Loading the animation…", "ja": "アニメーションを読み込み中…"},
    "pictures_pending": {"en": "Drawing the pictures…", "ja": "画像を描いています…"},
    "submitted_by": {"en": "Submitted by", "ja": "提出者"},
    "submitted_at": {"en": "Submitted", "ja": "提出日時"},
    "stage_uploading": {"en": "Uploading…", "ja": "アップロード中…"},
    "stage_queued": {"en": "Queued: waiting for a grader…", "ja": "順番待ち: 採点を待っています…"},
    "stage_compiling": {"en": "Compiling your shader…", "ja": "シェーダをコンパイルしています…"},
    "stage_running": {
        "en": "Running your shader on the course's frames…",
        "ja": "授業のフレームでシェーダを実行しています…",
    },
    "stage_scoring": {
        "en": "Comparing with the reference and looking for mistakes…",
        "ja": "正解と比べて、誤りを調べています…",
    },
    "stage_lost": {
        "en": "The connection to the grader was lost; reload the page.",
        "ja": "採点サーバとの接続が切れました。ページを再読み込みしてください。",
    },
    "history": {
        "en": "Your recent submissions (kept in this browser)",
        "ja": "最近の提出（このブラウザに保存）",
    },
    "history_empty": {"en": "None yet.", "ja": "まだありません。"},
    "history_clear": {"en": "Forget this list", "ja": "この一覧を消す"},
    "verdict_pending": {"en": "not graded yet", "ja": "未採点"},
    "verdict_error": {"en": "not graded", "ja": "採点できず"},
    "empty_file": {
        "en": "The file is empty: choose your ggsample10.vert.",
        "ja": "ファイルが空です。ggsample10.vert を選んでください。",
    },
    "binary_file": {
        "en": "This is not a text file ({kind}): upload the shader's source file, ggsample10.vert.",
        "ja": "テキストファイルではありません（{kind}）。シェーダのソースファイル ggsample10.vert を"
        "アップロードしてください。",
    },
    "too_big": {
        "en": "The file has {size} bytes, more than the limit of {limit}: upload only your vertex shader.",
        "ja": "ファイルが {size} バイトあり、上限の {limit} バイトを超えています。"
        "頂点シェーダだけをアップロードしてください。",
    },
    "not_found_title": {"en": "No such submission", "ja": "その提出は見つかりません"},
    "not_found_text": {
        "en": "The link is wrong, or the result is no longer kept. Upload your shader again.",
        "ja": "リンクが間違っているか、結果がもう保存されていません。シェーダをもう一度提出してください。",
    },
    "line_link": {"en": "line {n}", "ja": "{n} 行目"},
    "source_note": {
        "en": "The lines the grader points at are marked; choose a finding above to jump to its line.",
        "ja": "指摘のある行に印を付けています。上の指摘を選ぶとその行に移ります。",
    },
    "formula_yours": {"en": "your shader", "ja": "あなたの式"},
    "formula_slide": {"en": "the slide", "ja": "スライドの式"},
    "no_terms": {"en": "nothing (no effect)", "ja": "なし（効果なし）"},
    "favicon_title": {"en": "grader", "ja": "採点"},
    "skip": {"en": "Skip to the result", "ja": "結果へ移動"},
}


def strings(lang: str) -> dict[str, str]:
    return {key: value.get(lang, value["en"]) for key, value in UI.items()}
