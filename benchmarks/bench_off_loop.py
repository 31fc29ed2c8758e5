"""Benchmark: the work that used to freeze the event loop, before and after (issue 24 item 2).

    PYTHONPATH=. python benchmarks/bench_off_loop.py [--old] [--json out.json]

In this process, the seconds each worst case takes: the result page's highlighting of
63 KB of `/*x` (no `*/`) and of 62 KB of one-character tokens (app.views.source_view),
the instructor's diff of 300-, 600- and 4900-line near-copies (app.views.diff_view),
and copydetect's fingerprint of the `/*x` file (app.similarity).  With `--old`, also
what the old code took on them: pygments' own GLSL lexer, difflib.HtmlDiff (300 lines
only: 600 took over 250 s) and the fingerprint without the closed comment: about a
minute and a half more.

Then against a real uvicorn (`python -m app`, local runner): `/healthz` latency from
another client (a fresh connection every 0.05 s) alone for 5 s, and while three
clients fetch the `/*x` and token files' result pages, their event streams' final
renders, the two near-copy diffs and the batch's similar pairs, three rounds each
(the first draws them, later ones are cached).
"""

from __future__ import annotations

import argparse
import difflib
import json
import os
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import httpx
from benchlib import Service, percentile

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.utils.heavy import ONE_CHARACTER_TOKENS, UNCLOSED_COMMENTS, near_copies  # noqa: E402
from tests.utils.web import AUTH, TOKEN, wait_batch  # noqa: E402


def seconds(work: Callable[[], object]) -> float:
    began = time.perf_counter()
    work()
    return round(time.perf_counter() - began, 3)


def in_process(old: bool) -> dict[str, float]:
    from pygments.lexers import get_lexer_by_name

    from app.similarity import _fingerprint
    from app.views.diff_view import compared
    from app.views.source_view import _highlight

    unclosed, tokens = UNCLOSED_COMMENTS.decode(), ONE_CHARACTER_TOKENS.decode()
    found = {
        "highlight_unclosed_s": seconds(lambda: _highlight(unclosed, 600.0)),
        "highlight_tokens_s": seconds(lambda: _highlight(tokens, 600.0)),
        "fingerprint_unclosed_s": seconds(lambda: _fingerprint(unclosed, None)),
    }
    for n in (300, 600, 4900):
        a, b = near_copies(n)
        found[f"diff_{n}_lines_s"] = seconds(lambda a=a, b=b: compared(a, b, "a", "b", 600.0))
    if old:
        lexer = get_lexer_by_name("glsl", stripnl=False, ensurenl=False)
        found["old_highlight_unclosed_s"] = seconds(lambda: list(lexer.get_tokens(unclosed)))
        a, b = near_copies(300)
        found["old_htmldiff_300_lines_s"] = seconds(
            lambda: difflib.HtmlDiff(tabsize=4, wrapcolumn=72).make_table(a, b)
        )
        import copydetect

        found["old_fingerprint_unclosed_s"] = seconds(
            lambda: copydetect.CodeFingerprint(
                "x.vert", 25, 1, language="glsl", fp=__import__("io").StringIO(unclosed)
            )
        )
    return found


def probe(url: str, stopping: threading.Event, every: float = 0.05) -> list[float]:
    times: list[float] = []
    with httpx.Client(transport=httpx.HTTPTransport(local_address="127.0.0.3"), timeout=120) as http:
        while not stopping.wait(every):
            began = time.perf_counter()
            assert http.get(f"{url}/healthz", headers={"Connection": "close"}).status_code == 200
            times.append(time.perf_counter() - began)
    return times


def summary(times: list[float]) -> dict[str, Any]:
    return {
        "requests": len(times),
        "p50_ms": round(1000 * percentile(times, 50)),
        "p99_ms": round(1000 * percentile(times, 99)),
        "max_ms": round(1000 * max(times)),
    }


def prepared(http: httpx.Client) -> tuple[list[str], str, dict[str, str]]:
    files = {"unclosed.vert": UNCLOSED_COMMENTS, "tokens.vert": ONE_CHARACTER_TOKENS}
    for n in (300, 600):
        a, b = near_copies(n)
        files[f"a{n}.vert"], files[f"b{n}.vert"] = "\n".join(a).encode(), "\n".join(b).encode()
    made = http.post("/api/batches", files=[("files", (k, v)) for k, v in files.items()], headers=AUTH)
    batch_id = made.json()["id"]
    wait_batch(http, batch_id, timeout=600)
    rows = http.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
    ids = {row["file"]: row["submission_id"] for row in rows}
    return [ids["unclosed.vert"], ids["tokens.vert"]], batch_id, ids


def heavy(url: str, student: list[str], batch_id: str, ids: dict[str, str]) -> None:
    with httpx.Client(base_url=url, timeout=600) as http:
        http.post("/instructor/login", data={"token": TOKEN})
        for _round in range(3):
            for submission_id in student:
                http.get(f"/s/{submission_id}")
                with http.stream("GET", f"/s/{submission_id}/events") as stream:
                    for line in stream.iter_lines():
                        if line == "event: done":
                            break
            for n in (300, 600):
                http.get(f"/instructor/batches/{batch_id}/diff?a={ids[f'a{n}.vert']}&b={ids[f'b{n}.vert']}")
            http.get(f"/instructor/batches/{batch_id}/similar")


def served(root: Path) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as folder:
        service = Service(root, Path(folder), GRADER_INSTRUCTOR_TOKEN=TOKEN, GRADER_WORKERS="2")
        try:
            with httpx.Client(base_url=service.url, timeout=600) as http:
                student, batch_id, ids = prepared(http)
            stopping = threading.Event()
            alone: list[float] = []
            prober = threading.Thread(target=lambda: alone.extend(probe(service.url, stopping)))
            prober.start()
            time.sleep(5)
            stopping.set()
            prober.join()
            stopping = threading.Event()
            meanwhile: list[float] = []
            prober = threading.Thread(target=lambda: meanwhile.extend(probe(service.url, stopping)))
            prober.start()
            began = time.perf_counter()
            clients = [
                threading.Thread(target=heavy, args=(service.url, student, batch_id, ids)) for _ in range(3)
            ]
            for client in clients:
                client.start()
            for client in clients:
                client.join()
            took = time.perf_counter() - began
            stopping.set()
            prober.join()
        finally:
            service.stop()
    return {
        "healthz_alone": summary(alone),
        "healthz_meanwhile": summary(meanwhile),
        "heavy_requests_s": round(took, 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--old", action="store_true", help="also time the old code (about 90 s more)")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    result = {
        "machine": {"cpus": os.cpu_count(), "load_average_before": [round(v, 2) for v in os.getloadavg()]},
        "in_process": in_process(args.old),
        "service": served(ROOT),
    }
    result["machine"]["load_average_after"] = [round(v, 2) for v in os.getloadavg()]
    text = json.dumps(result, indent=2)
    print(text)
    if args.json:
        args.json.write_text(text + "\n")


if __name__ == "__main__":
    main()
