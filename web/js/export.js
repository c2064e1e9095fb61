// Exports: results as JSON and CSV, curves as CSV, charts as SVG (the
// library's plotters SVG backend) and PNG (the canvas). Values are SI.

import { CHARTS, chartOptions } from './charts.js';

export function download(name, type, data) {
  const blob = data instanceof Blob ? data : new Blob([data], { type });
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function flatten(value, prefix, out) {
  if (value === null || typeof value !== 'object') {
    out.push([prefix, value]);
  } else if (Array.isArray(value) && value.length === 3 && value.every((x) => typeof x === 'number')) {
    ['x', 'y', 'z'].forEach((a, i) => out.push([`${prefix}.${a}`, value[i]]));
  } else {
    for (const [k, v] of Object.entries(value)) flatten(v, prefix ? `${prefix}.${k}` : k, out);
  }
  return out;
}

export function resultsJson(scenario, prediction) {
  return JSON.stringify({ scenario, prediction }, null, 2);
}

export function resultsCsv(prediction) {
  const rows = flatten(prediction, '', []);
  return ['key,value_si', ...rows.map(([k, v]) => `${k},${v === null ? '' : v}`)].join('\n') + '\n';
}

// Enough points to resolve the oscillation: 40 a turn, 2001 at least.
export function curvePoints(scenario) {
  const turns = (Math.abs(scenario.omega) * scenario.duration) / (2 * Math.PI);
  return Math.min(Math.max(2001, Math.ceil(40 * turns) + 1), 200001);
}

export function curvesCsv(engine, scenario) {
  const c = engine.curves(scenario, curvePoints(scenario));
  const cols = [['t_s', c.t]];
  for (const mode of ['rotating', 'fixed']) {
    for (const [q, name] of [['velocity', 'V'], ['position', 'S']]) {
      ['x', 'y', 'z'].forEach((a, i) => cols.push([`${mode}_${name}${a}`, c[mode][q][i]]));
    }
  }
  const lines = [cols.map(([h]) => h).join(',')];
  for (let i = 0; i < c.t.length; i++) lines.push(cols.map(([, col]) => col[i]).join(','));
  return lines.join('\n') + '\n';
}

export function chartSvg(engine, scenario, chartId, log) {
  const chart = CHARTS.find((c) => c.id === chartId);
  return engine.chartSvg(scenario, chartOptions(chart, log, 1), 1000, 500);
}

export function chartPng(chartId) {
  return new Promise((resolve, reject) => {
    document.getElementById(chartId).toBlob((b) => (b ? resolve(b) : reject(new Error('PNG export failed'))), 'image/png');
  });
}

// SVG and PNG buttons under every chart (ids `<canvas id>-svg`, `-png`).
// `svgOf(id)` gives a drawn chart's SVG text (null if it has none); a chart
// not drawn yet exports nothing.
export function chartExports(svgOf) {
  for (const canvas of document.querySelectorAll('figure > canvas')) {
    const { id } = canvas;
    const cap = document.createElement('figcaption');
    cap.className = 'export-chart';
    for (const [kind, label] of [['svg', 'SVG'], ['png', 'PNG']]) {
      const b = document.createElement('button');
      b.type = 'button';
      b.id = `${id}-${kind}`;
      b.textContent = label;
      b.addEventListener('click', async () => {
        if (!canvas.dataset.drawn) return;
        if (kind === 'png') {
          download(`${id}.png`, 'image/png', await chartPng(id));
          return;
        }
        const text = svgOf(id);
        if (text) download(`${id}.svg`, 'image/svg+xml', text);
      });
      cap.append(b, ' ');
    }
    canvas.after(cap);
  }
}
