// The calculator's charts: drawn by the library (plotters) onto canvases at
// device-pixel resolution, redrawn on resize, each with its own time zoom
// (zoom.js) and a cursor line at the read-out's time, with a read-out of
// t, V and S — and, with the INS model, its position and heading charts
// and their read-out.
// Drawing stays on the main thread (plotters draws through the canvas's 2D
// context); charts are drawn one a frame, each in a task of its own just
// after the frame's rendering, so no task runs long and none pays for laying
// out what the page changed before it.

/** @typedef {typeof import('../../pkg/rotmod.js')} Engine */
import { formatQuantity } from '../units.js';
import { boxOf, fit, afterFrame, drawn } from '../dom.js';
import { TimeZoom } from '../zoom.js';

export const CHARTS = [
  { id: 'chart-velocity', quantity: 'velocity', zoom: false },
  { id: 'chart-velocity-zoom', quantity: 'velocity', zoom: true },
  { id: 'chart-position', quantity: 'position', zoom: false },
  { id: 'chart-position-zoom', quantity: 'position', zoom: true },
];

// The INS model's charts, on the scenario with its `ins`.
export const INS_CHARTS = [
  { id: 'chart-ins-position', shown: 'position', ins: true },
  { id: 'chart-ins-heading', shown: 'heading', ins: true },
];

// A chart's options for the library; `window` null is the chart's own default.
export function chartOptions(chart, log, scale, timeWindow = null) {
  const own = chart.ins ? { shown: chart.shown } : { quantity: chart.quantity, zoom: chart.zoom };
  return { ...own, log, scale, window: timeWindow };
}

const NAMES = {
  'chart-velocity': 'velocity chart',
  'chart-velocity-zoom': 'rotating velocity chart',
  'chart-position': 'position chart',
  'chart-position-zoom': 'rotating position chart',
  'chart-ins-position': 'INS position chart',
  'chart-ins-heading': 'INS heading chart',
};

const fmt = (q, v, scale) => {
  const f = formatQuantity(q, v, scale);
  return `${f.text} ${f.unit}`;
};

export class Charts {
  /** @param {Engine} engine the WASM build (rotmod.d.ts) */
  constructor(engine, readouts, slider, onError) {
    this.engine = engine;
    this.readout = readouts.open;
    this.insReadout = readouts.ins;
    this.slider = slider;
    this.onError = onError;
    this.scenario = null;
    // The INS model's input (scenario with `ins`), once computed; null without.
    this.ins = null;
    // Each input kept in WASM (`Prediction`): a redraw sends its options alone.
    /** @type {InstanceType<Engine['Prediction']> | null} */
    this.prediction = null;
    /** @type {InstanceType<Engine['Prediction']> | null} */
    this.insPrediction = null;
    this.log = false;
    this.zooms = new Map();
    this.pending = 0;
    this.redrawing = new Set();
    this.observer = new ResizeObserver(() => this.draw());
    for (const c of [...CHARTS, ...INS_CHARTS]) {
      const canvas = document.getElementById(c.id);
      this.observer.observe(canvas);
      this.zooms.set(c.id, new TimeZoom(canvas, NAMES[c.id], () => this.redraw(c)));
      canvas.addEventListener('pointermove', (e) => this.pointer(c.id, e));
    }
    slider.addEventListener('input', () => {
      if (this.scenario) this.showAt((Number(slider.value) / 1000) * this.scenario.duration);
    });
  }

  update(scenario, log) {
    // Another mission length: each chart opens on its own window again.
    if (this.scenario && this.scenario.duration !== scenario.duration) for (const z of this.zooms.values()) z.forget();
    this.prediction?.free();
    this.prediction = null;
    try {
      this.prediction = new this.engine.Prediction(scenario);
    } catch (e) {
      this.scenario = null;
      return this.onError(e);
    }
    this.scenario = scenario;
    this.log = log;
    this.draw();
  }

  // The INS charts' input, as the INS prediction was computed on; null hides them.
  updateIns(input, log) {
    this.insPrediction?.free();
    this.insPrediction = null;
    this.ins = null;
    try {
      if (input) this.insPrediction = new this.engine.Prediction(input);
    } catch (e) {
      return this.onError(e);
    }
    this.ins = input;
    this.log = log;
    this.draw();
  }

