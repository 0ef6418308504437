// The page: forwards clicks, drags and slider values to the Rust core and
// shows what it reports. All geometry and physics happen in Rust.
import init, { PlateSculpt } from './pkg/plate_sculpt.js';
import { drawMapping, drawProfile, formulas } from './teaching.js';

const $ = (id) => document.getElementById(id);
const canvas = $('canvas');
const viewport = canvas.closest('.viewport');
const alertBox = $('alert');
const status = $('status');
/** While a lost GPU device is being replaced, the app is busy: events wait. */
let restoring = null;

/** Shows a message where the visitor is looking; null hides it. */
function showAlert(message) {
  alertBox.textContent = message ?? '';
  alertBox.hidden = message == null;
}

/** Runs one action; a thrown error becomes the alert, prefixed by `what`. */
function attempt(what, action) {
  if (restoring) return undefined;
  try {
    const result = action();
    showAlert(null);
    return result;
  } catch (error) {
    showAlert(`${what}: ${error?.message ?? error}`);
    return undefined;
  }
}

/** A plain number with 6 significant digits, as the readouts show it. */
const plain = (x) => String(Number(x.toPrecision(6)));

const params = new URLSearchParams(location.search);
const hash = () => new URLSearchParams(location.hash.slice(1));
let app;
try {
  await init();
  app = await PlateSculpt.create(canvas, params.get('surface') ?? undefined, params.has('webgl2'));
} catch (error) {
  const message = `The 3D view cannot start: ${error?.message ?? error}`;
  viewport.replaceChildren(Object.assign(document.createElement('p'), { className: 'no-gpu', textContent: message }));
  showAlert(message);
  throw error;
}

// For tests and the browser console.
window.plateSculpt = app;
// A lost device is noticed by the next frame, which then restores it; the
// event asks for that frame at once. (It may also come late from a device
// already replaced: that frame then simply draws.) Read the id once: during
// a restore the session is busy and cannot be asked.
const sessionId = app.id;
addEventListener('plate-sculpt-device-lost', (event) => {
  if (event.detail === sessionId) requestRender();
});

let frameRequested = false;
function requestRender() {
  if (frameRequested || restoring) return;
  frameRequested = true;
  requestAnimationFrame(() => {
    frameRequested = false;
    if (restoring) return; // a restore began after this frame was asked for; it asks again
    try {
      app.render();
      viewport.dataset.backend = app.backend;
      // Counts drawn frames, so tests and embedders can wait for one.
      canvas.dataset.frames = String(Number(canvas.dataset.frames ?? 0) + 1);
    } catch (error) {
      if (app.deviceLost) restoreGraphics();
      else showAlert(`${error?.message ?? error}`);
    }
  });
}

/** A lost GPU device gets a new one; the scene lives in Rust and is kept. */
function restoreGraphics() {
  if (restoring) return;
  showAlert('The graphics device was lost; starting a new one. Your surface, boundary and settings are kept.');
  restoring = app.restoreGraphics().then(
    () => {
      restoring = null;
      showAlert('The graphics device was lost and has been restored; nothing was lost.');
      requestRender();
    },
    (error) => {
      restoring = null;
      showAlert(`The graphics device was lost and could not be restored: ${error?.message ?? error}. Reload the page.`);
    },
  );
}

// Teaching views: on by default where there is room for them.
const views = {
  mapping: $('show-mapping'),
  profile: $('show-profile'),
  formulas: $('show-formulas'),
  colours: $('show-colours'),
};
const roomy = matchMedia('(min-width: 721px)').matches;
for (const key of ['mapping', 'profile', 'formulas']) views[key].checked = roomy;
/** The profile's vertical scale: steady while sliders move, reset with the boundary. */
let profileRange = 0;
let boundaryVersion = 0;
let drawnVersion = -1;

function updateTeaching(r) {
  $('mapping-view').hidden = !views.mapping.checked;
  $('profile-view').hidden = !views.profile.checked;
  $('formulas').hidden = !views.formulas.checked;
  $('legend').hidden = !views.colours.checked;
  $('legend-max').textContent = `|m| = ${plain(Math.abs(r.m))}`;
  if (drawnVersion !== boundaryVersion) profileRange = 0;
  profileRange = Math.max(profileRange, 1.25 * Math.abs(r.m), 1e-3);
  if (views.mapping.checked || views.profile.checked) {
    const fetch = (get) => {
      try {
        return get();
      } catch (error) {
        return new Error(r.points < 3 ? 'Place at least three boundary points to see the mapping.' : error.message);
      }
    };
    if (views.mapping.checked) drawMapping($('mapping'), fetch(() => app.mappingView()), r.m);
    if (views.profile.checked) drawProfile($('profile'), fetch(() => app.profile()), r.m, profileRange);
  }
  drawnVersion = boundaryVersion;
  if (views.formulas.checked) {
    const text = formulas(app.plate(), r);
    $('formula-D').textContent = text.D;
    $('formula-m').textContent = text.m;
  }
}

