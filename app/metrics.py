"""`/metrics` in Prometheus' text format (prometheus-client), one registry per app.

What an operator watches on a deadline night (docs/scale-out.md, "What to monitor"):
- `grader_http_requests_total{method,route,status}` and
  `grader_http_request_duration_seconds{method,route}`: traffic and latency, by route
  template (never the raw path: ids would make a series per submission);
- `grader_jobs{backend,state}`: submissions queued, running and done, read from the
  database at each scrape, so every web process and worker agrees on them;
- `grader_grade_duration_seconds{backend,status}`: how long grades take, by the
  engine's status (graded, compile_error, timeout ...), observed where a grade is stored;
- `grader_worker_restarts_total{backend}`: grading processes replaced (timeouts, crashes);
  `grader_workers{backend,state}` busy and idle; `grader_queue_messages{backend}` waiting
  in the broker;
- `grader_event_loop_busy_seconds`: the CPU time the event loop's thread spends between
  two of its 20 ms ticks (app.loop_watch): a stretch of 0.25 s or more is work that
  belongs off the loop.

A registry per app, not the global one, so several apps in one process (the tests) each
count their own.  Queue workers are other processes: they serve their own grade-duration
histogram (`python -m app.worker --metrics-port`).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterable, Mapping
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Histogram, disable_created_metrics
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily, Metric
from prometheus_client.registry import Collector
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from grader import GradeReport

log = logging.getLogger("app.metrics")
# No `_created` series beside every counter: they double the output and nobody graphs them.
disable_created_metrics()  # type: ignore[no-untyped-call]

# Grades take 0.05 s (a compile error) to the timeout (10 s by default) and over.
GRADE_BUCKETS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 7.5, 10.0, 15.0, 30.0)
STATES = ("queued", "running", "done")


class GradeMetrics:
    """The grade-duration histogram: the web process's (local pool) or a queue worker's."""

    def __init__(self, registry: CollectorRegistry, backend: str) -> None:
        self.backend = backend
        self.duration = Histogram(
            "grader_grade_duration_seconds",
            "Time to grade one submission, by the engine's status.",
            ["backend", "status"],
            buckets=GRADE_BUCKETS,
            registry=registry,
        )

    def observe(self, report: GradeReport, fallback_s: float | None = None) -> None:
        """Count a stored grade: its own total time if the report has it, else the caller's."""
        total = report.timings_ms.get("total")
        seconds = total / 1000.0 if total is not None else fallback_s
        if seconds is None:
            return
        self.duration.labels(self.backend, report.status).observe(max(0.0, seconds))


class _StateCollector(Collector):
    """Numbers read at scrape time: jobs by state, the workers, the broker's queue."""

    def __init__(
        self, backend: str, jobs: Callable[[], Mapping[str, int]] | None, health: Callable[[], Any]
    ) -> None:
        self.backend = backend
        self.jobs = jobs
        self.health = health

    def collect(self) -> Iterable[Metric]:
        if self.jobs is not None:
            yield self._jobs(self.jobs)
        health = self.health() or {}
        yield from self._workers(health)

    def _jobs(self, read: Callable[[], Mapping[str, int]]) -> Metric:
        jobs = GaugeMetricFamily("grader_jobs", "Submissions by state.", labels=["backend", "state"])
        try:
            counts = read()
        except Exception:  # the database is away: say so by leaving the series out
            log.exception("reading job counts for /metrics failed")
            return jobs
        for state in STATES:
            jobs.add_metric([self.backend, state], float(counts.get(state, 0)))
        return jobs

    def _workers(self, health: Mapping[str, Any]) -> Iterable[Metric]:
        workers = health.get("workers") or {}
        restarts = CounterMetricFamily(
            "grader_worker_restarts", "Grading processes replaced after a timeout or a crash.",
            labels=["backend"],
        )  # fmt: skip
        restarts.add_metric([self.backend], float(workers.get("restarts") or 0))
        yield restarts
        busy = GaugeMetricFamily("grader_workers", "Grading processes by state.", labels=["backend", "state"])
        for state in ("busy", "idle"):
            busy.add_metric([self.backend, state], float(workers.get(state) or 0))
        yield busy
        queued = workers.get("queued_jobs")
        if queued is not None:
            messages = GaugeMetricFamily(
                "grader_queue_messages",
                "Jobs waiting in the runner's queue or the broker.",
                labels=["backend"],
            )
            messages.add_metric([self.backend], float(queued))
            yield messages


class AppMetrics:
    """The web process's metrics: requests, jobs, workers, and its own grades."""

    def __init__(self, backend: str) -> None:
        self.registry = CollectorRegistry()
        self.backend = backend
        self.requests = Counter(
            "grader_http_requests", "HTTP requests answered.", ["method", "route", "status"],
            registry=self.registry,
        )  # fmt: skip
        self.latency = Histogram(
            "grader_http_request_duration_seconds", "Time to answer an HTTP request (to its last byte).",
            ["method", "route"], registry=self.registry,
        )  # fmt: skip
        self.grades = GradeMetrics(self.registry, backend)

    def watch(self, jobs: Callable[[], Mapping[str, int]], health: Callable[[], Any]) -> None:
        """Start reporting the state of this app's storage and runner (at its start)."""
        self.registry.register(_StateCollector(self.backend, jobs, health))


def serve_worker_metrics(port: int, host: str, stats: Callable[[], Mapping[str, Any]]) -> GradeMetrics:
    """A queue worker's own /metrics on `host:port`: its grades' durations, its grading
    processes busy and idle and their restarts.  Jobs are the web process's to report."""
    from prometheus_client import start_http_server

    registry = CollectorRegistry()
    grades = GradeMetrics(registry, "celery")
    registry.register(_StateCollector("celery", None, lambda: {"workers": stats()}))
    start_http_server(port, addr=host, registry=registry)
    return grades


def route_name(scope: Scope) -> str:
    """The route's template (/api/submissions/{submission_id}); one name for every unknown path."""
    route = scope.get("route")
    path = getattr(route, "path", None)
    if isinstance(path, str):
        return path or "/"
    return "unmatched"


class MetricsMiddleware:
    """Counts every HTTP request by route template, method and status, and times it."""

    def __init__(self, app: ASGIApp, metrics: AppMetrics) -> None:
        self.app = app
        self.metrics = metrics

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.perf_counter()
        status = 500  # what the client gets if the app raises before answering

        async def sending(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = int(message["status"])
            await send(message)

        try:
            await self.app(scope, receive, sending)
        finally:
            route = route_name(scope)
            method = scope["method"] if scope["method"] in _METHODS else "other"
            self.metrics.requests.labels(method, route, str(status)).inc()
            self.metrics.latency.labels(method, route).observe(time.perf_counter() - started)


_METHODS = frozenset(("GET", "HEAD", "POST", "PUT", "PATCH", "DELETE", "OPTIONS"))
