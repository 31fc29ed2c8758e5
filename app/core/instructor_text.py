"""Strings of the instructor's pages, in English and Japanese (the students' are in i18n.py)."""

from __future__ import annotations

INSTRUCTOR_UI: dict[str, dict[str, str]] = {
    "area": {"en": "Instructor area", "ja": "教員用ページ"},
    "login_heading": {"en": "Instructor login", "ja": "教員ログイン"},
    "login_help": {
        "en": "Enter the instructor token (GRADER_INSTRUCTOR_TOKEN; printed by the service at its "
        "first start and kept in the data directory's instructor-token file).",
        "ja": "教員用トークン（GRADER_INSTRUCTOR_TOKEN。初回起動時にサービスが表示し、"
        "データディレクトリの instructor-token ファイルに保存されています）を入力してください。",
    },
    "token": {"en": "Instructor token", "ja": "教員用トークン"},
    "login": {"en": "Log in", "ja": "ログイン"},
    "logout": {"en": "Log out", "ja": "ログアウト"},
    "login_wrong": {"en": "The token is wrong.", "ja": "トークンが違います。"},
    "batches": {"en": "Batches", "ja": "バッチ一覧"},
    "no_batches": {"en": "No batch yet.", "ja": "バッチはまだありません。"},
    "created": {"en": "Created", "ja": "作成日時"},
    "batch": {"en": "Batch", "ja": "バッチ"},
    "kind": {"en": "Kind", "ja": "種類"},
    "status": {"en": "Status", "ja": "状態"},
    "total": {"en": "Items", "ja": "件数"},
    "done": {"en": "Graded", "ja": "採点済"},
    "passed": {"en": "Passed", "ja": "合格"},
    "failed": {"en": "Not passed", "ja": "不合格"},
    "queued": {"en": "Queued", "ja": "待機中"},
    "running": {"en": "Grading", "ja": "採点中"},
    "state_done": {"en": "Done", "ja": "完了"},
    "upload_heading": {"en": "Grade a new batch", "ja": "新しいバッチを採点"},
    "upload_help": {
        "en": "Moodle: Assignment → View all submissions → Download all submissions, and upload that zip "
        "here. Any zip of .vert files, or several .vert files, works too.",
        "ja": "Moodle: 課題 → すべての提出を表示 → すべての提出をダウンロード で得た zip をここにアップロード"
        "してください。.vert ファイルの zip や複数の .vert ファイルでも構いません。",
    },
    "upload": {"en": "Upload and grade", "ja": "アップロードして採点"},
    "uploading": {"en": "Uploading…", "ja": "アップロード中…"},
    "no_file": {"en": "Choose a zip or .vert files first.", "ja": "zip か .vert ファイルを選んでください。"},
    "progress": {"en": "Progress", "ja": "進捗"},
    "results": {"en": "Submissions", "ja": "提出"},
    "student": {"en": "Student", "ja": "学生"},
    "file": {"en": "File", "ja": "ファイル"},
    "score": {"en": "Score", "ja": "得点"},
    "verdict": {"en": "Verdict", "ja": "判定"},
    "diagnosis": {"en": "Main diagnosis", "ja": "主な指摘"},
    "page": {"en": "Result page", "ja": "結果"},
    "open": {"en": "open", "ja": "開く"},
    "filter": {"en": "Filter", "ja": "絞り込み"},
    "all": {"en": "all", "ja": "すべて"},
    "pending": {"en": "not graded yet", "ja": "未採点"},
    "sort_help": {"en": "Click a column heading to sort.", "ja": "列見出しをクリックで並べ替え。"},
    "plots": {"en": "Charts", "ja": "グラフ"},
    "histogram": {"en": "Scores", "ja": "得点の分布"},
    "codes": {"en": "Diagnosis codes", "ja": "指摘コードの件数"},
    "count": {"en": "submissions", "ja": "提出数"},
    "empty": {"en": "nothing graded yet", "ja": "採点済みの提出はまだありません"},
    "downloads": {"en": "Downloads", "ja": "ダウンロード"},
    "results_csv": {"en": "results.csv (Excel)", "ja": "results.csv（Excel 用）"},
    "results_json": {"en": "results.json", "ja": "results.json"},
    "worksheet_heading": {"en": "Fill Moodle's grading worksheet", "ja": "Moodle の評定ワークシートに記入"},
    "worksheet_help": {
        "en": "Moodle: Assignment → View all submissions → Grading action: Download grading worksheet. "
        "Upload it here; you get it back with Grade and Feedback comments filled. "
        "Then Grading action: Upload grading worksheet.",
        "ja": "Moodle: 課題 → すべての提出を表示 → 評定操作「評定ワークシートをダウンロードする」で得た CSV "
        "をここにアップロードすると、評点とフィードバックコメントを記入して返します。それを評定操作"
        "「評定ワークシートをアップロードする」で戻してください。",
    },
    "worksheet": {"en": "Fill the worksheet", "ja": "ワークシートに記入"},
    "language": {"en": "Feedback language", "ja": "フィードバックの言語"},
    "both": {"en": "both", "ja": "両方"},
    "regrade": {"en": "Regrade every item", "ja": "すべて採点し直す"},
    "regrade_help": {
        "en": "Grades every item again with the current settings and coefficient sets.",
        "ja": "現在の設定と係数セットですべての提出を採点し直します。",
    },
    "similar": {"en": "Similar submissions", "ja": "類似した提出"},
    "similar_help": {
        "en": "Pairs whose own code (the template's lines left out) is the same apart from comments, "
        "whitespace and names. A pair is a reason to look, not a verdict.",
        "ja": "テンプレートの行を除いた各自のコードが、コメント・空白・名前の違いを除いて同じ組です。"
        "確認のきっかけであり、判定ではありません。",
    },
    "threshold": {"en": "At least", "ja": "類似度の下限"},
    "show": {"en": "Show", "ja": "表示"},
    "similarity": {"en": "Similarity", "ja": "類似度"},
    "similar_more": {
        "en": "%d more pairs: raise the threshold, or read them all from the API (similar).",
        "ja": "ほかに %d 組あります。下限を上げるか、API（similar）ですべて読んでください。",
    },
    "similar_wait": {"en": "Comparing the submissions…", "ja": "提出を比較しています…"},
    "no_similar": {"en": "No pair above the threshold.", "ja": "下限を超える組はありません。"},
    "diff": {"en": "side-by-side diff", "ja": "並べて比較"},
    "api": {"en": "API documentation", "ja": "API ドキュメント"},
    "back": {"en": "All batches", "ja": "バッチ一覧へ"},
    "for_instructors": {"en": "For instructors and scripts", "ja": "教員・スクリプト向け"},
    "for_instructors_text": {
        "en": "Instructors grade a whole class from Moodle in the instructor area (log in with the "
        "instructor token) or over the REST API; CI checks a file with one curl line.",
        "ja": "教員は教員用ページ（教員用トークンでログイン）または REST API で Moodle の提出を"
        "まとめて採点できます。CI では curl 1 行でファイルを検査できます。",
    },
    "moodle_step_1": {
        "en": "Moodle: View all submissions → Download all submissions; upload the zip as a new batch.",
        "ja": "Moodle:「すべての提出を表示」→「すべての提出をダウンロード」で得た zip を新しいバッチとして"
        "アップロードします。",
    },
    "moodle_step_2": {
        "en": "Watch the batch page until it is done: scores, common mistakes, similar submissions.",
        "ja": "バッチのページで採点の完了を待ちます。得点の分布、多い誤り、類似した提出が見られます。",
    },
    "moodle_step_3": {
        "en": "Moodle: Download grading worksheet; fill it on the batch page; upload it back to Moodle.",
        "ja": "Moodle で評定ワークシートをダウンロードし、バッチのページで記入して Moodle に"
        "アップロードし直します。",
    },
}


def instructor_strings(lang: str) -> dict[str, str]:
    return {key: value.get(lang, value["en"]) for key, value in INSTRUCTOR_UI.items()}
