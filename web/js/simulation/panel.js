// The simulation panel: settings in datasheet units, runs in Web Workers
// (runner.js) with a progress bar and Cancel, then the library's results
// in tables and the library's charts. The main thread only converts units,
// posts messages and asks for charts by name.

import { UNITS, GM_PEAK, IEEE_B_FLOOR, parseNumber, toSI, formatNumber, formatQuantity, numberError, unitError } from '../units.js';
import { $, el, clearTable, numberField, setFieldUnit, fit, drawn, afterFrame, errorText, count } from '../dom.js';
import { download } from '../export.js';
import { Runner } from '../runner.js';
import { TimeZoom } from '../zoom.js';

const NOISE_FIELDS = [
  { id: 'sim-vrw', kind: 'density', unit: 'm/s/rth', label: 'Velocity random walk',
    help: 'White accelerometer noise, the Allan deviation\'s −½ slope: 0.03 to 0.1 m/s/√h tactical MEMS, 60 µg/√Hz consumer.' },
  { id: 'sim-bi', kind: 'acceleration', unit: 'ug', label: 'Bias instability',
    help: 'The Allan deviation\'s floor, simulated as a Gauss–Markov bias: 15 to 100 µg for good MEMS.' },
  { id: 'sim-bi-tau', kind: 'time', unit: 's', label: 'averaging time of the floor',
    help: 'Where the Allan curve is lowest (sets the Gauss–Markov correlation time); 100 to 1000 s typically.' },
  { id: 'sim-brw', kind: 'walk', unit: 'ug/rts', label: 'Bias random walk',
    help: 'The Allan deviation\'s +½ slope: the bias wandering without bound; often not stated, 0 then.' },
];

// The gyros' noise, for the INS model (shown with it only).
const GYRO_FIELDS = [
  { id: 'sim-arw', kind: 'arw', unit: 'deg/rth', label: 'Gyro angle random walk', value: '0',
    help: 'White gyro noise, the Allan deviation\'s −½ slope: 0.15 °/√h for a STIM300, 0.002 to 0.01 °/√h navigation grade.' },
  { id: 'sim-gbi', kind: 'drift', unit: 'deg/h', label: 'Gyro bias instability', value: '0',
    help: 'The gyro Allan deviation\'s floor, simulated as a Gauss–Markov drift: 0.5 °/h for a STIM300, 0.01 °/h and below navigation grade.' },
  { id: 'sim-gbi-tau', kind: 'time', unit: 's', label: 'averaging time of the gyro floor', value: '100',
    help: 'Where the gyro Allan curve is lowest (sets the drift\'s correlation time); 100 to 1000 s typically.' },
  { id: 'sim-rrw', kind: 'rrw', unit: 'deg/h/rth', label: 'Gyro rate random walk', value: '0',
    help: 'The gyro Allan deviation\'s +½ slope: the drift wandering without bound; often not stated, 0 then.' },
];

function read(id, kind) {
  const raw = $(id).value;
  const n = parseNumber(raw);
  if (!Number.isFinite(n)) return raw;
  return kind ? toSI(kind, $(`${id}-unit`).value, n) : n;
}

// A datasheet bias-instability figure (field `id`, its averaging time in
// `tauId`) as a Gauss–Markov process, per axis: σ = floor/0.6174 and
// τ = τ_B/1.8926 (see GM_PEAK); the figure is the Allan floor itself, or
// IEEE's B (floor ÷ 0.664) as the panel's choice says.
function gaussMarkov(id, kind, tauId) {
  const figure = read(id, kind);
  const floor = typeof figure === 'number' && $('sim-bi-kind').value === 'ieee' ? figure * IEEE_B_FLOOR : figure;
  const tauB = read(tauId, 'time');
  const gm = typeof floor === 'number' && floor > 0;
  const three = (v) => [v, v, v];
  return {
    bias_instability: gm ? three(floor / GM_PEAK.ratio) : typeof floor === 'number' ? three(0) : three(floor),
    correlation_time: gm && typeof tauB === 'number' ? three(tauB / GM_PEAK.tau) : gm ? three(tauB) : three(1),
  };
}

// The `simulation` object (SI) from the panel; datasheet floors become a
// Gauss–Markov σ and correlation time (see GM_PEAK). With `ins` (the INS
// model) it adds the gyros' noise and has no axis tilt.
export function simulationOf(ins = false) {
  const vrw = read('sim-vrw', 'density');
  const brw = read('sim-brw', 'walk');
  const acc = gaussMarkov('sim-bi', 'acceleration', 'sim-bi-tau');
  let rotation;
  try {
    rotation = JSON.parse($('sim-scheme').value);
  } catch {
    rotation = $('sim-scheme').value;
  }
  const noise = { vrw: [vrw, vrw, vrw], ...acc, bias_random_walk: [brw, brw, brw] };
  if (ins) {
    const arw = read('sim-arw', 'arw');
    const rrw = read('sim-rrw', 'rrw');
    noise.gyro = { arw: [arw, arw, arw], ...gaussMarkov('sim-gbi', 'drift', 'sim-gbi-tau'), rate_random_walk: [rrw, rrw, rrw] };
  }
  return {
    sample_rate: read('sim-rate'),
    rotation,
    noise,
    tilt: ins ? [0, 0] : [read('sim-tilt-x', 'angle'), read('sim-tilt-z', 'angle')],
    seed: read('sim-seed'),
    runs: read('sim-runs'),
    points: read('sim-points'),
  };
}

