// The sizing panel's words for the schemes against the budget, from the
// library's verdicts (the built package, dist/pkg): which schemes keep
// within the budget and at which rates, built from the numbers, so the
// words change when the numbers do; and the scheme's permalink entry.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { library } from './library.js';
import { schemeLines } from '../../web/js/sizing/answers.js';
import { sizingFromLink, defaultSizing } from '../../web/js/sizing/settings.js';

const rotmod = await library();

// 200 µg, 0.004 °/h and 10 ppm on the vertical gyro's scale factor, 30 min.
const scenario = {
  bias: [2e-4, 0, 2e-4], omega: 0.63, duration: 1800, specific_force: [0, 9.80665, 0],
  ins: { latitude: 0.8727, gyro: { bias: [2e-8, 0, 2e-8], scale_factor: [0, 1e-5, 0] } },
};

test('the schemes sentence names the schemes that meet the budget, and those that do not, from the verdicts', () => {
  const requirement = { position: 100, max_duration: 86400 };
  const rows = rotmod.schemePresets(0.63).map((p) => ({
    id: p.id, label: p.label, v: rotmod.sizeScheme({ ...scenario, requirement, simulation: { rotation: { preset: p.id } } }),
  }));
  const meets = rows.filter((r) => r.v.meets);
  const fails = rows.filter((r) => !r.v.meets);
  assert.ok(meets.length > 0 && fails.length > 0, 'some schemes meet 100 m and some do not');
  for (const r of rows) assert.equal(r.v.meets, r.v.peaks.position <= 100, `${r.id}: meets is its peak against the budget`);
  const line = schemeLines(rows, '100 m', '30 min');
  const [within, without] = line.split('Not within it:');
  for (const r of meets) assert.ok(within.includes(r.label), `${r.label} is said to meet it: ${line}`);
  for (const r of fails) assert.ok(without.includes(r.label), `${r.label} is said not to: ${line}`);
  assert.ok(within.startsWith('Within 100 m over 30 min'), line);
  // A scheme with a band says at which rates, in the library's numbers.
  const rev = rows.find((r) => r.id === 'reversing');
  const [lo, hi] = rev.v.rate.band;
  assert.ok(line.includes(`${Number(lo.toPrecision(3))} rad/s`) && line.includes(`${Number(hi.toPrecision(3))} rad/s`), line);
  // Other numbers, other words: the same rows with every verdict failing.
  const none = schemeLines(rows.map((r) => ({ ...r, v: { ...r.v, meets: false } })), '100 m', '30 min');
  assert.ok(!none.includes('Within 100 m'), none);
  for (const r of rows) assert.ok(none.includes(r.label), none);
});

test('the scheme sized is in the link: a preset id, continuous rotation without it, an unknown id refused', () => {
  const ids = rotmod.schemePresets(0.63).map((p) => p.id);
  const presetIds = rotmod.presets().map((p) => p.id);
  assert.equal(sizingFromLink(new URLSearchParams(), presetIds, ids).sizing.scheme, defaultSizing().scheme);
  assert.equal(defaultSizing().scheme, 'continuous');
  assert.equal(sizingFromLink(new URLSearchParams({ sz_scheme: 'dual8' }), presetIds, ids).sizing.scheme, 'dual8');
  assert.match(sizingFromLink(new URLSearchParams({ sz_scheme: 'spiral' }), presetIds, ids).error, /unknown sz_scheme/);
});
