// The upload page: drag and drop or the picker, then on to the result page.
"use strict";
(function () {
  const t = window.GRADER.t;
  const lang = window.GRADER.lang;
  const form = document.getElementById("upload-form");
  const input = document.getElementById("file-input");
  const zone = document.getElementById("drop-zone");
  const text = document.getElementById("drop-text");
  const error = document.getElementById("upload-error");
  const button = document.getElementById("submit-button");
  let chosen = null;

  function choose(file) {
    chosen = file;
    text.textContent = file ? file.name + " (" + file.size + " B)" : t.drop;
    zone.classList.toggle("chosen", !!file);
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

  function showError(message) {
    error.textContent = message;
    error.hidden = false;
    button.disabled = false;
    button.textContent = t.submit;
  }

  form.addEventListener("submit", async (e) => {
    e.preventDefault();
    error.hidden = true;
    if (!chosen) { showError(t.no_file); return; }
    const data = new FormData();
    data.append("file", chosen, chosen.name);
    const student = document.getElementById("student-input").value.trim();
    if (student) data.append("student", student);
    button.disabled = true;
    button.textContent = t.uploading;
    try {
      const response = await fetch("/api/submissions", {method: "POST", body: data});
      const body = await response.json();
      if (!response.ok) {
        const err = body.error || {};
        showError((lang === "ja" ? err.message_ja : err.message) || String(response.status));
        return;
      }
      window.location.href = "/s/" + encodeURIComponent(body.id) + "?lang=" + lang;
    } catch (err) {
      showError(String(err));
    }
  });
})();