// The scheme editor's format, under it (docs/cli.md says the same).
function schemeFormat() {
  const d = el('details', { class: 'help', id: 'sim-scheme-format' });
  d.append(el('summary', {}, 'The scheme format'));
  const ul = el('ul');
  for (const [code, words] of [
    ['{"kind": "fixed"}', 'the platform does not turn'],
    ['{"kind": "continuous", "rate": 0.63}', 'turns at rate rad/s from t = 0'],
    ['{"kind": "reversing", "rate": 0.63, "turns": 1}', 'turns (may be fractional) one way at rate, as many back, repeating'],
    ['{"kind": "indexed", "angles": [0, 3.1416], "dwell": 30, "transition": 4}', 'dwells dwell s at each angle (rad, 2 to 64 of them) in turn, moving in transition s'],
    ['{"kind": "sequence", "steps": [{"axis": "x", "angle": 3.1416, "duration": 4, "dwell": 30}, {"axis": "y", "angle": 3.1416, "rate": 0.8, "dwell": 30}]}', 'two axes: each step (1 to 64) turns y, the vertical, or x, the platform’s level x, by angle rad at rate rad/s or in duration s, then dwells dwell s; the steps repeat. With both axes, each must come back by whole turns once a cycle'],
  ]) ul.append(el('li', {}, el('code', {}, code), `: ${words}.`));
  d.append(ul);
  d.append(el('p', {}, 'Any of them may add "acceleration" (rad/s²): the platform then ramps to its rate, and an indexed move takes as long as the acceleration allows when no transition is given. Rates up to 1e4 rad/s; angles in radians, times in seconds.'));
  return d;
}

// `schemes`: the library's scheme presets ([{id, label}]).
export function buildPanel(root, schemes) {
  const grid = el('div', { class: 'sim-grid' });
  const schemeCell = el('div', { class: 'cell wide' });
  schemeCell.append(el('label', { for: 'sim-scheme-preset' }, 'Rotation scheme'));
  const preset = el('select', { id: 'sim-scheme-preset' });
  for (const s of schemes) preset.append(el('option', { value: s.id }, s.label));
  preset.append(el('option', { value: CUSTOM }, 'Custom (as edited below)'));
  schemeCell.append(preset);
  // Why the scheme is a custom one, when an older link named a retired preset.
  const note = el('p', { id: 'sim-scheme-note', class: 'help', role: 'status' });
  note.hidden = true;
  schemeCell.append(note);
  schemeCell.append(el('label', { for: 'sim-scheme' }, 'Scheme as data (rad, s, rad/s; edit freely)'));
  schemeCell.append(el('textarea', { id: 'sim-scheme', rows: '2', spellcheck: 'false', 'aria-describedby': 'sim-scheme-format' }));
  schemeCell.append(schemeFormat());
  grid.append(schemeCell);
  grid.append(numberField('sim-rate', 'Sample rate (Hz)', '100', undefined, undefined, 'How often the errors are integrated: 100 Hz resolves a 10 s turn finely; the cost grows with it.'));
  grid.append(numberField('sim-runs', 'Runs (1 = one sample path)', '200', undefined, undefined, 'Monte Carlo runs, each with its own noise; 100 to 1000 give the spread to a few per cent.'));
  grid.append(numberField('sim-seed', 'Seed', '1', undefined, undefined, 'Starts the noise generator: the same seed gives the same runs.'));
  grid.append(numberField('sim-points', 'Points per curve', '400', undefined, undefined, 'Times at which the runs are kept for their statistics; the curves keep the oscillation between them.'));
  for (const f of NOISE_FIELDS) grid.append(numberField(f.id, f.label, f.id === 'sim-bi-tau' ? '100' : '0', f.kind, f.unit, f.help));
  const kind = el('div', { class: 'cell' });
  kind.append(el('label', { for: 'sim-bi-kind' }, 'The bias-instability figure is'));
  const select = el('select', { id: 'sim-bi-kind' });
  select.append(el('option', { value: 'floor' }, 'the Allan deviation floor'));
  select.append(el('option', { value: 'ieee' }, 'IEEE 952 B (floor ÷ 0.664)'));
  kind.append(select);
  grid.append(kind);
  for (const f of GYRO_FIELDS) {
    const cell = numberField(f.id, f.label, f.value, f.kind, f.unit, f.help);
    cell.dataset.model = 'ins';
    grid.append(cell);
  }
  const tilt = 'How far the turntable\'s axis leans from the vertical: it leaks g·ε into the horizontal channels, which no rotation modulates; arcseconds. (The open-loop model only.)';
  for (const [id, label] of [['sim-tilt-x', 'Axis tilt εx'], ['sim-tilt-z', 'Axis tilt εz']]) {
    const cell = numberField(id, label, '0', 'angle', 'arcsec', tilt);
    cell.dataset.model = 'open';
    grid.append(cell);
  }
  root.append(grid);
}

// Shows the settings the navigation model uses: the gyros' noise with the
// INS model, the axis tilt with the open loop's; `ins` says which.
export function showModel(ins) {
  for (const cell of document.querySelectorAll('#sim-panel [data-model]')) cell.hidden = cell.dataset.model !== (ins ? 'ins' : 'open');
}

// --- the panel in the permalink ---------------------------------------------

