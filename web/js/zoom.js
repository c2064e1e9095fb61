// Time zoom and pan on a chart over time, and its cursor line. The chart
// itself is drawn by the library over the window asked for (`window` in
// the chart's options, null for the chart's own default); the library's
// frame says which window it drew ({start, end} in s, and the plot area
// in device pixels), so everything here maps pixels to times through the
// last frame.
//
// Ways in: drag across the chart to zoom to that stretch; Ctrl + wheel (a
// touchpad's pinch) zooms about the pointer; with the chart focused, + and
// − zoom, ← and → pan, 0 shows the whole mission; the toolbar under the
// chart does the same with buttons, and says which stretch is shown.

import { el } from './dom.js';
import { formatQuantity } from './units.js';

// The shortest window asked for, as a fraction of the mission: well above
// the library's own floor (1e-9 of it), where tick labels still read.
const SHORTEST = 1e-6;
const STEP = 2;

const timeText = (t, scale) => {
  const f = formatQuantity('time', t, scale);
  return `${f.text} ${f.unit}`;
};

export class TimeZoom {
  // `canvas`: the chart; `name`: what it shows, for the buttons' names;
  // `changed()`: redraw with `this.window`.
  constructor(canvas, name, changed) {
    this.canvas = canvas;
    this.changed = changed;
    this.window = null;
    this.frame = null;
    this.dpr = 1;
    const figure = canvas.parentElement;
    figure.classList.add('zoomable');
    this.cursorLine = el('div', { class: 'cursor-line', hidden: '' });
    this.selection = el('div', { class: 'zoom-selection', hidden: '' });
    this.shown = el('span', { class: 'zoom-shown', 'aria-live': 'polite' });
    const button = (text, label, act) => {
      const b = el('button', { type: 'button', 'aria-label': `${label} (${name})` }, text);
      b.addEventListener('click', act);
      return b;
    };
    this.bar = el(
      'div',
      { class: 'zoom-bar' },
      button('−', 'Zoom out in time', () => this.zoom(STEP)),
      button('+', 'Zoom in in time', () => this.zoom(1 / STEP)),
      button('◀', 'Earlier', () => this.pan(-0.25)),
      button('▶', 'Later', () => this.pan(0.25)),
      button('Whole mission', 'Show the whole mission', () => this.reset()),
      this.shown,
    );
    figure.append(this.cursorLine, this.selection, this.bar);
    canvas.tabIndex = 0;
    canvas.addEventListener('keydown', (e) => this.key(e));
    canvas.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    canvas.addEventListener('pointerdown', (e) => this.down(e));
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', () => this.endDrag());
  }

  // The chart was drawn: `frame` as the library returned it, at `dpr`.
  drawnWith(frame, dpr, duration) {
    this.frame = frame;
    this.dpr = dpr;
    this.duration = duration;
    const whole = frame.start <= 0 && frame.end >= duration;
    this.shown.textContent = whole
      ? 'whole mission'
      : `t = ${timeText(frame.start, frame.end - frame.start)} to ${timeText(frame.end, frame.end - frame.start)}`;
    this.bar.dataset.start = String(frame.start);
    this.bar.dataset.end = String(frame.end);
  }

  // The mission changed: back to the chart's own window.
  forget() {
    this.window = null;
  }

  // The time under a pointer's clientX, or null off the plot area.
  timeAt(clientX) {
    const f = this.frame;
    if (!f) return null;
    const r = this.canvas.getBoundingClientRect();
    const frac = ((clientX - r.left) * this.dpr - f.left) / f.width;
    if (frac < 0 || frac > 1) return null;
    return f.start + frac * (f.end - f.start);
  }

  // Shows the cursor line at time t (s), or hides it when t is off the window.
  cursor(t) {
    const f = this.frame;
    if (!f || t === null || t < f.start || t > f.end) {
      this.cursorLine.hidden = true;
      return;
    }
    const x = (f.left + ((t - f.start) / (f.end - f.start)) * f.width) / this.dpr;
    const c = this.canvas;
    Object.assign(this.cursorLine.style, {
      left: `${c.offsetLeft + c.clientLeft + x}px`,
      top: `${c.offsetTop + c.clientTop + f.top / this.dpr}px`,
      height: `${f.height / this.dpr}px`,
    });
    this.cursorLine.hidden = false;
  }

  current() {
    const f = this.frame;
    return f ? { start: f.start, end: f.end } : { start: 0, end: this.duration };
  }

  // Asks for [start, end], kept inside the mission and above the shortest span.
  set(start, end) {
    const T = this.duration;
    if (!(T > 0)) return;
    let span = Math.min(Math.max(end - start, SHORTEST * T), T);
    start = Math.min(Math.max(start, 0), T - span);
    if (start + span > T) span = T - start;
    this.window = start <= 0 && span >= T ? { start: 0, end: T } : { start, end: start + span };
    this.changed();
  }

  zoom(factor, about) {
    const w = this.current();
    const at = about ?? (w.start + w.end) / 2;
    this.set(at - (at - w.start) * factor, at + (w.end - at) * factor);
  }

  pan(fraction) {
    const w = this.current();
    const d = (w.end - w.start) * fraction;
    this.set(w.start + d, w.end + d);
  }

  reset() {
    if (this.duration > 0) this.set(0, this.duration);
  }

  key(e) {
    const acts = {
      '+': () => this.zoom(1 / STEP),
      '=': () => this.zoom(1 / STEP),
      '-': () => this.zoom(STEP),
      ArrowLeft: () => this.pan(-0.25),
      ArrowRight: () => this.pan(0.25),
      0: () => this.reset(),
      Home: () => this.reset(),
    };
    const act = acts[e.key];
    if (act) {
      e.preventDefault();
      act();
    }
  }

  // Ctrl + wheel (and a touchpad's pinch, which the browser sends so)
  // zooms; a plain wheel scrolls the page as ever.
  wheel(e) {
    if (!e.ctrlKey && !e.metaKey) return;
    const t = this.timeAt(e.clientX);
    if (t === null) return;
    e.preventDefault();
    this.zoom(Math.exp(Math.max(-1, Math.min(1, e.deltaY / 200))), t);
  }

  down(e) {
    const t = this.timeAt(e.clientX);
    if (t === null || e.button !== 0) return;
    this.drag = { from: e.clientX, t };
    this.canvas.setPointerCapture(e.pointerId);
  }

  move(e) {
    if (!this.drag) return;
    const c = this.canvas;
    const r = c.getBoundingClientRect();
    const [a, b] = [this.drag.from, e.clientX].sort((x, y) => x - y);
    Object.assign(this.selection.style, {
      left: `${c.offsetLeft + c.clientLeft + a - r.left}px`,
      width: `${b - a}px`,
      top: `${c.offsetTop + c.clientTop + this.frame.top / this.dpr}px`,
      height: `${this.frame.height / this.dpr}px`,
    });
    this.selection.hidden = b - a < 4;
  }

  up(e) {
    if (!this.drag) return;
    const { from, t } = this.drag;
    this.endDrag();
    if (Math.abs(e.clientX - from) < 4) return;
    const f = this.frame;
    const r = this.canvas.getBoundingClientRect();
    const edge = ((Math.min(Math.max(e.clientX - r.left, 0), r.width) * this.dpr - f.left) / f.width);
    const u = f.start + Math.min(Math.max(edge, 0), 1) * (f.end - f.start);
    this.set(Math.min(t, u), Math.max(t, u));
  }

  endDrag() {
    this.drag = null;
    this.selection.hidden = true;
  }
}
