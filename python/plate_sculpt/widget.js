// plate_sculpt.Widget's view (anywidget): the <plate-sculpt> element, run
// from files that come with the widget's model rather than from a server.
//
// Why Blob URLs: in a notebook `import.meta.url` is not the address of the
// package's scripts, and the kernel may have no network, so the scripts
// (`_files`, text) and the three wasm modules (`_webgpu`, `_webgl2`,
// `_solver`, bytes: a DataView each) and Draco's decoder (`_draco`, for
// draco.js) arrive with the model. Each file
// becomes a Blob URL, its references to the others ('./view.js',
// './pkg/plate_sculpt.js', 'plate_sculpt_bg.wasm', './solver-worker.js',
// './plate-sculpt.css') rewritten to their Blob URLs first. The page's
// scripts are the dist/ ones, unchanged: the loader imports the glue from a
// Blob URL and the glue fetches the wasm from one, and the solver's worker
// starts from one, so a notebook needs nothing but the kernel.

/** The settings synced both ways: the trait's name is the view's setting key. */
const NUMBERS = ['E', 'nu', 'h', 'q'];
const CHOICES = ['model'];

/** One Blob URL per file per page, for every widget in it. */
let urls = null;

/** A quoted reference to a file beside this one: './x.js', "pkg/y.wasm", 'z_bg.wasm'. */
const REFERENCE = /(["'])(?:\.\/)?([\w./-]+\.(?:js|wasm|css))\1/g;

const TYPES = { js: 'text/javascript', wasm: 'application/wasm', css: 'text/css' };

/** `name` relative to the folder of `from` ('pkg/a.js' + 'b.wasm' is 'pkg/b.wasm'). */
function resolve(from, name) {
  const folder = from.includes('/') ? from.slice(0, from.lastIndexOf('/') + 1) : '';
  return name.startsWith(folder) ? name : folder + name;
}

/** Blob URLs for every file: `texts` (name to source) and `binaries` (name to bytes). */
function blobUrls(texts, binaries) {
  const made = new Map();
  const url = (name, trail = []) => {
    if (made.has(name)) return made.get(name);
    if (trail.includes(name)) throw new Error(`plate_sculpt: ${name} refers to itself`);
    const type = TYPES[name.split('.').pop()];
    let blob;
    if (Object.hasOwn(binaries, name)) {
      blob = new Blob([binaries[name]], { type });
    } else {
      const text = texts[name].replace(REFERENCE, (whole, quote, ref) => {
        const target = resolve(name, ref);
        const known = Object.hasOwn(texts, target) || Object.hasOwn(binaries, target);
        return known ? `${quote}${url(target, [...trail, name])}${quote}` : whole;
      });
      blob = new Blob([text], { type });
    }
    made.set(name, URL.createObjectURL(blob));
    return made.get(name);
  };
  for (const name of [...Object.keys(texts), ...Object.keys(binaries)]) url(name);
  return made;
}

/** The page's Blob URLs, made from the first widget's model. */
function filesOf(model) {
  if (!urls) {
    const binaries = {
      'pkg/plate_sculpt_bg.wasm': model.get('_webgpu'),
      'pkg/plate_sculpt_webgl2_bg.wasm': model.get('_webgl2'),
      'pkg/plate_sculpt_solver_bg.wasm': model.get('_solver'),
      'draco-decoder.wasm': model.get('_draco'),
    };
    for (const [name, bytes] of Object.entries(binaries)) if (!bytes || bytes.byteLength === 0) delete binaries[name];
    urls = blobUrls(model.get('_files'), binaries);
  }
  return urls;
}

/** The readouts as plain JSON (what the kernel gets). */
const plain = (value) => JSON.parse(JSON.stringify(value ?? {}));

/** True while `pull` writes the model: its own change events are not edits to push back. */
let pulling = false;

/** Sets `key` where it differs (some hosts, marimo's, fire change events for equal values). */
function update(model, key, value) {
  if (JSON.stringify(model.get(key)) !== JSON.stringify(value)) model.set(key, value);
}

/** Python's side of the scene from the view: the settings, `value`, `state`. */
function pull(model, element) {
  const view = element.view;
  if (!view || view.busy || pulling) return;
  pulling = true;
  try {
    const plate = view.plate();
    for (const key of NUMBERS) update(model, key, Number(plate[key]));
    for (const key of CHOICES) update(model, key, String(view.setting(key)));
    const { state, ...value } = plain(element.value);
    update(model, 'value', value);
    update(model, 'state', state ?? '');
    update(model, 'boundary', view.boundary());
  } finally {
    pulling = false;
  }
  model.save_changes();
}

/** Applies a trait to the view where it differs; a refusal goes to `error`. */
function push(model, element, key) {
  const view = element.view;
  if (!view || pulling) return;
  const wanted = model.get(key);
  // None in Python: whatever the preset or surface has.
  if (wanted === null || wanted === undefined) return;
  try {
    if (key === 'preset') {
      if (wanted) view.loadPreset(wanted);
    } else if (key === 'surface') {
      if (wanted && wanted !== view.surface) view.setSurface(wanted);
    } else if (key === 'state') {
      if (wanted && wanted !== view.shareState()) view.loadState(wanted);
    } else if (key === 'boundary') {
      // [] in Python: the preset's or the link's boundary stays.
      if (wanted.length > 0 && JSON.stringify(wanted) !== JSON.stringify(view.boundary())) view.setBoundary(wanted);
    } else if (NUMBERS.includes(key)) {
      if (Number(view.plate()[key]) !== Number(wanted)) view.set(key, wanted);
    } else if (String(view.setting(key)) !== String(wanted)) {
      view.set(key, wanted);
    }
    update(model, 'error', '');
  } catch (error) {
    model.set('error', `${key}: ${error?.message ?? error}`);
  }
  pull(model, element);
}

/** A PNG of the view for Python (`Widget.to_png`): its bytes go back in a message's buffer. */
async function snapshot(model, element, id) {
  try {
    const blob = await element.toBlob('image/png');
    model.send({ type: 'png', id }, undefined, [await blob.arrayBuffer()]);
  } catch (error) {
    model.send({ type: 'png', id, error: error?.message ?? String(error) });
  }
}

async function render({ model, el }) {
  const files = filesOf(model);
  // plate-sculpt.js defines <plate-sculpt> once per page.
  await import(files.get('plate-sculpt.js'));
  const element = document.createElement('plate-sculpt');
  element.setAttribute('loading', 'eager');
  element.setAttribute('height', String(model.get('height')));
  if (model.get('webgl2')) element.setAttribute('webgl2', '');
  if (model.get('preset')) element.setAttribute('preset', model.get('preset'));
  else if (model.get('surface')) element.setAttribute('surface', model.get('surface'));
  const keys = ['state', 'boundary', ...NUMBERS, ...CHOICES];
  element.addEventListener('ready', () => {
    // The traits set in Python win over the preset's.
    for (const key of keys) if (key !== 'state' || model.get('state')) push(model, element, key);
    pull(model, element);
  });
  element.addEventListener('change', () => pull(model, element));
  // The force slider's steps (the slider's input event).
  element.addEventListener('input', () => pull(model, element));
  element.addEventListener('error', (event) => {
    model.set('error', /** @type {CustomEvent} */ (event).detail?.message ?? 'error');
    model.save_changes();
  });
  const handlers = {};
  for (const key of ['preset', 'surface', ...keys]) {
    handlers[key] = () => push(model, element, key);
    model.on(`change:${key}`, handlers[key]);
  }
  const onMessage = (message) => {
    if (message?.type === 'png') snapshot(model, element, message.id);
  };
  model.on('msg:custom', onMessage);
  el.append(element);
  return () => {
    for (const [key, handler] of Object.entries(handlers)) model.off(`change:${key}`, handler);
    model.off('msg:custom', onMessage);
    element.remove();
  };
}

export default { render };