// Each field as the link keeps it: the typed text, and its unit where it has one.
const SIM_LINK = [
  { id: 'sim-scheme-preset', key: 'sim_preset', choice: true },
  { id: 'sim-scheme', key: 'sim_scheme', json: true },
  { id: 'sim-rate', key: 'sim_rate' },
  { id: 'sim-runs', key: 'sim_runs' },
  { id: 'sim-seed', key: 'sim_seed' },
  { id: 'sim-points', key: 'sim_points' },
  ...NOISE_FIELDS.map((f) => ({ id: f.id, key: f.id.replace(/-/g, '_'), kind: f.kind })),
  { id: 'sim-tilt-x', key: 'sim_tilt_x', kind: 'angle' },
  { id: 'sim-tilt-z', key: 'sim_tilt_z', kind: 'angle' },
  // Optional: links made before the INS model's simulation lack them.
  ...GYRO_FIELDS.map((f) => ({ id: f.id, key: f.id.replace(/-/g, '_'), kind: f.kind, optional: true })),
];

// The charts' two switches, '1' when on; optional (older links lack them).
const SIM_SWITCHES = [
  { id: 'sim-refs', key: 'sim_refs' },
  { id: 'sim-log', key: 'sim_log' },
];

// What the bias-instability figure is; optional (older links: the floor).
const BI_KINDS = ['floor', 'ieee'];

export const SIM_KEYS = [...SIM_LINK.flatMap((f) => (f.kind ? [f.key, `${f.key}_u`] : [f.key])), ...SIM_SWITCHES.map((f) => f.key), 'sim_bi_kind'];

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
  out.sim_bi_kind = $('sim-bi-kind').value;
  return out;
}

export function simToLink(settings, params) {
  for (const [k, v] of Object.entries(settings)) params.set(k, v);
}

// The scheme choice that leaves the editor's text as it is.
export const CUSTOM = 'custom';

// Reads the panel's entries strictly: numbers, listed units, a scheme
// preset among `schemeIds` (or the custom choice), a scheme that is JSON.
// A preset among `retired` ([{id, label, note, scheme}], no longer offered)
// opens as a custom scheme: the link's scheme text (which holds its
// sequence) or, without one, the retired scheme; `note` says so.
// {sim: null} when the link has none of them (older links).
export function simFromLink(params, schemeIds, retired = []) {
  if (!SIM_KEYS.some((k) => params.has(k))) return { sim: null };
  const sim = {};
  let note = null;
  for (const f of SIM_LINK) {
    let raw = params.get(f.key);
    if (raw === null && f.optional) continue;
    if (f.json && raw === null && note !== null) raw = JSON.stringify(retired.find((r) => r.id === params.get('sim_preset')).scheme);
    if (raw === null) return { error: `missing ${f.key}` };
    if (f.choice) {
      const old = retired.find((r) => r.id === raw);
      if (old) {
        note = `This link names the scheme preset “${old.label}”, ${old.note}. Its sequence is opened as a custom scheme.`;
        raw = CUSTOM;
      } else if (!schemeIds.includes(raw) && raw !== CUSTOM) return { error: `unknown ${f.key}` };
    } else if (f.json) {
      let parsed;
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
  const kind = params.get('sim_bi_kind') ?? 'floor';
  if (!BI_KINDS.includes(kind)) return { error: 'unknown sim_bi_kind' };
  sim.sim_bi_kind = kind;
  return note === null ? { sim } : { sim, note };
}

export function applySimSettings(sim) {
  for (const f of SIM_LINK) {
    if (sim[f.key] === undefined) continue;
    $(f.id).value = sim[f.key];
    if (f.kind) setFieldUnit(f.id, sim[`${f.key}_u`]);
  }
  for (const f of SIM_SWITCHES) $(f.id).checked = sim[f.key] === '1';
  $('sim-bi-kind').value = sim.sim_bi_kind;
}

// Sets the noise fields from a preset's datasheet figures (SI → field units).
export function applyNoisePreset(fields, units = {}) {
  // The datasheet's own units for its noise figures, where it states them.
  if (units.vrw) setFieldUnit('sim-vrw', units.vrw);
  if (units.bias_instability) setFieldUnit('sim-bi', units.bias_instability);
  const set = (id, kind, si) => {
    const u = UNITS[kind].find((x) => x.id === $(`${id}-unit`).value);
    $(id).value = String(Number((si / u.si).toPrecision(6)));
  };
  set('sim-vrw', 'density', fields.vrw ?? 0);
  set('sim-bi', 'acceleration', fields.bias_instability ?? 0);
  // Presets give the floor itself, and its averaging time where the datasheet states one.
  $('sim-bi-kind').value = 'floor';
  if (fields.bias_instability_tau) set('sim-bi-tau', 'time', fields.bias_instability_tau);
  // The gyros' noise, where the datasheet gives it.
  if (units.arw) setFieldUnit('sim-arw', units.arw);
  if (units.gyro_bias_instability) setFieldUnit('sim-gbi', units.gyro_bias_instability);
  set('sim-arw', 'arw', fields.gyro?.arw ?? 0);
  set('sim-gbi', 'drift', fields.gyro?.bias_instability ?? 0);
}

// Where a scheme's residual comes from, in one sentence; `r` is its
// comparison row (the library's residual and the moves' part of it).
function residualWords(r) {
  const h = (v) => Math.hypot(v[0], v[2]);
  const total = h(r.residual_bias);
  const moves = h(r.residual_from_moves);
  switch (r.rotation.kind) {
    case 'fixed':
      return 'A fixed platform modulates nothing: the whole bias stays.';
    case 'continuous':
      return r.rotation.rate === 0
        ? 'At rate 0 nothing is modulated: the whole bias stays.'
        : 'What no turn about the vertical modulates: scale factor and non-orthogonality on a horizontal specific force, and the angle sensor’s error.';
    default: {
      const share = total > 0 ? Math.min(100, (100 * moves) / total) : 0;
      const what = {
        indexed: 'each move sweeps the bias over the angles between two positions, and only a move over the opposite angles cancels it',
        sequence: twoAxes(r.rotation)
          ? 'each turn sweeps the bias over the angles it crosses; turning about x as well modulates the vertical axis too'
          : 'each turn sweeps the bias over the angles it crosses, and only a turn over the opposite angles cancels it',
      }[r.rotation.kind] ?? 'the platform lingers at each reversal angle and a leg of a fractional turn leaves its part unmodulated';
      return `${formatNumber(share, 2)} % of it from the moves: ${what}.`;
    }
  }
}

// The comparison table: each scheme's horizontal |V|, |S| at T, and the
// residual bias it leaves unmodulated, with where it comes from.
export function renderCompareTable(table, rows, names) {
  clearTable(table);
  const runs = rows[0]?.spread?.runs;
  const caption = table.querySelector('caption');
  if (caption) {
    caption.textContent = runs
      ? `${runs} runs per scheme on the same noise seeds: the runs' mean of the horizontal norms at T, the 5 % to 95 % of |S|ₕ, and the residual bias each scheme leaves unmodulated`
      : 'One run per scheme, the same noise: horizontal norms at T, and the residual bias each scheme leaves unmodulated';
  }
  const head = el('tr');
  const heads = runs
    ? ['Scheme', '|V|ₕ at T (mean)', '|S|ₕ at T (mean ± σ)', '|S|ₕ at T, 5 % to 95 %', 'Residual bias (cycle mean of δA, horizontal)', 'Where it comes from']
    : ['Scheme', '|V|ₕ at T', '|S|ₕ at T', 'Residual bias (cycle mean of δA, horizontal)', 'Where it comes from'];
  for (const h of heads) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  rows.forEach((r, i) => {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, names[i]));
    const put = (key, quantity, si, extra = '') => {
      const f = formatQuantity(quantity, si);
      const td = el('td', { class: 'num' }, `${f.text} ${f.unit}${extra}`);
      td.dataset.key = key;
      td.dataset.value = String(si);
      tr.append(td);
    };
    const sp = r.spread;
    if (sp) {
      put(`comparison.${i}.spread.mean.velocity`, 'velocity', sp.mean.velocity);
      const sd = formatQuantity('position', sp.std.position, sp.mean.position);
      put(`comparison.${i}.spread.mean.position`, 'position', sp.mean.position, ` ± ${sd.text} ${sd.unit}`);
      const [a, b] = [sp.p05.position, sp.p95.position].map((v) => formatQuantity('position', v, sp.p95.position));
      const td = el('td', { class: 'num', 'data-key': `comparison.${i}.spread.p95.position`, 'data-value': String(sp.p95.position) }, `${a.text} to ${b.text} ${b.unit}`);
      tr.append(td);
    } else {
      for (const q of ['velocity', 'position']) put(`comparison.${i}.horizontal.${q}`, q, r.horizontal[q]);
    }
    put(`comparison.${i}.residual_bias`, 'acceleration', Math.hypot(r.residual_bias[0], r.residual_bias[2]));
    tr.append(el('td', { 'data-key': `comparison.${i}.residual_words` }, residualWords(r)));
    body.append(tr);
  });
  table.append(thead, body);
}

