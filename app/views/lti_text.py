"""Strings of the LTI pages (the refusal, the student's launched page, the workspace)."""

from __future__ import annotations

from app.views.i18n import Phrasebook
from grader import Text

LTI_UI = Phrasebook(
    {
        "refused_title": Text("The launch was refused", "起動を受け付けられませんでした"),
        "reason": Text("Reason", "理由"),
        "what_to_do": Text("What to do", "どうすればよいか"),
        "code": Text("Code", "コード"),
        "signed_in_as": Text("Signed in from the course as", "コースからのログイン:"),
        "activity": Text("Activity", "活動"),
        "graded_back": Text(
            "Your grade is sent to the course's gradebook when your upload is graded.",
            "提出が採点されると、成績はコースの評定表に送られます。",
        ),
        "opening": Text("Opening the activity's workspace…", "活動の作業画面を開いています…"),
        "open": Text("Open the workspace", "作業画面を開く"),
        "framed_title": Text("The workspace opens in its own window", "作業画面は別のウィンドウで開きます"),
        "framed_help": Text(
            "Inside the course page the instructor's login cannot be kept: the button opens a new window.",
            "コースのページの中では教員のログインを保てないため、ボタンで新しいウィンドウに開きます。",
        ),
        "workspace": Text("Activity workspace", "活動の作業画面"),
        "course": Text("Course", "コース"),
        "policy": Text("Grade sent to the gradebook", "評定表に送る成績"),
        "policy_latest": Text("the latest graded attempt", "最後に採点された提出"),
        "policy_best": Text("the best attempt", "最高点の提出"),
        "save": Text("Save", "保存"),
        "student": Text("Student", "学生"),
        "attempts": Text("Attempts", "提出回数"),
        "latest": Text("Latest", "最新"),
        "best": Text("Best", "最高"),
        "sent": Text("Gradebook", "評定表"),
        "state_sent": Text("sent", "送信済み"),
        "state_pending": Text("pending", "送信待ち"),
        "state_held": Text(
            "held until the release (pending posted)", "公開日時まで保留（採点待ちとして送信済み）"
        ),
        "state_none": Text("—", "—"),
        "result": Text("Result", "結果"),
        "open_result": Text("open", "開く"),
        "no_students": Text(
            "No student has launched this activity yet.", "この活動を開いた学生はまだいません。"
        ),
        "not_submitted": Text("Not submitted yet (course roster)", "未提出（コースの名簿）"),
        "roster_unavailable": Text(
            "The course roster could not be read from the platform.",
            "プラットフォームからコースの名簿を読めませんでした。",
        ),
        "place_title": Text("Add the grader's activity to the course", "採点サービスの活動をコースに追加"),
        "place_help": Text(
            "This adds the SH irradiance assignment, graded out of 100, with its own gradebook column.",
            "SH 放射照度の課題（100 点満点、評定表に専用の列）をコースに追加します。",
        ),
        "place": Text("Add this activity", "この活動を追加"),
        "registered_title": Text("The grader is registered", "採点サービスを登録しました"),
        "storage_title": Text("Opening the activity", "活動を開いています"),
        "storage_wait": Text(
            "Checking this launch with the course page (a moment).",
            "コースのページとこの起動を確かめています（少しお待ちください）。",
        ),
        "storage_continue": Text("Continue", "続ける"),
        "storage_noscript": Text(
            "This step needs JavaScript. Turn it on, or open the activity in a new window.",
            "この手順には JavaScript が必要です。有効にするか、活動を新しいウィンドウで開いてください。",
        ),
        "registered_help": Text(
            "The platform can now launch the grader; close this window if it stays open.",
            "プラットフォームから採点サービスを起動できるようになりました。この画面が閉じない場合は閉じてください。",
        ),
        "activities": Text("Course activities (LTI)", "コースの活動（LTI）"),
        "activities_help": Text(
            "Activities that a course's platform has launched (docs/lti.md); each opens its workspace.",
            "コースのプラットフォームから起動された活動です（docs/lti.md）。それぞれ作業画面が開きます。",
        ),
        "submitted": Text("Students who submitted", "提出した学生"),
        "no_activities": Text(
            "No course has launched the grader yet.", "まだどのコースからも起動されていません。"
        ),
        "everyone_submitted": Text("Everyone on the roster has submitted.", "名簿の全員が提出済みです。"),
    }
)


def lti_strings(lang: str) -> dict[str, str]:
    return LTI_UI.in_language(lang)
