// DOM helpers every panel shares: lookup by id, element construction, the
// page's notice, an error's text, and the canvases' sizing and timing. Only
// DOM APIs and textContent: nothing the user or a link supplies is ever
// parsed as markup.

import { UNITS, convertText } from './units.js';

// An element of the page by its id. Its type is the caller's: the page's
// ids name inputs, selects, canvases and tables, each used as what it is.
/** @param {string} id @returns {any} */
export function $(id) {
  return document.getElementById(id);
}

// An element with attributes and children (nodes or text).
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  e.append(...children);
  return e;
}

// A labelled number field, with its unit selector when it has a unit kind.
// Choosing another unit converts the typed value, so the physical value
// stays (as the calculator's selectors do); the listener runs before any
// the panel adds on its container.
// `help` is the field's one line of help, shown under it and read with it.
export function numberField(id, label, value, unitKind, unit, help) {
  const cell = el('div', { class: 'cell' });
  cell.append(el('label', { for: id }, label));
  const row = el('div', { class: 'with-unit' });
  const input = el('input', { id, type: 'text', inputmode: 'decimal', value, autocomplete: 'off' });
  if (help) input.setAttribute('aria-describedby', `${id}-help`);
  row.append(input);
  if (unitKind) {
    const sel = el('select', { id: `${id}-unit`, 'aria-label': `${label}: unit` });
    for (const u of UNITS[unitKind]) sel.append(el('option', { value: u.id }, u.label));
    sel.value = unit;
    sel.dataset.unit = unit;
    sel.addEventListener('change', () => {
      input.value = convertText(id, input.value, unitKind, sel.dataset.unit, sel.value);
      sel.dataset.unit = sel.value;
    });
    row.append(sel);
  }
  cell.append(row);
  if (help) cell.append(el('p', { class: 'help', id: `${id}-help` }, help));
  return cell;
}

// Sets a number field's unit without converting its value (a value and
// its unit arriving together, from a permalink).
export function setFieldUnit(id, unit) {
  const sel = $(`${id}-unit`);
  sel.value = unit;
  sel.dataset.unit = unit;
}

// Empties a table but keeps its caption (what the table is, for a screen
// reader and the eye).
export function clearTable(table) {
  for (const child of [...table.children]) if (child.tagName !== 'CAPTION') child.remove();
}

// The page-wide notice; '' hides it.
export function notice(text, kind = 'info') {
  const n = $('notice');
  n.textContent = text;
  n.className = `notice ${kind}`;
  n.hidden = text === '';
}

export function errorText(e) {
  return e instanceof Error ? e.message : String(e);
}

// Canvas border boxes as a ResizeObserver last reported them. Reading one
// does not force a layout: getBoundingClientRect inside a drawing task,
// after the results' tables changed, made that task lay out the whole page
// before the chart's own drawing.
const boxes = new WeakMap();
const watcher = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver((entries) => {
  for (const e of entries) {
    const b = e.borderBoxSize && e.borderBoxSize[0];
    boxes.set(e.target, b ? { width: b.inlineSize, height: b.blockSize } : e.target.getBoundingClientRect());
  }
});

// A canvas's CSS size: the observer's once it has reported one; measured
// (forcing a layout) before that, and while it reports the canvas hidden,
// as a panel shown in this very task has not been observed yet.
export function boxOf(canvas) {
  const box = boxes.get(canvas);
  if (box && box.width > 0) return box;
  watcher.observe(canvas);
  return canvas.getBoundingClientRect();
}

// Sizes a canvas's backing store to its CSS box × the device pixel ratio
// (left alone when it already is); returns the ratio, the charts' scale.
export function fit(canvas) {
  const dpr = Math.min(Math.max(window.devicePixelRatio || 1, 1), 4);
  const r = boxOf(canvas);
  const w = Math.round(r.width * dpr);
  const h = Math.round(r.height * dpr);
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
  return dpr;
}

// Resolves in a task after the next frame has been rendered: the page's
// style and layout are then up to date, and drawing forces neither.
export function afterFrame() {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}

// Counts a finished drawing on the canvas (the tests wait on it).
export function drawn(canvas) {
  canvas.dataset.drawn = String(Number(canvas.dataset.drawn || 0) + 1);
}

// Bumps a counter on <body> (data-computed, data-sized, …) the tests wait on.
export function count(name) {
  document.body.dataset[name] = String(Number(document.body.dataset[name] || 0) + 1);
}

// Tables wider than their box say so: the box gets data-overflow (a fade
// at its edge), a line "Scroll sideways …" above it, and becomes a named,
// focusable region so the keyboard can scroll it too.
export function scrollHints() {
  if (typeof ResizeObserver === 'undefined') return;
  const check = (box) => {
    const over = box.scrollWidth > box.clientWidth + 1;
    box.dataset.overflow = String(over);
    // The caption as wide as the box, not the table: a wide table's
    // caption stays whole in view (style.css keeps it at the left).
    box.style.setProperty('--box-width', `${box.clientWidth}px`);
    box.previousElementSibling.hidden = !over;
    if (over) {
      box.tabIndex = 0;
      box.setAttribute('role', 'region');
      const caption = box.querySelector('caption');
      box.setAttribute('aria-label', `${caption ? caption.textContent : 'Table'} (scrolls sideways)`);
    } else {
      box.removeAttribute('tabindex');
      box.removeAttribute('role');
      box.removeAttribute('aria-label');
    }
  };
  const seen = new ResizeObserver((entries) => {
    for (const e of entries) check(e.target.classList.contains('scroll') ? e.target : e.target.parentElement);
  });
  for (const box of document.querySelectorAll('.scroll')) {
    box.before(el('p', { class: 'scroll-hint', hidden: '' }, 'Scroll sideways for more columns →'));
    seen.observe(box);
    if (box.firstElementChild) seen.observe(box.firstElementChild);
  }
}
