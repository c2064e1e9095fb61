// The simulation panel: settings in datasheet units, runs in Web Workers
// (one per core, up to two), a progress bar and Cancel, then the library's
// statistics drawn by the library. The main thread only converts, posts
// messages and draws.

import { UNITS, GM_PEAK, parseNumber, toSI, formatNumber, formatQuantity, numberError, unitError } from './units.js';

export const SCHEMES = {
  continuous: { label: 'Continuous at the calculator’s ω', make: (omega) => ({ kind: 'continuous', rate: omega }) },
  reversing: { label: 'Reversing: 1 turn each way', make: (omega) => ({ kind: 'reversing', rate: Math.abs(omega) || 0.63, turns: 1 }) },
  two: { label: 'Two-position 0°/180° (back and forth)', make: () => ({ kind: 'indexed', angles: [0, Math.PI], dwell: 30, transition: 4 }) },
  two_balanced: { label: 'Two-position 0°/180°/360°/180°', make: () => ({ kind: 'indexed', angles: [0, Math.PI, 2 * Math.PI, Math.PI], dwell: 30, transition: 4 }) },
  four: { label: 'Four-position 0°/180°/90°/270°', make: () => ({ kind: 'indexed', angles: [0, Math.PI, Math.PI / 2, 1.5 * Math.PI], dwell: 30, transition: 4 }) },
  fixed: { label: 'Fixed', make: () => ({ kind: 'fixed' }) },
};

const NOISE_FIELDS = [
  { id: 'sim-vrw', kind: 'density', unit: 'm/s/rth', label: 'Velocity random walk' },
  { id: 'sim-bi', kind: 'acceleration', unit: 'ug', label: 'Bias instability (Allan floor)' },
  { id: 'sim-bi-tau', kind: 'time', unit: 's', label: 'averaging time of the floor' },
  { id: 'sim-brw', kind: 'walk', unit: 'ug/rts', label: 'Bias random walk' },
];

function $(id) {
  return document.getElementById(id);
}

