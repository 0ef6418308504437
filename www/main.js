// The demo page: one PlateSculptView (view.js owns the canvas and its
// input), the readouts, the teaching views, the controls (controls.js) and
// the link (link.js). All geometry and physics happen in Rust.
import { PlateSculptView } from './view.js';
import { bindControls, enableButtons, showParameters } from './controls.js';
import { linkScene } from './link.js';
import { drawMapping, drawProfile, formulas } from './teaching.js';
import { alertBox, attempt as attemptWith, fillReadouts, plain, showNoGpu, statusSentence } from './format.js';

/** The page's element with this id (the page's own ids; any, so that each is used as what it is). */
const $ = (/** @type {string} */ id) => /** @type {any} */ (document.getElementById(id));
const canvas = $('canvas');
const viewport = canvas.closest('.viewport');
const status = $('status');
const showAlert = alertBox($('alert'));
const attempt = (what, action) => attemptWith(showAlert, what, action);

const params = new URLSearchParams(location.search);
let view;
try {
  // `?webgl2` is read by the loader, which then loads the WebGL2 build.
  view = await PlateSculptView.create(canvas, {
    surface: params.get('surface') ?? undefined,
    antialias: params.get('antialias') ?? undefined,
    host: viewport,
  });
} catch (error) {
  showNoGpu(viewport, showAlert, error);
  throw error;
}
// `?surface=` names a surface that does not exist (the plane is shown), or `?antialias=` is not a choice.
if (view.startError) showAlert(`Part of the page's address could not be used, so the page started without it: ${view.startError.message}`);
// For tests and the browser console.
window.plateSculpt = view.session;
window.plateSculptView = view;

view.addEventListener('error', (event) => {
  const { detail } = /** @type {CustomEvent} */ (event);
  showAlert(`${detail.doing}: ${detail.message}`);
});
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
  difference: $('show-difference'),
  stress: $('show-stress'),
};
const roomy = matchMedia('(min-width: 721px)').matches;
for (const key of ['mapping', 'profile', 'formulas']) views[key].checked = roomy;
const shownViews = () => Object.keys(views).filter((k) => views[k].checked).join(',');
/** What the colour map shows: the stress, the difference from the exact plate, or the displacement. */
const shading = () => (views.stress.checked ? 'stress' : views.difference.checked ? 'difference' : 'displacement');
const applyColours = () => {
  view.setShading(shading());
  view.setColourMap(views.colours.checked || shading() !== 'displacement');
};
const showViews = (names) => {
  for (const [key, box] of Object.entries(views)) box.checked = names.includes(key);
  applyColours();
};
/** The profile's vertical scale: steady while sliders move, reset with the boundary. */
let profileRange = 0;
let lastBoundary = '';

/** The teaching views' drawing for the next frame, and that frame's request. */
let pendingDrawing = () => {};
let drawingFrame = 0;

function updateTeaching(r) {
  $('mapping-view').hidden = !views.mapping.checked;
  $('profile-view').hidden = !views.profile.checked;
  $('formulas').hidden = !views.formulas.checked;
  const coloured = views.colours.checked || shading() !== 'displacement';
  $('legend').hidden = !coloured;
  // The colour map's top: |m| for the paper's weights, the largest
  // displacement for another model's, the exact plate's for the
  // difference, the largest bending stress for the stress.
  $('legend-max').textContent = {
    stress: () => (r.stress === null ? 'solving the plate…' : `σ max = ${plain(r.stress)} (6 |M| / h²)`),
    difference: () => (r.exact === null ? 'solving the exact plate…' : `|paper − exact| = ${plain(Math.abs(r.exact))}`),
    displacement: () => (r.shown === 'paper' ? `|m| = ${plain(Math.abs(r.m))}` : `max = ${plain(r.max)}`),
  }[shading()]();
  // A new boundary (or surface) gets a new scale.
  const boundary = `${r.points}:${r.closed}:${r.region}:${view.surface}:${view.meshName}:${r.undo}`;
  if (boundary !== lastBoundary) profileRange = 0;
  lastBoundary = boundary;
  // The exact plate's curve may rise far above m (a large region) or stay low.
  profileRange = Math.max(profileRange, 1.25 * Math.max(Math.abs(r.m), r.max, Math.abs(r.exact ?? 0)), 1e-3);
  const fetch = (get) => {
    try {
      return get();
    } catch (error) {
      return new Error(r.points < 3 ? 'Place at least three boundary points to see the mapping.' : error.message);
    }
  };
  // The inset and the profile are drawn once a frame, with the latest
  // readouts: sliders send more changes than frames, and the change that
  // takes a solve's answer should not also read the answer everywhere the
  // views sample it (a long main-thread task).
  const range = profileRange;
  pendingDrawing = () => {
    if (views.mapping.checked) drawMapping($('mapping'), fetch(() => view.mappingView()), r.m);
    if (views.profile.checked) drawProfile($('profile'), fetch(() => view.profile()), r.m, range);
  };
  drawingFrame ||= requestAnimationFrame(() => {
    drawingFrame = 0;
    pendingDrawing();
  });
  if (views.formulas.checked) {
    const text = formulas(view.plate(), r);
    $('formula-D').textContent = text.D;
    $('formula-m').textContent = text.m;
  }
}

function updateReadouts(r = view.readouts()) {
  fillReadouts(document, r);
  enableButtons(r);
  $('warnings').textContent = r.warnings.join(' ');
  $('units').textContent = r.units;
  $('estimate-note').textContent = r.estimateNote ? `The size-aware estimate: ${r.estimateNote}.` : '';
  $('exact-at').textContent = r.exactAt ? `at (${r.exactAt.map((c) => plain(c)).join(', ')})` : '';
  if (!r.solving) $('solving').hidden = true;
  $('updating').hidden = !r.updating;
  if (r.failure) showAlert(`The solve failed: ${r.failure}`);
  status.textContent = statusSentence(view);
  updateTeaching(r);
}

const link = linkScene(view, { shownViews, showViews, showAlert, status });
view.addEventListener('change', (event) => {
  // An edit that went through: any earlier complaint is stale.
  showAlert(null);
  updateReadouts(/** @type {CustomEvent} */ (event).detail);
  link.follow();
});
view.addEventListener('camera', link.follow);
// A pull of the handle changed q: the force slider and its box follow.
view.addEventListener('handle', () => showParameters(view));
// One colour map at a time: the difference and the stress exclude each other.
views.stress.addEventListener('change', () => { if (views.stress.checked) views.difference.checked = false; });
views.difference.addEventListener('change', () => { if (views.difference.checked) views.stress.checked = false; });
for (const box of Object.values(views)) {
  box.addEventListener('change', () => {
    attempt('Cannot show the colours', applyColours);
    link.follow();
  });
}
view.addEventListener('progress', (event) => {
  const { fraction, label } = /** @type {CustomEvent} */ (event).detail;
  $('solving').hidden = false;
  $('solve-progress').value = fraction;
  $('solve-step').textContent = `Solving: ${label}…`;
});
bindControls(view, { attempt, showAlert });

link.load();
updateReadouts();
