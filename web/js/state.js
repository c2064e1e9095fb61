// The page's state: what the user typed (in their units), the defaults, the
// scenario in SI for the library, and the permalink (the URL hash).

import { parseNumber, toSI, numberError, unitError } from './units.js';
import { SIZING_KEYS, defaultSizing, sizingToLink } from './sizing/panel.js';
import { SIM_KEYS, simToLink } from './simulation/panel.js';

// Every input: its key in the state and the link, kind of unit, and where it
// goes in the library's scenario JSON (path), so an error path finds its field.
export const FIELDS = [
  ...['x', 'y', 'z'].map((a, i) => ({ key: `bias_${a}`, group: 'bias', kind: 'acceleration', path: `bias[${i}]`, label: `Bias ${a}` })),
  ...['x', 'y', 'z'].map((a, i) => ({ key: `sf_${a}`, group: 'sf', kind: 'ratio', path: `scale_factor[${i}]`, label: `Scale factor ${a}` })),
  ...['xy', 'xz', 'yx', 'yz', 'zx', 'zy'].map((p) => ({ key: `mis_${p}`, group: 'mis', kind: 'angle', path: `misalignment.${p}`, label: `Non-orthogonality ${p}` })),
  { key: 'dphi', group: 'dphi', kind: 'angle', path: 'angle_error', label: 'Angle-sensor error Δφ' },
  { key: 'omega', group: 'omega', kind: 'rate', path: 'omega', label: 'Rotation rate ω' },
  { key: 'T', group: 'T', kind: 'time', path: 'duration', label: 'Duration T' },
  ...['x', 'y', 'z'].map((a, i) => ({ key: `A_${a}`, group: 'A', kind: 'acceleration', path: `specific_force[${i}]`, label: `Specific force ${a}` })),
];

// Unit selectors, one per group, with the kind they choose from.
export const GROUPS = { bias: 'acceleration', sf: 'ratio', mis: 'angle', dphi: 'angle', omega: 'rate', T: 'time', A: 'acceleration' };

export const MODELS = ['complete', 'paper17'];

// The paper's Table 2 in the units an engineer would type it in.
export function defaultState() {
  return {
    values: {
      bias_x: '0.023', bias_y: '0', bias_z: '0.013',
      sf_x: '0', sf_y: '0', sf_z: '0',
      mis_xy: '0', mis_xz: '0', mis_yx: '0', mis_yz: '0', mis_zx: '0', mis_zy: '0',
      dphi: '0', omega: '0.63', T: '90', A_x: '0', A_y: '1', A_z: '0',
    },
    units: { bias: 'm/s2', sf: 'ppm', mis: 'arcsec', dphi: 'arcsec', omega: 'rad/s', T: 'min', A: 'g' },
    model: 'complete',
    log: false,
    preset: 'paper-table2',
    sizing: defaultSizing(),
    // The simulation panel's entries (simulation/panel.js), once the panel exists.
    sim: null,
  };
}

function setPath(obj, path, value) {
  const m = /^(\w+)(?:\[(\d)\]|\.(\w+))?$/.exec(path);
  const [, head, index, sub] = m;
  if (index !== undefined) {
    obj[head] = obj[head] || [0, 0, 0];
    obj[head][Number(index)] = value;
  } else if (sub !== undefined) {
    obj[head] = obj[head] || {};
    obj[head][sub] = value;
  } else {
    obj[head] = value;
  }
}

// The scenario for the library (SI). A field that is not a number goes in
// as the text itself, so the library's own message names it.
export function scenarioOf(state) {
  const s = { model: state.model };
  for (const f of FIELDS) {
    const raw = state.values[f.key];
    const n = parseNumber(raw);
    setPath(s, f.path, Number.isFinite(n) ? toSI(f.kind, state.units[f.group], n) : String(raw));
  }
  return s;
}

// --- permalink -------------------------------------------------------------

const LINK_VERSION = '1';

export function toLink(state) {
  const p = new URLSearchParams();
  p.set('v', LINK_VERSION);
  for (const f of FIELDS) p.set(f.key, state.values[f.key]);
  for (const [g, u] of Object.entries(state.units)) p.set(`${g}_u`, u);
  p.set('model', state.model);
  if (state.log) p.set('log', '1');
  sizingToLink(state.sizing, p);
  if (state.sim) simToLink(state.sim, p);
  return p.toString();
}

// Reads a link strictly: every value a plain number, every unit and model
// from the lists above, nothing unknown. Returns {state, params} or {error};
// the caller reads the sizing entries from params (they need the presets),
// shows any error and the defaults. Nothing from the link is ever
// treated as markup.
export function fromLink(hash) {
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  if (text === '') return { state: null };
  const p = new URLSearchParams(text);
  const state = defaultState();
  state.preset = '';
  const known = new Set(['v', 'model', 'log', 'embed', ...FIELDS.map((f) => f.key), ...Object.keys(GROUPS).map((g) => `${g}_u`), ...Object.values(SIZING_KEYS), ...SIM_KEYS]);
  for (const key of p.keys()) {
    if (!known.has(key)) return { error: `unknown entry “${key.slice(0, 40)}”` };
  }
  if (p.get('v') !== LINK_VERSION) return { error: 'missing or unknown link version' };
  for (const f of FIELDS) {
    const raw = p.get(f.key);
    if (raw === null) return { error: `missing ${f.label}` };
    const bad = numberError(f.label, raw);
    if (bad) return { error: bad };
    state.values[f.key] = raw.trim();
  }
  for (const [g, kind] of Object.entries(GROUPS)) {
    const u = p.get(`${g}_u`);
    const bad = unitError(g, kind, u);
    if (bad) return { error: bad };
    state.units[g] = u;
  }
  const model = p.get('model');
  if (!MODELS.includes(model)) return { error: 'unknown model' };
  state.model = model;
  state.log = p.get('log') === '1';
  return { state, params: p };
}