export function el(tag, attrs = {}, text = '') {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

export function numberField(id, label, value, unitKind, unit) {
  const cell = el('div', { class: 'cell' });
  cell.append(el('label', { for: id }, label));
  const row = el('div', { class: 'with-unit' });
  row.append(el('input', { id, type: 'text', inputmode: 'decimal', value, autocomplete: 'off' }));
  if (unitKind) {
    const sel = el('select', { id: `${id}-unit`, 'aria-label': `${label}: unit` });
    for (const u of UNITS[unitKind]) sel.append(el('option', { value: u.id }, u.label));
    sel.value = unit;
    row.append(sel);
  }
  cell.append(row);
  return cell;
}

function read(id, kind) {
  const raw = $(id).value;
  const n = parseNumber(raw);
  if (!Number.isFinite(n)) return raw;
  return kind ? toSI(kind, $(`${id}-unit`).value, n) : n;
}

// The `simulation` object (SI) from the panel; datasheet floors become a
// Gauss–Markov σ and correlation time (see GM_PEAK).
export function simulationOf() {
  const vrw = read('sim-vrw', 'density');
  const floor = read('sim-bi', 'acceleration');
  const tauB = read('sim-bi-tau', 'time');
  const brw = read('sim-brw', 'walk');
  const gm = typeof floor === 'number' && floor > 0;
  let rotation;
  try {
    rotation = JSON.parse($('sim-scheme').value);
  } catch {
    rotation = $('sim-scheme').value;
  }
  return {
    sample_rate: read('sim-rate'),
    rotation,
    noise: {
      vrw: [vrw, vrw, vrw],
      bias_instability: gm ? [floor / GM_PEAK.ratio, floor / GM_PEAK.ratio, floor / GM_PEAK.ratio] : [0, 0, 0],
      correlation_time: gm && typeof tauB === 'number' ? [tauB / GM_PEAK.tau, tauB / GM_PEAK.tau, tauB / GM_PEAK.tau] : [1, 1, 1],
      bias_random_walk: [brw, brw, brw],
    },
    tilt: [read('sim-tilt-x', 'angle'), read('sim-tilt-z', 'angle')],
    seed: read('sim-seed'),
    runs: read('sim-runs'),
    points: read('sim-points'),
  };
}

export function buildPanel(root) {
  const grid = el('div', { class: 'sim-grid' });
  const schemeCell = el('div', { class: 'cell wide' });
  schemeCell.append(el('label', { for: 'sim-scheme-preset' }, 'Rotation scheme'));
  const preset = el('select', { id: 'sim-scheme-preset' });
  for (const [k, v] of Object.entries(SCHEMES)) preset.append(el('option', { value: k }, v.label));
  schemeCell.append(preset);
  schemeCell.append(el('label', { for: 'sim-scheme' }, 'Scheme as data (rad, s, rad/s; edit freely)'));
  schemeCell.append(el('textarea', { id: 'sim-scheme', rows: '2', spellcheck: 'false' }));
  grid.append(schemeCell);
  grid.append(numberField('sim-rate', 'Sample rate (Hz)', '100'));
  grid.append(numberField('sim-runs', 'Runs (1 = one sample path)', '200'));
  grid.append(numberField('sim-seed', 'Seed', '1'));
  grid.append(numberField('sim-points', 'Points per curve', '400'));
  for (const f of NOISE_FIELDS) grid.append(numberField(f.id, f.label, f.id === 'sim-bi-tau' ? '100' : '0', f.kind, f.unit));
  grid.append(numberField('sim-tilt-x', 'Axis tilt εx', '0', 'angle', 'arcsec'));
  grid.append(numberField('sim-tilt-z', 'Axis tilt εz', '0', 'angle', 'arcsec'));
  root.append(grid);
}

// --- the panel in the permalink ---------------------------------------------

// Each field as the link keeps it: the typed text, and its unit where it has one.
const SIM_LINK = [
  { id: 'sim-scheme-preset', key: 'sim_preset', choice: Object.keys(SCHEMES) },
  { id: 'sim-scheme', key: 'sim_scheme', json: true },
  { id: 'sim-rate', key: 'sim_rate' },
  { id: 'sim-runs', key: 'sim_runs' },
  { id: 'sim-seed', key: 'sim_seed' },
  { id: 'sim-points', key: 'sim_points' },
  ...NOISE_FIELDS.map((f) => ({ id: f.id, key: f.id.replace(/-/g, '_'), kind: f.kind })),
  { id: 'sim-tilt-x', key: 'sim_tilt_x', kind: 'angle' },
  { id: 'sim-tilt-z', key: 'sim_tilt_z', kind: 'angle' },
];

// The charts' two switches, '1' when on; optional (older links lack them).
const SIM_SWITCHES = [
  { id: 'sim-refs', key: 'sim_refs' },
  { id: 'sim-log', key: 'sim_log' },
];

export const SIM_KEYS = [...SIM_LINK.flatMap((f) => (f.kind ? [f.key, `${f.key}_u`] : [f.key])), ...SIM_SWITCHES.map((f) => f.key)];

// The longest scheme text a link may carry.
const MAX_SCHEME_TEXT = 4000;

// The panel's settings as link entries {key: text}.
export function simSettings() {
  const out = {};
  for (const f of SIM_LINK) {
    out[f.key] = $(f.id).value;
    if (f.kind) out[`${f.key}_u`] = $(`${f.id}-unit`).value;
  }
  for (const f of SIM_SWITCHES) out[f.key] = $(f.id).checked ? '1' : '0';
  return out;
}

export function simToLink(settings, params) {
  for (const [k, v] of Object.entries(settings)) params.set(k, v);
}

// Reads the panel's entries strictly: numbers, listed units and schemes, a
// scheme that is JSON. {sim: null} when the link has none of them (older links).
export function simFromLink(params) {
  if (!SIM_KEYS.some((k) => params.has(k))) return { sim: null };
  const sim = {};
  for (const f of SIM_LINK) {
    const raw = params.get(f.key);
    if (raw === null) return { error: `missing ${f.key}` };
    if (f.choice) {
      if (!f.choice.includes(raw)) return { error: `unknown ${f.key}` };
    } else if (f.json) {
      let parsed = null;
      try {
        parsed = raw.length <= MAX_SCHEME_TEXT ? JSON.parse(raw) : null;
      } catch {
        parsed = null;
      }
      if (parsed === null || typeof parsed !== 'object' || Array.isArray(parsed)) return { error: `${f.key} is not a scheme object` };
    } else {
      const bad = numberError(f.key, raw);
      if (bad) return { error: bad };
    }
    sim[f.key] = raw.trim();
    if (f.kind) {
      const u = params.get(`${f.key}_u`);
      const bad = unitError(f.key, f.kind, u);
      if (bad) return { error: bad };
      sim[`${f.key}_u`] = u;
    }
  }
  for (const f of SIM_SWITCHES) {
    const raw = params.get(f.key) ?? '0';
    if (raw !== '0' && raw !== '1') return { error: `${f.key} is neither 0 nor 1` };
    sim[f.key] = raw;
  }
  return { sim };
}

export function applySimSettings(sim) {
  for (const f of SIM_LINK) {
    $(f.id).value = sim[f.key];
    if (f.kind) $(`${f.id}-unit`).value = sim[`${f.key}_u`];
  }
  for (const f of SIM_SWITCHES) $(f.id).checked = sim[f.key] === '1';
}

// Sets the noise fields from a preset's datasheet figures (SI → field units).
export function applyNoisePreset(fields) {
  const set = (id, kind, si) => {
    const u = UNITS[kind].find((x) => x.id === $(`${id}-unit`).value);
    $(id).value = String(Number((si / u.si).toPrecision(6)));
  };
  set('sim-vrw', 'density', fields.vrw ?? 0);
  set('sim-bi', 'acceleration', fields.bias_instability ?? 0);
}

// One or two workers, chosen by the machine's cores.
export class Runner {
  // `newWorker()` starts a worker running jobs.js.
  constructor(newWorker) {
    this.newWorker = newWorker;
    this.workers = [];
    this.job = 0;
  }

  spawn(n) {
    while (this.workers.length < n) this.workers.push(this.newWorker());
  }

  cancel() {
    for (const w of this.workers) w.terminate();
    this.workers = [];
    this.job++;
  }

  call(worker, message, onProgress) {
    const id = ++this.job;
    return new Promise((resolve, reject) => {
      worker.onmessage = (e) => {
        const m = e.data;
        if (m.id !== id) return;
        if (m.type === 'progress') onProgress(m.done, m.total);
        else if (m.type === 'done') resolve(m.out);
        else reject(new Error(m.message));
      };
      worker.onerror = (e) => reject(new Error(e.message || 'the simulation worker failed'));
      worker.postMessage({ id, ...message });
    });
  }

  // Runs the whole simulation; `onProgress(fraction)`.
  async run(input, onProgress) {
    const runs = input.simulation.runs;
    const cores = Math.max(1, Math.min(2, navigator.hardwareConcurrency || 1));
    if (runs === 1) {
      this.spawn(1);
      return { single: await this.call(this.workers[0], { kind: 'one', input }, (d, t) => onProgress(d / t)) };
    }
    const n = Math.min(cores, runs);
    this.spawn(n);
    const shares = [];
    for (let i = 0; i < n; i++) {
      const first = Math.floor((i * runs) / n);
      shares.push({ first, count: Math.floor(((i + 1) * runs) / n) - first });
    }
    const done = new Array(n).fill(0);
    const parts = await Promise.all(shares.map((s, i) => this.call(this.workers[i], { kind: 'runs', input, ...s }, (d) => {
      done[i] = d;
      onProgress(done.reduce((a, b) => a + b, 0) / (runs * Math.round(input.duration * input.simulation.sample_rate)));
    })));
    const total = (k) => parts.reduce((a, p) => a + p[k].length, 0);
    const values = new Float64Array(total('values'));
    const finals = new Float64Array(total('finals'));
    let vo = 0;
    let fo = 0;
    for (const p of parts) {
      values.set(p.values, vo);
      finals.set(p.finals, fo);
      vo += p.values.length;
      fo += p.finals.length;
    }
    const stats = await this.call(this.workers[0], { kind: 'stats', input, values, finals }, () => {});
    return { stats };
  }

  // The sizing answers for each input (a scenario with its requirement).
  async size(inputs) {
    this.spawn(1);
    return this.call(this.workers[0], { kind: 'size', inputs }, () => {});
  }

  // Every preset scheme, the editor's first, one run each on the same noise.
  async compare(input, onProgress) {
    this.spawn(1);
    return this.call(this.workers[0], { kind: 'compare', input }, (d, t) => onProgress(d / t));
  }
}

// The comparison table: each scheme's horizontal |V|, |S| at T.
export function renderCompareTable(table, rows, names) {
  table.replaceChildren();
  const head = el('tr');
  for (const h of ['Scheme', '|V|ₕ at T', '|S|ₕ at T']) head.append(el('th', {}, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  rows.forEach((r, i) => {
    const tr = el('tr');
    tr.append(el('th', {}, names[i]));
    for (const q of ['velocity', 'position']) {
      const f = formatQuantity(q, r.horizontal[q]);
      const td = el('td', { class: 'num' }, `${f.text} ${f.unit}`);
      td.dataset.key = `comparison.${i}.horizontal.${q}`;
      td.dataset.value = String(r.horizontal[q]);
      tr.append(td);
    }
    body.append(tr);
  });
  table.append(thead, body);
}

const COLORS = { path: '#1b9e77', mean: '#1b9e77', band: '#7570b3', envelope: '#d95f02', exact: '#333333', fixed: '#a6761d' };

// The lines for one quantity and axis: closed form, path or mean, bands,
// envelope. `ref` is the closed form beside the run ({omega, curves}, at the
// scheme's rate when it turns continuously, else at the calculator's ω);
// `beside` adds continuous rotation (when the scheme is another) and the
// fixed platform to what is always drawn for a continuous scheme.
export function linesFor(result, ref, quantity, axis, { continuous = false, beside = false } = {}) {
  const lines = [];
  const a = ['x', 'y', 'z'][axis];
  const t = Array.from(ref.curves.t);
  if (continuous) lines.push({ label: `closed form ${a}`, color: COLORS.exact, dashed: false, t, v: Array.from(ref.curves.rotating[quantity][axis]) });
  else if (beside) lines.push({ label: `continuous at ${rate(ref.omega)}, closed form ${a}`, color: COLORS.exact, dashed: false, t, v: Array.from(ref.curves.rotating[quantity][axis]) });
  if (beside) lines.push({ label: `fixed platform, closed form ${a}`, color: COLORS.fixed, dashed: false, t, v: Array.from(ref.curves.fixed[quantity][axis]) });
  if (result.single) {
    const c = result.single.curves[quantity][axis];
    lines.push({ label: `sample path ${a}`, color: COLORS.path, dashed: false, t: c.t, v: c.v });
    const band = result.single.band;
    if (band) {
      // The library's ±1σ about the noiseless path, decimated like the path.
      for (const [label, curves] of [['±1σ (analytic, about the noiseless path)', band.low], ['', band.high]]) {
        const b = curves[quantity][axis];
        lines.push({ label, color: COLORS.envelope, dashed: true, t: b.t, v: b.v });
      }
    }
  } else {
    // The library's plot-faithful curves: the noiseless path's min/max
    // decimation plus each statistic's noise part (grid times alone alias).
    const c = result.stats.curves;
    const pick = (curves) => curves[quantity][axis];
    const line = (label, color, dashed, curve) => lines.push({ label, color, dashed, t: curve.t, v: curve.v });
    line(`Monte Carlo mean ${a}`, COLORS.mean, false, pick(c.mean));
    line('5 % / 95 %', COLORS.band, true, pick(c.p05));
    line('', COLORS.band, true, pick(c.p95));
    line('mean ± 1σ (analytic)', COLORS.envelope, true, pick(c.envelope_low));
    line('', COLORS.envelope, true, pick(c.envelope_high));
  }
  return lines;
}

// A rate as the table and legends write it.
const rate = (w) => `${formatNumber(Math.abs(w), 3)} rad/s`;

// A scheme in a few words, for the result table.
export function schemeWords(r) {
  if (r.kind === 'continuous') return `Continuous at ${rate(r.rate)}`;
  if (r.kind === 'reversing') return `Reversing, ${r.turns} turn${r.turns === 1 ? '' : 's'} each way at ${rate(r.rate)}`;
  if (r.kind === 'indexed') return `Indexed, ${r.angles.length} positions`;
  return 'Fixed platform';
}

// The result table: V(T), S(T) per horizontal axis (mean ± σ for Monte
// Carlo) on the row named `name`, then the closed form at T beside it:
// continuous rotation at `ref.omega` and the fixed platform
// (`ref.prediction`, predict's object).
export function renderSimTable(table, result, ref, name) {
  table.replaceChildren();
  const head = el('tr');
  for (const h of ['', 'V(T) x', 'V(T) z', 'S(T) x', 'S(T) z']) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  const fmt = (q, v, scale) => {
    const f = formatQuantity(q, v, scale);
    return `${f.text} ${f.unit}`;
  };
  const cells = ['velocity', 'position'].flatMap((q) => [0, 2].map((i) => [q, i]));
  const row = (title, fill) => {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, title));
    for (const [q, i] of cells) {
      const td = el('td', { class: 'num' });
      fill(td, q, i, 'xyz'[i]);
      tr.append(td);
    }
    body.append(tr);
  };
  row(name, (td, q, i, a) => {
    if (result.single) {
      const v = result.single.final[q][i];
      td.textContent = fmt(q, v);
      td.dataset.key = `simulation.final.${q}.${a}`;
      td.dataset.value = String(v);
    } else {
      const m = result.stats.final.mean[q][i];
      const s = result.stats.final.std[q][i];
      td.textContent = `${fmt(q, m, Math.max(Math.abs(m), s))} ± ${fmt(q, s, Math.max(Math.abs(m), s))}`;
      td.dataset.key = `simulation.final.mean.${q}.${a}`;
      td.dataset.value = String(m);
      td.dataset.std = String(s);
    }
  });
  for (const [key, title] of [['rotating', `Continuous rotation at ${rate(ref.omega)}, closed form`], ['fixed', 'Fixed platform, closed form']]) {
    row(title, (td, q, i, a) => {
      const v = ref.prediction[key][q][i];
      td.textContent = fmt(q, v);
      td.dataset.key = `reference.${key}.${q}.${a}`;
      td.dataset.value = String(v);
    });
  }
  table.append(thead, body);
}
