// The instructor's pages: upload a batch; follow one batch's progress (server-sent
// events), sort and filter its table, refresh its charts, open a pair's diff, regrade.
"use strict";
(function () {
  function errorText(body, status, lang) {
    const err = (body && body.error) || {};
    return (lang === "ja" ? err.message_ja : err.message) || ("HTTP " + status);
  }

  // -- times in the reader's own zone (the server writes UTC) ----------------------------
  const pageLang = document.documentElement.lang === "ja" ? "ja-JP" : "en-GB";
  function localTime(iso) {
    const moment = new Date(iso);
    return isNaN(moment) ? iso : moment.toLocaleString(pageLang, {year: "numeric", month: "short",
      day: "numeric", hour: "numeric", minute: "2-digit", timeZoneName: "short"});
  }
  document.querySelectorAll("time[data-local]").forEach((when) => { when.textContent = localTime(when.dateTime); });

  // -- a batch's release of the hidden sets ---------------------------------------------
  const release = document.getElementById("release-form");
  if (release) {
    const state = document.getElementById("release-state");
    const message = document.getElementById("release-message");
    const input = document.getElementById("release-input");
    const show = (body) => {
      const at = body.release_at;
      state.textContent = !at ? release.dataset.atOnce
        : (body.released ? release.dataset.released : release.dataset.until) + " " + localTime(at);
      state.dataset.released = String(body.released);
      if (body.batch_release_at) {  // the input shows the reader's own local time
        const moment = new Date(body.batch_release_at);
        const pad = (n) => String(n).padStart(2, "0");
        input.value = moment.getFullYear() + "-" + pad(moment.getMonth() + 1) + "-" + pad(moment.getDate()) +
          "T" + pad(moment.getHours()) + ":" + pad(moment.getMinutes());
      } else input.value = "";
    };
    // a local time with this browser's offset and zone name: stored with its zone
    const withZone = (moment) => {
      const offset = -moment.getTimezoneOffset();
      const pad = (n) => String(Math.floor(Math.abs(n))).padStart(2, "0");
      const local = new Date(moment.getTime() + offset * 60000).toISOString().slice(0, 16);
      return local + (offset >= 0 ? "+" : "-") + pad(offset / 60) + ":" + pad(offset % 60);
    };
    const send = async (at, now) => {
      const zone = Intl.DateTimeFormat().resolvedOptions().timeZone || null;
      const response = await fetch(release.dataset.api, {method: "PUT", credentials: "same-origin",
        headers: {"Content-Type": "application/json"},
        body: JSON.stringify({release_at: at, zone: zone, now: Boolean(now)})});
      const body = await response.json().catch(() => null);
      if (!response.ok) { message.textContent = errorText(body, response.status, release.dataset.lang); return; }
      show(body);
      message.textContent = release.dataset.saved;
    };
    release.addEventListener("submit", (e) => {
      e.preventDefault();
      send(input.value ? withZone(new Date(input.value)) : null);
    });
    // by the server's clock: this computer's may be a little behind it
    document.getElementById("release-now").addEventListener("click", () => send(null, true));
    document.getElementById("release-default").addEventListener("click", () => send(null));
    fetch(release.dataset.api, {credentials: "same-origin"}).then((r) => r.json()).then(show).catch(() => {});
  }

  // -- the batch list: upload ----------------------------------------------------------
  const form = document.getElementById("batch-form");
  if (form) {
    const input = document.getElementById("batch-files");
    const button = document.getElementById("batch-submit");
    const error = document.getElementById("batch-error");
    const lang = form.dataset.lang;
    const label = button.textContent;
    form.addEventListener("submit", async (e) => {
      e.preventDefault();
      error.hidden = true;
      const files = Array.from(input.files || []);
      if (!files.length) { error.textContent = form.dataset.noFile; error.hidden = false; return; }
      const data = new FormData();
      if (files.length === 1 && /\.zip$/i.test(files[0].name)) data.append("archive", files[0], files[0].name);
      else files.forEach((f) => data.append("files", f, f.name));
      button.disabled = true;
      button.textContent = form.dataset.uploading;
      try {
        const response = await fetch("/api/batches", {method: "POST", body: data, credentials: "same-origin"});
        const body = await response.json().catch(() => null);
        if (!response.ok) throw new Error(errorText(body, response.status, lang));
        window.location.href = "/instructor/batches/" + encodeURIComponent(body.id);
      } catch (err) {
        error.textContent = err.message || String(err);
        error.hidden = false;
        button.disabled = false;
        button.textContent = label;
      }
    });
  }

  // -- one batch -----------------------------------------------------------------------
  const batch = document.getElementById("batch");
  if (!batch) return;
  const id = batch.dataset.id;
  const lang = batch.dataset.lang;
  const api = "/api/batches/" + encodeURIComponent(id);
  const body = document.getElementById("results-body");
  const statusLabel = document.getElementById("progress-status");
  const labels = JSON.parse(statusLabel.dataset.labels);
  let sortKey = null, sortDir = 1, lastDone = -1, refreshing = null, events = null;

  // table: filter by text and verdict, sort by a column
  const filterInput = document.getElementById("table-filter");
  const verdictSelect = document.getElementById("verdict-filter");
  function applyFilter() {
    const words = filterInput.value.trim().toLowerCase();
    const verdict = verdictSelect.value;
    for (const row of body.rows) {
      const textOk = !words || row.textContent.toLowerCase().includes(words);
      const verdictOk = !verdict || row.dataset.verdict === verdict;
      row.hidden = !(textOk && verdictOk);
    }
  }
  function applySort() {
    if (sortKey === null) return;
    const th = document.querySelector('#results th[data-key="' + sortKey + '"]');
    const numeric = th.dataset.type === "number";
    const rows = Array.from(body.rows);
    rows.sort((a, b) => {
      const x = a.cells[sortKey].dataset.sort, y = b.cells[sortKey].dataset.sort;
      const c = numeric ? (parseFloat(x) - parseFloat(y)) : x.localeCompare(y, lang);
      return c * sortDir;
    });
    rows.forEach((r) => body.appendChild(r));
    document.querySelectorAll("#results th[data-key]").forEach((h) => h.removeAttribute("aria-sort"));
    th.setAttribute("aria-sort", sortDir > 0 ? "ascending" : "descending");
  }
  document.querySelectorAll("#results th[data-key]").forEach((th) => {
    th.addEventListener("click", () => {
      const key = Number(th.dataset.key);
      sortDir = sortKey === key ? -sortDir : 1;
      sortKey = key;
      applySort();
    });
  });
  filterInput.addEventListener("input", applyFilter);
  verdictSelect.addEventListener("change", applyFilter);

  async function refreshTable() {
    const response = await fetch("/instructor/batches/" + encodeURIComponent(id) + "/rows?lang=" + lang,
                                 {credentials: "same-origin"});
    if (!response.ok) return;
    body.innerHTML = await response.text();
    applySort();
    applyFilter();
  }
  function refreshCharts(stamp) {
    for (const [name, file] of [["scores-chart", "scores.svg"], ["codes-chart", "codes.svg"]]) {
      document.getElementById(name).src = api + "/" + file + "?lang=" + lang + "&v=" + stamp;
    }
  }
  // While a batch is graded: the table at most every 2 s and the charts every 6 s (each is
  // drawn on the server, which is grading too), both at once when the batch is done.
  const TABLE_MS = 2000, CHARTS_MS = 6000;
  let again = false, timer = null, lastTable = 0, lastCharts = 0;
  function run(final) {
    timer = null;
    const now = Date.now();
    if (final || now - lastCharts >= CHARTS_MS) { lastCharts = now; refreshCharts(lastDone + (final ? "f" : "")); }
    if (refreshing) { again = true; return; }
    lastTable = now;
    refreshing = refreshTable().finally(() => {
      refreshing = null;
      if (again) { again = false; refresh(batch.dataset.status === "done"); }
    });
  }
  function refresh(final) {
    if (final) { if (timer) clearTimeout(timer); run(true); return; }
    if (!timer) timer = setTimeout(() => run(false), Math.max(0, TABLE_MS - (Date.now() - lastTable)));
  }
  function show(progress) {
    document.getElementById("count-done").textContent = progress.done;
    document.getElementById("count-total").textContent = progress.total;
    document.getElementById("count-passed").textContent = progress.passed;
    document.getElementById("count-failed").textContent = progress.failed;
    const bar = document.getElementById("progress-bar");
    bar.max = progress.total;
    bar.value = progress.done;
    statusLabel.textContent = labels[progress.status] || progress.status;
    statusLabel.className = "status-" + progress.status;
    batch.dataset.status = progress.status;
  }
  function follow() {
    if (events) events.close();
    events = new EventSource(api + "/events");
    events.addEventListener("progress", (e) => {
      const progress = JSON.parse(e.data);
      show(progress);
      if (progress.done !== lastDone) {
        lastDone = progress.done;
        refresh(progress.status === "done");
      }
    });
    events.addEventListener("done", () => { events.close(); events = null; });
  }
  if (batch.dataset.status !== "done") {
    lastDone = Number(document.getElementById("count-done").textContent);
    follow();
  }

  // regrade
  const error = document.getElementById("batch-error");
  const regrade = document.getElementById("regrade-button");
  regrade.addEventListener("click", async () => {
    error.hidden = true;
    // a finished batch's results are what the instructor may be reading: ask first
    const finished = document.getElementById("count-done").textContent
      === document.getElementById("count-total").textContent;
    if (finished && !window.confirm(regrade.dataset.confirm)) return;
    const response = await fetch(api + "/regrade", {method: "POST", credentials: "same-origin"});
    const answer = await response.json().catch(() => null);
    if (!response.ok) { error.textContent = errorText(answer, response.status, lang); error.hidden = false; return; }
    show(answer);
    lastDone = -1;
    follow();
  });

  // the worksheet's feedback language goes in the query
  const worksheet = document.getElementById("worksheet-form");
  const worksheetLang = worksheet.querySelector('select[name="lang"]');
  function worksheetAction() { worksheet.action = api + "/moodle-worksheet?lang=" + worksheetLang.value; }
  worksheetLang.addEventListener("change", worksheetAction);
  worksheetAction();

  // similar pairs: fetched after the page (comparing takes a while), each pair's
  // side-by-side diff opened under it
  const similar = document.getElementById("similar-section");
  fetch(similar.dataset.src, {credentials: "same-origin"})
    .then((response) => response.ok ? response.text() : Promise.reject(new Error("HTTP " + response.status)))
    .then((html) => { similar.innerHTML = html; })
    .catch((err) => { similar.textContent = String(err); });
  similar.addEventListener("click", async (e) => {
    const button = e.target.closest(".diff-button");
    if (!button) return;
    const row = button.closest("tr").nextElementSibling;
    if (!row.hidden) { row.hidden = true; return; }
    const cell = row.cells[0];
    if (!cell.dataset.loaded) {
      const url = "/instructor/batches/" + encodeURIComponent(id) + "/diff?a=" +
        encodeURIComponent(button.dataset.a) + "&b=" + encodeURIComponent(button.dataset.b);
      const response = await fetch(url, {credentials: "same-origin"});
      cell.innerHTML = await response.text();
      cell.dataset.loaded = "1";
    }
    row.hidden = false;
  });
})();
