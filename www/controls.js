// The demo page's controls: the settings (each control marked
// `data-setting`, wired from the table in controls.generated.js), the
// surface and figure menus, the boundary and sculpting buttons, mesh files
// (picker and drop), export, and the keys that reach the view from anywhere.
import { SETTINGS, setting } from './controls.generated.js';
import { meshAmong } from './fetch-mesh.js';

/** The page's element with this id (the page's own ids; any, so that each is used as what it is). */
const $ = (/** @type {string} */ id) => /** @type {any} */ (document.getElementById(id));

/** Wires the controls to `view`; `attempt(what, action)` runs an edit and reports a refusal. */
export function bindControls(view, { attempt, showAlert }) {
  // The settings: every element with `data-setting="key"` (the table in
  // controls.generated.js says each one's range, default and values). A
  // slider and its number box drive the same setting; a setting's group
  // (the material, the force) is applied together, from what its controls
  // show, as the sliders always were; a checkbox turns its setting on (the
  // value of the control its `data-value-from` names, or its `data-on`) or
  // off (its `data-off`, else the setting's default).
  for (const element of settingControls()) {
    const s = setting(element.dataset.setting);
    if (s.kind === 'number' && element instanceof HTMLInputElement) {
      Object.assign(element, { step: String(s.step), value: s.default });
      if (element.type === 'range') Object.assign(element, { min: String(s.min), max: String(s.max), value: s.default });
    }
  }
  const apply = (/** @type {string} */ key) => {
    const s = setting(key);
    const keys = s.group ? SETTINGS.filter((t) => t.group === s.group).map((t) => t.key) : [key];
    // (The others only where their controls show another value than the
    // session has: one edit for one control moved.)
    const same = (/** @type {string} */ k, /** @type {string} */ shown) => {
      const now = view.setting(k);
      return setting(k).kind === 'number' ? Number(now) === Number(shown) && shown !== '' : now === shown;
    };
    const done = attempt(`Cannot set the ${s.group ?? s.label}`, () => {
      for (const k of keys) {
        const shown = valueShown(k);
        if (k === key || !same(k, shown)) view.set(k, shown);
      }
      return true;
    });
    // A refused checkbox shows what the session kept (a mirror that does not fit).
    if (done === undefined) for (const box of settingControls(key)) if (box.type === 'checkbox') box.checked = isOn(box, view.setting(key));
  };
  for (const element of settingControls()) {
    const key = element.dataset.setting;
    if (element.type === 'range') {
      element.addEventListener('input', () => { for (const twin of settingControls(key)) twin.value = element.value; apply(key); });
    } else if (element.type === 'number') {
      element.addEventListener('change', () => {
        for (const twin of settingControls(key)) if (twin.type === 'range' && element.value !== '' && Number.isFinite(Number(element.value))) twin.value = element.value;
        apply(key);
      });
    } else {
      element.addEventListener('change', () => apply(key));
    }
    // The control a checkbox takes its value from applies it while the box is on.
    const source = element.dataset.valueFrom && $(element.dataset.valueFrom);
    source?.addEventListener('change', () => { if (element.checked) apply(key); });
  }

  // Surfaces and the paper's figures.
  const surfaceSelect = $('surface');
  for (const { name, label } of view.surfaces()) surfaceSelect.append(new Option(label, name));
  surfaceSelect.addEventListener('change', () => {
    if (!surfaceSelect.value) return;
    attempt('Cannot switch surface', () => view.setSurface(surfaceSelect.value));
    $('preset').value = '';
    showSurface(view);
  });
  const presetSelect = $('preset');
  for (const { id, title } of view.presets()) presetSelect.append(new Option(title, id));
  presetSelect.addEventListener('change', () => {
    if (!presetSelect.value) return;
    if (attempt(`Cannot load figure "${presetSelect.value}"`, () => { view.loadPreset(presetSelect.value); return true; })) showParameters(view);
  });

  // Meshes from files: the picker and drag-and-drop.
  const viewport = $('canvas').closest('.viewport');
  const openMesh = async (files) => {
    const { file, others } = meshAmong(files);
    if (!file) return;
    try {
      await view.loadMesh(file, file.name, others.length ? others : undefined);
      showAlert(null);
      presetSelect.value = '';
      showSurface(view);
    } catch (error) {
      showAlert(`Cannot open ${file.name}: ${error?.message ?? error}`);
    }
  };
  $('mesh-file').addEventListener('change', () => openMesh($('mesh-file').files));
  viewport.addEventListener('dragover', (event) => { event.preventDefault(); viewport.classList.add('dropping'); });
  viewport.addEventListener('dragleave', () => viewport.classList.remove('dropping'));
  viewport.addEventListener('drop', (/** @type {DragEvent} */ event) => {
    event.preventDefault();
    viewport.classList.remove('dropping');
    openMesh(event.dataTransfer?.files);
  });

  // Sculpting: apply, undo, redo, reset; the boundary buttons.
  const buttons = {
    apply: ['Cannot apply', () => view.apply()],
    undo: ['Cannot undo', () => view.undo()],
    redo: ['Cannot redo', () => view.redo()],
    reset: ['Cannot reset', () => view.reset()],
    close: ['Cannot close the boundary', () => view.close()],
    'undo-point': ['Cannot remove the point', () => view.removeLastPoint()],
    clear: ['Cannot clear', () => view.clear()],
    'reset-load': ['Cannot reset the load', () => view.resetLoad()],
  };
  for (const [id, [what, action]] of Object.entries(buttons)) $(id).addEventListener('click', () => attempt(what, action));

  // Export as a download.
  $('export').addEventListener('click', () => {
    const format = $('export-format').value;
    const bytes = attempt('Cannot export', () => view.exportMesh(format));
    if (!bytes) return;
    const base = (view.meshName || view.surface || 'mesh').replace(/\.[^.]*$/, '');
    const link = Object.assign(document.createElement('a'), {
      href: URL.createObjectURL(new Blob([bytes], { type: 'application/octet-stream' })),
      download: `${base}-sculpted.${format}`,
    });
    document.body.append(link);
    link.click();
    link.remove();
    setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
  });

  // The view's keys also work with the focus elsewhere on the page, except
  // in fields that use them themselves.
  document.addEventListener('keydown', (event) => {
    if (event.defaultPrevented) return;
    const target = event.target;
    const typing = target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement;
    const ctrl = event.ctrlKey || event.metaKey;
    if (typing && !(ctrl && target.type !== 'number' && target.type !== 'text')) return;
    if (event.key === 'Enter' && target instanceof HTMLButtonElement) return; // the button's own click follows
    if (event.key.startsWith('Arrow') && target !== document.body) return; // arrows move sliders and focus
    view.handleKey(event);
  });
}

