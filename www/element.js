// <plate-sculpt>: a PlateSculptView with its own canvas, alert, status and a
// few controls, in a shadow root, for documentation pages.
import { PlateSculptView } from './view.js';
import { alertBox, fillReadouts, messageOf, showNoGpu, statusSentence } from './format.js';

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
    this.#showAlert = alertBox(alert);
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
      this.#showAlert(messageOf(error));
    }
  }

  async #start() {
    const canvas = /** @type {HTMLCanvasElement} */ (this.#el('canvas'));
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
      view.addEventListener('change', (e) => this.#update(/** @type {CustomEvent} */ (e).detail));
      view.addEventListener('error', (e) => {
        const { detail } = /** @type {CustomEvent} */ (e);
        this.#showAlert(`${detail.doing}: ${detail.message}`);
      });
      view.addEventListener('missed', () => { this.#el('.status').textContent = 'That click missed the surface.'; });
      this.#update(view.readouts());
      this.dispatchEvent(new CustomEvent('ready'));
    } catch (error) {
      showNoGpu(this.#el('.frame'), this.#showAlert, error);
    }
  }

  #update(r) {
    fillReadouts(this.#root, r);
    const slider = this.#el('input[type=range]');
    if (slider && this.#view) slider.value = String(this.#view.plate().q);
    this.#el('.status').textContent = statusSentence(r, { long: false });
  }
}
