"""Cube maps as six files, one per face, as three.js and many engines ship them.

The faces are found by name: px nx py ny pz nz (three.js), or posx negx ... (the older
OpenGL samples), any case, any map suffix (.hdr, .exr, .pfm), in a folder, in a zip, or
as six paths.  Each file is one square face image in OpenGL's cube-map convention, the
table of cubemaps.py (face images unturned, row 0 at the top); together they are read
exactly as the 6:1 strip of the same six images, so a cross, a strip and six files of
one scene give the same coefficients.  (Where a renderer shows its cube maps mirrored,
three.js among them, `--axes -x,y,z` turns the files into what it shows.)
"""

from __future__ import annotations

import re
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError
from grader.sh.cubemaps import FACE_NAMES

FACE_FILE_NAMES = ("px", "nx", "py", "ny", "pz", "nz")  # +X −X +Y −Y +Z −Z, cubemaps.py's order
_LONG_NAMES = {"posx": "px", "negx": "nx", "posy": "py", "negy": "ny", "posz": "pz", "negz": "nz"}
MAX_FACE_ZIP_BYTES = 1 << 30  # uncompressed, all six: a zip bomb stops here


def face_of(name: str) -> str | None:
    """'px'...'nz' for a face file's name (px.hdr, PosX.exr, pisa_nz.hdr), or None."""
    stem = Path(name.replace("\\", "/")).stem.lower()
    last = re.split(r"[^a-z0-9]", stem)[-1]
    return _LONG_NAMES.get(last, last if last in FACE_FILE_NAMES else None)


def face_paths(paths: Sequence[Path]) -> dict[str, Path]:
    """The six faces of these paths (or of the one folder given), by face, or EnvMapError."""
    if len(paths) == 1 and paths[0].is_dir():
        paths = sorted(p for p in paths[0].iterdir() if p.is_file() and face_of(p.name))
    found: dict[str, Path] = {}
    for path in paths:
        face = face_of(path.name)
        if face is None:
            raise EnvMapError(f"{path.name}: not a cube face's name (px nx py ny pz nz, or posx ... negz)")
        if face in found:
            raise EnvMapError(f"two files for the face {face}: {found[face].name} and {path.name}")
        found[face] = path
    missing = [f for f in FACE_FILE_NAMES if f not in found]
    if missing:
        raise EnvMapError(f"a six-file cube map needs px nx py ny pz nz; missing {' '.join(missing)}")
    return found


def extract_faces(
    archive: Path, folder: Path, suffixes: Sequence[str], limit_bytes: int = MAX_FACE_ZIP_BYTES
) -> list[Path]:
    """The face files of a zip, written into `folder` under their face names; EnvMapError
    when they would unpack to more than `limit_bytes`."""
    try:
        with zipfile.ZipFile(archive) as zipped:
            members = [m for m in zipped.infolist() if not m.is_dir() and face_of(m.filename)]
            members = [m for m in members if Path(m.filename).suffix.lower() in suffixes]
            if sum(m.file_size for m in members) > limit_bytes:
                raise EnvMapError(f"the faces in {archive.name} unpack to more than {limit_bytes} bytes")
            out = []
            for member in members:
                target = folder / f"{face_of(member.filename)}{Path(member.filename).suffix.lower()}"
                if target.exists():
                    raise EnvMapError(f"{archive.name}: two files for the face {face_of(member.filename)}")
                target.write_bytes(zipped.read(member))
                out.append(target)
    except (zipfile.BadZipFile, OSError, ValueError, NotImplementedError) as exc:
        raise EnvMapError(f"{archive.name}: not a readable zip of cube faces ({exc})") from exc
    return out


def assemble_faces(
    faces: dict[str, Path], read: Callable[[Path], NDArray[np.float32]]
) -> NDArray[np.float32]:
    """The 6:1 strip (+X −X +Y −Y +Z −Z) of six square faces of one size."""
    images = {face: read(path) for face, path in faces.items()}
    size = images["px"].shape[0]
    for face, image in images.items():
        if image.shape[:2] != (size, size):
            raise EnvMapError(
                f"{faces[face].name} ({FACE_NAMES[FACE_FILE_NAMES.index(face)]}) is "
                f"{image.shape[1]}x{image.shape[0]}: the six faces must be squares of one size "
                f"({size}x{size} like px)"
            )
    return np.ascontiguousarray(np.concatenate([images[f] for f in FACE_FILE_NAMES], axis=1))
