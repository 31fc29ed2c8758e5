// LTI platform storage for a launch inside the platform's frame (app/lti/platform_storage.py):
// put the login's secret into the platform's storage, or get it back at the launch, by
// postMessage to the frame the platform named, at the platform's origin only; answers
// from any other window or origin are ignored.  No answer in 5 s: the login goes on
// (the cookie may still work) and the launch is posted as failed (the tool refuses it).
(function () {
  "use strict";
  var box = document.getElementById("lti-storage");
  if (!box) return;
  var data = box.dataset;
  var frame = window.parent;
  if (data.target !== "_parent") {
    try { frame = window.parent.frames[data.target] || window.parent; } catch (e) { frame = window.parent; }
  }
  var subject = data.step === "put" ? "lti.put_data" : "lti.get_data";
  var id = "shgrader-" + Math.random().toString(36).slice(2) + Date.now().toString(36);
  var message = {subject: subject, message_id: id, key: data.key};
  if (data.step === "put") message.value = data.value;
  var done = false;

  function finish(value) {
    if (done) return;
    done = true;
    window.removeEventListener("message", listen);
    if (data.step === "put") { window.location.replace(data.next); return; }
    var form = document.getElementById("lti-storage-form");
    var keep = value ? "lti_storage_value" : "lti_storage_failed";
    var drop = value ? "lti_storage_failed" : "lti_storage_value";
    form.elements[drop].remove();
    if (value) form.elements[keep].value = value;
    form.submit();
  }

  function listen(event) {
    if (event.origin !== data.origin || event.source !== frame) return;
    var answer = event.data;
    if (!answer || answer.message_id !== id || answer.subject !== subject + ".response") return;
    if (answer.error) { finish(""); return; }
    if (data.step === "put") { finish("stored"); return; }
    finish(answer.key === data.key && typeof answer.value === "string" ? answer.value : "");
  }

  window.addEventListener("message", listen);
  if (frame === window) { finish(""); return; }  // not framed: nobody to ask
  frame.postMessage(message, data.origin);
  window.setTimeout(function () { finish(""); }, 5000);
})();
