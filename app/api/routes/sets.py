"""`/api/sets`: the instructor's own coefficient sets, graded beside the course's ten.

An instructor uploads a light probe (.hdr/.exr/.pfm in any layout grader.probes reads) or
the JSON of `python -m grader project-env probe.hdr --json`; every grade from then on
includes the set, by name.  A probe is projected in a child process under a time and a
memory limit (grader.project_probe_file), never in the web process.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import Annotated, Any

import anyio.to_thread
from fastapi import APIRouter, File, Form, Request, Response, UploadFile

from app.api.bodyrules import SET_FILE_BYTES
from app.api.deps import Instructor, RepositoryDep, SettingsDep
from app.api.probe_upload import ProbeForm, base_name, probe_info, probe_suffix, project_upload
from app.api.schemas import CoefficientSets, SetsAdded
from app.core.config import Settings
from app.core.errors import APIError, not_found, too_large
from app.http.projection_gate import ProjectionGate
from grader import (
    COEFFICIENT_NAMES,
    EXPOSURE_HELP,
    LAYOUT_HELP,
    InvalidSets,
    Text,
    check_instructor_sets,
    load_coefficient_sets,
    load_scene,
    parse_instructor_sets,
    set_problem,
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


_FILE_HELP = (
    "a light probe (.hdr, .exr, .pfm), six cube faces px nx py ny pz nz (this field six times) "
    "or a zip of them, or the JSON of 'python -m grader project-env FILE --json'"
)
_LAYOUT_FORM_HELP = f"a probe's layout when its shape does not tell: {LAYOUT_HELP}"
_YAW_HELP = "a probe's turn about +y in degrees into the course's frame (+z towards +x; Probulator's: -90)"
_AXES_HELP = "where a probe's +x, +y, +z land in the course's frame, e.g. x,-z,y for a z-up map"


def _gate(request: Request, settings: Settings) -> ProjectionGate:
    """The app's projection gate, made on first use (in the app's event loop)."""
    gate: ProjectionGate | None = getattr(request.app.state, "projection_gate", None)
    if gate is None:
        gate = ProjectionGate(settings.map_projections, settings.map_projections_waiting)
        request.app.state.projection_gate = gate
    return gate


@router.post(
    "",
    status_code=201,
    response_model=SetsAdded,
    response_model_exclude_none=True,
    summary="Add (or replace, by name) instructor sets, or project a probe",
)
async def add_sets(
    request: Request,
    settings: SettingsDep,
    repository: RepositoryDep,
    file: Annotated[list[UploadFile], File(description=_FILE_HELP)],
    name: Annotated[str | None, Form(description="name of the set (a probe: default its file name)")] = None,
    layout: Annotated[str | None, Form(description=_LAYOUT_FORM_HELP)] = None,
    order: Annotated[int, Form(description="SH order a probe is projected to (the first 9 are kept)")] = 2,
    yaw: Annotated[float, Form(description=_YAW_HELP)] = 0.0,
    axes: Annotated[str | None, Form(description=_AXES_HELP)] = None,
    exposure: Annotated[str | None, Form(description=f"a probe's exposure: {EXPOSURE_HELP}")] = None,
) -> dict[str, Any]:
    """Add instructor coefficient sets, or replace sets of the same name: a JSON file of
    coefficients (`python -m grader project-env FILE --json`, or the course's shcoeff.json
    layout), or a light probe (.hdr, .exr, .pfm; six cube faces or their zip) projected
    here, at most GRADER_MAP_PROJECTIONS at once (429 when the line is full).  Graded
    with the course's from the next submission on (older grades stay as they were; regrade
    a batch to apply them)."""
    head = await file[0].read(64)
    await file[0].seek(0)
    suffix = ".hdr" if len(file) > 1 else probe_suffix(file[0].filename, head)
    if suffix is not None:
        form = ProbeForm(layout, order, yaw, axes, exposure)
        probe = await project_upload(settings, _gate(request, settings), file, suffix, form)
        default = "cube" if len(file) > 1 else base_name(file[0].filename).stem or "probe"
        sets = _checked(partial(check_instructor_sets, [(name or default, probe.coefficients)]))
        described: dict[str, Any] | None = probe_info(probe)
    else:
        data = await file[0].read(SET_FILE_BYTES + 1)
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
