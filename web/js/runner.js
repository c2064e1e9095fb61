// Web Workers running the library's long jobs (simulation, Monte Carlo,
// scheme comparison, sizing, the INS model's prediction) off the main
// thread. One pool for the page: as many workers as the machine has cores,
// less one for the page itself when it has more than two; each panel's
// Runner takes workers from it for a job and gives them back, and
// cancelling a job terminates only that job's workers. The workers run
// jobs.js.

// Workers a job may be shared over on this machine.
export function cores() {
  const n = navigator.hardwareConcurrency || 1;
  return Math.max(1, n > 2 ? n - 1 : n);
}

// Contiguous shares {first, count} of `0..total` among at most `n`, each
// starting on a multiple of `grain` (the library's `runGrain()` for Monte
// Carlo runs, so that any split gives the same numbers).
export function shares(total, n, grain = 1) {
  const groups = Math.ceil(total / grain);
  const k = Math.max(1, Math.min(n, groups));
  const out = [];
  for (let i = 0; i < k; i++) {
    const first = Math.min(total, Math.floor((i * groups) / k) * grain);
    const end = Math.min(total, Math.floor(((i + 1) * groups) / k) * grain);
    out.push({ first, count: end - first });
  }
  return out;
}

// A background job stopped for a simulation: it runs again after.
const YIELDED = Symbol('yielded');

export class Pool {
  // `newWorker()` starts a worker running jobs.js (with the page's one
  // compiled WebAssembly.Module); `size` workers at most stay idle.
  constructor(newWorker, size = cores()) {
    this.newWorker = newWorker;
    this.idle = [];
    this.size = size;
    // Simulations under way, which have the cores to themselves.
    this.busy = 0;
    // The stop functions of the background jobs under way.
    this.yielding = new Set();
    this.waiting = [];
  }

  // `work()` with every core: background jobs under way stop (to start
  // again when no simulation runs) and none starts meanwhile. A sizing
  // walk on the INS model takes seconds a preset; sharing the cores with
  // a Monte Carlo started right after picking the model, it held one of
  // two for most of them.
  async first(work) {
    this.busy += 1;
    for (const stop of [...this.yielding]) stop();
    try {
      return await work();
    } finally {
      this.busy -= 1;
      if (this.busy === 0) for (const go of this.waiting.splice(0)) go();
    }
  }

  // Resolves when no simulation runs.
  quiet() {
    return this.busy === 0 ? Promise.resolve() : new Promise((go) => this.waiting.push(go));
  }

  // Idle workers up to the pool's size, started now and warmed (the
  // library's `warmUp`), while background jobs hold theirs: a simulation
  // started meanwhile ends those and finds these ready, where it used to
  // start cold ones (a module to instantiate, then baseline code).
  spare() {
    while (this.idle.length < this.size) {
      const w = this.newWorker();
      w.postMessage({ id: 0, kind: 'warm' });
      this.idle.push(w);
    }
  }

  // `n` workers, idle ones first.
  take(n) {
    const out = this.idle.splice(0, n);
    while (out.length < n) out.push(this.newWorker());
    return out;
  }

  // Workers back after a job; beyond the pool's size (jobs of two panels
  // at once) they end.
  give(workers) {
    for (const w of workers) {
      if (this.idle.length < this.size) this.idle.push(w);
      else w.terminate();
    }
  }
}

let job = 0;

function call(worker, message, onProgress) {
  const id = ++job;
  return new Promise((resolve, reject) => {
    worker.onmessage = (e) => {
      const m = e.data;
      if (m.id !== id) return;
      if (m.type === 'progress') onProgress(m.done, m.total);
      else if (m.type === 'done') resolve(m.out);
      else reject(new Error(m.message));
    };
    worker.onerror = (e) => reject(new Error(e.message || 'the simulation worker failed'));
    worker.postMessage({ id, ...message });
  });
}

const sum = (xs) => xs.reduce((a, b) => a + b, 0);

export class Runner {
  // A `background` runner's jobs give way to simulations (`Pool.first`):
  // stopped, they run again from the start once the cores are free.
  // `grain`: Monte Carlo shares start on multiples of it.
  constructor(pool, { background = false, grain = 1 } = {}) {
    this.pool = pool;
    this.background = background;
    this.grain = grain;
    // The workers of this runner's jobs under way, and their stops.
    this.held = new Set();
    this.stops = new Set();
    // Counts cancels: a job waiting for the cores when one came never starts.
    this.cancels = 0;
  }

  cores() {
    return this.pool.size;
  }

  cancel() {
    for (const w of this.held) w.terminate();
    this.held.clear();
    // A cancelled job stays cancelled: no simulation restarts it.
    for (const stop of this.stops) this.pool.yielding.delete(stop);
    this.stops.clear();
    this.cancels += 1;
  }

  // `work(workers)` on `n` workers of the pool, given back when it ends
  // (a cancelled job's are terminated instead).
  async on(n, work) {
    const cancels = this.cancels;
    for (;;) {
      if (this.background) await this.pool.quiet();
      // Cancelled meanwhile: like a job whose workers were ended, it never settles.
      if (this.cancels !== cancels) return new Promise(() => {});
      const workers = this.pool.take(n);
      for (const w of workers) this.held.add(w);
      if (this.background) this.pool.spare();
      let stop = null;
      const stopped = new Promise((_, reject) => {
        stop = () => {
          for (const w of workers) if (this.held.delete(w)) w.terminate();
          reject(YIELDED);
        };
      });
      if (this.background) {
        this.pool.yielding.add(stop);
        this.stops.add(stop);
      }
      try {
        return await Promise.race([work(workers), stopped]);
      } catch (e) {
        if (e !== YIELDED) throw e;
      } finally {
        this.pool.yielding.delete(stop);
        this.stops.delete(stop);
        const mine = workers.filter((w) => this.held.delete(w));
        if (mine.length === workers.length) this.pool.give(mine);
      }
    }
  }