// A value with its display unit, scaled as `scale` would be ("1.2 km").
function fmt(q, v, scale = v) {
  const f = formatQuantity(q, v, scale);
  return `${f.text} ${f.unit}`;
}

// A rate as the table and legends write it.
const rate = (w) => `${formatNumber(Math.abs(w), 3)} rad/s`;

// A scheme in a few words, for the result table.
export function schemeWords(r) {
  if (r.kind === 'continuous') return `Continuous at ${rate(r.rate)}`;
  if (r.kind === 'reversing') return `Reversing, ${r.turns} turn${r.turns === 1 ? '' : 's'} each way at ${rate(r.rate)}`;
  if (r.kind === 'indexed') return `Indexed, ${r.angles.length} positions`;
  if (r.kind === 'sequence') {
    const n = r.steps.length;
    return `${twoAxes(r) ? 'Dual-axis sequence' : 'Sequence about the vertical'}, ${n} step${n === 1 ? '' : 's'}`;
  }
  return 'Fixed platform';
}

// Whether a scheme turns about the level x axis too.
const twoAxes = (r) => r.kind === 'sequence' && r.steps.some((s) => s.axis === 'x' && s.angle !== 0);

// The result table: V(T), S(T) per horizontal axis (mean ± σ for Monte
// Carlo) on the row named `name`, then the closed form at T beside it:
// continuous rotation at `ref.omega` and the fixed platform
// (`ref.prediction`, predict's object).
export function renderSimTable(table, result, ref, name) {
  clearTable(table);
  const caption = table.querySelector('caption');
  if (caption) caption.textContent = 'Errors at T: simulated, and the closed form (no noise, no tilt) beside it';
  const head = el('tr');
  for (const h of ['', 'V(T) x', 'V(T) z', 'S(T) x', 'S(T) z']) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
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

// The INS result table: the north and east position, the horizontal
// position, the heading and the north and east velocity at T (mean ± σ
// for Monte Carlo) on the row named `name`, then the exact INS response at
// T beside it: the scheme's own when it turns at constant rates
// (`ref.scheme`, insSchemeExact's object, or null), continuous rotation at
// `ref.omega` and the fixed platform (`ref.at`, insAt's object).
export function renderInsSimTable(table, result, ref, name) {
  clearTable(table);
  const caption = table.querySelector('caption');
  if (caption) caption.textContent = 'Errors at T on the INS model: simulated, and its exact response (no noise) beside it';
  const cells = [
    ['position', 'north', 'δr N', (x) => x.position[0]],
    ['position', 'east', 'δr E', (x) => x.position[1]],
    ['position', 'horizontal', '|δr|ₕ', (x) => Math.hypot(x.position[0], x.position[1])],
    ['angle', 'heading', 'heading φD', (x) => x.attitude[2]],
    ['velocity', 'north', 'δv N', (x) => x.velocity[0]],
    ['velocity', 'east', 'δv E', (x) => x.velocity[1]],
  ];
  const head = el('tr');
  head.append(el('th', { scope: 'col' }, ''));
  for (const [, , title] of cells) head.append(el('th', { scope: 'col' }, `${title} at T`));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  const row = (title, key, fill) => {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, title));
    for (const [q, axis, , pick] of cells) {
      const td = el('td', { class: 'num' });
      td.dataset.key = `${key}.${q === 'angle' ? 'attitude' : q}.${axis}`;
      fill(td, q, pick, axis);
      tr.append(td);
    }
    body.append(tr);
  };
  if (result.single) {
    row(name, 'simulation.final', (td, q, pick) => {
      const v = pick(result.single.final);
      td.textContent = fmt(q, v);
      td.dataset.value = String(v);
    });
  } else {
    const { mean, std } = result.stats.final;
    // The horizontal norm's spread over the runs (not the norm of the mean).
    const norms = result.stats.distribution.map((x) => Math.hypot(x.position[0], x.position[1]));
    const nm = norms.reduce((a, b) => a + b, 0) / norms.length;
    const nsd = Math.sqrt(norms.reduce((a, b) => a + (b - nm) ** 2, 0) / Math.max(1, norms.length - 1));
    row(name, 'simulation.final.mean', (td, q, pick, axis) => {
      const [m, sd] = axis === 'horizontal' ? [nm, nsd] : [pick(mean), pick(std)];
      const scale = Math.max(Math.abs(m), sd);
      td.textContent = `${fmt(q, m, scale)} ± ${fmt(q, sd, scale)}`;
      td.dataset.value = String(m);
      td.dataset.std = String(sd);
    });
  }
  const exact = [['rotating', `Continuous rotation at ${rate(ref.omega)}, exact`, ref.at.rotating], ['fixed', 'Fixed platform, exact', ref.at.fixed]];
  if (ref.scheme) exact.unshift(['scheme', 'This scheme, exact (no noise)', ref.scheme]);
  for (const [key, title, x] of exact) {
    row(title, `reference.${key}`, (td, q, pick) => {
      const v = pick(x);
      td.textContent = fmt(q, v);
      td.dataset.value = String(v);
    });
  }
  table.append(thead, body);
}

