// Web Workers running the library's long jobs (simulation, Monte Carlo,
// scheme comparison, sizing, the INS model's prediction) off the main thread: one per core, two at
// most; cancelling terminates them. The workers run jobs.js.

export class Runner {
  // `newWorker()` starts a worker running jobs.js.
  constructor(newWorker) {
    this.newWorker = newWorker;
    this.workers = [];
    this.job = 0;
  }

  spawn(n) {
    while (this.workers.length < n) this.workers.push(this.newWorker());
  }

  cancel() {
    for (const w of this.workers) w.terminate();
    this.workers = [];
    this.job++;
  }

  call(worker, message, onProgress) {
    const id = ++this.job;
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

  // Workers a Monte Carlo is shared over (the issue on every core widens it).
  cores() {
    return Math.max(1, Math.min(2, navigator.hardwareConcurrency || 1));
  }

  // Runs the whole simulation: `{single}` or `{stats}`; `onProgress(fraction)`
  // from the library's own counts of samples done and to do.
  async run(input, onProgress) {
    const runs = input.simulation.runs;
    const cores = this.cores();
    if (runs === 1) {
      this.spawn(1);
      return { single: await this.call(this.workers[0], { kind: 'one', input }, (d, t) => onProgress(d / t)) };
    }
    const n = Math.min(cores, runs);
    this.spawn(n);
    const shares = [];
    for (let i = 0; i < n; i++) {
      const first = Math.floor((i * runs) / n);
      shares.push({ first, count: Math.floor(((i + 1) * runs) / n) - first });
    }
    const done = new Array(n).fill(0);
    const total = new Array(n).fill(Infinity);
    const sum = (xs) => xs.reduce((a, b) => a + b, 0);
    const parts = await Promise.all(shares.map((s, i) => this.call(this.workers[i], { kind: 'runs', input, ...s }, (d, t) => {
      done[i] = d;
      total[i] = t;
      onProgress(sum(done) / sum(total));
    })));
    const length = (k) => parts.reduce((a, p) => a + p[k].length, 0);
    const values = new Float64Array(length('values'));
    const finals = new Float64Array(length('finals'));
    let vo = 0;
    let fo = 0;
    for (const p of parts) {
      values.set(p.values, vo);
      finals.set(p.finals, fo);
      vo += p.values.length;
      fo += p.finals.length;
    }
    const stats = await this.call(this.workers[0], { kind: 'stats', input, values, finals }, () => {});
    return { stats };
  }

  // One of the library's calls on a scenario, in the worker: 'predict',
  // 'predictionCsv' or 'curvesCsv' (the INS model's, which may be long).
  async compute(kind, input) {
    this.spawn(1);
    return this.call(this.workers[0], { kind, input }, () => {});
  }

  // The sizing answers for each input (a scenario with its requirement).
  async size(inputs) {
    this.spawn(1);
    return this.call(this.workers[0], { kind: 'size', inputs }, () => {});
  }

  // The editor's scheme and each of `simulation.compare` on the same noise (one run or the Runs each).
  async compare(input, onProgress) {
    this.spawn(1);
    return this.call(this.workers[0], { kind: 'compare', input }, (d, t) => onProgress(d / t));
  }
}
