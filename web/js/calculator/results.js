// Results: tables built from the library's prediction. Every value cell
// carries its key (the CLI's JSON path) and its SI value as attributes.

import { formatQuantity, formatNumber } from '../units.js';
import { el, clearTable } from '../dom.js';
import { INS_SOURCES, INS_SOURCE_LABELS, INS_SOURCE_WORDS } from '../sources.js';
import { markOutside } from '../outside.js';

const AXES = ['x', 'y', 'z'];

// `zero`: why the library calls this value zero to rounding (a word shown
// instead of its digits), or null; data-value keeps the number as computed.
function cell(key, si, quantity, scaleFor, zero = null) {
  const td = document.createElement('td');
  td.className = 'num';
  if (zero) {
    td.textContent = `0 ${zero}`;
    td.classList.add('zero');
  } else {
    const { text, unit } = formatQuantity(quantity, si, scaleFor);
    td.textContent = unit ? `${text} ${unit}` : text;
  }
  td.dataset.key = key;
  if (si !== null && si !== undefined && Number.isFinite(si)) td.dataset.value = String(si);
  return td;
}

// The word for a value the prediction lists as zero to rounding (null for
// any other, and for an exact 0, which needs none).
function zeroWord(p, key, si) {
  if (si === 0 || !p.zero_to_rounding.includes(key)) return null;
  return p.whole_turns && key.includes('rotating') ? 'at whole turns' : 'to rounding';
}

function textCell(text, tag = 'td', cls = '') {
  const e = document.createElement(tag);
  e.textContent = text;
  if (cls) e.className = cls;
  return e;
}

function get(obj, path) {
  return path.split('.').reduce((o, k) => (o === null || o === undefined ? o : o[k]), obj);
}

// The main table: V and S per axis, fixed vs rotating, exact vs printed, peaks.
export function renderMain(table, p) {
  const cols = [
    ['fixed', 'Fixed (exact)'],
    ['rotating', 'Rotating (exact)'],
    ['paper.fixed', 'Fixed (paper 7–8)'],
    ['paper.rotating', 'Rotating (paper 18–24)'],
    ['max_abs', 'Rotating max |·| on [0, T]'],
  ];
  clearTable(table);
  const head = document.createElement('tr');
  head.append(textCell('', 'th'));
  for (const [, title] of cols) head.append(textCell(title, 'th'));
  const thead = document.createElement('thead');
  thead.append(head);
  const body = document.createElement('tbody');
  for (const [q, name, quantity] of [['velocity', 'V', 'velocity'], ['position', 'S', 'position']]) {
    AXES.forEach((a, i) => {
      const tr = document.createElement('tr');
      tr.append(textCell(`${name}${a}`, 'th'));
      for (const [c] of cols) {
        const v = get(p, `${c}.${q}`);
        const key = `${c}.${q}.${a}`;
        const si = v ? v[i] : null;
        // One display unit per column (for V and for S), chosen by the
        // column's largest value: a column reads down without a unit change.
        const colScale = Math.max(...(v ?? [0]).map(Math.abs));
        tr.append(cell(key, si, quantity, colScale, zeroWord(p, key, si)));
      }
      body.append(tr);
    });
  }
  table.append(thead, body);
}

