// Which WebAssembly module a page gets, loaded once per page relative to
// this script (so that pages work from any sub-path). Two builds of the same
// crate with the same API: WebGPU only (about a quarter of the size), where
// `navigator.gpu` yields an adapter; and the WebGL2 build otherwise, or when
// asked (`?webgl2` on the page, the element's `webgl2` attribute, the view's
// `webgl2` option). Views, the element and the pages get the module from
// here; nothing else imports pkg/.
//
// Every module is fetched on first use only: a page transfers the one build
// it runs. A later module (the exact solver, in its own Web Worker) belongs
// in the same table and is fetched the first time it is asked for, so the
// first load's budget does not count it.

/** The modules, each imported on first use. */
const MODULES = {
  webgpu: () => import('./pkg/plate_sculpt.js'),
  webgl2: () => import('./pkg/plate_sculpt_webgl2.js'),
};

/** @type {Map<string, Promise<any>>} */
const loading = new Map();

/**
 * Imports module `name` ('webgpu' or 'webgl2') and instantiates its wasm,
 * once per page; resolves to `{ name, PlateSculpt, SculptCore }`.
 * @param {'webgpu' | 'webgl2'} name
 */
export function loadModule(name) {
  if (!loading.has(name)) {
    const promise = MODULES[name]().then(async (glue) => {
      await glue.default();
      return { name, PlateSculpt: glue.PlateSculpt, SculptCore: glue.SculptCore };
    });
    // A failed fetch may be retried by the next view.
    promise.catch(() => loading.delete(name));
    loading.set(name, promise);
  }
  return loading.get(name);
}

/** @type {Promise<'webgpu' | 'webgl2'> | undefined} */
let detected;

/**
 * 'webgpu' where the browser gives a WebGPU adapter, else 'webgl2'. Asked
 * once per page.
 * @returns {Promise<'webgpu' | 'webgl2'>}
 */
export function detectModule() {
  detected ??= (async () => {
    try {
      // (TypeScript's DOM types have no WebGPU.)
      const gpu = /** @type {any} */ (navigator).gpu;
      return (await gpu?.requestAdapter()) ? 'webgpu' : 'webgl2';
    } catch {
      return 'webgl2';
    }
  })();
  return detected;
}

/** True when the page's address asks for WebGL2 (`?webgl2`). */
export const pageAsksWebgl2 = () => new URLSearchParams(location.search).has('webgl2');

/**
 * The module for a view: the WebGL2 build when `webgl2` is set or the page
 * asks for it, else whichever `detectModule` picks. Where neither WebGPU nor
 * WebGL2 exists it rejects without fetching anything.
 */
export async function load({ webgl2 = false } = {}) {
  const name = webgl2 || pageAsksWebgl2() ? 'webgl2' : await detectModule();
  if (name === 'webgl2' && typeof WebGL2RenderingContext === 'undefined') {
    throw new Error('this browser offers neither WebGPU nor WebGL2');
  }
  return loadModule(name);
}

/** Resolves once the module a view would use is loaded (views await it themselves). */
export function ready(options = {}) {
  return load(options);
}
