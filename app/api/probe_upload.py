"""A light probe uploaded to POST /api/sets: saved, projected in a child process behind
the projection gate (app/http/projection_gate.py), and described as it was read.

A probe is one map file (.hdr/.exr/.pfm), six cube-face files (px nx py ny pz nz, the
`file` field given six times) or a zip of them.  The form's `layout`, `yaw`, `axes` and
`exposure` are the command line's --layout, --yaw, --axes and --exposure
(grader/probes/probe_reading.py); the answer says the layout used, the exposure factor and
the notes (mirror-ball hint, caption ignored, frame turned, exposure, clipped or
negative pixels), and a map whose layout cannot be told is a 400 `bad_layout` in both
languages naming the layouts.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import dataclass
from functools import partial
from pathlib import Path, PurePosixPath
from typing import Any

import anyio.to_thread
from fastapi import UploadFile

from app.core.config import Settings
from app.core.errors import APIError, too_large
from app.http.projection_gate import ProjectionGate
from grader import (
    LAYOUT_CHOICES,
    LAYOUT_NAMES,
    MAP_SUFFIXES,
    ChildLimits,
    EnvMapError,
    ProbeOptions,
    ProjectedProbe,
    ProjectionError,
    Text,
    extract_faces,
    face_of,
    map_suffix,
    parse_axes,
    parse_exposure,
    project_probe_file,
)

ZIP_MAGIC = b"PK\x03\x04"


@dataclass(frozen=True)
class ProbeForm:
    """The form fields of a probe upload, as sent."""

    layout: str | None = None
    order: int = 2
    yaw: float = 0.0
    axes: str | None = None
    exposure: str | None = None


def base_name(filename: str | None) -> PurePosixPath:
    """The file's own name, whichever separator the client's system used."""
    return PurePosixPath((filename or "").replace("\\", "/").rsplit("/", 1)[-1])


def probe_suffix(filename: str | None, head: bytes) -> str | None:
    """.hdr/.exr/.pfm (or .zip of cube faces) when the first bytes, or failing them the
    name, say the upload is a probe; None for anything else (a coefficient file)."""
    sniffed = map_suffix(head) or (".zip" if head.startswith(ZIP_MAGIC) else None)
    named = base_name(filename).suffix.lower()
    return sniffed or (named if named in (*MAP_SUFFIXES, ".zip") else None)


def _bad_option(code: str, said: Text) -> APIError:
    return APIError(400, code, said)


def probe_options(form: ProbeForm) -> ProbeOptions:
    """The engine's options for the form, or a 400 naming the field and what it takes."""
    if form.layout is not None and form.layout not in LAYOUT_CHOICES:
        raise _bad_option(
            "bad_layout",
            Text(
                f"Unknown layout {form.layout!r}; the layouts are {LAYOUT_NAMES.en}.",
                f"レイアウト {form.layout!r} は使えません。使えるレイアウト: {LAYOUT_NAMES.ja}。",
            ),
        )
    if not 2 <= form.order <= 8:
        raise _bad_option(
            "bad_order",
            Text(
                f"order must be 2 to 8, got {form.order}.",
                f"order は 2〜8 にしてください（{form.order} が指定されました）。",
            ),
        )
    if not math.isfinite(form.yaw):
        raise _bad_option(
            "bad_frame",
            Text("yaw must be a finite number of degrees.", "yaw は有限の角度（度）にしてください。"),
        )
    try:
        if form.axes:
            parse_axes(form.axes)
        exposure = parse_exposure(form.exposure) if form.exposure else None
    except EnvMapError as exc:
        raise _bad_option(
            "bad_frame" if form.axes and "axes" in str(exc) else "bad_exposure",
            Text(
                f"{exc}.",
                f"{exc}（axes は x,-z,y のように 3 軸、exposure は 0.0999、l00=0.8、course=名前 のどれか）。",
            ),
        ) from exc
    return ProbeOptions(form.layout, form.order, form.yaw, form.axes or None, exposure)


async def _save(file: UploadFile, path: Path, budget: int, limit: int) -> int:
    """The upload into `path`, in chunks; the bytes left of `budget` (413 past `limit`)."""
    with path.open("wb") as out:
        while chunk := await file.read(1 << 20):
            budget -= len(chunk)
            if budget < 0:
                raise too_large(limit, "probe_map")
            out.write(chunk)
    return budget


