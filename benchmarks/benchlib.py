"""What the benchmarks share: the nearest-rank percentile, a free port, the machine, a live service."""

from __future__ import annotations

import os
import platform
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx


def percentile(values: list[float], q: float) -> float:
    """The nearest-rank q-th percentile (q in 0..100) of the measured values."""
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, round(q / 100.0 * (len(ordered) - 1)))]


def free_port() -> int:
    """A loopback port nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def client(**options: Any) -> httpx.Client:
    """One client for every request of a benchmark, a new connection for each.

    `httpx.get`/`httpx.post` build a client, and an SSL context loading the CA bundle, for
    every call: about 42 ms of CPU here, which a latency measured around them would count
    as the service's (docs/engine-bench.md, "Where the 38 ms went").  Keep-alive is off so
    each request still pays its own connection, as a fresh browser tab or `curl` does.
    """
    return httpx.Client(limits=httpx.Limits(max_keepalive_connections=0), **options)


def machine() -> dict[str, Any]:
    """What a figure was measured on: cores, load before, Python, the OpenGL driver."""
    from grader.gpu.context import create_gl_context, gl_info  # only the benchmarks that report it

    ctx = create_gl_context()
    info = gl_info(ctx)
    ctx.release()
    return {
        "cpus": os.cpu_count(),
        "load_average_before": [round(v, 2) for v in os.getloadavg()],
        "python": platform.python_version(),
        "gl_renderer": info["gl_renderer"],
        "gl_version": info["gl_version"],
    }


class Service:
    """`python -m app` on a free port with a data dir of its own (and any GRADER_* settings)."""

    def __init__(self, root: Path, data_dir: Path, **settings: str) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}"
        env = {
            **os.environ,
            "PYTHONPATH": os.pathsep.join([str(root), os.environ.get("PYTHONPATH", "")]),
            "GRADER_DATA_DIR": str(data_dir),
            "GRADER_RATE_LIMIT_PER_MINUTE": "1000000",
            "GRADER_RATE_LIMIT_BURST": "1000000",
            **settings,
        }
        env.pop("DATABASE_URL", None)
        # stderr kept in a file, so a refusal to start is said, not just "did not start"
        self._log = tempfile.TemporaryFile()  # noqa: SIM115 (closed in stop(), with the process)
        self.process = subprocess.Popen(
            [sys.executable, "-m", "app", "--port", str(self.port), "--log-level", "warning"],
            cwd=root,
            env=env,
            stdout=subprocess.DEVNULL,
            stderr=self._log,
        )
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and self.process.poll() is None:
            try:
                if httpx.get(f"{self.url}/healthz", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.1)
        self.stop()
        self._log.seek(0)
        said = self._log.read().decode(errors="replace").strip()
        raise SystemExit(f"the service did not start: {said[-2000:] or 'nothing on stderr'}")

    def stop(self) -> None:
        self.process.terminate()
        self.process.wait(timeout=20)
        self._log.close()
