// <plate-sculpt>: a PlateSculptView with its own canvas, poster, alert,
// status and a few controls, in a shadow root, for documentation pages. It
// starts when it comes near the viewport (loading="lazy", the default) or at
// once (loading="eager"), releases its GPU device when scrolled far away and
// takes it back, scene kept, when it returns. It follows the conventions
// docs authors know from <model-viewer> (poster, alt, load, error with
// detail.type, toBlob) and Observable (value, a bubbling input event).
import { PlateSculptView } from './view.js';
import { alertBox, fillReadouts, messageOf, showNoGpu, statusSentence } from './format.js';
import { FetchError, fetchBuffers, fetchMesh, meshAmong, meshName } from './fetch-mesh.js';
import { SETTING_ATTRIBUTES, setting } from './controls.generated.js';

/** A lazy element starts when it is within half a viewport of being seen. */
const NEAR = '50%';
/** A lazy element releases its device when more than two viewports away. */
const FAR = '200%';

/** Each watched element's reactions to the two observers. */
const reactions = new WeakMap();
/** @type {Record<string, IntersectionObserver>} */
const observers = {};

/** Calls `reactions.get(element)[key](isIntersecting)` from a page-wide observer with `margin`. */
function observer(key, margin) {
  observers[key] ??= new IntersectionObserver((entries) => {
    for (const entry of entries) reactions.get(entry.target)?.[key](entry.isIntersecting);
  }, { rootMargin: margin });
  return observers[key];
}

/** The attributes that set a setting (controls.generated.js): the model, the disk map, the mirror, …. */
const SETTING_NAMES = Object.keys(SETTING_ATTRIBUTES);

/** The `type` of the element's `error` event. */
const ERROR = { noGpu: 'no-gpu', deviceLost: 'device-lost', badState: 'bad-state', badFile: 'bad-file', fetch: 'fetch' };

/**
 * `<plate-sculpt preset="fig5c" controls="compact" height="360">`: a view
 * with its own canvas, alert and status, in a shadow root. Attributes:
 * `src` (a mesh file's URL: OBJ, STL, PLY or GLB, fetched once per page;
 * `state` then applies to it, its points in the file's units), `preset`,
 * `surface`, `state` (a link's hash), `controls` ("none" or
 * "compact": Close, Clear, Apply, Undo and a force slider), `height` (CSS
 * pixels, default 360), `webgl2`, `antialias` ("auto", "on" or "off", read
 * at the start), `loading` ("lazy" or "eager"), `poster`
 * (an image shown until the first frame), `alt` (the canvas's text
 * alternative). Events: `ready`, `load`, `progress` (`detail.totalProgress`
 * while `src` loads), `error` (`detail.type`: also `fetch` and `bad-file`
 * for `src`; `detail.message`), `input` and `change` (bubbling). The `view` property
 * is the `PlateSculptView` once `ready` has fired; `value` is the scene's
 * readouts, plate and link state. The settings' attributes (`model`, `map`,
 * `mirror`: `SETTING_ATTRIBUTES` in controls.generated.js) set those
 * settings; removing one sets its default.
 */

export class PlateSculptElement extends HTMLElement {
  static observedAttributes = ['src', 'preset', 'state', 'height', 'alt', 'poster', 'loading', ...SETTING_NAMES];
  #view = null;
  #root;
  #starting = null;
  #loaded = false;
  /** Whether the far observer sees the element within its margin. */
  #within = true;
  /** True while a slider step is editing: its edit is `input` (the slider's), not `change`. */
  #sliding = false;
  #value = null;
  /** The `src` being fetched and read (the poster stays meanwhile), or null. */
  #meshPending = null;
  /** Counts connections, so that a start from an earlier one is not kept. */
  #generation = 0;
  /** Shows a message in the element's alert, or hides it (null). */
  #showAlert = /** @type {(message: string | null) => void} */ (() => {});

  constructor() {
    super();
    this.#root = this.attachShadow({ mode: 'open' });
  }

  /** The view, once ready. */
  get view() {
    return this.#view;
  }

  /**
   * The scene for Observable's `viewof` and scripts: the readouts, `plate`
   * (E, nu, h, q, axis), `state` (a link's hash without '#'), `backend` and
   * `module`; null until the view has started.
   */
  get value() {
    if (this.#view && !this.#view.busy) this.#value = this.#snapshot();
    return this.#value;
  }

  #snapshot() {
    const view = this.#view;
    return { ...view.readouts(), plate: view.plate(), state: view.shareState(), backend: view.backend, module: view.module };
  }