  // Coalesces redraws; then draws one chart per frame.
  async draw() {
    if (!this.scenario) return;
    const generation = ++this.pending;
    const charts = this.ins ? [...CHARTS, ...INS_CHARTS] : CHARTS;
    for (const chart of charts) {
      await afterFrame();
      if (generation !== this.pending) return;
      this.drawOne(chart);
    }
  }

  // One chart again (its window changed), in a task after a frame.
  async redraw(chart) {
    if (this.redrawing.has(chart.id)) return;
    this.redrawing.add(chart.id);
    await afterFrame();
    this.redrawing.delete(chart.id);
    this.drawOne(chart);
  }

  drawOne(chart) {
    const canvas = document.getElementById(chart.id);
    if (boxOf(canvas).width < 10 || (chart.ins && !this.ins)) return;
    const dpr = fit(canvas);
    const zoom = this.zooms.get(chart.id);
    try {
      const opts = chartOptions(chart, this.log, dpr, zoom.window);
      const input = chart.ins ? this.ins : this.scenario;
      const frame = this.handleOf(chart).draw(canvas, opts);
      zoom.drawnWith(frame, dpr, input.duration);
      zoom.cursor(this.cursorAt ?? null);
      drawn(canvas);
    } catch (e) {
      this.onError(e);
    }
  }

  pointer(id, event) {
    const zoom = this.zooms.get(id);
    if (!this.scenario || zoom.drag) return;
    const t = zoom.timeAt(event.clientX);
    if (t === null) return;
    this.slider.value = String(Math.round((t / this.scenario.duration) * 1000));
    this.showAt(t);
  }

  // The chart `id` as SVG text (1000 × 500), over the window shown; null before.
  svg(id) {
    const chart = [...CHARTS, ...INS_CHARTS].find((c) => c.id === id);
    if (!chart || !this.scenario) return null;
    const opts = chartOptions(chart, this.log, 1, this.zooms.get(id).window);
    const handle = this.handleOf(chart);
    return handle ? handle.svg(opts, 1000, 500) : null;
  }

  // The kept input a chart draws from: the INS model's for its charts.
  handleOf(chart) {
    return chart.ins ? this.insPrediction : this.prediction;
  }

  // The chart `id` as shown, drawn onto `canvas` at `scale` (the PNG export).
  drawOnto(id, canvas, scale) {
    const chart = [...CHARTS, ...INS_CHARTS].find((c) => c.id === id);
    if (!chart || !this.scenario || (chart.ins && !this.ins)) return;
    const opts = chartOptions(chart, this.log, scale, this.zooms.get(id).window);
    this.handleOf(chart).draw(canvas, opts);
  }

  showAt(t) {
    const time = (d) => {
      const f = formatQuantity('time', t, d);
      return `${f.text} ${f.unit}`;
    };
    let at;
    try {
      at = this.prediction.at(Math.min(Math.max(t, 0), this.scenario.duration));
    } catch (e) {
      return this.onError(e);
    }
    const vs = Math.max(Math.abs(at.velocity[0]), Math.abs(at.velocity[2]));
    const ss = Math.max(Math.abs(at.position[0]), Math.abs(at.position[2]));
    this.readout.textContent =
      `t = ${time(this.scenario.duration)}; rotating V = (x ${fmt('velocity', at.velocity[0], vs)}, z ${fmt('velocity', at.velocity[2], vs)}); ` +
      `S = (x ${fmt('position', at.position[0], ss)}, z ${fmt('position', at.position[2], ss)})`;
    this.readout.dataset.t = String(t);
    this.slider.setAttribute('aria-valuetext', `t = ${time(this.scenario.duration)}`);
    this.cursorAt = t;
    for (const z of this.zooms.values()) z.cursor(t);
    if (this.ins) this.showInsAt(t);
  }

  showInsAt(t) {
    let at;
    try {
      at = this.insPrediction.insAt(Math.min(Math.max(t, 0), this.ins.duration));
    } catch (e) {
      return this.onError(e);
    }
    const one = (name, n) => {
      const s = Math.max(Math.abs(n.position[0]), Math.abs(n.position[1]));
      return `${name} δr = (N ${fmt('position', n.position[0], s)}, E ${fmt('position', n.position[1], s)}), heading ${fmt('angle', n.attitude[2])}`;
    };
    const f = formatQuantity('time', t, this.ins.duration);
    this.insReadout.textContent = `INS at t = ${f.text} ${f.unit}: ${one('fixed', at.fixed)}; ${one('rotating', at.rotating)}`;
    this.insReadout.dataset.t = String(t);
  }
}
