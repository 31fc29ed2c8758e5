// The upload page: choose or drop a file, refuse what cannot be a shader right here
// (empty, binary, too large: no result page for those), upload, then go to the result
// page, which receives the grade the moment it is stored.  Also lists the history.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("page-data").textContent);
  const t = data.t;
  const lang = data.lang;
  const $ = (name) => document.getElementById(name);
  const form = $("upload-form");
  const input = $("file-input");
  const zone = $("drop-zone");
  const text = $("drop-text");
  const error = $("upload-error");
  const stage = $("upload-stage");
  const button = $("submit-button");
  const maxBytes = Number(form.dataset.maxBytes) || 65536;
  let chosen = null;

  const MAGIC = [
    [[0x89, 0x50, 0x4e, 0x47], "PNG"], [[0xff, 0xd8, 0xff], "JPEG"], [[0x47, 0x49, 0x46, 0x38], "GIF"],
    [[0x25, 0x50, 0x44, 0x46], "PDF"], [[0x50, 0x4b, 0x03, 0x04], "ZIP"], [[0x7f, 0x45, 0x4c, 0x46], "ELF"],
  ];

  function showError(message) {
    error.textContent = message;
    error.hidden = false;
    stage.textContent = "";
    button.disabled = false;
    button.textContent = t.submit;
  }

  function format(template, values) {
    return template.replace(/\{(\w+)\}/g, (m, k) => (k in values ? String(values[k]) : m));
  }

  // What is wrong with the file for an upload, or "" when it may be a shader.
  async function problem(file) {
    if (file.size === 0) return t.empty_file;
    if (file.size > maxBytes) return format(t.too_big, {size: file.size, limit: maxBytes});
    const head = new Uint8Array(await file.slice(0, 8192).arrayBuffer());
    for (const [bytes, kind] of MAGIC) {
      if (bytes.every((b, k) => head[k] === b)) return format(t.binary_file, {kind: kind});
    }
    if (head.includes(0)) return format(t.binary_file, {kind: "NUL"});
    return "";
  }

  async function choose(file) {
    chosen = file;
    error.hidden = true;
    text.textContent = file ? file.name + " (" + file.size + " B)" : t.drop;
    zone.classList.remove("chosen", "refused");
    if (file) {
      const wrong = await problem(file);
      // green only for a file that may be a shader; a refused one is red, its reason in view
      zone.classList.add(wrong ? "refused" : "chosen");
      if (wrong) {
        showError(wrong);
        error.scrollIntoView({block: "nearest"});
      }
    }
  }
  input.addEventListener("change", () => choose(input.files[0] || null));
  ["dragenter", "dragover"].forEach((name) => zone.addEventListener(name, (e) => {
    e.preventDefault(); zone.classList.add("over");
  }));
  ["dragleave", "drop"].forEach((name) => zone.addEventListener(name, (e) => {
    e.preventDefault(); zone.classList.remove("over");
  }));
  zone.addEventListener("drop", (e) => {
    if (e.dataTransfer && e.dataTransfer.files.length) choose(e.dataTransfer.files[0]);
  });

  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    error.hidden = true;
    if (!chosen) { showError(t.no_file); return; }
    const wrong = await problem(chosen);
    if (wrong) { showError(wrong); return; }
    const body = new FormData();
    body.append("file", chosen, chosen.name);
    // Launched from the course (LTI): the page's ticket says who uploads, not a typed name.
    const ticket = $("lti-ticket");
    const typed = $("student-input");
    const student = ticket ? $("lti-student").querySelector("strong").textContent : typed.value.trim();
    if (ticket) body.append("lti_ticket", ticket.value);
    else if (student) body.append("student", student);
    button.disabled = true;
    button.textContent = t.uploading;
    stage.textContent = t.stage_uploading;
    try {
      const response = await fetch("/api/submissions", {method: "POST", body: body});
      const answer = await response.json().catch(() => ({}));
      if (!response.ok) {
        const err = answer.error || {};
        showError((lang === "ja" ? err.message_ja : err.message) || String(response.status));
        return;
      }
      window.GraderHistory.add({
        id: answer.id, file: chosen.name, student: student, time: new Date().toISOString(), verdict: "",
      });
      window.location.href = "/s/" + encodeURIComponent(answer.id) + "?lang=" + lang;
    } catch (err) {
      showError(String(err));
    }
  });

  // -- history ----------------------------------------------------------------------
  // A named student's attempts come from the server (this browser named them first); the
  // browser's own list (localStorage) keeps anonymous uploads and is the fallback.
  const verdictWords = {passed: t.passed, failed: t.failed, error: t.verdict_error, not_graded: t.verdict_error};
  // a time stored without its zone (older entries, the API on SQLite) is the server's UTC
  const inUtc = (iso) => (/([zZ]|[+-]\d\d:?\d\d)$/.test(iso) ? iso : iso + "Z");
  const shown = (iso) => new Date(inUtc(iso)).toLocaleString(lang === "ja" ? "ja-JP" : "en-GB",
    {year: "numeric", month: "short", day: "numeric", hour: "numeric", minute: "2-digit", timeZoneName: "short"});
  let server = {student: null, attempts: []};

  function verdictText(item) {
    if (item.verdict === "withheld") return format(t.verdict_withheld, {date: item.release_at ? shown(item.release_at) : ""});
    // a compile error, a timeout or a rejected file is graded: not passed, 0 points;
    // only the service's own failure is "not graded"
    const zero = item.verdict === "error" && item.status && item.status !== "internal_error";
    if (zero) return t.failed + " 0/" + (item.max_score || 100);
    const words = verdictWords[item.verdict] || t.verdict_pending;
    const scored = typeof item.score === "number" && item.verdict !== "error" && item.verdict !== "not_graded";
    return words + (scored ? " " + item.score + "/" + (item.max_score || 100) : "");
  }

  function entries() {
    const fromServer = server.attempts.map((a) => ({id: a.id, file: a.file, time: a.created_at,
      verdict: a.verdict === "pending" ? "" : a.verdict, status: a.status, score: a.score,
      max_score: a.max_score, release_at: a.release_at, kept: true}));
    const known = new Set(fromServer.map((a) => a.id));
    const local = window.GraderHistory.list().filter((i) => !known.has(i.id));
    return fromServer.concat(local).sort((a, b) => String(inUtc(b.time || "")).localeCompare(inUtc(a.time || "")));
  }

  function drawHistory() {
    const items = entries();
    const list = $("history-list");
    list.textContent = "";
    if (server.student) $("history-heading").textContent = format(t.history_server, {name: server.student});
    items.forEach((item) => {
      const li = document.createElement("li");
      li.className = "history-item " + (item.verdict || "pending");
      li.dataset.id = item.id;
      if (item.kept) li.dataset.kept = "server";
      const link = document.createElement("a");
      link.href = "/s/" + encodeURIComponent(item.id) + "?lang=" + lang;
      link.textContent = item.file || item.id;
      const when = document.createElement("time");
      when.dateTime = item.time || "";
      when.textContent = item.time ? shown(item.time) : "";
      const verdict = document.createElement("span");
      verdict.className = "history-verdict";
      verdict.textContent = verdictText(item);
      li.append(link, " ", when, " ", verdict);
      list.appendChild(li);
    });
    $("history-empty").hidden = items.length > 0;
    $("history-clear").hidden = window.GraderHistory.list().length === 0;
  }
  $("history-clear").addEventListener("click", () => { window.GraderHistory.clear(); drawHistory(); });

  async function fromServer() {
    try {
      const response = await fetch("/api/students/me/attempts", {credentials: "same-origin"});
      if (response.ok) server = await response.json();
    } catch (err) { /* offline: the browser's own list */ }
  }

  // One look at the server for every entry still grading; true while some still are.
  async function settle() {
    await fromServer();
    // still grading, or held until a release that has come since
    const released = (item) => item.verdict === "withheld" && item.release_at && new Date(item.release_at) <= new Date();
    const waiting = window.GraderHistory.list().filter((item) => !item.verdict || released(item));
    await Promise.all(waiting.map(async (item) => {
      try {
        const response = await fetch("/api/submissions/" + encodeURIComponent(item.id));
        if (!response.ok) return;
        const body = await response.json();
        if (body.state !== "done") return;
        const verdict = body.release ? "withheld" : body.status !== "graded" ? "error" : (body.passed ? "passed" : "failed");
        window.GraderHistory.update(item.id, {verdict: verdict, status: body.status, time: body.created_at,
          score: typeof body.score === "number" ? body.score : null, max_score: body.max_score || 100,
          release_at: body.release ? body.release.shown_after : null});
      } catch (err) { /* offline: asked again on the next round */ }
    }));
    drawHistory();
    return entries().some((item) => !item.verdict);
  }

  // a submission left while it graded is asked after until it is graded, not only once
  let delay = 2000;
  async function poll() {
    if (await settle()) {
      setTimeout(poll, delay);
      delay = Math.min(delay * 1.5, 30000);
    }
  }
  drawHistory();
  poll();
})();
