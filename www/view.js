// PlateSculptView: one sculpting session on a canvas you own — its input
// (gestures.js), rendering on demand, recovery from a lost GPU device, and
// releasing the device while the scene is kept. All geometry and physics run
// in the Rust core; the wasm module comes from loader.js.
import { load } from './loader.js';
import { Gestures, keyAction } from './gestures.js';
import { messageOf } from './format.js';
import { Solver } from './solver.js';

/** Views on this page that hold a GPU device now (see `PlateSculptView.liveDevices`). */
let liveDevices = 0;

/**
 * A sculpting session on a canvas. Events: `change` (after every edit;
 * `detail` is the readouts), `error` (a refused input; `detail.message` and
 * `detail.doing`, and `detail.type` 'device-lost' when a lost device could
 * not be replaced), `missed` (a click beside the surface), `frame` (after
 * each drawn frame), `restoring` and `restored` (a lost GPU device
 * replaced), `camera` (after an orbit or zoom), `progress` (a solve in its
 * worker: `detail.fraction` and `detail.label`), `solved` (a solve's answer
 * taken: the exact plate, a harmonic map).
 * Methods that edit throw an Error whose message is meant for the visitor,
 * and leave the session as it was.
 */
export class PlateSculptView extends EventTarget {
  #session;
  #module;
  #canvas;
  #host;
  #gestures;
  /** Whether the handle O is grabbed (a press on it, or H), or the pointer is over it. */
  #grabbed = false;
  #hovered = false;
  #restoring = null;
  #frameRequested = false;
  #frames = 0;
  #undo = [];
  #destroyed = false;
  #holding = false;
  #released = false;
  /** Whether the load brush's outline is shown. */
  #brushShown = false;
  /** Main-thread milliseconds of each of the last brush dabs (the load tool). */
  #paintMs = [];
  /** On WebGL2, while released: the extension that lost the context, and the event's arrival. */
  #lostContext = null;
  #alt = '';
  /** The solver worker, started on the first solve. */
  #solver = new Solver();
  /** What loading `options.state` returned, if it was given. */
  startState = undefined;
  /** Why `options.antialias`, `options.surface`, `options.preset` or `options.state` could not be used, if so (the view then starts as without it: the plane, or what loaded before); the first such error. */
  startError = undefined;

  /** How many views on this page hold a GPU device now (created, not released, lost or destroyed). */
  static get liveDevices() {
    return liveDevices;
  }

  /**
   * Starts a view on `canvas`. Options: `surface` (a built-in surface name),
   * `preset` (a figure id), `state` (a link's hash, see `shareState`),
   * `webgl2` (the WebGL2 build and backend even where WebGPU exists),
   * `antialias` ('auto', the default: 4× multisampling except on an adapter
   * that runs on the CPU, where it would halve the frame rate; 'on'; 'off'),
   * `host` (the element that gets `data-backend`; the canvas's parent by
   * default), `alt` (the canvas's text alternative).
   */
  static async create(canvas, options = {}) {
    const module = await load({ webgl2: Boolean(options.webgl2) });
    // The WebGL2 build draws with WebGL2: it is loaded where WebGPU is missing, or when asked.
    const webgl2 = module.name === 'webgl2';
    let session;
    let antialiasError;
    try {
      session = await module.PlateSculpt.create(canvas, undefined, webgl2, options.antialias);
    } catch (error) {
      // A start that fails with `antialias` given is tried once without it:
      // a name that is not a choice fails there, before any device is
      // opened, and does not stop the view (its error becomes startError).
      if (options.antialias === undefined) throw error;
      antialiasError = error;
      session = await module.PlateSculpt.create(canvas, undefined, webgl2);
    }
    const view = new PlateSculptView(canvas, session, options.host ?? canvas.parentElement, module);
    view.startError = antialiasError;
    view.#alt = options.alt ?? '';
    try {
      if (options.surface) session.setSurface(options.surface);
      if (options.preset) session.loadPreset(options.preset);
      if (options.state) view.startState = session.loadState(options.state);
    } catch (error) {
      view.startError ??= error;
    }
    view.#changed();
    return view;
  }

