// The "Size it" panel: budgets in the user's units, the library's sizing
// answers in words, its charts and the sensor comparison. Every number
// comes from the WASM build; this module converts units and words.

import { parseNumber, toSI, fromSI, formatNumber, formatQuantity, numberError, unitError } from '../units.js';
import { $, el, numberField, fit, drawn, afterFrame, errorText, count, notice } from '../dom.js';
import { download } from '../export.js';
import { Runner } from '../runner.js';

const SOURCE_WORDS = {
  bias: 'bias',
  scale_factor: 'scale factor',
  misalignment: 'non-orthogonality',
  angle_error: 'the angle-sensor error',
};

// The panel's settings, as kept in the permalink (typed text and unit ids).
export function defaultSizing() {
  return { p: '500', pu: 'm', v: '', vu: 'm/s', cap: '60', capu: 'rpm', cmp: [ENTERED, 'stim300', 'adis16488'], signs: 'worst', scheme: CONTINUOUS };
}

// The comparison's id for the sensor in the form.
export const ENTERED = 'entered';

export const SIZING_KEYS = { p: 'sz_p', pu: 'sz_pu', v: 'sz_v', vu: 'sz_vu', cap: 'sz_cap', capu: 'sz_capu', cmp: 'sz_cmp', signs: 'sz_signs', scheme: 'sz_scheme' };

// The scheme the INS sizing answers for by default: the library's own
// (continuous rotation at the calculator's ω), sent as no scheme at all.
const CONTINUOUS = 'continuous';

// How the INS sizing takes the figures' signs (the library's `requirement.signs`).
const SIGNS = { worst: 'the worst case (datasheet ± tolerances)', as_entered: 'as entered (a calibrated unit)' };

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
  cell.append(select, el('p', { class: 'help', id: 'size-signs-help' }, 'A datasheet’s ±5 °/h says nothing of the sign: the worst case judges every figure at its worse sign. The open-loop sizing takes them as entered.'));
  root.append(cell);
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
    cmp: [...document.querySelectorAll('#size-compare input:checked')].map((c) => c.value),
    signs: $('size-signs').value,
    scheme: $('size-scheme').value,
  };
}

// The `simulation` member that names the scheme sized, none for the default.
export function schemeMember(id) {
  return id === CONTINUOUS ? {} : { simulation: { rotation: { preset: id } } };
}

// The requirement (SI) for the library; a typed non-number goes in as text
// so the library's message names the field. The signs go to the INS model
// only (`ins`): the open-loop sizing takes them as entered.
export function requirementOf(s, ins = false) {
  const req = {};
  const put = (key, raw, kind, unit) => {
    if (raw === '') return;
    const n = parseNumber(raw);
    req[key] = Number.isFinite(n) ? toSI(kind, unit, n) : raw;
  };
  put('position', s.p, 'distance', s.pu);
  put('velocity', s.v, 'speed', s.vu);
  put('max_rate', s.cap, 'rate', s.capu);
  if (ins && s.signs) req.signs = s.signs;
  return req;
}

// The position budget typed in the panel (m), or null without a usable one.
export function positionBudget() {
  const b = requirementOf(readSizing()).position;
  return typeof b === 'number' && b > 0 ? b : null;
}

function q(quantity, si) {
  const f = formatQuantity(quantity, si);
  return `${f.text} ${f.unit}`;
}

function rateWords(w) {
  const rpm = fromSI('rate', 'rpm', Math.abs(w));
  const deg = fromSI('rate', 'deg/s', Math.abs(w));
  return `${formatNumber(Math.abs(w), 3)} rad/s (${formatNumber(rpm, 3)} rpm, ${formatNumber(deg, 3)} °/s)`;
}

function timeWords(t) {
  if (t === null) return null;
  return q('time', t);
}

function floorWords(f, tText) {
  const v = f.quantity === 'position' ? q('position', f.errors.position) : q('velocity', f.errors.velocity);
  return `${SOURCE_WORDS[f.source]} leaves ${v} at ${tText}`;
}

