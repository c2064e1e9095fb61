// The WASM facade against hostile callers (issue 14): every exported
// function is called with values that throw when read (getters, Proxy
// traps, revoked proxies, cycles, BigInts), with wrong types in every
// argument and with numbers past its ranges. Each call must throw an
// `Error` whose message is one printable line, or return; none may trap,
// and after all of them a valid call still gives the numbers it gave
// first. Runs on the built package (dist/pkg, `cargo xtask build`);
// ROTMOD_FUZZ_CALLS sets the number of calls (`cargo xtask fuzz`).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';

const pkg = new URL('../../dist/pkg/', import.meta.url);
const rotmod = await import(new URL('rotmod.js', pkg));
const wasm = rotmod.initSync({ module: readFileSync(new URL('rotmod_bg.wasm', pkg)) });

const CALLS = Number(process.env.ROTMOD_FUZZ_CALLS || 3000);

// One huge array, shared by the hostile calls (made once: 80 MB).
const HUGE = new Float64Array(1e7);

const TABLE2 = {
  bias: [0.023, 0, 0.013], omega: 0.63, duration: 5400, specific_force: [0, 9.80665, 0],
};
const SIM = {
  ...TABLE2, duration: 60,
  simulation: { sample_rate: 10, rotation: { kind: 'continuous', rate: 0.63 }, runs: 2, points: 8 },
};
const SIZE = { ...TABLE2, requirement: { position: 1000 } };

