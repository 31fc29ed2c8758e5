// The result page.  The server draws the graded part; this script receives it while
// grading (server-sent events: the stage, then the graded part the moment it is
// stored, then word that the pictures are there), jumps to diagnosed lines, switches
// the large comparison, runs the lightbox and the pausable animation, and keeps the
// browser's history of submissions.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("page-data").textContent);
  const t = data.t;
  const lang = data.lang;
  const $ = (name) => document.getElementById(name);
  const root = $("result");
  const id = root.dataset.id;
  const colours = $("highlight-css");  // the source's colours, loaded without blocking the first paint
  if (colours) colours.media = "all";

  function format(template, values) {
    return template.replace(/\{(\w+)\}/g, (m, k) => (k in values ? String(values[k]) : m));
  }

  // -- history --------------------------------------------------------------------
  function remember() {
    const verdict = $("verdict");
    if (!verdict) return;
    const score = $("score");
    const numbers = score ? score.textContent.match(/([\d.]+)\s*\/\s*([\d.]+)/) : null;
    window.GraderHistory.update(id, {
      file: root.dataset.file, time: root.dataset.created, verdict: verdict.dataset.verdict,
      status: verdict.dataset.status,
      score: numbers ? Number(numbers[1]) : null, max_score: numbers ? Number(numbers[2]) : null,
      release_at: $("release-time") ? $("release-time").dateTime : null,
    });
  }

  // -- the submission's time, in the reader's own zone (the server writes UTC) --------
  // (and the hidden sets' release, written in the zone the instructor gave it in)
  const localTimes = () => document.querySelectorAll(".result-head time[datetime], time[data-local]").forEach((when) => {
    const moment = new Date(when.dateTime);
    if (!isNaN(moment)) {
      when.textContent = moment.toLocaleString(lang === "ja" ? "ja-JP" : "en-GB", {year: "numeric",
        month: "short", day: "numeric", hour: "numeric", minute: "2-digit", timeZoneName: "short"});
    }
  });
  localTimes();

  // -- lines ----------------------------------------------------------------------
  function jumpTo(number) {
    const line = $("L" + number);
    if (!line) return;
    line.scrollIntoView({block: "center", behavior: "smooth"});
    document.querySelectorAll("#source .line.flash").forEach((l) => l.classList.remove("flash"));
    line.classList.add("flash");
    line.setAttribute("tabindex", "-1");
    line.focus({preventScroll: true});
    history.replaceState(null, "", "#L" + number);
  }

  // -- pictures ---------------------------------------------------------------------
  function loadPending() {
    document.querySelectorAll("img[data-src]").forEach((img) => {
      if (img.dataset.srcset) { img.srcset = img.dataset.srcset; delete img.dataset.srcset; }
      img.src = img.dataset.src;
      delete img.dataset.src;
    });
    const pending = $("pictures-pending");
    if (pending) pending.hidden = true;
  }

  function chooseFrame(button) {
    const k = button.dataset.frame;
    const values = {set: button.dataset.label, angle: button.dataset.angle};
    document.querySelectorAll(".set-button").forEach((b) => b.setAttribute("aria-pressed", String(b === button)));
    $("compare").dataset.frame = k;
    const far = $("compare-far");  // where the largest error lies, when these pictures miss it
    far.textContent = button.dataset.far || "";
    far.hidden = !button.dataset.far;
    ["student", "reference", "difference"].forEach((kind) => {
      const img = $("compare-" + kind);
      const base = "/api/submissions/" + encodeURIComponent(id) + "/images/" + kind + "-" + k;
      const alt = format(t[img.dataset.altKey], values);
      if (img.dataset.src !== undefined) img.dataset.src = base + ".webp?size=320"; else img.src = base + ".webp?size=320";
      img.alt = alt;
      const holder = img.closest("button");
      holder.dataset.full = base + ".png";
      holder.dataset.caption = alt;
      holder.dataset.frame = k;
      holder.setAttribute("aria-label", t.enlarge + ": " + alt);
    });
  }

  // -- lightbox -------------------------------------------------------------------
  const box = $("lightbox");
  let items = [];
  let current = 0;
  let opener = null;
  function showItem(k) {
    current = (k + items.length) % items.length;
    const item = items[current];
    $("lightbox-image").src = item.dataset.full;
    $("lightbox-image").alt = item.dataset.caption;
    $("lightbox-caption").textContent = item.dataset.caption + " (" + (current + 1) + " / " + items.length + ")";
  }
  function openBox(button) {
    items = Array.from(document.querySelectorAll("#result-body button.thumb"))
      .filter((b) => b.offsetParent !== null || b === button);
    opener = button;
    box.showModal();
    showItem(Math.max(0, items.indexOf(button)));
    $("lightbox-close").focus();
  }
  $("lightbox-close").addEventListener("click", () => box.close());
  $("lightbox-prev").addEventListener("click", () => showItem(current - 1));
  $("lightbox-next").addEventListener("click", () => showItem(current + 1));
  box.addEventListener("click", (e) => { if (e.target === box) box.close(); });
  box.addEventListener("keydown", (e) => {
    if (e.key === "ArrowLeft") { e.preventDefault(); showItem(current - 1); }
    if (e.key === "ArrowRight") { e.preventDefault(); showItem(current + 1); }
  });
  box.addEventListener("close", () => { if (opener) opener.focus(); });

  // -- animation: yours beside the reference, with pause --------------------------
  function player() {
    const holder = $("preview-player");
    if (!holder || holder.dataset.ready) return;
    holder.dataset.ready = "1";
    const toggle = $("preview-toggle");
    const canvas = $("preview-canvas");
    const status = $("preview-status");
    let frames = null;
    let playing = false;
    let k = 0;
    let timer = null;
    function label() {
      toggle.textContent = (playing ? "❚❚ " + t.pause : "▶ " + t.play);
      toggle.setAttribute("aria-pressed", String(playing));
    }
    // the set each frame shows (one set a second, in the animation's order): the caption
    // names it while it plays and where it stopped when paused
    const sets = JSON.parse(holder.dataset.sets || "[]");
    const angles = JSON.parse(holder.dataset.angles || "[]");
    const caption = $("preview-caption");
    function name(k) {
      if (!caption || !sets.length) return;
      const n = k % sets.length;
      caption.textContent = format(t.preview_showing, {n: n + 1, total: sets.length, set: sets[n], angle: angles[n]});
    }
    function step() {
      if (!playing || !frames) return;
      const frame = frames[k];
      canvas.getContext("2d").drawImage(frame.image, 0, 0);
      name(k);
      k = (k + 1) % frames.length;
      timer = setTimeout(step, frame.duration);
    }
    async function load() {
      status.textContent = t.preview_loading;
      const response = await fetch(holder.dataset.src);
      if (!response.ok) throw new Error(String(response.status));
      const type = response.headers.get("content-type") || "image/webp";
      const bytes = await response.arrayBuffer();
      if (!("ImageDecoder" in window)) {
        const img = document.createElement("img");  // no frame access: an animated image without pause
        img.src = URL.createObjectURL(new Blob([bytes], {type: type}));
        img.alt = t.preview;
        canvas.replaceWith(img);
        const poster = $("preview-poster");
        if (poster) poster.hidden = true;
        toggle.hidden = true;
        return null;
      }
      const decoder = new ImageDecoder({data: bytes, type: type});
      await decoder.tracks.ready;
      const count = decoder.tracks.selectedTrack.frameCount;
      const out = [];
      for (let i = 0; i < count; i++) {
        const result = await decoder.decode({frameIndex: i});
        const bitmap = await createImageBitmap(result.image);
        out.push({image: bitmap, duration: Math.max(20, (result.image.duration || 100000) / 1000)});
        result.image.close();
      }
      canvas.hidden = false;
      const poster = $("preview-poster");
      if (poster) poster.hidden = true;  // the canvas takes its place, on the same frame
      canvas.width = out[0].image.width;
      canvas.height = out[0].image.height;
      holder.classList.toggle("side-by-side", canvas.width >= 2 * canvas.height);
      status.textContent = "";
      return out;
    }
    toggle.addEventListener("click", async () => {
      if (!frames) {
        toggle.disabled = true;
        try { frames = await load(); } catch (err) { status.textContent = t.preview_none; }
        toggle.disabled = false;
        if (!frames) return;
      }
      playing = !playing;
      clearTimeout(timer);
      label();
      step();
    });
  }

  // -- a long formula comparison, folded on a phone to the terms that differ ---------
  function foldFormulas() {
    document.querySelectorAll("table.formula-compare[data-fold]").forEach((table) => {
      if (table.dataset.folding) return;
      table.dataset.folding = "1";
      table.classList.add("folded");
      const note = document.createElement("span");  // said in words, shown while folded on a phone
      note.className = "fold-note";
      note.textContent = " (" + t.formula_folded + ")";
      table.caption.appendChild(note);
    });
  }
  function toggleFormula(button) {
    const table = button.previousElementSibling;
    const folded = table.classList.toggle("folded");
    button.textContent = folded ? button.dataset.all : button.dataset.fold;
    button.setAttribute("aria-expanded", String(!folded));
  }

  // -- wiring ---------------------------------------------------------------------
  function init() {
    localTimes();  // the graded part may have come by its event, with the release time in it
    const body = $("result-body");
    if (body.dataset.wired) return;
    body.dataset.wired = "1";
    body.addEventListener("click", (e) => {
      const link = e.target.closest("a.line-link");
      if (link) { e.preventDefault(); jumpTo(link.dataset.line); return; }
      const thumb = e.target.closest("button.thumb");
      if (thumb) { openBox(thumb); return; }
      const set = e.target.closest("button.set-button");
      if (set) { chooseFrame(set); return; }
      const fold = e.target.closest("button.formula-all");
      if (fold) toggleFormula(fold);
    });
    foldFormulas();
    player();
    remember();
    const hash = window.location.hash.match(/^#L(\d+)$/);
    if (hash) jumpTo(hash[1]);
  }

  function showGraded(event) {
    const message = JSON.parse(event.data);
    const body = $("result-body");
    if (!$("verdict")) {
      body.innerHTML = message.html;  // the server's own rendering of the graded part
      root.dataset.state = "done";
      $("stage").hidden = true;
      $("verdict-announcement").textContent = message.headline;
    }
    init();
    if (message.images_ready) loadPending();
  }

  if (root.dataset.state === "done") init();
  let refusals = 0;
  function follow() {
    const source = new EventSource("/s/" + encodeURIComponent(id) + "/events?lang=" + lang);
    // Refused (429: too many streams from this address) or cut: the browser gives up on an
    // answer that is not a stream, so try again a few times, then say to reload.
    source.addEventListener("error", () => {
      if (source.readyState !== EventSource.CLOSED) return;  // it reconnects by itself
      if (refusals++ < 5) setTimeout(follow, 5000);
      else $("stage-text").textContent = t.stage_lost;
    });
    source.addEventListener("state", (e) => {
      const message = JSON.parse(e.data);
      $("stage").dataset.state = message.state;
      $("stage-text").textContent = message.text;
    });
    source.addEventListener("done", showGraded);
    source.addEventListener("images", (e) => { source.close(); if (JSON.parse(e.data).ready) loadPending(); });
    source.addEventListener("lost", (e) => {
      source.close();
      $("stage-text").textContent = JSON.parse(e.data).text;
    });
  }
  if (root.dataset.state !== "done" || document.querySelector("img[data-src]")) follow();
})();
