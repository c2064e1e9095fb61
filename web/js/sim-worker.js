// A Web Worker running the WASM simulation and sizing off the main thread
// (the served site's; the single file builds its own around jobs.js). Its
// first message is the page's compiled WebAssembly.Module, every later one
// a job. It warms the hot paths up before its first job (the library's
// `warmUp`: a worker's first job would otherwise run unoptimised code).
import init, * as rotmod from '../pkg/rotmod.js';
import { handle } from './jobs.js';

let ready = null;

self.onmessage = async (event) => {
  if (event.data && event.data.wasm) {
    ready = init({ module_or_path: event.data.wasm }).then(() => {
      try {
        rotmod.warmUp();
      } catch {
        // Only speed depends on it; the jobs say what is wrong.
      }
    });
    return;
  }
  await ready;
  handle(rotmod, event.data, (message, transfer) => self.postMessage(message, transfer));
};
