// Units at the page's edge: the one table of conversions to SI, and the
// display formatting of results. The library works in SI only.

const G0 = 9.80665;

// kind → [{id, label, si}] where value_SI = value × si. The first is SI itself.
export const UNITS = {
  acceleration: [
    { id: 'm/s2', label: 'm/s²', si: 1 },
    { id: 'mg', label: 'mg', si: 1e-3 * G0 },
    { id: 'ug', label: 'µg', si: 1e-6 * G0 },
    { id: 'g', label: 'g', si: G0 },
  ],
  ratio: [
    { id: '1', label: '—', si: 1 },
    { id: 'ppm', label: 'ppm', si: 1e-6 },
    { id: '%', label: '%', si: 1e-2 },
  ],
  angle: [
    { id: 'rad', label: 'rad', si: 1 },
    { id: 'mrad', label: 'mrad', si: 1e-3 },
    { id: 'deg', label: 'deg', si: Math.PI / 180 },
    { id: 'arcsec', label: 'arcsec', si: Math.PI / 648000 },
  ],
  rate: [
    { id: 'rad/s', label: 'rad/s', si: 1 },
    { id: 'deg/s', label: '°/s', si: Math.PI / 180 },
    { id: 'rpm', label: 'rpm', si: (2 * Math.PI) / 60 },
  ],
  // Gyro errors and the Earth rate: small angular rates.
  drift: [
    { id: 'rad/s', label: 'rad/s', si: 1 },
    { id: 'deg/h', label: '°/h', si: Math.PI / 180 / 3600 },
    { id: 'deg/s', label: '°/s', si: Math.PI / 180 },
    { id: 'urad/s', label: 'µrad/s', si: 1e-6 },
  ],
  time: [
    { id: 's', label: 's', si: 1 },
    { id: 'min', label: 'min', si: 60 },
    { id: 'h', label: 'h', si: 3600 },
  ],
  // Error budgets.
  distance: [
    { id: 'm', label: 'm', si: 1 },
    { id: 'km', label: 'km', si: 1e3 },
    { id: 'nmi', label: 'nmi', si: 1852 },
  ],
  speed: [
    { id: 'm/s', label: 'm/s', si: 1 },
    { id: 'km/h', label: 'km/h', si: 1 / 3.6 },
    { id: 'kn', label: 'kn', si: 1852 / 3600 },
  ],
  // White-noise density (velocity random walk): m/s/√s = m/s²/√Hz.
  density: [
    { id: 'm/s/rts', label: 'm/s/√s', si: 1 },
    { id: 'm/s/rth', label: 'm/s/√h', si: 1 / 60 },
    { id: 'ug/rtHz', label: 'µg/√Hz', si: 1e-6 * G0 },
    { id: 'ft/s/rth', label: 'ft/s/√h', si: 0.3048 / 60 },
  ],
  // Gyro angle random walk (white rate noise): rad/√s = rad/s/√Hz.
  arw: [
    { id: 'rad/rts', label: 'rad/√s', si: 1 },
    { id: 'deg/rth', label: '°/√h', si: Math.PI / 180 / 60 },
    { id: 'deg/s/rtHz', label: '°/s/√Hz', si: Math.PI / 180 },
  ],
  // Gyro rate random walk: density of the gyro bias's driving white noise.
  rrw: [
    { id: 'rad/s/rts', label: 'rad/s/√s', si: 1 },
    { id: 'deg/h/rth', label: '°/h/√h', si: Math.PI / 180 / 3600 / 60 },
  ],
  // Bias random walk: density of the bias's driving white noise, m/s²/√s.
  walk: [
    { id: 'm/s2/rts', label: 'm/s²/√s', si: 1 },
    { id: 'ug/rts', label: 'µg/√s', si: 1e-6 * G0 },
    { id: 'm/s/h/rth', label: 'm/s/h/√h', si: 1 / 216000 },
  ],
};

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

// Display: `value` in SI → {text, unit} with a readable scale, 4 significant digits.
const DISPLAY = {
  velocity: [{ unit: 'm/s', si: 1, from: 0 }],
  position: [
    { unit: 'm', si: 1, from: 0 },
    { unit: 'km', si: 1e3, from: 1e3 },
  ],
  acceleration: [
    { unit: 'µg', si: 1e-6 * G0, from: 0 },
    { unit: 'mg', si: 1e-3 * G0, from: 1e-3 * G0 },
    { unit: 'm/s²', si: 1, from: 1 },
  ],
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
