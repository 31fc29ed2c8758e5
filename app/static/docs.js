// Swagger UI writes each group of operations as an <h3> and the schemas' section as an
// <h4>, right under the page's <h1>; a screen reader's outline (and axe's heading-order)
// then misses a level. Both are the page's second level, so they say so (issue 22).
"use strict";
const SECOND_LEVEL = ".swagger-ui .opblock-tag-section h3, .swagger-ui section.models > h4";
new MutationObserver(() => {
  for (const heading of document.querySelectorAll(SECOND_LEVEL)) {
    if (!heading.hasAttribute("aria-level")) heading.setAttribute("aria-level", "2");
  }
}).observe(document.documentElement, {childList: true, subtree: true});
