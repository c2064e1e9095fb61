// The simulation panel's estimates: the probe it times before a kind of
// job's first estimate, against the library's own count of that job's
// work, and what an estimate says of how it was made.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Timing, kindOf, probeOf, PROBE_PAST_S } from '../../web/js/simulation/timing.js';
import { library } from './library.js';

const rotmod = await library();

const noise = { vrw: [1e-3, 1e-3, 1e-3], bias_instability: [1e-4, 1e-4, 1e-4], correlation_time: [50, 50, 50] };
const job = (simulation, extra = {}) => ({
  bias: [0.023, 0, 0.013], omega: 0.63, duration: 5400, specific_force: [0, 9.80665, 0], ...extra,
  simulation: { sample_rate: 100, rotation: { kind: 'continuous', rate: 0.63 }, runs: 300, points: 200, seed: 1, noise, ...simulation },
});

// A probe is the same job on a shorter mission, with about the work asked
// of it by the library's count, and never more than the job's.
test('a probe is the same job on a shorter mission', () => {
  const workOf = (which) => (input) => rotmod.simulationWork(input)[which];
  const cases = [
    [job({ method: 'samples' }), 'run', 2],
    [job({ method: 'grid' }), 'run', 2],
    [job({ method: 'samples', runs: 100 }), 'run', 4],
    [job({ method: 'grid', runs: 1 }), 'run', 1],
    [job({ method: 'samples' }, { ins: { latitude: 0.87 } }), 'run', 2],
    [job({ method: 'grid', compare: [{ kind: 'fixed' }, { kind: 'reversing', rate: 0.63, turns: 1 }] }), 'compare', 2],
  ];
  for (const [input, which, workers] of cases) {
    const target = Timing.probeSteps(workers);
    const probe = probeOf(input, target, workOf(which));
    const work = rotmod.simulationWork(input);
    const probed = rotmod.simulationWork(probe);
    const what = `${kindOf(input, work.noisy, which)} on ${workers}`;
    assert.equal(kindOf(probe, probed.noisy, which), kindOf(input, work.noisy, which), what);
    assert.ok(probed[which] <= work[which], `${what}: ${probed[which]} ≤ ${work[which]}`);
    assert.ok(probed[which] <= 1.05 * target, `${what}: ${probed[which]} steps for ${target}`);
    // Short enough to matter only where the job itself is long.
    if (work[which] > 4 * target) assert.ok(probed[which] >= 0.5 * target, `${what}: ${probed[which]} steps for ${target}`);
    // Only the mission is shorter: the runs, the grid and the workers are the job's.
    assert.ok(probe.duration <= input.duration, what);
    assert.deepEqual({ ...probe, duration: 0 }, { ...input, duration: 0 }, what);
  }
});

test('an estimate says how it was made; a probe never replaces a timed job', () => {
  const t = new Timing();
  const kind = 'open run samples noisy runs';
  const guess = t.estimate(kind, 1e9, 2);
  assert.equal(guess.how, 'guess');
  assert.ok(t.wantsProbe(kind, 2, guess.t));
  assert.ok(!t.wantsProbe(kind, 2, PROBE_PAST_S / 2), 'a short job is not probed');
  t.record(kind, 2, 1e7, 2, 'probe');
  assert.deepEqual(t.estimate(kind, 1e8, 2), { t: 20, how: 'probe' });
  assert.ok(!t.wantsProbe(kind, 2, 20));
  // Other workers or another kind are not timed by it.
  assert.equal(t.estimate(kind, 1e8, 1).how, 'guess');
  assert.equal(t.estimate('ins run samples noisy runs', 1e8, 2).how, 'guess');
  t.record(kind, 2, 1e7, 1, 'run');
  t.record(kind, 2, 1e7, 4, 'probe');
  assert.deepEqual(t.estimate(kind, 1e8, 2), { t: 10, how: 'run' });
  t.fit(kind, 2, { steps: 1e7, elapsed: 3 }, { steps: 5e6, elapsed: 2 });
  assert.deepEqual(t.estimate(kind, 1e8, 2), { t: 10, how: 'run' }, 'a timed job is not replaced by probes');
});

// Two probes at two lengths: the steps' time is their difference, the rest
// a fixed cost that a long job pays once, not on every step.
test('two probes give a fixed cost and a rate; noise without a slope gives a rate', () => {
  const t = new Timing();
  const kind = 'ins run grid noisy runs';
  // 0.2 s fixed, 1e7 steps a second.
  t.fit(kind, 2, { steps: 1e7, elapsed: 1.2 }, { steps: 5e6, elapsed: 0.7 });
  const e = t.estimate(kind, 1e8, 2);
  assert.equal(e.how, 'probe');
  assert.ok(Math.abs(e.t - 10.2) < 1e-9, `${e.t}`);
  // The order of the two does not matter.
  const u = new Timing();
  u.fit(kind, 2, { steps: 5e6, elapsed: 0.7 }, { steps: 1e7, elapsed: 1.2 });
  assert.ok(Math.abs(u.estimate(kind, 1e8, 2).t - 10.2) < 1e-9);
  // A fixed cost past a quarter of the longer probe (the shorter
  // stalled): the steps keep three quarters of the longer's time.
  const w = new Timing();
  w.fit(kind, 2, { steps: 1e7, elapsed: 1.0 }, { steps: 5e6, elapsed: 0.9 });
  assert.ok(Math.abs(w.estimate(kind, 1e8, 2).t - (0.25 + 7.5)) < 1e-9, `${w.estimate(kind, 1e8, 2).t}`);
  // The shorter took longer (the machine stalled): the longer's own rate.
  const v = new Timing();
  v.fit(kind, 2, { steps: 1e7, elapsed: 1.0 }, { steps: 5e6, elapsed: 1.2 });
  assert.ok(Math.abs(v.estimate(kind, 1e8, 2).t - 10) < 1e-9);
});