function updateReadouts() {
  if (restoring) return;
  const r = app.readouts();
  const show = (key, text) => { document.querySelector(`[data-readout="${key}"]`).textContent = text; };
  show('D', plain(r.D));
  show('m', plain(r.m));
  show('max', plain(r.max));
  show('region', String(r.region));
  $('apply').disabled = !r.closed;
  $('undo').disabled = r.undo === 0;
  $('redo').disabled = r.redo === 0;
  $('reset').disabled = r.undo === 0;
  $('warnings').textContent = r.warnings.join(' ');
  const mesh = app.meshName ? `${app.meshName}: ` : '';
  status.textContent = mesh + (r.closed
    ? `Region closed: ${r.region} vertices move by up to ${plain(r.max)}. Drag the sliders, or click to start a new boundary.`
    : r.points === 0
      ? 'Click on the surface to place boundary points.'
      : `${r.points} point${r.points === 1 ? '' : 's'} placed. Press Enter or click the first point to close.`);
  updateTeaching(r);
}

function refresh() {
  updateReadouts();
  requestRender();
}

/** After the boundary changed: the teaching views must be recomputed. */
function boundaryEdited() {
  boundaryVersion++;
  refresh();
}

for (const view of Object.values(views)) {
  view.addEventListener('change', () => {
    app.setColourMap(views.colours.checked);
    refresh();
  });
}

// Sliders, each paired with a number box; both drive the same setter.
const materialIds = ['E', 'nu', 'h'];
function applyMaterial() {
  const [e, nu, h] = materialIds.map((id) => Number($(`${id}-value`).value));
  attempt('Cannot use these plate parameters', () => app.setMaterial(e, nu, h));
}
function applyForce() {
  attempt('Cannot use this force', () => app.setForce(Number($('q-value').value), $('axis').value));
}
for (const id of [...materialIds, 'q']) {
  const range = $(id);
  const number = $(`${id}-value`);
  const apply = id === 'q' ? applyForce : applyMaterial;
  range.addEventListener('input', () => { number.value = range.value; apply(); refresh(); });
  number.addEventListener('change', () => {
    if (number.value !== '' && Number.isFinite(Number(number.value))) range.value = number.value;
    apply();
    refresh();
  });
}
$('axis').addEventListener('change', () => { applyForce(); refresh(); });

/** Shows the session's parameters in the controls (after a preset). */
function showParameters() {
  const p = app.plate();
  for (const [id, value] of [['E', p.E], ['nu', p.nu], ['h', p.h], ['q', p.q]]) {
    $(id).value = String(value);
    $(`${id}-value`).value = String(value);
  }
  $('axis').value = p.axis;
  showSurface();
}

// Surfaces and the paper's figures.
const surfaceSelect = $('surface');
for (const { name, label } of PlateSculpt.surfaces()) {
  surfaceSelect.append(new Option(label, name, false, name === app.surface));
}
surfaceSelect.addEventListener('change', () => {
  if (!surfaceSelect.value) return;
  attempt('Cannot switch surface', () => app.setSurface(surfaceSelect.value));
  showSurface();
  presetSelect.value = '';
  history.replaceState(null, '', location.pathname + location.search);
  boundaryEdited();
});
const presetSelect = $('preset');
for (const { id, title } of PlateSculpt.presets()) presetSelect.append(new Option(title, id));

function loadPreset(id) {
  const loaded = attempt(`Cannot load figure "${id}"`, () => { app.loadPreset(id); return true; });
  if (loaded) {
    presetSelect.value = id;
    showParameters();
  }
  boundaryEdited();
  return loaded;
}
presetSelect.addEventListener('change', () => {
  if (!presetSelect.value) return;
  if (loadPreset(presetSelect.value)) history.replaceState(null, '', `#preset=${presetSelect.value}`);
});
function loadFromHash() {
  const id = hash().get('preset');
  if (id) loadPreset(id);
}
addEventListener('hashchange', loadFromHash);

// Meshes from files: the picker and drag-and-drop.
const MAX_FILE_BYTES = PlateSculpt.maxFileBytes();
async function openMesh(file) {
  if (!file) return;
  if (file.size > MAX_FILE_BYTES) {
    showAlert(`Cannot open ${file.name}: it is ${(file.size / 2 ** 20).toFixed(0)} MiB, more than the ${MAX_FILE_BYTES / 2 ** 20} MiB limit`);
    return;
  }
  const bytes = new Uint8Array(await file.arrayBuffer());
  const opened = attempt(`Cannot open ${file.name}`, () => { app.importMesh(bytes, file.name); return true; });
  if (opened) {
    presetSelect.value = '';
    history.replaceState(null, '', location.pathname + location.search);
    showSurface();
  }
  boundaryEdited();
}
$('mesh-file').addEventListener('change', (event) => openMesh(event.target.files[0]));
viewport.addEventListener('dragover', (event) => { event.preventDefault(); viewport.classList.add('dropping'); });
viewport.addEventListener('dragleave', () => viewport.classList.remove('dropping'));
viewport.addEventListener('drop', (event) => {
  event.preventDefault();
  viewport.classList.remove('dropping');
  openMesh(event.dataTransfer?.files?.[0]);
});

