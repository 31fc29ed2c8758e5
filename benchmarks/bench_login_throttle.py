"""Wrong instructor tokens against a live service: how many are checked, how fast the
refusals come, and whether the right token still gets in meanwhile (issue 24, item 5).

One client sends wrong bearer tokens (or wrong form logins) as fast as it can for
`--seconds`, first from one address, then spread over `--addresses` addresses (through
a trusted proxy, X-Forwarded-For); meanwhile another address sends the right token once
a second.  Prints the attempts sent, the ones checked (403/401), those refused (429),
and the right token's answers and latencies.

    PYTHONPATH=. python benchmarks/bench_login_throttle.py [--seconds 10] [--addresses 50]
"""

from __future__ import annotations

import argparse
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

import httpx
from benchlib import Service, percentile

ROOT = Path(__file__).resolve().parent.parent
TOKEN = "bench-token-Yt6pW3nQ8zLr2Kx5"


def _right_token(url: str, stop: threading.Event, answers: list[tuple[int, float]]) -> None:
    with httpx.Client(base_url=url, timeout=30) as client:
        while not stop.is_set():
            started = time.perf_counter()
            code = client.get(
                "/api/batches", headers={"Authorization": f"Bearer {TOKEN}", "X-Forwarded-For": "192.0.2.250"}
            ).status_code
            answers.append((code, time.perf_counter() - started))
            stop.wait(1.0)


def flood(url: str, seconds: float, addresses: int, form: bool) -> None:
    stop = threading.Event()
    right: list[tuple[int, float]] = []
    watcher = threading.Thread(target=_right_token, args=(url, stop, right))
    watcher.start()
    codes: Counter[int] = Counter()
    with httpx.Client(base_url=url, timeout=30) as client:
        deadline = time.monotonic() + seconds
        n = 0
        while time.monotonic() < deadline:
            address = f"198.51.{n % addresses // 250}.{n % addresses % 250 + 1}"
            if form:
                answer = client.post(
                    "/instructor/login", data={"token": "wrong"}, headers={"X-Forwarded-For": address}
                )
            else:
                headers = {"Authorization": "Bearer wrong", "X-Forwarded-For": address}
                answer = client.get("/api/batches", headers=headers)
            codes[answer.status_code] += 1
            n += 1
    stop.set()
    watcher.join()
    checked = codes[401] + codes[403]
    latencies = [t for _, t in right]
    print(
        f"{'form' if form else 'bearer'} from {addresses} address(es), {seconds:.0f} s: {n} sent "
        f"({n / seconds:.0f}/s), {checked} checked, {codes[429]} refused 429; right token from another "
        f"address: {Counter(c for c, _ in right)}, p50 {percentile(latencies, 50) * 1000:.1f} ms, "
        f"max {max(latencies) * 1000:.1f} ms"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--addresses", type=int, default=50)
    args = parser.parse_args()
    for addresses in (1, args.addresses):
        for form in (False, True):
            with tempfile.TemporaryDirectory() as data:
                service = Service(
                    ROOT, Path(data), GRADER_INSTRUCTOR_TOKEN=TOKEN, GRADER_WORKERS="1",
                    GRADER_TRUSTED_PROXIES="127.0.0.1",
                )  # fmt: skip
                try:
                    flood(service.url, args.seconds, addresses, form)
                finally:
                    service.stop()


if __name__ == "__main__":
    main()
