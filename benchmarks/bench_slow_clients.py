"""Benchmark: thousands of slow clients against the real service (issue 11, item 10).

    python benchmarks/bench_slow_clients.py [--trickle 2000] [--idle 1000] [--json out.json]

Starts `python -m app` (uvicorn with the header and keep-alive timeouts of
app/http/server.py, the defaults: 10 s and 5 s), then measures `/healthz` as a normal
client sees it (a fresh connection per request, every 0.1 s) for 10 s alone, and again
while it opens `--trickle` connections that send a request line and then one header
byte a second, never finishing the headers, and `--idle` connections that make one
request and then stay open, idle, in keep-alive.  Reports how long after opening (or
after their answer) the server closed each kind, how many were still open 30 s after
the last was opened (should be none), and the normal client's latency (p50, p99, max,
failures) alone and meanwhile.  The slow clients need a file descriptor each on both
sides: the soft `ulimit -n` is raised to the hard limit, and the run refuses to start
if that is too low.
"""

from __future__ import annotations

import argparse
import asyncio
import contextlib
import json
import multiprocessing
import os
import resource
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx
from bench_queue import machine
from benchlib import Service, client, percentile

ROOT = Path(__file__).resolve().parent.parent
REQUEST = b"GET /healthz HTTP/1.1\r\nHost: bench\r\n\r\n"
WAVE = 200  # connections opened at once (uvicorn's listen backlog is 2048)


def raise_file_limit(needed: int) -> int:
    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if hard != resource.RLIM_INFINITY and hard < needed:
        raise SystemExit(f"ulimit -n is at most {hard}; this run needs {needed} (fewer --trickle/--idle)")
    if soft < needed:
        resource.setrlimit(resource.RLIMIT_NOFILE, (hard, hard))
    return resource.getrlimit(resource.RLIMIT_NOFILE)[0]


def probe(url: str, stopping: Any, results: Any) -> None:
    """A normal client asking /healthz on a fresh connection every 0.1 s until stopped
    (its own process, so the slow clients' event loop does not delay its timings)."""
    seconds: list[float] = []
    failures = 0
    http = client(timeout=30)  # a fresh connection each time, without a new client's 42 ms
    while not stopping.wait(0.1):
        began = time.perf_counter()
        try:
            ok = http.get(f"{url}/healthz").status_code == 200
        except httpx.HTTPError:
            ok = False
        if ok:
            seconds.append(time.perf_counter() - began)
        else:
            failures += 1
    http.close()
    results.put((seconds, failures))


class Latency:
    def __init__(self, url: str) -> None:
        context = multiprocessing.get_context("fork")
        self.stopping = context.Event()
        self.results: Any = context.Queue()
        self.process = context.Process(target=probe, args=(url, self.stopping, self.results), daemon=True)
        self.process.start()

    def stop(self) -> dict[str, Any]:
        self.stopping.set()
        seconds, failures = self.results.get(timeout=60)
        self.process.join(timeout=10)
        s = seconds or [float("nan")]
        return {
            "requests": len(seconds),
            "failures": failures,
            "p50_ms": round(1000 * percentile(s, 50), 1),
            "p99_ms": round(1000 * percentile(s, 99), 1),
            "max_ms": round(1000 * max(s), 1),
        }


async def closed(reader: asyncio.StreamReader) -> None:
    """Returns when the server closed the connection (EOF or a reset)."""
    with contextlib.suppress(ConnectionError, OSError):
        while await reader.read(65536):
            pass


async def trickler(port: int, closed_after: list[float], stop: asyncio.Event) -> None:
    began = time.monotonic()
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    writer.write(b"GET /healthz HTTP/1.1\r\nHost: bench\r\nX-Slow: ")
    ended = asyncio.ensure_future(closed(reader))
    try:
        while not ended.done() and not stop.is_set():
            writer.write(b"a")
            await writer.drain()
            await asyncio.wait([ended], timeout=1.0)
    except (ConnectionError, OSError):
        pass
    if ended.done():
        closed_after.append(time.monotonic() - began)
    ended.cancel()
    writer.close()


async def idler(port: int, closed_after: list[float], stop: asyncio.Event) -> None:
    reader, writer = await asyncio.open_connection("127.0.0.1", port)
    writer.write(REQUEST)
    await writer.drain()
    head = await reader.readuntil(b"\r\n\r\n")
    length = next(
        int(h.split(b":")[1]) for h in head.split(b"\r\n") if h.lower().startswith(b"content-length")
    )
    await reader.readexactly(length)
    answered = time.monotonic()
    ended = asyncio.ensure_future(closed(reader))
    stopped = asyncio.ensure_future(stop.wait())
    await asyncio.wait([ended, stopped], return_when=asyncio.FIRST_COMPLETED)
    stopped.cancel()
    if ended.done():
        closed_after.append(time.monotonic() - answered)
    ended.cancel()
    writer.close()


async def attack(port: int, trickle: int, idle: int, grace_s: float) -> dict[str, Any]:
    stop = asyncio.Event()
    trickled: list[float] = []
    idled: list[float] = []
    tasks: list[asyncio.Task[None]] = []
    kinds = [trickler] * trickle + [idler] * idle
    kinds = [kinds[k] for k in sorted(range(len(kinds)), key=lambda k: (k * 7919) % len(kinds))]  # mixed
    for k in range(0, len(kinds), WAVE):
        for kind in kinds[k : k + WAVE]:
            tasks.append(asyncio.ensure_future(kind(port, trickled if kind is trickler else idled, stop)))
        await asyncio.sleep(0.05)
    opened_all = time.monotonic()
    while time.monotonic() - opened_all < grace_s and len(trickled) + len(idled) < len(kinds):
        await asyncio.sleep(0.5)
    open_then = len(kinds) - len(trickled) - len(idled)
    stop.set()
    results = await asyncio.gather(*tasks, return_exceptions=True)
    refused = sum(isinstance(r, BaseException) for r in results)

    def spread(values: list[float]) -> dict[str, Any]:
        v = values or [float("nan")]
        return {"closed": len(values), "p50_s": round(percentile(v, 50), 2), "max_s": round(max(v), 2)}

    return {
        "trickling": {"opened": trickle, **spread(trickled)},
        "idle_keep_alive": {"opened": idle, **spread(idled)},
        "still_open_after_grace": open_then,
        "failed_to_open": refused,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trickle", type=int, default=2000)
    parser.add_argument("--idle", type=int, default=1000)
    parser.add_argument("--grace", type=float, default=30.0, help="seconds after the last connection opened")
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()
    limit = raise_file_limit(2 * (args.trickle + args.idle) + 512)  # the server (a child) inherits it
    figures: dict[str, Any] = {"machine": machine(), "ulimit_n": limit}
    with tempfile.TemporaryDirectory(prefix="bench-slow-") as data_dir:
        service = Service(ROOT, Path(data_dir))
        try:
            alone = Latency(service.url)
            time.sleep(10)
            figures["healthz_alone"] = alone.stop()
            meanwhile = Latency(service.url)
            figures["slow_clients"] = asyncio.run(attack(service.port, args.trickle, args.idle, args.grace))
            figures["healthz_meanwhile"] = meanwhile.stop()
        finally:
            service.stop()
    figures["machine"]["load_average_after"] = [round(v, 2) for v in os.getloadavg()]
    print(json.dumps(figures, indent=2))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


if __name__ == "__main__":
    main()
