"""The grading worksheet as Moodles and spreadsheets really write it (issues 22 and 24):
headers in the teacher's language (a Japanese Moodle's `ID`, `評点`, `参加者1234`, a site's
own identity columns, a language we have no strings for), every encoding a spreadsheet
saves (UTF-8 with and without BOM, UTF-16 with BOM, Shift_JIS, Windows-1252), written back
in the same one or refused with a reason, and downloaded under the batch's name."""

from __future__ import annotations

import io
import zipfile
from collections.abc import Callable
from dataclasses import dataclass
from urllib.parse import quote

import httpx
import pytest
from fastapi.testclient import TestClient

from tests.utils.web import AUTH, EXAMPLES, wait_batch

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()
# The batch: participants of a class, Japanese names with a space as Moodle writes them.
CLASS = {"1207": "山田 太郎", "1342": "佐藤 花子", "1519": "Béatrice Müller", "1588": "田中 一郎"}
# 1588 adds x² + y² where the slide has x² − y²: a feedback with the formula's · and ²
WRONG = "1588"
ZIP_NAME = "ggsample10 第10回 課題-提出.zip"
FAMILY = ["佐藤", "鈴木", "高橋", "田中", "伊藤", "渡辺", "山本", "中村", "小林", "加藤"]
GIVEN = ["太郎", "花子", "一郎", "美咲", "翔太", "陽菜", "大輝", "さくら", "健太", "結衣"]
UTF8_BOM, UTF16_BOM = b"\xef\xbb\xbf", b"\xff\xfe"


@dataclass(frozen=True)
class Graded:
    client: TestClient
    id: str
    grades: dict[str, dict[str, tuple[str, str]]]  # lang -> participant -> (grade, feedback)