  /** Use `PlateSculptView.create`. */
  constructor(canvas, session, host, module) {
    super();
    this.#canvas = canvas;
    this.#session = session;
    this.#host = host;
    this.#module = module;
    this.#hold(true);
    canvas.tabIndex = 0;
    const listen = (target, type, handler, options) => this.#listen(target, type, handler, options);
    this.#gestures = new Gestures(canvas, {
      busy: () => this.#restoring !== null || this.#destroyed,
      click: (x, y) => {
        const result = this.#input('Cannot place a point', (s) => s.click(x, y));
        if (result === 'missed') this.dispatchEvent(new CustomEvent('missed'));
      },
      orbit: (dx, dy) => this.#camera((s) => s.orbit(dx, dy)),
      zoom: (factor) => this.#camera((s) => s.zoom(factor)),
      // The handle O: grabbed by a press on it, pulled to a height.
      grab: (x, y) => {
        if (!this.#session.onHandle(x, y)) return false;
        this.#grab(true);
        return true;
      },
      pull: (x, y) => this.#pull((s) => s.pullHandle(x, y)),
      release: () => this.#grab(false),
      hover: (x, y) => {
        if (this.#grabbed) return;
        this.#brush(x, y);
        const on = this.#session.onHandle(x, y);
        if (on === this.#hovered) return;
        this.#hovered = on;
        canvas.style.cursor = on ? 'grab' : '';
        this.#session.setHandleHot(on);
        this.requestRender();
      },
      // The lasso and the circle: one stroke, shown while drawn, closed on release.
      tool: () => this.#session.setting('tool'),
      preview: (points) => {
        this.#session.previewStroke(Float32Array.from(points.flat()));
        this.requestRender();
      },
      lasso: (points) => this.#input('Cannot close the lasso', (s) => s.lasso(Float32Array.from(points.flat()))),
      circle: ([cx, cy], [ex, ey]) => this.#input('Cannot close the circle', (s) => s.circle(cx, cy, ex, ey)),
      // The load brush: a dab where the pointer is; a refusal ends the stroke.
      paint: (x, y, remove) => {
        this.#brush(x, y);
        const started = performance.now();
        const painted = this.#input('Cannot paint the load', (s) => s.paintLoad(x, y, remove));
        this.#paintMs.push(performance.now() - started);
        if (this.#paintMs.length > 256) this.#paintMs.shift();
        return painted !== undefined;
      },
      // A long press closes the boundary, where there is no Enter key.
      longPress: () => {
        if (this.readouts().points < 3) return false;
        this.#input('Cannot close the boundary', (s) => s.close());
        return true;
      },
    }, listen);
    this.#listen(canvas, 'keydown', (e) => this.handleKey(e));
    // The session's id is read once: during a restore it cannot be asked.
    const id = session.id;
    this.#listen(window, 'plate-sculpt-device-lost', (event) => {
      if (event.detail === id && !this.#released) this.requestRender();
    });
    // The canvas follows the page's light or dark scheme, as its CSS does.
    const dark = matchMedia('(prefers-color-scheme: dark)');
    const followScheme = () => {
      if (this.#destroyed) return;
      // The session cannot be called while a new device is being made.
      if (this.#restoring) return this.addEventListener('restored', followScheme, { once: true });
      this.#session.setDarkBackground(dark.matches);
      this.requestRender();
    };
    followScheme();
    this.#listen(dark, 'change', followScheme);
    const resize = new ResizeObserver(() => {
      if (this.#restoring || this.#destroyed) return;
      this.#session.resize(canvas.clientWidth, canvas.clientHeight, devicePixelRatio);
      this.requestRender();
    });
    resize.observe(canvas);
    this.#undo.push(() => resize.disconnect());
  }

  #listen(target, type, handler, options) {
    target.addEventListener(type, handler, options);
    this.#undo.push(() => target.removeEventListener(type, handler, options));
  }

  /** The session itself (the wasm `PlateSculpt`), for what this class does not wrap. */
  get session() {
    return this.#session;
  }

  /** 'webgpu' or 'webgl2'. */
  get backend() {
    return this.#session.backend;
  }

  /** Samples a pixel of the frames: 4 when multisampled, 1 when not, 0 while the view holds no device. */
  get samples() {
    return this.#session.samples;
  }

  /** Which build of the wasm module runs the view: 'webgpu' (WebGPU only) or 'webgl2'. */
  get module() {
    return this.#module.name;
  }

  /** True while the view holds a GPU device (not released, lost or destroyed). */
  get hasDevice() {
    return this.#holding;
  }

  /** True after `release()`, until `resume()` has a new device. */
  get released() {
    return this.#released;
  }

  /** The canvas's text alternative, if set ('' uses the scene's description alone). */
  get alt() {
    return this.#alt;
  }

  set alt(text) {
    this.#alt = text ?? '';
    if (!this.#destroyed) this.#label();
  }

  /** The built-in surfaces as `[{ name, label }]`. */
  surfaces() { return this.#module.PlateSculpt.surfaces(); }
  /** The paper's figures as `[{ id, title }]`. */
  presets() { return this.#module.PlateSculpt.presets(); }
  /** The largest mesh file `loadMesh` reads, in bytes. */
  maxFileBytes() { return this.#module.PlateSculpt.maxFileBytes(); }

  #hold(on) {
    if (on === this.#holding) return;
    this.#holding = on;
    liveDevices += on ? 1 : -1;
  }

  /** The built-in surface's name, or '' on a mesh file. */
  get surface() {
    return this.#session.surface;
  }

  /** The mesh file's name, or '' on a built-in surface. */
  get meshName() {
    return this.#session.meshName;
  }

  /** True while a lost GPU device is being replaced: edits wait. */
  get busy() {
    return this.#restoring !== null;
  }

  /** Runs an edit, then tells listeners and redraws. */
  #edit(action) {
    if (this.#destroyed) throw new Error('this view has been destroyed');
    if (this.#restoring) throw new Error('the graphics device is being restored; try again in a moment');
    const result = action(this.#session);
    this.#changed();
    return result;
  }

  /** The canvas's text alternative: the author's `alt`, else the scene in a sentence (then its description). */
  #label() {
    const sentence = `${this.#session.describe()} Click to place boundary points.`;
    if (this.#alt) {
      this.#canvas.setAttribute('aria-label', this.#alt);
      this.#canvas.setAttribute('aria-description', sentence);
    } else {
      this.#canvas.setAttribute('aria-label', sentence);
      this.#canvas.removeAttribute('aria-description');
    }
  }

  #changed() {
    this.#label();
    const readouts = this.#session.readouts();
    this.dispatchEvent(new CustomEvent('change', { detail: readouts }));
    this.requestRender();
    this.#solve(readouts);
  }

  /**
   * Hands what the region needs solved (the exact plate, a harmonic map) to
   * the worker, one job at a time; a newer region's job cancels an older
   * one's. The canvas's host says `data-solving="1"` meanwhile.
   */
  #solve(readouts) {
    if (this.#destroyed) return;
    const jobs = this.#session.jobs();
    const running = this.#solver.running;
    if (!jobs.length) {
      // A new boundary or surface: what runs is for a region that is gone.
      if (running) this.#solver.cancel();
      if (!readouts.solving) delete this.#host.dataset.solving;
      return;
    }
    const { generation, part } = jobs[0];
    if (running && running.generation === generation && running.part === part) return;
    // Built only now: a job copies the region's surface, and edits during a
    // solve (every slider move) ask for the jobs again.
    const bytes = this.#session.jobBytes(generation, part);
    if (!bytes) return;
    const job = { generation, part, job: bytes };
    this.#host.dataset.solving = '1';
    this.#solver
      .run(job, (fraction, label) => this.dispatchEvent(new CustomEvent('progress', { detail: { fraction, label } })))
      .then(
        (answer) => {
          if (this.#destroyed) return;
          // A newer region's readouts stay; this one's answer is dropped by the core.
          this.#session.finishSolve(answer);
          this.dispatchEvent(new CustomEvent('solved'));
          this.#changed();
        },
        (error) => {
          if (this.#destroyed || error.cancelled) return;
          this.#session.failSolve(job.generation, job.part, messageOf(error));
          this.#fail(error, 'Cannot solve the region');
          this.#changed();
        },
      );
  }

  /** True while a solve runs in the worker. */
  get solving() {
    return this.#solver.running !== null;
  }

  /** A camera move: no edit, only a redraw and the `camera` event. */
  #camera(move) {
    move(this.#session);
    this.dispatchEvent(new CustomEvent('camera'));
    this.requestRender();
  }

  #fail(error, doing = 'That did not work', type = undefined) {
    this.dispatchEvent(new CustomEvent('error', { detail: { message: messageOf(error), doing, type } }));
  }

  readouts() { return this.#session.readouts(); }
  plate() { return this.#session.plate(); }
  describe() { return this.#session.describe(); }
  /** The status line: what to do next, and how far a closed region moves (`long` for a full page). */
  status(long = true) { return this.#session.status(long); }
  /** A setting's value now (see `SETTINGS` in controls.generated.js), as `set` takes it. */
  setting(key) { return this.#session.setting(key); }
  mappingView() { return this.#session.mappingView(); }
  profile() { return this.#session.profile(); }
  shareState(views = '') { return this.#session.shareState(views); }
  /**
   * The boundary's points, `[[x, y, z], …]` in the file's units.
   * @returns {[number, number, number][]}
   */
  boundary() {
    const flat = this.#session.boundaryPoints();
    return Array.from({ length: flat.length / 3 }, (_, i) => [flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]]);
  }

  /** Sets any setting by its key (see `SETTINGS` in controls.generated.js): a number, or one of its names. */
  set(key, value) { return this.#edit((s) => s.set(key, String(value))); }
  setMaterial(e, nu, h) { return this.#edit((s) => s.setMaterial(e, nu, h)); }
  setForce(q, direction) { return this.#edit((s) => s.setForce(q, direction)); }
  setSurface(name, resolution) { return this.#edit((s) => s.setSurface(name, resolution)); }
  loadPreset(id) { return this.#edit((s) => s.loadPreset(id)); }
  loadState(hash) { return this.#edit((s) => s.loadState(hash)); }
  close() { return this.#edit((s) => s.close()); }
  /** Closes the region through `points` (`[[x, y, z], …]`, file units, snapped to the surface); throws and keeps the region when refused. */
  setBoundary(points) { return this.#edit((s) => s.setBoundary(Float64Array.from(points.flat()))); }
  removeLastPoint() { return this.#edit((s) => s.removeLastPoint()); }
  clear() { return this.#edit((s) => s.clearBoundary()); }
  /**
   * Paints one dab of the load brush where (x, y) (CSS pixels) meets the
   * surface, or with `remove` takes one away; false when it misses. Throws
   * without a closed region or under a model of a uniform load.
   * @returns {boolean}
   */
  paintLoad(x, y, remove = false) { return this.#edit((s) => s.paintLoad(x, y, remove)); }
  /** Goes back to the uniform load q. */
  resetLoad() { return this.#edit((s) => s.resetLoad()); }
  /** Dabs of the painted load (0: uniform). */
  get loadDabs() { return this.#session.loadDabs; }
  /** Main-thread milliseconds each of the last brush dabs took (at most 256), newest last. */
  get paintTimes() { return [...this.#paintMs]; }
  apply() { return this.#edit((s) => s.apply()); }
  undo() { return this.#edit((s) => s.undo()); }
  redo() { return this.#edit((s) => s.redo()); }
  reset() { return this.#edit((s) => s.reset()); }
  setColourMap(on) { return this.#edit((s) => s.setColourMap(on)); }
  /** 'paper', 'size-aware' or 'exact' (solved in a worker). */
  setModel(name) { return this.#edit((s) => s.setModel(name)); }
  /** 'auto', 'radial' or 'harmonic'. */
  setMap(name) { return this.#edit((s) => s.setMap(name)); }
  /** 'x', 'y', 'z', '' (the surface's own plane) or null (off). */
  setMirror(axis) { return this.#edit((s) => s.setMirror(axis)); }
  /** Colours by the difference from the exact plate (solved in a worker). */
  setDifference(on) { return this.setShading(on ? 'difference' : 'displacement'); }
  /** 'displacement', 'difference' (from the exact plate) or 'stress' (the bending stress); the two last are solved in a worker. */
  setShading(name) { return this.#edit((s) => s.setShading(name)); }
  /** Vertices of a built-in surface region's solve mesh, from the next close (default 20000). */
  setSolveVertices(n) { this.#session.setSolveVertices(n); }
  /** 'auto', 'off' or a vertex count. */
  setRefine(refine) { return this.#edit((s) => s.setRefine(String(refine))); }
  /** `{ model, map }` asked for. */
  choices() { return this.#session.choices(); }
  /** The mirror plane's axis, or ''. */
  get mirror() { return this.#session.mirror; }
  exportMesh(format) { return this.#session.exportMesh(format); }
  /** Looks from 'front' (−y), 'side' (+x) or 'top' (the keys 1, 3, 7), keeping the framing. */
  lookFrom(side) { this.#camera((s) => s.lookFrom(side)); }
  /** Frames the region (key F), or with `all` the whole surface (Home), keeping the direction. */
  frame(all = false) { this.#camera((s) => s.frame(all)); }

  /**
   * Replaces the surface with a mesh file (a File, Blob, ArrayBuffer or Uint8Array, and its name).
   * `buffers` are the files a .gltf keeps its arrays in: Files (found by name), or a Map of the
   * names its URIs write to their bytes.
   */
  async loadMesh(file, name = file?.name, buffers = undefined) {
    const limit = this.maxFileBytes();
    const size = file?.size ?? file?.byteLength ?? 0;
    if (size > limit) {
      throw new Error(`${name} is ${(size / 2 ** 20).toFixed(0)} MiB, more than the ${limit / 2 ** 20} MiB limit`);
    }
    const bytes = file instanceof Uint8Array ? file : new Uint8Array(file.arrayBuffer ? await file.arrayBuffer() : file);
    let files = buffers instanceof Map ? buffers : buffers && new Map(await Promise.all(
      [...buffers].map(async (f) => /** @type {[string, Uint8Array]} */ ([f.name, new Uint8Array(await f.arrayBuffer())]))));
    let read = bytes;
    // The meshopt and Draco decoders are fetched only for a file that needs them.
    if (names(bytes, name, 'meshopt_compression"')) ({ bytes: read, buffers: files } = await (await import('./meshopt.js')).decodeMeshopt(bytes, files));
    if (names(read, name, 'KHR_draco_mesh_compression"')) ({ bytes: read, buffers: files } = await (await import('./draco.js')).decodeDraco(read, files));
    return this.#edit((s) => s.importMesh(read, name, files));
  }

  /** Asks for a frame at the next animation frame (several asks make one frame). */
  requestRender() {
    if (this.#frameRequested || this.#restoring || this.#destroyed || this.#released) return;
    this.#frameRequested = true;
    requestAnimationFrame(() => {
      this.#frameRequested = false;
      if (this.#restoring || this.#destroyed || this.#released) return;
      try {
        this.#draw();
        this.dispatchEvent(new CustomEvent('frame', { detail: this.#frames }));
      } catch (error) {
        if (this.#session.deviceLost) this.#restore();
        else this.#fail(error, 'Cannot draw');
      }
    });
  }

  #draw() {
    this.#session.render();
    this.#host.dataset.backend = this.#session.backend;
    this.#frames += 1;
    // Counts drawn frames, so tests and embedders can wait for one.
    this.#canvas.dataset.frames = String(this.#frames);
  }

  /**
   * A snapshot of the view as an image (`type` as `canvas.toBlob` takes it,
   * PNG by default). The frame is drawn in the same task, since a WebGPU
   * canvas is blank once its frame has been shown. Rejects while the view
   * holds no device (released, or a lost one being replaced).
   */
  toBlob(type = 'image/png', quality = undefined) {
    return new Promise((resolve, reject) => {
      if (this.#destroyed || !this.#holding || this.#restoring) {
        reject(new Error('the view has no graphics device now (released, restoring or destroyed)'));
        return;
      }
      try {
        this.#draw();
      } catch (error) {
        reject(error);
        return;
      }
      this.#canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error(`the view cannot be encoded as ${type}`))), type, quality);
    });
  }

  /** A lost GPU device gets a new one; the scene lives in Rust and is kept. */
  #restore() {
    if (this.#restoring) return;
    this.#hold(false);
    this.dispatchEvent(new CustomEvent('restoring'));
    this.#restoring = this.#session.restoreGraphics().then(
      () => {
        this.#restoring = null;
        if (this.#destroyed) return;
        this.#hold(true);
        this.dispatchEvent(new CustomEvent('restored'));
        this.requestRender();
      },
      (error) => {
        this.#restoring = null;
        this.#fail(error, 'The graphics device was lost and could not be restored; reload the page', 'device-lost');
      },
    );
  }

  /**
   * Frees the GPU device (on WebGL2 the canvas's context too) and keeps the
   * scene: readouts and edits go on working, nothing is drawn until
   * `resume()`. For a view scrolled far away.
   */
  release() {
    if (this.#destroyed || this.#released || this.#restoring) return;
    this.#released = true;
    const gl = this.#session.backend === 'webgl2' ? this.#canvas.getContext('webgl2') : null;
    this.#session.releaseGraphics();
    this.#hold(false);
    // A WebGL2 context counts against the page's limit until it is lost.
    const extension = gl?.getExtension('WEBGL_lose_context');
    if (extension) {
      const arrived = new Promise((resolve) => {
        // Allowing the browser to restore it later (resume()).
        this.#canvas.addEventListener('webglcontextlost', (event) => { event.preventDefault(); resolve(); }, { once: true });
      });
      extension.loseContext();
      this.#lostContext = { extension, arrived };
    }
  }

  /** After `release()`: a new device on the same canvas, the scene uploaded again and drawn. */
  resume() {
    if (this.#destroyed) return Promise.reject(new Error('this view has been destroyed'));
    if (!this.#released) return this.#restoring ?? Promise.resolve();
    if (this.#restoring) return this.#restoring;
    const lost = this.#lostContext;
    this.#restoring = (async () => {
      if (lost) {
        await lost.arrived;
        // The browser allows restoring once the lost event's dispatch is over.
        await new Promise((resolve) => setTimeout(resolve));
        const restored = new Promise((resolve, reject) => {
          this.#canvas.addEventListener('webglcontextrestored', resolve, { once: true });
          setTimeout(() => reject(new Error('the browser did not give the WebGL2 context back')), 10_000);
        });
        lost.extension.restoreContext();
        await restored;
        this.#lostContext = null;
      }
      await this.#session.restoreGraphics();
    })().then(
      () => {
        this.#restoring = null;
        this.#released = false;
        if (this.#destroyed) return;
        this.#hold(true);
        this.requestRender();
      },
      (error) => {
        this.#restoring = null;
        this.#fail(error, 'Cannot start the graphics device again', 'device-lost');
        throw error;
      },
    );
    return this.#restoring;
  }

  /**
   * An input edit: errors become `error` events rather than exceptions,
   * with `doing` saying what the visitor tried.
   */
  #input(doing, action) {
    try {
      return this.#edit(action);
    } catch (error) {
      this.#fail(error, doing);
      return undefined;
    }
  }

  /** The load brush's outline under the pointer, with the tool load (hidden otherwise). */
  #brush(x, y) {
    const on = this.#session.setting('tool') === 'load';
    if (!on && !this.#brushShown) return;
    this.#brushShown = on && this.#session.previewBrush(x, y);
    if (!on) this.#session.previewStroke(new Float32Array());
    this.requestRender();
  }

  /** Takes (or lets go of) the handle O: drawn larger meanwhile. */
  #grab(on) {
    this.#grabbed = on;
    this.#canvas.style.cursor = on ? 'grabbing' : this.#hovered ? 'grab' : '';
    this.#session.setHandleHot(on || this.#hovered);
    this.requestRender();
  }

  /** A pull of the handle: q changes, so the sliders follow (`handle`). */
  #pull(action) {
    this.#input('Cannot pull the handle', action);
    this.dispatchEvent(new CustomEvent('handle'));
  }

  /** Keys on the focused canvas; returns true when the key was used. */
  handleKey(event) {
    // H grabs the handle; then the arrows move it (Shift: five steps) and
    // H, Enter or Escape let go.
    if (this.#grabbed) {
      const steps = { ArrowUp: 1, ArrowRight: 1, ArrowDown: -1, ArrowLeft: -1 }[event.key];
      if (steps) this.#pull((s) => s.nudgeHandle(event.shiftKey ? 5 * steps : steps));
      else if (['h', 'H', 'Enter', 'Escape'].includes(event.key)) this.#grab(false);
      else return false;
      event.preventDefault();
      return true;
    }
    if ((event.key === 'h' || event.key === 'H') && !event.ctrlKey && !event.metaKey && this.readouts().closed) {
      this.#grab(true);
      event.preventDefault();
      return true;
    }
    const action = keyAction(event);
    if (!action) return false;
    if (action.edit) {
      const doing = {
        undo: 'Cannot undo', redo: 'Cannot redo', close: 'Cannot close the boundary',
        removeLastPoint: 'Cannot remove the point', clear: 'Cannot clear',
      }[action.edit];
      const edits = {
        undo: (s) => s.undo(), redo: (s) => s.redo(), close: (s) => s.close(),
        removeLastPoint: (s) => s.removeLastPoint(), clear: (s) => s.clearBoundary(),
      };
      this.#input(doing, edits[action.edit]);
    } else if (this.#restoring) {
      return false;
    } else if (action.orbit) {
      this.#camera((s) => s.orbit(...action.orbit));
    } else if (action.look) {
      this.lookFrom(action.look);
    } else if (action.frame) {
      this.frame(action.frame === 'all');
    } else {
      this.#camera((s) => s.zoom(action.zoom));
    }
    event.preventDefault();
    return true;
  }

  /** Frees the GPU device and the session, and removes every listener this view added. */
  destroy() {
    if (this.#destroyed) return;
    this.#destroyed = true;
    this.#hold(false);
    this.#gestures.stop();
    this.#solver.destroy();
    for (const undo of this.#undo.splice(0)) undo();
    // A WebGL2 context counts against the page's limit (16 in Chromium)
    // until it is lost, even on a canvas taken out of the page.
    const gl = !this.#released && this.#session.backend === 'webgl2' ? this.#canvas.getContext('webgl2') : null;
    // A restore or resume in flight holds the session; it is freed after.
    const free = () => {
      this.#session.destroy();
      this.#session.free();
      gl?.getExtension('WEBGL_lose_context')?.loseContext();
    };
    if (this.#restoring) this.#restoring.then(free, free);
    else free();
  }
}

/** Whether a glTF file (GLB, or a .gltf by its name) has `text` in its JSON (an extension's name). */
function names(bytes, name, text) {
  const glb = bytes.length >= 20 && bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46;
  if (!glb && !/\.gltf$/i.test(name ?? '')) return false;
  const json = glb ? bytes.subarray(20, 20 + new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength).getUint32(12, true)) : bytes;
  return new TextDecoder().decode(json).includes(text);
}
