"""`/api/sets`: the instructor's own coefficient sets, graded beside the course's ten.

An instructor projects a light probe with `python -m grader project-env probe.hdr
--json` and uploads the JSON; every grade from then on includes the set, by name.
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Annotated, Any

import anyio.to_thread
from fastapi import APIRouter, File, Form, Response, UploadFile

from app.api.bodyrules import SET_FILE_BYTES
from app.api.deps import Instructor, RepositoryDep, SettingsDep
from app.core.errors import APIError, not_found, too_large
from app.core.setrules import set_problem
from grader import COEFFICIENT_NAMES, SceneError, load_coefficient_sets, load_scene, read_coefficient_file

router = APIRouter(prefix="/api/sets", tags=["coefficient sets"], dependencies=[Instructor])

SetRows = tuple[tuple[float, float, float], ...]


def _course_names(scene_name: str) -> list[str]:
    scene = load_scene(scene_name)
    return [s.name for s in load_coefficient_sets(scene.folder / scene.coefficients)]


def _parse(data: bytes, name: str | None) -> list[tuple[str, SetRows]]:
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "sets.json"
        path.write_bytes(data)
        try:
            sets = read_coefficient_file(path)
        except SceneError as exc:
            raise APIError(
                400, "bad_sets",
                f"Not a coefficient file: {exc}. Upload the JSON of 'python -m grader project-env FILE "
                "--json' or a file laid out like the course's shcoeff.json.",
                f"係数ファイルではありません: {exc}。'python -m grader project-env FILE --json' の JSON か、"
                "授業の shcoeff.json と同じ形のファイルをアップロードしてください。",
            ) from exc  # fmt: skip
    if name and len(sets) == 1:
        sets = [(name, sets[0][1])]
    parsed = []
    for set_name, values in sets:
        if values.shape[0] < 9:
            raise APIError(
                400, "bad_sets", f"Set {set_name!r} has fewer than nine coefficients (order 2 needs nine).",
                f"セット {set_name!r} の係数が 9 個未満です（2 次には 9 個必要です）。",
            )  # fmt: skip
        rows = tuple((float(r), float(g), float(b)) for r, g, b in values[:9])
        problem = set_problem(set_name.strip(), rows)
        if problem is not None:
            raise APIError(422, "invalid_set", *problem, detail={"set": set_name[:100]})
        parsed.append((set_name.strip(), rows))
    return parsed


def _describe(name: str, rows: SetRows | None, origin: str) -> dict[str, Any]:
    out: dict[str, Any] = {"name": name, "origin": origin}
    if rows is not None:
        out["coefficients"] = {n: list(v) for n, v in zip(COEFFICIENT_NAMES, rows, strict=True)}
        problem = set_problem(name, rows)
        if problem is not None:  # stored before the rules: grading skips it until it is replaced
            out["ignored"] = {"message": problem[0], "message_ja": problem[1]}
    return out


@router.get("", summary="The sets every grade uses: the course's, then the instructor's")
async def list_sets(settings: SettingsDep, repository: RepositoryDep) -> dict[str, Any]:
    mine = await anyio.to_thread.run_sync(repository.instructor_sets)
    return {
        "sets": [_describe(n, None, "course") for n in _course_names(settings.scene)]
        + [_describe(n, rows, "instructor") for n, rows in mine],
        "hidden_sets": settings.hidden_sets,
    }


@router.post("", status_code=201, summary="Add (or replace, by name) instructor sets")
async def add_sets(
    settings: SettingsDep,
    repository: RepositoryDep,
    file: Annotated[UploadFile, File(description="JSON of 'python -m grader project-env FILE --json'")],
    name: Annotated[str | None, Form(description="name for a file holding one set")] = None,
) -> dict[str, Any]:
    data = await file.read(SET_FILE_BYTES + 1)
    if len(data) > SET_FILE_BYTES:
        raise too_large(SET_FILE_BYTES, "sets")
    sets = _parse(data, name)
    taken = set(_course_names(settings.scene)) & {n for n, _ in sets}
    if taken:
        raise APIError(
            409, "name_taken", f"{sorted(taken)} are names of the course's sets: choose another name.",
            f"{sorted(taken)} は授業の係数セットの名前です。別の名前にしてください。",
        )  # fmt: skip
    await anyio.to_thread.run_sync(repository.add_instructor_sets, sets)
    return {"added": [n for n, _ in sets]}


# `:path`: a set stored before names were checked may hold a '/'; it must stay removable.
@router.delete("/{name:path}", status_code=204, summary="Remove an instructor set")
async def delete_set(repository: RepositoryDep, name: str) -> Response:
    if not await anyio.to_thread.run_sync(repository.delete_instructor_set, name):
        raise not_found("coefficient set")
    return Response(status_code=204)
