// Loads the WebAssembly module once per page, relative to this script, so
// that the demo works from any sub-path; every view awaits it.
import init from './pkg/plate_sculpt.js';

let loading;

/** Resolves once the module is ready. */
export function ready() {
  loading ??= init();
  return loading;
}

export { PlateSculpt, SculptCore } from './pkg/plate_sculpt.js';
