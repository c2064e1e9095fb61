// The sizing's answers in words and tables: every number comes from the
// WASM build; this module converts units and words.

import { el } from '../dom.js';
import { INS_SOURCE_WORDS } from '../sources.js';
import { markOutside } from '../outside.js';
import { fromSI, formatNumber, formatQuantity } from '../units.js';

// The open-loop model's error sources in words.
const SOURCE_WORDS = {
  bias: 'bias',
  scale_factor: 'scale factor',
  misalignment: 'non-orthogonality',
  angle_error: 'the angle-sensor error',
};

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

// The budget the library was given, in display units ("1 m in position
// and 0.5 m/s in velocity"): a unit changed after typing shows here.
function budgetWords(req) {
  return [req.position != null && `${q('position', req.position)} in position`, req.velocity != null && `${q('velocity', req.velocity)} in velocity`].filter(Boolean).join(' and ');
}

// "rotating" as the answers name it: with the platform's motion when the
// panel gives it (`ctx.rotating`, e.g. "rotating at the entered 0.63 rad/s").
const platformName = (which, ctx) => (which === 'rotating' && ctx.rotating ? ctx.rotating : which);

// The longest-mission answers as sentences, fixed and rotating (both models).
function durationLines(sz, ctx = {}) {
  return ['fixed', 'rotating'].map((which) => {
    const d = sz.duration[which];
    const text = d.duration === null
      ? `the budget holds for any mission up to ${q('time', sz.requirement.max_duration)}`
      : `${timeWords(d.duration)} (then the ${d.limited_by} error reaches the budget)`;
    return { key: `time-${which}`, value: d.duration, text: `Longest mission, ${platformName(which, ctx)}: ${text}.` };
  });
}


// What breaks the budget just outside a band's end under a statistic.
function breaksWords(b) {
  if (b === 'together') return 'the fixed errors and the noise together break the budget';
  if (b === 'fixed_errors') return 'the fixed errors alone break the budget';
  return `the noise alone breaks the budget${b.noise.largest ? ` (its largest part: ${b.noise.largest})` : ''}`;
}

// The statistic's band of rates (the library's `statistic.rate`) in words.
function statisticRateLine(name, r) {
  const key = 'stat-rate';
  if (r === null) return { key, value: null, text: `Rotation rate on ${name}: the scheme sized has no rate of its own to scan.` };
  const scanned = `scanned at ${r.per_decade} rates a decade, each end to 2 %`;
  if (r.band) {
    const [lo, hi] = r.band.map(Math.abs);
    const from = lo === 0 ? 'any rate up to' : `between ${rateWords(lo)} and`;
    const why = [r.limited_below && `below it ${breaksWords(r.limited_below)}`, r.limited_above && `above it ${breaksWords(r.limited_above)}`].filter(Boolean).join('; ');
    return { key, value: hi, text: `Rotation rate on ${name}: rotate ${from} ${rateWords(hi)}${why ? `; ${why}` : ''} (${scanned}).` };
  }
  const least = `${q('position', r.least_floor.floor.position)} at ${rateWords(r.least_floor.omega)}`;
  if (r.noise_band) {
    const [lo, hi] = r.noise_band.map(Math.abs);
    return { key, value: null, text: `Rotation rate on ${name}: no rate up to ${rateWords(r.max_rate)} meets it, though the noise alone would between ${rateWords(lo)} and ${rateWords(hi)}: the fixed errors prevent it (${scanned}).` };
  }
  return { key, value: null, text: `Rotation rate on ${name}: no rate up to ${rateWords(r.max_rate)} can meet it, whatever the fixed errors: the noise alone leaves at least ${least} (${scanned}).` };
}

// The INS model's answers as sentences (see `answerLines`): the band of
// rates, the largest accelerometer and gyro biases, the longest mission.
// The answers judged on CEP50 or R95 with noise (the library's
// `statistic`), in the user's units, from its numbers.
function statisticLines(st, tText) {
  const name = st.statistic === 'r95' ? 'R95' : 'CEP50';
  const out = [];
  const both = (h) => `${q('position', h.position)}, ${q('velocity', h.velocity)}`;
  const meets = (m) => (m ? 'meets' : 'does not meet');
  out.push({ key: 'stat-criterion', text: `With noise: ${st.criterion.replace('[0, T]', `[0, ${tText}]`)}.` });
  out.push({ key: 'stat-now', value: st.worst.rotating.position, text: `${name}: fixed ${meets(st.meets.fixed)} the budget (at most ${both(st.worst.fixed)}); rotating ${meets(st.meets.rotating)} it (at most ${both(st.worst.rotating)}).` });
  if (st.rate !== undefined) out.push(statisticRateLine(name, st.rate));
  const best = st.floor.rotating.position <= st.floor.fixed.position ? 'rotating' : 'fixed';
  const top = st.sources[best].find((s) => !s.source.startsWith('the fixed errors'));
  const cause = top ? ` The largest part: ${top.source}, alone ${q('position', top.errors.position)}.` : '';
  out.push({
    key: 'stat-floor',
    value: st.floor[best].position,
    text: st.reachable
      ? `The noise alone leaves ${q('position', st.floor[best].position)} (${best}): within the budget, so the fixed errors decide.${cause}`
      : `Not reachable with this noise: the noise alone leaves ${q('position', st.floor[best].position)} (${best}), whatever the fixed errors.${cause}`,
  });
  const bias = (b, quantity) => (b.unreachable ? 'none will do' : b.magnitude === null ? 'any (it moves neither error)' : `up to ${q(quantity, b.magnitude)}`);
  for (const which of ['fixed', 'rotating']) {
    out.push({ key: `stat-bias-${which}`, value: st.bias[which].magnitude, text: `Largest biases on ${name}, ${which}: accelerometer ${bias(st.bias[which], 'acceleration')}; gyro ${bias(st.gyro_bias[which], 'drift')}.` });
  }
  const time = (d) => (d.duration === null ? `holds to ${tText}` : `holds for ${q('time', d.duration)}`);
  out.push({ key: 'stat-duration', value: st.duration.rotating.duration, text: `Mission on ${name}: fixed ${time(st.duration.fixed)}; rotating ${time(st.duration.rotating)}.` });
  return out;
}