// Why a scheme's heading error is what it is on the INS model, in one
// sentence (`r` its comparison row, `worst` the largest |heading| of all).
function headingWords(r, worst) {
  const big = Math.abs(r.heading) >= 0.5 * worst && worst > 0;
  switch (r.rotation.kind) {
    case 'continuous':
      return big
        ? 'Turning one way, the rotation-axis gyro\'s scale factor × the rate is a steady drift about the vertical: the heading runs away.'
        : 'Turning one way; the rotation-axis gyro\'s scale factor × rate is small here.';
    case 'fixed':
      return 'At rest nothing is modulated: the gyros\' biases stay whole, and the vertical one drifts the heading.';
    case 'sequence':
      if (twoAxes(r.rotation)) return 'Turning about x as well turns the vertical gyro over: its bias is modulated too, and each turn meets its opposite, so the heading stays bounded.';
      return 'Turning about the vertical alone: no turn modulates the vertical gyro\'s own bias.';
    default:
      return 'Turning back and forth, the scale factor × rate cancels over each cycle: the heading stays bounded; no turn about the vertical modulates the vertical gyro\'s own bias.';
  }
}

// The INS comparison table: each scheme's horizontal position and heading
// at T (the runs' mean ± σ with runs), with why its heading is so.
export function renderInsCompareTable(table, rows, names) {
  clearTable(table);
  const runs = rows[0]?.spread?.runs;
  const caption = table.querySelector('caption');
  if (caption) {
    caption.textContent = runs
      ? `The INS model, ${runs} runs per scheme on the same noise seeds: the runs' mean of the horizontal position error and of the heading error at T, and their spread`
      : 'The INS model, one run per scheme on the same noise: the horizontal position error and the heading error at T';
  }
  const head = el('tr');
  const heads = ['Scheme', runs ? '|δr|ₕ at T (mean ± σ)' : '|δr|ₕ at T', ...(runs ? ['|δr|ₕ at T, 5 % to 95 %'] : []), runs ? 'Heading at T (mean ± σ)' : 'Heading at T', 'Why the heading is so'];
  for (const h of heads) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  const worst = Math.max(...rows.map((r) => Math.abs(r.heading)));
  rows.forEach((r, i) => {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, names[i]));
    const cell = (key, value, content) => {
      const td = el('td', { class: 'num' }, content);
      td.dataset.key = key;
      td.dataset.value = String(value);
      tr.append(td);
    };
    const p = r.horizontal.position;
    const sp = r.spread;
    cell(`comparison.${i}.horizontal.position`, p, sp ? `${fmt('position', p)} ± ${fmt('position', sp.std.position, p)}` : fmt('position', p));
    if (sp) cell(`comparison.${i}.spread.p95.position`, sp.p95.position, `${formatQuantity('position', sp.p05.position, sp.p95.position).text} to ${fmt('position', sp.p95.position)}`);
    const h = r.heading;
    const hs = r.heading_spread;
    cell(`comparison.${i}.heading`, h, hs ? `${fmt('angle', h, Math.max(Math.abs(h), hs.std))} ± ${fmt('angle', hs.std, Math.max(Math.abs(h), hs.std))}` : fmt('angle', h));
    tr.append(el('td', { 'data-key': `comparison.${i}.heading_words` }, headingWords(r, worst)));
    body.append(tr);
  });
  table.append(thead, body);
}

