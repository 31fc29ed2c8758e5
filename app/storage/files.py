"""Images and previews on disk under the data dir, written atomically.

A file appears under its final name only when it is complete (temporary file in the
same folder, then rename), so a crash never leaves half an image to be served.  Paths
carry the grading configuration's key, so images from an older configuration are
never shown after a regrade.
"""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

_NAME = re.compile(r"^[A-Za-z0-9_-]{1,64}$")


def write_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, temporary = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


class FileStore:
    def __init__(self, root: Path) -> None:
        self.root = root

    def _folder(self, submission_id: str, config_key: str) -> Path:
        if not (_NAME.match(submission_id) and _NAME.match(config_key)):
            raise ValueError("bad id")
        return self.root / "images" / submission_id[:2] / submission_id / config_key[:16]

    def image_path(self, submission_id: str, config_key: str, name: str) -> Path | None:
        if not _NAME.match(name):
            return None
        return self._folder(submission_id, config_key) / f"{name}.png"

    def write_images(self, submission_id: str, config_key: str, images: dict[str, bytes]) -> None:
        folder = self._folder(submission_id, config_key)
        for name, png in images.items():
            if _NAME.match(name):
                write_atomic(folder / f"{name}.png", png)

    def preview_path(self, submission_id: str, config_key: str) -> Path:
        return self._folder(submission_id, config_key) / "preview.webp"
