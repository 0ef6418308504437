// The demo page's controls: the plate sliders with their number boxes, the
// surface and figure menus, the boundary and sculpting buttons, mesh files
// (picker and drop), export, and the keys that reach the view from anywhere.
/** The page's element with this id (the page's own ids; any, so that each is used as what it is). */
const $ = (/** @type {string} */ id) => /** @type {any} */ (document.getElementById(id));

/** Wires the controls to `view`; `attempt(what, action)` runs an edit and reports a refusal. */
export function bindControls(view, { attempt, showAlert }) {
  // Sliders, each paired with a number box; both drive the same setter.
  const materialIds = ['E', 'nu', 'h'];
  const applyMaterial = () => {
    const [e, nu, h] = materialIds.map((id) => Number($(`${id}-value`).value));
    attempt('Cannot use these plate parameters', () => view.setMaterial(e, nu, h));
  };
  const applyForce = () => attempt('Cannot use this force', () => view.setForce(Number($('q-value').value), $('axis').value));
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

  // The region: model, disk map, mirror, refinement.
  $('model').addEventListener('change', () => attempt('Cannot use this model', () => view.setModel($('model').value)));
  $('map').addEventListener('change', () => attempt('Cannot use this disk map', () => view.setMap($('map').value)));
  const applyMirror = () => {
    const on = $('mirror').checked;
    if (attempt('Cannot mirror the region', () => { view.setMirror(on ? $('mirror-plane').value : null); return true; }) === undefined) {
      $('mirror').checked = Boolean(view.mirror);
    }
  };
  $('mirror').addEventListener('change', applyMirror);
  $('mirror-plane').addEventListener('change', () => { if ($('mirror').checked) applyMirror(); });
  $('refine').addEventListener('change', () => attempt('Cannot change the refinement', () => view.setRefine($('refine').checked ? 'auto' : 'off')));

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
  const openMesh = async (file) => {
    if (!file) return;
    try {
      await view.loadMesh(file);
      showAlert(null);
      presetSelect.value = '';
      showSurface(view);
    } catch (error) {
      showAlert(`Cannot open ${file.name}: ${error?.message ?? error}`);
    }
  };
  $('mesh-file').addEventListener('change', () => openMesh($('mesh-file').files[0]));
  viewport.addEventListener('dragover', (event) => { event.preventDefault(); viewport.classList.add('dropping'); });
  viewport.addEventListener('dragleave', () => viewport.classList.remove('dropping'));
  viewport.addEventListener('drop', (/** @type {DragEvent} */ event) => {
    event.preventDefault();
    viewport.classList.remove('dropping');
    openMesh(event.dataTransfer?.files?.[0]);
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
}

/** Shows the session's parameters in the controls (after a figure or a link). */
export function showParameters(view) {
  const p = view.plate();
  for (const [id, value] of [['E', p.E], ['nu', p.nu], ['h', p.h], ['q', p.q]]) {
    $(id).value = String(value);
    $(`${id}-value`).value = String(value);
  }
  $('axis').value = p.axis;
  const { model, map } = view.choices();
  $('model').value = model;
  $('map').value = map;
  $('mirror').checked = Boolean(view.mirror);
  if (view.mirror) $('mirror-plane').value = view.mirror;
  showSurface(view);
}

/** The surface menu shows the built-in surface, or the mesh file's name. */
function showSurface(view) {
  const surfaceSelect = $('surface');
  surfaceSelect.querySelector('option[value=""]')?.remove();
  if (view.meshName) surfaceSelect.prepend(new Option(`Mesh: ${view.meshName}`, '', true, true));
  else surfaceSelect.value = view.surface;
}
