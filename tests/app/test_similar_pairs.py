"""The similar pairs of a Moodle class over HTTP (issue 22): each pair names both students
(Moodle's full name and participant id), its similarity to three decimals, the class's
median beside it; copies disguised by their comments, names, order and layout are found,
independent answers are not."""

from __future__ import annotations

import io
import statistics
import zipfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.app.test_instructor import login
from tests.utils.web import AUTH, EXAMPLES, wait_batch

SIMILAR = Path(__file__).resolve().parent / "similar"
ORIGINAL = (SIMILAR / "polynomial.vert").read_text()
ADDED = ORIGINAL.replace("  idiff = kdiff", "  irradiance = max(irradiance, vec3(0.0));\n  idiff = kdiff")
CLASS = {  # participant id: (Moodle's full name, the file)
    "1207": ("山田 太郎", ORIGINAL),
    "1342": ("佐藤 花子", (SIMILAR / "uncommented-renamed.vert").read_text()),  # 0.737 before
    "1519": ("鈴木 一郎", (SIMILAR / "swapped.vert").read_text()),
    "1588": ("高橋 美咲", ADDED),  # the original and one line of its own
    "1603": ("Béatrice Müller", (SIMILAR / "matrix-form.vert").read_text()),
    "1711": ("田中 翔太", (EXAMPLES / "ggsample10.vert").read_text()),
}
COPIES = {"1207", "1342", "1519", "1588"}


@pytest.fixture(scope="module")
def graded(make_local_client: Callable[..., TestClient]) -> tuple[TestClient, str]:
    client = make_local_client()
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        for pid, (name, text) in CLASS.items():
            z.writestr(f"{name}_{pid}_assignsubmission_file_/ggsample10.vert", text)
    created = client.post("/api/batches", files={"archive": ("week10.zip", archive.getvalue())}, headers=AUTH)
    assert created.status_code == 202, created.text
    wait_batch(client, created.json()["id"])
    return client, created.json()["id"]


def _pairs(client: TestClient, batch_id: str, minimum: float) -> list[dict[str, Any]]:
    answer = client.get(f"/api/batches/{batch_id}/similar", params={"min": minimum}, headers=AUTH)
    assert answer.status_code == 200, answer.text
    pairs: list[dict[str, Any]] = answer.json()
    return pairs


def test_each_pair_names_both_students(graded: tuple[TestClient, str]) -> None:
    client, batch_id = graded
    pairs = _pairs(client, batch_id, 0.8)
    # every two of the four copies, and nothing else
    assert sorted(tuple(sorted((p["participant_a"], p["participant_b"]))) for p in pairs) == sorted(
        tuple(sorted(two)) for two in [(a, b) for a in COPIES for b in COPIES if a < b]
    )
    results = client.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
    ids = {row["participant_id"]: row["submission_id"] for row in results}
    for pair in pairs:
        for side in "ab":
            pid = pair[f"participant_{side}"]
            assert pair[f"name_{side}"] == CLASS[pid][0]  # Moodle's full name
            assert pair[side] == ids[pid] and pair[f"file_{side}"] == "ggsample10.vert"
        assert pair["similarity"] >= 0.9


def test_similarity_has_three_decimals_and_the_class_median_beside_it(graded: tuple[TestClient, str]) -> None:
    client, batch_id = graded
    everything = _pairs(client, batch_id, 0.0)
    assert len(everything) == 15  # six students, every pair
    for pair in everything:
        assert pair["similarity"] == round(pair["similarity"], 3)
    # the one with a line of its own is a copy but not the same: below 1.000, not rounded up
    added = [p for p in everything if "1588" in (p["participant_a"], p["participant_b"])]
    assert all(
        0.9 <= p["similarity"] < 1.0 for p in added if {p["participant_a"], p["participant_b"]} <= COPIES
    )
    medians = {p["class_median"] for p in everything}
    assert len(medians) == 1
    median = medians.pop()
    assert median == pytest.approx(statistics.median(p["similarity"] for p in everything), abs=0.0011)
    # independent answers (the matrix form, the course's example) are not copies of anyone
    independent = [p for p in everything if not {p["participant_a"], p["participant_b"]} <= COPIES]
    assert max(p["similarity"] for p in independent) < 0.5


def test_a_pair_that_fails_the_same_way_says_so(make_local_client: Callable[..., TestClient]) -> None:
    # two students with the same wrong term (x² + y² for x² − y²), one of them recommented;
    # a third right: the pair says it shares the mistake, the others do not
    wrong = ORIGINAL.replace("n.x * n.x - n.y * n.y", "n.x * n.x + n.y * n.y")
    client = make_local_client()
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        for pid, name, text in [("1", "山田 太郎", wrong), ("2", "佐藤 花子", "// mine\n" + wrong),
                                ("3", "鈴木 一郎", ORIGINAL)]:  # fmt: skip
            z.writestr(f"{name}_{pid}_assignsubmission_file_/ggsample10.vert", text)
    created = client.post("/api/batches", files={"archive": ("w.zip", archive.getvalue())}, headers=AUTH)
    wait_batch(client, created.json()["id"])
    pairs = _pairs(client, created.json()["id"], 0.0)
    same = {frozenset((p["participant_a"], p["participant_b"])): p["same_mistake"] for p in pairs}
    assert same == {frozenset("12"): True, frozenset("13"): False, frozenset("23"): False}


def test_the_batch_page_names_the_students_and_shows_the_median(graded: tuple[TestClient, str]) -> None:
    client, batch_id = graded
    pairs = _pairs(client, batch_id, 0.8)
    median = pairs[0]["class_median"]
    login(client)
    for lang, says in (("ja", f"クラスの中央値 {median:.3f}"), ("en", f"class median {median:.3f}")):
        fragment = client.get(f"/instructor/batches/{batch_id}/similar", params={"lang": lang}).text
        assert fragment.count('class="pair"') == len(pairs) == 6
        assert fragment.count(says) == 6
        for pid in COPIES:
            assert f">{CLASS[pid][0]}</a>" in fragment  # the student's name is the link
        for pair in pairs:
            assert f'<span class="similarity">{pair["similarity"]:.3f}</span>' in fragment
    assert '<span class="similarity">1.000</span>' in fragment
    assert any(0.9 <= p["similarity"] < 1.0 for p in pairs)  # shown as such, not as 1.00
    client.cookies.clear()
