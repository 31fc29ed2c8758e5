"""`/metrics`: Prometheus' text format, for the operator's scraper (app.metrics says what)."""

from __future__ import annotations

import anyio.to_thread
from fastapi import APIRouter, Request
from fastapi.responses import Response
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest

from app.metrics import AppMetrics

router = APIRouter(tags=["metrics"])


@router.get(
    "/metrics",
    summary="Prometheus metrics: requests, latency, jobs, grade durations, worker restarts",
    response_class=Response,
    responses={200: {"content": {CONTENT_TYPE_LATEST: {}}, "description": "Prometheus text format 0.0.4"}},
)
async def metrics(request: Request) -> Response:
    """Request counts and latency by route, submissions queued, running and done by backend
    (read from the database at each scrape), the grade-duration histogram by the engine's
    status, grading processes busy and idle and how many were restarted.  No auth, like
    `/healthz`: it holds counts only; restrict it at the proxy if it must not be public."""
    app_metrics: AppMetrics = request.app.state.metrics
    body = await anyio.to_thread.run_sync(generate_latest, app_metrics.registry)
    return Response(body, media_type=CONTENT_TYPE_LATEST)