// The longest-mission answers as sentences, fixed and rotating (both models).
function durationLines(sz) {
  return ['fixed', 'rotating'].map((which) => {
    const d = sz.duration[which];
    const text = d.duration === null
      ? `the budget holds for any mission up to ${q('time', sz.requirement.max_duration)}`
      : `${timeWords(d.duration)} (then the ${d.limited_by} error reaches the budget)`;
    return { key: `time-${which}`, value: d.duration, text: `Longest mission, ${which}: ${text}.` };
  });
}

// The INS model's error sources in words (the library's names).
const INS_SOURCE_WORDS = {
  accelerometer_bias: 'the accelerometer bias',
  accelerometer_scale_factor: 'the accelerometer scale factor',
  accelerometer_misalignment: 'the accelerometer non-orthogonality',
  angle_error: 'the angle-sensor error',
  gyro_bias: 'the gyro bias',
  gyro_scale_factor: 'the gyro scale factor × rate',
  gyro_misalignment: 'the gyro non-orthogonality',
  initial: 'the initial errors',
};

// The INS model's answers as sentences (see `answerLines`): the band of
// rates, the largest accelerometer and gyro biases, the longest mission.
export function insAnswerLines(sz, tText) {
  const out = [];
  const meets = (m) => (m ? 'meets' : 'does not meet');
  const peaks = (which) => `peaks ${q('position', sz.peaks[which].position)}, ${q('velocity', sz.peaks[which].velocity)}`;
  const src = (s) => INS_SOURCE_WORDS[s] ?? s;
  out.push({ key: 'criterion', text: `On the INS model (Schuler loop, Earth rate, gyros): every answer holds the budget over the whole mission, from 0 to ${tText} (${sz.criterion}).` });
  out.push({ key: 'now', text: `As entered: fixed ${meets(sz.meets.fixed)} the budget (${peaks('fixed')}); rotating ${meets(sz.meets.rotating)} it (${peaks('rotating')}).` });
  const r = sz.rate;
  if (r === null) {
    out.push({ key: 'rate', value: null, text: 'Rotation rate: no band, the scheme sized has no rate of its own to scan; the table of schemes below gives the band of each scheme that has one.' });
  } else if (r.band) {
    const [lo, hi] = r.band.map(Math.abs);
    const from = lo === 0 ? 'any rate up to' : `between ${rateWords(lo)} and`;
    const resonance = r.below_near_schuler ? ` near the Schuler frequency ω_s = ${rateWords(r.schuler_rate)}, where turning resonates with the Schuler loop instead of modulating it` : '';
    const why = [r.limited_below && `${src(r.limited_below)} limits it below${resonance}`, r.limited_above && `${src(r.limited_above)} limits it above`].filter(Boolean).join('; ');
    out.push({ key: 'rate', value: hi, text: `Rotation rate: rotate ${from} ${rateWords(hi)}${why ? `; ${why}` : ''}. The least position error at ${tText}: ${q('position', r.best.position)} at ${rateWords(r.best.omega)}.` });
  } else {
    out.push({ key: 'rate', value: null, text: `Rotation rate: no rate up to ${rateWords(r.max_rate)} meets it; the least position error at ${tText} is ${q('position', r.best.position)}, at ${rateWords(r.best.omega)}.` });
  }
  const bias = (b, quantity, what, which) => {
    if (b.unreachable) return `no ${what} will do: ${src(b.unreachable.source)} already breaks the ${b.unreachable.quantity} budget`;
    if (b.magnitude === null) return `any ${what} (it moves neither error)`;
    return `up to ${q(quantity, b.magnitude)}, in the worst direction (bound by the ${b.limited_by} budget; ${which})`;
  };
  for (const which of ['fixed', 'rotating']) {
    out.push({ key: `bias-${which}`, value: sz.bias[which].magnitude, text: `Largest accelerometer bias, ${which}: ${bias(sz.bias[which], 'acceleration', 'accelerometer bias', 'the horizontal pair')}.` });
    out.push({ key: `gyro-bias-${which}`, value: sz.gyro_bias[which].magnitude, text: `Largest gyro bias, ${which}: ${bias(sz.gyro_bias[which], 'drift', 'gyro bias', 'all three axes')}.` });
  }
  out.push(...durationLines(sz));
  // What every answer assumes and what the prediction warns of, in the library's words.
  const a = sz.assumptions;
  out.push({ key: 'assumes', text: `Assumed: ${a.scheme}; noise ${a.noise}; the vehicle ${a.vehicle}; ${a.navigation}; ${a.initial}; ${a.signs}.` });
  for (const [k, w] of sz.warnings.entries()) out.push({ key: `warning-${k}`, text: `Warning: ${w}.` });
  return out;
}

