// How long a simulation will take, before and while it runs.

// Integration steps a second, per worker, before this page has measured its
// own (a mid-range laptop's, from docs/performance.md's benchmark); each finished
// run replaces it with what it took here.
const GUESSED_RATE = 2e7;
// A job estimated longer than this (s) asks before it starts.
export const LONG_JOB_S = 60;

// A duration in words: 'under a second', 'about 4 s', 'about 2.5 min'.
export const seconds = (t) => (t < 1 ? 'under a second' : t < 90 ? `about ${Math.round(t)} s` : `about ${(t / 60).toFixed(1)} min`);

// A long computation's progress in words: the estimate before, the
// remaining time during (from the elapsed time and the fraction done).
export class Timing {
  constructor() {
    this.rate = null;
  }

  // Steps a second this page reaches with `workers` workers.
  speed(workers) {
    return this.rate ?? GUESSED_RATE * workers;
  }

  estimate(steps, workers) {
    return steps / this.speed(workers);
  }

  start(steps) {
    this.steps = steps;
    this.t0 = performance.now();
  }

  // "45 %, about 3 s left" once a tenth of a second has passed and some is done.
  during(fraction) {
    const elapsed = (performance.now() - this.t0) / 1000;
    if (!(fraction > 0.01) || elapsed < 0.1) return `${Math.round(fraction * 100)} %`;
    return `${Math.round(fraction * 100)} %, ${seconds((elapsed * (1 - fraction)) / fraction)} left`;
  }

  // The run finished: its speed is the next estimate's.
  done() {
    const elapsed = (performance.now() - this.t0) / 1000;
    if (this.steps > 0 && elapsed > 0.05) this.rate = this.steps / elapsed;
    return elapsed;
  }
}
