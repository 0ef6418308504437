// The solver's Web Worker: a second wasm module, fetched only when a region
// first needs a solve (the exact plate, a harmonic map), that runs off the
// page's thread. It takes a job's bytes and answers with the solution's;
// progress goes back as it runs. One job at a time: the page cancels by
// terminating the worker.
import init, { solve } from './pkg/plate_sculpt_solver.js';

const ready = init();
/** The worker's global scope (TypeScript's DOM types describe a window). */
const scope = /** @type {any} */ (self);

addEventListener('message', async (event) => {
  const { id, job } = event.data;
  try {
    await ready;
    const answer = solve(job, (fraction, label) => scope.postMessage({ id, progress: fraction, label }));
    scope.postMessage({ id, answer }, [answer.buffer]);
  } catch (error) {
    scope.postMessage({ id, error: error?.message ?? String(error) });
  }
});