// The answers as sentences: [{key, text, value}] (value in SI, for tests);
// tText is T as the user typed it ("2 h"). The first states the one
// criterion every answer uses (the library's); a value the library calls
// zero to rounding is shown as 0 with that word.
export function answerLines(sz, tText) {
  const out = [];
  const meets = (m) => (m ? 'meets' : 'does not meet');
  const z = (key, quantity, si) => (sz.zero_to_rounding.includes(key) ? '0 (to rounding)' : q(quantity, si));
  const peaks = (which) => `peaks ${z(`peaks.${which}.position`, 'position', sz.peaks[which].position)}, ${z(`peaks.${which}.velocity`, 'velocity', sz.peaks[which].velocity)}`;
  out.push({ key: 'criterion', text: `Every answer holds the budget over the whole mission, from 0 to ${tText} (${sz.criterion}), not only at its end.` });
  out.push({ key: 'now', text: `As entered: fixed ${meets(sz.meets.fixed)} the budget (${peaks('fixed')}); rotating ${meets(sz.meets.rotating)} it (${peaks('rotating')}).` });
  const r = sz.rate;
  if (r.unreachable) {
    out.push({ key: 'rate', value: null, text: `Rotation rate: not reachable by rotation: ${floorWords(r.unreachable, tText)}, whatever the rate.` });
  } else if (r.omega === null) {
    out.push({ key: 'rate', value: null, text: `Rotation rate: not reachable up to ${rateWords(r.max_rate)}: the error there peaks at ${z('rate.at_max_rate.position', 'position', r.at_max_rate.position)}; what rotation cannot remove is only ${z('rate.floor.position', 'position', r.floor.position)}, so a faster platform would do.` });
  } else if (r.omega === 0) {
    out.push({ key: 'rate', value: 0, text: 'Rotation rate: a fixed platform already meets it, and so does every rate up to the cap.' });
  } else {
    out.push({ key: 'rate', value: r.omega, text: `Rotation rate: rotate at ≥ ${rateWords(r.omega)} (every rate from there up to ${rateWords(r.max_rate)} meets it; bound by the ${r.limited_by} budget).` });
  }
  for (const which of ['fixed', 'rotating']) {
    const b = sz.bias[which];
    let text;
    if (b.unreachable) text = `no bias will do: ${floorWords(b.unreachable, tText)} already`;
    else if (b.magnitude === null) text = 'any bias (it moves neither error)';
    else text = `up to ${q('acceleration', b.magnitude)} horizontal, in the worst direction (bound by the ${b.limited_by} budget)`;
    out.push({ key: `bias-${which}`, value: b.magnitude, text: `Largest bias, ${which}: ${text}.` });
  }
  out.push(...durationLines(sz));
  return out;
}

export function renderAnswers(list, lines) {
  list.replaceChildren();
  for (const l of lines) {
    const li = el('li', { 'data-key': l.key }, l.text);
    if (l.value !== undefined) li.dataset.value = l.value === null ? '' : String(l.value);
    list.append(li);
  }
}

