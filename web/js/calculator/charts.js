// The calculator's charts: drawn by the library (plotters) onto canvases at
// device-pixel resolution, redrawn on resize, with a cursor read-out of t,
// V and S.
// Drawing stays on the main thread (plotters draws through the canvas's 2D
// context); charts are drawn one a frame, each in a task of its own just
// after the frame's rendering, so no task runs long and none pays for laying
// out what the page changed before it.

import { formatQuantity } from '../units.js';
import { boxOf, fit, afterFrame, drawn } from '../dom.js';

export const CHARTS = [
  { id: 'chart-velocity', quantity: 'velocity', zoom: false },
  { id: 'chart-velocity-zoom', quantity: 'velocity', zoom: true },
  { id: 'chart-position', quantity: 'position', zoom: false },
  { id: 'chart-position-zoom', quantity: 'position', zoom: true },
];

export function chartOptions(chart, log, scale) {
  return { quantity: chart.quantity, zoom: chart.zoom, log, scale };
}

export class Charts {
  constructor(engine, readout, slider, onError) {
    this.engine = engine;
    this.readout = readout;
    this.slider = slider;
    this.onError = onError;
    this.scenario = null;
    this.log = false;
    this.frames = new Map();
    this.pending = 0;
    this.observer = new ResizeObserver(() => this.draw());
    for (const c of CHARTS) {
      const canvas = document.getElementById(c.id);
      this.observer.observe(canvas);
      canvas.addEventListener('pointermove', (e) => this.pointer(c.id, e));
    }
    slider.addEventListener('input', () => {
      if (this.scenario) this.showAt((Number(slider.value) / 1000) * this.scenario.duration);
    });
  }

  update(scenario, log) {
    this.scenario = scenario;
    this.log = log;
    this.draw();
  }

  // Coalesces redraws; then draws one chart per frame.
  async draw() {
    if (!this.scenario) return;
    const generation = ++this.pending;
    for (const chart of CHARTS) {
      await afterFrame();
      if (generation !== this.pending) return;
      this.drawOne(chart);
    }
  }

  drawOne(chart) {
    const canvas = document.getElementById(chart.id);
    if (boxOf(canvas).width < 10) return;
    const dpr = fit(canvas);
    try {
      const frame = this.engine.drawChart(canvas, this.scenario, chartOptions(chart, this.log, dpr));
      this.frames.set(chart.id, { ...frame, dpr });
      drawn(canvas);
    } catch (e) {
      this.onError(e);
    }
  }

  pointer(id, event) {
    const f = this.frames.get(id);
    if (!f || !this.scenario) return;
    const canvas = document.getElementById(id);
    const r = canvas.getBoundingClientRect();
    const x = (event.clientX - r.left) * f.dpr;
    const frac = (x - f.left) / f.width;
    if (frac < 0 || frac > 1) return;
    this.slider.value = String(Math.round(frac * 1000));
    this.showAt(frac * f.duration);
  }

  // The chart `id` as SVG text (1000 × 500), as last drawn; null before.
  svg(id) {
    const chart = CHARTS.find((c) => c.id === id);
    if (!chart || !this.scenario) return null;
    return this.engine.chartSvg(this.scenario, chartOptions(chart, this.log, 1), 1000, 500);
  }

  showAt(t) {
    let at;
    try {
      at = this.engine.at(this.scenario, Math.min(Math.max(t, 0), this.scenario.duration));
    } catch (e) {
      return this.onError(e);
    }
    const fmt = (q, v, scale) => {
      const f = formatQuantity(q, v, scale);
      return `${f.text} ${f.unit}`;
    };
    const time = formatQuantity('time', t, this.scenario.duration);
    const vs = Math.max(Math.abs(at.velocity[0]), Math.abs(at.velocity[2]));
    const ss = Math.max(Math.abs(at.position[0]), Math.abs(at.position[2]));
    this.readout.textContent =
      `t = ${time.text} ${time.unit}; rotating V = (x ${fmt('velocity', at.velocity[0], vs)}, z ${fmt('velocity', at.velocity[2], vs)}); ` +
      `S = (x ${fmt('position', at.position[0], ss)}, z ${fmt('position', at.position[2], ss)})`;
    this.readout.dataset.t = String(t);
  }
}
