"""`/healthz`: answered on the event loop from memory, so it stays fast under load."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from app.api.deps import RunnerDep
from app.api.schemas import Health

router = APIRouter(tags=["health"])


@router.get("/healthz", response_model=Health, summary="Liveness and the renderer the workers use")
async def healthz(runner: RunnerDep) -> dict[str, Any]:
    """Liveness, answered from memory: the OpenGL renderer the graders use and the
    workers' state (size, busy, restarts, queued jobs); for the queue backend, the live
    workers' heartbeats and the broker."""
    return {"status": "ok", **runner.health()}
