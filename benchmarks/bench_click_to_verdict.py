"""Click to verdict in a real browser (Debian's chromium) against the API's own wait=true.

Each round, in turn on one live service:
- the API: `POST /api/submissions?wait=true` with one httpx client (a new connection
  each time), until the report is in;
- the page: on the upload page, the time from the click on the submit button to the
  moment an element with `data-verdict` is in the result page's document (the page
  posts, goes to the result page, and receives the graded part by server-sent events).
Both clocks are the page's own (`Date.now()` at the click, recorded in sessionStorage,
and a MutationObserver on the result page installed before its first byte), so the
browser figure includes the navigation, the event stream and the drawing.

    python benchmarks/bench_click_to_verdict.py --rounds 20
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.benchlib import Service, client, percentile  # noqa: E402

# Runs at the start of every document: the click time on the upload page, the time the
# verdict appears on the result page.
_PROBE = """
document.addEventListener("click", (e) => {
  if (e.target && e.target.id === "submit-button") sessionStorage.setItem("clicked", String(Date.now()));
}, true);
new MutationObserver((_, observer) => {
  if (document.querySelector("[data-verdict]")) {
    sessionStorage.setItem("verdict", String(Date.now()));
    observer.disconnect();
  }
}).observe(document, {childList: true, subtree: true});
"""


def summary(values: list[float]) -> dict[str, float]:
    return {"p50": round(statistics.median(values), 1), "p90": round(percentile(values, 90), 1)}


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--shader", type=Path, default=ROOT / "examples" / "wrong-cosine.vert")
    parser.add_argument("--chromium", default=shutil.which("chromium") or "/usr/bin/chromium")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    from playwright.sync_api import sync_playwright

    source = args.shader.read_bytes()
    api_ms: list[float] = []
    page_ms: list[float] = []
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p, client(timeout=120) as http:
        service = Service(ROOT, Path(tmp) / "data")
        browser = p.chromium.launch(executable_path=args.chromium, headless=True, args=["--no-sandbox"])
        try:
            context = browser.new_context(locale="ja-JP")
            context.add_init_script(_PROBE)
            page = context.new_page()
            for k in range(args.rounds + 2):  # two warm rounds
                data = source + f"\n// round {k}\n".encode()
                started = time.perf_counter()
                response = http.post(
                    f"{service.url}/api/submissions?wait=true", files={"file": ("w.vert", data)}
                )
                api = (time.perf_counter() - started) * 1000.0
                assert response.status_code == 201, response.text
                path = Path(tmp) / f"ggsample10-{k}.vert"
                path.write_bytes(data + b"// page\n")
                page.goto(f"{service.url}/?lang=ja")
                page.set_input_files("#file-input", str(path))
                page.evaluate("sessionStorage.clear()")
                page.click("#submit-button")
                page.wait_for_url("**/s/*")
                page.wait_for_selector("[data-verdict]", timeout=120000)
                times: dict[str, Any] = page.evaluate(
                    "({clicked: sessionStorage.getItem('clicked'),"
                    " verdict: sessionStorage.getItem('verdict')})"
                )
                if k >= 2:
                    api_ms.append(api)
                    page_ms.append(float(times["verdict"]) - float(times["clicked"]))
        finally:
            browser.close()
            service.stop()
    overhead = [b - a for a, b in zip(api_ms, page_ms, strict=True)]
    figures = {
        "rounds": args.rounds,
        "shader": args.shader.name,
        "api_wait_true_ms": summary(api_ms),
        "click_to_verdict_ms": summary(page_ms),
        "overhead_ms": {"p50": round(statistics.median(page_ms) - statistics.median(api_ms), 1),
                        "pairwise_p50": round(statistics.median(overhead), 1)},
    }  # fmt: skip
    print(json.dumps(figures, indent=2))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
