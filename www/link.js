// The URL's hash follows the scene (without adding history entries), so a
// reload or a copied address reproduces it; a link opened loads its scene;
// Copy link puts the address on the clipboard.
import { showParameters } from './controls.js';
import { fetchBuffers, fetchMesh, meshName } from './fetch-mesh.js';

/** The page's element with this id (the page's own ids; any, so that each is used as what it is). */
const $ = (/** @type {string} */ id) => /** @type {any} */ (document.getElementById(id));

/**
 * Keeps the hash in step with `view`. `shownViews()` names the teaching
 * views shown, `showViews(names)` shows the ones a link names, and
 * `showAlert`, `status` report. Returns `{ follow, load }`: call `follow()`
 * after an edit, `load()` once at start.
 */
export function linkScene(view, { shownViews, showViews, showAlert, status }) {
  let timer = 0;
  let following = true;
  /** The URL of the mesh a link's `mesh=` opened, while that mesh is shown. */
  let meshUrl = null;
  const meshKey = () => (meshUrl && view.meshName === meshName(meshUrl) ? `mesh=${encodeURIComponent(meshUrl)}&` : '');
  const current = () => `#${meshKey()}${view.shareState(shownViews())}`;

  const follow = () => {
    clearTimeout(timer);
    timer = setTimeout(() => {
      if (!following || view.busy) return;
      const hash = current();
      if (location.hash !== hash) history.replaceState(null, '', hash);
    }, 200);
  };

  /**
   * Loads the scene a link names: with `mesh=URL`, that mesh file first
   * (fetched once per page), the rest then applying to it. A bad link
   * leaves the default scene and says why.
   */
  const load = async () => {
    let hash = location.hash.slice(1);
    if (!hash) return;
    following = false;
    try {
      const parts = hash.split('&');
      const mesh = parts.find((p) => p.startsWith('mesh='));
      if (mesh) {
        hash = parts.filter((p) => p !== mesh).join('&');
        const url = new URL(decodeURIComponent(mesh.slice(5)), location.href).href;
        status.textContent = `Fetching ${meshName(url)}…`;
        const bytes = await fetchMesh(url, view.maxFileBytes(), () => {});
        await view.loadMesh(bytes, meshName(url), await fetchBuffers(url, bytes, view.maxFileBytes()));
        meshUrl = decodeURIComponent(mesh.slice(5));
      }
      const { warnings, views } = view.loadState(hash);
      if (views) showViews(views);
      $('preset').value = new URLSearchParams(hash).get('preset') ?? '';
      showParameters(view);
      showAlert(warnings.length ? `Parts of the link were ignored: ${warnings.join('; ')}.` : null);
    } catch (error) {
      try {
        view.setSurface('plane');
      } catch (fallback) {
        showAlert(`Cannot show the default scene: ${fallback?.message ?? fallback}`);
      }
      showParameters(view);
      showAlert(`This link's scene cannot be shown, so here is the default one: ${error?.message ?? error}.`);
    } finally {
      following = true;
    }
  };

  addEventListener('hashchange', () => {
    if (location.hash !== current()) load();
  });

  $('copy-link').addEventListener('click', async () => {
    const hash = current();
    history.replaceState(null, '', hash);
    const url = location.href;
    const note = view.meshName && !meshKey()
      ? ' It carries the boundary, parameters and camera on this mesh, not the file: open the same file, then the link.'
      : '';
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

  return { follow, load };
}