async def _save_faces(files: list[UploadFile], folder: Path, limit: int) -> list[Path]:
    """Six face files (each named px... nz, any prefix) under their face names."""
    budget, saved = limit, []
    for upload in files:
        shown = base_name(upload.filename).name
        head = await upload.read(64)
        await upload.seek(0)
        face, suffix = face_of(shown), probe_suffix(shown, head)
        if face is None or suffix in (None, ".zip"):
            raise _bad_option(
                "bad_faces",
                Text(
                    f"{shown!r} is not a cube face: six face files are named px nx py ny pz nz "
                    "(or posx ... negz), each a .hdr, .exr or .pfm.",
                    f"{shown!r} はキューブの面ではありません。6 面のファイル名は px nx py ny pz nz"
                    "（または posx … negz）で、それぞれ .hdr、.exr、.pfm です。",
                ),
            )
        path = folder / f"{face}{suffix}"
        if path.exists():
            raise _bad_option(
                "bad_faces", Text(f"Two files for the face {face}.", f"面 {face} のファイルが 2 つあります。")
            )
        budget = await _save(upload, path, budget, limit)
        saved.append(path)
    return saved


async def save_probe(files: list[UploadFile], suffix: str, folder: Path, limit: int) -> list[Path]:
    """The uploaded probe on disk: one map, or the face files of six uploads or a zip."""
    if len(files) > 1:
        (folder / "cube").mkdir()
        return await _save_faces(files, folder / "cube", limit)
    path = folder / f"probe{suffix}"
    await _save(files[0], path, limit, limit)
    if suffix != ".zip":
        return [path]
    (folder / "cube").mkdir()
    job = partial(extract_faces, path, folder / "cube", MAP_SUFFIXES, limit)
    try:
        faces = await anyio.to_thread.run_sync(job)
    except EnvMapError as exc:
        raise _bad_option("bad_faces", Text(f"{exc}.", f"ZIP から面を読めません: {exc}。")) from exc
    if not faces:
        raise _bad_option(
            "bad_faces",
            Text(
                "The zip holds no cube faces: name them px nx py ny pz nz (.hdr, .exr or .pfm).",
                "ZIP にキューブの面がありません。"
                "px nx py ny pz nz（.hdr、.exr、.pfm）という名前にしてください。",
            ),
        )
    return [folder / "cube"]


_SMALLER = Text("upload a smaller map", "小さいマップをアップロードしてください")
_PROJECTION_ERRORS = {
    "bad_map": (
        400,
        "bad_map",
        Text("The light probe cannot be used: {detail}", "この光源マップは使えません: {detail}"),
    ),
    "too_large": (
        413,
        "too_large",
        Text(
            "Projecting the light probe needs too much memory ({detail}); " + _SMALLER.en + ".",
            "光源マップの射影に必要なメモリが多すぎます（{detail}）。" + _SMALLER.ja + "。",
        ),
    ),
    "timeout": (
        422,
        "map_timeout",
        Text(
            "Projecting the light probe took too long ({detail}); " + _SMALLER.en + ".",
            "光源マップの射影に時間がかかりすぎました（{detail}）。" + _SMALLER.ja + "。",
        ),
    ),
    "crashed": (
        422,
        "bad_map",
        Text("The light probe cannot be read: {detail}.", "この光源マップを読めません: {detail}。"),
    ),
}


def _refusal(exc: ProjectionError, folder: Path, shown: str) -> APIError:
    def clean(message: str) -> str:  # never the server's temporary paths
        return message.replace(f"{folder}/", "").replace(str(folder), "").replace("probe.", f"{shown}.")

    if exc.kind == "bad_layout" and exc.text is not None:
        said = Text(clean(exc.text.en), clean(exc.text.ja))
        return APIError(400, "bad_layout", said, detail={"kind": exc.kind, "layouts": list(LAYOUT_CHOICES)})
    status, code, template = _PROJECTION_ERRORS.get(exc.kind, _PROJECTION_ERRORS["crashed"])
    detail = clean(str(exc))
    said = Text(template.en.format(detail=detail), template.ja.format(detail=detail))
    return APIError(status, code, said, detail={"kind": exc.kind})


async def project_upload(
    settings: Settings, gate: ProjectionGate, files: list[UploadFile], suffix: str, form: ProbeForm
) -> ProjectedProbe:
    """The uploaded probe's coefficients, projected when the gate gives a slot."""
    options = probe_options(form)
    limits = ChildLimits(timeout_s=settings.map_timeout_s, memory_limit_mb=settings.memory_limit_mb)
    shown = base_name(files[0].filename).stem or "probe"
    async with gate.slot():
        with tempfile.TemporaryDirectory() as name:
            folder = Path(name)
            paths = await save_probe(files, suffix, folder, settings.max_map_bytes)
            job = partial(project_probe_file, paths, options=options, limits=limits)
            try:
                return await anyio.to_thread.run_sync(job)
            except ProjectionError as exc:
                raise _refusal(exc, folder, shown) from exc


def probe_info(probe: ProjectedProbe) -> dict[str, Any]:
    """The answer's `probe`: how the map was read."""
    return {
        "layout": probe.layout,
        "width": probe.width,
        "height": probe.height,
        "order": probe.order,
        "exposure": probe.exposure,
        "notes": [note.by_language() for note in probe.notes],
    }
