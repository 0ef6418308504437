// plate-sculpt, embeddable: `PlateSculptView` puts a sculpting session on a
// canvas (input, rendering, recovery from a lost GPU device), and the
// `<plate-sculpt>` element wraps one with a few controls for documentation
// pages. Both are documented in the README. All geometry and physics run in
// the Rust core (./pkg).
import init, { PlateSculpt } from './pkg/plate_sculpt.js';

let loading;
/** Loads the WebAssembly module once per page; every view awaits it. */
export function ready() {
  loading ??= init();
  return loading;
}

/** A press that moves less than this many CSS pixels is a click (or tap). */
const DRAG_THRESHOLD = 4;
/** A press held this long without moving closes the boundary (touch has no Enter). */
const LONG_PRESS_MS = 600;
/** Camera steps for the keyboard. */
const KEY_ORBIT_PX = 12;
const KEY_ZOOM = 1.15;

const plain = (x) => String(Number(x.toPrecision(6)));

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
  #canvas;
  #host;
  #restoring = null;
  #frameRequested = false;
  #frames = 0;
  #press = null;
  #pointers = new Map();
  #undo = [];
  #destroyed = false;

  /**
   * Starts a view on `canvas`. Options: `surface` (a built-in surface name),
   * `preset` (a figure id), `state` (a link's hash, see `shareState`),
   * `webgl2` (force the WebGL2 backend), `host` (the element that gets
   * `data-backend`; the canvas's parent by default).
   */
  static async create(canvas, options = {}) {
    await ready();
    const session = await PlateSculpt.create(canvas, options.surface ?? undefined, Boolean(options.webgl2));
    const view = new PlateSculptView(canvas, session, options.host ?? canvas.parentElement);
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
  constructor(canvas, session, host) {
    super();
    this.#canvas = canvas;
    this.#session = session;
    this.#host = host;
    canvas.tabIndex = 0;
    this.#listen(canvas, 'pointerdown', (e) => this.#pointerDown(e));
    this.#listen(canvas, 'pointermove', (e) => this.#pointerMove(e));
    this.#listen(canvas, 'pointerup', (e) => this.#pointerUp(e));
    this.#listen(canvas, 'pointercancel', (e) => this.#pointerCancel(e));
    this.#listen(canvas, 'wheel', (e) => this.#wheel(e), { passive: false });
    this.#listen(canvas, 'keydown', (e) => this.#key(e));
    this.#listen(canvas, 'contextmenu', (e) => e.preventDefault());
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

  #moved() {
    this.dispatchEvent(new CustomEvent('camera'));
    this.requestRender();
  }

  #fail(error, doing = 'That did not work') {
    this.dispatchEvent(new CustomEvent('error', { detail: { message: error?.message ?? String(error), doing } }));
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
    const limit = PlateSculpt.maxFileBytes();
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

  #pointerDown(event) {
    if (this.#restoring) return;
    try {
      // Keep getting moves when the pointer leaves the canvas mid-drag.
      this.#canvas.setPointerCapture(event.pointerId);
    } catch {
      // A pointer the browser no longer tracks (a synthetic one) cannot be captured; carry on.
    }
    this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    if (this.#pointers.size === 1) {
      this.#press = { id: event.pointerId, x: event.clientX, y: event.clientY, moved: false, done: false };
      const press = this.#press;
      press.timer = setTimeout(() => {
        // A long press closes the boundary, where there is no Enter key.
        if (this.#press === press && !press.moved && this.readouts().points >= 3) {
          press.done = true;
          this.#input('Cannot close the boundary', (s) => s.close());
        }
      }, LONG_PRESS_MS);
    } else {
      this.#cancelPress();
    }
  }

  #pointerMove(event) {
    const last = this.#pointers.get(event.pointerId);
    if (!last || this.#restoring) return;
    if (this.#pointers.size === 2) {
      // Pinch: the change in distance between the two fingers zooms.
      const other = [...this.#pointers.entries()].find(([id]) => id !== event.pointerId)[1];
      const before = Math.hypot(last.x - other.x, last.y - other.y);
      const after = Math.hypot(event.clientX - other.x, event.clientY - other.y);
      if (before > 0 && after > 0) {
        this.#session.zoom(before / after);
        this.#moved();
      }
    } else if (this.#press) {
      const press = this.#press;
      if (!press.moved && Math.hypot(event.clientX - press.x, event.clientY - press.y) > DRAG_THRESHOLD) {
        press.moved = true;
        clearTimeout(press.timer);
      }
      if (press.moved) {
        this.#session.orbit(event.clientX - last.x, event.clientY - last.y);
        this.#moved();
      }
    }
    this.#pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
  }

  #pointerUp(event) {
    const press = this.#press;
    this.#pointers.delete(event.pointerId);
    if (!press || press.id !== event.pointerId) return;
    clearTimeout(press.timer);
    this.#press = null;
    if (press.moved || press.done || this.#restoring) return;
    const box = this.#canvas.getBoundingClientRect();
    const result = this.#input('Cannot place a point', (s) => s.click(event.clientX - box.left, event.clientY - box.top));
    if (result === 'missed') this.dispatchEvent(new CustomEvent('missed'));
  }

  #pointerCancel(event) {
    this.#pointers.delete(event.pointerId);
    this.#cancelPress();
  }

  #cancelPress() {
    if (this.#press) clearTimeout(this.#press.timer);
    this.#press = null;
  }

  #wheel(event) {
    event.preventDefault();
    if (this.#restoring) return;
    this.#session.zoom(Math.exp(event.deltaY * 0.0015));
    this.#moved();
  }

  /** Keys on the focused canvas; returns true when the key was used. */
  handleKey(event) {
    const ctrl = event.ctrlKey || event.metaKey;
    const camera = { ArrowLeft: [-KEY_ORBIT_PX, 0], ArrowRight: [KEY_ORBIT_PX, 0], ArrowUp: [0, -KEY_ORBIT_PX], ArrowDown: [0, KEY_ORBIT_PX] };
    if (ctrl && (event.key === 'z' || event.key === 'Z' || event.key === 'y')) {
      const redo = event.key === 'y' || event.shiftKey;
      this.#input(redo ? 'Cannot redo' : 'Cannot undo', (s) => (redo ? s.redo() : s.undo()));
    } else if (event.key === 'Enter') {
      this.#input('Cannot close the boundary', (s) => s.close());
    } else if (event.key === 'Backspace') {
      this.#input('Cannot remove the point', (s) => s.removeLastPoint());
    } else if (event.key === 'Escape') {
      this.#input('Cannot clear', (s) => s.clearBoundary());
    } else if (camera[event.key] && !this.#restoring) {
      this.#session.orbit(...camera[event.key]);
      this.#moved();
    } else if ((event.key === '+' || event.key === '=' || event.key === '-') && !this.#restoring) {
      this.#session.zoom(event.key === '-' ? KEY_ZOOM : 1 / KEY_ZOOM);
      this.#moved();
    } else {
      return false;
    }
    event.preventDefault();
    return true;
  }

  #key(event) {
    this.handleKey(event);
  }

  /** Frees the GPU device and the session, and removes every listener this view added. */
  destroy() {
    if (this.#destroyed) return;
    this.#destroyed = true;
    this.#cancelPress();
    for (const undo of this.#undo.splice(0)) undo();
    this.#session.destroy();
    this.#session.free();
  }
}

/**
 * `<plate-sculpt preset="fig5c" controls="compact" height="360">`: a view
 * with its own canvas, alert and status, in a shadow root. Attributes:
 * `preset`, `surface`, `state` (a link's hash), `controls` ("none" or
 * "compact": Close, Clear, Apply, Undo and a force slider), `height` (CSS
 * pixels, default 360), `webgl2`. The `view` property is the
 * `PlateSculptView` once the `ready` event has fired.
 */
export class PlateSculptElement extends HTMLElement {
  static observedAttributes = ['preset', 'height'];
  #view = null;
  #root;
  #starting = null;

  constructor() {
    super();
    this.#root = this.attachShadow({ mode: 'open' });
  }

  /** The view, once ready. */
  get view() {
    return this.#view;
  }

  connectedCallback() {
    if (this.#starting) return;
    this.#render();
    this.#starting = this.#start();
  }

  disconnectedCallback() {
    this.#view?.destroy();
    this.#view = null;
    this.#starting = null;
  }

  attributeChangedCallback(name, before, after) {
    if (name === 'height') this.#sizeCanvas();
    if (name === 'preset' && this.#view && after && before !== after) this.#try(() => this.#view.loadPreset(after));
  }

  #el(selector) {
    return this.#root.querySelector(selector);
  }

  #render() {
    const sheet = document.createElement('link');
    sheet.rel = 'stylesheet';
    sheet.href = new URL('./plate-sculpt.css', import.meta.url).href;
    const frame = document.createElement('div');
    frame.className = 'frame';
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-label', '3D view; loading');
    const alert = Object.assign(document.createElement('div'), { className: 'alert', hidden: true });
    alert.setAttribute('role', 'alert');
    const status = Object.assign(document.createElement('p'), { className: 'status' });
    status.setAttribute('aria-live', 'polite');
    frame.append(canvas);
    this.#root.replaceChildren(sheet, frame, alert, status);
    if ((this.getAttribute('controls') ?? 'compact') === 'compact') this.#root.append(this.#controls());
    this.#sizeCanvas();
  }

  #controls() {
    const bar = Object.assign(document.createElement('div'), { className: 'controls' });
    const button = (label, action) => {
      const b = Object.assign(document.createElement('button'), { type: 'button', textContent: label });
      b.addEventListener('click', () => this.#try(action));
      return b;
    };
    const id = `q-${Math.random().toString(36).slice(2)}`;
    const label = Object.assign(document.createElement('label'), { htmlFor: id, textContent: 'Force q' });
    const slider = Object.assign(document.createElement('input'), { type: 'range', id, min: '-300', max: '300', step: '1' });
    slider.addEventListener('input', () => this.#try(() => this.#view.setForce(Number(slider.value), this.#view.plate().axis)));
    const m = Object.assign(document.createElement('output'), { className: 'm' });
    m.setAttribute('data-readout', 'm');
    bar.append(
      button('Close', () => this.#view.close()),
      button('Clear', () => this.#view.clear()),
      button('Apply', () => this.#view.apply()),
      button('Undo', () => this.#view.undo()),
      label,
      slider,
      Object.assign(document.createElement('span'), { textContent: 'm =' }),
      m,
    );
    return bar;
  }

  #sizeCanvas() {
    const canvas = this.#el('canvas');
    const height = Number(this.getAttribute('height') ?? 360);
    if (canvas) canvas.style.height = `${Number.isFinite(height) && height >= 80 ? height : 360}px`;
  }

  #try(action) {
    try {
      action();
      this.#showAlert(null);
    } catch (error) {
      this.#showAlert(error?.message ?? String(error));
    }
  }

  #showAlert(message) {
    const alert = this.#el('.alert');
    if (!alert) return;
    alert.textContent = message ?? '';
    alert.hidden = message == null;
  }

  async #start() {
    const canvas = this.#el('canvas');
    try {
      const view = await PlateSculptView.create(canvas, {
        preset: this.getAttribute('preset') ?? undefined,
        surface: this.getAttribute('surface') ?? undefined,
        state: this.getAttribute('state') ?? undefined,
        webgl2: this.hasAttribute('webgl2'),
        host: this,
      });
      if (!this.isConnected) {
        view.destroy();
        return;
      }
      this.#view = view;
      if (view.startError) this.#showAlert(view.startError.message);
      view.addEventListener('change', (e) => this.#update(e.detail));
      view.addEventListener('error', (e) => this.#showAlert(`${e.detail.doing}: ${e.detail.message}`));
      view.addEventListener('missed', () => { this.#el('.status').textContent = 'That click missed the surface.'; });
      this.#update(view.readouts());
      this.dispatchEvent(new CustomEvent('ready'));
    } catch (error) {
      const message = `The 3D view cannot start: ${error?.message ?? error}`;
      this.#el('.frame').replaceChildren(Object.assign(document.createElement('p'), { className: 'no-gpu', textContent: message }));
      this.#showAlert(message);
    }
  }

  #update(r) {
    const m = this.#el('output.m');
    if (m) m.textContent = plain(r.m);
    const slider = this.#el('input[type=range]');
    if (slider && this.#view) slider.value = String(this.#view.plate().q);
    this.#el('.status').textContent = r.closed
      ? `m = ${plain(r.m)}; ${r.region} vertices move by up to ${plain(r.max)}.`
      : r.points ? `${r.points} points; Enter or a long press closes.` : 'Click the surface to draw a boundary.';
  }
}

if (!customElements.get('plate-sculpt')) customElements.define('plate-sculpt', PlateSculptElement);
