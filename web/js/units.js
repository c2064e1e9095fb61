// Units at the page's edge: the one table of conversions to SI, and the
// display formatting of results. The library works in SI only.

// kind → [{id, label, si}] where value_SI = value × si, the first SI
// itself: the library's one table (`units()`), set at boot by `useUnits`.
export const UNITS = {};

// Takes the library's unit table (`units()`), and with it the factors the
// display of accelerations uses.
export function useUnits(table) {
  for (const k of Object.keys(UNITS)) delete UNITS[k];
  for (const [kind, list] of Object.entries(table)) UNITS[kind] = list.map((u) => ({ id: u.id, label: u.label, si: u.si }));
  const si = (id) => unitOf('acceleration', id).si;
  DISPLAY.acceleration = [
    { unit: 'µg', si: si('ug'), from: 0 },
    { unit: 'mg', si: si('mg'), from: si('mg') },
    { unit: 'm/s²', si: 1, from: 1 },
  ];
}

export function unitOf(kind, id) {
  const list = UNITS[kind];
  return list ? list.find((u) => u.id === id) : undefined;
}

export function toSI(kind, id, value) {
  const u = unitOf(kind, id);
  if (!u) throw new Error(`unknown unit ${id} for ${kind}`);
  return value * u.si;
}

export function fromSI(kind, id, value) {
  const u = unitOf(kind, id);
  if (!u) throw new Error(`unknown unit ${id} for ${kind}`);
  return value / u.si;
}

// A number as typed: plain decimal or exponent notation, nothing else.
const NUMBER = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;

export function parseNumber(text) {
  const t = String(text).trim();
  return NUMBER.test(t) ? Number(t) : NaN;
}

// Shortest text that round-trips a converted value well enough to type again.
export function numberText(v) {
  if (!Number.isFinite(v)) return '';
  if (v === 0) return '0';
  const s = Number(v.toPrecision(12)).toString();
  return s;
}

// A unit change converts a typed number once: its exact SI value is kept
// beside the text and unit it is shown in, and read back while both are
// unchanged (converting the shown text back would add the display's
// rounding: 42894.2871 s shown as 714.904785 min is 42894.287099999994 s).
// `key` names the field.
const kept = new Map();

// The SI value of `text` typed in `unit` (NaN when it is no number).
export function siOf(key, text, kind, unit) {
  const k = kept.get(key);
  if (k && k.text === text && k.unit === unit) return k.si;
  const n = parseNumber(text);
  return Number.isFinite(n) ? toSI(kind, unit, n) : NaN;
}

// `text` in unit `from` as shown in unit `to`, its SI value kept.
export function convertText(key, text, kind, from, to) {
  const si = siOf(key, text, kind, from);
  if (!Number.isFinite(si)) return text;
  const shown = numberText(fromSI(kind, to, si));
  kept.set(key, { text: shown, unit: to, si });
  return shown;
}

// Display: `value` in SI → {text, unit} with a readable scale, 4 significant digits.
const DISPLAY = {
  velocity: [{ unit: 'm/s', si: 1, from: 0 }],
  position: [
    { unit: 'm', si: 1, from: 0 },
    { unit: 'km', si: 1e3, from: 1e3 },
  ],
  // µg, mg and m/s², from the library's table (`useUnits`).
  acceleration: [],
  // Gyro drifts: °/h, and °/s from 1 °/s.
  drift: [
    { unit: '°/h', si: Math.PI / 180 / 3600, from: 0 },
    { unit: '°/s', si: Math.PI / 180, from: Math.PI / 180 },
  ],
  // The library's rule (`angleUnits()`), set at boot by `useAngleUnits`.
  angle: [{ unit: 'rad', si: 1, from: 0 }],
  // The library's rule (`timeUnits()`), set at boot by `useTimeUnits`.
  time: [{ unit: 's', si: 1, from: 0 }],
};

// Shows times as the library's charts do: `units` is its `timeUnits()`.
export function useTimeUnits(units) {
  DISPLAY.time = units.map((u) => ({ unit: u.name, si: u.seconds, from: u.from }));
}

// Shows attitude errors as the library's INS charts do: `units` is its `angleUnits()`.
export function useAngleUnits(units) {
  DISPLAY.angle = units.map((u) => ({ unit: u.name, si: u.radians, from: u.from }));
}

export function displayUnit(quantity, magnitude) {
  const steps = DISPLAY[quantity];
  let pick = steps[0];
  for (const s of steps) if (Math.abs(magnitude) >= s.from) pick = s;
  return pick;
}

// One formatter per digit count: toLocaleString with options builds a new
// Intl.NumberFormat on every call, tens of µs each, and a page of tables
// and read-outs makes hundreds of calls at a time.
const FORMATS = new Map();
function formatter(digits) {
  if (!FORMATS.has(digits)) FORMATS.set(digits, new Intl.NumberFormat('en-US', { maximumSignificantDigits: digits }));
  return FORMATS.get(digits);
}

export function formatNumber(v, digits = 4) {
  if (v === null || v === undefined || !Number.isFinite(v)) return '—';
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e-3 && a < 1e7) return formatter(digits).format(Number(v.toPrecision(digits)));
  return v.toExponential(digits - 1);
}

export function formatQuantity(quantity, si, scaleFor = si) {
  if (si === null || si === undefined || !Number.isFinite(si)) return { text: '—', unit: '' };
  const u = displayUnit(quantity, scaleFor);
  return { text: formatNumber(si / u.si), unit: u.unit };
}

// A permalink's strict checks, shared by every panel's reader: why an entry
// is refused, or null when it is fine.
export function numberError(name, raw) {
  return Number.isFinite(parseNumber(raw)) ? null : `${name} is not a number`;
}

export function unitError(name, kind, id) {
  return UNITS[kind].some((u) => u.id === id) ? null : `unknown unit for ${name}`;
}
