// Every SVG export of the WASM build, where there is no DOM (Node, as in a
// worker or an embedding without a page): each returns a whole document
// with its axis text, the same on a second call — plotters' WASM font code
// would measure each label through `window.document` and trap here
// (crate/src/chart/measured.rs). Runs on the built package (dist/pkg).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const pkg = new URL('../../dist/pkg/', import.meta.url);
const rotmod = await import(new URL('rotmod.js', pkg));
rotmod.initSync({ module: readFileSync(new URL('rotmod_bg.wasm', pkg)) });

const TABLE2 = { bias: [0.023, 0, 0.013], omega: 0.63, duration: 5400, specific_force: [0, 9.80665, 0] };
const INS = { latitude: 0.87, gyro: { bias: [1e-7, 2e-7, 3e-7] } };
const SIM = {
  ...TABLE2, duration: 600,
  simulation: {
    sample_rate: 10, rotation: { kind: 'continuous', rate: 0.63 }, runs: 1, points: 200,
    compare: [{ kind: 'reversing', rate: 0.63, turns: 1 }],
  },
};
const SIZE = { ...TABLE2, requirement: { position: 1000 } };

function document(svg, what) {
  assert.equal(typeof svg, 'string', what);
  assert.match(svg, /^<svg[^>]*width="1000"[^>]*height="500"/, what);
  assert.match(svg, /<\/svg>\s*$/, what);
  const labels = svg.match(/<text[^>]*>[^<]+<\/text>/g) ?? [];
  assert.ok(labels.length >= 5, `${what}: ${labels.length} labels`);
}

test('every SVG export draws without a DOM', () => {
  const sim = rotmod.simulateOne(SIM, () => {});
  const rows = rotmod.compareSchemes(SIM, () => {});
  const calls = {
    chartSvg: () => rotmod.chartSvg(TABLE2, { quantity: 'position' }, 1000, 500),
    insChartSvg: () => rotmod.insChartSvg({ ...TABLE2, ins: INS }, { shown: 'position' }, 1000, 500),
    simulationSvg: () => rotmod.simulationSvg(SIM, { single: sim }, { quantity: 'position', axis: 0, log: false, beside: true }, 1000, 500),
    schemesSvg: () => rotmod.schemesSvg(rows, { labels: ['continuous', 'reversing'] }, 1000, 500),
    sizingRateSvg: () => rotmod.sizingRateSvg(SIZE, { scale: 1 }, 1000, 500),
    sizingTimeSvg: () => rotmod.sizingTimeSvg(SIZE, { scale: 1 }, 1000, 500),
    sizingHeatmapSvg: () => rotmod.sizingHeatmapSvg(SIZE, 1000, 500),
    sensorsSvg: () => rotmod.sensorsSvg(SIZE, { sensors: ['stim300', 'hg1700'], scale: 1 }, 1000, 500),
  };
  const exported = Object.keys(rotmod).filter((k) => k.endsWith('Svg')).sort();
  assert.deepEqual(Object.keys(calls).sort(), exported, 'every SVG export is drawn here');
  for (const [name, call] of Object.entries(calls)) {
    const first = call();
    document(first, name);
    assert.equal(call(), first, `${name}: the same document twice`);
  }
});