// The comparison in one sentence: the scheme with the least position
// error at T, and the heading's part in it.
export function compareSummary(rows, names) {
  if (!rows.length) return '';
  let best = 0;
  rows.forEach((r, i) => {
    if (r.horizontal.position < rows[best].horizontal.position) best = i;
  });
  const f = formatQuantity('position', rows[best].horizontal.position);
  let out = `Least position error at T: ${names[best]}, ${f.text} ${f.unit}.`;
  if ('heading' in rows[best]) {
    let worst = 0;
    rows.forEach((r, i) => {
      if (Math.abs(r.heading) > Math.abs(rows[worst].heading)) worst = i;
    });
    const h = formatQuantity('angle', Math.abs(rows[worst].heading));
    if (worst !== best) out += ` The largest heading error, ${h.text} ${h.unit}, is ${names[worst]}'s.`;
  }
  return out;
}

// The library's warnings as a list (hidden when there are none).
function showWarnings(list, warnings) {
  list.replaceChildren(...warnings.map((w) => el('li', {}, w)));
  list.hidden = warnings.length === 0;
}

// Integration steps a second, per worker, before this page has measured its
// own (a mid-range laptop's, from docs/performance.md's benchmark); each finished
// run replaces it with what it took here.
const GUESSED_RATE = 2e7;
// A job estimated longer than this (s) asks before it starts.
const LONG_JOB_S = 60;

// A duration in words: 'under a second', 'about 4 s', 'about 2.5 min'.
const seconds = (t) => (t < 1 ? 'under a second' : t < 90 ? `about ${Math.round(t)} s` : `about ${(t / 60).toFixed(1)} min`);

// A long computation's progress in words: the estimate before, the
// remaining time during (from the elapsed time and the fraction done).
class Timing {
  constructor() {
    this.rate = null;
  }

  // Steps a second this page reaches with `workers` workers.
  speed(workers) {
    return this.rate ?? GUESSED_RATE * workers;
  }

  estimate(steps, workers) {
    return steps / this.speed(workers);
  }

  start(steps) {
    this.steps = steps;
    this.t0 = performance.now();
  }

  // "45 %, about 3 s left" once a tenth of a second has passed and some is done.
  during(fraction) {
    const elapsed = (performance.now() - this.t0) / 1000;
    if (!(fraction > 0.01) || elapsed < 0.1) return `${Math.round(fraction * 100)} %`;
    return `${Math.round(fraction * 100)} %, ${seconds((elapsed * (1 - fraction)) / fraction)} left`;
  }

  // The run finished: its speed is the next estimate's.
  done() {
    const elapsed = (performance.now() - this.t0) / 1000;
    if (this.steps > 0 && elapsed > 0.05) this.rate = this.steps / elapsed;
    return elapsed;
  }
}

// The panel's behaviour: Run, Compare schemes, Cancel, the charts and the
// export. `scenarioOf()` gives the calculator's scenario (SI); `onSettings`
// is called when a setting the permalink keeps has changed.
export class SimulationPanel {
  constructor(engine, pool, { scenarioOf, budgetOf, onSettings, svgs }) {
    this.engine = engine;
    this.scenarioOf = scenarioOf;
    this.budgetOf = budgetOf;
    this.svgs = svgs;
    this.runner = new Runner(pool);
    this.result = null;
    this.input = null;
    this.drawing = 0;
    this.timing = new Timing();
    buildPanel($('sim-panel'), engine.schemePresets(0.63));
    // Each chart's time zoom; a zoom redraws that chart alone.
    this.zooms = new Map(['position', 'velocity'].map((q) => [q, new TimeZoom($(`sim-chart-${q}`), `simulated ${q} chart`, () => this.drawOne(q))]));
    $('sim-scheme-preset').addEventListener('change', () => {
      this.schemeNote('');
      this.fillScheme();
    });
    this.fillScheme();
    this.showModel();
    $('sim-panel').addEventListener('input', onSettings);
    $('sim-panel').addEventListener('change', onSettings);
    // The estimate once typing pauses (it parses and checks the whole input).
    const estimateSoon = () => {
      clearTimeout(this.estimateTimer);
      this.estimateTimer = setTimeout(() => this.estimate(), 150);
    };
    $('sim-panel').addEventListener('input', estimateSoon);
    $('sim-panel').addEventListener('change', estimateSoon);
    $('sim-export').addEventListener('click', () => this.input && download('rotmod-simulation.json', 'application/json', JSON.stringify(this.input, null, 2)));
    // `rotmod simulate --format csv` of what was run (the library writes it).
    $('sim-export-csv').addEventListener('click', () => this.csv(this.input, this.result?.single ?? this.result?.stats, null, 'rotmod-simulation.csv'));
    $('sim-compare-csv').addEventListener('click', () => this.compared && this.csv(this.compared.input, null, this.compared.rows, 'rotmod-comparison.csv'));
    for (const id of ['sim-refs', 'sim-log']) {
      $(id).addEventListener('change', () => {
        this.draw();
        onSettings();
      });
    }
    $('sim-axis').addEventListener('change', () => this.draw());
    $('sim-run').addEventListener('click', () => this.run());
    $('sim-compare').addEventListener('click', () => this.compare());
    $('sim-cancel').addEventListener('click', () => this.cancel());
  }

