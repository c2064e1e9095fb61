// A Web Worker running the WASM simulation and sizing off the main thread.
// Messages: {id, kind: 'one' | 'runs' | 'stats' | 'compare' | 'size', input,
// first, count, values, finals, inputs};
// replies {id, type: 'progress', done, total} and {id, type: 'done' | 'error'}.
// Cancelling is terminating the worker.
import init, * as rotmod from '../pkg/rotmod.js';

const ready = init();

self.onmessage = async (event) => {
  await ready;
  const { id, kind, input } = event.data;
  const progress = (done, total) => self.postMessage({ id, type: 'progress', done, total });
  try {
    if (kind === 'one') {
      self.postMessage({ id, type: 'done', out: rotmod.simulateOne(input, progress) });
    } else if (kind === 'runs') {
      const out = rotmod.simulateRuns(input, event.data.first, event.data.count, progress);
      const reply = { values: out.values, finals: out.finals };
      self.postMessage({ id, type: 'done', out: reply }, [reply.values.buffer, reply.finals.buffer]);
    } else if (kind === 'compare') {
      self.postMessage({ id, type: 'done', out: rotmod.compareSchemes(input, progress) });
    } else if (kind === 'size') {
      self.postMessage({ id, type: 'done', out: event.data.inputs.map((x) => rotmod.size(x)) });
    } else if (kind === 'stats') {
      self.postMessage({ id, type: 'done', out: rotmod.simulationStats(input, event.data.values, event.data.finals) });
    } else {
      throw new Error(`unknown job ${kind}`);
    }
  } catch (e) {
    self.postMessage({ id, type: 'error', message: e instanceof Error ? e.message : String(e) });
  }
};
