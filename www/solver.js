// The page's side of the solver worker (solver-worker.js): started on the
// first job, so that a page that never needs a solve never fetches it; jobs
// run one at a time; a job for a newer region cancels one for an older by
// terminating the worker (a solve's factorisation cannot be interrupted
// from inside), and the next job starts a fresh one.

/** Runs solve jobs in a worker; `onProgress(fraction, label)` reports. */
export class Solver {
  /** @type {Worker | null} */
  #worker = null;
  /** @type {{ id: number, generation: number, part: number, reject: (error: Error) => void } | null} */
  #running = null;
  #ids = 0;

  /**
   * Runs `job` (`{ generation, part, job: Uint8Array }` from the session's
   * jobs()); resolves with the answer's bytes.
   * @param {{ generation: number, part: number, job: Uint8Array }} job
   * @param {(fraction: number, label: string) => void} [onProgress]
   * @returns {Promise<Uint8Array>}
   */
  run(job, onProgress = () => {}) {
    if (this.#running) this.cancel();
    const worker = this.#start();
    const id = ++this.#ids;
    return new Promise((resolve, reject) => {
      this.#running = { id, generation: job.generation, part: job.part, reject };
      worker.onmessage = (event) => {
        const message = event.data;
        if (message.id !== id) return;
        if (message.progress !== undefined) {
          onProgress(message.progress, message.label);
          return;
        }
        this.#running = null;
        if (message.answer) resolve(message.answer);
        else reject(new Error(message.error));
      };
      worker.onerror = (event) => {
        this.#running = null;
        event.preventDefault();
        reject(new Error(`the solver could not start: ${event.message || 'the worker failed to load'}`));
        this.#stop();
      };
      // A copy: the session keeps its own bytes.
      worker.postMessage({ id, job: job.job });
    });
  }

  /** The job running, if any: `{ generation, part }`. */
  get running() {
    return this.#running && { generation: this.#running.generation, part: this.#running.part };
  }

  /** Stops the job running, if any (its promise rejects with a cancellation). */
  cancel() {
    if (!this.#running) return;
    const { reject } = this.#running;
    this.#running = null;
    this.#stop();
    reject(Object.assign(new Error('the solve was cancelled'), { cancelled: true }));
  }

  /** Stops the worker for good (the view is going away). */
  destroy() {
    this.cancel();
    this.#stop();
  }

  #start() {
    this.#worker ??= new Worker(new URL('./solver-worker.js', import.meta.url), { type: 'module' });
    return this.#worker;
  }

  #stop() {
    this.#worker?.terminate();
    this.#worker = null;
  }
}
