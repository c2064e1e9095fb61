// A Web Worker running the WASM simulation and sizing off the main thread
// (the served site's; the single file builds its own around jobs.js). Its
// first message is the page's compiled WebAssembly.Module, every later one
// a job.
import init, * as rotmod from '../pkg/rotmod.js';
import { handle } from './jobs.js';

let ready = null;

self.onmessage = async (event) => {
  if (event.data && event.data.wasm) {
    ready = init({ module_or_path: event.data.wasm });
    return;
  }
  await ready;
  handle(rotmod, event.data, (message, transfer) => self.postMessage(message, transfer));
};
