"""Strings of the instructor's pages, in English and Japanese (the students' are in i18n.py)."""

from __future__ import annotations

from app.views.i18n import Phrasebook
from grader import Text

INSTRUCTOR_UI = Phrasebook(
    {
        "area": Text("Instructor area", "教員用ページ"),
        "login_heading": Text("Instructor login", "教員ログイン"),
        "login_help": Text(
            "Enter the instructor token (GRADER_INSTRUCTOR_TOKEN; printed by the service at its "
            "first start and kept in the data directory's instructor-token file).",
            "教員用トークン（GRADER_INSTRUCTOR_TOKEN。初回起動時にサービスが表示し、"
            "データディレクトリの instructor-token ファイルに保存されています）を入力してください。",
        ),
        "token": Text("Instructor token", "教員用トークン"),
        "login": Text("Log in", "ログイン"),
        "logout": Text("Log out", "ログアウト"),
        "login_wrong": Text("The token is wrong.", "トークンが違います。"),
        "batches": Text("Batches", "バッチ一覧"),
        "lti_activities": Text("Course activities (LTI)", "コースの活動（LTI）"),
        "no_batches": Text("No batch yet.", "バッチはまだありません。"),
        "created": Text("Created", "作成日時"),
        "batch": Text("Batch", "バッチ"),
        "kind": Text("Kind", "種類"),
        "status": Text("Status", "状態"),
        "total": Text("Items", "件数"),
        "done": Text("Graded", "採点済"),
        "passed": Text("Passed", "合格"),
        "failed": Text("Not passed", "不合格"),
        "queued": Text("Queued", "待機中"),
        "running": Text("Grading", "採点中"),
        "state_done": Text("Done", "完了"),
        "upload_heading": Text("Grade a new batch", "新しいバッチを採点"),
        "upload_help": Text(
            "Moodle: Assignment → View all submissions → Download all submissions, and upload that zip "
            "here. Any zip of .vert files, or several .vert files, works too.",
            "Moodle: 課題 → すべての提出を表示 → すべての提出をダウンロード で得た zip をここにアップロード"
            "してください。.vert ファイルの zip や複数の .vert ファイルでも構いません。",
        ),
        "upload": Text("Upload and grade", "アップロードして採点"),
        "uploading": Text("Uploading…", "アップロード中…"),
        "no_file": Text("Choose a zip or .vert files first.", "zip か .vert ファイルを選んでください。"),
        "progress": Text("Progress", "進捗"),
        "results": Text("Submissions", "提出"),
        "student": Text("Student", "学生"),
        "file": Text("File", "ファイル"),
        "score": Text("Score", "得点"),
        "verdict": Text("Verdict", "判定"),
        "diagnosis": Text("Main diagnosis", "主な指摘"),
        "page": Text("Result page", "結果"),
        "open": Text("open", "開く"),
        "filter": Text("Filter", "絞り込み"),
        "all": Text("all", "すべて"),
        "pending": Text("not graded yet", "未採点"),
        "sort_help": Text("Click a column heading to sort.", "列見出しをクリックで並べ替え。"),
        "plots": Text("Charts", "グラフ"),
        "histogram": Text("Scores", "得点の分布"),
        "codes": Text("Diagnosis codes", "指摘コードの件数"),
        "count": Text("submissions", "提出数"),
        "empty": Text("nothing graded yet", "採点済みの提出はまだありません"),
        "downloads": Text("Downloads", "ダウンロード"),
        "results_csv": Text("results.csv (Excel)", "results.csv（Excel 用）"),
        "results_json": Text("results.json", "results.json"),
        "worksheet_heading": Text("Fill Moodle's grading worksheet", "Moodle の評定ワークシートに記入"),
        "worksheet_help": Text(
            "Moodle: Assignment → View all submissions → Grading action: Download grading worksheet. "
            "Upload it here; you get it back with Grade and Feedback comments filled. "
            "Then Grading action: Upload grading worksheet.",
            "Moodle: 課題 → すべての提出を表示 → 評定操作「評定ワークシートをダウンロードする」で得た CSV "
            "をここにアップロードすると、評点とフィードバックコメントを記入して返します。それを評定操作"
            "「評定ワークシートをアップロードする」で戻してください。",
        ),
        "worksheet": Text("Fill the worksheet", "ワークシートに記入"),
        "language": Text("Feedback language", "フィードバックの言語"),
        "both": Text("both", "両方"),
        "regrade": Text("Regrade every item", "すべて採点し直す"),
        "regrade_help": Text(
            "Grades every item again with the current settings and coefficient sets.",
            "現在の設定と係数セットですべての提出を採点し直します。",
        ),
        "similar": Text("Similar submissions", "類似した提出"),
        "similar_help": Text(
            "Pairs whose own code (the template's statements left out) is the same apart from comments, "
            "layout, names and the order of statements and terms. Read it against the class median: "
            "correct answers are alike. A pair is a reason to look, not a verdict.",
            "テンプレートの文を除いた各自のコードが、コメント・書式・名前・文や項の順序の違いを除いて"
            "同じ組です。正解どうしは似るので、クラスの中央値と比べてください。"
            "確認のきっかけであり、判定ではありません。",
        ),
        "threshold": Text("At least", "類似度の下限"),
        "show": Text("Show", "表示"),
        "similarity": Text("Similarity", "類似度"),
        "similar_more": Text(
            "%d more pairs: raise the threshold, or read them all from the API (similar).",
            "ほかに %d 組あります。下限を上げるか、API（similar）ですべて読んでください。",
        ),
        "similar_wait": Text("Comparing the submissions…", "提出を比較しています…"),
        "no_similar": Text("No pair above the threshold.", "下限を超える組はありません。"),
        "diff": Text("side-by-side diff", "並べて比較"),
        "diff_too_slow": Text(
            "Shown line by line (line k beside line k, differing lines marked): aligning these two "
            "files took longer than {bound} s.",
            "行ごとに並べて表示しています（k 行目どうし、違う行に印）。この 2 つのファイルの対応付けが "
            "{bound} 秒を超えました。",
        ),
        "diff_too_large": Text(
            "Too large to compare: a file has more than {lines} lines.",
            "大きすぎて比較できません。ファイルが {lines} 行を超えています。",
        ),
        "api": Text("API documentation", "API ドキュメント"),
        "back": Text("All batches", "バッチ一覧へ"),
        "for_instructors": Text("For instructors and scripts", "教員・スクリプト向け"),
        "for_instructors_text": Text(
            "Instructors grade a whole class from Moodle in the instructor area (log in with the "
            "instructor token) or over the REST API; CI checks a file with one curl line.",
            "教員は教員用ページ（教員用トークンでログイン）または REST API で Moodle の提出を"
            "まとめて採点できます。CI では curl 1 行でファイルを検査できます。",
        ),
        "moodle_step_1": Text(
            "Moodle: View all submissions → Download all submissions; upload the zip as a new batch.",
            "Moodle:「すべての提出を表示」→「すべての提出をダウンロード」で得た zip を新しいバッチとして"
            "アップロードします。",
        ),
        "moodle_step_2": Text(
            "Watch the batch page until it is done: scores, common mistakes, similar submissions.",
            "バッチのページで採点の完了を待ちます。得点の分布、多い誤り、類似した提出が見られます。",
        ),
        # -- beside a similar pair (issue 22) --
        "class_median": Text("class median %.3f", "クラスの中央値 %.3f"),
        "pair_unusual": Text(
            "%.0f %% of what they share few others have", "共通部分の %.0f %% はほかにほとんどない"
        ),
        "pair_same_mistake": Text("the same mistake", "同じ誤り"),
        "pair_comments": Text("%d identical comments", "同じコメント %d 件"),
        "moodle_step_3": Text(
            "Moodle: Download grading worksheet; fill it on the batch page; upload it back to Moodle.",
            "Moodle で評定ワークシートをダウンロードし、バッチのページで記入して Moodle に"
            "アップロードし直します。",
        ),
        # issue 22: labels, the regrade's question, the tables' scroll regions
        "batch_files_label": Text("Moodle zip or shader files", "Moodle の zip またはシェーダファイル"),
        "worksheet_file_label": Text("Grading worksheet (CSV)", "評定ワークシート（CSV）"),
        "regrade_confirm": Text(
            "Grade every item of this finished batch again? Its current results are replaced "
            "while it grades.",
            "採点の終わったこのバッチをすべて採点し直しますか？ 採点し直す間、今の結果は置き換わります。",
        ),
        "results_region": Text("Results table", "結果の表"),
        "batches_region": Text("Batches table", "バッチの表"),
        # The students' attempts (app/api/routes/students.py) and the release (batch page)
        "students": Text("Students", "学生ごとの提出"),
        "students_help": Text(
            "Every student who gave a name (or a Moodle participant id) on the upload page, and every "
            "participant of a Moodle batch: their attempts, the latest and the best.",
            "提出ページで名前（または Moodle の参加者 ID）を入力した学生と、Moodle のバッチの参加者全員の"
            "提出回数、最新の提出、最高点の提出です。",
        ),
        "no_students": Text("No student has a kept attempt yet.", "保存された提出のある学生はまだいません。"),
        "students_region": Text("Students (scrolls sideways)", "学生ごとの提出（横にスクロールできます）"),
        "attempts": Text("Attempts", "提出回数"),
        "latest": Text("Latest", "最新"),
        "best": Text("Best", "最高点"),
        "students_csv": Text("Students' attempts (CSV)", "学生ごとの提出（CSV）"),
        "student_key": Text("Key", "キー"),
        "submitted": Text("Submitted", "提出日時"),
        "origin": Text("From", "提出元"),
        "origin_upload": Text("self-check", "自己採点"),
        "origin_batch": Text("Moodle batch", "Moodle のバッチ"),
        "origin_lti": Text("LMS (LTI)", "LMS（LTI）"),
        "not_graded": Text("Not graded", "未採点"),
        "attempts_of": Text("Attempts of {name}", "{name} さんの提出"),
        "attempts_region": Text("Attempts (scrolls sideways)", "提出の一覧（横にスクロールできます）"),
        "release_heading": Text("When students see the hidden sets", "非公開セットの結果を学生に見せる日時"),
        "release_help": Text(
            "Before this time a student's result page shows the course sets and when the hidden sets "
            "are shown; you always see everything. Empty: the installation's default. The filled "
            "Moodle worksheet carries the whole grade and feedback: upload it after this time (or keep "
            "the grades hidden in Moodle until then).",
            "この日時より前は、学生の結果ページには授業のセットの結果と、非公開セットを表示する日時だけが"
            "出ます。教員にはいつもすべてが見えます。空欄のときはこのサービス全体の既定です。記入済みの"
            "Moodle 評定ワークシートには評点とフィードバックがすべて入っています。この日時より後に"
            "アップロードしてください（または Moodle 側でそれまで評点を非表示にしてください）。",
        ),
        "release_label": Text("Release at (your local time)", "公開日時（お使いの端末の時刻）"),
        "release_save": Text("Save", "保存"),
        "release_now": Text("Release now", "今すぐ公開"),
        "release_default": Text("Use the default", "既定に戻す"),
        "release_current": Text("Now:", "現在:"),
        "release_at_once": Text("shown at once", "すぐに表示"),
        "release_until": Text("held until", "公開日時"),
        "release_released": Text("released", "公開済み"),
        "release_saved": Text("Saved.", "保存しました。"),
        "participant": Text("participant {id}", "参加者 {id}"),  # Moodle's identifier, as it reads there
    }
)


def owner_of(name: str | None, participant_id: str | None, lang: str) -> str:
    """Who handed a file in, as the instructor knows them: Moodle's full name and
    participant id ("渡辺 太郎 (参加者 1234)"), either alone, or "" when neither is known."""
    participant = INSTRUCTOR_UI.text("participant", lang).format(id=participant_id) if participant_id else ""
    if name and participant:
        return f"{name} ({participant})"
    return name or participant


def instructor_strings(lang: str) -> dict[str, str]:
    return INSTRUCTOR_UI.in_language(lang)
