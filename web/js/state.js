// The page's state: what the user typed (in their units), the defaults, the
// scenario in SI for the library, and the permalink (the URL hash).

import { parseNumber, siOf, numberError, unitError, useUnits, useTimeUnits, useAngleUnits } from './units.js';
import { SIZING_KEYS, defaultSizing, sizingToLink, sizingFromLink } from './sizing/settings.js';
import { SIM_KEYS, simToLink, simFromLink } from './simulation/link.js';

// Every input: its key in the state and the link, its unit group, and where
// it goes in the library's scenario JSON (path), so an error path finds its
// field. Its kind of quantity and allowed range are the library's, bound at
// boot (`useLimits`).
/** @typedef {{key: string, group: string, path: string, label: string, initial?: boolean, kind?: string, allowed?: string}} Field */
/** @type {Field[]} */
export const FIELDS = [
  ...['x', 'y', 'z'].map((a, i) => ({ key: `bias_${a}`, group: 'bias', path: `bias[${i}]`, label: `Bias ${a}` })),
  ...['x', 'y', 'z'].map((a, i) => ({ key: `sf_${a}`, group: 'sf', path: `scale_factor[${i}]`, label: `Scale factor ${a}` })),
  ...['xy', 'xz', 'yx', 'yz', 'zx', 'zy'].map((p) => ({ key: `mis_${p}`, group: 'mis', path: `misalignment.${p}`, label: `Non-orthogonality ${p}` })),
  { key: 'dphi', group: 'dphi', path: 'angle_error', label: 'Angle-sensor error Δφ' },
  { key: 'omega', group: 'omega', path: 'omega', label: 'Rotation rate ω' },
  { key: 'T', group: 'T', path: 'duration', label: 'Duration T' },
  ...['x', 'y', 'z'].map((a, i) => ({ key: `A_${a}`, group: 'A', path: `specific_force[${i}]`, label: `Specific force ${a}` })),
];

const MIS = ['xy', 'xz', 'yx', 'yz', 'zx', 'zy'];
const NED = [['n', 'north'], ['e', 'east'], ['d', 'down']];

// The INS model's inputs (docs/ins.md), as FIELDS; `initial` ones are sent
// only when the initial errors are given rather than left by an alignment.
/** @type {Field[]} */
export const INS_FIELDS = [
  { key: 'lat', group: 'lat', path: 'ins.latitude', label: 'Latitude L' },
  { key: 'heading', group: 'heading', path: 'ins.heading', label: 'Heading ψ' },
  ...['x', 'y', 'z'].map((a, i) => ({ key: `gb_${a}`, group: 'gb', path: `ins.gyro.bias[${i}]`, label: `Gyro bias ${a}` })),
  ...['x', 'y', 'z'].map((a, i) => ({ key: `gsf_${a}`, group: 'gsf', path: `ins.gyro.scale_factor[${i}]`, label: `Gyro scale factor ${a}` })),
  ...MIS.map((p) => ({ key: `gmis_${p}`, group: 'gmis', path: `ins.gyro.misalignment.${p}`, label: `Gyro non-orthogonality ${p}` })),
  ...NED.map(([k, n], i) => ({ key: `att_${k}`, group: 'att', path: `ins.initial.attitude[${i}]`, label: `Initial attitude error ${n}`, initial: true })),
  ...NED.slice(0, 2).map(([k, n], i) => ({ key: `vel_${k}`, group: 'vel', path: `ins.initial.velocity[${i}]`, label: `Initial velocity error ${n}`, initial: true })),
  ...NED.slice(0, 2).map(([k, n], i) => ({ key: `pos_${k}`, group: 'pos', path: `ins.initial.position[${i}]`, label: `Initial position error ${n}`, initial: true })),
  { key: 'earth', group: 'earth', path: 'ins.earth_rate', label: 'Earth rate Ω' },
  { key: 'radius', group: 'radius', path: 'ins.radius', label: 'Earth radius R' },
];

// Every input of both models.
export const ALL_FIELDS = [...FIELDS, ...INS_FIELDS];

// Unit selectors, one per group, with the kind they choose from (their
// fields', bound by `useLimits`).
/** @type {Record<string, string>} */
export const GROUPS = {};
/** @type {Record<string, string>} */
export const INS_GROUPS = {};
/** @type {Record<string, string>} */
export const ALL_GROUPS = {};

// The library's entry of `path` in its table of limits (`limits()`): by the
// path itself, an array's `[]` or a map's `.*`.
function limitOf(table, path) {
  return table.find((l) => l.path === path)
    ?? table.find((l) => l.path === path.replace(/\[\d+\]$/, '[]'))
    ?? table.find((l) => l.path === path.replace(/\.[a-z]+$/, '.*'));
}

