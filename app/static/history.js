// The student's recent submissions, kept in this browser only (localStorage).
"use strict";
window.GraderHistory = (function () {
  const KEY = "shgrader-history-v1";
  const MAX = 30;

  function list() {
    try {
      const items = JSON.parse(window.localStorage.getItem(KEY) || "[]");
      return Array.isArray(items) ? items.filter((i) => i && typeof i.id === "string") : [];
    } catch (err) {
      return [];  // storage off or the entry damaged: no history, never a broken page
    }
  }

  function save(items) {
    try { window.localStorage.setItem(KEY, JSON.stringify(items.slice(0, MAX))); } catch (err) { /* full or off */ }
  }

  function add(entry) {
    save([entry].concat(list().filter((i) => i.id !== entry.id)));
  }

  function update(id, fields) {
    const items = list();
    const found = items.find((i) => i.id === id);
    if (found) Object.assign(found, fields); else items.unshift(Object.assign({id: id}, fields));
    save(items);
  }

  function clear() {
    try { window.localStorage.removeItem(KEY); } catch (err) { /* off */ }
  }

  return {list: list, add: add, update: update, clear: clear};
})();