/** The surface menu shows the built-in surface, or the mesh file's name. */
function showSurface() {
  surfaceSelect.querySelector('option[value=""]')?.remove();
  if (app.meshName) {
    surfaceSelect.prepend(new Option(`Mesh: ${app.meshName}`, '', true, true));
  } else {
    surfaceSelect.value = app.surface;
  }
}

// Sculpting: apply, undo, redo, reset.
$('apply').addEventListener('click', () => { attempt('Cannot apply', () => app.apply()); boundaryEdited(); });
$('undo').addEventListener('click', () => { attempt('Cannot undo', () => app.undo()); boundaryEdited(); });
$('redo').addEventListener('click', () => { attempt('Cannot redo', () => app.redo()); boundaryEdited(); });
$('reset').addEventListener('click', () => { attempt('Cannot reset', () => app.reset()); boundaryEdited(); });

// Export as a download.
$('export').addEventListener('click', () => {
  const format = $('export-format').value;
  const bytes = attempt('Cannot export', () => app.exportMesh(format));
  if (!bytes) return;
  const base = (app.meshName || app.surface || 'mesh').replace(/\.[^.]*$/, '');
  const link = Object.assign(document.createElement('a'), {
    href: URL.createObjectURL(new Blob([bytes], { type: 'application/octet-stream' })),
    download: `${base}-sculpted.${format}`,
  });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 10_000);
});

// Boundary editing.
function closeBoundary() {
  attempt('Cannot close the boundary', () => app.close());
  boundaryEdited();
}
$('close').addEventListener('click', closeBoundary);
$('undo-point').addEventListener('click', () => { attempt('Cannot remove the point', () => app.removeLastPoint()); boundaryEdited(); });
$('clear').addEventListener('click', () => { attempt('Cannot clear', () => app.clearBoundary()); boundaryEdited(); });

document.addEventListener('keydown', (event) => {
  const target = event.target;
  if ((event.ctrlKey || event.metaKey) && (event.key === 'z' || event.key === 'Z' || event.key === 'y')) {
    if (target instanceof HTMLInputElement && target.type === 'number') return; // the box's own undo
    event.preventDefault();
    const redo = event.key === 'y' || event.shiftKey;
    attempt(redo ? 'Cannot redo' : 'Cannot undo', () => (redo ? app.redo() : app.undo()));
    boundaryEdited();
    return;
  }
  if (target instanceof HTMLInputElement || target instanceof HTMLSelectElement || target instanceof HTMLTextAreaElement) return;
  if (event.key === 'Enter') {
    if (target instanceof HTMLButtonElement) return; // the button's own click follows
    closeBoundary();
  } else if (event.key === 'Backspace') {
    event.preventDefault();
    attempt('Cannot remove the point', () => app.removeLastPoint());
    boundaryEdited();
  } else if (event.key === 'Escape') {
    attempt('Cannot clear', () => app.clearBoundary());
    boundaryEdited();
  }
});

// Pointer: a press that barely moves is a click, anything else orbits.
const DRAG_THRESHOLD = 4;
let press = null;
canvas.addEventListener('pointerdown', (event) => {
  canvas.setPointerCapture(event.pointerId);
  press = { x: event.clientX, y: event.clientY, lastX: event.clientX, lastY: event.clientY, dragging: false };
});
canvas.addEventListener('pointermove', (event) => {
  if (!press) return;
  if (!press.dragging && Math.hypot(event.clientX - press.x, event.clientY - press.y) > DRAG_THRESHOLD) {
    press.dragging = true;
  }
  if (press.dragging && !restoring) {
    app.orbit(event.clientX - press.lastX, event.clientY - press.lastY);
    requestRender();
  }
  press.lastX = event.clientX;
  press.lastY = event.clientY;
});
canvas.addEventListener('pointerup', (event) => {
  if (press && !press.dragging) {
    const box = canvas.getBoundingClientRect();
    const result = attempt('Cannot place a point', () => app.click(event.clientX - box.left, event.clientY - box.top));
    boundaryEdited();
    if (result === 'missed') status.textContent = 'That click missed the surface: click on the surface itself to place a point.';
  }
  press = null;
});
canvas.addEventListener('pointercancel', () => { press = null; });
canvas.addEventListener('wheel', (event) => {
  event.preventDefault();
  if (restoring) return;
  app.zoom(Math.exp(event.deltaY * 0.0015));
  requestRender();
}, { passive: false });

new ResizeObserver(() => {
  if (restoring) return;
  app.resize(canvas.clientWidth, canvas.clientHeight, devicePixelRatio);
  refresh();
}).observe(canvas);

loadFromHash();
refresh();
