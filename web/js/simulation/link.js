// The simulation panel in the permalink: each setting as the link keeps
// it, read back strictly, and a sensor preset's noise figures set.

import { $, setFieldUnit } from '../dom.js';
import { UNITS, numberError, unitError } from '../units.js';
import { CUSTOM, NOISE_FIELDS, GYRO_FIELDS, comparedIds, setCompared } from './settings.js';

// Each field as the link keeps it: the typed text, and its unit where it
// has one (`kind`); a choice among presets, a scheme as JSON, or a field
// older links lack (`optional`).
/** @typedef {{id: string, key: string, kind?: string, choice?: boolean, json?: boolean, optional?: boolean}} LinkField */
/** @type {LinkField[]} */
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

// How the Monte Carlo draws its runs; optional: links made before the
// grid method ran sample by sample, and open so, to give their numbers.
const METHODS = ['grid', 'samples'];

export const SIM_KEYS = [...SIM_LINK.flatMap((f) => (f.kind ? [f.key, `${f.key}_u`] : [f.key])), ...SIM_SWITCHES.map((f) => f.key), 'sim_bi_kind', 'sim_method', 'sim_cmp'];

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
  out.sim_method = $('sim-method').value;
  out.sim_cmp = comparedIds().join(',');
  return out;
}

export function simToLink(settings, params) {
  for (const [k, v] of Object.entries(settings)) params.set(k, v);
}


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
  const method = params.get('sim_method') ?? 'samples';
  if (!METHODS.includes(method)) return { error: 'unknown sim_method' };
  sim.sim_method = method;
  // The presets compared; optional (older links compared them all). A
  // retired preset's id is passed over: the comparison no longer has it.
  const cmp = params.get('sim_cmp');
  if (cmp !== null) {
    const ids = cmp === '' ? [] : cmp.split(',');
    if (ids.some((id) => !schemeIds.includes(id) && !retired.some((r) => r.id === id))) return { error: 'unknown scheme in sim_cmp' };
    sim.sim_cmp = ids.filter((id) => schemeIds.includes(id)).join(',');
  }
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
  if (sim.sim_method) $('sim-method').value = sim.sim_method;
  setCompared(sim.sim_cmp === undefined ? null : sim.sim_cmp.split(',').filter(Boolean));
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
