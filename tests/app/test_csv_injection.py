"""No exported cell starts a formula (OWASP CSV injection), whatever students name things.

Issue 11, item 8: a Moodle folder or a file named `=HYPERLINK(...)` or `+cmd|...` landed as
a raw cell in results.csv.
"""

from __future__ import annotations

import csv
import io
import zipfile

import pytest
from fastapi.testclient import TestClient

from app.exports.csvsafe import FORMULA_STARTS, safe_cell
from app.exports.worksheet import fill_worksheet
from tests.utils.web import AUTH, EXAMPLES, wait_batch

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()
# What students could call themselves (Moodle's folder) or their file; none holds a "/",
# which a zip would take for a folder.
HOSTILE_NAMES = [
    '=HYPERLINK("http:evil.example","click")',
    "+cmd|'calc.exe'!A0",
    "-2+3+cmd|'calc.exe'!A0",
    "@SUM(1+1)*cmd|'calc.exe'!A0",
    "\t=1+1",
    "\r=1+1",
]


@pytest.mark.parametrize("value", ["=1", "+1", "-1", "@x", "\tx", "\rx"])
def test_every_formula_start_gets_a_quote(value: str) -> None:
    assert safe_cell(value) == "'" + value


@pytest.mark.parametrize("value", ["", "a=b", "Aiko Tanaka", "1.5", "'=1", " =1", "合格: 100/100"])
def test_other_text_is_left_alone(value: str) -> None:
    assert safe_cell(value) == value


def _cells_of(text: str) -> list[list[str]]:
    return list(csv.reader(io.StringIO(text)))


def test_results_csv_has_no_cell_that_starts_a_formula(client: TestClient) -> None:
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        for k, name in enumerate(HOSTILE_NAMES):
            z.writestr(f"{name}_{2000 + k}_assignsubmission_file_/{name}.vert", SOURCE)
    created = client.post("/api/batches", files={"archive": ("m.zip", archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202 and created.json()["kind"] == "moodle", created.text
    batch = created.json()["id"]
    wait_batch(client, batch)

    answer = client.get(f"/api/batches/{batch}/results.csv", headers=AUTH)
    assert answer.status_code == 200
    rows = _cells_of(answer.content.decode("utf-8-sig"))
    header, body = rows[0], rows[1:]
    assert len(body) == len(HOSTILE_NAMES)
    for row in body:
        for cell in row:
            assert not cell.startswith(FORMULA_STARTS), (header, row)
    names = {row[header.index("name")] for row in body}
    assert names == {"'" + name for name in HOSTILE_NAMES}  # quoted, not lost or changed
    files = {row[header.index("file")] for row in body}
    assert files == {"'" + name + ".vert" for name in HOSTILE_NAMES}
    # JSON is not a spreadsheet: results.json keeps the names as they are
    results = client.get(f"/api/batches/{batch}/results.json", headers=AUTH).json()["results"]
    assert {r["name"] for r in results} == set(HOSTILE_NAMES)


def test_worksheet_feedback_cells_never_start_a_formula() -> None:
    worksheet = (
        "\ufeffIdentifier,Full name,Grade,Maximum Grade,Feedback comments\n"
        "Participant 1,A,,100,\nParticipant 2,B,,100,\nParticipant 3,C,,100,\n"
    ).encode()
    grades = {"1": (100.0, "=HYPERLINK(1)"), "2": (50.0, "-see line 3"), "3": (0.0, "fine text")}
    filled = fill_worksheet(worksheet, grades)
    assert filled.rows == 3
    rows = {r[0]: r for r in _cells_of(filled.data.decode("utf-8-sig"))[1:]}
    assert rows["Participant 1"][4] == "'=HYPERLINK(1)"
    assert rows["Participant 2"][4] == "'-see line 3"
    assert rows["Participant 3"][4] == "fine text"
    assert rows["Participant 2"][2] == "50.00"  # the grade stays a number
