// How long a simulation will take, before and while it runs: the library's
// count of steps at the speed this page measured for that kind of work
// (a short probe of the same job before its first estimate, then each
// finished job), or a guess until it has.

// Integration steps a second, per worker, before this page has timed any
// work here (a mid-range laptop's, from docs/performance.md's benchmark).
const GUESSED_RATE = 2e7;
// A job estimated longer than this (s) asks before it starts.
export const LONG_JOB_S = 60;
// A job guessed shorter than this (s) is not probed: several times longer
// it is still short, and the guard above is far.
export const PROBE_PAST_S = 2;
// A probe's work, in seconds at the guessed speed: long beside a worker's
// message and start, short beside the jobs it times.
const PROBE_S = 0.5;

// A duration in words: 'under a second', 'about 4 s', 'about 2.5 min'.
export const seconds = (t) => (t < 1 ? 'under a second' : t < 90 ? `about ${Math.round(t)} s` : `about ${(t / 60).toFixed(1)} min`);

// How an estimate was made, in words: how sure it is.
export const SURE_WORDS = {
  guess: 'a first guess: not yet timed on this machine',
  probe: 'timed here on a short probe of this job',
  run: 'timed here on the last job of this kind',
};

// The kind of work `input`'s run or comparison (`which`) is: jobs of one
// kind take about the same time a counted step (the model, the method,
// noise or not, a Monte Carlo or one run).
export function kindOf(input, noisy, which) {
  const sim = input.simulation;
  return ['ins' in input ? 'ins' : 'open', which, sim.method ?? 'grid', noisy ? 'noisy' : 'quiet', sim.runs > 1 ? 'runs' : 'one'].join(' ');
}

// The probe of `input`'s `which`: the same job (model, scheme, noise,
// method, runs, output grid, workers) on a shorter mission, cut so that
// its work (by `workOf(probe)`, the library's count) is about `target`
// steps. Only the duration changes, so what a job costs by its runs and
// its grid (drawing the runs, gathering their statistics) is the job's
// own, and two probes of two lengths tell it from the steps. Never
// longer than the job itself.
export function probeOf(input, target, workOf) {
  const work = workOf(input);
  if (!(work > target)) return input;
  // The shortest mission that still holds a few samples.
  const shortest = Math.min(input.duration, Math.max(1, 10 / input.simulation.sample_rate));
  return { ...input, duration: Math.max(shortest, input.duration * (target / work)) };
}

export class Timing {
  constructor() {
    // Steps a second by kind of work and workers, and how each was timed.
    this.rates = new Map();
    // The job under way: its kind, workers, steps and start.
    this.kind = '';
    this.workers = 1;
    this.steps = 0;
    this.t0 = 0;
  }

  known(kind, workers) {
    return this.rates.get(`${kind} / ${workers}`) ?? null;
  }

  // {t (s), how ('guess', 'probe' or 'run')} for `steps` of `kind` on
  // `workers`: a job's fixed cost (starting, gathering) and its steps.
  estimate(kind, steps, workers) {
    const k = this.known(kind, workers);
    if (!k) return { t: steps / (GUESSED_RATE * workers), how: 'guess' };
    return { t: k.fixed + steps / k.rate, how: k.how };
  }

  // Whether a job of `kind` guessed to take `t` s wants a probe first.
  wantsProbe(kind, workers, t) {
    return this.known(kind, workers) === null && t >= PROBE_PAST_S;
  }

  // The steps a probe should count: PROBE_S at the guessed speed.
  static probeSteps(workers) {
    return PROBE_S * GUESSED_RATE * workers;
  }

  // A whole job's measured speed: the next estimate's for its kind.
  record(kind, workers, steps, elapsed, how) {
    if (!(steps > 0) || !(elapsed > 0.02)) return;
    const key = `${kind} / ${workers}`;
    if (how === 'probe' && this.rates.get(key)?.how === 'run') return;
    this.rates.set(key, { rate: steps / elapsed, fixed: 0, how });
  }

  // Two probes of one job at two lengths ({steps, elapsed} each): the
  // line through them, a fixed cost and a rate, so that a job far longer
  // than the probes is not charged their fixed cost on every step. A
  // pair the machine's noise leaves no slope for gives one rate.
  fit(kind, workers, a, b) {
    if (!(a.steps > 0 && b.steps > 0 && a.elapsed > 0.02 && b.elapsed > 0.02)) return;
    const [short, long] = a.steps < b.steps ? [a, b] : [b, a];
    const slope = (long.elapsed - short.elapsed) / (long.steps - short.steps);
    const key = `${kind} / ${workers}`;
    if (this.rates.get(key)?.how === 'run') return;
    if (!(slope > 0) || !Number.isFinite(slope)) {
      this.rates.set(key, { rate: long.steps / long.elapsed, fixed: 0, how: 'probe' });
      return;
    }
    // A fixed cost over a quarter of the longer probe's time is the
    // machine's noise more than the job's: the steps keep at least three
    // quarters of it, so a stall during the shorter probe cannot make a
    // long job look short (the guard above must see it).
    const perStep = Math.max(slope, (0.75 * long.elapsed) / long.steps);
    const fixed = Math.max(0, long.elapsed - perStep * long.steps);
    this.rates.set(key, { rate: 1 / perStep, fixed, how: 'probe' });
  }

  start(kind, workers, steps) {
    this.kind = kind;
    this.workers = workers;
    this.steps = steps;
    this.t0 = performance.now();
  }

  // "45 %, about 3 s left" once a tenth of a second has passed and some is done.
  during(fraction) {
    const elapsed = (performance.now() - this.t0) / 1000;
    if (!(fraction > 0.01) || elapsed < 0.1) return `${Math.round(fraction * 100)} %`;
    return `${Math.round(fraction * 100)} %, ${seconds((elapsed * (1 - fraction)) / fraction)} left`;
  }

  // The job finished: its speed is the next estimate's for its kind.
  done() {
    const elapsed = (performance.now() - this.t0) / 1000;
    this.record(this.kind, this.workers, this.steps, elapsed, 'run');
    return elapsed;
  }
}
