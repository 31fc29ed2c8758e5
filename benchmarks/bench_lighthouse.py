"""Lighthouse on every page kind of the service (issue 22): its accessibility, best
practices, SEO and performance scores and the performance metrics (LCP, CLS, TBT), at
Lighthouse's mobile (default) and desktop presets, in Japanese and English.

The service starts with an embedded SQLite in a temporary folder; the script makes what
the pages show (a passing, a failing, a compile-error and a held submission, a Moodle
class of 30 Japanese names graded as one batch, a student's kept attempts), logs in as
the instructor (the session cookie goes to Lighthouse as an extra header) and runs the
Lighthouse CLI once per page, preset and language.

    npm install --prefix /tmp/lh lighthouse
    CHROME_PATH=/usr/bin/chromium .venv/bin/python benchmarks/bench_lighthouse.py \
        --lighthouse /tmp/lh/node_modules/.bin/lighthouse --out docs/pages-bench.json

Figures on a loaded 2-core machine are noisy for performance (Lighthouse throttles the
CPU on top of it); the other three categories are pass/fail audits and do not vary."""

from __future__ import annotations

import argparse
import io
import json
import os
import subprocess
import sys
import tempfile
import time
import zipfile
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import httpx
from benchlib import Service, free_port, machine
from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
TOKEN = "lighthouse-bench-token-4Jx8Qw2Zr7Vm5Kp"
CATEGORIES = ("accessibility", "best-practices", "seo", "performance")
METRICS = {
    "lcp_ms": "largest-contentful-paint",
    "cls": "cumulative-layout-shift",
    "tbt_ms": "total-blocking-time",
}
FAMILY = ("佐藤", "鈴木", "高橋", "田中", "伊藤", "渡辺", "山本", "中村", "小林", "加藤")
GIVEN = ("太郎", "花子", "健一", "美咲", "翔")
CLASS_SIZE = 30
INSTRUCTOR_PAGES = ("/instructor/batches", "/instructor/students")


def _class_zip() -> bytes:
    """A Moodle "download all submissions" zip: 30 Japanese names, a few alike."""
    sources = [
        (EXAMPLES / name).read_bytes() for name in ("ggsample10.vert", "wrong-cosine.vert", "wrong-xor.vert")
    ]
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for k in range(CLASS_SIZE):
            name = f"{FAMILY[k % len(FAMILY)]} {GIVEN[k % len(GIVEN)]}"
            source = sources[k % 3] + f"// {k}\n".encode()
            archive.writestr(f"{name}_{2000 + k}_assignsubmission_file_/ggsample10.vert", source)
    return out.getvalue()


def _wait_batch(client: httpx.Client, batch: str) -> None:
    for _ in range(6000):
        if client.get(f"/api/batches/{batch}").json()["status"] == "done":
            return
        time.sleep(0.2)
    raise SystemExit(f"batch {batch} not graded")


def _student(client: httpx.Client, name: str) -> str:
    sent = client.post(
        "/api/submissions?wait=true",
        files={"file": (name, (EXAMPLES / name).read_bytes())},
        data={"student": "山田 花子"},
        timeout=300.0,
    )
    sent.raise_for_status()
    return str(sent.json()["id"])


