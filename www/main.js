// The demo page: its controls, readouts, teaching views and link, around one
// PlateSculptView (plate-sculpt.js), which owns the canvas and its input.
// All geometry and physics happen in Rust.
import { PlateSculptView } from './plate-sculpt.js';
import { PlateSculpt } from './pkg/plate_sculpt.js';
import { drawMapping, drawProfile, formulas } from './teaching.js';

const $ = (id) => document.getElementById(id);
const canvas = $('canvas');
const viewport = canvas.closest('.viewport');
const alertBox = $('alert');
const status = $('status');

/** Shows a message where the visitor is looking; null hides it. */
function showAlert(message) {
  alertBox.textContent = message ?? '';
  alertBox.hidden = message == null;
}

let view;
/** Runs one edit; a thrown error becomes the alert, prefixed by `what`. */
function attempt(what, action) {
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
try {
  view = await PlateSculptView.create(canvas, { surface: params.get('surface') ?? undefined, webgl2: params.has('webgl2'), host: viewport });
} catch (error) {
  const message = `The 3D view cannot start: ${error?.message ?? error}`;
  viewport.replaceChildren(Object.assign(document.createElement('p'), { className: 'no-gpu', textContent: message }));
  showAlert(message);
  throw error;
}
// For tests and the browser console.
window.plateSculpt = view.session;
window.plateSculptView = view;

view.addEventListener('error', (event) => showAlert(`${event.detail.doing}: ${event.detail.message}`));
view.addEventListener('missed', () => {
  status.textContent = 'That click missed the surface: click on the surface itself to place a point.';
});
view.addEventListener('restoring', () => showAlert('The graphics device was lost; starting a new one. Your surface, boundary and settings are kept.'));
view.addEventListener('restored', () => showAlert('The graphics device was lost and has been restored; nothing was lost.'));

// Teaching views: on by default where there is room for them.
const views = {
  mapping: $('show-mapping'),
  profile: $('show-profile'),
  formulas: $('show-formulas'),
  colours: $('show-colours'),
};
const roomy = matchMedia('(min-width: 721px)').matches;
for (const key of ['mapping', 'profile', 'formulas']) views[key].checked = roomy;
const shownViews = () => Object.keys(views).filter((k) => views[k].checked).join(',');
/** The profile's vertical scale: steady while sliders move, reset with the boundary. */
let profileRange = 0;
let lastBoundary = '';

function updateTeaching(r) {
  $('mapping-view').hidden = !views.mapping.checked;
  $('profile-view').hidden = !views.profile.checked;
  $('formulas').hidden = !views.formulas.checked;
  $('legend').hidden = !views.colours.checked;
  $('legend-max').textContent = `|m| = ${plain(Math.abs(r.m))}`;
  // A new boundary (or surface) gets a new scale.
  const boundary = `${r.points}:${r.closed}:${r.region}:${view.surface}:${view.meshName}:${r.undo}`;
  if (boundary !== lastBoundary) profileRange = 0;
  lastBoundary = boundary;
  profileRange = Math.max(profileRange, 1.25 * Math.abs(r.m), 1e-3);
  const fetch = (get) => {
    try {
      return get();
    } catch (error) {
      return new Error(r.points < 3 ? 'Place at least three boundary points to see the mapping.' : error.message);
    }
  };
  if (views.mapping.checked) drawMapping($('mapping'), fetch(() => view.mappingView()), r.m);
  if (views.profile.checked) drawProfile($('profile'), fetch(() => view.profile()), r.m, profileRange);
  if (views.formulas.checked) {
    const text = formulas(view.plate(), r);
    $('formula-D').textContent = text.D;
    $('formula-m').textContent = text.m;
  }
}

function updateReadouts(r = view.readouts()) {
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
  const mesh = view.meshName ? `${view.meshName}: ` : '';
  status.textContent = mesh + (r.closed
    ? `Region closed: ${r.region} vertices move by up to ${plain(r.max)}. Drag the sliders, or click to start a new boundary.`
    : r.points === 0
      ? 'Click on the surface to place boundary points.'
      : `${r.points} point${r.points === 1 ? '' : 's'} placed. Press Enter or click the first point to close.`);
  updateTeaching(r);
}

// The link follows the scene (without adding history entries), so a reload
// or a copied address reproduces it.
let linkTimer = 0;
let following = true;
function updateLink() {
  clearTimeout(linkTimer);
  linkTimer = setTimeout(() => {
    if (!following || view.busy) return;
    const hash = `#${view.shareState(shownViews())}`;
    if (location.hash !== hash) history.replaceState(null, '', hash);
  }, 200);
}

view.addEventListener('change', (event) => {
  // An edit that went through: any earlier complaint is stale.
  showAlert(null);
  updateReadouts(event.detail);
  updateLink();
});
view.addEventListener('camera', updateLink);
for (const box of Object.values(views)) {
  box.addEventListener('change', () => {
    attempt('Cannot show the colours', () => view.setColourMap(views.colours.checked));
    updateLink();
  });
}

// Sliders, each paired with a number box; both drive the same setter.
const materialIds = ['E', 'nu', 'h'];
function applyMaterial() {
  const [e, nu, h] = materialIds.map((id) => Number($(`${id}-value`).value));
  attempt('Cannot use these plate parameters', () => view.setMaterial(e, nu, h));
}
function applyForce() {
  attempt('Cannot use this force', () => view.setForce(Number($('q-value').value), $('axis').value));
}
for (const id of [...materialIds, 'q']) {
  const range = $(id);
  const number = $(`${id}-value`);
  const apply = id === 'q' ? applyForce : applyMaterial;
  range.addEventListener('input', () => { number.value = range.value; apply(); });
  number.addEventListener('change', () => {
    if (number.value !== '' && Number.isFinite(Number(number.value))) range.value = number.value;
    apply();
  });
}
$('axis').addEventListener('change', applyForce);

/** Shows the session's parameters in the controls (after a figure or a link). */
function showParameters() {
  const p = view.plate();
  for (const [id, value] of [['E', p.E], ['nu', p.nu], ['h', p.h], ['q', p.q]]) {
    $(id).value = String(value);
    $(`${id}-value`).value = String(value);
  }
  $('axis').value = p.axis;
  showSurface();
}

// Surfaces and the paper's figures.
const surfaceSelect = $('surface');
for (const { name, label } of PlateSculpt.surfaces()) surfaceSelect.append(new Option(label, name));
/** The surface menu shows the built-in surface, or the mesh file's name. */
function showSurface() {
  surfaceSelect.querySelector('option[value=""]')?.remove();
  if (view.meshName) surfaceSelect.prepend(new Option(`Mesh: ${view.meshName}`, '', true, true));
  else surfaceSelect.value = view.surface;
}
surfaceSelect.addEventListener('change', () => {
  if (!surfaceSelect.value) return;
  attempt('Cannot switch surface', () => view.setSurface(surfaceSelect.value));
  presetSelect.value = '';
  showSurface();
});
const presetSelect = $('preset');
for (const { id, title } of PlateSculpt.presets()) presetSelect.append(new Option(title, id));
presetSelect.addEventListener('change', () => {
  if (!presetSelect.value) return;
  if (attempt(`Cannot load figure "${presetSelect.value}"`, () => { view.loadPreset(presetSelect.value); return true; })) showParameters();
});

/** Loads the scene a link names; a bad link leaves the default scene and says why. */
function loadLink() {
  const hash = location.hash.slice(1);
  if (!hash) return;
  following = false;
  try {
    const { warnings, views: shown } = view.loadState(hash);
    if (shown) {
      for (const [key, box] of Object.entries(views)) box.checked = shown.includes(key);
      view.setColourMap(views.colours.checked);
    }
    presetSelect.value = new URLSearchParams(hash).get('preset') ?? '';
    showParameters();
    showAlert(warnings.length ? `Parts of the link were ignored: ${warnings.join('; ')}.` : null);
  } catch (error) {
    attempt('Cannot show the default scene', () => view.setSurface('plane'));
    showParameters();
    showAlert(`This link's scene cannot be shown, so here is the default one: ${error?.message ?? error}.`);
  } finally {
    following = true;
  }
}
addEventListener('hashchange', () => {
  if (location.hash !== `#${view.shareState(shownViews())}`) loadLink();
});

$('copy-link').addEventListener('click', async () => {
  const hash = `#${view.shareState(shownViews())}`;
  history.replaceState(null, '', hash);
  const url = location.href;
  const note = view.meshName ? ' It carries the parameters and camera, not the mesh file.' : '';
  try {
    await navigator.clipboard.writeText(url);
    status.textContent = `Link copied.${note}`;
  } catch {
    // No clipboard (an insecure page, a refused permission): show it to copy by hand.
    $('link-text').hidden = false;
    $('link-text').value = url;
    $('link-text').select();
    status.textContent = `Copy the link from the box.${note}`;
  }
});

// Meshes from files: the picker and drag-and-drop.
async function openMesh(file) {
  if (!file) return;
  try {
    await view.loadMesh(file);
    showAlert(null);
    presetSelect.value = '';
    showSurface();
  } catch (error) {
    showAlert(`Cannot open ${file.name}: ${error?.message ?? error}`);
  }
}
$('mesh-file').addEventListener('change', (event) => openMesh(event.target.files[0]));
viewport.addEventListener('dragover', (event) => { event.preventDefault(); viewport.classList.add('dropping'); });
viewport.addEventListener('dragleave', () => viewport.classList.remove('dropping'));
viewport.addEventListener('drop', (event) => {
  event.preventDefault();
  viewport.classList.remove('dropping');
  openMesh(event.dataTransfer?.files?.[0]);
});

// Sculpting: apply, undo, redo, reset; the boundary buttons.
$('apply').addEventListener('click', () => attempt('Cannot apply', () => view.apply()));
$('undo').addEventListener('click', () => attempt('Cannot undo', () => view.undo()));
$('redo').addEventListener('click', () => attempt('Cannot redo', () => view.redo()));
$('reset').addEventListener('click', () => attempt('Cannot reset', () => view.reset()));
$('close').addEventListener('click', () => attempt('Cannot close the boundary', () => view.close()));
$('undo-point').addEventListener('click', () => attempt('Cannot remove the point', () => view.removeLastPoint()));
$('clear').addEventListener('click', () => attempt('Cannot clear', () => view.clear()));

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

loadLink();
updateReadouts();