// The rates of a scheme that meet the budget, in words ('' without a band).
function bandWords(r) {
  if (!r) return '';
  if (!r.band) return `no rate up to ${rateWords(r.max_rate)}`;
  const [lo, hi] = r.band.map(Math.abs);
  const from = lo === 0 ? `up to ${rateWords(hi)}` : `${rateWords(lo)} to ${rateWords(hi)}`;
  const why = r.limited_above ? ` (above: ${INS_SOURCE_WORDS[r.limited_above] ?? r.limited_above})` : '';
  return `${from}${why}`;
}

// Each scheme against the budget: one sentence from the verdicts (which
// meet it, and at which rates), then a row each. `rows` are
// [{id, label, v | error}], in the presets' order.
export function schemeLines(rows, budgetText, tText) {
  const meets = rows.filter((r) => r.v?.meets);
  const fails = rows.filter((r) => r.v && !r.v.meets);
  const at = (r) => (r.v.rate?.band ? ` at ${bandWords(r.v.rate)}` : '');
  const parts = [];
  if (meets.length) parts.push(`Within ${budgetText} over ${tText} (INS model, at the calculator’s ω): ${meets.map((r) => `${r.label}${at(r)}`).join('; ')}.`);
  if (fails.length) parts.push(`Not within it: ${fails.map((r) => `${r.label}${r.v.rate?.band ? ` (it would be at ${bandWords(r.v.rate)})` : ''}`).join('; ')}.`);
  return parts.join(' ');
}

export function renderSchemes(table, rows) {
  table.querySelectorAll('tr').forEach((r) => r.remove());
  const head = el('tr');
  for (const h of ['Scheme', '|S|ₕ peak', '|V|ₕ peak', 'Meets', 'Longest mission', 'Rates that meet it']) head.append(el('th', { scope: 'col' }, h));
  table.append(head);
  for (const r of rows) {
    const tr = el('tr', { 'data-key': r.id });
    tr.append(el('th', { scope: 'row' }, r.label));
    if (!r.v) {
      tr.append(el('td', { colspan: '5' }, r.error));
      table.append(tr);
      continue;
    }
    tr.append(el('td', { 'data-value': String(r.v.peaks.position) }, q('position', r.v.peaks.position)));
    tr.append(el('td', { 'data-value': String(r.v.peaks.velocity) }, q('velocity', r.v.peaks.velocity)));
    tr.append(el('td', {}, r.v.meets ? 'yes' : 'no'));
    const d = r.v.duration;
    const longest = d.duration !== null ? q('time', d.duration) : d.searched_to ? `beyond ${q('time', d.searched_to)} (searched so far)` : 'any, to the longest considered';
    tr.append(el('td', { 'data-value': d.duration === null ? '' : String(d.duration) }, longest));
    tr.append(el('td', {}, r.v.rate ? bandWords(r.v.rate) : 'no rate of its own'));
    table.append(tr);
  }
}

export function renderCompare(table, rows) {
  table.querySelectorAll('tr').forEach((r) => r.remove());
  const head = el('tr');
  for (const h of ['Sensor', 'Fixed |S|ₕ peak', 'Rotating |S|ₕ peak', 'Fixed |V|ₕ peak', 'Rotating |V|ₕ peak', 'Meets (rotating)']) head.append(el('th', { scope: 'col' }, h));
  table.append(head);
  for (const r of rows) {
    const tr = el('tr', { 'data-key': r.id });
    tr.append(el('th', { scope: 'row' }, r.name));
    for (const [quantity, v] of [['position', r.sz.peaks.fixed.position], ['position', r.sz.peaks.rotating.position], ['velocity', r.sz.peaks.fixed.velocity], ['velocity', r.sz.peaks.rotating.velocity]]) {
      tr.append(el('td', { 'data-value': String(v) }, q(quantity, v)));
    }
    tr.append(el('td', {}, r.sz.meets.rotating ? 'yes' : 'no'));
    table.append(tr);
  }
}

