// A Web Worker running the WASM simulation and sizing off the main thread
// (the served site's; the single file builds its own around jobs.js).
import init, * as rotmod from '../pkg/rotmod.js';
import { handle } from './jobs.js';

const ready = init();

self.onmessage = async (event) => {
  await ready;
  handle(rotmod, event.data, (message, transfer) => self.postMessage(message, transfer));
};
