"""Japanese or English: from `?lang=`, then the `lang` cookie, then Accept-Language."""

from __future__ import annotations

from collections.abc import Mapping

from grader import Text

LANGUAGES = ("ja", "en")


class Phrasebook:
    """Pages' strings by key, each one `Text`; a page takes the whole book in its reader's
    language (the students' pages here, the instructor's in instructor_text.py)."""

    def __init__(self, texts: Mapping[str, Text]) -> None:
        self.texts = dict(texts)

    def __contains__(self, key: object) -> bool:
        return key in self.texts

    def text(self, key: str, lang: str) -> str:
        return self.texts[key].in_language(lang)

    def in_language(self, lang: str) -> dict[str, str]:
        return {key: text.in_language(lang) for key, text in self.texts.items()}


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
UI = Phrasebook(
    {
        "title": Text("SH irradiance homework grader", "SH 放射照度 課題 自動採点"),
        "course": Text("ggsample10: shading by the environment", "ggsample10: 環境による陰影付け"),
        "task_heading": Text("The task", "課題"),
        "task": Text(
            "Change the sample vertex shader, which shades the figure by Lambert's cosine law with "
            "one point light, to shade it by the spherical-harmonic approximation of the environment's "
            "irradiance. The coefficients are in the uniform array sh: sh[0] = L00, sh[1] = L1-1, "
            "sh[2] = L10, sh[3] = L11, sh[4] = L2-2, sh[5] = L2-1, sh[6] = L20, sh[7] = L21, sh[8] = L22. "
            "Upload ggsample10.vert.",
            "点光源 1 個のランバートの余弦則で陰影を付けているサンプルの頂点シェーダを、"
            "環境の放射照度マップの"
            "球面調和関数による近似で陰影を付けるように変更してください。"
            "係数は uniform 配列 sh に入っています: "
            "sh[0] = L00, sh[1] = L1-1, sh[2] = L10, sh[3] = L11, sh[4] = L2-2, sh[5] = L2-1, sh[6] = L20, "
            "sh[7] = L21, sh[8] = L22。ggsample10.vert をアップロードしてください。",
        ),
        "formula_note": Text(
            "with the unit eye-space normal n = (x, y, z) = normalize((mg * nv).xyz); "
            "the answer is idiff = kdiff * E.",
            "n = (x, y, z) は視点座標系の単位法線 normalize((mg * nv).xyz)。答えは idiff = kdiff * E です。",
        ),
        "upload_heading": Text("Upload your shader", "シェーダを提出"),
        "drop": Text(
            "Drop ggsample10.vert here, or choose the file",
            "ggsample10.vert をここにドロップするか、ファイルを選んでください",
        ),
        "choose": Text("Choose file", "ファイルを選択"),
        "student": Text("Name or student number (optional)", "名前または学籍番号（任意）"),
        "submit": Text("Grade", "採点する"),
        "uploading": Text("Uploading…", "アップロード中…"),
        "no_file": Text("Choose a file first.", "先にファイルを選んでください。"),
        "queued": Text("Waiting for a grader…", "採点の順番待ち…"),
        "running": Text("Grading…", "採点中…"),
        "done": Text("Graded", "採点済み"),
        "passed": Text("PASSED", "合格"),
        "failed": Text("NOT PASSED", "不合格"),
        "score": Text("Score", "得点"),
        "diagnoses": Text("What the grader found", "採点結果の説明"),
        "no_diagnoses": Text(
            "Nothing to report: the shader matches the reference.", "指摘はありません。正解と一致しています。"
        ),
        "source": Text("Your shader", "あなたのシェーダ"),
        "frames": Text("Graded frames", "採点したフレーム"),
        "set": Text("Coefficient set", "係数セット"),
        "angle": Text("Angle", "角度"),
        "error": Text("Max error", "最大誤差"),
        "pass": Text("Pass", "判定"),
        "yours": Text("Yours", "あなたの画像"),
        "reference": Text("Reference", "正解"),
        "difference": Text("Difference", "差"),
        "hidden_note": Text(
            "Hidden sets are graded too; their coefficients are not shown.",
            "非公開の係数セットでも採点しています。その係数は表示しません。",
        ),
        "preview": Text(
            "Animation (as the course program shows it: each set as graded, one a second)",
            "アニメーション（授業のプログラムと同じ表示: 採点した各セットを 1 秒ずつ）",
        ),
        "preview_none": Text(
            "No animation: the shader does not compile.",
            "シェーダがコンパイルできないためアニメーションはありません。",
        ),
        "json": Text("JSON report", "JSON レポート"),
        "again": Text("Upload another", "もう一度提出"),
        "line": Text("line", "行"),
        "sev_error": Text("error", "エラー"),
        "sev_warning": Text("warning", "警告"),
        "sev_info": Text("note", "情報"),
        "yes": Text("yes", "○"),
        "no": Text("no", "×"),
        "close": Text("Click to close", "クリックで閉じる"),
        "hidden_set": Text("hidden set {n}", "非公開セット {n}"),
        "positions_note": Text(
            "gl_Position must stay mc * pv: its largest error over all frames is {error} (relative to w).",
            "gl_Position は mc * pv のままにします。"
            "全フレームでの最大誤差は {error}（w に対する相対値）です。",
        ),
        "passed_explained": Text(
            "All {total} frames match the reference.", "{total} 枚すべてが正解と一致しました。"
        ),
        "failed_explained": Text(
            "{matched} of {total} frames match the reference.",
            "{total} 枚中 {matched} 枚が正解と一致しました。",
        ),
        # A failed verdict whose frames all match (gl_Position, an output left unwritten on
        # some path): the summary says so instead of "14 of 14 frames match" alone.
        "failed_all_frames_explained": Text(
            "The colours of all {total} frames match the reference, but the first error below "
            "fails the submission.",
            "{total} 枚すべての色は正解と一致していますが、下の最初のエラーのため不合格です。",
        ),
        "state_compile_error": Text("Compile error", "コンパイルエラー"),
        "state_link_error": Text("Link error", "リンクエラー"),
        "state_rejected": Text("File not accepted", "受け付けられないファイル"),
        "state_timeout": Text("Stopped after {seconds} s", "{seconds} 秒で停止"),
        "state_driver_crash": Text("The graphics driver stopped", "グラフィックスドライバが停止"),
        "state_loop_limit": Text("A loop does not end", "終わらないループ"),
        "state_output_not_written": Text("idiff is never written", "idiff が書かれていません"),
        "state_internal_error": Text("The grader failed", "採点プログラムの失敗"),
        "status_compile_error": Text(
            "The shader does not compile, so it was not run: fix the marked line and upload again.",
            "シェーダがコンパイルできないため実行していません。"
            "印の付いた行を直してもう一度提出してください。",
        ),
        "status_link_error": Text(
            "The shader compiles but does not fit the course program (its inputs, outputs or "
            "uniforms differ from the template's): keep the template's declarations.",
            "コンパイルはできましたが、授業のプログラムとつながりません（入力・出力・uniform "
            "がテンプレートと違います）。テンプレートの宣言のままにしてください。",
        ),
        "status_rejected": Text(
            "The file was not accepted as a shader source, so it was not compiled.",
            "シェーダのソースとして受け付けられなかったため、コンパイルしていません。",
        ),
        "status_timeout": Text(
            "Grading stopped after {seconds} s: the shader runs too long (look for a loop that "
            "never ends). It compiled; nothing is wrong with its syntax.",
            "{seconds} 秒で採点を止めました。シェーダの実行に時間がかかりすぎます（終わらない"
            "ループがないか確認してください）。コンパイルはできています。",
        ),
        "status_driver_crash": Text(
            "The graphics driver stopped while running this shader (deep recursion or huge "
            "arrays can do that). It compiled; simplify the shader.",
            "このシェーダの実行中にグラフィックスドライバが停止しました（深い再帰や巨大な配列で"
            "起こります）。コンパイルはできています。シェーダを簡単にしてください。",
        ),
        "status_loop_limit": Text(
            "A loop in the shader did not end; the expected shader needs no loop.",
            "シェーダのループが終わりませんでした。正解のシェーダにループは要りません。",
        ),
        "status_output_not_written": Text(
            "The shader never writes its output idiff.", "シェーダが出力 idiff に値を書いていません。"
        ),
        "status_internal_error": Text(
            "The grader failed on this submission. This is not your mistake: upload again later "
            "or tell your instructor.",
            "採点プログラムがこの提出で失敗しました。あなたの誤りではありません。"
            "しばらくしてからもう一度提出するか、教員に知らせてください。",
        ),
        "no_preview_compile_error": Text(
            "No animation: the shader does not compile.",
            "シェーダがコンパイルできないためアニメーションはありません。",
        ),
        "no_preview_link_error": Text(
            "No animation: the shader does not link with the course program.",
            "シェーダが授業のプログラムとつながらないためアニメーションはありません。",
        ),
        "no_preview_rejected": Text(
            "No animation: the file was not accepted.",
            "ファイルを受け付けなかったためアニメーションはありません。",
        ),
        "no_preview_timeout": Text(
            "No animation: the shader ran past the time limit.",
            "シェーダが制限時間内に終わらなかったためアニメーションはありません。",
        ),
        "no_preview_other": Text(
            "No animation: the shader could not be run to the end.",
            "シェーダを最後まで実行できなかったためアニメーションはありません。",
        ),
        "parts": Text("How the score is made", "得点の内訳"),
        "points": Text("{points} / {max} points", "{points} / {max} 点"),
        "frames_of_part": Text("{passed} of {total} frames pass", "{total} 枚中 {passed} 枚が一致"),
        "frame_passed": Text("matches", "一致"),
        "frame_failed": Text("differs", "不一致"),
        "alt_yours": Text(
            "Your shader's picture for {set} at {angle}°", "{set}・{angle}° でのあなたのシェーダの画像"
        ),
        "alt_reference": Text(
            "The reference picture for {set} at {angle}°", "{set}・{angle}° での正解の画像"
        ),
        "alt_difference": Text(
            "Where yours differs from the reference for {set} at {angle}° (log scale heat map)",
            "{set}・{angle}° であなたの画像が正解と違う場所（対数目盛のヒートマップ）",
        ),
        "compare": Text("Yours, the reference and the difference", "あなたの画像・正解・差"),
        "compare_choose": Text("Show the set", "表示するセット"),
        "legend_caption": Text(
            "Difference per pixel: the largest of R, G and B, on a log scale from 10⁻⁴ (black) "
            "to 1 (pale yellow). The green mark is the tolerance {tolerance}: a frame matches when "
            "every vertex is within it.",
            "画素ごとの差（R・G・B のうち最大のもの）。10⁻⁴（黒）から 1（淡黄）までの対数目盛です。"
            "緑の印は許容誤差 {tolerance} で、すべての頂点がこれ以内ならそのフレームは一致です。",
        ),
        "tolerance": Text("tolerance", "許容誤差"),
        "enlarge": Text("Enlarge", "拡大"),
        "close_button": Text("Close", "閉じる"),
        "previous": Text("Previous", "前へ"),
        "next": Text("Next", "次へ"),
        "play": Text("Play", "再生"),
        "pause": Text("Pause", "一時停止"),
        "preview_yours": Text("Your shader", "あなたのシェーダ"),
        "preview_reference": Text("Reference", "正解"),
        "preview_loading": Text("Loading the animation…", "アニメーションを読み込み中…"),
        "far_side": Text(
            "The largest error ({error}) is on the far side of the model at {angle}°, so these "
            "pictures do not show it: it faces the camera when the model is turned to about {turn}°.",
            "最大の誤差 ({error}) は {angle}° ではモデルの裏側にあるため、この画像には写りません。"
            "モデルを約 {turn}° まで回すとカメラの正面に来ます。",
        ),
        # on a phone a long formula comparison shows its differing terms first
        "formula_show_all": Text("Show all {n} terms", "すべての項 ({n} 個) を表示"),
        "formula_show_differing": Text("Show only the {n} differing terms", "違う項 ({n} 個) だけを表示"),
        "formula_folded": Text("only the differing terms are shown", "違う項だけを表示しています"),
        "far_side_short": Text(
            "Largest error on the far side (faces the camera at about {turn}°)",
            "最大の誤差は裏側（約 {turn}° で正面）",
        ),
        # the set the animation shows now (its poster: the first set), and where it is in the cycle
        "preview_showing": Text(
            "Showing set {n} of {total}: {set} (model turned {angle}°)",
            "表示中のセット {n} / {total}: {set}（モデルの回転 {angle}°）",
        ),
        "preview_poster": Text(
            "Before playing: {set}, yours beside the reference",
            "再生前の画像: {set}。あなたのシェーダと正解を並べています",
        ),
        "pictures_pending": Text("Drawing the pictures…", "画像を描いています…"),
        "submitted_by": Text("Submitted by", "提出者"),
        "submitted_at": Text("Submitted", "提出日時"),
        "stage_uploading": Text("Uploading…", "アップロード中…"),
        "stage_queued": Text("Queued: waiting for a grader…", "順番待ち: 採点を待っています…"),
        "stage_compiling": Text("Compiling your shader…", "シェーダをコンパイルしています…"),
        "stage_running": Text(
            "Running your shader on the course's frames…", "授業のフレームでシェーダを実行しています…"
        ),
        "stage_scoring": Text(
            "Comparing with the reference and looking for mistakes…", "正解と比べて、誤りを調べています…"
        ),
        "stage_lost": Text(
            "The connection to the grader was lost; reload the page.",
            "採点サーバとの接続が切れました。ページを再読み込みしてください。",
        ),
        "source_plain_too_slow": Text(
            "Shown without colours: colouring this file took longer than {bound} s (an unclosed "
            "/* comment or a very long line does that). The grade is not affected.",
            "色分けせずに表示しています。このファイルの色分けが {bound} 秒を超えました（閉じていない /* "
            "コメントやとても長い行が原因です）。採点には影響しません。",
        ),
        "source_plain_too_long": Text(
            "Shown without colours: the file has more than {lines} lines. The grade is not affected.",
            "色分けせずに表示しています。ファイルが {lines} 行を超えています。採点には影響しません。",
        ),
        "history": Text("Your recent submissions (kept in this browser)", "最近の提出（このブラウザに保存）"),
        "history_empty": Text("None yet.", "まだありません。"),
        "history_clear": Text("Forget this list", "この一覧を消す"),
        "verdict_pending": Text("not graded yet", "未採点"),
        # Before the hidden sets' release (app.exports.release)
        "withheld_title": Text(
            "Course sets: {matched} of {total} frames match", "授業のセット: {total} 枚中 {matched} 枚一致"
        ),
        "withheld_before": Text("Hidden sets: graded, shown after ", "非公開セット: 採点済み。"),
        "withheld_after": Text(".", " 以降に表示します。"),
        "hidden_part": Text("Hidden coefficient sets", "非公開の係数セット"),
        "withheld_findings": Text(
            "The findings are shown with the hidden sets' results.",
            "指摘は非公開セットの結果と一緒に表示します。",
        ),
        "verdict_withheld": Text("hidden sets shown after {date}", "非公開セットは {date} 以降に表示"),
        "history_server": Text(
            "Your submissions (kept on the server for {name})", "{name} さんの提出（サーバに保存）"
        ),
        "verdict_error": Text("not graded", "採点できず"),
        "empty_file": Text(
            "The file is empty: choose your ggsample10.vert.",
            "ファイルが空です。ggsample10.vert を選んでください。",
        ),
        "binary_file": Text(
            "This is not a text file ({kind}): upload the shader's source file, ggsample10.vert.",
            "テキストファイルではありません（{kind}）。シェーダのソースファイル ggsample10.vert を"
            "アップロードしてください。",
        ),
        "too_big": Text(
            "The file has {size} bytes, more than the limit of {limit}: upload only your vertex shader.",
            "ファイルが {size} バイトあり、上限の {limit} バイトを超えています。"
            "頂点シェーダだけをアップロードしてください。",
        ),
        "not_found_title": Text("No such submission", "その提出は見つかりません"),
        "not_found_text": Text(
            "The link is wrong, or the result is no longer kept. Upload your shader again.",
            "リンクが間違っているか、結果がもう保存されていません。シェーダをもう一度提出してください。",
        ),
        "line_link": Text("line {n}", "{n} 行目"),
        "source_note": Text(
            "The lines the grader points at are marked; choose a finding above to jump to its line.",
            "指摘のある行に印を付けています。上の指摘を選ぶとその行に移ります。",
        ),
        "formula_yours": Text("your shader", "あなたの式"),
        "formula_slide": Text("the slide", "スライドの式"),
        "no_terms": Text("nothing (no effect)", "なし（効果なし）"),
        "favicon_title": Text("grader", "採点"),
        "skip": Text("Skip to the result", "結果へ移動"),
        "skip_links": Text("Skip links", "移動リンク"),
        "skip_main": Text("Skip to the content", "本文へ移動"),
        "skip_verdict": Text("Skip to the verdict", "判定へ移動"),
        "skip_compare": Text("Skip to the picture comparison", "画像の比較へ移動"),
        "formula_region": Text(
            "The slide's formula (scrolls sideways)", "スライドの式（横にスクロールできます）"
        ),
        "meta_description": Text(
            "Upload your ggsample10 vertex shader (SH irradiance) and get its grade at once: the verdict, "
            "what is wrong and on which line, and your pictures beside the reference.",
            "ggsample10 の頂点シェーダ（SH 放射照度）をアップロードすると、すぐに採点します。判定、"
            "誤りとその行、参照画像との比較が見られます。",
        ),
    }
)


def strings(lang: str) -> dict[str, str]:
    return UI.in_language(lang)