  connectedCallback() {
    if (this.#starting) return;
    this.#render();
    reactions.set(this, { near: (on) => on && this.#activate(), far: (on) => this.#farAway(!on) });
    if (this.#eager()) this.#activate();
    observer('near', NEAR).observe(this);
    observer('far', FAR).observe(this);
  }

  disconnectedCallback() {
    this.#generation += 1;
    observers.near?.unobserve(this);
    observers.far?.unobserve(this);
    this.#view?.destroy();
    this.#view = null;
    this.#starting = null;
    this.#loaded = false;
  }

  attributeChangedCallback(name, before, after) {
    if (name === 'height') this.#sizeCanvas();
    if (name === 'alt') this.#labelCanvas();
    if (name === 'poster') this.#showPoster(Boolean(after) && !this.#loaded);
    // (Before connectedCallback, as when the element is upgraded, it starts there.)
    if (name === 'loading' && this.#el('canvas') && this.#eager()) this.#activate();
    if (SETTING_NAMES.includes(name)) {
      if (this.#view && before !== after) this.#tryState(() => this.#applySetting(name));
      return;
    }
    if (!this.#view || !after || before === after) return;
    if (name === 'src') this.#loadSrc(after);
    // (A state given while the mesh loads applies once it is read.)
    if (name === 'state' && this.#meshPending) return;
    if (name === 'preset') this.#tryState(() => this.#view.loadPreset(after));
    if (name === 'state') this.#tryState(() => this.#view.loadState(after));
  }

  /**
   * The setting attribute `name` on the view: removed, its setting's
   * default; empty, what the setting says an empty value means (the
   * mirror: the surface's own plane), else nothing.
   */
  #applySetting(name) {
    const s = setting(SETTING_ATTRIBUTES[name]);
    const value = this.getAttribute(name);
    if (value === null) this.#view.set(s.key, s.default);
    else if (value !== '' || s.empty !== null) this.#view.set(s.key, value);
  }

  /**
   * A snapshot of the view (`type` as `canvas.toBlob` takes it, PNG by
   * default), drawn for it; starts or resumes the view first if needed.
   * @param {string} [type]
   * @param {number} [quality]
   * @returns {Promise<Blob>}
   */
  async toBlob(type = 'image/png', quality = undefined) {
    this.#activate();
    await this.#starting;
    if (!this.#view) throw new Error('the 3D view could not start, so there is nothing to snapshot');
    await this.#view.resume();
    return this.#view.toBlob(type, quality);
  }

  #eager() {
    return this.getAttribute('loading') === 'eager';
  }

  #el(selector) {
    return this.#root.querySelector(selector);
  }

  #render() {
    const sheet = document.createElement('link');
    sheet.rel = 'stylesheet';
    sheet.href = new URL('./plate-sculpt.css', import.meta.url).href;
    const frame = Object.assign(document.createElement('div'), { className: 'frame' });
    frame.setAttribute('part', 'frame');
    const canvas = document.createElement('canvas');
    canvas.setAttribute('part', 'canvas');
    const poster = Object.assign(document.createElement('img'), { className: 'poster', alt: '', hidden: true });
    poster.setAttribute('part', 'poster');
    const alert = Object.assign(document.createElement('div'), { className: 'alert', hidden: true });
    alert.setAttribute('role', 'alert');
    alert.setAttribute('part', 'alert');
    const status = Object.assign(document.createElement('p'), { className: 'status' });
    status.setAttribute('aria-live', 'polite');
    status.setAttribute('part', 'status');
    frame.append(canvas, poster);
    // A mesh file dropped on the view replaces its surface.
    frame.addEventListener('dragover', (event) => event.preventDefault());
    frame.addEventListener('drop', (event) => {
      event.preventDefault();
      const { file, others } = meshAmong(event.dataTransfer?.files);
      if (file) this.#openFile(file, others);
    });
    this.#root.replaceChildren(sheet, frame, alert, status);
    this.#showAlert = alertBox(alert);
    if ((this.getAttribute('controls') ?? 'compact') === 'compact') this.#root.append(this.#controls());
    this.#sizeCanvas();
    this.#labelCanvas();
  }

  #controls() {
    const bar = Object.assign(document.createElement('div'), { className: 'controls' });
    bar.setAttribute('part', 'controls');
    const button = (label, action) => {
      const b = Object.assign(document.createElement('button'), { type: 'button', textContent: label });
      b.setAttribute('part', `button ${label.toLowerCase()}`);
      b.addEventListener('click', () => this.#try(action));
      return b;
    };
    const id = `q-${Math.random().toString(36).slice(2)}`;
    const label = Object.assign(document.createElement('label'), { htmlFor: id, textContent: 'Force q' });
    label.setAttribute('part', 'label');
    const q = setting('q');
    const slider = Object.assign(document.createElement('input'), { type: 'range', id, min: String(q.min), max: String(q.max), step: String(q.step) });
    slider.setAttribute('part', 'slider');
    // The slider's own input event (composed) goes on out as the element's:
    // it reaches the host's listeners after this one has changed the scene.
    slider.addEventListener('input', () => {
      this.#sliding = true;
      try {
        this.#try(() => this.#view.set('q', slider.value));
      } finally {
        this.#sliding = false;
      }
    });
    slider.addEventListener('change', () => {
      if (this.#view) this.#emit('change');
    });
    const m = Object.assign(document.createElement('output'), { className: 'm' });
    m.setAttribute('data-readout', 'm');
    m.setAttribute('part', 'readout');
    const equals = Object.assign(document.createElement('span'), { textContent: 'm =' });
    equals.setAttribute('part', 'label');
    bar.append(
      button('Close', () => this.#view.close()),
      button('Clear', () => this.#view.clear()),
      button('Apply', () => this.#view.apply()),
      button('Undo', () => this.#view.undo()),
      label,
      slider,
      equals,
      m,
    );
    return bar;
  }

  #sizeCanvas() {
    const height = Number(this.getAttribute('height') ?? 360);
    const px = `${Number.isFinite(height) && height >= 80 ? height : 360}px`;
    for (const node of [this.#el('canvas'), this.#el('.poster')]) if (node) node.style.height = px;
  }

  #labelCanvas() {
    const alt = this.getAttribute('alt') ?? '';
    if (this.#view) this.#view.alt = alt;
    else this.#el('canvas')?.setAttribute('aria-label', alt || '3D view; loading');
  }

  /** Shows the poster image (fetched on first showing) over the view, or hides it. */
  #showPoster(on) {
    const poster = /** @type {HTMLImageElement | null} */ (this.#el('.poster'));
    const src = this.getAttribute('poster');
    if (!poster) return;
    if (on && src && poster.getAttribute('src') !== src) poster.src = src;
    poster.hidden = !(on && src);
  }

  /** Near the viewport (or eager, or asked for a snapshot): start, or resume a released view. */
  #activate() {
    if (!this.isConnected) return;
    if (!this.#starting) {
      if (!this.#loaded) this.#showPoster(true);
      this.#starting = this.#start();
    } else if (this.#view?.released) {
      const view = this.#view;
      this.#showPoster(true);
      // (A failure is reported by the view's error event.) Scrolled far away meanwhile: release again.
      view.resume().then(() => this.#farAway(!this.#within), () => {});
    }
  }

  /** Far from the viewport (lazy elements only): release the device, keep the scene. */
  #farAway(far) {
    this.#within = !far;
    if (far && !this.#eager() && this.#view && !this.#view.released) this.#view.release();
  }

  /** Runs a control's edit: a refusal goes to the alert. */
  #try(action) {
    if (!this.#view) {
      this.#showAlert('The 3D view has not started yet.');
      return;
    }
    try {
      action();
      this.#showAlert(null);
    } catch (error) {
      this.#showAlert(messageOf(error));
    }
  }

  /** Loads a preset or a link's state from an attribute: a refusal is a `bad-state` error. */
  #tryState(action) {
    try {
      action();
      this.#showAlert(null);
    } catch (error) {
      this.#fail(ERROR.badState, messageOf(error));
    }
  }

  /** Shows `message` in the alert and dispatches `error` with `detail.type`. */
  #fail(type, message) {
    this.#showAlert(message);
    this.dispatchEvent(new CustomEvent('error', { detail: { type, message } }));
  }

  /** `input` (composed, like the native one) or `change`; both bubble. */
  #emit(type) {
    if (this.#view && !this.#view.busy) this.#value = this.#snapshot();
    this.dispatchEvent(new Event(type, { bubbles: true, composed: type === 'input' }));
  }

  /**
   * Fetches the mesh file at `src` (once per page), reads it into the view
   * and applies the `state` attribute to it, firing `progress` (with
   * `detail.totalProgress`, 0 to 1) meanwhile; the poster stays until it
   * is drawn. A failure is an `error` of type `fetch` or `bad-file`.
   */
  async #loadSrc(src) {
    const view = this.#view;
    const url = new URL(src, document.baseURI).href;
    this.#meshPending = url;
    this.#loaded = false;
    this.#showPoster(true);
    const progress = (fraction) => this.dispatchEvent(new CustomEvent('progress', { detail: { totalProgress: fraction } }));
    progress(0);
    try {
      const bytes = await fetchMesh(url, view.maxFileBytes(), (f) => progress(0.9 * f));
      if (view !== this.#view || this.#meshPending !== url) return;
      const name = meshName(url);
      const buffers = await fetchBuffers(url, bytes, view.maxFileBytes());
      if (view !== this.#view || this.#meshPending !== url) return;
      try {
        await view.loadMesh(bytes, name, buffers);
      } catch (error) {
        this.#fail(ERROR.badFile, `Cannot open ${name}: ${messageOf(error)}`);
        return;
      }
      const state = this.getAttribute('state');
      if (state) this.#tryState(() => view.loadState(state));
      else this.#showAlert(null);
      progress(1);
      this.#meshPending = null;
      view.requestRender();
    } catch (error) {
      if (view !== this.#view || this.#meshPending !== url) return;
      this.#fail(error instanceof FetchError ? ERROR.fetch : ERROR.badFile, messageOf(error));
    }
  }

  async #openFile(file, others = []) {
    if (!this.#view) return;
    try {
      await this.#view.loadMesh(file, file.name, others.length ? others : undefined);
      this.#showAlert(null);
    } catch (error) {
      this.#fail(ERROR.badFile, `Cannot open ${file.name}: ${messageOf(error)}`);
    }
  }

  async #start() {
    const canvas = /** @type {HTMLCanvasElement} */ (this.#el('canvas'));
    const generation = this.#generation;
    let view;
    try {
      // With `src`, the state applies to the mesh once it is read.
      const src = this.getAttribute('src');
      view = await PlateSculptView.create(canvas, {
        preset: src ? undefined : this.getAttribute('preset') ?? undefined,
        surface: src ? undefined : this.getAttribute('surface') ?? undefined,
        state: src ? undefined : this.getAttribute('state') ?? undefined,
        webgl2: this.hasAttribute('webgl2'),
        antialias: this.getAttribute('antialias') ?? undefined,
        host: this,
        alt: this.getAttribute('alt') ?? '',
      });
    } catch (error) {
      if (generation !== this.#generation) return;
      // The poster stays where no 3D view can start, with the message below.
      const frame = this.#el('.frame');
      frame.classList.add('failed');
      canvas.hidden = true;
      /** @type {HTMLImageElement} */ (this.#el('.poster')).alt = this.getAttribute('alt') ?? '';
      const note = document.createElement('div');
      frame.append(note);
      const message = showNoGpu(note, () => {}, error);
      this.#fail(ERROR.noGpu, message);
      return;
    }
    if (generation !== this.#generation) {
      view.destroy();
      return;
    }
    this.#view = view;
    view.addEventListener('change', () => {
      this.#update(view.readouts());
      // A slider step's event is the slider's own input event.
      if (this.#sliding) this.#value = this.#snapshot();
      else this.#emit('change');
    });
    view.addEventListener('camera', () => this.#emit('input'));
    view.addEventListener('error', (e) => {
      const { detail } = /** @type {CustomEvent} */ (e);
      const message = `${detail.doing}: ${detail.message}`;
      if (detail.type === ERROR.deviceLost) this.#fail(ERROR.deviceLost, message);
      else this.#showAlert(message);
    });
    view.addEventListener('restoring', () => {
      this.#fail(ERROR.deviceLost, 'The graphics device was lost; starting a new one. The scene is kept.');
    });
    view.addEventListener('restored', () => this.#showAlert(null));
    view.addEventListener('frame', () => {
      if (this.#meshPending) return;
      this.#showPoster(false);
      if (this.#loaded) return;
      this.#loaded = true;
      this.dispatchEvent(new Event('load'));
    });
    view.addEventListener('missed', () => { this.#el('.status').textContent = 'That click missed the surface.'; });
    for (const name of SETTING_NAMES.filter((a) => this.hasAttribute(a))) {
      try {
        this.#applySetting(name);
      } catch (error) {
        view.startError ??= error;
      }
    }
    this.#update(view.readouts());
    this.#value = this.#snapshot();
    this.dispatchEvent(new CustomEvent('ready'));
    // The value went from null to the scene: Observable's viewof reads it on `input`.
    this.#emit('input');
    if (view.startError) this.#fail(ERROR.badState, view.startError.message);
    const src = this.getAttribute('src');
    if (src) this.#loadSrc(src);
    // Scrolled far away while it started.
    if (!this.#within && !this.#eager()) view.release();
  }

  #update(r) {
    fillReadouts(this.#root, r);
    const slider = this.#el('input[type=range]');
    if (slider && this.#view) slider.value = String(this.#view.plate().q);
    if (this.#view) this.#el('.status').textContent = statusSentence(this.#view, { long: false });
  }
}
