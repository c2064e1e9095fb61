// The page's worker pool, in Node: how jobs are shared and which workers
// a cancel ends (fake workers answering as jobs.js does).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Pool, Runner, shares } from '../../web/js/runner.js';

test('shares cover 0..total once, in order, as evenly as can be', () => {
  for (const total of [1, 2, 3, 7, 11, 1000]) {
    for (const n of [1, 2, 3, 4, 7, 64]) {
      const s = shares(total, n);
      assert.equal(s.length, Math.min(n, total));
      let next = 0;
      for (const { first, count } of s) {
        assert.equal(first, next);
        assert.ok(count >= Math.floor(total / s.length) && count <= Math.ceil(total / s.length));
        next = first + count;
      }
      assert.equal(next, total);
    }
  }
});

test('shares start on multiples of the grain and cover 0..total once', () => {
  for (const total of [1, 63, 64, 65, 130, 1000, 10000]) {
    for (const n of [1, 2, 3, 8]) {
      const s = shares(total, n, 64);
      assert.equal(s.length, Math.min(n, Math.ceil(total / 64)));
      let next = 0;
      for (const { first, count } of s) {
        assert.equal(first, next);
        assert.equal(first % 64, 0);
        assert.ok(count > 0);
        next = first + count;
      }
      assert.equal(next, total);
    }
  }
  // A grain of one is the even split.
  assert.deepEqual(shares(11, 3, 1), shares(11, 3));
});

// A worker that answers a job after `delay` ms: its share's runs back as
// 'values' (one number a run, the run's index), or the message itself.
class FakeWorker {
  constructor(log) {
    this.log = log;
    this.ended = false;
    log.started += 1;
  }

  postMessage(m) {
    // With the simulations under way when it was posted, where a test asks.
    this.log.jobs.push({ ...m, busy: this.log.pool ? this.log.pool.busy : 0, worker: this });
    setTimeout(() => {
      // A worker with no handler drops its answers, as a real one does.
      if (this.ended || !this.onmessage) return;
      this.onmessage({ data: { id: m.id, type: 'progress', done: 1, total: 2 } });
      const out = m.kind === 'runs'
        ? { values: Float64Array.from({ length: m.count }, (_, i) => m.first + i), finals: new Float64Array(0) }
        : m.kind === 'compare' ? [m.input.simulation.rotation, ...m.input.simulation.compare]
          : m.kind === 'size' ? { answers: m.inputs.map((x) => x.toUpperCase()), grid: m.grid ? `cells of ${m.grid}` : null, schemes: m.schemes.map(({ k, input }) => ({ k, out: `${input}!` })), compared: m.compared.map(({ k, input }) => ({ k, out: `${input}?` })), rates: m.rates.map(({ k, input }) => ({ k, out: `${input}~` })) } : m;
      this.onmessage({ data: { id: m.id, type: 'done', out } });
    }, this.log.delay);
  }

  terminate() {
    this.ended = true;
    this.log.ended += 1;
  }
}

function pool(size, delay = 1) {
  const log = { started: 0, ended: 0, jobs: [], delay };
  const p = new Pool(() => new FakeWorker(log), size);
  return { p, log };
}

test('Monte Carlo shares go to the pool\'s workers and come back in run order', async () => {
  const { p, log } = pool(3);
  const r = new Runner(p);
  const fractions = [];
  const { stats } = await r.run({ simulation: { runs: 10 } }, (f) => fractions.push(f));
  // The statistics job gets every run's values in run order.
  assert.deepEqual([...stats.values], [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]);
  assert.equal(log.started, 3);
  assert.deepEqual(log.jobs.filter((j) => j.kind === 'runs').map((j) => [j.first, j.count]), [[0, 3], [3, 3], [6, 4]]);
  assert.ok(fractions.every((f) => f >= 0 && f <= 1));
  // The workers are back in the pool: a second job starts none.
  await r.run({ simulation: { runs: 4 } }, () => {});
  assert.equal(log.started, 3);
});

test('the comparison\'s schemes are shared out and their rows kept in order', async () => {
  const { p } = pool(2);
  const rows = await new Runner(p).compare({ simulation: { rotation: 'a', compare: ['b', 'c', 'd', 'e'] } }, () => {});
  assert.deepEqual(rows, ['a', 'b', 'c', 'd', 'e']);
});

