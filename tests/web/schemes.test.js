// Old permalinks naming a retired scheme preset, read with the library's
// own lists (the built package, dist/pkg): the link's sequence opens as a
// custom scheme with a note; without its scheme text, the retired scheme.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { library } from './library.js';
import { simFromLink } from '../../web/js/simulation/link.js';
import { CUSTOM } from '../../web/js/simulation/settings.js';

const rotmod = await library();

const entries = {
  sim_rate: '50', sim_runs: '1', sim_seed: '7', sim_points: '300',
  sim_vrw: '0', sim_vrw_u: 'm/s/rth', sim_bi: '0', sim_bi_u: 'ug', sim_bi_tau: '100', sim_bi_tau_u: 's',
  sim_brw: '0', sim_brw_u: 'ug/rts', sim_tilt_x: '0', sim_tilt_x_u: 'arcsec', sim_tilt_z: '0', sim_tilt_z_u: 'arcsec',
};

test('a link naming a retired preset opens its old sequence as a custom scheme', () => {
  const ids = rotmod.schemePresets(0.63).map((s) => s.id);
  const retired = rotmod.retiredSchemes();
  assert.deepEqual(retired.map((r) => r.id), ['eight', 'sixteen']);
  for (const old of retired) {
    assert.ok(!ids.includes(old.id), `${old.id} is no longer offered`);
    const text = JSON.stringify(old.scheme);
    const read = simFromLink(new URLSearchParams({ ...entries, sim_preset: old.id, sim_scheme: text }), ids, retired);
    assert.equal(read.error, undefined);
    assert.equal(read.sim.sim_preset, CUSTOM);
    assert.equal(read.sim.sim_scheme, text);
    assert.match(read.note, new RegExp(`“${old.label.replace(/[()]/g, '\\$&')}”`));
    // The old sequence is the library's: it runs as a custom scheme.
    const sim = { bias: [0, 0, 0], omega: 0.63, duration: 600, specific_force: [0, 9.80665, 0],
      simulation: { sample_rate: 10, rotation: JSON.parse(read.sim.sim_scheme), runs: 1, points: 8 } };
    assert.ok(rotmod.simulateOne(sim, () => {}).final, old.id);
    const bare = new URLSearchParams({ ...entries, sim_preset: old.id });
    const alone = simFromLink(bare, ids, retired);
    assert.equal(alone.sim.sim_scheme, text);
  }
  // An id that never was a preset is still refused.
  assert.match(simFromLink(new URLSearchParams({ ...entries, sim_preset: 'spiral', sim_scheme: '{}' }), ids, retired).error, /unknown sim_preset/);
});