// Improvement, period mean, residual bias, period.
export function renderSummary(list, p) {
  list.replaceChildren();
  const item = (title, ...cells) => {
    const dt = textCell(title, 'dt');
    const dd = document.createElement('dd');
    cells.forEach((c, i) => {
      if (i > 0) dd.append(' · ');
      dd.append(c);
    });
    list.append(dt, dd);
  };
  const span = (key, si, render) => {
    const s = document.createElement('span');
    s.className = 'num';
    s.dataset.key = key;
    if (si !== null && si !== undefined && Number.isFinite(si)) s.dataset.value = String(si);
    s.textContent = render(si);
    return s;
  };
  const zero = p.whole_turns ? '— (rotating is 0 at whole turns)' : '— (rotating is 0)';
  const factor = (v) => (v === null || v === undefined ? zero : `×${formatNumber(v)}`);
  item('Improvement at T (horizontal norm)', span('improvement.velocity', p.improvement.velocity, (v) => `velocity ${factor(v)}`),
    span('improvement.position', p.improvement.position, (v) => `position ${factor(v)}`));
  item('Improvement on the peak over [0, T] (largest horizontal component)', span('improvement.peak_velocity', p.improvement.peak_velocity, (v) => `velocity ${factor(v)}`),
    span('improvement.peak_position', p.improvement.peak_position, (v) => `position ${factor(v)}`));
  const q = (quantity) => (v) => {
    const f = formatQuantity(quantity, v);
    return f.unit ? `${f.text} ${f.unit}` : f.text;
  };
  if (p.period === null) {
    item('Rotation period', span('period', null, () => 'no rotation (ω = 0)'));
  } else {
    item('Rotation period', span('period', p.period, q('time')));
    item('Period-mean velocity', ...AXES.map((a, i) => span(`mean_velocity.${a}`, p.mean_velocity[i], (v) => `${a}: ${q('velocity')(v)}`)));
  }
  item('Residual equivalent bias (unmodulated)', ...AXES.map((a, i) => span(`residual_bias.${a}`, p.residual_bias[i], (v) => `${a}: ${q('acceleration')(v)}`)));
}

const SOURCES = [
  ['bias', 'Bias'],
  ['scale_factor', 'Scale factor'],
  ['misalignment', 'Non-orthogonality'],
  ['angle_error', 'Angle error (ĈᵀC − I)·A'],
];

// Which source dominates: S(T) per source and horizontal axis, rotating and
// fixed, with each source's share of the rotating horizontal norms (the
// library's `shares`).
export function renderBreakdown(table, p) {
  clearTable(table);
  const thead = document.createElement('thead');
  const h = document.createElement('tr');
  for (const t of ['Source', 'Rotating Sx', 'Rotating Sz', 'share', 'Fixed Sx', 'Fixed Sz']) h.append(textCell(t, 'th'));
  thead.append(h);
  const body = document.createElement('tbody');
  const shares = p.shares;
  SOURCES.forEach(([k, name]) => {
    const tr = document.createElement('tr');
    const dominant = shares !== null && shares.dominant === k;
    if (dominant) tr.className = 'dominant';
    tr.append(textCell(dominant ? `${name} (dominant)` : name, 'th'));
    const rot = p.by_source.rotating[k].position;
    const fix = p.by_source.fixed[k].position;
    const put = (key, si) => tr.append(cell(key, si, 'position', si, zeroWord(p, key, si)));
    put(`by_source.rotating.${k}.position.x`, rot[0]);
    put(`by_source.rotating.${k}.position.z`, rot[2]);
    const share = textCell(shares !== null ? `${formatNumber(100 * shares[k], 3)} %` : '—', 'td', 'num');
    tr.append(share);
    put(`by_source.fixed.${k}.position.x`, fix[0]);
    put(`by_source.fixed.${k}.position.z`, fix[2]);
    body.append(tr);
  });
  table.append(thead, body);
}

// The paper's Table 2 beside the exact values.
export function renderTable2(table, rows) {
  clearTable(table);
  const thead = document.createElement('thead');
  const h1 = document.createElement('tr');
  h1.append(textCell('', 'th'));
  const fx = textCell('Mode 1: fixed platform', 'th');
  fx.setAttribute('colspan', '3');
  const rot = textCell('Mode 2: ω = 0.63 rad/s', 'th');
  rot.setAttribute('colspan', '5');
  h1.append(fx, rot);
  const h2 = document.createElement('tr');
  for (const t of ['', 'paper', 'exact', 'experiment', 'paper', 'printed formula', 'exact at T', 'max on [0, T]', 'experiment']) h2.append(textCell(t, 'th'));
  thead.append(h1, h2);
  const body = document.createElement('tbody');
  for (const r of rows) {
    const tr = document.createElement('tr');
    tr.append(textCell(`${r.quantity} (${r.unit})`, 'th'));
    const keys = ['paper_fixed', 'exact_fixed', 'experiment_fixed', 'paper_rotating', 'printed_rotating', 'exact_rotating', 'max_rotating', 'experiment_rotating'];
    for (const k of keys) {
      const td = textCell(k.startsWith('paper') || k.startsWith('experiment') ? String(r[k]) : formatNumber(r[k]), 'td', 'num');
      td.dataset.key = `table2.${r.quantity}.${k}`;
      td.dataset.value = String(r[k]);
      tr.append(td);
    }
    body.append(tr);
  }
  table.append(thead, body);
}