test('sizing: the inputs over every worker, the heat map with the first, the schemes, compared sensors and bands over all, in order', async () => {
  const { p, log } = pool(3);
  const out = await new Runner(p).size(['x', 'y', 'z'], ['a', 'b', 'c', 'd'], ['s', 't'], ['x']);
  const jobs = log.jobs.filter((j) => j.kind === 'size');
  assert.deepEqual(jobs.map((j) => j.rates.map((c) => c.input)), [[], [], ['x']], 'the band from the last worker');
  assert.ok(jobs.every((j) => j.bandApart), 'the answers leave the band to it');
  assert.deepEqual(out.rates, ['x~']);
  assert.equal(jobs.length, 3);
  assert.equal(jobs[0].grid, 'x');
  assert.deepEqual(jobs.map((j) => j.inputs), [['x'], ['y'], ['z']]);
  assert.deepEqual(jobs.map((j) => j.compared.map((c) => c.input)), [[], ['t'], ['s']], 'the compared sensors from the last worker back');
  assert.deepEqual(out.compared, ['s?', 't?']);
  assert.ok(jobs.every((j) => j.schemes.length >= 1), 'every worker takes schemes');
  assert.deepEqual(out.answers, ['X', 'Y', 'Z']);
  assert.equal(out.grid, 'cells of x');
  assert.deepEqual(out.schemes.map((v) => v.out), ['a!', 'b!', 'c!', 'd!']);
});

test('a cancel ends that runner\'s workers only; the others serve on', async () => {
  const { p, log } = pool(2, 50);
  const [a, b] = [new Runner(p), new Runner(p)];
  const slow = a.compute('predict', {});
  const other = b.compute('predict', {});
  a.cancel();
  assert.equal(log.ended, 1);
  // The other runner's job finishes; the cancelled one never does.
  assert.ok(await other);
  const settled = await Promise.race([slow.then(() => 'done'), new Promise((r) => setTimeout(() => r('pending'), 100))]);
  assert.equal(settled, 'pending');
  // The next job takes the other runner's worker, given back idle.
  await a.compute('predict', {});
  assert.deepEqual([log.started, log.ended], [2, 1]);
});

test('a simulation stops background jobs, which run again after it, never beside it', async () => {
  const { p, log } = pool(2, 30);
  log.pool = p;
  const sizer = new Runner(p, { background: true });
  const sim = new Runner(p);
  const sizing = sizer.size(['x', 'y']);
  await new Promise((r) => setTimeout(r, 5));
  const { stats } = await sim.run({ simulation: { runs: 4 } }, () => {});
  assert.deepEqual([...stats.values], [0, 1, 2, 3]);
  // The sizing job's two workers were ended when the simulation began…
  assert.equal(log.ended, 2);
  // Spares were started beside the sizing and warmed, and the
  // simulation's runs went to them rather than to cold ones.
  const warmed = new Set(log.jobs.filter((j) => j.kind === 'warm').map((j) => j.worker));
  const runs = log.jobs.filter((j) => j.kind === 'runs');
  assert.equal(runs.length, 2);
  assert.ok(runs.every((j) => warmed.has(j.worker)), 'the runs went to warmed spares');
  // …and no sizing job was posted while it ran, where the simulation's were.
  assert.ok(log.jobs.filter((j) => j.kind === 'size').every((j) => j.busy === 0));
  assert.ok(log.jobs.filter((j) => j.kind !== 'size' && j.kind !== 'warm').every((j) => j.busy === 1));
  // It runs again after, whole, and answers as if never stopped.
  assert.deepEqual(await sizing, { answers: ['X', 'Y'], grid: 'cells of x', schemes: [], compared: [], rates: [] });
  assert.ok(log.jobs.filter((j) => j.kind === 'size').every((j) => !j.bandApart), 'no band apart: the answers scan it');
  assert.equal(log.jobs.filter((j) => j.kind === 'size').length, 4);
});

test('a background job cancelled while waiting for a simulation never starts', async () => {
  const { p, log } = pool(2, 30);
  const sizer = new Runner(p, { background: true });
  const running = new Runner(p).run({ simulation: { runs: 2 } }, () => {});
  const sizing = sizer.size(['x']);
  sizer.cancel();
  await running;
  const settled = await Promise.race([sizing.then(() => 'done'), new Promise((r) => setTimeout(() => r('pending'), 100))]);
  assert.equal(settled, 'pending');
  assert.equal(log.jobs.filter((j) => j.kind === 'size').length, 0);
});
