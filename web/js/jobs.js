// The jobs a simulation worker runs, for the served site's module worker
// (sim-worker.js) and the single file's inlined one alike. `rotmod` is the
// initialised WASM build; `post(message, transfer)` answers.
// Messages: {id, kind: 'one' | 'runs' | 'stats' | 'compare' | 'size' |
// 'predict' | 'predictionCsv' | 'curvesCsv' | 'warm', input,
// first, count, values, finals, inputs, grid, schemes, compared, rates,
// bandApart};
// replies {id, type: 'progress', done, total} and {id, type: 'done' | 'error'}.
// Cancelling is terminating the worker.

// The shortest time between two progress messages of a job (ms).
const PROGRESS_MS = 100;

// The library's calls on one scenario a worker makes for the calculator.
const CALLS = ['predict', 'predictionCsv', 'curvesCsv'];

// The simulation's jobs, which a worker runs warmed up: V8 swaps in a
// function's optimised WebAssembly only at its next call, and a job is one
// call, so a worker's first Monte Carlo ran whole in baseline code, far
// slower than warmed. The library's `warmUp` (short) goes through the hot
// paths first, before the first of these
// only: sizing and the calculator's calls, short and right after the page
// loads, do without it and leave the page's main thread its cores.
const SIMULATIONS = ['one', 'runs', 'compare', 'warm'];
let warmed = false;

export function handle(rotmod, data, post) {
  const { id, kind, input } = data;
  // The library reports every 65 536 samples, a few hundred times a
  // second over the workers: posted at most every PROGRESS_MS (and at the
  // end), so the page's main thread is not kept busy repainting the bar
  // on the cores the workers need.
  let last = -Infinity;
  const progress = (done, total) => {
    const now = performance.now();
    if (now - last < PROGRESS_MS && done < total) return;
    last = now;
    post({ id, type: 'progress', done, total });
  };
  try {
    if (!warmed && SIMULATIONS.includes(kind)) {
      warmed = true;
      try {
        rotmod.warmUp();
      } catch {
        // Only speed depends on it; the job itself says what is wrong.
      }
    }
    if (kind === 'warm') {
      // A spare worker, warmed before any job comes (`Pool.spare`).
      post({ id, type: 'done', out: null });
    } else if (kind === 'one') {
      post({ id, type: 'done', out: rotmod.simulateOne(input, progress) });
    } else if (kind === 'runs') {
      const out = rotmod.simulateRuns(input, data.first, data.count, progress);
      const reply = { values: out.values, finals: out.finals };
      post({ id, type: 'done', out: reply }, [reply.values.buffer, reply.finals.buffer]);
    } else if (kind === 'compare') {
      post({ id, type: 'done', out: rotmod.compareSchemes(input, progress) });
    } else if (kind === 'size') {
      // The answers for every input, and the heat-map cells of `grid`
      // when it is given: the main thread only paints them.
      const answers = data.inputs.map((x) => rotmod.size(x, !data.bandApart));
      // Each scheme against the budget ({k, input}): one that cannot be
      // sized (too many moves for the mission) says why in its row.
      const schemes = (data.schemes ?? []).map(({ k, input: x }) => {
        try {
          return { k, out: rotmod.sizeScheme(x) };
        } catch (e) {
          return { k, error: e instanceof Error ? e.message : String(e) };
        }
      });
      // Each compared sensor ({k, input}) as the comparison shows it.
      const compared = (data.compared ?? []).map(({ k, input: x }) => ({ k, out: rotmod.sizePeaks(x) }));
      // Each band of rates under a statistic ({k, input}), apart from the answers.
      const rates = (data.rates ?? []).map(({ k, input: x }) => ({ k, out: rotmod.sizeStatisticRates(x) }));
      let grid = null;
      try {
        if (data.grid) grid = rotmod.sizingGrid(data.grid);
      } catch {
        // The drawing call computes it again and says why it cannot.
      }
      post({ id, type: 'done', out: { answers, grid, schemes, compared, rates } });
    } else if (CALLS.includes(kind)) {
      post({ id, type: 'done', out: rotmod[kind](input) });
    } else if (kind === 'stats') {
      post({ id, type: 'done', out: rotmod.simulationStats(input, data.values, data.finals) });
    } else {
      throw new Error(`unknown job ${kind}`);
    }
  } catch (e) {
    post({ id, type: 'error', message: e instanceof Error ? e.message : String(e) });
  }
}
