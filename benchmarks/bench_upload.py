"""One student's `?wait=true` upload, A/B across checkouts, each against its own uvicorn.

    python benchmarks/bench_upload.py [--rounds 20] [--back-to-back] [--json OUT] [CHECKOUT ...]

Starts `python -m app` from every checkout given (default: this one) on its own port
and data dir, warms each, then uploads, round after round, one new source to each
service in turn (the order alternating between rounds): the course's answer with a
comment of its own, as a student's resubmission is, so its hidden sets are drawn anew.
For each upload: the wall clock to the answer with the verdict, the engine's own time
inside the worker (`timings_ms.total` of that answer) and its stages, and the wall
clock until its first picture is served (the next upload starts only then, so no
service draws pictures while another answers).  With `--back-to-back` each round
uploads twice to a service, the second at once after the first's answer (as
`bench_service.py` does, and a student who resubmits): the figures are the second's,
whose verdict may wait for the first's picture step.  Prints medians and the load average.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import httpx
from benchlib import free_port

HERE = Path(__file__).resolve().parents[1]
SOURCE = (HERE / "examples" / "ggsample10.vert").read_bytes()


class Service:
    def __init__(self, checkout: Path, data_dir: Path) -> None:
        self.checkout = checkout
        self.url = f"http://127.0.0.1:{free_port()}"
        env = {
            **os.environ,
            "PYTHONPATH": str(checkout),
            "GRADER_DATA_DIR": str(data_dir),
            "GRADER_INSTRUCTOR_TOKEN": "bench-token-Yt6pW3nQ8zLr2Kx5",
            "GRADER_RATE_LIMIT_PER_MINUTE": "1000000",
            "GRADER_RATE_LIMIT_BURST": "1000000",
        }
        env.pop("DATABASE_URL", None)
        env.pop("GRADER_BROKER_URL", None)
        port = self.url.rsplit(":", 1)[1]
        self.process = subprocess.Popen(
            [sys.executable, "-m", "app", "--port", port, "--log-level", "warning"],
            cwd=checkout, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
        )  # fmt: skip
        self.http = httpx.Client(base_url=self.url, timeout=120)
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            try:
                if self.http.get("/healthz").status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.2)
        raise SystemExit(f"{checkout}: the service did not start")

    def upload(self, source: bytes, pictures: bool = True) -> dict[str, Any]:
        started = time.perf_counter()
        answer = self.http.post("/api/submissions?wait=true", files={"file": ("ggsample10.vert", source)})
        verdict = (time.perf_counter() - started) * 1000.0
        answer.raise_for_status()
        body = answer.json()
        images = (body.get("links") or {}).get("images") or body.get("images") or {}
        url = images.get("difference-0") if isinstance(images, dict) else None
        if url is None:
            raise SystemExit(f"{self.checkout}: no picture link in the answer: {sorted(body)}")
        if pictures:
            self.http.get(url).raise_for_status()  # waits for the pictures where they come after
        drawn = (time.perf_counter() - started) * 1000.0
        stages = {k: float(v) for k, v in body["timings_ms"].items()}
        engine = stages["total"]
        return {"verdict": verdict, "pictures": drawn, "engine": engine, "stages": stages, "url": url}

    def stop(self) -> None:
        self.http.close()
        self.process.terminate()
        self.process.wait(timeout=30)


def _medians(runs: list[dict[str, Any]]) -> dict[str, float]:
    out = {
        "verdict_p50_ms": statistics.median(r["verdict"] for r in runs),
        "pictures_p50_ms": statistics.median(r["pictures"] for r in runs),
        "engine_p50_ms": statistics.median(r["engine"] for r in runs),
        "outside_engine_p50_ms": statistics.median(r["verdict"] - r["engine"] for r in runs),
    }
    for stage in runs[0]["stages"]:
        out[f"stage_{stage}_p50_ms"] = statistics.median(r["stages"].get(stage, 0.0) for r in runs)
    return {k: round(v, 1) for k, v in out.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("checkouts", nargs="*", type=Path, default=[HERE])
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--back-to-back", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    checkouts = [c.resolve() for c in args.checkouts]
    runs: dict[Path, list[dict[str, Any]]] = {c: [] for c in checkouts}
    with tempfile.TemporaryDirectory() as tmp:
        services: list[Service] = []
        try:
            for i, checkout in enumerate(checkouts):  # each stopped below, even if a later one fails
                services.append(Service(checkout, Path(tmp) / str(i)))
            for service in services:
                for k in range(3):  # the connection, the workers' caches, the reference
                    service.upload(SOURCE + f"\n// warm {k}\n".encode())
            load_before = os.getloadavg()
            for k in range(args.rounds):
                for service in services if k % 2 == 0 else services[::-1]:
                    source = SOURCE + f"\n// run {k}\n".encode()
                    if args.back_to_back:
                        service.upload(source + b"// first\n", pictures=False)
                        second = service.upload(source, pictures=False)
                        service.http.get(second["url"]).raise_for_status()  # all drawn before the next
                        runs[service.checkout].append(second)
                    else:
                        runs[service.checkout].append(service.upload(source))
            load_after = os.getloadavg()
        finally:
            for service in services:
                service.stop()
    results = {str(c): _medians(runs[c]) for c in checkouts}
    mode = "back to back" if args.back_to_back else "one by one"
    print(f"load average before {load_before[0]:.2f}, after {load_after[0]:.2f}; {args.rounds} rounds {mode}")
    for name, r in results.items():
        print(
            f"{name}: verdict p50 {r['verdict_p50_ms']:.0f} ms, pictures {r['pictures_p50_ms']:.0f} ms, "
            f"engine {r['engine_p50_ms']:.0f} ms, outside the engine {r['outside_engine_p50_ms']:.0f} ms"
        )
        print("   stages: " + ", ".join(f"{k[6:-7]} {v}" for k, v in r.items() if k.startswith("stage_")))
    if args.json:
        out = {"rounds": args.rounds, "mode": mode, "load": [load_before, load_after], "results": results}
        args.json.write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
