// The single file carries the documents its links name (the build
// inlines each as `<script type="text/plain" data-doc="docs/ins.md">`):
// shared alone, with no folder beside it, its links open those copies.
// The served site has none and keeps its links as they are.

// Points every link to an inlined document at a copy of it (a blob: URL,
// plain text, in a new tab).
export function linkInlinedDocs() {
  const scripts = /** @type {NodeListOf<HTMLScriptElement>} */ (document.querySelectorAll('script[type="text/plain"][data-doc]'));
  const docs = new Map([...scripts].map((s) => [s.dataset.doc, s.textContent]));
  if (docs.size === 0) return;
  const urls = new Map();
  for (const a of /** @type {NodeListOf<HTMLAnchorElement>} */ (document.querySelectorAll('a[href]'))) {
    const path = a.getAttribute('href');
    const text = docs.get(path);
    if (text === undefined) continue;
    if (!urls.has(path)) {
      // The build kept `</script` out of the inlined text; this puts it back.
      const blob = new Blob([text.replaceAll('<\\/script', '</script')], { type: 'text/plain;charset=utf-8' });
      urls.set(path, URL.createObjectURL(blob));
    }
    a.href = urls.get(path);
    a.target = '_blank';
    a.rel = 'noopener';
    a.dataset.doc = path;
  }
}