@pytest.fixture
def batch(make_local_client: Callable[..., TestClient]) -> Graded:
    client = make_local_client()
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        for pid, name in CLASS.items():
            source = SOURCE.replace(b"x * x - y * y", b"x * x + y * y") if pid == WRONG else SOURCE
            z.writestr(f"{name}_{pid}_assignsubmission_file_/ggsample10.vert", source)
    created = client.post("/api/batches", files={"archive": (ZIP_NAME, archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202, created.text
    batch_id = created.json()["id"]
    wait_batch(client, batch_id)
    grades = {}
    for lang in ("both", "en"):
        url = f"/api/batches/{batch_id}/results.json"
        rows = client.get(url, params={"lang": lang}, headers=AUTH).json()["results"]
        grades[lang] = {r["participant_id"]: (f"{r['score']:.2f}", r["feedback"]) for r in rows}
    assert grades["both"]["1207"][0] == "100.00" and grades["both"][WRONG][0] != "100.00"
    assert "·" in grades["both"][WRONG][1] and "²" in grades["both"][WRONG][1]
    return Graded(client, batch_id, grades)


def _others(count: int) -> list[tuple[str, str]]:
    """Participants of the course not in the batch: (number, name), names with a space."""
    return [(str(3000 + k), f"{FAMILY[k % 10]} {GIVEN[(k // 10) % 10]}") for k in range(count)]


def _php(value: str, delimiter: str = ",") -> str:
    """A field as PHP's fputcsv (Moodle) writes it."""
    if any(c in value for c in (delimiter, '"', " ", "\t", "\r", "\n", "\\")):
        return '"' + value.replace('"', '""') + '"'
    return value


def japanese_worksheet(
    count: int, filled: dict[str, tuple[str, str]] | None = None, delimiter: str = ","
) -> str:
    """As a Japanese Moodle 4.x writes it: its pack's headers, a site's own identity columns
    (a university ID, an e-mail), `参加者1234` identifiers, PHP's quoting; with `filled`,
    as it must come back: those participants' grade and feedback written, nothing else."""
    header = [
        "ID", "氏名", "学籍番号", "メールアドレス", "ステータス", "評点", "最大評点", "評点変更可",
        "最終更新日時 (提出)", "最終更新日時 (評定)", "フィードバックコメント",
    ]  # fmt: skip
    # the names as this Moodle shows them (the worksheet's names are not what matches a row)
    people = [*{**CLASS, "1519": "ミュラー ベアトリス"}.items(), *_others(count - len(CLASS))]
    lines = [delimiter.join(_php(h, delimiter) for h in header)]
    for pid, name in people:
        grade, feedback = (filled or {}).get(pid, ("", ""))
        cells = [f"参加者{pid}", name, f"2024{pid}", f"s{pid}@example.ac.jp", "提出済み - 評定済み", grade,
                 "100.00", "はい", "2024年 12月 20日(金曜日) 10:15", "-", feedback]  # fmt: skip
        lines.append(delimiter.join(_php(c, delimiter) for c in cells))
    return "\n".join(lines) + "\n"


def _post(client: TestClient, batch_id: str, data: bytes, lang: str = "both") -> httpx.Response:
    return client.post(
        f"/api/batches/{batch_id}/moodle-worksheet",
        params={"lang": lang},
        files={"worksheet": ("Grades.csv", data, "text/csv")},
        headers=AUTH,
    )


def test_a_japanese_moodles_worksheet_is_filled(batch: Graded) -> None:
    sheet = japanese_worksheet(200)
    answer = _post(batch.client, batch.id, sheet.encode())
    assert answer.status_code == 200, answer.text
    assert answer.headers["x-rows-filled"] == "4"
    assert answer.headers["content-type"] == "text/csv; charset=utf-8"
    # every byte as it came but the four rows' grade and feedback; the university's own
    # columns, the other 196 rows and the header untouched
    assert answer.content == japanese_worksheet(200, batch.grades["both"]).encode()
    feedback = batch.grades["both"]["1342"][1]
    assert feedback.startswith("合格: 100/100") and "Passed: 100/100" in feedback  # both languages


def test_the_filled_worksheet_downloads_as_the_batchs_name(batch: Graded) -> None:
    answer = _post(batch.client, batch.id, japanese_worksheet(120).encode())
    disposition = answer.headers["content-disposition"]
    stem = ZIP_NAME.removesuffix(".zip")
    assert f"filename*=UTF-8''{quote(stem + '.csv')}" in disposition
    assert 'filename="ggsample10 _10_ __-__.csv"' in disposition  # the ASCII fallback, no Grades.csv
    assert "grades.csv" not in disposition.lower()


def test_a_language_we_have_no_strings_for_is_read_by_what_its_columns_hold(batch: Graded) -> None:
    # Vietnamese (no pack of ours): the identifier, grade and maximum found by their values,
    # the comments by their place (last, after "Last modified (grade)"); a numeric
    # university ID column is neither the identifier nor the grade
    def sheet(filled: dict[str, tuple[str, str]], comments: bool = True) -> str:
        header = "Mã định danh,Họ và tên,Mã sinh viên,Trạng thái,Điểm,Điểm tối đa,Sửa được điểm,"
        header += "Sửa lần cuối (điểm)"
        people = [*CLASS.items(), *_others(150)]
        return f"{header}{',Nhận xét' if comments else ''}\n" + "".join(
            f'"Người tham gia {p}","{n}",{p}{p},"Đã nộp",{filled.get(p, ("", ""))[0]},10.00,Có,-'
            + (f",{_php(filled.get(p, ('', ''))[1])}" if comments else "")
            + "\n"
            for p, n in people
        )

    answer = _post(batch.client, batch.id, sheet({}).encode())
    assert answer.status_code == 200, answer.text
    assert answer.headers["x-rows-filled"] == "4"
    # out of a maximum of 10: 100 % is 10.00, the wrong answer's 10 % is 1.00
    tenths = {p: (f"{float(g) / 10:.2f}", f) for p, (g, f) in batch.grades["both"].items()}
    assert tenths["1207"][0] == "10.00" and tenths[WRONG][0] == "1.00"
    assert answer.content == sheet(tenths).encode()
    # no comments column (the plugin off): the grade alone, the "-" of the last column kept
    graded_only = _post(batch.client, batch.id, sheet({}, comments=False).encode())
    assert graded_only.status_code == 200, graded_only.text
    assert (
        graded_only.content == sheet({p: (g, "") for p, (g, _f) in tenths.items()}, comments=False).encode()
    )


# What each spreadsheet program saves the worksheet as, and the size of a class
ENCODINGS = [
    pytest.param("utf-8", b"", ",", 120, id="utf-8, 120"),
    pytest.param("utf-8", UTF8_BOM, ",", 300, id="utf-8 with BOM (Excel's CSV UTF-8), 300"),
    pytest.param("utf-16-le", UTF16_BOM, "\t", 250, id="utf-16 tab-separated (Excel's Unicode text), 250"),
    pytest.param("utf-16-le", UTF16_BOM, ",", 150, id="utf-16 with BOM, comma-separated (LibreOffice), 150"),
    pytest.param("cp932", b"", ",", 200, id="shift_jis (Japanese Excel's CSV), 200"),
]
CHARSETS = {"utf-8": "utf-8", "utf-16-le": "utf-16", "cp932": "windows-31j"}


@pytest.mark.parametrize(("codec", "bom", "delimiter", "count"), ENCODINGS)
def test_each_encoding_comes_back_in_itself(
    batch: Graded, codec: str, bom: bytes, delimiter: str, count: int
) -> None:
    data = bom + japanese_worksheet(count, delimiter=delimiter).encode(codec)
    answer = _post(batch.client, batch.id, data)
    assert answer.status_code == 200, answer.text
    assert answer.headers["x-rows-filled"] == "4"
    assert answer.headers["content-type"] == f"text/csv; charset={CHARSETS[codec]}"
    filled = dict(batch.grades["both"])
    if codec == "cp932":
        # Shift_JIS has no middle dot nor superscript two: the formula is respelled, not lost
        grade, feedback = filled[WRONG]
        respelled = feedback.replace("·", "・").replace("²", "^2")
        assert respelled != feedback
        filled[WRONG] = (grade, respelled)
    # byte for byte: the same mark, encoding and delimiter, four rows filled, nothing else moved
    assert answer.content == bom + japanese_worksheet(count, filled, delimiter).encode(codec)
    assert answer.content.decode(codec).count("\n") == count + 1  # no row lost or added


def _latin(filled: dict[str, tuple[str, str]]) -> str:
    """An English Moodle's worksheet as a French Excel saves it (Windows-1252)."""
    rows = [("1519", "Béatrice Müller"), *((str(p), f"Zoë Lefèvre {p}") for p in range(4000, 4150))]
    return (
        "Identifier,Full name,Status,Grade,Maximum grade,Grade can be changed,"
        '"Last modified (grade)","Feedback comments"\n'
        + "".join(
            f'"Participant {p}","{n}",Submitted,{filled.get(p, ("", ""))[0]},100.00,Yes,-,'
            f"{_php(filled.get(p, ('', ''))[1])}\n"
            for p, n in rows
        )
    )


def test_a_latin1_worksheet_refuses_japanese_feedback_and_takes_english(batch: Graded) -> None:
    data = _latin({}).encode("cp1252")
    refused = _post(batch.client, batch.id, data, lang="both")
    assert refused.status_code == 422
    error = refused.json()["error"]
    assert error["code"] == "feedback_not_encodable"
    assert "Participant 1519 (line 2 of the worksheet)" in error["message"]
    assert "Windows-1252" in error["message"] and "nothing was filled" in error["message"]
    assert "lang=en" in error["message"] and "CSV UTF-8" in error["message"]
    assert "参加者" not in error["message"] and "文字コード" in error["message_ja"]
    english = _post(batch.client, batch.id, data, lang="en")
    assert english.status_code == 200 and english.headers["x-rows-filled"] == "1"
    assert english.headers["content-type"] == "text/csv; charset=windows-1252"
    expected = _latin({"1519": batch.grades["en"]["1519"]})
    assert english.content == expected.encode("cp1252")  # é, ü and ë as they came: no ?
    assert batch.grades["en"]["1519"][1].startswith("Passed: 100/100")


def test_feedback_files_in_a_moodle_zip_are_not_submissions(
    make_local_client: Callable[..., TestClient],
) -> None:
    client = make_local_client()
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("山田 太郎_1207_assignsubmission_file_/ggsample10.vert", SOURCE)
        # the instructor's marked-up copy, returned to the student as a feedback file
        z.writestr("山田 太郎_1207_assignfeedback_file_/ggsample10.vert", SOURCE + b"// see line 30\n")
        z.writestr("佐藤 花子_1342_assignfeedback_file_/ggsample10-commented.vert", SOURCE)
    created = client.post("/api/batches", files={"archive": ("m.zip", archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202, created.text
    done = wait_batch(client, created.json()["id"])
    assert done["total"] == 1
    results = client.get(f"/api/batches/{created.json()['id']}/results.json", headers=AUTH).json()["results"]
    assert [(r["participant_id"], r["file"]) for r in results] == [("1207", "ggsample10.vert")]
