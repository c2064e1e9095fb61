// The simulation's results in tables and sentences: the run or Monte
// Carlo beside the exact response, and the scheme comparison, for either
// navigation model.

import { el, clearTable } from '../dom.js';
import { formatNumber, formatQuantity } from '../units.js';
import { INS_SOURCES, INS_SOURCE_WORDS } from '../sources.js';
import { markOutside } from '../outside.js';

// The open-loop sources in words, as a sentence names them.
const RESIDUAL_SOURCES = {
  bias: 'the bias',
  scale_factor: 'the scale factor',
  misalignment: 'the non-orthogonality',
  angle_error: 'the angle sensor’s error',
};

const percent = (x) => `${formatNumber(100 * x, 2)} %`;

// Where a scheme's residual comes from, from its numbers: the source that
// leaves the most (the library's residual of each source alone), how much
// of what it leaves on a fixed platform that is, and the moves' share.
// `r` is the comparison row.
export function residualWords(r) {
  const h = (v) => Math.hypot(v[0], v[2]);
  const total = h(r.residual_bias);
  const parts = r.residual_by_source ?? [];
  const most = (key) => parts.reduce((a, p) => (a === null || p[key] > a[key] ? p : a), null);
  if (total === 0) {
    const lead = most('fixed');
    if (!lead || lead.fixed === 0) return 'No error source leaves a horizontal bias here.';
    return `Nothing is left over a cycle: ${RESIDUAL_SOURCES[lead.source]}, ${fmt('acceleration', lead.fixed)} on a fixed platform, cancels with every other source.`;
  }
  const lead = most('residual');
  const kept = lead.fixed > 0 ? `, ${percent(lead.residual / lead.fixed)} of the ${fmt('acceleration', lead.fixed)} it leaves on a fixed platform` : '';
  const moves = h(r.residual_from_moves);
  const share = r.rotation.kind === 'fixed' ? '' : `; ${moves > 0 ? percent(Math.min(1, moves / total)) : 'none'} of the residual from the moves`;
  const word = RESIDUAL_SOURCES[lead.source];
  return `${word[0].toUpperCase()}${word.slice(1)} leads it: ${fmt('acceleration', lead.residual)}${kept}${share}.`;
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
    ? ['Scheme', '|V|ₕ at T (mean)', '|S|ₕ at T (mean ± σ)', '|S|ₕ at T, 5 % to 95 %', 'CEP50 / R95 at T', 'Residual bias (cycle mean of δA, horizontal)', 'Where it comes from']
    : ['Scheme', '|V|ₕ at T', '|S|ₕ at T', 'CEP50 / R95 at T', 'Residual bias (cycle mean of δA, horizontal)', 'Where it comes from'];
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
    tr.append(accuracyCell(r, i));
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
export const rate = (w) => `${formatNumber(Math.abs(w), 3)} rad/s`;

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

// Times as large, in words ("3.2×").
const times = (x) => `${formatNumber(x, 2)}×`;

// One error of a comparison row explained by its breakdown by source at T
// (the library's `by_source`, noiseless and exact): the largest source's
// share of the parts, its value on the scheme, and what the scheme did to
// it against the fixed platform. `pick` reads the error of one source
// (signed, or a norm), `q` its quantity.
function partWords(by, pick, q) {
  const parts = INS_SOURCES.map(([k]) => ({ k, v: pick(by.rotating[k]), f: pick(by.fixed[k]) }));
  const sum = parts.reduce((a, p) => a + Math.abs(p.v), 0);
  if (!(sum > 0)) return null;
  const top = parts.reduce((a, p) => (Math.abs(p.v) > Math.abs(a.v) ? p : a));
  const [v, f] = [Math.abs(top.v), Math.abs(top.f)];
  const share = `${formatNumber((100 * v) / sum, 2)} % from ${INS_SOURCE_WORDS[top.k]}`;
  const against = `${fmt(q, v)} against ${fmt(q, f)} fixed`;
  let did;
  if (f >= 1.5 * v) did = `the scheme cuts it ${times(f / v)}`;
  else if (v >= 1.5 * f) did = f > 0 ? `the scheme makes it ${times(v / f)} larger` : 'the scheme’s turns make it';
  else did = 'the scheme leaves it as it is';
  return `${share}, ${against}: ${did}`;
}

// What makes a scheme's heading and position error at T what they are on
// the INS model (`r` its comparison row), from its breakdown by source;
// the noise's spread when it outweighs the noiseless heading.
export function insRowWords(r) {
  const by = r.by_source;
  if (!by) return '';
  const heading = partWords(by, (n) => n.attitude[2], 'angle');
  const position = partWords(by, (n) => n.horizontal, 'position');
  const out = [];
  out.push(heading ? `Heading: ${heading}.` : 'Heading: no source moves it.');
  if (position) out.push(`Position: ${position}.`);
  const noiseless = INS_SOURCES.reduce((a, [k]) => a + by.rotating[k].attitude[2], 0);
  const hs = r.heading_spread;
  if (hs && hs.std > Math.abs(noiseless)) out.push(`The noise spreads the heading by ± ${fmt('angle', hs.std)}, more than the sources above leave.`);
  return out.join(' ');
}

// The INS comparison table: each scheme's horizontal position and heading
// at T (the runs' mean ± σ with runs), with what makes them so.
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
  const heads = ['Scheme', runs ? '|δr|ₕ at T (mean ± σ)' : '|δr|ₕ at T', ...(runs ? ['|δr|ₕ at T, 5 % to 95 %'] : []), 'CEP50 / R95 at T', runs ? 'Heading at T (mean ± σ)' : 'Heading at T', 'What makes the heading and position'];
  for (const h of heads) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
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
    tr.append(accuracyCell(r, i));
    const h = r.heading;
    const hs = r.heading_spread;
    cell(`comparison.${i}.heading`, h, hs ? `${fmt('angle', h, Math.max(Math.abs(h), hs.std))} ± ${fmt('angle', hs.std, Math.max(Math.abs(h), hs.std))}` : fmt('angle', h));
    tr.append(el('td', { 'data-key': `comparison.${i}.heading_words` }, insRowWords(r)));
    if (r.outside) for (const c of [...tr.children].slice(0, -1)) markOutside(c, r.outside);
    body.append(tr);
  });
  table.append(thead, body);
}

