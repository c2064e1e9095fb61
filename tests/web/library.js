// The library's WASM build in Node, bound to the page's modules as the
// page binds it at boot (`useLibrary`): the unit table, the display rules
// and each field's kind and limits are the library's.
import { readFileSync } from 'node:fs';
import { useLibrary } from '../../web/js/state.js';

export async function library() {
  const pkg = new URL('../../dist/pkg/', import.meta.url);
  const rotmod = await import(new URL('rotmod.js', pkg));
  rotmod.initSync({ module: readFileSync(new URL('rotmod_bg.wasm', pkg)) });
  useLibrary(rotmod);
  return rotmod;
}