/** The readouts' buttons: Apply needs a region, Undo and Reset a history, Redo an undone step. */
export function enableButtons(r) {
  $('apply').disabled = !r.closed;
  $('undo').disabled = r.undo === 0;
  $('redo').disabled = r.redo === 0;
  $('reset').disabled = r.undo === 0;
  $('reset-load').disabled = !r.closed;
}

/** The page's controls of the setting `key` (of every setting without one). */
function settingControls(key = undefined) {
  const selector = key === undefined ? '[data-setting]' : `[data-setting="${key}"]`;
  return /** @type {any[]} */ ([...document.querySelectorAll(selector)]);
}

/** Whether a checkbox shows its setting's `value` as on. */
function isOn(box, value) {
  return value !== (box.dataset.off ?? setting(box.dataset.setting).default);
}

/** The value the page's controls show for the setting `key`. */
function valueShown(key) {
  const [control] = settingControls(key).filter((c) => c.type !== 'range');
  const element = control ?? settingControls(key)[0];
  if (element.type !== 'checkbox') return element.value;
  if (!element.checked) return element.dataset.off ?? setting(key).default;
  return element.dataset.valueFrom ? $(element.dataset.valueFrom).value : element.dataset.on;
}

/** Shows the session's settings in the controls (after a figure or a link). */
export function showParameters(view) {
  for (const element of settingControls()) {
    const value = view.setting(element.dataset.setting);
    if (element.type !== 'checkbox') element.value = value;
    else {
      element.checked = isOn(element, value);
      const source = element.dataset.valueFrom && $(element.dataset.valueFrom);
      if (source && element.checked) source.value = value;
    }
  }
  showSurface(view);
}

/** The surface menu shows the built-in surface, or the mesh file's name. */
function showSurface(view) {
  const surfaceSelect = $('surface');
  surfaceSelect.querySelector('option[value=""]')?.remove();
  if (view.meshName) surfaceSelect.prepend(new Option(`Mesh: ${view.meshName}`, '', true, true));
  else surfaceSelect.value = view.surface;
}