// The comparison's warnings, those of the small-angle model grouped in
// one line naming each scheme past it (the library's `outside`).
export function compareWarnings(rows, names) {
  const past = rows.flatMap((r, i) => (r.outside ? [`${names[i]}, ${formatNumber(r.outside.attitude, 3)} rad`] : []));
  const others = rows.flatMap((r, i) => (r.outside ? [] : (r.warnings ?? []).map((w) => `${names[i]}: ${w}`)));
  const limit = rows.find((r) => r.outside)?.outside.limit;
  return [
    ...(past.length ? [`† Outside the small-angle model at T (an attitude error over ${limit} rad): ${past.join('; ')}. Their numbers are the linear model's, not the navigator's.`] : []),
    ...others,
  ];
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
  const scale = Math.max(...rows.map((r) => r.accuracy.exact.cep50));
  out += ` CEP50 at T: ${rows.map((r, i) => `${fmt('position', r.accuracy.exact.cep50, scale)} ${names[i]}`).join(', ')}.`;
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

// The radii a horizontal accuracy is stated by, as the library names them.
const RADII = [['cep50', 'CEP50'], ['r95', 'R95'], ['two_drms', '2DRMS']];

// The Monte Carlo's horizontal position accuracy at T: CEP50, R95 and
// 2DRMS exactly (from the noiseless path and the noise's covariance) and
// from the runs' errors at T; `how` says how the runs were drawn.
export function renderAccuracyTable(table, stats, runs) {
  clearTable(table);
  const how = stats.method === 'grid' ? 'drawn exactly at the output times' : 'integrated sample by sample';
  const caption = table.querySelector('caption');
  if (caption) caption.textContent = `Horizontal position error at T: the radius holding it with 50 % (CEP50) and 95 % (R95) probability, and 2DRMS; exact, and from the ${runs} runs (${how})`;
  const head = el('tr');
  for (const h of ['', ...RADII.map((r) => r[1])]) head.append(el('th', { scope: 'col' }, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  const a = stats.accuracy;
  const scale = Math.max(a.at_t.two_drms, a.runs_at_t.two_drms);
  for (const [key, title] of [['at_t', 'Exact (noiseless path and covariance)'], ['runs_at_t', `From the ${runs} runs`]]) {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, title));
    for (const [r] of RADII) {
      const td = el('td', { class: 'num' }, fmt('position', a[key][r], scale));
      td.dataset.key = `accuracy.${key}.${r}`;
      td.dataset.value = String(a[key][r]);
      tr.append(td);
    }
    body.append(tr);
  }
  table.append(thead, body);
}

// A comparison's accuracy cell: the exact CEP50 and R95 at T (the runs'
// in brackets when there are runs).
function accuracyCell(r, i) {
  const a = r.accuracy;
  const scale = a.exact.r95;
  let text = `${fmt('position', a.exact.cep50, scale)} / ${fmt('position', a.exact.r95, scale)}`;
  if (a.runs) text += ` (runs ${fmt('position', a.runs.cep50, scale)} / ${fmt('position', a.runs.r95, scale)})`;
  const td = el('td', { class: 'num' }, text);
  td.dataset.key = `comparison.${i}.accuracy.exact.cep50`;
  td.dataset.value = String(a.exact.cep50);
  return td;
}

// The library's warnings as a list (hidden when there are none).
export function showWarnings(list, warnings) {
  list.replaceChildren(...warnings.map((w) => el('li', {}, w)));
  list.hidden = warnings.length === 0;
}