def make_pages(url: str) -> dict[str, str]:
    """Every page kind's path, the student's first, then the instructor's (behind the login)."""
    with httpx.Client(base_url=url, timeout=120.0) as student:
        passing, failing, broken = (
            _student(student, n) for n in ("ggsample10.vert", "wrong-cosine.vert", "wrong-xor.vert")
        )
    with httpx.Client(base_url=url, headers={"Authorization": f"Bearer {TOKEN}"}, timeout=120.0) as client:
        held = client.post(
            "/api/batches", files=[("files", ("kadai10.vert", (EXAMPLES / "ggsample10.vert").read_bytes()))]
        )
        held_batch = held.json()["id"]
        _wait_batch(client, held_batch)
        client.put(
            f"/api/batches/{held_batch}/release", json={"release_at": "2099-01-20T09:00+09:00"}
        ).raise_for_status()
        held_item = client.get(f"/api/batches/{held_batch}/results.json").json()["results"][0][
            "submission_id"
        ]
        sent = client.post("/api/batches", files={"archive": ("ggsample10-class.zip", _class_zip())})
        sent.raise_for_status()
        batch = sent.json()["id"]
        _wait_batch(client, batch)
        key = client.get("/api/students").json()["students"][0]["key"]
    pages = {
        "upload": "/",
        "result passing": f"/s/{passing}",
        "result failing": f"/s/{failing}",
        "result compile error": f"/s/{broken}",
        "result held": f"/s/{held_item}",
        "404": "/no/such/page",
        "unknown submission": "/s/no-such-submission",
        "instructor login": "/instructor/login",
        "batch list": "/instructor/batches",
        "batch (30 names, similar pairs)": f"/instructor/batches/{batch}?min=0",
        "students": "/instructor/students",
        "student history": f"/instructor/students/attempts?key={httpx.QueryParams({'k': key})['k']}",
        "API docs": "/docs",
    }
    return dict(sorted(pages.items(), key=lambda item: item[1].startswith(INSTRUCTOR_PAGES)))


class Browser:
    """The chromium Lighthouse drives (through its debugging port), with a profile of its
    own: the instructor logs in there as in any browser, so the session cookie goes with
    every request of a page, its scripts' fetches included.  Lighthouse keeps the profile
    (--disable-storage-reset); the HTTP cache is emptied before each run instead, so every
    page loads cold as Lighthouse's own reset would load it."""

    def __init__(self, playwright: Any, profile: str) -> None:
        self.port = free_port()
        self.context = playwright.chromium.launch_persistent_context(
            profile, executable_path=_chrome(), headless=True,
            args=["--no-sandbox", f"--remote-debugging-port={self.port}"],
        )  # fmt: skip
        self.page = self.context.new_page()
        self.cdp = self.context.new_cdp_session(self.page)
        self.logged_in = False

    def log_in(self, url: str) -> None:
        self.page.goto(f"{url}/instructor/login")
        self.page.fill("#token-input", TOKEN)
        self.page.click("#login-button")
        self.page.wait_for_url("**/instructor/batches*")
        self.page.goto("about:blank")
        self.logged_in = True

    def empty_cache(self) -> None:
        self.cdp.send("Network.clearBrowserCache")


def lighthouse(binary: str, url: str, preset: str, port: int, lang: str) -> dict[str, Any]:
    """One Lighthouse run: the four scores, the three metrics and the failed audits."""
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.json"
        command = [
            binary, url, "--quiet", "--output=json", f"--output-path={report}",
            f"--only-categories={','.join(CATEGORIES)}",
            f"--port={port}", "--disable-storage-reset",
            f"--extra-headers={json.dumps({'Accept-Language': lang})}",
            "--max-wait-for-load=60000",
        ]  # fmt: skip
        if preset == "desktop":
            command.append("--preset=desktop")
        ran = subprocess.run(
            command, timeout=300, env={**os.environ, "CHROME_PATH": _chrome()}, capture_output=True, text=True
        )
        if not report.exists():  # Lighthouse audits no error document (a 404's status)
            return {"error": (ran.stderr.strip().splitlines() or ["no report"])[-1][:200]}
        found = json.loads(report.read_text())
    if found.get("runtimeError"):
        return {"error": found["runtimeError"]["message"][:200]}
    scores = {c: round(100 * (found["categories"][c]["score"] or 0)) for c in CATEGORIES}
    metrics = {k: found["audits"][a].get("numericValue") for k, a in METRICS.items()}
    failed = sorted(
        f"{c}:{ref['id']}"
        for c in CATEGORIES[:3]
        for ref in found["categories"][c]["auditRefs"]
        if ref["weight"] > 0
        and (found["audits"][ref["id"]]["score"] or 0) < 1
        and found["audits"][ref["id"]]["scoreDisplayMode"] not in ("notApplicable", "informative", "manual")
    )
    return {
        **scores,
        **{k: round(v, 3) if k == "cls" else round(v) for k, v in metrics.items() if v is not None},
        "failed": failed,
        "console": _console(found),
        "final_path": urlsplit(found.get("finalDisplayedUrl", url)).path,  # a redirect (no session) shows
        "where": {f: _where(found["audits"][f.split(":")[1]]) for f in failed},
    }


