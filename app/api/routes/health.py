"""`/healthz`: answered on the event loop from memory, so it stays fast under load.

The truth, for a load balancer or `curl -f`: 200 with `ok`, or 503 with `degraded` and
its `reasons` (storage_unreachable, disk_full, workers_down, broker_unreachable) while a
fault lasts; the storage's state comes from a probe made off the loop every 2 s
(app.storage.health), never from a query per request.
"""

from __future__ import annotations

from fastapi import APIRouter, Response

from app.api.deps import RunnerDep
from app.api.schemas import Health

router = APIRouter(tags=["health"])


@router.get(
    "/healthz",
    response_model=Health,
    summary="Liveness and the renderer the workers use",
    responses={503: {"model": Health, "description": "degraded: see `reasons`"}},
)
async def healthz(runner: RunnerDep, response: Response) -> Health:
    """Liveness, answered from memory: the OpenGL renderer the graders use and the
    workers' state (size, busy, restarts, queued jobs); for the queue backend, the live
    workers' heartbeats and the broker.  503 while `degraded`."""
    body = {"status": "ok", "reasons": [], **runner.health()}
    response.status_code = 200 if body["status"] == "ok" else 503
    return Health.model_validate(body)
