// The result page: poll until graded, then show verdict, diagnoses, source, frames, preview.
"use strict";
(function () {
  const t = window.GRADER.t;
  const lang = window.GRADER.lang;
  const root = document.getElementById("result");
  const id = root.dataset.id;
  const api = "/api/submissions/" + encodeURIComponent(id);
  const $ = (name) => document.getElementById(name);

  function el(tag, attrs, children) {
    const node = document.createElement(tag);
    Object.entries(attrs || {}).forEach(([k, v]) => {
      if (k === "text") node.textContent = v; else node.setAttribute(k, v);
    });
    (children || []).forEach((c) => node.appendChild(c));
    return node;
  }
  const message = (d) => (lang === "ja" ? d.message_ja : d.message) || d.message;

  function diagnoses(report) {
    const list = $("diagnoses");
    list.textContent = "";
    report.diagnoses.forEach((d) => {
      const where = d.line ? " (" + t.line + " " + d.line + (d.column ? ":" + d.column : "") + ")" : "";
      const item = el("li", {class: "diagnosis " + d.severity, "data-code": d.code}, [
        el("span", {class: "severity", text: t["sev_" + d.severity] || d.severity}),
        el("span", {class: "message", text: message(d) + where}),
      ]);
      if (d.detail && typeof d.detail.excerpt === "string") {
        item.appendChild(el("pre", {class: "excerpt", text: d.detail.excerpt}));
      }
      list.appendChild(item);
    });
    if (!report.diagnoses.length) list.appendChild(el("li", {class: "diagnosis ok", text: t.no_diagnoses}));
    $("diagnoses-section").hidden = false;
  }

  async function source(report) {
    const response = await fetch(api + "/source");
    if (!response.ok) return;
    const lines = (await response.text()).split("\n");
    const marks = {};
    report.diagnoses.forEach((d) => {
      if (!d.line) return;
      const rank = d.severity === "error" ? 2 : 1;
      if (!marks[d.line] || marks[d.line].rank < rank) marks[d.line] = {rank: rank, text: message(d), column: d.column};
    });
    const pre = $("source");
    pre.textContent = "";
    lines.forEach((line, k) => {
      const number = k + 1;
      const mark = marks[number];
      const row = el("span", {class: "line" + (mark ? (mark.rank === 2 ? " bad" : " warn") : ""), "data-line": String(number)}, [
        el("span", {class: "number", text: String(number).padStart(4, " ")}),
        el("span", {class: "code", text: " " + line}),
      ]);
      if (mark) row.setAttribute("title", mark.text);
      pre.appendChild(row);
      if (mark) pre.appendChild(el("span", {class: "marker", text: "      ^ " + mark.text}));
    });
    const hasErrorLine = Object.values(marks).some((m) => m.rank === 2);
    $("source-section").hidden = !(hasErrorLine || report.status === "compile_error" || report.status === "link_error");
  }

  function thumb(report, name) {
    const url = report.links.images[name];
    if (!url) return el("td", {class: "none", text: "—"});
    const img = el("img", {src: url, alt: name, class: "thumb", loading: "lazy", width: "96", height: "72"});
    img.addEventListener("click", () => {
      $("lightbox-image").src = url;
      $("lightbox-image").alt = name;
      $("lightbox").hidden = false;
    });
    return el("td", {}, [img]);
  }

  function frames(report) {
    const body = document.querySelector("#frames tbody");
    body.textContent = "";
    report.frames.forEach((f, k) => {
      const angle = (((f.angle * 180 / Math.PI) % 360 + 360) % 360).toFixed(0) + "°";
      body.appendChild(el("tr", {class: f.passed ? "pass" : "fail", "data-hidden": String(f.hidden)}, [
        el("td", {text: String(k)}),
        el("td", {text: f.set}),
        el("td", {text: angle}),
        el("td", {text: f.max_abs_error.toPrecision(3)}),
        el("td", {class: "mark", text: f.passed ? t.yes : t.no}),
        thumb(report, "student-" + k),
        thumb(report, "reference-" + k),
        thumb(report, "difference-" + k),
      ]));
    });
    $("frames-section").hidden = report.frames.length === 0;
  }

  function preview(report) {
    $("preview-section").hidden = false;
    if (report.status !== "graded") { $("preview-none").hidden = false; $("preview").hidden = true; return; }
    const img = $("preview");
    img.onerror = () => { img.hidden = true; $("preview-none").hidden = false; };
    img.src = report.links.preview;
  }

  function show(report) {
    $("state").textContent = t.done;
    $("state").dataset.state = "done";
    $("verdict").hidden = false;
    $("verdict").className = "verdict " + (report.passed ? "passed" : "failed");
    $("verdict-text").textContent = report.passed ? t.passed : t.failed;
    $("score").textContent = t.score + ": " + report.score + " / " + report.max_score;
    $("status-text").textContent = t["status_" + report.status] || "";
    diagnoses(report);
    frames(report);
    source(report);
    preview(report);
  }

  $("lightbox").addEventListener("click", () => { $("lightbox").hidden = true; });
  document.addEventListener("keydown", (e) => { if (e.key === "Escape") $("lightbox").hidden = true; });

  let delay = 300;
  async function poll() {
    try {
      const response = await fetch(api, {cache: "no-store"});
      const body = await response.json();
      if (response.ok && body.state === "done") { show(body); return; }
      if (response.ok) { $("state").textContent = t[body.state] || body.state; $("state").dataset.state = body.state; }
    } catch (err) { /* the server restarts: try again */ }
    delay = Math.min(delay * 1.3, 2000);
    setTimeout(poll, delay);
  }
  poll();
})();
