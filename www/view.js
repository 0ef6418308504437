// PlateSculptView: one sculpting session on a canvas you own — its input
// (gestures.js), rendering on demand, and recovery from a lost GPU device.
// All geometry and physics run in the Rust core; the wasm module comes from
// loader.js.
import { load } from './loader.js';
import { Gestures, keyAction } from './gestures.js';
import { messageOf } from './format.js';

/**
 * A sculpting session on a canvas. Events: `change` (after every edit;
 * `detail` is the readouts), `error` (a refused input; `detail.message` and
 * `detail.doing`), `missed` (a click beside the surface), `frame` (after each
 * drawn frame), `restoring` and `restored` (a lost GPU device replaced),
 * `camera` (after an orbit or zoom).
 * Methods that edit throw an Error whose message is meant for the visitor,
 * and leave the session as it was.
 */
export class PlateSculptView extends EventTarget {
  #session;
  #module;
  #canvas;
  #host;
  #gestures;
  #restoring = null;
  #frameRequested = false;
  #frames = 0;
  #undo = [];
  #destroyed = false;
  /** What loading `options.state` returned, if it was given. */
  startState = undefined;
  /** Why `options.preset` or `options.state` could not be loaded, if so. */
  startError = undefined;

  /**
   * Starts a view on `canvas`. Options: `surface` (a built-in surface name),
   * `preset` (a figure id), `state` (a link's hash, see `shareState`),
   * `webgl2` (the WebGL2 build and backend even where WebGPU exists), `host`
   * (the element that gets `data-backend`; the canvas's parent by default).
   */
  static async create(canvas, options = {}) {
    const module = await load({ webgl2: Boolean(options.webgl2) });
    // The WebGL2 build draws with WebGL2: it is loaded where WebGPU is missing, or when asked.
    const session = await module.PlateSculpt.create(canvas, options.surface ?? undefined, module.name === 'webgl2');
    const view = new PlateSculptView(canvas, session, options.host ?? canvas.parentElement, module);
    try {
      if (options.preset) session.loadPreset(options.preset);
      if (options.state) view.startState = session.loadState(options.state);
    } catch (error) {
      view.startError = error;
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
      if (event.detail === id) this.requestRender();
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

  /** Which build of the wasm module runs the view: 'webgpu' (WebGPU only) or 'webgl2'. */
  get module() {
    return this.#module.name;
  }

  /** The built-in surfaces as `[{ name, label }]`. */
  surfaces() { return this.#module.PlateSculpt.surfaces(); }
  /** The paper's figures as `[{ id, title }]`. */
  presets() { return this.#module.PlateSculpt.presets(); }
  /** The largest mesh file `loadMesh` reads, in bytes. */
  maxFileBytes() { return this.#module.PlateSculpt.maxFileBytes(); }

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

  #changed() {
    this.#canvas.setAttribute('aria-label', `${this.#session.describe()} Click to place boundary points.`);
    this.dispatchEvent(new CustomEvent('change', { detail: this.#session.readouts() }));
    this.requestRender();
  }

  /** A camera move: no edit, only a redraw and the `camera` event. */
  #camera(move) {
    move(this.#session);
    this.dispatchEvent(new CustomEvent('camera'));
    this.requestRender();
  }

  #fail(error, doing = 'That did not work') {
    this.dispatchEvent(new CustomEvent('error', { detail: { message: messageOf(error), doing } }));
  }

  readouts() { return this.#session.readouts(); }
  plate() { return this.#session.plate(); }
  describe() { return this.#session.describe(); }
  mappingView() { return this.#session.mappingView(); }
  profile() { return this.#session.profile(); }
  shareState(views = '') { return this.#session.shareState(views); }

  setMaterial(e, nu, h) { return this.#edit((s) => s.setMaterial(e, nu, h)); }
  setForce(q, direction) { return this.#edit((s) => s.setForce(q, direction)); }
  setSurface(name, resolution) { return this.#edit((s) => s.setSurface(name, resolution)); }
  loadPreset(id) { return this.#edit((s) => s.loadPreset(id)); }
  loadState(hash) { return this.#edit((s) => s.loadState(hash)); }
  close() { return this.#edit((s) => s.close()); }
  removeLastPoint() { return this.#edit((s) => s.removeLastPoint()); }
  clear() { return this.#edit((s) => s.clearBoundary()); }
  apply() { return this.#edit((s) => s.apply()); }
  undo() { return this.#edit((s) => s.undo()); }
  redo() { return this.#edit((s) => s.redo()); }
  reset() { return this.#edit((s) => s.reset()); }
  setColourMap(on) { return this.#edit((s) => s.setColourMap(on)); }
  exportMesh(format) { return this.#session.exportMesh(format); }

  /** Replaces the surface with a mesh file (a File, Blob, ArrayBuffer or Uint8Array, and its name). */
  async loadMesh(file, name = file?.name) {
    const limit = this.maxFileBytes();
    const size = file?.size ?? file?.byteLength ?? 0;
    if (size > limit) {
      throw new Error(`${name} is ${(size / 2 ** 20).toFixed(0)} MiB, more than the ${limit / 2 ** 20} MiB limit`);
    }
    const bytes = file instanceof Uint8Array ? file : new Uint8Array(file.arrayBuffer ? await file.arrayBuffer() : file);
    return this.#edit((s) => s.importMesh(bytes, name));
  }

  /** Asks for a frame at the next animation frame (several asks make one frame). */
  requestRender() {
    if (this.#frameRequested || this.#restoring || this.#destroyed) return;
    this.#frameRequested = true;
    requestAnimationFrame(() => {
      this.#frameRequested = false;
      if (this.#restoring || this.#destroyed) return;
      try {
        this.#session.render();
        this.#host.dataset.backend = this.#session.backend;
        this.#frames += 1;
        // Counts drawn frames, so tests and embedders can wait for one.
        this.#canvas.dataset.frames = String(this.#frames);
        this.dispatchEvent(new CustomEvent('frame', { detail: this.#frames }));
      } catch (error) {
        if (this.#session.deviceLost) this.#restore();
        else this.#fail(error, 'Cannot draw');
      }
    });
  }

  /** A lost GPU device gets a new one; the scene lives in Rust and is kept. */
  #restore() {
    if (this.#restoring) return;
    this.dispatchEvent(new CustomEvent('restoring'));
    this.#restoring = this.#session.restoreGraphics().then(
      () => {
        this.#restoring = null;
        this.dispatchEvent(new CustomEvent('restored'));
        this.requestRender();
      },
      (error) => {
        this.#restoring = null;
        this.#fail(error, 'The graphics device was lost and could not be restored; reload the page');
      },
    );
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

  /** Keys on the focused canvas; returns true when the key was used. */
  handleKey(event) {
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
    this.#gestures.stop();
    for (const undo of this.#undo.splice(0)) undo();
    this.#session.destroy();
    this.#session.free();
  }
}
