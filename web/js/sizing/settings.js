// The "Size it" panel's settings: the budgets in the user's units, the
// scheme and the signs, in the permalink and as the library's requirement.

import { $, el, numberField } from '../dom.js';
import { parseNumber, siOf, numberError, unitError } from '../units.js';

// The panel's settings, as kept in the permalink (typed text and unit ids).
export function defaultSizing() {
  return { p: '500', pu: 'm', v: '', vu: 'm/s', cap: '60', capu: 'rpm', cmp: [ENTERED, 'stim300', 'adis16488'], signs: 'worst', scheme: CONTINUOUS, stat: 'peak' };
}

// The comparison's id for the sensor in the form.
export const ENTERED = 'entered';

export const SIZING_KEYS = { p: 'sz_p', pu: 'sz_pu', v: 'sz_v', vu: 'sz_vu', cap: 'sz_cap', capu: 'sz_capu', cmp: 'sz_cmp', signs: 'sz_signs', scheme: 'sz_scheme', stat: 'sz_stat' };

// The scheme the INS sizing answers for by default: the library's own
// (continuous rotation at the calculator's ω), sent as no scheme at all.
export const CONTINUOUS = 'continuous';

// How the INS sizing takes the figures' signs (the library's `requirement.signs`).
const SIGNS = {
  worst: 'the worst case (datasheet ± tolerances)',
  as_entered: 'as entered (a calibrated unit)',
  sigma: '1σ random constants (judged on CEP50 or R95)',
};

// What the INS sizing's budgets hold with noise (the library's
// `requirement.statistic`); the peak takes the fixed errors alone.
export const STATISTICS = {
  peak: 'the peak of the fixed errors (no noise)',
  cep50: 'CEP50, fixed errors and the simulation panel’s noise',
  r95: 'R95, fixed errors and the simulation panel’s noise',
};

const UNIT_KIND = { pu: 'distance', vu: 'speed', capu: 'rate' };

// Reads the sizing entries of a link strictly; absent entries keep the defaults.
export function sizingFromLink(p, presetIds, schemeIds = []) {
  const s = defaultSizing();
  for (const [k, key] of Object.entries(SIZING_KEYS)) {
    const raw = p.get(key);
    if (raw === null) continue;
    if (k === 'cmp') {
      const ids = raw === '' ? [] : raw.split(',');
      if (ids.length > 4 || ids.some((id) => id !== ENTERED && !presetIds.includes(id))) return { error: 'unknown preset in the comparison' };
      s.cmp = ids;
    } else if (k === 'signs') {
      if (!(raw in SIGNS)) return { error: 'unknown sz_signs' };
      s.signs = raw;
    } else if (k === 'stat') {
      if (!(raw in STATISTICS)) return { error: 'unknown sz_stat' };
      s.stat = raw;
    } else if (k === 'scheme') {
      if (!schemeIds.includes(raw)) return { error: 'unknown sz_scheme' };
      s.scheme = raw;
    } else if (UNIT_KIND[k]) {
      const bad = unitError(key, UNIT_KIND[k], raw);
      if (bad) return { error: bad };
      s[k] = raw;
    } else {
      const bad = raw.trim() === '' ? null : numberError(key, raw);
      if (bad) return { error: bad };
      s[k] = raw.trim();
    }
  }
  return { sizing: s };
}

export function sizingToLink(s, params) {
  for (const [k, key] of Object.entries(SIZING_KEYS)) params.set(key, k === 'cmp' ? s.cmp.join(',') : s[k]);
}