// A seeded generator, so that a failure repeats.
function generator(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function throwing(what) {
  return {
    duration: 1,
    get bias() { throw what; },
  };
}

// Values that break a naive reader, built fresh for each call.
const HOSTILE = [
  () => throwing('boom'),
  () => throwing(new Error('boom')),
  () => throwing(Symbol('boom')),
  () => throwing({ toString() { throw new Error('again'); } }),
  () => ({ duration: 1, ins: { get latitude() { throw new RangeError('deep'); } } }),
  () => new Proxy({}, { get() { throw new Error('trap'); } }),
  () => new Proxy({}, { ownKeys() { throw new Error('keys'); } }),
  () => new Proxy({}, { getPrototypeOf() { throw new Error('proto'); } }),
  () => new Proxy([], { get() { throw new Error('array trap'); } }),
  () => { const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy; },
  () => { const o = { duration: 1 }; o.self = o; return o; },
  () => ({ duration: 1n }),
  () => ({ duration: NaN }),
  () => ({ duration: 1, bias: [0, Infinity, 0] }),
  () => Symbol('s'),
  () => () => 1,
  () => 42,
  () => 'text',
  () => null,
  () => undefined,
  () => [1, 2, 3],
  () => ({ duration: 1, toJSON() { throw new Error('toJSON'); } }),
  () => new Array(600000).fill(1),
  () => 4294967295,
  () => -1,
  () => 1e300,
  () => ({}),
  () => new Float64Array(3),
  // Typed arrays as a page may hold them: detached (transferred to a
  // worker), on a shared buffer, huge, of another element type.
  () => { const a = new Float64Array(12); structuredClone(a.buffer, { transfer: [a.buffer] }); return a; },
  () => new Float64Array(new SharedArrayBuffer(96)),
  () => HUGE,
  () => new Float32Array(12),
  () => ({ omega: new Float64Array(1), duration: HUGE, velocity: HUGE, position: HUGE, fixed: HUGE, here: new Float64Array(2), axes: {} }),
];

const VALID = [() => structuredClone(TABLE2), () => structuredClone(SIM), () => structuredClone(SIZE)];

// Every export that takes arguments, with how many.
const FUNCTIONS = Object.entries(rotmod)
  // warmUp takes nothing to be hostile with (its own test is below).
  .filter(([name, f]) => typeof f === 'function' && !['default', 'initSync', 'start', 'warmUp'].includes(name))
  .map(([name, f]) => [name, f, Math.max(f.length, 1)]);

function oneLine(message) {
  return typeof message === 'string' && message.length > 0 && message.length < 700
    && ![...message].some((c) => c.charCodeAt(0) < 0x20 || c.charCodeAt(0) === 0x7f);
}

test('thousands of hostile calls leave the instance working, each an Error of one line', () => {
  const before = rotmod.predict(structuredClone(TABLE2));
  const random = generator(14);
  let threw = 0;
  let returned = 0;
  for (let n = 0; n < CALLS; n++) {
    const [name, f, arity] = FUNCTIONS[Math.floor(random() * FUNCTIONS.length)];
    const args = [];
    for (let i = 0; i < arity; i++) {
      const pool = random() < 0.6 ? HOSTILE : VALID;
      args.push(pool[Math.floor(random() * pool.length)]());
    }
    let result;
    try {
      result = f(...args);
      returned += 1;
    } catch (e) {
      threw += 1;
      assert.ok(e instanceof Error, `${name}: threw ${typeof e} ${String(e?.toString?.() ?? '')}`);
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name}: trapped: ${e.message}`);
      assert.ok(oneLine(e.message), `${name}: ${JSON.stringify(e.message)}`);
    }
    if (result && typeof result === 'object' && 'free' in result) result.free();
  }
  const after = rotmod.predict(structuredClone(TABLE2));
  assert.deepEqual(after, before);
  process.stderr.write(
    `fuzz facade: ${CALLS} calls over ${FUNCTIONS.length} functions, ${threw} refused, ${returned} returned, 0 traps\n`,
  );
});

test('a throwing getter is named by its path, not rethrown raw', () => {
  assert.throws(() => rotmod.predict(throwing('boom')), (e) => e instanceof Error
    && e.message === 'bias: cannot be read: boom');
  assert.throws(() => rotmod.predict({ duration: 1, ins: { get latitude() { throw new RangeError('deep'); } } }),
    (e) => e instanceof Error && e.message === 'ins.latitude: cannot be read: deep');
  assert.throws(() => rotmod.predict(new Proxy({}, { ownKeys() { throw new Error('keys'); } })),
    (e) => e instanceof Error && e.message === '(root): cannot be read: keys');
});

test('counts and axes of the wrong type or size are refused by name', () => {
  assert.throws(() => rotmod.sweep(TABLE2, 5, '1:2:2'), /^Error: omega: must be text/);
  assert.throws(() => rotmod.sweep(TABLE2, Symbol('x'), '1:2:2'), /^Error: omega: must be text/);
  assert.throws(() => rotmod.sweep(TABLE2, '0.1:1:3', {}), /^Error: duration: must be text/);
  const quiet = () => {};
  assert.throws(() => rotmod.simulateRuns(SIM, 4294967295, 2, quiet), /^Error: runs: 4294967295\.\.4294967297 is out of range/);
  assert.throws(() => rotmod.simulateRuns(SIM, 0, 4294967295, quiet), /^Error: runs: 0\.\.4294967295 is out of range/);
  const big = structuredClone(SIM);
  big.simulation.runs = 10000;
  big.simulation.points = 71583;
  assert.throws(() => rotmod.simulateRuns(big, 0, 1, quiet), /^Error: simulation\.points: 10000 runs × 71583 points keep/);
  assert.throws(() => rotmod.simulationStats(SIM, [1, 2], new Float64Array(2)), /^Error: values: must be a Float64Array/);
  assert.throws(() => rotmod.drawChart({}, TABLE2, {}), /^Error: canvas: must be a <canvas> element/);
  assert.throws(() => rotmod.predict(new Array(600000).fill(1)), /^Error: \(root\): a list of 600000 values; allowed: at most 1000000 bytes/);
});

test('warmUp runs and changes no later result', () => {
  const runs = (input) => rotmod.simulateRuns(structuredClone(input), 0, 2, () => {});
  const before = runs(SIM);
  const t0 = performance.now();
  assert.equal(rotmod.warmUp(), undefined);
  const ms = performance.now() - t0;
  assert.ok(ms < 10000, `warmUp took ${ms} ms`);
  const after = runs(SIM);
  assert.deepEqual([...after.values], [...before.values]);
  assert.deepEqual([...after.finals], [...before.finals]);
});

// A kept result draws as the one-shot call does, and refuses what it must:
// the same SVG from the handle and from simulationSvg; hostile options and
// inputs are Errors of one line; a freed handle refuses to draw.
test('a SimulationChart handle draws what simulationSvg draws, and refuses by name', () => {
  const one = { ...SIM, simulation: { ...SIM.simulation, runs: 1 } };
  const single = rotmod.simulateOne(structuredClone(one), () => {});
  const options = { quantity: 'position', axis: 0 };
  const chart = new rotmod.SimulationChart(structuredClone(one), { single });
  assert.equal(chart.svg(options, 600, 300), rotmod.simulationSvg(structuredClone(one), { single }, options, 600, 300));
  // Redrawn with other options, without the result crossing again.
  assert.equal(chart.svg({ ...options, axis: 2 }, 600, 300), rotmod.simulationSvg(structuredClone(one), { single }, { ...options, axis: 2 }, 600, 300));
  for (const bad of HOSTILE) {
    assert.throws(() => chart.svg(bad(), 600, 300), (e) => e instanceof Error && oneLine(e.message));
    assert.throws(() => new rotmod.SimulationChart(structuredClone(one), bad()), (e) => e instanceof Error && oneLine(e.message));
  }
  assert.throws(() => chart.svg({ ...options, axis: 3 }, 600, 300), /^Error: chart\.axis: 3 is out of range/);
  chart.free();
  assert.throws(() => chart.svg(options, 600, 300), (e) => e instanceof Error);
});

// The heat map's cells kept once: the handle made from a worker's grid
// (sizingGrid's) draws the SVG the one-shot call computes itself, and a
// grid that is not sizingGrid's is refused by the part that is wrong.
test('a SizingHeatmap handle from a worker\'s grid draws what sizingHeatmapSvg computes', () => {
  const grid = rotmod.sizingGrid(structuredClone(SIZE));
  const heat = new rotmod.SizingHeatmap(structuredClone(SIZE), grid);
  const svg = heat.svg(1000, 500);
  assert.equal(svg, rotmod.sizingHeatmapSvg(structuredClone(SIZE), 1000, 500));
  assert.equal(new rotmod.SizingHeatmap(structuredClone(SIZE)).svg(1000, 500), svg);
  // Another size, without the cells crossing again.
  assert.match(heat.svg(600, 300), /^<svg[^>]* width="600" height="300"/);
  // (No grid at all, null or undefined, is the one-shot's: computed here.)
  for (const bad of HOSTILE.filter((b) => b() != null)) {
    assert.throws(() => new rotmod.SizingHeatmap(structuredClone(SIZE), bad()), (e) => e instanceof Error && oneLine(e.message));
  }
  assert.throws(() => new rotmod.SizingHeatmap(structuredClone(SIZE), { ...grid, fixed: new Float64Array(3) }), /^Error: grid\.fixed: 3 values; allowed: \d+ \(2 × durations\)/);
  heat.free();
  assert.throws(() => heat.svg(1000, 500), (e) => e instanceof Error);
});

// A prediction kept once: its charts, SVG and read-outs come from the
// scenario as it was read, whatever becomes of the object passed in; an
// INS chart or read-out without INS settings, and hostile options, are
// refused by name; a freed handle refuses.
test('a Prediction handle keeps its scenario and refuses by name', () => {
  const scenario = structuredClone(TABLE2);
  const p = new rotmod.Prediction(scenario);
  const svg = p.svg({ quantity: 'position' }, 600, 300);
  const at = p.at(600);
  scenario.bias[0] = 1;
  assert.equal(p.svg({ quantity: 'position' }, 600, 300), svg);
  assert.deepEqual(p.at(600), at);
  assert.deepEqual(at, rotmod.at(structuredClone(TABLE2), 600));
  assert.deepEqual(p.result(), rotmod.predict(structuredClone(TABLE2)));
  assert.throws(() => p.svg({ shown: 'heading' }, 600, 300), /^Error: ins: is required here/);
  assert.throws(() => p.insAt(10), /^Error: ins: is required here/);
  assert.throws(() => p.svg({ quantity: 'acceleration' }, 600, 300), /^Error: chart/);
  // (An empty object is the default chart's options.)
  const empty = (v) => {
    try {
      return !ArrayBuffer.isView(v) && JSON.stringify(v) === '{}';
    } catch {
      return false;
    }
  };
  for (const bad of HOSTILE.filter((b) => !empty(b()))) assert.throws(() => p.svg(bad(), 600, 300), (e) => e instanceof Error && oneLine(e.message), String(bad));
  const ins = new rotmod.Prediction({ ...structuredClone(TABLE2), ins: { latitude: 0.8 } });
  assert.match(ins.svg({ shown: 'heading' }, 600, 300), /^<svg/);
  assert.deepEqual(ins.insAt(60), rotmod.insAt({ ...structuredClone(TABLE2), ins: { latitude: 0.8 } }, 60));
  p.free();
  ins.free();
  assert.throws(() => p.at(1), (e) => e instanceof Error);
});

// Typed arrays are checked before any element is read: a detached one (its
// buffer transferred to a worker), another element type, a wrong length or
// a huge one is an Error naming the argument, at once and without growing
// WASM memory; hundreds of such calls leave the instance whole (an
// exception through WASM frames once trapped it for good).
test('detached, foreign and huge typed arrays are refused by name, and the instance lives on', () => {
  const detached = () => {
    const a = new Float64Array(12);
    structuredClone(a.buffer, { transfer: [a.buffer] });
    return a;
  };
  const input = structuredClone(SIM);
  const runs = rotmod.simulateRuns(structuredClone(SIM), 0, SIM.simulation.runs, () => {});
  const grid = rotmod.sizingGrid(structuredClone(SIZE));
  for (let i = 0; i < 400; i++) {
    assert.throws(() => rotmod.simulationStats(input, detached(), runs.finals), /^Error: values: is detached/);
    assert.throws(() => rotmod.simulationStats(input, runs.values, detached()), /^Error: finals: is detached/);
    assert.throws(() => new rotmod.SizingHeatmap(structuredClone(SIZE), { ...grid, omega: detached() }), /^Error: grid\.omega: is detached/);
  }
  assert.throws(() => rotmod.simulationStats(input, new Float32Array(runs.values.length), runs.finals), /^Error: values: must be a Float64Array/);
  // The grid method's share, cut short: its counts no longer agree.
  assert.throws(() => rotmod.simulationStats(input, runs.values.subarray(1), runs.finals), /^Error: values: a share of \d+ runs at \d+ points/);
  // Sample by sample, the values must be runs × points × width exactly.
  const samples = structuredClone(SIM);
  samples.simulation.method = 'samples';
  const flat = rotmod.simulateRuns(structuredClone(samples), 0, SIM.simulation.runs, () => {});
  assert.throws(() => rotmod.simulationStats(samples, flat.values.subarray(1), flat.finals), /^Error: runs: \d+ values and \d+ finals/);
  // Huge: refused in constant time, WASM memory as it was.
  const before = wasm.memory.buffer.byteLength;
  const huge = new Float64Array(1e7);
  let t0 = performance.now();
  assert.throws(() => rotmod.simulationStats(input, huge, huge), /^Error: runs: 10000000 values and 10000000 finals/);
  assert.throws(() => rotmod.predict(huge), /^Error: \(root\): must be a plain list or object, not a typed array/);
  assert.throws(() => new rotmod.SimulationChart(structuredClone(SIM), huge), /^Error: \(root\): result must be a plain object, not a typed array/);
  assert.throws(() => rotmod.predict({ ...TABLE2, bias: huge }), /^Error: bias: must be a plain list or object, not a typed array/);
  assert.throws(() => new rotmod.SizingHeatmap(structuredClone(SIZE), { ...grid, velocity: huge }), /^Error: grid\.velocity: 10000000 values; allowed: \d+/);
  const took = performance.now() - t0;
  assert.equal(wasm.memory.buffer.byteLength, before, 'no memory kept');
  assert.ok(took < 2000, `refused in ${took} ms, not after reading them`);
  // The instance is whole: the valid calls give what they gave.
  const stats = rotmod.simulationStats(input, runs.values, runs.finals);
  assert.deepEqual(rotmod.simulationStats(structuredClone(SIM), runs.values, runs.finals), stats);
  assert.deepEqual(rotmod.predict(structuredClone(TABLE2)), rotmod.predict(structuredClone(TABLE2)));
  assert.equal(new rotmod.SizingHeatmap(structuredClone(SIZE), grid).svg(300, 200), new rotmod.SizingHeatmap(structuredClone(SIZE)).svg(300, 200));
});