// Binds every field to the library's table of limits: its kind of quantity
// (the units it offers) and its allowed range in the library's words. A
// field the table lacks is the page's defect, and stops the boot.
export function useLimits(table) {
  /** @type {[Field[], Record<string, string>][]} */
  const lists = [[FIELDS, GROUPS], [INS_FIELDS, INS_GROUPS]];
  for (const [fields, groups] of lists) {
    for (const f of fields) {
      const l = limitOf(table, f.path);
      if (!l?.quantity) throw new Error(`the library's table of limits lacks ${f.path}`);
      f.kind = l.quantity;
      f.allowed = l.allowed;
      if (groups[f.group] && groups[f.group] !== f.kind) throw new Error(`${f.path} is not of its group's kind`);
      groups[f.group] = f.kind;
      ALL_GROUPS[f.group] = f.kind;
    }
  }
}

// What the page takes from the library at boot: its unit table, its
// display rules for times and attitude errors, and each field's kind and
// allowed range.
export function useLibrary(engine) {
  useUnits(engine.units());
  useTimeUnits(engine.timeUnits());
  useAngleUnits(engine.angleUnits());
  useLimits(engine.limits());
}

export const MODELS = ['complete', 'paper17'];

// The navigation model: the paper's open loop, or the INS with its Schuler loop.
export const NAVS = ['open', 'ins'];
// How the INS starts: alignments (ins.initial.alignment), or errors as given.
export const INITIALS = ['none', 'static', 'rotating', 'given'];

function insDefaults() {
  const values = Object.fromEntries(INS_FIELDS.map((f) => [f.key, '0']));
  Object.assign(values, { lat: '50', earth: '7.292115e-5', radius: '6371' });
  const units = { lat: 'deg', heading: 'deg', gb: 'deg/h', gsf: 'ppm', gmis: 'arcsec', att: 'arcsec', vel: 'm/s', pos: 'm', earth: 'rad/s', radius: 'km' };
  return { values, units };
}

// The paper's Table 2 in the units an engineer would type it in.
export function defaultState() {
  const ins = insDefaults();
  return {
    values: {
      bias_x: '0.023', bias_y: '0', bias_z: '0.013',
      sf_x: '0', sf_y: '0', sf_z: '0',
      mis_xy: '0', mis_xz: '0', mis_yx: '0', mis_yz: '0', mis_zx: '0', mis_zy: '0',
      dphi: '0', omega: '0.63', T: '90', A_x: '0', A_y: '1', A_z: '0',
      ...ins.values,
    },
    units: { bias: 'm/s2', sf: 'ppm', mis: 'arcsec', dphi: 'arcsec', omega: 'rad/s', T: 'min', A: 'g', ...ins.units },
    model: 'complete',
    nav: 'open',
    initial: 'none',
    // The INS calculator's rotating platform: 'continuous' at ω, a scheme
    // preset's id, or 'editor' (the simulation panel's scheme as edited).
    scheme: 'continuous',
    log: false,
    preset: 'paper-table2',
    sizing: defaultSizing(),
    // The simulation panel's entries (simulation/link.js), once the panel exists.
    sim: null,
  };
}

// Sets `obj` at a scenario path (`bias[1]`, `ins.gyro.misalignment.xy`),
// making the objects and arrays on the way.
function setPath(obj, path, value) {
  const parts = [...path.matchAll(/(\w+)|\[(\d+)\]/g)].map((m) => (m[1] !== undefined ? m[1] : Number(m[2])));
  let o = obj;
  parts.forEach((k, i) => {
    if (i === parts.length - 1) {
      o[k] = value;
    } else {
      if (o[k] === undefined) o[k] = typeof parts[i + 1] === 'number' ? [] : {};
      o = o[k];
    }
  });
}

// A field's value for the library (SI). A field that is not a number goes
// in as the text itself, so the library's own message names it.
function put(target, state, f) {
  const raw = state.values[f.key];
  const n = parseNumber(raw);
  setPath(target, f.path, Number.isFinite(n) ? siOf(f.key, raw, f.kind, state.units[f.group]) : String(raw));
}

// The open-loop scenario for the library (SI): what every panel computes on.
export function scenarioOf(state) {
  const s = { model: state.model };
  for (const f of FIELDS) put(s, state, f);
  return s;
}

// The scenario with its `ins` settings (the INS model's prediction).
export function insScenarioOf(state) {
  const s = scenarioOf(state);
  for (const f of INS_FIELDS) if (!f.initial || state.initial === 'given') put(s, state, f);
  if (state.initial !== 'given') s.ins.initial = { alignment: state.initial };
  return s;
}

// The INS calculator's input: the INS scenario and, unless the rotating
// platform is continuous rotation at ω, its scheme under
// `simulation.rotation` (a preset by name, resolved at ω by the library,
// or the simulation panel's editor as typed). {input} or, when the
// editor's text is not JSON, {error}.
export function calculationOf(state) {
  const input = insScenarioOf(state);
  if (state.scheme === 'continuous') return { input };
  if (state.scheme !== 'editor') return { input: { ...input, simulation: { rotation: { preset: state.scheme } } } };
  const text = state.sim?.sim_scheme ?? '';
  try {
    return { input: { ...input, simulation: { rotation: JSON.parse(text) } } };
  } catch {
    return { error: 'simulation.rotation: the simulation panel’s scheme editor does not hold a scheme (it is not JSON); fix it there, or choose another rotating platform' };
  }
}