// The panel's behaviour: answers from a worker (a sizing walk can take a
// while for long missions; an edit while one runs cancels it), then the
// charts, one a task, each after a frame.
export class SizingPanel {
  constructor(engine, presets, sizing, pool, { onChange, svgs, durationText }) {
    this.engine = engine;
    this.presets = presets;
    this.svgs = svgs;
    this.durationText = durationText;
    // Sizing gives the cores to a simulation started meanwhile.
    this.sizer = new Runner(pool, { background: true });
    this.token = 0;
    this.running = false;
    this.sized = null;
    // The permalink's sizing entries: kept up to date in place.
    this.settings = sizing;
    this.schemes = engine.schemePresets(0.63);
    buildSizePanel($('size-panel'), presets, sizing, this.schemes);
    $('size-panel').addEventListener('input', onChange);
    $('size-panel').addEventListener('change', onChange);
    $('size-compare').addEventListener('change', onChange);
    $('size-export').addEventListener('click', () => this.sized && download('rotmod-sizing.json', 'application/json', JSON.stringify(this.sized.export, null, 2)));
    $('sweep-export').addEventListener('click', () => {
      if (!this.sized) return;
      try {
        const { scenario, axes } = this.sized;
        download('rotmod-sweep.csv', 'text/csv', engine.sweepCsv(scenario, axes.omega, axes.duration));
      } catch (e) {
        notice(errorText(e), 'error');
      }
    });
  }