export function buildSizePanel(root, presets, sizing, schemes) {
  root.append(numberField('size-p', 'Position budget over the mission', sizing.p, 'distance', sizing.pu, 'The largest horizontal position error allowed at any time in [0, T]; empty for none.'));
  root.append(numberField('size-v', 'Velocity budget over the mission', sizing.v, 'speed', sizing.vu, 'The largest horizontal velocity error allowed at any time in [0, T]; empty for none.'));
  root.append(numberField('size-cap', 'Highest rate considered', sizing.cap, 'rate', sizing.capu, 'The fastest your turntable can turn: the rate answers stay at or below it.'));
  const cell = el('div', { class: 'cell', id: 'size-signs-cell' });
  cell.append(el('label', { for: 'size-signs' }, 'Figures’ signs (INS model)'));
  const select = el('select', { id: 'size-signs', 'aria-describedby': 'size-signs-help' });
  for (const [id, words] of Object.entries(SIGNS)) select.append(el('option', { value: id }, words));
  select.value = sizing.signs;
  cell.append(select, el('p', { class: 'help', id: 'size-signs-help' }, 'A datasheet’s ±5 °/h says nothing of the sign: the worst case judges every figure at its worse sign. A navigation-grade datasheet’s 1σ figures are random constants: each bias, scale factor and non-orthogonality then joins the noise in CEP50 or R95. The open-loop sizing takes them as entered.'));
  root.append(cell);
  const st = el('div', { class: 'cell', id: 'size-stat-cell' });
  st.append(el('label', { for: 'size-stat' }, 'Budget judged on (INS model)'));
  const stat = el('select', { id: 'size-stat', 'aria-describedby': 'size-stat-help' });
  for (const [id, words] of Object.entries(STATISTICS)) stat.append(el('option', { value: id }, words));
  stat.value = sizing.stat;
  st.append(stat, el('p', { class: 'help', id: 'size-stat-help' }, 'With noise figures in the simulation panel, the budget may hold a radius of the horizontal error instead: CEP50 holds it half the time, R95 95 % of the time, at every output time of the mission.'));
  root.append(st);
  const sc = el('div', { class: 'cell', id: 'size-scheme-cell' });
  sc.append(el('label', { for: 'size-scheme' }, 'Scheme sized (INS model)'));
  const pick = el('select', { id: 'size-scheme', 'aria-describedby': 'size-scheme-help' });
  for (const p of schemes) pick.append(el('option', { value: p.id }, p.label));
  pick.value = sizing.scheme;
  sc.append(pick, el('p', { class: 'help', id: 'size-scheme-help' }, 'The answers above are for this scheme; the table below sets every scheme against the budget. The open-loop sizing answers for continuous rotation.'));
  root.append(sc);
  const box = $('size-compare');
  for (const p of [{ id: ENTERED, name: 'Your sensor, as entered above' }, ...presets]) {
    const id = `size-cmp-${p.id}`;
    const label = el('label', { for: id });
    const cb = el('input', { type: 'checkbox', id, value: p.id });
    cb.checked = sizing.cmp.includes(p.id);
    label.append(cb, document.createTextNode(` ${p.name}`));
    box.append(label);
  }
}

export function readSizing() {
  return {
    p: $('size-p').value.trim(), pu: $('size-p-unit').value,
    v: $('size-v').value.trim(), vu: $('size-v-unit').value,
    cap: $('size-cap').value.trim(), capu: $('size-cap-unit').value,
    cmp: [.../** @type {NodeListOf<HTMLInputElement>} */ (document.querySelectorAll('#size-compare input:checked'))].map((c) => c.value),
    signs: $('size-signs').value,
    scheme: $('size-scheme').value,
    stat: $('size-stat').value,
  };
}

// The `simulation` member that names the scheme sized, none for the default.
export function schemeMember(id) {
  return id === CONTINUOUS ? {} : { simulation: { rotation: { preset: id } } };
}

// The budget fields' ids by the requirement's key.
const FIELD_IDS = { position: 'size-p', velocity: 'size-v', max_rate: 'size-cap' };

// The requirement (SI) for the library; a typed non-number goes in as text
// so the library's message names the field. The signs go to the INS model
// only (`ins`): the open-loop sizing takes them as entered.
export function requirementOf(s, ins = false) {
  const req = {};
  const put = (key, raw, kind, unit) => {
    if (raw === '') return;
    const n = parseNumber(raw);
    req[key] = Number.isFinite(n) ? siOf(FIELD_IDS[key], raw, kind, unit) : raw;
  };
  put('position', s.p, 'distance', s.pu);
  put('velocity', s.v, 'speed', s.vu);
  put('max_rate', s.cap, 'rate', s.capu);
  // With the figures as 1σ constants the comparison and the schemes'
  // table, which judge signed figures, take them as ± tolerances.
  if (ins && s.signs) req.signs = s.signs === 'sigma' ? 'worst' : s.signs;
  return req;
}

// Whether a datasheet noise object (the simulation panel's) has any
// figure other than zero.
export function hasNoise(datasheet) {
  const figures = [datasheet.vrw, datasheet.bias_instability, datasheet.bias_random_walk,
    ...(datasheet.gyro ? [datasheet.gyro.arw, datasheet.gyro.bias_instability, datasheet.gyro.rate_random_walk] : [])];
  return figures.some((f) => {
    const n = parseNumber(String(f).trim().split(/\s+/)[0]);
    return !Number.isFinite(n) || n !== 0;
  });
}

// The position budget typed in the panel (m), or null without a usable one.
export function positionBudget() {
  const b = requirementOf(readSizing()).position;
  return typeof b === 'number' && b > 0 ? b : null;
}
