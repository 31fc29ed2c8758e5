"""The grading worksheet's column names as Moodle writes them, per language pack.

Moodle writes the worksheet's header row in the language of the teacher who downloads it
(mod/assign/gradingtable.php): the identifier column is assign's `recordid` string, its
values `hiddenuser` + the participant's number ("Participant 1234", "参加者1234"), the
grade core's `gradenoun`, the maximum assign's `maxgrade`, the feedback column the
comments plugin's name (assignfeedback_comments' `pluginname`).  The values below are
those strings in the language packs of Moodle 4.x/5.x (AMOS's export, June 2026), plus
the English of older Moodles.  A language not listed is still read: the columns are
then found by what they hold (app.exports.worksheet_columns).
"""

from __future__ import annotations

from typing import NamedTuple


class Headers(NamedTuple):
    identifier: str  # assign | recordid
    participant: str  # assign | hiddenuser: the identifier values' prefix
    grade: str  # core | gradenoun
    maximum: str  # assign | maxgrade
    feedback: str  # assignfeedback_comments | pluginname


# (Moodle's name of the pack, its strings): a table of data, not a message of ours
PACKS: tuple[tuple[str, Headers], ...] = (
    ("ar", Headers("المُعرَّف", "المشارك", "الدرجة", "أعلى تقدير", "تعليقات الإفادة")),
    (
        "ca",
        Headers(
            "Identificador", "Participant", "Qualificació", "Qualificació màxima", "Comentaris de retroacció."
        ),
    ),
    ("de", Headers("ID", "Teilnehmer/in", "Bewertung", "Bestwertung", "Feedback als Kommentar")),
    ("el", Headers("Αναγνωριστικό", "Συμμετέχων", "Βαθμός", "Μέγιστος Βαθμός", "Σχόλια ανατροφοδότησης")),
    ("en", Headers("Identifier", "Participant", "Grade", "Maximum grade", "Feedback comments")),
    (
        "es",
        Headers(
            "Identificador",
            "Participante",
            "Calificación",
            "Calificación máxima",
            "Comentarios de retroalimentación",
        ),
    ),
    (
        "eu",
        Headers(
            "Identifikatzailea", "Partaidea", "Kalifikazioa", "Gehieneko kalifikazioa", "Feedback-iruzkinak"
        ),
    ),
    ("fr", Headers("Identifiant", "Participant", "Note", "Note maximale", "Feedback par commentaires")),
    ("gl", Headers("Identificador", "Participante", "Cualificación", "Cualificación máxima", "Comentarios")),
    ("it", Headers("Identificativo", "Partecipante", "Valutazione", "Valutazione massima", "Commenti")),
    ("ja", Headers("ID", "参加者", "評点", "最大評点", "フィードバックコメント")),
    ("ko", Headers("식별자", "참가자", "성적", "최대 성적", "피드백 코멘트")),
    (
        "lt",
        Headers(
            "Identifikatorius",
            "Dalyvis",
            "Įvertinimas",
            "Didžiausias įvertinimas",
            "Grįžtamojo ryšio komentarai",
        ),
    ),
    ("nl", Headers("Identificatie", "Deelnemer", "Cijfer", "Maximaal cijfer", "Feedback tekstvak")),
    ("pt", Headers("Identificador", "Participante", "Avaliação", "Nota máxima", "Comentários de feedback")),
    ("ro", Headers("Identificator", "Participant", "Notă", "Notă maximă", "Comentarii de feedback")),
    ("ru", Headers("Идентификатор", "Участник", "Оценка", "Максимальная оценка", "Отзыв в виде комментария")),
    ("sv", Headers("Identifierare", "Deltagare", "Betyg", "Maxbetyg", "Återkopplingskommentarer")),
    ("tr", Headers("Tanımlayıcı", "Katılımcı", "Not", "Enyüksek not", "Geri bildirim yorumları")),
    ("uk", Headers("Ідентифікатор", "Учасник", "Оцінка", "Максимальна оцінка", "Відгук - коментарем")),
    ("ur", Headers("شناخت کنندہ", "شریک", "درجہ", "زیادہ سے زیادہ گریڈ", "تاثرات کے تبصرے")),
    ("zh_cn", Headers("标识符", "参与人", "成绩", "最高分", "反馈意见")),
)

# Older Moodles (3.x and before) wrote these; some sites' own packs keep them.
OLDER: tuple[Headers, ...] = (
    Headers("Identifier", "Participant", "Grade", "Maximum Grade", "Feedback comments"),
    Headers("識別子", "参加者", "評点", "最大評点", "フィードバックコメント"),
)


def every(field: str) -> frozenset[str]:
    """One field's names in every known pack, case-folded and stripped."""
    return frozenset(getattr(h, field).strip().casefold() for h in (*(h for _pack, h in PACKS), *OLDER))
