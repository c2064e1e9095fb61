// The simulation panel's settings: the noise figures in datasheet units
// (per axis, the gyros' with the INS model), the scheme editor, and the
// `simulation` object (SI) they make.

import { $, el, numberField } from '../dom.js';
import { parseNumber, siOf } from '../units.js';

// The scheme choice that leaves the editor's text as it is.
export const CUSTOM = 'custom';

export const NOISE_FIELDS = [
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
export const GYRO_FIELDS = [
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
  return kind ? siOf(id, raw, kind, $(`${id}-unit`).value) : n;
}

// A noise field as the datasheet writes it: the typed figure and its
// unit's id ("0.05 mg"), which the library reads (its `units` table).
const figure = (id) => `${$(id).value.trim()} ${$(`${id}-unit`).value}`;

// The `simulation` object from the panel: the noise as the datasheet
// states it (the library makes the Gauss–Markov processes of the floors),
// the rest in SI. With `ins` (the INS model) it adds the gyros' noise and
// has no axis tilt.
export function simulationOf(ins = false) {
  const is = $('sim-bi-kind').value === 'ieee' ? 'ieee_b' : 'floor';
  const datasheet = {
    vrw: figure('sim-vrw'),
    bias_instability: figure('sim-bi'),
    bias_instability_tau: figure('sim-bi-tau'),
    bias_instability_is: is,
    bias_random_walk: figure('sim-brw'),
  };
  if (ins) {
    datasheet.gyro = {
      arw: figure('sim-arw'),
      bias_instability: figure('sim-gbi'),
      bias_instability_tau: figure('sim-gbi-tau'),
      bias_instability_is: is,
      rate_random_walk: figure('sim-rrw'),
    };
  }
  let rotation;
  try {
    rotation = JSON.parse($('sim-scheme').value);
  } catch {
    rotation = $('sim-scheme').value;
  }
  return {
    sample_rate: read('sim-rate'),
    rotation,
    noise: { datasheet },
    tilt: ins ? [0, 0] : [read('sim-tilt-x', 'angle'), read('sim-tilt-z', 'angle')],
    seed: read('sim-seed'),
    runs: read('sim-runs'),
    points: read('sim-points'),
    method: $('sim-method').value,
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
  const method = el('div', { class: 'cell' });
  method.append(el('label', { for: 'sim-method' }, 'Monte Carlo runs drawn'));
  const methods = el('select', { id: 'sim-method', 'aria-describedby': 'sim-method-help' });
  methods.append(el('option', { value: 'grid' }, 'exactly at the output times'));
  methods.append(el('option', { value: 'samples' }, 'sample by sample'));
  method.append(methods);
  method.append(el('p', { class: 'help', id: 'sim-method-help' }, 'The errors are linear in the noise, so each run can be drawn from the noise’s exact law between the output times: the same statistics there, far faster. Sample by sample integrates every run at the sensor rate (its peaks between the output times too).'));
  grid.append(method);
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
  // The presets the comparison runs beside the editor's scheme: all by
  // default; fewer take less time.
  const compared = el('fieldset', { id: 'sim-compared' });
  compared.append(el('legend', {}, 'Compare schemes: the presets run beside yours'));
  for (const s of schemes) {
    const box = el('input', { type: 'checkbox', id: `sim-cmp-${s.id}`, value: s.id });
    /** @type {HTMLInputElement} */ (box).checked = true;
    compared.append(el('label', { for: `sim-cmp-${s.id}` }, box, ` ${s.label}`));
  }
  root.append(compared);
}

// The ids of the presets the comparison runs, in the presets' order.
export function comparedIds() {
  return [.../** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('#sim-compared input:checked'))].map((c) => c.value);
}

// Checks the presets among `ids` (all of them for null) and no others.
export function setCompared(ids) {
  for (const c of /** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('#sim-compared input'))) c.checked = ids === null || ids.includes(c.value);
}

// Shows the settings the navigation model uses: the gyros' noise with the
// INS model, the axis tilt with the open loop's; `ins` says which.
export function showModel(ins) {
  for (const cell of /** @type {NodeListOf<HTMLElement>} */ (document.querySelectorAll('#sim-panel [data-model]'))) cell.hidden = cell.dataset.model !== (ins ? 'ins' : 'open');
}
