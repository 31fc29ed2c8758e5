"""Nothing CPU-heavy on the event loop (issue 24 item 2): while the worst inputs known
for the result page's highlighting, its event stream's final render, the instructor's
diff, the similar pairs and the class's tables are served, the loop never computes for
long, and /healthz from another client keeps answering.  On a real uvicorn, the local
runner.

The failure guarded against is a loop frozen for seconds to minutes (28 s for the `/*x`
result page, 22 s and 250 s for the 300- and 600-line diffs; the highlighting, linear
now, would still cost the loop 0.25-0.5 s of CPU a page).  Two measures:
- the loop's own busy stretches (app.loop_watch: the CPU time its thread spends between
  two 20 ms ticks, from /metrics): none may reach 0.25 s; with the work off the loop the
  longest was under 0.05 s, and with the page's highlighting put back on the loop one
  stretch reached 0.25-0.5 s and failed it.  CPU time, not wall time, so a machine with
  a CPU hog per core, which delays the process but gives the loop no work, cannot fail
  it;
- the wall clock, as a client sees it: 90 % of the /healthz probes within 1 s, none over
  5 s.  On 2 cores at a load average of 20 the web process sometimes waits 1.2-1.4 s for
  the processor, a wait no code of ours can shorten; a freeze fails either way."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from contextlib import ExitStack

import httpx

from tests.utils.fairness import client_from
from tests.utils.heavy import ONE_CHARACTER_TOKENS, UNCLOSED_COMMENTS, near_copies
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, TOKEN, LiveServer, graded_body, wait_batch


def _batch(http: httpx.Client) -> tuple[str, dict[str, str]]:
    """A batch of the near-copy pairs and the lexer's worst files; its ids by file name."""
    files = {"unclosed.vert": UNCLOSED_COMMENTS, "tokens.vert": ONE_CHARACTER_TOKENS}
    for n in (300, 600):
        a, b = near_copies(n)
        files[f"a{n}.vert"] = "\n".join(a).encode()
        files[f"b{n}.vert"] = "\n".join(b).encode()
    made = http.post("/api/batches", files=[("files", (k, v)) for k, v in files.items()], headers=AUTH)
    assert made.status_code == 202, made.text
    batch_id: str = made.json()["id"]
    wait_batch(http, batch_id, timeout=600)
    rows = http.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
    return batch_id, {row["file"]: row["submission_id"] for row in rows}


def _final_render(http: httpx.Client, submission_id: str) -> str:
    """The event stream's `done` event (the graded part of the page, drawn for it)."""
    with http.stream("GET", f"/s/{submission_id}/events") as response:
        assert response.status_code == 200
        lines = response.iter_lines()
        for line in lines:
            if line == "event: done":
                return next(lines)
    raise AssertionError("the stream ended without its done event")


def _heavy_requests(http: httpx.Client, student: list[str], batch_id: str, ids: dict[str, str]) -> None:
    """Each worst case once, with what its answer must hold."""
    for submission_id in student:
        page = http.get(f"/s/{submission_id}")
        assert page.status_code == 200 and 'id="source"' in page.text
        assert '"html"' in _final_render(http, submission_id)
    base = f"/instructor/batches/{batch_id}"
    for n in (300, 600):
        diff = http.get(f"{base}/diff?a={ids[f'a{n}.vert']}&b={ids[f'b{n}.vert']}")
        assert diff.status_code == 200 and diff.text.count('<tr class="diff_row') == n + n // 50
    similar = http.get(f"{base}/similar")
    assert similar.status_code == 200 and "a300.vert" in similar.text  # the near-copies are paired
    assert http.get(f"/api/batches/{batch_id}/results.csv", headers=AUTH).status_code == 200
    assert http.get(f"/api/batches/{batch_id}/scores.svg", headers=AUTH).status_code == 200


def test_healthz_answers_while_the_worst_inputs_are_served(
    live_server_factory: Callable[..., LiveServer],
) -> None:
    server = live_server_factory(GRADER_WORKERS="2")
    with ExitStack() as stack:
        setup, prober = (stack.enter_context(client_from(f"127.0.0.{k}", server, 600)) for k in (2, 3))
        batch_id, ids = _batch(setup)
        student = []
        for name, source in (("unclosed.vert", UNCLOSED_COMMENTS), ("tokens.vert", ONE_CHARACTER_TOKENS)):
            made = setup.post("/api/submissions", files={"file": (name, source)})
            assert made.status_code == 201, made.text
            student.append(made.json()["id"])
        for submission_id in student:
            wait_until(lambda i=submission_id: graded_body(setup, i), what="the student's grade")
        heavy = [stack.enter_context(client_from(f"127.0.0.{k}", server, 600)) for k in (4, 5, 6)]
        for http in heavy:
            made = http.post("/instructor/login", data={"token": TOKEN}, follow_redirects=False)
            assert made.status_code == 303
        failures: list[BaseException] = []

        def serve(http: httpx.Client) -> None:
            try:
                _heavy_requests(http, student, batch_id, ids)
            except BaseException as exc:  # reported by the test's thread
                failures.append(exc)

        busy_before = _long_busy_stretches(prober)
        workers = [threading.Thread(target=serve, args=(http,)) for http in heavy]
        for worker in workers:
            worker.start()
        latencies = []
        while any(w.is_alive() for w in workers):
            started = time.monotonic()
            assert prober.get("/healthz").status_code == 200
            latencies.append(time.monotonic() - started)
            time.sleep(0.05)
        for worker in workers:
            worker.join()
        assert not failures, failures
        assert _long_busy_stretches(prober) == busy_before  # no new stretch of 0.25 s or more
    ordered = sorted(latencies)
    assert len(ordered) >= 10, ordered
    assert ordered[int(len(ordered) * 0.9)] < 1.0 and ordered[-1] < 5.0, ordered[-10:]


def _long_busy_stretches(http: httpx.Client) -> float:
    """How many of the loop's busy stretches so far reached 0.25 s (app.loop_watch)."""
    text = http.get("/metrics").text
    values = {}
    for line in text.splitlines():
        if line.startswith("grader_event_loop_busy_seconds_"):
            name, _, value = line.rpartition(" ")
            values[name] = float(value)
    return (
        values["grader_event_loop_busy_seconds_count"]
        - values['grader_event_loop_busy_seconds_bucket{le="0.25"}']
    )