// --- the INS model -----------------------------------------------------------

const NAV_AXES = ['north', 'east', 'down'];

// The INS rows: [label, quantity in the JSON, index or null for a scalar, display kind].
const INS_ROWS = [
  ['Position north δr_N', 'position', 0, 'position'],
  ['Position east δr_E', 'position', 1, 'position'],
  ['Horizontal position ‖δr‖', 'horizontal', null, 'position'],
  ['Velocity north δv_N', 'velocity', 0, 'velocity'],
  ['Velocity east δv_E', 'velocity', 1, 'velocity'],
  ['Tilt about north φ_N', 'attitude', 0, 'angle'],
  ['Tilt about east φ_E', 'attitude', 1, 'angle'],
  ['Heading φ_D', 'attitude', 2, 'angle'],
];

function insKey(base, q, i) {
  return i === null ? `${base}.${q}` : `${base}.${q}.${NAV_AXES[i]}`;
}

function insValue(nav, q, i) {
  const v = nav[q];
  return i === null ? v : v[i];
}

// The INS errors at T and their peaks over [0, T], fixed and rotating.
export function renderIns(table, ins) {
  const cols = [
    ['ins.fixed', ins.fixed, 'Fixed at T'],
    ['ins.rotating', ins.rotating, 'Rotating at T'],
    ['ins.max_abs.fixed', ins.max_abs.fixed, 'Fixed max |·| on [0, T]'],
    ['ins.max_abs.rotating', ins.max_abs.rotating, 'Rotating max |·| on [0, T]'],
  ];
  clearTable(table);
  const head = document.createElement('tr');
  head.append(textCell('', 'th'));
  for (const [, , title] of cols) head.append(textCell(title, 'th'));
  const thead = document.createElement('thead');
  thead.append(head);
  const body = document.createElement('tbody');
  for (const [label, q, i, kind] of INS_ROWS) {
    const tr = document.createElement('tr');
    tr.append(textCell(label, 'th'));
    // Each cell in its own unit: fixed and rotating differ by orders of magnitude.
    for (const [base, nav] of cols) tr.append(cell(insKey(base, q, i), insValue(nav, q, i), kind));
    body.append(tr);
  }
  table.append(thead, body);
  // A platform whose attitude error leaves the small-angle model: its
  // columns marked, the mark explained (the library's `outside`).
  cols.forEach(([base], k) => {
    const o = ins.outside[base.endsWith('rotating') ? 'rotating' : 'fixed'];
    if (!o) return;
    for (const tr of table.querySelectorAll('tr')) markOutside(tr.children[k + 1], o);
  });
}



// Times as large, in words ("3.2×").
const times = (x) => `${formatNumber(x, 3)}×`;

// The rotating platform of an INS prediction in words: the library's
// description of its scheme, or continuous rotation at ω.
export function platformWords(ins) {
  return ins.scheme ? ins.scheme.description : 'continuous rotation at ω';
}

// Fixed ÷ rotating (`v`) in words: what the rotating platform does to the
// error and, with the prediction `ins` (at T), the source that leads the
// rotating error and the preset scheme with the least error at T where
// it does better than the platform shown (the library's `schemes`).
function improvementWords(ins, v, q, platform) {
  if (v === null || v === undefined) return '— (rotating is 0)';
  const said = v >= 1 ? `${platform} cuts it ${times(v)}` : `${platform} makes it ${times(1 / v)} worse`;
  if (!ins) return said;
  const lead = ins.by_source.rotating.dominant;
  const why = lead ? `: ${INS_SOURCE_WORDS[lead]} leads it, ${q('position', ins.by_source.rotating[lead].horizontal)}` : '';
  const shown = ins.scheme ? null : 'continuous';
  const best = ins.schemes.filter((x) => x.id !== shown && x.improvement !== undefined)
    .reduce((a, x) => (a === null || x.horizontal < a.horizontal ? x : a), null);
  // Better by more than the two exact computations' rounding, so the
  // scheme shown is never offered as its own improvement.
  const helps = best && best.improvement > Math.max(1, v) * (1 + 1e-6) ? `; ${best.label} cuts it ${times(best.improvement)}, to ${q('position', best.horizontal)} (the best preset scheme at T)` : '';
  return `${said}${why}${helps}`;
}