def _where(audit: dict[str, Any]) -> list[str]:
    """The first elements an audit failed on (their selectors), to know what to fix."""
    items = audit.get("details", {}).get("items", [])
    return [
        str(i.get("node", {}).get("selector") or i.get("source") or i.get("url") or "")[:120]
        for i in items[:4]
    ]


def _console(found: dict[str, Any]) -> list[str]:
    """What the page printed as errors: the reason of an errors-in-console failure."""
    items = found["audits"]["errors-in-console"].get("details", {}).get("items", [])
    printed = [f"{i.get('source', '')}: {i.get('description', '')} {i.get('url', '')}"[:300] for i in items]
    requests = found["audits"]["network-requests"].get("details", {}).get("items", [])
    return printed + [f"{r['statusCode']} {r['url']}" for r in requests if r.get("statusCode", 200) >= 400]


def _chrome() -> str:
    return os.environ.get("CHROME_PATH") or "/usr/bin/chromium"


def table(rows: list[dict[str, Any]]) -> str:
    lines = [
        "| page | preset | lang | a11y | best pr. | SEO | perf | LCP ms | CLS | TBT ms |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if "error" in r:
            lines.append(
                f"| {r['page']} | {r['preset']} | {r['lang']} | not audited: {r['error'][:90]} |||||||"
            )
            continue
        lines.append(
            f"| {r['page']} | {r['preset']} | {r['lang']} | {r['accessibility']} | {r['best-practices']}"
            f" | {r['seo']} | {r['performance']} | {r.get('lcp_ms', '')} | {r.get('cls', '')}"
            f" | {r.get('tbt_ms', '')} |"
        )
    return "\n".join(lines)


def run_all(url: str, args: argparse.Namespace) -> list[dict[str, Any]]:
    """Lighthouse on each page, preset and language, in the order make_pages gives."""
    pages = make_pages(url)
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as profile, sync_playwright() as playwright:
        browser = Browser(playwright, profile)
        for name, path in pages.items():
            if args.only and not any(o in name for o in args.only):
                continue
            if path.startswith(INSTRUCTOR_PAGES) and not browser.logged_in:
                browser.log_in(url)
            for preset in args.presets:
                for lang in args.langs:
                    browser.empty_cache()
                    page = f"{url}{path}{'&' if '?' in path else '?'}lang={lang}"
                    rows.append(
                        {
                            "page": name,
                            "preset": preset,
                            "lang": lang,
                            **lighthouse(args.lighthouse, page, preset, browser.port, lang),
                        }
                    )
                    print(json.dumps(rows[-1], ensure_ascii=False), flush=True)
        browser.context.close()
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lighthouse", default="lighthouse", help="the Lighthouse CLI")
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "pages-bench.json")
    parser.add_argument("--presets", nargs="+", default=["mobile", "desktop"])
    parser.add_argument("--langs", nargs="+", default=["ja", "en"])
    parser.add_argument("--only", nargs="*", default=[], help="pages whose name contains one of these")
    args = parser.parse_args()
    about = machine()
    with tempfile.TemporaryDirectory() as data:
        service = Service(ROOT, Path(data), GRADER_INSTRUCTOR_TOKEN=TOKEN)
        try:
            rows = run_all(service.url, args)
        finally:
            service.stop()
    ran = subprocess.run([args.lighthouse, "--version"], capture_output=True, text=True, check=False)
    result = {
        "machine": about,
        "lighthouse": ran.stdout.strip(),
        "command": " ".join(sys.argv[1:]).replace(args.lighthouse, "lighthouse"),
        "results": rows,
    }
    args.out.write_text(json.dumps(result, ensure_ascii=False, indent=1) + "\n")
    print(table(rows))


if __name__ == "__main__":
    main()
