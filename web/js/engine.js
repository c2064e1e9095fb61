// Loads the WASM build (served site) and starts its workers: the module is
// fetched and compiled once, here, and every worker instantiates that
// compiled module. The single-file build replaces this module with one
// that compiles the inlined WASM and starts workers from an inlined script.
import init, * as rotmod from '../pkg/rotmod.js';

let compiled = null;

export async function loadEngine() {
  const response = await fetch(new URL('../pkg/rotmod_bg.wasm', import.meta.url));
  if (!response.ok) throw new Error(`the WASM build could not be loaded (HTTP ${response.status})`);
  compiled = await WebAssembly.compile(await response.arrayBuffer());
  await init({ module_or_path: compiled });
  return rotmod;
}

// A worker running jobs.js on the page's compiled module (its first message).
export function newWorker() {
  const worker = new Worker(new URL('./sim-worker.js', import.meta.url), { type: 'module' });
  worker.postMessage({ wasm: compiled });
  return worker;
}
