"""The class's similarity under its bounds (issue 24 item 2): an unclosed `/*` no longer
makes pygments' lexer quadratic (app.similarity_tokens cuts comments first), and a
comparison past its time bound is "too large to compare" (422 on the API, a note on the
page), never a frozen process."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.api.routes import batch_insights
from app.similarity import Document, similar_pairs
from tests.utils.heavy import UNCLOSED_COMMENTS
from tests.utils.web import AUTH, ROOT, TOKEN, wait_batch

SIMILAR = Path(__file__).resolve().parent / "similar"
TEMPLATE = (ROOT / "shaders" / "ggsample10" / "template.vert").read_text()


def test_copies_are_found_beside_files_of_unclosed_comments() -> None:
    """Four 63 KB files of `/*x` (minutes each for pygments' own comment rule: the
    suite's per-test timeout fails this where the tokens meet it again) and a renamed
    copy pair."""
    junk = UNCLOSED_COMMENTS.decode()
    documents = [Document(f"j{k}", f"j{k}.vert", f"o{k}", junk + "x" * k) for k in range(4)]
    documents += [
        Document("a", "a.vert", "a", (SIMILAR / "polynomial.vert").read_text()),
        Document("b", "b.vert", "b", (SIMILAR / "polynomial-renamed.vert").read_text()),
    ]
    pairs = similar_pairs(documents, TEMPLATE, 0.8)
    assert [(p.a, p.b) for p in pairs] == [("a", "b")]


def test_past_its_bound_the_comparison_is_too_large_to_compare(
    make_local_client: Callable[..., TestClient], monkeypatch: pytest.MonkeyPatch
) -> None:
    client = make_local_client()
    text = (SIMILAR / "polynomial.vert").read_bytes()
    files = [("files", (name, text)) for name in ("a.vert", "b.vert")]
    made = client.post("/api/batches", files=files, headers=AUTH)
    assert made.status_code == 202
    batch_id = made.json()["id"]
    wait_batch(client, batch_id)
    monkeypatch.setattr(batch_insights, "SIMILARITY_BOUND_S", 0.0)  # every comparison is past it
    refused = client.get(f"/api/batches/{batch_id}/similar", headers=AUTH)
    assert refused.status_code == 422
    assert refused.json()["error"]["code"] == "too_large_to_compare"
    assert "Too large to compare" in refused.json()["error"]["message"]
    assert client.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False).status_code == 303
    fragment = client.get(f"/instructor/batches/{batch_id}/similar")
    assert fragment.status_code == 200 and 'id="similar-too-large"' in fragment.text
    monkeypatch.setattr(batch_insights, "SIMILARITY_BOUND_S", 60.0)
    batch_insights._overruns.clear()  # the overrun is remembered for minutes: forget it here
    found = client.get(f"/api/batches/{batch_id}/similar", headers=AUTH)
    assert found.status_code == 200 and len(found.json()) == 1
