"""`/api/sets`: the instructor's own coefficient sets, graded beside the course's ten.

An instructor uploads a light probe (.hdr/.exr/.pfm in any layout grader.sh reads) or
the JSON of `python -m grader project-env probe.hdr --json`; every grade from then on
includes the set, by name.  A probe is projected in a child process under a time and a
memory limit (grader.sh.project_probe_file), never in the web process.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from functools import partial
from pathlib import Path, PurePosixPath
from typing import Annotated, Any

import anyio.to_thread
from fastapi import APIRouter, File, Form, Response, UploadFile

from app.api.bodyrules import SET_FILE_BYTES
from app.api.deps import Instructor, RepositoryDep, SettingsDep
from app.api.schemas import CoefficientSets, SetsAdded
from app.core.config import Settings
from app.core.errors import APIError, not_found, too_large
from grader import (
    COEFFICIENT_NAMES,
    InvalidSets,
    Text,
    check_instructor_sets,
    load_coefficient_sets,
    load_scene,
    parse_instructor_sets,
    set_problem,
)
from grader.sh import (
    LAYOUT_CHOICES,
    LAYOUT_HELP,
    MAP_SUFFIXES,
    ProjectedProbe,
    ProjectionError,
    ProjectionLimits,
    map_suffix,
    project_probe_file,
)

router = APIRouter(prefix="/api/sets", tags=["coefficient sets"], dependencies=[Instructor])

SetRows = tuple[tuple[float, float, float], ...]  # nine RGB rows, as grader.parse_instructor_sets gives them


def _course_names(scene_name: str) -> list[str]:
    scene = load_scene(scene_name)
    return [s.name for s in load_coefficient_sets(scene.folder / scene.coefficients)]


def _checked(sets: Callable[[], list[tuple[str, SetRows]]]) -> list[tuple[str, SetRows]]:
    """The engine's rules for an instructor's sets, its refusal as the answer: 400 for a
    file that is not a coefficient file, 422 naming the set that breaks a rule."""
    try:
        return sets()
    except InvalidSets as exc:
        status = 400 if exc.code == "bad_sets" else 422
        detail = {"set": exc.set_name} if exc.set_name is not None and status == 422 else None
        raise APIError(status, exc.code, exc.message, detail=detail) from exc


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


async def _save_map(file: UploadFile, suffix: str, folder: Path, limit: int) -> Path:
    """The upload in a file of its own, read in chunks: 413 beyond `limit` bytes."""
    path = folder / f"probe{suffix}"
    size = 0
    with path.open("wb") as out:
        while chunk := await file.read(1 << 20):
            size += len(chunk)
            if size > limit:
                raise too_large(limit, "probe_map")
            out.write(chunk)
    return path


async def _project_upload(
    settings: Settings, file: UploadFile, suffix: str, layout: str | None, order: int
) -> ProjectedProbe:
    if layout is not None and layout not in LAYOUT_CHOICES:
        raise APIError(
            400,
            "bad_layout",
            Text(
                f"Unknown layout {layout!r}; the layouts are {LAYOUT_HELP}.",
                f"レイアウト {layout!r} は使えません。使えるレイアウト: {LAYOUT_HELP}。",
            ),
        )
    if not 2 <= order <= 8:
        raise APIError(
            400,
            "bad_order",
            Text(
                f"order must be 2 to 8, got {order}.",
                f"order は 2〜8 にしてください（{order} が指定されました）。",
            ),
        )
    limits = ProjectionLimits(timeout_s=settings.map_timeout_s, memory_limit_mb=settings.memory_limit_mb)
    with tempfile.TemporaryDirectory() as folder:
        path = await _save_map(file, suffix, Path(folder), settings.max_map_bytes)
        job = partial(project_probe_file, path, layout=layout, order=order, limits=limits)
        try:
            return await anyio.to_thread.run_sync(job)
        except ProjectionError as exc:
            status, code, said = _PROJECTION_ERRORS[exc.kind]
            shown = file.filename or path.name  # never the server's temporary path
            detail = str(exc).replace(str(path), shown).replace(path.name, shown)
            raise APIError(
                status,
                code,
                Text(said.en.format(detail=detail), said.ja.format(detail=detail)),
                detail={"kind": exc.kind},
            ) from exc


def _describe(name: str, rows: SetRows | None, origin: str) -> dict[str, Any]:
    out: dict[str, Any] = {"name": name, "origin": origin}
    if rows is not None:
        out["coefficients"] = {n: list(v) for n, v in zip(COEFFICIENT_NAMES, rows, strict=True)}
        problem = set_problem(name, rows)
        if problem is not None:  # stored before the rules: grading skips it until it is replaced
            out["ignored"] = problem.message_fields()
    return out


@router.get(
    "",
    response_model=CoefficientSets,
    summary="The sets every grade uses: the course's, then the instructor's",
)
async def list_sets(settings: SettingsDep, repository: RepositoryDep) -> dict[str, Any]:
    """The coefficient sets every grade uses: the course's, then the instructor's own
    (by name, nine RGB rows sh[0..8] each), and how many hidden sets are added."""
    mine = await anyio.to_thread.run_sync(repository.instructor_sets)
    return {
        "sets": [_describe(n, None, "course") for n in _course_names(settings.scene)]
        + [_describe(n, rows, "instructor") for n, rows in mine],
        "hidden_sets": settings.hidden_sets,
    }


_FILE_HELP = "a light probe (.hdr, .exr, .pfm), or the JSON of 'python -m grader project-env FILE --json'"
_LAYOUT_FORM_HELP = f"a probe's layout when its shape does not tell: {LAYOUT_HELP}"


def _base_name(filename: str | None) -> PurePosixPath:
    """The file's own name, whichever separator the client's system used."""
    return PurePosixPath((filename or "").replace("\\", "/").rsplit("/", 1)[-1])


def _map_suffix_of(file: UploadFile, head: bytes) -> str | None:
    """.hdr/.exr/.pfm when the first bytes (or, failing them, the name) say it is a probe."""
    sniffed = map_suffix(head)
    named = _base_name(file.filename).suffix.lower()
    return sniffed or (named if named in MAP_SUFFIXES else None)


@router.post(
    "",
    status_code=201,
    response_model=SetsAdded,
    response_model_exclude_none=True,
    summary="Add (or replace, by name) instructor sets, or project a probe",
)
async def add_sets(
    settings: SettingsDep,
    repository: RepositoryDep,
    file: Annotated[UploadFile, File(description=_FILE_HELP)],
    name: Annotated[str | None, Form(description="name of the set (a probe: default its file name)")] = None,
    layout: Annotated[str | None, Form(description=_LAYOUT_FORM_HELP)] = None,
    order: Annotated[int, Form(description="SH order a probe is projected to (the first 9 are kept)")] = 2,
) -> dict[str, Any]:
    """Add instructor coefficient sets, or replace sets of the same name: a JSON file of
    coefficients (`python -m grader project-env FILE --json`, or the course's shcoeff.json
    layout), or a light-probe image (.hdr, .exr, .pfm) projected here.  Graded
    with the course's from the next submission on (older grades stay as they were; regrade
    a batch to apply them)."""
    head = await file.read(64)
    await file.seek(0)
    suffix = _map_suffix_of(file, head)
    if suffix is not None:
        probe = await _project_upload(settings, file, suffix, layout, order)
        set_name = name or _base_name(file.filename).stem or "probe"
        sets = _checked(partial(check_instructor_sets, [(set_name, probe.coefficients)]))
        described = {"layout": probe.layout, "width": probe.width, "height": probe.height, "order": order}
    else:
        data = await file.read(SET_FILE_BYTES + 1)
        if len(data) > SET_FILE_BYTES:
            raise too_large(SET_FILE_BYTES, "sets")
        sets, described = _checked(partial(parse_instructor_sets, data, name)), None
    taken = set(_course_names(settings.scene)) & {n for n, _ in sets}
    if taken:
        raise APIError(
            409,
            "name_taken",
            Text(
                f"{sorted(taken)} are names of the course's sets: choose another name.",
                f"{sorted(taken)} は授業の係数セットの名前です。別の名前にしてください。",
            ),
        )
    await anyio.to_thread.run_sync(repository.add_instructor_sets, sets)
    added: dict[str, Any] = {"added": [n for n, _ in sets]}
    if described is not None:
        added["probe"] = described
    return added


# `:path`: a set stored before names were checked may hold a '/'; it must stay removable.
@router.delete("/{name:path}", status_code=204, summary="Remove an instructor set")
async def delete_set(repository: RepositoryDep, name: str) -> Response:
    """Remove one instructor set by name (404 when there is none)."""
    if not await anyio.to_thread.run_sync(repository.delete_instructor_set, name):
        raise not_found("coefficient set")
    return Response(status_code=204)
