"""Everything the service creates is its owner's only (issue 24, item 6): 0700 folders and
0600 files for the data dir, grader.db and its journal, images, previews and secrets, and
what an older version left at 0755/0644 is closed at start.  Against a real uvicorn."""

from __future__ import annotations

import sqlite3
import stat
from pathlib import Path

import httpx

from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, LiveServer


def _open_to_others(root: Path) -> list[str]:
    """Every path under `root` (itself included) that a group or other user may read."""
    paths = [root, *root.rglob("*")]
    return [f"{p.relative_to(root.parent)}: {stat.S_IMODE(p.lstat().st_mode):o}"
            for p in paths if stat.S_IMODE(p.lstat().st_mode) & 0o077]  # fmt: skip


def _draw_everything(server: LiveServer) -> None:
    with httpx.Client(base_url=server.url, timeout=120) as client:
        graded = client.post(
            "/api/submissions?wait=true",
            files={"file": ("a.vert", (EXAMPLES / "ggsample10.vert").read_bytes())},
        )
        assert graded.status_code == 201, graded.text
        links = graded.json()["links"]
        for url in list(links["images"].values())[:2]:
            assert client.get(url).status_code == 200
            assert client.get(url.replace(".png", ".webp"), params={"size": 120}).status_code == 200
        wait_until(lambda: client.get(links["preview"]).status_code in (200, 404), timeout=300)


def test_what_the_service_creates_is_owner_only(tmp_path: Path) -> None:
    data = tmp_path / "new" / "var"  # the service makes it (LiveServer's own folder holds the log)
    server = LiveServer(tmp_path / "logs", GRADER_WORKERS="1", GRADER_DATA_DIR=str(data))
    del server.env["GRADER_INSTRUCTOR_TOKEN"]  # generated and kept: a secret file too
    server.start()
    try:
        _draw_everything(server)
        made = {p.name for p in data.rglob("*")}
        assert {"grader.db", "images", "hidden-seed", "instructor-token"} <= made, made
        assert any(name.endswith(".png") for name in made) and any(name.endswith(".webp") for name in made)
        assert _open_to_others(data) == []
    finally:
        server.stop()


def test_an_older_installations_open_modes_are_closed_at_start(tmp_path: Path) -> None:
    data = tmp_path / "var"
    (data / "images" / "ab").mkdir(parents=True)
    with sqlite3.connect(data / "grader.db"):
        pass
    for path, mode in ((data, 0o755), (data / "images", 0o755), (data / "grader.db", 0o644)):
        path.chmod(mode)
    server = LiveServer(data, GRADER_WORKERS="1").start()
    try:
        _draw_everything(server)
        modes = {p.name: stat.S_IMODE(p.stat().st_mode) for p in (data, data / "images", data / "grader.db")}
        assert modes == {"var": 0o700, "images": 0o700, "grader.db": 0o600}
        log = server.log.read_text(errors="replace")
        assert "was readable by other users" in log
        # new files beside the old ones are private; the old, untouched subfolder is shut off
        # from others by its closed parents
        assert [p for p in _open_to_others(data) if "images/ab" not in p and "server-" not in p] == []
    finally:
        server.stop()