  // Jobs `messages[i]` on workers of their own at once; `onProgress`
  // gets the fraction of the whole from each job's (done, total), weighed
  // by `weights[i]`.
  async spread(messages, weights, onProgress) {
    return this.on(messages.length, (workers) => {
      const f = new Array(messages.length).fill(0);
      const whole = sum(weights);
      return Promise.all(messages.map((m, i) => call(workers[i], m, (d, t) => {
        f[i] = t > 0 ? d / t : 0;
        onProgress(sum(f.map((x, j) => x * weights[j])) / whole);
      })));
    });
  }

  // Runs the whole simulation: `{single}` or `{stats}`; `onProgress(fraction)`
  // from the library's own counts of samples done and to do. Monte Carlo
  // runs are shared over the pool in run order: run r's noise depends on
  // the seed and r only, so the statistics are the same on any number of
  // workers.
  async run(input, onProgress) {
    return this.pool.first(() => this.simulate(input, onProgress));
  }

  async simulate(input, onProgress) {
    const runs = input.simulation.runs;
    if (runs === 1) {
      return { single: await this.on(1, ([w]) => call(w, { kind: 'one', input }, (d, t) => onProgress(d / t))) };
    }
    const parts = shares(runs, this.cores(), this.grain);
    const byRun = (progress) => this.spread(parts.map((s) => ({ kind: 'runs', input, ...s })), parts.map((s) => s.count), progress);
    const done = await byRun(onProgress);
    const length = (k) => done.reduce((a, p) => a + p[k].length, 0);
    const values = new Float64Array(length('values'));
    const finals = new Float64Array(length('finals'));
    let vo = 0;
    let fo = 0;
    for (const p of done) {
      values.set(p.values, vo);
      finals.set(p.finals, fo);
      vo += p.values.length;
      fo += p.finals.length;
    }
    const stats = await this.on(1, ([w]) => call(w, { kind: 'stats', input, values, finals }, () => {}));
    return { stats };
  }

  // One of the library's calls on a scenario, in a worker: 'predict',
  // 'predictionCsv' or 'curvesCsv' (the INS model's, which may be long).
  async compute(kind, input) {
    return this.on(1, ([w]) => call(w, { kind, input }, () => {}));
  }

  // The sizing answers for each input (a scenario with its requirement),
  // the first one's heat-map cells, each of `schemes` against the budget
  // (`sizeScheme`) and each of `compared` as a comparison of sensors
  // shows it (`sizePeaks`), and each of `rates` its band of rates under a
  // statistic (`sizeStatisticRates`, left out of the answers when given),
  // shared over the pool: the inputs in order over all the workers, the
  // cells (a small job) with the first share, the schemes, the compared
  // sensors and the bands over all of them, the latter two from the last
  // worker back.
  async size(inputs, schemes = [], compared = [], rates = []) {
    const n = this.cores();
    // With a band of rates to scan apart, the answers leave theirs out.
    const bandApart = rates.length > 0;
    const messages = Array.from({ length: n }, () => ({ kind: 'size', inputs: [], grid: null, schemes: [], compared: [], rates: [], bandApart }));
    if (inputs.length > 0) shares(inputs.length, n).forEach((s, i) => { messages[i].inputs = inputs.slice(s.first, s.first + s.count); });
    messages[0].grid = inputs[0] ?? null;
    schemes.forEach((input, k) => messages[k % n].schemes.push({ k, input }));
    compared.forEach((input, k) => messages[n - 1 - (k % n)].compared.push({ k, input }));
    rates.forEach((input, k) => messages[n - 1 - (k % n)].rates.push({ k, input }));
    const load = (m) => m.inputs.length + m.schemes.length + m.compared.length + m.rates.length;
    const busy = [messages[0], ...messages.slice(1).filter((m) => load(m) > 0)];
    const out = await this.spread(busy, busy.map((m) => load(m) + 1), () => {});
    const ordered = (key, length) => {
      const all = new Array(length);
      for (const o of out) for (const v of o[key] ?? []) all[v.k] = v;
      return all;
    };
    return {
      answers: out.flatMap((o) => o.answers),
      grid: out[0].grid,
      schemes: ordered('schemes', schemes.length),
      compared: ordered('compared', compared.length).map((v) => v.out),
      rates: ordered('rates', rates.length).map((v) => v.out),
    };
  }

  // The editor's scheme and each of `simulation.compare` on the same noise
  // (one run or the Runs each), the schemes shared over the pool: a
  // scheme's row does not depend on the others.
  async compare(input, onProgress) {
    return this.pool.first(() => this.compareOn(input, onProgress));
  }

  async compareOn(input, onProgress) {
    const sim = input.simulation;
    const schemes = [sim.rotation, ...sim.compare];
    const parts = shares(schemes.length, this.cores());
    const messages = parts.map(({ first, count }) => {
      const [rotation, ...compare] = schemes.slice(first, first + count);
      return { kind: 'compare', input: { ...input, simulation: { ...sim, rotation, compare } } };
    });
    const rows = await this.spread(messages, parts.map((s) => s.count), onProgress);
    return rows.flat();
  }
}