// The rotating platforms the calculator offers beside continuous rotation
// and the editor's scheme: every scheme preset but the fixed platform and
// continuous rotation, which it always shows.
export function platformChoices(schemeIds) {
  return ['continuous', ...schemeIds.filter((id) => id !== 'fixed' && id !== 'continuous'), 'editor'];
}

// --- permalink -------------------------------------------------------------

// Version 2 added the navigation model and the INS inputs; a version 1
// link still reads, with the open-loop model and the INS defaults.
const LINK_VERSION = '2';

export function toLink(state) {
  const p = new URLSearchParams();
  p.set('v', LINK_VERSION);
  for (const f of ALL_FIELDS) p.set(f.key, state.values[f.key]);
  for (const [g, u] of Object.entries(state.units)) p.set(`${g}_u`, u);
  p.set('model', state.model);
  p.set('nav', state.nav);
  p.set('initial', state.initial);
  if (state.log) p.set('log', '1');
  // Absent for continuous rotation, so links from before the choice read as made.
  if (state.scheme !== 'continuous') p.set('c_scheme', state.scheme);
  // The sensor preset, while its figures are unchanged (an edit clears it).
  if (state.preset) p.set('preset', state.preset);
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
  const version = p.get('v');
  if (version !== '1' && version !== LINK_VERSION) return { error: 'missing or unknown link version' };
  const fields = version === '1' ? FIELDS : ALL_FIELDS;
  const groups = version === '1' ? GROUPS : ALL_GROUPS;
  const known = new Set(['v', 'model', 'log', 'embed', 'preset', ...fields.map((f) => f.key), ...Object.keys(groups).map((g) => `${g}_u`), ...Object.values(SIZING_KEYS), ...SIM_KEYS]);
  if (version !== '1') ['nav', 'initial', 'c_scheme'].forEach((k) => known.add(k));
  for (const key of p.keys()) {
    if (!known.has(key)) return { error: `unknown entry “${key.slice(0, 40)}”` };
  }
  for (const f of fields) {
    const raw = p.get(f.key);
    if (raw === null) return { error: `missing ${f.label}` };
    const bad = numberError(f.label, raw);
    if (bad) return { error: bad };
    state.values[f.key] = raw.trim();
  }
  for (const [g, kind] of Object.entries(groups)) {
    const u = p.get(`${g}_u`);
    const bad = unitError(g, kind, u);
    if (bad) return { error: bad };
    state.units[g] = u;
  }
  const model = p.get('model');
  if (!MODELS.includes(model)) return { error: 'unknown model' };
  state.model = model;
  if (version !== '1') {
    const nav = p.get('nav');
    if (!NAVS.includes(nav)) return { error: 'unknown navigation model' };
    state.nav = nav;
    const initial = p.get('initial');
    if (!INITIALS.includes(initial)) return { error: 'unknown initial-error choice' };
    state.initial = initial;
  }
  state.log = p.get('log') === '1';
  return { state, params: p };
}

// Reads a whole permalink into the page's one state: the calculator's
// entries, the sizing budgets and the simulation settings, checked against
// the library's catalogue (`presets`: the sensor presets' ids, `schemes`:
// the scheme presets', `retired`: the schemes no longer offered). Pure: no
// DOM. {state, errors, note}: state null for an empty link or an unreadable
// calculator part (the defaults then); each error names what was left at
// its default; note, what a retired scheme became.
export function readLink(hash, catalog) {
  const link = fromLink(hash);
  if (link.error) return { state: null, errors: [`${link.error}; showing the defaults`], note: null };
  if (!link.state) return { state: null, errors: [], note: null };
  const { state, params } = link;
  const errors = [];
  // The preset named, when the library has it; the caller checks that
  // the figures are still its own.
  const preset = params.get('preset');
  if (preset !== null && catalog.presets.includes(preset)) state.preset = preset;
  else if (preset !== null) errors.push('an unknown sensor preset; the figures are shown as your own values');
  // The calculator's rotating platform; absent, continuous rotation.
  const platform = params.get('c_scheme');
  if (platform !== null && platformChoices(catalog.schemes).includes(platform)) state.scheme = platform;
  else if (platform !== null) errors.push('an unknown rotating platform for the calculator; showing continuous rotation');
  const sz = sizingFromLink(params, catalog.presets, catalog.schemes);
  if (sz.error) errors.push(`${sz.error}; showing the default budget`);
  else state.sizing = sz.sizing;
  const sim = simFromLink(params, catalog.schemes, catalog.retired);
  if (sim.error) errors.push(`${sim.error}; showing the default simulation settings`);
  else state.sim = sim.sim;
  return { state, errors, note: sim.note ?? null };
}