  // A note beside the scheme editor ('' hides it): why the scheme opened as a custom one.
  schemeNote(text) {
    $('sim-scheme-note').textContent = text;
    $('sim-scheme-note').hidden = text === '';
  }

  // The library's schemes at the calculator's ω (0.63 rad/s when it has none).
  schemes() {
    return this.engine.schemePresets(Number(this.scenarioOf().omega) || 0.63);
  }

  // The editor gets the chosen preset at the calculator's ω now; `filled`
  // remembers it, so an editor the user has not touched follows ω.
  fillScheme() {
    const s = this.schemes().find((x) => x.id === $('sim-scheme-preset').value);
    if (!s) return;
    $('sim-scheme').value = JSON.stringify(s.scheme);
    this.filled = $('sim-scheme').value;
  }

  // The calculator changed: a preset scheme still as filled follows its ω
  // (a scheme edited by hand, or read from a link, stays as it is), and the
  // panel shows the navigation model's settings.
  follow() {
    if (this.filled !== undefined && $('sim-scheme').value === this.filled) this.fillScheme();
    this.showModel();
    this.estimate();
  }

  // Whether the calculator's navigation model is the INS model.
  ins() {
    return 'ins' in this.scenarioOf();
  }

  // The settings and chart choices of the navigation model chosen.
  showModel() {
    const ins = this.ins();
    if (ins === this.shownIns) return;
    this.shownIns = ins;
    showModel(ins);
    const axis = $('sim-axis');
    const keep = axis.value;
    axis.replaceChildren(...(ins ? [['0', 'north'], ['1', 'east']] : [['0', 'x'], ['2', 'z'], ['1', 'y']]).map(([v, t]) => el('option', { value: v }, t)));
    if ([...axis.options].some((o) => o.value === keep)) axis.value = keep;
    $('sim-chart-velocity').setAttribute('aria-label', ins ? 'Simulated heading error over time' : 'Simulated velocity error over time');
    $('sim-refs-what').textContent = ins ? 'the exact INS response' : 'closed form';
  }

  // The input a run or comparison of the panel's settings takes: the
  // calculator's scenario (with `ins` for the INS model) and `simulation`.
  inputOf(extra = {}) {
    const scenario = this.scenarioOf();
    return { ...scenario, simulation: { ...simulationOf('ins' in scenario), ...extra } };
  }

  csv(input, result, rows, name) {
    if (!input) return;
    try {
      download(name, 'text/csv', this.engine.simulationCsv(input, result ?? null, rows ?? null));
    } catch (e) {
      $('sim-status').textContent = errorText(e);
    }
  }

  // Workers a run of `input` uses (the runner's rule).
  workersFor(input) {
    return input.simulation.runs > 1 ? this.runner.cores() : 1;
  }

  // The time the settings would take, before Run: the library's count of
  // steps at this page's measured speed (a guess until a run has finished).
  estimate() {
    const out = $('sim-estimate');
    try {
      const input = this.inputOf({ compare: this.schemes().map((s) => s.scheme) });
      const work = this.engine.simulationWork(input);
      const guess = this.timing.rate === null ? ' (a first guess)' : '';
      out.textContent = `Run: ${seconds(this.timing.estimate(work.run, this.workersFor(input)))}${guess}; Compare schemes: ${seconds(this.timing.estimate(work.compare, 1))}.`;
      out.dataset.run = String(work.run);
    } catch {
      out.textContent = '';
    }
  }

  busy(running) {
    $('sim-run').disabled = running;
    $('sim-compare').disabled = running;
    $('sim-cancel').disabled = !running;
  }

  // One chart a task, each after a frame (as the calculator's); a newer
  // call supersedes an older one still drawing.
  async draw() {
    if (!this.result) return;
    const generation = ++this.drawing;
    for (const q of ['position', 'velocity']) {
      await afterFrame();
      if (generation !== this.drawing) return;
      this.drawOne(q);
    }
  }

  drawOne(q) {
    const canvas = $(`sim-chart-${q}`);
    const zoom = this.zooms.get(q);
    const { input, result } = this;
    if (!result) return;
    const common = { axis: Number($('sim-axis').value), log: $('sim-log').checked, beside: $('sim-refs').checked, window: zoom.window };
    // The INS model's charts: position (north or east) and heading.
    const what = 'ins' in input ? { shown: q === 'position' ? 'position' : 'heading' } : { quantity: q };
    const options = (scale) => ({ ...what, ...common, scale });
    const svgOptions = options(1);
    try {
      const dpr = fit(canvas);
      zoom.drawnWith(this.engine.drawSimulation(canvas, input, result, options(dpr)), dpr, input.duration);
      drawn(canvas);
      this.svgs.set(canvas.id, { svg: () => this.engine.simulationSvg(input, result, svgOptions, 1000, 500), draw: (c, scale) => this.engine.drawSimulation(c, input, result, options(scale)) });
    } catch (e) {
      $('sim-status').textContent = errorText(e);
    }
  }