export function insAnswerLines(sz, tText, ctx = {}) {
  const out = [];
  const meets = (m) => (m ? 'meets' : 'does not meet');
  const peaks = (which) => `peaks ${q('position', sz.peaks[which].position)}, ${q('velocity', sz.peaks[which].velocity)}`;
  const src = (s) => INS_SOURCE_WORDS[s] ?? s;
  out.push({ key: 'criterion', text: `On the INS model (Schuler loop, Earth rate, gyros): every answer holds the budget, ${budgetWords(sz.requirement)}, over the whole mission, from 0 to ${tText} (${sz.criterion}).` });
  out.push({ key: 'now', text: `As entered: fixed ${meets(sz.meets.fixed)} the budget (${peaks('fixed')}); ${platformName('rotating', ctx)} ${meets(sz.meets.rotating)} it (${peaks('rotating')}).` });
  const r = sz.rate;
  // With noise beside, these answers judge the fixed errors alone.
  const label = sz.statistic ? 'Rotation rate, the fixed errors alone' : 'Rotation rate';
  if (r === null) {
    out.push({ key: 'rate', value: null, text: `${label}: no band, the scheme sized has no rate of its own to scan; the table of schemes below gives the band of each scheme that has one.` });
  } else if (r.band) {
    const [lo, hi] = r.band.map(Math.abs);
    const from = lo === 0 ? 'any rate up to' : `between ${rateWords(lo)} and`;
    const resonance = r.below_near_schuler ? ` near the Schuler frequency ω_s = ${rateWords(r.schuler_rate)}, where turning resonates with the Schuler loop instead of modulating it` : '';
    const why = [r.limited_below && `${src(r.limited_below)} limits it below${resonance}`, r.limited_above && `${src(r.limited_above)} limits it above`].filter(Boolean).join('; ');
    out.push({ key: 'rate', value: hi, text: `${label}: rotate ${from} ${rateWords(hi)}${why ? `; ${why}` : ''}. The least position error at ${tText}: ${q('position', r.best.position)} at ${rateWords(r.best.omega)}.` });
  } else {
    out.push({ key: 'rate', value: null, text: `${label}: no rate up to ${rateWords(r.max_rate)} meets it; the least position error at ${tText} is ${q('position', r.best.position)}, at ${rateWords(r.best.omega)}.` });
  }
  const bias = (b, quantity, what, which) => {
    if (b.unreachable) return `no ${what} will do: ${src(b.unreachable.source)} already breaks the ${b.unreachable.quantity} budget`;
    if (b.magnitude === null) return `any ${what} (it moves neither error)`;
    return `up to ${q(quantity, b.magnitude)}, in the worst direction (bound by the ${b.limited_by} budget; ${which})`;
  };
  for (const which of ['fixed', 'rotating']) {
    out.push({ key: `bias-${which}`, value: sz.bias[which].magnitude, text: `Largest accelerometer bias, ${platformName(which, ctx)}: ${bias(sz.bias[which], 'acceleration', 'accelerometer bias', 'the horizontal pair')}.` });
    out.push({ key: `gyro-bias-${which}`, value: sz.gyro_bias[which].magnitude, text: `Largest gyro bias, ${platformName(which, ctx)}: ${bias(sz.gyro_bias[which], 'drift', 'gyro bias', 'all three axes')}.` });
  }
  out.push(...durationLines(sz, ctx));
  if (sz.statistic) out.push(...statisticLines(sz.statistic, tText));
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
export function answerLines(sz, tText, ctx = {}) {
  const out = [];
  const meets = (m) => (m ? 'meets' : 'does not meet');
  const z = (key, quantity, si) => (sz.zero_to_rounding.includes(key) ? '0 (to rounding)' : q(quantity, si));
  const peaks = (which) => `peaks ${z(`peaks.${which}.position`, 'position', sz.peaks[which].position)}, ${z(`peaks.${which}.velocity`, 'velocity', sz.peaks[which].velocity)}`;
  out.push({ key: 'criterion', text: `Every answer holds the budget, ${budgetWords(sz.requirement)}, over the whole mission, from 0 to ${tText} (${sz.criterion}), not only at its end.` });
  out.push({ key: 'now', text: `As entered: fixed ${meets(sz.meets.fixed)} the budget (${peaks('fixed')}); ${platformName('rotating', ctx)} ${meets(sz.meets.rotating)} it (${peaks('rotating')}).` });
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
    out.push({ key: `bias-${which}`, value: b.magnitude, text: `Largest bias, ${platformName(which, ctx)}: ${text}.` });
  }
  out.push(...durationLines(sz, ctx));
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
    for (const [quantity, which] of [['position', 'fixed'], ['position', 'rotating'], ['velocity', 'fixed'], ['velocity', 'rotating']]) {
      const v = r.sz.peaks[which][quantity];
      const td = el('td', { 'data-value': String(v), 'data-platform': which }, q(quantity, v));
      // Past the small-angle model (the INS model's `outside`): marked.
      const o = r.sz.outside?.[which];
      if (o) markOutside(td, o);
      tr.append(td);
    }
    tr.append(el('td', {}, r.sz.meets.rotating ? 'yes' : 'no'));
    table.append(tr);
  }
}