// The improvement, the Schuler period, the open-loop numbers beside, the warnings.
export function renderInsSummary(list, warnings, p) {
  const ins = p.ins;
  list.replaceChildren();
  const item = (title, node) => {
    const dd = document.createElement('dd');
    dd.append(node);
    list.append(textCell(title, 'dt'), dd);
  };
  const span = (key, si, text) => {
    const s = document.createElement('span');
    s.className = 'num';
    s.dataset.key = key;
    if (si !== null && si !== undefined && Number.isFinite(si)) s.dataset.value = String(si);
    s.textContent = text;
    return s;
  };
  const q = (quantity, v) => {
    const f = formatQuantity(quantity, v);
    return f.unit ? `${f.text} ${f.unit}` : f.text;
  };
  const platform = ins.scheme ? ins.scheme.description : 'continuous rotation';
  item('Improvement, horizontal position at T', span('ins.improvement.position', ins.improvement.position, improvementWords(ins, ins.improvement.position, q, platform)));
  item('Improvement, peak horizontal position on [0, T]', span('ins.improvement.peak', ins.improvement.peak, improvementWords(null, ins.improvement.peak, q, platform)));
  item('Schuler period', span('ins.schuler_period', ins.schuler_period, q('time', ins.schuler_period)));
  const pair = (mode) => `x ${q('position', p[mode].position[0])}, z ${q('position', p[mode].position[2])}`;
  item('Open loop (no Schuler loop) at T', document.createTextNode(`fixed ${pair('fixed')}; rotating ${pair('rotating')}`));
  warnings.replaceChildren();
  for (const w of ins.warnings) warnings.append(el('li', {}, w));
  warnings.hidden = ins.warnings.length === 0;
}

// Which source dominates the INS errors at T, rotating and fixed: each
// source alone (they add up to the total), the dominant one named.
export function renderInsBreakdown(table, line, ins) {
  clearTable(table);
  const thead = document.createElement('thead');
  const h = document.createElement('tr');
  for (const t of ['Source', 'Rotating N', 'Rotating E', 'Rotating ‖δr‖', 'Fixed N', 'Fixed E', 'Fixed ‖δr‖']) h.append(textCell(t, 'th'));
  thead.append(h);
  const body = document.createElement('tbody');
  const { rotating, fixed } = ins.by_source;
  for (const [k, name] of INS_SOURCES) {
    const tr = document.createElement('tr');
    const marks = [rotating.dominant === k ? 'rotating' : '', fixed.dominant === k ? 'fixed' : ''].filter(Boolean);
    if (marks.length) tr.className = 'dominant';
    tr.append(textCell(marks.length ? `${name} (dominant: ${marks.join(', ')})` : name, 'th'));
    for (const [mode, parts] of [['rotating', rotating], ['fixed', fixed]]) {
      const n = parts[k];
      const scale = n.horizontal;
      tr.append(cell(`ins.by_source.${mode}.${k}.position.north`, n.position[0], 'position', scale));
      tr.append(cell(`ins.by_source.${mode}.${k}.position.east`, n.position[1], 'position', scale));
      tr.append(cell(`ins.by_source.${mode}.${k}.horizontal`, n.horizontal, 'position'));
    }
    body.append(tr);
  }
  table.append(thead, body);
  line.replaceChildren();
  const name = (mode) => {
    const s = document.createElement('strong');
    const id = ins.by_source[mode].dominant;
    s.dataset.key = `ins.by_source.${mode}.dominant`;
    s.dataset.value = id ?? '';
    s.textContent = id ? INS_SOURCE_LABELS[id].toLowerCase() : 'none (no error source)';
    return s;
  };
  line.append('Dominant source at T: rotating, ', name('rotating'), '; fixed, ', name('fixed'), '.');
}