  // Sizes `scenario` (SI) against the panel's budgets.
  async update(scenario) {
    // A panel the embed view leaves out sizes nothing.
    if ($('sizing').hidden) return;
    Object.assign(this.settings, readSizing());
    const ins = 'ins' in scenario;
    const req = requirementOf(this.settings, ins);
    // The scheme sized goes with every sizing input on the INS model.
    const member = ins ? schemeMember(this.settings.scheme) : {};
    const input = { ...scenario, requirement: req, ...member };
    const status = $('size-status');
    const chosen = this.settings.cmp.slice(0, 4)
      .map((id) => (id === ENTERED ? { id, name: 'As entered' } : this.presets.find((p) => p.id === id))).filter(Boolean)
      // On the INS model a preset without gyro figures is compared on its accelerometers alone (the library's rule).
      .map((p) => ('ins' in scenario && p.fields && p.fields.gyro === null ? { ...p, name: `${p.name} — accelerometers only (no gyro figures)` } : p));
    const token = ++this.token;
    const schemes = ins ? this.schemes.map((p) => ({ ...scenario, requirement: req, simulation: { rotation: { preset: p.id } } })) : [];
    let results;
    try {
      const inputs = [input, ...chosen.filter((p) => p.id !== ENTERED).map((p) => ({ ...this.engine.withPreset(scenario, p.id), requirement: req, ...member }))];
      if (this.running) this.sizer.cancel();
      this.running = true;
      status.textContent = 'Sizing…';
      results = await this.sizer.size(inputs);
    } catch (e) {
      if (token === this.token) {
        this.running = false;
        status.textContent = errorText(e);
        $('size-answers').replaceChildren();
        this.sized = null;
      }
      return;
    }
    if (token !== this.token) return;
    this.running = false;
    const [sz, ...others] = results.answers;
    $('size-hint').textContent = sz.model === 'ins'
      ? 'Horizontal budgets over the mission (norms of north and east) for the scenario above, on the INS model chosen in the calculator (its gyros and alignment). Leave a budget empty to ignore it.'
      : 'Horizontal budgets over the mission (norms of x and z) for the scenario above, on the open-loop model. Leave a budget empty to ignore it.';
    renderAnswers($('size-answers'), sz.model === 'ins' ? insAnswerLines(sz, this.durationText()) : answerLines(sz, this.durationText()));
    let k = 0;
    const rows = chosen.map((p) => ({ id: p.id, name: p.name, sz: p.id === ENTERED ? sz : others[k++] }));
    renderCompare($('size-compare-table'), rows);
    $('size-schemes').hidden = !ins;
    if (ins) {
      $('size-schemes-summary').textContent = 'Setting each scheme against the budget…';
      renderSchemes($('size-schemes-table'), []);
    }
    const notes = [];
    if (this.settings.cmp.length > 4) notes.push('The comparison shows the first four presets.');
    if (ins && this.settings.scheme !== CONTINUOUS) notes.push('The rate chart and the heat map draw continuous rotation; the answers, the time chart and the sensor bars are for the scheme chosen.');
    status.textContent = notes.join(' ');
    const later = async () => {
      await afterFrame();
      return token === this.token;
    };
    const e = this.engine;
    const rate = { marker: sz.rate.omega || undefined };
    const time = { marker: sz.duration.rotating.duration || undefined };
    const sensors = { sensors: rows.map((r) => r.id) };
    try {
      if (!await later()) return;
      const c1 = $('size-rate');
      e.drawSizingRate(c1, input, { ...rate, scale: fit(c1) });
      drawn(c1);
      if (!await later()) return;
      const c2 = $('size-time');
      e.drawSizingTime(c2, input, { ...time, scale: fit(c2) });
      drawn(c2);
      if (!await later()) return;
      const c3 = $('size-heat');
      const t0 = performance.now();
      const axes = e.drawSizingHeatmap(c3, input, fit(c3), results.grid);
      c3.dataset.ms = String(performance.now() - t0);
      [c3.dataset.omega, c3.dataset.duration] = [axes.omega, axes.duration];
      drawn(c3);
      this.sized = { scenario, axes, export: { scenario, requirement: req, sizing: sz, comparison: rows.map((r) => ({ id: r.id, name: r.name, sizing: r.sz })) } };
      this.svgs.set('size-rate', { svg: () => e.sizingRateSvg(input, { ...rate, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSizingRate(c, input, { ...rate, scale }) });
      this.svgs.set('size-time', { svg: () => e.sizingTimeSvg(input, { ...time, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSizingTime(c, input, { ...time, scale }) });
      this.svgs.set('size-heat', { svg: () => e.sizingHeatmapSvg(input, 1000, 500), draw: (c, scale) => e.drawSizingHeatmap(c, input, scale, results.grid) });
      if (rows.length > 0) {
        if (!await later()) return;
        const c4 = $('size-compare-chart');
        e.drawSensors(c4, input, { ...sensors, scale: fit(c4) });
        drawn(c4);
        this.svgs.set('size-compare-chart', { svg: () => e.sensorsSvg(input, { ...sensors, scale: 1 }, 1000, 500), draw: (c, scale) => e.drawSensors(c, input, { ...sensors, scale }) });
      }
    } catch (err) {
      status.textContent = errorText(err);
    }
    count('sized');
    if (ins) await this.sizeSchemes(token, schemes, req);
  }

  // Every preset scheme against the budget, after the answers and charts
  // (a verdict each, shared over the workers): the table and its sentence.
  async sizeSchemes(token, schemes, req) {
    let out;
    try {
      this.running = true;
      out = await this.sizer.size([], schemes);
    } catch (e) {
      if (token === this.token) {
        this.running = false;
        $('size-schemes-summary').textContent = errorText(e);
      }
      return;
    }
    if (token !== this.token) return;
    this.running = false;
    const srows = this.schemes.map((p, k) => {
      const v = out.schemes[k];
      return { id: p.id, label: p.label, v: v?.out, error: v?.error };
    });
    const budget = req.position !== undefined ? `${this.settings.p} ${this.settings.pu}` : `${this.settings.v} ${this.settings.vu}`;
    $('size-schemes-summary').textContent = schemeLines(srows, budget, this.durationText());
    renderSchemes($('size-schemes-table'), srows);
    count('schemed');
  }
}
