// Loads the WASM build (served site) and starts its workers. The single-file
// build replaces this module with one that instantiates the inlined WASM and
// starts workers from an inlined script.
import init, * as rotmod from '../pkg/rotmod.js';

export async function loadEngine() {
  await init();
  return rotmod;
}

// A worker running jobs.js on the WASM build.
export function newWorker() {
  return new Worker(new URL('./sim-worker.js', import.meta.url), { type: 'module' });
}