  // Steps of `input`'s run or comparison, or 0 when the library refuses it
  // (the run then reports why).
  work(input, which) {
    try {
      return this.engine.simulationWork(input)[which];
    } catch {
      return 0;
    }
  }

  progress(f) {
    $('sim-progress').value = f;
    $('sim-status').textContent = `Running… ${this.timing.during(f)}`;
  }

  // A job estimated over a minute starts on the second press of its
  // button with the same settings; the first says how long it would take.
  confirmed(which, input, steps, workers) {
    const t = this.timing.estimate(steps, workers);
    const key = `${which} ${JSON.stringify(input)}`;
    if (t <= LONG_JOB_S || this.asked === key) {
      this.asked = null;
      return true;
    }
    this.asked = key;
    const button = which === 'run' ? 'Run' : 'Compare schemes';
    $('sim-status').textContent = `This takes ${seconds(t)} (${(steps / 1e6).toPrecision(3)} M steps): press ${button} again to start.`;
    return false;
  }

  async run() {
    const input = this.inputOf();
    const steps = this.work(input, 'run');
    if (!this.confirmed('run', input, steps, this.workersFor(input))) return;
    this.busy(true);
    $('sim-progress').value = 0;
    $('sim-status').textContent = steps ? `Running… ${seconds(this.timing.estimate(steps, this.workersFor(input)))}` : 'Running…';
    this.timing.start(steps);
    try {
      const result = await this.runner.run(input, (f) => this.progress(f));
      const elapsed = this.timing.done();
      this.estimate();
      [this.result, this.input] = [result, input];
      for (const z of this.zooms.values()) z.forget();
      // The closed form beside the run: at the scheme's rate when it turns
      // continuously, else at the calculator's ω; and the fixed platform.
      const { simulation: sim, ...scenario } = input;
      const omega = sim.rotation.kind === 'continuous' ? sim.rotation.rate : scenario.omega;
      $('sim-progress').value = 1;
      $('sim-status').textContent = `Done in ${elapsed.toFixed(1)} s.`;
      const runs = result.single ? 'one run' : `${sim.runs} runs (mean ± σ)`;
      const name = `${schemeWords(sim.rotation)}, ${runs}`;
      if ('ins' in scenario) {
        // The exact INS response at T beside it (one matrix exponential each).
        const at = this.engine.insAt({ ...scenario, omega }, scenario.duration);
        renderInsSimTable($('sim-table'), result, { omega, at, scheme: this.engine.insSchemeExact(input) }, name);
      } else {
        renderSimTable($('sim-table'), result, { omega, prediction: this.engine.predict({ ...scenario, omega }) }, name);
      }
      showWarnings($('sim-warnings'), (result.single ?? result.stats).warnings ?? []);
      $('sim-out').hidden = false;
      this.draw();
      count('simulated');
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      this.busy(false);
    }
  }

  // Every preset scheme beside the editor's, on the same sensor and noise:
  // one run each, or the Runs given each (a Monte Carlo per scheme, its
  // spread shown). The comparison shown stays until a new one finishes.
  async compare() {
    const schemes = this.schemes();
    const input = this.inputOf({ compare: schemes.map((s) => s.scheme) });
    const steps = this.work(input, 'compare');
    if (!this.confirmed('compare', input, steps, 1)) return;
    this.busy(true);
    const shown = !$('sim-compare-out').hidden;
    const previous = shown ? ' (the comparison below is the previous one)' : '';
    $('sim-status').textContent = `Comparing…${previous}`;
    const timing = new Timing();
    timing.rate = this.timing.rate;
    timing.start(steps);
    try {
      const rows = await this.runner.compare(input, (f) => {
        $('sim-progress').value = f;
        $('sim-status').textContent = `Comparing… ${timing.during(f)}${previous}`;
      });
      this.compared = { input, rows };
      const names = ['Your scheme (editor)', ...schemes.map((s) => s.label)];
      if ('ins' in input) renderInsCompareTable($('sim-compare-table'), rows, names);
      else renderCompareTable($('sim-compare-table'), rows, names);
      $('sim-compare-summary').textContent = compareSummary(rows, names);
      showWarnings($('sim-compare-warnings'), rows.flatMap((r, i) => (r.warnings ?? []).map((w) => `${names[i]}: ${w}`)));
      $('sim-compare-out').hidden = false;
      const budget = this.budgetOf();
      const opts = (scale) => ({ labels: ['Your scheme', ...schemes.map((s) => s.label)], budget, scale });
      const canvas = $('sim-compare-chart');
      this.engine.drawSchemes(canvas, rows, opts(fit(canvas)));
      drawn(canvas);
      this.svgs.set('sim-compare-chart', { svg: () => this.engine.schemesSvg(rows, opts(1), 1000, 500), draw: (c, scale) => this.engine.drawSchemes(c, rows, opts(scale)) });
      $('sim-status').textContent = 'Comparison done.';
      $('sim-progress').value = 1;
    } catch (e) {
      if ($('sim-status').textContent !== 'Cancelled.') $('sim-status').textContent = errorText(e);
    } finally {
      this.busy(false);
    }
  }

  cancel() {
    $('sim-status').textContent = 'Cancelled.';
    $('sim-progress').value = 0;
    this.runner.cancel();
    this.busy(false);
  }
}
